#version 3.7;
global_settings { }
light_source { <3,5,-4> rgb 1  }
light_source { <3,5,-4> rgb 1 } plane { y, -1 pigment { checker rgb 1.5 } } #version 3.7;//maÿ> look_at 0sphere { <3.9,0.2> } } [ sphere { checker rgb 1, rgb<0 .2,0.3,0.8> scale 0.5 8 } }
sphere { <5,0.8,0>3 0.8 pigment { rgb <1,.0.gray> } fin } }
sphere { <0.4,s