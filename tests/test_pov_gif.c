/* GIF and POT files in the scene reader (validate/pov/image.c) through build/rt against fresh
   POV-Ray renders, pixel by pixel. The files are written here with giflib: a POT file (a GIF
   twice as wide as its height field: the left half's palette indices the high bytes of the
   16-bit heights, the right half's the low bytes) of a smooth relief with a step, named by
   the pot keyword (POV-Ray does not tell them by extension), smooth and not; a GIF height
   field (the palette index times 256); image_map, material_map and bump_map from a GIF (palette colours, a 3.7 scene decodes them
   as sRGB), interpolated and not; material_map picks texture k for the index k below the
   textures' count n, the last one at n, k modulo n past it (as for PNG files, by index or red). A missing file, a file that is not a GIF, a cut GIF and a
   POT file of odd width are refused at the file name.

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
    {"bump_map, GIF", "sphere { 0, 1 pigment { rgb <1, 0.8, 0.6> } finish { Hi } normal { bump_map { gif \"i.gif\" bump_size 2 } scale 0.7 } }"},
};

static void test_gif_vs_povray(void)
{
    char scene[8192];
    pov_compare_opts o = {W, H, NULL, 0};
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
    static const struct { const char *scene, *where, *what; } bad[] = {
        {"height_field { pot \"none.pot\" }\n", "s.pov:1:16:", "cannot find the image file"},
        {"height_field { pot \"s.pov\" }\n", "s.pov:1:16:", "not a GIF file"},
        {"plane { z, 0 pigment { image_map { gif \"s.pov\" } } }\n", "s.pov:1:36:", "not a GIF file"},
        {"plane { z, 0 pigment { image_map { gif \"cut.gif\" } } }\n", "s.pov:1:36:", "cut.gif: "},
        {"height_field { \"h.pot\" }\n", "s.pov:1:16:", "write the format's keyword"},
        {"height_field { pot \"odd.pot\" }\n", "s.pov:1:16:", "of even width (this one is 81 pixels wide)"},
        {"plane { z, 0 pigment { image_map { pot \"h.pot\" } } }\n", "s.pov:1:36:", "pot image files are not supported"},
    };
    size_t i;
    for (i = 0; i < sizeof bad / sizeof *bad; i++) {
        check_case("refused: %s", bad[i].scene);
        if (!write_file("s.pov", bad[i].scene)) return;
        CHECK(rt("+Is.pov +Ort.exr +FE +W8 +H6 -A -D -V -GA") != 0);
        if (!CHECK(strstr(out_text, bad[i].where) != NULL && strstr(out_text, bad[i].what) != NULL))
            check_note("rt said: %s", out_text);
    }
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
