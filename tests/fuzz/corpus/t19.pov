camera { location <0,0,-5> look_at 0 right x up y } background{rgb <.2,.4,.6>} plane{z,1 pigment{rgbft <.5,.5,.25,.6,.3>} finish{ambient 1 diffuse 0}}
