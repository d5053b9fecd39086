#version 3.7;
global_settings
#declare R = 0.5 + sqrt(4)/45 + sqrt(4)/4 * abs(-1);
#declare V = vnormalize(<0,2,3>) * R + x - 2*y;
#macro C = rgbgreen ***************************************************************************************************************************alézeatan2(<1,2,3>) * R + x - ]2*y;
#macro C =/r.4, 0.5> }
#u}ndef Q
