/* meshtex.c - textures per mesh triangle, as POV-Ray 3.7 gives them: mesh2's texture_list
   and the one or three texture indices after a face's vertex indices in face_indices; mesh {}'s
   triangle { ... texture { T } } and triangle { ... texture_list { T1 T2 T3 } } (texture
   identifiers). A face with one texture is seen with it, a face with none with the mesh's own
   (or the one handed down). A face with three is a blend of them, each shaded in full (an rt.h
   material map), weighted by how near the point is to each corner: POV-Ray's weight of corner
   A is 1 - t, with A + t (Q - A) the point and Q where the line from A through the point meets
   the opposite edge, found from the first 2 x 2 determinant (of the xy, xz, yz planes) whose
   square is not below 1e-10 (t is 0 where none is); the three weights are then divided by
   their sum. It is computed in the mesh's own space, on its single-precision vertices, with
   the corners in the order POV-Ray keeps them (it swaps the first two of a face by its
   orientation in the plane of the normal's largest component). The textures move with the
   mesh, as its own texture does. */
#include "pv.h"

#include <math.h>
#include <stdio.h>
#include <string.h>

#define PV_MESHTEX_MAX 0x7fffffff

/* A float expression starts here, not a vector (the next face's indices) */
static int pv_starts_float(pv_parser *P, const pv_tok *t)
{
    if (t->type == '<') return 0;
    if (t->type == TK_KW && (t->kw == K_x || t->kw == K_y || t->kw == K_z || t->kw == K_t || t->kw == K_u || t->kw == K_v))
        return 0;
    if (t->type == TK_IDENT) {
        pv_sym *e = pv_tok_sym(P, t);
        if (e && e->type == S_NUM && e->num.n != 1) return 0;
    }
    return pv_starts_expr(P, t);
}

void pv_meshtex_list(pv_parser *P, pv_node *n)
{
    pv_pos at = P->tok.pos, cpos;
    double c;
    size_t k, count;
    if (n->tlist) pv_fail(P, &at, "a second texture_list");
    pv_expect(P, '{');
    pv_enter(P);
    pv_next(P);
    cpos = P->tok.pos;
    pv_unget(P);
    c = pv_float(P);
    pv_comma(P);
    if (!(c >= 0 && c <= PV_MESHTEX_MAX) || c != floor(c))
        pv_fail(P, &cpos, "texture_list count %g is not a whole number from 0 to %d", c, PV_MESHTEX_MAX);
    count = (size_t)c;
    n->tlist = (pv_texture *)pv_alloc(P, (count ? count : 1) * sizeof *n->tlist);
    for (k = 0; k < count; k++) {
        pv_next(P);
        if (P->tok.type != TK_KW || P->tok.kw != K_texture) {
            char what[96];
            sprintf(what, "texture (%lu of the texture_list's %lu)", (unsigned long)k + 1, (unsigned long)count);
            pv_expected(P, what);
        }
        n->tlist[k] = P->deftex;
        pv_parse_texture(P, &n->tlist[k]);
        pv_comma(P);
    }
    pv_expect(P, '}');
    pv_leave(P);
    n->ntlist = count;
}

void pv_meshtex_indices(pv_parser *P, const pv_node *n, int32_t t[3])
{
    int k;
    t[0] = t[1] = t[2] = -1;
    for (k = 0; k < 3; k++) {
        pv_pos pos;
        double v, i;
        pv_next(P);
        pos = P->tok.pos;
        pv_unget(P);
        if (!pv_starts_float(P, &P->tok)) break;
        v = pv_float(P);
        pv_comma(P);
        if (!n->tlist) pv_fail(P, &pos, "a texture index in face_indices needs a texture_list before it");
        i = trunc(v);                  /* POV-Ray takes the integer part */
        if (!(i >= 0 && i < (double)n->ntlist))
            pv_fail(P, &pos, "texture index %g out of range (the texture_list has %lu)", v, (unsigned long)n->ntlist);
        t[k] = (int32_t)i;
    }
    if (t[1] >= 0 && t[2] < 0)
        pv_fail(P, &P->tok.pos, "a face with two texture indices (one or three, for its corners)");
}

/* P->tok: texture or texture_list after the triangle's corners; the identifiers' textures are
   kept once each in n->tlist */
static int32_t pv_meshtex_id(pv_parser *P, pv_node *n, size_t *cap)
{
    pv_sym *e;
    size_t k;
    pv_next(P);
    e = P->tok.type == TK_IDENT ? pv_tok_sym(P, &P->tok) : NULL;
    if (!e || e->type != S_TEXTURE) pv_expected(P, "a texture identifier");
    for (k = 0; k < n->ntlist; k++)
        if (memcmp(&n->tlist[k], e->ptr, sizeof *n->tlist) == 0) return (int32_t)k;
    if (n->ntlist >= PV_MESHTEX_MAX) pv_fail(P, &P->tok.pos, "too many textures in the mesh");
    pv_grow(P, (void **)&n->tlist, cap, n->ntlist, sizeof *n->tlist);
    n->tlist[n->ntlist] = *(const pv_texture *)e->ptr;
    return (int32_t)n->ntlist++;
}

void pv_meshtex_triangle(pv_parser *P, pv_node *n, size_t *cap, int32_t t[3])
{
    int three = P->tok.kw == K_texture_list, k;
    pv_expect(P, '{');
    t[0] = t[1] = t[2] = -1;
    for (k = 0; k < (three ? 3 : 1); k++) {
        if (k) pv_comma(P);
        t[k] = pv_meshtex_id(P, n, cap);
    }
    pv_expect(P, '}');
}

/* POV-Ray's first two corners swapped (its Compute_Mesh_Triangle): by the sign of the
   triangle's turn in the plane across the normal's largest component */
static int pv_meshtex_swapped(const double *p1, const double *p2, const double *p3)
{
    double u[3], v[3], s[3], ax, ay, az;
    int i, a, b;
    for (i = 0; i < 3; i++) { u[i] = p2[i] - p1[i]; v[i] = p3[i] - p1[i]; }
    s[0] = v[1] * u[2] - v[2] * u[1];
    s[1] = v[2] * u[0] - v[0] * u[2];
    s[2] = v[0] * u[1] - v[1] * u[0];
    ax = fabs(s[0]); ay = fabs(s[1]); az = fabs(s[2]);
    if (ax > ay) i = ax > az ? 0 : 2;
    else i = ay > az ? 1 : 2;
    a = i == 0 ? 1 : 0;                /* the other two axes, in order */
    b = i == 2 ? 1 : 2;
    return (p2[a] - p3[a]) * (p2[b] - p1[b]) < (p2[b] - p3[b]) * (p2[a] - p1[a]);
}

void pv_meshtex_faces(pv_parser *P, pv_node *n, const int32_t *tix, const double *corners)
{
    pv_mesh *M = n->mesh;
    size_t t, nt = M->nt;
    int any = 0, three = 0;
    for (t = 0; t < nt; t++) {
        any |= tix[3 * t] >= 0;
        three |= tix[3 * t + 1] >= 0;
    }
    if (!any) return;
    M->ftex = (int32_t *)pv_alloc(P, 3 * nt * sizeof *M->ftex);
    M->fcorner = three ? (float *)pv_zalloc(P, 9 * nt * sizeof *M->fcorner) : NULL;
    for (t = 0; t < nt; t++) {
        const double *c = corners + 9 * t;
        int order[3] = {0, 1, 2}, k, i;
        if (tix[3 * t + 1] >= 0 && pv_meshtex_swapped(c, c + 3, c + 6)) { order[0] = 1; order[1] = 0; }
        for (k = 0; k < 3; k++) {
            M->ftex[3 * t + k] = tix[3 * t + order[k]];
            if (M->fcorner)
                for (i = 0; i < 3; i++) M->fcorner[9 * t + 3 * k + i] = (float)c[3 * order[k] + i];
        }
    }
}

/* ---- the blend at a hit ---- */
typedef struct pv_meshtex_map {
    size_t nt;
    const int32_t *ftex;
    const float *fcorner;
    double inv[3][4];              /* world to the mesh's space */
    float bailout;                 /* adc_bailout: POV-Ray leaves out the textures weighing less */
    int def;                       /* the mesh's own material */
    int ids[1];                    /* the texture_list's materials (ntlist of them) */
} pv_meshtex_map;

/* t of the point e on the line from corner a towards the edge b c (1 - t: a's weight) */
static double pv_meshtex_t(const double *e, const float *a, const float *b, const float *c)
{
    double pa[3], bc[3], ba[3], q[3], d1, d2, d3, s, qa[3];
    int i;
    for (i = 0; i < 3; i++) {
        pa[i] = e[i] - a[i];
        bc[i] = (double)b[i] - c[i];
        ba[i] = (double)b[i] - a[i];
    }
    d1 = pa[0] * bc[1] - pa[1] * bc[0];
    d2 = pa[0] * bc[2] - pa[2] * bc[0];
    d3 = pa[1] * bc[2] - pa[2] * bc[1];
    if (!(d1 * d1 < PV_EPS)) s = (pa[0] * ba[1] - pa[1] * ba[0]) / d1;
    else if (!(d2 * d2 < PV_EPS)) s = (pa[0] * ba[2] - pa[2] * ba[0]) / d2;
    else if (!(d3 * d3 < PV_EPS)) s = (pa[1] * ba[2] - pa[2] * ba[1]) / d3;
    else return 0;
    for (i = 0; i < 3; i++) {          /* q: on the edge, b + s (c - b) */
        q[i] = b[i] + s * ((double)c[i] - b[i]);
        qa[i] = q[i] - a[i];
    }
    for (i = 0; i < 3; i++)
        if (!(qa[i] * qa[i] < PV_EPS)) return pa[i] / qa[i];
    return 0;
}

static int pv_meshtex_program(rt_vec3 *point, const struct rt_hit *hit, void *user, int *ids, float *w)
{
    const pv_meshtex_map *q = (const pv_meshtex_map *)user;
    const int32_t *f;
    if (hit->prim >= q->nt) { ids[0] = q->def; w[0] = 1; return 1; }
    f = q->ftex + 3 * (size_t)hit->prim;
    if (f[1] >= 0) {
        const float *c = q->fcorner + 9 * (size_t)hit->prim;
        double p[3] = {point->x, point->y, point->z}, e[3];
        float wk[3], sum;
        int i, n = 0;
        for (i = 0; i < 3; i++) e[i] = q->inv[i][0] * p[0] + q->inv[i][1] * p[1] + q->inv[i][2] * p[2] + q->inv[i][3];
        /* single precision, as POV-Ray's colour channels */
        wk[0] = (float)(1.0 - (float)pv_meshtex_t(e, c, c + 3, c + 6));
        wk[1] = (float)(1.0 - (float)pv_meshtex_t(e, c + 3, c + 6, c));
        wk[2] = (float)(1.0 - (float)pv_meshtex_t(e, c + 6, c, c + 3));
        sum = (float)(1.0 / (wk[0] + wk[1] + wk[2]));
        for (i = 0; i < 3; i++) {
            float wi = wk[i] * sum;
            if (!(wi >= q->bailout)) continue;   /* not renormalised: POV-Ray's sum falls short */
            ids[n] = q->ids[f[i]];
            w[n++] = wi;
        }
        if (n == 0) { ids[0] = q->def; w[0] = 0; n = 1; }
        return n;
    }
    ids[0] = f[0] >= 0 ? q->ids[f[0]] : q->def;
    w[0] = 1;
    return 1;
}

/* The material of a blend of n->tlist's textures: their materials (in the object's texture
   space) into ids, and a map material of program with user, which holds ids. What per-face
   textures and a blob's component textures share. */
int pv_blend_material(pv_emitter *E, const pv_node *n, pv_mat w, const pv_interior *in, int *ids,
                      rt_material_map_program program, void *user)
{
    pv_parser *P = pv_emitter_parser(E);
    pv_xf keep;
    const pv_xf *lw = pv_texture_space(P, w, &keep, &n->pos);
    rt_material mm;
    size_t k;
    for (k = 0; k < n->ntlist; k++) ids[k] = pv_material_id(E, &n->tlist[k], lw, in);
    memset(&mm, 0, sizeof mm);
    mm.pigment = rt_material_default().pigment;
    mm.finish = rt_material_default().finish;
    mm.map = program;
    mm.map_user = user;
    return pv_map_material_id(E, &mm, in, &n->pos);
}

int pv_meshtex_material(pv_emitter *E, const pv_node *n, pv_mat w, pv_mat m, int mat, const pv_interior *in)
{
    pv_parser *P = pv_emitter_parser(E);
    const pv_mesh *M = n->mesh;
    pv_meshtex_map *q;
    pv_mat inv;
    int i, j;
    if (!M || !M->ftex) return mat;
    if (!pv_invert(inv, m)) pv_fail(P, &n->pos, "the object's transform is singular");
    q = (pv_meshtex_map *)pv_keep(P, sizeof *q + n->ntlist * sizeof q->ids[0]);
    q->nt = M->nt;
    q->ftex = (const int32_t *)memcpy(pv_keep(P, 3 * M->nt * sizeof *M->ftex), M->ftex, 3 * M->nt * sizeof *M->ftex);
    if (M->fcorner)
        q->fcorner = (const float *)memcpy(pv_keep(P, 9 * M->nt * sizeof *M->fcorner), M->fcorner, 9 * M->nt * sizeof *M->fcorner);
    for (i = 0; i < 3; i++)
        for (j = 0; j < 4; j++) q->inv[i][j] = inv[i][j];
    q->def = mat;
    q->bailout = P->g.adc_bailout;
    return pv_blend_material(E, n, w, in, q->ids, pv_meshtex_program, q);
}
