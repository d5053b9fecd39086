/* pov_compare.h - what the tests of the scene reader through build/rt against fresh POV-Ray
   renders (tests/test_pov_*.c) share: one scene rendered by both at the same size without
   antialiasing, compared pixel by pixel in half-float steps, and their main's set-up. Include
   it after check.h, povray.h and rt_run.h.

   The bar: at least 99.9 % of the pixels within one half-float step of POV-Ray's (POV-Ray
   writes half floats; rt's floats are rounded to half the way OpenEXR does), or, for a case
   that asks for it, every pixel equal to the half-float bit. */
#ifndef RT_TESTS_POV_COMPARE_H
#define RT_TESTS_POV_COMPARE_H

#include <stdio.h>
#include <string.h>

/* How a case is rendered and judged: the size, more of build/rt's options (such as --half)
   or NULL, whether every pixel must be equal, and the render threads of both programs (0:
   each its default). One thread for a case whose pixels depend on the order of the blocks
   (POV-Ray's shadow cache): with more, that order is the scheduler's, in both programs. */
typedef struct pov_compare_opts { int w, h; const char *rt_options; int exact, threads; } pov_compare_opts;

/* The stage of the shape tests: a camera, a light, a checkered floor that takes the shadow
   and Hi, a phong finish; the object under test follows it. */
#define POV_COMPARE_STAGE                                                                          \
    "#version 3.7;\n"                                                                              \
    "global_settings { assumed_gamma 1.0 }\n"                                                      \
    "camera { location <0.31, 2.13, -4.7> look_at <0.02, 0.21, 0.03> }\n"                          \
    "light_source { <3.1, 6.3, -4.2> rgb 1 }\n"                                                    \
    "plane { y, -1.01 pigment { checker rgb 0.9, rgb <0.2, 0.3, 0.6> scale 0.71 } }\n"             \
    "#declare Hi = finish { phong 0.7 phong_size 25 };\n"

/* The least share of pixels within one half step over the cases compared so far. */
static double pov_compare_worst = 1;

/* The scene text as tmpdir/s.pov, rendered by POV-Ray and by build/rt, compared; label names
   the case in the failures and in the line printed for it. */
RT_RUN_UNUSED static void pov_compare(const char *label, const char *scene, pov_compare_opts o)
{
    char cmd[300], wt[16] = "";
    float *a = NULL, *b = NULL;
    int aw, ah, bw, bh;
    size_t n = (size_t)o.w * o.h, k, exact = 0;
    povray_diff d;
    check_case("%s", label);
    if (!write_file("s.pov", scene)) return;
    if (o.threads > 0) snprintf(wt, sizeof wt, " +WT%d", o.threads);
    snprintf(cmd, sizeof cmd, "+Is.pov +Opov.exr +FE +W%d +H%d -A%s", o.w, o.h, wt);
    if (!CHECK(povray_run(tmpdir, cmd) == 0)) { check_note("povray failed, see %s/povray.log", tmpdir); return; }
    snprintf(cmd, sizeof cmd, "+Is.pov +Ort.exr +FE %s +W%d +H%d -A -D -V -GA%s", o.rt_options ? o.rt_options : "", o.w, o.h, wt);
    if (!CHECK(rt(cmd) == 0)) { check_note("rt failed: %s", out_text); return; }
    a = read_image("rt.exr", &aw, &ah);
    b = read_image("pov.exr", &bw, &bh);
    if (CHECK(a && b && aw == o.w && ah == o.h && bw == o.w && bh == o.h)) {
        double share;
        d = povray_compare(a, b, n);
        for (k = 0; k < n; k++)
            exact += vm_half_steps(a[3 * k], b[3 * k]) == 0 && vm_half_steps(a[3 * k + 1], b[3 * k + 1]) == 0 &&
                     vm_half_steps(a[3 * k + 2], b[3 * k + 2]) == 0;
        share = (double)d.within1 / n;
        if (share < pov_compare_worst) pov_compare_worst = share;
        printf("  %-56s max |rt - POV-Ray| %.3g, %7.3f %% within 1 half step, %7.3f %% equal\n", label, d.max_abs,
               100 * share, 100.0 * exact / n);
        if (o.exact) {
            if (!CHECK(exact == n)) check_note("%lu of %lu pixels equal", (unsigned long)exact, (unsigned long)n);
        } else if (!CHECK(d.within1 >= 0.999 * n)) {
            check_note("%lu of %lu pixels within 1 step, %lu within 2", (unsigned long)d.within1, (unsigned long)n,
                       (unsigned long)d.within2);
        }
    }
    rt_image_free(a);
    rt_image_free(b);
}

/* The start of such a test's main: 1 where its comparisons run here (then rt_run_end() must
   follow them). They test build/rt, which is the same program whatever the test was compiled
   with, so they run in the gcc configuration only; elsewhere the test checks nothing. */
RT_RUN_UNUSED static int pov_compare_begin(int argc, char **argv, const char *name)
{
    check_init(argc, argv);
    if (!COMPARE_HERE) {
        printf("the comparisons with POV-Ray run in the gcc configuration only\n");
        return 0;
    }
    return rt_run_begin(name);
}

#endif
