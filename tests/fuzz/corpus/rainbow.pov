#version 3.7;
camera { location <0,1,-5> look_at 0 }
background { rgb <0.3,0.4,0.6> }
rainbow { angle 42.5 width 5 distance 1e7 direction <-0.2,-0.2,1> up y arc_angle 120 falloff_angle 60
  color_map { [0 rgbf <1,0,1,1>] [0.5 rgbf <0,1,0,0.8>] [1 rgbf <1,0,0,1>] } }
fog { distance 30 rgb 0.5 }
plane { y, -1 pigment { rgb 1 } }
