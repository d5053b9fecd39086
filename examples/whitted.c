/* whitted.c - the scene of Turner Whitted's "An Improved Illumination Model for Shaded
   Display" (1980): a glass ball and a mirror ball over a red and yellow checkerboard, under a
   blue sky. Everything the paper introduced is in it: reflection and refraction rays traced
   recursively, and shadow rays towards every light (which pass through the glass, dimmed).

   POV-Ray would read it as

       global_settings { assumed_gamma 1 max_trace_level 10 }
       camera { location <0, 2.2, -7> look_at <0, 1.1, 0> right x*4/3 angle 50 }
       background { rgb <0.35, 0.55, 0.9> }
       light_source { <4, 10, 3> rgb 0.9 }
       light_source { <-7, 5, -8> rgb 0.35 }
       plane { y, 0 pigment { checker rgb <0.9, 0.1, 0.05> rgb <0.95, 0.8, 0.1> }
               finish { ambient 0.15 diffuse 0.7 } }
       sphere { <-1.1, 1.2, 1.4>, 1.2 pigment { rgb 0.1 }
                finish { ambient 0 diffuse 0.1 reflection 0.85 phong 0.8 phong_size 80 } }
       sphere { <0.9, 1.3, -1.2>, 1 pigment { rgbt <1, 1, 1, 0.95> }
                finish { ambient 0 diffuse 0 phong 0.9 phong_size 120
                         reflection { 0, 1 fresnel } conserve_energy }
                interior { ior 1.5 } } */
#define RT_IMPLEMENTATION
#include "rt.h"
#define RT_IMAGE_IMPLEMENTATION
#include "rt_image.h"
#include "example.h"

#include <stdio.h>
#include <string.h>

enum { WIDTH = 640, HEIGHT = 480 };

static rt_result build_scene(rt_scene *s)
{
    rt_settings g = rt_settings_default();
    rt_material floor = rt_material_default(), mirror = rt_material_default(),
                glass = rt_material_default();
    rt_light key = rt_light_default(), fill = rt_light_default();
    int floor_id, mirror_id, glass_id;
    rt_result r;

    g.background = rt_rgb(0.35f, 0.55f, 0.9f);
    g.max_trace_level = 10; /* light inside the glass ball bounces a few times */
    if ((r = rt_scene_set_settings(s, &g)) != RT_OK) return r;

    /* The checkerboard: POV-Ray's checker pattern, one-unit squares. */
    floor.pigment.type = RT_PIGMENT_CHECKER;
    floor.pigment.color[0] = rt_rgbft_rgb(0.9f, 0.1f, 0.05f);
    floor.pigment.color[1] = rt_rgbft_rgb(0.95f, 0.8f, 0.1f);
    floor.finish.ambient = rt_rgb(0.15f, 0.15f, 0.15f);
    floor.finish.diffuse = 0.7f;

    /* A dark ball that is mostly mirror, with a tight highlight. */
    mirror.pigment.color[0] = rt_rgbft_rgb(0.1f, 0.1f, 0.1f);
    mirror.finish.ambient = rt_rgb(0, 0, 0);
    mirror.finish.diffuse = 0.1f;
    mirror.finish.reflection_min = mirror.finish.reflection_max = rt_rgb(0.85f, 0.85f, 0.85f);
    mirror.finish.phong = 0.8f;
    mirror.finish.phong_size = 80;

    /* Glass: transmits 95 %, reflects by Fresnel's law (which needs the ior), and
       conserve_energy takes the reflected part out of the transmitted one. */
    glass.pigment.color[0] = rt_rgbft_rgb(1, 1, 1);
    glass.pigment.color[0].t = 0.95f;
    glass.finish.ambient = rt_rgb(0, 0, 0);
    glass.finish.diffuse = 0;
    glass.finish.phong = 0.9f;
    glass.finish.phong_size = 120;
    glass.finish.reflection_min = rt_rgb(0, 0, 0);
    glass.finish.reflection_max = rt_rgb(1, 1, 1);
    glass.finish.reflection_fresnel = 1;
    glass.finish.conserve_energy = 1;
    glass.interior.ior = 1.5f;

    if ((r = rt_scene_add_material(s, &floor, &floor_id)) != RT_OK ||
        (r = rt_scene_add_material(s, &mirror, &mirror_id)) != RT_OK ||
        (r = rt_scene_add_material(s, &glass, &glass_id)) != RT_OK)
        return r;
    if ((r = rt_scene_add_plane(s, rt_vec(0, 1, 0), 0, floor_id, 0, NULL)) != RT_OK ||
        (r = rt_scene_add_sphere(s, rt_vec(-1.1, 1.2, 1.4), 1.2, mirror_id, 0, NULL)) != RT_OK ||
        (r = rt_scene_add_sphere(s, rt_vec(0.9, 1.3, -1.2), 1, glass_id, 0, NULL)) != RT_OK)
        return r;

    key.position = rt_vec(4, 10, 3);
    key.color = rt_rgb(0.9f, 0.9f, 0.9f);
    fill.position = rt_vec(-7, 5, -8);
    fill.color = rt_rgb(0.35f, 0.35f, 0.35f);
    if ((r = rt_scene_add_light(s, &key, NULL)) != RT_OK || (r = rt_scene_add_light(s, &fill, NULL)) != RT_OK)
        return r;
    return rt_scene_commit(s);
}

int main(int argc, char **argv)
{
    const char *dir = example_output_dir(argc, argv);
    rt_scene *scene = NULL;
    rt_camera_desc cd;
    rt_camera camera;
    rt_render_desc rd;
    rt_result r;
    int failed;

    if ((r = rt_scene_create(&scene, NULL)) != RT_OK || (r = build_scene(scene)) != RT_OK) {
        fprintf(stderr, "whitted: building the scene: %s\n", rt_result_string(r));
        rt_scene_destroy(scene);
        return 1;
    }

    /* POV-Ray does not adapt the camera to the image: right = 4/3 makes square pixels. */
    memset(&cd, 0, sizeof cd);
    cd.location = rt_vec(0, 2.2, -7);
    cd.look_at = rt_vec(0, 1.1, 0);
    cd.has_look_at = 1;
    cd.right = rt_vec((double)WIDTH / HEIGHT, 0, 0);
    cd.up = rt_vec(0, 1, 0);
    cd.angle = 50;
    if ((r = rt_camera_init(&camera, &cd)) != RT_OK) {
        fprintf(stderr, "whitted: camera: %s\n", rt_result_string(r));
        rt_scene_destroy(scene);
        return 1;
    }

    memset(&rd, 0, sizeof rd);
    rd.width = WIDTH;
    rd.height = HEIGHT;
    rd.camera = &camera;
    failed = example_render_and_save(scene, rd, dir, "whitted");
    rt_scene_destroy(scene);
    return failed;
}
