/* POV-Ray's antialiasing in rt.h (rt_render_desc.antialias): the same image through the
   library as through build/rt with the matching options, byte for byte, for methods 1 and 2
   with and without jitter, in a linear and a legacy-gamma scene and through a fisheye camera;
   the image whatever the split into rt_render calls; rt_sample_ex where the camera has no
   ray; the argument checks.

   build/rt must exist (make builds it first); RT_BIN names another. The byte comparison with
   build/rt needs this test built with build/rt's arithmetic (double, no fused multiply-add):
   elsewhere it is skipped and the rest still runs. */
#define _POSIX_C_SOURCE 200809L
#include "validate/pov/pov.h"
#include "rt.h"
#include "rt_image.h"
#include "check.h"

#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <unistd.h>

#if defined(RT_FLOAT) || defined(__FMA__)
#define SAME_AS_CLI 0
#else
#define SAME_AS_CLI 1
#endif

#define W 61                       /* not a multiple of the block sizes used */
#define H 45

static char tmpdir[600], rt_bin[1200];

/* a checkerboard, a mirror, a glass ball: edges of every kind, refraction inside */
static const char *scene_body =
    "camera { %s location <0, 2, -6> look_at <0, 0.8, 0> right x * image_width / image_height angle 60 }\n"
    "background { rgb <0.3, 0.5, 0.9> }\n"
    "light_source { <4, 10, -3> rgb 1 }\n"
    "plane { y, 0 pigment { checker rgb <1, 0.2, 0.1> rgb <1, 0.9, 0.2> } }\n"
    "sphere { <-1.2, 1, 0>, 1 pigment { rgb 0.8 } finish { reflection 0.7 phong 0.9 } }\n"
    "sphere { <1.1, 0.8, -0.8>, 0.8 pigment { rgbf <1, 1, 1, 0.95> } interior { ior 1.5 } }\n";

static void write_scene(const char *name, const char *head, const char *camera_type)
{
    char path[1200];
    FILE *f;
    snprintf(path, sizeof path, "%s/%s", tmpdir, name);
    f = fopen(path, "w");
    if (!CHECK(f != NULL)) return;
    fputs(head, f);
    fprintf(f, scene_body, camera_type);
    fclose(f);
}

static int load(const char *name, pov_scene *ps)
{
    char path[1200], err[1024];
    pov_options po = pov_options_default();
    po.image_width = W;
    po.image_height = H;
    snprintf(path, sizeof path, "%s/%s", tmpdir, name);
    if (!CHECK(pov_load(path, &po, ps, err, sizeof err) == 0)) {
        printf("  %s\n", err);
        return 0;
    }
    return CHECK_INT(rt_scene_commit(ps->scene), RT_OK);
}

static double to_linear(double v, void *user) { return pov_value_to_linear((const pov_scene *)user, v); }

/* build/rt's defaults, as a library caller spells them */
static rt_render_desc aa_desc(const pov_scene *ps, float *fb, int method, double threshold, int depth, int jitter,
                              double amount)
{
    rt_render_desc rd;
    memset(&rd, 0, sizeof rd);
    rd.width = W;
    rd.height = H;
    rd.camera = &ps->camera;
    rd.framebuffer = fb;
    rd.antialias.method = method;
    rd.antialias.threshold = (float)threshold;       /* build/rt keeps it as a float */
    rd.antialias.depth = depth;
    rd.antialias.jitter = jitter;
    rd.antialias.jitter_amount = amount;
    if (ps->gamma_mode != POV_GAMMA_LINEAR) {
        rd.antialias.to_linear = to_linear;
        rd.antialias.to_linear_user = (void *)ps;
    }
    return rd;
}

static int same_file(const char *a, const char *b)
{
    FILE *f = fopen(a, "rb"), *g = fopen(b, "rb");
    int same = f && g, c, d;
    while (same) {
        c = getc(f);
        d = getc(g);
        if (c != d) same = 0;
        if (c == EOF || d == EOF) break;
    }
    if (f) fclose(f);
    if (g) fclose(g);
    return same;
}

typedef struct aa_case {
    const char *args;              /* build/rt's options */
    int method, depth, jitter;
    double threshold, amount;
    int row0, row1;                /* +SR/+ER as rows from 0; 0, 0: all */
} aa_case;

static const aa_case cases[] = {
    {"+A0.3 +AM1 -J", 1, 3, 0, 0.3, 1, 0, 0},
    {"+A0.3 +AM1", 1, 3, 1, 0.3, 1, 0, 0},
    {"+A0.1 +AM1 +R2 +J0.6", 1, 2, 1, 0.1, 0.6, 0, 0},
    {"+A0.2 +AM2 +R3 -J", 2, 3, 0, 0.2, 1, 0, 0},
    {"+A0.2 +AM2 +R4 +J", 2, 4, 1, 0.2, 1, 0, 0},
    {"+A0.0 +AM2 +R2 +J0.5", 2, 2, 1, 0.0, 0.5, 0, 0},
    {"+A0.2 +AM1 +SR8 +ER40", 1, 3, 1, 0.2, 1, 7, 40},
};

/* The library's image, written as build/rt writes it, against build/rt's file */
static void test_same_as_cli(const char *scene)
{
    pov_scene ps;
    size_t k;
    float *fb = (float *)malloc(sizeof(float) * 3 * W * H);
    if (!CHECK(fb != NULL) || !load(scene, &ps)) { free(fb); return; }
    for (k = 0; k < sizeof cases / sizeof *cases; k++) {
        const aa_case *c = &cases[k];
        rt_render_desc rd = aa_desc(&ps, fb, c->method, c->threshold, c->depth, c->jitter, c->amount);
        char lib[1200], cli[1200], cmd[4000];
        rt_image_error err;
        memset(fb, 0, sizeof(float) * 3 * W * H);
        rd.antialias.rect_begin = c->row0;
        rd.antialias.rect_end = c->row1;
        rd.row_begin = c->row0;
        rd.row_end = c->row1;
        if (!CHECK_INT(rt_render(ps.scene, &rd), RT_OK)) continue;
        pov_to_linear(&ps, fb, (size_t)W * H);
        snprintf(lib, sizeof lib, "%s/lib.exr", tmpdir);
        snprintf(cli, sizeof cli, "%s/cli.exr", tmpdir);
        CHECK_INT(rt_image_write_exr(lib, fb, W, H, &err), RT_IMAGE_OK);
        snprintf(cmd, sizeof cmd, "'%s' +I'%s/%s' +O'%s' +FE +W%d +H%d -GA %s", rt_bin, tmpdir, scene, cli, W, H,
                 c->args);
        if (!CHECK(system(cmd) == 0)) continue;
        if (!CHECK(same_file(lib, cli))) printf("  %s %s: the library's image differs from build/rt's\n", scene, c->args);
        remove(lib);
        remove(cli);
    }
    pov_scene_free(&ps);
    free(fb);
}

/* Any split into rt_render calls gives the very same pixels; zero antialias is the old
   centre sample; more refinement takes more samples. */
static void test_splits(const char *scene)
{
    static const int methods[][3] = {{1, 3, 1}, {1, 2, 0}, {2, 3, 1}, {2, 4, 0}};
    pov_scene ps;
    size_t n = sizeof(float) * 3 * W * H, m;
    float *whole = (float *)calloc(1, n), *part = (float *)calloc(1, n);
    if (!CHECK(whole && part) || !load(scene, &ps)) { free(whole); free(part); return; }
    for (m = 0; m < sizeof methods / sizeof *methods; m++) {
        rt_render_desc rd = aa_desc(&ps, whole, methods[m][0], 0.2, methods[m][1], methods[m][2], 1);
        rt_stats st;
        int x, y, step = 5 + (int)m * 4;
        memset(&st, 0, sizeof st);
        rd.antialias.block_size = 16;
        rd.stats = &st;
        CHECK_INT(rt_render(ps.scene, &rd), RT_OK);
        CHECK(st.samples > (uint64_t)W * H);
        /* odd rectangles that cut the blocks, from the bottom right up */
        rd.framebuffer = part;
        rd.stats = NULL;
        for (y = H; y > 0; y -= step)
            for (x = W; x > 0; x -= 7) {
                rd.row_begin = y - step > 0 ? y - step : 0;
                rd.row_end = y;
                rd.col_begin = x - 7 > 0 ? x - 7 : 0;
                rd.col_end = x;
                CHECK_INT(rt_render(ps.scene, &rd), RT_OK);
            }
        if (!CHECK(memcmp(whole, part, n) == 0)) printf("  %s method %d: the split changed the image\n", scene, methods[m][0]);
        memset(part, 0, n);
    }
    {   /* off: one sample at each pixel centre, as rt_sample gives it */
        rt_render_desc rd = aa_desc(&ps, whole, 0, 0, 0, 0, 0);
        rt_context ctx;
        int x, y, same = 1;
        CHECK_INT(rt_render(ps.scene, &rd), RT_OK);
        rt_context_init(&ctx, ps.scene, &rd);
        for (y = 0; y < H; y++)
            for (x = 0; x < W; x++) {
                rt_color c = rt_sample(&ctx, x + 0.5, y + 0.5);
                const float *p = whole + ((size_t)y * W + x) * 3;
                same &= memcmp(&c.r, p, 4) == 0 && memcmp(&c.g, p + 1, 4) == 0 && memcmp(&c.b, p + 2, 4) == 0;
            }
        CHECK(same);
    }
    pov_scene_free(&ps);
    free(whole);
    free(part);
}

static void test_sample_ex(void)
{
    pov_scene ps;
    rt_render_desc rd;
    rt_context ctx;
    rt_sample_result s;
    if (!load("fisheye.pov", &ps)) return;
    memset(&rd, 0, sizeof rd);
    rd.width = W;
    rd.height = H;
    rd.camera = &ps.camera;
    rt_context_init(&ctx, ps.scene, &rd);
    s = rt_sample_ex(&ctx, 0.5, 0.5);          /* a corner, outside the fisheye's circle */
    CHECK_INT(s.has_ray, 0);
    CHECK(s.transmit == 1 && s.color.r == 0 && s.color.g == 0 && s.color.b == 0);
    CHECK_INT(ctx.stats.rays[RT_RAY_PRIMARY], 0);
    s = rt_sample_ex(&ctx, W / 2.0, H / 2.0);
    CHECK_INT(s.has_ray, 1);
    CHECK(s.transmit == 0 && s.color.r + s.color.g + s.color.b > 0);
    CHECK_INT(ctx.stats.rays[RT_RAY_PRIMARY], 1);
    CHECK_INT(ctx.stats.samples, 2);
    pov_scene_free(&ps);
}

static void test_errors(void)
{
    pov_scene ps;
    float *fb = (float *)calloc(3 * W * H, sizeof(float));
    rt_render_desc rd, base;
    if (!CHECK(fb != NULL) || !load("linear.pov", &ps)) { free(fb); return; }
    base = aa_desc(&ps, fb, 1, 0.3, 3, 1, 1);
    rd = base; rd.antialias.method = 3;         CHECK_INT(rt_render(ps.scene, &rd), RT_ERROR_INVALID_ARGUMENT);
    rd = base; rd.antialias.depth = 10;         CHECK_INT(rt_render(ps.scene, &rd), RT_ERROR_INVALID_ARGUMENT);
    rd = base; rd.antialias.jitter_amount = 2;  CHECK_INT(rt_render(ps.scene, &rd), RT_ERROR_INVALID_ARGUMENT);
    rd = base; rd.antialias.gamma = -1;         CHECK_INT(rt_render(ps.scene, &rd), RT_ERROR_INVALID_ARGUMENT);
    rd = base; rd.antialias.threshold = nan(""); CHECK_INT(rt_render(ps.scene, &rd), RT_ERROR_INVALID_ARGUMENT);
    rd = base; rd.antialias.block_size = -4;    CHECK_INT(rt_render(ps.scene, &rd), RT_ERROR_INVALID_ARGUMENT);
    rd = base; rd.antialias.rect_begin = 10; rd.antialias.rect_end = 5;
    CHECK_INT(rt_render(ps.scene, &rd), RT_ERROR_INVALID_ARGUMENT);
    rd = base; rd.antialias.rect_begin = 10; rd.antialias.rect_end = 20; rd.row_begin = 5; rd.row_end = 15;
    CHECK_INT(rt_render(ps.scene, &rd), RT_ERROR_INVALID_ARGUMENT);   /* rows outside the blocks */
    rd = base; rd.col_begin = 5; rd.col_end = W + 1;
    CHECK_INT(rt_render(ps.scene, &rd), RT_ERROR_INVALID_ARGUMENT);
    rd = base; rd.antialias.rect_begin = 10; rd.antialias.rect_end = 20; rd.row_begin = 12; rd.row_end = 20;
    CHECK_INT(rt_render(ps.scene, &rd), RT_OK);
    pov_scene_free(&ps);
    free(fb);
}

int main(void)
{
    const char *t = getenv("TMPDIR"), *bin = getenv("RT_BIN");
    char cwd[800];
    if (!getcwd(cwd, sizeof cwd)) return 1;
    if (bin && *bin) snprintf(rt_bin, sizeof rt_bin, "%s", bin);
    else snprintf(rt_bin, sizeof rt_bin, "%s/build/rt", cwd);
    snprintf(tmpdir, sizeof tmpdir, "%s/rt_test_aa_XXXXXX", t && *t ? t : "/tmp");
    if (!CHECK(mkdtemp(tmpdir) != NULL)) return check_summary("aa");
    write_scene("linear.pov", "#version 3.7;\nglobal_settings { assumed_gamma 1.0 }\n", "");
    write_scene("legacy.pov", "", "");                   /* no #version: POV-Ray's legacy gamma */
    write_scene("fisheye.pov", "#version 3.7;\nglobal_settings { assumed_gamma 1.0 }\n", "fisheye");
    test_splits("linear.pov");
    test_splits("fisheye.pov");
    test_sample_ex();
    test_errors();
    if (!SAME_AS_CLI) printf("the byte comparison with build/rt runs where this test computes as build/rt does\n");
    else if (!CHECK(access(rt_bin, X_OK) == 0)) printf("FAIL: %s is missing (make build/rt)\n", rt_bin);
    else {
        test_same_as_cli("linear.pov");
        test_same_as_cli("legacy.pov");
        test_same_as_cli("fisheye.pov");
    }
    {
        char cmd[800];
        snprintf(cmd, sizeof cmd, "rm -rf '%s'", tmpdir);
        CHECK(system(cmd) == 0);
    }
    return check_summary("aa");
}
