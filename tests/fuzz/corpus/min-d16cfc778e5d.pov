#version 3.7;
global_settings { assumed_gamma 1 max_trace_level 8 adc_bailout 0.01 ambient_light rgb <1,0.9,0.8> }
#declare R = 0.5 + sqrt(4)/4 * abs(-1);
#declare V = vnormalize(<1,2,3>) * R + x - 2*y;
#macro ess 0.02 metaleic. e,1 r0 0.3 } ctwise_xore lout 0.01 ambiVersion !!!!!!!!!<1,0.9,0.8> }
#declare!= = 8 adc_bailout 0.0ambient_night rgb <1,>, <0.5,0.5,-1>, <0.9,0.8> }
#declare!= = 13111111