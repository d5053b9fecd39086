/* raytree.c - the ray tree of one image sample: recording, linking, JSON and SVG.
   See raytree.h. */
#include "raytree.h"

#include <math.h>
#include <stdlib.h>
#include <string.h>

static const char *const type_name[RT_RAY_TYPES] = {"primary", "reflected", "transmitted", "shadow"};
static const char *const type_colour[RT_RAY_TYPES] = {"#222222", "#d62728", "#1f77b4", "#d99a00"};

void raytree_init(raytree *t) { memset(t, 0, sizeof *t); }

void raytree_free(raytree *t)
{
    free(t->rays);
    free(t->order);
    memset(t, 0, sizeof *t);
}

void raytree_record(rt_context *ctx, const rt_ray_record *rec, void *user)
{
    raytree *t = (raytree *)user;
    raytree_ray *r;
    (void)ctx;
    if (t->count == t->cap) {
        size_t cap = t->cap ? 2 * t->cap : 64;
        raytree_ray *p = (raytree_ray *)realloc(t->rays, cap * sizeof *p);
        if (!p) { t->out_of_memory = 1; return; }
        t->rays = p;
        t->cap = cap;
    }
    r = &t->rays[t->count++];
    memset(r, 0, sizeof *r);
    r->type = rec->type;
    r->depth = rec->depth;
    r->continued = rec->type != RT_RAY_SHADOW && rec->path && rec->path->continued;
    r->org = rec->ray->org;
    r->dir = rec->ray->dir;
    r->tmax = rec->ray->tmax;
    r->weight = rec->path ? rec->path->weight : 1;
    r->color = rec->color;
    r->object = r->material = -1;
    if (rec->hit) {
        r->hit = 1;
        r->end = rec->hit->p;
        r->normal = rec->hit->n;
        r->t = rec->hit->t;
        r->object = rec->hit->object;
        r->material = rec->hit->material;
    }
}

size_t raytree_count(const raytree *t, rt_ray_type type)
{
    size_t i, n = 0;
    for (i = 0; i < t->count; i++) n += t->rays[i].type == type;
    return n;
}

static void add_child(raytree *t, int parent, int child)
{
    raytree_ray *p = &t->rays[parent];
    t->rays[child].parent = parent;
    t->rays[child].next_sibling = -1;
    if (p->first_child < 0) p->first_child = child;
    else {
        int k = p->first_child;
        while (t->rays[k].next_sibling >= 0) k = t->rays[k].next_sibling;
        t->rays[k].next_sibling = child;
    }
}

int raytree_link(raytree *t)
{
    size_t n = t->count, i;
    int *pending, *last, maxd = 0, np = 0, next = 0, k;
    if (t->out_of_memory) return -1;
    free(t->order);
    t->order = NULL;
    if (n == 0) return 0;
    if (n > 0x7fffffff) return -1;
    for (i = 0; i < n; i++) {
        if (t->rays[i].depth < 1) return -1;
        if (t->rays[i].depth > maxd) maxd = t->rays[i].depth;
        t->rays[i].parent = t->rays[i].first_child = t->rays[i].next_sibling = -1;
        t->rays[i].segment = 0;
    }
    pending = (int *)malloc(n * sizeof *pending);
    last = (int *)malloc(((size_t)maxd + 2) * sizeof *last);
    t->order = (int *)malloc(n * sizeof *t->order);
    if (!pending || !last || !t->order) goto fail;
    for (k = 0; k <= maxd + 1; k++) last[k] = -1;
    for (i = 0; i < n; i++) {
        raytree_ray *r = &t->rays[i];
        int d = r->depth, j = np, c;
        while (j > 0 && t->rays[pending[j - 1]].depth == d + 1) j--;
        for (c = j; c < np; c++) add_child(t, (int)i, pending[c]);
        np = j;
        if (np > 0 && t->rays[pending[np - 1]].depth > d) goto fail;   /* an orphan */
        if (r->continued) {
            if (last[d] < 0) goto fail;
            add_child(t, last[d], (int)i);
        } else {
            pending[np++] = (int)i;
        }
        last[d] = (int)i;
    }
    /* what is left are the roots (one primary ray), numbered in pre-order */
    for (k = 0; k < np; k++) {
        int root = pending[k], cur = root;
        for (;;) {
            t->rays[cur].id = next;
            t->order[next++] = cur;
            if (t->rays[cur].first_child >= 0) { cur = t->rays[cur].first_child; continue; }
            while (cur != root && t->rays[cur].next_sibling < 0) cur = t->rays[cur].parent;
            if (cur == root) break;
            cur = t->rays[cur].next_sibling;
        }
    }
    if ((size_t)next != n) goto fail;
    /* a shadow ray's segments are consecutive siblings: the one before met a transparent
       occluder and let light pass, and they go the same way */
    for (i = 0; i < n; i++) {
        int c = t->rays[i].first_child, prev = -1;
        for (; c >= 0; prev = c, c = t->rays[c].next_sibling) {
            const raytree_ray *a = prev >= 0 ? &t->rays[prev] : NULL, *b = &t->rays[c];
            if (a && a->type == RT_RAY_SHADOW && b->type == RT_RAY_SHADOW && a->hit &&
                (a->color.r != 0 || a->color.g != 0 || a->color.b != 0) && a->dir.x == b->dir.x &&
                a->dir.y == b->dir.y && a->dir.z == b->dir.z)
                t->rays[c].segment = a->segment + 1;
        }
    }
    free(pending);
    free(last);
    return 0;
fail:
    free(pending);
    free(last);
    free(t->order);
    t->order = NULL;
    return -1;
}

/* ---- JSON ---- */
static void json_num(FILE *f, double v)
{
    if (isfinite(v)) fprintf(f, "%.17g", v);
    else fputs("null", f);
}

static void json_float(FILE *f, float v)
{
    if (isfinite(v)) fprintf(f, "%.9g", (double)v);
    else fputs("null", f);
}

static void json_vec(FILE *f, rt_vec3 v)
{
    fputc('[', f); json_num(f, v.x); fputs(", ", f); json_num(f, v.y); fputs(", ", f); json_num(f, v.z); fputc(']', f);
}

static void json_color(FILE *f, rt_color c)
{
    fputc('[', f); json_float(f, c.r); fputs(", ", f); json_float(f, c.g); fputs(", ", f); json_float(f, c.b); fputc(']', f);
}

static void json_string(FILE *f, const char *s)
{
    fputc('"', f);
    for (; *s; s++) {
        unsigned char c = (unsigned char)*s;
        if (c == '"' || c == '\\') fprintf(f, "\\%c", c);
        else if (c < 0x20) fprintf(f, "\\u%04x", c);
        else fputc(c, f);
    }
    fputc('"', f);
}

static const char *camera_name(rt_camera_type t)
{
    static const char *const names[] = {"perspective", "orthographic", "fisheye", "ultra_wide_angle", "omnimax",
                                        "panoramic", "spherical", "cylinder 1", "cylinder 2", "cylinder 3",
                                        "cylinder 4"};
    return (unsigned)t < sizeof names / sizeof *names ? names[t] : "unknown";
}

static rt_vec3 v_add(rt_vec3 a, rt_vec3 b) { return rt_vec(a.x + b.x, a.y + b.y, a.z + b.z); }
static rt_vec3 v_sub(rt_vec3 a, rt_vec3 b) { return rt_vec(a.x - b.x, a.y - b.y, a.z - b.z); }
static rt_vec3 v_mul(rt_vec3 a, double s) { return rt_vec((rt_real)(a.x * s), (rt_real)(a.y * s), (rt_real)(a.z * s)); }
static double v_dot(rt_vec3 a, rt_vec3 b) { return (double)a.x * b.x + (double)a.y * b.y + (double)a.z * b.z; }

/* Where a shadow segment that reached the light ends: at its tmax. */
static rt_vec3 light_end(const raytree_ray *r) { return v_add(r->org, v_mul(r->dir, r->tmax)); }

int raytree_write_json(const raytree *t, const raytree_info *in, FILE *f)
{
    size_t i;
    int type;
    const rt_camera *cam = in->camera;
    fputs("{\n  \"format\": \"rt ray tree\",\n  \"version\": 1,\n  \"scene\": ", f);
    json_string(f, in->scene ? in->scene : "");
    fprintf(f, ",\n  \"pixel\": [%d, %d],\n  \"sample\": [%.17g, %.17g],\n  \"image\": [%d, %d],\n",
            in->x, in->y, in->x + 0.5, in->y + 0.5, in->width, in->height);
    fprintf(f, "  \"camera_ray\": %s,\n  \"color\": ", in->has_ray ? "true" : "false");
    json_color(f, in->color);
    fputs(",\n  \"file_color\": ", f);
    json_color(f, in->file_color);
    fprintf(f, ",\n  \"camera\": {\"type\": \"%s\", \"location\": ", camera_name(cam->type));
    json_vec(f, cam->location);
    fputs(", \"direction\": ", f); json_vec(f, cam->direction);
    fputs(", \"up\": ", f); json_vec(f, cam->up);
    fputs(", \"right\": ", f); json_vec(f, cam->right);
    fprintf(f, ", \"angle\": %.17g},\n", cam->angle);
    fprintf(f, "  \"max_trace_level\": %d,\n  \"adc_bailout\": %.9g,\n", in->max_trace_level, in->adc_bailout);
    fprintf(f, "  \"counts\": {\"rays\": %lu", (unsigned long)t->count);
    for (type = 0; type < RT_RAY_TYPES; type++)
        fprintf(f, ", \"%s\": %lu", type_name[type], (unsigned long)raytree_count(t, (rt_ray_type)type));
    fputs("},\n  \"rays\": [", f);
    for (i = 0; i < t->count; i++) {
        const raytree_ray *r = &t->rays[t->order[i]];
        int c, first = 1;
        fprintf(f, "%s\n    {\"id\": %d, \"parent\": ", i ? "," : "", r->id);
        if (r->parent >= 0) fprintf(f, "%d", t->rays[r->parent].id);
        else fputs("null", f);
        fputs(", \"children\": [", f);
        for (c = r->first_child; c >= 0; c = t->rays[c].next_sibling, first = 0)
            fprintf(f, "%s%d", first ? "" : ", ", t->rays[c].id);
        fprintf(f, "], \"type\": \"%s\", \"depth\": %d, \"continued\": %s, \"segment\": %d,\n     \"origin\": ",
                type_name[r->type], r->depth, r->continued ? "true" : "false", r->segment);
        json_vec(f, r->org);
        fputs(", \"direction\": ", f);
        json_vec(f, r->dir);
        fputs(",\n     \"end\": ", f);
        if (r->hit) json_vec(f, r->end);
        else if (r->type == RT_RAY_SHADOW) json_vec(f, light_end(r));
        else fputs("null", f);
        fprintf(f, ", \"miss\": %s, \"to_light\": %s, \"t\": ", !r->hit && r->type != RT_RAY_SHADOW ? "true" : "false",
                !r->hit && r->type == RT_RAY_SHADOW ? "true" : "false");
        if (r->hit) json_num(f, r->t);
        else if (r->type == RT_RAY_SHADOW) json_num(f, r->tmax);
        else fputs("null", f);
        fputs(",\n     \"object\": ", f);
        if (r->hit) fprintf(f, "%d, \"material\": %d, \"normal\": ", r->object, r->material);
        else fputs("null, \"material\": null, \"normal\": ", f);
        if (r->hit) json_vec(f, r->normal);
        else fputs("null", f);
        fputs(", \"weight\": ", f);
        json_float(f, r->weight);
        fputs(", \"color\": ", f);
        json_color(f, r->color);
        fputc('}', f);
    }
    fputs(t->count ? "\n  ]\n}\n" : "]\n}\n", f);
    return ferror(f) ? -1 : 0;
}

/* ---- SVG ---- */
typedef struct pt2 { double x, y; } pt2;

typedef struct view {
    double minx, miny, maxx, maxy;     /* bounds of what is drawn, in the view's units */
    double ox, oy, w, h, scale;        /* the panel on the page */
    int flip;                          /* y up in the view's units */
} view;

static void bound(view *v, pt2 p)
{
    if (!isfinite(p.x) || !isfinite(p.y)) return;
    if (p.x < v->minx) v->minx = p.x;
    if (p.x > v->maxx) v->maxx = p.x;
    if (p.y < v->miny) v->miny = p.y;
    if (p.y > v->maxy) v->maxy = p.y;
}

static void fit(view *v, double ox, double oy, double w, double h)
{
    double bw, bh, pad;
    if (!(v->maxx >= v->minx)) { v->minx = -1; v->maxx = 1; }
    if (!(v->maxy >= v->miny)) { v->miny = -1; v->maxy = 1; }
    bw = v->maxx - v->minx; bh = v->maxy - v->miny;
    if (bw < 1e-12 * (fabs(v->minx) + 1)) { v->minx -= 0.5; v->maxx += 0.5; bw = 1; }
    if (bh < 1e-12 * (fabs(v->miny) + 1)) { v->miny -= 0.5; v->maxy += 0.5; bh = 1; }
    pad = 0.06 * (bw > bh ? bw : bh);
    v->minx -= pad; v->maxx += pad; v->miny -= pad; v->maxy += pad;
    bw = v->maxx - v->minx; bh = v->maxy - v->miny;
    v->scale = w / bw < h / bh ? w / bw : h / bh;
    /* centred in the panel */
    v->ox = ox + (w - bw * v->scale) / 2;
    v->oy = oy + (h - bh * v->scale) / 2;
    v->w = w; v->h = h;
}

static pt2 place(const view *v, pt2 p)
{
    pt2 q;
    q.x = v->ox + (p.x - v->minx) * v->scale;
    q.y = v->flip ? v->oy + (v->maxy - p.y) * v->scale : v->oy + (p.y - v->miny) * v->scale;
    return q;
}

/* The image plane: camera space a * direction + b * right + c * up = p - location. */
typedef struct proj {
    rt_vec3 loc, D, R, U;
    double inv[3][3];
    int ortho, ok;
    int width, height;
    /* side view axes */
    rt_vec3 dn, un;
} proj;

static void proj_init(proj *P, const rt_camera *cam, int width, int height)
{
    double m[3][3], det;
    int i, j;
    rt_vec3 cols[3];
    double ld, lu;
    memset(P, 0, sizeof *P);
    P->loc = cam->location; P->D = cam->direction; P->R = cam->right; P->U = cam->up;
    P->ortho = cam->type == RT_CAMERA_ORTHOGRAPHIC;
    P->width = width; P->height = height;
    cols[0] = P->D; cols[1] = P->R; cols[2] = P->U;
    for (j = 0; j < 3; j++) { m[0][j] = cols[j].x; m[1][j] = cols[j].y; m[2][j] = cols[j].z; }
    det = m[0][0] * (m[1][1] * m[2][2] - m[1][2] * m[2][1]) - m[0][1] * (m[1][0] * m[2][2] - m[1][2] * m[2][0]) +
          m[0][2] * (m[1][0] * m[2][1] - m[1][1] * m[2][0]);
    P->ok = isfinite(det) && det != 0;
    if (P->ok) {
        for (i = 0; i < 3; i++)
            for (j = 0; j < 3; j++) {
                int i1 = (j + 1) % 3, i2 = (j + 2) % 3, j1 = (i + 1) % 3, j2 = (i + 2) % 3;
                P->inv[i][j] = (m[i1][j1] * m[i2][j2] - m[i1][j2] * m[i2][j1]) / det;
            }
    }
    ld = sqrt(v_dot(P->D, P->D));
    P->dn = ld > 0 ? v_mul(P->D, 1 / ld) : rt_vec(0, 0, 1);
    P->un = v_sub(P->U, v_mul(P->dn, v_dot(P->U, P->dn)));
    lu = sqrt(v_dot(P->un, P->un));
    if (!(lu > 1e-12)) {
        P->un = v_sub(rt_vec(0, 1, 0), v_mul(P->dn, P->dn.y));
        lu = sqrt(v_dot(P->un, P->un));
        if (!(lu > 1e-12)) { P->un = v_sub(rt_vec(1, 0, 0), v_mul(P->dn, P->dn.x)); lu = sqrt(v_dot(P->un, P->un)); }
    }
    P->un = v_mul(P->un, 1 / lu);
}

static void cam_coords(const proj *P, rt_vec3 p, double abc[3])
{
    rt_vec3 v = v_sub(p, P->loc);
    int i;
    for (i = 0; i < 3; i++) abc[i] = P->inv[i][0] * v.x + P->inv[i][1] * v.y + P->inv[i][2] * v.z;
}

/* camera coordinates to image pixels (y down) */
static pt2 to_pixels(const proj *P, const double abc[3])
{
    pt2 q;
    double u = P->ortho ? abc[1] : abc[1] / abc[0], w = P->ortho ? abc[2] : abc[2] / abc[0];
    q.x = (u + 0.5) * P->width;
    q.y = (0.5 - w) * P->height;
    return q;
}

/* A 3-D segment on the image plane, clipped to the front of the camera; 0 if nothing is left. */
static int project_segment(const proj *P, rt_vec3 a, rt_vec3 b, pt2 *pa, pt2 *pb)
{
    double ca[3], cb[3], nearz;
    int i;
    if (!P->ok) return 0;
    cam_coords(P, a, ca);
    cam_coords(P, b, cb);
    if (!P->ortho) {
        nearz = 1e-6 * (fabs(ca[0]) > fabs(cb[0]) ? fabs(ca[0]) : fabs(cb[0]));
        if (nearz < 1e-12) nearz = 1e-12;
        if (ca[0] < nearz && cb[0] < nearz) return 0;
        if (ca[0] < nearz || cb[0] < nearz) {
            double s = (nearz - ca[0]) / (cb[0] - ca[0]);
            double *lo = ca[0] < nearz ? ca : cb;
            double m[3];
            for (i = 0; i < 3; i++) m[i] = ca[i] + s * (cb[i] - ca[i]);
            m[0] = nearz;
            for (i = 0; i < 3; i++) lo[i] = m[i];
        }
    }
    *pa = to_pixels(P, ca);
    *pb = to_pixels(P, cb);
    return isfinite(pa->x) && isfinite(pa->y) && isfinite(pb->x) && isfinite(pb->y);
}

static pt2 side(const proj *P, rt_vec3 p)
{
    pt2 q;
    rt_vec3 v = v_sub(p, P->loc);
    q.x = v_dot(v, P->dn);
    q.y = v_dot(v, P->un);
    return q;
}

static void svg_text(FILE *f, const char *s)
{
    for (; *s; s++) {
        if (*s == '&') fputs("&amp;", f);
        else if (*s == '<') fputs("&lt;", f);
        else if (*s == '>') fputs("&gt;", f);
        else if (*s == '"') fputs("&quot;", f);
        else if ((unsigned char)*s >= 0x20) fputc(*s, f);
    }
}

static int srgb8(float v)
{
    double x = v > 0 ? v : 0;
    if (x > 1) x = 1;
    x = x <= 0.0031308 ? 12.92 * x : 1.055 * pow(x, 1 / 2.4) - 0.055;
    return (int)floor(x * 255 + 0.5);
}

/* the ends of ray r as drawn: a miss is drawn miss_len long */
static void ray_ends(const raytree_ray *r, double miss_len, rt_vec3 *a, rt_vec3 *b)
{
    *a = r->org;
    if (r->hit) *b = r->end;
    else if (r->type == RT_RAY_SHADOW) *b = light_end(r);
    else *b = v_add(r->org, v_mul(r->dir, miss_len));
}

static void svg_ray(FILE *f, const raytree *t, const raytree_ray *r, pt2 a, pt2 b, const char *panel)
{
    int miss = !r->hit && r->type != RT_RAY_SHADOW;
    fprintf(f, "<line class=\"ray %s %s\" data-ray=\"%d\" x1=\"%.2f\" y1=\"%.2f\" x2=\"%.2f\" y2=\"%.2f\" "
               "stroke=\"%s\" stroke-width=\"%s\"%s",
            panel, type_name[r->type], r->id, a.x, a.y, b.x, b.y, type_colour[r->type], r->type == RT_RAY_PRIMARY ? "2" : "1.5",
            r->type == RT_RAY_SHADOW ? " stroke-dasharray=\"5,3\"" : "");
    if (miss) fprintf(f, " marker-end=\"url(#arrow-%s)\"", type_name[r->type]);
    fprintf(f, "><title>ray %d (%s%s), depth %d, parent %d, weight %.4g, colour %.4g %.4g %.4g%s</title></line>\n",
            r->id, type_name[r->type], r->continued ? ", see-through" : "", r->depth,
            r->parent >= 0 ? t->rays[r->parent].id : -1, (double)r->weight, (double)r->color.r,
            (double)r->color.g, (double)r->color.b,
            r->hit ? (r->type == RT_RAY_SHADOW ? ", meets an occluder" : "") :
                     (r->type == RT_RAY_SHADOW ? ", reaches the light" : ", miss"));
}

static void svg_end(FILE *f, const raytree_ray *r, pt2 b)
{
    if (r->hit) {
        fprintf(f, "<circle cx=\"%.2f\" cy=\"%.2f\" r=\"3\" fill=\"%s\"/>", b.x, b.y, type_colour[r->type]);
        fprintf(f, "<text x=\"%.2f\" y=\"%.2f\" font-size=\"10\" fill=\"#444\">%d</text>\n", b.x + 4, b.y - 4, r->object);
    } else if (r->type == RT_RAY_SHADOW) {
        fprintf(f, "<circle cx=\"%.2f\" cy=\"%.2f\" r=\"5\" fill=\"#ffe680\" stroke=\"%s\"/>\n", b.x, b.y,
                type_colour[RT_RAY_SHADOW]);
    }
}

static void panel_frame(FILE *f, const char *id, double x, double y, double w, double h, const char *title)
{
    fprintf(f, "<rect x=\"%.1f\" y=\"%.1f\" width=\"%.1f\" height=\"%.1f\" fill=\"#fafafa\" stroke=\"#999\"/>\n", x, y, w, h);
    fprintf(f, "<text x=\"%.1f\" y=\"%.1f\" font-size=\"13\">%s</text>\n", x, y - 6, title);
    fprintf(f, "<clipPath id=\"%s\"><rect x=\"%.1f\" y=\"%.1f\" width=\"%.1f\" height=\"%.1f\"/></clipPath>\n",
            id, x, y, w, h);
}

/* ---- (c) the tree, as the lecture figure draws it ---- */

/* A node's label: E for the primary ray, R, T, S and the depth of the hit that spawned it
   for the others (R1 is the reflection at the first hit), and a prime for each see-through
   continuation of the ray it continues (E', E''). */
static void node_label(const raytree *t, const raytree_ray *r, char *buf, size_t size)
{
    static const char letter[RT_RAY_TYPES] = {'E', 'R', 'T', 'S'};
    int primes = 0;
    while (r->continued && r->parent >= 0) { primes++; r = &t->rays[r->parent]; }
    if (r->type == RT_RAY_PRIMARY) snprintf(buf, size, "E");
    else snprintf(buf, size, "%c%d", letter[r->type], r->depth - 1);
    if (primes > 3) snprintf(buf + strlen(buf), size - strlen(buf), "\xe2\x80\xb2\xc3\x97%d", primes);
    else
        while (primes-- > 0) snprintf(buf + strlen(buf), size - strlen(buf), "\xe2\x80\xb2");
}

/* The tidy tree (Reingold and Tilford's idea, without their threads): a subtree is laid out
   before its parent; the parent's children are placed left to right, each as far left as its
   subtree's left contour allows against the right contour of the ones before it, one slot
   apart on every level they share, and the parent is centred over its first and last child.
   Two nodes of a level are therefore at least a slot apart: with a node narrower than a slot
   nothing overlaps, however deep or wide the tree, while small subtrees tuck under the
   overhang of big ones. It costs the tree's size times its depth. */
typedef struct tree_layout {
    double *x;                     /* by id: the slot (0, 1, ... or between) */
    int *level;                    /* by id: edges from the root */
    int slots, levels;
} tree_layout;

typedef struct layout_work {
    const int *par, *size, *level;
    double *off, *rel, *lo, *hi, *acc;
} layout_work;

/* Places the subtrees kids[0..nk) side by side: off[kid] becomes the kid's place relative to
   the middle of the first and the last. Each kid's subtree is laid out already. */
static void place_siblings(layout_work *w, const int *kids, int nk)
{
    int k, reach = 0;              /* acc[0..reach): the right contour so far, by level */
    double mid;
    for (k = 0; k < nk; k++) {
        int c = kids[k], d, h = 0, l;
        double shift = 0;
        for (d = c; d < c + w->size[c]; d++) {   /* the subtree's contours, relative to c */
            w->rel[d] = d == c ? 0 : w->rel[w->par[d]] + w->off[d];
            l = w->level[d] - w->level[c];
            if (l == h) { w->lo[l] = w->hi[l] = w->rel[d]; h++; }
            else {
                if (w->rel[d] < w->lo[l]) w->lo[l] = w->rel[d];
                if (w->rel[d] > w->hi[l]) w->hi[l] = w->rel[d];
            }
        }
        if (k > 0) {
            shift = -1e300;
            for (l = 0; l < h && l < reach; l++)
                if (w->acc[l] - w->lo[l] + 1 > shift) shift = w->acc[l] - w->lo[l] + 1;
        }
        w->off[c] = shift;
        for (l = 0; l < h; l++)
            if (l >= reach || shift + w->hi[l] > w->acc[l]) w->acc[l] = shift + w->hi[l];
        if (h > reach) reach = h;
    }
    mid = nk ? (w->off[kids[0]] + w->off[kids[nk - 1]]) / 2 : 0;
    for (k = 0; k < nk; k++) w->off[kids[k]] -= mid;
}

static int layout_tree(const raytree *t, tree_layout *L)
{
    size_t n = t->count, m = n ? n : 1;
    int i, nk, *par, *size, *kids;
    double lo_x = 0, hi_x = 0;
    layout_work w;
    L->slots = L->levels = 0;
    L->x = (double *)malloc(m * sizeof *L->x);
    L->level = (int *)malloc(m * sizeof *L->level);
    par = (int *)malloc(m * sizeof *par);
    size = (int *)malloc(m * sizeof *size);
    kids = (int *)calloc(m, sizeof *kids);
    w.off = (double *)malloc(m * sizeof *w.off);
    w.rel = (double *)malloc(m * sizeof *w.rel);
    /* a subtree is no deeper than the tree: levels + 1 entries for each contour */
    w.lo = (double *)malloc((m + 1) * sizeof *w.lo);
    w.hi = (double *)malloc((m + 1) * sizeof *w.hi);
    w.acc = (double *)malloc((m + 1) * sizeof *w.acc);
    if (!L->x || !L->level || !par || !size || !kids || !w.off || !w.rel || !w.lo || !w.hi || !w.acc) {
        free(L->x); free(L->level); L->x = NULL; L->level = NULL;
        free(par); free(size); free(kids); free(w.off); free(w.rel); free(w.lo); free(w.hi); free(w.acc);
        return -1;
    }
    w.par = par; w.size = size; w.level = L->level;
    for (i = 0; i < (int)n; i++) {     /* pre-order: a parent before its children */
        const raytree_ray *r = &t->rays[t->order[i]];
        par[i] = r->parent >= 0 ? t->rays[r->parent].id : -1;
        L->level[i] = par[i] >= 0 ? L->level[par[i]] + 1 : 0;
        if (L->level[i] + 1 > L->levels) L->levels = L->level[i] + 1;
        size[i] = 1;
        w.off[i] = 0;
    }
    for (i = (int)n - 1; i > 0; i--)
        if (par[i] >= 0) size[par[i]] += size[i];
    for (i = (int)n - 1; i >= 0; i--) {  /* children before their parents */
        int c;
        for (nk = 0, c = t->rays[t->order[i]].first_child; c >= 0; c = t->rays[c].next_sibling) kids[nk++] = t->rays[c].id;
        place_siblings(&w, kids, nk);
    }
    for (nk = 0, i = 0; i < (int)n; i++)  /* the roots (one, the primary ray) side by side too */
        if (par[i] < 0) kids[nk++] = i;
    place_siblings(&w, kids, nk);
    for (i = 0; i < (int)n; i++) {
        L->x[i] = par[i] >= 0 ? L->x[par[i]] + w.off[i] : w.off[i];
        if (i == 0 || L->x[i] < lo_x) lo_x = L->x[i];
        if (i == 0 || L->x[i] > hi_x) hi_x = L->x[i];
    }
    for (i = 0; i < (int)n; i++) L->x[i] -= lo_x;
    L->slots = n ? (int)ceil(hi_x - lo_x) + 1 : 0;
    free(par); free(size); free(kids); free(w.off); free(w.rel); free(w.lo); free(w.hi); free(w.acc);
    return 0;
}

enum { NODE_W = 70, NODE_H = 50, SLOT_W = 80, LEVEL_H = 86, TREE_PAD = 14 };

static void rgb8(const raytree_info *in, rt_color c, int out[3])
{
    float v[3];
    int k;
    v[0] = c.r; v[1] = c.g; v[2] = c.b;
    if (in->to_linear) in->to_linear(in->to_linear_user, v, 1);
    for (k = 0; k < 3; k++) out[k] = srgb8(v[k]);
}

static void node_box(const tree_layout *L, int id, double ox, double oy, double *x, double *y)
{
    *x = ox + TREE_PAD + L->x[id] * SLOT_W + (SLOT_W - NODE_W) / 2.0;
    *y = oy + TREE_PAD + L->level[id] * (double)LEVEL_H;
}

static void tree_panel(FILE *f, const raytree *t, const raytree_info *in, const tree_layout *L, double ox, double oy)
{
    size_t i;
    fputs("<g id=\"tree\">\n", f);
    if (t->count == 0)
        fprintf(f, "<text x=\"%.1f\" y=\"%.1f\" font-size=\"12\">no rays: the camera has no ray here</text>\n",
                ox + TREE_PAD, oy + TREE_PAD + 12);
    for (i = 1; i < t->count; i++) {   /* the edges first, under the nodes */
        const raytree_ray *r = &t->rays[t->order[i]];
        int p = t->rays[r->parent].id;
        double px, py, cx, cy;
        node_box(L, p, ox, oy, &px, &py);
        node_box(L, (int)i, ox, oy, &cx, &cy);
        fprintf(f, "<line class=\"edge\" data-parent=\"%d\" data-child=\"%d\" x1=\"%.2f\" y1=\"%.2f\" x2=\"%.2f\" "
                   "y2=\"%.2f\" stroke=\"%s\" stroke-width=\"1.5\"%s/>\n",
                p, (int)i, px + NODE_W / 2.0, py + NODE_H, cx + NODE_W / 2.0, cy, type_colour[r->type],
                r->type == RT_RAY_SHADOW ? " stroke-dasharray=\"5,3\"" : "");
    }
    for (i = 0; i < t->count; i++) {
        const raytree_ray *r = &t->rays[t->order[i]];
        char label[64], what[64];
        int c[3];
        double x, y;
        node_label(t, r, label, sizeof label);
        node_box(L, (int)i, ox, oy, &x, &y);
        rgb8(in, r->color, c);
        if (r->hit) snprintf(what, sizeof what, "object %d", r->object);
        else snprintf(what, sizeof what, "%s", r->type == RT_RAY_SHADOW ? "to the light" : "miss");
        fprintf(f, "<g class=\"node %s\" data-ray=\"%d\" data-parent=\"%d\">", type_name[r->type], (int)i,
                r->parent >= 0 ? t->rays[r->parent].id : -1);
        fprintf(f, "<title>ray %d: %s%s, depth %d, %s%s, weight %.4g, returned %.4g %.4g %.4g</title>", (int)i,
                type_name[r->type], r->continued ? " (see-through)" : "", r->depth,
                r->hit && r->type == RT_RAY_SHADOW ? "meets " : "", what, (double)r->weight, (double)r->color.r,
                (double)r->color.g, (double)r->color.b);
        fprintf(f, "<rect x=\"%.2f\" y=\"%.2f\" width=\"%d\" height=\"%d\" rx=\"5\" fill=\"#fff\" stroke=\"%s\" "
                   "stroke-width=\"1.5\"%s/>",
                x, y, NODE_W, NODE_H, type_colour[r->type], r->type == RT_RAY_SHADOW ? " stroke-dasharray=\"5,3\"" : "");
        fprintf(f, "<rect class=\"swatch\" x=\"%.2f\" y=\"%.2f\" width=\"18\" height=\"18\" fill=\"rgb(%d,%d,%d)\" "
                   "stroke=\"#000\" stroke-width=\"0.5\"/>",
                x + NODE_W - 23, y + 5, c[0], c[1], c[2]);
        fprintf(f, "<text class=\"label\" x=\"%.2f\" y=\"%.2f\" font-size=\"14\" font-weight=\"bold\" fill=\"%s\">%s</text>",
                x + 6, y + 18, type_colour[r->type], label);
        if (r->hit) fprintf(f, "<text x=\"%.2f\" y=\"%.2f\" font-size=\"10\">obj %d</text>", x + 6, y + 32, r->object);
        else fprintf(f, "<text x=\"%.2f\" y=\"%.2f\" font-size=\"10\" fill=\"#666\">%s</text>", x + 6, y + 32,
                     r->type == RT_RAY_SHADOW ? "light" : "miss");
        fprintf(f, "<text x=\"%.2f\" y=\"%.2f\" font-size=\"10\">w %.3g</text></g>\n", x + 6, y + 44, (double)r->weight);
    }
    fputs("</g>\n", f);
}

static int svg_document(const raytree *t, const raytree_info *in, FILE *f, int standalone)
{
    const double PW = 450, PH = 450, TOP = 118, LEFT = 20, GAP = 30, TREE_TOP = TOP + PH + 50;
    double W = LEFT * 2 + PW * 2 + GAP, H, TW, TH;
    tree_layout L;
    proj P;
    view va, vb;
    double lo[3] = {1e300, 1e300, 1e300}, hi[3] = {-1e300, -1e300, -1e300}, miss_len, lim;
    size_t i;
    int k, type;
    pt2 q, pix;
    if (layout_tree(t, &L) != 0) return -1;
    TW = 2 * TREE_PAD + (L.slots ? L.slots : 4) * (double)SLOT_W;
    TH = 2 * TREE_PAD + (L.levels ? L.levels : 1) * (double)LEVEL_H - (LEVEL_H - NODE_H);
    if (TW < W - 2 * LEFT) TW = W - 2 * LEFT;
    if (TW + 2 * LEFT > W) W = TW + 2 * LEFT;
    H = TREE_TOP + TH + 20;
    proj_init(&P, in->camera, in->width, in->height);
    /* the length of a miss: a third of the size of everything else */
    for (i = 0; i <= t->count; i++) {
        rt_vec3 p[2];
        int j, np = 1;
        if (i == t->count) p[0] = P.loc;
        else {
            const raytree_ray *r = &t->rays[i];
            p[0] = r->org;
            if (r->hit) p[np++] = r->end;
            else if (r->type == RT_RAY_SHADOW) p[np++] = light_end(r);
        }
        for (j = 0; j < np; j++) {
            double c[3];
            c[0] = p[j].x; c[1] = p[j].y; c[2] = p[j].z;
            for (k = 0; k < 3; k++)
                if (isfinite(c[k])) { if (c[k] < lo[k]) lo[k] = c[k]; if (c[k] > hi[k]) hi[k] = c[k]; }
        }
    }
    miss_len = sqrt((hi[0] - lo[0]) * (hi[0] - lo[0]) + (hi[1] - lo[1]) * (hi[1] - lo[1]) +
                    (hi[2] - lo[2]) * (hi[2] - lo[2])) / 3;
    if (!(miss_len > 0) || !isfinite(miss_len)) miss_len = 1;

    /* fit both views to the points */
    va.minx = va.miny = vb.minx = vb.miny = 1e300;
    va.maxx = va.maxy = vb.maxx = vb.maxy = -1e300;
    va.flip = 0; vb.flip = 1;
    q.x = 0; q.y = 0; bound(&va, q);
    q.x = in->width; q.y = in->height; bound(&va, q);
    bound(&vb, side(&P, P.loc));
    for (i = 0; i < t->count; i++) {
        const raytree_ray *r = &t->rays[i];
        rt_vec3 a, b;
        pt2 pa, pb;
        ray_ends(r, miss_len, &a, &b);
        if (project_segment(&P, a, b, &pa, &pb)) { bound(&va, pa); bound(&va, pb); }
        bound(&vb, side(&P, a));
        bound(&vb, side(&P, b));
    }
    /* the image plane: far-off projections (near the camera's plane) are clipped, not fitted */
    lim = 1.0 * (in->width > in->height ? in->width : in->height);
    if (va.minx < -lim) va.minx = -lim;
    if (va.miny < -lim) va.miny = -lim;
    if (va.maxx > in->width + lim) va.maxx = in->width + lim;
    if (va.maxy > in->height + lim) va.maxy = in->height + lim;
    fit(&va, LEFT, TOP, PW, PH);
    fit(&vb, LEFT + PW + GAP, TOP, PW, PH);

    if (standalone) fputs("<?xml version=\"1.0\" encoding=\"UTF-8\"?>\n", f);
    fprintf(f, "<svg xmlns=\"http://www.w3.org/2000/svg\" width=\"%.0f\" height=\"%.0f\" viewBox=\"0 0 %.0f %.0f\" "
               "font-family=\"sans-serif\">\n", W, H, W, H);
    fputs("<defs>\n", f);
    for (type = 0; type < RT_RAY_SHADOW; type++)
        fprintf(f, "<marker id=\"arrow-%s\" viewBox=\"0 0 10 10\" refX=\"9\" refY=\"5\" markerWidth=\"7\" "
                   "markerHeight=\"7\" orient=\"auto\"><path d=\"M0,0 L10,5 L0,10 z\" fill=\"%s\"/></marker>\n",
                type_name[type], type_colour[type]);
    fputs("</defs>\n<rect width=\"100%\" height=\"100%\" fill=\"white\"/>\n", f);
    /* header: title, the pixel's colour, the legend */
    fprintf(f, "<text x=\"%.0f\" y=\"24\" font-size=\"16\">ray tree of pixel (%d, %d) of ", LEFT, in->x, in->y);
    svg_text(f, in->scene ? in->scene : "");
    fprintf(f, " (%d x %d): %lu rays</text>\n", in->width, in->height, (unsigned long)t->count);
    fprintf(f, "<rect x=\"%.0f\" y=\"38\" width=\"44\" height=\"44\" fill=\"rgb(%d,%d,%d)\" stroke=\"#000\"/>\n", LEFT,
            srgb8(in->file_color.r), srgb8(in->file_color.g), srgb8(in->file_color.b));
    fprintf(f, "<text x=\"%.0f\" y=\"56\" font-size=\"12\">pixel colour %.4g %.4g %.4g</text>\n", LEFT + 54,
            (double)in->file_color.r, (double)in->file_color.g, (double)in->file_color.b);
    fprintf(f, "<text x=\"%.0f\" y=\"74\" font-size=\"12\">(linear; the centre sample, no antialiasing)%s</text>\n",
            LEFT + 54, in->has_ray ? "" : " the camera has no ray here");
    for (type = 0; type < RT_RAY_TYPES; type++) {
        double x = 420 + 130.0 * (type % 2), y = 44 + 20.0 * (type / 2);
        fprintf(f, "<line x1=\"%.0f\" y1=\"%.0f\" x2=\"%.0f\" y2=\"%.0f\" stroke=\"%s\" stroke-width=\"2\"%s/>", x, y,
                x + 30, y, type_colour[type], type == RT_RAY_SHADOW ? " stroke-dasharray=\"5,3\"" : "");
        fprintf(f, "<text x=\"%.0f\" y=\"%.0f\" font-size=\"12\">%s (%lu)</text>\n", x + 36, y + 4, type_name[type],
                (unsigned long)raytree_count(t, (rt_ray_type)type));
    }
    fprintf(f, "<circle cx=\"700\" cy=\"44\" r=\"3\" fill=\"#444\"/><text x=\"708\" y=\"48\" font-size=\"12\">hit, "
               "with the object id</text>\n"
               "<line x1=\"690\" y1=\"64\" x2=\"718\" y2=\"64\" stroke=\"#444\" stroke-width=\"1.5\" "
               "marker-end=\"url(#arrow-primary)\"/><text x=\"724\" y=\"68\" font-size=\"12\">miss (drawn %.3g long)</text>\n"
               "<circle cx=\"700\" cy=\"84\" r=\"5\" fill=\"#ffe680\" stroke=\"%s\"/><text x=\"708\" y=\"88\" "
               "font-size=\"12\">shadow ray reaches the light</text>\n",
            miss_len, type_colour[RT_RAY_SHADOW]);

    /* (a) the image plane */
    panel_frame(f, "clip-a", LEFT, TOP, PW, PH,
                P.ortho ? "(a) image plane (orthographic, camera right/up)" : "(a) image plane (perspective projection)");
    fputs("<g clip-path=\"url(#clip-a)\">\n", f);
    {
        pt2 c0, c1;
        c0.x = 0; c0.y = 0; c1.x = in->width; c1.y = in->height;
        c0 = place(&va, c0); c1 = place(&va, c1);
        fprintf(f, "<rect x=\"%.2f\" y=\"%.2f\" width=\"%.2f\" height=\"%.2f\" fill=\"#fff\" stroke=\"#666\"/>\n",
                c0.x, c0.y, c1.x - c0.x, c1.y - c0.y);
        fprintf(f, "<text x=\"%.2f\" y=\"%.2f\" font-size=\"10\" fill=\"#666\">image %d x %d</text>\n", c0.x + 3,
                c0.y + 12, in->width, in->height);
        pix.x = in->x; pix.y = in->y; c0 = place(&va, pix);
        pix.x = in->x + 1; pix.y = in->y + 1; c1 = place(&va, pix);
        if (c1.x - c0.x < 3) { double m = (c0.x + c1.x) / 2; c0.x = m - 1.5; c1.x = m + 1.5; }
        if (c1.y - c0.y < 3) { double m = (c0.y + c1.y) / 2; c0.y = m - 1.5; c1.y = m + 1.5; }
        fprintf(f, "<rect x=\"%.2f\" y=\"%.2f\" width=\"%.2f\" height=\"%.2f\" fill=\"none\" stroke=\"#000\"/>\n",
                c0.x, c0.y, c1.x - c0.x, c1.y - c0.y);
    }
    for (i = 0; i < t->count; i++) {
        const raytree_ray *r = &t->rays[t->order[i]];
        rt_vec3 a, b;
        pt2 pa, pb;
        ray_ends(r, miss_len, &a, &b);
        if (!project_segment(&P, a, b, &pa, &pb)) continue;
        pa = place(&va, pa);
        pb = place(&va, pb);
        svg_ray(f, t, r, pa, pb, "plane");
        svg_end(f, r, pb);
    }
    fputs("</g>\n", f);

    /* (b) the side view */
    panel_frame(f, "clip-b", LEFT + PW + GAP, TOP, PW, PH, "(b) side view (camera direction to the right, up upwards)");
    fputs("<g clip-path=\"url(#clip-b)\">\n", f);
    q = place(&vb, side(&P, P.loc));
    fprintf(f, "<path d=\"M%.2f,%.2f l-10,-6 l0,12 z\" fill=\"#666\"><title>camera</title></path>\n", q.x, q.y);
    for (i = 0; i < t->count; i++) {
        const raytree_ray *r = &t->rays[t->order[i]];
        rt_vec3 a, b;
        pt2 pa, pb;
        ray_ends(r, miss_len, &a, &b);
        pa = place(&vb, side(&P, a));
        pb = place(&vb, side(&P, b));
        svg_ray(f, t, r, pa, pb, "side");
        svg_end(f, r, pb);
    }
    fputs("</g>\n", f);

    /* (c) the tree */
    fprintf(f, "<rect x=\"%.1f\" y=\"%.1f\" width=\"%.1f\" height=\"%.1f\" fill=\"#fafafa\" stroke=\"#999\"/>\n", LEFT,
            TREE_TOP, TW, TH);
    fprintf(f, "<text x=\"%.1f\" y=\"%.1f\" font-size=\"13\">(c) the ray tree: E primary ray; Rn, Tn, Sn reflected, "
               "transmitted, shadow rays of hit n; \xe2\x80\xb2 see-through; node: object hit, weight, colour "
               "returned</text>\n", LEFT, TREE_TOP - 6);
    tree_panel(f, t, in, &L, LEFT, TREE_TOP);
    fputs("</svg>\n", f);
    free(L.x);
    free(L.level);
    return ferror(f) ? -1 : 0;
}

int raytree_write_svg(const raytree *t, const raytree_info *in, FILE *f) { return svg_document(t, in, f, 1); }

/* ---- the page ---- */

/* base64 of what is put, as a data: URI's body */
typedef struct b64 { FILE *f; unsigned char in[3]; int n; } b64;

static void b64_put(b64 *b, const unsigned char *p, size_t n)
{
    static const char digits[] = "ABCDEFGHIJKLMNOPQRSTUVWXYZabcdefghijklmnopqrstuvwxyz0123456789+/";
    for (; n > 0; n--, p++) {
        b->in[b->n++] = *p;
        if (b->n == 3) {
            unsigned v = (unsigned)b->in[0] << 16 | (unsigned)b->in[1] << 8 | b->in[2];
            fputc(digits[v >> 18], b->f); fputc(digits[v >> 12 & 63], b->f);
            fputc(digits[v >> 6 & 63], b->f); fputc(digits[v & 63], b->f);
            b->n = 0;
        }
    }
}

static void b64_end(b64 *b)
{
    static const char digits[] = "ABCDEFGHIJKLMNOPQRSTUVWXYZabcdefghijklmnopqrstuvwxyz0123456789+/";
    unsigned v;
    if (b->n == 0) return;
    v = (unsigned)b->in[0] << 16 | (b->n > 1 ? (unsigned)b->in[1] << 8 : 0);
    fputc(digits[v >> 18], b->f); fputc(digits[v >> 12 & 63], b->f);
    fputc(b->n > 1 ? digits[v >> 6 & 63] : '=', b->f); fputc('=', b->f);
    b->n = 0;
}

/* The page: the render (info->image) with the pixel marked and the SVG beside it, one
   file (the PNG is a data: URI, the SVG inline). Hovering a ray or a node lights up the
   same ray in every panel. */
int raytree_write_html(const raytree *t, const raytree_info *in, FILE *f)
{
    const double show = 420;      /* the render's longer side on the page, in CSS pixels */
    double dw, dh, mx, my, ms;
    int c[3];
    if (in->width < 1 || in->height < 1) return -1;
    dw = in->width >= in->height ? show : show * in->width / in->height;
    dh = in->width >= in->height ? show * in->height / in->width : show;
    /* the pixel: its square, or a 9-pixel one around its centre when smaller */
    ms = dw / in->width > 9 ? dw / in->width : 9;
    mx = (in->x + 0.5) * dw / in->width - ms / 2;
    my = (in->y + 0.5) * dh / in->height - ms / 2;
    c[0] = srgb8(in->file_color.r); c[1] = srgb8(in->file_color.g); c[2] = srgb8(in->file_color.b);
    fputs("<!DOCTYPE html>\n<html lang=\"en\">\n<head>\n<meta charset=\"utf-8\">\n<title>ray tree of pixel ", f);
    fprintf(f, "(%d, %d) of ", in->x, in->y);
    svg_text(f, in->scene ? in->scene : "");
    fputs("</title>\n<style>\n"
          "body { font-family: sans-serif; margin: 16px; color: #222; background: #fff; }\n"
          "h1 { font-size: 18px; margin: 0 0 12px; }\n"
          ".page { display: flex; gap: 20px; align-items: flex-start; }\n"
          ".render { flex: none; }\n"
          ".frame { position: relative; border: 1px solid #666; }\n"
          ".frame img { display: block; width: 100%; height: 100%; image-rendering: pixelated; }\n"
          ".hair { position: absolute; background: rgba(255, 0, 255, 0.55); }\n"
          ".mark { position: absolute; box-sizing: border-box; border: 2px solid #ff00ff; outline: 1px solid #fff; }\n"
          ".render p { font-size: 13px; line-height: 1.5; margin: 8px 0; max-width: 420px; }\n"
          ".swatch { display: inline-block; width: 14px; height: 14px; border: 1px solid #000; vertical-align: -2px; }\n"
          ".tree { flex: 1; min-width: 0; overflow: auto; border: 1px solid #ddd; }\n"
          ".tree svg { display: block; }\n"
          ".lit { stroke-width: 4 !important; }\n"
          "g.lit rect { stroke-width: 3 !important; }\n"
          "</style>\n</head>\n<body>\n<h1>", f);
    fprintf(f, "Ray tree of pixel (%d, %d) of ", in->x, in->y);
    svg_text(f, in->scene ? in->scene : "");
    fprintf(f, " (%d x %d)</h1>\n<div class=\"page\">\n<div class=\"render\">\n", in->width, in->height);
    fprintf(f, "<div class=\"frame\" style=\"width: %.1fpx; height: %.1fpx\">\n", dw, dh);
    if (in->image_png && in->image_png_size > 0) {
        fputs("<img alt=\"the render\" src=\"data:image/png;base64,", f);
        b64 b;
        b.f = f;
        b.n = 0;
        b64_put(&b, in->image_png, in->image_png_size);
        b64_end(&b);
        fputs("\">\n", f);
    }
    fprintf(f, "<div class=\"hair\" style=\"left: 0; width: 100%%; top: %.1fpx; height: 1px\"></div>\n"
               "<div class=\"hair\" style=\"top: 0; height: 100%%; left: %.1fpx; width: 1px\"></div>\n"
               "<div class=\"mark\" style=\"left: %.1fpx; top: %.1fpx; width: %.1fpx; height: %.1fpx\"></div>\n</div>\n",
            my + ms / 2, mx + ms / 2, mx, my, ms, ms);
    fprintf(f, "<p>The render: one ray through each pixel's centre, no antialiasing");
    if (in->image_png && (in->image_width != in->width || in->image_height != in->height))
        fprintf(f, ", at %d x %d", in->image_width, in->image_height);
    fprintf(f, ". The pixel (%d, %d) is marked.</p>\n<p><span class=\"swatch\" style=\"background: rgb(%d,%d,%d)\"></span> "
               "its colour %.4g %.4g %.4g (linear)%s; %lu rays, max_trace_level %d, adc_bailout %.3g.</p>\n"
               "<p>Hover a ray or a node to see it in every panel.</p>\n</div>\n<div class=\"tree\">\n",
            in->x, in->y, c[0], c[1], c[2], (double)in->file_color.r, (double)in->file_color.g,
            (double)in->file_color.b, in->has_ray ? "" : ", the camera has no ray here", (unsigned long)t->count,
            in->max_trace_level, in->adc_bailout);
    if (svg_document(t, in, f, 0) != 0) return -1;
    fputs("</div>\n</div>\n<script>\n"
          "document.querySelectorAll('[data-ray]').forEach(function (e) {\n"
          "  function lit(on) {\n"
          "    document.querySelectorAll('[data-ray=\"' + e.dataset.ray + '\"]').forEach(function (s) {\n"
          "      s.classList.toggle('lit', on);\n"
          "    });\n"
          "  }\n"
          "  e.addEventListener('mouseenter', function () { lit(true); });\n"
          "  e.addEventListener('mouseleave', function () { lit(false); });\n"
          "});\n"
          "</script>\n</body>\n</html>\n", f);
    return ferror(f) ? -1 : 0;
}
