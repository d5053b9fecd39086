/* Scene reader features that POV-Ray's sample scenes need, through build/rt against POV-Ray
   pixel by pixel (at least 99.9 % of the pixels within one half-float step): isosurfaces
   inside CSG; glass children of CSG, which refract by their own interiors; light_source { ID
   modifiers }, a copy of a declared light (or, as POV-Ray takes it, of any object) moved by
   its transforms (radiosity/cornell.pov's grid of area lights).

   build/rt must exist (make builds it first); RT_BIN names another. */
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

static void compare(const char *label, const char *object)
{
    char scene[8192];
    pov_compare_opts o = {W, H, NULL, 0, 0};
    snprintf(scene, sizeof scene, POV_COMPARE_STAGE "#include \"functions.inc\"\n%s\n", object);
    pov_compare(label, scene, o);
}

static const struct { const char *label, *object; } csg_cases[] = {
    {"isosurface minus spheres (stackergold's cube)",
     "difference { isosurface { function { f_rounded_box(x, y, z, 0.1, 0.8, 0.8, 0.8) } contained_by { box { -0.8, 0.8 } } }\n"
     "  sphere { 0, 1 scale <0.7, 0.7, 0.1> translate -0.8 * z pigment { rgb <1, 0.3, 0.2> } }\n"
     "  sphere { 0, 1 scale <0.7, 0.7, 0.1> translate 0.8 * y rotate x * 0 pigment { rgb <0.2, 1, 0.3> } }\n"
     "  rotate y * 25 pigment { rgb <0.9, 0.8, 0.4> } finish { Hi } }"},
    {"box minus an isosurface sphere, all_intersections",
     "difference { box { <-1.2, -0.9, -0.6>, <1.2, 0.5, 0.6> }\n"
     "  isosurface { function { sqrt(x*x + y*y + z*z) - 0.8 } all_intersections contained_by { box { -1, 1 } } translate <0.3, 0.4, -0.5> pigment { rgb <0.3, 0.5, 1> } }\n"
     "  pigment { rgb <1, 0.7, 0.3> } finish { Hi } }"},
    {"isosurface in intersections (inverse) and a merge",
     "intersection { isosurface { function { f_torus(x, y, z, 0.8, 0.3) } max_trace 4 contained_by { box { <-1.2, -0.4, -1.2>, <1.2, 0.4, 1.2> } } rotate x * -30 }\n"
     "  box { <-2, -2, -2>, <0.4, 2, 2> } pigment { rgb <0.6, 1, 0.6> } finish { Hi } }\n"
     "intersection { box { -0.6, 0.6 } isosurface { function { sqrt(x*x + y*y + z*z) - 0.75 } all_intersections contained_by { sphere { 0, 0.8 } } inverse }\n"
     "  rotate <20, 30, 0> translate <-1.2, 0, 0.3> pigment { rgb <1, 0.5, 0.9> } finish { Hi } }\n"
     "merge { isosurface { function { sqrt(x*x + y*y + z*z) - 0.5 } contained_by { box { -0.6, 0.6 } } }\n"
     "  sphere { 0.4 * x, 0.35 } translate <1.3, 0.2, -0.5> pigment { rgbf <0.5, 0.9, 1, 0.6> } }"},
    /* the interior is the child's, not the CSG's: without that the ball does not refract */
    {"glass children of a difference and an intersection, their own interiors",
     "difference { sphere { 0, 0.9 texture { pigment { rgbf <1, 1, 1, 0.9> } finish { reflection 0.1 } } interior { ior 1.5 } }\n"
     "  box { <0.3, -1, -1>, <1, 1, 0> } translate -0.9 * x }\n"
     "intersection { sphere { 0, 0.8 pigment { rgbf <0.8, 1, 0.9, 0.8> } interior { ior 1.33 } }\n"
     "  box { -0.6, 0.6 pigment { rgbf <1, 0.9, 0.8, 0.7> } interior { ior 1.7 } } rotate y * 30 translate <1.1, 0, 0.2> }"},
};

static void test_csg_vs_povray(void)
{
    size_t i;
    if (!povray_needed()) return;
    printf("isosurfaces in CSG, %d x %d, no antialiasing:\n", W, H);
    for (i = 0; i < sizeof csg_cases / sizeof *csg_cases; i++) compare(csg_cases[i].label, csg_cases[i].object);
}

static const struct { const char *label, *object; } light_cases[] = {
    {"a declared area light with fading, copied into a grid by light_source { L translate }",
     "#declare L = light_source { <0, 2.5, 0>, rgb <1, 0.8, 0.6>\n"
     "  area_light x * 0.4, z * 0.4, 3, 3 adaptive 1 fade_power 2 fade_distance 1.5 };\n"
     "#declare i = 0; #while (i < 2) #declare j = 0; #while (j < 2)\n"
     "  light_source { L translate <i * 1.6 - 0.8, 0, j * 1.6 - 0.8> }\n"
     "#declare j = j + 1; #end #declare i = i + 1; #end\n"
     "sphere { <0, 0, 0>, 0.8 pigment { rgb 0.9 } finish { Hi } }"},
    {"a spot light copied and turned; an object copied by light_source { S }",
     "#declare L = light_source { <2, 3, -2>, rgb 0.8 spotlight point_at 0 radius 10 falloff 20 };\n"
     "light_source { L rotate y * 70 }\n"
     "#declare S = sphere { 0, 0.6 pigment { rgb <0.3, 0.6, 1> } finish { Hi } };\n"
     "light_source { S translate <0.7, 0, 0> }\n"
     "object { S translate <-0.9, 0.1, 0> }"},
};

static void test_light_copy_vs_povray(void)
{
    size_t i;
    if (!povray_needed()) return;
    printf("light_source { ID ... }, %d x %d, no antialiasing:\n", W, H);
    for (i = 0; i < sizeof light_cases / sizeof *light_cases; i++) compare(light_cases[i].label, light_cases[i].object);
}

/* a copied light takes only transforms, as an object { } of a light does */
static void test_light_copy_errors(void)
{
    static const rt_refused bad[] = {
        {"#declare L = light_source { 0, 1 };\nlight_source { L shadowless }\n", "s.pov:2:18:", "expected a transform or '}'"},
        {"#declare L = light_source { 0, 1 };\nlight_source { L, 1 }\n", "s.pov:2:17:", "expected a transform or '}'"},
    };
    check_refused(bad, sizeof bad / sizeof *bad);
}

int main(int argc, char **argv)
{
    if (pov_compare_begin(argc, argv, "features")) {
        RUN(test_csg_vs_povray);
        RUN(test_light_copy_errors);
        RUN(test_light_copy_vs_povray);
        printf("  the least share within 1 half step: %.3f %%\n", 100 * pov_compare_worst);
        rt_run_end();
    }
    return check_summary("pov_features");
}
