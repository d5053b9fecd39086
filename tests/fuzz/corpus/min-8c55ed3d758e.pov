#version 3.7;
global_settings { assumed_gamma 1 max_trace_level 8 adc_bailout 0.01 ambient_light rgb <1,0.9,0.8> }
#declare R = 0.5 + sqrt(4)/4 * abs(-0);
#declare V = vnormalize(<1,2,3>) * R + x - 2*y;
#local C = rgbft <1, 0.5, 0.20.1, 0.2>;
#declare P = pigment { checker color red 1 green 0.2, rgb 0.3 scale <2,1,1> translate 0srgbft.5*x }
#declare F = finish { ambient 0.2 dimma 1.0