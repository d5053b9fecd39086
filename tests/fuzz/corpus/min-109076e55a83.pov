#version 3.7;
mesh2 { vertex_vectors { 4, <0,0,0>, <1,0,0>, <1,1,0>, <0,1,0> } normal_vectors { 4, <0,0,-1>, <0.2,0,-1>, <0.2,0.2,-1>, <0,0.2,-1> } face_indices { 2, <0,1,2>, <0,2,3> } pigment { rgb <1,0.5,0> } translate -x }
mesh2 { vertex_vectors { 3, <0,0,1>, <1,0,1>, <0,1,1> } normal_vectors { 2, y, z } face_indices { 1, <0,1,2> } normal_indices { 1, <0,1,1> }  vertex_vectors { 4, <0,0,0>, <1,