/* The polynomial surfaces of examples/rt_shapes.h (rt_shape_poly: POV-Ray's poly, cubic and
   quartic).

   Each case is a surface whose definition is known in closed form (a torus, a product of
   spheres, a saddle); its coefficients in POV-Ray's order are made here by multiplying out
   that definition with a small polynomial algebra, so the reference (the closed form,
   evaluated directly) is independent of the coefficient order and of the shape's solver.
   1. Along random rays: every hit lies on the surface within the error the test allows,
      its normal is the reference gradient's direction, hits come in order, each says
      rightly whether the ray enters, and between two hits the ray stays on one side of the
      reference surface (no root missed); rt_shape_inside agrees with the reference.
   2. Stiff cases: two spheres 1e-6 apart (a quartic with nearly double roots on rays
      through the gap), and rays grazing a torus's top: no root lost where the reference
      sees the ray cross the surface.
   3. In a scene (unbounded user primitives): rt_intersect finds the shapes' own closest
      hit, and secondary rays from the hits (rt_offset_origin) do not find their surface
      again; nor do those from the far, grazing hits of an open degree 5 surface.
   4. Invalid input: orders outside 2..35, non-finite or all-zero non-constant terms. */
#include "rt.h"
#include "rt_shapes.h"
#include "check.h"
#define RNG_SEED 0x2545f4914f6cdd1dull
#include "shapes_ref.h"

#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#ifdef RT_FLOAT
#define SURF_TOL 2e-4
#define NORMAL_TOL 1e-2
#else
#define SURF_TOL 1e-9
#define NORMAL_TOL 1e-6
#endif

/* ---- a dense polynomial in x, y, z of degree <= MAXD: c[i][j][k] of x^i y^j z^k ---- */
#define MAXD 12
typedef struct poly3 { double c[MAXD + 1][MAXD + 1][MAXD + 1]; int deg; } poly3;

static void p_const(poly3 *p, double v) { memset(p, 0, sizeof *p); p->c[0][0][0] = v; }
/* a x^2 + ... as the sphere |p - c|^2 - r^2 */
static void p_sphere(poly3 *p, double cx, double cy, double cz, double r)
{
    p_const(p, cx * cx + cy * cy + cz * cz - r * r);
    p->c[2][0][0] = p->c[0][2][0] = p->c[0][0][2] = 1;
    p->c[1][0][0] = -2 * cx; p->c[0][1][0] = -2 * cy; p->c[0][0][1] = -2 * cz;
    p->deg = 2;
}
static void p_mul(poly3 *out, const poly3 *a, const poly3 *b)
{
    static poly3 r;
    int i, j, k, I, J, K;
    memset(&r, 0, sizeof r);
    r.deg = a->deg + b->deg;
    for (i = 0; i <= a->deg; i++) for (j = 0; i + j <= a->deg; j++) for (k = 0; i + j + k <= a->deg; k++) {
        double v = a->c[i][j][k];
        if (v == 0) continue;
        for (I = 0; I <= b->deg; I++) for (J = 0; I + J <= b->deg; J++) for (K = 0; I + J + K <= b->deg; K++)
            r.c[i + I][j + J][k + K] += v * b->c[I][J][K];
    }
    *out = r;
}
/* the coefficients in POV-Ray's order (i, then j, then k descending) for order n */
static int p_export(const poly3 *p, int n, rt_real *out)
{
    int i, j, k, m = 0;
    for (i = n; i >= 0; i--)
        for (j = n - i; j >= 0; j--)
            for (k = n - i - j; k >= 0; k--) out[m++] = (rt_real)(i + j + k <= p->deg ? p->c[i][j][k] : 0);
    return m;
}

/* ---- the cases: each a closed form ---- */
enum { C_TORUS, C_SPHERES, C_SADDLE };
typedef struct pcase {
    const char *name;
    int kind, order, nsph;
    double R, r;                   /* torus */
    double sph[6][4];              /* spheres: centre, radius */
    int transformed;
    double m[12], inv[12];
    rt_shape shape, child;
    rt_real coef[1000];
} pcase;

static void to_obj(const pcase *c, const double *pw, double *p)
{
    int k;
    if (!c->transformed) { memcpy(p, pw, 3 * sizeof *p); return; }
    for (k = 0; k < 3; k++) p[k] = c->inv[4 * k] * pw[0] + c->inv[4 * k + 1] * pw[1] + c->inv[4 * k + 2] * pw[2] + c->inv[4 * k + 3];
}

/* The closed form (object space): a signed distance where one is known, else f / |grad f|;
   negative inside. */
static double ref_f(const pcase *c, const double *pw)
{
    double p[3];
    to_obj(c, pw, p);
    switch (c->kind) {
    case C_TORUS: {
        /* the quartic is 0 on both (rho -+ R)^2 + y^2 = r^2: a spindle torus's inner lemon
           is part of its surface */
        double rho = sqrt(p[0] * p[0] + p[2] * p[2]);
        double d1 = sqrt((rho - c->R) * (rho - c->R) + p[1] * p[1]) - c->r;
        double d2 = sqrt((rho + c->R) * (rho + c->R) + p[1] * p[1]) - c->r;
        double a = fabs(d1) < fabs(d2) ? fabs(d1) : fabs(d2);
        return (d1 < 0) != (d2 < 0) ? -a : a;
    }
    case C_SPHERES: {
        /* inside exactly one (they are disjoint); the distance to the nearest sphere */
        double best = 1e300;
        int i, in = 0;
        for (i = 0; i < c->nsph; i++) {
            double d[3] = { p[0] - c->sph[i][0], p[1] - c->sph[i][1], p[2] - c->sph[i][2] };
            double e = sqrt(d[0] * d[0] + d[1] * d[1] + d[2] * d[2]) - c->sph[i][3];
            if (e < 0) in = 1;
            if (fabs(e) < best) best = fabs(e);
        }
        return in ? -best : best;
    }
    default: {
        /* the monkey saddle z = x^3 - 3 x y^2: f = x^3 - 3xy^2 - z */
        double f = p[0] * p[0] * p[0] - 3 * p[0] * p[1] * p[1] - p[2];
        double gx = 3 * p[0] * p[0] - 3 * p[1] * p[1], gy = -6 * p[0] * p[1];
        return f / sqrt(gx * gx + gy * gy + 1);
    }
    }
}

static double ref_scale(const pcase *c)
{
    const double *m = c->m;
    if (!c->transformed) return 1;
    return sqrt(m[0] * m[0] + m[1] * m[1] + m[2] * m[2] + m[4] * m[4] + m[5] * m[5] + m[6] * m[6] + m[8] * m[8] +
                m[9] * m[9] + m[10] * m[10]);
}

static double ref_f_of(const void *c, const double *p) { return ref_f((const pcase *)c, p); }
static void ref_normal(const pcase *c, const double *p, double *n) { ref_gradient_dir(ref_f_of, c, p, n); }

static void build(pcase *c)
{
    poly3 a, b;
    int i;
    if (c->kind == C_TORUS) {
        /* (x^2 + y^2 + z^2 + R^2 - r^2)^2 - 4 R^2 (x^2 + z^2) */
        p_sphere(&a, 0, 0, 0, 0);     /* x^2 + y^2 + z^2 */
        a.c[0][0][0] = c->R * c->R - c->r * c->r;
        p_mul(&b, &a, &a);
        b.c[2][0][0] -= 4 * c->R * c->R;
        b.c[0][0][2] -= 4 * c->R * c->R;
    } else if (c->kind == C_SPHERES) {
        p_sphere(&b, c->sph[0][0], c->sph[0][1], c->sph[0][2], c->sph[0][3]);
        for (i = 1; i < c->nsph; i++) {
            p_sphere(&a, c->sph[i][0], c->sph[i][1], c->sph[i][2], c->sph[i][3]);
            p_mul(&b, &b, &a);
        }
    } else {
        p_const(&b, 0);
        b.deg = 3;
        b.c[3][0][0] = 1; b.c[1][2][0] = -3; b.c[0][0][1] = -1;
    }
    CHECK(b.deg <= c->order);
    CHECK_INT(p_export(&b, c->order, c->coef), rt_shape_poly_coefs(c->order));
    CHECK_INT(rt_shape_poly(&c->shape, c->order, c->coef), RT_OK);
}

static void transform(pcase *c, const double *s, double ax, double ay, const double *t)
{
    double a = ax * 3.14159265358979323846 / 180, b = ay * 3.14159265358979323846 / 180;
    double rx[9] = { 1, 0, 0, 0, cos(a), -sin(a), 0, sin(a), cos(a) };
    double ry[9] = { cos(b), 0, sin(b), 0, 1, 0, -sin(b), 0, cos(b) };
    rt_real mr[12];
    int i, j, k;
    for (i = 0; i < 3; i++) {
        for (j = 0; j < 3; j++) {
            double v = 0;
            for (k = 0; k < 3; k++) v += ry[3 * i + k] * rx[3 * k + j];
            mr[4 * i + j] = (rt_real)(v * s[j]);
        }
        mr[4 * i + 3] = (rt_real)t[i];
    }
    c->child = c->shape;
    CHECK_INT(rt_shape_transform(&c->shape, &c->child, mr), RT_OK);
    c->transformed = 1;
    memcpy(c->m, c->shape.m, sizeof c->m);
    memcpy(c->inv, c->shape.inv, sizeof c->inv);
}

static pcase cases[8];
static int ncases = 0;

static int make_cases(void)
{
    static const double s1[3] = { 1.4, 0.6, 1.1 }, t1[3] = { 0.1, -0.2, 0.3 };
    int n = 0;
    pcase *c;
    c = &cases[n++]; c->name = "quartic torus"; c->kind = C_TORUS; c->order = 4; c->R = 0.8; c->r = 0.3; build(c);
    c = &cases[n++]; c->name = "quartic spindle torus"; c->kind = C_TORUS; c->order = 4; c->R = 0.3; c->r = 0.6; build(c);
    c = &cases[n++]; c->name = "cubic saddle"; c->kind = C_SADDLE; c->order = 3; build(c);
    c = &cases[n++]; c->name = "cubic as a quartic (its x^4.. terms 0)"; c->kind = C_SADDLE; c->order = 4; build(c);
    c = &cases[n++]; c->name = "order 6: three spheres"; c->kind = C_SPHERES; c->order = 6; c->nsph = 3;
    {
        static const double s[3][4] = { { -0.7, 0, 0, 0.45 }, { 0.3, 0.4, 0.1, 0.4 }, { 0.4, -0.5, -0.3, 0.35 } };
        memcpy(c->sph, s, sizeof s);
    }
    build(c);
    c = &cases[n++]; c->name = "order 12: six spheres"; c->kind = C_SPHERES; c->order = 12; c->nsph = 6;
    {
        static const double s[6][4] = { { -0.8, 0, 0, 0.3 }, { 0, 0, 0, 0.35 }, { 0.8, 0.1, 0, 0.3 },
                                        { 0, 0.8, 0.2, 0.3 }, { 0, -0.8, 0, 0.3 }, { 0.1, 0, 0.8, 0.3 } };
        memcpy(c->sph, s, sizeof s);
    }
    build(c);
    c = &cases[n++]; c->name = "order 14 (degree 4 inside): rotated, scaled torus"; c->kind = C_TORUS; c->order = 14;
    c->R = 0.7; c->r = 0.25; build(c); transform(c, s1, 30, -50, t1);
    c = &cases[n++]; c->name = "scaled, rotated order-6 spheres"; c->kind = C_SPHERES; c->order = 6; c->nsph = 3;
    memcpy(c->sph, cases[4].sph, sizeof c->sph);
    build(c); transform(c, s1, -20, 35, t1);
    return n;
}

#define MAXH 16

/* 1: random rays */
static void test_hits(const pcase *c)
{
    int ray, bad_surf = 0, bad_norm = 0, bad_order = 0, bad_enter = 0, bad_gap = 0, bad_in = 0, hits = 0, rays_hit = 0;
    double scale = ref_scale(c), worst = 0;
    check_case("%s", c->name);
    for (ray = 0; ray < 3000; ray++) {
        double o[3], d[3], ts[MAXH + 2];
        rt_ray r;
        rt_user_hit h[MAXH];
        int n, i, k, m = 0, j;
        for (k = 0; k < 3; k++) { o[k] = rnd_in(-3, 3); d[k] = rnd_in(-1.1, 1.1) - o[k]; }
        if (ray % 4 == 0) for (k = 0; k < 3; k++) o[k] = rnd_in(-0.8, 0.8);
        r.org = rt_vec((rt_real)o[0], (rt_real)o[1], (rt_real)o[2]);
        r.dir = rt_vec((rt_real)d[0], (rt_real)d[1], (rt_real)d[2]);
        for (k = 0; k < 3; k++) { o[k] = vcomp(r.org, k); d[k] = vcomp(r.dir, k); }
        r.tmin = 0; r.tmax = 3;
        n = rt_shape_intersect(&c->shape, &r, h, MAXH);
        rays_hit += n > 0;
        hits += n;
        for (i = 0; i < n; i++) {
            double p[3] = { h[i].p.x, h[i].p.y, h[i].p.z }, rn[3], nn[3] = { h[i].n.x, h[i].n.y, h[i].n.z }, after[3];
            double f = fabs(ref_f(c, p)) / scale, eps = 1e-5;
            if (f > worst) worst = f;
            if (!(f <= SURF_TOL * (1 + len3(p)))) bad_surf++;
            if (i > 0 && !(h[i].t >= h[i - 1].t)) bad_order++;
            if (!(h[i].t > r.tmin && h[i].t <= r.tmax)) bad_order++;
            ref_normal(c, p, rn);
            if (!(dot3(rn, nn) / len3(nn) >= 1 - NORMAL_TOL)) bad_norm++;
            for (k = 0; k < 3; k++) after[k] = p[k] + d[k] / len3(d) * eps;
            if (h[i].entering != (ref_f(c, after) < 0)) bad_enter++;
        }
        /* no root missed: on each stretch between hits the reference keeps one sign */
        ts[m++] = r.tmin;
        for (i = 0; i < n; i++) ts[m++] = h[i].t;
        ts[m++] = r.tmax;
        for (i = 0; i + 1 < m; i++) {
            int first = -1;
            for (j = 1; j < 64; j++) {
                double t = ts[i] + (ts[i + 1] - ts[i]) * j / 64.0, p[3], f;
                for (k = 0; k < 3; k++) p[k] = o[k] + t * d[k];
                f = ref_f(c, p) / scale;
                if (fabs(f) < 1e-6) continue;
                if (first < 0) first = f < 0;
                else if ((f < 0) != first) { bad_gap++; break; }
            }
        }
        /* the inside test, at a point off the surface */
        {
            double p[3], f;
            for (k = 0; k < 3; k++) p[k] = rnd_in(-1.3, 1.3);
            f = ref_f(c, p) / scale;
            if (fabs(f) > 1e-6 && rt_shape_inside(&c->shape, rt_vec((rt_real)p[0], (rt_real)p[1], (rt_real)p[2])) != (f < 0))
                bad_in++;
        }
    }
    printf("%s: %d of 3000 rays hit, %d hits; worst distance from the surface %.3g\n", c->name, rays_hit, hits, worst);
    CHECK(rays_hit > 300);
    CHECK_INT(bad_surf, 0);
    CHECK_INT(bad_norm, 0);
    CHECK_INT(bad_order, 0);
    CHECK_INT(bad_enter, 0);
    CHECK_INT(bad_gap, 0);
    CHECK_INT(bad_in, 0);
}

static void test_random_rays(void)
{
    int i;
    if (!ncases) ncases = make_cases();
    for (i = 0; i < ncases; i++) test_hits(&cases[i]);
}

/* 2: stiff cases */
static void test_stiff(void)
{
    pcase c;
    int i, lost = 0, found = 0;
    /* two unit-diameter spheres 1e-6 apart along x: rays along x through the gap, at
       heights where the line crosses both spheres, see four roots, two of them 1e-6 .. apart */
    memset(&c, 0, sizeof c);
    c.name = "two spheres 1e-6 apart"; c.kind = C_SPHERES; c.order = 4; c.nsph = 2;
    c.sph[0][0] = -0.5; c.sph[0][3] = 0.5;
    c.sph[1][0] = 0.5 + 1e-6; c.sph[1][3] = 0.5;
    build(&c);
    check_case("%s", c.name);
    for (i = 0; i < 1000; i++) {
        double y = 1e-3 * rnd(), z = 1e-3 * rnd();
        rt_ray r;
        rt_user_hit h[8];
        int n;
        r.org = rt_vec(-2, (rt_real)y, (rt_real)z); r.dir = rt_vec(1, 0, 0); r.tmin = 0; r.tmax = 4;
        n = rt_shape_intersect(&c.shape, &r, h, 8);
        if (n == 4) found++;
        else lost++;
        if (n == 4) CHECK(h[1].t < h[2].t && !h[1].entering && h[2].entering);
    }
    printf("%s: %d of 1000 rays through the gap found all 4 roots\n", c.name, found);
#ifdef RT_FLOAT
    /* float's ray origin rounds y, z; the gap is still resolved (double inside) */
    CHECK(found >= 990);
#else
    CHECK_INT(lost, 0);
#endif
    /* grazing a torus's top: rays at height r - h (h from 1e-3 down to 1e-9) cross the tube
       twice on each side; the roots of each pair are sqrt(2 r h)-ish apart */
    memset(&c, 0, sizeof c);
    c.name = "grazing a quartic torus"; c.kind = C_TORUS; c.order = 4; c.R = 0.8; c.r = 0.3;
    build(&c);
    check_case("%s", c.name);
    found = lost = 0;
    for (i = 0; i < 400; i++) {
        double hgt = pow(10, -3 - 6 * rnd());
        rt_ray r;
        rt_user_hit h[8];
        int n;
        r.org = rt_vec(-2, (rt_real)(0.3 - hgt), 0); r.dir = rt_vec(1, 0, 0); r.tmin = 0; r.tmax = 4;
#ifdef RT_FLOAT
        if ((double)r.org.y >= 0.3) continue;
#endif
        n = rt_shape_intersect(&c.shape, &r, h, 8);
        if (n == 4) found++;
        else lost++;
    }
    printf("%s: %d grazing rays found all 4 roots, %d lost some\n", c.name, found, lost);
    CHECK_INT(lost, 0);
}

/* 3: in a scene */
static void test_scene(void)
{
    rt_scene *sc;
    rt_material m = rt_material_default();
    static rt_shape shapes[8];
    int i, n = 0, mat, ids[8];
    if (!ncases) ncases = make_cases();
    CHECK_INT(rt_scene_create(&sc, NULL), RT_OK);
    CHECK_INT(rt_scene_add_material(sc, &m, &mat), RT_OK);
    for (i = 0; i < ncases; i++) {
        rt_real mm[12] = { 1, 0, 0, 0, 0, 1, 0, 0, 0, 0, 1, 0 };
        if (cases[i].kind == C_SADDLE) continue;   /* unbounded: it would hide the others */
        mm[3] = (rt_real)(3 * (i % 4) - 4.5); mm[7] = (rt_real)(3 * (i / 4) - 1.5);
        CHECK_INT(rt_shape_transform(&shapes[n], &cases[i].shape, mm), RT_OK);
        CHECK_INT(rt_scene_add_shape(sc, &shapes[n], mat, 0, &ids[n]), RT_OK);
        n++;
    }
    CHECK_INT(rt_scene_commit(sc), RT_OK);
    {
        scene_rays sr = {"polynomial shapes", 4000, 6, 3, 0.05, 1, 8};
        check_scene_rays(sc, shapes, ids, n, sr);
    }
    rt_scene_destroy(sc);
}

/* 3b: a degree 5 surface seen far away at a grazing angle (POV-Ray's shapesq.inc Glob_5,
   y^2 + z^2 = x^4 (x + 1) / 2, turned as in portfolio/o_shapesq's first frame): rays from
   (0, 2, -6) into the upper third of that scene's view meet the open surface 45 away; the
   shadow rays from those hits towards a light above must not find the surface they leave.
   Each such ray's polynomial is expanded about its point nearest the origin, far from its
   start, where its terms are of 100^5 while the surface's own value is of 100^2: its roots
   there are refined on the surface's own polynomial, and their error is in the hits' bound. */
static void test_far_grazing(void)
{
    static rt_real coef[56];
    rt_shape p, x;
    rt_real m[12];
    double c = cos(25 * 3.14159265358979323846 / 180), s = sin(25 * 3.14159265358979323846 / 180);
    /* rotate -90 about z (x -> -y, y -> x), then 25 about y */
    double M[9];
    double dir[3] = {0, -2, 6}, rgt[3], up[3], f = 0.5 * (4.0 / 3) / tan(17.5 * 3.14159265358979323846 / 180), l;
    int i, j, k, hits = 0, lit = 0, self = 0;
    M[0] = 0; M[1] = c; M[2] = s; M[3] = -1; M[4] = 0; M[5] = 0; M[6] = 0; M[7] = -s; M[8] = c;
    coef[0] = -0.5; coef[3] = -0.5; coef[44] = 1; coef[53] = 1;   /* x^5, x^4, y^2, z^2 */
    for (k = 0; k < 3; k++) { m[4 * k] = (rt_real)M[3 * k]; m[4 * k + 1] = (rt_real)M[3 * k + 1]; m[4 * k + 2] = (rt_real)M[3 * k + 2]; m[4 * k + 3] = 0; }
    CHECK_INT(rt_shape_poly(&p, 5, coef), RT_OK);
    CHECK_INT(rt_shape_transform(&x, &p, m), RT_OK);
    /* the camera looking at the origin, 35 degrees wide, 4:3 */
    l = sqrt(40);
    for (k = 0; k < 3; k++) dir[k] /= l;
    rgt[0] = dir[2]; rgt[1] = 0; rgt[2] = -dir[0];
    l = sqrt(rgt[0] * rgt[0] + rgt[2] * rgt[2]);
    for (k = 0; k < 3; k++) rgt[k] *= (4.0 / 3) / l;
    up[0] = dir[1] * rgt[2] - dir[2] * rgt[1]; up[1] = dir[2] * rgt[0] - dir[0] * rgt[2]; up[2] = dir[0] * rgt[1] - dir[1] * rgt[0];
    l = sqrt(up[0] * up[0] + up[1] * up[1] + up[2] * up[2]);
    for (k = 0; k < 3; k++) up[k] /= l;
    for (j = 0; j < 40; j++)
        for (i = 0; i < 160; i++) {
            double u = (i + 0.5) / 160 - 0.5, v = 0.5 - (j + 0.5) / 120;
            rt_ray r, sr;
            rt_user_hit h[8], g[8];
            rt_hit hh;
            int n;
            r.org = rt_vec(0, 2, -6);
            r.dir = rt_vec((rt_real)(dir[0] * f + rgt[0] * u + up[0] * v), (rt_real)(dir[1] * f + rgt[1] * u + up[1] * v),
                           (rt_real)(dir[2] * f + rgt[2] * u + up[2] * v));
            r.tmin = (rt_real)1e-4; r.tmax = (rt_real)1e30;
            n = rt_shape_intersect(&x, &r, h, 8);
            if (n < 1) continue;
            hits++;
            memset(&hh, 0, sizeof hh);
            hh.p = h[0].p; hh.ng = h[0].n; hh.n = h[0].n; hh.perr = h[0].perr; hh.t = h[0].t;
            sr.dir = rt_vec(500 - h[0].p.x, 500 - h[0].p.y, -500 - h[0].p.z);
            if (h[0].n.x * sr.dir.x + h[0].n.y * sr.dir.y + h[0].n.z * sr.dir.z <= 0) continue;
            lit++;
            sr.org = rt_offset_origin(&hh, sr.dir);
            sr.tmin = 0; sr.tmax = 1;
            if (rt_shape_intersect(&x, &sr, g, 8) > 0) self++;
        }
    printf("far grazing degree 5 surface: %d of %d camera rays hit, %d hits face the light, %d shadow rays find their own surface\n",
           hits, 160 * 40, lit, self);
    CHECK(lit > 1000);
    CHECK_INT(self, 0);
}

/* 4: invalid input */
static void test_invalid(void)
{
    static rt_real c[8436];
    rt_shape s;
    CHECK_INT(rt_shape_poly_coefs(4), 35);
    CHECK_INT(rt_shape_poly_coefs(3), 20);
    CHECK_INT(rt_shape_poly_coefs(35), 8436);
    CHECK_INT(rt_shape_poly_coefs(36), 0);
    c[34] = 1;                     /* a constant only */
    CHECK_INT(rt_shape_poly(&s, 4, c), RT_ERROR_DEGENERATE);
    CHECK_INT(s.type, RT_SHAPE_NONE);
    c[0] = 1;
    CHECK_INT(rt_shape_poly(&s, 4, c), RT_OK);
    CHECK_INT(rt_shape_poly(&s, 1, c), RT_ERROR_DEGENERATE);
    CHECK_INT(rt_shape_poly(&s, 36, c), RT_ERROR_DEGENERATE);
    CHECK_INT(rt_shape_poly(&s, 4, NULL), RT_ERROR_INVALID_ARGUMENT);
    c[5] = (rt_real)NAN;
    CHECK_INT(rt_shape_poly(&s, 4, c), RT_ERROR_DEGENERATE);
    c[5] = 0;
    /* order 35: x^35 + y^35 + z^35 - 1 (a rounded cube): the ray along x from the origin
       meets it at 1 */
    c[0] = 1;
    {
        int n = rt_shape_poly_coefs(35), i, k;
        rt_ray r;
        rt_user_hit h[4];
        for (i = 1; i < n; i++) c[i] = 0;
        i = 0;
        {
            int a, b, d;
            for (a = 35; a >= 0; a--)
                for (b = 35 - a; b >= 0; b--)
                    for (d = 35 - a - b; d >= 0; d--, i++)
                        if ((a == 35) || (b == 35) || (d == 35)) c[i] = 1;
        }
        c[n - 1] = -1;
        CHECK_INT(rt_shape_poly(&s, 35, c), RT_OK);
        r.org = rt_vec(0, (rt_real)0.1, (rt_real)-0.2); r.dir = rt_vec(1, 0, 0); r.tmin = 0; r.tmax = 10;
        k = rt_shape_intersect(&s, &r, h, 4);
        CHECK_INT(k, 1);
        if (k == 1) CHECK_NEAR((double)h[0].t, pow(1 - pow(0.1, 35) - pow(0.2, 35), 1.0 / 35), 1e-5);
        CHECK(rt_shape_inside(&s, rt_vec(0, 0, 0)));
        CHECK(!rt_shape_inside(&s, rt_vec((rt_real)1.01, 0, 0)));
    }
}

int main(int argc, char **argv)
{
    check_init(argc, argv);
    RUN(test_random_rays);
    RUN(test_stiff);
    RUN(test_scene);
    RUN(test_far_grazing);
    RUN(test_invalid);
    return check_summary("poly");
}
