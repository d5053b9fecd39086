/* example.h - what the examples share: rendering on all cores, saving the images, printing
   the counters. Include it after rt.h and rt_image.h.

   Rendering: rt_render() may be called by many threads at once on disjoint rows of one
   framebuffer, each with its own rt_render_desc and rt_stats. So the examples split the image
   into rows and let OpenMP hand them out one at a time (schedule(dynamic, 1)), because rows
   cost very different amounts: a row of sky is nearly free, a row through glass is not.
   Without OpenMP (e.g. clang without -fopenmp) the same loop simply runs on one core. */
#ifndef RT_EXAMPLE_H
#define RT_EXAMPLE_H

#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <time.h>
#ifdef _OPENMP
#include <omp.h>
#endif

/* each example uses some of these */
#if defined(__GNUC__) || defined(__clang__)
#define EXAMPLE_FN static __attribute__((unused))
#else
#define EXAMPLE_FN static
#endif

/* The output directory: argv[1], or build/examples. */
EXAMPLE_FN const char *example_output_dir(int argc, char **argv)
{
    return argc > 1 ? argv[1] : "build/examples";
}

EXAMPLE_FN double example_seconds(void)
{
#ifdef _OPENMP
    return omp_get_wtime();
#else
    return (double)clock() / CLOCKS_PER_SEC; /* one thread: processor time is wall time */
#endif
}

/* Renders every row of desc's image and leaves the counters of all threads in *total. */
EXAMPLE_FN rt_result example_render(const rt_scene *scene, const rt_render_desc *desc,
                                rt_stats *total)
{
    int threads = 1, y, t, i;
    rt_result result = RT_OK;
    rt_stats *per_thread;
#ifdef _OPENMP
    threads = omp_get_max_threads();
#endif
    /* One rt_stats per thread: nothing is shared while rendering, so nothing is locked. */
    per_thread = (rt_stats *)calloc((size_t)threads, sizeof *per_thread);
    if (!per_thread) return RT_ERROR_OUT_OF_MEMORY;
#ifdef _OPENMP
#pragma omp parallel for schedule(dynamic, 1)
#endif
    for (y = 0; y < desc->height; y++) {
        rt_render_desc row = *desc;
        rt_result r;
        int me = 0;
#ifdef _OPENMP
        me = omp_get_thread_num();
#endif
        row.row_begin = y;
        row.row_end = y + 1;
        row.stats = &per_thread[me];
        r = rt_render(scene, &row);
        if (r != RT_OK) {
#ifdef _OPENMP
#pragma omp critical
#endif
            result = r;
        }
    }
    memset(total, 0, sizeof *total);
    for (t = 0; t < threads; t++) {
        for (i = 0; i < RT_RAY_TYPES; i++) total->rays[i] += per_thread[t].rays[i];
        total->nodes_visited += per_thread[t].nodes_visited;
        total->prims_tested += per_thread[t].prims_tested;
        total->render_seconds += per_thread[t].render_seconds;
    }
    free(per_thread);
    return result;
}

/* Writes dir/name.png and dir/name.exr; says why on stderr if it cannot. 0 on success. */
EXAMPLE_FN int example_save(const char *dir, const char *name, const float *fb, int width,
                        int height)
{
    static const char *const ext[2] = {".png", ".exr"};
    char path[4096];
    rt_image_error err;
    int i;
    for (i = 0; i < 2; i++) {
        if (snprintf(path, sizeof path, "%s/%s%s", dir, name, ext[i]) >= (int)sizeof path) {
            fprintf(stderr, "%s: output directory name too long\n", dir);
            return 1;
        }
        if (rt_image_write(path, fb, width, height, &err) != RT_IMAGE_OK) {
            fprintf(stderr, "%s\n", err.message);
            return 1;
        }
    }
    return 0;
}

/* One line: size, wall time, the rays of each kind and the traversal work. */
EXAMPLE_FN void example_report(const char *name, int width, int height, const rt_stats *s,
                           double seconds)
{
    double rays = 0;
    int i;
    for (i = 0; i < RT_RAY_TYPES; i++) rays += (double)s->rays[i];
    printf("%s: %dx%d in %.3f s, %.2f Mrays/s: %llu primary, %llu reflected, "
           "%llu transmitted, %llu shadow rays; %llu nodes visited, %llu primitives tested\n",
           name, width, height, seconds, seconds > 0 ? rays / seconds * 1e-6 : 0.0,
           (unsigned long long)s->rays[RT_RAY_PRIMARY],
           (unsigned long long)s->rays[RT_RAY_REFLECTED],
           (unsigned long long)s->rays[RT_RAY_TRANSMITTED],
           (unsigned long long)s->rays[RT_RAY_SHADOW], (unsigned long long)s->nodes_visited,
           (unsigned long long)s->prims_tested);
}

/* Renders desc's image into a new framebuffer, saves it as name.png and name.exr in dir and
   prints the counters: the last steps of every example. 0 on success. */
EXAMPLE_FN int example_render_and_save(const rt_scene *scene, rt_render_desc desc,
                                   const char *dir, const char *name)
{
    rt_stats stats;
    rt_result r;
    double t0;
    int failed;
    desc.framebuffer =
        (float *)malloc((size_t)desc.width * (size_t)desc.height * 3 * sizeof(float));
    if (!desc.framebuffer) {
        fprintf(stderr, "%s: out of memory for a %dx%d image\n", name, desc.width, desc.height);
        return 1;
    }
    t0 = example_seconds();
    r = example_render(scene, &desc, &stats);
    if (r != RT_OK) {
        fprintf(stderr, "%s: rt_render: %s\n", name, rt_result_string(r));
        free(desc.framebuffer);
        return 1;
    }
    example_report(name, desc.width, desc.height, &stats, example_seconds() - t0);
    failed = example_save(dir, name, desc.framebuffer, desc.width, desc.height);
    free(desc.framebuffer);
    return failed;
}

#endif /* RT_EXAMPLE_H */
