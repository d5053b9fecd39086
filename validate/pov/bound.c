/* bound.c - bounded_by as POV-Ray 3.7 applies it: an object is tested only by the rays that
   meet its bound (hit any of the bound's objects, or start inside it), and then all its hits
   count, inside the bound or not. For a bound that holds its object this changes nothing;
   for an unbounded shape (a quartic, a poly) it is what cuts the visible part off, at the
   bound's silhouette. pv_bound_wrap puts that test in front of a primitive's programs. */
#include "pv.h"

#include "examples/rt_shapes.h"

#include <float.h>

typedef struct pv_bounded {
    rt_user_desc inner;
    const rt_shape **bound;        /* world space; all must be met */
    int nbound;
} pv_bounded;

static int pv_bound_met(const pv_bounded *b, const rt_ray *ray)
{
    int i;
    for (i = 0; i < b->nbound; i++) {
        rt_ray r = *ray;
        rt_user_hit h;
        r.tmin = 0; r.tmax = (rt_real)(sizeof(rt_real) == sizeof(float) ? FLT_MAX : DBL_MAX);   /* the whole ray */
        if (rt_shape_intersect(b->bound[i], &r, &h, 1) < 1 && !rt_shape_inside(b->bound[i], ray->org)) return 0;
    }
    return 1;
}

static int pv_bound_intersect(const void *user, const rt_ray *ray, rt_user_hit *hits, int max)
{
    const pv_bounded *b = (const pv_bounded *)user;
    if (!pv_bound_met(b, ray)) return 0;
    return b->inner.intersect(b->inner.user, ray, hits, max);
}

static int pv_bound_inside(const void *user, rt_vec3 p)
{
    const pv_bounded *b = (const pv_bounded *)user;
    return b->inner.inside ? b->inner.inside(b->inner.user, p) : 0;
}

static void pv_bound_part(const void *user, uint32_t prim, int *material, unsigned *flags)
{
    const pv_bounded *b = (const pv_bounded *)user;
    b->inner.part(b->inner.user, prim, material, flags);
}

void pv_bound_wrap(pv_parser *P, const pv_node *n, pv_mat m, rt_user_desc *d)
{
    pv_bounded *b;
    const pv_node *bn = n->bound;
    size_t i;
    /* only around what rt cannot bound itself (a poly, a quartic, their CSG): a bound smaller
       than a bounded object showed where POV-Ray's own bound test and rt's differ (tests/
       test_rt_cli.c's clipped sphere), and rt bounds such an object exactly anyway */
    if (!bn || !d->unbounded) return;
    for (i = 0; i < bn->nkids; i++)
        if (!pv_is_shape(bn->kids[i])) return;   /* not a shape: dropped, as a bound that holds its object */
    b = (pv_bounded *)pv_keep(P, sizeof *b);
    b->bound = (const rt_shape **)pv_keep(P, bn->nkids * sizeof *b->bound);
    for (i = 0; i < bn->nkids; i++) {
        pv_mat mb, w;
        const rt_shape *s;
        pv_compose(mb, m, (double (*)[4])bn->m);
        pv_compose(w, mb, bn->kids[i]->m);
        s = pv_shape_of(P, bn->kids[i], w);
        if (s->type == RT_SHAPE_NONE) continue;
        b->bound[b->nbound++] = s;
    }
    b->inner = *d;
    d->user = b;
    d->intersect = pv_bound_intersect;
    d->inside = pv_bound_inside;
    d->part = b->inner.part ? pv_bound_part : NULL;
}
