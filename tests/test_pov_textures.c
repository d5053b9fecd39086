/* The scene reader's blend maps and texture composition through build/rt against fresh
   POV-Ray renders, pixel by pixel:
   - color_map entries out of order (POV-Ray keeps them where they are and walks the list
     from the start, so an entry lower than one before it shows only where the walk reaches
     it), flat-lit so that the pixel is the map's colour: every pixel must be POV-Ray's to
     the half-float bit;
   - layered textures: each layer's ambient, diffuse and highlights through the filter and
     transmit of the layers above, reflections, conserve_energy, refraction, shadows through
     the layers, the layers' transforms (object, texture, identifier), layered texture and
     material identifiers, the pre-3.7 opacity and the adc_bailout cut-off, and woods of
     POV-Ray's woods.inc;
   - pigment_map, average and the pigment lists of checker, hexagon and brick: the entries
     move with every transform of their owner and are evaluated where the owner's
     turbulence moved the point;
   - texture_map and average textures: each texture shaded in full, blended; their pigments
     where the owner's turbulence moved the point, their lighting at the hit; a texture
     used again after a texture map (the map's blend is a material of its own);
   - warps: turbulence and repeat (offset, flip) between transforms, in pigments and normals;
     black_hole (falloff, strength, inverse, repeat, turbulence), cylindrical, spherical,
     toroidal (orientation, dist_exp, major_radius) and planar;
   - pigment_pattern (with a color_map and a pigment_map), spiral1, spiral2;
   - finish irid: thickness, turbulence (at the world point), irid_wavelength, several lights;
   - material_map: the texture a palette index picks (modulo the count), planar and cylindrical
     mapping, once (the first texture off the image), the map's transforms moving its textures;
   - a mandel pigment zoomed 3e6 times under translate, scale, rotate, a transform identifier
     and the object's transforms: the pattern is evaluated at the point the inverse composed
     step by step takes it to, as POV-Ray does, not at the image under the composed matrix
     inverted once, whose last bits the fractal's iteration shows in about 0.6 % of the pixels;
     with a warp between its transforms, those each side of it composed apart, from the identity;
   at least 99.9 % of the pixels within one half-float step.

   build/rt must exist (make builds it first); RT_BIN names another. */
#define _POSIX_C_SOURCE 200809L
#include "rt.h"
#include "rt_image.h"
#include "check.h"
#include "povray.h"
#include "rt_run.h"
#include "pov_compare.h"

#include <stdio.h>
#include <stdlib.h>
#include <string.h>

/* a strip across a plane with gradient x from 0 to 1.2, seen flat (ambient 1) */
#define MAP_SCENE(map)                                                                         \
    "#version 3.7;\n"                                                                          \
    "global_settings { assumed_gamma 1.0 }\n"                                                  \
    "camera { orthographic location <0.6, 0.5, -2> look_at <0.6, 0.5, 0> right 1.2 * x up 0.01 * y }\n" \
    "plane { z, 0 pigment { gradient x color_map { " map " } } finish { ambient 1 diffuse 0 } }\n"

static const char stage[] =
    "#version 3.7;\n"
    "global_settings { assumed_gamma 1.0 }\n"
    "camera { location <0.3, 2.1, -4.7> look_at <0, 0.2, 0> }\n"
    "light_source { <3.1, 6.3, -4.2> rgb 1 }\n"
    "plane { y, -1.01 pigment { checker rgb 0.9, rgb <0.2, 0.3, 0.6> scale 0.71 } }\n";

/* the objects of the layered cases, in stage */
#define TWO_LAYERS                                                                                     \
    "sphere { 0, 1\n"                                                                                   \
    "  texture { pigment { rgb <1, 0.3, 0.2> } finish { phong 0.5 } }\n"                                \
    "  texture { pigment { gradient y color_map { [0 rgbf <0.2, 0.9, 0.3, 0.6>] [0.5 rgbt <1, 1, 1, 1>] [1 rgb <0, 0, 1>] }\n" \
    "    scale 0.5 } finish { specular 0.6 roughness 0.02 ambient 0.2 } } }\n"
#define THREE_LAYERS                                                                                   \
    "sphere { <-0.8, 0, 0>, 0.9\n"                                                                      \
    "  texture { pigment { rgb <1, 0.3, 0.2> } finish { phong 0.5 reflection 0.3 } }\n"                 \
    "  texture { pigment { bozo color_map { [0 rgbf <0.2, 0.9, 0.3, 0.6>] [0.5 rgbt <1, 1, 1, 0.8>] [1 rgb <0, 0, 1>] }\n" \
    "    scale 0.3 } finish { specular 0.6 roughness 0.02 reflection { 0.1, 0.5 } } } }\n"                \
    "sphere { <1.1, 0, 0>, 0.9\n"                                                                       \
    "  texture { pigment { rgbf <1, 0.3, 0.2, 0.5> } finish { phong 0.5 } }\n"                          \
    "  texture { pigment { rgbt <0.2, 0.9, 0.3, 0.4> } }\n"                                             \
    "  texture { pigment { rgbf <0.2, 0.5, 1, 0.7> } finish { reflection 0.2 } } }\n"

#define JADE "#declare Jade = pigment { marble turbulence 0.5 color_map { [0 rgb <0.2, 0.6, 0.3>] [1 rgb <0.1, 0.3, 0.1>] } }\n"

static const struct {
    const char *label;
    const char *scene;             /* a whole scene, or */
    const char *object;            /* objects in stage */
    int old;                       /* the stage without #version */
    int w, h, exact;               /* exact: every pixel equal, else 99.9 % within 1 step */
} cases[] = {
    {"color_map, one entry back",
     MAP_SCENE("[0 rgb <1, 0, 0>] [0.5 rgb <0, 1, 0>] [0.3 rgb <0, 0, 1>] [0.7 rgb <1, 1, 0>] [0.6 rgb <0, 1, 1>] [1 rgb 1]"),
     NULL, 0, 1000, 2, 1},
    {"color_map, entries far back",
     MAP_SCENE("[0.5 rgb <1, 0, 0>] [0.2 rgb <0, 1, 0>] [0.8 rgb <0, 0, 1>] [0.1 rgb 1] [1 rgb <1, 1, 0>]"), NULL, 0, 1000,
     2, 1},
    {"color_map, the last entry back", MAP_SCENE("[0 rgb <1, 0, 0>] [1 rgb <0, 1, 0>] [0.5 rgb <0, 0, 1>]"), NULL, 0, 1000, 2,
     1},
    {"color_map, the first entry above the rest",
     MAP_SCENE("[0.7 rgb <1, 0, 0>] [0.3 rgb <0, 1, 0>] [0.3 rgb <0, 0, 1>] [0.6 rgb <1, 0, 1>]"), NULL, 0, 1000, 2, 1},
    {"color_map out of order, filter and transmit",
     MAP_SCENE("[0.25 rgbt <1, 0, 0, 0.5>] [0.75 rgbf <0, 1, 0, 0.3>] [0.5 rgb <0, 0, 1>] [0.9 rgb 0.5] [0.8 rgb <0, 1, 1>]"),
     NULL, 0, 1000, 2, 1},
    {"two layers, a pattern on top", NULL, TWO_LAYERS, 0, 160, 120, 0},
    {"three transparent layers, reflection, shadow", NULL, THREE_LAYERS, 0, 160, 120, 0},
    {"no #version: the old opacity", NULL, THREE_LAYERS, 1, 160, 120, 0},
    {"layers with fresnel, conserve_energy, ior; adc_bailout", NULL,
     "global_settings { adc_bailout 0.1 }\n"
     "sphere { <-0.8, 0, 0>, 0.9\n"
     "  texture { pigment { rgb <1, 0.3, 0.2> } finish { phong 0.5 } }\n"
     "  texture { pigment { gradient x color_map { [0 rgbt <0.2, 0.9, 0.3, 0.05>] [1 rgbt <1, 1, 1, 0.3>] }\n"
     "    scale 2 translate -1.7 * x } finish { ambient 0.2 } } }\n"
     "sphere { <1.1, 0, 0>, 0.9\n"
     "  texture { pigment { rgbf <1, 0.3, 0.2, 0.5> } finish { reflection { 0.2, 1 fresnel } conserve_energy } }\n"
     "  texture { pigment { rgbt <0.2, 0.9, 0.3, 0.4> } finish { reflection { 0.1 metallic } } }\n"
     "  texture { pigment { rgbf <0.2, 0.5, 1, 0.7> } finish { reflection { 0, 0.8 fresnel } conserve_energy } }\n"
     "  interior { ior 1.5 } }\n",
     0, 160, 120, 0},
    {"a reflection in the lower layer only", NULL,
     "sphere { 0, 1 texture { pigment { rgb <1, 0.3, 0.2> } finish { reflection 0.5 } }\n"
     "  texture { pigment { gradient y color_map { [0 rgbt <0.2, 0.9, 0.3, 0.6>] [0.5 rgbt 1] } scale 0.5 } } }\n",
     0, 160, 120, 0},
    {"layered identifiers and transforms", NULL,
     "#declare L = texture { pigment { bozo color_map { [0 rgb <1, 0.5, 0>] [1 rgb <0, 0.4, 1>] } scale 0.4 } }\n"
     "  texture { pigment { gradient y color_map { [0 rgbt 1] [0.5 rgbf <0.3, 1, 0.3, 0.4>] [1 rgbt 1] } scale 0.3 }\n"
     "    finish { phong 0.8 } };\n"
     "#declare M = material { texture { pigment { rgb <0.8, 0.8, 0.2> } }\n"
     "  texture { pigment { radial frequency 8 color_map { [0.5 rgbt 1] [0.5 rgb <0.6, 0, 0.6>] } } } scale 0.5 };\n"
     "plane { y, -1 texture { L scale 2 rotate y * 20 } }\n"
     "sphere { <-0.9, 0, 0>, 0.9 texture { L } rotate z * 30 scale <1, 1.2, 1> }\n"
     "sphere { <1.1, 0, 0>, 0.9 material { M rotate x * 20 } }\n"
     "box { <-0.4, -1, 1>, <0.6, 1.5, 2> texture { L } texture { pigment { checker rgbt 1, rgbf <1, 0, 0, 0.5> scale 0.25 } } }\n",
     0, 160, 120, 0},
    {"woods.inc: T_Wood10, T_Wood35 (layered), T_Wood32 (a map out of order)", NULL,
     "#include \"woods.inc\"\n"
     "box { <-1.6, -1, -0.7>, <0, 0.6, 0.7> texture { T_Wood10 scale 0.5 rotate y * 30 } }\n"
     "sphere { <0.9, 0, -0.5>, 0.6 texture { T_Wood35 rotate x * 60 } }\n"
     "sphere { <0.9, 0, 1>, 0.7 texture { T_Wood32 rotate <10, 70, 0> } }\n",
     0, 160, 120, 0},
    {"pigment_map: pattern, colour, checker and transparent entries, transforms", NULL,
     JADE
     "sphere { <-1, 0, 0>, 0.9 pigment { gradient x scale 0.5 pigment_map { [0.2 Jade] [0.4 radial frequency 10 rotate x * 90]\n"
     "  [0.6 rgbt <1, 0, 0, 0.5>] [0.8 checker rgb 1, rgb <0, 0, 1> scale 0.2] } rotate z * 20 } }\n"
     "sphere { <1, 0, 0>, 0.9 texture { pigment { gradient y pigment_map { [0.2 Jade] [0.6 rgbt <0, 0, 1, 0.7>] } rotate z * 30 }\n"
     "  scale 0.7 } translate y * 0.2 }\n",
     0, 160, 120, 0},
    {"pigment_map: the entries at the point the turbulence moved", NULL,
     JADE
     "sphere { <-1, 0, 0>, 0.9 pigment { gradient x turbulence 0.4 scale 0.5 pigment_map { [0.2 Jade] [0.6 bozo scale 0.2] } } }\n"
     "sphere { <1, 0, 0>, 0.9 pigment { marble turbulence 0.4 scale 0.5 pigment_map { [0.2 Jade] [0.6 bozo scale 0.2] } } }\n",
     0, 160, 120, 0},
    {"checker, hexagon, brick with pigments (black where left out), turbulence", NULL,
     JADE
     "sphere { <-1.2, 0, 0>, 0.7 pigment { checker pigment { bozo scale 0.1 } scale 0.3 turbulence 0.3 } finish { phong 1 } }\n"
     "sphere { <0.2, 0, 0>, 0.7 pigment { hexagon pigment { Jade } pigment { rgbt <1, 0, 0, 0.5> } scale 0.3 rotate x * -60 } }\n"
     "sphere { <1.6, 0, 0>, 0.7 pigment { brick pigment { bozo scale 0.1 } scale 0.1 } }\n"
     "box { <-2, -1, 1>, <2, 1, 1.5> pigment { checker pigment { Jade } pigment { radial frequency 10 rotate x * 90 } } }\n",
     0, 160, 120, 0},
    /* a warp undoes the transforms given after it first, then its turbulence, then those before it */
    {"warp { turbulence } after a rotate, before a scale; pattern turbulence too", NULL,
     "sphere { <-1.1, 0, 0>, 0.9 pigment { gradient x rotate z * 90 warp { turbulence 0.4 * x octaves 2 } scale 0.5 } "
     "finish { ambient 1 diffuse 0 } }\n"
     "sphere { <1.1, 0, 0>, 0.9 pigment { bozo warp { turbulence <0.3, 0.6, 0.2> omega 0.6 lambda 2.5 } "
     "rotate y * 30 warp { turbulence 0.5 } scale 0.4 turbulence 0.2 color_map { [0 rgb <1, 0.5, 0>] [1 rgb <0, 0.3, 1>] } } "
     "finish { ambient 1 diffuse 0 } }\n"
     "box { <-2, -1, 1>, <2, 1, 1.5> pigment { checker warp { turbulence 0.6 } scale 0.3 } finish { ambient 1 diffuse 0 } }\n",
     0, 160, 120, 0},
    {"warp { turbulence } in a pigment_map and a texture_map", NULL,
     JADE
     "sphere { <-1, 0, 0>, 0.9 pigment { gradient x scale 0.5 warp { turbulence 0.5 } pigment_map { [0.2 Jade] [0.6 bozo scale 0.2] } } }\n"
     "sphere { <1, 0, 0>, 0.9 texture { crackle scale 0.3 warp { turbulence 0.6 } texture_map { [0.3 pigment { Jade scale 0.3 }]\n"
     "  [0.7 pigment { gradient y scale 0.2 } finish { phong 1 }] } } }\n",
     0, 160, 120, 0},
    /* repeat: the block's copy mirrored by flip, then moved by offset */
    {"warp { repeat } with offset and flip, between transforms", NULL,
     "plane { z, 1.5 pigment { gradient x color_map { [0 rgb <1, 0, 0>] [0.5 rgb <0, 1, 0>] [1 rgb <0, 0, 1>] } scale 1.3\n"
     "  rotate z * 20 warp { repeat x * 0.7 offset <0.2, 0.3, 0> flip <1, 1, 0> } translate <0.1, -0.2, 0> } finish { ambient 1 diffuse 0 } }\n"
     "sphere { <-1, 0, 0>, 0.8 pigment { bozo scale 0.2 warp { repeat y * 0.4 flip y } } finish { ambient 1 diffuse 0 } }\n",
     0, 160, 120, 0},
    {"warps in normals: turbulence (bumps), repeat (quilted)", NULL,
     "sphere { <1, 0, 0>, 0.9 pigment { rgb 1 } normal { bumps 0.8 scale 0.2 warp { turbulence 0.5 } } }\n"
     "sphere { <-1, 0, 0>, 0.9 pigment { rgb 1 } normal { quilted 0.6 scale 0.1 warp { repeat x * 0.3 offset y flip x } } }\n",
     0, 160, 120, 0},
    /* black_hole: the point pulled towards (inverse: pushed from) the centre; repeated, with
       the centres jittered by the cell points */
    {"warp { black_hole } falloff, strength, inverse", NULL,
     "plane { z, 1.5 pigment { checker rgb <1, 0, 0>, rgb <0, 0, 1> scale 0.25 warp { black_hole <0, 0, 0>, 1.2 falloff 3 strength 0.75 }\n"
     "  warp { black_hole <0.8, 0.5, 0>, 0.6 falloff 2 strength 2 inverse } } finish { ambient 1 diffuse 0 } }\n",
     0, 160, 120, 0},
    {"warp { black_hole } repeat and turbulence", NULL,
     "plane { z, 1.5 pigment { gradient x color_map { [0 rgb <1, 0, 0>] [0.5 rgb <0, 1, 0>] [1 rgb <0, 0, 1>] } scale 0.3\n"
     "  warp { black_hole <0.2, 0.1, 0>, 0.3 strength 1.5 repeat <0.7, 0.6, 0> turbulence <0.1, 0.2, 0> } } finish { ambient 1 diffuse 0 } }\n",
     0, 160, 120, 0},
    {"warp { black_hole } on an average pigment_map and an average texture_map (as blkhole.pov)", NULL,
     JADE
     "sphere { <-1, 0, 0>, 0.9 pigment { average pigment_map { [1 Jade] [1 gradient x scale 0.3] }\n"
     "  warp { black_hole <0.2, 0, 0>, 0.5 falloff 3 strength 0.75 inverse repeat <0.6, 0.5, 0> } } }\n"
     "sphere { <1, 0, 0>, 0.9 texture { average texture_map { [1 pigment { Jade }] [2 pigment { gradient y scale 0.2 } finish { phong 1 }] }\n"
     "  warp { black_hole <0.8, 0, -0.5>, 0.7 strength 1.5 } } }\n",
     0, 160, 120, 0},
    /* the mapping warps, their orientation and dist_exp, between transforms */
    {"warp { cylindrical } and warp { spherical }", NULL,
     "sphere { <-1, 0, 0>, 0.9 pigment { checker rgb <1, 0, 0>, rgb 1 scale <0.125, 0.25, 1> warp { cylindrical orientation y } rotate x * 30 } }\n"
     "sphere { <1, 0, 0>, 0.9 pigment { brick rgb 0.2, rgb <1, 0.6, 0> scale <0.02, 0.05, 1> warp { spherical orientation y dist_exp 1 } } }\n",
     0, 160, 120, 0},
    {"warp { toroidal } and warp { planar }", NULL,
     "torus { 0.8, 0.3 rotate x * -60 pigment { checker rgb <0, 0.4, 1>, rgb 1 scale <0.05, 0.125, 1> warp { toroidal orientation y major_radius 0.8 } rotate x * -60 } }\n"
     "plane { z, 1.5 pigment { spherical color_map { [0 rgb <1, 0, 0>] [1 rgb <1, 1, 0>] } scale 0.6 warp { planar z, 0.2 } } finish { ambient 1 diffuse 0 } }\n",
     0, 160, 120, 0},
    {"warp { cylindrical dist_exp } with a gradient, default orientation", NULL,
     "plane { z, 1.5 pigment { gradient y color_map { [0 rgb <1, 0, 0>] [0.5 rgb <0, 1, 0>] [1 rgb <0, 0, 1>] } frequency 3\n"
     "  warp { cylindrical dist_exp 0.5 } rotate x * 90 } finish { ambient 1 diffuse 0 } }\n",
     0, 160, 120, 0},
    /* pigment_pattern: the pigment's grey as the pattern's value */
    {"pigment_pattern in a pigment, with a color_map and a pigment_map", NULL,
     JADE
     "sphere { <-1, 0, 0>, 0.9 pigment { pigment_pattern { Jade scale 0.4 } color_map { [0 rgb <1, 0.3, 0>] [0.3 rgb <0, 0, 1>] } } }\n"
     "sphere { <1, 0, 0>, 0.9 pigment { pigment_pattern { checker rgb 1, rgb 0.3 scale 0.3 } pigment_map { [0.3 Jade] [0.7 bozo scale 0.2] }\n"
     "  scale 1.2 } }\n",
     0, 160, 120, 0},
    {"spiral1 and spiral2 pigments (as interior_texture.pov)", NULL,
     "sphere { <-1, 0, 0>, 0.9 pigment { spiral1 5 color_map { [0 rgb <1, 0.2, 0>] [1 rgb 1] } scale 0.5 rotate x * 60 } }\n"
     "sphere { <1, 0, 0>, 0.9 pigment { spiral2 3 turbulence 0.3 color_map { [0 rgb <0, 0.2, 1>] [1 rgb 1] } scale 0.4 } }\n",
     0, 160, 120, 0},
    {"texture_map: transparent and reflecting entries, transforms, shadows", NULL,
     JADE
     "sphere { 0, 1 texture { gradient x texture_map { [0.3 pigment { Jade } finish { phong 1 }]\n"
     "  [0.7 pigment { rgbt <1, 0, 0, 0.6> } finish { reflection 0.3 }] } scale 0.5 rotate z * 30 } translate x * 0.3 }\n",
     0, 160, 120, 0},
    {"texture_map: the pigments where the turbulence moved the point, the lighting where it was", NULL,
     JADE
     "sphere { <-1, 0, 0>, 0.9 texture { bozo scale 0.3 texture_map { [0.3 pigment { Jade scale 0.3 }]\n"
     "  [0.7 pigment { gradient y scale 0.2 }] } turbulence 0.5 } }\n"
     "sphere { <1, 0, 0>, 0.9 texture { bozo scale 0.3 texture_map { [0.3 pigment { bozo scale 0.1 color_map {\n"
     "  [0 rgbf <0, 1, 0, 0.8>] [1 rgb 1] } }] [0.7 pigment { rgbt <1, 0, 0, 0.6> } finish { reflection 0.3 }] }\n"
     "  turbulence 0.6 } }\n",
     0, 160, 120, 0},
    {"checker and hexagon textures (black where left out)", NULL,
     JADE
     "box { <-2, -1, 0.5>, <2, 1, 1> texture { checker texture { pigment { Jade } finish { phong 1 } }\n"
     "  texture { pigment { rgbt <1, 0, 0, 0.5> } finish { reflection 0.3 } } scale 0.5 } }\n"
     "sphere { <0, 0, -0.5>, 0.8 texture { hexagon texture { pigment { Jade } } texture { pigment { rgb <1, 0, 0> } }\n"
     "  scale 0.3 rotate x * -60 } }\n",
     0, 160, 120, 0},
    {"average texture_map, weights left out and given", NULL,
     JADE
     "sphere { 0, 1 texture { average texture_map { [pigment { Jade } finish { ambient 0.2 }]\n"
     "  [3 pigment { radial frequency 10 } finish { phong 1 } rotate x * 90] } } }\n",
     0, 160, 120, 0},
    {"one texture on both parts of a difference, after a checker texture", NULL,
     "box { <-2, -1, 0.5>, <2, 1, 1> texture { checker texture { pigment { rgb <1, 0, 0> } }\n"
     "  texture { pigment { rgb <0, 0, 1> } } scale 0.5 } }\n"
     "difference { cone { <0, -1, 0>, 1.2, <0, 0.4, 0>, 1.8 } cone { <0, -0.8, 0>, 1.1, <0, 0.5, 0>, 1.7 }\n"
     "  pigment { rgb <0, 1, 0> } }\n",
     0, 160, 120, 0},
    {"average pigment_map", NULL,
     JADE
     "sphere { <0, 0, 0>, 0.9 pigment { average pigment_map { [1 Jade] [3 radial frequency 10 rotate x * 90]\n"
     "  [0.5 rgbf <1, 0.5, 0, 0.4>] } } finish { phong 0.5 } }\n",
     0, 160, 120, 0},
    {"irid: amount and thickness, diffuse and highlights", NULL,
     "sphere { <-0.6, 0, 0>, 0.7 pigment { rgb 1 } finish { diffuse 0.6 specular 0.6 irid { 0.5 thickness 0.7 } } }\n"
     "sphere { <0.8, 0.1, 0.4>, 0.7 pigment { rgb <1, 0.7, 0.4> } finish { phong 0.8 irid { 0.35 thickness 3 } } }\n",
     0, 160, 120, 0},
    {"irid turbulence (world space), irid_wavelength, two lights", NULL,
     "global_settings { irid_wavelength rgb <0.4, 0.3, 0.6> }\n"
     "light_source { <-5, 2, -3> rgb <0.5, 0.6, 0.4> }\n"
     "sphere { 0, 0.7 texture { pigment { rgb 1 } finish { diffuse 0.7 brilliance 1.5 irid { 0.6 thickness 1.2 turbulence 0.8 } } "
     "scale 3 } scale <1.4, 1, 1> translate <0.3, 0, 0.2> }\n",
     0, 160, 120, 0},
    /* average has no pattern of its own, but its warps still move the point its entries see */
    {"average pigment_map and texture_map under warp { repeat }", NULL,
     JADE
     "plane { z, 1.5 pigment { average pigment_map { [1 gradient x scale 1.3 color_map { [0 rgb <1, 0, 0>] [1 rgb <0, 0, 1>] }]\n"
     "  [1 Jade scale 0.5] } rotate z * 10 warp { repeat x * 0.6 offset <0, 0.2, 0> flip y } } finish { ambient 1 diffuse 0 } }\n"
     "sphere { <0, 0, 0>, 0.9 texture { average texture_map { [pigment { gradient x color_map { [0 rgb <1, 1, 0>] [1 rgb <0, 1, 1>] } }]\n"
     "  [pigment { Jade scale 0.3 } finish { phong 1 }] } warp { repeat x * 0.5 flip x } } }\n",
     0, 160, 120, 0},
    /* povmap.png is colour-mapped (16 entries): its palette index modulo the textures' count */
    {"material_map: palette index, past 3 textures the last, planar, transformed with its textures", NULL,
     "#declare Dots = texture { pigment { bozo color_map { [0 rgb <1, 1, 0>] [1 rgb <0.1, 0.6, 0.2>] } scale 0.05 } }\n"
     "sphere { 0, 1 texture { material_map { png \"povmap.png\"\n"
     "  texture { pigment { rgb <1, 0.3, 0.2> } finish { phong 0.6 } }\n"
     "  texture { Dots }\n"
     "  texture { pigment { rgb <0.2, 0.5, 1> } normal { bumps 0.6 scale 0.1 } } }\n"
     "  scale <2, 1.6, 1> translate <-1, -0.8, 0> rotate z * 10 } }\n",
     0, 160, 120, 0},
    {"material_map: map_type 2 once (off the image: the first texture), 6 textures, one filtering", NULL,
     "cylinder { <0, -1, 0>, <0, 1.2, 0>, 0.9 texture { material_map { png \"povmap.png\" map_type 2 once\n"
     "  texture { pigment { rgb <1, 0.3, 0.2> } }\n"
     "  texture { pigment { rgb <0.3, 1, 0.2> } } texture { pigment { rgbf <0.2, 0.3, 1, 0.6> } }\n"
     "  texture { pigment { rgb <0.9, 0.9, 0.2> } finish { reflection 0.3 } }\n"
     "  texture { pigment { rgb 0.2 } } texture { pigment { rgbt <1, 1, 1, 0.5> } } }\n"
     "  scale <1, 1.5, 1> translate <0, -0.6, 0> rotate y * 30 } }\n",
     0, 160, 120, 0},
    /* slope: 0.5 + asin(n.d) / pi of the normal facing the ray (the plane's faces away), mixed with the altitude */
    {"slope: the old form; ranges, altitude, a pattern transform (the normal not turned)", NULL,
     "sphere { <-1, 0, 0>, 0.9 pigment { slope y color_map { [0 rgb <1, 0, 0>] [1 rgb <0, 1, 1>] } } finish { ambient 1 diffuse 0 } }\n"
     "sphere { <1, 0, 0>, 0.9 pigment { slope { y * 0.3, 0.2, 0.8 altitude <0.1, 0.7, 0>, -1, 1 } color_map {\n"
     "  [0 rgb <0, 0, 1>] [0.5 rgb 1] [1 rgb <1, 0.5, 0>] } rotate z * 30 translate y * 0.2 } finish { ambient 1 diffuse 0 } }\n",
     0, 160, 120, 0},
    {"slope: the normal facing the ray and perturbed; a slope texture_map", NULL,
     "plane { <0, -1, 1>, 0 pigment { slope -z color_map { [0 rgb <1, 0, 0>] [1 rgb <0, 0, 1>] } } finish { ambient 1 diffuse 0 }\n"
     "  clipped_by { box { <-2, -1, -2>, <-0.2, 1, 2> } } }\n"
     "sphere { <1, 0.3, 0>, 0.8 pigment { slope { y altitude y } color_map { [0 rgb <1, 1, 0>] [1 rgb <0, 0.5, 1>] } }\n"
     "  normal { bumps 0.8 scale 0.15 } }\n"
     "sphere { <0.6, -0.6, -1>, 0.6 texture { slope { -z * 0.8 altitude z } texture_map { [0.2 pigment { rgb <0, 1, 0> }]\n"
     "  [0.4 pigment { rgb <1, 1, 0> } normal { granite 0.6 scale 0.1 }] [0.6 pigment { rgb 0.5 }] } translate -0.05 * z } }\n",
     0, 160, 120, 0},
    {"mandel zoomed 3e6 times: translate, scale, rotate, a transform identifier and the object's transforms",
     "#version 3.7;\n"
     "global_settings { assumed_gamma 1.0 }\n"
     "camera { location <0.1, 0.05, -4> look_at <0.1, 0.05, 0> right x * 4 / 3 }\n"
     "#declare Tilt = transform { scale <1.1, 0.9, 1> rotate z * 7 };\n"
     "box { <-2, -1.5, 0>, <2, 1.5, 0.1>\n"
     "  pigment { mandel 10000 color_map { [0 rgb 0] [0.3 rgb x] [0.6 rgb x + y] [1 rgb 1] } exterior 1, 0.02\n"
     "    translate -<-0.7499736286, 0.0086354636> scale 3000000 rotate z * -45 translate <0.3, -0.2, 0> }\n"
     "  finish { ambient 1 diffuse 0 }\n"
     "  transform Tilt translate <0.05, 0.02, 0.5> }\n",
     NULL, 0, 160, 120, 0},
    {"mandel zoomed 3e6 times with a warp between its scales: the transforms each side of it kept apart",
     "#version 3.7;\n"
     "global_settings { assumed_gamma 1.0 }\n"
     "camera { location <0.1, 0.05, -4> look_at <0.1, 0.05, 0> right x * 4 / 3 }\n"
     "box { <-2, -1.5, 0>, <2, 1.5, 0.1>\n"
     "  pigment { mandel 10000 color_map { [0 rgb 0] [0.3 rgb x] [0.6 rgb x + y] [1 rgb 1] } exterior 1, 0.02\n"
     "    translate -<-0.7499736286, 0.0086354636> scale 3000 warp { repeat x * 1e9 } scale 1000 rotate z * -45\n"
     "    translate <0.3, -0.2, 0> }\n"
     "  finish { ambient 1 diffuse 0 }\n"
     "  scale <1.1, 0.9, 1> rotate z * 7 translate <0.05, 0.02, 0.5> }\n",
     NULL, 0, 160, 120, 0},
};

static void compare(int i)
{
    char scene[8192];
    pov_compare_opts o;
    o.w = cases[i].w; o.h = cases[i].h; o.rt_options = NULL; o.exact = cases[i].exact; o.threads = 0;
    if (cases[i].scene) snprintf(scene, sizeof scene, "%s", cases[i].scene);
    else snprintf(scene, sizeof scene, "%s%s", stage + (cases[i].old ? strlen("#version 3.7;\n") : 0), cases[i].object);
    pov_compare(cases[i].label, scene, o);
}

static void test_textures_vs_povray(void)
{
    int i;
    if (!povray_needed()) return;
    printf("blend maps and layered textures, no antialiasing:\n");
    for (i = 0; i < (int)(sizeof cases / sizeof *cases); i++) compare(i);
}

int main(int argc, char **argv)
{
    if (pov_compare_begin(argc, argv, "textures")) {
        RUN(test_textures_vs_povray);
        rt_run_end();
    }
    return check_summary("pov_textures");
}
