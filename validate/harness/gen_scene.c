/* gen_scene - writes the generated parts of the validation scenes as POV-Ray include files.

   usage:
     gen_scene bunny MODEL.obj OUT.inc        #declare Bunny = mesh2 {...}, smooth normals
     gen_scene mesh TRIANGLES OUT.inc         #declare Big_mesh = mesh2 {...}, a bumpy torus
     gen_scene spheres COUNT SEED OUT.inc     COUNT sphere {...} statements

   POV-Ray stores mesh vertices as single-precision floats, rt as doubles. So that both
   renderers see the same geometry, every coordinate written here is a multiple of 2^-14
   small enough to be exact in a float, printed with its exact decimal expansion. The
   random spheres use a fixed generator (splitmix64), so a seed always gives the same scene. */
#include <math.h>
#include <stdint.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#define RT_OBJ_STATIC
#define RT_OBJ_IMPLEMENTATION
#include "../../examples/rt_obj.h"

#define GEN_PI 3.14159265358979323846
#define QUANTUM 16384.0 /* 2^14 */

/* Rounds to a multiple of 2^-14; |v| < 2^9 keeps it within a float's 24 bits. */
static double quantise(double v) { return floor(v * QUANTUM + 0.5) / QUANTUM; }

/* The exact decimal expansion of a multiple of 2^-14: at most 14 fractional digits,
   trailing zeros removed. */
static void put_exact(FILE *f, double v)
{
    char buf[64];
    size_t n;
    snprintf(buf, sizeof buf, "%.14f", v);
    n = strlen(buf);
    while (n > 1 && buf[n - 1] == '0') buf[--n] = '\0';
    if (n > 1 && buf[n - 1] == '.') buf[--n] = '\0';
    if (!strcmp(buf, "-0")) strcpy(buf, "0");
    fputs(buf, f);
}

static void put_vec(FILE *f, const double *v)
{
    fputc('<', f);
    put_exact(f, v[0]);
    fputc(',', f);
    put_exact(f, v[1]);
    fputc(',', f);
    put_exact(f, v[2]);
    fputc('>', f);
}

typedef struct mesh {
    double *v;       /* 3 per vertex */
    size_t nv, cap_v;
    uint32_t *f;     /* 3 per triangle */
    size_t nf, cap_f;
} mesh;

static int grow(void **p, size_t *cap, size_t need, size_t elem)
{
    void *q;
    size_t c = *cap ? *cap : 1024;
    if (need <= *cap) return 0;
    while (c < need) c *= 2;
    q = realloc(*p, c * elem);
    if (!q) return -1;
    *p = q;
    *cap = c;
    return 0;
}

static int add_vertex(mesh *m, double x, double y, double z)
{
    if (!(fabs(x) < 500 && fabs(y) < 500 && fabs(z) < 500)) return -1;
    if (grow((void **)&m->v, &m->cap_v, 3 * (m->nv + 1), sizeof(double))) return -1;
    m->v[3 * m->nv] = quantise(x);
    m->v[3 * m->nv + 1] = quantise(y);
    m->v[3 * m->nv + 2] = quantise(z);
    m->nv++;
    return 0;
}

static int add_face(mesh *m, uint32_t a, uint32_t b, uint32_t c)
{
    if (grow((void **)&m->f, &m->cap_f, 3 * (m->nf + 1), sizeof(uint32_t))) return -1;
    m->f[3 * m->nf] = a;
    m->f[3 * m->nf + 1] = b;
    m->f[3 * m->nf + 2] = c;
    m->nf++;
    return 0;
}

/* Reads an OBJ file with examples/rt_obj.h and rounds its vertices as add_vertex() does. */
static int read_obj(const char *path, mesh *m)
{
    rt_obj_mesh o;
    char err[1200];
    size_t i;
    int failed = 0;
    if (!rt_obj_load(path, &o, err, sizeof err)) {
        fprintf(stderr, "gen_scene: %s\n", err);
        return -1;
    }
    for (i = 0; i < o.vertex_count && !failed; i++) {
        const double *v = o.positions + 3 * i;
        if (!(fabs(v[0]) < 500 && fabs(v[1]) < 500 && fabs(v[2]) < 500)) {
            fprintf(stderr, "gen_scene: %s: vertex %lu is (%g, %g, %g), expected coordinates below "
                    "500 in size (where steps of 2^-14 are exact in a float)\n", path,
                    (unsigned long)i + 1, v[0], v[1], v[2]);
            failed = 1;
        } else if (add_vertex(m, v[0], v[1], v[2])) {
            fprintf(stderr, "gen_scene: %s: out of memory\n", path);
            failed = 1;
        }
    }
    for (i = 0; i < o.triangle_count && !failed; i++)
        failed = add_face(m, o.indices[3 * i], o.indices[3 * i + 1], o.indices[3 * i + 2]) != 0;
    rt_obj_free(&o);
    return failed ? -1 : 0;
}

static void cross(const double *a, const double *b, const double *c, double *n)
{
    double u[3], v[3];
    int i;
    for (i = 0; i < 3; i++) {
        u[i] = b[i] - a[i];
        v[i] = c[i] - a[i];
    }
    n[0] = u[1] * v[2] - u[2] * v[1];
    n[1] = u[2] * v[0] - u[0] * v[2];
    n[2] = u[0] * v[1] - u[1] * v[0];
}

/* Writes #declare NAME = mesh2 {...}. With smooth, vertex normals are the area-weighted
   sums of the face normals (faces whose vertex normals would straddle their own plane are
   rare on a scan and POV-Ray, like rt, keeps them in a mesh). */
static int write_mesh2(const char *path, const char *name, const mesh *m, int smooth)
{
    FILE *f = fopen(path, "w");
    double *nrm = NULL;
    size_t i;
    if (!f) {
        fprintf(stderr, "gen_scene: %s: cannot write\n", path);
        return -1;
    }
    if (smooth) {
        nrm = (double *)calloc(3 * m->nv, sizeof(double));
        if (!nrm) {
            fclose(f);
            return -1;
        }
        for (i = 0; i < m->nf; i++) {
            const uint32_t *t = m->f + 3 * i;
            double n[3];
            int k, j;
            cross(m->v + 3 * t[0], m->v + 3 * t[1], m->v + 3 * t[2], n);
            for (k = 0; k < 3; k++)
                for (j = 0; j < 3; j++) nrm[3 * t[k] + j] += n[j];
        }
    }
    fprintf(f, "// generated by gen_scene: %lu vertices, %lu triangles\n#declare %s = mesh2 {\n"
               "  vertex_vectors { %lu",
            (unsigned long)m->nv, (unsigned long)m->nf, name, (unsigned long)m->nv);
    for (i = 0; i < m->nv; i++) {
        fputs(i % 4 ? ", " : ",\n    ", f);
        put_vec(f, m->v + 3 * i);
    }
    fputs("\n  }\n", f);
    if (smooth) {
        fprintf(f, "  normal_vectors { %lu", (unsigned long)m->nv);
        for (i = 0; i < m->nv; i++) {
            double *n = nrm + 3 * i, len = sqrt(n[0] * n[0] + n[1] * n[1] + n[2] * n[2]);
            if (len == 0.0) n[1] = len = 1.0; /* an unused vertex */
            fprintf(f, "%s<%.9g,%.9g,%.9g>", i % 3 ? ", " : ",\n    ", n[0] / len, n[1] / len,
                    n[2] / len);
        }
        fputs("\n  }\n", f);
    }
    fprintf(f, "  face_indices { %lu", (unsigned long)m->nf);
    for (i = 0; i < m->nf; i++)
        fprintf(f, "%s<%lu,%lu,%lu>", i % 6 ? ", " : ",\n    ", (unsigned long)m->f[3 * i],
                (unsigned long)m->f[3 * i + 1], (unsigned long)m->f[3 * i + 2]);
    fputs("\n  }\n}\n", f);
    free(nrm);
    if (fclose(f) != 0) {
        fprintf(stderr, "gen_scene: %s: write failed\n", path);
        return -1;
    }
    return 0;
}

/* A torus with a rippled tube, nu x nv quads split into 2 triangles each. */
static int make_torus(mesh *m, long triangles)
{
    long nu, nv, i, j;
    nv = (long)floor(sqrt((double)triangles / 8.0)); /* nu = 4 nv: the ring is longer */
    if (nv < 3) nv = 3;
    nu = (triangles + 2 * nv - 1) / (2 * nv);
    if (nu < 3) nu = 3;
    for (i = 0; i < nu; i++) {
        double u = 2.0 * GEN_PI * i / nu;
        for (j = 0; j < nv; j++) {
            double v = 2.0 * GEN_PI * j / nv;
            double r = 0.45 + 0.06 * sin(7.0 * u) * cos(3.0 * v) + 0.03 * sin(23.0 * u + 5.0 * v);
            double rr = 1.3 + r * cos(v);
            if (add_vertex(m, rr * cos(u), r * sin(v), rr * sin(u))) return -1;
        }
    }
    for (i = 0; i < nu; i++) {
        for (j = 0; j < nv; j++) {
            uint32_t a = (uint32_t)(i * nv + j), b = (uint32_t)(((i + 1) % nu) * nv + j);
            uint32_t c = (uint32_t)(((i + 1) % nu) * nv + (j + 1) % nv),
                     d = (uint32_t)(i * nv + (j + 1) % nv);
            if (add_face(m, a, b, c) || add_face(m, a, c, d)) return -1;
        }
    }
    return 0;
}

static uint64_t splitmix64(uint64_t *s)
{
    uint64_t z = (*s += 0x9e3779b97f4a7c15ull);
    z = (z ^ (z >> 30)) * 0xbf58476d1ce4e5b9ull;
    z = (z ^ (z >> 27)) * 0x94d049bb133111ebull;
    return z ^ (z >> 31);
}

static double uniform(uint64_t *s) { return (double)(splitmix64(s) >> 11) / 9007199254740992.0; }

/* COUNT spheres resting on or floating over the floor y = 0 in a 40 x 40 field, of a few
   finishes: matte (most), shiny, mirror and glass. */
static int write_spheres(const char *path, long count, uint64_t seed)
{
    FILE *f = fopen(path, "w");
    long i;
    if (!f) {
        fprintf(stderr, "gen_scene: %s: cannot write\n", path);
        return -1;
    }
    fprintf(f, "// generated by gen_scene: %ld spheres, seed %lu\n", count, (unsigned long)seed);
    for (i = 0; i < count; i++) {
        double c[3], r, kind, col[3];
        int k;
        r = quantise(0.05 + 0.25 * uniform(&seed) * uniform(&seed));
        c[0] = quantise(-20.0 + 40.0 * uniform(&seed));
        c[2] = quantise(-20.0 + 40.0 * uniform(&seed));
        c[1] = quantise(r + (uniform(&seed) < 0.2 ? 2.0 * uniform(&seed) : 0.0) + 0.002);
        for (k = 0; k < 3; k++) col[k] = 0.1 + 0.85 * uniform(&seed);
        kind = uniform(&seed);
        fputs("sphere { ", f);
        put_vec(f, c);
        fputs(", ", f);
        put_exact(f, r);
        if (kind < 0.70)
            fprintf(f, " pigment { rgb <%.3f,%.3f,%.3f> } finish { S_matte } }\n", col[0], col[1], col[2]);
        else if (kind < 0.85)
            fprintf(f, " pigment { rgb <%.3f,%.3f,%.3f> } finish { S_shiny } }\n", col[0], col[1], col[2]);
        else if (kind < 0.95)
            fprintf(f, " pigment { rgb <%.3f,%.3f,%.3f> } finish { S_mirror } }\n", col[0], col[1], col[2]);
        else
            fprintf(f, " pigment { rgbf <%.3f,%.3f,%.3f,0.9> } finish { S_glass } interior { ior 1.5 } }\n",
                    col[0], col[1], col[2]);
    }
    if (fclose(f) != 0) {
        fprintf(stderr, "gen_scene: %s: write failed\n", path);
        return -1;
    }
    return 0;
}

static void usage(void)
{
    fputs("usage: gen_scene bunny MODEL.obj OUT.inc\n"
          "       gen_scene mesh TRIANGLES OUT.inc\n"
          "       gen_scene spheres COUNT SEED OUT.inc\n", stderr);
}

int main(int argc, char **argv)
{
    mesh m;
    int rc = 1;
    memset(&m, 0, sizeof m);
    if (argc == 4 && !strcmp(argv[1], "bunny")) {
        rc = read_obj(argv[2], &m) || write_mesh2(argv[3], "Bunny", &m, 1);
    } else if (argc == 4 && !strcmp(argv[1], "mesh")) {
        long n = atol(argv[2]);
        if (n < 18 || n > 100000000L) {
            fprintf(stderr, "gen_scene: TRIANGLES must be 18 .. 1e8\n");
            return 1;
        }
        rc = make_torus(&m, n) || write_mesh2(argv[3], "Big_mesh", &m, 0);
    } else if (argc == 5 && !strcmp(argv[1], "spheres")) {
        long n = atol(argv[2]);
        if (n < 1 || n > 10000000L) {
            fprintf(stderr, "gen_scene: COUNT must be 1 .. 1e7\n");
            return 1;
        }
        rc = write_spheres(argv[4], n, (uint64_t)strtoull(argv[3], NULL, 10));
    } else {
        usage();
        return 2;
    }
    free(m.v);
    free(m.f);
    return rc ? 1 : 0;
}
