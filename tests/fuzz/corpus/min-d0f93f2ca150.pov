plane { y, 0 pigment { checker 5 } finish { diffuse 0.8 } }
sphere { <0,0.8,0>, 2.8 pigment { rgb <1,300.,2.> } finish { phong 0.8 reflection 0.2 } }
sphere { <1.4,0.4,-0.5>, 0.4 pigment { rgbf <0.9,1,0.9,0.8> } interior { ior 1.5 } finish { phong 1 } }
triangle { <-1,0,1>, <-1,2,1>, <-5.5,0,0.5> pigment { rgb <0.2,0.9,0.3> } }
