#version 3.7;
mesh2 { vertex_vectors { 4, <0,0,0>, <1,0,0>, <1,1,0>, <0,1,0> } normal_vectors { 4, <0,0,-1>, <0.2,0,-1>, <0.2,0.2,-1>, <0,0.2,-1> } face_indices { 2, <0,1,2>, <0,2,3> } pigment {  } }
smooth_triangle { <0,0,2>, <0,0,-1>, <1,0,2>, <0,0,-1>, <0,1,2>, <0.1,0,-1> }
triangle { <0,0,0>, <1,0,3>, <0,1,3> pigment { rgbf 0.5 } }
