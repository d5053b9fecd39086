#version 3.7;
camera { location <5,0,-4> look_at 0 }
light_source { <5,5,-5> rgb 1 }
mesh { triangle { <0,0,0>, <1,0,0>, <0,1,0> } smooth_triangle { <1,0,0>, <0,0,-1>, <0,1,0>, <0.5,0.5,-1>, <0,1,0>, <-0.35,0> } translate -x }
mesh2 { vertex_vectors { 3, <0,0,1>, <1,0,1>, <0,1,1> } normal_vectors { 2, y, z } face_indices { 1, <0,1,2> } normal_indices { 1, <0,1,1> } }
smooth_trianrgbf 0.5 } }
