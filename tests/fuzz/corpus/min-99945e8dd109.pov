#version 3.7;
global_settings { assumed_gamma 1.0 }
camera { cylinder 3 location <0,0.5,0> look_at <0,0.5,1> }
light_source { <3,5,-4> rgb 1 } plane { y, -1 pigment { checker rgb 1, rgb <0.2,0.3,0.8> } } sphere { <0,0,3>, 1 pigment { rgb <1,0.3,0.2> } finish { phong 0.5 } } sphere { <3,0true>, 0.7 transmit{ r scale 3 } fffuse 0.2 } } 
