#version 3.7;
global_settings { assumed_gamma 1.0 max_trace_level 6 }

// One sphere per finish term, on a checkered floor in front of a wall. Row by row (the
// back row first): ambient, diffuse, brilliance, emission / phong, phong + metallic,
// specular, specular + metallic / reflection, fresnel reflection, reflection falloff and
// exponent, metallic reflection / filter, transmit, refraction, conserve_energy.
// The key light fades with distance; the fill light is shadowless.

camera {
  location <0, 11, -10.5>
  look_at <0, 0.4, 0.3>
  right x * image_width / image_height
  angle 44
}

background { rgb <0.05, 0.07, 0.12> }

light_source { <-6, 9, -7> rgb 1.6 fade_distance 9 fade_power 2 }
light_source { <7, 5, -4> rgb 0.25 shadowless }

plane { y, 0
  pigment { checker rgb 0.75 rgb 0.2 }
  finish { ambient 0.08 diffuse 0.7 }
}
// written as -z, -5 so that the camera lies outside the plane's half-space: POV-Ray puts the
// planes that contain the camera on its rays' interior list, which changes its Fresnel
// reflection on transparent objects (rt does not, and both agree for this orientation)
plane { -z, -5
  pigment { checker rgb <0.3, 0.5, 0.7> rgb <0.6, 0.75, 0.85> scale 1.5 translate <0.3, 0, 0> }
  finish { ambient 0.1 diffuse 0.6 }
}

#declare Base = pigment { rgb <0.85, 0.35, 0.15> }
#declare X0 = -3.3; #declare DX = 2.2;

// row 3 (back)
sphere { <X0 + 0 * DX, 0.8, 3.3>, 0.8 pigment { Base } finish { ambient 0.6 diffuse 0 } }
sphere { <X0 + 1 * DX, 0.8, 3.3>, 0.8 pigment { Base } finish { ambient 0 diffuse 0.9 } }
sphere { <X0 + 2 * DX, 0.8, 3.3>, 0.8 pigment { Base } finish { ambient 0 diffuse 0.9 brilliance 5 } }
sphere { <X0 + 3 * DX, 0.8, 3.3>, 0.8 pigment { Base } finish { ambient 0 diffuse 0.3 emission 0.5 } }
// row 2
sphere { <X0 + 0 * DX, 0.8, 1.2>, 0.8 pigment { Base } finish { diffuse 0.6 phong 0.9 phong_size 30 } }
sphere { <X0 + 1 * DX, 0.8, 1.2>, 0.8 pigment { Base } finish { diffuse 0.6 phong 0.9 phong_size 30 metallic } }
sphere { <X0 + 2 * DX, 0.8, 1.2>, 0.8 pigment { Base } finish { diffuse 0.6 specular 0.8 roughness 0.02 } }
sphere { <X0 + 3 * DX, 0.8, 1.2>, 0.8 pigment { Base } finish { diffuse 0.6 specular 0.8 roughness 0.005 metallic 0.7 } }
// row 1
sphere { <X0 + 0 * DX, 0.8, -0.9>, 0.8 pigment { rgb 0.2 } finish { diffuse 0.3 reflection 0.6 } }
sphere { <X0 + 1 * DX, 0.8, -0.9>, 0.8 pigment { rgb 0.1 }
  finish { diffuse 0.2 reflection { 0.02, 1 fresnel } } interior { ior 1.6 } }
sphere { <X0 + 2 * DX, 0.8, -0.9>, 0.8 pigment { rgb 0.1 }
  finish { diffuse 0.2 reflection { 0.05, 0.9 falloff 3 exponent 0.6 } } }
sphere { <X0 + 3 * DX, 0.8, -0.9>, 0.8 pigment { rgb <0.9, 0.7, 0.2> }
  finish { ambient 0 diffuse 0.1 reflection { 0.8 metallic } specular 0.6 roughness 0.01 } }
// row 0 (front)
sphere { <X0 + 0 * DX, 0.8, -3>, 0.8 pigment { rgbf <0.3, 0.9, 0.4, 0.8> } finish { diffuse 0.3 } }
sphere { <X0 + 1 * DX, 0.8, -3>, 0.8 pigment { rgbt <0.3, 0.4, 0.9, 0.7> } finish { diffuse 0.3 } }
sphere { <X0 + 2 * DX, 0.8, -3>, 0.8 pigment { rgbft <0.95, 0.95, 1, 0.3, 0.65> }
  finish { ambient 0 diffuse 0.05 phong 0.8 phong_size 90 } interior { ior 1.5 } }
sphere { <X0 + 3 * DX, 0.8, -3>, 0.8 pigment { rgbt <1, 0.9, 0.8, 0.9> }
  finish { ambient 0 diffuse 0.1 reflection { 0.1, 0.9 fresnel } conserve_energy }
  interior { ior 1.45 } }
