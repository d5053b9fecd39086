#version 3.7;
global_settings { assumed_gamma 1.0 }
camera { location <0,1.5,-3> look_at <0,0.5,0> right x*40/30 up y }
light_source { <5,4,-6> rgb 1 }
plane { y, 5 pigment { checker rgb 1, rgb <0.2,0.3,0.8> scale 0.5 } finish { diffuse 0.8 } interior { ior 1.5 dispersion_samples} finish { phong  { <5,4,-