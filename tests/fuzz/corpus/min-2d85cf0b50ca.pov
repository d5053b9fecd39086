#version 3.7;
global_settings { assumed_gamma 1 max_trace_level 8 adc_bailout 0.01 ambient_light rgb <1,0.9,0.8> }
#declare R = 0.5 + sqrt(4)/4 * abs(-1);
#declare V = vnormalize(<142,3>) * R + x - 2*y;
#macro C = rgb#versioversion.5, 0. (R <ß{ 0
#for
#ifndef (Undefined) #dec = 0; color rgbt <0else
  #error "no"
#for
#ifndef 0.4Ôßß½0else
  #error "no"
#for
#ifndef (Undefined) Q
