/* blob.c - POV-Ray's blob: sphere and cylinder components (and the old `component s, r, c`)
   with a strength each, their fields summed against a threshold, as examples/rt_shapes.h's
   rt_shape_blob (built by shapes.c).

   blob { [threshold t] sphere { C, r, [strength] s } cylinder { B, A, r, [strength] s }
          component s, r, C ... [sturm] [hierarchy [bool]] object modifiers }
   threshold defaults to 1, as POV-Ray's. A sphere or cylinder component may have transforms
   and a texture of its own (texture { }, or pigment, normal and finish on the default
   texture); transforms after it move it. Where a component has one, POV-Ray shades the
   blob's surface point with the textures of all the components whose field there is not 0,
   each weighted by the magnitude of that component's field (negative components too), the
   weights divided by their sum (in single precision); a component without a texture takes
   the blob's; a texture weighing less than adc_bailout is left out. As an rt.h material map
   over the blob's space. */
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

/* [strength] s, the component's own transforms and texture, '}' of a sphere or cylinder
   component; *ct its texture (NULL: none) */
static void pv_blob_strength(pv_parser *P, rt_blob_component *c, pv_texture **ct)
{
    *ct = NULL;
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
            if (*ct) pv_texture_transform(P, *ct, m, inv);
            continue;
        }
        if (P->tok.type == TK_KW && P->tok.kw == K_texture) { *ct = pv_texture_layer(P, *ct); continue; }
        if (P->tok.type == TK_KW && (P->tok.kw == K_pigment || P->tok.kw == K_normal || P->tok.kw == K_finish)) {
            if (!*ct) *ct = pv_texture_new(P);
            if (P->tok.kw == K_pigment) pv_parse_pigment(P, &(*ct)->pig);
            else if (P->tok.kw == K_normal) pv_parse_normal(P, &(*ct)->nrm);
            else pv_parse_finish(P, &(*ct)->fin);
            continue;
        }
        pv_expected(P, "a transform, a texture, pigment, normal, finish or '}' after the blob component's strength");
    }
}

/* The component just added (number n->nblob - 1) has the texture ct (NULL: the blob's) */
static void pv_blob_texture(pv_parser *P, pv_node *n, size_t *tcap, size_t *icap, pv_texture *ct)
{
    size_t k = (size_t)n->nblob - 1, i;
    if (!ct && !n->btex) return;
    if ((size_t)n->nblob > *icap || !n->btex) {
        size_t old = n->btex ? *icap : 0;
        pv_grow(P, (void **)&n->btex, icap, k, sizeof *n->btex);
        for (i = old; i < *icap; i++) n->btex[i] = -1;
    }
    if (!ct) return;
    pv_grow(P, (void **)&n->tlist, tcap, n->ntlist, sizeof *n->tlist);
    n->tlist[n->ntlist] = *ct;
    n->btex[k] = (int32_t)n->ntlist++;
}

pv_node *pv_blob_parse(pv_parser *P)
{
    pv_pos pos = P->tok.pos;
    pv_node *n = pv_node_new(P, N_BLOB, &pos);
    size_t cap = 0, tcap = 0, icap = 0;
    pv_texture *ct;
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
            pv_blob_texture(P, n, &tcap, &icap, NULL);
        } else if (P->tok.kw == K_sphere) {
            pv_expect(P, '{');
            c.type = RT_BLOB_SPHERE;
            pv_vector(P, a); pv_comma(P);
            r = pv_float(P); pv_comma(P);
            c.a = pv_bv(a); c.radius = (rt_real)fabs(r);
            pv_blob_strength(P, &c, &ct);
            pv_blob_add(P, n, &cap, &c);
            pv_blob_texture(P, n, &tcap, &icap, ct);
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
            pv_blob_strength(P, &c, &ct);
            pv_blob_add(P, n, &cap, &c);
            pv_blob_texture(P, n, &tcap, &icap, ct);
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

/* ---- the components' textures at a hit ---- */
typedef struct pv_blobtex_map {
    int n;
    const rt_blob_component *c;
    const int32_t *btex;
    double inv[3][4];              /* world to the blob's space */
    float bailout;
    int def;                       /* the blob's own material */
    int ids[1];                    /* the components' textures' materials (ntlist of them) */
} pv_blobtex_map;

static int pv_blobtex_program(rt_vec3 *point, const struct rt_hit *hit, void *user, int *ids, float *w)
{
    const pv_blobtex_map *q = (const pv_blobtex_map *)user;
    double p[3] = {point->x, point->y, point->z};
    rt_vec3 e;
    float sum = 0, scale;
    int i, n = 0, k;
    (void)hit;
    e = rt_vec((rt_real)(q->inv[0][0] * p[0] + q->inv[0][1] * p[1] + q->inv[0][2] * p[2] + q->inv[0][3]),
               (rt_real)(q->inv[1][0] * p[0] + q->inv[1][1] * p[1] + q->inv[1][2] * p[2] + q->inv[1][3]),
               (rt_real)(q->inv[2][0] * p[0] + q->inv[2][1] * p[1] + q->inv[2][2] * p[2] + q->inv[2][3]));
    for (i = 0; i < q->n; i++) sum += (float)fabs(rt_blob_component_field(&q->c[i], e));
    if (!(sum > 0)) { ids[0] = q->def; w[0] = 1; return 1; }
    scale = 1.0f / sum;
    for (i = 0; i < q->n; i++) {
        float wi = (float)fabs(rt_blob_component_field(&q->c[i], e));
        int id;
        if (!(wi > 0)) continue;
        wi *= scale;
        if (!(wi >= q->bailout)) continue;   /* not renormalised, as POV-Ray */
        id = q->btex[i] >= 0 ? q->ids[q->btex[i]] : q->def;
        for (k = 0; k < n && ids[k] != id; k++) {}
        if (k < n) { w[k] += wi; continue; }   /* the same texture: its shade once, weighed more */
        if (n == RT_MATERIAL_MAP_MAX) {        /* the lightest goes */
            int m = 0, j;
            for (j = 1; j < n; j++) if (w[j] < w[m]) m = j;
            if (w[m] < wi) { ids[m] = id; w[m] = wi; }
            continue;
        }
        ids[n] = id;
        w[n++] = wi;
    }
    if (n == 0) { ids[0] = q->def; w[0] = 0; n = 1; }
    return n;
}

int pv_blobtex_material(pv_emitter *E, const pv_node *n, pv_mat w, pv_mat m, int mat, const pv_interior *in)
{
    pv_parser *P = pv_emitter_parser(E);
    pv_blobtex_map *q;
    pv_mat inv;
    int i, j;
    if (!pv_invert(inv, m)) pv_fail(P, &n->pos, "the object's transform is singular");
    q = (pv_blobtex_map *)pv_keep(P, sizeof *q + n->ntlist * sizeof q->ids[0]);
    q->n = n->nblob;
    q->c = n->blob;
    q->btex = (const int32_t *)memcpy(pv_keep(P, (size_t)n->nblob * sizeof *n->btex), n->btex, (size_t)n->nblob * sizeof *n->btex);
    for (i = 0; i < 3; i++)
        for (j = 0; j < 4; j++) q->inv[i][j] = inv[i][j];
    q->def = mat;
    q->bailout = P->g.adc_bailout;
    return pv_blend_material(E, n, w, in, q->ids, pv_blobtex_program, q);
}
