#version 3.7;

#local C = rgbft <2, 0.5, 0.25, 0.1, 0.2>;
#declare P = pigment { checker color red 1 green 0.2, rgb 0.3 scale <2,1,1> translate 0.5*x }
#declare F = finish { ambient 0.2 diffuse albedo 0.7 brilliance 2 phong 0.5 phong_size 30 specular albedo 0.3 roughness 0.02 metallic reflection { 1.1, 0.5 fresnel  0.2, r¨5  0