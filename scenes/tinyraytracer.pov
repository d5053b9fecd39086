#version 3.7;
global_settings { assumed_gamma 1.0 max_trace_level 5 }

// The scene of Dmitry Sokolov's tinyraytracer (github.com/ssloy/tinyraytracer): ivory,
// glass, red rubber and mirror spheres, three lights and a checkerboard. Its right-handed
// coordinates (the camera looks along -z) are mirrored in z for POV-Ray's left-handed ones.
// Each material's albedo (diffuse, specular, reflection, refraction) becomes diffuse,
// phong, reflection and transmit; its specular exponent becomes phong_size.

#default { finish { ambient 0 } }

camera {
  location <0, 0, 0>
  direction z * 0.5 / tan(radians(30))   // a vertical field of view of 60 degrees
  up y
  right x * image_width / image_height
}

background { rgb <0.2, 0.7, 0.8> }

light_source { <-20, 20, -20> rgb 1.5 }
light_source { <30, 50, 25> rgb 1.8 }
light_source { <30, 20, -30> rgb 1.7 }

#declare Ivory = material {
  texture { pigment { rgb <0.4, 0.4, 0.3> }
            finish { diffuse 0.6 phong 0.3 phong_size 50 reflection 0.1 } }
}
#declare Glass = material {
  texture { pigment { rgbt <0.6, 0.7, 0.8, 0.8> }
            finish { diffuse 0 phong 0.5 phong_size 125 reflection 0.1 } }
  interior { ior 1.5 }
}
#declare Red_rubber = material {
  texture { pigment { rgb <0.3, 0.1, 0.1> }
            finish { diffuse 0.9 phong 0.1 phong_size 10 } }
}
#declare Mirror = material {
  texture { pigment { rgb 1 }
            finish { diffuse 0 phong 10 phong_size 1425 reflection 0.8 } }
}

sphere { <-3, 0, 16>, 2 material { Ivory } }
sphere { <-1, -1.5, 12>, 2 material { Glass } }
sphere { <1.5, -0.5, 18>, 3 material { Red_rubber } }
sphere { <7, 5, 18>, 4 material { Mirror } }

// the board: y = -4, |x| < 10, 10 < z < 30, two-unit squares. Its corners are moved by a few
// 1e-4 off the integers: otherwise rays of the antialiasing grid pass exactly through its
// edges, where the two renderers break the tie differently.
#declare Board = texture {
  pigment { checker rgb <0.3, 0.21, 0.09> rgb 0.3 scale 2 }
  finish { diffuse 1 }
}
triangle { <-10.0003, -4, 10.0002>, <10.0002, -4, 10.0001>, <10.0001, -4, 30.0003> texture { Board } }
triangle { <-10.0003, -4, 10.0002>, <10.0001, -4, 30.0003>, <-10.0002, -4, 30.0001> texture { Board } }
