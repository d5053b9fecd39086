/* rt_obj.h - a small Wavefront OBJ reader for triangle meshes (C99, stb-style, no
   dependencies; it does not need rt.h).

   Do this in exactly one C or C++ file before including it:
       #define RT_OBJ_IMPLEMENTATION
       #include "rt_obj.h"
   Define RT_OBJ_STATIC as well to make its functions static to that file, and RT_OBJ_REAL
   (double by default; e.g. rt_real) for the type of the coordinates.

   What it reads: the v lines (x y z, an optional w ignored) and the f lines (corners v, v/t,
   v/t/n or v//n, 1-based or negative indices counting back from the last vertex read);
   a polygon becomes the fan of triangles (c1, c2, c3), (c1, c3, c4), ... Every other
   statement (vn, vt, g, o, s, usemtl, mtllib, comments) is skipped, and so are # comments
   after the corners of a face.

   int rt_obj_load(const char *path, rt_obj_mesh *m, char *err, size_t err_size);
       Reads path into *m: 1 on success; 0 on failure, with *m empty and err holding
       "path:line:column: found ..., expected ..." (or "path: ..." for the whole file: it
       cannot be opened, or it has no faces).
   void rt_obj_free(rt_obj_mesh *m);
       Frees what rt_obj_load() allocated and empties *m. */
#ifndef RT_OBJ_INCLUDE_RT_OBJ_H
#define RT_OBJ_INCLUDE_RT_OBJ_H

#include <stddef.h>
#include <stdint.h>

#ifndef RT_OBJ_REAL
#define RT_OBJ_REAL double
#endif

#ifndef RT_OBJ_DEF
#ifdef RT_OBJ_STATIC
#if defined(__GNUC__) || defined(__clang__)
#define RT_OBJ_DEF static __attribute__((unused))
#else
#define RT_OBJ_DEF static
#endif
#else
#define RT_OBJ_DEF extern
#endif
#endif

#ifdef __cplusplus
extern "C" {
#endif

typedef struct rt_obj_mesh {
    RT_OBJ_REAL *positions;        /* 3 per vertex */
    size_t vertex_count;
    uint32_t *indices;             /* 3 per triangle, 0-based */
    size_t triangle_count;
    size_t position_cap, index_cap; /* allocated room, in RT_OBJ_REALs and uint32_ts */
} rt_obj_mesh;

RT_OBJ_DEF int rt_obj_load(const char *path, rt_obj_mesh *m, char *err, size_t err_size);
RT_OBJ_DEF void rt_obj_free(rt_obj_mesh *m);

#ifdef __cplusplus
}
#endif
#endif /* RT_OBJ_INCLUDE_RT_OBJ_H */

#ifdef RT_OBJ_IMPLEMENTATION
#ifndef RT_OBJ_IMPLEMENTED
#define RT_OBJ_IMPLEMENTED

#include <ctype.h>
#include <errno.h>
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

RT_OBJ_DEF void rt_obj_free(rt_obj_mesh *m)
{
    free(m->positions);
    free(m->indices);
    memset(m, 0, sizeof *m);
}

/* buf with room for need items of size bytes (*cap of them now), or NULL if out of memory
   (buf is then unchanged). Doubling keeps loading linear in the size of the file. */
static void *rt_obj__reserve(void *buf, size_t *cap, size_t need, size_t size)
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
static long rt_obj__read_line(FILE *f, char **buf, size_t *cap)
{
    size_t n = 0;
    char *p;
    int c;
    while ((c = getc(f)) != EOF && c != '\n') {
        if (!(p = (char *)rt_obj__reserve(*buf, cap, n + 2, 1))) return -2;
        *buf = p;
        (*buf)[n++] = (char)c;
    }
    if (c == EOF && n == 0) return -1;
    if (!(p = (char *)rt_obj__reserve(*buf, cap, n + 1, 1))) return -2;
    *buf = p;
    if (n > 0 && p[n - 1] == '\r') n--; /* files written on Windows */
    p[n] = 0;
    return (long)n;
}

/* The token at s (up to white space), quoted and shortened for a message. */
static const char *rt_obj__show(const char *s, char *out, size_t size)
{
    size_t n = 0;
    while (s[n] && !isspace((unsigned char)s[n])) n++;
    if (n == 0) return "the end of the line";
    if (n > 24) snprintf(out, size, "'%.21s...'", s);
    else snprintf(out, size, "'%.*s'", (int)n, s);
    return out;
}

static const char *rt_obj__skip_space(const char *s)
{
    while (isspace((unsigned char)*s)) s++;
    return s;
}

/* What went wrong on a line: where (*at) and what (why). */
typedef struct rt_obj__fail {
    const char *at;
    char why[200];
} rt_obj__fail;

/* An OBJ index (1-based, or negative: counted back from the last vertex read) as a 0-based
   vertex number; -1 if it is malformed or out of range. */
static long rt_obj__index(const char **s, size_t count, rt_obj__fail *e)
{
    char *end, tok[40];
    long i;
    errno = 0;
    i = strtol(*s, &end, 10);
    e->at = *s;
    if (end == *s || errno == ERANGE) {
        snprintf(e->why, sizeof e->why, "found %s, expected a vertex index (such as 7, -1, 7/2 or 7//3)",
                 rt_obj__show(*s, tok, sizeof tok));
        return -1;
    }
    *s = end;
    if (i == 0) {
        snprintf(e->why, sizeof e->why, "found index 0, expected a vertex index from 1 (OBJ counts from 1)");
        return -1;
    }
    if (i > 0 && (size_t)i <= count) return i - 1;
    if (i < 0 && (size_t)-(i + 1) < count) return (long)count + i;
    snprintf(e->why, sizeof e->why, "found vertex %ld, expected one of the %lu vertices read so far", i,
             (unsigned long)count);
    return -1;
}

/* Past an optional sign and digits; s itself if there are no digits. */
static const char *rt_obj__skip_integer(const char *s)
{
    const char *p = s + (*s == '-' || *s == '+');
    if (!isdigit((unsigned char)*p)) return s;
    while (isdigit((unsigned char)*p)) p++;
    return p;
}

/* Skips the /vt, /vt/vn or //vn part of a face corner; 0 if it is malformed. */
static int rt_obj__skip_texture_normal(const char **s)
{
    const char *end;
    int k;
    for (k = 0; k < 2 && **s == '/'; k++) {
        (*s)++;
        if (k == 0 && **s == '/') continue; /* v//vn: no texture index */
        if ((end = rt_obj__skip_integer(*s)) == *s) return 0;
        *s = end;
    }
    return **s == 0 || isspace((unsigned char)**s);
}

/* "v x y z [w]" */
static int rt_obj__vertex(const char *s, rt_obj_mesh *m, rt_obj__fail *e)
{
    char *end, tok[40];
    double v[3];
    RT_OBJ_REAL *p;
    int k;
    for (k = 0; k < 3; k++) {
        s = rt_obj__skip_space(s);
        v[k] = strtod(s, &end);
        if (end == s || (*end && !isspace((unsigned char)*end)) || !isfinite(v[k])) {
            e->at = s;
            snprintf(e->why, sizeof e->why, "found %s, expected the %s coordinate of a vertex (a finite number)",
                     rt_obj__show(s, tok, sizeof tok), k == 0 ? "x" : k == 1 ? "y" : "z");
            return 0;
        }
        s = end;
    }
    e->at = s;
    if (m->vertex_count >= UINT32_MAX) {
        snprintf(e->why, sizeof e->why, "found more than %lu vertices, expected fewer", (unsigned long)UINT32_MAX);
        return 0;
    }
    if (!(p = (RT_OBJ_REAL *)rt_obj__reserve(m->positions, &m->position_cap, 3 * m->vertex_count + 3,
                                             sizeof(RT_OBJ_REAL)))) {
        snprintf(e->why, sizeof e->why, "out of memory after %lu vertices", (unsigned long)m->vertex_count);
        return 0;
    }
    m->positions = p;
    for (k = 0; k < 3; k++) m->positions[3 * m->vertex_count + k] = (RT_OBJ_REAL)v[k];
    m->vertex_count++;
    return 1; /* an optional w (and anything after it) is ignored, as most readers do */
}

/* "f c1 c2 c3 ...": a polygon, split into the fan (c1, c2, c3), (c1, c3, c4), ... */
static int rt_obj__face(const char *s, rt_obj_mesh *m, rt_obj__fail *e)
{
    long first = -1, prev = -1, v;
    uint32_t *p;
    int corners = 0;
    for (s = rt_obj__skip_space(s); *s && *s != '#'; s = rt_obj__skip_space(s)) {
        const char *corner = s;
        char tok[40];
        if ((v = rt_obj__index(&s, m->vertex_count, e)) < 0) return 0;
        if (!rt_obj__skip_texture_normal(&s)) {
            e->at = corner;
            snprintf(e->why, sizeof e->why, "found %s, expected a face corner such as 7, 7/2, 7/2/3 or 7//3",
                     rt_obj__show(corner, tok, sizeof tok));
            return 0;
        }
        if (++corners >= 3) {
            if (!(p = (uint32_t *)rt_obj__reserve(m->indices, &m->index_cap, 3 * m->triangle_count + 3,
                                                  sizeof(uint32_t)))) {
                e->at = corner;
                snprintf(e->why, sizeof e->why, "out of memory after %lu triangles",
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
        e->at = s;
        snprintf(e->why, sizeof e->why, "found a face of %d corner%s, expected at least 3", corners,
                 corners == 1 ? "" : "s");
        return 0;
    }
    return 1;
}

RT_OBJ_DEF int rt_obj_load(const char *path, rt_obj_mesh *m, char *err, size_t err_size)
{
    FILE *f = fopen(path, "rb");
    char *line = NULL;
    size_t cap = 0;
    long n, lineno = 0;
    int ok = 1;
    rt_obj__fail e;
    memset(m, 0, sizeof *m);
    if (err_size) err[0] = 0;
    if (!f) {
        snprintf(err, err_size, "%s: cannot open it: %s", path, strerror(errno));
        return 0;
    }
    for (;;) {
        const char *s;
        if ((n = rt_obj__read_line(f, &line, &cap)) == -1) break;
        lineno++;
        if (n == -2) {
            snprintf(err, err_size, "%s:%ld: out of memory for a line this long", path, lineno);
            ok = 0;
            break;
        }
        s = rt_obj__skip_space(line);
        if (s[0] == 'v' && (s[1] == 0 || isspace((unsigned char)s[1])))
            ok = rt_obj__vertex(s + 1, m, &e);
        else if (s[0] == 'f' && (s[1] == 0 || isspace((unsigned char)s[1])))
            ok = rt_obj__face(s + 1, m, &e);
        if (!ok) {
            snprintf(err, err_size, "%s:%ld:%ld: %s", path, lineno, (long)(e.at - line) + 1, e.why);
            break;
        }
    }
    if (ok && ferror(f)) {
        snprintf(err, err_size, "%s:%ld: read error: %s", path, lineno, strerror(errno));
        ok = 0;
    }
    if (ok && m->triangle_count == 0) {
        snprintf(err, err_size, "%s: found no faces, expected at least one f line", path);
        ok = 0;
    }
    free(line);
    fclose(f);
    if (!ok) rt_obj_free(m);
    return ok;
}

#endif /* RT_OBJ_IMPLEMENTED */
#endif /* RT_OBJ_IMPLEMENTATION */
