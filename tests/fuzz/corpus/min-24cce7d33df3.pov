#version 3.7;
global_settings { assumed_gamma 1.0 }
camera { perspective location <0,0.5,-5> look_at <0,0,0> angle 70 sky <0.3,1,0> }
light_source { <3,5.-4> rgb 1 } plane { y, -1 pigment { checker rgb 1, rgb <0.2,0.3,0.8> } } sphere { <0,0,3>, 1 pigment { rgb <1,0.3,0.2> } } sphere { 0, 20 pigment { checker rgb <0.5,0.4,0.3>, rgb <00.3,0.1,0.2,0.1> scale 3 } finish { ambient 0.6caustics 0.2 } } 
