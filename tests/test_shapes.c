/* User geometry (rt.h's rt_scene_add_user) and the shapes of examples/rt_shapes.h.

   1. Each shape's hits along many random rays against a reference written here from the
      shape's definition alone (an implicit function and its inside): every hit lies on the
      surface, its normal is the reference gradient's direction, the hits come in order,
      each says rightly whether the ray enters, and between two hits the ray stays on one
      side (no root missed).
   2. Degenerate inputs are rejected as POV-Ray rejects them.
   3. In a scene: rt_intersect() through the BVH finds the closest of the shapes' own hits;
      secondary rays from user hits (rt_offset_origin) do not find the surface they leave.
   4. Renders of each shape, plain and under a rotation with a non-uniform scale, against a
      fresh POV-Ray render, in half-float steps with the bar of tests/test_povray.c. */
#define _POSIX_C_SOURCE 200809L
#include "rt.h"
#include "rt_shapes.h"
#include "rt_image.h"
#include "check.h"
#include "povray.h"
#define RNG_SEED 0x9e3779b97f4a7c15ull
#include "shapes_ref.h"

#include <float.h>
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <unistd.h>

#ifdef RT_FLOAT
#define SURF_TOL 2e-4              /* a float point is off the surface by its rounding */
#define NORMAL_TOL 1e-2
#else
#define SURF_TOL 1e-9
#define NORMAL_TOL 1e-6
#endif

/* ---- the references: an implicit f (negative inside, |grad f| = 1 near the surface where
   that is easy) and the surface distance for each shape, in double ---- */
typedef struct refshape {
    int type;
    double a[3], b[3], r1, r2, q[10];
    int open;
    double m[12], inv[12];         /* for transformed references */
    int transformed;
} refshape;

/* The signed distance (or a function with the surface as its zero set), inside < 0. */
static double ref_f(const refshape *R, const double *pw)
{
    double p[3];
    int k;
    if (R->transformed) {
        for (k = 0; k < 3; k++)
            p[k] = R->inv[4 * k] * pw[0] + R->inv[4 * k + 1] * pw[1] + R->inv[4 * k + 2] * pw[2] + R->inv[4 * k + 3];
    } else {
        memcpy(p, pw, sizeof p);
    }
    switch (R->type) {
    case RT_SHAPE_SPHERE: {
        double f[3] = { p[0] - R->a[0], p[1] - R->a[1], p[2] - R->a[2] };
        return len3(f) - R->r1;
    }
    case RT_SHAPE_BOX: {
        double out = 0, in = -1e300;
        for (k = 0; k < 3; k++) {
            double d = fabs(p[k] - 0.5 * (R->a[k] + R->b[k])) - 0.5 * (R->b[k] - R->a[k]);
            if (d > 0) out += d * d;
            if (d > in) in = d;
        }
        return out > 0 ? sqrt(out) : in;
    }
    case RT_SHAPE_CYLINDER: case RT_SHAPE_CONE: {
        double ax[3] = { R->b[0] - R->a[0], R->b[1] - R->a[1], R->b[2] - R->a[2] }, L = len3(ax);
        double f[3] = { p[0] - R->a[0], p[1] - R->a[1], p[2] - R->a[2] }, h, w[3], rho, rr, side, cap;
        double r2 = R->type == RT_SHAPE_CONE ? R->r2 : R->r1, slope;
        for (k = 0; k < 3; k++) ax[k] /= L;
        h = dot3(f, ax);
        for (k = 0; k < 3; k++) w[k] = f[k] - h * ax[k];
        rho = len3(w);
        rr = R->r1 + (r2 - R->r1) * h / L;
        slope = (r2 - R->r1) / L;
        side = (rho - rr) / sqrt(1 + slope * slope);   /* distance to the side's line */
        cap = h < 0 ? -h : h > L ? h - L : -(h < L - h ? h : L - h);
        return side > cap ? side : cap;  /* the solid: an intersection of two conditions */
    }
    case RT_SHAPE_DISC: {
        /* the disc's plane, as a function; the disc's extent is checked apart */
        double f[3] = { p[0] - R->a[0], p[1] - R->a[1], p[2] - R->a[2] };
        return dot3(f, R->b) / len3(R->b);
    }
    case RT_SHAPE_TORUS: {
        double rho = sqrt(p[0] * p[0] + p[2] * p[2]) - R->r1;
        return sqrt(rho * rho + p[1] * p[1]) - R->r2;
    }
    case RT_SHAPE_QUADRIC: {
        const double *q = R->q;
        double x = p[0], y = p[1], z = p[2];
        double v = q[0] * x * x + q[1] * y * y + q[2] * z * z + q[3] * x * y + q[4] * x * z + q[5] * y * z +
                   q[6] * x + q[7] * y + q[8] * z + q[9];
        double g[3] = { 2 * q[0] * x + q[3] * y + q[4] * z + q[6], 2 * q[1] * y + q[3] * x + q[5] * z + q[7],
                        2 * q[2] * z + q[4] * x + q[5] * y + q[8] };
        return v / (len3(g) + 1e-300);
    }
    }
    return 1;
}

/* The distance of a hit from the surface (in the reference's units): |f|, or for a spindle
   torus (r > R) also the distance from its inner surface, the points r from the circle's
   farthest point, which lie inside the solid (f < 0 on both sides) */
static double ref_surf(const refshape *R, const double *pw)
{
    double p[3], rho, g;
    int k;
    if (R->type != RT_SHAPE_TORUS || !(R->r2 > R->r1)) return fabs(ref_f(R, pw));
    for (k = 0; k < 3; k++)
        p[k] = R->transformed ? R->inv[4 * k] * pw[0] + R->inv[4 * k + 1] * pw[1] + R->inv[4 * k + 2] * pw[2] + R->inv[4 * k + 3] : pw[k];
    rho = sqrt(p[0] * p[0] + p[2] * p[2]) + R->r1;
    g = fabs(sqrt(rho * rho + p[1] * p[1]) - R->r2);
    return g < fabs(ref_f(R, pw)) ? g : fabs(ref_f(R, pw));
}

/* In world units: a transformed reference's f is in object units, scaled by at most the
   inverse's norm; the tolerances below allow for it through this factor. */
static double ref_scale(const refshape *R)
{
    if (!R->transformed) return 1;
    return sqrt(R->m[0] * R->m[0] + R->m[1] * R->m[1] + R->m[2] * R->m[2] + R->m[4] * R->m[4] + R->m[5] * R->m[5] +
                R->m[6] * R->m[6] + R->m[8] * R->m[8] + R->m[9] * R->m[9] + R->m[10] * R->m[10]);
}

static int ref_inside(const refshape *R, const double *p)
{
    if (R->type == RT_SHAPE_QUADRIC) {
        double q = ref_f(R, p);
        return q < 0;
    }
    return ref_f(R, p) < 0;
}

/* The gradient direction of f by central differences. */
static double ref_f_of(const void *R, const double *p) { return ref_f((const refshape *)R, p); }
static void ref_normal(const refshape *R, const double *p, double *n) { ref_gradient_dir(ref_f_of, R, p, n); }

/* Near an edge (box, cylinder, cone rims) the normal jumps: such hits are not judged by
   their normal. */
static int near_edge(const refshape *R, const double *pw)
{
    double p[3];
    int k, near = 0;
    if (R->transformed) {
        for (k = 0; k < 3; k++)
            p[k] = R->inv[4 * k] * pw[0] + R->inv[4 * k + 1] * pw[1] + R->inv[4 * k + 2] * pw[2] + R->inv[4 * k + 3];
    } else {
        memcpy(p, pw, sizeof p);
    }
    if (R->type == RT_SHAPE_BOX) {
        for (k = 0; k < 3; k++) near += fabs(p[k] - R->a[k]) < 1e-4 || fabs(p[k] - R->b[k]) < 1e-4;
        return near >= 2;
    }
    if (R->type == RT_SHAPE_CYLINDER || R->type == RT_SHAPE_CONE) {
        double ax[3] = { R->b[0] - R->a[0], R->b[1] - R->a[1], R->b[2] - R->a[2] }, L = len3(ax), h, w[3], rho, rr;
        double f[3] = { p[0] - R->a[0], p[1] - R->a[1], p[2] - R->a[2] };
        double r2 = R->type == RT_SHAPE_CONE ? R->r2 : R->r1;
        for (k = 0; k < 3; k++) ax[k] /= L;
        h = dot3(f, ax);
        for (k = 0; k < 3; k++) w[k] = f[k] - h * ax[k];
        rho = len3(w);
        rr = R->r1 + (r2 - R->r1) * h / L;
        return (fabs(h) < 1e-4 || fabs(h - L) < 1e-4) && (fabs(rho - rr) < 1e-4 || rho < 1e-4);
    }
    return 0;
}

/* For a disc: on its plane, within its ring. */
static int disc_extent_ok(const refshape *R, const double *pw)
{
    double f[3] = { pw[0] - R->a[0], pw[1] - R->a[1], pw[2] - R->a[2] }, n[3], w2;
    double nl = len3(R->b);
    int k;
    for (k = 0; k < 3; k++) n[k] = R->b[k] / nl;
    w2 = dot3(f, f) - dot3(f, n) * dot3(f, n);
    return w2 <= R->r1 * R->r1 * (1 + 1e-6) && w2 >= R->r2 * R->r2 * (1 - 1e-6);
}

typedef struct shape_case {
    const char *name;
    rt_shape shape;
    refshape ref;
} shape_case;

static void v3(double *d, double x, double y, double z) { d[0] = x; d[1] = y; d[2] = z; }

static rt_shape child_store[16];
static int nchild = 0;

/* A transformed copy of a case: M = rotate, non-uniform scale, translate (rows, 3x4). */
static void transform_case(shape_case *out, const shape_case *in, const double *m, const char *name)
{
    rt_real mr[12];
    int k;
    *out = *in;
    out->name = name;
    for (k = 0; k < 12; k++) mr[k] = (rt_real)m[k];
    child_store[nchild] = in->shape;
    CHECK_INT(rt_shape_transform(&out->shape, &child_store[nchild], mr), RT_OK);
    nchild++;
    out->ref.transformed = 1;
    memcpy(out->ref.m, out->shape.m, sizeof out->ref.m);
    memcpy(out->ref.inv, out->shape.inv, sizeof out->ref.inv);
}

/* rotate about x by ax then about y by ay (degrees), after scale s, then translate t */
static void make_matrix(double *m, const double *s, double ax, double ay, const double *t)
{
    double a = ax * 3.14159265358979323846 / 180, b = ay * 3.14159265358979323846 / 180;
    double rx[9] = { 1, 0, 0, 0, cos(a), -sin(a), 0, sin(a), cos(a) };
    double ry[9] = { cos(b), 0, sin(b), 0, 1, 0, -sin(b), 0, cos(b) };
    double r[9];
    int i, j, k;
    for (i = 0; i < 3; i++)
        for (j = 0; j < 3; j++) {
            r[3 * i + j] = 0;
            for (k = 0; k < 3; k++) r[3 * i + j] += ry[3 * i + k] * rx[3 * k + j];
        }
    for (i = 0; i < 3; i++) {
        for (j = 0; j < 3; j++) m[4 * i + j] = r[3 * i + j] * s[j];
        m[4 * i + 3] = t[i];
    }
}

static int make_cases(shape_case *c)
{
    int n = 0;
    rt_real q[10] = { 1, -0.5, 1, 0.3, 0, 0.2, 0, 0.1, 0, -0.6 }; /* a hyperboloid of one sheet */
    memset(c, 0, 16 * sizeof *c);
    c[n].name = "sphere"; CHECK_INT(rt_shape_sphere(&c[n].shape, rt_vec(0.2, 0.1, -0.1), 0.9), RT_OK);
    c[n].ref.type = RT_SHAPE_SPHERE; v3(c[n].ref.a, 0.2, 0.1, -0.1); c[n].ref.r1 = 0.9; n++;
    c[n].name = "box"; CHECK_INT(rt_shape_box(&c[n].shape, rt_vec(0.8, 0.6, 0.5), rt_vec(-0.7, -0.5, -0.9)), RT_OK);
    c[n].ref.type = RT_SHAPE_BOX; v3(c[n].ref.a, -0.7, -0.5, -0.9); v3(c[n].ref.b, 0.8, 0.6, 0.5); n++;
    c[n].name = "cylinder"; CHECK_INT(rt_shape_cylinder(&c[n].shape, rt_vec(0, -0.8, 0), rt_vec(0.3, 0.8, 0.1), 0.6, 0), RT_OK);
    c[n].ref.type = RT_SHAPE_CYLINDER; v3(c[n].ref.a, 0, -0.8, 0); v3(c[n].ref.b, 0.3, 0.8, 0.1); c[n].ref.r1 = 0.6; n++;
    c[n].name = "open cylinder"; CHECK_INT(rt_shape_cylinder(&c[n].shape, rt_vec(0, -0.8, 0), rt_vec(0, 0.8, 0), 0.6, 1), RT_OK);
    c[n].ref.type = RT_SHAPE_CYLINDER; v3(c[n].ref.a, 0, -0.8, 0); v3(c[n].ref.b, 0, 0.8, 0); c[n].ref.r1 = 0.6;
    c[n].ref.open = 1; n++;
    c[n].name = "cone"; CHECK_INT(rt_shape_cone(&c[n].shape, rt_vec(0, -0.8, 0), 0.9, rt_vec(0.2, 0.9, 0), 0.3, 0), RT_OK);
    c[n].ref.type = RT_SHAPE_CONE; v3(c[n].ref.a, 0, -0.8, 0); v3(c[n].ref.b, 0.2, 0.9, 0); c[n].ref.r1 = 0.9; c[n].ref.r2 = 0.3; n++;
    c[n].name = "cone to a point"; CHECK_INT(rt_shape_cone(&c[n].shape, rt_vec(0, -0.8, 0), 0.8, rt_vec(0, 0.9, 0), 0, 0), RT_OK);
    c[n].ref.type = RT_SHAPE_CONE; v3(c[n].ref.a, 0, -0.8, 0); v3(c[n].ref.b, 0, 0.9, 0); c[n].ref.r1 = 0.8; c[n].ref.r2 = 0; n++;
    c[n].name = "disc"; CHECK_INT(rt_shape_disc(&c[n].shape, rt_vec(0.1, 0, 0), rt_vec(0.2, 1, -0.3), 1, 0.4), RT_OK);
    c[n].ref.type = RT_SHAPE_DISC; v3(c[n].ref.a, 0.1, 0, 0); v3(c[n].ref.b, 0.2, 1, -0.3); c[n].ref.r1 = 1; c[n].ref.r2 = 0.4; n++;
    c[n].name = "torus"; CHECK_INT(rt_shape_torus(&c[n].shape, 0.8, 0.3), RT_OK);
    c[n].ref.type = RT_SHAPE_TORUS; c[n].ref.r1 = 0.8; c[n].ref.r2 = 0.3; n++;
    c[n].name = "spindle torus"; CHECK_INT(rt_shape_torus(&c[n].shape, 0.3, 0.6), RT_OK);
    c[n].ref.type = RT_SHAPE_TORUS; c[n].ref.r1 = 0.3; c[n].ref.r2 = 0.6; n++;
    c[n].name = "quadric"; CHECK_INT(rt_shape_quadric(&c[n].shape, q), RT_OK);
    c[n].ref.type = RT_SHAPE_QUADRIC;
    { int k; for (k = 0; k < 10; k++) c[n].ref.q[k] = q[k]; }
    n++;
    {
        static const double s1[3] = { 1.6, 0.5, 1 }, t1[3] = { 0.1, -0.2, 0.3 };
        double m[12];
        make_matrix(m, s1, 25, -40, t1);
        transform_case(&c[n], &c[0], m, "ellipsoid (scaled, rotated sphere)"); n++;
        transform_case(&c[n], &c[7], m, "scaled, rotated torus"); n++;
        transform_case(&c[n], &c[4], m, "scaled, rotated cone"); n++;
        transform_case(&c[n], &c[1], m, "scaled, rotated box"); n++;
    }
    return n;
}

/* 1: the hits along random rays against the reference */
static void test_hits(const shape_case *c)
{
    int ray, bad_surf = 0, bad_norm = 0, bad_order = 0, bad_enter = 0, bad_gap = 0, hits = 0, rays_hit = 0;
    double scale = ref_scale(&c->ref), worst = 0;
    for (ray = 0; ray < 4000; ray++) {
        double o[3], tgt[3], d[3];
        rt_ray r;
        rt_user_hit h[4];
        int n, i, k;
        for (k = 0; k < 3; k++) { o[k] = rnd_in(-3, 3); tgt[k] = rnd_in(-1.2, 1.2); d[k] = tgt[k] - o[k]; }
        if (ray % 4 == 0) for (k = 0; k < 3; k++) o[k] = rnd_in(-0.5, 0.5);  /* from inside, often */
        r.org = rt_vec((rt_real)o[0], (rt_real)o[1], (rt_real)o[2]);
        r.dir = rt_vec((rt_real)d[0], (rt_real)d[1], (rt_real)d[2]);
        for (k = 0; k < 3; k++) { o[k] = vcomp(r.org, k); d[k] = vcomp(r.dir, k); }
        r.tmin = 0; r.tmax = 3;
        n = rt_shape_intersect(&c->shape, &r, h, 4);
        rays_hit += n > 0;
        hits += n;
        for (i = 0; i < n; i++) {
            double p[3] = { h[i].p.x, h[i].p.y, h[i].p.z }, rn[3], nn[3] = { h[i].n.x, h[i].n.y, h[i].n.z };
            double f = ref_surf(&c->ref, p) / scale, after[3], eps = 1e-5 * len3(d);
            if (f > worst) worst = f;
            if (!(f <= SURF_TOL * (1 + len3(p)))) bad_surf++;
            if (c->ref.type == RT_SHAPE_DISC && !disc_extent_ok(&c->ref, p)) bad_surf++;
            if (i > 0 && !(h[i].t >= h[i - 1].t)) bad_order++;
            if (!(h[i].t > r.tmin && h[i].t <= r.tmax)) bad_order++;
            if (!near_edge(&c->ref, p)) {
                ref_normal(&c->ref, p, rn);
                if (!(dot3(rn, nn) >= 1 - NORMAL_TOL)) bad_norm++;
                /* entering: inside just after the hit (by the reference) */
                for (k = 0; k < 3; k++) after[k] = p[k] + d[k] / len3(d) * eps;
                if (c->ref.type != RT_SHAPE_DISC && h[i].entering != ref_inside(&c->ref, after)) bad_enter++;
                if (c->ref.type == RT_SHAPE_DISC && h[i].entering != (dot3(d, c->ref.b) < 0)) bad_enter++;
            }
        }
        /* no root missed: between hits (and before the first, after the last) the ray stays
           on one side of the surface, by the reference at 64 points per stretch */
        if (c->ref.type != RT_SHAPE_DISC && !c->ref.open) {
            double ts[6];
            int m = 0, j;
            ts[m++] = r.tmin;
            for (i = 0; i < n; i++) ts[m++] = h[i].t;
            ts[m++] = r.tmax;
            for (i = 0; i + 1 < m; i++) {
                int first = -1;
                for (j = 1; j < 64; j++) {
                    double t = ts[i] + (ts[i + 1] - ts[i]) * j / 64.0, p[3], f;
                    for (k = 0; k < 3; k++) p[k] = o[k] + t * d[k];
                    f = ref_f(&c->ref, p) / scale;
                    if (fabs(f) < 1e-6) continue;      /* too close to the surface to judge */
                    if (first < 0) first = f < 0;
                    else if ((f < 0) != first) { bad_gap++; break; }
                }
            }
        }
    }
    printf("%s: %d of 4000 rays hit, %d hits; worst distance from the surface %.3g\n", c->name, rays_hit, hits, worst);
    CHECK(rays_hit > 500);
    CHECK_INT(bad_surf, 0);
    CHECK_INT(bad_norm, 0);
    CHECK_INT(bad_order, 0);
    CHECK_INT(bad_enter, 0);
    CHECK_INT(bad_gap, 0);
}

/* 2: degenerate inputs */
static void test_degenerate(void)
{
    rt_shape s, t;
    rt_real zero[10] = { 0, 0, 0, 0, 0, 0, 0, 0, 0, 1 }, sing[12] = { 1, 0, 0, 0, 0, 0, 0, 0, 0, 0, 1, 0 };
    rt_real nanv = (rt_real)NAN;
    rt_scene *sc;
    rt_user_desc d;
    rt_scene_info info;
    int obj = 7;
    CHECK_INT(rt_shape_sphere(&s, rt_vec(0, 0, 0), 0), RT_ERROR_DEGENERATE);
    CHECK_INT(s.type, RT_SHAPE_NONE);
    CHECK_INT(rt_shape_box(&s, rt_vec(nanv, 0, 0), rt_vec(1, 1, 1)), RT_ERROR_DEGENERATE);
    CHECK_INT(rt_shape_box(&s, rt_vec(0, 0, 0), rt_vec(1, 0, 1)), RT_OK); /* flat: allowed */
    CHECK_INT(rt_shape_cylinder(&s, rt_vec(1, 2, 3), rt_vec(1, 2, 3), 1, 0), RT_ERROR_DEGENERATE);
    CHECK_INT(rt_shape_cylinder(&s, rt_vec(0, 0, 0), rt_vec(0, 1, 0), -1, 0), RT_ERROR_DEGENERATE);
    CHECK_INT(rt_shape_cone(&s, rt_vec(0, 0, 0), 0, rt_vec(0, 1, 0), 0, 0), RT_ERROR_DEGENERATE);
    CHECK_INT(rt_shape_cone(&s, rt_vec(0, 0, 0), 1, rt_vec(0, 0, 0), 0.5, 0), RT_ERROR_DEGENERATE);
    CHECK_INT(rt_shape_cone(&s, rt_vec(0, 0, 0), -1, rt_vec(0, 1, 0), 0.5, 0), RT_ERROR_DEGENERATE);
    CHECK_INT(rt_shape_disc(&s, rt_vec(0, 0, 0), rt_vec(0, 0, 0), 1, 0), RT_ERROR_DEGENERATE);
    CHECK_INT(rt_shape_disc(&s, rt_vec(0, 0, 0), rt_vec(0, 1, 0), 1, 1), RT_ERROR_DEGENERATE);
    CHECK_INT(rt_shape_torus(&s, 1, 0), RT_ERROR_DEGENERATE);
    CHECK_INT(rt_shape_torus(&s, -1, 0.5), RT_ERROR_DEGENERATE);
    CHECK_INT(rt_shape_quadric(&s, zero), RT_ERROR_DEGENERATE);
    CHECK_INT(rt_shape_sphere(&s, rt_vec(0, 0, 0), 1), RT_OK);
    CHECK_INT(rt_shape_transform(&t, &s, sing), RT_ERROR_DEGENERATE);
    /* a flat box is seen: entering and leaving at the same distance */
    {
        rt_ray r;
        rt_user_hit h[4];
        CHECK_INT(rt_shape_box(&s, rt_vec(0, 0, 0), rt_vec(1, 0, 1)), RT_OK);
        r.org = rt_vec(0.5, 2, 0.5); r.dir = rt_vec(0, -1, 0); r.tmin = 0; r.tmax = 10;
        CHECK_INT(rt_shape_intersect(&s, &r, h, 4), 2);
        CHECK(h[0].t == 2 && h[1].t == 2 && h[0].entering && !h[1].entering);
    }
    /* the seam's own checks */
    CHECK_INT(rt_scene_create(&sc, NULL), RT_OK);
    memset(&d, 0, sizeof d);
    CHECK_INT(rt_scene_add_user(sc, &d, &obj), RT_ERROR_INVALID_ARGUMENT);
    CHECK_INT(obj, -1);
    CHECK_INT(rt_shape_sphere(&s, rt_vec(0, 0, 0), 1), RT_OK);
    rt_shape_desc(&s, 0, 0, &d);
    d.lo.x = 2;                    /* lo > hi */
    CHECK_INT(rt_scene_add_user(sc, &d, &obj), RT_ERROR_DEGENERATE);
    d.lo.x = nanv;
    CHECK_INT(rt_scene_add_user(sc, &d, &obj), RT_ERROR_DEGENERATE);
    CHECK_INT(rt_scene_get_info(sc, &info), RT_OK);
    CHECK_INT(info.rejected, 2);
    CHECK_INT(info.objects, 0);
    rt_scene_destroy(sc);
}

/* 3: in a scene, through the BVH; and the secondary rays from user hits */
static void test_scene(const shape_case *cases, int ncases)
{
    static rt_shape shapes[64];
    rt_scene *sc;
    rt_material m = rt_material_default();
    rt_scene_info info;
    int i, n = 0, mat, ids[64];
    CHECK_INT(rt_scene_create(&sc, NULL), RT_OK);
    CHECK_INT(rt_scene_add_material(sc, &m, &mat), RT_OK);
    /* shapes in a grid, as transforms of the cases (so > RT__BVH_MIN_PRIMS bounded ones) */
    for (i = 0; i < 3 * ncases && n < 64; i++) {
        rt_real mm[12] = { 1, 0, 0, 0, 0, 1, 0, 0, 0, 0, 1, 0 };
        if (cases[i % ncases].ref.type == RT_SHAPE_QUADRIC) continue;
        mm[3] = (rt_real)(3 * (i % 6) - 7.5); mm[7] = (rt_real)(3 * (i / 6) - 4); mm[11] = (rt_real)(i % 3);
        CHECK_INT(rt_shape_transform(&shapes[n], &cases[i % ncases].shape, mm), RT_OK);
        CHECK_INT(rt_scene_add_shape(sc, &shapes[n], mat, 0, &ids[n]), RT_OK);
        n++;
    }
    CHECK_INT(rt_scene_commit(sc), RT_OK);
    CHECK_INT(rt_scene_get_info(sc, &info), RT_OK);
    CHECK(info.features & RT_FEATURE_USER);
#ifndef RT_NO_BVH
    CHECK(info.features & RT_FEATURE_BVH);
#endif
    {
        scene_rays sr = {"user shapes", 20000, 12, 8, 0.5, 0, 4};
        check_scene_rays(sc, shapes, ids, n, sr);
    }
    rt_scene_destroy(sc);

    /* no user primitives: no feature bit */
    CHECK_INT(rt_scene_create(&sc, NULL), RT_OK);
    CHECK_INT(rt_scene_add_material(sc, &m, &mat), RT_OK);
    CHECK_INT(rt_scene_add_sphere(sc, rt_vec(0, 0, 0), 1, mat, 0, NULL), RT_OK);
    CHECK_INT(rt_scene_commit(sc), RT_OK);
    CHECK_INT(rt_scene_get_info(sc, &info), RT_OK);
    CHECK(!(info.features & RT_FEATURE_USER));
    rt_scene_destroy(sc);
}

/* 4: against POV-Ray */
#define PW 48
#define PH 36
static char tmpdir[512];

static float *povray_render(const char *name, const char *body)
{
    char pov[700], exr[700], args[200];
    FILE *f;
    float *img = NULL;
    int iw = 0, ih = 0, rc;
    rt_image_error err;
    snprintf(pov, sizeof pov, "%s/scene.pov", tmpdir);
    snprintf(exr, sizeof exr, "%s/scene.exr", tmpdir);
    f = fopen(pov, "w");
    if (!CHECK(f != NULL)) return NULL;
    fprintf(f, "#version 3.7;\nglobal_settings { assumed_gamma 1.0 }\n"
               "camera { location <0.5,1.6,-4> look_at <0,0,0> right x*%d/%d up y }\n"
               "background { rgb <0.1,0.1,0.2> }\n"
               "light_source { <4,6,-5> rgb 1 }\n"
               "plane { y, -1.3 pigment { rgb <0.8,0.8,0.7> } }\n%s\n", PW, PH, body);
    fclose(f);
    snprintf(args, sizeof args, "+Iscene.pov +Oscene.exr +FE +W%d +H%d -A", PW, PH);
    rc = povray_run(tmpdir, args);
    if (!CHECK_INT(rc, 0)) printf("%s: povray failed, see %s/povray.log\n", name, tmpdir);
    else if (!CHECK_INT(rt_image_read_exr(exr, &img, &iw, &ih, &err), RT_IMAGE_OK)) { printf("  %s\n", err.message); img = NULL; }
    remove(pov);
    remove(exr);
    return img;
}

static float *rt_render_shape(const rt_shape *shape)
{
    rt_scene *s;
    rt_material m = rt_material_default(), g = rt_material_default();
    rt_light l = rt_light_default();
    rt_settings st = rt_settings_default();
    rt_camera_desc cd;
    rt_camera cam;
    rt_render_desc rd;
    int mat, gmat;
    float *fb = (float *)malloc(sizeof(float) * 3 * PW * PH);
    CHECK_INT(rt_scene_create(&s, NULL), RT_OK);
    st.background = rt_rgb(0.1f, 0.1f, 0.2f);
    CHECK_INT(rt_scene_set_settings(s, &st), RT_OK);
    m.pigment.color[0] = rt_rgbft_rgb(0.9f, 0.5f, 0.2f);
    m.finish.phong = 0.6f;
    m.finish.phong_size = 30;
    g.pigment.color[0] = rt_rgbft_rgb(0.8f, 0.8f, 0.7f);
    CHECK_INT(rt_scene_add_material(s, &m, &mat), RT_OK);
    CHECK_INT(rt_scene_add_material(s, &g, &gmat), RT_OK);
    CHECK_INT(rt_scene_add_plane(s, rt_vec(0, 1, 0), (rt_real)-1.3, gmat, 0, NULL), RT_OK);
    if (shape) CHECK_INT(rt_scene_add_shape(s, shape, mat, 0, NULL), RT_OK);
    l.position = rt_vec(4, 6, -5);
    CHECK_INT(rt_scene_add_light(s, &l, NULL), RT_OK);
    CHECK_INT(rt_scene_commit(s), RT_OK);
    memset(&cd, 0, sizeof cd);
    cd.location = rt_vec((rt_real)0.5, (rt_real)1.6, -4);
    cd.look_at = rt_vec(0, 0, 0);
    cd.has_look_at = 1;
    cd.right = rt_vec((rt_real)((double)PW / PH), 0, 0);
    cd.up = rt_vec(0, 1, 0);
    CHECK_INT(rt_camera_init(&cam, &cd), RT_OK);
    memset(&rd, 0, sizeof rd);
    rd.width = PW; rd.height = PH; rd.camera = &cam; rd.framebuffer = fb;
    CHECK_INT(rt_render(s, &rd), RT_OK);
    rt_scene_destroy(s);
    return fb;
}

static void test_povray(const shape_case *cases, int ncases)
{
    /* the same shapes in POV-Ray's words (the quadric, unbounded, is clipped in neither:
       only its part in view is seen) */
    static const char *const pov[] = {
        "sphere { <0.2,0.1,-0.1>, 0.9",
        "box { <0.8,0.6,0.5>, <-0.7,-0.5,-0.9>",
        "cylinder { <0,-0.8,0>, <0.3,0.8,0.1>, 0.6",
        "cylinder { <0,-0.8,0>, <0,0.8,0>, 0.6 open",
        "cone { <0,-0.8,0>, 0.9, <0.2,0.9,0>, 0.3",
        "cone { <0,-0.8,0>, 0.8, <0,0.9,0>, 0",
        "disc { <0.1,0,0>, <0.2,1,-0.3>, 1, 0.4",
        "torus { 0.8, 0.3",
        "torus { 0.3, 0.6",
        "quadric { <1,-0.5,1>, <0.3,0,0.2>, <0,0.1,0>, -0.6",
        "sphere { <0.2,0.1,-0.1>, 0.9",
        "torus { 0.8, 0.3",
        "cone { <0,-0.8,0>, 0.9, <0.2,0.9,0>, 0.3",
        "box { <0.8,0.6,0.5>, <-0.7,-0.5,-0.9>",
    };
    int i;
    float *empty = rt_render_shape(NULL);  /* the scene without the shape */
    if (!povray_needed()) {
        free(empty);
        return;
    }
    snprintf(tmpdir, sizeof tmpdir, "%s/rt_test_shapes_XXXXXX",
             getenv("TMPDIR") && getenv("TMPDIR")[0] ? getenv("TMPDIR") : "/tmp");
    if (!CHECK(mkdtemp(tmpdir) != NULL)) return;
    for (i = 0; i < ncases && i < (int)(sizeof pov / sizeof pov[0]); i++) {
        char body[1024], mtx[400] = "";
        float *a, *b;
        const shape_case *c = &cases[i];
        if (c->ref.transformed) {
            const double *m = c->shape.m;
            /* POV-Ray's matrix maps row vectors: its rows are the columns of m */
            snprintf(mtx, sizeof mtx, " matrix <%.17g,%.17g,%.17g, %.17g,%.17g,%.17g, %.17g,%.17g,%.17g, %.17g,%.17g,%.17g>",
                     m[0], m[4], m[8], m[1], m[5], m[9], m[2], m[6], m[10], m[3], m[7], m[11]);
        }
        snprintf(body, sizeof body, "%s pigment { rgb <0.9,0.5,0.2> } finish { phong 0.6 phong_size 30 }%s }\n",
                 pov[i], mtx);
        a = povray_render(c->name, body);
        b = rt_render_shape(&c->shape);
        if (a && b) {
            povray_diff df = povray_compare(a, b, PW * PH);
            double s1 = (double)df.within1 / (PW * PH), s2 = (double)df.within2 / (PW * PH);
            printf("%s against POV-Ray: %dx%d, max |rt - POV-Ray| %.3g, within 1 half step %.2f %%, within 2 %.2f %%\n",
                   c->name, PW, PH, df.max_abs, 100 * s1, 100 * s2);
            CHECK(s1 >= 0.99);
            CHECK(s2 >= 0.995);
            /* and the shape is there to compare: a good part of the image shows it */
            df = povray_compare(a, empty, PW * PH);
            CHECK((double)(PW * PH - df.within2) / (PW * PH) >= 0.05);
        }
        rt_image_free(a);
        free(b);
    }
    {
        char log[700];
        snprintf(log, sizeof log, "%s/povray.log", tmpdir);
        remove(log);
    }
    CHECK(rmdir(tmpdir) == 0);
    free(empty);
}

int main(void)
{
    static shape_case cases[16];
    int n = make_cases(cases), i;
    for (i = 0; i < n; i++) test_hits(&cases[i]);
    test_degenerate();
    test_scene(cases, n);
    test_povray(cases, n);
    return check_summary("shapes");
}
