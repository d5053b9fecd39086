/* The scene reader's prism, polygon and text (validate/pov/prism.c) through build/rt against
   fresh POV-Ray renders, pixel by pixel: prisms of each spline with each sweep, several
   sub-curves (holes), open; polygons with holes; text in POV-Ray's fonts (kerning, offsets,
   a font named without .ttf), turned so that the walls show, some of glass (the inside
   matters there) and some in CSG (all of a ray's hits matter there); a phong highlight and a
   shadow on a floor.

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

/* As prism3.inc's camera: up along the direction, which POV-Ray renders mirrored. */
static const char stage_up_z[] =
    "#version 3.7;\n"
    "global_settings { assumed_gamma 1.0 }\n"
    "camera { location <-10, 10, -10> right x * 4 / 3 up z look_at <0, 0, 0> angle 20 }\n"
    "light_source { <3.1, 6.3, -4.2> rgb 1 }\n"
    "plane { y, -1.01 pigment { checker rgb 0.9, rgb <0.2, 0.3, 0.6> scale 0.71 } }\n"
    "#declare Hi = finish { phong 0.7 phong_size 25 };\n";

/* One object in a stage, rendered by both. */
static void compare(const char *label, const char *stage_text, const char *object)
{
    char scene[8192];
    pov_compare_opts o = {W, H, NULL, 0, 0};
    snprintf(scene, sizeof scene, "%s%s\n", stage_text, object);
    pov_compare(label, scene, o);
}

#define RING "<-1, -1>, <1, -1>, <1, 1>, <-1, 1>, <-1, -1>, <-0.5, -0.5>, <0.5, -0.5>, <0, 0.5>, <-0.5, -0.5>, " \
             "<1.2, 0>, <1.8, 0>, <1.5, 0.8>, <1.2, 0>"
#define BLOB "<0.3, -1>, <1, 0>, <0, 1.1>, <-1, 0>, <0, -1>, <1, 0>, <0, 1.1>, <-0.8, 0.2>, <-0.3, 0.5>, " \
             "<0, 0.2>, <-0.3, -0.4>, <-0.8, 0.2>, <-0.3, 0.5>"
static const struct { const char *label, *object; int up_z; } cases[] = {
    {"prism linear, three loops", "prism { 0, 0.8, 13, " RING " rotate <-30, 20, 0> pigment { rgb <1, 0.3, 0.2> } finish { Hi } }", 0},
    {"prism linear, conic sweep", "prism { conic_sweep linear_spline 0.4, 1, 13, " RING " translate -0.6 * y scale <1, 1.5, 1> "
                                  "rotate <-30, 20, 0> pigment { rgb <1, 0.3, 0.2> } finish { Hi } }", 0},
    {"prism linear, not closed", "prism { -0.3, 0.5, 4, <-1, -1>, <1, -1>, <1, 1>, <-1, 0.6> rotate <-20, 35, 0> "
                                 "pigment { rgb <1, 0.3, 0.2> } finish { Hi } }", 0},
    {"prism quadratic, hole", "prism { quadratic_spline -0.2, 0.4, 13, " BLOB " rotate <-35, 10, 0> pigment { rgb <0.3, 1, 0.2> } finish { Hi } }", 0},
    {"prism quadratic, conic, open", "prism { conic_sweep quadratic_spline 0.3, 1, 13, " BLOB " open translate -0.5 * y scale 1.5 "
                                     "rotate <-60, 10, 0> pigment { rgb <0.3, 1, 0.2> } finish { Hi } }", 0},
    {"prism cubic", "prism { cubic_spline 0, 0.5, 14, " BLOB ", <0, 0.2> rotate <-40, -20, 0> pigment { rgb <0.3, 0.5, 1> } finish { Hi } }", 0},
    {"prism cubic, conic sweep, sturm", "prism { conic_sweep cubic_spline 0.2, 1, 14, " BLOB ", <0, 0.2> sturm translate -0.6 * y "
                                        "scale <1.3, 1.5, 1.3> rotate <-30, 0, 10> pigment { rgb <0.3, 0.5, 1> } finish { Hi } }", 0},
    {"prism bezier, two loops", "prism { bezier_spline -0.3, 0.3, 16, <0, -1>, <1.4, -1>, <1.2, 1>, <0, 1>, <0, 1>, <-1.2, 1>, <-1.4, -1>, <0, -1>, "
                                "<0, -0.4>, <-0.5, -0.4>, <-0.5, 0.4>, <0, 0.4>, <0, 0.4>, <0.5, 0.4>, <0.5, -0.4>, <0, -0.4> "
                                "rotate <-45, 30, 0> pigment { rgb <1, 1, 0.2> } finish { Hi } }", 0},
    {"glass prism", "prism { -0.5, 0.5, 13, " RING " rotate <-50, 20, 0> pigment { rgbf <0.9, 0.95, 1, 0.8> } interior { ior 1.5 } finish { Hi } }", 0},
    {"prism in a difference", "difference { box { <-1.2, -0.3, -1.2>, <1.2, 0.3, 1.2> } prism { -1, 1, 13, " RING " scale 0.8 } "
                              "rotate <-40, 25, 0> pigment { rgb <1, 0.6, 0.2> } finish { Hi } }", 0},
    {"prism, camera up along the view", "prism { 0, 0.4, 13, " RING " pigment { rgb <1, 0.3, 0.2> } finish { Hi } }", 1},
    {"polygon with a hole", "polygon { 8, <-1, -1>, <1, -1>, <1, 1>, <-1, 1>, <-1, -1>, <-0.5, -0.5>, <0.5, -0.5>, <0, 0.5> "
                            "rotate <-60, 20, 0> pigment { rgb <1, 0.4, 1> } finish { Hi } }", 0},
    {"polygon, 3-D points", "polygon { 5, <-1, 0, -1>, <1, 0.3, -1>, <1, 0.8, 1>, <-1, 0.5, 1>, <-1, 0, -1> "
                            "pigment { rgb <1, 0.4, 1> } finish { Hi } }", 0},
    {"text", "text { ttf \"timrom.ttf\" \"Hag\" 0.4, 0 translate <-0.9, -0.3, 0> scale 1.3 rotate <-20, 30, 0> "
             "pigment { rgb <0.4, 1, 1> } finish { Hi } }", 0},
    {"text, kerning and an offset", "text { ttf \"timrom.ttf\" \"AVAT\" 0.3, <0.05, 0.1, 0.2> translate <-1, -0.3, 0> "
                                    "rotate <-30, -40, 0> pigment { rgb <0.4, 1, 1> } finish { Hi } }", 0},
    {"text, a font named without .ttf", "text { ttf \"cyrvetic\", \"R&b\", 0.5, 0 translate <-0.8, -0.2, 0> scale 1.2 "
                                        "rotate <10, 50, 0> pigment { rgb <0.4, 1, 1> } finish { Hi } }", 0},
    {"text in crystal.ttf", "text { ttf \"crystal.ttf\" \"Og\" 0.6, 0 translate <-0.6, -0.3, -0.3> scale 1.4 rotate <-20, 20, 0> "
                            "pigment { rgb <1, 0.9, 0.9> } finish { Hi } }", 0},
    {"glass text", "text { ttf \"timrom.ttf\" \"Og\" 0.6, 0 translate <-0.6, -0.3, -0.3> scale 1.4 rotate <-20, 20, 0> "
                   "pigment { rgbf <1, 0.9, 0.9, 0.7> } interior { ior 1.3 } finish { Hi } }", 0},
    {"text in a difference", "difference { box { <-1.3, -0.4, 0.1>, <1.3, 0.8, 0.4> } text { ttf \"timrom.ttf\" \"rt\" 1, 0 "
                             "translate <-0.4, -0.2, 0> scale <1.4, 1.4, 1> } rotate <-30, 20, 0> pigment { rgb <1, 0.6, 0.2> } finish { Hi } }", 0},
};

static void test_outlines_vs_povray(void)
{
    size_t i;
    if (!povray_needed()) return;
    printf("prism, polygon, text, %d x %d, no antialiasing:\n", W, H);
    for (i = 0; i < sizeof cases / sizeof *cases; i++)
        compare(cases[i].label, cases[i].up_z ? stage_up_z : stage, cases[i].object);
    printf("  the least share within 1 half step: %.3f %%\n", 100 * pov_compare_worst);
}

int main(int argc, char **argv)
{
    if (pov_compare_begin(argc, argv, "outline")) {
        RUN(test_outlines_vs_povray);
        rt_run_end();
    }
    return check_summary("pov_outline");
}
