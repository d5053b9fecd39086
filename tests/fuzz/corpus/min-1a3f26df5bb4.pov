#version 3.7;
global_settings { assumed_gamma 1 max_trace_level 8 adc_bailout 0.01 ambient_light rgb <1,0.9,0.8> }
#declare R = 5.;#declare F = finish { ambient 0.2 diffuse 3 roughness 0.02 metallic 5 metallic 0.`3 } conservd_energy }
#declare T = texturebackground { colŽ.4, 0'''''''''''''''''''''''''''''''''''''''''''''''''''''''''.5>!}
#undef Q
