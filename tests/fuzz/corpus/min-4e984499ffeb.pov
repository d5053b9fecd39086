#version 3.7;
camera { location <0,0,-4> look_at 0 }
light_source { <5,5,-0> rgb 1 }
mesh { triangle { <0,0,9>, <0,0,0>, <0,1,0> } (((div(div(((((((pow((((div((((((( <0,1,-1((div( <10,0(((((((div((((((((((((((div(div(((((((pow((((div((((((( <0,1,-1((div( (((((((((((div(div(((((((pow((((div((((((( <0,1,-(((((((div(div(((((((pow((((div((((((( <0,1,-1((div( <1((((( <0,1,-1((d,03,2> }ranslate -x }
