/* stab.h - the harness of rt's numerical-stability suite (tests/stability).

   The suite is one program, stab.c, built once in double and once with -DRT_FLOAT, and
   under several compilers and flags (see run.sh). Each case prints rows

       ROW <tab> id <tab> criterion <tab> build <tab> verdict <tab> figure <tab> bar <tab> note

   that run.sh gathers into one table. verdict is pass, fail or info (a measurement that is
   not a test of rt, e.g. how POV-Ray does where it is known to be wrong). A float row that
   fails for a reason inherent in single precision carries a note starting "float:".

   References are computed from the very rt_real values handed to rt (the same rounded
   inputs) in __float128, or in long double where that decides beyond doubt and in
   __float128 otherwise (r_ray_tri), or by brute force (brute.c: rt.h built without its
   BVH). rt.h's implementation is its own translation unit (rt_impl.c). Everything is
   seeded: two runs print the same table. */
#ifndef STAB_H
#define STAB_H

#include <float.h>
#include <math.h>
#include <stdarg.h>
#include <stdint.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "rt.h"

#ifdef RT_FLOAT
#define BUILD "float"
#define R_EPS FLT_EPSILON
#define R_HUGE FLT_MAX
#else
#define BUILD "double"
#define R_EPS DBL_EPSILON
#define R_HUGE DBL_MAX
#endif

/* small helpers on rt_vec3 (the tests do not use rt.h's private ones) */
static inline rt_real vcomp(rt_vec3 a, int i) { return i == 0 ? a.x : i == 1 ? a.y : a.z; }
static inline int vfinite(rt_vec3 a) { return isfinite((double)a.x) && isfinite((double)a.y) && isfinite((double)a.z); }
static inline double vlen(rt_vec3 a) { return sqrt((double)a.x * a.x + (double)a.y * a.y + (double)a.z * a.z); }

/* ---- options ---- */
extern int g_quick;      /* smaller ray counts (the make test run) */
extern int g_pov;        /* render with POV-Ray and compare */
extern const char *g_only;

extern int g_medium;     /* the big sweeps (1e5 and more) divided by 10 (the other builds) */
/* full-size count, divided by `quick_div` in a quick run (never below 1) */
long sz(long full, long quick_div);

/* ---- rows ---- */
enum { V_FAIL = 0, V_PASS = 1, V_INFO = 2 };
#if defined(__GNUC__) || defined(__clang__)
#define STAB_PRINTF(a, b) __attribute__((format(printf, a, b)))
#else
#define STAB_PRINTF(a, b)
#endif
/* One table row. `build` is NULL for this build (double/float), or e.g. "povray". */
void row(const char *id, const char *crit, const char *build, int verdict, const char *bar,
         const char *note, const char *fig, ...) STAB_PRINTF(7, 8);
/* the note of a float row that fails for a reason inherent in single precision */
#ifdef RT_FLOAT
#define FLOAT_WHY(why) ("float: " why)
#else
#define FLOAT_WHY(why) ""
#endif

/* ---- random numbers: xoshiro256** seeded by splitmix64 ---- */
typedef struct rng { uint64_t s[4]; } rng;
void rng_seed(rng *r, uint64_t seed);
uint64_t rng_next(rng *r);
double rng_u(rng *r);                      /* [0, 1) */
double rng_range(rng *r, double a, double b);
rt_vec3 rng_unit(rng *r);                  /* uniform on the unit sphere (double, rounded) */
void rng_unit_d(rng *r, double v[3]);

/* ---- double helpers (the tests' own arithmetic, before rounding to rt_real) ---- */
typedef struct dv { double x, y, z; } dv;
dv dv3(double x, double y, double z);
dv dv_add(dv a, dv b);
dv dv_sub(dv a, dv b);
dv dv_mul(dv a, double s);
double dv_dot(dv a, dv b);
dv dv_cross(dv a, dv b);
double dv_len(dv a);
dv dv_norm(dv a);
dv dv_of(rt_vec3 a);
rt_vec3 rv(dv a);                          /* rounded to rt_real */
void dv_basis(dv n, dv *e1, dv *e2);       /* an orthonormal pair perpendicular to unit n */

/* ---- quad-precision references ---- */
#if defined(__GNUC__) || defined(__clang__)
__extension__ typedef __float128 qf;
#else
#error "the references need __float128 (GCC or Clang)"
#endif
typedef struct qv { qf x, y, z; } qv;
qf q_sqrt(qf x);
qf q_abs(qf x);
qv qv_of(rt_vec3 a);
qv qv3(qf x, qf y, qf z);
qv qv_add(qv a, qv b);
qv qv_sub(qv a, qv b);
qv qv_mul(qv a, qf s);
qf qv_dot(qv a, qv b);
qv qv_cross(qv a, qv b);
qf qv_len(qv a);
qv qv_norm(qv a);
/* Ray o + t d against triangle abc, exactly enough: 1 if the line crosses the closed
   triangle at t > 0; *t the distance; m[i] the |triple product| of the edge opposite
   corner i (m[2]: edge ab), scaled by |d| and the two corner distances: dimensionless,
   and within a few R_EPS of 0 the decision is rounding. */
int q_ray_tri(qv o, qv d, qv a, qv b, qv c, qf *t, qf m[3]);
/* The same from rt_real inputs, in long double where that decides it beyond doubt (every
   margin above 1e-15), else in __float128: the fast path of the bulk ray sets. */
int r_ray_tri(rt_vec3 o, rt_vec3 d, rt_vec3 a, rt_vec3 b, rt_vec3 c, double *t, double m[3]);
/* ... where the sign on edge ab (m[2]) may be wrong within rounding: a ray aimed at a
   shared edge, whose other triangle takes it if this one does not */
int r_ray_tri_shared(rt_vec3 o, rt_vec3 d, rt_vec3 a, rt_vec3 b, rt_vec3 c, double *t, double m[3]);
/* the sign of (a - o) . ((b - o) x (c - o)), exact in the same way */
int r_orient(rt_vec3 o, rt_vec3 a, rt_vec3 b, rt_vec3 c);
/* Ray o + t d against sphere (c, r): both roots, *rel = (dist - r) / r of the line. */
int q_ray_sphere(qv o, qv d, qv c, qf r, qf *t0, qf *t1, qf *rel);

/* ---- scene descriptions shared by rt and POV-Ray ---- */
enum { SD_SPHERE, SD_TRI, SD_PLANE, SD_BOX };
typedef struct sd_obj {
    int kind;
    rt_vec3 p[3];                  /* sphere: p[0] centre; triangle: corners; plane: p[0] normal;
                                      box: p[0], p[1] corners (rt: a closed mesh, POV-Ray: box) */
    rt_real r;                     /* sphere radius; plane distance */
    int mat;
    unsigned flags;                /* RT_OBJECT_NO_SHADOW */
    int no_image;                  /* hidden from camera rays (rt: the closest-hit program) */
} sd_obj;
typedef struct sd {
    rt_material mat[16];
    int nmat;
    sd_obj *obj;
    int nobj, cap;
    rt_light light[4];
    int nlight;
    rt_camera cam;
    int cam_ortho;
    rt_settings set;
    int rt_ids[1];                 /* unused; see sd_build */
} sd;
void sd_init(sd *s);
void sd_free(sd *s);
int sd_mat(sd *s, rt_material m);
int sd_sphere(sd *s, rt_vec3 c, rt_real r, int mat);
int sd_tri(sd *s, rt_vec3 a, rt_vec3 b, rt_vec3 c, int mat);
int sd_plane(sd *s, rt_vec3 n, rt_real d, int mat);
int sd_box(sd *s, rt_vec3 lo, rt_vec3 hi, int mat);
void sd_light(sd *s, rt_vec3 p, float intensity);
/* perspective camera from location, look_at, horizontal angle (degrees), square image */
int sd_cam(sd *s, rt_vec3 loc, rt_vec3 look, double angle);
/* the same with right of length rlen (POV-Ray's default camera has 1.33) */
int sd_cam_r(sd *s, rt_vec3 loc, rt_vec3 look, double angle, double rlen);
/* camera with explicit vectors (as rt_camera_desc: zero fields mean POV-Ray's defaults) */
int sd_cam_vec(sd *s, int ortho, rt_vec3 loc, rt_vec3 dir, rt_vec3 right, rt_vec3 up);
/* rt scene of the description; *ids (may be NULL) gets the rt object id of each object,
   -1 where rt rejected it. NULL on failure. */
rt_scene *sd_build(const sd *s, int *ids);

/* materials */
rt_material m_flat(float r, float g, float b);           /* emission only: a flat colour */
rt_material m_diffuse(float r, float g, float b);        /* diffuse 1, ambient 0 */
rt_material m_mirror(float refl);                        /* black, reflection refl */
rt_material m_glass(float ior);                          /* transmit 1, ior */
rt_material m_checker(float r0, float g0, float b0, float r1, float g1, float b1, double scale,
                      int flat);

/* ---- rendering ---- */
/* rt_render of the described scene's camera; counts non-finite pixels suite-wide.
   prog may be NULL. The image is malloc'd (w*h*3). */
float *render(const rt_scene *scene, const sd *s, int w, int h, const rt_programs *prog);
extern long g_px_total, g_px_nonfinite;
/* the hidden-object programs: objects with no_image are skipped by camera rays */
rt_programs prog_no_image(const int *hidden, int nhidden);
/* classification by the nearest palette colour (max-channel distance <= tol), else -1 */
int px_class(const float *px, const float (*pal)[3], int npal, float tol);
long count_class(const float *img, int w, int h, const float (*pal)[3], int npal, float tol, int k);
long count_diff_class(const float *a, const float *b, int w, int h, const float (*pal)[3], int npal,
                      float tol);
/* pixels whose channels differ by more than tol */
long count_diff(const float *a, const float *b, int w, int h, float tol);
long count_nonfinite(const float *img, int w, int h);

/* ---- POV-Ray: a batch of renders run in parallel ---- */
int pov_add(const char *name, const sd *s, int w, int h, const char *extra);
void pov_run(void);
const float *pov_img(int job);             /* NULL if POV-Ray failed */
const char *pov_error(int job);
void pov_cleanup(void);

/* ---- time ---- */
double now(void);

#endif
