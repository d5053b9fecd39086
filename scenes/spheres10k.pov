#version 3.7;
global_settings { assumed_gamma 1.0 max_trace_level 6 }

// Ten thousand random spheres (fixed seed) in a 40 x 40 field: matte, shiny, mirror and
// glass. spheres10k.inc is written by validate/harness/gen_scene.c (make validate does it). By hand:
//     build/validate/gen_scene spheres 10000 1 spheres10k.inc

camera {
  location <0, 6, -24>
  look_at <0, 0, -4>
  right x * image_width / image_height
  angle 50
}

background { rgb <0.45, 0.6, 0.85> }

light_source { <-30, 40, -20> rgb 1 }
light_source { <20, 15, -30> rgb 0.3 shadowless }

plane { y, 0
  pigment { checker rgb 0.7 rgb 0.45 scale 2 }
  finish { ambient 0.1 diffuse 0.7 }
}

#declare S_matte = finish { ambient 0.1 diffuse 0.75 }
#declare S_shiny = finish { ambient 0.1 diffuse 0.7 phong 0.8 phong_size 60 }
#declare S_mirror = finish { ambient 0 diffuse 0.1 reflection 0.8 }
#declare S_glass = finish { ambient 0 diffuse 0 phong 0.8 phong_size 120 reflection 0.05 }

#include "spheres10k.inc"
