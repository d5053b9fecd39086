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

#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <sys/stat.h>
#include <sys/wait.h>
#include <unistd.h>

static double worst_share = 1;

#define W 96
#define H 72

static const char stage[] =
    "#version 3.7;\n"
    "global_settings { assumed_gamma 1.0 }\n"
    "camera { location <0.31, 2.13, -4.7> look_at <0.02, 0.21, 0.03> }\n"
    "light_source { <3.1, 6.3, -4.2> rgb 1 }\n"
    "plane { y, -1.01 pigment { checker rgb 0.9, rgb <0.2, 0.3, 0.6> scale 0.71 } }\n"
    "#declare Hi = finish { phong 0.7 phong_size 25 };\n";

/* One object in the stage, rendered by both. */
static void compare(const char *label, const char *object)
{
    char scene[8192], cmd[3000];
    float *a = NULL, *b = NULL;
    int aw, ah, bw, bh, rc;
    size_t n = (size_t)W * H;
    povray_diff d;
    check_case("%s", label);
    snprintf(scene, sizeof scene, "%s%s\n", stage, object);
    if (!write_file("s.pov", scene)) return;
    snprintf(cmd, sizeof cmd, "+Is.pov +Opov.exr +FE +W%d +H%d -A", W, H);
    if (!CHECK(povray_run(tmpdir, cmd) == 0)) { check_note("povray failed, see %s/povray.log", tmpdir); return; }
    snprintf(cmd, sizeof cmd, "cd '%s' && '%s' +Is.pov +Ort.exr +FE +W%d +H%d -A -D -V -GA > rt.out 2>&1", tmpdir, rt_bin, W, H);
    rc = system(cmd);
    if (!CHECK(WIFEXITED(rc) && WEXITSTATUS(rc) == 0)) { check_note("rt failed, see %s/rt.out", tmpdir); return; }
    a = read_image("rt.exr", &aw, &ah);
    b = read_image("pov.exr", &bw, &bh);
    if (CHECK(a && b && aw == W && ah == H && bw == W && bh == H)) {
        double share;
        d = povray_compare(a, b, n);
        share = (double)d.within1 / n;
        if (share < worst_share) worst_share = share;
        printf("  %-40s max |rt - POV-Ray| %.3g, %7.3f %% within 1 half step\n", label, d.max_abs, 100 * share);
        if (!CHECK(d.within1 >= 0.999 * n))
            check_note("%lu of %lu pixels within 1 step, %lu within 2", (unsigned long)d.within1, (unsigned long)n,
                       (unsigned long)d.within2);
    }
    rt_image_free(a);
    rt_image_free(b);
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
};

static void test_curved_vs_povray(void)
{
    size_t i;
    if (!povray_needed()) return;
    printf("superellipsoid, sphere_sweep, bicubic_patch, %d x %d, no antialiasing:\n", W, H);
    for (i = 0; i < sizeof cases / sizeof *cases; i++) compare(cases[i].label, cases[i].object);
    printf("  the least share within 1 half step: %.3f %%\n", 100 * worst_share);
}

int main(int argc, char **argv)
{
    check_init(argc, argv);
    if (!COMPARE_HERE) {
        /* they test build/rt, which is the same program whatever this test was compiled with */
        printf("the comparisons with POV-Ray run in the gcc configuration only\n");
        return check_summary("pov_curved");
    }
    if (!rt_run_begin("curved")) return check_summary("pov_curved");
    RUN(test_curved_vs_povray);
    rt_run_end();
    return check_summary("pov_curved");
}
