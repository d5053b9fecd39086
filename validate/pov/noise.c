/* noise.c - see noise.h. All arithmetic in double, in the order POV-Ray's results need. */
#include "noise.h"

#include <math.h>
#include <stdint.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

/* POV-Ray's 32-bit generator: the state wraps mod 2^32; an output is bits 16..30. */
static int pn_lcg(unsigned long *state)
{
    *state = (*state * 1812433253UL + 12345UL) & 0xFFFFFFFFUL;
    return (int)((*state >> 16) & 0x7FFF);
}

/* CRC-16/ARC (reflected 0xA001, initial 0) of n bytes */
static unsigned pn_crc16(const unsigned char *b, int n)
{
    unsigned crc = 0;
    int i, k;
    for (i = 0; i < n; i++) {
        crc ^= b[i];
        for (k = 0; k < 8; k++) crc = (crc & 1) ? (crc >> 1) ^ 0xA001u : crc >> 1;
    }
    return crc;
}

/* The big-endian bytes of an IEEE double (hosts store doubles and 64-bit integers in the
   same byte order). */
static void pn_double_be(double v, unsigned char out[8])
{
    uint64_t bits;
    int i;
    memcpy(&bits, &v, sizeof bits);
    for (i = 0; i < 8; i++) out[i] = (unsigned char)(bits >> (56 - 8 * i));
}

void pov_noise_init(pov_noise *t)
{
    unsigned long s;
    int i, j, k;

    /* hash permutation: a backward shuffle of 0..4095, seed 0 */
    for (i = 0; i < 4096; i++) t->hash[i] = (unsigned short)i;
    s = 0;
    for (i = 4095; i >= 0; i--) {
        unsigned short tmp;
        j = pn_lcg(&s) % 4096;
        tmp = t->hash[i];
        t->hash[i] = t->hash[j];
        t->hash[j] = tmp;
    }
    for (i = 0; i < 4096; i++) t->hash[4096 + i] = t->hash[i];

    /* random table: POV-Ray keeps these as 6-digit literals, so they are rounded so */
    for (k = 0; k < 267; k++) {
        unsigned char b[24];
        char buf[32];
        double v = k * 0.12345;
        pn_double_be(v, b);
        pn_double_be(v, b + 8);
        pn_double_be(v, b + 16);
        snprintf(buf, sizeof buf, "%.6g", pn_crc16(b, 24) * (2.0 / 65535.0) - 1.0);
        t->rnd[k] = strtod(buf, NULL);
    }

    /* generator 3: gradients drawn in the cube, kept if 1e-5 <= |g|^2 <= 1, normalised */
    s = 1;
    for (i = 0; i < 2048; i++) {
        double g[3], len2;
        do {
            for (k = 0; k < 3; k++) g[k] = (double)((pn_lcg(&s) % 4096) - 2048) / 2048.0;
            len2 = g[0] * g[0] + g[1] * g[1] + g[2] * g[2];
        } while (len2 < 1e-5 || len2 > 1.0);
        len2 = 1.0 / sqrt(len2);
        for (k = 0; k < 3; k++) t->grad[i][k] = g[k] * len2;
    }
    /* its permutation: only the even slots 2048..2 are swapped, and slot 2048 starts at 0,
       so one value goes missing and 0 appears twice, as in POV-Ray */
    for (i = 0; i < 2048; i++) t->perm[i] = i;
    t->perm[2048] = 0;
    for (i = 2048; i > 0; i -= 2) {
        int tmp;
        j = pn_lcg(&s) % 2048;
        tmp = t->perm[i];
        t->perm[i] = t->perm[j];
        t->perm[j] = tmp;
    }
    for (i = 0; i < 2050; i++) {
        t->perm[2048 + i] = t->perm[i];
        for (k = 0; k < 3; k++) t->grad[2048 + i][k] = t->grad[i][k];
    }
}

/* int conversion that stays defined beyond the int range (POV-Ray's own is undefined there) */
static inline int pn_int(double c)
{
    if (!(c > -2147483648.0)) return c != c ? 0 : -2147483647 - 1;
    if (c >= 2147483647.0) return 2147483647;
    return (int)c;
}

/* generators 1/2: cell and fraction per axis. The cell is floor(c), but for a negative c
   within 1e-10 below an integer it is that integer (POV-Ray subtracts 1 - 1e-10, not 1). */
typedef struct pn_axis { int i; double f, g, s; } pn_axis;

static inline pn_axis pn_axis_of(double c)
{
    pn_axis a;
    int t = c >= 0 ? pn_int(c) : pn_int(c - (1.0 - 1e-10));
    a.i = (int)(((unsigned)t + 10000u) & 0xFFFu);
    a.f = c - t;
    a.g = a.f - 1.0;
    a.s = a.f * a.f * (3.0 - 2.0 * a.f);
    return a;
}

/* The eight corners in POV-Ray's order (x fastest), each one's base index into rnd and
   its weight; `comps` sums are formed from base + 4k. The hash lookups shared by corners
   are made once; each corner's sum keeps POV-Ray's operations and their order. */
static inline void pn_lattice(const pov_noise *t, pov_vec3 p, int comps, double out[3])
{
    pn_axis ax = pn_axis_of(p.x), ay = pn_axis_of(p.y), az = pn_axis_of(p.z);
    const double wx[2] = {1.0 - ax.s, ax.s}, wy[2] = {1.0 - ay.s, ay.s}, wz[2] = {1.0 - az.s, az.s};
    const double X[2] = {ax.f, ax.g}, Y[2] = {ay.f, ay.g}, Z[2] = {az.f, az.g};
    int hx[2], m[8], c;
    hx[0] = t->hash[ax.i];
    hx[1] = t->hash[ax.i + 1];
    for (c = 0; c < 4; c++) {
        int h2 = t->hash[hx[c & 1] ^ (ay.i + (c >> 1))];
        m[c] = t->hash[h2 ^ az.i] & 0xFF;
        m[c + 4] = t->hash[h2 ^ (az.i + 1)] & 0xFF;
    }
    if (comps == 1) {
        double s0 = 0;
        for (c = 0; c < 8; c++) {
            int dx = c & 1, dy = (c >> 1) & 1, dz = c >> 2;
            const double *r = t->rnd + m[c];
            s0 += wx[dx] * wy[dy] * wz[dz] * (0.5 * r[0] + r[1] * X[dx] + r[2] * Y[dy] + r[3] * Z[dz]);
        }
        out[0] = s0;
    } else {
        double s0 = 0, s1 = 0, s2 = 0;
        for (c = 0; c < 8; c++) {
            int dx = c & 1, dy = (c >> 1) & 1, dz = c >> 2;
            const double *r = t->rnd + m[c];
            double w = wx[dx] * wy[dy] * wz[dz], x = X[dx], y = Y[dy], z = Z[dz];
            s0 += w * (0.5 * r[0] + r[1] * x + r[2] * y + r[3] * z);
            s1 += w * (0.5 * r[4] + r[5] * x + r[6] * y + r[7] * z);
            s2 += w * (0.5 * r[8] + r[9] * x + r[10] * y + r[11] * z);
        }
        out[0] = s0; out[1] = s1; out[2] = s2;
    }
}

double pov_noise_lattice(const pov_noise *t, pov_vec3 p)
{
    double n[3];
    pn_lattice(t, p, 1, n);
    return n[0];
}

pov_vec3 pov_dnoise(const pov_noise *t, pov_vec3 p)
{
    double n[3];
    pov_vec3 r;
    pn_lattice(t, p, 3, n);
    r.x = n[0];
    r.y = n[1];
    r.z = n[2];
    return r;
}

static double pn_clamp01(double v)
{
    return v < 0 ? 0 : v > 1 ? 1 : v;
}

/* generator 3: the lattice is found after adding the rollover offset, in double, so its
   fraction (0.023157213) shifts the cells and its magnitude rounds the fraction */
typedef struct pn_axis3 { int b0, b1; double r0, r1, s; } pn_axis3;

static pn_axis3 pn_axis3_of(double c)
{
    pn_axis3 a;
    double u = c + 10000000.023157213, fl = floor(u);
    a.b0 = (int)((unsigned)pn_int(fl) & 2047u);
    a.b1 = (a.b0 + 1) & 2047;
    a.r0 = u - fl;
    a.r1 = a.r0 - 1.0;
    a.s = a.r0 * a.r0 * (3.0 - 2.0 * a.r0);
    return a;
}

static double pn_dot3(const double g[3], double x, double y, double z)
{
    return g[0] * x + g[1] * y + g[2] * z;
}

static double pn_perlin(const pov_noise *t, pov_vec3 p)
{
    pn_axis3 ax = pn_axis3_of(p.x), ay = pn_axis3_of(p.y), az = pn_axis3_of(p.z);
    int i = t->perm[ax.b0], j = t->perm[ax.b1];
    int b00 = t->perm[i + ay.b0], b10 = t->perm[j + ay.b0];
    int b01 = t->perm[i + ay.b1], b11 = t->perm[j + ay.b1];
    double u, v, a, b, c, d;
    u = pn_dot3(t->grad[b00 + az.b0], ax.r0, ay.r0, az.r0);
    v = pn_dot3(t->grad[b10 + az.b0], ax.r1, ay.r0, az.r0);
    a = u + ax.s * (v - u);
    u = pn_dot3(t->grad[b01 + az.b0], ax.r0, ay.r1, az.r0);
    v = pn_dot3(t->grad[b11 + az.b0], ax.r1, ay.r1, az.r0);
    b = u + ax.s * (v - u);
    c = a + ay.s * (b - a);
    u = pn_dot3(t->grad[b00 + az.b1], ax.r0, ay.r0, az.r1);
    v = pn_dot3(t->grad[b10 + az.b1], ax.r1, ay.r0, az.r1);
    a = u + ax.s * (v - u);
    u = pn_dot3(t->grad[b01 + az.b1], ax.r0, ay.r1, az.r1);
    v = pn_dot3(t->grad[b11 + az.b1], ax.r1, ay.r1, az.r1);
    b = u + ax.s * (v - u);
    d = a + ay.s * (b - a);
    return c + az.s * (d - c);
}

double pov_noise_value(const pov_noise *t, pov_vec3 p, int generator)
{
    if (generator == 3) return pn_clamp01(0.5 * (1.59 * pn_perlin(t, p) + 0.985));
    if (generator == 1) return pn_clamp01(pov_noise_lattice(t, p) + 0.5);
    return pn_clamp01((pov_noise_lattice(t, p) + 1.05242) * 0.48985582);
}

pov_turbulence pov_turbulence_default(void)
{
    pov_turbulence t;
    t.amount.x = t.amount.y = t.amount.z = 0;
    t.octaves = 6;
    t.omega = 0.5f;
    t.lambda = 2.0f;
    return t;
}

static int pn_octaves(const pov_turbulence *turb)
{
    return turb->octaves < 1 ? 1 : turb->octaves > 10 ? 10 : turb->octaves;
}

static pov_vec3 pn_scale(pov_vec3 p, double s)
{
    p.x *= s;
    p.y *= s;
    p.z *= s;
    return p;
}

double pov_turbulence_value(const pov_noise *t, pov_vec3 p, const pov_turbulence *turb, int generator)
{
    int i, n = pn_octaves(turb);
    double lambda = 1, omega = 1, sum;
    if (generator == 1) {
        sum = pov_noise_value(t, p, 1);
        for (i = 2; i <= n; i++) {
            lambda *= turb->lambda;
            omega *= turb->omega;
            sum += omega * pov_noise_value(t, pn_scale(p, lambda), 1);
        }
    } else {
        sum = pn_clamp01(2.0 * pov_noise_value(t, p, generator) - 0.5);
        for (i = 2; i <= n; i++) {
            lambda *= turb->lambda;
            omega *= turb->omega;
            sum += omega * (2.0 * pov_noise_value(t, pn_scale(p, lambda), generator) - 0.5);
        }
    }
    return sum;
}

pov_vec3 pov_dturbulence(const pov_noise *t, pov_vec3 p, const pov_turbulence *turb)
{
    int i, n = pn_octaves(turb);
    double lambda = 1, omega = 1;
    pov_vec3 sum = pov_dnoise(t, p);
    for (i = 2; i <= n; i++) {
        pov_vec3 d;
        lambda *= turb->lambda;
        omega *= turb->omega;
        d = pov_dnoise(t, pn_scale(p, lambda));
        sum.x += omega * d.x;
        sum.y += omega * d.y;
        sum.z += omega * d.z;
    }
    return sum;
}

pov_vec3 pov_turbulence_warp(const pov_noise *t, pov_vec3 p, const pov_turbulence *turb)
{
    pov_vec3 d = pov_dturbulence(t, p, turb);
    p.x += d.x * turb->amount.x;
    p.y += d.y * turb->amount.y;
    p.z += d.z * turb->amount.z;
    return p;
}
