/* The scene reader's spline { } and language details against fresh POV-Ray runs: spline
   values that both write with #write (linear, quadratic, cubic and natural splines, even
   and uneven spacing, entries out of order and repeated, floats and vectors of 2 to 5
   components, copies, calls with another type, function { spline { } }, at many t inside
   and outside the range), compared number by number; then renders compared pixel by pixel:
   spheres along splines, a spline function as a pigment, a lone '#', charset, and normal
   { average normal_map { } }.

   build/rt must exist (make builds it first); RT_BIN names another. */
#define _POSIX_C_SOURCE 200809L
#include "rt.h"
#include "rt_image.h"
#include "check.h"
#include "povray.h"
#include "rt_run.h"
#include "pov_compare.h"

#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

/* Splines and the calls whose values both write to vals.txt, one line per t */
static const char values_scene[] =
    "#version 3.7;\n"
    "#declare L = spline { linear_spline 0, <0,0,0> 1, <1,2,3> 3, <2,0,1> 2, <5,5,5> }\n"
    "#declare Q = spline { quadratic_spline 0, <0,0,0> 0.5, <1,2,3> 2, <5,5,5> 2.2, <2,0,1> 4, <1,1,1> }\n"
    "#declare C = spline { cubic_spline -1, <0,0,0>, 0.5, <1,2,3>, 2, <5,5,5>, 2.2, <2,0,1>, 4, <1,-1,1>, 5.5, <0,3,0>, }\n"
    "#declare N = spline { natural_spline 0, <0,0,0> 0.5, <1,2,3> 2, <5,5,5> 2.2, <2,0,1> 4, <1,1,1> 5, <0,3,0> }\n"
    "#declare D = spline { 0, <0,0,0> 1, <1,2,3> 2, <5,5,5> }\n"
    "#declare R = spline { 0,<0,0,0> 1,<1,1,1> 2,<0,0,0> 1,<5,5,5> 0,<2,2,2> 2,<7,7,7> }\n"
    "#declare V = spline { 0, <1,2,3,4,5> 1, 2 2, <3,4> }\n"
    "#declare F = spline { cubic_spline 0, 1 1, 3 2, 2 3, 7 }\n"
    "#declare C2 = spline { cubic_spline 1, <0,0,0> 3, <4,8,1> }\n"
    "#declare C3 = spline { cubic_spline 0, <0,0,0> 1, <1,2,3> 2, <4,4,4> }\n"
    "#declare Q2 = spline { quadratic_spline 0, <0,0,0> 1, <1,2,3> }\n"
    "#declare N3 = spline { natural_spline 0, <0,0,0> 1, <1,2,3> 2, <4,4,4> }\n"
    "#declare One = spline { cubic_spline 1, <1,2,3> }\n"
    "#declare Cp = spline { N cubic_spline 6, <9,9,9> }\n"
    "#declare Fn = function { spline { Q } }\n"
    "#declare G = function { Fn(x).y + Fn(y).z }\n"
    "#fopen Out \"vals.txt\" write\n"
    "#macro P(S) #for (T, -1.5, 6.5, 0.125) #write (Out, vstr(5, <0,0,0,0,0> + S(T), \" \", 0, 17), \"\\n\") #end #end\n"
    "P(L) P(Q) P(C) P(N) P(D) P(R) P(V) P(F) P(C2) P(C3) P(Q2) P(N3) P(One) P(Cp) P(Fn)\n"
    "#for (T, -1, 5, 0.5) #write (Out, vstr(3, C(T, linear_spline), \" \", 0, 17), \" \", vstr(3, D(T, natural_spline), \" \", 0, 17),\n"
    "  \" \", vstr(3, L(T, quadratic_spline), \" \", 0, 17), \" \", vstr(3, Cp(T, cubic_spline), \" \", 0, 17), \" \",\n"
    "  str(G(T, T / 2, 0), 0, 17), \" \", str(F(T).v + V(T).t, 0, 17), \"\\n\") #end\n"
    "#fclose Out\n";

/* tmpdir/name's numbers (at most max) into v; their count, -1 if it cannot be read */
static int read_numbers(const char *name, double *v, int max)
{
    char path[1200];
    FILE *f;
    int n = 0;
    snprintf(path, sizeof path, "%s/%s", tmpdir, name);
    if (!(f = fopen(path, "r"))) return -1;
    while (n < max && fscanf(f, "%lf", &v[n]) == 1) n++;
    fclose(f);
    return n;
}

static void test_spline_values(void)
{
    static double a[20000], b[20000];
    int na, nb, i, bad = 0, worst = -1;
    double wd = 0;
    char path[1200];
    check_case("spline values");
    if (!povray_needed()) return;
    if (!write_file("s.pov", values_scene)) return;
    if (!CHECK(povray_run(tmpdir, "+Is.pov +Opov.png +W1 +H1") == 0)) { check_note("povray failed, see %s/povray.log", tmpdir); return; }
    na = read_numbers("vals.txt", a, 20000);
    snprintf(path, sizeof path, "%s/vals.txt", tmpdir);
    if (!CHECK(remove(path) == 0)) return;     /* what is read next is rt's */
    if (!CHECK(rt("+Is.pov +Ort.png +W1 +H1 -D -V -GA") == 0)) { check_note("rt failed: %s", out_text); return; }
    nb = read_numbers("vals.txt", b, 20000);
    if (!CHECK(na > 1000 && na == nb)) { check_note("POV-Ray wrote %d numbers, rt %d", na, nb); return; }
    for (i = 0; i < na; i++) {
        double d = fabs(a[i] - b[i]);
        if (!(d <= 1e-12 * (fabs(a[i]) > 1 ? fabs(a[i]) : 1))) {
            bad++;
            if (!(d <= wd)) { wd = d; worst = i; }
        }
    }
    printf("  %d values, %d differ by more than 1e-12 (relative)\n", na, bad);
    if (!CHECK(bad == 0)) check_note("value %d: POV-Ray %.17g, rt %.17g", worst, a[worst], b[worst]);
}

#define W 96
#define H 72
static const char stage[] =
    "#version 3.7;\n"
    "global_settings { assumed_gamma 1.0 }\n"
    "camera { location <2, 8, -12> look_at <0, 2, 2> }\n"
    "light_source { <3.1, 16.3, -8.2> rgb 1 }\n"
    "plane { y, -0.5 pigment { checker rgb 0.9, rgb <0.2, 0.3, 0.6> } }\n";

static const struct { const char *label, *scene; } renders[] = {
    {"spheres along cubic and natural splines",
     "#declare S = spline { cubic_spline -2, <-5,3,0>, -1, <-2,2,0>, 0, <0,2,0> 1, <2,2,0> 2, <5,3,0> 3, <5,4,4>\n"
     "  4, <0,5,5> 5, <-2,4,9> 6, <2,3,9> 7, <0,2,5> 8, <-5,2,4> }\n"
     "#declare N = spline { S natural_spline }\n"
     "#for (I, 0, 60) sphere { S(I / 60 * 7), 0.15 pigment { rgb <1, 0.8, 0.2> } }\n"
     "  sphere { N(I / 60 * 10 - 2) - y, 0.12 pigment { rgb <0.2, 1, 0.4> } } #end\n"},
    {"a spline function as a pigment",
     "#declare Sp = function { spline { quadratic_spline -0.001, <0,0,0> 0.25, <0.25,0.5,0> 0.5, <0.5,0.1,0>\n"
     "  0.75, <0.75,0.9,0> 1.001, <1,0,0> } }\n"
     "#declare Pg = function { pigment { function { Sp(x).y } } }\n"
     "box { <-3, -0.5, 0>, <3, 5, 0.5> pigment { function { Pg(x / 6 + 0.5, y, z).gray } } finish { ambient 1 diffuse 0 } }\n"},
    {"a lone '#' before a newline and before a directive on the next line",
     "sphere { <0, 2, 0>, 2 #\n pigment { rgb <1, 0.3, 0.2> } }\n#\ndeclare R = 1;\n# // a comment\nsphere { <3, 1, 0>, R pigment { rgb 1 } }\n"},
    {"charset utf8 and text",
     "global_settings { charset utf8 }\n"
     "text { ttf \"timrom.ttf\", \"Spline\", 0.3, 0 scale 2.5 translate <-4, 0, 0> pigment { rgb <0.9, 0.4, 0.1> } }\n"},
    {"normal average normal_map, weights left out and given",
     "plane { z, 3 pigment { rgb 1 } finish { phong 1 phong_size 100 } normal { average normal_map {\n"
     "  [gradient x, -5.0 scallop_wave scale 0.5] [3.0 gradient y, 5.0 triangle_wave scale 0.5]\n"
     "  [0.5 waves 2.0 frequency 3 translate <1, 1, 0>] } } }\n"},
};

static void test_renders(void)
{
    size_t i;
    for (i = 0; i < sizeof renders / sizeof *renders; i++) {
        char scene[8192];
        pov_compare_opts o = {W, H, NULL, 0, 0};
        snprintf(scene, sizeof scene, "%s%s", stage, renders[i].scene);
        pov_compare(renders[i].label, scene, o);
    }
}

int main(int argc, char **argv)
{
    if (pov_compare_begin(argc, argv, "spline")) {
        RUN(test_spline_values);
        RUN(test_renders);
        rt_run_end();
    }
    return check_summary("pov_spline");
}
