/* build/rt, the command line: POV-Ray's options and their errors, exit codes, INI and GNU
   long forms, the output formats, no partial output (also when killed), and images of every
   camera type, antialiasing mode and pattern pigment against POV-Ray renders of the same
   files with the same options.

   build/rt must exist (make builds it first); RT_BIN names another. The comparisons print
   the largest |rt - POV-Ray| and the share of pixels within one half-float step (POV-Ray
   writes half floats, rt 32-bit floats, which are rounded to half here). The bar: every pixel
   within 2 steps and at least 99 % within 1.

   Every part tests build/rt, one program whatever this test was compiled with; what the
   configurations would change is only this test's own reading of rt's PNG and OpenEXR files
   (rt_image.h), which test_image checks in each of them. So the test runs in the gcc
   configuration only (tests/rt_run.h's COMPARE_HERE). */
#define _POSIX_C_SOURCE 200809L
#include "rt.h"
#include "rt_image.h"
#include "check.h"
#include "povray.h"
#include "rt_run.h"

#include <dirent.h>
#include <math.h>
#include <signal.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <sys/stat.h>
#include <sys/types.h>
#include <sys/wait.h>
#include <time.h>
#include <unistd.h>

static int exists(const char *name)
{
    char path[1200];
    struct stat st;
    snprintf(path, sizeof path, "%s/%s", tmpdir, name);
    return stat(path, &st) == 0;
}

static void drop(const char *name)
{
    char path[1200];
    snprintf(path, sizeof path, "%s/%s", tmpdir, name);
    remove(path);
}

/* Runs build/rt with args in tmpdir; returns its exit status, its stderr in out_text. */
#define CHECK_RUN(args, status, text) check_run_(args, status, text, __FILE__, __LINE__)
static void check_run_(const char *args, int status, const char *text, const char *file, int line)
{
    int rc = rt(args);
    if (!CHECK_INT_AT(file, line, rc, status) || (text && !CHECK_AT(file, line, strcmp(out_text, text) == 0)))
        check_note("rt %s\n    stderr: %s    expected: %s", args, out_text, text ? text : "(any)");
}

/* Renders scene file `scene` with POV-Ray and with rt, both with `opts`, and compares: every
   pixel within 2 half-float steps and the share `within1` of them within 1; or, with
   `within1` at 0.999 or more, only that share within 1 step. */
static void compare_gated(const char *label, const char *scene, int w, int h, const char *opts, double within1)
{
    char cmd[3000], args[2000];
    float *a, *b;
    int aw, ah, bw, bh;
    size_t n = (size_t)w * h;
    povray_diff diff;
    check_case("%s", label);
    snprintf(cmd, sizeof cmd, "+I%s +Opov.exr +FE +W%d +H%d %s", scene, w, h, opts);
    if (!CHECK(povray_run(tmpdir, cmd) == 0)) { check_note("povray failed, see %s/povray.log", tmpdir); return; }
    snprintf(args, sizeof args, "+I%s +Ort.exr +FE +W%d +H%d -D -V -GA %s", scene, w, h, opts);
    if (!CHECK_INT(rt(args), 0)) { check_note("rt: %s", out_text); return; }
    a = read_image("rt.exr", &aw, &ah);
    b = read_image("pov.exr", &bw, &bh);
    if (CHECK(a && b && aw == w && ah == h && bw == w && bh == h)) {
        diff = povray_compare(a, b, n);
        printf("  %-44s max |rt - POV-Ray| %.3g, %6.2f %% within 1 half step\n", label, diff.max_abs, 100.0 * diff.within1 / n);
        if (!CHECK((within1 >= 0.999 || diff.within2 == n) && diff.within1 >= within1 * n))
            check_note("%lu of %lu pixels within 1 step, %lu within 2", (unsigned long)diff.within1,
                       (unsigned long)n, (unsigned long)diff.within2);
    }
    rt_image_free(a);
    rt_image_free(b);
    drop("rt.exr");
    drop("pov.exr");
}

static void compare(const char *label, const char *scene, int w, int h, const char *opts)
{
    compare_gated(label, scene, w, h, opts, 0.99);
}

static const char world[] =
    "light_source { <3.1, 5.3, -4.2> rgb 1 }\n"
    "plane { y, -1.01 pigment { checker rgb 1, rgb <0.2, 0.3, 0.8> scale 0.93 translate 0.07 } }\n"
    "sphere { <0.03, 0.02, 3.1>, 1.03 pigment { rgb <1, 0.3, 0.2> } finish { phong 0.5 reflection 0.2 } }\n"
    "sphere { <3.07, 0.51, 0.04>, 0.71 pigment { rgb <0.3, 1, 0.2> } }\n"
    "sphere { <-3.02, 0.52, 0.06>, 0.72 pigment { rgbf <0.9, 0.9, 0.2, 0.6> } interior { ior 1.4 } }\n"
    "sphere { <0.05, 0.53, -3.04>, 0.73 pigment { rgb <0.9, 0.2, 0.9> } }\n"
    "sphere { <0.06, 4.02, 0.03>, 0.74 pigment { rgb <0.2, 0.9, 0.9> } }\n"
    "triangle { <-1.3, -1, 1.5>, <-0.4, 1.7, 1.9>, <0.6, -0.9, 1.4> pigment { rgb <0.9, 0.8, 0.3> } }\n"
    "sphere { 0, 20.3 pigment { checker rgb <0.5, 0.4, 0.3>, rgb <0.1, 0.2, 0.1> scale 3.07 } finish { ambient 0.6 diffuse 0.2 } }\n";

/* The scene's console output: #debug text as it is, #warning and #error as POV-Ray prints
   them, in the scene's order, against POV-Ray's console between its "[Parsing...]" line and
   its "Fatal error" line. Every line is under 80 characters (POV-Ray wraps its console). */
static void test_console(void)
{
    static const char scene[] =
        "#version 3.7;\n"
        "#include \"msg.inc\"\n"
        "#macro Say(S) #debug concat(S, \"\\n\") #end\n"
        "#debug \"no newline, \"\n"
        "#debug concat(\"then \", str(1.5, 0, 2), \"\\n\")\n"
        "#warning\n"
        "  concat(\"over \",\n"
        "         \"two lines\")\n"
        "Say(\"from a macro\")\n"
        "#for (I, 1, 3) #debug str(I, 0, 0) #end\n"
        "#debug \"\\n\"\n"
        "camera { location -5*z look_at 0 }\n"
        "sphere { 0, 1 pigment { rgb 1 } }\n"
        "#error \"stop here\"\n"
        "#debug \"never\\n\"\n";
    char cmd[2000], path[1200], *pov, *p, *e;
    const char *rt_end;
    FILE *f;
    size_t n;
    check_case("console");
    if (!write_file("msg.pov", scene) ||
        !write_file("msg.inc", "#debug \"in the include\\n\"\n#warning \"include warning\"\n")) return;
    CHECK_INT(rt("+Imsg.pov +Omsg.png +W4 +H4 -D"), 1);
    rt_end = strstr(out_text, "rt: ");
    if (!CHECK(rt_end && strcmp(rt_end, "rt: msg.pov:14:1: Parse halted by #error directive: stop here\n") == 0))
        check_note("rt's stderr: %s", out_text);
    if (!povray_needed() || !rt_end) return;
    snprintf(cmd, sizeof cmd, "cd '%s' && povray +Imsg.pov +Omsg.png +W4 +H4 -D > pov.out 2>&1", tmpdir);
    CHECK(system(cmd) != 0);     /* the #error */
    snprintf(path, sizeof path, "%s/pov.out", tmpdir);
    if (!CHECK((f = fopen(path, "rb")) != NULL)) return;
    pov = (char *)calloc(1, 65536);
    n = fread(pov, 1, 65535, f);
    fclose(f);
    pov[n] = 0;
    p = strstr(pov, "[Parsing...]");
    p = p ? strchr(p, '\n') : NULL;
    e = p ? strstr(p, "Fatal error in parser") : NULL;
    if (CHECK(p && e)) {
        /* POV-Ray's error line comes last; rt says its error its own way (file:line:column) */
        *e = 0;
        e = strstr(p + 1, "Parse Error: Parse halted by #error directive: stop here");
        while (e && e > p + 1 && e[-1] != '\n') e--;
        if (CHECK(e != NULL)) {
            *e = 0;
            if (!CHECK(strlen(p + 1) == (size_t)(rt_end - out_text) && strncmp(p + 1, out_text, strlen(p + 1)) == 0))
                check_note("rt's console:\n%.*s\nPOV-Ray's:\n%s", (int)(rt_end - out_text), out_text, p + 1);
        }
    }
    free(pov);
    /* with the debug and warning streams off, only the error is left */
    CHECK_RUN("+Imsg.pov +Omsg.png +W4 +H4 -D -GD -GW", 1,
              "rt: msg.pov:14:1: Parse halted by #error directive: stop here\n");
}

/* Animation options: which of them make an animation (POV-Ray 3.7: unless the first and last
   frame are both unset or both 1), the frame's number and clock as the scene sees them, and
   the frame's number in the output name, padded to the last frame's digits. Each against
   POV-Ray's own run where POV-Ray is installed. */
static void test_animation(void)
{
    static const struct { const char *opts, *file; } runs[] = {
        {"", "fr.png"}, {"+KFI1 +KFF1", "fr.png"}, {"+KFI0", "fr.png"}, {"+KFF0", "fr.png"},
        {"+KFI1", "fr1.png"}, {"+KFF1", "fr1.png"}, {"+KFI5 +KFF5", "fr5.png"},
        {"+KFI3 +KFF2", "fr3.png"}, {"+KFI-2", "fr0.png"}, {"+KFI0 +KFF3", "fr0.png"},
        {"+KFI1 +KFF51 +SF2 +EF2", "fr02.png"}, {"+KFI1 +KFF120 +SF3 +EF3", "fr003.png"},
        {"+KFI2 +KFF4 +KI0.5 +KF1", "fr2.png"}, {"+KFI1 +KFF2 +K0.3", "fr1.png"},
        {"+K0.3", "fr.png"}, {"+KFI1 +KFF3 +SF2 +EF2 +Oout +FE", "out2.exr"},
    };
    static const char scene[] =
        "#version 3.7;\n"
        "#debug concat(\"@frame \", str(frame_number, 0, 0), \" clock \", str(clock, 0, 4),\n"
        "  \" on \", str(clock_on, 0, 0), \" delta \", str(clock_delta, 0, 3), \" frames \",\n"
        "  str(initial_frame, 0, 0), \"..\", str(final_frame, 0, 0), \" clocks \",\n"
        "  str(initial_clock, 0, 2), \"..\", str(final_clock, 0, 2), \"\\n\")\n"
        "camera { location -z look_at 0 }\n";
    char args[300], cmd[1600], rt_line[200], pov_line[200];
    size_t i;
    int pov = povray_needed();
    check_case("animation");
    if (!write_file("fr.pov", scene)) return;
    for (i = 0; i < sizeof runs / sizeof runs[0]; i++) {
        const char *l;
        snprintf(args, sizeof args, "+Ifr.pov +W4 +H4 -D %s", runs[i].opts);
        drop(runs[i].file);
        CHECK_INT(rt(args), 0);
        l = strstr(out_text, "@frame ");
        snprintf(rt_line, sizeof rt_line, "%.*s", l ? (int)strcspn(l, "\n") : 0, l ? l : "");
        if (!CHECK(exists(runs[i].file))) check_note("rt %s: no %s", args, runs[i].file);
        drop(runs[i].file);
        if (!pov) continue;
        snprintf(cmd, sizeof cmd, "cd '%s' && povray %s > pov.out 2>&1", tmpdir, args);
        if (!CHECK(system(cmd) == 0)) continue;
        if (!CHECK(exists(runs[i].file))) check_note("povray %s: no %s", args, runs[i].file);
        drop(runs[i].file);
        {
            char path[1200], *text = (char *)calloc(1, 65536);
            FILE *f;
            snprintf(path, sizeof path, "%s/pov.out", tmpdir);
            pov_line[0] = 0;
            if (text && (f = fopen(path, "rb")) != NULL) {
                size_t n = fread(text, 1, 65535, f);
                fclose(f);
                text[n] = 0;
                l = strstr(text, "@frame ");
                if (l) snprintf(pov_line, sizeof pov_line, "%.*s", (int)strcspn(l, "\n"), l);
            }
            free(text);
        }
        if (!CHECK(pov_line[0] && strcmp(rt_line, pov_line) == 0))
            check_note("%s\n    rt:      %s\n    POV-Ray: %s", args, rt_line, pov_line);
    }
}

/* CSG: intersection, difference and merge (transparent: no inner surfaces), each child
   with its own texture (the cut shows the cutter's), a no_shadow child, inverse, clipped_by,
   bounded_by, under transforms; and shared faces (on a box counts as inside: POV-Ray shows
   the subtracted box's faces there, mixed with noise on its side, so that case is checked
   in tests/test_csg.c and here only away from the shared faces; the merge is placed so
   that no pixel looks exactly through the circle where its spheres meet, where POV-Ray's
   own tolerance shows a speckle). */
static void test_csg(void)
{
    write_file("csg.pov",
        "#version 3.7;\nglobal_settings { assumed_gamma 1 }\n"
        "camera { location <0.1, 2.1, -5.2> look_at <0.02, 0.01, 0.03> angle 48 }\n"
        "light_source { <5.1, 10.2, -6.3> color rgb 1 }\n"
        "plane { y, -1.21 pigment { checker rgb 1 rgb 0.2 } }\n"
        "merge { sphere { <-0.51, 0, 0>, 1 } sphere { <0.49, 0, 0>, 1 } pigment { rgbf <1, 0.9, 0.8, 0.8> }"
        " finish { phong 0.6 } translate <-1.31, 0, 0.2> }\n"
        "intersection { sphere { <-0.5, 0, 0>, 1 } sphere { <0.5, 0, 0>, 1 pigment { rgb <0, 0, 1> } }"
        " box { -0.8, 0.8 } pigment { rgb <1, 0.5, 0> } rotate y * 31 translate <1.32, 0, 0> }\n"
        "difference { box { <-0.7, -1.2, -0.5>, <0.7, 0, 0.5> } sphere { <0, 0, -0.5>, 0.5 pigment { rgb <0, 1, 0> } no_shadow }"
        " plane { x, 0.4 inverse } pigment { rgb <1, 0, 0> } scale <1, 0.9, 1.1> translate <0, 0, -1.5> }\n"
        "sphere { 0, 0.4 clipped_by { plane { y, 0.1 } } pigment { rgb 1 } translate <0, 1, 0> bounded_by { box { -1, 1 } } }\n"
        "intersection { box { <-0.3, -0.3, -0.3>, <0.3, 0.3, 0.3> } sphere { 0, 0.4 inverse } pigment { rgb <1, 1, 0> }"
        " translate <-0.5, 1.6, -1> }\n");
    compare("csg", "csg.pov", 160, 120, "");
    drop("csg.pov");
}

static void test_cameras(void)
{
    static const char *const cams[] = {
        "location <0.1, 0.5, -5.1> look_at <0.02, 0.01, 0.03>",
        "perspective location <0.1, 0.5, -5.1> look_at <0.02, 0.01, 0.03> angle 70 sky <0.3, 1, 0>",
        "location <0.5, 1.1, -5.1> look_at <0.02, 0.01, 0.03> right -x * 4 / 3 up y",
        "location <0.02, 0.01, -5.1> direction <0, 0.1, 1.5> right <1, 0.2, 0> up <0, 2, 0>",
        "location <1.1, 2.1, -5.1> look_at 0.01 rotate y * 31 translate <0.5, 0, 0> scale 1.1",
        "orthographic location <0.1, 0.5, -5.1> look_at <0.02, 0.01, 0.03>",
        "orthographic location <0.1, 0.5, -5.1> look_at <0.02, 0.01, 0.03> angle 61",
        "orthographic location <0.1, 0.5, -5.1> look_at <0.02, 0.01, 0.03> right 8.1 * x up 6.1 * y",
        "fisheye location <0.01, 0.51, 0.02> look_at <0.01, 0.52, 1>",
        "fisheye location <0.01, 0.51, 0.02> look_at <0.01, 0.52, 1> angle 201",
        "ultra_wide_angle location <0.01, 0.51, 0.02> look_at <0.01, 0.52, 1>",
        "ultra_wide_angle location <0.01, 0.51, 0.02> look_at <0.01, 0.52, 1> angle 151",
        "omnimax location <0.01, 0.51, 0.02> look_at <0.01, 0.52, 1>",
        "omnimax location <0.01, 0.51, 0.02> look_at <0.01, 0.52, 1> right x up 1.2 * y",
        "panoramic location <0.01, 0.51, 0.02> look_at <0.01, 0.52, 1>",
        "spherical location <0.01, 0.51, 0.02> look_at <0.01, 0.52, 1>",
        "spherical location <0.01, 0.51, 0.02> look_at <0.01, 0.52, 1> angle 301, 121",
        "cylinder 1 location <0.01, 0.51, 0.02> look_at <0.01, 0.52, 1>",
        "cylinder 1 location <0.01, 0.51, 0.02> look_at <0.01, 0.52, 1> angle 121",
        "cylinder 2 location <0.01, 0.51, 0.02> look_at <0.01, 0.52, 1> angle 121",
        "cylinder 3 location <0.01, 0.51, 0.02> look_at <0.01, 0.52, 1>",
        "cylinder 4 location <0.01, 0.51, 0.02> look_at <0.01, 0.52, 1> angle 101",
    };
    size_t i;
    char scene[4096];
    if (!povray_needed()) return;
    printf("cameras, 48 x 36, no antialiasing:\n");
    for (i = 0; i < sizeof cams / sizeof *cams; i++) {
        snprintf(scene, sizeof scene, "#version 3.7;\nglobal_settings { assumed_gamma 1.0 }\ncamera { %s }\n%s", cams[i], world);
        write_file("cam.pov", scene);
        compare(cams[i], "cam.pov", 48, 36, "-A");
    }
}

static void test_antialiasing(void)
{
    static const char *const modes[] = {
        "+A0.3 -J", "+AM1 +A0.0 +R2 -J", "+AM1 +A0.1 +R4 -J", "+AM1 +A0.3 +R3 -J +AG1.8",
        "+AM2 +A0.3 -J", "+AM2 +A0.0 +R3 -J", "+AM2 +A0.1 +R1 -J", "+AM2 +A0.05 +R4 -J",
        "+AM2 +A0.0 +R3 -J +BS8", "+AM1 +A0.1 -J +SR0.2 +ER0.9", "+AM2 +A0.1 +R2 -J +SR5 +ER22",
    };
    char scene[4096];
    size_t i;
    if (!povray_needed()) return;
    printf("antialiasing without jitter, 40 x 30 (across a 32 x 32 block boundary):\n");
    snprintf(scene, sizeof scene, "#version 3.7;\nglobal_settings { assumed_gamma 1.0 }\n"
             "camera { location <0.1, 1.5, -4.2> look_at <0.02, 0.5, 0.03> right x * 4 / 3 }\n%s", world);
    write_file("aa.pov", scene);
    for (i = 0; i < sizeof modes / sizeof *modes; i++) compare(modes[i], "aa.pov", 40, 30, modes[i]);
    /* a fisheye's untraced corners are transparent to POV-Ray's colour difference */
    snprintf(scene, sizeof scene, "#version 3.7;\nglobal_settings { assumed_gamma 1.0 }\n"
             "camera { fisheye location <0.01, 0.51, 0.02> look_at <0.01, 0.52, 1> }\n%s", world);
    write_file("aafish.pov", scene);
    compare("fisheye +AM1 +A0.2 -J", "aafish.pov", 40, 30, "+AM1 +A0.2 -J");
    compare("fisheye +AM2 +A0.0 +R2 -J", "aafish.pov", 40, 30, "+AM2 +A0.0 +R2 -J");
}

/* One pixel, its right fifth covered by a white triangle (edge at x = 0.3): the value
   POV-Ray 3.7 gives with each antialiasing method, exactly. */
static void test_aa_values(void)
{
    static const struct { const char *opts; double want; } cases[] = {
        {"-A", 0}, {"+AM1 +A0.0 +R3 -J", 0.3}, {"+AM2 +A0.0 +R3 -J", 0.125}, {"+AM2 +A0.3 +R3 -J", 0.125},
        {"+AM2 +A0.0 +R4 -J", 0.1875}, {"+AM1 +A0.3 +R3", 0}, {"--samples 10", 0.2},
    };
    size_t i;
    write_file("edge.pov", "#version 3.7;\nglobal_settings { assumed_gamma 1.0 }\n"
               "camera { orthographic location <0, 0, -1> look_at 0 right x up y }\n"
               "triangle { <0.3, -10, 1>, <10, -10, 1>, <0.3, 10, 1> pigment { rgb 1 } finish { ambient 1 diffuse 0 } }\n");
    for (i = 0; i < sizeof cases / sizeof *cases; i++) {
        char args[400];
        float *img;
        check_case("%s", cases[i].opts);
        int w, h;
        snprintf(args, sizeof args, "+Iedge.pov +Oedge.exr +FE +W1 +H1 %s", cases[i].opts);
        if (!CHECK_INT(rt(args), 0)) continue;
        img = read_image("edge.exr", &w, &h);
        if (CHECK(img != NULL)) CHECK_NEAR(img[0], cases[i].want, 1e-6);
        rt_image_free(img);
    }
    check_case(NULL);
}

/* Pattern pigments (validate/pov/pigment.c on rt.h's pigment programs): every pattern, on
   spheres and planes, under pigment and object transforms, with colour maps (identifiers,
   the old two-colour entries, filter and transmit seen through and in shadows), colour
   lists, turbulence, wave forms and noise generators. The bar: 99.9 % of the pixels within
   one half-float step. */
static void test_patterns(void)
{
    static const char head[] =
        "#version 3.7;\nglobal_settings { assumed_gamma 1.0 }\n"
        "camera { location <0.2, 1.6, -5> look_at <0, 0.2, 0> right x * 4 / 3 angle 60 }\n"
        "light_source { <-4, 7, -5> rgb 1 }\nbackground { rgb <0.2, 0.3, 0.5> }\n";
    static const char *const scenes[][2] = {
        {"granite, marble, bozo; transmit",
         "#declare Glass = color_map { [0 rgbt <1, 0.9, 0.8, 0.7>] [0.45 rgbf <0.3, 0.6, 1, 0.5>]\n"
         "  [0.7, 1 color rgb <0.9, 0.3, 0.1> colour rgbft <0.1, 0.8, 0.2, 0.2, 0.3>] }\n"
         "sphere { <-1.1, 0.3, 0.5>, 0.9 pigment { granite colour_map { Glass } scale 1.7 rotate <10, 30, 0> } interior { ior 1.3 } }\n"
         "sphere { <1.1, 0.3, 0.5>, 0.9 pigment { marble turbulence 0.8 octaves 4 lambda 2.2 omega 0.6\n"
         "  color_map { [0 rgb 1] [0.5 rgb <0.2, 0.3, 0.9>] [1 rgb <0.9, 0.1, 0.2>] } scale 0.5 } rotate <20, 0, 35> translate 0.1 }\n"
         "plane { y, -0.6 pigment { bozo turbulence 0.3 color_map { [0.2 rgb <0.9, 0.8, 0.6>] [0.6 rgbt <0.3, 0.2, 0.1, 0.5>] }\n"
         "  scale <0.7, 1, 0.4> rotate 25 * y } }\n"},
        {"wood, agate, leopard, checker, hexagon",
         "sphere { <-1.5, 0.2, 0.5>, 0.7 pigment { wood turbulence 0.1 scale 0.3 rotate 70 * x } }\n"
         "sphere { <0, 0.2, 0.5>, 0.7 pigment { agate agate_turb 0.7 scale 0.6 } rotate 30 * y }\n"
         "sphere { <1.5, 0.2, 0.5>, 0.7 pigment { leopard color_map { [0 rgb 0.1] [0.6 rgb <1, 0.8, 0.2>] } scale 0.1 turbulence 0.4 } }\n"
         "plane { y, -0.6 pigment { checker rgb <0.9, 0.9, 0.8>, rgbt <0.2, 0.3, 0.4, 0.6> scale 0.7 rotate 30 * y } }\n"
         "plane { z, 6 pigment { hexagon rgb <1, 0.5, 0.2>, rgb 0.8 scale 0.4 rotate 90 * x } }\n"},
        {"crackle, onion, radial, gradient, brick",
         "sphere { <-1.5, 0.2, 0.5>, 0.7 pigment { crackle metric 1.5 offset 0.1 scale 0.3 color_map { [0 rgb 0] [0.4 rgb <0.9, 0.7, 0.4>] } } }\n"
         "sphere { <0, 0.2, 0.5>, 0.7 pigment { onion sine_wave frequency 3 phase 0.2 scale 0.4 } }\n"
         "sphere { <1.5, 0.2, 0.5>, 0.7 pigment { radial frequency 8 triangle_wave rotate 90 * x } }\n"
         "plane { y, -0.6 pigment { gradient <1, 0, 1> poly_wave 2.5 color_map { [0 rgb <0.1, 0.3, 0.2>] [1 rgb <1, 0.9, 0.3>] } scale 1.3 } }\n"
         "plane { z, 6 pigment { brick rgb 0.9, rgb <0.6, 0.2, 0.1> brick_size <1, 0.4, 0.7> mortar 0.07 rotate 90 * x } }\n"},
        {"the other patterns; noise generators",
         "global_settings { noise_generator 1 number_of_waves 5 }\n"
         "sphere { <-1.5, 1.3, 0.5>, 0.5 pigment { quilted control0 0.3 control1 0.8 scale 0.3 } }\n"
         "sphere { <-0.5, 1.3, 0.5>, 0.5 pigment { cells scale 0.2 } }\n"
         "sphere { <0.5, 1.3, 0.5>, 0.5 pigment { boxed scallop_wave scale 0.8 translate <0.6, 1.2, 0.3> } }\n"
         "sphere { <1.5, 1.3, 0.5>, 0.5 pigment { spherical cubic_wave scale 0.9 translate <1.3, 1.2, 0.4> } }\n"
         "sphere { <-1.5, 0.1, 0.5>, 0.5 pigment { ripples scale 0.3 } }\n"
         "sphere { <-0.5, 0.1, 0.5>, 0.5 pigment { waves scale 0.3 noise_generator 3 } }\n"
         "sphere { <0.5, 0.1, 0.5>, 0.5 pigment { bumps scale 0.2 noise_generator 2 } }\n"
         "sphere { <1.5, 0.1, 0.5>, 0.5 pigment { dents scale 0.2 } }\n"
         "plane { y, -0.6 pigment { wrinkles scale 0.5 } }\n"
         "plane { z, 6 pigment { spotted color_map { [0 rgb 0] [1 rgb <1, 0.6, 0.3>] } scale 0.5 } }\n"
         "plane { x, -6 pigment { cylindrical scale 2 } }\n"
         "plane { x, 6 pigment { planar scale 2 frequency 2 } }\n"},
    };
    char scene[8192];
    size_t i;
    if (!povray_needed()) return;
    printf("pattern pigments, 96 x 72, no antialiasing:\n");
    for (i = 0; i < sizeof scenes / sizeof *scenes; i++) {
        snprintf(scene, sizeof scene, "%s%s", head, scenes[i][1]);
        write_file("pat.pov", scene);
        compare_gated(scenes[i][0], "pat.pov", 96, 72, "-A", 0.999);
    }
    /* before #version 3.5 the default noise generator is 1 (POV-Ray's images differ) */
    write_file("pat.pov", "#version 3.1;\ncamera { orthographic location <0, 0, -5> look_at 0 right 4 * x up 3 * y }\n"
               "plane { z, 0 pigment { bozo scale 0.3 } finish { ambient 1 diffuse 0 } }\n");
    compare_gated("bozo in a #version 3.1 scene", "pat.pov", 64, 48, "-A", 0.999);
}

static void test_options(void)
{
    float *img, *img2;
    int w, h, w2, h2, i, same;
    write_file("s.pov", "#version 3.7;\nglobal_settings { assumed_gamma 1.0 }\n"
               "camera { location <0, 0, -3> look_at 0 right x * image_width / image_height }\n"
               "light_source { <5, 5, -5> rgb 1 }\nsphere { 0, 1 pigment { rgb <1, 0.5, 0.2> } }\n"
               "background { rgb <0.1, 0.2, 0.3> }\n");
    write_file("bad.pov", "#version 3.7;\nsphere { 0, 1 }\n  parametric { }\n");
    /* usage and errors: exit 2, one line */
    CHECK_RUN("", 2, NULL);
    CHECK_RUN("--help", 0, "");
    CHECK_RUN("--version", 0, "");
    CHECK_RUN("+Is.pov +Z", 2, "rt: +Z: option not supported by rt (rt --help lists the options)\n");
    CHECK_RUN("--frobnicate", 2, "rt: --frobnicate: unknown option (rt --help lists the options)\n");
    CHECK_RUN("+W100", 2, "rt: no scene file (+I<file>)\n");
    CHECK_RUN("+Is.pov +Wabc", 2, "rt: +Wabc: 'abc' is not a whole number from 1 to 65536\n");
    CHECK_RUN("+Is.pov +W0", 2, "rt: +W0: '0' is not a whole number from 1 to 65536\n");
    CHECK_RUN("+Is.pov +FN16", 2, "rt: +FN16: only 8-bit PNG is supported by rt\n");
    CHECK_RUN("+Is.pov +FT", 2, "rt: +FT: output type 'T' is not supported by rt (use N for PNG, E for OpenEXR, P for PPM)\n");
    CHECK_RUN("+Is.pov +UA", 2, "rt: +UA: alpha output is not supported by rt\n");
    CHECK_RUN("+Is.pov +D", 2, "rt: +D: rt has no display; use -D\n");
    CHECK_RUN("+Is.pov +Q5", 2, "rt: +Q5: rt renders at quality 9 only\n");
    CHECK_RUN("+Is.pov +AM3", 2, "rt: +AM3: '3' is not a whole number from 1 to 2\n");
    CHECK_RUN("+Is.pov Frobnicate=1", 2, "rt: Frobnicate: INI key not supported by rt\n");
    CHECK_RUN("+Is.pov Antialias=maybe", 2, "rt: Antialias: 'maybe' is not on or off\n");
    CHECK_RUN("nothere.ini", 2, "rt: nothere.ini: cannot open the INI file\n");
    CHECK_RUN("--width", 2, "rt: --width needs a value\n");
    CHECK_RUN("+Inothere.pov", 1, "rt: nothere.pov: cannot open the scene file\n");
    /* a scene error: exit 1, the reader's message, and no output file */
    CHECK_RUN("+Ibad.pov +Obad.png", 1, "rt: bad.pov:3:3: 'parametric' is not supported by rt\n");
    CHECK(!exists("bad.png"));
    /* an existing output file survives a failed render untouched */
    write_file("keep.png", "not a png");
    CHECK_RUN("+Ibad.pov +Okeep.png", 1, NULL);
    {
        char path[1200], buf[32] = {0};
        FILE *f;
        snprintf(path, sizeof path, "%s/keep.png", tmpdir);
        if (CHECK((f = fopen(path, "r")) != NULL)) {
            CHECK(fread(buf, 1, sizeof buf - 1, f) == 9 && strcmp(buf, "not a png") == 0);
            fclose(f);
        }
    }
    /* formats and names */
    CHECK_RUN("+Is.pov +W8 +H6 -D -V -GA", 0, "");
    CHECK(exists("s.png"));           /* POV-Ray's default name: the scene's, with .png */
    img = read_image("s.png", &w, &h);
    CHECK(img && w == 8 && h == 6);
    rt_image_free(img);
    CHECK_RUN("+Is.pov +W8 +H6 +Oout +FE -GA", 0, "");
    CHECK(exists("out.exr"));         /* the extension of the type is added */
    CHECK_RUN("+Is.pov +W8 +H6 +Oout.ppm +FP -GA", 0, "");
    CHECK(exists("out.ppm"));
    CHECK_RUN("+Is.pov +W8 +H6 +Oout2.exr -GA", 0, "");   /* the type from the name */
    img = read_image("out2.exr", &w, &h);
    CHECK(img && w == 8 && h == 6);
    /* centre pixel: the lit sphere; corner: the background */
    if (img) CHECK_NEAR(img[0], 0.1, 1e-6);
    rt_image_free(img);
    CHECK_RUN("+Is.pov +W8 +H6 +Oout3.exr --half -GA", 0, "");
    img = read_image("out3.exr", &w, &h);
    if (CHECK(img != NULL)) CHECK_NEAR(img[0], 0.0999755859375, 1e-9);   /* 0.1 in half */
    rt_image_free(img);
    /* INI files, KEY=value and long options mean the same as the switches */
    write_file("r.ini", "; a comment\n[section]\nInput_File_Name=s.pov\nOutput_File_Name=ini.exr\nWidth=16\n"
               "Height = 12\nAntialias=On\nAntialias_Threshold=0.0\nAntialias_Depth=2\nSampling_Method=2\n"
               "Jitter=off\n+WT2\nOutput_File_Type=E\n");
    CHECK_RUN("r.ini -GA", 0, "");
    CHECK_RUN("+Is.pov +Osw.exr +W16 +H12 +A0.0 +R2 +AM2 -J +WT1 -GA", 0, "");
    CHECK_RUN("--input s.pov --output=long.exr --width 16 --height=12 --threads 3 Antialias=on "
              "Antialias_Threshold=0 Antialias_Depth=2 Sampling_Method=2 Jitter=off --quiet", 0, "");
    img = read_image("ini.exr", &w, &h);
    img2 = read_image("sw.exr", &w2, &h2);
    same = img && img2 && w == 16 && h == 12 && w2 == 16 && h2 == 12;
    for (i = 0; same && i < 16 * 12 * 3; i++) same = img[i] == img2[i];
    CHECK(same);                      /* and the thread count changes nothing */
    rt_image_free(img);
    img = read_image("long.exr", &w, &h);
    same = img && img2 && w == 16 && h == 12;
    for (i = 0; same && i < 16 * 12 * 3; i++) same = img[i] == img2[i];
    CHECK(same);
    rt_image_free(img);
    rt_image_free(img2);
    /* jitter: rt's own sequence, the same every run */
    CHECK_RUN("+Is.pov +Oj1.exr +W16 +H12 +A0.0 +J -GA", 0, "");
    CHECK_RUN("+Is.pov +Oj2.exr +W16 +H12 +A0.0 +J0.5 +WT1 -GA", 0, "");
    CHECK_RUN("+Is.pov +Oj3.exr +W16 +H12 +A0.0 +J0.5 +WT2 -GA", 0, "");
    img = read_image("j2.exr", &w, &h);
    img2 = read_image("j3.exr", &w2, &h2);
    same = img && img2;
    for (i = 0; same && i < 16 * 12 * 3; i++) same = img[i] == img2[i];
    CHECK(same);
    rt_image_free(img);
    rt_image_free(img2);
    /* rows: +SR/+ER render some rows, the rest stays black */
    CHECK_RUN("+Is.pov +Orows.exr +W8 +H6 +SR2 +ER3 -GA", 0, "");
    img = read_image("rows.exr", &w, &h);
    if (CHECK(img != NULL)) {
        CHECK_NEAR(img[0], 0, 0);                  /* row 1: not rendered */
        CHECK_NEAR(img[3 * 8], 0.1, 1e-6);         /* row 2 */
        CHECK_NEAR(img[3 * 8 * 2], 0.1, 1e-6);     /* row 3 */
        CHECK_NEAR(img[3 * 8 * 3], 0, 0);          /* row 4: not rendered */
    }
    rt_image_free(img);
    CHECK_RUN("+Is.pov +Orows2.exr +W8 +H6 +SR0.3 +ER0.5 -GA", 0, "");   /* fractions: rows 2 and 3 */
    img = read_image("rows2.exr", &w, &h);
    if (CHECK(img != NULL)) {
        CHECK_NEAR(img[0], 0, 0);
        CHECK_NEAR(img[3 * 8], 0.1, 1e-6);
        CHECK_NEAR(img[3 * 8 * 2], 0.1, 1e-6);
        CHECK_NEAR(img[3 * 8 * 3], 0, 0);
    }
    rt_image_free(img);
    CHECK_RUN("+Is.pov +W8 +H6 +SR7 -GA", 2, "rt: +SR: the start row is outside the image\n");
    CHECK_RUN("+Is.pov +W8 +H6 +SR4 +ER3 -GA", 2, "rt: +SR/+ER: the start row is after the end row\n");
    /* statistics on stderr, unless -GA */
    CHECK_RUN("+Is.pov +Ostats.exr +W8 +H6 +A", 0, NULL);
    CHECK(strstr(out_text, "Parse Time:") && strstr(out_text, "Trace Time:") && strstr(out_text, "Smpls/Pxl:") &&
          strstr(out_text, "primary"));
}

/* A render killed by a signal leaves no output file, and no temporary one. */
static void test_killed(void)
{
    char scene[1200], out[1200];
    pid_t pid;
    int status;
    DIR *d;
    struct dirent *e;
    int leftovers = 0;
    struct timespec ts;
    snprintf(scene, sizeof scene, "%s/slow.pov", tmpdir);
    write_file("slow.pov", "#version 3.7;\nglobal_settings { assumed_gamma 1.0 max_trace_level 64 }\n"
               "camera { location <0, 0, -3> look_at 0 }\nlight_source { <5, 5, -5> rgb 1 }\n"
               "plane { z, 1 finish { reflection 0.9 } } plane { z, -4 finish { reflection 0.9 } }\n"
               "sphere { 0, 1 pigment { rgbf 0.9 } interior { ior 1.5 } }\n");
    pid = fork();
    snprintf(out, sizeof out, "+O%s/killed.exr", tmpdir);
    if (pid == 0) {
        execl(rt_bin, rt_bin, "+W2000", "+H2000", "+A0.0", "+R9", "+AM2", "-GA", out, scene, (char *)NULL);
        _exit(127);
    }
    if (!CHECK(pid > 0)) return;
    ts.tv_sec = 0;
    ts.tv_nsec = 500000000;
    nanosleep(&ts, NULL);
    CHECK(kill(pid, SIGTERM) == 0);
    CHECK(waitpid(pid, &status, 0) == pid);
    CHECK(WIFSIGNALED(status) && WTERMSIG(status) == SIGTERM);
    d = opendir(tmpdir);
    if (CHECK(d != NULL)) {
        while ((e = readdir(d)) != NULL)
            if (strncmp(e->d_name, "killed", 6) == 0) { printf("  left behind: %s\n", e->d_name); leftovers++; }
        closedir(d);
    }
    CHECK_INT(leftovers, 0);
}

/* ---- --ray-tree: one pixel's rays as JSON and SVG ---- */

/* Reads the ray tree's JSON and SVG with python3's json and xml modules and prints, one a
   line: "links ok" or "links bad: why", "ray TYPE DEPTH" for each ray, "root R G B" (the
   primary ray's colour), "color R G B" (the pixel's), "svg N" (the rays in the side view). */
static const char tree_py[] =
    "import json, sys, xml.etree.ElementTree as ET\n"
    "d = json.load(open(sys.argv[1]))\n"
    "svg = ET.parse(sys.argv[2]).getroot()\n"
    "rays = d['rays']\n"
    "why = []\n"
    "for i, r in enumerate(rays):\n"
    "    if r['id'] != i: why.append('id %d' % i)\n"
    "    p = r['parent']\n"
    "    if i == 0:\n"
    "        if p is not None or r['type'] != 'primary' or r['depth'] != 1: why.append('root')\n"
    "    elif p is None or not 0 <= p < i: why.append('parent of %d' % i)\n"
    "    else:\n"
    "        q = rays[p]\n"
    "        if i not in q['children']: why.append('children of %d' % p)\n"
    "        if r['depth'] != q['depth'] + (0 if r['continued'] else 1): why.append('depth of %d' % i)\n"
    "        if q['type'] == 'shadow': why.append('%d is the child of a shadow ray' % i)\n"
    "    for c in r['children']:\n"
    "        if not 0 <= c < len(rays) or rays[c]['parent'] != i: why.append('child %d of %d' % (c, i))\n"
    "    if r['miss'] != (r['end'] is None) or r['miss'] != (r['t'] is None): why.append('miss %d' % i)\n"
    "    if (r['object'] is None) != (r['miss'] or r['to_light']): why.append('object %d' % i)\n"
    "    if r['to_light'] and r['type'] != 'shadow': why.append('to_light %d' % i)\n"
    "n = d['counts']\n"
    "if n['rays'] != len(rays) or sum(n[k] for k in ('primary', 'reflected', 'transmitted', 'shadow')) != len(rays):\n"
    "    why.append('counts')\n"
    "print('links', 'ok' if not why else 'bad: ' + ', '.join(why[:8]))\n"
    "for r in rays: print('ray', r['type'], r['depth'])\n"
    "if rays: print('root %r %r %r' % tuple(rays[0]['color']))\n"
    "print('color %r %r %r' % tuple(d['color']))\n"
    "print('pixel', d['pixel'][0], d['pixel'][1], d['image'][0], d['image'][1])\n"
    "print('svg', sum(1 for e in svg.iter() if (e.get('class') or '').startswith('ray side')))\n";

typedef struct tree_summary {
    int ok;                        /* python3 read both files and the links are consistent */
    int count[4][8];               /* rays by type (primary, reflected, transmitted, shadow) and depth */
    int rays, svg_rays;
    int px, py, w, h;
    float root[3], color[3];
} tree_summary;

static int read_tree(const char *prefix, tree_summary *t)
{
    char cmd[3000], path[1200], line[512];
    FILE *f;
    memset(t, 0, sizeof *t);
    write_file("tree.py", tree_py);
    snprintf(cmd, sizeof cmd, "cd '%s' && python3 tree.py '%s.json' '%s.svg' > tree.txt 2>&1", tmpdir, prefix, prefix);
    if (system(cmd) != 0) {
        printf("  python3 could not read %s.json / %s.svg\n", prefix, prefix);
        return 0;
    }
    snprintf(path, sizeof path, "%s/tree.txt", tmpdir);
    if ((f = fopen(path, "r")) == NULL) return 0;
    while (fgets(line, sizeof line, f)) {
        char type[32];
        int depth;
        if (strcmp(line, "links ok\n") == 0) t->ok = 1;
        else if (strncmp(line, "links", 5) == 0) printf("  %s: %s", prefix, line);
        else if (sscanf(line, "ray %31s %d", type, &depth) == 2) {
            int k = strcmp(type, "primary") == 0 ? 0 : strcmp(type, "reflected") == 0 ? 1 :
                    strcmp(type, "transmitted") == 0 ? 2 : strcmp(type, "shadow") == 0 ? 3 : -1;
            t->rays++;
            if (k >= 0 && depth >= 0 && depth < 8) t->count[k][depth]++;
        } else if (strncmp(line, "root ", 5) == 0 || strncmp(line, "color ", 6) == 0) {
            float *v = line[0] == 'r' ? t->root : t->color;
            char *p = line + (line[0] == 'r' ? 5 : 6), *e;
            int k;
            for (k = 0; k < 3; k++, p = e) v[k] = strtof(p, &e);
        } else if (sscanf(line, "pixel %d %d %d %d", &t->px, &t->py, &t->w, &t->h) == 4) {
        } else sscanf(line, "svg %d", &t->svg_rays);
    }
    fclose(f);
    return t->ok;
}

/* No file of the ray tree's, whole or temporary, in tmpdir. */
static int no_tree_files(void)
{
    DIR *d = opendir(tmpdir);
    struct dirent *e;
    int n = 0;
    if (!d) return 0;
    while ((e = readdir(d)) != NULL)
        if (strstr(e->d_name, "ray-tree") || strstr(e->d_name, ".tmp") || strncmp(e->d_name, "tt.", 3) == 0) {
            printf("  left behind: %s\n", e->d_name);
            n++;
        }
    closedir(d);
    return n == 0;
}

/* The pixel (x, y) of an EXR render of scene without antialiasing. */
static int render_pixel(const char *scene, int w, int h, int x, int y, float rgb[3])
{
    char args[600];
    float *img;
    int iw, ih, ok;
    snprintf(args, sizeof args, "+I%s +Opix.exr +FE +W%d +H%d -A -GA", scene, w, h);
    if (!CHECK_INT(rt(args), 0)) return 0;
    img = read_image("pix.exr", &iw, &ih);
    ok = CHECK(img && iw == w && ih == h);
    if (ok) memcpy(rgb, img + 3 * ((size_t)y * w + x), 3 * sizeof(float));
    rt_image_free(img);
    drop("pix.exr");
    return ok;
}

/* Reads panel (c) of the ray tree's SVG, the tree, and its page, against the JSON, and prints
   "panel ok" or "panel bad: why", "nodes N", "edges N", "deepest N" (levels) and, from the
   page, "page N" (its inline SVG's nodes) and "png W H" when it embeds a PNG, which it writes
   to page.png. A node's label is E for the primary ray, R, T or S and its depth - 1 for the
   others, and a prime for each see-through step from the ray it continues. */
static const char panel_py[] =
    "import base64, json, re, sys, xml.etree.ElementTree as ET\n"
    "d = json.load(open(sys.argv[1]))\n"
    "rays = d['rays']\n"
    "NS = '{http://www.w3.org/2000/svg}'\n"
    "svg = ET.parse(sys.argv[2]).getroot()\n"
    "why = []\n"
    "tree = [g for g in svg.iter(NS + 'g') if g.get('id') == 'tree']\n"
    "if len(tree) != 1: why.append('%d tree panels' % len(tree)); tree = [svg]\n"
    "nodes = {}\n"
    "for g in tree[0].iter(NS + 'g'):\n"
    "    if 'node' not in (g.get('class') or '').split(): continue\n"
    "    i = int(g.get('data-ray'))\n"
    "    if i in nodes: why.append('node %d twice' % i)\n"
    "    box = g.find(NS + 'rect')\n"
    "    lab = [e.text for e in g.iter(NS + 'text') if e.get('class') == 'label']\n"
    "    nodes[i] = (int(g.get('data-parent')), [float(box.get(k)) for k in ('x', 'y', 'width', 'height')],\n"
    "                lab[0] if len(lab) == 1 else None, g.find(NS + 'title') is not None)\n"
    "def label(r):\n"
    "    primes = 0\n"
    "    while r['continued']: primes += 1; r = rays[r['parent']]\n"
    "    s = 'E' if r['type'] == 'primary' else r['type'][0].upper() + str(r['depth'] - 1)\n"
    "    return s + ('\\u2032\\u00d7%d' % primes if primes > 3 else '\\u2032' * primes)\n"
    "if sorted(nodes) != list(range(len(rays))): why.append('nodes %d, rays %d' % (len(nodes), len(rays)))\n"
    "for i, (p, box, lab, title) in nodes.items():\n"
    "    if i >= len(rays): continue\n"
    "    r = rays[i]\n"
    "    if p != (-1 if r['parent'] is None else r['parent']): why.append('parent of node %d' % i)\n"
    "    if lab != label(r): why.append('label of %d: %r, not %r' % (i, lab, label(r)))\n"
    "    if not title: why.append('no title on %d' % i)\n"
    "edges = [e for e in tree[0].iter(NS + 'line') if e.get('class') == 'edge']\n"
    "seen = set()\n"
    "for e in edges:\n"
    "    p, c = int(e.get('data-parent')), int(e.get('data-child'))\n"
    "    if c in seen or c not in nodes or p not in nodes or nodes[c][0] != p: why.append('edge %d-%d' % (p, c)); continue\n"
    "    seen.add(c)\n"
    "    pb, cb = nodes[p][1], nodes[c][1]\n"
    "    a = [float(e.get(k)) for k in ('x1', 'y1', 'x2', 'y2')]\n"
    "    want = [pb[0] + pb[2] / 2, pb[1] + pb[3], cb[0] + cb[2] / 2, cb[1]]\n"
    "    if max(abs(u - v) for u, v in zip(a, want)) > 0.01: why.append('edge %d-%d misses its boxes' % (p, c))\n"
    "    if not cb[1] > pb[1] + pb[3]: why.append('child %d not below %d' % (c, p))\n"
    "if len(seen) != max(len(rays) - 1, 0): why.append('%d edges for %d rays' % (len(seen), len(rays)))\n"
    "boxes = sorted(v[1] for v in nodes.values())\n"
    "for k, a in enumerate(boxes):\n"
    "    for b in boxes[k + 1:]:\n"
    "        if b[0] >= a[0] + a[2]: break\n"
    "        if b[1] < a[1] + a[3] and a[1] < b[1] + b[3]: why.append('boxes overlap at %g,%g' % (b[0], b[1]))\n"
    "if nodes:\n"
    "    left, right = min(b[0] for b in boxes), max(b[0] + b[2] for b in boxes)\n"
    "    if left < 0 or right > float(svg.get('width')): why.append('the tree is outside the picture')\n"
    "print('panel', 'ok' if not why else 'bad: ' + ', '.join(why[:8]))\n"
    "print('nodes', len(nodes))\n"
    "print('edges', len(edges))\n"
    "print('deepest', len(set(b[1] for b in boxes)))\n"
    "page = open(sys.argv[3], encoding='utf-8').read()\n"
    "print('page', len(re.findall(r'<g class=\"node ', page)))\n"
    "m = re.search(r'<img [^>]*src=\"data:image/png;base64,([A-Za-z0-9+/=]*)\"', page)\n"
    "if m and page.startswith('<!DOCTYPE html>') and page.rstrip().endswith('</html>'):\n"
    "    png = base64.b64decode(m.group(1), validate=True)\n"
    "    open('page.png', 'wb').write(png)\n"
    "    print('png', int.from_bytes(png[16:20], 'big'), int.from_bytes(png[20:24], 'big'))\n";

typedef struct panel_summary { int ok, nodes, edges, levels, page_nodes, png_w, png_h; } panel_summary;

static int read_panel(const char *prefix, panel_summary *p)
{
    char cmd[3000], path[1200], line[512];
    FILE *f;
    memset(p, 0, sizeof *p);
    write_file("panel.py", panel_py);
    drop("page.png");
    snprintf(cmd, sizeof cmd, "cd '%s' && python3 panel.py '%s.json' '%s.svg' '%s.html' > panel.txt 2>&1", tmpdir, prefix,
             prefix, prefix);
    if (system(cmd) != 0) {
        printf("  python3 could not read %s.json / %s.svg / %s.html\n", prefix, prefix, prefix);
        return 0;
    }
    snprintf(path, sizeof path, "%s/panel.txt", tmpdir);
    if ((f = fopen(path, "r")) == NULL) return 0;
    while (fgets(line, sizeof line, f)) {
        if (strcmp(line, "panel ok\n") == 0) p->ok = 1;
        else if (strncmp(line, "panel", 5) == 0) printf("  %s: %s", prefix, line);
        else if (sscanf(line, "nodes %d", &p->nodes) == 1 || sscanf(line, "edges %d", &p->edges) == 1 ||
                 sscanf(line, "deepest %d", &p->levels) == 1 || sscanf(line, "page %d", &p->page_nodes) == 1 ||
                 sscanf(line, "png %d %d", &p->png_w, &p->png_h) == 2) {
        }
    }
    fclose(f);
    return p->ok;
}

/* Panel (c) is the tree of the JSON's rays, and the page holds the same SVG and a render that
   is rt's own without antialiasing, pixel for pixel (as 8-bit PNGs). */
static void check_panel(const char *label, const char *scene, const char *prefix, int w, int h, int rays)
{
    panel_summary p;
    char args[600];
    float *page, *ref;
    int pw, ph, rw, rh;
    if (!CHECK(read_panel(prefix, &p))) { printf("  %s: panel (c) or the page did not read back\n", label); return; }
    CHECK_INT(p.nodes, rays);
    CHECK_INT(p.edges, rays - 1);
    CHECK_INT(p.page_nodes, rays);
    if (!CHECK(p.png_w == w && p.png_h == h)) printf("  %s: the page's render is %d x %d\n", label, p.png_w, p.png_h);
    snprintf(args, sizeof args, "+I%s +Oref.png +FN +W%d +H%d -A -GA", scene, w, h);
    if (!CHECK_INT(rt(args), 0)) return;
    page = read_image("page.png", &pw, &ph);
    ref = read_image("ref.png", &rw, &rh);
    if (CHECK(page && ref && pw == w && ph == h && rw == w && rh == h)) {
        size_t i, n = (size_t)w * h * 3, differ = 0;
        for (i = 0; i < n; i++) differ += page[i] != ref[i];
        if (!CHECK(differ == 0)) printf("  %s: %lu of %lu values of the page's render differ from +O's\n", label,
                                        (unsigned long)differ, (unsigned long)n);
    }
    rt_image_free(page);
    rt_image_free(ref);
    drop("page.png");
    drop("ref.png");
}

/* The page in headless Chromium, as validate/harness/harness.py checks report.html: the
   screenshot is not blank (50 colours or more in a sample of its pixels) and shows the
   pixel's mark (its #ff00ff border) and the swatches of the pixel's colour (linear, from the
   JSON: the SVG's 44 x 44 one, the page's and the primary ray's node's). Without Chromium the
   check is skipped with a message. */
static void check_page_in_chromium(const char *prefix, const float colour[3])
{
    char cmd[4000], shot[1300];
    static unsigned seen[4096];
    float *img;
    int w, h, colours = 0, x, y;
    long mark = 0, swatch = 0;
    int want[3], k;
    for (k = 0; k < 3; k++) want[k] = (int)floor(rt_image_srgb_encode(colour[k]) * 255 + 0.5);
    if (system("command -v chromium > /dev/null 2>&1 || command -v chromium-browser > /dev/null 2>&1") != 0) {
        printf("  SKIP the page in headless Chromium: chromium is not installed\n");
        return;
    }
    snprintf(cmd, sizeof cmd,
             "cd '%s' && rm -rf chromium.profile && B=$(command -v chromium || command -v chromium-browser) && "
             "timeout 120 \"$B\" --headless --no-sandbox --disable-gpu --disable-quic --no-first-run "
             "--disable-background-networking --disable-component-update --disable-sync "
             "--user-data-dir=\"$PWD/chromium.profile\" --screenshot=\"$PWD/page.shot.png\" --window-size=1400,1000 "
             "--hide-scrollbars \"file://$PWD/%s.html\" > chromium.log 2>&1; rm -rf chromium.profile",
             tmpdir, prefix);
    if (system(cmd) != 0) {}
    snprintf(shot, sizeof shot, "page.shot.png");
    if (!CHECK(exists(shot))) { printf("  chromium wrote no screenshot of %s.html (see chromium.log)\n", prefix); return; }
    img = read_image(shot, &w, &h);
    if (!CHECK(img != NULL)) return;
    memset(seen, 0, sizeof seen);
    for (y = 0; y < h; y++)
        for (x = 0; x < w; x++) {
            const float *p = img + 3 * ((size_t)y * w + x);
            int c[3];
            unsigned key;
            for (k = 0; k < 3; k++) c[k] = (int)floor(p[k] * 255 + 0.5);   /* PNG reads back as stored */
            key = (unsigned)(c[0] >> 4) << 8 | (unsigned)(c[1] >> 4) << 4 | (unsigned)(c[2] >> 4);
            if (x % 7 == 0 && !seen[key]++) colours++;
            mark += c[0] == 255 && c[1] == 0 && c[2] == 255;
            swatch += abs(c[0] - want[0]) <= 1 && abs(c[1] - want[1]) <= 1 && abs(c[2] - want[2]) <= 1;
        }
    printf("  %s.html in Chromium: %d x %d, %d colours (of 4096 bins), mark %ld px, pixel-colour swatches %ld px\n",
           prefix, w, h, colours, mark, swatch);
    CHECK(colours >= 50);
    CHECK(mark >= 20);
    CHECK(swatch >= 40 * 40);
    rt_image_free(img);
    drop(shot);
}

/* counts[type][depth] of a tree, as a list of {type, depth, n}, the rest 0 */
typedef struct tree_count { int type, depth, n; } tree_count;

static void check_tree(const char *label, const char *scene, const char *prefix, int px, int py, int w, int h,
                       const tree_count *want, size_t nwant, int root_is_pixel)
{
    tree_summary t;
    int expect[4][8], k, d, total = 0, same = 1;
    size_t i;
    float pix[3];
    memset(expect, 0, sizeof expect);
    for (i = 0; i < nwant; i++) { expect[want[i].type][want[i].depth] = want[i].n; total += want[i].n; }
    if (!CHECK(read_tree(prefix, &t))) { printf("  %s: the ray tree did not read back\n", label); return; }
    CHECK_INT(t.rays, total);
    for (k = 0; k < 4; k++)
        for (d = 0; d < 8; d++)
            if (t.count[k][d] != expect[k][d]) same = 0;
    if (!CHECK(same)) {
        printf("  %s: rays by type and depth:", label);
        for (k = 0; k < 4; k++)
            for (d = 0; d < 8; d++)
                if (t.count[k][d] || expect[k][d]) printf(" [%d][%d] %d (want %d)", k, d, t.count[k][d], expect[k][d]);
        printf("\n");
    }
    CHECK_INT(t.svg_rays, t.rays);     /* every ray in the side view */
    CHECK(t.px == px && t.py == py && t.w == w && t.h == h);
    /* the primary ray's colour is the sample's, and the render's at the pixel */
    if (render_pixel(scene, w, h, px, py, pix)) {
        for (k = 0; k < 3; k++) {
            if (!CHECK(t.color[k] == pix[k])) printf("  %s: pixel colour %.9g, rendered %.9g\n", label, t.color[k], pix[k]);
            if (root_is_pixel && !CHECK(t.root[k] == pix[k]))
                printf("  %s: primary ray colour %.9g, rendered %.9g\n", label, t.root[k], pix[k]);
        }
        if (!root_is_pixel) CHECK(t.root[0] != pix[0]);   /* a see-through surface adds to it */
    }
}

static void test_ray_tree(void)
{
    static const char head[] = "#version 3.7;\nglobal_settings { assumed_gamma 1.0 }\n";
    char scene[2048];
    /* primary ray -> mirror sphere: a shadow ray, and a reflected ray to the plane, which casts
       a shadow ray */
    static const tree_count mirror[] = {{0, 1, 1}, {3, 2, 1}, {1, 2, 1}, {3, 3, 1}};
    /* glass (ior 1.5): through the sphere to the plane; the shadow rays inside and from the
       plane pass the sphere's surfaces, one segment per surface */
    static const tree_count glass[] = {{0, 1, 1}, {3, 2, 1}, {2, 2, 1}, {3, 3, 2}, {2, 3, 1}, {3, 4, 3}};
    /* ior 1: the see-through rays continue the primary ray at its depth */
    static const tree_count clear[] = {{0, 1, 1}, {3, 2, 6}, {2, 1, 2}};
    printf("ray trees (--ray-tree):\n");
    snprintf(scene, sizeof scene, "%scamera { location <0, 1, -5> look_at <0, 0, 0> right x * image_width / image_height }\n"
             "light_source { <4, 6, -3> rgb 1 }\nplane { y, -1 pigment { rgb <0.6, 0.6, 0.4> } }\n"
             "sphere { <0, 0, 0>, 1 pigment { rgb 0.1 } finish { reflection 0.8 } }\n", head);
    write_file("mirror.pov", scene);
    snprintf(scene, sizeof scene, "%scamera { location <0, 0, -5> look_at <0, 0, 0> right x * image_width / image_height }\n"
             "light_source { <0, 0, -10> rgb 1 }\nplane { z, 3 pigment { rgb <0.6, 0.6, 0.4> } }\n"
             "sphere { <0, 0, 0>, 1 pigment { rgbf <1, 1, 1, 0.9> } interior { ior 1.5 } }\n", head);
    write_file("glass.pov", scene);
    snprintf(scene, sizeof scene, "%scamera { location <0, 0, -5> look_at <0, 0, 0> right x * image_width / image_height }\n"
             "light_source { <0, 0, -10> rgb 1 }\nplane { z, 3 pigment { rgb <0.6, 0.6, 0.4> } }\n"
             "sphere { <0, 0, 0>, 1 pigment { rgbt <1, 0.5, 0.5, 0.7> } }\n", head);
    write_file("clear.pov", scene);

    /* the default names: the output's (here the scene's) without its extension; no image */
    CHECK_RUN("+Imirror.pov +W32 +H24 --ray-tree 17,12 -GA", 0, "");
    CHECK(exists("mirror.ray-tree.json") && exists("mirror.ray-tree.svg") && !exists("mirror.png"));
    check_tree("mirror", "mirror.pov", "mirror.ray-tree", 17, 12, 32, 24, mirror, sizeof mirror / sizeof *mirror, 1);
    CHECK(exists("mirror.ray-tree.html"));
    check_panel("mirror", "mirror.pov", "mirror.ray-tree", 32, 24, 4);
    {
        tree_summary ts;
        if (CHECK(read_tree("mirror.ray-tree", &ts))) check_page_in_chromium("mirror.ray-tree", ts.color);
    }
    CHECK_RUN("+Iglass.pov +W32 +H24 +Oglass_out.exr --ray-tree=16,12 -GA", 0, "");
    CHECK(exists("glass_out.ray-tree.json") && exists("glass_out.ray-tree.svg") && !exists("glass_out.exr"));
    check_tree("glass", "glass.pov", "glass_out.ray-tree", 16, 12, 32, 24, glass, sizeof glass / sizeof *glass, 1);
    check_panel("glass", "glass.pov", "glass_out.ray-tree", 32, 24, 9);
    CHECK_RUN("+Iclear.pov +W32 +H24 --ray-tree 16,12 --ray-tree-out tt.clear -GA", 0, "");
    CHECK(exists("tt.clear.json") && exists("tt.clear.svg") && exists("tt.clear.html"));
    check_tree("clear", "clear.pov", "tt.clear", 16, 12, 32, 24, clear, sizeof clear / sizeof *clear, 0);
    check_panel("clear", "clear.pov", "tt.clear", 32, 24, 9);
    /* a deep glass tree (max_trace_level 8, two lights, two nested glass spheres, a mirror
       behind): panel (c) still has one box per ray and none overlaps */
    snprintf(scene, sizeof scene, "#version 3.7;\nglobal_settings { assumed_gamma 1.0 max_trace_level 8 }\n"
             "camera { location <0, 0, -5> look_at <0, 0, 0> right x * image_width / image_height }\n"
             "light_source { <0, 0, -10> rgb 0.6 }\nlight_source { <5, 5, -5> rgb 0.6 }\n"
             "plane { z, 3 pigment { rgb <0.6, 0.6, 0.4> } finish { reflection 0.3 } }\n"
             "sphere { 0, 1.2 pigment { rgbf <1, 1, 1, 0.9> } finish { reflection 0.2 } interior { ior 1.5 } }\n"
             "sphere { 0, 0.6 pigment { rgbf <1, 0.8, 0.8, 0.9> } finish { reflection 0.2 } interior { ior 1.3 } }\n");
    write_file("deep.pov", scene);
    CHECK_RUN("+Ideep.pov +W32 +H24 --ray-tree 16,12 --ray-tree-out tt.deep -GA", 0, "");
    {
        tree_summary ts;
        panel_summary ps;
        if (CHECK(read_tree("tt.deep", &ts))) {
            printf("  deep glass: %d rays\n", ts.rays);
            CHECK(ts.rays > 100);
            check_panel("deep glass", "deep.pov", "tt.deep", 32, 24, ts.rays);
            if (CHECK(read_panel("tt.deep", &ps))) {
                printf("  deep glass: panel (c) has %d levels\n", ps.levels);
                CHECK(ps.levels >= 9);      /* the primary ray and 8 bounces */
            }
        }
    }
    drop("tt.deep.json"); drop("tt.deep.svg"); drop("tt.deep.html");
    /* the corner pixels are inside; statistics name the files */
    CHECK_RUN("+Imirror.pov +W32 +H24 --ray-tree 31,23 --ray-tree-out tt.corner", 0, NULL);
    CHECK(strstr(out_text, "tt.corner.json") && strstr(out_text, "Rays:"));
    CHECK(exists("tt.corner.json") && exists("tt.corner.svg") && exists("tt.corner.html"));
    drop("mirror.ray-tree.json"); drop("mirror.ray-tree.svg");
    drop("glass_out.ray-tree.json"); drop("glass_out.ray-tree.svg");
    drop("tt.clear.json"); drop("tt.clear.svg"); drop("tt.corner.json"); drop("tt.corner.svg");
    drop("mirror.ray-tree.html"); drop("glass_out.ray-tree.html"); drop("tt.clear.html"); drop("tt.corner.html");
    CHECK(no_tree_files());

    /* errors: one line, non-zero, and no files */
    CHECK_RUN("+Imirror.pov --ray-tree 3", 2, "rt: --ray-tree: '3' is not a pixel X,Y (two whole numbers from 0)\n");
    CHECK_RUN("+Imirror.pov --ray-tree a,b", 2, "rt: --ray-tree: 'a,b' is not a pixel X,Y (two whole numbers from 0)\n");
    CHECK_RUN("+Imirror.pov --ray-tree 1,2,3", 2, "rt: --ray-tree: '1,2,3' is not a pixel X,Y (two whole numbers from 0)\n");
    CHECK_RUN("+Imirror.pov --ray-tree=-1,2", 2, "rt: --ray-tree: '-1,2' is not a pixel X,Y (two whole numbers from 0)\n");
    CHECK_RUN("+Imirror.pov --ray-tree 1,", 2, "rt: --ray-tree: '1,' is not a pixel X,Y (two whole numbers from 0)\n");
    CHECK_RUN("+Imirror.pov --ray-tree", 2, "rt: --ray-tree needs a value\n");
    CHECK_RUN("+Imirror.pov +W32 +H24 --ray-tree 32,0", 2, "rt: --ray-tree 32,0: the pixel is outside the 32 x 24 image\n");
    CHECK_RUN("+Imirror.pov +W32 +H24 --ray-tree 0,24", 2, "rt: --ray-tree 0,24: the pixel is outside the 32 x 24 image\n");
    CHECK_RUN("+Imirror.pov +W32 +H24 --ray-tree 99999999999999999999,1", 2,
              "rt: --ray-tree: '99999999999999999999,1' is not a pixel X,Y (two whole numbers from 0)\n");
    CHECK_RUN("+Imirror.pov +W32 +H24 --ray-tree 3,9999999", 2,
              "rt: --ray-tree 3,9999999: the pixel is outside the 32 x 24 image\n");
    CHECK_RUN("+Imirror.pov --ray-tree 1,1 --ray-tree-out=", 2, "rt: --ray-tree-out: no file name\n");
    write_file("badtree.pov", "#version 3.7;\nsphere { 0, 1 }\n  parametric { }\n");
    CHECK_RUN("+Ibadtree.pov --ray-tree 1,1", 1, "rt: badtree.pov:3:3: 'parametric' is not supported by rt\n");
    CHECK_RUN("+Imirror.pov --ray-tree 1,1 --ray-tree-out no/such/folder/tt", 1,
              "rt: no/such/folder/tt.json: cannot write the file\n");
    CHECK(!exists("mirror.png"));
    CHECK(no_tree_files());
}

int main(int argc, char **argv)
{
    check_init(argc, argv);
    if (!COMPARE_HERE) {
        printf("build/rt's tests run in the gcc configuration only\n");
        return check_summary("rt_cli");
    }
    if (!rt_run_begin("cli")) return check_summary("rt_cli");
    RUN(test_options);
    RUN(test_animation);
    RUN(test_aa_values);
    RUN(test_killed);
    RUN(test_ray_tree);
    RUN(test_cameras);
    RUN(test_antialiasing);
    RUN(test_patterns);
    RUN(test_csg);
    RUN(test_console);
    rt_run_end();
    return check_summary("rt_cli");
}
