/* object.c - objects: their modifiers, the shapes, meshes, light sources, union and object {}.
   Each becomes a pv_node; build.c turns the tree into rt.h primitives. */
#include "pv.h"
#include "function.h"

#include <math.h>
#include <string.h>

/* ---- objects ---- */
pv_node *pv_node_new(pv_parser *P, int kind, const pv_pos *pos)
{
    pv_node *n = (pv_node *)pv_zalloc(P, sizeof *n);
    n->kind = kind;
    n->pos = *pos;
    pv_identity(n->m);
    n->prims = kind == N_LIGHT || kind == N_UNION ? 0 : 1;
    return n;
}

/* object { S }: a copy that can take its own transforms and textures (children and mesh
   data are shared: they are never changed after their object is complete) */
pv_node *pv_node_copy(pv_parser *P, const pv_node *src)
{
    pv_node *n = (pv_node *)pv_alloc(P, sizeof *n);
    *n = *src;
    if (src->tex) { n->tex = pv_texture_new(P); *n->tex = *src->tex; }
    if (src->in) { n->in = pv_interior_new(P); *n->in = *src->in; }
    if (src->itex) { n->itex = pv_texture_new(P); *n->itex = *src->itex; }
    if (src->tlist) {
        n->tlist = (pv_texture *)pv_alloc(P, (src->ntlist ? src->ntlist : 1) * sizeof *n->tlist);
        memcpy(n->tlist, src->tlist, src->ntlist * sizeof *n->tlist);
    }
    return n;
}

static void pv_node_transform(pv_parser *P, pv_node *n, pv_mat t, pv_mat tinv)
{
    pv_compose(n->m, t, n->m);
    if (n->tex) pv_texture_transform(P, n->tex, t, tinv);     /* textures move with the object */
    if (n->itex) pv_texture_transform(P, n->itex, t, tinv);
    {
        size_t k;
        for (k = 0; k < n->ntlist; k++) pv_texture_transform(P, &n->tlist[k], t, tinv);
    }
}

static int pv_optional_bool(pv_parser *P)
{
    pv_next(P);
    pv_unget(P);
    return pv_starts_expr(P, &P->tok) ? pv_ftrue(pv_float(P)) : 1;
}

/* One object modifier at P->tok; 0 if P->tok is not one. */
int pv_object_mod(pv_parser *P, pv_node *n)
{
    int kw;
    pv_pos pos = P->tok.pos;
    if (P->tok.type != TK_KW) {
        /* POV-Ray takes a colour identifier here (a five-component value), never another
           expression: a stray number or vector is an error */
        pv_sym *e = P->tok.type == TK_IDENT ? pv_tok_sym(P, &P->tok) : NULL;
        if (e && e->type == S_NUM && e->num.n == 5) {
            double c[5];
            pv_unget(P);
            pv_colour(P, c, 1);
            pv_warn(P, &pos, "a colour outside a texture is ignored (as POV-Ray does)");
            return 1;
        }
        return 0;
    }
    kw = P->tok.kw;
    if (pv_is_transform_kw(kw)) {
        pv_mat t, tinv;
        pv_transform_pair(P, kw, t, tinv);
        pv_node_transform(P, n, t, tinv);
        return 1;
    }
    switch (kw) {
    case K_pigment:
        if (!n->tex) n->tex = pv_texture_new(P);
        pv_parse_pigment(P, &n->tex->pig);
        pv_uv_object_mapping(P, n);
        return 1;
    case K_finish:
        if (!n->tex) n->tex = pv_texture_new(P);
        pv_parse_finish(P, &n->tex->fin);
        return 1;
    case K_normal:
        if (!n->tex) n->tex = pv_texture_new(P);
        pv_parse_normal(P, &n->tex->nrm);
        pv_uv_object_mapping(P, n);
        return 1;
    case K_texture:
        n->tex = pv_texture_layer(P, n->tex);
        pv_uv_object_mapping(P, n);
        return 1;
    case K_uv_mapping:                 /* the textures given after it in uv space */
        if (n->tex) pv_fail(P, &P->tok.pos, "uv_mapping must come before the object's texture");
        n->uv_mapping = 1;
        n->uv_pos = P->tok.pos;
        return 1;
    case K_interior_texture:           /* seen where a ray meets the surface from inside */
        n->itex = pv_texture_layer(P, n->itex);
        return 1;
    case K_interior:
        if (!n->in) n->in = pv_interior_new(P);
        pv_parse_interior(P, n->in);
        return 1;
    case K_material: {
        pv_material m;
        m.tex = n->tex;
        m.in = n->in;
        pv_parse_material(P, &m);
        n->tex = m.tex;
        n->in = m.in;
        return 1;
    }
    case K_no_shadow:
        n->flags |= RT_OBJECT_NO_SHADOW;
        return 1;
    case K_no_image:                   /* not seen by camera rays and their refractions */
        n->flags |= RT_OBJECT_NO_IMAGE;
        return 1;
    case K_no_reflection:              /* not seen in reflections */
        n->flags |= RT_OBJECT_NO_REFLECTION;
        return 1;
    case K_double_illuminate:          /* lit from both sides */
        n->flags |= RT_OBJECT_DOUBLE_ILLUMINATE;
        return 1;
    case K_hollow:                     /* rays inside get the fog */
        if (pv_optional_bool(P)) n->flags |= RT_OBJECT_HOLLOW;
        else n->flags &= ~RT_OBJECT_HOLLOW;
        return 1;
    case K_no_radiosity:               /* only matters for radiosity */
        pv_optional_bool(P);
        return 1;
    case K_photons:
    case K_radiosity:                  /* an object's photons and radiosity settings: they only
                                          matter with the global ones, errors of their own */
        pv_skip_block(P);
        return 1;
    case K_split_union:
    case K_hierarchy:                  /* bounding only: no effect on the image */
        if ((kw == K_split_union && n->kind != N_UNION) || (kw == K_hierarchy && n->kind != N_MESH && n->kind != N_UNION && n->kind != N_BLOB))
            pv_fail(P, &pos, "'%s' is not allowed in this object", pv_kw_name(kw));
        pv_optional_bool(P);
        return 1;
    case K_inverse:
        n->inverse = !n->inverse;
        return 1;
    case K_sturm:                      /* root finding only: rt's solvers isolate every root */
        if (n->kind != N_POLY && n->kind != N_TORUS && n->kind != N_BLOB) pv_fail(P, &pos, "'sturm' is not allowed in this object");
        pv_optional_bool(P);
        return 1;
    case K_clipped_by: case K_bounded_by:
        pv_parse_clip(P, n, kw);
        return 1;
    case K_color: case K_colour: case K_rgb: case K_rgbf: case K_rgbt: case K_rgbft:
    case K_red: case K_green: case K_blue: case K_filter: case K_transmit: {
        double c[5];
        pv_unget(P);
        pv_colour(P, c, 1);
        pv_warn(P, &pos, "a colour outside a texture is ignored (as POV-Ray does)");
        return 1;
    }
    }
    return 0;
}

/* Modifiers up to and including the closing '}'. */
void pv_object_mods(pv_parser *P, pv_node *n, const char *what)
{
    for (;;) {
        pv_next(P);
        if (P->tok.type == '}') {
            if (n->itex && !n->tex)    /* POV-Ray's parser stops here too */
                pv_fail(P, &P->tok.pos, "this object has an interior_texture but no texture of its own");
            return;
        }
        if (!pv_object_mod(P, n)) pv_expected(P, what);
    }
}

static int pv_is_pov_object(int kw);

void pv_prims_add(pv_parser *P, const pv_pos *pos, size_t *acc, size_t n)
{
    if (n > P->opt.max_primitives || *acc > P->opt.max_primitives - n)
        pv_fail(P, pos, "the scene has more than %lu primitives", (unsigned long)P->opt.max_primitives);
    *acc += n;
}

static void pv_face_normal_f(const float *a, const float *b, const float *c, float *n)
{
    /* POV-Ray's mesh normal: (p3 - p1) x (p2 - p1), normalised */
    double u[3], v[3], w[3], l;
    int i;
    for (i = 0; i < 3; i++) { u[i] = (double)c[i] - a[i]; v[i] = (double)b[i] - a[i]; }
    w[0] = u[1] * v[2] - u[2] * v[1];
    w[1] = u[2] * v[0] - u[0] * v[2];
    w[2] = u[0] * v[1] - u[1] * v[0];
    l = pv_len3(w);
    for (i = 0; i < 3; i++) n[i] = l > 0 ? (float)(w[i] / l) : 0;
}

/* Builds mesh data from corners: positions by index, and per corner either a normal index
   (>= 0) or -1 for "flat" (the face normal). Vertices whose corners need different normals
   are duplicated, since rt.h keeps one normal per vertex. */
static pv_mesh *pv_mesh_build(pv_parser *P, const float *pos, size_t nv, const uint32_t *idx, size_t nt,
                              const float *nrm, const int32_t *nidx)
{
    pv_mesh *M = (pv_mesh *)pv_zalloc(P, sizeof *M);
    size_t t, cap, out;
    int32_t *owner;
    M->nt = nt;
    M->idx = (uint32_t *)pv_alloc(P, 3 * nt * sizeof(uint32_t));
    if (!nidx) {
        M->nv = nv;
        M->pos = (float *)pv_alloc(P, 3 * nv * sizeof(float));
        memcpy(M->pos, pos, 3 * nv * sizeof(float));
        memcpy(M->idx, idx, 3 * nt * sizeof(uint32_t));
        return M;
    }
    cap = nv + 3 * nt;
    M->pos = (float *)pv_alloc(P, 3 * cap * sizeof(float));
    M->nrm = (float *)pv_alloc(P, 3 * cap * sizeof(float));
    owner = (int32_t *)pv_alloc(P, cap * sizeof(int32_t));
    memcpy(M->pos, pos, 3 * nv * sizeof(float));
    for (t = 0; t < nv; t++) owner[t] = INT32_MIN;
    out = nv;
    for (t = 0; t < nt; t++) {
        float fn[3];
        int k, flat = nidx[3 * t] < 0;
        if (flat) pv_face_normal_f(pos + 3 * idx[3 * t], pos + 3 * idx[3 * t + 1], pos + 3 * idx[3 * t + 2], fn);
        for (k = 0; k < 3; k++) {
            uint32_t v = idx[3 * t + k];
            int32_t id = flat ? -1 - (int32_t)(t & 0x3fffffff) : nidx[3 * t + k];
            const float *n = flat ? fn : nrm + 3 * (size_t)id;
            if (owner[v] == INT32_MIN) {
                owner[v] = id;
                memcpy(M->nrm + 3 * (size_t)v, n, 3 * sizeof(float));
            } else if (owner[v] != id && memcmp(M->nrm + 3 * (size_t)v, n, 3 * sizeof(float)) != 0) {
                memcpy(M->pos + 3 * out, pos + 3 * (size_t)v, 3 * sizeof(float));
                memcpy(M->nrm + 3 * out, n, 3 * sizeof(float));
                owner[out] = id;
                v = (uint32_t)out++;
            }
            M->idx[3 * t + k] = v;
        }
    }
    for (t = 0; t < nv; t++)           /* vertices no triangle uses */
        if (owner[t] == INT32_MIN) { M->nrm[3 * t] = 1; M->nrm[3 * t + 1] = 0; M->nrm[3 * t + 2] = 0; }
    pv_free(P, owner);
    M->nv = out;
    return M;
}

/* Two normals that POV-Ray takes as equal (then the triangle is flat). */
static int pv_same_normals(const float *a, const float *b, const float *c)
{
    double d1 = 0, d2 = 0;
    int i;
    for (i = 0; i < 3; i++) {
        d1 += ((double)a[i] - b[i]) * ((double)a[i] - b[i]);
        d2 += ((double)a[i] - c[i]) * ((double)a[i] - c[i]);
    }
    return !(d1 > PV_EPS) && !(d2 > PV_EPS);
}

static void pv_normalize_f(float *n, const double v[3])
{
    double l = pv_len3(v);
    int i;
    if (!(l > 0) || !isfinite(l)) { n[0] = 1; n[1] = 0; n[2] = 0; return; }
    for (i = 0; i < 3; i++) n[i] = (float)(v[i] / l);
}

/* mesh { triangle{} smooth_triangle{} ... mods } */
static pv_node *pv_parse_mesh(pv_parser *P, const pv_pos *pos)
{
    pv_node *n = pv_node_new(P, N_MESH, pos);
    float *vp = NULL, *vn = NULL;
    uint32_t *idx = NULL;
    int32_t *nidx = NULL, *tix = NULL;
    float *fn = NULL;
    double *corners = NULL;
    double *uv = NULL;             /* each corner's uv, 6 a triangle */
    size_t k0;
    size_t nt = 0, cap_p = 0, cap_n = 0, cap_i = 0, cap_ni = 0, cap_f = 0, cap_t = 0, cap_c = 0, cap_tl = 0;
    size_t cap_uv = 0;
    int smooth = 0;
    pv_expect(P, '{');
    pv_enter(P);
    pv_next(P);
    if (P->tok.type == TK_IDENT) {     /* mesh { MESH_IDENTIFIER modifiers }: a copy */
        pv_sym *e = pv_tok_sym(P, &P->tok);
        const pv_node *src = e && e->type == S_OBJECT ? (const pv_node *)e->ptr : NULL;
        if (!src || src->kind != N_MESH || !src->mesh) pv_expected(P, "a mesh identifier, a triangle or a smooth_triangle");
        pv_free(P, n);
        n = pv_node_copy(P, src);
        pv_object_mods(P, n, "an object modifier or '}' in the mesh");
        pv_leave(P);
        return n;
    }
    pv_unget(P);
    for (;;) {
        int kw, k;
        double p[3][3], nn[3][3];
        pv_next(P);
        if (P->tok.type != TK_KW || (P->tok.kw != K_triangle && P->tok.kw != K_smooth_triangle)) break;
        kw = P->tok.kw;
        pv_expect(P, '{');
        for (k = 0; k < 3; k++) {
            if (k) pv_comma(P);
            pv_vector(P, p[k]);
            if (kw == K_smooth_triangle) { pv_comma(P); pv_vector(P, nn[k]); }
        }
        pv_grow(P, (void **)&tix, &cap_t, 3 * nt + 2, sizeof(int32_t));
        pv_grow(P, (void **)&corners, &cap_c, 9 * nt + 8, sizeof(double));
        memcpy(corners + 9 * nt, p, sizeof p);
        tix[3 * nt] = tix[3 * nt + 1] = tix[3 * nt + 2] = -1;
        pv_grow(P, (void **)&uv, &cap_uv, 6 * nt + 5, sizeof(double));
        for (k = 0; k < 6; k++) uv[6 * nt + k] = 0;   /* POV-Ray's uv without uv_vectors */
        pv_next(P);
        if (P->tok.type == TK_KW && P->tok.kw == K_uv_vectors) {
            for (k = 0; k < 3; k++) {
                double w[3];
                if (k) pv_comma(P);
                pv_vector(P, w);
                uv[6 * nt + 2 * k] = w[0];
                uv[6 * nt + 2 * k + 1] = w[1];
            }
            pv_next(P);
        }
        if (P->tok.type == TK_KW && (P->tok.kw == K_texture || P->tok.kw == K_texture_list)) {
            pv_meshtex_triangle(P, n, &cap_tl, tix + 3 * nt);
            pv_next(P);
        }
        if (P->tok.type != '}') pv_expected(P, "'}' after the triangle's corners, uv_vectors and texture");
        pv_grow(P, (void **)&vp, &cap_p, 9 * nt + 8, sizeof(float));
        pv_grow(P, (void **)&vn, &cap_n, 9 * nt + 8, sizeof(float));
        pv_grow(P, (void **)&idx, &cap_i, 3 * nt + 2, sizeof(uint32_t));
        pv_grow(P, (void **)&nidx, &cap_ni, 3 * nt + 2, sizeof(int32_t));
        pv_grow(P, (void **)&fn, &cap_f, 3 * nt + 2, sizeof(float));
        pv_meshcam_face_normal(p, fn + 3 * nt);
        for (k = 0; k < 3; k++) {
            int i;
            for (i = 0; i < 3; i++) vp[9 * nt + 3 * k + i] = (float)p[k][i];
            if (kw == K_smooth_triangle) pv_normalize_f(vn + 9 * nt + 3 * k, nn[k]);
            idx[3 * nt + k] = (uint32_t)(3 * nt + (size_t)k);
            nidx[3 * nt + k] = (int32_t)(3 * nt + (size_t)k);
        }
        if (kw != K_smooth_triangle || pv_same_normals(vn + 9 * nt, vn + 9 * nt + 3, vn + 9 * nt + 6))
            nidx[3 * nt] = nidx[3 * nt + 1] = nidx[3 * nt + 2] = -1;
        else smooth = 1;
        if (3 * nt + 3 > 0x7fffffff) pv_fail(P, pos, "mesh with too many triangles");
        nt++;
    }
    if (nt == 0) pv_fail(P, pos, "mesh without triangles");
    pv_unget(P);
    n->mesh = pv_mesh_build(P, vp, 3 * nt, idx, nt, vn, smooth ? nidx : NULL);
    n->mesh->fnrm = fn;
    n->mesh->uvd = uv;
    n->mesh->uv = (float *)pv_alloc(P, 6 * nt * sizeof(float));
    for (k0 = 0; k0 < 6 * nt; k0++) n->mesh->uv[k0] = (float)uv[k0];
    pv_meshtex_faces(P, n, tix, corners);
    pv_free(P, vp); pv_free(P, vn); pv_free(P, idx); pv_free(P, nidx); pv_free(P, tix); pv_free(P, corners);
    n->prims = nt;
    pv_object_mods(P, n, "an object modifier or '}' in the mesh");
    pv_leave(P);
    return n;
}

static size_t pv_count(pv_parser *P, const char *what, size_t limit)
{
    pv_pos pos;
    double c;
    pv_next(P);
    pos = P->tok.pos;
    pv_unget(P);
    c = pv_float(P);
    pv_comma(P);
    if (!(c >= 0 && c <= (double)limit) || c != floor(c))
        pv_fail(P, &pos, "%s count %g is not a whole number from 0 to %lu", what, c, (unsigned long)limit);
    return (size_t)c;
}

/* A first guess at an array size: never more than the rest of the file could hold. */
static size_t pv_reserve(pv_parser *P, size_t n, size_t min_bytes)
{
    pv_src *S = P->src[P->nsrc - 1];
    size_t left = (size_t)(S->end - S->p) / min_bytes + 1;
    return n < left ? n : left;
}

/* tex: the faces' texture indices (face_indices only, else NULL), 3 each, -1 where none;
   mesh the mesh2 */
static void pv_indices(pv_parser *P, size_t n, size_t limit, uint32_t **out, const char *what, int32_t **tex,
                       const pv_node *mesh)
{
    size_t i, cap = pv_reserve(P, n, 6) * 3, tcap = 0;
    uint32_t *a = (uint32_t *)pv_alloc(P, (cap ? cap : 1) * sizeof(uint32_t));
    if (tex) *tex = NULL;
    for (i = 0; i < n; i++) {
        double v[3];
        int k;
        pv_pos pos;
        pv_next(P);
        pos = P->tok.pos;
        pv_unget(P);
        pv_vector(P, v);
        pv_comma(P);
        if (tex) {
            pv_grow(P, (void **)tex, &tcap, 3 * i + 2, sizeof(int32_t));
            pv_meshtex_indices(P, mesh, *tex + 3 * i);
        }
        if (3 * i + 3 > cap) pv_grow(P, (void **)&a, &cap, 3 * i + 2, sizeof(uint32_t));
        for (k = 0; k < 3; k++) {
            double t = trunc(v[k]);
            if (!(t >= 0 && t < (double)limit))
                pv_fail(P, &pos, "%s index %g out of range (0 to %lu)", what, v[k], (unsigned long)(limit ? limit - 1 : 0));
            a[3 * i + k] = (uint32_t)t;
        }
    }
    *out = a;
}

static float *pv_vectors(pv_parser *P, size_t n, int normalize)
{
    size_t i, cap = pv_reserve(P, n, 6) * 3;
    float *a = (float *)pv_alloc(P, (cap ? cap : 1) * sizeof(float));
    for (i = 0; i < n; i++) {
        double v[3];
        pv_pos pos;
        pv_next(P);
        pos = P->tok.pos;
        pv_unget(P);
        pv_vector(P, v);
        pv_comma(P);
        if (3 * i + 3 > cap) pv_grow(P, (void **)&a, &cap, 3 * i + 2, sizeof(float));
        if (normalize) {
            if (!(pv_len3(v) > 0)) pv_warn(P, &pos, "zero normal in mesh2 changed to <1,0,0>");
            pv_normalize_f(a + 3 * i, v);
        } else {
            a[3 * i] = (float)v[0]; a[3 * i + 1] = (float)v[1]; a[3 * i + 2] = (float)v[2];
        }
    }
    return a;
}

/* mesh2 { vertex_vectors{} [normal_vectors{}] [uv_vectors{}] face_indices{} [normal_indices{}]
   [uv_indices{}] mods } */
static pv_node *pv_parse_mesh2(pv_parser *P, const pv_pos *pos)
{
    pv_node *n = pv_node_new(P, N_MESH, pos);
    float *vp = NULL, *vn = NULL;
    double *vuv = NULL;
    uint32_t *idx = NULL, *ni = NULL, *ui = NULL;
    int32_t *nidx = NULL, *tix = NULL;
    size_t nv = 0, nn = 0, nuv = 0, nt = 0, t;
    int have_v = 0, have_f = 0, have_ni = 0, have_uv = 0, have_ui = 0, smooth = 0;
    pv_pos uvpos = *pos;
    const size_t limit = 0x7fffffff / 3;
    pv_expect(P, '{');
    pv_enter(P);
    for (;;) {
        pv_pos bp;
        int kw;
        pv_next(P);
        bp = P->tok.pos;
        if (P->tok.type != TK_KW) break;
        kw = P->tok.kw;
        if (kw == K_texture_list) {
            if (have_f) pv_fail(P, &bp, "texture_list after face_indices");
            pv_meshtex_list(P, n);
            continue;
        }
        if (kw != K_vertex_vectors && kw != K_normal_vectors && kw != K_face_indices && kw != K_normal_indices &&
            kw != K_uv_vectors && kw != K_uv_indices)
            break;
        if (n->tlist && !have_f && kw != K_face_indices)   /* POV-Ray reads face_indices next */
            pv_fail(P, &bp, "%s after texture_list (face_indices comes next)", pv_kw_name(kw));
        pv_expect(P, '{');
        switch (kw) {
        case K_vertex_vectors:
            if (have_f) pv_fail(P, &bp, "vertex_vectors after face_indices");
            nv = pv_count(P, "vertex_vectors", limit);
            if (nv == 0) pv_fail(P, &bp, "mesh2 without vertices");
            vp = pv_vectors(P, nv, 0);
            have_v = 1;
            break;
        case K_normal_vectors:
            if (have_f) pv_fail(P, &bp, "normal_vectors after face_indices");
            nn = pv_count(P, "normal_vectors", limit);
            vn = pv_vectors(P, nn, 1);
            break;
        case K_face_indices:
            if (!have_v) pv_fail(P, &bp, "face_indices before vertex_vectors");
            if (have_f) pv_fail(P, &bp, "a second face_indices");
            nt = pv_count(P, "face_indices", limit);
            if (nt == 0) pv_fail(P, &bp, "mesh2 without triangles");
            pv_indices(P, nt, nv, &idx, "face", &tix, n);
            have_f = 1;
            break;
        case K_normal_indices:
            if (!have_f) pv_fail(P, &bp, "normal_indices before face_indices");
            if (have_ni) pv_fail(P, &bp, "a second normal_indices");
            if (pv_count(P, "normal_indices", limit) != nt)
                pv_fail(P, &bp, "normal_indices must have as many entries as face_indices (%lu)", (unsigned long)nt);
            pv_indices(P, nt, nn, &ni, "normal", NULL, NULL);
            have_ni = 1;
            break;
        case K_uv_vectors: {
            size_t i, cap = 0;
            if (have_f) pv_fail(P, &bp, "uv_vectors after face_indices");
            if (have_uv) pv_fail(P, &bp, "a second uv_vectors");
            nuv = pv_count(P, "uv_vectors", limit);
            for (i = 0; i < nuv; i++) {    /* <u, v>, or promoted: the third component unused */
                double w[3];
                pv_vector(P, w);
                pv_comma(P);
                pv_grow(P, (void **)&vuv, &cap, 2 * i + 1, sizeof(double));
                vuv[2 * i] = w[0];
                vuv[2 * i + 1] = w[1];
            }
            have_uv = 1;
            uvpos = bp;
            break;
        }
        case K_uv_indices:
            if (!have_f) pv_fail(P, &bp, "uv_indices before face_indices");
            if (!have_uv) pv_fail(P, &bp, "uv_indices without uv_vectors");
            if (have_ui) pv_fail(P, &bp, "a second uv_indices");
            if (pv_count(P, "uv_indices", limit) != nt)
                pv_fail(P, &bp, "uv_indices must have as many entries as face_indices (%lu)", (unsigned long)nt);
            pv_indices(P, nt, nuv, &ui, "uv", NULL, NULL);
            have_ui = 1;
            break;
        }
        pv_expect(P, '}');
    }
    if (P->tok.type == TK_KW && P->tok.kw >= K_UNSUPPORTED) pv_expected(P, "");
    pv_unget(P);
    if (!have_v) pv_fail(P, pos, "mesh2 without vertex_vectors");
    if (!have_f) pv_fail(P, pos, "mesh2 without face_indices");
    if (nn > 0) {
        if (!have_ni) {
            if (nn != nv) pv_fail(P, pos, "mesh2 has normal_vectors but no normal_indices, and not one normal per vertex");
            ni = idx;
        }
        nidx = (int32_t *)pv_alloc(P, 3 * nt * sizeof(int32_t));
        for (t = 0; t < nt; t++) {
            const uint32_t *q = ni + 3 * t;
            if (pv_same_normals(vn + 3 * q[0], vn + 3 * q[1], vn + 3 * q[2])) {
                nidx[3 * t] = nidx[3 * t + 1] = nidx[3 * t + 2] = -1;
            } else {
                nidx[3 * t] = (int32_t)q[0]; nidx[3 * t + 1] = (int32_t)q[1]; nidx[3 * t + 2] = (int32_t)q[2];
                smooth = 1;
            }
        }
    }
    n->mesh = pv_mesh_build(P, vp, nv, idx, nt, vn, smooth ? nidx : NULL);
    if (have_uv) {                     /* without uv_indices the face indices pick the uv */
        const uint32_t *q = have_ui ? ui : idx;
        float *uv = (float *)pv_alloc(P, 6 * nt * sizeof(float));
        double *uvd = (double *)pv_alloc(P, 6 * nt * sizeof(double));
        for (t = 0; t < 3 * nt; t++) {
            if (q[t] >= nuv)
                pv_fail(P, &uvpos, "mesh2 has no uv_indices and a face index (%lu) beyond its uv_vectors (%lu)",
                        (unsigned long)q[t], (unsigned long)nuv);
            uvd[2 * t] = vuv[2 * q[t]];
            uvd[2 * t + 1] = vuv[2 * q[t] + 1];
            uv[2 * t] = (float)uvd[2 * t];
            uv[2 * t + 1] = (float)uvd[2 * t + 1];
        }
        n->mesh->uv = uv;
        n->mesh->uvd = uvd;
    }
    if (tix) {                         /* the corners as POV-Ray keeps them: single precision */
        double *c = (double *)pv_alloc(P, 9 * nt * sizeof *c);
        for (t = 0; t < 9 * nt; t++) c[t] = vp[3 * idx[t / 3] + t % 3];
        pv_meshtex_faces(P, n, tix, c);
        pv_free(P, c);
        pv_free(P, tix);
    }
    pv_free(P, vuv);
    pv_free(P, ui);
    if (ni && ni != idx) pv_free(P, ni);
    pv_free(P, vp); pv_free(P, vn); pv_free(P, idx); pv_free(P, nidx);
    n->prims = nt;
    pv_object_mods(P, n, "an object modifier or '}' in the mesh2");
    pv_leave(P);
    return n;
}

pv_node *pv_object_copy_mods(pv_parser *P, const pv_node *src)
{
    pv_node *n = pv_node_copy(P, src);
    if (n->kind == N_LIGHT) {
        for (;;) {                     /* a light keeps to the modifiers a light has */
            pv_next(P);
            if (P->tok.type == '}') break;
            if (P->tok.type == TK_KW && pv_is_transform_kw(P->tok.kw)) {
                pv_mat t;
                pv_transform_op(P, P->tok.kw, t);
                pv_compose(n->m, t, n->m);
                continue;
            }
            pv_expected(P, "a transform or '}'");
        }
    } else pv_object_mods(P, n, "an object modifier or '}' in the object");
    return n;
}

/* The body of an object keyword at P->tok; NULL if P->tok does not start an object. */
pv_node *pv_object(pv_parser *P)
{
    pv_pos pos = P->tok.pos;
    pv_node *n = NULL;
    int k;
    if (P->tok.type != TK_KW) return NULL;
    switch (P->tok.kw) {
    case K_sphere:
        n = pv_node_new(P, N_SPHERE, &pos);
        pv_expect(P, '{');
        pv_enter(P);
        pv_vector(P, n->g);
        pv_comma(P);
        n->g[3] = pv_float(P);
        pv_object_mods(P, n, "an object modifier or '}' in the sphere");
        break;
    case K_plane:
        n = pv_node_new(P, N_PLANE, &pos);
        pv_expect(P, '{');
        pv_enter(P);
        pv_vector(P, n->g);
        pv_comma(P);
        n->g[3] = pv_float(P);
        pv_object_mods(P, n, "an object modifier or '}' in the plane");
        break;
    case K_triangle:
        n = pv_node_new(P, N_TRIANGLE, &pos);
        pv_expect(P, '{');
        pv_enter(P);
        for (k = 0; k < 3; k++) {
            if (k) pv_comma(P);
            pv_vector(P, n->g + 3 * k);
        }
        pv_object_mods(P, n, "an object modifier or '}' in the triangle");
        break;
    case K_smooth_triangle:
        n = pv_node_new(P, N_SMOOTH, &pos);
        pv_expect(P, '{');
        pv_enter(P);
        for (k = 0; k < 3; k++) {
            if (k) pv_comma(P);
            pv_vector(P, n->g + 3 * k);
            pv_comma(P);
            pv_vector(P, n->g + 9 + 3 * k);
        }
        pv_object_mods(P, n, "an object modifier or '}' in the smooth_triangle");
        break;
    case K_box: case K_cylinder: case K_cone: case K_disc: case K_torus: case K_quadric:
        return pv_shape_parse(P);
    case K_poly: case K_cubic: case K_quartic:
        return pv_poly_parse(P);
    case K_blob:
        return pv_blob_parse(P);
    case K_prism: case K_polygon: case K_text:
        return pv_parse_outline(P);
    case K_superellipsoid:
        return pv_superellipsoid_parse(P);
    case K_sphere_sweep:
        return pv_sweep_parse(P);
    case K_bicubic_patch:
        return pv_bicubic_parse(P);
    case K_height_field: case K_lathe: case K_sor:
        return pv_parse_revolved(P);
    case K_julia_fractal:
        return pv_julia_parse(P);
    case K_isosurface:
        return pv_isosurface_parse(P);
    case K_mesh:
        return pv_parse_mesh(P, &pos);
    case K_mesh2:
        return pv_parse_mesh2(P, &pos);
    case K_light_source:
        return pv_parse_light(P, &pos);
    case K_intersection: case K_difference: case K_merge:
        return pv_parse_csg(P, &pos, P->tok.kw);
    case K_union: {
        size_t cap = 0;
        n = pv_node_new(P, N_UNION, &pos);
        pv_expect(P, '{');
        pv_enter(P);
        for (;;) {
            pv_node *kid;
            pv_next(P);
            kid = pv_object(P);
            if (!kid) break;
            pv_prims_add(P, &kid->pos, &n->prims, kid->prims);
            if (kid->depth >= n->depth) n->depth = kid->depth + 1;
            if (n->depth > 1000) pv_fail(P, &pos, "unions nested more than 1000 deep");
            pv_grow(P, (void **)&n->kids, &cap, n->nkids, sizeof *n->kids);
            n->kids[n->nkids++] = kid;
        }
        pv_unget(P);
        pv_object_mods(P, n, "an object, an object modifier or '}' in the union");
        break;
    }
    case K_light_group: {
        /* its lights light only its objects (and the scene's lights them too with
           global_lights on); shadows are cast as without it (build.c, rt.h) */
        size_t cap = 0;
        int global = 0;
        n = pv_node_new(P, N_UNION, &pos);
        n->light_group = 1;            /* each copy built is a group of its own (build.c) */
        pv_expect(P, '{');
        pv_enter(P);
        for (;;) {
            pv_node *kid;
            pv_next(P);
            if (P->tok.type == '}') break;
            if (P->tok.type == TK_KW && P->tok.kw == K_global_lights) { global = pv_optional_bool(P); continue; }
            kid = pv_object(P);
            if (!kid) {
                if (!pv_object_mod(P, n)) pv_expected(P, "an object, a light, global_lights, an object modifier or '}' in the light_group");
                continue;
            }
            pv_prims_add(P, &kid->pos, &n->prims, kid->prims);
            if (kid->depth >= n->depth) n->depth = kid->depth + 1;
            if (n->depth > 1000) pv_fail(P, &pos, "unions nested more than 1000 deep");
            pv_grow(P, (void **)&n->kids, &cap, n->nkids, sizeof *n->kids);
            n->kids[n->nkids++] = kid;
        }
        if (global) n->flags |= RT_OBJECT_GLOBAL_LIGHTS;
        break;
    }
    case K_object: {
        pv_node *src = NULL;
        pv_expect(P, '{');
        pv_enter(P);
        pv_next(P);
        if (P->tok.type == TK_IDENT) {
            pv_sym *e = pv_tok_sym(P, &P->tok);
            if (e && e->type == S_OBJECT) src = (pv_node *)e->ptr;
        } else src = pv_object(P);
        if (!src) pv_expected(P, "an object identifier or an object");
        n = pv_object_copy_mods(P, src);
        break;
    }
    default:
        if (pv_is_pov_object(P->tok.kw)) pv_unsupported_kw(P, &pos, P->tok.kw);
        return NULL;
    }
    pv_leave(P);
    return n;
}

/* '{' then an object identifier or an object (looks_like, projected_through, the object
   pattern): the object, a copy of a declared one where `copy` is set; NULL where neither
   follows. The brace is entered; *at is where the object begins. */
pv_node *pv_braced_object(pv_parser *P, pv_pos *at, int copy)
{
    pv_sym *e;
    pv_expect(P, '{');
    pv_enter(P);
    pv_next(P);
    *at = P->tok.pos;
    if (P->tok.type != TK_IDENT) return pv_object(P);
    e = pv_tok_sym(P, &P->tok);
    if (e && e->type == S_DEFERRED) pv_unusable(P, at, e);
    if (!e || e->type != S_OBJECT) return NULL;
    return copy ? pv_node_copy(P, (pv_node *)e->ptr) : (pv_node *)e->ptr;
}

/* Object keywords of POV-Ray that rt does not have (for a clearer message). */
static int pv_is_pov_object(int kw)
{
    static const char *const names[] = {
        "bicubic_patch", "height_field", "isosurface", "julia_fractal", "lathe",
        "light_group", "ovus", "parametric", "polygon", "polynomial", "prism",
        "sor", "sphere_sweep", "superellipsoid", "text"
    };
    size_t i;
    for (i = 0; i < sizeof names / sizeof *names; i++)
        if (strcmp(pv_kw_name(kw), names[i]) == 0) return 1;
    return 0;
}

/* Whether a keyword starts an object or a scene item: where a #declare's skipped value ends
   at the latest (pv_skip_value) */
int pv_starts_item(int kw)
{
    static const char *const items[] = { "fog", "rainbow", "sky_sphere", "default" };
    size_t i;
    switch (kw) {
    case K_sphere: case K_plane: case K_triangle: case K_smooth_triangle: case K_mesh: case K_mesh2:
    case K_light_source: case K_union: case K_object: case K_camera: case K_global_settings:
    case K_background: case K_media:
    case K_poly: case K_cubic: case K_quartic: case K_blob:
        return 1;
    }
    if (pv_is_pov_object(kw)) return 1;
    for (i = 0; i < sizeof items / sizeof *items; i++)
        if (strcmp(pv_kw_name(kw), items[i]) == 0) return 1;
    return 0;
}
