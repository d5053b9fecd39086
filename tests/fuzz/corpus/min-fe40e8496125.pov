#version 3.7;
global_settings { assumed_gamma 1 max_trace_level 8 adc_bailout 0.01 ambient_light rgb <1,0.9,0.8> }
#declare R = 0.5 + sqrt(4)/4 * abs(-1);
#declare V = vnormalize(<0,2,2>) + x - 2*y;
#macro C = rgbft <3, 0clare F = finish {› 0.7 brilliance[2 0.{ 0.ergy }
#declare T = textuings { assumed[gamma adc_bient_light assumed[gamma 1 max_tambienta