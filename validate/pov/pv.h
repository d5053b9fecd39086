/* pv.h - the scene reader's insides, shared by its files (see README.md); pov.h is the API.

   A hand-written lexer over memory buffers (lex.c) feeds a recursive-descent parser
   (expr.c, texture.c, object.c, scene.c, directives.c) that builds a small tree of objects,
   so that #declare'd objects can be instanced with their own transforms and textures; a
   last pass (build.c) flattens the tree into an rt_scene. Errors unwind with longjmp to
   pov_load (pov.c); every allocation is on one list that is freed in one go, so an error
   anywhere leaks nothing. The code is C99 and also valid C++. */
#ifndef PV_H
#define PV_H

#include "pov.h"
#include "pattern.h"

#include <setjmp.h>
#include <stddef.h>
#include <stdint.h>

#define PV_MAX_INCLUDE 32          /* nested #include files */
#define PV_MAX_MACRO 200           /* nested macro calls (a runaway recursion stops here) */
#define PV_MAX_SRC (PV_MAX_INCLUDE + PV_MAX_MACRO + 1)   /* files and macro bodies being read */
#define PV_MAX_INCLUDES 4096       /* #include directives in all */
#define PV_MAX_DEPTH 200           /* nested blocks, parentheses and vectors */
#define PV_MAX_COND 256            /* nested #if, #while, #for, #switch */
#define PV_MAX_ITERATIONS 100000000UL   /* loop rounds in all: a loop that never ends stops */
#define PV_MAX_NAME 256            /* identifier length */
#define PV_MAX_STRING 4096
#define PV_EPS 1e-10               /* POV-Ray's EPSILON */
#define PV_PI 3.14159265358979323846

/* ---- memory: every block is on one list, so that an error anywhere frees everything ---- */
typedef union pv_align { long double ld; void *p; long long ll; double d; } pv_align;
typedef struct pv_block { struct pv_block *prev, *next; } pv_block;
/* the user's bytes start at a maximally aligned offset */
#define PV_HDR ((sizeof(pv_block) + sizeof(pv_align) - 1) / sizeof(pv_align) * sizeof(pv_align))

/* ---- tokens ---- */
enum {
    TK_EOF = 256, TK_NUM, TK_STR, TK_IDENT, TK_KW, TK_DIR, TK_LE, TK_GE, TK_NE
};

/* light_source types and area lights, fog, sky_sphere (lights.c) */
#define PV_KEYWORDS_LIGHTS(X) \
    X(adaptive) X(area_illumination) X(area_light) X(circular) X(distance) X(fog) \
    X(fog_alt) X(fog_offset) X(fog_type) X(jitter) X(lambda) X(looks_like) \
    X(media_attenuation) X(media_interaction) X(octaves) X(omega) X(orient) X(parallel) \
    X(point_at) X(projected_through) X(radius) X(spotlight) X(tightness) X(turb_depth) \
    X(turbulence)

/* pattern pigments (pigment.c) */
#define PV_KEYWORDS_PATTERN(X) \
    X(agate) X(agate_turb) X(boxed) X(bozo) X(brick) X(brick_size) X(bumps) X(cells) \
    X(color_map) X(colour_map) X(control0) X(control1) X(crackle) X(cubic_wave) \
    X(cylindrical) X(dents) X(form) X(frequency) X(gradient) X(granite) X(hexagon) \
    X(leopard) X(marble) X(metric) X(mortar) X(noise_generator) X(number_of_waves) \
    X(offset) X(onion) X(phase) X(planar) X(poly_wave) X(quilted) \
    X(radial) X(ramp_wave) X(ripples) X(scallop_wave) X(sine_wave) X(solid) X(spotted) \
    X(triangle_wave) X(waves) X(wood) X(wrinkles) PV_KEYWORDS_FRACTAL(X)

/* the fractal patterns (pattern.c); warp (pigment.c) */
#define PV_KEYWORDS_FRACTAL(X) X(exterior) X(julia) X(magnet) X(mandel) X(warp) PV_KEYWORDS_WARP(X)
/* the warps (warp.c) */
#define PV_KEYWORDS_WARP(X) X(flip) X(repeat)
#define PV_WARPS_MAX 4

/* the directive language: arrays, strings, random numbers */
#define PV_KEYWORDS_LANG(X) \
    X(array) X(asc) X(bitwise_and) X(bitwise_or) X(bitwise_xor) X(chr) X(dimension_size) \
    X(dimensions) X(file_exists) X(rand) X(seed) X(str) X(strcmp) X(strlen) X(strlwr) \
    X(strupr) X(substr) X(val) X(vstr)

/* What is beyond a Whitted tracer (pv_beyond), and the camera's focal blur items */
#define PV_KEYWORDS_BEYOND(X) \
    X(aperture) X(blur_samples) X(bokeh) X(confidence) X(focal_point) X(media) \
    X(photons) X(radiosity) X(subsurface) X(variance)

/* file I/O (fileio.c; read and write are directive words); object modifiers (object.c) */
#define PV_KEYWORDS_LANG3(X) X(append) X(no_image) X(no_reflection) X(trace) \
    X(crand) /* finish (texture.c): left out (pv_beyond) */

/* shapes.c */
#define PV_KEYWORDS_SHAPES(X) X(box) X(cone) X(disc) X(open) X(quadric) X(sturm) X(torus)

/* normals (normal.c) */
#define PV_KEYWORDS_NORMAL(X) \
    X(accuracy) X(bump_size) X(coords) X(facets) X(no_bump_scale) X(normal) X(normal_map) \
    X(size) X(slope_map)
/* poly.c */
#define PV_KEYWORDS_POLY(X) X(cubic) X(poly) X(quartic)
/* blob.c */
#define PV_KEYWORDS_BLOB(X) X(blob) X(component) X(strength) X(threshold)

/* CSG (csg.c) */
/* material_map (image.c) */
#define PV_KEYWORDS_MATMAP(X) X(material_map)
#define PV_KEYWORDS_MAPS(X) X(average) X(pigment_map) X(texture_map)
#define PV_KEYWORDS_CSG(X) X(bounded_by) X(clipped_by) X(difference) X(intersection) X(merge)

/* sky_sphere (sky.c) */
#define PV_KEYWORDS_SKY(X) X(sky_sphere)

/* image_map (image.c): its items and the image file types (all but png refused) */
#define PV_KEYWORDS_IMAGE(X) \
    X(all) X(bmp) X(exr) X(gamma) X(gif) X(hdr) X(iff) X(image_map) X(interpolate) X(jpeg) \
    X(map_type) X(once) X(pgm) X(png) X(pot) X(ppm) X(premultiplied) X(sys) X(tga) X(tiff) \
    X(use_color) X(use_colour) X(use_index)

/* finish { irid { } } and global_settings { irid_wavelength } (irid.c) */
#define PV_KEYWORDS_IRID(X) X(irid) X(irid_wavelength) X(thickness) X(bump_map)

/* prism, polygon, text (prism.c) */
#define PV_KEYWORDS_OUTLINE(X) X(bezier_spline) X(conic_sweep) X(cubic_spline) X(internal) \
    X(linear_spline) X(linear_sweep) X(polygon) X(prism) X(quadratic_spline) X(text) X(ttf)

/* superellipsoid, sphere_sweep, bicubic_patch (curved.c) */
#define PV_KEYWORDS_CURVED(X) X(b_spline) X(bicubic_patch) X(flatness) X(sphere_sweep) \
    X(superellipsoid) X(tolerance) X(type) X(u_steps) X(v_steps)
/* height_field, lathe, sor (heightfield.c) */
#define PV_KEYWORDS_REVOLVED(X) X(height_field) X(lathe) X(smooth) X(sor) X(water_level)
/* user functions (function.c), isosurface (isosurface.c) */
#define PV_KEYWORDS_FUNCTION(X) X(all_intersections) X(contained_by) X(evaluate) X(function) \
    X(isosurface) X(max_gradient) X(max_trace) X(pattern)

#define PV_KEYWORDS_PATWARP(X) X(black_hole) X(dist_exp) X(major_radius) X(orientation) \
    X(pigment_pattern) X(spiral1) X(spiral2) X(tiling) X(toroidal)
#define PV_KEYWORDS_EXTENT(X) X(double_illuminate) X(max_extent) X(min_extent)
/* julia_fractal (julia.c); hf_gray_16, read and ignored in global_settings as POV-Ray 3.7 does */
#define PV_KEYWORDS_JULIA(X) X(cube) X(hf_gray_16) X(hypercomplex) X(julia_fractal) \
    X(max_iteration) X(precision) X(quaternion) X(reciprocal) X(slice)
/* vturbulence() */
#define PV_KEYWORDS_SCENES6(X) X(vturbulence)
/* the slope pattern (pattern.c) */
#define PV_KEYWORDS_SLOPE(X) X(altitude) X(slope)
/* spline { } (spline.c); linear_spline, quadratic_spline, cubic_spline are prism.c's */
#define PV_KEYWORDS_SPLINE(X) X(natural_spline) X(spline) PV_KEYWORDS_CHARSET(X)
/* global_settings { charset } (scene.c; sys is image.c's) */
#define PV_KEYWORDS_CHARSET(X) X(ascii) X(charset) X(utf8)
/* object.c, build.c: interior_texture; texture.c: tiles; uv.c: uv_mapping, mesh2's uv */
/* the density_file pattern (density.c) */
#define PV_KEYWORDS_DENSITY(X) X(density_file) X(df3)
/* image_pattern (image.c), light_group (lights.c, build.c) */
#define PV_KEYWORDS_IMGPAT(X) X(global_lights) X(image_pattern) X(light_group) X(use_alpha)
/* inside.c: the inside() float function */
#define PV_KEYWORDS_INSIDEFN(X) X(inside)
/* rainbow.c: rainbow */
#define PV_KEYWORDS_RAINBOW(X) X(arc_angle) X(falloff_angle) X(rainbow) X(width)
#define PV_KEYWORDS_INSIDE(X) X(interior_texture) X(tile2) X(tiles) X(uv_indices) X(uv_mapping) X(uv_vectors)
/* meshcam.c: the mesh camera */
#define PV_KEYWORDS_MESHCAM(X) X(mesh_camera)
/* meshtex.c: textures per mesh triangle */
#define PV_KEYWORDS_MESHTEX(X) X(texture_list) \
    X(mm_per_unit) /* global_settings (scene.c) */

#define PV_KEYWORDS(X) \
    X(abs) X(acos) X(acosh) X(adc_bailout) X(albedo) X(ambient) X(ambient_light) X(angle) \
    X(asin) X(asinh) X(assumed_gamma) X(atan) X(atan2) X(atanh) X(background) X(blue) \
    X(brilliance) X(camera) X(caustics) X(ceil) X(checker) X(clock) X(clock_delta) \
    X(clock_on) X(color) X(colour) X(concat) X(conserve_energy) X(cos) X(cosh) X(cylinder) \
    X(defined) X(degrees) X(diffuse) X(direction) X(dispersion) X(dispersion_samples) X(div) \
    X(emission) X(exp) X(exponent) X(face_indices) X(fade_color) X(fade_colour) \
    X(fade_distance) X(fade_power) X(falloff) X(false) X(filter) X(final_clock) \
    X(final_frame) X(finish) X(fisheye) X(floor) X(frame_number) X(fresnel) \
    X(global_settings) X(gray) X(green) X(hierarchy) X(hollow) X(image_height) \
    X(image_width) X(initial_clock) X(initial_frame) X(int) X(interior) X(inverse) X(ior) \
    X(light_source) X(ln) X(location) X(log) X(look_at) X(material) X(matrix) X(max) \
    X(max_trace_level) X(mesh) X(mesh2) X(metallic) X(min) X(mod) X(no) X(no_radiosity) \
    X(no_shadow) X(normal_indices) X(normal_vectors) X(object) X(off) X(omnimax) X(on) \
    X(orthographic) X(panoramic) X(perspective) X(phong) X(phong_size) X(pi) X(pigment) \
    X(plane) X(pow) X(quick_color) X(quick_colour) X(radians) X(red) X(reflection) \
    X(reflection_exponent) X(refraction) X(rgb) X(rgbf) X(rgbft) X(rgbt) X(right) X(rotate) \
    X(roughness) X(scale) X(select) X(shadowless) X(sin) X(sinh) X(sky) X(smooth_triangle) \
    X(specular) X(sphere) X(spherical) X(split_union) X(sqr) X(sqrt) X(srgb) X(srgbf) \
    X(srgbft) X(srgbt) X(t) X(tan) X(tanh) X(texture) X(transform) X(translate) X(transmit) \
    X(triangle) X(true) X(u) X(ultra_wide_angle) X(union) X(up) X(v) X(vaxis_rotate) \
    X(vcross) X(vdot) X(version) X(vertex_vectors) X(vlength) X(vnormalize) X(vrotate) X(x) \
    X(y) X(yes) X(z) \
    PV_KEYWORDS_LIGHTS(X) PV_KEYWORDS_PATTERN(X) PV_KEYWORDS_LANG(X) PV_KEYWORDS_BEYOND(X) \
    PV_KEYWORDS_SHAPES(X) PV_KEYWORDS_CSG(X) PV_KEYWORDS_SKY(X) PV_KEYWORDS_IMAGE(X) \
    PV_KEYWORDS_NORMAL(X) PV_KEYWORDS_MAPS(X) PV_KEYWORDS_POLY(X) PV_KEYWORDS_BLOB(X) \
    PV_KEYWORDS_OUTLINE(X) PV_KEYWORDS_LANG3(X) PV_KEYWORDS_CURVED(X) \
    PV_KEYWORDS_REVOLVED(X) PV_KEYWORDS_FUNCTION(X) PV_KEYWORDS_IRID(X) \
    PV_KEYWORDS_PATWARP(X) PV_KEYWORDS_EXTENT(X) PV_KEYWORDS_JULIA(X) \
    PV_KEYWORDS_SCENES6(X) PV_KEYWORDS_MATMAP(X) PV_KEYWORDS_SLOPE(X) \
    PV_KEYWORDS_SPLINE(X) PV_KEYWORDS_INSIDE(X) PV_KEYWORDS_DENSITY(X) PV_KEYWORDS_IMGPAT(X) \
    PV_KEYWORDS_INSIDEFN(X) PV_KEYWORDS_RAINBOW(X) PV_KEYWORDS_MESHCAM(X) PV_KEYWORDS_MESHTEX(X)

enum {
    K_NONE = 0,
#define PV_KW_ENUM(name) K_##name,
    PV_KEYWORDS(PV_KW_ENUM)
#undef PV_KW_ENUM
    K_COUNT,
    K_DIRWORD = K_COUNT + 1,       /* a directive name used outside a directive (+ index) */
    K_UNSUPPORTED = K_DIRWORD + 64 /* a POV-Ray word rt does not implement (+ index) */
};
#define PV_KWTAB 2048              /* the keyword hash table (a power of 2) */

/* The directives, in the order of pv_directive_names (lex.c). */
enum {
    D_break, D_case, D_debug, D_declare, D_default, D_else, D_elseif, D_end, D_error,
    D_fclose, D_fopen, D_for, D_if, D_ifdef, D_ifndef, D_include, D_local, D_macro, D_range,
    D_read, D_render, D_statistics, D_switch, D_undef, D_version, D_warning, D_while, D_write,
    D_COUNT
};

typedef struct pv_pos { const char *file; int line, col; } pv_pos;

typedef struct pv_tok {
    int type;                      /* a punctuation character or a TK_ code */
    int kw;                        /* TK_KW: keyword code; TK_DIR: D_ code */
    double num;
    const char *s;                 /* the text, in its file's buffer */
    size_t len;
    pv_pos pos;
    struct pv_sym *sym;            /* an array element A[i]..., resolved when it is read */
    struct pv_array *arr;          /* and its array */
} pv_tok;

typedef struct pv_src {
    char *buf;
    const char *p, *end, *line_start;
    int line;
    const char *name, *dir;        /* kept after the file is closed, for messages */
    int keep;                      /* a macro body lies in buf: keep it after the file ends */
    struct pv_macro *macro;        /* a macro's body being read (buf not owned) */
    int ok_decl;                   /* the caller's, restored at the body's end */
} pv_src;

typedef struct pv_val { int n; double v[5]; } pv_val;
typedef double pv_mat[3][4];       /* p' = m[.][0..2] . p + m[.][3] */
/* A transform and its inverse, each composed operation by operation as POV-Ray composes
   them: patterns are evaluated at inv's image of a point, which differs in the last bits
   from the image under m inverted once, and deep fractal zooms show those bits. */
typedef struct pv_xf { pv_mat m, inv; } pv_xf;

/* warp { ... } (warp.c), zeroed before it is filled: compared as bytes */
typedef enum {
    PV_WARP_TURBULENCE = 1, PV_WARP_REPEAT,
    PV_WARP_BLACK_HOLE, PV_WARP_CYLINDRICAL, PV_WARP_SPHERICAL, PV_WARP_TOROIDAL, PV_WARP_PLANAR  /* warp.c */
} pv_warp_kind;
typedef struct pv_warp_def {
    int kind;
    pov_turbulence turb;           /* turbulence */
    int axis;                      /* repeat: the axis of the one nonzero component, */
    double width;                  /*   its value, the block's width; planar: the offset */
    double offset[3];              /* repeat: the translation per block */
    int flip[3];                   /* repeat: mirrored in every other block along these axes */
    double center[3], radius, strength, falloff;   /* black_hole (defaults -, 1, 1, 2) */
    int inverse, bh_type, bh_repeat, bh_jitter;    /* black_hole: inverse, type, repeat, turbulence given */
    double bh_period[3], bh_jitter_v[3];           /* black_hole: repeat <v>, turbulence <v> */
    double orientation[3], dist_exp, major_radius; /* cylindrical, spherical, toroidal, planar:
                                                      default <0,0,1>, 0, 1 */
} pv_warp_def;
typedef struct pv_warp {
    pv_mat seg_inv;                /* the inverse of the transforms between the warp before it (or the
                                      start) and it, composed from the identity, as POV-Ray keeps them */
    pv_warp_def def;
} pv_warp;

typedef struct pv_pigment {
    int checker;
    double c[2][5];                /* rgbft; solid: c[0] */
    pv_mat m;                      /* pattern space to its owner's space */
    pv_mat inv;                    /* m's inverse, composed with it (pv_xf) */
    pv_mat tail_inv;               /* the inverse of the transforms after the last warp (all of them
                                      if there is none: inv), composed from the identity */
    pv_pos pos;
    int pattern;                   /* a pattern pigment (pigment.c): pat, map or c[] */
    pov_pattern pat;               /* pat.noise_generator 0: the scene's */
    const pov_color_map *map;      /* NULL: the colour list c[] (checker), or POV-Ray's default */
    int ncolours;                  /* colours given in the list (checker, hexagon, brick) */
    double c3[5];                  /* hexagon's third colour */
    void *image;                   /* image.c: an image_map, or NULL */
    const struct pv_pigmap *pmap;  /* pigment_map (pigment.c): the pigments blended by the pattern */
    int average;                   /* average: pmap's pigments, weighted, without a pattern */
    int nwarps;                    /* warp { ... } blocks (warp.c), in the order given */
    pv_warp warps[PV_WARPS_MAX];
    int uv;                        /* uv.c: uv_mapping (then the transforms of its owner not applied) */
    pv_pos uv_pos;
} pv_pigment;

/* A pattern's warps at render time (warp.c): a point in the frame of the last warp goes
   through warp k, then step[k] (the transforms given before warp k, undone), k = n-1 .. 0 */
typedef struct pv_warps {
    int n;
    pv_warp_def def[PV_WARPS_MAX];
    double step[PV_WARPS_MAX][3][4];
} pv_warps;

/* normal { ... } (normal.c): a pattern (in pig) perturbing the shading normal */
struct pv_normal_map;
typedef struct pv_normal {
    int on;                        /* a normal is given */
    pv_pigment pig;                /* its pattern, modifiers and transform (pig.m) */
    float amount, accuracy;        /* bump_size (default 0.5), accuracy (default 0.02) */
    int facets;                    /* the facets pattern (normals only), not pig's */
    double facets_size, facets_coords, facets_metric;
    const struct pv_slope_map *slope;   /* NULL: none */
    const struct pv_normal_map *map;    /* normal_map; NULL: none */
    pv_mat map_m, map_inv;         /* pig.m and pig.inv when the normal_map was read */
    const void *bump;              /* bump_map's image (image.c); NULL: none */
    int uv_tex;                    /* uv.c: uv-mapped with its texture: perturbed in the frame of */
    pv_mat uv_m;                   /* the transforms given to the texture since (to world: with texw) */
} pv_normal;

/* A pigment_map: pigments at positions (average: weights); every transform of their owner,
   before the map or after it, moves them too */
typedef struct pv_pigmap {
    int count;
    float pos[POV_COLOR_MAP_MAX];
    pv_pigment *pig;
} pv_pigmap;

typedef struct pv_finish {
    rt_finish f;
    int has_ior;                   /* old syntax: ior inside finish, moved to the interior */
    double ior;
    int has_caustics;              /* old syntax too, like ior */
    double caustics;
    int crand;                     /* crand above 0: left out, and said so where a material uses it */
    pv_pos crand_pos;
    double irid_turb;              /* irid { turbulence }: f.irid_film is set when built */
} pv_finish;

/* below: the layer beneath (layered textures: the last texture given is the top), shared
   with the identifier it came from until pv_texture_own_layers() copies it */
typedef struct pv_texture {
    pv_pigment pig;
    pv_finish fin;
    pv_pos pos;
    pv_normal nrm;
    struct pv_texture *below;
    pv_pigment pat;                /* a pattern texture: its pattern (pat.pattern), */
    const struct pv_texmap *tmap;  /* and the textures it blends (texture_map, average) */
} pv_texture;

/* A texture_map: textures at positions (average: weights, 1 where left out); every
   transform of their owner moves them too */
typedef struct pv_texmap {
    int count;
    float pos[POV_COLOR_MAP_MAX];
    pv_texture *tex;
} pv_texmap;
typedef struct pv_interior { rt_interior in; pv_pos pos; } pv_interior;
typedef struct pv_material { pv_texture *tex; pv_interior *in; } pv_material;

/* Triangle mesh data, in object space; single precision as in POV-Ray's meshes. */
typedef struct pv_mesh {
    float *pos, *nrm;              /* 3 per vertex; nrm NULL: flat */
    uint32_t *idx;                 /* 3 per triangle */
    size_t nv, nt;
    float *uv;                     /* uv.c: mesh2's uv_vectors, u v of each corner, 6 per triangle; NULL: none */
    const float *uv_quad;          /* uv.c: a bicubic_patch's uv_vectors (4 uv, 8 floats): uv then holds each corner's
                                      patch parameters, mapped through them at the hit; NULL: uv is the uv */
    double *uvd;                   /* meshcam.c: mesh {}'s and mesh2's uv as POV-Ray keeps them (double), 6 per
                                      triangle as uv; NULL: none */
    float *fnrm;                   /* meshcam.c: mesh {}'s face normals as POV-Ray keeps them (from the parsed
                                      corners, 3 per triangle; NaN: a degenerate face, which POV-Ray's parser drops); NULL: from pos */
    int32_t *ftex;                 /* meshtex.c: each triangle's textures, 3 (indices into its node's tlist) in
                                      POV-Ray's corner order; the 2nd -1: one texture, the 1st -1 too: the mesh's
                                      own; NULL: none */
    float *fcorner;                /* meshtex.c: the corners in that order, 9 per triangle; NULL: no triangle has 3 */
} pv_mesh;

enum { N_SPHERE, N_PLANE, N_TRIANGLE, N_SMOOTH, N_MESH, N_UNION, N_LIGHT,
       N_BOX, N_CYLINDER, N_CONE, N_DISC, N_TORUS, N_QUADRIC /* shapes.c */,
       N_CSG,                      /* csg.c: intersection, difference, merge (csg: its rt_csg_op) */
       N_POLY,                     /* poly.c: poly, cubic, quartic (g[0] the order, coef) */
       N_BLOB,                     /* blob.c: blob (g[0] the threshold, blob) */
       N_PRISM,                    /* prism.c: prism, polygon, text (g[0]: 0, 1, 2; prism) */
       N_SUPERELLIPSOID,           /* curved.c: superellipsoid (g[0], g[1]: e, n) */
       N_SWEEP,                    /* curved.c: sphere_sweep (g[0] spline, g[1] count; sweep) */
       N_LATHE,                    /* heightfield.c: lathe (its profile in prism) */
       N_SOR,                      /* heightfield.c: sor (sor) */
       N_HFIELD,                   /* heightfield.c: height_field (hfield; g[0] 1: smooth) */
       N_ISOSURFACE,               /* isosurface.c: isosurface (iso) */
       N_JULIA };                  /* julia.c: julia_fractal (julia) */
typedef struct pv_node {
    int kind;
    pv_pos pos;
    pv_mat m;                      /* object to parent space */
    pv_texture *tex;               /* NULL: inherited, or the default texture */
    pv_interior *in;
    unsigned flags;
    int inverse;                   /* 'inverse': inside and outside swapped */
    double g[18];                  /* sphere c r; plane n d; triangle p[3]; smooth p[3] n[3] */
    pv_mesh *mesh;
    struct pv_node **kids;
    size_t nkids;
    rt_light light;                /* its position is g[0..2] */
    size_t prims;                  /* primitives this subtree becomes */
    int depth;                     /* levels of unions below it */
    int csg;                       /* csg.c: N_CSG's op */
    struct pv_node *clip;          /* csg.c: clipped_by (an N_CSG intersection), or NULL */
    rt_real *coef;                 /* poly.c: N_POLY's coefficients (pv_keep), POV-Ray's order */
    struct rt_blob_component *blob; /* blob.c: N_BLOB's components (pv_keep) */
    struct rt_blob_node *blobtree; /* blob.c: the tree of their boxes (pv_keep) */
    int nblob;
    struct pv_node *bound;         /* bound.c: bounded_by's objects (an N_CSG), or NULL */
    struct rt_sweep *sweep;        /* curved.c: N_SWEEP's segments (filled when built) */
    double *sweep_pts;             /* curved.c: N_SWEEP's spheres, x y z r each (pv_keep) */
    struct rt_prism *prism;        /* prism.c: N_PRISM's outline (its object space); N_LATHE's profile */
    struct rt_sor *sor;            /* heightfield.c: N_SOR's points */
    struct rt_hfield *hfield;      /* heightfield.c: N_HFIELD's heights */
    struct pv_iso *iso;            /* isosurface.c: N_ISOSURFACE's function and container */
    struct pv_bicubic *bez;        /* curved.c: a bicubic_patch's N_MESH: the patch, tessellated when built */
    int uv_mapping;                /* uv.c: uv_mapping among the modifiers (before any texture) */
    int light_group;               /* object.c: a light_group's N_UNION (flags: global_lights; its group given when built) */
    pv_pos uv_pos;
    struct rt_julia *julia;        /* julia.c: N_JULIA's parameters */
    pv_texture *itex;              /* interior_texture: NULL, inherited like tex */
    struct pv_node *through;       /* lights.c: a light's projected_through object, or NULL */
    pv_texture *tlist;             /* meshtex.c: a mesh's triangle textures (mesh2's texture_list), moved
                                      with the object as its texture is; blob.c: its components' own */
    size_t ntlist;
    int32_t *btex;                 /* blob.c: each component's texture in tlist, -1: the blob's; NULL: none has one */
} pv_node;

typedef struct pv_camera {
    rt_camera_desc d;
    pv_mat m;
    pv_pos pos;
    pv_normal normal;              /* normal { } perturbing the rays (rt_camera.normal); on 0: none */
    struct pv_meshcam *mc;         /* meshcam.c: mesh_camera's rays and meshes; NULL: none */
} pv_camera;

enum { S_NUM = 1, S_STR, S_PIGMENT, S_FINISH, S_TEXTURE, S_INTERIOR, S_MATERIAL, S_TRANSFORM,
       S_OBJECT, S_MACRO,
       S_COLOR_MAP /* pigment.c */, S_ARRAY /* lang.c */, S_SKY /* sky.c */,
       S_NORMAL /* normal.c */,
       S_CAMERA /* scene.c */,
       S_FILE /* fileio.c: an open file */,
       S_FUNCTION /* function.c: a pv_fn */,
       S_SPLINE /* spline.c: a pv_spline */,
       S_DEFERRED };               /* a declaration rt could not read: an error where used (pv_deferred) */

/* Why a #declare or #local could not be read, kept until the identifier is used */
typedef struct pv_deferred {
    pv_pos pos;                    /* the declaration */
    char *what, *reason;           /* "'quadric'", "is not supported by rt" */
} pv_deferred;

/* The features beyond a Whitted tracer (pv_beyond) */
enum { PV_BEYOND_RADIOSITY, PV_BEYOND_PHOTONS, PV_BEYOND_MEDIA, PV_BEYOND_SUBSURFACE,
       PV_BEYOND_FOCAL_BLUR, PV_BEYOND_CRAND, PV_BEYOND_COUNT };
typedef struct pv_sym {
    struct pv_sym *next;           /* in its hash bucket */
    struct pv_sym *scope_next;     /* in its scope */
    char *name;
    size_t len;
    unsigned hash;
    int scope, type;               /* type 0: an array element not yet set */
    pv_val num;
    void *ptr;
    struct pv_sym *ref;            /* a macro parameter passed by reference: the caller's */
} pv_sym;

/* An array's elements are value holders like identifiers, so that an element can be a
   macro argument by reference. */
typedef struct pv_array {
    int ndim, dim[5];
    size_t n;
    pv_sym *e;
} pv_array;

/* A macro: its body is read again, token by token, at every call. */
typedef struct pv_macro {
    const char *file, *dir;
    const char *start, *end, *line_start;   /* the body, in its file's (kept) buffer */
    int line;
    int nparams;
    char **params;
    size_t *plen;
} pv_macro;

#define PV_NSYM 4096

/* An open #if, #while, #for or #switch. Loops read their text again from where it starts. */
enum { B_IF, B_WHILE, B_FOR, B_SWITCH };
typedef struct pv_cond {
    pv_pos pos;
    int nsrc, kind;
    const char *p, *line_start;   /* loops: the condition (#while) or the body (#for) */
    int line;
    char *var;                    /* #for: the variable, its end and step */
    size_t varlen;
    double end, step;
} pv_cond;

typedef struct pv_parser {
    jmp_buf jb;
    jmp_buf *jbp;                  /* where pv_fail goes: jb, or a declaration being tried */
    int unsup;                     /* the last error came from pv_unsupported */
    char unsup_what[320], unsup_reason[1024];
    unsigned beyond_warned;        /* 1 << PV_BEYOND_*: warned about once */
    char *err;
    size_t errsize;
    pov_options opt;
    pv_block blocks;               /* list sentinel */
    pv_src *src[PV_MAX_SRC];
    int nsrc, includes, ninc, nmacro;
    const char *main_dir;
    pv_tok tok, raw;
    int ungot, raw_pending, skipping;
    int kwtab[PV_KWTAB];
    pv_sym *syms[PV_NSYM];
    pv_sym *scopes[PV_MAX_SRC];
    int no_expand;                 /* reading a name: a macro's name is not a call */
    unsigned long iterations;
    uint32_t *rs;                  /* rand() streams, one per seed() call */
    size_t nrs, crs;
    pv_cond cond[PV_MAX_COND];
    int ncond;
    int ok_decl, depth;
    double version;
    int version_set;
    int has_gamma;
    double gamma;
    rt_settings g;
    pv_camera cam;
    pv_node **objs;
    size_t nobjs, cobjs;
    pv_texture deftex;
    size_t prims;
    rt_scene *scene;
    size_t warnings, rejected;
    rt_fog *fogs;                  /* lights.c */
    size_t nfogs, cfogs;
    struct pv_rainbow *rainbows;   /* rainbow.c */
    size_t nrainbows, crainbows;
    int noise_generator;           /* global_settings noise_generator; 0: by version */
    int number_of_waves;           /* global_settings number_of_waves; 0: 10 */
    struct pv_patterns *patterns;  /* pigment.c: the pattern pigments built */
    struct pv_normals *normals;    /* normal.c: the normal programs built */
    void *kept;                    /* pv_keep's blocks: the scene's, freed with it */
    void *sky;                     /* sky.c: the scene's sky_sphere, or NULL */
    void *files;                   /* fileio.c: the files #fopen opened */
    struct pv_traced *traced;      /* build.c: the objects trace() built, each a scene */
    double irid_wavelength[3];     /* irid.c: global_settings irid_wavelength; irid_wl_set 0: default */
    int irid_wl_set;
    struct pv_irid_film *irid_films; /* irid.c: the film programs built, one per turbulence */
    int charset_sys;               /* scene.c: global_settings { charset sys }: string literals fail */
    int uv_here;                   /* uv.c: the object whose materials are built has uv */
    unsigned light_groups;         /* build.c: the light groups built so far */
    struct pv_uvtab *uvtab;        /* uv.c: the uv of the meshes emitted */
    struct pv_insides *insides;    /* inside.c: the objects inside() built (pv_keep) */
} pv_parser;

/* ---- the functions the files share, by file ---- */
#if defined(__GNUC__) || defined(__clang__)
#define PV_NORETURN __attribute__((noreturn))
#define PV_PRINTF(f, a) __attribute__((format(printf, f, a)))
#else
#define PV_NORETURN
#define PV_PRINTF(f, a)
#endif

/* pov.c: errors, warnings and memory (every pv_alloc block is freed when the load ends) */
void pv_fail(pv_parser *P, const pv_pos *pos, const char *fmt, ...) PV_NORETURN PV_PRINTF(3, 4);
/* An error "WHAT REASON" that a #declare defers to the identifier's use ("uses WHAT, which REASON") */
void pv_unsupported(pv_parser *P, const pv_pos *pos, const char *what, const char *reason) PV_NORETURN;
void pv_unsupported_kw(pv_parser *P, const pv_pos *pos, int kw) PV_NORETURN;
/* The use of an S_MACRO or S_DEFERRED identifier */
void pv_unusable(pv_parser *P, const pv_pos *pos, const pv_sym *e) PV_NORETURN;
/* A feature beyond a Whitted tracer: an error, or with opt.approximate a warning (once per
   feature) and a return, the caller then skipping the feature */
void pv_beyond(pv_parser *P, const pv_pos *pos, int feature);
void pv_warn(pv_parser *P, const pv_pos *pos, const char *fmt, ...) PV_PRINTF(3, 4);
void *pv_alloc(pv_parser *P, size_t n);
void *pv_zalloc(pv_parser *P, size_t n);
void pv_free(pv_parser *P, void *p);
void *pv_realloc(pv_parser *P, void *p, size_t n);
void pv_grow(pv_parser *P, void **arr, size_t *cap, size_t n, size_t elem);
char *pv_strndup(pv_parser *P, const char *s, size_t n);

/* lex.c: keywords, symbols, tokens, files and #include */
extern const char *const pv_directive_names[D_COUNT];
unsigned pv_hash(const char *s, size_t n);
const char *pv_kw_name(int code);
void pv_kw_init(pv_parser *P);
pv_sym *pv_sym_find(pv_parser *P, const char *s, size_t n);
pv_sym *pv_sym_binding(pv_parser *P, const char *s, size_t n);
pv_sym *pv_tok_sym(pv_parser *P, const pv_tok *t);
pv_sym *pv_sym_define(pv_parser *P, const char *s, size_t n, int scope);
void pv_sym_unlink(pv_parser *P, pv_sym *e);
void pv_lex(pv_parser *P, pv_tok *t);
void pv_expected(pv_parser *P, const char *what) PV_NORETURN;
char *pv_read_file(pv_parser *P, const pv_pos *pos, const char *path, size_t *len, int *missing);
void pv_push_source(pv_parser *P, const char *name, char *buf, size_t len);
void pv_include(pv_parser *P, const pv_pos *pos, const char *name);
void pv_next(pv_parser *P);
void pv_unget(pv_parser *P);
int pv_is(pv_parser *P, int type);
int pv_is_kw(pv_parser *P, int kw);
void pv_expect(pv_parser *P, int type);
void pv_comma(pv_parser *P);
void pv_enter(pv_parser *P);
void pv_leave(pv_parser *P);
void pv_optional_semicolon(pv_parser *P);

/* expr.c: expressions and built-in functions, strings, transforms, colours */
int pv_ftrue(double x);
int pv_starts_expr(pv_parser *P, const pv_tok *t);
double pv_float(pv_parser *P);
void pv_vector(pv_parser *P, double v[3]);
double pv_len3(const double v[3]);
void pv_relfactor(pv_parser *P, pv_val *r);
void pv_express(pv_parser *P, pv_val *r);
int pv_name_defined(pv_parser *P);
int pv_starts_string(pv_parser *P, const pv_tok *t);
int pv_is_compare(int op);
void pv_string_compare(pv_parser *P, char *a, pv_val *r);
char *pv_string(pv_parser *P);
void pv_identity(pv_mat m);
void pv_compose(pv_mat r, pv_mat a, pv_mat b);
void pv_xform_point(pv_mat m, const double p[3], double o[3]);
void pv_xform_dir(pv_mat m, const double p[3], double o[3]);
void pv_xform_normal(pv_mat inv, const double n[3], double o[3]);
int pv_invert(pv_mat r, pv_mat m);
int pv_is_transform_kw(int kw);
void pv_transform_op(pv_parser *P, int kw, pv_mat m);
void pv_transform_pair(pv_parser *P, int kw, pv_mat m, pv_mat inv);   /* m and its inverse */
void pv_compose_pair(pv_mat m, pv_mat inv, pv_mat t, pv_mat tinv);    /* t after (m, inv) */
int pv_xf_of(const pv_xf *texw, const pv_pigment *pg, pv_xf *out);    /* texw after pg's (m, inv); 0: singular */
int pv_xf_invert(pv_xf *out, pv_mat m);                               /* (m, m inverted once); 0: singular */
void pv_rotation(pv_mat m, const double deg[3]);   /* rotate <deg>, as POV-Ray composes it */
int pv_is_colour_kw(int kw);
int pv_starts_colour(pv_parser *P, const pv_tok *t);
void pv_colour(pv_parser *P, double c[5], int ft);
rt_color pv_rgb(const double c[5]);

/* texture.c: pigments, finishes, textures, interiors, materials */
void pv_pigment_default(pv_pigment *pg);
void pv_pigment_transform(pv_pigment *pg, pv_mat t, pv_mat tinv);
void pv_parse_pigment(pv_parser *P, pv_pigment *pg);
void pv_finish_default(pv_finish *F);
void pv_parse_finish(pv_parser *P, pv_finish *F);
pv_texture *pv_texture_new(pv_parser *P);
void pv_parse_texture(pv_parser *P, pv_texture *T);
void pv_texture_own_layers(pv_parser *P, pv_texture *T);
void pv_texture_transform(pv_parser *P, pv_texture *T, pv_mat t, pv_mat tinv);
pv_texture *pv_texture_layer(pv_parser *P, pv_texture *below);
pv_interior *pv_interior_new(pv_parser *P);
void pv_parse_interior(pv_parser *P, pv_interior *I);
void pv_parse_material(pv_parser *P, pv_material *M);

/* pigment.c: pattern pigments, colour maps */
int pv_is_pattern_kw(int kw);
void pv_pattern_args(pv_parser *P, pov_pattern *pat);  /* gradient's vector, the fractals' numbers */
int pv_pattern_kind_of(int kw);    /* a pattern keyword's pov_pattern_kind; -1 if none */
/* normal.c */
void pv_normal_default(pv_normal *N);
void pv_normal_transform(pv_normal *N, pv_mat t, pv_mat tinv);
void pv_parse_normal(pv_parser *P, pv_normal *N);     /* P->tok is 'normal' */
/* rt.h's normal program for N in pattern space texw * N's transform; 0 if N is none */
int pv_normal_program(pv_parser *P, const pv_normal *N, const pv_xf *texw, rt_normal *out);
int pv_pigment_item(pv_parser *P, pv_pigment *pg);
void pv_parse_color_map(pv_parser *P, pov_color_map *map);
int pv_global_pattern_setting(pv_parser *P);
int pv_pigment_program(pv_parser *P, const pv_pigment *pg, const pv_xf *texw, rt_pigment *out);
/* warp.c: warp { ... } after the transforms given so far (P->tok is 'warp'); the warps of *pg
   (in texw's space, NULL: the world) into *out, with first, the world to the last warp's frame
   (to pattern space if there are none); a point in that frame through them */
void pv_parse_warp(pv_parser *P, pv_pigment *pg, const pv_pos *pos);
void pv_warps_build(const pv_pigment *pg, const pv_xf *texw, double first[3][4], pv_warps *out);
pov_vec3 pv_warps_apply(const pv_warps *w, const pov_pattern_tables *t, pov_vec3 u);
void pv_rt_pigment(pv_parser *P, const pv_pigment *pg, const pv_xf *texw, rt_pigment *out);
/* pigment_pattern's pigment (pat->fn, as read) built as rt.h's, its value function set */
void pv_pattern_resolve(pv_parser *P, pov_pattern *pat);
void pv_texture_map_material(pv_parser *P, const pv_texture *T, const pv_xf *texw, const int *ids, rt_material *m);
void pv_pigment_body(pv_parser *P, pv_pigment *pg, int closer);
void pv_patterns_keep(pv_parser *P, pov_scene *out);
/* The noise tables the scene's patterns share (kept with the scene). */
const pov_pattern_tables *pv_pattern_tables(pv_parser *P);
/* global_settings noise_generator, or POV-Ray's default for the scene's version. */
int pv_scene_noise_generator(pv_parser *P);
void pv_patterns_release(void *kept);

/* object.c: objects, meshes, lights */
pv_node *pv_object(pv_parser *P);
pv_node *pv_braced_object(pv_parser *P, pv_pos *at, int copy);
pv_node *pv_node_new(pv_parser *P, int kind, const pv_pos *pos);
pv_node *pv_node_copy(pv_parser *P, const pv_node *src);
void pv_object_mods(pv_parser *P, pv_node *n, const char *what);
/* uv.c: uv_mapping among an object's modifiers: the textures given after it uv-mapped */
void pv_uv_object_mapping(pv_parser *P, pv_node *n);

/* lights.c: light_source, fog */
pv_node *pv_parse_light(pv_parser *P, const pv_pos *pos);
void pv_light_world(pv_parser *P, pv_node *n, pv_mat m, rt_light *out);
void pv_parse_fog(pv_parser *P);
/* sky.c: sky_sphere { } (a value, for #declare), the scene's (the last one), and the scene's
   as rt_settings.sky once the scene is read */
void *pv_parse_sky_sphere(pv_parser *P);
void pv_sky_sphere(pv_parser *P);
void pv_sky_build(pv_parser *P);
/* image.c: image_map { } into pg (P->tok is image_map); the image pigment's rt.h program */
void pv_parse_image_map(pv_parser *P, pv_pigment *pg);
/* image.c: the file of an image_map or height_field (png "file" or "file.png", gamma, premultiplied) */
enum { PV_IMAGE_PNG, PV_IMAGE_JPEG,       /* the image file formats read (image.c) */
       PV_IMAGE_GIF, PV_IMAGE_POT,         /* GIF, and POT (GIF twice as wide: 16-bit heights) */
       PV_IMAGE_TGA };
char *pv_image_file(pv_parser *P, const char *noun, const char *block, pv_pos *fpos, double *gamma, int *format);
/* image.c: a file's bytes (pv_alloc'd), found as #include finds files; noun names it in errors */
char *pv_find_file(pv_parser *P, const pv_pos *pos, const char *name, const char *noun, size_t *len);
/* density.c: density_file's df3 "file" [interpolate N] (P->tok is density_file), and a later
   interpolate modifier (pos the keyword's place) */
void pv_density_args(pv_parser *P, pov_pattern *pat);
void pv_density_interpolate(pv_parser *P, pov_pattern *pat, const pv_pos *pos);
/* image.c: image_pattern's { file ... } (P->tok is image_pattern): pat's value function */
void pv_image_pattern_args(pv_parser *P, pov_pattern *pat);
int pv_image_program_of(pv_parser *P, const pv_pigment *pg, const pv_xf *texw, rt_pigment *out);
/* material_map { ... } in a texture (T->pat.image and T->tmap); P->tok is material_map */
void pv_parse_material_map(pv_parser *P, pv_texture *T);
void pv_material_map_material(pv_parser *P, const pv_texture *T, const pv_xf *texw, const int *ids, rt_material *m);
void pv_build_fogs(pv_parser *P, rt_scene *s);
void pv_parse_rainbow(pv_parser *P);            /* rainbow.c; P->tok is rainbow */
void pv_build_rainbows(pv_parser *P, rt_scene *s);
int pv_object_mod(pv_parser *P, pv_node *n);
void pv_prims_add(pv_parser *P, const pv_pos *pos, size_t *acc, size_t n);
int pv_starts_item(int kw);
void pv_object_mods(pv_parser *P, pv_node *n, const char *what);
/* uv.c: uv_mapping among an object's modifiers: the textures given after it uv-mapped */
void pv_uv_object_mapping(pv_parser *P, pv_node *n);

/* scene.c: camera, global settings, background, the top level */
void *pv_parse_camera(pv_parser *P);   /* a pv_camera; P->tok is camera */
/* meshcam.c: mesh_camera { } into C->mc (P->tok is mesh_camera); its raygen program on out */
typedef struct pv_meshcam pv_meshcam;
void pv_meshcam_parse(pv_parser *P, pv_camera *C);
void pv_meshcam_build(pv_parser *P, const pv_meshcam *mc, const rt_camera *cam, pov_scene *out);
void pv_meshcam_face_normal(double p[3][3], float n[3]);
double pv_effective_version(const pv_parser *P);
void pv_frame(pv_parser *P);

/* directives.c */
void pv_directive(pv_parser *P);
int pv_rvalue(pv_parser *P, pv_sym *out);
int pv_skip(pv_parser *P, int to_end, const pv_pos *start, const char *what);

/* fileio.c: #fopen, #fclose, #read, #write (0: d is another directive); the files still
   open to write, written at the end of the scene */
int pv_file_directive(pv_parser *P, const pv_tok *d);
void pv_files_close(pv_parser *P);

/* lang.c: macros and arrays */
void pv_macro_define(pv_parser *P, const pv_pos *at);
int pv_ident_hook(pv_parser *P);
void pv_array_new(pv_parser *P, pv_sym *out);
pv_array *pv_array_arg(pv_parser *P);
void pv_value_copy(pv_parser *P, pv_sym *to, const pv_sym *from);
void pv_elem_check(pv_parser *P, const pv_pos *pos, const pv_array *A, const pv_sym *v);
void pv_default(pv_parser *P);
/* Skips tokens: depth 1 after a '{' up to its '}'; depth 0 a #declare's value (see there) */
void pv_skip_value(pv_parser *P, const pv_pos *start, int depth);
/* name { ... } skipped, P->tok being name */
void pv_skip_block(pv_parser *P);

/* shapes.c: the shapes of rt_shapes.h (box, cylinder, cone, disc, torus, quadric, and
   spheres and planes as shapes) */
struct rt_shape;
void *pv_keep(pv_parser *P, size_t n);            /* zeroed; lives as long as the scene */
void pv_keep_scene(pv_parser *P, rt_scene *s);    /* s destroyed with the scene */
/* build.c: a light's projected_through object under m, as a committed scene of its own */
const rt_scene *pv_projector(pv_parser *P, pv_node *n, pv_mat m);
void pv_keep_free(void *chain);
pv_node *pv_shape_parse(pv_parser *P);             /* at the shape's keyword */
int pv_is_shape(const pv_node *n);                 /* a kind pv_shape_of takes */
/* The node's shape under m (its object space to world), kept for the scene's lifetime; one
   of type RT_SHAPE_NONE (no hits, never inside) where POV-Ray's shape is empty. A plane is
   a half-space (a linear quadric). The node's inverse flag is left to the caller. */
struct rt_shape *pv_shape_of(pv_parser *P, const pv_node *n, pv_mat m);
/* The node as a user primitive of the scene (inverse honoured). */
void pv_shape_emit(pv_parser *P, rt_scene *scene, const pv_node *n, pv_mat m, int mat, unsigned flags);

/* poly.c: poly, cubic and quartic (N_POLY), built by shapes.c */
pv_node *pv_poly_parse(pv_parser *P);              /* at the shape's keyword */
/* blob.c: blob (N_BLOB), built by shapes.c */
pv_node *pv_blob_parse(pv_parser *P);              /* at the keyword */

/* bound.c: bounded_by as POV-Ray applies it (only rays that meet the bound test the object),
   around a primitive's programs d, for node n under m (its object space to world) */
void pv_bound_wrap(pv_parser *P, const pv_node *n, pv_mat m, rt_user_desc *d);

/* prism.c: prism, polygon and text, at the keyword; N_PRISM nodes (shapes.c builds them) */
pv_node *pv_parse_outline(pv_parser *P);

/* curved.c: superellipsoid, sphere_sweep (shapes.c builds them), bicubic_patch (a mesh), at the keyword */
pv_node *pv_superellipsoid_parse(pv_parser *P);
pv_node *pv_sweep_parse(pv_parser *P);
pv_node *pv_bicubic_parse(pv_parser *P);
/* curved.c: the bicubic_patch's triangles with its control points in world space (m: its
   object to world), as POV-Ray measures the flatness there; freed by pv_mesh_free */
pv_mesh *pv_bicubic_mesh(pv_parser *P, const struct pv_bicubic *bez, pv_mat m, const pv_pos *pos);
void pv_mesh_free(pv_parser *P, pv_mesh *M);
/* heightfield.c: height_field, lathe and sor, at the keyword (shapes.c builds them) */
pv_node *pv_parse_revolved(pv_parser *P);
/* image.c: bump_map { } at P->tok 'bump_map' (the image, kept; bump_size sets *amount), and
   the normal n (unit, image space) it perturbs at the point q of that space */
const void *pv_parse_bump_map(pv_parser *P, float *amount);
void pv_bump_map_normal(const void *image, const double q[3], double amount, double n[3]);
/* irid.c: irid { amount thickness turbulence } at P->tok 'irid'; global_settings
   irid_wavelength at P->tok; the built finish's iridescence (wavelengths, film program) */
void pv_parse_irid(pv_parser *P, pv_finish *F);
void pv_parse_irid_wavelength(pv_parser *P);
void pv_irid_build(pv_parser *P, const pv_finish *F, rt_finish *f);
/* julia.c: julia_fractal, at the keyword (shapes.c builds it) */
pv_node *pv_julia_parse(pv_parser *P);
/* image.c: height_field's heights from a PNG or JPEG file (format PV_IMAGE_) (gamma: 0 the file's, -1 sRGB; pv_keep; row 0 the image's bottom) */
float *pv_image_heights(pv_parser *P, const pv_pos *pos, const char *name, int format, double gamma, int *w, int *h);

/* spline.c: spline { } (P->tok is 'spline'; kept as long as the scene), a call S(t[, type])
   (P->tok is S's identifier), and the value at t (type 0: the spline's own) */
enum { PV_SPLINE_LINEAR = 1, PV_SPLINE_QUADRATIC, PV_SPLINE_CUBIC, PV_SPLINE_NATURAL };
typedef struct pv_spline {
    int type, terms, n;            /* terms: the components of its values (2 to 5) */
    double *t, (*v)[5];            /* the entries, sorted by t */
    double (*m)[5];                /* the natural spline's curvatures at the entries */
} pv_spline;
const pv_spline *pv_spline_parse(pv_parser *P);
void pv_spline_call(pv_parser *P, const pv_spline *s, pv_val *r);
void pv_spline_eval(const pv_spline *s, int type, double t, double out[5]);

/* build.c: the object tree to an rt_scene */
typedef struct pv_emitter pv_emitter;
void pv_build(pv_parser *P, pov_scene *out);
int pv_material_id(pv_emitter *E, const pv_texture *tex, const pv_xf *texw, const pv_interior *in);
const pv_xf *pv_texture_space(pv_parser *P, pv_mat w, pv_xf *keep, const pv_pos *pos);
/* uv.c: out (built from pg without its owner's transforms) made uv-mapped; an error where
   the object has no uv (P->uv_here 0). The uv of mesh M, rt's object `object`. */
/* uv.c: N evaluated at the hit's uv; frame: the uv-mapped texture's transforms to world, NULL: none */
void pv_uv_normal(pv_parser *P, const pv_normal *N, pv_mat frame, rt_normal *out);
void pv_uv_pigment(pv_parser *P, const pv_pigment *pg, rt_pigment *out);
void pv_uv_mesh(pv_parser *P, int object, const pv_mesh *M);
/* uv.c: every pigment of T (its layers) uv-mapped, at the uv_mapping at (an object's, or a texture's) */
void pv_uv_texture(pv_parser *P, pv_texture *T, const pv_pos *at);
/* the interior_texture handed down: n's from here on (w: n's parent space), until pop */
typedef struct pv_emit_saved { const pv_texture *itex; const pv_xf *itexw; pv_xf itexkeep; } pv_emit_saved;
void pv_emit_inside_push(pv_emitter *E, const pv_node *n, pv_mat w, pv_emit_saved *s);
void pv_emit_inside_pop(pv_emitter *E, const pv_emit_saved *s);
rt_scene *pv_emitter_scene(pv_emitter *E);
/* trace(): the first hit of the ray o + t d (1e-4 < t < 1e7 along the unit d) with the object, as the scene would
   hold it; 1 and the point and the unit normal, else 0. Each object is built once. */
int pv_trace_object(pv_parser *P, pv_node *n, const double o[3], const double d[3], double p[3], double nrm[3]);
/* the scenes trace() built, freed (at the end of the load, or on an error) */
void pv_traced_free(pv_parser *P);
pv_parser *pv_emitter_parser(pv_emitter *E);

/* csg.c: intersection, difference, merge, clipped_by, bounded_by, box; CSG to rt_csg.h */
pv_node *pv_parse_csg(pv_parser *P, const pv_pos *pos, int kw);
/* extent.c: min_extent() and max_extent(), at the keyword */
void pv_extent_call(pv_parser *P, pv_val *r);
/* expr.c: '(' and an object identifier (trace's and inside's first argument), *at its place */
pv_node *pv_object_argument(pv_parser *P, pv_pos *at);
/* inside.c: inside(OBJECT, POINT); P->tok is the keyword */
void pv_inside_call(pv_parser *P, pv_val *r);
void pv_object_pattern_args(pv_parser *P, pov_pattern *pat);   /* inside.c: object { OBJECT, up to its list */
const char *pv_node_shape_name(const pv_node *n);   /* shapes.c: "box", "text", ... */
void pv_parse_clip(pv_parser *P, pv_node *n, int kw);
void pv_emit_csg(pv_emitter *E, pv_node *n, pv_mat w, const pv_texture *tex, const pv_xf *texw,
                 const pv_interior *in, unsigned flags);
/* build.c: a blend material (m's map set) added with the interior and the interior_texture handed down */
int pv_map_material_id(pv_emitter *E, rt_material *m, const pv_interior *in, const pv_pos *pos);

/* meshtex.c: mesh2's texture_list (P->tok is the keyword); a face's texture indices after its
   vertex indices (none: -1s); mesh {}'s triangle texture, after its corners; the faces' textures
   put in n->mesh (tix: 3 per triangle as read, corners: 9 per triangle, as read); the material of
   a mesh with them (w its parent space, m its own to world, mat its own texture's material) */
void pv_meshtex_list(pv_parser *P, pv_node *n);
/* object.c: a copy of src with the modifiers that follow, up to and including the '}'
   (object { ID ... }, light_source { ID ... }) */
pv_node *pv_object_copy_mods(pv_parser *P, const pv_node *src);
void pv_meshtex_indices(pv_parser *P, const pv_node *n, int32_t t[3]);
void pv_meshtex_triangle(pv_parser *P, pv_node *n, size_t *cap, int32_t t[3]);
void pv_meshtex_faces(pv_parser *P, pv_node *n, const int32_t *tix, const double *corners);
int pv_meshtex_material(pv_emitter *E, const pv_node *n, pv_mat w, pv_mat m, int mat, const pv_interior *in);
int pv_blend_material(pv_emitter *E, const pv_node *n, pv_mat w, const pv_interior *in, int *ids,
                      rt_material_map_program program, void *user);
/* blob.c: the material of a blob whose components have textures of their own (mat: the blob's) */
int pv_blobtex_material(pv_emitter *E, const pv_node *n, pv_mat w, pv_mat m, int mat, const pv_interior *in);

#endif
