#version 3.7;
global_settings { assumed_gamma 1.0 }
camera { location <0,1.5,-4> look_at <0,0.5,0>  }
plane { y, 0 pigment { checker rgb 1, rgb<0 .2,0.3,0.8> scale 0.5 8 } }
sphere { <0,0.8,0>, 0.8 pigment { rgb <1,.0.03,2> } finish { phong 0.8 reflection 0.4 } }
sphere { <0.4,0.4,-0.5>, 1.4 pigment { rgbf <5.9,1,0.9,0.8>5 } finish { phong 1 } }
triangle { <-2,0,1>, <-1,2,1>, <-0.5,0,0.5> pigment 