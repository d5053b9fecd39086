/* The object pattern (validate/pov/inside.c, pigment.c) through build/rt against fresh POV-Ray
   renders, pixel by pixel: object { OBJECT A, B } is B inside the object and A outside, in
   pigments (colours, pigments, none: checker's blue and green), textures (a list of
   textures, as advanced/object_pattern.pov has it) and normals (a list of normals); an
   identifier or an object written in place; the pattern's transforms move the object with
   the pattern, the object's own transforms go first; CSG (difference, intersection, merge,
   inverse pushed down as POV-Ray inverts a CSG), an infinite object (a plane), points on
   the surface (a box face in the plane that shows the pattern), turbulence; a triangle, a
   mesh and a light source, which POV-Ray takes and which are never inside (also in an
   inverse union). A missing object or list is refused at its place.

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
#include <string.h>

#define W 96
#define H 72

/* flat-lit, so that the pattern's colours are the pixels */
#define FLAT " finish { ambient 1 diffuse 0 }"
#define OBJS                                                                                       \
    "#declare S = sphere { 0, 0.8 scale <1, 0.6, 1> };\n"                                          \
    "#declare D = difference { box { -0.7, 0.7 } cylinder { -y, y, 0.4 } rotate x * 30 };\n"       \
    "#declare T = triangle { <-2, -2, 0>, <2, -2, 0>, <0, 2, 0> };\n"

static const struct { const char *label, *object; } cases[] = {
    {"colours on a plane: outside the first, inside the second; pattern scaled and turned",
     "plane { y, -1.01 pigment { object { S rgb <1, 0.4, 0.2>, rgb <0.2, 0.8, 0.3> } scale 2 rotate y * 20 }" FLAT " }"},
    {"no colours (checker's blue and green), one colour; an object in place",
     "plane { z, 1 pigment { object { sphere { 0, 1 } } scale <1.5, 1, 1> translate -1.2 * x }" FLAT " }\n"
     "sphere { <1.2, 0.3, -0.5>, 0.9 pigment { object { box { -0.5, 0.5 rotate <20, 30, 0> } rgb <1, 1, 0.5> } } finish { Hi } }"},
    {"a difference and an inverse difference, pigment lists, the object's own transforms",
     "box { <-2.2, -1, -0.1>, <2.2, 1.2, 0.1> rotate y * 10\n"
     "  pigment { object { D pigment { gradient x color_map { [0 rgb <1, 0.2, 0.2>] [1 rgb <0.2, 0.2, 1>] } },\n"
     "    pigment { checker rgb 1, rgb <0.4, 0.9, 0.4> scale 0.2 } } translate -1.1 * x }" FLAT " }\n"
     "plane { y, -1.005 pigment { object { object { D inverse scale 1.3 } rgb <0.9, 0.8, 0.3>, rgb <0.3, 0.3, 0.4> } translate 1.2 * x }" FLAT " }"},
    {"intersection, merge and an inverse union (inverted child by child)",
     "plane { z, 0.5 pigment { object { union { sphere { -0.9 * x, 0.6 } box { <0.2, -0.5, -1>, <1.4, 0.6, 1> } inverse }\n"
     "    rgb <0.9, 0.3, 0.6>, rgb <0.3, 0.7, 0.9> } translate 0.3 * y }" FLAT " }\n"
     "plane { y, -1.005 pigment { object { intersection { sphere { 0, 1.2 } box { <-2, -1, -0.5>, <2, 1, 2> } }\n"
     "    rgb <1, 0.9, 0.6>, rgb <0.4, 0.2, 0.1> } rotate y * 40 }" FLAT " }\n"
     "sphere { <0, 0.2, -1.6>, 0.5 pigment { object { merge { cylinder { -x, x, 0.2 } cylinder { -y, y, 0.2 } } rgb 0.2, rgb 1 }\n"
     "  scale 0.5 translate <0, 0.2, -2.1> } finish { Hi } }"},
    {"an infinite object (a plane) turned, and turbulence",
     "sphere { 0, 1.1 pigment { object { plane { x, 0 rotate z * 30 } rgb <0.8, 0.2, 0.2>, rgb <0.9, 0.9, 0.9> }\n"
     "  turbulence 0.3 } finish { Hi } }"},
    {"points on the surface: a box face lies in the plane that shows the pattern",
     "plane { z, 0 pigment { object { box { <-1, -1, 0>, <1, 1, 1> } rgb <1, 0, 0>, rgb <0, 1, 0> } }" FLAT " }\n"
     "plane { y, 0 pigment { object { sphere { 0, 1 } rgb <0.2, 0.2, 1>, rgb <1, 1, 0> } } " FLAT " translate -1.005 * y }"},
    {"a triangle, a mesh, a light source: never inside, inverted or in an inverse union",
     "plane { z, 1 pigment { object { T rgb <1, 0, 0>, rgb <0, 1, 0> } }" FLAT " translate -1.5 * x }\n"
     "plane { y, -1.01 pigment { object { union { object { T } sphere { 0, 1 } inverse } rgb <1, 0.5, 0>, rgb <0, 0.5, 1> } }" FLAT " }\n"
     "sphere { <1.2, 0.4, 0>, 0.7 pigment { object { mesh { triangle { -x, x, y } } rgb 0.8, rgb 0.1 } }" FLAT " }\n"
     "sphere { <-1.2, 0.4, 0>, 0.7 pigment { object { light_source { 0 rgb 1 } rgb <0.5, 0.8, 1>, rgb 0.1 } }" FLAT " }"},
    {"a texture list (object_pattern.pov's form) with a warp after it",
     "cylinder { -y, 1.2 * y, 0.8 texture { object { text { ttf \"cyrvetic.ttf\" \"rt\" 0.3, 0 scale 0.9 translate <-0.5, 0.1, -0.5> }\n"
     "    texture { pigment { rgb <0.9, 0.9, 0.3> } finish { phong 0.6 } },\n"
     "    texture { pigment { rgb <0.3, 0.4, 1> } finish { Hi } } }\n"
     "  warp { cylindrical } } rotate y * 20 }"},
    {"a normal list",
     "sphere { 0, 1.1 pigment { rgb <1, 0.8, 0.6> } finish { Hi }\n"
     "  normal { object { D normal { bumps 0.8 scale 0.1 }, normal { dents 0.5 scale 0.2 } } } }"},
};

static void test_object_pattern_vs_povray(void)
{
    char scene[8192];
    pov_compare_opts o = {W, H, NULL, 0, 0};
    size_t i;
    if (!povray_needed()) return;
    printf("the object pattern, %d x %d, no antialiasing:\n", W, H);
    for (i = 0; i < sizeof cases / sizeof *cases; i++) {
        snprintf(scene, sizeof scene, "%s%s%s\n", POV_COMPARE_STAGE, OBJS, cases[i].object);
        pov_compare(cases[i].label, scene, o);
    }
}

/* A missing object, a wrong identifier and an unclosed list are refused where they are. */
static void test_object_pattern_errors(void)
{
    static const rt_refused bad[] = {
        {"plane { z, 0 pigment { object { rgb 1, rgb 0 } } }\n", "s.pov:1:33:", "an object identifier or an object"},
        {"#declare C = 3;\nplane { z, 0 pigment { object { C rgb 1 } } }\n", "s.pov:2:33:", "an object identifier or an object"},
        {"plane { z, 0 pigment { object sphere { 0, 1 } } }\n", "s.pov:1:31:", "'{'"},
        {"plane { z, 0 pigment { object { sphere { 0, 1 } rgb 1, rgb 0, rgb 1 } } }\n", "s.pov:1:63:", "'}'"},
        {"plane { z, 0 normal { object { sphere { 0, 1 } normal { bumps } } } }\n", "s.pov:1:23:",
         "needs 2 normals"},
    };
    check_refused(bad, sizeof bad / sizeof *bad);
}

int main(int argc, char **argv)
{
    if (pov_compare_begin(argc, argv, "object_pattern")) {
        RUN(test_object_pattern_errors);
        RUN(test_object_pattern_vs_povray);
        printf("  the least share within 1 half step: %.3f %%\n", 100 * pov_compare_worst);
        rt_run_end();
    }
    return check_summary("pov_object_pattern");
}
