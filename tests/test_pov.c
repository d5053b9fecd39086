/* The POV-Ray scene reader (validate/pov): every construct it supports, every error
   message (text and position), #include search, POV-Ray's own colors.inc, its limits, and
   renders of reader-built scenes against fresh POV-Ray renders of the same files.

   POV-Ray renders: each scene is written to a temporary folder and rendered there by the
   installed povray (+FE, half-float EXR, no antialiasing); the reader reads the same file
   and rt.h renders it in-process. The bar per scene: every pixel within 2 half-float steps
   and at least 99 % within 1 (the scenes avoid edges that fall on pixel centres); with
   RT_FLOAT, 99.5 % within 2. */
#define _POSIX_C_SOURCE 200809L
#include "validate/pov/pov.h"
#include "validate/pov/pattern.h"
/* rt.h's own implementation: the pattern tests read the scene's materials (struct rt_scene) */
#define RT_IMPLEMENTATION
#include "rt.h"
#include "rt_image.h"
#include "check.h"
#include "povray.h"

#include <dirent.h>
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <sys/stat.h>
#include <unistd.h>

static char tmpdir[600];

/* rt_real is float with RT_FLOAT: camera vectors and renders are that precise */
#define TOL (sizeof(rt_real) == sizeof(float) ? 2e-6 : 1e-12)

static int load(const char *src, pov_scene *ps, char *err, size_t n)
{
    pov_options o = pov_options_default();
    o.image_width = 160;
    o.image_height = 120;
    return pov_load_memory("t.pov", src, strlen(src), &o, ps, err, n);
}

/* ---- expressions, read back through the camera location ---- */
static double evalf(const char *expr)
{
    char src[2048], err[512];
    pov_scene ps;
    double v;
    snprintf(src, sizeof src, "#version 3.7;\ncamera { location <%s, 0, 0> }\n", expr);
    if (load(src, &ps, err, sizeof err) != 0) {
        printf("FAIL evalf(%s): %s\n", expr, err);
        CHECK(0);
        return NAN;
    }
    v = ps.camera.location.x;
    pov_scene_free(&ps);
    return v;
}

static int evalv(const char *prelude, const char *expr, double v[3])
{
    char src[4096], err[512];
    pov_scene ps;
    snprintf(src, sizeof src, "#version 3.7;\n%s\ncamera { location %s }\n", prelude, expr);
    if (load(src, &ps, err, sizeof err) != 0) {
        printf("FAIL evalv(%s): %s\n", expr, err);
        return 0;
    }
    v[0] = ps.camera.location.x; v[1] = ps.camera.location.y; v[2] = ps.camera.location.z;
    pov_scene_free(&ps);
    return 1;
}

/* a colour's five channels, through C.red ... C.transmit */
static int evalc(const char *colour, double c[5])
{
    char src[4096], err[512];
    pov_scene ps;
    snprintf(src, sizeof src, "#version 3.7;\n#declare C = %s;\n"
             "camera { location <C.red, C.green, C.blue> up <C.filter, C.transmit, 1> }\n", colour);
    if (load(src, &ps, err, sizeof err) != 0) {
        printf("FAIL evalc(%s): %s\n", colour, err);
        return 0;
    }
    c[0] = ps.camera.location.x; c[1] = ps.camera.location.y; c[2] = ps.camera.location.z;
    c[3] = ps.camera.up.x; c[4] = ps.camera.up.y;
    pov_scene_free(&ps);
    return 1;
}

#define CHECK_F(expr, want) check_f_(expr, want, __FILE__, __LINE__)
static void check_f_(const char *expr, double want, const char *file, int line)
{
    double got = evalf(expr);
    if (!CHECK_REL_AT(file, line, got, want, TOL, TOL)) check_note("%s", expr);
}

#define CHECK_V(pre, expr, a, b, c) check_v_(pre, expr, a, b, c, __FILE__, __LINE__)
static void check_v_(const char *pre, const char *expr, double a, double b, double c, const char *file,
                     int line)
{
    double v[3] = {NAN, NAN, NAN};
    evalv(pre, expr, v);
    if (!CHECK_REL_AT(file, line, v[0], a, TOL, TOL) || !CHECK_REL_AT(file, line, v[1], b, TOL, TOL) ||
        !CHECK_REL_AT(file, line, v[2], c, TOL, TOL))
        check_note("%s", expr);
}

#define CHECK_C(col, r, g, b, f, t) check_c_(col, r, g, b, f, t, __FILE__, __LINE__)
static void check_c_(const char *col, double r, double g, double b, double f, double t, const char *file,
                     int line)
{
    double c[5] = {NAN, NAN, NAN, NAN, NAN};
    double want[5];
    int i;
    want[0] = r; want[1] = g; want[2] = b; want[3] = f; want[4] = t;
    evalc(col, c);
    for (i = 0; i < 5; i++)
        if (!CHECK_REL_AT(file, line, c[i], want[i], TOL, TOL)) {
            check_note("%s gave %g %g %g %g %g", col, c[0], c[1], c[2], c[3], c[4]);
            break;
        }
}

static void test_expressions(void)
{
    CHECK_F("1 + 2 * 3", 7);
    CHECK_F("(1 + 2) * 3", 9);
    CHECK_F("-2 - -3", 1);
    CHECK_F("10 / 4 / 5", 0.5);
    CHECK_F("+5", 5);
    CHECK_F("2 * -3", -6);
    CHECK_F("1.5e2 + .5 + 5. + 1E-1", 150 + 0.5 + 5 + 0.1);
    CHECK_F("0.1", 0.1);
    CHECK_F("123456789012345678901234567890", 123456789012345678901234567890.0);
    CHECK_F("1e-320 * 1e300", 1e-320 * 1e300);
    CHECK_F("pi", 3.14159265358979323846);
    CHECK_F("abs(-2.5) + sqrt(16) + pow(2, 10)", 2.5 + 4 + 1024);
    CHECK_F("sin(pi / 2) + cos(0) + tan(0)", 2);
    CHECK_F("radians(180) - pi + degrees(pi)", 180);
    CHECK_F("min(3, 1, 2) + max(3, 7, 2)", 8);
    CHECK_F("vlength(<3, 4, 0>)", 5);
    CHECK_F("vdot(<1, 2, 3>, <4, 5, 6>)", 32);
    CHECK_F("atan2(1, 1) * 4", 3.14159265358979323846);
    CHECK_F("asin(1) * 2 + acos(1) + atan(0)", 3.14159265358979323846);
    CHECK_F("exp(0) + ln(1) + log(1000)", 4);
    CHECK_F("floor(-1.5) + ceil(1.2) + int(-2.7)", -2 + 2 - 2);
    CHECK_F("mod(7, 3) + div(7, 2)", 1 + 3);
    /* a 32-bit int in POV-Ray: out of range, INT_MIN */
    CHECK_F("int(2147483647.5) + int(-2147483648.5)", 2147483647.0 - 2147483648.0);
    CHECK_F("int(1e10) + div(-3e9, 1) + div(1e10, 3)", -3 * 2147483648.0);
    CHECK_F("sqr(3) + sinh(0) + cosh(0) + tanh(0) + asinh(0) + atanh(0) + acosh(1)", 10);
    CHECK_F("select(-1, 10, 20) + select(0, 1, 2, 3) + select(1, 100, 200)", 10 + 2 + 200);
    CHECK_F("(1 < 2) + (2 <= 2) + (3 > 4) + (3 >= 3) + (1 = 1) + (1 != 1)", 4);
    CHECK_F("(1 & 0) + (1 | 0) + !0 + !5", 2);
    CHECK_F("(1 > 0 ? 10 : 20) + (0 ? 1 : 2)", 12);
    CHECK_F("true + yes + on + false + no + off", 3);
    CHECK_F("version", 3.7);
    CHECK_F("image_width + image_height", 280);
    CHECK_F("clock", 0);
    CHECK_F("<1, 2, 3>.y + <1, 2, 3, 4>.t + <1, 2>.v + <1,2,3,4,5>.transmit", 2 + 4 + 2 + 5);
    CHECK_F("x.x + y.y + z.z", 3);
    CHECK_F("(2 + 3).x", 5);
    CHECK_V("", "<1, 2, 3> * 2", 2, 4, 6);
    CHECK_V("", "1 + <1, 2, 3>", 2, 3, 4);
    CHECK_V("", "<1, 2> + 0", 1, 2, 0);
    CHECK_V("", "<1 2 3>", 1, 2, 3);
    CHECK_V("", "-x + 2*y - z/2", -1, 2, -0.5);
    CHECK_V("", "3", 3, 3, 3);
    CHECK_V("", "vcross(x, y)", 0, 0, 1);
    CHECK_V("", "vnormalize(<0, 3, 4>)", 0, 0.6, 0.8);
    CHECK_V("", "vrotate(x, <0, 0, 90>)", 6.123233995736766e-17, 1, 0);
    CHECK_V("", "vaxis_rotate(y, x, 90)", 0, 6.123233995736766e-17, 1);
    /* vturbulence: POV-Ray 3.7's values (#debug, 10 digits); octaves outside 1..10 clamped */
    {
        static const struct { const char *e; double v[3]; } vt[] = {
            { "vturbulence(2, 0.5, 6, <0.3, 0, -1.2>)", { -0.1204551098, 0.1298264009, 0.4092570700 } },
            { "vturbulence(1.7, 0.6, 3, <2.5, 1.1, 0.7>)", { 0.2704401675, 0.0838756196, 0.3231937020 } },
            { "vturbulence(2, 0.5, 0, <2.5, 1.1, 0.7>)", { -0.0976301999, 0.0164835298, 0.3043256663 } },
            { "vturbulence(2, 0.5, 20, <2.5, 1.1, 0.7>)", { -0.0821223522, 0.0025707483, 0.0741467479 } },
        };
        double tol = sizeof(rt_real) == sizeof(float) ? 2e-7 : 1e-10, v[3];
        size_t i;
        for (i = 0; i < sizeof vt / sizeof vt[0]; i++)
            if (!evalv("", vt[i].e, v) || !CHECK_NEAR(v[0], vt[i].v[0], tol) ||
                !CHECK_NEAR(v[1], vt[i].v[1], tol) || !CHECK_NEAR(v[2], vt[i].v[2], tol))
                check_note("%s", vt[i].e);
    }
    CHECK_V("#declare A = 2; #declare B = <1, 2, 3>;", "A * B + <A, A, A>", 4, 6, 8);
    CHECK_V("#declare F = function { transform { scale <1, 2, 3> translate x } }", "F(1, 2, 3)", 2, 4, 9);
    CHECK_V("#declare F = function { transform { scale <1, 2, 3> translate x inverse } }", "<F(1, 2, 3).x, F(1, 2, 3).y, F(2, 4, 9).z>", 0, 1, 3);
    CHECK_V("#local L = 5;", "<L, defined(L), defined(Nope)>", 5, 1, 0);
    CHECK_V("#declare A = 1; #declare A = A + 1; #undef A #declare A = 7;", "<A, 0, 0>", 7, 0, 0);
    CHECK_V("#declare R = 1.5; #declare V = <R, -R, R * 2>;", "V", 1.5, -1.5, 3);
    CHECK_V("#declare C = rgb <0.25, 0.5, 0.75>;", "<C.red, C.green, C.blue>", 0.25, 0.5, 0.75);
    CHECK_V("#declare C = color red 0.5 blue 0.25;", "<C.red, C.green, C.blue + C.gray>", 0.5, 0, 0.25 + 0.297 * 0.5 + 0.114 * 0.25);
}

static void test_colours(void)
{
    CHECK_C("rgb <0.1, 0.2, 0.3>", 0.1, 0.2, 0.3, 0, 0);
    CHECK_C("rgb 0.5", 0.5, 0.5, 0.5, 0, 0);
    CHECK_C("color 0.5", 0.5, 0.5, 0.5, 0.5, 0.5);      /* a bare float fills all five */
    CHECK_C("colour <1, 0, 0>", 1, 0, 0, 0, 0);           /* a vector is padded with 0 */
    CHECK_C("<1, 0.5, 0.25, 0.1, 0.2>", 1, 0.5, 0.25, 0.1, 0.2);
    CHECK_C("rgbf <0.1, 0.2, 0.3, 0.4>", 0.1, 0.2, 0.3, 0.4, 0);
    CHECK_C("rgbt <0.1, 0.2, 0.3, 0.4>", 0.1, 0.2, 0.3, 0, 0.4);
    CHECK_C("rgbft <0.1, 0.2, 0.3, 0.4, 0.5>", 0.1, 0.2, 0.3, 0.4, 0.5);
    CHECK_C("rgbf 0.5", 0.5, 0.5, 0.5, 0.5, 0);
    CHECK_C("rgbt 0.5", 0.5, 0.5, 0.5, 0, 0.5);
    CHECK_C("color red 0.1 green 0.2 blue 0.3 filter 0.4 transmit 0.5", 0.1, 0.2, 0.3, 0.4, 0.5);
    CHECK_C("green 1", 0, 1, 0, 0, 0);
    CHECK_C("rgb <1, 0, 0> filter 0.5", 1, 0, 0, 0.5, 0);
    CHECK_C("rgb <1, 0.5, 0> * 0.5 + 0.1", 0.6, 0.35, 0.1, 0, 0);
    CHECK_C("rgb 1 - <0.5, 0.25, 0>", 0.5, 0.75, 1, 0, 0);
}

/* srgb needs assumed_gamma first, as in POV-Ray */
static void test_srgb(void)
{
    pov_scene ps;
    char err[512];
    const char *src = "#version 3.7; global_settings { assumed_gamma 1 }\n#declare C = srgb <0.5, 1, 0>;\n"
                      "camera { location <C.red, C.green, C.blue> }\n";
    if (CHECK(load(src, &ps, err, sizeof err) == 0)) {
        CHECK_REL(ps.camera.location.x, 0.21404114048223255, TOL, TOL);
        CHECK_REL(ps.camera.location.y, 1, TOL, TOL);
        CHECK_REL(ps.camera.location.z, 0, TOL, TOL);
        pov_scene_free(&ps);
    }
}

/* ---- errors: the exact message, with the position ---- */
#define CHECK_ERR(src, msg) check_err_(src, msg, __FILE__, __LINE__)
static void check_err_(const char *src, const char *want, const char *file, int line)
{
    pov_scene ps;
    char err[1024];
    int r = load(src, &ps, err, sizeof err);
    if (!CHECK_AT(file, line, r != 0)) { check_note("no error for: %s", src); pov_scene_free(&ps); return; }
    if (!CHECK_AT(file, line, strcmp(err, want) == 0)) check_note("got      %s\n    expected %s", err, want);
    CHECK_AT(file, line, ps.scene == NULL);
}

/* Layered textures: the last texture is the top layer, each layer a material whose
   layer_below names the one beneath; transforms move every layer */
static const rt_material *layer_of(const pov_scene *ps, const rt_material *m)
{
    return m->layer_below ? &ps->scene->materials[m->layer_below - 1] : NULL;
}

static void test_layered_textures(void)
{
    static const char *srcs[] = {
        "sphere { 0, 1 texture { pigment { rgb 1 } } texture { pigment { rgbt <0, 0.5, 0, 0.5> } } "
        "texture { pigment { rgbf <0, 0, 1, 0.25> } finish { phong 0.5 } } }",
        "#declare T = texture { pigment { rgb 1 } } texture { pigment { rgbt <0, 0.5, 0, 0.5> } };\n"
        "sphere { 0, 1 texture { T } texture { pigment { rgbf <0, 0, 1, 0.25> } finish { phong 0.5 } } }",
        "#declare M = material { texture { pigment { rgb 1 } } texture { pigment { rgbt <0, 0.5, 0, 0.5> } } }\n"
        "sphere { 0, 1 material { M texture { pigment { rgbf <0, 0, 1, 0.25> } finish { phong 0.5 } } } }",
    };
    char err[512];
    pov_scene ps;
    size_t i;
    for (i = 0; i < sizeof srcs / sizeof *srcs; i++) {
        check_case("source %d", (int)i);
        if (CHECK(load(srcs[i], &ps, err, sizeof err) == 0)) {
            const rt_material *m = &ps.scene->materials[ps.scene->objects[0].material], *l2, *l3;
            CHECK_INT(ps.scene->nmaterials, 3);
            CHECK_NEAR(m->pigment.color[0].f, 0.25, 0);
            CHECK_NEAR(m->finish.phong, 0.5, 0);
            l2 = layer_of(&ps, m);
            if (CHECK(l2 != NULL)) {
                CHECK_NEAR(l2->pigment.color[0].t, 0.5, 0);
                CHECK_NEAR(l2->finish.phong, 0, 0);
                l3 = layer_of(&ps, l2);
                if (CHECK(l3 != NULL)) {
                    CHECK_NEAR(l3->pigment.color[0].r, 1, 0);
                    CHECK(layer_of(&ps, l3) == NULL);
                }
            }
            pov_scene_free(&ps);
        } else check_note("%s", err);
    }
    check_case(NULL);
    /* a layered identifier moved by its use, by a texture's transform and by the object's,
       in every layer, and the identifier itself left alone */
    if (CHECK(load("#declare T = texture { pigment { gradient x } } texture { pigment { gradient x color_map { "
                   "[0 rgbt <1, 0, 0, 0.5>] [1 rgbt <0, 0, 1, 0.5>] } } }\n"
                   "sphere { 0, 1 texture { T scale 2 } translate x }\nsphere { 0, 1 texture { T } }",
                   &ps, err, sizeof err) == 0)) {
        const rt_material *a = &ps.scene->materials[ps.scene->objects[0].material];
        const rt_material *b = &ps.scene->materials[ps.scene->objects[1].material];
        rt_rgbft c;
        if (CHECK(a->layer_below && b->layer_below)) {
            c = rt_pigment_eval(&a->pigment, rt_vec(1.5, 0, 0));        /* (1.5 - 1) / 2 */
            CHECK_NEAR(c.r, 0.75, 1e-6);
            c = rt_pigment_eval(&layer_of(&ps, a)->pigment, rt_vec(1.5, 0, 0));
            CHECK_NEAR(c.r, 0.25, 1e-6);
            c = rt_pigment_eval(&layer_of(&ps, b)->pigment, rt_vec(0.5, 0, 0));
            CHECK_NEAR(c.r, 0.5, 1e-6);
        }
        pov_scene_free(&ps);
    } else check_note("%s", err);
}

static void test_errors(void)
{
    CHECK_ERR("sphere { 0, 1 } parametric { }", "t.pov:1:17: 'parametric' is not supported by rt");
    /* inside(): an object identifier (POV-Ray takes no object literal), a solid (POV-Ray
       refuses triangles, meshes, patches and light sources, in CSG too) */
    CHECK_ERR("#if (inside(sphere { 0, 1 }, 0)) #end", "t.pov:1:13: expected an object identifier, found 'sphere'");
    CHECK_ERR("#declare T = triangle { 0, x, y }\n#if (inside(T, 0)) #end",
              "t.pov:2:13: inside() needs a solid object: this one holds a triangle (POV-Ray refuses it too)");
    CHECK_ERR("#declare T = union { sphere { 0, 1 } mesh { triangle { 0, x, y } } }\n#if (inside(T, 0)) #end",
              "t.pov:2:13: inside() needs a solid object: this one holds a mesh (POV-Ray refuses it too)");
    CHECK_ERR("#declare T = union { sphere { 0, 1 } light_source { 0, 1 } }\n#if (inside(T, 0)) #end",
              "t.pov:2:13: inside() needs a solid object: this one holds a light_source (POV-Ray refuses it too)");
    CHECK_ERR("union { sphere { 0, 1 interior_texture { pigment { rgb 1 } } } pigment { rgb 1 } }",
              "t.pov:1:62: this object has an interior_texture but no texture of its own");
    CHECK_ERR("sphere { 0, 1 texture { tiles { texture { } } } }",
              "t.pov:1:45: expected texture or tile2 in tiles, found '}'");
    CHECK_ERR("sphere { 0, 1 texture { tiles { tile2 texture { } } } }",
              "t.pov:1:33: expected texture (the first tile's), found 'tile2'");
    CHECK_ERR("sphere { 0, 1 texture { tiles { texture { } tile2 } } }",
              "t.pov:1:51: expected texture (tile2's), found '}'");
    CHECK_ERR("sphere { 0, 1 texture { scale 2 tiles { texture { } tile2 texture { } } } }",
              "t.pov:1:33: tiles must come first in the texture");
    CHECK_ERR("sphere { 0, 1 texture { tiles { texture { } tile2 texture { } } pigment { } } }",
              "t.pov:1:65: expected a transform or '}' after tiles, found 'pigment'");
    CHECK_ERR("sphere { 0, 1 texture { tiles { texture { } tile2 texture { } scale 2 } } }",
              "t.pov:1:63: expected texture or '}' in tiles, found 'scale'");
    CHECK_ERR("sphere { 0, 1 pigment { rgb 1 } interior_texture { rgb 1 } }",
              "t.pov:1:52: expected pigment, normal, finish, a transform or '}' in the texture, found 'rgb'");
    CHECK_ERR("sphere { 0 1 pigment { bozo pigment_map { } } }", "t.pov:1:29: a pigment_map needs at least one entry");
    CHECK_ERR("sphere { 0 1 pigment { pigment_map { [0 rgb 1] } } }", "t.pov:1:24: a pigment_map needs a pattern before it");
    CHECK_ERR("sphere { 0 1 pigment { bozo pigment_map { [0 rgb 1 } } }",
              "t.pov:1:52: expected a colour, a pattern, a pattern modifier, a transform or ']' in the pigment_map entry, found '}'");
    CHECK_ERR("sphere { 0 1 pigment { average } }", "t.pov:1:24: average needs a pigment_map");
    CHECK_ERR("sphere { 0 1 texture { texture_map { [0 pigment { rgb 1 }] } } }",
              "t.pov:1:24: a texture_map needs a pattern before it");
    CHECK_ERR("sphere { 0 1 texture { bozo texture_map { } } }", "t.pov:1:29: a texture_map needs at least one entry");
    CHECK_ERR("sphere { 0 1 texture { bozo texture_map { [0 pigment { rgb 1 } } } }",
              "t.pov:1:64: expected pigment, normal, finish, a transform or ']' in the texture_map entry, found '}'");
    CHECK_ERR("sphere { 0 1 pigment { average color_map { [0 rgb 1] } } }",
              "t.pov:1:32: average takes a pigment_map, not a color_map");
    CHECK_ERR("sphere { 0, 1 normal { cutaway_textures { y } } }", "t.pov:1:24: 'cutaway_textures' is not supported by rt");
    CHECK_ERR("sphere { 0, 1 normal { slope { y } } }", "t.pov:1:24: slope in a normal is not supported by rt");
    CHECK_ERR("light_source { 0, 1 projected_through { light_source { 0, 1 } } }", "t.pov:1:21: a light_source inside projected_through");
    CHECK_ERR("light_source { 0, 1 cylinder falloff 0 }", "t.pov:1:1: a cylinder light needs a falloff above 0 (have 0)");
    CHECK_ERR("fog { distance 1 turbulence 1 octaves }", "t.pov:1:39: expected a numeric expression, found '}'");
    CHECK_ERR("plane { y, 0 pigment { bozo warp { cubic } } }", "t.pov:1:36: warp { cubic } is not supported by rt (warp { turbulence }, repeat, black_hole, cylindrical, spherical, toroidal and planar are)");
    CHECK_ERR("plane { y, 0 pigment { bozo warp { } } }", "t.pov:1:29: a warp needs a kind (turbulence, repeat, black_hole, cylindrical, spherical, toroidal or planar)");
    CHECK_ERR("plane { y, 0 pigment { bozo warp { black_hole 0, 1 orientation y } } }", "t.pov:1:52: expected strength, falloff, inverse, type, repeat, turbulence or '}' in the black_hole warp, found 'orientation'");
    CHECK_ERR("plane { y, 0 pigment { bozo warp { spherical orientation 0 } } }", "t.pov:1:46: a warp's orientation must not be the zero vector");
    CHECK_ERR("plane { y, 0 pigment { bozo warp { cylindrical major_radius 2 } } }", "t.pov:1:48: expected orientation, dist_exp or '}' in the warp, found 'major_radius'");
    CHECK_ERR("plane { y, 0 pigment { bozo warp { repeat x + y } } }", "t.pov:1:36: a repeat warp's vector needs exactly one nonzero component (have <1, 1, 0>)");
    CHECK_ERR("plane { y, 0 pigment { bozo warp { repeat x turbulence 1 } } }", "t.pov:1:45: expected offset, flip or '}' in the repeat warp, found 'turbulence'");
    CHECK_ERR("plane { y, 0 pigment { tiling 12 } }", "t.pov:1:31: tiling 12 is not supported by rt (tiling 1 to 6 are)");
    CHECK_ERR("plane { y, 0 normal { tiling 27 } }", "t.pov:1:30: tiling 27 is not supported by rt (tiling 1 to 6 are)");
    CHECK_ERR("plane { y, 0 pigment { pigment_pattern { bozo warp { } } } }", "t.pov:1:47: a warp needs a kind (turbulence, repeat, black_hole, cylindrical, spherical, toroidal or planar)");
    CHECK_ERR("plane { y, 0 pigment { magnet 3 mandel 20 } }", "t.pov:1:31: magnet's type must be 1 or 2 (have 3)");
    CHECK_ERR("plane { y, 0 pigment { magnet 1 bozo } }", "t.pov:1:33: expected mandel or julia after magnet's type, found 'bozo'");
    CHECK_ERR("plane { y, 0 pigment { mandel 0 } }", "t.pov:1:31: a fractal needs 1 or more iterations (have 0)");
    CHECK_ERR("plane { y, 0 pigment { mandel 9 exterior 9, 1 } }", "t.pov:1:33: a fractal's exterior type must be 0 to 8 (have 9)");
    CHECK_ERR("plane { y, 0 pigment { mandel 9 interior 7, 1 } }", "t.pov:1:33: a fractal's interior type must be 0 to 6 (have 7)");
    CHECK_ERR("plane { y, 0 pigment { bozo exterior 1, 1 } }", "t.pov:1:29: 'exterior' is only for mandel, julia and magnet patterns");
    CHECK_ERR("plane { y, 0 pigment { magnet 1 mandel 9 exponent 3 } }", "t.pov:1:42: 'exponent' is only for mandel and julia patterns");
    CHECK_ERR("sky_sphere { }", "t.pov:1:1: a sky_sphere needs at least one pigment");
    CHECK_ERR("parametric { }", "t.pov:1:1: 'parametric' is not supported by rt");
    CHECK_ERR("union { ovus { 1, 0.5 } }", "t.pov:1:9: 'ovus' is not supported by rt");
    CHECK_ERR("difference { }", "t.pov:1:1: a difference without objects");
    CHECK_ERR("merge { sphere { 0, 1 } triangle { 0, x, y } }", "t.pov:1:25: this object is not supported inside CSG by rt (shapes, planes, isosurfaces and CSG are)");
    {   /* an isosurface is a CSG leaf */
        pov_scene ps;
        char err[512];
        int r = load("difference { isosurface { function { x*x + y*y + z*z - 1 } } sphere { x, 0.5 } pigment { rgb 1 } }",
                     &ps, err, sizeof err);
        if (!CHECK(r == 0)) check_note("%s", err);
        else pov_scene_free(&ps);
    }
    CHECK_ERR("sphere { 0, 1 finish { translucency 0.1 } }", "t.pov:1:24: 'translucency' is not supported by rt");
    CHECK_ERR("sphere { 0, 1 finish { diffuse 0.5, 0.3 } }",
              "t.pov:1:24: backside diffuse (a second diffuse value) is not supported by rt");
    CHECK_ERR("sphere { 0, 1 finish { refraction 0 } }",
              "t.pov:1:24: 'refraction' other than 1 is not supported by rt");
    /* the directive language */
    CHECK_ERR("#declare A = array[3];\n#declare B = A[3];", "t.pov:2:16: Array subscript out of range (3, 'A' has 3 in dimension 1)");
    CHECK_ERR("#declare A = array[3];\n#declare B = A[-1];", "t.pov:2:16: Array subscript out of range (-1, 'A' has 3 in dimension 1)");
    CHECK_ERR("#declare A = array[3];\n#declare B = A[1];", "t.pov:2:14: Attempt to access uninitialized array element 'A'");
    CHECK_ERR("#declare A = array[2] {1};", "t.pov:1:25: the array initializer has 1 elements in dimension 1; 2 are needed");
    CHECK_ERR("#declare A = array[2] {1, 2, 3};", "t.pov:1:30: the array initializer has more than 2 elements in dimension 1");
    CHECK_ERR("#declare A = array[2] {1, <1, 2, 3>};", "t.pov:1:27: Attempted to redefine float identifier as vector identifier");
    CHECK_ERR("#declare A = array[2][2];\n#ifdef (A[0][2]) #end", "t.pov:2:14: Array subscript out of range (2, 'A' has 2 in dimension 2)");
    CHECK_ERR("#macro M(A, B) 1 #end\n#declare X = M(1);", "t.pov:2:17: Expected 2 parameters but only 1 found (macro 'M')");
    CHECK_ERR("#macro M(A) 1 #end\n#declare X = M(1, 2);", "t.pov:2:17: macro 'M' takes 1 parameter, more are given");
    CHECK_ERR("#macro M(A) A #end\n#declare X = M(Nope);", "t.pov:2:16: Cannot pass uninitialized identifier 'Nope' as macro parameter");
    CHECK_ERR("#macro R(N) R(N + 1) #end\nR(1)", "t.pov:1:13: macro calls nested more than 200 deep (a recursion that does not end?)");
    CHECK_ERR("#macro M() #if (1) #end", "t.pov:1:1: this #macro has no #end");
    CHECK_ERR("#break", "t.pov:1:1: #break outside #switch, #while or #for");
    CHECK_ERR("#if (1) #break #end", "t.pov:1:9: #break outside #switch, #while or #for");
    CHECK_ERR("#case (1)", "t.pov:1:1: #case outside #switch");
    CHECK_ERR("#declare I = 0;\n#while (I < 3)\n#declare I = I + 1;\n", "t.pov:2:1: this #while has no #end");
    CHECK_ERR("#for (I, 1, 3)", "t.pov:1:1: this #for has no #end");
    CHECK_ERR("#switch (1) #case (2)", "t.pov:1:1: this #switch has no #end");
    CHECK_ERR("#for (I, 1, 3, 0) #end", "t.pov:1:16: #for with a step of 0");
    CHECK_ERR("#for (I, 1, 3) #declare I = \"s\"; #end", "t.pov:1:1: the variable 'I' of this #for is no longer a float");
    CHECK_ERR("#declare X = rand(0);", "t.pov:1:14: Illegal random number generator (0; 0 seed() calls so far)");
    CHECK_ERR("#declare R = seed(1);\n#declare X = rand(R + 1);", "t.pov:2:14: Illegal random number generator (1; 1 seed() calls so far)");
    CHECK_ERR("#declare S = substr(\"abc\", 2, 5);", "t.pov:1:14: Illegal params in substr (position 2, length 5 of a string of 3)");
    CHECK_ERR("#declare A[2] = 1;", "t.pov:1:11: 'A' is not an array: declare it with array[N] first");
    CHECK_ERR("#fopen F \"x\" read", "t.pov:1:1: #fopen: cannot open \"x\" to read");
    /* what rt.h cannot represent */
    CHECK_ERR("mesh { triangle { 0, x, y texture { pigment { rgb 1 } } } }",
              "t.pov:1:37: expected a texture identifier, found 'pigment'");
    CHECK_ERR("mesh2 { vertex_vectors { 3, 0, x, y } uv_vectors { 1, <0, 0> } face_indices { 1, <0, 1, 2> } }",
              "t.pov:1:39: mesh2 has no uv_indices and a face index (1) beyond its uv_vectors (1)");
    CHECK_ERR("mesh2 { vertex_vectors { 3, 0, x, y } uv_vectors { 1, <0, 0> } face_indices { 1, <0, 1, 2> }\n"
              "  uv_indices { 1, <0, 0, 1> } }", "t.pov:2:19: uv index 1 out of range (0 to 0)");
    CHECK_ERR("mesh2 { vertex_vectors { 3, 0, x, y } face_indices { 1, <0, 1, 2> } uv_indices { 1, <0, 0, 0> } }",
              "t.pov:1:69: uv_indices without uv_vectors");
    CHECK_ERR("mesh2 { vertex_vectors { 3, 0, x, y } uv_vectors { 1, 0 } face_indices { 1, <0, 1, 2> }\n"
              "  uv_indices { 2, <0, 0, 0>, <0, 0, 0> } }", "t.pov:2:3: uv_indices must have as many entries as face_indices (1)");
    CHECK_ERR("sphere { 0, 1 texture { uv_mapping pigment { rgb 1 } } }",
              "t.pov:1:25: uv_mapping on this object is not supported by rt (mesh2 with uv_vectors and bicubic_patch are)");
    CHECK_ERR("sphere { 0, 1 pigment { uv_mapping rgb 1 } }",
              "t.pov:1:25: uv_mapping on this object is not supported by rt (mesh2 with uv_vectors and bicubic_patch are)");
    CHECK_ERR("mesh2 { vertex_vectors { 3, 0, x, y } face_indices { 1, <0, 1, 2> } pigment { uv_mapping rgb 1 } }",
              "t.pov:1:79: uv_mapping on this object is not supported by rt (mesh2 with uv_vectors and bicubic_patch are)");
    CHECK_ERR("sphere { 0, 1 uv_mapping texture { pigment { rgb 1 } } }",
              "t.pov:1:15: uv_mapping on this object is not supported by rt (mesh2 with uv_vectors and bicubic_patch are)");
    CHECK_ERR("bicubic_patch { type 1 0, x, 2 * x, 3 * x, y, x + y, 2 * x + y, 3 * x + y, 2 * y, x + 2 * y, 2 * x + 2 * y, 3 * x + 2 * y, 3 * y, x + 3 * y, 2 * x + 3 * y, 3 * x + 3 * y\n  pigment { rgb 1 } uv_mapping }", "t.pov:2:21: uv_mapping must come before the object's texture");
    CHECK_ERR("sphere { 0, 1 texture { uv_mapping pigment { rgb 1 } normal { bumps 0.5 } } }",
              "t.pov:1:25: uv_mapping on this object is not supported by rt (mesh2 with uv_vectors and bicubic_patch are)");
    CHECK_ERR("sphere { 0, 1 normal { uv_mapping bumps 0.5 } }",
              "t.pov:1:24: uv_mapping on this object is not supported by rt (mesh2 with uv_vectors and bicubic_patch are)");
    CHECK_ERR("bicubic_patch { type 1 uv_vectors <0, 0>, <1, 0>, <1, 1> }",
              "t.pov:1:58: expected a numeric expression, found '}'");
    /* syntax */
    CHECK_ERR("sphere { <1, 2, 3>, 1", "t.pov:1:22: expected an object modifier or '}' in the sphere, found end of file");
    CHECK_ERR("sphere { <1, 2, 3> }", "t.pov:1:20: expected a numeric expression, found '}'");
    /* among object modifiers POV-Ray takes a colour identifier (and ignores it), never a
       number or a vector */
    CHECK_ERR("sphere { 0, 1 3 }", "t.pov:1:15: expected an object modifier or '}' in the sphere, found '3'");
    CHECK_ERR("#declare V = <1, 0, 0>;\nsphere { 0, 1 V }",
              "t.pov:2:15: expected an object modifier or '}' in the sphere, found vector identifier 'V'");
    CHECK_ERR("sphere { <1, 2, 3, sphere }", "t.pov:1:20: expected ',' or '>', found 'sphere'");
    CHECK_ERR("sphere { 0, Foo }", "t.pov:1:13: expected a numeric expression, found undeclared identifier 'Foo'");
    CHECK_ERR("sphere { 0, 1 pigment { Foo } }",
              "t.pov:1:25: expected a colour, a pattern, a pattern modifier, a transform or '}' in the pigment, found undeclared identifier 'Foo'");
    CHECK_ERR("sphere { 0, rgb 1 }", "t.pov:1:13: expected a numeric expression, found 'rgb'");
    CHECK_ERR("camera { location <1, 2, 3, 4> }", "t.pov:1:19: expected a vector, found a 4-component vector");
    CHECK_ERR("#declare V = <1, 2, 3>; sphere { 0, V }", "t.pov:1:37: expected a float, found a vector");
    CHECK_ERR("#declare A = 1\nsphere { 0, A }", "t.pov:2:1: expected ';' after the value of a #declare, found 'sphere'");
    CHECK_ERR("#declare 5 = 1;", "t.pov:1:10: expected an identifier, found '5'");
    CHECK_ERR("#declare sphere = 1;", "t.pov:1:10: 'sphere' is a reserved word and cannot be declared");
    CHECK_ERR("#declare S = sphere { 0, 1 } S",
              "t.pov:1:30: expected an object or a scene item, found object identifier 'S' (write object { S })");
    CHECK_ERR("pigment { rgb 1 }",
              "t.pov:1:1: expected an object, a light_source, camera, background, global_settings or a directive, found 'pigment'");
    CHECK_ERR("sphere { 0, 1 } ;",
              "t.pov:1:17: expected an object, a light_source, camera, background, global_settings or a directive, found ';'");
    CHECK_ERR("sphere { 0, 1 } @", "t.pov:1:17: unexpected character '@'");
    CHECK_ERR("sphere { 0, 1 } \x01", "t.pov:1:17: unexpected byte 0x01");
    CHECK_ERR("\"unterminated", "t.pov:1:1: unterminated string");
    CHECK_ERR("sphere { 0, 1 }\n  /* unterminated /* */", "t.pov:2:3: unterminated comment");
    CHECK_ERR("#foo", "t.pov:1:1: unknown directive '#foo'");
    /* a '#' without a name stands for nothing (or starts the directive named on a later line) */
    CHECK_ERR("#\n5", "t.pov:2:1: expected an object, a light_source, camera, background, global_settings or a directive, found '5'");
    CHECK_ERR("#\n  declare A = 1 +;", "t.pov:2:18: expected a numeric expression, found ';'");
    /* spline { } and its calls */
    CHECK_ERR("#declare S = spline { }", "t.pov:1:14: a spline must have at least one entry");
    CHECK_ERR("#declare S = spline { cubic_spline }", "t.pov:1:14: a spline must have at least one entry");
    CHECK_ERR("#declare S = spline { 0 }", "t.pov:1:25: a spline entry needs a value after its parameter");
    CHECK_ERR("#declare S = spline { 0, <1,2>, <1,2>, 3 }", "t.pov:1:33: a spline entry's parameter must be a float, not a vector");
    CHECK_ERR("#declare S = spline { 0, <1,2> }\n#declare V = S(<1,2,3>);", "t.pov:2:16: expected a float, found a vector");
    CHECK_ERR("#declare S = spline { 0, <1,2> }\n#declare V = S(0.5, 3);", "t.pov:2:21: expected linear_spline, quadratic_spline, cubic_spline or natural_spline, found '3'");
    CHECK_ERR("#declare S = spline { 0, <1,2> }\n#declare V = S();", "t.pov:2:16: expected a numeric expression, found ')'");
    CHECK_ERR("#declare S = spline { 0, <1,2> }\n#declare F = function { S(x) }", "t.pov:2:25: expected a float, a parameter or a function in the function, found spline identifier 'S'");
    CHECK_ERR("#declare F = function { spline { 0, <1,2> } }\n#declare G = function { F(x).z }", "t.pov:2:30: '.z' of a function with 2 components");
    CHECK_ERR("#declare F = function(a) { spline { 0, <1,2> } }", "t.pov:1:28: a spline function takes one parameter: give no parameter list");
    CHECK_ERR("global_settings { charset latin1 }", "t.pov:1:27: expected ascii, utf8 or sys after charset, found undeclared identifier 'latin1'");
    CHECK_ERR("global_settings { charset sys }\n#debug \"x\"",
              "t.pov:2:8: a string under global_settings { charset sys }: POV-Ray 3.7 cannot convert the system's text format (use charset ascii or utf8)");
    CHECK_ERR("plane { z, 0 normal { average normal_map { [gradient x, 0.5] [<1, 2> bumps] } } }", "t.pov:1:63: expected a float, found a vector");
    CHECK_ERR("#version 4.0;", "t.pov:1:1: #version 4: rt reads scenes for POV-Ray 1.0 to 3.7");
    CHECK_ERR("#error \"stop here\"", "t.pov:1:1: Parse halted by #error directive: stop here");
    CHECK_ERR("#declare A = 1 + #declare B = 2;", "t.pov:1:18: #declare is not allowed inside an expression");
    /* conditionals */
    CHECK_ERR("#if (1) sphere { 0, 1 }", "t.pov:1:1: this #if has no #end");
    CHECK_ERR("#if (0) sphere { 0, 1 }", "t.pov:1:1: this #if has no #end");
    CHECK_ERR("#end", "t.pov:1:1: #end without #if, #while, #for, #switch or #macro");
    CHECK_ERR("#else", "t.pov:1:1: #else without #if");
    CHECK_ERR("#if (<1, 2, 3>) #end", "t.pov:1:5: the condition must be a float, not a vector");
    CHECK_ERR("#ifdef (5) #end", "t.pov:1:9: expected an identifier, found '5'");
    CHECK_ERR("#macro M() sphere { 0, 1 }", "t.pov:1:1: this #macro has no #end");
    /* values */
    CHECK_ERR("sphere { 0, 1 / 0 }", "t.pov:1:15: division by zero");
    CHECK_ERR("sphere { 0, mod(1, 0) }", "t.pov:1:13: mod by zero");
    CHECK_ERR("camera { location vnormalize(0) }", "t.pov:1:19: vnormalize of a zero vector");
    CHECK_ERR("camera { location <1, 2, 3>.t }", "t.pov:1:29: '.t' of a value with 3 components");
    CHECK_ERR("camera { cylinder 5 }", "t.pov:1:10: cylinder camera type 5 is not 1, 2, 3 or 4");
    CHECK_ERR("camera { mesh_camera { 0 0 mesh { triangle { 0, x, y } } } }",
              "t.pov:1:24: mesh_camera: the rays per pixel (0) must be a whole number from 1");
    CHECK_ERR("camera { mesh_camera { 1 4 mesh { triangle { 0, x, y } } } }",
              "t.pov:1:26: mesh_camera: distribution type 4 is not 0, 1, 2 or 3");
    CHECK_ERR("camera { mesh_camera { 2 3 mesh { triangle { 0, x, y } } } }",
              "t.pov:1:26: mesh_camera distribution 3 takes 1 ray per pixel, not 2");
    CHECK_ERR("camera { mesh_camera { 1 3 smooth mesh { triangle { 0, x, y } } } }",
              "t.pov:1:28: expected a mesh or '}' in the mesh_camera, found 'smooth'");
    CHECK_ERR("camera { mesh_camera { 1 3 mesh { triangle { 0, x, y } } smooth mesh { triangle { 0, x, y } } } }",
              "t.pov:1:65: expected '}', found 'mesh'");
    CHECK_ERR("mesh { triangle { 0, x, y uv_vectors <0, 0>, <1, 0> } }",
              "t.pov:1:53: expected a numeric expression, found '}'");
    CHECK_ERR("#declare T = texture { pigment { rgb 1 } }\nmesh { triangle { 0, x, y texture { T } uv_vectors <0, 0>, <1, 0>, <0, 1> } }",
              "t.pov:2:41: expected '}' after the triangle's corners, uv_vectors and texture, found 'uv_vectors'");
    CHECK_ERR("camera { mesh_camera { 2 2 mesh { triangle { 0, x, y } } } }",
              "t.pov:1:26: mesh_camera distribution 2 takes 1 ray per pixel, not 2");
    CHECK_ERR("camera { mesh_camera { 2 0 mesh { triangle { 0, x, y } } } }",
              "t.pov:1:10: mesh_camera distribution 0: 2 rays per pixel need as many meshes, not 1");
    CHECK_ERR("camera { mesh_camera { 1 0 } }", "t.pov:1:10: mesh_camera without a mesh");
    CHECK_ERR("camera { mesh_camera { 1 0 sphere { 0, 1 } } }",
              "t.pov:1:28: expected a mesh or '}' in the mesh_camera, found 'sphere'");
    CHECK_ERR("camera { mesh_camera { 1 0 mesh { triangle { 0, x, y } } smooth } }",
              "t.pov:1:58: mesh_camera: smooth goes with distribution 3 only");
    CHECK_ERR("#declare S = sphere { 0, 1 }\ncamera { mesh_camera { 1 0 mesh { S } } }",
              "t.pov:2:35: expected a mesh identifier, a triangle or a smooth_triangle, found object identifier 'S'");
    CHECK_ERR("camera { angle 180 }", "t.pov:1:10: camera angle must be less than 180 degrees");
    CHECK_ERR("camera { angle -1 }", "t.pov:1:10: camera angle must be greater than 0");
    CHECK_ERR("camera { up 0 }", "t.pov:1:10: camera up is a zero vector");
    CHECK_ERR("camera { location 0 look_at 0 }",
              "t.pov:1:1: the camera is degenerate (look_at at the location, parallel up and right, or a value that is not finite)");
    CHECK_ERR("global_settings { assumed_gamma 0 }", "t.pov:1:19: assumed_gamma must be greater than 0");
    CHECK_ERR("global_settings { adc_bailout 2 }", "t.pov:1:19: adc_bailout above 1 is not supported by rt");
    CHECK_ERR("sphere { 0, 1 matrix <1,0,0, 0,0,0, 0,0,1, 0,0,0> }", "t.pov:1:15: singular matrix");
    CHECK_ERR("sphere { 0, 1 transform { scale 0.5 inverse inverse translate x } finish { reflection { 0.5 exponent 0 } } }",
              "t.pov:1:93: reflection exponent 0");
    CHECK_ERR("sphere { 0, 1 finish { reflection { 0.5 fresnel 2 } } }", "t.pov:1:41: fresnel must be on or off");
    CHECK_ERR("light_source { 0, 1 fade_distance -1 fade_power 2 }",
              "t.pov:1:1: a negative fade_distance is not supported by rt");
    CHECK_ERR("srgb 1", "t.pov:1:1: expected an object, a light_source, camera, background, global_settings or a directive, found 'srgb'");
    CHECK_ERR("#declare C = srgb 0.5;", "t.pov:1:14: srgb colours need assumed_gamma to be set before them");
    /* meshes */
    CHECK_ERR("mesh { }", "t.pov:1:1: mesh without triangles");
    CHECK_ERR("mesh2 { vertex_vectors { 3, 0, x, y } face_indices { 1, <0, 1, 3> } }",
              "t.pov:1:57: face index 3 out of range (0 to 2)");
    CHECK_ERR("mesh2 { vertex_vectors { 3, 0, x, y } face_indices { 1, <0, 1, -1> } }",
              "t.pov:1:57: face index -1 out of range (0 to 2)");
    CHECK_ERR("mesh2 { vertex_vectors { 3, 0, x, y } face_indices { 1, <0, 1, 2>, 5 } }",
              "t.pov:1:68: a texture index in face_indices needs a texture_list before it");
    CHECK_ERR("mesh2 { vertex_vectors { 1.5, 0 } }",
              "t.pov:1:26: vertex_vectors count 1.5 is not a whole number from 0 to 715827882");
    CHECK_ERR("mesh2 { vertex_vectors { 1000000000000, 0 } }",
              "t.pov:1:26: vertex_vectors count 1e+12 is not a whole number from 0 to 715827882");
    CHECK_ERR("mesh2 { vertex_vectors { 1000, 0, x } }", "t.pov:1:37: expected a numeric expression, found '}'");
    CHECK_ERR("mesh2 { face_indices { 1, <0, 1, 2> } }", "t.pov:1:9: face_indices before vertex_vectors");
    CHECK_ERR("mesh2 { vertex_vectors { 3, 0, x, y } }", "t.pov:1:1: mesh2 without face_indices");
    CHECK_ERR("mesh2 { vertex_vectors { 3, 0, x, y } normal_vectors { 2, x, y } face_indices { 1, <0, 1, 2> } }",
              "t.pov:1:1: mesh2 has normal_vectors but no normal_indices, and not one normal per vertex");
    CHECK_ERR("mesh2 { vertex_vectors { 3, 0, x, y } normal_vectors { 2, x, y } face_indices { 1, <0, 1, 2> } "
              "normal_indices { 2, <0, 1, 1>, <0, 0, 0> } }",
              "t.pov:1:96: normal_indices must have as many entries as face_indices (1)");
    CHECK_ERR("mesh2 { vertex_vectors { 3, 0, x, y } normal_vectors { 2, x, y } face_indices { 1, <0, 1, 2> } "
              "normal_indices { 1, <0, 1, 2> } }",
              "t.pov:1:116: normal index 2 out of range (0 to 1)");
    CHECK_ERR("mesh2 { vertex_vectors { 3, 0, x, y } face_indices { 1, <0, 1, 2> } vertex_vectors { 1, 0 } }",
              "t.pov:1:69: vertex_vectors after face_indices");
    CHECK_ERR("mesh2 { vertex_vectors { 3, 0, x, y } face_indices { 1, <0, 1, 2> } normal_vectors { 1, 0 } }",
              "t.pov:1:69: normal_vectors after face_indices");
    CHECK_ERR("mesh2 { vertex_vectors { 3, 0, x, y } face_indices { 1, <0, 1, 2> } face_indices { 1, <0, 1, 2> } }",
              "t.pov:1:69: a second face_indices");
    CHECK_ERR("mesh2 { vertex_vectors { 0 } }", "t.pov:1:9: mesh2 without vertices");
    CHECK_ERR("mesh2 { vertex_vectors { 3, 0, x, y } face_indices { 0 } }", "t.pov:1:39: mesh2 without triangles");
    CHECK_ERR("mesh2 { }", "t.pov:1:1: mesh2 without vertex_vectors");
    CHECK_ERR("sphere { 0, 1 split_union off }", "t.pov:1:15: 'split_union' is not allowed in this object");
    CHECK_ERR("camera { location (<1, 2, 3> ? 1 : 2) }", "t.pov:1:20: the condition of '?' must be a float");
    CHECK_ERR("camera { location abs(<1, 2, 3>) }", "t.pov:1:22: expected a float argument, found a vector");
    CHECK_ERR("camera { location vaxis_rotate(x, 0, 30) }", "t.pov:1:19: vaxis_rotate about a zero axis");
    CHECK_ERR("global_settings { max_trace_level sqrt(-1) }", "t.pov:1:19: max_trace_level is not a number");
    CHECK_ERR("sphere { 0, 1 translate <1e308, 0, 0> * 10 }", "t.pov:1:15: transform with a value that is not finite");
    CHECK_ERR("light_source { <1e308, 0, 0> * 10, 1 }", "t.pov:1:1: light_source at a position that is not finite");
    CHECK_ERR("camera { location 1e999 }",
              "t.pov:1:1: the camera is degenerate (look_at at the location, parallel up and right, or a value that is not finite)");
    CHECK_ERR("#include \"\"", "t.pov:1:1: #include of an empty file name");
    {
        char big[700];
        memset(big, '1', sizeof big);
        memcpy(big, "camera { location ", 18);
        big[sizeof big - 1] = 0;
        CHECK_ERR(big, "t.pov:1:19: number too long (681 characters)");
    }
    /* positions in files: lines, columns, and the file of an include */
    CHECK_ERR("\n\n   \t  parametric", "t.pov:3:7: 'parametric' is not supported by rt");
    CHECK_ERR("// a comment\n/* a /* nested */ comment */ parametric", "t.pov:2:30: 'parametric' is not supported by rt");
    CHECK_ERR("#include \"colors.inc\"\nsphere { 0, 1 pigment { Nonexistent } }",
              "t.pov:2:25: expected a colour, a pattern, a pattern modifier, a transform or '}' in the pigment, found undeclared identifier 'Nonexistent'");
}

/* ---- warnings: POV-Ray's, through the callback ---- */
static char warnings[4096];

static void collect(void *user, const char *msg)
{
    size_t n = strlen(warnings);
    (void)user;
    snprintf(warnings + n, sizeof warnings - n, "%s\n", msg);
}

static void test_warnings(void)
{
    pov_options o = pov_options_default();
    pov_scene ps;
    char err[512];
    const char *src =
        "#version 3.7\n"
        "triangle { 0, x, y scale <2, 0, 2> finish { roughness 0 } }\n"
        "#undef Nothing\n"
        "#warning concat(\"look \", \"here\")\n"
        "triangle { 0, x, 2 * x }\n"
        "mesh2 { vertex_vectors { 3, 0, x, y } normal_vectors { 3, 0, y, z } face_indices { 1, <0, 1, 2> } }\n"
        "sphere { 0, 1 rgb 1 }\n"
        "#declare C = rgb <1, 0, 0>;\n"
        "sphere { 0, 1 C }\n";
    o.warning = collect;
    warnings[0] = 0;
    if (CHECK(pov_load_memory("w.pov", src, strlen(src), &o, &ps, err, sizeof err) == 0)) {
        const char *want =
            "w.pov:1:1: warning: #version without ';'\n"
            "w.pov:2:20: warning: scale by 0 in y changed to 1\n"
            "w.pov:2:45: warning: zero roughness used\n"
            "w.pov:3:8: warning: #undef of 'Nothing', which is not declared\n"
            "w.pov:4:1: warning: look here\n"
            "w.pov:6:59: warning: zero normal in mesh2 changed to <1,0,0>\n"
            "w.pov:7:15: warning: a colour outside a texture is ignored (as POV-Ray does)\n"
            "w.pov:9:15: warning: a colour outside a texture is ignored (as POV-Ray does)\n"
            "warning: w.pov: no assumed_gamma: 1.0 is used, as POV-Ray 3.7 does\n"
            "warning: w.pov: 1 degenerate primitives were dropped\n";
        if (!CHECK(strcmp(warnings, want) == 0)) printf("  got:\n%s  expected:\n%s", warnings, want);
        CHECK_INT(ps.warnings, 10);
        pov_scene_free(&ps);
    } else printf("  %s\n", err);
}

/* ---- declarations rt cannot read: an error only where they are used ---- */
static void test_deferred(void)
{
    pov_scene ps;
    char err[1024];
    double v[3];
    /* the standard includes declare much a scene never uses */
    if (CHECK(load("#declare Q = quadric { <1, 1, 1>, <0, 0, 0>, <0, 0, 0>, -1 }\nsphere { 0, 1 }", &ps, err, sizeof err) == 0)) {
        CHECK_INT(ps.spheres, 1);
        pov_scene_free(&ps);
    } else printf("  %s\n", err);
    if (CHECK(load("#include \"shapes.inc\"\n#include \"textures.inc\"\nsphere { 0, 1 }", &ps, err, sizeof err) == 0)) {
        CHECK_INT(ps.spheres, 1);
        pov_scene_free(&ps);
    } else printf("  %s\n", err);
    CHECK_ERR("#declare J = ovus { 1, 0.5 }\nsphere { 0, 1 }\n  object { J }",
              "t.pov:3:12: 'J' cannot be used: its declaration at t.pov:1:1 uses 'ovus', which is not supported by rt");
    CHECK_ERR("#local D = datetime(0);\ncamera { location <D, 0, 0> }",
              "t.pov:2:20: 'D' cannot be used: its declaration at t.pov:1:1 uses 'datetime', which is not supported by rt");
    /* a declaration of a deferred identifier is deferred in turn, naming the chain */
    CHECK_ERR("#declare A = ovus { 1, 0.5 }\n#declare B = object { A scale 2 }\nobject { B }",
              "t.pov:3:10: 'B' cannot be used: its declaration at t.pov:2:1 uses 'A', which cannot be used: "
              "its declaration at t.pov:1:1 uses 'ovus', which is not supported by rt");
    CHECK_ERR("#declare P = pigment { tiling 9 color_map { [0 rgb 0] [1 rgb 1] } }\nsphere { 0, 1 pigment { P } }",
              "t.pov:2:25: 'P' cannot be used: its declaration at t.pov:1:1 uses tiling 9, which is not supported by rt (tiling 1 to 6 are)");
    /* the skipped value: nested braces, strings, comments, #if (run: a false branch may be
       unbalanced), #while to its #end, layered textures; then reading goes on */
    if (CHECK(evalv("#declare T = texture { pigment { rgb 1 } /* } */ // }\n"
                    "  #if (0) } #else finish { translucency { \"}\" /* { */ } } #end\n"
                    "  #while (0) } #end normal { bumps { } } }\n"
                    "  texture { pigment { rgbt 1 } }\n"
                    "#declare After = <3, 4, 5>;\n"
                    "#declare F = function(x) { x * 2 }\n"
                    "#declare G = 1;", "After + G", v))) {
        CHECK_NEAR(v[0], 4, 0); CHECK_NEAR(v[1], 5, 0); CHECK_NEAR(v[2], 6, 0);
    }
    /* a macro's object without ';': the value ends before the next object */
    if (CHECK(load("#macro M(P) P #end\n#declare T = M(pigment { rgb 1 })\nsphere { 0, 1 }\n", &ps, err, sizeof err) == 0)) {
        CHECK_INT(ps.spheres, 1);
        pov_scene_free(&ps);
    } else printf("  %s\n", err);
    /* directives inside a declared block run, as in POV-Ray */
    if (CHECK(evalv("#declare M = mesh { #local A = 1; triangle { 0, x, y } #declare B = A + 1; }", "<B, 0, 0>", v)))
        CHECK_NEAR(v[0], 2, 0);
    CHECK_ERR("#declare T = texture { pigment { rgb 1 } #if (1) finish { translucency } #end }\nsphere { 0, 1 texture { T } }",
              "t.pov:2:25: 'T' cannot be used: its declaration at t.pov:1:1 uses 'translucency', which is not supported by rt");
    /* what is not an unsupported feature stays an error where it is */
    CHECK_ERR("#declare T = texture { pigment { rgb 1 } finish { phong } }",
              "t.pov:1:57: expected a numeric expression, found '}'");
    CHECK_ERR("#declare Q = parametric { 3, <1, 1> ", "t.pov:1:1: this declaration has no end");
    CHECK_ERR("sphere { 0, 1 photons { target ", "t.pov:1:15: this block has no closing '}'");
}

/* default { } without '#', as POV-Ray reads it */
static void test_default_keyword(void)
{
    pov_scene ps;
    char err[512];
    if (CHECK(load("default { finish { ambient 0.3 } }\nsphere { 0, 1 }", &ps, err, sizeof err) == 0)) {
        CHECK_INT(ps.spheres, 1);
        pov_scene_free(&ps);
    } else printf("  %s\n", err);
    CHECK_ERR("default { finish { ambient 0.3 } sphere { 0, 1 } }",
              "t.pov:1:34: expected texture, pigment, normal, finish or '}' in #default, found 'sphere'");
}

/* What is beyond a Whitted tracer: an error naming it, or with approximate left out with
   one warning per feature */
static void test_beyond_whitted(void)
{
    static const struct { const char *src, *error, *warning; } cases[] = {
        { "global_settings { radiosity { brightness 1 count 100 } }\nsphere { 0, 1 }",
          "t.pov:1:19: 'radiosity' is global illumination, beyond a Whitted tracer; --approximate renders without it",
          "t.pov:1:19: warning: approximation: 'radiosity' (global illumination, beyond a Whitted tracer) left out\n" },
        { "global_settings { photons { count 1000 } }\nsphere { 0, 1 photons { target reflection on } }\n"
          "light_source { 0, 1 photons { refraction on } }",
          "t.pov:1:19: 'photons' is photon mapping, beyond a Whitted tracer; --approximate renders without it",
          "t.pov:1:19: warning: approximation: 'photons' (photon mapping, beyond a Whitted tracer) left out\n" },
        { "sphere { 0, 1 hollow interior { ior 1.5 media { emission 1 density { spherical } } } }",
          "t.pov:1:41: 'media' is participating media, beyond a Whitted tracer; --approximate renders without it",
          "t.pov:1:41: warning: approximation: 'media' (participating media, beyond a Whitted tracer) left out\n" },
        { "media { scattering { 1, 0.1 } }\nsphere { 0, 1 }\nmedia { absorption 1 }\n"
          "light_source { 0, 1 media_interaction off media_attenuation on }",
          "t.pov:1:1: 'media' is participating media, beyond a Whitted tracer; --approximate renders without it",
          "t.pov:1:1: warning: approximation: 'media' (participating media, beyond a Whitted tracer) left out\n" },
        { "sphere { 0, 1 finish { phong 1 subsurface { translucency <1, 0.5, 0.5> } } }",
          "t.pov:1:32: 'subsurface' is subsurface scattering, beyond a Whitted tracer; --approximate renders without it",
          "t.pov:1:32: warning: approximation: 'subsurface' (subsurface scattering, beyond a Whitted tracer) left out\n" },
        { "global_settings { mm_per_unit 40 subsurface { samples 400, 40 } }\nsphere { 0, 1 }",
          "t.pov:1:34: 'subsurface' is subsurface scattering, beyond a Whitted tracer; --approximate renders without it",
          "t.pov:1:34: warning: approximation: 'subsurface' (subsurface scattering, beyond a Whitted tracer) left out\n" },
        { "camera { location -5 * z aperture 0.4 blur_samples 4, 20 focal_point 0 confidence 0.9 variance 1/128 }\nsphere { 0, 1 }",
          "t.pov:1:26: 'aperture' above 0 is focal blur, beyond a Whitted tracer; --approximate renders without it",
          "t.pov:1:26: warning: approximation: 'aperture' above 0 (focal blur, beyond a Whitted tracer) left out\n" },
        { "sphere { 0, 1 finish { diffuse 0.7 crand 0.2 } }\nplane { y, 0 finish { crand 0.1 } }",
          "t.pov:1:36: 'crand' is random graininess, different in every POV-Ray render, beyond a Whitted tracer; --approximate renders without it",
          "t.pov:1:36: warning: approximation: 'crand' (random graininess, different in every POV-Ray render, beyond a Whitted tracer) left out\n" },
    };
    size_t i;
    for (i = 0; i < sizeof cases / sizeof *cases; i++) {
        pov_options o = pov_options_default();
        pov_scene ps;
        char err[1024];
        check_case("%s", cases[i].src);
        CHECK_ERR(cases[i].src, cases[i].error);
        o.approximate = 1;
        o.warning = collect;
        warnings[0] = 0;
        if (CHECK(pov_load_memory("t.pov", cases[i].src, strlen(cases[i].src), &o, &ps, err, sizeof err) == 0)) {
            CHECK_INT(ps.spheres, 1);
            if (!CHECK(strncmp(warnings, cases[i].warning, strlen(cases[i].warning)) == 0))
                printf("  got:\n%s  expected:\n%s", warnings, cases[i].warning);
            CHECK(strstr(warnings + strlen(cases[i].warning), "approximation") == NULL);   /* once */
            pov_scene_free(&ps);
        } else printf("  %s\n", err);
    }
    check_case(NULL);
    /* aperture 0 is a pinhole camera: no error */
    {
        pov_scene ps;
        char err[512];
        if (CHECK(load("camera { aperture 0 blur_samples 10 focal_point 0 }", &ps, err, sizeof err) == 0)) pov_scene_free(&ps);
        else printf("  %s\n", err);
        /* nor mm_per_unit without subsurface, its only user */
        if (CHECK(load("global_settings { mm_per_unit 40 }\nsphere { 0, 1 }", &ps, err, sizeof err) == 0)) pov_scene_free(&ps);
        else printf("  %s\n", err);
        /* nor crand 0 */
        if (CHECK(load("sphere { 0, 1 finish { crand 0 } }", &ps, err, sizeof err) == 0)) pov_scene_free(&ps);
        else printf("  %s\n", err);
    }
    /* a crand finish that include files declare and the scene never uses leaves nothing out:
       no warning; used through a texture, the warning names the finish */
    {
        static const char *const unused = "#declare F = finish { crand 0.3 }\n"
                                          "#declare T = texture { finish { F } }\nsphere { 0, 1 }";
        static const char *const used = "#declare F = finish { crand 0.3 }\n"
                                        "#declare T = texture { finish { F } }\nsphere { 0, 1 texture { T } }";
        pov_options o = pov_options_default();
        pov_scene ps;
        char err[512];
        o.approximate = 1;
        o.warning = collect;
        warnings[0] = 0;
        if (CHECK(pov_load_memory("t.pov", unused, strlen(unused), &o, &ps, err, sizeof err) == 0)) {
            CHECK(strstr(warnings, "approximation") == NULL);
            pov_scene_free(&ps);
        } else printf("  %s\n", err);
        warnings[0] = 0;
        if (CHECK(pov_load_memory("t.pov", used, strlen(used), &o, &ps, err, sizeof err) == 0)) {
            if (!CHECK(strstr(warnings, "t.pov:1:23: warning: approximation: 'crand'") != NULL))
                printf("  got:\n%s", warnings);
            pov_scene_free(&ps);
        } else printf("  %s\n", err);
        CHECK_ERR(used, "t.pov:3:25: 'T' cannot be used: its declaration at t.pov:2:1 uses 'F', which cannot be used: "
                        "its declaration at t.pov:1:1 uses 'crand', which is random graininess, different in every "
                        "POV-Ray render, beyond a Whitted tracer; --approximate renders without it");
    }
}

/* ---- shapes (validate/pov/shapes.c): the first hit of a ray, errors, warnings ---- */
/* The first hit along org + t dir in a scene given as text; 0 where none or on error. */
static int shape_hit(const char *src, rt_vec3 org, rt_vec3 dir, rt_hit *hit)
{
    pov_scene ps;
    char err[512];
    rt_context ctx;
    rt_render_desc rd;
    rt_ray ray;
    int r;
    if (!CHECK(load(src, &ps, err, sizeof err) == 0)) { check_note("%s: %s", src, err); return 0; }
    CHECK(rt_scene_commit(ps.scene) == RT_OK);
    memset(&rd, 0, sizeof rd);
    rt_context_init(&ctx, ps.scene, &rd);
    ray.org = org; ray.dir = dir; ray.tmin = 0; ray.tmax = 1e30;
    r = rt_intersect(&ctx, &ray, hit);
    pov_scene_free(&ps);
    return r;
}

static void check_shape_hit_(const char *src, double oz, double t, double nz, int line)
{
    rt_hit h;
    double tol = sizeof(rt_real) == sizeof(float) ? 1e-5 : 1e-9;
    check_case("%s", src);
    if (t < 0) { CHECK_AT(__FILE__, line, !shape_hit(src, rt_vec(0.01, 0.02, (rt_real)oz), rt_vec(0, 0, 1), &h)); return; }
    if (!CHECK_AT(__FILE__, line, shape_hit(src, rt_vec(0.01, 0.02, (rt_real)oz), rt_vec(0, 0, 1), &h))) return;
    CHECK_NEAR_AT(__FILE__, line, h.t, t, tol);
    if (!isnan(nz)) CHECK_NEAR_AT(__FILE__, line, h.ng.z, nz, 1e-5);
}
#define CHECK_SHAPE_HIT(src, oz, t, nz) check_shape_hit_(src, oz, t, nz, __LINE__)

static int collect_one(const char *src, char *warnings_out, size_t n)
{
    pov_options o = pov_options_default();
    pov_scene ps;
    char err[512];
    o.warning = collect;
    warnings[0] = 0;
    if (!CHECK(pov_load_memory("s.pov", src, strlen(src), &o, &ps, err, sizeof err) == 0)) {
        check_note("%s: %s", src, err);
        return 0;
    }
    snprintf(warnings_out, n, "%s", warnings);
    pov_scene_free(&ps);
    return 1;
}

static void test_shapes(void)
{
    char w[4096];
    /* rays along +z from z = -5 (or from inside) through x = 0.01, y = 0.02 */
    CHECK_SHAPE_HIT("box { <-1, -1, 2>, <1, 1, -1> }", -5, 4, -1);         /* corners swapped per axis */
    CHECK_SHAPE_HIT("box { -1, 1 scale <1, 1, 3> }", -5, 2, -1);
    CHECK_SHAPE_HIT("box { -1, 1 rotate y * 90 translate z }", 0.5, 1.5, 1);   /* from inside: the far face */
    CHECK_SHAPE_HIT("box { -1, 1 scale 0.01 translate 5 * x }", -5, -1, 0);
    CHECK_SHAPE_HIT("cylinder { -z, z, 0.5 }", -5, 4, -1);                  /* the base cap */
    CHECK_SHAPE_HIT("cylinder { -z, z, 0.5 open }", -5, -1, 0);             /* no caps: along the axis, nothing */
    CHECK_SHAPE_HIT("cylinder { -z, z, -0.5 }", -5, 4, -1);                 /* POV-Ray squares the radius */
    CHECK_SHAPE_HIT("cone { -z, 1, z, 0 }", -5, 4, -1);
    CHECK_SHAPE_HIT("cone { -z, 1, z, 0.5 open }", -5, -1, 0);
    CHECK_SHAPE_HIT("disc { z, -z, 1 }", -5, 6, -1);
    CHECK_SHAPE_HIT("disc { z, -z, 1, 0.5 }", -5, -1, 0);                   /* through the hole */
    CHECK_SHAPE_HIT("disc { z, z, 1, 0 rotate y * 180 }", -5, 4, -1);
    CHECK_SHAPE_HIT("torus { 2, 0.5 }", -5, 5 - sqrt(pow(2 + sqrt(0.25 - 0.0004), 2) - 0.0001), NAN);
    CHECK_SHAPE_HIT("torus { 0.5, 0.25 sturm on }", -5, 5 - sqrt(pow(0.5 + sqrt(0.0625 - 0.0004), 2) - 0.0001), NAN);
    CHECK_SHAPE_HIT("torus { 2, 0.5 rotate x * 90 sturm }", -5, -1, 0);     /* through the hole */
    CHECK_SHAPE_HIT("quadric { <1, 1, 1>, 0, 0, -4 }", -5, 5 - sqrt(4 - 0.0005), -sqrt(4 - 0.0005) / 2);
    CHECK_SHAPE_HIT("sphere { 0, 1 scale <1, 1, 2> }", -5, 5 - 2 * sqrt(1 - 0.0005), NAN);
    CHECK_SHAPE_HIT("sphere { 0, 1 scale <1, 1, 2> rotate y * 90 }", -5, 5 - sqrt(1 - 0.0001 / 4 - 0.0004), NAN);
    /* inverse turns the normal out of the inverted solid, as it does the plane's */
    CHECK_SHAPE_HIT("sphere { 0, 1 inverse }", -5, 5 - sqrt(1 - 0.0005), sqrt(1 - 0.0005));
    CHECK_SHAPE_HIT("plane { z, 1 inverse }", -5, 6, -1);
    CHECK_SHAPE_HIT("object { cylinder { -y, y, 1 } rotate x * 90 scale <1, 1, 2> }", -5, 3, -1);
    /* planes in CSG are taken into world space: translated, rotated, scaled unevenly */
    CHECK_SHAPE_HIT("intersection { plane { -z, 1 } plane { z, 1 } translate z * 2 }", -5, 6, -1);
    CHECK_SHAPE_HIT("intersection { plane { x, 1 } plane { -x, 1 } rotate y * 90 scale 2 }", -5, 3, -1);
    CHECK_SHAPE_HIT("intersection { plane { x, 1 } plane { -x, 1 } rotate y * 90 scale <1, 1, 4> }", -5, 1, -1);
    CHECK_SHAPE_HIT("difference { box { -2, 2 } plane { z, 1 rotate x * 180 } }", -5, 3, -1);
    /* bounded_by bounds a CSG that rt cannot bound itself (planes); one that holds the object
       changes nothing, also where it moves with the transforms after it only */
    CHECK_SHAPE_HIT("intersection { plane { z, 1 } plane { -z, 1 } bounded_by { sphere { 0, 2 } } }", -5, 4, -1);
    CHECK_SHAPE_HIT("intersection { plane { z, 1 } plane { -z, 1 } sphere { 0, 1.5 } translate 5 * x "
                    "bounded_by { box { <3, -2, -2>, <7, 2, 2> } } translate -5 * x }", -5, 4, -1);
    /* what POV-Ray refuses */
    CHECK_ERR("cylinder { y, y, 1 }", "t.pov:1:1: degenerate cylinder: its base point is its cap point (POV-Ray stops here too)");
    CHECK_ERR("cone { y, 1, y, 2 }", "t.pov:1:1: degenerate cone: its base point is its cap point (POV-Ray stops here too)");
    CHECK_ERR("cone { y, 1, y, 1 }", "t.pov:1:1: degenerate cone: its base point is its cap point (POV-Ray stops here too)");
    CHECK_ERR("cylinder { 0, y, 1 translate x open }", "t.pov:1:32: expected an object modifier or '}' in the cylinder, found 'open'");
    CHECK_ERR("cylinder { 0, y, 1 open open }", "t.pov:1:25: expected an object modifier or '}' in the cylinder, found 'open'");
    CHECK_ERR("box { 0, 1 sturm }", "t.pov:1:12: 'sturm' is not allowed in this object");
    CHECK_ERR("quadric { <1, 1, 1>, 0, 0, -1 open }", "t.pov:1:31: expected an object modifier or '}' in the quadric, found 'open'");
    CHECK_ERR("blob { sphere { 0, 1, 1 scale <1e-200, 1, 1> scale <1, 1e-200, 1> } }", "t.pov:1:46: the blob component's transform is singular");
    CHECK_ERR("blob { sphere { 0, 1, 1 translate x foo } }", "t.pov:1:37: expected a transform, a texture, pigment, normal, finish or '}' after the blob component's strength, found undeclared identifier 'foo'");
    CHECK_ERR("blob { sphere { 0, 1, 1 translate x 2 } }", "t.pov:1:37: expected a transform, a texture, pigment, normal, finish or '}' after the blob component's strength, found '2'");
    /* blob components' own textures (a material map), mesh {} triangles' uv_vectors */
    CHECK_SHAPE_HIT("blob { threshold 0.5 sphere { 0, 1, 1 pigment { rgb 1 } scale 2 } cylinder { <5, 5, 5>, <6, 5, 5>, 0.5, -1 texture { pigment { rgb 0 } } } "
                    "component 1, 1, <-5, 5, 5> pigment { rgb x } }", -5, 5 - sqrt(4 * (1 - sqrt(0.5)) - 0.0005), NAN);
    CHECK_SHAPE_HIT("union { blob { sphere { 0, 1, 2 pigment { rgb 1 } } } pigment { rgb y } }", -5, 5 - sqrt(1 - sqrt(0.5) - 0.0005), NAN);
    CHECK_SHAPE_HIT("mesh { triangle { <-1, -1, 0>, <1, -1, 0>, <0, 1, 0> uv_vectors <0, 0>, <1, 0>, <0, 1> }\n"
                    "  triangle { <-1, -1, 1>, <1, -1, 1>, <0, 1, 1> } uv_mapping pigment { checker scale 0.1 } normal { uv_mapping bumps } }", -5, 5, -1);
    /* a transform whose determinant underflows to 0 (POV-Ray takes one of 1e-13) */
    CHECK_ERR("box { 0, 1 scale <1e-200, 1, 1> scale <1e-200, 1, 1> }", "t.pov:1:1: the box's transform is singular");
    /* what rt does not have */
    CHECK_ERR("cone { 0, -1, y, 1 }", "t.pov:1:1: a cone with a negative radius is not supported by rt");
    CHECK_ERR("torus { -1, 0.5 }", "t.pov:1:1: a torus with a negative major radius is not supported by rt");
    /* empty shapes: dropped with a warning, as POV-Ray renders nothing of them */
    if (collect_one("#version 3.7; global_settings { assumed_gamma 1 }\n"
                    "cylinder { 0, y, 0 } disc { 0, y, 1, 2 }\n torus { 1, 0 } quadric { 0, 0, 0, 1 } box { 0, 1 }",
                    w, sizeof w)) {
        const char *want =
            "s.pov:2:1: warning: this cylinder is empty (a zero or non-finite size, or a hole as large as the disc) and is dropped, as POV-Ray shows nothing of it\n"
            "s.pov:2:22: warning: this disc is empty (a zero or non-finite size, or a hole as large as the disc) and is dropped, as POV-Ray shows nothing of it\n"
            "s.pov:3:2: warning: this torus is empty (a zero or non-finite size, or a hole as large as the disc) and is dropped, as POV-Ray shows nothing of it\n"
            "s.pov:3:17: warning: this quadric is empty (a zero or non-finite size, or a hole as large as the disc) and is dropped, as POV-Ray shows nothing of it\n";
        if (!CHECK(strcmp(w, want) == 0)) check_note("got:\n%s  expected:\n%s", w, want);
    }
    /* mesh_camera distribution 3 reads the first mesh only */
    check_case("mesh_camera distribution 3, two meshes");
    if (collect_one("#version 3.7; global_settings { assumed_gamma 1 }\ncamera { mesh_camera { 1 3 mesh { triangle { 0, x, y uv_vectors <0, 0>, <1, 0>, <0, 1> } }\n"
                    "  mesh { smooth_triangle { 0, z, x, z, y, z } } smooth } }\nsphere { 0, 1 }", w, sizeof w)) {
        const char *want = "s.pov:2:10: warning: mesh_camera distribution 3 uses the first mesh only\n";
        if (!CHECK(strcmp(w, want) == 0)) check_note("got:\n%s  expected:\n%s", w, want);
    }
    /* a plain sphere under translate and uniform scale stays rt.h's own sphere */
    {
        pov_scene ps;
        char err[512];
        if (CHECK(load("sphere { x, 1 scale 2 translate y } sphere { 0, 1 scale <1, 2, 1> } box { 0, 1 }", &ps, err, sizeof err) == 0)) {
            rt_scene_info info;
            CHECK(rt_scene_commit(ps.scene) == RT_OK);
            rt_scene_get_info(ps.scene, &info);
            CHECK_INT(info.spheres, 1);
            CHECK_INT(info.objects, 3);
            CHECK(info.features & RT_FEATURE_USER);
            pov_scene_free(&ps);
        } else check_note("%s", err);
    }
}

/* ---- counts and settings ---- */
static void test_scene_contents(void)
{
    pov_scene ps;
    char err[512];
    const char *src =
        "#version 3.7;\n"
        "global_settings { assumed_gamma 1.0 max_trace_level 300 adc_bailout 0.01 ambient_light rgb <1, 0.5, 0.25> }\n"
        "background { rgbt <0.2, 0.4, 0.6, 0.5> }\n"
        "sphere { 0, 1 } plane { y, -1 } triangle { 0, x, y } smooth_triangle { 0, z, x, z, y, z }\n"
        "mesh { triangle { 0, x, y } triangle { 0, y, z } }\n"
        "mesh2 { vertex_vectors { 4, 0, x, y, z } face_indices { 3, <0, 1, 2>, <0, 2, 3>, <0, 1, 1> } }\n"
        "#declare U = union { sphere { 0, 1 } sphere { x, 1 } light_source { 0, 1 } }\n"
        "object { U } object { U translate y }\n"
        "light_source { <1, 2, 3>, rgb 1 }\n";
    if (!CHECK(load(src, &ps, err, sizeof err) == 0)) { printf("  %s\n", err); return; }
    CHECK_INT(ps.spheres, 5);
    CHECK_INT(ps.planes, 1);
    CHECK_INT(ps.triangles, 6);          /* the degenerate mesh2 face is dropped */
    CHECK_INT(ps.rejected, 1);
    CHECK_INT(ps.lights, 3);
    CHECK_INT(ps.settings.max_trace_level, 256);   /* clamped as POV-Ray */
    CHECK_NEAR(ps.settings.adc_bailout, 0.01, 1e-7);
    CHECK_NEAR(ps.settings.ambient_light.g, 0.5, 1e-7);
    CHECK_NEAR(ps.settings.background.r, 0.1, 1e-7);   /* 3.7: rgb * (1 - transmit) */
    CHECK_NEAR(ps.settings.background.b, 0.3, 1e-7);
    CHECK_INT(ps.settings.legacy_opacity, 0);
    CHECK_INT(ps.gamma_mode, POV_GAMMA_LINEAR);
    CHECK_NEAR(ps.version, 3.7, 1e-12);
    pov_scene_free(&ps);

    /* no #version: POV-Ray 3.6 rules */
    if (CHECK(load("background { rgbt <0.2, 0.4, 0.6, 0.5> }", &ps, err, sizeof err) == 0)) {
        CHECK_NEAR(ps.settings.background.r, 0.2, 1e-7);
        CHECK_INT(ps.settings.legacy_opacity, 1);
        CHECK_INT(ps.gamma_mode, POV_GAMMA_LEGACY);
        CHECK_NEAR(ps.version, 3.62, 1e-12);
        CHECK_NEAR(pov_value_to_linear(&ps, 0.5), 0.21404114048223255, 1e-12);
        pov_scene_free(&ps);
    }
    if (CHECK(load("#version 3.7; global_settings { assumed_gamma 2.2 }", &ps, err, sizeof err) == 0)) {
        CHECK_INT(ps.gamma_mode, POV_GAMMA_POWER);
        CHECK_NEAR(pov_value_to_linear(&ps, 0.5), pow(0.5, 2.2), 1e-12);
        CHECK_NEAR(pov_value_to_linear(&ps, -0.5), -pow(0.5, 2.2), 1e-12);
        pov_scene_free(&ps);
    }
    /* a #version in an include (colors.inc sets 3.5, then restores) makes a 3.7 scene */
    if (CHECK(load("#include \"colors.inc\"", &ps, err, sizeof err) == 0)) {
        CHECK_INT(ps.settings.legacy_opacity, 0);
        CHECK_INT(ps.gamma_mode, POV_GAMMA_LINEAR);
        pov_scene_free(&ps);
    } else printf("  %s\n", err);
    if (CHECK(load("#version 3.5;", &ps, err, sizeof err) == 0)) {
        CHECK_INT(ps.settings.legacy_opacity, 1);
        CHECK_INT(ps.gamma_mode, POV_GAMMA_LEGACY);
        pov_scene_free(&ps);
    }
}

static void check_vec(rt_vec3 v, double x, double y, double z, double tol, const char *what)
{
    int ok;
    tol = tol > TOL ? tol : TOL;
    ok = CHECK_REL(v.x, x, tol, tol);
    ok &= CHECK_REL(v.y, y, tol, tol);
    ok &= CHECK_REL(v.z, z, tol, tol);
    if (!ok)
        printf("  %s: got <%g, %g, %g>, expected <%g, %g, %g>\n", what, (double)v.x, (double)v.y, (double)v.z, x, y, z);
}

static void test_camera(void)
{
    static const struct { const char *kw; rt_camera_type type; } types[] = {
        {"perspective", RT_CAMERA_PERSPECTIVE}, {"orthographic", RT_CAMERA_ORTHOGRAPHIC},
        {"fisheye", RT_CAMERA_FISHEYE}, {"ultra_wide_angle", RT_CAMERA_ULTRA_WIDE_ANGLE},
        {"omnimax", RT_CAMERA_OMNIMAX}, {"panoramic", RT_CAMERA_PANORAMIC},
        {"spherical", RT_CAMERA_SPHERICAL}, {"cylinder 1", RT_CAMERA_CYLINDER_1},
        {"cylinder 2", RT_CAMERA_CYLINDER_2}, {"cylinder 3", RT_CAMERA_CYLINDER_3},
        {"cylinder 4", RT_CAMERA_CYLINDER_4}
    };
    pov_scene ps;
    char err[512], src[512];
    size_t i;
    rt_camera want;
    rt_camera_desc d;
    for (i = 0; i < sizeof types / sizeof *types; i++) {
        check_case("camera %s", types[i].kw);
        snprintf(src, sizeof src, "camera { %s location <1, 2, -3> look_at <0, 1, 0> angle 100 }", types[i].kw);
        if (!CHECK(load(src, &ps, err, sizeof err) == 0)) { printf("  %s\n", err); continue; }
        CHECK_INT(ps.camera.type, types[i].type);
        CHECK_NEAR(ps.camera.angle, 100, 1e-12);
        pov_scene_free(&ps);
    }
    check_case(NULL);
    /* the defaults: POV-Ray's camera {} */
    if (CHECK(load("camera { }", &ps, err, sizeof err) == 0)) {
        check_vec(ps.camera.location, 0, 0, 0, 0, "location");
        check_vec(ps.camera.direction, 0, 0, 1, 0, "direction");
        check_vec(ps.camera.up, 0, 1, 0, 0, "up");
        check_vec(ps.camera.right, 1.33, 0, 0, 1e-15, "right");
        pov_scene_free(&ps);
    }
    /* the items are resolved in POV-Ray's fixed order whatever their order, by rt.h */
    memset(&d, 0, sizeof d);
    d.location = rt_vec(1, 2, -3); d.look_at = rt_vec(0, 1, 0); d.has_look_at = 1;
    d.right = rt_vec(-1.5, 0, 0); d.up = rt_vec(0, 2, 0); d.sky = rt_vec(0.2, 1, 0); d.angle = 60;
    rt_camera_init(&want, &d);
    if (CHECK(load("camera { look_at <0, 1, 0> angle 60 sky <0.2, 1, 0> up 2 * y right -1.5 * x location <1, 2, -3> }",
                   &ps, err, sizeof err) == 0)) {
        check_vec(ps.camera.location, want.location.x, want.location.y, want.location.z, 1e-12, "location");
        check_vec(ps.camera.direction, want.direction.x, want.direction.y, want.direction.z, 1e-12, "direction");
        check_vec(ps.camera.up, want.up.x, want.up.y, want.up.z, 1e-12, "up");
        check_vec(ps.camera.right, want.right.x, want.right.y, want.right.z, 1e-12, "right");
        pov_scene_free(&ps);
    } else printf("  %s\n", err);
    /* transforms come after everything else and move the resolved vectors */
    if (CHECK(load("camera { translate <1, 0, 0> location <0, 0, -5> look_at 0 rotate <0, 90, 0> scale 2 }",
                   &ps, err, sizeof err) == 0)) {
        /* look_at first: direction +z, right 1.33 x; translate x; rotate y 90 (z -> x); scale 2 */
        check_vec(ps.camera.location, -10, 0, -2, 1e-12, "location");
        check_vec(ps.camera.direction, 2, 0, 0, 1e-12, "direction");
        check_vec(ps.camera.right, 0, 0, -2.66, 1e-12, "right");
        check_vec(ps.camera.up, 0, 2, 0, 1e-12, "up");
        pov_scene_free(&ps);
    } else printf("  %s\n", err);
    if (CHECK(load("camera { spherical angle 300 120 } camera { location x }", &ps, err, sizeof err) == 0)) {
        CHECK_INT(ps.camera.type, RT_CAMERA_PERSPECTIVE);  /* the last camera wins, from scratch */
        check_vec(ps.camera.location, 1, 0, 0, 0, "location");
        pov_scene_free(&ps);
    }
    if (CHECK(load("camera { spherical angle 300, 120 }", &ps, err, sizeof err) == 0)) {
        CHECK_NEAR(ps.camera.angle, 300, 0);
        CHECK_NEAR(ps.camera.angle_v, 120, 0);
        pov_scene_free(&ps);
    }
    if (CHECK(load("camera { spherical }", &ps, err, sizeof err) == 0)) {
        CHECK_NEAR(ps.camera.angle, 360, 0);
        CHECK_NEAR(ps.camera.angle_v, 180, 0);
        pov_scene_free(&ps);
    }
}

static int same_camera(const rt_camera *a, const rt_camera *b)
{
    return a->type == b->type && a->angle == b->angle && a->angle_v == b->angle_v
        && a->location.x == b->location.x && a->location.y == b->location.y && a->location.z == b->location.z
        && a->direction.x == b->direction.x && a->direction.y == b->direction.y && a->direction.z == b->direction.z
        && a->up.x == b->up.x && a->up.y == b->up.y && a->up.z == b->up.z
        && a->right.x == b->right.x && a->right.y == b->right.y && a->right.z == b->right.z;
}

/* camera { Id [items] }: the declared camera, changed by the items after it */
static void test_camera_identifiers(void)
{
    static const struct { const char *decl, *use, *literal; } cases[] = {
        { "#declare Cam = camera { orthographic location <1, 2, -3> look_at <0, 1, 0> angle 50 rotate 20 * y }",
          "camera { Cam }",
          "camera { orthographic location <1, 2, -3> look_at <0, 1, 0> angle 50 rotate 20 * y }" },
        { "#declare Cam = camera { location <1, 2, -3> look_at <0, 1, 0> }",
          "camera { Cam angle 30 translate x }",
          "camera { location <1, 2, -3> look_at <0, 1, 0> angle 30 translate x }" },
        { "#declare Cam = camera { location <1, 2, -3> look_at <0, 1, 0> }",
          "camera { Cam fisheye look_at <0, 0, 5> }",
          "camera { fisheye location <1, 2, -3> look_at <0, 0, 5> }" },
        { "#macro M() #local Cam = camera { location -9 * z angle 70 } camera { Cam } #end M()",
          "",
          "camera { location -9 * z angle 70 }" },
        { "#declare Cams = array[2] { camera { location -2 * z }, camera { location <0, 1, -4> look_at 0 } }",
          "camera { Cams[1] up 2 * y }",
          "camera { location <0, 1, -4> look_at 0 up 2 * y }" },
    };
    pov_scene ps, lit;
    char err[512], src[1024];
    size_t i;
    for (i = 0; i < sizeof cases / sizeof *cases; i++) {
        check_case("camera identifier %u", (unsigned)i);
        snprintf(src, sizeof src, "%s\n%s\n", cases[i].decl, cases[i].use);
        if (!CHECK(load(src, &ps, err, sizeof err) == 0)) { printf("  %s\n", err); continue; }
        if (!CHECK(load(cases[i].literal, &lit, err, sizeof err) == 0)) { printf("  %s\n", err); pov_scene_free(&ps); continue; }
        if (!CHECK(same_camera(&ps.camera, &lit.camera)))
            printf("  got location <%g, %g, %g> direction <%g, %g, %g>, expected <%g, %g, %g> <%g, %g, %g>\n",
                   (double)ps.camera.location.x, (double)ps.camera.location.y, (double)ps.camera.location.z,
                   (double)ps.camera.direction.x, (double)ps.camera.direction.y, (double)ps.camera.direction.z,
                   (double)lit.camera.location.x, (double)lit.camera.location.y, (double)lit.camera.location.z,
                   (double)lit.camera.direction.x, (double)lit.camera.direction.y, (double)lit.camera.direction.z);
        pov_scene_free(&ps);
        pov_scene_free(&lit);
    }
    check_case(NULL);
    /* the modifier changes the copy, not the declared camera */
    if (CHECK(load("#declare Cam = camera { location -5 * z }\ncamera { Cam location x }\ncamera { Cam }",
                   &ps, err, sizeof err) == 0)) {
        check_vec(ps.camera.location, 0, 0, -5, 0, "location");
        pov_scene_free(&ps);
    } else printf("  %s\n", err);
    CHECK_ERR("camera { Nope }", "t.pov:1:10: expected a camera identifier, a camera item or '}', found undeclared identifier 'Nope'");
    CHECK_ERR("#declare F = 3;\ncamera { F }", "t.pov:2:10: expected a camera identifier, a camera item or '}', found float identifier 'F'");
    CHECK_ERR("#declare P = pigment { rgb 1 }\ncamera { P }",
              "t.pov:2:10: expected a camera identifier, a camera item or '}', found pigment identifier 'P'");
    CHECK_ERR("#declare Cam = camera { }\ncamera { location x Cam }", "t.pov:2:21: expected a camera item or '}', found camera identifier 'Cam'");
    /* the camera as changed is checked again: a spherical camera's wide angle made perspective */
    CHECK_ERR("#declare Cam = camera { spherical angle 300 }\ncamera { Cam perspective }",
              "t.pov:2:1: camera angle must be less than 180 degrees");
}

/* ---- #include ---- */
static void write_file(const char *dir, const char *name, const char *text)
{
    char path[1200];
    FILE *f;
    snprintf(path, sizeof path, "%s/%s", dir, name);
    f = fopen(path, "w");
    if (!CHECK(f != NULL)) return;
    fputs(text, f);
    fclose(f);
}

static void test_includes(void)
{
    char dir[800], sub[900], lib[900], path[1000], err[1024], want[2400];
    const char *libs[1];
    pov_options o = pov_options_default();
    pov_scene ps;
    snprintf(dir, sizeof dir, "%s/inc", tmpdir);
    snprintf(sub, sizeof sub, "%s/sub", dir);
    snprintf(lib, sizeof lib, "%s/lib", dir);
    if (!CHECK(mkdir(dir, 0700) == 0 && mkdir(sub, 0700) == 0 && mkdir(lib, 0700) == 0)) return;
    write_file(dir, "main.pov",
               "#version 3.7;\n#include \"near.inc\"\n#include \"sub/outer.inc\"\n#include \"fromlib.inc\"\n"
               "#include \"noext\"\n"
               "#ifdef (Hidden) #error \"a #local leaked out of its file\" #end\n"
               "camera { location <Near, Deep, Lib + Noext> }\n");
    write_file(dir, "near.inc", "#declare Near = 1;\n");
    write_file(sub, "outer.inc", "#local Hidden = 5;\n#include \"deeper.inc\"\n#declare Deep = Hidden + Deeper;\n");
    write_file(sub, "deeper.inc", "#declare Deeper = 2;\n");
    write_file(lib, "fromlib.inc", "#declare Lib = 10;\n");
    write_file(lib, "noext.inc", "#declare Noext = 100;\n");
    libs[0] = lib;
    o.library_paths = libs;
    o.library_path_count = 1;
    snprintf(path, sizeof path, "%s/main.pov", dir);
    if (CHECK(pov_load(path, &o, &ps, err, sizeof err) == 0)) {
        check_vec(ps.camera.location, 1, 7, 110, 0, "include values");
        pov_scene_free(&ps);
    } else printf("  %s\n", err);
    /* errors inside an include name that file */
    write_file(dir, "bad.inc", "#declare X = 1;\n  parametric { }\n");
    write_file(dir, "bad.pov", "#include \"bad.inc\"\n");
    snprintf(path, sizeof path, "%s/bad.pov", dir);
    CHECK(pov_load(path, &o, &ps, err, sizeof err) != 0);
    snprintf(want, sizeof want, "%s/bad.inc:2:3: 'parametric' is not supported by rt", dir);
    if (!CHECK(strcmp(err, want) == 0)) printf("  got %s\n  expected %s\n", err, want);
    /* a missing include */
    write_file(dir, "missing.pov", "\n  #include \"nowhere.inc\"\n");
    snprintf(path, sizeof path, "%s/missing.pov", dir);
    CHECK(pov_load(path, &o, &ps, err, sizeof err) != 0);
    snprintf(want, sizeof want, "%s/missing.pov:2:3: cannot find the include file \"nowhere.inc\" (searched %s and the library paths)", dir, dir);
    if (!CHECK(strcmp(err, want) == 0)) printf("  got %s\n  expected %s\n", err, want);
    /* a file that includes itself: bounded */
    write_file(dir, "loop.pov", "#include \"loop.pov\"\n");
    snprintf(path, sizeof path, "%s/loop.pov", dir);
    CHECK(pov_load(path, &o, &ps, err, sizeof err) != 0);
    CHECK(strstr(err, "#include nested more than 32 deep") != NULL);
    /* an #if left open in an include */
    write_file(dir, "open.inc", "#if (1)\n");
    write_file(dir, "open.pov", "#include \"open.inc\"\n#end\n");
    snprintf(path, sizeof path, "%s/open.pov", dir);
    CHECK(pov_load(path, &o, &ps, err, sizeof err) != 0);
    snprintf(want, sizeof want, "%s/open.inc:1:1: this #if has no #end in its file", dir);
    if (!CHECK(strcmp(err, want) == 0)) printf("  got %s\n  expected %s\n", err, want);
    /* a value that ends at the end of its include: the look-ahead for a layered texture
       after it closes the file, whose text held the name; a #local there goes with its file */
    write_file(dir, "eofdefer.inc", "#declare B = blob { threshold 0.5 sphere { 0, 1, 1 } }");
    write_file(dir, "eoftex.inc", "#declare T = texture { pigment { rgb 0.5 } }\n"
                                  "#local L = texture { pigment { rgb 1 } }");
    write_file(dir, "eof.pov", "#include \"eofdefer.inc\"\n#include \"eoftex.inc\"\n"
                               "#ifdef (L) #error \"a #local leaked out of its file\" #end\n"
                               "#ifndef (B) #error \"B is not declared\" #end\n"
                               "sphere { 0, 1 texture { T } }\n");
    snprintf(path, sizeof path, "%s/eof.pov", dir);
    if (CHECK(pov_load(path, &o, &ps, err, sizeof err) == 0)) pov_scene_free(&ps);
    else printf("  %s\n", err);
    /* a directory is not a scene */
    CHECK(pov_load(dir, &o, &ps, err, sizeof err) != 0);
    snprintf(want, sizeof want, "%s: not a regular file", dir);
    if (!CHECK(strcmp(err, want) == 0)) printf("  got %s\n", err);
    CHECK(pov_load("/nonexistent/scene.pov", &o, &ps, err, sizeof err) != 0);
    CHECK(strcmp(err, "/nonexistent/scene.pov: cannot open the scene file") == 0);
    o.no_includes = 1;
    CHECK(pov_load_memory("m.pov", "#include \"colors.inc\"", 21, &o, &ps, err, sizeof err) != 0);
    CHECK(strcmp(err, "m.pov:1:1: #include is disabled") == 0);
}

/* POV-Ray's own colors.inc, read from the installed library at run time */
static void test_colors_inc(void)
{
    pov_scene ps;
    char err[512];
    const char *src = "#include \"colors.inc\"\n"
                      "camera { location <Scarlet.red, Gray20.green, Clear.filter> up <SkyBlue.blue, Clear.transmit, 1> }\n";
    if (!CHECK(load(src, &ps, err, sizeof err) == 0)) { printf("  %s\n", err); return; }
    check_vec(ps.camera.location, 0.55, 0.2, 1, 1e-12, "colors.inc");
    CHECK_REL(ps.camera.up.x, 0.8, TOL, TOL);
    CHECK_NEAR(ps.camera.up.y, 0, 0);
    pov_scene_free(&ps);
}

/* ---- limits: errors, never crashes or hangs ---- */
static void test_limits(void)
{
    pov_scene ps;
    char err[512];
    size_t n = 100000, i;
    char *s = (char *)malloc(3 * n + 64);
    pov_options o = pov_options_default();
    if (!s) return;
    memcpy(s, "camera { location ", 18);
    for (i = 18; i < n; i++) s[i] = '(';
    strcpy(s + n, "1");
    CHECK(pov_load_memory("d.pov", s, strlen(s), NULL, &ps, err, sizeof err) != 0);
    if (!CHECK(strcmp(err, "d.pov:1:218: nested more than 200 deep") == 0)) printf("  got %s\n", err);
    for (i = 0; i < n / 8; i++) memcpy(s + 8 * i, "union { ", 8);
    CHECK(pov_load_memory("d.pov", s, n, NULL, &ps, err, sizeof err) != 0);
    if (!CHECK(strcmp(err, "d.pov:1:1607: nested more than 200 deep") == 0)) printf("  got %s\n", err);
    memcpy(s, "camera { location ", 18);
    for (i = 18; i < n; i++) s[i] = i % 2 ? '-' : '+';
    strcpy(s + n, "1");
    CHECK(pov_load_memory("d.pov", s, strlen(s), NULL, &ps, err, sizeof err) != 0);
    CHECK(strstr(err, "nested more than 200 deep") != NULL);
    for (i = 0; i < 300; i++) memcpy(s + 8 * i, "#if (1) ", 8);
    s[8 * 300] = 0;
    CHECK(pov_load_memory("d.pov", s, strlen(s), NULL, &ps, err, sizeof err) != 0);
    CHECK(strstr(err, "#if, #while, #for and #switch nested more than 256 deep") != NULL);
    for (i = 0; i < 300; i++) s[i] = 'a';
    s[300] = 0;
    CHECK(pov_load_memory("d.pov", s, strlen(s), NULL, &ps, err, sizeof err) != 0);
    CHECK(strstr(err, "identifier longer than 256 characters") != NULL);
    /* instancing that doubles 40 times stops at the primitive limit, at once */
    strcpy(s, "#declare A = sphere { 0, 1 }\n");
    for (i = 0; i < 40; i++) {
        size_t l = strlen(s);
        snprintf(s + l, 3 * n + 64 - l, "#declare A = union { object { A } object { A } }\n");
    }
    strcat(s, "object { A }\n");
    o.max_primitives = 1000000;
    CHECK(pov_load_memory("d.pov", s, strlen(s), &o, &ps, err, sizeof err) != 0);
    CHECK(strstr(err, "the scene has more than 1000000 primitives") != NULL);
    /* an empty scene and NUL bytes */
    if (CHECK(pov_load_memory("e.pov", "", 0, NULL, &ps, err, sizeof err) == 0)) pov_scene_free(&ps);
    CHECK(pov_load_memory("z.pov", "sphere { 0, 1 }\0box", 19, NULL, &ps, err, sizeof err) != 0);
    CHECK(strcmp(err, "z.pov:1:16: unexpected byte 0x00") == 0);
    /* a short error buffer is cut, still terminated */
    CHECK(pov_load_memory("x.pov", "box", 3, NULL, &ps, err, 8) != 0);
    CHECK(strcmp(err, "x.pov:1") == 0);
    CHECK(pov_load_memory("x.pov", "box", 3, NULL, &ps, NULL, 0) != 0);
    free(s);
}

/* ---- pattern pigments: read into rt.h's pigment programs ---- */
static pov_pattern_tables *pattern_tables;

/* The colour of object 0's pigment at world point p. */
static rt_rgbft pigment_at(const pov_scene *ps, double x, double y, double z)
{
    return rt_pigment_eval(&ps->scene->materials[ps->scene->objects[0].material].pigment, rt_vec(x, y, z));
}

static void check_rgbft(rt_rgbft c, double r, double g, double b, double f, double t, double tol, const char *what)
{
    if (!(CHECK(fabs(c.r - r) <= tol && fabs(c.g - g) <= tol && fabs(c.b - b) <= tol &&
                fabs(c.f - f) <= tol && fabs(c.t - t) <= tol)))
        check_note("%s: got <%g, %g, %g, %g, %g>, expected <%g, %g, %g, %g, %g>", what, c.r, c.g, c.b, c.f, c.t, r, g, b, f, t);
}

/* bozo at p as pattern.c computes it with noise generator g, through POV-Ray's default bozo map */
static rt_rgbft bozo_direct(pov_vec3 p, int g)
{
    pov_pattern pat = pov_pattern_init(POV_PAT_BOZO);
    pov_color_map map;
    float c[5];
    rt_rgbft r;
    pat.noise_generator = g;
    pov_color_map_default(POV_PAT_BOZO, &map);
    pov_color_map_value(&map, pov_pattern_value(pattern_tables, &pat, p), c);
    r.r = c[0]; r.g = c[1]; r.b = c[2]; r.f = c[3]; r.t = c[4];
    return r;
}

static void test_patterns(void)
{
    pov_scene ps;
    char err[1024], *big;
    const rt_material *m;
    double tol = sizeof(rt_real) == sizeof(float) ? 2e-6 : 1e-6;
    size_t i, k;
    pattern_tables = (pov_pattern_tables *)malloc(sizeof *pattern_tables);
    if (!CHECK(pattern_tables != NULL)) return;
    pov_pattern_tables_init(pattern_tables);
    /* the pattern's space: the pigment's transforms, then the object's */
    if (CHECK(load("sphere { 0, 1 pigment { gradient x color_map { [0 rgb 0] [1 rgb <1, 0.5, 0.25>] } scale 2 }"
                   " rotate 90 * z translate <0, 0, 0.5> }", &ps, err, sizeof err) == 0)) {
        m = &ps.scene->materials[0];
        CHECK(m->pigment.program != NULL);
        CHECK_INT(m->pigment.opaque, 1);
        check_rgbft(pigment_at(&ps, 0.3, 0.6, 0.5), 0.3, 0.15, 0.075, 0, 0, tol, "gradient x, scaled, rotated");
        check_rgbft(pigment_at(&ps, 5, 0.6 + 4, 2), 0.3, 0.15, 0.075, 0, 0, tol, "gradient x repeats");
        pov_scene_free(&ps);
    } else check_note("%s", err);
    /* identifiers, colour_map, the old two-colour entries, filter and transmit */
    if (CHECK(load("#declare M = colour_map { [0, 0.5 color rgb 1 color rgbt <0, 0, 0, 1>] [0.5 rgbf <1, 0, 0, 0.4>] }\n"
                   "#declare P = pigment { gradient y color_map { M } }\n"
                   "sphere { 0, 1 pigment { P } } sphere { x, 1 pigment { P } }\n", &ps, err, sizeof err) == 0)) {
        m = &ps.scene->materials[0];
        CHECK_INT(ps.scene->nmaterials, 1);           /* one pigment, one material */
        CHECK_INT(m->pigment.opaque, 0);
        check_rgbft(pigment_at(&ps, 0, 0.25, 0), 0.5, 0.5, 0.5, 0, 0.5, tol, "old form, halfway");
        check_rgbft(pigment_at(&ps, 0, 0.75, 0), 1, 0, 0, 0.4, 0, tol, "past the last entry");
        pov_scene_free(&ps);
    } else check_note("%s", err);
    /* a texture handed down a union moves with it: each instance has its own pattern space */
    if (CHECK(load("#declare U = union { sphere { 0, 1 } pigment { gradient x } }\n"
                   "object { U } object { U translate 0.5 * x }\n", &ps, err, sizeof err) == 0)) {
        CHECK_INT(ps.scene->nmaterials, 2);
        check_rgbft(pigment_at(&ps, 0.25, 0, 0), 0.25, 0.25, 0.25, 0, 0, tol, "gradient x default map");
        pov_scene_free(&ps);
    } else check_note("%s", err);
    /* the colour lists: checker stays rt.h's own unless rotated; a short list keeps the defaults */
    if (CHECK(load("plane { y, 0 pigment { checker rgb 1 scale 2 } } plane { y, 0.5 pigment { checker rotate 45 * y } }\n"
                   "plane { y, 2 pigment { hexagon rgb 1 } }\n", &ps, err, sizeof err) == 0)) {
        const rt_scene *s = ps.scene;
        CHECK(s->materials[s->objects[0].material].pigment.program == NULL);
        CHECK_INT(s->materials[s->objects[0].material].pigment.type, RT_PIGMENT_CHECKER);
        CHECK(s->materials[s->objects[1].material].pigment.program != NULL);
        /* rotated 45 degrees: the cell of (0.5, 0.5) is (0.707, 0): even, blue; (0, 0.9) is (0.64, -0.64): odd, green */
        check_rgbft(rt_pigment_eval(&s->materials[s->objects[1].material].pigment, rt_vec(0.5, 0.5, 0.5)), 0, 0, 1, 0, 0, 0, "rotated checker");
        check_rgbft(rt_pigment_eval(&s->materials[s->objects[1].material].pigment, rt_vec(0, 0.5, 0.9)), 0, 1, 0, 0, 0, 0, "rotated checker");
        check_rgbft(rt_pigment_eval(&s->materials[s->objects[2].material].pigment, rt_vec(0.01, 2, 0.01)), 1, 1, 1, 0, 0, 0, "hexagon 1");
        pov_scene_free(&ps);
    } else check_note("%s", err);
    /* the noise generator: the pattern's, global_settings', else 2 (1 before #version 3.5) */
    {
        static const struct { const char *src; int gen; } cases[] = {
            {"sphere { 0, 1 pigment { bozo } }", 2},
            {"#version 3.7; sphere { 0, 1 pigment { bozo } }", 2},
            {"#version 3.1; sphere { 0, 1 pigment { bozo } }", 1},
            {"#version 3.7; global_settings { noise_generator 3 } sphere { 0, 1 pigment { bozo } }", 3},
            {"#version 3.7; sphere { 0, 1 pigment { bozo } } global_settings { noise_generator 1 }", 1},
            {"global_settings { noise_generator 3 } sphere { 0, 1 pigment { bozo noise_generator 1 } }", 1},
        };
        for (i = 0; i < sizeof cases / sizeof *cases; i++) {
            check_case("%s", cases[i].src);
            if (!CHECK(load(cases[i].src, &ps, err, sizeof err) == 0)) { check_note("%s", err); continue; }
            for (k = 0; k < 20; k++) {
                pov_vec3 p;
                rt_rgbft got, want;
                p.x = 0.37 * k - 2.1; p.y = 0.11 * k + 0.3; p.z = 1.7 - 0.23 * k;
                got = pigment_at(&ps, p.x, p.y, p.z);
                want = bozo_direct(p, cases[i].gen);
                if (!CHECK(memcmp(&got, &want, sizeof got) == 0)) { check_note("point %lu differs", (unsigned long)k); break; }
            }
            pov_scene_free(&ps);
        }
        check_case(NULL);
    }
    /* every pattern, with its modifiers, reads */
    if (!CHECK(load("#declare A = 0.3;\n"
                    "sphere { 0, 1 pigment { agate agate_turb 0.5 } }\n"
                    "sphere { 0, 1 pigment { boxed } } sphere { 0, 1 pigment { bumps } } sphere { 0, 1 pigment { cells } }\n"
                    "sphere { 0, 1 pigment { brick rgb 1, rgb 0 brick_size 0.5 mortar 0.1 } }\n"
                    "sphere { 0, 1 pigment { crackle metric 1 offset 0.2 form <1, 0, 0> solid } }\n"
                    "sphere { 0, 1 pigment { cylindrical } } sphere { 0, 1 pigment { dents } }\n"
                    "sphere { 0, 1 pigment { granite turbulence <0.1, 0.2, 0.3> octaves 3 omega 0.4 lambda 2.5 } }\n"
                    "sphere { 0, 1 pigment { leopard } } sphere { 0, 1 pigment { marble sine_wave } }\n"
                    "sphere { 0, 1 pigment { onion scallop_wave } } sphere { 0, 1 pigment { planar cubic_wave } }\n"
                    "sphere { 0, 1 pigment { quilted control0 0.2 control1 0.9 } }\n"
                    "sphere { 0, 1 pigment { radial frequency 6 phase A } } sphere { 0, 1 pigment { ripples poly_wave 2 } }\n"
                    "sphere { 0, 1 pigment { spherical triangle_wave } } sphere { 0, 1 pigment { spotted ramp_wave poly_wave } }\n"
                    "sphere { 0, 1 pigment { waves } } sphere { 0, 1 pigment { wood } } sphere { 0, 1 pigment { wrinkles } }\n"
                    "global_settings { number_of_waves 4 }\n", &ps, err, sizeof err) == 0))
        check_note("%s", err);
    else pov_scene_free(&ps);
    /* errors */
    CHECK_ERR("sphere { 0, 1 pigment { bozo mortar 0.5 } }", "t.pov:1:30: 'mortar' is only for brick patterns");
    CHECK_ERR("sphere { 0, 1 pigment { rgb 1 solid } }", "t.pov:1:31: 'solid' is only for crackle patterns");
    CHECK_ERR("sphere { 0, 1 pigment { bozo noise_generator 4 } }", "t.pov:1:30: noise_generator must be 1, 2 or 3");
    CHECK_ERR("global_settings { noise_generator 0 }", "t.pov:1:19: noise_generator must be 1, 2 or 3");
    CHECK_ERR("sphere { 0, 1 pigment { bozo color_map { } } }", "t.pov:1:30: a color_map needs at least one entry");
    CHECK_ERR("sphere { 0, 1 pigment { bozo color_map { 0.5 rgb 1 } } }",
              "t.pov:1:42: expected '[' (a color_map entry) or '}', found '0.5'");
    CHECK_ERR("sphere { 0, 1 pigment { bozo color_map { [0.5 rgb 1 } } }", "t.pov:1:53: expected ']', found '}'");
    CHECK_ERR("sphere { 0, 1 pigment { checker color_map { [0 rgb 1] } } }",
              "t.pov:1:33: a color_map with checker is not supported by rt (only a list of colours)");
    CHECK_ERR("sphere { 0, 1 pigment { color_map { [0 rgb 1] } } }", "t.pov:1:25: a color_map needs a pattern before it");
    CHECK_ERR("sphere { 0, 1 pigment { hexagon texture { pigment { rgb 1 } } } }",
              "t.pov:1:33: expected a colour, a pattern, a pattern modifier, a transform or '}' in the pigment, found 'texture'");
    CHECK_ERR("sphere { 0, 1 pigment { bozo scale 1e-160 } scale 1e-160 }",
              "t.pov:1:25: the pigment's transform is singular");
    /* POV-Ray's limit: 256 entries */
    big = (char *)malloc(20000);
    if (!CHECK(big != NULL)) return;
    for (k = 256; k <= 257; k++) {
        char want[100];
        size_t col = 0;
        strcpy(big, "sphere { 0, 1 pigment { bozo color_map {");
        for (i = 0; i < k; i++) {
            if (i == 256) col = strlen(big) + 2;
            sprintf(big + strlen(big), " [%g rgb 1]", i / 256.0);
        }
        strcat(big, " } } }");
        if (k == 256) {
            if (CHECK(load(big, &ps, err, sizeof err) == 0)) pov_scene_free(&ps);
            else check_note("%s", err);
        } else {
            snprintf(want, sizeof want, "t.pov:1:%lu: a color_map has more than 256 entries", (unsigned long)col);
            CHECK_ERR(big, want);
        }
    }
    free(big);
    free(pattern_tables);
}

/* ---- normals: read into rt.h's normal programs ---- */
/* object k's normal program at world point (x, y, z) for the unit normal n */
static rt_vec3 normal_at(const pov_scene *ps, int k, double x, double y, double z, rt_vec3 n)
{
    const rt_normal *nr = &ps->scene->materials[ps->scene->objects[k].material].normal;
    rt_hit h;
    memset(&h, 0, sizeof h);
    return nr->program(rt_vec(x, y, z), &h, n, nr->user);
}

static void check_dir(rt_vec3 a, double x, double y, double z, double tol, const char *what)
{
    double la = sqrt(a.x * a.x + a.y * a.y + a.z * a.z), lb = sqrt(x * x + y * y + z * z);
    if (!CHECK(la > 0 && fabs(a.x / la - x / lb) <= tol && fabs(a.y / la - y / lb) <= tol && fabs(a.z / la - z / lb) <= tol))
        check_note("%s: got <%g, %g, %g>, expected the direction of <%g, %g, %g>", what, a.x, a.y, a.z, x, y, z);
}

static void test_normals(void)
{
    pov_scene ps;
    char err[1024];
    double tol = sizeof(rt_real) == sizeof(float) ? 2e-6 : 1e-9;
    pov_noise *no = (pov_noise *)malloc(sizeof *no);
    if (!CHECK(no != NULL)) return;
    pov_noise_init(no);
    /* bumps: n + amount * DNoise at the point in pattern space; a uniform scale leaves the
       slopes; equal normals share one program and one material; amount 0 is no normal */
    if (CHECK(load("sphere { 0, 1 normal { bumps 0.8 } } sphere { x, 1 normal { bumps 0.8 } }\n"
                   "sphere { 0, 1 normal { bumps 0.8 scale 2 } } sphere { 0, 1 normal { bumps 0 } } sphere { 0, 1 }\n"
                   "sphere { 0, 1 texture { normal { bumps bump_size 0.3 } rotate 90 * z } }\n",
                   &ps, err, sizeof err) == 0)) {
        const rt_scene *s = ps.scene;
        pov_vec3 p, q;
        pov_vec3 d;
        const double A = 0.8f, B = 0.3f;   /* amounts are floats, as in POV-Ray */
        p.x = 0.3; p.y = -1.7; p.z = 2.9;
        d = pov_dnoise(no, p);
        CHECK_INT(s->objects[0].material, s->objects[1].material);
        CHECK(s->materials[s->objects[0].material].normal.program != NULL);
        CHECK(s->materials[s->objects[3].material].normal.program == NULL);
        CHECK(s->materials[s->objects[4].material].normal.program == NULL);
        check_dir(normal_at(&ps, 0, p.x, p.y, p.z, rt_vec(0, 0, -1)), A * d.x, A * d.y, A * d.z - 1, tol, "bumps 0.8");
        check_dir(normal_at(&ps, 2, 2 * p.x, 2 * p.y, 2 * p.z, rt_vec(0, 1, 0)), A * d.x, A * d.y + 1, A * d.z, tol,
                  "bumps 0.8 scale 2");
        /* rotated 90 degrees about z: the point (x, y, z) is (y, -x, z) in pattern space, the
           normal comes back rotated */
        q.x = p.y; q.y = -p.x; q.z = p.z;
        d = pov_dnoise(no, q);
        check_dir(normal_at(&ps, 5, p.x, p.y, p.z, rt_vec(1, 0, 0)), -(B * d.y - 1), B * d.x, B * d.z, tol,
                  "bumps, texture rotated");
        pov_scene_free(&ps);
    } else check_note("%s", err);
    /* #declare, #default, normal_map and slope_map read; facets */
    if (CHECK(load("#declare N = normal { ripples 0.5 frequency 2 }\n#default { normal { dents } }\n"
                   "sphere { 0, 1 normal { N } } sphere { 0, 1 }\n"
                   "sphere { 0, 1 normal { gradient x normal_map { [0 bumps] [1 N scale 2] } } }\n"
                   "sphere { 0, 1 normal { onion slope_map { [0 <0, 1>] [1 <1, 0>] } accuracy 0.01 } }\n"
                   "sphere { 0, 1 normal { facets coords 0.5 size 0.2 } }\n",
                   &ps, err, sizeof err) == 0)) {
        int k;
        for (k = 0; k < 5; k++) CHECK(ps.scene->materials[ps.scene->objects[k].material].normal.program != NULL);
        pov_scene_free(&ps);
    } else check_note("%s", err);
    CHECK_ERR("sphere { 0, 1 normal { bozo color_map { [0 rgb 1] } } }", "t.pov:1:29: a color_map is not allowed in a normal");
    CHECK_ERR("sphere { 0, 1 normal { bozo slope_map { [0.5 <0, 1>] [0.2 <1, 0>] } } }",
              "t.pov:1:54: slope_map entries out of order (0.2 after 0.5)");
    CHECK_ERR("sphere { 0, 1 normal { bozo slope_map { [0.5 <0, 1, 2>] } } }",
              "t.pov:1:41: a slope_map entry needs a 2-vector <height, slope>");
    /* a camera's normal: a program on the camera, none without it (test_pov_camera renders it) */
    if (CHECK(load("camera { normal { bumps } }\n", &ps, err, sizeof err) == 0)) {
        CHECK(ps.camera.normal.program != NULL);
        pov_scene_free(&ps);
    } else check_note("%s", err);
    if (CHECK(load("camera { location -z }\n", &ps, err, sizeof err) == 0)) {
        CHECK(ps.camera.normal.program == NULL);
        pov_scene_free(&ps);
    } else check_note("%s", err);
    CHECK_ERR("camera { normal { bozo color_map { [0 rgb 1] } } }", "t.pov:1:24: a color_map is not allowed in a normal");
    CHECK_ERR("sphere { 0, 1 normal { checker normal { bumps } } }",
              "t.pov:1:24: checker as a normal needs 2 normals in its list (have 1)");
    CHECK_ERR("sphere { 0, 1 normal { bumps scale 1e-160 } scale 1e-160 }", "t.pov:1:24: the normal's transform is singular");
    free(no);
}

/* ---- the directive language against POV-Ray's own #debug output ---- */
static char debug_text[16384];

static void debug_collect(void *user, const char *text)
{
    size_t n = strlen(debug_text);
    (void)user;
    snprintf(debug_text + n, sizeof debug_text - n, "%s", text);
}

/* POV-Ray's #debug output for tmpdir/file, which it writes to tmpdir/name.dbg, must be rt's
   (debug_text). 0 where POV-Ray is missing or gave no output. */
static int debug_same_as_povray(const char *file, const char *name)
{
    char args[300], path[1000], *ref;
    size_t len;
    FILE *f;
    if (!povray_needed()) return 0;
    snprintf(args, sizeof args, "+I%s +W4 +H4 -A -F +GD%s.dbg", file, name);
    if (!CHECK(povray_run(tmpdir, args) == 0)) { check_note("povray failed, see %s/povray.log", tmpdir); return 0; }
    snprintf(path, sizeof path, "%s/%s.dbg", tmpdir, name);
    f = fopen(path, "rb");
    if (!CHECK(f != NULL)) return 0;
    ref = (char *)calloc(1, 65536);
    len = fread(ref, 1, 65535, f);
    fclose(f);
    ref[len] = 0;
    if (!CHECK(strcmp(debug_text, ref) == 0)) check_note("rt's #debug output:\n%s\nPOV-Ray's:\n%s", debug_text, ref);
    free(ref);
    return 1;
}

/* Macros (by reference and by value, #local, #declare into an enclosing macro, #undef,
   textual results, recursion, a macro from an include file), #for, #while, #switch with
   fall-through, #break, arrays (2-D, copies, objects, textures, strings), rand/seed
   (shared streams, vectors), str/vstr formats and the string functions. Every line it
   prints is under 80 characters, so POV-Ray's debug stream (wrapped at 80) is unchanged. */
static const char lang_inc[] =
    "#macro IncM(A) #local T = A + 1; T #end\n"
    "#local Hidden = 3;\n"
    "#declare Shown = 4;\n";

static const char lang_scene[] =
    "#version 3.7;\n"
    "#include \"lang.inc\"\n"
    "#macro P(S) #debug concat(S, \"\\n\") #end\n"
    "#macro F(X) P(str(X,0,6)) #end\n"
    "F(IncM(2)) F(Shown) P(concat(\"hid\", str(defined(Hidden),0,0)))\n"
    "#macro SetD(X) #declare X = 5; #end\n"
    "#macro SetL(X) #local X = 7; #end\n"
    "#macro Bump(X) #declare X = X + 1; #end\n"
    "#declare A = 1; SetD(A) F(A) SetL(A) F(A) Bump(A) Bump(A) F(A)\n"
    "#declare Arr = array[3] {1, 2, 3} SetD(Arr[1]) F(Arr[1])\n"
    "#declare V = <1,2,3>; SetD(V) F(V)\n"
    "SetD(A+0) F(A) SetD((A)) F(A)\n"
    "#macro NewG() #declare NewName = 11; #local NewL = 12; #end\n"
    "NewG() F(NewName) F(defined(NewL))\n"
    "#macro Outer() #local L = 1; Inner() F(L) #end\n"
    "#macro Inner() #declare L = 99; #end\n"
    "Outer() F(defined(L))\n"
    "#declare G = 5;\n"
    "#macro Sh() #local G = 6; F(G) #end\n"
    "Sh() F(G)\n"
    "#macro Un(X) #undef X F(defined(X)) #end\n"
    "#declare X = 3; Un(X) F(X)\n"
    "#macro OnePlusTwo() 1+2 #end\n"
    "F(OnePlusTwo()*3)\n"
    "#macro Fact(N) #local R = 1; #if (N > 1) #local R = N*Fact(N-1); #end R #end\n"
    "F(Fact(6))\n"
    "#for (I, 0, 1, 0.1) #end F(I)\n"
    "#for (I, 5, 1, -2) F(I) #end\n"
    "#for (I, 3, 1) P(\"never\") #end\n"
    "#declare C = 0; #for (I, 1, 10) #declare C = C + 1; #if (I = 3) #declare I = 8; #end #end F(C)\n"
    "#for (I, 1, 3) #for (J, 1, 2) P(concat(str(I,0,0), \",\", str(J,0,0))) #end #end\n"
    "#macro Sw(V) #switch (V) #case (1) P(\"one\") #break #range (3, 5) P(\"3..5\") #break #range (4, 6) P(\"4..6\") #break #case (7) P(\"c7\") #else P(\"else\") #end #end\n"
    "Sw(1) Sw(5) Sw(6) Sw(7) Sw(9)\n"
    "#declare M2 = array[2][3] { {1, 2, 3}, {4, 5, 6} }\n"
    "F(M2[1][2]) F(dimension_size(M2, 2)) F(dimension_size(M2, 3)) F(dimensions(M2)) F(M2[0.99999999999][1.7])\n"
    "#declare B = M2; #declare B[0][0] = 100; F(M2[0][0]) F(B[0][0])\n"
    "#declare R = seed(-7); #declare R2 = R; F(rand(R)) F(rand(R2)) F(rand(R))\n"
    "F(rand(seed(7))) F(rand(seed(7)))\n"
    "#declare S3 = seed(3.7); #declare VV = <rand(S3), rand(S3), rand(S3)>; P(vstr(3, VV, \",\", 0, 17))\n"
    "P(str(2.5,0,0)) P(str(-0.5,0,0)) P(str(1,0,-1)) P(str(1,-10,-1)) P(str(2.5,2.9,1.9)) P(str(1e300,0,3)) P(str(999.9995,0,3))\n"
    "P(vstr(3, 7, \",\",0,1)) P(vstr(5,<1,2,3>,\" \",0,0))\n"
    "F(strcmp(\"a\",\"c\")) F((\"A\" = \"a\")) F(val(\"3.25\")) F(asc(\"A\")) F(file_exists(\"lang.inc\")) F(file_exists(\"nope.inc\"))\n"
    "P(strlwr(\"AbC\")) F(bitwise_and(6, 3)) F(bitwise_or(6, 3)) F(bitwise_xor(6, 3))\n"
    "#declare Objs = array[2] { sphere { 0, 1 }, sphere { 1, 1 } }\n"
    "#declare Tx = array[2] { texture { pigment { rgb 1 } }, texture { pigment { rgb 0 } } }\n"
    "#declare Str = array[2] { \"x\", \"y\" } P(Str[1])\n"
    "#macro MkSphere(Rad) sphere { 0, Rad pigment { rgb 1 } } #end\n"
    "union { object { Objs[0] texture { Tx[1] } } MkSphere(2) }\n"
    "#declare Cnt = 0; #while (1) #declare Cnt = Cnt + 1; #if (Cnt > 4) #break #end #end F(Cnt)\n";

static void test_language_vs_povray(void)
{
    char path[1000], err[1024];
    pov_scene ps;
    pov_options o = pov_options_default();
    write_file(tmpdir, "lang.inc", lang_inc);
    write_file(tmpdir, "lang.pov", lang_scene);
    snprintf(path, sizeof path, "%s/lang.pov", tmpdir);
    debug_text[0] = 0;
    o.debug = debug_collect;
    if (!CHECK(pov_load(path, &o, &ps, err, sizeof err) == 0)) { check_note("%s", err); return; }
    pov_scene_free(&ps);
    /* a few of POV-Ray 3.7.0.10's own values (#debug str(rand(R), 0, 17)), for when the
       comparison below cannot run: seed(-7)'s first three and seed(3.7)'s */
    CHECK(strstr(debug_text, "0.046073\n0.322661\n0.331288\n") != NULL);
    CHECK(strstr(debug_text, "0.26597287698322275,0.52823622560320338,0.49954818899267078") != NULL);
    if (debug_same_as_povray("lang.pov", "lang")) CHECK(strlen(debug_text) > 500);
}

/* min_extent and max_extent against POV-Ray's #debug output: the boxes of shapes turned,
   scaled and moved (a sphere that stays one, a box, a cylinder and a disc in POV-Ray's frame
   for their axis), of unions, intersections, differences, objects, bounded and clipped
   objects, infinite ones (+-1e10), all in single precision; text to 1e-3 (POV-Ray's boxes
   of glyphs are a little wider than their outlines). */
static const char extent_scene[] =
    "#version 3.7;\n"
    "global_settings { assumed_gamma 1 }\n"
    "#macro P(O) #local A = min_extent(O); #local B = max_extent(O);\n"
    "#debug concat(vstr(3, A, \" \", 0, 9), \"\\n\", vstr(3, B, \" \", 0, 9), \"\\n\") #end\n"
    "#macro T(O) #local A = min_extent(O); #local B = max_extent(O);\n"
    "#debug concat(str(floor(A.x * 1000 + 0.5), 0, 0), \" \", str(floor(A.y * 1000 + 0.5), 0, 0), \" \",\n"
    "  str(floor(A.z * 1000 + 0.5), 0, 0), \" \", str(floor(B.x * 1000 + 0.5), 0, 0), \" \",\n"
    "  str(floor(B.y * 1000 + 0.5), 0, 0), \" \", str(floor(B.z * 1000 + 0.5), 0, 0), \"\\n\") #end\n"
    "P(sphere { <1,2,3>, 0.5 })\n"
    "P(sphere { <1,2,3>, 0.5 rotate 45*z scale 2 })\n"
    "P(sphere { 0, 1 scale <1,2,3> translate x })\n"
    "P(box { <-1,-2,-3>, <1,2,3> rotate 30*y })\n"
    "P(plane { y, 1 })\n"
    "P(cylinder { 0, <1,1,0>, 0.5 })\n"
    "P(cone { 0, 1, y, 0.5 rotate <10,20,30> })\n"
    "P(torus { 2, 0.5 rotate 45*x })\n"
    "P(disc { 0, <1,2,3>, 2, 1 })\n"
    "P(triangle { 0, x, <0,1,2> translate -y })\n"
    "P(mesh { triangle { 0, x, y } triangle { 0, z, <1,1,1> } scale 2 })\n"
    "P(union { sphere { 0, 1 } box { 1, 3 } })\n"
    "P(union { plane { y, 0 } sphere { 0, 1 } })\n"
    "P(intersection { sphere { 0, 1 } box { 0.5, 3 } })\n"
    "P(difference { box { -1, 1 } sphere { 0, 1.2 } })\n"
    "P(merge { sphere { 0, 1 } box { 0.5, 3 } rotate 20*y })\n"
    "P(union { union { sphere { 0, 1 rotate 30*z } box { 0.5, 3 } rotate 20*y } translate x rotate 30*x })\n"
    "#declare O = sphere { 0, 1 translate 5 }\n"
    "P(O) P(object { O translate -x })\n"
    "P(sphere { 0, 1 bounded_by { box { -0.5, 0.5 } } })\n"
    "P(sphere { 0, 1 clipped_by { box { -0.5, 0.7 } } })\n"
    "P(prism { 0, 1, 4, <0,0>, <1,0>, <1,1>, <0,0> })\n"
    "P(superellipsoid { <0.5,0.5> })\n"
    "P(blob { threshold 0.6 sphere { <1,2,3>, 2, 5 } sphere { <-1,0,1>, 0.5, 2 } rotate 20*x })\n"
    "P(poly { 2, <1,0,0,0,1,0,0,1,0,-1> })\n"
    "T(text { ttf \"cyrvetic.ttf\" \"A\" 1, 0 })\n"
    "T(text { ttf \"cyrvetic.ttf\" \"AB\" 0.5, 0 scale 2 rotate 10*y })\n";

static void test_extent_vs_povray(void)
{
    char path[1000], err[1024];
    pov_scene ps;
    pov_options o = pov_options_default();
    write_file(tmpdir, "extent.pov", extent_scene);
    snprintf(path, sizeof path, "%s/extent.pov", tmpdir);
    debug_text[0] = 0;
    o.debug = debug_collect;
    if (!CHECK(pov_load(path, &o, &ps, err, sizeof err) == 0)) { check_note("%s", err); return; }
    pov_scene_free(&ps);
    /* POV-Ray 3.7.0.10's own values, for when the comparison below cannot run: a turned
       sphere (single precision: the upper corner is the lower plus the size), a plane */
    CHECK(strstr(debug_text, "0.500000000 1.500000000 2.500000000\n1.500000000 2.500000000 3.500000000\n") != NULL);
    CHECK(strstr(debug_text, "-10000000000.000000000 -10000000000.000000000 -10000000000.000000000\n") != NULL);
    if (debug_same_as_povray("extent.pov", "extent")) CHECK(strlen(debug_text) > 500);
}

static void test_extent_errors(void)
{
    char path[1000], err[1024];
    pov_scene ps;
    pov_options o = pov_options_default();
    write_file(tmpdir, "ext1.pov", "#declare A = min_extent(5);\n");
    snprintf(path, sizeof path, "%s/ext1.pov", tmpdir);
    if (CHECK(pov_load(path, &o, &ps, err, sizeof err) != 0)) CHECK(strstr(err, "ext1.pov:1:25: expected an object") != NULL);
    else pov_scene_free(&ps);
    write_file(tmpdir, "ext2.pov", "#declare L = lathe { linear_spline 3, <0,0>, <1,1>, <0,2> }\n"
                                   "#declare A = max_extent(L);\nsphere { A, 1 }\n");
    snprintf(path, sizeof path, "%s/ext2.pov", tmpdir);
    if (CHECK(pov_load(path, &o, &ps, err, sizeof err) != 0)) {
        if (!CHECK(strstr(err, "ext2.pov:3:10: 'A' cannot be used") &&
                   strstr(err, "uses the bounding box of a lathe (min_extent, max_extent), which is not supported by rt")))
            check_note("%s", err);
    } else pov_scene_free(&ps);
}

/* #fopen, #write, #read, #fclose against POV-Ray's #debug output: the file written (floats
   as %g, vectors with a space after them, append), read back item by item with defined()
   finding its end, and values left undefined when a #read runs past the end. The data are
   comma-separated: without the commas POV-Ray's #read gives odd values (signs lost). */
static const char *const fileio_scene =
    "#version 3.7;\n"
    "global_settings { assumed_gamma 1 }\n"
    "#fopen F \"io.txt\" write\n"
    "#write (F, \"\\\"ab c\\\",\", 5, \",\", 1.23456789, \",\", 1e-7, \",\", 123456789, \",\", <1,2.5,-3>, \",\", <1,2>, \",\\n\")\n"
    "#write (F \"-7,\" 0.5)\n"
    "#fclose F\n"
    "#fopen F \"io.txt\" append\n"
    "#write (F, \", <4,-5,6,7>\\n\")\n"
    "#fclose F\n"
    "#fopen G \"io.txt\" read\n"
    "#declare N = 0;\n"
    "#while (defined(G))\n"
    "  #undef A\n"          /* POV-Ray reads no value into an identifier that holds a 2-D vector */
    "  #read (G, A)\n"
    "  #switch (N)\n"
    "  #case (0) #debug concat(A, \"\\n\") #break\n"
    "  #case (5) #debug concat(vstr(3, A, \",\", 0, 6), \"\\n\") #break\n"
    "  #case (6) #debug concat(vstr(2, A, \",\", 0, 6), \"\\n\") #break\n"
    "  #case (9) #debug concat(vstr(4, A, \",\", 0, 6), \"\\n\") #break\n"
    "  #else #debug concat(str(A, 0, 9), \"\\n\")\n"
    "  #end\n"
    "  #declare N = N + 1;\n"
    "#end\n"
    "#debug concat(\"items \", str(N, 0, 0), \"\\n\")\n"
    "#fclose G\n"
    "#fopen H \"io.txt\" read\n"
    "#macro R() #read (H, S, V1, V2, V3, V4, V5, V6, V7, V8, V9, V10, V11) #end\n"
    "R()\n"
    "#debug concat(S, \" \", str(V8, 0, 3), \" \", str(V2, 0, 3), \"\\n\")\n"
    "#ifdef (V10) #debug \"V10 defined\\n\" #else #debug \"V10 undefined\\n\" #end\n"
    "#ifdef (H) #debug \"H open\\n\" #else #debug \"H at its end\\n\" #end\n"
    "#fclose H\n";

static void test_fileio(void)
{
    char cwd[1000], path[1000], err[1024], text[4096];
    size_t len;
    FILE *f;
    pov_scene ps;
    pov_options o = pov_options_default();
    int r;
    write_file(tmpdir, "io.pov", fileio_scene);
    snprintf(path, sizeof path, "%s/io.pov", tmpdir);
    debug_text[0] = 0;
    o.debug = debug_collect;
    /* files are written into the working directory */
    if (!CHECK(getcwd(cwd, sizeof cwd) != NULL && chdir(tmpdir) == 0)) return;
    r = pov_load(path, &o, &ps, err, sizeof err);
    f = fopen("io.txt", "rb");
    len = f ? fread(text, 1, sizeof text - 1, f) : 0;
    if (f) fclose(f);
    text[len] = 0;
    if (!CHECK(chdir(cwd) == 0)) return;
    if (!CHECK(r == 0)) { check_note("%s", err); return; }
    pov_scene_free(&ps);
    /* the bytes POV-Ray 3.7.0.10 writes for these #write's */
    if (!CHECK(strcmp(text, "\"ab c\",5,1.23457,1e-07,1.23457e+08,<1,2.5,-3> ,<1,2> ,\n-7,0.5, <4,-5,6,7>\n") == 0))
        check_note("io.txt: %s", text);
    CHECK(strstr(debug_text, "items 10\n") != NULL);
    CHECK(strstr(debug_text, "V10 undefined\nH at its end\n") != NULL);
    debug_same_as_povray("io.pov", "io");
}

/* Bad #fopen, #read and #write: errors at file:line:column; writes only into the working
   directory */
static void test_fileio_errors(void)
{
    static const struct { const char *src, *err; } cases[] = {
        { "#fopen F \"../x.txt\" write\n", "t.pov:1:1: #fopen \"../x.txt\" write: rt writes files only into the working directory" },
        { "#fopen F \"/tmp/x.txt\" append\n", "t.pov:1:1: #fopen \"/tmp/x.txt\" append: rt writes" },
        { "#fopen F \"no such file.txt\" read\n", "t.pov:1:1: #fopen: cannot open \"no such file.txt\" to read" },
        { "#fopen F \"x.txt\" wrote\n", "t.pov:1:18: expected read, write or append" },
        { "#read (F, A)\n", "t.pov:1:8: 'F' is not an open file" },
        { "#declare F = 1;\n#fclose F\n", "t.pov:2:9: 'F' is not a file identifier" },
    };
    size_t i;
    for (i = 0; i < sizeof cases / sizeof *cases; i++) {
        pov_scene ps;
        char err[512];
        check_case("%s", cases[i].src);
        if (!CHECK(load(cases[i].src, &ps, err, sizeof err) != 0)) { pov_scene_free(&ps); continue; }
        if (!CHECK(strstr(err, cases[i].err) == err)) check_note("got: %s", err);
    }
}

/* #read of a bad data file: the error is at the data file's line and column */
static void test_fileio_read_errors(void)
{
    char path[1000], err[1024];
    pov_scene ps;
    pov_options o = pov_options_default();
    const char *scene = "#version 3.7;\n#fopen F \"bad.txt\" read\n#read (F, A, B, C)\n";
    write_file(tmpdir, "bad.txt", "1, 2,\n  <3, 4 x\n");
    write_file(tmpdir, "bad.pov", scene);
    snprintf(path, sizeof path, "%s/bad.pov", tmpdir);
    if (!CHECK(pov_load(path, &o, &ps, err, sizeof err) != 0)) { pov_scene_free(&ps); return; }
    if (!CHECK(strstr(err, "/bad.txt:2:9: #read: expected ',' or '>' in this vector") != NULL)) check_note("got: %s", err);
    write_file(tmpdir, "bad.txt", "\"open\n");
    if (!CHECK(pov_load(path, &o, &ps, err, sizeof err) != 0)) { pov_scene_free(&ps); return; }
    if (!CHECK(strstr(err, "/bad.txt:1:1: #read: expected the closing '\"' of this string") != NULL)) check_note("got: %s", err);
}

/* The #debug output of a scene, rt's against POV-Ray's (name.pov in the scratch folder) */
static void debug_vs_povray(const char *name, const char *scene, const char *must)
{
    char file[200], path[1000], err[1024];
    pov_scene ps;
    pov_options o = pov_options_default();
    check_case("%s", name);
    snprintf(file, sizeof file, "%s.pov", name);
    write_file(tmpdir, file, scene);
    snprintf(path, sizeof path, "%s/%s", tmpdir, file);
    debug_text[0] = 0;
    o.debug = debug_collect;
    if (!CHECK(pov_load(path, &o, &ps, err, sizeof err) == 0)) { check_note("%s", err); return; }
    pov_scene_free(&ps);
    if (!CHECK(strstr(debug_text, must) != NULL)) check_note("rt's #debug output:\n%s", debug_text);
    debug_same_as_povray(file, name);
}

/* trace(): points and normals on spheres, boxes, planes, cylinders and triangles under
   transforms, misses (<0,0,0> and a normal of <0,0,0>), the normal argument left out, an
   object of an object, rays from the surface. To 5 decimals, a -0 made 0: the last bits and which zeros are
   negative are not compared. */
/* A #local whose value is a macro's last words ("Q;" inside the macro's #if): the
   identifier is the caller's, and directives go on after the macro's end */
static void test_macro_value_end(void)
{
    debug_vs_povray("macro_value",
        "#version 3.7;\n"
        "global_settings { assumed_gamma 1 }\n"
        "#macro F(A) #local Q = A * 3; #if (A > 0) Q; #else -1; #end #end\n"
        "#macro G(A)\n"
        "  #local V = F(A)\n"
        "  #if (V = 6) #local W = V + 1; #else #local W = 0; #end\n"
        "  #debug concat(str(V, 0, 0), \" \", str(W, 0, 0), \"\\n\")\n"
        "#end\n"
        "G(2)\n"
        "G(-2)\n"
        "#declare D = F(5)\n"
        "#declare E = D + 1;\n"
        "#debug concat(str(E, 0, 0), \"\\n\")\n",
        "6 7\n-1 0\n16\n");
}

/* inside(): at a grid of points in general position (each row of 13 points along z written
   as the number its bits make, a line for each x: POV-Ray breaks longer lines) for a sphere, a turned box, CSG (difference, an inverted
   intersection, a transformed merge, a clipped union with a plane), blobs (one turned and
   moved), a quartic and a prism; then on surfaces where the rule is the shape's own: a
   sphere's is outside, a box's inside, a disc is the half-space behind it, a polygon never
   inside, boxes' shared faces in CSG. Against POV-Ray's #debug output. */
static void test_inside(void)
{
    debug_vs_povray("inside",
        "#version 3.7;\n"
        "global_settings { assumed_gamma 1 }\n"
        "#declare O1 = sphere { <0.2,0.1,0>, 1.3 }\n"
        "#declare O2 = box { <-1,-0.5,-0.8>, <1.2,0.9,1> rotate <20,30,10> }\n"
        "#declare O3 = difference { box { -1.2, 1.2 } sphere { 0, 1.4 } }\n"
        "#declare O4 = intersection { sphere { 0, 1.5 } cylinder { -2*x, 2*x, 0.8 } inverse }\n"
        "#declare O5 = merge { torus { 1, 0.4 } cone { -y, 1, y, 0.2 } scale <1,1.5,0.8> rotate 40*z translate <0.2,0,0.1> }\n"
        "#declare O6 = blob { threshold 0.6 sphere { <-0.5,0,0>, 1, 1 } sphere { <0.6,0.2,0>, 0.9, 1.5 } cylinder { -y, y, 0.5, 2 } scale 1.2 }\n"
        "#declare O7 = union { plane { y, 0.3 } sphere { <0,-1,0>, 1 } clipped_by { box { -1.5, 1.5 } } }\n"
        "#declare O8 = object { O6 rotate <10,20,30> translate 0.1 }\n"
        "#declare O9 = quartic { <1,0,0,0,0,0,0,0,0,-1.2, 0,0,0,0,0,0,0,0,0,0, 0,0,0,0,0,1,0,0,0,0, 0,0,0,0,0> }\n"
        "#declare O10 = prism { linear_spline -1, 1, 5, <-1,-1>, <1,-1>, <0.5,1>, <-0.8,0.4>, <-1,-1> rotate 90*x }\n"
        "#macro G(O)\n"
        "  #for (X, -2, 2, 0.31) #for (Y, -2, 2, 0.29)\n"
        "    #local B = 0; #local K = 1;\n"
        "    #for (Z, -2, 2, 0.33) #local B = B + K * inside(O, <X, Y, Z>); #local K = K * 2; #end\n"
        "    #debug concat(str(B, 0, 0), \" \")\n"
        "  #end #debug \"\\n\" #end\n"
        "#end\n"
        "G(O1) G(O2) G(O3) G(O4) G(O5) G(O6) G(O7) G(O8) G(O9) G(O10)\n"
        "#declare S = sphere { 0, 1 }\n"
        "#declare Bx = box { -1, 1 }\n"
        "#declare D = disc { 0, y, 1 }\n"
        "#declare Pg = polygon { 4, <0,0>, <1,0>, <1,1>, <0,1> }\n"
        "#declare U = union { box { -1, 0 } box { 0, 1 } }\n"
        "#declare Df = difference { box { -1, 1 } box { 0, 2 } }\n"
        "#declare In = intersection { box { -1, 1 } box { 0, 2 } }\n"
        "#declare Sb = sphere { 0, 1 scale 2 translate x }\n"
        "#macro W(O, P) #debug str(inside(O, P), 0, 0) #end\n"
        "W(S, <1,0,0>) W(S, <0,0,-1>) W(S, <0.5,0.5,0.5>) W(Bx, <1,0,0>) W(Bx, <1,1,1>) W(Bx, <-1,0.5,0>)\n"
        "W(D, <0,0,0>) W(D, <5,-1,0>) W(D, <0,1,0>) W(Pg, <0.5,0.5,0>) W(Pg, <0.5,0.5,0.1>)\n"
        "W(U, <0,0,0>) W(U, <0.5,0.5,0.5>) W(Df, <0,0,0>) W(Df, <0.5,0.5,0.5>) W(Df, <-0.5,0,0>)\n"
        "W(In, <0,0,0>) W(In, <1,1,1>) W(Sb, <3,0,0>) W(Sb, <-1,0,0>) W(Sb, <2.9,0,0>)\n"
        "#debug \"\\n\"\n",
        "\n001111010001100111001\n");
}

static void test_trace(void)
{
    debug_vs_povray("trace",
        "#version 3.7;\n"
        "global_settings { assumed_gamma 1 }\n"
        "#declare Obj = union {\n"
        "  sphere { <0, 0, 0>, 1 scale <1, 2, 1> translate <0.5, 0, 0> }\n"
        "  box { <-3, -0.5, -0.5>, <-2, 0.5, 0.5> rotate 30*z }\n"
        "  plane { y, -3 }\n"
        "  cylinder { <3, -1, 0>, <3, 1, 0>, 0.5 }\n"
        "  triangle { <-1, 3, -1>, <1, 3, -1>, <0, 3, 1> }\n"
        "  rotate 10*y\n"
        "}\n"
        "#macro R(V) vstr(3, <floor(V.x * 1e5 + 0.5), floor(V.y * 1e5 + 0.5), floor(V.z * 1e5 + 0.5)> / 1e5 + 0, \",\", 0, 5) #end\n"
        "#macro T(O, D)\n"
        "  #local N = <9, 9, 9>;\n"
        "  #local P = trace(Obj, O, D, N);\n"
        "  #debug concat(R(P), \" \", R(N), \"\\n\")\n"
        "#end\n"
        "T(<0.5, 0, -5>, z)\n"
        "T(<0.7, 0.3, -5>, <0.1, 0.05, 1>)\n"
        "T(<-2.5, 0, -5>, z)\n"
        "T(<-2.5, 5, 0>, -y)\n"
        "T(<3.2, 5, 0.1>, -y)\n"
        "T(<3, 0, -5>, z)\n"
        "T(<0.1, 5, -0.2>, -y)\n"
        "T(<0, 5, 0>, y)\n"
        "T(<20, 5, 0>, -y)\n"
        "#declare Q = trace(Obj, <0, 0, -5>, z);\n"
        "#debug concat(R(Q), \"\\n\")\n"
        "#declare M = <1, 1, 1>;\n"
        "#declare Obj2 = object { Obj scale 2 }\n"
        "#declare Q = trace(Obj2, <0.3, 0.2, -9>, <0, 0.1, 1>, M);\n"
        "#debug concat(R(Q), \" \", R(M), \"\\n\")\n"
        /* from the surface, or nearer it than 1e-4: not that surface again */
        "#declare Sp = sphere { 0, 1 }\n"
        "#declare Q = trace(Sp, <1, 0, 0>, <1, 0.2, 0>, M);\n"
        "#debug concat(R(Q), \" \", R(M), \"\\n\")\n"
        "#declare Q = trace(Sp, <1, 0, 0>, <-1, 0.2, 0>, M);\n"
        "#debug concat(R(Q), \" \", R(M), \"\\n\")\n"
        "#declare Q = trace(Sp, <0.99995, 0, 0>, x, M);\n"
        "#debug concat(R(Q), \" \", R(M), \"\\n\")\n"
        "#declare Q = trace(Sp, <0.999, 0, 0>, x, M);\n"
        "#debug concat(R(Q), \" \", R(M), \"\\n\")\n",
        "0.00000,0.00000,0.00000 0.00000,0.00000,0.00000\n");
}

/* clock and the other animation keywords come from the options */
static void test_clock(void)
{
    pov_options o = pov_options_default();
    pov_scene ps;
    char err[512];
    const char *s = "#version 3.7;\ncamera { location <clock, frame_number + clock_on, clock_delta> }\n";
    CHECK_F("clock", 0);
    CHECK_F("frame_number + clock_on + initial_frame + final_frame + initial_clock + final_clock", 0);
    o.clock = 0.5; o.clock_on = 1; o.frame_number = 3; o.clock_delta = 0.25;
    if (!CHECK(pov_load_memory("c.pov", s, strlen(s), &o, &ps, err, sizeof err) == 0)) { check_note("%s", err); return; }
    CHECK(ps.camera.location.x == 0.5f && ps.camera.location.y == 4 && ps.camera.location.z == 0.25f);
    pov_scene_free(&ps);
}

/* ---- against POV-Ray ---- */
static void compare_with_povray(const char *name, const char *scene, int w, int h)
{
    char path[1000], args[200], err[1024];
    float *ref = NULL, *fb;
    int rw, rh;
    size_t n = (size_t)w * h;
    povray_diff diff;
    pov_scene ps;
    pov_options o = pov_options_default();
    rt_render_desc rd;
    rt_image_error ie;
    check_case("%s", name);
    write_file(tmpdir, "cmp.pov", scene);
    snprintf(args, sizeof args, "+Icmp.pov +Ocmp.exr +FE +W%d +H%d -A", w, h);
    if (!CHECK(povray_run(tmpdir, args) == 0)) { check_note("povray failed, see %s/povray.log", tmpdir); return; }
    snprintf(path, sizeof path, "%s/cmp.exr", tmpdir);
    if (!CHECK(rt_image_read_exr(path, &ref, &rw, &rh, &ie) == RT_IMAGE_OK && rw == w && rh == h)) return;
    snprintf(path, sizeof path, "%s/cmp.pov", tmpdir);
    o.image_width = w;
    o.image_height = h;
    if (!CHECK(pov_load(path, &o, &ps, err, sizeof err) == 0)) { check_note("%s", err); rt_image_free(ref); return; }
    fb = (float *)calloc(3 * n, sizeof(float));
    CHECK(rt_scene_commit(ps.scene) == RT_OK);
    memset(&rd, 0, sizeof rd);
    rd.width = w; rd.height = h; rd.camera = &ps.camera; rd.framebuffer = fb;
    CHECK(rt_render(ps.scene, &rd) == RT_OK);
    pov_to_linear(&ps, fb, n);
    diff = povray_compare(fb, ref, n);
    printf("  %-22s max |rt - POV-Ray| %.3g, %.2f %% of pixels within 1 half-float step\n",
           name, diff.max_abs, 100.0 * diff.within1 / n);
    /* in float (RT_FLOAT) a rare pixel may round across a shading boundary */
    if (!CHECK(diff.within1 >= 0.99 * n && (sizeof(rt_real) == sizeof(float) ? diff.within2 >= 0.995 * n : diff.within2 == n)))
        check_note("%lu of %lu within 1, %lu within 2", (unsigned long)diff.within1, (unsigned long)n,
                   (unsigned long)diff.within2);
    pov_scene_free(&ps);
    free(fb);
    rt_image_free(ref);
}

#define HEAD "#version 3.7;\nglobal_settings { assumed_gamma 1.0 }\n"
#define CAM "camera { location <0.13, 1.07, -5.3> look_at <0.05, 0.31, 0.17> right x * 4 / 3 angle 55 }\n"
#define LIGHT "light_source { <-4.1, 6.3, -5.7> rgb 1 }\n"

static void test_against_povray(void)
{
    if (!povray_needed()) return;
    compare_with_povray("colours", HEAD CAM LIGHT
        "#declare Q = color red 0.9 green 0.31 blue 0.2;\n"
        "background { rgbt <0.3, 0.5, 0.7, 0.37> }\n"
        "plane { y, -1.03 pigment { rgb <0.71, 0.73, 0.69> } }\n"
        "sphere { <-1.52, 0.03, 0.3>, 0.71 pigment { Q } }\n"
        "sphere { <0.07, 0.03, 0.3>, 0.71 pigment { rgbf <0.3, 0.9, 0.4, 0.63> } }\n"
        "sphere { <1.61, 0.03, 0.3>, 0.71 pigment { rgbt <0.3, 0.4, 0.9, 0.47> } }\n"
        "sphere { <-0.81, 1.4, 1.3>, 0.61 pigment { color 0.47 } }\n"
        "sphere { <0.83, 1.4, 1.3>, 0.61 pigment { rgbft <0.9, 0.8, 0.2, 0.21, 0.33> * 0.9 + 0.05 } }\n",
        32, 24);
    compare_with_povray("finishes", HEAD CAM LIGHT
        "light_source { <5.3, 3.1, -4.2> rgb <0.31, 0.27, 0.2> shadowless }\n"
        "background { rgb <0.3, 0.4, 0.5> }\n"
        "plane { y, -1.03 pigment { checker rgb 0.8, rgb 0.2 scale 0.77 translate 0.13 } }\n"
        "#declare P = pigment { rgb <0.85, 0.35, 0.15> }\n"
        "sphere { <-1.6, 0.1, 0.5>, 0.55 pigment { P } finish { ambient rgb <0.2, 0.1, 0.05> emission 0.1 diffuse albedo 0.7 brilliance 3 } }\n"
        "sphere { <-0.4, 0.1, 0.5>, 0.55 pigment { P } finish { phong albedo 0.8 phong_size 25 metallic } }\n"
        "sphere { < 0.8, 0.1, 0.5>, 0.55 pigment { P } finish { specular albedo 0.6 roughness 0.013 metallic 0.6 } }\n"
        "sphere { < 2.0, 0.1, 0.5>, 0.55 pigment { P } finish { diffuse 0.3 reflection 0.4 } }\n"
        "sphere { <-1.2, 1.3, 1.5>, 0.55 pigment { rgb 0.1 } finish { reflection { 0.7 fresnel } } interior { ior 1.7 } }\n"
        "sphere { < 0.0, 1.3, 1.5>, 0.55 pigment { rgb 0.1 } finish { reflection { 0.05, 0.9 falloff 3 exponent 0.6 metallic 0.4 } } }\n"
        "sphere { < 1.2, 1.3, 1.5>, 0.55 pigment { rgb <0.9, 0.7, 0.2> } finish { reflection 0.6 reflection_exponent 2 roughness 0 specular 0.2 } }\n"
        "sphere { < 2.4, 1.3, 1.5>, 0.55 pigment { rgbt <1, 0.9, 0.8, 0.8> } finish { reflection { 0.1, 0.9 fresnel on } conserve_energy ior 1.45 phong 1 } }\n",
        48, 36);
    /* no_image: casts a shadow and is seen in the mirror, not by the camera nor through the
       glass; no_reflection: seen, but not in the mirror; also handed down by a union and on
       the parts of a CSG */
    compare_with_povray("no_image, no_reflection", HEAD CAM LIGHT
        "background { rgb <0.3, 0.4, 0.5> }\n"
        "plane { y, -1.03 pigment { checker rgb 0.8, rgb 0.3 scale 0.9 } }\n"
        "plane { -z, -3.1 pigment { rgb 0.2 } finish { reflection 0.8 } }\n"
        "sphere { <-1.6, 0.1, 0.4>, 0.6 pigment { rgb <0.9, 0.3, 0.2> } no_image }\n"
        "sphere { <-0.3, 0.1, 0.4>, 0.6 pigment { rgb <0.2, 0.9, 0.3> } no_reflection }\n"
        "union { sphere { <1.0, 0.1, 0.4>, 0.5 } box { <1.6, -0.5, 0>, <2.4, 0.5, 0.8> } pigment { rgb <0.9, 0.8, 0.2> } no_image }\n"
        "difference { box { <-0.6, 1.1, 1>, <0.6, 2.1, 1.6> } sphere { <0, 1.6, 1>, 0.4 no_reflection } pigment { rgb <0.3, 0.5, 0.9> } }\n"
        "sphere { <1.5, 1.6, -1.2>, 0.45 pigment { rgbf <1, 1, 1, 0.9> } interior { ior 1.3 } }\n"
        "sphere { <1.6, 1.6, 0.5>, 0.4 pigment { rgb <0.9, 0.2, 0.9> } no_image }\n",
        48, 36);
    compare_with_povray("interiors and lights", HEAD CAM
        "global_settings { max_trace_level 9 adc_bailout 0.02 ambient_light rgb <0.8, 0.9, 1> }\n"
        "light_source { <-4.1, 6.3, -5.7> rgb <1, 0.9, 0.8> fade_distance 6.1 fade_power 2 }\n"
        "union { light_source { <0, 3, 0> rgb 0.4 } translate <2.1, 0.3, -2.2> }\n"
        "plane { y, -1.03 pigment { checker rgb <0.9, 0.9, 0.8>, rgb <0.2, 0.3, 0.4> } }\n"
        "sphere { <-1.1, 0.2, 0.3>, 0.9 pigment { rgbt <1, 1, 1, 0.9> } interior { ior 1.5 fade_distance 0.6 fade_power 1001 fade_colour <0.2, 0.6, 1> } }\n"
        "sphere { < 1.1, 0.2, 0.3>, 0.9 pigment { rgbf <0.9, 1, 0.9, 0.9> } interior { ior 1.33 fade_distance 1.1 fade_power 2 } no_shadow }\n",
        40, 30);
    compare_with_povray("objects and transforms", HEAD CAM LIGHT
        "#declare T = texture { pigment { checker rgb <1, 0.2, 0.1>, rgb <0.1, 0.2, 1> scale 0.31 } finish { phong 0.4 } }\n"
        "#declare U = union {\n"
        "  sphere { 0, 0.5 }\n"
        "  sphere { <0.71, 0.2, 0>, 0.3 pigment { rgb <0.2, 0.9, 0.3> } }\n"
        "  texture { T } translate <0.1, 0.2, 0.3> scale 1.3\n"
        "}\n"
        "object { U translate <-1.3, 0, 0> }\n"
        "object { U scale 0.8 translate <1.2, 0.1, -0.2> finish { reflection 0.3 } }\n"
        "plane { <0, 1, 0.1>, -1 pigment { checker rgb 0.9, rgb 0.3 scale <0.5, 1, 0.7> translate <0.1, 0, 0.2> } scale 1.1 translate 0.05 }\n"
        "plane { <0.1, 0.1, -1>, -4 pigment { rgb <0.5, 0.6, 0.7> } rotate <3, 10, 0> scale <1, 2, 1> }\n"
        "triangle { <-2, -1, 2>, <-0.5, 2, 2.5>, <0.3, -0.8, 1.9> pigment { rgb <0.9, 0.8, 0.3> } rotate <10, 20, 30> }\n"
        "smooth_triangle { <0.5, -1, 2>, <-1, 0, -1>, <2.1, -0.9, 2.3>, <1, 0.3, -1>, <1.4, 1.8, 2.2>, <0, 1, -1> pigment { rgb <0.3, 0.8, 0.9> } }\n"
        "sphere { 0, 0.3 pigment { rgb 1 } transform { rotate 30 * x translate <0.2, 1.7, 0.4> } matrix <1, 0, 0, 0, 1, 0, 0, 0, 1, 0.1, 0, 0> }\n"
        "#declare Tr = transform { translate <0.3, 0, 0> rotate 17 * z }\n"
        "sphere { <1.9, 1.2, 0.8>, 0.25 pigment { rgb <1, 0.5, 1> } transform Tr transform { Tr inverse } }\n",
        48, 36);
    compare_with_povray("meshes", HEAD CAM LIGHT
        "mesh { triangle { <-2, -1, 1>, <-1, -1, 1.2>, <-1.5, 0.5, 1.1> }\n"
        "       smooth_triangle { <-1, -1, 1.2>, <0.2, 0.1, -1>, <0, -1, 0.9>, <-0.3, 0.2, -1>, <-0.5, 0.7, 1>, <0, 0.5, -1> }\n"
        "       pigment { rgb <0.9, 0.6, 0.3> } rotate <0, 15, 0> }\n"
        "mesh2 { vertex_vectors { 5, <0, -1, 1>, <1, -1, 1.3>, <1.6, 0.2, 1>, <0.5, 0.9, 0.8>, <-0.2, 0.3, 0.9> }\n"
        "        normal_vectors { 5, <0, 0, -1>, <0.3, 0, -1>, <0.4, 0.3, -1>, <0, 0.4, -1>, <-0.3, 0.1, -1> }\n"
        "        face_indices { 3, <0, 1, 2>, <0, 2, 3>, <0, 3, 4> }\n"
        "        pigment { rgb <0.4, 0.9, 0.5> } finish { phong 0.7 } translate <0.2, 0, 0> }\n"
        "mesh2 { vertex_vectors { 4, <-2, 0.6, 1.5>, <-1, 0.5, 1.6>, <-1.2, 1.7, 1.4>, <-2.2, 1.5, 1.3> }\n"
        "        normal_vectors { 3, <0, 0, -1>, <0.5, 0, -1>, <0, 0.6, -1> }\n"
        "        face_indices { 2, <0, 1, 2>, <0, 2, 3> } normal_indices { 2, <0, 1, 2>, <0, 0, 0> }\n"
        "        pigment { rgb <0.5, 0.5, 1> } }\n",
        40, 30);
    compare_with_povray("declares and #if", HEAD
        "#include \"colors.inc\"\n"
        "#default { finish { ambient 0.25 diffuse 0.55 } }\n"
        "#declare R = 0.43 + sqrt(2) / 10;\n"
        "#local V = <0.21, 0.37, 0.11>;\n"
        "#declare F = finish { phong 0.6 phong_size 33 }\n"
        "#declare I = interior { ior 1.41 }\n"
        "#declare M = material { texture { pigment { rgbf <0.7, 0.9, 1, 0.7> } finish { F } } interior { I } }\n"
        "#declare S = sphere { V, R }\n"
        "camera { location <0.13, 1.07, -5.3> look_at <0.05, 0.31, 0.17> right x * image_width / image_height angle 55 }\n"
        LIGHT
        "#if (R > 0.5 & version >= 3.7)\n"
        "  object { S translate -1.2 * x pigment { ForestGreen } }\n"
        "#elseif (R > 0)\n"
        "  #error \"wrong branch\"\n"
        "#else\n"
        "  box { 0, 1 }\n"
        "#end\n"
        "#ifndef (Nothing) object { S material { M } } #end\n"
        "#ifdef (Nothing) #error \"defined?\" #end\n"
        "object { S translate 1.2 * x texture { pigment { Orange } finish { F } } }\n"
        "plane { y, -1.03 pigment { White * 0.8 } }\n",
        40, 30);
    compare_with_povray("legacy (no #version)",
        "camera { location <0.13, 1.07, -5.3> look_at <0.05, 0.31, 0.17> }\n" LIGHT
        "background { rgbt <0.2, 0.4, 0.6, 0.5> }\n"
        "plane { z, 3 pigment { rgbft <0.5, 0.5, 0.25, 0.6, 0.3> } finish { ambient 1 diffuse 0 } }\n"
        "sphere { 0, 0.8 pigment { rgbf <0.9, 0.5, 0.3, 0.5> } }\n",
        32, 24);
    compare_with_povray("assumed_gamma 2.2", "#version 3.7;\nglobal_settings { assumed_gamma 2.2 }\n" CAM LIGHT
        "background { rgb <0.2, 0.4, 0.6> }\n"
        "sphere { 0, 0.8 pigment { rgb <0.9, 0.5, 0.3> } finish { phong 0.5 } }\n",
        32, 24);
}

/* Every input of the fuzzing corpus (tests/fuzz/corpus, with the inputs that once crashed
   the reader) is read again; those that read are rendered small. Under the asan
   configuration this is the fuzzer's regression test. */
static void test_fuzz_corpus(void)
{
    DIR *d = opendir("tests/fuzz/corpus");
    struct dirent *e;
    int files = 0, read_ok = 0;
    if (!CHECK(d != NULL)) { printf("  tests/fuzz/corpus is missing (run from the repository root)\n"); return; }
    while ((e = readdir(d)) != NULL) {
        char path[1200], err[512];
        pov_scene ps;
        pov_options o = pov_options_default();
        if (e->d_name[0] == '.') continue;
        snprintf(path, sizeof path, "tests/fuzz/corpus/%s", e->d_name);
        o.max_primitives = 20000;
        o.no_file_writes = 1;
        files++;
        if (pov_load(path, &o, &ps, err, sizeof err) == 0) {
            float fb[4 * 3 * 3];
            rt_render_desc rd;
            memset(&rd, 0, sizeof rd);
            rd.width = 4; rd.height = 3; rd.camera = &ps.camera; rd.framebuffer = fb;
            if (ps.settings.max_trace_level > 4) {   /* as the fuzzer: deep ray trees are slow */
                ps.settings.max_trace_level = 4;
                rt_scene_set_settings(ps.scene, &ps.settings);
            }
            if (rt_scene_commit(ps.scene) == RT_OK) rt_render(ps.scene, &rd);
            pov_scene_free(&ps);
            read_ok++;
        } else if (!CHECK(err[0] != 0)) printf("  %s: an error without a message\n", path);
    }
    closedir(d);
    printf("  fuzzing corpus: %d files, %d of them scenes that read\n", files, read_ok);
    CHECK(files > 0);
}

/* ---- density_file: a 2 x 2 x 2 file of 16-bit voxels, read through the reader ---- */
static void test_density_file(void)
{
    static const unsigned short vox[8] = {0, 65535, 13107, 26214, 39321, 52428, 6553, 45874};
    char path[1200], err[1024];
    unsigned char b[6 + 16] = {0, 2, 0, 2, 0, 2};
    pov_options o = pov_options_default();
    pov_scene ps;
    double tol = 1e-6, mean = 0;   /* the colours are floats */
    FILE *f;
    int i;
    for (i = 0; i < 8; i++) { b[6 + 2 * i] = (unsigned char)(vox[i] >> 8); b[7 + 2 * i] = (unsigned char)vox[i]; mean += vox[i] / 65535.0 / 8; }
    snprintf(path, sizeof path, "%s/d.df3", tmpdir);
    if (!CHECK((f = fopen(path, "wb")) != NULL)) return;
    CHECK(fwrite(b, 1, sizeof b, f) == sizeof b);
    CHECK(fclose(f) == 0);
    write_file(tmpdir, "d.pov",
               "#declare P = pigment { density_file df3 \"d.df3\" }\n"
               "plane { y, 0 pigment { P } }\n"
               "plane { y, 1 pigment { P interpolate 1 } }\n"
               "plane { y, 2 pigment { P interpolate 2 } }\n"
               "plane { y, 3 pigment { P } }\n");
    snprintf(path, sizeof path, "%s/d.pov", tmpdir);
    if (!CHECK(pov_load(path, &o, &ps, err, sizeof err) == 0)) { check_note("%s", err); return; }
    {
        const rt_scene *s = ps.scene;
        const rt_pigment *near = &s->materials[s->objects[0].material].pigment;
        const rt_pigment *lin = &s->materials[s->objects[1].material].pigment;
        const rt_pigment *cub = &s->materials[s->objects[2].material].pigment;
        int x, y, z;
        for (z = 0; z < 2; z++)
            for (y = 0; y < 2; y++)
                for (x = 0; x < 2; x++) {
                    double v = vox[(z * 2 + y) * 2 + x] / 65535.0;
                    rt_vec3 p = rt_vec(0.25 + 0.5 * x, 0.25 + 0.5 * y, 0.25 + 0.5 * z), c = rt_vec(0.5 * x, 0.5 * y, 0.5 * z);
                    check_rgbft(rt_pigment_eval(near, p), v, v, v, 0, 0, tol, "nearest voxel");
                    check_rgbft(rt_pigment_eval(lin, c), v, v, v, 0, 0, tol, "trilinear at a voxel's corner");
                    check_rgbft(rt_pigment_eval(cub, c), v, v, v, 0, 0, 1e-6, "tricubic at a voxel's corner (its float steps)");
                }
        /* halfway between all eight: their mean */
        check_rgbft(rt_pigment_eval(lin, rt_vec(0.25, 0.25, 0.25)), mean, mean, mean, 0, 0, tol, "trilinear mean");
        check_rgbft(rt_pigment_eval(near, rt_vec(1, 0.5, 0.5)), 0, 0, 0, 0, 0, 0, "off the cube");
        check_rgbft(rt_pigment_eval(near, rt_vec(0.5, -0.01, 0.5)), 0, 0, 0, 0, 0, 0, "off the cube");
        /* the declared pigment keeps its own interpolation */
        check_rgbft(rt_pigment_eval(&s->materials[s->objects[3].material].pigment, rt_vec(0.25, 0.25, 0.25)),
                    0, 0, 0, 0, 0, tol, "declared pattern unchanged");
    }
    pov_scene_free(&ps);
}

int main(int argc, char **argv)
{
    const char *t = getenv("TMPDIR");
    check_init(argc, argv);
    snprintf(tmpdir, sizeof tmpdir, "%s/rt_test_pov_XXXXXX", t && *t ? t : "/tmp");
    if (!CHECK(mkdtemp(tmpdir) != NULL)) return check_summary("pov");
    RUN(test_expressions);
    RUN(test_colours);
    RUN(test_srgb);
    RUN(test_layered_textures);
    RUN(test_errors);
    RUN(test_warnings);
    RUN(test_deferred);
    RUN(test_default_keyword);
    RUN(test_beyond_whitted);
    RUN(test_shapes);
    RUN(test_scene_contents);
    RUN(test_patterns);
    RUN(test_density_file);
    RUN(test_normals);
    RUN(test_camera);
    RUN(test_camera_identifiers);
    RUN(test_includes);
    RUN(test_colors_inc);
    RUN(test_limits);
    RUN(test_fuzz_corpus);
    RUN(test_against_povray);
    RUN(test_language_vs_povray);
    RUN(test_extent_vs_povray);
    RUN(test_extent_errors);
    RUN(test_fileio);
    RUN(test_fileio_errors);
    RUN(test_fileio_read_errors);
    RUN(test_trace);
    RUN(test_inside);
    RUN(test_macro_value_end);
    RUN(test_clock);
    {
        char cmd[800];
        snprintf(cmd, sizeof cmd, "rm -rf '%s'", tmpdir);
        CHECK(system(cmd) == 0);
    }
    return check_summary("pov");
}
