/* rainbow.c - rainbow { }: read here, rendered by rt.h (rt_scene_add_rainbow) on the rays that
   hit nothing.

   POV-Ray's defaults: up y, arc_angle 360, falloff_angle the arc_angle, jitter 0, distance
   large enough that the sky takes the full colour. A rainbow without a colour map, or with
   width or distance 0, is left out, as POV-Ray does; falloff_angle above arc_angle and an up
   along the direction are errors there and here. */
#include "pv.h"

#include <string.h>

typedef struct pv_rainbow {
    rt_rainbow r;
    pov_color_map *map;            /* NULL: none given */
    pv_pos pos;
} pv_rainbow;

static rt_rgbft pv_rainbow_color(rt_vec3 p, const struct rt_hit *hit, void *user)
{
    float c[5];
    rt_rgbft out;
    (void)hit;
    pov_color_map_value((const pov_color_map *)user, p.x, c);
    out.r = c[0]; out.g = c[1]; out.b = c[2]; out.f = c[3]; out.t = c[4];
    return out;
}

static float pv_rainbow_float(pv_parser *P, const char *what, int positive)
{
    pv_pos pos;
    double v;
    pv_next(P);                    /* the value's place, for the message */
    pos = P->tok.pos;
    pv_unget(P);
    v = pv_float(P);
    if (positive && v < 0) pv_fail(P, &pos, "a rainbow's %s cannot be negative (have %g)", what, v);
    return (float)v;
}

void pv_parse_rainbow(pv_parser *P)
{
    pv_rainbow R;
    double v[3];
    int falloff_given = 0;
    memset(&R, 0, sizeof R);
    R.pos = P->tok.pos;
    R.r.up = rt_vec(0, 1, 0);
    R.r.direction = rt_vec(0, 0, 1);
    R.r.distance = 1e7f;
    R.r.arc_angle = 360;
    pv_expect(P, '{');
    pv_enter(P);
    for (;;) {
        pv_next(P);
        if (P->tok.type == '}') break;
        if (P->tok.type == TK_KW) {
            switch (P->tok.kw) {
            case K_direction:
                pv_vector(P, v);
                R.r.direction = rt_vec((rt_real)v[0], (rt_real)v[1], (rt_real)v[2]);
                continue;
            case K_up:
                pv_vector(P, v);
                R.r.up = rt_vec((rt_real)v[0], (rt_real)v[1], (rt_real)v[2]);
                continue;
            case K_angle: R.r.angle = (float)pv_float(P); continue;
            case K_width: R.r.width = pv_rainbow_float(P, "width", 1); continue;
            case K_distance: R.r.distance = pv_rainbow_float(P, "distance", 1); continue;
            case K_jitter: R.r.jitter = pv_rainbow_float(P, "jitter", 1); continue;
            case K_arc_angle: R.r.arc_angle = pv_rainbow_float(P, "arc_angle", 1); continue;
            case K_falloff_angle:
                R.r.falloff_angle = pv_rainbow_float(P, "falloff_angle", 1);
                falloff_given = 1;
                continue;
            case K_color_map: case K_colour_map:
                R.map = (pov_color_map *)pv_keep(P, sizeof *R.map);
                pv_parse_color_map(P, R.map);
                continue;
            }
        }
        pv_expected(P, "direction, angle, width, distance, jitter, up, arc_angle, falloff_angle, color_map or '}' "
                       "in the rainbow");
    }
    pv_leave(P);
    if (!falloff_given) R.r.falloff_angle = R.r.arc_angle;
    if (R.r.falloff_angle > R.r.arc_angle)
        pv_fail(P, &R.pos, "the rainbow's arc_angle (%g) is smaller than its falloff_angle (%g)", R.r.arc_angle,
                R.r.falloff_angle);
    {
        rt_vec3 d = R.r.direction, u = R.r.up;
        double cx = (double)u.y * d.z - (double)u.z * d.y, cy = (double)u.z * d.x - (double)u.x * d.z,
               cz = (double)u.x * d.y - (double)u.y * d.x;
        if (d.x == 0 && d.y == 0 && d.z == 0) pv_fail(P, &R.pos, "the rainbow's direction is zero");
        if (cx == 0 && cy == 0 && cz == 0) pv_fail(P, &R.pos, "the rainbow's up and direction lie on one line");
    }
    if (!R.map || R.r.width == 0 || R.r.distance == 0) return;   /* POV-Ray leaves it out */
    R.r.color = pv_rainbow_color;
    R.r.color_user = R.map;
    pv_grow(P, (void **)&P->rainbows, &P->crainbows, P->nrainbows, sizeof *P->rainbows);
    P->rainbows[P->nrainbows++] = R;
}

void pv_build_rainbows(pv_parser *P, rt_scene *s)
{
    size_t i;
    for (i = 0; i < P->nrainbows; i++)
        if (rt_scene_add_rainbow(s, &P->rainbows[i].r, NULL) != RT_OK)
            pv_fail(P, &P->rainbows[i].pos, "this rainbow could not be built");
}
