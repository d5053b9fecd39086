/* ref.h - independent long-double reference geometry for rt's tests.

   The references take the very rt_real values that were handed to rt (so the
   rounding of the inputs is shared) and compute in long double with formulas
   chosen for accuracy, not speed. They know nothing of rt's implementation. */
#ifndef RT_TEST_REF_H
#define RT_TEST_REF_H

#include <math.h>
#include <stdint.h>
#include <string.h>

typedef long double ld;
typedef struct ldvec { ld x, y, z; } ldvec;

static inline ldvec ldv3(ld x, ld y, ld z) { ldvec v; v.x = x; v.y = y; v.z = z; return v; }
static inline ldvec ldv(rt_vec3 a) { return ldv3((ld)a.x, (ld)a.y, (ld)a.z); }
static inline ldvec ld_add(ldvec a, ldvec b) { return ldv3(a.x + b.x, a.y + b.y, a.z + b.z); }
static inline ldvec ld_sub(ldvec a, ldvec b) { return ldv3(a.x - b.x, a.y - b.y, a.z - b.z); }
static inline ldvec ld_mul(ldvec a, ld s) { return ldv3(a.x * s, a.y * s, a.z * s); }
static inline ld ld_dot(ldvec a, ldvec b) { return a.x * b.x + a.y * b.y + a.z * b.z; }
static inline ldvec ld_cross(ldvec a, ldvec b)
{
    return ldv3(a.y * b.z - a.z * b.y, a.z * b.x - a.x * b.z, a.x * b.y - a.y * b.x);
}
static inline ld ld_len(ldvec a) { return sqrtl(ld_dot(a, a)); }
static inline ldvec ld_norm(ldvec a) { return ld_mul(a, 1.0L / ld_len(a)); }
static inline ldvec ld_at(ldvec o, ldvec d, ld t) { return ld_add(o, ld_mul(d, t)); }

/* Both roots of |o + t d - c| = r, t0 <= t1; 0 if the line misses.
   *grazing gets (r^2 - dist^2) / r^2 with dist the distance of the line from c:
   near 0 the hit/miss decision is ill-conditioned. The discriminant uses the
   perpendicular form and the roots the cancellation-free pair. */
static inline int ref_sphere(rt_vec3 org, rt_vec3 dir, rt_vec3 centre, rt_real radius,
                             ld *t0, ld *t1, ld *grazing)
{
    ldvec o = ldv(org), d = ldv(dir), c = ldv(centre);
    ld r = (ld)radius;
    ldvec f = ld_sub(o, c);
    ld a = ld_dot(d, d);
    ld b = ld_dot(f, d);
    ldvec v = ld_sub(f, ld_mul(d, b / a));
    ld h = r * r - ld_dot(v, v);
    ld fl = ld_len(f);
    ld cc = (fl - r) * (fl + r);
    ld sq, q, ta, tb;
    if (grazing) *grazing = h / (r * r);
    if (h < 0) return 0;
    sq = sqrtl(a * h);
    q = -(b + (b >= 0 ? sq : -sq));
    if (q == 0) { ta = tb = 0; }
    else { ta = q / a; tb = cc / q; }
    *t0 = ta < tb ? ta : tb;
    *t1 = ta < tb ? tb : ta;
    return 1;
}

/* POV-Ray's plane { normal, d }: normalize(normal) . p = d. 0 if the ray is parallel. */
static inline int ref_plane(rt_vec3 org, rt_vec3 dir, rt_vec3 normal, rt_real dist, ld *t)
{
    ldvec n = ld_norm(ldv(normal));
    ld den = ld_dot(n, ldv(dir));
    if (den == 0) return 0;
    *t = ((ld)dist - ld_dot(n, ldv(org))) / den;
    return 1;
}

/* Line against the plane of triangle (a, b, c): t and the barycentrics u (of b) and v
   (of c), from Cramer's rule in long double. *margin is min(1-u-v, u, v): positive
   inside, negative outside. 0 if the line is parallel to the plane. */
static inline int ref_triangle(rt_vec3 org, rt_vec3 dir, rt_vec3 a, rt_vec3 b, rt_vec3 c,
                               ld *t, ld *u, ld *v, ld *margin)
{
    ldvec o = ldv(org), d = ldv(dir), A = ldv(a);
    ldvec e1 = ld_sub(ldv(b), A), e2 = ld_sub(ldv(c), A);
    ldvec pv = ld_cross(d, e2);
    ld det = ld_dot(e1, pv);
    ldvec tv, qv;
    ld uu, vv, w, m;
    if (det == 0) return 0;
    tv = ld_sub(o, A);
    uu = ld_dot(tv, pv) / det;
    qv = ld_cross(tv, e1);
    vv = ld_dot(d, qv) / det;
    *t = ld_dot(e2, qv) / det;
    w = 1 - uu - vv;
    m = w;
    if (uu < m) m = uu;
    if (vv < m) m = vv;
    *u = uu;
    *v = vv;
    *margin = m;
    return 1;
}

/* Unit geometric normal of a triangle, orientation (b-a)x(c-a). */
static inline ldvec ref_triangle_normal(rt_vec3 a, rt_vec3 b, rt_vec3 c)
{
    ldvec A = ldv(a);
    return ld_norm(ld_cross(ld_sub(ldv(b), A), ld_sub(ldv(c), A)));
}

/* A small deterministic generator (splitmix64), so every run tests the same rays. */
typedef struct test_rng { uint64_t s; } test_rng;
static inline uint64_t rng_u64(test_rng *r)
{
    uint64_t z = (r->s += 0x9E3779B97F4A7C15ull);
    z = (z ^ (z >> 30)) * 0xBF58476D1CE4E5B9ull;
    z = (z ^ (z >> 27)) * 0x94D049BB133111EBull;
    return z ^ (z >> 31);
}
static inline double rng_unit(test_rng *r) { return (double)(rng_u64(r) >> 11) * (1.0 / 9007199254740992.0); }
static inline double rng_range(test_rng *r, double lo, double hi) { return lo + (hi - lo) * rng_unit(r); }
/* uniform on the unit sphere */
static inline rt_vec3 rng_dir(test_rng *r)
{
    double z = rng_range(r, -1, 1), phi = rng_range(r, 0, 6.283185307179586), s = sqrt(1 - z * z);
    return rt_vec((rt_real)(s * cos(phi)), (rt_real)(s * sin(phi)), (rt_real)z);
}

static inline rt_vec3 v_mul(rt_vec3 a, rt_real s);

/* Several draws in one argument list would leave their order to the compiler (gcc and clang
   differ), and with it the test data: these draw in sequence. */
static inline rt_vec3 rng_box(test_rng *r, double x0, double x1, double y0, double y1, double z0, double z1)
{
    double x = rng_range(r, x0, x1), y = rng_range(r, y0, y1), z = rng_range(r, z0, z1);
    return rt_vec((rt_real)x, (rt_real)y, (rt_real)z);
}
static inline rt_vec3 rng_cube(test_rng *r, double lo, double hi) { return rng_box(r, lo, hi, lo, hi, lo, hi); }
/* a random direction times a length in [lo, hi) */
static inline rt_vec3 rng_dir_len(test_rng *r, double lo, double hi)
{
    rt_vec3 d = rng_dir(r);
    double l = rng_range(r, lo, hi);
    return v_mul(d, (rt_real)l);
}

static inline rt_vec3 v_add(rt_vec3 a, rt_vec3 b) { return rt_vec(a.x + b.x, a.y + b.y, a.z + b.z); }
static inline rt_vec3 v_sub(rt_vec3 a, rt_vec3 b) { return rt_vec(a.x - b.x, a.y - b.y, a.z - b.z); }
static inline rt_vec3 v_mul(rt_vec3 a, rt_real s) { return rt_vec(a.x * s, a.y * s, a.z * s); }
static inline rt_real v_dot(rt_vec3 a, rt_vec3 b) { return a.x * b.x + a.y * b.y + a.z * b.z; }
static inline rt_vec3 v_norm(rt_vec3 a)
{
    ldvec n = ld_norm(ldv(a));
    return rt_vec((rt_real)n.x, (rt_real)n.y, (rt_real)n.z);
}

/* A ray with the given interval. */
static inline rt_ray make_ray(rt_vec3 org, rt_vec3 dir, rt_real tmin, rt_real tmax)
{
    rt_ray r;
    r.org = org;
    r.dir = dir;
    r.tmin = tmin;
    r.tmax = tmax;
    return r;
}

/* A context for rt_intersect() and friends outside a render. */
static inline void make_context(rt_context *ctx, const rt_scene *s)
{
    rt_render_desc rd;
    memset(&rd, 0, sizeof rd);
    rd.width = 1;
    rd.height = 1;
    rt_context_init(ctx, s, &rd);
}

/* The largest finite rt_real tmax used by the tests. */
#define TEST_TMAX ((rt_real)1e30)

#endif
