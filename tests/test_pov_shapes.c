/* The scene reader's shapes through build/rt against fresh POV-Ray renders, pixel by pixel:
   box, cylinder, cone, disc, torus, quadric, ellipsoids, polynomial surfaces (quartic,
   cubic, poly) and blobs, each at a few transforms
   (rotated, non-uniformly scaled, sheared by a matrix, nested), with a phong highlight and a
   shadow on a floor, some of glass (the inside matters there) and some inverse.

   build/rt must exist (make builds it first); RT_BIN names another. The bar: at least
   99.9 % of the pixels within one half-float step of POV-Ray's (POV-Ray writes half floats;
   rt's floats are rounded to half the way OpenEXR does). */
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

static const char stage[] = POV_COMPARE_STAGE;

/* One object in the stage, rendered by both. */
static void compare(const char *label, const char *object)
{
    char scene[8192];
    pov_compare_opts o = {W, H, NULL, 0, 0};
    snprintf(scene, sizeof scene, "%s%s\n", stage, object);
    pov_compare(label, scene, o);
}

static const struct { const char *label, *object; } cases[] = {
    {"box", "box { <-0.8, -1.01, -0.6>, <0.7, 0.5, 0.9> pigment { rgb <1, 0.3, 0.2> } finish { Hi } }"},
    {"box, corners swapped, rotated",
     "box { <0.6, 0.6, 0.6>, <-0.6, -0.6, -0.6> rotate <21, 33, 12> pigment { rgb <1, 0.3, 0.2> } finish { Hi } }"},
    {"box, non-uniform scale, rotated, nested",
     "object { box { -0.5, 0.5 scale <2, 0.7, 1.2> rotate y * 30 } rotate x * -20 translate <0, 0.2, 0> "
     "pigment { rgb <1, 0.6, 0.2> } finish { Hi } }"},
    {"glass box", "box { -0.7, 0.7 rotate y * 25 pigment { rgbf <0.9, 0.95, 1, 0.8> } finish { Hi } interior { ior 1.5 } }"},
    {"cylinder", "cylinder { <-0.9, -0.4, 0.2>, <0.8, 0.6, -0.1>, 0.5 pigment { rgb <0.3, 1, 0.2> } finish { Hi } }"},
    {"cylinder open, scaled", "cylinder { -y, y, 0.6 open scale <1.3, 0.8, 0.7> rotate z * 25 "
                              "pigment { rgb <0.3, 1, 0.2> } finish { Hi } }"},
    {"cylinder, negative radius", "cylinder { -y, 0.8 * y, -0.7 pigment { rgb <0.3, 1, 0.2> } finish { Hi } }"},
    {"cone", "cone { <0, -1, 0>, 0.9, <0.2, 0.9, 0.1>, 0.2 pigment { rgb <0.3, 0.5, 1> } finish { Hi } }"},
    {"cone to a point, open, rotated", "cone { -y, 0.8, y, 0 open rotate <-35, 20, 0> pigment { rgb <0.3, 0.5, 1> } finish { Hi } }"},
    {"cone, equal radii, matrix",
     "cone { -y, 0.5, y, 0.5 matrix <1, 0, 0,  0.4, 1, 0,  0, 0, 0.8,  0, 0.1, 0> pigment { rgb <0.3, 0.5, 1> } finish { Hi } }"},
    {"disc", "disc { <0, 0.2, 0>, <0.2, 1, -0.6>, 1.2 pigment { rgb <1, 1, 0.2> } finish { Hi } }"},
    {"disc with a hole, scaled", "disc { 0, -z, 1, 0.45 scale <1.4, 0.8, 1> rotate x * 40 translate 0.2 * y "
                                  "pigment { rgb <1, 1, 0.2> } finish { Hi } }"},
    {"torus", "torus { 0.8, 0.3 pigment { rgb <1, 0.4, 1> } finish { Hi } }"},
    {"torus sturm, rotated, non-uniform", "torus { 0.7, 0.25 sturm rotate x * 60 scale <1.2, 1.5, 0.8> "
                                          "pigment { rgb <1, 0.4, 1> } finish { Hi } }"},
    {"spindle torus", "torus { 0.3, 0.6 rotate <30, 0, 20> pigment { rgb <1, 0.4, 1> } finish { Hi } }"},
    {"glass torus", "torus { 0.75, 0.3 rotate x * -50 pigment { rgbf <1, 0.9, 0.9, 0.7> } interior { ior 1.3 } finish { Hi } }"},
    {"quadric ellipsoid", "quadric { <1, 2, 1.5>, <0.3, 0, 0>, <0, 0, 0>, -0.8 pigment { rgb <1, 0.7, 0.3> } finish { Hi } }"},
    {"quadric hyperboloid, clipped by nothing",
     "quadric { <1, -1, 1>, <0, 0, 0>, <0, 0, 0>, -0.2 scale 0.5 rotate z * 20 pigment { rgb <1, 0.7, 0.3> } finish { Hi } }"},
    {"ellipsoid", "sphere { 0, 0.6 scale <1.6, 0.7, 1> pigment { rgb <0.4, 1, 1> } finish { Hi } }"},
    {"rotated ellipsoid", "sphere { <0.1, 0.2, 0>, 0.5 scale <1.8, 0.6, 0.9> rotate <10, 40, 30> "
                          "pigment { rgb <0.4, 1, 1> } finish { Hi } }"},
    {"glass ellipsoid", "sphere { 0, 0.7 scale <1, 1.4, 0.8> rotate z * 30 pigment { rgbf <0.9, 1, 0.9, 0.8> } "
                        "interior { ior 1.45 } finish { Hi } }"},
    /* the clip moves with what follows clipped_by only: here the torus turns, its clip not */
    {"torus, rotated, then clipped, moved",
     "torus { 0.8, 0.3 rotate x * 90 clipped_by { box { <-1.2, 0, -0.4>, <1.2, 1.2, 0.4> } } rotate y * 20 "
     "translate <0, -0.2, 0> pigment { rgb <1, 0.4, 1> } finish { Hi } }"},
    {"box clipped twice, scaled between",
     "box { -0.7, 0.7 clipped_by { sphere { 0, 0.9 } } scale <1.4, 1, 1> clipped_by { plane { -x, 0.3 } } "
     "rotate y * 30 pigment { rgb <1, 0.3, 0.2> } finish { Hi } }"},
    {"inverse sphere", "sphere { 0, 0.8 inverse pigment { rgb <0.4, 1, 1> } finish { Hi } }"},
    {"inverse plane, box", "union { plane { z, 1.5 inverse pigment { rgb <0.8, 0.7, 0.6> } } "
                           "box { -0.5, 0.5 rotate y * 45 pigment { rgb <1, 0.3, 0.2> } finish { Hi } } }"},
};

/* POV-Ray's polynomial surfaces (their coefficients multiplied out from a closed form), and blobs */
#define PV_TORUS_Q "1, 0, 0, 0, 2, 0, 0, 2, 0, -1.3049999999999999, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 1, 0, 0, 2, 0, 0.94500000000000006, 0, 0, 0, 0, 1, 0, -1.3049999999999999, 0, 0.22325625000000002"
static const struct { const char *label, *object; } poly_cases[] = {
    {"quartic torus, sturm", "quartic { <" PV_TORUS_Q "> sturm rotate <-25, 10, 0> pigment { rgb <1, 0.4, 0.2> } finish { Hi } }"},
    {"quartic torus in an object, sturm, non-uniform",
     "object { quartic { <" PV_TORUS_Q "> } sturm scale <1.3, 1.6, 0.8> rotate x * 50 pigment { rgb <0.2, 0.8, 1> } finish { Hi } }"},
    {"glass quartic torus", "quartic { <" PV_TORUS_Q "> rotate x * -60 pigment { rgbf <1, 0.9, 0.9, 0.7> } "
                            "interior { ior 1.3 } finish { Hi } }"},
    {"cubic saddle, clipped by a box",
     "cubic { <0.5, 0, 0, 0, 0, 0, 0, -1.5, 0, 0, 0, 0, 0, 0, 0, -1, 0, 0, 0, 0> clipped_by { box { -0.9, 0.9 } } "
     "rotate y * 20 pigment { rgb <0.9, 0.9, 0.3> } finish { Hi } }"},
    {"poly 6: three spheres",
     "poly { 6, <"
     "1, 0, 0, -0.099999999999999978, 3, 0, 0.30000000000000004, 3, 0.39999999999999997, "
     "-0.66000000000000014, 0, 0, -0.19999999999999996, 0, 0, 0.09000000000000008, 0, "
     "-0.19999999999999996, 0.17999999999999999, 0.46674999999999994, 3, 0, 0.6000000000000002, "
     "6, 0.80000000000000004, -0.7200000000000002, 0, 0.6000000000000002, -0.54000000000000004, "
     "-0.37650000000000017, 3, 0.80000000000000004, -0.30000000000000032, -0.3115, -0.13020625, "
     "0, 0, -0.099999999999999978, 0, 0, 0.09000000000000008, 0, -0.19999999999999996, "
     "0.17999999999999999, -0.68525000000000003, 0, 0, 0.09000000000000008, "
     "-0.64800000000000002, -0.16222500000000001, 0, -0.099999999999999978, 0.17999999999999999, "
     "-0.18125000000000002, -0.064650000000000013, -0.015071250000000005, 1, 0, "
     "0.30000000000000004, 3, 0.39999999999999997, -0.060000000000000164, 0, 0.6000000000000002, "
     "-0.54000000000000004, -0.052500000000000033, 3, 0.80000000000000004, 0.29999999999999977, "
     "0.048499999999999967, -0.018006250000000029, 0, 0.30000000000000004, -0.54000000000000004, "
     "-0.052500000000000033, -0.085049999999999987, -0.015710624999999999, 1, "
     "0.39999999999999997, 0.35999999999999988, 0.048499999999999967, 0.048143749999999964, "
     "-0.0022837500000000037, 0.002559374999999997 "
     "> rotate y * 30 pigment { rgb <0.5, 1, 0.4> } finish { Hi } }"},
    {"inverse quartic torus in an intersection",
     "intersection { box { -1, 1 } quartic { <" PV_TORUS_Q "> inverse } rotate <30, 20, 0> "
     "pigment { rgb <1, 0.6, 0.8> } finish { Hi } }"},
    {"blob of spheres", "blob { threshold 0.6 component 1, 1, <0.75, 0, 0> sphere { <-0.375, 0.65, 0>, 1, 1 } "
                        "sphere { <-0.375, -0.65, 0>, 1, strength 1 } rotate y * 30 pigment { rgb <1, 0.3, 0.3> } finish { Hi } }"},
    {"blob: cylinders, a negative sphere, sturm, scaled",
     "blob { threshold 0.5 cylinder { <-1, 0, 0>, <1, 0, 0>, 0.6, 1 } cylinder { <0, 0, -1>, <0, 0, 1>, 0.6, 1 } "
     "sphere { <0, 0.4, 0>, 0.5, -2 } sturm hierarchy off scale <1.2, 0.9, 1> rotate <-30, 20, 0> "
     "pigment { rgb <0.3, 1, 0.5> } finish { Hi } }"},
    {"glass blob", "blob { threshold 0.5 sphere { <-0.4, 0, 0>, 0.9, 1.2 } sphere { <0.5, 0.2, 0.1>, 0.8, 1 } "
                   "cylinder { <-0.9, -0.5, -0.3>, <0.8, -0.4, 0.5>, 0.45, 1.4 } pigment { rgbf <0.9, 1, 0.9, 0.8> } "
                   "interior { ior 1.4 } finish { Hi } }"},
};

static void test_shapes_vs_povray(void)
{
    size_t i;
    if (!povray_needed()) return;
    printf("shapes, %d x %d, no antialiasing:\n", W, H);
    for (i = 0; i < sizeof cases / sizeof *cases; i++) compare(cases[i].label, cases[i].object);
    for (i = 0; i < sizeof poly_cases / sizeof *poly_cases; i++) compare(poly_cases[i].label, poly_cases[i].object);
    printf("  the least share within 1 half step: %.3f %%\n", 100 * pov_compare_worst);
}

int main(int argc, char **argv)
{
    if (pov_compare_begin(argc, argv, "shapes")) {
        RUN(test_shapes_vs_povray);
        rt_run_end();
    }
    return check_summary("pov_shapes");
}
