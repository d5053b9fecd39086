/* The density_file pattern through build/rt against fresh POV-Ray renders, pixel by pixel.
   The df3 files are written by the test: small grids of pseudo-random voxels of 1, 2 and
   4 bytes. A plane cut obliquely through the unit cube (and past it, where the value is 0)
   is seen flat (ambient 1, diffuse 0) through a color_map, so that each pixel is the
   pattern's value: interpolate 0 (nearest), 1 (trilinear) and 2 (tricubic), the pattern
   transformed and turbulent, interpolate given as a later modifier, and density_file as a
   normal. The camera is set off the grid so that no pixel looks exactly at a voxel boundary,
   where the rounding of the hit point would decide. Bad files and values are refused at the
   file name or the value.

   build/rt must exist (make builds it first); RT_BIN names another. The bar: at least
   99.9 % of the pixels within one half-float step of POV-Ray's. */
#define _POSIX_C_SOURCE 200809L
#include "rt.h"
#include "rt_image.h"
#include "check.h"
#include "povray.h"
#include "rt_run.h"
#include "pov_compare.h"

#include <stdio.h>
#include <stdlib.h>
#include <string.h>

/* tmpdir/name: a df3 file of nx ny nz voxels of `bytes` bytes each (pseudo-random), cut to
   `keep` bytes where keep is not 0 */
static int write_df3(const char *name, int nx, int ny, int nz, int bytes, unsigned seed, size_t keep)
{
    char path[1200];
    unsigned char *b;
    size_t n = (size_t)nx * ny * nz, len = 6 + n * bytes, i;
    FILE *f;
    int ok;
    b = (unsigned char *)malloc(len);
    if (!CHECK(b != NULL)) return 0;
    b[0] = (unsigned char)(nx >> 8); b[1] = (unsigned char)nx;
    b[2] = (unsigned char)(ny >> 8); b[3] = (unsigned char)ny;
    b[4] = (unsigned char)(nz >> 8); b[5] = (unsigned char)nz;
    for (i = 6; i < len; i++) {
        seed = seed * 1103515245u + 12345u;
        b[i] = (unsigned char)(seed >> 16);
    }
    if (keep) len = keep;
    snprintf(path, sizeof path, "%s/%s", tmpdir, name);
    f = fopen(path, "wb");
    if (!CHECK(f != NULL)) { free(b); return 0; }
    ok = fwrite(b, 1, len, f) == len;
    ok = (fclose(f) == 0) && ok;
    free(b);
    return CHECK(ok);
}

/* an oblique plane through the cube and beyond it, seen flat */
#define FLAT(pigment)                                                                              \
    "#version 3.7;\n"                                                                              \
    "global_settings { assumed_gamma 1.0 }\n"                                                      \
    "camera { orthographic location <0.5037, 0.4981, -3> look_at <0.5037, 0.4981, 0> right 1.4 * x up 1.05 * y }\n" \
    "plane { z, 0 rotate <25, -35, 0> translate <0.5, 0.5, 0.5>\n"                               \
    "  pigment { " pigment " } finish { ambient 1 diffuse 0 } }\n"
#define MAP "color_map { [0 rgb <0, 0, 0.2>] [0.5 rgb <1, 0.2, 0>] [1 rgb <0.9, 1, 0.6>] }"

static const struct { const char *label, *scene; } cases[] = {
    {"interpolate 0 (nearest), 1 byte, 7 x 5 x 4", FLAT("density_file df3 \"a.df3\" " MAP)},
    {"interpolate 1 (trilinear), 1 byte", FLAT("density_file df3 \"a.df3\" interpolate 1 " MAP)},
    {"interpolate 2 (tricubic), 1 byte", FLAT("density_file df3 \"a.df3\" interpolate 2 " MAP)},
    {"interpolate 1, 2 bytes, 4 x 6 x 3", FLAT("density_file df3 \"b.df3\" interpolate 1 " MAP)},
    {"interpolate 2, 4 bytes, 3 x 3 x 5", FLAT("density_file df3 \"c.df3\" interpolate 2 " MAP)},
    {"interpolate 0, 4 bytes", FLAT("density_file df3 \"c.df3\" " MAP)},
    {"interpolate as a later modifier, transformed, frequency",
     FLAT("density_file df3 \"a.df3\" " MAP " frequency 2 interpolate 1 scale <1.2, 0.9, 1> rotate z * 10")},
    {"turbulence, tricubic", FLAT("density_file df3 \"b.df3\" interpolate 2 turbulence 0.2 " MAP)},
};

static void test_density_vs_povray(void)
{
    pov_compare_opts o;
    size_t i;
    if (!povray_needed()) return;
    printf("density_file, no antialiasing:\n");
    o.w = 140; o.h = 105; o.rt_options = NULL; o.exact = 0; o.threads = 0;
    for (i = 0; i < sizeof cases / sizeof *cases; i++) pov_compare(cases[i].label, cases[i].scene, o);
    o.w = 160; o.h = 120;
    pov_compare("density_file in a normal, its amount, interpolate after it",
                POV_COMPARE_STAGE
                "sphere { 0, 1 pigment { rgb <1, 0.8, 0.5> } finish { Hi }\n"
                "  normal { density_file df3 \"a.df3\", 0.8 interpolate 1 translate -0.5 scale 1.8 } }\n",
                o);
}

/* Bad files and values are refused at the file name or the value. */
static void test_density_errors(void)
{
    static const rt_refused bad[] = {
        {"plane { z, 0 pigment { density_file df3 \"cut.df3\" } }\n", "s.pov:1:41:", "ends early"},
        {"plane { z, 0 pigment { density_file df3 \"odd.df3\" } }\n", "s.pov:1:41:", "not 1, 2 or 4 per voxel"},
        {"plane { z, 0 pigment { density_file df3 \"head.df3\" } }\n", "s.pov:1:41:", "6-byte header"},
        {"plane { z, 0 pigment { density_file df3 \"none.df3\" } }\n", "s.pov:1:41:", "cannot find the density file"},
        {"plane { z, 0 pigment { density_file \"a.df3\" } }\n", "s.pov:1:37:", "df3 after density_file"},
        {"plane { z, 0 pigment { density_file df3 \"a.df3\" interpolate 3 } }\n", "s.pov:1:61:", "must be 0, 1 or 2"},
        {"plane { z, 0 pigment { bozo interpolate 1 } }\n", "s.pov:1:29:", "only for a density_file"},
    };
    if (!write_df3("cut.df3", 4, 4, 4, 1, 7, 6 + 63)) return;      /* a voxel short */
    if (!write_df3("odd.df3", 4, 4, 4, 1, 7, 6 + 64 * 3)) return;  /* 3 bytes a voxel */
    if (!write_df3("head.df3", 4, 4, 4, 1, 7, 4)) return;
    check_refused(bad, sizeof bad / sizeof *bad);
}

int main(int argc, char **argv)
{
    if (pov_compare_begin(argc, argv, "density")) {
        if (write_df3("a.df3", 7, 5, 4, 1, 1, 0) && write_df3("b.df3", 4, 6, 3, 2, 2, 0) &&
            write_df3("c.df3", 3, 3, 5, 4, 3, 0)) {
            RUN(test_density_errors);
            RUN(test_density_vs_povray);
        }
        rt_run_end();
    }
    return check_summary("pov_density");
}
