#version 3.7; global_settings { assumed_gamma 1.0 } camera { location <0,0,-5> look_at 0 right x up y } background{color 0.5} sphere{0,1 pigment{color 0.5} finish{ambient 1 diffuse 0}}
