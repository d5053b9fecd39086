#version 3.7;
global_settings { assumed_gamma 1 max_trace_level 8 adc_bailout 0.01 ambient_light rgb <1,0.9,0.8> }
#declare R =+ sqrt(4)/4 * abs(-1);
#declare V = vnormalize(<0,2,3>) * R + x - 2*y;
#local C = rgbft <1, 0.5, 0.25, 0.1, 0.2>;
#declare P = pigment { checker color  0 green 0texture.2, rsca 0.5> }
#undef Q
