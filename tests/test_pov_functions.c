/* The scene reader's user functions and isosurfaces through build/rt against POV-Ray:
   function values (#warning lines of both, the operators, built-ins, calls of other
   functions, pigment and pattern functions, functions.inc's internal functions, the noise
   fractals f_ridged_mf, f_ridge and f_hetero_mf among them, f_helix1 and f_superellipsoid, transform functions and
   transforms.inc's vtransform and vinv_transform) number by number, and isosurfaces (containers, open, threshold, transforms, shadows, refraction),
   the function pattern and function pigments in an average pigment_map pixel by pixel (at
   least 99.9 % of the pixels within one half-float step, the bar of the other shape tests),
   and errors in functions and isosurfaces at their file:line:column.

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

#define W 96
#define H 72

static const char values_scene[] =
    "#version 3.7;\n"
    "global_settings { assumed_gamma 1.0 }\n"
    "#include \"functions.inc\"\n"
    "#declare F = function { sin(x)*cos(y) + sqrt(abs(z)) - min(x,y,z) + max(x, 2) + select(x-1, 10, 20) + mod(7.5, x+1) }\n"
    "#declare G = function(a, b) { pow(a, b) + atan2(a, b) + floor(a*1.5) + ceil(b/3) + int(-a*1.7) + exp(b/4) + ln(a+3) + log(b+2) }\n"
    "#declare H = function { F(x, y, z) * 2 + G(x, 2) + (x < y) + (x >= y) * 3 + (x = 1) + (x != 1 & y > 0) + (x > 10 | y > 0) }\n"
    "#declare K = 0.25;\n"
    "#declare N = function { f_noise3d(x*3.3, y*1.7, z*0.3) + K }\n"
    "#declare S = function { f_sphere(x, y, z, 1.5) + f_torus(x,y,z, 2, 0.5) + f_r(x,y,z) }\n"
    "#declare Pg = function { pigment { bozo color_map { [0 rgb <1,0,0>] [1 rgb <0,0.5,1>] } } }\n"
    "#declare Pt = function { pattern { agate } }\n"
    "#declare U = function { u*2 + v + tan(x) + acos(x/3) + asin(y/3) + cosh(z) + radians(x) }\n"
    "#declare Wf = function { select(x, 1, 2, 3) + Pg(x,y,z).gray + Pg(x,y,z).blue }\n"
    /* transform functions: vectors of x, y, z, their components in other functions */
    "#include \"transforms.inc\"\n"
    "#declare Tr = transform { rotate <20, 35, -10> scale <1.5, 0.7, 2> translate <0.3, -1, 2> }\n"
    "#declare Tf = function { transform { Tr } }\n"
    "#declare Ti = function { transform { Tr inverse scale 1.5 } }\n"
    "#declare Tg = function { Tf(x, y*2, z).x + Ti(z, y, x).y * Tf(x, y, z).z }\n"
    "#fopen Out \"vals.txt\" write\n"
    "#local i = 0;\n"
    "#while (i < 6)\n"
    "  #local X = i*0.37 - 0.4; #local Y = 1.3 - i*0.61; #local Z = i*i*0.13 - 0.2;\n"
    "  #write(Out, \"VAL \", str(F(X,Y,Z),0,9), \" \", str(G(X+1,Y+1),0,9), \" \", str(H(X,Y,Z),0,9), \"\\n\")\n"
    "  #write(Out, \"VAL \", str(N(X,Y,Z),0,9), \" \", str(S(X,Y,Z),0,9), \" \", str(Pg(X,Y,Z).red,0,6), \"\\n\")\n"
    "  #write(Out, \"VAL \", str(Pt(X,Y,Z),0,6), \" \", str(f_granite(X,Y,Z),0,6), \" \", str(U(X,Y,Z),0,6), \"\\n\")\n"
    "  #write(Out, \"VAL \", str(Wf(X,Y,Z),0,6), \" \", str(f_rounded_box(X,Y,Z,0.1,0.5,0.6,0.7),0,9), \"\\n\")\n"
    "  #write(Out, \"VAL \", str(f_snoise3d(X,Y,Z),0,9), \" \", str(f_noise_generator(X,Y,Z,1),0,9), \" \", str(f_noise_generator(X,Y,Z,3),0,9), \"\\n\")\n"
    /* the noise-based fractals; f_ridged_mf with one set of parameters only: POV-Ray keeps
       the exponents of its first call for every later one */
    "  #write(Out, \"VAL \", str(f_ridged_mf(X*3,Y*3,Z*3, 0.07, 2.2, 6.5, 0.6, 0.9, 2),0,9), \" \", str(f_ridge(X*2,Y,Z, 2.1, 5, 0.6, 0.2, 0.4, 0),0,9), \" \",\n"
    "    str(f_ridge(X,Y*2,Z, 1.9, 3.6, 0.5, 0.7, 0.3, 3),0,9), \" \", str(f_hetero_mf(X*2,Y*2,Z, 0.5, 2, 4.4, 0.3, 1, 1),0,9), \" \",\n"
    "    str(f_hetero_mf(X,Y,Z*2, 0.8, 2.3, 3, 0.1, 0, 2),0,9), \" \", str(f_noise_generator(X,Y,Z,0),0,9), \"\\n\")\n"
    "  #write(Out, \"VAL \", vstr(3, vtransform(<X,Y,Z>, Tr), \" \", 0, 9), \" \", vstr(3, vinv_transform(<X,Y,Z>, Reorient_Trans(z, <X,1,Y>)), \" \", 0, 9), \" \",\n"
    "    str(Tg(X,Y,Z),0,9), \" \", str(Tf(X,Y,Z).z,0,9), \" \", vstr(3, Ti(X,Y,Z), \" \", 0, 9), \"\\n\")\n"
    "  #write(Out, \"VAL \", str(f_helix1(X,Y,Z, 2, 3, 0.2, 1, 1.5, 1, 0),0,9), \" \", str(f_helix1(Z,X,Y, 3, 1.7, 0.3, 0.8, 0.7, 2, 30),0,9), \" \",\n"
    "    str(f_helix1(X,Z,Y, 1, 2.5, 0.1, 1.2, 1, 0.5, 0),0,9), \" \", str(f_helix1(Y,X,Z, 2, 1, 0.2, 0.5, 2, 0, 45),0,9), \" \",\n"
    "    str(f_helix1(0,Y,0, 2, 1, 0.2, 0.5, 2, 1, 0),0,9), \" \", str(f_superellipsoid(X,Y,Z, 0.5, 0.8),0,9), \" \", str(f_superellipsoid(Z,X,Y, 2.5, 1.3),0,9), \"\\n\")\n"
    "  #local i = i + 1;\n"
    "#end\n"
    "#fclose Out\n"
    "camera { location -z look_at 0 }\n";

/* The numbers after each "VAL " in text, in order */
static int values_of(const char *text, double *v, int max)
{
    int n = 0;
    const char *p = text;
    while ((p = strstr(p, "VAL ")) != NULL) {
        char *end;
        p += 4;
        for (;;) {
            double d = strtod(p, &end);
            if (end == p || n == max) break;
            v[n++] = d;
            p = end;
            while (*p == ' ') p++;
        }
    }
    return n;
}

static char *slurp(const char *path)
{
    FILE *f = fopen(path, "rb");
    char *s;
    long n;
    if (!f) return NULL;
    fseek(f, 0, SEEK_END);
    n = ftell(f);
    fseek(f, 0, SEEK_SET);
    s = (char *)malloc((size_t)n + 1);
    if (s) { s[fread(s, 1, (size_t)n, f)] = 0; }
    fclose(f);
    return s;
}

static void test_values_vs_povray(void)
{
    double a[256], b[256];
    char path[1200], *log;
    int na, nb, i, bad = 0;
    if (!povray_needed()) return;
    check_case("function values");
    if (!write_file("v.pov", values_scene)) return;
    if (!CHECK(povray_run(tmpdir, "+Iv.pov +Ov.png +W8 +H8 -A") == 0)) { check_note("povray failed, see %s/povray.log", tmpdir); return; }
    snprintf(path, sizeof path, "%s/vals.txt", tmpdir);
    log = slurp(path);
    if (!CHECK(log != NULL)) return;
    nb = values_of(log, b, 256);
    free(log);
    remove(path);
    if (!CHECK(rt("+Iv.pov +Ov.png +W8 +H8 -A -D") == 0)) { check_note("%s", out_text); return; }
    log = slurp(path);
    if (!CHECK(log != NULL)) return;
    na = values_of(log, a, 256);
    free(log);
    CHECK(nb == 6 * 38);
    if (!CHECK(na == nb)) { check_note("rt gave %d values, POV-Ray %d", na, nb); return; }
    for (i = 0; i < na; i++)
        if (!(fabs(a[i] - b[i]) <= 2e-6 * (1 + fabs(b[i])))) {
            bad++;
            check_note("value %d: rt %.9f, POV-Ray %.9f", i, a[i], b[i]);
        }
    CHECK(bad == 0);
    printf("  %d function values as POV-Ray's\n", na - bad);
}

static const char stage[] =
    "#version 3.7;\n"
    "global_settings { assumed_gamma 1.0 }\n"
    "#include \"functions.inc\"\n"
    "camera { location <0.31, 2.13, -4.7> look_at <0.02, 0.21, 0.03> }\n"
    "light_source { <3.1, 6.3, -4.2> rgb 1 }\n"
    "plane { y, -1.01 pigment { checker rgb 0.9, rgb <0.2, 0.3, 0.6> scale 0.71 } }\n";

static void compare(const char *label, const char *object)
{
    char scene[8192];
    pov_compare_opts o = {W, H, NULL, 0, 0};
    snprintf(scene, sizeof scene, "%s%s\n", stage, object);
    pov_compare(label, scene, o);
}

static const struct { const char *label, *object; } cases[] = {
    {"function normal with its amount: f_ridged_mf (balcony's and benchmark's water)",
     "#declare RMF = function { f_ridged_mf(x, y, z, 0.07, 2.2, 7, 0.6, 0.9, 1) }\n"
     "sphere { 0, 1 pigment { rgb <0.8, 0.7, 0.5> } finish { phong 0.7 } normal { function { RMF(x, y, z) } 0.8 scale 0.3 } }"},
    {"isosurface sphere, box container",
     "isosurface { function { sqrt(x*x + y*y + z*z) - 0.9 } contained_by { box { -1, 1 } } pigment { rgb <1, 0.4, 0.2> } }"},
    {"isosurface cut by its box (container shows)",
     "isosurface { function { sqrt(x*x + y*y + z*z) - 1.2 } contained_by { box { -1, 1 } } rotate y * 30 pigment { rgb <0.3, 1, 0.4> } }"},
    {"isosurface open, sphere container, scaled",
     "isosurface { function { y - sin(x*4*pi)*0.1 } contained_by { sphere { 0, 1 } } open max_gradient 1.4 "
     "scale <1.2, 0.8, 1> rotate x * -20 pigment { rgb <0.4, 0.6, 1> } }"},
    {"isosurface threshold, f_torus, translated",
     "isosurface { function { f_torus(x, y, z, 0.8, 0.1) } threshold 0.15 contained_by { box { <-1.1, -0.3, -1.1>, <1.1, 0.3, 1.1> } } "
     "rotate x * 60 translate 0.2 * y pigment { rgb <1, 0.9, 0.3> } }"},
    {"isosurface noise, accuracy",
     "isosurface { function { y + f_noise3d(x * 2, 0, z * 2) - 0.5 } accuracy 0.0005 max_gradient 3 "
     "contained_by { box { <-1.5, -1, -1.5>, <1.5, 1, 1.5> } } pigment { rgb 0.8 } }"},
    {"isosurface open, box container reached",
     "isosurface { function { sqrt(x*x + y*y + z*z) - 1.2 } contained_by { box { -1, 1 } } open rotate y * 30 "
     "pigment { rgb <0.9, 0.5, 1> } }"},
    {"isosurface shadowing itself, all_intersections",
     "isosurface { function { f_torus(x, y, z, 0.8, 0.25) } all_intersections "
     "contained_by { box { <-1.1, -0.3, -1.1>, <1.1, 0.3, 1.1> } } rotate x * -35 rotate y * 20 pigment { rgb <0.5, 1, 0.9> } }"},
    {"isosurface refracting, max_trace 2",
     "isosurface { function { y + sin(x * 3) * 0.3 + f_noise3d(x, y * 2, z) * 0.4 - 0.2 } max_trace 2 max_gradient 2.5 "
     "contained_by { sphere { 0, 1.1 } } pigment { rgbf <1, 0.8, 0.7, 0.8> } interior { ior 1.3 } }"},
    {"function pattern",
     "box { <-1.5, -1, -0.2>, <1.5, 1.5, 0.2> pigment { function { abs(x) * 0.7 + y * 0.3 } "
     "color_map { [0 rgb <1, 0, 0>] [0.5 rgb <0, 1, 0>] [1 rgb <0, 0, 1>] } } finish { ambient 1 diffuse 0 } }"},
    {"function pattern, values above 1 and below 0",
     "box { <-1.5, -1, -0.2>, <1.5, 1.5, 0.2> pigment { function { x * 1.3 - y * 0.8 } turbulence 0.1 "
     "color_map { [0 rgb <1, 0, 0>] [1 rgb <0, 0, 1>] } } finish { ambient 1 diffuse 0 } }"},
    {"pigment function in a function pattern",
     "#declare Pf = function { pigment { agate color_map { [0 rgb <1, 0, 0>] [1 rgb <0, 0.5, 1>] } } }\n"
     "box { <-1.5, -1, -0.2>, <1.5, 1.5, 0.2> pigment { function { pow(Pf(x, y, z).green, 1.7) } "
     "color_map { [0 rgb 0] [1 rgb <1, 1, 0>] } } finish { ambient 1 diffuse 0 } }"},
    {"average pigment_map, entries without weights",
     "#declare Pf = function { pigment { gradient x color_map { [0 rgb <0.2, 0.5, 0.9>] [1 rgb <1, 0.7, 0.1>] } } }\n"
     "box { <-1.5, -1, -0.2>, <1.5, 1.5, 0.2> pigment { average pigment_map { "
     "[function { pow(Pf(x, y, z).x, 2.2) } color_map { [0 rgb 0] [1 rgb <3, 0, 0>] }] "
     "[function { pow(Pf(x, y, z).y, 2.2) } color_map { [0 rgb 0] [1 rgb <0, 3, 0>] }] "
     "[2 function { pow(Pf(x, y, z).z, 2.2) } color_map { [0 rgb 0] [1 rgb <0, 0, 3>] }] } } "
     "finish { ambient 1 diffuse 0 } }"},
};

static void test_shapes_vs_povray(void)
{
    size_t i;
    if (!povray_needed()) return;
    printf("isosurfaces and function patterns, %d x %d, no antialiasing:\n", W, H);
    for (i = 0; i < sizeof cases / sizeof *cases; i++)
        compare(cases[i].label, cases[i].object);
    printf("  the least share within 1 half step: %.3f %%\n", 100 * pov_compare_worst);
}

/* Bad functions stop at their file:line:column */
static void test_errors(void)
{
    static const struct { const char *scene, *where, *what; } bad[] = {
        {"#declare F = function { x + }\n", "e.pov:1:29:", "expected an expression"},
        {"#declare F = function(a) { a + b }\n", "e.pov:1:32:", "a float, a parameter or a function"},
        {"#declare F = function { sin(x, y) }\n", "e.pov:1:25:", "takes 1 arguments, not 2"},
        {"#declare G = function(a, b) { a * b }\n#declare F = function { G(x) }\n", "e.pov:2:25:", "takes 2 arguments, not 1"},
        {"#declare V = <1, 2, 3>;\n#declare F = function { V * x }\n", "e.pov:2:25:", "a vector in a function"},
        {"#declare G = function(a) { a }\n#declare q = G(1, 2);\n", "e.pov:2:14:", "takes 1 argument, not 2"},
        {"#declare F = function(a) { transform { scale 2 } }\n", "e.pov:1:28:", "a transform function takes x, y, z"},
        {"#declare F = function { transform { scale 2 } }\n#declare G = function { F(x, y, z) }\n", "e.pov:2:36:", "expected '.' and a component after the call of a vector function, found '}'"},
        {"#declare F = function { transform { scale 2 }\n", "e.pov:2:", "expected '}'"},
        {"isosurface { contained_by { box { -1, 1 } } }\n", "e.pov:1:1:", "needs a function"},
        {"isosurface { function { x } max_gradient 0 }\n", "e.pov:1:29:", "max_gradient must be above 0"},
        {"isosurface { function { x } max_trace 11 }\n", "e.pov:1:29:", "max_trace must be 1 to 10"},
    };
    size_t i;
    for (i = 0; i < sizeof bad / sizeof *bad; i++) {
        char scene[1024];
        check_case("error %d", (int)i);
        snprintf(scene, sizeof scene, "%scamera { location -z look_at 0 }\n", bad[i].scene);
        if (!write_file("e.pov", scene)) continue;
        if (!CHECK(rt("+Ie.pov +Oe.png +W8 +H8 -D") != 0)) continue;
        if (!CHECK(strstr(out_text, bad[i].where) && strstr(out_text, bad[i].what))) check_note("got: %s", out_text);
    }
}

int main(int argc, char **argv)
{
    if (pov_compare_begin(argc, argv, "functions")) {
        RUN(test_errors);
        RUN(test_values_vs_povray);
        RUN(test_shapes_vs_povray);
        rt_run_end();
    }
    return check_summary("pov_functions");
}
