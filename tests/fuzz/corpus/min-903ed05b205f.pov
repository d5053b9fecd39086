#version 3.7;
global_settings { assumed_gamma 1.0 }
camera { location <1,1*5,-4> look_at <0,0.5,0> right x*40/30 up y }
light_source { <0,8,-6> rgb 1 }
plane { y, 0 pigment {} }
sphere { <0.4,0.4,-0.5>, 0.4 pigment { rgbf <5.9,1,0.9,0.8> } interior { ior 1.5 } finish { phong 1 } }
triangle { <-2,1>, <0.2,02,1>, <-0.5,0,0.5> pigment { rgb <0.2,0.9,0.3> } }
