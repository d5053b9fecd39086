/* uv.c - uv_mapping: a pigment evaluated at the hit's uv, <u, v, 0>, instead of its point in
   space: on mesh2 with uv_vectors, the uv of the triangle's corners interpolated with the
   hit's barycentrics; on a bicubic_patch, the patch parameters (s along the rows of control
   points, t across them) interpolated so, then mapped bilinearly through its uv_vectors
   A B C D (default <0,0> <1,0> <1,1> <0,1>): (1-s)(1-t) A + s(1-t) B + s t C + (1-s) t D, as
   POV-Ray's renders show. Only the pigment's own transforms move it, as in POV-Ray (not those
   of its texture or object). A uv-mapped normal's pattern is evaluated at that point too,
   its transforms as the pigment's. uv_mapping among an object's modifiers uv-maps the pigments
   of the textures given after it, their texture's transforms too. */
#include "pv.h"

#include <math.h>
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

/* The hit's uv point <u, v, 0>; point itself where the hit has no uv */
static rt_vec3 pv_uv_point(const struct pv_uvtab *tab, rt_vec3 point, const struct rt_hit *hit)
{
    if (hit && hit->object >= 0 && (size_t)hit->object < tab->n && tab->uv[hit->object]) {
        const float *t = tab->uv[hit->object] + 6 * (size_t)hit->prim;
        double b1 = hit->u, b2 = hit->v, b0 = 1 - b1 - b2;
        const float *q4 = tab->quad[hit->object];
        double u = b0 * t[0] + b1 * t[2] + b2 * t[4], v = b0 * t[1] + b1 * t[3] + b2 * t[5];
        if (q4) {
            double w0 = (1 - u) * (1 - v), w1 = u * (1 - v), w2 = u * v, w3 = (1 - u) * v;
            double mu = w0 * q4[0] + w1 * q4[2] + w2 * q4[4] + w3 * q4[6];
            v = w0 * q4[1] + w1 * q4[3] + w2 * q4[5] + w3 * q4[7];
            u = mu;
        }
        point = rt_vec((rt_real)u, (rt_real)v, 0);
    }
    return point;
}

static rt_rgbft pv_uv_program(rt_vec3 point, const struct rt_hit *hit, void *user)
{
    const pv_uvpig *q = (const pv_uvpig *)user;
    point = pv_uv_point(q->tab, point, hit);
    return q->inner.program ? q->inner.program(point, hit, q->inner.user) : rt_pigment_eval(&q->inner, point);
}

typedef struct pv_uvnrm {
    rt_normal inner;               /* the normal perturbed at the uv point */
    const struct pv_uvtab *tab;
    int framed;
    double fwd[3][3], inv[3][3];   /* framed: the texture's transforms, linear part, and inverse */
} pv_uvnrm;

static rt_vec3 pv_unit(double x, double y, double z)
{
    double l = sqrt(x * x + y * y + z * z);
    if (l > 0) { x /= l; y /= l; z /= l; }
    return rt_vec((rt_real)x, (rt_real)y, (rt_real)z);
}

/* POV-Ray perturbs the normal as it does elsewhere, only the pattern evaluated at the uv
   point: the perturbation, the pattern's gradient in uv space, is added to the world normal
   (a normal's own uv_mapping), or, for a texture's, to the normal taken into the frame of
   the transforms given to the texture after it (by their transpose, made unit) and taken
   back (by their inverse transpose, made unit) */
static rt_vec3 pv_uv_normal_program(rt_vec3 point, const struct rt_hit *hit, rt_vec3 n, void *user)
{
    const pv_uvnrm *q = (const pv_uvnrm *)user;
    rt_vec3 m;
    point = pv_uv_point(q->tab, point, hit);
    if (!q->framed) return q->inner.program(point, hit, n, q->inner.user);
    n = pv_unit(q->fwd[0][0] * n.x + q->fwd[1][0] * n.y + q->fwd[2][0] * n.z,
                q->fwd[0][1] * n.x + q->fwd[1][1] * n.y + q->fwd[2][1] * n.z,
                q->fwd[0][2] * n.x + q->fwd[1][2] * n.y + q->fwd[2][2] * n.z);
    m = q->inner.program(point, hit, n, q->inner.user);
    return pv_unit(q->inv[0][0] * m.x + q->inv[1][0] * m.y + q->inv[2][0] * m.z,
                   q->inv[0][1] * m.x + q->inv[1][1] * m.y + q->inv[2][1] * m.z,
                   q->inv[0][2] * m.x + q->inv[1][2] * m.y + q->inv[2][2] * m.z);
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

void pv_uv_normal(pv_parser *P, const pv_normal *N, pv_mat frame, rt_normal *out)
{
    pv_uvnrm *q;
    if (!P->uv_here)
        pv_fail(P, &N->pig.uv_pos, "uv_mapping on this object is not supported by rt (mesh2 with uv_vectors and bicubic_patch are)");
    q = (pv_uvnrm *)pv_keep(P, sizeof *q);
    if (frame) {
        pv_mat inv;
        int i, j;
        if (!pv_invert(inv, frame)) pv_fail(P, &N->pig.uv_pos, "the texture's transform is singular");
        q->framed = 1;
        for (i = 0; i < 3; i++)
            for (j = 0; j < 3; j++) { q->fwd[i][j] = frame[i][j]; q->inv[i][j] = inv[i][j]; }
    }
    q->inner = *out;
    q->tab = pv_uvtab_of(P);
    out->program = pv_uv_normal_program;
    out->user = q;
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

/* The layers of T uv-mapped; framed: a texture's uv_mapping (its normals perturbed in the
   frame of the texture's later transforms), else the object's (POV-Ray leaves its textures
   untransformed then: no frame) */
static void pv_uv_layers(pv_parser *P, pv_texture *T, const pv_pos *at, int framed)
{
    for (; T; T = T->below) {
        if (T->tmap) pv_fail(P, at, "uv_mapping of an object with a texture_map is not supported by rt");
        T->pig.uv = 1;
        T->pig.uv_pos = *at;
        if (T->nrm.on && !T->nrm.pig.uv) {
            T->nrm.pig.uv = 1;
            T->nrm.pig.uv_pos = *at;
            T->nrm.uv_tex = framed;
            pv_identity(T->nrm.uv_m);
        }
    }
}

/* Every pigment and normal of the texture T (its layers) uv-mapped from here on; at is the uv_mapping */
void pv_uv_texture(pv_parser *P, pv_texture *T, const pv_pos *at)
{
    pv_uv_layers(P, T, at, 1);
}

void pv_uv_object_mapping(pv_parser *P, pv_node *n)
{
    if (n->uv_mapping && n->tex) pv_uv_layers(P, n->tex, &n->uv_pos, 0);
}
