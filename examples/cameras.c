/* cameras.c - one scene through every camera POV-Ray has, as a contact sheet.

   The world of scenes/camera_world.inc (a ring of twelve coloured spheres around the
   viewpoint, a checkered floor, a mirror ball overhead, a red ball and a glass ball nearby,
   two lights) is rendered through the eleven camera types with the settings of
   scenes/camera_<type>.pov, one 200 x 150 tile each, into cameras.png and cameras.exr:

       perspective       orthographic      fisheye           ultra_wide_angle
       omnimax           panoramic         spherical         cylinder 1
       cylinder 2        cylinder 3        cylinder 4        (empty)

   Pixels where a camera has no ray (outside the fisheye's circle) are black, as in POV-Ray.
   build/rt renders the scene files themselves, and tests/test_rt_cli.c compares each camera
   with POV-Ray. */
#define RT_IMPLEMENTATION
#include "rt.h"
#define RT_IMAGE_IMPLEMENTATION
#include "rt_image.h"
#include "example.h"

#include <stdio.h>
#include <stdlib.h>
#include <string.h>

enum { TILE_W = 200, TILE_H = 150, COLS = 4, ROWS = 3 };

static rt_result build_scene(rt_scene *s)
{
    /* the ring: 12 spheres at radius 4, colours going round the hue circle */
    static const double ring[12][5] = {
        {0.0000, 4.0000, 0.500, 0.950, 0.500},  {2.0000, 3.4641, 0.725, 0.890, 0.846},
        {3.4641, 2.0000, 0.890, 0.725, 0.846},  {4.0000, 0.0000, 0.950, 0.500, 0.500},
        {3.4641, -2.0000, 0.890, 0.275, 0.154}, {2.0000, -3.4641, 0.725, 0.110, 0.154},
        {0.0000, -4.0000, 0.500, 0.050, 0.500}, {-2.0000, -3.4641, 0.275, 0.110, 0.846},
        {-3.4641, -2.0000, 0.110, 0.275, 0.846}, {-4.0000, 0.0000, 0.050, 0.500, 0.500},
        {-3.4641, 2.0000, 0.110, 0.725, 0.154}, {-2.0000, 3.4641, 0.275, 0.890, 0.154}};
    rt_settings g = rt_settings_default();
    rt_material floor = rt_material_default(), m;
    rt_light key = rt_light_default(), fill = rt_light_default();
    rt_result r;
    int id, i;

    g.background = rt_rgb(0.4f, 0.55f, 0.8f);
    if ((r = rt_scene_set_settings(s, &g)) != RT_OK) return r;

    floor.pigment.type = RT_PIGMENT_CHECKER;
    floor.pigment.color[0] = rt_rgbft_rgb(0.9f, 0.9f, 0.85f);
    floor.pigment.color[1] = rt_rgbft_rgb(0.25f, 0.3f, 0.35f);
    floor.finish.ambient = rt_rgb(0.12f, 0.12f, 0.12f);
    floor.finish.diffuse = 0.75f;
    if ((r = rt_scene_add_material(s, &floor, &id)) != RT_OK ||
        (r = rt_scene_add_plane(s, rt_vec(0, 1, 0), -1, id, 0, NULL)) != RT_OK)
        return r;

    for (i = 0; i < 12; i++) {
        m = rt_material_default();
        m.pigment.color[0] = rt_rgbft_rgb((float)ring[i][2], (float)ring[i][3], (float)ring[i][4]);
        m.finish.ambient = rt_rgb(0.1f, 0.1f, 0.1f);
        m.finish.diffuse = 0.7f;
        m.finish.phong = 0.7f;
        m.finish.phong_size = 40;
        if ((r = rt_scene_add_material(s, &m, &id)) != RT_OK ||
            (r = rt_scene_add_sphere(s, rt_vec(ring[i][0], 0, ring[i][1]), 0.8, id, 0, NULL)) != RT_OK)
            return r;
    }

    /* overhead, a grey mirror ball */
    m = rt_material_default();
    m.pigment.color[0] = rt_rgbft_rgb(0.9f, 0.9f, 0.9f);
    m.finish.ambient = rt_rgb(0, 0, 0);
    m.finish.diffuse = 0.2f;
    m.finish.reflection_min = m.finish.reflection_max = rt_rgb(0.7f, 0.7f, 0.7f);
    if ((r = rt_scene_add_material(s, &m, &id)) != RT_OK ||
        (r = rt_scene_add_sphere(s, rt_vec(0, 4.5, 3), 1.2, id, 0, NULL)) != RT_OK)
        return r;

    /* on the floor, a red ball and a glass one (90 % transmit, ior 1.5) */
    m = rt_material_default();
    m.pigment.color[0] = rt_rgbft_rgb(1, 0.3f, 0.2f);
    m.finish.diffuse = 0.8f;
    if ((r = rt_scene_add_material(s, &m, &id)) != RT_OK ||
        (r = rt_scene_add_sphere(s, rt_vec(1.2, -0.59, 1.8), 0.4, id, 0, NULL)) != RT_OK)
        return r;
    m = rt_material_default();
    m.pigment.color[0] = rt_rgbft_rgb(1, 1, 1);
    m.pigment.color[0].t = 0.9f;
    m.finish.ambient = rt_rgb(0, 0, 0);
    m.finish.diffuse = 0;
    m.finish.reflection_min = m.finish.reflection_max = rt_rgb(0.1f, 0.1f, 0.1f);
    m.interior.ior = 1.5f;
    if ((r = rt_scene_add_material(s, &m, &id)) != RT_OK ||
        (r = rt_scene_add_sphere(s, rt_vec(-1.5, -0.49, -1.5), 0.5, id, 0, NULL)) != RT_OK)
        return r;

    key.position = rt_vec(3, 9, -4);
    fill.position = rt_vec(-6, 4, 5);
    fill.color = rt_rgb(0.3f, 0.3f, 0.3f);
    fill.shadowless = 1;
    if ((r = rt_scene_add_light(s, &key, NULL)) != RT_OK || (r = rt_scene_add_light(s, &fill, NULL)) != RT_OK)
        return r;
    return rt_scene_commit(s);
}

/* The camera of scenes/camera_<type>.pov for a TILE_W x TILE_H image. */
static rt_camera_desc camera_of(rt_camera_type type)
{
    const double aspect = (double)TILE_W / TILE_H;
    rt_camera_desc cd;
    memset(&cd, 0, sizeof cd);
    cd.type = type;
    cd.location = rt_vec(0, 0.5, 0);
    cd.look_at = rt_vec(0, 0.3, 1);
    cd.has_look_at = 1;
    cd.right = rt_vec(aspect, 0, 0);
    cd.up = rt_vec(0, 1, 0);
    switch (type) {
    case RT_CAMERA_PERSPECTIVE:
        cd.location = rt_vec(0, 0.6, -1); cd.look_at = rt_vec(0, 0.2, 3); cd.angle = 75; break;
    case RT_CAMERA_ORTHOGRAPHIC:   /* no angle: right and up are the view's size */
        cd.location = rt_vec(0, 6, -9); cd.look_at = rt_vec(0, 0, 0);
        cd.right = rt_vec(11 * aspect, 0, 0); cd.up = rt_vec(0, 11, 0); break;
    case RT_CAMERA_FISHEYE: cd.look_at = rt_vec(0, 0.4, 1); cd.angle = 180; break;
    case RT_CAMERA_ULTRA_WIDE_ANGLE: cd.angle = 160; break;
    case RT_CAMERA_OMNIMAX: cd.look_at = rt_vec(0, 0.5, 1); cd.angle = 180; break;
    case RT_CAMERA_PANORAMIC: cd.angle = 200; break;
    case RT_CAMERA_SPHERICAL:
        cd.look_at = rt_vec(0, 0.5, 1); cd.angle = 360; cd.angle_v = 180; break;
    case RT_CAMERA_CYLINDER_1: cd.angle = 170; break;
    case RT_CAMERA_CYLINDER_2: cd.angle = 140; break;
    case RT_CAMERA_CYLINDER_3: cd.up = rt_vec(0, 3, 0); cd.angle = 170; break;
    case RT_CAMERA_CYLINDER_4: cd.right = rt_vec(4 * aspect, 0, 0); cd.angle = 140; break;
    }
    return cd;
}

int main(int argc, char **argv)
{
    static const char *const names[] = {"perspective", "orthographic", "fisheye", "ultra_wide_angle",
                                        "omnimax", "panoramic", "spherical", "cylinder 1",
                                        "cylinder 2", "cylinder 3", "cylinder 4"};
    const int ncams = (int)(sizeof names / sizeof names[0]);
    const int sheet_w = COLS * TILE_W, sheet_h = ROWS * TILE_H;
    const char *dir = example_output_dir(argc, argv);
    rt_scene *scene = NULL;
    float *sheet, *tile;
    rt_stats all, stats;
    rt_result r;
    double t0;
    int k, y, i, failed;

    sheet = (float *)calloc((size_t)sheet_w * sheet_h * 3, sizeof(float));
    tile = (float *)malloc((size_t)TILE_W * TILE_H * 3 * sizeof(float));
    if (!sheet || !tile) {
        fprintf(stderr, "cameras: out of memory\n");
        free(sheet); free(tile);
        return 1;
    }
    if ((r = rt_scene_create(&scene, NULL)) != RT_OK || (r = build_scene(scene)) != RT_OK) {
        fprintf(stderr, "cameras: building the scene: %s\n", rt_result_string(r));
        rt_scene_destroy(scene);
        free(sheet); free(tile);
        return 1;
    }

    memset(&all, 0, sizeof all);
    t0 = example_seconds();
    for (k = 0; k < ncams; k++) {
        rt_camera_desc cd = camera_of((rt_camera_type)k);
        rt_camera cam;
        rt_render_desc rd;
        int x0 = (k % COLS) * TILE_W, y0 = (k / COLS) * TILE_H;
        if ((r = rt_camera_init(&cam, &cd)) != RT_OK) {
            fprintf(stderr, "cameras: %s camera: %s\n", names[k], rt_result_string(r));
            break;
        }
        memset(&rd, 0, sizeof rd);
        rd.width = TILE_W;
        rd.height = TILE_H;
        rd.camera = &cam;
        rd.framebuffer = tile;
        if ((r = example_render(scene, &rd, &stats)) != RT_OK) {
            fprintf(stderr, "cameras: %s camera: rt_render: %s\n", names[k], rt_result_string(r));
            break;
        }
        for (i = 0; i < RT_RAY_TYPES; i++) all.rays[i] += stats.rays[i];
        all.nodes_visited += stats.nodes_visited;
        all.prims_tested += stats.prims_tested;
        for (y = 0; y < TILE_H; y++)
            memcpy(sheet + 3 * ((size_t)(y0 + y) * sheet_w + x0), tile + 3 * (size_t)y * TILE_W,
                   3 * TILE_W * sizeof(float));
    }
    failed = k < ncams;
    if (!failed) {
        example_report("cameras", sheet_w, sheet_h, &all, example_seconds() - t0);
        printf("cameras: %d tiles of %dx%d, left to right, top to bottom:", ncams, TILE_W, TILE_H);
        for (k = 0; k < ncams; k++) printf("%s %s", k ? "," : "", names[k]);
        printf("\n");
        failed = example_save(dir, "cameras", sheet, sheet_w, sheet_h);
    }
    rt_scene_destroy(scene);
    free(sheet);
    free(tile);
    return failed;
}
