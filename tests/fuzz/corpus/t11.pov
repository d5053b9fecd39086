#version 3.7; global_settings { assumed_gamma 1.0 } camera { location <0,0,-5> look_at 0 right x up y } background{rgb <.2,.4,.6>} plane{z,1 pigment{rgb 1} finish{ambient 0 diffuse 0 reflection 0.5}}
