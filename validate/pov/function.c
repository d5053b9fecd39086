/* function.c - POV-Ray's user functions, read once into a stack program.

   `function { expr }` takes x, y, z (u and v are x and y); `function(a, b) { expr }` names
   its parameters. The body is POV-Ray's function language: numbers, the parameters,
   #declared floats (their value when the function is read), + - * / and unary - + !,
   < <= = != >= >, & |, the built-in functions below and calls of other
   functions, with .x .y .z .red .green .blue .filter .transmit .gray on a colour function.
   `function { pigment { ... } }` is a colour function of x, y, z; `function { pattern
   { ... } }` a pattern's value; `function { transform { ... } }` a vector function of x, y, z:
   the point transformed (.x .y .z pick its components); `internal(N)` one of functions.inc's functions (those that
   sample scenes use; the others fail when they are called).

   The program lives as long as the scene (pv_keep): isosurfaces and function patterns
   evaluate it from render threads, each call on its own stack. */
#include "function.h"

#include <math.h>
#include <stdio.h>
#include <string.h>

enum {
    FN_CODE, FN_PIGMENT, FN_PATTERN, FN_INTERNAL,
    FN_SPLINE,                     /* function { spline { } }: a vector function of one float */
    FN_TRANSFORM                   /* function { transform { } }: the point <x, y, z> transformed */
};

enum {
    OP_CONST, OP_ARG, OP_NEG, OP_NOT, OP_ADD, OP_SUB, OP_MUL, OP_DIV, OP_LT, OP_LE, OP_GT,
    OP_GE, OP_EQ, OP_NE, OP_AND, OP_OR, OP_F1, OP_F2, OP_MIN, OP_MAX, OP_SELECT,
    OP_CALL
};

typedef struct pv_ins {
    int op, n;                     /* n: an argument's index; a call's arguments; a component */
    double c;
    double (*f1)(double);
    double (*f2)(double, double);
    const pv_fn *fn;
} pv_ins;

/* functions.inc's internal functions that rt has */
enum { IN_HELIX1 = 25, IN_HETERO_MF = 29, IN_R = 57, IN_RIDGE = 58, IN_RIDGED_MF = 59, IN_ROUNDED_BOX = 60, IN_SPHERE = 61,
       IN_SUPERELLIPSOID = 68, IN_TORUS = 70, IN_NOISE3D = 76, IN_NOISE_GENERATOR = 78 };

struct pv_fn {
    int kind, nparams, ncomps;
    pv_ins *code;
    int ncode;
    rt_pigment pig;                /* FN_PIGMENT, FN_PATTERN */
    int internal;                  /* FN_INTERNAL: its number */
    pov_noise *noise;              /* the noise functions' tables */
    int generator;                 /* f_noise3d's generator */
    const pv_spline *spline;       /* FN_SPLINE */
    pv_mat m;                      /* FN_TRANSFORM */
};

int pv_fn_nparams(const pv_fn *f) { return f->nparams; }
int pv_fn_ncomps(const pv_fn *f) { return f->ncomps; }

/* ---- evaluation ---- */
/* POV-Ray's noise with a generator parameter: its two low bits, 0 the original noise as 1 */
static double pv_fn_noise(const pov_noise *t, double x, double y, double z, double gen)
{
    pov_vec3 p;
    int g = (int)gen & 3;
    p.x = x; p.y = y; p.z = z;
    return pov_noise_value(t, p, g == 0 ? 1 : g);
}

/* f_ridged_mf (x, y, z, H, lacunarity, octaves, offset, gain, generator): Musgrave's ridged
   multifractal as POV-Ray 3.7 has it. Each octave's signal is (offset - |2 noise - 1|)^2,
   from the second on weighted by the last signal times gain (clamped to 0..1) and by
   lacunarity^(-i H) (the power of the running product of lacunarities), the point scaled by
   lacunarity each octave; octaves counts on while i < octaves. */
static double pv_ridged_mf(const pov_noise *t, const double *a)
{
    double x = a[0], y = a[1], z = a[2], signal, weight, result, freq = 1;
    int i;
    signal = pv_fn_noise(t, x, y, z, a[8]) * 2.0 - 1.0;
    signal = a[6] - fabs(signal);
    signal *= signal;
    result = signal;
    for (i = 1; i < a[5]; i++) {
        freq *= a[4];
        x *= a[4]; y *= a[4]; z *= a[4];
        weight = signal * a[7];
        if (weight > 1.0) weight = 1.0;
        if (weight < 0.0) weight = 0.0;
        signal = pv_fn_noise(t, x, y, z, a[8]) * 2.0 - 1.0;
        signal = a[6] - fabs(signal);
        signal *= signal;
        signal *= weight;
        result += signal * pow(freq, -a[3]);
    }
    return result;
}

/* f_ridge (x, y, z, lambda, octaves, omega, offset, ridge, generator): a sum over octaves of
   |noise - ridge| / max(ridge, 1 - ridge) - offset, the k-th at the point scaled by
   lambda^(k-1) and weighted by omega^(k-1), a fraction of an octave weighted by it; divided by
   the sum of the weights, times 1 / max(offset, 1 - offset) */
static double pv_ridge(const pov_noise *t, const double *a)
{
    double lambda = a[3], omega = a[5], l = lambda, o = omega, off = a[6], ridge = a[7];
    double rscale = 1.0 / (ridge > 1.0 - ridge ? ridge : 1.0 - ridge);
    double scale = 1.0 / (off > 1.0 - off ? off : 1.0 - off);
    int octaves = (int)a[4], i;
    double resid = a[4] - (double)octaves, v, value, tot = 1.0;
    v = fabs(pv_fn_noise(t, a[0], a[1], a[2], a[8]) - ridge) * rscale;
    value = v - off;
    for (i = 2; i <= octaves; i++) {
        v = fabs(pv_fn_noise(t, a[0] * l, a[1] * l, a[2] * l, a[8]) - ridge) * rscale;
        value += o * (v - off);
        tot += o;
        l *= lambda;
        o *= omega;
    }
    if (resid != 0.0) {
        v = fabs(pv_fn_noise(t, a[0] * l, a[1] * l, a[2] * l, a[8]) - ridge) * rscale;
        value += o * (v - off) * resid;
        tot += o * resid;
    }
    return value * scale / tot;
}

/* f_hetero_mf (x, y, z, H, lacunarity, octaves, offset, T, generator): a heterogeneous
   multifractal: the signal starts at 2 noise - 1 + offset; each further octave (while
   i < octaves, the point scaled by lacunarity) adds (2 noise - 1 + offset) lacunarity^(-i H)
   times the signal so far to the power int(T); a fraction of an octave adds that fraction
   of its increment times the signal */
static double pv_hetero_mf(const pov_noise *t, const double *a)
{
    double x = a[0], y = a[1], z = a[2], signal, rem, ea, step = pow(a[4], -a[3]);
    int i, p;
    signal = (pv_fn_noise(t, x, y, z, a[8]) * 2.0 - 1.0) + a[6];
    x *= a[4]; y *= a[4]; z *= a[4];
    ea = step;
    for (i = 1; i < a[5]; i++) {
        double inc = ((pv_fn_noise(t, x, y, z, a[8]) * 2.0 - 1.0) + a[6]) * ea;
        for (p = (int)a[7]; p > 0; --p) inc *= signal;
        signal += inc;
        x *= a[4]; y *= a[4]; z *= a[4];
        ea *= step;
    }
    rem = a[5] - (int)a[5];
    if (rem != 0.0) {
        double inc = ((pv_fn_noise(t, x, y, z, a[8]) * 2.0 - 1.0) + a[6]) * ea;
        signal += rem * inc * signal;
    }
    return signal;
}

/* f_helix1 (x, y, z, helices, frequency, minor radius, major radius, shape, cross section,
   rotation): the angle round y, wound by y, as a coordinate along the helix; the cross
   section's distance a circle (1), a superellipse of exponent 2 / section (a diamond at 2),
   or a square (0), turned by the rotation in degrees where it is not a circle; the helix the
   points within the minor radius of it (or of the axis band inside the major radius) */
static double pv_helix1(const double *a)
{
    double x = a[0], y = a[1], z = a[2], r = sqrt(x * x + z * z), th, d, u, w, r2;
    const double two_pi = 6.283185307179586476925286766559;
    const double pi = 3.1415926535897932384626433832795;
    if (x == 0 && z == 0) x = 0.000001;   /* the angle of a point on the axis */
    th = fmod(atan2(z, x) * a[3] + y * a[4] * a[3], two_pi);
    if (th < 0) th += two_pi;
    w = (th - pi) / a[7] / (a[4] * a[3]);
    u = r - a[6];
    if (a[8] == 1) {
        r2 = sqrt(u * u + w * w);
    } else {
        if (a[9] != 0) {
            double c = cos(a[9] * (pi / 180)), s = sin(a[9] * (pi / 180)), u2 = u * c - w * s;
            w = u * s + w * c;
            u = u2;
        }
        if (a[8] != 0) {
            d = 2. / a[8];
            r2 = pow(pow(fabs(u), d) + pow(fabs(w), d), a[8] * .5);
        } else {
            r2 = fabs(u) > fabs(w) ? fabs(u) : fabs(w);
        }
    }
    return -a[5] + (a[6] + r < r2 ? a[6] + r : r2);
}

static double pv_internal(const pv_fn *f, const double *a)
{
    double x = a[0], y = a[1], z = a[2], d[3];
    pov_vec3 p;
    int k;
    switch (f->internal) {
    case IN_R: return sqrt(x * x + y * y + z * z);
    case IN_SPHERE: return sqrt(x * x + y * y + z * z) - a[3];
    case IN_TORUS: {
        double r = sqrt(x * x + z * z) - a[3];
        return sqrt(r * r + y * y) - a[4];
    }
    case IN_ROUNDED_BOX:
        /* the distance to a box of half sizes a[4..6] with its edges rounded by a[3] */
        for (k = 0; k < 3; k++) {
            d[k] = fabs(a[k]) - (a[4 + k] - a[3]);
            if (d[k] < 0) d[k] = 0;
        }
        return sqrt(d[0] * d[0] + d[1] * d[1] + d[2] * d[2]) - a[3] - 1e-6;   /* POV-Ray's values are 1e-6 lower */
    case IN_NOISE3D:
        p.x = x; p.y = y; p.z = z;
        return pov_noise_value(f->noise, p, f->generator);
    case IN_NOISE_GENERATOR: return pv_fn_noise(f->noise, x, y, z, a[3]);
    case IN_RIDGED_MF: return pv_ridged_mf(f->noise, a);
    case IN_RIDGE: return pv_ridge(f->noise, a);
    case IN_HETERO_MF: return pv_hetero_mf(f->noise, a);
    case IN_HELIX1: return pv_helix1(a);
    case IN_SUPERELLIPSOID: {          /* 1 - ((|x|^(2/e) + |y|^(2/e))^(e/n) + |z|^(2/n))^(n/2), e n = a[3] a[4] */
        double e = a[3], n = a[4];
        return 1 - pow(pow(pow(fabs(x), 2 / e) + pow(fabs(y), 2 / e), e / n) + pow(fabs(z), 2 / n), n * 0.5);
    }
    }
    return 0;
}

static void pv_fn_run(const pv_fn *f, const double *args, double out[5])
{
    double st[PV_FN_MAX_STACK];
    int sp = 0, i;
    if (f->kind == FN_PIGMENT || f->kind == FN_PATTERN) {
        rt_rgbft c = rt_pigment_eval(&f->pig, rt_vec((rt_real)args[0], (rt_real)args[1], (rt_real)args[2]));
        out[0] = c.r; out[1] = c.g; out[2] = c.b; out[3] = c.f; out[4] = c.t;
        return;
    }
    if (f->kind == FN_INTERNAL) { out[0] = pv_internal(f, args); return; }
    if (f->kind == FN_SPLINE) { pv_spline_eval(f->spline, 0, args[0], out); return; }
    if (f->kind == FN_TRANSFORM) { pv_xform_point((double (*)[4])f->m, args, out); return; }
    for (i = 0; i < f->ncode; i++) {
        const pv_ins *c = &f->code[i];
        double a, b;
        switch (c->op) {
        case OP_CONST: st[sp++] = c->c; break;
        case OP_ARG: st[sp++] = args[c->n]; break;
        case OP_NEG: st[sp - 1] = -st[sp - 1]; break;
        case OP_NOT: st[sp - 1] = st[sp - 1] == 0; break;
        case OP_F1: st[sp - 1] = c->f1(st[sp - 1]); break;
        case OP_MIN: case OP_MAX: {
            int k;
            sp -= c->n - 1;
            for (k = 1; k < c->n; k++) {
                double v = st[sp - 1 + k];
                if (c->op == OP_MIN ? v < st[sp - 1] : v > st[sp - 1]) st[sp - 1] = v;
            }
            break;
        }
        case OP_SELECT:
            /* select(a, neg, zero_or_pos) or select(a, neg, zero, pos) */
            sp -= c->n - 1;
            a = st[sp - 1];
            st[sp - 1] = a < 0 ? st[sp] : c->n == 3 || a == 0 ? st[sp + 1] : st[sp + 2];
            break;
        case OP_CALL: {
            double v[5];
            sp -= c->n;
            pv_fn_run(c->fn, st + sp, v);
            st[sp++] = c->c == 5 ? 0.297 * v[0] + 0.589 * v[1] + 0.114 * v[2] : v[(int)c->c];
            break;
        }
        default:
            b = st[--sp];
            a = st[sp - 1];
            switch (c->op) {
            case OP_ADD: a += b; break;
            case OP_SUB: a -= b; break;
            case OP_MUL: a *= b; break;
            case OP_DIV: a /= b; break;
            case OP_LT: a = a < b; break;
            case OP_LE: a = a <= b; break;
            case OP_GT: a = a > b; break;
            case OP_GE: a = a >= b; break;
            case OP_EQ: a = a == b; break;
            case OP_NE: a = a != b; break;
            case OP_AND: a = a != 0 && b != 0; break;
            case OP_OR: a = a != 0 || b != 0; break;
            case OP_F2: a = c->f2(a, b); break;
            }
            st[sp - 1] = a;
        }
    }
    out[0] = st[0];
}

double pv_fn_eval(const pv_fn *f, const double *args)
{
    double out[5];
    pv_fn_run(f, args, out);
    return out[0];
}

void pv_fn_eval_all(const pv_fn *f, const double *args, double out[5]) { pv_fn_run(f, args, out); }

double pv_fn_pattern(const void *fn, double x, double y, double z)
{
    double a[PV_FN_MAX_PARAMS] = {0};
    a[0] = x; a[1] = y; a[2] = z;
    return pv_fn_eval((const pv_fn *)fn, a);
}

/* ---- the built-in functions ---- */
static double pv_m_sin(double a) { return sin(a); }
static double pv_m_cos(double a) { return cos(a); }
static double pv_m_tan(double a) { return tan(a); }
static double pv_m_asin(double a) { return asin(a); }
static double pv_m_acos(double a) { return acos(a); }
static double pv_m_atan(double a) { return atan(a); }
static double pv_m_sinh(double a) { return sinh(a); }
static double pv_m_cosh(double a) { return cosh(a); }
static double pv_m_tanh(double a) { return tanh(a); }
static double pv_m_asinh(double a) { return log(a + sqrt(a * a + 1)); }
static double pv_m_acosh(double a) { return log(a + sqrt(a * a - 1)); }
static double pv_m_atanh(double a) { return 0.5 * log((1 + a) / (1 - a)); }
static double pv_m_sqrt(double a) { return sqrt(a); }
static double pv_m_sqr(double a) { return a * a; }
static double pv_m_exp(double a) { return exp(a); }
static double pv_m_ln(double a) { return log(a); }
static double pv_m_log(double a) { return log10(a); }
static double pv_m_abs(double a) { return fabs(a); }
static double pv_m_floor(double a) { return floor(a); }
static double pv_m_ceil(double a) { return ceil(a); }
static double pv_m_int(double a) { return a < 0 ? ceil(a) : floor(a); }
static double pv_m_radians(double a) { return a * (PV_PI / 180); }
static double pv_m_degrees(double a) { return a * (180 / PV_PI); }
static double pv_m_atan2(double a, double b) { return atan2(a, b); }
static double pv_m_pow(double a, double b) { return pow(a, b); }
static double pv_m_mod(double a, double b) { return fmod(a, b); }
static double pv_m_div(double a, double b) { return pv_m_int(a / b); }

typedef struct pv_fn_builtin {
    int kw;
    double (*f1)(double);
    double (*f2)(double, double);
    int op;                        /* OP_MIN, OP_MAX, OP_SELECT: variadic */
} pv_fn_builtin;

static const pv_fn_builtin pv_fn_builtins[] = {
    {K_sin, pv_m_sin, NULL, 0}, {K_cos, pv_m_cos, NULL, 0}, {K_tan, pv_m_tan, NULL, 0},
    {K_asin, pv_m_asin, NULL, 0}, {K_acos, pv_m_acos, NULL, 0}, {K_atan, pv_m_atan, NULL, 0},
    {K_sinh, pv_m_sinh, NULL, 0}, {K_cosh, pv_m_cosh, NULL, 0}, {K_tanh, pv_m_tanh, NULL, 0},
    {K_asinh, pv_m_asinh, NULL, 0}, {K_acosh, pv_m_acosh, NULL, 0},
    {K_atanh, pv_m_atanh, NULL, 0}, {K_sqrt, pv_m_sqrt, NULL, 0}, {K_sqr, pv_m_sqr, NULL, 0},
    {K_exp, pv_m_exp, NULL, 0}, {K_ln, pv_m_ln, NULL, 0}, {K_log, pv_m_log, NULL, 0},
    {K_abs, pv_m_abs, NULL, 0}, {K_floor, pv_m_floor, NULL, 0}, {K_ceil, pv_m_ceil, NULL, 0},
    {K_int, pv_m_int, NULL, 0}, {K_radians, pv_m_radians, NULL, 0},
    {K_degrees, pv_m_degrees, NULL, 0}, {K_atan2, NULL, pv_m_atan2, 0},
    {K_pow, NULL, pv_m_pow, 0}, {K_mod, NULL, pv_m_mod, 0}, {K_div, NULL, pv_m_div, 0},
    {K_min, NULL, NULL, OP_MIN}, {K_max, NULL, NULL, OP_MAX}, {K_select, NULL, NULL, OP_SELECT},
};

/* ---- compiling ---- */
typedef struct pv_fc {
    pv_parser *P;
    pv_fn *f;
    size_t cap;
    int depth, maxdepth;
    const pv_tok *names;           /* the parameters' names */
    int defaults;                  /* x, y, z (and u, v for x, y) */
} pv_fc;

static void pv_emit(pv_fc *C, const pv_ins *in, int push, const pv_pos *pos)
{
    pv_fn *f = C->f;
    if ((size_t)f->ncode == C->cap) {
        size_t cap = C->cap ? 2 * C->cap : 32;
        pv_ins *code = (pv_ins *)pv_keep(C->P, cap * sizeof *code);
        if (f->ncode) memcpy(code, f->code, (size_t)f->ncode * sizeof *code);
        f->code = code;            /* the old block stays on the kept chain until the scene ends */
        C->cap = cap;
    }
    f->code[f->ncode++] = *in;
    C->depth += push;
    if (C->depth > C->maxdepth) C->maxdepth = C->depth;
    if (C->maxdepth > PV_FN_MAX_STACK) pv_fail(C->P, pos, "this function is nested too deeply (rt evaluates at most %d operands at once)", PV_FN_MAX_STACK);
}

static void pv_op(pv_fc *C, int op, int push, const pv_pos *pos)
{
    pv_ins in;
    memset(&in, 0, sizeof in);
    in.op = op;
    pv_emit(C, &in, push, pos);
}

static void pv_fc_expr(pv_fc *C);

static int pv_tok_is_name(const pv_tok *t, const pv_tok *name)
{
    return t->len == name->len && (t->type == TK_IDENT || t->type == TK_KW) && memcmp(t->s, name->s, t->len) == 0;
}

/* The arguments of a call: '(' expr, ... ')'; their count */
static int pv_fc_args(pv_fc *C)
{
    int n = 0;
    pv_parser *P = C->P;
    pv_expect(P, '(');
    if (pv_is(P, ')')) return 0;
    for (;;) {
        pv_fc_expr(C);
        n++;
        if (pv_is(P, ')')) return n;
        pv_expect(P, ',');
    }
}

/* .x and kin after a colour function's call: the component (5: gray); -1 if none */
static int pv_fc_member(pv_parser *P)
{
    if (!pv_is(P, '.')) return -1;
    pv_next(P);
    if (P->tok.type == TK_KW) {
        switch (P->tok.kw) {
        case K_x: case K_u: case K_red: return 0;
        case K_y: case K_v: case K_green: return 1;
        case K_z: case K_blue: return 2;
        case K_t: case K_filter: return 3;
        case K_transmit: return 4;
        case K_gray: return 5;
        }
    }
    pv_expected(P, "x, y, z, red, green, blue, filter, transmit or gray");
}

static void pv_fc_call(pv_fc *C, const pv_fn *g, const pv_pos *pos)
{
    pv_parser *P = C->P;
    pv_ins in;
    int n = pv_fc_args(C), m;
    if (n != g->nparams)
        pv_fail(P, pos, "this function takes %d argument%s, not %d", g->nparams, g->nparams == 1 ? "" : "s", n);
    m = pv_fc_member(P);
    if (m < 0 && g->ncomps > 1) {      /* as POV-Ray: a vector's component, never the vector */
        pv_next(P);
        pv_expected(P, "'.' and a component after the call of a vector function");
    }
    if (m >= 0 && g->ncomps == 1) pv_fail(P, &P->tok.pos, "'.%s' of a float function", pv_kw_name(P->tok.kw));
    if (m >= g->ncomps && m != 5) pv_fail(P, &P->tok.pos, "'.%s' of a function with %d components", pv_kw_name(P->tok.kw), g->ncomps);
    memset(&in, 0, sizeof in);
    in.op = OP_CALL;
    in.n = n;
    in.c = m < 0 ? 0 : m;
    in.fn = g;
    pv_emit(C, &in, 1 - n, pos);
}

static void pv_fc_primary(pv_fc *C)
{
    pv_parser *P = C->P;
    pv_pos pos;
    pv_ins in;
    int i;
    pv_enter(P);
    pv_next(P);
    pos = P->tok.pos;
    memset(&in, 0, sizeof in);
    for (i = 0; i < C->f->nparams; i++)
        if (pv_tok_is_name(&P->tok, &C->names[i])) {
            in.op = OP_ARG; in.n = i;
            pv_emit(C, &in, 1, &pos);
            pv_leave(P);
            return;
        }
    if (C->defaults && P->tok.type == TK_KW && (P->tok.kw == K_u || P->tok.kw == K_v)) {
        in.op = OP_ARG; in.n = P->tok.kw == K_u ? 0 : 1;
        pv_emit(C, &in, 1, &pos);
        pv_leave(P);
        return;
    }
    switch (P->tok.type) {
    case TK_NUM:
        in.op = OP_CONST; in.c = P->tok.num;
        pv_emit(C, &in, 1, &pos);
        break;
    case '-': case '+': case '!':
        i = P->tok.type;
        pv_fc_primary(C);
        if (i != '+') pv_op(C, i == '-' ? OP_NEG : OP_NOT, 0, &pos);
        break;
    case '(':
        pv_fc_expr(C);
        pv_expect(P, ')');
        break;
    case TK_IDENT: {
        pv_sym *e = pv_tok_sym(P, &P->tok);
        if (e && e->type == S_FUNCTION) { pv_fc_call(C, (const pv_fn *)e->ptr, &pos); break; }
        if (e && e->type == S_NUM) {
            int m = -1;
            pv_val v = e->num;
            if (v.n > 1) {
                m = pv_fc_member(P);
                if (m == 5) v.v[0] = 0.297 * v.v[0] + 0.589 * v.v[1] + 0.114 * v.v[2];
                else if (m >= v.n) pv_fail(P, &P->tok.pos, "'.%s' of a value with %d components", pv_kw_name(P->tok.kw), v.n);
                else if (m < 0) pv_fail(P, &pos, "a vector in a function: only floats can be used (or give a component, as V.x)");
                else v.v[0] = v.v[m];
            }
            in.op = OP_CONST; in.c = v.v[0];
            pv_emit(C, &in, 1, &pos);
            break;
        }
        if (e && e->type == S_DEFERRED) pv_unusable(P, &pos, e);
        pv_expected(P, "a float, a parameter or a function in the function");
    }
    case TK_KW: {
        int kw = P->tok.kw;
        size_t k;
        double c = 0;
        for (k = 0; k < sizeof pv_fn_builtins / sizeof *pv_fn_builtins; k++)
            if (pv_fn_builtins[k].kw == kw) break;
        if (k < sizeof pv_fn_builtins / sizeof *pv_fn_builtins) {
            const pv_fn_builtin *b = &pv_fn_builtins[k];
            int n = pv_fc_args(C), want = b->f1 ? 1 : 2;
            if (b->op == OP_SELECT ? n != 3 && n != 4 : b->op ? n < 2 : n != want) {
                const char *need = b->op == OP_SELECT ? "3 or 4" : b->op ? "at least 2" : want == 1 ? "1" : "2";
                pv_fail(P, &pos, "'%s' takes %s arguments, not %d", pv_kw_name(kw), need, n);
            }
            in.op = b->op ? b->op : b->f1 ? OP_F1 : OP_F2;
            in.n = n;
            in.f1 = b->f1;
            in.f2 = b->f2;
            pv_emit(C, &in, 1 - n, &pos);
            break;
        }
        switch (kw) {
        case K_pi: c = PV_PI; break;
        case K_true: case K_yes: case K_on: c = 1; break;
        case K_false: case K_no: case K_off: c = 0; break;
        case K_clock: c = P->opt.clock; break;
        case K_image_width: c = P->opt.image_width; break;
        case K_image_height: c = P->opt.image_height; break;
        case K_frame_number: c = P->opt.frame_number; break;
        case K_version: c = P->version; break;
        case K_x: case K_y: case K_z: case K_u: case K_v:
            pv_fail(P, &pos, "'%s' is not a parameter of this function", pv_kw_name(kw));
        default:
            pv_expected(P, "an expression in the function");
        }
        in.op = OP_CONST; in.c = c;
        pv_emit(C, &in, 1, &pos);
        break;
    }
    default:
        pv_expected(P, "an expression in the function");
    }
    pv_leave(P);
}

static void pv_fc_mul(pv_fc *C)
{
    pv_fc_primary(C);
    for (;;) {
        int op;
        pv_pos pos;
        pv_next(C->P);
        op = C->P->tok.type;
        pos = C->P->tok.pos;
        if (op != '*' && op != '/') { pv_unget(C->P); return; }
        pv_fc_primary(C);
        pv_op(C, op == '*' ? OP_MUL : OP_DIV, -1, &pos);
    }
}

static void pv_fc_add(pv_fc *C)
{
    pv_fc_mul(C);
    for (;;) {
        int op;
        pv_pos pos;
        pv_next(C->P);
        op = C->P->tok.type;
        pos = C->P->tok.pos;
        if (op != '+' && op != '-') { pv_unget(C->P); return; }
        pv_fc_mul(C);
        pv_op(C, op == '+' ? OP_ADD : OP_SUB, -1, &pos);
    }
}

static void pv_fc_rel(pv_fc *C)
{
    pv_fc_add(C);
    for (;;) {
        int op, code;
        pv_pos pos;
        pv_next(C->P);
        op = C->P->tok.type;
        pos = C->P->tok.pos;
        switch (op) {
        case '<': code = OP_LT; break;
        case TK_LE: code = OP_LE; break;
        case '>': code = OP_GT; break;
        case TK_GE: code = OP_GE; break;
        case '=': code = OP_EQ; break;
        case TK_NE: code = OP_NE; break;
        default: pv_unget(C->P); return;
        }
        pv_fc_add(C);
        pv_op(C, code, -1, &pos);
    }
}

static void pv_fc_logic(pv_fc *C)
{
    pv_fc_rel(C);
    for (;;) {
        int op;
        pv_pos pos;
        pv_next(C->P);
        op = C->P->tok.type;
        pos = C->P->tok.pos;
        if (op != '&' && op != '|') { pv_unget(C->P); return; }
        pv_fc_rel(C);
        pv_op(C, op == '&' ? OP_AND : OP_OR, -1, &pos);
    }
}

static void pv_fc_expr(pv_fc *C) { pv_fc_logic(C); }

/* function { pigment { } } and function { pattern { } }: the pigment's rt.h program, in
   the pigment's own space */
static void pv_fn_pigment(pv_parser *P, pv_fn *f, int pattern)
{
    pv_pigment pg = P->deftex.pig;
    if (pattern) {
        pv_pigment_default(&pg);
        pv_parse_pigment(P, &pg);
        if (!pg.pattern) pv_fail(P, &P->tok.pos, "the pattern function needs a pattern");
        if (!pg.map) {
            /* the pattern's value itself: a grey ramp from 0 to 1 */
            pov_color_map *map = (pov_color_map *)pv_keep(P, sizeof *map);
            map->count = 2;
            map->pos[1] = 1;
            map->rgbft[1][0] = map->rgbft[1][1] = map->rgbft[1][2] = 1;
            pg.map = map;
        }
    } else {
        pv_parse_pigment(P, &pg);
    }
    if (!pv_pigment_program(P, &pg, NULL, &f->pig)) pv_rt_pigment(P, &pg, NULL, &f->pig);
    f->kind = pattern ? FN_PATTERN : FN_PIGMENT;
    f->ncomps = pattern ? 1 : 5;
    f->nparams = 3;
}

static void pv_fn_internal(pv_parser *P, pv_fn *f, const pv_pos *pos)
{
    int k;
    pv_expect(P, '(');
    k = (int)pv_float(P);
    pv_expect(P, ')');
    f->kind = FN_INTERNAL;
    f->internal = k;
    f->ncomps = 1;
    switch (k) {
    case IN_R: f->nparams = 3; break;
    case IN_SPHERE: f->nparams = 4; break;
    case IN_TORUS: f->nparams = 5; break;
    case IN_ROUNDED_BOX: f->nparams = 7; break;
    case IN_HELIX1: f->nparams = 10; break;
    case IN_SUPERELLIPSOID: f->nparams = 5; break;
    case IN_NOISE3D: case IN_NOISE_GENERATOR: case IN_RIDGED_MF: case IN_RIDGE: case IN_HETERO_MF:
        f->nparams = k == IN_NOISE3D ? 3 : k == IN_NOISE_GENERATOR ? 4 : 9;
        f->noise = (pov_noise *)pv_keep(P, sizeof *f->noise);
        pov_noise_init(f->noise);
        f->generator = P->noise_generator ? P->noise_generator : 2;
        break;
    default: {
        char what[48];
        snprintf(what, sizeof what, "internal function %d", k);
        pv_unsupported(P, pos, what, "is not supported by rt");
    }
    }
}

pv_fn *pv_function_parse(pv_parser *P)
{
    pv_fn *f = (pv_fn *)pv_keep(P, sizeof *f);
    pv_tok names[PV_FN_MAX_PARAMS];
    pv_fc C;
    int explicit_params = 0;
    f->nparams = 3;
    f->ncomps = 1;
    memset(names, 0, sizeof names);
    names[0].s = "x"; names[1].s = "y"; names[2].s = "z";
    names[0].len = names[1].len = names[2].len = 1;
    if (pv_is(P, '(')) {
        explicit_params = 1;
        f->nparams = 0;
        if (!pv_is(P, ')')) {
            for (;;) {
                pv_next(P);
                if (P->tok.type != TK_IDENT && P->tok.type != TK_KW) pv_expected(P, "a parameter name");
                if (f->nparams == PV_FN_MAX_PARAMS) pv_fail(P, &P->tok.pos, "more than %d parameters", PV_FN_MAX_PARAMS);
                names[f->nparams++] = P->tok;
                if (pv_is(P, ')')) break;
                pv_expect(P, ',');
            }
        }
    }
    pv_expect(P, '{');
    pv_enter(P);
    pv_next(P);
    if (P->tok.type == TK_KW && (P->tok.kw == K_pigment || P->tok.kw == K_pattern)) {
        pv_fn_pigment(P, f, P->tok.kw == K_pattern);
    } else if (P->tok.type == TK_KW && P->tok.kw == K_spline) {
        if (explicit_params) pv_fail(P, &P->tok.pos, "a spline function takes one parameter: give no parameter list");
        f->kind = FN_SPLINE;
        f->spline = pv_spline_parse(P);
        f->nparams = 1;
        f->ncomps = f->spline->terms;
    } else if (P->tok.type == TK_KW && P->tok.kw == K_transform) {
        pv_mat inv;
        if (explicit_params) pv_fail(P, &P->tok.pos, "a transform function takes x, y, z: give no parameter list");
        f->kind = FN_TRANSFORM;
        pv_transform_pair(P, K_transform, f->m, inv);
        f->ncomps = 3;
    } else if (P->tok.type == TK_KW && P->tok.kw == K_internal) {
        pv_fn_internal(P, f, &P->tok.pos);
    } else {
        pv_unget(P);
        memset(&C, 0, sizeof C);
        C.P = P;
        C.f = f;
        C.names = names;
        C.defaults = !explicit_params;
        pv_fc_expr(&C);
    }
    pv_expect(P, '}');
    pv_leave(P);
    return f;
}

void pv_fn_call_expr(pv_parser *P, const pv_fn *f, pv_val *r)
{
    double a[PV_FN_MAX_PARAMS], out[5];
    pv_pos pos = P->tok.pos;
    int n = 0, k;
    pv_expect(P, '(');
    if (!pv_is(P, ')')) {
        for (;;) {
            if (n == PV_FN_MAX_PARAMS) pv_fail(P, &P->tok.pos, "too many arguments");
            a[n++] = pv_float(P);
            if (pv_is(P, ')')) break;
            pv_expect(P, ',');
        }
    }
    if (n != f->nparams)
        pv_fail(P, &pos, "this function takes %d argument%s, not %d", f->nparams, f->nparams == 1 ? "" : "s", n);
    pv_fn_eval_all(f, a, out);
    r->n = f->ncomps;
    for (k = 0; k < f->ncomps; k++) r->v[k] = out[k];
}

int pv_fn_call_follows(pv_parser *P)
{
    if (P->ungot || P->raw_pending) return 1;
    pv_lex(P, &P->raw);
    P->raw_pending = 1;
    return P->raw.type == '(';
}
