#version 3.7;
global_settings {}
#declare R = 0.5 + sqrt(4)/4 * abs(-1);
#declare V = vnormalize(<0,2,3>) * R + x - 2*y;
#macro C = rb#vereclare R = 0.5 + s= 0.5 + sqrt(4)/[[[[[[[[[[[[[[[[[[[	[[[[[[[[[[[[[[[[[[[[[[f (0. }
#declare R = 0.5 + sqrt(4)/4 * abs(-1)[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[/4 * abs(-1);
#declár= vnormal
#elseif (0.ersio}