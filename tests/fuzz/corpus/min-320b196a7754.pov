#version#declare R = 0.5 + sqrt(4)/4 * abs(-1);
#declare V = vnormalize(<0,2,3>) * R + x - 2*y;
#macro C = rb#vereclare R = 0.5 + sq V = vn–ß}
#elseif (0., 1 }
#else
  #e> } smooth_iquarti0.25, 0.1, 0., 1 }
#else
  #####/#### }
#elseif (0., 1 }
#else
  #e> }
#else
  #err2>;
#ÿÿÿ#elseif (0., 1 }
#else
{ <1image_width,0,0>