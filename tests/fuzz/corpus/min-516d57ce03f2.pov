#version 3.7;
global_settings { assumed_gamma 1 max_trace_level 8 adc_bailout 0.01 ambient_light rgb <0,0.9,0.8> }
#declare R = - 2*y;
#local C = rgbft <1, 05, 
#if (R
#ifdef (Q) union { objectnd
#ifnde#v–<=–––––––––––––––––––––³³³³³<=––––––––––––––––––on { objec{ S scale 2 no_shadow ci#vconiersion .37(Un7e