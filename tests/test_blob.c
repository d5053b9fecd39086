/* The blob of examples/rt_shapes.h (rt_shape_blob: POV-Ray's blob of sphere and cylinder
   components).

   The reference field is written here from POV-Ray's definition alone: each component adds
   strength (1 - d^2 / r^2)^2 where its distance d (to the centre, or to the axis segment)
   is below r; inside is where the sum exceeds the threshold.
   1. Along random rays: each hit is on the surface (|field - threshold| / |grad| within
      the error allowed), its normal is minus the reference gradient's direction, hits come
      in order, each says rightly whether the ray enters, and between two hits the field
      stays on one side of the threshold (no root missed); rt_shape_inside agrees.
   2. Stiff: two spheres whose fields just reach the threshold between them (the surface
      pinches to a neck), and rays grazing a sphere component's surface.
   3. In a scene: rt_intersect through the BVH against brute force, and secondary rays from
      hits (rt_offset_origin) that must not find their surface again.
   4. The tree of the components' boxes (rt_blob_tree): with it, rays and points give the
      same hits and insides, bit for bit, as without it, for a blob of hundreds of components
      (transformed ones, cylinders, negative ones, a cluster of more than fit on the stack),
      from near and far, over short and long stretches.
   5. Invalid input. */
#include "rt.h"
#include "rt_shapes.h"
#include "check.h"
#define RNG_SEED 0x853c49e6748fea9bull
#include "shapes_ref.h"

#include <math.h>
#include <stdio.h>
#include <string.h>

#ifdef RT_FLOAT
#define SURF_TOL 2e-4
#define NORMAL_TOL 1e-2
#else
#define SURF_TOL 1e-9
#define NORMAL_TOL 1e-6
#endif

typedef struct bcase {
    const char *name;
    rt_blob_component c[8];
    int n;
    double threshold;
    rt_shape shape;
} bcase;

/* the field less the threshold (positive inside) */
static double ref_field(const bcase *b, const double *p)
{
    double F = -b->threshold;
    int i, k;
    for (i = 0; i < b->n; i++) {
        const rt_blob_component *c = &b->c[i];
        double a[3] = { c->a.x, c->a.y, c->a.z }, q[3], d2 = 0, r2 = (double)c->radius * c->radius;
        if (c->type == RT_BLOB_CYLINDER) {
            double e[3] = { c->b.x - a[0], c->b.y - a[1], c->b.z - a[2] }, h = 0, L2 = 0;
            for (k = 0; k < 3; k++) { h += (p[k] - a[k]) * e[k]; L2 += e[k] * e[k]; }
            h /= L2;
            if (h < 0) h = 0;
            if (h > 1) h = 1;
            for (k = 0; k < 3; k++) q[k] = a[k] + h * e[k];
        } else {
            memcpy(q, a, sizeof q);
        }
        for (k = 0; k < 3; k++) d2 += (p[k] - q[k]) * (p[k] - q[k]);
        if (d2 < r2) F += c->strength * (1 - d2 / r2) * (1 - d2 / r2);
    }
    return F;
}

static void ref_grad(const bcase *b, const double *p, double *g)
{
    double h = 1e-7;
    int k;
    for (k = 0; k < 3; k++) {
        double a[3], c[3];
        memcpy(a, p, sizeof a); memcpy(c, p, sizeof c);
        a[k] += h; c[k] -= h;
        g[k] = (ref_field(b, a) - ref_field(b, c)) / (2 * h);
    }
}

static rt_blob_component sph(double x, double y, double z, double r, double s)
{
    rt_blob_component c;
    memset(&c, 0, sizeof c);
    c.type = RT_BLOB_SPHERE; c.a = rt_vec((rt_real)x, (rt_real)y, (rt_real)z);
    c.radius = (rt_real)r; c.strength = (rt_real)s;
    return c;
}
static rt_blob_component cyl(double x, double y, double z, double X, double Y, double Z, double r, double s)
{
    rt_blob_component c = sph(x, y, z, r, s);
    c.type = RT_BLOB_CYLINDER; c.b = rt_vec((rt_real)X, (rt_real)Y, (rt_real)Z);
    return c;
}

static bcase cases[4];
static int ncases = 0;

static int make_cases(void)
{
    int n = 0;
    bcase *b;
    b = &cases[n++]; b->name = "three spheres (objects/blob.pov's)"; b->threshold = 0.6;
    b->c[0] = sph(0.75, 0, 0, 1, 1); b->c[1] = sph(-0.375, 0.64952, 0, 1, 1); b->c[2] = sph(-0.375, -0.64952, 0, 1, 1);
    b->n = 3;
    b = &cases[n++]; b->name = "spheres, a negative one, a cylinder"; b->threshold = 0.5;
    b->c[0] = sph(-0.4, 0, 0, 0.9, 1.2); b->c[1] = sph(0.5, 0.2, 0.1, 0.8, 1); b->c[2] = sph(0, 0.5, 0, 0.6, -1.5);
    b->c[3] = cyl(-0.9, -0.5, -0.3, 0.8, -0.4, 0.5, 0.45, 1.4);
    b->n = 4;
    b = &cases[n++]; b->name = "crossed cylinders (objects/blob1c.pov's, scaled)"; b->threshold = 0.5;
    b->c[0] = sph(-0.9, 0, 0, 0.45, 2); b->c[1] = cyl(-0.9, 0, 0, 0.9, 0, 0, 0.25, 1);
    b->c[2] = cyl(0, 0, -0.9, 0, 0, 0.9, 0.25, 1); b->c[3] = cyl(0, -0.9, 0, 0, 0.9, 0, 0.25, 1);
    b->n = 4;
    return n;
}

static void test_hits(bcase *b)
{
    int ray, bad_surf = 0, bad_norm = 0, bad_order = 0, bad_enter = 0, bad_gap = 0, bad_in = 0, hits = 0, rays_hit = 0;
    double worst = 0;
    check_case("%s", b->name);
    CHECK_INT(rt_shape_blob(&b->shape, b->c, b->n, (rt_real)b->threshold), RT_OK);
    for (ray = 0; ray < 3000; ray++) {
        double o[3], d[3], ts[34];
        rt_ray r;
        rt_user_hit h[32];
        int n, i, k, m = 0, j;
        for (k = 0; k < 3; k++) { o[k] = rnd_in(-3, 3); d[k] = rnd_in(-1.1, 1.1) - o[k]; }
        if (ray % 4 == 0) for (k = 0; k < 3; k++) o[k] = rnd_in(-0.8, 0.8);
        r.org = rt_vec((rt_real)o[0], (rt_real)o[1], (rt_real)o[2]);
        r.dir = rt_vec((rt_real)d[0], (rt_real)d[1], (rt_real)d[2]);
        for (k = 0; k < 3; k++) { o[k] = vcomp(r.org, k); d[k] = vcomp(r.dir, k); }
        r.tmin = 0; r.tmax = 3;
        n = rt_shape_intersect(&b->shape, &r, h, 32);
        rays_hit += n > 0;
        hits += n;
        for (i = 0; i < n; i++) {
            double p[3] = { h[i].p.x, h[i].p.y, h[i].p.z }, g[3], nn[3] = { h[i].n.x, h[i].n.y, h[i].n.z }, after[3];
            double f, gl, dist;
            ref_grad(b, p, g);
            gl = len3(g);
            f = ref_field(b, p);
            dist = fabs(f) / gl;
            if (dist > worst) worst = dist;
            if (!(dist <= SURF_TOL * (1 + len3(p)))) bad_surf++;
            if (i > 0 && !(h[i].t >= h[i - 1].t)) bad_order++;
            if (!(h[i].t > r.tmin && h[i].t <= r.tmax)) bad_order++;
            if (!(-(g[0] * nn[0] + g[1] * nn[1] + g[2] * nn[2]) / (gl * len3(nn)) >= 1 - NORMAL_TOL)) bad_norm++;
            for (k = 0; k < 3; k++) after[k] = p[k] + d[k] / len3(d) * 1e-5;
            if (h[i].entering != (ref_field(b, after) > 0)) bad_enter++;
        }
        ts[m++] = r.tmin;
        for (i = 0; i < n; i++) ts[m++] = h[i].t;
        ts[m++] = r.tmax;
        for (i = 0; i + 1 < m; i++) {
            int first = -1;
            for (j = 1; j < 64; j++) {
                double t = ts[i] + (ts[i + 1] - ts[i]) * j / 64.0, p[3], f;
                for (k = 0; k < 3; k++) p[k] = o[k] + t * d[k];
                f = ref_field(b, p);
                if (fabs(f) < 1e-7) continue;
                if (first < 0) first = f > 0;
                else if ((f > 0) != first) { bad_gap++; break; }
            }
        }
        {
            double p[3], f;
            for (k = 0; k < 3; k++) p[k] = rnd_in(-1.3, 1.3);
            f = ref_field(b, p);
            if (fabs(f) > 1e-7 && rt_shape_inside(&b->shape, rt_vec((rt_real)p[0], (rt_real)p[1], (rt_real)p[2])) != (f > 0))
                bad_in++;
        }
    }
    printf("%s: %d of 3000 rays hit, %d hits; worst distance from the surface %.3g\n", b->name, rays_hit, hits, worst);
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

/* 2: a neck at the threshold, and grazing rays */
static void test_stiff(void)
{
    bcase b;
    int i, found = 0, lost = 0;
    /* two unit spheres of strength 1 at +-0.5: the field on the axis midway is
       2 (1 - 0.25)^2 = 1.125; at threshold 1.125 - 1e-9 the surface has a neck of radius
       ~1e-5 there: rays across the neck must see it (two hits) */
    memset(&b, 0, sizeof b);
    b.name = "a neck at the threshold";
    b.c[0] = sph(-0.5, 0, 0, 1, 1); b.c[1] = sph(0.5, 0, 0, 1, 1); b.n = 2;
    b.threshold = 1.125 - 1e-9;
    CHECK_INT(rt_shape_blob(&b.shape, b.c, b.n, (rt_real)b.threshold), RT_OK);
    check_case("%s", b.name);
    for (i = 0; i < 500; i++) {
        double y = 2e-6 * rnd();      /* well inside the neck */
        rt_ray r;
        rt_user_hit h[8];
        int n;
        r.org = rt_vec(0, (rt_real)y, -2); r.dir = rt_vec(0, 0, 1); r.tmin = 0; r.tmax = 4;
#ifdef RT_FLOAT
        break;                         /* the threshold itself is not representable in float */
#endif
        n = rt_shape_intersect(&b.shape, &r, h, 8);
        if (n == 2 && h[0].entering && !h[1].entering) found++;
        else lost++;
    }
    printf("%s: %d of 500 rays through the neck found it, %d did not\n", b.name, found, lost);
    CHECK_INT(lost, 0);
    /* one sphere (threshold 0.5: the surface is the sphere of radius sqrt(1 - sqrt(0.5))):
       rays passing 1e-4 .. 1e-9 inside its rim find both hits */
    memset(&b, 0, sizeof b);
    b.name = "grazing a sphere component";
    b.c[0] = sph(0, 0, 0, 1, 1); b.n = 1; b.threshold = 0.5;
    CHECK_INT(rt_shape_blob(&b.shape, b.c, b.n, (rt_real)b.threshold), RT_OK);
    check_case("%s", b.name);
    found = lost = 0;
    for (i = 0; i < 400; i++) {
        double R = sqrt(1 - sqrt(0.5)), y = R - pow(10, -4 - 5 * rnd());
        rt_ray r;
        rt_user_hit h[8];
        int n;
        r.org = rt_vec(-2, (rt_real)y, 0); r.dir = rt_vec(1, 0, 0); r.tmin = 0; r.tmax = 4;
        if (!((double)r.org.y < R)) continue;
        n = rt_shape_intersect(&b.shape, &r, h, 8);
        if (n == 2) found++;
        else lost++;
    }
    printf("%s: %d grazing rays found both hits, %d did not\n", b.name, found, lost);
    CHECK(found > 100);
    CHECK_INT(lost, 0);
}

/* 3: in a scene */
static void test_scene(void)
{
    rt_scene *sc;
    rt_material m = rt_material_default();
    static rt_shape shapes[24];
    int i, n = 0, mat, ids[24];
    if (!ncases) ncases = make_cases();
    CHECK_INT(rt_scene_create(&sc, NULL), RT_OK);
    CHECK_INT(rt_scene_add_material(sc, &m, &mat), RT_OK);
    for (i = 0; i < 24; i++) {
        rt_real mm[12] = { 1, 0, 0, 0, 0, 1, 0, 0, 0, 0, 1, 0 };
        bcase *b = &cases[i % ncases];
        CHECK_INT(rt_shape_blob(&b->shape, b->c, b->n, (rt_real)b->threshold), RT_OK);
        mm[3] = (rt_real)(3 * (i % 6) - 7.5); mm[7] = (rt_real)(3 * (i / 6) - 4.5); mm[11] = (rt_real)(i % 3);
        CHECK_INT(rt_shape_transform(&shapes[n], &b->shape, mm), RT_OK);
        CHECK_INT(rt_scene_add_shape(sc, &shapes[n], mat, 0, &ids[n]), RT_OK);
        n++;
    }
    CHECK_INT(rt_scene_commit(sc), RT_OK);
    {
        scene_rays sr = {"blobs", 4000, 9, 6, 0.1, 1, 8};
        check_scene_rays(sc, shapes, ids, n, sr);
    }
    rt_scene_destroy(sc);
}

/* 4: the tree gives the same results as every component */
static void test_tree(void)
{
    enum { N = 600 };
    static rt_blob_component c[N];
    static rt_blob_node t[N];
    rt_shape plain, tree;
    int i, ray, diff = 0, hits = 0, in_diff = 0, ins = 0;
    check_case("a layer of %d components with a tree", N);
    for (i = 0; i < N; i++) {
        double x = rnd_in(-3, 3), z = rnd_in(-3, 3), y = rnd_in(-0.05, 0.05);
        if (i < 90) {                  /* a cluster: more near one point than the stack holds */
            c[i] = sph(1 + rnd_in(-0.02, 0.02), rnd_in(-0.02, 0.02), 1 + rnd_in(-0.02, 0.02), 0.3, 0.05);
        } else if (i % 7 == 0) {
            c[i] = cyl(x, y, z, x + rnd_in(-0.4, 0.4), y + rnd_in(-0.1, 0.1), z + rnd_in(-0.4, 0.4), 0.1, 1);
        } else {
            c[i] = sph(x, y, z, rnd_in(0.05, 0.15), i % 11 == 0 ? -0.5 : 1);
        }
        if (i % 5 == 0) {
            double a = rnd_in(0, 6.283), m[12];
            m[0] = cos(a); m[1] = 0; m[2] = sin(a); m[3] = rnd_in(-0.1, 0.1);
            m[4] = 0; m[5] = rnd_in(0.5, 2); m[6] = 0; m[7] = 0;
            m[8] = -sin(a); m[9] = 0; m[10] = cos(a); m[11] = rnd_in(-0.1, 0.1);
            CHECK_INT(rt_blob_component_transform(&c[i], m), RT_OK);
        }
    }
    CHECK_INT(rt_shape_blob(&plain, c, N, 0.6), RT_OK);
    CHECK_INT(rt_shape_blob(&tree, c, N, 0.6), RT_OK);
    CHECK_INT(rt_blob_tree(t, c, N), RT_OK);
    CHECK_INT(rt_shape_blob_tree(&tree, t), RT_OK);
    for (ray = 0; ray < 4000; ray++) {
        double far = ray % 3 == 0 ? 1000 : ray % 3 == 1 ? 8 : 0;
        rt_ray r;
        rt_user_hit ha[64], hb[64];
        int na, nb;
        r.org = rt_vec((rt_real)rnd_in(-3 - far, 3 + far), (rt_real)rnd_in(0.1, 2 + far), (rt_real)rnd_in(-3 - far, 3 + far));
        r.dir = rt_vec((rt_real)(rnd_in(-3, 3) - r.org.x), (rt_real)(rnd_in(-0.2, 0.2) - r.org.y), (rt_real)(rnd_in(-3, 3) - r.org.z));
        r.tmin = ray % 4 == 0 ? (rt_real)rnd_in(0, 0.9) : 0;
        r.tmax = ray % 4 == 1 ? (rt_real)rnd_in(0.9, 1.1) : (rt_real)1e30;
        na = rt_shape_intersect(&plain, &r, ha, 64);
        nb = rt_shape_intersect(&tree, &r, hb, 64);
        hits += na;
        if (na != nb) { diff++; continue; }
        for (i = 0; i < na; i++)
            if (memcmp(&ha[i].t, &hb[i].t, sizeof ha[i].t) || memcmp(&ha[i].p, &hb[i].p, sizeof ha[i].p) ||
                memcmp(&ha[i].n, &hb[i].n, sizeof ha[i].n) || ha[i].entering != hb[i].entering)
                diff++;
    }
    for (i = 0; i < 20000; i++) {
        rt_vec3 p;
        int a;
        if (i % 2) p = rt_vec((rt_real)rnd_in(0.7, 1.3), (rt_real)rnd_in(-0.3, 0.3), (rt_real)rnd_in(0.7, 1.3));
        else p = rt_vec((rt_real)rnd_in(-3.3, 3.3), (rt_real)rnd_in(-0.3, 0.3), (rt_real)rnd_in(-3.3, 3.3));
        a = rt_shape_inside(&plain, p);
        ins += a;
        in_diff += a != rt_shape_inside(&tree, p);
    }
    printf("blob tree: %d hits, %d differ; %d of 20000 points inside, %d differ\n", hits, diff, ins, in_diff);
    CHECK(hits > 2000);
    CHECK(ins > 1000);
    CHECK_INT(diff, 0);
    CHECK_INT(in_diff, 0);
    CHECK_INT(rt_blob_tree(NULL, c, N), RT_ERROR_INVALID_ARGUMENT);
    CHECK_INT(rt_blob_tree(t, c, 0), RT_ERROR_INVALID_ARGUMENT);
    CHECK_INT(rt_shape_blob_tree(&tree, NULL), RT_ERROR_INVALID_ARGUMENT);
    CHECK_INT(rt_shape_sphere(&plain, rt_vec(0, 0, 0), 1), RT_OK);
    CHECK_INT(rt_shape_blob_tree(&plain, t), RT_ERROR_INVALID_ARGUMENT);
}

/* 5: invalid input */
static void test_invalid(void)
{
    rt_blob_component c[2];
    rt_shape s;
    c[0] = sph(0, 0, 0, 1, 1);
    CHECK_INT(rt_shape_blob(&s, c, 1, 0.5), RT_OK);
    CHECK_INT(rt_shape_blob(&s, c, 1, 0), RT_ERROR_DEGENERATE);
    CHECK_INT(s.type, RT_SHAPE_NONE);
    CHECK_INT(rt_shape_blob(&s, c, 0, 0.5), RT_ERROR_DEGENERATE);
    CHECK_INT(rt_shape_blob(&s, NULL, 1, 0.5), RT_ERROR_INVALID_ARGUMENT);
    c[0] = sph(0, 0, 0, 1, -1);        /* no positive field */
    CHECK_INT(rt_shape_blob(&s, c, 1, 0.5), RT_ERROR_DEGENERATE);
    c[0] = sph(0, 0, 0, 0, 1);
    CHECK_INT(rt_shape_blob(&s, c, 1, 0.5), RT_ERROR_DEGENERATE);
    c[0] = cyl(0, 0, 0, 0, 0, 0, 1, 1);
    CHECK_INT(rt_shape_blob(&s, c, 1, 0.5), RT_ERROR_DEGENERATE);
    /* a component alone at or below the threshold is invisible, as POV-Ray's */
    c[0] = sph(0, 0, 0, 1, 0.5); c[1] = sph(5, 0, 0, 1, 1);
    CHECK_INT(rt_shape_blob(&s, c, 2, 0.5), RT_OK);
    {
        rt_ray r;
        rt_user_hit h[4];
        r.org = rt_vec(0, 0, -3); r.dir = rt_vec(0, 0, 1); r.tmin = 0; r.tmax = 10;
        CHECK_INT(rt_shape_intersect(&s, &r, h, 4), 0);
    }
}

int main(int argc, char **argv)
{
    check_init(argc, argv);
    RUN(test_random_rays);
    RUN(test_stiff);
    RUN(test_scene);
    RUN(test_tree);
    RUN(test_invalid);
    return check_summary("blob");
}
