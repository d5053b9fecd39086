/* lights.c - light_source (point, spotlight, cylinder, parallel, area_light, looks_like) and
   fog, as POV-Ray 3.7's parser reads them. */
#include "pv.h"

#include <math.h>
#include <string.h>

static int pv_light_bool(pv_parser *P)
{
    pv_next(P);
    pv_unget(P);
    return pv_starts_expr(P, &P->tok) ? pv_ftrue(pv_float(P)) : 1;
}

/* A point or direction given inside the light block after transforms that have already
   moved the light: stored before them, so that the node's transform (applied at the end to
   everything) leaves it where POV-Ray leaves it, untransformed by what came before it. */
static void pv_light_local(pv_parser *P, pv_node *n, double v[3], int point, const pv_pos *pos)
{
    pv_mat inv;
    if (!pv_invert(inv, n->m)) pv_fail(P, pos, "the light's transform is singular");
    if (point) pv_xform_point(inv, v, v);
    else pv_xform_dir(inv, v, v);
}

static rt_vec3 pv_v3(const double v[3]) { return rt_vec((rt_real)v[0], (rt_real)v[1], (rt_real)v[2]); }

/* projected_through { OBJECT modifiers }: the light reaches only what it reaches through the
   object, which is not otherwise in the scene (its texture and interior play no part). It
   moves with the light's later transforms. */
static void pv_projected_through(pv_parser *P, pv_node *n, const pv_pos *pos)
{
    pv_node *kid;
    pv_pos at;
    pv_mat inv;
    kid = pv_braced_object(P, &at, 1);
    if (!kid) pv_expected(P, "an object or an object identifier in projected_through");
    if (kid->kind == N_LIGHT) pv_fail(P, pos, "a light_source inside projected_through");
    pv_object_mods(P, kid, "an object modifier or '}' in projected_through");
    if (!pv_invert(inv, n->m)) pv_fail(P, pos, "the light's transform is singular");
    pv_compose(kid->m, inv, kid->m);
    if (n->through) pv_warn(P, pos, "a second projected_through replaces the first");
    n->through = kid;
    pv_leave(P);
}

/* looks_like { OBJECT modifiers }: the object is moved to the light's position (with its
   texture), then the modifiers apply; it casts no shadow. */
static void pv_looks_like(pv_parser *P, pv_node *n, const pv_pos *pos)
{
    pv_node *kid;
    pv_pos at;
    pv_mat t, tinv, inv;
    double loc[3];
    kid = pv_braced_object(P, &at, 1);
    if (!kid) pv_expected(P, "an object or an object identifier in looks_like");
    if (kid->kind == N_LIGHT) pv_fail(P, pos, "a light_source inside looks_like");
    pv_xform_point(n->m, n->g, loc);
    pv_identity(t);
    pv_identity(tinv);
    t[0][3] = loc[0]; t[1][3] = loc[1]; t[2][3] = loc[2];
    tinv[0][3] = -loc[0]; tinv[1][3] = -loc[1]; tinv[2][3] = -loc[2];
    pv_compose(kid->m, t, kid->m);
    if (kid->tex) pv_texture_transform(P, kid->tex, t, tinv);   /* its texture moves with it */
    pv_object_mods(P, kid, "an object modifier or '}' in looks_like");
    if (!pv_invert(inv, n->m)) pv_fail(P, pos, "the light's transform is singular");
    pv_compose(kid->m, inv, kid->m);  /* the light's later transforms move it too */
    if (kid->tex) pv_texture_transform(P, kid->tex, inv, n->m);
    kid->flags |= RT_OBJECT_NO_SHADOW;
    if (n->nkids) pv_warn(P, pos, "a second looks_like replaces the first");
    n->kids = (pv_node **)pv_alloc(P, sizeof *n->kids);
    n->kids[0] = kid;
    n->nkids = 1;
    n->prims = kid->prims;
    pv_leave(P);
}

pv_node *pv_parse_light(pv_parser *P, const pv_pos *pos)
{
    pv_node *n = pv_node_new(P, N_LIGHT, pos);
    rt_light *L = &n->light;
    double c[5];
    int has_area = 0;
    *L = rt_light_default();
    pv_expect(P, '{');
    pv_enter(P);
    pv_next(P);
    if (P->tok.type == TK_IDENT) {     /* light_source { OBJECT_ID mods }: as object { } (POV-Ray) */
        pv_sym *e = pv_tok_sym(P, &P->tok);
        if (e && e->type == S_OBJECT) {
            pv_free(P, n);
            n = pv_object_copy_mods(P, (const pv_node *)e->ptr);
            pv_leave(P);
            return n;
        }
    }
    pv_unget(P);
    pv_vector(P, n->g);
    pv_comma(P);
    pv_colour(P, c, 0);                /* as POV-Ray: no colour at all is black */
    L->color = pv_rgb(c);
    for (;;) {
        pv_next(P);
        if (P->tok.type == '}') break;
        if (pv_starts_colour(P, &P->tok)) {
            pv_unget(P);
            pv_colour(P, c, 0);
            L->color = pv_rgb(c);
            continue;
        }
        if (P->tok.type == TK_KW) {
            int kw = P->tok.kw;
            pv_pos kp = P->tok.pos;
            double v[3];
            if (pv_is_transform_kw(kw)) {
                pv_mat t;
                pv_transform_op(P, kw, t);
                pv_compose(n->m, t, n->m);
                continue;
            }
            switch (kw) {
            case K_fade_distance: L->fade_distance = (float)pv_float(P); continue;
            case K_fade_power: L->fade_power = (float)pv_float(P); continue;
            case K_shadowless:         /* a light type of its own in POV-Ray: it ends a spot or cylinder */
                L->shadowless = 1;
                L->type = RT_LIGHT_POINT;
                continue;
            case K_spotlight:
                L->shadowless = 0;
                L->type = RT_LIGHT_SPOT;
                L->radius = 30; L->falloff = 45; L->tightness = 0;
                continue;
            case K_cylinder:
                L->shadowless = 0;
                L->type = RT_LIGHT_CYLINDER;
                L->radius = 0.75f; L->falloff = 1; L->tightness = 0;
                L->parallel = 1;
                continue;
            case K_parallel: L->parallel = 1; continue;
            case K_radius: case K_falloff: case K_tightness: {
                double f;
                if (L->type == RT_LIGHT_POINT)
                    pv_fail(P, &kp, "'%s' needs spotlight or cylinder before it", pv_kw_name(kw));
                f = pv_float(P);
                if (kw == K_radius) L->radius = (float)f;
                else if (kw == K_falloff) L->falloff = (float)f;
                else L->tightness = (float)f;
                continue;
            }
            case K_point_at:
                if (L->type == RT_LIGHT_POINT && !L->parallel)
                    pv_fail(P, &kp, "'point_at' needs spotlight, cylinder or parallel before it");
                pv_vector(P, v);
                pv_light_local(P, n, v, 1, &kp);
                L->point_at = pv_v3(v);
                continue;
            case K_area_light: {
                double a1[3], a2[3], f1, f2;
                pv_vector(P, a1);
                pv_comma(P);
                pv_vector(P, a2);
                pv_comma(P);
                f1 = pv_float(P);
                pv_comma(P);
                f2 = pv_float(P);
                if (!(f1 >= 1 && f1 < 1025) || !(f2 >= 1 && f2 < 1025))
                    pv_fail(P, &kp, "area_light sizes must be 1 to 1024 (have %g and %g)", f1, f2);
                pv_light_local(P, n, a1, 0, &kp);
                pv_light_local(P, n, a2, 0, &kp);
                L->area.axis1 = pv_v3(a1);
                L->area.axis2 = pv_v3(a2);
                L->area.size1 = (int)f1;
                L->area.size2 = (int)f2;
                has_area = 1;
                continue;
            }
            case K_adaptive: {
                double f = pv_float(P);
                if (!(f >= 0 && f <= 1e6)) pv_fail(P, &kp, "adaptive must be 0 or more (have %g)", f);
                L->area.adaptive = (int)f;
                continue;
            }
            case K_jitter: L->area.jitter = pv_light_bool(P); continue;
            case K_circular: L->area.circular = pv_light_bool(P); continue;
            case K_orient: L->area.orient = pv_light_bool(P); continue;
            case K_area_illumination: L->area.illumination = pv_light_bool(P); continue;
            case K_photons:            /* only matters with global photons, an error of its own */
                pv_skip_block(P);
                continue;
            case K_media_interaction:  /* rt has no media */
                pv_light_bool(P);
                continue;
            case K_media_attenuation: L->media_attenuation = pv_light_bool(P); continue;
            case K_looks_like: pv_looks_like(P, n, &kp); continue;
            case K_projected_through: pv_projected_through(P, n, &kp); continue;
            }
        }
        pv_expected(P, "a light_source item or '}'");
    }
    if (L->fade_power > 0 && L->fade_distance < 0)
        pv_fail(P, pos, "a negative fade_distance is not supported by rt");
    if (L->type == RT_LIGHT_CYLINDER && !(L->falloff > 0))
        pv_fail(P, pos, "a cylinder light needs a falloff above 0 (have %g)", L->falloff);
    if (has_area) {                    /* POV-Ray's checks at the end of the scene */
        if (L->media_attenuation)      /* POV-Ray's fogs it on a way that is not the light's */
            pv_warn(P, pos, "media_attenuation of an area light is ignored by rt (fog does not dim it)");
        if (L->area.orient && !L->area.circular) {
            pv_warn(P, pos, "orient without circular: circular is switched on");
            L->area.circular = 1;
        }
        if (L->area.circular && (L->area.size1 < 2 || L->area.size2 < 2)) {
            pv_warn(P, pos, "circular needs an area_light of 2 or more samples per axis: switched off");
            L->area.circular = L->area.orient = 0;
        }
        if (L->area.orient) {
            rt_vec3 a = L->area.axis1, b = L->area.axis2;
            if (fabs(sqrt((double)a.x * a.x + (double)a.y * a.y + (double)a.z * a.z) -
                     sqrt((double)b.x * b.x + (double)b.y * b.y + (double)b.z * b.z)) > 1e-9)
                pv_warn(P, pos, "orient: the area_light axes differ in length; the first one's is used");
            if (L->area.size1 != L->area.size2)
                pv_warn(P, pos, "orient: the area_light sizes differ");
        }
    } else {
        memset(&L->area, 0, sizeof L->area);
    }
    pv_leave(P);
    return n;
}

/* The light's world position, point_at and area axes under the transform m. */
void pv_light_world(pv_parser *P, pv_node *n, pv_mat m, rt_light *out)
{
    double p[3];
    *out = n->light;
    pv_xform_point(m, n->g, p);
    out->position = pv_v3(p);
    p[0] = n->light.point_at.x; p[1] = n->light.point_at.y; p[2] = n->light.point_at.z;
    pv_xform_point(m, p, p);
    out->point_at = pv_v3(p);
    if (out->area.size1) {
        p[0] = n->light.area.axis1.x; p[1] = n->light.area.axis1.y; p[2] = n->light.area.axis1.z;
        pv_xform_dir(m, p, p);
        out->area.axis1 = pv_v3(p);
        p[0] = n->light.area.axis2.x; p[1] = n->light.area.axis2.y; p[2] = n->light.area.axis2.z;
        pv_xform_dir(m, p, p);
        out->area.axis2 = pv_v3(p);
    }
    if (!isfinite(out->position.x) || !isfinite(out->position.y) || !isfinite(out->position.z) ||
        !isfinite(out->point_at.x) || !isfinite(out->point_at.y) || !isfinite(out->point_at.z))
        pv_fail(P, &n->pos, "light_source at a position that is not finite");
}

/* A fog's turbulence: the classic scalar turbulence at the segment's middle scaled
   component-wise by the turbulence vector, times turb_depth. */
typedef struct pv_fog_turb {
    pov_vec3 scale;
    pov_turbulence turb;
    double depth;
    int generator;                 /* 0 until built: the scene's */
    const pov_pattern_tables *tables;
} pv_fog_turb;

static double pv_fog_turbulence(rt_vec3 m, void *user)
{
    const pv_fog_turb *T = (const pv_fog_turb *)user;
    pov_vec3 p;
    p.x = m.x * T->scale.x; p.y = m.y * T->scale.y; p.z = m.z * T->scale.z;
    return pov_turbulence_value(&T->tables->noise, p, &T->turb, T->generator) * T->depth;
}

/* The fog's turbulence block, made at its first turbulence keyword. */
static pv_fog_turb *pv_fog_turb_of(pv_parser *P, rt_fog *f)
{
    pv_fog_turb *T = (pv_fog_turb *)f->turbulence_user;
    if (T) return T;
    T = (pv_fog_turb *)pv_keep(P, sizeof *T);
    T->turb = pov_turbulence_default();
    T->depth = 0.5;
    f->turbulence = pv_fog_turbulence;
    f->turbulence_user = T;
    return T;
}

/* fog { ... } at the top level; P->tok is 'fog'. */
void pv_parse_fog(pv_parser *P)
{
    pv_pos pos = P->tok.pos;
    rt_fog f;
    double c[5], up[3] = {0, 1, 0};
    int k;
    memset(&f, 0, sizeof f);
    f.type = 1;
    pv_expect(P, '{');
    pv_enter(P);
    for (;;) {
        pv_next(P);
        if (P->tok.type == '}') break;
        if (pv_starts_colour(P, &P->tok)) {
            pv_unget(P);
            pv_colour(P, c, 1);
            f.color.r = (float)c[0]; f.color.g = (float)c[1]; f.color.b = (float)c[2];
            f.color.f = (float)c[3]; f.color.t = (float)c[4];
            continue;
        }
        if (P->tok.type == TK_KW) {
            int kw = P->tok.kw;
            pv_pos kp = P->tok.pos;
            if (kw == K_translate) {
                double v[3];
                pv_vector(P, v);
                pv_warn(P, &kp, "translate has no effect on a fog");
                continue;
            }
            if (pv_is_transform_kw(kw)) {
                pv_mat t;
                pv_transform_op(P, kw, t);
                pv_xform_dir(t, up, up);
                continue;
            }
            switch (kw) {
            case K_fog_type: {
                double v = pv_float(P);
                if (v != 1 && v != 2) pv_fail(P, &kp, "fog_type must be 1 or 2 (have %g)", v);
                f.type = (int)v;
                continue;
            }
            case K_distance: f.distance = (float)pv_float(P); continue;
            case K_fog_offset: f.offset = (float)pv_float(P); continue;
            case K_fog_alt: f.alt = (float)pv_float(P); continue;
            case K_up: pv_vector(P, up); continue;
            case K_turbulence: {
                double v[3];
                pv_fog_turb *T = pv_fog_turb_of(P, &f);
                pv_vector(P, v);
                T->scale.x = v[0]; T->scale.y = v[1]; T->scale.z = v[2];
                continue;
            }
            /* without a turbulence vector these leave the fog as it is (a scale of 0) */
            case K_turb_depth: pv_fog_turb_of(P, &f)->depth = pv_float(P); continue;
            case K_octaves: pv_fog_turb_of(P, &f)->turb.octaves = (int)pv_float(P); continue;
            case K_omega: pv_fog_turb_of(P, &f)->turb.omega = (float)pv_float(P); continue;
            case K_lambda: pv_fog_turb_of(P, &f)->turb.lambda = (float)pv_float(P); continue;
            }
        }
        if (pv_starts_expr(P, &P->tok)) {
            pv_unget(P);
            f.distance = (float)pv_float(P);
            pv_warn(P, &pos, "a bare float in a fog is taken as its distance");
            continue;
        }
        pv_expected(P, "fog_type, distance, a colour, fog_offset, fog_alt, up, turbulence, turb_depth, octaves, omega, "
                       "lambda, a transform or '}' in the fog");
    }
    pv_leave(P);
    if (!(fabs(f.distance) > PV_EPS)) {  /* POV-Ray ignores it */
        pv_warn(P, &pos, "a fog without a distance has no effect");
        return;
    }
    if (!(f.distance > 0)) pv_fail(P, &pos, "a negative fog distance is not supported by rt");
    if (f.type == 2 && f.alt == 0) pv_fail(P, &pos, "a ground fog (fog_type 2) needs a fog_alt other than 0");
    for (k = 0; k < 3; k++) if (!isfinite(up[k])) pv_fail(P, &pos, "the fog's up is not finite");
    if (!(pv_len3(up) > 0)) pv_fail(P, &pos, "the fog's up is a zero vector");
    f.up = pv_v3(up);
    pv_grow(P, (void **)&P->fogs, &P->cfogs, P->nfogs, sizeof *P->fogs);
    P->fogs[P->nfogs] = f;
    P->fogs[P->nfogs].up = f.up;
    P->nfogs++;
    (void)pos;
}

void pv_build_fogs(pv_parser *P, rt_scene *s)
{
    size_t i;
    for (i = 0; i < P->nfogs; i++) {
        pv_fog_turb *T = (pv_fog_turb *)P->fogs[i].turbulence_user;
        rt_result r;
        if (T) {
            T->tables = pv_pattern_tables(P);
            T->generator = pv_scene_noise_generator(P);
        }
        r = rt_scene_add_fog(s, &P->fogs[i], NULL);
        if (r == RT_ERROR_OUT_OF_MEMORY) pv_fail(P, NULL, "out of memory");
        if (r != RT_OK) pv_fail(P, NULL, "rt.h refused a fog: %s", rt_result_string(r));
    }
}
