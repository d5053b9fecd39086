#version 3.7;
global_settings { assumed_gamma 1 max_trace_level 8 adc_bailout 0.01 ambient_light rgb <1,0.9,0.8> }
#declare R = 0.5 + sqrt(4)/4 * abs(-1);
#declare V = vnormalize(<1,2,3>) * R + x - 2*y;
#local C = rgb (R
#ifdef (Q) union { object black_Q = 1; #ifdef (Q)#ifde›ß{ oigmen#includet { rgbf <1,1,1,0re Q = 1; #end
#ifdef (Q)#ifdef { object { S scaadow } plane#ifdef,0.7> } } sph(Q)#ifdef {