/* pattern.h - POV-Ray 3.7's pigment patterns and colour maps.

   WHAT IT COMPUTES
   pov_pattern_value(): the value POV-Ray 3.7.0.10 gives a pattern at a point, the number
   its colour_map is looked up with, after everything POV-Ray does to it:
     1. the turbulence warp (`turbulence`, `octaves`, `omega`, `lambda` on the pattern):
        p + DTurbulence(p) * amount; marble and wood are not warped, they use the
        turbulence themselves; agate is warped *and* uses it;
     2. the raw pattern (below);
     3. frequency and phase: fmod(v frequency + phase, 1.00001) (POV-Ray's modulus is
        1.00001, not 1) unless frequency is 0, then negatives wrapped into [0,1);
     4. the wave form: ramp_wave (the default), triangle_wave (marble's and wood's
        default), sine_wave, scallop_wave, cubic_wave, poly_wave exponent.
   Frequency, phase, the poly exponent, omega, lambda, agate_turb and mortar are 32-bit
   floats in POV-Ray and so here; everything else is double.

   Patterns: gradient, bozo (= spotted), bumps, dents, granite, wrinkles, marble, wood,
   agate, leopard, onion, spherical, cylindrical, boxed, planar, radial, ripples, waves,
   crackle (metric, offset, form, solid), cells, quilted, the fractals mandel, julia and
   magnet (1 or 2, mandel or julia form) on x and y, and the integer
   patterns checker, hexagon, brick (value = index into their colour list: 0, 1 or 2).
   The fractals iterate z -> z^e + c (magnet: POV-Ray's two rational maps, squared) until
   |z|^2 > 4 (magnet: > 10000, or z within 0.01 of 1) and then give the exterior value of
   the step it left at (0-based) and its z; points that never leave give the interior
   value, of the last z and the least |z|^2 seen:
     exterior type 0 f, 1 step/iterations, 2 re f, 3 im f, 4 re^2 f, 5 im^2 f, 6 |z| f,
                   7 (step mod floor f)/f, 8 (step mod floor(1+f))/f;
     interior type 0 f, 1 sqrt(least |z|^2) f, 2 re f, 3 im f, 4 re^2 f, 5 im^2 f,
                   6 re^2 + im^2 f (as POV-Ray's source has it).
   The noise patterns use pattern->noise_generator (1, 2 or 3); POV-Ray's default when a
   scene sets none is 2 (1 before #version 3.5), which the caller resolves.
   spiral1 k and spiral2 k (triangle wave by default) wind around the z axis: with
   r = |(x, y)| and the angle a from the -y axis (0 at r = 0), u = z + r + k a / 2 pi
   (+ the x turbulence times Turbulence(p) when the pattern has a turbulence); spiral1 is
   u, spiral2 T(r) + T(u), T the triangle wave. tiling 1..6 (square, hexagon, triangle,
   lozenge, rhombus, rectangle) on the x-z plane: each folds the point into one tile of the
   tiling and gives 1 at the edges falling to 0 at the centre, offset by the tile's kind
   (triangle: 0 or 1/2; rhombus: 0, 1/3, 2/3; rectangle: 0 or 1/2); 7..27 are not here.
   slope { D [, lo, hi] [altitude A [, alo, ahi]] } (and the old `slope D`): with the
   surface normal N (world space: the pattern's transform does not turn it, as POV-Ray's
   renders show) s = (0.5 + asin(N.D/|D|) / pi - lo) / (hi - lo), and with an altitude
   a = (p.A/|A| - alo) / (ahi - alo) at the pattern-space point p, the mean of s and a
   weighted by |D| and |A|; then frequency and wave as any pattern (so values past 1 or
   below 0 wrap).
   object { OBJECT A, B }: 1 inside the object, 0 outside (the caller's function: an inside
   test), an index into its list of two as checker's; without colours checker's blue and green.
   pigment_pattern: the function's value (the pigment's colour as grey, 0.297 r + 0.589 g
   + 0.114 b, rounded to float), not wrapped.
   Normals (`normal { bumps }` and the others) are not computed here.

   pov_color_map_value(): a colour_map lookup with POV-Ray's rules: entry positions are
   floats; the colour is interpolated linearly between the two entries around the value
   (all five channels, filter and transmit included), with POV-Ray's roundings (channel
   differences in float, scaled in double); a value at or beyond the last entry takes the
   last colour, one below the first takes the first, and at two entries with the same
   position the lower one applies up to and at it, the upper one above. Entries out of
   order are kept where they are, as POV-Ray keeps them: a value at or beyond the last
   entry's position takes the last colour; below it, the search walks from the first entry
   to the first one whose position is at or above the value, and interpolates between it
   and the entry before it (the one just passed, whatever its position), so an entry lower
   than one before it only shows where the walk reaches it.
   pov_color_map_default(): the colours POV-Ray uses when a pigment pattern has no
   colour_map: black to white, except bozo (white, green, blue, red bands), marble (pink to
   red, then black), wood (two browns), agate (white to brown), radial (cyan, yellow,
   magenta), and the lists of checker (blue, green), hexagon (blue, green, red) and brick
   (grey mortar, red brick); mandel black below 0.001, then cyan, yellow (0.012),
   magenta (0.015), cyan (0.1) (julia and magnet black to white). Spotted shares bozo's value but not its
   default map.

   The point given is in the pattern's own space: the caller applies the inverse of the
   pattern's transform first (POV-Ray puts the transform before the turbulence, so
   turbulence scales with the pattern). Tables live in a caller-owned pov_pattern_tables,
   built once by pov_pattern_tables_init() and then shared read-only by any number of
   threads; there is no global state. */
#ifndef POV_PATTERN_H
#define POV_PATTERN_H

#include "noise.h"

#ifdef __cplusplus
extern "C" {
#endif

typedef enum pov_pattern_kind {
    POV_PAT_GRADIENT, POV_PAT_BOZO, POV_PAT_SPOTTED, POV_PAT_BUMPS, POV_PAT_DENTS,
    POV_PAT_GRANITE, POV_PAT_WRINKLES, POV_PAT_MARBLE, POV_PAT_WOOD, POV_PAT_AGATE,
    POV_PAT_LEOPARD, POV_PAT_ONION, POV_PAT_SPHERICAL, POV_PAT_CYLINDRICAL, POV_PAT_BOXED,
    POV_PAT_PLANAR, POV_PAT_RADIAL, POV_PAT_RIPPLES, POV_PAT_WAVES, POV_PAT_CRACKLE,
    POV_PAT_CELLS, POV_PAT_QUILTED,
    POV_PAT_CHECKER, POV_PAT_HEXAGON, POV_PAT_BRICK,
    POV_PAT_MANDEL, POV_PAT_JULIA, POV_PAT_MAGNET, /* the fractals (below) */
    POV_PAT_FUNCTION,              /* the value of a caller's function (pov_pattern.function) */
    POV_PAT_SPIRAL1, POV_PAT_SPIRAL2, POV_PAT_TILING,   /* (below) */
    POV_PAT_PIGMENT,               /* pigment_pattern: the caller's function is the pigment's grey */
    POV_PAT_SLOPE,                 /* slope: from the surface normal (pov_pattern_value_at) */
    POV_PAT_DENSITY,               /* density_file: the caller's function (as pigment_pattern) */
    POV_PAT_IMAGE,                 /* image_pattern: the caller's function (as pigment_pattern) */
    POV_PAT_OBJECT                 /* object: the caller's function, 1 inside the object, 0 outside */
} pov_pattern_kind;

typedef enum pov_wave {
    POV_WAVE_RAMP, POV_WAVE_TRIANGLE, POV_WAVE_SINE, POV_WAVE_SCALLOP, POV_WAVE_CUBIC,
    POV_WAVE_POLY
} pov_wave;

typedef struct pov_pattern {
    pov_pattern_kind kind;
    int noise_generator;         /* 1, 2 or 3 */
    pov_wave wave;
    float frequency, phase;      /* frequency 0: no fmod (the integer patterns' default) */
    float exponent;              /* poly_wave, default 1 */
    int turbulent;               /* the pattern has a `turbulence` (agate always has one) */
    int turb_warped;             /* the point given has had the turbulence warp already (the
                                    samples of a normal): only the patterns' own use of the
                                    turbulence (marble, wood, agate, the spirals) is left */
    pov_turbulence turb;
    pov_vec3 gradient;           /* gradient: the direction, normalised by pov_pattern_init */
    float agate_turb;            /* default 1 */
    double metric, offset;       /* crackle: default 2, 0 */
    pov_vec3 form;               /* crackle: default <-1, 1, 0> */
    int solid;                   /* crackle */
    float control0, control1;    /* quilted: default 1, 1 */
    pov_vec3 brick_size;         /* default <8, 3, 4.5> */
    double mortar;               /* default 0.5 (used as float(mortar - 2e-10), as POV-Ray) */
    int number_of_waves;         /* ripples, waves: global_settings number_of_waves, default 10 */
    int iterations;              /* the fractals: the iteration count (at least 1) */
    int fractal_exponent;        /* mandel, julia: 2..33, default 2 */
    double julia[2];             /* julia, magnet's julia form: the constant c */
    int magnet_type;             /* magnet: 1 or 2 */
    int magnet_julia;            /* magnet: its julia form (else its mandel form) */
    int exterior_type, interior_type;        /* 0..8 (default 1), 0..6 (default 0) */
    double exterior_factor, interior_factor; /* default 1, 1 */
    int arms;                    /* spiral1, spiral2: the number of arms (a short in POV-Ray) */
    int tiling;                  /* tiling: 1..6 */
    double (*function)(const void *fn, double x, double y, double z);   /* function, pigment_pattern */
    const void *fn;              /* passed to function */
    pov_vec3 slope_dir, alt_dir; /* slope: unit directions (alt_dir zero: no altitude) */
    double slope_lo, slope_hi;   /* default 0, 1 */
    double alt_lo, alt_hi;       /* default 0, 1 */
    double slope_weight;         /* |direction| / (|direction| + |altitude|); 1 without altitude */
} pov_pattern;

/* POV-Ray's defaults for `kind` (generator 2, frequency 1 or 0, its wave form, ...).
   For gradient, set pattern->gradient afterwards and call pov_pattern_normalize(). */
pov_pattern pov_pattern_init(pov_pattern_kind kind);

/* What the parser does after reading a pattern: the gradient direction normalised (a zero
   vector stays zero), octaves clamped to 1..10, number_of_waves at least 1. */
void pov_pattern_normalize(pov_pattern *pattern);

#define POV_WAVES_TABLED 1024
typedef struct pov_pattern_tables {
    pov_noise noise;
    double rands[32768];  /* cell points: the first 32768 MT19937 (seed 5489) outputs / 2^32 */
    /* ripples' and waves' sources i < POV_WAVES_TABLED, made once instead of per point: the
       unit DNoise direction at (i,0,0), scaled by 1/len (the pattern's rounding) and divided
       by len (the normal's), and the frequency factor */
    double wave_mul[POV_WAVES_TABLED][3], wave_div[POV_WAVES_TABLED][3], wave_f[POV_WAVES_TABLED];
} pov_pattern_tables;

/* Source i of ripples and waves: its direction (divided: the normal's rounding, else the
   pattern's) and frequency factor. */
void pov_wave_source(const pov_pattern_tables *t, int i, int divided, pov_vec3 *dir, double *f);

void pov_pattern_tables_init(pov_pattern_tables *t);

/* The value at p (pattern space), in [0,1] for the continuous patterns; 0, 1 or 2 for
   checker, hexagon and brick. */
double pov_pattern_value(const pov_pattern_tables *t, const pov_pattern *pattern, pov_vec3 p);

/* The same with the surface normal at p (unit, world space, facing the ray and perturbed
   by the texture's normal, as POV-Ray's slope sees it); NULL where there is no surface
   (slope's raw value is then 0). Only slope uses it. */
double pov_pattern_value_at(const pov_pattern_tables *t, const pov_pattern *pattern, pov_vec3 p,
                            const pov_vec3 *normal);

#define POV_COLOR_MAP_MAX 256

typedef struct pov_color_map {
    int count;                             /* 1..POV_COLOR_MAP_MAX */
    float pos[POV_COLOR_MAP_MAX];          /* in the order given (not necessarily sorted) */
    float rgbft[POV_COLOR_MAP_MAX][5];     /* red, green, blue, filter, transmit */
} pov_color_map;

/* The colour at value v. */
void pov_color_map_value(const pov_color_map *map, double v, float rgbft[5]);

/* The map POV-Ray uses for `kind` when the pigment gives no colour_map or colour list. */
void pov_color_map_default(pov_pattern_kind kind, pov_color_map *map);

#ifdef __cplusplus
}
#endif

#endif
