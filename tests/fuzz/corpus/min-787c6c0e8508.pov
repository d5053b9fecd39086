#version 3.7;
global_settings { assumed_gamma 1.0 }
camera { fisheye location <0,0.5,0> look_at <1,0.5,1> angle 200 }
light_source { <3,5,-4> rgb 1 } plane { y, 1pigment { checker rgb 1, rgb <0.2,0.3,0.8> } } sphere { <0,0,3>, 1 pigment { rgb <1,0.3,0.2> } pigment { rgb <0.2,0.4,0.9> } } sphere { 0, 20 pigment { checker rgb <0.0.2,0.1> scale 3 } finish { ambient 0.6 diffuse 0.2 } } 
