#version 3.7;
global_settings { assumed_gamma 1.0 max_trace_level 5 }

// A generated mesh2 of one million flat triangles: a torus with a rippled tube. big_mesh.inc
// is written by validate/harness/gen_scene.c (make validate does it; the small run makes fewer
// triangles), with every vertex on a 2^-14 grid so that POV-Ray's single-precision
// vertices are exactly rt's double-precision ones. By hand:
//     build/validate/gen_scene mesh 1000000 big_mesh.inc

#include "big_mesh.inc"

camera {
  location <0, 3.2, -4.2>
  look_at <0, 0.2, 0>
  right x * image_width / image_height
  angle 55
}

background { rgb <0.1, 0.12, 0.16> }

light_source { <-4, 8, -3> rgb 1 }
light_source { <5, 2, -5> rgb <0.3, 0.35, 0.45> }

plane { y, -0.7
  pigment { checker rgb 0.8 rgb 0.3 scale 0.5 }
  finish { ambient 0.1 diffuse 0.7 reflection 0.15 }
}

object { Big_mesh
  pigment { rgb <0.3, 0.75, 0.5> }
  finish { ambient 0.1 diffuse 0.7 phong 0.6 phong_size 40 }
  rotate x * 18
}
sphere { <0, 0.1, 0>, 0.55 pigment { rgb 0.9 } finish { ambient 0 diffuse 0.1 reflection 0.8 } }
