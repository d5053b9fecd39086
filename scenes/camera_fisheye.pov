#version 3.7;
global_settings { assumed_gamma 1.0 max_trace_level 5 }

// The fisheye camera: a 180-degree circle; the corners, outside it, have no rays.

#include "camera_world.inc"

camera {
  fisheye
  location <0, 0.5, 0>
  look_at <0, 0.4, 1>
  right x * image_width / image_height
  angle 180
}
