/* JPEG files in the scene reader (validate/pov/image.c) through build/rt against fresh
   POV-Ray renders, pixel by pixel. The files are written here with libjpeg: 8-bit colour
   (chroma subsampled, as libjpeg writes by default) and grey. Height fields from both (red
   the high byte of the height, green the low one: POV-Ray reads a grey JPEG as RGB too, so
   its heights are the level times 257), smooth and not, named by
   extension and by the jpeg keyword; image_map from both (a 3.7 scene decodes them as
   sRGB), interpolated and not, on a plane and on a sphere. A JPEG file that ends early,
   one that is not JPEG at all, and one named so that rt cannot tell what it is are refused
   at the file name.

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
/* after stdio.h, which jpeglib.h needs */
#include <jpeglib.h>

#define W 96
#define H 72

/* tmpdir/name: a w x h JPEG of 1 (grey) or 3 (colour) channels, a smooth relief with a
   step and a colour ramp; cut to `keep` bytes where keep is not 0 */
static int write_jpeg(const char *name, int w, int h, int channels, size_t keep)
{
    struct jpeg_compress_struct c;
    struct jpeg_error_mgr e;
    unsigned char *px = (unsigned char *)malloc((size_t)w * h * channels), *mem = NULL;
    unsigned long len = 0;
    char path[1200];
    FILE *f;
    int x, y, k, ok;
    if (!CHECK(px != NULL)) return 0;
    for (y = 0; y < h; y++)
        for (x = 0; x < w; x++) {
            double u = (double)x / (w - 1), v = (double)y / (h - 1);
            double r = 0.5 + 0.3 * sin(5.1 * u + 1.3) * cos(3.7 * v - 0.4) + (u > 0.6 && v < 0.4 ? 0.15 : 0);
            for (k = 0; k < channels; k++) {
                double g = k == 0 ? r : k == 1 ? 0.5 + 0.4 * cos(7.3 * u * v) : 0.2 + 0.6 * u;
                px[((size_t)y * w + x) * channels + k] = (unsigned char)(g * 255);
            }
        }
    c.err = jpeg_std_error(&e);
    jpeg_create_compress(&c);
    jpeg_mem_dest(&c, &mem, &len);
    c.image_width = (JDIMENSION)w;
    c.image_height = (JDIMENSION)h;
    c.input_components = channels;
    c.in_color_space = channels == 1 ? JCS_GRAYSCALE : JCS_RGB;
    jpeg_set_defaults(&c);
    jpeg_set_quality(&c, 85, TRUE);
    jpeg_start_compress(&c, TRUE);
    while (c.next_scanline < c.image_height) {
        JSAMPROW row = px + (size_t)c.next_scanline * w * channels;
        jpeg_write_scanlines(&c, &row, 1);
    }
    jpeg_finish_compress(&c);
    jpeg_destroy_compress(&c);
    free(px);
    if (keep && keep < len) len = (unsigned long)keep;
    snprintf(path, sizeof path, "%s/%s", tmpdir, name);
    f = fopen(path, "wb");
    ok = f && fwrite(mem, 1, len, f) == len;
    if (f) ok = (fclose(f) == 0) && ok;
    free(mem);
    return CHECK(ok);
}

#define HF_AT " translate <-0.5, 0, -0.5> scale <2.6, 1.1, 2.2> rotate y * 25 translate <0, -0.9, 0.3>"
#define FLAT " finish { ambient 1 diffuse 0 }"

static const struct { const char *label, *object; } cases[] = {
    {"height_field, colour JPEG (red high byte, green low)",
     "height_field { \"c.jpg\"" HF_AT " pigment { rgb <0.5, 0.6, 1> } finish { Hi } }"},
    {"height_field, colour JPEG, smooth", "height_field { \"c.jpg\" smooth" HF_AT " pigment { rgb 0.9 } finish { Hi } }"},
    {"height_field, grey JPEG (jpeg keyword)", "height_field { jpeg \"g.jpeg\"" HF_AT " pigment { rgb <0.9, 0.5, 0.7> } finish { Hi } }"},
    {"height_field, grey JPEG, smooth", "height_field { \"g.jpeg\" smooth" HF_AT " pigment { rgb <0.6, 0.9, 0.9> } finish { Hi } }"},
    {"image_map, colour JPEG on a plane",
     "plane { z, 1 pigment { image_map { jpeg \"c.jpg\" } translate <-0.5, -0.5, 0> scale 3 }" FLAT " }"},
    {"image_map, colour JPEG, interpolate 2, on a sphere",
     "sphere { 0, 1 pigment { image_map { \"c.jpg\" map_type 1 interpolate 2 } rotate y * 30 } finish { Hi } }"},
    {"image_map, grey JPEG, once, bicubic",
     "plane { z, 1 pigment { image_map { \"g.jpeg\" once interpolate 3 } translate <-0.5, -0.5, 0> scale 2.5 }" FLAT " }"},
};

static void test_jpeg_vs_povray(void)
{
    char scene[8192];
    pov_compare_opts o = {W, H, NULL, 0, 0};
    size_t i;
    if (!povray_needed()) return;
    printf("JPEG height fields and image maps, %d x %d, no antialiasing:\n", W, H);
    for (i = 0; i < sizeof cases / sizeof *cases; i++) {
        snprintf(scene, sizeof scene, "%s%s\n", POV_COMPARE_STAGE, cases[i].object);
        pov_compare(cases[i].label, scene, o);
    }
}

/* A bad file is refused at its name. */
static void test_jpeg_errors(void)
{
    static const rt_refused bad[] = {
        {"height_field { \"cut.jpg\" }\n", "s.pov:1:16:", "cut.jpg: "},
        {"plane { z, 0 pigment { image_map { jpeg \"cut.jpg\" } } }\n", "s.pov:1:36:", "cut.jpg: "},
        {"plane { z, 0 pigment { image_map { jpeg \"s.pov\" } } }\n", "s.pov:1:36:", "not a JPEG file"},
        {"height_field { \"g.jpx\" }\n", "s.pov:1:16:", "only PNG, JPEG, GIF, TGA and pot height_field files"},
        {"height_field { jpeg \"none.jpg\" }\n", "s.pov:1:16:", "cannot find the image file"},
    };
    if (!write_jpeg("cut.jpg", 40, 30, 3, 400)) return;
    check_refused(bad, sizeof bad / sizeof *bad);
}

int main(int argc, char **argv)
{
    if (pov_compare_begin(argc, argv, "jpeg")) {
        if (write_jpeg("c.jpg", 23, 17, 3, 0) && write_jpeg("g.jpeg", 21, 15, 1, 0)) {
            RUN(test_jpeg_errors);
            RUN(test_jpeg_vs_povray);
        }
        rt_run_end();
    }
    return check_summary("pov_jpeg");
}
