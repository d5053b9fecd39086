#version 3.7;
global_settings { assumed_gamma 1.0 max_trace_level 5 }

// cylinder 1: a vertical cylinder seen from a fixed point.

#include "camera_world.inc"

camera {
  cylinder 1
  location <0, 0.5, 0>
  look_at <0, 0.3, 1>
  right x * image_width / image_height
  angle 170   // not 180: rays along the horizon at exactly 90 degrees would meet the
              // floor beyond POV-Ray's 1e7 distance limit, which rt does not have
}
