/* meshcam.c - POV-Ray 3.7's mesh_camera { RAYS_PER_PIXEL, DISTRIBUTION, mesh { } ... }: each
   pixel's rays start on faces of meshes and leave along the faces' normals, through a raygen
   program (pov_scene.raygen).

   What POV-Ray 3.7.0 does, as its renders show (one sample per pixel, no antialiasing):
   - the face of pixel (i, j) is number i + w * max(j - 1, 0) (w the image's width): the top
     two rows share the mesh's first row of faces, and the faces of the last row are never
     used;
   - its ray starts at the face's centroid (summed and divided in float, from the corners kept as
     floats), moved location.z along the face's normal (P3 - P1) x (P2 - P1) (normalised from
     the parsed corners in double for mesh {}, from the float corners for mesh2, and kept as
     float), and goes along that normal, turned back where direction.z < 0; mesh {}'s degenerate
     faces are not counted, as POV-Ray's parser drops them;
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
   - distribution 3 (one ray a pixel, the first mesh only): POV-Ray's image point (x, y)
     (rt's x, and its y less 1: POV-Ray moves the pixel's corner by +0.5 in x and -0.5 in
     y; clipped to the image) is the uv point u = (x - 0.5) / w,
     v = 1 - (y + 0.5) / h; the first of the faces POV-Ray keeps whose uv triangle holds it
     (all three barycentrics >= 0) gives the ray: its start the corners weighted by those
     barycentrics, its direction the face's normal, or with `smooth` the corners' normals so
     weighted (the first corner's alone where the second and third weigh under 1e-6), not
     normalised before the start is moved location.z along it; then as above. A pixel whose
     uv no face holds has no ray. With smooth, a flat face (a triangle, or corners whose
     normals are equal) takes its face normal at each corner: POV-Ray reads a triangle's
     corner normals at index -1 then, and a flat smooth_triangle's given normals. A face of zero uv area holds no point here (POV-Ray's
     barycentrics are then NaN and it takes the face, with a start that is NaN). */
#include "pv.h"

#include <float.h>
#include <math.h>
#include <string.h>

/* A mesh's faces in object space: centroid and normal, 6 a face (the faces POV-Ray keeps) */
typedef struct pv_mc_faces { double *f; size_t nt; const pv_mesh *src; } pv_mc_faces;

typedef struct pv_mc_mesh {
    const pv_mc_faces *faces;
    pv_mat m, inv;                 /* object to world, and its inverse (for the normal) */
} pv_mc_mesh;

/* distribution 3: the first mesh's faces, found by uv through a grid of G x G cells over
   [0, 1)^2, each cell listing in order the faces whose uv bounds meet it */
typedef struct pv_mc_uv {
    size_t nt;
    double *f;                     /* a face: corners 9, uv 6, flat normal 3, corner normals 9 */
    size_t G, *start, *list;       /* cell c's faces: list[start[c] .. start[c + 1]) */
} pv_mc_uv;
#define PV_MC_UVF 27

struct pv_meshcam {
    int rays, dist, smooth;
    const pv_mc_uv *uv;            /* built: distribution 3 */
    pv_node **meshes;
    size_t nmeshes;
    pv_pos pos;
    /* built: */
    pv_mc_mesh *mesh;
    double loc_z;
    int reverse;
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
    mc->dist = (int)v;
    if (mc->dist >= 2 && mc->rays != 1)
        pv_fail(P, &kp, "mesh_camera distribution %d takes 1 ray per pixel, not %d", mc->dist, mc->rays);
    for (;;) {
        pv_node *n;
        pv_next(P);
        if (P->tok.type == '}') break;
        if (P->tok.type == TK_KW && P->tok.kw == K_smooth && mc->nmeshes > 0) {
            if (mc->dist != 3) pv_fail(P, &P->tok.pos, "mesh_camera: smooth goes with distribution 3 only");
            mc->smooth = 1;
            pv_expect(P, '}');
            break;
        }
        if (P->tok.type != TK_KW || P->tok.kw != K_mesh) pv_expected(P, "a mesh or '}' in the mesh_camera");
        n = pv_object(P);
        pv_grow(P, (void **)&mc->meshes, &cap, mc->nmeshes, sizeof *mc->meshes);
        mc->meshes[mc->nmeshes++] = n;
    }
    pv_leave(P);
    if (mc->nmeshes == 0) pv_fail(P, &mc->pos, "mesh_camera without a mesh");
    if (mc->dist == 3 && mc->nmeshes > 1)
        pv_warn(P, &mc->pos, "mesh_camera distribution 3 uses the first mesh only");
    if (mc->dist == 0 && (size_t)mc->rays > mc->nmeshes)
        pv_fail(P, &mc->pos, "mesh_camera distribution 0: %d rays per pixel need as many meshes, not %lu",
                mc->rays, (unsigned long)mc->nmeshes);
    C->mc = mc;
}

/* POV-Ray's flat normal of a mesh face: (p3 - p1) x (p2 - p1) from the corners it computes it from
   (mesh {}: the parsed ones, in double; mesh2: the stored floats), scaled by 1 / length, kept as
   float (zero for a degenerate face). A ray that starts on a face leaves along it, so this
   rounding moves the hit point: the corners' floats give a small face's edges only a few float
   steps long and a normal off by 1e-5. */
static void pv_mc_normal(double p[3][3], float n[3])
{
    double u[3], v[3], w[3], l;
    int i;
    for (i = 0; i < 3; i++) { u[i] = p[1][i] - p[0][i]; v[i] = p[2][i] - p[0][i]; }
    w[0] = v[1] * u[2] - v[2] * u[1];
    w[1] = v[2] * u[0] - v[0] * u[2];
    w[2] = v[0] * u[1] - v[1] * u[0];
    l = sqrt(w[0] * w[0] + w[1] * w[1] + w[2] * w[2]);
    if (l == 0) { n[0] = n[1] = n[2] = 0; return; }
    l = 1 / l;
    for (i = 0; i < 3; i++) n[i] = (float)(w[i] * l);
}

/* A mesh {} face's normal for pv_mesh.fnrm, from its parsed corners; NaN where POV-Ray's parser
   drops the face as degenerate: (p1 - p2) x (p3 - p2) exactly zero */
void pv_meshcam_face_normal(double p[3][3], float n[3])
{
    double d[3], e[3], w[3];
    int i;
    for (i = 0; i < 3; i++) { d[i] = p[0][i] - p[1][i]; e[i] = p[2][i] - p[1][i]; }
    w[0] = d[1] * e[2] - d[2] * e[1];
    w[1] = d[2] * e[0] - d[0] * e[2];
    w[2] = d[0] * e[1] - d[1] * e[0];
    if (sqrt(w[0] * w[0] + w[1] * w[1] + w[2] * w[2]) == 0) n[0] = n[1] = n[2] = (float)NAN;
    else pv_mc_normal(p, n);
}

/* The centroid as POV-Ray computes it: in float, from the stored float corners */
static double pv_mc_centroid(float a, float b, float c)
{
    volatile float s = a + b;      /* volatile: no wider evaluation or contraction */
    s = s + c;
    s = s / 3;
    return s;
}

/* The ray from o along n, both in the mesh's space, into the world */
static void pv_mc_world_ray(const pv_mc_mesh *m, double o[3], double n[3], rt_ray *ray)
{
    double l;
    int i;
    pv_xform_point((double (*)[4])m->m, o, o);
    pv_xform_normal((double (*)[4])m->inv, n, n);
    l = sqrt(n[0] * n[0] + n[1] * n[1] + n[2] * n[2]);
    if (l > 0) { l = 1 / l; for (i = 0; i < 3; i++) n[i] *= l; }
    ray->org = rt_vec(o[0], o[1], o[2]);
    ray->dir = rt_vec(n[0], n[1], n[2]);
    ray->tmin = 0;
    ray->tmax = FLT_MAX;
}

static void pv_mc_ray(const pv_mc_mesh *m, const pv_meshcam *mc, size_t face, rt_ray *ray)
{
    const double *f = m->faces->f + 6 * face;
    double o[3], n[3];
    int i;
    for (i = 0; i < 3; i++) {
        o[i] = f[i] + mc->loc_z * f[3 + i];
        n[i] = mc->reverse ? -f[3 + i] : f[3 + i];
    }
    pv_mc_world_ray(m, o, n, ray);
}

/* distribution 3's ray for rt's image point (x, y); 0 where no face holds its uv */
static int pv_mc_uv_ray(const pv_meshcam *mc, rt_context *ctx, double x, double y, rt_ray *ray)
{
    const pv_mc_uv *U = mc->uv;
    const pv_mc_mesh *m = &mc->mesh[0];
    double w = ctx->width, h = ctx->height, u, v, o[3], n[3];
    size_t cu, cv, c, k;
    int i;
    y -= 1;                        /* POV-Ray's point: x + 0.5, y - 0.5 from the pixel's corner */
    x = x < 0 ? 0 : x > w - 1 ? w - 1 : x;
    y = y < 0 ? 0 : y > h - 1 ? h - 1 : y;
    u = (x - 0.5) / w;
    v = 1.0 - (y + 0.5) / h;
    cu = u > 0 ? (size_t)(u * (double)U->G) : 0;
    cv = v > 0 ? (size_t)(v * (double)U->G) : 0;
    if (cu >= U->G) cu = U->G - 1;
    if (cv >= U->G) cv = U->G - 1;
    c = cv * U->G + cu;
    for (k = U->start[c]; k < U->start[c + 1]; k++) {
        const double *f = U->f + PV_MC_UVF * U->list[k];
        const double *t = f + 9;
        double sc = (t[2] - t[0]) * (t[5] - t[1]) - (t[4] - t[0]) * (t[3] - t[1]);
        double b1 = ((t[2] - u) * (t[5] - v) - (t[4] - u) * (t[3] - v)) / sc;
        double b2 = ((t[4] - u) * (t[1] - v) - (t[0] - u) * (t[5] - v)) / sc;
        double b3 = ((t[0] - u) * (t[3] - v) - (t[2] - u) * (t[1] - v)) / sc;
        if (!(b1 >= 0 && b2 >= 0 && b3 >= 0)) continue;
        for (i = 0; i < 3; i++) {
            o[i] = f[i] * b1 + f[3 + i] * b2 + f[6 + i] * b3;
            n[i] = f[15 + i];
        }
        if (mc->smooth && b2 + b3 >= 1e-6)
            for (i = 0; i < 3; i++) n[i] = f[18 + i] * b1 + f[21 + i] * b2 + f[24 + i] * b3;
        else if (mc->smooth)
            for (i = 0; i < 3; i++) n[i] = f[18 + i];
        for (i = 0; i < 3; i++) {
            o[i] += mc->loc_z * n[i];
            if (mc->reverse) n[i] = -n[i];
        }
        pv_mc_world_ray(m, o, n, ray);
        return 1;
    }
    return 0;
}

/* Whether POV-Ray's mesh exchanges a face's first two corners (p: 9, n: its normal): it
   orders them by the sign of the face's 2D cross product across the normal's dominant axis */
static int pv_mc_swapped(const double *p, const double *n)
{
    double ax = fabs(n[0]), ay = fabs(n[1]), az = fabs(n[2]);
    int a, b;                      /* the two axes other than the dominant one */
    if (ax > ay) { if (ax > az) { a = 1; b = 2; } else { a = 0; b = 1; } }
    else if (ay > az) { a = 0; b = 2; } else { a = 0; b = 1; }
    return (p[3 + a] - p[6 + a]) * (p[3 + b] - p[b]) < (p[3 + b] - p[6 + b]) * (p[3 + a] - p[a]);
}

static void pv_mc_swap(double *a, double *b, int n)
{
    int i;
    for (i = 0; i < n; i++) { double t = a[i]; a[i] = b[i]; b[i] = t; }
}

/* distribution 3's faces of the mesh n (those POV-Ray keeps, in order) and their grid */
static const pv_mc_uv *pv_mc_uv_build(pv_parser *P, const pv_node *n)
{
    const pv_mesh *me = n->mesh;
    pv_mc_uv *U = (pv_mc_uv *)pv_keep(P, sizeof *U);
    size_t t, c, total = 0, *fill;
    int pass;
    U->f = (double *)pv_keep(P, (me->nt ? me->nt : 1) * PV_MC_UVF * sizeof *U->f);
    for (t = 0; t < me->nt; t++) {
        double *f = U->f + PV_MC_UVF * U->nt;
        int k, i;
        for (k = 0; k < 3; k++) {
            uint32_t vi = me->idx[3 * t + k];
            for (i = 0; i < 3; i++) f[3 * k + i] = me->pos[3 * vi + i];
            f[9 + 2 * k] = me->uvd ? me->uvd[6 * t + 2 * k] : 0;
            f[10 + 2 * k] = me->uvd ? me->uvd[6 * t + 2 * k + 1] : 0;
        }
        if (me->fnrm) {
            if (isnan(me->fnrm[3 * t])) continue;
            for (i = 0; i < 3; i++) f[15 + i] = me->fnrm[3 * t + i];
        } else {
            double p[3][3];
            float fn[3];
            for (k = 0; k < 9; k++) p[k / 3][k % 3] = f[k];
            pv_mc_normal(p, fn);
            for (i = 0; i < 3; i++) f[15 + i] = fn[i];
        }
        for (k = 0; k < 3; k++)
            for (i = 0; i < 3; i++)
                f[18 + 3 * k + i] = me->nrm ? me->nrm[3 * me->idx[3 * t + k] + i] : f[15 + i];
        if (pv_mc_swapped(f, f + 15)) { /* as POV-Ray stores the face: corners 1 and 2 exchanged */
            pv_mc_swap(f, f + 3, 3);
            pv_mc_swap(f + 9, f + 11, 2);
            pv_mc_swap(f + 18, f + 21, 3);
        }
        U->nt++;
    }
    for (U->G = 1; U->G < 1024 && U->G * U->G < U->nt; U->G *= 2) {}
    U->start = (size_t *)pv_keep(P, (U->G * U->G + 1) * sizeof *U->start);
    fill = (size_t *)pv_zalloc(P, (U->G * U->G + 1) * sizeof *fill);
    for (pass = 0; pass < 2; pass++) {
        if (pass) {
            for (c = 0; c < U->G * U->G; c++) { U->start[c + 1] += U->start[c]; }
            total = U->start[U->G * U->G];
            U->list = (size_t *)pv_keep(P, (total ? total : 1) * sizeof *U->list);
        }
        for (t = 0; t < U->nt; t++) {
            const double *q = U->f + PV_MC_UVF * t + 9;
            double lo[2], hi[2];
            size_t a[2], b[2], i, j;
            int d;
            for (d = 0; d < 2; d++) {
                lo[d] = fmin(q[d], fmin(q[2 + d], q[4 + d]));
                hi[d] = fmax(q[d], fmax(q[2 + d], q[4 + d]));
                if (!(hi[d] >= -1) || !(lo[d] < 1)) break;   /* holds no image point */
                a[d] = lo[d] > 0 ? (size_t)(lo[d] * (double)U->G) : 0;
                b[d] = hi[d] > 0 ? (size_t)(hi[d] * (double)U->G) : 0;
                if (b[d] >= U->G) b[d] = U->G - 1;
                if (a[d] > b[d]) a[d] = b[d];
            }
            if (d < 2) continue;
            for (j = a[1]; j <= b[1]; j++)
                for (i = a[0]; i <= b[0]; i++) {
                    c = j * U->G + i;
                    if (pass) U->list[U->start[c] + fill[c]++] = t;
                    else U->start[c + 1]++;
                }
        }
    }
    pv_free(P, fill);
    return U;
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
    if (mc->dist == 3) {
        if (pv_mc_uv_ray(mc, ctx, x, y, &ray)) {
            c = rt_trace_camera(ctx, &ray);
            traced = 1;
        }
    } else if (mc->dist == 0) {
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
            F->f = (double *)pv_keep(P, 6 * me->nt * sizeof *F->f);
            for (t = 0, F->nt = 0; t < me->nt; t++) {
                const float *a = me->pos + 3 * me->idx[3 * t], *b = me->pos + 3 * me->idx[3 * t + 1],
                            *c = me->pos + 3 * me->idx[3 * t + 2];
                double *o = F->f + 6 * F->nt;
                int i;
                if (me->fnrm) {
                    if (isnan(me->fnrm[3 * t])) continue;
                    for (i = 0; i < 3; i++) o[3 + i] = me->fnrm[3 * t + i];
                } else {               /* mesh2: POV-Ray takes its normals from the stored corners */
                    double p[3][3];
                    float fn[3];
                    for (i = 0; i < 3; i++) { p[0][i] = a[i]; p[1][i] = b[i]; p[2][i] = c[i]; }
                    pv_mc_normal(p, fn);
                    for (i = 0; i < 3; i++) o[3 + i] = fn[i];
                }
                for (i = 0; i < 3; i++) o[i] = pv_mc_centroid(a[i], b[i], c[i]);
                F->nt++;
            }
        }
        m->faces = &faces[f];
        memcpy(m->m, n->m, sizeof m->m);
        if (!pv_invert(m->inv, m->m)) pv_fail(P, &n->pos, "mesh_camera: the mesh's transform is singular");
    }
    if (mc->dist == 3) mc->uv = pv_mc_uv_build(P, src->meshes[0]);
    out->raygen = pv_mc_raygen;
    out->raygen_user = mc;
}
