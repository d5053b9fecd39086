/* texture.c - pigment, finish, texture, interior and material blocks. */
#include "pv.h"

#include <math.h>
#include <string.h>

/* ---- pigments, finishes, textures, interiors ---- */
void pv_pigment_default(pv_pigment *pg)
{
    memset(pg, 0, sizeof *pg);
    pv_identity(pg->m);
    pv_identity(pg->inv);
    pv_identity(pg->tail_inv);
}

/* A transform of the pigment itself: uv-mapped too */
static void pv_pigment_own_transform(pv_pigment *pg, pv_mat t, pv_mat tinv)
{
    pv_compose_pair(pg->m, pg->inv, t, tinv);
    pv_compose(pg->tail_inv, pg->tail_inv, tinv);
}

/* A transform of the pigment's owner: a uv-mapped pigment stays where its uv puts it */
void pv_pigment_transform(pv_pigment *pg, pv_mat t, pv_mat tinv)
{
    if (!pg->uv) pv_pigment_own_transform(pg, t, tinv);
}

/* pigment { ... }, modifying *pg; P->tok is 'pigment' */
void pv_parse_pigment(pv_parser *P, pv_pigment *pg)
{
    pg->pos = P->tok.pos;
    pv_expect(P, '{');
    pv_enter(P);
    pv_pigment_body(P, pg, '}');
    pv_leave(P);
}

/* What a pigment holds, up to closer ('}', or ']' in a pigment_map), modifying *pg */
void pv_pigment_body(pv_parser *P, pv_pigment *pg, int closer)
{
    int first = 1;
    for (;;) {
        pv_next(P);
        if (P->tok.type == closer) break;
        if (first && P->tok.type == TK_IDENT) {
            pv_sym *e = pv_tok_sym(P, &P->tok);
            if (e && e->type == S_PIGMENT) {
                pv_pos pos = pg->pos;
                *pg = *(pv_pigment *)e->ptr;
                pg->pos = pos;
                first = 0;
                continue;
            }
        }
        first = 0;
        if (pv_pigment_item(P, pg)) continue;   /* patterns and their modifiers: pigment.c */
        if (pv_starts_colour(P, &P->tok)) {
            pv_unget(P);
            pv_colour(P, pg->c[0], 1);
            pg->checker = 0;
            pg->pattern = 0;
            pg->image = NULL;
            continue;
        }
        if (P->tok.type == TK_KW && pv_is_transform_kw(P->tok.kw)) {
            pv_mat t, tinv;
            pv_transform_pair(P, P->tok.kw, t, tinv);
            pv_pigment_own_transform(pg, t, tinv);
            continue;
        }
        if (P->tok.type == TK_KW && P->tok.kw == K_uv_mapping) {
            pg->uv = 1;
            pg->uv_pos = P->tok.pos;
            continue;
        }
        if (P->tok.type == TK_KW && (P->tok.kw == K_quick_color || P->tok.kw == K_quick_colour)) {
            double c[5];
            pv_colour(P, c, 1);        /* used by POV-Ray below +Q6 only */
            continue;
        }
        pv_expected(P, closer == '}' ? "a colour, a pattern, a pattern modifier, a transform or '}' in the pigment"
                                     : "a colour, a pattern, a pattern modifier, a transform or ']' in the pigment_map entry");
    }
}

void pv_finish_default(pv_finish *F)
{
    rt_material m = rt_material_default();
    memset(F, 0, sizeof *F);
    F->f = m.finish;
}

/* finish { ... }, modifying *F; P->tok is 'finish' */
void pv_parse_finish(pv_parser *P, pv_finish *F)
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
            pv_sym *e = pv_tok_sym(P, &P->tok);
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
            if (back != 0) pv_unsupported(P, &pos, "backside diffuse (a second diffuse value)", "is not supported by rt");
            break;
        case K_brilliance: f->brilliance = (float)pv_float(P); break;
        case K_irid: pv_parse_irid(P, F); break;
        case K_crand: {                /* POV-Ray's random stream is per thread: no render repeats it */
            pv_pos cp = P->tok.pos;
            F->crand = pv_float(P) > 0;
            if (F->crand) {            /* include files declare such finishes that scenes never use */
                F->crand_pos = cp;
                if (!P->opt.approximate) pv_beyond(P, &cp, PV_BEYOND_CRAND);
            }
            break;
        }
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
        case K_caustics: F->has_caustics = 1; F->caustics = pv_float(P); break;
        case K_refraction:
            if (pv_float(P) != 1) pv_unsupported(P, &pos, "'refraction' other than 1", "is not supported by rt");
            break;
        case K_subsurface:
            pv_beyond(P, &pos, PV_BEYOND_SUBSURFACE);
            pv_skip_block(P);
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

static void pv_texture_body(pv_parser *P, pv_texture *T, int closer);

pv_texture *pv_texture_new(pv_parser *P)
{
    pv_texture *T = (pv_texture *)pv_alloc(P, sizeof *T);
    *T = P->deftex;
    return T;
}

/* Copies the layers beneath T, which may be an identifier's, so that T's can change. */
void pv_texture_own_layers(pv_parser *P, pv_texture *T)
{
    for (; T->below; T = T->below) {
        pv_texture *c = (pv_texture *)pv_alloc(P, sizeof *c);
        *c = *T->below;
        T->below = c;
    }
}

/* A texture { ... } at P->tok (itself perhaps layered) laid over below (NULL: none); the
   new top layer. */
pv_texture *pv_texture_layer(pv_parser *P, pv_texture *below)
{
    pv_texture *T = pv_texture_new(P), *t;
    pv_parse_texture(P, T);
    if (!below) return T;
    pv_texture_own_layers(P, T);
    for (t = T; t->below; t = t->below) continue;
    t->below = below;
    return T;
}

/* A transform of a texture: all its layers */
void pv_texture_transform(pv_parser *P, pv_texture *T, pv_mat t, pv_mat tinv)
{
    pv_texture_own_layers(P, T);
    for (; T; T = T->below) {
        pv_pigment_transform(&T->pig, t, tinv);
        pv_normal_transform(&T->nrm, t, tinv);
        pv_pigment_transform(&T->pat, t, tinv);    /* a pattern texture's pattern and its textures */
    }
}

/* texture_map { [v texture items] ... }; P->tok is texture_map. With average the values
   are weights, 1 where left out. */
static void pv_parse_texture_map(pv_parser *P, pv_texture *T)
{
    pv_pos start = P->tok.pos;
    pv_texmap *tm = (pv_texmap *)pv_zalloc(P, sizeof *tm);
    size_t cap = 0;
    if (!T->pat.pattern) pv_fail(P, &start, "a texture_map needs a pattern before it");
    pv_expect(P, '{');
    pv_enter(P);
    for (;;) {
        pv_pos pos;
        double v = 1;
        pv_next(P);
        pos = P->tok.pos;
        if (P->tok.type == '}') break;
        if (P->tok.type != '[') pv_expected(P, "'[' (a texture_map entry) or '}'");
        if (tm->count >= (T->pat.average ? RT_MATERIAL_MAP_MAX : POV_COLOR_MAP_MAX))
            pv_fail(P, &pos, T->pat.average ? "average of more than %d textures is not supported by rt"
                                              : "a texture_map has more than %d entries",
                    T->pat.average ? RT_MATERIAL_MAP_MAX : POV_COLOR_MAP_MAX);
        pv_next(P);
        pv_unget(P);
        if (!T->pat.average || !(P->tok.type == TK_KW || (P->tok.type == TK_IDENT && pv_tok_sym(P, &P->tok) &&
                                                           pv_tok_sym(P, &P->tok)->type == S_TEXTURE))) {
            v = pv_float(P);
            pv_comma(P);
        }
        pv_grow(P, (void **)&tm->tex, &cap, (size_t)tm->count, sizeof *tm->tex);
        tm->tex[tm->count] = P->deftex;
        tm->tex[tm->count].pos = pos;
        pv_texture_body(P, &tm->tex[tm->count], ']');
        tm->pos[tm->count++] = (float)v;
    }
    if (tm->count == 0) pv_fail(P, &start, "a texture_map needs at least one entry");
    pv_leave(P);
    T->tmap = tm;
}

/* checker, hexagon or brick texture { } ..., object { OBJECT texture { } ... }: a texture_map
   at the values 0, 1, 2 the pattern takes (black where left out, as for pigments) */
static void pv_texture_list(pv_parser *P, pv_texture *T)
{
    int k, n = T->pat.pat.kind == POV_PAT_HEXAGON ? 3 : 2, object = T->pat.pat.kind == POV_PAT_OBJECT;
    pv_texmap *tm;
    if (T->pat.pat.kind != POV_PAT_CHECKER && T->pat.pat.kind != POV_PAT_HEXAGON && T->pat.pat.kind != POV_PAT_BRICK &&
        !object)
        return;
    pv_next(P);
    pv_unget(P);
    if (P->tok.type != TK_KW || P->tok.kw != K_texture) return;   /* an object pattern: closed already */
    tm = (pv_texmap *)pv_zalloc(P, sizeof *tm);
    tm->tex = (pv_texture *)pv_alloc(P, (size_t)n * sizeof *tm->tex);
    for (k = 0; k < n; k++) {
        tm->tex[k] = P->deftex;
        pv_pigment_default(&tm->tex[k].pig);
        tm->tex[k].pos = P->tok.pos;
        tm->pos[k] = (float)k;
    }
    tm->count = n;
    for (k = 0; k < n; k++) {
        pv_next(P);
        if (P->tok.type != TK_KW || P->tok.kw != K_texture) { pv_unget(P); break; }
        tm->tex[k] = *pv_texture_layer(P, NULL);
        pv_comma(P);
    }
    T->tmap = tm;
    if (object) {
        pv_expect(P, '}');
        pv_leave(P);
    }
}

/* tiles { texture { }... tile2 texture { }... }: POV-Ray's old checker of two textures, each
   tile's textures layered (tile2 where checker texture { } texture { } has its first);
   P->tok is tiles */
static void pv_parse_tiles(pv_parser *P, pv_texture *T)
{
    pv_pos pos = P->tok.pos;
    pv_texmap *tm = (pv_texmap *)pv_zalloc(P, sizeof *tm);
    int k;
    pv_expect(P, '{');
    pv_enter(P);
    tm->tex = (pv_texture *)pv_alloc(P, 2 * sizeof *tm->tex);
    for (k = 0; k < 2; k++) {
        pv_texture *t = NULL;
        pv_pos at;
        pv_next(P);
        at = P->tok.pos;
        while (P->tok.type == TK_KW && P->tok.kw == K_texture) {
            t = pv_texture_layer(P, t);
            pv_next(P);
        }
        if (!t) pv_expected(P, k == 0 ? "texture (the first tile's)" : "texture (tile2's)");
        if (k == 0 && !(P->tok.type == TK_KW && P->tok.kw == K_tile2)) pv_expected(P, "texture or tile2 in tiles");
        if (k == 1 && P->tok.type != '}') pv_expected(P, "texture or '}' in tiles");
        tm->tex[1 - k] = *t;           /* the first tile where checker has its second */
        tm->tex[1 - k].pos = at;
        tm->pos[k] = (float)k;
    }
    tm->count = 2;
    pv_leave(P);
    T->pat.pattern = 1;
    T->pat.image = NULL;
    T->pat.pos = pos;
    T->pat.pat = pov_pattern_init(POV_PAT_CHECKER);
    T->pat.pat.noise_generator = 0;    /* the scene's, resolved when it is built */
    T->pat.map = NULL;
    T->pat.pmap = NULL;
    T->pat.average = 0;
    T->pat.checker = 1;
    T->tmap = tm;
}

/* texture { ... }, modifying *T (its top layer, but for transforms); P->tok is 'texture' */
void pv_parse_texture(pv_parser *P, pv_texture *T)
{
    T->pos = P->tok.pos;
    pv_expect(P, '{');
    pv_enter(P);
    pv_texture_body(P, T, '}');
    pv_leave(P);
}

/* What a texture holds, up to closer ('}', or ']' in a texture_map) */
static void pv_texture_body(pv_parser *P, pv_texture *T, int closer)
{
    int first = 1, kw;
    for (;;) {
        pv_next(P);
        if (P->tok.type == closer) break;
        if (P->tok.type == TK_IDENT) {
            pv_sym *e = pv_tok_sym(P, &P->tok);
            if (first && e && e->type == S_TEXTURE) { *T = *(pv_texture *)e->ptr; first = 0; continue; }
            /* texture { PIGMENT_ID } and texture { FINISH_ID } are allowed, for old scenes */
            if (e && e->type == S_PIGMENT) { T->pig = *(pv_pigment *)e->ptr; first = 0; continue; }
            if (e && e->type == S_FINISH) { T->fin = *(pv_finish *)e->ptr; first = 0; continue; }
        }
        if (P->tok.type == TK_KW && P->tok.kw == K_tiles) {
            /* as POV-Ray reads it: first in the texture, and only transforms after it */
            if (!first) pv_fail(P, &P->tok.pos, "tiles must come first in the texture");
            pv_parse_tiles(P, T);
            for (;;) {
                pv_mat t, tinv;
                pv_next(P);
                if (P->tok.type == closer) return;
                if (P->tok.type != TK_KW || !pv_is_transform_kw(P->tok.kw))
                    pv_expected(P, closer == '}' ? "a transform or '}' after tiles" : "a transform or ']' after tiles");
                pv_transform_pair(P, P->tok.kw, t, tinv);
                pv_texture_transform(P, T, t, tinv);
            }
        }
        if (P->tok.type == TK_KW && P->tok.kw == K_uv_mapping) {
            /* POV-Ray: first in the texture, the rest of the body a texture of its own, seen
               at the uv */
            pv_pos at = P->tok.pos;
            if (!first) pv_fail(P, &at, "uv_mapping must come first in the texture");
            pv_texture_body(P, T, closer);
            pv_uv_texture(P, T, &at);
            return;
        }
        first = 0;
        if (P->tok.type == TK_KW) {
            if (P->tok.kw == K_pigment) { pv_parse_pigment(P, &T->pig); continue; }
            if (P->tok.kw == K_finish) { pv_parse_finish(P, &T->fin); continue; }
            if (P->tok.kw == K_normal) { pv_parse_normal(P, &T->nrm); continue; }
            if (pv_is_transform_kw(P->tok.kw)) {
                pv_mat t, tinv;
                pv_transform_pair(P, P->tok.kw, t, tinv);
                pv_texture_transform(P, T, t, tinv);
                continue;
            }
            if (P->tok.kw == K_texture_map) { pv_parse_texture_map(P, T); continue; }
            if (P->tok.kw == K_material_map) { pv_parse_material_map(P, T); continue; }
            /* a pattern texture: the pattern and its modifiers */
            kw = P->tok.kw;
            if ((pv_is_pattern_kw(kw) || kw == K_average || T->pat.pattern) && kw != K_color_map &&
                kw != K_colour_map && kw != K_pigment_map && pv_pigment_item(P, &T->pat)) {
                if (pv_is_pattern_kw(kw) || kw == K_average) T->tmap = NULL;
                if (pv_is_pattern_kw(kw) && T->pat.ncolours == 0 && !T->pat.pmap) pv_texture_list(P, T);
                continue;
            }
        }
        pv_expected(P, closer == '}' ? "pigment, normal, finish, a transform or '}' in the texture"
                                     : "pigment, normal, finish, a transform or ']' in the texture_map entry");
    }
}

pv_interior *pv_interior_new(pv_parser *P)
{
    pv_interior *I = (pv_interior *)pv_zalloc(P, sizeof *I);
    I->in = rt_material_default().interior;
    return I;
}

/* interior { ... }, modifying *I; P->tok is 'interior' */
void pv_parse_interior(pv_parser *P, pv_interior *I)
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
            pv_sym *e = pv_tok_sym(P, &P->tok);
            if (e && e->type == S_INTERIOR) { *I = *(pv_interior *)e->ptr; I->pos = pos; first = 0; continue; }
        }
        first = 0;
        if (P->tok.type != TK_KW) pv_expected(P, "ior, fade_distance, fade_power, fade_color or '}'");
        switch (P->tok.kw) {
        case K_ior: I->in.ior = (float)pv_float(P); break;
        case K_fade_distance: I->in.fade_distance = (float)pv_float(P); break;
        case K_fade_power: I->in.fade_power = (float)pv_float(P); break;
        case K_fade_color: case K_fade_colour: pv_colour(P, c, 0); I->in.fade_color = pv_rgb(c); break;
        case K_caustics: I->in.caustics = (float)(45 * pv_float(P)); break;   /* POV-Ray's scale */
        case K_dispersion:
            if (pv_float(P) != 1) pv_unsupported(P, &pos, "'dispersion'", "is not supported by rt");
            break;
        case K_dispersion_samples:
            pv_float(P);               /* only used with dispersion */
            break;
        case K_media:
            pv_beyond(P, &pos, PV_BEYOND_MEDIA);
            pv_skip_block(P);
            break;
        default:
            pv_expected(P, "ior, fade_distance, fade_power, fade_color or '}'");
        }
    }
    pv_leave(P);
}

/* material { [ID] texture{} interior{} transforms }; P->tok is 'material' */
void pv_parse_material(pv_parser *P, pv_material *M)
{
    int first = 1;
    pv_expect(P, '{');
    pv_enter(P);
    for (;;) {
        pv_next(P);
        if (P->tok.type == '}') break;
        if (first && P->tok.type == TK_IDENT) {
            pv_sym *e = pv_tok_sym(P, &P->tok);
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
                M->tex = pv_texture_layer(P, M->tex);
                continue;
            }
            if (P->tok.kw == K_interior) {
                if (!M->in) M->in = pv_interior_new(P);
                pv_parse_interior(P, M->in);
                continue;
            }
            if (pv_is_transform_kw(P->tok.kw)) {
                pv_mat t, tinv;
                pv_transform_pair(P, P->tok.kw, t, tinv);
                if (M->tex) pv_texture_transform(P, M->tex, t, tinv);
                continue;
            }
        }
        pv_expected(P, "texture, interior, a transform or '}' in the material");
    }
    pv_leave(P);
}
