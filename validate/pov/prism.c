/* prism.c - prism, polygon and text: POV-Ray's outlines, read here and built as
   examples/rt_shapes.h prisms (rt_prism: closed curves swept along y).

   prism    its points, spline and sweep as POV-Ray reads them, in the x-z plane.
   polygon  its points in their plane, which a matrix takes to the prism's x-z plane.
   text     the glyph outlines of a TrueType font (FreeType reads the file), laid out as
            POV-Ray 3.7 lays them out, one piece per glyph, in the x-y plane from z = 0 to
            the thickness. */
#include "pv.h"

#include "examples/rt_shapes.h"

#include <ft2build.h>
#include FT_FREETYPE_H
#include FT_OUTLINE_H

#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

/* A growing list of segments and pieces, in pv_alloc memory until kept. */
typedef struct pv_outline {
    pv_parser *P;
    rt_prism_seg *segs;
    rt_prism_piece *pieces;
    int nsegs, capsegs, npieces, cappieces;
} pv_outline;

static void pv_ol_seg(pv_outline *o, int degree, const double (*p)[2])
{
    rt_prism_seg *g;
    int k;
    if (o->nsegs == o->capsegs) {
        int cap = o->capsegs ? 2 * o->capsegs : 64;
        rt_prism_seg *n = (rt_prism_seg *)pv_alloc(o->P, (size_t)cap * sizeof *n);
        if (o->nsegs) memcpy(n, o->segs, (size_t)o->nsegs * sizeof *n);
        pv_free(o->P, o->segs);
        o->segs = n; o->capsegs = cap;
    }
    g = &o->segs[o->nsegs++];
    memset(g, 0, sizeof *g);
    g->degree = degree;
    for (k = 0; k <= degree; k++) { g->p[k][0] = p[k][0]; g->p[k][1] = p[k][1]; }
}

static void pv_ol_piece(pv_outline *o, int first, double h1, double h2)
{
    rt_prism_piece *q;
    if (o->nsegs == first) return;
    if (o->npieces == o->cappieces) {
        int cap = o->cappieces ? 2 * o->cappieces : 16;
        rt_prism_piece *n = (rt_prism_piece *)pv_alloc(o->P, (size_t)cap * sizeof *n);
        if (o->npieces) memcpy(n, o->pieces, (size_t)o->npieces * sizeof *n);
        pv_free(o->P, o->pieces);
        o->pieces = n; o->cappieces = cap;
    }
    q = &o->pieces[o->npieces++];
    memset(q, 0, sizeof *q);
    q->first = first; q->count = o->nsegs - first;
    if (h1 > h2) { double t = h1; h1 = h2; h2 = t; }
    q->h1 = h1; q->h2 = h2;
}

/* The outline kept for the scene's lifetime, as the node's prism. */
static void pv_ol_keep(pv_outline *o, pv_node *n, int conic, int open)
{
    rt_prism *pr = (rt_prism *)pv_keep(o->P, sizeof *pr);
    pr->segs = (rt_prism_seg *)pv_keep(o->P, (size_t)(o->nsegs ? o->nsegs : 1) * sizeof *pr->segs);
    pr->pieces = (rt_prism_piece *)pv_keep(o->P, (size_t)(o->npieces ? o->npieces : 1) * sizeof *pr->pieces);
    if (o->nsegs) memcpy(pr->segs, o->segs, (size_t)o->nsegs * sizeof *pr->segs);
    if (o->npieces) memcpy(pr->pieces, o->pieces, (size_t)o->npieces * sizeof *pr->pieces);
    pr->nsegs = o->nsegs; pr->npieces = o->npieces;
    pr->conic = conic; pr->open = open;
    pv_free(o->P, o->segs); pv_free(o->P, o->pieces);
    n->prism = pr;
}

static int pv_same2(const double *a, const double *b) { return fabs(a[0] - b[0]) < 1e-10 && fabs(a[1] - b[1]) < 1e-10; }

/* ---- prism ---- */
enum { PV_LINEAR, PV_QUADRATIC, PV_CUBIC, PV_BEZIER };

/* The segments of POV-Ray's point list: sub-curves end where a segment's end point is the
   sub-curve's first point on the curve; linear ones are closed where the list is not. */
static void pv_prism_curves(pv_parser *P, const pv_pos *pos, pv_outline *o, int spline, double (*pt)[2], int n)
{
    double b[4][2];
    int i = 0, st = 0, closed = 1, k;
    switch (spline) {
    case PV_LINEAR:
        for (i = 0; i + 1 < n; i++) {
            memcpy(b[0], pt[i], sizeof b[0]); memcpy(b[1], pt[i + 1], sizeof b[1]);
            pv_ol_seg(o, 1, (const double (*)[2])b);
            if (pv_same2(pt[i + 1], pt[st])) { st = i + 2; i++; }
        }
        if (st < n) {                 /* the open end: closed, as POV-Ray does */
            pv_warn(P, pos, "linear prism not closed; closing it (as POV-Ray does)");
            memcpy(b[0], pt[n - 1], sizeof b[0]); memcpy(b[1], pt[st], sizeof b[1]);
            if (!pv_same2(b[0], b[1])) pv_ol_seg(o, 1, (const double (*)[2])b);
        }
        return;
    case PV_QUADRATIC:
        while (i + 2 < n) {
            /* P[i] sets the tangent, the segment runs P[i+1] -> P[i+2] */
            for (k = 0; k < 2; k++) {
                b[0][k] = pt[i + 1][k];
                b[1][k] = pt[i + 1][k] + 0.25 * (pt[i + 2][k] - pt[i][k]);
                b[2][k] = pt[i + 2][k];
            }
            pv_ol_seg(o, 2, (const double (*)[2])b);
            closed = pv_same2(pt[i + 2], pt[st + 1]);
            if (closed) { st = i + 3; i = st; } else i++;
        }
        break;
    case PV_CUBIC:
        while (i + 3 < n) {
            /* Catmull-Rom from P[i+1] to P[i+2] */
            for (k = 0; k < 2; k++) {
                b[0][k] = pt[i + 1][k];
                b[1][k] = pt[i + 1][k] + (pt[i + 2][k] - pt[i][k]) / 6;
                b[2][k] = pt[i + 2][k] - (pt[i + 3][k] - pt[i + 1][k]) / 6;
                b[3][k] = pt[i + 2][k];
            }
            pv_ol_seg(o, 3, (const double (*)[2])b);
            closed = pv_same2(pt[i + 2], pt[st + 1]);
            if (closed) { st = i + 4; i = st; } else i++;
        }
        break;
    default:
        for (i = 0; i + 3 < n; i += 4) {
            memcpy(b, pt + i, sizeof b);
            pv_ol_seg(o, 3, (const double (*)[2])b);
        }
        closed = 1;
        break;
    }
    if (!closed || (st < n && spline != PV_BEZIER)) pv_warn(P, pos, "prism not closed (POV-Ray warns too)");
}

static pv_node *pv_parse_prism(pv_parser *P, const pv_pos *pos)
{
    pv_node *n = pv_node_new(P, N_PRISM, pos);
    pv_outline o;
    double h1, h2, (*pt)[2];
    int spline = PV_LINEAR, conic = 0, open = 0, np, i, min;
    memset(&o, 0, sizeof o);
    o.P = P;
    n->g[0] = 0;
    pv_expect(P, '{');
    pv_enter(P);
    for (;;) {
        pv_next(P);
        if (P->tok.type != TK_KW) break;
        if (P->tok.kw == K_linear_sweep) conic = 0;
        else if (P->tok.kw == K_conic_sweep) conic = 1;
        else if (P->tok.kw == K_linear_spline) spline = PV_LINEAR;
        else if (P->tok.kw == K_quadratic_spline) spline = PV_QUADRATIC;
        else if (P->tok.kw == K_cubic_spline) spline = PV_CUBIC;
        else if (P->tok.kw == K_bezier_spline) spline = PV_BEZIER;
        else break;
    }
    pv_unget(P);
    h1 = pv_float(P); pv_comma(P);
    h2 = pv_float(P); pv_comma(P);
    np = (int)pv_float(P);
    min = spline == PV_LINEAR ? 3 : spline == PV_QUADRATIC ? 5 : spline == PV_CUBIC ? 6 : 4;
    if (np < min || np > 1000000)
        pv_fail(P, pos, "a prism with this spline needs at least %d points, not %d", min, np);
    if (spline == PV_BEZIER && np % 4) pv_fail(P, pos, "a bezier_spline prism needs 4 points per segment, not %d in all", np);
    pt = (double (*)[2])pv_alloc(P, (size_t)np * sizeof *pt);
    for (i = 0; i < np; i++) {
        double v[3];
        pv_comma(P);
        pv_vector(P, v);
        pt[i][0] = v[0]; pt[i][1] = v[1];
    }
    pv_prism_curves(P, pos, &o, spline, pt, np);
    pv_free(P, pt);
    if (conic && (h1 == h2)) pv_fail(P, pos, "a conic_sweep prism needs two different heights");
    pv_ol_piece(&o, 0, h1, h2);
    for (;;) {
        pv_next(P);
        if (P->tok.type == '}') break;
        if (P->tok.type == TK_KW && P->tok.kw == K_open) { open = 1; continue; }
        if (P->tok.type == TK_KW && P->tok.kw == K_sturm) {
            pv_next(P);                /* an optional bool; the roots are found exactly anyway */
            pv_unget(P);
            if (pv_starts_expr(P, &P->tok)) (void)pv_float(P);
            continue;
        }
        if (!pv_object_mod(P, n)) pv_expected(P, "an object modifier or '}' in the prism");
    }
    pv_ol_keep(&o, n, conic, open);
    pv_leave(P);
    return n;
}

/* ---- polygon ---- */
static pv_node *pv_parse_polygon(pv_parser *P, const pv_pos *pos)
{
    pv_node *n = pv_node_new(P, N_PRISM, pos);
    pv_outline o;
    double (*pt)[3], nr[3] = {0, 0, 0}, e1[3], e2[3], l, size = 0, b[2][2];
    int np, i, k, st = 0;
    memset(&o, 0, sizeof o);
    o.P = P;
    n->g[0] = 1;
    pv_expect(P, '{');
    pv_enter(P);
    np = (int)pv_float(P);
    if (np < 3 || np > 1000000) pv_fail(P, pos, "a polygon needs at least 3 points, not %d", np);
    pt = (double (*)[3])pv_alloc(P, (size_t)(np + 1) * sizeof *pt);
    for (i = 0; i < np; i++) { pv_comma(P); pv_vector(P, pt[i]); }
    /* the plane: Newell's normal over the whole list */
    for (i = 0; i < np; i++) {
        const double *a = pt[i], *c = pt[(i + 1) % np];
        nr[0] += (a[1] - c[1]) * (a[2] + c[2]);
        nr[1] += (a[2] - c[2]) * (a[0] + c[0]);
        nr[2] += (a[0] - c[0]) * (a[1] + c[1]);
        for (k = 0; k < 3; k++) size = fabs(a[k] - pt[0][k]) > size ? fabs(a[k] - pt[0][k]) : size;
    }
    l = pv_len3(nr);
    if (!(l > 0)) pv_fail(P, pos, "the polygon's points are all on one line");
    for (k = 0; k < 3; k++) nr[k] /= l;
    /* e1 along the largest-area-free axis: any unit vector across the normal */
    if (fabs(nr[0]) < 0.9) { e1[0] = 0; e1[1] = nr[2]; e1[2] = -nr[1]; }
    else { e1[0] = -nr[2]; e1[1] = 0; e1[2] = nr[0]; }
    l = pv_len3(e1);
    for (k = 0; k < 3; k++) e1[k] /= l;
    e2[0] = nr[1] * e1[2] - nr[2] * e1[1]; e2[1] = nr[2] * e1[0] - nr[0] * e1[2]; e2[2] = nr[0] * e1[1] - nr[1] * e1[0];
    for (i = 0; i < np; i++) {
        double d[3], h;
        for (k = 0; k < 3; k++) d[k] = pt[i][k] - pt[0][k];
        h = d[0] * nr[0] + d[1] * nr[1] + d[2] * nr[2];
        if (fabs(h) > 1e-6 * (size + 1)) pv_fail(P, pos, "the polygon's points are not in one plane");
    }
    /* (u, v) in the plane; sub-polygons close at their first point, the last one is closed */
    for (i = 0; i < np; i++) {
        int j = i + 1 < np ? i + 1 : -1, k2;
        double a[3], c[3];
        if (j < 0) {
            if (st < np - 1 || !(fabs(pt[i][0] - pt[st][0]) < 1e-10 && fabs(pt[i][1] - pt[st][1]) < 1e-10 && fabs(pt[i][2] - pt[st][2]) < 1e-10)) {
                if (st <= np - 1 && i != st) {
                    pv_warn(P, pos, "polygon not closed; closing it (as POV-Ray does)");
                    j = st;
                }
            }
            if (j < 0) break;
        }
        for (k2 = 0; k2 < 3; k2++) { a[k2] = pt[i][k2] - pt[0][k2]; c[k2] = pt[j][k2] - pt[0][k2]; }
        b[0][0] = a[0] * e1[0] + a[1] * e1[1] + a[2] * e1[2]; b[0][1] = a[0] * e2[0] + a[1] * e2[1] + a[2] * e2[2];
        b[1][0] = c[0] * e1[0] + c[1] * e1[1] + c[2] * e1[2]; b[1][1] = c[0] * e2[0] + c[1] * e2[1] + c[2] * e2[2];
        if (!pv_same2(b[0], b[1])) pv_ol_seg(&o, 1, (const double (*)[2])b);
        if (j == st) break;
        if (fabs(pt[j][0] - pt[st][0]) < 1e-10 && fabs(pt[j][1] - pt[st][1]) < 1e-10 && fabs(pt[j][2] - pt[st][2]) < 1e-10) {
            st = j + 1;
            i = j;                     /* the next sub-polygon starts after the closing point */
        }
    }
    pv_ol_piece(&o, 0, 0, 0);
    /* object space (u, h, v) to the plane: x = p0 + u e1 + h n + v e2 */
    for (k = 0; k < 3; k++) {
        n->m[k][0] = e1[k]; n->m[k][1] = nr[k]; n->m[k][2] = e2[k]; n->m[k][3] = pt[0][k];
    }
    pv_free(P, pt);
    pv_object_mods(P, n, "an object modifier or '}' in the polygon");
    pv_leave(P);
    pv_ol_keep(&o, n, 0, 0);
    return n;
}

/* ---- text ---- */
/* A glyph's contours as segments, from the outline's points (TrueType: on-curve points and
   quadratic controls; two controls in a row imply the on-curve point halfway, taken exactly
   here rather than in whole font units; CFF: cubic controls in pairs). */
static int pv_glyph_outline(pv_outline *o, const FT_Outline *ol, double scale, double dx)
{
    int c, start = 0;
    for (c = 0; c < ol->n_contours; c++) {
        int end = ol->contours[c], n = end - start + 1, i, first = -1;
        double cur[2], ctl[3][2];
        int nctl = 0, cubic = 0;
        if (n < 2) { start = end + 1; continue; }
        for (i = 0; i < n; i++)
            if (FT_CURVE_TAG(ol->tags[start + i]) == FT_CURVE_TAG_ON) { first = i; break; }
        if (first < 0) {               /* all controls: start halfway between the last and the first */
            const FT_Vector *p = &ol->points[end], *q = &ol->points[start];
            cur[0] = 0.5 * ((double)p->x + (double)q->x) * scale + dx;
            cur[1] = 0.5 * ((double)p->y + (double)q->y) * scale;
            first = 0;
        } else {
            cur[0] = (double)ol->points[start + first].x * scale + dx;
            cur[1] = (double)ol->points[start + first].y * scale;
        }
        {
            double begin[2];
            begin[0] = cur[0]; begin[1] = cur[1];
            for (i = 1; i <= n; i++) {
                int k = start + (first + i) % n, tag = FT_CURVE_TAG(ol->tags[k]);
                double p[2], b[4][2];
                p[0] = (double)ol->points[k].x * scale + dx;
                p[1] = (double)ol->points[k].y * scale;
                if (i == n && FT_CURVE_TAG(ol->tags[start + first]) != FT_CURVE_TAG_ON) {
                    p[0] = begin[0]; p[1] = begin[1]; tag = FT_CURVE_TAG_ON;
                }
                if (tag == FT_CURVE_TAG_ON) {
                    b[0][0] = cur[0]; b[0][1] = cur[1];
                    if (nctl == 0) {
                        b[1][0] = p[0]; b[1][1] = p[1];
                        if (!pv_same2(b[0], b[1])) pv_ol_seg(o, 1, (const double (*)[2])b);
                    } else if (!cubic && nctl == 1) {
                        memcpy(b[1], ctl[0], sizeof b[1]); b[2][0] = p[0]; b[2][1] = p[1];
                        pv_ol_seg(o, 2, (const double (*)[2])b);
                    } else if (cubic && nctl == 2) {
                        memcpy(b[1], ctl[0], sizeof b[1]); memcpy(b[2], ctl[1], sizeof b[2]);
                        b[3][0] = p[0]; b[3][1] = p[1];
                        pv_ol_seg(o, 3, (const double (*)[2])b);
                    } else return 0;
                    cur[0] = p[0]; cur[1] = p[1];
                    nctl = 0; cubic = 0;
                } else if (tag == FT_CURVE_TAG_CONIC) {
                    if (cubic) return 0;
                    if (nctl == 1) {           /* the implied on-curve point */
                        double mid[2];
                        mid[0] = 0.5 * (ctl[0][0] + p[0]); mid[1] = 0.5 * (ctl[0][1] + p[1]);
                        b[0][0] = cur[0]; b[0][1] = cur[1];
                        memcpy(b[1], ctl[0], sizeof b[1]); memcpy(b[2], mid, sizeof b[2]);
                        pv_ol_seg(o, 2, (const double (*)[2])b);
                        cur[0] = mid[0]; cur[1] = mid[1];
                        nctl = 0;
                    }
                    ctl[nctl][0] = p[0]; ctl[nctl][1] = p[1]; nctl++;
                    if (i == n) {              /* the contour closes through a control */
                        b[0][0] = cur[0]; b[0][1] = cur[1];
                        memcpy(b[1], ctl[0], sizeof b[1]); memcpy(b[2], begin, sizeof b[2]);
                        pv_ol_seg(o, 2, (const double (*)[2])b);
                    }
                } else {
                    if (nctl >= 2 || (nctl == 1 && !cubic)) return 0;
                    cubic = 1;
                    ctl[nctl][0] = p[0]; ctl[nctl][1] = p[1]; nctl++;
                }
            }
        }
        start = end + 1;
    }
    return 1;
}

/* The font file's bytes: found as POV-Ray finds it (the scene's folder, the including
   file's, the library paths), also with .ttf appended. */
static char *pv_font_file(pv_parser *P, const pv_pos *pos, const char *name, size_t *len)
{
    static const char *const default_lib = "/usr/share/povray-3.7/include";
    const char *dirs[64];
    int nd = 0, pass, i, missing;
    dirs[nd++] = P->main_dir;
    if (P->nsrc > 0 && strcmp(P->src[P->nsrc - 1]->dir, P->main_dir) != 0) dirs[nd++] = P->src[P->nsrc - 1]->dir;
    if (P->opt.library_paths) {
        for (i = 0; i < P->opt.library_path_count && nd < 64; i++)
            if (P->opt.library_paths[i]) dirs[nd++] = P->opt.library_paths[i];
    } else dirs[nd++] = default_lib;
    for (pass = 0; pass < 2; pass++) {
        size_t nl = strlen(name);
        for (i = 0; i < (name[0] == '/' ? 1 : nd); i++) {
            size_t dl = name[0] == '/' ? 0 : strlen(dirs[i]);
            char *path = (char *)pv_alloc(P, dl + nl + 6), *buf;
            if (dl) { memcpy(path, dirs[i], dl); path[dl] = '/'; memcpy(path + dl + 1, name, nl + 1); }
            else memcpy(path, name, nl + 1);
            if (pass) strcat(path, ".ttf");
            buf = pv_read_file(P, pos, path, len, &missing);
            pv_free(P, path);
            if (buf) return buf;
        }
    }
    pv_fail(P, pos, "cannot find the font \"%s\" (searched %s%s)", name, P->main_dir,
            P->opt.library_paths ? " and the library paths" : " and /usr/share/povray-3.7/include");
    return NULL;
}

/* The next code point of a UTF-8 string (a stray byte stands for itself). */
static unsigned long pv_utf8(const unsigned char **s)
{
    const unsigned char *p = *s;
    unsigned long c = *p++;
    int more = c >= 0xf0 && c < 0xf8 ? 3 : c >= 0xe0 ? 2 : c >= 0xc0 ? 1 : 0, i;
    if (c >= 0xf8) more = 0;
    if (more) {
        unsigned long v = c & (0x3f >> more);
        for (i = 0; i < more; i++) {
            if ((p[i] & 0xc0) != 0x80) { *s = *s + 1; return c; }
            v = v << 6 | (p[i] & 0x3f);
        }
        p += more;
        c = v;
    }
    *s = p;
    return c;
}

static void pv_text_glyphs(pv_parser *P, const pv_pos *pos, pv_outline *o, const char *font,
                           const char *str, double thick, const double off[3])
{
    FT_Library lib;
    FT_Face face;
    size_t len;
    char *buf = pv_font_file(P, pos, font, &len);
    const unsigned char *s = (const unsigned char *)str;
    double pen[2] = {0, 0}, upem;
    FT_UInt prev = 0;
    int first = 1, err;
    if (FT_Init_FreeType(&lib)) pv_fail(P, pos, "FreeType did not start");
    err = FT_New_Memory_Face(lib, (const FT_Byte *)buf, (FT_Long)len, 0, &face);
    if (err || !face->units_per_EM) {
        FT_Done_FreeType(lib);
        pv_fail(P, pos, "%s: not a font FreeType reads (error %d)", font, err);
    }
    if (FT_Select_Charmap(face, FT_ENCODING_UNICODE) && face->num_charmaps > 0) FT_Set_Charmap(face, face->charmaps[0]);
    upem = face->units_per_EM;
    while (*s) {
        unsigned long code = pv_utf8(&s);
        FT_UInt gi = FT_Get_Char_Index(face, code);
        FT_Vector kern = {0, 0};
        double dx;
        FT_BBox box;
        int start = o->nsegs, k, j;
        if (!gi && code < 0x100) gi = FT_Get_Char_Index(face, 0xf000 + code);   /* symbol fonts */
        if (FT_Load_Glyph(face, gi, FT_LOAD_NO_SCALE | FT_LOAD_NO_HINTING | FT_LOAD_NO_BITMAP) ||
            face->glyph->format != FT_GLYPH_FORMAT_OUTLINE) {
            FT_Done_Face(face); FT_Done_FreeType(lib);
            pv_fail(P, pos, "%s: glyph %lu has no outline", font, code);
        }
        FT_Outline_Get_CBox(&face->glyph->outline, &box);
        if (!first && prev && FT_HAS_KERNING(face)) FT_Get_Kerning(face, prev, gi, FT_KERNING_UNSCALED, &kern);
        /* POV-Ray: the first glyph starts at x = 0, its left side bearing dropped; the pen
           then moves by the advance (and the kerning), plus the offset's x and y after every
           glyph */
        if (first) {
            dx = -(double)(face->glyph->outline.n_points ? box.xMin : 0) / upem;
            pen[0] += (double)(face->glyph->metrics.horiAdvance - face->glyph->metrics.horiBearingX) / upem;
        } else {
            dx = pen[0] + (double)kern.x / upem;
            pen[0] += (double)(face->glyph->metrics.horiAdvance + kern.x) / upem;
        }
        if (!pv_glyph_outline(o, &face->glyph->outline, 1 / upem, dx)) {
            FT_Done_Face(face); FT_Done_FreeType(lib);
            pv_fail(P, pos, "%s: glyph %lu's outline is broken", font, code);
        }
        /* the pen's y: the glyphs moved up after */
        for (k = start; k < o->nsegs; k++)
            for (j = 0; j < 4; j++) o->segs[k].p[j][1] += pen[1];
        pv_ol_piece(o, start, 0, thick);
        pen[0] += off[0]; pen[1] += off[1];   /* POV-Ray renders every glyph at z = 0: the offset's z is unused */
        prev = gi;
        first = 0;
    }
    FT_Done_Face(face);
    FT_Done_FreeType(lib);
    pv_free(P, buf);
}

static pv_node *pv_parse_text(pv_parser *P, const pv_pos *pos)
{
    pv_node *n = pv_node_new(P, N_PRISM, pos);
    pv_outline o;
    char *font, *str;
    double thick, off[3];
    memset(&o, 0, sizeof o);
    o.P = P;
    n->g[0] = 2;
    pv_expect(P, '{');
    pv_enter(P);
    pv_next(P);
    if (P->tok.type == TK_KW && P->tok.kw == K_internal)
        pv_fail(P, &P->tok.pos, "text with POV-Ray's internal fonts is not supported by rt (name the .ttf file)");
    if (P->tok.type != TK_KW || P->tok.kw != K_ttf) pv_expected(P, "ttf in the text");
    font = pv_string(P);
    pv_comma(P);
    str = pv_string(P);
    pv_comma(P);
    thick = pv_float(P);
    pv_comma(P);
    pv_vector(P, off);
    pv_text_glyphs(P, pos, &o, font, str, thick, off);
    pv_free(P, font); pv_free(P, str);
    {
        /* object space (u, h, v) to the glyphs' (x = u, y = v, z = h); then POV-Ray turns
           every text by rotate <0.001, 0.001, 0.001> before its modifiers (seen in its
           normals and points: the front face's normal is off -z by 1.75e-5 in x and y);
           the highlights on the glyphs' walls show it */
        static const double tilt[3] = {0.001, 0.001, 0.001};
        pv_mat g = {{1, 0, 0, 0}, {0, 0, 1, 0}, {0, 1, 0, 0}}, r;
        pv_rotation(r, tilt);
        pv_compose(n->m, r, g);
    }
    pv_object_mods(P, n, "an object modifier or '}' in the text");
    pv_leave(P);
    pv_ol_keep(&o, n, 0, 0);
    return n;
}

pv_node *pv_parse_outline(pv_parser *P)
{
    pv_pos pos = P->tok.pos;
    switch (P->tok.kw) {
    case K_prism: return pv_parse_prism(P, &pos);
    case K_polygon: return pv_parse_polygon(P, &pos);
    default: return pv_parse_text(P, &pos);
    }
}
