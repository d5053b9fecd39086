/* rt against fresh POV-Ray 3.7 renders: each scene is written as a .pov file and rendered by
   the installed povray into a temporary directory, and the same scene is built through rt's
   API and rendered at the same size. POV-Ray is required: without it the test fails and says
   how to install it.

   POV-Ray's EXR output is half float, so rt's floats are rounded to half (nearest even)
   and the two are compared in half-float steps (ulps). The bar, per scene: at least 99 % of
   the pixels within 1 step in all three channels and at least 99.5 % within 2. Exact
   agreement cannot be asked for because both renderers round (rt's colours are floats, and
   a value on a rounding boundary may go either way: 1 step); and a pixel whose centre ray
   passes within rounding distance of a silhouette, shadow or checker edge can fall on the
   other side of it in the other renderer, which a few edge pixels (1 pixel is 0.13 % of
   32x24) are allowed to do. The single-pixel scenes (1x1, one ray each, no edges) must
   agree within 1 step in every channel. */
#define _POSIX_C_SOURCE 200809L
#include "rt.h"
#include "rt_image.h"
#include "check.h"
#include "povray.h"

#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <unistd.h>

#define W 32
#define H 24

static char tmpdir[512];

static void path_in_tmp(char *out, size_t n, const char *name)
{
    snprintf(out, n, "%s/%s", tmpdir, name);
}

/* Renders pov_body (after the common header) at w x h; returns the image or NULL. */
static float *povray_render(const char *name, const char *pov_body, int w, int h)
{
    char pov[600], exr[600], log[600], cmd[1400], args[200];
    FILE *f;
    float *img = NULL;
    int iw = 0, ih = 0, rc;
    rt_image_error err;
    path_in_tmp(pov, sizeof pov, "scene.pov");
    path_in_tmp(exr, sizeof exr, "scene.exr");
    path_in_tmp(log, sizeof log, "povray.log");
    f = fopen(pov, "w");
    if (!CHECK(f != NULL)) return NULL;
    fprintf(f, "#version 3.7;\nglobal_settings { assumed_gamma 1.0 }\n%s", pov_body);
    fclose(f);
    snprintf(args, sizeof args, "+Iscene.pov +Oscene.exr +FE +W%d +H%d -A", w, h);
    rc = povray_run(tmpdir, args);
    if (rc != 0) {
        printf("FAIL %s: povray failed (status %d); its log is below\n", name, rc);
        snprintf(cmd, sizeof cmd, "cat '%s'", log);
        if (system(cmd) != 0) printf("(no log)\n");
        CHECK_INT(rc, 0);
    } else if (!CHECK_INT(rt_image_read_exr(exr, &img, &iw, &ih, &err), RT_IMAGE_OK)) {
        printf("  %s\n", err.message);
        img = NULL;
    } else if (!CHECK(iw == w && ih == h)) {
        rt_image_free(img);
        img = NULL;
    }
    remove(pov);
    remove(exr);
    remove(log);
    return img;
}

/* ---- rt ---- */

static rt_camera_desc camera(rt_vec3 loc, rt_vec3 look_at, int w, int h)
{
    rt_camera_desc cd;
    memset(&cd, 0, sizeof cd);
    cd.location = loc;
    cd.look_at = look_at;
    cd.has_look_at = 1;
    cd.right = rt_vec((rt_real)((double)w / h), 0, 0);
    cd.up = rt_vec(0, 1, 0);
    return cd;
}

static rt_material mat(float r, float g, float b)
{
    rt_material m = rt_material_default();
    m.pigment.color[0] = rt_rgbft_rgb(r, g, b);
    return m;
}

static int add(rt_scene *s, const rt_material *m)
{
    int id = -1;
    CHECK_INT(rt_scene_add_material(s, m, &id), RT_OK);
    return id;
}

static void light(rt_scene *s, rt_vec3 p, float r, float g, float b, float fade_distance, float fade_power)
{
    rt_light l = rt_light_default();
    l.position = p;
    l.color = rt_rgb(r, g, b);
    l.fade_distance = fade_distance;
    l.fade_power = fade_power;
    CHECK_INT(rt_scene_add_light(s, &l, NULL), RT_OK);
}

static void background(rt_scene *s, float r, float g, float b)
{
    rt_settings st = rt_settings_default();
    st.background = rt_rgb(r, g, b);
    CHECK_INT(rt_scene_set_settings(s, &st), RT_OK);
}

static float *rt_render_scene(rt_scene *s, rt_camera_desc cd, int w, int h)
{
    rt_camera cam;
    rt_render_desc rd;
    float *fb = (float *)malloc(sizeof(float) * 3 * (size_t)w * (size_t)h);
    CHECK_INT(rt_scene_commit(s), RT_OK);
    CHECK_INT(rt_camera_init(&cam, &cd), RT_OK);
    memset(&rd, 0, sizeof rd);
    rd.width = w;
    rd.height = h;
    rd.camera = &cam;
    rd.framebuffer = fb;
    CHECK_INT(rt_render(s, &rd), RT_OK);
    rt_scene_destroy(s);
    return fb;
}

/* ---- the scenes: each .pov text next to the same scene through rt's API ---- */

static const char diffuse_pov[] =
    "camera { location <0,1.5,-5> look_at <0,0.5,0> right x*32/24 up y }\n"
    "background { rgb <0.1,0.1,0.2> }\n"
    "light_source { <5,8,-6> rgb 1 }\n"
    "sphere { <0,0.6,0>, 1 pigment { rgb <0.8,0.5,0.3> } finish { ambient 0.1 diffuse 0.7 } }\n"
    "plane { y, -0.5 pigment { rgb <0.4,0.6,0.8> } finish { ambient 0.2 diffuse 0.6 } }\n";

static float *diffuse_rt(void)
{
    rt_scene *s = NULL;
    rt_material m;
    CHECK_INT(rt_scene_create(&s, NULL), RT_OK);
    background(s, 0.1f, 0.1f, 0.2f);
    light(s, rt_vec(5, 8, -6), 1, 1, 1, 0, 0);
    m = mat(0.8f, 0.5f, 0.3f);
    m.finish.ambient = rt_rgb(0.1f, 0.1f, 0.1f);
    m.finish.diffuse = 0.7f;
    CHECK_INT(rt_scene_add_sphere(s, rt_vec(0, (rt_real)0.6, 0), 1, add(s, &m), 0, NULL), RT_OK);
    m = mat(0.4f, 0.6f, 0.8f);
    m.finish.ambient = rt_rgb(0.2f, 0.2f, 0.2f);
    m.finish.diffuse = 0.6f;
    CHECK_INT(rt_scene_add_plane(s, rt_vec(0, 1, 0), (rt_real)-0.5, add(s, &m), 0, NULL), RT_OK);
    return rt_render_scene(s, camera(rt_vec(0, (rt_real)1.5, -5), rt_vec(0, (rt_real)0.5, 0), W, H), W, H);
}

static const char phong_pov[] =
    "camera { location <0,0.5,-4> look_at <0,0,0> right x*32/24 up y }\n"
    "light_source { <-6,6,-8> rgb <1,0.9,0.8> }\n"
    "light_source { <8,2,-3> rgb <0.3,0.3,0.5> }\n"
    "sphere { 0, 1 pigment { rgb <0.2,0.4,0.9> }\n"
    "  finish { ambient 0.05 diffuse 0.6 phong 0.9 phong_size 25 } }\n"
    "sphere { <1.6,-0.4,0.8>, 0.6 pigment { rgb <0.9,0.8,0.2> }\n"
    "  finish { ambient 0.1 diffuse 0.5 brilliance 1.5 specular 0.6 roughness 0.02 metallic 0.7 } }\n"
    "triangle { <-4,-1,-3>, <4,-1,-3>, <0,-1,6> pigment { rgb <0.7,0.7,0.7> } }\n";

static float *phong_rt(void)
{
    rt_scene *s = NULL;
    rt_material m;
    CHECK_INT(rt_scene_create(&s, NULL), RT_OK);
    light(s, rt_vec(-6, 6, -8), 1, 0.9f, 0.8f, 0, 0);
    light(s, rt_vec(8, 2, -3), 0.3f, 0.3f, 0.5f, 0, 0);
    m = mat(0.2f, 0.4f, 0.9f);
    m.finish.ambient = rt_rgb(0.05f, 0.05f, 0.05f);
    m.finish.diffuse = 0.6f;
    m.finish.phong = 0.9f;
    m.finish.phong_size = 25;
    CHECK_INT(rt_scene_add_sphere(s, rt_vec(0, 0, 0), 1, add(s, &m), 0, NULL), RT_OK);
    m = mat(0.9f, 0.8f, 0.2f);
    m.finish.diffuse = 0.5f;
    m.finish.brilliance = 1.5f;
    m.finish.specular = 0.6f;
    m.finish.roughness = 0.02f;
    m.finish.metallic = 0.7f;
    CHECK_INT(rt_scene_add_sphere(s, rt_vec((rt_real)1.6, (rt_real)-0.4, (rt_real)0.8), (rt_real)0.6, add(s, &m), 0, NULL), RT_OK);
    m = mat(0.7f, 0.7f, 0.7f);
    CHECK_INT(rt_scene_add_triangle(s, rt_vec(-4, -1, -3), rt_vec(4, -1, -3), rt_vec(0, -1, 6), add(s, &m), 0, NULL), RT_OK);
    return rt_render_scene(s, camera(rt_vec(0, (rt_real)0.5, -4), rt_vec(0, 0, 0), W, H), W, H);
}

static const char shadow_pov[] =
    "camera { location <0,2,-5> look_at <0,0,0> right x*32/24 up y }\n"
    "light_source { <-3,6,-4> rgb 1 }\n"
    "light_source { <4,3,-5> rgb <0.3,0.4,0.5> fade_distance 4 fade_power 2 }\n"
    "plane { y, -1 pigment { rgb <0.9,0.9,0.9> } }\n"
    "sphere { <0.3,0.05,1>, 1 pigment { rgb <0.9,0.2,0.2> } }\n"
    "sphere { <-0.9,1.4,-0.4>, 0.35 pigment { rgb <0.2,0.9,0.2> } }\n"
    "sphere { <1.2,0.3,-1.2>, 0.4 pigment { rgbf <0.3,0.6,1,0.7> } }\n"
    "triangle { <-2.5,-0.5,-1.5>, <-1.5,-0.5,-2.5>, <-2,0.8,-2> pigment { rgb <1,1,0> } no_shadow }\n";

static float *shadow_rt(void)
{
    rt_scene *s = NULL;
    rt_material m;
    CHECK_INT(rt_scene_create(&s, NULL), RT_OK);
    light(s, rt_vec(-3, 6, -4), 1, 1, 1, 0, 0);
    light(s, rt_vec(4, 3, -5), 0.3f, 0.4f, 0.5f, 4, 2);
    m = mat(0.9f, 0.9f, 0.9f);
    CHECK_INT(rt_scene_add_plane(s, rt_vec(0, 1, 0), -1, add(s, &m), 0, NULL), RT_OK);
    m = mat(0.9f, 0.2f, 0.2f);
    CHECK_INT(rt_scene_add_sphere(s, rt_vec((rt_real)0.3, (rt_real)0.05, 1), 1, add(s, &m), 0, NULL), RT_OK);
    m = mat(0.2f, 0.9f, 0.2f);
    CHECK_INT(rt_scene_add_sphere(s, rt_vec((rt_real)-0.9, (rt_real)1.4, (rt_real)-0.4), (rt_real)0.35, add(s, &m), 0, NULL), RT_OK);
    m = mat(0.3f, 0.6f, 1);
    m.pigment.color[0].f = 0.7f;
    CHECK_INT(rt_scene_add_sphere(s, rt_vec((rt_real)1.2, (rt_real)0.3, (rt_real)-1.2), (rt_real)0.4, add(s, &m), 0, NULL), RT_OK);
    m = mat(1, 1, 0);
    CHECK_INT(rt_scene_add_triangle(s, rt_vec((rt_real)-2.5, (rt_real)-0.5, (rt_real)-1.5),
                                    rt_vec((rt_real)-1.5, (rt_real)-0.5, (rt_real)-2.5),
                                    rt_vec(-2, (rt_real)0.8, -2), add(s, &m), RT_OBJECT_NO_SHADOW, NULL), RT_OK);
    return rt_render_scene(s, camera(rt_vec(0, 2, -5), rt_vec(0, 0, 0), W, H), W, H);
}

static const char glass_pov[] =
    "camera { location <0,1.2,-4.5> look_at <0,-0.3,0> right x*32/24 up y }\n"
    "background { rgb <0.3,0.5,0.7> }\n"
    "light_source { <4,6,-5> rgb 1 }\n"
    "plane { y, -1.25\n"
    "  pigment { checker rgb <0.9,0.9,0.9> rgb <0.15,0.2,0.5> scale 0.5 }\n"
    "  finish { ambient 0.3 diffuse 0.6 } }\n"
    "sphere { <0,-0.2,0>, 1 pigment { rgbt <1,1,1,0.9> }\n"
    "  finish { ambient 0 diffuse 0.1 phong 0.6 phong_size 80 reflection 0.08 }\n"
    "  interior { ior 1.5 } }\n";

static float *glass_rt(void)
{
    rt_scene *s = NULL;
    rt_material m;
    CHECK_INT(rt_scene_create(&s, NULL), RT_OK);
    background(s, 0.3f, 0.5f, 0.7f);
    light(s, rt_vec(4, 6, -5), 1, 1, 1, 0, 0);
    m = rt_material_default();
    m.pigment.type = RT_PIGMENT_CHECKER;
    m.pigment.color[0] = rt_rgbft_rgb(0.9f, 0.9f, 0.9f);
    m.pigment.color[1] = rt_rgbft_rgb(0.15f, 0.2f, 0.5f);
    m.pigment.scale = rt_vec((rt_real)0.5, (rt_real)0.5, (rt_real)0.5);
    m.finish.ambient = rt_rgb(0.3f, 0.3f, 0.3f);
    m.finish.diffuse = 0.6f;
    CHECK_INT(rt_scene_add_plane(s, rt_vec(0, 1, 0), (rt_real)-1.25, add(s, &m), 0, NULL), RT_OK);
    m = mat(1, 1, 1);
    m.pigment.color[0].t = 0.9f;
    m.finish.ambient = rt_rgb(0, 0, 0);
    m.finish.diffuse = 0.1f;
    m.finish.phong = 0.6f;
    m.finish.phong_size = 80;
    m.finish.reflection_min = m.finish.reflection_max = rt_rgb(0.08f, 0.08f, 0.08f);
    m.interior.ior = 1.5f;
    CHECK_INT(rt_scene_add_sphere(s, rt_vec(0, (rt_real)-0.2, 0), 1, add(s, &m), 0, NULL), RT_OK);
    return rt_render_scene(s, camera(rt_vec(0, (rt_real)1.2, (rt_real)-4.5), rt_vec(0, (rt_real)-0.3, 0), W, H), W, H);
}

/* A smooth octahedron (mesh2 with vertex normals; the coordinates are exact in float, as
   POV-Ray stores mesh vertices in float), a mirror sphere with falloff and a reflective
   floor. */
static const char mirror_pov[] =
    "camera { location <0,1,-4> look_at <0,0,0> right x*32/24 up y }\n"
    "background { rgb <0.5,0.4,0.3> }\n"
    "light_source { <-4,5,-6> rgb 1 }\n"
    "mesh2 {\n"
    "  vertex_vectors { 6, <-0.25,0,0>, <-2.25,0,0>, <-1.25,1,0>, <-1.25,-1,0>, <-1.25,0,1>, <-1.25,0,-1> }\n"
    "  normal_vectors { 6, <1,0,0>, <-1,0,0>, <0,1,0>, <0,-1,0>, <0,0,1>, <0,0,-1> }\n"
    "  face_indices { 8, <0,2,4>, <2,1,4>, <1,3,4>, <3,0,4>, <2,0,5>, <1,2,5>, <3,1,5>, <0,3,5> }\n"
    "  pigment { rgb <0.3,0.8,0.4> } finish { phong 0.5 } }\n"
    "sphere { <1.2,0,0.5>, 1 pigment { rgb <0.9,0.9,0.9> }\n"
    "  finish { ambient 0 diffuse 0.2 reflection { 0.1, 0.7 falloff 2 } } }\n"
    "plane { y, -1.5 pigment { rgb <0.6,0.3,0.3> } finish { reflection 0.2 } }\n";

static float *mirror_rt(void)
{
    static const rt_real v[18] = { -0.25, 0, 0, -2.25, 0, 0, -1.25, 1, 0, -1.25, -1, 0, -1.25, 0, 1, -1.25, 0, -1 };
    static const rt_real n[18] = { 1, 0, 0, -1, 0, 0, 0, 1, 0, 0, -1, 0, 0, 0, 1, 0, 0, -1 };
    static const uint32_t ix[24] = { 0, 2, 4, 2, 1, 4, 1, 3, 4, 3, 0, 4, 2, 0, 5, 1, 2, 5, 3, 1, 5, 0, 3, 5 };
    rt_scene *s = NULL;
    rt_material m;
    rt_mesh_desc md;
    int obj;
    CHECK_INT(rt_scene_create(&s, NULL), RT_OK);
    background(s, 0.5f, 0.4f, 0.3f);
    light(s, rt_vec(-4, 5, -6), 1, 1, 1, 0, 0);
    m = mat(0.3f, 0.8f, 0.4f);
    m.finish.phong = 0.5f;
    memset(&md, 0, sizeof md);
    md.positions = v;
    md.normals = n;
    md.vertex_count = 6;
    md.indices = ix;
    md.triangle_count = 8;
    md.material = add(s, &m);
    CHECK_INT(rt_scene_add_mesh(s, &md, &obj), RT_OK);
    m = mat(0.9f, 0.9f, 0.9f);
    m.finish.ambient = rt_rgb(0, 0, 0);
    m.finish.diffuse = 0.2f;
    m.finish.reflection_min = rt_rgb(0.1f, 0.1f, 0.1f);
    m.finish.reflection_max = rt_rgb(0.7f, 0.7f, 0.7f);
    m.finish.reflection_falloff = 2;
    CHECK_INT(rt_scene_add_sphere(s, rt_vec((rt_real)1.2, 0, (rt_real)0.5), 1, add(s, &m), 0, NULL), RT_OK);
    m = mat(0.6f, 0.3f, 0.3f);
    m.finish.reflection_min = m.finish.reflection_max = rt_rgb(0.2f, 0.2f, 0.2f);
    CHECK_INT(rt_scene_add_plane(s, rt_vec(0, 1, 0), (rt_real)-1.5, add(s, &m), 0, NULL), RT_OK);
    return rt_render_scene(s, camera(rt_vec(0, 1, -4), rt_vec(0, 0, 0), W, H), W, H);
}

/* Nested dielectrics (POV-Ray's interior list): a glass ball with an air bubble inside
   (its rim reflects totally, seen from the denser glass), and a glass shell around a
   denser filtering core; Fresnel reflection with conserve_energy on every surface. */
#define CLEAR_POV "finish { ambient 0 diffuse 0 phong 0.7 phong_size 150 reflection { 0, 1 fresnel } conserve_energy }"
static const char nested_pov[] =
    "global_settings { max_trace_level 16 adc_bailout 0.002 }\n"
    "camera { location <0,1.2,-4.5> look_at <0,0.4,0> right x*32/24 up y }\n"
    "background { rgb <0.55,0.65,0.8> }\n"
    "light_source { <-5,9,-6> rgb 1 }\n"
    "plane { y, -0.3 pigment { checker rgb <0.12,0.12,0.14> rgb <0.9,0.88,0.8> scale 0.6 }\n"
    "  finish { ambient 0.1 diffuse 0.8 } }\n"
    "sphere { <-1.2,0.7,0>, 1 pigment { rgbt <1,1,1,1> } " CLEAR_POV " interior { ior 1.5 } }\n"
    "sphere { <-1.05,0.8,-0.1>, 0.5 pigment { rgbt <1,1,1,1> } " CLEAR_POV " interior { ior 1.0 } }\n"
    "sphere { <1.1,0.7,-0.2>, 0.9 pigment { rgbt <1,1,1,1> } " CLEAR_POV " interior { ior 1.33 } }\n"
    "sphere { <1.1,0.7,-0.2>, 0.5 pigment { rgbf <1,0.85,0.9,1> } " CLEAR_POV " interior { ior 2.4 } }\n";

static rt_material clear_glass(float ior, float r, float g, float b, float f, float t)
{
    rt_material m = mat(r, g, b);
    m.pigment.color[0].f = f;
    m.pigment.color[0].t = t;
    m.finish.ambient = rt_rgb(0, 0, 0);
    m.finish.diffuse = 0;
    m.finish.phong = 0.7f;
    m.finish.phong_size = 150;
    m.finish.reflection_min = rt_rgb(0, 0, 0);
    m.finish.reflection_max = rt_rgb(1, 1, 1);
    m.finish.reflection_fresnel = 1;
    m.finish.conserve_energy = 1;
    m.interior.ior = ior;
    return m;
}

static float *nested_rt(void)
{
    rt_scene *s = NULL;
    rt_settings st = rt_settings_default();
    rt_material m;
    CHECK_INT(rt_scene_create(&s, NULL), RT_OK);
    st.background = rt_rgb(0.55f, 0.65f, 0.8f);
    st.max_trace_level = 16;
    st.adc_bailout = 0.002f;
    CHECK_INT(rt_scene_set_settings(s, &st), RT_OK);
    light(s, rt_vec(-5, 9, -6), 1, 1, 1, 0, 0);
    m = rt_material_default();
    m.pigment.type = RT_PIGMENT_CHECKER;
    m.pigment.color[0] = rt_rgbft_rgb(0.12f, 0.12f, 0.14f);
    m.pigment.color[1] = rt_rgbft_rgb(0.9f, 0.88f, 0.8f);
    m.pigment.scale = rt_vec((rt_real)0.6, (rt_real)0.6, (rt_real)0.6);
    m.finish.diffuse = 0.8f;
    CHECK_INT(rt_scene_add_plane(s, rt_vec(0, 1, 0), (rt_real)-0.3, add(s, &m), 0, NULL), RT_OK);
    m = clear_glass(1.5f, 1, 1, 1, 0, 1);
    CHECK_INT(rt_scene_add_sphere(s, rt_vec((rt_real)-1.2, (rt_real)0.7, 0), 1, add(s, &m), 0, NULL), RT_OK);
    m = clear_glass(1.0f, 1, 1, 1, 0, 1);
    CHECK_INT(rt_scene_add_sphere(s, rt_vec((rt_real)-1.05, (rt_real)0.8, (rt_real)-0.1), (rt_real)0.5, add(s, &m), 0, NULL), RT_OK);
    m = clear_glass(1.33f, 1, 1, 1, 0, 1);
    CHECK_INT(rt_scene_add_sphere(s, rt_vec((rt_real)1.1, (rt_real)0.7, (rt_real)-0.2), (rt_real)0.9, add(s, &m), 0, NULL), RT_OK);
    m = clear_glass(2.4f, 1, 0.85f, 0.9f, 1, 0);
    CHECK_INT(rt_scene_add_sphere(s, rt_vec((rt_real)1.1, (rt_real)0.7, (rt_real)-0.2), (rt_real)0.5, add(s, &m), 0, NULL), RT_OK);
    return rt_render_scene(s, camera(rt_vec(0, (rt_real)1.2, (rt_real)-4.5), rt_vec(0, (rt_real)0.4, 0), W, H), W, H);
}

/* ---- single pixels: features the images above do not show, one 1x1 render each ---- */

static rt_camera_desc cam45(void) { return camera(rt_vec(0, 0, -1), rt_vec(1, 0, 0), 1, 1); }
static rt_camera_desc cam5(void) { return camera(rt_vec(0, 0, -5), rt_vec(0, 0, 0), 1, 1); }

static rt_material fade_glass(float power)
{
    rt_material g = mat(1, 1, 1);
    g.pigment.color[0].t = 1;
    g.finish.ambient = rt_rgb(0, 0, 0);
    g.finish.diffuse = 0;
    g.interior.fade_distance = 1;
    g.interior.fade_power = power;
    g.interior.fade_color = rt_rgb(0.5f, 0.25f, 0);
    return g;
}

static const char fade_shadow_pov[] =
    "camera { location <0,0,-5> look_at 0 right x up y }\n"
    "light_source { <0,0,-10> rgb 1 }\n"
    "plane { z, 1 pigment { rgb 1 } finish { ambient 0 diffuse 1 } }\n"
    "sphere { <0,0,-7>, 1 pigment { rgbt <1,1,1,1> } finish { ambient 0 diffuse 0 }\n"
    "  interior { ior 1 fade_distance 1 fade_power 2 fade_color <0.5,0.25,0> } }\n";

static float *fade_shadow_power(float power)
{
    rt_scene *s = NULL;
    rt_material m = mat(1, 1, 1), g = fade_glass(power);
    CHECK_INT(rt_scene_create(&s, NULL), RT_OK);
    m.finish.ambient = rt_rgb(0, 0, 0);
    m.finish.diffuse = 1;
    CHECK_INT(rt_scene_add_plane(s, rt_vec(0, 0, 1), 1, add(s, &m), 0, NULL), RT_OK);
    CHECK_INT(rt_scene_add_sphere(s, rt_vec(0, 0, -7), 1, add(s, &g), 0, NULL), RT_OK);
    light(s, rt_vec(0, 0, -10), 1, 1, 1, 0, 0);
    return rt_render_scene(s, cam5(), 1, 1);
}

static float *fade_shadow_rt(void) { return fade_shadow_power(2); }

/* fade_power 0 and below: POV-Ray's shadow rays pass such an interior unfaded, while what
   is seen through it fades (the next case); POV-Ray's interior/atten1.pov sample has one */
static const char fade_shadow0_pov[] =
    "camera { location <0,0,-5> look_at 0 right x up y }\n"
    "light_source { <0,0,-10> rgb 1 }\n"
    "plane { z, 1 pigment { rgb 1 } finish { ambient 0 diffuse 1 } }\n"
    "sphere { <0,0,-7>, 1 pigment { rgbt <1,1,1,1> } finish { ambient 0 diffuse 0 }\n"
    "  interior { ior 1 fade_distance 1 fade_power 0 fade_color <0.5,0.25,0> } }\n";
static const char fade_shadow_neg_pov[] =
    "camera { location <0,0,-5> look_at 0 right x up y }\n"
    "light_source { <0,0,-10> rgb 1 }\n"
    "plane { z, 1 pigment { rgb 1 } finish { ambient 0 diffuse 1 } }\n"
    "sphere { <0,0,-7>, 1 pigment { rgbt <1,1,1,1> } finish { ambient 0 diffuse 0 }\n"
    "  interior { ior 1 fade_distance 1 fade_power -1 fade_color <0.5,0.25,0> } }\n";

static float *fade_shadow0_rt(void) { return fade_shadow_power(0); }
static float *fade_shadow_neg_rt(void) { return fade_shadow_power(-1); }

static const char fade_seen0_pov[] =
    "camera { location <0,0,-5> look_at 0 right x up y }\n"
    "sphere { 0, 1 pigment { rgbt <1,1,1,1> } finish { ambient 0 diffuse 0 }\n"
    "  interior { ior 1 fade_distance 1 fade_power 0 fade_color <0.5,0.25,0> } }\n"
    "plane { z, 3 pigment { rgb <0.9,0.8,0.7> } finish { ambient 1 diffuse 0 } }\n";

static float *fade_seen0_rt(void)
{
    rt_scene *s = NULL;
    rt_material m = mat(0.9f, 0.8f, 0.7f), g = fade_glass(0);
    CHECK_INT(rt_scene_create(&s, NULL), RT_OK);
    m.finish.ambient = rt_rgb(1, 1, 1);
    m.finish.diffuse = 0;
    CHECK_INT(rt_scene_add_sphere(s, rt_vec(0, 0, 0), 1, add(s, &g), 0, NULL), RT_OK);
    CHECK_INT(rt_scene_add_plane(s, rt_vec(0, 0, 1), 3, add(s, &m), 0, NULL), RT_OK);
    return rt_render_scene(s, cam5(), 1, 1);
}

static const char fade_exp_pov[] =
    "camera { location <0,0,-5> look_at 0 right x up y }\n"
    "sphere { 0, 1 pigment { rgbt <1,1,1,1> } finish { ambient 0 diffuse 0 }\n"
    "  interior { ior 1.3 fade_distance 1 fade_power 1001 fade_color <0.5,0.25,0> } }\n"
    "plane { z, 3 pigment { rgb <0.9,0.8,0.7> } finish { ambient 1 diffuse 0 } }\n";

static float *fade_exp_rt(void)
{
    rt_scene *s = NULL;
    rt_material m = mat(0.9f, 0.8f, 0.7f), g = fade_glass(1001);
    CHECK_INT(rt_scene_create(&s, NULL), RT_OK);
    g.interior.ior = 1.3f;
    m.finish.ambient = rt_rgb(1, 1, 1);
    m.finish.diffuse = 0;
    CHECK_INT(rt_scene_add_sphere(s, rt_vec(0, 0, 0), 1, add(s, &g), 0, NULL), RT_OK);
    CHECK_INT(rt_scene_add_plane(s, rt_vec(0, 0, 1), 3, add(s, &m), 0, NULL), RT_OK);
    return rt_render_scene(s, cam5(), 1, 1);
}

/* fresnel glass with conserve_energy and filter, 45 degrees, from outside the glass */
static const char conserve_pov[] =
    "camera { location <0,0,-1> look_at <1,0,0> right x up y }\n"
    "background { rgb <0.2,0.4,0.6> }\n"
    "plane { -z, 0 pigment { rgbf <1,0.8,0.6,1> }\n"
    "  finish { ambient 0 diffuse 0 reflection { 0, 1 fresnel on } conserve_energy }\n"
    "  interior { ior 1.5 } }\n"
    "plane { -z, -2 pigment { rgb <0.3,0.6,0.9> } finish { ambient 1 diffuse 0 } }\n";

/* A 45-degree case: the plane nz * z = 0 of g before the plane nz * z = -2 of colour
   <0.3, 0.6, 0.9> lit by its ambient alone, over the background <0.2, 0.4, 0.6> */
static float *glass_plane_rt(rt_material g, rt_real nz)
{
    rt_scene *s = NULL;
    rt_material b = mat(0.3f, 0.6f, 0.9f);
    CHECK_INT(rt_scene_create(&s, NULL), RT_OK);
    background(s, 0.2f, 0.4f, 0.6f);
    CHECK_INT(rt_scene_add_plane(s, rt_vec(0, 0, nz), 0, add(s, &g), 0, NULL), RT_OK);
    b.finish.ambient = rt_rgb(1, 1, 1);
    b.finish.diffuse = 0;
    CHECK_INT(rt_scene_add_plane(s, rt_vec(0, 0, nz), -2, add(s, &b), 0, NULL), RT_OK);
    return rt_render_scene(s, cam45(), 1, 1);
}

/* rgbf <1, 0.8, 0.6, 1>, fresnel reflection, conserve_energy, ior 1.5 */
static rt_material fresnel_glass(void)
{
    rt_material g = mat(1, 0.8f, 0.6f);
    g.pigment.color[0].f = 1;
    g.finish.ambient = rt_rgb(0, 0, 0);
    g.finish.diffuse = 0;
    g.finish.reflection_min = rt_rgb(0, 0, 0);
    g.finish.reflection_max = rt_rgb(1, 1, 1);
    g.finish.reflection_fresnel = 1;
    g.finish.conserve_energy = 1;
    g.interior.ior = 1.5f;
    return g;
}

static float *conserve_rt(void) { return glass_plane_rt(fresnel_glass(), -1); }

/* the same from inside the glass half-space: total internal reflection at 45 degrees */
static const char inside_pov[] =
    "camera { location <0,0,-1> look_at <1,0,0> right x up y }\n"
    "background { rgb <0.2,0.4,0.6> }\n"
    "plane { z, 0 pigment { rgbf <1,0.8,0.6,1> }\n"
    "  finish { ambient 0 diffuse 0 reflection { 0, 1 fresnel on } conserve_energy }\n"
    "  interior { ior 1.5 } }\n"
    "plane { z, -2 pigment { rgb <0.3,0.6,0.9> } finish { ambient 1 diffuse 0 } }\n";

static float *inside_rt(void) { return glass_plane_rt(fresnel_glass(), 1); }

/* total internal reflection through a filtering pigment, no finish reflection */
static const char tir_filter_pov[] =
    "camera { location <0,0,-1> look_at <1,0,0> right x up y }\n"
    "background { rgb <0.2,0.4,0.6> }\n"
    "plane { z, 0 pigment { rgbf <1,0.8,0.6,0.7> } finish { ambient 0.2 diffuse 0 }\n"
    "  interior { ior 1.5 } }\n"
    "plane { z, -2 pigment { rgb <0.3,0.6,0.9> } finish { ambient 1 diffuse 0 } }\n";

static float *tir_filter_rt(void)
{
    rt_material g = mat(1, 0.8f, 0.6f);
    g.pigment.color[0].f = 0.7f;
    g.finish.ambient = rt_rgb(0.2f, 0.2f, 0.2f);
    g.finish.diffuse = 0;
    g.interior.ior = 1.5f;
    return glass_plane_rt(g, 1);
}

/* reflection with exponent and metallic tint, and a metallic specular highlight */
static const char exponent_pov[] =
    "camera { location <0,0,-1> look_at <1,0,0> right x up y }\n"
    "background { rgb <0.2,0.4,0.6> }\n"
    "light_source { <3,0,-1.5> rgb <1,0.9,0.8> }\n"
    "plane { -z, 0 pigment { rgb <0.8,0.4,0.2> }\n"
    "  finish { ambient 0.05 diffuse 0.3 specular 0.7 roughness 0.2 metallic 0.5\n"
    "    reflection { 0.5 exponent 2 metallic 1 } } }\n";

static float *exponent_rt(void)
{
    rt_scene *s = NULL;
    rt_material m = mat(0.8f, 0.4f, 0.2f);
    CHECK_INT(rt_scene_create(&s, NULL), RT_OK);
    background(s, 0.2f, 0.4f, 0.6f);
    light(s, rt_vec(3, 0, (rt_real)-1.5), 1, 0.9f, 0.8f, 0, 0);
    m.finish.ambient = rt_rgb(0.05f, 0.05f, 0.05f);
    m.finish.diffuse = 0.3f;
    m.finish.specular = 0.7f;
    m.finish.roughness = 0.2f;
    m.finish.metallic = 0.5f;
    m.finish.reflection_min = m.finish.reflection_max = rt_rgb(0.5f, 0.5f, 0.5f);
    m.finish.reflection_exponent = 2;
    m.finish.reflection_metallic = 1;
    CHECK_INT(rt_scene_add_plane(s, rt_vec(0, 0, -1), 0, add(s, &m), 0, NULL), RT_OK);
    return rt_render_scene(s, cam45(), 1, 1);
}

/* Fresnel when leaving nested interiors (see test_shading.c: POV-Ray's relative ior for
   the Fresnel term is not the refraction's) */
static const char core_in_shell_pov[] =
    "camera { location <0,0,0> look_at <0,0,1> right x up y }\n"
    "background { rgb <0.2,0.4,0.6> }\n"
    "sphere { 0, 2 pigment { rgbt <1,1,1,1> } finish { ambient 0 diffuse 0 } interior { ior 1.33 } }\n"
    "sphere { 0, 1 pigment { rgb 1 } finish { ambient 0.5 diffuse 0 reflection { 0, 1 fresnel on } }\n"
    "  interior { ior 2.4 } }\n";

static const char overlap_pov[] =
    "camera { location <0,0,0.3> look_at <0,0,1> right x up y }\n"
    "background { rgb <0.2,0.4,0.6> }\n"
    "sphere { 0, 1 pigment { rgb 1 } finish { ambient 0.5 diffuse 0 reflection { 0, 1 fresnel on } }\n"
    "  interior { ior 1.5 } }\n"
    "sphere { <0,0,1>, 1.5 pigment { rgbt <1,1,1,1> } finish { ambient 0 diffuse 0 } interior { ior 1.2 } }\n";

static float *nested_fresnel_rt(int overlap)
{
    rt_scene *s = NULL;
    rt_material core = mat(1, 1, 1), clear = mat(1, 1, 1);
    CHECK_INT(rt_scene_create(&s, NULL), RT_OK);
    background(s, 0.2f, 0.4f, 0.6f);
    core.finish.ambient = rt_rgb(0.5f, 0.5f, 0.5f);
    core.finish.diffuse = 0;
    core.finish.reflection_min = rt_rgb(0, 0, 0);
    core.finish.reflection_max = rt_rgb(1, 1, 1);
    core.finish.reflection_fresnel = 1;
    core.interior.ior = overlap ? 1.5f : 2.4f;
    clear.pigment.color[0].t = 1;
    clear.finish.ambient = rt_rgb(0, 0, 0);
    clear.finish.diffuse = 0;
    clear.interior.ior = overlap ? 1.2f : 1.33f;
    if (!overlap) CHECK_INT(rt_scene_add_sphere(s, rt_vec(0, 0, 0), 2, add(s, &clear), 0, NULL), RT_OK);
    CHECK_INT(rt_scene_add_sphere(s, rt_vec(0, 0, 0), 1, add(s, &core), 0, NULL), RT_OK);
    if (overlap) CHECK_INT(rt_scene_add_sphere(s, rt_vec(0, 0, 1), (rt_real)1.5, add(s, &clear), 0, NULL), RT_OK);
    return rt_render_scene(s, camera(rt_vec(0, 0, overlap ? (rt_real)0.3 : 0), rt_vec(0, 0, 1), 1, 1), 1, 1);
}

static float *core_in_shell_rt(void) { return nested_fresnel_rt(0); }
static float *overlap_rt(void) { return nested_fresnel_rt(1); }

static void compare_pixel(const char *name, const float *pov, const float *mine)
{
    long st = 0;
    int c;
    for (c = 0; c < 3; c++) {
        long k = vm_half_steps(mine[c], pov[c]);
        if (!(mine[c] - mine[c] == 0)) k = 1000000;
        if (k > st) st = k;
    }
    printf("%s: rt %.6g %.6g %.6g, POV-Ray %.6g %.6g %.6g (%ld half steps)\n", name, mine[0], mine[1], mine[2],
           pov[0], pov[1], pov[2], st);
    CHECK(st <= 1);
}

/* ---- comparison ---- */

static void compare(const char *name, const float *pov, const float *mine, int w, int h)
{
    int i, n = w * h, within0 = 0, within1 = 0, within2 = 0, finite = 1, worst_i = 0;
    double maxdiff = 0, share1, share2;
    long worst_steps = 0;
    for (i = 0; i < n; i++) {
        long st = 0;
        int c;
        for (c = 0; c < 3; c++) {
            float a = mine[3 * i + c], b = pov[3 * i + c];
            long k;
            double d = fabs((double)a - (double)b);
            if (!(a - a == 0)) { finite = 0; continue; }
            if (d > maxdiff) maxdiff = d;
            k = vm_half_steps(a, b);
            if (k > st) st = k;
        }
        if (st == 0) within0++;
        if (st <= 1) within1++;
        if (st <= 2) within2++;
        if (st > worst_steps) { worst_steps = st; worst_i = i; }
    }
    share1 = (double)within1 / n;
    share2 = (double)within2 / n;
    printf("%s: %dx%d, max |rt - POV-Ray| = %.3g; pixels equal in half float: %d/%d, within 1 half "
           "step: %d (%.2f %%), within 2: %d (%.2f %%)\n", name, w, h, maxdiff, within0, n, within1,
           100 * share1, within2, 100 * share2);
    if (worst_steps > 2)
        printf("  worst pixel (%d, %d): rt %.6g %.6g %.6g, POV-Ray %.6g %.6g %.6g (%ld steps)\n",
               worst_i % w, worst_i / w, mine[3 * worst_i], mine[3 * worst_i + 1], mine[3 * worst_i + 2],
               pov[3 * worst_i], pov[3 * worst_i + 1], pov[3 * worst_i + 2], worst_steps);
    CHECK(finite);
    CHECK(share1 >= 0.99);
    CHECK(share2 >= 0.995);
}

typedef struct scene_case {
    const char *name;
    const char *pov;
    float *(*build)(void);
} scene_case;

/* the pipeline itself: POV-Ray's value of T03 in the model notes (diffuse 0.8 at n.l =
   9/sqrt(281) on rgb <.5,.6,.7>) read back through the EXR reader */
static void test_pipeline(void)
{
    float *img = povray_render("T03", "camera { location <0,0,-5> look_at 0 right x up y }\n"
                                      "light_source { <10,10,-10> rgb 1 }\n"
                                      "sphere { 0, 1 pigment { rgb <0.5,0.6,0.7> } finish { ambient 0 diffuse 0.8 } }\n",
                               1, 1);
    if (img) {
        CHECK_INT(vm_half_steps(img[0], 0.21472f), 0);
        CHECK_INT(vm_half_steps(img[1], 0.25781f), 0);
        CHECK_INT(vm_half_steps(img[2], 0.30078f), 0);
        rt_image_free(img);
    }
}

/* one scene, at W x H, or its single pixel */
static void run_case(const scene_case *c, int pixel)
{
    float *img = povray_render(c->name, c->pov, pixel ? 1 : W, pixel ? 1 : H);
    float *mine = c->build();
    if (img && mine) {
        if (pixel) compare_pixel(c->name, img, mine);
        else compare(c->name, img, mine, W, H);
    }
    rt_image_free(img);
    free(mine);
}

int main(int argc, char **argv)
{
    static const scene_case cases[] = {
        { "diffuse", diffuse_pov, diffuse_rt },
        { "phong", phong_pov, phong_rt },
        { "shadow", shadow_pov, shadow_rt },
        { "glass", glass_pov, glass_rt },
        { "mirror_mesh", mirror_pov, mirror_rt },
        { "nested_glass", nested_pov, nested_rt },
    };
    static const scene_case pixels[] = {
        { "shadow through a fading sphere", fade_shadow_pov, fade_shadow_rt },
        { "shadow through a sphere with fade_power 0", fade_shadow0_pov, fade_shadow0_rt },
        { "shadow through a sphere with fade_power -1", fade_shadow_neg_pov, fade_shadow_neg_rt },
        { "seen through a sphere with fade_power 0", fade_seen0_pov, fade_seen0_rt },
        { "exponential fade, ior 1.3", fade_exp_pov, fade_exp_rt },
        { "fresnel, conserve_energy, filter at 45 degrees", conserve_pov, conserve_rt },
        { "the same from inside the glass (TIR)", inside_pov, inside_rt },
        { "reflection exponent, metallic", exponent_pov, exponent_rt },
        { "total internal reflection through a filter", tir_filter_pov, tir_filter_rt },
        { "fresnel leaving a core inside a shell", core_in_shell_pov, core_in_shell_rt },
        { "fresnel leaving the outer of two overlapping spheres", overlap_pov, overlap_rt },
    };
    size_t i;

    check_init(argc, argv);
    if (!check_listing() && !povray_needed()) return check_summary("povray");
    /* $TMPDIR if the caller set one (POV-Ray runs in the directory, where Debian's
       povray.conf always lets it read and write), else /tmp */
    snprintf(tmpdir, sizeof tmpdir, "%s/rt_test_povray_XXXXXX",
             getenv("TMPDIR") && getenv("TMPDIR")[0] ? getenv("TMPDIR") : "/tmp");
    if (!CHECK(mkdtemp(tmpdir) != NULL)) return check_summary("povray");

    RUN(test_pipeline);
    for (i = 0; i < sizeof cases / sizeof cases[0]; i++) RUN_NAMED(cases[i].name, run_case(&cases[i], 0));
    for (i = 0; i < sizeof pixels / sizeof pixels[0]; i++) RUN_NAMED(pixels[i].name, run_case(&pixels[i], 1));
    CHECK(rmdir(tmpdir) == 0);
    return check_summary("povray");
}
