/* meshcam.c - POV-Ray 3.7's mesh_camera { RAYS_PER_PIXEL, DISTRIBUTION, mesh { } ... }: each
   pixel's rays start on faces of meshes and leave along the faces' normals, through a raygen
   program (pov_scene.raygen).

   What POV-Ray 3.7.0 does, as its renders show (one sample per pixel, no antialiasing):
   - the face of pixel (i, j) is number i + w * max(j - 1, 0) (w the image's width): the top
     two rows share the mesh's first row of faces, and the faces of the last row are never
     used;
   - its ray starts at the face's centroid, moved location.z along the face's unit normal
     (P1 - P2) x (P3 - P2), and goes along that normal, turned back where direction.z < 0;
     location and direction are the camera's resolved vectors (look_at and the camera's
     transforms count; their x and y do not); the point and the normal are then moved by
     the mesh's own transform (the normal as a normal);
   - distribution 0: ray r of a pixel uses mesh r (there must be a mesh for each ray), the
     pixel's colour the mean of the rays whose mesh has the face; 1: the meshes' faces are
     counted on as one list and the pixel traces its face once, however many rays are asked
     for; 2: the image is cut into as many columns of w / meshes pixels as there are meshes,
     column k using mesh k, with face number i + (w / meshes) * max(j - 1, 0) (i counted
     from the image's left edge, not the column's), one ray a pixel;
   - a pixel without a face is transparent black, as where another camera has no ray.
   Distribution 3 (faces found through their uv coordinates) and `smooth` (which POV-Ray
   takes only with distribution 3) are not supported. */
#include "pv.h"

#include <float.h>
#include <math.h>
#include <string.h>

/* A mesh's faces in object space: centroid and unit normal, 6 a face */
typedef struct pv_mc_faces { double *f; size_t nt; const pv_mesh *src; } pv_mc_faces;

typedef struct pv_mc_mesh {
    const pv_mc_faces *faces;
    pv_mat m, inv;                 /* object to world, and its inverse (for the normal) */
} pv_mc_mesh;

struct pv_meshcam {
    int rays, dist;
    pv_node **meshes;
    size_t nmeshes;
    pv_pos pos;
    /* built: */
    pv_mc_mesh *mesh;
    double loc_z;
    int reverse;
    size_t total;                  /* the faces of all meshes */
};

/* mesh_camera { RAYS DISTRIBUTION mesh { } ... } (no commas, as POV-Ray); P->tok is mesh_camera */
void pv_meshcam_parse(pv_parser *P, pv_camera *C)
{
    pv_meshcam *mc = (pv_meshcam *)pv_zalloc(P, sizeof *mc);
    pv_pos kp;
    double v;
    size_t cap = 0;
    mc->pos = P->tok.pos;
    pv_expect(P, '{');
    pv_enter(P);
    pv_next(P);
    kp = P->tok.pos;
    pv_unget(P);
    v = pv_float(P);
    if (!(v >= 1 && v <= 1e6) || v != floor(v))
        pv_fail(P, &kp, "mesh_camera: the rays per pixel (%g) must be a whole number from 1", v);
    mc->rays = (int)v;
    pv_next(P);
    kp = P->tok.pos;
    pv_unget(P);
    v = pv_float(P);
    if (v != 0 && v != 1 && v != 2 && v != 3)
        pv_fail(P, &kp, "mesh_camera: distribution type %g is not 0, 1, 2 or 3", v);
    if (v == 3) pv_fail(P, &kp, "mesh_camera distribution 3 (faces found through their uv coordinates) is not supported by rt");
    mc->dist = (int)v;
    if (mc->dist >= 2 && mc->rays != 1)
        pv_fail(P, &kp, "mesh_camera distribution %d takes 1 ray per pixel, not %d", mc->dist, mc->rays);
    for (;;) {
        pv_node *n;
        pv_next(P);
        if (P->tok.type == '}') break;
        if (P->tok.type == TK_KW && P->tok.kw == K_smooth)
            pv_fail(P, &P->tok.pos, "mesh_camera: smooth goes with distribution 3 only, which is not supported by rt");
        if (P->tok.type != TK_KW || P->tok.kw != K_mesh) pv_expected(P, "a mesh or '}' in the mesh_camera");
        n = pv_object(P);
        pv_grow(P, (void **)&mc->meshes, &cap, mc->nmeshes, sizeof *mc->meshes);
        mc->meshes[mc->nmeshes++] = n;
    }
    pv_leave(P);
    if (mc->nmeshes == 0) pv_fail(P, &mc->pos, "mesh_camera without a mesh");
    if (mc->dist == 0 && (size_t)mc->rays > mc->nmeshes)
        pv_fail(P, &mc->pos, "mesh_camera distribution 0: %d rays per pixel need as many meshes, not %lu",
                mc->rays, (unsigned long)mc->nmeshes);
    C->mc = mc;
}

static void pv_mc_ray(const pv_mc_mesh *m, const pv_meshcam *mc, size_t face, rt_ray *ray)
{
    const double *f = m->faces->f + 6 * face;
    double o[3], n[3], l;
    int i;
    for (i = 0; i < 3; i++) {
        o[i] = f[i] + mc->loc_z * f[3 + i];
        n[i] = mc->reverse ? -f[3 + i] : f[3 + i];
    }
    pv_xform_point((double (*)[4])m->m, o, o);
    pv_xform_normal((double (*)[4])m->inv, n, n);
    l = sqrt(n[0] * n[0] + n[1] * n[1] + n[2] * n[2]);
    if (l > 0) for (i = 0; i < 3; i++) n[i] /= l;
    ray->org = rt_vec(o[0], o[1], o[2]);
    ray->dir = rt_vec(n[0], n[1], n[2]);
    ray->tmin = 0;
    ray->tmax = FLT_MAX;
}

static rt_color pv_mc_raygen(rt_context *ctx, double x, double y, void *user)
{
    const pv_meshcam *mc = (const pv_meshcam *)user;
    int w = ctx->width, h = ctx->height;
    int i = x >= 0 ? (int)x : 0, j = y >= 0 ? (int)y : 0;
    size_t p, k;
    rt_ray ray;
    rt_color c = {0, 0, 0}, s;
    int traced = 0;
    if (i > w - 1) i = w - 1;
    if (j > h - 1) j = h - 1;
    j = j > 0 ? j - 1 : 0;
    if (mc->dist == 0) {
        int r;
        p = (size_t)j * (size_t)w + (size_t)i;
        for (r = 0; r < mc->rays; r++) {
            const pv_mc_mesh *m = &mc->mesh[r];
            if (p >= m->faces->nt) continue;
            pv_mc_ray(m, mc, p, &ray);
            s = rt_trace_camera(ctx, &ray);
            c.r += s.r; c.g += s.g; c.b += s.b;
            traced++;
        }
        if (traced > 1) { c.r /= traced; c.g /= traced; c.b /= traced; }
    } else {
        if (mc->dist == 1) {
            p = (size_t)j * (size_t)w + (size_t)i;
            for (k = 0; k < mc->nmeshes && p >= mc->mesh[k].faces->nt; k++) p -= mc->mesh[k].faces->nt;
        } else {
            size_t bw = (size_t)w / mc->nmeshes;
            k = bw ? (size_t)i / bw : mc->nmeshes;
            if (k >= mc->nmeshes) k = mc->nmeshes - 1;
            p = (size_t)j * bw + (size_t)i;
            if (p >= mc->mesh[k].faces->nt) k = mc->nmeshes;
        }
        if (k < mc->nmeshes) {
            pv_mc_ray(&mc->mesh[k], mc, p, &ray);
            c = rt_trace_camera(ctx, &ray);
            traced = 1;
        }
    }
    if (!traced) rt_no_ray(ctx);
    return c;
}

/* The camera's raygen program for out (cam: the resolved camera), its data kept with the scene */
void pv_meshcam_build(pv_parser *P, const pv_meshcam *src, const rt_camera *cam, pov_scene *out)
{
    pv_meshcam *mc = (pv_meshcam *)pv_keep(P, sizeof *mc);
    pv_mc_faces *faces = (pv_mc_faces *)pv_keep(P, src->nmeshes * sizeof *faces);
    size_t k, nf = 0, t;
    *mc = *src;
    mc->meshes = NULL;
    mc->mesh = (pv_mc_mesh *)pv_keep(P, src->nmeshes * sizeof *mc->mesh);
    mc->loc_z = cam->location.z;
    mc->reverse = cam->direction.z < 0;
    for (k = 0; k < src->nmeshes; k++) {
        const pv_node *n = src->meshes[k];
        const pv_mesh *me = n->mesh;
        pv_mc_mesh *m = &mc->mesh[k];
        size_t f;
        for (f = 0; f < nf && faces[f].src != me; f++) {}
        if (f == nf) {                 /* the first mesh with this data: its faces */
            pv_mc_faces *F = &faces[nf++];
            F->src = me;
            F->nt = me->nt;
            F->f = (double *)pv_keep(P, 6 * me->nt * sizeof *F->f);
            for (t = 0; t < me->nt; t++) {
                const float *a = me->pos + 3 * me->idx[3 * t], *b = me->pos + 3 * me->idx[3 * t + 1],
                            *c = me->pos + 3 * me->idx[3 * t + 2];
                double u[3], v[3], *o = F->f + 6 * t, l;
                int i;
                for (i = 0; i < 3; i++) {
                    o[i] = ((double)a[i] + b[i] + c[i]) / 3;
                    u[i] = (double)a[i] - b[i];
                    v[i] = (double)c[i] - b[i];
                }
                o[3] = u[1] * v[2] - u[2] * v[1];
                o[4] = u[2] * v[0] - u[0] * v[2];
                o[5] = u[0] * v[1] - u[1] * v[0];
                l = sqrt(o[3] * o[3] + o[4] * o[4] + o[5] * o[5]);
                if (l > 0) for (i = 3; i < 6; i++) o[i] /= l;
            }
        }
        m->faces = &faces[f];
        memcpy(m->m, n->m, sizeof m->m);
        if (!pv_invert(m->inv, m->m)) pv_fail(P, &n->pos, "mesh_camera: the mesh's transform is singular");
        mc->total += me->nt;
    }
    out->raygen = pv_mc_raygen;
    out->raygen_user = mc;
}
