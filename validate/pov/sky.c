/* sky.c - sky_sphere: pigments seen in the direction of rays that hit nothing, as POV-Ray 3.7
   computes them, on rt.h's sky program (rt_settings.sky).

   The pigments are evaluated at the ray's unit direction, taken as a point, under the
   inverse of the sky_sphere's transforms and then each pigment's own. The last pigment
   listed is the top layer; going down, each adds its colour times its opacity
   (1 - filter - transmit), the emission and what the layers above let through, and lets
   through rgb * filter + transmit of that; the background is the bottom layer, without the
   emission. Scenes before 3.7 layer differently (measured): a layer's colour is weighted by
   its opacity and the product of filter + transmit of the layers above, and the background
   by the product of the layers' rgb * filter plus the product of their transmits. Only the last sky_sphere of a scene counts (a warning says so). */
#include "pv.h"

#include <string.h>

typedef struct pv_sky {
    pv_pigment *pig;               /* bottom layer first */
    size_t n, cap;
    pv_xf x;                       /* sky space to world and back */
    double emission[3];
    pv_pos pos;
} pv_sky;

/* What the sky program reads while rendering: kept as long as the scene */
typedef struct pv_sky_run {
    size_t n;
    rt_pigment *layer;             /* bottom layer first */
    int legacy;                    /* a scene before 3.7: POV-Ray's older way of layering */
    rt_color emission, background;
} pv_sky_run;

static void pv_sky_add(pv_parser *P, pv_sky *S, const pv_pigment *pg)
{
    pv_grow(P, (void **)&S->pig, &S->cap, S->n, sizeof *S->pig);
    S->pig[S->n++] = *pg;
}

/* sky_sphere { [identifier] pigment { } ... [emission C] [transforms] }; P->tok is sky_sphere */
void *pv_parse_sky_sphere(pv_parser *P)
{
    pv_sky *S = (pv_sky *)pv_zalloc(P, sizeof *S);
    int first = 1;
    S->pos = P->tok.pos;
    pv_identity(S->x.m);
    pv_identity(S->x.inv);
    S->emission[0] = S->emission[1] = S->emission[2] = 1;
    pv_expect(P, '{');
    pv_enter(P);
    for (;;) {
        pv_next(P);
        if (P->tok.type == '}') break;
        if (first && P->tok.type == TK_IDENT) {
            pv_sym *e = pv_tok_sym(P, &P->tok);
            if (e && e->type == S_SKY) {
                const pv_sky *from = (const pv_sky *)e->ptr;
                size_t i;
                for (i = 0; i < from->n; i++) pv_sky_add(P, S, &from->pig[i]);
                S->x = from->x;
                memcpy(S->emission, from->emission, sizeof S->emission);
                first = 0;
                continue;
            }
        }
        first = 0;
        if (P->tok.type == TK_KW && P->tok.kw == K_pigment) {
            pv_pigment pg;
            pv_pigment_default(&pg);   /* POV-Ray starts a sky's pigment afresh, not from #default */
            pv_parse_pigment(P, &pg);
            pv_sky_add(P, S, &pg);
            continue;
        }
        if (P->tok.type == TK_KW && P->tok.kw == K_emission) {
            double c[5];
            pv_colour(P, c, 0);
            memcpy(S->emission, c, sizeof S->emission);
            continue;
        }
        if (P->tok.type == TK_KW && pv_is_transform_kw(P->tok.kw)) {
            pv_mat t, tinv;
            pv_transform_pair(P, P->tok.kw, t, tinv);
            pv_compose_pair(S->x.m, S->x.inv, t, tinv);
            continue;
        }
        pv_expected(P, "a pigment, emission, a transform or '}' in the sky_sphere");
    }
    pv_leave(P);
    if (!S->n) pv_fail(P, &S->pos, "a sky_sphere needs at least one pigment");
    return S;
}

/* The top-level sky_sphere: the last one wins, as in POV-Ray */
void pv_sky_sphere(pv_parser *P)
{
    pv_pos pos = P->tok.pos;
    pv_sky *S = (pv_sky *)pv_parse_sky_sphere(P);
    if (P->sky) pv_warn(P, &pos, "only one sky_sphere is used: this one replaces the earlier one");
    P->sky = S;
}

static rt_rgbft pv_sky_program(rt_vec3 dir, const struct rt_hit *hit, void *user)
{
    const pv_sky_run *R = (const pv_sky_run *)user;
    rt_rgbft out = {0, 0, 0, 0, 0};
    double col[3] = {0, 0, 0}, F[3] = {1, 1, 1};
    const float em[3] = {R->emission.r, R->emission.g, R->emission.b};
    const float bg[3] = {R->background.r, R->background.g, R->background.b};
    size_t i = R->n;
    int k;
    (void)hit;
    double att = 1, filt[3] = {1, 1, 1}, trans = 1;   /* legacy */
    while (i-- > 0) {
        rt_rgbft c = rt_pigment_eval(&R->layer[i], dir);
        const float rgb[3] = {c.r, c.g, c.b};
        double a = 1.0 - c.f - c.t;
        for (k = 0; k < 3; k++) {
            if (R->legacy) {
                col[k] += rgb[k] * a * att * em[k];
                filt[k] *= rgb[k] * c.f;
            } else {
                col[k] += rgb[k] * a * F[k] * em[k];
                F[k] *= rgb[k] * c.f + c.t;
            }
        }
        att *= (double)c.f + c.t;
        trans *= c.t;
    }
    for (k = 0; k < 3; k++) col[k] += bg[k] * (R->legacy ? filt[k] + trans : F[k]);
    out.r = (float)col[0]; out.g = (float)col[1]; out.b = (float)col[2];
    return out;
}

/* The scene's sky_sphere, if any, as the sky program of P->g; called once the scene is read,
   when the background is known. */
void pv_sky_build(pv_parser *P)
{
    const pv_sky *S = (const pv_sky *)P->sky;
    pv_sky_run *R;
    size_t i;
    if (!S) return;
    R = (pv_sky_run *)pv_keep(P, sizeof *R);
    R->layer = (rt_pigment *)pv_keep(P, S->n * sizeof *R->layer);
    R->n = S->n;
    for (i = 0; i < S->n; i++) {
        const pv_pigment *pg = &S->pig[i];
        rt_pigment *p = &R->layer[i];
        int k;
        p->scale = rt_vec(1, 1, 1);
        for (k = 0; k < 2; k++) {
            p->color[k].r = (float)pg->c[k][0]; p->color[k].g = (float)pg->c[k][1];
            p->color[k].b = (float)pg->c[k][2]; p->color[k].f = (float)pg->c[k][3];
            p->color[k].t = (float)pg->c[k][4];
        }
        if (pv_pigment_program(P, pg, &S->x, p)) continue;   /* a pattern: pigment.c */
        if (pg->checker) {
            pv_mat w;
            memcpy(w, pg->m, sizeof w);
            pv_compose(w, (double (*)[4])S->x.m, w);
            p->type = RT_PIGMENT_CHECKER;
            p->scale = rt_vec(w[0][0], w[1][1], w[2][2]);
            p->translate = rt_vec(w[0][3], w[1][3], w[2][3]);
        }
    }
    R->emission = rt_rgb((float)S->emission[0], (float)S->emission[1], (float)S->emission[2]);
    R->background = P->g.background;
    R->legacy = pv_effective_version(P) < 3.7 - 1e-9;
    P->g.sky = pv_sky_program;
    P->g.sky_user = R;
}
