#version 3.7;
global_settings { assumed_gamma 1.0 max_trace_level 12 adc_bailout 0.02 }

// A closed box of mirrors around the camera. The side walls reflect 95 %, so rays bounce
// between them until max_trace_level (12) ends them in black; the front and back walls
// reflect 55 %, so their rays fall below adc_bailout (0.02) after seven bounces and stop
// early. A lamp-like sphere casts no shadow.
// The box is 400 x 300 x 600 units: POV-Ray ignores hits closer than 1e-4 to a ray's
// origin, so near the box's edges a reflected ray passes through the adjacent wall; at this
// size that band is far below a pixel. Every plane is written so that the camera lies
// outside its half-space.

#declare S = 100;

camera {
  location <-0.6, 1.5, -2.5> * S
  look_at <0.4, 1.2, 2> * S
  right x * image_width / image_height
  angle 70
}

background { rgb <1, 0, 1> }   // never seen: the box is closed

light_source { <0, 2.6, 0> * S rgb 1 }

#declare Side = finish { ambient 0.02 diffuse 0.05 reflection 0.95 }
#declare Ends = finish { ambient 0.05 diffuse 0.3 reflection 0.55 }

plane { x, -2 * S pigment { rgb <0.9, 0.95, 1> } finish { Side } }
plane { -x, -2 * S pigment { rgb <1, 0.95, 0.9> } finish { Side } }
plane { -z, -3 * S pigment { rgb <0.7, 0.8, 1> } finish { Ends } }
plane { z, -3 * S pigment { rgb <1, 0.8, 0.7> } finish { Ends } }
plane { y, 0
  pigment { checker rgb <0.8, 0.2, 0.2> rgb <0.9, 0.9, 0.85> scale 0.5 * S }
  finish { ambient 0.1 diffuse 0.7 reflection 0.2 }
}
plane { -y, -3 * S pigment { rgb 0.9 } finish { ambient 0.3 diffuse 0.6 } }

sphere { <0.5, 0.6, 1.2> * S, 0.6 * S pigment { rgb <0.2, 0.5, 0.9> } finish { diffuse 0.6 phong 0.8 phong_size 60 } }
sphere { <-0.9, 0.35, 0.6> * S, 0.35 * S pigment { rgb <0.95, 0.8, 0.2> } finish { diffuse 0.5 reflection 0.3 } }
sphere { <0, 2.25, 0> * S, 0.2 * S pigment { rgb 1 } finish { ambient 0 diffuse 0 emission 1 } no_shadow }
