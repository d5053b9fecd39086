/* lex.c - the words of the language (keywords, directive names, the POV-Ray words rt lacks),
   the symbol table, the lexer, source files and #include, and the token stream the parser
   reads (pv_next), which runs directives as it meets them. */
#if !defined(_POSIX_C_SOURCE) && !defined(_WIN32)
#define _POSIX_C_SOURCE 200809L   /* stat(): #include must refuse devices and FIFOs */
#endif
#include "pv.h"

#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#ifndef _WIN32
#include <sys/stat.h>
#endif

/* ---- the words: keywords (PV_KEYWORDS, pv.h), directives, words rt lacks ---- */
static const char *const pv_keyword_names[] = {
    "",
#define PV_KW_NAME(name) #name,
    PV_KEYWORDS(PV_KW_NAME)
#undef PV_KW_NAME
};

static const char *const pv_unsupported_words[] = {
    "aa_level", "aa_threshold", "absorption", "alpha", "always_sample",
    "anisotropy", "aoi", "autostop", "bounded_by", "brightness",
    "clipped_by", "collect", "composite", "count", "cutaway_textures", "datetime",
    "density", "density_map", "deprecated", "difference",
    "distance_maximum", "dtag", "eccentricity", "error_bound", "expand_thresholds",
    "extinction", "gather", "global", "gray_threshold",
    "importance", "inside_vector",
    "intersection", "intervals", "load_file", "low_error_factor",
    "max_intersections", "max_sample", "maximum_reuse", "merge", "method",
    "minimum_reuse", "nearest_count", "now", "number_of_sides",
    "number_of_tiles", "ovus", "parametric", "pass_through", "pavement", "polynomial",
    "precompute", "pretrace_end", "pretrace_start", "prod", "pwr", "ratio",
    "recursion_limit", "samples", "save_file", "sblue", "scattering", "sgreen", "sint16be",
    "sint16le", "sint32be", "sint32le", "sint8", "spacing", "square", "sred",
    "steps", "sum", "target", "translucency", "triangular",
    "uint16be", "uint16le", "uint8",
    "xyz",
};
/* directive names, reserved outside directives too */
static const char *const pv_directive_words[] = {
    "break", "case", "debug", "declare", "default", "else", "elseif", "end", "error",
    "fclose", "fopen", "for", "if", "ifdef", "ifndef", "include", "local", "macro", "range",
    "read", "render", "statistics", "switch", "undef", "warning", "while", "write",
};
/* the directives (D_ in pv.h) as written after '#' */
const char *const pv_directive_names[D_COUNT] = {
    "break", "case", "debug", "declare", "default", "else", "elseif", "end", "error",
    "fclose", "fopen", "for", "if", "ifdef", "ifndef", "include", "local", "macro", "range",
    "read", "render", "statistics", "switch", "undef", "version", "warning", "while", "write"
};

/* ---- keywords ---- */
unsigned pv_hash(const char *s, size_t n)
{
    unsigned h = 2166136261u;
    size_t i;
    for (i = 0; i < n; i++) h = (h ^ (unsigned char)s[i]) * 16777619u;
    return h;
}

const char *pv_kw_name(int code)
{
    if (code > K_NONE && code < K_COUNT) return pv_keyword_names[code];
    if (code >= K_UNSUPPORTED) return pv_unsupported_words[code - K_UNSUPPORTED];
    if (code >= K_DIRWORD) return pv_directive_words[code - K_DIRWORD];
    return "";
}

static void pv_kw_add(pv_parser *P, int code)
{
    const char *name = pv_kw_name(code);
    unsigned h = pv_hash(name, strlen(name)) & (PV_KWTAB - 1);
    while (P->kwtab[h]) h = (h + 1) & (PV_KWTAB - 1);
    P->kwtab[h] = code;
}

void pv_kw_init(pv_parser *P)
{
    int i;
    for (i = K_NONE + 1; i < K_COUNT; i++) pv_kw_add(P, i);
    for (i = 0; i < (int)(sizeof pv_directive_words / sizeof *pv_directive_words); i++)
        pv_kw_add(P, K_DIRWORD + i);
    for (i = 0; i < (int)(sizeof pv_unsupported_words / sizeof *pv_unsupported_words); i++)
        pv_kw_add(P, K_UNSUPPORTED + i);
}

static int pv_kw_find(const pv_parser *P, const char *s, size_t n)
{
    unsigned h = pv_hash(s, n) & (PV_KWTAB - 1);
    while (P->kwtab[h]) {
        const char *name = pv_kw_name(P->kwtab[h]);
        if (strncmp(name, s, n) == 0 && name[n] == 0) return P->kwtab[h];
        h = (h + 1) & (PV_KWTAB - 1);
    }
    return K_NONE;
}

/* ---- symbols ---- */
/* The innermost binding of a name, itself (a by-reference macro parameter too). */
pv_sym *pv_sym_binding(pv_parser *P, const char *s, size_t n)
{
    unsigned h = pv_hash(s, n);
    pv_sym *e, *best = NULL;
    for (e = P->syms[h & (PV_NSYM - 1)]; e; e = e->next)
        if (e->hash == h && e->len == n && memcmp(e->name, s, n) == 0 && (!best || e->scope > best->scope))
            best = e;
    return best;
}

/* The value a name stands for: a by-reference parameter is its caller's variable. */
pv_sym *pv_sym_find(pv_parser *P, const char *s, size_t n)
{
    pv_sym *e = pv_sym_binding(P, s, n);
    while (e && e->ref) e = e->ref;
    return e;
}

/* What an identifier token stands for: an array element it names, or its symbol. */
pv_sym *pv_tok_sym(pv_parser *P, const pv_tok *t)
{
    return t->sym ? t->sym : pv_sym_find(P, t->s, t->len);
}

pv_sym *pv_sym_define(pv_parser *P, const char *s, size_t n, int scope)
{
    unsigned h = pv_hash(s, n);
    pv_sym *e;
    for (e = P->syms[h & (PV_NSYM - 1)]; e; e = e->next)
        if (e->hash == h && e->len == n && e->scope == scope && memcmp(e->name, s, n) == 0) return e;
    e = (pv_sym *)pv_zalloc(P, sizeof *e);
    e->name = pv_strndup(P, s, n);
    e->len = n;
    e->hash = h;
    e->scope = scope;
    e->next = P->syms[h & (PV_NSYM - 1)];
    P->syms[h & (PV_NSYM - 1)] = e;
    e->scope_next = P->scopes[scope];
    P->scopes[scope] = e;
    return e;
}

void pv_sym_unlink(pv_parser *P, pv_sym *e)
{
    pv_sym **pp = &P->syms[e->hash & (PV_NSYM - 1)];
    while (*pp && *pp != e) pp = &(*pp)->next;
    if (*pp) *pp = e->next;
    pp = &P->scopes[e->scope];
    while (*pp && *pp != e) pp = &(*pp)->scope_next;
    if (*pp) *pp = e->scope_next;
}

static void pv_scope_drop(pv_parser *P, int scope)
{
    while (P->scopes[scope]) pv_sym_unlink(P, P->scopes[scope]);
}

/* ---- lexer ---- */
static const double pv_pow10[23] = {
    1e0, 1e1, 1e2, 1e3, 1e4, 1e5, 1e6, 1e7, 1e8, 1e9, 1e10, 1e11, 1e12, 1e13, 1e14, 1e15,
    1e16, 1e17, 1e18, 1e19, 1e20, 1e21, 1e22
};

static int pv_digit(char c) { return c >= '0' && c <= '9'; }
static int pv_alpha(char c) { return (c >= 'a' && c <= 'z') || (c >= 'A' && c <= 'Z') || c == '_'; }

/* A decimal number at p (digits, optional fraction, optional exponent). Exact in the common
   case (up to 19 significant digits and 10^22: one correctly rounded operation); otherwise
   strtod on a copy, which is correctly rounded too. */
static const char *pv_number(pv_parser *P, const char *p, const char *end, double *out)
{
    const char *s = p;
    uint64_t mant = 0;
    int digits = 0, exp10 = 0, inexact = 0;
    while (p < end && pv_digit(*p)) {
        if (digits < 19) { mant = mant * 10 + (uint64_t)(*p - '0'); if (mant) digits++; }
        else { exp10++; if (*p != '0') inexact = 1; }
        p++;
    }
    if (p < end && *p == '.') {
        p++;
        while (p < end && pv_digit(*p)) {
            if (digits < 19) { mant = mant * 10 + (uint64_t)(*p - '0'); if (mant) digits++; exp10--; }
            else if (*p != '0') inexact = 1;
            p++;
        }
    }
    if (p < end && (*p == 'e' || *p == 'E')) {
        const char *q = p + 1;
        int neg = 0, e = 0;
        if (q < end && (*q == '+' || *q == '-')) { neg = *q == '-'; q++; }
        if (q < end && pv_digit(*q)) {
            while (q < end && pv_digit(*q)) { if (e < 100000) e = e * 10 + (*q - '0'); q++; }
            exp10 += neg ? -e : e;
            p = q;
        }
    }
    if (!inexact && mant < ((uint64_t)1 << 53) && exp10 >= -22 && exp10 <= 22) {
        double v = (double)mant;
        *out = exp10 >= 0 ? v * pv_pow10[exp10] : v / pv_pow10[-exp10];
    } else {
        char buf[512];
        size_t n = (size_t)(p - s);
        if (n >= sizeof buf) {
            pv_pos pos;
            pos.file = P->src[P->nsrc - 1]->name;
            pos.line = P->src[P->nsrc - 1]->line;
            pos.col = (int)(s - P->src[P->nsrc - 1]->line_start) + 1;
            pv_fail(P, &pos, "number too long (%lu characters)", (unsigned long)n);
        }
        memcpy(buf, s, n);
        buf[n] = 0;
        *out = strtod(buf, NULL);
    }
    return p;
}

static void pv_close_include(pv_parser *P);

/* The next raw token (directives are not processed here). */
void pv_lex(pv_parser *P, pv_tok *t)
{
    int hash = 0;                  /* a '#' without a name after it came before */
    for (;;) {
        pv_src *S = P->src[P->nsrc - 1];
        const char *p = S->p, *end = S->end;
        for (;;) {
            while (p < end && (*p == ' ' || *p == '\t' || *p == '\r' || *p == '\f' || *p == '\v'))
                p++;
            if (p >= end) break;
            if (*p == '\n') { p++; S->line++; S->line_start = p; continue; }
            if (*p == '/' && p + 1 < end && p[1] == '/') {
                while (p < end && *p != '\n') p++;
                continue;
            }
            if (*p == '/' && p + 1 < end && p[1] == '*') {
                /* POV-Ray's block comments nest */
                int depth = 1, line = S->line, col = (int)(p - S->line_start) + 1;
                p += 2;
                while (depth > 0) {
                    if (p >= end) {
                        pv_pos pos;
                        pos.file = S->name; pos.line = line; pos.col = col;
                        S->p = p;
                        pv_fail(P, &pos, "unterminated comment");
                    }
                    if (*p == '\n') { p++; S->line++; S->line_start = p; }
                    else if (*p == '*' && p + 1 < end && p[1] == '/') { depth--; p += 2; }
                    else if (*p == '/' && p + 1 < end && p[1] == '*') { depth++; p += 2; }
                    else p++;
                }
                continue;
            }
            break;
        }
        t->pos.file = S->name;
        t->pos.line = S->line;
        t->pos.col = (int)(p - S->line_start) + 1;
        t->s = p;
        t->len = 0;
        t->kw = 0;
        t->sym = NULL;
        t->arr = NULL;
        if (p >= end) {
            S->p = p;
            if (P->nsrc > 1 && !P->skipping) { pv_close_include(P); continue; }
            t->type = TK_EOF;
            return;
        }
        if (pv_alpha(*p)) {
            const char *q = p + 1;
            while (q < end && (pv_alpha(*q) || pv_digit(*q))) q++;
            t->len = (size_t)(q - p);
            S->p = q;
            if (t->len > PV_MAX_NAME) pv_fail(P, &t->pos, "identifier longer than %d characters", PV_MAX_NAME);
            if (hash) {
                int i;
                for (i = 0; i < D_COUNT; i++)
                    if (t->len == strlen(pv_directive_names[i]) && memcmp(p, pv_directive_names[i], t->len) == 0) {
                        t->type = TK_DIR;
                        t->kw = i;
                        return;
                    }
            }
            t->kw = pv_kw_find(P, p, t->len);
            t->type = t->kw ? TK_KW : TK_IDENT;
            return;
        }
        if (pv_digit(*p) || (*p == '.' && p + 1 < end && pv_digit(p[1]))) {
            const char *q = pv_number(P, p, end, &t->num);
            t->len = (size_t)(q - p);
            t->type = TK_NUM;
            S->p = q;
            return;
        }
        if (*p == '"') {
            const char *q = p + 1;
            int line = S->line;
            const char *ls = S->line_start;
            while (q < end && *q != '"') {
                if (*q == '\\' && q + 1 < end) q++;
                if (*q == '\n') { line++; ls = q + 1; }
                q++;
            }
            if (q >= end) { S->p = q; pv_fail(P, &t->pos, "unterminated string"); }
            if ((size_t)(q - p) > PV_MAX_STRING) pv_fail(P, &t->pos, "string longer than %d characters", PV_MAX_STRING);
            S->line = line;
            S->line_start = ls;
            t->len = (size_t)(q + 1 - p);
            t->type = TK_STR;
            S->p = q + 1;
            return;
        }
        if (*p == '#') {
            const char *q = p + 1, *n;
            int i;
            while (q < end && (*q == ' ' || *q == '\t')) q++;
            n = q;
            while (q < end && (pv_alpha(*q) || pv_digit(*q))) q++;
            S->p = q;
            t->len = (size_t)(q - p);
            t->type = TK_DIR;
            t->kw = -1;
            for (i = 0; i < D_COUNT; i++)
                if ((size_t)(q - n) == strlen(pv_directive_names[i]) &&
                    memcmp(n, pv_directive_names[i], (size_t)(q - n)) == 0) t->kw = i;
            if (q == n) {
                /* POV-Ray reads a directive's name as the next token, across lines and
                   comments too; where that is no directive name the '#' stands for nothing */
                S->p = p + 1;
                hash = 1;
                continue;
            }
            if (t->kw < 0 && !P->skipping) pv_fail(P, &t->pos, "unknown directive '#%.*s'", (int)(q - n), n);
            return;
        }
        S->p = p + 1;
        t->len = 1;
        switch (*p) {
        case '<':
            if (p + 1 < end && p[1] == '=') { t->type = TK_LE; t->len = 2; S->p = p + 2; return; }
            t->type = '<'; return;
        case '>':
            if (p + 1 < end && p[1] == '=') { t->type = TK_GE; t->len = 2; S->p = p + 2; return; }
            t->type = '>'; return;
        case '!':
            if (p + 1 < end && p[1] == '=') { t->type = TK_NE; t->len = 2; S->p = p + 2; return; }
            t->type = '!'; return;
        case '{': case '}': case '(': case ')': case '[': case ']': case ',': case ';':
        case '=': case '+': case '-': case '*': case '/': case '.': case '?': case ':':
        case '&': case '|':
            t->type = (unsigned char)*p;
            return;
        default:
            if (P->skipping) continue;     /* a skipped #if branch may hold anything */
            if ((unsigned char)*p >= 0x20 && (unsigned char)*p < 0x7f)
                pv_fail(P, &t->pos, "unexpected character '%c'", *p);
            pv_fail(P, &t->pos, "unexpected byte 0x%02x", (unsigned char)*p);
        }
    }
}

/* What a token is, for messages. */
static const char *pv_describe(pv_parser *P, const pv_tok *t, char *buf, size_t n)
{
    static const char *const kinds[] = {
        "", "identifier", "string identifier", "pigment identifier", "finish identifier",
        "texture identifier", "interior identifier", "material identifier",
        "transform identifier", "object identifier", "macro", "color_map identifier",
        "array identifier", "sky_sphere identifier", "normal identifier", "camera identifier",
        "file identifier", "function identifier", "spline identifier", "identifier"
    };
    (void)sizeof(char[sizeof kinds / sizeof *kinds == S_DEFERRED + 1 ? 1 : -1]);   /* one name a kind */
    switch (t->type) {
    case TK_EOF: snprintf(buf, n, "end of file"); break;
    case TK_NUM: snprintf(buf, n, "'%.*s'", (int)(t->len > 40 ? 40 : t->len), t->s); break;
    case TK_STR: snprintf(buf, n, "string %.*s%s", (int)(t->len > 40 ? 40 : t->len), t->s, t->len > 40 ? "..." : ""); break;
    case TK_KW: snprintf(buf, n, "'%s'", pv_kw_name(t->kw)); break;
    case TK_DIR: snprintf(buf, n, "'%.*s'", (int)t->len, t->s); break;
    case TK_LE: snprintf(buf, n, "'<='"); break;
    case TK_GE: snprintf(buf, n, "'>='"); break;
    case TK_NE: snprintf(buf, n, "'!='"); break;
    case TK_IDENT: {
        pv_sym *e = pv_tok_sym(P, t);
        if (e && !e->type) snprintf(buf, n, "an uninitialized array element of '%.*s'", (int)t->len, t->s);
        else if (!e) snprintf(buf, n, "undeclared identifier '%.*s'", (int)t->len, t->s);
        else if (e->type == S_NUM)
            snprintf(buf, n, "%s identifier '%.*s'",
                     e->num.n == 1 ? "float" : e->num.n == 5 ? "colour" : "vector", (int)t->len, t->s);
        else snprintf(buf, n, "%s '%.*s'", kinds[e->type], (int)t->len, t->s);
        break;
    }
    default: snprintf(buf, n, "'%c'", (char)t->type); break;
    }
    return buf;
}

void pv_expected(pv_parser *P, const char *what)
{
    char buf[128];
    pv_tok t = P->tok;
    if (t.type == TK_KW && t.kw >= K_UNSUPPORTED)
        pv_unsupported_kw(P, &t.pos, t.kw);
    if (t.type == TK_IDENT && t.sym && !t.sym->type)
        pv_fail(P, &t.pos, "Attempt to access uninitialized array element '%.*s'", (int)t.len, t.s);
    if (t.type == TK_IDENT) {
        pv_sym *e = t.sym ? t.sym : pv_sym_find(P, t.s, t.len);
        if (e && e->type == S_DEFERRED) pv_unusable(P, &t.pos, e);
    }
    pv_fail(P, &t.pos, "expected %s, found %s", what, pv_describe(P, &t, buf, sizeof buf));
}

/* ---- files ---- */
static const char *pv_dirname(pv_parser *P, const char *path)
{
    const char *slash = strrchr(path, '/');
    if (!slash) return ".";
    if (slash == path) return "/";
    return pv_strndup(P, path, (size_t)(slash - path));
}

/* Reads a whole regular file; NULL with *missing = 1 if it cannot be opened. */
char *pv_read_file(pv_parser *P, const pv_pos *pos, const char *path, size_t *len, int *missing)
{
    FILE *f;
    char *buf;
    size_t cap, n = 0, max = P->opt.max_file_size;
#ifndef _WIN32
    struct stat st;
    if (stat(path, &st) != 0) { *missing = 1; return NULL; }
    if (!S_ISREG(st.st_mode)) pv_fail(P, pos, "%s: not a regular file", path);
    if ((uintmax_t)st.st_size > (uintmax_t)max)
        pv_fail(P, pos, "%s: file larger than %lu bytes", path, (unsigned long)max);
    cap = (size_t)st.st_size + 1;
#else
    cap = 65536;
#endif
    *missing = 0;
    f = fopen(path, "rb");
    if (!f) { *missing = 1; return NULL; }
    if (cap < 4096) cap = 4096;   /* some files (in /proc) report no size */
    buf = (char *)pv_alloc(P, cap);
    for (;;) {
        size_t k = fread(buf + n, 1, cap - n - 1, f);
        n += k;
        if (k == 0) break;
        if (n + 1 == cap) {
            if (cap > max) { fclose(f); pv_fail(P, pos, "%s: file larger than %lu bytes", path, (unsigned long)max); }
            cap *= 2;
            buf = (char *)pv_realloc(P, buf, cap);
        }
    }
    if (ferror(f)) { fclose(f); pv_fail(P, pos, "%s: read error", path); }
    fclose(f);
    if (n > max) pv_fail(P, pos, "%s: file larger than %lu bytes", path, (unsigned long)max);
    buf[n] = 0;
    *len = n;
    return buf;
}

void pv_push_source(pv_parser *P, const char *name, char *buf, size_t len)
{
    pv_src *S = (pv_src *)pv_zalloc(P, sizeof *S);
    S->buf = buf;
    S->p = buf;
    S->end = buf + len;
    if (len >= 3 && (unsigned char)buf[0] == 0xef && (unsigned char)buf[1] == 0xbb && (unsigned char)buf[2] == 0xbf)
        S->p += 3;                 /* a UTF-8 byte order mark */
    S->line_start = S->p;
    S->line = 1;
    S->name = name;
    S->dir = pv_dirname(P, name);
    P->src[P->nsrc++] = S;
}

/* The end of an include file or of a macro's body: its #local identifiers go. */
static void pv_close_include(pv_parser *P)
{
    static const char *const what[] = { "#if", "#while", "#for", "#switch" };
    pv_src *S = P->src[P->nsrc - 1];
    if (P->ncond > 0 && P->cond[P->ncond - 1].nsrc == P->nsrc)
        pv_fail(P, &P->cond[P->ncond - 1].pos, "this %s has no #end in its %s",
                what[P->cond[P->ncond - 1].kind], S->macro ? "macro" : "file");
    pv_scope_drop(P, P->nsrc - 1);
    if (S->macro) {
        P->ok_decl = S->ok_decl;
        P->nmacro--;
    } else {
        if (!S->keep) pv_free(P, S->buf);
        S->buf = NULL;
        P->ninc--;
    }
    P->nsrc--;
}

static int pv_try_open(pv_parser *P, const pv_pos *pos, const char *dir, const char *name)
{
    size_t dl = dir ? strlen(dir) : 0, nl = strlen(name), len;
    char *path = (char *)pv_alloc(P, dl + nl + 2);
    char *buf;
    int missing;
    if (dir) { memcpy(path, dir, dl); path[dl] = '/'; memcpy(path + dl + 1, name, nl + 1); }
    else memcpy(path, name, nl + 1);
    buf = pv_read_file(P, pos, path, &len, &missing);
    if (!buf) { pv_free(P, path); return 0; }
    pv_push_source(P, path, buf, len);
    P->ninc++;
    return 1;
}

void pv_include(pv_parser *P, const pv_pos *pos, const char *name)
{
    static const char *const default_lib = "/usr/share/povray-3.7/include";
    const char *base = strrchr(name, '/');
    int pass, i;
    if (P->opt.no_includes) pv_fail(P, pos, "#include is disabled");
    if (P->ninc >= PV_MAX_INCLUDE) pv_fail(P, pos, "#include nested more than %d deep", PV_MAX_INCLUDE);
    if (++P->includes > PV_MAX_INCLUDES) pv_fail(P, pos, "more than %d #include directives", PV_MAX_INCLUDES);
    if (!*name) pv_fail(P, pos, "#include of an empty file name");
    base = base ? base + 1 : name;
    /* POV-Ray also tries the name with .inc appended when it has no extension */
    for (pass = 0; pass < (strchr(base, '.') ? 1 : 2); pass++) {
        const char *n = name;
        if (pass) {
            size_t l = strlen(name);
            char *t = (char *)pv_alloc(P, l + 5);
            memcpy(t, name, l); memcpy(t + l, ".inc", 5);
            n = t;
        }
        if (n[0] == '/') { if (pv_try_open(P, pos, NULL, n)) return; continue; }
        if (pv_try_open(P, pos, P->main_dir, n)) return;
        if (strcmp(P->src[P->nsrc - 1]->dir, P->main_dir) != 0 &&
            pv_try_open(P, pos, P->src[P->nsrc - 1]->dir, n)) return;
        if (P->opt.library_paths) {
            for (i = 0; i < P->opt.library_path_count; i++)
                if (P->opt.library_paths[i] && pv_try_open(P, pos, P->opt.library_paths[i], n)) return;
        } else if (pv_try_open(P, pos, default_lib, n)) return;
    }
    pv_fail(P, pos, "cannot find the include file \"%s\" (searched %s%s)", name, P->main_dir,
            P->opt.library_paths ? " and the library paths" : " and /usr/share/povray-3.7/include");
}

/* ---- the token stream, with directives done ---- */

void pv_next(pv_parser *P)
{
    if (P->ungot) { P->ungot = 0; return; }
    for (;;) {
        if (P->raw_pending) { P->tok = P->raw; P->raw_pending = 0; }
        else pv_lex(P, &P->tok);
        if (P->tok.type == TK_IDENT && pv_ident_hook(P)) continue;   /* a macro's body follows */
        if (P->tok.type != TK_DIR) return;
        pv_directive(P);
        if (P->ungot) { P->ungot = 0; return; }
    }
}

void pv_unget(pv_parser *P) { P->ungot = 1; }

int pv_is(pv_parser *P, int type)
{
    pv_next(P);
    if (P->tok.type == type) return 1;
    pv_unget(P);
    return 0;
}

int pv_is_kw(pv_parser *P, int kw)
{
    pv_next(P);
    if (P->tok.type == TK_KW && P->tok.kw == kw) return 1;
    pv_unget(P);
    return 0;
}

void pv_expect(pv_parser *P, int type)
{
    char what[8];
    pv_next(P);
    if (P->tok.type == type) return;
    snprintf(what, sizeof what, "'%c'", (char)type);
    pv_expected(P, what);
}

void pv_comma(pv_parser *P) { pv_is(P, ','); }

void pv_enter(pv_parser *P)
{
    if (++P->depth > PV_MAX_DEPTH) pv_fail(P, &P->tok.pos, "nested more than %d deep", PV_MAX_DEPTH);
}
void pv_leave(pv_parser *P) { P->depth--; }

/* An optional ';' after a #declare of an object or texture: looked at raw, so that a
   directive after it is not run from inside this one. */
void pv_optional_semicolon(pv_parser *P)
{
    if (P->ungot) {
        if (P->tok.type == ';') P->ungot = 0;
        return;
    }
    if (P->raw_pending) {
        if (P->raw.type == ';') P->raw_pending = 0;
        return;
    }
    pv_lex(P, &P->raw);
    if (P->raw.type != ';') P->raw_pending = 1;
}
