/* minray_card.h - Heckbert's business-card scene (minray) for rt.h, in two renditions:

   * the card's own rules, as rt programs (minray_card_programs(): a closest-hit and an any-hit
     program on minray_card_scene()), which reproduce what the card prints;
   * POV-Ray's model (minray_pov_scene() with rt's default programs), the scene as POV-Ray 3.7
     renders it; examples/minray.c explains the translation and what differs.

   Both use minray_camera(). Include it after rt.h (with its implementation in one file).
   examples/minray.c renders both; tests/test_minray.c checks the first against the card. */
#ifndef MINRAY_CARD_H
#define MINRAY_CARD_H

#include <math.h>
#include <stdio.h>
#include <string.h>

#if defined(__GNUC__) || defined(__clang__)
#define MINRAY_FN static __attribute__((unused))
#else
#define MINRAY_FN static
#endif

typedef struct minray_sphere {
    double x, y, z;     /* the card's coordinates: x right, y forward, z up */
    double r, g, b;
    double radius;
    double kd, ks, kt, kl, ir;
} minray_sphere;

/* The card's sph[], in its order: objects 0..4 of both scenes. */
static const minray_sphere minray_spheres[5] = {
    {0, 6, 0.5, 1, 1, 1, 0.9, 0.05, 0.2, 0.85, 0, 1.7},
    {-1, 8, -0.5, 1, 0.5, 0.2, 1, 0.7, 0.3, 0, 0.05, 1.2},
    {1, 8, -0.5, 0.1, 0.8, 0.8, 1, 0.3, 0.7, 0, 0, 1.2},
    {3, -6, 15, 1, 0.8, 1, 7, 0, 0, 0, 0.6, 1.5},
    {-3, -3, 12, 0.8, 1, 1, 5, 0, 0, 0, 0.5, 1.5},
};
#define MINRAY_AMBIENT 0.02  /* the card's amb: ambient light, and the colour of a missed ray */
#define MINRAY_LEVELS 3      /* trace(3, ...): three surfaces deep */

/* Card (x, y, z) is rt (x, z, y): swapping two axes turns the card's right-handed frame into
   POV-Ray's left-handed one with the same right, up and forward. */
MINRAY_FN rt_vec3 minray_centre(const minray_sphere *c) { return rt_vec(c->x, c->z, c->y); }

/* The n x n camera of both renditions. The image spans 32 card units at any size; the tilt
   of half a pixel is there because the card aims each ray at a pixel's corner where rt (as
   POV-Ray) aims at its centre, so card pixel (i, j) of the 32 x 32 image gets the card's ray
   (i - 16, 16 / tan 12.5 deg, 16 - j). */
MINRAY_FN rt_result minray_camera(rt_camera *camera, int n)
{
    const double pi = 3.14159265358979323846;
    rt_camera_desc cd;
    memset(&cd, 0, sizeof cd);
    cd.location = rt_vec(0, 0, 0);
    cd.direction = rt_vec(-16.0 / n, 16.0 / n, 16 / tan(12.5 * pi / 180));
    cd.right = rt_vec(32, 0, 0);
    cd.up = rt_vec(0, 32, 0);
    return rt_camera_init(camera, &cd);
}

MINRAY_FN rt_result minray__settings(rt_scene *s)
{
    rt_settings g = rt_settings_default();
    g.ambient_light = rt_rgb(MINRAY_AMBIENT, MINRAY_AMBIENT, MINRAY_AMBIENT);
    g.background = rt_rgb(MINRAY_AMBIENT, MINRAY_AMBIENT, MINRAY_AMBIENT);
    g.max_trace_level = MINRAY_LEVELS;
    g.adc_bailout = 0;   /* the card never cuts a weak ray short */
    return rt_scene_set_settings(s, &g);
}

/* ---- the card's rules ---- */

/* The geometry alone: the programs below take every other property from minray_spheres,
   by object id. Every sphere casts shadows, the lights' own spheres too, since the any-hit
   program needs to see them. */
MINRAY_FN rt_result minray_card_scene(rt_scene *s)
{
    rt_material m = rt_material_default();
    rt_result r;
    int i, id;
    if ((r = minray__settings(s)) != RT_OK) return r;
    if ((r = rt_scene_add_material(s, &m, &id)) != RT_OK) return r;
    for (i = 0; i < 5; i++)
        if ((r = rt_scene_add_sphere(s, minray_centre(&minray_spheres[i]), minray_spheres[i].radius,
                                     id, 0, NULL)) != RT_OK)
            return r;
    return rt_scene_commit(s);
}

static double minray__dot(rt_vec3 a, rt_vec3 b) { return (double)a.x * b.x + (double)a.y * b.y + (double)a.z * b.z; }

/* The card's shadow rule: a light reaches a point only if its sphere is the first thing hit
   on the way from the point towards the light's centre. rt_shadow() aims at that centre and
   reports the occluders in order; the light is the sphere whose centre the ray ends at. Once
   the ray is inside the light's sphere it stays there up to the centre, so what it meets
   there comes after the light's surface and does not count. (A ray that starts inside a
   light's sphere would see no surface of it; no point that the card lights lies in one.) */
MINRAY_FN int minray_card_any_hit(rt_context *ctx, const rt_ray *ray, const rt_hit *hit, rt_color *att,
                                  void *user)
{
    rt_vec3 end = rt_vec(ray->org.x + ray->dir.x * ray->tmax, ray->org.y + ray->dir.y * ray->tmax,
                         ray->org.z + ray->dir.z * ray->tmax);
    double best = HUGE_VAL;
    int i, light = -1;
    rt_vec3 c, d;
    (void)ctx; (void)att; (void)user;
    for (i = 0; i < 5; i++) {
        double dist;
        if (minray_spheres[i].kl <= 0) continue;
        c = minray_centre(&minray_spheres[i]);
        d = rt_vec(end.x - c.x, end.y - c.y, end.z - c.z);
        dist = minray__dot(d, d);
        if (dist < best) best = dist, light = i;
    }
    if (light < 0) return RT_STOP;
    if (hit->object == light) return RT_CONTINUE;
    c = minray_centre(&minray_spheres[light]);
    d = rt_vec(hit->p.x - c.x, hit->p.y - c.y, hit->p.z - c.z);
    return minray__dot(d, d) <= minray_spheres[light].radius * minray_spheres[light].radius ? RT_CONTINUE
                                                                                        : RT_STOP;
}

static rt_vec3 minray__comb(double a, rt_vec3 u, rt_vec3 v)  /* the card's vcomb: a u + v */
{
    return rt_vec(a * u.x + v.x, a * u.y + v.y, a * u.z + v.z);
}

static rt_vec3 minray__unit(rt_vec3 u) { return minray__comb(1 / sqrt(minray__dot(u, u)), u, rt_vec(0, 0, 0)); }

static rt_color minray__trace(rt_context *ctx, const rt_hit *hit, const rt_path *path, rt_vec3 dir,
                              rt_ray_type type, double weight)
{
    rt_ray ray;
    rt_path sub = *path;
    ray.dir = minray__unit(dir);
    ray.org = rt_offset_origin(hit, ray.dir);
    ray.tmin = 0;
    ray.tmax = (rt_real)1e30;
    sub.type = type;
    sub.weight = (float)(path->weight * weight);
    sub.continued = 0;
    return rt_trace(ctx, &ray, &sub);
}

/* The card's trace() at a surface:
       kd c (amb + sum over lights l that reach the point: kl_l (N.L) c_l) + kl c
       + ks reflected + kt refracted
   with N facing the ray, the refracted ray bent by the ratio of indices 1/ir on the way in
   and ir on the way out (glass of index ir), black under total internal reflection (which
   happens on the way out only), and nothing clamped. */
MINRAY_FN rt_color minray_card_closest_hit(rt_context *ctx, const rt_ray *ray, const rt_hit *hit,
                                           const rt_path *path, void *user)
{
    const minray_sphere *s = &minray_spheres[hit->object];
    rt_vec3 cen = minray_centre(s), n, dir = ray->dir;
    double eta = s->ir, d, e, lit[3] = {MINRAY_AMBIENT, MINRAY_AMBIENT, MINRAY_AMBIENT}, out[3];
    rt_color refl = {0, 0, 0}, refr = {0, 0, 0};
    int l;
    (void)user;
    /* the card's normal points inwards, and is turned to face the ray that arrives from outside */
    n = minray__unit(rt_vec(cen.x - hit->p.x, cen.y - hit->p.y, cen.z - hit->p.z));
    d = -minray__dot(dir, n);
    if (d < 0) n = minray__comb(-1, n, rt_vec(0, 0, 0)), eta = 1 / eta, d = -d;
    for (l = 0; l < 5; l++) {
        const minray_sphere *ls = &minray_spheres[l];
        rt_vec3 c = minray_centre(ls), to = rt_vec(c.x - hit->p.x, c.y - hit->p.y, c.z - hit->p.z), u;
        double k;
        if (ls->kl <= 0) continue;
        u = minray__unit(to);
        k = ls->kl * minray__dot(n, u);
        if (k > 0) {
            rt_color got = rt_shadow(ctx, hit, path, u, (rt_real)sqrt(minray__dot(to, to)),
                                     rt_rgb((float)(k * ls->r), (float)(k * ls->g), (float)(k * ls->b)));
            lit[0] += got.r; lit[1] += got.g; lit[2] += got.b;
        }
    }
    if (s->ks > 0) refl = minray__trace(ctx, hit, path, minray__comb(2 * d, n, dir), RT_RAY_REFLECTED, s->ks);
    e = 1 - eta * eta * (1 - d * d);
    if (s->kt > 0 && e > 0)
        refr = minray__trace(ctx, hit, path, minray__comb(eta, dir, minray__comb(eta * d - sqrt(e), n, rt_vec(0, 0, 0))),
                             RT_RAY_TRANSMITTED, s->kt);
    out[0] = s->kd * s->r * lit[0] + s->kl * s->r + s->ks * refl.r + s->kt * refr.r;
    out[1] = s->kd * s->g * lit[1] + s->kl * s->g + s->ks * refl.g + s->kt * refr.g;
    out[2] = s->kd * s->b * lit[2] + s->kl * s->b + s->ks * refl.b + s->kt * refr.b;
    return rt_rgb((float)out[0], (float)out[1], (float)out[2]);
}

/* The programs for rt_render_desc.programs: the camera and the miss program (the
   background, the card's amb) are rt's defaults. */
MINRAY_FN rt_programs minray_card_programs(void)
{
    rt_programs p;
    memset(&p, 0, sizeof p);
    p.closest_hit = minray_card_closest_hit;
    p.any_hit = minray_card_any_hit;
    return p;
}

/* ---- POV-Ray's model ---- */

/* The card's terms as POV-Ray finish terms (see examples/minray.c). */
MINRAY_FN rt_result minray_pov_scene(rt_scene *s)
{
    rt_result r;
    int i;
    if ((r = minray__settings(s)) != RT_OK) return r;
    for (i = 0; i < 5; i++) {
        const minray_sphere *c = &minray_spheres[i];
        rt_vec3 centre = minray_centre(c);
        rt_material m = rt_material_default();
        float opacity = 1 - (float)c->kt, kd = (float)c->kd, kl = (float)c->kl, ks = (float)c->ks;
        int id;
        m.pigment.color[0] = rt_rgbft_rgb((float)c->r, (float)c->g, (float)c->b);
        m.pigment.color[0].t = (float)c->kt;
        /* POV-Ray scales ambient, diffuse and emission by the opacity; the card does not */
        m.finish.ambient = rt_rgb(kd / opacity, kd / opacity, kd / opacity);
        m.finish.diffuse = kd / opacity;
        m.finish.emission = rt_rgb(kl / opacity, kl / opacity, kl / opacity);
        m.finish.reflection_min = m.finish.reflection_max = rt_rgb(ks, ks, ks);
        if (c->kt > 0) m.interior.ior = 1 / (float)c->ir;
        if ((r = rt_scene_add_material(s, &m, &id)) != RT_OK) return r;
        if ((r = rt_scene_add_sphere(s, centre, c->radius, id, c->kl > 0 ? RT_OBJECT_NO_SHADOW : 0, NULL)) != RT_OK)
            return r;
        if (c->kl > 0) {
            rt_light light = rt_light_default();
            light.position = centre;
            light.color = rt_rgb(kl * (float)c->r, kl * (float)c->g, kl * (float)c->b);
            if ((r = rt_scene_add_light(s, &light, NULL)) != RT_OK) return r;
        }
    }
    return rt_scene_commit(s);
}

/* ---- the card's printout ---- */

#define MINRAY_CARD_N 32

/* Reads what the card prints ("32 32", then one "r g b" line per pixel from the top-left,
   each value 255 times the linear colour) into rgb[32 * 32 * 3]. 0 on success; otherwise
   msg says what is wrong, as file:line: message. */
MINRAY_FN int minray_card_read(const char *path, int *rgb, char *msg, size_t msg_size)
{
    enum { PIXELS = MINRAY_CARD_N * MINRAY_CARD_N };
    FILE *f = fopen(path, "r");
    char line[256];
    int n = -1, lineno = 0, bad = 0;    /* n: pixels read; -1 before the size line */
    if (!f) {
        snprintf(msg, msg_size, "%s: cannot open it", path);
        return 1;
    }
    while (!bad && fgets(line, sizeof line, f)) {
        int v[3], end = -1;
        lineno++;
        if (n < 0)
            bad = sscanf(line, "%d %d %n", &v[0], &v[1], &end) != 2 || end < 0 || line[end] ||
                  v[0] != MINRAY_CARD_N || v[1] != MINRAY_CARD_N;
        else if (!(bad = n == PIXELS || sscanf(line, "%d %d %d %n", &v[0], &v[1], &v[2], &end) != 3 ||
                         end < 0 || line[end]))
            memcpy(rgb + 3 * n, v, sizeof v);
        if (!bad) n++;
    }
    fclose(f);
    if (!bad && n == PIXELS) return 0;
    if (!bad) lineno++;    /* the file ended early: the line that is missing */
    if (n < 0)
        snprintf(msg, msg_size, "%s:%d: expected the size \"%d %d\"", path, lineno, MINRAY_CARD_N, MINRAY_CARD_N);
    else if (n == PIXELS)
        snprintf(msg, msg_size, "%s:%d: expected the end of the file after %d pixels", path, lineno, PIXELS);
    else
        snprintf(msg, msg_size, "%s:%d: expected pixel %d of %d as \"r g b\"", path, lineno, n + 1, PIXELS);
    return 1;
}

/* How far a 32 x 32 linear framebuffer is from the card's values: the share of pixels whose
   three channels are all within 1/255 of the card's, and the largest difference, in 1/255. */
MINRAY_FN void minray_card_compare(const float *fb, const int *card, double *share_within, double *max_err)
{
    int i, within = 0;
    *max_err = 0;
    for (i = 0; i < MINRAY_CARD_N * MINRAY_CARD_N; i++) {
        double worst = 0;
        int ch;
        for (ch = 0; ch < 3; ch++) {
            double e = fabs(255.0 * fb[3 * i + ch] - card[3 * i + ch]);
            if (!(e <= worst)) worst = e;   /* a NaN counts as the worst */
        }
        within += worst <= 1;
        if (!(worst <= *max_err)) *max_err = worst;
    }
    *share_within = within / (double)(MINRAY_CARD_N * MINRAY_CARD_N);
}

#endif /* MINRAY_CARD_H */
