/* examples/rt_shapes.h's height field, lathe and sor at the ray level: random rays' hits lie
   on the surface (the height field's triangles, the lathe's profile revolved, the sor's
   r^2(y) or its caps), come in order, and the inside changes between hits where they say
   they enter or leave; grazing and degenerate inputs (a flat field, a 1-pixel grid, a
   lathe whose ends are on the axis, a ray along the axis) give no bad hits. */
#include "rt.h"
#include "rt_shapes.h"
#include "check.h"
#define RNG_SEED 0x9e3779b97f4a7c15ull
#include "shapes_ref.h"

#include <math.h>
#include <stdio.h>
#include <string.h>

#ifdef RT_FLOAT
#define TOL 2e-4
#else
#define TOL 1e-7
#endif

static rt_ray random_ray(double R)
{
    rt_ray r;
    double th = rnd_in(0, 6.283185307), ph = rnd_in(-1.2, 1.2), l;
    rt_vec3 o = rt_vec((rt_real)(R * cos(th) * cos(ph)), (rt_real)(R * sin(ph) + 0.5), (rt_real)(R * sin(th) * cos(ph)));
    rt_vec3 t = rt_vec((rt_real)rnd_in(-0.4, 1), (rt_real)rnd_in(-0.2, 1), (rt_real)rnd_in(-0.4, 1));
    r.org = o;
    r.dir = rt_vec(t.x - o.x, t.y - o.y, t.z - o.z);
    l = sqrt((double)(r.dir.x * r.dir.x + r.dir.y * r.dir.y + r.dir.z * r.dir.z));
    r.dir = rt_vec((rt_real)(r.dir.x / l), (rt_real)(r.dir.y / l), (rt_real)(r.dir.z / l));
    r.tmin = 0; r.tmax = 1e30f;
    return r;
}

/* hits ordered, normals unit, entering matches the inside just before and after */
static int check_hits(const rt_shape *s, const rt_ray *r, const rt_user_hit *h, int n)
{
    int i, ok = 1;
    for (i = 0; i < n; i++) {
        double nl = sqrt((double)(h[i].n.x * h[i].n.x + h[i].n.y * h[i].n.y + h[i].n.z * h[i].n.z));
        if (i && h[i].t < h[i - 1].t) ok = 0;
        if (fabs(nl - 1) > 1e-4) ok = 0;
        if (!(h[i].t > r->tmin)) ok = 0;
        if (i + 1 < n && h[i + 1].t - h[i].t > 1e-3 && h[i].t > 1e-3) {
            double tb = h[i].t - 1e-4, ta = h[i].t + 1e-4;
            rt_vec3 pb = rt_vec(r->org.x + (rt_real)tb * r->dir.x, r->org.y + (rt_real)tb * r->dir.y, r->org.z + (rt_real)tb * r->dir.z);
            rt_vec3 pa = rt_vec(r->org.x + (rt_real)ta * r->dir.x, r->org.y + (rt_real)ta * r->dir.y, r->org.z + (rt_real)ta * r->dir.z);
            if (i > 0 && h[i].t - h[i - 1].t > 1e-3 && rt_shape_inside(s, pa) != h[i].entering) ok = 0;
            if (i > 0 && h[i].t - h[i - 1].t > 1e-3 && rt_shape_inside(s, pb) == h[i].entering) ok = 0;
        }
    }
    return ok;
}

static float grid[9 * 7];
static void test_hfield(void)
{
    rt_hfield hf;
    rt_shape s;
    rt_user_hit h[64];
    int i, k, bad = 0, hits = 0, n;
    for (i = 0; i < 9 * 7; i++) grid[i] = (float)rnd_in(0.1, 0.9);
    memset(&hf, 0, sizeof hf);
    hf.w = 9; hf.h = 7; hf.y = grid;
    CHECK(rt_shape_hfield(&s, &hf) == RT_OK);
    for (k = 0; k < 4000; k++) {
        rt_ray r = random_ray(3);
        n = rt_shape_intersect(&s, &r, h, 64);
        hits += n;
        for (i = 0; i < n; i++) {
            /* on the surface: the height over (x, z) */
            double x = h[i].p.x, z = h[i].p.z, gx = x * 8, gz = z * 6, fx, fz, y;
            int ci = gx >= 8 ? 7 : (int)gx, cj = gz >= 6 ? 5 : (int)gz;
            fx = gx - ci; fz = gz - cj;
            if (fx + fz <= 1) y = grid[cj * 9 + ci] + fx * (grid[cj * 9 + ci + 1] - grid[cj * 9 + ci]) + fz * (grid[(cj + 1) * 9 + ci] - grid[cj * 9 + ci]);
            else y = grid[(cj + 1) * 9 + ci + 1] + (1 - fx) * (grid[(cj + 1) * 9 + ci] - grid[(cj + 1) * 9 + ci + 1]) + (1 - fz) * (grid[cj * 9 + ci + 1] - grid[(cj + 1) * 9 + ci + 1]);
            if (fabs(y - h[i].p.y) > TOL || x < -TOL || x > 1 + TOL || z < -TOL || z > 1 + TOL) bad++;
            if (fabs((double)(r.org.y + h[i].t * r.dir.y) - h[i].p.y) > 1e-5) bad++;
        }
        if (!check_hits(&s, &r, h, n)) bad++;
    }
    CHECK(hits > 1000);
    CHECK(bad == 0);
    /* water: no hit below it */
    hf.water = 0.5;
    CHECK(rt_shape_hfield(&s, &hf) == RT_OK);
    for (k = 0, bad = 0; k < 1000; k++) {
        rt_ray r = random_ray(3);
        n = rt_shape_intersect(&s, &r, h, 64);
        for (i = 0; i < n; i++) if (h[i].p.y < 0.5 - TOL) bad++;
    }
    CHECK(bad == 0);
    /* flat: straight down hits y = 0 once; a grazing ray in the plane hits nothing bad */
    for (i = 0; i < 9 * 7; i++) grid[i] = 0;
    hf.water = 0;
    CHECK(rt_shape_hfield(&s, &hf) == RT_OK);
    {
        rt_ray r;
        r.org = rt_vec(0.37f, 2, 0.61f); r.dir = rt_vec(0, -1, 0); r.tmin = 0; r.tmax = 1e30f;
        n = rt_shape_intersect(&s, &r, h, 64);
        CHECK(n == 1 && fabs((double)h[0].t - 2) < 1e-6 && fabs((double)h[0].n.y - 1) < 1e-6);
        r.org = rt_vec(-1, 0, 0.5f); r.dir = rt_vec(1, 0, 0);
        n = rt_shape_intersect(&s, &r, h, 64);
        for (i = 0; i < n; i++) CHECK(fabs((double)h[i].p.y) < 1e-9);
        /* asked for one hit, the nearest */
        r.org = rt_vec(-0.5f, 0.5f, 0.5f); r.dir = rt_vec(0.8f, -0.6f, 0);
        n = rt_shape_intersect(&s, &r, h, 1);
        CHECK(n == 1 && fabs((double)h[0].p.y) < 1e-6);
    }
    /* a 1-pixel-wide grid, and all under water: refused */
    hf.w = 1;
    CHECK(rt_shape_hfield(&s, &hf) == RT_ERROR_DEGENERATE);
    hf.w = 9; hf.water = 0.5;
    CHECK(rt_shape_hfield(&s, &hf) == RT_ERROR_DEGENERATE);
}

/* Rays that go on from a hit on a smooth field with steep steps (the vertex normals there lie
   far from the triangles'), as shadow and refracted rays do: the start itself is never found
   again. */
static float steps[12 * 10], steps_nrm[3 * 12 * 10];
static void test_hfield_continue(void)
{
#ifdef RT_FLOAT
    const double near = 1e-5;
#else
    const double near = 1e-10;
#endif
    rt_hfield hf;
    rt_shape s;
    rt_user_hit h[1], g[1];
    int i, k, q, starts = 0, again = 0;
    for (i = 0; i < 12 * 10; i++) steps[i] = (i % 12 / 3 + i / 12 / 3) % 2 ? 0.8f : 0.1f;
    memset(&hf, 0, sizeof hf);
    hf.w = 12; hf.h = 10; hf.y = steps; hf.nrm = steps_nrm;
    CHECK(rt_shape_hfield(&s, &hf) == RT_OK);
    for (k = 0; k < 3000; k++) {
        rt_ray r = random_ray(3);
        if (rt_shape_intersect(&s, &r, h, 1) != 1) continue;
        starts++;
        for (q = 0; q < 4; q++) {
            rt_ray c = random_ray(3);
            c.org = h[0].p;
            if (rt_shape_intersect(&s, &c, g, 1) == 1 && (double)g[0].t < near) again++;
        }
    }
    CHECK(starts > 1000);
    CHECK(again == 0);
}

static rt_prism_seg segs[8];
static rt_prism_piece piece;
static rt_prism prof;

static void test_lathe(void)
{
    /* a closed linear profile with both ends on the axis: (0,0) (1,0.3) (0.4,1) (0,1.2) */
    static const double pts[][2] = {{0, 0}, {1, 0.3}, {0.4, 1}, {0, 1.2}};
    rt_shape s;
    rt_user_hit h[64];
    int i, k, bad = 0, hits = 0, n;
    memset(segs, 0, sizeof segs);
    for (i = 0; i < 3; i++) {
        segs[i].degree = 1;
        memcpy(segs[i].p[0], pts[i], sizeof pts[i]);
        memcpy(segs[i].p[1], pts[i + 1], sizeof pts[i]);
    }
    piece.first = 0; piece.count = 3;
    prof.segs = segs; prof.pieces = &piece; prof.nsegs = 3; prof.npieces = 1;
    CHECK(rt_shape_lathe(&s, &prof) == RT_OK);
    for (k = 0; k < 4000; k++) {
        rt_ray r = random_ray(3);
        n = rt_shape_intersect(&s, &r, h, 64);
        hits += n;
        for (i = 0; i < n; i++) {
            /* (rho, y) on one of the three segments */
            double rho = sqrt((double)(h[i].p.x * h[i].p.x + h[i].p.z * h[i].p.z)), y = h[i].p.y, best = 1e9;
            int j;
            for (j = 0; j < 3; j++) {
                double ax = pts[j][0], ay = pts[j][1], bx = pts[j + 1][0] - ax, by = pts[j + 1][1] - ay;
                double u = ((rho - ax) * bx + (y - ay) * by) / (bx * bx + by * by), dx, dy;
                u = u < 0 ? 0 : u > 1 ? 1 : u;
                dx = rho - ax - u * bx; dy = y - ay - u * by;
                if (sqrt(dx * dx + dy * dy) < best) best = sqrt(dx * dx + dy * dy);
            }
            if (best > 1e-5) bad++;
        }
        if (!check_hits(&s, &r, h, n)) bad++;
    }
    CHECK(hits > 1000);
    CHECK(bad == 0);
    /* straight down the axis, and exactly across it (the level case) */
    {
        rt_ray r;
        r.org = rt_vec(0, 3, 0); r.dir = rt_vec(0, -1, 0); r.tmin = 0; r.tmax = 1e30f;
        n = rt_shape_intersect(&s, &r, h, 64);
        for (i = 0; i < n; i++) CHECK(fabs((double)h[i].p.y - 1.2) < 1e-6 || fabs((double)h[i].p.y) < 1e-6);
        r.org = rt_vec(-3, 0.3f, 0); r.dir = rt_vec(1, 0, 0);
        n = rt_shape_intersect(&s, &r, h, 64);
        CHECK(n == 2 && fabs((double)h[0].p.x + 1) < 1e-6 && fabs((double)h[1].p.x - 1) < 1e-6);
        CHECK(n == 2 && h[0].entering && !h[1].entering);
    }
    /* all on the axis: refused */
    for (i = 0; i < 3; i++) { segs[i].p[0][0] = 0; segs[i].p[1][0] = 0; }
    CHECK(rt_shape_lathe(&s, &prof) == RT_ERROR_DEGENERATE);
}

static rt_sor_seg sorsegs[8];
static void test_sor(void)
{
    static const double pts[][2] = {{0.2, -0.5}, {0.5, 0}, {0.9, 0.4}, {0.4, 0.9}, {0.6, 1.3}, {0.3, 1.8}};
    rt_sor so;
    rt_shape s;
    rt_user_hit h[64];
    int i, k, bad = 0, hits = 0, n;
    so.p = pts; so.n = 6; so.open = 0; so.segs = sorsegs;
    CHECK(rt_shape_sor(&s, &so) == RT_OK);
    for (k = 0; k < 4000; k++) {
        rt_ray r = random_ray(3);
        n = rt_shape_intersect(&s, &r, h, 64);
        hits += n;
        for (i = 0; i < n; i++) {
            double rho2 = (double)(h[i].p.x * h[i].p.x + h[i].p.z * h[i].p.z), y = h[i].p.y;
            int j, on = 0;
            if (fabs(y) < 1e-9 + TOL || fabs(y - 1.3) < 1e-9 + TOL) on = 1;          /* a cap */
            for (j = 0; j < 3; j++) {
                const rt_sor_seg *g = &sorsegs[j];
                double u = y - g->y1, f = ((g->c[3] * u + g->c[2]) * u + g->c[1]) * u + g->c[0];
                if (u >= -1e-9 - TOL && y <= g->y2 + 1e-9 + TOL && fabs(rho2 - f) < 1e-6 + 10 * TOL) on = 1;
            }
            if (!on) bad++;
        }
        if (!check_hits(&s, &r, h, n)) bad++;
    }
    CHECK(hits > 1000);
    CHECK(bad == 0);
    /* the Hermite ends: r^2 at the points, as given */
    CHECK(fabs(sorsegs[0].c[0] - 0.25) < 1e-12);
    {
        double u = sorsegs[2].y2 - sorsegs[2].y1;
        CHECK(fabs(((sorsegs[2].c[3] * u + sorsegs[2].c[2]) * u + sorsegs[2].c[1]) * u + sorsegs[2].c[0] - 0.36) < 1e-9);
    }
    {
        static const double bad_pts[][2] = {{0.2, -0.5}, {0.5, 0}, {0.9, 0}, {0.4, 0.9}};
        so.p = bad_pts; so.n = 4;
        CHECK(rt_shape_sor(&s, &so) == RT_ERROR_DEGENERATE);
    }
}

int main(int argc, char **argv)
{
    check_init(argc, argv);
    RUN(test_hfield);
    RUN(test_hfield_continue);
    RUN(test_lathe);
    RUN(test_sor);
    return check_summary("revolved");
}
