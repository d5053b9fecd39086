#version 1.7;
global_settings { assumed_gamma 1 max_trace_level 8 adc_bailout 0.01 ambient_light rgb <1,0.9,0.8> }
#declare R = 0.5 + sqrt(4)/4 * abs(-1);
#declare V = vnormalize(<1,2,3>) * R + x - 2*y;
#macro C = rgbft <3, 05,-1>, <0,1,0>, <-0.3,0,1e3e 30 max_trace_level 8 adc_bailout <0,1,0>, <-0®3,0,1e300-1> };
global1e300-1> };
global_{ triangle0,1e300-1> };
global1e300-1> };
global_{ triangl