#version 3.7;
#declare M = mesh { triangle { <0,0,0>, <1,0,0>, <0,1,0> } triangle { <1,0,0>, <1,1,0>, <0,1,0> } }
camera { mesh_camera { 2 0 mesh { M } mesh { M translate z*0.01 } } location <0,0,-0.5> direction <0,0,1> }
sphere { <0.5,0.5,2>, 1 pigment { object { box { -0.5, 0.5 } rgb 1, rgb <1,0,0> } } }
plane { z, 5 pigment { image_pattern { gif "none.gif" } color_map { [0 rgb 0] [1 rgb 1] } } }
