/* curved.c - POV-Ray's superellipsoid, sphere_sweep and bicubic_patch.

   superellipsoid { <e, n> object modifiers }
       examples/rt_shapes.h's rt_shape_superellipsoid (N_SUPERELLIPSOID, built by shapes.c);
       e and n must be > 0.
   sphere_sweep { linear_spline | cubic_spline | b_spline N, <centre>, radius, ...
                  [tolerance t] object modifiers }
       rt_shape_sphere_sweep (N_SWEEP, built by shapes.c). At least 2 spheres for
       linear_spline, 4 for the others (POV-Ray's limits). tolerance is POV-Ray's depth
       tolerance against self-hits; rt's hits carry error bounds instead, so it is read and
       has no effect.
   bicubic_patch { type 0|1 [flatness f] [u_steps a] [v_steps b] [uv_vectors 4 uv] 16 points object modifiers }
       POV-Ray tessellates the patch, and so does this: halved by de Casteljau in both
       directions while both step counts last, then in the one left, a subpatch flatter
       than flatness (all its control points within f of the plane through three of its
       corners: 00, 03 and 30, or 33 for one that coincides with another)
       not split further; each leaf two triangles split along its corner 00 - 33 diagonal,
       with the exact surface normal at each corner. The triangles are a mesh (N_MESH),
       made when the scene is built from the control points in world space: POV-Ray moves
       the control points with every transform and measures the flatness there.
       type (0: re-subdivided per ray, 1: stored) changes nothing in what is seen. */
#include "pv.h"

#include "examples/rt_shapes.h"

#include <math.h>
#include <stdio.h>
#include <string.h>

pv_node *pv_superellipsoid_parse(pv_parser *P)
{
    pv_pos pos = P->tok.pos, vpos;
    pv_node *n = pv_node_new(P, N_SUPERELLIPSOID, &pos);
    double v[3];
    pv_expect(P, '{');
    pv_enter(P);
    pv_next(P);
    vpos = P->tok.pos;
    pv_unget(P);
    pv_vector(P, v);
    if (!(v[0] > 0) || !(v[1] > 0) || !isfinite(v[0]) || !isfinite(v[1]))
        pv_fail(P, &vpos, "a superellipsoid's exponents <e, n> must be greater than 0, found <%g, %g>", v[0], v[1]);
    n->g[0] = v[0]; n->g[1] = v[1];
    pv_object_mods(P, n, "an object modifier or '}' in the superellipsoid");
    pv_leave(P);
    return n;
}

pv_node *pv_sweep_parse(pv_parser *P)
{
    pv_pos pos = P->tok.pos, cpos;
    pv_node *n = pv_node_new(P, N_SWEEP, &pos);
    int spline, min, i;
    double c;
    rt_sweep *sw;
    pv_expect(P, '{');
    pv_enter(P);
    pv_next(P);
    if (P->tok.type == TK_KW && P->tok.kw == K_linear_spline) spline = RT_SWEEP_LINEAR;
    else if (P->tok.type == TK_KW && P->tok.kw == K_cubic_spline) spline = RT_SWEEP_CUBIC;
    else if (P->tok.type == TK_KW && P->tok.kw == K_b_spline) spline = RT_SWEEP_BSPLINE;
    else pv_expected(P, "linear_spline, cubic_spline or b_spline in the sphere_sweep");
    min = spline == RT_SWEEP_LINEAR ? 2 : 4;
    pv_next(P);
    cpos = P->tok.pos;
    pv_unget(P);
    c = pv_float(P);
    if (!(c >= min && c <= 1000000) || c != floor(c))
        pv_fail(P, &cpos, "a sphere_sweep with this spline needs a whole number of at least %d spheres, found %g", min, c);
    n->g[0] = spline;
    n->g[1] = c;
    n->g[2] = 1e-6;                    /* POV-Ray's tolerance */
    n->sweep_pts = (double *)pv_keep(P, 4 * (size_t)c * sizeof(double));
    for (i = 0; i < (int)c; i++) {
        double v[3];
        pv_comma(P);
        pv_vector(P, v);
        pv_comma(P);
        n->sweep_pts[4 * i] = v[0]; n->sweep_pts[4 * i + 1] = v[1]; n->sweep_pts[4 * i + 2] = v[2];
        n->sweep_pts[4 * i + 3] = pv_float(P);
    }
    sw = (rt_sweep *)pv_keep(P, sizeof *sw);
    sw->segs = (rt_sweep_seg *)pv_keep(P, (size_t)rt_sweep_segments(spline, (int)c) * sizeof *sw->segs);
    n->sweep = sw;
    for (;;) {
        pv_next(P);
        if (P->tok.type == '}') break;
        if (P->tok.type == TK_KW && P->tok.kw == K_tolerance) { n->g[2] = pv_float(P); continue; }
        if (!pv_object_mod(P, n)) pv_expected(P, "tolerance, an object modifier or '}' in the sphere_sweep");
    }
    pv_leave(P);
    return n;
}

/* ---- bicubic_patch ---- */
typedef struct pv_bez {
    double cp[4][4][3];                /* the patch's control points, P[i][j] */
    double flat;
    float *pos, *nrm;
    float *par;                        /* each vertex's parameters: along the second index, the first */
    uint32_t *idx;
    size_t nv, nt, capv, capn, capi, capp;
} pv_bez;

static void pv_bern(double t, double b[4], double db[4])
{
    double s = 1 - t;
    b[0] = s * s * s; b[1] = 3 * t * s * s; b[2] = 3 * t * t * s; b[3] = t * t * t;
    db[0] = -3 * s * s; db[1] = 3 * s * s - 6 * t * s; db[2] = 6 * t * s - 3 * t * t; db[3] = 3 * t * t;
}

/* S(u, v) and its normal, u along the first index */
static void pv_bez_eval(const pv_bez *B, double u, double v, double p[3], double nr[3])
{
    double bu[4], dbu[4], bv[4], dbv[4], su[3] = {0, 0, 0}, sv[3] = {0, 0, 0};
    int i, j, k;
    pv_bern(u, bu, dbu);
    pv_bern(v, bv, dbv);
    for (k = 0; k < 3; k++) p[k] = 0;
    for (i = 0; i < 4; i++)
        for (j = 0; j < 4; j++)
            for (k = 0; k < 3; k++) {
                p[k] += bu[i] * bv[j] * B->cp[i][j][k];
                su[k] += dbu[i] * bv[j] * B->cp[i][j][k];
                sv[k] += bu[i] * dbv[j] * B->cp[i][j][k];
            }
    nr[0] = su[1] * sv[2] - su[2] * sv[1];
    nr[1] = su[2] * sv[0] - su[0] * sv[2];
    nr[2] = su[0] * sv[1] - su[1] * sv[0];
}

static uint32_t pv_bez_vertex(pv_parser *P, pv_bez *B, double u, double v)
{
    double p[3], nr[3], l;
    int k;
    pv_bez_eval(B, u, v, p, nr);
    l = pv_len3(nr);
    if (!(l > 1e-12 * (1 + pv_len3(p)))) {
        /* a degenerate corner (a row of control points in one place): the normal next to it */
        double q[3];
        pv_bez_eval(B, u + (0.5 - u) * 1e-4, v + (0.5 - v) * 1e-4, q, nr);
        l = pv_len3(nr);
    }
    pv_grow(P, (void **)&B->pos, &B->capv, 3 * B->nv + 2, sizeof(float));
    pv_grow(P, (void **)&B->nrm, &B->capn, 3 * B->nv + 2, sizeof(float));
    pv_grow(P, (void **)&B->par, &B->capp, 2 * B->nv + 1, sizeof(float));
    B->par[2 * B->nv] = (float)v;
    B->par[2 * B->nv + 1] = (float)u;
    for (k = 0; k < 3; k++) {
        B->pos[3 * B->nv + k] = (float)p[k];
        B->nrm[3 * B->nv + k] = l > 0 ? (float)(nr[k] / l) : (k == 0);
    }
    return (uint32_t)B->nv++;
}

static void pv_bez_tri(pv_parser *P, pv_bez *B, uint32_t a, uint32_t b, uint32_t c, const pv_pos *pos)
{
    pv_grow(P, (void **)&B->idx, &B->capi, 3 * B->nt + 2, sizeof(uint32_t));
    if (B->nt >= 0x7fffffff / 3) pv_fail(P, pos, "a bicubic_patch with too many triangles");
    B->idx[3 * B->nt] = a; B->idx[3 * B->nt + 1] = b; B->idx[3 * B->nt + 2] = c;
    B->nt++;
}

static double pv_dist3(const double *a, const double *b)
{
    double d[3];
    d[0] = a[0] - b[0]; d[1] = a[1] - b[1]; d[2] = a[2] - b[2];
    return pv_len3(d);
}

/* How far the subpatch's control points are from the plane of three of its corners, as
   POV-Ray measures its flatness: corners 00, 03 and 30, or where two of those coincide, 33
   in place of the second one; -1 where no three distinct corners make a plane (never flat). */
static double pv_bez_bend(double q[4][4][3])
{
    const double eps = 1e-10;
    const double *c0 = q[0][0], *c1 = q[0][3], *c2 = q[3][0];
    double e1[3], e2[3], nr[3], l, l1, l2, worst = 0;
    int i, j, k;
    if (pv_dist3(c0, c1) < eps) {
        c1 = q[3][3];
        if (pv_dist3(c0, c1) < eps || pv_dist3(c1, c2) < eps) return -1;
    } else if (pv_dist3(c0, c2) < eps) {
        c2 = q[3][3];
        if (pv_dist3(c0, c2) < eps || pv_dist3(c1, c2) < eps) return -1;
    } else if (pv_dist3(c1, c2) < eps) {
        return -1;
    }
    for (k = 0; k < 3; k++) { e1[k] = c0[k] - c1[k]; e2[k] = c2[k] - c1[k]; }
    nr[0] = e1[1] * e2[2] - e1[2] * e2[1];
    nr[1] = e1[2] * e2[0] - e1[0] * e2[2];
    nr[2] = e1[0] * e2[1] - e1[1] * e2[0];
    l = pv_len3(nr); l1 = pv_len3(e1); l2 = pv_len3(e2);
    if (!(l * l > eps * l1 * l1 * l2 * l2)) return -1;
    for (i = 0; i < 4; i++)
        for (j = 0; j < 4; j++) {
            double d = 0;
            for (k = 0; k < 3; k++) d += (q[i][j][k] - c0[k]) * nr[k];
            d = fabs(d) / l;
            if (d > worst) worst = d;
        }
    return worst;
}

/* de Casteljau halves of the 4 points a[0..3] (stride s doubles), into lo and hi */
static void pv_half(const double *a, size_t s, double *lo, double *hi, size_t so)
{
    int k;
    for (k = 0; k < 3; k++) {
        double p0 = a[k], p1 = a[s + k], p2 = a[2 * s + k], p3 = a[3 * s + k];
        double p01 = 0.5 * (p0 + p1), p12 = 0.5 * (p1 + p2), p23 = 0.5 * (p2 + p3);
        double p012 = 0.5 * (p01 + p12), p123 = 0.5 * (p12 + p23), m = 0.5 * (p012 + p123);
        lo[k] = p0; lo[so + k] = p01; lo[2 * so + k] = p012; lo[3 * so + k] = m;
        hi[k] = m; hi[so + k] = p123; hi[2 * so + k] = p23; hi[3 * so + k] = p3;
    }
}

static int pv_bez_flat(const pv_bez *B, double q[4][4][3])
{
    double d = pv_bez_bend(q);
    return d >= 0 && d < B->flat;
}

static void pv_bez_split(pv_parser *P, pv_bez *B, double q[4][4][3], double u0, double u1, double v0, double v1,
                         int du, int dv, const pv_pos *pos)
{
    double a[4][4][3], b[4][4][3];
    int i;
    if ((du == 0 && dv == 0) || pv_bez_flat(B, q)) {
        uint32_t c00 = pv_bez_vertex(P, B, u0, v0), c03 = pv_bez_vertex(P, B, u0, v1);
        uint32_t c33 = pv_bez_vertex(P, B, u1, v1), c30 = pv_bez_vertex(P, B, u1, v0);
        pv_bez_tri(P, B, c00, c03, c33, pos);
        pv_bez_tri(P, B, c00, c33, c30, pos);
        return;
    }
    if (du > 0 && dv > 0) {            /* both directions at once: four quarters */
        double um = 0.5 * (u0 + u1), vm = 0.5 * (v0 + v1), c[4][4][3];
        int h;
        for (i = 0; i < 4; i++) pv_half(q[0][i], 12, a[0][i], b[0][i], 12);
        for (h = 0; h < 2; h++) {
            double (*half)[4][3] = h ? b : a;
            double lo[4][4][3];
            for (i = 0; i < 4; i++) pv_half(half[i][0], 3, lo[i][0], c[i][0], 3);
            pv_bez_split(P, B, lo, h ? um : u0, h ? u1 : um, v0, vm, du - 1, dv - 1, pos);
            pv_bez_split(P, B, c, h ? um : u0, h ? u1 : um, vm, v1, du - 1, dv - 1, pos);
        }
        return;
    }
    if (du > 0) {                      /* halves along the first index */
        double um = 0.5 * (u0 + u1);
        for (i = 0; i < 4; i++) pv_half(q[0][i], 12, a[0][i], b[0][i], 12);
        pv_bez_split(P, B, a, u0, um, v0, v1, du - 1, 0, pos);
        pv_bez_split(P, B, b, um, u1, v0, v1, du - 1, 0, pos);
        return;
    }
    {
        double vm = 0.5 * (v0 + v1);
        for (i = 0; i < 4; i++) pv_half(q[i][0], 3, a[i][0], b[i][0], 3);
        pv_bez_split(P, B, a, u0, u1, v0, vm, 0, dv - 1, pos);
        pv_bez_split(P, B, b, u0, u1, vm, v1, 0, dv - 1, pos);
    }
}

/* The patch as read: what pv_bicubic_mesh tessellates */
struct pv_bicubic {
    double cp[4][4][3];
    double flat;
    int steps[2];
    float uvv[8];                      /* uv_vectors: the uv of P[0][0], P[0][3], P[3][3], P[3][0] */
};

/* The patch's mesh, with the control points cp */
static pv_mesh *pv_bez_mesh(pv_parser *P, const struct pv_bicubic *bz, double cp[4][4][3], const pv_pos *pos)
{
    pv_bez B;
    pv_mesh *M;
    memset(&B, 0, sizeof B);
    memcpy(B.cp, cp, sizeof B.cp);
    B.flat = bz->flat;
    pv_bez_split(P, &B, B.cp, 0, 1, 0, 1, bz->steps[0], bz->steps[1], pos);
    M = (pv_mesh *)pv_zalloc(P, sizeof *M);
    M->pos = B.pos; M->nrm = B.nrm; M->idx = B.idx; M->nv = B.nv; M->nt = B.nt;
    if (M->nt) {                       /* each corner's parameters, for uv_mapping (uv.c) */
        size_t t;
        int c;
        M->uv = (float *)pv_alloc(P, 6 * M->nt * sizeof *M->uv);
        for (t = 0; t < M->nt; t++)
            for (c = 0; c < 3; c++) {
                M->uv[6 * t + 2 * c] = B.par[2 * B.idx[3 * t + c]];
                M->uv[6 * t + 2 * c + 1] = B.par[2 * B.idx[3 * t + c] + 1];
            }
        M->uv_quad = bz->uvv;
    }
    pv_free(P, B.par);
    return M;
}

pv_mesh *pv_bicubic_mesh(pv_parser *P, const struct pv_bicubic *bz, pv_mat m, const pv_pos *pos)
{
    double cp[4][4][3];
    int i, j;
    for (i = 0; i < 4; i++)
        for (j = 0; j < 4; j++) pv_xform_point(m, bz->cp[i][j], cp[i][j]);
    return pv_bez_mesh(P, bz, cp, pos);
}

void pv_mesh_free(pv_parser *P, pv_mesh *M)
{
    pv_free(P, M->pos);
    pv_free(P, M->nrm);
    pv_free(P, M->idx);
    pv_free(P, M->uv);
    pv_free(P, M->fnrm);
    pv_free(P, M);
}

pv_node *pv_bicubic_parse(pv_parser *P)
{
    pv_pos pos = P->tok.pos;
    pv_node *n = pv_node_new(P, N_MESH, &pos);
    struct pv_bicubic *bz = (struct pv_bicubic *)pv_zalloc(P, sizeof *bz);
    pv_mesh *M;
    int type = -1, i, j;
    static const float unit[8] = {0, 0, 1, 0, 1, 1, 0, 1};   /* POV-Ray's default uv_vectors */
    memcpy(bz->uvv, unit, sizeof unit);
    pv_expect(P, '{');
    pv_enter(P);
    for (;;) {
        pv_pos ip;
        double v;
        pv_next(P);
        ip = P->tok.pos;
        if (P->tok.type == ',') continue;
        if (P->tok.type != TK_KW) { pv_unget(P); break; }
        if (P->tok.kw == K_type) {
            v = pv_float(P);
            if (v != 0 && v != 1) pv_fail(P, &ip, "a bicubic_patch's type must be 0 or 1, found %g", v);
            type = (int)v;
        } else if (P->tok.kw == K_uv_vectors) {
            for (i = 0; i < 4; i++) {
                double uv[3];
                if (i) pv_comma(P);
                pv_vector(P, uv);
                bz->uvv[2 * i] = (float)uv[0];
                bz->uvv[2 * i + 1] = (float)uv[1];
            }
        } else if (P->tok.kw == K_flatness) {
            bz->flat = pv_float(P);
        } else if (P->tok.kw == K_u_steps || P->tok.kw == K_v_steps) {
            int w = P->tok.kw == K_v_steps;
            v = pv_float(P);
            /* more would be over two million triangles per patch */
            if (!(v >= 0 && v <= 10)) pv_fail(P, &ip, "%s must be from 0 to 10, found %g", w ? "v_steps" : "u_steps", v);
            bz->steps[w] = (int)v;
        } else {
            pv_unget(P);
            break;
        }
    }
    if (type < 0) pv_fail(P, &pos, "a bicubic_patch needs its type (0 or 1)");
    for (i = 0; i < 4; i++)
        for (j = 0; j < 4; j++) {
            if (i || j) pv_comma(P);
            pv_vector(P, bz->cp[i][j]);
        }
    /* tessellated in its own space for the count of primitives only: the build tessellates
       it in world space (pv_bicubic_mesh) */
    M = pv_bez_mesh(P, bz, bz->cp, &pos);
    n->prims = M->nt;
    pv_mesh_free(P, M);
    n->bez = bz;
    pv_object_mods(P, n, "an object modifier or '}' in the bicubic_patch");
    pv_leave(P);
    return n;
}
