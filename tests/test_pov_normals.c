/* The scene reader's normals (normal { ... }) through build/rt against fresh POV-Ray
   renders, pixel by pixel: bumps, dents, wrinkles, ripples, waves, quilted, facets and
   patterns as normals (the four-sample slope), with bump sizes, scales, rotations,
   turbulence, frequency and phase, accuracy, slope_map and normal_map, bump_map (grey and
   palette files, use_index, interpolation, planar and spherical maps), on a plane seen from
   both sides and on spheres with highlights, a reflection and a refraction.

   build/rt must exist (make builds it first); RT_BIN names another. The bar: at least
   99.9 % of the pixels within one half-float step of POV-Ray's. */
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

#define W 96
#define H 72

/* a lit plane z = 0 seen straight on (from -z, its back) by an orthographic camera, as the
   research scenes; then spheres in a room */
static const char flat[] =
    "#version 3.7;\n"
    "global_settings { assumed_gamma 1.0 }\n"
    "camera { orthographic location <0.3, 0.2, -10> direction z right x * 4 up y * 3 }\n"
    "light_source { <60, 30, -100> rgb 1 parallel point_at <0, 0, 0> shadowless }\n"
    "#declare F = finish { ambient 0 diffuse 1 };\n";
static const char room[] =
    "#version 3.7;\n"
    "global_settings { assumed_gamma 1.0 }\n"
    "camera { location <0.31, 2.13, -4.7> look_at <0.02, 0.21, 0.03> }\n"
    "light_source { <3.1, 6.3, -4.2> rgb 1 }\n"
    "plane { y, -1.01 pigment { checker rgb 0.9, rgb <0.2, 0.3, 0.6> scale 0.71 } }\n"
    "#declare Hi = finish { phong 0.7 phong_size 25 specular 0.3 };\n";

/* One object in the stage, rendered by both. */
static void compare(const char *label, const char *stage, const char *object)
{
    char scene[8192];
    pov_compare_opts o = {W, H, NULL, 0, 0};
    snprintf(scene, sizeof scene, "%s%s\n", stage, object);
    pov_compare(label, scene, o);
}

#define PLANE(n) "plane { z, 0 pigment { rgb 1 } normal { " n " } finish { F } }"
static const struct { const char *label, *stage, *object; } cases[] = {
    {"bumps 0.8", flat, PLANE("bumps 0.8")},
    {"bumps, default amount", flat, PLANE("bumps")},
    {"bumps bump_size 0.3 scale 0.5", flat, PLANE("bumps bump_size 0.3 scale 0.5")},
    {"bumps 1.5 scale <0.4, 1, 2> rotate", flat, PLANE("bumps 1.5 scale <0.4, 1, 2> rotate <20, 30, 40>")},
    {"bumps 0.6 turbulence 0.5", flat, PLANE("bumps 0.6 turbulence 0.5 scale 0.3")},
    {"dents 1.2", flat, PLANE("dents 1.2 scale 0.4")},
    {"wrinkles 0.6", flat, PLANE("wrinkles 0.6 scale 0.5")},
    {"ripples 0.6", flat, PLANE("ripples 0.6")},
    {"ripples frequency 2 phase 0.3", flat, PLANE("ripples 0.8 frequency 2 phase 0.3 scale 0.5")},
    {"waves 0.4", flat, PLANE("waves 0.4 translate <1, 2, 0>")},
    {"quilted 0.6 control0 0.2", flat, PLANE("quilted 0.6 control0 0.2 control1 0.9 scale 0.6")},
    /* the plane lies on a cell face: each hit point takes the side its o + t d rounds to */
    {"quilted on y = 0, perspective (the cell side rounding gives)", room,
     "plane { y, 0 pigment { rgb <0.2, 0.3, 0.8> } normal { quilted 0.45 scale <0.45, 1, 0.45> } }"},
    {"facets coords 0.7 size 0.3", flat, PLANE("facets coords 0.7 size 0.3")},
    {"gradient x 1.5", flat, PLANE("gradient x 1.5 scale 0.5")},
    {"marble 0.7 accuracy 0.05", flat, PLANE("marble 0.7 accuracy 0.05 turbulence 0.6")},
    {"crackle 1.0 scale 0.5", flat, PLANE("crackle 1.0 scale 0.5")},
    {"bozo 0.7 turbulence 0.4", flat, PLANE("bozo 0.7 turbulence 0.4 scale 0.4")},
    {"granite 0.4", flat, PLANE("granite 0.4")},
    {"agate 0.5", flat, PLANE("agate 0.5 scale 0.7")},
    {"leopard 0.3 sine_wave", flat, PLANE("leopard 0.3 sine_wave scale 0.1")},
    {"brick 0.5", flat, PLANE("brick 0.5 scale 0.1")},
    {"onion 0.8 slope_map", flat, PLANE("onion 0.8 slope_map { [0 <0, 1>] [0.5 <1, 1>] [0.5 <1, -1>] [1 <0, -1>] } scale 0.6")},
    {"gradient normal_map", flat,
     PLANE("gradient x normal_map { [0.3 bumps 0.8 scale 0.3] [0.7 ripples 0.6 scale 0.5] } scale 2")},
    {"checker normal {...}, normal {...}", flat, PLANE("checker normal { bumps 0.8 scale 0.2 }, normal { ripples 0.6 } scale 0.7")},
    {"hexagon with three normals", flat,
     PLANE("hexagon normal { bumps 0.8 scale 0.2 } normal { dents 1 scale 0.3 } normal { wrinkles 0.5 } scale 0.5 rotate x * 90")},
    {"gradient x, 1.3 (a comma before the amount)", flat, PLANE("gradient x, 1.3 scale 0.5")},
    {"mandel 30 0.8 (the fractal's parameters reach the normal)", flat, PLANE("mandel 30 0.8 translate x * -0.5")},
    {"mandel 200, 5.6 (a comma before the amount)", flat, PLANE("mandel 200, 5.6 scale 1.2 translate <-0.6, 0.3, 0>")},
    {"mandel 80 interior 1, 5 slope_map", flat,
     PLANE("mandel 80 1 interior 1, 5 slope_map { [0 <0, 0>] [0.5 <0.5, 1>] [1 <1, 0>] } translate <-0.5, 0.1, 0>")},
    {"julia exponent 3 exterior 6", flat, PLANE("julia <0.35, 0.4>, 30 1.2 exponent 3 exterior 6, 0.2 scale 1.3")},
    {"magnet 1 mandel interior 1", flat, PLANE("magnet 1 mandel 40 0.9 interior 1, 3 scale 2 translate x")},
    {"magnet 2 julia", flat, PLANE("magnet 2 julia <0.5, 0.3>, 25 0.7 scale 2")},
    {"spiral1 4 0.8", flat, PLANE("spiral1 4 0.8 scale 0.5")},
    {"spiral2 3 0.6 turbulence 0.2", flat, PLANE("spiral2 3 0.6 turbulence 0.2 scale 0.3")},
    {"tiling 5 0.7", flat, PLANE("tiling 5 0.7 scale 0.5 rotate x * -90")},
    {"pigment_pattern { brick }, 0.5 (as brick.pov)", flat,
     PLANE("pigment_pattern { brick color rgb <1, 1, 1> color rgb <0.5, 0.1, 0> scale 0.1 }, 0.5")},
    {"pigment_pattern of a bozo pigment_map", flat,
     PLANE("pigment_pattern { bozo pigment_map { [0.3 wrinkles scale 0.3] [0.7 leopard scale 0.05 color_map { [0 rgb <1, 0.5, 0>] [1 rgb <0, 0.3, 1>] }] } } 2 scale 0.7")},
    {"declared normal, texture transform", flat,
     "#declare N = normal { dents 0.9 scale 0.3 };\n"
     "plane { z, 0 texture { pigment { rgb 1 } normal { N bump_size 1.4 } finish { F } scale 1.5 rotate z * 20 } }"},
    {"bumps 6 (facing away)", flat, PLANE("bumps 6 scale 0.5")},
    {"plane seen from its front", flat,
     "plane { -z, 0 pigment { rgb 1 } normal { bumps 0.8 scale 0.6 } finish { F } }"},
    {"sphere, bumps, highlights", room,
     "sphere { 0, 0.9 pigment { rgb <1, 0.5, 0.3> } normal { bumps 0.7 scale 0.15 } finish { Hi } }"},
    {"sphere, wrinkles, reflection", room,
     "sphere { 0, 0.9 pigment { rgb <0.3, 0.5, 1> } normal { wrinkles 1.2 scale 0.3 } "
     "finish { Hi reflection 0.5 } }"},
    {"glass sphere, ripples", room,
     "sphere { 0, 0.9 pigment { rgbf <0.9, 1, 0.9, 0.8> } normal { ripples 0.9 scale 0.2 } "
     "interior { ior 1.4 } finish { Hi } }"},
    {"glass sphere, steep bumps, reflection (mended mirror rays)", room,
     "sphere { 0, 0.9 pigment { rgbf <0.9, 1, 0.9, 0.8> } normal { bumps 5 scale 0.3 } "
     "interior { ior 1.4 } finish { Hi reflection 0.3 } }"},
    {"sphere moved, scaled and rotated with its normal", room,
     "sphere { 0, 0.7 texture { pigment { rgb 1 } normal { bumps 0.5 scale 0.124 } finish { phong 0.8 phong_size 200 } } "
     "scale <1.2, 1, 1> rotate <10, 20, 0> translate <-0.4, 0.1, 0> }"},
    {"bump_map, 8-bit grey file (heights cut to its levels)", flat,
     "plane { z, 0 pigment { rgb 1 } normal { bump_map { png \"Mount1.png\" bump_size 3 } scale 3 translate <-1.2, -1.4, 0> } "
     "finish { F } }"},
    {"bump_map, palette colours, interpolate 2", flat,
     "plane { z, 0 pigment { rgb 1 } normal { bump_map { png \"plasma2.png\" bump_size 2 interpolate 2 } scale 3 "
     "translate <-1.5, -1.2, 0> } finish { F } }"},
    {"bump_map use_index (4-bit palette)", flat,
     "plane { z, 0 pigment { rgb 1 } normal { bump_map { png \"test.png\" bump_size 0.05 use_index } scale 4 "
     "translate <-2, -1.5, 0> } finish { F } }"},
    {"sphere, bump_map map_type 1 once, highlights", room,
     "sphere { 0, 0.9 pigment { rgb <1, 0.8, 0.5> } normal { bump_map { png \"bumpmap_.png\" map_type 1 once bump_size 4 } "
     "rotate y * 30 } finish { Hi } }"},
    {"sphere, planar bump_map once (its side), rotated", room,
     "sphere { 0, 0.9 pigment { rgb 1 } normal { bump_map { png \"bumpmap_.png\" bump_size 6 interpolate 2 once } "
     "scale 1.6 translate <-0.8, -0.8, 0> rotate <20, 40, 0> } finish { Hi } }"},
    {"object normal, #default normal", room,
     "#default { normal { granite 0.3 scale 0.5 } }\n"
     "sphere { <-0.6, 0, 0>, 0.6 pigment { rgb 1 } finish { Hi } }\n"
     "sphere { <0.7, 0, 0>, 0.6 pigment { rgb 1 } normal { crackle 0.8 scale 0.4 } finish { Hi } }"},
    /* the texture moves with the object to the light's position and with the light's transforms */
    {"looks_like: its bumps moved with it", room,
     "light_source { <0.2, 0.3, 0.1>, rgb 0.5 translate <-0.3, 0, 0.2> looks_like { sphere { 0, 0.8 texture {\n"
     "  pigment { rgb <1, 0.8, 0.5> } normal { bumps 0.8 scale 0.2 } finish { Hi ambient 0.3 } } } } rotate y * 20 }"},
};

static void test_normals_vs_povray(void)
{
    size_t i;
    if (!povray_needed()) return;
    printf("normals, %d x %d, no antialiasing:\n", W, H);
    for (i = 0; i < sizeof cases / sizeof *cases; i++) compare(cases[i].label, cases[i].stage, cases[i].object);
    printf("  the least share within 1 half step: %.3f %%\n", 100 * pov_compare_worst);
}

int main(int argc, char **argv)
{
    if (pov_compare_begin(argc, argv, "normals")) {
        RUN(test_normals_vs_povray);
        rt_run_end();
    }
    return check_summary("pov_normals");
}
