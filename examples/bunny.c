/* bunny.c - the Stanford bunny on a checkered floor, in clay and in glass.

       bunny [output-dir [model.obj]]

   It shows how a triangle mesh gets into rt.h: the Wavefront OBJ reader rt_obj.h, smooth vertex
   normals, and one rt_scene_add_mesh() call per copy. A mesh is one object, so the glass
   bunny is one closed solid for refraction, as a POV-Ray mesh with an interior is. The model
   is examples/data/bunny.obj (see examples/data/README.md for its origin). */
#define RT_IMPLEMENTATION
#include "rt.h"
#define RT_IMAGE_IMPLEMENTATION
#include "rt_image.h"
#include "example.h"
#define RT_OBJ_REAL rt_real
#define RT_OBJ_IMPLEMENTATION
#include "rt_obj.h"

#include <math.h>
#include <stdint.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

enum { WIDTH = 640, HEIGHT = 480 };

/* The mesh as rt_obj.h reads it, in rt's precision. */
typedef rt_obj_mesh mesh;

static int obj_load(const char *path, mesh *m)
{
    char err[1200];
    if (rt_obj_load(path, m, err, sizeof err)) return 1;
    fprintf(stderr, "%s\n", err);
    return 0;
}

/* ---- the scene ---- */

/* Area-weighted vertex normals, for smooth shading. A vertex of degenerate faces only keeps
   a zero normal, which rt replaces by the face normal. */
static rt_real *vertex_normals(const mesh *m)
{
    rt_real *n = (rt_real *)calloc(3 * m->vertex_count, sizeof(rt_real));
    size_t t, i;
    int k;
    if (!n) return NULL;
    for (t = 0; t < m->triangle_count; t++) {
        const uint32_t *v = m->indices + 3 * t;
        const rt_real *a = m->positions + 3 * (size_t)v[0];
        const rt_real *b = m->positions + 3 * (size_t)v[1];
        const rt_real *c = m->positions + 3 * (size_t)v[2];
        rt_real e1[3], e2[3], f[3];
        for (k = 0; k < 3; k++) {
            e1[k] = b[k] - a[k];
            e2[k] = c[k] - a[k];
        }
        /* the cross product's length is twice the area: big faces weigh more */
        f[0] = e1[1] * e2[2] - e1[2] * e2[1];
        f[1] = e1[2] * e2[0] - e1[0] * e2[2];
        f[2] = e1[0] * e2[1] - e1[1] * e2[0];
        for (i = 0; i < 3; i++)
            for (k = 0; k < 3; k++) n[3 * (size_t)v[i] + k] += f[k];
    }
    return n; /* rt normalises them */
}

/* Moves the mesh so that it stands on y = 0, centred on the y axis. */
static void stand_on_floor(mesh *m)
{
    rt_real lo[3], hi[3];
    size_t i;
    int k;
    for (k = 0; k < 3; k++) lo[k] = hi[k] = m->positions[k];
    for (i = 1; i < m->vertex_count; i++)
        for (k = 0; k < 3; k++) {
            rt_real v = m->positions[3 * i + k];
            if (v < lo[k]) lo[k] = v;
            if (v > hi[k]) hi[k] = v;
        }
    for (i = 0; i < m->vertex_count; i++) {
        m->positions[3 * i] -= (lo[0] + hi[0]) / 2;
        m->positions[3 * i + 1] -= lo[1];
        m->positions[3 * i + 2] -= (lo[2] + hi[2]) / 2;
    }
}

static void move_x(mesh *m, rt_real dx)
{
    size_t i;
    for (i = 0; i < m->vertex_count; i++) m->positions[3 * i] += dx;
}

static rt_result build_scene(rt_scene *s, mesh *bunny, const rt_real *normals)
{
    rt_settings g = rt_settings_default();
    rt_material floor = rt_material_default(), clay = rt_material_default(),
                glass = rt_material_default();
    rt_light key = rt_light_default(), fill = rt_light_default();
    rt_mesh_desc md;
    int floor_id, clay_id, glass_id;
    rt_result r;

    g.background = rt_rgb(0.55f, 0.65f, 0.8f);
    g.max_trace_level = 16; /* rays bounce around inside the glass ears */
    if ((r = rt_scene_set_settings(s, &g)) != RT_OK) return r;

    floor.pigment.type = RT_PIGMENT_CHECKER;
    floor.pigment.color[0] = rt_rgbft_rgb(0.8f, 0.8f, 0.78f);
    floor.pigment.color[1] = rt_rgbft_rgb(0.2f, 0.25f, 0.35f);
    floor.pigment.scale = rt_vec(2, 2, 2);
    floor.finish.diffuse = 0.75f;

    clay.pigment.color[0] = rt_rgbft_rgb(0.8f, 0.6f, 0.45f);
    clay.finish.diffuse = 0.75f;
    clay.finish.phong = 0.25f;
    clay.finish.phong_size = 30;

    glass.pigment.color[0] = rt_rgbft_rgb(0.9f, 1, 0.95f);
    glass.pigment.color[0].t = 0.95f;
    glass.finish.ambient = rt_rgb(0, 0, 0);
    glass.finish.diffuse = 0;
    glass.finish.phong = 0.9f;
    glass.finish.phong_size = 150;
    glass.finish.reflection_max = rt_rgb(1, 1, 1);
    glass.finish.reflection_fresnel = 1;
    glass.finish.conserve_energy = 1;
    glass.interior.ior = 1.5f;

    if ((r = rt_scene_add_material(s, &floor, &floor_id)) != RT_OK ||
        (r = rt_scene_add_material(s, &clay, &clay_id)) != RT_OK ||
        (r = rt_scene_add_material(s, &glass, &glass_id)) != RT_OK)
        return r;
    if ((r = rt_scene_add_plane(s, rt_vec(0, 1, 0), 0, floor_id, 0, NULL)) != RT_OK) return r;

    /* rt copies the vertices, so one buffer serves both copies: place, add, move, add. */
    memset(&md, 0, sizeof md);
    md.positions = bunny->positions;
    md.normals = normals;
    md.vertex_count = bunny->vertex_count;
    md.indices = bunny->indices;
    md.triangle_count = bunny->triangle_count;
    stand_on_floor(bunny);
    move_x(bunny, -5.5);
    md.material = clay_id;
    if ((r = rt_scene_add_mesh(s, &md, NULL)) != RT_OK) return r;
    move_x(bunny, 11);
    md.material = glass_id;
    if ((r = rt_scene_add_mesh(s, &md, NULL)) != RT_OK) return r;

    key.position = rt_vec(-20, 40, -25);
    key.color = rt_rgb(0.9f, 0.9f, 0.9f);
    fill.position = rt_vec(25, 15, -20);
    fill.color = rt_rgb(0.3f, 0.3f, 0.3f);
    if ((r = rt_scene_add_light(s, &key, NULL)) != RT_OK || (r = rt_scene_add_light(s, &fill, NULL)) != RT_OK)
        return r;
    return rt_scene_commit(s);
}

int main(int argc, char **argv)
{
    const char *dir = example_output_dir(argc, argv);
    const char *model = argc > 2 ? argv[2] : "examples/data/bunny.obj";
    rt_scene *scene = NULL;
    rt_scene_info info;
    rt_real *normals;
    rt_camera_desc cd;
    rt_camera camera;
    rt_render_desc rd;
    rt_result r;
    mesh bunny;
    double t0 = example_seconds(), t1;
    int failed;

    if (!obj_load(model, &bunny)) return 1;
    if (!(normals = vertex_normals(&bunny))) {
        fprintf(stderr, "bunny: out of memory\n");
        rt_obj_free(&bunny);
        return 1;
    }
    t1 = example_seconds();
    if ((r = rt_scene_create(&scene, NULL)) == RT_OK) r = build_scene(scene, &bunny, normals);
    if (r == RT_OK) r = rt_scene_get_info(scene, &info);
    if (r != RT_OK) {
        fprintf(stderr, "bunny: building the scene: %s\n", rt_result_string(r));
        rt_scene_destroy(scene);
        rt_obj_free(&bunny);
        free(normals);
        return 1;
    }
    printf("bunny: %s: %lu vertices, %lu triangles read in %.3f s; scene of %lu triangles "
           "(%lu rejected), BVH of %lu nodes, depth %d, built in %.3f s\n",
           model, (unsigned long)bunny.vertex_count, (unsigned long)bunny.triangle_count,
           t1 - t0, (unsigned long)info.triangles, (unsigned long)info.rejected,
           (unsigned long)info.bvh_nodes, info.bvh_depth, example_seconds() - t1);
    rt_obj_free(&bunny);
    free(normals);

    memset(&cd, 0, sizeof cd);
    cd.location = rt_vec(0, 9, -27);
    cd.look_at = rt_vec(0, 3.6, 0);
    cd.has_look_at = 1;
    cd.right = rt_vec((double)WIDTH / HEIGHT, 0, 0);
    cd.up = rt_vec(0, 1, 0);
    cd.angle = 52;
    if ((r = rt_camera_init(&camera, &cd)) != RT_OK) {
        fprintf(stderr, "bunny: camera: %s\n", rt_result_string(r));
        rt_scene_destroy(scene);
        return 1;
    }
    memset(&rd, 0, sizeof rd);
    rd.width = WIDTH;
    rd.height = HEIGHT;
    rd.camera = &camera;
    failed = example_render_and_save(scene, rd, dir, "bunny");
    rt_scene_destroy(scene);
    return failed;
}
