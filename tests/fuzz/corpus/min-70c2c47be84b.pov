#version 3.7;
global_settings { assumed_gamma 1.0 }
camera { spherical location <0,0.5,0> look_at <0,0.5,1> angle 300, 120 }
light_source { <3,5,-4> rgb 1 } plane { y, -1 pigment { rgb <0.9,0.92,0.9,0.9> } } sphere { 0, 20 pigment { checker rgb <0.5,0.4,0.3>, rgb <0.1,0.2,0.1> scale 3 } finish { ambient 0.6 diffuse 0.2 } } 
