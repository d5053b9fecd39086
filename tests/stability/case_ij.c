/* case_ij.c - I. The torus (I1-I3) and J. CSG, blob, lathe and quartic (J1-J4): the POV-Ray
   shapes built on rt.h's user-geometry seam (examples/rt_shapes.h, rt_csg.h). Included by
   stab.c.

   The shapes compute in double whatever rt_real is, so the float build differs in its
   rounded inputs and outputs only; the references are computed from those very inputs.
   A shape's reference is every root along the ray in __float128 (a polynomial's roots
   isolated by its derivative's, each refined by Newton's method inside its bracket) with a
   margin: how near the ray comes to a tangency (relative to the shape's size). Rays within
   IJ_MARGIN of one are rounding's to decide and are counted apart. */

#include "rt_shapes.h"
#include "rt_csg.h"

#define IJ_MARGIN 1e-9

/* ---- polynomials in __float128 ---- */
static qf ij_peval(const qf *c, int n, qf x)
{
    qf v = c[n];
    int i;
    for (i = n - 1; i >= 0; i--) v = v * x + c[i];
    return v;
}
/* the root of c in [a, b], where c(a) and c(b) differ in sign and c is monotone */
static qf ij_bracket(const qf *c, int n, qf a, qf b, qf fa)
{
    qf dc[8], x = (a + b) / 2;
    int i, k;
    for (i = 1; i <= n; i++) dc[i - 1] = c[i] * i;
    for (k = 0; k < 400; k++) {
        qf f = ij_peval(c, n, x), df = ij_peval(dc, n - 1, x), nx;
        if (f == 0) return x;
        if ((f < 0) == (fa < 0)) { a = x; fa = f; } else b = x;
        nx = df != 0 ? x - f / df : a;
        if (!(nx > a && nx < b) || k % 8 == 7) nx = (a + b) / 2;
        if (nx == x || !(b - a > q_abs(a + b) * (qf)1e-33)) return nx;
        x = nx;
    }
    return x;
}
/* the real roots of c (degree n <= 7, c[n] != 0) in [lo, hi], ascending; also the
   critical points (the derivative's roots) in crit, if not NULL */
static int ij_roots(const qf *c, int n, qf lo, qf hi, qf *r, qf *crit, int *ncrit)
{
    qf dc[8], cp[8], x[10], fx[10];
    int i, m = 0, nc = 0, k = 0;
    if (n == 1) {
        qf t = -c[0] / c[1];
        if (ncrit) *ncrit = 0;
        if (t >= lo && t <= hi) { r[0] = t; return 1; }
        return 0;
    }
    for (i = 1; i <= n; i++) dc[i - 1] = c[i] * i;
    nc = ij_roots(dc, n - 1, lo, hi, cp, NULL, NULL);
    if (crit) { for (i = 0; i < nc; i++) crit[i] = cp[i]; *ncrit = nc; }
    x[m++] = lo;
    for (i = 0; i < nc; i++) x[m++] = cp[i];
    x[m++] = hi;
    for (i = 0; i < m; i++) fx[i] = ij_peval(c, n, x[i]);
    for (i = 0; i + 1 < m; i++) {
        if (fx[i] == 0) { if (k == 0 || r[k - 1] != x[i]) r[k++] = x[i]; continue; }
        if (fx[i + 1] == 0) { r[k++] = x[i + 1]; continue; }
        if ((fx[i] < 0) != (fx[i + 1] < 0)) r[k++] = ij_bracket(c, n, x[i], x[i + 1], fx[i]);
    }
    return k;
}

/* ---- references ---- */
typedef struct ij_ref { int n; qf t[8]; qf margin; } ij_ref;
typedef struct ij_shape {
    const char *name;
    rt_shape *shape;            /* the shape under test, or NULL with csg */
    rt_csg *csg;
    void (*ref)(const struct ij_shape *, qv o, qv d, ij_ref *);
    int (*inside)(const struct ij_shape *, qv p);   /* the reference inside */
    qv (*normal)(const struct ij_shape *, qv p);    /* the reference outward normal */
    qf R, r;                    /* torus; blob: r the surface's radius */
    qv c;                       /* its centre in world space */
    qf scale;
} ij_shape;

/* the torus's quartic along o + t d (o relative to the centre) */
static void ij_torus_poly(qf R, qf r, qv o, qv d, qf c[5])
{
    qf A = qv_dot(d, d), B = 2 * qv_dot(o, d), C = qv_dot(o, o) + R * R - r * r;
    qf ax = d.x * d.x + d.z * d.z, bx = 2 * (o.x * d.x + o.z * d.z), cx = o.x * o.x + o.z * o.z;
    c[4] = A * A; c[3] = 2 * A * B; c[2] = B * B + 2 * A * C - 4 * R * R * ax;
    c[1] = 2 * B * C - 4 * R * R * bx; c[0] = C * C - 4 * R * R * cx;
}
/* distance of p (relative to the centre) from the tube's surface: the nearer of the
   circle's point nearest p (the tube) and farthest (a spindle's inner surface) */
static qf ij_torus_gap(qf R, qf r, qv p, int *inner)
{
    qf rho = q_sqrt(p.x * p.x + p.z * p.z);
    qf g0 = q_sqrt((rho - R) * (rho - R) + p.y * p.y) - r, g1 = q_sqrt((rho + R) * (rho + R) + p.y * p.y) - r;
    if (inner) *inner = q_abs(g1) < q_abs(g0);
    return q_abs(g1) < q_abs(g0) ? g1 : g0;
}
static void ij_torus_ref(const ij_shape *s, qv o, qv d, ij_ref *out)
{
    qf c[5], crit[4], m = (qf)1e30;
    int i, nc = 0;
    qv O = qv_sub(o, s->c);
    ij_torus_poly(s->R, s->r, O, d, c);
    out->n = ij_roots(c, 4, 0, (qf)1e30, out->t, crit, &nc);
    for (i = 0; i < nc; i++) {
        qf g = q_abs(ij_torus_gap(s->R, s->r, qv_add(O, qv_mul(d, crit[i])), NULL)) / s->scale;
        if (crit[i] > 0 && g < m) m = g;
    }
    out->margin = m;
}
static int ij_torus_inside(const ij_shape *s, qv p)
{
    qv P = qv_sub(p, s->c);
    qf rho = q_sqrt(P.x * P.x + P.z * P.z) - s->R;
    return rho * rho + P.y * P.y < s->r * s->r;
}
static qv ij_torus_normal(const ij_shape *s, qv p)
{
    qv P = qv_sub(p, s->c), Q;
    qf rho = q_sqrt(P.x * P.x + P.z * P.z);
    int inner;
    ij_torus_gap(s->R, s->r, P, &inner);
    Q = qv3(P.x * s->R / rho, 0, P.z * s->R / rho);
    if (inner) Q = qv_mul(Q, -1);
    return qv_norm(qv_sub(P, Q));
}

/* ---- measuring one shape on a set of rays ---- */
typedef struct ij_stats {
    long rays, excluded, hitdis, ndis, bad, badn, inside_bad, inside_n, enter_bad, hits;
    double perr;                /* the worst hit point error, in R_EPS of the point's size */
    double perr_scale;          /* the same relative to the shape's size */
    char ex[200];               /* an example of a disagreement */
} ij_stats;

static rt_scene *ij_scene_set(const ij_shape *s, rt_material m, const rt_settings *set)
{
    rt_scene *sc;
    int mat;
    rt_scene_create(&sc, NULL);
    if (set) rt_scene_set_settings(sc, set);
    rt_scene_add_material(sc, &m, &mat);
    if (s->shape) rt_scene_add_shape(sc, s->shape, mat, 0, NULL);
    else rt_scene_add_csg(sc, s->csg, mat, 0, NULL);
    rt_scene_commit(sc);
    return sc;
}
static rt_scene *ij_scene(const ij_shape *s, rt_material m) { return ij_scene_set(s, m, NULL); }
static int ij_hits(const ij_shape *s, const rt_ray *ray, rt_user_hit *h, int max)
{
    return s->shape ? rt_shape_intersect(s->shape, ray, h, max) : rt_csg_intersect(s->csg, ray, h, max);
}
static int ij_in(const ij_shape *s, rt_vec3 p) { return s->shape ? rt_shape_inside(s->shape, p) : rt_csg_inside(s->csg, p); }

/* One ray (rounded to rt_real by the caller) against the shape: every hit of the shape's
   intersection program against the reference, the first through rt_intersect, the inside
   test halfway between the reference's roots, the entering flags where the reference's
   inside changes across a hit. */
static void ij_ray(const ij_shape *s, rt_context *ctx, rt_vec3 o, rt_vec3 d, ij_stats *st)
{
    rt_ray ray;
    rt_user_hit h[8];
    rt_hit hit;
    ij_ref ref;
    qv qo = qv_of(o), qd = qv_of(d);
    int n, i, got;
    st->rays++;
    ray.org = o; ray.dir = d; ray.tmin = 0; ray.tmax = R_HUGE;
    s->ref(s, qo, qd, &ref);
    n = ij_hits(s, &ray, h, 8);
    got = rt_intersect(ctx, &ray, &hit);
    for (i = 0; i < n; i++)
        if (!isfinite((double)h[i].t) || !vfinite(h[i].p) || !vfinite(h[i].n)) st->bad++;
    if (got && (!isfinite((double)hit.t) || !vfinite(hit.p) || !vfinite(hit.n) || !vfinite(hit.ng))) st->bad++;
    if (ref.margin < (qf)IJ_MARGIN) { st->excluded++; return; }
    if (got != (ref.n > 0)) {
        st->hitdis++;
        if (getenv("STAB_DEBUG") && st->hitdis < 4) {
            int q;
            fprintf(stderr, "o %.17g %.17g %.17g d %.17g %.17g %.17g rt %d ref %d:", (double)o.x, (double)o.y, (double)o.z,
                    (double)d.x, (double)d.y, (double)d.z, n, ref.n);
            for (q = 0; q < n; q++) fprintf(stderr, " rt t %.17g p %g %g %g", (double)h[q].t, (double)h[q].p.x, (double)h[q].p.y, (double)h[q].p.z);
            for (q = 0; q < ref.n; q++) fprintf(stderr, " ref %.17g", (double)ref.t[q]);
            fprintf(stderr, "\n");
        }
        if (!st->ex[0])
            snprintf(st->ex, sizeof st->ex, "e.g. o %.17g %.17g %.17g d %.17g %.17g %.17g: rt %s", (double)o.x, (double)o.y,
                     (double)o.z, (double)d.x, (double)d.y, (double)d.z, got ? "hit" : "missed");
    }
    if (n != ref.n && !s->csg) st->ndis++;
    if (got && ref.n > 0) {
        qv pr = qv_add(qo, qv_mul(qd, ref.t[0])), nr = s->normal(s, pr);
        double dn = (double)qv_dot(qv_of(hit.n), nr);
        double ln = vlen(hit.n);
        st->hits++;
        /* a CSG's faces from a subtracted solid are turned: the axis only */
        if (!(fabs(ln - 1) <= 8 * R_EPS) || !((s->csg ? fabs(dn) : dn) > 1 - 1e-6)) st->badn++;
    }
    for (i = 0; i < n && i < ref.n; i++) {
        qv pr = qv_add(qo, qv_mul(qd, ref.t[i]));
        qf sz_ = q_abs(pr.x), e;
        if (q_abs(pr.y) > sz_) sz_ = q_abs(pr.y);
        if (q_abs(pr.z) > sz_) sz_ = q_abs(pr.z);
        e = q_abs((qf)h[i].p.x - pr.x);
        if (q_abs((qf)h[i].p.y - pr.y) > e) e = q_abs((qf)h[i].p.y - pr.y);
        if (q_abs((qf)h[i].p.z - pr.z) > e) e = q_abs((qf)h[i].p.z - pr.z);
        if ((double)(e / (sz_ * (qf)R_EPS)) > st->perr) st->perr = (double)(e / (sz_ * (qf)R_EPS));
        /* against the hit's own bound, and the rounding of p to rt_real */
        if (h[i].perr > 0 && (double)(e / ((qf)h[i].perr + sz_ * (qf)R_EPS)) > st->perr_scale)
            st->perr_scale = (double)(e / ((qf)h[i].perr + sz_ * (qf)R_EPS));
        if (s->csg) break;      /* coincident faces: the first hit only (which face is a tie) */
    }
    /* the inside halfway between the roots (where they are apart), and across each hit */
    for (i = 0; i <= ref.n; i++) {
        qf a = i == 0 ? 0 : ref.t[i - 1], b = i == ref.n ? ref.t[i - 1] + 2 * s->scale / q_sqrt(qv_dot(qd, qd)) : ref.t[i];
        qv pm;
        int want_in, gin;
        if (i == 0 && ref.n == 0) break;
        if (!((b - a) * q_sqrt(qv_dot(qd, qd)) > (qf)1e-6 * s->scale)) continue;
        pm = qv_add(qo, qv_mul(qd, (a + b) / 2));
        {
            /* the reference at the very point handed to rt (rounded to rt_real) */
            rt_vec3 pmr = rt_vec((rt_real)pm.x, (rt_real)pm.y, (rt_real)pm.z);
            want_in = s->inside(s, qv_of(pmr));
            gin = ij_in(s, pmr);
        }
        st->inside_n++;
        if (gin != want_in) st->inside_bad++;
        if (i < ref.n && i < n && !s->csg) {
            qf a2 = ref.t[i], b2 = i + 1 < ref.n ? ref.t[i + 1] : a2 + 2 * s->scale / q_sqrt(qv_dot(qd, qd));
            qv pa = qv_add(qo, qv_mul(qd, (a2 + b2) / 2));
            int after = s->inside(s, pa);
            if ((b2 - a2) * q_sqrt(qv_dot(qd, qd)) > (qf)1e-6 * s->scale && after != want_in && h[i].entering != after) st->enter_bad++;
        }
    }
}

/* the rows of a ray set. The hit point's error is measured against the bound the hit
   reports (perr, which rt's secondary rays rely on) plus the rounding of p to rt_real. */
static void ij_rows(const char *id, const char *what, const ij_stats *st)
{
    char c[260];
    snprintf(c, sizeof c, "%s: hit/miss against the reference; hit counts (%ld rays, %ld at rounding's margin)", what,
             st->rays, st->excluded);
    row(id, c, NULL, st->hitdis == 0 && st->ndis == 0 ? V_PASS : V_FAIL, "0; 0", NULL, "%ld; %ld %s", st->hitdis, st->ndis, st->ex);
    snprintf(c, sizeof c, "%s: worst hit point error over %ld rays' hits, of the hit's bound perr (in eps of |p|)", what, st->hits);
    row(id, c, NULL, st->perr_scale <= 1 ? V_PASS : V_FAIL, "<= 1", NULL, "%.3g (%.3g)", st->perr_scale, st->perr);
    snprintf(c, sizeof c, "%s: non-finite hits; normals not unit or off the reference's by 1e-6; inside tests and entering flags wrong", what);
    row(id, c, NULL, st->bad == 0 && st->badn == 0 && st->inside_bad == 0 && st->enter_bad == 0 ? V_PASS : V_FAIL, "0; 0; 0 and 0",
        NULL, "%ld; %ld; %ld of %ld and %ld", st->bad, st->badn, st->inside_bad, st->inside_n, st->enter_bad);
}

/* ---- pixels: the reference's class of each pixel of a camera ---- */
/* the camera ray through image point (u, v) in [0, 1]^2, v down, as POV-Ray's perspective */
static void ij_camray(const sd *s, double u, double v, rt_vec3 *o, rt_vec3 *d)
{
    const rt_camera *c = &s->cam;
    double a = u - 0.5, b = 0.5 - v;
    *o = c->location;
    *d = rt_vec((rt_real)(c->direction.x + a * c->right.x + b * c->up.x), (rt_real)(c->direction.y + a * c->right.y + b * c->up.y),
                (rt_real)(c->direction.z + a * c->right.z + b * c->up.z));
}
/* 1 hit, 0 miss, -1 where a pixel's corners disagree (its edge) or rounding decides;
   *pt the first reference point of each pixel centre */
static void ij_classes(const ij_shape *sh, const sd *s, int W, signed char *cls)
{
    int x, y, k;
    for (y = 0; y < W; y++)
        for (x = 0; x < W; x++) {
            int v = -2;
            for (k = 0; k < 5; k++) {
                static const double off[5][2] = {{0.5, 0.5}, {0.1, 0.1}, {0.9, 0.1}, {0.1, 0.9}, {0.9, 0.9}};
                rt_vec3 o, d;
                ij_ref r;
                int h;
                ij_camray(s, (x + off[k][0]) / W, (y + off[k][1]) / W, &o, &d);
                sh->ref(sh, qv_of(o), qv_of(d), &r);
                h = r.margin < (qf)IJ_MARGIN ? -1 : r.n > 0;
                if (v == -2) v = h;
                else if (v != h) v = -1;
            }
            cls[y * W + x] = (signed char)v;
        }
}
/* pixels of img whose class (red: hit, blue: miss) is not the reference's, among the
   decided ones; *nd the decided ones */
static long ij_wrong(const float *img, const signed char *cls, int W, long *nd)
{
    static const float pal[2][3] = {{0, 0, 1}, {1, 0, 0}};
    long i, n = 0;
    *nd = 0;
    for (i = 0; i < (long)W * W; i++) {
        if (cls[i] < 0) continue;
        (*nd)++;
        if (px_class(img + 3 * i, pal, 2, 0.1f) != cls[i]) n++;
    }
    return n;
}
static rt_scene *ij_pixscene(const ij_shape *sh, const sd *s)
{
    return ij_scene_set(sh, s->mat[0], &s->set);
}
static const char *ij_flat = "texture { pigment { color rgb <1, 0, 0> } finish { ambient 0 emission 1 diffuse 0 } }";
/* the sd of a flat red object on blue seen by a camera at loc looking at at */
static void ij_sd(sd *s, rt_vec3 loc, rt_vec3 at, double angle)
{
    sd_init(s);
    s->set.background = rt_rgb(0, 0, 1);
    sd_mat(s, m_flat(1, 0, 0));
    sd_cam(s, loc, at, angle);
}
/* rt's image and (with --pov) POV-Ray's against the reference's classes */
static void ij_image(const char *id, const char *what, const ij_shape *sh, const sd *s, int W, const char *pov_sdl,
                     const char *pov_name, long rt_bar)
{
    signed char *cls = (signed char *)malloc((size_t)W * W);
    rt_scene *sc = ij_pixscene(sh, s);
    float *img = render(sc, s, W, W, NULL);
    long nd, wr;
    char c[200], b[32];
    ij_classes(sh, s, W, cls);
    wr = ij_wrong(img, cls, W, &nd);
    snprintf(c, sizeof c, "%s: %dx%d image, pixels of the wrong class (of those the reference decides)", what, W, W);
    snprintf(b, sizeof b, "<= %ld", rt_bar);
    row(id, c, NULL, wr <= rt_bar ? V_PASS : V_FAIL, b, NULL, "%ld of %ld", wr, nd);
    if (g_pov && pov_sdl) {
        int job = pov_add(pov_name, s, W, W, pov_sdl);
        pov_run();
        if (pov_img(job)) {
            long pw = ij_wrong(pov_img(job), cls, W, &nd);
            snprintf(c, sizeof c, "POV-Ray, %s: pixels of the wrong class", what);
            row(id, c, "povray", V_INFO, "(recorded)", "POV-Ray's own solver", "%ld of %ld (%.2f %%)", pw, nd,
                100.0 * (double)pw / (double)(nd ? nd : 1));
        } else
            row(id, "POV-Ray render", "povray", V_FAIL, "an image", NULL, "%s", pov_error(job));
        pov_reset();
    }
    free(img); free(cls);
    rt_scene_destroy(sc);
}

/* ---- I1: tori of minor radius 1e-4 and 1e4 of the major ---- */
static void ij_torus_shape(ij_shape *s, rt_shape *t, double R, double r)
{
    memset(s, 0, sizeof *s);
    rt_shape_torus(t, (rt_real)R, (rt_real)r);
    s->shape = t;
    s->ref = ij_torus_ref; s->inside = ij_torus_inside; s->normal = ij_torus_normal;
    s->R = (qf)(rt_real)R; s->r = (qf)(rt_real)r;
    s->c = qv3(0, 0, 0);
    s->scale = s->R + s->r;
}
/* a ray aimed at a point of the tube's surface moved along its normal by up to half the
   tube's radius, from 3 sizes away; aim at the spindle's inner surface for every other ray
   where there is one */
static void ij_torus_ray(rng *g, const ij_shape *s, rt_vec3 *o, rt_vec3 *d)
{
    double R = (double)s->R, r = (double)s->r, th = rng_range(g, 0, 6.283185307179586), ph = rng_range(g, 0, 6.283185307179586);
    double u = rng_range(g, -0.5, 0.5) * r, sgn = 1, rr;
    dv n, p, dir;
    if (R < r && rng_u(g) < 0.5) {
        /* the inner surface: at distance r from the circle's far point; its normal from there */
        double yy = rng_range(g, -1, 1) * sqrt(r * r - R * R), rho = sqrt(r * r - yy * yy) - R;
        p = dv3(rho * cos(th), yy, rho * sin(th));
        n = dv_norm(dv3(p.x + R * cos(th), yy, p.z + R * sin(th)));
        u *= (r - sqrt(R * R + yy * yy * 0 + 0)) > 0 ? R / r : 1;
        sgn = -1;
    } else {
        rr = R + r * cos(ph);
        n = dv3(cos(ph) * cos(th), sin(ph), cos(ph) * sin(th));
        p = dv3(rr * cos(th), r * sin(ph), rr * sin(th));
    }
    (void)sgn;
    p = dv_add(p, dv_mul(n, u));
    {
        double v[3];
        rng_unit_d(g, v);
        dir = dv3(v[0], v[1], v[2]);
    }
    *o = rv(dv_sub(p, dv_mul(dir, 3 * (R + r))));
    *d = rv(dir);
}
static void ij_torus_rays(const char *id, const char *what, const ij_shape *s, long n, uint64_t seed, ij_stats *st)
{
    rt_scene *sc = ij_scene(s, rt_material_default());
    rt_context ctx;
    rng g;
    long i;
    (void)id; (void)what;
    ctx_of(&ctx, sc);
    rng_seed(&g, seed);
    memset(st, 0, sizeof *st);
    for (i = 0; i < n; i++) {
        rt_vec3 o, d;
        ij_torus_ray(&g, s, &o, &d);
        ij_ray(s, &ctx, o, d, st);
    }
    rt_scene_destroy(sc);
}

static void case_i1(void)
{
    static const double ratio[2] = {1e-4, 1e4};
    int k;
    for (k = 0; k < 2; k++) {
        rt_shape t;
        ij_shape s;
        ij_stats st;
        sd d;
        char what[64], sdl[256], nm[16];
        double R = 1, r = ratio[k];
        ij_torus_shape(&s, &t, R, r);
        snprintf(what, sizeof what, "torus R 1, r %g", r);
        ij_torus_rays("I1", what, &s, sz(2000, 40), 0x11 + (uint64_t)k, &st);
        ij_rows("I1", what, &st);
        /* an image: the thin tube from close by, the fat one from 3 sizes away */
        if (k == 0) ij_sd(&d, rt_vec((rt_real)1.0002, (rt_real)0.0001, (rt_real)-4e-4), rt_vec(1, 0, 0), 60);
        else ij_sd(&d, rt_vec(0, (rt_real)1e4, (rt_real)-3e4), rt_vec(0, 0, 0), 50);
        snprintf(sdl, sizeof sdl, "torus { 1, %.17g %s }", (double)(rt_real)r, ij_flat);
        snprintf(nm, sizeof nm, "i1_%d", k);
        ij_image("I1", what, &s, &d, g_quick ? 8 : 48, sdl, nm, 0);
        sd_free(&d);
    }
}

/* ---- I2 and J4: grazing rays on a torus (rt's torus, and the same as a quartic poly) ---- */
static void ij_grazing(const char *id, const ij_shape *s)
{
    static const double del[5] = {1e-3, 1e-6, 1e-9, 1e-12, 0};
    rt_scene *sc = ij_scene(s, rt_material_default());
    rt_context ctx;
    ij_stats st[2];
    int k, j, v, tang_bad = 0, tang_hits = 0, tang_n = 0;
    double R = (double)s->R, r = (double)s->r, tang_err = 0;
    char c[200];
    ctx_of(&ctx, sc);
    memset(st, 0, sizeof st);
    /* (a) tangent to the tube: along y at the outer and the inner equator, along z at the
       outer, along x over the top (two tangencies), each moved off by +-delta r (in: two
       close roots; out: none) */
    for (v = 0; v < 4; v++)
        for (k = 0; k < 5; k++)
            for (j = -1; j <= 1; j += 2) {
                double dl = del[k] * r * j;
                rt_vec3 o, d;
                dv tp;               /* a tangent point */
                switch (v) {
                case 0: {
                    double xt = sqrt((R + r) * (R + r) - 0.09);
                    o = rt_vec((rt_real)(xt + dl), -3, (rt_real)0.3); d = rt_vec(0, 1, 0); tp = dv3(xt, 0, 0.3);
                    break;
                }
                case 1: o = rt_vec((rt_real)(R - r - dl), -3, 0); d = rt_vec(0, 1, 0); tp = dv3(R - r, 0, 0); break;
                case 2: o = rt_vec((rt_real)(R + r + dl), 0, -3); d = rt_vec(0, 0, 1); tp = dv3(R + r, 0, 0); break;
                default: o = rt_vec(-3, (rt_real)(r + dl), 0); d = rt_vec(1, 0, 0); tp = dv3(-R, r, 0); break;
                }
                if (del[k] > 0) {
                    ij_ray(s, &ctx, o, d, &st[0]);
                } else if (j == 1) {
                    /* exactly tangent (up to the rounded inputs): either answer; a hit near the point */
                    rt_hit h;
                    rt_ray ray;
                    ray.org = o; ray.dir = d; ray.tmin = 0; ray.tmax = R_HUGE;
                    tang_n++;
                    if (rt_intersect(&ctx, &ray, &h)) {
                        double e = dv_len(dv_sub(dv_of(h.p), tp)) / (R + r);
                        tang_hits++;
                        if (!vfinite(h.p) || !vfinite(h.n) || !isfinite((double)h.t)) tang_bad++;
                        if (e > tang_err) tang_err = e;
                    }
                }
            }
    /* (b) along the axis and parallel to it through the hole (a miss); through the tube's
       core circle (hits at y = -r and r) */
    for (k = 0; k < 8; k++) {
        double q = k < 4 ? (R - r) * (k / 4.0) : R + (k - 6) * 0.25 * r, ang = 0.7 * k;
        ij_ray(s, &ctx, rt_vec((rt_real)(q * cos(ang)), -3, (rt_real)(q * sin(ang))), rt_vec(0, 1, 0), &st[1]);
        ij_ray(s, &ctx, rt_vec((rt_real)(q * cos(ang)), 3, (rt_real)(q * sin(ang))), rt_vec(0, -1, 0), &st[1]);
    }
    ij_rows(id, "(a) rays tangent to the tube moved off by 1e-3 .. 1e-12 of r", &st[0]);
    snprintf(c, sizeof c, "(a) exactly tangent rays (%d): non-finite hits; hits (either answer); farthest hit from the tangent point (of the size)", tang_n);
    row(id, c, NULL, tang_bad == 0 && tang_err <= 1e-6 ? V_PASS : V_FAIL, "0; (recorded); <= 1e-6", NULL, "%d; %d; %.3g", tang_bad,
        tang_hits, tang_err);
    ij_rows(id, "(b) along the axis, through the hole and through the tube", &st[1]);
    rt_scene_destroy(sc);
}
static void case_i2(void)
{
    rt_shape t;
    ij_shape s;
    ij_torus_shape(&s, &t, 1, 0.25);
    ij_grazing("I2", &s);
}

/* ---- I3: a torus 1e6 from the origin, seen from close by ---- */
static void case_i3(void)
{
    rt_shape t, x;
    ij_shape s;
    ij_stats st;
    sd d;
    rt_vec3 c = rt_vec((rt_real)1e6, (rt_real)-3e5, (rt_real)7e5);
    rt_real m[12] = {1, 0, 0, 0, 0, 1, 0, 0, 0, 0, 1, 0};
    char sdl[300];
    rt_scene *sc;
    rt_context ctx;
    rng g;
    long i, n = sz(2000, 40);
    ij_torus_shape(&s, &t, 1, 0.25);
    m[3] = c.x; m[7] = c.y; m[11] = c.z;
    rt_shape_transform(&x, &t, m);
    s.shape = &x;
    s.c = qv_of(c);
    sc = ij_scene(&s, rt_material_default());
    ctx_of(&ctx, sc);
    rng_seed(&g, 0x13);
    memset(&st, 0, sizeof st);
    for (i = 0; i < n; i++) {
        rt_vec3 o, dd;
        ij_torus_ray(&g, &s, &o, &dd);
        o = rt_vec(o.x + c.x, o.y + c.y, o.z + c.z);
        ij_ray(&s, &ctx, o, dd, &st);
    }
    ij_rows("I3", "torus R 1, r 0.25 at (1e6, -3e5, 7e5), rays from 3.75 away", &st);
    rt_scene_destroy(sc);
    ij_sd(&d, rt_vec(c.x + (rt_real)0.5, c.y + 2, c.z - 3), c, 60);
    snprintf(sdl, sizeof sdl, "torus { 1, 0.25 %s translate <%.17g, %.17g, %.17g> }", ij_flat, (double)c.x, (double)c.y, (double)c.z);
    ij_image("I3", "far torus from 3.6 away", &s, &d, g_quick ? 8 : 48, sdl, "i3", 0);
    sd_free(&d);
}

/* ---- J1: coincident CSG faces ---- */
/* the box [lo, hi]: slab entry and exit (exact for these axis-aligned faces) */
static int ij_slab(qv o, qv d, const double lo[3], const double hi[3], qf *t0, qf *t1, qf *margin)
{
    qf a = 0, b = (qf)1e30, oc[3] = {o.x, o.y, o.z}, dc[3] = {d.x, d.y, d.z};
    int k;
    *margin = (qf)1e30;
    for (k = 0; k < 3; k++) {
        qf u, w;
        if (dc[k] == 0) { if (oc[k] < lo[k] || oc[k] > hi[k]) return 0; continue; }
        u = (lo[k] - oc[k]) / dc[k]; w = (hi[k] - oc[k]) / dc[k];
        if (u > w) { qf z = u; u = w; w = z; }
        if (u > a) a = u;
        if (w < b) b = w;
    }
    if (a > b) return 0;
    *t0 = a; *t1 = b;
    /* near an edge or a corner: rounding's */
    for (k = 0; k < 3; k++) {
        qf p = oc[k] + dc[k] * a, e = q_abs(p - lo[k]) < q_abs(p - hi[k]) ? q_abs(p - lo[k]) : q_abs(p - hi[k]);
        qf sx = hi[k] - lo[k];
        if (e / sx > 1e-12 && e / sx < *margin) *margin = e / sx;
    }
    return 1;
}
typedef struct ij_box2 { double lo[3], hi[3]; } ij_box2;
static const ij_box2 *g_ijbox, *g_ijin;   /* the first hit's box; the inside's */
static void ij_box_ref(const ij_shape *s, qv o, qv d, ij_ref *out)
{
    qf t0, t1, m;
    (void)s;
    out->n = 0; out->margin = (qf)1e30;
    if (ij_slab(o, d, g_ijbox->lo, g_ijbox->hi, &t0, &t1, &m)) {
        out->n = 2; out->t[0] = t0; out->t[1] = t1; out->margin = m;
        if (t1 - t0 < (qf)1e-9) out->margin = 0;
    }
}
static int ij_box_inside(const ij_shape *s, qv p)
{
    (void)s;
    return p.x > g_ijin->lo[0] && p.x < g_ijin->hi[0] && p.y > g_ijin->lo[1] && p.y < g_ijin->hi[1] && p.z > g_ijin->lo[2] &&
           p.z < g_ijin->hi[2];
}
static qv ij_box_normal(const ij_shape *s, qv p)
{
    qf best = (qf)1e30, pc[3] = {p.x, p.y, p.z};
    qv n = qv3(0, 0, 0);
    int k;
    (void)s;
    for (k = 0; k < 3; k++) {
        qf a = q_abs(pc[k] - g_ijbox->lo[k]), b = q_abs(pc[k] - g_ijbox->hi[k]);
        if (a < best) { best = a; n = qv3(k == 0 ? -1 : 0, k == 1 ? -1 : 0, k == 2 ? -1 : 0); }
        if (b < best) { best = b; n = qv3(k == 0, k == 1, k == 2); }
    }
    return n;
}
/* rays at random points of a box's faces (and beyond them) from outside */
static void ij_box_rays(const ij_shape *s, const double lo[3], const double hi[3], long n, uint64_t seed, ij_stats *st)
{
    rt_scene *sc = ij_scene(s, rt_material_default());
    rt_context ctx;
    rng g;
    long i;
    ctx_of(&ctx, sc);
    rng_seed(&g, seed);
    memset(st, 0, sizeof *st);
    for (i = 0; i < n; i++) {
        dv p = dv3(rng_range(&g, lo[0] - 0.2, hi[0] + 0.2), rng_range(&g, lo[1] - 0.2, hi[1] + 0.2), rng_range(&g, lo[2] - 0.2, hi[2] + 0.2)), dir;
        double v[3];
        int k = (int)(rng_next(&g) % 6);
        /* onto a face */
        if (k < 3) { if (k == 0) p.x = lo[0]; else if (k == 1) p.y = lo[1]; else p.z = lo[2]; }
        else { if (k == 3) p.x = hi[0]; else if (k == 4) p.y = hi[1]; else p.z = hi[2]; }
        rng_unit_d(&g, v);
        dir = dv3(v[0], v[1], v[2]);
        ij_ray(s, &ctx, rv(dv_sub(p, dv_mul(dir, 6))), rv(dir), st);
    }
    rt_scene_destroy(sc);
}
/* sphere reference (J1's merge) */
static void ij_sphere_ref(const ij_shape *s, qv o, qv d, ij_ref *out)
{
    qf t0, t1, rel;
    out->n = 0;
    out->margin = (qf)1e30;
    if (q_ray_sphere(o, d, s->c, s->r, &t0, &t1, &rel)) {
        out->n = 0;
        if (t0 > 0) out->t[out->n++] = t0;
        if (t1 > 0) out->t[out->n++] = t1;
    }
    out->margin = q_abs(rel);
}
static int ij_sphere_inside(const ij_shape *s, qv p) { qv q = qv_sub(p, s->c); return qv_dot(q, q) < s->r * s->r; }
static qv ij_sphere_normal(const ij_shape *s, qv p) { return qv_norm(qv_sub(p, s->c)); }

static void case_j1(void)
{
    static const ij_box2 A = {{-1, -1, -1}, {1, 1, 1}}, Bi = {{-1, -1, -1}, {0, 1, 1}};
    rt_shape a, b, s1, s2h, s2;
    rt_csg la, lb, node;
    const rt_csg *kids[2] = {&la, &lb};
    ij_shape s;
    ij_stats st;
    sd d;
    int v;
    rt_real m2[12] = {2, 0, 0, 0, 0, 2, 0, 0, 0, 0, 2, 0};
    char sdl[600];
    for (v = 0; v < 4; v++) {
        const char *what;
        memset(&la, 0, sizeof la); memset(&lb, 0, sizeof lb); memset(&node, 0, sizeof node);
        memset(&s, 0, sizeof s);
        la.op = lb.op = RT_CSG_SHAPE; la.material = lb.material = -1;
        node.kids = kids; node.nkids = 2;
        s.csg = &node; s.scale = 1;
        if (v < 2) {
            /* (a) intersection of A and its half Bi: the half; (b) difference of A and its half
               Bd: by POV-Ray's rule (a box holds its boundary) Bd's faces on A's show, turned,
               so the ray meets A's box; the half is what is inside */
            rt_shape_box(&a, rt_vec(-1, -1, -1), rt_vec(1, 1, 1));
            rt_shape_box(&b, v == 0 ? rt_vec(-1, -1, -1) : rt_vec(0, -1, -1), v == 0 ? rt_vec(0, 1, 1) : rt_vec(1, 1, 1));
            la.shape = &a; lb.shape = &b;
            node.op = v == 0 ? RT_CSG_INTERSECTION : RT_CSG_DIFFERENCE;
            rt_csg_prepare(&node);
            g_ijbox = v == 0 ? &Bi : &A;
            g_ijin = &Bi;       /* both leave the half x < 0 (with its faces, which no midpoint meets) */
            s.ref = ij_box_ref; s.inside = ij_box_inside; s.normal = ij_box_normal;
            what = v == 0 ? "(a) intersection of a box and its half (5 faces shared)" : "(b) difference of a box and its half (5 faces shared)";
            ij_box_rays(&s, g_ijbox->lo, g_ijbox->hi, sz(2000, 40), 0x31 + (uint64_t)v, &st);
            ij_rows("J1", what, &st);
            snprintf(sdl, sizeof sdl, "%s { box { -1, 1 } box { <%d, -1, -1>, <%d, 1, 1> } %s }", v == 0 ? "intersection" : "difference",
                     v == 0 ? -1 : 0, v == 0 ? 0 : 1, ij_flat);
        } else {
            /* (c) merge of two coincident spheres: the same one twice; (d) the second a sphere
               of radius 0.5 scaled by 2 (the same surface, rounded differently) */
            rt_shape_sphere(&s1, rt_vec((rt_real)0.1, (rt_real)0.2, (rt_real)0.3), 1);
            if (v == 2) rt_shape_sphere(&s2, rt_vec((rt_real)0.1, (rt_real)0.2, (rt_real)0.3), 1);
            else {
                rt_shape_sphere(&s2h, rt_vec((rt_real)0.05, (rt_real)0.1, (rt_real)0.15), (rt_real)0.5);
                rt_shape_transform(&s2, &s2h, m2);
            }
            la.shape = &s1; lb.shape = &s2;
            node.op = RT_CSG_MERGE;
            rt_csg_prepare(&node);
            s.ref = ij_sphere_ref; s.inside = ij_sphere_inside; s.normal = ij_sphere_normal;
            s.c = qv_of(rt_vec((rt_real)0.1, (rt_real)0.2, (rt_real)0.3)); s.r = 1;
            what = v == 2 ? "(c) merge of a sphere and itself" : "(d) merge of a sphere and the same as 0.5 scaled by 2";
            {
                static const double lo[3] = {-0.9, -0.8, -0.7}, hi[3] = {1.1, 1.2, 1.3};
                ij_box_rays(&s, lo, hi, sz(2000, 40), 0x31 + (uint64_t)v, &st);
            }
            ij_rows("J1", what, &st);
            snprintf(sdl, sizeof sdl, "merge { sphere { <0.1, 0.2, 0.3>, 1 } sphere { <0.1, 0.2, 0.3>, 1 %s } %s }",
                     v == 2 ? "" : "scale 1", ij_flat);
            if (v == 3)
                snprintf(sdl, sizeof sdl, "merge { sphere { <0.1, 0.2, 0.3>, 1 } sphere { <0.05, 0.1, 0.15>, 0.5 scale 2 } %s }", ij_flat);
        }
        ij_sd(&d, rt_vec((rt_real)2.1, (rt_real)2.6, (rt_real)-3.3), rt_vec(0, 0, 0), 50);
        {
            char nm[16];
            snprintf(nm, sizeof nm, "j1_%d", v);
            ij_image("J1", what, &s, &d, g_quick ? 16 : 64, sdl, nm, 0);
        }
        sd_free(&d);
    }
}

/* ---- J2: a blob at its threshold ---- */
static void ij_blob_ref(const ij_shape *s, qv o, qv d, ij_ref *out)
{
    if (s->r > 0) { ij_sphere_ref(s, o, d, out); return; }
    out->n = 0;
    {
        /* a point: rounding's where the ray passes within IJ_MARGIN of it */
        qv f = qv_sub(o, s->c);
        qf b = qv_dot(f, d) / qv_dot(d, d);
        qv l = qv_sub(f, qv_mul(d, b));
        out->margin = qv_len(l);
    }
}
static int ij_blob_inside(const ij_shape *s, qv p) { return s->r > 0 && ij_sphere_inside(s, p); }
static void case_j2(void)
{
    static const double del[4] = {0, 1e-2, 1e-6, 1e-10};
    int k;
    for (k = 0; k < 4; k++) {
        rt_blob_component bc;
        rt_shape b;
        ij_shape s;
        ij_stats st;
        rt_scene *sc;
        rt_context ctx;
        rng g;
        rt_real thr = (rt_real)0.6, str = (rt_real)(0.6 * (1 + del[k]));
        qf u;
        long i, n = sz(4000, 40), ins = 0;
        char what[120];
        memset(&bc, 0, sizeof bc);
        bc.type = RT_BLOB_SPHERE;
        bc.a = rt_vec((rt_real)0.3, (rt_real)-0.2, (rt_real)0.1); bc.radius = (rt_real)1.5; bc.strength = str;
        rt_shape_blob(&b, &bc, 1, thr);
        memset(&s, 0, sizeof s);
        s.shape = &b; s.ref = ij_blob_ref; s.inside = ij_blob_inside; s.normal = ij_sphere_normal;
        s.c = qv_of(bc.a);
        /* the surface: str (1 - d^2/R^2)^2 = thr, a sphere of d = R sqrt(1 - sqrt(thr / str)) */
        u = 1 - q_sqrt((qf)thr / (qf)str);
        s.r = u > 0 ? (qf)bc.radius * q_sqrt(u) : 0;
        s.scale = s.r > 0 ? s.r : 1;
        sc = ij_scene(&s, rt_material_default());
        ctx_of(&ctx, sc);
        rng_seed(&g, 0x41 + (uint64_t)k);
        memset(&st, 0, sizeof st);
        for (i = 0; i < n; i++) {
            double v[3], w[3], rad = s.r > 0 ? 1.5 * (double)s.r : 1e-3;
            dv p, dir;
            rng_unit_d(&g, v);
            rng_unit_d(&g, w);
            p = dv_add(dv_of(bc.a), dv_mul(dv3(v[0], v[1], v[2]), rad * rng_u(&g)));
            dir = dv3(w[0], w[1], w[2]);
            ij_ray(&s, &ctx, rv(dv_sub(p, dv_mul(dir, 3))), rv(dir), &st);
            ins += rt_shape_inside(&b, rv(p)) != (s.r > 0 && ij_sphere_inside(&s, qv_of(rv(p))));
        }
        rt_scene_destroy(sc);
        if (del[k] == 0 || s.r == 0)
            snprintf(what, sizeof what, "blob, one component of strength %s threshold (no surface)", del[k] == 0 ? "=" : "rounded to the");
        else
            snprintf(what, sizeof what, "blob, strength (1 + %g) threshold (a sphere of %.3g of the radius)", del[k], (double)(s.r / (qf)bc.radius));
        ij_rows("J2", what, &st);
        {
            char c[260];
            snprintf(c, sizeof c, "%s: inside tests at %ld points near the centre against the reference", what, n);
            row("J2", c, NULL, ins == 0 ? V_PASS : V_FAIL, "0", NULL, "%ld", ins);
        }
    }
}

/* ---- J3: a lathe whose profile touches the axis: the double cone rho = 1 - |y| ---- */
static void ij_cone_ref(const ij_shape *s, qv o, qv d, ij_ref *out)
{
    int h, i;
    qf all[4];
    int na = 0;
    (void)s;
    out->margin = (qf)1e30;
    for (h = 0; h < 2; h++) {
        /* rho^2 = (1 -+ y)^2 on y in [-1, 0] (h = 0: 1 + y) and [0, 1] */
        qf sg = h ? -1 : 1;
        qf A = d.x * d.x + d.z * d.z - d.y * d.y, B = 2 * (o.x * d.x + o.z * d.z) - 2 * sg * d.y * (1 + sg * o.y),
           C = o.x * o.x + o.z * o.z - (1 + sg * o.y) * (1 + sg * o.y), c[3] = {C, B, A}, r[2];
        int n = A != 0 ? ij_roots(c, 2, 0, (qf)1e30, r, NULL, NULL) : (B != 0 ? (r[0] = -C / B, r[0] > 0) : 0);
        for (i = 0; i < n; i++) {
            qf y = o.y + d.y * r[i];
            if (h == 0 ? (y >= -1 && y <= 0) : (y >= 0 && y <= 1)) all[na++] = r[i];
            if (q_abs(y) < (qf)1e-9) out->margin = 0;   /* the rim: rounding's */
        }
    }
    for (i = 1; i < na; i++) { qf x = all[i]; int j = i - 1; while (j >= 0 && all[j] > x) { all[j + 1] = all[j]; j--; } all[j + 1] = x; }
    out->n = 0;
    for (i = 0; i < na; i++)
        if (out->n == 0 || all[i] - out->t[out->n - 1] > (qf)1e-30) out->t[out->n++] = all[i];
        else out->margin = 0;   /* a double root at an apex: counted once (see the caller) */
}
static int ij_cone_inside(const ij_shape *s, qv p)
{
    (void)s;
    return q_sqrt(p.x * p.x + p.z * p.z) < 1 - q_abs(p.y);
}
static qv ij_cone_normal(const ij_shape *s, qv p)
{
    qf rho = q_sqrt(p.x * p.x + p.z * p.z);
    (void)s;
    if (rho == 0) return qv3(0, p.y < 0 ? -1 : 1, 0);
    return qv_norm(qv3(p.x / rho, p.y < 0 ? -1 : 1, p.z / rho));
}
static void case_j3(void)
{
    rt_prism pr;
    rt_prism_seg seg[2];
    rt_prism_piece pc;
    rt_shape la;
    ij_shape s;
    ij_stats st[2];
    rt_scene *sc;
    rt_context ctx;
    rng g;
    long i, n = sz(4000, 40);
    int k, axis_hits = 0, axis_bad = 0;
    double axis_err = 0;
    memset(&pr, 0, sizeof pr); memset(seg, 0, sizeof seg); memset(&pc, 0, sizeof pc);
    seg[0].degree = seg[1].degree = 1;
    seg[0].p[0][0] = 0; seg[0].p[0][1] = -1; seg[0].p[1][0] = 1; seg[0].p[1][1] = 0;
    seg[1].p[0][0] = 1; seg[1].p[0][1] = 0; seg[1].p[1][0] = 0; seg[1].p[1][1] = 1;
    pc.first = 0; pc.count = 2;
    pr.segs = seg; pr.nsegs = 2; pr.pieces = &pc; pr.npieces = 1;
    if (rt_shape_lathe(&la, &pr) != RT_OK) { row("J3", "lathe constructed", NULL, V_FAIL, "RT_OK", NULL, "rejected"); return; }
    memset(&s, 0, sizeof s);
    s.shape = &la; s.ref = ij_cone_ref; s.inside = ij_cone_inside; s.normal = ij_cone_normal; s.scale = 1;
    sc = ij_scene(&s, rt_material_default());
    ctx_of(&ctx, sc);
    rng_seed(&g, 0x51);
    memset(st, 0, sizeof st);
    /* (a) rays at points near an apex (within 1e-3 .. 1e-9), any direction */
    for (i = 0; i < n; i++) {
        double v[3], w[3], rad = pow(10, -rng_range(&g, 3, 9));
        dv p, dir;
        rng_unit_d(&g, v); rng_unit_d(&g, w);
        p = dv_add(dv3(0, i % 2 ? 1 : -1, 0), dv_mul(dv3(v[0], v[1], v[2]), rad));
        dir = dv3(w[0], w[1], w[2]);
        ij_ray(&s, &ctx, rv(dv_sub(p, dv_mul(dir, 3))), rv(dir), &st[0]);
    }
    ij_rows("J3", "(a) lathe, double cone rho = 1 - |y| (profile on the axis at both ends): rays near an apex", &st[0]);
    /* (b) along the axis, and parallel to it at 1e-12 .. 1e-3: through both apexes (or
       just by them) */
    for (k = 0; k < 20; k++) {
        double q = k == 0 ? 0 : pow(10, -3 - 9.0 * (k - 1) / 18), ang = 0.9 * k;
        rt_vec3 o = rt_vec((rt_real)(q * cos(ang)), k % 2 ? 3 : -3, (rt_real)(q * sin(ang))), d = rt_vec(0, k % 2 ? -1 : 1, 0);
        rt_ray ray;
        rt_user_hit h[8];
        int m, j;
        if (k > 0) { ij_ray(&s, &ctx, o, d, &st[1]); continue; }
        /* exactly on the axis: the apexes are double roots; rt must see the solid (two
           hits, at y = -1 and 1, or none at all, but not one) */
        for (j = 0; j < 2; j++) {
            ray.org = rt_vec(0, j ? 3 : -3, 0); ray.dir = rt_vec(0, j ? -1 : 1, 0); ray.tmin = 0; ray.tmax = R_HUGE;
            m = rt_shape_intersect(&la, &ray, h, 8);
            axis_hits += m;
            if (m != 0 && m != 2) axis_bad++;
            if (m == 2) axis_err = fmax(axis_err, fmax(fabs((double)h[0].t - 2), fabs((double)h[1].t - 4)) / 3);
            if (m >= 1 && !vfinite(h[0].p)) axis_bad++;
        }
    }
    ij_rows("J3", "(b) rays parallel to the axis at 1e-12 .. 1e-3 from it", &st[1]);
    row("J3", "(c) rays along the axis through both apexes (2): hits not 0 or 2 (either; odd breaks the inside); hits; error of t (of 3)", NULL,
        axis_bad == 0 && axis_err <= 8 * R_EPS ? V_PASS : V_FAIL, "0; (recorded); <= 8 eps", NULL, "%d; %d; %.3g", axis_bad, axis_hits,
        axis_err);
    rt_scene_destroy(sc);
}

/* ---- J4: the torus as a quartic poly: tangent rays (a double root) ---- */
static void case_j4(void)
{
    static rt_real coef[35];
    rt_shape p;
    ij_shape s;
    rt_shape tdummy;
    double R = 1, r = 0.25, K = R * R - r * r;
    int i, j, k, idx = 0;
    /* POV-Ray's order: x^i y^j z^k, i descending, then j, then k */
    for (i = 4; i >= 0; i--)
        for (j = 4 - i; j >= 0; j--)
            for (k = 4 - i - j; k >= 0; k--) {
                double c = 0;
                if (i + j + k == 4 && (i % 2 | j % 2 | k % 2) == 0) c = (i == 4 || j == 4 || k == 4) ? 1 : 2;
                else if (i + j + k == 2 && (i % 2 | j % 2 | k % 2) == 0) c = j == 2 ? 2 * K : 2 * K - 4 * R * R;
                else if (i + j + k == 0) c = K * K;
                coef[idx++] = (rt_real)c;
            }
    ij_torus_shape(&s, &tdummy, R, r);
    if (rt_shape_poly(&p, 4, coef) != RT_OK) { row("J4", "quartic constructed", NULL, V_FAIL, "RT_OK", NULL, "rejected"); return; }
    s.shape = &p;
    ij_grazing("J4", &s);
}
