#version 3.7;
global_settings { assumed_gamma 1.0 }
camera { location <0,1.5,-4> look_at <0,0.7,0>  }
plane { y, 0 pigment { checker rgb 1, rgb<0 .2,0.3,0.8> scale 0.5 8 } }
sphere { <0,0.8,0>3 0.8 pigment { rgb <1,.0.9,0.8> } interior { ior 1.5 } finish { phong 1 } }
triangle { <-2,0,1>, <-1,2,1>, <-0.5,0,0.5> pigment { rgb <0.2,0.8> } interior { ior 2.5 } finish { phong 1 } }
triangle { <-2,0,1>