/* normal.c - normal { ... }: POV-Ray 3.7's perturbed normals, read here and computed at
   render time through rt.h's normal programs (rt_material.normal).

   A normal is a pattern with its modifiers (read by pigment.c's pv_pigment_item), an
   amount (bump_size, float, default 0.5), an accuracy (float, default 0.02), and optionally
   a slope_map or a normal_map. POV-Ray perturbs the unit normal, already facing the ray, in
   the pattern's space: the normal goes in by the transpose of the pattern's transform and
   is made unit again (so a uniform scale does not change the bump slopes), is perturbed,
   and comes back by the inverse transpose; rt.h normalises it.
     bumps     n += A D(Q)              dents  n += A N(Q)^3 D(Q)
     wrinkles  n += A sum_k=0..9 |D(2^k Q)| / 2^k (per component)
     ripples, waves: n += sum_i A cyc(L_i F + phase) / (L_i waves) (Q - S_i), waves with its
               per-source frequencies f_i (cyc(L_i F f_i + phase) / f_i)
     quilted   n += A q(|v|) v, v = Q - floor(Q) - 1/2
     facets    (normals only) the nearest cell point of the normal (or, with coords, of
               the point) decides the facet
     others    four samples of the pattern's value v (its wave form included, through the
               slope_map if there is one) at Q + accuracy p_i around the warped point Q,
               not warped again: n += sum_i v_i (-5 A 0.02 / accuracy) p_i.
   Q is the point in pattern space after the turbulence warp; D is DNoise, N the noise of
   the pattern's generator. A normal_map looks the pattern's value up among its entries,
   perturbs the normal by the two normals around it and blends the results linearly.
   The programs and their tables live as long as the scene (pv_keep). */
#include "pv.h"

#include <math.h>
#include <stdio.h>
#include <string.h>

#define PV_SLOPE_MAX 256
#define PV_NMAP_MAX 256

struct pv_slope_map {
    int count;
    float pos[PV_SLOPE_MAX];       /* POV-Ray's map positions are floats */
    double h[PV_SLOPE_MAX], s[PV_SLOPE_MAX];
};

struct pv_normal_map {
    int count;
    float pos[PV_NMAP_MAX];
    pv_normal n[PV_NMAP_MAX];
};

/* What a normal program reads: everything resolved, compared as bytes for sharing. */
typedef struct pv_nprog {
    pov_pattern pat;
    int facets;
    double inv[3][4];              /* world to pattern space */
    double fwd[3][3];              /* pattern to world, linear part */
    double winv[3][4];             /* world to the frame of the last warp */
    pv_warps warps;
    double amount, accuracy, fsize, fcoords, fmetric;
    struct pv_slope_map slope;     /* count 0: none */
    int nmap, average;             /* average: the map's normals, weighted by mpos */
    float mpos[PV_NMAP_MAX];
    const struct pv_nprog *sub[PV_NMAP_MAX];
    const pov_pattern_tables *tables;
    const void *bump;              /* bump_map's image; NULL: none */
} pv_nprog;

struct pv_normals {
    pov_pattern_tables *tables;    /* pv_keep: the scene's */
    pv_nprog **tab;                /* open addressing, for sharing equal programs */
    size_t ntab, n;
};

void pv_normal_default(pv_normal *N)
{
    memset(N, 0, sizeof *N);
    pv_pigment_default(&N->pig);
    pv_identity(N->map_m);
    pv_identity(N->map_inv);
    N->amount = 0.5f;
    N->accuracy = 0.02f;
    N->facets_size = 0.1;
    N->facets_metric = 2;
}

void pv_normal_transform(pv_normal *N, pv_mat t, pv_mat tinv)
{
    if (N->on && N->uv_tex) pv_compose(N->uv_m, t, N->uv_m);
    if (N->on) pv_pigment_transform(&N->pig, t, tinv);
}

/* ---- reading ---- */
static int pv_normal_body(pv_parser *P, pv_normal *N, int end);

/* slope_map { [v <height, slope>] ... }; P->tok is slope_map */
static void pv_parse_slope_map(pv_parser *P, struct pv_slope_map *m)
{
    pv_pos start = P->tok.pos;
    m->count = 0;
    pv_expect(P, '{');
    pv_enter(P);
    for (;;) {
        double v;
        pv_val hs;
        pv_pos pos;
        pv_next(P);
        pos = P->tok.pos;
        if (P->tok.type == '}') break;
        if (P->tok.type != '[') pv_expected(P, "'[' (a slope_map entry) or '}'");
        v = pv_float(P);
        pv_comma(P);
        pv_express(P, &hs);
        if (hs.n != 2) pv_fail(P, &pos, "a slope_map entry needs a 2-vector <height, slope>");
        pv_expect(P, ']');
        if (m->count >= PV_SLOPE_MAX) pv_fail(P, &pos, "a slope_map has more than %d entries", PV_SLOPE_MAX);
        m->pos[m->count] = (float)v;
        if (m->count > 0 && m->pos[m->count] < m->pos[m->count - 1])
            pv_fail(P, &pos, "slope_map entries out of order (%g after %g)", v, (double)m->pos[m->count - 1]);
        m->h[m->count] = hs.v[0];
        m->s[m->count] = hs.v[1];
        m->count++;
    }
    if (m->count == 0) pv_fail(P, &start, "a slope_map needs at least one entry");
    pv_leave(P);
}

/* normal_map { [v NORMAL_ITEMS] ... }; P->tok is normal_map. Each entry starts from the
   #default normal, as in POV-Ray. */
static void pv_parse_normal_map(pv_parser *P, struct pv_normal_map *m, int average)
{
    pv_pos start = P->tok.pos;
    m->count = 0;
    pv_expect(P, '{');
    pv_enter(P);
    for (;;) {
        pv_normal *e;
        double v;
        pv_pos pos;
        pv_next(P);
        pos = P->tok.pos;
        if (P->tok.type == '}') break;
        if (P->tok.type != '[') pv_expected(P, "'[' (a normal_map entry) or '}'");
        if (m->count >= PV_NMAP_MAX) pv_fail(P, &pos, "a normal_map has more than %d entries", PV_NMAP_MAX);
        /* average: a weight, 1 where left out, in any order */
        pv_next(P);
        pv_unget(P);
        v = average && !pv_starts_expr(P, &P->tok) ? 1 : pv_float(P);
        pv_comma(P);
        m->pos[m->count] = (float)v;
        if (!average && m->count > 0 && m->pos[m->count] < m->pos[m->count - 1])
            pv_fail(P, &pos, "normal_map entries out of order (%g after %g)", v, (double)m->pos[m->count - 1]);
        e = &m->n[m->count];
        *e = P->deftex.nrm;
        if (!e->on) pv_normal_default(e);
        e->on = 1;
        e->pig.pos = pos;
        pv_normal_body(P, e, ']');
        m->count++;
    }
    if (m->count == 0) pv_fail(P, &start, "a normal_map needs at least one entry");
    pv_leave(P);
}

/* A pattern keyword at P->tok starts the normal's pattern, with its optional amount. */
static void pv_normal_pattern(pv_parser *P, pv_normal *N, int kind)
{
    int kw = P->tok.kw;
    N->pig.pattern = 1;
    N->bump = NULL;
    N->pig.pos = P->tok.pos;
    N->pig.pat = pov_pattern_init((pov_pattern_kind)kind);
    N->pig.pat.noise_generator = 0;    /* the scene's, resolved when it is built */
    N->pig.map = NULL;
    N->facets = 0;
    N->map = NULL;
    pv_pattern_args(P, &N->pig.pat);
    if (kind == POV_PAT_CHECKER || kind == POV_PAT_HEXAGON || kind == POV_PAT_BRICK || kind == POV_PAT_OBJECT) {
        /* checker normal { } normal { }: a normal_map at the values 0, 1 (and 2); object's
           list is in its braces */
        int k, n = kind == POV_PAT_HEXAGON ? 3 : 2;
        struct pv_normal_map *m = NULL;
        for (k = 0; k < n; k++) {
            pv_next(P);
            if (P->tok.type != TK_KW || P->tok.kw != K_normal) { pv_unget(P); break; }
            if (!m) m = (struct pv_normal_map *)pv_zalloc(P, sizeof *m);
            m->n[k] = P->deftex.nrm;
            pv_parse_normal(P, &m->n[k]);
            m->pos[k] = (float)k;
            m->count = k + 1;
            pv_comma(P);
        }
        if (m) {
            if (m->count < n)
                pv_fail(P, &N->pig.pos, "%s as a normal needs %d normals in its list (have %d)", pv_kw_name(kw), n, m->count);
            N->map = m;
            memcpy(N->map_m, N->pig.m, sizeof N->map_m);
            memcpy(N->map_inv, N->pig.inv, sizeof N->map_inv);
        }
        if (kind == POV_PAT_OBJECT) {
            pv_expect(P, '}');
            pv_leave(P);
        }
        if (m) return;
    }
    pv_comma(P);                       /* POV-Ray allows one before the amount of any pattern */
    pv_next(P);
    pv_unget(P);
    if (pv_starts_expr(P, &P->tok)) N->amount = (float)pv_float(P);
}

/* The items of a normal up to `end` ('}' or ']'); P is inside the block. */
static int pv_normal_body(pv_parser *P, pv_normal *N, int end)
{
    int first = 1;
    for (;;) {
        pv_pos pos;
        int kw, kind;
        pv_next(P);
        pos = P->tok.pos;
        if (P->tok.type == end) break;
        if (first && P->tok.type == TK_IDENT) {
            pv_sym *e = pv_tok_sym(P, &P->tok);
            if (e && e->type == S_NORMAL) {
                *N = *(const pv_normal *)e->ptr;
                first = 0;
                continue;
            }
        }
        first = 0;
        if (P->tok.type != TK_KW) pv_expected(P, "a pattern, a pattern modifier, bump_size, a transform or the end of the normal");
        kw = P->tok.kw;
        kind = pv_pattern_kind_of(kw);
        if (kind == POV_PAT_SLOPE) pv_unsupported(P, &P->tok.pos, "slope in a normal", "is not supported by rt");
        if (kind >= 0) { pv_normal_pattern(P, N, kind); continue; }
        if (pv_is_transform_kw(kw)) {
            pv_mat t, tinv;
            pv_transform_pair(P, kw, t, tinv);
            pv_pigment_transform(&N->pig, t, tinv);
            continue;
        }
        switch (kw) {
        case K_uv_mapping: {           /* as POV-Ray: the rest of the body a normal of its own, seen at the uv */
            int r = pv_normal_body(P, N, end);
            N->pig.uv = 1;
            N->pig.uv_pos = pos;
            return r;
        }
        case K_facets:
            N->facets = 1;
            N->pig.pattern = 0;
            N->bump = NULL;
            continue;
        case K_size: N->facets_size = pv_float(P); continue;
        case K_coords: N->facets_coords = pv_float(P); continue;
        case K_metric:
            if (N->facets) {
                double v[3];
                pv_vector(P, v);
                N->facets_metric = v[0];
                continue;
            }
            break;
        case K_bump_size: N->amount = (float)pv_float(P); continue;
        case K_bump_map:
            N->bump = pv_parse_bump_map(P, &N->amount);
            N->pig.pattern = 0;
            N->facets = 0;
            continue;
        case K_accuracy: N->accuracy = (float)pv_float(P); continue;
        case K_no_bump_scale: {        /* only for bump_map images */
            pv_next(P);
            pv_unget(P);
            if (pv_starts_expr(P, &P->tok)) pv_float(P);
            continue;
        }
        case K_slope_map: {
            struct pv_slope_map *m = (struct pv_slope_map *)pv_zalloc(P, sizeof *m);
            pv_parse_slope_map(P, m);
            N->slope = m;
            continue;
        }
        case K_normal_map: {
            struct pv_normal_map *m = (struct pv_normal_map *)pv_zalloc(P, sizeof *m);
            pv_parse_normal_map(P, m, N->pig.average);
            N->map = m;
            memcpy(N->map_m, N->pig.m, sizeof N->map_m);
            memcpy(N->map_inv, N->pig.inv, sizeof N->map_inv);
            continue;
        }
        case K_color_map: case K_colour_map:
            pv_fail(P, &pos, "a color_map is not allowed in a normal");
        }
        if (pv_pigment_item(P, &N->pig)) {   /* pattern modifiers: pigment.c */
            if (kw == K_function) {    /* the function pattern: its amount may follow, as any pattern's */
                pv_comma(P);
                pv_next(P);
                pv_unget(P);
                if (pv_starts_expr(P, &P->tok)) N->amount = (float)pv_float(P);
            }
            continue;
        }
        pv_expected(P, "a pattern, a pattern modifier, bump_size, a transform or the end of the normal");
    }
    return 0;
}

void pv_parse_normal(pv_parser *P, pv_normal *N)
{
    pv_pos pos = P->tok.pos;
    if (!N->on) pv_normal_default(N);
    N->on = 1;
    N->pig.pos = pos;
    pv_expect(P, '{');
    pv_enter(P);
    pv_normal_body(P, N, '}');
    pv_leave(P);
}

/* ---- at render time ---- */
static const double pv_pyramid[4][3] = {
    {0.942809041, -0.333333333, 0}, {-0.471404521, -0.333333333, 0.816496581},
    {-0.471404521, -0.333333333, -0.816496581}, {0, 1, 0}};

static double pv_cyc(double v)
{
    if (v >= 0) return sin(2 * 3.14159265358979323846 * (v - floor(v)));
    return -sin(2 * 3.14159265358979323846 * (-(v + floor(-v))));
}

/* POV-Ray's slope_map: Hermite interpolation of the heights with the slopes between the
   entries around v, the slopes per unit of the fraction between them (not per unit of v) */
static double pv_slope_value(const struct pv_slope_map *m, double v)
{
    int c, last = m->count - 1;
    double d, a, a2, a3;
    if (v <= m->pos[0]) return m->h[0];
    if (v >= m->pos[last]) return m->h[last];
    for (c = 1; c < last && v > m->pos[c]; c++) continue;
    d = (double)m->pos[c] - m->pos[c - 1];
    if (d <= 0) return m->h[c];
    a = (v - m->pos[c - 1]) / d;
    a2 = a * a;
    a3 = a2 * a;
    return m->h[c - 1] * (2 * a3 - 3 * a2 + 1) + m->h[c] * (3 * a2 - 2 * a3) +
           (m->s[c - 1] * (a3 - 2 * a2 + a) + m->s[c] * (a3 - a2));
}

static pov_vec3 pv_v3(double x, double y, double z)
{
    pov_vec3 v;
    v.x = x; v.y = y; v.z = z;
    return v;
}

/* ripples and waves as normals: the sources as pattern.c's */
static void pv_ripples_normal(const pv_nprog *q, pov_vec3 Q, int waves, double n[3])
{
    const pov_pattern *pat = &q->pat;
    double F = pat->frequency, phi = pat->phase;
    int i;
    for (i = 0; i < pat->number_of_waves; i++) {
        pov_vec3 d, r;
        double L, f, k;
        pov_wave_source(q->tables, i, 1, &d, &f);
        r = pv_v3(Q.x - d.x, Q.y - d.y, Q.z - d.z);
        L = sqrt(r.x * r.x + r.y * r.y + r.z * r.z);
        if (L == 0) L = 1;
        k = waves ? pv_cyc(L * F * f + phi) / f : pv_cyc(L * F + phi);
        k = q->amount * k / (L * pat->number_of_waves);
        n[0] += k * r.x; n[1] += k * r.y; n[2] += k * r.z;
    }
}

static double pv_quirk_floor(double v) { return v >= 0 ? floor(v) : -floor(-v) - 1; }

/* facets: the nearest cell point to t among crackle's 81 cubes; metric 1 is the signed
   sum, as in POV-Ray */
static pov_vec3 pv_facet_point(const pv_nprog *q, pov_vec3 t)
{
    const pov_noise *no = &q->tables->noise;
    double M = q->fmetric, best = HUGE_VAL, bx = floor(t.x - 1e-10), by = floor(t.y - 1e-10), bz = floor(t.z - 1e-10);
    pov_vec3 out = t;
    int ox, oy, oz;
    for (ox = -2; ox <= 2; ox++)
        for (oy = -2; oy <= 2; oy++)
            for (oz = -2; oz <= 2; oz++) {
                int far = (ox == -2 || ox == 2) + (oy == -2 || oy == 2) + (oz == -2 || oz == 2);
                double cx = bx + ox, cy = by + oy, cz = bz + oz, dx, dy, dz, d;
                unsigned h;
                pov_vec3 c;
                if (far > 1) continue;
                h = no->hash[no->hash[no->hash[(unsigned)(int)cx & 4095u] ^ ((unsigned)(int)cy & 4095u)] ^
                             ((unsigned)(int)cz & 4095u)];
                c = pv_v3(cx + q->tables->rands[h], cy + q->tables->rands[h + 1], cz + q->tables->rands[h + 2]);
                dx = c.x - t.x; dy = c.y - t.y; dz = c.z - t.z;
                if (M == 2) d = dx * dx + dy * dy + dz * dz;
                else if (M == 1) d = dx + dy + dz;
                else d = pow(fabs(dx), M) + pow(fabs(dy), M) + pow(fabs(dz), M);
                if (d < best) { best = d; out = c; }
            }
    return out;
}

static void pv_perturb(const pv_nprog *q, const double pw[3], double n[3]);

/* The normal map: the two entries around the pattern's value, blended */
static void pv_perturb_map(const pv_nprog *q, pov_vec3 P, const double pw[3], double n[3])
{
    double v = pov_pattern_value(q->tables, &q->pat, P), a[3], len;
    int c, k, last = q->nmap - 1;
    for (c = 0; c <= last && v > q->mpos[c]; c++) continue;
    if (c > last) c = last;
    memcpy(a, n, sizeof a);
    pv_perturb(q->sub[c], pw, n);
    if (c > 0 && v > q->mpos[0] && v < q->mpos[last] && q->mpos[c] != q->mpos[c - 1]) {
        double f = (v - q->mpos[c - 1]) / ((double)q->mpos[c] - q->mpos[c - 1]);
        pv_perturb(q->sub[c - 1], pw, a);
        for (k = 0; k < 3; k++) n[k] = f * n[k] + (1 - f) * a[k];
    }
    len = sqrt(n[0] * n[0] + n[1] * n[1] + n[2] * n[2]);
    if (len > 0) for (k = 0; k < 3; k++) n[k] /= len;
}

/* average: the mean of the entries' perturbed normals, weighted, made unit */
static void pv_perturb_average(const pv_nprog *q, const double pw[3], double n[3])
{
    double sum[3] = {0, 0, 0}, total = 0, len;
    int c, k;
    for (c = 0; c < q->nmap; c++) {
        double a[3];
        memcpy(a, n, sizeof a);
        pv_perturb(q->sub[c], pw, a);
        for (k = 0; k < 3; k++) sum[k] += q->mpos[c] * a[k];
        total += q->mpos[c];
    }
    if (total == 0) return;
    len = sqrt(sum[0] * sum[0] + sum[1] * sum[1] + sum[2] * sum[2]);
    if (len > 0) for (k = 0; k < 3; k++) n[k] = sum[k] / len;
}

/* n (world space, unit, facing the ray) perturbed at the world point pw */
static void pv_perturb(const pv_nprog *q, const double pw[3], double n[3])
{
    const pov_pattern *pat = &q->pat;
    const pov_noise *no = &q->tables->noise;
    double m[3], len, A = q->amount;
    pov_vec3 P, Q;
    int i, k;
    P = pv_v3(q->inv[0][0] * pw[0] + q->inv[0][1] * pw[1] + q->inv[0][2] * pw[2] + q->inv[0][3],
              q->inv[1][0] * pw[0] + q->inv[1][1] * pw[1] + q->inv[1][2] * pw[2] + q->inv[1][3],
              q->inv[2][0] * pw[0] + q->inv[2][1] * pw[1] + q->inv[2][2] * pw[2] + q->inv[2][3]);
    if (q->warps.n)
        P = pv_warps_apply(&q->warps, q->tables, pv_v3(q->winv[0][0] * pw[0] + q->winv[0][1] * pw[1] + q->winv[0][2] * pw[2] + q->winv[0][3],
                                                q->winv[1][0] * pw[0] + q->winv[1][1] * pw[1] + q->winv[1][2] * pw[2] + q->winv[1][3],
                                                q->winv[2][0] * pw[0] + q->winv[2][1] * pw[1] + q->winv[2][2] * pw[2] + q->winv[2][3]));
    if (q->average) { pv_perturb_average(q, pw, n); return; }
    if (q->nmap) { pv_perturb_map(q, P, pw, n); return; }
    for (i = 0; i < 3; i++) m[i] = q->fwd[0][i] * n[0] + q->fwd[1][i] * n[1] + q->fwd[2][i] * n[2];
    len = sqrt(m[0] * m[0] + m[1] * m[1] + m[2] * m[2]);
    if (!(len > 0)) return;
    for (i = 0; i < 3; i++) m[i] /= len;
    Q = P;
    if (!q->bump && !q->facets && pat->turbulent && pat->kind != POV_PAT_MARBLE && pat->kind != POV_PAT_WOOD)
        Q = pov_turbulence_warp(no, P, &pat->turb);
    if (q->bump) {
        double qp[3];
        qp[0] = P.x; qp[1] = P.y; qp[2] = P.z;
        pv_bump_map_normal(q->bump, qp, A, m);
    } else if (q->facets) {
        double s = q->fsize;
        pov_vec3 t = q->fcoords != 0 ? Q : pv_v3(m[0], m[1], m[2]), c;
        t = s < 1e-6 ? pv_v3(t.x * 1e6, t.y * 1e6, t.z * 1e6) : pv_v3(t.x / s, t.y / s, t.z / s);
        c = pv_facet_point(q, t);
        if (q->fcoords != 0) {
            pov_vec3 g = pov_dnoise(no, c);
            double gn = g.x * m[0] + g.y * m[1] + g.z * m[2];
            m[0] += q->fcoords * (g.x - gn * m[0]);
            m[1] += q->fcoords * (g.y - gn * m[1]);
            m[2] += q->fcoords * (g.z - gn * m[2]);
        } else {
            m[0] = c.x; m[1] = c.y; m[2] = c.z;
        }
    } else switch (pat->kind) {
    case POV_PAT_BUMPS: case POV_PAT_DENTS: {
        pov_vec3 d = pov_dnoise(no, Q);
        double f = A;
        if (pat->kind == POV_PAT_DENTS) {
            double v = pov_noise_value(no, Q, pat->noise_generator);
            f = A * v * v * v;
        }
        m[0] += f * d.x; m[1] += f * d.y; m[2] += f * d.z;
        break;
    }
    case POV_PAT_WRINKLES: {
        double s = 1, sum[3] = {0, 0, 0};
        for (k = 0; k < 10; k++, s *= 2) {
            pov_vec3 d = pov_dnoise(no, pv_v3(Q.x * s, Q.y * s, Q.z * s));
            sum[0] += fabs(d.x) / s; sum[1] += fabs(d.y) / s; sum[2] += fabs(d.z) / s;
        }
        for (k = 0; k < 3; k++) m[k] += A * sum[k];
        break;
    }
    case POV_PAT_RIPPLES: pv_ripples_normal(q, Q, 0, m); break;
    case POV_PAT_WAVES: pv_ripples_normal(q, Q, 1, m); break;
    case POV_PAT_QUILTED: {
        double v[3], t, c0 = pat->control0, c1 = pat->control1, f;
        v[0] = Q.x - pv_quirk_floor(Q.x) - 0.5;
        v[1] = Q.y - pv_quirk_floor(Q.y) - 0.5;
        v[2] = Q.z - pv_quirk_floor(Q.z) - 0.5;
        t = sqrt(v[0] * v[0] + v[1] * v[1] + v[2] * v[2]);
        f = (t * t * t + 3 * t * (1 - t) * (1 - t) * c0 + 3 * t * t * (1 - t) * c1) * 1.154700538;
        for (k = 0; k < 3; k++) m[k] += A * v[k] * f;
        break;
    }
    default: {
        /* the samples are not warped again: only the patterns' own use of the turbulence
           stays (marble, wood, the spirals) */
        pov_pattern s = *pat;
        double K = A * -5.0 * (0.02 / q->accuracy);
        s.turb_warped = 1;
        for (i = 0; i < 4; i++) {
            const double *d = pv_pyramid[i];
            double v = pov_pattern_value(q->tables, &s, pv_v3(Q.x + q->accuracy * d[0], Q.y + q->accuracy * d[1],
                                                              Q.z + q->accuracy * d[2]));
            if (q->slope.count) v = pv_slope_value(&q->slope, v);
            for (k = 0; k < 3; k++) m[k] += v * K * d[k];
        }
    }
    }
    for (i = 0; i < 3; i++) n[i] = q->inv[0][i] * m[0] + q->inv[1][i] * m[1] + q->inv[2][i] * m[2];
    len = sqrt(n[0] * n[0] + n[1] * n[1] + n[2] * n[2]);
    if (len > 0) for (i = 0; i < 3; i++) n[i] /= len;
}

static rt_vec3 pv_normal_prog(rt_vec3 point, const struct rt_hit *hit, rt_vec3 nr, void *user)
{
    double p[3], n[3];
    (void)hit;
    p[0] = point.x; p[1] = point.y; p[2] = point.z;
    n[0] = nr.x; n[1] = nr.y; n[2] = nr.z;
    pv_perturb((const pv_nprog *)user, p, n);
    return rt_vec((rt_real)n[0], (rt_real)n[1], (rt_real)n[2]);
}

/* ---- building ---- */
static struct pv_normals *pv_normals_get(pv_parser *P)
{
    struct pv_normals *S = P->normals;
    if (S) return S;
    S = (struct pv_normals *)pv_zalloc(P, sizeof *S);
    S->tables = (pov_pattern_tables *)pv_keep(P, sizeof *S->tables);
    pov_pattern_tables_init(S->tables);
    S->ntab = 64;
    S->tab = (pv_nprog **)pv_zalloc(P, S->ntab * sizeof *S->tab);
    P->normals = S;
    return S;
}

/* The shared program equal to q (q is freed), or q, now in the table. */
static const pv_nprog *pv_nprog_share(pv_parser *P, struct pv_normals *S, pv_nprog *q)
{
    pv_nprog *k;
    unsigned h = pv_hash((const char *)q, sizeof *q);
    size_t i;
    for (i = h & (S->ntab - 1); S->tab[i]; i = (i + 1) & (S->ntab - 1))
        if (memcmp(S->tab[i], q, sizeof *q) == 0) {
            pv_free(P, q);
            return S->tab[i];
        }
    k = (pv_nprog *)pv_keep(P, sizeof *k);
    memcpy(k, q, sizeof *k);
    pv_free(P, q);
    S->tab[i] = k;
    if (2 * ++S->n > S->ntab) {        /* rehash */
        pv_nprog **old = S->tab;
        size_t j, n = S->ntab;
        S->ntab *= 2;
        S->tab = (pv_nprog **)pv_zalloc(P, S->ntab * sizeof *S->tab);
        for (j = 0; j < n; j++) {
            size_t t;
            if (!old[j]) continue;
            t = pv_hash((const char *)old[j], sizeof *old[j]) & (S->ntab - 1);
            while (S->tab[t]) t = (t + 1) & (S->ntab - 1);
            S->tab[t] = old[j];
        }
        pv_free(P, old);
    }
    return k;
}

/* s into the zeroed *d member by member, so that padding stays zero: programs are compared
   as bytes */
static void pv_pattern_copy(pov_pattern *d, const pov_pattern *s)
{
    d->kind = s->kind; d->noise_generator = s->noise_generator; d->wave = s->wave;
    d->frequency = s->frequency; d->phase = s->phase; d->exponent = s->exponent;
    d->turbulent = s->turbulent;
    d->turb.amount = s->turb.amount; d->turb.octaves = s->turb.octaves;
    d->turb.omega = s->turb.omega; d->turb.lambda = s->turb.lambda;
    d->gradient = s->gradient; d->agate_turb = s->agate_turb; d->metric = s->metric;
    d->offset = s->offset; d->form = s->form; d->solid = s->solid;
    d->control0 = s->control0; d->control1 = s->control1; d->brick_size = s->brick_size;
    d->mortar = s->mortar; d->number_of_waves = s->number_of_waves;
    d->iterations = s->iterations; d->fractal_exponent = s->fractal_exponent;
    d->julia[0] = s->julia[0]; d->julia[1] = s->julia[1];
    d->magnet_type = s->magnet_type; d->magnet_julia = s->magnet_julia;
    d->exterior_type = s->exterior_type; d->interior_type = s->interior_type;
    d->exterior_factor = s->exterior_factor; d->interior_factor = s->interior_factor;
    d->arms = s->arms; d->tiling = s->tiling;
    d->function = s->function; d->fn = s->fn;
}

/* x: N's pattern space in the world's, texw N's owner's (NULL: the world) */
static const pv_nprog *pv_nprog_build(pv_parser *P, const pv_normal *N, const pv_xf *x, const pv_xf *texw, int depth)
{
    struct pv_normals *S = pv_normals_get(P);
    pv_nprog *q;
    pov_pattern pat = N->pig.pattern ? N->pig.pat : pov_pattern_init(POV_PAT_BUMPS);
    int i, j;
    if (depth > 16) pv_fail(P, &N->pig.pos, "normal_maps nested too deep");
    q = (pv_nprog *)pv_zalloc(P, sizeof *q);   /* padding too: compared as bytes */
    pv_pattern_resolve(P, &pat);
    pv_pattern_copy(&q->pat, &pat);
    if (!q->pat.noise_generator)
        q->pat.noise_generator = P->noise_generator ? P->noise_generator : pv_effective_version(P) < 3.5 - 1e-9 ? 1 : 2;
    if (P->number_of_waves) q->pat.number_of_waves = P->number_of_waves;
    pov_pattern_normalize(&q->pat);
    q->facets = N->facets;
    q->bump = N->bump;
    memcpy(q->inv, x->inv, sizeof x->inv);
    for (i = 0; i < 3; i++)
        for (j = 0; j < 3; j++) q->fwd[i][j] = x->m[i][j];
    pv_warps_build(&N->pig, texw, q->winv, &q->warps);
    q->amount = N->amount;
    q->accuracy = N->accuracy;
    q->fsize = N->facets_size;
    q->fcoords = N->facets_coords;
    q->fmetric = N->facets_metric;
    if (N->slope) {
        q->slope.count = N->slope->count;
        memcpy(q->slope.pos, N->slope->pos, sizeof q->slope.pos);
        memcpy(q->slope.h, N->slope->h, sizeof q->slope.h);
        memcpy(q->slope.s, N->slope->s, sizeof q->slope.s);
    }
    q->tables = S->tables;
    if (N->map) {
        /* the transforms after the map apply to its entries too */
        pv_xf after;
        pv_compose(after.m, (double (*)[4])x->m, (double (*)[4])N->map_inv);
        pv_compose(after.inv, (double (*)[4])N->map_m, (double (*)[4])x->inv);
        q->nmap = N->map->count;
        q->average = N->pig.average;
        for (i = 0; i < q->nmap; i++) {
            pv_xf sw;
            q->mpos[i] = N->map->pos[i];
            if (!pv_xf_of(&after, &N->map->n[i].pig, &sw))
                pv_fail(P, &N->map->n[i].pig.pos, "the normal's transform is singular");
            q->sub[i] = pv_nprog_build(P, &N->map->n[i], &sw, &after, depth + 1);
        }
    }
    return pv_nprog_share(P, S, q);
}

int pv_normal_program(pv_parser *P, const pv_normal *N, const pv_xf *texw, rt_normal *out)
{
    pv_xf x;
    pv_mat frame;
    if (!N->on || (!N->pig.pattern && !N->facets && !N->bump)) return 0;
    if (N->amount == 0 && !N->facets && !N->map) return 0;
    if (N->uv_tex) {                   /* the frame of the texture's transforms (uv.c) */
        if (texw) pv_compose(frame, (double (*)[4])texw->m, (double (*)[4])N->uv_m);
        else memcpy(frame, N->uv_m, sizeof frame);
    }
    if (N->pig.uv) texw = NULL;        /* in uv space (uv.c) */
    if (!pv_xf_of(texw, &N->pig, &x)) pv_fail(P, &N->pig.pos, "the normal's transform is singular");
    out->program = pv_normal_prog;
    out->user = (void *)pv_nprog_build(P, N, &x, texw, 0);
    if (N->pig.uv) pv_uv_normal(P, N, N->uv_tex ? frame : NULL, out);
    return 1;
}
