/* examples/rt_image.h: PNG and OpenEXR writing and reading, the atomic replace, and the
   errors. Files go to $TMPDIR (or /tmp).

   The PNG values are POV-Ray's (POV-Ray 3.7.0.10 writes linear 0.5, 0.2, 0.0031308 as 188,
   124, 10 in an 8-bit sRGB PNG). Half floats are checked against their exact binary values. */
#include "rt.h"
#include "rt_image.h"
#include "check.h"

/* files written here with libpng and OpenEXR themselves, to read back */
#include <openexr.h>
#include <png.h>

#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <unistd.h>

static char dir[1024];

static const char *file(const char *name)
{
    static char path[2048];
    snprintf(path, sizeof path, "%s/%s", dir, name);
    return path;
}

static int exists(const char *path)
{
    FILE *f = fopen(path, "rb");
    if (f) fclose(f);
    return f != NULL;
}

static long file_size(const char *path)
{
    FILE *f = fopen(path, "rb");
    long n;
    if (!f) return -1;
    fseek(f, 0, SEEK_END);
    n = ftell(f);
    fclose(f);
    return n;
}

/* a 5 x 3 image whose values cover negatives, [0, 1], above 1 and a few special ones */
static void make_image(float *img)
{
    int i;
    for (i = 0; i < 5 * 3 * 3; i++) img[i] = (float)(i * 37 % 45) / 10.0f - 0.5f;
    img[0] = 0.5f;
    img[1] = 0.2f;
    img[2] = 0.0031308f;
    img[3] = 2.4f;
    img[4] = -0.5f;
    img[5] = 1e6f;
}

static void exr_float_roundtrip(void)
{
    float img[45], *back = NULL;
    int w = 0, h = 0, i, same = 1;
    rt_image_error err;
    make_image(img);
    img[6] = (float)HUGE_VAL;
    CHECK_INT(rt_image_write_exr(file("f.exr"), img, 5, 3, &err), RT_IMAGE_OK);
    CHECK(err.message[0] == 0);
    CHECK_INT(rt_image_read_exr(file("f.exr"), &back, &w, &h, &err), RT_IMAGE_OK);
    CHECK_INT(w, 5);
    CHECK_INT(h, 3);
    if (back)
        for (i = 0; i < 45; i++) same = same && back[i] == img[i];
    CHECK(same); /* float32 is stored exactly, unclamped, infinity included */
    rt_image_free(back);
}

static void exr_half_roundtrip(void)
{
    float img[45], *back = NULL;
    int w = 0, h = 0, i, ok = 1;
    rt_image_error err;
    make_image(img);
    CHECK_INT(rt_image_write_exr_half(file("h.exr"), img, 5, 3, &err), RT_IMAGE_OK);
    CHECK_INT(rt_image_read(file("h.exr"), &back, &w, &h, &err), RT_IMAGE_OK);
    if (!back) return;
    CHECK_REL(back[0], 0.5, 0, 0);            /* exact in half */
    CHECK_REL(back[3], 2.400390625, 0, 0);    /* 2.4 rounded to the nearest half (POV-Ray: 2.40039) */
    CHECK_REL(back[4], -0.5, 0, 0);
    CHECK(isinf(back[5]) && back[5] > 0);     /* 1e6 is beyond half's range */
    for (i = 6; i < 45; i++) ok = ok && fabs(back[i] - img[i]) <= fabs(img[i]) / 2048 + 1e-7;
    CHECK(ok);
    rt_image_free(back);
}

/* How many of the file's chunks are stored raw: packed size equals unpacked size, how a
   compressed file marks a chunk that compression did not make smaller. -1 if unreadable. */
static int raw_chunks(const char *path)
{
    exr_context_t ctx = NULL;
    exr_chunk_info_t chunk;
    exr_attr_box2i_t dw;
    int32_t lines = 0;
    int y, n = 0;
    if (exr_start_read(&ctx, path, NULL) != EXR_ERR_SUCCESS) return -1;
    if (exr_get_data_window(ctx, 0, &dw) != EXR_ERR_SUCCESS ||
        exr_get_scanlines_per_chunk(ctx, 0, &lines) != EXR_ERR_SUCCESS || lines <= 0)
        n = -1;
    for (y = dw.min.y; n >= 0 && y <= dw.max.y; y += lines) {
        if (exr_read_scanline_chunk_info(ctx, 0, y, &chunk) != EXR_ERR_SUCCESS)
            n = -1;
        else if (chunk.packed_size == chunk.unpacked_size)
            n++;
    }
    exr_finish(&ctx);
    return n;
}

static uint32_t xorshift(uint32_t *s)
{
    *s ^= *s << 13;
    *s ^= *s >> 17;
    *s ^= *s << 5;
    return *s;
}

/* Random finite floats: random sign, `bits` random mantissa bits, one of `exps` exponents.
   They sit at the edge of what ZIP can compress, so some 16-row chunks compress to exactly
   their raw size (OpenEXR issue #2306) and others to more. Half output gets exact halves
   (10 mantissa bits, normal exponents), so both kinds of file must read back bit for bit. */
static void incompressible_roundtrip(void)
{
    static const int sizes[][2] = {{96, 72}, {64, 48}, {160, 120}, {33, 17}};
    /* per output: mantissa bits and exponent counts, the ranges found to reach the edge */
    static const int range[2][4] = {{15, 18, 50, 50}, {10, 10, 11, 16}};
    int raw[2] = {0, 0}, half, z, bits, exps, seed, i, w, h, bw, bh;
    for (half = 0; half < 2; half++)
        for (z = 0; z < 4; z++) {
            float *img, *back;
            w = sizes[z][0];
            h = sizes[z][1];
            if (!CHECK((img = (float *)malloc(sizeof(float) * 3 * (size_t)(w * h))) != NULL))
                continue;
            for (bits = range[half][0]; bits <= range[half][1]; bits++)
                for (exps = range[half][2]; exps <= range[half][3]; exps++)
                    for (seed = 1; seed <= (half ? 12 : 6); seed++) {
                        const char *path = file(half ? "rand_h.exr" : "rand_f.exr");
                        uint32_t s = 2654435761u * (uint32_t)seed + (uint32_t)(bits * 7919 + z);
                        uint32_t r, e, b;
                        rt_image_error err;
                        int same = 0, n;
                        for (i = 0; i < w * h * 3; i++) {
                            r = xorshift(&s);
                            e = xorshift(&s);
                            b = (r & 0x80000000u) | (r & 0x7fffffu) >> (23 - bits) << (23 - bits);
                            b |= ((half ? 113u : 100u) + e % (uint32_t)exps) << 23;
                            memcpy(img + i, &b, sizeof b);
                        }
                        check_case("%s %dx%d, %d mantissa bits, %d exponents, seed %d",
                                   half ? "half" : "float", w, h, bits, exps, seed);
                        back = NULL;
                        if (!CHECK_INT(half ? rt_image_write_exr_half(path, img, w, h, &err)
                                            : rt_image_write_exr(path, img, w, h, &err),
                                       RT_IMAGE_OK))
                            continue;
                        CHECK((n = raw_chunks(path)) >= 0);
                        if (n > 0) raw[half] += n;
                        if (!CHECK_INT(rt_image_read_exr(path, &back, &bw, &bh, &err),
                                       RT_IMAGE_OK))
                            continue;
                        if (CHECK(bw == w && bh == h))
                            same = !memcmp(img, back, sizeof(float) * 3 * (size_t)(w * h));
                        CHECK(same);
                        rt_image_free(back);
                    }
            free(img);
        }
    check_case(NULL);
    /* the frames must reach the edge, or this test proves nothing */
    CHECK(raw[0] > 0);
    CHECK(raw[1] > 0);
    printf("  incompressible_roundtrip: %d float and %d half chunks stored raw\n", raw[0],
           raw[1]);
}

static void png_values(void)
{
    float img[45], *back = NULL;
    int w = 0, h = 0, i, ok = 1;
    rt_image_error err;
    make_image(img);
    img[7] = (float)(HUGE_VAL - HUGE_VAL); /* NaN */
    CHECK_INT(rt_image_write_png(file("a.png"), img, 5, 3, &err), RT_IMAGE_OK);
    CHECK_INT(rt_image_read_png(file("a.png"), &back, &w, &h, &err), RT_IMAGE_OK);
    CHECK_INT(w, 5);
    CHECK_INT(h, 3);
    if (!back) return;
    CHECK_NEAR(back[0] * 255, 188, 1e-3); /* POV-Ray's */
    CHECK_NEAR(back[1] * 255, 124, 1e-3);
    CHECK_NEAR(back[2] * 255, 10, 1e-3);
    CHECK_NEAR(back[3] * 255, 255, 1e-3); /* clamped */
    CHECK_NEAR(back[4] * 255, 0, 1e-3);
    CHECK_NEAR(back[7] * 255, 0, 1e-3);   /* NaN */
    for (i = 8; i < 45; i++) {
        double x = img[i] < 0 ? 0 : img[i] > 1 ? 1 : img[i];
        double v = floor(rt_image_srgb_encode((float)x) * 255.0 + 0.5);
        ok = ok && fabs(back[i] * 255 - v) < 1e-3;
    }
    CHECK(ok);
    rt_image_free(back);
}

static void srgb_curve(void)
{
    int i, ok = 1;
    CHECK_REL(rt_image_srgb_encode(0.0031308f), 12.92 * 0.0031308, 1e-6, 0);
    CHECK_REL(rt_image_srgb_encode(1), 1, 1e-6, 0);
    CHECK_REL(rt_image_srgb_decode(0.04045f), 0.04045 / 12.92, 1e-6, 0);
    for (i = 0; i <= 100; i++) {
        float x = (float)i / 100;
        ok = ok && fabs(rt_image_srgb_decode(rt_image_srgb_encode(x)) - x) < 1e-6;
    }
    CHECK(ok);
}

/* PNGs of other layouts, written with libpng directly: 2 x 2, interlaced. */
static void write_raw_png(const char *path, int type, int depth, const png_color *pal,
                          const unsigned char *pixels, int rowbytes)
{
    FILE *f = fopen(path, "wb");
    png_structp p = png_create_write_struct(PNG_LIBPNG_VER_STRING, NULL, NULL, NULL);
    png_infop info = p ? png_create_info_struct(p) : NULL;
    png_byte alpha[2] = {0, 128}, copy[2][8];
    png_bytep rows[2];
    if (!f || !info || setjmp(png_jmpbuf(p))) {
        CHECK(0);
        if (f) fclose(f);
        return;
    }
    memcpy(copy[0], pixels, (size_t)rowbytes);
    memcpy(copy[1], pixels + rowbytes, (size_t)rowbytes);
    rows[0] = copy[0];
    rows[1] = copy[1];
    png_init_io(p, f);
    png_set_IHDR(p, info, 2, 2, depth, type, PNG_INTERLACE_ADAM7, 0, 0);
    if (pal) {
        png_set_PLTE(p, info, pal, 2);
        png_set_tRNS(p, info, alpha, 2, NULL);
    }
    png_set_rows(p, info, rows);
    png_write_png(p, info, PNG_TRANSFORM_IDENTITY, NULL);
    png_destroy_write_struct(&p, &info);
    fclose(f);
}

static void png_layouts(void)
{
    static const unsigned char grey16[2 * 4] = {0x00, 0x00, 0xff, 0xff, 0x80, 0x00, 0x12, 0x34};
    static const unsigned char indexed[2 * 1] = {0x10, 0x40}; /* 2 bits: 0 1 / 1 0 */
    static const png_color pal[2] = {{255, 0, 0}, {0, 51, 255}};
    float *img = NULL;
    int w = 0, h = 0;
    rt_image_error err;

    write_raw_png(file("grey16.png"), PNG_COLOR_TYPE_GRAY, 16, NULL, grey16, 4);
    CHECK_INT(rt_image_read_png(file("grey16.png"), &img, &w, &h, &err), RT_IMAGE_OK);
    if (img) {
        CHECK_REL(img[3 * 1 + 0], 1, 0, 1e-7);               /* (1, 0) white */
        CHECK_REL(img[3 * 2 + 1], 32768.0 / 65535, 0, 1e-7); /* grey copied to G */
        CHECK_REL(img[3 * 3 + 2], 0x1234 / 65535.0, 0, 1e-7);
        rt_image_free(img);
    }

    write_raw_png(file("palette.png"), PNG_COLOR_TYPE_PALETTE, 2, pal, indexed, 1);
    CHECK_INT(rt_image_read_png(file("palette.png"), &img, &w, &h, &err), RT_IMAGE_OK);
    CHECK_INT(w, 2);
    if (img) {
        CHECK_REL(img[0], 1, 0, 1e-7);              /* index 0: red, alpha dropped */
        CHECK_REL(img[3 * 1 + 1], 0.2, 0, 1e-7);    /* index 1: (0, 51, 255) */
        CHECK_REL(img[3 * 1 + 2], 1, 0, 1e-7);
        rt_image_free(img);
    }
}

static void by_extension(void)
{
    float img[45];
    rt_image_error err;
    make_image(img);
    CHECK_INT(rt_image_write(file("x.PNG"), img, 5, 3, &err), RT_IMAGE_OK);
    CHECK_INT(rt_image_write(file("x.exr"), img, 5, 3, &err), RT_IMAGE_OK);
    CHECK_INT(rt_image_write(file("x.ppm"), img, 5, 3, &err), RT_IMAGE_OK);
    CHECK_INT(rt_image_write(file("x.pfm"), img, 5, 3, &err), RT_IMAGE_OK);
    CHECK_INT(file_size(file("x.ppm")), 11 + 45);
    CHECK_INT(rt_image_write(file("x.tif"), img, 5, 3, &err), RT_IMAGE_ERROR_UNKNOWN_FORMAT);
    CHECK(strstr(err.message, "x.tif") != NULL);
    CHECK(!exists(file("x.tif")));
}

/* A failed write leaves no temporary file and no (or the old) target. */
static void errors(void)
{
    float img[45], *back = img; /* must come back NULL */
    int w = 1, h = 1;
    char tmp[2200];
    rt_image_error err;
    make_image(img);

    CHECK_INT(rt_image_write_png(file("no/such/dir/a.png"), img, 5, 3, &err), RT_IMAGE_ERROR_IO);
    CHECK(strstr(err.message, "a.png") != NULL);
    CHECK_INT(rt_image_write_exr(file("no/such/dir/a.exr"), img, 5, 3, &err), RT_IMAGE_ERROR_IO);
    CHECK(strstr(err.message, "a.exr") != NULL);
    CHECK_INT(rt_image_write_png(file("z.png"), img, 0, 3, &err),
              RT_IMAGE_ERROR_INVALID_ARGUMENT);
    CHECK_INT(rt_image_write_exr(NULL, img, 5, 3, NULL), RT_IMAGE_ERROR_INVALID_ARGUMENT);
    CHECK_INT(rt_image_write_png(file("z.png"), NULL, 5, 3, &err),
              RT_IMAGE_ERROR_INVALID_ARGUMENT);
    CHECK(!exists(file("z.png")));

    /* the target is a directory: everything is written, the rename fails */
    CHECK_INT(rt_image_write_png(dir, img, 5, 3, &err), RT_IMAGE_ERROR_IO);
    snprintf(tmp, sizeof tmp, "%s.tmp.%ld", dir, (long)getpid());
    CHECK(!exists(tmp));

    /* an old file survives a failed write over it */
    CHECK_INT(rt_image_write_png(file("keep.png"), img, 5, 3, &err), RT_IMAGE_OK);
    CHECK_INT(rt_image_write_png(file("keep.png"), img, 0, 0, &err),
              RT_IMAGE_ERROR_INVALID_ARGUMENT);
    CHECK(file_size(file("keep.png")) > 0);

    CHECK_INT(rt_image_read_exr(file("missing.exr"), &back, &w, &h, &err), RT_IMAGE_ERROR_IO);
    CHECK(back == NULL && w == 0 && h == 0);
    CHECK(strstr(err.message, "missing.exr") != NULL);
    CHECK_INT(rt_image_read_exr(file("a.png"), &back, &w, &h, &err), RT_IMAGE_ERROR_FORMAT);
    CHECK_INT(rt_image_read_png(file("f.exr"), &back, &w, &h, &err), RT_IMAGE_ERROR_FORMAT);
    CHECK(strstr(err.message, "not a PNG") != NULL);
    CHECK_INT(rt_image_read(file("x.ppm"), &back, &w, &h, &err), RT_IMAGE_ERROR_UNKNOWN_FORMAT);
    CHECK_INT(rt_image_read_png(NULL, &back, &w, &h, &err), RT_IMAGE_ERROR_INVALID_ARGUMENT);
    CHECK(strcmp(rt_image_result_string(RT_IMAGE_ERROR_MISSING_CHANNEL), "missing channel") == 0);
}

/* truncated files: an error, never a crash */
static void truncated(void)
{
    static const char *const names[2] = {"f.exr", "a.png"};
    char cut[64];
    int k;
    for (k = 0; k < 2; k++) {
        FILE *in = fopen(file(names[k]), "rb"), *out;
        long n = file_size(file(names[k])), keep;
        char buf[65536];
        float *img = NULL;
        int w, h;
        rt_image_error err;
        size_t got;
        if (!in || n <= 0 || n > (long)sizeof buf) {
            CHECK(0);
            if (in) fclose(in);
            continue;
        }
        got = fread(buf, 1, (size_t)n, in);
        fclose(in);
        for (keep = 0; keep < n; keep += n / 7 + 1) {
            check_case("%s cut to %ld bytes", names[k], keep);
            snprintf(cut, sizeof cut, "cut%ld.%s", keep, k ? "png" : "exr");
            out = fopen(file(cut), "wb");
            if (!out) continue;
            fwrite(buf, 1, (size_t)keep < got ? (size_t)keep : got, out);
            fclose(out);
            CHECK(rt_image_read(file(cut), &img, &w, &h, &err) != RT_IMAGE_OK);
            CHECK(img == NULL && err.message[0] != 0);
        }
        check_case(NULL);
    }
}

/* An EXR file without G: the error names the channel. */
static void missing_channel(void)
{
    exr_context_t ctx = NULL;
    exr_chunk_info_t chunk;
    exr_encode_pipeline_t enc;
    float data[4 * 2] = {1, 2, 3, 4, 5, 6, 7, 8}, *img = NULL;
    int part = 0, w, h, c;
    rt_image_error err;
    memset(&enc, 0, sizeof enc);
    CHECK_INT(exr_start_write(&ctx, file("rb.exr"), EXR_WRITE_FILE_DIRECTLY, NULL), 0);
    if (!ctx) return;
    exr_add_part(ctx, NULL, EXR_STORAGE_SCANLINE, &part);
    exr_initialize_required_attr_simple(ctx, part, 4, 1, EXR_COMPRESSION_NONE);
    exr_add_channel(ctx, part, "B", EXR_PIXEL_FLOAT, EXR_PERCEPTUALLY_LOGARITHMIC, 1, 1);
    exr_add_channel(ctx, part, "R", EXR_PIXEL_FLOAT, EXR_PERCEPTUALLY_LOGARITHMIC, 1, 1);
    CHECK_INT(exr_write_header(ctx), 0);
    CHECK_INT(exr_write_scanline_chunk_info(ctx, part, 0, &chunk), 0);
    CHECK_INT(exr_encoding_initialize(ctx, part, &chunk, &enc), 0);
    for (c = 0; c < enc.channel_count; c++) {
        enc.channels[c].encode_from_ptr = (const uint8_t *)(data + 4 * c);
        enc.channels[c].user_pixel_stride = 4;
        enc.channels[c].user_line_stride = 16;
        enc.channels[c].user_bytes_per_element = 4;
        enc.channels[c].user_data_type = EXR_PIXEL_FLOAT;
    }
    CHECK_INT(exr_encoding_choose_default_routines(ctx, part, &enc), 0);
    CHECK_INT(exr_encoding_run(ctx, part, &enc), 0);
    exr_encoding_destroy(ctx, &enc);
    CHECK_INT(exr_finish(&ctx), 0);
    CHECK_INT(rt_image_read_exr(file("rb.exr"), &img, &w, &h, &err),
              RT_IMAGE_ERROR_MISSING_CHANNEL);
    CHECK(strstr(err.message, "no channel named G") != NULL);
    CHECK(img == NULL);
}

int main(int argc, char **argv)
{
    const char *t = getenv("TMPDIR");
    check_init(argc, argv);
    snprintf(dir, sizeof dir, "%s", t && *t ? t : "/tmp");
    RUN(exr_float_roundtrip);
    RUN(exr_half_roundtrip);
    RUN(incompressible_roundtrip);
    RUN(png_values);
    RUN(srgb_curve);
    RUN(png_layouts);
    RUN(by_extension);
    RUN(errors);
    RUN(truncated);
    RUN(missing_channel);
    return check_summary("image");
}
