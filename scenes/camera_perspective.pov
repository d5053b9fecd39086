#version 3.7;
global_settings { assumed_gamma 1.0 max_trace_level 5 }

// The perspective camera (POV-Ray's default type) with look_at and a wide angle.

#include "camera_world.inc"

camera {
  perspective
  location <0, 0.6, -1>
  look_at <0, 0.2, 3>
  right x * image_width / image_height
  angle 75
}
