/* The scene reader's julia_fractal (validate/pov/julia.c, examples/rt_shapes.h's rt_julia)
   through build/rt against fresh POV-Ray renders, pixel by pixel: quaternion sqr and cube,
   hypercomplex sqr and cube, a slice other than the default, low and high
   precision, few and many iterations, a transformed one, one in CSG (cut by a box, whose
   hits are all the crossings and whose inside is the iteration's) and a glass one (rays
   that leave its surface see nothing more of it, as in POV-Ray), each with a phong
   highlight and its shadow on a floor. Then the errors for what rt does not read. Not
   compared: hypercomplex reciprocal, whose sets are dust that fills the bounding sphere,
   where rounding flips single pixels (89 % of them within one step in one such render).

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

static const char stage[] = POV_COMPARE_STAGE;

static const struct { const char *label, *object; } cases[] = {
    {"quaternion sqr", "julia_fractal { <-0.083, 0.0, -0.83, -0.025> quaternion sqr max_iteration 8 precision 15 "
                       "rotate <20, 30, 0> pigment { rgb <1, 0.6, 0.3> } finish { Hi } }"},
    {"quaternion cube", "julia_fractal { <-0.03, 0.5, -0.2, -0.5> max_iteration 8 precision 15 quaternion cube "
                        "scale 1.3 pigment { rgb <0.4, 1, 0.5> } finish { Hi } }"},
    {"quaternion sqr, defaults", "julia_fractal { <-0.2, 0.6, 0.2, 0.2> pigment { rgb 0.9 } finish { Hi } }"},
    {"quaternion sqr, precision 400, slice",
     "julia_fractal { <0.49, 0.5, -0.34, 0.1> max_iteration 7 precision 400 slice <0.2, 0.1, 0, 1>, 0.15 "
     "rotate <110, 50, -60> pigment { rgb <0.6, 1, 0.5> } finish { Hi } }"},
    {"hypercomplex sqr", "julia_fractal { <0.2, 0.1, 0.59, -0.2> max_iteration 7 precision 20 sqr hypercomplex "
                         "scale 1.2 rotate <83, 0, -70> pigment { rgb <0.8, 0.65, 0.85> } finish { Hi } }"},
    {"hypercomplex, scaled unevenly", "julia_fractal { <-0.745, 0, 0.113, 0.05> max_iteration 9 precision 20 hypercomplex "
                                      "scale <0.6, 1.2, 0.6> rotate <135, -30, 0> pigment { rgb <0.9, 0.5, 0.6> } finish { Hi } }"},
    {"hypercomplex cube", "julia_fractal { <0.33, 0.54, 0.52, 0.32> max_iteration 6 precision 30 hypercomplex cube "
                          "rotate <-80, 30, -120> pigment { rgb <0.9, 0.6, 0.2> } finish { Hi } }"},
    {"intersection with a box", "intersection { julia_fractal { <-0.54, 0.57, 0.0, -0.37> max_iteration 8 precision 20 cube } "
                                "box { <-3, -3, -3>, <3, 3, 0.2> } rotate <0, 30, 110> scale 1.2 "
                                "pigment { rgb <0.7, 0.5, 0.9> } finish { Hi } }"},
    {"glass", "julia_fractal { <0.02, -0.02, 0.8, 0> max_iteration 10 precision 20 "
              "pigment { rgbf <0.8, 0.3, 0.2, 0.9> } finish { Hi reflection 0.1 } interior { ior 1.5 } "
              "rotate <40, -30, 120> }"},
};

static void test_julia_vs_povray(void)
{
    size_t i;
    if (!povray_needed()) return;
    printf("julia fractals, %d x %d, no antialiasing:\n", W, H);
    for (i = 0; i < sizeof cases / sizeof *cases; i++) {
        char scene[8192];
        pov_compare_opts o = {W, H, NULL, 0, 0};
        snprintf(scene, sizeof scene, "%s%s\n", stage, cases[i].object);
        pov_compare(cases[i].label, scene, o);
    }
    printf("  the least share within 1 half step: %.3f %%\n", 100 * pov_compare_worst);
}

/* A clear error, where it is, for what rt does not read */
static void test_refused(void)
{
    static const struct { const char *scene, *words; } bad[] = {
        {"julia_fractal { <0, 0, 0, 0> quaternion reciprocal }", "sqr and cube only"},
        {"julia_fractal { <0, 0, 0, 0> hypercomplex exp }", "'exp' function is not supported"},
        {"julia_fractal { <0, 0, 0, 0> slice <1, 0, 0, 0>, 0 }", "t component is zero"},
        {"julia_fractal { <0, 0, 0, 0> slice <0, 0, 0, 0>, 0 }", "slice vector is zero"},
        {"julia_fractal { <0, 0, 0, 0> max_iteration 100000 }", "max_iteration above"},
        {"julia_fractal { <0, 0, 0, 0> pwr 2, 2 }", "'pwr' is not supported"},
        {"julia_fractal { <0, 0, 0, 0> sphere { 0, 1 } }", "julia_fractal item"},
        {"julia_fractal { colour rgb 1 }", "numeric expression"},
    };
    size_t i;
    for (i = 0; i < sizeof bad / sizeof *bad; i++) {
        char scene[600];
        int rc;
        check_case("refused: %s", bad[i].scene);
        snprintf(scene, sizeof scene, "camera { location -3 * z look_at 0 }\n%s\n", bad[i].scene);
        if (!write_file("bad.pov", scene)) continue;
        rc = rt("+Ibad.pov +Obad.png +W8 +H8 -D -V");
        CHECK(rc != 0);
        CHECK(strstr(out_text, "bad.pov:2:") != NULL);
        if (!CHECK(strstr(out_text, bad[i].words) != NULL)) check_note("%s", out_text);
    }
}

int main(int argc, char **argv)
{
    if (pov_compare_begin(argc, argv, "fractal")) {
        RUN(test_julia_vs_povray);
        RUN(test_refused);
        rt_run_end();
    }
    return check_summary("pov_fractal");
}
