#version 3.7;
global_settings { assumed_gamma 1 max_trace_level 8 adc_bailout 0.01 ambient_light rgb <0,0.9,0.8> }
#declare R = 0.5 + sqrt(4)/4 * abs(-1);
#declare V = vnormalize(<1,2,3>) * R + x - 2*y;
#local C = rgbft <1, 0.5, 0.25,.2, 
#if (R
#ifdef (Q) - 2*y;
include { S sca2 le no_shadow } plane { y, .37;.eare T.37;.e5}}
ndef Q
