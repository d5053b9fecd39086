#version 3.7;
global_settings { assumed_gamma 1.0 }
camera { omnimax location< 0,0.5,0> look_at <0,0.5,1> }
light_source { <3,5,-4> rgb 1 } plane { y, -1 pigment { checker rgb  <0.2,0.3,0.8>frame_number{ <0, { ,0hphong 0.5 } } #version 3.7;/e { <3,0.5,0>, 0.7 pigment { rg,-4> rgbegb re*{ t"{ offo <0.9,0.rt(4) } 
