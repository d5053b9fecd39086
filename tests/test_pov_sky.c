/* sky_sphere through build/rt against fresh POV-Ray renders, pixel by pixel: layered
   pigments (patterns, a checker, solid colours with filter and transmit) over the
   background, emission, the sky_sphere's transforms, a declared sky, the last of two
   sky_spheres, fog over the sky, and the sky seen in reflections and through refraction;
   in 3.7 scenes and in older ones, which layer differently.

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

static const char stage[] =
    "global_settings { assumed_gamma 1.0 }\n"
    "camera { location <0.3, 0.6, -3.2> look_at <0, 0.5, 0> }\n"
    "light_source { <3, 5, -4> rgb 1 }\n"
    "background { rgb <0.1, 0.2, 0.3> }\n";

#define LAYERS                                                                              \
    "  pigment { gradient y color_map { [0 rgb <1, 0.5, 0>] [1 rgbt <0, 0.2, 1, 0.5>] } }\n" \
    "  pigment { bozo color_map { [0.4 rgbf <1, 0.9, 0.8, 0.9>] [0.6 rgbft <1, 1, 1, 0.1, 0.2>] } scale 0.3 }\n"

static const struct { const char *label, *version, *scene; } cases[] = {
    {"two pattern layers, emission, rotated and moved, a mirror", "3.7",
     "sky_sphere {\n" LAYERS "  emission <0.8, 1, 1.2> rotate <10, 20, 5> translate 0.1 * y }\n"
     "sphere { 0, 0.7 finish { reflection 1 } pigment { rgb 0 } }\n"},
    {"the same in a 3.6 scene", "3.6",
     "sky_sphere {\n" LAYERS "  emission <0.8, 1, 1.2> rotate <10, 20, 5> translate 0.1 * y }\n"
     "sphere { 0, 0.7 finish { reflection 1 } pigment { rgb 0 } }\n"},
    {"checker over a transparent colour, glass", "3.7",
     "sky_sphere { pigment { rgbft <0.9, 0.8, 0.4, 0.3, 0.2> }\n"
     "  pigment { checker rgbt <1, 1, 1, 0.6>, rgb <0.2, 0.5, 0.2> scale 0.25 } scale <1, 2, 1> }\n"
     "sphere { <0, 0.5, 0>, 0.8 pigment { rgbf <1, 1, 1, 0.9> } interior { ior 1.5 } }\n"},
    {"solid colours with filter and transmit, no #version", NULL,
     "sky_sphere { pigment { rgbft <0.9, 0.8, 0.4, 0.1, 0.2> } pigment { rgbft <0.5, 0.6, 0.7, 0.2, 0.3> } }\n"
     "plane { y, -0.5 pigment { rgb <0.3, 0.6, 0.4> } finish { reflection 0.3 } }\n"},
    {"a declared sky, transformed again, the last of two, fog", "3.7",
     "#declare Sky = sky_sphere { pigment { marble turbulence 0.5 color_map { [0 rgb <0.2, 0.3, 0.9>] [1 rgb 1] } "
     "scale 0.5 } rotate z * 30 }\n"
     "sky_sphere { pigment { rgb 1 } }\n"
     "sky_sphere { Sky scale <1, 0.5, 1> }\n"
     "fog { distance 6 rgbt <0.7, 0.7, 0.8, 0.3> }\n"
     "box { <-0.6, -0.2, -0.6>, <0.6, 0.4, 0.6> rotate y * 30 pigment { rgb <1, 0.4, 0.2> } }\n"},
};

static void compare(const char *label, const char *version, const char *body)
{
    char scene[8192];
    pov_compare_opts o = {W, H, "--half", 0, 0};
    snprintf(scene, sizeof scene, "%s%s%s%s%s\n", version ? "#version " : "", version ? version : "",
             version ? ";\n" : "", stage, body);
    pov_compare(label, scene, o);
}

/* What is not a sky_sphere is refused where it stands. */
static void test_sky_errors(void)
{
    static const struct { const char *scene, *where, *what; } bad[] = {
        {"sky_sphere { }\n", "s.pov:1:1:", "at least one pigment"},
        {"sky_sphere { pigment { rgb 1 } finish { ambient 1 } }\n", "s.pov:1:32:", "in the sky_sphere"},
    };
    size_t i;
    for (i = 0; i < sizeof bad / sizeof *bad; i++) {
        check_case("refused: %s", bad[i].scene);
        if (!write_file("s.pov", bad[i].scene)) return;
        CHECK(rt("+Is.pov +Ort.exr +FE +W8 +H6 -A -D -V -GA") != 0);
        if (!CHECK(strstr(out_text, bad[i].where) != NULL && strstr(out_text, bad[i].what) != NULL))
            check_note("rt said: %s", out_text);
    }
}

static void test_sky_vs_povray(void)
{
    size_t i;
    if (!povray_needed()) return;
    printf("sky_sphere, %d x %d, no antialiasing:\n", W, H);
    for (i = 0; i < sizeof cases / sizeof *cases; i++) compare(cases[i].label, cases[i].version, cases[i].scene);
}

int main(int argc, char **argv)
{
    if (pov_compare_begin(argc, argv, "sky")) {
        RUN(test_sky_errors);
        RUN(test_sky_vs_povray);
        rt_run_end();
    }
    return check_summary("pov_sky");
}
