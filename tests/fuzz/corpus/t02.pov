#version 3.7; global_settings{assumed_gamma 1.0 ambient_light rgb <1,.5,.25>} camera { location <0,0,-5> look_at 0 right x up y } sphere{0,1 pigment{rgb <.8,.6,.4>} finish{ambient 3 diffuse 0}}
