/* inside.c - inside(OBJECT, POINT): 1 where the point is inside the object, else 0, at parse
   time, as POV-Ray 3.7's float function; and the object pattern's value, the same test at
   render time.

   The object is built as an rt_csg.h tree in world space (its transforms applied, shapes as
   rt_shapes.h makes them, isosurfaces through their inside test), so the answer is the
   inside test that CSG renders with: unions and merges are inside any part, intersections
   inside all, differences inside the first and no other, inverse swaps it, clipped_by
   confines it to the clip; bounded_by plays no part (as in POV-Ray). On the surface each
   shape answers as its CSG inside test does. The tree is built once per object and kept.

   POV-Ray takes only an object identifier, and only solids: a triangle, a mesh (the reader
   has no inside_vector), a bicubic patch or a light source anywhere in the object is an
   error. A polygon or a disc is accepted (a polygon is never inside, a disc is the half-space
   behind it). The object pattern takes any object: those parts are never inside there. */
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

static int pv_no_hits(const void *user, const rt_ray *ray, rt_user_hit *hits, int max)
{
    (void)user; (void)ray; (void)hits; (void)max;
    return 0;
}

/* The tree of n in world space w. POV-Ray inverts a CSG by inverting its children and
   swapping union and intersection (a difference is the intersection of the first with the
   others inverted); so `inv`, the inversions above, is handed down to the leaves, and a
   non-solid (never inside, inverted or not) stays outside in an inverse union too. */
static rt_csg *pv_inside_tree(pv_parser *P, const pv_node *n, pv_mat w, int inv, int depth)
{
    rt_csg *c;
    pv_mat m;
    size_t i;
    if (depth > 1000) pv_fail(P, &n->pos, "objects nested more than 1000 deep");
    c = (rt_csg *)pv_keep(P, sizeof *c);
    pv_compose(m, w, (double (*)[4])n->m);
    inv ^= n->inverse != 0;
    c->material = -1;
    if ((n->kind == N_CSG || n->kind == N_UNION) && n->nkids) {
        const rt_csg **k = (const rt_csg **)pv_keep(P, n->nkids * sizeof *k);
        int all = n->kind == N_CSG && n->csg != RT_CSG_MERGE;    /* intersection, difference */
        c->op = all != inv ? RT_CSG_INTERSECTION : RT_CSG_UNION;
        for (i = 0; i < n->nkids; i++)
            k[i] = pv_inside_tree(P, n->kids[i], m, inv ^ (i > 0 && n->kind == N_CSG && n->csg == RT_CSG_DIFFERENCE),
                                  depth + 1);
        c->kids = k;
        c->nkids = (int)n->nkids;
    } else if (n->kind == N_ISOSURFACE) {
        rt_user_desc *d = (rt_user_desc *)pv_keep(P, sizeof *d);
        pv_isosurface_desc(P, n, m, 0, d);
        c->op = RT_CSG_USER;
        c->user = d;
        c->inverse = inv;
    } else if (pv_is_shape(n)) {
        c->op = RT_CSG_SHAPE;
        c->shape = pv_shape_of(P, n, m);
        c->inverse = inv;
    } else if (pv_not_solid(n, 0) || n->kind == N_CSG || n->kind == N_UNION) {
        static const rt_user_desc never = {{0, 0, 0}, {0, 0, 0}, 0, pv_no_hits, NULL, NULL, -1, 0, NULL};
        c->op = RT_CSG_USER;           /* never inside (the object pattern takes these) */
        c->user = &never;
    } else {
        pv_fail(P, &n->pos, "inside(): rt cannot test this object");
    }
    if (n->clip) c->clip = pv_inside_tree(P, n->clip, m, 0, depth + 1);
    return c;
}

/* obj's tree, built once */
static const rt_csg *pv_inside_root(pv_parser *P, const pv_node *obj, const pv_pos *at)
{
    pv_insides *t;
    for (t = P->insides; t && t->n != obj; t = t->next) {}
    if (!t) {
        pv_mat id;
        t = (pv_insides *)pv_keep(P, sizeof *t);
        t->n = obj;
        pv_identity(id);
        t->root = pv_inside_tree(P, obj, id, 0, 0);
        if (rt_csg_prepare(t->root) != RT_OK) pv_fail(P, at, "rt could not build this object's inside test");
        t->next = P->insides;
        P->insides = t;
    }
    return t->root;
}

static double pv_object_pattern_value(const void *fn, double x, double y, double z)
{
    return rt_csg_inside((const rt_csg *)fn, rt_vec((rt_real)x, (rt_real)y, (rt_real)z)) ? 1 : 0;
}

/* object { OBJECT_IDENTIFIER | OBJECT ...: the object pattern's object, after its keyword.
   Any object is taken, as POV-Ray takes it: triangles, meshes, bicubic patches and light
   sources are never inside. */
void pv_object_pattern_args(pv_parser *P, pov_pattern *pat)
{
    pv_pos at;
    pv_node *obj = pv_braced_object(P, &at, 0);
    if (!obj) pv_expected(P, "an object identifier or an object in the object pattern");
    pat->function = pv_object_pattern_value;
    pat->fn = pv_inside_root(P, obj, &at);
}

/* inside ( OBJECT_IDENTIFIER, POINT ); P->tok is the keyword */
void pv_inside_call(pv_parser *P, pv_val *r)
{
    pv_node *obj;
    pv_pos at;
    double p[3];
    const char *why;
    obj = pv_object_argument(P, &at);
    if ((why = pv_not_solid(obj, 0)) != NULL)
        pv_fail(P, &at, "inside() needs a solid object: this one holds %s (POV-Ray refuses it too)", why);
    pv_comma(P);
    pv_vector(P, p);
    pv_expect(P, ')');
    r->n = 1;
    r->v[0] = pv_object_pattern_value(pv_inside_root(P, obj, &at), p[0], p[1], p[2]);
}
