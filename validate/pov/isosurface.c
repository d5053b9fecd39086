/* isosurface.c - isosurface { function { } contained_by { box | sphere } threshold
   accuracy max_gradient evaluate open all_intersections max_trace } on rt.h's
   user-geometry seam.

   The solid is where the function is below the threshold, cut by the container. A ray is
   clipped to the container and its stretch searched by bisection with POV-Ray's bound:
   a function whose gradient is at most max_gradient cannot reach zero from values f(a),
   f(b) over a stretch shorter than (|f(a)| + |f(b)|) / max_gradient, so such a stretch is
   dropped; the others are halved until they are shorter than accuracy, and a sign change
   there is a surface. Where the solid reaches the container, the container's surface shows
   unless the isosurface is open. Normals are the function's gradient by differences
   accuracy apart. */
#include "function.h"

#include <math.h>
#include <string.h>

typedef struct pv_iso {
    const pv_fn *fn;
    int sphere;                    /* container: a sphere (c, r), else the box lo..hi */
    double lo[3], hi[3], c[3], r;
    double threshold, accuracy, max_gradient;
    int open, max_trace, all;
    int inverse;
    double inv[3][4], fwd[3][4];   /* world to object space and back (emitted instances) */
    double perr;
} pv_iso;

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
            case K_all_intersections: I->all = 1; continue;
            case K_max_trace: I->max_trace = (int)pv_float(P); continue;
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

static void pv_iso_at(const double o[3], const double d[3], double t, double p[3])
{
    p[0] = o[0] + t * d[0]; p[1] = o[1] + t * d[1]; p[2] = o[2] + t * d[2];
}

/* the line's stretch in the container; 0 if it misses */
static int pv_iso_clip(const pv_iso *I, const double o[3], const double d[3], double *t0, double *t1, int *f0, int *f1)
{
    int k;
    if (I->sphere) {
        double oc[3], a = 0, b = 0, c = -I->r * I->r, disc;
        for (k = 0; k < 3; k++) {
            oc[k] = o[k] - I->c[k];
            a += d[k] * d[k]; b += oc[k] * d[k]; c += oc[k] * oc[k];
        }
        disc = b * b - a * c;
        if (!(a > 0) || disc <= 0) return 0;
        disc = sqrt(disc);
        *t0 = (-b - disc) / a;
        *t1 = (-b + disc) / a;
        *f0 = *f1 = -1;
        return 1;
    }
    *t0 = -HUGE_VAL; *t1 = HUGE_VAL;
    *f0 = *f1 = 0;
    for (k = 0; k < 3; k++) {
        double a, b;
        if (d[k] == 0) {
            if (o[k] < I->lo[k] || o[k] > I->hi[k]) return 0;
            continue;
        }
        a = (I->lo[k] - o[k]) / d[k];
        b = (I->hi[k] - o[k]) / d[k];
        if (a > b) { double s = a; a = b; b = s; }
        if (a > *t0) { *t0 = a; *f0 = k; }
        if (b < *t1) { *t1 = b; *f1 = k; }
    }
    return *t0 <= *t1;
}

typedef struct pv_iso_search {
    const pv_iso *I;
    const double *o, *d;
    double dlen;
    double t[64];
    int entering[64];
    int n, limit;
} pv_iso_search;

static void pv_iso_find(pv_iso_search *S, double a, double fa, double b, double fb)
{
    const pv_iso *I = S->I;
    double len = (b - a) * S->dlen, m, fm, p[3];
    int change = (fa < 0) != (fb < 0);
    if (S->n >= S->limit) return;
    if (!change && fabs(fa) + fabs(fb) > I->max_gradient * len) return;
    if (len < I->accuracy) {
        if (!change) return;
        S->t[S->n] = a + (b - a) * fa / (fa - fb);
        S->entering[S->n] = fa >= 0;
        S->n++;
        return;
    }
    m = 0.5 * (a + b);
    pv_iso_at(S->o, S->d, m, p);
    fm = pv_iso_f(I, p);
    pv_iso_find(S, a, fa, m, fm);
    pv_iso_find(S, m, fm, b, fb);
}

static void pv_iso_normal(const pv_iso *I, const double p[3], double n[3])
{
    double f = pv_iso_f(I, p), q[3];
    int k;
    for (k = 0; k < 3; k++) {
        q[0] = p[0]; q[1] = p[1]; q[2] = p[2];
        q[k] += I->accuracy;
        n[k] = pv_iso_f(I, q) - f;
    }
    if (n[0] == 0 && n[1] == 0 && n[2] == 0) n[1] = 1;
}

static void pv_iso_box_normal(const pv_iso *I, const double p[3], int axis, double n[3])
{
    int k;
    if (I->sphere) {
        for (k = 0; k < 3; k++) n[k] = p[k] - I->c[k];
        return;
    }
    n[0] = n[1] = n[2] = 0;
    n[axis] = fabs(p[axis] - I->hi[axis]) < fabs(p[axis] - I->lo[axis]) ? 1 : -1;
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
    h->perr = (rt_real)I->perr;
    h->entering = entering;
}

static int pv_iso_intersect(const void *user, const rt_ray *ray, rt_user_hit *hits, int max)
{
    const pv_iso *I = (const pv_iso *)user;
    double o[3], d[3], w[3], t0, t1, a, b, p[3], fa, fb, nb[3];
    pv_iso_search S;
    int k, f0, f1, nh = 0, i;
    w[0] = ray->org.x; w[1] = ray->org.y; w[2] = ray->org.z;
    for (k = 0; k < 3; k++) {
        o[k] = I->inv[k][0] * w[0] + I->inv[k][1] * w[1] + I->inv[k][2] * w[2] + I->inv[k][3];
        d[k] = I->inv[k][0] * ray->dir.x + I->inv[k][1] * ray->dir.y + I->inv[k][2] * ray->dir.z;
    }
    if (!pv_iso_clip(I, o, d, &t0, &t1, &f0, &f1)) return 0;
    a = t0 > ray->tmin ? t0 : ray->tmin;
    b = t1 < ray->tmax ? t1 : ray->tmax;
    if (!(a < b)) return 0;
    memset(&S, 0, sizeof S);
    S.I = I;
    S.o = o;
    S.d = d;
    S.dlen = sqrt(d[0] * d[0] + d[1] * d[1] + d[2] * d[2]);
    S.limit = I->all ? 62 : I->max_trace < 1 ? 1 : I->max_trace > 62 ? 62 : I->max_trace;
    pv_iso_at(o, d, a, p);
    fa = pv_iso_f(I, p);
    if (!I->open && t0 > ray->tmin && fa < 0 && nh < max) {
        pv_iso_box_normal(I, p, f0, nb);
        pv_iso_hit(I, ray, t0, nb, 1, &hits[nh++]);
    }
    pv_iso_at(o, d, b, p);
    fb = pv_iso_f(I, p);
    pv_iso_find(&S, a, fa, b, fb);
    for (i = 0; i < S.n && nh < max; i++) {
        double n[3];
        if (!(S.t[i] > ray->tmin && S.t[i] <= ray->tmax)) continue;
        pv_iso_at(o, d, S.t[i], p);
        pv_iso_normal(I, p, n);
        pv_iso_hit(I, ray, S.t[i], n, S.entering[i], &hits[nh++]);
    }
    if (!I->open && t1 <= ray->tmax && fb < 0 && nh < max) {
        pv_iso_at(o, d, t1, p);
        pv_iso_box_normal(I, p, f1, nb);
        pv_iso_hit(I, ray, t1, nb, 0, &hits[nh++]);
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

void pv_isosurface_emit(pv_parser *P, rt_scene *scene, const pv_node *n, pv_mat m, int mat, unsigned flags)
{
    pv_iso *I = (pv_iso *)pv_keep(P, sizeof *I);
    rt_user_desc d;
    rt_result r;
    double lo[3], hi[3], scale = 0;
    int c, k;
    *I = *n->iso;
    I->inverse = n->inverse;
    memcpy(I->fwd, m, sizeof I->fwd);
    if (!pv_invert(I->inv, m)) pv_fail(P, &n->pos, "the isosurface's transform is singular");
    for (k = 0; k < 3; k++) {
        double s = sqrt(m[0][k] * m[0][k] + m[1][k] * m[1][k] + m[2][k] * m[2][k]);
        if (s > scale) scale = s;
    }
    /* the surface is found only to within accuracy: spawned rays must start beyond that */
    I->perr = 2 * I->accuracy * scale;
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
    memset(&d, 0, sizeof d);
    d.lo = rt_vec((rt_real)lo[0], (rt_real)lo[1], (rt_real)lo[2]);
    d.hi = rt_vec((rt_real)hi[0], (rt_real)hi[1], (rt_real)hi[2]);
    d.intersect = pv_iso_intersect;
    d.inside = pv_iso_inside;
    d.user = I;
    d.material = mat;
    d.flags = flags;
    pv_bound_wrap(P, n, m, &d);
    r = rt_scene_add_user(scene, &d, NULL);
    if (r == RT_ERROR_OUT_OF_MEMORY) pv_fail(P, &n->pos, "out of memory");
    if (r != RT_OK) pv_fail(P, &n->pos, "rt.h refused this isosurface: %s", rt_result_string(r));
}
