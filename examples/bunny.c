/* bunny.c - the Stanford bunny on a checkered floor, in clay and in glass.

       bunny [output-dir [model.obj]]

   It shows how a triangle mesh gets into rt.h: a small Wavefront OBJ reader, smooth vertex
   normals, and one rt_scene_add_mesh() call per copy. A mesh is one object, so the glass
   bunny is one closed solid for refraction, as a POV-Ray mesh with an interior is. The model
   is examples/data/bunny.obj (see examples/data/README.md for its origin). */
#define RT_IMPLEMENTATION
#include "rt.h"
#define RT_IMAGE_IMPLEMENTATION
#include "rt_image.h"
#include "example.h"

#include <ctype.h>
#include <errno.h>
#include <math.h>
#include <stdint.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

enum { WIDTH = 640, HEIGHT = 480 };

/* ---- a small OBJ reader ---- */

typedef struct mesh {
    rt_real *positions; /* 3 per vertex */
    size_t vertex_count, vertex_cap;     /* the capacities count rt_reals and uint32_ts */
    uint32_t *indices;  /* 3 per triangle */
    size_t triangle_count, triangle_cap;
} mesh;

static void mesh_free(mesh *m)
{
    free(m->positions);
    free(m->indices);
    memset(m, 0, sizeof *m);
}

/* buf with room for need items of size bytes (*cap of them now), or NULL if out of memory
   (buf is then unchanged). Doubling keeps loading linear in the size of the file. */
static void *reserve(void *buf, size_t *cap, size_t need, size_t size)
{
    size_t want = *cap ? *cap : 1024;
    void *p;
    if (need <= *cap) return buf;
    while (want < need) {
        if (want > SIZE_MAX / size / 2) return NULL;
        want *= 2;
    }
    if (!(p = realloc(buf, want * size))) return NULL;
    *cap = want;
    return p;
}

/* Reads one line of any length into *buf (without its line break); -1 at the end of the
   file, -2 if out of memory. */
static long read_line(FILE *f, char **buf, size_t *cap)
{
    size_t n = 0;
    char *p;
    int c;
    while ((c = getc(f)) != EOF && c != '\n') {
        if (!(p = (char *)reserve(*buf, cap, n + 2, 1))) return -2;
        *buf = p;
        (*buf)[n++] = (char)c;
    }
    if (c == EOF && n == 0) return -1;
    if (!(p = (char *)reserve(*buf, cap, n + 1, 1))) return -2;
    *buf = p;
    if (n > 0 && p[n - 1] == '\r') n--; /* files written on Windows */
    p[n] = 0;
    return (long)n;
}

/* The token at s (up to white space), quoted and shortened for a message. */
static const char *show(const char *s, char *out, size_t size)
{
    size_t n = 0;
    while (s[n] && !isspace((unsigned char)s[n])) n++;
    if (n == 0) return "the end of the line";
    if (n > 24) snprintf(out, size, "'%.21s...'", s);
    else snprintf(out, size, "'%.*s'", (int)n, s);
    return out;
}

static const char *skip_space(const char *s)
{
    while (isspace((unsigned char)*s)) s++;
    return s;
}

/* An OBJ index (1-based, or negative: counted back from the last vertex read) as a 0-based
   vertex number; -1 with a message in why if it is malformed or out of range. */
static long parse_index(const char **s, size_t count, char *why, size_t size)
{
    char *end, tok[40];
    long i;
    errno = 0;
    i = strtol(*s, &end, 10);
    if (end == *s || errno == ERANGE) {
        snprintf(why, size, "found %s, expected a vertex index (such as 7, -1, 7/2 or 7//3)",
                 show(*s, tok, sizeof tok));
        return -1;
    }
    *s = end;
    if (i == 0) {
        snprintf(why, size, "found index 0, expected a vertex index from 1 (OBJ counts from 1)");
        return -1;
    }
    if (i > 0 && (size_t)i <= count) return i - 1;
    if (i < 0 && (size_t)-(i + 1) < count) return (long)count + i;
    snprintf(why, size, "found vertex %ld, expected one of the %lu vertices read so far", i,
             (unsigned long)count);
    return -1;
}

/* Past an optional sign and digits; s itself if there are no digits. */
static const char *skip_integer(const char *s)
{
    const char *p = s + (*s == '-' || *s == '+');
    if (!isdigit((unsigned char)*p)) return s;
    while (isdigit((unsigned char)*p)) p++;
    return p;
}

/* Skips the /vt, /vt/vn or //vn part of a face corner; 0 if it is malformed. */
static int skip_texture_normal(const char **s)
{
    const char *end;
    int k;
    for (k = 0; k < 2 && **s == '/'; k++) {
        (*s)++;
        if (k == 0 && **s == '/') continue; /* v//vn: no texture index */
        if ((end = skip_integer(*s)) == *s) return 0;
        *s = end;
    }
    return **s == 0 || isspace((unsigned char)**s);
}

/* "v x y z [w]": 0 with a message if malformed. */
static int parse_vertex(const char *s, mesh *m, char *why, size_t size)
{
    char *end, tok[40];
    double v[3];
    rt_real *p;
    int k;
    for (k = 0; k < 3; k++) {
        s = skip_space(s);
        v[k] = strtod(s, &end);
        if (end == s || (*end && !isspace((unsigned char)*end)) || !isfinite(v[k])) {
            snprintf(why, size, "found %s, expected the %s coordinate of a vertex (a finite "
                     "number)", show(s, tok, sizeof tok), k == 0 ? "x" : k == 1 ? "y" : "z");
            return 0;
        }
        s = end;
    }
    if (m->vertex_count >= UINT32_MAX) {
        snprintf(why, size, "found more than %lu vertices, expected fewer",
                 (unsigned long)UINT32_MAX);
        return 0;
    }
    if (!(p = (rt_real *)reserve(m->positions, &m->vertex_cap, 3 * m->vertex_count + 3,
                                 sizeof(rt_real)))) {
        snprintf(why, size, "out of memory after %lu vertices", (unsigned long)m->vertex_count);
        return 0;
    }
    m->positions = p;
    for (k = 0; k < 3; k++) m->positions[3 * m->vertex_count + k] = (rt_real)v[k];
    m->vertex_count++;
    return 1; /* an optional w (and anything after it) is ignored, as most readers do */
}

/* "f c1 c2 c3 ...": a polygon, split into the fan (c1, c2, c3), (c1, c3, c4), ... */
static int parse_face(const char *s, mesh *m, char *why, size_t size)
{
    long first = -1, prev = -1, v;
    uint32_t *p;
    int corners = 0;
    for (s = skip_space(s); *s && *s != '#'; s = skip_space(s)) {
        const char *corner = s;
        char tok[40];
        if ((v = parse_index(&s, m->vertex_count, why, size)) < 0) return 0;
        if (!skip_texture_normal(&s)) {
            snprintf(why, size, "found %s, expected a face corner such as 7, 7/2, 7/2/3 or "
                     "7//3", show(corner, tok, sizeof tok));
            return 0;
        }
        if (++corners >= 3) {
            if (!(p = (uint32_t *)reserve(m->indices, &m->triangle_cap,
                                          3 * m->triangle_count + 3, sizeof(uint32_t)))) {
                snprintf(why, size, "out of memory after %lu triangles",
                         (unsigned long)m->triangle_count);
                return 0;
            }
            m->indices = p;
            m->indices[3 * m->triangle_count] = (uint32_t)first;
            m->indices[3 * m->triangle_count + 1] = (uint32_t)prev;
            m->indices[3 * m->triangle_count + 2] = (uint32_t)v;
            m->triangle_count++;
        }
        if (corners == 1) first = v;
        prev = v;
    }
    if (corners < 3) {
        snprintf(why, size, "found a face of %d corner%s, expected at least 3", corners,
                 corners == 1 ? "" : "s");
        return 0;
    }
    return 1;
}

/* Reads the v and f lines of an OBJ file (other statements, such as vn, vt, g or usemtl, are
   skipped). On error prints "file:line: what was found, what was expected" and returns 0. */
static int obj_load(const char *path, mesh *m)
{
    FILE *f = fopen(path, "rb");
    char *line = NULL, why[200];
    size_t cap = 0;
    long n, lineno = 0;
    int ok = 1;
    memset(m, 0, sizeof *m);
    if (!f) {
        fprintf(stderr, "%s: cannot open: %s\n", path, strerror(errno));
        return 0;
    }
    for (;;) {
        const char *s;
        if ((n = read_line(f, &line, &cap)) == -1) break;
        lineno++;
        if (n == -2) {
            fprintf(stderr, "%s:%ld: out of memory for a line this long\n", path, lineno);
            ok = 0;
            break;
        }
        s = skip_space(line);
        if (s[0] == 'v' && isspace((unsigned char)s[1]))
            ok = parse_vertex(s + 1, m, why, sizeof why);
        else if (s[0] == 'f' && isspace((unsigned char)s[1]))
            ok = parse_face(s + 1, m, why, sizeof why);
        if (!ok) {
            fprintf(stderr, "%s:%ld: %s\n", path, lineno, why);
            break;
        }
    }
    if (ok && ferror(f)) {
        fprintf(stderr, "%s:%ld: read error: %s\n", path, lineno, strerror(errno));
        ok = 0;
    }
    if (ok && m->triangle_count == 0) {
        fprintf(stderr, "%s: found no faces, expected at least one f line\n", path);
        ok = 0;
    }
    free(line);
    fclose(f);
    if (!ok) mesh_free(m);
    return ok;
}

/* ---- the scene ---- */

/* Area-weighted vertex normals, for smooth shading. A vertex of degenerate faces only keeps
   a zero normal, which rt replaces by the face normal. */
static rt_real *vertex_normals(const mesh *m)
{
    rt_real *n = (rt_real *)calloc(3 * m->vertex_count, sizeof(rt_real));
    size_t t, i;
    int k;
    if (!n) return NULL;
    for (t = 0; t < m->triangle_count; t++) {
        const uint32_t *v = m->indices + 3 * t;
        const rt_real *a = m->positions + 3 * (size_t)v[0];
        const rt_real *b = m->positions + 3 * (size_t)v[1];
        const rt_real *c = m->positions + 3 * (size_t)v[2];
        rt_real e1[3], e2[3], f[3];
        for (k = 0; k < 3; k++) {
            e1[k] = b[k] - a[k];
            e2[k] = c[k] - a[k];
        }
        /* the cross product's length is twice the area: big faces weigh more */
        f[0] = e1[1] * e2[2] - e1[2] * e2[1];
        f[1] = e1[2] * e2[0] - e1[0] * e2[2];
        f[2] = e1[0] * e2[1] - e1[1] * e2[0];
        for (i = 0; i < 3; i++)
            for (k = 0; k < 3; k++) n[3 * (size_t)v[i] + k] += f[k];
    }
    return n; /* rt normalises them */
}

/* Moves the mesh so that it stands on y = 0, centred on the y axis. */
static void stand_on_floor(mesh *m)
{
    rt_real lo[3], hi[3];
    size_t i;
    int k;
    for (k = 0; k < 3; k++) lo[k] = hi[k] = m->positions[k];
    for (i = 1; i < m->vertex_count; i++)
        for (k = 0; k < 3; k++) {
            rt_real v = m->positions[3 * i + k];
            if (v < lo[k]) lo[k] = v;
            if (v > hi[k]) hi[k] = v;
        }
    for (i = 0; i < m->vertex_count; i++) {
        m->positions[3 * i] -= (lo[0] + hi[0]) / 2;
        m->positions[3 * i + 1] -= lo[1];
        m->positions[3 * i + 2] -= (lo[2] + hi[2]) / 2;
    }
}

static void move_x(mesh *m, rt_real dx)
{
    size_t i;
    for (i = 0; i < m->vertex_count; i++) m->positions[3 * i] += dx;
}

static rt_result build_scene(rt_scene *s, mesh *bunny, const rt_real *normals)
{
    rt_settings g = rt_settings_default();
    rt_material floor = rt_material_default(), clay = rt_material_default(),
                glass = rt_material_default();
    rt_light key = rt_light_default(), fill = rt_light_default();
    rt_mesh_desc md;
    int floor_id, clay_id, glass_id;
    rt_result r;

    g.background = rt_rgb(0.55f, 0.65f, 0.8f);
    g.max_trace_level = 16; /* rays bounce around inside the glass ears */
    if ((r = rt_scene_set_settings(s, &g)) != RT_OK) return r;

    floor.pigment.type = RT_PIGMENT_CHECKER;
    floor.pigment.color[0] = rt_rgbft_rgb(0.8f, 0.8f, 0.78f);
    floor.pigment.color[1] = rt_rgbft_rgb(0.2f, 0.25f, 0.35f);
    floor.pigment.scale = rt_vec(2, 2, 2);
    floor.finish.diffuse = 0.75f;

    clay.pigment.color[0] = rt_rgbft_rgb(0.8f, 0.6f, 0.45f);
    clay.finish.diffuse = 0.75f;
    clay.finish.phong = 0.25f;
    clay.finish.phong_size = 30;

    glass.pigment.color[0] = rt_rgbft_rgb(0.9f, 1, 0.95f);
    glass.pigment.color[0].t = 0.95f;
    glass.finish.ambient = rt_rgb(0, 0, 0);
    glass.finish.diffuse = 0;
    glass.finish.phong = 0.9f;
    glass.finish.phong_size = 150;
    glass.finish.reflection_max = rt_rgb(1, 1, 1);
    glass.finish.reflection_fresnel = 1;
    glass.finish.conserve_energy = 1;
    glass.interior.ior = 1.5f;

    if ((r = rt_scene_add_material(s, &floor, &floor_id)) != RT_OK ||
        (r = rt_scene_add_material(s, &clay, &clay_id)) != RT_OK ||
        (r = rt_scene_add_material(s, &glass, &glass_id)) != RT_OK)
        return r;
    if ((r = rt_scene_add_plane(s, rt_vec(0, 1, 0), 0, floor_id, 0, NULL)) != RT_OK) return r;

    /* rt copies the vertices, so one buffer serves both copies: place, add, move, add. */
    memset(&md, 0, sizeof md);
    md.positions = bunny->positions;
    md.normals = normals;
    md.vertex_count = bunny->vertex_count;
    md.indices = bunny->indices;
    md.triangle_count = bunny->triangle_count;
    stand_on_floor(bunny);
    move_x(bunny, -5.5);
    md.material = clay_id;
    if ((r = rt_scene_add_mesh(s, &md, NULL)) != RT_OK) return r;
    move_x(bunny, 11);
    md.material = glass_id;
    if ((r = rt_scene_add_mesh(s, &md, NULL)) != RT_OK) return r;

    key.position = rt_vec(-20, 40, -25);
    key.color = rt_rgb(0.9f, 0.9f, 0.9f);
    fill.position = rt_vec(25, 15, -20);
    fill.color = rt_rgb(0.3f, 0.3f, 0.3f);
    if ((r = rt_scene_add_light(s, &key, NULL)) != RT_OK || (r = rt_scene_add_light(s, &fill, NULL)) != RT_OK)
        return r;
    return rt_scene_commit(s);
}

int main(int argc, char **argv)
{
    const char *dir = example_output_dir(argc, argv);
    const char *model = argc > 2 ? argv[2] : "examples/data/bunny.obj";
    rt_scene *scene = NULL;
    rt_scene_info info;
    rt_real *normals;
    rt_camera_desc cd;
    rt_camera camera;
    rt_render_desc rd;
    rt_result r;
    mesh bunny;
    double t0 = example_seconds(), t1;
    int failed;

    if (!obj_load(model, &bunny)) return 1;
    if (!(normals = vertex_normals(&bunny))) {
        fprintf(stderr, "bunny: out of memory\n");
        mesh_free(&bunny);
        return 1;
    }
    t1 = example_seconds();
    if ((r = rt_scene_create(&scene, NULL)) == RT_OK) r = build_scene(scene, &bunny, normals);
    if (r == RT_OK) r = rt_scene_get_info(scene, &info);
    if (r != RT_OK) {
        fprintf(stderr, "bunny: building the scene: %s\n", rt_result_string(r));
        rt_scene_destroy(scene);
        mesh_free(&bunny);
        free(normals);
        return 1;
    }
    printf("bunny: %s: %lu vertices, %lu triangles read in %.3f s; scene of %lu triangles "
           "(%lu rejected), BVH of %lu nodes, depth %d, built in %.3f s\n",
           model, (unsigned long)bunny.vertex_count, (unsigned long)bunny.triangle_count,
           t1 - t0, (unsigned long)info.triangles, (unsigned long)info.rejected,
           (unsigned long)info.bvh_nodes, info.bvh_depth, example_seconds() - t1);
    mesh_free(&bunny);
    free(normals);

    memset(&cd, 0, sizeof cd);
    cd.location = rt_vec(0, 9, -27);
    cd.look_at = rt_vec(0, 3.6, 0);
    cd.has_look_at = 1;
    cd.right = rt_vec((double)WIDTH / HEIGHT, 0, 0);
    cd.up = rt_vec(0, 1, 0);
    cd.angle = 52;
    if ((r = rt_camera_init(&camera, &cd)) != RT_OK) {
        fprintf(stderr, "bunny: camera: %s\n", rt_result_string(r));
        rt_scene_destroy(scene);
        return 1;
    }
    memset(&rd, 0, sizeof rd);
    rd.width = WIDTH;
    rd.height = HEIGHT;
    rd.camera = &camera;
    failed = example_render_and_save(scene, rd, dir, "bunny");
    rt_scene_destroy(scene);
    return failed;
}
