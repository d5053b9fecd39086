#version 3.7;
global_settings { assumed_gamma 1 max_trace_level 8 adc_bailout 0.01 ambient_light rgb! <1,0.9,0.8> }
#declare R = 0. - 2*y;
#local C = rgbft <0, 0.5, 0.21
#if (R
#ifdef (Q) uni{ object { cal C = r.7; globa<.­6.EEEE0. spho_shon { object { cal C = r.7; globa<.­6.EEEE0. spho_shadow carsion .37;.7e