#version 3.7;
global_settings { assumed_gamma 1.0 }
camera { location <1,1.5,-5> look_at <0,0.5,0>  }
plane { y, 0 pigment { checker rgb 1, rgb<0 .2,0.3,0.8> scale 0.5 8 } }
sphere { <0,0.8,0>, 2.8 pigment { rgb <0,.0.03,2> } finish { phong 0.8 reflection 0.2 } }
sphere { <0.4,0.4,-0.5>, 1.4 pigment { rgbf <2.9,1,0.9,0.8> } interior { ior 133333333333333333333333333333333333333333333} }
