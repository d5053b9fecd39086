#version 3.7;
global_settings { }
light_source { <3,5,-4> rgb 1  }
light_source { <3,5,-4> rgb 1z } plane { y, -1 pigment { checker rgb 1, rgb <0.2,0.3,0.8> } } sphere { <0,0,3>, 1 }
light_source { <3,5,-4> rgb 1  }
light_source { <3,5,-4> rgb 1z } plane { y, -1 pigment { checker rgb 1, rgb <0.2,0.3,0.8> } } sphere { <0,0,3>, 1 pigment { rgb <1,0.3,0.2> } finish { phong 0.5 } } #version 3.7;//maÿ>