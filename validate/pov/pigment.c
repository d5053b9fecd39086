/* pigment.c - pattern pigments: the pattern keywords and their modifiers, colour lists and
   colour maps (read here), and their colours at render time through rt.h's pigment
   programs, computed by pattern.c and noise.c.

   A pattern pigment becomes one pv_patpig per distinct (pattern, map, world-to-pattern
   transform): the program moves the world point into the pattern's space with the inverse
   of the pigment's transforms followed by the object's, as POV-Ray does, then looks the
   pattern's value up in the map. The pv_patpig blocks and the noise tables outlive the
   parse: pv_patterns_keep() hands them to the pov_scene, pv_patterns_release() frees them. */
#include "pv.h"
#include "function.h"

#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

typedef struct pv_patpig {
    pov_pattern pat;
    pov_color_map map;
    double inv[3][4];              /* world to pattern space */
    const pov_pattern_tables *tables;
    int blend;                     /* 0: map; 1: a pigment_map (pat, sub); 2: average (sub);
                                      3: a texture_map (pat, ids); 4: average (ids) */
    int nsub;                      /* the pigments of a pigment_map, after this block */
    const rt_pigment *sub;         /* (it points into this block, so no two are equal) */
    const float *subpos;           /* their positions, or average's weights */
    double fwd[3][4];              /* a pigment_map: pattern space to world */
    const int *ids;                /* a texture_map's materials, after this block */
    pv_warps warps;                /* with them, inv leads to the frame of the last */
} pv_patpig;

static pov_vec3 pv_apply(const double m[3][4], pov_vec3 p)
{
    pov_vec3 r;
    r.x = m[0][0] * p.x + m[0][1] * p.y + m[0][2] * p.z + m[0][3];
    r.y = m[1][0] * p.x + m[1][1] * p.y + m[1][2] * p.z + m[1][3];
    r.z = m[2][0] * p.x + m[2][1] * p.y + m[2][2] * p.z + m[2][3];
    return r;
}

/* A world point in the pattern's space: its transforms and warps undone, the last given
   first (the pattern's own turbulence comes after, in pov_pattern_value). */
static pov_vec3 pv_to_pattern(const pv_patpig *q, rt_vec3 point)
{
    pov_vec3 u;
    u.x = point.x; u.y = point.y; u.z = point.z;
    u = pv_apply(q->inv, u);
    return pv_warps_apply(&q->warps, q->tables, u);
}

struct pv_patterns {
    pv_block kept;                 /* the blocks handed to the scene (this one last) */
    pov_pattern_tables *tables;
    pv_patpig **tab;               /* open addressing, for sharing equal pigments */
    size_t ntab, n;
};

static const struct { int kw; pov_pattern_kind kind; } pv_pattern_kws[] = {
    {K_agate, POV_PAT_AGATE}, {K_boxed, POV_PAT_BOXED}, {K_bozo, POV_PAT_BOZO},
    {K_brick, POV_PAT_BRICK}, {K_bumps, POV_PAT_BUMPS}, {K_cells, POV_PAT_CELLS},
    {K_checker, POV_PAT_CHECKER}, {K_crackle, POV_PAT_CRACKLE},
    {K_cylindrical, POV_PAT_CYLINDRICAL}, {K_dents, POV_PAT_DENTS},
    {K_gradient, POV_PAT_GRADIENT}, {K_granite, POV_PAT_GRANITE},
    {K_hexagon, POV_PAT_HEXAGON}, {K_leopard, POV_PAT_LEOPARD}, {K_marble, POV_PAT_MARBLE},
    {K_onion, POV_PAT_ONION}, {K_planar, POV_PAT_PLANAR}, {K_quilted, POV_PAT_QUILTED},
    {K_radial, POV_PAT_RADIAL}, {K_ripples, POV_PAT_RIPPLES},
    {K_spherical, POV_PAT_SPHERICAL}, {K_spotted, POV_PAT_SPOTTED},
    {K_waves, POV_PAT_WAVES}, {K_wood, POV_PAT_WOOD}, {K_wrinkles, POV_PAT_WRINKLES},
    {K_mandel, POV_PAT_MANDEL}, {K_julia, POV_PAT_JULIA}, {K_magnet, POV_PAT_MAGNET},
    {K_spiral1, POV_PAT_SPIRAL1}, {K_spiral2, POV_PAT_SPIRAL2}, {K_tiling, POV_PAT_TILING},
    {K_pigment_pattern, POV_PAT_PIGMENT}, {K_slope, POV_PAT_SLOPE},
    {K_density_file, POV_PAT_DENSITY}, {K_object, POV_PAT_OBJECT},
    {K_image_pattern, POV_PAT_IMAGE},
};

int pv_pattern_kind_of(int kw)
{
    size_t i;
    for (i = 0; i < sizeof pv_pattern_kws / sizeof *pv_pattern_kws; i++)
        if (pv_pattern_kws[i].kw == kw) return (int)pv_pattern_kws[i].kind;
    return -1;
}

static const char *pv_pattern_name(pov_pattern_kind kind)
{
    size_t i;
    for (i = 0; i < sizeof pv_pattern_kws / sizeof *pv_pattern_kws; i++)
        if (pv_pattern_kws[i].kind == kind) return pv_kw_name(pv_pattern_kws[i].kw);
    return "?";
}

int pv_is_pattern_kw(int kw) { return pv_pattern_kind_of(kw) >= 0; }

static int pv_is_list_pattern(pov_pattern_kind k)
{
    return k == POV_PAT_CHECKER || k == POV_PAT_HEXAGON || k == POV_PAT_BRICK || k == POV_PAT_OBJECT;
}

/* ---- colour maps ---- */
static void pv_map_entry(pv_parser *P, pov_color_map *map, const pv_pos *pos, double v, const double c[5])
{
    int k, i = map->count;
    if (i >= POV_COLOR_MAP_MAX) pv_fail(P, pos, "a color_map has more than %d entries", POV_COLOR_MAP_MAX);
    map->pos[i] = (float)v;
    for (k = 0; k < 5; k++) map->rgbft[i][k] = (float)c[k];
    map->count++;
}

/* Whether the colour_map entry goes on with a second value (the old form [v1, v2 c1 c2]):
   a number, a float identifier or a sign, as opposed to a colour. */
static int pv_starts_second_value(pv_parser *P, const pv_tok *t)
{
    if (t->type == TK_NUM || t->type == '-' || t->type == '+') return 1;
    if (t->type == TK_IDENT) {
        pv_sym *e = pv_sym_find(P, t->s, t->len);
        return e && e->type == S_NUM && e->num.n == 1;
    }
    return 0;
}

/* color_map { [v colour] ... } or { IDENTIFIER }; P->tok is color_map or colour_map */
void pv_parse_color_map(pv_parser *P, pov_color_map *map)
{
    int first = 1;
    pv_pos start = P->tok.pos;
    map->count = 0;
    pv_expect(P, '{');
    pv_enter(P);
    for (;;) {
        double v, v2, c[5], c2[5];
        pv_pos pos;
        pv_next(P);
        pos = P->tok.pos;
        if (P->tok.type == '}') break;
        if (first && P->tok.type == TK_IDENT) {
            pv_sym *e = pv_sym_find(P, P->tok.s, P->tok.len);
            if (e && e->type == S_COLOR_MAP) {
                *map = *(const pov_color_map *)e->ptr;
                first = 0;
                continue;
            }
        }
        first = 0;
        if (P->tok.type != '[') pv_expected(P, "'[' (a color_map entry) or '}'");
        v = pv_float(P);
        pv_comma(P);
        pv_next(P);
        if (pv_starts_second_value(P, &P->tok)) {
            pv_unget(P);
            v2 = pv_float(P);
            pv_comma(P);
            pv_colour(P, c, 1);
            pv_comma(P);
            pv_colour(P, c2, 1);
            pv_map_entry(P, map, &pos, v, c);
            pv_map_entry(P, map, &pos, v2, c2);
        } else {
            pv_unget(P);
            pv_colour(P, c, 1);
            pv_map_entry(P, map, &pos, v, c);
        }
        pv_expect(P, ']');
    }
    if (map->count == 0) pv_fail(P, &start, "a color_map needs at least one entry");
    pv_leave(P);
}

/* pigment_map { [v pigment items] ... }: P->tok is pigment_map. With average the values
   are weights, 1 where the entry does not start with a number (POV-Ray reads
   [function { } color_map { }] so). */
static void pv_parse_pigment_map(pv_parser *P, pv_pigment *pg)
{
    pv_pos start = P->tok.pos;
    pv_pigmap *pm = (pv_pigmap *)pv_zalloc(P, sizeof *pm);
    size_t cap = 0;
    pv_expect(P, '{');
    pv_enter(P);
    for (;;) {
        pv_pos pos;
        double v;
        pv_next(P);
        pos = P->tok.pos;
        if (P->tok.type == '}') break;
        if (P->tok.type != '[') pv_expected(P, "'[' (a pigment_map entry) or '}'");
        if (pm->count >= POV_COLOR_MAP_MAX) pv_fail(P, &pos, "a pigment_map has more than %d entries", POV_COLOR_MAP_MAX);
        pv_next(P);
        pv_unget(P);
        if (pg->average && !pv_starts_expr(P, &P->tok)) v = 1;
        else {
            v = pv_float(P);
            pv_comma(P);
        }
        pv_grow(P, (void **)&pm->pig, &cap, (size_t)pm->count, sizeof *pm->pig);
        pv_pigment_default(&pm->pig[pm->count]);
        pm->pig[pm->count].pos = pos;
        pv_pigment_body(P, &pm->pig[pm->count], ']');
        pm->pos[pm->count++] = (float)v;
    }
    if (pm->count == 0) pv_fail(P, &start, "a pigment_map needs at least one entry");
    pv_leave(P);
    pg->pmap = pm;
    pg->map = NULL;
}

/* ---- the pigment's pattern items ---- */
static void pv_need_kind(pv_parser *P, const pv_pigment *pg, const pv_pos *pos, int kw, pov_pattern_kind kind)
{
    if (!pg->pattern || pg->pat.kind != kind)
        pv_fail(P, pos, "'%s' is only for %s patterns", pv_kw_name(kw), pv_pattern_name(kind));
}

/* checker, hexagon and brick take up to 2, 3 and 2 colours (POV-Ray's default colours for
   the rest) or pigments (black for the rest) */
static void pv_colour_list(pv_parser *P, pv_pigment *pg)
{
    int k, n = pg->pat.kind == POV_PAT_HEXAGON ? 3 : 2;
    pov_color_map def;
    pov_color_map_default(pg->pat.kind, &def);
    for (k = 0; k < n; k++) {
        double *c = k < 2 ? pg->c[k] : pg->c3;
        int j;
        for (j = 0; j < 5; j++) c[j] = def.rgbft[k][j];
    }
    pg->ncolours = 0;
    pv_next(P);
    pv_unget(P);
    if (P->tok.type == TK_KW && P->tok.kw == K_pigment) {
        /* a list of pigments: a pigment_map at the values 0, 1, 2 the pattern takes; the
           ones left out are black (not the default colours, as POV-Ray's renders show) */
        pv_pigmap *pm = (pv_pigmap *)pv_zalloc(P, sizeof *pm);
        pm->pig = (pv_pigment *)pv_alloc(P, (size_t)n * sizeof *pm->pig);
        for (k = 0; k < n; k++) {
            pv_pigment_default(&pm->pig[k]);
            pm->pos[k] = (float)k;
        }
        pm->count = n;
        for (k = 0; k < n; k++) {
            pv_next(P);
            if (P->tok.type != TK_KW || P->tok.kw != K_pigment) { pv_unget(P); break; }
            pv_parse_pigment(P, &pm->pig[k]);
            pv_comma(P);
        }
        pg->pmap = pm;
        return;
    }
    for (k = 0; k < n; k++) {
        pv_next(P);
        pv_unget(P);
        if (!pv_starts_colour(P, &P->tok)) break;
        pv_colour(P, k < 2 ? pg->c[k] : pg->c3, 1);
        pg->ncolours++;
        pv_comma(P);
    }
}

static pov_wave pv_wave_of(int kw)
{
    switch (kw) {
    case K_ramp_wave: return POV_WAVE_RAMP;
    case K_triangle_wave: return POV_WAVE_TRIANGLE;
    case K_sine_wave: return POV_WAVE_SINE;
    case K_scallop_wave: return POV_WAVE_SCALLOP;
    case K_cubic_wave: return POV_WAVE_CUBIC;
    default: return POV_WAVE_POLY;
    }
}

static int pv_is_fractal(pov_pattern_kind k)
{
    return k == POV_PAT_MANDEL || k == POV_PAT_JULIA || k == POV_PAT_MAGNET;
}

static int pv_iterations(pv_parser *P)
{
    pv_pos pos;
    double n;
    pv_next(P);
    pos = P->tok.pos;
    pv_unget(P);
    n = pv_float(P);
    if (!(n >= 1 && n <= 2147483647.0)) pv_fail(P, &pos, "a fractal needs 1 or more iterations (have %g)", n);
    return (int)n;
}

/* A direction of slope (unit; its length, the weight, in *len), then with range an
   optional ", lo, hi". */
static pov_vec3 pv_slope_part(pv_parser *P, int range, double *len, double *lo, double *hi)
{
    double v[3];
    pov_vec3 d;
    pv_vector(P, v);
    *len = sqrt(v[0] * v[0] + v[1] * v[1] + v[2] * v[2]);
    d.x = d.y = d.z = 0;
    if (*len > 0) { d.x = v[0] / *len; d.y = v[1] / *len; d.z = v[2] / *len; }
    if (range && pv_is(P, ',')) {
        pv_pos pos;
        pv_next(P);
        pos = P->tok.pos;
        pv_unget(P);
        *lo = pv_float(P);
        pv_comma(P);
        *hi = pv_float(P);
        if (!(*hi != *lo)) pv_fail(P, &pos, "a slope range needs two different ends (have %g, %g)", *lo, *hi);
    }
    return d;
}

/* slope D, or slope { D [, lo, hi] [altitude A [, lo, hi]] } */
static void pv_slope_args(pv_parser *P, pov_pattern *pat)
{
    double ls, la;
    int block = pv_is(P, '{');
    pat->slope_dir = pv_slope_part(P, block, &ls, &pat->slope_lo, &pat->slope_hi);
    if (!block) return;
    pv_next(P);
    if (P->tok.type == TK_KW && P->tok.kw == K_altitude) {
        pat->alt_dir = pv_slope_part(P, 1, &la, &pat->alt_lo, &pat->alt_hi);
        if (la > 0) pat->slope_weight = ls / (ls + la);
    } else {
        pv_unget(P);
    }
    pv_expect(P, '}');
}

/* What follows a pattern keyword before its modifiers: gradient's direction, the
   fractals' forms, constants and iteration counts; P->tok is the keyword. */
void pv_pattern_args(pv_parser *P, pov_pattern *pat)
{
    double v[3];
    if (pat->kind == POV_PAT_GRADIENT) {
        pv_vector(P, v);
        pat->gradient.x = v[0]; pat->gradient.y = v[1]; pat->gradient.z = v[2];
        return;
    }
    if (pat->kind == POV_PAT_MAGNET) {
        pv_pos pos;
        double t;
        pv_next(P);
        pos = P->tok.pos;
        pv_unget(P);
        t = pv_float(P);
        if (t != 1 && t != 2) pv_fail(P, &pos, "magnet's type must be 1 or 2 (have %g)", t);
        pat->magnet_type = (int)t;
        pv_next(P);
        if (P->tok.type != TK_KW || (P->tok.kw != K_mandel && P->tok.kw != K_julia))
            pv_expected(P, "mandel or julia after magnet's type");
        pat->magnet_julia = P->tok.kw == K_julia;
    }
    if (pat->kind == POV_PAT_JULIA || (pat->kind == POV_PAT_MAGNET && pat->magnet_julia)) {
        pv_vector(P, v);           /* <cr, ci> */
        pat->julia[0] = v[0];
        pat->julia[1] = v[1];
        pv_comma(P);
    }
    if (pv_is_fractal(pat->kind)) pat->iterations = pv_iterations(P);
    if (pat->kind == POV_PAT_SPIRAL1 || pat->kind == POV_PAT_SPIRAL2) {
        double a = pv_float(P);
        pat->arms = (short)(a >= -32768 && a < 32768 ? (int)a : 0);
    }
    if (pat->kind == POV_PAT_TILING) {
        pv_pos pos;
        double t;
        pv_next(P);
        pos = P->tok.pos;
        pv_unget(P);
        t = pv_float(P);
        pat->tiling = t >= 0 && t < 256 ? (int)t : 1;   /* POV-Ray keeps it in a byte */
        if (pat->tiling >= 7 && pat->tiling <= 27) {
            char what[32];
            snprintf(what, sizeof what, "tiling %d", pat->tiling);
            pv_unsupported(P, &pos, what, "is not supported by rt (tiling 1 to 6 are)");
        }
        if (pat->tiling < 1 || pat->tiling > 27) pat->tiling = 1;   /* POV-Ray's default: square */
    }
    if (pat->kind == POV_PAT_SLOPE) pv_slope_args(P, pat);
    if (pat->kind == POV_PAT_DENSITY) pv_density_args(P, pat);
    if (pat->kind == POV_PAT_IMAGE) pv_image_pattern_args(P, pat);
    if (pat->kind == POV_PAT_OBJECT) pv_object_pattern_args(P, pat);   /* its list and '}' follow */
    if (pat->kind == POV_PAT_PIGMENT) {
        /* pigment_pattern { pigment items }: the pigment, built with the pattern */
        pv_pigment *inner = (pv_pigment *)pv_alloc(P, sizeof *inner);
        pv_pigment_default(inner);
        pv_parse_pigment(P, inner);
        pat->function = NULL;
        pat->fn = inner;
    }
}

/* pigment_pattern's value: the colour's grey as POV-Ray computes it (in double from the
   float channels, rounded to float) */
static double pv_pigment_grey(const void *fn, double x, double y, double z)
{
    const rt_pigment *pg = (const rt_pigment *)fn;
    rt_vec3 p = rt_vec((rt_real)x, (rt_real)y, (rt_real)z);
    rt_rgbft c = pg->program ? pg->program(p, NULL, pg->user) : rt_pigment_eval(pg, p);
    return (float)(0.297 * (double)(float)c.r + 0.589 * (double)(float)c.g + 0.114 * (double)(float)c.b);
}

void pv_pattern_resolve(pv_parser *P, pov_pattern *pat)
{
    rt_pigment *r;
    if (pat->kind != POV_PAT_PIGMENT || pat->function) return;
    r = (rt_pigment *)pv_keep(P, sizeof *r);
    pv_rt_pigment(P, (const pv_pigment *)pat->fn, NULL, r);
    pat->function = pv_pigment_grey;
    pat->fn = r;
}

/* exterior/interior TYPE, FACTOR of a fractal */
static void pv_fractal_value(pv_parser *P, pv_pigment *pg, int kw, const pv_pos *pos)
{
    int max = kw == K_exterior ? 8 : 6;
    double t = pv_float(P), f;
    if (!pv_is_fractal(pg->pat.kind) || !pg->pattern)
        pv_fail(P, pos, "'%s' is only for mandel, julia and magnet patterns", pv_kw_name(kw));
    if (!(t >= 0 && t <= max) || t != floor(t))
        pv_fail(P, pos, "a fractal's %s type must be 0 to %d (have %g)", pv_kw_name(kw), max, t);
    pv_comma(P);
    f = pv_float(P);
    if (kw == K_exterior) { pg->pat.exterior_type = (int)t; pg->pat.exterior_factor = f; }
    else { pg->pat.interior_type = (int)t; pg->pat.interior_factor = f; }
}

/* One pattern item of a pigment at P->tok (a pattern, a pattern modifier or a colour map);
   0 if P->tok is none of them. */
int pv_pigment_item(pv_parser *P, pv_pigment *pg)
{
    pv_pos pos = P->tok.pos;
    int kw = P->tok.kw, kind;
    double v[3];
    if (P->tok.type != TK_KW) return 0;
    kind = pv_pattern_kind_of(kw);
    if (kind >= 0) {
        pg->pattern = 1;
        pg->image = NULL;
        pg->pos = pos;
        pg->pat = pov_pattern_init((pov_pattern_kind)kind);
        pg->pat.noise_generator = 0;           /* the scene's, resolved when it is built */
        pg->map = NULL;
        pg->pmap = NULL;
        pg->average = 0;
        pg->checker = kind == POV_PAT_CHECKER;
        pv_pattern_args(P, &pg->pat);
        if (kind == POV_PAT_OBJECT) {
            /* a list of textures and the '}' are texture.c's */
            pv_next(P);
            pv_unget(P);
            if (P->tok.type == TK_KW && P->tok.kw == K_texture) return 1;
            pv_colour_list(P, pg);
            pv_expect(P, '}');
            pv_leave(P);
            return 1;
        }
        if (pv_is_list_pattern((pov_pattern_kind)kind)) pv_colour_list(P, pg);
        return 1;
    }
    switch (kw) {
    case K_function: {                 /* the function pattern (function.c) */
        pv_fn *f = pv_function_parse(P);
        if (pv_fn_ncomps(f) != 1 || pv_fn_nparams(f) > PV_FN_MAX_PARAMS)
            pv_fail(P, &pos, "the function pattern needs a float function");
        pg->pattern = 1;
        pg->image = NULL;
        pg->pos = pos;
        pg->pat = pov_pattern_init(POV_PAT_FUNCTION);
        pg->pat.noise_generator = 0;
        pg->pat.function = pv_fn_pattern;
        pg->pat.fn = f;
        pg->map = NULL;
        pg->pmap = NULL;
        pg->average = 0;
        pg->checker = 0;
        return 1;
    }
    case K_image_map: pv_parse_image_map(P, pg); return 1;
    case K_color_map: case K_colour_map: {
        pov_color_map *map = (pov_color_map *)pv_alloc(P, sizeof *map);
        pv_parse_color_map(P, map);
        if (pg->pattern && pv_is_list_pattern(pg->pat.kind))
            pv_fail(P, &pos, "a color_map with %s is not supported by rt (only a list of colours)", pv_pattern_name(pg->pat.kind));
        pg->map = map;
        if (!pg->pattern) pv_fail(P, &pos, "a color_map needs a pattern before it");
        if (pg->average) pv_fail(P, &pos, "average takes a pigment_map, not a color_map");
        pg->pmap = NULL;
        return 1;
    }
    case K_pigment_map:
        if (!pg->pattern) pv_fail(P, &pos, "a pigment_map needs a pattern before it");
        if (pv_is_list_pattern(pg->pat.kind))
            pv_fail(P, &pos, "a pigment_map with %s is not supported by rt (only a list of colours)", pv_pattern_name(pg->pat.kind));
        pv_parse_pigment_map(P, pg);
        return 1;
    case K_average:
        pg->pattern = 1;
        pg->pos = pos;
        pg->pat = pov_pattern_init(POV_PAT_GRADIENT);
        pg->average = 1;
        pg->map = NULL;
        pg->pmap = NULL;
        pg->checker = 0;
        return 1;
    case K_turbulence:
        pv_vector(P, v);
        pg->pat.turb.amount.x = v[0]; pg->pat.turb.amount.y = v[1]; pg->pat.turb.amount.z = v[2];
        pg->pat.turbulent = 1;
        return 1;
    /* these make a turbulence of amount 0 if there is none, as in POV-Ray: no visible change */
    case K_octaves: pg->pat.turb.octaves = (int)pv_float(P); pg->pat.turbulent = 1; return 1;
    case K_omega: pg->pat.turb.omega = (float)pv_float(P); pg->pat.turbulent = 1; return 1;
    case K_lambda: pg->pat.turb.lambda = (float)pv_float(P); pg->pat.turbulent = 1; return 1;
    case K_interpolate: pv_density_interpolate(P, &pg->pat, &pos); return 1;
    case K_frequency: pg->pat.frequency = (float)pv_float(P); return 1;
    case K_phase: pg->pat.phase = (float)pv_float(P); return 1;
    case K_ramp_wave: case K_triangle_wave: case K_sine_wave: case K_scallop_wave:
    case K_cubic_wave: case K_poly_wave:
        pg->pat.wave = pv_wave_of(kw);
        if (kw == K_poly_wave) {
            pv_next(P);
            pv_unget(P);
            pg->pat.exponent = pv_starts_expr(P, &P->tok) ? (float)pv_float(P) : 1.0f;
        }
        return 1;
    case K_noise_generator: {
        double g = pv_float(P);
        if (g != 1 && g != 2 && g != 3) pv_fail(P, &pos, "noise_generator must be 1, 2 or 3");
        pg->pat.noise_generator = (int)g;
        return 1;
    }
    case K_agate_turb:
        pv_need_kind(P, pg, &pos, kw, POV_PAT_AGATE);
        pg->pat.agate_turb = (float)pv_float(P);
        return 1;
    case K_brick_size:
        pv_need_kind(P, pg, &pos, kw, POV_PAT_BRICK);
        pv_vector(P, v);
        pg->pat.brick_size.x = v[0]; pg->pat.brick_size.y = v[1]; pg->pat.brick_size.z = v[2];
        return 1;
    case K_mortar:
        pv_need_kind(P, pg, &pos, kw, POV_PAT_BRICK);
        pg->pat.mortar = pv_float(P);
        return 1;
    case K_metric:
        pv_need_kind(P, pg, &pos, kw, POV_PAT_CRACKLE);
        pg->pat.metric = pv_float(P);
        return 1;
    case K_offset:
        pv_need_kind(P, pg, &pos, kw, POV_PAT_CRACKLE);
        pg->pat.offset = pv_float(P);
        return 1;
    case K_form:
        pv_need_kind(P, pg, &pos, kw, POV_PAT_CRACKLE);
        pv_vector(P, v);
        pg->pat.form.x = v[0]; pg->pat.form.y = v[1]; pg->pat.form.z = v[2];
        return 1;
    case K_solid:
        pv_need_kind(P, pg, &pos, kw, POV_PAT_CRACKLE);
        pg->pat.solid = 1;
        return 1;
    case K_warp:
        pv_parse_warp(P, pg, &pos);
        return 1;
    case K_exterior:
        pv_fractal_value(P, pg, kw, &pos);
        return 1;
    case K_interior:       /* (an object's interior block is not read here) */
        if (!pg->pattern || !pv_is_fractal(pg->pat.kind)) return 0;
        pv_fractal_value(P, pg, kw, &pos);
        return 1;
    case K_exponent: {
        double e;
        if (!pg->pattern || (pg->pat.kind != POV_PAT_MANDEL && pg->pat.kind != POV_PAT_JULIA))
            pv_fail(P, &pos, "'exponent' is only for mandel and julia patterns");
        e = pv_float(P);
        if (!(e >= 2 && e <= 33)) {
            pv_warn(P, &pos, "a fractal's exponent must be 2 to 33 (have %g): 2 is used", e);
            e = 2;
        }
        pg->pat.fractal_exponent = (int)e;
        return 1;
    }
    case K_control0: case K_control1:
        pv_need_kind(P, pg, &pos, kw, POV_PAT_QUILTED);
        if (kw == K_control0) pg->pat.control0 = (float)pv_float(P);
        else pg->pat.control1 = (float)pv_float(P);
        return 1;
    }
    return 0;
}

/* global_settings { noise_generator N number_of_waves N } at P->tok; 0 if neither */
int pv_global_pattern_setting(pv_parser *P)
{
    pv_pos pos = P->tok.pos;
    double v;
    if (P->tok.type != TK_KW) return 0;
    if (P->tok.kw == K_noise_generator) {
        v = pv_float(P);
        if (v != 1 && v != 2 && v != 3) pv_fail(P, &pos, "noise_generator must be 1, 2 or 3");
        P->noise_generator = (int)v;
        return 1;
    }
    if (P->tok.kw == K_number_of_waves) {
        v = pv_float(P);
        if (!(v >= -2147483647.0 && v <= 2147483647.0)) pv_fail(P, &pos, "number_of_waves out of range");
        P->number_of_waves = v < 1 ? 1 : (int)v;
        return 1;
    }
    return 0;
}

/* ---- at render time ---- */
/* The value of q's pattern at u (pattern space) for the hit (NULL: off a surface); its
   normal is what slope sees. */
static double pv_value_at(const pv_patpig *q, pov_vec3 u, const struct rt_hit *hit)
{
    pov_vec3 n;
    if (!hit || q->pat.kind != POV_PAT_SLOPE) return pov_pattern_value(q->tables, &q->pat, u);
    n.x = hit->n.x; n.y = hit->n.y; n.z = hit->n.z;
    return pov_pattern_value_at(q->tables, &q->pat, u, &n);
}

static rt_rgbft pv_sub_pigment(const rt_pigment *s, rt_vec3 point, const struct rt_hit *hit)
{
    return s->program ? s->program(point, hit, s->user) : rt_pigment_eval(s, point);
}

/* Whether the pigments of a map are looked up where the warps and the pattern's turbulence
   moved the point (marble's and wood's turbulence is part of their pattern, not a warp). */
static int pv_moves_point(const pv_patpig *q)
{
    return q->warps.n || (q->pat.turbulent && q->pat.kind != POV_PAT_MARBLE && q->pat.kind != POV_PAT_WOOD);
}

/* The world point u (in the pattern's space, after its warps) is moved to by those warps and
   that turbulence, for the pigments of a map. */
static rt_vec3 pv_moved_point(const pv_patpig *q, pov_vec3 u)
{
    rt_vec3 point;
    if (q->pat.turbulent && q->pat.kind != POV_PAT_MARBLE && q->pat.kind != POV_PAT_WOOD)
        u = pov_turbulence_warp(&q->tables->noise, u, &q->pat.turb);
    point.x = (rt_real)(q->fwd[0][0] * u.x + q->fwd[0][1] * u.y + q->fwd[0][2] * u.z + q->fwd[0][3]);
    point.y = (rt_real)(q->fwd[1][0] * u.x + q->fwd[1][1] * u.y + q->fwd[1][2] * u.z + q->fwd[1][3]);
    point.z = (rt_real)(q->fwd[2][0] * u.x + q->fwd[2][1] * u.y + q->fwd[2][2] * u.z + q->fwd[2][3]);
    return point;
}

/* A pigment_map: the two pigments around the pattern's value, blended linearly (searched as
   a colour map is); average: the pigments' weighted mean. Both look their pigments up where
   the warps moved the point. */
static rt_rgbft pv_blend_program(const pv_patpig *q, rt_vec3 point, const struct rt_hit *hit)
{
    rt_rgbft r, a, b;
    double f, v;
    pov_vec3 u;
    int c, last = q->nsub - 1;
    if (q->blend == 2) {
        double sum[5] = {0, 0, 0, 0, 0}, total = 0;
        if (pv_moves_point(q)) point = pv_moved_point(q, pv_to_pattern(q, point));
        for (c = 0; c <= last; c++) {
            double w = q->subpos[c];
            a = pv_sub_pigment(&q->sub[c], point, hit);
            sum[0] += w * a.r; sum[1] += w * a.g; sum[2] += w * a.b; sum[3] += w * a.f; sum[4] += w * a.t;
            total += w;
        }
        r.r = (float)(sum[0] / total); r.g = (float)(sum[1] / total); r.b = (float)(sum[2] / total);
        r.f = (float)(sum[3] / total); r.t = (float)(sum[4] / total);
        return r;
    }
    u = pv_to_pattern(q, point);
    v = pv_value_at(q, u, hit);
    if (pv_moves_point(q)) point = pv_moved_point(q, u);
    if (v >= q->subpos[last]) return pv_sub_pigment(&q->sub[last], point, hit);
    for (c = 0; c < last && v > q->subpos[c]; c++) continue;
    if (c == 0 || v == q->subpos[c]) return pv_sub_pigment(&q->sub[c], point, hit);
    a = pv_sub_pigment(&q->sub[c - 1], point, hit);
    b = pv_sub_pigment(&q->sub[c], point, hit);
    f = (v - q->subpos[c - 1]) / ((double)q->subpos[c] - q->subpos[c - 1]);
    r.r = (float)(f * b.r + (1 - f) * a.r); r.g = (float)(f * b.g + (1 - f) * a.g);
    r.b = (float)(f * b.b + (1 - f) * a.b); r.f = (float)(f * b.f + (1 - f) * a.f);
    r.t = (float)(f * b.t + (1 - f) * a.t);
    return r;
}

static rt_rgbft pv_pattern_program(rt_vec3 point, const struct rt_hit *hit, void *user)
{
    const pv_patpig *q = (const pv_patpig *)user;
    float c[5];
    rt_rgbft r;
    if (q->blend) return pv_blend_program(q, point, hit);
    pov_color_map_value(&q->map, pv_value_at(q, pv_to_pattern(q, point), hit), c);
    r.r = c[0]; r.g = c[1]; r.b = c[2]; r.f = c[3]; r.t = c[4];
    return r;
}

/* ---- building ---- */
static void pv_unlink_block(void *p)
{
    pv_block *b = (pv_block *)(void *)((char *)p - PV_HDR);
    b->prev->next = b->next;
    b->next->prev = b->prev;
}

static void pv_link_block(pv_block *list, void *p)
{
    pv_block *b = (pv_block *)(void *)((char *)p - PV_HDR);
    b->next = list->next;
    b->prev = list;
    list->next->prev = b;
    list->next = b;
}

static struct pv_patterns *pv_patterns_get(pv_parser *P)
{
    struct pv_patterns *S = P->patterns;
    if (S) return S;
    S = (struct pv_patterns *)pv_zalloc(P, sizeof *S);
    S->kept.next = S->kept.prev = &S->kept;
    S->tables = (pov_pattern_tables *)pv_alloc(P, sizeof *S->tables);
    pov_pattern_tables_init(S->tables);
    S->ntab = 64;
    S->tab = (pv_patpig **)pv_zalloc(P, S->ntab * sizeof *S->tab);
    P->patterns = S;
    return S;
}

static void pv_patterns_rehash(pv_parser *P, struct pv_patterns *S)
{
    pv_patpig **old = S->tab;
    size_t j, n = S->ntab;
    S->ntab *= 2;
    S->tab = (pv_patpig **)pv_zalloc(P, S->ntab * sizeof *S->tab);
    for (j = 0; j < n; j++) {
        size_t t;
        if (!old[j]) continue;
        t = pv_hash((const char *)old[j], sizeof *old[j]) & (S->ntab - 1);
        while (S->tab[t]) t = (t + 1) & (S->ntab - 1);
        S->tab[t] = old[j];
    }
    pv_free(P, old);
}

const pov_pattern_tables *pv_pattern_tables(pv_parser *P)
{
    return pv_patterns_get(P)->tables;
}

int pv_scene_noise_generator(pv_parser *P)
{
    return P->noise_generator ? P->noise_generator : pv_effective_version(P) < 3.5 - 1e-9 ? 1 : 2;
}

/* Whether rt.h's own checker draws it: no turbulence, POV-Ray's default wave, frequency and
   phase, and a transform of scale and translate only. */
static int pv_builtin_checker(const pv_pigment *pg, pv_mat w)
{
    double big = 0;
    int i;
    if (!pg->checker || pg->pat.turbulent || pg->nwarps || pg->pat.wave != POV_WAVE_RAMP || pg->pat.frequency != 0 ||
        pg->pat.phase != 0)
        return 0;
    for (i = 0; i < 3; i++) if (fabs(w[i][i]) > big) big = fabs(w[i][i]);
    for (i = 0; i < 9; i++)
        if (i / 3 != i % 3 && !(fabs(w[i / 3][i % 3]) <= 1e-9 * big)) return 0;
    return 1;
}

/* The colours of a list pattern as a map at the values 0, 1, 2 the pattern takes. */
static void pv_list_map(const pv_pigment *pg, pov_color_map *map)
{
    int k, j, n = pg->pat.kind == POV_PAT_HEXAGON ? 3 : 2;
    map->count = n;
    for (k = 0; k < n; k++) {
        const double *c = k < 2 ? pg->c[k] : pg->c3;
        map->pos[k] = (float)k;
        for (j = 0; j < 5; j++) map->rgbft[k][j] = (float)c[j];
    }
}

/* rt.h's pigment for a pattern pigment whose pattern space is texw * pg->m (texw NULL: the
   world); 0 (nothing written) for the pigments rt.h draws itself: colours and plain
   checkers. */
int pv_pigment_program(pv_parser *P, const pv_pigment *pg, const pv_xf *texw, rt_pigment *out)
{
    struct pv_patterns *S;
    pv_patpig *q;
    pv_xf x;
    unsigned h;
    size_t i;
    int k, opaque = 1;
    if (pg->image) return pv_image_program_of(P, pg, texw, out);
    if (!pg->pattern) return 0;
    if (!pv_xf_of(texw, pg, &x)) pv_fail(P, &pg->pos, "the pigment's transform is singular");
    if (!pg->pmap && pv_builtin_checker(pg, x.m)) return 0;
    if (pg->average && !pg->pmap) pv_fail(P, &pg->pos, "average needs a pigment_map");
    S = pv_patterns_get(P);
    if (pg->pmap) {
        /* the block, then the entries' pigments and positions; padding zeroed: compared as bytes */
        const pv_pigmap *pm = pg->pmap;
        rt_pigment *sub;
        float *subpos;
        q = (pv_patpig *)pv_zalloc(P, sizeof *q + (size_t)pm->count * (sizeof *sub + sizeof *subpos));
        sub = (rt_pigment *)(void *)(q + 1);
        subpos = (float *)(void *)(sub + pm->count);
        for (k = 0; k < pm->count; k++) {
            pv_pigment e = pm->pig[k];
            pv_compose_pair(e.m, e.inv, x.m, x.inv);   /* its own transforms, then all of its owner's */
            pv_compose(e.tail_inv, e.tail_inv, x.inv);
            pv_rt_pigment(P, &e, NULL, &sub[k]);
            subpos[k] = pm->pos[k];
            if (sub[k].program ? !sub[k].opaque
                               : sub[k].color[0].f != 0 || sub[k].color[0].t != 0 || sub[k].color[1].f != 0 ||
                                     sub[k].color[1].t != 0)
                opaque = 0;
        }
        q->blend = pg->average ? 2 : 1;
        memcpy(q->fwd, x.m, sizeof q->fwd);
        q->nsub = pm->count;
        q->sub = sub;
        q->subpos = subpos;
    } else {
        q = (pv_patpig *)pv_zalloc(P, sizeof *q);   /* padding too: compared as bytes */
    }
    q->pat = pg->pat;
    pv_pattern_resolve(P, &q->pat);
    if (!q->pat.noise_generator)
        q->pat.noise_generator = pv_scene_noise_generator(P);
    if (P->number_of_waves) q->pat.number_of_waves = P->number_of_waves;
    pov_pattern_normalize(&q->pat);
    if (pv_is_list_pattern(q->pat.kind)) pv_list_map(pg, &q->map);
    else if (pg->map) q->map = *pg->map;
    else pov_color_map_default(q->pat.kind, &q->map);
    pv_warps_build(pg, texw, q->inv, &q->warps);
    q->tables = S->tables;
    h = pv_hash((const char *)q, sizeof *q);
    for (i = h & (S->ntab - 1); S->tab[i]; i = (i + 1) & (S->ntab - 1))
        if (memcmp(S->tab[i], q, sizeof *q) == 0) break;
    if (S->tab[i]) {
        pv_free(P, q);
        q = S->tab[i];
    } else {
        S->tab[i] = q;
        if (2 * ++S->n > S->ntab) pv_patterns_rehash(P, S);
    }
    for (k = 0; !q->blend && k < q->map.count; k++)
        if (q->map.rgbft[k][3] != 0 || q->map.rgbft[k][4] != 0) opaque = 0;
    out->program = pv_pattern_program;
    out->user = q;
    out->opaque = opaque;
    return 1;
}

/* rt.h's material map of a texture_map: the materials around the pattern's value (searched
   as a colour map is) and their shares; average: all of them, by weight. */
static int pv_texmap_program(rt_vec3 *at, const struct rt_hit *hit, void *user, int *ids, float *w)
{
    rt_vec3 point = *at;
    const pv_patpig *q = (const pv_patpig *)user;
    pov_vec3 u;
    double v, f, total = 0;
    int c, last = q->nsub - 1;
    if (q->blend == 4) {
        if (pv_moves_point(q)) *at = pv_moved_point(q, pv_to_pattern(q, point));
        for (c = 0; c <= last; c++) total += q->subpos[c];
        for (c = 0; c <= last; c++) {
            ids[c] = q->ids[c];
            w[c] = (float)(q->subpos[c] / total);
        }
        return q->nsub;
    }
    u = pv_to_pattern(q, point);
    v = pv_value_at(q, u, hit);
    if (pv_moves_point(q)) *at = pv_moved_point(q, u);
    w[0] = 1;
    if (v >= q->subpos[last]) { ids[0] = q->ids[last]; return 1; }
    for (c = 0; c < last && v > q->subpos[c]; c++) continue;
    if (c == 0 || v == q->subpos[c]) { ids[0] = q->ids[c]; return 1; }
    f = (v - q->subpos[c - 1]) / ((double)q->subpos[c] - q->subpos[c - 1]);
    /* the upper one first, as POV-Ray shades them: a slope pattern in the second sees the
       normal the first perturbed (rt_material.map) */
    ids[0] = q->ids[c];
    w[0] = (float)f;
    ids[1] = q->ids[c - 1];
    w[1] = (float)(1 - f);
    return 2;
}

/* The material of a pattern texture T (texture_map or average) whose textures are the
   materials ids: its map program and block. */
void pv_texture_map_material(pv_parser *P, const pv_texture *T, const pv_xf *texw, const int *ids, rt_material *m)
{
    const pv_pigment *pg = &T->pat;
    const pv_texmap *tm = T->tmap;
    struct pv_patterns *S = pv_patterns_get(P);
    pv_patpig *q;
    pv_xf x;
    float *pos;
    int *qids, k;
    size_t i;
    if (pg->image) { pv_material_map_material(P, T, texw, ids, m); return; }
    if (!pv_xf_of(texw, pg, &x)) pv_fail(P, &T->pos, "the texture's transform is singular");
    q = (pv_patpig *)pv_zalloc(P, sizeof *q + (size_t)tm->count * (sizeof *pos + sizeof *qids));
    pos = (float *)(void *)(q + 1);
    qids = (int *)(void *)(pos + tm->count);
    for (k = 0; k < tm->count; k++) {
        pos[k] = tm->pos[k];
        qids[k] = ids[k];
    }
    q->pat = pg->pat;
    pv_pattern_resolve(P, &q->pat);
    if (!q->pat.noise_generator)
        q->pat.noise_generator = pv_scene_noise_generator(P);
    if (P->number_of_waves) q->pat.number_of_waves = P->number_of_waves;
    pov_pattern_normalize(&q->pat);
    pv_warps_build(pg, texw, q->inv, &q->warps);
    memcpy(q->fwd, x.m, sizeof q->fwd);
    q->tables = S->tables;
    q->blend = pg->average ? 4 : 3;
    q->nsub = tm->count;
    q->subpos = pos;
    q->ids = qids;
    /* kept with the pattern pigments (it points into itself, so it equals none of them) */
    i = pv_hash((const char *)q, sizeof *q) & (S->ntab - 1);
    while (S->tab[i]) i = (i + 1) & (S->ntab - 1);
    S->tab[i] = q;
    if (2 * ++S->n > S->ntab) pv_patterns_rehash(P, S);
    m->pigment = rt_material_default().pigment;
    m->finish = rt_material_default().finish;
    m->map = pv_texmap_program;
    m->map_user = q;
}

/* The rt.h pigment of *pg in pattern space texw * pg->m (texw NULL: the world): a solid
   colour, rt.h's checker, or a pigment program. */
void pv_rt_pigment(pv_parser *P, const pv_pigment *pg, const pv_xf *texw, rt_pigment *out)
{
    int k;
    memset(out, 0, sizeof *out);
    out->type = pg->checker ? RT_PIGMENT_CHECKER : RT_PIGMENT_SOLID;
    for (k = 0; k < 2; k++) {
        const double *c = pg->c[k];
        out->color[k].r = (float)c[0]; out->color[k].g = (float)c[1];
        out->color[k].b = (float)c[2]; out->color[k].f = (float)c[3];
        out->color[k].t = (float)c[4];
    }
    out->scale = rt_vec(1, 1, 1);
    if (pg->uv) texw = NULL;           /* in uv space */
    if (pv_pigment_program(P, pg, texw, out)) {
        out->type = RT_PIGMENT_SOLID;          /* pattern pigments */
        memset(out->color, 0, sizeof out->color);
    } else if (pg->checker) {
        pv_mat w;
        memcpy(w, pg->m, sizeof w);
        if (texw) pv_compose(w, (double (*)[4])texw->m, w);
        out->scale = rt_vec(w[0][0], w[1][1], w[2][2]);
        out->translate = rt_vec(w[0][3], w[1][3], w[2][3]);
    } else {
        out->color[1] = out->color[0];
    }
    if (pg->uv) pv_uv_pigment(P, pg, out);
}

/* Moves the pattern pigments' blocks out of the parser's memory into the scene's; called
   last, when nothing can fail any more. */
void pv_patterns_keep(pv_parser *P, pov_scene *out)
{
    struct pv_patterns *S = P->patterns;
    size_t i;
    if (!S) return;
    for (i = 0; i < S->ntab; i++)
        if (S->tab[i]) { pv_unlink_block(S->tab[i]); pv_link_block(&S->kept, S->tab[i]); }
    pv_unlink_block(S->tables);
    pv_link_block(&S->kept, S->tables);
    pv_unlink_block(S);
    S->tab = NULL;                     /* stays with the parser, freed with it */
    S->tables = NULL;
    P->patterns = NULL;
    out->patterns = S;
}

void pv_patterns_release(void *kept)
{
    struct pv_patterns *S = (struct pv_patterns *)kept;
    pv_block *b;
    if (!S) return;
    b = S->kept.next;
    while (b != &S->kept) {
        pv_block *n = b->next;
        free(b);
        b = n;
    }
    free((char *)S - PV_HDR);
}
