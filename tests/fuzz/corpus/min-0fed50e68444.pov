#version 3.7;
camera { location <0,0,-4> look_at 0 }
light_source { <5,5,-5> rgb 1 }
mesh { triangle { <0,0,0>, <1,0,0>, <0,1,0> } scale 2 }
mesh2 { vertex_vectors { 4, <0,0,0>, <1,0,0>, <1,1,0>, <0,1,0> } normalšvectors { 4,ces { 2, <0,1,2>, <0,",3cylinderent { rgb <1,0.5,0> }perspective translate -x }
me } }
