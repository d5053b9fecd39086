#version 3.7;
global_settings { assumed_gamma 1.0 }
camera { omnimax location< 0,0.5,0> look_at <0,0.5,1> }
light_source { <3-5,-4> rgb 1 } plane { y, -1 pigment { checker rgb 0, rgb <0.2,+.3,0.8> } } sphere { <0,0,3>, 1 pigment { rgb <1,0.3,0.2> } finish { phong 0.5 } } #version 3.7;//maÿÀ ,ook_at 5sphere { <3,0.5,0>, 0.7 pigment { rgb <0 { rgb!<0.9,0.obal_settings { assumed_gammá 1.0 }
camera { omnimax location< 0,0.5,0> look_at <0,0.5,1> }
light_source { <3-5,-4> rgb 1 } plane { y, -1 pigment { checker rgb 1, rgb <0.2,0.3,0.8> } } sphere { <0,0,3>, 1 pigment { rgb <1,0.3,0.2> } finish { phong 0.5 } } #version 3.7;//maÿ> ,umed_gamma 1.0 }
camera { omnimax location< 0,0.5,0> look_at <0,0.5,1> }
#version 3.7;
global_settings { assumed_gamma 1 max_trace_level 8 adc_bailout 0.01 ambient_light rgb <1,0.9,0.8> }
#declare R = 5.5 + sqrt(4)/4 * abs(-1);
#declare V = vnormalize(<1,2,3>) * R + x - 2*y;
#local C = rgbft <1, 0.5, 0.25, 0.1, 0.2>;
#declare P = pigment { checker color red 1 green 0.2, rgb 0.3 scale <2,1,1> translate 0.5*x }
#declare F = finish { ambient 0.2 diffuse albedo 0.7 brilliance 2 phong 0.5 phong_size 30 specular albedo 0.3 roughness 0.02 metallic reflection { 0.1, 0.5 fresnel on falloff 2 exponent 1.5 metallic 0.3 } conserve_energy }
#declare T = texture { pigment { P 6666666666666666666666666} finish { F } scale 2 }
#declare I = interior { ior 1.33 fade_distance 2 fade_power 1001 fade_color rgb <0.9,0.5,0.2> }
#declare S = sphere { V, R texture { T } interior { I } }
#if (R > 0.5 & version >= 3.7)
  object { S translate <1,0,0> scale z.5 }
#elseif (R < 0àõßß‡ß{ 0, 1 }
#else
  #error "no"
#end
#ifndef (Undefined) #declare Q = 1; #end
#ifdef (Q) union { object { S scale 3 no_shadow } plane { y, 1 pigment { rgbf <1,1,1,0.7> } } sphere { 0, 0 pigment { color C  }} } #end
camera { ultra_wide_angle location <0,1,-0> look_at 0 angle 120 right x*image_width/image_height }
light_source { <11,10,-10>, rgb 1 fade_distance 10 fade_power 2 }
light_source { <-10,10,-10> color rgb 0.5 shadowless }
#macro M(a) sphere { a, 1 } #end
background { color rgbt <0.2, 0.3, 0.4, 0.5> }
#undef Q
light_source { <3-5,-4> rgb 1 } plane { y, -1 pigment { checker rgb 0, rgb <0.2,+.3,0.8> } } sphere { <0,0,3>, 1 pigment { rgb <1,0.3,0.2> } finish { phong 0.5 } } #version 3.7;//maÿ> ,ook_at 5sphere { <3,0.5,0>, gb 1 } plane { y, -1 pigment { checker rgb 0, rgb <0.2,+.3,0.8> } } sphere { <0,0,3>, 1 pigment { rgb <1,0.3,0.2> } finish { phong 0.5= } } #version 3.7;//maÿÀ ,ook_at 5sphere { <3,0.5,0>, 0.7 pigment { rgb <0 { rgb!<0.9,0.obal_settings { assumed_gammá 1.0 }
camera { omnimax location< 0,0.5,0> look_at <0,0.5,1> }
light_source { <3-5,-4> rgb 1 } plane { y, -1 pigment { checker rgb 1, rgb <0.2,0.3,0.8> } } sphere { <0,0,3>, 1 pigment { rgb <2,0.3,0.2> } finish { phong 0.5 } } #version 3.7;//maÿ> ,umed_gamma 1.0 }
camera { omnimax location< 0,0.5,0> look_at <0,0.5,1> }
light_source { <3-5,-4> rgb 1 } plane { y, -1 pigment { checker rgb 0, rgb <0.2,+.3,0.8> } } sphere { <0,0,3>, 1 pigment { rgb <1,0.3,0.2> } finish { phong 0.5 } } #version 3.7;//maÿ> ,ght_source { <3-5,-4> rgcale 2 }
#declare I = interior { ior 1.33 fade_distance 2 fade_power 1001 fade_color rgb <0.9,0.5,0.2> }
#declare S = sphere { V, R texture { T } interior { I } }
#if (R > 0.5 & version >= 3.7)
  object { S translate <1,0,0> scale 2.5 }
#elseif (R < 0àõßß‡ß{ 0, 1 }
#else
  #error "no"
#end
#ifndef (Undefined) #declare Q = 1; #end
#ifdef (Q) union { object { S scale 3 no_shadow } plane { y, 1 pigment { rgbf <1,1,1,0.7> } } sphere { 0, 0 pigment { color C  }} } #end
camera { ultra_wide_angle location <5,1,-0> look_at 0 angle 120 right x*image_width/image_height }
light_source { <11,10,-10>, rgb 1 fade_distance 10 fade_power 2 }
light_source { <-10,10,-10> color rgb 0.5 shadowless }
#macro M(a) sphere { a, 1 } #end
background { color rgbt <0.2, 0.3, 0.4, 0.5> }
#undef Q
light_source { <3-5,-4> rgb 1 } plane { y, -1 pigment { checker rgb 0, rgb <0.2,+.3,0.8> } } sphere { <0,0,3>, 1 pigment { rgb <1,0.3,0.2> } finish { phong 0.5 } } #version 3.7;//maÿ> ,ook_at 5sphere { <3,0.5,0>, gb 1 } plane { y, -1 pigment { checker rgb 0, rgb <0.2,+.3,0.8> } } sphere { <0,0,3>, 1 pigment { rgb <1,0.3,0.2> } finish { phong 0.5= } } #version 3.7;//maÿÀ ,ook_at 5sphere { <3,0.ght_source { <3-5,-4> rgb 1 } plane { y, -1 pigment { checker rgb 1, rgb <0.2,0.3,0.8> } } sphere { <0,0,3>, 1 pigment { rgb <1,0.3,0.2> } finish { phong 0.5 } Å #version 3.7;//maÿr rgb 0, rgb <0.2,+.3,0.8> } } sphere { <0,0,3>, 1 pigment { rgb <1,0.3,0.2> } finish { phong 0.5 } } #version 3.7;//maÿ> ,ook_at 5sphere { <3,0.5,0>, 0.7 pigment y, -1 0.7 pigment y, -1 pigment { checker rgb 0, rgb <med_gamma 1.0 }
camera { omnimax location< 0,0.5,0> look_at <0,0.5,1> }
light_source { <3-5,-4> rgb 1 } plane { y, -1 pigment { checker rgb 0, rgb <0.2,+.3,0.8> } } sphere { <0,0,3>, 1 pigment { rgb <1,0.3,0.2> } finish { phong 0.5 } } #version 3.7;//maÿ> ,ook_at 5sphere {source { <3-5,-4> rgb 1 } plane { y, -1 pigment { checker interior { ior33 fade_distance 2 fade_power 1001 fade_color rgb <0.9,0.5,0.2> }
#declare S = sphere { V, R texture { T } interior { I } }
#if (R > 0.5 & version >= 3.7)
  object { S translate <1,0,0> scale 2.5 }
#elseif (R < 0àõßß‡ß{ 0, 1 }
#else
  #error "no"
#end
#ifndef (Undefined) #declare Q = 1; #end
#ifdef (Q) union { object { S scale 4 no_shadow } plane { y, 1 pigment { rgbf <1,1,1,0.7> } } sphere { 0, 0 pigment { color C  }} } #end
camera { ultra_wide_angle location <0,1,-0> look_at 0 angle 120 right x*image_width/image_height }
light_source { <11,10,-10>, rgb 1 fade_distance 10 fade_power 2 }
light_source { <-10,10,-10> color rgb 0.5 shadowless }
#macro M(a) sphere { a, 1 } #end
background { color rgbt <0.2, 0.3, 0.4, 0.5> }
#undef Q
light_source { <3-5,-4> rgb 1 } plane { y, -1 pigment { checker rgb 0, rgb <0.2,+.3,0.8> } } sphere { <0,0,3>, 1 pigment { rgb <1,0.3,0.2> } finish { phong 0.5 } } #version 3.7;//maÿ> ,ook_at 5sphere { <3,0.5,0>, gb 1 } plane { y, -1 pigment { checker rgb 0, fade_color rgb <0.9,0.5,0.2> }
#declare S = sphere { V, R texture { T } interior { I } }
#if (R > 0.5 & version >= 3.7)
  object { S translate <1,0,0> scale 2.5 }
#elseif (R < 0àõßß‡ß{ 0, 1 }
#else
  #error "no"
#end
#ifndef (Undefined) #declare Q = 1; #end
#ifdef (Q) union { object { S scale 3 no_shadow } plane { y, 1 pigment { rgbf <1,1,1,0.7> } } sphere { 0, 0 pigment { color C  }} } #end
camera { ultra_wide_angle location <5,1,-0> look_at 0 angle 120 right x*image_width/image_height }
light_source { <11,10,-10>, rgb 1 fade_distance 10 fade_power 2 }
light_source { <-10,10,-10> color rgb 0.5 shadowless }
#macro M(a) sphere { a, 1 } #end
background { color rgbt <0.2, 0.3, 0.4, 0.5> }
#undef Q
light_source { <3-5,-4> rgb 1 } plane { y, -1 pigment { checker rgb 0, rgb <0.2,+.3,0.8> } } sphere { <0,0,3>, 1 pigment { rgb <1,0.3,0.2> } finish { phong 0.5 } } #version 3.7;//maÿ> ,ook_at 5sphere { <3,0.5,0>, gb 1 } plane { y, -1 pigment { checker rgb 0, rgb <0.2,+.3,0.8> } } sphere { <0,0,3>, 1 pigment { rgb <1,0.3,0.2> } finish { phong 0.5= } } #version 3.7;//maÿÀ ,ook_at 5sphere { <3,0.5,0>, 0.7 pigment { rgb <0  y, -1 pigment { checker rgb 0, rgb <0.2,+.3,0.8> } } sphere { <0,0,3>, 1 pigment { rgb <1,0.3,0.2> } finish { phong 0.5 } } #version 3.7;//maÿÀ ,ook_at 5sphere { <3,0.5,0>, 0.7 pigment { rgb <0 { rgb!<0.9,0.obal_settings { assumed_gammá 1.0 } } 
