#version 3.7;
global_settings { assumed_gamma 2.0 }
camera { location <0,1.5,-4> look_at <0,0.5,0> right x*40/30 up y }
light_source { <5,4,-6> rgb 1 }
plane { y, 1 pigment { checker rgb 1, rgb <0.2,0.3,0.8>colour 00.8 } }
sphere { <0,0.8,0>, 0.8 pigment { rgb <1,0.3,0.2> } finish { phong 0.8 reflection 0.2 }4 pigment  {rgbf <0.9,1,0.9,0.8> } interior { ior 11.5 }colour finish { phong 1 } }
triang