#version 3.7;
global_settings { assumed_gamma 1.0 max_trace_level 16 adc_bailout 0.002 }

// Glass inside glass: a ball with an air bubble (total internal reflection on the bubble's
// rim, seen from inside the denser glass), a diamond-like core inside a glass shell (the
// ior ratio changes at each boundary), a tinted ball whose interior fades light with
// distance. No two boundaries touch. (Closed meshes with an interior are in bunny.pov.)

camera {
  location <0, 2.4, -7.5>
  look_at <0, 0.9, 0>
  right x * image_width / image_height
  angle 48
}

background { rgb <0.55, 0.65, 0.8> }

light_source { <-5, 9, -6> rgb 1 }
light_source { <6, 4, -5> rgb 0.3 }

plane { y, 0
  pigment { checker rgb <0.12, 0.12, 0.14> rgb <0.9, 0.88, 0.8> scale 0.6 }
  finish { ambient 0.1 diffuse 0.8 }
}
// -z, -6 keeps the camera outside the plane's half-space (see finish_gallery.pov)
plane { -z, -6
  pigment { checker rgb <0.8, 0.3, 0.2> rgb <0.95, 0.9, 0.7> scale 0.5 }
  finish { ambient 0.15 diffuse 0.7 }
}

#declare Clear = finish { ambient 0 diffuse 0 phong 0.7 phong_size 150 reflection { 0, 1 fresnel } conserve_energy }
// The inner bodies reflect a constant 5 %: with Fresnel reflection on a transparent object
// inside another, POV-Ray's internal reflections inside the inner object vanish (they
// reappear when the enclosing object is removed, even an enclosing object of ior 1), so
// that case is left out of the comparison.
#declare Inner = finish { ambient 0 diffuse 0 phong 0.7 phong_size 150 reflection 0.05 }

// ball with an off-centre air bubble
sphere { <-2.2, 1.2, 0.5>, 1.2 pigment { rgbt <1, 1, 1, 1> } finish { Clear } interior { ior 1.5 } }
sphere { <-2.0, 1.35, 0.35>, 0.6 pigment { rgbt <1, 1, 1, 1> } finish { Inner } interior { ior 1.0 } }

// glass shell around a dense core
sphere { <0.5, 1.0, -0.6>, 1.0 pigment { rgbt <1, 1, 1, 1> } finish { Clear } interior { ior 1.33 } }
sphere { <0.5, 1.0, -0.6>, 0.55 pigment { rgbf <1, 0.85, 0.9, 1> } finish { Inner } interior { ior 2.4 } }

// absorbing glass: the interior fades light to its colour with distance
sphere { <2.7, 0.9, 1.0>, 0.9 pigment { rgbt <1, 1, 1, 1> } finish { Clear }
  interior { ior 1.5 fade_distance 0.6 fade_power 1001 fade_color <0.2, 0.6, 1> } }
