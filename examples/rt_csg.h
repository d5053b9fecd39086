/* rt_csg.h - constructive solid geometry (POV-Ray's union, merge, intersection, difference,
   inverse and clipped_by) over examples/rt_shapes.h's solids and closed triangle meshes, as
   one user primitive of rt.h (rt_scene_add_user). MIT licence, as rt.h.

USAGE
   In exactly one C or C++ file, after rt.h and rt_shapes.h (with its implementation):
       #define RT_CSG_IMPLEMENTATION
       #include "rt_csg.h"
   A CSG is a tree of rt_csg nodes the caller owns and fills (zero them first, then set the
   fields), as the shapes it points to; all of it must outlive the scene and is read-only
   once added:

       rt_shape a, b;
       rt_csg la = {0}, lb = {0}, d = {0};
       const rt_csg *kids[2] = { &la, &lb };
       rt_shape_box(&a, rt_vec(-1, -1, -1), rt_vec(1, 1, 1));
       rt_shape_sphere(&b, rt_vec(0, 1, 0), 0.8);
       la.op = RT_CSG_SHAPE; la.shape = &a; la.material = red;
       lb.op = RT_CSG_SHAPE; lb.shape = &b; lb.material = green; // the cut shows green
       d.op = RT_CSG_DIFFERENCE; d.kids = kids; d.nkids = 2;
       rt_csg_prepare(&d);                  // numbers the leaves; after any change
       rt_scene_add_csg(scene, &d, 0, NULL);

   Why a companion header: CSG needs nothing of rt.h's insides (it is built on the user
   geometry seam: all hits along a ray with entering/leaving, an inside test, and parts with
   their own materials and flags) and nothing of POV-Ray's scene language; a C user wants a
   drilled box without a scene file.

SEMANTICS (POV-Ray 3.7's)
   Every node is a solid with an inside, and shows the surfaces of its leaves that survive:
   union         all the children's surfaces (inner ones too); inside any child. Under an
                 inversion (its own inverse, an ancestor's, or a subtracted child of a
                 difference on the way up) POV-Ray turns a union into the intersection of
                 its inverted children, so there a child's surface inside another child is
                 gone, as in a merge (and stays gone under a second inversion).
   merge         a child's surface where it is inside no other child, or shares it with
                 that child (see below); inside any child.
   intersection  a child's surface where it is inside every other child; inside all.
   difference    kids[0] minus the others: kids[0]'s surface where inside none of the
                 others, another's (its normal turned) where inside kids[0] and none of the
                 rest; inside kids[0] and no other.
   inverse       (a flag of any node) the complement: inside swapped, normals turned.
   clip          (clipped_by) a solid whose inside keeps the node's surfaces; its own
                 surfaces never show; the node's inside is also confined to it (as POV-Ray's
                 inside test, which checks the clipping objects first).
   A user leaf (RT_CSG_USER) is any rt_user_desc geometry that reports its hits as a shape
   does; without an inside function it is never inside.
   A mesh leaf is solid if it has an inside vector (POV-Ray's inside_vector): a point is
   inside when the ray from it along that vector crosses the mesh an odd number of times;
   without one it is never inside (a mesh is only a surface).
   Which surface survives is decided by the other children's inside tests at the hit point,
   which the shapes compute on the surface itself (a box face's coordinate is exact). So the
   rule on coincident surfaces is the shapes' boundary rule, as in POV-Ray: a box or a
   cylinder holds its boundary (a point on it is inside), a sphere, a torus, a quadric and
   a plane do not. difference { box { -1, 1 } box { <-1,-1,-1>, <0,1,1> } } therefore shows,
   as POV-Ray does, the second box's faces where they lie on the first box's. A merge keeps
   a surface two children share facing the same way (a sphere merged with a copy of
   itself): a hit inside the other child, but not once moved out along its normal by its
   error bound, where the other child has a hit within both bounds facing the same way.
   POV-Ray, whose inside tests at the point each say "in" by rounding, drops both there
   and shows holes; faces back to back (boxes side by side) still go.
   A hit keeps its leaf's point and error bound, and reports prim = its leaf's part number
   (rt_csg_prepare), whose material and flags (RT_OBJECT_NO_SHADOW) rt.h uses; a leaf's
   material < 0 means the primitive's.

FUNCTIONS
   rt_result rt_csg_prepare(rt_csg *root);
       Numbers the leaves (parts), computes the bounds; RT_ERROR_INVALID_ARGUMENT for a node
       without children, a leaf without its shape or an unknown op, RT_ERROR_DEGENERATE for
       a shape whose constructor failed.
   int rt_csg_intersect(const rt_csg *root, const rt_ray *ray, rt_user_hit *hits, int max);
       rt_user_intersect_fn's contract: the surviving hits in (tmin, tmax], nearest first.
   int rt_csg_inside(const rt_csg *root, rt_vec3 p);
   const rt_csg *rt_csg_part(const rt_csg *root, uint32_t part);    the leaf, or NULL
   void rt_csg_desc(const rt_csg *root, int material, unsigned flags, rt_user_desc *d);
   rt_result rt_scene_add_csg(rt_scene *sc, const rt_csg *root, int material, unsigned flags,
                              int *object);
   rt_result rt_csg_mesh_init(rt_csg_mesh *m);   its bounds (after pos, idx, nt are set)

COST
   A ray is tested against every leaf of the tree whose box it meets (after the tree's own
   bound, in rt's BVH); a mesh leaf against all its triangles; an inside test of a bounded
   leaf outside its box is answered by the box. Meant for CSG of a few shapes, as in scenes.
*/
#ifndef RT_INCLUDE_RT_CSG_H
#define RT_INCLUDE_RT_CSG_H

#ifdef __cplusplus
extern "C" {
#endif

typedef enum rt_csg_op {
    RT_CSG_SHAPE = 0, RT_CSG_MESH, RT_CSG_UNION, RT_CSG_MERGE, RT_CSG_INTERSECTION,
    RT_CSG_DIFFERENCE,
    RT_CSG_USER                    /* a leaf of any user geometry with an inside (user below) */
} rt_csg_op;

typedef struct rt_csg_mesh {
    const rt_real *pos;            /* 3 per vertex, world space */
    const uint32_t *idx;           /* 3 per triangle; its winding gives the outward normal */
    size_t nt;
    int solid;                     /* 1: inside_vector below makes it a solid */
    rt_vec3 inside_vector;
    rt_vec3 lo, hi;                /* set by rt_csg_mesh_init */
} rt_csg_mesh;

typedef struct rt_csg {
    rt_csg_op op;
    const rt_shape *shape;         /* RT_CSG_SHAPE */
    const rt_csg_mesh *mesh;       /* RT_CSG_MESH */
    const rt_user_desc *user;      /* RT_CSG_USER: its bounds, intersect (all hits along a
                                      ray, nearest first, with entering) and inside, in the
                                      CSG's space; its material, flags and parts unused */
    const struct rt_csg *const *kids;
    int nkids;
    int inverse;
    const struct rt_csg *clip;     /* clipped_by (NULL: none); its parts never show */
    int material;                  /* leaves: the part's material (< 0: the primitive's) */
    unsigned flags;                /* leaves: the part's flags (RT_OBJECT_NO_SHADOW) */
    /* set by rt_csg_prepare */
    uint32_t first_part, parts;    /* the parts of this subtree */
    int bounded;
    rt_vec3 lo, hi;
    int boxed;                     /* a shape leaf whose inside is within lo, hi */
    int inverted;                  /* under an inversion: its own inverse, an ancestor's, or a
                                      difference's subtracted child on the way to the root */
    int polytope;                  /* an intersection bounded only by its half-spaces' corners */
} rt_csg;

RTDEF rt_result rt_csg_mesh_init(rt_csg_mesh *m);
RTDEF rt_result rt_csg_prepare(rt_csg *root);
RTDEF int rt_csg_intersect(const rt_csg *root, const rt_ray *ray, rt_user_hit *hits, int max);
RTDEF int rt_csg_inside(const rt_csg *root, rt_vec3 p);
RTDEF const rt_csg *rt_csg_part(const rt_csg *root, uint32_t part);
RTDEF void rt_csg_desc(const rt_csg *root, int material, unsigned flags, rt_user_desc *d);
RTDEF rt_result rt_scene_add_csg(rt_scene *sc, const rt_csg *root, int material, unsigned flags,
                                 int *object);

#ifdef __cplusplus
}
#endif
#endif /* RT_INCLUDE_RT_CSG_H */

#ifdef RT_CSG_IMPLEMENTATION
#ifndef RT_CSG_IMPLEMENTATION_DONE
#define RT_CSG_IMPLEMENTATION_DONE

#include <float.h>
#include <math.h>
#include <string.h>

#define RT__CSG_BUF 16             /* a child's hits asked for at once */

static void rt__csg_grow(rt_vec3 *lo, rt_vec3 *hi, rt_vec3 p)
{
    if (p.x < lo->x) lo->x = p.x;
    if (p.y < lo->y) lo->y = p.y;
    if (p.z < lo->z) lo->z = p.z;
    if (p.x > hi->x) hi->x = p.x;
    if (p.y > hi->y) hi->y = p.y;
    if (p.z > hi->z) hi->z = p.z;
}

RTDEF rt_result rt_csg_mesh_init(rt_csg_mesh *m)
{
    size_t i;
    double e, big = 0;
    if (!m || !m->pos || !m->idx || !m->nt) return RT_ERROR_INVALID_ARGUMENT;
    m->lo = rt_vec((rt_real)DBL_MAX, (rt_real)DBL_MAX, (rt_real)DBL_MAX);
    m->hi = rt_vec(-(rt_real)DBL_MAX, -(rt_real)DBL_MAX, -(rt_real)DBL_MAX);
    for (i = 0; i < 3 * m->nt; i++) {
        const rt_real *v = m->pos + 3 * (size_t)m->idx[i];
        if (!(v[0] - v[0] == 0) || !(v[1] - v[1] == 0) || !(v[2] - v[2] == 0)) return RT_ERROR_DEGENERATE;
        rt__csg_grow(&m->lo, &m->hi, rt_vec(v[0], v[1], v[2]));
    }
    big = fabs((double)m->lo.x);
    if (fabs((double)m->lo.y) > big) big = fabs((double)m->lo.y);
    if (fabs((double)m->lo.z) > big) big = fabs((double)m->lo.z);
    if (fabs((double)m->hi.x) > big) big = fabs((double)m->hi.x);
    if (fabs((double)m->hi.y) > big) big = fabs((double)m->hi.y);
    if (fabs((double)m->hi.z) > big) big = fabs((double)m->hi.z);
    e = 1e-6 * big + 1e-30;
    m->lo = rt_vec((rt_real)(m->lo.x - e), (rt_real)(m->lo.y - e), (rt_real)(m->lo.z - e));
    m->hi = rt_vec((rt_real)(m->hi.x + e), (rt_real)(m->hi.y + e), (rt_real)(m->hi.z + e));
    return RT_OK;
}

static int rt__csg_solid_boxed(const rt_csg *n);

#define RT__CSG_POLY_MAX 64        /* the half-spaces whose corners bound an intersection */

/* The box of an intersection's half-space children (planes: linear quadrics, a x + b y + c z
   + d <= tol inside), where they close a solid (a polytope): an intersection of planes is
   otherwise unbounded, and every ray of the scene would be tested against it. The solid is
   bounded unless some direction u has every normal's dot with u <= 0 (the recession cone),
   whose extreme rays lie along the cross products of two normals; its box is then that of its
   corners, the points where three planes meet that lie in all the others. The tests lean
   toward a larger box, which only costs time. 0 where the children do not close a solid. */
static int rt__csg_polytope(const rt_csg *n, rt_vec3 *blo, rt_vec3 *bhi)
{
    double q[RT__CSG_POLY_MAX][5], lo[3] = {DBL_MAX, DBL_MAX, DBL_MAX}, hi[3] = {-DBL_MAX, -DBL_MAX, -DBL_MAX}, big = 0;
    int m = 0, i, j, k, l, found = 0;
    for (i = 0; i < n->nkids && m < RT__CSG_POLY_MAX; i++) {
        const rt_csg *c = n->kids[i];
        const rt_shape *sh = c->shape;
        if (c->op != RT_CSG_SHAPE || c->inverse || c->clip || sh->type != RT_SHAPE_QUADRIC || !sh->linear) continue;
        q[m][0] = sh->q[6]; q[m][1] = sh->q[7]; q[m][2] = sh->q[8]; q[m][3] = sh->q[9];
        q[m][4] = sh->inside_tol > 0 ? sh->inside_tol : 0;
        if (!(fabs(q[m][0]) + fabs(q[m][1]) + fabs(q[m][2]) > 0)) continue;
        for (k = 0; k < 5; k++) if (!(q[m][k] - q[m][k] == 0)) break;
        if (k == 5) m++;
    }
    if (m < 4) return 0;
    for (i = 0; i < m; i++)
        for (j = i + 1; j < m; j++) {
            double u[3], ul;
            int sg;
            u[0] = q[i][1] * q[j][2] - q[i][2] * q[j][1];
            u[1] = q[i][2] * q[j][0] - q[i][0] * q[j][2];
            u[2] = q[i][0] * q[j][1] - q[i][1] * q[j][0];
            ul = fabs(u[0]) + fabs(u[1]) + fabs(u[2]);
            if (!(ul > 0)) continue;
            for (sg = -1; sg <= 1; sg += 2) {
                for (k = 0; k < m; k++) {
                    double dt = sg * (q[k][0] * u[0] + q[k][1] * u[1] + q[k][2] * u[2]);
                    if (dt > 1e-9 * ul * (fabs(q[k][0]) + fabs(q[k][1]) + fabs(q[k][2]))) break;
                }
                if (k == m) return 0;      /* the solid runs off along sg u */
            }
        }
    for (i = 0; i < m; i++)
        for (j = i + 1; j < m; j++)
            for (k = j + 1; k < m; k++) {
                const double *a = q[i], *b = q[j], *c = q[k];
                double bc[3], ca[3], ab[3], det, p[3], sz;
                bc[0] = b[1] * c[2] - b[2] * c[1]; bc[1] = b[2] * c[0] - b[0] * c[2]; bc[2] = b[0] * c[1] - b[1] * c[0];
                ca[0] = c[1] * a[2] - c[2] * a[1]; ca[1] = c[2] * a[0] - c[0] * a[2]; ca[2] = c[0] * a[1] - c[1] * a[0];
                ab[0] = a[1] * b[2] - a[2] * b[1]; ab[1] = a[2] * b[0] - a[0] * b[2]; ab[2] = a[0] * b[1] - a[1] * b[0];
                det = a[0] * bc[0] + a[1] * bc[1] + a[2] * bc[2];
                sz = (fabs(a[0]) + fabs(a[1]) + fabs(a[2])) * (fabs(b[0]) + fabs(b[1]) + fabs(b[2])) *
                     (fabs(c[0]) + fabs(c[1]) + fabs(c[2]));
                if (!(fabs(det) > 1e-12 * sz)) continue;
                /* the corner, on the planes moved out by their tolerances */
                for (l = 0; l < 3; l++)
                    p[l] = ((a[4] - a[3]) * bc[l] + (b[4] - b[3]) * ca[l] + (c[4] - c[3]) * ab[l]) / det;
                for (l = 0; l < m; l++) {
                    double f = q[l][0] * p[0] + q[l][1] * p[1] + q[l][2] * p[2] + q[l][3];
                    double e = fabs(q[l][0] * p[0]) + fabs(q[l][1] * p[1]) + fabs(q[l][2] * p[2]) + fabs(q[l][3]);
                    if (!(f <= q[l][4] + 1e-9 * e)) break;
                }
                if (l < m) continue;
                for (l = 0; l < 3; l++) {
                    if (!(p[l] - p[l] == 0)) break;
                    if (p[l] < lo[l]) lo[l] = p[l];
                    if (p[l] > hi[l]) hi[l] = p[l];
                }
                found |= l == 3;
            }
    if (!found) return 0;
    for (l = 0; l < 3; l++) {
        if (fabs(lo[l]) > big) big = fabs(lo[l]);
        if (fabs(hi[l]) > big) big = fabs(hi[l]);
        if (hi[l] - lo[l] > big) big = hi[l] - lo[l];
    }
    /* far wider than the rounding of the corners, of the hits on the planes and of rt_real */
    big = 1e-5 * big + 1e-9;
    *blo = rt_vec((rt_real)(lo[0] - big), (rt_real)(lo[1] - big), (rt_real)(lo[2] - big));
    *bhi = rt_vec((rt_real)(hi[0] + big), (rt_real)(hi[1] + big), (rt_real)(hi[2] + big));
    return 1;
}

static rt_result rt__csg_number(rt_csg *n, uint32_t *next, int inverted, int depth)
{
    int i;
    rt_result r;
    if (depth > 1000) return RT_ERROR_INVALID_ARGUMENT;
    n->first_part = *next;
    n->inverted = inverted || n->inverse;
    if (n->op == RT_CSG_SHAPE || n->op == RT_CSG_MESH || n->op == RT_CSG_USER) {
        rt_user_desc d;
        if (n->op == RT_CSG_SHAPE) {
            if (!n->shape) return RT_ERROR_INVALID_ARGUMENT;
            if (n->shape->type == RT_SHAPE_NONE) return RT_ERROR_DEGENERATE;
            rt_shape_desc(n->shape, 0, 0, &d);
            n->bounded = !d.unbounded; n->lo = d.lo; n->hi = d.hi;
        } else if (n->op == RT_CSG_USER) {
            if (!n->user || !n->user->intersect) return RT_ERROR_INVALID_ARGUMENT;
            n->bounded = !n->user->unbounded; n->lo = n->user->lo; n->hi = n->user->hi;
        } else {
            if (!n->mesh) return RT_ERROR_INVALID_ARGUMENT;
            n->bounded = 1; n->lo = n->mesh->lo; n->hi = n->mesh->hi;
        }
        n->parts = 1;
        n->boxed = rt__csg_solid_boxed(n);
        (*next)++;
    } else {
        if (n->op < RT_CSG_UNION || n->op > RT_CSG_DIFFERENCE || !n->kids || n->nkids < 1)
            return RT_ERROR_INVALID_ARGUMENT;
        n->bounded = n->polytope = 0;
        for (i = 0; i < n->nkids; i++) {
            rt_csg *k = (rt_csg *)n->kids[i];
            if (!k) return RT_ERROR_INVALID_ARGUMENT;
            if ((r = rt__csg_number(k, next, n->inverted || (n->op == RT_CSG_DIFFERENCE && i > 0), depth + 1)) != RT_OK)
                return r;
            if (k->inverse) k->bounded = 0;
        }
        /* the bounds: where every surviving surface lies */
        if (n->op == RT_CSG_UNION || n->op == RT_CSG_MERGE) {
            n->bounded = 1;
            for (i = 0; i < n->nkids; i++) {
                const rt_csg *k = n->kids[i];
                if (!k->bounded) { n->bounded = 0; break; }
                if (i == 0) { n->lo = k->lo; n->hi = k->hi; }
                else { rt__csg_grow(&n->lo, &n->hi, k->lo); rt__csg_grow(&n->lo, &n->hi, k->hi); }
            }
        } else {
            /* intersection: within every bounded child; difference: within kids[0] */
            int last = n->op == RT_CSG_DIFFERENCE ? 1 : n->nkids;
            for (i = 0; i < last; i++) {
                const rt_csg *k = n->kids[i];
                if (!k->bounded) continue;
                if (!n->bounded) { n->bounded = 1; n->lo = k->lo; n->hi = k->hi; continue; }
                if (k->lo.x > n->lo.x) n->lo.x = k->lo.x;
                if (k->lo.y > n->lo.y) n->lo.y = k->lo.y;
                if (k->lo.z > n->lo.z) n->lo.z = k->lo.z;
                if (k->hi.x < n->hi.x) n->hi.x = k->hi.x;
                if (k->hi.y < n->hi.y) n->hi.y = k->hi.y;
                if (k->hi.z < n->hi.z) n->hi.z = k->hi.z;
            }
            if (n->op == RT_CSG_INTERSECTION) {
                rt_vec3 plo, phi;
                if (rt__csg_polytope(n, &plo, &phi)) {
                    if (!n->bounded) { n->bounded = n->polytope = 1; n->lo = plo; n->hi = phi; }
                    else {
                        if (plo.x > n->lo.x) n->lo.x = plo.x;
                        if (plo.y > n->lo.y) n->lo.y = plo.y;
                        if (plo.z > n->lo.z) n->lo.z = plo.z;
                        if (phi.x < n->hi.x) n->hi.x = phi.x;
                        if (phi.y < n->hi.y) n->hi.y = phi.y;
                        if (phi.z < n->hi.z) n->hi.z = phi.z;
                    }
                }
            }
        }
        n->parts = *next - n->first_part;
    }
    if (n->clip) {
        uint32_t none = 0;     /* the clip's parts never show: numbered on their own */
        rt_csg *c = (rt_csg *)n->clip;
        if ((r = rt__csg_number(c, &none, 0, depth + 1)) != RT_OK) return r;
        if (c->inverse) c->bounded = 0;
        if (c->bounded) {
            if (!n->bounded) { n->bounded = 1; n->lo = c->lo; n->hi = c->hi; }
            else {
                if (c->lo.x > n->lo.x) n->lo.x = c->lo.x;
                if (c->lo.y > n->lo.y) n->lo.y = c->lo.y;
                if (c->lo.z > n->lo.z) n->lo.z = c->lo.z;
                if (c->hi.x < n->hi.x) n->hi.x = c->hi.x;
                if (c->hi.y < n->hi.y) n->hi.y = c->hi.y;
                if (c->hi.z < n->hi.z) n->hi.z = c->hi.z;
            }
        }
    }
    /* an empty box (disjoint children) is kept as a point: nothing survives there */
    if (n->bounded) {
        if (n->hi.x < n->lo.x) n->hi.x = n->lo.x;
        if (n->hi.y < n->lo.y) n->hi.y = n->lo.y;
        if (n->hi.z < n->lo.z) n->hi.z = n->lo.z;
    }
    return RT_OK;
}

RTDEF rt_result rt_csg_prepare(rt_csg *root)
{
    uint32_t next = 0;
    if (!root) return RT_ERROR_INVALID_ARGUMENT;
    return rt__csg_number(root, &next, 0, 0);
}

/* ---- meshes: every triangle tested (Moller-Trumbore in double) ---- */
typedef struct rt__csg_tri { double t, n[3]; } rt__csg_tri;

static int rt__csg_tri_hit(const rt_csg_mesh *m, size_t i, const double o[3], const double d[3], double *t,
                           double n[3])
{
    const rt_real *a = m->pos + 3 * (size_t)m->idx[3 * i], *b = m->pos + 3 * (size_t)m->idx[3 * i + 1],
                  *c = m->pos + 3 * (size_t)m->idx[3 * i + 2];
    double e1[3], e2[3], p[3], q[3], s[3], det, u, v;
    int k;
    for (k = 0; k < 3; k++) { e1[k] = (double)b[k] - a[k]; e2[k] = (double)c[k] - a[k]; s[k] = o[k] - a[k]; }
    p[0] = d[1] * e2[2] - d[2] * e2[1]; p[1] = d[2] * e2[0] - d[0] * e2[2]; p[2] = d[0] * e2[1] - d[1] * e2[0];
    det = e1[0] * p[0] + e1[1] * p[1] + e1[2] * p[2];
    if (det == 0) return 0;
    u = (s[0] * p[0] + s[1] * p[1] + s[2] * p[2]) / det;
    if (!(u >= 0 && u <= 1)) return 0;
    q[0] = s[1] * e1[2] - s[2] * e1[1]; q[1] = s[2] * e1[0] - s[0] * e1[2]; q[2] = s[0] * e1[1] - s[1] * e1[0];
    v = (d[0] * q[0] + d[1] * q[1] + d[2] * q[2]) / det;
    if (!(v >= 0 && u + v <= 1)) return 0;
    *t = (e2[0] * q[0] + e2[1] * q[1] + e2[2] * q[2]) / det;
    n[0] = e1[1] * e2[2] - e1[2] * e2[1]; n[1] = e1[2] * e2[0] - e1[0] * e2[2]; n[2] = e1[0] * e2[1] - e1[1] * e2[0];
    return 1;
}

static int rt__csg_mesh_inside(const rt_csg_mesh *m, rt_vec3 p)
{
    double o[3], d[3], t, n[3];
    size_t i;
    int odd = 0;
    if (!m->solid) return 0;
    o[0] = p.x; o[1] = p.y; o[2] = p.z;
    d[0] = m->inside_vector.x; d[1] = m->inside_vector.y; d[2] = m->inside_vector.z;
    for (i = 0; i < m->nt; i++)
        if (rt__csg_tri_hit(m, i, o, d, &t, n) && t > 0) odd ^= 1;
    return odd;
}

/* Inserts h into the sorted list l (n of at most max); returns the new count. */
static int rt__csg_insert(rt_user_hit *l, int n, int max, const rt_user_hit *h)
{
    int j;
    if (n == max) {
        if (!(h->t < l[n - 1].t)) return n;
        n--;
    }
    for (j = n; j > 0 && l[j - 1].t > h->t; j--) l[j] = l[j - 1];
    l[j] = *h;
    return n + 1;
}

static int rt__csg_mesh_hits(const rt_csg_mesh *m, const rt_ray *ray, rt_user_hit *out, int max, uint32_t part)
{
    double o[3], d[3], t, n[3], dn;
    size_t i;
    int k = 0;
    o[0] = ray->org.x; o[1] = ray->org.y; o[2] = ray->org.z;
    d[0] = ray->dir.x; d[1] = ray->dir.y; d[2] = ray->dir.z;
    for (i = 0; i < m->nt; i++) {
        rt_user_hit h;
        double nl;
        if (!rt__csg_tri_hit(m, i, o, d, &t, n)) continue;
        if (!(t > (double)ray->tmin) || !(t <= (double)ray->tmax)) continue;
        nl = sqrt(n[0] * n[0] + n[1] * n[1] + n[2] * n[2]);
        if (!(nl > 0)) continue;
        dn = n[0] * d[0] + n[1] * d[1] + n[2] * d[2];
        h.t = (rt_real)t;
        h.p = rt_vec((rt_real)(o[0] + t * d[0]), (rt_real)(o[1] + t * d[1]), (rt_real)(o[2] + t * d[2]));
        h.n = rt_vec((rt_real)(n[0] / nl), (rt_real)(n[1] / nl), (rt_real)(n[2] / nl));
        h.perr = 0;
        h.perr = rt_user_default_perr(ray, &h);
        h.entering = dn < 0;
        h.prim = part;
        k = rt__csg_insert(out, k, max, &h);
    }
    return k;
}

static int rt__csg_in(const rt_csg *n, rt_vec3 p, int depth);

/* Whether p is outside n's box, which holds n's surfaces (widened past their rounding). */
static int rt__csg_off_box(const rt_csg *n, rt_vec3 p)
{
    return p.x < n->lo.x || p.x > n->hi.x || p.y < n->lo.y || p.y > n->hi.y || p.z < n->lo.z || p.z > n->hi.z;
}

/* The ray's reciprocal direction for the box tests of a node's children, computed once per
   node and ray: 0 for an axis whose 1/d is not finite (d is 0 or tiny), which is tested by
   division instead. */
static void rt__csg_inv(const rt_ray *r, double inv[3])
{
    const double d[3] = {(double)r->dir.x, (double)r->dir.y, (double)r->dir.z};
    int k;
    for (k = 0; k < 3; k++) {
        inv[k] = d[k] != 0 ? 1 / d[k] : 0;
        if (!(inv[k] - inv[k] == 0)) inv[k] = 0;
    }
}

/* Whether the stretch (tmin, tmax] of the ray misses n's box, so that n has no hit there.
   The distances to the slabs are products with 1/d, each within a few ulps of the quotient;
   every one is widened by far more than that, so a box the ray meets is never missed. */
static int rt__csg_ray_off_box(const rt_csg *n, const rt_ray *r, const double inv[3])
{
    double t0 = (double)r->tmin, t1 = (double)r->tmax;
    const rt_real o[3] = {r->org.x, r->org.y, r->org.z}, d[3] = {r->dir.x, r->dir.y, r->dir.z};
    const rt_real lo[3] = {n->lo.x, n->lo.y, n->lo.z}, hi[3] = {n->hi.x, n->hi.y, n->hi.z};
    const double w = 16 * DBL_EPSILON;
    int k;
    for (k = 0; k < 3; k++) {
        double a, b;
        if (d[k] == 0) {
            if (o[k] < lo[k] || o[k] > hi[k]) return 1;
            continue;
        }
        if (inv[k] != 0) {
            a = ((double)lo[k] - o[k]) * inv[k];
            b = ((double)hi[k] - o[k]) * inv[k];
            if (a > b) { double t = a; a = b; b = t; }
            a -= fabs(a) * w;
            b += fabs(b) * w;
        } else {
            a = ((double)lo[k] - o[k]) / d[k];
            b = ((double)hi[k] - o[k]) / d[k];
            if (a > b) { double t = a; a = b; b = t; }
        }
        if (a > t0) t0 = a;
        if (b < t1) t1 = b;
        if (t0 > t1) return 1;
    }
    return 0;
}

/* The stretch of the ray inside n's box, widened past the rounding of the slab distances
   (each a difference and a product, with an absolute error of the order of eps times the
   coordinates' size over |d|): 0 if it misses. A bounded node's surviving hits all lie in
   its box, so its children need no hits outside that stretch (a poly's root search then
   covers the box, not the whole ray). */
static int rt__csg_clip(const rt_csg *n, rt_ray *r, const double inv[3])
{
    double t0 = (double)r->tmin, t1 = (double)r->tmax;
    const rt_real o[3] = {r->org.x, r->org.y, r->org.z}, d[3] = {r->dir.x, r->dir.y, r->dir.z};
    const rt_real lo[3] = {n->lo.x, n->lo.y, n->lo.z}, hi[3] = {n->hi.x, n->hi.y, n->hi.z};
    /* in float the bounds are stored as floats: the margin covers that rounding too */
    const double w = 64 * (sizeof(rt_real) < sizeof(double) ? (double)FLT_EPSILON : DBL_EPSILON);
    int k;
    for (k = 0; k < 3; k++) {
        double a, b, m;
        if (d[k] == 0 || inv[k] == 0) {
            if (d[k] == 0 && (o[k] < lo[k] || o[k] > hi[k])) return 0;
            continue;              /* a tiny component: this axis does not narrow the stretch */
        }
        a = ((double)lo[k] - o[k]) * inv[k];
        b = ((double)hi[k] - o[k]) * inv[k];
        if (a > b) { double t = a; a = b; b = t; }
        m = w * (fabs((double)lo[k]) + fabs((double)hi[k]) + fabs((double)o[k])) * fabs(inv[k]);
        a -= fabs(a) * w + m;
        b += fabs(b) * w + m;
        if (a > t0) t0 = a;
        if (b < t1) t1 = b;
        if (t0 > t1) return 0;
    }
    r->tmin = (rt_real)t0;
    r->tmax = (rt_real)t1;
    return 1;
}

/* ---- a clip's stretch of the ray ----
   A clipped node's hits survive only inside its clip, so its sources need no hits on the
   ray where nothing can be inside the clip (a poly's root search then covers that stretch,
   not the whole ray). A quadric leaf of the clip (inside where its f < 0; not inverted, not
   clipped itself) is taken as the set where f < eta, eta a thousandth of the size of f's
   terms at the ray's origin and at the point of the ray where f is least: a margin far
   above the rounding of the hit points (in float too) and of the inside test, so that every
   point the clip holds lies in that set's stretch. Along the ray f is a t^2 + 2 b t + c:
   with a > 0 the stretch is between the roots of f = eta, or empty; linear, one side of
   its root. An intersection's stretch is its leaves' common one; what survives is still
   decided by the clip's own inside test. Returns 0 where the stretch is empty. */
static double rt__csg_qabs(const double *q, const double p[3])
{
    return fabs(q[0]) * p[0] * p[0] + fabs(q[1]) * p[1] * p[1] + fabs(q[2]) * p[2] * p[2] + fabs(q[3] * p[0] * p[1]) +
           fabs(q[4] * p[0] * p[2]) + fabs(q[5] * p[1] * p[2]) + fabs(q[6] * p[0]) + fabs(q[7] * p[1]) +
           fabs(q[8] * p[2]) + fabs(q[9]);
}

static int rt__csg_quadric_span(const rt_shape *sh, const double o[3], const double d[3], double *t0, double *t1)
{
    const double *q = sh->q;
    double a, b, c, tm, p[3], eta, disc, r0, r1, w;
    int k;
    a = q[0] * d[0] * d[0] + q[1] * d[1] * d[1] + q[2] * d[2] * d[2] + q[3] * d[0] * d[1] + q[4] * d[0] * d[2] +
        q[5] * d[1] * d[2];
    b = q[0] * o[0] * d[0] + q[1] * o[1] * d[1] + q[2] * o[2] * d[2] +
        0.5 * (q[3] * (o[0] * d[1] + o[1] * d[0]) + q[4] * (o[0] * d[2] + o[2] * d[0]) + q[5] * (o[1] * d[2] + o[2] * d[1]) +
               q[6] * d[0] + q[7] * d[1] + q[8] * d[2]);
    c = q[0] * o[0] * o[0] + q[1] * o[1] * o[1] + q[2] * o[2] * o[2] + q[3] * o[0] * o[1] + q[4] * o[0] * o[2] +
        q[5] * o[1] * o[2] + q[6] * o[0] + q[7] * o[1] + q[8] * o[2] + q[9];
    if (a > 0) tm = -b / a;
    else if (a == 0 && b != 0) tm = -c / (2 * b);
    else return 1;                 /* inside on both sides of the ray, or everywhere: no narrowing */
    if (!(tm - tm == 0)) return 1;
    for (k = 0; k < 3; k++) p[k] = o[k] + tm * d[k];
    eta = 1e-3 * (rt__csg_qabs(q, o) + rt__csg_qabs(q, p));
    if (!(eta - eta == 0)) return 1;
    c -= eta;
    if (a == 0) {
        r0 = -c / (2 * b);
        w = 1e-9 * fabs(r0);
        if (b > 0) { if (r0 + w < *t1) *t1 = r0 + w; }
        else if (r0 - w > *t0) *t0 = r0 - w;
    } else {
        double h;
        disc = b * b - a * c;
        if (!(disc >= 0)) return 0;
        h = -(b + (b < 0 ? -1 : 1) * sqrt(disc));
        if (h == 0) return 1;
        r0 = c / h; r1 = h / a;
        if (r0 > r1) { double t = r0; r0 = r1; r1 = t; }
        w = 1e-9 * (fabs(r0) + fabs(r1));
        if (r0 - w > *t0) *t0 = r0 - w;
        if (r1 + w < *t1) *t1 = r1 + w;
    }
    return *t0 <= *t1;
}

static int rt__csg_clip_span(const rt_csg *c, const rt_ray *ray, double *t0, double *t1)
{
    const double o[3] = {(double)ray->org.x, (double)ray->org.y, (double)ray->org.z};
    const double d[3] = {(double)ray->dir.x, (double)ray->dir.y, (double)ray->dir.z};
    int i, n = 1;
    const rt_csg *const *kids = &c;
    if (c->inverse) return 1;
    if (c->op == RT_CSG_INTERSECTION) { kids = c->kids; n = c->nkids; }
    for (i = 0; i < n; i++) {
        const rt_csg *k = kids[i];
        if (k->op != RT_CSG_SHAPE || k->inverse || k->clip || k->shape->type != RT_SHAPE_QUADRIC) continue;
        if (!rt__csg_quadric_span(k->shape, o, d, t0, t1)) return 0;
    }
    return 1;
}

/* Whether a leaf's solid lies in its box (a disc's inside is the half-space behind it). */
static int rt__csg_solid_boxed(const rt_csg *n)
{
    const rt_shape *s = n->shape;
    if (n->op != RT_CSG_SHAPE || !n->bounded) return 0;
    while (s->type == RT_SHAPE_TRANSFORM) s = s->child;
    return s->type != RT_SHAPE_DISC;
}

static double rt__csg_maxabs(rt_vec3 v)
{
    double a = fabs((double)v.x), b = fabs((double)v.y), c = fabs((double)v.z);
    return a > b ? (a > c ? a : c) : (b > c ? b : c);
}

static int rt__csg_hits(const rt_csg *n, const rt_ray *ray, rt_user_hit *out, int max, int depth);

/* Whether kid has a hit on the ray that is h's within both error bounds (w: h's, as a
   distance), facing the same way: the two share that surface. */
static int rt__csg_shares(const rt_csg *kid, const rt_ray *ray, const rt_user_hit *h, double w, int depth)
{
    rt_user_hit b[4];
    rt_ray r = *ray;
    double dl = sqrt((double)ray->dir.x * ray->dir.x + (double)ray->dir.y * ray->dir.y + (double)ray->dir.z * ray->dir.z);
    double tw = 16 * w / dl;
    int i, m;
    if (!(dl > 0)) return 0;
    r.tmin = (rt_real)((double)h->t - tw); r.tmax = (rt_real)((double)h->t + tw);
    m = rt__csg_hits(kid, &r, b, 4, depth);
    for (i = 0; i < m; i++) {
        double e = w + 2 * (double)b[i].perr;
        if ((b[i].entering != 0) == (h->entering != 0) && fabs((double)(b[i].p.x - h->p.x)) <= e &&
            fabs((double)(b[i].p.y - h->p.y)) <= e && fabs((double)(b[i].p.z - h->p.z)) <= e)
            return 1;
    }
    return 0;
}

/* Whether a hit h of kids[k] on ray survives node n (not its clip, not its inverse). */
static int rt__csg_keeps(const rt_csg *n, int k, const rt_user_hit *h, const rt_ray *ray, int depth)
{
    rt_vec3 p = h->p;
    int j;
    switch (n->op) {
    case RT_CSG_UNION:
        /* POV-Ray inverts a union into the intersection of its inverted kids: then a kid's
           surface inside another kid is gone, as in POV-Ray's merge */
        if (!n->inverted) return 1;
        for (j = 0; j < n->nkids; j++)
            if (j != k && rt__csg_in(n->kids[j], p, depth)) return 0;
        return 1;
    case RT_CSG_MERGE: {
        /* A surface is gone where it is inside another kid, unless the two share it: a
           point the test puts inside, but outside once moved out along the normal by the
           hit's error bound (which covers the point and a shape's inside test there) and the
           rounding of the moved point, where the other kid has a hit of its own within both
           bounds facing the same way (a sphere merged with itself, where the tests at the
           point, each in by its rounding, would drop both). Faces back to back (boxes side
           by side) face opposite ways and still go. */
        const double eps = sizeof(rt_real) < sizeof(double) ? (double)FLT_EPSILON : DBL_EPSILON;
        double nl = sqrt((double)h->n.x * h->n.x + (double)h->n.y * h->n.y + (double)h->n.z * h->n.z), w, wn;
        rt_vec3 q = p;
        w = 2 * (double)h->perr + 8 * eps * rt__csg_maxabs(p);
        if (nl > 0 && w - w == 0) {
            wn = w / nl;
            q = rt_vec((rt_real)(p.x + wn * h->n.x), (rt_real)(p.y + wn * h->n.y), (rt_real)(p.z + wn * h->n.z));
        }
        for (j = 0; j < n->nkids; j++)
            if (j != k && rt__csg_in(n->kids[j], p, depth) &&
                (q.x == p.x && q.y == p.y && q.z == p.z ? 1 : rt__csg_in(n->kids[j], q, depth) || !rt__csg_shares(n->kids[j], ray, h, w, depth)))
                return 0;
        return 1;
    }
    case RT_CSG_INTERSECTION:
        for (j = 0; j < n->nkids; j++)
            if (j != k && !rt__csg_in(n->kids[j], p, depth)) return 0;
        return 1;
    case RT_CSG_DIFFERENCE:
        if (k != 0 && !rt__csg_in(n->kids[0], p, depth)) return 0;
        for (j = 1; j < n->nkids; j++)
            if (j != k && rt__csg_in(n->kids[j], p, depth)) return 0;
        return 1;
    default: return 0;
    }
}

static int rt__csg_in(const rt_csg *n, rt_vec3 p, int depth)
{
    int in = 0, j;
    if (depth > 1000) return 0;
    if (n->clip && !rt__csg_in(n->clip, p, depth + 1)) return 0;
    switch (n->op) {
    case RT_CSG_SHAPE: in = !(n->boxed && rt__csg_off_box(n, p)) && rt_shape_inside(n->shape, p); break;
    case RT_CSG_MESH: in = rt__csg_mesh_inside(n->mesh, p); break;
    case RT_CSG_USER: in = n->user->inside && n->user->inside(n->user->user, p); break;
    case RT_CSG_UNION: case RT_CSG_MERGE:
        for (j = 0; j < n->nkids && !in; j++) in = rt__csg_in(n->kids[j], p, depth + 1);
        break;
    case RT_CSG_INTERSECTION:
        in = 1;
        for (j = 0; j < n->nkids && in; j++) in = rt__csg_in(n->kids[j], p, depth + 1);
        break;
    case RT_CSG_DIFFERENCE:
        in = rt__csg_in(n->kids[0], p, depth + 1);
        for (j = 1; j < n->nkids && in; j++) in = !rt__csg_in(n->kids[j], p, depth + 1);
        break;
    default: in = 0;
    }
    return in != n->inverse;
}

/* ---- intersections of half-spaces ----
   A hit of an intersection's child survives where every other child holds it, which costs
   each hit a test of every other child: quadratic in the children. Along a ray a half-space
   (a leaf that is a plane: a linear quadric, not inverted, not clipped) holds one side of
   the distance t where the ray crosses it, so the half-spaces a ray enters give the latest
   entry E and those it leaves the earliest exit X; any point on the ray before E or after X
   is outside the child that sets it. A half-space child whose crossing lies that far
   outside (beyond a margin far above the rounding of the crossings, of the hit points and
   of the inside tests) can have no surviving hit and is not asked for its hits at all, and
   every other hit is tested first against the child most likely to drop it (E's before E,
   X's after X). Which hits survive is still decided by the same inside tests, so the
   result is the one of testing every child. */
typedef struct rt__csg_hs { int kid; double t, s; const double *q; double tol; } rt__csg_hs;

#define RT__CSG_HS_KEEP 16         /* the half-spaces whose crossings are kept between passes */

/* Whether kid is a half-space crossed by the ray; if so its crossing t and the slope s of
   its function along the ray (< 0: the ray enters it). */
static int rt__csg_halfspace(const rt_csg *kid, const rt_ray *ray, int k, rt__csg_hs *hs)
{
    const rt_shape *sh = kid->shape;
    const double *q;
    double v;
    if (kid->op != RT_CSG_SHAPE || kid->inverse || kid->clip || sh->type != RT_SHAPE_QUADRIC || !sh->linear)
        return 0;
    q = hs->q = sh->q;
    hs->tol = sh->inside_tol > 0 ? sh->inside_tol : 0;
    hs->kid = k;
    hs->s = q[6] * (double)ray->dir.x + q[7] * (double)ray->dir.y + q[8] * (double)ray->dir.z;
    if (hs->s == 0) return 0;
    v = q[6] * (double)ray->org.x + q[7] * (double)ray->org.y + q[8] * (double)ray->org.z + q[9];
    hs->t = -v / hs->s;
    return hs->t - hs->t == 0;
}

/* Whether the ray's point at distance t (a hit of the half-space jh, or any hit when jh is
   NULL) lies outside the half-space b by far more than any rounding: b's function there is
   (t - b.t) b.s, its rounding of the order of eps times its terms' size at the point, which
   is off the ray by at most the hit's own rounding (within |jh's q9| / its largest normal
   component: the plane's distance from 0). */
static int rt__csg_hs_out(const rt__csg_hs *b, double t, const rt__csg_hs *jh, double om, double dm)
{
    const double eps = sizeof(rt_real) < sizeof(double) ? (double)FLT_EPSILON : DBL_EPSILON;
    const double *q = b->q;
    double f = b->s < 0 ? (b->t - t) * -b->s : (t - b->t) * b->s, at, m;
    if (!(f > 0)) return 0;
    at = fabs(t) > fabs(b->t) ? fabs(t) : fabs(b->t);
    m = om + at * dm;
    if (jh) {
        const double *p = jh->q;
        double sc = fabs(p[6]) > fabs(p[7]) ? fabs(p[6]) : fabs(p[7]);
        if (fabs(p[8]) > sc) sc = fabs(p[8]);
        m += fabs(p[9]) / sc;
    }
    return f > 4096 * eps * ((fabs(q[6]) + fabs(q[7]) + fabs(q[8])) * m + fabs(q[9])) + b->tol + DBL_MIN;
}

/* The hits of n in (tmin, tmax], nearest first, at most max: each source (the leaf's own
   surface, or each child) is asked for its hits a buffer at a time, and those that survive
   n (its op, then its clip) are merged in; once max are held, later ones are not asked. */
static int rt__csg_hits(const rt_csg *n, const rt_ray *ray, rt_user_hit *out, int max, int depth)
{
    rt_user_hit buf[RT__CSG_BUF];
    rt_ray r;
    int leaf = n->op == RT_CSG_SHAPE || n->op == RT_CSG_MESH || n->op == RT_CSG_USER;
    int k = 0, c, i, m, ns = leaf ? 1 : n->nkids, want = RT__CSG_BUF;
    rt__csg_hs ent, ext, hs;       /* the half-spaces of the latest entry and earliest exit */
    rt__csg_hs keep[RT__CSG_HS_KEEP];
    unsigned char iskeep[RT__CSG_HS_KEEP];
    double inv[3];
    rt_ray clipped;
    int nhs = 0;
    double om = 0, dm = 0;
    if (depth > 1000) return 0;
    if (n->op == RT_CSG_SHAPE && !n->clip && !n->inverse && max <= RT__CSG_BUF) {
        /* a plain leaf: its shape's hits straight into out, put in order as the merge below
           would (a stable insertion by t), without the copy through buf */
        m = rt_shape_intersect(n->shape, ray, out, max);
        for (i = 0; i < m; i++) {
            rt_user_hit h = out[i];
            h.prim = n->first_part;
            for (c = i; c > 0 && out[c - 1].t > h.t; c--) out[c] = out[c - 1];
            out[c] = h;
        }
        return m;
    }
    /* a leaf's own box is its shape's, which the shape tests itself: only a clip's narrows it */
    if (!leaf || n->clip) {
        rt__csg_inv(ray, inv);
        if (n->bounded) {
            clipped = *ray;
            if (!rt__csg_clip(n, &clipped, inv)) return 0;
            ray = &clipped;
        }
    }
    if (n->clip) {
        /* stored as rt_real, widened past its rounding */
        const double w = 64 * (sizeof(rt_real) < sizeof(double) ? (double)FLT_EPSILON : DBL_EPSILON);
        double t0 = (double)ray->tmin, t1 = (double)ray->tmax;
        if (!rt__csg_clip_span(n->clip, ray, &t0, &t1)) return 0;
        if (t0 > (double)ray->tmin || t1 < (double)ray->tmax) {
            t0 -= fabs(t0) * w; t1 += fabs(t1) * w;
            if (ray != &clipped) { clipped = *ray; ray = &clipped; }
            if (t0 > (double)clipped.tmin) clipped.tmin = (rt_real)t0;
            if (t1 < (double)clipped.tmax) clipped.tmax = (rt_real)t1;
        }
    }
    /* a union's or a leaf's hits all survive (but for a clip): max of them are enough */
    if ((leaf || (n->op == RT_CSG_UNION && !n->inverted)) && !n->clip && max < want) want = max;
    ent.kid = ext.kid = hs.kid = -1;
    hs.t = hs.s = 0;
    hs.q = NULL;
    if (n->op == RT_CSG_INTERSECTION && ns > 2) {
        om = rt__csg_maxabs(ray->org); dm = rt__csg_maxabs(ray->dir);
        for (c = 0; c < ns; c++) {
            int is = rt__csg_halfspace(n->kids[c], ray, c, &hs);
            if (c < RT__CSG_HS_KEEP) { iskeep[c] = (unsigned char)is; keep[c] = hs; }
            if (!is) continue;
            nhs++;
            if (hs.s < 0 ? ent.kid < 0 || hs.t > ent.t : ext.kid < 0 || hs.t < ext.t) {
                if (hs.s < 0) ent = hs;
                else ext = hs;
            }
        }
        if (nhs < 2) ent.kid = ext.kid = -1;
    }
    for (c = 0; c < ns; c++) {
        r = *ray;
        if (k == max) r.tmax = out[k - 1].t;
        if (!leaf && n->kids[c]->bounded && rt__csg_ray_off_box(n->kids[c], &r, inv)) continue;
        if (nhs >= 2 &&
            (c < RT__CSG_HS_KEEP ? (hs = keep[c], iskeep[c]) : rt__csg_halfspace(n->kids[c], ray, c, &hs)) &&
            ((ent.kid >= 0 && ent.kid != c && rt__csg_hs_out(&ent, hs.t, &hs, om, dm)) ||
             (ext.kid >= 0 && ext.kid != c && rt__csg_hs_out(&ext, hs.t, &hs, om, dm))))
            continue;
        for (;;) {
            if (n->op == RT_CSG_SHAPE) m = rt_shape_intersect(n->shape, &r, buf, want);
            else if (n->op == RT_CSG_MESH) m = rt__csg_mesh_hits(n->mesh, &r, buf, want, 0);
            else if (n->op == RT_CSG_USER) m = n->user->intersect(n->user->user, &r, buf, want);
            else m = rt__csg_hits(n->kids[c], &r, buf, want, depth + 1);
            for (i = 0; i < m; i++) {
                rt_user_hit h = buf[i];
                /* buf is nearest first: once max are held, no later hit would be taken in */
                if (k == max && !(h.t < out[k - 1].t)) break;
                if (leaf) h.prim = n->first_part;
                else {
                    const rt__csg_hs *b = NULL;
                    if (ent.kid >= 0 && ent.kid != c && (double)h.t < ent.t) b = &ent;
                    else if (ext.kid >= 0 && ext.kid != c && (double)h.t > ext.t) b = &ext;
                    if (b && !rt__csg_in(n->kids[b->kid], h.p, depth + 1)) continue;
                    if (!rt__csg_keeps(n, c, &h, ray, depth + 1)) continue;
                }
                if (n->op == RT_CSG_DIFFERENCE && c > 0) {
                    h.n = rt_vec(-h.n.x, -h.n.y, -h.n.z);
                    h.entering = !h.entering;
                }
                if (n->clip && !rt__csg_in(n->clip, h.p, depth + 1)) continue;
                if (n->inverse) {
                    h.n = rt_vec(-h.n.x, -h.n.y, -h.n.z);
                    h.entering = !h.entering;
                }
                k = rt__csg_insert(out, k, max, &h);
            }
            if (m < want || !(buf[m - 1].t > r.tmin)) break;
            r.tmin = buf[m - 1].t;           /* the buffer filled: ask again from there */
            if (k == max) r.tmax = out[k - 1].t;
            if (!(r.tmin < r.tmax)) break;
        }
    }
    return k;
}

RTDEF int rt_csg_intersect(const rt_csg *root, const rt_ray *ray, rt_user_hit *hits, int max)
{
    if (!root || !ray || !hits || max < 1) return 0;
    return rt__csg_hits(root, ray, hits, max, 0);
}

RTDEF int rt_csg_inside(const rt_csg *root, rt_vec3 p) { return root ? rt__csg_in(root, p, 0) : 0; }

RTDEF const rt_csg *rt_csg_part(const rt_csg *n, uint32_t part)
{
    while (n && part >= n->first_part && part < n->first_part + n->parts) {
        int i;
        const rt_csg *next = NULL;
        if (n->op == RT_CSG_SHAPE || n->op == RT_CSG_MESH || n->op == RT_CSG_USER) return n;
        for (i = 0; i < n->nkids; i++)
            if (part >= n->kids[i]->first_part && part < n->kids[i]->first_part + n->kids[i]->parts) {
                next = n->kids[i];
                break;
            }
        n = next;
    }
    return NULL;
}

static int rt__csg_intersect_fn(const void *user, const rt_ray *ray, rt_user_hit *hits, int max)
{
    return rt_csg_intersect((const rt_csg *)user, ray, hits, max);
}
static int rt__csg_inside_fn(const void *user, rt_vec3 p) { return rt_csg_inside((const rt_csg *)user, p); }
static void rt__csg_part_fn(const void *user, uint32_t prim, int *material, unsigned *flags)
{
    const rt_csg *leaf = rt_csg_part((const rt_csg *)user, prim);
    if (!leaf) return;
    if (leaf->material >= 0) *material = leaf->material;
    *flags |= leaf->flags;
}

RTDEF void rt_csg_desc(const rt_csg *root, int material, unsigned flags, rt_user_desc *d)
{
    memset(d, 0, sizeof *d);
    d->intersect = rt__csg_intersect_fn;
    d->inside = rt__csg_inside_fn;
    d->part = rt__csg_part_fn;
    d->user = root;
    d->material = material;
    d->flags = flags;
    if (root->bounded) { d->lo = root->lo; d->hi = root->hi; }
    else d->unbounded = 1;
}

RTDEF rt_result rt_scene_add_csg(rt_scene *sc, const rt_csg *root, int material, unsigned flags, int *object)
{
    rt_user_desc d;
    if (object) *object = -1;
    if (!sc || !root) return RT_ERROR_INVALID_ARGUMENT;
    rt_csg_desc(root, material, flags, &d);
    return rt_scene_add_user(sc, &d, object);
}

#endif /* RT_CSG_IMPLEMENTATION_DONE */
#endif /* RT_CSG_IMPLEMENTATION */
