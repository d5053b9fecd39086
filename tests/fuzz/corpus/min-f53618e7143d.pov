#version 2.7;
global_settings { assumed_gamma 1.0 }
camera { fisheye location <0,0.5,0> look_at <1,0.5,1> angle 200 }
light_source { <3,5,-4> rgb 1 }sphere { <3,0.5,0>, 0.7 pigment { rgb <0.3,1,0.2> } } sphere { <-8,0.5,0>, 0.7 pigment { rgb <0.9,0.9,0.2> } } sphere { <0,4,0>, 0.7 pigment { rgb <0.2,0.9,0.9> tan sphere { 0, 20 pigment { checker rgb <0.5,0.4,0.3>, rgb <0.1,0.2,0.1> nish { ambient 0