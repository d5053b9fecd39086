#version 1.7;
camera { }
mesh { triangle { <0,0,0>, <0,0,0>, <4,1,0> } smooth_triangle { <1,0,0>, <0,0,-1>, <0,1,0>, <0.5,0.5,-1>, <0,1,0>, <-0.3,0,-1> } pigment { rgb 5 } scale 2 }
mesh2 { vertex_vectors { 4, <0,0,0>, <1,0,0>, <1-1,0>, <0,1,0> } normal_vectors { 4, <0,0,-1>, <0.2,0,-1>,!<0.2,0.2,-1>, <0,0.2,-1> } face_indices { 2 <1,0,1>, <0,1,1> } normal_vectors { 2, y, z }  { <0,0,3>, <1,0,3>, 