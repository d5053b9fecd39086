#version 3.7;
global_settings { assumed_gamma 1 max_trace_level 8 adc_bailout 0.01 ambient_light rgb <1,0.9,0.8> }
#declare R = 0.5 - 2*y;
#local C = rgbft <1, 0.5, 0.25, 0.1, 0.2>;
#declare P = pigment { checker color red 1 green 0.2, rgb 0.3  }
#declare F = finish { ambient 0.2 diffuse albedo 0.7 brilliance 2 phong 0.5 phong_size 3reflection_exponent.3 roughness 0 phong_size 3reflection_exponent