/* noise.h - POV-Ray 3.7's solid noise, vector noise and turbulence.

   WHAT IT COMPUTES
   The three scalar noise functions behind POV-Ray's `noise_generator 1|2|3`, its vector
   noise (DNoise) and its turbulence, value for value as POV-Ray 3.7.0.10 computes them
   (checked pixel by pixel against POV-Ray renders by tests/test_pattern.c):

     generator 1  lattice noise: each lattice point carries a constant and a linear
                  gradient taken from a 267-entry random table, blended with the cubic
                  f^2(3-2f); the result + 0.5, clamped to [0,1] (flat spots where it clips)
     generator 2  the same lattice, mapped from its measured range [-1.05242, 0.988997]
                  onto [0,1] ("range corrected"); POV-Ray's default from #version 3.5 on
     generator 3  Perlin gradient noise on a 2048-periodic lattice (shifted by the fraction
                  of POV-Ray's 10000000.023157213 rollover offset), mapped by
                  0.5 (1.59 t + 0.985) and clamped

   DNoise (the vector noise) uses the generator 1/2 lattice whatever the generator.
   Turbulence sums octaves at lambda^k P weighted omega^k; omega and lambda are 32-bit
   floats in POV-Ray, and so here.

   TABLES
   All tables are built by pov_noise_init() into a caller-owned pov_noise from the
   procedures that generate them: a 32-bit linear congruential generator (multiplier
   1812433253, increment 12345, output bits 16..30) shuffles the 4096-entry hash
   permutation (seed 0) and draws generator 3's gradients and permutation (seed 1); the
   random table is the CRC-16 of the big-endian bytes of (k 0.12345) three times, scaled
   to [-1,1] and rounded to 6 significant digits as POV-Ray prints it. No global state:
   one initialised pov_noise may be shared read-only by any number of threads.

   Points are in the pattern's space (after the inverse of its transform). Coordinates
   beyond +-2^31 are outside what POV-Ray itself defines (its int conversions overflow);
   here they are clamped to the int range, so the result is defined but arbitrary. */
#ifndef POV_NOISE_H
#define POV_NOISE_H

#ifdef __cplusplus
extern "C" {
#endif

typedef struct pov_vec3 { double x, y, z; } pov_vec3;

typedef struct pov_noise {
    unsigned short hash[8192];  /* 4096-entry permutation, stored twice */
    double rnd[267];            /* constant and gradient per lattice point (generators 1, 2) */
    double grad[4098][3];       /* generator 3: unit gradients, 2048 and 2050 repeated */
    int perm[4098];             /* generator 3: the (not quite) permutation, likewise */
} pov_noise;

void pov_noise_init(pov_noise *t);

/* The generator 1/2 lattice sum before any offset or clamp, roughly in [-1.05, 0.99]. */
double pov_noise_lattice(const pov_noise *t, pov_vec3 p);

/* Noise in [0,1] of generator 1, 2 or 3 (anything else is taken as 2, POV-Ray's default). */
double pov_noise_value(const pov_noise *t, pov_vec3 p, int generator);

/* Vector noise, each component roughly in [-1,1]; its x is pov_noise_lattice(p). */
pov_vec3 pov_dnoise(const pov_noise *t, pov_vec3 p);

typedef struct pov_turbulence {
    pov_vec3 amount;  /* `turbulence <x,y,z>` (a float f means <f,f,f>) */
    int octaves;      /* 1..10 (values outside are clamped as POV-Ray does), default 6 */
    float omega;      /* default 0.5 */
    float lambda;     /* default 2 */
} pov_turbulence;

/* amount 0, octaves 6, omega 0.5, lambda 2 */
pov_turbulence pov_turbulence_default(void);

/* Scalar turbulence (marble, agate, spirals): for generator 1 the plain sum of octaves
   omega^k N(lambda^k P); for 2 and 3 the octaves are 2N - 0.5, the first clamped to [0,1]. */
double pov_turbulence_value(const pov_noise *t, pov_vec3 p, const pov_turbulence *turb, int generator);

/* Vector turbulence: the sum of omega^k DNoise(lambda^k P), unclamped. */
pov_vec3 pov_dturbulence(const pov_noise *t, pov_vec3 p, const pov_turbulence *turb);

/* The turbulence warp: p + DTurbulence(p) * amount, component by component. */
pov_vec3 pov_turbulence_warp(const pov_noise *t, pov_vec3 p, const pov_turbulence *turb);

#ifdef __cplusplus
}
#endif

#endif
