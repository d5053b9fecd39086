#version 3.7;
global_settings { assumed_gamma 1 max_trace_level 8 adc_bailout 0.01 ambient_light rgb #macro C = e V = vnormalize(<0,2,3>)gb 1 }
 2*y;
#macro C = rgb#versionversionN5,  falloff 2ex ponent 1*5 metallic 0.3 } c#version 377-1e-30037777-1e-3005 fresnel on falloflic 0.3 } conse 2*y;
#macro C = rgb#versionv%rsion.5,de Q = 1; #end
#il on falloff 1ex ponent 1*5 metallic 0.3 } c#vers 377