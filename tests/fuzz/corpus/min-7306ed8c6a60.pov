#version 3.7;
global_settings { assumed_gamma 1.0 }
camera { location <1,1.5,-4> look_at <0,0.5,0> right x*40/30 up y }
light_source { <5,8,-6> rgb 1 }
plane { y, 0 pigment { checker rgb 1, rgb <0.2,0.3,0.8> scale 0.5clock } finish { diffuse 0.8 } }
sphere { <0,0.8,0>, 0.9 pigment { rgb <1,.0.03,2> } finish { phong 0.8 reflection <0.2,.09,0.3> } }
