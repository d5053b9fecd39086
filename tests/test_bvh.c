/* The BVH against brute force: a random scene of a few thousand triangles (random,
   axis-aligned, slivers, a mesh with shared edges), spheres and a plane, and 1e5 rays (random,
   axis-parallel, with +-0 direction components, lying in the planes of axis-aligned
   triangles, aimed at slivers and at shared mesh edges, some with a finite tmax). For each ray
   the closest hit of rt_intersect() and the answer of rt_occluded() are compared with a
   brute-force long-double reference that knows nothing of rt's BVH or intersectors.

   Agreement: rt reports the primitive (object, prim) that the reference finds closest, and
   its t agrees. Where the reference cannot decide, rt may answer either way:
   * a hit within the rounding uncertainty of an edge (a ray through a shared mesh edge hits
     either triangle, at the same t) or of a sphere's silhouette, or at grazing incidence;
   * two hits whose t differ by less than their uncertainty, or by less than a relative 1e-12
     (ties, e.g. coplanar axis-aligned triangles).
   The uncertainty is REL * S / |cos|: S the largest magnitude of the coordinates involved,
   cos the cosine of the incidence angle. REL is 1e-10 in double (about 1e6 ulps: generous
   for any sound intersector, far below any real geometric feature of the scene) and 1e-5
   under RT_FLOAT (about 170 float ulps).

   Then: a scene built twice gives the same rt_scene_info and bit-identical images, and a
   render split into row ranges gives the same framebuffer as one in a single call. */
#include "rt.h"
#include "check.h"
#include "ref.h"

#include <stdlib.h>
#include <string.h>

#ifdef RT_FLOAT
#define REL 1e-5L
#define TIE_REL 1e-5L
#define SLIVER_MIN 1e-3 /* sliver width over length: wider in float, to stay above REL */
#define SLIVER_MAX 1e-2
/* the share of undecidable rays allowed: a wider uncertainty makes more of them (about
   0.5 % of all rays in float, against none in double) */
#define UNDECIDED_OTHER (N_RAYS / 100)
#define UNDECIDED_SLIVER (N_RAYS / 20)
#else
#define REL 1e-10L
#define TIE_REL 1e-12L
#define SLIVER_MIN 1e-7
#define SLIVER_MAX 1e-4
#define UNDECIDED_OTHER (N_RAYS / 1000)
#define UNDECIDED_SLIVER (N_RAYS / 100)
#endif

/* make check (RT_TEST_QUICK set) traces a tenth of them */
static int n_rays_(void) { const char *q = getenv("RT_TEST_QUICK"); return q && *q ? 10000 : 100000; }
#define N_RAYS n_rays_()
#define N_RANDOM_TRI 1200
#define N_AXIS_TRI 300
#define N_SLIVER 200
#define GRID 17 /* mesh of (GRID-1)^2 * 2 triangles */
#define N_SPHERES 150

enum { P_TRI, P_SPHERE, P_PLANE };

typedef struct prim {
    int type, object;
    uint32_t index;       /* prim within its object (mesh triangle number) */
    rt_vec3 a, b, c;      /* triangle vertices; sphere: a = centre; plane: a = normal */
    rt_real r;            /* sphere radius; plane d */
    int shadows;          /* casts shadows */
    double da[3], e1[3], e2[3], area2; /* double copies for the quick pre-filter */
} prim;

typedef struct world {
    prim *p;
    int n, cap;
    int objects;
    size_t triangles, spheres, planes;
    int sliver_first, sliver_count;
    int axis_first, axis_count;
    rt_vec3 grid[GRID * GRID];
} world;

static prim *new_prim(world *w, int type)
{
    prim *p;
    if (w->n == w->cap) {
        w->cap = w->cap ? 2 * w->cap : 1024;
        w->p = (prim *)realloc(w->p, sizeof(prim) * (size_t)w->cap);
    }
    p = &w->p[w->n++];
    memset(p, 0, sizeof *p);
    p->type = type;
    p->shadows = 1;
    return p;
}

static ld area2(rt_vec3 a, rt_vec3 b, rt_vec3 c)
{
    return ld_len(ld_cross(ld_sub(ldv(b), ldv(a)), ld_sub(ldv(c), ldv(a))));
}

static void prep_tri(prim *p)
{
    p->da[0] = p->a.x; p->da[1] = p->a.y; p->da[2] = p->a.z;
    p->e1[0] = (double)p->b.x - p->a.x; p->e1[1] = (double)p->b.y - p->a.y; p->e1[2] = (double)p->b.z - p->a.z;
    p->e2[0] = (double)p->c.x - p->a.x; p->e2[1] = (double)p->c.y - p->a.y; p->e2[2] = (double)p->c.z - p->a.z;
    p->area2 = (double)area2(p->a, p->b, p->c);
}

static rt_vec3 rnd_point(test_rng *r, double lo, double hi)
{
    return rng_cube(r, lo, hi);
}

static double grid8(test_rng *r, double lo, double hi) { return floor(rng_range(r, lo, hi) * 8) / 8; }

/* Builds the scene in s (if not NULL) and the reference list in w, from a fixed seed. */
static void build(rt_scene *s, world *w, int mat)
{
    test_rng rng;
    int i, j, bad_add = 0;
    rng.s = 2024;
    memset(w, 0, sizeof *w);

    for (i = 0; i < N_RANDOM_TRI; i++) {
        prim *p = new_prim(w, P_TRI);
        rt_vec3 c = rnd_point(&rng, -10, 10);
        double size = rng_range(&rng, 0.3, 2.5);
        do {
            p->a = v_add(c, v_mul(rng_dir(&rng), (rt_real)size));
            p->b = v_add(c, v_mul(rng_dir(&rng), (rt_real)size));
            p->c = v_add(c, v_mul(rng_dir(&rng), (rt_real)size));
        } while (area2(p->a, p->b, p->c) < 0.01L * size * size);
    }
    w->axis_first = w->n;
    for (i = 0; i < N_AXIS_TRI; i++) {
        /* in a plane x, y or z = k/2, vertices on a 1/8 grid; half with axis-parallel legs */
        prim *p = new_prim(w, P_TRI);
        int axis = i % 3;
        double k = floor(rng_range(&rng, -16, 16)) / 2;
        double v[3][3];
        do {
            double u0 = grid8(&rng, -9, 7), w0 = grid8(&rng, -9, 7);
            double L = 0.25 + grid8(&rng, 0, 2);
            for (j = 0; j < 3; j++) {
                double uu = u0, ww = w0;
                if (i % 2) { if (j == 1) uu += L; if (j == 2) ww += L; }
                else { uu = grid8(&rng, u0, u0 + 2); ww = grid8(&rng, w0, w0 + 2); }
                v[j][axis] = k;
                v[j][(axis + 1) % 3] = uu;
                v[j][(axis + 2) % 3] = ww;
            }
            p->a = rt_vec((rt_real)v[0][0], (rt_real)v[0][1], (rt_real)v[0][2]);
            p->b = rt_vec((rt_real)v[1][0], (rt_real)v[1][1], (rt_real)v[1][2]);
            p->c = rt_vec((rt_real)v[2][0], (rt_real)v[2][1], (rt_real)v[2][2]);
        } while (area2(p->a, p->b, p->c) < 0.01L);
    }
    w->axis_count = w->n - w->axis_first;
    w->sliver_first = w->n;
    for (i = 0; i < N_SLIVER; i++) {
        /* long and thin: width / length between SLIVER_MIN and SLIVER_MAX */
        prim *p = new_prim(w, P_TRI);
        rt_vec3 a = rnd_point(&rng, -9, 9), u = rng_dir(&rng), t = rng_dir(&rng), perp;
        double L = rng_range(&rng, 1, 4);
        double width = L * exp(rng_range(&rng, log(SLIVER_MIN), log(SLIVER_MAX)));
        ldvec pl = ld_cross(ldv(u), ldv(t));
        pl = ld_norm(ld_cross(pl, ldv(u)));
        perp = rt_vec((rt_real)pl.x, (rt_real)pl.y, (rt_real)pl.z);
        p->a = a;
        p->b = v_add(a, v_mul(u, (rt_real)L));
        p->c = v_add(v_add(a, v_mul(u, (rt_real)(L * rng_range(&rng, 0.1, 0.9)))), v_mul(perp, (rt_real)width));
    }
    w->sliver_count = w->n - w->sliver_first;

    for (i = 0; i < w->n; i++) {
        prim *p = &w->p[i];
        p->object = w->objects++;
        prep_tri(p);
        if (s && rt_scene_add_triangle(s, p->a, p->b, p->c, mat, 0, NULL) != RT_OK) bad_add++;
    }

    /* a height field as one mesh: triangles share edges and vertices bit for bit */
    {
        rt_real *pos = (rt_real *)malloc(sizeof(rt_real) * 3 * GRID * GRID);
        uint32_t *idx = (uint32_t *)malloc(sizeof(uint32_t) * 6 * (GRID - 1) * (GRID - 1));
        int obj = w->objects++, nt = 0;
        for (j = 0; j < GRID; j++)
            for (i = 0; i < GRID; i++) {
                double x = -8 + 16.0 * i / (GRID - 1), z = -8 + 16.0 * j / (GRID - 1);
                rt_vec3 v = rt_vec((rt_real)x, (rt_real)(-9 + 0.7 * sin(1.3 * x) * cos(0.9 * z)), (rt_real)z);
                w->grid[j * GRID + i] = v;
                pos[3 * (j * GRID + i)] = v.x;
                pos[3 * (j * GRID + i) + 1] = v.y;
                pos[3 * (j * GRID + i) + 2] = v.z;
            }
        for (j = 0; j + 1 < GRID; j++)
            for (i = 0; i + 1 < GRID; i++) {
                uint32_t q[4];
                int k;
                q[0] = (uint32_t)(j * GRID + i); q[1] = q[0] + 1; q[2] = q[0] + GRID; q[3] = q[2] + 1;
                for (k = 0; k < 2; k++) {
                    uint32_t t3[3];
                    prim *p = new_prim(w, P_TRI);
                    if (k == 0) { t3[0] = q[0]; t3[1] = q[1]; t3[2] = q[3]; }
                    else { t3[0] = q[0]; t3[1] = q[3]; t3[2] = q[2]; }
                    memcpy(idx + 3 * nt, t3, sizeof t3);
                    p->a = w->grid[t3[0]]; p->b = w->grid[t3[1]]; p->c = w->grid[t3[2]];
                    p->object = obj;
                    p->index = (uint32_t)nt++;
                    prep_tri(p);
                }
            }
        if (s) {
            rt_mesh_desc md;
            int id = -1;
            memset(&md, 0, sizeof md);
            md.positions = pos;
            md.vertex_count = GRID * GRID;
            md.indices = idx;
            md.triangle_count = (size_t)nt;
            md.material = mat;
            if (rt_scene_add_mesh(s, &md, &id) != RT_OK || id != obj) bad_add++;
        }
        free(pos);
        free(idx);
    }
    w->triangles = (size_t)w->n;

    for (i = 0; i < N_SPHERES; i++) {
        prim *p = new_prim(w, P_SPHERE);
        p->a = rnd_point(&rng, -10, 10);
        p->r = (rt_real)rng_range(&rng, 0.05, 1.2);
        p->object = w->objects++;
        p->shadows = (i % 15) != 0; /* a few no_shadow spheres: seen, but not by rt_occluded */
        if (s && rt_scene_add_sphere(s, p->a, p->r, mat, p->shadows ? 0 : RT_OBJECT_NO_SHADOW, NULL) != RT_OK) bad_add++;
    }
    w->spheres = N_SPHERES;
    {
        prim *p = new_prim(w, P_PLANE);
        p->a = rt_vec((rt_real)0.01, 1, (rt_real)-0.02);
        p->r = -14;
        p->object = w->objects++;
        if (s && rt_scene_add_plane(s, p->a, p->r, mat, 0, NULL) != RT_OK) bad_add++;
        w->planes = 1;
    }
    if (s) CHECK_INT(bad_add, 0);
}

/* ---- the reference ---- */

typedef struct cand {
    int prim;
    ld t, tol;
    int definite;
} cand;

#define MAX_CAND 256

static ld maxabs3(ldvec v)
{
    ld m = fabsl(v.x);
    if (fabsl(v.y) > m) m = fabsl(v.y);
    if (fabsl(v.z) > m) m = fabsl(v.z);
    return m;
}

static ld max5(ld a, ld b, ld c, ld d, ld e)
{
    ld m = a;
    if (b > m) m = b;
    if (c > m) m = c;
    if (d > m) m = d;
    if (e > m) m = e;
    return m;
}

/* Classifies the interval part: 1 inside, 0 outside, -1 undecidable. */
static int in_interval(ld t, ld tol, ld tmin, ld tmax)
{
    if (t > tmin + tol && t < tmax - tol) return 1;
    if (t < tmin - tol || t > tmax + tol) return 0;
    return -1;
}

static long cand_overflow = 0;

static void add_cand(cand *c, int *nc, int prim_i, ld t, ld tol, int definite)
{
    if (*nc >= MAX_CAND) { cand_overflow++; return; }
    c[*nc].prim = prim_i;
    c[*nc].t = t;
    c[*nc].tol = tol;
    c[*nc].definite = definite;
    (*nc)++;
}

static int reference(const world *w, const rt_ray *ray, int shadows_only, cand *c)
{
    int i, nc = 0;
    double o[3], d[3], dlen;
    ldvec O = ldv(ray->org), D = ldv(ray->dir);
    ld tmin = (ld)ray->tmin, tmax = (ld)ray->tmax;
    o[0] = ray->org.x; o[1] = ray->org.y; o[2] = ray->org.z;
    d[0] = ray->dir.x; d[1] = ray->dir.y; d[2] = ray->dir.z;
    dlen = sqrt(d[0] * d[0] + d[1] * d[1] + d[2] * d[2]);
    for (i = 0; i < w->n; i++) {
        const prim *p = &w->p[i];
        if (shadows_only && !p->shadows) continue;
        if (p->type == P_TRI) {
            /* quick double pre-filter with wide margins, then the long-double decision */
            double pv[3], tv[3], qv[3], det, u, v, t, inv;
            pv[0] = d[1] * p->e2[2] - d[2] * p->e2[1];
            pv[1] = d[2] * p->e2[0] - d[0] * p->e2[2];
            pv[2] = d[0] * p->e2[1] - d[1] * p->e2[0];
            det = p->e1[0] * pv[0] + p->e1[1] * pv[1] + p->e1[2] * pv[2];
            /* grazing rays always go to the long-double test */
            if (fabs(det) > 1e-3 * p->area2 * dlen) {
                inv = 1 / det;
                tv[0] = o[0] - p->da[0]; tv[1] = o[1] - p->da[1]; tv[2] = o[2] - p->da[2];
                u = (tv[0] * pv[0] + tv[1] * pv[1] + tv[2] * pv[2]) * inv;
                if (u < -0.05 || u > 1.05) continue;
                qv[0] = tv[1] * p->e1[2] - tv[2] * p->e1[1];
                qv[1] = tv[2] * p->e1[0] - tv[0] * p->e1[2];
                qv[2] = tv[0] * p->e1[1] - tv[1] * p->e1[0];
                v = (d[0] * qv[0] + d[1] * qv[1] + d[2] * qv[2]) * inv;
                if (v < -0.05 || u + v > 1.05) continue;
                t = (p->e2[0] * qv[0] + p->e2[1] * qv[1] + p->e2[2] * qv[2]) * inv;
                if (t < (double)tmin - 1 - 0.01 * fabs(t) || t > (double)tmax + 1 + 0.01 * fabs(t)) continue;
            }
            {
                ld T, U, V, M, cosang, S, tol, a2, dist;
                ldvec A = ldv(p->a), B = ldv(p->b), C = ldv(p->c), n;
                int inside, in_t;
                if (!ref_triangle(ray->org, ray->dir, p->a, p->b, p->c, &T, &U, &V, &M)) continue;
                n = ld_cross(ld_sub(B, A), ld_sub(C, A));
                a2 = ld_len(n);
                cosang = fabsl(ld_dot(n, D)) / (a2 * ld_len(D));
                if (cosang < 1e-9L) cosang = 1e-9L;
                S = max5(maxabs3(O), maxabs3(A), maxabs3(B), maxabs3(C), fabsl(T) * maxabs3(D));
                tol = REL * S / cosang;
                /* world distance of the hit point from the nearest edge (negative outside) */
                {
                    ld w0 = 1 - U - V, d0 = w0 * a2 / ld_len(ld_sub(C, B));
                    ld d1 = U * a2 / ld_len(ld_sub(C, A)), d2 = V * a2 / ld_len(ld_sub(B, A));
                    dist = d0 < d1 ? d0 : d1;
                    if (d2 < dist) dist = d2;
                }
                inside = dist > tol ? 1 : dist < -tol ? 0 : -1;
                in_t = in_interval(T, tol, tmin, tmax);
                if (inside == 0 || in_t == 0) continue;
                add_cand(c, &nc, i, T, tol, inside == 1 && in_t == 1);
            }
        } else if (p->type == P_SPHERE) {
            ld t0, t1, g, r = (ld)p->r, S, h, dist_excess, cs, tol;
            int k;
            if (!ref_sphere(ray->org, ray->dir, p->a, p->r, &t0, &t1, &g)) {
                /* a miss, decidedly so unless the line passes within the uncertainty of
                   the silhouette: then a hit near the closest approach is allowed */
                ldvec f = ld_sub(O, ldv(p->a));
                ld tca = -ld_dot(f, D) / ld_dot(D, D);
                h = g * r * r;
                S = max5(maxabs3(O), maxabs3(ldv(p->a)), r, fabsl(tca) * maxabs3(D), 0);
                if (-h / (2 * r) > REL * S) continue;
                tol = sqrtl(2 * r * REL * S) * 4 + REL * S;
                if (in_interval(tca, tol, tmin, tmax) == 0) continue;
                add_cand(c, &nc, i, tca, tol, 0);
                continue;
            }
            h = g * r * r;               /* r^2 - dist^2 */
            dist_excess = h / (2 * r);   /* about r - dist */
            cs = sqrtl(h > 0 ? h : 0) / r; /* cosine of incidence at both roots */
            if (cs < 1e-6L) cs = 1e-6L;
            for (k = 0; k < 2; k++) {
                ld t = k ? t1 : t0;
                int in_t;
                S = max5(maxabs3(O), maxabs3(ldv(p->a)), r, fabsl(t) * maxabs3(D), 0);
                /* near grazing the root's error grows like 1/cos, bounded by that of a
                   tangent root */
                tol = REL * S / cs + sqrtl(2 * r * REL * S) * 4;
                in_t = in_interval(t, tol, tmin, tmax);
                if (in_t == 0) continue;
                add_cand(c, &nc, i, t, tol, in_t == 1 && dist_excess > REL * S);
            }
        } else {
            ld t, cs, S, tol;
            int in_t;
            ldvec n = ld_norm(ldv(p->a));
            if (!ref_plane(ray->org, ray->dir, p->a, p->r, &t)) continue;
            cs = fabsl(ld_dot(n, D)) / ld_len(D);
            if (cs < 1e-9L) cs = 1e-9L;
            S = max5(maxabs3(O), fabsl((ld)p->r), fabsl(t) * maxabs3(D), 0, 0);
            tol = REL * S / cs;
            in_t = in_interval(t, tol, tmin, tmax);
            if (in_t == 0) continue;
            add_cand(c, &nc, i, t, tol, in_t == 1);
        }
    }
    return nc;
}

/* ---- the rays ---- */

static rt_real signed_zero(test_rng *r) { return (rng_u64(r) & 1) ? (rt_real)0.0 : -(rt_real)0.0; }

static rt_ray make_test_ray(const world *w, test_rng *r, int i)
{
    rt_vec3 o = rnd_point(r, -15, 15), d = rng_dir(r);
    int kind = i % 20;
    if (kind < 2) {
        /* axis-parallel, the zero components +0 or -0 */
        rt_real s = (rng_u64(r) & 1) ? 1 : -1;
        int axis = (int)(rng_u64(r) % 3);
        d.x = signed_zero(r);
        d.y = signed_zero(r);
        d.z = signed_zero(r);
        if (axis == 0) d.x = s; else if (axis == 1) d.y = s; else d.z = s;
    } else if (kind < 4) {
        /* one zero component */
        int axis = (int)(rng_u64(r) % 3);
        if (axis == 0) d.x = signed_zero(r); else if (axis == 1) d.y = signed_zero(r); else d.z = signed_zero(r);
        d = v_norm(d);
        if (axis == 0) d.x = signed_zero(r); else if (axis == 1) d.y = signed_zero(r); else d.z = signed_zero(r);
    } else if (kind < 6) {
        /* in the plane of an axis-aligned triangle: the origin exactly on a slab plane of
           every box bounded by that plane, the direction parallel to it */
        const prim *p = &w->p[w->axis_first + (int)(rng_u64(r) % (uint64_t)w->axis_count)];
        int axis = (p->a.x == p->b.x && p->a.x == p->c.x) ? 0 : (p->a.y == p->b.y && p->a.y == p->c.y) ? 1 : 2;
        if (axis == 0) { o.x = p->a.x; d.x = 0; } else if (axis == 1) { o.y = p->a.y; d.y = 0; } else { o.z = p->a.z; d.z = 0; }
        d = v_norm(d);
        if (axis == 0) d.x = signed_zero(r); else if (axis == 1) d.y = signed_zero(r); else d.z = signed_zero(r);
    } else if (kind < 8) {
        /* at a point inside a sliver */
        const prim *p = &w->p[w->sliver_first + (int)(rng_u64(r) % (uint64_t)w->sliver_count)];
        double bu = rng_range(r, 0.2, 0.6), bv = rng_range(r, 0.1, 0.3);
        rt_vec3 aim = v_add(p->a, v_add(v_mul(v_sub(p->b, p->a), (rt_real)bu), v_mul(v_sub(p->c, p->a), (rt_real)bv)));
        o = v_add(aim, rng_dir_len(r, 1, 20));
        d = v_norm(v_sub(aim, o));
    } else if (kind < 10) {
        /* through a shared edge of the height field, from above */
        int gi = (int)(rng_u64(r) % (GRID - 1)), gj = (int)(rng_u64(r) % (GRID - 1)), e = (int)(rng_u64(r) % 3);
        rt_vec3 P = w->grid[gj * GRID + gi];
        rt_vec3 Q = e == 0 ? w->grid[gj * GRID + gi + 1] : e == 1 ? w->grid[(gj + 1) * GRID + gi] : w->grid[(gj + 1) * GRID + gi + 1];
        rt_vec3 aim = v_add(P, v_mul(v_sub(Q, P), (rt_real)rng_range(r, 0.1, 0.9)));
        rt_vec3 up = rng_dir(r);
        if (up.y < 0) up.y = -up.y;
        up.y += (rt_real)0.3;
        o = v_add(aim, v_mul(v_norm(up), (rt_real)rng_range(r, 1, 25)));
        d = v_norm(v_sub(aim, o));
    }
    return make_ray(o, d, 0, (i % 5 == 0) ? (rt_real)rng_range(r, 0.5, 30) : TEST_TMAX);
}

static void test_against_brute_force(void)
{
    rt_scene *s = NULL;
    rt_material m = rt_material_default();
    rt_scene_info info;
    rt_context ctx;
    world w;
    test_rng rng;
    cand c[MAX_CAND];
    int mat, i, printed = 0;
    long und_kind[10] = { 0, 0, 0, 0, 0, 0, 0, 0, 0, 0 };
    long exact = 0, undecided = 0, ties = 0, bad_hit = 0, bad_t = 0, bad_occ = 0, hits = 0, occ_tested = 0;

    CHECK_INT(rt_scene_create(&s, NULL), RT_OK);
    CHECK_INT(rt_scene_add_material(s, &m, &mat), RT_OK);
    build(s, &w, mat);
    CHECK_INT(rt_scene_commit(s), RT_OK);
    memset(&info, 0, sizeof info);
    CHECK_INT(rt_scene_get_info(s, &info), RT_OK);
    CHECK_INT(info.triangles, w.triangles);
    CHECK_INT(info.spheres, w.spheres);
    CHECK_INT(info.planes, w.planes);
    CHECK_INT(info.objects, w.objects);
    CHECK_INT(info.rejected, 0);
    CHECK(info.features & RT_FEATURE_BVH);
    CHECK(info.bvh_nodes > 1);
    CHECK(info.bvh_depth > 1);
    make_context(&ctx, s);
    rng.s = 77;

    for (i = 0; i < N_RAYS; i++) {
        rt_ray ray = make_test_ray(&w, &rng, i);
        rt_hit h;
        int got, nc, k, best = -1, match = -1, any_def = 0, fail = 0;
        ld tstar = 1e300L;
        memset(&h, 0, sizeof h);
        got = rt_intersect(&ctx, &ray, &h);
        nc = reference(&w, &ray, 0, c);
        for (k = 0; k < nc; k++)
            if (c[k].definite && c[k].t < tstar) { tstar = c[k].t; best = k; any_def = 1; }
        if (got) {
            hits++;
            /* the candidate rt reports (a sphere has two roots: the nearer in t) */
            for (k = 0; k < nc; k++) {
                const prim *p = &w.p[c[k].prim];
                if (p->object == h.object && (p->type != P_TRI || p->index == h.prim) &&
                    (match < 0 || fabsl(c[k].t - (ld)h.t) < fabsl(c[match].t - (ld)h.t)))
                    match = k;
            }
            if (match < 0) {
                bad_hit++; fail = 1;
            } else {
                ld window = 0;
                if (best >= 0) {
                    window = TIE_REL * tstar;
                    if (c[match].tol + c[best].tol > window) window = c[match].tol + c[best].tol;
                }
                if (best >= 0 && c[match].t > tstar + window) { bad_hit++; fail = 1; }
                else if (fabsl((ld)h.t - c[match].t) > c[match].tol) { bad_t++; fail = 1; }
                else if (best >= 0 && match == best) exact++;
                else if (c[match].definite) ties++;
                else { undecided++; und_kind[i % 20 / 2]++; }
            }
        } else if (any_def) {
            bad_hit++; fail = 1;
        } else if (nc > 0) {
            undecided++; und_kind[i % 20 / 2]++;
        }
        if (fail && printed++ < 5) {
            printf("  ray %d: org (%.17g, %.17g, %.17g) dir (%.17g, %.17g, %.17g) tmax %.17g\n", i,
                   (double)ray.org.x, (double)ray.org.y, (double)ray.org.z, (double)ray.dir.x,
                   (double)ray.dir.y, (double)ray.dir.z, (double)ray.tmax);
            if (got) printf("    rt: object %d prim %u t %.17g\n", h.object, (unsigned)h.prim, (double)h.t);
            else printf("    rt: no hit\n");
            if (best >= 0)
                printf("    reference: object %d prim %u t %.17Lg (uncertainty %.3Lg)\n", w.p[c[best].prim].object,
                       (unsigned)w.p[c[best].prim].index, tstar, c[best].tol);
            else printf("    reference: no certain hit\n");
            if (match >= 0)
                printf("    reference for rt's primitive: t %.17Lg (uncertainty %.3Lg, %s)\n", c[match].t, c[match].tol,
                       c[match].definite ? "certain" : "undecidable");
        }

        /* rt_occluded on every fourth ray; no_shadow spheres do not count */
        if (i % 4 == 0) {
            int occ = rt_occluded(&ctx, &ray), def = 0, amb = 0;
            nc = reference(&w, &ray, 1, c);
            for (k = 0; k < nc; k++) {
                if (c[k].definite) def = 1;
                else amb = 1;
            }
            if (def || !amb) {
                occ_tested++;
                if (occ != def) bad_occ++;
            }
        }
    }
    printf("bvh: %d rays, %ld hits; %ld exactly the reference's closest, %ld ties, "
           "%ld undecidable (edge or silhouette within rounding), %ld wrong primitive or miss, %ld wrong t; "
           "rt_occluded: %ld compared, %ld wrong\n",
           N_RAYS, hits, exact, ties, undecided, bad_hit, bad_t, occ_tested, bad_occ);
    CHECK_INT(bad_hit, 0);
    CHECK_INT(bad_t, 0);
    CHECK_INT(bad_occ, 0);
    CHECK_INT(cand_overflow, 0);
    printf("undecidable: %ld of the rays through shared mesh edges, %ld in the planes of axis-aligned "
           "triangles, %ld aimed at slivers, %ld others\n", und_kind[4], und_kind[2], und_kind[3],
           und_kind[0] + und_kind[1] + und_kind[5] + und_kind[6] + und_kind[7] + und_kind[8] + und_kind[9]);
    CHECK(hits > N_RAYS / 4);
    CHECK(occ_tested > N_RAYS / 5);
    /* Outside the rays aimed at edges (shared mesh edges; the planes of axis-aligned
       triangles, met edge-on), undecidable cases must stay rare, or the comparison would
       say little; and the shared edges must really have been exercised. */
    CHECK(und_kind[0] + und_kind[1] + und_kind[5] + und_kind[6] + und_kind[7] + und_kind[8] + und_kind[9] < UNDECIDED_OTHER);
    CHECK(und_kind[3] < UNDECIDED_SLIVER);
    CHECK(und_kind[4] > N_RAYS / 100);
    rt_scene_destroy(s);
    free(w.p);
}

/* ---- determinism ---- */

static rt_scene *lit_scene(world *w)
{
    rt_scene *s = NULL;
    rt_material m = rt_material_default();
    rt_light l = rt_light_default();
    int mat;
    m.pigment.color[0] = rt_rgbft_rgb(0.7f, 0.6f, 0.5f);
    m.finish.phong = 0.5f;
    m.finish.reflection_min = m.finish.reflection_max = rt_rgb(0.2f, 0.2f, 0.2f);
    CHECK_INT(rt_scene_create(&s, NULL), RT_OK);
    CHECK_INT(rt_scene_add_material(s, &m, &mat), RT_OK);
    build(s, w, mat);
    l.position = rt_vec(20, 30, -25);
    CHECK_INT(rt_scene_add_light(s, &l, NULL), RT_OK);
    CHECK_INT(rt_scene_commit(s), RT_OK);
    return s;
}

static rt_result render_rows(const rt_scene *s, float *fb, int w, int h, int r0, int r1)
{
    rt_camera cam;
    rt_camera_desc cd;
    rt_render_desc rd;
    memset(&cd, 0, sizeof cd);
    cd.location = rt_vec(0, 5, -30);
    cd.look_at = rt_vec(0, -2, 0);
    cd.has_look_at = 1;
    cd.right = rt_vec((rt_real)((double)w / h), 0, 0);
    cd.up = rt_vec(0, 1, 0);
    CHECK_INT(rt_camera_init(&cam, &cd), RT_OK);
    memset(&rd, 0, sizeof rd);
    rd.width = w;
    rd.height = h;
    rd.row_begin = r0;
    rd.row_end = r1;
    rd.camera = &cam;
    rd.framebuffer = fb;
    return rt_render(s, &rd);
}

static void test_determinism(void)
{
    enum { IW = 64, IH = 48 };
    world w1, w2;
    rt_scene *s1 = lit_scene(&w1), *s2 = lit_scene(&w2);
    rt_scene_info a, b;
    size_t n = 3 * IW * IH, k;
    float *f1 = (float *)malloc(sizeof(float) * n), *f2 = (float *)malloc(sizeof(float) * n);
    float *f3 = (float *)malloc(sizeof(float) * n);
    int lit = 0, untouched = 1, y;

    memset(&a, 0, sizeof a);
    CHECK_INT(rt_scene_get_info(s1, &a), RT_OK);
    memset(&b, 0, sizeof b);
    CHECK_INT(rt_scene_get_info(s2, &b), RT_OK);
    CHECK_INT(a.spheres, b.spheres);
    CHECK_INT(a.triangles, b.triangles);
    CHECK_INT(a.planes, b.planes);
    CHECK_INT(a.objects, b.objects);
    CHECK_INT(a.lights, b.lights);
    CHECK_INT(a.materials, b.materials);
    CHECK_INT(a.rejected, b.rejected);
    CHECK_INT(a.bvh_nodes, b.bvh_nodes);
    CHECK_INT(a.bvh_depth, b.bvh_depth);
    CHECK_INT(a.features, b.features);

    CHECK_INT(render_rows(s1, f1, IW, IH, 0, 0), RT_OK);
    CHECK_INT(render_rows(s2, f2, IW, IH, 0, 0), RT_OK);
    CHECK(memcmp(f1, f2, sizeof(float) * n) == 0);
    for (k = 0; k < n; k++)
        if (f1[k] > 0.05f) lit++;
    CHECK(lit > (int)n / 4); /* the image shows the scene, not just the background */

    /* row ranges: the same pixels as one full render, and nothing outside the range */
    for (k = 0; k < n; k++) f3[k] = -7.0f;
    CHECK_INT(render_rows(s1, f3, IW, IH, 0, 17), RT_OK);
    CHECK_INT(render_rows(s1, f3, IW, IH, 31, IH), RT_OK);
    for (y = 17; y < 31; y++)
        for (k = 0; k < 3 * IW; k++)
            if (f3[3 * IW * y + k] != -7.0f) untouched = 0;
    CHECK(untouched);
    CHECK_INT(render_rows(s1, f3, IW, IH, 17, 18), RT_OK);
    CHECK_INT(render_rows(s1, f3, IW, IH, 18, 31), RT_OK);
    CHECK(memcmp(f1, f3, sizeof(float) * n) == 0);

    free(f1);
    free(f2);
    free(f3);
    free(w1.p);
    free(w2.p);
    rt_scene_destroy(s1);
    rt_scene_destroy(s2);
}

int main(int argc, char **argv)
{
    check_init(argc, argv);
    RUN(test_against_brute_force);
    RUN(test_determinism);
    return check_summary("bvh");
}
