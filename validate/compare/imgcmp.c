/* imgcmp - compare two images with the metrics of metrics.h.

   usage: imgcmp REF TEST [options]

   REF and TEST are files of one kind:
     .exr, .pfm   linear RGB (what POV-Ray's +FE and rt's EXR hold);
     .png         sRGB-encoded (8 or 16 bits; read as stored value / maximum).
   Linear pairs get every metric. Their LDR metrics (LDR-FLIP, SSIM, PSNR) are taken on the
   8-bit sRGB image a PNG of them would hold (round(255 srgb(clamp(x)))), which is exactly
   what POV-Ray's +FN writes. PNG pairs get the LDR metrics, and the linear ones on their
   decoded values; HDR-FLIP needs linear data and is left out (null).

   options:
     --json             one JSON object on stdout instead of the table
     --ppd P            FLIP's pixels per degree (default 67.0206, FLIP's default viewer)
     --tonemapper T     HDR-FLIP's tone mapper: aces (default), hable or reinhard
     --exposures S E N  HDR-FLIP's exposure range (default: derived from REF)
     --encoded          the .exr/.pfm inputs hold sRGB-encoded values, as a PNG would
     --ldr-exact        LDR metrics on the unquantised values (no 8-bit rounding)
     --no-hdr           skip HDR-FLIP (it is the slowest metric)
     --maps PREFIX      write PREFIX-ref.png and PREFIX-test.png (the 8-bit images),
                        PREFIX-flip.png (LDR-FLIP, magma), PREFIX-hdrflip.png (HDR-FLIP),
                        PREFIX-diff.png (luminance test - ref, blue < 0 < red, scaled so
                        that the 99th percentile of |difference|, but at least 0.001, is
                        full colour; linear inputs are rounded to half floats first, so
                        that half-float rounding alone shows as grey)
     --flip-raw PATH    the per-pixel LDR-FLIP values as a PFM file (value in R, G and B)
     --hdr-flip-raw PATH  the same for HDR-FLIP
     --tiles N          report the N 32x32 tiles of largest mean LDR-FLIP (default 4)

   Exit status: 0 when the comparison was made, 2 when it could not be (unreadable file,
   different sizes, files of different kinds), with the reason on stderr. */
#define RT_STATIC
#define RT_IMPLEMENTATION
#include "rt.h"
#define RT_IMAGE_STATIC
#define RT_IMAGE_IMPLEMENTATION
#include "rt_image.h"
#include "metrics.h"

#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

typedef struct options {
    const char *ref, *test;
    int json, encoded, ldr_exact, no_hdr, tiles;
    double ppd;
    vm_tonemapper tm;
    int fixed_exposures;
    vm_exposures ex;
    const char *maps, *flip_raw, *hdr_flip_raw;
} options;

typedef struct image {
    int width, height;
    float *rgb;
    int is_png;
    int from_pfm;                  /* freed with free(), otherwise with rt_image_free() */
} image;

static int ends_with(const char *s, const char *suffix)
{
    size_t n = strlen(s), m = strlen(suffix), i;
    if (m > n) return 0;
    for (i = 0; i < m; i++) {
        char a = s[n - m + i], b = suffix[i];
        if (a >= 'A' && a <= 'Z') a = (char)(a - 'A' + 'a');
        if (a != b) return 0;
    }
    return 1;
}

/* PFM: "PF", width, height, scale (negative: little-endian), then rows bottom to top. */
static int read_pfm(const char *path, image *img, char *msg, size_t msg_size)
{
    FILE *f = fopen(path, "rb");
    char magic[3] = {0, 0, 0};
    int w, h, y, little;
    double scale;
    size_t row;
    unsigned char *buf = NULL;
    if (!f) {
        snprintf(msg, msg_size, "%s: cannot open", path);
        return -1;
    }
    if (fscanf(f, "%2s %d %d %lf", magic, &w, &h, &scale) != 4 || strcmp(magic, "PF") != 0 ||
        w <= 0 || h <= 0 || w > 1 << 16 || h > 1 << 16 || fgetc(f) == EOF) {
        snprintf(msg, msg_size, "%s: not a colour PFM file (PF header)", path);
        fclose(f);
        return -1;
    }
    little = scale < 0;
    row = (size_t)w * 3;
    img->rgb = malloc(sizeof(float) * row * (size_t)h);
    buf = malloc(4 * row);
    if (!img->rgb || !buf) {
        snprintf(msg, msg_size, "%s: out of memory", path);
        free(buf);
        free(img->rgb);
        img->rgb = NULL;
        fclose(f);
        return -1;
    }
    for (y = h - 1; y >= 0; y--) {
        size_t i;
        if (fread(buf, 4, row, f) != row) {
            snprintf(msg, msg_size, "%s: file ends early", path);
            free(buf);
            free(img->rgb);
            img->rgb = NULL;
            fclose(f);
            return -1;
        }
        for (i = 0; i < row; i++) {
            unsigned char *b = buf + 4 * i, t[4];
            unsigned one = 1;
            int host_little = *(unsigned char *)&one == 1;
            if (little == host_little) memcpy(t, b, 4);
            else {
                t[0] = b[3];
                t[1] = b[2];
                t[2] = b[1];
                t[3] = b[0];
            }
            memcpy(&img->rgb[(size_t)y * row + i], t, 4);
        }
    }
    free(buf);
    fclose(f);
    img->width = w;
    img->height = h;
    return 0;
}

static int load(const char *path, image *img, char *msg, size_t msg_size)
{
    rt_image_error err;
    memset(img, 0, sizeof *img);
    if (ends_with(path, ".pfm")) {
        img->from_pfm = 1;
        return read_pfm(path, img, msg, msg_size);
    }
    if (!ends_with(path, ".png") && !ends_with(path, ".exr")) {
        snprintf(msg, msg_size, "%s: unknown kind of file (expected .exr, .pfm or .png)", path);
        return -1;
    }
    img->is_png = ends_with(path, ".png");
    if (rt_image_read(path, &img->rgb, &img->width, &img->height, &err) != RT_IMAGE_OK) {
        snprintf(msg, msg_size, "%s", err.message);
        return -1;
    }
    return 0;
}

/* Writes values that are already display-encoded (colour maps, 8-bit images). */
static int write_encoded_png(const char *path, const float *enc, int w, int h)
{
    size_t n = (size_t)w * (size_t)h * 3, i;
    float *lin = malloc(sizeof(float) * n);
    rt_image_error err;
    int ok;
    if (!lin) return -1;
    for (i = 0; i < n; i++) lin[i] = (float)vm_srgb_decode(enc[i]);
    ok = rt_image_write_png(path, lin, w, h, &err) == RT_IMAGE_OK;
    if (!ok) fprintf(stderr, "imgcmp: %s\n", err.message);
    free(lin);
    return ok ? 0 : -1;
}

static int write_map_png(const char *path, const float *v, int w, int h, int diverging,
                         double scale)
{
    size_t n = (size_t)w * (size_t)h, p;
    float *rgb = malloc(sizeof(float) * n * 3);
    int r;
    if (!rgb) return -1;
    for (p = 0; p < n; p++) {
        if (diverging) vm_diverging(v[p] / scale, rgb + 3 * p);
        else vm_magma(v[p], rgb + 3 * p);
    }
    r = write_encoded_png(path, rgb, w, h);
    free(rgb);
    return r;
}

static int write_raw(const char *path, const float *v, int w, int h)
{
    size_t n = (size_t)w * (size_t)h, p;
    float *rgb = malloc(sizeof(float) * n * 3);
    int r;
    if (!rgb) return -1;
    for (p = 0; p < n; p++) rgb[3 * p] = rgb[3 * p + 1] = rgb[3 * p + 2] = v[p];
    r = rt_write_pfm(path, rgb, w, h) == RT_OK ? 0 : -1;
    if (r) fprintf(stderr, "imgcmp: %s: cannot write\n", path);
    free(rgb);
    return r;
}

typedef struct tile { int x, y; double mean; } tile;

static int cmp_tile(const void *a, const void *b)
{
    double x = ((const tile *)a)->mean, y = ((const tile *)b)->mean;
    return x > y ? -1 : (x < y ? 1 : 0);
}

static void usage(void)
{
    fputs("usage: imgcmp REF TEST [--json] [--ppd P] [--tonemapper aces|hable|reinhard]\n"
          "              [--exposures START STOP N] [--encoded] [--ldr-exact] [--no-hdr]\n"
          "              [--maps PREFIX] [--flip-raw PATH] [--hdr-flip-raw PATH] [--tiles N]\n",
          stderr);
}

static int parse_args(int argc, char **argv, options *o)
{
    int i, files = 0;
    memset(o, 0, sizeof *o);
    o->ppd = vm_flip_default_ppd();
    o->tiles = 4;
    for (i = 1; i < argc; i++) {
        const char *a = argv[i];
        int more = argc - i - 1;
        if (!strcmp(a, "--json")) o->json = 1;
        else if (!strcmp(a, "--encoded")) o->encoded = 1;
        else if (!strcmp(a, "--ldr-exact")) o->ldr_exact = 1;
        else if (!strcmp(a, "--no-hdr")) o->no_hdr = 1;
        else if (!strcmp(a, "--ppd") && more >= 1) {
            o->ppd = atof(argv[++i]);
            if (!(o->ppd > 0.5 && o->ppd < 1000)) return -1;
        } else if (!strcmp(a, "--tonemapper") && more >= 1) {
            const char *t = argv[++i];
            if (!strcmp(t, "aces")) o->tm = VM_TONEMAP_ACES;
            else if (!strcmp(t, "hable")) o->tm = VM_TONEMAP_HABLE;
            else if (!strcmp(t, "reinhard")) o->tm = VM_TONEMAP_REINHARD;
            else return -1;
        } else if (!strcmp(a, "--exposures") && more >= 3) {
            o->fixed_exposures = 1;
            o->ex.start = atof(argv[i + 1]);
            o->ex.stop = atof(argv[i + 2]);
            o->ex.count = atoi(argv[i + 3]);
            i += 3;
            if (o->ex.count < 2) return -1;
        } else if (!strcmp(a, "--maps") && more >= 1) o->maps = argv[++i];
        else if (!strcmp(a, "--flip-raw") && more >= 1) o->flip_raw = argv[++i];
        else if (!strcmp(a, "--hdr-flip-raw") && more >= 1) o->hdr_flip_raw = argv[++i];
        else if (!strcmp(a, "--tiles") && more >= 1) {
            o->tiles = atoi(argv[++i]);
            if (o->tiles < 0) return -1;
        } else if (a[0] == '-' && a[1] == '-') return -1;
        else if (files == 0) o->ref = a, files++;
        else if (files == 1) o->test = a, files++;
        else return -1;
    }
    return files == 2 ? 0 : -1;
}

/* JSON numbers: non-finite values become null. */
static void jnum(const char *key, double v, int comma)
{
    if (isfinite(v)) printf("\"%s\": %.9g%s", key, v, comma ? ", " : "");
    else printf("\"%s\": null%s", key, comma ? ", " : "");
}

static void jstring(const char *s)
{
    putchar('"');
    for (; *s; s++) {
        if (*s == '"' || *s == '\\') printf("\\%c", *s);
        else if ((unsigned char)*s < 0x20) printf("\\u%04x", *s);
        else putchar(*s);
    }
    putchar('"');
}

static void jflip(const char *key, const vm_flip_stats *s)
{
    printf("\"%s\": {", key);
    jnum("mean", s->mean, 1);
    jnum("weighted_median", s->weighted_median, 1);
    jnum("weighted_q1", s->weighted_q1, 1);
    jnum("weighted_q3", s->weighted_q3, 1);
    jnum("p99", s->p99, 1);
    jnum("min", s->min, 1);
    jnum("max", s->max, 1);
    jnum("frac_above_half", s->frac_above_half, 0);
    printf("}");
}

typedef struct results {
    int width, height, linear;
    size_t nonfinite_ref, nonfinite_test;
    vm_flip_stats ldr, hdr;
    int have_hdr;
    vm_exposures ex;
    double ssim, psnr, rmse, mae, relmse, relmse_trim;
    vm_error_stats lin_err, enc_err;
    double lum_ref, lum_test, lum_pct;
    double within_step, diff_scale;
    tile *tiles;
    int ntiles;
} results;

static void print_json(const options *o, const results *r)
{
    const char *tm[3] = {"aces", "hable", "reinhard"};
    int i;
    printf("{\"ref\": ");
    jstring(o->ref);
    printf(", \"test\": ");
    jstring(o->test);
    printf(", \"width\": %d, \"height\": %d, \"kind\": \"%s\", ", r->width, r->height,
           r->linear ? "linear" : "encoded");
    printf("\"ldr_from\": \"%s\", ", o->ldr_exact ? "exact" : (r->linear ? "8bit" : "file"));
    jnum("ppd", o->ppd, 1);
    printf("\"nonfinite_ref\": %lu, \"nonfinite_test\": %lu, ",
           (unsigned long)r->nonfinite_ref, (unsigned long)r->nonfinite_test);
    jflip("flip_ldr", &r->ldr);
    printf(", ");
    if (r->have_hdr) {
        jflip("flip_hdr", &r->hdr);
        printf(", \"hdr_tonemapper\": \"%s\", ", tm[o->tm]);
        jnum("hdr_exposure_start", r->ex.start, 1);
        jnum("hdr_exposure_stop", r->ex.stop, 1);
        printf("\"hdr_exposure_count\": %d, ", r->ex.count);
    } else {
        printf("\"flip_hdr\": null, ");
    }
    jnum("ssim", r->ssim, 1);
    jnum("psnr_8bit", r->psnr, 1);
    jnum("frac_over_0016_8bit", r->enc_err.frac_over_0016, 1);
    jnum("rmse", r->rmse, 1);
    jnum("mae", r->mae, 1);
    jnum("max_abs", r->lin_err.max_abs, 1);
    printf("\"max_abs_at\": [%d, %d, %d], ", (int)(r->lin_err.max_pixel % (size_t)r->width),
           (int)(r->lin_err.max_pixel / (size_t)r->width), r->lin_err.max_channel);
    jnum("relmse", r->relmse, 1);
    jnum("relmse_trimmed", r->relmse_trim, 1);
    jnum("mean_lum_ref", r->lum_ref, 1);
    jnum("mean_lum_test", r->lum_test, 1);
    jnum("lum_delta_pct", r->lum_pct, 1);
    printf("\"step\": \"%s\", ", r->linear ? "half" : "8bit");
    jnum("frac_within_step", r->within_step, 1);
    jnum("diff_scale", r->diff_scale, 1);
    printf("\"worst_tiles\": [");
    for (i = 0; i < r->ntiles; i++) {
        const tile *t = &r->tiles[i];
        printf("%s{\"x\": %d, \"y\": %d, \"size\": 32, ", i ? ", " : "", t->x, t->y);
        jnum("flip_mean", t->mean, 0);
        printf("}");
    }
    printf("]}\n");
}

static void print_table(const options *o, const results *r)
{
    int i;
    printf("reference  %s\ntest       %s\nsize       %dx%d, %s\n", o->ref, o->test, r->width,
           r->height, r->linear ? "linear" : "sRGB-encoded");
    printf("non-finite pixels  ref %lu, test %lu\n", (unsigned long)r->nonfinite_ref,
           (unsigned long)r->nonfinite_test);
    printf("LDR-FLIP   mean %.6f  weighted median %.6f  p99 %.6f  max %.6f  > 0.5: %.4f %%\n",
           r->ldr.mean, r->ldr.weighted_median, r->ldr.p99, r->ldr.max,
           100 * r->ldr.frac_above_half);
    if (r->have_hdr)
        printf("HDR-FLIP   mean %.6f  weighted median %.6f  p99 %.6f  max %.6f  > 0.5: %.4f %%"
               "  (exposures %.4f .. %.4f, %d)\n",
               r->hdr.mean, r->hdr.weighted_median, r->hdr.p99, r->hdr.max,
               100 * r->hdr.frac_above_half, r->ex.start, r->ex.stop, r->ex.count);
    printf("SSIM       %.6f\nPSNR       %.3f dB (8-bit)\n", r->ssim, r->psnr);
    printf("RMSE       %.6g   MAE %.6g   max |d| %.6g at (%d, %d) channel %d\n", r->rmse,
           r->mae, r->lin_err.max_abs, (int)(r->lin_err.max_pixel % (size_t)r->width),
           (int)(r->lin_err.max_pixel / (size_t)r->width), r->lin_err.max_channel);
    printf("relMSE     %.6g  (trimmed %.6g)   mean((t-r)^2 / (r^2 + 0.01))\n", r->relmse,
           r->relmse_trim);
    printf("luminance  ref %.6g  test %.6g  change %+.4f %%\n", r->lum_ref, r->lum_test,
           r->lum_pct);
    printf("within one %s step: %.4f %% of pixels\n", r->linear ? "half-float" : "8-bit",
           100 * r->within_step);
    for (i = 0; i < r->ntiles; i++)
        printf("worst tile %d: (%d, %d) mean LDR-FLIP %.4f\n", i + 1, r->tiles[i].x,
               r->tiles[i].y, r->tiles[i].mean);
}

/* The value of the half float nearest to v. */
static double half_round(float v)
{
    unsigned h = vm_float_to_half(v), e = (h >> 10) & 0x1fu, m = h & 0x3ffu;
    double x = e == 0 ? ldexp((double)m, -24) : (e == 31 ? INFINITY : ldexp((double)(m | 0x400u), (int)e - 25));
    return (h & 0x8000u) ? -x : x;
}

static void release(image *img)
{
    if (img->from_pfm) free(img->rgb);
    else rt_image_free(img->rgb);
    img->rgb = NULL;
}

static int compare(const options *o, image *a, image *b)
{
    results r;
    size_t n = (size_t)a->width * (size_t)a->height, n3 = 3 * n, p;
    int w = a->width, h = a->height, rc = -1, tx, ty, ntx, nty, i;
    float *lin_a = NULL, *lin_b = NULL, *enc_a = NULL, *enc_b = NULL, *luma_a, *luma_b;
    float *flip = NULL, *hflip = NULL, *dy = NULL;
    memset(&r, 0, sizeof r);
    r.width = w;
    r.height = h;
    r.linear = !a->is_png && !o->encoded;
    lin_a = malloc(sizeof(float) * n3 * 4);
    flip = malloc(sizeof(float) * n * 5);
    if (!lin_a || !flip) goto done;
    lin_b = lin_a + n3;
    enc_a = lin_b + n3;
    enc_b = enc_a + n3;
    hflip = flip + n;
    luma_a = hflip + n;
    luma_b = luma_a + n;
    dy = luma_b + n;
    r.nonfinite_ref = vm_count_nonfinite(a->rgb, n, 1);
    r.nonfinite_test = vm_count_nonfinite(b->rgb, n, 1);
    for (p = 0; p < n3; p++) {
        if (r.linear) {
            lin_a[p] = a->rgb[p];
            lin_b[p] = b->rgb[p];
            if (o->ldr_exact) {
                double x = lin_a[p] < 0 ? 0 : (lin_a[p] > 1 ? 1 : lin_a[p]);
                double y = lin_b[p] < 0 ? 0 : (lin_b[p] > 1 ? 1 : lin_b[p]);
                enc_a[p] = (float)vm_srgb_encode(x);
                enc_b[p] = (float)vm_srgb_encode(y);
            } else {
                enc_a[p] = vm_srgb_encode_8bit(lin_a[p]);
                enc_b[p] = vm_srgb_encode_8bit(lin_b[p]);
            }
        } else {
            enc_a[p] = a->rgb[p] < 0 ? 0.0f : (a->rgb[p] > 1 ? 1.0f : a->rgb[p]);
            enc_b[p] = b->rgb[p] < 0 ? 0.0f : (b->rgb[p] > 1 ? 1.0f : b->rgb[p]);
            lin_a[p] = (float)vm_srgb_decode(enc_a[p]);
            lin_b[p] = (float)vm_srgb_decode(enc_b[p]);
        }
    }
    /* Exact LDR on linear data is FLIP on the clamped linear values themselves. */
    if (r.linear && o->ldr_exact) {
        if (vm_flip_ldr(lin_a, lin_b, w, h, o->ppd, 0, flip) != 0) goto done;
    } else if (vm_flip_ldr(enc_a, enc_b, w, h, o->ppd, 1, flip) != 0) {
        goto done;
    }
    if (vm_flip_pool(flip, n, &r.ldr) != 0) goto done;
    if (r.linear && !o->no_hdr) {
        if (o->fixed_exposures) r.ex = o->ex;
        else if (vm_flip_hdr_exposures(lin_a, w, h, o->tm, &r.ex) != 0) goto done;
        if (vm_flip_hdr(lin_a, lin_b, w, h, o->ppd, o->tm, &r.ex, hflip, NULL) != 0) goto done;
        if (vm_flip_pool(hflip, n, &r.hdr) != 0) goto done;
        r.have_hdr = 1;
    }
    vm_luma(enc_a, n, luma_a);
    vm_luma(enc_b, n, luma_b);
    if (vm_ssim(luma_a, luma_b, w, h, &r.ssim) != 0) goto done;
    vm_error(enc_a, enc_b, n, &r.enc_err);
    r.psnr = vm_psnr(r.enc_err.mse);
    vm_error(lin_a, lin_b, n, &r.lin_err);
    r.rmse = r.lin_err.rmse;
    r.mae = r.lin_err.mae;
    if (vm_relmse(lin_a, lin_b, n, &r.relmse, &r.relmse_trim) != 0) goto done;
    r.lum_ref = vm_mean_luminance(lin_a, n);
    r.lum_test = vm_mean_luminance(lin_b, n);
    r.lum_pct = r.lum_ref != 0.0 ? 100.0 * (r.lum_test - r.lum_ref) / r.lum_ref : NAN;
    r.within_step = r.linear ? vm_frac_within_half_steps(lin_a, lin_b, n, 1)
                             : vm_frac_within_abs(enc_a, enc_b, n, 1.0 / 255.0 + 1e-6);

    /* The signed luminance difference; the scale is its 99th percentile of magnitude, but
       at least 0.001 so that rounding noise is not blown up to full colour. */
    for (p = 0; p < n; p++) {
        double x[3], y[3];
        int c;
        for (c = 0; c < 3; c++) {
            x[c] = r.linear ? half_round(lin_a[3 * p + c]) : lin_a[3 * p + c];
            y[c] = r.linear ? half_round(lin_b[3 * p + c]) : lin_b[3 * p + c];
        }
        dy[p] = (float)((0.2126 * y[0] + 0.7152 * y[1] + 0.0722 * y[2]) -
                        (0.2126 * x[0] + 0.7152 * x[1] + 0.0722 * x[2]));
        luma_a[p] = fabsf(dy[p]);
    }
    {
        vm_flip_stats s;
        if (vm_flip_pool(luma_a, n, &s) != 0) goto done;
        r.diff_scale = s.p99 > 0.001 ? s.p99 : 0.001;
    }

    ntx = (w + 31) / 32;
    nty = (h + 31) / 32;
    r.tiles = malloc(sizeof(tile) * (size_t)ntx * (size_t)nty);
    if (!r.tiles) goto done;
    for (ty = 0; ty < nty; ty++) {
        for (tx = 0; tx < ntx; tx++) {
            double s = 0.0;
            int x, y, cnt = 0;
            for (y = ty * 32; y < h && y < ty * 32 + 32; y++)
                for (x = tx * 32; x < w && x < tx * 32 + 32; x++, cnt++) s += flip[(size_t)y * w + x];
            r.tiles[ty * ntx + tx].x = tx * 32;
            r.tiles[ty * ntx + tx].y = ty * 32;
            r.tiles[ty * ntx + tx].mean = s / cnt;
        }
    }
    qsort(r.tiles, (size_t)ntx * (size_t)nty, sizeof(tile), cmp_tile);
    r.ntiles = o->tiles < ntx * nty ? o->tiles : ntx * nty;

    if (o->maps) {
        size_t len = strlen(o->maps) + 16;
        char *path = malloc(len);
        const char *suffix[5] = {"-ref.png", "-test.png", "-flip.png", "-hdrflip.png", "-diff.png"};
        if (!path) goto done;
        for (i = 0; i < 5; i++) {
            int e = 0;
            snprintf(path, len, "%s%s", o->maps, suffix[i]);
            if (i == 0) e = write_encoded_png(path, enc_a, w, h);
            else if (i == 1) e = write_encoded_png(path, enc_b, w, h);
            else if (i == 2) e = write_map_png(path, flip, w, h, 0, 1.0);
            else if (i == 3 && r.have_hdr) e = write_map_png(path, hflip, w, h, 0, 1.0);
            else if (i == 4) e = write_map_png(path, dy, w, h, 1, r.diff_scale);
            if (e) {
                free(path);
                goto done;
            }
        }
        free(path);
    }
    if (o->flip_raw && write_raw(o->flip_raw, flip, w, h) != 0) goto done;
    if (o->hdr_flip_raw && r.have_hdr && write_raw(o->hdr_flip_raw, hflip, w, h) != 0) goto done;

    if (o->json) print_json(o, &r);
    else print_table(o, &r);
    rc = 0;
done:
    if (rc) fprintf(stderr, "imgcmp: out of memory or a file could not be written\n");
    free(r.tiles);
    free(lin_a);
    free(flip);
    return rc;
}

int main(int argc, char **argv)
{
    options o;
    image a, b;
    char msg[600];
    int rc;
    if (parse_args(argc, argv, &o) != 0) {
        usage();
        return 2;
    }
    if (load(o.ref, &a, msg, sizeof msg) != 0) {
        fprintf(stderr, "imgcmp: %s\n", msg);
        return 2;
    }
    if (load(o.test, &b, msg, sizeof msg) != 0) {
        fprintf(stderr, "imgcmp: %s\n", msg);
        release(&a);
        return 2;
    }
    if (a.is_png != b.is_png) {
        fprintf(stderr, "imgcmp: %s is %s but %s is %s; compare files of one kind\n", o.ref,
                a.is_png ? "a PNG (sRGB-encoded)" : "linear", o.test,
                b.is_png ? "a PNG (sRGB-encoded)" : "linear");
        rc = 2;
    } else if (a.width != b.width || a.height != b.height) {
        fprintf(stderr, "imgcmp: %s is %dx%d but %s is %dx%d; the sizes must match\n", o.ref,
                a.width, a.height, o.test, b.width, b.height);
        rc = 2;
    } else {
        rc = compare(&o, &a, &b) == 0 ? 0 : 2;
    }
    release(&a);
    release(&b);
    return rc;
}
