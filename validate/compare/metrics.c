/* metrics.c - see metrics.h. All arithmetic is in double; inputs and maps are float. */
#include "metrics.h"

#include <float.h>
#include <math.h>
#include <stdint.h>
#include <stdlib.h>
#include <string.h>

#define VM_PI 3.14159265358979323846

/* ---- colour spaces ---- */

/* Linear sRGB to XYZ (D65), the exact fractions of the sRGB primaries; the inverse is the
   customary 9-decimal matrix, as FLIP's description specifies (it is not the exact
   inverse, and the difference is part of the metric). */
static const double vm_rgb2xyz[9] = {
    10135552.0 / 24577794.0, 8788810.0 / 24577794.0, 4435075.0 / 24577794.0,
    2613072.0 / 12288897.0, 8788810.0 / 12288897.0, 887015.0 / 12288897.0,
    1425312.0 / 73733382.0, 8788810.0 / 73733382.0, 70074185.0 / 73733382.0};
static const double vm_xyz2rgb[9] = {
    3.241003275, -1.537398934, -0.498615861,
    -0.969224334, 1.875930071, 0.041554224,
    0.055639423, -0.204011202, 1.057148933};
static const double vm_white_x = 0.950428545, vm_white_z = 1.088900371;

static void vm_mat3(const double m[9], const double in[3], double out[3])
{
    out[0] = m[0] * in[0] + m[1] * in[1] + m[2] * in[2];
    out[1] = m[3] * in[0] + m[4] * in[1] + m[5] * in[2];
    out[2] = m[6] * in[0] + m[7] * in[1] + m[8] * in[2];
}

static double vm_clamp01(double v) { return v < 0.0 ? 0.0 : (v > 1.0 ? 1.0 : v); }

double vm_srgb_encode(double x)
{
    return x <= 0.0031308 ? 12.92 * x : 1.055 * pow(x, 1.0 / 2.4) - 0.055;
}

double vm_srgb_decode(double c)
{
    return c <= 0.04045 ? c / 12.92 : pow((c + 0.055) / 1.055, 2.4);
}

float vm_srgb_encode_8bit(float linear)
{
    double x = linear;
    if (!(x > 0.0)) x = 0.0; /* NaN too */
    if (x > 1.0) x = 1.0;
    return (float)(floor(255.0 * vm_srgb_encode(x) + 0.5) / 255.0);
}

static double vm_lab_f(double t)
{
    const double d = 6.0 / 29.0;
    return t > d * d * d ? cbrt(t) : t / (3.0 * d * d) + 4.0 / 29.0;
}

/* Linear RGB in [0, 1] to Hunt-adjusted CIELAB (L, 0.01 L a, 0.01 L b). */
static void vm_rgb_to_hunt_lab(const double rgb[3], double lab[3])
{
    double xyz[3], fx, fy, fz, l;
    vm_mat3(vm_rgb2xyz, rgb, xyz);
    fx = vm_lab_f(xyz[0] / vm_white_x);
    fy = vm_lab_f(xyz[1]);
    fz = vm_lab_f(xyz[2] / vm_white_z);
    l = 116.0 * fy - 16.0;
    lab[0] = l;
    lab[1] = 0.01 * l * 500.0 * (fx - fy);
    lab[2] = 0.01 * l * 200.0 * (fy - fz);
}

static double vm_hyab(const double a[3], const double b[3])
{
    double da = a[1] - b[1], db = a[2] - b[2];
    return fabs(a[0] - b[0]) + sqrt(da * da + db * db);
}

/* ---- FLIP ---- */

#define VM_FLIP_QC 0.7
#define VM_FLIP_PC 0.4
#define VM_FLIP_PT 0.95
#define VM_FLIP_W 0.082
#define VM_FLIP_QF 0.5

double vm_flip_default_ppd(void) { return 0.7 * (3840.0 / 0.7) * VM_PI / 180.0; }

typedef struct vm_flip_setup {
    int r, rf;                 /* radii of the CSF and the feature kernels */
    double *g_y, *g_cx;        /* CSF, achromatic and red-green: one normalised Gaussian each */
    double *h1, *h2;           /* CSF, blue-yellow: two Gaussians (sum of two separable passes) */
    double *fg, *fd, *fs;      /* feature detectors: Gaussian, first and second derivative */
    double cmax;               /* the largest colour difference, green against blue */
    int width, height;
    size_t n;
    double *buf;               /* the work planes below, one allocation */
    double *yy, *cx, *cz, *yhat, *tmp, *f0, *f1, *f2, *f3;
} vm_flip_setup;

/* The CSF of one channel: a1 sqrt(pi/b1) exp(-pi^2 x^2 / b1), x in degrees. */
static void vm_csf_kernel(double *k, int r, double ppd, double a, double b, int take_sqrt)
{
    int i;
    for (i = -r; i <= r; i++) {
        double x = i / ppd;
        double amp = a * sqrt(VM_PI / b);
        k[i + r] = (take_sqrt ? sqrt(amp) : amp) * exp(-VM_PI * VM_PI * x * x / b);
    }
}

static void vm_normalise(double *k, int len)
{
    double s = 0.0;
    int i;
    for (i = 0; i < len; i++) s += k[i];
    for (i = 0; i < len; i++) k[i] /= s;
}

/* Positive weights sum to +1, negative ones to -1. */
static void vm_normalise_signed(double *k, int len)
{
    double pos = 0.0, neg = 0.0;
    int i;
    for (i = 0; i < len; i++) {
        if (k[i] > 0.0) pos += k[i];
        else neg -= k[i];
    }
    for (i = 0; i < len; i++) {
        if (k[i] > 0.0) k[i] /= pos;
        else if (k[i] < 0.0) k[i] /= neg;
    }
}

static void vm_flip_free(vm_flip_setup *s)
{
    free(s->g_y);
    free(s->buf);
    memset(s, 0, sizeof *s);
}

static int vm_flip_init(vm_flip_setup *s, int width, int height, double ppd)
{
    const double bmax = 0.04;
    double sigma, s1, s2, green[3] = {0, 1, 0}, blue[3] = {0, 0, 1}, lg[3], lb[3];
    int i, len, lenf;
    memset(s, 0, sizeof *s);
    s->r = (int)ceil(3.0 * sqrt(bmax / (2.0 * VM_PI * VM_PI)) * ppd);
    sigma = 0.5 * VM_FLIP_W * ppd;
    s->rf = (int)ceil(3.0 * sigma);
    len = 2 * s->r + 1;
    lenf = 2 * s->rf + 1;
    s->g_y = (double *)malloc(sizeof(double) * (size_t)(4 * len + 3 * lenf));
    s->width = width;
    s->height = height;
    s->n = (size_t)width * (size_t)height;
    s->buf = (double *)malloc(sizeof(double) * s->n * 9);
    if (!s->g_y || !s->buf) {
        vm_flip_free(s);
        return -1;
    }
    s->g_cx = s->g_y + len;
    s->h1 = s->g_cx + len;
    s->h2 = s->h1 + len;
    s->fg = s->h2 + len;
    s->fd = s->fg + lenf;
    s->fs = s->fd + lenf;
    vm_csf_kernel(s->g_y, s->r, ppd, 1.0, 0.0047, 0);
    vm_csf_kernel(s->g_cx, s->r, ppd, 1.0, 0.0053, 0);
    vm_normalise(s->g_y, len);
    vm_normalise(s->g_cx, len);
    vm_csf_kernel(s->h1, s->r, ppd, 34.1, 0.04, 1);
    vm_csf_kernel(s->h2, s->r, ppd, 13.5, 0.025, 1);
    for (s1 = s2 = 0.0, i = 0; i < len; i++) {
        s1 += s->h1[i];
        s2 += s->h2[i];
    }
    s1 = 1.0 / sqrt(s1 * s1 + s2 * s2); /* the 2-D kernel h1h1' + h2h2' then sums to 1 */
    for (i = 0; i < len; i++) {
        s->h1[i] *= s1;
        s->h2[i] *= s1;
    }
    for (i = -s->rf; i <= s->rf; i++) {
        double g = exp(-(double)(i * i) / (2.0 * sigma * sigma));
        s->fg[i + s->rf] = g;
        s->fd[i + s->rf] = -i * g;
        s->fs[i + s->rf] = ((double)(i * i) / (sigma * sigma) - 1.0) * g;
    }
    vm_normalise(s->fg, lenf);
    vm_normalise_signed(s->fd, lenf);
    vm_normalise_signed(s->fs, lenf);
    vm_rgb_to_hunt_lab(green, lg);
    vm_rgb_to_hunt_lab(blue, lb);
    s->cmax = pow(vm_hyab(lg, lb), VM_FLIP_QC);
    s->yy = s->buf;
    s->cx = s->yy + s->n;
    s->cz = s->cx + s->n;
    s->yhat = s->cz + s->n;
    s->tmp = s->yhat + s->n;
    s->f0 = s->tmp + s->n;
    s->f1 = s->f0 + s->n;
    s->f2 = s->f1 + s->n;
    s->f3 = s->f2 + s->n;
    return 0;
}

static int vm_clampi(int v, int hi) { return v < 0 ? 0 : (v > hi ? hi : v); }

/* dst = (kx along x, then ky along y) correlated with src, edges clamped. */
static void vm_sep_filter(const vm_flip_setup *s, const double *src, double *dst,
                          const double *kx, const double *ky, int r)
{
    int w = s->width, h = s->height, x, y, i;
    double *tmp = s->tmp;
    for (y = 0; y < h; y++) {
        const double *row = src + (size_t)y * w;
        for (x = 0; x < w; x++) {
            double acc = 0.0;
            if (x >= r && x + r < w) {
                for (i = -r; i <= r; i++) acc += kx[i + r] * row[x + i];
            } else {
                for (i = -r; i <= r; i++) acc += kx[i + r] * row[vm_clampi(x + i, w - 1)];
            }
            tmp[(size_t)y * w + x] = acc;
        }
    }
    for (y = 0; y < h; y++) {
        for (x = 0; x < w; x++) dst[(size_t)y * w + x] = 0.0;
        for (i = -r; i <= r; i++) {
            const double *row = tmp + (size_t)vm_clampi(y + i, h - 1) * w;
            double k = ky[i + r];
            double *out = dst + (size_t)y * w;
            for (x = 0; x < w; x++) out[x] += k * row[x];
        }
    }
}

/* One image through FLIP's per-image steps: the CSF-filtered colour as Hunt-adjusted Lab
   (lab, 3 per pixel) and the edge and point feature magnitudes. rgb is linear, clamped. */
static void vm_flip_image(vm_flip_setup *s, const float *rgb, double *lab, double *edge,
                          double *point)
{
    size_t p, n = s->n;
    for (p = 0; p < n; p++) {
        double c[3], xyz[3];
        c[0] = rgb[3 * p];
        c[1] = rgb[3 * p + 1];
        c[2] = rgb[3 * p + 2];
        vm_mat3(vm_rgb2xyz, c, xyz);
        s->yy[p] = 116.0 * xyz[1] - 16.0;
        s->cx[p] = 500.0 * (xyz[0] / vm_white_x - xyz[1]);
        s->cz[p] = 200.0 * (xyz[1] - xyz[2] / vm_white_z);
        s->yhat[p] = xyz[1]; /* (Yy + 16) / 116 */
    }
    vm_sep_filter(s, s->yy, s->f0, s->g_y, s->g_y, s->r);
    vm_sep_filter(s, s->cx, s->f1, s->g_cx, s->g_cx, s->r);
    vm_sep_filter(s, s->cz, s->f2, s->h1, s->h1, s->r);
    vm_sep_filter(s, s->cz, s->f3, s->h2, s->h2, s->r);
    for (p = 0; p < n; p++) {
        double yp = (s->f0[p] + 16.0) / 116.0, xyz[3], c[3];
        xyz[0] = (yp + s->f1[p] / 500.0) * vm_white_x;
        xyz[1] = yp;
        xyz[2] = (yp - (s->f2[p] + s->f3[p]) / 200.0) * vm_white_z;
        vm_mat3(vm_xyz2rgb, xyz, c);
        c[0] = vm_clamp01(c[0]);
        c[1] = vm_clamp01(c[1]);
        c[2] = vm_clamp01(c[2]);
        vm_rgb_to_hunt_lab(c, lab + 3 * p);
    }
    vm_sep_filter(s, s->yhat, s->f0, s->fd, s->fg, s->rf);
    vm_sep_filter(s, s->yhat, s->f1, s->fg, s->fd, s->rf);
    vm_sep_filter(s, s->yhat, s->f2, s->fs, s->fg, s->rf);
    vm_sep_filter(s, s->yhat, s->f3, s->fg, s->fs, s->rf);
    for (p = 0; p < n; p++) {
        edge[p] = sqrt(s->f0[p] * s->f0[p] + s->f1[p] * s->f1[p]);
        point[p] = sqrt(s->f2[p] * s->f2[p] + s->f3[p] * s->f3[p]);
    }
}

static double vm_flip_pixel(const vm_flip_setup *s, const double *lab_r, const double *lab_t,
                            double edge_r, double edge_t, double point_r, double point_t)
{
    double pccmax = VM_FLIP_PC * s->cmax, de, dc, df;
    de = pow(vm_hyab(lab_r, lab_t), VM_FLIP_QC);
    if (de < pccmax) dc = de * VM_FLIP_PT / pccmax;
    else dc = VM_FLIP_PT + (de - pccmax) / (s->cmax - pccmax) * (1.0 - VM_FLIP_PT);
    df = fabs(edge_r - edge_t);
    if (fabs(point_r - point_t) > df) df = fabs(point_r - point_t);
    df = pow(df / sqrt(2.0), VM_FLIP_QF);
    return pow(dc, 1.0 - df);
}

/* FLIP of two linear images already clamped to [0, 1]; the per-pixel value goes to err, or,
   with keep_max, raises err where larger (and then records pass in exposure_map). */
typedef struct vm_flip_work {
    double *lab_r, *lab_t, *e_r, *e_t, *p_r, *p_t;
} vm_flip_work;

static int vm_work_alloc(vm_flip_work *w, size_t n)
{
    w->lab_r = (double *)malloc(sizeof(double) * n * 10);
    if (!w->lab_r) return -1;
    w->lab_t = w->lab_r + 3 * n;
    w->e_r = w->lab_t + 3 * n;
    w->e_t = w->e_r + n;
    w->p_r = w->e_t + n;
    w->p_t = w->p_r + n;
    return 0;
}

static void vm_flip_pass(vm_flip_setup *s, vm_flip_work *w, const float *ref,
                         const float *test, float *err, int keep_max, float *exposure_map,
                         float pass)
{
    size_t p;
    vm_flip_image(s, ref, w->lab_r, w->e_r, w->p_r);
    vm_flip_image(s, test, w->lab_t, w->e_t, w->p_t);
    for (p = 0; p < s->n; p++) {
        float v = (float)vm_flip_pixel(s, w->lab_r + 3 * p, w->lab_t + 3 * p, w->e_r[p],
                                       w->e_t[p], w->p_r[p], w->p_t[p]);
        if (!keep_max) err[p] = v;
        else if (v > err[p]) {
            err[p] = v;
            if (exposure_map) exposure_map[p] = pass;
        }
    }
}

static void vm_prepare_ldr(const float *in, float *out, size_t n3, int srgb)
{
    size_t i;
    for (i = 0; i < n3; i++) {
        double v = in[i];
        if (!isfinite(v)) v = 0.0;
        if (srgb) v = vm_srgb_decode(vm_clamp01(v));
        out[i] = (float)vm_clamp01(v);
    }
}

int vm_flip_ldr(const float *ref, const float *test, int width, int height, double ppd,
                int srgb, float *err)
{
    vm_flip_setup s;
    vm_flip_work w;
    size_t n3 = (size_t)width * (size_t)height * 3;
    float *r = (float *)malloc(sizeof(float) * n3 * 2);
    if (!r || vm_flip_init(&s, width, height, ppd) != 0) {
        free(r);
        return -1;
    }
    if (vm_work_alloc(&w, s.n) != 0) {
        free(r);
        vm_flip_free(&s);
        return -1;
    }
    vm_prepare_ldr(ref, r, n3, srgb);
    vm_prepare_ldr(test, r + n3, n3, srgb);
    vm_flip_pass(&s, &w, r, r + n3, err, 0, NULL, 0.0f);
    free(w.lab_r);
    free(r);
    vm_flip_free(&s);
    return 0;
}

/* ---- HDR-FLIP ---- */

typedef struct vm_tm_coeffs { double c[6]; } vm_tm_coeffs;

static vm_tm_coeffs vm_tonemap_coeffs(vm_tonemapper tm)
{
    /* ACES: Narkowicz's fit with its 0.6 pre-exposure folded into the coefficients. The
       luminance-based Reinhard uses x / (1 + x) for the exposure range. */
    vm_tm_coeffs aces = {{0.6 * 0.6 * 2.51, 0.6 * 0.03, 0.0, 0.6 * 0.6 * 2.43, 0.6 * 0.59, 0.14}};
    vm_tm_coeffs hable = {{0.231683, 0.013791, 0.0, 0.18, 0.3, 0.018}};
    vm_tm_coeffs reinhard = {{0.0, 1.0, 0.0, 0.0, 1.0, 1.0}};
    return tm == VM_TONEMAP_HABLE ? hable : (tm == VM_TONEMAP_REINHARD ? reinhard : aces);
}

static double vm_hdr_value(float v)
{
    return (isfinite(v) && v > 0.0f) ? (double)v : 0.0;
}

static double vm_lum(const float *p)
{
    return 0.2126 * vm_hdr_value(p[0]) + 0.7152 * vm_hdr_value(p[1]) +
           0.0722 * vm_hdr_value(p[2]);
}

static int vm_cmp_double(const void *a, const void *b)
{
    double x = *(const double *)a, y = *(const double *)b;
    return x < y ? -1 : (x > y ? 1 : 0);
}

static int vm_cmp_float(const void *a, const void *b)
{
    float x = *(const float *)a, y = *(const float *)b;
    return x < y ? -1 : (x > y ? 1 : 0);
}

int vm_flip_hdr_exposures(const float *ref, int width, int height, vm_tonemapper tm,
                          vm_exposures *out)
{
    vm_tm_coeffs k = vm_tonemap_coeffs(tm);
    const double t = 0.85;
    double a = k.c[0] - t * k.c[3], b = k.c[1] - t * k.c[4], c = k.c[2] - t * k.c[5];
    double xmax, ymax = 0.0, ymed;
    size_t n = (size_t)width * (size_t)height, i;
    double *lum = (double *)malloc(sizeof(double) * (n ? n : 1));
    if (!lum) return -1;
    xmax = a == 0.0 ? -c / b : (-b + sqrt(b * b - 4.0 * a * c)) / (2.0 * a);
    if (a < 0.0) xmax = (-b - sqrt(b * b - 4.0 * a * c)) / (2.0 * a);
    for (i = 0; i < n; i++) {
        double y = vm_lum(ref + 3 * i);
        if (y > ymax) ymax = y;
        lum[i] = y;
    }
    if (n) {
        qsort(lum, n, sizeof(double), vm_cmp_double);
        ymed = lum[n / 2];
    } else {
        ymed = 0.0;
    }
    free(lum);
    if (ymed < FLT_EPSILON) ymed = FLT_EPSILON;
    if (ymax < FLT_EPSILON) ymax = FLT_EPSILON;
    out->start = log2(xmax / ymax);
    out->stop = log2(xmax / ymed);
    out->count = (int)ceil(out->stop - out->start);
    if (out->count < 2) out->count = 2;
    return 0;
}

static double vm_tonemap1(const vm_tm_coeffs *k, double x)
{
    return (k->c[0] * x * x + k->c[1] * x + k->c[2]) / (k->c[3] * x * x + k->c[4] * x + k->c[5]);
}

static void vm_tonemap_image(const float *in, float *out, size_t n, double scale,
                             vm_tonemapper tm)
{
    vm_tm_coeffs k = vm_tonemap_coeffs(tm);
    size_t p;
    int c;
    for (p = 0; p < n; p++) {
        double v[3];
        for (c = 0; c < 3; c++) v[c] = scale * vm_hdr_value(in[3 * p + c]);
        if (tm == VM_TONEMAP_REINHARD) {
            double y = 0.2126 * v[0] + 0.7152 * v[1] + 0.0722 * v[2];
            for (c = 0; c < 3; c++) v[c] /= 1.0 + y;
        } else {
            for (c = 0; c < 3; c++) v[c] = vm_tonemap1(&k, v[c]);
        }
        for (c = 0; c < 3; c++) out[3 * p + c] = (float)vm_clamp01(v[c]);
    }
}

int vm_flip_hdr(const float *ref, const float *test, int width, int height, double ppd,
                vm_tonemapper tm, const vm_exposures *ex, float *err, float *exposure_map)
{
    vm_flip_setup s;
    vm_flip_work w;
    vm_exposures e;
    size_t n = (size_t)width * (size_t)height, p;
    float *r, *t;
    int i;
    if (ex) e = *ex;
    else if (vm_flip_hdr_exposures(ref, width, height, tm, &e) != 0) return -1;
    if (e.count < 2) e.count = 2;
    r = (float *)malloc(sizeof(float) * n * 6);
    if (!r || vm_flip_init(&s, width, height, ppd) != 0) {
        free(r);
        return -1;
    }
    if (vm_work_alloc(&w, n) != 0) {
        free(r);
        vm_flip_free(&s);
        return -1;
    }
    t = r + 3 * n;
    for (p = 0; p < n; p++) {
        err[p] = 0.0f;
        if (exposure_map) exposure_map[p] = 0.0f;
    }
    for (i = 0; i < e.count; i++) {
        double c = e.start + i * (e.stop - e.start) / (e.count - 1);
        double scale = pow(2.0, c);
        vm_tonemap_image(ref, r, n, scale, tm);
        vm_tonemap_image(test, t, n, scale, tm);
        vm_flip_pass(&s, &w, r, t, err, 1, exposure_map, (float)i / (float)(e.count - 1));
    }
    free(w.lab_r);
    free(r);
    vm_flip_free(&s);
    return 0;
}

int vm_flip_pool(const float *err, size_t n, vm_flip_stats *out)
{
    float *v;
    double sum = 0.0, run, targets[3] = {0.5, 0.25, 0.75}, *dst[3];
    size_t i, above = 0, rank;
    int q;
    memset(out, 0, sizeof *out);
    if (n == 0) return 0;
    v = (float *)malloc(sizeof(float) * n);
    if (!v) return -1;
    memcpy(v, err, sizeof(float) * n);
    qsort(v, n, sizeof(float), vm_cmp_float);
    for (i = 0; i < n; i++) {
        sum += v[i];
        if (v[i] > 0.5f) above++;
    }
    out->mean = sum / (double)n;
    out->min = v[0];
    out->max = v[n - 1];
    out->frac_above_half = (double)above / (double)n;
    rank = (size_t)ceil(0.99 * (double)n);
    out->p99 = v[(rank ? rank : 1) - 1];
    dst[0] = &out->weighted_median;
    dst[1] = &out->weighted_q1;
    dst[2] = &out->weighted_q3;
    for (q = 0; q < 3; q++) {
        *dst[q] = v[n - 1];
        if (sum <= 0.0) {
            *dst[q] = 0.0;
            continue;
        }
        for (run = 0.0, i = 0; i < n; i++) {
            run += v[i];
            if (run > targets[q] * sum) {
                *dst[q] = v[i];
                break;
            }
        }
    }
    free(v);
    return 0;
}

/* ---- SSIM ---- */

int vm_ssim(const float *ref, const float *test, int width, int height, double *ssim)
{
    enum { R = 5, K = 2 * R + 1 };
    const double c1 = 0.01 * 0.01, c2 = 0.03 * 0.03;
    double g[K], sum = 0.0, *row, acc;
    int i, x, y, vw = width - 2 * R, vh = height - 2 * R;
    size_t vn;
    if (vw <= 0 || vh <= 0) {
        *ssim = NAN;
        return 0;
    }
    for (i = -R; i <= R; i++) g[i + R] = exp(-(i * i) / (2.0 * 1.5 * 1.5));
    vm_normalise(g, K);
    vn = (size_t)vw * (size_t)height;
    /* five planes (x, y, xx, yy, xy) filtered along x over the valid columns */
    row = (double *)malloc(sizeof(double) * vn * 5);
    if (!row) return -1;
    for (y = 0; y < height; y++) {
        for (x = 0; x < vw; x++) {
            double m[5] = {0, 0, 0, 0, 0};
            for (i = 0; i < K; i++) {
                double a = ref[(size_t)y * width + x + i], b = test[(size_t)y * width + x + i];
                m[0] += g[i] * a;
                m[1] += g[i] * b;
                m[2] += g[i] * a * a;
                m[3] += g[i] * b * b;
                m[4] += g[i] * a * b;
            }
            for (i = 0; i < 5; i++) row[(size_t)i * vn + (size_t)y * vw + x] = m[i];
        }
    }
    acc = 0.0;
    for (y = 0; y < vh; y++) {
        for (x = 0; x < vw; x++) {
            double m[5] = {0, 0, 0, 0, 0}, vx, vy, cxy;
            int j;
            for (j = 0; j < 5; j++)
                for (i = 0; i < K; i++) m[j] += g[i] * row[(size_t)j * vn + (size_t)(y + i) * vw + x];
            vx = m[2] - m[0] * m[0];
            vy = m[3] - m[1] * m[1];
            cxy = m[4] - m[0] * m[1];
            acc += ((2.0 * m[0] * m[1] + c1) * (2.0 * cxy + c2)) /
                   ((m[0] * m[0] + m[1] * m[1] + c1) * (vx + vy + c2));
        }
    }
    free(row);
    sum = acc / ((double)vw * (double)vh);
    *ssim = sum;
    return 0;
}

void vm_luma(const float *rgb, size_t pixels, float *out)
{
    size_t p;
    for (p = 0; p < pixels; p++)
        out[p] = (float)(0.2126 * rgb[3 * p] + 0.7152 * rgb[3 * p + 1] + 0.0722 * rgb[3 * p + 2]);
}

double vm_mean_luminance(const float *rgb, size_t pixels)
{
    double s = 0.0;
    size_t p;
    for (p = 0; p < pixels; p++)
        s += 0.2126 * rgb[3 * p] + 0.7152 * rgb[3 * p + 1] + 0.0722 * rgb[3 * p + 2];
    return pixels ? s / (double)pixels : 0.0;
}

/* ---- plain errors ---- */

void vm_error(const float *ref, const float *test, size_t pixels, vm_error_stats *out)
{
    double se = 0.0, ae = 0.0;
    size_t p, over = 0;
    int c;
    memset(out, 0, sizeof *out);
    for (p = 0; p < pixels; p++) {
        int big = 0;
        for (c = 0; c < 3; c++) {
            double d = (double)test[3 * p + c] - (double)ref[3 * p + c], a = fabs(d);
            se += d * d;
            ae += a;
            if (a > 0.016) big = 1;
            if (a > out->max_abs) {
                out->max_abs = a;
                out->max_pixel = p;
                out->max_channel = c;
            }
        }
        over += (size_t)big;
    }
    if (pixels) {
        out->mse = se / (3.0 * (double)pixels);
        out->mae = ae / (3.0 * (double)pixels);
        out->frac_over_0016 = (double)over / (double)pixels;
    }
    out->rmse = sqrt(out->mse);
}

double vm_psnr(double mse)
{
    return mse > 0.0 ? 10.0 * log10(1.0 / mse) : INFINITY;
}

int vm_relmse(const float *ref, const float *test, size_t pixels, double *relmse,
              double *trimmed)
{
    size_t n = pixels * 3, i, drop;
    double s = 0.0;
    double *v = (double *)malloc(sizeof(double) * (n ? n : 1));
    if (!v) return -1;
    for (i = 0; i < n; i++) {
        double r = ref[i], d = (double)test[i] - r;
        v[i] = d * d / (r * r + 0.01);
        s += v[i];
    }
    *relmse = n ? s / (double)n : 0.0;
    qsort(v, n, sizeof(double), vm_cmp_double);
    drop = n / 1000;
    for (s = 0.0, i = 0; i + drop < n; i++) s += v[i];
    *trimmed = n > drop ? s / (double)(n - drop) : 0.0;
    free(v);
    return 0;
}

/* ---- half floats ---- */

unsigned vm_float_to_half(float f)
{
    uint32_t x, ax, m, q, rem, halfway;
    unsigned sign;
    int e, shift;
    memcpy(&x, &f, sizeof x);
    sign = (unsigned)(x >> 16) & 0x8000u;
    ax = x & 0x7fffffffu;
    if (ax >= 0x7f800000u) return sign | 0x7c00u | (ax > 0x7f800000u ? 0x200u : 0u);
    if (ax >= 0x477ff000u) return sign | 0x7c00u; /* rounds to >= 65520: infinity */
    e = (int)(ax >> 23);
    if (ax < 0x38800000u) { /* below 2^-14: a subnormal half, in units of 2^-24 */
        if (e < 102) return sign;
        m = (ax & 0x7fffffu) | 0x800000u;
        shift = 126 - e;
        q = m >> shift;
        rem = m & ((1u << shift) - 1u);
        halfway = 1u << (shift - 1);
        if (rem > halfway || (rem == halfway && (q & 1u))) q++;
        return sign | (unsigned)q;
    }
    q = ((uint32_t)(e - 112) << 10) | ((ax & 0x7fffffu) >> 13);
    rem = ax & 0x1fffu;
    if (rem > 0x1000u || (rem == 0x1000u && (q & 1u))) q++;
    return sign | (unsigned)q;
}

static long vm_half_key(unsigned h)
{
    return (h & 0x8000u) ? -(long)(h & 0x7fffu) : (long)h;
}

long vm_half_steps(float a, float b)
{
    long d;
    if (isnan(a) || isnan(b)) return 0x7fffffffL;
    d = vm_half_key(vm_float_to_half(a)) - vm_half_key(vm_float_to_half(b));
    return d < 0 ? -d : d;
}

double vm_frac_within_half_steps(const float *ref, const float *test, size_t pixels, long steps)
{
    size_t p, ok = 0;
    for (p = 0; p < pixels; p++) {
        int c, good = 1;
        for (c = 0; c < 3; c++)
            if (vm_half_steps(ref[3 * p + c], test[3 * p + c]) > steps) good = 0;
        ok += (size_t)good;
    }
    return pixels ? (double)ok / (double)pixels : 1.0;
}

double vm_frac_within_abs(const float *ref, const float *test, size_t pixels, double tol)
{
    size_t p, ok = 0;
    for (p = 0; p < pixels; p++) {
        int c, good = 1;
        for (c = 0; c < 3; c++)
            if (!(fabs((double)ref[3 * p + c] - (double)test[3 * p + c]) <= tol)) good = 0;
        ok += (size_t)good;
    }
    return pixels ? (double)ok / (double)pixels : 1.0;
}

size_t vm_count_nonfinite(float *rgb, size_t pixels, int fix)
{
    size_t p, bad = 0;
    int c;
    for (p = 0; p < pixels; p++) {
        int any = 0;
        for (c = 0; c < 3; c++) {
            if (!isfinite(rgb[3 * p + c])) {
                any = 1;
                if (fix) rgb[3 * p + c] = 0.0f;
            }
        }
        bad += (size_t)any;
    }
    return bad;
}

/* ---- colour maps ---- */

/* matplotlib's magma (Nathaniel J. Smith, Stefan van der Walt; CC0), display-encoded. */
static const float vm_magma_lut[256][3] = {
    {0.001462f, 0.000466f, 0.013866f}, {0.002258f, 0.001295f, 0.018331f},
    {0.003279f, 0.002305f, 0.023708f}, {0.004512f, 0.003490f, 0.029965f},
    {0.005950f, 0.004843f, 0.037130f}, {0.007588f, 0.006356f, 0.044973f},
    {0.009426f, 0.008022f, 0.052844f}, {0.011465f, 0.009828f, 0.060750f},
    {0.013708f, 0.011771f, 0.068667f}, {0.016156f, 0.013840f, 0.076603f},
    {0.018815f, 0.016026f, 0.084584f}, {0.021692f, 0.018320f, 0.092610f},
    {0.024792f, 0.020715f, 0.100676f}, {0.028123f, 0.023201f, 0.108787f},
    {0.031696f, 0.025765f, 0.116965f}, {0.035520f, 0.028397f, 0.125209f},
    {0.039608f, 0.031090f, 0.133515f}, {0.043830f, 0.033830f, 0.141886f},
    {0.048062f, 0.036607f, 0.150327f}, {0.052320f, 0.039407f, 0.158841f},
    {0.056615f, 0.042160f, 0.167446f}, {0.060949f, 0.044794f, 0.176129f},
    {0.065330f, 0.047318f, 0.184892f}, {0.069764f, 0.049726f, 0.193735f},
    {0.074257f, 0.052017f, 0.202660f}, {0.078815f, 0.054184f, 0.211667f},
    {0.083446f, 0.056225f, 0.220755f}, {0.088155f, 0.058133f, 0.229922f},
    {0.092949f, 0.059904f, 0.239164f}, {0.097833f, 0.061531f, 0.248477f},
    {0.102815f, 0.063010f, 0.257854f}, {0.107899f, 0.064335f, 0.267289f},
    {0.113094f, 0.065492f, 0.276784f}, {0.118405f, 0.066479f, 0.286321f},
    {0.123833f, 0.067295f, 0.295879f}, {0.129380f, 0.067935f, 0.305443f},
    {0.135053f, 0.068391f, 0.315000f}, {0.140858f, 0.068654f, 0.324538f},
    {0.146785f, 0.068738f, 0.334011f}, {0.152839f, 0.068637f, 0.343404f},
    {0.159018f, 0.068354f, 0.352688f}, {0.165308f, 0.067911f, 0.361816f},
    {0.171713f, 0.067305f, 0.370771f}, {0.178212f, 0.066576f, 0.379497f},
    {0.184801f, 0.065732f, 0.387973f}, {0.191460f, 0.064818f, 0.396152f},
    {0.198177f, 0.063862f, 0.404009f}, {0.204935f, 0.062907f, 0.411514f},
    {0.211718f, 0.061992f, 0.418647f}, {0.218512f, 0.061158f, 0.425392f},
    {0.225302f, 0.060445f, 0.431742f}, {0.232077f, 0.059889f, 0.437695f},
    {0.238826f, 0.059517f, 0.443256f}, {0.245543f, 0.059352f, 0.448436f},
    {0.252220f, 0.059415f, 0.453248f}, {0.258857f, 0.059706f, 0.457710f},
    {0.265447f, 0.060237f, 0.461840f}, {0.271994f, 0.060994f, 0.465660f},
    {0.278493f, 0.061978f, 0.469190f}, {0.284951f, 0.063168f, 0.472451f},
    {0.291366f, 0.064553f, 0.475462f}, {0.297740f, 0.066117f, 0.478243f},
    {0.304081f, 0.067835f, 0.480812f}, {0.310382f, 0.069702f, 0.483186f},
    {0.316654f, 0.071690f, 0.485380f}, {0.322899f, 0.073782f, 0.487408f},
    {0.329114f, 0.075972f, 0.489287f}, {0.335308f, 0.078236f, 0.491024f},
    {0.341482f, 0.080564f, 0.492631f}, {0.347636f, 0.082946f, 0.494121f},
    {0.353773f, 0.085373f, 0.495501f}, {0.359898f, 0.087831f, 0.496778f},
    {0.366012f, 0.090314f, 0.497960f}, {0.372116f, 0.092816f, 0.499053f},
    {0.378211f, 0.095332f, 0.500067f}, {0.384299f, 0.097855f, 0.501002f},
    {0.390384f, 0.100379f, 0.501864f}, {0.396467f, 0.102902f, 0.502658f},
    {0.402548f, 0.105420f, 0.503386f}, {0.408629f, 0.107930f, 0.504052f},
    {0.414709f, 0.110431f, 0.504662f}, {0.420791f, 0.112920f, 0.505215f},
    {0.426877f, 0.115395f, 0.505714f}, {0.432967f, 0.117855f, 0.506160f},
    {0.439062f, 0.120298f, 0.506555f}, {0.445163f, 0.122724f, 0.506901f},
    {0.451271f, 0.125132f, 0.507198f}, {0.457386f, 0.127522f, 0.507448f},
    {0.463508f, 0.129893f, 0.507652f}, {0.469640f, 0.132245f, 0.507809f},
    {0.475780f, 0.134577f, 0.507921f}, {0.481929f, 0.136891f, 0.507989f},
    {0.488088f, 0.139186f, 0.508011f}, {0.494258f, 0.141462f, 0.507988f},
    {0.500438f, 0.143719f, 0.507920f}, {0.506629f, 0.145958f, 0.507806f},
    {0.512831f, 0.148179f, 0.507648f}, {0.519045f, 0.150383f, 0.507443f},
    {0.525270f, 0.152569f, 0.507192f}, {0.531507f, 0.154739f, 0.506895f},
    {0.537755f, 0.156894f, 0.506551f}, {0.544015f, 0.159033f, 0.506159f},
    {0.550287f, 0.161158f, 0.505719f}, {0.556571f, 0.163269f, 0.505230f},
    {0.562866f, 0.165368f, 0.504692f}, {0.569172f, 0.167454f, 0.504105f},
    {0.575490f, 0.169530f, 0.503466f}, {0.581819f, 0.171596f, 0.502777f},
    {0.588158f, 0.173652f, 0.502035f}, {0.594508f, 0.175701f, 0.501241f},
    {0.600868f, 0.177743f, 0.500394f}, {0.607238f, 0.179779f, 0.499492f},
    {0.613617f, 0.181811f, 0.498536f}, {0.620005f, 0.183840f, 0.497524f},
    {0.626401f, 0.185867f, 0.496456f}, {0.632805f, 0.187893f, 0.495332f},
    {0.639216f, 0.189921f, 0.494150f}, {0.645633f, 0.191952f, 0.492910f},
    {0.652056f, 0.193986f, 0.491611f}, {0.658483f, 0.196027f, 0.490253f},
    {0.664915f, 0.198075f, 0.488836f}, {0.671349f, 0.200133f, 0.487358f},
    {0.677786f, 0.202203f, 0.485819f}, {0.684224f, 0.204286f, 0.484219f},
    {0.690661f, 0.206384f, 0.482558f}, {0.697098f, 0.208501f, 0.480835f},
    {0.703532f, 0.210638f, 0.479049f}, {0.709962f, 0.212797f, 0.477201f},
    {0.716387f, 0.214982f, 0.475290f}, {0.722805f, 0.217194f, 0.473316f},
    {0.729216f, 0.219437f, 0.471279f}, {0.735616f, 0.221713f, 0.469180f},
    {0.742004f, 0.224025f, 0.467018f}, {0.748378f, 0.226377f, 0.464794f},
    {0.754737f, 0.228772f, 0.462509f}, {0.761077f, 0.231214f, 0.460162f},
    {0.767398f, 0.233705f, 0.457755f}, {0.773695f, 0.236249f, 0.455289f},
    {0.779968f, 0.238851f, 0.452765f}, {0.786212f, 0.241514f, 0.450184f},
    {0.792427f, 0.244242f, 0.447543f}, {0.798608f, 0.247040f, 0.444848f},
    {0.804752f, 0.249911f, 0.442102f}, {0.810855f, 0.252861f, 0.439305f},
    {0.816914f, 0.255895f, 0.436461f}, {0.822926f, 0.259016f, 0.433573f},
    {0.828886f, 0.262229f, 0.430644f}, {0.834791f, 0.265540f, 0.427671f},
    {0.840636f, 0.268953f, 0.424666f}, {0.846416f, 0.272473f, 0.421631f},
    {0.852126f, 0.276106f, 0.418573f}, {0.857763f, 0.279857f, 0.415496f},
    {0.863320f, 0.283729f, 0.412403f}, {0.868793f, 0.287728f, 0.409303f},
    {0.874176f, 0.291859f, 0.406205f}, {0.879464f, 0.296125f, 0.403118f},
    {0.884651f, 0.300530f, 0.400047f}, {0.889731f, 0.305079f, 0.397002f},
    {0.894700f, 0.309773f, 0.393995f}, {0.899552f, 0.314616f, 0.391037f},
    {0.904281f, 0.319610f, 0.388137f}, {0.908884f, 0.324755f, 0.385308f},
    {0.913354f, 0.330052f, 0.382563f}, {0.917689f, 0.335500f, 0.379915f},
    {0.921884f, 0.341098f, 0.377376f}, {0.925937f, 0.346844f, 0.374959f},
    {0.929845f, 0.352734f, 0.372677f}, {0.933606f, 0.358764f, 0.370541f},
    {0.937221f, 0.364929f, 0.368567f}, {0.940687f, 0.371224f, 0.366762f},
    {0.944006f, 0.377643f, 0.365136f}, {0.947180f, 0.384178f, 0.363701f},
    {0.950210f, 0.390820f, 0.362468f}, {0.953099f, 0.397563f, 0.361438f},
    {0.955849f, 0.404400f, 0.360619f}, {0.958464f, 0.411324f, 0.360014f},
    {0.960949f, 0.418323f, 0.359630f}, {0.963310f, 0.425390f, 0.359469f},
    {0.965549f, 0.432519f, 0.359529f}, {0.967671f, 0.439703f, 0.359810f},
    {0.969680f, 0.446936f, 0.360311f}, {0.971582f, 0.454210f, 0.361030f},
    {0.973381f, 0.461520f, 0.361965f}, {0.975082f, 0.468861f, 0.363111f},
    {0.976690f, 0.476226f, 0.364466f}, {0.978210f, 0.483612f, 0.366025f},
    {0.979645f, 0.491014f, 0.367783f}, {0.981000f, 0.498428f, 0.369734f},
    {0.982279f, 0.505851f, 0.371874f}, {0.983485f, 0.513280f, 0.374198f},
    {0.984622f, 0.520713f, 0.376698f}, {0.985693f, 0.528148f, 0.379371f},
    {0.986700f, 0.535582f, 0.382210f}, {0.987646f, 0.543015f, 0.385210f},
    {0.988533f, 0.550446f, 0.388365f}, {0.989363f, 0.557873f, 0.391671f},
    {0.990138f, 0.565296f, 0.395122f}, {0.990871f, 0.572706f, 0.398714f},
    {0.991558f, 0.580107f, 0.402441f}, {0.992196f, 0.587502f, 0.406299f},
    {0.992785f, 0.594891f, 0.410283f}, {0.993326f, 0.602275f, 0.414390f},
    {0.993834f, 0.609644f, 0.418613f}, {0.994309f, 0.616999f, 0.422950f},
    {0.994738f, 0.624350f, 0.427397f}, {0.995122f, 0.631696f, 0.431951f},
    {0.995480f, 0.639027f, 0.436607f}, {0.995810f, 0.646344f, 0.441361f},
    {0.996096f, 0.653659f, 0.446213f}, {0.996341f, 0.660969f, 0.451160f},
    {0.996580f, 0.668256f, 0.456192f}, {0.996775f, 0.675541f, 0.461314f},
    {0.996925f, 0.682828f, 0.466526f}, {0.997077f, 0.690088f, 0.471811f},
    {0.997186f, 0.697349f, 0.477182f}, {0.997254f, 0.704611f, 0.482635f},
    {0.997325f, 0.711848f, 0.488154f}, {0.997351f, 0.719089f, 0.493755f},
    {0.997351f, 0.726324f, 0.499428f}, {0.997341f, 0.733545f, 0.505167f},
    {0.997285f, 0.740772f, 0.510983f}, {0.997228f, 0.747981f, 0.516859f},
    {0.997138f, 0.755190f, 0.522806f}, {0.997019f, 0.762398f, 0.528821f},
    {0.996898f, 0.769591f, 0.534892f}, {0.996727f, 0.776795f, 0.541039f},
    {0.996571f, 0.783977f, 0.547233f}, {0.996369f, 0.791167f, 0.553499f},
    {0.996162f, 0.798348f, 0.559820f}, {0.995932f, 0.805527f, 0.566202f},
    {0.995680f, 0.812706f, 0.572645f}, {0.995424f, 0.819875f, 0.579140f},
    {0.995131f, 0.827052f, 0.585701f}, {0.994851f, 0.834213f, 0.592307f},
    {0.994524f, 0.841387f, 0.598983f}, {0.994222f, 0.848540f, 0.605696f},
    {0.993866f, 0.855711f, 0.612482f}, {0.993545f, 0.862859f, 0.619299f},
    {0.993170f, 0.870024f, 0.626189f}, {0.992831f, 0.877168f, 0.633109f},
    {0.992440f, 0.884330f, 0.640099f}, {0.992089f, 0.891470f, 0.647116f},
    {0.991688f, 0.898627f, 0.654202f}, {0.991332f, 0.905763f, 0.661309f},
    {0.990930f, 0.912915f, 0.668481f}, {0.990570f, 0.920049f, 0.675675f},
    {0.990175f, 0.927196f, 0.682926f}, {0.989815f, 0.934329f, 0.690198f},
    {0.989434f, 0.941470f, 0.697519f}, {0.989077f, 0.948604f, 0.704863f},
    {0.988717f, 0.955742f, 0.712242f}, {0.988367f, 0.962878f, 0.719649f},
    {0.988033f, 0.970012f, 0.727077f}, {0.987691f, 0.977154f, 0.734536f},
    {0.987387f, 0.984288f, 0.742002f}, {0.987053f, 0.991438f, 0.749504f},
};

void vm_magma(double v, float rgb[3])
{
    int i;
    if (!(v > 0.0)) v = 0.0;
    if (v > 1.0) v = 1.0;
    i = (int)(v * 255.0 + 0.5);
    rgb[0] = vm_magma_lut[i][0];
    rgb[1] = vm_magma_lut[i][1];
    rgb[2] = vm_magma_lut[i][2];
}

void vm_diverging(double v, float rgb[3])
{
    /* the end and middle colours of Moreland's cool-warm map, blended linearly */
    static const float lo[3] = {0.230f, 0.299f, 0.754f}, mid[3] = {0.865f, 0.865f, 0.865f},
                       hi[3] = {0.706f, 0.016f, 0.150f};
    const float *end = v < 0.0 ? lo : hi;
    double a;
    int c;
    if (!(v == v)) v = 0.0;
    a = fabs(v) > 1.0 ? 1.0 : fabs(v);
    for (c = 0; c < 3; c++) rgb[c] = (float)(mid[c] + a * (end[c] - mid[c]));
}
