/* pov.h - reads POV-Ray 3.7 scene files into rt.h scenes.

   A documented subset of POV-Ray's scene description language is read with POV-Ray's
   meaning; everything outside it is an error naming the file, line and column, never
   silently ignored:

       scene.pov:12:5: 'isosurface' is not supported by rt
       scene.pov:3:18: expected ',' or '>', found 'sphere'

   Supported (see validate/README.md for the details):
     #version, #declare, #local, #undef, #if/#elseif/#else/#end, #ifdef, #ifndef, #include,
     #default, #debug, #warning, #error; #macro definitions are skipped (calling one is an
     error); both comment styles.
     global_settings { assumed_gamma max_trace_level adc_bailout ambient_light },
     background, camera (every type, look_at, sky, angle, transforms), light_source (point:
     colour, fade_distance, fade_power, shadowless, transforms).
     sphere, plane, triangle, smooth_triangle, mesh, mesh2, union, object, with pigment
     (colours, checker), finish (every field of rt_finish), texture, interior, material,
     no_shadow, hollow, translate, rotate, scale, matrix, transform.
     Float and vector expressions with POV-Ray's operators and functions.

   Use:
       pov_scene ps;
       pov_options opt = pov_options_default();
       char err[512];
       opt.image_width = 640; opt.image_height = 480;
       if (pov_load("scene.pov", &opt, &ps, err, sizeof err) != 0) { puts(err); exit(1); }
       rt_scene_commit(ps.scene);               // not done by the reader, so it can be timed
       ... render with ps.camera; convert with pov_to_linear() before writing ...
       pov_scene_free(&ps);

   No global state: several scenes may be read at once in different threads. */
#ifndef POV_H
#define POV_H

#include <stddef.h>
#include "rt.h"

#ifdef __cplusplus
extern "C" {
#endif

typedef struct pov_options {
    /* Folders searched for #include after the scene's own folder (POV-Ray's Library_Path).
       NULL: POV-Ray's installed library, /usr/share/povray-3.7/include. */
    const char *const *library_paths;
    int library_path_count;
    int image_width, image_height;   /* the image_width and image_height keywords */
    int output_alpha;                /* +UA: changes how background{} is read (not renderable) */
    size_t max_file_size;            /* per file read, bytes; 0: 1 GiB */
    size_t max_primitives;           /* after instancing; 0: 100 million */
    int no_includes;                 /* refuse every #include (for fuzzing) */
    /* Warnings (e.g. "zero roughness used"); NULL: dropped. */
    void (*warning)(void *user, const char *message);
    void *user;
} pov_options;

/* How the stored (working-space) values become linear light when written to a file. */
typedef enum pov_gamma_mode {
    POV_GAMMA_LINEAR = 0,            /* assumed_gamma 1, or a 3.7 scene without it */
    POV_GAMMA_POWER,                 /* assumed_gamma g != 1: linear = value^g */
    POV_GAMMA_LEGACY                 /* no assumed_gamma in a pre-3.7 scene: values are
                                        taken as sRGB-encoded, linear = decode(value) */
} pov_gamma_mode;

typedef struct pov_scene {
    rt_scene *scene;                 /* filled, not committed */
    rt_camera camera;
    rt_settings settings;            /* also set on scene */
    double version;                  /* the effective language version (3.62 without #version) */
    pov_gamma_mode gamma_mode;
    double assumed_gamma;            /* POV_GAMMA_POWER only */
    size_t spheres, planes, triangles, lights, rejected, warnings;
} pov_scene;

pov_options pov_options_default(void);

/* Reads a scene file. Returns 0 on success; otherwise nonzero, with a one-line message
   "file:line:column: what" in err (err may be NULL) and *out zeroed. */
int pov_load(const char *path, const pov_options *opt, pov_scene *out, char *err, size_t errsize);

/* The same, from memory; name is used in messages and for the folder of #include. */
int pov_load_memory(const char *name, const char *text, size_t len, const pov_options *opt,
                    pov_scene *out, char *err, size_t errsize);

void pov_scene_free(pov_scene *ps);

/* Converts n RGB triples from the scene's working space to linear light (in place), as
   POV-Ray does before writing a file. A no-op for POV_GAMMA_LINEAR. */
void pov_to_linear(const pov_scene *ps, float *rgb, size_t n);

/* One working-space value to linear light (the same conversion). */
double pov_value_to_linear(const pov_scene *ps, double v);

#ifdef __cplusplus
}
#endif
#endif
