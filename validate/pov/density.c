/* density.c - the density_file pattern: `density_file df3 "file" [interpolate N]`, the voxels
   of a POV-Ray df3 file as a pattern.

   A df3 file is a header of three big-endian 16-bit sizes (x, y, z) and then x y z voxels,
   x running fastest, then y, then z; each voxel takes 1, 2 or 4 bytes (big-endian), which
   the file's size tells: its length after the header is x y z times that. A voxel's value
   is its number over the largest such number (255, 65535 or 4294967295).

   The pattern maps the unit cube [0,1)^3 onto the grid (point x to voxel x * nx); outside
   it the value is 0. interpolate 0 (the default) takes the voxel under the point;
   1 blends the eight voxels from the one under the point to the next ones (trilinear, the
   next one past the last wrapping to the first); 2 the 4x4x4 voxels around it, one before
   to two after (wrapping as pv_neighbour says), by Catmull-Rom cubics along z, then y,
   then x, the z and y results kept as floats. `interpolate` may also follow later among the pattern's
   modifiers. */
#include "pv.h"

#include <math.h>
#include <string.h>

typedef struct pv_density {
    int nx, ny, nz;
    int interpolate;               /* 0, 1 or 2 */
    const double *v;               /* nx ny nz values, 0..1; shared by copies */
} pv_density;

static double pv_voxel(const pv_density *d, size_t x, size_t y, size_t z)
{
    return d->v[(z * (size_t)d->ny + y) * (size_t)d->nx + x];
}

/* the Catmull-Rom cubic through b (t = 0) and c (t = 1), a and d beside them */
static double pv_cubic4(double t, double a, double b, double c, double d)
{
    double m0 = (c - a) * 0.5, m1 = (d - b) * 0.5;
    double e = 2.0 * (b - c) + m0 + m1, f = -3.0 * (b - c) - 2.0 * m0 - m1;
    return ((e * t + f) * t + m0) * t + b;
}

/* Voxel k - 1 + i of n for the tricubic blend, as POV-Ray's 64-bit builds find it: the
   index in 64-bit unsigned arithmetic, then modulo n, so that the voxel before the first is
   (2^64 - 1) mod n, which is the last one only where n is a power of two (renders of grids
   of 3, 4 and 5 voxels a side agree). */
static size_t pv_neighbour(size_t k, int i, int n)
{
    return (size_t)(((unsigned long long)k + (unsigned long long)i - 1u) % (unsigned long long)n);
}

static double pv_density_value(const void *fn, double px, double py, double pz)
{
    const pv_density *d = (const pv_density *)fn;
    double x = px * d->nx, y = py * d->ny, z = pz * d->nz, v;
    size_t x1, y1, z1;
    if (!(px >= 0 && px < 1 && py >= 0 && py < 1 && pz >= 0 && pz < 1)) return 0;
    x1 = (size_t)x; y1 = (size_t)y; z1 = (size_t)z;
    /* rounding can put a point just under 1 on the cell past the last */
    if (x1 >= (size_t)d->nx) x1 = (size_t)d->nx - 1;
    if (y1 >= (size_t)d->ny) y1 = (size_t)d->ny - 1;
    if (z1 >= (size_t)d->nz) z1 = (size_t)d->nz - 1;
    if (d->interpolate == 0) return pv_voxel(d, x1, y1, z1);
    x -= floor(x); y -= floor(y); z -= floor(z);
    if (d->interpolate == 1) {
        size_t x2 = (x1 + 1) % (size_t)d->nx, y2 = (y1 + 1) % (size_t)d->ny, z2 = (z1 + 1) % (size_t)d->nz;
        double xi = 1 - x, yi = 1 - y;
        v = ((pv_voxel(d, x1, y1, z1) * xi + pv_voxel(d, x2, y1, z1) * x) * yi +
             (pv_voxel(d, x1, y2, z1) * xi + pv_voxel(d, x2, y2, z1) * x) * y) * (1 - z) +
            ((pv_voxel(d, x1, y1, z2) * xi + pv_voxel(d, x2, y1, z2) * x) * yi +
             (pv_voxel(d, x1, y2, z2) * xi + pv_voxel(d, x2, y2, z2) * x) * y) * z;
    } else {
        size_t zk[4];
        float plane[4][4], row[4];
        int i, j;
        for (i = 0; i < 4; i++) zk[i] = pv_neighbour(z1, i, d->nz);
        for (i = 0; i < 4; i++) {
            size_t xi = pv_neighbour(x1, i, d->nx);
            for (j = 0; j < 4; j++) {
                size_t yj = pv_neighbour(y1, j, d->ny);
                plane[i][j] = (float)pv_cubic4(z, pv_voxel(d, xi, yj, zk[0]), pv_voxel(d, xi, yj, zk[1]),
                                               pv_voxel(d, xi, yj, zk[2]), pv_voxel(d, xi, yj, zk[3]));
            }
        }
        for (i = 0; i < 4; i++) row[i] = (float)pv_cubic4(y, plane[i][0], plane[i][1], plane[i][2], plane[i][3]);
        v = pv_cubic4(x, row[0], row[1], row[2], row[3]);
    }
    return v < 0 ? 0 : v;
}

static int pv_interpolation(pv_parser *P)
{
    pv_pos pos;
    double v;
    pv_next(P);
    pos = P->tok.pos;
    pv_unget(P);
    v = pv_float(P);
    if (v != 0 && v != 1 && v != 2)
        pv_fail(P, &pos, "density_file's interpolate must be 0, 1 or 2 (have %g)", v);
    return (int)v;
}

/* The file's voxels as values 0..1 (kept with the scene); *pos the file name's place. */
static const double *pv_df3_read(pv_parser *P, const pv_pos *pos, const char *name, int *nx, int *ny, int *nz)
{
    size_t len, n, i, bytes;
    const unsigned char *b;
    char *buf = pv_find_file(P, pos, name, "density", &len);
    double *v, max;
    b = (const unsigned char *)buf;
    if (len < 6) pv_fail(P, pos, "%s: a df3 file needs a 6-byte header (the file has %lu bytes)", name, (unsigned long)len);
    *nx = b[0] << 8 | b[1];
    *ny = b[2] << 8 | b[3];
    *nz = b[4] << 8 | b[5];
    n = (size_t)*nx * *ny * *nz;
    if (n == 0) pv_fail(P, pos, "%s: the df3 file's size is %d x %d x %d (none may be 0)", name, *nx, *ny, *nz);
    len -= 6;
    if (len == n) bytes = 1;
    else if (len == 2 * n) bytes = 2;
    else if (len == 4 * n) bytes = 4;
    else if (len < n)
        pv_fail(P, pos, "%s: the df3 file ends early: %d x %d x %d voxels need %lu bytes after the header, it has %lu",
                name, *nx, *ny, *nz, (unsigned long)n, (unsigned long)len);
    else
        pv_fail(P, pos, "%s: the df3 file's %lu bytes after the header are not 1, 2 or 4 per voxel of %d x %d x %d",
                name, (unsigned long)len, *nx, *ny, *nz);
    v = (double *)pv_keep(P, n * sizeof *v);
    max = bytes == 1 ? 255.0 : bytes == 2 ? 65535.0 : 4294967295.0;
    b += 6;
    for (i = 0; i < n; i++, b += bytes) {
        unsigned long u = 0;
        size_t k;
        for (k = 0; k < bytes; k++) u = u << 8 | b[k];
        v[i] = (double)u / max;
    }
    pv_free(P, buf);
    return v;
}

void pv_density_args(pv_parser *P, pov_pattern *pat)
{
    pv_density *d = (pv_density *)pv_keep(P, sizeof *d);
    pv_pos pos;
    char *name;
    pv_next(P);
    if (P->tok.type != TK_KW || P->tok.kw != K_df3) pv_expected(P, "df3 after density_file");
    pv_next(P);
    pos = P->tok.pos;
    pv_unget(P);
    name = pv_string(P);
    d->v = pv_df3_read(P, &pos, name, &d->nx, &d->ny, &d->nz);
    pv_free(P, name);
    pv_next(P);
    if (P->tok.type == TK_KW && P->tok.kw == K_interpolate) d->interpolate = pv_interpolation(P);
    else pv_unget(P);
    pat->function = pv_density_value;
    pat->fn = d;
}

void pv_density_interpolate(pv_parser *P, pov_pattern *pat, const pv_pos *pos)
{
    pv_density *d;
    if (pat->kind != POV_PAT_DENSITY || !pat->fn)
        pv_fail(P, pos, "interpolate here is only for a density_file pattern");
    /* a copy: the pattern may be a declared one's, which keeps its own */
    d = (pv_density *)pv_keep(P, sizeof *d);
    *d = *(const pv_density *)pat->fn;
    d->interpolate = pv_interpolation(P);
    pat->fn = d;
}
