/* metrics.h - the image metrics of rt's validation harness.

   Images are width*height*3 floats, RGB, row 0 at the top (rt.h's framebuffer layout).
   "Linear" means scene-referred linear RGB (what POV-Ray and rt write to EXR); "encoded"
   means sRGB-encoded display values in [0, 1] (what a PNG stores, divided by 255).

   FLIP (LDR and HDR) follows Andersson et al., "FLIP: A Difference Evaluator for
   Alternating Images" (HPG 2020) and "Visualizing Errors in Rendered High Dynamic Range
   Images" (EG 2021), implemented from their published description, in double precision.
   SSIM is Wang et al. 2004: an 11x11 Gaussian window (sigma 1.5), population covariance,
   K1 = 0.01, K2 = 0.03, dynamic range 1, mean over the windows wholly inside the image.

   Every function that allocates returns 0 on success and -1 when memory runs out. Nothing
   here keeps state between calls; the tables are constant. */
#ifndef RT_VALIDATE_METRICS_H
#define RT_VALIDATE_METRICS_H

#include <stddef.h>

#ifdef __cplusplus
extern "C" {
#endif

/* Pixels per degree of visual angle for FLIP's default viewer: a 0.7 m wide 3840-pixel
   display seen from 0.7 m. */
double vm_flip_default_ppd(void);

/* LDR-FLIP. With srgb != 0 the inputs are sRGB-encoded and are decoded first; otherwise
   they are linear. Either way each channel is clamped to [0, 1]. err receives
   width*height per-pixel values in [0, 1]. */
int vm_flip_ldr(const float *ref, const float *test, int width, int height, double ppd,
                int srgb, float *err);

typedef enum vm_tonemapper { VM_TONEMAP_ACES = 0, VM_TONEMAP_HABLE, VM_TONEMAP_REINHARD } vm_tonemapper;

typedef struct vm_exposures {
    double start, stop;            /* log2 exposure of the first and the last pass */
    int count;                     /* number of passes, >= 2 */
} vm_exposures;

/* The exposure range HDR-FLIP derives from the reference: from the brightest pixel to the
   median luminance (clamped to >= FLT_EPSILON), both mapped to 0.85 by the tone mapper.
   Non-finite and negative values count as 0. */
int vm_flip_hdr_exposures(const float *ref, int width, int height, vm_tonemapper tm,
                          vm_exposures *out);

/* HDR-FLIP: the per-pixel maximum of LDR-FLIP over the exposures of ex (NULL: computed by
   vm_flip_hdr_exposures), each pass scaling both images by 2^c, tone mapping and
   clamping to [0, 1]. Non-finite and negative input values count as 0. exposure_map, if
   not NULL, receives i/(count-1) of the first pass that gave the maximum. */
int vm_flip_hdr(const float *ref, const float *test, int width, int height, double ppd,
                vm_tonemapper tm, const vm_exposures *ex, float *err, float *exposure_map);

/* Pooled statistics of a per-pixel FLIP map. The weighted percentile p is the first sorted
   value at which the running sum of the sorted values exceeds p times their total (FLIP's
   value-weighted percentiles). p99 is the plain 99th percentile (nearest rank). */
typedef struct vm_flip_stats {
    double mean, min, max;
    double weighted_median, weighted_q1, weighted_q3;
    double p99;
    double frac_above_half;        /* share of pixels with FLIP > 0.5 */
} vm_flip_stats;
int vm_flip_pool(const float *err, size_t n, vm_flip_stats *out);

/* Mean SSIM (Wang's settings) of two single-channel images with values in [0, 1]. Images
   smaller than the 11x11 window give NaN. */
int vm_ssim(const float *ref, const float *test, int width, int height, double *ssim);

/* Luma of encoded RGB, Y' = 0.2126 R' + 0.7152 G' + 0.0722 B' (one float per pixel). */
void vm_luma(const float *rgb, size_t pixels, float *out);
/* Relative luminance of linear RGB (same weights); the mean over an image. */
double vm_mean_luminance(const float *rgb, size_t pixels);

/* Plain error measures over all pixels and channels. */
typedef struct vm_error_stats {
    double mse, rmse, mae;
    double max_abs;                /* largest |t - r| of any channel */
    size_t max_pixel;              /* where it is: pixel index (y * width + x) */
    int max_channel;
    double frac_over_0016;         /* share of pixels with a channel |t - r| > 0.016 */
} vm_error_stats;
void vm_error(const float *ref, const float *test, size_t pixels, vm_error_stats *out);

/* PSNR in dB for values in [0, 1] (peak 1): 10 log10(1 / MSE); +inf when equal. */
double vm_psnr(double mse);

/* relMSE = mean over pixels and channels of (t - r)^2 / (r^2 + 0.01). *trimmed drops the
   largest 0.1 % of those per-element values first (floor(0.001 n) of them). */
int vm_relmse(const float *ref, const float *test, size_t pixels, double *relmse,
              double *trimmed);

/* Round a float to IEEE half precision (nearest even, overflow to infinity) and return its
   bits; the distance in half-float steps between two finite floats after that rounding
   (0 for equal halves, 1 for neighbours; +0 and -0 are equal). */
unsigned vm_float_to_half(float f);
long vm_half_steps(float a, float b);

/* Share of pixels whose three channels all lie within `steps` half-float steps. */
double vm_frac_within_half_steps(const float *ref, const float *test, size_t pixels, long steps);
/* Share of pixels whose three channels all differ by at most tol. */
double vm_frac_within_abs(const float *ref, const float *test, size_t pixels, double tol);

/* Number of pixels with a NaN or infinite channel; then (if fix) sets those channels to 0. */
size_t vm_count_nonfinite(float *rgb, size_t pixels, int fix);

/* sRGB transfer curve (IEC 61966-2-1), no clamping; and encoding to what an 8-bit PNG
   would store: round(255 * srgb(clamp(x, 0, 1))) / 255, NaN to 0. */
double vm_srgb_encode(double linear);
double vm_srgb_decode(double encoded);
float vm_srgb_encode_8bit(float linear);

/* Magma colour map: the display-encoded colour of v in [0, 1] (index int(255 v + 0.5)). */
void vm_magma(double v, float rgb[3]);
/* A diverging blue - grey - red map for v in [-1, 1], display-encoded. */
void vm_diverging(double v, float rgb[3]);

#ifdef __cplusplus
}
#endif

#endif
