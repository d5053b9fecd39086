/* uv.c - uv_mapping: a pigment evaluated at the hit's uv, <u, v, 0>, instead of its point in
   space: on mesh2 with uv_vectors, the uv of the triangle's corners interpolated with the
   hit's barycentrics. Only the pigment's own transforms move it, as in POV-Ray (not those
   of its texture or object). */
#include "pv.h"

#include <string.h>

/* the uv of every mesh emitted with some, by rt object id: 6 floats per triangle */
struct pv_uvtab {
    size_t n;
    const float **uv;
};

typedef struct pv_uvpig {
    rt_pigment inner;              /* the pigment at the uv point */
    const struct pv_uvtab *tab;
} pv_uvpig;

static rt_rgbft pv_uv_program(rt_vec3 point, const struct rt_hit *hit, void *user)
{
    const pv_uvpig *q = (const pv_uvpig *)user;
    if (hit && hit->object >= 0 && (size_t)hit->object < q->tab->n && q->tab->uv[hit->object]) {
        const float *t = q->tab->uv[hit->object] + 6 * (size_t)hit->prim;
        double b1 = hit->u, b2 = hit->v, b0 = 1 - b1 - b2;
        point = rt_vec((rt_real)(b0 * t[0] + b1 * t[2] + b2 * t[4]), (rt_real)(b0 * t[1] + b1 * t[3] + b2 * t[5]), 0);
    }
    return q->inner.program ? q->inner.program(point, hit, q->inner.user) : rt_pigment_eval(&q->inner, point);
}

static struct pv_uvtab *pv_uvtab_of(pv_parser *P)
{
    if (!P->uvtab) P->uvtab = (struct pv_uvtab *)pv_keep(P, sizeof *P->uvtab);
    return P->uvtab;
}

void pv_uv_pigment(pv_parser *P, const pv_pigment *pg, rt_pigment *out)
{
    pv_uvpig *q;
    if (!P->uv_here)
        pv_fail(P, &pg->uv_pos, "uv_mapping on this object is not supported by rt (mesh2 with uv_vectors is)");
    q = (pv_uvpig *)pv_keep(P, sizeof *q);
    q->inner = *out;
    q->tab = pv_uvtab_of(P);
    out->program = pv_uv_program;
    out->user = q;
    out->type = RT_PIGMENT_SOLID;
    out->opaque = q->inner.program ? q->inner.opaque : q->inner.color[0].f == 0 && q->inner.color[0].t == 0 &&
                                                       q->inner.color[1].f == 0 && q->inner.color[1].t == 0;
}

void pv_uv_mesh(pv_parser *P, int object, const pv_mesh *M)
{
    struct pv_uvtab *T = pv_uvtab_of(P);
    float *uv;
    if (!M->uv || object < 0) return;
    if ((size_t)object >= T->n) {
        size_t n = T->n ? T->n : 16;
        const float **a;
        while (n <= (size_t)object) n *= 2;
        a = (const float **)pv_keep(P, n * sizeof *a);   /* zeroed; the old array stays kept */
        if (T->n) memcpy(a, T->uv, T->n * sizeof *a);
        T->uv = a;
        T->n = n;
    }
    uv = (float *)pv_keep(P, 6 * M->nt * sizeof *uv);
    memcpy(uv, M->uv, 6 * M->nt * sizeof *uv);
    T->uv[object] = uv;
}
