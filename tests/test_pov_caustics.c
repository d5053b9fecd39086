/* POV-Ray's fake caustics (interior { caustics }) and double_illuminate through build/rt
   against fresh POV-Ray renders, pixel by pixel: a glass ball's caustic on the floor (several
   strengths, a coloured filter with transmit, a bumpy ball whose perturbed normals shape it,
   the old syntax in the finish), a thin bumpy sheet crossed once, and a translucent box lit
   from behind with and without double_illuminate.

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

#define W 96
#define H 72

/* Looking down on a white floor under a parallel light straight above: the shadow of what
   follows is its caustic. */
static const char floor_stage[] =
    "#version 3.7;\n"
    "global_settings { assumed_gamma 1.0 }\n"
    "camera { orthographic location <0, 10, 0> direction -y right x * 3.2 up z * 2.4 }\n"
    "light_source { <0, 1000000, 0> rgb 1 parallel point_at <0, 0, 0> }\n"
    "plane { y, 0 pigment { rgb 1 } finish { ambient 0 diffuse 1 } }\n";

static void floor_case(const char *label, const char *object)
{
    char scene[2048];
    pov_compare_opts o = {W, H, NULL, 0, 0};
    snprintf(scene, sizeof scene, "%s%s", floor_stage, object);
    pov_compare(label, scene, o);
}

static void test_caustics_vs_povray(void)
{
    if (!povray_needed()) return;
    floor_case("caustics 1 under a glass ball",
               "sphere { <0.2, 2, 0.1>, 1 pigment { rgbf <1, 1, 1, 0.5> } finish { ambient 0 diffuse 0 }\n"
               "  interior { ior 1.5 caustics 1 } no_image }\n");
    floor_case("caustics 0.5, 2 and 0 side by side",
               "#declare G = pigment { rgbf <1, 1, 1, 0.6> }\n"
               "sphere { <-1.05, 2, 0>, 0.5 pigment { G } interior { caustics 0.5 } no_image }\n"
               "sphere { <0, 2, 0>, 0.5 pigment { G } interior { caustics 2 } no_image }\n"
               "sphere { <1.05, 2, 0>, 0.5 pigment { G } interior { caustics 0 } no_image }\n");
    floor_case("caustics with a coloured filter and transmit",
               "sphere { <0, 2, 0>, 1 pigment { rgbft <1, 0.5, 0.25, 0.3, 0.2> } interior { caustics 1 } no_image }\n");
    floor_case("caustics shaped by a bumpy ball's normals",
               "sphere { <0, 2, 0>, 1 pigment { rgbf <1, 1, 1, 0.5> } normal { bumps 0.8 scale 0.3 }\n"
               "  interior { ior 1.5 caustics 1 } no_image }\n");
    floor_case("caustics through a bumpy sheet, crossed once",
               "plane { y, 2 pigment { rgbf <1, 1, 1, 0.5> } normal { bumps 0.3 scale 0.3 }\n"
               "  interior { caustics 0.1 } no_image }\n");
    floor_case("caustics in the finish (old syntax)",
               "sphere { <0, 2, 0>, 1 pigment { rgbf <0.9, 1, 0.8, 0.7> } finish { caustics 1 ior 1.3 } no_image }\n");
    floor_case("caustics in a union of balls, one visible",
               "union { sphere { <-0.6, 1.5, 0>, 0.5 } sphere { <0.6, 1.5, 0>, 0.5 }\n"
               "  pigment { rgbf <1, 1, 1, 0.8> } finish { phong 0.5 } interior { caustics 1.5 } }\n");
}

static void test_double_illuminate_vs_povray(void)
{
    const char *stage =
        "#version 3.7;\n"
        "global_settings { assumed_gamma 1.0 }\n"
        "camera { location <2.5, 1.5, -4> look_at <0, 0.5, 0> }\n"
        "light_source { <-6, 4, 3> rgb 1.2 }\n"
        "light_source { <5, 5, -5> rgb 0.3 }\n"
        "plane { y, -0.01 pigment { checker rgb 0.8, rgb <0.2, 0.3, 0.5> } }\n";
    char scene[2048];
    pov_compare_opts o = {W, H, NULL, 0, 0};
    if (!povray_needed()) return;
    snprintf(scene, sizeof scene, "%s%s", stage,
             "box { <-0.05, 0, -1>, <0.05, 2, 1> pigment { rgbf <1, 0.9, 0.6, 0.7> }\n"
             "  finish { diffuse 0.8 brilliance 1.5 phong 0.4 specular 0.2 } double_illuminate }\n");
    pov_compare("double_illuminate: a translucent box lit from behind", scene, o);
    snprintf(scene, sizeof scene, "%s%s", stage,
             "box { <-0.05, 0, -1>, <0.05, 2, 1> pigment { rgbf <1, 0.9, 0.6, 0.7> }\n"
             "  finish { diffuse 0.8 brilliance 1.5 phong 0.4 specular 0.2 } }\n");
    pov_compare("the same box without it", scene, o);
    snprintf(scene, sizeof scene, "%s%s", stage,
             "disc { <0, 1, 0>, <1, 0, -0.3>, 1 pigment { rgb <0.9, 0.7, 0.3> } double_illuminate }\n"
             "sphere { <0.2, 0.4, -1>, 0.3 pigment { rgb 1 } double_illuminate }\n");
    pov_compare("double_illuminate: an opaque disc and a ball", scene, o);
}

int main(int argc, char **argv)
{
    if (pov_compare_begin(argc, argv, "caustics")) {
        RUN(test_caustics_vs_povray);
        RUN(test_double_illuminate_vs_povray);
        rt_run_end();
    }
    return check_summary("pov_caustics");
}
