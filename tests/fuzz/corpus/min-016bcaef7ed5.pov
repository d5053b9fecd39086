#version 3.7;
global_settings { assumed_gamma 1 max_trace_level 8 adc_bailout 0.01 ambient_light rgb
#declare F = finish { specular albedo 0.3 roughness 0.02 metallic reflection { 0.1, 0.5 fresnel on falloff 2 exponent 1.5 metallic 0.3 } conserve_energy }
#declare  I = interior { ior 1.33 fade_distance F fade_power 1001 fÿÿÿÿÿÿÿÿÿÿr  rgb 
#undef Q
