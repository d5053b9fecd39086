/* pattern.c - see pattern.h. */
#include "pattern.h"

#include <math.h>
#include <stdint.h>
#include <string.h>

#define PP_EPS 1e-10
#define PP_TWO_PI 6.283185307179586476925286766559

/* ripples and waves: source i sits at the unit DNoise direction at (i,0,0); its frequency
   comes from POV-Ray's 32-bit generator started at a fixed state, stepped i + 1 times */
static void pp_wave_make(const pov_noise *n, int i, int divided, pov_vec3 *dir, double *f)
{
    uint32_t s = 3734115329u;
    pov_vec3 at, d;
    double len;
    int k;
    at.x = i;
    at.y = at.z = 0;
    d = pov_dnoise(n, at);
    len = sqrt(d.x * d.x + d.y * d.y + d.z * d.z);
    if (len > 0) {
        if (divided) { d.x = d.x / len; d.y = d.y / len; d.z = d.z / len; }
        else { double r = 1.0 / len; d.x *= r; d.y *= r; d.z *= r; }
    }
    for (k = 0; k <= i; k++) s = s * 1812433253u + 12345u;
    *dir = d;
    *f = (double)((s >> 16) & 0x7FFF) * 0.000030518509476 + 0.01;
}

void pov_pattern_tables_init(pov_pattern_tables *t)
{
    /* MT19937, seed 5489: the sequence POV-Ray's cell patterns draw their points from */
    uint32_t mt[624];
    int i, k, idx = 624;
    pov_noise_init(&t->noise);
    mt[0] = 5489u;
    for (i = 1; i < 624; i++) mt[i] = (uint32_t)(1812433253u * (mt[i - 1] ^ (mt[i - 1] >> 30)) + (uint32_t)i);
    for (k = 0; k < 32768; k++) {
        uint32_t y;
        if (idx == 624) {
            for (i = 0; i < 624; i++) {
                y = (mt[i] & 0x80000000u) | (mt[(i + 1) % 624] & 0x7FFFFFFFu);
                mt[i] = mt[(i + 397) % 624] ^ (y >> 1) ^ ((y & 1u) ? 0x9908B0DFu : 0u);
            }
            idx = 0;
        }
        y = mt[idx++];
        y ^= y >> 11;
        y ^= (y << 7) & 0x9D2C5680u;
        y ^= (y << 15) & 0xEFC60000u;
        y ^= y >> 18;
        t->rands[k] = y / 4294967296.0;
    }
    for (k = 0; k < POV_WAVES_TABLED; k++) {
        pov_vec3 m, d;
        double f;
        pp_wave_make(&t->noise, k, 0, &m, &f);
        pp_wave_make(&t->noise, k, 1, &d, &f);
        t->wave_mul[k][0] = m.x; t->wave_mul[k][1] = m.y; t->wave_mul[k][2] = m.z;
        t->wave_div[k][0] = d.x; t->wave_div[k][1] = d.y; t->wave_div[k][2] = d.z;
        t->wave_f[k] = f;
    }
}

void pov_wave_source(const pov_pattern_tables *t, int i, int divided, pov_vec3 *dir, double *f)
{
    const double *d;
    if (i < 0 || i >= POV_WAVES_TABLED) { pp_wave_make(&t->noise, i, divided, dir, f); return; }
    d = divided ? t->wave_div[i] : t->wave_mul[i];
    dir->x = d[0]; dir->y = d[1]; dir->z = d[2];
    *f = t->wave_f[i];
}

pov_pattern pov_pattern_init(pov_pattern_kind kind)
{
    pov_pattern p;
    memset(&p, 0, sizeof p);
    p.kind = kind;
    p.noise_generator = 2;
    p.wave = (kind == POV_PAT_MARBLE || kind == POV_PAT_WOOD || kind == POV_PAT_SPIRAL1 || kind == POV_PAT_SPIRAL2)
                 ? POV_WAVE_TRIANGLE : POV_WAVE_RAMP;
    p.frequency = (kind == POV_PAT_CHECKER || kind == POV_PAT_HEXAGON || kind == POV_PAT_BRICK ||
                   kind == POV_PAT_QUILTED || kind == POV_PAT_OBJECT) ? 0.0f : 1.0f;
    p.phase = 0.0f;
    p.exponent = 1.0f;
    p.turbulent = kind == POV_PAT_AGATE;
    p.turb = pov_turbulence_default();
    p.gradient.x = 1;
    p.agate_turb = 1.0f;
    p.metric = 2;
    p.offset = 0;
    p.form.x = -1;
    p.form.y = 1;
    p.control0 = p.control1 = 1.0f;
    p.brick_size.x = 8;
    p.brick_size.y = 3;
    p.brick_size.z = 4.5;
    p.mortar = 0.5;
    p.number_of_waves = 10;
    p.slope_dir.y = 1;
    p.slope_hi = p.alt_hi = 1;
    p.slope_weight = 1;
    p.iterations = 1;
    p.tiling = 1;
    p.fractal_exponent = 2;
    p.magnet_type = 1;
    p.exterior_type = 1;
    p.exterior_factor = p.interior_factor = 1;
    pov_pattern_normalize(&p);
    return p;
}

void pov_pattern_normalize(pov_pattern *p)
{
    pov_vec3 g = p->gradient;
    double len = sqrt(g.x * g.x + g.y * g.y + g.z * g.z);
    if (len > 0) {
        p->gradient.x = g.x / len;
        p->gradient.y = g.y / len;
        p->gradient.z = g.z / len;
    }
    if (p->turb.octaves < 1) p->turb.octaves = 1;
    if (p->turb.octaves > 10) p->turb.octaves = 10;
    if (p->number_of_waves < 1) p->number_of_waves = 1;
}

/* POV-Ray's sine of the cycle position: sin(2 pi frac(v)), mirrored for negative v */
static double pp_cyc(double v)
{
    if (v >= 0) return sin(PP_TWO_PI * (v - floor(v)));
    return -sin(PP_TWO_PI * (-(v + floor(-v))));
}

static double pp_triangle(double v)
{
    double off = v >= 0 ? v - floor(v) : v + 1.0 + floor(fabs(v));
    return off < 0.5 ? 2.0 * off : 2.0 * (1.0 - off);
}

static double pp_clip_density(double d)
{
    return d < 0 ? 1 : d > 1 ? 0 : 1 - d;
}

static pov_vec3 pp_scale(pov_vec3 p, double s)
{
    p.x *= s;
    p.y *= s;
    p.z *= s;
    return p;
}

static double pp_len(pov_vec3 p)
{
    return sqrt(p.x * p.x + p.y * p.y + p.z * p.z);
}

static int pp_floor_int(double v)
{
    double f = floor(v);
    if (!(f > -2147483648.0)) return f != f ? 0 : -2147483647 - 1;
    if (f >= 2147483647.0) return 2147483647;
    return (int)f;
}

static int pp_hash3d(const pov_noise *n, int a, int b, int c)
{
    return n->hash[n->hash[n->hash[(unsigned)a & 4095u] ^ ((unsigned)b & 4095u)] ^ ((unsigned)c & 4095u)];
}

static double pp_granite(const pov_noise *n, pov_vec3 p, int gen)
{
    double sum = 0, f = 1;
    int k;
    for (k = 0; k < 6; k++, f *= 2) {
        double v = pov_noise_value(n, pp_scale(p, 4 * f), gen), a;
        if (gen == 1) {
            a = fabs(0.5 - v);
        } else {
            a = fabs(1.0 - 2.0 * v);
            if (a > 0.5) a = 0.5;
        }
        sum += a / f;
    }
    return sum;
}

static double pp_wrinkles(const pov_noise *n, pov_vec3 p, int gen)
{
    double sum = 0, f = 1;
    int k;
    for (k = 0; k < 10; k++, f *= 2) {
        double v = pov_noise_value(n, pp_scale(p, f), gen);
        if (gen != 1) v = v * 2.0 - 0.5 < 0 ? 0 : v * 2.0 - 0.5 > 1 ? 1 : v * 2.0 - 0.5;
        sum += v / f;
    }
    return sum / 2;
}

/* ripples and waves: source i sits at the unit DNoise direction at (i,0,0); its frequency
   comes from POV-Ray's 32-bit generator started at a fixed state */
static double pp_ripples(const pov_pattern_tables *t, const pov_pattern *pat, pov_vec3 p, int waves)
{
    double sum = 0, F = pat->frequency, phi = pat->phase;
    int i;
    for (i = 0; i < pat->number_of_waves; i++) {
        pov_vec3 at, d;
        double L, f;
        pov_wave_source(t, i, 0, &d, &f);
        at.x = p.x - d.x;
        at.y = p.y - d.y;
        at.z = p.z - d.z;
        L = pp_len(at);
        if (L == 0) L = 1;
        sum += waves ? pp_cyc(L * F * f + phi) / f : pp_cyc(L * F + phi);
    }
    sum /= pat->number_of_waves;
    return waves ? 0.2 * (2.5 + sum) : 0.5 * (1 + sum);
}

/* The cells within two of p's, less the edges and corners of that 5x5x5 block (as POV-Ray),
   nearest first so that the third nearest distance soon bounds the rest: a cell is skipped
   when the distance from p to the cell's box (its point lies in [c, c + 1)^3) already exceeds
   it. Rounding is monotone, so that bound, computed in the same order as the distance, never
   exceeds the distance: a skipped cell could not have changed the three nearest. The nearest
   point q1 is the first in the block's x-y-z order among the nearest, as in a plain scan.
   The slack keeps the skip safe where a compiler fuses the distance's multiply-adds. */
#define PP_CRACKLE_SLACK (1 + 1e-9)
static double pp_crackle(const pov_pattern_tables *t, const pov_pattern *pat, pov_vec3 p)
{
    static const int ord[5] = {0, -1, 1, -2, 2};
    int bx = pp_floor_int(p.x - PP_EPS), by = pp_floor_int(p.y - PP_EPS), bz = pp_floor_int(p.z - PP_EPS);
    double m[3] = {HUGE_VAL, HUGE_VAL, HUGE_VAL}, M = pat->metric, r[3], lb[3][5];
    const double *pc[3];
    const unsigned short *hash = t->noise.hash;
    int prune = M == 2 || M == 1, q1i = 125, i, j, k;
    pov_vec3 q1 = p;
    pc[0] = &p.x; pc[1] = &p.y; pc[2] = &p.z;
    for (i = 0; i < 3; i++) {
        int b = i == 0 ? bx : i == 1 ? by : bz;
        for (j = 0; j < 5; j++) {
            double c = (double)b + (j - 2), v = *pc[i];
            double g = j > 2 ? c - v : j < 2 ? v - (c + 1) : 0;
            if (!(g > 0)) g = 0;
            lb[i][j] = M == 2 ? g * g : g;
        }
    }
    for (i = 0; i < 5; i++) {
        int ox = ord[i], cx = bx + ox, hx;
        double lx = lb[0][ox + 2];
        if (prune && lx > m[2] * PP_CRACKLE_SLACK) continue;
        hx = hash[(unsigned)cx & 4095u];
        for (j = 0; j < 5; j++) {
            int oy = ord[j], cy = by + oy, hy;
            double lxy = lx + lb[1][oy + 2];
            if ((ox == -2 || ox == 2) && (oy == -2 || oy == 2)) continue;
            if (prune && lxy > m[2] * PP_CRACKLE_SLACK) continue;
            hy = hash[hx ^ ((unsigned)cy & 4095u)];
            for (k = 0; k < 5; k++) {
                int oz = ord[k], cz = bz + oz, s, idx;
                pov_vec3 q;
                double dx, dy, dz, d;
                if ((oz == -2 || oz == 2) && (ox == -2 || ox == 2 || oy == -2 || oy == 2)) continue;
                if (prune && lxy + lb[2][oz + 2] > m[2] * PP_CRACKLE_SLACK) continue;
                s = hash[hy ^ ((unsigned)cz & 4095u)];
                q.x = cx + t->rands[s];
                q.y = cy + t->rands[s + 1];
                q.z = cz + t->rands[s + 2];
                dx = q.x - p.x;
                dy = q.y - p.y;
                dz = q.z - p.z;
                if (M == 2)
                    d = dx * dx + dy * dy + dz * dz;
                else if (M == 1)
                    d = fabs(dx) + fabs(dy) + fabs(dz);
                else
                    d = pow(fabs(dx), M) + pow(fabs(dy), M) + pow(fabs(dz), M);
                idx = ((ox + 2) * 5 + oy + 2) * 5 + oz + 2;
                if (d < m[0]) {
                    m[2] = m[1];
                    m[1] = m[0];
                    m[0] = d;
                    q1 = q;
                    q1i = idx;
                } else {
                    if (d == m[0] && idx < q1i) {
                        q1 = q;
                        q1i = idx;
                    }
                    if (d < m[1]) {
                        m[2] = m[1];
                        m[1] = d;
                    } else if (d < m[2]) {
                        m[2] = d;
                    }
                }
            }
        }
    }
    if (pat->offset != 0) {
        double o = M == 2 ? pat->offset * pat->offset : M == 1 ? pat->offset : pow(pat->offset, M);
        for (k = 0; k < 3; k++) m[k] += o;
    }
    if (pat->solid) return pov_noise_value(&t->noise, q1, pat->noise_generator);
    for (k = 0; k < 3; k++) r[k] = M == 2 ? sqrt(m[k]) : M == 1 ? m[k] : pow(m[k], 1.0 / M);
    return pat->form.x * r[0] + pat->form.y * r[1] + pat->form.z * r[2];
}

/* hexagon tiles on x-z: 0, 1 or 2 */
static double pp_hexagon(pov_vec3 p)
{
    static const int row_a[6] = {0, 1, 1, 2, 2, 0};    /* columns 0 and 5 */
    static const int row_b[6] = {2, 2, 0, 0, 1, 1};    /* columns 2 and 3 */
    static const int below[6] = {0, 2, 1, 0, 2, 1};    /* columns 1 and 4, w/u < 1 */
    static const int above[6] = {2, 1, 0, 2, 1, 0};
    double x = fabs(p.x), z = p.z >= 0 ? p.z : 5.196152424 - fabs(p.z);
    double xs = x / 0.5, zs = z / 0.866025404, u, w;
    int i, k;
    xs -= 6 * floor(xs / 6);
    zs -= 6 * floor(zs / 6);
    i = (int)floor(xs);
    k = (int)floor(zs);
    if (i > 5) i = 5;
    if (k > 5) k = 5;
    if (i == 0 || i == 5) return row_a[k];
    if (i == 2 || i == 3) return row_b[k];
    u = xs - i;
    w = zs - k;
    if ((i + k) & 1) u = 1 - u;
    if (u == 0) u = 0.0001;
    return w / u < 1 ? below[k] : above[k];
}

static double pp_fr(double v)
{
    double f = v - trunc(v);
    return f < 0 ? f + 1 : f;
}

/* brick: 0 mortar, 1 brick; the mortar is measured from the low side of each joint */
static double pp_brick(const pov_pattern *pat, pov_vec3 p)
{
    double m = (float)(pat->mortar - 2 * PP_EPS), w = pat->brick_size.x, h = pat->brick_size.y, d = pat->brick_size.z;
    double X = p.x + PP_EPS + m, Y = p.y + PP_EPS + m, Z = p.z + PP_EPS + m;
    double mw = m / w, mh = m / h, md = m / d, c;
    if (pp_fr(Y / h) <= mh) return 0;
    c = pp_fr((Y / h) * 0.5);
    if (c <= 0.5) {
        if (pp_fr(X / w) <= mw || pp_fr(Z / d + 0.5) <= md) return 0;
    } else {
        if (pp_fr(X / w + 0.5) <= mw || pp_fr(Z / d) <= md) return 0;
    }
    return 1;
}

/* POV-Ray's FLOOR: negative integers go one cell lower */
static double pp_quirk_floor(double v)
{
    return v >= 0 ? floor(v) : -floor(-v) - 1;
}

static double pp_quilted(const pov_pattern *pat, pov_vec3 p)
{
    pov_vec3 v;
    double t, c0 = pat->control0, c1 = pat->control1, q;
    v.x = p.x - pp_quirk_floor(p.x) - 0.5;
    v.y = p.y - pp_quirk_floor(p.y) - 0.5;
    v.z = p.z - pp_quirk_floor(p.z) - 0.5;
    t = pp_len(v);
    q = (t * t * t + 3 * t * (1 - t) * (1 - t) * c0 + 3 * t * t * (1 - t) * c1) * 1.154700538;
    return (fabs(v.x) + fabs(v.y) + fabs(v.z)) * q / 3;
}

/* z^e for e >= 5, by the binomial expansion with pow, as POV-Ray sums it (increasing k) */
static void pp_zpow(double a, double b, int e, double *re, double *im)
{
    double r = pow(a, e), i = 0, c = 1;
    int k;
    for (k = 1; k <= e; k++) {
        double term;
        c = c * (e - k + 1) / k;          /* C(e, k), exact in a double for e <= 33 */
        term = c * pow(a, e - k) * pow(b, k);
        if (k % 4 == 2 || k % 4 == 3) term = -term;
        if (k & 1) i += term; else r += term;
    }
    *re = r;
    *im = i;
}

static double pp_fractal_exterior(const pov_pattern *pat, int step, double a, double b)
{
    double f = pat->exterior_factor;
    switch (pat->exterior_type) {
    case 0: return f;
    case 1: return (double)step / pat->iterations;
    case 2: return a * f;
    case 3: return b * f;
    case 4: return a * a * f;
    case 5: return b * b * f;
    case 6: return sqrt(a * a + b * b) * f;
    case 7: { int m = (int)floor(f); return m ? (double)(step % m) / f : 0; }
    case 8: { int m = (int)floor(1 + f); return m ? (double)(step % m) / f : 0; }
    }
    return 0;
}

static double pp_fractal_interior(const pov_pattern *pat, double a, double b, double m2)
{
    double f = pat->interior_factor;
    switch (pat->interior_type) {
    case 0: return f;
    case 1: return sqrt(m2) * f;
    case 2: return a * f;
    case 3: return b * f;
    case 4: return a * a * f;
    case 5: return b * b * f;
    case 6: return a * a + b * b * f;
    }
    return 0;
}

/* (p / q)^2 for complex p, q: the division as p conj(q) / |q|^2 */
static void pp_div_sq(double pr, double pi, double qr, double qi, double *a, double *b)
{
    double n = qr * qr + qi * qi, r = (pr * qr + pi * qi) / n, i = (pi * qr - pr * qi) / n;
    *a = r * r - i * i;
    *b = 2 * r * i;
}

static double pp_fractal(const pov_pattern *pat, pov_vec3 p)
{
    double a = p.x, b = p.y, cr = p.x, ci = p.y, m2, d2, c1r, c2r, c12r, c12i;
    int step, n = pat->iterations, e = pat->fractal_exponent;
    int magnet = pat->kind == POV_PAT_MAGNET;
    if (pat->kind == POV_PAT_JULIA || (magnet && pat->magnet_julia)) {
        cr = pat->julia[0];
        ci = pat->julia[1];
    }
    c1r = cr - 1;                            /* magnet 2: c - 1, c - 2, (c - 1)(c - 2) */
    c2r = cr - 2;
    c12r = c1r * c2r - ci * ci;
    c12i = (c1r + c2r) * ci;
    if (magnet && !pat->magnet_julia) {
        a = b = 0;
        m2 = 10000;
    } else {
        m2 = a * a + b * b;
    }
    for (step = 0; step < n; step++) {
        if (magnet && pat->magnet_type == 1) {
            pp_div_sq(a * a - b * b + cr - 1, 2 * a * b + ci, 2 * a + cr - 2, 2 * b + ci, &a, &b);
        } else if (magnet) {
            /* Grouped term by term as POV-Ray groups them (z^2 and z^3 from the squares
               a2, b2, the constants folded once): deep zooms are chaotic, so any other
               rounding moves pixels. */
            double a2 = a * a, b2 = b * b;
            pp_div_sq(a2 * a - 3 * a * b2 + 3 * (a * c1r - b * ci) + c12r,
                      3 * a2 * b - b2 * b + 3 * (a * ci + b * c1r) + c12i,
                      3 * (a2 - b2) + 3 * (a * c2r - b * ci) + c12r + 1,
                      6 * a * b + 3 * (a * ci + b * c2r) + c12i, &a, &b);
        } else if (e == 2) {
            double a2 = a * a, b2 = b * b;
            b = 2 * a * b + ci;
            a = a2 - b2 + cr;
        } else if (e == 3) {
            double a2 = a * a, b2 = b * b;
            double nb = 3 * a2 * b - b2 * b + ci;
            a = a2 * a - 3 * a * b2 + cr;
            b = nb;
        } else if (e == 4) {
            double a2 = a * a, b2 = b * b;
            double nb = 4 * (a2 * a * b - a * b2 * b) + ci;
            a = a2 * a2 - 6 * a2 * b2 + b2 * b2 + cr;
            b = nb;
        } else {
            double r, i;
            pp_zpow(a, b, e, &r, &i);
            a = r + cr;
            b = i + ci;
        }
        d2 = a * a + b * b;
        if (d2 < m2) m2 = d2;
        if (magnet ? d2 > 10000 || (a - 1) * (a - 1) + b * b < 1e-4 : d2 > 4)
            return pp_fractal_exterior(pat, step, a, b);
    }
    return pp_fractal_interior(pat, a, b, m2);
}

/* spiral1 and spiral2 around the z axis: the angle from the -y axis, 0 on the axis */
static double pp_spiral(const pov_pattern_tables *t, const pov_pattern *pat, pov_vec3 p, int two)
{
    double r = sqrt(p.x * p.x + p.y * p.y), a = 0, u, tt = 0;
    if (pat->turbulent) tt = pat->turb.amount.x * pov_turbulence_value(&t->noise, p, &pat->turb, pat->noise_generator);
    if (r != 0) a = p.x < 0 ? 3.0 * (PP_TWO_PI / 4) - asin(p.y / r) : PP_TWO_PI / 4 + asin(p.y / r);
    u = p.z + r + (double)pat->arms * a / PP_TWO_PI + tt;
    return two ? pp_triangle(r) + pp_triangle(u) : u;
}

#define PP_S3 1.7320508075688772935274463415059
#define PP_S3H 0.86602540378443864676372317075294

static double pp_clamp01(double v) { return v < 0 ? 0 : v > 1 ? 1 : v; }

/* The tilings fold the point into one tile; the value is 1 at its edges. */
static double pp_tile_square(double x, double z)
{
    x = fabs(x);
    z = fabs(z);
    x = 2 * fabs(x - floor(x) - 0.5);
    z = 2 * fabs(z - floor(z) - 0.5);
    return x > z ? x : z;
}

static double pp_tile_hexagon(double x, double z)
{
    double a, b;
    x += 0.5;
    x -= 3.0 * floor(x / 3.0);
    z -= PP_S3 * floor(z / PP_S3);
    if (z > PP_S3H) z = PP_S3 - z;
    if (x > 1.5) { x -= 1.5; z = PP_S3H - z; }
    if (PP_S3 * x + z < PP_S3H) { x = 0.5 - x; z = PP_S3H - z; }
    if (x > 1.0) x = 2.0 - x;
    a = 1.0 - z / PP_S3H;
    b = 1.0 - (PP_S3 * x + z - PP_S3H) / PP_S3;
    return pp_clamp01(a > b ? a : b);
}

static double pp_tile_triangle(double x, double z)
{
    double a, b;
    int up = 0;
    x -= floor(x);
    z -= PP_S3 * floor(z / PP_S3);
    if (z > PP_S3H) { z = PP_S3 - z; up = 1; }
    if (x > 0.5) x = 1.0 - x;
    if (x == 0.0) { z = PP_S3H - z; x = 0.5; }
    else if (z / x > PP_S3) { z = PP_S3H - z; x = 0.5 - x; up = !up; }
    a = 1.0 - z * 2 * PP_S3;
    b = 1.0 - (PP_S3 * x - z) * PP_S3;
    return up / 2.0 + 0.5 * (a > b ? a : b);
}

/* the lozenge's last fold and distance, shared by rhombus */
static double pp_lozenge_cell(double x, double z)
{
    double a, b;
    if (2.0 * z > PP_S3H) { z = PP_S3H - z; x = 1.5 - x; }
    if (x > 0.75) x -= 1.0;
    if (x != 0.0 && z / x > PP_S3) { z = PP_S3H - z; x = 0.5 - x; }
    a = 1.0 - z * 4.0 * PP_S3 / 3.0;
    b = 1.0 - fabs(PP_S3 * x - z) * PP_S3 * 2.0 / 3.0;
    return a > b ? a : b;
}

static double pp_tile_lozenge(double x, double z)
{
    x -= floor(x);
    z -= PP_S3 * floor(z / PP_S3);
    if (z > PP_S3H) { z -= PP_S3H; x += 0.5; }
    return pp_lozenge_cell(x, z);
}

static double pp_tile_rhombus(double x, double z)
{
    int kind = 0;
    double v;
    x += 0.5;
    x -= 3.0 * floor(x / 3.0);
    z -= PP_S3 * floor(z / PP_S3);
    if (z > PP_S3H) { z = PP_S3 - z; kind = 2 - kind; }
    if (x > 1.5) { x -= 1.5; z = PP_S3H - z; kind = 2 - kind; }
    if (x < 0.5) { x = 1.0 - x; kind = 2 - kind; }
    x -= 0.5;
    if (x == 0.0 || z / x > PP_S3) {
        /* the upright rhombus turned onto the flat one beside it */
        double nx = x / 2.0 + z * PP_S3H, nz = z / 2.0 - x * PP_S3H;
        x = nx;
        z = nz;
        kind = 1;
    }
    v = pp_lozenge_cell(x, z) / 3.0 + kind / 3.0;
    return pp_clamp01(v);
}

/* rectangles of 2 by 1 in a 4 by 4 block: per unit cell, the offset to its rectangle's
   corner and whether it lies along x (0) or along z (1) */
static double pp_tile_rectangle(double x, double z)
{
    static const signed char cell[16][3] = {
        {0, 1, 1}, {2, 0, 0}, {2, 0, 0}, {3, 0, 1}, {0, 1, 1}, {1, 2, 1}, {3, 1, 0}, {3, 1, 0},
        {0, 2, 0}, {1, 2, 1}, {2, 3, 1}, {4, 2, 0}, {1, 3, 0}, {1, 3, 0}, {2, 3, 1}, {3, 4, 1}};
    static const signed char none[3] = {0, 0, 1};   /* x or z rounded up to 4 */
    const signed char *c;
    double v;
    int k;
    x -= 4.0 * floor(x / 4.0);
    z -= 4.0 * floor(z / 4.0);
    k = (int)x + (int)z * 4;
    c = k >= 0 && k < 16 ? cell[k] : none;
    x -= c[0];
    z -= c[1];
    if (c[2]) {
        x = 2 * fabs(x - 0.5);
        z = 2 * ((fabs(z) > 0.5 ? fabs(z) : 0.5) - 0.5);
    } else {
        x = 2 * ((fabs(x) > 0.5 ? fabs(x) : 0.5) - 0.5);
        z = 2 * fabs(z - 0.5);
    }
    v = (x > z ? x : z) / 2.0 + c[2] / 2.0;
    return fabs(v);
}

static double pp_tiling(const pov_pattern *pat, pov_vec3 p)
{
    switch (pat->tiling) {
    case 2: return pp_tile_hexagon(p.x, p.z);
    case 3: return pp_tile_triangle(p.x, p.z);
    case 4: return pp_tile_lozenge(p.x, p.z);
    case 5: return pp_tile_rhombus(p.x, p.z);
    case 6: return pp_tile_rectangle(p.x, p.z);
    }
    return pp_tile_square(p.x, p.z);
}

static double pp_raw(const pov_pattern_tables *t, const pov_pattern *pat, pov_vec3 p)
{
    const pov_noise *n = &t->noise;
    int gen = pat->noise_generator;
    double v;
    switch (pat->kind) {
    case POV_PAT_GRADIENT:
        v = p.x * pat->gradient.x + p.y * pat->gradient.y + p.z * pat->gradient.z;
        return v > 1 ? fmod(v, 1.0) : v;
    case POV_PAT_BOZO:
    case POV_PAT_SPOTTED:
    case POV_PAT_BUMPS:
        return pov_noise_value(n, p, gen);
    case POV_PAT_DENTS:
        v = pov_noise_value(n, p, gen);
        return v * v * v;
    case POV_PAT_GRANITE:
        return pp_granite(n, p, gen);
    case POV_PAT_WRINKLES:
        return pp_wrinkles(n, p, gen);
    case POV_PAT_MARBLE:
        /* only the x amount of the turbulence counts */
        return pat->turbulent ? p.x + pat->turb.amount.x * pov_turbulence_value(n, p, &pat->turb, gen) : p.x;
    case POV_PAT_WOOD: {
        double X = p.x, Y = p.y;
        if (pat->turbulent) {
            pov_vec3 d = pov_dturbulence(n, p, &pat->turb);
            X = p.x + pp_cyc((p.x + d.x) * pat->turb.amount.x);
            Y = p.y + pp_cyc((p.y + d.y) * pat->turb.amount.y);
        }
        return sqrt(X * X + Y * Y);
    }
    case POV_PAT_AGATE: {
        double q = (double)pat->agate_turb * pov_turbulence_value(n, p, &pat->turb, gen);
        v = (pp_cyc(1.3 * q + 1.1 * p.z) + 1.0) / 2.0;
        return v < 0 ? 0 : pow(v > 1 ? 1 : v, 0.77);
    }
    case POV_PAT_LEOPARD:
        v = (sin(p.x) + sin(p.y) + sin(p.z)) / 3;
        return v * v;
    case POV_PAT_ONION:
        return fmod(pp_len(p), 1.0);
    case POV_PAT_SPHERICAL:
        return pp_clip_density(pp_len(p));
    case POV_PAT_CYLINDRICAL:
        return pp_clip_density(sqrt(p.x * p.x + p.z * p.z));
    case POV_PAT_BOXED: {
        double m = fabs(p.x);
        if (fabs(p.y) > m) m = fabs(p.y);
        if (fabs(p.z) > m) m = fabs(p.z);
        return pp_clip_density(m);
    }
    case POV_PAT_PLANAR:
        return pp_clip_density(fabs(p.y));
    case POV_PAT_RADIAL:
        if (fabs(p.x) < 0.001 && fabs(p.z) < 0.001) return 0.25;
        return 0.25 + (atan2(p.x, p.z) + PP_TWO_PI / 2) / PP_TWO_PI;
    case POV_PAT_RIPPLES:
        return pp_ripples(t, pat, p, 0);
    case POV_PAT_WAVES:
        return pp_ripples(t, pat, p, 1);
    case POV_PAT_CRACKLE:
        v = pp_crackle(t, pat, p);
        return v < 0 ? 0 : v > 1 ? 1 : v;
    case POV_PAT_CELLS:
        v = t->rands[pp_hash3d(n, pp_floor_int(p.x + PP_EPS), pp_floor_int(p.y + PP_EPS), pp_floor_int(p.z + PP_EPS))];
        return v > 1 ? 1 : v;
    case POV_PAT_QUILTED:
        return pp_quilted(pat, p);
    case POV_PAT_CHECKER:
        return ((unsigned)(pp_floor_int(p.x + PP_EPS) + pp_floor_int(p.y + PP_EPS) + pp_floor_int(p.z + PP_EPS)) & 1u)
                   ? 1.0 : 0.0;
    case POV_PAT_HEXAGON:
        return pp_hexagon(p);
    case POV_PAT_BRICK:
        return pp_brick(pat, p);
    case POV_PAT_MANDEL: case POV_PAT_JULIA: case POV_PAT_MAGNET:
        return pp_fractal(pat, p);
    case POV_PAT_FUNCTION:
        /* as gradient: values above 1 wrap; frequency and phase then act as on any pattern */
        v = pat->function(pat->fn, p.x, p.y, p.z);
        return v > 1 ? fmod(v, 1.0) : v;
    case POV_PAT_PIGMENT: case POV_PAT_DENSITY: case POV_PAT_IMAGE: case POV_PAT_OBJECT:
        return pat->function(pat->fn, p.x, p.y, p.z);
    case POV_PAT_SPIRAL1: case POV_PAT_SPIRAL2:
        return pp_spiral(t, pat, p, pat->kind == POV_PAT_SPIRAL2);
    case POV_PAT_TILING:
        return pp_tiling(pat, p);
    case POV_PAT_SLOPE:            /* needs the normal: pp_slope */
        break;
    }
    return 0;
}

static double pp_slope(const pov_pattern *pat, pov_vec3 p, const pov_vec3 *n)
{
    const pov_vec3 d = pat->slope_dir, a = pat->alt_dir;
    double c, s;
    if (!n) return 0;
    c = n->x * d.x + n->y * d.y + n->z * d.z;
    s = 0.5 + asin(c < -1 ? -1 : c > 1 ? 1 : c) / 3.14159265358979323846;
    s = (s - pat->slope_lo) / (pat->slope_hi - pat->slope_lo);
    if (pat->slope_weight < 1) {
        double h = ((p.x * a.x + p.y * a.y + p.z * a.z) - pat->alt_lo) / (pat->alt_hi - pat->alt_lo);
        s = pat->slope_weight * s + (1 - pat->slope_weight) * h;
    }
    return s;
}

double pov_pattern_value(const pov_pattern_tables *t, const pov_pattern *pat, pov_vec3 p)
{
    return pov_pattern_value_at(t, pat, p, NULL);
}

double pov_pattern_value_at(const pov_pattern_tables *t, const pov_pattern *pat, pov_vec3 p, const pov_vec3 *normal)
{
    pov_vec3 w = p;
    double v, freq = pat->frequency;
    if (pat->turbulent && !pat->turb_warped && pat->kind != POV_PAT_MARBLE && pat->kind != POV_PAT_WOOD)
        w = pov_turbulence_warp(&t->noise, p, &pat->turb);
    v = pat->kind == POV_PAT_SLOPE ? pp_slope(pat, w, normal) : pp_raw(t, pat, w);
    /* (ripples and waves have used frequency and phase once already: they act twice) */
    if (freq != 0) v = fmod(v * freq + (double)pat->phase, 1.00001);
    if (v < 0) v -= floor(v);
    switch (pat->wave) {
    case POV_WAVE_RAMP:
        return v;
    case POV_WAVE_TRIANGLE:
        return pp_triangle(v);
    case POV_WAVE_SINE:
        return (1 + pp_cyc(v)) / 2;
    case POV_WAVE_SCALLOP:
        return fabs(pp_cyc(v / 2));
    case POV_WAVE_CUBIC:
        return v * v * (3 - 2 * v);
    case POV_WAVE_POLY:
        return pow(v, (double)pat->exponent);
    }
    return v;
}

void pov_color_map_value(const pov_color_map *map, double v, float out[5])
{
    int c, k, last = map->count - 1;
    const float *cur, *prev;
    double f;
    if (last < 0) {
        for (k = 0; k < 5; k++) out[k] = 0;
        return;
    }
    if (v >= map->pos[last]) {
        for (k = 0; k < 5; k++) out[k] = map->rgbft[last][k];
        return;
    }
    for (c = 0; c < last && v > map->pos[c]; c++) continue;
    cur = map->rgbft[c];
    if (c == 0 || v == map->pos[c]) {
        for (k = 0; k < 5; k++) out[k] = cur[k];
        return;
    }
    prev = map->rgbft[c - 1];
    f = (v - map->pos[c - 1]) / ((double)map->pos[c] - map->pos[c - 1]);
    /* the difference of the entries in float, scaled in double, rounded, added in float:
       the roundings POV-Ray's results show (at a channel near 0 they are visible in half
       float) */
    for (k = 0; k < 5; k++) out[k] = prev[k] + (float)(f * (float)(cur[k] - prev[k]));
}

static void pp_entry(pov_color_map *map, float pos, float r, float g, float b)
{
    int i = map->count++;
    map->pos[i] = pos;
    map->rgbft[i][0] = r;
    map->rgbft[i][1] = g;
    map->rgbft[i][2] = b;
    map->rgbft[i][3] = map->rgbft[i][4] = 0;
}

/* Measured from POV-Ray 3.7 renders of each pattern without a colour_map. */
void pov_color_map_default(pov_pattern_kind kind, pov_color_map *map)
{
    map->count = 0;
    switch (kind) {
    case POV_PAT_CHECKER: case POV_PAT_OBJECT:
        pp_entry(map, 0, 0, 0, 1);
        pp_entry(map, 1, 0, 1, 0);
        break;
    case POV_PAT_HEXAGON:
        pp_entry(map, 0, 0, 0, 1);
        pp_entry(map, 1, 0, 1, 0);
        pp_entry(map, 2, 1, 0, 0);
        break;
    case POV_PAT_BRICK:
        pp_entry(map, 0, 0.5f, 0.5f, 0.5f);
        pp_entry(map, 1, 0.6f, 0.15f, 0.15f);
        break;
    case POV_PAT_BOZO:   /* bands: white, green, blue, red */
        pp_entry(map, 0.0f, 1, 1, 1);
        pp_entry(map, 0.4f, 1, 1, 1);
        pp_entry(map, 0.4f, 0, 1, 0);
        pp_entry(map, 0.6f, 0, 1, 0);
        pp_entry(map, 0.6f, 0, 0, 1);
        pp_entry(map, 0.8f, 0, 0, 1);
        pp_entry(map, 0.8f, 1, 0, 0);
        pp_entry(map, 1.0f, 1, 0, 0);
        break;
    case POV_PAT_MARBLE:
        pp_entry(map, 0.0f, 0.9f, 0.8f, 0.8f);
        pp_entry(map, 0.9f, 0.9f, 0.08f, 0.08f);
        pp_entry(map, 0.9f, 0, 0, 0);
        break;
    case POV_PAT_WOOD:
        pp_entry(map, 0.0f, 0.666f, 0.312f, 0.2f);
        pp_entry(map, 0.6f, 0.666f, 0.312f, 0.2f);
        pp_entry(map, 0.6f, 0.4f, 0.1333f, 0.066f);
        pp_entry(map, 1.0f, 0.4f, 0.1333f, 0.066f);
        break;
    case POV_PAT_AGATE:
        pp_entry(map, 0.0f, 1, 1, 1);
        pp_entry(map, 0.5f, 0.95f, 0.75f, 0.5f);
        pp_entry(map, 0.5f, 0.9f, 0.7f, 0.5f);
        pp_entry(map, 0.6f, 0.9f, 0.7f, 0.4f);
        pp_entry(map, 0.6f, 1.0f, 0.7f, 0.4f);
        pp_entry(map, 1.0f, 0.6f, 0.3f, 0.0f);
        break;
    case POV_PAT_MANDEL:
        pp_entry(map, 0.001f, 0, 0, 0);
        pp_entry(map, 0.001f, 0, 1, 1);
        pp_entry(map, 0.012f, 1, 1, 0);
        pp_entry(map, 0.015f, 1, 0, 1);
        pp_entry(map, 0.1f, 0, 1, 1);
        break;
    case POV_PAT_RADIAL:   /* cyan, yellow, magenta, cyan */
        pp_entry(map, 0.0f, 0, 1, 1);
        pp_entry(map, 0.333f, 1, 1, 0);
        pp_entry(map, 0.666f, 1, 0, 1);
        pp_entry(map, 1.0f, 0, 1, 1);
        break;
    default:
        pp_entry(map, 0, 0, 0, 0);
        pp_entry(map, 1, 1, 1, 1);
        break;
    }
}
