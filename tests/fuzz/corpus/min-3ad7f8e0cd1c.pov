#version 3.7;
global_settings { assumed_gamma 1 max_trace_level 8 adc_bailout 0.01 ambient_light rgb <1,0.9,0> }
#declare R = 0.5 + sqrt(2)/4 * abs(-1);
#declare V = vnormalize(<2,2,3>) * R + x - 2*y;
#macro C = rgbft  0.5, 0.25color n,0> scale 1||||#version |||late <1,0,0> sagate_turbcale 2|||||||||||.5 S
 def 