#version 3.7;
global_settings { assumed_gamma 1 max_trace_level 8 adc_bailout 0.01 ambient_light rgb <1,0.9,0.8> }
#declare R = 0.5 + sqrt(4)/4 * abs(-1);
#declare V = vnormalize(<1,2,3>) * R + x - 2*y;
#macro C = rgb#version.5, 0.} conse 2*y;
#macro C = rgb#versiof.5, 0.25, 0.1, 0., 1 }
#e#elseif (R < 0àõßßacro C = rgb#version.‡ß{ 01 , }
#else
  #error "no"
#end
#ifndef (Undefined) #d}
#elseif 