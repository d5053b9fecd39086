/* directives.c - #if and its kin, #declare and #local, #default, and the rest of the
   directives, run by the token stream (pv_next) wherever they appear. */
#include "pv.h"
#include "function.h"

#include <math.h>
#include <stdio.h>
#include <string.h>

/* ---- directives ---- */
static double pv_cond_param(pv_parser *P)
{
    pv_val r;
    pv_pos pos;
    int ok = P->ok_decl;
    pv_expect(P, '(');
    pos = P->tok.pos;
    P->ok_decl = 0;
    pv_express(P, &r);
    if (r.n != 1) pv_fail(P, &pos, "the condition must be a float, not a vector");
    pv_expect(P, ')');
    P->ok_decl = ok;
    return r.v[0];
}

static double pv_range_param(pv_parser *P, double *hi)
{
    double lo;
    int ok = P->ok_decl;
    P->ok_decl = 0;
    pv_expect(P, '(');
    lo = pv_float(P);
    pv_expect(P, ',');
    *hi = pv_float(P);
    pv_expect(P, ')');
    P->ok_decl = ok;
    return lo;
}

static int pv_defined_param(pv_parser *P)
{
    int d;
    pv_expect(P, '(');
    d = pv_name_defined(P);
    pv_expect(P, ')');
    return d;
}

/* Skips source text up to the #end that closes the current block (to_end 1), or also to a
   #else or #elseif at the same level (0), or to a #case, #range, #else or #end (2). Returns
   the directive that stopped it. */
int pv_skip(pv_parser *P, int to_end, const pv_pos *start, const char *what)
{
    int depth = 0;
    P->skipping = 1;
    for (;;) {
        pv_tok t;
        pv_lex(P, &t);
        if (t.type == TK_EOF) {
            P->skipping = 0;
            pv_fail(P, start, "this %s has no #end", what);
        }
        if (t.type != TK_DIR) continue;
        switch (t.kw) {
        case D_if: case D_ifdef: case D_ifndef: case D_while: case D_for: case D_switch: case D_macro:
            depth++;
            break;
        case D_end:
            if (depth == 0) { P->skipping = 0; P->tok = t; return D_end; }
            depth--;
            break;
        case D_else: case D_elseif:
            if (depth == 0 && (to_end == 0 || (to_end == 2 && t.kw == D_else))) { P->skipping = 0; P->tok = t; return t.kw; }
            break;
        case D_case: case D_range:
            if (depth == 0 && to_end == 2) { P->skipping = 0; P->tok = t; return t.kw; }
            break;
        }
    }
}

static pv_cond *pv_block_push(pv_parser *P, const pv_pos *pos, int kind)
{
    pv_cond *c;
    pv_src *S = P->src[P->nsrc - 1];
    if (P->ncond >= PV_MAX_COND) pv_fail(P, pos, "#if, #while, #for and #switch nested more than %d deep", PV_MAX_COND);
    c = &P->cond[P->ncond++];
    memset(c, 0, sizeof *c);
    c->pos = *pos;
    c->nsrc = P->nsrc;
    c->kind = kind;
    c->p = S->p;
    c->line = S->line;
    c->line_start = S->line_start;
    return c;
}

static void pv_cond_push(pv_parser *P, const pv_pos *pos) { pv_block_push(P, pos, B_IF); }

/* The innermost open block of the file or macro being read; NULL if none. */
static pv_cond *pv_block_top(pv_parser *P)
{
    return P->ncond > 0 && P->cond[P->ncond - 1].nsrc == P->nsrc ? &P->cond[P->ncond - 1] : NULL;
}

/* Reads a loop's text again from its start. */
static void pv_block_seek(pv_parser *P, const pv_cond *c)
{
    pv_src *S = P->src[P->nsrc - 1];
    if (++P->iterations > PV_MAX_ITERATIONS)
        pv_fail(P, &c->pos, "more than %lu loop iterations in all", (unsigned long)PV_MAX_ITERATIONS);
    S->p = c->p;
    S->line = c->line;
    S->line_start = c->line_start;
}

/* #switch: from the #switch (or a #break) to the first #case or #range that holds the
   value, or #else, or the #end */
static void pv_switch_scan(pv_parser *P, double v)
{
    pv_cond *c = &P->cond[P->ncond - 1];
    for (;;) {
        int k = pv_skip(P, 2, &c->pos, "#switch");
        if (k == D_end) { P->ncond--; return; }
        if (k == D_else) return;
        if (k == D_case) {
            if (fabs(v - pv_cond_param(P)) < PV_EPS) return;
        } else {
            double hi, lo = pv_range_param(P, &hi);
            if (lo <= v && v <= hi) return;
        }
    }
}

static const char *const pv_block_names[] = { "#if", "#while", "#for", "#switch" };

/* #for (I, Start, End [, Step]) */
static void pv_for(pv_parser *P, const pv_pos *at)
{
    pv_tok name;
    pv_sym *e;
    double start, end, step = 1;
    int ok = P->ok_decl;
    P->ok_decl = 0;
    pv_expect(P, '(');
    P->no_expand = 1;
    pv_next(P);
    P->no_expand = 0;
    if (P->tok.type == TK_KW)
        pv_fail(P, &P->tok.pos, "'%s' is a reserved word and cannot be a loop variable", pv_kw_name(P->tok.kw));
    if (P->tok.type != TK_IDENT || P->tok.sym) pv_expected(P, "the loop variable");
    name = P->tok;
    pv_expect(P, ',');
    start = pv_float(P);
    pv_expect(P, ',');
    end = pv_float(P);
    if (pv_is(P, ',')) {
        pv_pos pos;
        pv_next(P);
        pos = P->tok.pos;
        pv_unget(P);
        step = pv_float(P);
        if (fabs(step) < PV_EPS) pv_fail(P, &pos, "#for with a step of 0");
    }
    pv_expect(P, ')');
    P->ok_decl = ok;
    e = pv_sym_define(P, name.s, name.len, P->nsrc - 1);
    while (e->ref) e = e->ref;
    e->type = S_NUM;
    e->num.n = 1;
    e->num.v[0] = start;
    e->ptr = NULL;
    if (step > 0 ? start < end + PV_EPS : start > end - PV_EPS) {
        pv_cond *c = pv_block_push(P, at, B_FOR);
        c->var = pv_strndup(P, name.s, name.len);
        c->varlen = name.len;
        c->end = end;
        c->step = step;
    } else pv_skip(P, 1, at, "#for");
}

/* The #end of a loop: another round, or past the loop. */
static void pv_loop_end(pv_parser *P, pv_cond *c)
{
    if (c->kind == B_WHILE) {
        pv_block_seek(P, c);
        if (pv_ftrue(pv_cond_param(P))) return;
        P->ncond--;
        pv_skip(P, 1, &c->pos, "#while");
        return;
    } else {
        pv_sym *e = pv_sym_define(P, c->var, c->varlen, P->nsrc - 1);
        double v;
        while (e->ref) e = e->ref;
        if (e->type != S_NUM || e->num.n != 1)
            pv_fail(P, &c->pos, "the variable '%s' of this #for is no longer a float", c->var);
        v = e->num.v[0] += c->step;
        if (c->step > 0 ? v <= c->end + PV_EPS : v >= c->end - PV_EPS) pv_block_seek(P, c);
        else P->ncond--;
    }
}

/* #break: out of the innermost #switch, #while or #for, past its #end. */
static void pv_break(pv_parser *P, const pv_pos *at)
{
    int i;
    for (i = P->ncond - 1; i >= 0 && P->cond[i].nsrc == P->nsrc; i--) {
        if (P->cond[i].kind != B_IF) {
            int k;
            for (k = P->ncond - 1; k >= i; k--) {
                pv_skip(P, 1, &P->cond[k].pos, pv_block_names[P->cond[k].kind]);
                P->ncond--;
            }
            return;
        }
    }
    pv_fail(P, at, "#break outside #switch, #while or #for");
}

static void pv_cond_enter(pv_parser *P, const pv_pos *pos, int truth)
{
    for (;;) {
        int k;
        if (truth) { pv_cond_push(P, pos); return; }
        k = pv_skip(P, 0, pos, "#if");
        if (k == D_end) return;
        if (k == D_else) { truth = 1; continue; }
        truth = pv_ftrue(pv_cond_param(P));
    }
}

/* Whether a texture follows (a layered texture), looked at raw as pv_optional_semicolon */
static int pv_layer_follows(pv_parser *P)
{
    if (P->ungot || P->raw_pending) return 0;
    pv_lex(P, &P->raw);
    P->raw_pending = 1;
    return P->raw.type == TK_KW && P->raw.kw == K_texture;
}

/* Skips tokens as a #declare's value (depth 0) or the rest of a block after its '{' (depth
   1): balanced brackets, strings and comments as the lexer reads them; #if and its kin
   inside a block are run, so that a false branch is skipped as POV-Ray would; #while, #for,
   #switch and #macro are passed over to their #end; a value ends with ';' or a '}' back at
   depth 0, or before a directive, a closing bracket, an object or scene item after an
   operand, or the end of its file, at depth 0. */
void pv_skip_value(pv_parser *P, const pv_pos *start, int depth)
{
    int loops = 0, block = depth, operand = 0;
    for (;;) {
        pv_tok t;
        int was_operand = operand;
        if (P->ungot) { P->ungot = 0; t = P->tok; }
        else if (P->raw_pending) { P->raw_pending = 0; t = P->raw; }
        else { P->skipping = 1; pv_lex(P, &t); P->skipping = 0; }
        if (t.type == TK_EOF) {
            if (depth == 0 && loops == 0) return;   /* the include is closed by the next pv_lex */
            pv_fail(P, start, block ? "this block has no closing '}'" : "this declaration has no end");
        }
        if (t.type == TK_DIR) {
            int opens = t.kw == D_while || t.kw == D_for || t.kw == D_switch || t.kw == D_macro;
            int cond = t.kw == D_if || t.kw == D_ifdef || t.kw == D_ifndef;
            if (loops) {
                if (opens || cond) loops++;
                else if (t.kw == D_end) loops--;
                continue;
            }
            if (depth == 0) { P->raw = t; P->raw_pending = 1; return; }
            if (opens) { loops++; continue; }
            if (cond || t.kw == D_else || t.kw == D_elseif || t.kw == D_end) {
                int ok = P->ok_decl;
                P->tok = t;
                pv_directive(P);
                P->ok_decl = ok;
            }
            continue;                  /* other directives: their words are skipped as tokens */
        }
        if (loops) continue;
        /* a value without ';' (an old scene, or an object from a macro) ends before the next
           object or scene item */
        operand = t.type == ')' || t.type == ']' || t.type == TK_NUM || t.type == TK_STR || t.type == TK_IDENT;
        if (depth == 0 && was_operand && t.type == TK_KW && pv_starts_item(t.kw)) {
            P->raw = t; P->raw_pending = 1;
            return;
        }
        switch (t.type) {
        case '{': case '(': case '[':
            if (++depth > PV_MAX_DEPTH) pv_fail(P, &t.pos, "nested more than %d deep", PV_MAX_DEPTH);
            break;
        case ')': case ']': case '}':
            if (--depth < 0) { P->raw = t; P->raw_pending = 1; return; }
            if (depth == 0 && t.type == '}') {
                if (pv_layer_follows(P)) continue;
                return;
            }
            break;
        case ';':
            if (depth == 0) return;
            break;
        }
    }
}

void pv_skip_block(pv_parser *P)
{
    pv_pos pos = P->tok.pos;
    pv_expect(P, '{');
    pv_skip_value(P, &pos, 1);
}

/* A #declare's value, tried: when it holds what rt does not support (pv_unsupported), the
   identifier becomes S_DEFERRED, its value skipped, and the error is raised only where it
   is used, since the standard include files declare much that a scene never uses. */
static void pv_rvalue_or_defer(pv_parser *P, pv_sym *out, const pv_pos *decl)
{
    jmp_buf jb, *outer = P->jbp;
    pv_src *S = P->src[P->nsrc - 1];
    const char *p = S->p, *line_start = S->line_start;
    int line = S->line, nsrc = P->nsrc, ncond = P->ncond, depth = P->depth;
    int ungot = P->ungot, raw_pending = P->raw_pending;
    pv_tok tok = P->tok, raw = P->raw;
    pv_deferred *d;
    if (setjmp(jb) == 0) {
        P->jbp = &jb;
        pv_rvalue(P, out);
        P->jbp = outer;
        return;
    }
    P->jbp = outer;
    if (!P->unsup || P->nsrc != nsrc || P->src[nsrc - 1] != S) longjmp(*outer, 1);
    if (P->err && P->errsize) P->err[0] = 0;
    S->p = p; S->line_start = line_start; S->line = line;
    P->ncond = ncond; P->depth = depth; P->skipping = 0;
    P->ungot = ungot; P->raw_pending = raw_pending; P->tok = tok; P->raw = raw;
    d = (pv_deferred *)pv_zalloc(P, sizeof *d);
    d->pos = *decl;
    d->what = pv_strndup(P, P->unsup_what, strlen(P->unsup_what));
    d->reason = pv_strndup(P, P->unsup_reason, strlen(P->unsup_reason));
    pv_skip_value(P, decl, 0);
    out->type = S_DEFERRED;
    out->ptr = d;
}

static void pv_declare(pv_parser *P, int local, const pv_pos *decl)
{
    pv_sym tmp, *e;
    pv_tok name;
    char text[PV_MAX_NAME + 1];
    int scope;
    P->no_expand = 1;
    pv_next(P);
    if (P->tok.type == TK_KW && strcmp(pv_kw_name(P->tok.kw), "deprecated") == 0) {
        /* #declare deprecated [once] "message" Name = ...: POV-Ray warns when Name is used */
        pv_next(P);
        if (!(P->tok.type == TK_KW && strcmp(pv_kw_name(P->tok.kw), "once") == 0)) pv_unget(P);
        pv_string(P);
        pv_next(P);
    }
    P->no_expand = 0;
    if (P->tok.type == TK_KW)
        pv_fail(P, &P->tok.pos, "'%s' is a reserved word and cannot be declared", pv_kw_name(P->tok.kw));
    if (P->tok.type != TK_IDENT) pv_expected(P, "an identifier");
    name = P->tok;
    /* the value may end at the end of an include file, which the look-ahead after it closes,
       freeing the file's text that the name points into and dropping its #local scope */
    memcpy(text, name.s, name.len);
    text[name.len] = 0;
    name.s = text;
    scope = P->nsrc - 1;
    pv_next(P);
    if (P->tok.type == '[' && !name.sym)
        pv_fail(P, &P->tok.pos, "'%.*s' is not an array: declare it with array[N] first", (int)name.len, name.s);
    if (P->tok.type != '=') pv_expected(P, "'='");
    P->ok_decl = 0;
    memset(&tmp, 0, sizeof tmp);
    pv_rvalue_or_defer(P, &tmp, decl);
    if (name.sym) {
        e = name.sym;
        if (tmp.type != S_DEFERRED) pv_elem_check(P, &name.pos, name.arr, &tmp);
    } else if (local) {
        /* in this file's or macro's scope; a parameter passed by reference is the caller's */
        e = scope < P->nsrc ? pv_sym_define(P, name.s, name.len, scope) : &tmp;   /* else gone with its file */
        while (e->ref) e = e->ref;
    } else {
        /* the innermost visible one, else a new global */
        e = pv_sym_find(P, name.s, name.len);
        if (!e) e = pv_sym_define(P, name.s, name.len, 0);
    }
    if (e != &tmp) {
        e->type = tmp.type;
        e->num = tmp.num;
        e->ptr = tmp.ptr;
    }
    if (tmp.type == S_NUM) {
        pv_next(P);
        if (P->tok.type != ';') {
            if (P->version >= 3.5) pv_expected(P, "';' after the value of a #declare");
            pv_unget(P);
        }
    } else pv_optional_semicolon(P);
    P->ok_decl = 1;
    /* a value that ended inside the macro it called: past that macro's end, directives are
       allowed again */
    for (scope++; scope < P->nsrc; scope++)
        if (P->src[scope]->macro) P->src[scope]->ok_decl = 1;
}

/* A value of any type (the right side of #declare, a macro argument, an array element). */
int pv_rvalue(pv_parser *P, pv_sym *out)
{
    pv_next(P);
    if (P->tok.type == TK_IDENT) {
        pv_sym *e = pv_tok_sym(P, &P->tok);
        if (e && !e->type) pv_expected(P, "a value");
        if (e && e->type == S_DEFERRED) pv_unusable(P, &P->tok.pos, e);
        if (e && e->type != S_NUM && e->type != S_STR && !((e->type == S_FUNCTION || e->type == S_SPLINE) && pv_fn_call_follows(P))) {
            pv_value_copy(P, out, e);
            return out->type;
        }
    }
    if (P->tok.type == TK_KW && P->tok.kw == K_array) {
        pv_array_new(P, out);
        return S_ARRAY;
    }
    if (pv_starts_string(P, &P->tok)) {
        pv_unget(P);
        out->type = S_STR;
        out->ptr = pv_string(P);
        return S_STR;
    }
    if (P->tok.type == TK_KW && pv_is_colour_kw(P->tok.kw)) {
        pv_unget(P);
        out->type = S_NUM;
        out->num.n = 5;
        pv_colour(P, out->num.v, 1);
        return S_NUM;
    }
    if (pv_starts_expr(P, &P->tok)) {
        pv_unget(P);
        out->type = S_NUM;
        pv_relfactor(P, &out->num);
        return S_NUM;
    }
    if (P->tok.type == TK_KW) {
        pv_pos pos = P->tok.pos;
        P->ok_decl = 1;                /* directives may stand inside a block, as in POV-Ray */
        switch (P->tok.kw) {
        case K_pigment: {
            pv_pigment *pg = (pv_pigment *)pv_alloc(P, sizeof *pg);
            *pg = P->deftex.pig;       /* as POV-Ray: from the #default pigment */
            pv_parse_pigment(P, pg);
            out->type = S_PIGMENT; out->ptr = pg;
            return out->type;
        }
        case K_normal: {
            pv_normal *nr = (pv_normal *)pv_alloc(P, sizeof *nr);
            *nr = P->deftex.nrm;       /* as POV-Ray: from the #default normal */
            pv_parse_normal(P, nr);
            out->type = S_NORMAL; out->ptr = nr;
            return out->type;
        }
        case K_finish: {
            pv_finish *f = (pv_finish *)pv_alloc(P, sizeof *f);
            *f = P->deftex.fin;        /* as POV-Ray: from the #default finish */
            pv_parse_finish(P, f);
            out->type = S_FINISH; out->ptr = f;
            return out->type;
        }
        case K_texture: {
            pv_texture *t = pv_texture_new(P);
            pv_parse_texture(P, t);
            while (pv_layer_follows(P)) {
                pv_next(P);
                t = pv_texture_layer(P, t);
            }
            out->type = S_TEXTURE; out->ptr = t;
            return out->type;
        }
        case K_interior: {
            pv_interior *in = pv_interior_new(P);
            pv_parse_interior(P, in);
            out->type = S_INTERIOR; out->ptr = in;
            return out->type;
        }
        case K_material: {
            pv_material *m = (pv_material *)pv_zalloc(P, sizeof *m);
            pv_parse_material(P, m);
            out->type = S_MATERIAL; out->ptr = m;
            return out->type;
        }
        case K_color_map: case K_colour_map: {
            pov_color_map *map = (pov_color_map *)pv_alloc(P, sizeof *map);
            pv_parse_color_map(P, map);
            out->type = S_COLOR_MAP; out->ptr = map;
            return out->type;
        }
        case K_sky_sphere:
            out->type = S_SKY; out->ptr = pv_parse_sky_sphere(P);
            return out->type;
        case K_transform: {
            pv_xf *x = (pv_xf *)pv_alloc(P, sizeof *x);
            pv_transform_pair(P, K_transform, x->m, x->inv);
            out->type = S_TRANSFORM; out->ptr = x;
            return out->type;
        }
        case K_media: case K_radiosity: case K_photons: case K_subsurface: {
            pv_deferred *d = (pv_deferred *)pv_zalloc(P, sizeof *d);
            int kw = P->tok.kw;
            pv_beyond(P, &pos, kw == K_media ? PV_BEYOND_MEDIA : kw == K_radiosity ? PV_BEYOND_RADIOSITY
                               : kw == K_photons ? PV_BEYOND_PHOTONS : PV_BEYOND_SUBSURFACE);
            pv_skip_block(P);          /* --approximate: left out, an error where it is used */
            d->pos = pos;
            d->what = (char *)pv_alloc(P, 32);
            snprintf(d->what, 32, "'%s'", pv_kw_name(kw));
            d->reason = pv_strndup(P, "is beyond a Whitted tracer and left out", 39);
            out->type = S_DEFERRED; out->ptr = d;
            return out->type;
        }
        case K_camera:
            out->type = S_CAMERA; out->ptr = pv_parse_camera(P);
            return out->type;
        case K_function:
            out->type = S_FUNCTION; out->ptr = pv_function_parse(P);
            return out->type;
        case K_spline:
            out->type = S_SPLINE; out->ptr = (void *)pv_spline_parse(P);
            return out->type;
        default: {
            pv_node *n = pv_object(P);
            if (n) { out->type = S_OBJECT; out->ptr = n; return out->type; }
        }
        }
    }
    pv_expected(P, "a value (a number, vector, colour, pigment, normal, finish, texture, interior, material, transform or object)");
}

void pv_default(pv_parser *P)
{
    pv_expect(P, '{');
    pv_enter(P);
    for (;;) {
        pv_next(P);
        if (P->tok.type == '}') break;
        if (P->tok.type == TK_KW && P->tok.kw == K_texture) { pv_parse_texture(P, &P->deftex); continue; }
        if (P->tok.type == TK_KW && P->tok.kw == K_pigment) { pv_parse_pigment(P, &P->deftex.pig); continue; }
        if (P->tok.type == TK_KW && P->tok.kw == K_finish) { pv_parse_finish(P, &P->deftex.fin); continue; }
        if (P->tok.type == TK_KW && P->tok.kw == K_normal) { pv_parse_normal(P, &P->deftex.nrm); continue; }
        pv_expected(P, "texture, pigment, normal, finish or '}' in #default");
    }
    pv_leave(P);
}

static void pv_unsupported_directive(pv_parser *P, const pv_tok *d) PV_NORETURN;
static void pv_unsupported_directive(pv_parser *P, const pv_tok *d)
{
    char what[32];
    snprintf(what, sizeof what, "'#%s'", pv_directive_names[d->kw]);
    pv_unsupported(P, &d->pos, what, "is not supported by rt");
}

void pv_directive(pv_parser *P)
{
    pv_tok d = P->tok;
    const char *name;
    /* a word the lexer let through while skipping (a skipped value ends before it) */
    if (d.kw < 0 || d.kw >= D_COUNT) pv_fail(P, &d.pos, "unknown directive '%.*s'", (int)d.len, d.s);
    name = pv_directive_names[d.kw];
    switch (d.kw) {
    case D_if: case D_ifdef: case D_ifndef:
        pv_cond_enter(P, &d.pos, d.kw == D_if ? pv_ftrue(pv_cond_param(P))
                                 : d.kw == D_ifdef ? pv_defined_param(P) : !pv_defined_param(P));
        return;
    case D_else: case D_elseif: {
        pv_cond *c = pv_block_top(P);
        if (c && c->kind == B_SWITCH && d.kw == D_else) return;   /* falls through, as in POV-Ray */
        if (!c || c->kind != B_IF) pv_fail(P, &d.pos, "#%s without #if", name);
        pv_skip(P, 1, &c->pos, "#if");
        P->ncond--;
        return;
    }
    case D_end: {
        pv_cond *c = pv_block_top(P);
        if (!c) pv_fail(P, &d.pos, "#end without #if, #while, #for, #switch or #macro");
        if (c->kind == B_WHILE || c->kind == B_FOR) pv_loop_end(P, c);
        else P->ncond--;
        return;
    }
    case D_while: {
        pv_cond c0;
        pv_src *S = P->src[P->nsrc - 1];
        c0.p = S->p; c0.line = S->line; c0.line_start = S->line_start;
        if (pv_ftrue(pv_cond_param(P))) {
            pv_cond *c = pv_block_push(P, &d.pos, B_WHILE);
            c->p = c0.p; c->line = c0.line; c->line_start = c0.line_start;
        } else pv_skip(P, 1, &d.pos, "#while");
        return;
    }
    case D_for:
        pv_for(P, &d.pos);
        return;
    case D_switch: {
        double v = pv_cond_param(P);
        pv_block_push(P, &d.pos, B_SWITCH);
        pv_switch_scan(P, v);
        return;
    }
    case D_case: case D_range: {
        pv_cond *c = pv_block_top(P);
        double hi;
        if (!c || c->kind != B_SWITCH) pv_fail(P, &d.pos, "#%s outside #switch", name);
        /* a #case after the one that matched: falls through, as in POV-Ray */
        if (d.kw == D_case) pv_cond_param(P);
        else pv_range_param(P, &hi);
        return;
    }
    case D_break:
        pv_break(P, &d.pos);
        return;
    case D_fopen: case D_fclose: case D_read: case D_write:
        pv_file_directive(P, &d);
        return;
    case D_render: case D_statistics:
        pv_unsupported_directive(P, &d);
    }
    if (!P->ok_decl) pv_fail(P, &d.pos, "#%s is not allowed inside an expression", name);
    switch (d.kw) {
    case D_declare: case D_local:
        pv_declare(P, d.kw == D_local, &d.pos);
        return;
    case D_undef: {
        pv_sym *e;
        P->no_expand = 1;
        pv_next(P);
        P->no_expand = 0;
        if (P->tok.type != TK_IDENT || P->tok.sym) pv_expected(P, "an identifier");
        e = pv_sym_binding(P, P->tok.s, P->tok.len);   /* a parameter, not its caller's */
        if (e) pv_sym_unlink(P, e);
        else pv_warn(P, &P->tok.pos, "#undef of '%.*s', which is not declared", (int)P->tok.len, P->tok.s);
        return;
    }
    case D_include: {
        char *file;
        P->ok_decl = 0;
        file = pv_string(P);
        P->ok_decl = 1;
        pv_include(P, &d.pos, file);
        return;
    }
    case D_version: {
        double v = pv_float(P);       /* a directive may follow when ';' is missing */
        if (!(v >= 1 && v <= 3.71))
            pv_fail(P, &d.pos, "#version %g: rt reads scenes for POV-Ray 1.0 to 3.7", v);
        P->version = v;
        P->version_set = 1;
        if (!pv_is(P, ';')) pv_warn(P, &d.pos, "#version without ';'");
        return;
    }
    case D_macro:
        pv_macro_define(P, &d.pos);
        return;
    case D_default:
        pv_default(P);
        return;
    case D_debug: case D_warning: case D_error: {
        char *msg;
        P->ok_decl = 0;
        msg = pv_string(P);
        P->ok_decl = 1;
        if (d.kw == D_error) pv_fail(P, &d.pos, "Parse halted by #error directive: %s", msg);
        if (d.kw == D_warning && P->opt.scene_warning) {
            /* POV-Ray names the line of the message's last token */
            const char *file = P->tok.pos.file ? P->tok.pos.file : d.pos.file ? d.pos.file : "";
            size_t n;
            if (strncmp(file, "./", 2) == 0) file += 2;   /* POV-Ray names a file of its working directory bare */
            n = strlen(file) + strlen(msg) + 64;
            char *line = (char *)pv_alloc(P, n);
            snprintf(line, n, "File '%s' line %d: Parse Warning: %s", file, P->tok.pos.line, msg);
            P->warnings++;
            P->opt.scene_warning(P->opt.user, line);
        } else if (d.kw == D_warning) pv_warn(P, &d.pos, "%s", msg);
        if (d.kw == D_debug && P->opt.debug) P->opt.debug(P->opt.user, msg);
        return;
    }
    }
    pv_unsupported_directive(P, &d);
}
