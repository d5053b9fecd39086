/* expr.c - numeric expressions and the built-in functions, strings, transforms and colours:
   the values that every block of a scene is made of. */
#include "pv.h"
#include "function.h"

#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

/* ---- expressions (POV-Ray's grammar: ?: | & comparisons + - * / unary, postfix .x) ---- */
typedef struct pv_func pv_func;   /* a built-in function, below */
static const pv_func *pv_func_find(int kw);
static void pv_trace_call(pv_parser *P, pv_val *r);
static void pv_call(pv_parser *P, const pv_func *f, const pv_pos *at, pv_val *r);

int pv_ftrue(double x) { return fabs(x) > PV_EPS; }

static void pv_promote(pv_val *a, int n)
{
    int i;
    if (a->n >= n) return;
    for (i = a->n; i < n; i++) a->v[i] = a->n == 1 ? a->v[0] : 0;
    a->n = n;
}

static void pv_match(pv_val *a, pv_val *b)
{
    if (a->n < b->n) pv_promote(a, b->n);
    else pv_promote(b, a->n);
}


/* Whether the token can begin a numeric expression. */
int pv_starts_expr(pv_parser *P, const pv_tok *t)
{
    switch (t->type) {
    case TK_NUM: case '<': case '(': case '+': case '-': case '!':
        return 1;
    case TK_IDENT: {
        pv_sym *e = pv_tok_sym(P, t);
        return e && (e->type == S_NUM || e->type == S_FUNCTION || e->type == S_SPLINE);
    }

    case TK_KW:
        switch (t->kw) {
        case K_x: case K_y: case K_z: case K_t: case K_u: case K_v: case K_pi: case K_true:
        case K_false: case K_yes: case K_no: case K_on: case K_off: case K_version:
        case K_image_width: case K_image_height: case K_clock: case K_clock_on:
        case K_clock_delta: case K_frame_number: case K_initial_clock: case K_final_clock:
        case K_initial_frame: case K_final_frame: case K_trace: case K_min_extent: case K_max_extent:
        case K_inside:
            return 1;
        }
        return pv_func_find(t->kw) != NULL;
    }
    return 0;
}

double pv_float(pv_parser *P)
{
    pv_val r;
    pv_pos pos;
    pv_next(P);
    pos = P->tok.pos;
    pv_unget(P);
    pv_relfactor(P, &r);
    if (r.n != 1) pv_fail(P, &pos, "expected a float, found a %s", r.n == 5 ? "colour" : "vector");
    return r.v[0];
}

void pv_vector(pv_parser *P, double v[3])
{
    pv_val r;
    pv_pos pos;
    pv_next(P);
    pos = P->tok.pos;
    pv_unget(P);
    pv_relfactor(P, &r);
    if (r.n > 3) pv_fail(P, &pos, "expected a vector, found a %s", r.n == 5 ? "colour" : "4-component vector");
    pv_promote(&r, 3);
    v[0] = r.v[0]; v[1] = r.v[1]; v[2] = r.v[2];
}

double pv_len3(const double v[3]) { return sqrt(v[0] * v[0] + v[1] * v[1] + v[2] * v[2]); }

static void pv_factor(pv_parser *P, pv_val *r)
{
    int i, ok = P->ok_decl;
    pv_pos pos;
    pv_enter(P);
    pv_next(P);
    pos = P->tok.pos;
    r->n = 1;
    r->v[0] = 0;
    switch (P->tok.type) {
    case TK_NUM:
        r->v[0] = P->tok.num;
        break;
    case '+':
        pv_factor(P, r);
        break;
    case '-':
        pv_factor(P, r);
        for (i = 0; i < r->n; i++) r->v[i] = -r->v[i];
        break;
    case '!':
        pv_factor(P, r);
        for (i = 0; i < r->n; i++) r->v[i] = pv_ftrue(r->v[i]) ? 0 : 1;
        break;
    case '(':
        P->ok_decl = 0;
        pv_express(P, r);
        pv_expect(P, ')');
        P->ok_decl = ok;
        break;
    case '<':
        P->ok_decl = 0;
        r->v[0] = pv_float(P); pv_comma(P);
        r->v[1] = pv_float(P); pv_comma(P);
        r->n = 2;
        while (r->n < 5) {
            pv_next(P);
            pv_unget(P);
            if (!pv_starts_expr(P, &P->tok)) break;
            r->v[r->n++] = pv_float(P);
            if (r->n < 5) pv_comma(P);
        }
        pv_next(P);
        if (P->tok.type != '>') pv_expected(P, r->n < 5 ? "',' or '>'" : "'>'");
        P->ok_decl = ok;
        break;
    case TK_IDENT: {
        pv_sym *e = pv_tok_sym(P, &P->tok);
        if (e && e->type == S_NUM) { *r = e->num; break; }
        if (e && e->type == S_FUNCTION) { pv_fn_call_expr(P, (const pv_fn *)e->ptr, r); break; }
        if (e && e->type == S_SPLINE) { pv_spline_call(P, (const pv_spline *)e->ptr, r); break; }
        if (e && e->type == S_DEFERRED) pv_unusable(P, &pos, e);
        pv_expected(P, "a numeric expression");
    }
    case TK_KW: {
        const pv_func *f = pv_func_find(P->tok.kw);
        if (f) { pv_call(P, f, &pos, r); break; }
        switch (P->tok.kw) {
        case K_trace: pv_trace_call(P, r); break;
        case K_min_extent: case K_max_extent: pv_extent_call(P, r); break;
        case K_inside: pv_inside_call(P, r); break;
        case K_x: r->n = 3; r->v[0] = 1; r->v[1] = 0; r->v[2] = 0; break;
        case K_y: r->n = 3; r->v[0] = 0; r->v[1] = 1; r->v[2] = 0; break;
        case K_z: r->n = 3; r->v[0] = 0; r->v[1] = 0; r->v[2] = 1; break;
        case K_t: r->n = 4; r->v[0] = r->v[1] = r->v[2] = 0; r->v[3] = 1; break;
        case K_u: r->n = 2; r->v[0] = 1; r->v[1] = 0; break;
        case K_v: r->n = 2; r->v[0] = 0; r->v[1] = 1; break;
        case K_pi: r->v[0] = PV_PI; break;
        case K_true: case K_yes: case K_on: r->v[0] = 1; break;
        case K_false: case K_no: case K_off: r->v[0] = 0; break;
        case K_version: r->v[0] = P->version; break;
        case K_image_width: r->v[0] = P->opt.image_width; break;
        case K_image_height: r->v[0] = P->opt.image_height; break;
        case K_clock: r->v[0] = P->opt.clock; break;
        case K_clock_on: r->v[0] = P->opt.clock_on; break;
        case K_clock_delta: r->v[0] = P->opt.clock_delta; break;
        case K_frame_number: r->v[0] = P->opt.frame_number; break;
        case K_initial_clock: r->v[0] = P->opt.initial_clock; break;
        case K_final_clock: r->v[0] = P->opt.final_clock; break;
        case K_initial_frame: r->v[0] = P->opt.initial_frame; break;
        case K_final_frame: r->v[0] = P->opt.final_frame; break;
        default:
            pv_expected(P, "a numeric expression");
        }
        break;
    }
    default:
        pv_expected(P, "a numeric expression");
    }
    /* postfix: v.x, c.red, ... */
    if (pv_is(P, '.')) {
        int k = -1;
        pv_next(P);
        if (P->tok.type == TK_KW) {
            switch (P->tok.kw) {
            case K_x: case K_u: case K_red: k = 0; break;
            case K_y: case K_v: case K_green: k = 1; break;
            case K_z: case K_blue: k = 2; break;
            case K_t: case K_filter: k = 3; break;
            case K_transmit: k = 4; break;
            case K_gray:
                pv_promote(r, 3);
                r->v[0] = 0.297 * r->v[0] + 0.589 * r->v[1] + 0.114 * r->v[2];
                r->n = 1;
                pv_leave(P);
                return;
            }
        }
        if (k < 0) pv_expected(P, "x, y, z, t, u, v, red, green, blue, filter, transmit or gray");
        if (k >= r->n) pv_fail(P, &P->tok.pos, "'.%s' of a value with %d component%s", pv_kw_name(P->tok.kw), r->n, r->n == 1 ? "" : "s");
        r->v[0] = r->v[k];
        r->n = 1;
    }
    pv_leave(P);
}

static void pv_term(pv_parser *P, pv_val *r)
{
    pv_factor(P, r);
    for (;;) {
        pv_val b;
        int i, op;
        pv_pos pos;
        pv_next(P);
        op = P->tok.type;
        pos = P->tok.pos;
        if (op != '*' && op != '/') { pv_unget(P); return; }
        pv_factor(P, &b);
        pv_match(r, &b);
        for (i = 0; i < r->n; i++) {
            if (op == '*') r->v[i] *= b.v[i];
            else if (b.v[i] == 0) pv_fail(P, &pos, "division by zero");
            else r->v[i] /= b.v[i];
        }
    }
}

void pv_relfactor(pv_parser *P, pv_val *r)
{
    pv_term(P, r);
    for (;;) {
        pv_val b;
        int i, op;
        pv_next(P);
        op = P->tok.type;
        if (op != '+' && op != '-') { pv_unget(P); return; }
        pv_term(P, &b);
        pv_match(r, &b);
        for (i = 0; i < r->n; i++) r->v[i] = op == '+' ? r->v[i] + b.v[i] : r->v[i] - b.v[i];
    }
}

int pv_is_compare(int op)
{
    return op == '<' || op == '>' || op == '=' || op == TK_LE || op == TK_GE || op == TK_NE;
}

/* "a" < "b" and kin: one comparison of two strings, by their bytes; a is read, the
   operator is next */
void pv_string_compare(pv_parser *P, char *a, pv_val *r)
{
    char *b;
    int op, c;
    pv_next(P);
    op = P->tok.type;
    if (!pv_is_compare(op)) pv_expected(P, "a comparison of strings (< <= = != >= >)");
    b = pv_string(P);
    c = strcmp(a, b);
    r->n = 1;
    r->v[0] = op == '<' ? c < 0 : op == '>' ? c > 0 : op == '=' ? c == 0 : op == TK_NE ? c != 0
            : op == TK_LE ? c <= 0 : c >= 0;
    pv_free(P, a);
    pv_free(P, b);
}

static void pv_relterm(pv_parser *P, pv_val *r)
{
    pv_next(P);
    pv_unget(P);
    if (pv_starts_string(P, &P->tok)) { pv_string_compare(P, pv_string(P), r); return; }
    pv_relfactor(P, r);
    for (;;) {
        pv_val b;
        int i, op;
        pv_next(P);
        op = P->tok.type;
        if (op != '<' && op != '>' && op != '=' && op != TK_LE && op != TK_GE && op != TK_NE) {
            pv_unget(P);
            return;
        }
        pv_relfactor(P, &b);
        pv_match(r, &b);
        for (i = 0; i < r->n; i++) {
            double x = r->v[i], y = b.v[i];
            int eq = !pv_ftrue(x - y);
            r->v[i] = op == '<' ? x < y : op == '>' ? x > y : op == '=' ? eq : op == TK_NE ? !eq
                    : op == TK_LE ? (x <= y || eq) : (x >= y || eq);
        }
    }
}

static void pv_logical(pv_parser *P, pv_val *r)
{
    pv_relterm(P, r);
    for (;;) {
        pv_val b;
        int i, op;
        pv_next(P);
        op = P->tok.type;
        if (op != '&' && op != '|') { pv_unget(P); return; }
        pv_relterm(P, &b);
        pv_match(r, &b);
        for (i = 0; i < r->n; i++)
            r->v[i] = op == '&' ? (pv_ftrue(r->v[i]) && pv_ftrue(b.v[i])) : (pv_ftrue(r->v[i]) || pv_ftrue(b.v[i]));
    }
}

void pv_express(pv_parser *P, pv_val *r)
{
    pv_pos pos;
    pv_next(P);
    pos = P->tok.pos;
    pv_unget(P);
    pv_logical(P, r);
    if (pv_is(P, '?')) {
        pv_val a, b;
        if (r->n != 1) pv_fail(P, &pos, "the condition of '?' must be a float");
        pv_express(P, &a);
        pv_expect(P, ':');
        pv_express(P, &b);
        *r = pv_ftrue(r->v[0]) ? a : b;
    }
}

/* ---- built-in functions ---- */
/* A function's arguments, one letter each, between '(' and ')':
     e  a float, a whole expression (also ?: and comparisons): the one argument of abs() ...
     f  a float, v  a vector: sums of products, as a vector's components are read
     n  a name: 1 if it is a keyword or a declared identifier, else 0
     s  a string (at most two)    a  an array identifier
     |  the arguments after it are optional, each after a ','
     *  the argument before it again, any number of times, each after a ','
   Commas between the required arguments may be left out, as POV-Ray allows. */
typedef struct pv_args {
    pv_parser *P;
    pv_pos at;                     /* the function's name, for errors */
    const pv_val *a;               /* a float is a[i].v[0], a vector a[i].v[0..2] */
    size_t n;
    const char *s[2];              /* the string arguments (s), in order */
    pv_array *arr;                 /* the array argument (a) */
} pv_args;

struct pv_func {
    int kw;
    const char *args;
    double (*f)(double);           /* args "e": the value */
    void (*call)(const pv_args *A, pv_val *r);   /* the others: r is 0, a float */
};

static void pv_rotate_vec(double v[3], const double deg[3]);
static int pv_int(double x);
static void pv_axis_rotate(double v[3], const double axis[3], double deg);

/* POV-Ray's int() and div() convert to a 32-bit int: out of its range, and NaN, they give
   x86's "integer indefinite", INT_MIN */
static double pv_fn_int(double x)
{
    return x >= -2147483648.0 && x < 2147483648.0 ? trunc(x) : -2147483648.0;
}

static double pv_fn_degrees(double x) { return x * (180 / PV_PI); }
static double pv_fn_radians(double x) { return x * (PV_PI / 180); }
static double pv_fn_sqr(double x) { return x * x; }

static void pv_fn_atan2(const pv_args *A, pv_val *r) { r->v[0] = atan2(A->a[0].v[0], A->a[1].v[0]); }
static void pv_fn_pow(const pv_args *A, pv_val *r) { r->v[0] = pow(A->a[0].v[0], A->a[1].v[0]); }

static void pv_fn_mod(const pv_args *A, pv_val *r)
{
    if (A->a[1].v[0] == 0) pv_fail(A->P, &A->at, "mod by zero");
    r->v[0] = fmod(A->a[0].v[0], A->a[1].v[0]);
}

static void pv_fn_div(const pv_args *A, pv_val *r)
{
    if (A->a[1].v[0] == 0) pv_fail(A->P, &A->at, "div by zero");
    r->v[0] = pv_fn_int(A->a[0].v[0] / A->a[1].v[0]);
}

static void pv_fn_min(const pv_args *A, pv_val *r)
{
    size_t i;
    r->v[0] = A->a[0].v[0];
    for (i = 1; i < A->n; i++)
        if (A->a[i].v[0] < r->v[0]) r->v[0] = A->a[i].v[0];
}

static void pv_fn_max(const pv_args *A, pv_val *r)
{
    size_t i;
    r->v[0] = A->a[0].v[0];
    for (i = 1; i < A->n; i++)
        if (A->a[i].v[0] > r->v[0]) r->v[0] = A->a[i].v[0];
}

/* select(A, B, C): B if A < 0, else C; select(A, B, C, D): B, C or D as A is < 0, 0, > 0 */
static void pv_fn_select(const pv_args *A, pv_val *r)
{
    double k = A->a[0].v[0];
    if (A->n == 4) r->v[0] = k < 0 ? A->a[1].v[0] : k == 0 ? A->a[2].v[0] : A->a[3].v[0];
    else r->v[0] = k < 0 ? A->a[1].v[0] : A->a[2].v[0];
}

static void pv_fn_vdot(const pv_args *A, pv_val *r)
{
    const double *a = A->a[0].v, *b = A->a[1].v;
    r->v[0] = a[0] * b[0] + a[1] * b[1] + a[2] * b[2];
}

static void pv_fn_vcross(const pv_args *A, pv_val *r)
{
    const double *a = A->a[0].v, *b = A->a[1].v;
    r->n = 3;
    r->v[0] = a[1] * b[2] - a[2] * b[1];
    r->v[1] = a[2] * b[0] - a[0] * b[2];
    r->v[2] = a[0] * b[1] - a[1] * b[0];
}

static void pv_fn_vrotate(const pv_args *A, pv_val *r)
{
    r->n = 3;
    memcpy(r->v, A->a[0].v, 3 * sizeof(double));
    pv_rotate_vec(r->v, A->a[1].v);
}

static void pv_fn_vaxis_rotate(const pv_args *A, pv_val *r)
{
    if (pv_len3(A->a[1].v) == 0) pv_fail(A->P, &A->at, "vaxis_rotate about a zero axis");
    r->n = 3;
    memcpy(r->v, A->a[0].v, 3 * sizeof(double));
    pv_axis_rotate(r->v, A->a[1].v, A->a[2].v[0]);
}

static void pv_fn_vlength(const pv_args *A, pv_val *r) { r->v[0] = pv_len3(A->a[0].v); }

static void pv_fn_vnormalize(const pv_args *A, pv_val *r)
{
    const double *a = A->a[0].v;
    double l = pv_len3(a);
    if (l == 0) pv_fail(A->P, &A->at, "vnormalize of a zero vector");
    r->n = 3;
    r->v[0] = a[0] / l; r->v[1] = a[1] / l; r->v[2] = a[2] / l;
}

/* vturbulence(Lambda, Omega, Octaves, P): the vector turbulence at P that the turbulence warp
   adds, with lambda and omega in single precision as in every other turbulence */
static void pv_fn_vturbulence(const pv_args *A, pv_val *r)
{
    pov_turbulence t = pov_turbulence_default();
    pov_vec3 p, d;
    t.lambda = (float)A->a[0].v[0];
    t.omega = (float)A->a[1].v[0];
    t.octaves = pv_int(A->a[2].v[0]);
    p.x = A->a[3].v[0]; p.y = A->a[3].v[1]; p.z = A->a[3].v[2];
    d = pov_dturbulence(&pv_pattern_tables(A->P)->noise, p, &t);
    r->n = 3;
    r->v[0] = d.x; r->v[1] = d.y; r->v[2] = d.z;
}

static void pv_fn_defined(const pv_args *A, pv_val *r) { r->v[0] = A->a[0].v[0]; }

/* C's (int) cast, which POV-Ray applies to many arguments; out of range: INT_MIN, as x86
   gives it (POV-Ray's seed(1e10) is seed(-2147483648)) */
static int pv_int(double x)
{
    return x > -2147483649.0 && x < 2147483648.0 ? (int)x : (-2147483647 - 1);
}

/* POV-Ray's generator: a 32-bit LCG per seed() call; rand(i) advances stream i */
static void pv_fn_seed(const pv_args *A, pv_val *r)
{
    pv_parser *P = A->P;
    pv_grow(P, (void **)&P->rs, &P->crs, P->nrs + 1, sizeof *P->rs);
    P->rs[P->nrs] = (uint32_t)pv_int(A->a[0].v[0]);
    r->v[0] = (double)P->nrs++;
}

static void pv_fn_rand(const pv_args *A, pv_val *r)
{
    pv_parser *P = A->P;
    int i = pv_int(A->a[0].v[0]);
    uint32_t s;
    if (i < 0 || (size_t)i >= P->nrs) pv_fail(P, &A->at, "Illegal random number generator (%d; %lu seed() calls so far)", i, (unsigned long)P->nrs);
    s = P->rs[i] = P->rs[i] * 1812433253u + 12345u;
    r->v[0] = (double)s / 4294967295.0;
}

static void pv_fn_bitwise_and(const pv_args *A, pv_val *r)
{
    size_t i;
    int v = pv_int(A->a[0].v[0]);
    for (i = 1; i < A->n; i++) v &= pv_int(A->a[i].v[0]);
    r->v[0] = v;
}

static void pv_fn_bitwise_or(const pv_args *A, pv_val *r)
{
    size_t i;
    int v = pv_int(A->a[0].v[0]);
    for (i = 1; i < A->n; i++) v |= pv_int(A->a[i].v[0]);
    r->v[0] = v;
}

static void pv_fn_bitwise_xor(const pv_args *A, pv_val *r)
{
    size_t i;
    int v = pv_int(A->a[0].v[0]);
    for (i = 1; i < A->n; i++) v ^= pv_int(A->a[i].v[0]);
    r->v[0] = v;
}

/* the difference of the first bytes that differ, as POV-Ray's strcmp */
static void pv_fn_strcmp(const pv_args *A, pv_val *r)
{
    const unsigned char *a = (const unsigned char *)A->s[0], *b = (const unsigned char *)A->s[1];
    while (*a && *a == *b) { a++; b++; }
    r->v[0] = (double)*a - (double)*b;
}

static void pv_fn_strlen(const pv_args *A, pv_val *r) { r->v[0] = (double)strlen(A->s[0]); }
static void pv_fn_asc(const pv_args *A, pv_val *r) { r->v[0] = (unsigned char)A->s[0][0]; }
static void pv_fn_val(const pv_args *A, pv_val *r) { r->v[0] = atof(A->s[0]); }

static void pv_fn_file_exists(const pv_args *A, pv_val *r)
{
    pv_parser *P = A->P;
    const char *name = A->s[0];
    char path[4096];
    int i;
    FILE *f;
    r->v[0] = 0;
    if (!*name) return;
    for (i = -1; i < (P->opt.library_paths ? P->opt.library_path_count : 1); i++) {
        const char *dir = i < 0 ? P->main_dir : P->opt.library_paths ? P->opt.library_paths[i]
                                                                     : "/usr/share/povray-3.7/include";
        if (!dir) continue;
        if (name[0] == '/') snprintf(path, sizeof path, "%s", name);
        else if ((size_t)snprintf(path, sizeof path, "%s/%s", dir, name) >= sizeof path) continue;
        f = fopen(path, "rb");
        if (f) { fclose(f); r->v[0] = 1; return; }
    }
}

static void pv_fn_dimensions(const pv_args *A, pv_val *r) { r->v[0] = A->arr->ndim; }

static void pv_fn_dimension_size(const pv_args *A, pv_val *r)
{
    int d = pv_int(A->a[1].v[0]);
    r->v[0] = d >= 1 && d <= A->arr->ndim ? A->arr->dim[d - 1] : 0;
}

static const pv_func pv_funcs[] = {
    { K_abs, "e", fabs, NULL },
    { K_acos, "e", acos, NULL },
    { K_acosh, "e", acosh, NULL },
    { K_asin, "e", asin, NULL },
    { K_asinh, "e", asinh, NULL },
    { K_atan, "e", atan, NULL },
    { K_atanh, "e", atanh, NULL },
    { K_ceil, "e", ceil, NULL },
    { K_cos, "e", cos, NULL },
    { K_cosh, "e", cosh, NULL },
    { K_degrees, "e", pv_fn_degrees, NULL },
    { K_exp, "e", exp, NULL },
    { K_floor, "e", floor, NULL },
    { K_int, "e", pv_fn_int, NULL },
    { K_ln, "e", log, NULL },
    { K_log, "e", log10, NULL },
    { K_radians, "e", pv_fn_radians, NULL },
    { K_sin, "e", sin, NULL },
    { K_sinh, "e", sinh, NULL },
    { K_sqr, "e", pv_fn_sqr, NULL },
    { K_sqrt, "e", sqrt, NULL },
    { K_tan, "e", tan, NULL },
    { K_tanh, "e", tanh, NULL },
    { K_atan2, "ff", NULL, pv_fn_atan2 },
    { K_div, "ff", NULL, pv_fn_div },
    { K_mod, "ff", NULL, pv_fn_mod },
    { K_pow, "ff", NULL, pv_fn_pow },
    { K_max, "f*", NULL, pv_fn_max },
    { K_min, "f*", NULL, pv_fn_min },
    { K_select, "fff|f", NULL, pv_fn_select },
    { K_vaxis_rotate, "vvf", NULL, pv_fn_vaxis_rotate },
    { K_vcross, "vv", NULL, pv_fn_vcross },
    { K_vdot, "vv", NULL, pv_fn_vdot },
    { K_vlength, "v", NULL, pv_fn_vlength },
    { K_vnormalize, "v", NULL, pv_fn_vnormalize },
    { K_vrotate, "vv", NULL, pv_fn_vrotate },
    { K_vturbulence, "fffv", NULL, pv_fn_vturbulence },
    { K_defined, "n", NULL, pv_fn_defined },
    { K_seed, "e", NULL, pv_fn_seed },
    { K_rand, "e", NULL, pv_fn_rand },
    { K_bitwise_and, "ff*", NULL, pv_fn_bitwise_and },
    { K_bitwise_or, "ff*", NULL, pv_fn_bitwise_or },
    { K_bitwise_xor, "ff*", NULL, pv_fn_bitwise_xor },
    { K_strcmp, "ss", NULL, pv_fn_strcmp },
    { K_strlen, "s", NULL, pv_fn_strlen },
    { K_asc, "s", NULL, pv_fn_asc },
    { K_val, "s", NULL, pv_fn_val },
    { K_file_exists, "s", NULL, pv_fn_file_exists },
    { K_dimensions, "a", NULL, pv_fn_dimensions },
    { K_dimension_size, "af", NULL, pv_fn_dimension_size },
};

/* '(' and an object identifier, the first argument of trace() and inside(); *at its place */
pv_node *pv_object_argument(pv_parser *P, pv_pos *at)
{
    pv_sym *e;
    pv_expect(P, '(');
    pv_next(P);
    *at = P->tok.pos;
    e = P->tok.type == TK_IDENT ? pv_tok_sym(P, &P->tok) : NULL;
    if (e && e->type == S_DEFERRED) pv_unusable(P, at, e);
    if (!e || e->type != S_OBJECT) pv_expected(P, "an object identifier");
    return (pv_node *)e->ptr;
}

/* trace(Object, Start, Direction [, Normal]): the first hit of the ray with the object, and
   its normal into the identifier Normal; no hit: <0, 0, 0> and a normal of <0, 0, 0> */
static void pv_trace_call(pv_parser *P, pv_val *r)
{
    pv_node *obj;
    pv_pos at;
    double o[3], d[3], p[3], n[3];
    int i;
    obj = pv_object_argument(P, &at);
    pv_comma(P);
    pv_vector(P, o);
    pv_comma(P);
    pv_vector(P, d);
    if (!pv_trace_object(P, obj, o, d, p, n))
        for (i = 0; i < 3; i++) p[i] = n[i] = 0;
    if (pv_is(P, ',')) {
        pv_sym *e;
        P->no_expand = 1;
        pv_next(P);
        P->no_expand = 0;
        if (P->tok.type != TK_IDENT || P->tok.sym) pv_expected(P, "an identifier for the normal");
        /* as #declare: the innermost visible one, else a new global */
        e = pv_sym_find(P, P->tok.s, P->tok.len);
        if (!e) e = pv_sym_define(P, P->tok.s, P->tok.len, 0);
        while (e->ref) e = e->ref;
        e->type = S_NUM;
        e->ptr = NULL;
        e->num.n = 3;
        for (i = 0; i < 3; i++) e->num.v[i] = n[i];
    }
    pv_expect(P, ')');
    r->n = 3;
    for (i = 0; i < 3; i++) r->v[i] = p[i];
}

static const pv_func *pv_func_find(int kw)
{
    size_t i;
    for (i = 0; i < sizeof pv_funcs / sizeof *pv_funcs; i++)
        if (pv_funcs[i].kw == kw) return &pv_funcs[i];
    return NULL;
}

/* The rest of defined(NAME) and #ifdef (NAME): whether the next token is defined. */
int pv_name_defined(pv_parser *P)
{
    pv_sym *e;
    P->no_expand = 1;
    pv_next(P);
    P->no_expand = 0;
    e = P->tok.type == TK_IDENT ? pv_tok_sym(P, &P->tok) : NULL;
    if (P->tok.type == TK_IDENT) return e && e->type;
    if (P->tok.type != TK_KW) pv_expected(P, "an identifier");
    return 1;
}

/* One argument of kind k (a letter of pv_func.args); open: the '(' */
static void pv_arg(pv_parser *P, int k, const pv_pos *open, pv_val *a)
{
    a->n = 1;
    switch (k) {
    case 'e':
        pv_express(P, a);
        if (a->n != 1) pv_fail(P, open, "expected a float argument, found a vector");
        break;
    case 'f': a->v[0] = pv_float(P); break;
    case 'v': a->n = 3; pv_vector(P, a->v); break;
    case 'n': a->v[0] = pv_name_defined(P); break;
    }
}

/* f's arguments in parentheses, then its value into r (at: its name) */
static void pv_call(pv_parser *P, const pv_func *f, const pv_pos *at, pv_val *r)
{
    pv_val fixed[4], *a = fixed;
    size_t n = 0, cap = sizeof fixed / sizeof *fixed, ns = 0;
    const char *k;
    int optional = 0;
    pv_pos open;
    pv_args A;
    pv_expect(P, '(');
    open = P->tok.pos;
    memset(&A, 0, sizeof A);
    for (k = f->args; *k; k++) {
        int kind = *k;
        if (kind == '|') { optional = 1; continue; }
        if (kind == '*') {
            if (!pv_is(P, ',')) continue;
            kind = k[-1];
            k--;                       /* so that the '*' is read again */
        } else if (optional) {
            if (!pv_is(P, ',')) break;
        } else if (n) pv_comma(P);
        if (n == cap) {                /* many arguments to min() or max() */
            pv_val *more = (pv_val *)pv_alloc(P, 2 * cap * sizeof *more);
            memcpy(more, a, n * sizeof *a);
            if (a != fixed) pv_free(P, a);
            a = more;
            cap *= 2;
        }
        if (kind == 's') { A.s[ns++] = pv_string(P); a[n++].n = 1; continue; }
        if (kind == 'a') { A.arr = pv_array_arg(P); a[n++].n = 1; continue; }
        pv_arg(P, kind, &open, &a[n++]);
    }
    pv_expect(P, ')');
    if (f->f) r->v[0] = f->f(a[0].v[0]);
    else {
        A.P = P;
        A.at = *at;
        A.a = a;
        A.n = n;
        f->call(&A, r);
    }
    if (a != fixed) pv_free(P, a);
}

/* ---- strings ---- */
int pv_starts_string(pv_parser *P, const pv_tok *t)
{
    if (t->type == TK_STR) return 1;
    if (t->type == TK_IDENT) {
        pv_sym *e = pv_tok_sym(P, t);
        return e && e->type == S_STR;
    }
    if (t->type != TK_KW) return 0;
    switch (t->kw) {
    case K_concat: case K_str: case K_vstr: case K_chr: case K_substr: case K_strupr: case K_strlwr:
        return 1;
    }
    return 0;
}

/* POV-Ray's str() and vstr() format: printf's %f with width |w| (zero-padded if w < 0) and
   precision p (none if p < 0); str() goes to %g when %f is 255 characters or more */
static char *pv_format(pv_parser *P, double v, int w, int p, int g_fallback)
{
    char fmt[40], *o = fmt, *buf;
    int n;
    *o++ = '%';
    if (w < 0) o += sprintf(o, "0%d", w == (-2147483647 - 1) ? 2147483647 : -w);
    else if (w > 0) o += sprintf(o, "%d", w);
    if (p >= 0) o += sprintf(o, ".%d", p);
    o[0] = 'f'; o[1] = 0;
    n = snprintf(NULL, 0, fmt, v);
    if (n >= 255 && g_fallback) {
        o[0] = 'g';
        n = snprintf(NULL, 0, fmt, v);
        if (n < 0 || n >= 255) return pv_strndup(P, "<invalid>", 9);
    }
    if (n < 0 || n > PV_MAX_STRING) pv_fail(P, &P->tok.pos, "str() or vstr() result longer than %d characters", PV_MAX_STRING);
    buf = (char *)pv_alloc(P, (size_t)n + 1);
    snprintf(buf, (size_t)n + 1, fmt, v);
    return buf;
}

static int pv_int_arg(pv_parser *P)
{
    double x = pv_float(P);
    return x > -2147483649.0 && x < 2147483648.0 ? (int)x : (-2147483647 - 1);
}

static char *pv_cat(pv_parser *P, char *acc, const char *s)
{
    size_t a = strlen(acc), b = strlen(s);
    if (a + b > PV_MAX_STRING) pv_fail(P, &P->tok.pos, "string longer than %d characters", PV_MAX_STRING);
    acc = (char *)pv_realloc(P, acc, a + b + 1);
    memcpy(acc + a, s, b + 1);
    return acc;
}

/* the string functions, after their name */
static char *pv_string_fn(pv_parser *P, int kw)
{
    pv_pos at = P->tok.pos;
    char *r;
    pv_expect(P, '(');
    switch (kw) {
    case K_concat:
        r = pv_strndup(P, "", 0);
        do {
            char *s = pv_string(P);
            r = pv_cat(P, r, s);
            pv_free(P, s);
        } while (pv_is(P, ','));
        break;
    case K_str: {
        double v = pv_float(P);
        int w, p;
        pv_comma(P);
        w = pv_int_arg(P);
        pv_comma(P);
        p = pv_int_arg(P);
        r = pv_format(P, v, w, p, 1);
        break;
    }
    case K_vstr: {
        pv_val v;
        int n, w, p, i;
        char *sep;
        n = pv_int_arg(P);
        n = n < 2 ? 2 : n > 5 ? 5 : n;
        pv_comma(P);
        pv_relfactor(P, &v);
        for (i = v.n; i < 5; i++) v.v[i] = 0;   /* a float is not spread over the components */
        pv_comma(P);
        sep = pv_string(P);
        pv_comma(P);
        w = pv_int_arg(P);
        pv_comma(P);
        p = pv_int_arg(P);
        r = pv_strndup(P, "", 0);
        for (i = 0; i < n; i++) {
            char *c = pv_format(P, v.v[i], w, p, 0);
            if (i) r = pv_cat(P, r, sep);
            r = pv_cat(P, r, c);
            pv_free(P, c);
        }
        break;
    }
    case K_chr: {
        int c = pv_int_arg(P);
        char b[4];
        if (c < 1 || c > 0xffff) pv_fail(P, &at, "chr(%d): the code must be from 1 to 65535", c);
        if (c < 0x80) { b[0] = (char)c; b[1] = 0; }
        else if (c < 0x800) { b[0] = (char)(0xc0 | c >> 6); b[1] = (char)(0x80 | (c & 63)); b[2] = 0; }
        else { b[0] = (char)(0xe0 | c >> 12); b[1] = (char)(0x80 | (c >> 6 & 63)); b[2] = (char)(0x80 | (c & 63)); b[3] = 0; }
        r = pv_strndup(P, b, strlen(b));
        break;
    }
    case K_substr: {
        char *s = pv_string(P);
        int p, l;
        pv_comma(P);
        p = pv_int_arg(P);
        pv_comma(P);
        l = pv_int_arg(P);
        if (p < 1 || l < 0 || (size_t)p - 1 + (size_t)l > strlen(s))
            pv_fail(P, &at, "Illegal params in substr (position %d, length %d of a string of %lu)", p, l, (unsigned long)strlen(s));
        r = pv_strndup(P, s + p - 1, (size_t)l);
        pv_free(P, s);
        break;
    }
    default: {                         /* strupr, strlwr */
        char *o;
        r = pv_string(P);
        for (o = r; *o; o++) {
            if (kw == K_strupr && *o >= 'a' && *o <= 'z') *o = (char)(*o - 32);
            if (kw == K_strlwr && *o >= 'A' && *o <= 'Z') *o = (char)(*o + 32);
        }
    }
    }
    pv_expect(P, ')');
    return r;
}

char *pv_string(pv_parser *P)
{
    pv_next(P);
    if (P->tok.type == TK_STR) {
        const char *s = P->tok.s + 1, *e = P->tok.s + P->tok.len - 1;
        if (P->charset_sys)
            pv_fail(P, &P->tok.pos, "a string under global_settings { charset sys }: POV-Ray 3.7 cannot convert the system's text format (use charset ascii or utf8)");
        char *d = (char *)pv_alloc(P, P->tok.len), *o = d;
        while (s < e) {
            if (*s == '\\' && s + 1 < e) {
                s++;
                switch (*s) {
                case 'n': *o++ = '\n'; break;
                case 't': *o++ = '\t'; break;
                case 'r': *o++ = '\r'; break;
                case 'a': *o++ = '\a'; break;
                case 'b': *o++ = '\b'; break;
                case 'f': *o++ = '\f'; break;
                case 'v': *o++ = '\v'; break;
                case '0': *o++ = '\0'; break;
                default: *o++ = *s; break;
                }
                s++;
            } else *o++ = *s++;
        }
        *o = 0;
        return d;
    }
    if (P->tok.type == TK_IDENT) {
        pv_sym *e = pv_tok_sym(P, &P->tok);
        if (e && e->type == S_STR) return pv_strndup(P, (const char *)e->ptr, strlen((const char *)e->ptr));
    }
    if (pv_starts_string(P, &P->tok) && P->tok.type == TK_KW) return pv_string_fn(P, P->tok.kw);
    pv_expected(P, "a string");
}

/* ---- transforms ---- */
void pv_identity(pv_mat m)
{
    int i, j;
    for (i = 0; i < 3; i++)
        for (j = 0; j < 4; j++) m[i][j] = i == j;
}

/* r = a after b (r may be a or b) */
void pv_compose(pv_mat r, pv_mat a, pv_mat b)
{
    pv_mat t;
    int i, j;
    for (i = 0; i < 3; i++) {
        for (j = 0; j < 4; j++)
            t[i][j] = a[i][0] * b[0][j] + a[i][1] * b[1][j] + a[i][2] * b[2][j] + (j == 3 ? a[i][3] : 0);
    }
    memcpy(r, t, sizeof t);
}

void pv_xform_point(pv_mat m, const double p[3], double o[3])
{
    double t[3];
    int i;
    for (i = 0; i < 3; i++) t[i] = m[i][0] * p[0] + m[i][1] * p[1] + m[i][2] * p[2] + m[i][3];
    memcpy(o, t, sizeof t);
}

void pv_xform_dir(pv_mat m, const double p[3], double o[3])
{
    double t[3];
    int i;
    for (i = 0; i < 3; i++) t[i] = m[i][0] * p[0] + m[i][1] * p[1] + m[i][2] * p[2];
    memcpy(o, t, sizeof t);
}

static double pv_det3(pv_mat m)
{
    return m[0][0] * (m[1][1] * m[2][2] - m[1][2] * m[2][1]) -
           m[0][1] * (m[1][0] * m[2][2] - m[1][2] * m[2][0]) +
           m[0][2] * (m[1][0] * m[2][1] - m[1][1] * m[2][0]);
}

/* The inverse; 0 if m is singular. */
int pv_invert(pv_mat r, pv_mat m)
{
    pv_mat t;
    double d = pv_det3(m);
    int i;
    if (!(fabs(d) > 0) || !isfinite(d)) return 0;
    t[0][0] = (m[1][1] * m[2][2] - m[1][2] * m[2][1]) / d;
    t[0][1] = (m[0][2] * m[2][1] - m[0][1] * m[2][2]) / d;
    t[0][2] = (m[0][1] * m[1][2] - m[0][2] * m[1][1]) / d;
    t[1][0] = (m[1][2] * m[2][0] - m[1][0] * m[2][2]) / d;
    t[1][1] = (m[0][0] * m[2][2] - m[0][2] * m[2][0]) / d;
    t[1][2] = (m[0][2] * m[1][0] - m[0][0] * m[1][2]) / d;
    t[2][0] = (m[1][0] * m[2][1] - m[1][1] * m[2][0]) / d;
    t[2][1] = (m[0][1] * m[2][0] - m[0][0] * m[2][1]) / d;
    t[2][2] = (m[0][0] * m[1][1] - m[0][1] * m[1][0]) / d;
    for (i = 0; i < 3; i++) t[i][3] = -(t[i][0] * m[0][3] + t[i][1] * m[1][3] + t[i][2] * m[2][3]);
    memcpy(r, t, sizeof t);
    return 1;
}

/* Normals go by the inverse transpose of the linear part. */
void pv_xform_normal(pv_mat inv, const double n[3], double o[3])
{
    double t[3];
    int i;
    for (i = 0; i < 3; i++) t[i] = inv[0][i] * n[0] + inv[1][i] * n[1] + inv[2][i] * n[2];
    memcpy(o, t, sizeof t);
}

/* rotate <a,b,c>: about x by a, then y by b, then z by c, in degrees; right-handed
   matrices (rotate z*90 takes +x to +y). */
void pv_rotation(pv_mat m, const double deg[3])
{
    int axis;
    pv_identity(m);
    for (axis = 0; axis < 3; axis++) {
        pv_mat r;
        double a = deg[axis] * (PV_PI / 180), c = cos(a), s = sin(a);
        int i = (axis + 1) % 3, j = (axis + 2) % 3;
        pv_identity(r);
        r[i][i] = c; r[i][j] = -s;
        r[j][i] = s; r[j][j] = c;
        pv_compose(m, r, m);
    }
}

static void pv_rotate_vec(double v[3], const double deg[3])
{
    pv_mat m;
    pv_rotation(m, deg);
    pv_xform_dir(m, v, v);
}

static void pv_axis_rotate(double v[3], const double axis[3], double deg)
{
    double l = pv_len3(axis), a[3], th = deg * (PV_PI / 180), c = cos(th), s = sin(th), d, x[3];
    int i;
    for (i = 0; i < 3; i++) a[i] = axis[i] / l;
    d = a[0] * v[0] + a[1] * v[1] + a[2] * v[2];
    x[0] = a[1] * v[2] - a[2] * v[1];
    x[1] = a[2] * v[0] - a[0] * v[2];
    x[2] = a[0] * v[1] - a[1] * v[0];
    for (i = 0; i < 3; i++) v[i] = v[i] * c + x[i] * s + a[i] * d * (1 - c);
}

static void pv_transform_block(pv_parser *P, pv_mat m, pv_mat inv);

/* After translate, rotate, scale, matrix or transform: the matrix of that operation and its
   inverse, as POV-Ray forms it: translate by -v, scale by 1/s, rotate by the transpose, a
   matrix inverted once, a transform block composed pair by pair. */
void pv_transform_pair(pv_parser *P, int kw, pv_mat m, pv_mat inv)
{
    double v[3];
    int i, j;
    pv_pos pos = P->tok.pos;
    pv_identity(m);
    pv_identity(inv);
    switch (kw) {
    case K_translate:
        pv_vector(P, v);
        for (i = 0; i < 3; i++) {
            m[i][3] = v[i];
            inv[i][3] = -v[i];
        }
        break;
    case K_rotate:
        pv_vector(P, v);
        pv_rotation(m, v);
        for (i = 0; i < 3; i++)
            for (j = 0; j < 3; j++) inv[i][j] = m[j][i];
        break;
    case K_scale:
        pv_vector(P, v);
        for (i = 0; i < 3; i++) {
            if (v[i] == 0) {           /* as POV-Ray: a zero scale becomes 1, with a warning */
                pv_warn(P, &pos, "scale by 0 in %c changed to 1", "xyz"[i]);
                v[i] = 1;
            }
            m[i][i] = v[i];
            inv[i][i] = 1 / v[i];
        }
        break;
    case K_matrix: {
        double a[12];
        pv_expect(P, '<');
        for (i = 0; i < 12; i++) {
            if (i) pv_comma(P);
            a[i] = pv_float(P);
        }
        pv_expect(P, '>');
        /* POV-Ray's rows: x' = a00 x + a10 y + a20 z + a30 */
        for (i = 0; i < 3; i++) {
            m[i][0] = a[i]; m[i][1] = a[3 + i]; m[i][2] = a[6 + i]; m[i][3] = a[9 + i];
        }
        if (pv_det3(m) == 0 || !pv_invert(inv, m)) pv_fail(P, &pos, "singular matrix");
        break;
    }
    case K_transform:
        pv_next(P);
        if (P->tok.type == TK_IDENT) {
            pv_sym *e = pv_tok_sym(P, &P->tok);
            if (e && e->type == S_TRANSFORM) {
                const pv_xf *x = (const pv_xf *)e->ptr;
                memcpy(m, x->m, sizeof(pv_mat));
                memcpy(inv, x->inv, sizeof(pv_mat));
                break;
            }
            pv_expected(P, "'{' or a transform identifier");
        }
        pv_unget(P);
        pv_transform_block(P, m, inv);
        break;
    }
    for (i = 0; i < 12; i++)
        if (!isfinite(m[i / 4][i % 4]) || !isfinite(inv[i / 4][i % 4]))
            pv_fail(P, &pos, "transform with a value that is not finite");
}

void pv_transform_op(pv_parser *P, int kw, pv_mat m)
{
    pv_mat inv;
    pv_transform_pair(P, kw, m, inv);
}

/* t after (m, inv): m = t m, inv = inv t^-1, the order POV-Ray composes a pair in */
void pv_compose_pair(pv_mat m, pv_mat inv, pv_mat t, pv_mat tinv)
{
    pv_compose(m, t, m);
    pv_compose(inv, inv, tinv);
}

/* pg's pattern space in texw's (NULL: the world); 0 if it is singular */
int pv_xf_of(const pv_xf *texw, const pv_pigment *pg, pv_xf *out)
{
    double d;
    int i;
    memcpy(out->m, pg->m, sizeof(pv_mat));
    memcpy(out->inv, pg->inv, sizeof(pv_mat));
    if (texw) pv_compose_pair(out->m, out->inv, (double (*)[4])texw->m, (double (*)[4])texw->inv);
    d = pv_det3(out->m);
    if (!(fabs(d) > 0) || !isfinite(d)) return 0;
    for (i = 0; i < 12; i++)
        if (!isfinite(out->inv[i / 4][i % 4])) return 0;
    return 1;
}

/* (m, m inverted once): for spaces whose steps are not kept */
int pv_xf_invert(pv_xf *out, pv_mat m)
{
    memcpy(out->m, m, sizeof(pv_mat));
    return pv_invert(out->inv, m);
}

int pv_is_transform_kw(int kw)
{
    return kw == K_translate || kw == K_rotate || kw == K_scale || kw == K_matrix || kw == K_transform;
}

/* transform { [ID] (translate|rotate|scale|matrix|transform|inverse)* } */
static void pv_transform_block(pv_parser *P, pv_mat m, pv_mat inv)
{
    int inverse = 0;
    pv_expect(P, '{');
    pv_enter(P);
    pv_identity(m);
    pv_identity(inv);
    for (;;) {
        pv_next(P);
        if (P->tok.type == '}') break;
        if (P->tok.type == TK_IDENT) {
            pv_sym *e = pv_tok_sym(P, &P->tok);
            if (e && e->type == S_TRANSFORM) {
                pv_xf *x = (pv_xf *)e->ptr;
                pv_compose_pair(m, inv, x->m, x->inv);
                continue;
            }
        }
        if (P->tok.type == TK_KW && pv_is_transform_kw(P->tok.kw)) {
            pv_mat t, tinv;
            pv_transform_pair(P, P->tok.kw, t, tinv);
            pv_compose_pair(m, inv, t, tinv);
            continue;
        }
        if (P->tok.type == TK_KW && P->tok.kw == K_inverse) { inverse = !inverse; continue; }
        pv_expected(P, "translate, rotate, scale, matrix, transform, inverse or '}'");
    }
    if (inverse) {                     /* the pair swapped, as POV-Ray inverts a transform */
        pv_mat t;
        memcpy(t, m, sizeof t);
        memcpy(m, inv, sizeof t);
        memcpy(inv, t, sizeof t);
    }
    pv_leave(P);
}

/* ---- colours ---- */
int pv_is_colour_kw(int kw)
{
    switch (kw) {
    case K_color: case K_colour: case K_rgb: case K_rgbf: case K_rgbt: case K_rgbft: case K_srgb:
    case K_srgbf: case K_srgbt: case K_srgbft: case K_red: case K_green: case K_blue: case K_filter:
    case K_transmit:
        return 1;
    }
    return 0;
}

int pv_starts_colour(pv_parser *P, const pv_tok *t)
{
    return (t->type == TK_KW && pv_is_colour_kw(t->kw)) || pv_starts_expr(P, t);
}

static double pv_srgb_decode(double v)
{
    double a = fabs(v), l = a <= 0.04045 ? a / 12.92 : pow((a + 0.055) / 1.055, 2.4);
    return v < 0 ? -l : l;
}

/* POV-Ray's colour: [color] then rgb/rgbf/rgbt/rgbft/srgb... <...> or an expression, then
   any of red/green/blue/filter/transmit F. A bare float fills every channel (all five with
   ft, else r, g, b); a shorter vector is padded with zeros. */
void pv_colour(pv_parser *P, double c[5], int ft)
{
    int started = 0, i;
    for (i = 0; i < 5; i++) c[i] = 0;
    pv_next(P);
    if (!(P->tok.type == TK_KW && (P->tok.kw == K_color || P->tok.kw == K_colour))) pv_unget(P);
    for (;;) {
        pv_val v;
        int n = 0, kw = 0;
        pv_next(P);
        if (P->tok.type == TK_KW) {
            kw = P->tok.kw;
            switch (kw) {
            case K_red: c[0] = pv_float(P); started = 1; continue;
            case K_green: c[1] = pv_float(P); started = 1; continue;
            case K_blue: c[2] = pv_float(P); started = 1; continue;
            case K_filter: c[3] = pv_float(P); started = 1; continue;
            case K_transmit: c[4] = pv_float(P); started = 1; continue;
            case K_rgb: case K_srgb: n = 3; break;
            case K_rgbf: case K_rgbt: case K_srgbf: case K_srgbt: n = 4; break;
            case K_rgbft: case K_srgbft: n = 5; break;
            }
        }
        if (n) {
            pv_pos pos = P->tok.pos;
            if (started) { pv_unget(P); return; }
            pv_express(P, &v);
            pv_promote(&v, n);
            for (i = 0; i < v.n && i < 5; i++) c[i] = v.v[i];
            if (kw == K_rgbt || kw == K_srgbt) { c[4] = c[3]; c[3] = 0; }
            if (kw == K_srgb || kw == K_srgbf || kw == K_srgbt || kw == K_srgbft) {
                if (!P->has_gamma) pv_fail(P, &pos, "srgb colours need assumed_gamma to be set before them");
                for (i = 0; i < 3; i++) c[i] = pow(pv_srgb_decode(c[i]), 1 / P->gamma);
            }
            started = 1;
            continue;
        }
        if (pv_starts_expr(P, &P->tok)) {
            if (started) { pv_unget(P); return; }
            pv_unget(P);
            pv_express(P, &v);
            pv_promote(&v, ft ? 5 : 3);
            for (i = 0; i < v.n && i < 5; i++) c[i] = v.v[i];
            started = 1;
            continue;
        }
        pv_unget(P);
        return;
    }
}

rt_color pv_rgb(const double c[5])
{
    return rt_rgb((float)c[0], (float)c[1], (float)c[2]);
}
