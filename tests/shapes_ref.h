/* shapes_ref.h - what the tests of examples/rt_shapes.h's shapes (tests/test_shapes.c,
   test_poly.c, test_blob.c, test_curved.c, test_revolved.c, test_csg.c) share: a small deterministic generator, rt_vec3 arithmetic
   rounded as rt.h's own (whose helpers are private), the reference normal by central
   differences, and the check of a scene of user shapes through the BVH. Include it after
   check.h, rt.h and rt_shapes.h; define RNG_SEED first, the generator's start. */
#ifndef RT_TESTS_SHAPES_REF_H
#define RT_TESTS_SHAPES_REF_H

#include <float.h>
#include <math.h>
#include <stdio.h>
#include <string.h>

#if defined(__GNUC__) || defined(__clang__)
#define SHAPES_REF_UNUSED __attribute__((unused))
#else
#define SHAPES_REF_UNUSED
#endif

/* ---- a small deterministic generator ---- */
static unsigned long long rng_state = RNG_SEED;
static double rnd(void)
{
    rng_state = rng_state * 6364136223846793005ull + 1442695040888963407ull;
    return (double)(rng_state >> 11) / 9007199254740992.0;
}
static double rnd_in(double a, double b) { return a + (b - a) * rnd(); }

/* ---- rt_vec3 arithmetic in rt_real, rounded as rt.h's own ---- */
#ifdef RT_FLOAT
#define R_HUGE FLT_MAX
#define r_sqrt sqrtf
#define r_fabs fabsf
#else
#define R_HUGE DBL_MAX
#define r_sqrt sqrt
#define r_fabs fabs
#endif
SHAPES_REF_UNUSED static rt_vec3 vsub(rt_vec3 a, rt_vec3 b) { return rt_vec(a.x - b.x, a.y - b.y, a.z - b.z); }
SHAPES_REF_UNUSED static rt_vec3 vmul(rt_vec3 a, rt_real s) { return rt_vec(a.x * s, a.y * s, a.z * s); }
SHAPES_REF_UNUSED static rt_real vdot(rt_vec3 a, rt_vec3 b) { return a.x * b.x + a.y * b.y + a.z * b.z; }
SHAPES_REF_UNUSED static rt_vec3 vnorm(rt_vec3 a)
{
    rt_real l = r_sqrt(vdot(a, a));
    return l > 0 ? vmul(a, 1 / l) : a;
}
SHAPES_REF_UNUSED static rt_real vcomp(rt_vec3 a, int i) { return i == 0 ? a.x : i == 1 ? a.y : a.z; }
SHAPES_REF_UNUSED static rt_real vmaxabs(rt_vec3 a)
{
    rt_real x = r_fabs(a.x), y = r_fabs(a.y), z = r_fabs(a.z);
    return x > y ? (x > z ? x : z) : (y > z ? y : z);
}

/* ---- the references, in double ---- */
SHAPES_REF_UNUSED static double len3(const double *v) { return sqrt(v[0] * v[0] + v[1] * v[1] + v[2] * v[2]); }
SHAPES_REF_UNUSED static double dot3(const double *a, const double *b) { return a[0] * b[0] + a[1] * b[1] + a[2] * b[2]; }

/* The direction of f's gradient at p by central differences; f(ref, p) is a reference's
   implicit function. */
SHAPES_REF_UNUSED static void ref_gradient_dir(double (*f)(const void *ref, const double *p), const void *ref,
                                               const double *p, double *n)
{
    double h = 1e-6 * (1 + len3(p)), l;
    int k;
    for (k = 0; k < 3; k++) {
        double a[3], b[3];
        memcpy(a, p, sizeof a); memcpy(b, p, sizeof b);
        a[k] += h; b[k] -= h;
        n[k] = (f(ref, a) - f(ref, b)) / (2 * h);
    }
    l = len3(n);
    for (k = 0; k < 3; k++) n[k] /= l;
}

/* ---- a scene of user shapes ---- */

/* The rays of check_scene_rays: `rays` of them from points on z = -10 with |x| <= x,
   |y| <= y, towards +z with x and y components within +-spread before normalising; from each
   hit the reflected ray and, where through is set, the ray on through the surface; each
   secondary ray asks its shape for max_hits hits (at most 8). what names the shapes. */
typedef struct scene_rays {
    const char *what;
    int rays;
    double x, y, spread;
    int through, max_hits;
} scene_rays;

/* sc, committed, holds the n shapes, shapes[j] as object ids[j]. Each ray's closest hit by
   rt_intersect (through the BVH) must be the closest of the shapes' own hits, brute force:
   the same t, the same object; and no secondary ray from a hit (rt_offset_origin) may find
   its own surface again right where it starts. */
SHAPES_REF_UNUSED static void check_scene_rays(rt_scene *sc, const rt_shape *shapes, const int *ids, int n, scene_rays s)
{
    rt_context ctx;
    rt_render_desc rd;
    int i, agree = 0, self = 0, rays = 0;
    memset(&rd, 0, sizeof rd);
    rd.width = rd.height = 1;
    rt_context_init(&ctx, sc, &rd);
    for (i = 0; i < s.rays; i++) {
        rt_ray r;
        rt_hit h;
        rt_user_hit best, sh[8];
        int which = -1, got, want = 0, j;
        memset(&best, 0, sizeof best);
        r.org = rt_vec((rt_real)rnd_in(-s.x, s.x), (rt_real)rnd_in(-s.y, s.y), (rt_real)-10);
        r.dir = vnorm(rt_vec((rt_real)rnd_in(-s.spread, s.spread), (rt_real)rnd_in(-s.spread, s.spread), 1));
        r.tmin = 0; r.tmax = (rt_real)R_HUGE;
        got = rt_intersect(&ctx, &r, &h);
        for (j = 0; j < n; j++) {
            rt_user_hit uh;
            if (rt_shape_intersect(&shapes[j], &r, &uh, 1) && (!want || uh.t < best.t)) { best = uh; which = j; want = 1; }
        }
        if (got == want && (!got || (h.t == best.t && h.object == ids[which]))) agree++;
        if (got) {
            rt_vec3 d = r.dir, nn = h.ng, dirs[2];
            int m, k, ns;
            dirs[0] = vsub(d, vmul(nn, 2 * vdot(d, nn)));
            dirs[1] = d;
            rays++;
            for (m = 0; m < (s.through ? 2 : 1); m++) {
                rt_ray s2;
                s2.org = rt_offset_origin(&h, dirs[m]); s2.dir = dirs[m]; s2.tmin = 0; s2.tmax = (rt_real)R_HUGE;
                ns = rt_shape_intersect(&shapes[which], &s2, sh, s.max_hits);
                /* a hit right where the ray starts is the surface found again */
                for (k = 0; k < ns; k++)
                    if (sh[k].t < 1e-7 * (rt_real)(1 + vmaxabs(h.p))) { self++; break; }
            }
        }
    }
    printf("scene of %d %s: rt_intersect agrees with the shapes' own closest hit on %d of %d rays; "
           "%d of %d %s found their own surface again\n", n, s.what, agree, s.rays, self, rays,
           s.through ? "secondary ray pairs" : "reflected rays");
    CHECK_INT(agree, s.rays);
    CHECK(rays > s.rays / 10);
    CHECK_INT(self, 0);
}

#endif
