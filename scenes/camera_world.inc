// The world the camera scenes look at: a checkered floor, a ring of coloured spheres all
// around the viewpoint, spheres above and below the horizon, and two lights. Every camera
// scene includes it and adds only its camera.

background { rgb <0.4, 0.55, 0.8> }

light_source { <3, 9, -4> rgb 1 }
light_source { <-6, 4, 5> rgb 0.3 shadowless }

plane { y, -1
  pigment { checker rgb <0.9, 0.9, 0.85> rgb <0.25, 0.3, 0.35> }
  finish { ambient 0.12 diffuse 0.75 }
}

#declare Ring = finish { ambient 0.1 diffuse 0.7 phong 0.7 phong_size 40 }
sphere { <0.0000, 0, 4.0000>, 0.8 pigment { rgb <0.500, 0.950, 0.500> } finish { Ring } }
sphere { <2.0000, 0, 3.4641>, 0.8 pigment { rgb <0.725, 0.890, 0.846> } finish { Ring } }
sphere { <3.4641, 0, 2.0000>, 0.8 pigment { rgb <0.890, 0.725, 0.846> } finish { Ring } }
sphere { <4.0000, 0, 0.0000>, 0.8 pigment { rgb <0.950, 0.500, 0.500> } finish { Ring } }
sphere { <3.4641, 0, -2.0000>, 0.8 pigment { rgb <0.890, 0.275, 0.154> } finish { Ring } }
sphere { <2.0000, 0, -3.4641>, 0.8 pigment { rgb <0.725, 0.110, 0.154> } finish { Ring } }
sphere { <0.0000, 0, -4.0000>, 0.8 pigment { rgb <0.500, 0.050, 0.500> } finish { Ring } }
sphere { <-2.0000, 0, -3.4641>, 0.8 pigment { rgb <0.275, 0.110, 0.846> } finish { Ring } }
sphere { <-3.4641, 0, -2.0000>, 0.8 pigment { rgb <0.110, 0.275, 0.846> } finish { Ring } }
sphere { <-4.0000, 0, -0.0000>, 0.8 pigment { rgb <0.050, 0.500, 0.500> } finish { Ring } }
sphere { <-3.4641, 0, 2.0000>, 0.8 pigment { rgb <0.110, 0.725, 0.154> } finish { Ring } }
sphere { <-2.0000, 0, 3.4641>, 0.8 pigment { rgb <0.275, 0.890, 0.154> } finish { Ring } }

sphere { <0, 4.5, 3>, 1.2 pigment { rgb 0.9 } finish { ambient 0 diffuse 0.2 reflection 0.7 } }
sphere { <1.2, -0.59, 1.8>, 0.4 pigment { rgb <1, 0.3, 0.2> } finish { ambient 0.1 diffuse 0.8 } }
sphere { <-1.5, -0.49, -1.5>, 0.5 pigment { rgbt <1, 1, 1, 0.9> } finish { ambient 0 diffuse 0 reflection 0.1 }
  interior { ior 1.5 } }
