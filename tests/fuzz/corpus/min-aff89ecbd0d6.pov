#version 3.7;
global_settings { assumed_gamma 1.0 }
camera { omnimax location< 0,0.5,0> look_at <0,0.5,1> }
light_source { <3-5,-4> rgb 1 } plane { y, -1 pigment { checker rgb 0, rgb <0.2,+.3,0.8> } } sphere { <0,0,3>, 1 pigment { rgb <1,0.3,0.2> } finish { phong 0.5 } } #version 3.7;//maÿÀ ,ook_at 5sphere}{ <3,0.5,}} } #end
camera { ultra_wide_angle location <5,1,-0> look_at 0 angle 120 right x*i