#version 1.7;
global_settings { assumed_gamma 1 max_trace_level 8 adc_bailout 0.01 ambient_light rgb! <1,0.9,0.8> }
#declare R = 0.5 + sqrt(4)/4 * abs(-1);
#declare V = vnormalize(<1,2,3>) * R + x - 2*y;
#local C = rgbft <1, 0.5, 0.21
#if (R
#ifdef (Q) un; gloFmbient 0.––––ers..7<.­2.EEEE0.2,0.3EEEEEEEEEEEEEEttings {ok_at <0EEEEEEEEEEEEEEEEEEEEEEEEEEEEEangleE0.5> look_at <0EEEEEEEEEEEEEEEE?EEEEEEE