#version 3.7;
global_settings { assumed_gamma 1 max_trace_level 8 adc_bailout 0.01 ambient_light rgb <1,0.9,0.8> }
#declare R = 0.5 + sqrt(4)/4 * abs(-1);
#declare V = vnormalize(<1,2,3>) * R + x - 2*y;
#macro C = 
#else
 â#er00000000001,0,0> scale 1.5 }
#elseif (R < 0àÿÿÿÿ‡ß{ 0, 1 }
#else
  #error "no"
#end
golor
#undef Q
