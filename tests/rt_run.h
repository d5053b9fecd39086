/* rt_run.h - what the tests that run build/rt on scene text share: the scratch folder, the
   binary, writing a scene, running rt on it and reading back its image. Include it after
   check.h and rt_image.h; the test's main sets tmpdir (mkdtemp) and rt_bin (RT_BIN, else
   build/rt). */
#ifndef RT_TESTS_RT_RUN_H
#define RT_TESTS_RT_RUN_H

#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <sys/wait.h>
#include <unistd.h>

/* build/rt is the same binary in every configuration: its comparisons run in one (gcc) */
#if defined(RT_FLOAT) || defined(__cplusplus) || defined(__clang__) || defined(__SANITIZE_ADDRESS__) || \
    defined(RT_NO_SIMD) || defined(__AVX2__)
#define COMPARE_HERE 0
#else
#define COMPARE_HERE 1
#endif

#if defined(__GNUC__) || defined(__clang__)
#define RT_RUN_UNUSED __attribute__((unused))
#else
#define RT_RUN_UNUSED
#endif

static char tmpdir[600], rt_bin[1200], out_text[8192];

/* tmpdir/name with text; 0 (and a failed check) where it cannot be written */
RT_RUN_UNUSED static int write_file(const char *name, const char *text)
{
    char path[1200];
    FILE *f;
    snprintf(path, sizeof path, "%s/%s", tmpdir, name);
    f = fopen(path, "w");
    if (!CHECK(f != NULL)) return 0;
    fputs(text, f);
    return CHECK(fclose(f) == 0);
}

/* build/rt ARGS in tmpdir: its exit status (128 for a signal), its stderr in out_text */
RT_RUN_UNUSED static int rt(const char *args)
{
    char cmd[4000], path[1200];
    FILE *f;
    size_t n;
    int rc;
    snprintf(cmd, sizeof cmd, "cd '%s' && '%s' %s > rt.out 2> rt.err", tmpdir, rt_bin, args);
    rc = system(cmd);
    snprintf(path, sizeof path, "%s/rt.err", tmpdir);
    out_text[0] = 0;
    if ((f = fopen(path, "r")) != NULL) {
        n = fread(out_text, 1, sizeof out_text - 1, f);
        out_text[n] = 0;
        fclose(f);
    }
    return WIFEXITED(rc) ? WEXITSTATUS(rc) : 128;
}

/* tmpdir/name as linear RGB floats, or NULL with the reader's message printed */
/* Scenes build/rt must refuse: each written as tmpdir/s.pov and rendered, rt must fail with a
   message that holds `where` (file:line:column) and `what`. */
typedef struct rt_refused { const char *scene, *where, *what; } rt_refused;

RT_RUN_UNUSED static void check_refused(const rt_refused *bad, size_t n)
{
    size_t i;
    for (i = 0; i < n; i++) {
        check_case("refused: %s", bad[i].scene);
        if (!write_file("s.pov", bad[i].scene)) return;
        CHECK(rt("+Is.pov +Ort.exr +FE +W8 +H6 -A -D -V -GA") != 0);
        if (!CHECK(strstr(out_text, bad[i].where) != NULL && strstr(out_text, bad[i].what) != NULL))
            check_note("rt said: %s", out_text);
    }
}

RT_RUN_UNUSED static float *read_image(const char *name, int *w, int *h)
{
    char path[1200];
    float *img = NULL;
    rt_image_error e;
    snprintf(path, sizeof path, "%s/%s", tmpdir, name);
    if (rt_image_read(path, &img, w, h, &e) != RT_IMAGE_OK) { printf("  %s\n", e.message); return NULL; }
    return img;
}

/* The set-up of a test's main: rt_bin (RT_BIN, else build/rt under the working directory),
   which must exist, and the scratch folder tmpdir ($TMPDIR/rt_test_<name>_XXXXXX). 0, with a
   failed check, where either is missing. */
RT_RUN_UNUSED static int rt_run_begin(const char *name)
{
    const char *t = getenv("TMPDIR"), *bin = getenv("RT_BIN");
    char cwd[800];
    if (!CHECK(getcwd(cwd, sizeof cwd) != NULL)) return 0;
    if (bin && *bin) snprintf(rt_bin, sizeof rt_bin, "%s", bin);
    else snprintf(rt_bin, sizeof rt_bin, "%s/build/rt", cwd);
    if (!check_listing() && access(rt_bin, X_OK) != 0) {
        printf("FAIL: %s is missing (make build/rt)\n", rt_bin);
        CHECK(0);
        return 0;
    }
    snprintf(tmpdir, sizeof tmpdir, "%s/rt_test_%s_XXXXXX", t && *t ? t : "/tmp", name);
    return CHECK(mkdtemp(tmpdir) != NULL);
}

/* removes the scratch folder */
RT_RUN_UNUSED static void rt_run_end(void)
{
    char cmd[800];
    snprintf(cmd, sizeof cmd, "rm -rf '%s'", tmpdir);
    CHECK(system(cmd) == 0);
}

#endif
