/* raytree.h - the ray tree of one image sample, for build/rt --ray-tree.

   raytree_record() is an rt_programs.record observer: it keeps a copy of every ray rt.h
   traces, in the order rt.h reports them (post-order: a ray's reflected, transmitted and
   shadow rays come before it, with depth + 1; a see-through continuation has the depth of the
   ray it continues and comes after it). raytree_link() then rebuilds the tree from (depth,
   order) and numbers the rays in pre-order, the primary ray first:

     - a record of depth d adopts the records of depth d + 1 that arrived since the last
       record of depth <= d was adopted (they are at the top of a stack of pending records);
     - a continuation (path->continued, not a shadow ray) is the child of the last record of
       its own depth, which is the ray it continues.

   raytree_write_json(), raytree_write_svg() and raytree_write_html() write the tree (formats:
   README.md, and the comments at the functions). None needs anything but rt.h and libc. */
#ifndef RAYTREE_H
#define RAYTREE_H

#include <stdio.h>
#include "rt.h"

typedef struct raytree_ray {
    rt_ray_type type;
    int depth;                     /* rt_ray_record.depth: 1 for the primary ray */
    int continued;                 /* a see-through continuation of its parent (ior 1) */
    rt_vec3 org, dir;
    double tmax;                   /* the ray's tmax (a shadow ray: the distance to the light) */
    int hit;                       /* 1: hit an object (end, t, object, material, normal) */
    rt_vec3 end, normal;           /* the hit point and the shading normal there */
    double t;
    int object, material;
    float weight;                  /* path->weight (a shadow ray: its surface's ray's) */
    rt_color color;                /* what the ray returned (rt_ray_record.color) */
    /* filled by raytree_link() */
    int id;                        /* pre-order number, 0: the primary ray */
    int parent;                    /* record index of the parent, -1 for a root */
    int first_child, next_sibling; /* record indices, -1: none; children in record order */
    int segment;                   /* a shadow ray: 0, or 1, 2, ... for the segments beyond
                                      the transparent occluders it passed */
} raytree_ray;

typedef struct raytree {
    raytree_ray *rays;             /* in record order */
    size_t count, cap;
    int out_of_memory;             /* a record could not be kept */
    int *order;                    /* raytree_link(): record indices in pre-order (id order) */
} raytree;

/* What the writers show besides the rays. */
typedef struct raytree_info {
    const char *scene;             /* the scene file's name, as given */
    int x, y;                      /* the pixel, from the top-left, 0-based */
    int width, height;
    rt_color color;                /* the centre sample's colour, as the rays' (working space) */
    rt_color file_color;           /* the same as an image file stores it (linear light) */
    int has_ray;                   /* 0: the camera has no ray there (outside a fisheye) */
    const rt_camera *camera;
    int max_trace_level;
    double adc_bailout;
    /* the rays' colours (working space) to an image file's (linear light), in place; NULL:
       the same */
    void (*to_linear)(const void *user, float *rgb, size_t n);
    const void *to_linear_user;
    /* raytree_write_html(): a render of the image as a PNG file's bytes; NULL: none */
    const unsigned char *image_png;
    size_t image_png_size;
    int image_width, image_height;
} raytree_info;

void raytree_init(raytree *t);
void raytree_free(raytree *t);

/* The record program; user is the raytree. */
void raytree_record(rt_context *ctx, const rt_ray_record *rec, void *user);

/* Links the records into a tree and numbers them. Returns 0, or -1 out of memory or when
   the records do not form a tree (which rt.h's order rules out). */
int raytree_link(raytree *t);

/* The number of rays of a type (rt_ray_type). */
size_t raytree_count(const raytree *t, rt_ray_type type);

/* Write to an open file; return 0, or -1 on a write error. */
int raytree_write_json(const raytree *t, const raytree_info *info, FILE *f);
int raytree_write_svg(const raytree *t, const raytree_info *info, FILE *f);
/* A page with info->image (as an embedded PNG), the pixel marked, and the SVG beside it. */
int raytree_write_html(const raytree *t, const raytree_info *info, FILE *f);

#endif
