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
               (the repeat axis within its block: w - p_a); then moved by b o */
#include "pv.h"

#include <math.h>
#include <stdio.h>
#include <string.h>

static pov_vec3 pv_warp_apply_m(const double m[3][4], pov_vec3 p)
{
    pov_vec3 r;
    r.x = m[0][0] * p.x + m[0][1] * p.y + m[0][2] * p.z + m[0][3];
    r.y = m[1][0] * p.x + m[1][1] * p.y + m[1][2] * p.z + m[1][3];
    r.z = m[2][0] * p.x + m[2][1] * p.y + m[2][2] * p.z + m[2][3];
    return r;
}

static pov_vec3 pv_warp_one(const pv_warp_def *w, const pov_noise *no, pov_vec3 u)
{
    double p[3], b;
    int k;
    if (w->kind == PV_WARP_TURBULENCE) return pov_turbulence_warp(no, u, &w->turb);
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

pov_vec3 pv_warps_apply(const pv_warps *w, const pov_noise *no, pov_vec3 u)
{
    int k;
    for (k = w->n - 1; k >= 0; k--) {
        u = pv_warp_one(&w->def[k], no, u);
        u = pv_warp_apply_m(w->step[k], u);
    }
    return u;
}

void pv_warps_build(pv_parser *P, const pv_pigment *pg, pv_mat inv, double first[3][4], pv_warps *out)
{
    int k, n = pg->nwarps;
    pv_mat a, b, binv;
    memset(out, 0, sizeof *out);
    memcpy(first, inv, sizeof(pv_mat));
    out->n = n;
    if (!n) return;
    memcpy(b, pg->warps[n - 1].before, sizeof b);
    pv_compose(a, b, inv);                 /* to the frame of the last warp */
    memcpy(first, a, sizeof a);
    for (k = n - 1; k >= 0; k--) {
        memcpy(&out->def[k], &pg->warps[k].def, sizeof out->def[k]);
        memcpy(b, pg->warps[k].before, sizeof b);
        if (!pv_invert(binv, b)) pv_fail(P, &pg->pos, "the pattern's transform is singular");
        if (k > 0) {
            memcpy(b, pg->warps[k - 1].before, sizeof b);
            pv_compose(a, b, binv);
        } else {
            memcpy(a, binv, sizeof a);
        }
        memcpy(out->step[k], a, sizeof a);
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

void pv_parse_warp(pv_parser *P, pv_pigment *pg, const pv_pos *pos)
{
    struct pv_warp *w;
    pv_warp_def *W;
    if (pg->nwarps >= PV_WARPS_MAX) pv_fail(P, pos, "more than %d warps in one pattern", PV_WARPS_MAX);
    w = &pg->warps[pg->nwarps];
    memset(w, 0, sizeof *w);
    memcpy(w->before, pg->m, sizeof w->before);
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
            pv_unsupported(P, &kp, what, "is not supported by rt (warp { turbulence } and warp { repeat } are)");
        }
        if (P->tok.type != TK_KW) pv_expected(P, "turbulence, repeat or '}' in the warp");
        if (P->tok.kw == K_repeat && !W->kind) {
            W->kind = PV_WARP_REPEAT;
            pv_warp_repeat(P, W, &kp);
            continue;
        }
        if (P->tok.kw == K_turbulence && !W->kind) W->kind = PV_WARP_TURBULENCE;
        if ((!W->kind || W->kind == PV_WARP_TURBULENCE) && pv_warp_turb_item(P, W)) continue;
        if (P->tok.kw == K_cylindrical || P->tok.kw == K_spherical || P->tok.kw == K_planar) {
            char what[80];
            snprintf(what, sizeof what, "warp { %s }", pv_kw_name(P->tok.kw));
            pv_unsupported(P, &kp, what, "is not supported by rt (warp { turbulence } and warp { repeat } are)");
        }
        pv_expected(P, W->kind == PV_WARP_REPEAT ? "offset, flip or '}' in the repeat warp"
                                                 : "turbulence, octaves, omega, lambda, repeat or '}' in the warp");
    }
    pv_leave(P);
    if (!W->kind) pv_fail(P, pos, "a warp needs a kind (rt reads warp { turbulence ... } and warp { repeat ... })");
    if (W->turb.octaves < 1) W->turb.octaves = 1;
    if (W->turb.octaves > 10) W->turb.octaves = 10;
    pg->nwarps++;
}
