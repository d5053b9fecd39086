/* image_map pigments and image_pattern through build/rt against fresh POV-Ray renders, pixel by pixel. The
   PNG files are written by the test (libpng): a colour-mapped file with a tRNS chunk, 8-bit
   RGBA, 16-bit grey, and RGB files tagged with gAMA or sRGB chunks. The cases cover the map
   types (planar, spherical, cylindrical, torus), once, the interpolations, filter and
   transmit (all and per palette entry), gamma overrides and POV-Ray's three ways of taking a
   file's gamma (3.7 scenes, older scenes with and without assumed_gamma).

   build/rt must exist (make builds it first); RT_BIN names another. The bar: at least
   99.9 % of the pixels within one half-float step of POV-Ray's. */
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

/* A w x h PNG in tmpdir: type and depth as libpng's; v(x, y, channel) the stored values;
   for palettes, n entries of pal (rgb) and trans (alpha, nt of them). gamma > 0 writes a gAMA
   chunk (the file's encoding gamma), srgb an sRGB chunk. */
typedef struct png_spec {
    const char *name;
    int w, h, type, depth;
    int npal, ntrans, gamma_chunk;    /* gamma_chunk: 0 none, 1 gAMA 1/2.2, 2 sRGB */
} png_spec;

static unsigned value(const png_spec *s, int x, int y, int c)
{
    unsigned max = (1u << s->depth) - 1;
    if (s->type == PNG_COLOR_TYPE_PALETTE) return (unsigned)(x * 7 + y * 3) % (unsigned)s->npal;
    return (unsigned)((x * (37 + 11 * c) + y * (53 - 7 * c) + 29 * c) * (max / 97 + 1)) % (max + 1);
}

static int write_png(const png_spec *s)
{
    char path[1200];
    FILE *f;
    png_structp png;
    png_infop info;
    png_color pal[256];
    png_byte trans[256];
    unsigned char *row;
    int ch, x, y, c, bytes;
    snprintf(path, sizeof path, "%s/%s", tmpdir, s->name);
    if (!CHECK((f = fopen(path, "wb")) != NULL)) return 0;
    png = png_create_write_struct(PNG_LIBPNG_VER_STRING, NULL, NULL, NULL);
    info = png_create_info_struct(png);
    if (setjmp(png_jmpbuf(png))) { fclose(f); CHECK(0); return 0; }
    png_init_io(png, f);
    png_set_IHDR(png, info, (png_uint_32)s->w, (png_uint_32)s->h, s->depth, s->type, PNG_INTERLACE_NONE,
                 PNG_COMPRESSION_TYPE_DEFAULT, PNG_FILTER_TYPE_DEFAULT);
    if (s->type == PNG_COLOR_TYPE_PALETTE) {
        for (c = 0; c < s->npal; c++) {
            pal[c].red = (png_byte)(c * 53 % 256);
            pal[c].green = (png_byte)(255 - c * 31 % 256);
            pal[c].blue = (png_byte)(c * 97 % 256);
            trans[c] = (png_byte)(255 - c * 40 % 256);
        }
        png_set_PLTE(png, info, pal, s->npal);
        if (s->ntrans) png_set_tRNS(png, info, trans, s->ntrans, NULL);
    }
    if (s->gamma_chunk == 1) png_set_gAMA(png, info, 1 / 2.2);
    if (s->gamma_chunk == 2) png_set_sRGB(png, info, PNG_sRGB_INTENT_PERCEPTUAL);
    png_write_info(png, info);
    ch = s->type == PNG_COLOR_TYPE_PALETTE || s->type == PNG_COLOR_TYPE_GRAY ? 1
         : s->type == PNG_COLOR_TYPE_GRAY_ALPHA ? 2 : s->type == PNG_COLOR_TYPE_RGB ? 3 : 4;
    bytes = s->depth == 16 ? 2 : 1;
    row = (unsigned char *)malloc((size_t)s->w * ch * bytes);
    for (y = 0; y < s->h; y++) {
        for (x = 0; x < s->w; x++)
            for (c = 0; c < ch; c++) {
                unsigned v = value(s, x, y, c);
                if (bytes == 2) { row[(x * ch + c) * 2] = (unsigned char)(v >> 8); row[(x * ch + c) * 2 + 1] = (unsigned char)v; }
                else row[x * ch + c] = (unsigned char)v;
            }
        png_write_row(png, row);
    }
    png_write_end(png, NULL);
    png_destroy_write_struct(&png, &info);
    free(row);
    return CHECK(fclose(f) == 0);
}

static const png_spec files[] = {
    {"pal.png", 9, 7, PNG_COLOR_TYPE_PALETTE, 8, 6, 4, 0},
    {"rgba.png", 11, 8, PNG_COLOR_TYPE_RGB_ALPHA, 8, 0, 0, 0},
    {"grey16.png", 10, 6, PNG_COLOR_TYPE_GRAY, 16, 0, 0, 0},
    {"gama.png", 8, 8, PNG_COLOR_TYPE_RGB, 8, 0, 0, 1},
    {"srgb.png", 8, 5, PNG_COLOR_TYPE_RGB, 8, 0, 0, 2},
    {"rgb.png", 12, 9, PNG_COLOR_TYPE_RGB, 8, 0, 0, 0},
    {"grey8.png", 11, 7, PNG_COLOR_TYPE_GRAY, 8, 0, 0, 0},
    {"greya.png", 9, 8, PNG_COLOR_TYPE_GRAY_ALPHA, 8, 0, 0, 0},
};

static const char stage[] =
    "camera { location <0.5, 0.5, -2> look_at <0.5, 0.5, 0> angle 50 }\n"
    "light_source { <-3, 4, -10> rgb 1 }\n"
    "background { rgb <0.2, 0.3, 0.4> }\n"
    "#declare F = finish { ambient 0.3 diffuse 0.7 }\n";

static const struct { const char *label, *head, *scene; } cases[] = {
    {"palette with tRNS, planar", "#version 3.7; global_settings { assumed_gamma 1 }",
     "plane { z, 0 pigment { image_map { png \"pal.png\" } } finish { F } }"},
    {"palette, once, bilinear, filter 2 and transmit all", "#version 3.7; global_settings { assumed_gamma 1 }",
     "plane { z, 0 pigment { image_map { png \"pal.png\" once interpolate 2 filter 2, 0.7 transmit all 0.3 } "
     "scale 0.8 translate 0.1 } finish { F } }"},
    {"RGBA, normalised distance, rotated", "#version 3.7; global_settings { assumed_gamma 1 }",
     "plane { z, 0 pigment { image_map { \"rgba.png\" interpolate 4 filter all 0.2 } rotate z * 20 scale 0.6 } finish { F } }"},
    {"16-bit grey, spherical, bicubic", "#version 3.7; global_settings { assumed_gamma 1 }",
     "sphere { <0.5, 0.5, 0>, 0.6 pigment { image_map { png \"grey16.png\" map_type 1 interpolate 3 } rotate <20, 30, 0> "
     "translate <0.5, 0.5, 0> } finish { F } }"},
    {"gAMA chunk, cylindrical, once", "#version 3.7; global_settings { assumed_gamma 2.2 }",
     "sphere { <0.5, 0.5, 0>, 0.6 pigment { image_map { png \"gama.png\" map_type 2 once } translate -0.5 * y "
     "rotate x * 30 translate <0.5, 0.5, 0> } finish { F } }"},
    {"warp { turbulence } after a rotate, warp { repeat }", "#version 3.7; global_settings { assumed_gamma 1 }",
     "plane { z, 0 pigment { image_map { png \"rgb.png\" interpolate 2 } rotate z * 90 warp { turbulence 0.3 * x octaves 2 } "
     "warp { repeat y * 0.5 flip y } scale 0.7 } finish { F } }"},
    /* the pigment's own turbulence acts in the image's space, under every transform and warp */
    {"turbulence, transforms before and after it", "#version 3.7; global_settings { assumed_gamma 1 }",
     "#declare I = pigment { image_map { png \"rgb.png\" } translate -0.5 scale 0.8 }\n"
     "plane { z, 0 pigment { I turbulence 0.3 * x octaves 2 rotate z * 90 translate 0.5 } finish { F } }"},
    {"turbulence (POV-Ray's octaves, omega, lambda), a warp after it", "#version 3.7; global_settings { assumed_gamma 1 }",
     "plane { z, 0 pigment { image_map { png \"rgba.png\" interpolate 2 } turbulence <0.2, 0.3, 0.1> "
     "warp { repeat x * 0.5 } scale 0.9 } finish { F } }"},
    {"sRGB chunk, torus", "#version 3.7; global_settings { assumed_gamma 1 }",
     "torus { 1, 0.45 pigment { image_map { png \"srgb.png\" map_type 5 interpolate 2 } } rotate x * -60 scale 0.35 "
     "translate <0.5, 0.5, 0> finish { F } }"},
    {"gamma 2.2 override, 3.7 without assumed_gamma", "#version 3.7;",
     "plane { z, 0 pigment { image_map { png \"rgb.png\" gamma 2.2 } } finish { F } }"},
    {"3.6 scene with assumed_gamma 2.2", "#version 3.6; global_settings { assumed_gamma 2.2 }",
     "plane { z, 0 pigment { image_map { png \"rgb.png\" interpolate 2 } } finish { F } }"},
    {"3.6 scene with assumed_gamma 2.2, gAMA chunk", "#version 3.6; global_settings { assumed_gamma 2.2 }",
     "plane { z, 0 pigment { image_map { png \"gama.png\" } } finish { F } }"},
    {"3.6 scene without assumed_gamma", "#version 3.6;",
     "plane { z, 0 pigment { image_map { png \"rgb.png\" } } finish { F } }"},
    {"in a sky_sphere, spherical", "#version 3.7; global_settings { assumed_gamma 1 }",
     "sky_sphere { pigment { image_map { png \"rgba.png\" map_type 1 interpolate 2 } } }"},
    /* image_pattern: the stored values' grey (no file gamma), 8-bit grey cut to its levels,
       use_alpha's 1 - alpha */
    {"image_pattern, RGB, colour_map, bilinear, rotated", "#version 3.7; global_settings { assumed_gamma 1 }",
     "plane { z, 0 pigment { image_pattern { png \"rgb.png\" interpolate 2 } color_map { [0 rgb <0, 0, 0.2>] "
     "[0.5 rgb <1, 0.3, 0>] [1 rgb <0.8, 1, 0.6>] } rotate z * 15 scale 0.8 } finish { F } }"},
    {"image_pattern, gAMA chunk not applied", "#version 3.7; global_settings { assumed_gamma 1 }",
     "plane { z, 0 pigment { image_pattern { png \"gama.png\" } } finish { F } }"},
    {"image_pattern, sRGB chunk, gamma srgb, bicubic", "#version 3.7; global_settings { assumed_gamma 1 }",
     "plane { z, 0 pigment { image_pattern { png \"srgb.png\" gamma srgb interpolate 3 } } finish { F } }"},
    {"image_pattern, bicubic's overshoot held to 0..1", "#version 3.7; global_settings { assumed_gamma 1 }",
     "plane { z, 0 pigment { image_pattern { png \"grey8.png\" interpolate 3 } color_map { [0 rgb <1, 0, 0>] "
     "[1 rgb <0, 0, 1>] } } finish { F } }"},
    {"image_pattern, 8-bit grey, gamma 2.2, pigment_map", "#version 3.7; global_settings { assumed_gamma 1 }",
     "plane { z, 0 pigment { image_pattern { \"grey8.png\" gamma 2.2 } pigment_map { [0 checker rgb 1, rgb 0 scale 0.05] "
     "[1 rgb <1, 0.5, 0>] } } finish { F } }"},
    {"image_pattern, 16-bit grey, cylindrical, frequency", "#version 3.7; global_settings { assumed_gamma 1 }",
     "sphere { <0.5, 0.5, 0>, 0.6 pigment { image_pattern { png \"grey16.png\" map_type 2 interpolate 4 } frequency 2 "
     "translate -0.5 * y rotate x * 30 translate <0.5, 0.5, 0> } finish { F } }"},
    {"image_pattern, grey and alpha, use_alpha, spherical", "#version 3.7; global_settings { assumed_gamma 1 }",
     "sphere { <0.5, 0.5, 0>, 0.6 pigment { image_pattern { png \"greya.png\" use_alpha map_type 1 } "
     "color_map { [0 rgb 1] [1 rgb <0.1, 0.4, 0.2>] } rotate y * 40 translate <0.5, 0.5, 0> } finish { F } }"},
    {"image_pattern, palette, use_alpha, once", "#version 3.7; global_settings { assumed_gamma 1 }",
     "plane { z, 0 pigment { image_pattern { png \"pal.png\" use_alpha once } scale 0.8 translate 0.1 } finish { F } }"},
    {"image_pattern, palette grey, RGBA without use_alpha", "#version 3.7; global_settings { assumed_gamma 1 }",
     "plane { z, 0 pigment { image_pattern { png \"pal.png\" } scale 0.5 } finish { F } }\n"
     "sphere { <0.8, 0.5, -0.3>, 0.3 pigment { image_pattern { png \"rgba.png\" } scale 0.3 } finish { F } }"},
    {"image_pattern, RGB without alpha, use_alpha", "#version 3.7; global_settings { assumed_gamma 1 }",
     "plane { z, 0 pigment { image_pattern { png \"rgb.png\" use_alpha } color_map { [0 rgb <1, 0, 0>] [1 rgb 1] } } "
     "finish { F } }"},
    {"image_pattern, turbulence, warp, in a texture", "#version 3.7; global_settings { assumed_gamma 1 }",
     "plane { z, 0 texture { image_pattern { png \"rgb.png\" } turbulence 0.2 warp { repeat x * 0.4 } "
     "texture_map { [0 pigment { rgb <0, 0, 1> } finish { F }] [1 pigment { rgb <1, 1, 0> } finish { F }] } } }"},
    {"image_pattern in normals, its own and pigment_pattern's", "#version 3.7; global_settings { assumed_gamma 1 }",
     "plane { z, 0 pigment { rgb 0.8 } normal { image_pattern { png \"rgb.png\" interpolate 2 } 0.6 } "
     "finish { F phong 0.5 } }\n"
     "sphere { <0.5, 0.5, -0.2>, 0.35 pigment { rgb 0.8 } normal { pigment_pattern { image_pattern { png \"grey8.png\" } } 2 "
     "scale 0.4 } finish { F phong 0.5 } }"},
};

static void compare(const char *label, const char *head, const char *body)
{
    char scene[8192];
    pov_compare_opts o = {W, H, "--half", 0, 0};
    snprintf(scene, sizeof scene, "%s\n%s%s\n", head, stage, body);
    pov_compare(label, scene, o);
}

static void test_image_vs_povray(void)
{
    size_t i;
    if (!povray_needed()) return;
    printf("image_map, %d x %d, no antialiasing:\n", W, H);
    for (i = 0; i < sizeof cases / sizeof *cases; i++) compare(cases[i].label, cases[i].head, cases[i].scene);
}

/* What rt cannot read is refused where it is named. */
static void test_image_errors(void)
{
    static const rt_refused bad[] = {
        {"plane { z, 0 pigment { image_map { tiff \"a.tif\" } } }\n", "s.pov:1:36:", "tiff image files are not supported"},
        {"plane { z, 0 pigment { image_map { \"a.bmp\" } } }\n", "s.pov:1:36:", "only PNG, JPEG, GIF and TGA image files"},
        {"plane { z, 0 pigment { image_map { png \"none.png\" } } }\n", "s.pov:1:36:", "cannot find the image file"},
        {"plane { z, 0 pigment { image_map { png \"s.pov\" } } }\n", "s.pov:1:36:", "not a PNG file"},
        {"plane { z, 0 pigment { image_map { png \"cut.png\" } } }\n", "s.pov:1:36:", "cut.png: "},
        {"plane { z, 0 pigment { image_map { png \"rgb.png\" map_type 3 } } }\n", "s.pov:1:50:", "map_type 3"},
        {"plane { z, 0 pigment { image_map { png \"rgb.png\" filter 1, 0.5 } } }\n", "s.pov:1:50:", "colour-mapped"},
        {"plane { z, 0 pigment { image_map { png \"pal.png\" transmit 7, 0.5 } } }\n", "s.pov:1:50:", "out of range"},
        {"plane { z, 0 pigment { image_map { png \"pal.png\" interpolate 1 } } }\n", "s.pov:1:50:", "interpolate must be"},
        {"plane { z, 0 pigment { image_pattern { png \"rgb.png\" use_index } } }\n", "s.pov:1:54:", "use_alpha or '}' in the image_pattern"},
        {"plane { z, 0 pigment { image_pattern { tiff \"a.tif\" } } }\n", "s.pov:1:40:", "tiff image files are not supported"},
        {"plane { z, 0 pigment { image_pattern { png \"none.png\" } } }\n", "s.pov:1:40:", "cannot find the image file"},
    };
    if (!write_file("cut.png", "\x89PNG\r\n\x1a\n\x01\x02")) return;   /* a PNG that ends early */
    check_refused(bad, sizeof bad / sizeof *bad);
}

int main(int argc, char **argv)
{
    size_t i;
    if (pov_compare_begin(argc, argv, "image")) {
        for (i = 0; i < sizeof files / sizeof *files; i++) write_png(&files[i]);
        RUN(test_image_errors);
        RUN(test_image_vs_povray);
        rt_run_end();
    }
    return check_summary("pov_image");
}
