/* isosurface.c - isosurface { function { } contained_by { box | sphere } threshold
   accuracy max_gradient evaluate open all_intersections max_trace } on rt.h's
   user-geometry seam.

   The solid is where the function is below the threshold, cut by the container. The
   search follows POV-Ray's, so that its hits land where POV-Ray's do: distances are along
   the world ray (unit direction), accuracy is a width in those units, and max_gradient
   bounds the function per object-space unit. The ray is clipped to the container; a stretch
   whose end values sum to no less than max_gradient times its length cannot dip below zero
   and is dropped, the others are halved, nearer half first, down to a width under accuracy,
   and the hit is the far end of the first such stretch that ends inside the solid (not an
   interpolated root). A closed isosurface whose solid reaches the container shows the
   container's face there. Rays that start on the surface (within 4 max_gradient accuracy
   of zero) skip 5 accuracy ahead, and after a hit the next one is looked for 5 accuracy
   on, with f's sign flipped, up to max_trace hits. Normals are forward differences of the
   function, accuracy apart, in object space. */
#include "function.h"

#include <math.h>
#include <string.h>

typedef struct pv_iso {
    const pv_fn *fn;
    int sphere;                    /* container: a sphere (c, r), else the box lo..hi */
    double lo[3], hi[3], c[3], r;
    double threshold, accuracy, max_gradient;
    int open, max_trace;           /* max_trace: hits looked for along a ray, 1 to PV_ISO_MAXTRACE */
    int inverse;
    double inv[3][4], fwd[3][4];   /* world to object space and back (emitted instances) */
} pv_iso;

#define PV_ISO_MAXTRACE 10         /* POV-Ray's limit, and what all_intersections asks for */

/* ---- reading ---- */
static void pv_iso_container(pv_parser *P, pv_iso *I)
{
    pv_expect(P, '{');
    pv_enter(P);
    pv_next(P);
    if (P->tok.type == TK_KW && P->tok.kw == K_box) {
        int k;
        double a[3], b[3];
        pv_expect(P, '{');
        pv_vector(P, a); pv_comma(P); pv_vector(P, b);
        for (k = 0; k < 3; k++) { I->lo[k] = a[k] < b[k] ? a[k] : b[k]; I->hi[k] = a[k] < b[k] ? b[k] : a[k]; }
        I->sphere = 0;
    } else if (P->tok.type == TK_KW && P->tok.kw == K_sphere) {
        pv_expect(P, '{');
        pv_vector(P, I->c); pv_comma(P); I->r = fabs(pv_float(P));
        I->sphere = 1;
    } else {
        pv_expected(P, "box or sphere in contained_by");
    }
    pv_expect(P, '}');
    pv_expect(P, '}');
    pv_leave(P);
}

pv_node *pv_isosurface_parse(pv_parser *P)
{
    pv_pos pos = P->tok.pos;
    pv_node *n = pv_node_new(P, N_ISOSURFACE, &pos);
    pv_iso *I = (pv_iso *)pv_zalloc(P, sizeof *I);
    int k;
    for (k = 0; k < 3; k++) { I->lo[k] = -1; I->hi[k] = 1; }
    I->accuracy = 0.001;
    I->max_gradient = 1.1;
    I->max_trace = 1;
    n->iso = I;
    pv_expect(P, '{');
    pv_enter(P);
    for (;;) {
        pv_pos at;
        pv_next(P);
        at = P->tok.pos;
        if (P->tok.type == '}') break;
        if (P->tok.type == TK_KW) {
            switch (P->tok.kw) {
            case K_function:
                I->fn = pv_function_parse(P);
                if (pv_fn_ncomps(I->fn) != 1) pv_fail(P, &at, "an isosurface needs a float function, not a colour");
                if (pv_fn_nparams(I->fn) != 3)
                    pv_fail(P, &at, "an isosurface needs a function of x, y, z (this one takes %d parameters)", pv_fn_nparams(I->fn));
                continue;
            case K_contained_by: pv_iso_container(P, I); continue;
            case K_threshold: I->threshold = pv_float(P); continue;
            case K_accuracy:
                I->accuracy = pv_float(P);
                if (!(I->accuracy > 0)) pv_fail(P, &at, "accuracy must be above 0");
                continue;
            case K_max_gradient:
                I->max_gradient = pv_float(P);
                if (!(I->max_gradient > 0)) pv_fail(P, &at, "max_gradient must be above 0");
                continue;
            case K_evaluate: {
                /* POV-Ray's adaptive gradient; rt keeps max_gradient, its upper bound */
                pv_float(P); pv_comma(P); pv_float(P); pv_comma(P); pv_float(P);
                pv_warn(P, &at, "evaluate is read but not used: rt searches with max_gradient");
                continue;
            }
            case K_open: I->open = 1; continue;
            case K_all_intersections: I->max_trace = PV_ISO_MAXTRACE; continue;
            case K_max_trace: {
                double v = pv_float(P);
                if (!(v >= 1 && v <= PV_ISO_MAXTRACE))
                    pv_fail(P, &at, "max_trace must be 1 to %d, not %g", PV_ISO_MAXTRACE, v);
                I->max_trace = (int)v;
                continue;
            }
            }
        }
        if (!pv_object_mod(P, n)) pv_expected(P, "an isosurface item, an object modifier or '}' in the isosurface");
    }
    if (!I->fn) pv_fail(P, &pos, "an isosurface needs a function");
    pv_leave(P);
    return n;
}

/* ---- intersection ---- */
static double pv_iso_f(const pv_iso *I, const double p[3])
{
    return pv_fn_eval(I->fn, p) - I->threshold;
}

static void pv_iso_hit(const pv_iso *I, const rt_ray *ray, double t, const double nobj[3], int entering, rt_user_hit *h)
{
    double nw[3];
    int k;
    for (k = 0; k < 3; k++)            /* the inverse transpose */
        nw[k] = I->inv[0][k] * nobj[0] + I->inv[1][k] * nobj[1] + I->inv[2][k] * nobj[2];
    if (I->inverse) { nw[0] = -nw[0]; nw[1] = -nw[1]; nw[2] = -nw[2]; entering = !entering; }
    memset(h, 0, sizeof *h);
    h->t = (rt_real)t;
    h->p = rt_vec(ray->org.x + (rt_real)t * ray->dir.x, ray->org.y + (rt_real)t * ray->dir.y, ray->org.z + (rt_real)t * ray->dir.z);
    h->n = rt_vec((rt_real)nw[0], (rt_real)nw[1], (rt_real)nw[2]);
    h->entering = entering;
}

/* the line's stretch in the container, in s (distance along the world ray, whose unit
   direction is dl in object space); 0 if it misses. side: the box face (axis + 1, negated
   for the low face), 0 where the stretch starts at s = 0 or for the sphere */
static int pv_iso_clip(const pv_iso *I, const double o[3], const double dl[3], double *s0, double *s1, int *side0, int *side1)
{
    int k;
    *side0 = *side1 = 0;
    if (I->sphere) {
        double oc[3], dd = 0, b = 0, c = 0, h;
        for (k = 0; k < 3; k++) {
            oc[k] = I->c[k] - o[k];
            dd += dl[k] * dl[k]; b += oc[k] * dl[k]; c += oc[k] * oc[k];
        }
        /* on the container sphere's own unit line, then back to s */
        dd = sqrt(dd);
        b /= dd;
        if (c >= I->r * I->r && b < 1e-10) return 0;
        h = I->r * I->r - c + b * b;
        if (!(h > 1e-10)) return 0;
        h = sqrt(h);
        *s0 = (b - h) / dd;
        *s1 = (b + h) / dd;
        return 1;
    }
    *s0 = 0; *s1 = HUGE_VAL;
    for (k = 0; k < 3; k++) {
        double a, b;
        int sa = -(k + 1), sb = k + 1;
        if (dl[k] > -1e-10 && dl[k] < 1e-10) {
            if (o[k] < I->lo[k] || o[k] > I->hi[k]) return 0;
            continue;
        }
        a = (I->lo[k] - o[k]) / dl[k];
        b = (I->hi[k] - o[k]) / dl[k];
        if (a > b) { double t = a; a = b; b = t; sa = k + 1; sb = -(k + 1); }
        if (b < *s0 || a > *s1) return 0;
        if (b <= *s1) { *s1 = b; *side1 = sb; }
        if (a >= *s0) { *s0 = a; *side0 = sa; }
    }
    return *s1 >= 1e-6;
}

/* One ray's search: f along it, its sign flipped (sign = -1) while the search looks for
   the solid's far side */
typedef struct pv_iso_ray {
    const pv_iso *I;
    double o[3], dl[3];            /* object-space origin, direction per unit of s */
    int sign;
} pv_iso_ray;

static double pv_iso_fs(const pv_iso_ray *R, double s)
{
    double p[3];
    int k;
    for (k = 0; k < 3; k++) p[k] = R->o[k] + s * R->dl[k];
    return pv_iso_f(R->I, p);
}

/* POV-Ray's subdivision: a stretch of width w from (s1, f1) to s1 + w (f2) can hold
   a point with f < 0 only if f1 + f2 < bound (max_gradient times its object-space length);
   such stretches are halved, first half first, until narrower than accuracy, and the first
   of those whose far end has f < 0 gives that end as the hit. */
static int pv_iso_root(const pv_iso_ray *R, double s1, double f1, double f2, double w, double bound, double *hit)
{
    double m, fm;
    if (w < R->I->accuracy) {
        if (f2 < 0) { *hit = s1 + w; return 1; }
        return 0;
    }
    if (!(f1 + f2 - bound < 0)) return 0;
    w *= 0.5;
    bound *= 0.5;
    m = s1 + w;
    fm = R->sign * pv_iso_fs(R, m);
    return pv_iso_root(R, s1, f1, fm, w, bound, hit) || pv_iso_root(R, m, fm, f2, w, bound, hit);
}

/* the first hit in [*s1, s2]; *s1 becomes it. An open isosurface entered inside its solid
   looks for where the solid ends. */
static int pv_iso_find(pv_iso_ray *R, double *s1, double s2, double vlen)
{
    const pv_iso *I = R->I;
    double f1 = R->sign * pv_iso_fs(R, *s1), f2, w = s2 - *s1;
    if (I->open && f1 < 0) { R->sign = -R->sign; f1 = -f1; }
    f2 = R->sign * pv_iso_fs(R, s2);
    /* the recursion adds halves to s1, so the far end is s1 + w rather than s2 */
    return pv_iso_root(R, *s1, f1, f2, w, I->max_gradient * vlen * w, s1);
}

static void pv_iso_normal(const pv_iso *I, const double p[3], double n[3])
{
    double f = pv_fn_eval(I->fn, p), q[3];
    int k;
    for (k = 0; k < 3; k++) {
        q[0] = p[0]; q[1] = p[1]; q[2] = p[2];
        q[k] += I->accuracy;
        n[k] = pv_fn_eval(I->fn, q) - f;
    }
    if (n[0] == 0 && n[1] == 0 && n[2] == 0) n[0] = 1;
}

typedef struct pv_iso_cand {
    double s;
    int side;                      /* a container face (+-axis), 99 the container sphere, 0 the function */
    int entering;
} pv_iso_cand;

static int pv_iso_intersect(const void *user, const rt_ray *ray, rt_user_hit *hits, int max)
{
    const pv_iso *I = (const pv_iso *)user;
    double w[3], dw[3], L, s1, s2, vlen, tol, p[3], v;
    pv_iso_ray R;
    pv_iso_cand c[PV_ISO_MAXTRACE + 2];
    int k, side1, side2, nc = 0, itrace = 0, i, nh = 0;
    w[0] = ray->org.x; w[1] = ray->org.y; w[2] = ray->org.z;
    dw[0] = ray->dir.x; dw[1] = ray->dir.y; dw[2] = ray->dir.z;
    L = sqrt(dw[0] * dw[0] + dw[1] * dw[1] + dw[2] * dw[2]);
    if (!(L > 0)) return 0;
    R.I = I;
    R.sign = 1;
    for (k = 0; k < 3; k++) {
        R.o[k] = I->inv[k][0] * w[0] + I->inv[k][1] * w[1] + I->inv[k][2] * w[2] + I->inv[k][3];
        R.dl[k] = (I->inv[k][0] * dw[0] + I->inv[k][1] * dw[1] + I->inv[k][2] * dw[2]) / L;
    }
    vlen = sqrt(R.dl[0] * R.dl[0] + R.dl[1] * R.dl[1] + R.dl[2] * R.dl[2]);
    if (!pv_iso_clip(I, R.o, R.dl, &s1, &s2, &side1, &side2)) return 0;
    if (s1 < 0) s1 = 0;
    if (I->sphere) side1 = side2 = 99;
    /* a ray that starts this near the surface (one spawned there) skips past it */
    tol = 4 * I->max_gradient * I->accuracy;
    if (!I->open) {
        v = pv_iso_fs(&R, s1);
        if (s1 > I->accuracy) {
            if (v < 0) {           /* the solid reaches the container: its surface shows */
                c[nc].s = s1; c[nc].side = side1; c[nc].entering = 1; nc++;
                itrace++;
                R.sign = -1;
            }
        } else {
            if (v < tol) {
                s1 = 5 * I->accuracy;
                if (pv_iso_fs(&R, s1) < 0) R.sign = -1;
            }
            if (pv_iso_fs(&R, s2) < 0) { c[nc].s = s2; c[nc].side = side2; c[nc].entering = 0; nc++; }
        }
    }
    if (s1 > s2) s1 = s2;
    if (s2 - s1 < I->accuracy) return 0;
    if (s1 < I->accuracy && R.sign == 1 && fabs(pv_iso_fs(&R, s1)) < tol) {
        s1 = 5 * I->accuracy;
        if (pv_iso_fs(&R, s1) < 0) R.sign = -1;
    }
    for (; itrace < I->max_trace; itrace++) {
        if (!pv_iso_find(&R, &s1, s2, vlen)) break;
        c[nc].s = s1; c[nc].side = 0; c[nc].entering = R.sign == 1; nc++;
        s1 += 5 * I->accuracy;
        if (s2 - s1 < I->accuracy) break;
        R.sign = -R.sign;
    }
    /* nearest first */
    for (i = 1; i < nc; i++) {
        pv_iso_cand t = c[i];
        for (k = i; k > 0 && c[k - 1].s > t.s; k--) c[k] = c[k - 1];
        c[k] = t;
    }
    for (i = 0; i < nc && nh < max; i++) {
        double t = c[i].s / L, n[3];
        if (!(t > ray->tmin && t <= ray->tmax)) continue;
        for (k = 0; k < 3; k++) p[k] = R.o[k] + c[i].s * R.dl[k];
        if (c[i].side == 0) pv_iso_normal(I, p, n);
        else if (c[i].side == 99) for (k = 0; k < 3; k++) n[k] = p[k] - I->c[k];
        else {
            n[0] = n[1] = n[2] = 0;
            n[(c[i].side < 0 ? -c[i].side : c[i].side) - 1] = c[i].side < 0 ? -1 : 1;
        }
        pv_iso_hit(I, ray, t, n, c[i].entering, &hits[nh++]);
    }
    return nh;
}

static int pv_iso_inside(const void *user, rt_vec3 q)
{
    const pv_iso *I = (const pv_iso *)user;
    double p[3], in;
    int k;
    for (k = 0; k < 3; k++) p[k] = I->inv[k][0] * q.x + I->inv[k][1] * q.y + I->inv[k][2] * q.z + I->inv[k][3];
    if (I->sphere) {
        double s = 0;
        for (k = 0; k < 3; k++) s += (p[k] - I->c[k]) * (p[k] - I->c[k]);
        in = s <= I->r * I->r;
    } else {
        in = 1;
        for (k = 0; k < 3; k++) if (p[k] < I->lo[k] || p[k] > I->hi[k]) in = 0;
    }
    in = in && pv_iso_f(I, p) < 0;
    return I->inverse ? !in : (int)in;
}

/* The isosurface with its transform m (object to world) as user geometry; inverse: its
   inside and outside swapped (not for CSG, which inverts its leaves itself). */
void pv_isosurface_desc(pv_parser *P, const pv_node *n, pv_mat m, int inverse, rt_user_desc *d)
{
    pv_iso *I = (pv_iso *)pv_keep(P, sizeof *I);
    double lo[3], hi[3];
    int c, k;
    *I = *n->iso;
    I->inverse = inverse;
    memcpy(I->fwd, m, sizeof I->fwd);
    if (!pv_invert(I->inv, m)) pv_fail(P, &n->pos, "the isosurface's transform is singular");
    for (k = 0; k < 3; k++) { lo[k] = HUGE_VAL; hi[k] = -HUGE_VAL; }
    for (c = 0; c < 8; c++) {
        double p[3], w[3];
        for (k = 0; k < 3; k++) {
            double l = I->sphere ? I->c[k] - I->r : I->lo[k], h = I->sphere ? I->c[k] + I->r : I->hi[k];
            p[k] = (c >> k) & 1 ? h : l;
        }
        pv_xform_point(m, p, w);
        for (k = 0; k < 3; k++) {
            if (w[k] < lo[k]) lo[k] = w[k];
            if (w[k] > hi[k]) hi[k] = w[k];
        }
    }
    memset(d, 0, sizeof *d);
    d->lo = rt_vec((rt_real)lo[0], (rt_real)lo[1], (rt_real)lo[2]);
    d->hi = rt_vec((rt_real)hi[0], (rt_real)hi[1], (rt_real)hi[2]);
    d->intersect = pv_iso_intersect;
    d->inside = pv_iso_inside;
    d->user = I;
}

void pv_isosurface_emit(pv_parser *P, rt_scene *scene, const pv_node *n, pv_mat m, int mat, unsigned flags)
{
    rt_user_desc d;
    rt_result r;
    pv_isosurface_desc(P, n, m, n->inverse, &d);
    d.material = mat;
    d.flags = flags;
    pv_bound_wrap(P, n, m, &d);
    r = rt_scene_add_user(scene, &d, NULL);
    if (r == RT_ERROR_OUT_OF_MEMORY) pv_fail(P, &n->pos, "out of memory");
    if (r != RT_OK) pv_fail(P, &n->pos, "rt.h refused this isosurface: %s", rt_result_string(r));
}
