#version 3.7;
camera { location <0,3,-6> look_at 0 }
light_source { <-5,8,-3> rgb 0.5 }
#declare G = light_group { light_source { <4,6,0> rgb <1,0.5,0.3> } sphere { 0, 1 pigment { rgb 1 } } global_lights on }
object { G translate x }
object { G rotate y*40 }
plane { y, -1 pigment { rgb 1 } }
light_source { <0,4,-1> rgb 1 projected_through { sphere { <0,2,0>, 0.5 } } }
