/* test_metrics.c - the validation metrics (validate/compare/metrics.c) against published check values.

   The expected numbers are those NVIDIA's flip-evaluator 1.7 and scikit-image 0.26 give on
   a synthetic pair of images defined by formula (the pair below); tests/metrics_ref.py
   compares with the packages themselves on more pairs. Tolerances: FLIP means 1e-5 and
   per-pixel values 1e-3 (the agreement FLIP's own implementations have with each other),
   SSIM 1e-6 (its luma is stored as float here). */
#include "check.h"
#include "validate/compare/metrics.c"

#include <float.h>
#include <stdlib.h>

enum { W = 48, H = 32, N = W * H };

typedef struct pair {
    float ref[N * 3], test[N * 3];     /* LDR */
    float ref_h[N * 3], test_h[N * 3]; /* HDR */
} pair;

/* ref: a red/green ramp over a blue checker; test: ref plus a fixed noise pattern and a
   pure-red 8x8 block. HDR: 8 ref^2, with a bright disc (50 in ref, 40 in test). */
static void make_pair(pair *p)
{
    int x, y, c;
    for (y = 0; y < H; y++) {
        for (x = 0; x < W; x++) {
            double r[3], noise = 0.08 * ((((x * 37 + y * 91) % 17) / 16.0) - 0.5);
            int disc = (x - 36) * (x - 36) + (y - 20) * (y - 20) < 16;
            r[0] = (x + 0.5) / W;
            r[1] = (y + 0.5) / H;
            r[2] = 0.25 + 0.5 * (((x / 8) + (y / 8)) % 2);
            for (c = 0; c < 3; c++) {
                size_t i = (size_t)(y * W + x) * 3 + c;
                double t = r[c] + noise, a, b;
                t = t < 0 ? 0 : (t > 1 ? 1 : t);
                if (y >= 10 && y <= 17 && x >= 30 && x <= 37) t = c == 0 ? 1.0 : 0.0;
                p->ref[i] = (float)r[c];
                p->test[i] = (float)t;
                a = p->ref[i];
                b = p->test[i];
                p->ref_h[i] = (float)(disc ? 50.0 : 8.0 * a * a);
                p->test_h[i] = (float)(disc ? 40.0 : 8.0 * b * b);
            }
        }
    }
}

typedef struct spot { int row, col; double v; } spot;

static void check_map(const float *err, const double expect[7], double mean_tol)
{
    static const int at[6][2] = {{0, 0}, {5, 5}, {12, 33}, {16, 24}, {31, 47}, {20, 36}};
    vm_flip_stats s;
    int i;
    CHECK_INT(vm_flip_pool(err, N, &s), 0);
    CHECK_NEAR(s.mean, expect[0], mean_tol);
    for (i = 0; i < 6; i++) CHECK_NEAR(err[at[i][0] * W + at[i][1]], expect[i + 1], 1e-3);
}

static void test_constants(void)
{
    vm_flip_setup s;
    double green[3] = {0, 1, 0}, blue[3] = {0, 0, 1}, lg[3], lb[3];
    CHECK_NEAR(vm_flip_default_ppd(), 67.0206433, 1e-6);
    CHECK_INT(vm_flip_init(&s, 4, 4, vm_flip_default_ppd()), 0);
    CHECK_INT(s.r, 10);
    CHECK_INT(s.rf, 9);
    CHECK_NEAR(s.cmax, 41.27609859, 1e-6);
    vm_flip_free(&s);
    CHECK_INT(vm_flip_init(&s, 4, 4, 30.0), 0);
    CHECK_INT(s.r, 5);
    CHECK_INT(s.rf, 4);
    vm_flip_free(&s);
    CHECK_NEAR(0.5 * VM_FLIP_W * vm_flip_default_ppd(), 2.7478464, 1e-6);
    vm_rgb_to_hunt_lab(green, lg);
    vm_rgb_to_hunt_lab(blue, lb);
    CHECK_NEAR(vm_hyab(lg, lb), 203.3016558, 2e-6);
}

static void test_flip_ldr(const pair *p)
{
    /* mean, then (0,0) (5,5) (12,33) (16,24) (31,47) (20,36) */
    static const double srgb67[7] = {0.08428505063, 0.08083361, 0.00810946, 0.68143445,
                                     0.03755319, 0.08840715, 0.15627401};
    static const double lin67[7] = {0.09118148685, 0.22093305, 0.02392823, 0.94283926,
                                    0.04493174, 0.05310228, 0.15732354};
    static const double srgb30[7] = {0.14162679017, 0.10961559, 0.07312453, 0.92776197,
                                     0.12067907, 0.17739077, 0.08975843};
    float *err = (float *)malloc(sizeof(float) * N), *q = (float *)malloc(sizeof(float) * N * 6);
    vm_flip_stats s;
    int i;
    if (!CHECK(err && q)) return;
    CHECK_INT(vm_flip_ldr(p->ref, p->test, W, H, vm_flip_default_ppd(), 1, err), 0);
    check_map(err, srgb67, 1e-5);
    vm_flip_pool(err, N, &s);
    CHECK_NEAR(s.max, 0.82370055, 1e-3);
    CHECK_INT(vm_flip_ldr(p->ref, p->test, W, H, vm_flip_default_ppd(), 0, err), 0);
    check_map(err, lin67, 1e-5);
    vm_flip_pool(err, N, &s);
    CHECK_NEAR(s.max, 0.97443044, 1e-3);
    CHECK_INT(vm_flip_ldr(p->ref, p->test, W, H, 30.0, 1, err), 0);
    check_map(err, srgb30, 1e-5);
    vm_flip_pool(err, N, &s);
    CHECK_NEAR(s.max, 0.96073961, 1e-3);

    CHECK_INT(vm_flip_ldr(p->ref, p->ref, W, H, vm_flip_default_ppd(), 1, err), 0);
    vm_flip_pool(err, N, &s);
    CHECK(s.mean == 0.0 && s.max == 0.0);

    /* The 8-bit quantised pair (= the PNG files) and the FLIP tool's pooled values on it. */
    for (i = 0; i < N * 3; i++) {
        q[i] = (float)(floor(255.0 * p->ref[i] + 0.5) / 255.0);
        q[N * 3 + i] = (float)(floor(255.0 * p->test[i] + 0.5) / 255.0);
    }
    CHECK_INT(vm_flip_ldr(q, q + N * 3, W, H, vm_flip_default_ppd(), 1, err), 0);
    vm_flip_pool(err, N, &s);
    CHECK_NEAR(s.mean, 0.08548399061, 1e-5);
    CHECK_NEAR(s.weighted_median, 0.199836, 1e-5);
    CHECK_NEAR(s.weighted_q1, 0.054894, 1e-5);
    CHECK_NEAR(s.weighted_q3, 0.605184, 1e-5);
    CHECK_NEAR(s.min, 0.007790, 1e-5);
    CHECK_NEAR(s.max, 0.822311, 1e-5);
    free(err);
    free(q);
}

static void test_flip_hdr(pair *p)
{
    static const double aces[7] = {0.11418855935, 0.17967536, 0.03917553, 0.97923911,
                                   0.03290230, 0.08519450, 0.15471651};
    static const double fixed[7] = {0.12503613532, 0.18107659, 0.07415849, 0.98400879,
                                    0.05723516, 0.08552004, 0.16853935};
    static const double hable[7] = {0.10805989057, 0.16572568, 0.03695042, 0.97899526,
                                    0.03244186, 0.06517828, 0.20225473};
    static const double reinhard[7] = {0.10100046545, 0.22698574, 0.06903719, 0.97657096,
                                       0.03704521, 0.03997564, 0.15944506};
    float *err = (float *)malloc(sizeof(float) * N), *emap = (float *)malloc(sizeof(float) * N);
    vm_exposures ex, given = {-3.0, 1.0, 5};
    vm_flip_stats s;
    int i;
    if (!CHECK(err && emap)) return;

    CHECK_INT(vm_flip_hdr_exposures(p->ref_h, W, H, VM_TONEMAP_ACES, &ex), 0);
    CHECK_NEAR(ex.start, -4.560559, 2e-6);
    CHECK_NEAR(ex.stop, -0.058085, 2e-6);
    CHECK_INT(ex.count, 5);
    CHECK_NEAR(log2(2.1188723 / 50.0), ex.start, 1e-6); /* ACES maps 2.1188723 to 0.85 */
    CHECK_INT(vm_flip_hdr(p->ref_h, p->test_h, W, H, vm_flip_default_ppd(), VM_TONEMAP_ACES,
                          NULL, err, emap), 0);
    check_map(err, aces, 1e-5);
    vm_flip_pool(err, N, &s);
    CHECK_NEAR(s.max, 0.98417580, 1e-3);
    for (i = 0; i < N; i++)
        if (!(emap[i] >= 0.0f && emap[i] <= 1.0f)) break;
    CHECK_INT(i, N);

    CHECK_INT(vm_flip_hdr(p->ref_h, p->test_h, W, H, vm_flip_default_ppd(), VM_TONEMAP_ACES,
                          &given, err, NULL), 0);
    check_map(err, fixed, 1e-5);

    CHECK_INT(vm_flip_hdr_exposures(p->ref_h, W, H, VM_TONEMAP_HABLE, &ex), 0);
    CHECK_NEAR(ex.start, -3.998731, 2e-6);
    CHECK_NEAR(ex.stop, 0.503743, 2e-6);
    CHECK_INT(vm_flip_hdr(p->ref_h, p->test_h, W, H, vm_flip_default_ppd(), VM_TONEMAP_HABLE,
                          NULL, err, NULL), 0);
    check_map(err, hable, 1e-5);

    CHECK_INT(vm_flip_hdr_exposures(p->ref_h, W, H, VM_TONEMAP_REINHARD, &ex), 0);
    CHECK_NEAR(ex.start, -3.141356, 2e-6);
    CHECK_NEAR(ex.stop, 1.361118, 2e-6);
    CHECK_INT(vm_flip_hdr(p->ref_h, p->test_h, W, H, vm_flip_default_ppd(),
                          VM_TONEMAP_REINHARD, NULL, err, NULL), 0);
    check_map(err, reinhard, 1e-5);

    /* A reference that is mostly black: the median is clamped to FLT_EPSILON. */
    for (i = 0; i < 20 * W * 3; i++) p->ref_h[i] = p->test_h[i] = 0.0f;
    CHECK_INT(vm_flip_hdr_exposures(p->ref_h, W, H, VM_TONEMAP_ACES, &ex), 0);
    CHECK_NEAR(ex.stop, 24.083298, 2e-6);
    CHECK_INT(ex.count, 29);
    CHECK_INT(vm_flip_hdr(p->ref_h, p->test_h, W, H, vm_flip_default_ppd(), VM_TONEMAP_ACES,
                          NULL, err, NULL), 0);
    vm_flip_pool(err, N, &s);
    CHECK_NEAR(s.mean, 0.03051059879, 1e-5);
    CHECK_NEAR(s.max, 0.54894435, 1e-3);

    /* NaN, infinity and negative values count as black. */
    p->test_h[0] = NAN;
    p->test_h[1] = INFINITY;
    p->test_h[2] = -5.0f;
    CHECK_INT(vm_flip_hdr(p->ref_h, p->test_h, W, H, vm_flip_default_ppd(), VM_TONEMAP_ACES,
                          NULL, err, NULL), 0);
    CHECK(err[0] >= 0.0f && err[0] <= 1.0f);
    free(err);
    free(emap);
}

static void test_ssim_and_errors(const pair *p)
{
    float *la = (float *)malloc(sizeof(float) * N), *lb = (float *)malloc(sizeof(float) * N);
    double ssim, rel, trim;
    vm_error_stats e;
    int i;
    if (!CHECK(la && lb)) return;
    /* scikit-image's luma SSIM with Wang's settings (Gaussian, population covariance) */
    for (i = 0; i < N; i++) {
        la[i] = (float)(0.2126 * (double)p->ref[3 * i] + 0.7152 * (double)p->ref[3 * i + 1] +
                        0.0722 * (double)p->ref[3 * i + 2]);
        lb[i] = (float)(0.2126 * (double)p->test[3 * i] + 0.7152 * (double)p->test[3 * i + 1] +
                        0.0722 * (double)p->test[3 * i + 2]);
    }
    CHECK_INT(vm_ssim(la, lb, W, H, &ssim), 0);
    CHECK_NEAR(ssim, 0.7095520333202289, 1e-6);
    CHECK_INT(vm_ssim(la, la, W, H, &ssim), 0);
    CHECK_NEAR(ssim, 1.0, 1e-12);
    CHECK_INT(vm_ssim(la, lb, 10, 40, &ssim), 0); /* narrower than the window */
    CHECK(isnan(ssim));

    vm_error(p->ref, p->test, N, &e);
    CHECK_NEAR(e.mse, 0.009717829249575156, 1e-12);
    CHECK_NEAR(e.rmse, 0.09857905076422249, 1e-11);
    CHECK_NEAR(vm_psnr(e.mse), 20.12430736124914, 1e-9);
    CHECK(isinf(vm_psnr(0.0)));
    /* the largest difference is in the red block: 1 - ref blue (0.75) */
    CHECK_NEAR(e.max_abs, 0.75, 1e-6);
    vm_error(p->ref_h, p->test_h, N, &e);
    CHECK_NEAR(e.mse, 3.396927582360907, 1e-9);
    CHECK_INT(vm_relmse(p->ref_h, p->test_h, N, &rel, &trim), 0);
    CHECK_NEAR(rel, 0.06260490644171256, 1e-12);
    CHECK(trim < rel); /* the trimmed mean drops the 4 largest of 4608 values */

    free(la);
    free(lb);
}

static void test_relmse_trim(void)
{
    /* 334 pixels = 1002 values: floor(1.002) = 1 value dropped, the one outlier */
    float r[334 * 3], t[334 * 3];
    double rel, trim;
    int i;
    for (i = 0; i < 334 * 3; i++) {
        r[i] = 1.0f;
        t[i] = 1.1f;
    }
    t[500] = 11.0f;
    CHECK_INT(vm_relmse(r, t, 334, &rel, &trim), 0);
    CHECK_NEAR(trim, (double)(1.1f - 1.0f) * (double)(1.1f - 1.0f) / 1.01, 1e-12);
    CHECK_NEAR(rel, (1001.0 * trim + 100.0 / 1.01) / 1002.0, 1e-12);
}

static void test_half(void)
{
    CHECK_INT(vm_float_to_half(1.0f), 0x3c00);
    CHECK_INT(vm_float_to_half(-2.0f), 0xc000);
    CHECK_INT(vm_float_to_half(0.5f), 0x3800);
    CHECK_INT(vm_float_to_half(65504.0f), 0x7bff);
    CHECK_INT(vm_float_to_half(65519.0f), 0x7bff);
    CHECK_INT(vm_float_to_half(65520.0f), 0x7c00);
    CHECK_INT(vm_float_to_half(INFINITY), 0x7c00);
    CHECK_INT(vm_float_to_half(ldexpf(1.0f, -14)), 0x0400);  /* smallest normal */
    CHECK_INT(vm_float_to_half(ldexpf(1.0f, -24)), 0x0001);  /* smallest subnormal */
    CHECK_INT(vm_float_to_half(ldexpf(1.0f, -25)), 0x0000);  /* a tie: to even */
    CHECK_INT(vm_float_to_half(ldexpf(3.0f, -25)), 0x0002);  /* a tie: to even */
    CHECK_INT(vm_float_to_half(ldexpf(1.0f, -26)), 0x0000);
    CHECK_INT(vm_float_to_half(1.0f + ldexpf(1.0f, -11)), 0x3c00);      /* tie, even */
    CHECK_INT(vm_float_to_half(1.0f + ldexpf(3.0f, -11)), 0x3c02);      /* tie, even */
    CHECK_INT(vm_float_to_half(1.0f + ldexpf(1.0f, -11) + ldexpf(1.0f, -20)), 0x3c01);
    CHECK_INT(vm_float_to_half(2047.5f), 0x6800);  /* 2048 */
    CHECK_INT(vm_float_to_half(ldexpf(1023.0f, -24) + ldexpf(1.0f, -25)), 0x0400); /* carry */
    CHECK((vm_float_to_half(NAN) & 0x7c00u) == 0x7c00u && (vm_float_to_half(NAN) & 0x3ffu));
    CHECK_INT(vm_half_steps(1.0f, 1.0f + ldexpf(1.0f, -10)), 1);
    CHECK_INT(vm_half_steps(1.0f, 1.0f + ldexpf(1.0f, -12)), 0);
    CHECK_INT(vm_half_steps(0.0f, -0.0f), 0);
    CHECK_INT(vm_half_steps(-ldexpf(1.0f, -24), ldexpf(1.0f, -24)), 2);
    CHECK_INT(vm_half_steps(1.0f, 2.0f), 1024);
    {
        float a[6] = {1, 1, 1, 0.5f, 0.5f, 0.5f};
        float b[6] = {1, 1, 1.003f, 0.5f, 0.5f, 0.5005f}; /* 3 steps; 1 step */
        CHECK_NEAR(vm_frac_within_half_steps(a, b, 2, 1), 0.5, 0);
        CHECK_NEAR(vm_frac_within_half_steps(a, b, 2, 3), 1.0, 0);
        CHECK_NEAR(vm_frac_within_abs(a, b, 2, 0.0006), 0.5, 0);
    }
}

static void test_misc(void)
{
    float rgb[6] = {NAN, 0.5f, 0.5f, 1.0f, 1.0f, 1.0f}, m[3];
    double prev = -1.0;
    int i, sorted = 1;
    /* POV-Ray's 8-bit sRGB: 0.5 -> 188, 0.2 -> 124, 0.0031308 -> 10 */
    CHECK_NEAR(vm_srgb_encode_8bit(0.5f) * 255.0f, 188.0, 1e-4);
    CHECK_NEAR(vm_srgb_encode_8bit(0.2f) * 255.0f, 124.0, 1e-4);
    CHECK_NEAR(vm_srgb_encode_8bit(0.0031308f) * 255.0f, 10.0, 1e-4);
    CHECK_NEAR(vm_srgb_encode_8bit(2.0f), 1.0, 0);
    CHECK_NEAR(vm_srgb_encode_8bit(-1.0f), 0.0, 0);
    CHECK_NEAR(vm_srgb_decode(vm_srgb_encode(0.3)), 0.3, 1e-12);
    CHECK_INT(vm_count_nonfinite(rgb, 2, 1), 1);
    CHECK(rgb[0] == 0.0f);
    CHECK_INT(vm_count_nonfinite(rgb, 2, 0), 0);
    vm_magma(0.0, m);
    CHECK_NEAR(m[0], 0.001462, 1e-6);
    CHECK_NEAR(m[2], 0.013866, 1e-6);
    vm_magma(1.0, m);
    CHECK_NEAR(m[0], 0.987053, 1e-6);
    CHECK_NEAR(m[2], 0.749504, 1e-6);
    /* magma's lightness rises monotonically */
    for (i = 0; i <= 255; i++) {
        double l;
        vm_magma(i / 255.0, m);
        l = 0.2126 * m[0] + 0.7152 * m[1] + 0.0722 * m[2];
        if (l < prev) sorted = 0;
        prev = l;
    }
    CHECK(sorted);
    vm_diverging(0.0, m);
    CHECK(m[0] == m[2]);
    vm_diverging(-1.0, m);
    CHECK(m[2] > m[0]);
    vm_diverging(1.0, m);
    CHECK(m[0] > m[2]);
    {
        /* pooling: 100 values 0.01 .. 1.00 */
        float v[100];
        vm_flip_stats s;
        for (i = 0; i < 100; i++) v[i] = (float)(i + 1) / 100.0f;
        CHECK_INT(vm_flip_pool(v, 100, &s), 0);
        CHECK_NEAR(s.mean, 0.505, 1e-6);
        CHECK_NEAR(s.p99, 0.99, 1e-6);
        CHECK_NEAR(s.frac_above_half, 0.5, 0);
        /* the running sum k(k+1)/2 first exceeds half of 5050 at k = 71 */
        CHECK_NEAR(s.weighted_median, 0.71, 1e-6);
    }
}

int main(int argc, char **argv)
{
    pair *p = (pair *)malloc(sizeof *p);
    check_init(argc, argv);
    if (!CHECK(p != NULL)) return check_summary("test_metrics");
    make_pair(p);
    RUN(test_constants);
    RUN_CALL(test_flip_ldr(p));
    RUN_CALL(test_flip_hdr(p));
    make_pair(p);
    RUN_CALL(test_ssim_and_errors(p));
    RUN(test_relmse_trim);
    RUN(test_half);
    RUN(test_misc);
    free(p);
    return check_summary("test_metrics");
}
