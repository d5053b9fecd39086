/* heightfield.c - height_field, lathe and sor, read as POV-Ray 3.7 reads them and built
   (shapes.c) as examples/rt_shapes.h shapes.

   height_field  a PNG, JPEG, GIF, TGA or POT file's pixels as heights (image.c's pv_image_heights) on the unit
                 square, the image's bottom row at z = 0; smooth, water_level, hierarchy.
                 function W, H { } samples a float or pigment function into the 16-bit
                 image POV-Ray makes of it. Other image formats are refused where named.
   lathe         2-D points (radius, height) joined by a linear, quadratic, cubic
                 (Catmull-Rom) or bezier spline, revolved around y: the curve as Bezier
                 segments of one rt_prism piece, filled even-odd.
   sor           points whose squared radius is a cubic in y between each two (rt_sor). */
#include "function.h"

#include "examples/rt_shapes.h"

#include <math.h>
#include <stdio.h>
#include <string.h>

/* an optional boolean after a keyword (sturm, hierarchy): read and returned, 1 if absent */
static int pv_rv_opt_bool(pv_parser *P)
{
    pv_next(P);
    pv_unget(P);
    if (pv_starts_expr(P, &P->tok)) return pv_float(P) != 0;
    return 1;
}

/* ---- height_field ---- */
/* A 0..1 value as POV-Ray stores it in a 16-bit image channel: clipped, times 65535 in single
   precision and truncated (not rounded: rounding moved about half the samples of a finely
   sampled function one level, which tilts the small triangles of a 500 x 500 field enough
   to show in its shading) */
static unsigned pv_hf_level(double v)
{
    float c = (float)v;
    if (!(c > 0)) c = 0;               /* NaN too */
    if (c > 1) c = 1;
    return (unsigned)(c * 65535.0f);
}

/* function W, H { f }, just after 'function': POV-Ray fills a W x H 16-bit image with f at
   (column / (W - 1), row / (H - 1), 0), grey for a float function, RGB for a pigment, whose
   greyscale 0.297 r + 0.589 g + 0.114 b is then the height; the image's row 0 becomes the
   far edge (z = 1) as with any image, so that the function's y runs against z. */
static void pv_hf_function(pv_parser *P, rt_hfield *hf)
{
    pv_pos pos = P->tok.pos;
    const pv_fn *fn;
    double wv, hv;
    float *out;
    int w, h, i, j;
    wv = pv_float(P);
    pv_comma(P);
    hv = pv_float(P);
    if (!(wv + 0.5 >= 2 && hv + 0.5 >= 2 && wv < 65536 && hv < 65536))
        pv_fail(P, &pos, "a function height_field needs 2 to 65535 samples each way, not %g x %g", wv, hv);
    w = (int)(wv + 0.5);
    h = (int)(hv + 0.5);
    fn = pv_function_parse(P);
    if (pv_fn_nparams(fn) != 3)
        pv_fail(P, &pos, "a height_field needs a function of x, y, z (this one takes %d parameters)", pv_fn_nparams(fn));
    out = (float *)pv_keep(P, (size_t)w * h * sizeof *out);
    for (i = 0; i < h; i++)
        for (j = 0; j < w; j++) {
            double a[3], c[5];
            unsigned y;
            a[0] = (double)j / (w - 1);
            a[1] = (double)i / (h - 1);
            a[2] = 0;
            /* a grey image's level is the height; a colour image's channels are read back as
               floats, and their greyscale, in double, times 65535 truncated is */
            if (pv_fn_ncomps(fn) == 1) y = pv_hf_level(pv_fn_eval(fn, a));
            else {
                float r, g, b;
                pv_fn_eval_all(fn, a, c);
                r = (float)pv_hf_level(c[0]) / 65535.0f;
                g = (float)pv_hf_level(c[1]) / 65535.0f;
                b = (float)pv_hf_level(c[2]) / 65535.0f;
                y = (unsigned)((0.297 * r + 0.589 * g + 0.114 * b) * 65535.0);
            }
            out[(size_t)(h - 1 - i) * w + j] = (float)(y / 65536.0);
        }
    hf->y = out;
    hf->w = w;
    hf->h = h;
}

static pv_node *pv_parse_hfield(pv_parser *P, const pv_pos *pos)
{
    pv_node *n = pv_node_new(P, N_HFIELD, pos);
    rt_hfield *hf = (rt_hfield *)pv_keep(P, sizeof *hf);
    pv_pos fpos;
    char *name;
    int smooth = 0, format;
    double gamma;
    pv_expect(P, '{');
    pv_enter(P);
    pv_next(P);
    if (P->tok.type == TK_KW && P->tok.kw == K_function) {
        fpos = P->tok.pos;
        pv_hf_function(P, hf);
    } else {
        pv_unget(P);
        name = pv_image_file(P, "height_field", "height_field", &fpos, &gamma, &format);
        hf->y = pv_image_heights(P, &fpos, name, format, gamma, &hf->w, &hf->h);
        if (hf->w < 2 || hf->h < 2)
            pv_fail(P, &fpos, "\"%s\" is %d x %d pixels: a height_field needs at least 2 x 2 (POV-Ray stops here too)", name, hf->w, hf->h);
    }
    for (;;) {
        pv_next(P);
        if (P->tok.type == '}') break;
        if (P->tok.type == TK_KW && P->tok.kw == K_smooth) { smooth = 1; continue; }
        if (P->tok.type == TK_KW && P->tok.kw == K_hierarchy) { (void)pv_rv_opt_bool(P); continue; }  /* bounding only */
        if (P->tok.type == TK_KW && P->tok.kw == K_water_level) {
            hf->water = pv_float(P);
            if (pv_effective_version(P) < 2.0) hf->water /= 256;
            continue;
        }
        if (!pv_object_mod(P, n)) pv_expected(P, "an object modifier or '}' in the height_field");
    }
    n->g[0] = smooth;
    n->hfield = hf;
    pv_leave(P);
    return n;
}

/* ---- lathe ---- */
enum { PV_RV_LINEAR, PV_RV_QUADRATIC, PV_RV_CUBIC, PV_RV_BEZIER };

static pv_node *pv_parse_lathe(pv_parser *P, const pv_pos *pos)
{
    static const int min[4] = {2, 3, 4, 4};
    static const char *const names[4] = {"linear_spline", "quadratic_spline", "cubic_spline", "bezier_spline"};
    pv_node *n = pv_node_new(P, N_LATHE, pos);
    rt_prism *pr = (rt_prism *)pv_keep(P, sizeof *pr);
    double (*pt)[2];
    int spline = PV_RV_LINEAR, np, i, k, ns;
    pv_expect(P, '{');
    pv_enter(P);
    for (;;) {
        pv_next(P);
        if (P->tok.type != TK_KW) break;
        if (P->tok.kw == K_linear_spline) spline = PV_RV_LINEAR;
        else if (P->tok.kw == K_quadratic_spline) spline = PV_RV_QUADRATIC;
        else if (P->tok.kw == K_cubic_spline) spline = PV_RV_CUBIC;
        else if (P->tok.kw == K_bezier_spline) spline = PV_RV_BEZIER;
        else break;
    }
    pv_unget(P);
    np = (int)pv_float(P);
    if (np < min[spline] || np > 1000000)
        pv_fail(P, pos, "a %s lathe needs at least %d points, not %d", names[spline], min[spline], np);
    if (spline == PV_RV_BEZIER && np % 4) pv_fail(P, pos, "a bezier_spline lathe needs 4 points per segment, not %d in all", np);
    pt = (double (*)[2])pv_keep(P, (size_t)np * sizeof *pt);
    for (i = 0; i < np; i++) {
        double v[3];
        pv_pos ppos;
        pv_comma(P);
        pv_next(P);
        ppos = P->tok.pos;
        pv_unget(P);
        pv_vector(P, v);
        pt[i][0] = v[0]; pt[i][1] = v[1];
        if (i > 0 && i < np - 1 && v[0] < 0)
            pv_fail(P, &ppos, "incorrect point in lathe: a radius below 0 (POV-Ray stops here too)");
    }
    ns = spline == PV_RV_LINEAR ? np - 1 : spline == PV_RV_QUADRATIC ? np - 2 : spline == PV_RV_CUBIC ? np - 3 : np / 4;
    pr->segs = (rt_prism_seg *)pv_keep(P, (size_t)ns * sizeof *pr->segs);
    pr->pieces = (rt_prism_piece *)pv_keep(P, sizeof *pr->pieces);
    pr->nsegs = ns; pr->npieces = 1;
    pr->pieces[0].first = 0; pr->pieces[0].count = ns;
    for (i = 0; i < ns; i++) {
        rt_prism_seg *g = &pr->segs[i];
        for (k = 0; k < 2; k++) {
            switch (spline) {
            case PV_RV_LINEAR:
                g->degree = 1; g->p[0][k] = pt[i][k]; g->p[1][k] = pt[i + 1][k];
                break;
            case PV_RV_QUADRATIC:          /* P[i] sets the tangent; P[i+1] -> P[i+2] */
                g->degree = 2;
                g->p[0][k] = pt[i + 1][k];
                g->p[1][k] = pt[i + 1][k] + 0.25 * (pt[i + 2][k] - pt[i][k]);
                g->p[2][k] = pt[i + 2][k];
                break;
            case PV_RV_CUBIC:              /* Catmull-Rom from P[i+1] to P[i+2] */
                g->degree = 3;
                g->p[0][k] = pt[i + 1][k];
                g->p[1][k] = pt[i + 1][k] + (pt[i + 2][k] - pt[i][k]) / 6;
                g->p[2][k] = pt[i + 2][k] - (pt[i + 3][k] - pt[i + 1][k]) / 6;
                g->p[3][k] = pt[i + 2][k];
                break;
            default:
                g->degree = 3;
                g->p[0][k] = pt[4 * i][k]; g->p[1][k] = pt[4 * i + 1][k];
                g->p[2][k] = pt[4 * i + 2][k]; g->p[3][k] = pt[4 * i + 3][k];
                break;
            }
        }
    }
    for (;;) {
        pv_next(P);
        if (P->tok.type == '}') break;
        if (P->tok.type == TK_KW && P->tok.kw == K_sturm) { (void)pv_rv_opt_bool(P); continue; }  /* roots are isolated exactly anyway */
        if (!pv_object_mod(P, n)) pv_expected(P, "an object modifier or '}' in the lathe");
    }
    n->prism = pr;
    pv_leave(P);
    return n;
}

/* ---- sor ---- */
static pv_node *pv_parse_sor(pv_parser *P, const pv_pos *pos)
{
    pv_node *n = pv_node_new(P, N_SOR, pos);
    rt_sor *so = (rt_sor *)pv_keep(P, sizeof *so);
    double (*pt)[2];
    int np, i;
    pv_expect(P, '{');
    pv_enter(P);
    np = (int)pv_float(P);
    if (np < 4 || np > 1000000) pv_fail(P, pos, "a sor needs at least 4 points, not %d", np);
    pt = (double (*)[2])pv_keep(P, (size_t)np * sizeof *pt);
    for (i = 0; i < np; i++) {
        double v[3];
        pv_pos ppos;
        pv_comma(P);
        pv_next(P);
        ppos = P->tok.pos;
        pv_unget(P);
        pv_vector(P, v);
        pt[i][0] = v[0]; pt[i][1] = v[1];
        if (v[0] < 0) pv_fail(P, &ppos, "incorrect point in sor: a radius below 0 (POV-Ray stops here too)");
        if (i >= 2 && i <= np - 2 && !(pt[i][1] > pt[i - 1][1]))
            pv_fail(P, &ppos, "incorrect point in sor: the heights of the 2nd to the last but one point must increase (POV-Ray stops here too)");
    }
    if (pt[2][1] == pt[0][1] || pt[np - 1][1] == pt[np - 3][1])
        pv_fail(P, pos, "incorrect point in sor: an end slope point at the height of the point after the next");
    so->p = (const double (*)[2])pt;
    so->n = np;
    so->segs = (rt_sor_seg *)pv_keep(P, (size_t)(np - 3) * sizeof *so->segs);
    for (;;) {
        pv_next(P);
        if (P->tok.type == '}') break;
        if (P->tok.type == TK_KW && P->tok.kw == K_open) { so->open = 1; continue; }
        if (P->tok.type == TK_KW && P->tok.kw == K_sturm) { (void)pv_rv_opt_bool(P); continue; }
        if (!pv_object_mod(P, n)) pv_expected(P, "an object modifier or '}' in the sor");
    }
    n->sor = so;
    pv_leave(P);
    return n;
}

pv_node *pv_parse_revolved(pv_parser *P)
{
    pv_pos pos = P->tok.pos;
    switch (P->tok.kw) {
    case K_height_field: return pv_parse_hfield(P, &pos);
    case K_lathe: return pv_parse_lathe(P, &pos);
    default: return pv_parse_sor(P, &pos);
    }
}
