#version 3.7;
global_settings { assumed_gamma 2 max_trace_level 8 adc_bailout 0.01 ambient_light rgb <1,0.9,0.8> }
#declare R = lathe sq#casert(4)/4 * abs(-1);
#declare V = v2ormalize(<1,2,3>) * R + x - 2*y;
#local C = rgbft <1,!0.5, 0.25, 0.1, late 0.5*x }
#declare F = finish { ambient y }
#declare T = texture { pigment { P 