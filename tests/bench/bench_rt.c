/* bench_rt.c - rt.h as one benchmark back end. The Makefile compiles this file once per
   configuration, with BENCH_RT_SYM naming the exported bench_rt_api and BENCH_RT_NAME its
   printed name (-DRT_FLOAT for the float build; SIMD flags or none for the portable path).
   rt.h is included with RT_STATIC, so the configurations live side by side in one program.

   Rays go through the public API, rt_intersect() and rt_occluded() (and their packet
   forms for the packet rows), exactly as a program calls them; threads each have their own rt_context, as rt.h requires. */
#if !defined(_POSIX_C_SOURCE)
#define _POSIX_C_SOURCE 200809L
#endif
#define RT_STATIC
#define RT_IMPLEMENTATION
#include "rt.h"
#include "bench.h"

#include <math.h>
#include <stdlib.h>
#include <string.h>
#include <time.h>
#ifdef _OPENMP
#include <omp.h>
#endif

#ifndef BENCH_RT_SYM
#error "compile with -DBENCH_RT_SYM=bench_rt_double (or another name) and -DBENCH_RT_NAME=..."
#endif

/* rt's memory, counted through its allocator: the live bytes after the commit are the BVH,
   the triangles and the few small arrays of a one-mesh scene. */
typedef struct br_counter { size_t live; } br_counter;
typedef struct br_block { size_t size; double align; } br_block;

static void *br_alloc(size_t size, void *user)
{
    br_block *b = (br_block *)malloc(sizeof(br_block) + size);
    if (!b) return NULL;
    b->size = size;
    ((br_counter *)user)->live += size;
    return b + 1;
}
static void br_free(void *p, void *user)
{
    br_block *b = (br_block *)p - 1;
    ((br_counter *)user)->live -= b->size;
    free(b);
}

typedef struct br_scene {
    rt_scene *s;
    br_counter mem;
    int threads;
} br_scene;

#ifdef _OPENMP
/* rt's build hook (rt_scene_desc.parallel_for): task(i, data) for i in [0, n) on the
   OpenMP threads; user holds the number of threads */
static void br_parallel_for(int n, void (*task)(int i, void *data), void *data, void *user)
{
    int i;
#pragma omp parallel for schedule(dynamic, 1) num_threads(*(int *)user)
    for (i = 0; i < n; i++) task(i, data);
}
#endif

static void *br_create(const bench_mesh *m, int threads, double *add_s, double *build_s,
                       size_t *bytes, size_t *nodes)
{
    br_scene *b = (br_scene *)calloc(1, sizeof *b);
    rt_scene_desc sd;
    rt_mesh_desc md;
    rt_material mat = rt_material_default();
    rt_scene_info info;
    rt_real *pos;
    size_t i;
    double t0;
    int id;
    if (!b) return NULL;
    memset(&sd, 0, sizeof sd);
    sd.allocator.alloc = br_alloc;
    sd.allocator.free = br_free;
    sd.allocator.user = &b->mem;
#ifdef _OPENMP
    if (threads > 1) {
        b->threads = threads;
        sd.parallel_for = br_parallel_for;
        sd.parallel_user = &b->threads;
    }
#endif
    pos = (rt_real *)malloc(3 * m->vertex_count * sizeof *pos);
    if (!pos || rt_scene_create(&b->s, &sd) != RT_OK) { free(pos); free(b); return NULL; }
    for (i = 0; i < 3 * m->vertex_count; i++) pos[i] = (rt_real)m->positions[i];
    memset(&md, 0, sizeof md);
    md.positions = pos;
    md.vertex_count = m->vertex_count;
    md.indices = m->indices;
    md.triangle_count = m->triangle_count;
    rt_scene_add_material(b->s, &mat, &md.material);
    t0 = bench_clock(threads, 0);
    if (rt_scene_add_mesh(b->s, &md, &id) != RT_OK) { free(pos); rt_scene_destroy(b->s); free(b); return NULL; }
    *add_s = bench_clock(threads, 0) - t0;
    free(pos);
    t0 = bench_clock(threads, 0);
    if (rt_scene_commit(b->s) != RT_OK) { rt_scene_destroy(b->s); free(b); return NULL; }
    *build_s = bench_clock(threads, 0) - t0;
    *bytes = b->mem.live;
    *nodes = rt_scene_get_info(b->s, &info) == RT_OK ? info.bvh_nodes : 0;
    return b;
}

static void br_destroy(void *p)
{
    br_scene *b = (br_scene *)p;
    if (!b) return;
    rt_scene_destroy(b->s);
    free(b);
}

static void br_trace_range(const rt_scene *s, const bench_ray *rays, size_t lo, size_t hi,
                           bench_hit *hits, int any, bench_counts *counts)
{
    rt_context ctx;
    rt_render_desc rd;
    size_t i;
    memset(&rd, 0, sizeof rd);
    rd.width = rd.height = 1;
    rt_context_init(&ctx, s, &rd);
    for (i = lo; i < hi; i++) {
        const bench_ray *r = &rays[i];
        rt_ray ray;
        ray.org = rt_vec(r->org[0], r->org[1], r->org[2]);
        ray.dir = rt_vec(r->dir[0], r->dir[1], r->dir[2]);
        ray.tmin = r->tmin;
        ray.tmax = r->tmax == INFINITY ? (rt_real)INFINITY : (rt_real)r->tmax;
        if (any) {
            hits[i].t = rt_occluded(&ctx, &ray) ? 0.0f : INFINITY;
        } else {
            rt_hit h;
            if (rt_intersect(&ctx, &ray, &h)) {
                hits[i].t = (float)h.t;
                hits[i].prim = h.prim;
                hits[i].ng[0] = (float)h.ng.x; hits[i].ng[1] = (float)h.ng.y; hits[i].ng[2] = (float)h.ng.z;
            } else {
                hits[i].t = INFINITY;
            }
        }
    }
    counts->nodes += ctx.stats.nodes_visited;
    counts->prims += ctx.stats.prims_tested;
}

/* packets of `size` consecutive rays through rt_intersect_packet() / rt_occluded_packet() */
static void br_trace_packets(void *p, const bench_ray *rays, size_t n, bench_hit *hits, int any, int size,
                             bench_counts *counts)
{
    const rt_scene *s = ((br_scene *)p)->s;
    rt_context ctx;
    rt_render_desc rd;
    rt_ray ray[RT_PACKET_MAX];
    rt_hit h[RT_PACKET_MAX];
    size_t lo;
    memset(&rd, 0, sizeof rd);
    rd.width = rd.height = 1;
    rt_context_init(&ctx, s, &rd);
    if (size > RT_PACKET_MAX) size = RT_PACKET_MAX;
    for (lo = 0; lo < n; lo += (size_t)size) {
        int k, m = n - lo < (size_t)size ? (int)(n - lo) : size;
        uint64_t got;
        for (k = 0; k < m; k++) {
            const bench_ray *r = &rays[lo + k];
            ray[k].org = rt_vec(r->org[0], r->org[1], r->org[2]);
            ray[k].dir = rt_vec(r->dir[0], r->dir[1], r->dir[2]);
            ray[k].tmin = r->tmin;
            ray[k].tmax = r->tmax == INFINITY ? (rt_real)INFINITY : (rt_real)r->tmax;
        }
        got = any ? rt_occluded_packet(&ctx, ray, m) : rt_intersect_packet(&ctx, ray, m, h);
        for (k = 0; k < m; k++) {
            bench_hit *o = &hits[lo + k];
            if (!(got >> k & 1)) { o->t = INFINITY; continue; }
            if (any) { o->t = 0.0f; continue; }
            o->t = (float)h[k].t;
            o->prim = h[k].prim;
            o->ng[0] = (float)h[k].ng.x; o->ng[1] = (float)h[k].ng.y; o->ng[2] = (float)h[k].ng.z;
        }
    }
    counts->nodes = ctx.stats.nodes_visited;
    counts->prims = ctx.stats.prims_tested;
}

static void br_trace(void *p, const bench_ray *rays, size_t n, bench_hit *hits, int any,
                     int threads, bench_counts *counts)
{
    const rt_scene *s = ((br_scene *)p)->s;
    counts->nodes = counts->prims = 0;
#ifdef _OPENMP
    if (threads > 1) {
        /* blocks of 1024 rays handed out in order, so that coherent rays stay together */
        const size_t block = 1024;
        long nb = (long)((n + block - 1) / block), k;
        uint64_t nodes = 0, prims = 0;
#pragma omp parallel for schedule(dynamic, 1) num_threads(threads) reduction(+ : nodes, prims)
        for (k = 0; k < nb; k++) {
            bench_counts c = {0, 0};
            size_t lo = (size_t)k * block, hi = lo + block < n ? lo + block : n;
            br_trace_range(s, rays, lo, hi, hits, any, &c);
            nodes += c.nodes; prims += c.prims;
        }
        counts->nodes = nodes; counts->prims = prims;
        return;
    }
#else
    (void)threads;
#endif
    br_trace_range(s, rays, 0, n, hits, any, counts);
}

const bench_rt_api BENCH_RT_SYM = {BENCH_RT_NAME, br_create, br_trace, br_trace_packets, br_destroy};
