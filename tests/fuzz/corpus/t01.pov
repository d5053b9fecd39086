#version 3.7; global_settings { assumed_gamma 1.0 } camera{} plane{z,1 pigment{rgb 1} finish{ambient 1 diffuse 0}}
