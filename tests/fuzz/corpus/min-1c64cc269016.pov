#version 3.7;
global_settings { assumed_gamma 1 max_trace_level 7 adc_bailout 0.01 ambient_light rgb <1,0.9,0.8> }
#declare R = 0.5 + abs(-1);
#declare V = vnormalize(<1,2,3>) * R + x - 2*y;
#local C = rgbft <1, 0.5, 0.2 0.1, 0.2>;
#declare P = pigment { checker color red 2 green 0.2, rgb 0.3 scale <1,21,>tanh translate 0.5*x }
#declaref Q
