/* extent.c - min_extent() and max_extent(): the corners of an object's bounding box as
   POV-Ray 3.7 computes it.

   A shape's box is a box in its own space (a sphere's cube, a cylinder's box around its
   axis in POV-Ray's frame for it, a glyph's control points) through the whole transform,
   corner by corner; a sphere moved, turned or scaled alike stays a sphere. A union or merge
   takes the box around its parts, an intersection the common part, a difference its first
   part's, and its own transform moves that box as a box; bounded_by replaces the box by the bound's, clipped_by cuts it. Infinite objects
   (plane, poly, quadric) and unions with one give POV-Ray's huge box, +-1e10. The corners
   are stored as POV-Ray stores them, in single precision: the lower corner and the size. */
#include "pv.h"

#include "examples/rt_shapes.h"
#include "examples/rt_csg.h"

#include <math.h>
#include <stdio.h>
#include <string.h>

#define PV_BOUND_HUGE 1e10         /* half of POV-Ray's BOUND_HUGE */

typedef struct pv_box {
    double lo[3], hi[3];
    int infinite;
} pv_box;

static void pv_box_empty(pv_box *b)
{
    int i;
    for (i = 0; i < 3; i++) { b->lo[i] = HUGE_VAL; b->hi[i] = -HUGE_VAL; }
    b->infinite = 0;
}

static void pv_box_huge(pv_box *b)
{
    int i;
    for (i = 0; i < 3; i++) { b->lo[i] = -PV_BOUND_HUGE; b->hi[i] = PV_BOUND_HUGE; }
    b->infinite = 1;
}

static void pv_box_point(pv_box *b, pv_mat m, const double p[3])
{
    int i;
    for (i = 0; i < 3; i++) {
        double v = m[i][0] * p[0] + m[i][1] * p[1] + m[i][2] * p[2] + m[i][3];
        if (v < b->lo[i]) b->lo[i] = v;
        if (v > b->hi[i]) b->hi[i] = v;
    }
}

/* The box around the 8 corners of (lo, hi) through m, added to b. */
static void pv_box_corners(pv_box *b, pv_mat m, const double lo[3], const double hi[3])
{
    int c;
    for (c = 0; c < 8; c++) {
        double p[3];
        p[0] = c & 1 ? hi[0] : lo[0];
        p[1] = c & 2 ? hi[1] : lo[1];
        p[2] = c & 4 ? hi[2] : lo[2];
        pv_box_point(b, m, p);
    }
}

/* POV-Ray's frame for a cylinder, cone or disc of axis a (unit): z turned onto a about
   (-a.y, a.x, 0), then moved to the base; its columns into f. */
static void pv_axis_frame(pv_mat f, const double base[3], const double a[3])
{
    double k[3], c = a[2], s, len;
    int i, j;
    pv_identity(f);
    if (fabs(a[2]) <= 1 - 1e-10) {
        k[0] = -a[1]; k[1] = a[0]; k[2] = 0;
        len = sqrt(k[0] * k[0] + k[1] * k[1]);
        k[0] /= len; k[1] /= len;
        s = sqrt(1 - c * c);
        for (i = 0; i < 3; i++)        /* Rodrigues: v c + (k x v) s + k (k.v)(1 - c) */
            for (j = 0; j < 3; j++) {
                double cross = 0;
                if (i == 0 && j == 1) cross = -k[2]; else if (i == 0 && j == 2) cross = k[1];
                else if (i == 1 && j == 0) cross = k[2]; else if (i == 1 && j == 2) cross = -k[0];
                else if (i == 2 && j == 0) cross = -k[1]; else if (i == 2 && j == 1) cross = k[0];
                f[i][j] = (i == j ? c : 0) + cross * s + k[i] * k[j] * (1 - c);
            }
    } else if (a[2] < 0) {
        f[2][2] = -1;
        f[1][1] = -1;
    }
    for (i = 0; i < 3; i++) f[i][3] = base[i];
}

/* A shape whose box lies around the axis from p to q: its box (lo, hi) in the axis frame. */
static void pv_box_axis(pv_box *b, pv_mat m, const double *p, const double *q, double r, double zlo, int flat)
{
    double a[3], len = 0, lo[3], hi[3];
    pv_mat f, w;
    int i;
    for (i = 0; i < 3; i++) { a[i] = q[i] - p[i]; len += a[i] * a[i]; }
    len = sqrt(len);
    if (!(len > 0)) return;
    for (i = 0; i < 3; i++) a[i] /= len;
    pv_axis_frame(f, p, a);
    pv_compose(w, m, f);
    lo[0] = lo[1] = -r; hi[0] = hi[1] = r;
    lo[2] = flat ? -zlo : 0; hi[2] = flat ? zlo : len;
    pv_box_corners(b, w, lo, hi);
}

/* Whether the linear part of m turns and scales alike (a sphere stays a sphere): its scale. */
static double pv_similar(pv_mat m)
{
    double c[3][3], s;
    int i, j, k;
    for (i = 0; i < 3; i++)
        for (j = 0; j < 3; j++) {
            c[i][j] = 0;
            for (k = 0; k < 3; k++) c[i][j] += m[k][i] * m[k][j];
        }
    s = c[0][0];
    for (i = 0; i < 3; i++)
        for (j = 0; j < 3; j++)
            if (fabs(c[i][j] - (i == j ? s : 0)) > 1e-9 * (s > 1 ? s : 1)) return 0;
    return sqrt(s);
}

static void pv_box_of(pv_parser *P, const pv_node *n, pv_mat parent, pv_box *b);

static void pv_box_join(pv_box *b, const pv_box *k)
{
    int i;
    for (i = 0; i < 3; i++) {
        if (k->lo[i] < b->lo[i]) b->lo[i] = k->lo[i];
        if (k->hi[i] > b->hi[i]) b->hi[i] = k->hi[i];
    }
    b->infinite |= k->infinite;
}

static void pv_box_cut(pv_box *b, const pv_box *k)
{
    int i;
    for (i = 0; i < 3; i++) {
        if (k->lo[i] > b->lo[i]) b->lo[i] = k->lo[i];
        if (k->hi[i] < b->hi[i]) b->hi[i] = k->hi[i];
    }
}

/* An outline's control points (u, v), swept over heights h1..h2 along y of its own space. */
static void pv_box_prism(pv_box *b, pv_mat m, const rt_prism *pr)
{
    double lo[3] = {HUGE_VAL, HUGE_VAL, HUGE_VAL}, hi[3] = {-HUGE_VAL, -HUGE_VAL, -HUGE_VAL};
    int i, j, k;
    for (i = 0; i < pr->npieces; i++) {
        const rt_prism_piece *pc = &pr->pieces[i];
        double hs[2];
        hs[0] = pc->h1; hs[1] = pc->h2;
        for (j = 0; j < 2; j++) {
            double s = pr->conic ? hs[j] : 1;
            if (hs[j] < lo[1]) lo[1] = hs[j];
            if (hs[j] > hi[1]) hi[1] = hs[j];
            for (k = pc->first; k < pc->first + pc->count; k++) {
                const rt_prism_seg *sg = &pr->segs[k];
                int c;
                for (c = 0; c <= sg->degree; c++) {
                    double u = sg->p[c][0] * s, v = sg->p[c][1] * s;
                    if (u < lo[0]) lo[0] = u;
                    if (u > hi[0]) hi[0] = u;
                    if (v < lo[2]) lo[2] = v;
                    if (v > hi[2]) hi[2] = v;
                }
            }
        }
    }
    if (lo[0] <= hi[0]) pv_box_corners(b, m, lo, hi);
}

static void pv_box_of(pv_parser *P, const pv_node *n, pv_mat parent, pv_box *b)
{
    pv_mat m;
    const double *g = n->g;
    double lo[3], hi[3];
    size_t i;
    int k;
    pv_compose(m, parent, (double (*)[4])n->m);
    pv_box_empty(b);
    switch (n->kind) {
    case N_SPHERE: {
        double s = pv_similar(m);
        if (s > 0) {
            double c[3];
            pv_box_point(b, m, g);
            for (k = 0; k < 3; k++) { c[k] = b->lo[k]; b->lo[k] = c[k] - fabs(g[3]) * s; b->hi[k] = c[k] + fabs(g[3]) * s; }
        } else {
            for (k = 0; k < 3; k++) { lo[k] = g[k] - fabs(g[3]); hi[k] = g[k] + fabs(g[3]); }
            pv_box_corners(b, m, lo, hi);
        }
        break;
    }
    case N_BOX:
        for (k = 0; k < 3; k++) { lo[k] = g[k] < g[k + 3] ? g[k] : g[k + 3]; hi[k] = g[k] < g[k + 3] ? g[k + 3] : g[k]; }
        pv_box_corners(b, m, lo, hi);
        break;
    case N_TRIANGLE: case N_SMOOTH:
        for (k = 0; k < 3; k++) pv_box_point(b, m, g + 3 * k);
        for (k = 0; k < 3; k++) { b->lo[k] -= 1e-10; b->hi[k] += 1e-10; }   /* POV-Ray's margin */
        break;
    case N_MESH:
        for (i = 0; n->mesh && i < n->mesh->nv; i++) {
            double p[3];
            p[0] = n->mesh->pos[3 * i]; p[1] = n->mesh->pos[3 * i + 1]; p[2] = n->mesh->pos[3 * i + 2];
            pv_box_point(b, m, p);
        }
        break;
    case N_CYLINDER: pv_box_axis(b, m, g, g + 3, fabs(g[6]), 0, 0); break;
    case N_CONE: pv_box_axis(b, m, g, g + 4, fabs(g[3]) > fabs(g[7]) ? fabs(g[3]) : fabs(g[7]), 0, 0); break;
    case N_DISC: {
        double q[3];
        for (k = 0; k < 3; k++) q[k] = g[k] + g[k + 3];
        pv_box_axis(b, m, g, q, fabs(g[6]), 1e-3, 1);   /* POV-Ray's disc is 2 * 1e-3 thick */
        break;
    }
    case N_TORUS:
        lo[0] = lo[2] = -(g[0] + g[1]); hi[0] = hi[2] = g[0] + g[1];
        lo[1] = -g[1]; hi[1] = g[1];
        pv_box_corners(b, m, lo, hi);
        break;
    case N_SUPERELLIPSOID:
        for (k = 0; k < 3; k++) { lo[k] = -1.0001; hi[k] = 1.0001; }
        pv_box_corners(b, m, lo, hi);
        break;
    case N_PRISM:
        if (n->prism) pv_box_prism(b, m, n->prism);
        break;
    case N_BLOB: {                     /* where the sphere components' fields reach, as one box */
        pv_box in;
        pv_mat id;
        pv_identity(id);
        pv_box_empty(&in);
        for (k = 0; k < n->nblob; k++) {
            const rt_blob_component *c = &n->blob[k];
            double r = fabs((double)c->radius), p[3];
            if (c->type != RT_BLOB_SPHERE)
                pv_unsupported(P, &n->pos, "the bounding box of a blob with cylinder components (min_extent, max_extent)",
                               "is not supported by rt");
            p[0] = c->a.x - r; p[1] = c->a.y - r; p[2] = c->a.z - r;
            pv_box_point(&in, id, p);
            p[0] = c->a.x + r; p[1] = c->a.y + r; p[2] = c->a.z + r;
            pv_box_point(&in, id, p);
        }
        if (in.lo[0] <= in.hi[0]) pv_box_corners(b, m, in.lo, in.hi);
        break;
    }
    case N_PLANE: case N_POLY: case N_QUADRIC: case N_LIGHT:
        pv_box_huge(b);
        break;
    case N_UNION: case N_CSG: {
        /* POV-Ray transforms a CSG's box as a box: its parts' box in its own space, then the
           corners through the transform */
        pv_box in;
        pv_mat id;
        int op = n->kind == N_UNION ? RT_CSG_UNION : n->csg;
        pv_identity(id);
        pv_box_empty(&in);
        if (op == RT_CSG_MERGE || op == RT_CSG_UNION) {
            for (i = 0; i < n->nkids; i++) {
                pv_box k2;
                if (n->kids[i]->kind == N_LIGHT) continue;   /* a light in a union has no box */
                pv_box_of(P, n->kids[i], id, &k2);
                pv_box_join(&in, &k2);
            }
        } else if (op == RT_CSG_DIFFERENCE) {
            if (n->nkids) pv_box_of(P, n->kids[0], id, &in);
        } else {
            int finite = 0;
            pv_box_huge(&in);
            for (i = 0; i < n->nkids; i++) {
                pv_box k2;
                pv_box_of(P, n->kids[i], id, &k2);
                if (!k2.infinite) finite = 1;
                pv_box_cut(&in, &k2);
            }
            in.infinite = !finite;
        }
        if (in.infinite) pv_box_huge(b);
        else if (in.lo[0] <= in.hi[0]) pv_box_corners(b, m, in.lo, in.hi);
        break;
    }
    default: {
        char what[96];
        snprintf(what, sizeof what, "the bounding box of a %s (min_extent, max_extent)", pv_node_shape_name(n));
        pv_unsupported(P, &n->pos, what, "is not supported by rt");
    }
    }
    if (n->bound) pv_box_of(P, n->bound, m, b);
    if (n->clip) {
        pv_box c;
        pv_box_of(P, n->clip, m, &c);
        pv_box_cut(b, &c);
        b->infinite &= c.infinite;
    }
}

/* min_extent ( OBJECT ) or max_extent ( OBJECT ); P->tok is the keyword */
void pv_extent_call(pv_parser *P, pv_val *r)
{
    int want_max = P->tok.kw == K_max_extent;
    pv_node *obj;
    pv_box b;
    pv_mat id;
    int k;
    pv_expect(P, '(');
    pv_next(P);
    if (P->tok.type == TK_IDENT) {
        pv_pos at = P->tok.pos;
        pv_sym *e = pv_tok_sym(P, &P->tok);
        if (e && e->type == S_DEFERRED) pv_unusable(P, &at, e);
        if (!e || e->type != S_OBJECT) pv_expected(P, "an object");
        obj = (pv_node *)e->ptr;
    } else {
        obj = pv_object(P);
        if (!obj) pv_expected(P, "an object");
    }
    pv_expect(P, ')');
    pv_identity(id);
    pv_box_of(P, obj, id, &b);
    if (b.infinite) pv_box_huge(&b);
    r->n = 3;
    for (k = 0; k < 3; k++) {
        float lo, size;
        if (!(b.lo[k] <= b.hi[k])) b.lo[k] = b.hi[k] = 0;   /* nothing: an empty box at 0 */
        lo = (float)b.lo[k];
        size = (float)(b.hi[k] - b.lo[k]);
        r->v[k] = want_max ? (double)(float)(lo + size) : (double)lo;
    }
}
