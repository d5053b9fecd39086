#version 3.7;
camera { location <0,0,-4> look_at 0 }
light_source { <5,5,-5> rgb 1 -x }
mesh2 { vertex_vectors { 3, <0,0,1>, <1,0,1>, <0,1,1> } normal_vectors { 2, y, z } face_indices { 1,! <0,1,2> } normal_indices { 1, <0,1,1> } }
smooth_triangle { <0,0,2>, <0,0,-1>, <1,0,2>, <0,0,-1>, <0,1,2>, <1.1,0,-1> }
triangle { <0,0,3>, <1,0,3>, <0,1,3> pigment { rgbf 0.5 } }
