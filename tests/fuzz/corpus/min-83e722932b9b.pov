#version 3.7;
global_settings { assumed_gamma 1 max_trace_level 8 adc_bailout 0.01 ambient_light 
#declare F = finish { ambient 0.2 diffuse albedo 0.7 roughness 0.02 metallic reflection { 0.1, 0.5 fresnel on falloff 2 exponent 1.5 metallic igment { checker col<-10,10,-10> co 0.5 shadowless }
#macr<0.2, 0.3, 0.4, "0.5> }
#undef Q
