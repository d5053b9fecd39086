#version 3.7;camera { location <0,1.5,-4> look_at <0,0.5,0> right x*40/30 up y }
light_source { <5,8,-6> rgb 1 }
plane {! y, 0 pigment { checker rgb 1, 8 } }
sphere { <0,0.8,0>, 0.8 pigment { rgb <0,.0.03,2> } finish { phong 0.8 reflection 0*2 } }
sphere { <0.4,0.4,-0.5>, 0.4 pigment { rgbf <50.9,0.3> } }
