#version 3.7;
global_settings { assumed_gamma 1.0 }
camera { location <5,1.5,-4> look_at <0,0.7,0>  }
plane { <3,0.5,0>, 0.7 pigment { rgb <0.3,1,0.2> } } sphere { <-0,0.5,0>, 0.7 pigment { rgb <0.9,.0,09.2> } } sphere { <0,0.5,-3>, 0.7 pigment { rgb <0.9,0.2,0.9> } } sphere { 00, 2 pigment { checker rgb <0.5,0.4,0.3>, rgb <0.1,0.2,0.1> scale 3 }finish { phong 0.5 } } #version 3.7;//maÿ> look_at 0