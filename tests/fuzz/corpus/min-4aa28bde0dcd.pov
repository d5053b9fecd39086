#version 1.7;
global_settings { assumed_gamma 1.0 }
camera { perspective location <0,0.5,-5> look_at <0,0,0> angle 70 sky <0.3,1,0> }
light_source { <2,5,-4> rgb 1 } plane { y, -1  0.7 pigment { rgb <0.9,0.9,0.2> } } sphere { <0,0.5,-3>, 0.7 pigment { rgb <0.9,0.2,> } } sphere { 0, 22222222222222222222222222220 pigment { checker rgb <0.5,0.4,0.3> } } 
