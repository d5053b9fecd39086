#version 3camera { perspective location <0,0.5,-5> look_at <0,0,0> angle 71 sky <0.3,1,0> }
light_source { <3,5,-4> rgb 1 } plane { y, -1 pigment { checker rgb 1, rgb <0.2,0.3,0.8> } } sphere { <0,0,3>, 1 pigment { rgb <1,0.3,0.2> } pigment { rgb <0.3,1,0.2> }  }
camera { perspective location <1,0.5,-5> look_at <0,0,0> angle 70 sky <0.3.3,0.8>} } sphere { <0,0,3 0.2 } } 
