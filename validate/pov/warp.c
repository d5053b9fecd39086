/* warp.c - warp { ... } in patterns (pigments, textures, normals, image maps): read here,
   applied at render time by pv_warps_apply.

   A warp acts where it is written: the transforms given before it are undone after it, those
   after it before it, so a pattern is [transforms] warp [transforms] warp ... and a world point
   goes through the inverse of the last transforms, the last warp, ..., the first warp and the
   inverse of the first transforms. The pattern's own turbulence comes after all of them (in
   pov_pattern_value). The kinds:
     turbulence <t> [octaves omega lambda]: p + DTurb(p) * t, component by component
     repeat <w along one axis> [offset <o>] [flip <f>]: with the block b = floor(p_a / w)
               along that axis a, p_a - b w; in odd blocks mirrored along each flipped axis
               (the repeat axis within its block: w - p_a); then moved by b o
     black_hole <c>, r [strength s falloff f inverse type t repeat <v> turbulence <j>]:
               a point at distance d < r from c moves towards c (inverse: away) by
               min(1, ((r - d)/r)^f s) of its offset from c; type other than 0 leaves it.
               With repeat, one hole per block of size v (per axis where v > 0; c is raised
               to at least r there, v to at least c + r + j), its centre moved by the block
               and, with turbulence, by j times the block's cell-point offset (crackle's)
     cylindrical, spherical, toroidal [orientation <o>] [dist_exp e] [major_radius R]:
               the point to (angle / 2 pi, height or elevation, distance), the angle from
               +x in the x-z plane, scaled by distance^e when e is not 0; then turned so
               that z goes along o
     planar [<o>, offset]: (x, y, offset), turned as those
   (the point on the axis or at the centre stays where it is) */
#include "pv.h"

#include <math.h>
#include <stdio.h>
#include <string.h>

#define PV_WARP_PI 3.1415926535897932384626

static pov_vec3 pv_warp_apply_m(const double m[3][4], pov_vec3 p)
{
    pov_vec3 r;
    r.x = m[0][0] * p.x + m[0][1] * p.y + m[0][2] * p.z + m[0][3];
    r.y = m[1][0] * p.x + m[1][1] * p.y + m[1][2] * p.z + m[1][3];
    r.z = m[2][0] * p.x + m[2][1] * p.y + m[2][2] * p.z + m[2][3];
    return r;
}

/* the angle of (x, z) from +x, 0 to 2 pi; len = |(x, z)| > 0 */
static double pv_warp_angle(double x, double z, double len)
{
    double a;
    if (z == 0.0) return x > 0 ? 0.0 : PV_WARP_PI;
    a = acos(x / len);
    return z < 0.0 ? 2 * PV_WARP_PI - a : a;
}

/* (x, y, z) of the mapped point turned so that its z axis goes along the orientation */
static pov_vec3 pv_warp_orient(const pv_warp_def *w, double x, double y, double z)
{
    const double *o = w->orientation;
    pov_vec3 r;
    if (o[0] == 0.0 && o[1] == 0.0 && o[2] == 1.0) {
        r.x = x; r.y = y; r.z = z;
        return r;
    }
    r.x = o[0] * z + o[1] * x + o[2] * x;
    r.y = o[0] * y + o[1] * -z + o[2] * y;
    r.z = o[0] * -x + o[1] * y + o[2] * z;
    return r;
}

static double pv_warp_dist(const pv_warp_def *w, double d)
{
    return w->dist_exp == 1.0 ? d : w->dist_exp != 0.0 ? pow(d, w->dist_exp) : 1.0;
}

static pov_vec3 pv_black_hole(const pv_warp_def *w, const pov_pattern_tables *t, pov_vec3 u)
{
    double c[3], p[3], d[3], len, s;
    int k, b[3] = {0, 0, 0};
    p[0] = u.x; p[1] = u.y; p[2] = u.z;
    memcpy(c, w->center, sizeof c);
    if (w->bh_repeat) {
        for (k = 0; k < 3; k++)
            if (w->bh_period[k] >= 1e-10) b[k] = (int)floor(p[k] / w->bh_period[k]);
        if (w->bh_jitter) {
            const pov_noise *no = &t->noise;
            int h = no->hash[no->hash[no->hash[(unsigned)b[0] & 4095u] ^ ((unsigned)b[1] & 4095u)] ^ ((unsigned)b[2] & 4095u)];
            for (k = 0; k < 3; k++) c[k] += t->rands[h + k] * w->bh_jitter_v[k];
        }
        for (k = 0; k < 3; k++) c[k] += w->bh_period[k] * b[k];
    }
    for (k = 0; k < 3; k++) d[k] = p[k] - c[k];
    len = sqrt(d[0] * d[0] + d[1] * d[1] + d[2] * d[2]);
    if (len >= w->radius || w->bh_type != 0) return u;
    s = pow((w->radius - len) / w->radius, w->falloff) * w->strength;
    if (s > 1.0) s = 1.0;
    if (w->inverse) s = -s;
    u.x += d[0] * s; u.y += d[1] * s; u.z += d[2] * s;
    return u;
}

static pov_vec3 pv_warp_map(const pv_warp_def *w, pov_vec3 u)
{
    double x = u.x, y = u.y, z = u.z, len, a, e, ph;
    switch (w->kind) {
    case PV_WARP_CYLINDRICAL:
        len = sqrt(x * x + z * z);
        if (len == 0.0) return u;
        a = pv_warp_angle(x, z, len) / (2 * PV_WARP_PI) * pv_warp_dist(w, len);
        return pv_warp_orient(w, a, y, len);
    case PV_WARP_SPHERICAL: {
        double dist = sqrt(x * x + y * y + z * z);
        if (dist == 0.0) return u;
        x /= dist; y /= dist; z /= dist;
        ph = 0.5 + asin(y) / PV_WARP_PI;
        len = sqrt(x * x + z * z);
        a = len == 0.0 ? 0 : pv_warp_angle(x, z, len) / (2 * PV_WARP_PI);
        e = pv_warp_dist(w, dist);
        return pv_warp_orient(w, a * e, ph * e, dist);
    }
    case PV_WARP_TOROIDAL:
        len = sqrt(x * x + z * z);
        if (len == 0.0) return u;
        a = 0.0 - pv_warp_angle(x, z, len);
        x = len - w->major_radius;
        len = sqrt(x * x + y * y);
        ph = acos(-x / len);
        if (y > 0.0) ph = 2 * PV_WARP_PI - ph;
        a /= -2 * PV_WARP_PI;
        ph /= 2 * PV_WARP_PI;
        e = pv_warp_dist(w, len);
        return pv_warp_orient(w, a * e, ph * e, len);
    default:                           /* planar */
        return pv_warp_orient(w, x, y, w->width);
    }
}

static pov_vec3 pv_warp_one(const pv_warp_def *w, const pov_pattern_tables *t, pov_vec3 u)
{
    double p[3], b;
    int k;
    if (w->kind == PV_WARP_TURBULENCE) return pov_turbulence_warp(&t->noise, u, &w->turb);
    if (w->kind == PV_WARP_BLACK_HOLE) return pv_black_hole(w, t, u);
    if (w->kind != PV_WARP_REPEAT) return pv_warp_map(w, u);
    p[0] = u.x; p[1] = u.y; p[2] = u.z;
    b = floor(p[w->axis] / w->width);
    p[w->axis] -= b * w->width;
    if (fmod(b, 2) != 0)
        for (k = 0; k < 3; k++)
            if (w->flip[k]) p[k] = k == w->axis ? w->width - p[k] : -p[k];
    for (k = 0; k < 3; k++) p[k] += b * w->offset[k];
    u.x = p[0]; u.y = p[1]; u.z = p[2];
    return u;
}

pov_vec3 pv_warps_apply(const pv_warps *w, const pov_pattern_tables *t, pov_vec3 u)
{
    int k;
    for (k = w->n - 1; k >= 0; k--) {
        u = pv_warp_one(&w->def[k], t, u);
        u = pv_warp_apply_m(w->step[k], u);
    }
    return u;
}

void pv_warps_build(const pv_pigment *pg, const pv_xf *texw, double first[3][4], pv_warps *out)
{
    int k;
    memset(out, 0, sizeof *out);
    /* the transforms after the last warp and the owner's are one step, as in POV-Ray */
    memcpy(first, pg->tail_inv, sizeof(pv_mat));
    if (texw) pv_compose(first, first, (double (*)[4])texw->inv);
    out->n = pg->nwarps;
    for (k = 0; k < pg->nwarps; k++) {
        memcpy(&out->def[k], &pg->warps[k].def, sizeof out->def[k]);
        memcpy(out->step[k], pg->warps[k].seg_inv, sizeof out->step[k]);
    }
}

/* The turbulence warp's items; 0 if P->tok is none of them */
static int pv_warp_turb_item(pv_parser *P, pv_warp_def *W)
{
    double v[3];
    switch (P->tok.kw) {
    case K_octaves: W->turb.octaves = (int)pv_float(P); return 1;
    case K_omega: W->turb.omega = (float)pv_float(P); return 1;
    case K_lambda: W->turb.lambda = (float)pv_float(P); return 1;
    case K_turbulence:
        pv_vector(P, v);
        W->turb.amount.x = v[0]; W->turb.amount.y = v[1]; W->turb.amount.z = v[2];
        return 1;
    }
    return 0;
}

static void pv_warp_repeat(pv_parser *P, pv_warp_def *W, const pv_pos *pos)
{
    double v[3];
    int k, n = 0;
    pv_vector(P, v);
    for (k = 0; k < 3; k++)
        if (v[k] != 0) { n++; W->axis = k; W->width = v[k]; }
    if (n != 1) pv_fail(P, pos, "a repeat warp's vector needs exactly one nonzero component (have <%g, %g, %g>)", v[0], v[1], v[2]);
    for (;;) {
        pv_next(P);
        if (P->tok.type == TK_KW && P->tok.kw == K_offset) {
            pv_vector(P, W->offset);
            continue;
        }
        if (P->tok.type == TK_KW && P->tok.kw == K_flip) {
            pv_vector(P, v);
            for (k = 0; k < 3; k++) W->flip[k] = v[k] != 0;
            continue;
        }
        pv_unget(P);
        return;
    }
}

/* POV-Ray's checks when a black hole's repeat or turbulence is read */
static void pv_black_hole_check(pv_parser *P, pv_warp_def *W, const pv_pos *pos)
{
    int k;
    if (!W->bh_repeat) return;
    for (k = 0; k < 3; k++) {
        double need;
        if (!(W->bh_period[k] > 0)) continue;
        if (W->center[k] < W->radius) W->center[k] = W->radius;
        need = W->center[k] + W->radius + W->bh_jitter_v[k];
        if (W->bh_period[k] < need) {
            pv_warn(P, pos, "black hole repeat vector %c too small; increased to %g", "xyz"[k], need);
            W->bh_period[k] = need;
        }
        if (W->bh_period[k] < 1e-10) W->bh_period[k] = 0;
    }
}

static void pv_unit(pv_parser *P, double v[3], const pv_pos *pos)
{
    double len = sqrt(v[0] * v[0] + v[1] * v[1] + v[2] * v[2]);
    if (!(len > 0)) pv_fail(P, pos, "a warp's orientation must not be the zero vector");
    v[0] /= len; v[1] /= len; v[2] /= len;
}

/* black_hole, cylindrical, spherical, toroidal or planar with their items; P->tok is the kind */
static void pv_warp_mapping(pv_parser *P, pv_warp_def *W)
{
    int kw = P->tok.kw;
    pv_pos pos;
    W->orientation[2] = 1;
    W->major_radius = 1;
    switch (kw) {
    case K_black_hole:
        W->kind = PV_WARP_BLACK_HOLE;
        pv_vector(P, W->center);
        pv_comma(P);
        W->radius = pv_float(P);
        W->strength = 1;
        W->falloff = 2;
        break;
    case K_cylindrical: W->kind = PV_WARP_CYLINDRICAL; break;
    case K_spherical: W->kind = PV_WARP_SPHERICAL; break;
    case K_toroidal: W->kind = PV_WARP_TOROIDAL; break;
    default:
        W->kind = PV_WARP_PLANAR;
        pv_next(P);
        pos = P->tok.pos;
        pv_unget(P);
        if (pv_starts_expr(P, &P->tok)) {
            pv_vector(P, W->orientation);
            pv_unit(P, W->orientation, &pos);
            pv_comma(P);
            W->width = pv_float(P);
        }
        return;
    }
    for (;;) {
        pv_next(P);
        pos = P->tok.pos;
        if (P->tok.type == TK_KW && W->kind == PV_WARP_BLACK_HOLE) {
            switch (P->tok.kw) {
            case K_strength: W->strength = pv_float(P); continue;
            case K_falloff: W->falloff = pv_float(P); continue;
            case K_inverse: W->inverse = 1; continue;
            case K_type: W->bh_type = (int)pv_float(P); continue;
            case K_repeat:
                pv_vector(P, W->bh_period);
                W->bh_repeat = 1;
                pv_black_hole_check(P, W, &pos);
                continue;
            case K_turbulence:
                pv_vector(P, W->bh_jitter_v);
                W->bh_jitter = 1;
                pv_black_hole_check(P, W, &pos);
                continue;
            }
        } else if (P->tok.type == TK_KW) {
            switch (P->tok.kw) {
            case K_orientation: pv_vector(P, W->orientation); pv_unit(P, W->orientation, &pos); continue;
            case K_dist_exp: W->dist_exp = pv_float(P); continue;
            case K_major_radius:
                if (W->kind != PV_WARP_TOROIDAL) break;
                W->major_radius = pv_float(P);
                continue;
            }
        }
        pv_unget(P);
        return;
    }
}

void pv_parse_warp(pv_parser *P, pv_pigment *pg, const pv_pos *pos)
{
    struct pv_warp *w;
    pv_warp_def *W;
    if (pg->nwarps >= PV_WARPS_MAX) pv_fail(P, pos, "more than %d warps in one pattern", PV_WARPS_MAX);
    w = &pg->warps[pg->nwarps];
    memset(w, 0, sizeof *w);
    memcpy(w->seg_inv, pg->tail_inv, sizeof w->seg_inv);
    pv_identity(pg->tail_inv);
    W = &w->def;
    W->turb = pov_turbulence_default();
    pv_expect(P, '{');
    pv_enter(P);
    for (;;) {
        pv_pos kp;
        pv_next(P);
        kp = P->tok.pos;
        if (P->tok.type == '}') break;
        if (P->tok.type == TK_KW && P->tok.kw >= K_UNSUPPORTED) {
            char what[80];
            snprintf(what, sizeof what, "warp { %s }", pv_kw_name(P->tok.kw));
            pv_unsupported(P, &kp, what, "is not supported by rt (warp { turbulence }, repeat, black_hole, cylindrical, spherical, toroidal and planar are)");
        }
        if (P->tok.type != TK_KW) pv_expected(P, "turbulence, repeat or '}' in the warp");
        if (P->tok.kw == K_repeat && !W->kind) {
            W->kind = PV_WARP_REPEAT;
            pv_warp_repeat(P, W, &kp);
            continue;
        }
        if (!W->kind && P->tok.kw == K_cubic)
            pv_unsupported(P, &kp, "warp { cubic }", "is not supported by rt (warp { turbulence }, repeat, black_hole, cylindrical, spherical, toroidal and planar are)");
        if (!W->kind && (P->tok.kw == K_black_hole || P->tok.kw == K_cylindrical || P->tok.kw == K_spherical ||
                          P->tok.kw == K_toroidal || P->tok.kw == K_planar)) {
            pv_warp_mapping(P, W);
            continue;
        }
        if (P->tok.kw == K_turbulence && !W->kind) W->kind = PV_WARP_TURBULENCE;
        if ((!W->kind || W->kind == PV_WARP_TURBULENCE) && pv_warp_turb_item(P, W)) continue;
        pv_expected(P, W->kind == PV_WARP_REPEAT ? "offset, flip or '}' in the repeat warp"
                       : W->kind == PV_WARP_BLACK_HOLE ? "strength, falloff, inverse, type, repeat, turbulence or '}' in the black_hole warp"
                       : W->kind > PV_WARP_BLACK_HOLE ? "orientation, dist_exp or '}' in the warp"
                                                      : "turbulence, octaves, omega, lambda, repeat or '}' in the warp");
    }
    pv_leave(P);
    if (!W->kind) pv_fail(P, pos, "a warp needs a kind (turbulence, repeat, black_hole, cylindrical, spherical, toroidal or planar)");
    if (W->turb.octaves < 1) W->turb.octaves = 1;
    if (W->turb.octaves > 10) W->turb.octaves = 10;
    pg->nwarps++;
}
