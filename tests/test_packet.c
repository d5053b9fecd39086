/* rt_intersect_packet() and rt_occluded_packet() against the single-ray calls: the same
   answer for every ray, bit for bit (the whole rt_hit), in scenes of triangles (a random
   soup, a grid mesh with shared edges, axis-aligned ones), spheres, a plane, an object that
   casts no shadow, and then the same scene with user geometry (bounded and unbounded), which
   the packet path hands to the single-ray one.

   Packets: coherent (a tile of a pinhole camera's rays, whose edge tiles miss everything;
   shadow rays from the hits of a tile to one point), scattered (random origins and
   directions), grazing (in the planes of axis-aligned triangles, along shared mesh edges),
   with zero and +-0 direction components (which switch the bundle test off), with finite
   tmax and tmin > 0, invalid rays (NaN, zero direction) among valid ones, and every packet
   size from 1 to RT_PACKET_MAX. Run in double and under RT_FLOAT by the test configurations. */
#include "rt.h"
#include "check.h"

#include <stdlib.h>
#include <string.h>

static uint64_t rng = 0x9e3779b97f4a7c15ull;
static double urand(void)
{
    rng ^= rng << 13; rng ^= rng >> 7; rng ^= rng << 17;
    return (double)(rng >> 11) / 9007199254740992.0;
}
static double srand1(void) { return 2 * urand() - 1; }

#define GRID 12

/* a user sphere at (0, 0, -3), radius 0.6 */
static int user_sphere(const void *user, const rt_ray *ray, rt_user_hit *hits, int max_hits)
{
    rt_vec3 f = rt_vec(ray->org.x, ray->org.y, ray->org.z + 3);
    rt_real a = ray->dir.x * ray->dir.x + ray->dir.y * ray->dir.y + ray->dir.z * ray->dir.z;
    rt_real b = f.x * ray->dir.x + f.y * ray->dir.y + f.z * ray->dir.z;
    rt_real c = f.x * f.x + f.y * f.y + f.z * f.z - (rt_real)0.36, d = b * b - a * c, t;
    (void)user; (void)max_hits;
    if (d < 0) return 0;
    t = (-b - (rt_real)sqrt((double)d)) / a;
    if (!(t > ray->tmin)) t = (-b + (rt_real)sqrt((double)d)) / a;
    if (!(t > ray->tmin) || !(t <= ray->tmax)) return 0;
    memset(hits, 0, sizeof *hits);
    hits->t = t;
    hits->p = rt_vec(ray->org.x + t * ray->dir.x, ray->org.y + t * ray->dir.y, ray->org.z + t * ray->dir.z);
    hits->n = rt_vec(hits->p.x, hits->p.y, hits->p.z + 3);
    hits->entering = 1;
    return 1;
}
/* an unbounded user plane y = -4 */
static int user_floor(const void *user, const rt_ray *ray, rt_user_hit *hits, int max_hits)
{
    rt_real t;
    (void)user; (void)max_hits;
    if (ray->dir.y == 0) return 0;
    t = (-4 - ray->org.y) / ray->dir.y;
    if (!(t > ray->tmin) || !(t <= ray->tmax)) return 0;
    memset(hits, 0, sizeof *hits);
    hits->t = t;
    hits->p = rt_vec(ray->org.x + t * ray->dir.x, -4, ray->org.z + t * ray->dir.z);
    hits->n = rt_vec(0, 1, 0);
    return 1;
}

static rt_scene *make_scene(int users)
{
    static rt_real pos[3 * GRID * GRID];
    static uint32_t idx[6 * (GRID - 1) * (GRID - 1)];
    rt_scene *s;
    rt_material m = rt_material_default();
    rt_mesh_desc md;
    int mat, i, j, n = 0;
    rng = 0x1234567u;
    if (rt_scene_create(&s, NULL) != RT_OK) return NULL;
    rt_scene_add_material(s, &m, &mat);
    /* a random soup in [-2, 2]^2 x [-4, 0] */
    for (i = 0; i < 600; i++) {
        rt_vec3 c = rt_vec(2 * srand1(), 2 * srand1(), -2 + 2 * srand1());
        rt_real r = (rt_real)(0.02 + 0.2 * urand());
        rt_scene_add_triangle(s, rt_vec(c.x + r * srand1(), c.y + r * srand1(), c.z + r * srand1()),
                              rt_vec(c.x + r * srand1(), c.y + r * srand1(), c.z + r * srand1()),
                              rt_vec(c.x + r * srand1(), c.y + r * srand1(), c.z + r * srand1()), mat,
                              i % 7 == 0 ? RT_OBJECT_NO_SHADOW : 0, NULL);
    }
    /* axis-aligned triangles on the planes x = 0.5, y = 0.25, z = -1 */
    for (i = 0; i < 60; i++) {
        rt_real a = (rt_real)srand1(), b = (rt_real)srand1(), r = (rt_real)(0.1 + 0.3 * urand());
        if (i % 3 == 0) rt_scene_add_triangle(s, rt_vec(0.5, a, b - 1), rt_vec(0.5, a + r, b - 1), rt_vec(0.5, a, b + r - 1), mat, 0, NULL);
        if (i % 3 == 1) rt_scene_add_triangle(s, rt_vec(a, 0.25, b - 1), rt_vec(a + r, 0.25, b - 1), rt_vec(a, 0.25, b + r - 1), mat, 0, NULL);
        if (i % 3 == 2) rt_scene_add_triangle(s, rt_vec(a, b, -1), rt_vec(a + r, b, -1), rt_vec(a, b + r, -1), mat, 0, NULL);
    }
    /* a bumpy grid mesh at z about -3.5 with shared edges */
    for (j = 0; j < GRID; j++)
        for (i = 0; i < GRID; i++) {
            pos[3 * (j * GRID + i)] = (rt_real)(-2 + 4.0 * i / (GRID - 1));
            pos[3 * (j * GRID + i) + 1] = (rt_real)(-2 + 4.0 * j / (GRID - 1));
            pos[3 * (j * GRID + i) + 2] = (rt_real)(-3.5 + 0.2 * srand1());
        }
    for (j = 0; j + 1 < GRID; j++)
        for (i = 0; i + 1 < GRID; i++) {
            uint32_t a = (uint32_t)(j * GRID + i), b = a + 1, c = a + GRID, d = c + 1;
            idx[n++] = a; idx[n++] = b; idx[n++] = d;
            idx[n++] = a; idx[n++] = d; idx[n++] = c;
        }
    memset(&md, 0, sizeof md);
    md.positions = pos; md.vertex_count = GRID * GRID;
    md.indices = idx; md.triangle_count = (size_t)n / 3;
    md.material = mat;
    rt_scene_add_mesh(s, &md, NULL);
    for (i = 0; i < 40; i++)
        rt_scene_add_sphere(s, rt_vec(2 * srand1(), 2 * srand1(), -2 + 2 * srand1()), (rt_real)(0.05 + 0.2 * urand()),
                            mat, i % 5 == 0 ? RT_OBJECT_NO_SHADOW : 0, NULL);
    rt_scene_add_plane(s, rt_vec(0.1, 1, 0), -3, mat, 0, NULL);
    if (users) {
        rt_user_desc u;
        memset(&u, 0, sizeof u);
        u.lo = rt_vec(-0.6, -0.6, -3.6); u.hi = rt_vec(0.6, 0.6, -2.4);
        u.intersect = user_sphere;
        u.material = mat;
        rt_scene_add_user(s, &u, NULL);
        if (users > 1) {
            u.unbounded = 1;
            u.intersect = user_floor;
            rt_scene_add_user(s, &u, NULL);
        }
    }
    if (rt_scene_commit(s) != RT_OK) { rt_scene_destroy(s); return NULL; }
    return s;
}

typedef struct tally { long rays, hits, occluded; } tally;

/* one packet through both paths; every ray's answers must match */
static void compare_packet(rt_context *ctx, const rt_ray *r, int n, tally *t)
{
    rt_hit hp[RT_PACKET_MAX], h1;
    uint64_t got = rt_intersect_packet(ctx, r, n, hp), occ = rt_occluded_packet(ctx, r, n);
    int i;
    for (i = 0; i < n; i++) {
        int hit, o;
        memset(&h1, 0, sizeof h1);
        hit = rt_intersect(ctx, &r[i], &h1);
        o = rt_occluded(ctx, &r[i]);
        check_case("ray %d of %d: org (%g %g %g) dir (%g %g %g) tmin %g tmax %g", i, n, (double)r[i].org.x,
                   (double)r[i].org.y, (double)r[i].org.z, (double)r[i].dir.x, (double)r[i].dir.y, (double)r[i].dir.z,
                   (double)r[i].tmin, (double)r[i].tmax);
        CHECK_INT((int)(got >> i & 1), hit);
        CHECK_INT((int)(occ >> i & 1), o);
        if (hit && (got >> i & 1)) {
            CHECK(memcmp(&hp[i].t, &h1.t, sizeof h1.t) == 0);
            CHECK_INT(hp[i].object, h1.object);
            CHECK_INT(hp[i].prim, h1.prim);
            CHECK(memcmp(&hp[i], &h1, sizeof h1) == 0);
        }
        t->rays++;
        t->hits += hit;
        t->occluded += o;
    }
    check_case(NULL);
}

static rt_ray ray_of(rt_vec3 o, rt_vec3 d, rt_real tmin, rt_real tmax)
{
    rt_ray r;
    r.org = o; r.dir = d; r.tmin = tmin; r.tmax = tmax;
    return r;
}

/* a tile of a camera at (0, 0, 2) looking down -z: tiles at the border miss everything */
static void camera_tiles(rt_context *ctx, tally *t, int size)
{
    rt_ray r[RT_PACKET_MAX];
    int W = 96, H = 64, tx, ty, x, y, side = size == 64 ? 8 : size == 16 ? 4 : 2;
    for (ty = 0; ty < H; ty += side)
        for (tx = 0; tx < W; tx += side) {
            int n = 0;
            for (y = ty; y < ty + side; y++)
                for (x = tx; x < tx + side; x++)
                    r[n++] = ray_of(rt_vec(0, 0, 2), rt_vec((x + 0.5) / W * 3 - 1.5, 1 - (y + 0.5) / H * 2, -1), 0,
                                    (rt_real)INFINITY);
            if (n > size) n = size;
            compare_packet(ctx, r, n, t);
        }
}

/* shadow rays from the hits of each 8x8 camera tile to one point light, as a renderer makes them */
static void shadow_tiles(rt_context *ctx, tally *t)
{
    rt_ray r[RT_PACKET_MAX], cam[RT_PACKET_MAX];
    rt_hit h[RT_PACKET_MAX];
    rt_vec3 light = rt_vec(3, 5, 4);
    int W = 96, H = 64, tx, ty, x, y, i;
    for (ty = 0; ty < H; ty += 8)
        for (tx = 0; tx < W; tx += 8) {
            int n = 0, k = 0;
            uint64_t got;
            for (y = ty; y < ty + 8; y++)
                for (x = tx; x < tx + 8; x++)
                    cam[n++] = ray_of(rt_vec(0, 0, 2), rt_vec((x + 0.5) / W * 3 - 1.5, 1 - (y + 0.5) / H * 2, -1), 0,
                                      (rt_real)INFINITY);
            got = rt_intersect_packet(ctx, cam, n, h);
            for (i = 0; i < n; i++) {
                rt_vec3 l, o;
                rt_real len;
                if (!(got >> i & 1)) continue;
                l = rt_vec(light.x - h[i].p.x, light.y - h[i].p.y, light.z - h[i].p.z);
                len = (rt_real)sqrt((double)(l.x * l.x + l.y * l.y + l.z * l.z));
                l = rt_vec(l.x / len, l.y / len, l.z / len);
                o = rt_offset_origin(&h[i], l);
                r[k++] = ray_of(o, l, 0, len);
            }
            if (k) compare_packet(ctx, r, k, t);
        }
}

/* random packets of every size: scattered, grazing, axis-parallel, with tmin/tmax, invalid */
static void random_packets(rt_context *ctx, tally *t)
{
    rt_ray r[RT_PACKET_MAX];
    int n, i, rep;
    for (rep = 0; rep < 6; rep++)
        for (n = 1; n <= RT_PACKET_MAX; n++) {
            int kind = (n + rep) % 6;
            rt_vec3 o = rt_vec(3 * srand1(), 3 * srand1(), 3 * srand1());
            for (i = 0; i < n; i++) {
                rt_vec3 d = rt_vec(srand1(), srand1(), srand1() - 0.5);
                rt_real tmin = 0, tmax = (rt_real)INFINITY;
                switch (kind) {
                case 0: o = rt_vec(3 * srand1(), 3 * srand1(), 3 * srand1()); break;   /* scattered */
                case 1: /* from one point to points of the scene, a bundle */
                    d = rt_vec(srand1() - o.x, srand1() - o.y, -2 + srand1() - o.z);
                    break;
                case 2: /* in the plane y = 0.25 of axis-aligned triangles, and x = 0.5 */
                    if (i % 2) { o = rt_vec(3 * srand1(), 0.25, 3 * srand1()); d.y = 0; }
                    else { o = rt_vec(0.5, 3 * srand1(), 3 * srand1()); d.x = 0; }
                    break;
                case 3: /* along the mesh's grid lines, down onto shared edges and vertices */
                    o = rt_vec(-2 + 4.0 * (int)(urand() * GRID) / (GRID - 1), -2 + 4.0 * (int)(urand() * GRID) / (GRID - 1), 1);
                    d = i % 3 ? rt_vec(0, 0, -1) : i % 3 == 1 ? rt_vec(-0.0, 0.0, -1) : rt_vec(1e-9 * srand1(), 0, -1);
                    break;
                case 4: /* finite ranges */
                    tmin = (rt_real)(2 * urand());
                    tmax = tmin + (rt_real)(3 * urand());
                    break;
                default: /* an invalid ray now and then among valid ones */
                    if (i % 5 == 0) d = rt_vec(0, 0, 0);
                    if (i % 7 == 0) o.x = (rt_real)NAN;
                    if (i % 11 == 0) tmax = (rt_real)NAN;
                    break;
                }
                r[i] = ray_of(o, d, tmin, tmax);
                if (kind == 5 && i % 7 == 0) o.x = (rt_real)(3 * srand1());
            }
            compare_packet(ctx, r, n, t);
        }
}

static void run_scene(int users)
{
    rt_scene *s = make_scene(users);
    rt_context ctx;
    rt_render_desc rd;
    tally t = {0, 0, 0};
    if (!CHECK(s != NULL)) return;
    memset(&rd, 0, sizeof rd);
    rd.width = rd.height = 1;
    rt_context_init(&ctx, s, &rd);
    camera_tiles(&ctx, &t, 64);
    camera_tiles(&ctx, &t, 16);
    camera_tiles(&ctx, &t, 4);
    shadow_tiles(&ctx, &t);
    random_packets(&ctx, &t);
    /* the cases are there: hits, misses, occluded and free rays */
    CHECK(t.hits > t.rays / 10 && t.hits < t.rays * 9 / 10);
    CHECK(t.occluded > t.rays / 10 && t.occluded < t.rays * 9 / 10);
    rt_scene_destroy(s);
}

static void test_triangles_spheres_plane(void) { run_scene(0); }
static void test_user_bounded(void) { run_scene(1); }
static void test_user_unbounded(void) { run_scene(2); }

/* an empty packet, and a scene too small for a BVH */
static void test_small(void)
{
    rt_scene *s;
    rt_context ctx;
    rt_render_desc rd;
    rt_ray r[3];
    tally t = {0, 0, 0};
    rt_material m = rt_material_default();
    int i, mat;
    if (!CHECK(rt_scene_create(&s, NULL) == RT_OK)) return;
    rt_scene_add_material(s, &m, &mat);
    rt_scene_add_triangle(s, rt_vec(-1, -1, 0), rt_vec(1, -1, 0), rt_vec(0, 1, 0), mat, 0, NULL);
    rt_scene_add_sphere(s, rt_vec(0, 0, -2), 0.5, mat, 0, NULL);
    CHECK(rt_scene_commit(s) == RT_OK);
    memset(&rd, 0, sizeof rd);
    rd.width = rd.height = 1;
    rt_context_init(&ctx, s, &rd);
    CHECK(rt_intersect_packet(&ctx, r, 0, NULL) == 0);
    CHECK(rt_occluded_packet(&ctx, r, 0) == 0);
    for (i = 0; i < 3; i++) r[i] = ray_of(rt_vec(0.3 * i - 0.3, 0, 1), rt_vec(0, 0, -1), 0, (rt_real)INFINITY);
    compare_packet(&ctx, r, 3, &t);
    CHECK_INT(t.hits, 3);
    rt_scene_destroy(s);
}

int main(int argc, char **argv)
{
    check_init(argc, argv);
    RUN(test_triangles_spheres_plane);
    RUN(test_user_bounded);
    RUN(test_user_unbounded);
    RUN(test_small);
    return check_summary("packet");
}
