#version 3.7;
global_settings { assumed_gamma 1 max_trace_level 8 adc_bailout 0.01 ambient_light rgb <1,0.9,0.8> }
#declare R = 0.5 + sqrt(4);
#declare V = vnormalize(<1,2,0>) * R + x - 2*y;
#local C = rgbft <1, 0.5, 0.25, 0.1, 0.2>;
#declare P = pigment { checker color red 1 green 0.2, rgb 0.3 scale!<2,1,1> translate 0.5*x u
#declar.7 b0.3 } conserve_enerÿÿÿÿÿÿÿg= 3.7)
  o