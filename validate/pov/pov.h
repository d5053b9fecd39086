/* pov.h - reads POV-Ray 3.7 scene files into rt.h scenes.

   A documented subset of POV-Ray's scene description language is read with POV-Ray's
   meaning. Everything outside it is an error naming the file, line and column, never
   silently ignored:

       scene.pov:12:5: 'parametric' is not supported by rt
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
   (texture, pigment, finish); #debug (to the debug callback), #warning (to the scene_warning or warning callback),
   #error; #macro and its calls (POV-Ray's textual bodies; one identifier as argument is
   passed by reference), #while, #for, #switch/#case/#range/#break/#else, arrays (up to 5
   dimensions, initialisers); #fopen (read, write, append), #read (comma-separated floats,
   vectors and strings; the file identifier undefined after its last value), #write
   (floats %g, vectors <%g,...> and a space, as POV-Ray), #fclose: files are read from the
   working directory or as #include finds them, and written, whole when closed (or at the
   scene's end; not on an error), only into the working directory (a name without a
   folder, as POV-Ray's restricted file I/O). #debug text goes to the debug callback. rand/seed are POV-Ray's generator; str vstr chr substr strupr strlwr
   strlen strcmp val asc file_exists dimensions dimension_size bitwise_and/or/xor; clock
   and the animation keywords from pov_options.
   A #declare or #local whose value holds what rt does not support is skipped (balanced
   brackets; #if inside it is run) and the error comes where the identifier is used,
   naming both places:
       scene.pov:12:5: 'Cylinder_X' cannot be used: its declaration at shapes_old.inc:42:1
       uses 'quadric', which is not supported by rt
   so the standard includes, which declare much a scene never uses, can be read. default
   { } is also read without '#', as POV-Ray does.
   Expressions: POV-Ray's grammar and promotion rules (a float fills every component, a
   shorter vector is padded with 0): + - * / unary - + !, comparisons, & |, ?:, vectors of 2
   to 5 components with optional commas, .x .y .z .t .u .v .red .green .blue .filter
   .transmit .gray; x y z t u v pi true false yes no on off version image_width image_height
   clock (0) clock_on (0); abs acos acosh asin asinh atan atan2 atanh ceil cos cosh degrees
   div exp floor int ln log max min mod pow radians select sin sinh sqr sqrt tan tanh
   vaxis_rotate vcross vdot vlength vnormalize vrotate defined; trace(Object, Start, Dir [,
   Normal]) (the object as the scene would hold it, traced by rt.h); strings: literals, string
   identifiers, concat. User functions: function { expr } of x y z (u v), function(a, b, ...)
   { expr }, function { pigment { } }, function { pattern { } } and function { transform { } }
   (a vector of x y z), called in expressions and
   in other functions (functions.inc's f_r, f_sphere, f_torus, f_rounded_box, f_noise3d,
   f_noise_generator, f_ridged_mf, f_ridge, f_hetero_mf, f_helix1, f_superellipsoid; the others are errors where used). Division by zero is an error (POV-Ray warns and goes on).
   Colours: color/colour, rgb rgbf rgbt rgbft, srgb srgbf srgbt srgbft (after assumed_gamma),
   red green blue filter transmit, colour identifiers and colour arithmetic.
   Scene: camera (perspective orthographic fisheye ultra_wide_angle omnimax panoramic
   spherical cylinder 1-4; location look_at right up direction sky angle [H [, V] for
   spherical]; resolved in POV-Ray's fixed order by rt_camera_init, then translate, rotate,
   scale, matrix and transform move the resolved vectors; normal { } perturbs the rays,
   rt_camera.normal, the camera's transforms leaving its pattern where it is); light_source (colour,
   fade_distance, fade_power, transforms; spotlight with radius, falloff, tightness,
   point_at; cylinder likewise; parallel; shadowless, which as in POV-Ray ends a spotlight
   or cylinder given before it; area_light <a1>, <a2>, n1, n2 with adaptive, jitter (rt's
   own sequence), circular, orient, area_illumination; looks_like { object } (moved to the
   light, no shadow); media_interaction and media_attenuation read and ignored, as rt has
   no media; also inside unions, items given after a transform are not moved by it);
   fog (fog_type 1 or 2, distance, colour with filter and transmit, fog_offset, fog_alt,
   turbulence with turb_depth, octaves, omega, lambda,
   up with rotate, scale, matrix and transform; translate ignored with a warning);
   global_settings (assumed_gamma, max_trace_level clamped to 1..256, adc_bailout,
   ambient_light); background (3.7: rgb * (1 - transmit); 3.6: filter and transmit dropped);
   sky_sphere (pigments layered over the background, emission, transforms, identifiers; the
   last one counts; 3.7's layering, or the older one before 3.7; on rt_settings.sky).
   Objects: sphere, plane, triangle, smooth_triangle, mesh (triangle and smooth_triangle),
   mesh2 (vertex_vectors, normal_vectors, face_indices, normal_indices; a face whose three
   normals are equal is flat, as in POV-Ray; mesh vertices and normals are single precision,
   as in POV-Ray), union, object { IDENTIFIER or object, modifiers }; box, cylinder [open],
   cone [open], disc (with a hole radius), torus, quadric, poly { order, <coefficients> }
   (orders 2..35), cubic, quartic, blob (threshold; sphere, cylinder [strength] and the old
   component; negative strengths; a component's own transforms and textures, blended by the
   components' fields as POV-Ray does),
   prism (every spline and sweep, sub-curves, open, sturm), polygon (sub-polygons), text (ttf
   fonts through FreeType, laid out as POV-Ray 3.7; not its internal fonts), superellipsoid,
   sphere_sweep (linear_spline, cubic_spline, b_spline), lathe (every spline), sor,
   height_field (PNG, JPEG, GIF, TGA, pot or function W, H { }; smooth, water_level), julia_fractal (quaternion sqr,
   cube; hypercomplex sqr, cube, reciprocal; max_iteration, precision, slice), isosurface (function, contained_by box or sphere,
   threshold, accuracy, max_gradient, open, max_trace, all_intersections; evaluate read and
   ignored; not inside CSG), bicubic_patch (tessellated to a mesh as POV-Ray does; u_steps,
   v_steps; flatness by rt's own test), as examples/rt_shapes.h shapes on rt.h's user-geometry seam, under any transform (a sphere
   too where it needs it: under a non-uniform scale, a shear or inverse; otherwise it stays
   rt.h's own sphere). POV-Ray's degenerate cases: a cylinder or cone whose base is its cap is
   an error, as in POV-Ray; an empty shape (radius 0, a hole as large as its disc, a zero
   disc normal, a quadric without A..I) is dropped with a warning, as POV-Ray shows nothing
   of it; radii POV-Ray squares (cylinder, disc) may be negative. intersection, difference,
   merge (examples/rt_csg.h: POV-Ray's rules; children: any of the shapes above, unions
   and CSG, each with its own texture and no_shadow).
   Object modifiers: pigment, finish, texture, interior, material, translate, rotate (x then
   y then z, degrees, right-handed matrices), scale (a zero component becomes 1, as in
   POV-Ray), matrix, transform (blocks, identifiers, inverse), no_shadow, no_image,
   no_reflection (rt.h's RT_OBJECT_NO_IMAGE, RT_OBJECT_NO_REFLECTION), inverse (inside
   and outside swapped: a plane's other half-space; not on a union), clipped_by { objects }
   (or { bounded_by }), bounded_by (on shapes and CSG as POV-Ray applies it: only rays that
   meet the bound test the object, which cuts an unbounded poly off at the bound's
   silhouette; on CSG its box also narrows rt's box, which an intersection of planes needs;
   elsewhere dropped: rt bounds each object itself, so a bound that holds the object changes
   nothing), sturm [bool] (poly, cubic, quartic, torus, blob: no effect, the roots are
   isolated anyway), hollow (fog reaches
   inside it); no_radiosity, split_union and hierarchy are read and have no effect on the
   image (they only concern radiosity and bounding; hierarchy also on a blob). Textures follow POV-Ray: pigment and finish
   modify the object's texture in place, a union's texture goes to its children that have
   none, and textures move with the transforms that follow them. Layered textures (several
   texture { } on an object, in a #declare or a material; the last one is the top layer)
   are shaded layer by layer as POV-Ray 3.7 does (rt.h's LAYERED MATERIALS); transforms
   move every layer. Pattern textures: a pattern with texture_map { [v texture items] ... },
   average texture_map { [[weight] texture items] ... } (up to 8) or checker, hexagon and
   brick with texture { } lists (black where left out): each texture is shaded in full and
   the colours blended (rt.h's MATERIAL MAPS); the textures move with every transform of
   their owner, and their pigments are evaluated where its turbulence moved the point, as
   POV-Ray 3.7 does; not in a layered texture.
   Pigments: a colour, an image_map (PNG, JPEG, GIF, TGA: png/jpeg/gif/tga "file" or by extension, gamma G | srgb,
   premultiplied, once, interpolate 2 | 3 | 4, map_type 0 | 1 | 2 | 5, use_color, use_index,
   filter/transmit all F or N, F; POV-Ray 3.7's gamma handling of image files; its own
   turbulence in the image's space, under its transforms and warps), or a
   pattern: agate, boxed, bozo, brick, bumps, cells, checker,
   crackle, cylindrical, dents, gradient V, granite, hexagon, leopard, marble, onion,
   planar, quilted, radial, ripples, spherical, spotted, waves, wood, wrinkles, function,
   mandel, julia, magnet (exponent, exterior and interior types; not as normals), object { OBJECT
   list } (1 inside, as inside(): a list of 2 colours, pigments, textures or normals), with their
   own modifiers (agate_turb; brick_size, mortar; metric, offset, form, solid; control0,
   control1), warp { turbulence | repeat } between the transforms, turbulence, octaves, omega, lambda, frequency, phase, ramp_wave,
   triangle_wave, sine_wave, scallop_wave, cubic_wave, poly_wave [E], noise_generator; a
   color_map/colour_map ([v colour] entries, the old [v1, v2 colour colour], up to 256,
   or a color_map identifier; entries out of order are kept and searched as POV-Ray
   searches them, see pattern.h) or, for checker, hexagon and brick, a list of up to 2, 3, 2
   colours (POV-Ray's defaults for the rest); with pigment identifiers, transforms and
   quick_color (used by POV-Ray below +Q6 only); pigment_map { [v pigment items] ... }
   (the pigments around the pattern's value blended linearly; they move with every
   transform of their owner, before the map or after it, and are evaluated where the
   owner's turbulence moved the point, as POV-Ray 3.7 does) and average pigment_map
   { [weight pigment items] ... } (the weighted mean); checker, hexagon and brick take
   pigments instead of colours too (pigment { } ..., a pigment_map at 0, 1, 2). A pattern is evaluated in its own space
   (the inverse of its transforms, then its object's), with filter and transmit from the
   map, as POV-Ray 3.7 computes them (validate/pov/pattern.c); global_settings
   noise_generator (default 2, 1 before #version 3.5) and number_of_waves.
   Normals (validate/pov/normal.c, on rt.h's normal programs): normal { } in a texture, an
   object, #declare and #default, with any of the patterns above [amount] (bumps, dents,
   wrinkles, ripples, waves and quilted analytic, the rest by POV-Ray's four samples), facets
   (size, coords, metric), bump_size, accuracy, slope_map { [v <height, slope>] },
   normal_map { [v normal items] }, checker/hexagon/brick with a list of normals, the
   pattern modifiers and transforms; no_bump_scale read. Not: bump_map, average.
   Finish: every rt_finish field: ambient, emission, diffuse [albedo], brilliance, phong
   [albedo], phong_size, specular [albedo], roughness (0 allowed, with a warning), metallic
   [amount], reflection C (old syntax) or reflection { min [, max] [fresnel [on|off]]
   [falloff F] [exponent E] [metallic [M]] } (fresnel with one value: it is the maximum and
   the minimum is 0), reflection_exponent, conserve_energy; albedo is applied at the end of
   the block; ior in a finish (old syntax) goes to the object's interior.
   Interior: ior, fade_distance, fade_power, fade_color.

   Not representable in rt.h, and therefore errors: a cone with a negative radius, a torus
   with a negative major radius, a texture_map in a layered texture, textures per mesh triangle, backside diffuse, caustics,
   dispersion, refraction other than 1, +UA-style alpha output, image files other than PNG, JPEG, GIF, TGA, pot,
   bump_map, a color_map on checker, hexagon or brick, warp, every other object, pattern and light
   type, projected_through and fog turbulence.
   Beyond a Whitted tracer, and errors unless opt.approximate is set, which leaves them out
   with one warning "approximation: ..." per feature: radiosity, photons (global_settings;
   an object's or light's photons { } and radiosity { } are skipped, they only matter with
   the global ones), media (interior and atmospheric; light media_interaction and
   media_attenuation are read), subsurface (global_settings, finish), focal blur (camera
   aperture above 0; blur_samples, focal_point, confidence, variance, bokeh are read), and
   finish crand above 0 (POV-Ray's random graininess, different in every render of it).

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
    int no_includes;                 /* refuse every #include and #fopen (for fuzzing) */
    /* refuse #fopen to write or append; else rt writes those files, whole, into the working
       directory when they are closed */
    int no_file_writes;
    /* What is beyond a Whitted tracer (radiosity, photons, media, subsurface, focal blur) is
       an error; nonzero: it is left out, with one warning per feature "approximation: ..."
       (build/rt --approximate). */
    int approximate;
    /* How the scene is created (rt_scene_create): its allocator and the threads that build
       its BVH (parallel_for). NULL: rt.h's defaults. */
    const rt_scene_desc *scene_desc;
    /* Warnings (e.g. "zero roughness used"); NULL: dropped. */
    void (*warning)(void *user, const char *message);
    /* The text of each #debug, as it is (POV-Ray's debug stream); NULL: dropped. */
    void (*debug)(void *user, const char *text);
    /* Each #warning as POV-Ray prints it ("File 'a.pov' line 5: Parse Warning: text", one
       line without its newline); NULL: to warning, as rt's own warnings. */
    void (*scene_warning)(void *user, const char *line);
    /* Animation: the clock, clock_delta, clock_on, frame_number, initial_frame,
       final_frame, initial_clock and final_clock keywords (all 0 by default, as POV-Ray
       without animation options). */
    double clock, clock_delta, initial_clock, final_clock;
    int clock_on, frame_number, initial_frame, final_frame;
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
    void *patterns;                  /* the pattern pigments' data, used by scene; internal */
    void *kept;                      /* what the scene's shapes are made of (pov_scene_free) */
    /* mesh_camera: the raygen program (rt_programs.raygen, .user) that makes the camera's
       rays; NULL: the camera's rays are rt_camera_ray's */
    rt_color (*raygen)(rt_context *ctx, double x, double y, void *user);
    void *raygen_user;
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
