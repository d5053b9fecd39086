/* bench.c - `make bench`: rt's BVH build and traversal against Embree 3 on the same rays,
   and renders of the scenes in scenes/ against POV-Ray (each renderer's own trace time, and
   the whole process beside it).

       bench [--quick] [--reps N] [--out FILE] [--povray-only | --no-povray] [--scenes NAME,...]

   Meshes: the Stanford bunny (examples/data/bunny.obj) and the bumpy torus of
   validate/harness/gen_scene.c at 10k to 4M triangles. Both come from gen_scene.c's own reader and
   generator (included below), so every vertex is on its 2^-14 grid and exact in float: rt's
   double build, its float build and Embree see the same geometry.

   Rays, the same for every system: 1024 x 768 primary rays of a pinhole camera that frames
   the mesh; at each primary hit (Embree's, the reference) one cosine-weighted diffuse ray
   about the geometric normal, and, where the surface faces it, one shadow ray to a point
   light. They are stored in float, as Embree takes them.

   Systems, alternating within each repetition so that a busy machine slows all alike:
   rt in double and float, each built three ways (AVX2 flags; the compiler's defaults, which
   on x86-64 means SSE2; RT_NO_SIMD, the portable C99 path),
   and Embree 3 (rtcIntersect1 / rtcOccluded1) at build quality medium and high. Figures are
   medians over the repetitions. Every rt hit is checked against Embree medium's on the same
   ray: hit or miss, and the closest-hit distance within 1e-5 relative.

   Packets: the same camera's rays in 8 x 8 pixel tiles (4 x 4 tiles inside them), with the
   diffuse and shadow rays of their hits in that order, through rt_intersect_packet() /
   rt_occluded_packet() in packets of 16 and 64 consecutive rays and through Embree's
   rtcIntersect8/16 and rtcOccluded8/16 in packets of 8 and 16; one thread, the least
   processor time of the repetitions, each answer checked as above.

   Output: a report on stdout (with `ratio <what> rt/embree = <x>` lines) and
   build/bench/results.json. Benchmarks only: nothing here is a test and nothing fails on a
   slow figure. */
#if !defined(_POSIX_C_SOURCE)
#define _POSIX_C_SOURCE 200809L
#endif
#include "bench.h"

#include <embree3/rtcore.h>
#include <errno.h>
#include <math.h>
#include <stdarg.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <sys/stat.h>
#include <sys/wait.h>
#include <time.h>
#include <unistd.h>
#ifdef _OPENMP
#include <omp.h>
#endif

/* gen_scene.c's mesh reader and generator, reused rather than copied: its main() is renamed
   so that this program has its own. */
#define main gen_scene_main
#include "validate/harness/gen_scene.c"
#undef main

#define BENCH_W 1024
#define BENCH_H 768
#define MAX_REPS 15
#define MAX_SYS 10
#define MAX_THREADS 64
#define REL_TOL 1e-5

enum { RAY_PRIMARY, RAY_DIFFUSE, RAY_SHADOW, RAY_KINDS };
static const char *ray_name[RAY_KINDS] = {"primary", "diffuse", "shadow"};

static int cores(void)
{
#ifdef _OPENMP
    return omp_get_num_procs();
#else
    return 1;
#endif
}

static int cmp_double(const void *a, const void *b)
{
    double x = *(const double *)a, y = *(const double *)b;
    return x < y ? -1 : x > y;
}
static double median(const double *v, int n)
{
    double s[MAX_REPS];
    if (n <= 0) return NAN;
    memcpy(s, v, (size_t)n * sizeof *s);
    qsort(s, (size_t)n, sizeof *s, cmp_double);
    return n % 2 ? s[n / 2] : 0.5 * (s[n / 2 - 1] + s[n / 2]);
}

/* ---- the JSON report: written as it goes, one object per figure ---- */
static FILE *json;
static int json_first = 1;
static void json_rec(const char *fmt, ...)
{
    va_list ap;
    if (!json) return;
    fputs(json_first ? "\n    {" : ",\n    {", json);
    json_first = 0;
    va_start(ap, fmt);
    vfprintf(json, fmt, ap);
    va_end(ap);
    fputc('}', json);
}

/* A ratio line for the report and the JSON file. */
static void ratio(const char *mesh, const char *what, const char *a, const char *b, double x)
{
    printf("ratio %s %s (%s vs %s) rt/%s = %.3f\n", mesh, what, a, b,
           strncmp(b, "embree", 6) == 0 ? "embree" : "povray", x);
    json_rec("\"kind\": \"ratio\", \"mesh\": \"%s\", \"what\": \"%s\", \"rt\": \"%s\", "
             "\"other\": \"%s\", \"value\": %.4f", mesh, what, a, b, x);
}

/* ---- Embree ---- */
typedef struct emb_monitor { long long live; } emb_monitor;
static emb_monitor emb_mem;
static bool emb_monitor_fn(void *user, ssize_t bytes, bool post)
{
    (void)post;
    ((emb_monitor *)user)->live += (long long)bytes;
    return true;
}

typedef struct emb_scene {
    RTCScene scene;
    float *verts;
} emb_scene;

static emb_scene *emb_create(RTCDevice dev, int threads, const bench_mesh *m, enum RTCBuildQuality q,
                             double *build_s, size_t *bytes)
{
    emb_scene *e = (emb_scene *)calloc(1, sizeof *e);
    RTCGeometry g;
    long long before;
    size_t i;
    double t0;
    e->verts = (float *)malloc((3 * m->vertex_count + 4) * sizeof(float)); /* Embree reads 16 bytes */
    for (i = 0; i < 3 * m->vertex_count; i++) e->verts[i] = (float)m->positions[i];
    before = emb_mem.live;
    e->scene = rtcNewScene(dev);
    rtcSetSceneBuildQuality(e->scene, q);
    g = rtcNewGeometry(dev, RTC_GEOMETRY_TYPE_TRIANGLE);
    rtcSetGeometryBuildQuality(g, q);
    rtcSetSharedGeometryBuffer(g, RTC_BUFFER_TYPE_VERTEX, 0, RTC_FORMAT_FLOAT3, e->verts, 0,
                               3 * sizeof(float), m->vertex_count);
    rtcSetSharedGeometryBuffer(g, RTC_BUFFER_TYPE_INDEX, 0, RTC_FORMAT_UINT3, m->indices, 0,
                               3 * sizeof(uint32_t), m->triangle_count);
    rtcCommitGeometry(g);
    rtcAttachGeometry(e->scene, g);
    rtcReleaseGeometry(g);
    t0 = bench_clock(threads, 0);
    rtcCommitScene(e->scene);
    *build_s = bench_clock(threads, 0) - t0;
    *bytes = (size_t)(emb_mem.live - before);
    return e;
}

static void emb_destroy(emb_scene *e)
{
    if (!e) return;
    rtcReleaseScene(e->scene);
    free(e->verts);
    free(e);
}

static void emb_trace_range(RTCScene sc, const bench_ray *rays, size_t lo, size_t hi,
                            bench_hit *hits, int any, int coherent)
{
    struct RTCIntersectContext ctx;
    size_t i;
    rtcInitIntersectContext(&ctx);
    if (coherent) ctx.flags = RTC_INTERSECT_CONTEXT_FLAG_COHERENT;
    for (i = lo; i < hi; i++) {
        const bench_ray *r = &rays[i];
        struct RTCRayHit rh;
        rh.ray.org_x = r->org[0]; rh.ray.org_y = r->org[1]; rh.ray.org_z = r->org[2];
        rh.ray.dir_x = r->dir[0]; rh.ray.dir_y = r->dir[1]; rh.ray.dir_z = r->dir[2];
        rh.ray.tnear = r->tmin; rh.ray.tfar = r->tmax;
        rh.ray.time = 0; rh.ray.mask = 0xffffffffu; rh.ray.id = 0; rh.ray.flags = 0;
        if (any) {
            rtcOccluded1(sc, &ctx, &rh.ray);
            hits[i].t = rh.ray.tfar < 0 ? 0.0f : INFINITY;
        } else {
            rh.hit.geomID = RTC_INVALID_GEOMETRY_ID;
            rh.hit.instID[0] = RTC_INVALID_GEOMETRY_ID;
            rtcIntersect1(sc, &ctx, &rh);
            if (rh.hit.geomID != RTC_INVALID_GEOMETRY_ID) {
                hits[i].t = rh.ray.tfar;
                hits[i].prim = rh.hit.primID;
                hits[i].ng[0] = rh.hit.Ng_x; hits[i].ng[1] = rh.hit.Ng_y; hits[i].ng[2] = rh.hit.Ng_z;
            } else {
                hits[i].t = INFINITY;
            }
        }
    }
}

static void emb_trace(emb_scene *e, const bench_ray *rays, size_t n, bench_hit *hits, int any,
                      int coherent, int threads)
{
#ifdef _OPENMP
    if (threads > 1) {
        const size_t block = 1024;
        long nb = (long)((n + block - 1) / block), k;
#pragma omp parallel for schedule(dynamic, 1) num_threads(threads)
        for (k = 0; k < nb; k++) {
            size_t lo = (size_t)k * block, hi = lo + block < n ? lo + block : n;
            emb_trace_range(e->scene, rays, lo, hi, hits, any, coherent);
        }
        return;
    }
#else
    (void)threads;
#endif
    emb_trace_range(e->scene, rays, 0, n, hits, any, coherent);
}

/* Packets of 8 or 16 consecutive rays through rtcIntersect8/16 and rtcOccluded8/16, the same
   packets rt's trace_packets() takes. */
#define EMB_PACKET(N)                                                                                  \
    static void emb_trace##N(RTCScene sc, const bench_ray *rays, size_t n, bench_hit *hits, int any,  \
                             int coherent)                                                             \
    {                                                                                                  \
        struct RTCIntersectContext ctx;                                                                \
        size_t lo;                                                                                     \
        rtcInitIntersectContext(&ctx);                                                                 \
        if (coherent) ctx.flags = RTC_INTERSECT_CONTEXT_FLAG_COHERENT;                                 \
        for (lo = 0; lo < n; lo += N) {                                                                \
            struct RTCRayHit##N rh;                                                                    \
            RTC_ALIGN(64) int valid[N]; /* aligned, as Embree requires */                                \
            int k;                                                                                     \
            for (k = 0; k < N; k++) {                                                                  \
                const bench_ray *r = &rays[lo + k < n ? lo + k : n - 1];                               \
                valid[k] = lo + k < n ? -1 : 0;                                                        \
                rh.ray.org_x[k] = r->org[0]; rh.ray.org_y[k] = r->org[1]; rh.ray.org_z[k] = r->org[2]; \
                rh.ray.dir_x[k] = r->dir[0]; rh.ray.dir_y[k] = r->dir[1]; rh.ray.dir_z[k] = r->dir[2]; \
                rh.ray.tnear[k] = r->tmin; rh.ray.tfar[k] = r->tmax;                                   \
                rh.ray.time[k] = 0; rh.ray.mask[k] = 0xffffffffu; rh.ray.id[k] = 0; rh.ray.flags[k] = 0; \
                rh.hit.geomID[k] = RTC_INVALID_GEOMETRY_ID; rh.hit.instID[0][k] = RTC_INVALID_GEOMETRY_ID; \
            }                                                                                          \
            if (any) rtcOccluded##N(valid, sc, &ctx, &rh.ray);                                         \
            else rtcIntersect##N(valid, sc, &ctx, &rh);                                                \
            for (k = 0; k < N && lo + k < n; k++) {                                                    \
                bench_hit *h = &hits[lo + k];                                                          \
                if (any) { h->t = rh.ray.tfar[k] < 0 ? 0.0f : INFINITY; continue; }                    \
                if (rh.hit.geomID[k] == RTC_INVALID_GEOMETRY_ID) { h->t = INFINITY; continue; }        \
                h->t = rh.ray.tfar[k]; h->prim = rh.hit.primID[k];                                     \
                h->ng[0] = rh.hit.Ng_x[k]; h->ng[1] = rh.hit.Ng_y[k]; h->ng[2] = rh.hit.Ng_z[k];       \
            }                                                                                          \
        }                                                                                              \
    }
EMB_PACKET(8)
EMB_PACKET(16)

/* ---- a system under test: an rt configuration or an Embree build quality ---- */
typedef struct sys {
    const char *name;
    const bench_rt_api *rt;        /* NULL: Embree */
    enum RTCBuildQuality quality;
    /* per mesh */
    void *rs;
    emb_scene *es;
    double add_s;
    double build[MAX_REPS], build_mt[MAX_REPS];      /* processor time; wall clock */
    int nbuild, nbuild_mt;
    size_t bytes, nodes;
    double cpu[RAY_KINDS][MAX_REPS];                 /* one thread: processor time */
    double wall[RAY_KINDS][MAX_THREADS + 1][MAX_REPS];
    int ncpu[RAY_KINDS], nwall[RAY_KINDS][MAX_THREADS + 1];
    bench_counts counts[RAY_KINDS];
    long bad[RAY_KINDS], hitmiss[RAY_KINDS];
    long judged[RAY_KINDS], judged_self[RAY_KINDS], judged_ref[RAY_KINDS]; /* by brute force */
    bench_hit *primary;            /* rt: the primary hits of the single-threaded build */
    long mt_differ;                /* rt: primary hits of the threaded build that differ */
} sys;

static RTCDevice dev1, devn;       /* Embree with one thread, and with all */

static void sys_create(sys *s, const bench_mesh *m, int threads, double *build_s, size_t *bytes)
{
    size_t nodes = 0;
    if (s->rt) {
        s->rs = s->rt->create(m, threads, &s->add_s, build_s, bytes, &nodes);
        if (!s->rs) { fprintf(stderr, "bench: %s: could not build the scene\n", s->name); exit(1); }
        s->nodes = nodes;
    } else {
        s->es = emb_create(threads > 1 ? devn : dev1, threads, m, s->quality, build_s, bytes);
    }
}

static void sys_destroy(sys *s)
{
    if (s->rt) s->rt->destroy(s->rs);
    else emb_destroy(s->es);
    s->rs = NULL;
    s->es = NULL;
}

static void sys_trace(sys *s, int kind, const bench_ray *rays, size_t n, bench_hit *hits,
                      int threads)
{
    if (s->rt) {
        bench_counts c;
        s->rt->trace(s->rs, rays, n, hits, kind == RAY_SHADOW, threads, &c);
        s->counts[kind] = c;
    } else {
        emb_trace(s->es, rays, n, hits, kind == RAY_SHADOW, kind == RAY_PRIMARY, threads);
    }
}

static double wall_now(void) { return bench_clock(2, 0); }

/* ---- rays ---- */
typedef struct vec { double x, y, z; } vec;
static vec v3(double x, double y, double z) { vec v; v.x = x; v.y = y; v.z = z; return v; }
static vec vadd(vec a, vec b) { return v3(a.x + b.x, a.y + b.y, a.z + b.z); }
static vec vsub(vec a, vec b) { return v3(a.x - b.x, a.y - b.y, a.z - b.z); }
static vec vmul(vec a, double s) { return v3(a.x * s, a.y * s, a.z * s); }
static double vdot(vec a, vec b) { return a.x * b.x + a.y * b.y + a.z * b.z; }
static vec vcross(vec a, vec b) { return v3(a.y * b.z - a.z * b.y, a.z * b.x - a.x * b.z, a.x * b.y - a.y * b.x); }
static vec vnorm(vec a) { return vmul(a, 1 / sqrt(vdot(a, a))); }

static void set_ray(bench_ray *r, vec o, vec d, float tmax)
{
    r->org[0] = (float)o.x; r->org[1] = (float)o.y; r->org[2] = (float)o.z;
    r->dir[0] = (float)d.x; r->dir[1] = (float)d.y; r->dir[2] = (float)d.z;
    r->tmin = 0;
    r->tmax = tmax;
}

typedef struct rayset {
    bench_ray *r[RAY_KINDS];
    size_t n[RAY_KINDS];
    bench_hit *ref[RAY_KINDS];     /* Embree medium's answers */
    vec centre;
    double radius;
} rayset;

static void mesh_bounds(const bench_mesh *m, vec *centre, double *radius)
{
    double lo[3] = {1e300, 1e300, 1e300}, hi[3] = {-1e300, -1e300, -1e300};
    size_t i;
    int k;
    for (i = 0; i < m->vertex_count; i++)
        for (k = 0; k < 3; k++) {
            double v = m->positions[3 * i + k];
            if (v < lo[k]) lo[k] = v;
            if (v > hi[k]) hi[k] = v;
        }
    *centre = v3((lo[0] + hi[0]) / 2, (lo[1] + hi[1]) / 2, (lo[2] + hi[2]) / 2);
    *radius = 0.5 * sqrt((hi[0] - lo[0]) * (hi[0] - lo[0]) + (hi[1] - lo[1]) * (hi[1] - lo[1]) +
                         (hi[2] - lo[2]) * (hi[2] - lo[2]));
}

/* Primary rays: a pinhole camera in front of and above the mesh, whose vertical field of
   view (40 degrees) just holds the bounding sphere. */
static void make_primary(rayset *rs)
{
    vec fwd = vnorm(v3(-0.25, -0.35, 1)), up0 = v3(0, 1, 0), right, up, eye;
    double half = tan(20 * 3.14159265358979323846 / 180), dist = rs->radius / sin(20 * 3.14159265358979323846 / 180);
    int x, y;
    right = vnorm(vcross(up0, fwd));
    up = vcross(fwd, right);
    eye = vsub(rs->centre, vmul(fwd, dist));
    rs->n[RAY_PRIMARY] = (size_t)BENCH_W * BENCH_H;
    rs->r[RAY_PRIMARY] = (bench_ray *)malloc(rs->n[RAY_PRIMARY] * sizeof(bench_ray));
    for (y = 0; y < BENCH_H; y++)
        for (x = 0; x < BENCH_W; x++) {
            double u = (2 * (x + 0.5) / BENCH_W - 1) * half * BENCH_W / BENCH_H;
            double v = (1 - 2 * (y + 0.5) / BENCH_H) * half;
            vec d = vnorm(vadd(fwd, vadd(vmul(right, u), vmul(up, v))));
            set_ray(&rs->r[RAY_PRIMARY][(size_t)y * BENCH_W + x], eye, d, INFINITY);
        }
}

static uint64_t mix(uint64_t z)
{
    z = (z ^ (z >> 30)) * 0xbf58476d1ce4e5b9ull;
    z = (z ^ (z >> 27)) * 0x94d049bb133111ebull;
    return z ^ (z >> 31);
}
static double unit(uint64_t i, int k) { return (double)(mix(i * 0x9e3779b97f4a7c15ull + (uint64_t)k + 1) >> 11) / 9007199254740992.0; }

/* The secondary rays of every primary hit: a cosine-weighted diffuse ray, and a shadow ray
   to the light where the surface faces it. Both start a little off the surface (1e-5 of the
   mesh's size, along the normal on the side the primary ray came from). */
static void make_secondary(rayset *rs)
{
    size_t i, np = rs->n[RAY_PRIMARY], nd = 0, ns = 0;
    vec light = vadd(rs->centre, vmul(v3(-1.5, 3.0, -2.0), rs->radius));
    double eps = 1e-5 * rs->radius;
    rs->r[RAY_DIFFUSE] = (bench_ray *)malloc(np * sizeof(bench_ray));
    rs->r[RAY_SHADOW] = (bench_ray *)malloc(np * sizeof(bench_ray));
    for (i = 0; i < np; i++) {
        const bench_ray *pr = &rs->r[RAY_PRIMARY][i];
        const bench_hit *h = &rs->ref[RAY_PRIMARY][i];
        vec o, d, n, p, t, b, l;
        double r1, r2, sr, len;
        if (h->t == INFINITY) continue;
        o = v3(pr->org[0], pr->org[1], pr->org[2]);
        d = v3(pr->dir[0], pr->dir[1], pr->dir[2]);
        n = vnorm(v3(h->ng[0], h->ng[1], h->ng[2]));
        if (vdot(n, d) > 0) n = vmul(n, -1);
        p = vadd(vadd(o, vmul(d, h->t)), vmul(n, eps));
        t = vnorm(fabs(n.x) > 0.5 ? vcross(n, v3(0, 1, 0)) : vcross(n, v3(1, 0, 0)));
        b = vcross(n, t);
        r1 = unit(i, 0); r2 = unit(i, 1); sr = sqrt(r1);
        d = vadd(vadd(vmul(t, sr * cos(6.283185307179586 * r2)), vmul(b, sr * sin(6.283185307179586 * r2))),
                 vmul(n, sqrt(1 - r1)));
        set_ray(&rs->r[RAY_DIFFUSE][nd++], p, vnorm(d), INFINITY);
        l = vsub(light, p);
        len = sqrt(vdot(l, l));
        if (vdot(l, n) > 0) set_ray(&rs->r[RAY_SHADOW][ns++], p, vmul(l, 1 / len), (float)(len * (1 - 1e-6)));
    }
    rs->n[RAY_DIFFUSE] = nd;
    rs->n[RAY_SHADOW] = ns;
}

static void rayset_free(rayset *rs)
{
    int k;
    for (k = 0; k < RAY_KINDS; k++) { free(rs->r[k]); free(rs->ref[k]); }
    memset(rs, 0, sizeof *rs);
}

/* A referee for the rays where rt and Embree disagree: every triangle in long double
   (Moeller-Trumbore without an epsilon, edges included), so that a disagreement can be
   told apart from a wrong answer. The closest t, or INFINITY. */
static float brute_closest(const bench_mesh *m, const bench_ray *r, int any)
{
    long double best = INFINITY, o[3], d[3];
    size_t i;
    int k;
    for (k = 0; k < 3; k++) { o[k] = r->org[k]; d[k] = r->dir[k]; }
    for (i = 0; i < m->triangle_count; i++) {
        const double *a = m->positions + 3 * (size_t)m->indices[3 * i];
        const double *b = m->positions + 3 * (size_t)m->indices[3 * i + 1];
        const double *c = m->positions + 3 * (size_t)m->indices[3 * i + 2];
        long double e1[3], e2[3], p[3], q[3], s0[3], det, u, v, t;
        for (k = 0; k < 3; k++) { e1[k] = (long double)b[k] - a[k]; e2[k] = (long double)c[k] - a[k]; s0[k] = o[k] - a[k]; }
        p[0] = d[1] * e2[2] - d[2] * e2[1]; p[1] = d[2] * e2[0] - d[0] * e2[2]; p[2] = d[0] * e2[1] - d[1] * e2[0];
        det = e1[0] * p[0] + e1[1] * p[1] + e1[2] * p[2];
        if (det == 0) continue;
        u = (s0[0] * p[0] + s0[1] * p[1] + s0[2] * p[2]) / det;
        if (u < 0 || u > 1) continue;
        q[0] = s0[1] * e1[2] - s0[2] * e1[1]; q[1] = s0[2] * e1[0] - s0[0] * e1[2]; q[2] = s0[0] * e1[1] - s0[1] * e1[0];
        v = (d[0] * q[0] + d[1] * q[1] + d[2] * q[2]) / det;
        if (v < 0 || u + v > 1) continue;
        t = (e2[0] * q[0] + e2[1] * q[1] + e2[2] * q[2]) / det;
        if (t > r->tmin && t < r->tmax && t < best) {
            best = t;
            if (any) break;
        }
    }
    return (float)best;
}

static int same_t(float a, float b, int any)
{
    if ((a == INFINITY) != (b == INFINITY)) return 0;
    return any || a == INFINITY || fabs((double)a - b) <= REL_TOL * fabs((double)b);
}

/* Disagreements with the reference: a hit against a miss, or closest-hit distances more than
   1e-5 apart relative to the distance (any-hit rays: occluded or not). The first few are
   refereed by brute force. */
#define MAX_REFEREE 40
static void compare(sys *s, int kind, const rayset *rs, const bench_hit *got, const bench_mesh *m)
{
    size_t i;
    long bad = 0, hm = 0, judged = 0, ok_self = 0, ok_ref = 0;
    int any = kind == RAY_SHADOW;
    for (i = 0; i < rs->n[kind]; i++) {
        float a = got[i].t, b = rs->ref[kind][i].t;
        if (same_t(a, b, any)) continue;
        bad++;
        hm += (a == INFINITY) != (b == INFINITY);
        if (judged < MAX_REFEREE) {
            float t = brute_closest(m, &rs->r[kind][i], any);
            judged++;
            ok_self += same_t(a, t, any);
            ok_ref += same_t(b, t, any);
        }
    }
    s->bad[kind] = bad;
    s->hitmiss[kind] = hm;
    s->judged[kind] = judged;
    s->judged_self[kind] = ok_self;
    s->judged_ref[kind] = ok_ref;
}

/* ---- options, and the figures kept for the summary ---- */
typedef struct options {
    int reps, quick, povray, meshes, pov_reps;
    double pov_target;             /* seconds of trace without antialiasing, both renderers */
    const char *out;
    const char *scenes_only;       /* --scenes-only DIR: only copy and generate the scenes */
    const char *only_sys, *only_mesh, *only_scene; /* comma-separated names, NULL: all */
} options;

/* Whether name is in the comma-separated list (NULL: every name is). */
static int listed(const char *list, const char *name)
{
    size_t n = strlen(name);
    const char *p = list;
    if (!list) return 1;
    while ((p = strstr(p, name)) != NULL) {
        if ((p == list || p[-1] == ',') && (p[n] == ',' || p[n] == 0)) return 1;
        p += n;
    }
    return 0;
}

#define MAX_FIG 128
typedef struct figure {
    char mesh[32], sys[32];
    double tris, build, build_mt, bytes;
    double mrays[RAY_KINDS], mrays_mt[RAY_KINDS], scaling[RAY_KINDS], ns[RAY_KINDS];
    long bad[RAY_KINDS];
} figure;
static figure figs[MAX_FIG];
static int nfigs;

static const figure *fig_of(const char *mesh, const char *sysname)
{
    int i;
    for (i = 0; i < nfigs; i++)
        if (!strcmp(figs[i].mesh, mesh) && !strcmp(figs[i].sys, sysname)) return &figs[i];
    return NULL;
}

/* ---- packets: the rays of 8 x 8 pixel tiles, each in 4 x 4 tiles row by row, so that 8
   consecutive rays are 4 x 2 pixels, 16 are 4 x 4 and 64 are 8 x 8; the secondary rays of
   the tiles' hits in the same order (a shadow packet goes from a tile's hits to the light). */
static void make_tiled(const rayset *rs, rayset *t, emb_scene *ref)
{
    size_t n = 0;
    int tx, ty, sx, sy, x, y, k;
    memset(t, 0, sizeof *t);
    t->centre = rs->centre;
    t->radius = rs->radius;
    t->n[RAY_PRIMARY] = rs->n[RAY_PRIMARY];
    t->r[RAY_PRIMARY] = (bench_ray *)malloc(rs->n[RAY_PRIMARY] * sizeof(bench_ray));
    t->ref[RAY_PRIMARY] = (bench_hit *)malloc(rs->n[RAY_PRIMARY] * sizeof(bench_hit));
    for (ty = 0; ty < BENCH_H; ty += 8)
        for (tx = 0; tx < BENCH_W; tx += 8)
            for (sy = ty; sy < ty + 8; sy += 4)
                for (sx = tx; sx < tx + 8; sx += 4)
                    for (y = sy; y < sy + 4; y++)
                        for (x = sx; x < sx + 4; x++, n++) {
                            t->r[RAY_PRIMARY][n] = rs->r[RAY_PRIMARY][(size_t)y * BENCH_W + x];
                            t->ref[RAY_PRIMARY][n] = rs->ref[RAY_PRIMARY][(size_t)y * BENCH_W + x];
                        }
    make_secondary(t);
    for (k = RAY_DIFFUSE; k < RAY_KINDS; k++) {
        t->ref[k] = (bench_hit *)malloc((t->n[k] ? t->n[k] : 1) * sizeof(bench_hit));
        emb_trace_range(ref->scene, t->r[k], 0, t->n[k], t->ref[k], k == RAY_SHADOW, 0);
    }
}

/* rt's packets of 16 and 64 against Embree's rtcIntersect8/16 (rtcOccluded8/16), one thread,
   processor time; least of the repetitions (the machine may be shared). Every answer is
   checked against Embree medium's single rays as compare() does. */
static void bench_packets(const char *label, const bench_mesh *m, sys *systems, int nsys, int reps,
                          const rayset *t, bench_hit *hits)
{
    static const int rt_sizes[2] = {16, 64}, emb_sizes[2] = {8, 16};
    double best[MAX_SYS][2][RAY_KINDS];
    long bad[MAX_SYS][2][RAY_KINDS];
    int i, j, k, r;
    double b;
    size_t by;
    printf("packets (tiles of the same rays; 1 thread, least of %d, Mrays/s; diffuse rays are not coherent):\n", reps);
    for (i = 0; i < nsys; i++) sys_create(&systems[i], m, 1, &b, &by);
    for (i = 0; i < nsys; i++)
        for (j = 0; j < 2; j++)
            for (k = 0; k < RAY_KINDS; k++) { best[i][j][k] = INFINITY; bad[i][j][k] = 0; }
    for (r = 0; r < reps; r++)
        for (i = 0; i < nsys; i++) {
            sys *s = &systems[(i + r) % nsys];
            int si = (i + r) % nsys;
            for (j = 0; j < 2; j++)
                for (k = 0; k < RAY_KINDS; k++) {
                    double c0 = bench_clock(1, 1), c;
                    bench_counts cn;
                    size_t q;
                    if (s->rt) s->rt->trace_packets(s->rs, t->r[k], t->n[k], hits, k == RAY_SHADOW, rt_sizes[j], &cn);
                    else if (j == 0) emb_trace8(s->es->scene, t->r[k], t->n[k], hits, k == RAY_SHADOW, k != RAY_DIFFUSE);
                    else emb_trace16(s->es->scene, t->r[k], t->n[k], hits, k == RAY_SHADOW, k != RAY_DIFFUSE);
                    c = bench_clock(1, 1) - c0;
                    if (c < best[si][j][k]) best[si][j][k] = c;
                    if (r == 0)
                        for (q = 0; q < t->n[k]; q++) bad[si][j][k] += !same_t(hits[q].t, t->ref[k][q].t, k == RAY_SHADOW);
                }
        }
    for (i = 0; i < nsys; i++) sys_destroy(&systems[i]);
    printf("%-20s %-26s | %-26s | %s\n", "system", "packets p d s", "packets p d s", "disagree");
    for (i = 0; i < nsys; i++) {
        printf("%-20s", systems[i].name);
        for (j = 0; j < 2; j++) {
            printf(" %2d:", systems[i].rt ? rt_sizes[j] : emb_sizes[j]);
            for (k = 0; k < RAY_KINDS; k++) printf(" %7.2f", 1e-6 * (double)t->n[k] / best[i][j][k]);
            printf(j ? " |" : " | ");
        }
        for (j = 0; j < 2; j++) printf(" %ld %ld %ld%s", bad[i][j][0], bad[i][j][1], bad[i][j][2], j ? "" : ";");
        printf("\n");
        for (j = 0; j < 2; j++)
            for (k = 0; k < RAY_KINDS; k++)
                json_rec("\"kind\": \"packets\", \"mesh\": \"%s\", \"system\": \"%s\", \"size\": %d, \"rays\": \"%s\", "
                         "\"mrays_1_thread\": %.4f, \"disagreements\": %ld", label, systems[i].name,
                         systems[i].rt ? rt_sizes[j] : emb_sizes[j], ray_name[k],
                         1e-6 * (double)t->n[k] / best[i][j][k], bad[i][j][k]);
    }
    for (i = 0; i < nsys; i++) {
        int e;
        if (!systems[i].rt) continue;
        for (e = 0; e < nsys; e++) {
            if (systems[e].rt || systems[e].quality != RTC_BUILD_QUALITY_MEDIUM) continue;
            for (j = 0; j < 2; j++)
                for (k = 0; k < RAY_KINDS; k++) {
                    char what[96], other[64];
                    if (k == RAY_DIFFUSE) continue;
                    snprintf(what, sizeof what, "%s Mrays/s 1 thread, packets of %d", ray_name[k], rt_sizes[j]);
                    snprintf(other, sizeof other, "embree-medium rtc%s16", k == RAY_SHADOW ? "Occluded" : "Intersect");
                    ratio(label, what, systems[i].name, other, best[e][1][k] / best[i][j][k]);
                }
        }
    }
    fflush(stdout);
}

/* ---- one mesh through every system ---- */
static void bench_mesh_run(const char *label, const bench_mesh *m, sys *systems, int nsys, int reps)
{
    rayset rs, tiled;
    bench_hit *hits;
    emb_scene *ref;
    double tb, mt = 1e-6 * (double)m->triangle_count;
    size_t bytes, maxn = 0;
    int nthreads = cores(), r, i, k, t;
    if (nthreads > MAX_THREADS) nthreads = MAX_THREADS;
    memset(&rs, 0, sizeof rs);
    printf("\n== %s: %lu triangles, %lu vertices\n", label, (unsigned long)m->triangle_count,
           (unsigned long)m->vertex_count);
    fflush(stdout);

    /* the rays, and Embree medium's answers as the reference */
    mesh_bounds(m, &rs.centre, &rs.radius);
    make_primary(&rs);
    ref = emb_create(devn, nthreads, m, RTC_BUILD_QUALITY_MEDIUM, &tb, &bytes);
    rs.ref[RAY_PRIMARY] = (bench_hit *)malloc(rs.n[RAY_PRIMARY] * sizeof(bench_hit));
    emb_trace(ref, rs.r[RAY_PRIMARY], rs.n[RAY_PRIMARY], rs.ref[RAY_PRIMARY], 0, 1, nthreads);
    make_secondary(&rs);
    for (k = RAY_DIFFUSE; k < RAY_KINDS; k++) {
        rs.ref[k] = (bench_hit *)malloc((rs.n[k] ? rs.n[k] : 1) * sizeof(bench_hit));
        emb_trace(ref, rs.r[k], rs.n[k], rs.ref[k], k == RAY_SHADOW, 0, nthreads);
    }
    make_tiled(&rs, &tiled, ref);
    emb_destroy(ref);
    for (k = 0; k < RAY_KINDS; k++) if (rs.n[k] > maxn) maxn = rs.n[k];
    hits = (bench_hit *)malloc(maxn * sizeof(bench_hit));
    {
        size_t occl = 0, j;
        for (j = 0; j < rs.n[RAY_SHADOW]; j++) occl += rs.ref[RAY_SHADOW][j].t != INFINITY;
        printf("rays: %lu primary (%lu hit the mesh), %lu diffuse, %lu shadow (%lu occluded)\n",
               (unsigned long)rs.n[RAY_PRIMARY], (unsigned long)rs.n[RAY_DIFFUSE],
               (unsigned long)rs.n[RAY_DIFFUSE], (unsigned long)rs.n[RAY_SHADOW], (unsigned long)occl);
        json_rec("\"kind\": \"rays\", \"mesh\": \"%s\", \"triangles\": %lu, \"primary\": %lu, \"primary_hits\": %lu, "
                 "\"diffuse\": %lu, \"shadow\": %lu, \"shadow_occluded\": %lu", label,
                 (unsigned long)m->triangle_count, (unsigned long)rs.n[RAY_PRIMARY], (unsigned long)rs.n[RAY_DIFFUSE],
                 (unsigned long)rs.n[RAY_DIFFUSE], (unsigned long)rs.n[RAY_SHADOW], (unsigned long)occl);
    }

    /* single-threaded builds, systems in turn, the first one rotating with the repetition */
    for (i = 0; i < nsys; i++) { systems[i].nbuild = systems[i].nbuild_mt = 0; systems[i].mt_differ = 0; }
    for (r = 0; r < reps; r++)
        for (i = 0; i < nsys; i++) {
            sys *s = &systems[(i + r) % nsys];
            sys_create(s, m, 1, &s->build[s->nbuild++], &s->bytes);
            sys_destroy(s);
        }

    /* traces: every system keeps a single-threaded build */
    for (i = 0; i < nsys; i++) {
        double b;
        size_t by;
        sys_create(&systems[i], m, 1, &b, &by);
        memset(systems[i].ncpu, 0, sizeof systems[i].ncpu);
        memset(systems[i].nwall, 0, sizeof systems[i].nwall);
    }
    for (r = 0; r < reps; r++)
        for (t = 1; t <= nthreads; t++) {
            if (t > 1 && t < nthreads && r >= 1) continue;  /* in-between counts: once */
            for (i = 0; i < nsys; i++) {
                sys *s = &systems[(i + r) % nsys];
                for (k = 0; k < RAY_KINDS; k++) {
                    double c0 = bench_clock(1, 1), w0 = wall_now();
                    sys_trace(s, k, rs.r[k], rs.n[k], hits, t);
                    s->wall[k][t][s->nwall[k][t]++] = wall_now() - w0;
                    if (t == 1) s->cpu[k][s->ncpu[k]++] = bench_clock(1, 1) - c0;
                    if (r == 0 && t == 1) {
                        compare(s, k, &rs, hits, m);
                        if (s->rt && k == RAY_PRIMARY) {
                            s->primary = (bench_hit *)malloc(rs.n[k] * sizeof(bench_hit));
                            memcpy(s->primary, hits, rs.n[k] * sizeof(bench_hit));
                        }
                    }
                }
            }
        }
    for (i = 0; i < nsys; i++) sys_destroy(&systems[i]);

    /* builds with every thread (rt: through rt_scene_desc.parallel_for); an rt BVH built so
       must give the very same hits */
    if (nthreads > 1)
        for (r = 0; r < reps; r++)
            for (i = 0; i < nsys; i++) {
                sys *s = &systems[(i + r) % nsys];
                size_t b;
                sys_create(s, m, nthreads, &s->build_mt[s->nbuild_mt++], &b);
                if (r == 0 && s->rt) {
                    size_t j;
                    sys_trace(s, RAY_PRIMARY, rs.r[RAY_PRIMARY], rs.n[RAY_PRIMARY], hits, nthreads);
                    for (j = 0; j < rs.n[RAY_PRIMARY]; j++)
                        if (memcmp(&hits[j].t, &s->primary[j].t, sizeof(float)) ||
                            (hits[j].t != INFINITY && hits[j].prim != s->primary[j].prim)) s->mt_differ++;
                }
                sys_destroy(s);
            }

    /* the report */
    printf("%-20s %8s %8s %8s %6s | %-23s | %-23s | %-23s | %-9s\n", "system", "build ms", "ms/Mtri",
           "MT ms", "B/tri", "Mrays/s 1 thread p d s", "Mrays/s all threads", "nodes/prims per ray",
           "disagree");
    for (i = 0; i < nsys; i++) {
        sys *s = &systems[i];
        figure *f = nfigs < MAX_FIG ? &figs[nfigs++] : &figs[MAX_FIG - 1];
        double b = median(s->build, s->nbuild), bm = nthreads > 1 ? median(s->build_mt, s->nbuild_mt) : b;
        memset(f, 0, sizeof *f);
        snprintf(f->mesh, sizeof f->mesh, "%s", label);
        snprintf(f->sys, sizeof f->sys, "%s", s->name);
        f->tris = (double)m->triangle_count;
        f->build = b; f->build_mt = bm;
        f->bytes = (double)s->bytes / (double)m->triangle_count;
        for (k = 0; k < RAY_KINDS; k++) {
            double c = median(s->cpu[k], s->ncpu[k]);
            f->mrays[k] = 1e-6 * (double)rs.n[k] / c;
            f->ns[k] = 1e9 * c / (double)(rs.n[k] ? rs.n[k] : 1);
            f->mrays_mt[k] = 1e-6 * (double)rs.n[k] / median(s->wall[k][nthreads], s->nwall[k][nthreads]);
            f->scaling[k] = median(s->wall[k][1], s->nwall[k][1]) / median(s->wall[k][nthreads], s->nwall[k][nthreads]);
            f->bad[k] = s->rt || s->quality != RTC_BUILD_QUALITY_MEDIUM ? s->bad[k] : 0;
        }
        printf("%-20s %8.1f %8.1f %8.1f %6.1f | %7.2f %7.2f %7.2f | %7.2f %7.2f %7.2f |", s->name, 1e3 * b,
               1e3 * b / mt, 1e3 * bm, f->bytes, f->mrays[0], f->mrays[1], f->mrays[2], f->mrays_mt[0],
               f->mrays_mt[1], f->mrays_mt[2]);
        if (s->rt) {
            for (k = 0; k < RAY_KINDS; k++)
                printf(" %.1f/%.1f", (double)s->counts[k].nodes / (double)(rs.n[k] ? rs.n[k] : 1),
                       (double)s->counts[k].prims / (double)(rs.n[k] ? rs.n[k] : 1));
            printf(" | %ld %ld %ld", s->bad[0], s->bad[1], s->bad[2]);
            if (nthreads > 1) printf("; threaded build: %ld differ", s->mt_differ);
            for (k = 0; k < RAY_KINDS; k++)
                if (s->judged[k])
                    printf("; %s: of %ld refereed, rt right in %ld, Embree in %ld", ray_name[k], s->judged[k],
                           s->judged_self[k], s->judged_ref[k]);
        } else {
            printf(" %23s |", "-");
            if (s->quality == RTC_BUILD_QUALITY_MEDIUM) printf(" reference");
            else printf(" %ld %ld %ld", s->bad[0], s->bad[1], s->bad[2]);
        }
        printf("\n");
        json_rec("\"kind\": \"system\", \"mesh\": \"%s\", \"triangles\": %lu, \"system\": \"%s\", "
                 "\"build_ms\": %.3f, \"build_ms_per_mtri\": %.3f, \"build_all_threads_ms\": %.3f, "
                 "\"add_mesh_ms\": %.3f, \"bytes_per_triangle\": %.2f, \"bvh_nodes\": %lu, "
                 "\"mrays_1_thread\": [%.4f, %.4f, %.4f], \"mrays_all_threads\": [%.4f, %.4f, %.4f], "
                 "\"threads\": %d, \"thread_scaling\": [%.3f, %.3f, %.3f], \"ns_per_ray\": [%.2f, %.2f, %.2f], "
                 "\"nodes_per_ray\": [%.3f, %.3f, %.3f], \"prims_per_ray\": [%.3f, %.3f, %.3f], "
                 "\"disagreements\": [%ld, %ld, %ld], \"hit_miss_disagreements\": [%ld, %ld, %ld], "
                 "\"threaded_build_differing_hits\": %ld, \"refereed\": [%ld, %ld, %ld], "
                 "\"refereed_rt_right\": [%ld, %ld, %ld], \"refereed_embree_right\": [%ld, %ld, %ld]",
                 label, (unsigned long)m->triangle_count, s->name, 1e3 * b, 1e3 * b / mt, 1e3 * bm,
                 1e3 * s->add_s, f->bytes, (unsigned long)s->nodes,
                 f->mrays[0], f->mrays[1], f->mrays[2], f->mrays_mt[0], f->mrays_mt[1], f->mrays_mt[2],
                 nthreads, f->scaling[0], f->scaling[1], f->scaling[2], f->ns[0], f->ns[1], f->ns[2],
                 s->rt ? (double)s->counts[0].nodes / (double)rs.n[0] : 0.0,
                 s->rt && rs.n[1] ? (double)s->counts[1].nodes / (double)rs.n[1] : 0.0,
                 s->rt && rs.n[2] ? (double)s->counts[2].nodes / (double)rs.n[2] : 0.0,
                 s->rt ? (double)s->counts[0].prims / (double)rs.n[0] : 0.0,
                 s->rt && rs.n[1] ? (double)s->counts[1].prims / (double)rs.n[1] : 0.0,
                 s->rt && rs.n[2] ? (double)s->counts[2].prims / (double)rs.n[2] : 0.0,
                 s->bad[0], s->bad[1], s->bad[2], s->hitmiss[0], s->hitmiss[1], s->hitmiss[2], s->mt_differ,
                 s->judged[0], s->judged[1], s->judged[2], s->judged_self[0], s->judged_self[1], s->judged_self[2],
                 s->judged_ref[0], s->judged_ref[1], s->judged_ref[2]);
        free(s->primary);
        s->primary = NULL;
    }
    if (nthreads > 1) {
        printf("thread scaling, wall clock at 1 and %d threads (primary, diffuse, shadow; build):", nthreads);
        for (i = 0; i < nsys; i++) {
            const figure *f = &figs[nfigs - nsys + i];
            printf("%s %s x%.2f x%.2f x%.2f; x%.2f", i ? "," : "", f->sys, f->scaling[0], f->scaling[1],
                   f->scaling[2], f->build / f->build_mt);
        }
        printf("\n");
    }

    /* ratios of every rt configuration to Embree medium (and to high for the build) */
    {
        const figure *em = fig_of(label, "embree-medium"), *eh = fig_of(label, "embree-high");
        for (i = 0; i < nsys && em; i++) {
            const figure *f = &figs[nfigs - nsys + i];
            char what[96];
            if (!systems[i].rt) continue;
            for (k = 0; k < RAY_KINDS; k++) {
                snprintf(what, sizeof what, "%s Mrays/s 1 thread", ray_name[k]);
                ratio(label, what, f->sys, "embree-medium", f->mrays[k] / em->mrays[k]);
                if (nthreads > 1) {
                    snprintf(what, sizeof what, "%s Mrays/s %d threads", ray_name[k], nthreads);
                    ratio(label, what, f->sys, "embree-medium", f->mrays_mt[k] / em->mrays_mt[k]);
                    snprintf(what, sizeof what, "%s thread scaling 1 to %d", ray_name[k], nthreads);
                    ratio(label, what, f->sys, "embree-medium", f->scaling[k] / em->scaling[k]);
                }
            }
            ratio(label, "build time 1 thread", f->sys, "embree-medium", f->build / em->build);
            if (nthreads > 1) {
                snprintf(what, sizeof what, "build time %d threads", nthreads);
                ratio(label, what, f->sys, "embree-medium", f->build_mt / em->build_mt);
            }
            if (eh) ratio(label, "build time 1 thread", f->sys, "embree-high", f->build / eh->build);
            ratio(label, "bytes per triangle", f->sys, "embree-medium", f->bytes / em->bytes);
        }
    }
    fflush(stdout);
    bench_packets(label, m, systems, nsys, reps, &tiled, hits);
    free(hits);
    rayset_free(&rs);
    rayset_free(&tiled);
}

/* ---- whole renders against POV-Ray ---- */

/* Runs a command (argv[0] found on PATH) in dir with stdout and stderr to log; its wall
   time, or a negative number when it failed. */
static double run_logged(const char *dir, char *const argv[], const char *log)
{
    double t0 = wall_now(), t;
    int status;
    pid_t pid = fork();
    if (pid < 0) return -1;
    if (pid == 0) {
        FILE *f = fopen(log, "w");
        if (!f || chdir(dir) != 0) _exit(127);
        dup2(fileno(f), 1);
        dup2(fileno(f), 2);
        execvp(argv[0], argv);
        _exit(127);
    }
    if (waitpid(pid, &status, 0) < 0) return -1;
    t = wall_now() - t0;
    return WIFEXITED(status) && WEXITSTATUS(status) == 0 ? t : -1;
}

/* The number after key in a log (POV-Ray: "Parse Time: ... (7.541 seconds)"; rt:
   "Parse Time:      0.934 s"); -1 if absent. */
static double log_seconds(const char *log, const char *key, int povray)
{
    FILE *f = fopen(log, "r");
    char line[1024];
    double v = -1;
    if (!f) return -1;
    while (fgets(line, sizeof line, f)) {
        char *p = strstr(line, key);
        if (!p) continue;
        if (povray) {
            char *q = strchr(p, '(');
            if (q) v = atof(q + 1);
        } else {
            v = atof(p + strlen(key));
        }
        break;
    }
    fclose(f);
    return v;
}

/* The processor time of the phase after key, all threads together (POV-Ray: the line after
   it, "using 1 thread(s) with 0.216 CPU-seconds total"; rt: "Trace Time: 0.093 s  (2 threads,
   0.180 CPU-seconds)"); -1 if absent. */
static double log_cpu(const char *log, const char *key, int povray)
{
    FILE *f = fopen(log, "r");
    char line[1024];
    double v = -1;
    if (!f) return -1;
    while (fgets(line, sizeof line, f)) {
        char *p = strstr(line, key), *q;
        if (!p) continue;
        if (povray && !fgets(line, sizeof line, f)) break;
        q = strstr(povray ? line : p, povray ? " with " : ", ");
        if (q && strstr(q, "CPU-seconds")) v = atof(q + (povray ? 6 : 2));
        break;
    }
    fclose(f);
    return v;
}

static int file_exists(const char *path)
{
    struct stat st;
    return stat(path, &st) == 0;
}

typedef struct pov_time { double wall, parse, build, trace, cpu; } pov_time;

/* One render of scene (in dir) by POV-Ray or rt at w x h, with threads threads and POV-Ray's
   default antialiasing (+A0.3 +AM1, without jitter) or none. The trace time is the renderer's
   own figure for its render phase (POV-Ray: "Trace Time: ... (s seconds)"; rt: "Trace Time:
   s"), both wall clock; wall is the whole process (start, parse, build, trace, image file). */
static int render_once(const char *dir, const char *scene, int rt, int w, int h, int threads, int aa,
                       pov_time *out)
{
    char in[300], outf[300], ws[32], hs[32], wt[32], log[600], rtpath[4096];
    char *argv[16];
    int n = 0;
    snprintf(in, sizeof in, "+I%s.pov", scene);
    snprintf(outf, sizeof outf, "+O%s_%s.png", rt ? "rt" : "pov", scene);
    snprintf(ws, sizeof ws, "+W%d", w);
    snprintf(hs, sizeof hs, "+H%d", h);
    snprintf(wt, sizeof wt, "+WT%d", threads);
    snprintf(log, sizeof log, "%s/%s_%s.log", dir, rt ? "rt" : "pov", scene);
    if (rt) {
        if (!getcwd(rtpath, sizeof rtpath - 16)) return 0;
        strcat(rtpath, "/build/rt");
        argv[n++] = rtpath;
    } else {
        argv[n++] = (char *)"povray";
    }
    argv[n++] = in; argv[n++] = outf; argv[n++] = ws; argv[n++] = hs; argv[n++] = wt;
    argv[n++] = (char *)"-D";
    if (aa) { argv[n++] = (char *)"+A0.3"; argv[n++] = (char *)"+AM1"; argv[n++] = (char *)"-J"; }
    else argv[n++] = (char *)"-A";
    argv[n] = NULL;
    out->wall = run_logged(dir, argv, log);
    if (out->wall < 0) return 0;
    out->parse = log_seconds(log, "Parse Time:", !rt);
    out->build = rt ? log_seconds(log, "Build Time:", 0) : log_seconds(log, "Bounding Time:", 1);
    out->trace = log_seconds(log, "Trace Time:", !rt);
    out->cpu = log_cpu(log, "Trace Time:", !rt);
    return out->trace >= 0;
}

/* The image size for a scene and thread count: 4:3, at least 320 x 240, such that without
   antialiasing both renderers' trace times reach target seconds on an idle machine (with
   antialiasing they are longer), extrapolated from a 160 x 120 render of each, with a margin. */
static void pov_size(const char *dir, const char *scene, int threads, double target, int *w, int *h)
{
    pov_time p, q;
    double t, scale;
    *w = 320; *h = 240;
    if (!render_once(dir, scene, 0, 160, 120, threads, 0, &p) || !render_once(dir, scene, 1, 160, 120, threads, 0, &q))
        return;
    /* the processor time per thread: what the trace takes on an idle machine */
    if (p.cpu > 0) p.trace = p.cpu / threads;
    if (q.cpu > 0) q.trace = q.cpu / threads;
    t = p.trace < q.trace ? p.trace : q.trace;
    scale = t > 0 ? 1.3 * target / t : 1e9;           /* the pixel count against 160 x 120 */
    scale = sqrt(scale);
    if (scale * 160 > 4096) scale = 4096 / 160.0;     /* a bound for a scene that traces in no time */
    if (scale * 160 > 320) { *w = 8 * (int)(scale * 20 + 0.5); *h = *w * 3 / 4; }
}

static double geomean_acc[2][2][2][2];     /* [wall, CPU][aa][all threads][0: log sum, 1: count] */

/* The harness's numbers (make validate): for each scene the time rt needs to reach the error
   of POV-Ray's default antialiasing, and POV-Ray's own time for it. */
static void harness_numbers(void)
{
    const char *files[] = {"build/validate/results.json", "build/validate-small/results.json"};
    int i;
    for (i = 0; i < 2; i++) {
        char cmd[1024];
        FILE *p;
        char line[512];
        int lines = 0;
        if (!file_exists(files[i])) continue;
        snprintf(cmd, sizeof cmd,
                 "python3 -c 'import json,sys\n"
                 "d=json.load(open(sys.argv[1]))\nm=d.get(\"meta\",{})\n"
                 "print(\"meta %%sx%%s %%s\" %% (m.get(\"width\"),m.get(\"height\"),m.get(\"date\")))\n"
                 "for s in d[\"scenes\"]:\n"
                 " x=s.get(\"derived\",{}); r=s.get(\"renders\",{}).get(\"pov_aa03\",{})\n"
                 " print(s[\"scene\"], x.get(\"equal_error_rt_time_s\"), r.get(\"median_s\"), x.get(\"equal_error_speedup\"))' %s 2>/dev/null",
                 files[i]);
        p = popen(cmd, "r");
        if (!p) continue;
        printf("\ntime to reach POV-Ray's default-antialiasing error (FLIP), from the harness's %s:\n", files[i]);
        printf("%-26s %12s %12s %8s\n", "scene", "rt s", "POV-Ray s", "speedup");
        while (fgets(line, sizeof line, p)) {
            char name[128], a[64], b[64], c[64];
            line[strcspn(line, "\n")] = 0;
            if (!strncmp(line, "meta ", 5)) { printf("(run: %s)\n", line + 5); continue; }
            if (sscanf(line, "%127s %63s %63s %63s", name, a, b, c) != 4) continue;
            printf("%-26s %12s %12s %8s\n", name, a, b, c);
            if (strcmp(c, "None") && strcmp(a, "None")) {
                char what[160];
                snprintf(what, sizeof what, "time to POV-Ray's default-AA error (harness, %s)", files[i]);
                ratio(name, what, "rt", "povray", atof(a) / atof(b));
            }
            lines++;
        }
        pclose(p);
        if (lines) return;
    }
    printf("\ntime to reach POV-Ray's default-antialiasing error: no harness results (make validate writes them)\n");
}

/* The scenes and their includes, in dir; the generated ones as the harness makes them. Returns
   the number of scene names put in names (up to max). */
static int pov_scenes(const char *dir, const options *opt, char **names, int max)
{
    char cmd[4096], path[600];
    FILE *ls;
    int n = 0;
    mkdir("build/bench", 0777);
    mkdir(dir, 0777);
    snprintf(cmd, sizeof cmd, "cp scenes/*.pov scenes/*.inc %s/ 2>/dev/null; ls scenes/*.pov", dir);
    ls = popen(cmd, "r");
    while (ls && n < max && fgets(path, sizeof path, ls)) {
        char *b = strrchr(path, '/'), *dot;
        b = b ? b + 1 : path;
        dot = strstr(b, ".pov");
        if (!dot) continue;
        *dot = 0;
        if (!listed(opt->only_scene, b)) continue;
        names[n++] = strdup(b);
    }
    if (ls) pclose(ls);
    {
        char a1[600], a2[600], a3[600];
        char *g1[] = {(char *)"gen_scene", (char *)"bunny", (char *)"examples/data/bunny.obj", a1, NULL};
        char *g2[] = {(char *)"gen_scene", (char *)"mesh", (char *)"1000000", a2, NULL};
        char *g3[] = {(char *)"gen_scene", (char *)"spheres", (char *)"10000", (char *)"1", a3, NULL};
        snprintf(a1, sizeof a1, "%s/bunny.inc", dir);
        snprintf(a2, sizeof a2, "%s/big_mesh.inc", dir);
        snprintf(a3, sizeof a3, "%s/spheres10k.inc", dir);
        if ((!file_exists(a1) && gen_scene_main(4, g1)) || (!file_exists(a2) && gen_scene_main(4, g2)) ||
            (!file_exists(a3) && gen_scene_main(5, g3))) {
            printf("gen_scene failed\n");
            while (n > 0) free(names[--n]);
            return -1;
        }
    }
    return n;
}

/* Every scene of scenes/ in both renderers: for 1 thread and for all, with and without
   antialiasing, at a size where both trace for at least the target time (pov_size()). Each
   repetition renders POV-Ray then rt, and its ratio is of those two runs, so that a load that
   comes and goes is shared by the two it compares. */
static void bench_pov(const options *opt)
{
    const char *dir = "build/bench/scenes";
    char *names[64];
    int n, i, threads = cores();
    printf("\n== renders: build/rt against POV-Ray, every scene of scenes/, the same options (+A0.3 +AM1 -J,\n"
           "POV-Ray's default antialiasing without jitter, or -A). trace: each renderer's own Trace Time\n"
           "(render phase only), wall clock and processor time of all threads; ratios rt/POV-Ray of the\n"
           "same repetition, one per repetition (below 1: rt faster).\n"
           "Sizes: without antialiasing both trace for >= %.2f s (* where one did not). whole process: the\n"
           "wall clock of the process (start, parse, bounding/BVH, trace, PNG file), as a separate figure.\n",
           opt->pov_target);
    if (!file_exists("build/rt")) { printf("build/rt is missing (make build/rt)\n"); return; }
    if (system("command -v povray > /dev/null 2>&1") != 0) { printf("povray is not installed\n"); return; }
    n = pov_scenes(dir, opt, names, 64);
    if (n < 0) return;
    printf("%-24s %3s %3s %9s | %8s %8s %-10s %-10s | %8s %8s %-10s\n", "", "", "", "", "trace s", "", "wall",
           "CPU", "whole", "process s", "");
    printf("%-24s %3s %3s %9s | %8s %8s %-10s %-10s | %8s %8s %-10s\n", "scene", "AA", "thr", "size", "POV-Ray", "rt",
           "rt/POV", "rt/POV", "POV-Ray", "rt", "rt/POV");
    memset(geomean_acc, 0, sizeof geomean_acc);
    for (i = 0; i < n; i++) {
        int tset[2], nt = 0, j, aa;
        tset[nt++] = 1;
        if (threads > 1) tset[nt++] = threads;
        for (j = 0; j < nt; j++) {
            int w, h;
            pov_size(dir, names[i], tset[j], opt->pov_target, &w, &h);
            for (aa = 0; aa <= 1; aa++) {
                pov_time p[MAX_REPS], q[MAX_REPS];
                double tr[MAX_REPS], cr[MAX_REPS], wr[MAX_REPS], pt[MAX_REPS], qt[MAX_REPS], pw[MAX_REPS], qw[MAX_REPS];
                char what[128], size[32], rlist[64] = "", clist[64] = "", wlist[64] = "";
                int r, ok = 1, shortrun = 0;
                for (r = 0; r < opt->pov_reps && ok; r++) {
                    ok = render_once(dir, names[i], 0, w, h, tset[j], aa, &p[r]) &&
                         render_once(dir, names[i], 1, w, h, tset[j], aa, &q[r]);
                    if (!ok) break;
                    tr[r] = q[r].trace / p[r].trace;
                    cr[r] = q[r].cpu > 0 && p[r].cpu > 0 ? q[r].cpu / p[r].cpu : NAN;
                    wr[r] = q[r].wall / p[r].wall;
                    pt[r] = p[r].trace; qt[r] = q[r].trace; pw[r] = p[r].wall; qw[r] = q[r].wall;
                    shortrun |= p[r].trace < opt->pov_target || q[r].trace < opt->pov_target;
                    snprintf(rlist + strlen(rlist), sizeof rlist - strlen(rlist), "%s%.2f", r ? " " : "", tr[r]);
                    snprintf(clist + strlen(clist), sizeof clist - strlen(clist), "%s%.2f", r ? " " : "", cr[r]);
                    snprintf(wlist + strlen(wlist), sizeof wlist - strlen(wlist), "%s%.2f", r ? " " : "", wr[r]);
                    json_rec("\"kind\": \"render\", \"scene\": \"%s\", \"aa\": %d, \"threads\": %d, \"width\": %d, "
                             "\"height\": %d, \"rep\": %d, \"povray_trace_s\": %.4f, \"rt_trace_s\": %.4f, "
                             "\"trace_ratio\": %.4f, \"povray_trace_cpu_s\": %.4f, \"rt_trace_cpu_s\": %.4f, "
                             "\"trace_cpu_ratio\": %.4f, \"povray_parse_s\": %.4f, \"povray_bounding_s\": %.4f, "
                             "\"rt_parse_s\": %.4f, \"rt_build_s\": %.4f, \"povray_wall_s\": %.4f, "
                             "\"rt_wall_s\": %.4f, \"whole_process_ratio\": %.4f",
                             names[i], aa, tset[j], w, h, r, p[r].trace, q[r].trace, tr[r], p[r].cpu, q[r].cpu, cr[r], p[r].parse,
                             p[r].build, q[r].parse, q[r].build, p[r].wall, q[r].wall, wr[r]);
                }
                if (!ok) {
                    printf("%-24s %3s %3d | failed (see %s/*_%s.log)\n", names[i], aa ? "on" : "off", tset[j], dir,
                           names[i]);
                    continue;
                }
                snprintf(size, sizeof size, "%dx%d%s", w, h, shortrun ? "*" : "");
                printf("%-24s %3s %3d %9s | %8.3f %8.3f %-10s %-10s | %8.3f %8.3f %-10s\n", names[i],
                       aa ? "on" : "off", tset[j], size, median(pt, r), median(qt, r), rlist, clist, median(pw, r),
                       median(qw, r), wlist);
                snprintf(what, sizeof what, "trace time, AA %s, %d thread%s", aa ? "on" : "off", tset[j],
                         tset[j] > 1 ? "s" : "");
                ratio(names[i], what, "rt", "povray", median(tr, r));
                geomean_acc[0][aa][j][0] += log(median(tr, r));
                geomean_acc[0][aa][j][1] += 1;
                if (median(cr, r) > 0) {
                    snprintf(what, sizeof what, "trace processor time, AA %s, %d thread%s", aa ? "on" : "off",
                             tset[j], tset[j] > 1 ? "s" : "");
                    ratio(names[i], what, "rt", "povray", median(cr, r));
                    geomean_acc[1][aa][j][0] += log(median(cr, r));
                    geomean_acc[1][aa][j][1] += 1;
                }
                snprintf(what, sizeof what, "whole process wall time, AA %s, %d thread%s", aa ? "on" : "off", tset[j],
                         tset[j] > 1 ? "s" : "");
                ratio(names[i], what, "rt", "povray", median(wr, r));
                fflush(stdout);
            }
        }
        free(names[i]);
    }
    printf("\ntrace time rt/POV-Ray, geometric mean over the scenes (medians of the repetitions), wall / CPU:\n");
    for (i = 0; i < 4; i++) {
        int aa = i / 2, j = i % 2, c;
        const double *g[2];
        g[0] = geomean_acc[0][aa][j];
        g[1] = geomean_acc[1][aa][j];
        if (g[0][1] == 0) continue;
        printf("  AA %-3s %-11s %.3f / %.3f over %d scenes\n", aa ? "on" : "off", j ? "all threads" : "1 thread",
               exp(g[0][0] / g[0][1]), g[1][1] ? exp(g[1][0] / g[1][1]) : NAN, (int)g[0][1]);
        for (c = 0; c < 2; c++) {
            char what[96];
            if (!g[c][1]) continue;
            snprintf(what, sizeof what, "trace %s geometric mean, AA %s, %s", c ? "processor time" : "time",
                     aa ? "on" : "off", j ? "all threads" : "1 thread");
            ratio("scenes", what, "rt", "povray", exp(g[c][0] / g[c][1]));
        }
    }
    harness_numbers();
}

/* ---- the summary: every target of the issue against this run's figures ---- */
static void summary(void)
{
    static const char *meshes[] = {"bunny", "torus-10k", "torus-100k", "torus-1000k", "torus-4000k"};
    static const char *rts[] = {"rt-double", "rt-float", "rt-double-sse2", "rt-float-sse2", "rt-double-portable",
                                "rt-float-portable"};
    int i, j, k;
    if (!nfigs) return;
    printf("\n== scaling: nanoseconds per ray, 1 thread (primary / diffuse / shadow)\n%-20s", "system");
    for (i = 0; i < 5; i++) printf(" %24s", meshes[i]);
    printf("\n");
    for (j = 0; j < 8; j++) {
        const char *name = j < 6 ? rts[j] : j == 6 ? "embree-medium" : "embree-high";
        int any = 0;
        for (i = 0; i < 5; i++) any |= fig_of(meshes[i], name) != NULL;
        if (!any) continue;
        printf("%-20s", name);
        for (i = 0; i < 5; i++) {
            const figure *f = fig_of(meshes[i], name);
            if (f) printf("    %6.0f / %6.0f / %6.0f", f->ns[0], f->ns[1], f->ns[2]);
            else printf(" %24s", "-");
        }
        printf("\n");
    }
    printf("\n== targets (single thread unless stated; rt-double and rt-float against embree-medium)\n");
    for (j = 0; j < 2; j++) {
        for (i = 0; i < 5; i++) {
            const figure *f = fig_of(meshes[i], rts[j]), *e = fig_of(meshes[i], "embree-medium");
            static const double need[RAY_KINDS] = {0.8, 0.5, 0.6};
            if (!f || !e) continue;
            for (k = 0; k < RAY_KINDS; k++)
                if (k || i == 0 || i == 3)
                    printf("  %-11s %-12s %-8s rays  >= %.1fx Embree: %5.2fx  %s\n", rts[j], meshes[i], ray_name[k],
                           need[k], f->mrays[k] / e->mrays[k], f->mrays[k] / e->mrays[k] >= need[k] ? "met" : "NOT met");
            printf("  %-11s %-12s build        <= 1.5x Embree medium: %5.2fx  %s\n", rts[j], meshes[i],
                   f->build / e->build, f->build / e->build <= 1.5 ? "met" : "NOT met");
            if (j == 1)
                printf("  %-11s %-12s memory       <= 64 bytes/triangle: %5.1f  %s\n", rts[j], meshes[i], f->bytes,
                       f->bytes <= 64 ? "met" : "NOT met");
            if (f->scaling[0] > 0)
                printf("  %-11s %-12s threads      >= 1.8x on %d cores (primary/diffuse/shadow): %.2f %.2f %.2f  %s\n",
                       rts[j], meshes[i], cores(), f->scaling[0], f->scaling[1], f->scaling[2],
                       f->scaling[0] >= 1.8 && f->scaling[1] >= 1.8 && f->scaling[2] >= 1.8 ? "met" : "NOT met");
            if (f->bad[0] || f->bad[1] || f->bad[2])
                printf("  %-11s %-12s disagreements with Embree: %ld %ld %ld\n", rts[j], meshes[i], f->bad[0],
                       f->bad[1], f->bad[2]);
        }
    }
}

static void usage_exit(void)
{
    fputs("usage: bench [--quick] [--reps N] [--out FILE] [--no-povray | --povray-only]\n"
          "             [--systems NAME,...] [--meshes NAME,...] [--scenes NAME,...]\n"
          "             [--pov-target SECONDS] [--pov-reps N] [--scenes-only DIR]\n"
          "  systems: rt-double rt-float (AVX2), rt-double-sse2 rt-float-sse2 (the compiler's defaults),\n"
          "           rt-double-portable rt-float-portable (RT_NO_SIMD), embree-medium embree-high\n"
          "  meshes: bunny torus-10k torus-100k torus-1000k torus-4000k\n"
          "  --quick: 3 repetitions, meshes up to 1M triangles; scenes traced for 0.3 s, once\n"
          "  --pov-target: the least trace time of a scene render without antialiasing (default 1 s)\n"
          "  --pov-reps: repetitions of each scene render (default 2)\n"
          "  --scenes-only DIR: copy the scenes to DIR with their generated includes, and stop\n", stderr);
    exit(2);
}

int main(int argc, char **argv)
{
    options opt;
    sys systems[MAX_SYS];
    int nsys = 0, i;
    static const long sizes[] = {10000, 100000, 1000000, 4000000};
    memset(&opt, 0, sizeof opt);
    opt.reps = 5;
    opt.povray = 1;
    opt.meshes = 1;
    opt.pov_reps = 2;
    opt.pov_target = 1.0;
    opt.out = "build/bench/results.json";
    for (i = 1; i < argc; i++) {
        if (!strcmp(argv[i], "--quick")) { opt.quick = 1; opt.reps = 3; opt.pov_reps = 1; opt.pov_target = 0.3; }
        else if (!strcmp(argv[i], "--reps") && i + 1 < argc) opt.reps = atoi(argv[++i]);
        else if (!strcmp(argv[i], "--out") && i + 1 < argc) opt.out = argv[++i];
        else if (!strcmp(argv[i], "--no-povray")) opt.povray = 0;
        else if (!strcmp(argv[i], "--povray-only")) opt.meshes = 0;
        else if (!strcmp(argv[i], "--systems") && i + 1 < argc) opt.only_sys = argv[++i];
        else if (!strcmp(argv[i], "--meshes") && i + 1 < argc) opt.only_mesh = argv[++i];
        else if (!strcmp(argv[i], "--scenes") && i + 1 < argc) opt.only_scene = argv[++i];
        else if (!strcmp(argv[i], "--pov-reps") && i + 1 < argc) opt.pov_reps = atoi(argv[++i]);
        else if (!strcmp(argv[i], "--pov-target") && i + 1 < argc) opt.pov_target = atof(argv[++i]);
        else if (!strcmp(argv[i], "--scenes-only") && i + 1 < argc) opt.scenes_only = argv[++i];
        else usage_exit();
    }
    if (opt.reps < 1) opt.reps = 1;
    if (opt.reps > MAX_REPS) opt.reps = MAX_REPS;
    if (opt.pov_reps < 1) opt.pov_reps = 1;
    if (opt.pov_reps > MAX_REPS) opt.pov_reps = MAX_REPS;
    if (!(opt.pov_target > 0)) usage_exit();
    if (opt.scenes_only) {
        char *names[64];
        int n = pov_scenes(opt.scenes_only, &opt, names, 64), rc = n < 0;
        while (n > 0) free(names[--n]);
        return rc;
    }

    json = fopen(opt.out, "w");
    if (!json) { fprintf(stderr, "bench: %s: %s\n", opt.out, strerror(errno)); return 1; }
    fputs("{\n  \"records\": [", json);
    {
        char model[256] = "unknown";
        FILE *f = fopen("/proc/cpuinfo", "r");
        double load[3] = {0, 0, 0};
        if (f) {
            char line[512];
            while (fgets(line, sizeof line, f))
                if (!strncmp(line, "model name", 10)) {
                    char *c = strchr(line, ':');
                    if (c) { snprintf(model, sizeof model, "%s", c + 2); model[strcspn(model, "\n")] = 0; }
                    break;
                }
            fclose(f);
        }
        f = fopen("/proc/loadavg", "r");
        if (f) { if (fscanf(f, "%lf %lf %lf", &load[0], &load[1], &load[2]) != 3) load[0] = 0; fclose(f); }
        printf("bench: %s, %d cores, load average %.2f at the start; %d repetitions, medians\n",
               model, cores(), load[0], opt.reps);
        printf("Embree %d.%d.%d. 1 thread: processor time of the calling thread (traces) or of the process\n"
               "(builds), so that other programs on the machine do not count; all threads: wall clock.\n",
               RTC_VERSION_MAJOR, RTC_VERSION_MINOR, RTC_VERSION_PATCH);
        json_rec("\"kind\": \"machine\", \"cpu\": \"%s\", \"cores\": %d, \"load\": %.2f, \"reps\": %d, "
                 "\"embree\": \"%d.%d.%d\"", model, cores(), load[0], opt.reps,
                 RTC_VERSION_MAJOR, RTC_VERSION_MINOR, RTC_VERSION_PATCH);
    }

    if (opt.meshes) {
        char cfg[32];
        dev1 = rtcNewDevice("threads=1");
        snprintf(cfg, sizeof cfg, "threads=%d", cores());
        devn = rtcNewDevice(cfg);
        if (!dev1 || !devn) { fprintf(stderr, "bench: rtcNewDevice failed\n"); return 1; }
        rtcSetDeviceMemoryMonitorFunction(dev1, emb_monitor_fn, &emb_mem);
        rtcSetDeviceMemoryMonitorFunction(devn, emb_monitor_fn, &emb_mem);

        memset(systems, 0, sizeof systems);
        systems[nsys].name = bench_rt_double.name; systems[nsys++].rt = &bench_rt_double;
        systems[nsys].name = bench_rt_float.name; systems[nsys++].rt = &bench_rt_float;
        systems[nsys].name = bench_rt_double_sse2.name; systems[nsys++].rt = &bench_rt_double_sse2;
        systems[nsys].name = bench_rt_float_sse2.name; systems[nsys++].rt = &bench_rt_float_sse2;
        systems[nsys].name = bench_rt_double_portable.name; systems[nsys++].rt = &bench_rt_double_portable;
        systems[nsys].name = bench_rt_float_portable.name; systems[nsys++].rt = &bench_rt_float_portable;
        systems[nsys].name = "embree-medium"; systems[nsys++].quality = RTC_BUILD_QUALITY_MEDIUM;
        systems[nsys].name = "embree-high"; systems[nsys++].quality = RTC_BUILD_QUALITY_HIGH;
        {
            int j, kept = 0;
            for (j = 0; j < nsys; j++)
                if (listed(opt.only_sys, systems[j].name)) systems[kept++] = systems[j];
            nsys = kept;
        }
        if (listed(opt.only_mesh, "bunny")) {
            mesh bunny;
            bench_mesh bm;
            memset(&bunny, 0, sizeof bunny);
            if (read_obj("examples/data/bunny.obj", &bunny)) return 1;
            bm.positions = bunny.v; bm.vertex_count = bunny.nv;
            bm.indices = bunny.f; bm.triangle_count = bunny.nf;
            bench_mesh_run("bunny", &bm, systems, nsys, opt.reps);
            free(bunny.v); free(bunny.f);
        }
        for (i = 0; i < 4; i++) {
            mesh tor;
            bench_mesh bm;
            char label[32];
            if (opt.quick && sizes[i] > 1000000) continue;
            memset(&tor, 0, sizeof tor);
            snprintf(label, sizeof label, "torus-%ldk", sizes[i] / 1000);
            if (!listed(opt.only_mesh, label)) continue;
            if (make_torus(&tor, sizes[i])) return 1;
            bm.positions = tor.v; bm.vertex_count = tor.nv;
            bm.indices = tor.f; bm.triangle_count = tor.nf;
            bench_mesh_run(label, &bm, systems, nsys, sizes[i] >= 4000000 && opt.reps > 3 ? 3 : opt.reps);
            free(tor.v); free(tor.f);
        }
        rtcReleaseDevice(dev1);
        rtcReleaseDevice(devn);
    }
    if (opt.povray) bench_pov(&opt);
    summary();
    fputs("\n  ]\n}\n", json);
    fclose(json);
    printf("\nresults: %s\n", opt.out);
    return 0;
}
