/* shapes.c - box, cylinder, cone, disc, torus and quadric (and prism.c's outlines), and spheres that rt.h's own
   sphere cannot be (an ellipsoid, an inverse sphere): read with POV-Ray's parameters and
   built as examples/rt_shapes.h shapes on rt.h's user-geometry seam.

   The shapes live as long as the scene (pv_keep: pov_scene_free frees them), since rt.h
   keeps pointers to them. pv_shape_of is what CSG builds on: a node and its transform to
   one rt_shape. */
#include "pv.h"

#define RT_SHAPES_IMPLEMENTATION
#include "examples/rt_shapes.h"

#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

/* ---- memory that outlives the load: a chain of blocks that the pov_scene owns ---- */
typedef struct pv_kept { struct pv_kept *next; rt_scene *scene; } pv_kept;
#define PV_KEPT_HDR ((sizeof(pv_kept) + sizeof(pv_align) - 1) / sizeof(pv_align) * sizeof(pv_align))

void *pv_keep(pv_parser *P, size_t n)
{
    pv_kept *k;
    if (n > (size_t)-1 - PV_KEPT_HDR) pv_fail(P, NULL, "out of memory");
    k = (pv_kept *)calloc(1, PV_KEPT_HDR + n);
    if (!k) pv_fail(P, NULL, "out of memory");
    k->next = (pv_kept *)P->kept;
    P->kept = k;
    return (char *)k + PV_KEPT_HDR;
}

void pv_keep_scene(pv_parser *P, rt_scene *s)
{
    pv_kept *k = (pv_kept *)((char *)pv_keep(P, 0) - PV_KEPT_HDR);
    k->scene = s;
}

void pv_keep_free(void *chain)
{
    pv_kept *k = (pv_kept *)chain;
    while (k) {
        pv_kept *next = k->next;
        rt_scene_destroy(k->scene);
        free(k);
        k = next;
    }
}

/* ---- reading ---- */
static const char *pv_shape_name(int kind)
{
    switch (kind) {
    case N_BOX: return "box";
    case N_CYLINDER: return "cylinder";
    case N_CONE: return "cone";
    case N_DISC: return "disc";
    case N_TORUS: return "torus";
    case N_QUADRIC: return "quadric";
    case N_SPHERE: return "sphere";
    case N_PLANE: return "plane";
    case N_POLY: return "polynomial";
    case N_BLOB: return "blob";
    case N_PRISM: return "prism";
    case N_SUPERELLIPSOID: return "superellipsoid";
    case N_SWEEP: return "sphere_sweep";
    case N_LATHE: return "lathe";
    case N_SOR: return "sor";
    case N_HFIELD: return "height_field";
    case N_JULIA: return "julia_fractal";
    default: return "object";
    }
}

const char *pv_node_shape_name(const pv_node *n)
{
    static const char *const outlines[3] = {"prism", "polygon", "text"};
    if (n->kind == N_PRISM && n->g[0] >= 0 && n->g[0] <= 2) return outlines[(int)n->g[0]];
    return pv_shape_name(n->kind);
}

/* The parameters of each shape, in n->g:
     box       g[0..2] g[3..5]          corners
     cylinder  g[0..2] g[3..5] g[6]     base, cap, radius; g[7] open
     cone      g[0..2] g[3] g[4..6] g[7] base, base radius, cap, cap radius; g[8] open
     disc      g[0..2] g[3..5] g[6] g[7] centre, normal, radius, hole radius
     torus     g[0] g[1]                major, minor radius
     quadric   g[0..9]                  A..J
   P->tok is the shape's keyword. */
pv_node *pv_shape_parse(pv_parser *P)
{
    pv_pos pos = P->tok.pos;
    int kind, k;
    pv_node *n;
    char what[64];
    switch (P->tok.kw) {
    case K_box: kind = N_BOX; break;
    case K_cylinder: kind = N_CYLINDER; break;
    case K_cone: kind = N_CONE; break;
    case K_disc: kind = N_DISC; break;
    case K_torus: kind = N_TORUS; break;
    default: kind = N_QUADRIC; break;
    }
    n = pv_node_new(P, kind, &pos);
    pv_expect(P, '{');
    pv_enter(P);
    switch (kind) {
    case N_BOX:
        pv_vector(P, n->g); pv_comma(P); pv_vector(P, n->g + 3);
        break;
    case N_CYLINDER:
        pv_vector(P, n->g); pv_comma(P); pv_vector(P, n->g + 3); pv_comma(P);
        n->g[6] = pv_float(P);
        break;
    case N_CONE:
        pv_vector(P, n->g); pv_comma(P); n->g[3] = pv_float(P); pv_comma(P);
        pv_vector(P, n->g + 4); pv_comma(P); n->g[7] = pv_float(P);
        break;
    case N_DISC:
        pv_vector(P, n->g); pv_comma(P); pv_vector(P, n->g + 3); pv_comma(P);
        n->g[6] = pv_float(P);
        pv_comma(P);
        pv_next(P);
        pv_unget(P);
        if (pv_starts_expr(P, &P->tok)) n->g[7] = pv_float(P);
        break;
    case N_TORUS:
        n->g[0] = pv_float(P); pv_comma(P); n->g[1] = pv_float(P);
        break;
    default:
        for (k = 0; k < 3; k++) {
            pv_vector(P, n->g + 3 * k);
            pv_comma(P);
        }
        n->g[9] = pv_float(P);
        break;
    }
    /* as POV-Ray: `open` once, right after the parameters; `sturm` among the modifiers */
    if (kind == N_CYLINDER || kind == N_CONE) {
        pv_next(P);
        if (P->tok.type == TK_KW && P->tok.kw == K_open) n->g[kind == N_CONE ? 8 : 7] = 1;
        else pv_unget(P);
    }
    snprintf(what, sizeof what, "an object modifier or '}' in the %s", pv_shape_name(kind));
    for (;;) {
        pv_next(P);
        if (P->tok.type == '}') break;
        if (!pv_object_mod(P, n)) pv_expected(P, what);
    }
    if (kind == N_CYLINDER || (kind == N_CONE && fabs(n->g[3] - n->g[7]) < PV_EPS)) {
        double d[3];
        const double *cap = n->g + (kind == N_CONE ? 4 : 3);
        for (k = 0; k < 3; k++) d[k] = cap[k] - n->g[k];
        if (pv_len3(d) < PV_EPS) pv_fail(P, &pos, "degenerate %s: its base point is its cap point (POV-Ray stops here too)", pv_shape_name(kind));
    } else if (kind == N_CONE) {
        double d[3];
        for (k = 0; k < 3; k++) d[k] = n->g[4 + k] - n->g[k];
        if (pv_len3(d) < PV_EPS) pv_fail(P, &pos, "degenerate cone: its base point is its cap point (POV-Ray stops here too)");
        if (n->g[3] < 0 || n->g[7] < 0) pv_fail(P, &pos, "a cone with a negative radius is not supported by rt");
    } else if (kind == N_TORUS && n->g[0] < 0) {
        pv_fail(P, &pos, "a torus with a negative major radius is not supported by rt");
    }
    pv_leave(P);
    return n;
}

/* ---- building ---- */
static int pv_mat_identity(pv_mat m)
{
    int i, j;
    for (i = 0; i < 3; i++)
        for (j = 0; j < 4; j++)
            if (m[i][j] != (i == j)) return 0;
    return 1;
}

static rt_vec3 pv_sv(const double *v) { return rt_vec((rt_real)v[0], (rt_real)v[1], (rt_real)v[2]); }

/* A shape in its own space, m its transform to world space; 0 where POV-Ray's shape is
   empty (it renders nothing). */
static int pv_shape_local(pv_parser *P, const pv_node *n, pv_mat m, rt_shape *s)
{
    const double *g = n->g;
    rt_result r;
    switch (n->kind) {
    case N_SPHERE:
        r = rt_shape_sphere(s, pv_sv(g), (rt_real)fabs(g[3]));   /* POV-Ray squares the radius */
        s->points_on_ray = 1;
        break;
    case N_PLANE: {
        /* a half-space: the quadric n.p - d, n of unit length as POV-Ray's plane */
        rt_real q[10] = {0, 0, 0, 0, 0, 0, 0, 0, 0, 0};
        double l = pv_len3(g);
        int k;
        if (!(l > 0)) return 0;
        for (k = 0; k < 3; k++) q[6 + k] = (rt_real)(g[k] / l);
        q[9] = (rt_real)-g[3];
        r = rt_shape_quadric(s, q);
        break;
    }
    case N_BOX: r = rt_shape_box(s, pv_sv(g), pv_sv(g + 3)); break;
    case N_CYLINDER:
        r = rt_shape_cylinder(s, pv_sv(g), pv_sv(g + 3), (rt_real)fabs(g[6]), g[7] != 0);
        break;
    case N_CONE:
        r = fabs(g[3] - g[7]) < PV_EPS
                ? rt_shape_cylinder(s, pv_sv(g), pv_sv(g + 4), (rt_real)fabs(g[3]), g[8] != 0)
                : rt_shape_cone(s, pv_sv(g), (rt_real)g[3], pv_sv(g + 4), (rt_real)g[7], g[8] != 0);
        break;
    case N_DISC:                       /* both radii are squared by POV-Ray */
        r = rt_shape_disc(s, pv_sv(g), pv_sv(g + 3), (rt_real)fabs(g[6]), (rt_real)fabs(g[7]));
        break;
    case N_TORUS: r = rt_shape_torus(s, (rt_real)g[0], (rt_real)g[1]); break;
    case N_QUADRIC: {
        rt_real q[10];
        int k;
        for (k = 0; k < 10; k++) q[k] = (rt_real)g[k];
        r = rt_shape_quadric(s, q);
        break;
    }
    case N_POLY: r = rt_shape_poly(s, (int)g[0], n->coef); break;
    case N_BLOB:
        r = rt_shape_blob(s, n->blob, n->nblob, (rt_real)g[0]);
        if (r == RT_OK) r = rt_shape_blob_tree(s, n->blobtree);
        break;
    case N_PRISM: r = rt_shape_prism(s, n->prism); break;
    case N_SUPERELLIPSOID: r = rt_shape_superellipsoid(s, g[0], g[1]); break;
    case N_SWEEP: r = rt_shape_sphere_sweep(s, n->sweep, (int)g[0], n->sweep_pts, (int)g[1]); break;
    case N_LATHE: r = rt_shape_lathe(s, n->prism); break;
    case N_SOR: r = rt_shape_sor(s, n->sor); break;
    case N_HFIELD:
        if (g[0] != 0) {
            /* smooth: the vertex normals depend on the transform (rt_hfield's nm), so each
               use of the field has its own */
            rt_hfield *hf = (rt_hfield *)pv_keep(P, sizeof *hf);
            double *nm = (double *)pv_keep(P, 9 * sizeof *nm);
            pv_mat inv;
            int i, j;
            *hf = *n->hfield;
            hf->nrm = (float *)pv_keep(P, (size_t)hf->w * hf->h * 3 * sizeof *hf->nrm);
            if (!pv_invert(inv, m)) pv_fail(P, &n->pos, "the height_field's transform is singular");
            for (i = 0; i < 3; i++)
                for (j = 0; j < 3; j++) nm[3 * i + j] = inv[j][i];
            hf->nm = nm;
            r = rt_shape_hfield(s, hf);
        } else r = rt_shape_hfield(s, n->hfield);
        break;
    case N_JULIA: r = rt_shape_julia(s, n->julia); break;
    default: return 0;
    }
    if (r == RT_OK) return 1;
    if (r != RT_ERROR_DEGENERATE) pv_fail(P, &n->pos, "rt_shapes refused this %s", pv_node_shape_name(n));
    if (n->kind != N_PLANE)
        pv_warn(P, &n->pos, "this %s is empty (a zero or non-finite size, or a hole as large as the disc) and is dropped, as POV-Ray shows nothing of it", pv_node_shape_name(n));
    return 0;
}

int pv_is_shape(const pv_node *n)
{
    switch (n->kind) {
    case N_SPHERE: case N_PLANE: case N_BOX: case N_CYLINDER: case N_CONE: case N_DISC:
    case N_TORUS: case N_QUADRIC: case N_POLY: case N_BLOB: case N_PRISM:
    case N_SUPERELLIPSOID: case N_SWEEP:
    case N_LATHE: case N_SOR: case N_HFIELD: case N_JULIA:
        return 1;
    default:
        return 0;
    }
}

rt_shape *pv_shape_of(pv_parser *P, const pv_node *n, pv_mat m)
{
    rt_shape *pair = (rt_shape *)pv_keep(P, 2 * sizeof(rt_shape));
    rt_real t[12];
    int i, j;
    if (!pv_is_shape(n)) pv_fail(P, &n->pos, "internal: not a shape");
    if (!pv_shape_local(P, n, m, &pair[1])) {
        pair[0].type = RT_SHAPE_NONE;  /* empty: no hits, never inside */
        return &pair[0];
    }
    /* POV-Ray's plane holds the points within 1e-10 past it in its own space (its normal of
       unit length there), which decides the surfaces of CSG that lie on a plane */
    if (n->kind == N_PLANE) pair[1].inside_tol = PV_EPS;
    if (pv_mat_identity(m)) return &pair[1];
    if (n->kind == N_PLANE) {
        /* a half-space stays one under an affine map: n.x - d with x = inv X + u is
           (inv^T n).X + n.u - d, in world space without a transform around it (which
           would take every ray into the plane's space and its hits back) */
        pv_mat inv;
        const double *q = pair[1].q;
        double nw[3], c = q[9], l;
        rt_real w[10] = {0, 0, 0, 0, 0, 0, 0, 0, 0, 0};
        if (pv_invert(inv, m)) {
            for (i = 0; i < 3; i++) {
                nw[i] = inv[0][i] * q[6] + inv[1][i] * q[7] + inv[2][i] * q[8];
                c += q[6 + i] * inv[i][3];
            }
            l = sqrt(nw[0] * nw[0] + nw[1] * nw[1] + nw[2] * nw[2]);
            if (l > 0) {
                for (i = 0; i < 3; i++) w[6 + i] = (rt_real)(nw[i] / l);
                w[9] = (rt_real)(c / l);
                if (rt_shape_quadric(&pair[0], w) == RT_OK) {
                    pair[0].inside_tol = PV_EPS / l;   /* w is the plane's function over l */
                    return &pair[0];
                }
            }
        }
    }
    for (i = 0; i < 3; i++)
        for (j = 0; j < 4; j++) t[4 * i + j] = (rt_real)m[i][j];
    if (rt_shape_transform(&pair[0], &pair[1], t) != RT_OK)
        pv_fail(P, &n->pos, "the %s's transform is singular", pv_node_shape_name(n));
    return &pair[0];
}

/* inverse: inside and outside swapped, and so entering and leaving */
typedef struct pv_inverted { const rt_shape *s; } pv_inverted;

static int pv_inv_intersect(const void *user, const rt_ray *ray, rt_user_hit *hits, int max)
{
    int i, k = rt_shape_intersect(((const pv_inverted *)user)->s, ray, hits, max);
    for (i = 0; i < k; i++) {      /* the normal turned too: interior_texture's side */
        hits[i].entering = !hits[i].entering;
        hits[i].n = rt_vec(-hits[i].n.x, -hits[i].n.y, -hits[i].n.z);
    }
    return k;
}

static int pv_inv_inside(const void *user, rt_vec3 p)
{
    return !rt_shape_inside(((const pv_inverted *)user)->s, p);
}

void pv_shape_emit(pv_parser *P, rt_scene *scene, const pv_node *n, pv_mat m, int mat, unsigned flags)
{
    rt_shape *s;
    rt_user_desc d;
    rt_result r;
    /* A text's glyphs (a prism's pieces) are a union: each piece its own object, so the
       scene's BVH picks out the glyph a ray meets instead of every ray testing all of them.
       Inverted, the union's complement is not the pieces' union: one object then. */
    if (n->kind == N_PRISM && n->prism->npieces > 1 && !n->inverse) {
        const rt_prism *whole = n->prism;
        int i;
        for (i = 0; i < whole->npieces; i++) {
            pv_node *g = (pv_node *)pv_keep(P, sizeof *g);
            rt_prism *pr = (rt_prism *)pv_keep(P, sizeof *pr);
            rt_prism_piece *q = (rt_prism_piece *)pv_keep(P, sizeof *q);
            *g = *n;
            *pr = *whole;
            *q = whole->pieces[i];
            pr->segs = whole->segs + q->first;
            pr->nsegs = q->count;
            q->first = 0;
            pr->pieces = q;
            pr->npieces = 1;
            g->prism = pr;
            pv_shape_emit(P, scene, g, m, mat, flags);
        }
        return;
    }
    s = pv_shape_of(P, n, m);
    if (s->type == RT_SHAPE_NONE) return;
    rt_shape_desc(s, mat, flags, &d);
    if (n->inverse) {
        pv_inverted *iv = (pv_inverted *)pv_keep(P, sizeof *iv);
        iv->s = s;
        d.user = iv;
        d.intersect = pv_inv_intersect;
        d.inside = pv_inv_inside;
    }
    pv_bound_wrap(P, n, m, &d);
    r = rt_scene_add_user(scene, &d, NULL);
    if (r == RT_ERROR_OUT_OF_MEMORY) pv_fail(P, &n->pos, "out of memory");
    if (r == RT_ERROR_DEGENERATE)
        pv_warn(P, &n->pos, "this %s has bounds that are not finite and is dropped", pv_node_shape_name(n));
    else if (r != RT_OK) pv_fail(P, &n->pos, "rt.h refused this %s: %s", pv_node_shape_name(n), rt_result_string(r));
}
