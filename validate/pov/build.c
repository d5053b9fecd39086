/* build.c - the object tree to an rt_scene: transforms composed down the tree, textures
   handed down to the objects without one, materials shared, and the camera and settings. */
#include "pv.h"
#include "function.h"

#include <math.h>
#include <string.h>

/* ---- from the object tree to rt.h ---- */
#define PV_MTAB 4096
struct pv_emitter {
    pv_parser *P;
    rt_scene *s;
    rt_material *mats;
    int *ids;                      /* mats[k]'s material in the scene: texture maps' blends are
                                      added there but not here, so k and ids[k] part ways */
    int *tab;                      /* open addressing: index into mats + 1 */
    size_t nmats, cmats, cids, ntab;
    const pv_texture *itex;        /* the interior_texture handed down (NULL: none) */
    const pv_xf *itexw;            /* its space, as texw (NULL: the world, else &itexkeep) */
    pv_xf itexkeep;
};

rt_scene *pv_emitter_scene(pv_emitter *E) { return E->s; }
pv_parser *pv_emitter_parser(pv_emitter *E) { return E->P; }

static int pv_is_identity(pv_mat m)
{
    int i, j;
    for (i = 0; i < 3; i++)
        for (j = 0; j < 4; j++)
            if (m[i][j] != (i == j)) return 0;
    return 1;
}

static void pv_check(pv_parser *P, rt_result r, const pv_pos *pos)
{
    if (r == RT_ERROR_OUT_OF_MEMORY) pv_fail(P, pos, "out of memory");
    if (r == RT_ERROR_DEGENERATE) P->rejected++;
    else if (r != RT_OK) pv_fail(P, pos, "rt.h refused this object: %s", rt_result_string(r));
}

/* The space of a texture found on an object whose parent space is w: NULL for the world
   (then the texture's own pair, composed step by step, is used unchanged), else w with its
   inverse in *keep */
const pv_xf *pv_texture_space(pv_parser *P, pv_mat w, pv_xf *keep, const pv_pos *pos)
{
    if (pv_is_identity(w)) return NULL;
    if (!pv_xf_invert(keep, w)) pv_fail(P, pos, "the object's transform is singular");
    return keep;
}

/* inside: rt_material.inside of the material (0: none) */
static int pv_material_id_at(pv_emitter *E, const pv_texture *tex, const pv_xf *texw, const pv_interior *in, int inside)
{
    pv_parser *P = E->P;
    rt_material m;
    unsigned h;
    size_t i;
    int id, k;
    memset(&m, 0, sizeof m);           /* padding too: materials are compared as bytes */
    if (!tex) { tex = &P->deftex; texw = NULL; }
    if (tex->tmap) {                   /* a pattern texture: its textures, then their blend */
        pv_xf tw;
        int ids[POV_COLOR_MAP_MAX];
        if (tex->below) pv_fail(P, &tex->pos, "a layered texture with a texture_map is not supported by rt");
        if (!pv_xf_of(texw, &tex->pat, &tw)) pv_fail(P, &tex->pos, "the texture's transform is singular");
        for (k = 0; k < tex->tmap->count; k++) ids[k] = pv_material_id_at(E, &tex->tmap->tex[k], &tw, in, 0);
        memset(&m, 0, sizeof m);
        pv_texture_map_material(P, tex, texw, ids, &m);
        m.interior = in ? in->in : rt_material_default().interior;
        m.inside = inside;
        pv_check(P, rt_scene_add_material(E->s, &m, &id), &tex->pos);
        return id;
    }
    pv_rt_pigment(P, &tex->pig, texw, &m.pigment);
    pv_normal_program(P, &tex->nrm, texw, &m.normal);
    m.finish = tex->fin.f;
    if (m.finish.irid != 0) pv_irid_build(P, &tex->fin, &m.finish);
    if (tex->fin.crand) pv_beyond(P, &tex->fin.crand_pos, PV_BEYOND_CRAND);
    if (tex->below) m.layer_below = 1 + pv_material_id_at(E, tex->below, texw, in, 0);
    m.inside = inside;
    m.interior = in ? in->in : rt_material_default().interior;
    if (tex->fin.has_ior) m.interior.ior = (float)tex->fin.ior;   /* old syntax, moved as POV-Ray does */
    if (tex->fin.has_caustics) m.interior.caustics = (float)tex->fin.caustics;   /* unscaled there, as in POV-Ray */
    h = pv_hash((const char *)&m, sizeof m);
    for (i = h & (E->ntab - 1); E->tab[i]; i = (i + 1) & (E->ntab - 1))
        if (memcmp(&E->mats[E->tab[i] - 1], &m, sizeof m) == 0) return E->ids[E->tab[i] - 1];
    pv_check(P, rt_scene_add_material(E->s, &m, &id), &tex->pos);
    pv_grow(P, (void **)&E->mats, &E->cmats, E->nmats, sizeof *E->mats);
    pv_grow(P, (void **)&E->ids, &E->cids, E->nmats, sizeof *E->ids);
    E->ids[E->nmats] = id;
    E->mats[E->nmats++] = m;
    E->tab[i] = (int)E->nmats;
    if (2 * E->nmats > E->ntab) {      /* rehash */
        size_t j;
        pv_free(P, E->tab);
        E->ntab *= 2;
        E->tab = (int *)pv_zalloc(P, E->ntab * sizeof(int));
        for (j = 0; j < E->nmats; j++) {
            size_t q = pv_hash((const char *)&E->mats[j], sizeof m) & (E->ntab - 1);
            while (E->tab[q]) q = (q + 1) & (E->ntab - 1);
            E->tab[q] = (int)j + 1;
        }
    }
    return id;
}

/* The material of a surface with the texture tex and the interior_texture handed down. The
   inside material has the object's interior: it is the one medium on both sides. */
int pv_material_id(pv_emitter *E, const pv_texture *tex, const pv_xf *texw, const pv_interior *in)
{
    int inside = E->itex ? 1 + pv_material_id_at(E, E->itex, E->itexw, in, 0) : 0;
    return pv_material_id_at(E, tex, texw, in, inside);
}

int pv_map_material_id(pv_emitter *E, rt_material *m, const pv_interior *in, const pv_pos *pos)
{
    int id;
    m->interior = in ? in->in : rt_material_default().interior;
    m->inside = E->itex ? 1 + pv_material_id_at(E, E->itex, E->itexw, in, 0) : 0;
    pv_check(E->P, rt_scene_add_material(E->s, m, &id), pos);
    return id;
}

void pv_emit_inside_push(pv_emitter *E, const pv_node *n, pv_mat w, pv_emit_saved *s)
{
    s->itex = E->itex;
    s->itexw = E->itexw;
    s->itexkeep = E->itexkeep;
    if (n->itex) {
        E->itex = n->itex;
        E->itexw = pv_texture_space(E->P, w, &E->itexkeep, &n->pos);
    }
}

void pv_emit_inside_pop(pv_emitter *E, const pv_emit_saved *s)
{
    E->itex = s->itex;
    E->itexw = s->itexw;               /* NULL or &E->itexkeep */
    E->itexkeep = s->itexkeep;
}

static rt_vec3 pv_rv(const double v[3]) { return rt_vec((rt_real)v[0], (rt_real)v[1], (rt_real)v[2]); }

static void pv_inverse_for_normals(pv_parser *P, pv_mat m, pv_mat inv, const pv_pos *pos)
{
    if (!pv_invert(inv, m)) pv_fail(P, pos, "the object's transform is singular");
}

static void pv_emit_mesh(pv_emitter *E, pv_node *n, pv_mat m, int mat, unsigned flags)
{
    pv_parser *P = E->P;
    pv_mesh *M = n->mesh;
    rt_mesh_desc d;
    rt_real *pos = (rt_real *)pv_alloc(P, 3 * M->nv * sizeof(rt_real));
    rt_real *nrm = M->nrm ? (rt_real *)pv_alloc(P, 3 * M->nv * sizeof(rt_real)) : NULL;
    pv_mat inv;
    size_t i;
    int ident = pv_is_identity(m), id = -1;
    if (nrm && !ident) pv_inverse_for_normals(P, m, inv, &n->pos);
    for (i = 0; i < M->nv; i++) {
        double p[3];
        int k;
        for (k = 0; k < 3; k++) p[k] = M->pos[3 * i + k];
        if (!ident) pv_xform_point(m, p, p);
        for (k = 0; k < 3; k++) pos[3 * i + k] = (rt_real)p[k];
        if (nrm) {
            for (k = 0; k < 3; k++) p[k] = M->nrm[3 * i + k];
            if (!ident) pv_xform_normal(inv, p, p);
            for (k = 0; k < 3; k++) nrm[3 * i + k] = (rt_real)p[k];
        }
    }
    memset(&d, 0, sizeof d);
    d.positions = pos;
    d.normals = nrm;
    d.vertex_count = M->nv;
    d.indices = M->idx;
    d.triangle_count = M->nt;
    d.material = mat;
    d.flags = flags;
    pv_check(P, rt_scene_add_mesh(E->s, &d, &id), &n->pos);
    pv_uv_mesh(P, id, M);
    pv_free(P, pos);
    pv_free(P, nrm);
}

static void pv_emit_node(pv_emitter *E, pv_node *n, pv_mat w, const pv_texture *tex, const pv_xf *texw,
                         const pv_interior *in, unsigned flags);

/* w: this node's parent space to world; texw: the space of the texture handed down */
static void pv_emit(pv_emitter *E, pv_node *n, pv_mat w, const pv_texture *tex, const pv_xf *texw,
                    const pv_interior *in, unsigned flags)
{
    pv_emit_saved s;
    pv_emit_inside_push(E, n, w, &s);
    pv_emit_node(E, n, w, tex, texw, in, flags);
    pv_emit_inside_pop(E, &s);
}

static void pv_emit_node(pv_emitter *E, pv_node *n, pv_mat w, const pv_texture *tex, const pv_xf *texw,
                         const pv_interior *in, unsigned flags)
{
    pv_parser *P = E->P;
    pv_mat m;
    pv_xf own;
    int mat, k;
    /* CSG, clipped objects and inverted unions through rt_csg.h; an inverted shape is a shape */
    if (n->kind == N_CSG || n->clip || (n->inverse && n->kind == N_UNION)) {
        pv_emit_csg(E, n, w, tex, texw, in, flags);
        return;
    }
    pv_compose(m, w, n->m);
    if (n->light_group) {              /* a group of its own each time it is built */
        /* POV-Ray lights a group inside a group otherwise than as a group of its own */
        if (flags >> 8) pv_fail(P, &n->pos, "a light_group inside a light_group is not supported by rt");
        if (P->light_groups >= RT_OBJECT_LIGHT_GROUP_MAX) pv_fail(P, &n->pos, "too many light groups");
        flags |= RT_OBJECT_LIGHT_GROUP(++P->light_groups);
    }
    flags |= n->flags;
    if (n->tex) { tex = n->tex; texw = pv_texture_space(P, w, &own, &n->pos); }
    if (n->in) in = n->in;
    if (n->kind == N_UNION) {
        size_t i;
        for (i = 0; i < n->nkids; i++) pv_emit(E, n->kids[i], m, tex, texw, in, flags);
        return;
    }
    if (n->kind == N_LIGHT) {
        rt_light l;
        size_t i;
        pv_light_world(P, n, m, &l);
        if (n->through) l.projected_through = pv_projector(P, n->through, m);
        l.group = flags >> 8;          /* its light_group (RT_OBJECT_LIGHT_GROUP), 0: none */
        pv_check(P, rt_scene_add_light(E->s, &l, NULL), &n->pos);
        for (i = 0; i < n->nkids; i++)   /* looks_like */
            pv_emit(E, n->kids[i], m, tex, texw, in, flags | RT_OBJECT_NO_SHADOW);
        return;
    }
    P->uv_here = n->kind == N_MESH && ((n->mesh && n->mesh->uv) || n->bez);   /* a patch: its parameters */
    mat = pv_material_id(E, tex, texw, in);
    P->uv_here = 0;
    switch (n->kind) {
    case N_SPHERE: {
        double c[3], s2 = 0, err = 0;
        int i, j;
        for (i = 0; i < 3; i++) for (j = 0; j < 3; j++) s2 += m[i][j] * m[i][j];
        s2 /= 3;
        for (i = 0; i < 3; i++)
            for (j = 0; j < 3; j++) {
                double dot = m[0][i] * m[0][j] + m[1][i] * m[1][j] + m[2][i] * m[2][j];
                err += fabs(dot - (i == j ? s2 : 0));
            }
        if (!(err <= 1e-9 * s2) || n->inverse) {   /* an ellipsoid, or inside out */
            pv_shape_emit(P, E->s, n, m, mat, flags);
            return;
        }
        pv_xform_point(m, n->g, c);
        pv_check(P, rt_scene_add_sphere(E->s, pv_rv(c), (rt_real)(n->g[3] * sqrt(s2)), mat, flags, NULL), &n->pos);
        return;
    }
    case N_PLANE: {
        double nn[3], p0[3], g[4], l = pv_len3(n->g), d;
        pv_mat inv;
        for (k = 0; k < 4; k++) g[k] = n->inverse ? -n->g[k] : n->g[k];   /* the other half-space */
        if (pv_is_identity(m) || !(l > 0)) {
            pv_check(P, rt_scene_add_plane(E->s, pv_rv(g), (rt_real)g[3], mat, flags, NULL), &n->pos);
            return;
        }
        for (k = 0; k < 3; k++) { nn[k] = g[k] / l; p0[k] = nn[k] * g[3]; }
        pv_inverse_for_normals(P, m, inv, &n->pos);
        pv_xform_point(m, p0, p0);
        pv_xform_normal(inv, nn, nn);
        l = pv_len3(nn);
        for (k = 0; k < 3; k++) nn[k] /= l;
        d = nn[0] * p0[0] + nn[1] * p0[1] + nn[2] * p0[2];
        pv_check(P, rt_scene_add_plane(E->s, pv_rv(nn), (rt_real)d, mat, flags, NULL), &n->pos);
        return;
    }
    case N_TRIANGLE: {
        double p[3][3];
        for (k = 0; k < 3; k++) pv_xform_point(m, n->g + 3 * k, p[k]);
        pv_check(P, rt_scene_add_triangle(E->s, pv_rv(p[0]), pv_rv(p[1]), pv_rv(p[2]), mat, flags, NULL), &n->pos);
        return;
    }
    case N_SMOOTH: {
        rt_vec3 pp[3], nn[3];
        pv_mat inv;
        double p[3];
        pv_inverse_for_normals(P, m, inv, &n->pos);
        for (k = 0; k < 3; k++) {
            pv_xform_point(m, n->g + 3 * k, p);
            pp[k] = pv_rv(p);
            pv_xform_normal(inv, n->g + 9 + 3 * k, p);
            nn[k] = pv_rv(p);
        }
        pv_check(P, rt_scene_add_smooth_triangle(E->s, pp, nn, mat, flags, NULL), &n->pos);
        return;
    }
    case N_MESH:
        if (n->bez) {                  /* tessellated where POV-Ray does: in world space */
            pv_node t = *n;
            pv_mat id;
            pv_identity(id);
            t.mesh = pv_bicubic_mesh(P, n->bez, m, &n->pos);
            pv_emit_mesh(E, &t, id, mat, flags);
            pv_mesh_free(P, t.mesh);
            return;
        }
        if (n->tlist) {
            P->uv_here = n->mesh->uv != NULL;
            mat = pv_meshtex_material(E, n, w, m, mat, in);
            P->uv_here = 0;
        }
        pv_emit_mesh(E, n, m, mat, flags);
        return;
    case N_BOX: case N_CYLINDER: case N_CONE: case N_DISC: case N_TORUS: case N_QUADRIC: case N_POLY: case N_BLOB: case N_PRISM:
    case N_SUPERELLIPSOID: case N_SWEEP:
    case N_LATHE: case N_SOR: case N_HFIELD: case N_JULIA:
        if (n->btex) mat = pv_blobtex_material(E, n, w, m, mat, in);
        pv_shape_emit(P, E->s, n, m, mat, flags);
        return;
    case N_ISOSURFACE:
        pv_isosurface_emit(P, E->s, n, m, mat, flags);
        return;
    }
}

const rt_scene *pv_projector(pv_parser *P, pv_node *n, pv_mat m)
{
    pv_emitter E;
    rt_scene *s;
    if (rt_scene_create(&s, P->opt.scene_desc) != RT_OK) pv_fail(P, &n->pos, "out of memory");
    pv_keep_scene(P, s);               /* freed with the scene, on an error too */
    memset(&E, 0, sizeof E);
    E.P = P;
    E.s = s;
    E.ntab = PV_MTAB;
    E.tab = (int *)pv_zalloc(P, E.ntab * sizeof(int));
    pv_emit(&E, n, m, NULL, NULL, NULL, 0);
    pv_free(P, E.tab);
    if (rt_scene_commit(s) != RT_OK) pv_fail(P, &n->pos, "projected_through: this object could not be built");
    return s;
}

/* ---- trace() ---- */
typedef struct pv_traced {
    const pv_node *n;
    rt_scene *s;
    rt_context ctx;
    struct pv_traced *next;
} pv_traced;

void pv_traced_free(pv_parser *P)
{
    while (P->traced) {
        pv_traced *t = P->traced;
        P->traced = t->next;
        rt_scene_destroy(t->s);
        pv_free(P, t);
    }
}

int pv_trace_object(pv_parser *P, pv_node *n, const double o[3], const double d[3], double p[3], double nrm[3])
{
    pv_traced *t;
    rt_ray ray;
    rt_hit h;
    double len = pv_len3(d);
    int i;
    for (t = P->traced; t && t->n != n; t = t->next) {}
    if (!t) {
        pv_emitter E;
        pv_mat id;
        rt_render_desc rd;
        t = (pv_traced *)pv_zalloc(P, sizeof *t);
        t->n = n;
        if (rt_scene_create(&t->s, P->opt.scene_desc) != RT_OK) pv_fail(P, &n->pos, "out of memory");
        t->next = P->traced;
        P->traced = t;                 /* freed from here, on an error too */
        memset(&E, 0, sizeof E);
        E.P = P;
        E.s = t->s;
        E.ntab = PV_MTAB;
        E.tab = (int *)pv_zalloc(P, E.ntab * sizeof(int));
        pv_identity(id);
        pv_emit(&E, n, id, NULL, NULL, NULL, 0);
        pv_free(P, E.tab);
        if (rt_scene_commit(t->s) != RT_OK) pv_fail(P, &n->pos, "trace(): this object could not be built");
        memset(&rd, 0, sizeof rd);
        rd.width = rd.height = 1;
        rt_context_init(&t->ctx, t->s, &rd);
    }
    if (!(len > 0) || len != len) return 0;
    ray.org = rt_vec((rt_real)o[0], (rt_real)o[1], (rt_real)o[2]);
    ray.dir = rt_vec((rt_real)(d[0] / len), (rt_real)(d[1] / len), (rt_real)(d[2] / len));
    /* POV-Ray's bounds on every intersection depth (MIN_ISECT_DEPTH, MAX_DISTANCE): a trace
       from a point on the surface does not find that surface again */
    ray.tmin = (rt_real)1e-4;
    ray.tmax = (rt_real)1e7;
    if (!rt_intersect(&t->ctx, &ray, &h)) return 0;
    /* as POV-Ray: the start plus the depth along the unit direction (rt.h's h.p comes from
       the primitive, and differs in the last bits) */
    for (i = 0; i < 3; i++) p[i] = o[i] + (double)h.t * (d[i] / len);
    nrm[0] = h.n.x; nrm[1] = h.n.y; nrm[2] = h.n.z;
    return 1;
}

void pv_build(pv_parser *P, pov_scene *out)
{
    pv_emitter E;
    pv_mat id;
    rt_camera_desc cd;
    rt_scene_info info;
    size_t i;
    double v = pv_effective_version(P);
    memset(&E, 0, sizeof E);
    E.P = P;
    if (rt_scene_create(&P->scene, P->opt.scene_desc) != RT_OK) pv_fail(P, NULL, "out of memory");
    E.s = P->scene;
    E.ntab = PV_MTAB;
    E.tab = (int *)pv_zalloc(P, E.ntab * sizeof(int));
    pv_identity(id);
    for (i = 0; i < P->nobjs; i++) pv_emit(&E, P->objs[i], id, NULL, NULL, NULL, 0);
    pv_build_fogs(P, E.s);
    pv_build_rainbows(P, E.s);

    P->g.legacy_opacity = v < 3.7 - 1e-9;
    if (rt_scene_set_settings(P->scene, &P->g) != RT_OK)
        pv_fail(P, NULL, "%s: invalid global settings (a value that is not finite)", P->src[0]->name);

    cd = P->cam.d;
    if (rt_camera_init(&out->camera, &cd) != RT_OK)
        pv_fail(P, P->cam.pos.file ? &P->cam.pos : NULL,
                "the camera is degenerate (look_at at the location, parallel up and right, or a value that is not finite)");
    if (!pv_is_identity(P->cam.m)) {
        rt_camera *c = &out->camera;
        double p[3];
        p[0] = c->location.x; p[1] = c->location.y; p[2] = c->location.z;
        pv_xform_point(P->cam.m, p, p); c->location = pv_rv(p);
        p[0] = c->direction.x; p[1] = c->direction.y; p[2] = c->direction.z;
        pv_xform_dir(P->cam.m, p, p); c->direction = pv_rv(p);
        p[0] = c->up.x; p[1] = c->up.y; p[2] = c->up.z;
        pv_xform_dir(P->cam.m, p, p); c->up = pv_rv(p);
        p[0] = c->right.x; p[1] = c->right.y; p[2] = c->right.z;
        pv_xform_dir(P->cam.m, p, p); c->right = pv_rv(p);
    }
    pv_normal_program(P, &P->cam.normal, NULL, &out->camera.normal);
    if (P->cam.mc) pv_meshcam_build(P, P->cam.mc, &out->camera, out);

    if (P->has_gamma) {
        out->gamma_mode = P->gamma == 1 ? POV_GAMMA_LINEAR : POV_GAMMA_POWER;
        out->assumed_gamma = P->gamma;
    } else if (v >= 3.7 - 1e-9) {
        out->gamma_mode = POV_GAMMA_LINEAR;
        if (P->version_set) pv_warn(P, NULL, "%s: no assumed_gamma: 1.0 is used, as POV-Ray 3.7 does", P->src[0]->name);
    } else {
        out->gamma_mode = POV_GAMMA_LEGACY;
    }
    if (!P->version_set) pv_warn(P, NULL, "%s: no #version: read as a POV-Ray 3.6 scene, as POV-Ray 3.7 does", P->src[0]->name);
    out->assumed_gamma = P->has_gamma ? P->gamma : 1;
    out->version = v;
    out->settings = P->g;
    rt_scene_get_info(P->scene, &info);
    out->spheres = info.spheres;
    out->planes = info.planes;
    out->triangles = info.triangles;
    out->lights = info.lights;
    out->rejected = info.rejected;
    if (info.rejected) pv_warn(P, NULL, "%s: %lu degenerate primitives were dropped", P->src[0]->name, (unsigned long)info.rejected);
    out->warnings = P->warnings;
    pv_patterns_keep(P, out);
    out->scene = P->scene;
    P->scene = NULL;
    out->kept = P->kept;
    P->kept = NULL;
}
