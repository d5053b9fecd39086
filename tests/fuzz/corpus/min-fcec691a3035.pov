#version 1.7;
global_settings { assumed_gamma 1 max_trace_level 6 adc_bailout 0.01 ambient_light rgb <1,0.9,0.8> }
#declare R = 0.5 + sqrt(4)/4 * abs(-1);
#declare V = vnormalize(<1,2,3>) * R + x - 2*y;
#macro C % rgbft <3, 05,-1>1triangle0>, <-0®3,0,1e+00-1> }angle { <0,0disp#includeersion0>, <0,1min,0> } smooth_triangle { <1,0,0>, < <'-0®3,0,1e+00-1> }angl% { <0,0dispersion0>, <0­,1min,0> <0,0,-