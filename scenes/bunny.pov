#version 3.7;
global_settings { assumed_gamma 1.0 max_trace_level 10 }

// The Stanford bunny (examples/data/bunny.obj, 69,630 triangles) as a smooth mesh2, in clay
// and in glass, on a checkered floor. bunny.inc is generated from the OBJ file by
// validate/harness/gen_scene.c (make validate does it) with every vertex on a 2^-14 grid, so that
// POV-Ray's single-precision vertices are exactly rt's double-precision ones. By hand:
//     build/validate/gen_scene bunny examples/data/bunny.obj bunny.inc

#include "bunny.inc"

camera {
  location <0, 1.6, -4.2>
  look_at <0, 0.55, 0>
  right x * image_width / image_height
  angle 48
}

background { rgb <0.6, 0.7, 0.85> }

light_source { <-4, 7, -5> rgb 1 }
light_source { <5, 3, -6> rgb 0.35 }

plane { y, 0
  pigment { checker rgb <0.85, 0.85, 0.8> rgb <0.35, 0.4, 0.45> scale 0.5 }
  finish { ambient 0.1 diffuse 0.75 }
}

// the model stands on y = -1.1 and is about 10 units wide: scale it to about 1
object { Bunny
  pigment { rgb <0.8, 0.55, 0.4> }
  finish { ambient 0.1 diffuse 0.75 specular 0.3 roughness 0.05 }
  translate <0, 1.1, 0> scale 0.12 rotate y * 20 translate <-0.75, 0.001, 0.3>
}
object { Bunny
  pigment { rgbt <0.95, 1, 0.97, 0.92> }
  finish { ambient 0 diffuse 0.05 phong 0.8 phong_size 120 reflection { 0, 1 fresnel } conserve_energy }
  interior { ior 1.5 }
  translate <0, 1.1, 0> scale 0.12 rotate y * -30 translate <0.8, 0.001, -0.2>
}
