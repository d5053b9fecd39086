/* povray.h - what the tests that compare rt with a fresh POV-Ray render share. Include it
   after check.h, and link validate/compare/metrics.c (the Makefile's T_POVRAY).

   POV-Ray's EXR output is half float, so images are compared in half-float steps:
   vm_half_steps() of validate/compare/metrics.c (checked by tests/test_metrics.c), which rounds rt's
   floats to half the way OpenEXR does. Debian's povray.ini is always read (800x600, a
   display, PNG), so every run states the settings that matter. */
#ifndef RT_TESTS_POVRAY_H
#define RT_TESTS_POVRAY_H

#include "validate/compare/metrics.h"

#include <math.h>
#include <stdio.h>
#include <stdlib.h>

static int povray_present(void)
{
    return system("povray --version > /dev/null 2>&1") == 0;
}

/* For a test that compares with POV-Ray: where POV-Ray is missing, a failed check that says
   so, and 0. */
static int povray_needed(void)
{
    if (CHECK(povray_present())) return 1;
    check_note("povray is not installed (apt-get install povray); the comparisons were not run");
    return 0;
}

/* Runs `povray ARGS` in dir (where Debian's povray.conf lets it read and write) without a
   display, messages, gamma correction or quality shortcuts; its output goes to
   dir/povray.log. Returns system()'s status: 0 on success. Through tests/povray_run.sh,
   which reuses an earlier run's files for the very same input where RT_POVRAY_CACHE is set
   (make test sets it); run from elsewhere than the repository's root, POV-Ray always runs. */
static int povray_run(const char *dir, const char *args)
{
    char cmd[4096];
    FILE *f = fopen("tests/povray_run.sh", "r");
    int n;
    if (f) {
        fclose(f);
        n = snprintf(cmd, sizeof cmd, "sh tests/povray_run.sh '%s' %s", dir, args);
    } else {
        n = snprintf(cmd, sizeof cmd, "cd '%s' && povray %s -D -V -GA -UA +Q9 > povray.log 2>&1", dir, args);
    }
    if (n < 0 || n >= (int)sizeof cmd) return -1;
    return system(cmd);
}

/* Two RGB images of `pixels` pixels: the largest |a - b| and the pixels whose three
   channels all lie within 1 and within 2 half-float steps. */
typedef struct povray_diff { double max_abs; size_t within1, within2; } povray_diff;

#if defined(__GNUC__) || defined(__clang__)
__attribute__((unused))        /* test_povray.c keeps its own, which also finds the worst pixel */
#endif
static povray_diff povray_compare(const float *a, const float *b, size_t pixels)
{
    povray_diff r = {0, 0, 0};
    size_t i;
    for (i = 0; i < pixels; i++) {
        long s = 0;
        int k;
        for (k = 0; k < 3; k++) {
            long d = vm_half_steps(a[3 * i + k], b[3 * i + k]);
            double ad = fabs((double)a[3 * i + k] - b[3 * i + k]);
            if (d > s) s = d;
            if (ad > r.max_abs) r.max_abs = ad;
        }
        r.within1 += s <= 1;
        r.within2 += s <= 2;
    }
    return r;
}

#endif
