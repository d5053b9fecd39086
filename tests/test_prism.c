/* examples/rt_shapes.h's prism (RT_SHAPE_PRISM: closed Bezier curves swept along y, linear or
   conic, as POV-Ray's prism, text and polygon) against a reference written here from the
   definition alone: the curves sampled densely (a polyline, filled even-odd) and the closest
   point of a curve found by refining the nearest sample.

   1. Random rays (from outside and inside): every hit lies on the surface (a cap inside the
      outline, or a wall on a curve between the heights), its normal points out of the solid,
      it says rightly whether the ray enters, the hits come in order, and between two hits
      the ray stays on one side (no crossing missed).
   2. The inside test agrees with the reference at random points.
   3. Asked for fewer hits, the shape gives the nearest ones (CSG asks a buffer at a time);
      a transform of a prism gives its child's hits, mapped.
   4. Degenerate inputs are rejected. */
#include "rt.h"
#include "rt_shapes.h"
#include "check.h"

#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#ifdef RT_FLOAT
#define TOL 2e-4                   /* a float point is off the surface by its rounding */
#else
#define TOL 1e-8
#endif
#define NS 400                     /* reference samples per segment */
/* make check (RT_TEST_QUICK set) asks a tenth of the rays and points: the reference is slow */
static int quick_(void) { const char *q = getenv("RT_TEST_QUICK"); return q && *q; }

static unsigned long long rng_state = 0x2545f4914f6cdd1dull;
static double rnd(void)
{
    rng_state = rng_state * 6364136223846793005ull + 1442695040888963407ull;
    return (double)(rng_state >> 11) / 9007199254740992.0;
}
static double rnd_in(double a, double b) { return a + (b - a) * rnd(); }

/* ---- the outlines under test, and their reference ---- */
typedef struct pcase {
    const char *name;
    rt_prism_seg segs[64];
    rt_prism_piece pieces[4];
    rt_prism pr;
    rt_shape shape;
    double (*poly)[2];             /* reference: NS points per segment */
} pcase;

static void bez(const rt_prism_seg *g, double s, double *p)
{
    int k;
    for (k = 0; k < 2; k++) {
        double a = g->p[0][k], b = g->p[1][k], c = g->p[2][k], d = g->p[3][k], r = 1 - s;
        if (g->degree == 1) p[k] = r * a + s * b;
        else if (g->degree == 2) p[k] = r * r * a + 2 * r * s * b + s * s * c;
        else p[k] = r * r * r * a + 3 * r * r * s * b + 3 * r * s * s * c + s * s * s * d;
    }
}

static void seg(pcase *c, int degree, const double *pts)
{
    rt_prism_seg *g = &c->segs[c->pr.nsegs++];
    int k;
    memset(g, 0, sizeof *g);
    g->degree = degree;
    for (k = 0; k <= degree; k++) { g->p[k][0] = pts[2 * k]; g->p[k][1] = pts[2 * k + 1]; }
}

/* a closed polygon (n points) of linear segments */
static void loop_linear(pcase *c, const double *pts, int n)
{
    int i;
    for (i = 0; i < n; i++) {
        double b[4] = { pts[2 * i], pts[2 * i + 1], pts[2 * ((i + 1) % n)], pts[2 * ((i + 1) % n) + 1] };
        seg(c, 1, b);
    }
}

/* an ellipse-like loop of n quadratic (degree 2) or cubic (3) segments, wobbled; dir -1
   runs it clockwise */
static void loop_curved(pcase *c, int degree, double cx, double cy, double rx, double ry, int n, int dir, double wob)
{
    int i, k;
    for (i = 0; i < n; i++) {
        double b[8];
        for (k = 0; k <= degree; k++) {
            double a = dir * 2 * 3.14159265358979 * (i + (double)k / degree) / n;
            double w = (k == 0 || k == degree) ? 1 : 1.25 + wob * ((i * 7 + k * 3) % 5 - 2) / 4.0;
            b[2 * k] = cx + rx * w * cos(a);
            b[2 * k + 1] = cy + ry * w * sin(a);
        }
        seg(c, degree, b);
    }
}

static void piece(pcase *c, int first, double h1, double h2)
{
    rt_prism_piece *q = &c->pieces[c->pr.npieces++];
    memset(q, 0, sizeof *q);
    q->first = first; q->count = c->pr.nsegs - first; q->h1 = h1; q->h2 = h2;
}

static void finish(pcase *c)
{
    int i, j;
    c->pr.segs = c->segs; c->pr.pieces = c->pieces;
    CHECK(rt_shape_prism(&c->shape, &c->pr) == RT_OK);
    c->poly = (double (*)[2])malloc(sizeof *c->poly * (size_t)c->pr.nsegs * NS);
    for (i = 0; i < c->pr.nsegs; i++)
        for (j = 0; j < NS; j++) bez(&c->segs[i], (double)j / NS, c->poly[i * NS + j]);
}

/* even-odd over a piece's polyline */
static int ref_in2(const pcase *c, const rt_prism_piece *q, double u, double v)
{
    int i, j, odd = 0;
    for (j = q->first; j < q->first + q->count; j++) {
        const rt_prism_seg *g = &c->segs[j];
        /* the curve lies in its control points' box: nothing to count outside it */
        if (v < g->lo[1] || v > g->hi[1] || u > g->hi[0]) continue;
        for (i = 0; i < NS; i++) {
            const double *a = c->poly[j * NS + i], *e = c->poly[j * NS + i + 1];
            double end[2];
            if (i + 1 == NS) { bez(g, 1, end); e = end; }
            if ((a[1] > v) != (e[1] > v) && u < a[0] + (v - a[1]) * (e[0] - a[0]) / (e[1] - a[1])) odd ^= 1;
        }
    }
    return odd;
}

/* distance from (u, v) to the piece's curves: on each segment near enough, the nearest
   sample refined by a golden-section search */
static double ref_dist2(const pcase *c, const rt_prism_piece *q, double u, double v, double *tangent)
{
    int j, i, it;
    double bd = 1e300, p[2], p2[2];
    for (j = q->first; j < q->first + q->count; j++) {
        const rt_prism_seg *g = &c->segs[j];
        double ex = u < g->lo[0] ? g->lo[0] - u : u > g->hi[0] ? u - g->hi[0] : 0;
        double ey = v < g->lo[1] ? g->lo[1] - v : v > g->hi[1] ? v - g->hi[1] : 0, sd = 1e300, lo, hi, d;
        int best = 0;
        if (ex * ex + ey * ey > bd * bd) continue;
        for (i = 0; i < NS; i++) {
            double du = c->poly[j * NS + i][0] - u, dv = c->poly[j * NS + i][1] - v;
            if (du * du + dv * dv < sd) { sd = du * du + dv * dv; best = i; }
        }
        lo = (best - 1.0) / NS; hi = (best + 1.0) / NS;
        if (lo < 0) lo = 0;
        if (hi > 1) hi = 1;
        for (it = 0; it < 100; it++) {
            double m1 = lo + (hi - lo) * 0.381966, m2 = lo + (hi - lo) * 0.618034, d1, d2;
            bez(g, m1, p); bez(g, m2, p2);
            d1 = (p[0] - u) * (p[0] - u) + (p[1] - v) * (p[1] - v);
            d2 = (p2[0] - u) * (p2[0] - u) + (p2[1] - v) * (p2[1] - v);
            if (d1 < d2) hi = m2; else lo = m1;
        }
        bez(g, 0.5 * (lo + hi), p);
        d = sqrt((p[0] - u) * (p[0] - u) + (p[1] - v) * (p[1] - v));
        if (d < bd) {
            bd = d;
            if (tangent) {
                double s = 0.5 * (lo + hi), e = 1e-6;
                bez(g, s + e > 1 ? 1 : s + e, p2);
                bez(g, s - e < 0 ? 0 : s - e, tangent);
                tangent[0] = p2[0] - tangent[0]; tangent[1] = p2[1] - tangent[1];
            }
        }
    }
    return bd;
}

/* the 2-D point of a 3-D one in a piece's plane (conic: scaled to y = 1) */
static void to2(const pcase *c, const double *p, double *u, double *v)
{
    *u = p[0]; *v = p[2];
    if (c->pr.conic) { *u /= p[1]; *v /= p[1]; }
}

static int ref_inside(const pcase *c, const double *p)
{
    int i;
    for (i = 0; i < c->pr.npieces; i++) {
        const rt_prism_piece *q = &c->pieces[i];
        double u, v;
        if (q->h1 == q->h2 || !(p[1] >= q->h1 && p[1] <= q->h2)) continue;
        if (c->pr.conic && !(p[1] > 0)) continue;
        to2(c, p, &u, &v);
        if (ref_in2(c, q, u, v)) return 1;
    }
    return 0;
}

/* how far p is from the surface, in the units of the shape (0: on it); sets the piece */
static double ref_surface(const pcase *c, const double *p, int *cap, int *which, double *tangent)
{
    int i;
    double best = 1e300;
    for (i = 0; i < c->pr.npieces; i++) {
        const rt_prism_piece *q = &c->pieces[i];
        double u, v, d, t[2];
        to2(c, p, &u, &v);
        if (!c->pr.open) {
            int k;
            for (k = 0; k < 2; k++) {
                double h = k ? q->h2 : q->h1;
                d = fabs(p[1] - h);
                if (d < best && ref_in2(c, q, c->pr.conic ? p[0] / h : p[0], c->pr.conic ? p[2] / h : p[2])) {
                    best = d; *cap = 1; *which = i;
                }
            }
        }
        if (q->h1 < q->h2 && p[1] >= q->h1 - TOL && p[1] <= q->h2 + TOL) {
            d = ref_dist2(c, q, u, v, t) * (c->pr.conic ? fabs(p[1]) : 1);
            if (d < best) { best = d; *cap = 0; *which = i; if (tangent) { tangent[0] = t[0]; tangent[1] = t[1]; } }
        }
    }
    return best;
}

/* near an edge of the solid (a cap's rim, or a curve's corner) a normal means little */
static int near_edge(const pcase *c, const double *p)
{
    int i, j;
    for (i = 0; i < c->pr.npieces; i++) {
        const rt_prism_piece *q = &c->pieces[i];
        double u, v;
        to2(c, p, &u, &v);
        if ((fabs(p[1] - q->h1) < 1e-4 || fabs(p[1] - q->h2) < 1e-4) && ref_dist2(c, q, u, v, NULL) < 1e-4) return 1;
        for (j = q->first; j < q->first + q->count; j++) {
            double e[2];
            bez(&c->segs[j], 0, e);
            if (fabs(e[0] - u) < 1e-4 && fabs(e[1] - v) < 1e-4) return 1;
        }
    }
    return 0;
}

static int make_cases(pcase *c)
{
    static const double ring[] = { -1, -1, 1, -1, 1, 1, -1, 1 };
    static const double hole[] = { -0.5, -0.5, 0.5, -0.5, 0, 0.5 };
    static const double tri[] = { 1.2, 0, 1.8, 0, 1.5, 0.8 };
    int n = 0, k;
    /* linear, three loops (a square ring with a triangular hole, a triangle beside it) */
    for (k = 0; k < 2; k++) {
        pcase *p = &c[n++];
        p->name = k ? "linear, conic sweep" : "linear, linear sweep";
        loop_linear(p, ring, 4); loop_linear(p, hole, 3); loop_linear(p, tri, 3);
        p->pr.conic = k;
        piece(p, 0, k ? 0.3 : -0.4, 1);
    }
    /* a glyph-like O of quadratic segments: the hole runs either way */
    for (k = 0; k < 2; k++) {
        pcase *p = &c[n++];
        p->name = k ? "quadratic O, hole the same way round" : "quadratic O, hole the other way round";
        loop_curved(p, 2, 0, 0, 1, 1.3, 8, 1, 0.3);
        loop_curved(p, 2, 0.1, 0, 0.5, 0.8, 6, k ? 1 : -1, 0.2);
        piece(p, 0, 0, 0.25);
    }
    /* cubic loops, conic and open */
    {
        pcase *p = &c[n++];
        p->name = "cubic, conic sweep";
        loop_curved(p, 3, 0, 0, 1.1, 0.8, 5, 1, 0.5);
        loop_curved(p, 3, 1.4, 1.2, 0.4, 0.3, 3, -1, 0.1);
        p->pr.conic = 1;
        piece(p, 0, 0.4, 1.1);
    }
    {
        pcase *p = &c[n++];
        p->name = "cubic, open";
        loop_curved(p, 3, 0, 0, 1.1, 0.8, 5, 1, 0.5);
        p->pr.open = 1;
        piece(p, 0, -0.5, 0.6);
    }
    /* two glyphs (pieces) at different depths, side by side */
    {
        pcase *p = &c[n++];
        p->name = "two pieces";
        loop_curved(p, 2, -0.8, 0, 0.6, 1, 6, 1, 0.3);
        loop_curved(p, 2, -0.8, 0, 0.3, 0.5, 4, -1, 0.1);
        piece(p, 0, 0, 0.3);
        loop_curved(p, 2, 0.9, 0.2, 0.6, 0.7, 5, -1, 0.2);
        piece(p, p->pr.nsegs - 5, 0.5, 1.2);
    }
    /* flat: a polygon with a hole */
    {
        pcase *p = &c[n++];
        p->name = "flat (a polygon)";
        loop_linear(p, ring, 4); loop_linear(p, hole, 3);
        piece(p, 0, 0.2, 0.2);
    }
    for (k = 0; k < n; k++) finish(&c[k]);
    return n;
}

static void random_ray(rt_ray *r, double *o, double *d, int from_inside)
{
    int k;
    double tgt[3];
    for (k = 0; k < 3; k++) { o[k] = rnd_in(-3, 3); tgt[k] = rnd_in(-1.5, 1.5); }
    tgt[1] = rnd_in(-0.6, 1.3);
    if (from_inside) for (k = 0; k < 3; k++) o[k] = tgt[k] + rnd_in(-0.3, 0.3);
    for (k = 0; k < 3; k++) d[k] = tgt[k] - o[k];
    r->org = rt_vec((rt_real)o[0], (rt_real)o[1], (rt_real)o[2]);
    r->dir = rt_vec((rt_real)d[0], (rt_real)d[1], (rt_real)d[2]);
    o[0] = r->org.x; o[1] = r->org.y; o[2] = r->org.z;
    d[0] = r->dir.x; d[1] = r->dir.y; d[2] = r->dir.z;
    r->tmin = 0; r->tmax = 4;
}

/* 1 */
static void test_hits(pcase *c)
{
    int ray, hits = 0, rays_hit = 0, bad_surf = 0, bad_norm = 0, bad_enter = 0, bad_order = 0, bad_gap = 0;
    int flat = c->pieces[0].h1 == c->pieces[0].h2;
    double worst = 0;
    int nrays = quick_() ? 300 : 3000;
    for (ray = 0; ray < nrays; ray++) {
        double o[3], d[3], dl;
        rt_ray r;
        rt_user_hit h[64];
        int n, i, k;
        random_ray(&r, o, d, ray % 4 == 0);
        dl = sqrt(d[0] * d[0] + d[1] * d[1] + d[2] * d[2]);
        n = rt_shape_intersect(&c->shape, &r, h, 64);
        rays_hit += n > 0;
        hits += n;
        for (i = 0; i < n; i++) {
            double p[3] = { h[i].p.x, h[i].p.y, h[i].p.z }, nn[3] = { h[i].n.x, h[i].n.y, h[i].n.z }, t2[2] = {0, 0};
            double on[3], f, a[3], b[3], eps = 1e-5;
            int cap = 0, which = 0;
            for (k = 0; k < 3; k++) on[k] = o[k] + (double)h[i].t * d[k];
            f = ref_surface(c, p, &cap, &which, t2);
            if (f > worst) worst = f;
            if (!(f <= TOL * 10)) { bad_surf++; if (getenv("DBG")) printf("  surf %.9g at (%.9g %.9g %.9g) t %.9g cap %d n (%.4g %.4g %.4g) ent %d ray o (%.6g %.6g %.6g) d (%.6g %.6g %.6g)\n", f, p[0], p[1], p[2], (double)h[i].t, cap, nn[0], nn[1], nn[2], h[i].entering, o[0], o[1], o[2], d[0], d[1], d[2]); }
            for (k = 0; k < 3; k++) if (!(fabs(on[k] - p[k]) <= TOL * 10 * (1 + fabs(p[k])))) { bad_surf++; break; }
            if (i > 0 && !(h[i].t >= h[i - 1].t)) bad_order++;
            if (!(h[i].t > r.tmin && h[i].t <= r.tmax)) bad_order++;
            if (near_edge(c, p)) continue;
            if (flat) {
                if (!(fabs(nn[1]) > 0.999999) || (nn[1] * d[1] > 0)) bad_norm++;
                continue;
            }
            /* the normal: across the surface, out of the solid */
            if (cap) { if (!(fabs(nn[1]) > 0.999999)) bad_norm++; }
            else {
                double tl = sqrt(t2[0] * t2[0] + t2[1] * t2[1]);
                double across = c->pr.conic ? fabs(nn[0] * t2[0] + nn[2] * t2[1]) / tl
                                            : fabs(nn[0] * t2[0] + nn[2] * t2[1]) / tl + fabs(nn[1]);
                if (!(across < 1e-4)) bad_norm++;
                if (c->pr.conic) {
                    double u, v;
                    to2(c, p, &u, &v);
                    if (!(fabs(nn[0] * u + nn[1] + nn[2] * v) < 1e-4 * (1 + fabs(u) + fabs(v)))) bad_norm++;
                }
            }
            for (k = 0; k < 3; k++) { a[k] = p[k] + eps * nn[k]; b[k] = p[k] - eps * nn[k]; }
            if (ref_inside(c, a) || !ref_inside(c, b)) bad_norm++;
            /* entering: inside a little after the hit, by the reference (whose polyline is
               off the curve by up to 1e-6, so the step is well past that) */
            {
                double nd = fabs(nn[0] * d[0] + nn[1] * d[1] + nn[2] * d[2]) / dl, step;
                if (nd < 0.05) continue;
                step = 1e-4 / nd;
                if (i + 1 < n && step > 0.5 * (double)(h[i + 1].t - h[i].t) * dl) step = 0.5 * (double)(h[i + 1].t - h[i].t) * dl;
                for (k = 0; k < 3; k++) a[k] = p[k] + step * d[k] / dl;
                if (h[i].entering != ref_inside(c, a)) bad_enter++;
                if (h[i].entering != (nn[0] * d[0] + nn[1] * d[1] + nn[2] * d[2] < 0)) bad_enter++;
            }
        }
        /* no crossing missed: between hits the reference's inside does not change */
        if (!c->pr.open && !flat) {
            double ts[66];
            int m = 0, j;
            ts[m++] = r.tmin;
            for (i = 0; i < n; i++) ts[m++] = h[i].t;
            ts[m++] = r.tmax;
            for (i = 0; i + 1 < m; i++) {
                int first = -1;
                for (j = 1; j < 32; j++) {
                    double t = ts[i] + (ts[i + 1] - ts[i]) * j / 32.0, p[3];
                    int in, cap, which;
                    for (k = 0; k < 3; k++) p[k] = o[k] + t * d[k];
                    if (ref_surface(c, p, &cap, &which, NULL) < 1e-5) continue;
                    in = ref_inside(c, p);
                    if (first < 0) first = in;
                    else if (in != first) { bad_gap++; break; }
                }
            }
        }
    }
    printf("%s: %d of %d rays hit, %d hits; worst distance from the surface %.3g\n", c->name, rays_hit, nrays, hits, worst);
    CHECK(rays_hit > nrays / 10);
    CHECK_INT(bad_surf, 0);
    CHECK_INT(bad_norm, 0);
    CHECK_INT(bad_order, 0);
    CHECK_INT(bad_enter, 0);
    CHECK_INT(bad_gap, 0);
}

/* 2 */
static void test_inside(pcase *c)
{
    int i, bad = 0, in = 0, judged = 0;
    int npts = quick_() ? 2000 : 20000;
    for (i = 0; i < npts; i++) {
        double p[3];
        int cap, which;
        rt_vec3 pr;
        p[0] = rnd_in(-2, 2); p[1] = rnd_in(-0.6, 1.3); p[2] = rnd_in(-2, 2);
        pr = rt_vec((rt_real)p[0], (rt_real)p[1], (rt_real)p[2]);
        p[0] = pr.x; p[1] = pr.y; p[2] = pr.z;
        if (ref_surface(c, p, &cap, &which, NULL) < 1e-5) continue;
        judged++;
        in += ref_inside(c, p);
        if (rt_shape_inside(&c->shape, pr) != ref_inside(c, p)) bad++;
    }
    printf("%s: %d points judged, %d inside\n", c->name, judged, in);
    if (c->pieces[0].h1 < c->pieces[0].h2) CHECK(in > npts / 100);
    CHECK_INT(bad, 0);
}

/* 3 */
static void test_nearest(pcase *c)
{
    int ray, bad = 0, bad_xf = 0, many = 0;
    rt_shape xf;
    rt_real m[12] = { 0.9f, -0.3f, 0.2f, 0.5f,   0.4f, 1.2f, 0, -0.2f,   0, 0.3f, 0.7f, 1 };
    double inv[12];
    CHECK(rt_shape_transform(&xf, &c->shape, m) == RT_OK);
    memcpy(inv, xf.inv, sizeof inv);
    for (ray = 0; ray < 1000; ray++) {
        double o[3], d[3];
        rt_ray r, ob;
        rt_user_hit all[64], few[64], w[64];
        int n, k, i, j, nw;
        random_ray(&r, o, d, 0);
        n = rt_shape_intersect(&c->shape, &r, all, 64);
        many += n > 4;
        for (k = 1; k <= n; k++) {
            int got = rt_shape_intersect(&c->shape, &r, few, k);
            if (got != k) { bad++; continue; }
            for (i = 0; i < k; i++) if (few[i].t != all[i].t) { bad++; break; }
        }
        /* the same ray in world space: the transform of the shape has the same hits */
        ob.org = rt_vec((rt_real)(m[0] * o[0] + m[1] * o[1] + m[2] * o[2] + m[3]),
                        (rt_real)(m[4] * o[0] + m[5] * o[1] + m[6] * o[2] + m[7]),
                        (rt_real)(m[8] * o[0] + m[9] * o[1] + m[10] * o[2] + m[11]));
        ob.dir = rt_vec((rt_real)(m[0] * d[0] + m[1] * d[1] + m[2] * d[2]), (rt_real)(m[4] * d[0] + m[5] * d[1] + m[6] * d[2]),
                        (rt_real)(m[8] * d[0] + m[9] * d[1] + m[10] * d[2]));
        ob.tmin = r.tmin; ob.tmax = r.tmax;
        nw = rt_shape_intersect(&xf, &ob, w, 64);
        /* rounding may move a hit at the ends of the ray's stretch in or out */
        if (nw != n) { if (abs(nw - n) > 1) bad_xf++; continue; }
        for (i = 0; i < n; i++) {
            double q[3] = { all[i].p.x, all[i].p.y, all[i].p.z }, wp[3], e = 0;
            for (j = 0; j < 3; j++) wp[j] = m[4 * j] * q[0] + m[4 * j + 1] * q[1] + m[4 * j + 2] * q[2] + m[4 * j + 3];
            for (j = 0; j < 3; j++) e += fabs(wp[j] - (j == 0 ? w[i].p.x : j == 1 ? w[i].p.y : w[i].p.z));
            if (!(e < 1e-3 + TOL * 100) || w[i].entering != all[i].entering || !(fabs(w[i].t - all[i].t) < 1e-4)) { bad_xf++; break; }
        }
    }
    printf("%s: %d rays with more than 4 hits\n", c->name, many);
    CHECK_INT(bad, 0);
    CHECK_INT(bad_xf, 0);
}

/* 4 */
static void test_degenerate(void)
{
    rt_prism_seg g[2];
    rt_prism_piece q;
    rt_prism pr;
    rt_shape s;
    memset(g, 0, sizeof g);
    memset(&q, 0, sizeof q);
    memset(&pr, 0, sizeof pr);
    g[0].degree = 1; g[0].p[1][0] = 1;
    g[1].degree = 1; g[1].p[0][0] = 1;
    q.first = 0; q.count = 2; q.h1 = 0; q.h2 = 1;
    pr.segs = g; pr.pieces = &q; pr.nsegs = 2; pr.npieces = 1;
    CHECK(rt_shape_prism(&s, &pr) == RT_OK);
    g[0].degree = 4;
    CHECK(rt_shape_prism(&s, &pr) == RT_ERROR_DEGENERATE && s.type == RT_SHAPE_NONE);
    g[0].degree = 1; q.count = 3;
    CHECK(rt_shape_prism(&s, &pr) == RT_ERROR_DEGENERATE);
    q.count = 2; q.h1 = 2;
    CHECK(rt_shape_prism(&s, &pr) == RT_ERROR_DEGENERATE);
    q.h1 = 1; pr.conic = 1;
    CHECK(rt_shape_prism(&s, &pr) == RT_ERROR_DEGENERATE);
    q.h1 = 0; pr.conic = 0; g[1].p[1][1] = NAN;
    CHECK(rt_shape_prism(&s, &pr) == RT_ERROR_DEGENERATE);
    CHECK(rt_shape_prism(NULL, &pr) == RT_ERROR_INVALID_ARGUMENT);
}

static pcase cases[8];
static int ncases;

static void test_all_hits(void) { int i; for (i = 0; i < ncases; i++) { check_case("%s", cases[i].name); test_hits(&cases[i]); } }
static void test_all_inside(void) { int i; for (i = 0; i < ncases; i++) { check_case("%s", cases[i].name); test_inside(&cases[i]); } }
static void test_all_nearest(void) { int i; for (i = 0; i < ncases; i++) { check_case("%s", cases[i].name); test_nearest(&cases[i]); } }

int main(int argc, char **argv)
{
    int i;
    check_init(argc, argv);
    ncases = make_cases(cases);
    RUN(test_all_hits);
    RUN(test_all_inside);
    RUN(test_all_nearest);
    RUN(test_degenerate);
    for (i = 0; i < ncases; i++) free(cases[i].poly);
    return check_summary("prism");
}
