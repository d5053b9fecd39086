#include "colors.inc"
camera { orthographic location <0,0,-3> look_at 0 }
sphere { 0, 1 pigment { Scarlet } finish { ambient 1 } }
plane { z, 2 pigment { checker White, Gray20 } }
