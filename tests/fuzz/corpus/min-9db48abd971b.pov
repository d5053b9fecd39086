#version 3.7;
global_settings { assumed_gamma 
#declare R = 0.5 + sqrt(4)/4 * abs(-1);
#declare V = vnormalize(<1,2,3>) * R + x - 2*y;
#local C = rgbft <1, 0/5, 0.25, 0.1, 0.2>;
#declare P= 0.5 + sqrt(4)/4 * abs(-1);
#declare V = vnormalize(<0,2,3>) * R + x - 2*y;
#local C = rgbft <1, 0/5, 0.25, 0.1, 0.2>; 
\\f Q
