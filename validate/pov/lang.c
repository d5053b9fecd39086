/* lang.c - macros and arrays.

   A macro is text: a call reads the macro's body again, token by token, from its file's
   buffer (kept for the whole load), as a source of its own above the caller's, so that a
   body may hold a value, part of an object or whole statements, as in POV-Ray. The body's
   source has its own scope: its parameters and #local identifiers, dropped at its end.
   An argument that is exactly one defined identifier (or array element) is passed by
   reference, anything else by value, as POV-Ray does. */
#include "pv.h"

#include <string.h>

/* #macro NAME ( PARAM, ... ) BODY #end; the '#macro' has been read. */
void pv_macro_define(pv_parser *P, const pv_pos *at)
{
    pv_src *S;
    pv_macro *M = (pv_macro *)pv_zalloc(P, sizeof *M);
    pv_sym *e;
    pv_tok name, t;
    int cap = 0;
    pv_lex(P, &name);
    if (name.type == TK_KW)
        pv_fail(P, &name.pos, "'%s' is a reserved word and cannot be a macro's name", pv_kw_name(name.kw));
    if (name.type != TK_IDENT) { P->tok = name; pv_expected(P, "the name of the macro"); }
    pv_lex(P, &t);
    if (t.type != '(') { P->tok = t; pv_expected(P, "'(' after the macro's name"); }
    for (;;) {
        pv_lex(P, &t);
        if (t.type == ')' && M->nparams == 0) break;
        if (t.type != TK_IDENT) { P->tok = t; pv_expected(P, "the name of a parameter"); }
        if (M->nparams == cap) {
            cap = cap ? 2 * cap : 4;
            M->params = (char **)pv_realloc(P, M->params, (size_t)cap * sizeof *M->params);
            M->plen = (size_t *)pv_realloc(P, M->plen, (size_t)cap * sizeof *M->plen);
        }
        M->params[M->nparams] = pv_strndup(P, t.s, t.len);
        M->plen[M->nparams++] = t.len;
        pv_lex(P, &t);
        if (t.type == ')') break;
        if (t.type != ',') { P->tok = t; pv_expected(P, "',' or ')'"); }
    }
    S = P->src[P->nsrc - 1];
    M->file = S->name;
    M->dir = S->dir;
    M->start = S->p;
    M->line = S->line;
    M->line_start = S->line_start;
    pv_skip(P, 1, at, "#macro");
    M->end = P->tok.s;
    /* the body is read from this buffer at every call, after the file has ended too */
    {
        int i;
        for (i = P->nsrc - 1; i >= 0 && P->src[i]->macro; i--) {}
        if (i >= 0) P->src[i]->keep = 1;
    }
    e = pv_sym_define(P, name.s, name.len, 0);
    e->type = S_MACRO;
    e->ptr = M;
    e->ref = NULL;
}

/* One argument of a call into a: a reference (a->ref) or a value. Returns 0 at ')'. */
static int pv_macro_arg(pv_parser *P, pv_sym *a)
{
    pv_next(P);
    if (P->tok.type == ')' || P->tok.type == ',') { pv_unget(P); return 0; }
    if (P->tok.type == TK_IDENT) {
        pv_tok id = P->tok;
        pv_sym *e = pv_tok_sym(P, &id);
        pv_next(P);
        if (P->tok.type == ',' || P->tok.type == ')') {
            if (!e || !e->type)
                pv_fail(P, &id.pos, "Cannot pass uninitialized identifier '%.*s' as macro parameter", (int)id.len, id.s);
            pv_unget(P);
            if (e->type == S_MACRO) pv_fail(P, &id.pos, "a macro cannot be a macro's argument");
            a->ref = e;
            return 1;
        }
        /* an expression that starts with an identifier: read it again from there */
        if (P->raw_pending) pv_fail(P, &P->tok.pos, "macro argument not understood");
        P->raw = P->tok;
        P->raw_pending = 1;
        P->tok = id;
        P->ungot = 1;
    } else pv_unget(P);
    pv_rvalue(P, a);
    return 1;
}

static void pv_macro_call(pv_parser *P, pv_sym *m)
{
    pv_macro *M = (pv_macro *)m->ptr;
    pv_tok call = P->tok;
    pv_sym *args = NULL;
    pv_src *S;
    int i, n = 0;
    pv_next(P);
    if (P->tok.type != '(') pv_expected(P, "'(' after the macro's name");
    if (M->nparams) args = (pv_sym *)pv_zalloc(P, (size_t)M->nparams * sizeof *args);
    for (;;) {
        if (n == M->nparams) {
            pv_next(P);
            if (P->tok.type == ')') break;
            if (P->tok.type == ',' || pv_starts_expr(P, &P->tok) || P->tok.type == TK_IDENT)
                pv_fail(P, &P->tok.pos, "macro '%s' takes %d parameter%s, more are given", m->name,
                        M->nparams, M->nparams == 1 ? "" : "s");
            pv_expected(P, "')'");
        }
        if (n) {
            pv_next(P);
            if (P->tok.type == ')') pv_unget(P);
            else if (P->tok.type != ',') {
                /* POV-Ray reads on without the comma after an object (incdemo/shapes.pov) */
                if (args[n - 1].ref || args[n - 1].type != S_OBJECT) pv_expected(P, "',' or ')'");
                pv_unget(P);
            }
        }
        if (!pv_macro_arg(P, &args[n])) {
            pv_next(P);
            pv_fail(P, &P->tok.pos, "Expected %d parameters but only %d found (macro '%s')", M->nparams, n, m->name);
        }
        n++;
    }
    if (P->nmacro >= PV_MAX_MACRO)
        pv_fail(P, &call.pos, "macro calls nested more than %d deep (a recursion that does not end?)", PV_MAX_MACRO);
    S = (pv_src *)pv_zalloc(P, sizeof *S);
    S->p = M->start;
    S->end = M->end;
    S->line = M->line;
    S->line_start = M->line_start;
    S->name = M->file;
    S->dir = M->dir;
    S->macro = M;
    S->ok_decl = P->ok_decl;
    P->ok_decl = 1;
    P->src[P->nsrc++] = S;
    P->nmacro++;
    for (i = 0; i < n; i++) {
        pv_sym *e = pv_sym_define(P, M->params[i], M->plen[i], P->nsrc - 1);
        e->ref = args[i].ref;
        e->type = args[i].type;
        e->num = args[i].num;
        e->ptr = args[i].ptr;
    }
    if (args) pv_free(P, args);
}

/* Subscripts after an array's name, read when the name is: the element into P->tok.sym. */
static void pv_subscripts(pv_parser *P, pv_array *A)
{
    pv_tok id = P->tok;
    size_t idx = 0;
    int d;
    pv_lex(P, &P->raw);
    if (P->raw.type != '[') { P->raw_pending = 1; return; }
    for (d = 0; d < A->ndim; d++) {
        pv_pos pos;
        double v;
        if (d) pv_expect(P, '[');
        pv_next(P);
        pos = P->tok.pos;
        pv_unget(P);
        v = pv_float(P) + PV_EPS;     /* POV-Ray's (int)(s + EPSILON) */
        pv_expect(P, ']');
        if (!(v >= 0 && v < A->dim[d]))
            pv_fail(P, &pos, "Array subscript out of range (%g, '%.*s' has %d in dimension %d)",
                    v - PV_EPS, (int)id.len, id.s, A->dim[d], d + 1);
        idx = idx * (size_t)A->dim[d] + (size_t)v;
    }
    id.sym = &A->e[idx];
    id.arr = A;
    P->tok = id;
}

/* Called for every identifier token the parser gets: runs a macro call (returns 1: the
   body is read next), or resolves an array element. */
int pv_ident_hook(pv_parser *P)
{
    pv_sym *e;
    if (P->tok.sym) return 0;          /* read again after a look-ahead */
    e = pv_sym_find(P, P->tok.s, P->tok.len);
    if (!e) return 0;
    if (e->type == S_MACRO && !P->no_expand) { pv_macro_call(P, e); return 1; }
    if (e->type == S_ARRAY) pv_subscripts(P, (pv_array *)e->ptr);
    return 0;
}

static pv_array *pv_array_dup(pv_parser *P, const pv_array *A)
{
    pv_array *B = (pv_array *)pv_alloc(P, sizeof *B);
    size_t i;
    *B = *A;
    B->e = (pv_sym *)pv_zalloc(P, A->n * sizeof *B->e);
    for (i = 0; i < A->n; i++) pv_value_copy(P, &B->e[i], &A->e[i]);
    return B;
}

/* A value into another holder (an array is copied, as POV-Ray copies it). */
void pv_value_copy(pv_parser *P, pv_sym *to, const pv_sym *from)
{
    to->type = from->type;
    to->num = from->num;
    to->ptr = from->type == S_ARRAY ? pv_array_dup(P, (const pv_array *)from->ptr) : from->ptr;
}

static const char *pv_type_name(const pv_sym *v)
{
    static const char *const names[] = { "", "float", "string", "pigment", "finish",
        "texture", "interior", "material", "transform", "object", "macro", "color_map", "array",
        "sky_sphere", "normal", "camera", "file", "function", "spline", "deferred" };
    (void)sizeof(char[sizeof names / sizeof *names == S_DEFERRED + 1 ? 1 : -1]);   /* one name a kind */
    if (v->type == S_NUM) return v->num.n == 1 ? "float" : v->num.n == 5 ? "colour" : "vector";
    return names[v->type];
}

/* v into an array element that has held a value of another type: an error, as in POV-Ray. */
void pv_elem_check(pv_parser *P, const pv_pos *pos, const pv_array *A, const pv_sym *v)
{
    size_t i;
    for (i = 0; i < A->n; i++) {
        const pv_sym *o = &A->e[i];
        if (!o->type) continue;
        if (o->type != v->type || (o->type == S_NUM && (o->num.n == 1) != (v->num.n == 1)))
            pv_fail(P, pos, "Attempted to redefine %s identifier as %s identifier", pv_type_name(o), pv_type_name(v));
        return;
    }
}

/* The initialiser of dimension d at offset *k: { value, ... } or, nested, { {...}, ... }. */
static void pv_array_init(pv_parser *P, pv_array *A, int d, size_t *k)
{
    int i;
    pv_expect(P, '{');
    pv_enter(P);
    for (i = 0; i < A->dim[d]; i++) {
        if (i) {
            pv_next(P);
            if (P->tok.type == '}')
                pv_fail(P, &P->tok.pos, "the array initializer has %d elements in dimension %d; %d are needed", i, d + 1, A->dim[d]);
            if (P->tok.type != ',') pv_unget(P);
        }
        if (d + 1 < A->ndim) pv_array_init(P, A, d + 1, k);
        else {
            pv_sym v;
            pv_pos pos;
            memset(&v, 0, sizeof v);
            pv_next(P);
            pos = P->tok.pos;
            if (P->tok.type == '}')
                pv_fail(P, &pos, "the array initializer has %d elements in dimension %d; %d are needed", i, d + 1, A->dim[d]);
            pv_unget(P);
            pv_rvalue(P, &v);
            pv_elem_check(P, &pos, A, &v);
            A->e[*k] = v;
            (*k)++;
        }
    }
    pv_is(P, ',');
    pv_next(P);
    if (P->tok.type != '}')
        pv_fail(P, &P->tok.pos, "the array initializer has more than %d elements in dimension %d", A->dim[d], d + 1);
    pv_leave(P);
}

/* Whether the next token is type, looked at raw: a directive after an array's declaration
   must not run before the array is declared. */
static int pv_raw_is(pv_parser *P, int type)
{
    if (P->ungot) return pv_is(P, type);
    if (!P->raw_pending) { pv_lex(P, &P->raw); P->raw_pending = 1; }
    if (P->raw.type != type) return 0;
    P->raw_pending = 0;
    P->tok = P->raw;
    return 1;
}

/* array [N]... [{ initialiser }]; 'array' has been read. */
void pv_array_new(pv_parser *P, pv_sym *out)
{
    pv_array *A = (pv_array *)pv_zalloc(P, sizeof *A);
    size_t n = 1;
    while (pv_raw_is(P, '[')) {
        pv_pos pos = P->tok.pos;
        double v = pv_float(P) + PV_EPS;
        pv_expect(P, ']');
        if (A->ndim == 5) pv_fail(P, &pos, "arrays have at most 5 dimensions");
        if (!(v >= 1 && v <= 1e9)) pv_fail(P, &pos, "array size %g: it must be from 1 on", v - PV_EPS);
        A->dim[A->ndim++] = (int)v;
        n *= (size_t)(int)v;
        if (n > ((size_t)1 << 28)) pv_fail(P, &pos, "array of more than %lu elements", (unsigned long)1 << 28);
    }
    if (!A->ndim) { pv_next(P); pv_expected(P, "'[' and the array's size"); }
    A->n = n;
    A->e = (pv_sym *)pv_zalloc(P, n * sizeof *A->e);
    if (pv_raw_is(P, '{')) {
        size_t k = 0;
        pv_unget(P);
        pv_array_init(P, A, 0, &k);
    }
    out->type = S_ARRAY;
    out->ptr = A;
}

/* The array argument of dimensions() and dimension_size(). */
pv_array *pv_array_arg(pv_parser *P)
{
    pv_sym *e;
    pv_next(P);
    e = P->tok.type == TK_IDENT ? pv_tok_sym(P, &P->tok) : NULL;
    if (!e || e->type != S_ARRAY) pv_expected(P, "an array identifier");
    return (pv_array *)e->ptr;
}
