/* test_pattern.c - POV-Ray 3.7's noise, turbulence, patterns and colour maps
   (validate/pov/noise.c, validate/pov/pattern.c) against fresh POV-Ray renders.

   First the generated tables and noise values against the check values of their
   generating procedures. Then each case is a plane facing an orthographic camera with
   `finish { ambient 1 diffuse 0 }`, so that every pixel is the pigment's colour at one
   known point: 64x64 pixels, rendered by the installed povray to EXR (half float, linear),
   and compared with pov_pattern_value() + pov_color_map_value() at the same points.
   Pixel (i, j), j from the top, sees
       x = cx + W ((i + 1/2)/64 - 1/2),   y (or z) = cy + H (1/2 - (j + 1/2)/64)
   on the plane z = c0 (or y = c0 for the patterns of the x-z plane). All cases are the
   frames of one POV-Ray animation (#switch on frame_number), one povray run in all.
   Behind every plane is a blue background: it shows only through a colour map's filter
   and transmit, where POV-Ray's pixel is (1 - f - t) colour + (f colour + t) background.

   The bar, for every case: every pixel, every channel, equal after rounding to half float
   (0 steps). Cases marked "x1000" add `frequency 1000`, so that the stored value is
   frac(1000 v) and a half-float step resolves v to about 2.4e-7: agreement far below the
   image's precision, through up to 10 noise octaves. POV-Ray is required, as in
   test_povray.c: without it the test fails and says how to install it.
   TEST_PATTERN_ONLY=substring runs only the cases whose names contain it. */
#define _POSIX_C_SOURCE 200809L
#include "rt.h"
#include "rt_image.h"
#include "check.h"
#include "povray.h"
#include "validate/pov/noise.c"
#include "validate/pov/pattern.c"

#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <unistd.h>

#define N 64

static char tmpdir[512];
static pov_pattern_tables *tables;
/* every scene's background: what a pigment's filter and transmit let through */
static const float bg[3] = {0.2f, 0.5f, 0.9f};

/* ---- the generated tables ---- */

static void check_tables(void)
{
    static const int hash0[8] = {2291, 2574, 3654, 1557, 1196, 3388, 2637, 1820};
    static const int perm0[8] = {0, 1, 386, 3, 649, 1576, 1405, 7};
    static const double pts[4][3] = {{0.5, 0.5, 0.5}, {1.25, -2.75, 3.1}, {-0.3, 0.7, -12.9}, {1000.2, -999.7, 1234.56}};
    static const double want[4][4] = {{-0.086539529, 0.413460471, 0.473142170, 0.672103844},
                                      {0.163713817, 0.663713817, 0.595730228, 0.575675205},
                                      {-0.262560377, 0.237439623, 0.386917333, 0.368305068},
                                      {-0.006467655, 0.493532345, 0.512365844, 0.699313833}};
    const pov_noise *n = &tables->noise;
    double sum = 0;
    int i, missing = -1, zeros = 0, seen[2048];
    pov_vec3 d;

    for (i = 0; i < 8; i++) CHECK_INT(n->hash[i], hash0[i]);
    CHECK_INT(n->hash[4095], 3088);
    CHECK_INT(n->hash[4096 + 17], n->hash[17]);
    CHECK_NEAR(n->rnd[0], -1, 0);
    CHECK_NEAR(n->rnd[1], 0.604974, 0);
    CHECK_NEAR(n->rnd[2], -0.937102, 0);
    CHECK_NEAR(n->rnd[5], -0.0161593, 0);
    CHECK_NEAR(n->rnd[266], 0.566186, 0);
    for (i = 0; i < 267; i++) sum += n->rnd[i];
    CHECK_NEAR(sum, -8.35044816, 5e-9);
    CHECK_NEAR(n->grad[0][0], 0.60442507, 5e-9);
    CHECK_NEAR(n->grad[0][1], 0.70526029, 5e-9);
    CHECK_NEAR(n->grad[0][2], 0.37051081, 5e-9);
    CHECK_NEAR(n->grad[1][0], 0.98195105, 5e-9);
    CHECK_NEAR(n->grad[2048 + 1][2], n->grad[1][2], 0);
    for (i = 0; i < 8; i++) CHECK_INT(n->perm[i], perm0[i]);
    CHECK_INT(n->perm[2046], 1710);
    CHECK_INT(n->perm[2047], 2047);
    CHECK_INT(n->perm[2048], 0);
    CHECK_INT(n->perm[2049], 1);
    /* not a permutation: one value is missing and 0 appears twice */
    memset(seen, 0, sizeof seen);
    for (i = 0; i < 2048; i++) seen[n->perm[i]]++;
    for (i = 0; i < 2048; i++) {
        if (seen[i] == 0) missing = i;
    }
    zeros = seen[0];
    CHECK_INT(missing, 1017);
    CHECK_INT(zeros, 2);
    for (i = 0; i < 4; i++) {
        pov_vec3 p;
        p.x = pts[i][0];
        p.y = pts[i][1];
        p.z = pts[i][2];
        CHECK_NEAR(pov_noise_lattice(n, p), want[i][0], 5e-10);
        CHECK_NEAR(pov_noise_value(n, p, 1), want[i][1], 5e-10);
        CHECK_NEAR(pov_noise_value(n, p, 2), want[i][2], 5e-10);
        CHECK_NEAR(pov_noise_value(n, p, 3), want[i][3], 5e-10);
    }
    d.x = d.y = d.z = 0.5;
    d = pov_dnoise(n, d);
    CHECK_NEAR(d.x, -0.086539529, 5e-10);
    CHECK_NEAR(d.y, -0.199517494, 5e-10);
    CHECK_NEAR(d.z, 0.073615244, 5e-10);
    /* the cell patterns' random numbers (MT19937, seed 5489) and their hash */
    CHECK_NEAR(tables->rands[0], 0.8147236919030547, 1e-16);
    CHECK_NEAR(tables->rands[1], 0.13547700410708785, 1e-16);
    CHECK_NEAR(tables->rands[4095], 0.9382431106641889, 1e-16);
    CHECK_INT(pp_hash3d(n, 0, 0, 0), 3687);
    CHECK_INT(pp_hash3d(n, 1, 2, 3), 560);
    CHECK_INT(pp_hash3d(n, -1, -1, -1), 3535);
}

/* ---- the render cases ---- */

typedef struct pcase {
    const char *name;
    const char *pigment;   /* the pigment block's contents */
    void (*setup)(pov_pattern *p, pov_color_map *m);
    char plane;            /* 'z': plane z = c0, or 'y': plane y = c0 (x-z patterns) */
    double cx, cy, c0, w, h;
    double scale;          /* the pattern's `scale` (0: none) */
    const char *globals;   /* more global_settings, or NULL */
} pcase;

#define SETUP(fn, kind, body)                                                                      \
    static void fn(pov_pattern *p, pov_color_map *m)                                               \
    {                                                                                              \
        *p = pov_pattern_init(kind);                                                               \
        (void)m;                                                                                   \
        body;                                                                                      \
        pov_pattern_normalize(p);                                                                  \
    }

static void set_map(pov_color_map *m, int n, const float (*e)[6])
{
    int i, k;
    m->count = n;
    for (i = 0; i < n; i++) {
        m->pos[i] = e[i][0];
        for (k = 0; k < 5; k++) m->rgbft[i][k] = e[i][1 + k];
    }
}

static void turb(pov_pattern *p, double x, double y, double z)
{
    p->turbulent = 1;
    p->turb.amount.x = x;
    p->turb.amount.y = y;
    p->turb.amount.z = z;
}

SETUP(bozo1, POV_PAT_BOZO, p->noise_generator = 1)
SETUP(bozo2, POV_PAT_BOZO, p->noise_generator = 2)
SETUP(bozo3, POV_PAT_BOZO, p->noise_generator = 3)
SETUP(bozo1k1, POV_PAT_BOZO, p->noise_generator = 1; p->frequency = 1000)
SETUP(bozo1k2, POV_PAT_BOZO, p->noise_generator = 2; p->frequency = 1000)
SETUP(bozo1k3, POV_PAT_BOZO, p->noise_generator = 3; p->frequency = 1000)
SETUP(spotted, POV_PAT_SPOTTED, p->noise_generator = 2)
SETUP(bumps3, POV_PAT_BUMPS, p->noise_generator = 3)
SETUP(dents1, POV_PAT_DENTS, p->noise_generator = 1)
SETUP(dents3, POV_PAT_DENTS, p->noise_generator = 3)
SETUP(granite1, POV_PAT_GRANITE, p->noise_generator = 1)
SETUP(granite2, POV_PAT_GRANITE, p->noise_generator = 2)
SETUP(granite3, POV_PAT_GRANITE, p->noise_generator = 3)
SETUP(granite3k, POV_PAT_GRANITE, p->noise_generator = 3; p->frequency = 1000)
SETUP(granite_turb, POV_PAT_GRANITE, turb(p, 0.2, 0.2, 0.2))
SETUP(wrinkles1, POV_PAT_WRINKLES, p->noise_generator = 1)
SETUP(wrinkles2, POV_PAT_WRINKLES, p->noise_generator = 2)
SETUP(wrinkles3, POV_PAT_WRINKLES, p->noise_generator = 3)
SETUP(wrinkles2k, POV_PAT_WRINKLES, p->noise_generator = 2; p->frequency = 1000)
SETUP(marble, POV_PAT_MARBLE, (void)0)
SETUP(marble_t1, POV_PAT_MARBLE, p->noise_generator = 1; turb(p, 0.8, 0.8, 0.8))
SETUP(marble_t2, POV_PAT_MARBLE, turb(p, 0.8, 0.8, 0.8))
SETUP(marble_t3, POV_PAT_MARBLE, p->noise_generator = 3; turb(p, 0.8, 0.8, 0.8))
SETUP(marble_oct, POV_PAT_MARBLE, turb(p, 1.3, 1.3, 1.3); p->turb.octaves = 8; p->turb.lambda = 1.7f;
      p->turb.omega = 0.6f)
SETUP(marble_rampk, POV_PAT_MARBLE, p->wave = POV_WAVE_RAMP; turb(p, 0.9, 0.9, 0.9); p->turb.octaves = 7;
      p->turb.omega = 0.55f; p->turb.lambda = 2.1f; p->frequency = 1000)
SETUP(wood, POV_PAT_WOOD, (void)0)
SETUP(wood_t, POV_PAT_WOOD, turb(p, 0.1, 0.2, 0))
SETUP(wood_tk, POV_PAT_WOOD, p->wave = POV_WAVE_RAMP; turb(p, 0.2, 0.1, 0); p->frequency = 1000)
SETUP(agate1, POV_PAT_AGATE, p->noise_generator = 1)
SETUP(agate3, POV_PAT_AGATE, p->noise_generator = 3)
SETUP(agate_at, POV_PAT_AGATE, p->agate_turb = 0.6f)
SETUP(agate_turb, POV_PAT_AGATE, turb(p, 0.3, 0.3, 0.3); p->agate_turb = 1.4f; p->turb.octaves = 4)
SETUP(bozo_t1, POV_PAT_BOZO, p->noise_generator = 1; turb(p, 0.5, 0.5, 0.5))
SETUP(bozo_t3, POV_PAT_BOZO, p->noise_generator = 3; turb(p, 0.5, 0.5, 0.5))
SETUP(bozo_tv, POV_PAT_BOZO, turb(p, 0.3, 0.6, 0.9); p->turb.octaves = 3; p->turb.omega = 0.7f;
      p->turb.lambda = 2.5f)
SETUP(bozo_tk, POV_PAT_BOZO, p->noise_generator = 3; turb(p, 0.7, 0.7, 0.7); p->frequency = 1000)
SETUP(bozo_fp, POV_PAT_BOZO, p->frequency = 3; p->phase = 0.3f)
SETUP(bozo_fneg, POV_PAT_BOZO, p->frequency = -2)
SETUP(bozo_sine, POV_PAT_BOZO, p->wave = POV_WAVE_SINE; p->frequency = 2)
SETUP(bozo_tri, POV_PAT_BOZO, p->wave = POV_WAVE_TRIANGLE)
SETUP(bozo_scallop, POV_PAT_BOZO, p->wave = POV_WAVE_SCALLOP)
SETUP(bozo_cubic, POV_PAT_BOZO, p->wave = POV_WAVE_CUBIC)
SETUP(bozo_poly, POV_PAT_BOZO, p->wave = POV_WAVE_POLY; p->exponent = 2.5f)
SETUP(marble_ramp, POV_PAT_MARBLE, p->wave = POV_WAVE_RAMP)
SETUP(leopard, POV_PAT_LEOPARD, (void)0)
SETUP(gradient, POV_PAT_GRADIENT, p->gradient.x = 1; p->gradient.y = 2; p->gradient.z = 0.5)
SETUP(gradient_y, POV_PAT_GRADIENT, p->gradient.x = 0; p->gradient.y = 1)
SETUP(onion, POV_PAT_ONION, (void)0)
SETUP(radial, POV_PAT_RADIAL, (void)0)
SETUP(spherical, POV_PAT_SPHERICAL, (void)0)
SETUP(spherical_k, POV_PAT_SPHERICAL, p->frequency = 1000)
SETUP(cylindrical, POV_PAT_CYLINDRICAL, (void)0)
SETUP(boxed, POV_PAT_BOXED, (void)0)
SETUP(planar, POV_PAT_PLANAR, (void)0)
SETUP(ripples, POV_PAT_RIPPLES, (void)0)
SETUP(ripples_fp, POV_PAT_RIPPLES, p->frequency = 3; p->phase = 0.25f)
SETUP(ripples_n3, POV_PAT_RIPPLES, p->number_of_waves = 3)
SETUP(waves, POV_PAT_WAVES, (void)0)
SETUP(waves_fp, POV_PAT_WAVES, p->frequency = 2; p->phase = 0.1f)
SETUP(crackle, POV_PAT_CRACKLE, (void)0)
SETUP(crackle_form, POV_PAT_CRACKLE, p->form.x = -0.5; p->form.y = 0.8; p->form.z = 0.3)
SETUP(crackle_m1, POV_PAT_CRACKLE, p->metric = 1; p->offset = 0.3)
SETUP(crackle_m3, POV_PAT_CRACKLE, p->metric = 3; p->form.x = 0; p->form.y = 1; p->form.z = 0)
SETUP(crackle_off, POV_PAT_CRACKLE, p->offset = 0.5)
SETUP(crackle_solid, POV_PAT_CRACKLE, p->solid = 1; p->noise_generator = 3)
SETUP(crackle_turb, POV_PAT_CRACKLE, turb(p, 0.3, 0.3, 0.3))
SETUP(crackle_k, POV_PAT_CRACKLE, p->metric = 3; p->frequency = 1000)
SETUP(cells, POV_PAT_CELLS, (void)0)
SETUP(quilted, POV_PAT_QUILTED, (void)0)
SETUP(quilted_c, POV_PAT_QUILTED, p->control0 = 0.2f; p->control1 = 0.9f)
SETUP(spiral1, POV_PAT_SPIRAL1, p->arms = 5)
SETUP(spiral2, POV_PAT_SPIRAL2, p->arms = 3)
SETUP(spiral1_t, POV_PAT_SPIRAL1, p->arms = 5; turb(p, 0.4, 0.4, 0.4); p->turb.octaves = 3)
SETUP(spiral2_t, POV_PAT_SPIRAL2, p->arms = 2; turb(p, 0.3, 0.3, 0.3))
SETUP(spiral1_k, POV_PAT_SPIRAL1, p->arms = -4; p->wave = POV_WAVE_RAMP; p->frequency = 1000)
SETUP(tiling1, POV_PAT_TILING, p->tiling = 1)
SETUP(tiling2, POV_PAT_TILING, p->tiling = 2)
SETUP(tiling3, POV_PAT_TILING, p->tiling = 3)
SETUP(tiling4, POV_PAT_TILING, p->tiling = 4)
SETUP(tiling5, POV_PAT_TILING, p->tiling = 5)
SETUP(tiling6, POV_PAT_TILING, p->tiling = 6)
SETUP(tiling5_k, POV_PAT_TILING, p->tiling = 5; p->frequency = 1000)
SETUP(tiling6_k, POV_PAT_TILING, p->tiling = 6; p->frequency = 1000)

static void fractal(pov_pattern *p, int n, int ext, double ef, int in, double inf)
{
    p->iterations = n;
    p->exterior_type = ext;
    p->exterior_factor = ef;
    p->interior_type = in;
    p->interior_factor = inf;
}

static void julia_c(pov_pattern *p, double cr, double ci)
{
    p->julia[0] = cr;
    p->julia[1] = ci;
}

SETUP(mandel, POV_PAT_MANDEL, fractal(p, 30, 1, 1, 0, 1))
SETUP(mandel_e3, POV_PAT_MANDEL, fractal(p, 20, 1, 1, 1, 1); p->fractal_exponent = 3)
SETUP(mandel_e4, POV_PAT_MANDEL, fractal(p, 20, 1, 1, 4, 1); p->fractal_exponent = 4)
SETUP(mandel_e5, POV_PAT_MANDEL, fractal(p, 20, 1, 1, 2, 1); p->fractal_exponent = 5)
SETUP(mandel_e8, POV_PAT_MANDEL, fractal(p, 15, 6, 0.3, 3, 1); p->fractal_exponent = 8)
SETUP(mandel_in5_ex6, POV_PAT_MANDEL, fractal(p, 10, 6, 0.05, 5, 2))
SETUP(mandel_in1_ex5, POV_PAT_MANDEL, fractal(p, 50, 5, 0.01, 1, 0.5))
SETUP(mandel_ex0_in6, POV_PAT_MANDEL, fractal(p, 25, 0, 0.4, 6, 3))
SETUP(mandel_ex2_in2, POV_PAT_MANDEL, fractal(p, 25, 2, 0.3, 2, 0.7))
SETUP(mandel_ex3_in3, POV_PAT_MANDEL, fractal(p, 25, 3, 0.3, 3, 0.7))
SETUP(mandel_ex4_in4, POV_PAT_MANDEL, fractal(p, 25, 4, 0.1, 4, 0.9))
SETUP(mandel_ex7, POV_PAT_MANDEL, fractal(p, 40, 7, 4.5, 0, 1))
SETUP(mandel_ex8, POV_PAT_MANDEL, fractal(p, 40, 8, 4.5, 0, 1))
SETUP(julia, POV_PAT_JULIA, fractal(p, 30, 1, 1, 1, 1); julia_c(p, 0.3, 0.44))
SETUP(julia_e3, POV_PAT_JULIA, fractal(p, 20, 1, 1, 0, 1); julia_c(p, -0.5, 0.5); p->fractal_exponent = 3)
SETUP(magnet1m, POV_PAT_MAGNET, fractal(p, 50, 5, 1, 1, 200))
SETUP(magnet2m, POV_PAT_MAGNET, fractal(p, 30, 1, 1, 1, 1); p->magnet_type = 2)
SETUP(magnet1j, POV_PAT_MAGNET, fractal(p, 30, 1, 1, 1, 1); p->magnet_julia = 1; julia_c(p, 1.2, 0.4))
SETUP(magnet2j, POV_PAT_MAGNET, fractal(p, 30, 2, 0.2, 0, 1); p->magnet_type = 2; p->magnet_julia = 1;
      julia_c(p, 0.8, -0.6))
SETUP(mandel_default, POV_PAT_MANDEL, fractal(p, 30, 1, 1, 0, 1); pov_color_map_default(POV_PAT_MANDEL, m))
SETUP(magnet_default, POV_PAT_MAGNET, fractal(p, 30, 1, 1, 0, 1); pov_color_map_default(POV_PAT_MAGNET, m))
SETUP(julia_default, POV_PAT_JULIA, fractal(p, 30, 1, 1, 0, 1); julia_c(p, 0.3, 0.44);
      pov_color_map_default(POV_PAT_JULIA, m))

static const float halves[3][6] = {{0, 0, 0, 0, 0, 0}, {1, 0.5f, 0.5f, 0.5f, 0, 0}, {2, 1, 1, 1, 0, 0}};
SETUP(checker, POV_PAT_CHECKER, set_map(m, 2, halves + 1); m->pos[0] = 0; m->pos[1] = 1)
SETUP(hexagon, POV_PAT_HEXAGON, set_map(m, 3, halves))
SETUP(brick, POV_PAT_BRICK, set_map(m, 2, halves + 1); m->pos[0] = 0; m->pos[1] = 1)
SETUP(brick_s, POV_PAT_BRICK, set_map(m, 2, halves + 1); m->pos[0] = 0; m->pos[1] = 1; p->brick_size.x = 2;
      p->brick_size.y = 1; p->brick_size.z = 1.5; p->mortar = 0.2)

/* colour maps: entries inside (0,1), so values below the first and above the last occur;
   channels that differ; two entries at one position (a sharp edge) */
static const float map4[4][6] = {{0.25f, 0.9f, 0.1f, 0.3f, 0, 0},
                                 {0.4f, 0.2f, 0.7f, 0.05f, 0, 0},
                                 {0.4f, 1.0f, 1.0f, 0.0f, 0, 0},
                                 {0.7f, 0.1f, 0.35f, 0.8f, 0, 0}};
SETUP(bozo_map4, POV_PAT_BOZO, set_map(m, 4, map4))
static const float map_one[1][6] = {{0.5f, 0.3f, 0.6f, 0.9f, 0, 0}};
static const float map_ft[3][6] = {{0.2f, 1, 0.5f, 0, 0.6f, 0.1f}, {0.5f, 0.2f, 0.9f, 0.4f, 0.3f, 0.3f},
                                   {0.8f, 0, 0.3f, 1, 0, 0.7f}};
SETUP(bozo_map_ft, POV_PAT_BOZO, set_map(m, 3, map_ft))
SETUP(gradient_map1, POV_PAT_GRADIENT, set_map(m, 1, map_one))
static const float map_many[9][6] = {{0, 0, 0, 0, 0, 0},          {0.1f, 1, 0, 0, 0, 0},      {0.2f, 0, 1, 0, 0, 0},
                                     {0.3f, 0, 0, 1, 0, 0},       {0.45f, 1, 1, 0, 0, 0},     {0.55f, 0, 1, 1, 0, 0},
                                     {0.7f, 1, 0, 1, 0, 0},       {0.85f, 0.3f, 0.3f, 0.3f, 0, 0}, {1, 1, 1, 1, 0, 0}};
SETUP(granite_many, POV_PAT_GRANITE, p->noise_generator = 3; set_map(m, 9, map_many))
/* default maps */
SETUP(marble_default, POV_PAT_MARBLE, pov_color_map_default(POV_PAT_MARBLE, m))
SETUP(bozo_default, POV_PAT_BOZO, p->frequency = 2; pov_color_map_default(POV_PAT_BOZO, m))
SETUP(spotted_default, POV_PAT_SPOTTED, pov_color_map_default(POV_PAT_SPOTTED, m))
SETUP(wood_default, POV_PAT_WOOD, p->wave = POV_WAVE_RAMP; pov_color_map_default(POV_PAT_WOOD, m))
SETUP(agate_default, POV_PAT_AGATE, pov_color_map_default(POV_PAT_AGATE, m))
SETUP(radial_default, POV_PAT_RADIAL, pov_color_map_default(POV_PAT_RADIAL, m))
SETUP(checker_default, POV_PAT_CHECKER, pov_color_map_default(POV_PAT_CHECKER, m))
SETUP(hexagon_default, POV_PAT_HEXAGON, pov_color_map_default(POV_PAT_HEXAGON, m))
SETUP(brick_default, POV_PAT_BRICK, pov_color_map_default(POV_PAT_BRICK, m))

#define MAP01 " color_map { [0 rgb 0] [1 rgb 1] }"
#define BOX0 'z', 0, 0, 0.37, 4, 4
#define BOXNEG 'z', -7.3, -3.1, -2.63, 4, 4
#define BOX1E3 'z', 1000.2, -999.7, 1234.56, 4, 4
#define BOX1E5 'z', 100000.3, -100000, -54321.9, 4, 4
#define BOXFAR 'z', -100000.3, 100000.7, 77777.7, 4, 4
#define BOXY 'y', 0, 0, 0.37, 4, 4
#define BOXMANDEL 'z', -0.6, 0.1, 0, 3, 3
#define BOXJULIA 'z', 0, 0, 0, 3, 3
#define BOXMAGNET 'z', 1, 0.2, 0, 6, 6

static const pcase cases[] = {
    {"bozo gen 1", "bozo noise_generator 1" MAP01, bozo1, BOX0, 0, NULL},
    {"bozo gen 2", "bozo noise_generator 2" MAP01, bozo2, BOX0, 0, NULL},
    {"bozo gen 3", "bozo noise_generator 3" MAP01, bozo3, BOX0, 0, NULL},
    {"bozo gen 1, negative box", "bozo noise_generator 1" MAP01, bozo1, BOXNEG, 0, NULL},
    {"bozo gen 2, negative box", "bozo noise_generator 2" MAP01, bozo2, BOXNEG, 0, NULL},
    {"bozo gen 3, negative box", "bozo noise_generator 3" MAP01, bozo3, BOXNEG, 0, NULL},
    {"bozo gen 2, box at 1e3", "bozo noise_generator 2" MAP01, bozo2, BOX1E3, 0, NULL},
    {"bozo gen 1, box at 1e5", "bozo noise_generator 1" MAP01, bozo1, BOX1E5, 0, NULL},
    {"bozo gen 3, box at 1e5", "bozo noise_generator 3" MAP01, bozo3, BOX1E5, 0, NULL},
    {"bozo, no generator given (2)", "bozo" MAP01, bozo2, BOX0, 0, NULL},
    {"bozo, global noise_generator 3", "bozo" MAP01, bozo3, BOX0, 0, "noise_generator 3"},
    {"bozo gen 1 x1000", "bozo noise_generator 1 frequency 1000" MAP01, bozo1k1, BOX0, 0, NULL},
    {"bozo gen 2 x1000", "bozo noise_generator 2 frequency 1000" MAP01, bozo1k2, BOX0, 0, NULL},
    {"bozo gen 3 x1000, far box", "bozo noise_generator 3 frequency 1000" MAP01, bozo1k3, BOXFAR, 0, NULL},
    {"bozo gen 1 x1000, far box", "bozo noise_generator 1 frequency 1000" MAP01, bozo1k1, BOXFAR, 0, NULL},
    {"spotted", "spotted" MAP01, spotted, BOX0, 0, NULL},
    {"bumps gen 3", "bumps noise_generator 3" MAP01, bumps3, BOX0, 0, NULL},
    {"dents gen 1", "dents noise_generator 1" MAP01, dents1, BOX0, 0, NULL},
    {"dents gen 3", "dents noise_generator 3" MAP01, dents3, BOX0, 0, NULL},
    {"granite gen 1", "granite noise_generator 1" MAP01, granite1, BOX0, 0, NULL},
    {"granite gen 2", "granite noise_generator 2" MAP01, granite2, BOX0, 0, NULL},
    {"granite gen 3", "granite noise_generator 3" MAP01, granite3, BOX0, 0, NULL},
    {"granite gen 3 x1000", "granite noise_generator 3 frequency 1000" MAP01, granite3k, BOX0, 0, NULL},
    {"granite turbulence 0.2", "granite turbulence 0.2" MAP01, granite_turb, BOX0, 0, NULL},
    {"wrinkles gen 1", "wrinkles noise_generator 1" MAP01, wrinkles1, BOX0, 0, NULL},
    {"wrinkles gen 2", "wrinkles noise_generator 2" MAP01, wrinkles2, BOX0, 0, NULL},
    {"wrinkles gen 3", "wrinkles noise_generator 3" MAP01, wrinkles3, BOX0, 0, NULL},
    {"wrinkles gen 2 x1000", "wrinkles frequency 1000" MAP01, wrinkles2k, BOX0, 0, NULL},
    {"marble", "marble" MAP01, marble, BOX0, 0, NULL},
    {"marble turbulence 0.8 gen 1", "marble turbulence 0.8 noise_generator 1" MAP01, marble_t1, BOX0, 0, NULL},
    {"marble turbulence 0.8 gen 2", "marble turbulence 0.8" MAP01, marble_t2, BOX0, 0, NULL},
    {"marble turbulence 0.8 gen 3", "marble turbulence 0.8 noise_generator 3" MAP01, marble_t3, BOX0, 0, NULL},
    {"marble octaves 8 lambda 1.7 omega 0.6", "marble turbulence 1.3 octaves 8 lambda 1.7 omega 0.6" MAP01,
     marble_oct, BOX0, 0, NULL},
    {"marble ramp, turbulence, octaves 7 x1000",
     "marble ramp_wave turbulence 0.9 octaves 7 omega 0.55 lambda 2.1 frequency 1000" MAP01, marble_rampk, BOX0, 0,
     NULL},
    {"wood", "wood" MAP01, wood, BOX0, 0, NULL},
    {"wood turbulence <0.1,0.2,0>", "wood turbulence <0.1,0.2,0>" MAP01, wood_t, BOX0, 0, NULL},
    {"wood ramp turbulence x1000", "wood ramp_wave turbulence <0.2,0.1,0> frequency 1000" MAP01, wood_tk, BOX0, 0,
     NULL},
    {"agate gen 1", "agate noise_generator 1" MAP01, agate1, BOX0, 0, NULL},
    {"agate gen 3", "agate noise_generator 3" MAP01, agate3, BOX0, 0, NULL},
    {"agate agate_turb 0.6", "agate agate_turb 0.6" MAP01, agate_at, BOX0, 0, NULL},
    {"agate turbulence 0.3 agate_turb 1.4 octaves 4", "agate turbulence 0.3 agate_turb 1.4 octaves 4" MAP01,
     agate_turb, BOX0, 0, NULL},
    {"bozo turbulence 0.5 gen 1", "bozo noise_generator 1 turbulence 0.5" MAP01, bozo_t1, BOX0, 0, NULL},
    {"bozo turbulence 0.5 gen 3", "bozo noise_generator 3 turbulence 0.5" MAP01, bozo_t3, BOX0, 0, NULL},
    {"bozo turbulence <0.3,0.6,0.9> octaves 3 omega 0.7 lambda 2.5",
     "bozo turbulence <0.3,0.6,0.9> octaves 3 omega 0.7 lambda 2.5" MAP01, bozo_tv, BOX0, 0, NULL},
    {"bozo gen 3 turbulence 0.7 x1000", "bozo noise_generator 3 turbulence 0.7 frequency 1000" MAP01, bozo_tk, BOX0,
     0, NULL},
    {"bozo turbulence 0.5 scale 0.25", "bozo noise_generator 3 turbulence 0.5" MAP01 " scale 0.25", bozo_t3, BOX0,
     0.25, NULL},
    {"bozo frequency 3 phase 0.3", "bozo frequency 3 phase 0.3" MAP01, bozo_fp, BOX0, 0, NULL},
    {"bozo frequency -2", "bozo frequency -2" MAP01, bozo_fneg, BOX0, 0, NULL},
    {"bozo sine_wave frequency 2", "bozo sine_wave frequency 2" MAP01, bozo_sine, BOX0, 0, NULL},
    {"bozo triangle_wave", "bozo triangle_wave" MAP01, bozo_tri, BOX0, 0, NULL},
    {"bozo scallop_wave", "bozo scallop_wave" MAP01, bozo_scallop, BOX0, 0, NULL},
    {"bozo cubic_wave", "bozo cubic_wave" MAP01, bozo_cubic, BOX0, 0, NULL},
    {"bozo poly_wave 2.5", "bozo poly_wave 2.5" MAP01, bozo_poly, BOX0, 0, NULL},
    {"marble ramp_wave", "marble ramp_wave" MAP01, marble_ramp, BOX0, 0, NULL},
    {"leopard", "leopard" MAP01, leopard, 'z', 0, 0, 0.37, 20, 20, 0, NULL},
    {"gradient <1,2,0.5>", "gradient <1,2,0.5>" MAP01, gradient, BOX0, 0, NULL},
    {"gradient y", "gradient y" MAP01, gradient_y, BOX0, 0, NULL},
    {"onion", "onion" MAP01, onion, BOX0, 0, NULL},
    {"radial", "radial" MAP01, radial, BOX0, 0, NULL},
    {"spherical", "spherical" MAP01, spherical, BOX0, 0, NULL},
    {"spherical x1000", "spherical frequency 1000" MAP01, spherical_k, BOX0, 0, NULL},
    {"cylindrical", "cylindrical" MAP01, cylindrical, BOX0, 0, NULL},
    {"boxed", "boxed" MAP01, boxed, BOX0, 0, NULL},
    {"planar", "planar" MAP01, planar, BOX0, 0, NULL},
    {"ripples", "ripples" MAP01, ripples, BOX0, 0, NULL},
    {"ripples frequency 3 phase 0.25", "ripples frequency 3 phase 0.25" MAP01, ripples_fp, BOX0, 0, NULL},
    {"ripples, number_of_waves 3", "ripples" MAP01, ripples_n3, BOX0, 0, "number_of_waves 3"},
    {"waves", "waves" MAP01, waves, BOX0, 0, NULL},
    {"waves frequency 2 phase 0.1", "waves frequency 2 phase 0.1" MAP01, waves_fp, BOX0, 0, NULL},
    {"crackle", "crackle" MAP01, crackle, BOX0, 0, NULL},
    {"crackle, negative box", "crackle" MAP01, crackle, BOXNEG, 0, NULL},
    {"crackle form <-0.5,0.8,0.3>", "crackle form <-0.5,0.8,0.3>" MAP01, crackle_form, BOX0, 0, NULL},
    {"crackle metric 1 offset 0.3", "crackle metric 1 offset 0.3" MAP01, crackle_m1, BOX0, 0, NULL},
    {"crackle metric 3 form <0,1,0>", "crackle metric 3 form <0,1,0>" MAP01, crackle_m3, BOX0, 0, NULL},
    {"crackle offset 0.5", "crackle offset 0.5" MAP01, crackle_off, BOX0, 0, NULL},
    {"crackle solid gen 3", "crackle solid noise_generator 3" MAP01, crackle_solid, BOX0, 0, NULL},
    {"crackle turbulence 0.3", "crackle turbulence 0.3" MAP01, crackle_turb, BOX0, 0, NULL},
    {"crackle metric 3 x1000", "crackle metric 3 frequency 1000" MAP01, crackle_k, BOX0, 0, NULL},
    {"cells", "cells" MAP01, cells, BOXNEG, 0, NULL},
    {"quilted", "quilted" MAP01, quilted, BOX0, 0, NULL},
    {"quilted control0 0.2 control1 0.9", "quilted control0 0.2 control1 0.9" MAP01, quilted_c, BOX0, 0, NULL},
    {"spiral1 5", "spiral1 5" MAP01, spiral1, BOX0, 0, NULL},
    {"spiral2 3", "spiral2 3" MAP01, spiral2, BOXNEG, 0, NULL},
    {"spiral1 5 turbulence 0.4 octaves 3", "spiral1 5 turbulence 0.4 octaves 3" MAP01, spiral1_t, BOX0, 0, NULL},
    {"spiral2 2 turbulence 0.3", "spiral2 2 turbulence 0.3" MAP01, spiral2_t, BOX0, 0, NULL},
    {"spiral1 -4 ramp_wave x1000", "spiral1 -4 ramp_wave frequency 1000" MAP01, spiral1_k, BOX0, 0, NULL},
    {"tiling 1 (y plane)", "tiling 1" MAP01, tiling1, 'y', 0.3, -0.2, 0.37, 6, 6, 0, NULL},
    {"tiling 2 (y plane)", "tiling 2" MAP01, tiling2, 'y', 0.3, -0.2, 0.37, 6, 6, 0, NULL},
    {"tiling 3 (y plane)", "tiling 3" MAP01, tiling3, 'y', 0.3, -0.2, 0.37, 6, 6, 0, NULL},
    {"tiling 4 (y plane)", "tiling 4" MAP01, tiling4, 'y', 0.3, -0.2, 0.37, 6, 6, 0, NULL},
    {"tiling 5 (y plane)", "tiling 5" MAP01, tiling5, 'y', 0.3, -0.2, 0.37, 6, 6, 0, NULL},
    {"tiling 6 (y plane)", "tiling 6" MAP01, tiling6, 'y', 0.3, -0.2, 0.37, 10, 10, 0, NULL},
    {"tiling 5 x1000 (y plane, far box)", "tiling 5 frequency 1000" MAP01, tiling5_k, 'y', -1000.3, 777.7, 0.37, 6, 6, 0, NULL},
    {"tiling 6 x1000 (y plane)", "tiling 6 frequency 1000" MAP01, tiling6_k, 'y', -3.1, 2.2, 0.37, 10, 10, 0, NULL},
    {"checker", "checker color rgb 0.5 color rgb 1", checker, BOX0, 0, NULL},
    {"hexagon (y plane)", "hexagon color rgb 0 color rgb 0.5 color rgb 1", hexagon, BOXY, 0, NULL},
    {"hexagon (y plane, z < 0)", "hexagon color rgb 0 color rgb 0.5 color rgb 1", hexagon, 'y', 1.3, -3.7, 0.37, 4,
     4, 0, NULL},
    {"brick", "brick color rgb 0.5 color rgb 1", brick, 'z', 0, 0, 0.37, 20, 20, 0, NULL},
    {"brick size <2,1,1.5> mortar 0.2", "brick color rgb 0.5 color rgb 1 brick_size <2,1,1.5> mortar 0.2", brick_s,
     'z', 0, 0, 0.37, 6, 6, 0, NULL},
    {"brick size <2,1,1.5> mortar 0.2 (y plane)", "brick color rgb 0.5 color rgb 1 brick_size <2,1,1.5> mortar 0.2",
     brick_s, 'y', 0, 0, 0.37, 6, 6, 0, NULL},
    {"colour map: 4 entries in [0.25,0.7], one repeated position",
     "bozo color_map { [0.25 rgb <0.9,0.1,0.3>] [0.4 rgb <0.2,0.7,0.05>] [0.4 rgb <1,1,0>] [0.7 rgb <0.1,0.35,0.8>] }",
     bozo_map4, BOX0, 0, NULL},
    {"colour map: filter and transmit",
     "bozo color_map { [0.2 rgbft <1,0.5,0,0.6,0.1>] [0.5 rgbft <0.2,0.9,0.4,0.3,0.3>] [0.8 rgbft <0,0.3,1,0,0.7>] }",
     bozo_map_ft, BOX0, 0, NULL},
    {"colour map: one entry", "gradient x color_map { [0.5 rgb <0.3,0.6,0.9>] }", gradient_map1, BOX0, 0, NULL},
    {"colour map: 9 entries",
     "granite noise_generator 3 color_map { [0 rgb 0] [0.1 rgb x] [0.2 rgb y] [0.3 rgb z] [0.45 rgb <1,1,0>] "
     "[0.55 rgb <0,1,1>] [0.7 rgb <1,0,1>] [0.85 rgb 0.3] [1 rgb 1] }",
     granite_many, BOX0, 0, NULL},
    {"mandel 30", "mandel 30" MAP01, mandel, BOXMANDEL, 0, NULL},
    {"mandel exponent 3, interior 1", "mandel 20 exponent 3 interior 1, 1" MAP01, mandel_e3, BOXMANDEL, 0, NULL},
    {"mandel exponent 4, interior 4", "mandel 20 exponent 4 interior 4, 1" MAP01, mandel_e4, BOXMANDEL, 0, NULL},
    {"mandel exponent 5, interior 2", "mandel 20 exponent 5 interior 2, 1" MAP01, mandel_e5, BOXMANDEL, 0, NULL},
    {"mandel exponent 8, exterior 6, interior 3", "mandel 15 exponent 8 exterior 6, 0.3 interior 3, 1" MAP01,
     mandel_e8, BOXMANDEL, 0, NULL},
    {"mandel interior 5, exterior 6", "mandel 10 interior 5, 2 exterior 6, .05" MAP01, mandel_in5_ex6, BOXMANDEL, 0, NULL},
    {"mandel interior 1, exterior 5", "mandel 50 interior 1, .5 exterior 5, .01" MAP01, mandel_in1_ex5, BOXMANDEL, 0, NULL},
    {"mandel exterior 0, interior 6", "mandel 25 exterior 0, .4 interior 6, 3" MAP01, mandel_ex0_in6, BOXMANDEL, 0, NULL},
    {"mandel exterior 2, interior 2", "mandel 25 exterior 2, .3 interior 2, .7" MAP01, mandel_ex2_in2, BOXMANDEL, 0, NULL},
    {"mandel exterior 3, interior 3", "mandel 25 exterior 3, .3 interior 3, .7" MAP01, mandel_ex3_in3, BOXMANDEL, 0, NULL},
    {"mandel exterior 4, interior 4", "mandel 25 exterior 4, .1 interior 4, .9" MAP01, mandel_ex4_in4, BOXMANDEL, 0, NULL},
    {"mandel exterior 7", "mandel 40 exterior 7, 4.5" MAP01, mandel_ex7, BOXMANDEL, 0, NULL},
    {"mandel exterior 8", "mandel 40 exterior 8, 4.5" MAP01, mandel_ex8, BOXMANDEL, 0, NULL},
    {"julia <.3,.44>, interior 1", "julia <.3,.44>, 30 interior 1, 1" MAP01, julia, BOXJULIA, 0, NULL},
    {"julia exponent 3", "julia <-.5,.5> 20 exponent 3" MAP01, julia_e3, BOXJULIA, 0, NULL},
    {"magnet 1 mandel", "magnet 1 mandel 50 interior 1, 200 exterior 5, 1" MAP01, magnet1m, BOXMAGNET, 0, NULL},
    {"magnet 2 mandel", "magnet 2 mandel 30 interior 1, 1" MAP01, magnet2m, BOXMAGNET, 0, NULL},
    {"magnet 1 julia", "magnet 1 julia <1.2,.4>, 30 interior 1, 1" MAP01, magnet1j, BOXMAGNET, 0, NULL},
    {"magnet 2 julia, exterior 2", "magnet 2 julia <.8,-.6> 30 exterior 2, .2" MAP01, magnet2j, BOXMAGNET, 0, NULL},
    {"default map: mandel", "mandel 30", mandel_default, BOXMANDEL, 0, NULL},
    {"default map: magnet", "magnet 1 mandel 30", magnet_default, BOXMAGNET, 0, NULL},
    {"default map: julia", "julia <.3,.44>, 30", julia_default, BOXJULIA, 0, NULL},
    {"default map: marble", "marble", marble_default, BOX0, 0, NULL},
    {"default map: bozo frequency 2", "bozo frequency 2", bozo_default, BOX0, 0, NULL},
    {"default map: spotted", "spotted", spotted_default, BOX0, 0, NULL},
    {"default map: wood ramp_wave", "wood ramp_wave", wood_default, BOX0, 0, NULL},
    {"default map: agate", "agate", agate_default, BOX0, 0, NULL},
    {"default map: radial (y plane)", "radial", radial_default, BOXY, 0, NULL},
    {"default colours: checker", "checker", checker_default, BOX0, 0, NULL},
    {"default colours: hexagon", "hexagon", hexagon_default, BOXY, 0, NULL},
    {"default colours: brick", "brick", brick_default, 'z', 0, 0, 0.37, 20, 20, 0, NULL},
};

/* Writes the selected cases as the frames of one POV-Ray animation (frame k is case
   sel[k-1]; one povray run costs far less than one per case) and renders it. Returns
   system()'s status: 0 on success. */
static int render_all(const size_t *sel, size_t n)
{
    char pov[600], cmd[1400], args[200];
    size_t k;
    int rc;
    FILE *f;
    snprintf(pov, sizeof pov, "%s/scene.pov", tmpdir);
    f = fopen(pov, "w");
    if (!CHECK(f != NULL)) return -1;
    fprintf(f, "#version 3.7;\nglobal_settings { assumed_gamma 1 }\nbackground { rgb <%g, %g, %g> }\n"
               "#switch (frame_number)\n", bg[0], bg[1], bg[2]);
    for (k = 0; k < n; k++) {
        const pcase *c = &cases[sel[k]];
        fprintf(f, "#case (%d)\n", (int)k + 1);
        if (c->globals) fprintf(f, "global_settings { %s }\n", c->globals);
        if (c->plane == 'z')
            fprintf(f, "camera { orthographic location <%.17g, %.17g, %.17g> direction z right x*%.17g up y*%.17g }\n"
                       "plane { z, %.17g ",
                    c->cx, c->cy, c->c0 - 10, c->w, c->h, c->c0);
        else
            fprintf(f, "camera { orthographic location <%.17g, %.17g, %.17g> direction -y right x*%.17g up z*%.17g }\n"
                       "plane { y, %.17g ",
                    c->cx, c->c0 + 10, c->cy, c->w, c->h, c->c0);
        fprintf(f, "pigment { %s } finish { ambient 1 diffuse 0 } }\n#break\n", c->pigment);
    }
    fprintf(f, "#end\n");
    fclose(f);
    snprintf(args, sizeof args, "+Iscene.pov +Oscene.exr +FE +W%d +H%d -A +WT1 +KFI1 +KFF%d", N, N, (int)n);
    rc = povray_run(tmpdir, args);
    if (rc != 0) {
        printf("FAIL: povray failed (status %d); its log is below\n", rc);
        snprintf(cmd, sizeof cmd, "cat '%s/povray.log'", tmpdir);
        if (system(cmd) != 0) printf("(no log)\n");
        CHECK_INT(rc, 0);
    }
    remove(pov);
    snprintf(pov, sizeof pov, "%s/povray.log", tmpdir);
    remove(pov);
    return rc;
}

/* Frame k (1-based) of n: POV-Ray pads the frame number to the digits of n. */
static float *frame(int k, int n)
{
    char exr[600], num[16];
    float *img = NULL;
    int iw = 0, ih = 0, digits = 1, m;
    rt_image_error err;
    for (m = n; m >= 10; m /= 10) digits++;
    snprintf(num, sizeof num, "%0*d", digits < 9 ? digits : 9, k % 1000000000);
    snprintf(exr, sizeof exr, "%s/scene%s.exr", tmpdir, num);
    if (!CHECK_INT(rt_image_read_exr(exr, &img, &iw, &ih, &err), RT_IMAGE_OK)) {
        printf("  %s\n", err.message);
        img = NULL;
    } else if (!CHECK(iw == N && ih == N)) {
        rt_image_free(img);
        img = NULL;
    }
    remove(exr);
    return img;
}

/* The colours of the case's pattern at the pixel centres. */
static void evaluate(const pcase *c, float *out)
{
    pov_pattern pat;
    pov_color_map map;
    int i, j, k;
    static const float grey[2][6] = {{0, 0, 0, 0, 0, 0}, {1, 1, 1, 1, 0, 0}};
    set_map(&map, 2, grey);
    c->setup(&pat, &map);
    for (j = 0; j < N; j++)
        for (i = 0; i < N; i++) {
            double a = c->cx + c->w * ((i + 0.5) / N - 0.5), b = c->cy + c->h * (0.5 - (j + 0.5) / N);
            pov_vec3 p;
            float col[5];
            p.x = a;
            if (c->plane == 'z') {
                p.y = b;
                p.z = c->c0;
            } else {
                p.y = c->c0;
                p.z = b;
            }
            if (c->scale != 0) p = pp_scale(p, 1.0 / c->scale);
            pov_color_map_value(&map, pov_pattern_value(tables, &pat, p), col);
            /* POV-Ray's blend of the surface with what lies behind it: the surface colour
               scaled by 1 - filter - transmit, plus the background through the filter
               (coloured) and the transmit (unchanged) */
            for (k = 0; k < 3; k++)
                out[3 * (j * N + i) + k] = (1 - col[3] - col[4]) * col[k] + (col[3] * col[k] + col[4]) * bg[k];
        }
}

int main(void)
{
    size_t ci, n = 0, sel[sizeof cases / sizeof cases[0]];
    float mine[3 * N * N];
    long total_exact = 0, total = 0;
    const char *only = getenv("TEST_PATTERN_ONLY");  /* a substring of the case names, to debug */

    if (!povray_needed()) return check_summary("pattern");
    tables = (pov_pattern_tables *)malloc(sizeof *tables);
    if (!CHECK(tables != NULL)) return check_summary("pattern");
    pov_pattern_tables_init(tables);
    check_tables();

    snprintf(tmpdir, sizeof tmpdir, "%s/rt_test_pattern_XXXXXX",
             getenv("TMPDIR") && getenv("TMPDIR")[0] ? getenv("TMPDIR") : "/tmp");
    if (!CHECK(mkdtemp(tmpdir) != NULL)) return check_summary("pattern");

    for (ci = 0; ci < sizeof cases / sizeof cases[0]; ci++) {
        if (!only || strstr(cases[ci].name, only)) sel[n++] = ci;
    }
    if (n > 0 && render_all(sel, n) != 0) n = 0;
    printf("%-62s %6s %6s %9s\n", "case (64x64 pixels)", "exact", "steps", "max |d|");
    for (ci = 0; ci < n; ci++) {
        const pcase *c = &cases[sel[ci]];
        float *img = frame((int)ci + 1, (int)n);
        long exact = 0, worst = 0;
        double max_abs = 0;
        int px, k, wi = -1;
        if (!img) continue;
        evaluate(c, mine);
        for (px = 0; px < N * N; px++) {
            long s = 0;
            for (k = 0; k < 3; k++) {
                long d = vm_half_steps(img[3 * px + k], mine[3 * px + k]);
                double ad = fabs((double)img[3 * px + k] - mine[3 * px + k]);
                if (d > s) s = d;
                if (ad > max_abs) max_abs = ad;
            }
            exact += s == 0;
            if (s > worst) {
                worst = s;
                wi = px;
            }
        }
        printf("%-62s %6ld %6ld %9.2e\n", c->name, exact, worst, max_abs);
        if (!CHECK_INT(worst, 0))
            printf("  worst pixel (%d,%d): povray %.6f %.6f %.6f, here %.6f %.6f %.6f\n", wi % N, wi / N,
                   img[3 * wi], img[3 * wi + 1], img[3 * wi + 2], mine[3 * wi], mine[3 * wi + 1], mine[3 * wi + 2]);
        total_exact += exact;
        total += N * N;
        rt_image_free(img);
    }
    printf("all cases: %ld of %ld pixels equal in half float\n", total_exact, total);
    CHECK(rmdir(tmpdir) == 0);
    free(tables);
    return check_summary("pattern");
}
