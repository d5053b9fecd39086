/* spline.c - POV-Ray's spline { } in the scene language, and calls S(t) of its identifiers.

   spline { [SPLINE_IDENTIFIER] [linear_spline | quadratic_spline | cubic_spline |
   natural_spline] t0, V0, t1, V1, ... } (the type words anywhere among the entries; the last
   one given counts; linear_spline by default). The entries are kept sorted by t; an entry at
   a t already held replaces that entry's value, except at the largest t, where POV-Ray 3.7
   keeps the old value. V is a float or a vector of up to 5 components; the spline's values
   have as many components as its widest entry (a float counts as two, <f, f>), and a narrower
   entry's missing components are those of the entry read before it in the same block (zero
   for the first), as POV-Ray reads them into one buffer.

   S(t) and S(t, TYPE) (the spline evaluated as another type) give the value at t:
     linear_spline     straight lines; outside [t0, tn] the end values
     quadratic_spline  on [t(k-1), t(k)] the parabola through entries k-2, k-1, k (the first
                       segment: entries 0, 1, 2); outside, the end values
     cubic_spline      on [t(k), t(k+1)] a Hermite cubic whose slope at each entry is the mean of
                       the slopes of the chords on its two sides; it spans t1 .. t(n-2), the end
                       entries only steer it, and outside that span it holds the values there
                       (3 entries: the middle value; 2: the mean of the two)
     natural_spline    the natural cubic spline (no curvature at the ends) through all entries;
                       outside, the end values
   With one entry every type is that value; quadratic and natural splines of two entries are
   straight lines. The spline is immutable once read (function { spline { } } evaluates it from
   render threads), so the natural spline's curvatures are computed when it is read. */
#include "pv.h"

#include <string.h>

/* what a type word means (0: not a type word) */
static int pv_spline_type_of(int kw)
{
    switch (kw) {
    case K_linear_spline: return PV_SPLINE_LINEAR;
    case K_quadratic_spline: return PV_SPLINE_QUADRATIC;
    case K_cubic_spline: return PV_SPLINE_CUBIC;
    case K_natural_spline: return PV_SPLINE_NATURAL;
    }
    return 0;
}

/* The entries' curvatures for the natural spline (second derivatives, zero at the ends), per
   component: the tridiagonal system solved by elimination. */
static void pv_spline_natural(pv_parser *P, pv_spline *s)
{
    int n = s->n, i, k;
    double *c, *d;
    s->m = (double (*)[5])pv_keep(P, (size_t)n * sizeof *s->m);
    if (n < 3) return;
    c = (double *)pv_alloc(P, (size_t)n * sizeof *c);
    d = (double *)pv_alloc(P, (size_t)n * sizeof *d);
    for (k = 0; k < 5; k++) {
        c[0] = d[0] = 0;
        for (i = 1; i < n - 1; i++) {
            double h0 = s->t[i] - s->t[i - 1], h1 = s->t[i + 1] - s->t[i];
            double r = 6 * ((s->v[i + 1][k] - s->v[i][k]) / h1 - (s->v[i][k] - s->v[i - 1][k]) / h0);
            double den = 2 * (h0 + h1) - h0 * c[i - 1];
            c[i] = h1 / den;
            d[i] = (r - h0 * d[i - 1]) / den;
        }
        s->m[n - 1][k] = 0;
        for (i = n - 2; i >= 1; i--) s->m[i][k] = d[i] - c[i] * s->m[i + 1][k];
        s->m[0][k] = 0;
    }
    pv_free(P, c);
    pv_free(P, d);
}

/* The entry at t, keeping the entries sorted (see the top) */
static void pv_spline_insert(pv_parser *P, pv_spline *s, size_t *cap, double t, const double v[5])
{
    int i, lo = 0, hi = s->n;
    if (s->n && t == s->t[s->n - 1]) return;
    while (lo < hi) {
        int mid = (lo + hi) / 2;
        if (s->t[mid] < t) lo = mid + 1; else hi = mid;
    }
    i = lo;
    if (i < s->n && s->t[i] == t) { memcpy(s->v[i], v, sizeof s->v[i]); return; }
    if ((size_t)s->n == *cap) {
        size_t c = *cap ? 2 * *cap : 16;
        s->t = (double *)pv_realloc(P, s->t, c * sizeof *s->t);
        s->v = (double (*)[5])pv_realloc(P, s->v, c * sizeof *s->v);
        *cap = c;
    }
    memmove(s->t + i + 1, s->t + i, (size_t)(s->n - i) * sizeof *s->t);
    memmove(s->v + i + 1, s->v + i, (size_t)(s->n - i) * sizeof *s->v);
    s->t[i] = t;
    memcpy(s->v[i], v, sizeof s->v[i]);
    s->n++;
}

const pv_spline *pv_spline_parse(pv_parser *P)
{
    pv_spline w, *s;
    size_t cap = 0;
    double buf[5] = {0, 0, 0, 0, 0};
    pv_pos at = P->tok.pos;
    int first = 1;
    memset(&w, 0, sizeof w);
    w.type = PV_SPLINE_LINEAR;
    pv_expect(P, '{');
    pv_enter(P);
    for (;;) {
        pv_next(P);
        if (P->tok.type == '}') break;
        if (P->tok.type == TK_KW && pv_spline_type_of(P->tok.kw)) {
            w.type = pv_spline_type_of(P->tok.kw);
            first = 0;
            continue;
        }
        if (first && P->tok.type == TK_IDENT) {
            pv_sym *e = pv_tok_sym(P, &P->tok);
            if (e && e->type == S_SPLINE) {
                const pv_spline *o = (const pv_spline *)e->ptr;
                int i;
                w.type = o->type;
                w.terms = o->terms;
                for (i = 0; i < o->n; i++) pv_spline_insert(P, &w, &cap, o->t[i], o->v[i]);
                first = 0;
                continue;
            }
        }
        first = 0;
        pv_unget(P);
        {
            pv_val t, v;
            pv_pos vpos;
            int k;
            pv_next(P);
            vpos = P->tok.pos;
            pv_unget(P);
            pv_express(P, &t);
            if (t.n != 1) pv_fail(P, &vpos, "a spline entry's parameter must be a float, not a %s", t.n == 5 ? "colour" : "vector");
            pv_comma(P);
            pv_next(P);
            vpos = P->tok.pos;
            if (P->tok.type == '}') pv_fail(P, &vpos, "a spline entry needs a value after its parameter");
            pv_unget(P);
            pv_express(P, &v);
            if (v.n == 1) { v.v[1] = v.v[0]; v.n = 2; }
            for (k = 0; k < v.n; k++) buf[k] = v.v[k];
            if (v.n > w.terms) w.terms = v.n;
            pv_spline_insert(P, &w, &cap, t.v[0], buf);
            pv_comma(P);
        }
    }
    pv_leave(P);
    if (w.n == 0) pv_fail(P, &at, "a spline must have at least one entry");
    s = (pv_spline *)pv_keep(P, sizeof *s);
    *s = w;
    s->t = (double *)pv_keep(P, (size_t)w.n * sizeof *s->t);
    s->v = (double (*)[5])pv_keep(P, (size_t)w.n * sizeof *s->v);
    memcpy(s->t, w.t, (size_t)w.n * sizeof *s->t);
    memcpy(s->v, w.v, (size_t)w.n * sizeof *s->v);
    pv_free(P, w.t);
    pv_free(P, w.v);
    pv_spline_natural(P, s);
    return s;
}

/* the segment [t(i), t(i+1)] holding t, t(0) < t < t(n-1) */
static int pv_spline_segment(const pv_spline *s, double t)
{
    int lo = 0, hi = s->n - 1;
    while (hi - lo > 1) {
        int mid = (lo + hi) / 2;
        if (t > s->t[mid]) lo = mid; else hi = mid;
    }
    return lo;
}

static double pv_spline_linear(const pv_spline *s, int i, int k, double t)
{
    double a = s->v[i][k], b = s->v[i + 1][k];
    return a + (b - a) * (t - s->t[i]) / (s->t[i + 1] - s->t[i]);
}

/* the parabola through entries j, j+1, j+2 at t (Lagrange's form) */
static double pv_spline_parabola(const pv_spline *s, int j, int k, double t)
{
    double t0 = s->t[j], t1 = s->t[j + 1], t2 = s->t[j + 2];
    return s->v[j][k] * (t - t1) * (t - t2) / ((t0 - t1) * (t0 - t2)) +
           s->v[j + 1][k] * (t - t0) * (t - t2) / ((t1 - t0) * (t1 - t2)) +
           s->v[j + 2][k] * (t - t0) * (t - t1) / ((t2 - t0) * (t2 - t1));
}

/* the slope at entry i (0 < i < n-1): the mean of its two chords' */
static double pv_spline_slope(const pv_spline *s, int i, int k)
{
    return ((s->v[i][k] - s->v[i - 1][k]) / (s->t[i] - s->t[i - 1]) +
            (s->v[i + 1][k] - s->v[i][k]) / (s->t[i + 1] - s->t[i])) / 2;
}

static double pv_spline_hermite(const pv_spline *s, int i, int k, double t)
{
    double h = s->t[i + 1] - s->t[i], u = (t - s->t[i]) / h, u2 = u * u, u3 = u2 * u;
    return (2 * u3 - 3 * u2 + 1) * s->v[i][k] + (u3 - 2 * u2 + u) * h * pv_spline_slope(s, i, k) +
           (3 * u2 - 2 * u3) * s->v[i + 1][k] + (u3 - u2) * h * pv_spline_slope(s, i + 1, k);
}

static double pv_spline_cubic_natural(const pv_spline *s, int i, int k, double t)
{
    double h = s->t[i + 1] - s->t[i], a = (s->t[i + 1] - t) / h, b = (t - s->t[i]) / h;
    return a * s->v[i][k] + b * s->v[i + 1][k] +
           ((a * a * a - a) * s->m[i][k] + (b * b * b - b) * s->m[i + 1][k]) * h * h / 6;
}

void pv_spline_eval(const pv_spline *s, int type, double t, double out[5])
{
    int n = s->n, k, i;
    const double *end = NULL;
    if (!type) type = s->type;
    if (n == 1) end = s->v[0];
    else if (type == PV_SPLINE_CUBIC && n == 2) {
        for (k = 0; k < 5; k++) out[k] = (s->v[0][k] + s->v[1][k]) / 2;
        return;
    } else if (type == PV_SPLINE_CUBIC) {
        if (t <= s->t[1]) end = s->v[1];
        else if (t >= s->t[n - 2]) end = s->v[n - 2];
    } else if (t <= s->t[0]) end = s->v[0];
    else if (t >= s->t[n - 1]) end = s->v[n - 1];
    if (end) { memcpy(out, end, 5 * sizeof *out); return; }
    i = pv_spline_segment(s, t);
    for (k = 0; k < 5; k++) {
        if (type == PV_SPLINE_LINEAR || n == 2) out[k] = pv_spline_linear(s, i, k, t);
        else if (type == PV_SPLINE_QUADRATIC) out[k] = pv_spline_parabola(s, i == 0 ? 0 : i - 1, k, t);
        else if (type == PV_SPLINE_CUBIC) out[k] = pv_spline_hermite(s, i, k, t);
        else out[k] = pv_spline_cubic_natural(s, i, k, t);
    }
}

void pv_spline_call(pv_parser *P, const pv_spline *s, pv_val *r)
{
    int type = 0, k;
    double t, out[5];
    pv_expect(P, '(');
    t = pv_float(P);
    if (pv_is(P, ',')) {
        pv_next(P);
        type = P->tok.type == TK_KW ? pv_spline_type_of(P->tok.kw) : 0;
        if (!type) pv_expected(P, "linear_spline, quadratic_spline, cubic_spline or natural_spline");
    }
    pv_expect(P, ')');
    pv_spline_eval(s, type, t, out);
    r->n = s->terms;
    for (k = 0; k < s->terms; k++) r->v[k] = out[k];
}
