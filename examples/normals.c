/* normals.c - shading with a program of your own.

   rt.h drives a render through four programs, as OptiX does: raygen makes the ray of an
   image point, closest_hit colours the nearest surface a ray meets, any_hit decides what a
   shadow ray lets through, miss colours a ray that meets nothing. Any of them can be
   replaced through rt_render_desc.programs (NULL keeps rt's own), and each gets the
   programs' user pointer. Inside them rt_trace(), rt_intersect(), rt_occluded() and
   rt_shadow() cast further rays.

   Here closest_hit shows the surface normal as a colour, darkened by ambient occlusion: the
   share of short rays from the hit point that escape without meeting anything, asked of
   rt_occluded(). The scene is an ordinary rt scene whose materials are simply not used. */
#define RT_IMPLEMENTATION
#include "rt.h"
#define RT_IMAGE_IMPLEMENTATION
#include "rt_image.h"
#include "example.h"

#include <math.h>
#include <stdio.h>
#include <string.h>

enum { WIDTH = 640, HEIGHT = 480 };

typedef struct occlusion {
    int rays;      /* per hit */
    double radius; /* how far an occluder counts */
} occlusion;

/* A number from the bits of the hit point: it turns the pattern of occlusion rays from one
   point to the next, which trades banding for fine noise. */
static uint32_t hash_point(rt_vec3 p)
{
    const rt_real c[3] = {p.x, p.y, p.z};
    uint32_t h = 2166136261u;
    int k;
    for (k = 0; k < 3; k++) {
        unsigned char b[sizeof(rt_real)];
        size_t i;
        memcpy(b, &c[k], sizeof b);
        for (i = 0; i < sizeof b; i++) h = (h ^ b[i]) * 16777619u;
    }
    return h;
}

static rt_vec3 unit(rt_vec3 v)
{
    double k = 1 / sqrt(v.x * v.x + v.y * v.y + v.z * v.z);
    return rt_vec(v.x * k, v.y * k, v.z * k);
}

/* a sa + b sb + c sc */
static rt_vec3 scaled_sum(rt_vec3 a, double sa, rt_vec3 b, double sb, rt_vec3 c, double sc)
{
    return rt_vec(a.x * sa + b.x * sb + c.x * sc, a.y * sa + b.y * sb + c.y * sc,
                  a.z * sa + b.z * sb + c.z * sc);
}

static rt_color normal_occlusion(rt_context *ctx, const rt_ray *ray, const rt_hit *hit,
                                 const rt_path *path, void *user)
{
    const occlusion *ao = (const occlusion *)user;
    const double golden_angle = 2.39996322972865332;
    rt_vec3 n = hit->n, t, b;
    double turn = hash_point(hit->p) * (6.28318530717958648 / 4294967296.0);
    int k, open = 0;
    (void)path;
    /* the side the ray came from, as POV-Ray shades it */
    if (n.x * ray->dir.x + n.y * ray->dir.y + n.z * ray->dir.z > 0) n = rt_vec(-n.x, -n.y, -n.z);
    /* any two unit vectors at right angles to n, and to each other */
    t = unit(fabs(n.x) > 0.5 ? rt_vec(n.y, -n.x, 0) : rt_vec(0, n.z, -n.y));
    b = rt_vec(n.y * t.z - n.z * t.y, n.z * t.x - n.x * t.z, n.x * t.y - n.y * t.x);
    /* cosine-weighted directions on a spiral over the hemisphere around n */
    for (k = 0; k < ao->rays; k++) {
        double u = (k + 0.5) / ao->rays, r = sqrt(u), phi = k * golden_angle + turn;
        rt_ray probe;
        probe.dir = scaled_sum(t, r * cos(phi), b, r * sin(phi), n, sqrt(1 - u));
        probe.org = rt_offset_origin(hit, probe.dir);
        probe.tmin = 0;
        probe.tmax = ao->radius;
        open += !rt_occluded(ctx, &probe);
    }
    {
        float a = (float)open / (float)ao->rays;
        return rt_rgb(a * (0.5f + 0.5f * (float)n.x), a * (0.5f + 0.5f * (float)n.y),
                      a * (0.5f + 0.5f * (float)n.z));
    }
}

static rt_color plain_sky(rt_context *ctx, const rt_ray *ray, const rt_path *path, void *user)
{
    (void)ctx;
    (void)ray;
    (void)path;
    (void)user;
    return rt_rgb(0.9f, 0.9f, 0.9f);
}

static rt_result build_scene(rt_scene *s)
{
    /* (x, z, radius) of balls resting on the floor, some touching: occlusion shows in the
       creases between them and under them */
    static const double balls[6][3] = {{-2.2, 0.5, 1.2}, {0.05, 0.9, 1.0}, {1.9, 0.2, 0.8},
                                       {0.9, -1.2, 0.5}, {-0.8, -1.3, 0.4}, {3.2, -1.0, 0.35}};
    rt_material m = rt_material_default();
    rt_result r;
    int id, i;
    if ((r = rt_scene_add_material(s, &m, &id)) != RT_OK) return r;
    if ((r = rt_scene_add_plane(s, rt_vec(0, 1, 0), 0, id, 0, NULL)) != RT_OK) return r;
    for (i = 0; i < 6; i++) {
        r = rt_scene_add_sphere(s, rt_vec(balls[i][0], balls[i][2], balls[i][1]), balls[i][2],
                                id, 0, NULL);
        if (r != RT_OK) return r;
    }
    return rt_scene_commit(s);
}

int main(int argc, char **argv)
{
    const char *dir = example_output_dir(argc, argv);
    occlusion ao;
    rt_scene *scene = NULL;
    rt_camera_desc cd;
    rt_camera camera;
    rt_render_desc rd;
    rt_result r;
    int failed;

    if ((r = rt_scene_create(&scene, NULL)) != RT_OK || (r = build_scene(scene)) != RT_OK) {
        fprintf(stderr, "normals: building the scene: %s\n", rt_result_string(r));
        rt_scene_destroy(scene);
        return 1;
    }
    memset(&cd, 0, sizeof cd);
    cd.location = rt_vec(0, 3.5, -7.5);
    cd.look_at = rt_vec(0.3, 0.4, 0);
    cd.has_look_at = 1;
    cd.right = rt_vec((double)WIDTH / HEIGHT, 0, 0);
    cd.up = rt_vec(0, 1, 0);
    cd.angle = 55;
    if ((r = rt_camera_init(&camera, &cd)) != RT_OK) {
        fprintf(stderr, "normals: camera: %s\n", rt_result_string(r));
        rt_scene_destroy(scene);
        return 1;
    }

    ao.rays = 32;
    ao.radius = 1.5;
    memset(&rd, 0, sizeof rd);
    rd.width = WIDTH;
    rd.height = HEIGHT;
    rd.camera = &camera;
    rd.programs.closest_hit = normal_occlusion; /* the two seams replaced here */
    rd.programs.miss = plain_sky;
    rd.programs.user = &ao;
    failed = example_render_and_save(scene, rd, dir, "normals");
    rt_scene_destroy(scene);
    return failed;
}
