/* Bad input through the API: every call answers with an error code or a counted
   rejection (rt_scene_info.rejected), never a crash, and bad primitives leave no trace in
   the image. Run it under the sanitizers too: that is where a crash would show. */
#define _POSIX_C_SOURCE 200809L
#include "rt.h"
#include "check.h"
#include "ref.h"

#include <float.h>
#include <stdlib.h>
#include <string.h>
#include <sys/types.h>
#include <sys/wait.h>
#include <unistd.h>

static rt_real nan_value(void)
{
    volatile rt_real z = 0;
    return z / z;
}

static rt_real inf_value(void)
{
    volatile rt_real z = 0;
    return 1 / z;
}

static size_t rejected(const rt_scene *s)
{
    rt_scene_info info;
    memset(&info, 0, sizeof info);
    CHECK_INT(rt_scene_get_info(s, &info), RT_OK);
    return info.rejected;
}

static void result_strings(void)
{
    int i, j;
    for (i = RT_OK; i <= RT_ERROR_IO; i++) {
        const char *a = rt_result_string((rt_result)i);
        check_case("result %d", i);
        CHECK(a != NULL && a[0] != 0);
        for (j = RT_OK; j < i; j++) {
            const char *b = rt_result_string((rt_result)j);
            CHECK(a && b && strcmp(a, b) != 0);
        }
    }
    check_case(NULL);
    CHECK(rt_result_string((rt_result)1234) != NULL);
}

static void scene_calls(void)
{
    rt_scene *s = NULL;
    rt_material m = rt_material_default();
    rt_settings g = rt_settings_default();
    rt_light l = rt_light_default();
    rt_scene_info info;
    rt_vec3 p[3], n[3];
    rt_real NaN = nan_value(), Inf = inf_value();
    int id = -7, mat;
    size_t r0;

    CHECK_INT(rt_scene_create(NULL, NULL), RT_ERROR_INVALID_ARGUMENT);
    rt_scene_destroy(NULL);
    CHECK_INT(rt_scene_add_sphere(NULL, rt_vec(0, 0, 0), 1, 0, 0, NULL), RT_ERROR_INVALID_ARGUMENT);
    CHECK_INT(rt_scene_add_plane(NULL, rt_vec(0, 1, 0), 0, 0, 0, NULL), RT_ERROR_INVALID_ARGUMENT);
    CHECK_INT(rt_scene_add_triangle(NULL, rt_vec(0, 0, 0), rt_vec(1, 0, 0), rt_vec(0, 1, 0), 0, 0, NULL), RT_ERROR_INVALID_ARGUMENT);
    CHECK_INT(rt_scene_add_material(NULL, &m, &id), RT_ERROR_INVALID_ARGUMENT);
    CHECK_INT(rt_scene_add_light(NULL, &l, NULL), RT_ERROR_INVALID_ARGUMENT);
    CHECK_INT(rt_scene_set_settings(NULL, &g), RT_ERROR_INVALID_ARGUMENT);
    CHECK_INT(rt_scene_commit(NULL), RT_ERROR_INVALID_ARGUMENT);
    CHECK_INT(rt_scene_get_info(NULL, &info), RT_ERROR_INVALID_ARGUMENT);

    CHECK_INT(rt_scene_create(&s, NULL), RT_OK);
    CHECK(s != NULL);
    CHECK_INT(rt_scene_get_info(s, NULL), RT_ERROR_INVALID_ARGUMENT);
    CHECK_INT(rt_scene_add_material(s, NULL, &id), RT_ERROR_INVALID_ARGUMENT);
    CHECK_INT(rt_scene_add_material(s, &m, NULL), RT_OK); /* id may be NULL */
    CHECK_INT(rt_scene_add_material(s, &m, &mat), RT_OK);
    CHECK_INT(mat, 1);
    CHECK_INT(rt_scene_add_light(s, NULL, NULL), RT_ERROR_INVALID_ARGUMENT);
    CHECK_INT(rt_scene_set_settings(s, NULL), RT_ERROR_INVALID_ARGUMENT);

    /* settings: NaN and a max_trace_level outside 1..256 */
    g.max_trace_level = 0;
    CHECK_INT(rt_scene_set_settings(s, &g), RT_ERROR_INVALID_ARGUMENT);
    g.max_trace_level = 257;
    CHECK_INT(rt_scene_set_settings(s, &g), RT_ERROR_INVALID_ARGUMENT);
    g.max_trace_level = 256;
    CHECK_INT(rt_scene_set_settings(s, &g), RT_OK);
    g.max_trace_level = 1;
    CHECK_INT(rt_scene_set_settings(s, &g), RT_OK);
    g = rt_settings_default();
    g.background.g = (float)NaN;
    CHECK_INT(rt_scene_set_settings(s, &g), RT_ERROR_INVALID_ARGUMENT);
    g = rt_settings_default();
    g.ambient_light.r = (float)NaN;
    CHECK_INT(rt_scene_set_settings(s, &g), RT_ERROR_INVALID_ARGUMENT);
    g = rt_settings_default();
    g.adc_bailout = (float)NaN;
    CHECK_INT(rt_scene_set_settings(s, &g), RT_ERROR_INVALID_ARGUMENT);

    /* spheres: NaN, Inf, zero and negative radius, NaN centre */
    r0 = rejected(s);
    CHECK_INT(rt_scene_add_sphere(s, rt_vec(0, 0, 0), NaN, mat, 0, NULL), RT_ERROR_DEGENERATE);
    CHECK_INT(rt_scene_add_sphere(s, rt_vec(0, 0, 0), Inf, mat, 0, NULL), RT_ERROR_DEGENERATE);
    CHECK_INT(rt_scene_add_sphere(s, rt_vec(0, 0, 0), 0, mat, 0, NULL), RT_ERROR_DEGENERATE);
    CHECK_INT(rt_scene_add_sphere(s, rt_vec(0, 0, 0), -1, mat, 0, NULL), RT_ERROR_DEGENERATE);
    CHECK_INT(rt_scene_add_sphere(s, rt_vec(NaN, 0, 0), 1, mat, 0, NULL), RT_ERROR_DEGENERATE);
    CHECK_INT(rt_scene_add_sphere(s, rt_vec(0, -Inf, 0), 1, mat, 0, NULL), RT_ERROR_DEGENERATE);
    CHECK_INT(rejected(s), r0 + 6);

    /* planes: zero normal, NaN normal, NaN or infinite distance */
    CHECK_INT(rt_scene_add_plane(s, rt_vec(0, 0, 0), 1, mat, 0, NULL), RT_ERROR_DEGENERATE);
    CHECK_INT(rt_scene_add_plane(s, rt_vec(0, NaN, 0), 1, mat, 0, NULL), RT_ERROR_DEGENERATE);
    CHECK_INT(rt_scene_add_plane(s, rt_vec(0, 1, 0), NaN, mat, 0, NULL), RT_ERROR_DEGENERATE);
    CHECK_INT(rt_scene_add_plane(s, rt_vec(0, 1, 0), Inf, mat, 0, NULL), RT_ERROR_DEGENERATE);
    CHECK_INT(rejected(s), r0 + 10);

    /* triangles: NaN and Inf vertices, collinear and coincident vertices */
    CHECK_INT(rt_scene_add_triangle(s, rt_vec(NaN, 0, 0), rt_vec(1, 0, 0), rt_vec(0, 1, 0), mat, 0, NULL), RT_ERROR_DEGENERATE);
    CHECK_INT(rt_scene_add_triangle(s, rt_vec(0, 0, 0), rt_vec(1, Inf, 0), rt_vec(0, 1, 0), mat, 0, NULL), RT_ERROR_DEGENERATE);
    CHECK_INT(rt_scene_add_triangle(s, rt_vec(0, 0, 0), rt_vec(1, 1, 1), rt_vec(2, 2, 2), mat, 0, NULL), RT_ERROR_DEGENERATE);
    CHECK_INT(rt_scene_add_triangle(s, rt_vec(1, 2, 3), rt_vec(1, 2, 3), rt_vec(0, 1, 0), mat, 0, NULL), RT_ERROR_DEGENERATE);
    CHECK_INT(rejected(s), r0 + 14);

    /* smooth triangles: NULL arrays, a zero and a NaN normal, a degenerate face */
    p[0] = rt_vec(0, 0, 0); p[1] = rt_vec(1, 0, 0); p[2] = rt_vec(0, 1, 0);
    n[0] = rt_vec(0, 0, 1); n[1] = rt_vec(0, 0, 1); n[2] = rt_vec(0, 0, 1);
    CHECK_INT(rt_scene_add_smooth_triangle(s, NULL, n, mat, 0, NULL), RT_ERROR_INVALID_ARGUMENT);
    CHECK_INT(rt_scene_add_smooth_triangle(s, p, NULL, mat, 0, NULL), RT_ERROR_INVALID_ARGUMENT);
    CHECK_INT(rejected(s), r0 + 14);
    n[1] = rt_vec(0, 0, 0);
    CHECK_INT(rt_scene_add_smooth_triangle(s, p, n, mat, 0, NULL), RT_ERROR_DEGENERATE);
    n[1] = rt_vec(0, NaN, 1);
    CHECK_INT(rt_scene_add_smooth_triangle(s, p, n, mat, 0, NULL), RT_ERROR_DEGENERATE);
    n[1] = rt_vec(0, 0, 1);
    p[2] = rt_vec(2, 0, 0);
    CHECK_INT(rt_scene_add_smooth_triangle(s, p, n, mat, 0, NULL), RT_ERROR_DEGENERATE);
    CHECK_INT(rejected(s), r0 + 17);

    /* lights: a NaN position or colour would make every pixel NaN */
    l.position = rt_vec(NaN, 0, 0);
    CHECK(rt_scene_add_light(s, &l, NULL) != RT_OK);
    l = rt_light_default();
    l.color.g = (float)NaN;
    CHECK(rt_scene_add_light(s, &l, NULL) != RT_OK);

    /* nothing valid was added: all of it was counted and nothing reached the scene */
    CHECK_INT(rt_scene_commit(s), RT_OK);
    memset(&info, 0, sizeof info);
    CHECK_INT(rt_scene_get_info(s, &info), RT_OK);
    CHECK_INT(info.spheres, 0);
    CHECK_INT(info.planes, 0);
    CHECK_INT(info.triangles, 0);
    CHECK_INT(info.objects, 0);
    CHECK_INT(info.lights, 0);
    CHECK_INT(info.materials, 2);
    rt_scene_destroy(s);
}

static void mesh_calls(void)
{
    static const uint32_t idx[9] = { 0, 1, 2, 0, 2, 3, 1, 4, 2 };
    static const uint32_t bad_idx[6] = { 0, 1, 2, 0, 2, 5 };
    rt_real pos[15] = { 0, 0, 0, 1, 0, 0, 1, 1, 0, 0, 1, 0, 2, 0, 0 };
    rt_scene *s = NULL;
    rt_mesh_desc md;
    rt_scene_info info;
    int obj = 99, mat;
    rt_material m = rt_material_default();
    CHECK_INT(rt_scene_create(&s, NULL), RT_OK);
    CHECK_INT(rt_scene_add_material(s, &m, &mat), RT_OK);
    CHECK_INT(rt_scene_add_mesh(s, NULL, &obj), RT_ERROR_INVALID_ARGUMENT);
    memset(&md, 0, sizeof md);
    md.vertex_count = 5;
    md.triangle_count = 3;
    md.material = mat;
    md.indices = idx;
    CHECK_INT(rt_scene_add_mesh(s, &md, &obj), RT_ERROR_INVALID_ARGUMENT); /* no positions */
    md.positions = pos;
    md.indices = NULL;
    CHECK_INT(rt_scene_add_mesh(s, &md, &obj), RT_ERROR_INVALID_ARGUMENT); /* no indices */
    /* an index out of range fails the call and adds nothing, not even the good triangle */
    md.indices = bad_idx;
    md.triangle_count = 2;
    CHECK_INT(rt_scene_add_mesh(s, &md, &obj), RT_ERROR_INVALID_ARGUMENT);
    memset(&info, 0, sizeof info);
    CHECK_INT(rt_scene_get_info(s, &info), RT_OK);
    CHECK_INT(info.triangles, 0);
    CHECK_INT(info.objects, 0);
    CHECK_INT(info.rejected, 0);
    /* a NaN vertex used by one triangle, and a triangle whose vertices are collinear:
       both skipped and counted, the rest kept */
    pos[13] = nan_value();  /* vertex 4 */
    md.indices = idx;
    md.triangle_count = 3;
    CHECK_INT(rt_scene_add_mesh(s, &md, &obj), RT_OK);
    CHECK_INT(obj, 0);
    pos[13] = 0;
    pos[10] = 0;            /* vertex 3 = (0,0,0): triangle 1 collapses */
    pos[9] = 0;
    CHECK_INT(rt_scene_add_mesh(s, &md, &obj), RT_OK);
    CHECK_INT(obj, 1);
    CHECK_INT(rt_scene_commit(s), RT_OK);
    memset(&info, 0, sizeof info);
    CHECK_INT(rt_scene_get_info(s, &info), RT_OK);
    CHECK_INT(info.triangles, 2 + 2);
    CHECK_INT(info.rejected, 1 + 1);
    CHECK_INT(info.objects, 2);
    rt_scene_destroy(s);
}

static void material_out_of_range(void)
{
    /* a primitive naming a material that does not exist: refused by the add call or by
       the commit; either way nothing renders with it */
    int bad[3] = { 1, 57, -2 }, i;
    for (i = 0; i < 3; i++) {
        rt_scene *s = NULL;
        rt_material m = rt_material_default();
        rt_result ra, rc;
        check_case("material index %d", bad[i]);
        float fb[3];
        rt_render_desc rd;
        CHECK_INT(rt_scene_create(&s, NULL), RT_OK);
        CHECK_INT(rt_scene_add_material(s, &m, NULL), RT_OK);
        ra = rt_scene_add_sphere(s, rt_vec(0, 0, 3), 1, bad[i], 0, NULL);
        rc = rt_scene_commit(s);
        CHECK(ra == RT_ERROR_INVALID_ARGUMENT || (ra == RT_OK && rc == RT_ERROR_INVALID_ARGUMENT));
        memset(&rd, 0, sizeof rd);
        rd.width = rd.height = 1;
        rd.framebuffer = fb;
        if (rc != RT_OK) CHECK_INT(rt_render(s, &rd), RT_ERROR_NOT_COMMITTED);
        rt_scene_destroy(s);
    }
    check_case(NULL);
}

static void render_calls(void)
{
    rt_scene *s = NULL;
    rt_material m = rt_material_default();
    rt_render_desc rd;
    rt_camera cam;
    rt_camera_desc cd;
    float fb[4 * 3 * 3];
    int mat;
    CHECK_INT(rt_scene_create(&s, NULL), RT_OK);
    CHECK_INT(rt_scene_add_material(s, &m, &mat), RT_OK);
    CHECK_INT(rt_scene_add_sphere(s, rt_vec(0, 0, 3), 1, mat, 0, NULL), RT_OK);
    memset(&rd, 0, sizeof rd);
    rd.width = 4;
    rd.height = 3;
    rd.framebuffer = fb;
    CHECK_INT(rt_render(s, &rd), RT_ERROR_NOT_COMMITTED);
    CHECK_INT(rt_scene_commit(s), RT_OK);
    CHECK_INT(rt_render(s, &rd), RT_OK);
    /* an add after the commit needs another commit */
    CHECK_INT(rt_scene_add_sphere(s, rt_vec(0, 0, 6), 1, mat, 0, NULL), RT_OK);
    CHECK_INT(rt_render(s, &rd), RT_ERROR_NOT_COMMITTED);
    CHECK_INT(rt_scene_commit(s), RT_OK);
    CHECK_INT(rt_render(s, &rd), RT_OK);

    CHECK_INT(rt_render(NULL, &rd), RT_ERROR_INVALID_ARGUMENT);
    CHECK_INT(rt_render(s, NULL), RT_ERROR_INVALID_ARGUMENT);
    rd.framebuffer = NULL;
    CHECK_INT(rt_render(s, &rd), RT_ERROR_INVALID_ARGUMENT);
    rd.framebuffer = fb;
    rd.width = 0;
    CHECK_INT(rt_render(s, &rd), RT_ERROR_INVALID_ARGUMENT);
    rd.width = -4;
    CHECK_INT(rt_render(s, &rd), RT_ERROR_INVALID_ARGUMENT);
    rd.width = 4;
    rd.height = 0;
    CHECK_INT(rt_render(s, &rd), RT_ERROR_INVALID_ARGUMENT);
    rd.height = 3;
    rd.row_begin = 2;
    rd.row_end = 1;
    CHECK_INT(rt_render(s, &rd), RT_ERROR_INVALID_ARGUMENT);
    rd.row_begin = 0;
    rd.row_end = 4;
    CHECK_INT(rt_render(s, &rd), RT_ERROR_INVALID_ARGUMENT);
    rd.row_begin = -1;
    rd.row_end = 2;
    CHECK_INT(rt_render(s, &rd), RT_ERROR_INVALID_ARGUMENT);
    rd.row_begin = 0;
    rd.row_end = 0;
    rd.samples = -3;
    CHECK_INT(rt_render(s, &rd), RT_ERROR_INVALID_ARGUMENT);
    rd.samples = 0;

    /* cameras */
    memset(&cd, 0, sizeof cd);
    CHECK_INT(rt_camera_init(NULL, &cd), RT_ERROR_INVALID_ARGUMENT);
    CHECK_INT(rt_camera_init(&cam, &cd), RT_OK); /* all zero: POV-Ray's camera {} */
    cd.angle = 180;
    CHECK_INT(rt_camera_init(&cam, &cd), RT_ERROR_INVALID_ARGUMENT);
    cd.angle = 0;
    cd.location = rt_vec(1, 2, 3);
    cd.look_at = rt_vec(1, 2, 3);
    cd.has_look_at = 1;
    CHECK_INT(rt_camera_init(&cam, &cd), RT_ERROR_INVALID_ARGUMENT);
    cd.location = rt_vec(nan_value(), 0, 0);
    cd.look_at = rt_vec(0, 0, 1);
    CHECK_INT(rt_camera_init(&cam, &cd), RT_ERROR_INVALID_ARGUMENT);
    rt_scene_destroy(s);
}

/* bad primitives interleaved with good ones leave the image bit-identical, BVH and all */
static rt_scene *scatter_scene(int with_bad)
{
    rt_scene *s = NULL;
    rt_material m = rt_material_default();
    rt_light l = rt_light_default();
    test_rng rng;
    rt_real NaN = nan_value(), Inf = inf_value();
    int mat, i;
    rng.s = 5;
    m.pigment.color[0] = rt_rgbft_rgb(0.8f, 0.7f, 0.6f);
    CHECK_INT(rt_scene_create(&s, NULL), RT_OK);
    CHECK_INT(rt_scene_add_material(s, &m, &mat), RT_OK);
    for (i = 0; i < 400; i++) {
        rt_vec3 c = rng_box(&rng, -6, 6, -4, 4, 2, 12);
        check_case("primitive %d", i);
        if (i % 2) CHECK_INT(rt_scene_add_sphere(s, c, (rt_real)rng_range(&rng, 0.1, 0.5), mat, 0, NULL), RT_OK);
        else CHECK_INT(rt_scene_add_triangle(s, c, v_add(c, rt_vec((rt_real)0.5, 0, 0)), v_add(c, rt_vec(0, (rt_real)0.6, (rt_real)0.1)), mat, 0, NULL), RT_OK);
        if (with_bad && i % 40 == 0) {
            CHECK(rt_scene_add_triangle(s, rt_vec(NaN, 0, 5), rt_vec(1, 0, 5), rt_vec(0, 1, 5), mat, 0, NULL) != RT_OK);
            CHECK(rt_scene_add_triangle(s, rt_vec(Inf, 0, 5), rt_vec(1, 0, 5), rt_vec(0, 1, 5), mat, 0, NULL) != RT_OK);
            CHECK(rt_scene_add_sphere(s, rt_vec(0, 0, 5), NaN, mat, 0, NULL) != RT_OK);
            CHECK(rt_scene_add_sphere(s, rt_vec(0, 0, 5), -2, mat, 0, NULL) != RT_OK);
            CHECK(rt_scene_add_sphere(s, rt_vec(0, 0, 5), 0, mat, 0, NULL) != RT_OK);
            CHECK(rt_scene_add_plane(s, rt_vec(0, 0, 0), 5, mat, 0, NULL) != RT_OK);
            CHECK(rt_scene_add_triangle(s, rt_vec(0, 0, 5), rt_vec(1, 1, 5), rt_vec(2, 2, 5), mat, 0, NULL) != RT_OK);
        }
    }
    check_case(NULL);
    if (with_bad) {
        /* far, but finite (in double): valid or rejected, it must not disturb the BVH */
        rt_result r = rt_scene_add_sphere(s, rt_vec((rt_real)1e30, 0, 0), 1, mat, 0, NULL);
        CHECK(r == RT_OK || r == RT_ERROR_DEGENERATE);
        r = rt_scene_add_triangle(s, rt_vec(-(rt_real)1e30, 0, 0), rt_vec(-(rt_real)1e30, 1, 0), rt_vec(-(rt_real)1e30, 0, 1), mat, 0, NULL);
        CHECK(r == RT_OK || r == RT_ERROR_DEGENERATE);
    }
    l.position = rt_vec(5, 10, -5);
    CHECK_INT(rt_scene_add_light(s, &l, NULL), RT_OK);
    CHECK_INT(rt_scene_commit(s), RT_OK);
    return s;
}

static void bad_primitives_invisible(void)
{
    enum { IW = 48, IH = 36 };
    rt_scene *good = scatter_scene(0), *bad = scatter_scene(1);
    float *a = (float *)malloc(sizeof(float) * 3 * IW * IH), *b = (float *)malloc(sizeof(float) * 3 * IW * IH);
    rt_render_desc rd;
    rt_camera cam;
    rt_camera_desc cd;
    rt_scene_info info;
    int i, finite = 1, lit = 0;
    memset(&cd, 0, sizeof cd);
    cd.location = rt_vec(0, 0, -4);
    cd.look_at = rt_vec(0, 0, 5);
    cd.has_look_at = 1;
    cd.right = rt_vec((rt_real)(4.0 / 3), 0, 0);
    CHECK_INT(rt_camera_init(&cam, &cd), RT_OK);
    memset(&rd, 0, sizeof rd);
    rd.width = IW;
    rd.height = IH;
    rd.camera = &cam;
    rd.framebuffer = a;
    CHECK_INT(rt_render(good, &rd), RT_OK);
    rd.framebuffer = b;
    CHECK_INT(rt_render(bad, &rd), RT_OK);
    CHECK(memcmp(a, b, sizeof(float) * 3 * IW * IH) == 0);
    for (i = 0; i < 3 * IW * IH; i++) {
        if (!(b[i] - b[i] == 0)) finite = 0;
        if (a[i] > 0.1f) lit++;
    }
    CHECK(finite);
    CHECK(lit > IW * IH / 2);
    memset(&info, 0, sizeof info);
    CHECK_INT(rt_scene_get_info(bad, &info), RT_OK);
    CHECK(info.rejected >= 70);
    CHECK(info.features & RT_FEATURE_BVH);
    free(a);
    free(b);
    rt_scene_destroy(good);
    rt_scene_destroy(bad);
}

/* rays that are not rays: a miss (and the background), never a crash or a NaN */
static void bad_rays(void)
{
    rt_scene *s = scatter_scene(0);
    rt_context ctx;
    rt_hit h;
    rt_path path;
    rt_real NaN = nan_value(), Inf = inf_value();
    rt_ray rays[8];
    int i;
    rays[0] = make_ray(rt_vec(0, 0, -4), rt_vec(NaN, 0, 1), 0, TEST_TMAX);
    rays[1] = make_ray(rt_vec(NaN, 0, -4), rt_vec(0, 0, 1), 0, TEST_TMAX);
    rays[2] = make_ray(rt_vec(0, 0, -4), rt_vec(0, 0, 0), 0, TEST_TMAX);
    rays[3] = make_ray(rt_vec(0, Inf, -4), rt_vec(0, 0, 1), 0, TEST_TMAX);
    rays[4] = make_ray(rt_vec(0, 0, -4), rt_vec(0, 0, 1), 0, NaN);
    rays[5] = make_ray(rt_vec(0, 0, -4), rt_vec(0, 0, 1), NaN, TEST_TMAX);
    rays[6] = make_ray(rt_vec(0, 0, -4), rt_vec(Inf, 0, 1), 0, TEST_TMAX);
    rays[7] = make_ray(rt_vec(0, 0, -4), rt_vec(0, 0, 1), 5, 2); /* empty interval */
    make_context(&ctx, s);
    memset(&path, 0, sizeof path);
    path.weight = 1;
    for (i = 0; i < 8; i++) {
        rt_color c;
        check_case("ray %d", i);
        CHECK_INT(rt_intersect(&ctx, &rays[i], &h), 0);
        CHECK_INT(rt_occluded(&ctx, &rays[i]), 0);
        c = rt_trace(&ctx, &rays[i], &path);
        CHECK(c.r == 0 && c.g == 0 && c.b == 0); /* the (black) background */
    }
    check_case(NULL);
    rt_scene_destroy(s);
}

static void writers(void)
{
    char dir[512], path[600];
    float px[3 * 2 * 2] = { 0.1f, 0.2f, 0.3f, 1, 1, 1, 0, 0, 0, 0.5f, 0.5f, 0.5f };
    snprintf(dir, sizeof dir, "%s/rt_test_errors_XXXXXX", getenv("TMPDIR") && getenv("TMPDIR")[0] ? getenv("TMPDIR") : "/tmp");
    if (!CHECK(mkdtemp(dir) != NULL)) return;
    snprintf(path, sizeof path, "%s/x.ppm", dir);
    CHECK_INT(rt_write_ppm(NULL, px, 2, 2), RT_ERROR_INVALID_ARGUMENT);
    CHECK_INT(rt_write_pfm(NULL, px, 2, 2), RT_ERROR_INVALID_ARGUMENT);
    CHECK_INT(rt_write_ppm(path, NULL, 2, 2), RT_ERROR_INVALID_ARGUMENT);
    CHECK_INT(rt_write_ppm(path, px, 0, 2), RT_ERROR_INVALID_ARGUMENT);
    CHECK_INT(rt_write_pfm(path, px, 2, -1), RT_ERROR_INVALID_ARGUMENT);
    CHECK(access(path, F_OK) != 0);
    snprintf(path, sizeof path, "%s/missing/x.ppm", dir);
    CHECK_INT(rt_write_ppm(path, px, 2, 2), RT_ERROR_IO);
    snprintf(path, sizeof path, "%s/missing/x.pfm", dir);
    CHECK_INT(rt_write_pfm(path, px, 2, 2), RT_ERROR_IO);
    snprintf(path, sizeof path, "%s/x.pfm", dir);
    CHECK_INT(rt_write_pfm(path, px, 2, 2), RT_OK);
    CHECK(access(path, F_OK) == 0);
    CHECK(remove(path) == 0);
    CHECK(rmdir(dir) == 0); /* also: no stray temporary file was left */
}

/* A valid scene that asks for a deep ray tree: 20000 fully transmitting panes of ior 1 one
   behind the other. A see-through surface of ior 1 costs no trace level and leaves the
   ray's weight at 1 (POV-Ray 3.7 semantics), so nothing bounds the chain but the number of
   surfaces; a renderer that recurses once per surface runs out of stack (POV-Ray 3.7.0.10
   itself crashes on this scene). The pixel must be the background. The render runs in a
   child process, so that a crash is reported as a failed check. */
static int deep_see_through_child(void)
{
    enum { PANES = 20000 };
    rt_scene *s = NULL;
    rt_material m = rt_material_default();
    rt_settings g = rt_settings_default();
    rt_camera_desc cd;
    rt_camera cam;
    rt_render_desc rd;
    float fb[3] = { -1, -1, -1 };
    int i, id;
    /* 2: an API call failed; 3: a wrong pixel; a sanitizer or a crash: anything else */
    if (rt_scene_create(&s, NULL) != RT_OK) return 2;
    g.background = rt_rgb(0.2f, 0.4f, 0.6f);
    m.pigment.color[0] = rt_rgbft_rgb(1, 1, 1);
    m.pigment.color[0].t = 1;
    m.finish.ambient = rt_rgb(0, 0, 0);
    m.finish.diffuse = 0;
    if (rt_scene_set_settings(s, &g) != RT_OK || rt_scene_add_material(s, &m, &id) != RT_OK) return 2;
    for (i = 0; i < PANES; i++) {
        rt_real z = (rt_real)(1 + i * 0.001);
        if (rt_scene_add_triangle(s, rt_vec(-1, -1, z), rt_vec(1, -1, z), rt_vec(0, 1, z), id, 0, NULL) != RT_OK) return 2;
    }
    if (rt_scene_commit(s) != RT_OK) return 2;
    memset(&cd, 0, sizeof cd);
    cd.look_at = rt_vec(0, 0, 1);
    cd.has_look_at = 1;
    cd.right = rt_vec(1, 0, 0);
    if (rt_camera_init(&cam, &cd) != RT_OK) return 2;
    memset(&rd, 0, sizeof rd);
    rd.width = rd.height = 1;
    rd.camera = &cam;
    rd.framebuffer = fb;
    if (rt_render(s, &rd) != RT_OK) return 2;
    rt_scene_destroy(s);
    return fabsf(fb[0] - 0.2f) < 1e-6f && fabsf(fb[1] - 0.4f) < 1e-6f && fabsf(fb[2] - 0.6f) < 1e-6f ? 0 : 3;
}

static void deep_see_through(void)
{
    pid_t pid;
    int status = 0;
    fflush(stdout);
    pid = fork();
    if (!CHECK(pid >= 0)) return;
    if (pid == 0) _exit(deep_see_through_child());
    if (!CHECK(waitpid(pid, &status, 0) == pid)) return;
    if (WIFSIGNALED(status)) printf("deep see-through stack: the render died of signal %d\n", WTERMSIG(status));
    else if (WEXITSTATUS(status) == 3) printf("deep see-through stack: the pixel is not the background\n");
    else if (WEXITSTATUS(status) != 0) printf("deep see-through stack: the render exited with status %d\n", WEXITSTATUS(status));
    CHECK(WIFEXITED(status));
    CHECK_INT(WIFEXITED(status) ? WEXITSTATUS(status) : -1, 0);
}

static void version(void)
{
    char want[64];
    snprintf(want, sizeof want, "%d.%d.%d", RT_VERSION_MAJOR, RT_VERSION_MINOR, RT_VERSION_PATCH);
    CHECK(strcmp(RT_VERSION, want) == 0);
    CHECK(RT_VERSION_MAJOR >= 0 && RT_VERSION_MINOR >= 0 && RT_VERSION_PATCH >= 0);
}

int main(int argc, char **argv)
{
    check_init(argc, argv);
    RUN(result_strings);
    RUN(scene_calls);
    RUN(mesh_calls);
    RUN(material_out_of_range);
    RUN(render_calls);
    RUN(bad_primitives_invisible);
    RUN(bad_rays);
    RUN(writers);
    RUN(deep_see_through);
    RUN(version);
    return check_summary("errors");
}
