/* blob.c - POV-Ray's blob: sphere and cylinder components (and the old `component s, r, c`)
   with a strength each, their fields summed against a threshold, as examples/rt_shapes.h's
   rt_shape_blob (built by shapes.c).

   blob { [threshold t] sphere { C, r, [strength] s } cylinder { B, A, r, [strength] s }
          component s, r, C ... [sturm] [hierarchy [bool]] object modifiers }
   threshold defaults to 1, as POV-Ray's. A component's own textures and transforms are not
   supported by rt (an error where they are used). */
#include "pv.h"

#include "examples/rt_shapes.h"

#include <math.h>
#include <stdio.h>
#include <string.h>

static void pv_blob_add(pv_parser *P, pv_node *n, size_t *cap, const rt_blob_component *c)
{
    if ((size_t)n->nblob == *cap) {
        size_t nc = *cap ? 2 * *cap : 8;
        rt_blob_component *b = (rt_blob_component *)pv_keep(P, nc * sizeof *b);
        if (n->nblob) memcpy(b, n->blob, (size_t)n->nblob * sizeof *b);
        n->blob = b;
        *cap = nc;
    }
    if (n->nblob >= 1000000) pv_fail(P, &n->pos, "a blob with more than a million components");
    n->blob[n->nblob++] = *c;
}

static rt_vec3 pv_bv(const double *v) { return rt_vec((rt_real)v[0], (rt_real)v[1], (rt_real)v[2]); }

/* [strength] s, the component's own transforms, '}' of a sphere or cylinder component */
static void pv_blob_strength(pv_parser *P, rt_blob_component *c)
{
    pv_next(P);
    if (!(P->tok.type == TK_KW && P->tok.kw == K_strength)) pv_unget(P);
    c->strength = (rt_real)pv_float(P);
    for (;;) {
        pv_next(P);
        if (P->tok.type == '}') return;
        if (P->tok.type == TK_KW && pv_is_transform_kw(P->tok.kw)) {
            pv_mat m, inv;
            double t[12];
            pv_pos pos = P->tok.pos;
            int i, j;
            pv_transform_pair(P, P->tok.kw, m, inv);
            for (i = 0; i < 3; i++)
                for (j = 0; j < 4; j++) t[4 * i + j] = m[i][j];
            if (rt_blob_component_transform(c, t) != RT_OK) pv_fail(P, &pos, "the blob component's transform is singular");
            continue;
        }
        if (P->tok.type == TK_KW || P->tok.type == TK_IDENT)
            pv_fail(P, &P->tok.pos, "a blob component's own textures are not supported by rt");
        pv_expected(P, "a transform or '}' after the blob component's strength");
    }
}

pv_node *pv_blob_parse(pv_parser *P)
{
    pv_pos pos = P->tok.pos;
    pv_node *n = pv_node_new(P, N_BLOB, &pos);
    size_t cap = 0;
    n->g[0] = 1;                       /* the threshold */
    pv_expect(P, '{');
    pv_enter(P);
    for (;;) {
        rt_blob_component c;
        double a[3], b[3], r = 1;
        pv_pos cpos;
        pv_next(P);
        cpos = P->tok.pos;
        if (P->tok.type != TK_KW) { pv_unget(P); break; }
        memset(&c, 0, sizeof c);
        if (P->tok.kw == K_threshold) {
            n->g[0] = pv_float(P);
        } else if (P->tok.kw == K_component) {
            c.type = RT_BLOB_SPHERE;
            c.strength = (rt_real)pv_float(P); pv_comma(P);
            r = pv_float(P); pv_comma(P);
            pv_vector(P, a);
            c.a = pv_bv(a); c.radius = (rt_real)fabs(r);
            pv_blob_add(P, n, &cap, &c);
        } else if (P->tok.kw == K_sphere) {
            pv_expect(P, '{');
            c.type = RT_BLOB_SPHERE;
            pv_vector(P, a); pv_comma(P);
            r = pv_float(P); pv_comma(P);
            c.a = pv_bv(a); c.radius = (rt_real)fabs(r);
            pv_blob_strength(P, &c);
            pv_blob_add(P, n, &cap, &c);
        } else if (P->tok.kw == K_cylinder) {
            double d[3];
            int k;
            pv_expect(P, '{');
            c.type = RT_BLOB_CYLINDER;
            pv_vector(P, a); pv_comma(P);
            pv_vector(P, b); pv_comma(P);
            r = pv_float(P); pv_comma(P);
            for (k = 0; k < 3; k++) d[k] = b[k] - a[k];
            if (pv_len3(d) < PV_EPS) pv_fail(P, &cpos, "degenerate blob cylinder: its two end points are the same (POV-Ray stops here too)");
            c.a = pv_bv(a); c.b = pv_bv(b); c.radius = (rt_real)fabs(r);
            pv_blob_strength(P, &c);
            pv_blob_add(P, n, &cap, &c);
        } else {
            pv_unget(P);
            break;
        }
        if (!(r != 0)) pv_fail(P, &cpos, "a blob component of radius 0");
    }
    pv_object_mods(P, n, "a blob component, threshold, an object modifier or '}' in the blob");
    pv_leave(P);
    if (!n->nblob) pv_fail(P, &pos, "a blob without components");
    n->blobtree = (rt_blob_node *)pv_keep(P, (size_t)n->nblob * sizeof *n->blobtree);
    if (rt_blob_tree(n->blobtree, n->blob, n->nblob) != RT_OK) pv_fail(P, &pos, "the blob's components could not be sorted into a tree");
    return n;
}
