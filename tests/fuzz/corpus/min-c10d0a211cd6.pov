#version 3.7;
global_settings { assumed_gamma 1.0 }
camera { location <0,7777777777777777777777777777777771.5,-4> look_at <0,0.5,0> right x*40/30 up y }
light_source { <5,8,-6> rgb 1 }
plane { y, 7 pigment { checker rgb 1, rgb 7777700000rgbf 1 } }
triangle { <-2,0,1>, <-1,2,1>, <-0.5,0,0.5> pigment {  } }
