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

/* ---- memory: every block is on one list, freed at the end (or on error) ---- */
typedef union pv_align { long double ld; void *p; long long ll; double d; } pv_align;
typedef struct pv_block {
    struct pv_block *prev, *next;
    pv_align pad[1];               /* the user's bytes start at a maximally aligned offset */
} pv_block;
#define PV_HDR offsetof(pv_block, pad)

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
    "bokeh", "bounded_by", "box", "boxed", "bozo", "brick", "brick_size", "bump_map",
    "bump_size", "bumps", "cells", "charset", "chr", "circular", "clipped_by", "collect",
    "color_map", "colour_map", "component", "composite", "cone", "confidence", "conic_sweep",
    "contained_by", "control0", "control1", "crackle", "crand", "cube", "cubic",
    "cubic_spline", "cubic_wave", "cutaway_textures", "cylindrical", "datetime", "density",
    "density_file", "density_map", "dents", "deprecated", "df3", "difference",
    "dimension_size", "dimensions", "disc", "dist_exp", "distance", "double_illuminate",
    "dtag", "eccentricity", "evaluate", "expand_thresholds", "exr", "exterior", "extinction",
    "facets", "falloff_angle", "file_exists", "flatness", "flip", "focal_point", "fog",
    "fog_alt", "fog_offset", "fog_type", "form", "frequency", "function", "gamma", "gather",
    "gif", "global", "global_lights", "gradient", "granite", "hdr", "height_field", "hexagon",
    "hypercomplex", "iff", "image_map", "image_pattern", "importance", "inside",
    "inside_vector", "interior_texture", "internal", "interpolate", "intersection",
    "intervals", "irid", "irid_wavelength", "isosurface", "jitter", "jpeg", "julia",
    "julia_fractal", "lambda", "lathe", "leopard", "light_group", "linear_spline",
    "linear_sweep", "load_file", "looks_like", "magnet", "major_radius", "mandel", "map_type",
    "marble", "material_map", "max_extent", "max_gradient", "max_intersections",
    "max_iteration", "max_sample", "max_trace", "media", "media_attenuation",
    "media_interaction", "merge", "mesh_camera", "method", "mm_per_unit", "mortar",
    "natural_spline", "no_bump_scale", "no_image", "no_reflection", "noise_generator",
    "normal", "normal_map", "now", "number_of_sides", "number_of_tiles", "number_of_waves",
    "octaves", "offset", "omega", "once", "onion", "open", "orient", "orientation", "ovus",
    "parallel", "parametric", "pass_through", "pattern", "pavement", "pgm", "phase",
    "photons", "pigment_map", "pigment_pattern", "planar", "png", "point_at", "poly",
    "poly_wave", "polygon", "polynomial", "pot", "ppm", "precision", "precompute",
    "premultiplied", "pretrace_end", "pretrace_start", "prism", "prod", "projected_through",
    "pwr", "quadratic_spline", "quadric", "quartic", "quaternion", "quilted", "radial",
    "radius", "rainbow", "ramp_wave", "rand", "ratio", "repeat", "ripples", "samples",
    "save_file", "sblue", "scallop_wave", "scattering", "seed", "sgreen", "sine_wave",
    "sint16be", "sint16le", "sint32be", "sint32le", "sint8", "sky_sphere", "slice", "slope",
    "slope_map", "smooth", "sor", "spacing", "sphere_sweep", "spiral1", "spiral2", "spline",
    "spotlight", "spotted", "square", "sred", "steps", "str", "strcmp", "strength", "strlen",
    "strlwr", "strupr", "sturm", "substr", "subsurface", "sum", "superellipsoid", "sys",
    "target", "text", "texture_list", "texture_map", "tga", "thickness", "threshold", "tiff",
    "tightness", "tile2", "tiles", "tiling", "tolerance", "toroidal", "torus", "trace",
    "translucency", "triangle_wave", "triangular", "ttf", "turb_depth", "turbulence", "type",
    "u_steps", "uint16be", "uint16le", "uint8", "use_alpha", "use_color", "use_colour",
    "use_index", "utf8", "uv_indices", "uv_mapping", "uv_vectors", "v_steps", "val",
    "variance", "vstr", "vturbulence", "warp", "water_level", "waves", "width", "wood",
    "wrinkles", "xyz",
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

/* ---- memory ---- */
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
        case K_div:
            pv_float_params(P, a, 2);
            if (a[1] == 0) pv_fail(P, &pos, "%s by zero", P->tok.kw == K_mod ? "mod" : "div");
            r->v[0] = P->tok.kw == K_mod ? fmod(a[0], a[1]) : trunc(a[0] / a[1]);
            break;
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

