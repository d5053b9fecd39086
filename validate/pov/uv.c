/* uv.c - uv_mapping: a pigment evaluated at the hit's uv, <u, v, 0>, instead of its point in
   space: on mesh2 with uv_vectors, the uv of the triangle's corners interpolated with the
   hit's barycentrics; on a bicubic_patch, the patch parameters (s along the rows of control
   points, t across them) interpolated so, then mapped bilinearly through its uv_vectors
   A B C D (default <0,0> <1,0> <1,1> <0,1>): (1-s)(1-t) A + s(1-t) B + s t C + (1-s) t D, as
   POV-Ray's renders show. Only the pigment's own transforms move it, as in POV-Ray (not those
   of its texture or object). uv_mapping among an object's modifiers uv-maps the pigments
   of the textures given after it, their texture's transforms too. */
#include "pv.h"

#include <string.h>

/* the uv of every mesh emitted with some, by rt object id: 6 floats per triangle */
struct pv_uvtab {
    size_t n;
    const float **uv;
    const float **quad;            /* a bicubic_patch's uv_vectors (8 floats), or NULL */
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
        const float *q4 = q->tab->quad[hit->object];
        double u = b0 * t[0] + b1 * t[2] + b2 * t[4], v = b0 * t[1] + b1 * t[3] + b2 * t[5];
        if (q4) {
            double w0 = (1 - u) * (1 - v), w1 = u * (1 - v), w2 = u * v, w3 = (1 - u) * v;
            double mu = w0 * q4[0] + w1 * q4[2] + w2 * q4[4] + w3 * q4[6];
            v = w0 * q4[1] + w1 * q4[3] + w2 * q4[5] + w3 * q4[7];
            u = mu;
        }
        point = rt_vec((rt_real)u, (rt_real)v, 0);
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
        pv_fail(P, &pg->uv_pos, "uv_mapping on this object is not supported by rt (mesh2 with uv_vectors and bicubic_patch are)");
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
        const float **a, **b;
        while (n <= (size_t)object) n *= 2;
        a = (const float **)pv_keep(P, n * sizeof *a);   /* zeroed; the old arrays stay kept */
        b = (const float **)pv_keep(P, n * sizeof *b);
        if (T->n) memcpy(a, T->uv, T->n * sizeof *a);
        if (T->n) memcpy(b, T->quad, T->n * sizeof *b);
        T->uv = a;
        T->quad = b;
        T->n = n;
    }
    uv = (float *)pv_keep(P, 6 * M->nt * sizeof *uv);
    memcpy(uv, M->uv, 6 * M->nt * sizeof *uv);
    T->uv[object] = uv;
    if (M->uv_quad) {
        float *q4 = (float *)pv_keep(P, 8 * sizeof *q4);
        memcpy(q4, M->uv_quad, 8 * sizeof *q4);
        T->quad[object] = q4;
    }
}

/* Every pigment of the texture T (its layers) uv-mapped from here on; at is the uv_mapping */
void pv_uv_texture(pv_parser *P, pv_texture *T, const pv_pos *at)
{
    for (; T; T = T->below) {
        if (T->tmap) pv_fail(P, at, "uv_mapping of an object with a texture_map is not supported by rt");
        if (T->nrm.on && (T->nrm.pig.pattern || T->nrm.facets || T->nrm.bump))
            pv_fail(P, at, "uv_mapping of an object with a normal is not supported by rt");
        T->pig.uv = 1;
        T->pig.uv_pos = *at;
    }
}

void pv_uv_object_mapping(pv_parser *P, pv_node *n)
{
    if (n->uv_mapping && n->tex) pv_uv_texture(P, n->tex, &n->uv_pos);
}
