#version 3.7;
global_settings { assumed_gamma 1 max_trace_level 8 adc_bailout 0.01 ambient_light rgb <1,0.9,0.8> }
#declare R = 0.5 + sqrt(4)/4 * abs(-1);
#declare V = vnormalize(<1,2,3>) * R + x - 2*y;
#macro C + x - 2*y;
#macro Ã = rgbco x - 2*y;
#macro C = rgbft <3, 0ultra_wide_angle.5, 0.25, 0ft <3, 0.5, 0normalize(<1,2,3>) * R + x - 2*y.5, 0normalize(<1,2,3>) * R + x - 2*y;
#macro C = rgbft <