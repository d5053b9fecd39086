/* csg.c - intersection, difference, merge, inverse, clipped_by and bounded_by: the object tree's
   CSG nodes become one rt_csg.h
   user primitive each, over rt_shapes.h solids in world space. A union inside a CSG, or
   one that is inverted or clipped, is a CSG union (every child's surface shows, but under an
   inversion: see rt_csg.h); any other union stays a group of primitives. bounded_by is kept on shapes and CSG: bound.c tests the
   ray against the bound first, as POV-Ray does, and on a CSG that rt cannot bound itself
   (an intersection of planes, which POV-Ray cannot bound either, so its scenes give
   bounded_by for it) the bound's box is the CSG's box. On other objects it is dropped: rt bounds every object
   exactly itself, so a bound that holds its object changes nothing. */
#include "pv.h"
#include "function.h"

#include "../../examples/rt_shapes.h"
#define RT_CSG_IMPLEMENTATION
#include "../../examples/rt_csg.h"

#include <math.h>
#include <string.h>

static pv_node *pv_csg_node(pv_parser *P, int kind, const pv_pos *pos)
{
    pv_node *n = (pv_node *)pv_zalloc(P, sizeof *n);
    n->kind = kind;
    n->pos = *pos;
    pv_identity(n->m);
    return n;
}

/* Objects up to the first token that starts none (left in P->tok, ungot). */
static void pv_csg_kids(pv_parser *P, pv_node *n, const pv_pos *pos)
{
    size_t cap = 0;
    for (;;) {
        pv_node *kid;
        pv_next(P);
        kid = pv_object(P);
        if (!kid) break;
        if (kid->kind == N_LIGHT) continue;    /* a light in a CSG lights the scene */
        pv_prims_add(P, &kid->pos, &n->prims, kid->prims);
        if (kid->depth >= n->depth) n->depth = kid->depth + 1;
        if (n->depth > 1000) pv_fail(P, pos, "objects nested more than 1000 deep");
        pv_grow(P, (void **)&n->kids, &cap, n->nkids, sizeof *n->kids);
        n->kids[n->nkids++] = kid;
    }
    pv_unget(P);
}

pv_node *pv_parse_csg(pv_parser *P, const pv_pos *pos, int kw)
{
    pv_node *n = pv_csg_node(P, N_CSG, pos);
    n->csg = kw == K_intersection ? RT_CSG_INTERSECTION : kw == K_difference ? RT_CSG_DIFFERENCE : RT_CSG_MERGE;
    pv_expect(P, '{');
    pv_enter(P);
    pv_csg_kids(P, n, pos);
    if (n->nkids == 0) pv_fail(P, pos, "a %s without objects", pv_kw_name(kw));
    pv_object_mods(P, n, "an object, an object modifier or '}' in the CSG");
    pv_leave(P);
    return n;
}

/* clipped_by { objects } (all of them clip: their intersection) or clipped_by { bounded_by };
   bounded_by { objects } or bounded_by { clipped_by } (see the top). */
void pv_parse_clip(pv_parser *P, pv_node *n, int kw)
{
    pv_pos pos = P->tok.pos;
    pv_node *c = pv_csg_node(P, N_CSG, &pos);
    c->csg = RT_CSG_INTERSECTION;
    /* the object's transforms so far are not the clip's or the bound's: only those that
       follow move them with it, as in POV-Ray */
    if (!pv_invert(c->m, n->m)) pv_fail(P, &pos, "internal: a singular object transform");
    pv_expect(P, '{');
    pv_enter(P);
    pv_next(P);
    if (P->tok.type == TK_KW && (P->tok.kw == K_clipped_by || P->tok.kw == K_bounded_by) && P->tok.kw != kw) {
        pv_expect(P, '}');
        pv_leave(P);
        if (kw == K_bounded_by && n->clip) n->bound = n->clip;
        return;                        /* the other one's objects: a clip equal to the bound */
    }
    pv_unget(P);
    pv_csg_kids(P, c, &pos);
    if (c->nkids == 0) pv_expected(P, "an object");
    pv_expect(P, '}');
    pv_leave(P);
    if (kw == K_bounded_by) { n->bound = c; return; }
    if (n->clip) {                     /* a second clipped_by: both clip */
        pv_node *both = pv_csg_node(P, N_CSG, &pos);
        pv_node **k = (pv_node **)pv_alloc(P, 2 * sizeof *k);
        both->csg = RT_CSG_INTERSECTION;
        k[0] = n->clip; k[1] = c;
        both->kids = k; both->nkids = 2;
        c = both;
    }
    n->clip = c;
}

/* ---- to rt_csg.h ---- */

/* A shape node in world space (m: object to world), as shapes.c makes it. */
static void pv_csg_shape(pv_parser *P, pv_node *n, pv_mat m, rt_shape *s)
{
    if (!pv_is_shape(n))
        pv_fail(P, &n->pos, "this object is not supported inside CSG by rt (shapes, planes, isosurfaces and CSG are)");
    *s = *pv_shape_of(P, n, m);
}

static rt_csg *pv_csg_level(pv_emitter *E, pv_node *n, pv_mat w, const pv_texture *tex, const pv_xf *texw,
                           const pv_interior *in, unsigned flags, int depth);

static rt_csg *pv_csg_tree(pv_emitter *E, pv_node *n, pv_mat w, const pv_texture *tex, const pv_xf *texw,
                           const pv_interior *in, unsigned flags, int depth)
{
    pv_emit_saved s;
    rt_csg *c;
    pv_emit_inside_push(E, n, w, &s);
    c = pv_csg_level(E, n, w, tex, texw, in, flags, depth);
    pv_emit_inside_pop(E, &s);
    return c;
}

static rt_csg *pv_csg_level(pv_emitter *E, pv_node *n, pv_mat w, const pv_texture *tex, const pv_xf *texw,
                           const pv_interior *in, unsigned flags, int depth)
{
    pv_parser *P = pv_emitter_parser(E);
    rt_csg *c;
    pv_mat m;
    pv_xf own;
    size_t i;
    if (depth > 1000) pv_fail(P, &n->pos, "objects nested more than 1000 deep");
    c = (rt_csg *)pv_keep(P, sizeof *c);
    pv_compose(m, w, n->m);
    flags |= n->flags;
    if (n->tex) { tex = n->tex; texw = pv_texture_space(P, w, &own, &n->pos); }
    if (n->in) in = n->in;
    c->inverse = n->inverse;
    if (n->kind == N_CSG || n->kind == N_UNION) {
        const rt_csg **k = (const rt_csg **)pv_keep(P, (n->nkids ? n->nkids : 1) * sizeof *k);
        c->op = n->kind == N_UNION ? RT_CSG_UNION : (rt_csg_op)n->csg;
        for (i = 0; i < n->nkids; i++) k[i] = pv_csg_tree(E, n->kids[i], m, tex, texw, in, flags, depth + 1);
        c->kids = k;
        c->nkids = (int)n->nkids;
        if (!n->nkids) pv_fail(P, &n->pos, "an empty union inside CSG");
    } else if (n->kind == N_ISOSURFACE) {
        rt_user_desc *d = (rt_user_desc *)pv_keep(P, sizeof *d);
        pv_isosurface_desc(P, n, m, 0, d);
        c->op = RT_CSG_USER;
        c->user = d;
        c->material = pv_material_id(E, tex, texw, in);
        c->flags = flags;
    } else {
        rt_shape *s = (rt_shape *)pv_keep(P, sizeof *s);
        pv_csg_shape(P, n, m, s);
        if (n->kind == N_PLANE && n->inverse && s->type == RT_SHAPE_QUADRIC) {
            /* POV-Ray inverts a plane by turning its function round: the band past the
               surface that it holds stays inside, on the other side */
            int k;
            for (k = 6; k < 10; k++) s->q[k] = -s->q[k];
            c->inverse = 0;
        }
        c->op = RT_CSG_SHAPE;
        c->shape = s;
        c->material = pv_material_id(E, tex, texw, in);
        if (n->btex) c->material = pv_blobtex_material(E, n, w, m, c->material, in);
        c->flags = flags;
    }
    if (n->clip) c->clip = pv_csg_tree(E, n->clip, m, tex, texw, in, flags, depth + 1);
    return c;
}

/* The box of bounded_by's objects in world space (m: the bound's parent space to world):
   within every one of them that is a bounded shape; 0 where none is. */
static int pv_csg_bound_box(pv_parser *P, const pv_node *b, pv_mat w, rt_vec3 *lo, rt_vec3 *hi)
{
    pv_mat m;
    size_t i;
    int any = 0;
    pv_compose(m, w, (double (*)[4])b->m);
    for (i = 0; i < b->nkids; i++) {
        rt_user_desc d;
        const pv_node *k = b->kids[i];
        if (!pv_is_shape(k) || k->inverse) continue;
        {
            pv_mat km;
            pv_compose(km, m, (double (*)[4])k->m);
            rt_shape_desc(pv_shape_of(P, k, km), 0, 0, &d);
        }
        if (d.unbounded) continue;
        if (!any) { *lo = d.lo; *hi = d.hi; any = 1; continue; }
        if (d.lo.x > lo->x) lo->x = d.lo.x;
        if (d.lo.y > lo->y) lo->y = d.lo.y;
        if (d.lo.z > lo->z) lo->z = d.lo.z;
        if (d.hi.x < hi->x) hi->x = d.hi.x;
        if (d.hi.y < hi->y) hi->y = d.hi.y;
        if (d.hi.z < hi->z) hi->z = d.hi.z;
    }
    return any;
}

void pv_emit_csg(pv_emitter *E, pv_node *n, pv_mat w, const pv_texture *tex, const pv_xf *texw,
                 const pv_interior *in, unsigned flags)
{
    pv_parser *P = pv_emitter_parser(E);
    rt_csg *root = pv_csg_tree(E, n, w, tex, texw, in, flags, 0);
    rt_result r;
    pv_xf own;
    if (n->tex) { tex = n->tex; texw = pv_texture_space(P, w, &own, &n->pos); }
    if (n->in) in = n->in;
    if (rt_csg_prepare(root) != RT_OK) pv_fail(P, &n->pos, "rt could not build this CSG");
    if (n->bound && !n->inverse) {
        rt_vec3 lo, hi;
        pv_mat m;
        pv_compose(m, w, n->m);
        /* only where rt cannot bound the CSG itself: POV-Ray shows the object's hits beyond the
           bound on every ray that meets the bound, which rt's own box keeps. A polytope's box
           holds all its hits: the bound's cuts them as before. */
        if ((!root->bounded || root->polytope) && pv_csg_bound_box(P, n->bound, m, &lo, &hi)) {
            if (!root->bounded) { root->lo = lo; root->hi = hi; }
            else {
                if (lo.x > root->lo.x) root->lo.x = lo.x;
                if (lo.y > root->lo.y) root->lo.y = lo.y;
                if (lo.z > root->lo.z) root->lo.z = lo.z;
                if (hi.x < root->hi.x) root->hi.x = hi.x;
                if (hi.y < root->hi.y) root->hi.y = hi.y;
                if (hi.z < root->hi.z) root->hi.z = hi.z;
                /* disjoint: nothing shows, as rt_csg_prepare keeps it (a point) */
                if (root->hi.x < root->lo.x) root->hi.x = root->lo.x;
                if (root->hi.y < root->lo.y) root->hi.y = root->lo.y;
                if (root->hi.z < root->lo.z) root->hi.z = root->lo.z;
            }
            root->bounded = 1;
        }
    }
    /* of the flags only the light group's (the same for every part): each part has its own
       (no_shadow handed down) */
    {
        rt_user_desc d;
        pv_mat m;
        pv_compose(m, w, n->m);
        rt_csg_desc(root, pv_material_id(E, tex, texw, in),
                    flags & (RT_OBJECT_GLOBAL_LIGHTS | RT_OBJECT_LIGHT_GROUP(RT_OBJECT_LIGHT_GROUP_MAX)), &d);
        pv_bound_wrap(P, n, m, &d);
        r = rt_scene_add_user(pv_emitter_scene(E), &d, NULL);
    }
    if (r == RT_ERROR_OUT_OF_MEMORY) pv_fail(P, &n->pos, "out of memory");
    if (r == RT_ERROR_DEGENERATE) P->rejected++;
    else if (r != RT_OK) pv_fail(P, &n->pos, "rt.h refused this object: %s", rt_result_string(r));
}
