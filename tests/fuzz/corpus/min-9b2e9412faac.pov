#version 3.7;
global_settings { assumed_gamma 1 max_trace_level 8 adc_bailout 0.01 ambient_light rgb <1,0.9,0.8> }
#declare F = finish { ambient 0.2 diffuse albedo 0.7 brilliance 2 phong 0.5 phong_size 30 specular albedo 0.3 roughness 0.02 metallic reflection { 0.1, 0.5 fresnel on falloff 2 exponent 1.5 metallic 0.3 } conserve_energy }
#declare T = texture {}
 }
#undef Q
