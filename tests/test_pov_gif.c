/* GIF, POT and TGA files in the scene reader (validate/pov/image.c) through build/rt against fresh
   POV-Ray renders, pixel by pixel. The files are written here with giflib: a POT file (a GIF
   twice as wide as its height field: the left half's palette indices the high bytes of the
   16-bit heights, the right half's the low bytes) of a smooth relief with a step, named by
   the pot keyword (POV-Ray does not tell them by extension), smooth and not; a GIF height
   field (the palette index times 256); image_map, material_map and bump_map from a GIF (palette colours, a 3.7 scene decodes them
   as sRGB), interpolated and not; material_map picks texture k for the index k below the
   textures' count n, the last one at n, k modulo n past it (as for PNG files, by index or red).
   TGA files (written here by hand): 24 bits bottom-up as a height field (red the high byte,
   green the low) and an image map, 32 bits with alpha, run-length encoded, top-down, and a
   colour-mapped one, run-length encoded. A missing file, a file that is not a GIF or TGA, a cut GIF or TGA
   and a POT file of odd width are refused at the file name.

   build/rt must exist (make builds it first); RT_BIN names another. The bar: at least
   99.9 % of the pixels within one half-float step of POV-Ray's. */
#define _POSIX_C_SOURCE 200809L
#include "rt.h"
#include "rt_image.h"
#include "check.h"
#include "povray.h"
#include "rt_run.h"
#include "pov_compare.h"

#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <unistd.h>
#include <gif_lib.h>

#define W 96
#define H 72

/* tmpdir/name: a GIF of w x h indices idx and a 256-entry palette pal (3 bytes each); cut to
   `keep` bytes where keep is not 0 */
static int write_gif(const char *name, int w, int h, const unsigned char *idx, const unsigned char *pal, long keep)
{
    char path[1200];
    GifColorType colours[256];
    ColorMapObject *cm;
    GifFileType *g;
    int err = 0, k, ok;
    snprintf(path, sizeof path, "%s/%s", tmpdir, name);
    for (k = 0; k < 256; k++) {
        colours[k].Red = pal[3 * k];
        colours[k].Green = pal[3 * k + 1];
        colours[k].Blue = pal[3 * k + 2];
    }
    cm = GifMakeMapObject(256, colours);
    g = EGifOpenFileName(path, 0, &err);
    if (!CHECK(cm && g)) return 0;
    ok = EGifPutScreenDesc(g, w, h, 8, 0, cm) == GIF_OK && EGifPutImageDesc(g, 0, 0, w, h, 0, NULL) == GIF_OK;
    for (k = 0; ok && k < h; k++) ok = EGifPutLine(g, (GifPixelType *)(idx + (size_t)k * w), w) == GIF_OK;
    ok = EGifCloseFile(g, &err) == GIF_OK && ok;
    GifFreeMapObject(cm);
    if (ok && keep) ok = truncate(path, keep) == 0;
    return CHECK(ok);
}

/* tmpdir/name: a TGA of w x h pixels: type 2 (true colour, bpp 24 or 32) or 1 (colour-mapped,
   a 256-entry map of 24 bits), run-length encoded (as runs of two where neighbours are
   equal, else single raw pixels) or not, rows top-down or bottom-up; the pixel of x, y
   (y from the top) is tga_pixel's */
static void tga_pixel(int x, int y, int w, int h, unsigned char bgra[4])
{
    double u = (double)x / (w - 1), v = (double)y / (h - 1);
    unsigned hv = (unsigned)((0.5 + 0.3 * sin(5.1 * u + 1.3) * cos(3.7 * v - 0.4) + (u > 0.6 && v < 0.4 ? 0.15 : 0)) * 65535);
    bgra[2] = (unsigned char)(hv >> 8);            /* red the high byte of a height, green the low */
    bgra[1] = (unsigned char)(hv & 255);
    bgra[0] = (unsigned char)(x * 9 + y * 4);
    bgra[3] = (unsigned char)(x < w / 3 ? 255 : x < 2 * w / 3 ? 128 : 0);
}

static int write_tga(const char *name, int w, int h, int type, int bpp, int rle, int top)
{
    static unsigned char buf[1 << 16];
    size_t n = 0, k;
    int x, i, j;
    char path[1200];
    FILE *fp;
    unsigned char hdr[18] = {0};
    hdr[1] = type == 1;
    hdr[2] = (unsigned char)(type + (rle ? 8 : 0));
    if (type == 1) { hdr[5] = 0; hdr[6] = 1; hdr[7] = 24; }
    hdr[12] = (unsigned char)w; hdr[13] = (unsigned char)(w >> 8);
    hdr[14] = (unsigned char)h; hdr[15] = (unsigned char)(h >> 8);
    hdr[16] = (unsigned char)(type == 1 ? 8 : bpp);
    hdr[17] = (unsigned char)((top ? 0x20 : 0) | (bpp == 32 ? 8 : 0));
    memcpy(buf, hdr, 18);
    n = 18;
    if (type == 1)
        for (k = 0; k < 256; k++) {
            buf[n++] = (unsigned char)(k * k % 251);
            buf[n++] = (unsigned char)(255 - k);
            buf[n++] = (unsigned char)(k * 37 % 256);
        }
    for (j = 0; j < h; j++) {
        int yy = top ? j : h - 1 - j, bytes = type == 1 ? 1 : bpp / 8;
        for (x = 0; x < w; x++) {
            unsigned char p[4], q[4];
            tga_pixel(x, yy, w, h, p);
            if (type == 1) p[0] = (unsigned char)((x * 7 + yy * 3) % 23 + (x > yy ? 100 : 0));
            if (rle) {
                int same = x + 1 < w;
                if (same) {
                    tga_pixel(x + 1, yy, w, h, q);
                    if (type == 1) q[0] = (unsigned char)((x * 7 + 7 + yy * 3) % 23 + (x + 1 > yy ? 100 : 0));
                    for (i = 0; i < bytes; i++) same = same && p[i] == q[i];
                }
                buf[n++] = (unsigned char)(same ? 0x81 : 0x00);
                if (same) x++;
            }
            for (i = 0; i < bytes; i++) buf[n++] = p[i];
        }
    }
    snprintf(path, sizeof path, "%s/%s", tmpdir, name);
    fp = fopen(path, "wb");
    return CHECK(fp && fwrite(buf, 1, n, fp) == n && fclose(fp) == 0);
}

/* the relief's 16-bit height at u, v in [0, 1] */
static unsigned relief(double u, double v)
{
    double r = 0.5 + 0.3 * sin(5.1 * u + 1.3) * cos(3.7 * v - 0.4) + (u > 0.6 && v < 0.4 ? 0.15 : 0);
    return (unsigned)(r * 65535);
}

static int write_files(void)
{
    enum { PW = 40, PH = 30 };
    unsigned char pot[2 * PW * PH], odd[(2 * PW + 1) * PH], img[PW * PH], pal[768];
    int x, y, k;
    for (y = 0; y < PH; y++)
        for (x = 0; x < PW; x++) {
            unsigned hv = relief((double)x / (PW - 1), (double)y / (PH - 1));
            pot[y * 2 * PW + x] = (unsigned char)(hv >> 8);
            pot[y * 2 * PW + PW + x] = (unsigned char)(hv & 255);
            /* an image of bands and a diagonal: indices that are not in colour order */
            img[y * PW + x] = (unsigned char)((x * 7 + y * 3) % 23 + (x > y ? 100 : 0));
        }
    for (y = 0; y < PH; y++)
        for (x = 0; x < 2 * PW + 1; x++) odd[y * (2 * PW + 1) + x] = (unsigned char)(x + y);
    for (k = 0; k < 256; k++) {
        pal[3 * k] = (unsigned char)(k * 37 % 256);
        pal[3 * k + 1] = (unsigned char)(255 - k);
        pal[3 * k + 2] = (unsigned char)(k * k % 251);
    }
    {
        /* cells of the indices 0..11 and four past them: the material_map's rule at and past
           the textures' count */
        unsigned char cells[16 * 2];
        for (x = 0; x < 16; x++) cells[x] = cells[16 + x] = (unsigned char)(x < 12 ? x : x * 10);
        if (!write_gif("cells.gif", 16, 2, cells, pal, 0)) return 0;
    }
    if (!write_tga("c24.tga", 40, 30, 2, 24, 0, 0) || !write_tga("c32.tga", 40, 30, 2, 32, 1, 1) ||
        !write_tga("m8.tga", 40, 30, 1, 8, 1, 0) || !write_tga("cut.tga", 40, 30, 2, 24, 0, 0))
        return 0;
    {
        char path[1200];
        snprintf(path, sizeof path, "%s/cut.tga", tmpdir);
        if (!CHECK(truncate(path, 500) == 0)) return 0;
    }
    return write_gif("h.pot", 2 * PW, PH, pot, pal, 0) && write_gif("h2.gif", 2 * PW, PH, pot, pal, 0) &&
           write_gif("odd.pot", 2 * PW + 1, PH, odd, pal, 0) && write_gif("i.gif", PW, PH, img, pal, 0) &&
           write_gif("cut.gif", PW, PH, img, pal, 400);
}

#define HF_AT " translate <-0.5, 0, -0.5> scale <2.6, 1.1, 2.2> rotate y * 25 translate <0, -0.9, 0.3>"
#define FLAT " finish { ambient 1 diffuse 0 }"

static const struct { const char *label, *object; } cases[] = {
    {"height_field, POT (pot keyword)", "height_field { pot \"h.pot\"" HF_AT " pigment { rgb <0.5, 0.6, 1> } finish { Hi } }"},
    {"height_field, POT, smooth", "height_field { pot \"h.pot\" smooth" HF_AT " pigment { rgb 0.9 } finish { Hi } }"},
    {"height_field, the same file as a GIF (index times 256)",
     "height_field { gif \"h2.gif\"" HF_AT " pigment { rgb <0.9, 0.5, 0.7> } finish { Hi } }"},
    {"image_map, GIF on a plane", "plane { z, 1 pigment { image_map { gif \"i.gif\" } translate <-0.5, -0.5, 0> scale 3 }" FLAT " }"},
    {"image_map, GIF by extension, interpolate 2, on a sphere",
     "sphere { 0, 1 pigment { image_map { \"i.gif\" map_type 1 interpolate 2 } rotate y * 30 } finish { Hi } }"},
    {"material_map, GIF (the index picks the texture)",
     "plane { z, 1 texture { material_map { gif \"i.gif\" texture { pigment { rgb <1, 0.2, 0.2> }" FLAT " }\n"
     "  texture { pigment { rgb <0.2, 1, 0.3> }" FLAT " } texture { pigment { rgb <0.3, 0.3, 1> }" FLAT " } }\n"
     "  translate <-0.5, -0.5, 0> scale 3 } }"},
    {"material_map, GIF: texture k below the count, the last at it, k modulo it past it",
     "plane { z, 1 texture { material_map { gif \"cells.gif\" texture { pigment { rgb <1, 0.2, 0.2> }" FLAT " }\n"
     "  texture { pigment { rgb <0.2, 1, 0.3> }" FLAT " } texture { pigment { rgb <0.3, 0.3, 1> }" FLAT " }\n"
     "  texture { pigment { rgb 1 }" FLAT " } } translate <-0.5, -0.5, 0> scale <4, 1, 1> } }"},
    {"height_field, TGA of 24 bits (red the high byte, green the low)",
     "height_field { tga \"c24.tga\"" HF_AT " pigment { rgb <0.6, 0.9, 0.9> } finish { Hi } }"},
    {"image_map, TGA of 24 bits (bottom-up) on a plane",
     "plane { z, 1 pigment { image_map { \"c24.tga\" } translate <-0.5, -0.5, 0> scale 3 }" FLAT " }"},
    {"image_map, TGA of 32 bits (alpha, run-length encoded, top-down) on a plane",
     "plane { z, 1 pigment { image_map { tga \"c32.tga\" interpolate 2 } translate <-0.5, -0.5, 0> scale 3 }" FLAT " }"},
    {"image_map, colour-mapped TGA (run-length encoded) on a sphere",
     "sphere { 0, 1 pigment { image_map { tga \"m8.tga\" map_type 1 } } finish { Hi } }"},
    {"bump_map, GIF", "sphere { 0, 1 pigment { rgb <1, 0.8, 0.6> } finish { Hi } normal { bump_map { gif \"i.gif\" bump_size 2 } scale 0.7 } }"},
};

static void test_gif_vs_povray(void)
{
    char scene[8192];
    pov_compare_opts o = {W, H, NULL, 0, 0};
    size_t i;
    if (!povray_needed()) return;
    printf("POT and GIF height fields and image maps, %d x %d, no antialiasing:\n", W, H);
    for (i = 0; i < sizeof cases / sizeof *cases; i++) {
        snprintf(scene, sizeof scene, "%s%s\n", POV_COMPARE_STAGE, cases[i].object);
        pov_compare(cases[i].label, scene, o);
    }
}

/* A bad file is refused at its name. */
static void test_gif_errors(void)
{
    static const rt_refused bad[] = {
        {"height_field { pot \"none.pot\" }\n", "s.pov:1:16:", "cannot find the image file"},
        {"height_field { pot \"s.pov\" }\n", "s.pov:1:16:", "not a GIF file"},
        {"plane { z, 0 pigment { image_map { gif \"s.pov\" } } }\n", "s.pov:1:36:", "not a GIF file"},
        {"plane { z, 0 pigment { image_map { gif \"cut.gif\" } } }\n", "s.pov:1:36:", "cut.gif: "},
        {"height_field { \"h.pot\" }\n", "s.pov:1:16:", "write the format's keyword"},
        {"plane { z, 0 pigment { image_map { tga \"s.pov\" } } }\n", "s.pov:1:36:", "not a TGA file"},
        {"height_field { \"cut.tga\" }\n", "s.pov:1:16:", "cut.tga: the file ends early"},
        {"height_field { pot \"odd.pot\" }\n", "s.pov:1:16:", "of even width (this one is 81 pixels wide)"},
        {"plane { z, 0 pigment { image_map { pot \"h.pot\" } } }\n", "s.pov:1:36:", "pot image files are not supported"},
    };
    check_refused(bad, sizeof bad / sizeof *bad);
}

int main(int argc, char **argv)
{
    if (pov_compare_begin(argc, argv, "gif")) {
        if (write_files()) {
            RUN(test_gif_errors);
            RUN(test_gif_vs_povray);
            printf("  the least share within 1 half step: %.3f %%\n", 100 * pov_compare_worst);
        }
        rt_run_end();
    }
    return check_summary("pov_gif");
}
