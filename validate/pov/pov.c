/* pov.c - reads POV-Ray 3.7 scene files into rt.h scenes; see pov.h.

   The reader is a hand-written lexer over memory buffers, a recursive-descent parser that
   builds a small tree of objects (so that #declare'd objects can be instanced with their own
   transforms and textures), and a last pass that flattens the tree into an rt_scene.
   Errors unwind with longjmp to pov_load; every allocation is on one list that is freed in
   one go, so an error anywhere leaks nothing. The code is C99 and also valid C++. */
#if !defined(_POSIX_C_SOURCE) && !defined(_WIN32)
#define _POSIX_C_SOURCE 200809L   /* stat(): #include must refuse devices and FIFOs */
#endif
#include "pov.h"

#include <float.h>
#include <math.h>
#include <setjmp.h>
#include <stdarg.h>
#include <stdint.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#ifndef _WIN32
#include <sys/stat.h>
#endif

#define PV_MAX_INCLUDE 32          /* nested #include files */
#define PV_MAX_INCLUDES 4096       /* #include directives in all */
#define PV_MAX_DEPTH 200           /* nested blocks, parentheses and vectors */
#define PV_MAX_COND 256            /* nested #if */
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
    X(y) X(yes) X(z)

enum {
    K_NONE = 0,
#define PV_KW_ENUM(name) K_##name,
    PV_KEYWORDS(PV_KW_ENUM)
#undef PV_KW_ENUM
    K_COUNT,
    K_DIRWORD,                     /* a directive name used outside a directive */
    K_UNSUPPORTED                  /* a POV-Ray word rt does not implement (+ index) */
};

static const char *const pv_keyword_names[] = {
    "",
#define PV_KW_NAME(name) #name,
    PV_KEYWORDS(PV_KW_NAME)
#undef PV_KW_NAME
};

static const char *const pv_unsupported_words[] = {
    "aa_level", "aa_threshold", "absorption", "accuracy", "adaptive", "agate", "agate_turb",
    "all", "all_intersections", "alpha", "altitude", "always_sample", "anisotropy", "aoi",
    "aperture", "append", "arc_angle", "area_illumination", "area_light", "array", "asc",
    "ascii", "autostop", "average", "b_spline", "bezier_spline", "bicubic_patch",
    "bitwise_and", "bitwise_or", "bitwise_xor", "black_hole", "blob", "blur_samples", "bmp",
    "bokeh", "bounded_by", "box", "boxed", "bozo", "brick", "brick_size", "brightness",
    "bump_map", "bump_size", "bumps", "cells", "charset", "chr", "circular", "clipped_by",
    "collect", "color_map", "colour_map", "component", "composite", "cone", "confidence",
    "conic_sweep", "contained_by", "control0", "control1", "coords", "count", "crackle",
    "crand", "cube", "cubic", "cubic_spline", "cubic_wave", "cutaway_textures", "cylindrical",
    "datetime", "density", "density_file", "density_map", "dents", "deprecated", "df3",
    "difference", "dimension_size", "dimensions", "disc", "dist_exp", "distance",
    "distance_maximum", "double_illuminate", "dtag", "eccentricity", "error_bound",
    "evaluate", "expand_thresholds", "exr", "exterior", "extinction", "facets",
    "falloff_angle", "file_exists", "flatness", "flip", "focal_point", "fog", "fog_alt",
    "fog_offset", "fog_type", "form", "frequency", "function", "gamma", "gather", "gif",
    "global", "global_lights", "gradient", "granite", "gray_threshold", "hdr", "height_field",
    "hexagon", "hf_gray_16", "hypercomplex", "iff", "image_map", "image_pattern",
    "importance", "inside", "inside_vector", "interior_texture", "internal", "interpolate",
    "intersection", "intervals", "irid", "irid_wavelength", "isosurface", "jitter", "jpeg",
    "julia", "julia_fractal", "lambda", "lathe", "leopard", "light_group", "linear_spline",
    "linear_sweep", "load_file", "looks_like", "low_error_factor", "magnet", "major_radius",
    "mandel", "map_type", "marble", "material_map", "max_extent", "max_gradient",
    "max_intersections", "max_iteration", "max_sample", "max_trace", "maximum_reuse", "media",
    "media_attenuation", "media_interaction", "merge", "mesh_camera", "method", "metric",
    "min_extent", "minimum_reuse", "mm_per_unit", "mortar", "natural_spline", "nearest_count",
    "no_bump_scale", "no_image", "no_reflection", "noise_generator", "normal", "normal_map",
    "now", "number_of_sides", "number_of_tiles", "number_of_waves", "octaves", "offset",
    "omega", "once", "onion", "open", "orient", "orientation", "ovus", "parallel",
    "parametric", "pass_through", "pattern", "pavement", "pgm", "phase", "photons",
    "pigment_map", "pigment_pattern", "planar", "png", "point_at", "poly", "poly_wave",
    "polygon", "polynomial", "pot", "ppm", "precision", "precompute", "premultiplied",
    "pretrace_end", "pretrace_start", "prism", "prod", "projected_through", "pwr",
    "quadratic_spline", "quadric", "quartic", "quaternion", "quilted", "radial", "radiosity",
    "radius", "rainbow", "ramp_wave", "rand", "ratio", "reciprocal", "recursion_limit",
    "repeat", "ripples", "samples", "save_file", "sblue", "scallop_wave", "scattering",
    "seed", "sgreen", "sine_wave", "sint16be", "sint16le", "sint32be", "sint32le", "sint8",
    "size", "sky_sphere", "slice", "slope", "slope_map", "smooth", "solid", "sor", "spacing",
    "sphere_sweep", "spiral1", "spiral2", "spline", "spotlight", "spotted", "square", "sred",
    "steps", "str", "strcmp", "strength", "strlen", "strlwr", "strupr", "sturm", "substr",
    "subsurface", "sum", "superellipsoid", "sys", "target", "text", "texture_list",
    "texture_map", "tga", "thickness", "threshold", "tiff", "tightness", "tile2", "tiles",
    "tiling", "tolerance", "toroidal", "torus", "trace", "translucency", "triangle_wave",
    "triangular", "ttf", "turb_depth", "turbulence", "type", "u_steps", "uint16be",
    "uint16le", "uint8", "use_alpha", "use_color", "use_colour", "use_index", "utf8",
    "uv_indices", "uv_mapping", "uv_vectors", "v_steps", "val", "variance", "vstr",
    "vturbulence", "warp", "water_level", "waves", "width", "wood", "wrinkles", "xyz",
};
/* directive names, reserved outside directives too */
static const char *const pv_directive_words[] = {
    "break", "case", "debug", "declare", "default", "else", "elseif", "end", "error",
    "fclose", "fopen", "for", "if", "ifdef", "ifndef", "include", "local", "macro", "range",
    "read", "render", "statistics", "switch", "undef", "warning", "while", "write",
};

/* The directives, in the order of pv_directive_names. */
enum {
    D_break, D_case, D_debug, D_declare, D_default, D_else, D_elseif, D_end, D_error,
    D_fclose, D_fopen, D_for, D_if, D_ifdef, D_ifndef, D_include, D_local, D_macro, D_range,
    D_read, D_render, D_statistics, D_switch, D_undef, D_version, D_warning, D_while, D_write,
    D_COUNT
};
static const char *const pv_directive_names[] = {
    "break", "case", "debug", "declare", "default", "else", "elseif", "end", "error",
    "fclose", "fopen", "for", "if", "ifdef", "ifndef", "include", "local", "macro", "range",
    "read", "render", "statistics", "switch", "undef", "version", "warning", "while", "write"
};

#define K_DIRWORD (K_COUNT + 1)             /* + index in pv_directive_words */
#define K_UNSUPPORTED (K_DIRWORD + 64)      /* + index in pv_unsupported_words */
#define PV_KWTAB 2048

typedef struct pv_pos { const char *file; int line, col; } pv_pos;

typedef struct pv_tok {
    int type;                      /* a punctuation character or a TK_ code */
    int kw;                        /* TK_KW: keyword code; TK_DIR: D_ code */
    double num;
    const char *s;                 /* the text, in its file's buffer */
    size_t len;
    pv_pos pos;
} pv_tok;

typedef struct pv_src {
    char *buf;
    const char *p, *end, *line_start;
    int line;
    const char *name, *dir;        /* kept after the file is closed, for messages */
} pv_src;

typedef struct pv_val { int n; double v[5]; } pv_val;
typedef double pv_mat[3][4];       /* p' = m[.][0..2] . p + m[.][3] */

typedef struct pv_pigment {
    int checker;
    double c[2][5];                /* rgbft; solid: c[0] */
    pv_mat m;                      /* pattern space to its owner's space */
    pv_pos pos;
} pv_pigment;

typedef struct pv_finish {
    rt_finish f;
    int has_ior;                   /* old syntax: ior inside finish, moved to the interior */
    double ior;
} pv_finish;

typedef struct pv_texture { pv_pigment pig; pv_finish fin; pv_pos pos; } pv_texture;
typedef struct pv_interior { rt_interior in; pv_pos pos; } pv_interior;
typedef struct pv_material { pv_texture *tex; pv_interior *in; } pv_material;

/* Triangle mesh data, in object space; single precision as in POV-Ray's meshes. */
typedef struct pv_mesh {
    float *pos, *nrm;              /* 3 per vertex; nrm NULL: flat */
    uint32_t *idx;                 /* 3 per triangle */
    size_t nv, nt;
} pv_mesh;

enum { N_SPHERE, N_PLANE, N_TRIANGLE, N_SMOOTH, N_MESH, N_UNION, N_LIGHT };
typedef struct pv_node {
    int kind;
    pv_pos pos;
    pv_mat m;                      /* object to parent space */
    pv_texture *tex;               /* NULL: inherited, or the default texture */
    pv_interior *in;
    unsigned flags;
    double g[18];                  /* sphere c r; plane n d; triangle p[3]; smooth p[3] n[3] */
    pv_mesh *mesh;
    struct pv_node **kids;
    size_t nkids;
    rt_light light;                /* its position is g[0..2] */
    size_t prims;                  /* primitives this subtree becomes */
    int depth;                     /* levels of unions below it */
} pv_node;

typedef struct pv_camera {
    rt_camera_desc d;
    pv_mat m;
    pv_pos pos;
} pv_camera;

enum { S_NUM = 1, S_STR, S_PIGMENT, S_FINISH, S_TEXTURE, S_INTERIOR, S_MATERIAL, S_TRANSFORM,
       S_OBJECT, S_MACRO };
typedef struct pv_sym {
    struct pv_sym *next;           /* in its hash bucket */
    struct pv_sym *scope_next;     /* in its scope */
    char *name;
    size_t len;
    unsigned hash;
    int scope, type;
    pv_val num;
    void *ptr;
} pv_sym;

#define PV_NSYM 4096

typedef struct pv_cond { pv_pos pos; int nsrc; } pv_cond;

typedef struct pv_parser {
    jmp_buf jb;
    char *err;
    size_t errsize;
    pov_options opt;
    pv_block blocks;               /* list sentinel */
    pv_src *src[PV_MAX_INCLUDE + 1];
    int nsrc, includes;
    const char *main_dir;
    pv_tok tok, raw;
    int ungot, raw_pending, skipping;
    int kwtab[PV_KWTAB];
    pv_sym *syms[PV_NSYM];
    pv_sym *scopes[PV_MAX_INCLUDE + 1];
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
} pv_parser;

/* ---- errors, warnings and memory ---- */
#if defined(__GNUC__) || defined(__clang__)
#define PV_NORETURN __attribute__((noreturn))
#define PV_PRINTF(f, a) __attribute__((format(printf, f, a)))
#else
#define PV_NORETURN
#define PV_PRINTF(f, a)
#endif

static void pv_fail(pv_parser *P, const pv_pos *pos, const char *fmt, ...) PV_NORETURN PV_PRINTF(3, 4);

static void pv_fail(pv_parser *P, const pv_pos *pos, const char *fmt, ...)
{
    va_list ap;
    if (P->err && P->errsize) {
        size_t n = 0;
        if (pos && pos->file) {
            int k = snprintf(P->err, P->errsize, "%s:%d:%d: ", pos->file, pos->line, pos->col);
            n = k < 0 ? 0 : (size_t)k;
            if (n >= P->errsize) n = P->errsize - 1;
        }
        va_start(ap, fmt);
        vsnprintf(P->err + n, P->errsize - n, fmt, ap);
        va_end(ap);
    }
    longjmp(P->jb, 1);
}

static void pv_oom(pv_parser *P) PV_NORETURN;
static void pv_oom(pv_parser *P)
{
    pv_pos pos = P->tok.pos;
    pv_fail(P, pos.file ? &pos : NULL, "out of memory");
}

static void *pv_alloc(pv_parser *P, size_t n)
{
    pv_block *b;
    if (n > (size_t)-1 - PV_HDR - 64) pv_oom(P);
    b = (pv_block *)malloc(PV_HDR + n);
    if (!b) pv_oom(P);
    b->next = P->blocks.next;
    b->prev = &P->blocks;
    P->blocks.next->prev = b;
    P->blocks.next = b;
    return (char *)b + PV_HDR;
}

static void *pv_zalloc(pv_parser *P, size_t n)
{
    void *p = pv_alloc(P, n);
    memset(p, 0, n);
    return p;
}

static void pv_free(pv_parser *P, void *p)
{
    pv_block *b;
    (void)P;
    if (!p) return;
    b = (pv_block *)(void *)((char *)p - PV_HDR);
    b->prev->next = b->next;
    b->next->prev = b->prev;
    free(b);
}

static void *pv_realloc(pv_parser *P, void *p, size_t n)
{
    pv_block *b, *nb;
    if (!p) return pv_alloc(P, n);
    if (n > (size_t)-1 - PV_HDR - 64) pv_oom(P);
    b = (pv_block *)(void *)((char *)p - PV_HDR);
    b->prev->next = b->next;       /* unlinked while it may move */
    b->next->prev = b->prev;
    nb = (pv_block *)realloc(b, PV_HDR + n);
    if (!nb) {
        b->next = P->blocks.next; b->prev = &P->blocks;
        P->blocks.next->prev = b; P->blocks.next = b;
        pv_oom(P);
    }
    nb->next = P->blocks.next; nb->prev = &P->blocks;
    P->blocks.next->prev = nb; P->blocks.next = nb;
    return (char *)nb + PV_HDR;
}

static void pv_free_all(pv_parser *P)
{
    pv_block *b = P->blocks.next;
    while (b != &P->blocks) {
        pv_block *n = b->next;
        free(b);
        b = n;
    }
    P->blocks.next = P->blocks.prev = &P->blocks;
}

/* Room for n + 1 elements in *arr (capacity *cap), growing by doubling. */
static void pv_grow(pv_parser *P, void **arr, size_t *cap, size_t n, size_t elem)
{
    size_t nc;
    if (n < *cap) return;
    nc = *cap ? *cap * 2 : 8;
    if (nc < n + 1) nc = n + 1;
    if (nc > ((size_t)-1 >> 2) / elem) pv_oom(P);
    *arr = pv_realloc(P, *arr, nc * elem);
    *cap = nc;
}

static char *pv_strndup(pv_parser *P, const char *s, size_t n)
{
    char *d = (char *)pv_alloc(P, n + 1);
    memcpy(d, s, n);
    d[n] = 0;
    return d;
}

static void pv_warn(pv_parser *P, const pv_pos *pos, const char *fmt, ...) PV_PRINTF(3, 4);
static void pv_warn(pv_parser *P, const pv_pos *pos, const char *fmt, ...)
{
    char msg[1024];
    size_t n = 0;
    va_list ap;
    P->warnings++;
    if (!P->opt.warning) return;
    if (pos && pos->file) {
        int k = snprintf(msg, sizeof msg, "%s:%d:%d: warning: ", pos->file, pos->line, pos->col);
        n = k < 0 ? 0 : (size_t)k < sizeof msg ? (size_t)k : sizeof msg - 1;
    } else {
        memcpy(msg, "warning: ", 10);
        n = 9;
    }
    va_start(ap, fmt);
    vsnprintf(msg + n, sizeof msg - n, fmt, ap);
    va_end(ap);
    P->opt.warning(P->opt.user, msg);
}

/* ---- keywords ---- */
static unsigned pv_hash(const char *s, size_t n)
{
    unsigned h = 2166136261u;
    size_t i;
    for (i = 0; i < n; i++) h = (h ^ (unsigned char)s[i]) * 16777619u;
    return h;
}

static const char *pv_kw_name(int code)
{
    if (code > K_NONE && code < K_COUNT) return pv_keyword_names[code];
    if (code >= K_UNSUPPORTED) return pv_unsupported_words[code - K_UNSUPPORTED];
    if (code >= K_DIRWORD) return pv_directive_words[code - K_DIRWORD];
    return "";
}

static void pv_kw_add(pv_parser *P, int code)
{
    const char *name = pv_kw_name(code);
    unsigned h = pv_hash(name, strlen(name)) & (PV_KWTAB - 1);
    while (P->kwtab[h]) h = (h + 1) & (PV_KWTAB - 1);
    P->kwtab[h] = code;
}

static void pv_kw_init(pv_parser *P)
{
    int i;
    for (i = K_NONE + 1; i < K_COUNT; i++) pv_kw_add(P, i);
    for (i = 0; i < (int)(sizeof pv_directive_words / sizeof *pv_directive_words); i++)
        pv_kw_add(P, K_DIRWORD + i);
    for (i = 0; i < (int)(sizeof pv_unsupported_words / sizeof *pv_unsupported_words); i++)
        pv_kw_add(P, K_UNSUPPORTED + i);
}

static int pv_kw_find(const pv_parser *P, const char *s, size_t n)
{
    unsigned h = pv_hash(s, n) & (PV_KWTAB - 1);
    while (P->kwtab[h]) {
        const char *name = pv_kw_name(P->kwtab[h]);
        if (strncmp(name, s, n) == 0 && name[n] == 0) return P->kwtab[h];
        h = (h + 1) & (PV_KWTAB - 1);
    }
    return K_NONE;
}

/* ---- symbols ---- */
static pv_sym *pv_sym_find(pv_parser *P, const char *s, size_t n)
{
    unsigned h = pv_hash(s, n);
    pv_sym *e, *best = NULL;
    for (e = P->syms[h & (PV_NSYM - 1)]; e; e = e->next)
        if (e->hash == h && e->len == n && memcmp(e->name, s, n) == 0 && (!best || e->scope > best->scope))
            best = e;
    return best;
}

static pv_sym *pv_sym_define(pv_parser *P, const char *s, size_t n, int scope)
{
    unsigned h = pv_hash(s, n);
    pv_sym *e;
    for (e = P->syms[h & (PV_NSYM - 1)]; e; e = e->next)
        if (e->hash == h && e->len == n && e->scope == scope && memcmp(e->name, s, n) == 0) return e;
    e = (pv_sym *)pv_zalloc(P, sizeof *e);
    e->name = pv_strndup(P, s, n);
    e->len = n;
    e->hash = h;
    e->scope = scope;
    e->next = P->syms[h & (PV_NSYM - 1)];
    P->syms[h & (PV_NSYM - 1)] = e;
    e->scope_next = P->scopes[scope];
    P->scopes[scope] = e;
    return e;
}

static void pv_sym_unlink(pv_parser *P, pv_sym *e)
{
    pv_sym **pp = &P->syms[e->hash & (PV_NSYM - 1)];
    while (*pp && *pp != e) pp = &(*pp)->next;
    if (*pp) *pp = e->next;
    pp = &P->scopes[e->scope];
    while (*pp && *pp != e) pp = &(*pp)->scope_next;
    if (*pp) *pp = e->scope_next;
}

static void pv_scope_drop(pv_parser *P, int scope)
{
    while (P->scopes[scope]) pv_sym_unlink(P, P->scopes[scope]);
}

/* ---- lexer ---- */
static const double pv_pow10[23] = {
    1e0, 1e1, 1e2, 1e3, 1e4, 1e5, 1e6, 1e7, 1e8, 1e9, 1e10, 1e11, 1e12, 1e13, 1e14, 1e15,
    1e16, 1e17, 1e18, 1e19, 1e20, 1e21, 1e22
};

static int pv_digit(char c) { return c >= '0' && c <= '9'; }
static int pv_alpha(char c) { return (c >= 'a' && c <= 'z') || (c >= 'A' && c <= 'Z') || c == '_'; }

/* A decimal number at p (digits, optional fraction, optional exponent). Exact in the common
   case (up to 19 significant digits and 10^22: one correctly rounded operation); otherwise
   strtod on a copy, which is correctly rounded too. */
static const char *pv_number(pv_parser *P, const char *p, const char *end, double *out)
{
    const char *s = p;
    uint64_t mant = 0;
    int digits = 0, exp10 = 0, inexact = 0;
    while (p < end && pv_digit(*p)) {
        if (digits < 19) { mant = mant * 10 + (uint64_t)(*p - '0'); if (mant) digits++; }
        else { exp10++; if (*p != '0') inexact = 1; }
        p++;
    }
    if (p < end && *p == '.') {
        p++;
        while (p < end && pv_digit(*p)) {
            if (digits < 19) { mant = mant * 10 + (uint64_t)(*p - '0'); if (mant) digits++; exp10--; }
            else if (*p != '0') inexact = 1;
            p++;
        }
    }
    if (p < end && (*p == 'e' || *p == 'E')) {
        const char *q = p + 1;
        int neg = 0, e = 0;
        if (q < end && (*q == '+' || *q == '-')) { neg = *q == '-'; q++; }
        if (q < end && pv_digit(*q)) {
            while (q < end && pv_digit(*q)) { if (e < 100000) e = e * 10 + (*q - '0'); q++; }
            exp10 += neg ? -e : e;
            p = q;
        }
    }
    if (!inexact && mant < ((uint64_t)1 << 53) && exp10 >= -22 && exp10 <= 22) {
        double v = (double)mant;
        *out = exp10 >= 0 ? v * pv_pow10[exp10] : v / pv_pow10[-exp10];
    } else {
        char buf[512];
        size_t n = (size_t)(p - s);
        if (n >= sizeof buf) {
            pv_pos pos;
            pos.file = P->src[P->nsrc - 1]->name;
            pos.line = P->src[P->nsrc - 1]->line;
            pos.col = (int)(s - P->src[P->nsrc - 1]->line_start) + 1;
            pv_fail(P, &pos, "number too long (%lu characters)", (unsigned long)n);
        }
        memcpy(buf, s, n);
        buf[n] = 0;
        *out = strtod(buf, NULL);
    }
    return p;
}

static void pv_close_include(pv_parser *P);

/* The next raw token (directives are not processed here). */
static void pv_lex(pv_parser *P, pv_tok *t)
{
    for (;;) {
        pv_src *S = P->src[P->nsrc - 1];
        const char *p = S->p, *end = S->end;
        for (;;) {
            while (p < end && (*p == ' ' || *p == '\t' || *p == '\r' || *p == '\f' || *p == '\v'))
                p++;
            if (p >= end) break;
            if (*p == '\n') { p++; S->line++; S->line_start = p; continue; }
            if (*p == '/' && p + 1 < end && p[1] == '/') {
                while (p < end && *p != '\n') p++;
                continue;
            }
            if (*p == '/' && p + 1 < end && p[1] == '*') {
                /* POV-Ray's block comments nest */
                int depth = 1, line = S->line, col = (int)(p - S->line_start) + 1;
                p += 2;
                while (depth > 0) {
                    if (p >= end) {
                        pv_pos pos;
                        pos.file = S->name; pos.line = line; pos.col = col;
                        S->p = p;
                        pv_fail(P, &pos, "unterminated comment");
                    }
                    if (*p == '\n') { p++; S->line++; S->line_start = p; }
                    else if (*p == '*' && p + 1 < end && p[1] == '/') { depth--; p += 2; }
                    else if (*p == '/' && p + 1 < end && p[1] == '*') { depth++; p += 2; }
                    else p++;
                }
                continue;
            }
            break;
        }
        t->pos.file = S->name;
        t->pos.line = S->line;
        t->pos.col = (int)(p - S->line_start) + 1;
        t->s = p;
        t->len = 0;
        t->kw = 0;
        if (p >= end) {
            S->p = p;
            if (P->nsrc > 1 && !P->skipping) { pv_close_include(P); continue; }
            t->type = TK_EOF;
            return;
        }
        if (pv_alpha(*p)) {
            const char *q = p + 1;
            while (q < end && (pv_alpha(*q) || pv_digit(*q))) q++;
            t->len = (size_t)(q - p);
            S->p = q;
            if (t->len > PV_MAX_NAME) pv_fail(P, &t->pos, "identifier longer than %d characters", PV_MAX_NAME);
            t->kw = pv_kw_find(P, p, t->len);
            t->type = t->kw ? TK_KW : TK_IDENT;
            return;
        }
        if (pv_digit(*p) || (*p == '.' && p + 1 < end && pv_digit(p[1]))) {
            const char *q = pv_number(P, p, end, &t->num);
            t->len = (size_t)(q - p);
            t->type = TK_NUM;
            S->p = q;
            return;
        }
        if (*p == '"') {
            const char *q = p + 1;
            int line = S->line;
            const char *ls = S->line_start;
            while (q < end && *q != '"') {
                if (*q == '\\' && q + 1 < end) q++;
                if (*q == '\n') { line++; ls = q + 1; }
                q++;
            }
            if (q >= end) { S->p = q; pv_fail(P, &t->pos, "unterminated string"); }
            if ((size_t)(q - p) > PV_MAX_STRING) pv_fail(P, &t->pos, "string longer than %d characters", PV_MAX_STRING);
            S->line = line;
            S->line_start = ls;
            t->len = (size_t)(q + 1 - p);
            t->type = TK_STR;
            S->p = q + 1;
            return;
        }
        if (*p == '#') {
            const char *q = p + 1, *n;
            int i;
            while (q < end && (*q == ' ' || *q == '\t')) q++;
            n = q;
            while (q < end && (pv_alpha(*q) || pv_digit(*q))) q++;
            S->p = q;
            t->len = (size_t)(q - p);
            t->type = TK_DIR;
            t->kw = -1;
            for (i = 0; i < D_COUNT; i++)
                if ((size_t)(q - n) == strlen(pv_directive_names[i]) &&
                    memcmp(n, pv_directive_names[i], (size_t)(q - n)) == 0) t->kw = i;
            if (t->kw < 0 && !P->skipping) {
                if (q == n) pv_fail(P, &t->pos, "expected a directive name after '#'");
                pv_fail(P, &t->pos, "unknown directive '#%.*s'", (int)(q - n), n);
            }
            return;
        }
        S->p = p + 1;
        t->len = 1;
        switch (*p) {
        case '<':
            if (p + 1 < end && p[1] == '=') { t->type = TK_LE; t->len = 2; S->p = p + 2; return; }
            t->type = '<'; return;
        case '>':
            if (p + 1 < end && p[1] == '=') { t->type = TK_GE; t->len = 2; S->p = p + 2; return; }
            t->type = '>'; return;
        case '!':
            if (p + 1 < end && p[1] == '=') { t->type = TK_NE; t->len = 2; S->p = p + 2; return; }
            t->type = '!'; return;
        case '{': case '}': case '(': case ')': case '[': case ']': case ',': case ';':
        case '=': case '+': case '-': case '*': case '/': case '.': case '?': case ':':
        case '&': case '|':
            t->type = (unsigned char)*p;
            return;
        default:
            if (P->skipping) continue;     /* a skipped #if branch may hold anything */
            if ((unsigned char)*p >= 0x20 && (unsigned char)*p < 0x7f)
                pv_fail(P, &t->pos, "unexpected character '%c'", *p);
            pv_fail(P, &t->pos, "unexpected byte 0x%02x", (unsigned char)*p);
        }
    }
}

/* What a token is, for messages. */
static const char *pv_describe(pv_parser *P, const pv_tok *t, char *buf, size_t n)
{
    static const char *const kinds[] = {
        "", "identifier", "string identifier", "pigment identifier", "finish identifier",
        "texture identifier", "interior identifier", "material identifier",
        "transform identifier", "object identifier", "macro"
    };
    switch (t->type) {
    case TK_EOF: snprintf(buf, n, "end of file"); break;
    case TK_NUM: snprintf(buf, n, "'%.*s'", (int)(t->len > 40 ? 40 : t->len), t->s); break;
    case TK_STR: snprintf(buf, n, "string %.*s%s", (int)(t->len > 40 ? 40 : t->len), t->s, t->len > 40 ? "..." : ""); break;
    case TK_KW: snprintf(buf, n, "'%s'", pv_kw_name(t->kw)); break;
    case TK_DIR: snprintf(buf, n, "'%.*s'", (int)t->len, t->s); break;
    case TK_LE: snprintf(buf, n, "'<='"); break;
    case TK_GE: snprintf(buf, n, "'>='"); break;
    case TK_NE: snprintf(buf, n, "'!='"); break;
    case TK_IDENT: {
        pv_sym *e = pv_sym_find(P, t->s, t->len);
        if (!e) snprintf(buf, n, "undeclared identifier '%.*s'", (int)t->len, t->s);
        else if (e->type == S_NUM)
            snprintf(buf, n, "%s identifier '%.*s'",
                     e->num.n == 1 ? "float" : e->num.n == 5 ? "colour" : "vector", (int)t->len, t->s);
        else snprintf(buf, n, "%s '%.*s'", kinds[e->type], (int)t->len, t->s);
        break;
    }
    default: snprintf(buf, n, "'%c'", (char)t->type); break;
    }
    return buf;
}

static void pv_expected(pv_parser *P, const char *what) PV_NORETURN;
static void pv_expected(pv_parser *P, const char *what)
{
    char buf[128];
    pv_tok t = P->tok;
    if (t.type == TK_KW && t.kw >= K_UNSUPPORTED)
        pv_fail(P, &t.pos, "'%s' is not supported by rt", pv_kw_name(t.kw));
    if (t.type == TK_IDENT) {
        pv_sym *e = pv_sym_find(P, t.s, t.len);
        if (e && e->type == S_MACRO)
            pv_fail(P, &t.pos, "macro '%s' cannot be run: #macro is not supported by rt", e->name);
    }
    pv_fail(P, &t.pos, "expected %s, found %s", what, pv_describe(P, &t, buf, sizeof buf));
}

/* ---- files ---- */
static const char *pv_dirname(pv_parser *P, const char *path)
{
    const char *slash = strrchr(path, '/');
    if (!slash) return ".";
    if (slash == path) return "/";
    return pv_strndup(P, path, (size_t)(slash - path));
}

/* Reads a whole regular file; NULL with *missing = 1 if it cannot be opened. */
static char *pv_read_file(pv_parser *P, const pv_pos *pos, const char *path, size_t *len, int *missing)
{
    FILE *f;
    char *buf;
    size_t cap, n = 0, max = P->opt.max_file_size;
#ifndef _WIN32
    struct stat st;
    if (stat(path, &st) != 0) { *missing = 1; return NULL; }
    if (!S_ISREG(st.st_mode)) pv_fail(P, pos, "%s: not a regular file", path);
    if ((uintmax_t)st.st_size > (uintmax_t)max)
        pv_fail(P, pos, "%s: file larger than %lu bytes", path, (unsigned long)max);
    cap = (size_t)st.st_size + 1;
#else
    cap = 65536;
#endif
    *missing = 0;
    f = fopen(path, "rb");
    if (!f) { *missing = 1; return NULL; }
    if (cap < 4096) cap = 4096;   /* some files (in /proc) report no size */
    buf = (char *)pv_alloc(P, cap);
    for (;;) {
        size_t k = fread(buf + n, 1, cap - n - 1, f);
        n += k;
        if (k == 0) break;
        if (n + 1 == cap) {
            if (cap > max) { fclose(f); pv_fail(P, pos, "%s: file larger than %lu bytes", path, (unsigned long)max); }
            cap *= 2;
            buf = (char *)pv_realloc(P, buf, cap);
        }
    }
    if (ferror(f)) { fclose(f); pv_fail(P, pos, "%s: read error", path); }
    fclose(f);
    if (n > max) pv_fail(P, pos, "%s: file larger than %lu bytes", path, (unsigned long)max);
    buf[n] = 0;
    *len = n;
    return buf;
}

static void pv_push_source(pv_parser *P, const char *name, char *buf, size_t len)
{
    pv_src *S = (pv_src *)pv_zalloc(P, sizeof *S);
    S->buf = buf;
    S->p = buf;
    S->end = buf + len;
    if (len >= 3 && (unsigned char)buf[0] == 0xef && (unsigned char)buf[1] == 0xbb && (unsigned char)buf[2] == 0xbf)
        S->p += 3;                 /* a UTF-8 byte order mark */
    S->line_start = S->p;
    S->line = 1;
    S->name = name;
    S->dir = pv_dirname(P, name);
    P->src[P->nsrc++] = S;
}

static void pv_close_include(pv_parser *P)
{
    pv_src *S = P->src[P->nsrc - 1];
    if (P->ncond > 0 && P->cond[P->ncond - 1].nsrc == P->nsrc)
        pv_fail(P, &P->cond[P->ncond - 1].pos, "this #if has no #end in its file");
    pv_scope_drop(P, P->nsrc - 1);
    pv_free(P, S->buf);
    S->buf = NULL;
    P->nsrc--;
}

static int pv_try_open(pv_parser *P, const pv_pos *pos, const char *dir, const char *name)
{
    size_t dl = dir ? strlen(dir) : 0, nl = strlen(name), len;
    char *path = (char *)pv_alloc(P, dl + nl + 2);
    char *buf;
    int missing;
    if (dir) { memcpy(path, dir, dl); path[dl] = '/'; memcpy(path + dl + 1, name, nl + 1); }
    else memcpy(path, name, nl + 1);
    buf = pv_read_file(P, pos, path, &len, &missing);
    if (!buf) { pv_free(P, path); return 0; }
    pv_push_source(P, path, buf, len);
    return 1;
}

static void pv_include(pv_parser *P, const pv_pos *pos, const char *name)
{
    static const char *const default_lib = "/usr/share/povray-3.7/include";
    const char *base = strrchr(name, '/');
    int pass, i;
    if (P->opt.no_includes) pv_fail(P, pos, "#include is disabled");
    if (P->nsrc > PV_MAX_INCLUDE) pv_fail(P, pos, "#include nested more than %d deep", PV_MAX_INCLUDE);
    if (++P->includes > PV_MAX_INCLUDES) pv_fail(P, pos, "more than %d #include directives", PV_MAX_INCLUDES);
    if (!*name) pv_fail(P, pos, "#include of an empty file name");
    base = base ? base + 1 : name;
    /* POV-Ray also tries the name with .inc appended when it has no extension */
    for (pass = 0; pass < (strchr(base, '.') ? 1 : 2); pass++) {
        const char *n = name;
        if (pass) {
            size_t l = strlen(name);
            char *t = (char *)pv_alloc(P, l + 5);
            memcpy(t, name, l); memcpy(t + l, ".inc", 5);
            n = t;
        }
        if (n[0] == '/') { if (pv_try_open(P, pos, NULL, n)) return; continue; }
        if (pv_try_open(P, pos, P->main_dir, n)) return;
        if (strcmp(P->src[P->nsrc - 1]->dir, P->main_dir) != 0 &&
            pv_try_open(P, pos, P->src[P->nsrc - 1]->dir, n)) return;
        if (P->opt.library_paths) {
            for (i = 0; i < P->opt.library_path_count; i++)
                if (P->opt.library_paths[i] && pv_try_open(P, pos, P->opt.library_paths[i], n)) return;
        } else if (pv_try_open(P, pos, default_lib, n)) return;
    }
    pv_fail(P, pos, "cannot find the include file \"%s\" (searched %s%s)", name, P->main_dir,
            P->opt.library_paths ? " and the library paths" : " and /usr/share/povray-3.7/include");
}

/* ---- the token stream, with directives done ---- */
static void pv_directive(pv_parser *P);

static void pv_next(pv_parser *P)
{
    if (P->ungot) { P->ungot = 0; return; }
    for (;;) {
        if (P->raw_pending) { P->tok = P->raw; P->raw_pending = 0; }
        else pv_lex(P, &P->tok);
        if (P->tok.type != TK_DIR) return;
        pv_directive(P);
        if (P->ungot) { P->ungot = 0; return; }
    }
}

static void pv_unget(pv_parser *P) { P->ungot = 1; }

static int pv_is(pv_parser *P, int type)
{
    pv_next(P);
    if (P->tok.type == type) return 1;
    pv_unget(P);
    return 0;
}

static int pv_is_kw(pv_parser *P, int kw)
{
    pv_next(P);
    if (P->tok.type == TK_KW && P->tok.kw == kw) return 1;
    pv_unget(P);
    return 0;
}

static void pv_expect(pv_parser *P, int type)
{
    char what[8];
    pv_next(P);
    if (P->tok.type == type) return;
    snprintf(what, sizeof what, "'%c'", (char)type);
    pv_expected(P, what);
}

static void pv_comma(pv_parser *P) { pv_is(P, ','); }

static void pv_enter(pv_parser *P)
{
    if (++P->depth > PV_MAX_DEPTH) pv_fail(P, &P->tok.pos, "nested more than %d deep", PV_MAX_DEPTH);
}
static void pv_leave(pv_parser *P) { P->depth--; }

/* An optional ';' after a #declare of an object or texture: looked at raw, so that a
   directive after it is not run from inside this one. */
static void pv_optional_semicolon(pv_parser *P)
{
    if (P->ungot) {
        if (P->tok.type == ';') P->ungot = 0;
        return;
    }
    if (P->raw_pending) return;
    pv_lex(P, &P->raw);
    if (P->raw.type != ';') P->raw_pending = 1;
}

/* ---- expressions (POV-Ray's grammar: ?: | & comparisons + - * / unary, postfix .x) ---- */
static int pv_ftrue(double x) { return fabs(x) > PV_EPS; }

static void pv_promote(pv_val *a, int n)
{
    int i;
    if (a->n >= n) return;
    for (i = a->n; i < n; i++) a->v[i] = a->n == 1 ? a->v[0] : 0;
    a->n = n;
}

static void pv_match(pv_val *a, pv_val *b)
{
    if (a->n < b->n) pv_promote(a, b->n);
    else pv_promote(b, a->n);
}

static void pv_express(pv_parser *P, pv_val *r);
static void pv_relfactor(pv_parser *P, pv_val *r);
static void pv_colour(pv_parser *P, double c[5], int ft);

/* Whether the token can begin a numeric expression. */
static int pv_starts_expr(pv_parser *P, const pv_tok *t)
{
    switch (t->type) {
    case TK_NUM: case '<': case '(': case '+': case '-': case '!':
        return 1;
    case TK_IDENT: {
        pv_sym *e = pv_sym_find(P, t->s, t->len);
        return e && e->type == S_NUM;
    }
    case TK_KW:
        switch (t->kw) {
        case K_x: case K_y: case K_z: case K_t: case K_u: case K_v: case K_pi: case K_true:
        case K_false: case K_yes: case K_no: case K_on: case K_off: case K_version:
        case K_image_width: case K_image_height: case K_clock: case K_clock_on:
        case K_clock_delta: case K_frame_number: case K_initial_clock: case K_final_clock:
        case K_initial_frame: case K_final_frame:
        case K_abs: case K_acos: case K_acosh: case K_asin: case K_asinh: case K_atan:
        case K_atan2: case K_atanh: case K_ceil: case K_cos: case K_cosh: case K_sin:
        case K_sinh: case K_tan: case K_tanh: case K_degrees: case K_radians: case K_div:
        case K_exp: case K_floor: case K_int: case K_ln: case K_log: case K_max: case K_min:
        case K_mod: case K_pow: case K_select: case K_sqr: case K_sqrt: case K_vdot:
        case K_vlength: case K_vcross: case K_vnormalize: case K_vaxis_rotate: case K_vrotate:
        case K_defined:
            return 1;
        }
        return 0;
    }
    return 0;
}

static double pv_float(pv_parser *P)
{
    pv_val r;
    pv_pos pos;
    pv_next(P);
    pos = P->tok.pos;
    pv_unget(P);
    pv_relfactor(P, &r);
    if (r.n != 1) pv_fail(P, &pos, "expected a float, found a %s", r.n == 5 ? "colour" : "vector");
    return r.v[0];
}

static void pv_vector(pv_parser *P, double v[3])
{
    pv_val r;
    pv_pos pos;
    pv_next(P);
    pos = P->tok.pos;
    pv_unget(P);
    pv_relfactor(P, &r);
    if (r.n > 3) pv_fail(P, &pos, "expected a vector, found a %s", r.n == 5 ? "colour" : "4-component vector");
    pv_promote(&r, 3);
    v[0] = r.v[0]; v[1] = r.v[1]; v[2] = r.v[2];
}

/* '(' expression ')' as a float: the argument of a function */
static double pv_float_param(pv_parser *P)
{
    pv_val r;
    pv_pos pos;
    pv_expect(P, '(');
    pos = P->tok.pos;
    pv_express(P, &r);
    if (r.n != 1) pv_fail(P, &pos, "expected a float argument, found a vector");
    pv_expect(P, ')');
    return r.v[0];
}

static void pv_float_params(pv_parser *P, double *a, int n)
{
    int i;
    pv_expect(P, '(');
    for (i = 0; i < n; i++) {
        if (i) pv_comma(P);
        a[i] = pv_float(P);
    }
    pv_expect(P, ')');
}

static double pv_len3(const double v[3]) { return sqrt(v[0] * v[0] + v[1] * v[1] + v[2] * v[2]); }

static void pv_rotate_vec(double v[3], const double deg[3]);
static void pv_axis_rotate(double v[3], const double axis[3], double deg);

static void pv_factor(pv_parser *P, pv_val *r)
{
    int i, ok = P->ok_decl;
    pv_pos pos;
    pv_enter(P);
    pv_next(P);
    pos = P->tok.pos;
    r->n = 1;
    r->v[0] = 0;
    switch (P->tok.type) {
    case TK_NUM:
        r->v[0] = P->tok.num;
        break;
    case '+':
        pv_factor(P, r);
        break;
    case '-':
        pv_factor(P, r);
        for (i = 0; i < r->n; i++) r->v[i] = -r->v[i];
        break;
    case '!':
        pv_factor(P, r);
        for (i = 0; i < r->n; i++) r->v[i] = pv_ftrue(r->v[i]) ? 0 : 1;
        break;
    case '(':
        P->ok_decl = 0;
        pv_express(P, r);
        pv_expect(P, ')');
        P->ok_decl = ok;
        break;
    case '<':
        P->ok_decl = 0;
        r->v[0] = pv_float(P); pv_comma(P);
        r->v[1] = pv_float(P); pv_comma(P);
        r->n = 2;
        while (r->n < 5) {
            pv_next(P);
            pv_unget(P);
            if (!pv_starts_expr(P, &P->tok)) break;
            r->v[r->n++] = pv_float(P);
            if (r->n < 5) pv_comma(P);
        }
        pv_next(P);
        if (P->tok.type != '>') pv_expected(P, r->n < 5 ? "',' or '>'" : "'>'");
        P->ok_decl = ok;
        break;
    case TK_IDENT: {
        pv_sym *e = pv_sym_find(P, P->tok.s, P->tok.len);
        if (e && e->type == S_NUM) { *r = e->num; break; }
        if (e && e->type == S_MACRO)
            pv_fail(P, &pos, "macro '%s' cannot be run: #macro is not supported by rt", e->name);
        pv_expected(P, "a numeric expression");
    }
    case TK_KW: {
        double a[4], v1[3], v2[3];
        switch (P->tok.kw) {
        case K_x: r->n = 3; r->v[0] = 1; r->v[1] = 0; r->v[2] = 0; break;
        case K_y: r->n = 3; r->v[0] = 0; r->v[1] = 1; r->v[2] = 0; break;
        case K_z: r->n = 3; r->v[0] = 0; r->v[1] = 0; r->v[2] = 1; break;
        case K_t: r->n = 4; r->v[0] = r->v[1] = r->v[2] = 0; r->v[3] = 1; break;
        case K_u: r->n = 2; r->v[0] = 1; r->v[1] = 0; break;
        case K_v: r->n = 2; r->v[0] = 0; r->v[1] = 1; break;
        case K_pi: r->v[0] = PV_PI; break;
        case K_true: case K_yes: case K_on: r->v[0] = 1; break;
        case K_false: case K_no: case K_off: r->v[0] = 0; break;
        case K_version: r->v[0] = P->version; break;
        case K_image_width: r->v[0] = P->opt.image_width; break;
        case K_image_height: r->v[0] = P->opt.image_height; break;
        case K_clock: case K_clock_on: r->v[0] = 0; break;   /* a still image */
        case K_abs: r->v[0] = fabs(pv_float_param(P)); break;
        case K_acos: r->v[0] = acos(pv_float_param(P)); break;
        case K_acosh: r->v[0] = acosh(pv_float_param(P)); break;
        case K_asin: r->v[0] = asin(pv_float_param(P)); break;
        case K_asinh: r->v[0] = asinh(pv_float_param(P)); break;
        case K_atan: r->v[0] = atan(pv_float_param(P)); break;
        case K_atanh: r->v[0] = atanh(pv_float_param(P)); break;
        case K_ceil: r->v[0] = ceil(pv_float_param(P)); break;
        case K_cos: r->v[0] = cos(pv_float_param(P)); break;
        case K_cosh: r->v[0] = cosh(pv_float_param(P)); break;
        case K_sin: r->v[0] = sin(pv_float_param(P)); break;
        case K_sinh: r->v[0] = sinh(pv_float_param(P)); break;
        case K_tan: r->v[0] = tan(pv_float_param(P)); break;
        case K_tanh: r->v[0] = tanh(pv_float_param(P)); break;
        case K_degrees: r->v[0] = pv_float_param(P) * (180 / PV_PI); break;
        case K_radians: r->v[0] = pv_float_param(P) * (PV_PI / 180); break;
        case K_exp: r->v[0] = exp(pv_float_param(P)); break;
        case K_floor: r->v[0] = floor(pv_float_param(P)); break;
        case K_int: r->v[0] = trunc(pv_float_param(P)); break;
        case K_ln: r->v[0] = log(pv_float_param(P)); break;
        case K_log: r->v[0] = log10(pv_float_param(P)); break;
        case K_sqr: a[0] = pv_float_param(P); r->v[0] = a[0] * a[0]; break;
        case K_sqrt: r->v[0] = sqrt(pv_float_param(P)); break;
        case K_atan2: pv_float_params(P, a, 2); r->v[0] = atan2(a[0], a[1]); break;
        case K_pow: pv_float_params(P, a, 2); r->v[0] = pow(a[0], a[1]); break;
        case K_mod:
        case K_div: {
            int kw = P->tok.kw;
            pv_float_params(P, a, 2);
            if (a[1] == 0) pv_fail(P, &pos, "%s by zero", kw == K_mod ? "mod" : "div");
            r->v[0] = kw == K_mod ? fmod(a[0], a[1]) : trunc(a[0] / a[1]);
            break;
        }
        case K_min:
        case K_max: {
            int kw = P->tok.kw;
            pv_expect(P, '(');
            r->v[0] = pv_float(P);
            while (pv_is(P, ',')) {
                a[0] = pv_float(P);
                if (kw == K_min ? a[0] < r->v[0] : a[0] > r->v[0]) r->v[0] = a[0];
            }
            pv_expect(P, ')');
            break;
        }
        case K_select:
            pv_expect(P, '(');
            a[0] = pv_float(P); pv_comma(P);
            a[1] = pv_float(P); pv_comma(P);
            a[2] = pv_float(P);
            if (pv_is(P, ',')) {
                a[3] = pv_float(P);
                r->v[0] = a[0] < 0 ? a[1] : a[0] == 0 ? a[2] : a[3];
            } else r->v[0] = a[0] < 0 ? a[1] : a[2];
            pv_expect(P, ')');
            break;
        case K_vdot:
        case K_vcross:
        case K_vrotate: {
            int kw = P->tok.kw;
            pv_expect(P, '(');
            pv_vector(P, v1); pv_comma(P); pv_vector(P, v2);
            pv_expect(P, ')');
            if (kw == K_vdot) r->v[0] = v1[0] * v2[0] + v1[1] * v2[1] + v1[2] * v2[2];
            else if (kw == K_vcross) {
                r->n = 3;
                r->v[0] = v1[1] * v2[2] - v1[2] * v2[1];
                r->v[1] = v1[2] * v2[0] - v1[0] * v2[2];
                r->v[2] = v1[0] * v2[1] - v1[1] * v2[0];
            } else {
                pv_rotate_vec(v1, v2);
                r->n = 3; r->v[0] = v1[0]; r->v[1] = v1[1]; r->v[2] = v1[2];
            }
            break;
        }
        case K_vlength:
        case K_vnormalize: {
            int kw = P->tok.kw;
            double l;
            pv_expect(P, '(');
            pv_vector(P, v1);
            pv_expect(P, ')');
            l = pv_len3(v1);
            if (kw == K_vlength) { r->v[0] = l; break; }
            if (l == 0) pv_fail(P, &pos, "vnormalize of a zero vector");
            r->n = 3; r->v[0] = v1[0] / l; r->v[1] = v1[1] / l; r->v[2] = v1[2] / l;
            break;
        }
        case K_vaxis_rotate:
            pv_expect(P, '(');
            pv_vector(P, v1); pv_comma(P); pv_vector(P, v2); pv_comma(P);
            a[0] = pv_float(P);
            pv_expect(P, ')');
            if (pv_len3(v2) == 0) pv_fail(P, &pos, "vaxis_rotate about a zero axis");
            pv_axis_rotate(v1, v2, a[0]);
            r->n = 3; r->v[0] = v1[0]; r->v[1] = v1[1]; r->v[2] = v1[2];
            break;
        case K_defined:
            pv_expect(P, '(');
            pv_next(P);
            if (P->tok.type == TK_IDENT) r->v[0] = pv_sym_find(P, P->tok.s, P->tok.len) != NULL;
            else if (P->tok.type == TK_KW) r->v[0] = 1;
            else pv_expected(P, "an identifier");
            pv_expect(P, ')');
            break;
        case K_clock_delta: case K_frame_number: case K_initial_clock: case K_final_clock:
        case K_initial_frame: case K_final_frame:
            pv_fail(P, &pos, "'%s' is not supported by rt", pv_kw_name(P->tok.kw));
        default:
            pv_expected(P, "a numeric expression");
        }
        break;
    }
    default:
        pv_expected(P, "a numeric expression");
    }
    /* postfix: v.x, c.red, ... */
    if (pv_is(P, '.')) {
        int k = -1;
        pv_next(P);
        if (P->tok.type == TK_KW) {
            switch (P->tok.kw) {
            case K_x: case K_u: case K_red: k = 0; break;
            case K_y: case K_v: case K_green: k = 1; break;
            case K_z: case K_blue: k = 2; break;
            case K_t: case K_filter: k = 3; break;
            case K_transmit: k = 4; break;
            case K_gray:
                pv_promote(r, 3);
                r->v[0] = 0.297 * r->v[0] + 0.589 * r->v[1] + 0.114 * r->v[2];
                r->n = 1;
                pv_leave(P);
                return;
            }
        }
        if (k < 0) pv_expected(P, "x, y, z, t, u, v, red, green, blue, filter, transmit or gray");
        if (k >= r->n) pv_fail(P, &P->tok.pos, "'.%s' of a value with %d component%s", pv_kw_name(P->tok.kw), r->n, r->n == 1 ? "" : "s");
        r->v[0] = r->v[k];
        r->n = 1;
    }
    pv_leave(P);
}

static void pv_term(pv_parser *P, pv_val *r)
{
    pv_factor(P, r);
    for (;;) {
        pv_val b;
        int i, op;
        pv_pos pos;
        pv_next(P);
        op = P->tok.type;
        pos = P->tok.pos;
        if (op != '*' && op != '/') { pv_unget(P); return; }
        pv_factor(P, &b);
        pv_match(r, &b);
        for (i = 0; i < r->n; i++) {
            if (op == '*') r->v[i] *= b.v[i];
            else if (b.v[i] == 0) pv_fail(P, &pos, "division by zero");
            else r->v[i] /= b.v[i];
        }
    }
}

static void pv_relfactor(pv_parser *P, pv_val *r)
{
    pv_term(P, r);
    for (;;) {
        pv_val b;
        int i, op;
        pv_next(P);
        op = P->tok.type;
        if (op != '+' && op != '-') { pv_unget(P); return; }
        pv_term(P, &b);
        pv_match(r, &b);
        for (i = 0; i < r->n; i++) r->v[i] = op == '+' ? r->v[i] + b.v[i] : r->v[i] - b.v[i];
    }
}

static void pv_relterm(pv_parser *P, pv_val *r)
{
    pv_relfactor(P, r);
    for (;;) {
        pv_val b;
        int i, op;
        pv_next(P);
        op = P->tok.type;
        if (op != '<' && op != '>' && op != '=' && op != TK_LE && op != TK_GE && op != TK_NE) {
            pv_unget(P);
            return;
        }
        pv_relfactor(P, &b);
        pv_match(r, &b);
        for (i = 0; i < r->n; i++) {
            double x = r->v[i], y = b.v[i];
            int eq = !pv_ftrue(x - y);
            r->v[i] = op == '<' ? x < y : op == '>' ? x > y : op == '=' ? eq : op == TK_NE ? !eq
                    : op == TK_LE ? (x <= y || eq) : (x >= y || eq);
        }
    }
}

static void pv_logical(pv_parser *P, pv_val *r)
{
    pv_relterm(P, r);
    for (;;) {
        pv_val b;
        int i, op;
        pv_next(P);
        op = P->tok.type;
        if (op != '&' && op != '|') { pv_unget(P); return; }
        pv_relterm(P, &b);
        pv_match(r, &b);
        for (i = 0; i < r->n; i++)
            r->v[i] = op == '&' ? (pv_ftrue(r->v[i]) && pv_ftrue(b.v[i])) : (pv_ftrue(r->v[i]) || pv_ftrue(b.v[i]));
    }
}

static void pv_express(pv_parser *P, pv_val *r)
{
    pv_pos pos;
    pv_next(P);
    pos = P->tok.pos;
    pv_unget(P);
    pv_logical(P, r);
    if (pv_is(P, '?')) {
        pv_val a, b;
        if (r->n != 1) pv_fail(P, &pos, "the condition of '?' must be a float");
        pv_express(P, &a);
        pv_expect(P, ':');
        pv_express(P, &b);
        *r = pv_ftrue(r->v[0]) ? a : b;
    }
}

/* ---- strings ---- */
static char *pv_string(pv_parser *P)
{
    pv_next(P);
    if (P->tok.type == TK_STR) {
        const char *s = P->tok.s + 1, *e = P->tok.s + P->tok.len - 1;
        char *d = (char *)pv_alloc(P, P->tok.len), *o = d;
        while (s < e) {
            if (*s == '\\' && s + 1 < e) {
                s++;
                switch (*s) {
                case 'n': *o++ = '\n'; break;
                case 't': *o++ = '\t'; break;
                case 'r': *o++ = '\r'; break;
                case 'a': *o++ = '\a'; break;
                case 'b': *o++ = '\b'; break;
                case 'f': *o++ = '\f'; break;
                case 'v': *o++ = '\v'; break;
                case '0': *o++ = '\0'; break;
                default: *o++ = *s; break;
                }
                s++;
            } else *o++ = *s++;
        }
        *o = 0;
        return d;
    }
    if (P->tok.type == TK_IDENT) {
        pv_sym *e = pv_sym_find(P, P->tok.s, P->tok.len);
        if (e && e->type == S_STR) return pv_strndup(P, (const char *)e->ptr, strlen((const char *)e->ptr));
    }
    if (P->tok.type == TK_KW && P->tok.kw == K_concat) {
        char *acc = pv_strndup(P, "", 0);
        pv_expect(P, '(');
        do {
            char *s = pv_string(P);
            size_t a = strlen(acc), b = strlen(s);
            if (a + b > PV_MAX_STRING) pv_fail(P, &P->tok.pos, "string longer than %d characters", PV_MAX_STRING);
            acc = (char *)pv_realloc(P, acc, a + b + 1);
            memcpy(acc + a, s, b + 1);
        } while (pv_is(P, ','));
        pv_expect(P, ')');
        return acc;
    }
    pv_expected(P, "a string");
}

/* ---- transforms ---- */
static void pv_identity(pv_mat m)
{
    int i, j;
    for (i = 0; i < 3; i++)
        for (j = 0; j < 4; j++) m[i][j] = i == j;
}

/* r = a after b (r may be a or b) */
static void pv_compose(pv_mat r, pv_mat a, pv_mat b)
{
    pv_mat t;
    int i, j;
    for (i = 0; i < 3; i++) {
        for (j = 0; j < 4; j++)
            t[i][j] = a[i][0] * b[0][j] + a[i][1] * b[1][j] + a[i][2] * b[2][j] + (j == 3 ? a[i][3] : 0);
    }
    memcpy(r, t, sizeof t);
}

static void pv_xform_point(pv_mat m, const double p[3], double o[3])
{
    double t[3];
    int i;
    for (i = 0; i < 3; i++) t[i] = m[i][0] * p[0] + m[i][1] * p[1] + m[i][2] * p[2] + m[i][3];
    memcpy(o, t, sizeof t);
}

static void pv_xform_dir(pv_mat m, const double p[3], double o[3])
{
    double t[3];
    int i;
    for (i = 0; i < 3; i++) t[i] = m[i][0] * p[0] + m[i][1] * p[1] + m[i][2] * p[2];
    memcpy(o, t, sizeof t);
}

static double pv_det3(pv_mat m)
{
    return m[0][0] * (m[1][1] * m[2][2] - m[1][2] * m[2][1]) -
           m[0][1] * (m[1][0] * m[2][2] - m[1][2] * m[2][0]) +
           m[0][2] * (m[1][0] * m[2][1] - m[1][1] * m[2][0]);
}

/* The inverse; 0 if m is singular. */
static int pv_invert(pv_mat r, pv_mat m)
{
    pv_mat t;
    double d = pv_det3(m);
    int i;
    if (!(fabs(d) > 0) || !isfinite(d)) return 0;
    t[0][0] = (m[1][1] * m[2][2] - m[1][2] * m[2][1]) / d;
    t[0][1] = (m[0][2] * m[2][1] - m[0][1] * m[2][2]) / d;
    t[0][2] = (m[0][1] * m[1][2] - m[0][2] * m[1][1]) / d;
    t[1][0] = (m[1][2] * m[2][0] - m[1][0] * m[2][2]) / d;
    t[1][1] = (m[0][0] * m[2][2] - m[0][2] * m[2][0]) / d;
    t[1][2] = (m[0][2] * m[1][0] - m[0][0] * m[1][2]) / d;
    t[2][0] = (m[1][0] * m[2][1] - m[1][1] * m[2][0]) / d;
    t[2][1] = (m[0][1] * m[2][0] - m[0][0] * m[2][1]) / d;
    t[2][2] = (m[0][0] * m[1][1] - m[0][1] * m[1][0]) / d;
    for (i = 0; i < 3; i++) t[i][3] = -(t[i][0] * m[0][3] + t[i][1] * m[1][3] + t[i][2] * m[2][3]);
    memcpy(r, t, sizeof t);
    return 1;
}

/* Normals go by the inverse transpose of the linear part. */
static void pv_xform_normal(pv_mat inv, const double n[3], double o[3])
{
    double t[3];
    int i;
    for (i = 0; i < 3; i++) t[i] = inv[0][i] * n[0] + inv[1][i] * n[1] + inv[2][i] * n[2];
    memcpy(o, t, sizeof t);
}

/* rotate <a,b,c>: about x by a, then y by b, then z by c, in degrees; right-handed
   matrices (rotate z*90 takes +x to +y). */
static void pv_rotation(pv_mat m, const double deg[3])
{
    int axis;
    pv_identity(m);
    for (axis = 0; axis < 3; axis++) {
        pv_mat r;
        double a = deg[axis] * (PV_PI / 180), c = cos(a), s = sin(a);
        int i = (axis + 1) % 3, j = (axis + 2) % 3;
        pv_identity(r);
        r[i][i] = c; r[i][j] = -s;
        r[j][i] = s; r[j][j] = c;
        pv_compose(m, r, m);
    }
}

static void pv_rotate_vec(double v[3], const double deg[3])
{
    pv_mat m;
    pv_rotation(m, deg);
    pv_xform_dir(m, v, v);
}

static void pv_axis_rotate(double v[3], const double axis[3], double deg)
{
    double l = pv_len3(axis), a[3], th = deg * (PV_PI / 180), c = cos(th), s = sin(th), d, x[3];
    int i;
    for (i = 0; i < 3; i++) a[i] = axis[i] / l;
    d = a[0] * v[0] + a[1] * v[1] + a[2] * v[2];
    x[0] = a[1] * v[2] - a[2] * v[1];
    x[1] = a[2] * v[0] - a[0] * v[2];
    x[2] = a[0] * v[1] - a[1] * v[0];
    for (i = 0; i < 3; i++) v[i] = v[i] * c + x[i] * s + a[i] * d * (1 - c);
}

static void pv_transform_block(pv_parser *P, pv_mat m);

/* After translate, rotate, scale, matrix or transform: the matrix of that operation. */
static void pv_transform_op(pv_parser *P, int kw, pv_mat m)
{
    double v[3];
    int i;
    pv_pos pos = P->tok.pos;
    pv_identity(m);
    switch (kw) {
    case K_translate:
        pv_vector(P, v);
        for (i = 0; i < 3; i++) m[i][3] = v[i];
        break;
    case K_rotate:
        pv_vector(P, v);
        pv_rotation(m, v);
        break;
    case K_scale:
        pv_vector(P, v);
        for (i = 0; i < 3; i++) {
            if (v[i] == 0) {           /* as POV-Ray: a zero scale becomes 1, with a warning */
                pv_warn(P, &pos, "scale by 0 in %c changed to 1", "xyz"[i]);
                v[i] = 1;
            }
            m[i][i] = v[i];
        }
        break;
    case K_matrix: {
        double a[12];
        pv_expect(P, '<');
        for (i = 0; i < 12; i++) {
            if (i) pv_comma(P);
            a[i] = pv_float(P);
        }
        pv_expect(P, '>');
        /* POV-Ray's rows: x' = a00 x + a10 y + a20 z + a30 */
        for (i = 0; i < 3; i++) {
            m[i][0] = a[i]; m[i][1] = a[3 + i]; m[i][2] = a[6 + i]; m[i][3] = a[9 + i];
        }
        if (pv_det3(m) == 0) pv_fail(P, &pos, "singular matrix");
        break;
    }
    case K_transform:
        pv_next(P);
        if (P->tok.type == TK_IDENT) {
            pv_sym *e = pv_sym_find(P, P->tok.s, P->tok.len);
            if (e && e->type == S_TRANSFORM) { memcpy(m, e->ptr, sizeof(pv_mat)); break; }
            pv_expected(P, "'{' or a transform identifier");
        }
        pv_unget(P);
        pv_transform_block(P, m);
        break;
    }
    for (i = 0; i < 12; i++)
        if (!isfinite(m[i / 4][i % 4])) pv_fail(P, &pos, "transform with a value that is not finite");
}

static int pv_is_transform_kw(int kw)
{
    return kw == K_translate || kw == K_rotate || kw == K_scale || kw == K_matrix || kw == K_transform;
}

/* transform { [ID] (translate|rotate|scale|matrix|transform|inverse)* } */
static void pv_transform_block(pv_parser *P, pv_mat m)
{
    int inverse = 0;
    pv_pos pos;
    pv_expect(P, '{');
    pos = P->tok.pos;
    pv_enter(P);
    pv_identity(m);
    for (;;) {
        pv_next(P);
        if (P->tok.type == '}') break;
        if (P->tok.type == TK_IDENT) {
            pv_sym *e = pv_sym_find(P, P->tok.s, P->tok.len);
            if (e && e->type == S_TRANSFORM) { pv_compose(m, (double (*)[4])e->ptr, m); continue; }
        }
        if (P->tok.type == TK_KW && pv_is_transform_kw(P->tok.kw)) {
            pv_mat t;
            pv_transform_op(P, P->tok.kw, t);
            pv_compose(m, t, m);
            continue;
        }
        if (P->tok.type == TK_KW && P->tok.kw == K_inverse) { inverse = !inverse; continue; }
        pv_expected(P, "translate, rotate, scale, matrix, transform, inverse or '}'");
    }
    if (inverse && !pv_invert(m, m)) pv_fail(P, &pos, "inverse of a singular transform");
    pv_leave(P);
}

/* ---- colours ---- */
static int pv_is_colour_kw(int kw)
{
    switch (kw) {
    case K_color: case K_colour: case K_rgb: case K_rgbf: case K_rgbt: case K_rgbft: case K_srgb:
    case K_srgbf: case K_srgbt: case K_srgbft: case K_red: case K_green: case K_blue: case K_filter:
    case K_transmit:
        return 1;
    }
    return 0;
}

static int pv_starts_colour(pv_parser *P, const pv_tok *t)
{
    return (t->type == TK_KW && pv_is_colour_kw(t->kw)) || pv_starts_expr(P, t);
}

static double pv_srgb_decode(double v)
{
    double a = fabs(v), l = a <= 0.04045 ? a / 12.92 : pow((a + 0.055) / 1.055, 2.4);
    return v < 0 ? -l : l;
}

/* POV-Ray's colour: [color] then rgb/rgbf/rgbt/rgbft/srgb... <...> or an expression, then
   any of red/green/blue/filter/transmit F. A bare float fills every channel (all five with
   ft, else r, g, b); a shorter vector is padded with zeros. */
static void pv_colour(pv_parser *P, double c[5], int ft)
{
    int started = 0, i;
    for (i = 0; i < 5; i++) c[i] = 0;
    pv_next(P);
    if (!(P->tok.type == TK_KW && (P->tok.kw == K_color || P->tok.kw == K_colour))) pv_unget(P);
    for (;;) {
        pv_val v;
        int n = 0, kw = 0;
        pv_next(P);
        if (P->tok.type == TK_KW) {
            kw = P->tok.kw;
            switch (kw) {
            case K_red: c[0] = pv_float(P); started = 1; continue;
            case K_green: c[1] = pv_float(P); started = 1; continue;
            case K_blue: c[2] = pv_float(P); started = 1; continue;
            case K_filter: c[3] = pv_float(P); started = 1; continue;
            case K_transmit: c[4] = pv_float(P); started = 1; continue;
            case K_rgb: case K_srgb: n = 3; break;
            case K_rgbf: case K_rgbt: case K_srgbf: case K_srgbt: n = 4; break;
            case K_rgbft: case K_srgbft: n = 5; break;
            }
        }
        if (n) {
            pv_pos pos = P->tok.pos;
            if (started) { pv_unget(P); return; }
            pv_express(P, &v);
            pv_promote(&v, n);
            for (i = 0; i < v.n && i < 5; i++) c[i] = v.v[i];
            if (kw == K_rgbt || kw == K_srgbt) { c[4] = c[3]; c[3] = 0; }
            if (kw == K_srgb || kw == K_srgbf || kw == K_srgbt || kw == K_srgbft) {
                if (!P->has_gamma) pv_fail(P, &pos, "srgb colours need assumed_gamma to be set before them");
                for (i = 0; i < 3; i++) c[i] = pow(pv_srgb_decode(c[i]), 1 / P->gamma);
            }
            started = 1;
            continue;
        }
        if (pv_starts_expr(P, &P->tok)) {
            if (started) { pv_unget(P); return; }
            pv_unget(P);
            pv_express(P, &v);
            pv_promote(&v, ft ? 5 : 3);
            for (i = 0; i < v.n && i < 5; i++) c[i] = v.v[i];
            started = 1;
            continue;
        }
        pv_unget(P);
        return;
    }
}

static rt_color pv_rgb(const double c[5])
{
    return rt_rgb((float)c[0], (float)c[1], (float)c[2]);
}

/* ---- pigments, finishes, textures, interiors ---- */
static void pv_pigment_default(pv_pigment *pg)
{
    memset(pg, 0, sizeof *pg);
    pv_identity(pg->m);
}

static void pv_pigment_transform(pv_pigment *pg, pv_mat t) { pv_compose(pg->m, t, pg->m); }

/* pigment { ... }, modifying *pg; P->tok is 'pigment' */
static void pv_parse_pigment(pv_parser *P, pv_pigment *pg)
{
    int first = 1;
    pg->pos = P->tok.pos;
    pv_expect(P, '{');
    pv_enter(P);
    for (;;) {
        pv_next(P);
        if (P->tok.type == '}') break;
        if (first && P->tok.type == TK_IDENT) {
            pv_sym *e = pv_sym_find(P, P->tok.s, P->tok.len);
            if (e && e->type == S_PIGMENT) {
                pv_pos pos = pg->pos;
                *pg = *(pv_pigment *)e->ptr;
                pg->pos = pos;
                first = 0;
                continue;
            }
        }
        first = 0;
        if (P->tok.type == TK_KW && P->tok.kw == K_checker) {
            int k;
            pg->checker = 1;
            memset(pg->c, 0, sizeof pg->c);
            pg->c[0][2] = 1;           /* POV-Ray's default checker: blue and green */
            pg->c[1][1] = 1;
            for (k = 0; k < 2; k++) {
                pv_next(P);
                if (P->tok.type == TK_KW && (P->tok.kw == K_pigment || P->tok.kw == K_texture))
                    pv_fail(P, &P->tok.pos, "a %s inside checker is not supported by rt (only colours)", pv_kw_name(P->tok.kw));
                pv_unget(P);
                if (!pv_starts_colour(P, &P->tok)) break;
                pv_colour(P, pg->c[k], 1);
                pv_comma(P);
            }
            continue;
        }
        if (pv_starts_colour(P, &P->tok)) {
            pv_unget(P);
            pv_colour(P, pg->c[0], 1);
            pg->checker = 0;
            continue;
        }
        if (P->tok.type == TK_KW && pv_is_transform_kw(P->tok.kw)) {
            pv_mat t;
            pv_transform_op(P, P->tok.kw, t);
            pv_pigment_transform(pg, t);
            continue;
        }
        if (P->tok.type == TK_KW && (P->tok.kw == K_quick_color || P->tok.kw == K_quick_colour)) {
            double c[5];
            pv_colour(P, c, 1);        /* used by POV-Ray below +Q6 only */
            continue;
        }
        pv_expected(P, "a colour, checker, a transform or '}' in the pigment");
    }
    pv_leave(P);
}

static void pv_finish_default(pv_finish *F)
{
    rt_material m = rt_material_default();
    memset(F, 0, sizeof *F);
    F->f = m.finish;
}

/* finish { ... }, modifying *F; P->tok is 'finish' */
static void pv_parse_finish(pv_parser *P, pv_finish *F)
{
    int first = 1, diffuse_albedo = 0, phong_albedo = 0, specular_albedo = 0;
    rt_finish *f = &F->f;
    pv_expect(P, '{');
    pv_enter(P);
    for (;;) {
        double c[5], back;
        pv_pos pos;
        pv_next(P);
        pos = P->tok.pos;
        if (P->tok.type == '}') break;
        if (first && P->tok.type == TK_IDENT) {
            pv_sym *e = pv_sym_find(P, P->tok.s, P->tok.len);
            if (e && e->type == S_FINISH) { *F = *(pv_finish *)e->ptr; first = 0; continue; }
        }
        first = 0;
        if (P->tok.type != TK_KW) pv_expected(P, "a finish item or '}'");
        switch (P->tok.kw) {
        case K_ambient: pv_colour(P, c, 0); f->ambient = pv_rgb(c); break;
        case K_emission: pv_colour(P, c, 0); f->emission = pv_rgb(c); break;
        case K_diffuse:
            diffuse_albedo = pv_is_kw(P, K_albedo) || diffuse_albedo;
            f->diffuse = (float)pv_float(P);
            pv_comma(P);
            pv_next(P);
            pv_unget(P);
            back = pv_starts_expr(P, &P->tok) ? pv_float(P) : 0;
            if (back != 0) pv_fail(P, &pos, "backside diffuse (a second diffuse value) is not supported by rt");
            break;
        case K_brilliance: f->brilliance = (float)pv_float(P); break;
        case K_phong:
            phong_albedo = pv_is_kw(P, K_albedo) || phong_albedo;
            f->phong = (float)pv_float(P);
            break;
        case K_phong_size: f->phong_size = (float)pv_float(P); break;
        case K_specular:
            specular_albedo = pv_is_kw(P, K_albedo) || specular_albedo;
            f->specular = (float)pv_float(P);
            break;
        case K_roughness:
            f->roughness = (float)pv_float(P);
            if (f->roughness == 0) pv_warn(P, &pos, "zero roughness used");
            break;
        case K_metallic:
            pv_next(P);
            pv_unget(P);
            f->metallic = pv_starts_expr(P, &P->tok) ? (float)pv_float(P) : 1.0f;
            break;
        case K_reflection:
            pv_next(P);
            if (P->tok.type == '{') {
                int second = 0;
                pv_enter(P);
                pv_colour(P, c, 0);
                f->reflection_min = pv_rgb(c);
                pv_comma(P);
                pv_next(P);
                pv_unget(P);
                if (pv_starts_colour(P, &P->tok)) {
                    pv_colour(P, c, 0);
                    f->reflection_max = pv_rgb(c);
                    second = 1;
                } else f->reflection_max = f->reflection_min;
                for (;;) {
                    pv_next(P);
                    if (P->tok.type == '}') break;
                    if (P->tok.type != TK_KW) pv_expected(P, "fresnel, falloff, exponent, metallic or '}'");
                    switch (P->tok.kw) {
                    case K_fresnel: {
                        double v = 1;
                        pv_pos fp = P->tok.pos;
                        pv_next(P);
                        pv_unget(P);
                        if (pv_starts_expr(P, &P->tok)) v = pv_float(P);
                        if (v != 0 && v != 1) pv_fail(P, &fp, "fresnel must be on or off");
                        f->reflection_fresnel = v != 0;
                        /* one value with fresnel: it is the maximum, the minimum is 0 */
                        if (!second && v != 0) f->reflection_min = rt_rgb(0, 0, 0);
                        break;
                    }
                    case K_falloff: f->reflection_falloff = (float)pv_float(P); break;
                    case K_exponent: {
                        pv_pos ep = P->tok.pos;
                        double e = pv_float(P);
                        if (e == 0) pv_fail(P, &ep, "reflection exponent 0");
                        f->reflection_exponent = (float)e;
                        break;
                    }
                    case K_metallic:
                        pv_next(P);
                        pv_unget(P);
                        f->reflection_metallic = pv_starts_expr(P, &P->tok) ? (float)pv_float(P) : 1.0f;
                        break;
                    default:
                        pv_expected(P, "fresnel, falloff, exponent, metallic or '}'");
                    }
                }
                pv_leave(P);
            } else if (pv_starts_colour(P, &P->tok)) {
                pv_unget(P);
                pv_colour(P, c, 0);    /* the old syntax: one colour, no falloff */
                f->reflection_min = f->reflection_max = pv_rgb(c);
                f->reflection_falloff = 1;
                f->reflection_fresnel = 0;
            } else pv_expected(P, "'{' or a colour after reflection");
            break;
        case K_reflection_exponent: {
            double e = pv_float(P);
            if (e == 0) pv_fail(P, &pos, "reflection exponent 0");
            f->reflection_exponent = (float)e;
            break;
        }
        case K_conserve_energy: f->conserve_energy = 1; break;
        case K_ior: F->has_ior = 1; F->ior = pv_float(P); break;
        case K_caustics:
            if (pv_float(P) != 0) pv_fail(P, &pos, "'caustics' is not supported by rt");
            break;
        case K_refraction:
            if (pv_float(P) != 1) pv_fail(P, &pos, "'refraction' other than 1 is not supported by rt");
            break;
        default:
            pv_expected(P, "a finish item or '}'");
        }
    }
    /* albedo: at the end of the block, with the final brilliance, phong_size and roughness */
    if (diffuse_albedo) f->diffuse *= (f->brilliance + 1) / 2;
    if (phong_albedo) f->phong *= (f->phong_size + 1) / 2;
    if (specular_albedo) {
        double e = f->roughness != 0 ? 1.0 / f->roughness : 0;
        f->specular = (float)(f->specular * (e + 2) / (4 * (2 - pow(2.0, -e / 2))));
    }
    pv_leave(P);
}

static pv_texture *pv_texture_new(pv_parser *P)
{
    pv_texture *T = (pv_texture *)pv_alloc(P, sizeof *T);
    *T = P->deftex;
    return T;
}

/* texture { ... }, modifying *T; P->tok is 'texture' */
static void pv_parse_texture(pv_parser *P, pv_texture *T)
{
    int first = 1;
    T->pos = P->tok.pos;
    pv_expect(P, '{');
    pv_enter(P);
    for (;;) {
        pv_next(P);
        if (P->tok.type == '}') break;
        if (P->tok.type == TK_IDENT) {
            pv_sym *e = pv_sym_find(P, P->tok.s, P->tok.len);
            if (first && e && e->type == S_TEXTURE) { *T = *(pv_texture *)e->ptr; first = 0; continue; }
            /* texture { PIGMENT_ID } and texture { FINISH_ID } are allowed, for old scenes */
            if (e && e->type == S_PIGMENT) { T->pig = *(pv_pigment *)e->ptr; first = 0; continue; }
            if (e && e->type == S_FINISH) { T->fin = *(pv_finish *)e->ptr; first = 0; continue; }
        }
        first = 0;
        if (P->tok.type == TK_KW) {
            if (P->tok.kw == K_pigment) { pv_parse_pigment(P, &T->pig); continue; }
            if (P->tok.kw == K_finish) { pv_parse_finish(P, &T->fin); continue; }
            if (pv_is_transform_kw(P->tok.kw)) {
                pv_mat t;
                pv_transform_op(P, P->tok.kw, t);
                pv_pigment_transform(&T->pig, t);
                continue;
            }
        }
        pv_expected(P, "pigment, finish, a transform or '}' in the texture");
    }
    pv_leave(P);
}

static pv_interior *pv_interior_new(pv_parser *P)
{
    pv_interior *I = (pv_interior *)pv_zalloc(P, sizeof *I);
    I->in = rt_material_default().interior;
    return I;
}

/* interior { ... }, modifying *I; P->tok is 'interior' */
static void pv_parse_interior(pv_parser *P, pv_interior *I)
{
    int first = 1;
    I->pos = P->tok.pos;
    pv_expect(P, '{');
    pv_enter(P);
    for (;;) {
        double c[5];
        pv_pos pos;
        pv_next(P);
        pos = P->tok.pos;
        if (P->tok.type == '}') break;
        if (first && P->tok.type == TK_IDENT) {
            pv_sym *e = pv_sym_find(P, P->tok.s, P->tok.len);
            if (e && e->type == S_INTERIOR) { *I = *(pv_interior *)e->ptr; I->pos = pos; first = 0; continue; }
        }
        first = 0;
        if (P->tok.type != TK_KW) pv_expected(P, "ior, fade_distance, fade_power, fade_color or '}'");
        switch (P->tok.kw) {
        case K_ior: I->in.ior = (float)pv_float(P); break;
        case K_fade_distance: I->in.fade_distance = (float)pv_float(P); break;
        case K_fade_power: I->in.fade_power = (float)pv_float(P); break;
        case K_fade_color: case K_fade_colour: pv_colour(P, c, 0); I->in.fade_color = pv_rgb(c); break;
        case K_caustics:
            if (pv_float(P) != 0) pv_fail(P, &pos, "'caustics' is not supported by rt");
            break;
        case K_dispersion:
            if (pv_float(P) != 1) pv_fail(P, &pos, "'dispersion' is not supported by rt");
            break;
        case K_dispersion_samples:
            pv_float(P);               /* only used with dispersion */
            break;
        default:
            pv_expected(P, "ior, fade_distance, fade_power, fade_color or '}'");
        }
    }
    pv_leave(P);
}

/* material { [ID] texture{} interior{} transforms }; P->tok is 'material' */
static void pv_parse_material(pv_parser *P, pv_material *M)
{
    int first = 1;
    pv_expect(P, '{');
    pv_enter(P);
    for (;;) {
        pv_next(P);
        if (P->tok.type == '}') break;
        if (first && P->tok.type == TK_IDENT) {
            pv_sym *e = pv_sym_find(P, P->tok.s, P->tok.len);
            if (e && e->type == S_MATERIAL) {
                pv_material *src = (pv_material *)e->ptr;
                M->tex = NULL; M->in = NULL;
                if (src->tex) { M->tex = pv_texture_new(P); *M->tex = *src->tex; }
                if (src->in) { M->in = pv_interior_new(P); *M->in = *src->in; }
                first = 0;
                continue;
            }
        }
        first = 0;
        if (P->tok.type == TK_KW) {
            if (P->tok.kw == K_texture) {
                if (M->tex) pv_fail(P, &P->tok.pos, "layered textures (a second texture) are not supported by rt");
                M->tex = pv_texture_new(P);
                pv_parse_texture(P, M->tex);
                continue;
            }
            if (P->tok.kw == K_interior) {
                if (!M->in) M->in = pv_interior_new(P);
                pv_parse_interior(P, M->in);
                continue;
            }
            if (pv_is_transform_kw(P->tok.kw)) {
                pv_mat t;
                pv_transform_op(P, P->tok.kw, t);
                if (M->tex) pv_pigment_transform(&M->tex->pig, t);
                continue;
            }
        }
        pv_expected(P, "texture, interior, a transform or '}' in the material");
    }
    pv_leave(P);
}

/* ---- objects ---- */
static pv_node *pv_node_new(pv_parser *P, int kind, const pv_pos *pos)
{
    pv_node *n = (pv_node *)pv_zalloc(P, sizeof *n);
    n->kind = kind;
    n->pos = *pos;
    pv_identity(n->m);
    n->prims = kind == N_LIGHT || kind == N_UNION ? 0 : 1;
    return n;
}

/* object { S }: a copy that can take its own transforms and textures (children and mesh
   data are shared: they are never changed after their object is complete) */
static pv_node *pv_node_copy(pv_parser *P, const pv_node *src)
{
    pv_node *n = (pv_node *)pv_alloc(P, sizeof *n);
    *n = *src;
    if (src->tex) { n->tex = pv_texture_new(P); *n->tex = *src->tex; }
    if (src->in) { n->in = pv_interior_new(P); *n->in = *src->in; }
    return n;
}

static void pv_node_transform(pv_node *n, pv_mat t)
{
    pv_compose(n->m, t, n->m);
    if (n->tex) pv_pigment_transform(&n->tex->pig, t);   /* textures move with the object */
}

static int pv_optional_bool(pv_parser *P)
{
    pv_next(P);
    pv_unget(P);
    return pv_starts_expr(P, &P->tok) ? pv_ftrue(pv_float(P)) : 1;
}

/* One object modifier at P->tok; 0 if P->tok is not one. */
static int pv_object_mod(pv_parser *P, pv_node *n)
{
    int kw;
    pv_pos pos = P->tok.pos;
    if (P->tok.type != TK_KW) {
        if (pv_starts_expr(P, &P->tok)) {
            double c[5];
            pv_unget(P);
            pv_colour(P, c, 1);
            pv_warn(P, &pos, "a colour outside a texture is ignored (as POV-Ray does)");
            return 1;
        }
        return 0;
    }
    kw = P->tok.kw;
    if (pv_is_transform_kw(kw)) {
        pv_mat t;
        pv_transform_op(P, kw, t);
        pv_node_transform(n, t);
        return 1;
    }
    switch (kw) {
    case K_pigment:
        if (!n->tex) n->tex = pv_texture_new(P);
        pv_parse_pigment(P, &n->tex->pig);
        return 1;
    case K_finish:
        if (!n->tex) n->tex = pv_texture_new(P);
        pv_parse_finish(P, &n->tex->fin);
        return 1;
    case K_texture:
        if (n->tex) pv_fail(P, &pos, "layered textures (a second texture) are not supported by rt");
        n->tex = pv_texture_new(P);
        pv_parse_texture(P, n->tex);
        return 1;
    case K_interior:
        if (!n->in) n->in = pv_interior_new(P);
        pv_parse_interior(P, n->in);
        return 1;
    case K_material: {
        pv_material m;
        m.tex = n->tex;
        m.in = n->in;
        pv_parse_material(P, &m);
        n->tex = m.tex;
        n->in = m.in;
        return 1;
    }
    case K_no_shadow:
        n->flags |= RT_OBJECT_NO_SHADOW;
        return 1;
    case K_hollow:                     /* only matters for media, which rt does not have */
    case K_no_radiosity:               /* only matters for radiosity, likewise */
        pv_optional_bool(P);
        return 1;
    case K_split_union:
    case K_hierarchy:                  /* bounding only: no effect on the image */
        if ((kw == K_split_union && n->kind != N_UNION) || (kw == K_hierarchy && n->kind != N_MESH && n->kind != N_UNION))
            pv_fail(P, &pos, "'%s' is not allowed in this object", pv_kw_name(kw));
        pv_optional_bool(P);
        return 1;
    case K_inverse:
        pv_fail(P, &pos, "'inverse' is not supported by rt");
    case K_color: case K_colour: case K_rgb: case K_rgbf: case K_rgbt: case K_rgbft:
    case K_red: case K_green: case K_blue: case K_filter: case K_transmit: {
        double c[5];
        pv_unget(P);
        pv_colour(P, c, 1);
        pv_warn(P, &pos, "a colour outside a texture is ignored (as POV-Ray does)");
        return 1;
    }
    }
    return 0;
}

/* Modifiers up to and including the closing '}'. */
static void pv_object_mods(pv_parser *P, pv_node *n, const char *what)
{
    for (;;) {
        pv_next(P);
        if (P->tok.type == '}') return;
        if (!pv_object_mod(P, n)) pv_expected(P, what);
    }
}

static pv_node *pv_object(pv_parser *P);
static int pv_is_pov_object(int kw);

static void pv_prims_add(pv_parser *P, const pv_pos *pos, size_t *acc, size_t n)
{
    if (n > P->opt.max_primitives || *acc > P->opt.max_primitives - n)
        pv_fail(P, pos, "the scene has more than %lu primitives", (unsigned long)P->opt.max_primitives);
    *acc += n;
}

static void pv_face_normal_f(const float *a, const float *b, const float *c, float *n)
{
    /* POV-Ray's mesh normal: (p3 - p1) x (p2 - p1), normalised */
    double u[3], v[3], w[3], l;
    int i;
    for (i = 0; i < 3; i++) { u[i] = (double)c[i] - a[i]; v[i] = (double)b[i] - a[i]; }
    w[0] = u[1] * v[2] - u[2] * v[1];
    w[1] = u[2] * v[0] - u[0] * v[2];
    w[2] = u[0] * v[1] - u[1] * v[0];
    l = pv_len3(w);
    for (i = 0; i < 3; i++) n[i] = l > 0 ? (float)(w[i] / l) : 0;
}

/* Builds mesh data from corners: positions by index, and per corner either a normal index
   (>= 0) or -1 for "flat" (the face normal). Vertices whose corners need different normals
   are duplicated, since rt.h keeps one normal per vertex. */
static pv_mesh *pv_mesh_build(pv_parser *P, const float *pos, size_t nv, const uint32_t *idx, size_t nt,
                              const float *nrm, const int32_t *nidx)
{
    pv_mesh *M = (pv_mesh *)pv_zalloc(P, sizeof *M);
    size_t t, cap, out;
    int32_t *owner;
    M->nt = nt;
    M->idx = (uint32_t *)pv_alloc(P, 3 * nt * sizeof(uint32_t));
    if (!nidx) {
        M->nv = nv;
        M->pos = (float *)pv_alloc(P, 3 * nv * sizeof(float));
        memcpy(M->pos, pos, 3 * nv * sizeof(float));
        memcpy(M->idx, idx, 3 * nt * sizeof(uint32_t));
        return M;
    }
    cap = nv + 3 * nt;
    M->pos = (float *)pv_alloc(P, 3 * cap * sizeof(float));
    M->nrm = (float *)pv_alloc(P, 3 * cap * sizeof(float));
    owner = (int32_t *)pv_alloc(P, cap * sizeof(int32_t));
    memcpy(M->pos, pos, 3 * nv * sizeof(float));
    for (t = 0; t < nv; t++) owner[t] = INT32_MIN;
    out = nv;
    for (t = 0; t < nt; t++) {
        float fn[3];
        int k, flat = nidx[3 * t] < 0;
        if (flat) pv_face_normal_f(pos + 3 * idx[3 * t], pos + 3 * idx[3 * t + 1], pos + 3 * idx[3 * t + 2], fn);
        for (k = 0; k < 3; k++) {
            uint32_t v = idx[3 * t + k];
            int32_t id = flat ? -1 - (int32_t)(t & 0x3fffffff) : nidx[3 * t + k];
            const float *n = flat ? fn : nrm + 3 * (size_t)id;
            if (owner[v] == INT32_MIN) {
                owner[v] = id;
                memcpy(M->nrm + 3 * (size_t)v, n, 3 * sizeof(float));
            } else if (owner[v] != id && memcmp(M->nrm + 3 * (size_t)v, n, 3 * sizeof(float)) != 0) {
                memcpy(M->pos + 3 * out, pos + 3 * (size_t)v, 3 * sizeof(float));
                memcpy(M->nrm + 3 * out, n, 3 * sizeof(float));
                owner[out] = id;
                v = (uint32_t)out++;
            }
            M->idx[3 * t + k] = v;
        }
    }
    for (t = 0; t < nv; t++)           /* vertices no triangle uses */
        if (owner[t] == INT32_MIN) { M->nrm[3 * t] = 1; M->nrm[3 * t + 1] = 0; M->nrm[3 * t + 2] = 0; }
    pv_free(P, owner);
    M->nv = out;
    return M;
}

/* Two normals that POV-Ray takes as equal (then the triangle is flat). */
static int pv_same_normals(const float *a, const float *b, const float *c)
{
    double d1 = 0, d2 = 0;
    int i;
    for (i = 0; i < 3; i++) {
        d1 += ((double)a[i] - b[i]) * ((double)a[i] - b[i]);
        d2 += ((double)a[i] - c[i]) * ((double)a[i] - c[i]);
    }
    return !(d1 > PV_EPS) && !(d2 > PV_EPS);
}

static void pv_normalize_f(float *n, const double v[3])
{
    double l = pv_len3(v);
    int i;
    if (!(l > 0) || !isfinite(l)) { n[0] = 1; n[1] = 0; n[2] = 0; return; }
    for (i = 0; i < 3; i++) n[i] = (float)(v[i] / l);
}

/* mesh { triangle{} smooth_triangle{} ... mods } */
static pv_node *pv_parse_mesh(pv_parser *P, const pv_pos *pos)
{
    pv_node *n = pv_node_new(P, N_MESH, pos);
    float *vp = NULL, *vn = NULL;
    uint32_t *idx = NULL;
    int32_t *nidx = NULL;
    size_t nt = 0, cap_p = 0, cap_n = 0, cap_i = 0, cap_ni = 0;
    int smooth = 0;
    pv_expect(P, '{');
    pv_enter(P);
    for (;;) {
        int kw, k;
        double p[3][3], nn[3][3];
        pv_next(P);
        if (P->tok.type != TK_KW || (P->tok.kw != K_triangle && P->tok.kw != K_smooth_triangle)) break;
        kw = P->tok.kw;
        pv_expect(P, '{');
        for (k = 0; k < 3; k++) {
            if (k) pv_comma(P);
            pv_vector(P, p[k]);
            if (kw == K_smooth_triangle) { pv_comma(P); pv_vector(P, nn[k]); }
        }
        pv_next(P);
        if (P->tok.type == TK_KW && P->tok.kw == K_texture)
            pv_fail(P, &P->tok.pos, "a texture per mesh triangle is not supported by rt");
        if (P->tok.type != '}') pv_expected(P, "'}' after the triangle's corners");
        pv_grow(P, (void **)&vp, &cap_p, 9 * nt + 8, sizeof(float));
        pv_grow(P, (void **)&vn, &cap_n, 9 * nt + 8, sizeof(float));
        pv_grow(P, (void **)&idx, &cap_i, 3 * nt + 2, sizeof(uint32_t));
        pv_grow(P, (void **)&nidx, &cap_ni, 3 * nt + 2, sizeof(int32_t));
        for (k = 0; k < 3; k++) {
            int i;
            for (i = 0; i < 3; i++) vp[9 * nt + 3 * k + i] = (float)p[k][i];
            if (kw == K_smooth_triangle) pv_normalize_f(vn + 9 * nt + 3 * k, nn[k]);
            idx[3 * nt + k] = (uint32_t)(3 * nt + (size_t)k);
            nidx[3 * nt + k] = (int32_t)(3 * nt + (size_t)k);
        }
        if (kw != K_smooth_triangle || pv_same_normals(vn + 9 * nt, vn + 9 * nt + 3, vn + 9 * nt + 6))
            nidx[3 * nt] = nidx[3 * nt + 1] = nidx[3 * nt + 2] = -1;
        else smooth = 1;
        if (3 * nt + 3 > 0x7fffffff) pv_fail(P, pos, "mesh with too many triangles");
        nt++;
    }
    if (nt == 0) pv_fail(P, pos, "mesh without triangles");
    pv_unget(P);
    n->mesh = pv_mesh_build(P, vp, 3 * nt, idx, nt, vn, smooth ? nidx : NULL);
    pv_free(P, vp); pv_free(P, vn); pv_free(P, idx); pv_free(P, nidx);
    n->prims = nt;
    pv_object_mods(P, n, "an object modifier or '}' in the mesh");
    pv_leave(P);
    return n;
}

static size_t pv_count(pv_parser *P, const char *what, size_t limit)
{
    pv_pos pos;
    double c;
    pv_next(P);
    pos = P->tok.pos;
    pv_unget(P);
    c = pv_float(P);
    pv_comma(P);
    if (!(c >= 0 && c <= (double)limit) || c != floor(c))
        pv_fail(P, &pos, "%s count %g is not a whole number from 0 to %lu", what, c, (unsigned long)limit);
    return (size_t)c;
}

/* A first guess at an array size: never more than the rest of the file could hold. */
static size_t pv_reserve(pv_parser *P, size_t n, size_t min_bytes)
{
    pv_src *S = P->src[P->nsrc - 1];
    size_t left = (size_t)(S->end - S->p) / min_bytes + 1;
    return n < left ? n : left;
}

static void pv_indices(pv_parser *P, size_t n, size_t limit, uint32_t **out, const char *what)
{
    size_t i, cap = pv_reserve(P, n, 6) * 3;
    uint32_t *a = (uint32_t *)pv_alloc(P, (cap ? cap : 1) * sizeof(uint32_t));
    for (i = 0; i < n; i++) {
        double v[3];
        int k;
        pv_pos pos;
        pv_next(P);
        pos = P->tok.pos;
        pv_unget(P);
        pv_vector(P, v);
        pv_comma(P);
        pv_next(P);
        pv_unget(P);
        if (P->tok.type == TK_NUM)
            pv_fail(P, &P->tok.pos, "a texture index in %s needs texture_list, which is not supported by rt", what);
        if (3 * i + 3 > cap) pv_grow(P, (void **)&a, &cap, 3 * i + 2, sizeof(uint32_t));
        for (k = 0; k < 3; k++) {
            double t = trunc(v[k]);
            if (!(t >= 0 && t < (double)limit))
                pv_fail(P, &pos, "%s index %g out of range (0 to %lu)", what, v[k], (unsigned long)(limit ? limit - 1 : 0));
            a[3 * i + k] = (uint32_t)t;
        }
    }
    *out = a;
}

static float *pv_vectors(pv_parser *P, size_t n, int normalize)
{
    size_t i, cap = pv_reserve(P, n, 6) * 3;
    float *a = (float *)pv_alloc(P, (cap ? cap : 1) * sizeof(float));
    for (i = 0; i < n; i++) {
        double v[3];
        pv_pos pos;
        pv_next(P);
        pos = P->tok.pos;
        pv_unget(P);
        pv_vector(P, v);
        pv_comma(P);
        if (3 * i + 3 > cap) pv_grow(P, (void **)&a, &cap, 3 * i + 2, sizeof(float));
        if (normalize) {
            if (!(pv_len3(v) > 0)) pv_warn(P, &pos, "zero normal in mesh2 changed to <1,0,0>");
            pv_normalize_f(a + 3 * i, v);
        } else {
            a[3 * i] = (float)v[0]; a[3 * i + 1] = (float)v[1]; a[3 * i + 2] = (float)v[2];
        }
    }
    return a;
}

/* mesh2 { vertex_vectors{} [normal_vectors{}] face_indices{} [normal_indices{}] mods } */
static pv_node *pv_parse_mesh2(pv_parser *P, const pv_pos *pos)
{
    pv_node *n = pv_node_new(P, N_MESH, pos);
    float *vp = NULL, *vn = NULL;
    uint32_t *idx = NULL, *ni = NULL;
    int32_t *nidx = NULL;
    size_t nv = 0, nn = 0, nt = 0, t;
    int have_v = 0, have_f = 0, have_ni = 0, smooth = 0;
    const size_t limit = 0x7fffffff / 3;
    pv_expect(P, '{');
    pv_enter(P);
    for (;;) {
        pv_pos bp;
        int kw;
        pv_next(P);
        bp = P->tok.pos;
        if (P->tok.type != TK_KW) break;
        kw = P->tok.kw;
        if (kw != K_vertex_vectors && kw != K_normal_vectors && kw != K_face_indices && kw != K_normal_indices) break;
        pv_expect(P, '{');
        switch (kw) {
        case K_vertex_vectors:
            if (have_f) pv_fail(P, &bp, "vertex_vectors after face_indices");
            nv = pv_count(P, "vertex_vectors", limit);
            if (nv == 0) pv_fail(P, &bp, "mesh2 without vertices");
            vp = pv_vectors(P, nv, 0);
            have_v = 1;
            break;
        case K_normal_vectors:
            if (have_f) pv_fail(P, &bp, "normal_vectors after face_indices");
            nn = pv_count(P, "normal_vectors", limit);
            vn = pv_vectors(P, nn, 1);
            break;
        case K_face_indices:
            if (!have_v) pv_fail(P, &bp, "face_indices before vertex_vectors");
            if (have_f) pv_fail(P, &bp, "a second face_indices");
            nt = pv_count(P, "face_indices", limit);
            if (nt == 0) pv_fail(P, &bp, "mesh2 without triangles");
            pv_indices(P, nt, nv, &idx, "face");
            have_f = 1;
            break;
        case K_normal_indices:
            if (!have_f) pv_fail(P, &bp, "normal_indices before face_indices");
            if (have_ni) pv_fail(P, &bp, "a second normal_indices");
            if (pv_count(P, "normal_indices", limit) != nt)
                pv_fail(P, &bp, "normal_indices must have as many entries as face_indices (%lu)", (unsigned long)nt);
            pv_indices(P, nt, nn, &ni, "normal");
            have_ni = 1;
            break;
        }
        pv_expect(P, '}');
    }
    if (P->tok.type == TK_KW && P->tok.kw >= K_UNSUPPORTED) pv_expected(P, "");
    pv_unget(P);
    if (!have_v) pv_fail(P, pos, "mesh2 without vertex_vectors");
    if (!have_f) pv_fail(P, pos, "mesh2 without face_indices");
    if (nn > 0) {
        if (!have_ni) {
            if (nn != nv) pv_fail(P, pos, "mesh2 has normal_vectors but no normal_indices, and not one normal per vertex");
            ni = idx;
        }
        nidx = (int32_t *)pv_alloc(P, 3 * nt * sizeof(int32_t));
        for (t = 0; t < nt; t++) {
            const uint32_t *q = ni + 3 * t;
            if (pv_same_normals(vn + 3 * q[0], vn + 3 * q[1], vn + 3 * q[2])) {
                nidx[3 * t] = nidx[3 * t + 1] = nidx[3 * t + 2] = -1;
            } else {
                nidx[3 * t] = (int32_t)q[0]; nidx[3 * t + 1] = (int32_t)q[1]; nidx[3 * t + 2] = (int32_t)q[2];
                smooth = 1;
            }
        }
    }
    n->mesh = pv_mesh_build(P, vp, nv, idx, nt, vn, smooth ? nidx : NULL);
    if (ni && ni != idx) pv_free(P, ni);
    pv_free(P, vp); pv_free(P, vn); pv_free(P, idx); pv_free(P, nidx);
    n->prims = nt;
    pv_object_mods(P, n, "an object modifier or '}' in the mesh2");
    pv_leave(P);
    return n;
}

static pv_node *pv_parse_light(pv_parser *P, const pv_pos *pos)
{
    pv_node *n = pv_node_new(P, N_LIGHT, pos);
    double c[5];
    n->light = rt_light_default();
    pv_expect(P, '{');
    pv_enter(P);
    pv_vector(P, n->g);
    pv_comma(P);
    pv_colour(P, c, 0);                /* as POV-Ray: no colour at all is black */
    n->light.color = pv_rgb(c);
    for (;;) {
        pv_next(P);
        if (P->tok.type == '}') break;
        if (pv_starts_colour(P, &P->tok)) {
            pv_unget(P);
            pv_colour(P, c, 0);
            n->light.color = pv_rgb(c);
            continue;
        }
        if (P->tok.type == TK_KW) {
            int kw = P->tok.kw;
            pv_pos kp = P->tok.pos;
            if (pv_is_transform_kw(kw)) {
                pv_mat t;
                pv_transform_op(P, kw, t);
                pv_compose(n->m, t, n->m);
                continue;
            }
            if (kw == K_fade_distance) { n->light.fade_distance = (float)pv_float(P); continue; }
            if (kw == K_fade_power) { n->light.fade_power = (float)pv_float(P); continue; }
            if (kw == K_shadowless) { n->light.shadowless = 1; continue; }
            if (kw == K_cylinder) pv_fail(P, &kp, "'cylinder' light sources are not supported by rt");
        }
        pv_expected(P, "a light_source item or '}'");
    }
    if (n->light.fade_power > 0 && n->light.fade_distance < 0)
        pv_fail(P, pos, "a negative fade_distance is not supported by rt");
    pv_leave(P);
    return n;
}

/* The body of an object keyword at P->tok; NULL if P->tok does not start an object. */
static pv_node *pv_object(pv_parser *P)
{
    pv_pos pos = P->tok.pos;
    pv_node *n = NULL;
    int k;
    if (P->tok.type != TK_KW) return NULL;
    switch (P->tok.kw) {
    case K_sphere:
        n = pv_node_new(P, N_SPHERE, &pos);
        pv_expect(P, '{');
        pv_enter(P);
        pv_vector(P, n->g);
        pv_comma(P);
        n->g[3] = pv_float(P);
        pv_object_mods(P, n, "an object modifier or '}' in the sphere");
        break;
    case K_plane:
        n = pv_node_new(P, N_PLANE, &pos);
        pv_expect(P, '{');
        pv_enter(P);
        pv_vector(P, n->g);
        pv_comma(P);
        n->g[3] = pv_float(P);
        pv_object_mods(P, n, "an object modifier or '}' in the plane");
        break;
    case K_triangle:
        n = pv_node_new(P, N_TRIANGLE, &pos);
        pv_expect(P, '{');
        pv_enter(P);
        for (k = 0; k < 3; k++) {
            if (k) pv_comma(P);
            pv_vector(P, n->g + 3 * k);
        }
        pv_object_mods(P, n, "an object modifier or '}' in the triangle");
        break;
    case K_smooth_triangle:
        n = pv_node_new(P, N_SMOOTH, &pos);
        pv_expect(P, '{');
        pv_enter(P);
        for (k = 0; k < 3; k++) {
            if (k) pv_comma(P);
            pv_vector(P, n->g + 3 * k);
            pv_comma(P);
            pv_vector(P, n->g + 9 + 3 * k);
        }
        pv_object_mods(P, n, "an object modifier or '}' in the smooth_triangle");
        break;
    case K_mesh:
        return pv_parse_mesh(P, &pos);
    case K_mesh2:
        return pv_parse_mesh2(P, &pos);
    case K_light_source:
        return pv_parse_light(P, &pos);
    case K_union: {
        size_t cap = 0;
        n = pv_node_new(P, N_UNION, &pos);
        pv_expect(P, '{');
        pv_enter(P);
        for (;;) {
            pv_node *kid;
            pv_next(P);
            kid = pv_object(P);
            if (!kid) break;
            pv_prims_add(P, &kid->pos, &n->prims, kid->prims);
            if (kid->depth >= n->depth) n->depth = kid->depth + 1;
            if (n->depth > 1000) pv_fail(P, &pos, "unions nested more than 1000 deep");
            pv_grow(P, (void **)&n->kids, &cap, n->nkids, sizeof *n->kids);
            n->kids[n->nkids++] = kid;
        }
        pv_unget(P);
        pv_object_mods(P, n, "an object, an object modifier or '}' in the union");
        break;
    }
    case K_object: {
        pv_node *src = NULL;
        pv_expect(P, '{');
        pv_enter(P);
        pv_next(P);
        if (P->tok.type == TK_IDENT) {
            pv_sym *e = pv_sym_find(P, P->tok.s, P->tok.len);
            if (e && e->type == S_OBJECT) src = (pv_node *)e->ptr;
        } else src = pv_object(P);
        if (!src) pv_expected(P, "an object identifier or an object");
        n = pv_node_copy(P, src);
        if (n->kind == N_LIGHT) {
            for (;;) {                 /* a light keeps to the modifiers a light has */
                pv_next(P);
                if (P->tok.type == '}') break;
                if (P->tok.type == TK_KW && pv_is_transform_kw(P->tok.kw)) {
                    pv_mat t;
                    pv_transform_op(P, P->tok.kw, t);
                    pv_compose(n->m, t, n->m);
                    continue;
                }
                pv_expected(P, "a transform or '}'");
            }
        } else pv_object_mods(P, n, "an object modifier or '}' in the object");
        break;
    }
    default:
        if (pv_is_pov_object(P->tok.kw)) pv_fail(P, &pos, "'%s' is not supported by rt", pv_kw_name(P->tok.kw));
        return NULL;
    }
    pv_leave(P);
    return n;
}

/* Object keywords of POV-Ray that rt does not have (for a clearer message). */
static int pv_is_pov_object(int kw)
{
    static const char *const names[] = {
        "bicubic_patch", "blob", "box", "cone", "cubic", "difference", "disc", "height_field",
        "intersection", "isosurface", "julia_fractal", "lathe", "light_group", "merge", "ovus",
        "parametric", "poly", "polygon", "polynomial", "prism", "quadric", "quartic", "sor",
        "sphere_sweep", "superellipsoid", "text", "torus"
    };
    size_t i;
    if (kw == K_cylinder) return 1;
    for (i = 0; i < sizeof names / sizeof *names; i++)
        if (strcmp(pv_kw_name(kw), names[i]) == 0) return 1;
    return 0;
}

/* ---- camera, global settings, background ---- */
static void pv_parse_camera(pv_parser *P)
{
    pv_camera C;
    pv_pos pos = P->tok.pos, angle_pos = pos;
    memset(&C, 0, sizeof C);
    C.pos = pos;
    pv_identity(C.m);
    pv_expect(P, '{');
    pv_enter(P);
    for (;;) {
        double v[3];
        pv_pos kp;
        int kw;
        pv_next(P);
        kp = P->tok.pos;
        if (P->tok.type == '}') break;
        if (P->tok.type != TK_KW) pv_expected(P, "a camera item or '}'");
        kw = P->tok.kw;
        if (pv_is_transform_kw(kw)) {
            pv_mat t;
            pv_transform_op(P, kw, t);
            pv_compose(C.m, t, C.m);
            continue;
        }
        switch (kw) {
        case K_perspective: C.d.type = RT_CAMERA_PERSPECTIVE; break;
        case K_orthographic: C.d.type = RT_CAMERA_ORTHOGRAPHIC; break;
        case K_fisheye: C.d.type = RT_CAMERA_FISHEYE; break;
        case K_ultra_wide_angle: C.d.type = RT_CAMERA_ULTRA_WIDE_ANGLE; break;
        case K_omnimax: C.d.type = RT_CAMERA_OMNIMAX; break;
        case K_panoramic: C.d.type = RT_CAMERA_PANORAMIC; break;
        case K_spherical: C.d.type = RT_CAMERA_SPHERICAL; break;
        case K_cylinder: {
            double k = pv_float(P);
            if (k != 1 && k != 2 && k != 3 && k != 4) pv_fail(P, &kp, "cylinder camera type %g is not 1, 2, 3 or 4", k);
            C.d.type = k == 1 ? RT_CAMERA_CYLINDER_1 : k == 2 ? RT_CAMERA_CYLINDER_2
                     : k == 3 ? RT_CAMERA_CYLINDER_3 : RT_CAMERA_CYLINDER_4;
            break;
        }
        case K_location: pv_vector(P, v); C.d.location = rt_vec(v[0], v[1], v[2]); break;
        case K_look_at: pv_vector(P, v); C.d.look_at = rt_vec(v[0], v[1], v[2]); C.d.has_look_at = 1; break;
        case K_right: case K_up: case K_direction: case K_sky:
            pv_vector(P, v);
            if (v[0] == 0 && v[1] == 0 && v[2] == 0) pv_fail(P, &kp, "camera %s is a zero vector", pv_kw_name(kw));
            if (kw == K_right) C.d.right = rt_vec(v[0], v[1], v[2]);
            else if (kw == K_up) C.d.up = rt_vec(v[0], v[1], v[2]);
            else if (kw == K_direction) C.d.direction = rt_vec(v[0], v[1], v[2]);
            else C.d.sky = rt_vec(v[0], v[1], v[2]);
            break;
        case K_angle:
            angle_pos = kp;
            C.d.angle = pv_float(P);
            if (!(C.d.angle > 0)) pv_fail(P, &kp, "camera angle must be greater than 0");
            C.d.angle_v = 0;
            if (C.d.type == RT_CAMERA_SPHERICAL) {   /* angle H [, V] */
                pv_comma(P);
                pv_next(P);
                pv_unget(P);
                if (pv_starts_expr(P, &P->tok)) {
                    C.d.angle_v = pv_float(P);
                    if (!(C.d.angle_v > 0)) pv_fail(P, &kp, "camera angle must be greater than 0");
                }
            }
            break;
        default:
            pv_expected(P, "a camera item or '}'");
        }
    }
    if ((C.d.type == RT_CAMERA_PERSPECTIVE || C.d.type == RT_CAMERA_ORTHOGRAPHIC) && C.d.angle >= 180)
        pv_fail(P, &angle_pos, "camera angle must be less than 180 degrees");
    pv_leave(P);
    P->cam = C;
}

static void pv_global_settings(pv_parser *P)
{
    pv_expect(P, '{');
    pv_enter(P);
    for (;;) {
        double c[5], v;
        pv_pos kp;
        pv_next(P);
        kp = P->tok.pos;
        if (P->tok.type == '}') break;
        if (P->tok.type != TK_KW) pv_expected(P, "a global setting or '}'");
        switch (P->tok.kw) {
        case K_assumed_gamma:
            v = pv_float(P);
            if (!(v > 0) || !isfinite(v)) pv_fail(P, &kp, "assumed_gamma must be greater than 0");
            P->has_gamma = 1;
            P->gamma = v;
            break;
        case K_max_trace_level:
            v = pv_float(P);
            if (v != v) pv_fail(P, &kp, "max_trace_level is not a number");
            P->g.max_trace_level = v < 1 ? 1 : v > 256 ? 256 : (int)v;   /* clamped as POV-Ray */
            break;
        case K_adc_bailout:
            v = pv_float(P);
            if (!(v <= 1)) pv_fail(P, &kp, "adc_bailout above 1 is not supported by rt");
            P->g.adc_bailout = v < 0 ? 0 : (float)v;
            break;
        case K_ambient_light:
            pv_colour(P, c, 0);
            P->g.ambient_light = pv_rgb(c);
            break;
        default:
            pv_expected(P, "assumed_gamma, max_trace_level, adc_bailout, ambient_light or '}'");
        }
    }
    pv_leave(P);
}

static double pv_effective_version(const pv_parser *P) { return P->version_set ? P->version : 3.62; }

static void pv_background(pv_parser *P)
{
    double c[5];
    pv_expect(P, '{');
    pv_colour(P, c, 1);
    pv_expect(P, '}');
    if (pv_effective_version(P) < 3.7 - 1e-9) {
        /* 3.6 scenes: filter and transmit are dropped */
    } else if (!P->opt.output_alpha) {
        int i;                         /* 3.7: composed over black */
        for (i = 0; i < 3; i++) c[i] *= 1 - c[4];
    }
    P->g.background = pv_rgb(c);
}

/* ---- directives ---- */
static double pv_cond_param(pv_parser *P)
{
    pv_val r;
    pv_pos pos;
    int ok = P->ok_decl;
    pv_expect(P, '(');
    pos = P->tok.pos;
    P->ok_decl = 0;
    pv_express(P, &r);
    if (r.n != 1) pv_fail(P, &pos, "the condition must be a float, not a vector");
    pv_expect(P, ')');
    P->ok_decl = ok;
    return r.v[0];
}

static int pv_defined_param(pv_parser *P)
{
    int d;
    pv_expect(P, '(');
    pv_next(P);
    if (P->tok.type == TK_IDENT) d = pv_sym_find(P, P->tok.s, P->tok.len) != NULL;
    else if (P->tok.type == TK_KW) d = 1;
    else pv_expected(P, "an identifier");
    pv_expect(P, ')');
    return d;
}

/* Skips source text up to the #end that closes the current block (to_end), or also to a
   #else or #elseif at the same level. Returns the directive that stopped it. */
static int pv_skip(pv_parser *P, int to_end, const pv_pos *start, const char *what)
{
    int depth = 0;
    P->skipping = 1;
    for (;;) {
        pv_tok t;
        pv_lex(P, &t);
        if (t.type == TK_EOF) {
            P->skipping = 0;
            pv_fail(P, start, "this %s has no #end", what);
        }
        if (t.type != TK_DIR) continue;
        switch (t.kw) {
        case D_if: case D_ifdef: case D_ifndef: case D_while: case D_for: case D_switch: case D_macro:
            depth++;
            break;
        case D_end:
            if (depth == 0) { P->skipping = 0; P->tok = t; return D_end; }
            depth--;
            break;
        case D_else: case D_elseif:
            if (depth == 0 && !to_end) { P->skipping = 0; P->tok = t; return t.kw; }
            break;
        }
    }
}

static void pv_cond_push(pv_parser *P, const pv_pos *pos)
{
    if (P->ncond >= PV_MAX_COND) pv_fail(P, pos, "#if nested more than %d deep", PV_MAX_COND);
    P->cond[P->ncond].pos = *pos;
    P->cond[P->ncond].nsrc = P->nsrc;
    P->ncond++;
}

static void pv_cond_enter(pv_parser *P, const pv_pos *pos, int truth)
{
    for (;;) {
        int k;
        if (truth) { pv_cond_push(P, pos); return; }
        k = pv_skip(P, 0, pos, "#if");
        if (k == D_end) return;
        if (k == D_else) { truth = 1; continue; }
        truth = pv_ftrue(pv_cond_param(P));
    }
}

static int pv_rvalue(pv_parser *P, pv_sym *out);

static void pv_declare(pv_parser *P, int local)
{
    pv_sym tmp, *e;
    char *name;
    size_t len;
    int scope = local ? P->nsrc - 1 : 0;
    pv_next(P);
    if (P->tok.type == TK_KW && strcmp(pv_kw_name(P->tok.kw), "deprecated") == 0) {
        /* #declare deprecated [once] "message" Name = ...: POV-Ray warns when Name is used */
        pv_next(P);
        if (!(P->tok.type == TK_KW && strcmp(pv_kw_name(P->tok.kw), "once") == 0)) pv_unget(P);
        pv_string(P);
        pv_next(P);
    }
    if (P->tok.type == TK_KW)
        pv_fail(P, &P->tok.pos, "'%s' is a reserved word and cannot be declared", pv_kw_name(P->tok.kw));
    if (P->tok.type != TK_IDENT) pv_expected(P, "an identifier");
    len = P->tok.len;
    name = pv_strndup(P, P->tok.s, len);
    pv_next(P);
    if (P->tok.type == '[') pv_fail(P, &P->tok.pos, "arrays are not supported by rt");
    if (P->tok.type != '=') pv_expected(P, "'='");
    P->ok_decl = 0;
    memset(&tmp, 0, sizeof tmp);
    pv_rvalue(P, &tmp);
    e = pv_sym_define(P, name, len, scope);
    e->type = tmp.type;
    e->num = tmp.num;
    e->ptr = tmp.ptr;
    if (tmp.type == S_NUM) {
        pv_next(P);
        if (P->tok.type != ';') {
            if (P->version >= 3.5) pv_expected(P, "';' after the value of a #declare");
            pv_unget(P);
        }
    } else pv_optional_semicolon(P);
    P->ok_decl = 1;
}

static int pv_rvalue(pv_parser *P, pv_sym *out)
{
    pv_next(P);
    if (P->tok.type == TK_IDENT) {
        pv_sym *e = pv_sym_find(P, P->tok.s, P->tok.len);
        if (e && e->type != S_NUM) {
            if (e->type == S_MACRO) pv_fail(P, &P->tok.pos, "macro '%s' cannot be run: #macro is not supported by rt", e->name);
            out->type = e->type;
            out->ptr = e->ptr;
            return out->type;
        }
    }
    if (P->tok.type == TK_STR || (P->tok.type == TK_KW && P->tok.kw == K_concat)) {
        pv_unget(P);
        out->type = S_STR;
        out->ptr = pv_string(P);
        return S_STR;
    }
    if (P->tok.type == TK_KW && pv_is_colour_kw(P->tok.kw)) {
        pv_unget(P);
        out->type = S_NUM;
        out->num.n = 5;
        pv_colour(P, out->num.v, 1);
        return S_NUM;
    }
    if (pv_starts_expr(P, &P->tok)) {
        pv_unget(P);
        out->type = S_NUM;
        pv_relfactor(P, &out->num);
        return S_NUM;
    }
    if (P->tok.type == TK_KW) {
        pv_pos pos = P->tok.pos;
        switch (P->tok.kw) {
        case K_pigment: {
            pv_pigment *pg = (pv_pigment *)pv_alloc(P, sizeof *pg);
            *pg = P->deftex.pig;       /* as POV-Ray: from the #default pigment */
            pv_parse_pigment(P, pg);
            out->type = S_PIGMENT; out->ptr = pg;
            return out->type;
        }
        case K_finish: {
            pv_finish *f = (pv_finish *)pv_alloc(P, sizeof *f);
            *f = P->deftex.fin;        /* as POV-Ray: from the #default finish */
            pv_parse_finish(P, f);
            out->type = S_FINISH; out->ptr = f;
            return out->type;
        }
        case K_texture: {
            pv_texture *t = pv_texture_new(P);
            pv_parse_texture(P, t);
            out->type = S_TEXTURE; out->ptr = t;
            return out->type;
        }
        case K_interior: {
            pv_interior *in = pv_interior_new(P);
            pv_parse_interior(P, in);
            out->type = S_INTERIOR; out->ptr = in;
            return out->type;
        }
        case K_material: {
            pv_material *m = (pv_material *)pv_zalloc(P, sizeof *m);
            pv_parse_material(P, m);
            out->type = S_MATERIAL; out->ptr = m;
            return out->type;
        }
        case K_transform: {
            double (*m)[4] = (double (*)[4])pv_alloc(P, sizeof(pv_mat));
            pv_transform_op(P, K_transform, m);
            out->type = S_TRANSFORM; out->ptr = m;
            return out->type;
        }
        case K_camera:
            pv_fail(P, &pos, "camera identifiers are not supported by rt");
        default: {
            pv_node *n = pv_object(P);
            if (n) { out->type = S_OBJECT; out->ptr = n; return out->type; }
        }
        }
    }
    pv_expected(P, "a value (a number, vector, colour, pigment, finish, texture, interior, material, transform or object)");
}

static void pv_default(pv_parser *P)
{
    pv_expect(P, '{');
    pv_enter(P);
    for (;;) {
        pv_next(P);
        if (P->tok.type == '}') break;
        if (P->tok.type == TK_KW && P->tok.kw == K_texture) { pv_parse_texture(P, &P->deftex); continue; }
        if (P->tok.type == TK_KW && P->tok.kw == K_pigment) { pv_parse_pigment(P, &P->deftex.pig); continue; }
        if (P->tok.type == TK_KW && P->tok.kw == K_finish) { pv_parse_finish(P, &P->deftex.fin); continue; }
        pv_expected(P, "texture, pigment, finish or '}' in #default");
    }
    pv_leave(P);
}

static void pv_directive(pv_parser *P)
{
    pv_tok d = P->tok;
    const char *name = pv_directive_names[d.kw];
    switch (d.kw) {
    case D_if: case D_ifdef: case D_ifndef:
        pv_cond_enter(P, &d.pos, d.kw == D_if ? pv_ftrue(pv_cond_param(P))
                                 : d.kw == D_ifdef ? pv_defined_param(P) : !pv_defined_param(P));
        return;
    case D_else: case D_elseif:
        if (P->ncond == 0 || P->cond[P->ncond - 1].nsrc != P->nsrc)
            pv_fail(P, &d.pos, "#%s without #if", name);
        pv_skip(P, 1, &P->cond[P->ncond - 1].pos, "#if");
        P->ncond--;
        return;
    case D_end:
        if (P->ncond == 0 || P->cond[P->ncond - 1].nsrc != P->nsrc) pv_fail(P, &d.pos, "#end without #if");
        P->ncond--;
        return;
    case D_while: case D_for: case D_switch: case D_case: case D_range: case D_break:
    case D_fopen: case D_fclose: case D_read: case D_write: case D_render: case D_statistics:
        pv_fail(P, &d.pos, "'#%s' is not supported by rt", name);
    }
    if (!P->ok_decl) pv_fail(P, &d.pos, "#%s is not allowed inside an expression", name);
    switch (d.kw) {
    case D_declare: case D_local:
        pv_declare(P, d.kw == D_local);
        return;
    case D_undef: {
        pv_sym *e;
        pv_next(P);
        if (P->tok.type != TK_IDENT) pv_expected(P, "an identifier");
        e = pv_sym_find(P, P->tok.s, P->tok.len);
        if (e) pv_sym_unlink(P, e);
        else pv_warn(P, &P->tok.pos, "#undef of '%.*s', which is not declared", (int)P->tok.len, P->tok.s);
        return;
    }
    case D_include: {
        char *file;
        P->ok_decl = 0;
        file = pv_string(P);
        P->ok_decl = 1;
        pv_include(P, &d.pos, file);
        return;
    }
    case D_version: {
        double v = pv_float(P);       /* a directive may follow when ';' is missing */
        if (!(v >= 1 && v <= 3.71))
            pv_fail(P, &d.pos, "#version %g: rt reads scenes for POV-Ray 1.0 to 3.7", v);
        P->version = v;
        P->version_set = 1;
        if (!pv_is(P, ';')) pv_warn(P, &d.pos, "#version without ';'");
        return;
    }
    case D_macro: {
        pv_sym *e;
        pv_next(P);
        if (P->tok.type != TK_IDENT) pv_expected(P, "the name of the macro");
        e = pv_sym_define(P, P->tok.s, P->tok.len, 0);
        e->type = S_MACRO;
        pv_skip(P, 1, &d.pos, "#macro");
        return;
    }
    case D_default:
        pv_default(P);
        return;
    case D_debug: case D_warning: case D_error: {
        char *msg;
        P->ok_decl = 0;
        msg = pv_string(P);
        P->ok_decl = 1;
        if (d.kw == D_error) pv_fail(P, &d.pos, "#error: %s", msg);
        if (d.kw == D_warning) pv_warn(P, &d.pos, "%s", msg);
        return;
    }
    }
    pv_fail(P, &d.pos, "'#%s' is not supported by rt", name);
}

/* ---- the scene ---- */
static void pv_add_top(pv_parser *P, pv_node *n)
{
    pv_prims_add(P, &n->pos, &P->prims, n->prims);
    pv_grow(P, (void **)&P->objs, &P->cobjs, P->nobjs, sizeof *P->objs);
    P->objs[P->nobjs++] = n;
}

static void pv_frame(pv_parser *P)
{
    for (;;) {
        pv_node *n;
        pv_next(P);
        if (P->tok.type == TK_EOF) break;
        n = pv_object(P);
        if (n) { pv_add_top(P, n); continue; }
        if (P->tok.type == TK_KW) {
            switch (P->tok.kw) {
            case K_camera: pv_parse_camera(P); continue;
            case K_global_settings: pv_global_settings(P); continue;
            case K_background: pv_background(P); continue;
            }
        }
        if (P->tok.type == TK_IDENT) {
            pv_sym *e = pv_sym_find(P, P->tok.s, P->tok.len);
            if (e && e->type == S_OBJECT)
                pv_fail(P, &P->tok.pos, "expected an object or a scene item, found object identifier '%s' (write object { %s })", e->name, e->name);
        }
        pv_expected(P, "an object, a light_source, camera, background, global_settings or a directive");
    }
    if (P->ncond > 0) pv_fail(P, &P->cond[P->ncond - 1].pos, "this #if has no #end");
}

/* ---- from the object tree to rt.h ---- */
#define PV_MTAB 4096
typedef struct pv_emitter {
    pv_parser *P;
    rt_scene *s;
    rt_material *mats;
    int *tab;                      /* open addressing: material index + 1 */
    size_t nmats, cmats, ntab;
} pv_emitter;

static int pv_is_identity(pv_mat m)
{
    int i, j;
    for (i = 0; i < 3; i++)
        for (j = 0; j < 4; j++)
            if (m[i][j] != (i == j)) return 0;
    return 1;
}

static void pv_check(pv_parser *P, rt_result r, const pv_pos *pos)
{
    if (r == RT_ERROR_OUT_OF_MEMORY) pv_fail(P, pos, "out of memory");
    if (r == RT_ERROR_DEGENERATE) P->rejected++;
    else if (r != RT_OK) pv_fail(P, pos, "rt.h refused this object: %s", rt_result_string(r));
}

static int pv_material_id(pv_emitter *E, const pv_texture *tex, pv_mat texw, const pv_interior *in)
{
    pv_parser *P = E->P;
    rt_material m;
    unsigned h;
    size_t i;
    int k, id;
    memset(&m, 0, sizeof m);           /* padding too: materials are compared as bytes */
    if (!tex) { tex = &P->deftex; texw = NULL; }
    m.pigment.type = tex->pig.checker ? RT_PIGMENT_CHECKER : RT_PIGMENT_SOLID;
    for (k = 0; k < 2; k++) {
        const double *c = tex->pig.c[k];
        m.pigment.color[k].r = (float)c[0]; m.pigment.color[k].g = (float)c[1];
        m.pigment.color[k].b = (float)c[2]; m.pigment.color[k].f = (float)c[3];
        m.pigment.color[k].t = (float)c[4];
    }
    m.pigment.scale = rt_vec(1, 1, 1);
    if (tex->pig.checker) {
        pv_mat w;
        double big = 0;
        memcpy(w, tex->pig.m, sizeof w);
        if (texw) pv_compose(w, texw, w);
        for (i = 0; i < 3; i++) if (fabs(w[i][i]) > big) big = fabs(w[i][i]);
        for (i = 0; i < 9; i++)
            if (i / 3 != i % 3 && !(fabs(w[i / 3][i % 3]) <= 1e-9 * big))
                pv_fail(P, &tex->pig.pos, "a checker pigment that is rotated, sheared or given a matrix is not supported by rt (only scale and translate)");
        m.pigment.scale = rt_vec(w[0][0], w[1][1], w[2][2]);
        m.pigment.translate = rt_vec(w[0][3], w[1][3], w[2][3]);
    } else {
        m.pigment.color[1] = m.pigment.color[0];
    }
    m.finish = tex->fin.f;
    m.interior = in ? in->in : rt_material_default().interior;
    if (tex->fin.has_ior) m.interior.ior = (float)tex->fin.ior;   /* old syntax, moved as POV-Ray does */
    h = pv_hash((const char *)&m, sizeof m);
    for (i = h & (E->ntab - 1); E->tab[i]; i = (i + 1) & (E->ntab - 1))
        if (memcmp(&E->mats[E->tab[i] - 1], &m, sizeof m) == 0) return E->tab[i] - 1;
    pv_check(P, rt_scene_add_material(E->s, &m, &id), &tex->pos);
    pv_grow(P, (void **)&E->mats, &E->cmats, E->nmats, sizeof *E->mats);
    E->mats[E->nmats++] = m;
    E->tab[i] = (int)E->nmats;
    if (2 * E->nmats > E->ntab) {      /* rehash */
        size_t j;
        pv_free(P, E->tab);
        E->ntab *= 2;
        E->tab = (int *)pv_zalloc(P, E->ntab * sizeof(int));
        for (j = 0; j < E->nmats; j++) {
            size_t q = pv_hash((const char *)&E->mats[j], sizeof m) & (E->ntab - 1);
            while (E->tab[q]) q = (q + 1) & (E->ntab - 1);
            E->tab[q] = (int)j + 1;
        }
    }
    return id;
}

static rt_vec3 pv_rv(const double v[3]) { return rt_vec((rt_real)v[0], (rt_real)v[1], (rt_real)v[2]); }

static void pv_inverse_for_normals(pv_parser *P, pv_mat m, pv_mat inv, const pv_pos *pos)
{
    if (!pv_invert(inv, m)) pv_fail(P, pos, "the object's transform is singular");
}

static void pv_emit_mesh(pv_emitter *E, pv_node *n, pv_mat m, int mat, unsigned flags)
{
    pv_parser *P = E->P;
    pv_mesh *M = n->mesh;
    rt_mesh_desc d;
    rt_real *pos = (rt_real *)pv_alloc(P, 3 * M->nv * sizeof(rt_real));
    rt_real *nrm = M->nrm ? (rt_real *)pv_alloc(P, 3 * M->nv * sizeof(rt_real)) : NULL;
    pv_mat inv;
    size_t i;
    int ident = pv_is_identity(m);
    if (nrm && !ident) pv_inverse_for_normals(P, m, inv, &n->pos);
    for (i = 0; i < M->nv; i++) {
        double p[3];
        int k;
        for (k = 0; k < 3; k++) p[k] = M->pos[3 * i + k];
        if (!ident) pv_xform_point(m, p, p);
        for (k = 0; k < 3; k++) pos[3 * i + k] = (rt_real)p[k];
        if (nrm) {
            for (k = 0; k < 3; k++) p[k] = M->nrm[3 * i + k];
            if (!ident) pv_xform_normal(inv, p, p);
            for (k = 0; k < 3; k++) nrm[3 * i + k] = (rt_real)p[k];
        }
    }
    memset(&d, 0, sizeof d);
    d.positions = pos;
    d.normals = nrm;
    d.vertex_count = M->nv;
    d.indices = M->idx;
    d.triangle_count = M->nt;
    d.material = mat;
    d.flags = flags;
    pv_check(P, rt_scene_add_mesh(E->s, &d, NULL), &n->pos);
    pv_free(P, pos);
    pv_free(P, nrm);
}

/* w: this node's parent space to world; texw: the space of the texture handed down */
static void pv_emit(pv_emitter *E, pv_node *n, pv_mat w, const pv_texture *tex, pv_mat texw,
                    const pv_interior *in, unsigned flags)
{
    pv_parser *P = E->P;
    pv_mat m;
    int mat, k;
    pv_compose(m, w, n->m);
    flags |= n->flags;
    if (n->tex) { tex = n->tex; texw = w; }
    if (n->in) in = n->in;
    if (n->kind == N_UNION) {
        size_t i;
        for (i = 0; i < n->nkids; i++) pv_emit(E, n->kids[i], m, tex, texw, in, flags);
        return;
    }
    if (n->kind == N_LIGHT) {
        rt_light l = n->light;
        double p[3];
        pv_xform_point(m, n->g, p);
        l.position = pv_rv(p);
        if (!isfinite(l.position.x) || !isfinite(l.position.y) || !isfinite(l.position.z))
            pv_fail(P, &n->pos, "light_source at a position that is not finite");
        pv_check(P, rt_scene_add_light(E->s, &l, NULL), &n->pos);
        return;
    }
    mat = pv_material_id(E, tex, texw, in);
    switch (n->kind) {
    case N_SPHERE: {
        double c[3], s2 = 0, err = 0;
        int i, j;
        for (i = 0; i < 3; i++) for (j = 0; j < 3; j++) s2 += m[i][j] * m[i][j];
        s2 /= 3;
        for (i = 0; i < 3; i++)
            for (j = 0; j < 3; j++) {
                double dot = m[0][i] * m[0][j] + m[1][i] * m[1][j] + m[2][i] * m[2][j];
                err += fabs(dot - (i == j ? s2 : 0));
            }
        if (!(err <= 1e-9 * s2))
            pv_fail(P, &n->pos, "a sphere under a non-uniform scale (an ellipsoid) is not supported by rt");
        pv_xform_point(m, n->g, c);
        pv_check(P, rt_scene_add_sphere(E->s, pv_rv(c), (rt_real)(n->g[3] * sqrt(s2)), mat, flags, NULL), &n->pos);
        return;
    }
    case N_PLANE: {
        double nn[3], p0[3], l = pv_len3(n->g), d;
        pv_mat inv;
        if (pv_is_identity(m) || !(l > 0)) {
            pv_check(P, rt_scene_add_plane(E->s, pv_rv(n->g), (rt_real)n->g[3], mat, flags, NULL), &n->pos);
            return;
        }
        for (k = 0; k < 3; k++) { nn[k] = n->g[k] / l; p0[k] = nn[k] * n->g[3]; }
        pv_inverse_for_normals(P, m, inv, &n->pos);
        pv_xform_point(m, p0, p0);
        pv_xform_normal(inv, nn, nn);
        l = pv_len3(nn);
        for (k = 0; k < 3; k++) nn[k] /= l;
        d = nn[0] * p0[0] + nn[1] * p0[1] + nn[2] * p0[2];
        pv_check(P, rt_scene_add_plane(E->s, pv_rv(nn), (rt_real)d, mat, flags, NULL), &n->pos);
        return;
    }
    case N_TRIANGLE: {
        double p[3][3];
        for (k = 0; k < 3; k++) pv_xform_point(m, n->g + 3 * k, p[k]);
        pv_check(P, rt_scene_add_triangle(E->s, pv_rv(p[0]), pv_rv(p[1]), pv_rv(p[2]), mat, flags, NULL), &n->pos);
        return;
    }
    case N_SMOOTH: {
        rt_vec3 pp[3], nn[3];
        pv_mat inv;
        double p[3];
        pv_inverse_for_normals(P, m, inv, &n->pos);
        for (k = 0; k < 3; k++) {
            pv_xform_point(m, n->g + 3 * k, p);
            pp[k] = pv_rv(p);
            pv_xform_normal(inv, n->g + 9 + 3 * k, p);
            nn[k] = pv_rv(p);
        }
        pv_check(P, rt_scene_add_smooth_triangle(E->s, pp, nn, mat, flags, NULL), &n->pos);
        return;
    }
    case N_MESH:
        pv_emit_mesh(E, n, m, mat, flags);
        return;
    }
}

static void pv_build(pv_parser *P, pov_scene *out)
{
    pv_emitter E;
    pv_mat id;
    rt_camera_desc cd;
    rt_scene_info info;
    size_t i;
    double v = pv_effective_version(P);
    memset(&E, 0, sizeof E);
    E.P = P;
    if (rt_scene_create(&P->scene, P->opt.scene_desc) != RT_OK) pv_fail(P, NULL, "out of memory");
    E.s = P->scene;
    E.ntab = PV_MTAB;
    E.tab = (int *)pv_zalloc(P, E.ntab * sizeof(int));
    pv_identity(id);
    for (i = 0; i < P->nobjs; i++) pv_emit(&E, P->objs[i], id, NULL, NULL, NULL, 0);

    P->g.legacy_opacity = v < 3.7 - 1e-9;
    if (rt_scene_set_settings(P->scene, &P->g) != RT_OK)
        pv_fail(P, NULL, "%s: invalid global settings (a value that is not finite)", P->src[0]->name);

    cd = P->cam.d;
    if (rt_camera_init(&out->camera, &cd) != RT_OK)
        pv_fail(P, P->cam.pos.file ? &P->cam.pos : NULL,
                "the camera is degenerate (look_at at the location, parallel up and right, or a value that is not finite)");
    if (!pv_is_identity(P->cam.m)) {
        rt_camera *c = &out->camera;
        double p[3];
        p[0] = c->location.x; p[1] = c->location.y; p[2] = c->location.z;
        pv_xform_point(P->cam.m, p, p); c->location = pv_rv(p);
        p[0] = c->direction.x; p[1] = c->direction.y; p[2] = c->direction.z;
        pv_xform_dir(P->cam.m, p, p); c->direction = pv_rv(p);
        p[0] = c->up.x; p[1] = c->up.y; p[2] = c->up.z;
        pv_xform_dir(P->cam.m, p, p); c->up = pv_rv(p);
        p[0] = c->right.x; p[1] = c->right.y; p[2] = c->right.z;
        pv_xform_dir(P->cam.m, p, p); c->right = pv_rv(p);
    }

    if (P->has_gamma) {
        out->gamma_mode = P->gamma == 1 ? POV_GAMMA_LINEAR : POV_GAMMA_POWER;
        out->assumed_gamma = P->gamma;
    } else if (v >= 3.7 - 1e-9) {
        out->gamma_mode = POV_GAMMA_LINEAR;
        if (P->version_set) pv_warn(P, NULL, "%s: no assumed_gamma: 1.0 is used, as POV-Ray 3.7 does", P->src[0]->name);
    } else {
        out->gamma_mode = POV_GAMMA_LEGACY;
    }
    if (!P->version_set) pv_warn(P, NULL, "%s: no #version: read as a POV-Ray 3.6 scene, as POV-Ray 3.7 does", P->src[0]->name);
    out->assumed_gamma = P->has_gamma ? P->gamma : 1;
    out->version = v;
    out->settings = P->g;
    rt_scene_get_info(P->scene, &info);
    out->spheres = info.spheres;
    out->planes = info.planes;
    out->triangles = info.triangles;
    out->lights = info.lights;
    out->rejected = info.rejected;
    if (info.rejected) pv_warn(P, NULL, "%s: %lu degenerate primitives were dropped", P->src[0]->name, (unsigned long)info.rejected);
    out->warnings = P->warnings;
    out->scene = P->scene;
    P->scene = NULL;
}

/* ---- the interface ---- */
pov_options pov_options_default(void)
{
    pov_options o;
    memset(&o, 0, sizeof o);
    o.image_width = 320;
    o.image_height = 240;
    return o;
}

static int pv_load(const char *name, const char *text, size_t len, int from_file,
                   const pov_options *opt, pov_scene *out, char *err, size_t errsize)
{
    pv_parser *P;
    if (err && errsize) err[0] = 0;
    if (!out) return 1;
    memset(out, 0, sizeof *out);
    if (!name || (!from_file && !text && len)) {
        if (err && errsize) snprintf(err, errsize, "no scene given");
        return 1;
    }
    P = (pv_parser *)calloc(1, sizeof *P);
    if (!P) {
        if (err && errsize) snprintf(err, errsize, "out of memory");
        return 1;
    }
    P->blocks.next = P->blocks.prev = &P->blocks;
    P->err = err;
    P->errsize = errsize;
    P->opt = opt ? *opt : pov_options_default();
    if (!P->opt.max_file_size) P->opt.max_file_size = (size_t)1 << 30;
    if (!P->opt.max_primitives) P->opt.max_primitives = 100000000;
    if (setjmp(P->jb)) {
        if (P->scene) rt_scene_destroy(P->scene);
        pv_free_all(P);
        free(P);
        memset(out, 0, sizeof *out);
        return 1;
    }
    pv_kw_init(P);
    P->version = 3.7;                  /* the value of `version` before any #version */
    P->ok_decl = 1;
    P->g = rt_settings_default();
    pv_pigment_default(&P->deftex.pig);
    pv_finish_default(&P->deftex.fin);
    P->cam.d.type = RT_CAMERA_PERSPECTIVE;
    pv_identity(P->cam.m);
    {
        char *buf, *nm = pv_strndup(P, name, strlen(name));
        if (from_file) {
            int missing;
            buf = pv_read_file(P, NULL, name, &len, &missing);
            if (!buf) pv_fail(P, NULL, "%s: cannot open the scene file", name);
        } else {
            buf = (char *)pv_alloc(P, len + 1);
            if (len) memcpy(buf, text, len);
            buf[len] = 0;
        }
        pv_push_source(P, nm, buf, len);
        P->main_dir = P->src[0]->dir;
    }
    pv_frame(P);
    pv_build(P, out);
    pv_free_all(P);
    free(P);
    return 0;
}

int pov_load(const char *path, const pov_options *opt, pov_scene *out, char *err, size_t errsize)
{
    return pv_load(path, NULL, 0, 1, opt, out, err, errsize);
}

int pov_load_memory(const char *name, const char *text, size_t len, const pov_options *opt,
                    pov_scene *out, char *err, size_t errsize)
{
    return pv_load(name, text, len, 0, opt, out, err, errsize);
}

void pov_scene_free(pov_scene *ps)
{
    if (!ps) return;
    rt_scene_destroy(ps->scene);
    memset(ps, 0, sizeof *ps);
}

double pov_value_to_linear(const pov_scene *ps, double v)
{
    double a = fabs(v), l;
    if (ps->gamma_mode == POV_GAMMA_LINEAR) return v;
    if (ps->gamma_mode == POV_GAMMA_POWER) l = pow(a, ps->assumed_gamma);
    else l = a <= 0.04045 ? a / 12.92 : pow((a + 0.055) / 1.055, 2.4);
    return v < 0 ? -l : l;
}

void pov_to_linear(const pov_scene *ps, float *rgb, size_t n)
{
    size_t i;
    if (!ps || !rgb || ps->gamma_mode == POV_GAMMA_LINEAR) return;
    for (i = 0; i < 3 * n; i++) rgb[i] = (float)pov_value_to_linear(ps, rgb[i]);
}
