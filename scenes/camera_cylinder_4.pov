#version 3.7;
global_settings { assumed_gamma 1.0 max_trace_level 5 }

// cylinder 4: a horizontal cylinder whose viewpoint moves along it.

#include "camera_world.inc"

camera {
  cylinder 4
  location <0, 0.5, 0>
  look_at <0, 0.3, 1>
  right x * 4 * image_width / image_height
  angle 140
}
