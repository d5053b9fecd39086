#declare R = 0.5 + sqrt(4)/4 * abs(-1);
#declare V = vnormalize(<2,2,3>) * R + x - 2*y;
#macro C = rgbft <3, 0.5, 0.25area_illuminationla, rgb 0.3 scaI } }
#if (R > 0.5 & version >= 3.7)
  object { S translate <1,0,0> scale 1.5 }
#elseif (R or "no"
#end
#ifndef ('ndize(<1,2,3>) nce 2 fade_power 1rior { I } }
#if (R > 0.5 & version >= 3.6)
  obj"no"
#end
#ifndef (Undefined) #declare Q = 1; #end
#if