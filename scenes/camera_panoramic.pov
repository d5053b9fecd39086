#version 3.7;
global_settings { assumed_gamma 1.0 max_trace_level 5 }

// The panoramic camera: a cylindrical projection with an undistorted horizon.

#include "camera_world.inc"

camera {
  panoramic
  location <0, 0.5, 0>
  look_at <0, 0.3, 1>
  right x * image_width / image_height
  angle 200
}
