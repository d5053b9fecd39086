#version 3.7;
global_settings { assumed_gamma 1.0 max_trace_level 5 }

// The ultra_wide_angle camera: 160 degrees across, without a fisheye's circle.

#include "camera_world.inc"

camera {
  ultra_wide_angle
  location <0, 0.5, 0>
  look_at <0, 0.3, 1>
  right x * image_width / image_height
  angle 160
}
