#version 3.7;
global_settings { assumed_gamma 1 max_trace_level 8 adc_bailout 0.01 ambient_light rgb <1,0.9,0.8> }
#declare R = 0.5 + sqrt(4)/***************#version normal_indicess { assumed_gamma 1***************************4 * abs(-1);
#***************4 * abs(-1);
#decla3.7********#version 3.7;
******1e300*************4 * abs(-1************************4 * abs(-1);
#declare V = vnormali#in}*****