/* pov.h - reads POV-Ray 3.7 scene files into rt.h scenes.

   A documented subset of POV-Ray's scene description language is read with POV-Ray's
   meaning. Everything outside it is an error naming the file, line and column, never
   silently ignored:

       scene.pov:12:5: 'isosurface' is not supported by rt
       scene.pov:3:18: expected ',' or '>', found 'sphere'

USE
       pov_scene ps;
       pov_options opt = pov_options_default();
       char err[512];
       opt.image_width = 640; opt.image_height = 480;   // the image_width/height keywords
       if (pov_load("scene.pov", &opt, &ps, err, sizeof err) != 0) { puts(err); exit(1); }
       rt_scene_commit(ps.scene);                  // left to the caller, so it can be timed
       ... render ps.scene with ps.camera; pov_to_linear() before writing a file ...
       pov_scene_free(&ps);

   No global state: several scenes may be read at once in different threads. The reader
   never reads past its input, and bounds what an input can make it do: nesting (200 levels
   of blocks, parentheses and vectors; 256 of #if; 32 of #include, 4096 #includes in all),
   identifiers (256 characters), strings (4096), files (max_file_size), primitives after
   instancing (max_primitives). Only regular files are read.

THE SUBSET
   Lexical: both comment styles (block comments nest, as in POV-Ray), numbers, strings with
   \ escapes, POV-Ray's reserved words (a reserved word rt lacks is "not supported by rt").
   Directives: #version (3.7 rules from 3.70 on; no #version anywhere, even in an include,
   means POV-Ray 3.62 rules); #declare and #local (floats, vectors, colours, strings,
   pigments, finishes, textures, interiors, materials, transforms, objects); #undef; #if,
   #elseif, #else, #end, #ifdef, #ifndef (anywhere, also inside blocks); #include (the
   scene's folder, the including file's folder, then the library paths, default
   /usr/share/povray-3.7/include; ".inc" is tried when the name has no extension); #default
   (texture, pigment, finish); #debug (dropped), #warning (to the warning callback),
   #error. #macro definitions are skipped; calling a macro is an error. #while, #for,
   #switch, #fopen, #read, #write and arrays are errors.
   Expressions: POV-Ray's grammar and promotion rules (a float fills every component, a
   shorter vector is padded with 0): + - * / unary - + !, comparisons, & |, ?:, vectors of 2
   to 5 components with optional commas, .x .y .z .t .u .v .red .green .blue .filter
   .transmit .gray; x y z t u v pi true false yes no on off version image_width image_height
   clock (0) clock_on (0); abs acos acosh asin asinh atan atan2 atanh ceil cos cosh degrees
   div exp floor int ln log max min mod pow radians select sin sinh sqr sqrt tan tanh
   vaxis_rotate vcross vdot vlength vnormalize vrotate defined; strings: literals, string
   identifiers, concat. Division by zero is an error (POV-Ray warns and goes on).
   Colours: color/colour, rgb rgbf rgbt rgbft, srgb srgbf srgbt srgbft (after assumed_gamma),
   red green blue filter transmit, colour identifiers and colour arithmetic.
   Scene: camera (perspective orthographic fisheye ultra_wide_angle omnimax panoramic
   spherical cylinder 1-4; location look_at right up direction sky angle [H [, V] for
   spherical]; resolved in POV-Ray's fixed order by rt_camera_init, then translate, rotate,
   scale, matrix and transform move the resolved vectors); light_source (point lights:
   colour, fade_distance, fade_power, shadowless, transforms; also inside unions);
   global_settings (assumed_gamma, max_trace_level clamped to 1..256, adc_bailout,
   ambient_light); background (3.7: rgb * (1 - transmit); 3.6: filter and transmit dropped).
   Objects: sphere, plane, triangle, smooth_triangle, mesh (triangle and smooth_triangle),
   mesh2 (vertex_vectors, normal_vectors, face_indices, normal_indices; a face whose three
   normals are equal is flat, as in POV-Ray; mesh vertices and normals are single precision,
   as in POV-Ray), union, object { IDENTIFIER or object, modifiers }; box; intersection,
   difference, merge (examples/rt_csg.h: POV-Ray's rules; children: spheres, also under
   non-uniform scales, planes, boxes, unions and CSG, each with its own texture and
   no_shadow).
   Object modifiers: pigment, finish, texture, interior, material, translate, rotate (x then
   y then z, degrees, right-handed matrices), scale (a zero component becomes 1, as in
   POV-Ray), matrix, transform (blocks, identifiers, inverse), no_shadow, inverse,
   clipped_by { objects } (or { bounded_by }), bounded_by (read and dropped: rt bounds each
   object itself, so a bound that holds the object changes nothing); hollow,
   no_radiosity, split_union and hierarchy are read and have no effect on the image (they
   only concern media, radiosity and bounding). Textures follow POV-Ray: pigment and finish
   modify the object's texture in place, a union's texture goes to its children that have
   none, and textures move with the transforms that follow them.
   Pigments: a colour, or checker with up to two colours (blue and green by default), with
   pigment identifiers, transforms and quick_color (used by POV-Ray below +Q6 only).
   Finish: every rt_finish field: ambient, emission, diffuse [albedo], brilliance, phong
   [albedo], phong_size, specular [albedo], roughness (0 allowed, with a warning), metallic
   [amount], reflection C (old syntax) or reflection { min [, max] [fresnel [on|off]]
   [falloff F] [exponent E] [metallic [M]] } (fresnel with one value: it is the maximum and
   the minimum is 0), reflection_exponent, conserve_energy; albedo is applied at the end of
   the block; ior in a finish (old syntax) goes to the object's interior.
   Interior: ior, fade_distance, fade_power, fade_color.

   Not representable in rt.h, and therefore errors: a sphere under a non-uniform scale, a
   checker pigment under anything but scale and translate, layered textures, textures per
   mesh triangle, backside diffuse, crand, caustics, dispersion, refraction other than 1,
   +UA-style alpha output, focal blur, normals (bumps), every other object, pattern and
   light type, media, fog, sky_sphere, radiosity and photons.

OUTPUT GAMMA
   pov_to_linear() turns the rendered (working-space) values into linear light as POV-Ray
   does before it writes a file: unchanged with assumed_gamma 1 (or a 3.7 scene without it);
   value^g with assumed_gamma g; sRGB-decoded in a pre-3.7 scene without assumed_gamma. */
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
    /* How the scene is created (rt_scene_create): its allocator and the threads that build
       its BVH (parallel_for). NULL: rt.h's defaults. */
    const rt_scene_desc *scene_desc;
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
    void *kept;                      /* what the scene's user geometry points into (private) */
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
