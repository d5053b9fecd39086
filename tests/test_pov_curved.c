/* The scene reader's superellipsoid, sphere_sweep and bicubic_patch through build/rt against
   fresh POV-Ray renders, pixel by pixel: superellipsoids from box-like to pinched, sweeps of
   the three splines (one with coincident points), patches at several step counts, with a
   phong highlight and a shadow on a floor, some transformed, some of glass.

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
    {"superellipsoid <1,1>", "superellipsoid { <1, 1> pigment { rgb <1, 0.3, 0.2> } finish { Hi } }"},
    {"superellipsoid <0.3,0.6>", "superellipsoid { <0.3, 0.6> rotate <20, 30, 0> pigment { rgb <0.3, 1, 0.4> } finish { Hi } }"},
    {"superellipsoid <0.05,0.1>", "superellipsoid { <0.05, 0.1> rotate <-10, 40, 5> scale 0.8 pigment { rgb <0.3, 0.5, 1> } finish { Hi } }"},
    {"superellipsoid <2,0.5>", "superellipsoid { <2, 0.5> rotate <30, 10, 0> pigment { rgb <1, 0.8, 0.2> } finish { Hi } }"},
    {"superellipsoid <2.5,2.5>", "superellipsoid { <2.5, 2.5> rotate <25, 35, 0> scale <1.2, 1, 1> pigment { rgb <1, 0.5, 1> } finish { Hi } }"},
    {"superellipsoid <4,0.2>", "superellipsoid { <4, 0.2> rotate <60, 20, 0> pigment { rgb <0.6, 1, 1> } finish { Hi } }"},
    {"glass superellipsoid", "superellipsoid { <0.4, 0.8> rotate <10, 25, 0> pigment { rgbf <0.9, 1, 0.9, 0.8> } "
                             "interior { ior 1.4 } finish { Hi } }"},
    {"sweep linear", "sphere_sweep { linear_spline 4, <-1.5, -0.5, 0>, 0.3, <-0.5, 0.6, 0.3>, 0.5, <0.6, -0.2, -0.4>, 0.2, "
                     "<1.4, 0.7, 0.2>, 0.4 pigment { rgb <1, 0.3, 0.2> } finish { Hi } }"},
    {"sweep cubic", "sphere_sweep { cubic_spline 6, <-2, 0, 0>, 0.1, <-1.5, -0.5, 0>, 0.3, <-0.5, 0.6, 0.3>, 0.5, "
                    "<0.6, -0.2, -0.4>, 0.2, <1.4, 0.7, 0.2>, 0.4, <2, 0, 0>, 0.1 tolerance 1e-4 "
                    "pigment { rgb <0.3, 1, 0.4> } finish { Hi } }"},
    {"sweep b_spline", "sphere_sweep { b_spline 6, <-2, 0, 0>, 0.1, <-1.5, -0.5, 0>, 0.3, <-0.5, 0.9, 0.3>, 0.6, "
                       "<0.6, -0.6, -0.4>, 0.2, <1.4, 0.7, 0.2>, 0.5, <2, 0, 0>, 0.1 rotate <0, 30, 10> "
                       "pigment { rgb <0.3, 0.5, 1> } finish { Hi } }"},
    {"sweep coincident points", "sphere_sweep { linear_spline 5, <-1, 0, 0>, 0.4, <-1, 0, 0>, 0.4, <0, 0.5, 0>, 0.3, "
                                "<0, 0.5, 0>, 0.6, <1, 0, 0.5>, 0.3 pigment { rgb <1, 0.8, 0.2> } finish { Hi } }"},
    {"glass sweep", "sphere_sweep { linear_spline 3, <-1.2, 0, 0>, 0.5, <0, 0.4, 0>, 0.3, <1.2, 0, 0.3>, 0.6 "
                    "pigment { rgbf <0.9, 1, 0.9, 0.8> } interior { ior 1.4 } finish { Hi } }"},
    {"bicubic 3 x 2", "bicubic_patch { type 0 u_steps 3 v_steps 2 <-1.5, -0.5, -1>, <-0.5, 0.5, -1.2>, <0.5, -0.3, -1>, "
                      "<1.5, 0.2, -1.1> <-1.4, 0.3, -0.3>, <-0.5, 1.5, -0.4>, <0.5, 1.2, -0.3>, <1.5, -0.2, -0.2> "
                      "<-1.5, 0.1, 0.4>, <-0.5, -0.8, 0.3>, <0.5, 1.4, 0.4>, <1.4, 0.5, 0.3> <-1.5, -0.5, 1.2>, "
                      "<-0.5, 0.2, 1.1>, <0.5, 0.1, 1.2>, <1.5, -0.6, 1.1> pigment { rgb <1, 0.5, 1> } finish { Hi } }"},
    {"bicubic 0 x 0", "bicubic_patch { type 1 <-1.5, -0.5, -1>, <-0.5, 0.5, -1.2>, <0.5, -0.3, -1>, "
                      "<1.5, 0.2, -1.1> <-1.4, 0.3, -0.3>, <-0.5, 1.5, -0.4>, <0.5, 1.2, -0.3>, <1.5, -0.2, -0.2> "
                      "<-1.5, 0.1, 0.4>, <-0.5, -0.8, 0.3>, <0.5, 1.4, 0.4>, <1.4, 0.5, 0.3> <-1.5, -0.5, 1.2>, "
                      "<-0.5, 0.2, 1.1>, <0.5, 0.1, 1.2>, <1.5, -0.6, 1.1> pigment { rgb <0.6, 1, 1> } finish { Hi } }"},
    {"bicubic 5 x 4 rotated", "bicubic_patch { type 1 flatness 0 u_steps 5 v_steps 4 <-1.5, -0.5, -1>, <-0.5, 0.5, -1.2>, "
                      "<0.5, -0.3, -1>, <1.5, 0.2, -1.1> <-1.4, 0.3, -0.3>, <-0.5, 1.5, -0.4>, <0.5, 1.2, -0.3>, "
                      "<1.5, -0.2, -0.2> <-1.5, 0.1, 0.4>, <-0.5, -0.8, 0.3>, <0.5, 1.4, 0.4>, <1.4, 0.5, 0.3> "
                      "<-1.5, -0.5, 1.2>, <-0.5, 0.2, 1.1>, <0.5, 0.1, 1.2>, <1.5, -0.6, 1.1> rotate <-30, 20, 0> "
                      "pigment { rgb <1, 0.8, 0.2> } finish { Hi } }"},
    /* flatness: the control points' distance from the plane of the corners 00, 03 and 30,
       measured after the transforms (POV-Ray moves the control points) */
    {"bicubic flatness 0.3, scaled", "bicubic_patch { type 1 flatness 0.3 u_steps 6 v_steps 6 <0, 0, 2>, <1, 0, 0>, "
                      "<2, 0, 0>, <3, 0, -2> <0, 1, 0>, <1, 1, 0>, <2, 1, 0>, <3, 1, 0> <0, 2, 0>, <1, 2, 0>, <2, 2, 0>, "
                      "<3, 2, 0> <0, 3, 2>, <1, 3, 0>, <2, 3, 0>, <3, 3, -2> pigment { checker rgb <1, 0.2, 0.2>, rgb 1 "
                      "scale 0.5 } finish { Hi } translate <-1.5, -1.5, 0> scale 0.4 rotate <30, -60, 0> scale 2 }"},
    /* uv on a patch: its parameters (s along the rows of control points, t across them)
       mapped bilinearly through uv_vectors, default <0,0> <1,0> <1,1> <0,1> */
    {"bicubic uv_mapping, default uv", "bicubic_patch { type 1 flatness 0 u_steps 3 v_steps 2 <-1.5, -0.5, -1>, <-0.5, 0.5, -1.2>, <0.5, -0.3, -1>, "
                      "<1.5, 0.2, -1.1> <-1.4, 0.3, -0.3>, <-0.5, 1.5, -0.4>, <0.5, 1.2, -0.3>, <1.5, -0.2, -0.2> "
                      "<-1.5, 0.1, 0.4>, <-0.5, -0.8, 0.3>, <0.5, 1.4, 0.4>, <1.4, 0.5, 0.3> <-1.5, -0.5, 1.2>, "
                      "<-0.5, 0.2, 1.1>, <0.5, 0.1, 1.2>, <1.5, -0.6, 1.1> "
                      "pigment { uv_mapping checker rgb <1, 0.2, 0.2>, rgb 1 scale 0.25 } finish { Hi } }"},
    {"bicubic uv_vectors, one quad", "bicubic_patch { type 1 uv_vectors <0.2, 0.1> <0.9, 0.1>, <0.8, 0.7> <0.1, 0.9> <-1.5, -0.5, -1>, <-0.5, 0.5, -1.2>, <0.5, -0.3, -1>, "
                      "<1.5, 0.2, -1.1> <-1.4, 0.3, -0.3>, <-0.5, 1.5, -0.4>, <0.5, 1.2, -0.3>, <1.5, -0.2, -0.2> "
                      "<-1.5, 0.1, 0.4>, <-0.5, -0.8, 0.3>, <0.5, 1.4, 0.4>, <1.4, 0.5, 0.3> <-1.5, -0.5, 1.2>, "
                      "<-0.5, 0.2, 1.1>, <0.5, 0.1, 1.2>, <1.5, -0.6, 1.1> "
                      "pigment { uv_mapping checker rgb <0.2, 0.2, 1>, rgb 1 scale 0.1 rotate z * 20 } finish { Hi } }"},
    /* uv_mapping among the object's modifiers: the texture's own transforms in uv space, the
       object's not */
    {"bicubic uv_vectors, uv_mapping texture", "bicubic_patch { type 1 flatness 0 u_steps 4 v_steps 4 "
                      "uv_vectors <0, 0> <2, 0.5> <2.5, 2> <0.5, 1.5> <-1.5, -0.5, -1>, <-0.5, 0.5, -1.2>, <0.5, -0.3, -1>, "
                      "<1.5, 0.2, -1.1> <-1.4, 0.3, -0.3>, <-0.5, 1.5, -0.4>, <0.5, 1.2, -0.3>, <1.5, -0.2, -0.2> "
                      "<-1.5, 0.1, 0.4>, <-0.5, -0.8, 0.3>, <0.5, 1.4, 0.4>, <1.4, 0.5, 0.3> <-1.5, -0.5, 1.2>, "
                      "<-0.5, 0.2, 1.1>, <0.5, 0.1, 1.2>, <1.5, -0.6, 1.1> "
                      "uv_mapping texture { pigment { checker rgbf <1, 1, 1, 0.5> rgbf <0, 0, 1, 0.7> scale 1/3 } scale 0.5 "
                      "finish { Hi } } rotate <-20, 10, 0> scale 0.9 }"},
};

static void test_curved_vs_povray(void)
{
    size_t i;
    if (!povray_needed()) return;
    printf("superellipsoid, sphere_sweep, bicubic_patch, %d x %d, no antialiasing:\n", W, H);
    for (i = 0; i < sizeof cases / sizeof *cases; i++) compare(cases[i].label, cases[i].object);
    printf("  the least share within 1 half step: %.3f %%\n", 100 * pov_compare_worst);
}

int main(int argc, char **argv)
{
    if (pov_compare_begin(argc, argv, "curved")) {
        RUN(test_curved_vs_povray);
        rt_run_end();
    }
    return check_summary("pov_curved");
}
