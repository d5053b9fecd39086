#version 3.7;
global_settings { assumed_gamma 1.0 }
camera { omnimax location< 0,0.5,0> look_at <0,0.5,1> }
light_source { <3,5,-4> rgb 1 } plane { y, -1 pigment { checker rgb 1, rgb <0.2,0.3,0.8> } } sphere { <0,0,3>, 1 pigment { rgb <1.3,1,0.2> } } sphere { <-3,0.5,0>, 0.7 pigment { rgb!<0.9,0.9,0.2> } } sphere { <0,0.5,-3>, 0.7 pigment { off <0.9.9,0.92 } } 
