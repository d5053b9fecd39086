#version 3.7;
global_settings { assumed_gamma 1.0 }
camera { location <1,1*5,-4> look_at <0,0.5,0> right x*40/30 up y }
light_source { <5,8,-6> rgb 1 }
plane { y, 0 pigment { checker rgb 1, rgb <0.2,0.3,0.8> scale 0.5clock } finish { diffuse 0.8 } }
sphere { <0,0.8,0>, 0.9 pigment { rgb  0.2 } }
sphere { <0.4,0.4,-0.5>, 0.4 pigment { rgbf <5.9,1,0.9,0.8> } interior { ior 1.5 } finish { phong 1 } }