/* minray.c - Paul Heckbert's business-card ray tracer (minray, 1987) rebuilt through rt.h,
   twice: exactly as the card computes it, and in POV-Ray's model.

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

   where N faces the ray, the refracted ray bends with the ratio of indices 1/ir on the way in
   and ir on the way out (the card's N starts out pointing into the sphere and is turned
   round for a ray from outside, which also inverts ir: the glass ball is ordinary glass of
   index 1.7), and is black under total internal reflection, which therefore happens only
   on the way out.

   The card's rules (minray_card.png, .exr and minray_card.txt, the card's own printout
   format): rt's closest-hit and any-hit programs in minray_card.h compute exactly this, and
   the example checks the result against what the card prints (examples/data/
   minray_card_32.txt). The card's values are linear and unclamped; the PNG is sRGB-encoded
   and clamped, the EXR and the text keep them as they are.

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
   * ior = 1 / ir. This rendition takes the card's ir for the ratio on the way in, which it
     is not (see above), so its glass ball, ior 1/1.7, is optically thinner than the air
     around it: a bubble. scenes/minray.pov does the same.
   * max_trace_level 3, and adc_bailout 0 since the card never cuts a weak ray short.

   Why POV-Ray's rendition (minray_pov32 at the card's size, minray at 512x512) differs
   from the card's image:
   * Shadows. On the card a light reaches a point only if the light's own sphere is the
     first thing hit towards its centre, so the glass ball casts a full shadow; POV-Ray lets
     light through it, dimmed to 0.85^2. The ball stands between the lights and much of the
     orange and cyan spheres, which therefore come out brighter here. And as the glowing
     spheres are RT_OBJECT_NO_SHADOW, the orange one casts no shadow here, nor do the two big ones
     (which overlap) hide each other's light. The card's any-hit program applies its rule.
   * Refraction. The ball here is a bubble (ior 1/1.7) where the card's is glass of index
     1.7, so what is seen through it differs, and the bubble reflects totally in its outer
     ring, where POV-Ray traces the mirror ray and adds it at full strength; the card adds
     black under total internal reflection (inside its ball only).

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
#include "minray_card.h"

#include <stdio.h>
#include <stdlib.h>

#define CARD_DATA "examples/data/minray_card_32.txt"

/* Writes what the card prints for fb (32 x 32): the file is written whole or not at all. */
static int write_card_text(const char *dir, const float *fb)
{
    char path[4096], tmp[4100];
    FILE *f;
    int i, ok;
    if (snprintf(path, sizeof path, "%s/minray_card.txt", dir) >= (int)sizeof path) {
        fprintf(stderr, "%s: output directory name too long\n", dir);
        return 1;
    }
    snprintf(tmp, sizeof tmp, "%s.tmp", path);
    if (!(f = fopen(tmp, "w"))) {
        fprintf(stderr, "%s: cannot create it\n", tmp);
        return 1;
    }
    ok = fprintf(f, "%d %d\n", MINRAY_CARD_N, MINRAY_CARD_N) > 0;
    for (i = 0; ok && i < MINRAY_CARD_N * MINRAY_CARD_N; i++)
        ok = fprintf(f, "%.0f %.0f %.0f\n", 255.0 * fb[3 * i], 255.0 * fb[3 * i + 1], 255.0 * fb[3 * i + 2]) > 0;
    ok = (fclose(f) == 0) && ok;
    if (!ok || rename(tmp, path) != 0) {
        fprintf(stderr, "%s: cannot write it\n", path);
        remove(tmp);
        return 1;
    }
    return 0;
}

/* Renders scene n x n with the given programs into a new framebuffer (freed by the caller),
   prints the counters and saves name.png and name.exr. NULL on failure. */
static float *render(const rt_scene *scene, int n, rt_programs programs, const char *dir, const char *name)
{
    rt_camera camera;
    rt_render_desc rd;
    rt_stats stats;
    rt_result r;
    double t0;
    memset(&rd, 0, sizeof rd);
    if ((r = minray_camera(&camera, n)) != RT_OK) {
        fprintf(stderr, "%s: camera: %s\n", name, rt_result_string(r));
        return NULL;
    }
    rd.width = rd.height = n;
    rd.camera = &camera;
    rd.programs = programs;
    if (!(rd.framebuffer = (float *)malloc((size_t)n * (size_t)n * 3 * sizeof(float)))) {
        fprintf(stderr, "%s: out of memory\n", name);
        return NULL;
    }
    t0 = example_seconds();
    if ((r = example_render(scene, &rd, &stats)) != RT_OK) {
        fprintf(stderr, "%s: rt_render: %s\n", name, rt_result_string(r));
        free(rd.framebuffer);
        return NULL;
    }
    example_report(name, n, n, &stats, example_seconds() - t0);
    if (example_save(dir, name, rd.framebuffer, n, n)) {
        free(rd.framebuffer);
        return NULL;
    }
    return rd.framebuffer;
}

int main(int argc, char **argv)
{
    const char *dir = example_output_dir(argc, argv);
    rt_scene *card_scene = NULL, *pov_scene = NULL;
    rt_programs defaults, card_programs = minray_card_programs();
    float *card = NULL, *pov = NULL, *big = NULL;
    static int printed[MINRAY_CARD_N * MINRAY_CARD_N * 3];
    char msg[4200];
    rt_result r;
    int failed = 1;

    memset(&defaults, 0, sizeof defaults);
    if ((r = rt_scene_create(&card_scene, NULL)) != RT_OK || (r = minray_card_scene(card_scene)) != RT_OK ||
        (r = rt_scene_create(&pov_scene, NULL)) != RT_OK || (r = minray_pov_scene(pov_scene)) != RT_OK) {
        fprintf(stderr, "minray: building the scenes: %s\n", rt_result_string(r));
        goto done;
    }
    if (!(card = render(card_scene, MINRAY_CARD_N, card_programs, dir, "minray_card")) ||
        write_card_text(dir, card) ||
        !(pov = render(pov_scene, MINRAY_CARD_N, defaults, dir, "minray_pov32")) ||
        !(big = render(pov_scene, 512, defaults, dir, "minray")))
        goto done;
    if (minray_card_read(CARD_DATA, printed, msg, sizeof msg)) {
        fprintf(stderr, "minray: %s\n", msg);
        goto done;
    } else {
        double share, max_err, pov_share, pov_max_err;
        minray_card_compare(card, printed, &share, &max_err);
        minray_card_compare(pov, printed, &pov_share, &pov_max_err);
        printf("minray_card: the card's rules, %.1f %% of the pixels within 1/255 of what the card "
               "prints (%s), largest difference %.2f/255\n", 100 * share, CARD_DATA, max_err);
        printf("minray_pov32: POV-Ray's model, %.1f %% within 1/255 of the card, largest difference "
               "%.0f/255: POV-Ray lets light through the glass ball (dimmed to 0.85^2) where the card's "
               "ball casts a full shadow, the glowing spheres cast no shadow, and the ball is a bubble "
               "(ior 1/1.7) with total internal reflection at its rim, where POV-Ray adds the mirror "
               "ray; the card's ball is glass of index 1.7\n", 100 * pov_share, pov_max_err);
        failed = !(share >= 0.99);
        if (failed) fprintf(stderr, "minray: the card's rules no longer reproduce the card\n");
    }
done:
    free(card); free(pov); free(big);
    rt_scene_destroy(card_scene);
    rt_scene_destroy(pov_scene);
    return failed;
}
