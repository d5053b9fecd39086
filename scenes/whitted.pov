#version 3.7;
global_settings { assumed_gamma 1.0 max_trace_level 10 }

// Turner Whitted, "An Improved Illumination Model for Shaded Display" (1980): a glass ball
// and a mirror ball over a red and yellow checkerboard under a blue sky; reflection,
// refraction and shadow rays (through the glass, dimmed), as examples/whitted.c renders it.

camera {
  location <0, 2.2, -7>
  look_at <0, 1.1, 0>
  right x * image_width / image_height
  angle 50
}

background { rgb <0.35, 0.55, 0.9> }

light_source { <4, 10, 3> rgb 0.9 }
light_source { <-7, 5, -8> rgb 0.35 }

plane { y, 0
  pigment { checker rgb <0.9, 0.1, 0.05> rgb <0.95, 0.8, 0.1> }
  finish { ambient 0.15 diffuse 0.7 }
}

sphere { <-1.1, 1.2, 1.4>, 1.2
  pigment { rgb 0.1 }
  finish { ambient 0 diffuse 0.1 reflection 0.85 phong 0.8 phong_size 80 }
}

sphere { <0.9, 1.3, -1.2>, 1
  pigment { rgbt <1, 1, 1, 0.95> }
  finish { ambient 0 diffuse 0 phong 0.9 phong_size 120
           reflection { 0, 1 fresnel } conserve_energy }
  interior { ior 1.5 }
}
