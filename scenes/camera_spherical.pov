#version 3.7;
global_settings { assumed_gamma 1.0 max_trace_level 5 }

// The spherical camera: the whole sphere of directions, 360 degrees by 180.

#include "camera_world.inc"

camera {
  spherical
  location <0, 0.5, 0>
  look_at <0, 0.5, 1>
  angle 360 180
}
