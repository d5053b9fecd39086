#version 3.7;
global_settings { assumed_gamma 1.0 max_trace_level 5 }

// The orthographic camera: parallel rays over the area that right and up span.

#include "camera_world.inc"

camera {
  orthographic
  location <0, 6, -9>
  look_at <0, 0, 0>
  right x * 11 * image_width / image_height
  up y * 11
}
