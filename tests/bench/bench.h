/* bench.h - what the benchmark driver (bench.c) shares with its rt back ends (bench_rt.c,
   compiled once per configuration: double, float, and each with or without SIMD flags).

   Every system traces the same rays, given in single precision (the precision Embree takes),
   so the double build of rt sees exactly the same numbers as a double. */
#ifndef RT_BENCH_H
#define RT_BENCH_H

#include <stddef.h>
#include <stdint.h>
#include <time.h>

/* The clock of a measurement: with one thread, the processor time of this process (of the
   calling thread for traces), so that other programs running on the machine do not count;
   with several threads, wall-clock time. Needs _POSIX_C_SOURCE (defined by the includer). */
static inline double bench_clock(int threads, int thread_only)
{
    struct timespec ts;
    clock_gettime(threads > 1 ? CLOCK_MONOTONIC : thread_only ? CLOCK_THREAD_CPUTIME_ID : CLOCK_PROCESS_CPUTIME_ID, &ts);
    return (double)ts.tv_sec + 1e-9 * (double)ts.tv_nsec;
}

typedef struct bench_ray {
    float org[3], dir[3];
    float tmin, tmax;
} bench_ray;

typedef struct bench_hit {
    float t;                       /* INFINITY for a miss; any-hit: 0 occluded, INFINITY free */
    uint32_t prim;                 /* triangle index in the mesh given to create() */
    float ng[3];                   /* geometric normal, not normalised (closest hit only) */
} bench_hit;

typedef struct bench_counts {
    uint64_t nodes, prims;         /* rt_stats: node visits and primitive tests */
} bench_counts;

typedef struct bench_mesh {
    const double *positions;       /* 3 per vertex; exact in float (see bench.c) */
    size_t vertex_count;
    const uint32_t *indices;       /* 3 per triangle */
    size_t triangle_count;
} bench_mesh;

typedef struct bench_rt_api {
    const char *name;              /* "rt-double", "rt-float", ... */
    /* builds the scene with `threads` threads (1: single-threaded); returns NULL on failure.
       *add_s: rt_scene_add_mesh, *build_s: rt_scene_commit (wall clock), *bytes: what rt
       holds for the BVH and the triangles (live allocations after the commit), *nodes: BVH
       nodes. */
    void *(*create)(const bench_mesh *m, int threads, double *add_s, double *build_s,
                    size_t *bytes, size_t *nodes);
    /* traces rays [0, n) with `threads` threads: closest hit (any == 0) or any hit */
    void (*trace)(void *scene, const bench_ray *rays, size_t n, bench_hit *hits, int any,
                  int threads, bench_counts *counts);
    /* traces rays [0, n) on one thread in packets of `size` (<= 64) consecutive rays */
    void (*trace_packets)(void *scene, const bench_ray *rays, size_t n, bench_hit *hits, int any, int size,
                          bench_counts *counts);
    void (*destroy)(void *scene);
} bench_rt_api;

/* the configurations (bench_rt.c compiled six times): AVX2 flags, the compiler's defaults
   (SSE2 on x86-64), and the portable C (RT_NO_SIMD) */
extern const bench_rt_api bench_rt_double, bench_rt_float, bench_rt_double_sse2, bench_rt_float_sse2,
    bench_rt_double_portable, bench_rt_float_portable;

#endif
