/* The scene reader's height_field, lathe and sor (validate/pov/heightfield.c) through
   build/rt against fresh POV-Ray renders, pixel by pixel: height fields from 16-bit grey,
   8-bit grey (with and without alpha), 8-bit colour and palette PNG files written here
   (water_level, smooth, turned and scaled so that the relief shows), and from functions
   (a float function; pigments, smooth and with steps); lathes of each spline
   (closed profiles, one open to the axis) and sors (closed, open, one of glass: the inside
   matters there), with a phong highlight and a shadow on a floor. Not here, as they differ:
   a height field in CSG and a glass lathe (< 1 %).

   build/rt must exist (make builds it first); RT_BIN names another. The bar: at least
   99.9 % of the pixels within one half-float step of POV-Ray's (POV-Ray writes half floats;
   rt's floats are rounded to half the way OpenEXR does). */
#define _POSIX_C_SOURCE 200809L
#include "rt.h"
#include "rt_image.h"
#include "check.h"
#include "povray.h"
#include "rt_run.h"
#include "pov_compare.h"

#include <png.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#define W 96
#define H 72

static const char stage[] = POV_COMPARE_STAGE;

static void compare(const char *label, const char *object)
{
    char scene[8192];
    pov_compare_opts o = {W, H, NULL, 0, 0};
    snprintf(scene, sizeof scene, "%s%s\n", stage, object);
    pov_compare(label, scene, o);
}

/* A PNG of w x h pixels in the format (libpng's simplified API), its values from a smooth
   relief with a few sharp steps, so both slopes and edges show. */
static int write_png(const char *name, int w, int h, png_uint_32 format)
{
    char path[800];
    png_image img;
    int ch = PNG_IMAGE_PIXEL_CHANNELS(format), bytes = PNG_IMAGE_PIXEL_COMPONENT_SIZE(format), x, y, k, ok;
    unsigned char *px = (unsigned char *)calloc((size_t)w * h * ch, (size_t)bytes), pal[16 * 3];
    if (!px) return 0;
    for (y = 0; y < h; y++)
        for (x = 0; x < w; x++) {
            double u = (double)x / (w - 1), v = (double)y / (h - 1);
            double f = 0.5 + 0.3 * sin(5.1 * u + 1.3) * cos(3.7 * v - 0.4) + (u > 0.6 && v < 0.4 ? 0.15 : 0);
            for (k = 0; k < ch; k++) {
                double g = k == 0 ? f : k == 1 ? 0.5 + 0.4 * cos(7.3 * u * v) : 0.2;
                size_t i = ((size_t)y * w + x) * ch + k;
                if (format & PNG_FORMAT_FLAG_COLORMAP) px[i] = (unsigned char)(f * 15.99);
                else if (bytes == 2) ((png_uint_16 *)px)[i] = (png_uint_16)(g * 65535);
                else px[i] = (unsigned char)(g * 255);
            }
        }
    for (k = 0; k < 16 * 3; k++) pal[k] = (unsigned char)(k * 5);
    memset(&img, 0, sizeof img);
    img.version = PNG_IMAGE_VERSION;
    img.width = (png_uint_32)w;
    img.height = (png_uint_32)h;
    img.format = format;
    if (format & PNG_FORMAT_FLAG_COLORMAP) img.colormap_entries = 16;
    snprintf(path, sizeof path, "%s/%s", tmpdir, name);
    ok = png_image_write_to_file(&img, path, 0, px, 0, (format & PNG_FORMAT_FLAG_COLORMAP) ? pal : NULL);
    free(px);
    return CHECK(ok != 0);
}

#define HF_AT " translate <-0.5, 0, -0.5> scale <2.6, 1.1, 2.2> rotate y * 25 translate <0, -0.9, 0.3>"

static const struct { const char *label, *object; } cases[] = {
    {"height_field, 16-bit grey", "height_field { png \"g16.png\"" HF_AT " pigment { rgb <0.4, 1, 0.5> } finish { Hi } }"},
    {"height_field, water_level 0.45, hierarchy off",
     "height_field { \"g16.png\" water_level 0.45 hierarchy off" HF_AT " pigment { rgb <1, 0.6, 0.3> } finish { Hi } }"},
    {"height_field, 8-bit grey", "height_field { png \"g8.png\"" HF_AT " pigment { rgb <0.9, 0.5, 0.7> } finish { Hi } }"},
    {"height_field, 8-bit grey with alpha", "height_field { png \"ga8.png\"" HF_AT " pigment { rgb <0.6, 0.9, 0.9> } finish { Hi } }"},
    {"height_field, 16-bit grey, smooth", "height_field { png \"g16.png\" smooth" HF_AT " pigment { rgb <0.7, 0.8, 1> } finish { Hi } }"},
    {"height_field, 8-bit grey, smooth", "height_field { png \"g8.png\" smooth" HF_AT " pigment { rgb 0.9 } finish { Hi } }"},
    {"height_field, 8-bit colour", "height_field { png \"c8.png\"" HF_AT " pigment { rgb <0.5, 0.6, 1> } finish { Hi } }"},
    {"height_field, palette", "height_field { png \"p8.png\"" HF_AT " pigment { rgb <1, 1, 0.4> } finish { Hi } }"},
    {"height_field, float function",
     "height_field { function 33, 27 { 0.5 + 0.3 * sin(5.1 * x + 1.3) * cos(3.7 * y - 0.4) + 0.15 * (x > 0.6) * (y < 0.4) }"
     HF_AT " pigment { rgb <0.5, 1, 0.7> } finish { Hi } }"},
    {"height_field, pigment function, smooth",
     "height_field { function 41, 29 { pigment { bozo color_map { [0 rgb 0.1] [1 rgb <1, 0.7, 0.2>] } scale 0.3 } } smooth"
     HF_AT " pigment { rgb <1, 0.8, 0.6> } finish { Hi } }"},
    {"height_field, pigment function with steps",
     "height_field { function 64, 48 { pigment { checker rgb 1, rgb 0.3 scale 1 / 4 } }"
     HF_AT " pigment { rgb <0.7, 0.7, 1> } finish { Hi } }"},
    {"lathe, linear_spline",
     "lathe { linear_spline 6, <0.2, -0.9>, <0.9, -0.6>, <0.5, 0.2>, <0.8, 0.9>, <0.3, 0.8>, <0.2, -0.9> "
     "rotate x * -20 pigment { rgb <1, 0.3, 0.2> } finish { Hi } }"},
    {"lathe, quadratic_spline, sturm",
     "lathe { quadratic_spline 7, <0.3, 0.9>, <0.2, -0.9>, <0.9, -0.6>, <0.5, 0.2>, <0.8, 0.9>, <0.3, 0.9>, <0.2, -0.9> "
     "sturm rotate x * -20 pigment { rgb <0.3, 1, 0.2> } finish { Hi } }"},
    {"lathe, cubic_spline",
     "lathe { cubic_spline 8, <0.3, 0.9>, <0.2, -0.9>, <0.9, -0.6>, <0.5, 0.2>, <0.8, 0.9>, <0.3, 0.9>, <0.2, -0.9>, <0.9, -0.6> "
     "rotate <-25, 0, 10> pigment { rgb <0.4, 0.6, 1> } finish { Hi } }"},
    {"lathe, bezier_spline",
     "lathe { bezier_spline 8, <0.2, -0.9>, <1.2, -0.8>, <0.1, 0.3>, <0.7, 0.9>, <0.7, 0.9>, <0.4, 0.6>, <0.5, -0.6>, <0.2, -0.9> "
     "rotate x * -30 pigment { rgb <1, 0.9, 0.3> } finish { Hi } }"},
    {"lathe, open profile to the axis, scaled",
     "lathe { cubic_spline 6, <0, -1>, <0, -0.8>, <0.8, -0.5>, <0.3, 0.3>, <0.6, 0.8>, <0.4, 1> "
     "scale <1.2, 0.9, 0.8> rotate x * -20 pigment { rgb <1, 0.4, 1> } finish { Hi } }"},
    {"sor", "sor { 7, <0, -1.2>, <0.3, -0.9>, <0.9, -0.6>, <0.5, 0.1>, <0.7, 0.6>, <0.4, 0.9>, <0.5, 1.3> "
            "rotate x * -25 pigment { rgb <1, 0.5, 0.2> } finish { Hi } }"},
    {"sor, open, sturm", "sor { 7, <0, -1.2>, <0.3, -0.9>, <0.9, -0.6>, <0.5, 0.1>, <0.7, 0.6>, <0.4, 0.9>, <0.5, 1.3> "
                         "open sturm rotate x * -35 pigment { rgb <0.5, 1, 0.8> } finish { Hi } }"},
    {"glass sor", "sor { 6, <0.2, -1>, <0.5, -0.9>, <0.9, -0.3>, <0.6, 0.5>, <0.8, 0.9>, <1, 1.2> "
                  "rotate x * -25 pigment { rgbf <0.9, 1, 0.9, 0.8> } interior { ior 1.4 } finish { Hi } }"},
};

static void test_revolved_vs_povray(void)
{
    size_t i;
    if (!povray_needed()) return;
    if (!write_png("g16.png", 31, 25, PNG_FORMAT_LINEAR_Y) ||
        !write_png("g8.png", 27, 23, PNG_FORMAT_GRAY) || !write_png("ga8.png", 23, 19, PNG_FORMAT_GA) ||
        !write_png("c8.png", 19, 21, PNG_FORMAT_RGB) || !write_png("p8.png", 21, 15, PNG_FORMAT_RGB_COLORMAP))
        return;
    printf("height fields, lathes, sors, %d x %d, no antialiasing:\n", W, H);
    for (i = 0; i < sizeof cases / sizeof *cases; i++) compare(cases[i].label, cases[i].object);
    printf("  the least share within 1 half step: %.3f %%\n", 100 * pov_compare_worst);
}

/* A clear error, at the file name, for what rt does not read */
static void test_refused(void)
{
    static const struct { const char *scene, *words; } bad[] = {
        {"height_field { function 1, 8 { x } }", "2 to 65535 samples"},
        {"height_field { function 8, 8 { pigment { rgb 1 } } pigment { rgb 1 } junk }", "modifier"},
        {"height_field { tiff \"a.tif\" }", "tiff height_field"},
        {"height_field { \"a.bmp\" }", "only PNG, JPEG, GIF, TGA and pot"},
        {"height_field { png \"one.png\" }", "at least 2 x 2"},
        {"lathe { 1, <1, 0> }", "at least 2 points"},
        {"lathe { 3, <1, 0>, <-1, 1>, <1, 2> }", "radius below 0"},
        {"sor { 5, <1, 0>, <1, 1>, <1, 0.5>, <1, 2>, <1, 3> }", "must increase"},
        {"sor { 4, <1, 0>, <1, 1>, <1, 2> }", ""},
    };
    size_t i;
    if (!write_png("one.png", 1, 1, PNG_FORMAT_GRAY)) return;
    for (i = 0; i < sizeof bad / sizeof *bad; i++) {
        char scene[600];
        int rc;
        check_case("refused: %s", bad[i].scene);
        snprintf(scene, sizeof scene, "camera { location -3 * z look_at 0 }\n%s\n", bad[i].scene);
        if (!write_file("bad.pov", scene)) continue;
        rc = rt("+Ibad.pov +Obad.png +W8 +H8 -D -V");
        CHECK(rc != 0);
        CHECK(strstr(out_text, "bad.pov:2:") != NULL);
        CHECK(strstr(out_text, bad[i].words) != NULL);
    }
}

int main(int argc, char **argv)
{
    if (pov_compare_begin(argc, argv, "revolved")) {
        RUN(test_revolved_vs_povray);
        RUN(test_refused);
        rt_run_end();
    }
    return check_summary("pov_revolved");
}
