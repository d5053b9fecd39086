/* fileio.c - #fopen, #read, #write and #fclose.

   A file opened to read is read whole; #read takes its comma-separated floats, vectors
   (<a,b...>) and strings ("..."), and the file identifier becomes undefined when the file
   has nothing more after a value (defined(F) is how scenes find its end). A file opened to
   write or append is gathered in memory and written whole when it is closed, by #fclose or
   at the end of the scene: an error leaves it unwritten. As POV-Ray's restricted file I/O
   (its installed default: read+write only "."), rt writes only names without a folder,
   into the working directory. Floats are written as %g, vectors as <%g,...> with a space
   after them, as POV-Ray writes them. */
#include "pv.h"

#include <stdio.h>
#include <stdlib.h>
#include <string.h>

typedef struct pv_file {
    int mode;                      /* 'r', 'w' or 'a' */
    char *path;
    char *buf;                     /* read: the file; write: the text so far */
    size_t len, cap;
    const char *p, *line_start;    /* read: where the next value starts */
    int line;
    int open;
    int eof;                       /* read: nothing follows the last value */
    struct pv_file *next;          /* in P->files */
} pv_file;

/* read and write, directive names without '#' */
static int pv_is_mode(const pv_tok *t, const char *word)
{
    return t->type == TK_KW && t->kw >= K_DIRWORD && t->kw < K_UNSUPPORTED && strcmp(pv_kw_name(t->kw), word) == 0;
}

/* Whole or not at all: into a temporary file beside it, then renamed over it. */
static void pv_file_flush(pv_parser *P, pv_file *f, const pv_pos *pos)
{
    size_t n = strlen(f->path);
    char *tmp = (char *)pv_alloc(P, n + 8);
    FILE *o;
    int ok;
    f->open = 0;
    memcpy(tmp, f->path, n);
    memcpy(tmp + n, ".rt-tmp", 8);
    o = fopen(tmp, "wb");
    if (!o) pv_fail(P, pos, "cannot write \"%s\"", f->path);
    ok = fwrite(f->buf, 1, f->len, o) == f->len;
    ok = (fclose(o) == 0) && ok;
    if (!ok || rename(tmp, f->path) != 0) {
        remove(tmp);
        pv_fail(P, pos, "cannot write \"%s\"", f->path);
    }
    pv_free(P, tmp);
}

static void pv_file_close(pv_parser *P, pv_file *f, const pv_pos *pos)
{
    if (!f->open) return;
    if (f->mode != 'r') pv_file_flush(P, f, pos);
    f->open = 0;
}

void pv_files_close(pv_parser *P)
{
    pv_file *f;
    for (f = (pv_file *)P->files; f; f = f->next) pv_file_close(P, f, NULL);
}

/* The file identifier after #fopen, #fclose, #read or #write: its symbol, or NULL */
static pv_sym *pv_file_name(pv_parser *P, pv_tok *name)
{
    P->no_expand = 1;
    pv_next(P);
    P->no_expand = 0;
    if (P->tok.type == TK_KW)
        pv_fail(P, &P->tok.pos, "'%s' is a reserved word and cannot be a file identifier", pv_kw_name(P->tok.kw));
    if (P->tok.type != TK_IDENT || P->tok.sym) pv_expected(P, "a file identifier");
    *name = P->tok;
    return pv_sym_find(P, name->s, name->len);
}

static void pv_fopen(pv_parser *P, const pv_pos *at)
{
    pv_tok name, mode;
    pv_sym *e = pv_file_name(P, &name);
    pv_file *f;
    char *file;
    int ok = P->ok_decl;
    if (P->opt.no_includes) pv_fail(P, at, "#fopen is disabled");
    P->ok_decl = 0;
    file = pv_string(P);
    P->ok_decl = ok;
    pv_next(P);
    mode = P->tok;
    if (!pv_is_mode(&mode, "read") && !pv_is_mode(&mode, "write") &&
        !(mode.type == TK_KW && mode.kw == K_append))
        pv_expected(P, "read, write or append");
    if (!*file) pv_fail(P, at, "#fopen of an empty file name");
    if (e && e->type == S_FILE) pv_file_close(P, (pv_file *)e->ptr, at);
    f = (pv_file *)pv_zalloc(P, sizeof *f);
    f->mode = pv_is_mode(&mode, "read") ? 'r' : pv_is_mode(&mode, "write") ? 'w' : 'a';
    if (f->mode == 'r') {
        /* the working directory (where #write puts files), then as #include looks */
        const char *dirs[3];
        int i, nd = 0, missing = 1;
        dirs[nd++] = NULL;
        if (file[0] != '/') {
            dirs[nd++] = P->main_dir;
            dirs[nd++] = P->src[P->nsrc - 1]->dir;
        }
        for (i = 0; i < nd && missing; i++) {
            size_t dl = dirs[i] ? strlen(dirs[i]) : 0, fl = strlen(file);
            char *path = (char *)pv_alloc(P, dl + fl + 2);
            if (dirs[i]) { memcpy(path, dirs[i], dl); path[dl] = '/'; memcpy(path + dl + 1, file, fl + 1); }
            else memcpy(path, file, fl + 1);
            f->buf = pv_read_file(P, at, path, &f->len, &missing);
            if (missing) pv_free(P, path);
            else f->path = path;
        }
        if (missing) pv_fail(P, at, "#fopen: cannot open \"%s\" to read", file);
        f->p = f->line_start = f->buf;
        f->line = 1;
    } else {
        if (P->opt.no_file_writes) pv_fail(P, at, "#fopen to write is disabled");
        if (strchr(file, '/') || strcmp(file, ".") == 0 || strcmp(file, "..") == 0)
            pv_fail(P, at, "#fopen \"%s\" %s: rt writes files only into the working directory "
                    "(a name without a folder), as POV-Ray's restricted file I/O", file,
                    f->mode == 'w' ? "write" : "append");
        f->path = file;
        if (f->mode == 'a') {
            int missing;
            f->buf = pv_read_file(P, at, file, &f->len, &missing);
            if (missing) f->len = 0;
            f->cap = f->len + 1;
        }
    }
    f->open = 1;
    f->next = (pv_file *)P->files;
    P->files = f;
    if (!e) e = pv_sym_define(P, name.s, name.len, 0);
    e->type = S_FILE;
    e->ptr = f;
    e->num.n = 0;
}

static void pv_fclose(pv_parser *P)
{
    pv_tok name;
    pv_sym *e = pv_file_name(P, &name);
    if (!e || !e->type) return;    /* a file read to its end is already closed */
    if (e->type != S_FILE) pv_fail(P, &name.pos, "'%.*s' is not a file identifier", (int)name.len, name.s);
    pv_file_close(P, (pv_file *)e->ptr, &name.pos);
    pv_sym_unlink(P, e);
}

static pv_file *pv_file_arg(pv_parser *P, int mode, pv_sym **sym)
{
    pv_tok name;
    pv_sym *e;
    pv_file *f;
    pv_expect(P, '(');
    e = pv_file_name(P, &name);
    if (!e || e->type != S_FILE)
        pv_fail(P, &name.pos, "'%.*s' is not an open file", (int)name.len, name.s);
    f = (pv_file *)e->ptr;
    if (!f->open) pv_fail(P, &name.pos, "'%.*s' is closed", (int)name.len, name.s);
    if ((mode == 'r') != (f->mode == 'r'))
        pv_fail(P, &name.pos, "'%.*s' is open to %s", (int)name.len, name.s, f->mode == 'r' ? "read" : "write");
    *sym = e;
    return f;
}

/* ---- #write ---- */
static void pv_out(pv_parser *P, pv_file *f, const char *s, size_t n)
{
    if (f->len + n + 1 > f->cap) {
        size_t cap = f->cap ? f->cap : 256;
        while (cap < f->len + n + 1) cap *= 2;
        if (cap > P->opt.max_file_size) pv_fail(P, NULL, "#write: \"%s\" larger than %lu bytes", f->path, (unsigned long)P->opt.max_file_size);
        f->buf = (char *)pv_realloc(P, f->buf, cap);
        f->cap = cap;
    }
    memcpy(f->buf + f->len, s, n);
    f->len += n;
}

static void pv_write(pv_parser *P)
{
    pv_sym *e;
    pv_file *f = pv_file_arg(P, 'w', &e);
    int ok = P->ok_decl;
    P->ok_decl = 0;
    for (;;) {
        pv_next(P);
        if (P->tok.type == ')') break;
        if (P->tok.type == ',') continue;
        if (pv_starts_string(P, &P->tok)) {
            char *s;
            pv_unget(P);
            s = pv_string(P);
            pv_out(P, f, s, strlen(s));
            pv_free(P, s);
        } else if (pv_starts_expr(P, &P->tok)) {
            pv_val v;
            char num[40];
            int i;
            pv_unget(P);
            pv_express(P, &v);
            if (v.n > 1) pv_out(P, f, "<", 1);
            for (i = 0; i < v.n; i++) {
                int k = snprintf(num, sizeof num, "%g", v.v[i]);
                if (i) pv_out(P, f, ",", 1);
                pv_out(P, f, num, (size_t)k);
            }
            if (v.n > 1) pv_out(P, f, "> ", 2);
        } else pv_expected(P, "a string, a float, a vector or ')' in #write");
    }
    P->ok_decl = ok;
}

/* ---- #read ---- */
static void pv_data_pos(const pv_file *f, const char *p, pv_pos *pos)
{
    const char *q, *ls = f->line_start;
    int line = f->line;
    for (q = f->line_start; q < p; q++)
        if (*q == '\n') { line++; ls = q + 1; }
    pos->file = f->path;
    pos->line = line;
    pos->col = (int)(p - ls) + 1;
}

static const char *pv_data_space(const pv_file *f, const char *p)
{
    const char *end = f->buf + f->len;
    for (;;) {
        while (p < end && (*p == ' ' || *p == '\t' || *p == '\r' || *p == '\n' || *p == '\f' || *p == '\v')) p++;
        if (p + 1 < end && p[0] == '/' && p[1] == '/') {
            while (p < end && *p != '\n') p++;
        } else if (p + 1 < end && p[0] == '/' && p[1] == '*') {
            const char *c = p + 2;
            while (c + 1 < end && !(c[0] == '*' && c[1] == '/')) c++;
            p = c + 1 < end ? c + 2 : end;
        } else return p;
    }
}

static void pv_data_fail(pv_parser *P, const pv_file *f, const char *p, const char *what) PV_NORETURN;
static void pv_data_fail(pv_parser *P, const pv_file *f, const char *p, const char *what)
{
    pv_pos pos;
    pv_data_pos(f, p, &pos);
    pv_fail(P, &pos, "#read: expected %s", what);
}

static double pv_data_number(pv_parser *P, const pv_file *f, const char **pp)
{
    const char *p = pv_data_space(f, *pp), *end = f->buf + f->len, *q = p;
    char tmp[64];
    size_t n;
    char *stop;
    double v;
    if (q < end && (*q == '-' || *q == '+')) q = pv_data_space(f, q + 1);
    if (!(q < end && ((*q >= '0' && *q <= '9') || *q == '.'))) pv_data_fail(P, f, p, "a number, a vector or a string");
    for (n = 0; q + n < end && n < sizeof tmp - 1 &&
                (strchr("0123456789.eE", q[n]) || ((q[n] == '-' || q[n] == '+') && n && (q[n - 1] == 'e' || q[n - 1] == 'E'))); n++)
        tmp[n] = q[n];
    tmp[n] = 0;
    v = strtod(tmp, &stop);
    if (stop == tmp) pv_data_fail(P, f, p, "a number");
    *pp = q + (stop - tmp);
    return *p == '-' ? -v : v;
}

/* One value at f->p into out; 0 at the end of the file. */
static int pv_data_value(pv_parser *P, pv_file *f, pv_sym *out)
{
    const char *end = f->buf + f->len, *p = pv_data_space(f, f->p);
    if (p >= end) return 0;
    if (*p == '"') {
        const char *s = p + 1;
        char *d, *o;
        while (s < end && *s != '"' && *s != '\n') s += (*s == '\\' && s + 1 < end) ? 2 : 1;
        if (s >= end || *s != '"') pv_data_fail(P, f, p, "the closing '\"' of this string");
        d = o = (char *)pv_alloc(P, (size_t)(s - p));
        for (p++; p < s; p++) {
            if (*p == '\\' && p + 1 < s) {
                p++;
                switch (*p) {
                case 'n': *o++ = '\n'; break;
                case 't': *o++ = '\t'; break;
                case 'r': *o++ = '\r'; break;
                default: *o++ = *p; break;
                }
            } else *o++ = *p;
        }
        *o = 0;
        out->type = S_STR;
        out->ptr = d;
        p = s + 1;
    } else if (*p == '<') {
        const char *at = p;
        out->type = S_NUM;
        out->num.n = 0;
        p++;
        for (;;) {
            if (out->num.n == 5) pv_data_fail(P, f, at, "a vector of at most 5 components");
            out->num.v[out->num.n++] = pv_data_number(P, f, &p);
            p = pv_data_space(f, p);
            if (p < end && *p == ',') { p++; continue; }
            if (p < end && *p == '>') { p++; break; }
            pv_data_fail(P, f, p, "',' or '>' in this vector");
        }
        if (out->num.n < 2) pv_data_fail(P, f, at, "a vector of 2 or more components");
    } else {
        out->type = S_NUM;
        out->num.n = 1;
        out->num.v[0] = pv_data_number(P, f, &p);
    }
    /* the comma after it, if any; nothing at all: the end (after a comma, POV-Ray finds the
       end only at the next #read) */
    p = pv_data_space(f, p);
    if (p >= end) f->eof = 1;
    else if (*p == ',') p++;
    else if (p < end && *p != '"' && *p != '<' && *p != '-' && *p != '+' && *p != '.' && !(*p >= '0' && *p <= '9'))
        pv_data_fail(P, f, p, "',' or the next value");
    for (; f->p < p; f->p++)
        if (*f->p == '\n') { f->line++; f->line_start = f->p + 1; }
    return 1;
}

static void pv_read(pv_parser *P)
{
    pv_sym *fe;
    pv_file *f = pv_file_arg(P, 'r', &fe);
    int at_end = 0;
    for (;;) {
        pv_tok name;
        pv_sym v, *e;
        P->no_expand = 1;
        pv_next(P);
        P->no_expand = 0;
        if (P->tok.type == ')') break;
        if (P->tok.type == ',') continue;
        if (P->tok.type == TK_KW)
            pv_fail(P, &P->tok.pos, "'%s' is a reserved word and cannot be read into", pv_kw_name(P->tok.kw));
        if (P->tok.type != TK_IDENT || P->tok.sym) pv_expected(P, "an identifier to read into");
        name = P->tok;
        if (at_end) continue;          /* past the end: left as they are */
        memset(&v, 0, sizeof v);
        if (!pv_data_value(P, f, &v)) { at_end = 1; continue; }
        /* as #declare: the innermost visible one, else a new global */
        e = pv_sym_find(P, name.s, name.len);
        if (!e) e = pv_sym_define(P, name.s, name.len, 0);
        while (e->ref) e = e->ref;
        e->type = v.type;
        e->num = v.num;
        e->ptr = v.ptr;
        if (f->eof) at_end = 1;
    }
    if (at_end) {
        pv_file_close(P, f, NULL);
        pv_sym_unlink(P, fe);
    }
}

int pv_file_directive(pv_parser *P, const pv_tok *d)
{
    switch (d->kw) {
    case D_fopen: pv_fopen(P, &d->pos); return 1;
    case D_fclose: pv_fclose(P); return 1;
    case D_write: pv_write(P); return 1;
    case D_read: pv_read(P); return 1;
    }
    return 0;
}
