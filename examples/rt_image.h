/* rt_image.h - PNG and OpenEXR files for rt.h framebuffers.
   MIT licence (see the end of this file).

USAGE
   In exactly one C or C++ file:
       #define RT_IMAGE_IMPLEMENTATION
       #include "rt_image.h"
   Everywhere else just #include "rt_image.h". It includes rt.h; rt_image_write() hands .ppm
   and .pfm files to rt.h's writers, so the program needs rt.h's implementation too.
   Needs libpng and OpenEXR's C library (OpenEXRCore, 3.1 or later):
       cc ... $(pkg-config --cflags OpenEXR libpng) ... $(pkg-config --libs libpng) -lOpenEXRCore-3_1

   An image is rt.h's framebuffer layout: width*height*3 floats, RGB, row 0 at the top,
   linear values.

       rt_image_error err;
       if (rt_image_write("out.png", fb, 640, 480, &err) != RT_IMAGE_OK)
           fprintf(stderr, "%s\n", err.message);

CONFIGURATION (define before including the implementation)
   RT_IMAGE_STATIC       make every function static, for private use in one file.
   RT_IMAGE_DEF          linkage of the public functions (default: extern).
   RT_IMAGE_MALLOC(sz), RT_IMAGE_FREE(p)
                         the allocator of the images the readers return and of the
                         scratch buffers (default: malloc, free); define both or neither.

ERRORS
   Every function that can fail returns an rt_image_result (RT_IMAGE_OK is 0) and takes an
   rt_image_error *err as its last argument, which may be NULL. On failure err->message holds
   one line naming the file and what went wrong ("out/x.exr: no channel named G (the file has
   R, B, A)"); on success it is empty. There is no global state: any number of threads may
   read and write images at once.

WRITING
   Every writer writes to a temporary file beside the target (path + ".tmp.<process id>") and
   renames it into place only when the whole file was written and closed; on any error the
   temporary file is removed and an existing target is left as it was. (.ppm and .pfm are
   written by rt.h, which does the same with path + ".tmp".)

FUNCTIONS (all RT_IMAGE_DEF)
   rt_image_result rt_image_write(const char *path, const float *rgb, int width, int height,
                                  rt_image_error *err);
       Chooses the format by the extension of path, in any letter case: .png
       (rt_image_write_png), .exr (rt_image_write_exr, 32-bit float), .ppm (rt_write_ppm) or
       .pfm (rt_write_pfm). Any other extension is RT_IMAGE_ERROR_UNKNOWN_FORMAT.
   rt_image_result rt_image_write_png(const char *path, const float *rgb, int width,
                                      int height, rt_image_error *err);
       8-bit RGB PNG as POV-Ray 3.7 writes it: each value is sRGB-encoded (the IEC 61966-2-1
       curve), clamped to [0, 1] and rounded to nearest, v = floor(255 x + 0.5); NaN becomes 0.
       The file is tagged sRGB (sRGB, gAMA and cHRM chunks).
   rt_image_result rt_image_write_exr(const char *path, const float *rgb, int width,
                                      int height, rt_image_error *err);
   rt_image_result rt_image_write_exr_half(const char *path, const float *rgb, int width,
                                           int height, rt_image_error *err);
       Scanline OpenEXR, channels R, G, B, ZIP compression, linear values unclamped (NaN and
       infinities survive). The first stores 32-bit floats; the second 16-bit half floats
       (rounded to nearest even), which is what POV-Ray writes.
   rt_image_result rt_image_read(const char *path, float **rgb, int *width, int *height,
                                 rt_image_error *err);
       rt_image_read_png or rt_image_read_exr, chosen by the extension (.png or .exr, in any
       letter case); any other is RT_IMAGE_ERROR_UNKNOWN_FORMAT.
   rt_image_result rt_image_read_exr(const char *path, float **rgb, int *width, int *height,
                                     rt_image_error *err);
       Reads the channels R, G and B (half, float or uint) of the first part of a scanline
       OpenEXR file, over its data window, as floats. Other channels (A, Z, ...) are ignored;
       a missing R, G or B is RT_IMAGE_ERROR_MISSING_CHANNEL naming it. Tiled, deep and
       subsampled files are RT_IMAGE_ERROR_FORMAT.
   rt_image_result rt_image_read_png(const char *path, float **rgb, int *width, int *height,
                                     rt_image_error *err);
       Reads any PNG (grey, palette, RGB, with or without alpha; 1 to 16 bits) as RGB floats
       holding the stored values normalised to [0, 1] (v / 255 or v / 65535). No gamma or
       sRGB decoding is done: call rt_image_srgb_decode() for linear values. Grey is copied
       to all three channels; alpha is dropped.
       For both readers, on success *rgb is a new width*height*3 image that the caller frees
       with rt_image_free(); on failure *rgb is NULL and *width = *height = 0.
   void rt_image_free(float *rgb);
       Frees an image returned by a reader. NULL is allowed.
   float rt_image_srgb_encode(float linear);
   float rt_image_srgb_decode(float encoded);
       The sRGB transfer curve (linear segment below 0.0031308, resp. 0.04045) and its
       inverse, without clamping.
   const char *rt_image_result_string(rt_image_result r);
       A constant English name of r.
*/
#ifndef RT_IMAGE_INCLUDE_RT_IMAGE_H
#define RT_IMAGE_INCLUDE_RT_IMAGE_H

#include "rt.h"

#ifndef RT_IMAGE_DEF
#ifdef RT_IMAGE_STATIC
#if defined(__GNUC__)
#define RT_IMAGE_DEF static __attribute__((unused)) /* a program may use only some */
#else
#define RT_IMAGE_DEF static
#endif
#else
#define RT_IMAGE_DEF extern
#endif
#endif

#ifdef __cplusplus
extern "C" {
#endif

typedef enum rt_image_result {
    RT_IMAGE_OK = 0,
    RT_IMAGE_ERROR_INVALID_ARGUMENT, /* NULL pointer, size <= 0 or too large */
    RT_IMAGE_ERROR_OUT_OF_MEMORY,
    RT_IMAGE_ERROR_IO,               /* a file could not be opened, read, written or renamed */
    RT_IMAGE_ERROR_FORMAT,           /* not a valid file, or a layout the reader does not handle */
    RT_IMAGE_ERROR_MISSING_CHANNEL,  /* an EXR file without an R, G or B channel */
    RT_IMAGE_ERROR_UNKNOWN_FORMAT    /* an extension other than .png, .exr, .ppm, .pfm */
} rt_image_result;

typedef struct rt_image_error {
    char message[512];
} rt_image_error;

RT_IMAGE_DEF rt_image_result rt_image_write(const char *path, const float *rgb, int width,
                                            int height, rt_image_error *err);
RT_IMAGE_DEF rt_image_result rt_image_write_png(const char *path, const float *rgb, int width,
                                                int height, rt_image_error *err);
RT_IMAGE_DEF rt_image_result rt_image_write_exr(const char *path, const float *rgb, int width,
                                                int height, rt_image_error *err);
RT_IMAGE_DEF rt_image_result rt_image_write_exr_half(const char *path, const float *rgb,
                                                     int width, int height,
                                                     rt_image_error *err);
RT_IMAGE_DEF rt_image_result rt_image_read(const char *path, float **rgb, int *width,
                                           int *height, rt_image_error *err);
RT_IMAGE_DEF rt_image_result rt_image_read_exr(const char *path, float **rgb, int *width,
                                               int *height, rt_image_error *err);
RT_IMAGE_DEF rt_image_result rt_image_read_png(const char *path, float **rgb, int *width,
                                               int *height, rt_image_error *err);
RT_IMAGE_DEF void rt_image_free(float *rgb);
RT_IMAGE_DEF float rt_image_srgb_encode(float linear);
RT_IMAGE_DEF float rt_image_srgb_decode(float encoded);
RT_IMAGE_DEF const char *rt_image_result_string(rt_image_result r);

#ifdef __cplusplus
}
#endif
#endif /* RT_IMAGE_INCLUDE_RT_IMAGE_H */

/* ------------------------------------------------------------------------------------------ */

#ifdef RT_IMAGE_IMPLEMENTATION
#ifndef RT_IMAGE_IMPLEMENTATION_DONE
#define RT_IMAGE_IMPLEMENTATION_DONE

#include <errno.h>
#include <math.h>
#include <setjmp.h>
#include <stdarg.h>
#include <stdint.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#ifdef _WIN32
#include <process.h>
#define RT_IMAGE__PID() ((long)_getpid())
#else
#include <unistd.h>
#define RT_IMAGE__PID() ((long)getpid())
#endif

#include <png.h>
/* OpenEXR's C headers use anonymous unions, which are C11; this file is C99. */
#if defined(__GNUC__)
#pragma GCC diagnostic push
#pragma GCC diagnostic ignored "-Wpedantic"
#endif
#include <openexr.h>
#if defined(__GNUC__)
#pragma GCC diagnostic pop
#endif

#ifndef RT_IMAGE_MALLOC
#define RT_IMAGE_MALLOC(sz) malloc(sz)
#define RT_IMAGE_FREE(p) free(p)
#endif

#if defined(__GNUC__)
#define RT_IMAGE__PRINTF(f, a) __attribute__((format(printf, f, a)))
#else
#define RT_IMAGE__PRINTF(f, a)
#endif

#ifdef __cplusplus
extern "C" {
#endif

/* The first message wins: it is the one closest to the cause. */
static void rt_image__fail(rt_image_error *err, const char *fmt, ...) RT_IMAGE__PRINTF(2, 3);
static void rt_image__fail(rt_image_error *err, const char *fmt, ...)
{
    va_list ap;
    if (!err || err->message[0]) return;
    va_start(ap, fmt);
    vsnprintf(err->message, sizeof err->message, fmt, ap);
    va_end(ap);
}

static void rt_image__clear(rt_image_error *err)
{
    if (err) err->message[0] = 0;
}

static const char *rt_image__name(const char *path)
{
    return path ? path : "(null)";
}

static rt_image_result rt_image__check_write(const char *path, const float *rgb, int width,
                                             int height, rt_image_error *err)
{
    rt_image__clear(err);
    if (!path || !*path || !rgb) {
        rt_image__fail(err, "%s: no %s given", rt_image__name(path), rgb ? "path" : "image");
        return RT_IMAGE_ERROR_INVALID_ARGUMENT;
    }
    /* The bound keeps width*height*3 floats and every row size in range of int and size_t. */
    if (width <= 0 || height <= 0 || width > (1 << 24) || height > (1 << 24) ||
        (double)width * height > (double)(SIZE_MAX / (3 * sizeof(float)))) {
        rt_image__fail(err, "%s: invalid image size %d x %d", path, width, height);
        return RT_IMAGE_ERROR_INVALID_ARGUMENT;
    }
    return RT_IMAGE_OK;
}

static char *rt_image__temp_name(const char *path, rt_image_error *err)
{
    size_t n = strlen(path) + 32;
    char *tmp = (char *)RT_IMAGE_MALLOC(n);
    if (!tmp) {
        rt_image__fail(err, "%s: out of memory", path);
        return NULL;
    }
    snprintf(tmp, n, "%s.tmp.%ld", path, RT_IMAGE__PID());
    return tmp;
}

/* The rename is the only step that makes the new file visible, so a reader never sees half an
   image and a failed write never destroys the old one. */
static rt_image_result rt_image__commit(const char *tmp, const char *path, rt_image_result r,
                                        rt_image_error *err)
{
    if (r == RT_IMAGE_OK) {
#ifdef _WIN32
        remove(path); /* rename() there does not replace an existing file */
#endif
        if (rename(tmp, path) != 0) {
            rt_image__fail(err, "%s: cannot rename %s into place: %s", path, tmp,
                           strerror(errno));
            r = RT_IMAGE_ERROR_IO;
        }
    }
    if (r != RT_IMAGE_OK) remove(tmp);
    return r;
}

static double rt_image__srgb(double x)
{
    return x <= 0.0031308 ? 12.92 * x : 1.055 * pow(x, 1.0 / 2.4) - 0.055;
}

RT_IMAGE_DEF float rt_image_srgb_encode(float linear)
{
    return (float)rt_image__srgb(linear);
}

RT_IMAGE_DEF float rt_image_srgb_decode(float encoded)
{
    double x = encoded;
    return (float)(x <= 0.04045 ? x / 12.92 : pow((x + 0.055) / 1.055, 2.4));
}

/* POV-Ray's 8-bit quantisation: encode, clamp, round to nearest. */
static unsigned char rt_image__to_8bit(float linear)
{
    double x = linear;
    if (!(x > 0.0)) return 0; /* negative, zero and NaN */
    if (x >= 1.0) return 255;
    return (unsigned char)floor(rt_image__srgb(x) * 255.0 + 0.5);
}

/* ---- PNG ---- */

/* Everything the libpng calls touch lives here, so that nothing in a function that calls
   setjmp() changes between setjmp() and a longjmp() out of libpng. */
typedef struct rt_image__png {
    const char *path;
    rt_image_error *err;
    FILE *file;
    png_structp png;
    png_infop info;
    unsigned char *pixels;
    png_bytep *rows;
    int width, height;
    int out_of_memory;
} rt_image__png;

static void rt_image__png_error(png_structp png, png_const_charp msg)
{
    rt_image__png *job = (rt_image__png *)png_get_error_ptr(png);
    /* libpng's "Read Error" and "Write Error" do not say why. */
    if (feof(job->file))
        rt_image__fail(job->err, "%s: the file ends early (%s)", job->path, msg);
    else if (errno)
        rt_image__fail(job->err, "%s: %s (%s)", job->path, msg, strerror(errno));
    else
        rt_image__fail(job->err, "%s: %s", job->path, msg);
    png_longjmp(png, 1);
}

static void rt_image__png_warning(png_structp png, png_const_charp msg)
{
    (void)png;
    (void)msg; /* libpng warns about harmless things (unknown chunks, bad CRCs in ancillaries) */
}

static int rt_image__png_encode(rt_image__png *job)
{
    errno = 0;
    if (setjmp(png_jmpbuf(job->png))) return 0;
    png_init_io(job->png, job->file);
    png_set_IHDR(job->png, job->info, (png_uint_32)job->width, (png_uint_32)job->height, 8,
                 PNG_COLOR_TYPE_RGB, PNG_INTERLACE_NONE, PNG_COMPRESSION_TYPE_DEFAULT,
                 PNG_FILTER_TYPE_DEFAULT);
    png_set_sRGB_gAMA_and_cHRM(job->png, job->info, PNG_sRGB_INTENT_PERCEPTUAL);
    /* zlib level 3 rather than its default 6: files about a third larger, written in about half
       the time (0.07 s of a 1280 x 960 render that traces in 0.7 s) */
    png_set_compression_level(job->png, 3);
    png_set_rows(job->png, job->info, job->rows);
    png_write_png(job->png, job->info, PNG_TRANSFORM_IDENTITY, NULL);
    return 1;
}

RT_IMAGE_DEF rt_image_result rt_image_write_png(const char *path, const float *rgb, int width,
                                                int height, rt_image_error *err)
{
    rt_image__png job;
    rt_image_result r = rt_image__check_write(path, rgb, width, height, err);
    char *tmp;
    size_t i, n;
    int y;
    if (r != RT_IMAGE_OK) return r;
    if (!(tmp = rt_image__temp_name(path, err))) return RT_IMAGE_ERROR_OUT_OF_MEMORY;
    memset(&job, 0, sizeof job);
    job.path = path;
    job.err = err;
    job.width = width;
    job.height = height;
    n = (size_t)width * (size_t)height * 3;
    job.pixels = (unsigned char *)RT_IMAGE_MALLOC(n);
    job.rows = (png_bytep *)RT_IMAGE_MALLOC((size_t)height * sizeof(png_bytep));
    if (!job.pixels || !job.rows) {
        rt_image__fail(err, "%s: out of memory", path);
        r = RT_IMAGE_ERROR_OUT_OF_MEMORY;
        goto done;
    }
    for (i = 0; i < n; i++) job.pixels[i] = rt_image__to_8bit(rgb[i]);
    for (y = 0; y < height; y++) job.rows[y] = job.pixels + (size_t)y * (size_t)width * 3;

    if (!(job.file = fopen(tmp, "wb"))) {
        rt_image__fail(err, "%s: cannot create %s: %s", path, tmp, strerror(errno));
        r = RT_IMAGE_ERROR_IO;
        goto done;
    }
    job.png = png_create_write_struct(PNG_LIBPNG_VER_STRING, &job, rt_image__png_error,
                                      rt_image__png_warning);
    if (job.png) job.info = png_create_info_struct(job.png);
    if (!job.png || !job.info) {
        rt_image__fail(err, "%s: out of memory", path);
        r = RT_IMAGE_ERROR_OUT_OF_MEMORY;
    } else if (!rt_image__png_encode(&job)) {
        r = RT_IMAGE_ERROR_IO;
    }
    png_destroy_write_struct(&job.png, &job.info);
    /* A full disk often shows only here, when the last buffered bytes are written. */
    if (fclose(job.file) != 0 && r == RT_IMAGE_OK) {
        rt_image__fail(err, "%s: cannot write %s: %s", path, tmp, strerror(errno));
        r = RT_IMAGE_ERROR_IO;
    }
    r = rt_image__commit(tmp, path, r, err);
done:
    RT_IMAGE_FREE(job.pixels);
    RT_IMAGE_FREE(job.rows);
    RT_IMAGE_FREE(tmp);
    return r;
}

static int rt_image__png_decode(rt_image__png *job)
{
    png_uint_32 w, h;
    size_t rowbytes;
    int y, depth, type;
    errno = 0;
    if (setjmp(png_jmpbuf(job->png))) return 0;
    png_init_io(job->png, job->file);
    png_set_sig_bytes(job->png, 8);
    png_read_info(job->png, job->info);
    w = png_get_image_width(job->png, job->info);
    h = png_get_image_height(job->png, job->info);
    type = png_get_color_type(job->png, job->info);
    if (w > (1u << 24) || h > (1u << 24) ||
        (double)w * h > (double)(SIZE_MAX / (3 * sizeof(float))))
        png_error(job->png, "image too large");
    /* Expand everything to 8- or 16-bit RGB without touching the values' encoding. */
    if (type == PNG_COLOR_TYPE_PALETTE) png_set_palette_to_rgb(job->png);
    if (type == PNG_COLOR_TYPE_GRAY || type == PNG_COLOR_TYPE_GRAY_ALPHA)
        png_set_gray_to_rgb(job->png);
    if (type == PNG_COLOR_TYPE_GRAY) png_set_expand_gray_1_2_4_to_8(job->png);
    /* Also drops the alpha that expanding a palette with a tRNS chunk adds. */
    png_set_strip_alpha(job->png);
    png_set_interlace_handling(job->png);
    png_read_update_info(job->png, job->info);
    depth = png_get_bit_depth(job->png, job->info);
    rowbytes = png_get_rowbytes(job->png, job->info);
    if (png_get_channels(job->png, job->info) != 3 || (depth != 8 && depth != 16) ||
        rowbytes != (size_t)w * 3 * (size_t)(depth / 8))
        png_error(job->png, "unexpected pixel layout after conversion to RGB");
    job->width = (int)w;
    job->height = (int)h;
    job->pixels = (unsigned char *)RT_IMAGE_MALLOC(rowbytes * h);
    job->rows = (png_bytep *)RT_IMAGE_MALLOC((size_t)h * sizeof(png_bytep));
    if (!job->pixels || !job->rows) {
        job->out_of_memory = 1;
        png_error(job->png, "out of memory");
    }
    for (y = 0; y < (int)h; y++) job->rows[y] = job->pixels + (size_t)y * rowbytes;
    png_read_image(job->png, job->rows);
    png_read_end(job->png, NULL);
    return depth;
}

RT_IMAGE_DEF rt_image_result rt_image_read_png(const char *path, float **rgb, int *width,
                                               int *height, rt_image_error *err)
{
    rt_image__png job;
    unsigned char sig[8];
    rt_image_result r = RT_IMAGE_OK;
    float *out = NULL;
    size_t i, n;
    int depth = 0;
    rt_image__clear(err);
    if (rgb) *rgb = NULL;
    if (width) *width = 0;
    if (height) *height = 0;
    if (!path || !rgb || !width || !height) {
        rt_image__fail(err, "%s: rt_image_read_png needs a path and three outputs",
                       rt_image__name(path));
        return RT_IMAGE_ERROR_INVALID_ARGUMENT;
    }
    memset(&job, 0, sizeof job);
    job.path = path;
    job.err = err;
    if (!(job.file = fopen(path, "rb"))) {
        rt_image__fail(err, "%s: cannot open: %s", path, strerror(errno));
        return RT_IMAGE_ERROR_IO;
    }
    if (fread(sig, 1, 8, job.file) != 8 || png_sig_cmp(sig, 0, 8) != 0) {
        rt_image__fail(err, "%s: not a PNG file", path);
        fclose(job.file);
        return RT_IMAGE_ERROR_FORMAT;
    }
    job.png = png_create_read_struct(PNG_LIBPNG_VER_STRING, &job, rt_image__png_error,
                                     rt_image__png_warning);
    if (job.png) job.info = png_create_info_struct(job.png);
    if (!job.png || !job.info) {
        rt_image__fail(err, "%s: out of memory", path);
        r = RT_IMAGE_ERROR_OUT_OF_MEMORY;
    } else if (!(depth = rt_image__png_decode(&job))) {
        r = job.out_of_memory ? RT_IMAGE_ERROR_OUT_OF_MEMORY : RT_IMAGE_ERROR_FORMAT;
    }
    png_destroy_read_struct(&job.png, &job.info, NULL);
    fclose(job.file);
    if (r == RT_IMAGE_OK) {
        n = (size_t)job.width * (size_t)job.height * 3;
        if (!(out = (float *)RT_IMAGE_MALLOC(n * sizeof(float)))) {
            rt_image__fail(err, "%s: out of memory", path);
            r = RT_IMAGE_ERROR_OUT_OF_MEMORY;
        } else if (depth == 16) {
            for (i = 0; i < n; i++)
                out[i] = (float)((job.pixels[2 * i] << 8 | job.pixels[2 * i + 1]) / 65535.0);
        } else {
            for (i = 0; i < n; i++) out[i] = (float)(job.pixels[i] / 255.0);
        }
    }
    RT_IMAGE_FREE(job.pixels);
    RT_IMAGE_FREE(job.rows);
    if (r == RT_IMAGE_OK) {
        *rgb = out;
        *width = job.width;
        *height = job.height;
    }
    return r;
}

/* ---- OpenEXR ---- */

typedef struct rt_image__exr {
    const char *path;
    rt_image_error *err;
    exr_result_t (*compress)(exr_encode_pipeline_t *enc); /* the library's, when writing */
} rt_image__exr;

/* OpenEXR reports through this callback (on the calling thread) rather than to stderr. */
static void rt_image__exr_error(exr_const_context_t ctx, exr_result_t code, const char *msg)
{
    void *user = NULL;
    rt_image__exr *job;
    if (exr_get_user_data(ctx, &user) != EXR_ERR_SUCCESS || !user) return;
    job = (rt_image__exr *)user;
    rt_image__fail(job->err, "%s: %s (%s)", job->path, msg ? msg : "error",
                   exr_get_error_code_as_string(code));
}

static rt_image_result rt_image__exr_result(exr_result_t rv, const rt_image__exr *job,
                                            const char *what)
{
    if (rv == EXR_ERR_SUCCESS) return RT_IMAGE_OK;
    rt_image__fail(job->err, "%s: %s failed: %s", job->path, what,
                   exr_get_default_error_message(rv));
    if (rv == EXR_ERR_OUT_OF_MEMORY) return RT_IMAGE_ERROR_OUT_OF_MEMORY;
    if (rv == EXR_ERR_FILE_ACCESS || rv == EXR_ERR_READ_IO || rv == EXR_ERR_WRITE_IO)
        return RT_IMAGE_ERROR_IO;
    return RT_IMAGE_ERROR_FORMAT;
}

/* The channel's offset (0, 1, 2) in an RGB pixel, or -1. */
static int rt_image__exr_rgb(const char *name)
{
    if (!name || !name[0] || name[1]) return -1;
    return name[0] == 'R' ? 0 : name[0] == 'G' ? 1 : name[0] == 'B' ? 2 : -1;
}

/* Points the channels of one chunk at interleaved float RGB rows: to read from them when
   encoding, to write to them when decoding (a NULL pointer skips the channel). */
static void rt_image__exr_point(exr_coding_channel_info_t *ch, int n, const float *src,
                                float *dst, int width)
{
    int c, k;
    for (c = 0; c < n; c++) {
        k = rt_image__exr_rgb(ch[c].channel_name);
        ch[c].user_bytes_per_element = 4;
        ch[c].user_data_type = (uint16_t)EXR_PIXEL_FLOAT;
        ch[c].user_pixel_stride = 3 * (int32_t)sizeof(float);
        ch[c].user_line_stride = 3 * (int32_t)sizeof(float) * width;
        if (src)
            ch[c].encode_from_ptr = k < 0 ? NULL : (const uint8_t *)(src + k);
        else
            ch[c].decode_to_ptr = k < 0 ? NULL : (uint8_t *)(dst + k);
    }
}

/* A chunk whose stored size equals its raw size is read back as raw bytes, but OpenEXRCore
   (3.1.5, and every release before OpenEXR PR #2307) keeps its ZIP output when that output
   is exactly as long as the packed data (OpenEXR issue #2306): such a chunk came back as
   garbage. Where compressing does not make a chunk smaller, store the packed bytes, as the
   format wants (and as the library itself does where the output is longer). */
static exr_result_t rt_image__exr_compress(exr_encode_pipeline_t *enc)
{
    const rt_image__exr *job = (const rt_image__exr *)enc->encoding_user_data;
    exr_result_t rv = job->compress(enc);
    if (rv == EXR_ERR_SUCCESS && enc->compressed_bytes >= enc->packed_bytes &&
        enc->compressed_buffer != enc->packed_buffer) {
        if (enc->compressed_alloc_size < enc->packed_bytes) return EXR_ERR_CORRUPT_CHUNK;
        memcpy(enc->compressed_buffer, enc->packed_buffer, (size_t)enc->packed_bytes);
        enc->compressed_bytes = (size_t)enc->packed_bytes;
    }
    return rv;
}

static rt_image_result rt_image__exr_write(const char *tmp, const char *path, const float *rgb,
                                           int width, int height, exr_pixel_type_t type,
                                           rt_image_error *err)
{
    static const char *const names[3] = {"R", "G", "B"};
    exr_context_initializer_t init = EXR_DEFAULT_CONTEXT_INITIALIZER;
    exr_context_t ctx = NULL;
    exr_encode_pipeline_t enc;
    exr_chunk_info_t chunk;
    exr_result_t rv;
    rt_image__exr job;
    int32_t lines = 0;
    int part = 0, c, y, started = 0;

    job.path = path;
    job.err = err;
    job.compress = NULL;
    init.error_handler_fn = rt_image__exr_error;
    init.user_data = &job;
    memset(&enc, 0, sizeof enc);
    rv = exr_start_write(&ctx, tmp, EXR_WRITE_FILE_DIRECTLY, &init);
    if (rv != EXR_ERR_SUCCESS) {
        rt_image__fail(err, "%s: cannot create %s: %s", path, tmp, strerror(errno));
        if (ctx) exr_finish(&ctx);
        return rt_image__exr_result(rv, &job, "exr_start_write");
    }
    rv = exr_add_part(ctx, NULL, EXR_STORAGE_SCANLINE, &part);
    if (rv == EXR_ERR_SUCCESS)
        rv = exr_initialize_required_attr_simple(ctx, part, width, height, EXR_COMPRESSION_ZIP);
    for (c = 0; c < 3 && rv == EXR_ERR_SUCCESS; c++)
        rv = exr_add_channel(ctx, part, names[c], type, EXR_PERCEPTUALLY_LOGARITHMIC, 1, 1);
    if (rv == EXR_ERR_SUCCESS) rv = exr_write_header(ctx);
    if (rv == EXR_ERR_SUCCESS) rv = exr_get_scanlines_per_chunk(ctx, part, &lines);
    if (rv == EXR_ERR_SUCCESS && lines <= 0) rv = EXR_ERR_INVALID_ATTR;
    for (y = 0; y < height && rv == EXR_ERR_SUCCESS; y += lines) {
        rv = exr_write_scanline_chunk_info(ctx, part, y, &chunk);
        if (rv != EXR_ERR_SUCCESS) break;
        rv = started ? exr_encoding_update(ctx, part, &chunk, &enc)
                     : exr_encoding_initialize(ctx, part, &chunk, &enc);
        if (rv != EXR_ERR_SUCCESS) break;
        rt_image__exr_point(enc.channels, enc.channel_count, rgb + (size_t)y * width * 3, NULL,
                            width);
        if (!started) {
            rv = exr_encoding_choose_default_routines(ctx, part, &enc);
            if (rv == EXR_ERR_SUCCESS && enc.compress_fn) {
                job.compress = enc.compress_fn;
                enc.compress_fn = rt_image__exr_compress;
                enc.encoding_user_data = &job;
            }
        }
        started = 1;
        if (rv == EXR_ERR_SUCCESS) rv = exr_encoding_run(ctx, part, &enc);
    }
    if (started) exr_encoding_destroy(ctx, &enc);
    /* exr_finish() writes the chunk offsets: only then is the file whole */
    if (rv == EXR_ERR_SUCCESS)
        rv = exr_finish(&ctx);
    else
        exr_finish(&ctx);
    return rt_image__exr_result(rv, &job, "writing");
}

static rt_image_result rt_image__write_exr_as(const char *path, const float *rgb, int width,
                                              int height, exr_pixel_type_t type,
                                              rt_image_error *err)
{
    rt_image_result r = rt_image__check_write(path, rgb, width, height, err);
    char *tmp;
    if (r != RT_IMAGE_OK) return r;
    if (!(tmp = rt_image__temp_name(path, err))) return RT_IMAGE_ERROR_OUT_OF_MEMORY;
    r = rt_image__exr_write(tmp, path, rgb, width, height, type, err);
    r = rt_image__commit(tmp, path, r, err);
    RT_IMAGE_FREE(tmp);
    return r;
}

RT_IMAGE_DEF rt_image_result rt_image_write_exr(const char *path, const float *rgb, int width,
                                                int height, rt_image_error *err)
{
    return rt_image__write_exr_as(path, rgb, width, height, EXR_PIXEL_FLOAT, err);
}

RT_IMAGE_DEF rt_image_result rt_image_write_exr_half(const char *path, const float *rgb,
                                                     int width, int height,
                                                     rt_image_error *err)
{
    return rt_image__write_exr_as(path, rgb, width, height, EXR_PIXEL_HALF, err);
}

/* Checks the header: scanline, a sane data window, full-resolution R, G and B. */
static rt_image_result rt_image__exr_header(exr_context_t ctx, const rt_image__exr *job,
                                            exr_attr_box2i_t *dw, int *width, int *height)
{
    static const char *const names[3] = {"R", "G", "B"};
    const exr_attr_chlist_t *list = NULL;
    exr_storage_t storage;
    exr_result_t rv;
    int64_t w, h;
    int found[3] = {0, 0, 0}, c, k;
    char have[256];
    size_t used = 0;

    rv = exr_get_storage(ctx, 0, &storage);
    if (rv != EXR_ERR_SUCCESS) return rt_image__exr_result(rv, job, "reading the header");
    if (storage != EXR_STORAGE_SCANLINE) {
        rt_image__fail(job->err, "%s: only scanline images are supported, not %s", job->path,
                       storage == EXR_STORAGE_TILED ? "tiled ones" : "deep data");
        return RT_IMAGE_ERROR_FORMAT;
    }
    rv = exr_get_data_window(ctx, 0, dw);
    if (rv == EXR_ERR_SUCCESS) rv = exr_get_channels(ctx, 0, &list);
    if (rv != EXR_ERR_SUCCESS || !list) return rt_image__exr_result(rv, job, "reading the header");
    w = (int64_t)dw->max.x - dw->min.x + 1;
    h = (int64_t)dw->max.y - dw->min.y + 1;
    if (w <= 0 || h <= 0 || w > (1 << 24) || h > (1 << 24) ||
        (double)w * h > (double)(SIZE_MAX / (3 * sizeof(float)))) {
        rt_image__fail(job->err, "%s: unusable data window (%d, %d) - (%d, %d)", job->path,
                       (int)dw->min.x, (int)dw->min.y, (int)dw->max.x, (int)dw->max.y);
        return RT_IMAGE_ERROR_FORMAT;
    }
    have[0] = 0;
    for (c = 0; c < list->num_channels; c++) {
        const exr_attr_chlist_entry_t *e = list->entries + c;
        const char *name = e->name.str ? e->name.str : "";
        if (used < sizeof have)
            used += (size_t)snprintf(have + used, sizeof have - used, "%s%s", c ? ", " : "",
                                     name);
        if ((k = rt_image__exr_rgb(name)) < 0) continue;
        if (e->x_sampling != 1 || e->y_sampling != 1) {
            rt_image__fail(job->err, "%s: channel %s is subsampled (%d x %d), which is not "
                           "supported", job->path, name, (int)e->x_sampling,
                           (int)e->y_sampling);
            return RT_IMAGE_ERROR_FORMAT;
        }
        found[k] = 1;
    }
    for (k = 0; k < 3; k++) {
        if (!found[k]) {
            rt_image__fail(job->err, "%s: no channel named %s (the file has %s)", job->path,
                           names[k], list->num_channels ? have : "no channels");
            return RT_IMAGE_ERROR_MISSING_CHANNEL;
        }
    }
    *width = (int)w;
    *height = (int)h;
    return RT_IMAGE_OK;
}

RT_IMAGE_DEF rt_image_result rt_image_read_exr(const char *path, float **rgb, int *width,
                                               int *height, rt_image_error *err)
{
    exr_context_initializer_t init = EXR_DEFAULT_CONTEXT_INITIALIZER;
    exr_context_t ctx = NULL;
    exr_decode_pipeline_t dec;
    exr_chunk_info_t chunk;
    exr_attr_box2i_t dw;
    exr_result_t rv = EXR_ERR_SUCCESS;
    rt_image__exr job;
    rt_image_result r;
    float *out = NULL;
    int32_t lines = 0;
    int w = 0, h = 0, y, started = 0;
    FILE *probe;

    rt_image__clear(err);
    if (rgb) *rgb = NULL;
    if (width) *width = 0;
    if (height) *height = 0;
    if (!path || !rgb || !width || !height) {
        rt_image__fail(err, "%s: rt_image_read_exr needs a path and three outputs",
                       rt_image__name(path));
        return RT_IMAGE_ERROR_INVALID_ARGUMENT;
    }
    /* OpenEXR's own message for a missing file does not say why. */
    if (!(probe = fopen(path, "rb"))) {
        rt_image__fail(err, "%s: cannot open: %s", path, strerror(errno));
        return RT_IMAGE_ERROR_IO;
    }
    fclose(probe);
    job.path = path;
    job.err = err;
    init.error_handler_fn = rt_image__exr_error;
    init.user_data = &job;
    memset(&dec, 0, sizeof dec);
    rv = exr_start_read(&ctx, path, &init);
    if (rv != EXR_ERR_SUCCESS) {
        r = rt_image__exr_result(rv, &job, "reading the header");
        if (ctx) exr_finish(&ctx);
        /* The file could be opened, so it is not an (intact) OpenEXR file. */
        return r == RT_IMAGE_ERROR_IO ? RT_IMAGE_ERROR_FORMAT : r;
    }
    r = rt_image__exr_header(ctx, &job, &dw, &w, &h);
    if (r == RT_IMAGE_OK) {
        rv = exr_get_scanlines_per_chunk(ctx, 0, &lines);
        if (rv == EXR_ERR_SUCCESS && lines <= 0) rv = EXR_ERR_INVALID_ATTR;
        if (rv != EXR_ERR_SUCCESS) r = rt_image__exr_result(rv, &job, "reading the header");
    }
    if (r == RT_IMAGE_OK) {
        out = (float *)RT_IMAGE_MALLOC((size_t)w * (size_t)h * 3 * sizeof(float));
        if (!out) {
            rt_image__fail(err, "%s: out of memory", path);
            r = RT_IMAGE_ERROR_OUT_OF_MEMORY;
        }
    }
    for (y = 0; r == RT_IMAGE_OK && y < h; y += lines) {
        rv = exr_read_scanline_chunk_info(ctx, 0, dw.min.y + y, &chunk);
        if (rv == EXR_ERR_SUCCESS) {
            rv = started ? exr_decoding_update(ctx, 0, &chunk, &dec)
                         : exr_decoding_initialize(ctx, 0, &chunk, &dec);
        }
        if (rv == EXR_ERR_SUCCESS) {
            started = 1;
            if (chunk.start_y < dw.min.y || chunk.start_y + chunk.height > dw.max.y + 1 ||
                chunk.width != w) {
                rt_image__fail(err, "%s: corrupt chunk table (chunk at line %d)", path,
                               (int)chunk.start_y);
                r = RT_IMAGE_ERROR_FORMAT;
                break;
            }
            rt_image__exr_point(dec.channels, dec.channel_count, NULL,
                                out + (size_t)(chunk.start_y - dw.min.y) * (size_t)w * 3, w);
            rv = exr_decoding_choose_default_routines(ctx, 0, &dec);
        }
        if (rv == EXR_ERR_SUCCESS) rv = exr_decoding_run(ctx, 0, &dec);
        if (rv != EXR_ERR_SUCCESS) r = rt_image__exr_result(rv, &job, "reading the pixels");
    }
    if (started) exr_decoding_destroy(ctx, &dec);
    exr_finish(&ctx);
    if (r != RT_IMAGE_OK) {
        RT_IMAGE_FREE(out);
        return r;
    }
    *rgb = out;
    *width = w;
    *height = h;
    return RT_IMAGE_OK;
}

/* ---- by extension ---- */

static int rt_image__has_ext(const char *path, const char *ext)
{
    size_t n = strlen(path), m = strlen(ext), i;
    if (n <= m) return 0;
    for (i = 0; i < m; i++) {
        char a = path[n - m + i];
        if (a >= 'A' && a <= 'Z') a = (char)(a - 'A' + 'a');
        if (a != ext[i]) return 0;
    }
    return 1;
}

static rt_image_result rt_image__from_rt(rt_result r, const char *path, const char *what,
                                         rt_image_error *err)
{
    if (r == RT_OK) return RT_IMAGE_OK;
    rt_image__fail(err, "%s: %s failed: %s", path, what, rt_result_string(r));
    if (r == RT_ERROR_INVALID_ARGUMENT) return RT_IMAGE_ERROR_INVALID_ARGUMENT;
    if (r == RT_ERROR_OUT_OF_MEMORY) return RT_IMAGE_ERROR_OUT_OF_MEMORY;
    return RT_IMAGE_ERROR_IO;
}

RT_IMAGE_DEF rt_image_result rt_image_write(const char *path, const float *rgb, int width,
                                            int height, rt_image_error *err)
{
    rt_image_result r = rt_image__check_write(path, rgb, width, height, err);
    if (r != RT_IMAGE_OK) return r;
    if (rt_image__has_ext(path, ".png")) return rt_image_write_png(path, rgb, width, height, err);
    if (rt_image__has_ext(path, ".exr")) return rt_image_write_exr(path, rgb, width, height, err);
    if (rt_image__has_ext(path, ".ppm"))
        return rt_image__from_rt(rt_write_ppm(path, rgb, width, height), path, "rt_write_ppm",
                                 err);
    if (rt_image__has_ext(path, ".pfm"))
        return rt_image__from_rt(rt_write_pfm(path, rgb, width, height), path, "rt_write_pfm",
                                 err);
    rt_image__fail(err, "%s: unknown image format (expected .png, .exr, .ppm or .pfm)", path);
    return RT_IMAGE_ERROR_UNKNOWN_FORMAT;
}

RT_IMAGE_DEF rt_image_result rt_image_read(const char *path, float **rgb, int *width,
                                           int *height, rt_image_error *err)
{
    if (path && rt_image__has_ext(path, ".png"))
        return rt_image_read_png(path, rgb, width, height, err);
    if (path && rt_image__has_ext(path, ".exr"))
        return rt_image_read_exr(path, rgb, width, height, err);
    rt_image__clear(err);
    if (rgb) *rgb = NULL;
    if (width) *width = 0;
    if (height) *height = 0;
    rt_image__fail(err, "%s: unknown image format (expected .png or .exr)",
                   rt_image__name(path));
    return path ? RT_IMAGE_ERROR_UNKNOWN_FORMAT : RT_IMAGE_ERROR_INVALID_ARGUMENT;
}

RT_IMAGE_DEF void rt_image_free(float *rgb)
{
    RT_IMAGE_FREE(rgb);
}

RT_IMAGE_DEF const char *rt_image_result_string(rt_image_result r)
{
    switch (r) {
    case RT_IMAGE_OK: return "ok";
    case RT_IMAGE_ERROR_INVALID_ARGUMENT: return "invalid argument";
    case RT_IMAGE_ERROR_OUT_OF_MEMORY: return "out of memory";
    case RT_IMAGE_ERROR_IO: return "input/output error";
    case RT_IMAGE_ERROR_FORMAT: return "invalid or unsupported file format";
    case RT_IMAGE_ERROR_MISSING_CHANNEL: return "missing channel";
    case RT_IMAGE_ERROR_UNKNOWN_FORMAT: return "unknown file extension";
    }
    return "unknown result";
}

#ifdef __cplusplus
}
#endif
#endif /* RT_IMAGE_IMPLEMENTATION_DONE */
#endif /* RT_IMAGE_IMPLEMENTATION */

/*
MIT License

Copyright (c) 2026 the rt authors

Permission is hereby granted, free of charge, to any person obtaining a copy of this software
and associated documentation files (the "Software"), to deal in the Software without
restriction, including without limitation the rights to use, copy, modify, merge, publish,
distribute, sublicense, and/or sell copies of the Software, and to permit persons to whom the
Software is furnished to do so, subject to the following conditions:

The above copyright notice and this permission notice shall be included in all copies or
substantial portions of the Software.

THE SOFTWARE IS PROVIDED "AS IS", WITHOUT WARRANTY OF ANY KIND, EXPRESS OR IMPLIED, INCLUDING
BUT NOT LIMITED TO THE WARRANTIES OF MERCHANTABILITY, FITNESS FOR A PARTICULAR PURPOSE AND
NONINFRINGEMENT. IN NO EVENT SHALL THE AUTHORS OR COPYRIGHT HOLDERS BE LIABLE FOR ANY CLAIM,
DAMAGES OR OTHER LIABILITY, WHETHER IN AN ACTION OF CONTRACT, TORT OR OTHERWISE, ARISING FROM,
OUT OF OR IN CONNECTION WITH THE SOFTWARE OR THE USE OR OTHER DEALINGS IN THE SOFTWARE.
*/
