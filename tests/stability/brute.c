/* brute.c - rt.h without a BVH, private to this file (RT_STATIC): see brute.h. */
#define RT_STATIC
#define RT_NO_BVH
#define RT_IMPLEMENTATION
#include "rt.h"
#include "brute.h"

#include <stdlib.h>
#include <string.h>

struct brute { rt_scene *s; rt_context ctx; int mat; };

brute *brute_create(void)
{
    brute *b = (brute *)calloc(1, sizeof *b);
    rt_material m = rt_material_default();
    if (!b) return NULL;
    if (rt_scene_create(&b->s, NULL) != RT_OK) { free(b); return NULL; }
    rt_scene_add_material(b->s, &m, &b->mat);
    return b;
}

int brute_add_triangle(brute *b, rt_vec3 p0, rt_vec3 p1, rt_vec3 p2)
{
    return rt_scene_add_triangle(b->s, p0, p1, p2, b->mat, 0, NULL) == RT_OK;
}

int brute_commit(brute *b)
{
    rt_render_desc rd;
    rt_scene_info info;
    if (rt_scene_commit(b->s) != RT_OK) return 0;
    memset(&rd, 0, sizeof rd);
    rd.width = rd.height = 1;
    rt_context_init(&b->ctx, b->s, &rd);
    memset(&info, 0, sizeof info);
    rt_scene_get_info(b->s, &info);
    return (info.features & RT_FEATURE_BVH) == 0 && info.bvh_nodes == 0;
}

int brute_intersect(brute *b, const rt_ray *ray, rt_hit *hit)
{
    return rt_intersect(&b->ctx, ray, hit);
}

void brute_destroy(brute *b)
{
    if (!b) return;
    rt_scene_destroy(b->s);
    free(b);
}
