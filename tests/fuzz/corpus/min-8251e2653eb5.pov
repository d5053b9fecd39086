#version 3.7;
global_settings { assumed_gamma 1.0 }
camera { location <0,1.5,-4> look_at <0,0.5,0> right x*40/30 up y }
light_source { <5,8,-6> rgb 1 }
plane { y, 7 pigment { checker rgbf <0.9,1,0.9,0.8> } interior { ior 1.5 } finish { phong 1 } }
triangle { <-2,0,1>, <-1,2,1>, <-0.5,0,0.5> pigment { rgb <0.2,0.9,0.3> image_width} }
