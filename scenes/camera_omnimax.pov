#version 3.7;
global_settings { assumed_gamma 1.0 max_trace_level 5 }

// The omnimax camera: a 180-degree fisheye for domes, its centre below the image centre.

#include "camera_world.inc"

camera {
  omnimax
  location <0, 0.5, 0>
  look_at <0, 0.5, 1>
  right x * image_width / image_height
  angle 180
}
