/* Light types, area lights and fog, read by build/rt and compared with fresh POV-Ray renders
   pixel by pixel: spotlight, cylinder, parallel, fade, the shadowless/spotlight order, a light
   on a surface, media_attenuation through fog, area
   lights (square, uneven sizes, adaptive levels, circular, orient, area_illumination, a
   parallel one), looks_like, constant, filtered and ground fog; and the reader's errors.

   Most scenes are an orthographic top view of a white diffuse plane, so a pixel is the light
   that reaches it. POV-Ray writes half floats, rt 32-bit floats rounded to half here. The
   bar: at least 99.9 % of the pixels within one half-float step and all within two. Jitter
   is random in POV-Ray and rt's own sequence in rt: jittered lights are checked against
   rt's unjittered image, near it but not equal. build/rt must exist; RT_BIN names another. */
#define _POSIX_C_SOURCE 200809L
#include "rt.h"
#include "rt_image.h"
#include "check.h"
#include "povray.h"
#include "rt_run.h"

#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <unistd.h>

#define W 48
#define H 48

static const char top[] =
    "#version 3.7;\n"
    "global_settings { assumed_gamma 1 }\n"
    "camera { orthographic location <0,10,0> direction <0,-1,0> up <0,0,14> right <14,0,0> }\n"
    "background { rgb 0 }\n"
    "plane { y, 0 pigment { rgb 1 } finish { ambient 0 diffuse 1 } }\n";
static const char occluder[] = "sphere { <0,2,0>, 1.3 pigment { rgb 1 } }\n";

static const char fogview[] =
    "#version 3.7;\n"
    "global_settings { assumed_gamma 1 }\n"
    "camera { location <0,1.5,0> direction z right 1.5*x up y }\n"
    "background { rgb <0.1,0.2,0.4> }\n"
    "plane { y, 0 pigment { rgb <.2,.6,.3> } finish { ambient 1 diffuse 0 } }\n"
    "sphere { <1,1,6>, 1 pigment { rgb <1,.4,.2> } finish { ambient 1 diffuse 0 } }\n";

/* Renders `scene` with POV-Ray and with rt and compares them: 99.9 % within one step. */
static void compare(const char *label, const char *scene)
{
    char cmd[3000];
    float *a, *b;
    int aw, ah, bw, bh;
    size_t n = (size_t)W * H;
    povray_diff d;
    check_case("%s", label);
    write_file("l.pov", scene);
    snprintf(cmd, sizeof cmd, "+Il.pov +Opov.exr +FE +W%d +H%d -A", W, H);
    if (!CHECK(povray_run(tmpdir, cmd) == 0)) { check_note("povray failed, see %s/povray.log", tmpdir); return; }
    snprintf(cmd, sizeof cmd, "+Il.pov +Ort.exr +FE +W%d +H%d -D -V -GA -A", W, H);
    if (!CHECK_INT(rt(cmd), 0)) { check_note("rt: %s", out_text); return; }
    a = read_image("rt.exr", &aw, &ah);
    b = read_image("pov.exr", &bw, &bh);
    if (CHECK(a && b && aw == W && ah == H && bw == W && bh == H)) {
        d = povray_compare(a, b, n);
        printf("  %-28s max |rt - POV-Ray| %.3g, %6.2f %% within 1 half step\n", label, d.max_abs,
               100.0 * d.within1 / n);
        if (!CHECK(d.within2 == n && d.within1 * 1000 >= 999 * n))
            check_note("%lu of %lu pixels within 1 step, %lu within 2", (unsigned long)d.within1,
                       (unsigned long)n, (unsigned long)d.within2);
    }
    rt_image_free(a);
    rt_image_free(b);
}

static void light_case(const char *label, const char *light, int occluded)
{
    char scene[4000];
    snprintf(scene, sizeof scene, "%s%s%s\n", top, occluded ? occluder : "", light);
    compare(label, scene);
}

static void test_light_types(void)
{
    light_case("spot_default", "light_source { <0,6,0>, rgb 1 spotlight point_at <0,0,0> }", 0);
    light_case("spot_custom", "light_source { <2,6,1>, rgb <1,.7,.4> spotlight point_at <-1,0,0.5> "
                              "radius 15 falloff 35 tightness 10 }", 1);
    light_case("spot_hard_edge", "light_source { <0,6,0>, rgb 1 spotlight point_at <0,0,0> radius 25 falloff 10 }", 0);
    light_case("spot_fade", "light_source { <0,6,0>, rgb 1 spotlight point_at <1,0,0> radius 20 falloff 40 "
                            "fade_distance 4 fade_power 2 }", 1);
    light_case("spot_translated", "light_source { <0,6,0>, rgb 1 translate <2,0,0> spotlight point_at <0,0,0> radius 20 }", 0);
    light_case("cyl_default", "light_source { <0,6,0>, rgb 1 cylinder point_at <0,0,0> }", 0);
    light_case("cyl_custom", "light_source { <-1,6,0.5>, rgb <.4,.8,1> cylinder point_at <1,0,0> "
                             "radius 1.5 falloff 4 tightness 2 }", 1);
    light_case("parallel", "light_source { <3,6,2>, rgb 1 parallel point_at <0,0,0> fade_distance 3 fade_power 2 }", 1);
    light_case("spot_then_shadowless", "light_source { <0,6,0>, rgb 1 spotlight point_at <0,0,0> shadowless }", 1);
    light_case("shadowless_then_spot", "light_source { <0,6,0>, rgb 1 shadowless spotlight point_at <0,0,0> radius 40 }", 1);
    light_case("parallel_spot", "light_source { <1,6,0>, rgb 1 spotlight parallel point_at <0,0,0> }", 1);
    /* a light on a surface: POV-Ray leaves out what is within 1e-3 of the light, so the
       cap or face it lies on casts no shadow (rounding made it speckle) */
    light_case("light_on_cap", "cylinder { <0,1,0>, <0,1,4>, 1 pigment { rgbf <0,0,1,1> } }\n"
                               "light_source { <0,0.5,0>, rgb 1 }", 0);
    light_case("light_on_face", "box { <-1,0,0>, <1,1,4> pigment { rgbf <1,0,0,1> } }\n"
                                "light_source { <0.3,0.5,0>, rgb 1 }", 0);
    /* media_attenuation: the fog dims the light on the way to it, but not inside a solid
       object (a transparent sphere between, hollow and not) */
    light_case("media_attenuation", "fog { color rgb <0.2,0.3,0.4> distance 30 }\n"
               "light_source { <1,6,0>, rgb 3 media_attenuation on }", 0);
    light_case("media_attenuation_hollow", "fog { color rgb <0.2,0.3,0.4> distance 30 }\n"
               "sphere { <0,2,0>, 1.3 pigment { rgbt <1,1,1,0.7> } finish { ambient 0 diffuse 0 } hollow }\n"
               "light_source { <0,6,0>, rgb 3 media_attenuation on }", 0);
    light_case("media_attenuation_solid", "fog { color rgb <0.2,0.3,0.4> distance 30 }\n"
               "sphere { <0,2,0>, 1.3 pigment { rgbt <1,1,1,0.7> } finish { ambient 0 diffuse 0 } }\n"
               "light_source { <0,6,0>, rgb 3 media_attenuation on }", 0);
    /* a light of negative colour takes light away, where it is not shadowed: an opaque
       occluder keeps it off, a transparent one lets its filtered share through */
    light_case("negative_spot", "light_source { <1,6,0>, rgb 1 }\n"
                                "light_source { <0,6,0>, rgb <-0.6,-0.4,-0.7> spotlight point_at <0,0,0> radius 15 falloff 30 }", 1);
    light_case("negative_through_filter", "light_source { <0,6,1>, rgb 1.2 }\n"
               "sphere { <0.5,2.5,0>, 1 pigment { rgbf <1,0.6,0.3,0.7> } finish { ambient 0 diffuse 0 } }\n"
               "light_source { <0,6,0>, rgb -0.5 }", 0);
    light_case("looks_like", "light_source { <2,3,0>, rgb 1 looks_like { sphere { 0, 0.5 pigment { rgb 1 } "
                             "finish { ambient 1 } } } }", 0);
}

static void test_area_lights(void)
{
    light_case("area_5x5", "light_source { <0,6,0>, rgb 1 area_light <4,0,0>, <0,0,4>, 5, 5 }", 1);
    light_case("area_3x3", "light_source { <0.5,5,0>, rgb 1 area_light <3,0,0>, <0,0,3>, 3, 3 }", 1);
    light_case("area_4x2_skew", "light_source { <0,6,0>, rgb 1 area_light <5,0,1>, <0,0,3>, 4, 2 }", 1);
    light_case("area_6x3", "light_source { <0,6,0>, rgb 1 area_light <4,0,0>, <0,0,4>, 6, 3 }", 1);
    light_case("area_9x9_adaptive0", "light_source { <0,6,0>, rgb 1 area_light <4,0,0>, <0,0,4>, 9, 9 adaptive 0 }", 1);
    light_case("area_9x9_adaptive1", "light_source { <0,6,0>, rgb 1 area_light <4,0,0>, <0,0,4>, 9, 9 adaptive 1 }", 1);
    light_case("area_circular", "light_source { <0,6,0>, rgb 1 area_light <4,0,0>, <0,0,4>, 5, 5 circular }", 1);
    light_case("area_orient", "light_source { <2,4,1>, rgb 1 area_light <3,0,0>, <0,0,3>, 5, 5 circular orient }", 1);
    light_case("area_spot", "light_source { <0,6,0>, rgb 1 spotlight point_at <0,0,0> radius 25 falloff 40 "
                            "area_light <4,0,0>, <0,0,4>, 4, 4 }", 1);
    light_case("area_illumination", "light_source { <0,3,0>, rgb 1 area_light <6,0,0>, <0,0,6>, 3, 3 "
                                    "area_illumination fade_distance 3 fade_power 2 }", 1);
    light_case("area_parallel", "light_source { <1,6,0>, rgb 1 parallel point_at <0,0,0> "
                                "area_light <3,0,0>, <0,0,3>, 4, 4 }", 1);
    light_case("area_in_union", "union { light_source { <0,6,0>, rgb 1 area_light <4,0,0>, <0,0,2>, 4, 4 } "
                                "rotate y*30 translate <1,0,0> }", 1);
}

/* Jitter is random in POV-Ray: rt's jittered image must be near its unjittered one (a soft
   shadow moved a little), differ from it, and be the same from run to run. */
static void test_area_jitter(void)
{
    char scene[4000], cmd[200];
    float *a, *b, *c;
    int w, h;
    size_t i, n = (size_t)W * H, moved = 0;
    double sum = 0;
    snprintf(scene, sizeof scene, "%s%slight_source { <0,6,0>, rgb 1 area_light <4,0,0>, <0,0,4>, 8, 8 }\n", top, occluder);
    write_file("j0.pov", scene);
    snprintf(scene, sizeof scene, "%s%slight_source { <0,6,0>, rgb 1 area_light <4,0,0>, <0,0,4>, 8, 8 jitter }\n", top, occluder);
    write_file("j1.pov", scene);
    snprintf(cmd, sizeof cmd, "+Ij0.pov +Oj0.exr +FE +W%d +H%d -GA", W, H);
    if (!CHECK_INT(rt(cmd), 0)) return;
    snprintf(cmd, sizeof cmd, "+Ij1.pov +Oj1.exr +FE +W%d +H%d -GA", W, H);
    if (!CHECK_INT(rt(cmd), 0)) return;
    snprintf(cmd, sizeof cmd, "+Ij1.pov +Oj2.exr +FE +W%d +H%d -GA +WT1", W, H);
    if (!CHECK_INT(rt(cmd), 0)) return;
    a = read_image("j0.exr", &w, &h);
    b = read_image("j1.exr", &w, &h);
    c = read_image("j2.exr", &w, &h);
    if (CHECK(a && b && c)) {
        for (i = 0; i < 3 * n; i++) {
            double d = fabs((double)a[i] - b[i]);
            sum += d;
            if (d > 1e-4) moved++;
        }
        CHECK(memcmp(b, c, 3 * n * sizeof *b) == 0);
        CHECK(moved > 0);
        if (!CHECK(sum / (3 * n) < 0.01)) check_note("mean |jitter - grid| %g", sum / (3 * n));
    }
    rt_image_free(a);
    rt_image_free(b);
    rt_image_free(c);
}

static void fog_case(const char *label, const char *fog)
{
    char scene[4000];
    snprintf(scene, sizeof scene, "%s%s\n", fogview, fog);
    compare(label, scene);
}

static void test_fog(void)
{
    fog_case("fog_const", "fog { distance 8 rgb <.7,.7,.8> }");
    fog_case("fog_const_ft", "fog { distance 5 rgbft <.9,.5,.4,.5,.2> }");
    fog_case("fog_two", "fog { distance 8 rgb <.7,.7,.8> } fog { distance 20 rgb <.5,.1,.1> }");
    fog_case("fog_ground", "fog { fog_type 2 distance 3 rgb <.8,.8,.9> fog_offset 0.5 fog_alt 0.4 }");
    fog_case("fog_ground_tilt", "fog { fog_type 2 distance 2 rgbft <.8,.7,.9,.3,.1> fog_offset 1 fog_alt 0.7 "
                                "up <.2,1,.1> rotate x*5 }");
    /* turbulence thins the fog where the segment's middle is turbulent, and less so far away */
    fog_case("fog_turb", "fog { distance 6 rgb <.7,.7,.8> turbulence <.8,.5,.3> }");
    fog_case("fog_turb_depth", "fog { distance 4 rgb <.7,.7,.8> turbulence 1.5 turb_depth 0.9 "
                               "octaves 3 omega 0.6 lambda 2.5 }");
    fog_case("fog_turb_ground", "fog { fog_type 2 distance 3 rgb <.8,.8,.9> fog_offset 0.5 fog_alt 0.4 "
                                "turbulence <1,2,1> turb_depth 0.7 }");
    fog_case("fog_turb_gen1", "global_settings { noise_generator 1 } "
                              "fog { distance 5 rgb <.7,.7,.8> turbulence 1.2 }");
    fog_case("fog_turb_gen3", "global_settings { noise_generator 3 } "
                              "fog { distance 5 rgb <.7,.7,.8> turbulence 1.2 }");
    fog_case("fog_mirror", "sphere { <-1.5,1,5>, 1 pigment { rgb 0 } finish { ambient 0 diffuse 0 reflection 1 } } "
                           "fog { distance 6 rgb <.6,.6,.7> }");
}

/* The rainbow's band over the sky, the plane and the sphere (which are in range of its
   distance), seen directly, through a transparent and a refracting sphere, and in a mirror. */
static void rainbow_case(const char *label, const char *rainbow)
{
    char scene[4000];
    snprintf(scene, sizeof scene, "%s%s\n", fogview, rainbow);
    compare(label, scene);
}

#define RB_MAP "color_map { [0 rgbft <1,.2,.9,.6,.1>] [.3 rgbft <.2,.3,1,.8,0>] [.6 rgbft <.2,1,.3,.2,.3>] " \
               "[1 rgbft <1,.3,.2,1,0>] }"

static void test_rainbow(void)
{
    rainbow_case("rainbow_sky", "rainbow { angle 12 width 10 direction <.1,-.05,1> " RB_MAP " }");
    rainbow_case("rainbow_near", "rainbow { angle 10 width 14 direction <.1,-.05,1> distance 12 " RB_MAP " }");
    rainbow_case("rainbow_arc", "rainbow { angle 11 width 12 direction <-.1,.1,1> up <.3,1,.2> arc_angle 220 "
                                "falloff_angle 60 distance 40 " RB_MAP " }");
    rainbow_case("rainbow_two", "rainbow { angle 9 width 10 direction z distance 30 " RB_MAP " } "
                                "rainbow { angle 13 width 8 direction <.05,-.05,1> arc_angle 180 " RB_MAP " }");
    rainbow_case("rainbow_fog", "fog { distance 25 rgbft <.6,.6,.7,.3,.2> } "
                                "rainbow { angle 12 width 10 direction <.1,-.05,1> distance 20 " RB_MAP " }");
    rainbow_case("rainbow_glass", "sphere { <-1.2,1,4>, 1 pigment { rgbt <1,1,1,.9> } interior { ior 1.3 } } "
                                  "sphere { <1.6,1.5,4>, .8 pigment { rgb 0 } finish { ambient 0 diffuse 0 reflection 1 } } "
                                  "rainbow { angle 12 width 16 direction <-.1,-.1,1> distance 50 " RB_MAP " }");
}

/* The light reaches the floor only through the (unseen) object; other shadows stay. */
static void projected_case(const char *label, const char *light, const char *more)
{
    char scene[4000];
    snprintf(scene, sizeof scene,
             "#version 3.7;\nglobal_settings { assumed_gamma 1.0 }\n"
             "camera { location <0,6,-2> look_at 0 angle 80 }\n"
             "plane { y, 0 pigment { rgb 1 } finish { ambient 0.1 diffuse 0.8 } }\n"
             "#declare O = union { sphere { <0,2,0>, 0.5 } torus { .6, .1 translate <.8,2.2,.3> } "
             "pigment { rgbt <1,0,0,0.8> } };\n%s\n"
             "light_source { <0.3,4,-0.2> rgb 1 %s projected_through { O } }\n", more, light);
    compare(label, scene);
}

static void test_projected_through(void)
{
    projected_case("projected", "", "");
    projected_case("projected_shadowless", "shadowless", "");
    projected_case("projected_area", "area_light x*1.5, z*1.5, 3, 3", "");
    projected_case("projected_occluded", "", "box { <-2,3,-0.2>, <-0.1,3.1,0.2> pigment { rgb 1 } }");
    /* only what lies between the point and the projector's first hit shades it: a copy of the
       projector in the scene (clear or opaque, lit where that light meets another part of the
       projector on its way) and a slab above the projector cast no shadow, a box below does */
    projected_case("projected_copy", "", "object { O }");
    projected_case("projected_copy_opaque", "", "object { O pigment { rgb <1,.6,.2> } }");
    projected_case("projected_area_copy", "area_light x*1.5, z*1.5, 3, 3", "object { O pigment { rgb <1,.6,.2> } }");
    projected_case("projected_beyond", "", "box { <-.6,2.65,-.5>, <1.6,2.75,1.1> pigment { rgb 1 } }");
    projected_case("projected_before", "", "box { <-.4,1,-.3>, <1.2,1.1,.1> pigment { rgb 1 } }");
}

/* light_group: its lights light only its objects (the scene's lights too with global_lights
   on), and every object casts shadows from every light: an outside sphere shades the group's
   sphere from the group's light, the group's sphere shades the outside floor from the
   scene's light. */
static const char group_scene[] =
    "#version 3.7;\n"
    "global_settings { assumed_gamma 1 }\n"
    "camera { location <0, 3, -6> look_at <0, 0.5, 0> angle 50 }\n"
    "light_source { <-6, 8, -3> rgb <0.6, 0.6, 1> }\n"
    "plane { y, 0 pigment { rgb 1 } }\n"
    "sphere { <1.2, 2.3, 0>, 0.3 pigment { rgb <1, 1, 0> } }\n"
    "#declare G = light_group {\n"
    "  light_source { <4, 6, 0> rgb <1, 0.5, 0.3> }\n"
    "  sphere { <0, 0.7, 0>, 0.7 pigment { rgb 1 } }\n"
    "  difference { box { <-2.5, 0, -1>, <-1.5, 0.02, 1> } sphere { <-1.5, 0, 1>, 0.3 } pigment { rgb 1 } }\n"
    "  %s\n"
    "}\n"
    "%s\n";

static void group_case(const char *label, const char *inside, const char *after)
{
    char scene[4000];
    snprintf(scene, sizeof scene, group_scene, inside, after);
    compare(label, scene);
}

static void test_light_groups(void)
{
    group_case("light_group", "", "object { G }");
    group_case("light_group global_lights", "global_lights on", "object { G }");
    group_case("light_group global_lights off", "global_lights off", "object { G }");
    /* two groups from one declaration, moved: each lit by its own lights; an area light and
       a spot light in groups */
    group_case("light_group twice, moved", "global_lights", "object { G translate <-1, 0, 1.5> } object { G rotate y * 40 }");
    group_case("light_group area, spot",
               "light_source { <-3, 4, -2> rgb <0.3, 1, 0.3> spotlight point_at <-2, 0, 0> radius 20 falloff 30 }",
               "light_group { light_source { <0, 5, -3> rgb 0.8 area_light x, z, 3, 3 } "
               "torus { 0.8, 0.2 translate <2, 0.2, -1.5> pigment { rgb <1, 0.6, 1> } } } object { G }");
}

static void check_error(const char *scene, const char *message)
{
    write_file("e.pov", scene);
    CHECK_INT(rt("+Ie.pov +Oe.png +W8 +H8 -GA"), 1);
    if (!CHECK(strstr(out_text, message) != NULL)) check_note("stderr: %s    expected: %s", out_text, message);
}

static void test_errors(void)
{
    check_error("light_source { 0, 1 radius 5 }", "e.pov:1:21: 'radius' needs spotlight or cylinder before it");
    check_error("light_source { 0, 1 point_at y }", "e.pov:1:21: 'point_at' needs spotlight, cylinder or parallel");
    check_error("light_source { 0, 1 area_light x, z, 0, 3 }", "e.pov:1:21: area_light sizes must be 1 to 1024");
    check_error("fog { distance 3 turbulence 0.3 fog_alt }", "e.pov:1:41: expected a numeric expression, found '}'");
    check_error("fog { fog_type 2 distance 3 }", "e.pov:1:1: a ground fog (fog_type 2) needs a fog_alt other than 0");
    check_error("fog { fog_type 3 distance 3 }", "e.pov:1:7: fog_type must be 1 or 2");
    check_error("light_source { 0, 1 projected_through { 7 } }",
                "e.pov:1:41: expected an object or an object identifier in projected_through");
    check_error("rainbow { angle 40 width 5 arc_angle 90 falloff_angle 120 color_map { [0 rgb 1] } }",
                "e.pov:1:1: the rainbow's arc_angle (90) is smaller than its falloff_angle (120)");
    check_error("rainbow { angle 40 width 5 direction y color_map { [0 rgb 1] } }",
                "e.pov:1:1: the rainbow's up and direction lie on one line");
    check_error("rainbow { angle 40 width -5 }", "e.pov:1:26: a rainbow's width cannot be negative (have -5)");
    check_error("rainbow { angle 40 width 5 pigment { rgb 1 } }",
                "e.pov:1:28: expected direction, angle, width, distance, jitter, up, arc_angle, falloff_angle, color_map or '}'");
    check_error("light_group { sphere { 0, 1 } global_lights on pigment { rgb 1 } Foo }",
                "e.pov:1:66: expected an object, a light, global_lights, an object modifier or '}' in the light_group, found undeclared identifier 'Foo'");
    check_error("light_group { sphere { 0, 1 }\n light_group { sphere { 0, 1 } } }",
                "e.pov:2:2: a light_group inside a light_group is not supported by rt");
}

int main(int argc, char **argv)
{
    check_init(argc, argv);
    if (!rt_run_begin("lights")) return check_summary("lights");
    RUN(test_errors);
    RUN(test_area_jitter);
    if (!COMPARE_HERE) {
        printf("the comparisons with POV-Ray run in the gcc configuration only\n");
    } else if (povray_needed()) {
        RUN(test_light_types);
        RUN(test_area_lights);
        RUN(test_fog);
        RUN(test_rainbow);
        RUN(test_projected_through);
        RUN(test_light_groups);
    }
    rt_run_end();
    return check_summary("lights");
}
