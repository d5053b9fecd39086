/* inside.c - inside(OBJECT, POINT): 1 where the point is inside the object, else 0, at parse
   time, as POV-Ray 3.7's float function.

   The object is built as an rt_csg.h tree in world space (its transforms applied, shapes as
   rt_shapes.h makes them, isosurfaces through their inside test), so the answer is the
   inside test that CSG renders with: unions and merges are inside any part, intersections
   inside all, differences inside the first and no other, inverse swaps it, clipped_by
   confines it to the clip; bounded_by plays no part (as in POV-Ray). On the surface each
   shape answers as its CSG inside test does. The tree is built once per object and kept.

   POV-Ray takes only an object identifier, and only solids: a triangle, a mesh (the reader
   has no inside_vector), a bicubic patch or a light source anywhere in the object is an
   error. A polygon or a disc is accepted (a polygon is never inside, a disc is the half-space
   behind it). */
#include "pv.h"
#include "function.h"

#include "examples/rt_shapes.h"
#include "examples/rt_csg.h"

#include <string.h>

typedef struct pv_insides {
    const pv_node *n;
    rt_csg *root;
    struct pv_insides *next;
} pv_insides;

/* what in n makes it no solid, or NULL */
static const char *pv_not_solid(const pv_node *n, int depth)
{
    size_t i;
    const char *w;
    if (depth > 1000) return NULL;     /* pv_inside_tree says so */
    switch (n->kind) {
    case N_TRIANGLE: case N_SMOOTH: return "a triangle";
    case N_MESH: return n->bez ? "a bicubic_patch" : "a mesh";
    case N_LIGHT: return "a light_source";
    default: break;
    }
    for (i = 0; i < n->nkids; i++)
        if ((w = pv_not_solid(n->kids[i], depth + 1)) != NULL) return w;
    return n->clip ? pv_not_solid(n->clip, depth + 1) : NULL;
}

static rt_csg *pv_inside_tree(pv_parser *P, const pv_node *n, pv_mat w, int depth)
{
    rt_csg *c;
    pv_mat m;
    size_t i;
    if (depth > 1000) pv_fail(P, &n->pos, "objects nested more than 1000 deep");
    c = (rt_csg *)pv_keep(P, sizeof *c);
    pv_compose(m, w, (double (*)[4])n->m);
    c->inverse = n->inverse;
    c->material = -1;
    if (n->kind == N_CSG || n->kind == N_UNION) {
        const rt_csg **k = (const rt_csg **)pv_keep(P, (n->nkids ? n->nkids : 1) * sizeof *k);
        c->op = n->kind == N_UNION ? RT_CSG_UNION : (rt_csg_op)n->csg;
        for (i = 0; i < n->nkids; i++) k[i] = pv_inside_tree(P, n->kids[i], m, depth + 1);
        c->kids = k;
        c->nkids = (int)n->nkids;
    } else if (n->kind == N_ISOSURFACE) {
        rt_user_desc *d = (rt_user_desc *)pv_keep(P, sizeof *d);
        pv_isosurface_desc(P, n, m, 0, d);
        c->op = RT_CSG_USER;
        c->user = d;
    } else if (pv_is_shape(n)) {
        c->op = RT_CSG_SHAPE;
        c->shape = pv_shape_of(P, n, m);
    } else {
        pv_fail(P, &n->pos, "inside(): rt cannot test this object");
    }
    if (n->clip) c->clip = pv_inside_tree(P, n->clip, m, depth + 1);
    return c;
}

/* inside ( OBJECT_IDENTIFIER, POINT ); P->tok is the keyword */
void pv_inside_call(pv_parser *P, pv_val *r)
{
    pv_node *obj;
    pv_insides *t;
    pv_pos at;
    double p[3];
    const char *why;
    obj = pv_object_argument(P, &at);
    if ((why = pv_not_solid(obj, 0)) != NULL)
        pv_fail(P, &at, "inside() needs a solid object: this one holds %s (POV-Ray refuses it too)", why);
    pv_comma(P);
    pv_vector(P, p);
    pv_expect(P, ')');
    for (t = P->insides; t && t->n != obj; t = t->next) {}
    if (!t) {
        pv_mat id;
        t = (pv_insides *)pv_keep(P, sizeof *t);
        t->n = obj;
        pv_identity(id);
        t->root = pv_inside_tree(P, obj, id, 0);
        if (rt_csg_prepare(t->root) != RT_OK) pv_fail(P, &at, "inside(): rt could not build this object");
        t->next = P->insides;
        P->insides = t;
    }
    r->n = 1;
    r->v[0] = rt_csg_inside(t->root, rt_vec((rt_real)p[0], (rt_real)p[1], (rt_real)p[2])) ? 1 : 0;
}
