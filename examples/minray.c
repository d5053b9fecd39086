/* minray.c - Paul Heckbert's business-card ray tracer (minray, 1987) rebuilt through rt.h.

   The card traces five spheres, two of them big glowing lights behind the camera, and prints
   a 32x32 image. Its scene, in the card's right-handed coordinates (x right, y forward, z up):

       centre         colour         radius   kd   ks   kt   kl    ir
       (0, 6, 0.5)    (1, 1, 1)       0.9    0.05 0.2  0.85 0     1.7   glass
       (-1, 8, -0.5)  (1, 0.5, 0.2)   1      0.7  0.3  0    0.05  1.2   orange, glows a little
       (1, 8, -0.5)   (0.1, 0.8, 0.8) 1      0.3  0.7  0    0     1.2   cyan mirror
       (3, -6, 15)    (1, 0.8, 1)     7      0    0    0    0.6   1.5   light
       (-3, -3, 12)   (0.8, 1, 1)     5      0    0    0    0.5   1.5   light

   The camera sits at the origin looking along +y with a 25 degree angle of view; the ray of
   card pixel (i, j) goes through (i - 16, 16 / tan(12.5 deg), 16 - j). Missed rays and the
   ambient light are 0.02 grey, and the ray tree is 3 deep. A surface's colour is

       kd c (ambient + sum over spheres l with kl > 0 and N.L > 0 whose sphere is the first
       thing hit towards its centre: kl (N.L) colour_l) + ks reflected + kt refracted + kl c

   where the refracted ray bends with the ratio of indices ir on the way in and 1/ir on the
   way out, and is black under total internal reflection.

   In POV-Ray's terms (rt.h):
   * Coordinates: card (x, y, z) is rt (x, z, y); swapping two axes turns the card's
     right-handed frame into POV-Ray's left-handed one with the same right, up and forward.
   * Camera: right = 32 x and up = 32 y, so that the image spans 32 card units at any size,
     and direction = (-16/n, 16/n, 16 / tan 12.5 deg) for an n x n image. Its length is what
     POV-Ray's `angle 25` gives (the full angle across right); the tilt of half a pixel is
     there because the card aims each ray at a pixel's corner where POV-Ray aims at its
     centre. So the 512x512 image is what the card prints when built for 512 pixels.
   * Every sphere with kl > 0 becomes a point light at its centre of colour kl * c, and is
     flagged RT_OBJECT_NO_SHADOW so that it does not hide its own light.
   * kd -> diffuse and ambient (ambient_light is the card's 0.02), ks -> a constant reflection,
     kl -> emission, kt -> transmit. POV-Ray scales ambient, diffuse and emission by the
     opacity 1 - kt, so those three are divided by it here.
   * ior = 1 / ir, because POV-Ray's rays bend by 1 / ior when they enter. (The card's glass
     ball, ir 1.7, is therefore optically thinner than the air around it.)
   * max_trace_level 3, and adc_bailout 0 since the card never cuts a weak ray short.

   What still differs from the card:
   * Shadows. On the card a light reaches a point only if the light's own sphere is the
     first thing hit towards its centre, so the glass ball casts a full shadow; POV-Ray lets
     light through it, dimmed to 0.85^2. The ball stands between the lights and much of the
     orange and cyan spheres, which therefore come out brighter here. And as the glowing
     spheres are RT_OBJECT_NO_SHADOW, the orange one casts no shadow here, nor do the two
     big ones (which overlap) hide each other's light. An any_hit program that applies the card's
     rule removes all of this.
   * Total internal reflection, in the outer ring of the glass ball (which refracts like a
     bubble): POV-Ray traces the mirror ray and adds it at full strength; the card adds
     black.
   * The card prints its values times 255, linear and unclamped; the PNG here is
     sRGB-encoded and clamped like POV-Ray's, and the EXR keeps the linear values.

   POV-Ray 3.7 renders the same images (+W32 +H32, or +W512 +H512 with Declare=N=512) from

       #version 3.7;
       #ifndef (N) #declare N = 32; #end
       global_settings { assumed_gamma 1 ambient_light 0.02 max_trace_level 3 adc_bailout 0 }
       camera { location 0 direction <-16/N, 16/N, 16/tan(radians(12.5))>
                right 32*x up 32*y }
       background { rgb 0.02 }
       #macro Ball(C, Colour, R, Kd, Ks, Kt, Kl, Ir)
         #local A = 1 - Kt;
         sphere { <C.x, C.z, C.y>, R  pigment { rgbt <Colour.x, Colour.y, Colour.z, Kt> }
                  finish { ambient Kd/A diffuse Kd/A emission Kl/A reflection Ks }
                  #if (Kt > 0) interior { ior 1/Ir } #end
                  #if (Kl > 0) no_shadow #end }
         #if (Kl > 0) light_source { <C.x, C.z, C.y> rgb Kl*Colour } #end
       #end
       Ball(<0, 6, .5>,   <1, 1, 1>,   .9, .05, .2, .85, 0,  1.7)
       Ball(<-1, 8, -.5>, <1, .5, .2>,  1, .7,  .3, 0,   .05, 1.2)
       Ball(<1, 8, -.5>,  <.1, .8, .8>, 1, .3,  .7, 0,   0,  1.2)
       Ball(<3, -6, 15>,  <1, .8, 1>,   7, 0,   0,  0,   .6, 1.5)
       Ball(<-3, -3, 12>, <.8, 1, 1>,   5, 0,   0,  0,   .5, 1.5) */
#define RT_IMPLEMENTATION
#include "rt.h"
#define RT_IMAGE_IMPLEMENTATION
#include "rt_image.h"
#include "example.h"

#include <math.h>
#include <stdio.h>
#include <string.h>

typedef struct card_sphere {
    double x, y, z;     /* the card's coordinates */
    float r, g, b;
    double radius;
    float kd, ks, kt, kl, ir;
} card_sphere;

static const card_sphere card[5] = {
    {0, 6, 0.5, 1, 1, 1, 0.9, 0.05f, 0.2f, 0.85f, 0, 1.7f},
    {-1, 8, -0.5, 1, 0.5f, 0.2f, 1, 0.7f, 0.3f, 0, 0.05f, 1.2f},
    {1, 8, -0.5, 0.1f, 0.8f, 0.8f, 1, 0.3f, 0.7f, 0, 0, 1.2f},
    {3, -6, 15, 1, 0.8f, 1, 7, 0, 0, 0, 0.6f, 1.5f},
    {-3, -3, 12, 0.8f, 1, 1, 5, 0, 0, 0, 0.5f, 1.5f},
};

static rt_result build_scene(rt_scene *s)
{
    rt_settings g = rt_settings_default();
    rt_result r;
    int i;
    g.ambient_light = rt_rgb(0.02f, 0.02f, 0.02f);
    g.background = rt_rgb(0.02f, 0.02f, 0.02f);
    g.max_trace_level = 3;
    g.adc_bailout = 0;
    if ((r = rt_scene_set_settings(s, &g)) != RT_OK) return r;

    for (i = 0; i < 5; i++) {
        const card_sphere *c = &card[i];
        rt_vec3 centre = rt_vec(c->x, c->z, c->y);
        rt_material m = rt_material_default();
        float opacity = 1 - c->kt;
        int id;
        m.pigment.color[0] = rt_rgbft_rgb(c->r, c->g, c->b);
        m.pigment.color[0].t = c->kt;
        /* POV-Ray scales ambient, diffuse and emission by the opacity; the card does not */
        m.finish.ambient = rt_rgb(c->kd / opacity, c->kd / opacity, c->kd / opacity);
        m.finish.diffuse = c->kd / opacity;
        m.finish.emission = rt_rgb(c->kl / opacity, c->kl / opacity, c->kl / opacity);
        m.finish.reflection_min = m.finish.reflection_max = rt_rgb(c->ks, c->ks, c->ks);
        if (c->kt > 0) m.interior.ior = 1 / c->ir;
        if ((r = rt_scene_add_material(s, &m, &id)) != RT_OK) return r;
        if ((r = rt_scene_add_sphere(s, centre, c->radius, id,
                                     c->kl > 0 ? RT_OBJECT_NO_SHADOW : 0, NULL)) != RT_OK)
            return r;
        if (c->kl > 0) {
            rt_light light = rt_light_default();
            light.position = centre;
            light.color = rt_rgb(c->kl * c->r, c->kl * c->g, c->kl * c->b);
            if ((r = rt_scene_add_light(s, &light, NULL)) != RT_OK) return r;
        }
    }
    return rt_scene_commit(s);
}

/* Renders the n x n image: the camera depends on n only through the card's half-pixel tilt. */
static int render(const rt_scene *scene, int n, const char *dir, const char *name)
{
    const double pi = 3.14159265358979323846;
    rt_camera_desc cd;
    rt_camera camera;
    rt_render_desc rd;
    rt_result r;
    memset(&cd, 0, sizeof cd);
    cd.location = rt_vec(0, 0, 0);
    cd.direction = rt_vec(-16.0 / n, 16.0 / n, 16 / tan(12.5 * pi / 180));
    cd.right = rt_vec(32, 0, 0);
    cd.up = rt_vec(0, 32, 0);
    if ((r = rt_camera_init(&camera, &cd)) != RT_OK) {
        fprintf(stderr, "%s: camera: %s\n", name, rt_result_string(r));
        return 1;
    }
    memset(&rd, 0, sizeof rd);
    rd.width = rd.height = n;
    rd.camera = &camera;
    return example_render_and_save(scene, rd, dir, name);
}

int main(int argc, char **argv)
{
    const char *dir = example_output_dir(argc, argv);
    rt_scene *scene = NULL;
    rt_result r;
    int failed;

    if ((r = rt_scene_create(&scene, NULL)) != RT_OK || (r = build_scene(scene)) != RT_OK) {
        fprintf(stderr, "minray: building the scene: %s\n", rt_result_string(r));
        rt_scene_destroy(scene);
        return 1;
    }
    failed = render(scene, 32, dir, "minray_card");
    failed = failed || render(scene, 512, dir, "minray");
    rt_scene_destroy(scene);
    return failed;
}
