/* image.c - image_map pigments: PNG (libpng), JPEG (libjpeg), GIF (giflib) and TGA files mapped onto objects as POV-Ray 3.7 does.

   The pigment's point (in its own space) becomes image coordinates by the map type: planar
   (0: x and y, the image's unit square on z = 0, repeated), spherical (1: longitude from +x
   towards +z, latitude from the equator), cylindrical (2: the angle around y, height y) or
   torus (5: major radius 1). Image rows go up with y. A point off a `once` image is clear
   white (transmit 1). interpolate 2 (bilinear), 3 (bicubic) and 4 (normalised distance)
   blend the pixels around the point; without it the pixel under the point is taken.

   Colours are read as POV-Ray 3.7 reads them: a 3.7 scene decodes the file by its gamma
   (the gAMA or sRGB chunk, else sRGB; `gamma G` or `gamma srgb` overrides it) to linear
   light and encodes it for assumed_gamma; an older scene with assumed_gamma takes the file
   as encoded with assumed_gamma unless the file or `gamma` says otherwise; an older scene
   without it uses the stored values as they are. Alpha becomes transmit (1 - alpha);
   `filter all F` and `transmit all F` add to every pixel, `filter N, F` and `transmit N, F`
   set palette entry N's (colour-mapped files only).

   JPEG files (libjpeg) are read as POV-Ray reads them: 8-bit RGB, grey files included.
   GIF files (giflib) are colour-mapped pictures, mapped as colour-mapped PNG files are (their
   first image; a transparent index is not read). A height_field also reads POT files (`pot "file"`):
   Fractint's continuous potential, a GIF twice as wide as the field whose left half holds
   the high bytes of 16-bit heights and right half the low bytes (as palette indices).
   TGA files (read here) are colour-mapped, true-colour (alpha in 32 bits) or grey, run-length
   encoded or not; their pixels are taken as PNG's are.
   Other file formats are refused where they are named: the project reads PNG, JPEG, GIF, TGA. */
#include "pv.h"

#include <math.h>
#include <png.h>
#include <setjmp.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
/* after stdio.h, which jpeglib.h needs */
#include <jpeglib.h>
#include <gif_lib.h>

#define PV_PI 3.14159265358979323846

typedef struct pv_image {
    int w, h;
    int indexed;                   /* colour-mapped: idx and pal; else px */
    int npal;
    float pal[256][5];
    unsigned char *idx;
    float *px;                     /* rgbft per pixel, row 0 at the top */
    int map_type, interpolate, once;
    int use_index;                 /* bump_map: heights by palette index (indexed then set) */
    float all_filter, all_transmit;    /* added to each pixel of a file that is not colour-mapped */
    double inv[3][4];              /* world to the image's space (to its last warp's frame) */
    pv_warps warps;                /* warp { ... } */
    int turbulent;                 /* the pigment's own turbulence, after the warps */
    pov_turbulence turb;
    const pov_pattern_tables *tables;   /* the warps' noise and cell points */
} pv_image;

/* What the PNG file holds, with its values normalised to 0..1 */
typedef struct pv_png {
    const unsigned char *data;
    size_t len, at;
    char msg[200];
    int w, h, indexed, npal, channels;
    int depth;                     /* 8 or 16 bits per value (1, 2, 4 widened to 8) */
    double gamma;                  /* the file's decoding gamma; 0: none; -1: sRGB */
    float pal[256][4];             /* rgba */
    unsigned char *idx;
    float *v;                      /* channels values per pixel (grey [alpha] or rgb [alpha]) */
} pv_png;

static void pv_png_read(png_structp png, png_bytep out, png_size_t n)
{
    pv_png *f = (pv_png *)png_get_io_ptr(png);
    if (n > f->len - f->at) png_error(png, "the file ends early");
    memcpy(out, f->data + f->at, n);
    f->at += n;
}

static void pv_png_error(png_structp png, png_const_charp msg)
{
    pv_png *f = (pv_png *)png_get_error_ptr(png);
    snprintf(f->msg, sizeof f->msg, "%s", msg);
    png_longjmp(png, 1);
}

static void pv_png_warning(png_structp png, png_const_charp msg) { (void)png; (void)msg; }

/* Decodes f->data; 0 with f->msg on failure. The buffers are malloc'd (the caller frees them). */
static int pv_png_decode(pv_png *f)
{
    png_structp png;
    png_infop info;
    png_bytep *volatile rows = NULL;
    unsigned char *volatile pixels = NULL;
    png_uint_32 w, h;
    int depth, type, y;
    volatile int ok = 0;
    size_t rowbytes, i, n;
    if (f->len < 8 || png_sig_cmp(f->data, 0, 8) != 0) { snprintf(f->msg, sizeof f->msg, "not a PNG file"); return 0; }
    png = png_create_read_struct(PNG_LIBPNG_VER_STRING, f, pv_png_error, pv_png_warning);
    info = png ? png_create_info_struct(png) : NULL;
    if (!png || !info) {
        snprintf(f->msg, sizeof f->msg, "out of memory");
        png_destroy_read_struct(&png, &info, NULL);
        return 0;
    }
    if (setjmp(png_jmpbuf(png))) goto done;
    png_set_read_fn(png, f, pv_png_read);
    png_read_info(png, info);
    w = png_get_image_width(png, info);
    h = png_get_image_height(png, info);
    type = png_get_color_type(png, info);
    depth = png_get_bit_depth(png, info);
    if (w > 32768 || h > 32768) png_error(png, "image larger than 32768 pixels a side");
    f->w = (int)w;
    f->h = (int)h;
    if (png_get_valid(png, info, PNG_INFO_sRGB)) f->gamma = -1;
    else if (png_get_valid(png, info, PNG_INFO_gAMA)) {
        double g = 0;
        png_get_gAMA(png, info, &g);
        if (g > 0) f->gamma = 1 / g;
    }
    if (type == PNG_COLOR_TYPE_PALETTE) {
        png_colorp pal;
        png_bytep trans = NULL;
        int np = 0, nt = 0, k;
        f->indexed = 1;
        png_get_PLTE(png, info, &pal, &np);
        if (png_get_valid(png, info, PNG_INFO_tRNS)) png_get_tRNS(png, info, &trans, &nt, NULL);
        f->npal = np;
        for (k = 0; k < np && k < 256; k++) {
            f->pal[k][0] = pal[k].red / 255.0f;
            f->pal[k][1] = pal[k].green / 255.0f;
            f->pal[k][2] = pal[k].blue / 255.0f;
            f->pal[k][3] = k < nt ? trans[k] / 255.0f : 1.0f;
        }
        if (depth < 8) png_set_packing(png);
    } else {
        if (png_get_valid(png, info, PNG_INFO_tRNS)) png_set_tRNS_to_alpha(png);
        if (depth < 8) png_set_expand_gray_1_2_4_to_8(png);
    }
    png_set_interlace_handling(png);
    png_read_update_info(png, info);
    depth = png_get_bit_depth(png, info);
    f->channels = png_get_channels(png, info);
    f->depth = depth;
    rowbytes = png_get_rowbytes(png, info);
    if ((depth != 8 && depth != 16) || rowbytes != (size_t)w * f->channels * (depth / 8))
        png_error(png, "an unexpected pixel layout");
    pixels = (unsigned char *)malloc(rowbytes * h);
    rows = (png_bytep *)malloc(h * sizeof *rows);
    if (!pixels || !rows) png_error(png, "out of memory");
    for (y = 0; y < (int)h; y++) rows[y] = pixels + (size_t)y * rowbytes;
    png_read_image(png, rows);
    png_read_end(png, NULL);
    n = (size_t)w * h * f->channels;
    if (f->indexed) {
        f->idx = (unsigned char *)malloc(n ? n : 1);
        if (!f->idx) png_error(png, "out of memory");
        memcpy(f->idx, pixels, n);
        for (i = 0; i < n; i++)
            if (f->idx[i] >= f->npal) png_error(png, "a pixel's palette index is past the palette");
    } else {
        f->v = (float *)malloc((n ? n : 1) * sizeof *f->v);
        if (!f->v) png_error(png, "out of memory");
        for (i = 0; i < n; i++)
            f->v[i] = depth == 16 ? (float)((pixels[2 * i] << 8 | pixels[2 * i + 1]) / 65535.0)
                                  : (float)(pixels[i] / 255.0);
    }
    ok = 1;
done:
    png_destroy_read_struct(&png, &info, NULL);
    free(rows);
    free(pixels);
    return ok;
}

/* ---- JPEG (libjpeg) ---- */

/* libjpeg's error handler, which must not return: back to pv_jpeg_decode with the message */
typedef struct pv_jpeg_err {
    struct jpeg_error_mgr mgr;
    jmp_buf jump;
    pv_png *f;
} pv_jpeg_err;

static void pv_jpeg_error(j_common_ptr c)
{
    pv_jpeg_err *e = (pv_jpeg_err *)c->err;
    char msg[JMSG_LENGTH_MAX];
    c->err->format_message(c, msg);
    snprintf(e->f->msg, sizeof e->f->msg, "%s", msg);
    longjmp(e->jump, 1);
}

/* A corrupt stream is an error, not a warning to decode past (libjpeg's default goes on
   with grey filled in). */
static void pv_jpeg_warning(j_common_ptr c, int level)
{
    if (level < 0) pv_jpeg_error(c);
}

/* Decodes f->data as POV-Ray 3.7 reads JPEG files: always as 8-bit RGB, grey files too (so a
   grey file's heights are its level times 257, as renders of grey JPEG height fields show,
   not the greyscale rule of a grey PNG), with libjpeg's default decoding (its integer DCT,
   smooth chroma upsampling) and no gamma of the file's own (f->gamma 0). 0 with f->msg on
   failure; f->v is malloc'd. */
static int pv_jpeg_decode(pv_png *f)
{
    struct jpeg_decompress_struct c;
    pv_jpeg_err e;
    unsigned char *volatile row = NULL;
    volatile int ok = 0;
    size_t i, n, x;
    if (f->len < 3 || f->data[0] != 0xFF || f->data[1] != 0xD8) { snprintf(f->msg, sizeof f->msg, "not a JPEG file"); return 0; }
    c.err = jpeg_std_error(&e.mgr);
    e.mgr.error_exit = pv_jpeg_error;
    e.mgr.emit_message = pv_jpeg_warning;
    e.f = f;
    if (setjmp(e.jump)) goto done;
    jpeg_create_decompress(&c);
    jpeg_mem_src(&c, (unsigned char *)f->data, (unsigned long)f->len);
    jpeg_read_header(&c, TRUE);
    if (c.image_width > 32768 || c.image_height > 32768) {
        snprintf(f->msg, sizeof f->msg, "image larger than 32768 pixels a side");
        goto done;
    }
    if (c.jpeg_color_space == JCS_CMYK || c.jpeg_color_space == JCS_YCCK) {
        snprintf(f->msg, sizeof f->msg, "a CMYK JPEG file (rt reads grey and colour JPEG files only)");
        goto done;
    }
    c.out_color_space = JCS_RGB;
    jpeg_start_decompress(&c);
    f->w = (int)c.output_width;
    f->h = (int)c.output_height;
    f->channels = c.output_components;
    f->depth = 8;
    n = (size_t)f->w * f->channels;
    row = (unsigned char *)malloc(n ? n : 1);
    f->v = (float *)malloc((n ? n * f->h : 1) * sizeof *f->v);
    if (!row || !f->v) { snprintf(f->msg, sizeof f->msg, "out of memory"); goto done; }
    for (i = 0; i < (size_t)f->h; i++) {
        JSAMPROW r = row;
        if (jpeg_read_scanlines(&c, &r, 1) != 1) { snprintf(f->msg, sizeof f->msg, "the file ends early"); goto done; }
        for (x = 0; x < n; x++) f->v[i * n + x] = (float)(row[x] / 255.0);
    }
    jpeg_finish_decompress(&c);
    ok = 1;
done:
    jpeg_destroy_decompress(&c);
    free(row);
    return ok;
}

/* ---- GIF (giflib) ---- */

static int pv_gif_read(GifFileType *g, GifByteType *out, int n)
{
    pv_png *f = (pv_png *)g->UserData;
    size_t k = n < 0 ? 0 : (size_t)n;
    if (k > f->len - f->at) k = f->len - f->at;
    memcpy(out, f->data + f->at, k);
    f->at += k;
    return (int)k;
}

/* Decodes f->data's first image as a colour-mapped picture (its own colour map, else the
   file's), as POV-Ray reads GIF files: palette indices, every entry opaque, no gamma of the
   file's own. 0 with f->msg on failure; f->idx is malloc'd. */
static int pv_gif_decode(pv_png *f)
{
    GifFileType *g;
    const SavedImage *im;
    const ColorMapObject *cm;
    int err = 0, k;
    size_t n;
    if (f->len < 6 || (memcmp(f->data, "GIF87a", 6) != 0 && memcmp(f->data, "GIF89a", 6) != 0)) {
        snprintf(f->msg, sizeof f->msg, "not a GIF file");
        return 0;
    }
    g = DGifOpen(f, pv_gif_read, &err);
    if (!g) { snprintf(f->msg, sizeof f->msg, "%s", GifErrorString(err)); return 0; }
    if (DGifSlurp(g) != GIF_OK) {
        const char *m = GifErrorString(g->Error);
        snprintf(f->msg, sizeof f->msg, "%s", m ? m : "a broken GIF file");
        DGifCloseFile(g, &err);
        return 0;
    }
    im = g->ImageCount > 0 ? &g->SavedImages[0] : NULL;
    cm = im && im->ImageDesc.ColorMap ? im->ImageDesc.ColorMap : g->SColorMap;
    if (!im || !im->RasterBits || !cm || im->ImageDesc.Width < 1 || im->ImageDesc.Height < 1) {
        snprintf(f->msg, sizeof f->msg, im && !cm ? "a GIF file without a colour map" : "a GIF file without an image");
        DGifCloseFile(g, &err);
        return 0;
    }
    f->w = im->ImageDesc.Width;
    f->h = im->ImageDesc.Height;
    f->indexed = 1;
    f->depth = 8;
    f->npal = cm->ColorCount > 256 ? 256 : cm->ColorCount;
    for (k = 0; k < f->npal; k++) {
        f->pal[k][0] = (float)(cm->Colors[k].Red / 255.0);
        f->pal[k][1] = (float)(cm->Colors[k].Green / 255.0);
        f->pal[k][2] = (float)(cm->Colors[k].Blue / 255.0);
        f->pal[k][3] = 1;
    }
    n = (size_t)f->w * f->h;
    f->idx = (unsigned char *)malloc(n);
    if (!f->idx) { snprintf(f->msg, sizeof f->msg, "out of memory"); DGifCloseFile(g, &err); return 0; }
    memcpy(f->idx, im->RasterBits, n);
    DGifCloseFile(g, &err);
    for (n = 0; n < (size_t)f->w * f->h; n++)
        if (f->idx[n] >= f->npal) { snprintf(f->msg, sizeof f->msg, "a pixel's colour index is past the colour map"); return 0; }
    return 1;
}

/* ---- TGA ---- */

/* Decodes f->data as a Targa file: colour-mapped (type 1), true-colour (2: 15/16, 24 or 32
   bits, the last with alpha) or grey (3), run-length encoded or not (9, 10, 11), rows from
   the bottom unless the descriptor says top; no gamma of the file's own. 0 with f->msg on
   failure; f->idx or f->v is malloc'd. */
static int pv_tga_decode(pv_png *f)
{
    const unsigned char *d = f->data;
    size_t at, n, i, cmap_at, bpp_bytes;
    int type, bpp, cmap_len, cmap_first, cmap_bits, top, rle, k;
    if (f->len < 18) { snprintf(f->msg, sizeof f->msg, "not a TGA file (shorter than its header)"); return 0; }
    type = d[2];
    rle = type >= 9;
    bpp = d[16];
    cmap_first = d[3] | d[4] << 8;
    cmap_len = d[5] | d[6] << 8;
    cmap_bits = d[7];
    f->w = d[12] | d[13] << 8;
    f->h = d[14] | d[15] << 8;
    top = (d[17] & 0x20) != 0;
    if ((type != 1 && type != 2 && type != 3 && type != 9 && type != 10 && type != 11) || d[1] > 1 ||
        (type % 8 == 1 && (d[1] != 1 || bpp != 8 || (cmap_bits != 24 && cmap_bits != 32))) ||
        (type % 8 == 2 && bpp != 15 && bpp != 16 && bpp != 24 && bpp != 32) || (type % 8 == 3 && bpp != 8) ||
        (d[17] & 0x10)) {
        snprintf(f->msg, sizeof f->msg, "not a TGA file rt reads (colour-mapped 8-bit, true-colour 15 to 32-bit, grey 8-bit)");
        return 0;
    }
    if (f->w < 1 || f->h < 1) { snprintf(f->msg, sizeof f->msg, "a TGA file without pixels"); return 0; }
    cmap_at = 18 + d[0];
    at = cmap_at + (d[1] ? (size_t)cmap_len * (cmap_bits / 8) : 0);
    if (at > f->len) { snprintf(f->msg, sizeof f->msg, "the file ends early"); return 0; }
    f->depth = 8;
    bpp_bytes = (size_t)(bpp + 7) / 8;
    n = (size_t)f->w * f->h;
    if (type % 8 == 1) {
        f->indexed = 1;
        f->npal = cmap_first + cmap_len > 256 ? 256 : cmap_first + cmap_len;
        for (k = 0; k < f->npal; k++) {
            const unsigned char *e = d + cmap_at + (size_t)(k - cmap_first) * (cmap_bits / 8);
            if (k < cmap_first) continue;
            f->pal[k][0] = (float)(e[2] / 255.0);
            f->pal[k][1] = (float)(e[1] / 255.0);
            f->pal[k][2] = (float)(e[0] / 255.0);
            f->pal[k][3] = cmap_bits == 32 ? (float)(e[3] / 255.0) : 1;
        }
        f->idx = (unsigned char *)malloc(n);
        if (!f->idx) { snprintf(f->msg, sizeof f->msg, "out of memory"); return 0; }
    } else {
        f->channels = type % 8 == 3 ? 1 : bpp == 32 ? 4 : 3;
        f->v = (float *)malloc(n * f->channels * sizeof *f->v);
        if (!f->v) { snprintf(f->msg, sizeof f->msg, "out of memory"); return 0; }
    }
    for (i = 0; i < n;) {
        size_t count = 1, j;
        int run = 0;
        if (rle) {
            if (at >= f->len) break;
            run = d[at] & 0x80;
            count = (size_t)(d[at] & 0x7f) + 1;
            at++;
        }
        for (j = 0; j < count && i < n; j++, i++) {
            const unsigned char *p;
            size_t row, o;
            if (!run || j == 0) {
                if (bpp_bytes > f->len - at) { i = n + 1; break; }
                p = d + at;
                at += bpp_bytes;
            } else {
                p = d + at - bpp_bytes;
            }
            row = i / f->w;
            o = (top ? row : f->h - 1 - row) * f->w + i % f->w;
            if (f->indexed) f->idx[o] = p[0];
            else if (f->channels == 1) f->v[o] = (float)(p[0] / 255.0);
            else {
                float *v = f->v + o * f->channels;
                if (bpp <= 16) {
                    unsigned w = p[0] | p[1] << 8;
                    v[0] = (float)(((w >> 10) & 31) / 31.0);
                    v[1] = (float)(((w >> 5) & 31) / 31.0);
                    v[2] = (float)((w & 31) / 31.0);
                } else {
                    v[0] = (float)(p[2] / 255.0);
                    v[1] = (float)(p[1] / 255.0);
                    v[2] = (float)(p[0] / 255.0);
                    if (bpp == 32) v[3] = (float)(p[3] / 255.0);
                }
            }
        }
    }
    if (i != n) { snprintf(f->msg, sizeof f->msg, "the file ends early"); return 0; }
    if (f->indexed)
        for (i = 0; i < n; i++)
            if (f->idx[i] >= f->npal || f->idx[i] < cmap_first) {
                snprintf(f->msg, sizeof f->msg, "a pixel's colour index is outside the colour map");
                return 0;
            }
    return 1;
}

/* ---- gamma ---- */

static double pv_srgb_to_linear(double v) { return v <= 0.04045 ? v / 12.92 : pow((v + 0.055) / 1.055, 2.4); }

/* A stored value to the scene's working space: decoded by dec (0: not at all; -1: sRGB),
   encoded by the working gamma enc (0: not at all). */
static float pv_gamma_value(double v, double dec, double enc)
{
    double l;
    if (dec == 0) return (float)v;
    l = dec < 0 ? pv_srgb_to_linear(v) : pow(v, dec);
    return (float)(enc == 0 || enc == 1 ? l : pow(l, 1 / enc));
}

/* ---- looking up colours (POV-Ray's image_colour_at) ---- */

static double pv_wrap(double v, double n)
{
    double r = v - floor(v / n) * n;
    return r >= n || r < 0 ? 0 : r;
}

static void pv_pixel(const pv_image *I, double x, double y, double c[5])
{
    int ix, iy, k;
    const float *p;
    if (I->once) {
        ix = x < 0 ? 0 : x >= I->w ? I->w - 1 : (int)x;
        iy = y < 0 ? 0 : y >= I->h ? I->h - 1 : (int)y;
    } else {
        ix = (int)pv_wrap(x, I->w);
        iy = (int)pv_wrap(y, I->h);
        if (ix >= I->w) ix = I->w - 1;
        if (iy >= I->h) iy = I->h - 1;
    }
    if (I->indexed) {
        p = I->pal[I->idx[(size_t)iy * I->w + ix]];
        for (k = 0; k < 5; k++) c[k] = p[k];
    } else {
        p = I->px + 5 * ((size_t)iy * I->w + ix);
        for (k = 0; k < 5; k++) c[k] = p[k];
        c[3] += I->all_filter;
        c[4] += I->all_transmit;
    }
}

static void pv_cubic(double f[4], double x)
{
    double p = x - (int)x, q = 1 - p;
    f[0] = -0.5 * p * q * q;
    f[1] = 0.5 * q * (q * (3 * p + 1) + 1);
    f[2] = 0.5 * p * (p * (3 * q + 1) + 1);
    f[3] = -0.5 * q * p * p;
}

static void pv_colour_at(const pv_image *I, double x, double y, double c[5])
{
    double s[5], w[4];
    int i, j, k, ix, iy;
    if (I->interpolate != 2 && I->interpolate != 3 && I->interpolate != 4) { pv_pixel(I, x, y, c); return; }
    x += 0.5;
    y += 0.5;
    ix = (int)x;
    iy = (int)y;
    for (k = 0; k < 5; k++) c[k] = 0;
    if (I->interpolate == 3) {
        double fx[4], fy[4];
        pv_cubic(fx, x);
        pv_cubic(fy, y);
        for (i = 0; i < 4; i++)
            for (j = 0; j < 4; j++) {
                pv_pixel(I, ix + i - 2, iy + j - 2, s);
                for (k = 0; k < 5; k++) c[k] += s[k] * fx[i] * fy[j];
            }
        return;
    }
    {
        double p = x - ix, q = y - iy;
        /* the four pixels: (ix, iy), (ix - 1, iy), (ix, iy - 1), (ix - 1, iy - 1) */
        if (I->interpolate == 2) {
            w[0] = p * q; w[1] = (1 - p) * q; w[2] = p * (1 - q); w[3] = (1 - p) * (1 - q);
        } else {
            double sum = 0;
            w[0] = 1 / ((1 - p) * (1 - p) + (1 - q) * (1 - q));
            w[1] = 1 / (p * p + (1 - q) * (1 - q));
            w[2] = 1 / ((1 - p) * (1 - p) + q * q);
            w[3] = 1 / (p * p + q * q);
            for (i = 0; i < 4; i++) sum += w[i];
            for (i = 0; i < 4; i++) w[i] /= sum;
        }
        for (i = 0; i < 4; i++) {
            pv_pixel(I, ix - (i & 1), iy - (i >> 1), s);
            for (k = 0; k < 5; k++) c[k] += s[k] * w[i];
        }
    }
}

/* The angle of (x, z) from +x towards +z, 0..2 pi */
static double pv_theta(double x, double z, double len)
{
    double t;
    if (z == 0) return x > 0 ? 0 : PV_PI;
    t = acos(x / len);
    return z < 0 ? 2 * PV_PI - t : t;
}

/* The image coordinates of a point (POV-Ray's map_pos); 0 where it is off the image. */
static int pv_map(const pv_image *I, double x, double y, double z, double *u, double *v)
{
    double W = I->w, H = I->h, len;
    switch (I->map_type) {
    case 1:                            /* spherical */
        len = sqrt(x * x + y * y + z * z);
        if (len == 0) return 0;
        x /= len; y /= len; z /= len;
        *v = (0.5 + asin(y) / PV_PI) * H;
        len = sqrt(x * x + z * z);
        *u = len == 0 ? 0 : pv_theta(x, z, len) / (2 * PV_PI) * W;
        break;
    case 2:                            /* cylindrical */
        if (I->once && (y < 0 || y > 1)) return 0;
        *v = fmod(y * H, H);
        len = sqrt(x * x + y * y + z * z);
        if (len == 0) return 0;
        x /= len; z /= len;
        len = sqrt(x * x + z * z);
        if (len == 0) return 0;
        *u = pv_theta(x, z, len) / (2 * PV_PI) * W;
        break;
    case 5: {                          /* torus, major radius 1 */
        double theta, phi;
        len = sqrt(x * x + z * z);
        if (len == 0) return 0;
        theta = -pv_theta(x, z, len);
        x = len - 1;
        len = sqrt(x * x + y * y);
        phi = acos(-x / len);
        if (y > 0) phi = 2 * PV_PI - phi;
        *u = theta / (2 * PV_PI) * -W;
        *v = phi / (2 * PV_PI) * H;
        break;
    }
    default:                           /* planar */
        if (I->once && (x < 0 || x > 1 || y < 0 || y > 1)) return 0;
        *u = fmod(x * W, W);
        *v = fmod(y * H, H);
        break;
    }
    *u += 1e-10;                       /* POV-Ray's EPSILON */
    *v += 1e-10;
    if (I->once && (*u >= W || *v >= H || *u < 0 || *v < 0)) return 0;
    *u = pv_wrap(*u, W);
    *v = pv_wrap(-*v, H);              /* image rows run down */
    return 1;
}

static rt_rgbft pv_image_program(rt_vec3 p, const struct rt_hit *hit, void *user)
{
    const pv_image *I = (const pv_image *)user;
    const double (*m)[4] = I->inv;
    double x = m[0][0] * p.x + m[0][1] * p.y + m[0][2] * p.z + m[0][3];
    double y = m[1][0] * p.x + m[1][1] * p.y + m[1][2] * p.z + m[1][3];
    double z = m[2][0] * p.x + m[2][1] * p.y + m[2][2] * p.z + m[2][3];
    double u, v, c[5];
    rt_rgbft out;
    (void)hit;
    if (I->warps.n || I->turbulent) {
        pov_vec3 q;
        q.x = x; q.y = y; q.z = z;
        if (I->warps.n) q = pv_warps_apply(&I->warps, I->tables, q);
        if (I->turbulent) q = pov_turbulence_warp(&I->tables->noise, q, &I->turb);
        x = q.x; y = q.y; z = q.z;
    }
    if (!pv_map(I, x, y, z, &u, &v)) { out.r = out.g = out.b = 1; out.f = 0; out.t = 1; return out; }
    pv_colour_at(I, u, v, c);
    out.r = (float)c[0]; out.g = (float)c[1]; out.b = (float)c[2]; out.f = (float)c[3]; out.t = (float)c[4];
    return out;
}

/* ---- parsing ---- */

/* The named file's bytes (pv_alloc'd), found as #include finds files; noun names the kind
   of file in the errors. */
char *pv_find_file(pv_parser *P, const pv_pos *pos, const char *name, const char *noun, size_t *len)
{
    static const char *const default_lib = "/usr/share/povray-3.7/include";
    const char *dirs[3 + 64];
    int nd = 0, i, missing = 1;
    char *buf = NULL;
    *len = 0;
    if (P->opt.no_includes) pv_fail(P, pos, "%s files are disabled (as #include)", noun);
    if (name[0] == '/') dirs[nd++] = NULL;
    else {
        dirs[nd++] = P->main_dir;
        dirs[nd++] = P->src[P->nsrc - 1]->dir;
        if (P->opt.library_paths)
            for (i = 0; i < P->opt.library_path_count && nd < (int)(sizeof dirs / sizeof *dirs); i++)
                dirs[nd++] = P->opt.library_paths[i];
        else dirs[nd++] = default_lib;
    }
    for (i = 0; i < nd && missing; i++) {
        size_t dl = dirs[i] ? strlen(dirs[i]) : 0, nl = strlen(name);
        char *path = (char *)pv_alloc(P, dl + nl + 2);
        if (dirs[i]) { memcpy(path, dirs[i], dl); path[dl] = '/'; memcpy(path + dl + 1, name, nl + 1); }
        else memcpy(path, name, nl + 1);
        buf = pv_read_file(P, pos, path, len, &missing);
        pv_free(P, path);
    }
    if (!buf) pv_fail(P, pos, "cannot find the %s file \"%s\"", noun, name);
    return buf;
}

/* Reads and decodes the named image file of the PV_IMAGE_ format. */
static void pv_image_load(pv_parser *P, const pv_pos *pos, const char *name, int format, pv_png *f)
{
    size_t len;
    char *buf = pv_find_file(P, pos, name, "image", &len);
    memset(f, 0, sizeof *f);
    f->data = (const unsigned char *)buf;
    f->len = len;
    if (!(format == PV_IMAGE_JPEG ? pv_jpeg_decode(f) : format == PV_IMAGE_GIF || format == PV_IMAGE_POT ? pv_gif_decode(f)
                                                          : format == PV_IMAGE_TGA ? pv_tga_decode(f) : pv_png_decode(f))) {
        free(f->idx);
        free(f->v);
        pv_free(P, buf);
        pv_fail(P, pos, "%s: %s", name, f->msg);
    }
    pv_free(P, buf);
}

/* The greyscale 0.297 r + 0.589 g + 0.114 b of a grey level v in single precision, summed
   in that order: it falls just below v for about a third of the 8-bit levels, and POV-Ray's
   8-bit grey heights keep that. The products of two floats are exact in double, so the
   result is the same whether or not a compiler fuses them into the additions. */
static float pv_hf_grey(float v)
{
    float a = (float)((double)0.297f * v), b = (float)((double)0.589f * v), c = (float)((double)0.114f * v);
    float ab = (float)((double)a + b);
    return (float)((double)ab + c);
}

/* height_field's heights from a PNG, JPEG, GIF, TGA or POT file, as POV-Ray 3.7 takes them from the pixels: a
   16-bit value h (palette: the index times 256; 8-bit grey: the greyscale of the level cut
   to 8 bits, times 257; grey with alpha and 16-bit grey: the grey level times 65535; colour
   of 16 bits: its greyscale times 65535; colour of 8 bits: red the high byte, green the low
   one; POT: the left half's index the high byte, the right half's the low one), as h / 65536 (renders of every 8-bit level and of random colours read back
   exactly so). The stored values are taken as they are unless gamma (the height_field's
   own; -1: sRGB) decodes grey and 16-bit colour values first. Kept (pv_keep); row 0 is
   the image's bottom row. */
float *pv_image_heights(pv_parser *P, const pv_pos *pos, const char *name, int format, double gamma, int *w, int *h)
{
    pv_png f;
    float *out;
    int x, y;
    double dec;
    pv_image_load(P, pos, name, format, &f);
    dec = gamma;
    if (format == PV_IMAGE_POT) {
        /* Fractint's continuous potential: the left half's indices the high bytes of the
           16-bit heights, the right half's the low bytes */
        if (f.w % 2) {
            free(f.idx);
            pv_fail(P, pos, "%s: a POT file is twice as wide as its height field, so of even width (this one is %d pixels wide)",
                    name, f.w);
        }
        *w = f.w / 2; *h = f.h;
        out = (float *)pv_keep(P, (size_t)*w * f.h * sizeof *out + 1);
        for (y = 0; y < f.h; y++)
            for (x = 0; x < *w; x++) {
                size_t i = (size_t)y * f.w + x;
                out[(size_t)(f.h - 1 - y) * *w + x] = (float)((f.idx[i] * 256 + f.idx[i + *w]) / 65536.0);
            }
        free(f.idx);
        return out;
    }
    *w = f.w; *h = f.h;
    out = (float *)pv_keep(P, (size_t)f.w * f.h * sizeof *out + 1);
    for (y = 0; y < f.h; y++)
        for (x = 0; x < f.w; x++) {
            size_t i = (size_t)y * f.w + x;
            const float *v = f.v ? f.v + i * f.channels : NULL;
            long hv;
            if (f.indexed) hv = (long)f.idx[i] * 256;
            else if (f.channels == 1 && f.depth == 8) hv = (long)(pv_hf_grey(pv_gamma_value(v[0], dec, 0)) * 255.0f) * 257;
            else if (f.channels <= 2) hv = (long)(pv_gamma_value(v[0], dec, 0) * 65535.0f);
            else if (f.depth == 16)
                hv = (long)((0.297f * pv_gamma_value(v[0], dec, 0) + 0.589f * pv_gamma_value(v[1], dec, 0) +
                             0.114f * pv_gamma_value(v[2], dec, 0)) * 65535.0f);
            else hv = lround(v[0] * 255.0) * 256 + lround(v[1] * 255.0);
            if (hv < 0) hv = 0;
            if (hv > 65535) hv = 65535;
            out[(size_t)(f.h - 1 - y) * f.w + x] = (float)(hv / 65536.0);
        }
    free(f.idx);
    free(f.v);
    return out;
}

static int pv_ends_with(const char *s, const char *end)
{
    size_t a = strlen(s), b = strlen(end), i;
    if (a < b) return 0;
    for (i = 0; i < b; i++)
        if ((s[a - b + i] | 0x20) != end[i]) return 0;
    return 1;
}

/* The file of an image_map or a height_field, just after its '{': png, jpeg, gif or tga "file"
   (a height_field's pot "file" too) or a name ending in .png, .jpg, .jpeg, .gif or .tga, then gamma (G or srgb: -1; 0 where none is given)
   and premultiplied; *fpos the file's place, *format its PV_IMAGE_ kind. noun and block name
   the kind of file and the block in the errors. */
char *pv_image_file(pv_parser *P, const char *noun, const char *block, pv_pos *fpos, double *gamma, int *format)
{
    static const char *const formats[] = { "iff", "ppm", "pgm", "tiff", "bmp", "exr", "hdr", "sys", "pot" };
    /* POT files are heights: a height_field's only, named by the keyword (POV-Ray does not
       tell them by extension) */
    int pot = strcmp(noun, "height_field") == 0;
    const char *read = pot ? "PNG, JPEG, GIF, TGA and pot" : "PNG, JPEG, GIF and TGA";
    char *name;
    int typed;
    size_t i;
    *gamma = 0;
    pv_next(P);
    *fpos = P->tok.pos;
    typed = P->tok.type == TK_KW && (P->tok.kw == K_png || P->tok.kw == K_jpeg || P->tok.kw == K_gif ||
                                     P->tok.kw == K_tga || (pot && P->tok.kw == K_pot));
    if (P->tok.type == TK_KW && !typed) {
        for (i = 0; i < sizeof formats / sizeof *formats; i++)
            if (strcmp(pv_kw_name(P->tok.kw), formats[i]) == 0)
                pv_fail(P, fpos, "%s %s files are not supported by rt (%s only)", formats[i], noun, read);
    }
    if (typed) *format = P->tok.kw == K_jpeg ? PV_IMAGE_JPEG : P->tok.kw == K_gif ? PV_IMAGE_GIF
                         : P->tok.kw == K_pot ? PV_IMAGE_POT : P->tok.kw == K_tga ? PV_IMAGE_TGA : PV_IMAGE_PNG;
    else {
        pv_unget(P);
        if (!pv_starts_string(P, &P->tok)) {
            char what[120];
            snprintf(what, sizeof what, "png, jpeg, gif, tga%s and a file name, or a file name, in the %s", pot ? ", pot" : "", block);
            pv_expected(P, what);
        }
    }
    name = pv_string(P);
    if (!typed) {
        if (pv_ends_with(name, ".png")) *format = PV_IMAGE_PNG;
        else if (pv_ends_with(name, ".jpg") || pv_ends_with(name, ".jpeg")) *format = PV_IMAGE_JPEG;
        else if (pv_ends_with(name, ".gif")) *format = PV_IMAGE_GIF;
        else if (pv_ends_with(name, ".tga")) *format = PV_IMAGE_TGA;
        else pv_fail(P, fpos, "\"%s\": only %s %s files are supported by rt (write the format's keyword before the name)", name, read, noun);
    }
    for (;;) {                         /* gamma and premultiplied come right after the name */
        pv_next(P);
        if (P->tok.type == TK_KW && P->tok.kw == K_gamma) {
            pv_next(P);
            if (P->tok.type == TK_KW && P->tok.kw == K_srgb) *gamma = -1;
            else {
                pv_unget(P);
                *gamma = pv_float(P);
                if (!(*gamma > 0)) pv_fail(P, &P->tok.pos, "gamma value must be positive");
            }
            continue;
        }
        if (P->tok.type == TK_KW && P->tok.kw == K_premultiplied) {
            (void)pv_float(P);         /* only files with alpha are affected: PNG's is not premultiplied */
            continue;
        }
        pv_unget(P);
        return name;
    }
}

/* The mapping options that image_map, bump_map and material_map share, at the keyword
   (once, interpolate or map_type), which kp locates. */
static void pv_image_mapping(pv_parser *P, pv_image *I, const pv_pos *kp)
{
    int kw = P->tok.kw;
    double v;
    if (kw == K_once) { I->once = 1; return; }
    v = pv_float(P);
    if (kw == K_interpolate) {
        if (v != 2 && v != 3 && v != 4) pv_fail(P, kp, "interpolate must be 2, 3 or 4 (have %g)", v);
        I->interpolate = (int)v;
    } else {
        if (v != 0 && v != 1 && v != 2 && v != 5) pv_fail(P, kp, "map_type %g is not supported by rt (0, 1, 2 and 5 are)", v);
        I->map_type = (int)v;
    }
}

/* image_map { ... } in a pigment; P->tok is image_map */
void pv_parse_image_map(pv_parser *P, pv_pigment *pg)
{
    pv_pos pos = P->tok.pos, fpos;
    pv_image *I = (pv_image *)pv_keep(P, sizeof *I);
    pv_png f;
    char *name;
    double dec, enc, gamma;
    int k, format;
    size_t i, n;
    pv_expect(P, '{');
    pv_enter(P);
    name = pv_image_file(P, "image", "image_map", &fpos, &gamma, &format);
    pv_image_load(P, &fpos, name, format, &f);
    I->w = f.w;
    I->h = f.h;
    I->indexed = f.indexed;
    /* the file's gamma, as POV-Ray 3.7 decides it */
    enc = P->has_gamma ? P->gamma : 1;
    if (pv_effective_version(P) >= 3.7 - 1e-9) dec = gamma ? gamma : f.gamma ? f.gamma : -1;
    else if (P->has_gamma) dec = gamma ? gamma : f.gamma ? f.gamma : P->gamma;
    else { dec = gamma; enc = 0; }
    if (I->indexed) {
        I->npal = f.npal;
        for (k = 0; k < f.npal; k++) {
            for (i = 0; i < 3; i++) I->pal[k][i] = pv_gamma_value(f.pal[k][i], dec, enc);
            I->pal[k][3] = 0;
            I->pal[k][4] = 1 - f.pal[k][3];
        }
        n = (size_t)f.w * f.h;
        I->idx = (unsigned char *)pv_keep(P, n ? n : 1);
        memcpy(I->idx, f.idx, n);
    } else {
        int ch = f.channels, grey = ch <= 2, alpha = ch == 2 || ch == 4;
        n = (size_t)f.w * f.h;
        I->px = (float *)pv_keep(P, 5 * (n ? n : 1) * sizeof(float));
        for (i = 0; i < n; i++) {
            const float *s = f.v + i * ch;
            float *d = I->px + 5 * i;
            for (k = 0; k < 3; k++) d[k] = pv_gamma_value(s[grey ? 0 : k], dec, enc);
            d[3] = 0;
            d[4] = alpha ? 1 - s[ch - 1] : 0;
        }
    }
    free(f.idx);
    free(f.v);
    for (;;) {
        pv_pos kp;
        pv_next(P);
        kp = P->tok.pos;
        if (P->tok.type == '}') break;
        if (P->tok.type == TK_KW) {
            switch (P->tok.kw) {
            case K_once: case K_interpolate: case K_map_type: pv_image_mapping(P, I, &kp); continue;
            case K_use_color: case K_use_colour: case K_use_index: continue;   /* pigments use colours */
            case K_filter: case K_transmit: {
                int ft = P->tok.kw == K_filter ? 3 : 4;
                pv_next(P);
                if (P->tok.type == TK_KW && P->tok.kw == K_all) {
                    double v = pv_float(P);
                    if (ft == 3) I->all_filter = (float)v; else I->all_transmit = (float)v;
                    if (I->indexed)
                        for (k = 0; k < I->npal; k++) I->pal[k][ft] = (float)v;
                } else {
                    double r, v;
                    pv_unget(P);
                    r = pv_float(P);
                    if (!I->indexed)
                        pv_fail(P, &kp, "%s with a palette entry needs a colour-mapped image", ft == 3 ? "filter" : "transmit");
                    k = (int)(r + 0.01);
                    if (k < 0 || k >= I->npal) pv_fail(P, &kp, "palette entry %d is out of range (the file has %d)", k, I->npal);
                    pv_expect(P, ',');
                    v = pv_float(P);
                    I->pal[k][ft] = (float)v;
                }
                continue;
            }
            }
        }
        pv_expected(P, "once, interpolate, map_type, use_color, use_index, filter, transmit or '}' in the image_map");
    }
    pv_leave(P);
    pg->pattern = 0;
    pg->checker = 0;
    pg->pos = pos;
    pg->image = I;
    /* a turbulence written after the image starts from POV-Ray's octaves, omega and lambda */
    if (!pg->pat.turbulent) pg->pat.turb = pov_turbulence_default();
}

/* The image pigment as an rt.h pigment program; texw: the pigment's owner's space to world */
int pv_image_program_of(pv_parser *P, const pv_pigment *pg, const pv_xf *texw, rt_pigment *out)
{
    pv_image *I = (pv_image *)pv_keep(P, sizeof *I);
    pv_xf x;
    int k, opaque = 1;
    size_t i, n = (size_t)((const pv_image *)pg->image)->w * ((const pv_image *)pg->image)->h;
    if (!pv_xf_of(texw, pg, &x)) pv_fail(P, &pg->pos, "the pigment's transform is singular");
    *I = *(const pv_image *)pg->image;     /* the pixels are shared */
    I->turbulent = pg->pat.turbulent;
    I->turb = pg->pat.turb;
    pv_warps_build(pg, texw, I->inv, &I->warps);
    I->tables = pv_pattern_tables(P);
    if (I->indexed) {
        for (k = 0; k < I->npal; k++)
            if (I->pal[k][3] != 0 || I->pal[k][4] != 0) opaque = 0;
    } else {
        if (I->all_filter != 0 || I->all_transmit != 0) opaque = 0;
        for (i = 0; i < n && opaque; i++)
            if (I->px[5 * i + 3] != 0 || I->px[5 * i + 4] != 0) opaque = 0;
    }
    if (I->once) opaque = 0;           /* clear off the image */
    out->program = pv_image_program;
    out->user = I;
    out->opaque = opaque;
    return 1;
}

/* ---- bump_map ---- */

/* A bump map's height at image coordinates (x, y): the palette index times the amount
   (use_index), else the greyscale 0.297 r + 0.589 g + 0.114 b of the stored values (no
   gamma: POV-Ray takes the file's values as heights), a grey file's cut to its levels as
   POV-Ray stores grey images. */
static double pv_bump_height(const pv_image *I, double x, double y)
{
    double c[5];
    if (I->indexed) {                  /* use_index: the nearest pixel's index */
        int ix, iy;
        ix = I->once ? (x < 0 ? 0 : x >= I->w ? I->w - 1 : (int)x) : (int)pv_wrap(x, I->w);
        iy = I->once ? (y < 0 ? 0 : y >= I->h ? I->h - 1 : (int)y) : (int)pv_wrap(y, I->h);
        if (ix >= I->w) ix = I->w - 1;
        if (iy >= I->h) iy = I->h - 1;
        return I->idx[(size_t)iy * I->w + ix];
    }
    pv_colour_at(I, x, y, c);
    return c[0];                       /* the grey height, stored in red (pv_parse_bump_map) */
}

/* n (unit, in the image's space) perturbed at the point q of that space. The heights h1 at
   the point and h2, h3 one pixel on, one row down and one column right and left, span the
   slopes (h2 - h3) / 2 across and (2 h1 - h2 - h3) / 2 up the image per pixel, times the
   amount; they tilt n in the frame of n, x = n x y (x where n is +-y) and x x n. */
void pv_bump_map_normal(const void *image, const double q[3], double amount, double n[3])
{
    const pv_image *I = (const pv_image *)image;
    double u, v, h1, h2, h3, a, b, bx, by, bz, len, xp[3], zp[3];
    int k;
    if (!pv_map(I, q[0], q[1], q[2], &u, &v)) return;
    h1 = amount * pv_bump_height(I, u, v);
    h2 = amount * pv_bump_height(I, u + 1 >= I->w ? u + 1 - I->w : u + 1, v + 1 >= I->h ? v + 1 - I->h : v + 1);
    h3 = amount * pv_bump_height(I, u - 1 < 0 ? u - 1 + I->w : u - 1, v + 1 >= I->h ? v + 1 - I->h : v + 1);
    a = (h2 - h3) / 2;
    b = (2 * h1 - h2 - h3) / 2;
    len = sqrt(a * a + 1 + b * b);
    bx = -a / len; by = 1 / len; bz = -b / len;
    xp[0] = -n[2]; xp[1] = 0; xp[2] = n[0];   /* n x y */
    len = sqrt(xp[0] * xp[0] + xp[2] * xp[2]);
    if (len < 1e-10) { xp[0] = 1; xp[2] = 0; len = 1; }
    xp[0] /= len; xp[2] /= len;
    zp[0] = xp[1] * n[2] - xp[2] * n[1];
    zp[1] = xp[2] * n[0] - xp[0] * n[2];
    zp[2] = xp[0] * n[1] - xp[1] * n[0];
    len = sqrt(zp[0] * zp[0] + zp[1] * zp[1] + zp[2] * zp[2]);
    if (len > 0) for (k = 0; k < 3; k++) zp[k] /= len;
    for (k = 0; k < 3; k++) n[k] = bx * xp[k] + by * n[k] + bz * zp[k];
    len = sqrt(n[0] * n[0] + n[1] * n[1] + n[2] * n[2]);
    if (len > 0) for (k = 0; k < 3; k++) n[k] /= len;
}

/* bump_map { png "file" map_type once interpolate use_index use_color bump_size }; P->tok
   is bump_map. The image's values are kept as they are stored (heights, no gamma). */
const void *pv_parse_bump_map(pv_parser *P, float *amount)
{
    pv_pos fpos;
    pv_image *I = (pv_image *)pv_keep(P, sizeof *I);
    pv_png f;
    char *name;
    double gamma;
    size_t i, n;
    int k, format;
    pv_expect(P, '{');
    pv_enter(P);
    name = pv_image_file(P, "image", "bump_map", &fpos, &gamma, &format);
    pv_image_load(P, &fpos, name, format, &f);
    I->w = f.w;
    I->h = f.h;
    I->indexed = f.indexed;
    n = (size_t)f.w * f.h;
    I->px = (float *)pv_keep(P, 5 * (n ? n : 1) * sizeof(float));
    if (I->indexed) {
        I->npal = f.npal;
        I->idx = (unsigned char *)pv_keep(P, n ? n : 1);
        memcpy(I->idx, f.idx, n);
    }
    for (i = 0; i < n; i++) {
        float *d = I->px + 5 * i, g;
        if (I->indexed) {
            const float *c = f.pal[f.idx[i]];
            g = 0.297f * c[0] + 0.589f * c[1] + 0.114f * c[2];
        } else if (f.channels <= 2) {
            double levels = f.depth == 16 ? 65535 : 255;
            g = (float)(floor(pv_hf_grey(f.v[i * f.channels]) * levels) / levels);
        } else {
            const float *c = f.v + i * f.channels;
            g = 0.297f * c[0] + 0.589f * c[1] + 0.114f * c[2];
        }
        for (k = 0; k < 3; k++) d[k] = g;
    }
    I->indexed = 0;                    /* heights by pixel; the index stays in idx */
    free(f.idx);
    free(f.v);
    for (;;) {
        pv_pos kp;
        pv_next(P);
        kp = P->tok.pos;
        if (P->tok.type == '}') break;
        if (P->tok.type == TK_KW) {
            switch (P->tok.kw) {
            case K_once: case K_interpolate: case K_map_type: pv_image_mapping(P, I, &kp); continue;
            case K_use_color: case K_use_colour: I->use_index = 0; continue;
            case K_use_index: I->use_index = 1; continue;
            case K_bump_size: *amount = (float)pv_float(P); continue;
            }
        }
        pv_expected(P, "once, interpolate, map_type, use_color, use_index, bump_size or '}' in the bump_map");
    }
    pv_leave(P);
    if (I->use_index && f.indexed) I->indexed = 1;
    return I;
}

/* ---- material_map ---- */

/* A material_map at render time: the image in its space, and the materials it picks */
typedef struct pv_matmap {
    pv_image img;                  /* idx: each pixel's texture number before the modulo */
    int count;
    const int *ids;                /* the textures' materials, after this block */
} pv_matmap;

/* The texture under the point, as POV-Ray 3.7 picks it (from its renders): the number k, a
   colour-mapped file's palette index or another file's stored red value as 0..255, picks
   texture k below the textures' count n, the last at k = n and k modulo n past it (for
   both kinds of file alike); off a `once` image, the first texture. With
   interpolate the numbers around the point are blended and the blend cut to an integer
   (so a texture between two numbers can show at their edges), not the textures. */
static int pv_matmap_program(rt_vec3 *at, const struct rt_hit *hit, void *user, int *ids, float *w)
{
    const pv_matmap *M = (const pv_matmap *)user;
    const pv_image *I = &M->img;
    const double (*m)[4] = I->inv;
    rt_vec3 p = *at;
    double x = m[0][0] * p.x + m[0][1] * p.y + m[0][2] * p.z + m[0][3];
    double y = m[1][0] * p.x + m[1][1] * p.y + m[1][2] * p.z + m[1][3];
    double z = m[2][0] * p.x + m[2][1] * p.y + m[2][2] * p.z + m[2][3];
    double u, v;
    int k = 0;
    (void)hit;
    if (I->warps.n || I->turbulent) {
        pov_vec3 q;
        q.x = x; q.y = y; q.z = z;
        if (I->warps.n) q = pv_warps_apply(&I->warps, I->tables, q);
        if (I->turbulent) q = pov_turbulence_warp(&I->tables->noise, q, &I->turb);
        x = q.x; y = q.y; z = q.z;
    }
    if (pv_map(I, x, y, z, &u, &v)) {
        double c[5];
        pv_colour_at(I, u, v, c);      /* the numbers, interpolated as colours are (pal[k][0] = k) */
        k = (int)c[0];
        k = k < M->count ? k : k == M->count ? M->count - 1 : k % M->count;
    }
    ids[0] = M->ids[k];
    w[0] = 1;
    return 1;
}

void pv_parse_material_map(pv_parser *P, pv_texture *T)
{
    pv_pos pos = P->tok.pos, fpos;
    pv_image *I = (pv_image *)pv_keep(P, sizeof *I);
    pv_texmap *tm = (pv_texmap *)pv_zalloc(P, sizeof *tm);
    pv_png f;
    char *name;
    double gamma;
    size_t i, n, cap = 0;
    int format;
    pv_expect(P, '{');
    pv_enter(P);
    name = pv_image_file(P, "image", "material_map", &fpos, &gamma, &format);
    pv_image_load(P, &fpos, name, format, &f);
    I->w = f.w;
    I->h = f.h;
    I->indexed = 1;
    I->npal = 256;
    for (i = 0; i < 256; i++) I->pal[i][0] = (float)i;
    n = (size_t)f.w * f.h;
    I->idx = (unsigned char *)pv_keep(P, n ? n : 1);
    for (i = 0; i < n; i++)
        I->idx[i] = f.indexed ? f.idx[i] : (unsigned char)lround(f.v[i * f.channels] * 255);
    free(f.idx);
    free(f.v);
    for (;;) {
        pv_pos kp;
        pv_next(P);
        kp = P->tok.pos;
        if (P->tok.type == '}') break;
        if (P->tok.type == TK_KW) {
            switch (P->tok.kw) {
            case K_once: case K_interpolate: case K_map_type: pv_image_mapping(P, I, &kp); continue;
            case K_texture:
                if (tm->count >= POV_COLOR_MAP_MAX)
                    pv_fail(P, &kp, "a material_map has more than %d textures", POV_COLOR_MAP_MAX);
                pv_grow(P, (void **)&tm->tex, &cap, (size_t)tm->count, sizeof *tm->tex);
                tm->tex[tm->count] = *pv_texture_layer(P, NULL);
                tm->pos[tm->count] = (float)tm->count;
                tm->count++;
                continue;
            }
        }
        pv_expected(P, "once, interpolate, map_type, texture or '}' in the material_map");
    }
    if (tm->count == 0) pv_fail(P, &pos, "a material_map needs at least one texture");
    pv_leave(P);
    pv_pigment_default(&T->pat);
    T->pat.pos = pos;
    T->pat.image = I;
    T->pat.pat.turb = pov_turbulence_default();
    T->tmap = tm;
}

/* The material of a material_map texture T whose textures are the materials ids */
void pv_material_map_material(pv_parser *P, const pv_texture *T, const pv_xf *texw, const int *ids, rt_material *m)
{
    const pv_pigment *pg = &T->pat;
    pv_matmap *M = (pv_matmap *)pv_keep(P, sizeof *M + (size_t)T->tmap->count * sizeof(int));
    int *mids = (int *)(void *)(M + 1), k;
    pv_xf x;
    if (!pv_xf_of(texw, pg, &x)) pv_fail(P, &T->pos, "the texture's transform is singular");
    M->img = *(const pv_image *)pg->image;     /* the pixels are shared */
    M->img.turbulent = pg->pat.turbulent;
    M->img.turb = pg->pat.turb;
    pv_warps_build(pg, texw, M->img.inv, &M->img.warps);
    M->img.tables = pv_pattern_tables(P);
    M->count = T->tmap->count;
    for (k = 0; k < M->count; k++) mids[k] = ids[k];
    M->ids = mids;
    m->pigment = rt_material_default().pigment;
    m->finish = rt_material_default().finish;
    m->map = pv_matmap_program;
    m->map_user = M;
}

/* ---- image_pattern ---- */

/* image_pattern's value at a point of pattern space: the value of the pixels under it
   (interpolated as image_map's colours, then held to 0..1 as POV-Ray does: bicubic's
   overshoot does not wrap), 0 off a `once` image. */
static double pv_image_pattern_value(const void *fn, double x, double y, double z)
{
    const pv_image *I = (const pv_image *)fn;
    double u, v, c[5];
    if (!pv_map(I, x, y, z, &u, &v)) return 0;
    pv_colour_at(I, u, v, c);
    return c[0] < 0 ? 0 : c[0] > 1 ? 1 : c[0];
}

/* image_pattern { png "file" [gamma G] once interpolate map_type use_alpha }, as POV-Ray
   3.7 takes the values (from its renders): the greyscale 0.297 r + 0.589 g + 0.114 b of the
   stored values (the file's gAMA and sRGB chunks ignored, only `gamma` decodes them), an
   8-bit grey file's cut to its 8-bit levels; with use_alpha, 1 - alpha (a grey file without
   alpha: its grey, an RGB one: its red). Each pixel's value is kept in red. P->tok is image_pattern. */
void pv_image_pattern_args(pv_parser *P, pov_pattern *pat)
{
    pv_pos fpos;
    pv_image *I = (pv_image *)pv_keep(P, sizeof *I);
    pv_png f;
    char *name;
    double gamma;
    size_t i, n;
    int format, use_alpha = 0;
    pv_expect(P, '{');
    pv_enter(P);
    name = pv_image_file(P, "image", "image_pattern", &fpos, &gamma, &format);
    pv_image_load(P, &fpos, name, format, &f);
    for (;;) {
        pv_pos kp;
        pv_next(P);
        kp = P->tok.pos;
        if (P->tok.type == '}') break;
        if (P->tok.type == TK_KW) {
            switch (P->tok.kw) {
            case K_once: case K_interpolate: case K_map_type: pv_image_mapping(P, I, &kp); continue;
            case K_use_alpha: use_alpha = 1; continue;
            }
        }
        pv_expected(P, "once, interpolate, map_type, use_alpha or '}' in the image_pattern");
    }
    pv_leave(P);
    I->w = f.w;
    I->h = f.h;
    n = (size_t)f.w * f.h;
    I->px = (float *)pv_keep(P, 5 * (n ? n : 1) * sizeof(float));
    for (i = 0; i < n; i++) {
        float g, c[4];
        int k, ch = f.indexed ? 4 : f.channels;
        const float *s = f.indexed ? f.pal[f.idx[i]] : f.v + i * ch;
        for (k = 0; k < 4; k++) c[k] = k < ch ? s[k] : 1;
        if (use_alpha && (ch == 2 || ch == 4)) g = 1 - s[ch - 1];
        else if (use_alpha && ch == 3) g = pv_gamma_value(c[0], gamma, 0);
        else if (ch <= 2) {
            g = pv_gamma_value(c[0], gamma, 0);
            if (ch == 1 && f.depth == 8) g = (float)(floor(pv_hf_grey(g) * 255.0f) / 255.0);
        } else
            g = 0.297f * pv_gamma_value(c[0], gamma, 0) + 0.589f * pv_gamma_value(c[1], gamma, 0) +
                0.114f * pv_gamma_value(c[2], gamma, 0);
        I->px[5 * i] = g;
    }
    free(f.idx);
    free(f.v);
    pat->function = pv_image_pattern_value;
    pat->fn = I;
}
