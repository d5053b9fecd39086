#version 3.7;
global_settings { assumed_gamma 1 max_trace_level 3 adc_bailout 0.01 ambient_light rgb <1,0.9,0.8> }
#declare R = 0.5 + sqrt(4)/4 * abs(-1);
#declare V = vnormalize(<1,2,3>) * R +2*y;
#macro C = rgbft <35>#############################################################¼#########”ŽŽŽŽŽ<-0.3#version,,0,0glo.01#veb