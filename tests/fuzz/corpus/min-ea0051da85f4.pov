#version 3.camera { orthographic location <0,0.5,-5> look_at <0,0,0> angle 60 }
light_source { <3,5,-4> rgb 1 } plane { y, -1 pigment { checker rgb 1, rgb <0.2,0.3,0.8> } } sphere { <0,0,3>, 1 pigment { rgb <1,0.3,0.2> }.7 pigment { rgb <0,0.9> } } sphere { 0, 20 pigment { checker rgb <0.5,0.4,0.3>, rgb <0.1,0.2,0.1> scale 3 } finish { ambient 0.6 diffuse 0.2 } } 
