/* The superellipsoid and the sphere sweep of examples/rt_shapes.h, ray by ray.

   The references are written here from POV-Ray's definitions alone:
   superellipsoid (|x|^(2/e) + |y|^(2/e))^(e/n) + |z|^(2/n) = 1, inside where less; a sphere
   sweep, the union of the spheres whose centre and radius follow the spline (linear,
   Catmull-Rom, uniform cubic B-spline), its distance estimated over densely sampled spheres.
   1. Along random rays: each hit is on the surface, with the reference normal (for the
      superellipsoid), hits are in order and alternate entering and leaving, and between two
      hits rt_shape_inside is constant and agrees; a dense march along the ray finds no
      sign change that the hits lack (no root missed).
   2. Stiff: exponents near 0 (a box) and large (pinched to the axes), rays grazing a
      superellipsoid <1, 1> (the unit sphere) just inside and just outside its silhouette,
      and sweeps with coincident points and with every point the same (one sphere).
   3. Secondary rays from hits (rt_offset_origin) do not find their surface again.
   4. Invalid input. */
#include "rt.h"
#include "rt_shapes.h"
#include "check.h"
#define RNG_SEED 0x2545f4914f6cdd1dull
#include "shapes_ref.h"

#include <math.h>
#include <stdio.h>
#include <string.h>

#ifdef RT_FLOAT
#define SURF_TOL 2e-3
#define NORMAL_TOL 2e-2
#else
#define SURF_TOL 1e-7
#define NORMAL_TOL 1e-5
#endif

static int quick(void) { return getenv("RT_TEST_QUICK") != NULL; }

/* ---- references ---- */
/* the sum of powers scaled by the larger, as |x|^(2/e) underflows for small e */
static double se_f(double e, double n, const double p[3])
{
    double m = fabs(p[0]) > fabs(p[1]) ? fabs(p[0]) : fabs(p[1]), k = fabs(p[0]) > fabs(p[1]) ? fabs(p[1]) : fabs(p[0]);
    double xy = m > 0 ? pow(m, 2 / n) * pow(1 + pow(k / m, 2 / e), e / n) : 0;
    return xy + pow(fabs(p[2]), 2 / n) - 1;
}

static void spline_at(int spline, const double *pts, int i, double s, double out[4])
{
    int k;
    for (k = 0; k < 4; k++) {
        const double *P = pts + 4 * i + k;
        double p0 = P[0], p1 = P[4], p2, p3;
        if (spline == RT_SWEEP_LINEAR) { out[k] = p0 + s * (p1 - p0); continue; }
        p2 = P[8]; p3 = P[12];
        if (spline == RT_SWEEP_CUBIC) {
            double s2 = s * s, s3 = s2 * s;
            out[k] = 0.5 * (2 * p1 + (p2 - p0) * s + (2 * p0 - 5 * p1 + 4 * p2 - p3) * s2 + (-p0 + 3 * p1 - 3 * p2 + p3) * s3);
        } else {
            double u = 1 - s;
            out[k] = (u * u * u * p0 + (3 * s * s * s - 6 * s * s + 4) * p1 + (-3 * s * s * s + 3 * s * s + 3 * s + 1) * p2 + s * s * s * p3) / 6;
        }
    }
}

#define SAMPLES 4000
/* the least of |p - c| - |r| over densely sampled spheres of the sweep */
static double sweep_dist(int spline, const double *pts, int nseg, const double p[3])
{
    double best = 1e300;
    int i, j;
    for (i = 0; i < nseg; i++)
        for (j = 0; j <= SAMPLES; j++) {
            double c[4], d;
            spline_at(spline, pts, i, (double)j / SAMPLES, c);
            d = sqrt((p[0] - c[0]) * (p[0] - c[0]) + (p[1] - c[1]) * (p[1] - c[1]) + (p[2] - c[2]) * (p[2] - c[2])) - fabs(c[3]);
            if (d < best) best = d;
        }
    return best;
}

static void at(const rt_ray *r, double t, double p[3])
{
    p[0] = r->org.x + t * r->dir.x; p[1] = r->org.y + t * r->dir.y; p[2] = r->org.z + t * r->dir.z;
}

static int inside_at(const rt_shape *s, const rt_ray *r, double t)
{
    double p[3];
    at(r, t, p);
    return rt_shape_inside(s, rt_vec((rt_real)p[0], (rt_real)p[1], (rt_real)p[2]));
}

/* hits in order, alternating, inside constant between them, and a march finding no crossing
   the hits lack; returns the number of hits */
static int check_ray(const rt_shape *s, const rt_ray *r, rt_user_hit *h, int *bad)
{
    int n = rt_shape_intersect(s, r, h, 64), i, k, steps = 400;
    double t0 = 0.01, t1 = 20;
    for (i = 1; i < n; i++) {
        if (!(h[i].t >= h[i - 1].t)) (*bad)++;
        if (h[i].entering == h[i - 1].entering && h[i].t - h[i - 1].t > 1e-6) (*bad)++;
    }
    for (i = 0; i + 1 < n; i++) {
        double a = h[i].t, b = h[i + 1].t;
        if (b - a < 1e-4) continue;
        if (inside_at(s, r, 0.5 * (a + b)) != h[i].entering) (*bad)++;
    }
    /* the march: a change of inside between two samples needs a hit between them */
    for (k = 0; k < steps; k++) {
        double a = t0 + (t1 - t0) * k / steps, b = t0 + (t1 - t0) * (k + 1) / steps;
        if (inside_at(s, r, a) != inside_at(s, r, b)) {
            int found = 0;
            for (i = 0; i < n; i++) if (h[i].t >= a - 1e-6 && h[i].t <= b + 1e-6) found = 1;
            if (!found) (*bad)++;
        }
    }
    return n;
}

static rt_ray random_ray(double spread)
{
    rt_ray r;
    double th = rnd_in(0, 6.283185307179586), ph = acos(rnd_in(-1, 1)), R = 6;
    rt_vec3 o = rt_vec((rt_real)(R * sin(ph) * cos(th)), (rt_real)(R * cos(ph)), (rt_real)(R * sin(ph) * sin(th)));
    rt_vec3 tgt = rt_vec((rt_real)rnd_in(-spread, spread), (rt_real)rnd_in(-spread, spread), (rt_real)rnd_in(-spread, spread));
    r.org = o;
    r.dir = rt_vec(tgt.x - o.x, tgt.y - o.y, tgt.z - o.z);
    {
        double l = sqrt((double)r.dir.x * r.dir.x + (double)r.dir.y * r.dir.y + (double)r.dir.z * r.dir.z) / 2;
        r.dir = rt_vec((rt_real)(r.dir.x / l), (rt_real)(r.dir.y / l), (rt_real)(r.dir.z / l));  /* |d| = 2 */
    }
    r.tmin = 0; r.tmax = 1e30f;
    return r;
}

/* a ray from the sphere of radius 6 to a point near one of the axes */
static rt_ray axis_ray(void)
{
    rt_ray r = random_ray(0.01);
    double tgt[3], l;
    int k = (int)(rnd() * 3) % 3;
    tgt[0] = rnd_in(-0.01, 0.01); tgt[1] = rnd_in(-0.01, 0.01); tgt[2] = rnd_in(-0.01, 0.01);
    tgt[k] = rnd_in(-0.9, 0.9);
    r.dir = rt_vec((rt_real)(tgt[0] - r.org.x), (rt_real)(tgt[1] - r.org.y), (rt_real)(tgt[2] - r.org.z));
    l = sqrt((double)r.dir.x * r.dir.x + (double)r.dir.y * r.dir.y + (double)r.dir.z * r.dir.z) / 2;
    r.dir = rt_vec((rt_real)(r.dir.x / l), (rt_real)(r.dir.y / l), (rt_real)(r.dir.z / l));
    return r;
}

/* the surface within tol of p, witnessed by a sign change of the reference between p and a
   point a step tol along an axis or on a plane x = 0, y = 0 or z = 0 nearer than tol: on a
   cusp (such a plane, with 2/e or 2/n below 1) the reference's slope is unbounded and its
   difference quotient says nothing about the distance */
static int sign_change_near(double e, double n, const double p[3], double tol)
{
    double f = se_f(e, n, p), q[3];
    int j, k;
    if (f == 0) return 1;
    for (j = 0; j < 3; j++)
        for (k = -1; k <= 1; k++) {
            memcpy(q, p, sizeof q);
            if (k == 0) {
                if (!(fabs(p[j]) < tol)) continue;
                q[j] = 0;
            } else
                q[j] += k * tol;
            if ((se_f(e, n, q) < 0) != (f < 0)) return 1;
        }
    return 0;
}

/* ---- 1, 2: superellipsoid ---- */
static void test_superellipsoid_rays(void)
{
    /* convex, mildly and strongly pinched (e or n well above 2: needle-thin cusps along the
       axes and planes, where one piece of the ray can hold several dips); rays at those are
       aimed near the axes (through the needles) one in two */
    static const double en[][2] = { { 1, 1 }, { 0.3, 0.6 }, { 0.1, 0.1 }, { 2, 0.5 }, { 0.5, 2 }, { 2.5, 2.5 },
                                    { 0.02, 0.03 }, { 0.01, 1 }, { 2, 2 }, { 3, 0.4 }, { 5, 5 }, { 8, 0.2 } };
    size_t c;
    int rays = quick() ? 100 : 1000;
    for (c = 0; c < sizeof en / sizeof *en; c++) {
        rt_shape s;
        int i, bad = 0, off = 0, nbad = 0, hits = 0;
        double e = en[c][0], n = en[c][1];
        check_case("superellipsoid <%g, %g>", e, n);
        if (!CHECK(rt_shape_superellipsoid(&s, e, n) == RT_OK)) continue;
        for (i = 0; i < rays; i++) {
            rt_ray r = (e > 2.5 || n > 2.5) && (i & 1) ? axis_ray() : random_ray(1.2);
            rt_user_hit h[64];
            int k, nh = check_ray(&s, &r, h, &bad);
            hits += nh;
            for (k = 0; k < nh; k++) {
                double p[3] = { h[k].p.x, h[k].p.y, h[k].p.z }, g[3], q[3], gl, dot;
                double eps = 1e-6;
                int j;
                /* on the surface: the reference function's level, as a distance */
                for (j = 0; j < 3; j++) {
                    memcpy(q, p, sizeof q); q[j] += eps;
                    g[j] = se_f(e, n, q);
                    q[j] -= 2 * eps;
                    g[j] = (g[j] - se_f(e, n, q)) / (2 * eps);
                }
                gl = sqrt(g[0] * g[0] + g[1] * g[1] + g[2] * g[2]);
                if (!(gl > 0) || !isfinite(gl)) continue;
                if (!(fabs(se_f(e, n, p)) / gl < SURF_TOL * 10) && !sign_change_near(e, n, p, SURF_TOL * 10)) off++;
                /* the normal, where the surface is smooth enough for a difference quotient */
                if (fabs(p[0]) > 0.02 && fabs(p[1]) > 0.02 && fabs(p[2]) > 0.02 && gl < 1e3 && e >= 0.3 && n >= 0.3 && e <= 3 && n <= 3) {
                    dot = (g[0] * h[k].n.x + g[1] * h[k].n.y + g[2] * h[k].n.z) / gl;
                    if (!(dot > 1 - NORMAL_TOL * 100)) nbad++;
                }
            }
        }
        CHECK(hits > rays / 4);
        if (!CHECK(bad == 0)) check_note("%d order, inside or missed-root faults", bad);
        if (!CHECK(off == 0)) check_note("%d hits off the surface", off);
        if (!CHECK(nbad == 0)) check_note("%d normals off the reference", nbad);
    }
}

static void test_superellipsoid_grazing(void)
{
    rt_shape s;
    int k;
    check_case("superellipsoid <1, 1> grazing");
    CHECK(rt_shape_superellipsoid(&s, 1, 1) == RT_OK);
    for (k = 0; k < 2; k++) {
        rt_ray r;
        rt_user_hit h[8];
        double y = k ? 1 + 1e-7 : 1 - 1e-7;
        int n;
        r.org = rt_vec(-3, (rt_real)y, 0.2f); r.dir = rt_vec(1, 0, 0); r.tmin = 0; r.tmax = 100;
        n = rt_shape_intersect(&s, &r, h, 8);
        /* y^2 + z^2 > 1 misses; just inside, two hits around x = 0 */
        if (y * y + 0.04 > 1) { if (!CHECK(n == 0)) check_note("%d hits just outside", n); }
        else if (CHECK(n == 2)) CHECK(h[0].entering && !h[1].entering && h[0].t < 3 && h[1].t > 3);
    }
    /* a box-like one, a ray along its face just inside and just outside */
    CHECK(rt_shape_superellipsoid(&s, 0.01, 0.01) == RT_OK);
    {
        rt_ray r;
        rt_user_hit h[8];
        r.org = rt_vec(-3, 0.3f, 0.9f); r.dir = rt_vec(1, 0, 0); r.tmin = 0; r.tmax = 100;
        CHECK(rt_shape_intersect(&s, &r, h, 8) == 2 && fabs(h[0].t - 2) < 1e-3 && fabs(h[1].t - 4) < 1e-3);
        r.org = rt_vec(-3, 0.3f, 1.001f);
        CHECK(rt_shape_intersect(&s, &r, h, 8) == 0);
    }
}

/* ---- 1, 2: sphere sweeps ---- */
static void sweep_case(const char *label, int spline, const double *pts, int np, int rays)
{
    rt_shape s;
    rt_sweep sw;
    rt_sweep_seg segs[16];
    int i, bad = 0, off = 0, hits = 0, nseg = rt_sweep_segments(spline, np);
    check_case("sweep %s", label);
    sw.segs = segs;
    if (!CHECK(nseg >= 1 && nseg <= 16 && rt_shape_sphere_sweep(&s, &sw, spline, pts, np) == RT_OK)) return;
    for (i = 0; i < rays; i++) {
        rt_ray r = random_ray(1.5);
        rt_user_hit h[64];
        int k, nh = check_ray(&s, &r, h, &bad);
        hits += nh;
        for (k = 0; k < nh && k < 4; k++) {
            double p[3] = { h[k].p.x, h[k].p.y, h[k].p.z };
            /* the sampled spheres are within (1 / SAMPLES)^2-ish of the true envelope */
            if (!(fabs(sweep_dist(spline, pts, nseg, p)) < 2e-4)) off++;
        }
    }
    CHECK(hits > rays / 10);
    if (!CHECK(bad == 0)) check_note("%d order, inside or missed-root faults", bad);
    if (!CHECK(off == 0)) check_note("%d hits off the surface", off);
}

static void test_sweeps(void)
{
    static const double pts[] = { -2, 0, 0, 0.1,   -1.5, -0.5, 0, 0.3,   -0.5, 0.9, 0.3, 0.6,   0.6, -0.6, -0.4, 0.2,
                                  1.4, 0.7, 0.2, 0.5,   2, 0, 0, 0.1 };
    static const double same[] = { -1, 0, 0, 0.4,   -1, 0, 0, 0.4,   0, 0.5, 0, 0.3,   0, 0.5, 0, 0.6,   1, 0, 0.5, 0.3 };
    static const double one[] = { 0.2, 0.1, 0, 0.7,   0.2, 0.1, 0, 0.7,   0.2, 0.1, 0, 0.7,   0.2, 0.1, 0, 0.7 };
    int rays = quick() ? 30 : 200;
    sweep_case("linear", RT_SWEEP_LINEAR, pts, 6, rays);
    sweep_case("cubic_spline", RT_SWEEP_CUBIC, pts, 6, rays);
    sweep_case("b_spline", RT_SWEEP_BSPLINE, pts, 6, rays);
    sweep_case("linear, coincident points", RT_SWEEP_LINEAR, same, 5, rays);
    sweep_case("cubic_spline, coincident points", RT_SWEEP_CUBIC, same, 5, rays);
    sweep_case("b_spline, one point", RT_SWEEP_BSPLINE, one, 4, rays);
    {
        /* all one point: exactly a sphere */
        rt_shape s, ref;
        rt_sweep sw;
        rt_sweep_seg segs[4];
        int i, worse = 0;
        check_case("sweep of one point is a sphere");
        sw.segs = segs;
        CHECK(rt_shape_sphere_sweep(&s, &sw, RT_SWEEP_LINEAR, one, 4) == RT_OK);
        CHECK(rt_shape_sphere(&ref, rt_vec(0.2f, 0.1f, 0), 0.7f) == RT_OK);
        for (i = 0; i < 500; i++) {
            rt_ray r = random_ray(1);
            rt_user_hit a[8], b[8];
            int na = rt_shape_intersect(&s, &r, a, 8), nb = rt_shape_intersect(&ref, &r, b, 8), k;
            if (na != nb) { worse++; continue; }
            for (k = 0; k < na; k++) if (!(fabs(a[k].t - b[k].t) < 1e-5)) worse++;
        }
        CHECK(worse == 0);
    }
}

/* ---- 3: secondary rays ---- */
static void test_no_self_hits(void)
{
    static const double pts[] = { -1.5, -0.5, 0, 0.3,   -0.5, 0.6, 0.3, 0.5,   0.6, -0.2, -0.4, 0.2,   1.4, 0.7, 0.2, 0.4 };
    rt_shape sh[3];
    rt_sweep sw;
    rt_sweep_seg segs[4];
    int j, self = 0, tried = 0;
    check_case("secondary rays leave the surface");
    sw.segs = segs;
    CHECK(rt_shape_superellipsoid(&sh[0], 0.2, 0.5) == RT_OK);
    CHECK(rt_shape_superellipsoid(&sh[1], 2.5, 1) == RT_OK);
    CHECK(rt_shape_sphere_sweep(&sh[2], &sw, RT_SWEEP_CUBIC, pts, 4) == RT_OK);
    for (j = 0; j < 3; j++) {
        rt_scene *sc = NULL;
        rt_context ctx;
        rt_render_desc rd;
        rt_material m = rt_material_default();
        int i, mat;
        if (!CHECK(rt_scene_create(&sc, NULL) == RT_OK)) return;
        CHECK(rt_scene_add_material(sc, &m, &mat) == RT_OK);
        CHECK(rt_scene_add_shape(sc, &sh[j], mat, 0, NULL) == RT_OK);
        CHECK(rt_scene_commit(sc) == RT_OK);
        memset(&rd, 0, sizeof rd);
        rd.width = rd.height = 1;
        rt_context_init(&ctx, sc, &rd);
        for (i = 0; i < (quick() ? 100 : 1000); i++) {
            rt_ray r = random_ray(1);
            rt_hit h, h2;
            if (!rt_intersect(&ctx, &r, &h)) continue;
            {
                /* leaving outward, away from a convex-enough spot: along the normal */
                rt_vec3 nn = h.n;
                if (nn.x * r.dir.x + nn.y * r.dir.y + nn.z * r.dir.z > 0) nn = rt_vec(-nn.x, -nn.y, -nn.z);
                r.org = rt_offset_origin(&h, nn);
                r.dir = nn; r.tmin = 0; r.tmax = 1e-3f;
                tried++;
                if (rt_intersect(&ctx, &r, &h2)) self++;
            }
        }
        rt_scene_destroy(sc);
    }
    CHECK(tried > 100);
    if (!CHECK(self == 0)) check_note("%d of %d rays found their surface again", self, tried);
}

/* ---- 4: invalid input ---- */
static void test_invalid(void)
{
    rt_shape s;
    rt_sweep sw;
    rt_sweep_seg segs[4];
    double bad[] = { 0, 0, 0, 1,   1, 0, 0, NAN };
    check_case("invalid input");
    CHECK(rt_shape_superellipsoid(&s, 0, 1) == RT_ERROR_DEGENERATE && s.type == RT_SHAPE_NONE);
    CHECK(rt_shape_superellipsoid(&s, 1, -1) == RT_ERROR_DEGENERATE);
    CHECK(rt_shape_superellipsoid(&s, NAN, 1) == RT_ERROR_DEGENERATE);
    CHECK(rt_shape_superellipsoid(&s, 1e-320, 1) == RT_ERROR_DEGENERATE);   /* 2 / e is not finite */
    sw.segs = segs;
    CHECK(rt_sweep_segments(RT_SWEEP_LINEAR, 1) == 0 && rt_sweep_segments(RT_SWEEP_CUBIC, 3) == 0);
    CHECK(rt_shape_sphere_sweep(&s, &sw, RT_SWEEP_LINEAR, bad, 1) == RT_ERROR_DEGENERATE);
    CHECK(rt_shape_sphere_sweep(&s, &sw, RT_SWEEP_LINEAR, bad, 2) == RT_ERROR_DEGENERATE);
    CHECK(rt_shape_sphere_sweep(&s, &sw, 7, bad, 2) == RT_ERROR_DEGENERATE);
}

int main(int argc, char **argv)
{
    check_init(argc, argv);
    RUN(test_superellipsoid_rays);
    RUN(test_superellipsoid_grazing);
    RUN(test_sweeps);
    RUN(test_no_self_hits);
    RUN(test_invalid);
    return check_summary("curved");
}
