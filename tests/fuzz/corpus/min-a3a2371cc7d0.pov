#version 3.7;
global_settings { assumed_gamma 1 max_trace_level 8 adc_bailout 0.01 ambient_light rgb <1,0.9,0.8> }
#declare R = + x - 2*y;
#macro C = rgbale <2,1, translate 0.5*x }
#dec}
#elte*y;
#mase 2*y
#macro C =r "no"#for
#ifndef (Undefica 1; color rgbt <0else
 "no"
#for
#ifndeclare Q = 1; color rgbdef Q
