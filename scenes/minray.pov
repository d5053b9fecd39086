#version 3.7;
global_settings { assumed_gamma 1.0 max_trace_level 3 adc_bailout 0 ambient_light rgb 0.02 }

// Paul Heckbert's business-card ray tracer (minray, 1987): five spheres, two of them big
// glowing lights behind the camera. The card's coordinates (x right, y forward, z up) are
// written here as POV-Ray's (x, z, y); each card term becomes a finish term as
// examples/minray.c explains: kd -> ambient and diffuse, ks -> reflection, kl -> emission
// and a point light at the centre, kt -> transmit, and ior = 1 / ir. Ambient, diffuse and
// emission are divided by the opacity 1 - kt, because POV-Ray scales them by it.

camera {
  location <0, 0, 0>
  direction z * 0.5 / tan(radians(12.5))   // the card's 25 degrees, here across the height
  up y
  right x * image_width / image_height
}

background { rgb 0.02 }

// glass: kd 0.05, ks 0.2, kt 0.85, ir 1.7
sphere { <0, 0.5, 6>, 0.9
  pigment { rgbt <1, 1, 1, 0.85> }
  finish { ambient 0.05 / 0.15 diffuse 0.05 / 0.15 reflection 0.2 }
  interior { ior 1 / 1.7 }
}
// orange: kd 0.7, ks 0.3, kl 0.05
sphere { <-1, -0.5, 8>, 1
  pigment { rgb <1, 0.5, 0.2> }
  finish { ambient 0.7 diffuse 0.7 reflection 0.3 emission 0.05 }
  no_shadow
}
light_source { <-1, -0.5, 8> rgb 0.05 * <1, 0.5, 0.2> }
// cyan mirror: kd 0.3, ks 0.7
sphere { <1, -0.5, 8>, 1
  pigment { rgb <0.1, 0.8, 0.8> }
  finish { ambient 0.3 diffuse 0.3 reflection 0.7 }
}
// the two lights: kl 0.6 and 0.5
sphere { <3, 15, -6>, 7
  pigment { rgb <1, 0.8, 1> }
  finish { ambient 0 diffuse 0 emission 0.6 }
  no_shadow
}
light_source { <3, 15, -6> rgb 0.6 * <1, 0.8, 1> }
sphere { <-3, 12, -3>, 5
  pigment { rgb <0.8, 1, 1> }
  finish { ambient 0 diffuse 0 emission 0.5 }
  no_shadow
}
light_source { <-3, 12, -3> rgb 0.5 * <0.8, 1, 1> }
