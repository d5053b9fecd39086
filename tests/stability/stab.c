/* stab.c - rt's numerical-stability suite: 36 stiff and extreme cases, A1-J4 (A: triangles
   and the BVH, B: spheres, C: planes, D: secondary rays and self-intersection, E: extreme
   ranges and the camera, F: refraction and recursion, G: data hygiene, H: coincident
   surfaces, I: the torus of examples/rt_shapes.h, J: its CSG (rt_csg.h), blob, lathe and
   quartic; each case_*.c says what it asks and why), measured through rt.h's public API.

   Usage: stab [--quick | --medium] [--pov] [--only=ID[,ID...]]
     --quick   smaller ray counts (what make test runs)
     --medium  the sweeps of 1e5 rays and more at a tenth (the builds compared with it)
     --pov     also render with POV-Ray 3.7 (povray on PATH) and compare, or measure how far
               POV-Ray is off where it is known to be wrong
   Prints ROW lines (see stab.h); run.sh turns them into the table. The exit status is 0;
   the verdicts are judged by run.sh. */
#define _POSIX_C_SOURCE 200809L
#include "rt.h"
#define RT_IMAGE_IMPLEMENTATION
#define RT_IMAGE_STATIC
#include "rt_image.h"
#include "stab.h"
#include "brute.h"

#include <fenv.h>
#include <time.h>
#include <unistd.h>
#include <sys/types.h>
#include <sys/wait.h>

int g_quick = 0, g_pov = 0;
const char *g_only = NULL;
long g_px_total = 0, g_px_nonfinite = 0;

int g_medium = 0;

long sz(long full, long quick_div)
{
    long n = g_quick ? full / quick_div : g_medium && full >= 100000 ? full / 10 : full;
    return n < 1 ? 1 : n;
}

double now(void)
{
    struct timespec ts;
    clock_gettime(CLOCK_MONOTONIC, &ts);
    return (double)ts.tv_sec + 1e-9 * (double)ts.tv_nsec;
}

/* ---- rows ---- */
static void clean(char *s)
{
    for (; *s; s++)
        if (*s == '\t' || *s == '\n') *s = ' ';
}

void row(const char *id, const char *crit, const char *build, int verdict, const char *bar,
         const char *note, const char *fig, ...)
{
    char f[512], c[256], b[256], n[512];
    va_list ap;
    va_start(ap, fig);
    vsnprintf(f, sizeof f, fig, ap);
    va_end(ap);
    snprintf(c, sizeof c, "%s", crit);
    snprintf(b, sizeof b, "%s", bar ? bar : "");
    snprintf(n, sizeof n, "%s", note ? note : "");
    clean(f); clean(c); clean(b); clean(n);
    printf("ROW\t%s\t%s\t%s\t%s\t%s\t%s\t%s\n", id, c, build ? build : BUILD,
           verdict == V_PASS ? "pass" : verdict == V_FAIL ? "fail" : "info", f, b, n);
    fflush(stdout);
}

/* ---- random numbers ---- */
static uint64_t splitmix(uint64_t *x)
{
    uint64_t z = (*x += 0x9e3779b97f4a7c15ull);
    z = (z ^ (z >> 30)) * 0xbf58476d1ce4e5b9ull;
    z = (z ^ (z >> 27)) * 0x94d049bb133111ebull;
    return z ^ (z >> 31);
}
void rng_seed(rng *r, uint64_t seed)
{
    int i;
    for (i = 0; i < 4; i++) r->s[i] = splitmix(&seed);
}
static uint64_t rotl(uint64_t x, int k) { return (x << k) | (x >> (64 - k)); }
uint64_t rng_next(rng *r)
{
    uint64_t *s = r->s, res = rotl(s[1] * 5, 7) * 9, t = s[1] << 17;
    s[2] ^= s[0]; s[3] ^= s[1]; s[1] ^= s[2]; s[0] ^= s[3];
    s[2] ^= t; s[3] = rotl(s[3], 45);
    return res;
}
double rng_u(rng *r) { return (double)(rng_next(r) >> 11) * (1.0 / 9007199254740992.0); }
double rng_range(rng *r, double a, double b) { return a + (b - a) * rng_u(r); }
void rng_unit_d(rng *r, double v[3])
{
    double z = rng_range(r, -1, 1), ph = rng_range(r, 0, 6.283185307179586), s = sqrt(1 - z * z);
    v[0] = s * cos(ph); v[1] = s * sin(ph); v[2] = z;
}
rt_vec3 rng_unit(rng *r)
{
    double v[3];
    rng_unit_d(r, v);
    return rt_vec(v[0], v[1], v[2]);
}

/* ---- doubles ---- */
dv dv3(double x, double y, double z) { dv v; v.x = x; v.y = y; v.z = z; return v; }
dv dv_add(dv a, dv b) { return dv3(a.x + b.x, a.y + b.y, a.z + b.z); }
dv dv_sub(dv a, dv b) { return dv3(a.x - b.x, a.y - b.y, a.z - b.z); }
dv dv_mul(dv a, double s) { return dv3(a.x * s, a.y * s, a.z * s); }
double dv_dot(dv a, dv b) { return a.x * b.x + a.y * b.y + a.z * b.z; }
dv dv_cross(dv a, dv b) { return dv3(a.y * b.z - a.z * b.y, a.z * b.x - a.x * b.z, a.x * b.y - a.y * b.x); }
double dv_len(dv a) { return sqrt(dv_dot(a, a)); }
dv dv_norm(dv a) { return dv_mul(a, 1 / dv_len(a)); }
dv dv_of(rt_vec3 a) { return dv3(a.x, a.y, a.z); }
rt_vec3 rv(dv a) { return rt_vec((rt_real)a.x, (rt_real)a.y, (rt_real)a.z); }
void dv_basis(dv n, dv *e1, dv *e2)
{
    dv a = fabs(n.x) < 0.6 ? dv3(1, 0, 0) : dv3(0, 1, 0);
    *e1 = dv_norm(dv_cross(n, a));
    *e2 = dv_cross(n, *e1);
}

/* ---- quad precision ---- */
qf q_abs(qf x) { return x < 0 ? -x : x; }
qf q_sqrt(qf x)
{
    qf y;
    if (!(x > 0)) return x == 0 ? x : (qf)NAN;
    y = (qf)sqrtl((long double)x);          /* 64 good bits; two Newton steps give 113 */
    y = (y + x / y) / 2;
    y = (y + x / y) / 2;
    return y;
}
qv qv3(qf x, qf y, qf z) { qv v; v.x = x; v.y = y; v.z = z; return v; }
qv qv_of(rt_vec3 a) { return qv3((qf)a.x, (qf)a.y, (qf)a.z); }
qv qv_add(qv a, qv b) { return qv3(a.x + b.x, a.y + b.y, a.z + b.z); }
qv qv_sub(qv a, qv b) { return qv3(a.x - b.x, a.y - b.y, a.z - b.z); }
qv qv_mul(qv a, qf s) { return qv3(a.x * s, a.y * s, a.z * s); }
qf qv_dot(qv a, qv b) { return a.x * b.x + a.y * b.y + a.z * b.z; }
qv qv_cross(qv a, qv b) { return qv3(a.y * b.z - a.z * b.y, a.z * b.x - a.x * b.z, a.x * b.y - a.y * b.x); }
qf qv_len(qv a) { return q_sqrt(qv_dot(a, a)); }
qv qv_norm(qv a) { return qv_mul(a, 1 / qv_len(a)); }

int q_ray_tri(qv o, qv d, qv a, qv b, qv c, qf *t, qf m[3])
{
    qv A = qv_sub(a, o), B = qv_sub(b, o), C = qv_sub(c, o), n;
    qf e0 = qv_dot(d, qv_cross(B, C)), e1 = qv_dot(d, qv_cross(C, A)), e2 = qv_dot(d, qv_cross(A, B));
    qf ld = qv_len(d), la = qv_len(A), lb = qv_len(B), lc = qv_len(C), den;
    m[0] = q_abs(e0) / (ld * lb * lc);
    m[1] = q_abs(e1) / (ld * lc * la);
    m[2] = q_abs(e2) / (ld * la * lb);
    n = qv_cross(qv_sub(b, a), qv_sub(c, a));
    den = qv_dot(d, n);
    *t = den != 0 ? qv_dot(A, n) / den : (qf)-1;
    if (den == 0) return 0;
    if ((e0 < 0 || e1 < 0 || e2 < 0) && (e0 > 0 || e1 > 0 || e2 > 0)) return 0;
    return *t > 0;
}

typedef long double ldr;
typedef struct lv { ldr x, y, z; } lv;
static lv lv3(rt_vec3 a) { lv v; v.x = a.x; v.y = a.y; v.z = a.z; return v; }
static lv lv_sub(lv a, lv b) { lv v; v.x = a.x - b.x; v.y = a.y - b.y; v.z = a.z - b.z; return v; }
static ldr lv_dot(lv a, lv b) { return a.x * b.x + a.y * b.y + a.z * b.z; }
static lv lv_cross(lv a, lv b)
{
    lv v;
    v.x = a.y * b.z - a.z * b.y; v.y = a.z * b.x - a.x * b.z; v.z = a.x * b.y - a.y * b.x;
    return v;
}
static ldr lv_len(lv a) { return sqrtl(lv_dot(a, a)); }

static int r_ray_tri_(rt_vec3 o, rt_vec3 d, rt_vec3 a, rt_vec3 b, rt_vec3 c, double *t, double m[3], int shared);
int r_ray_tri(rt_vec3 o, rt_vec3 d, rt_vec3 a, rt_vec3 b, rt_vec3 c, double *t, double m[3])
{
    return r_ray_tri_(o, d, a, b, c, t, m, 0);
}
int r_ray_tri_shared(rt_vec3 o, rt_vec3 d, rt_vec3 a, rt_vec3 b, rt_vec3 c, double *t, double m[3])
{
    return r_ray_tri_(o, d, a, b, c, t, m, 1);
}
static int r_ray_tri_(rt_vec3 o, rt_vec3 d, rt_vec3 a, rt_vec3 b, rt_vec3 c, double *t, double m[3], int shared)
{
    lv O = lv3(o), D = lv3(d), A = lv_sub(lv3(a), O), B = lv_sub(lv3(b), O), C = lv_sub(lv3(c), O), n;
    ldr e0 = lv_dot(D, lv_cross(B, C)), e1 = lv_dot(D, lv_cross(C, A)), e2 = lv_dot(D, lv_cross(A, B));
    ldr ld = lv_len(D), la = lv_len(A), lb = lv_len(B), lc = lv_len(C), den, tt;
    ldr m0 = fabsl(e0) / (ld * lb * lc), m1 = fabsl(e1) / (ld * lc * la), m2 = fabsl(e2) / (ld * la * lb);
    if (!(m0 > 1e-15L && m1 > 1e-15L && (shared || m2 > 1e-15L))) {
        qf qt, qm[3];
        int h = q_ray_tri(qv_of(o), qv_of(d), qv_of(a), qv_of(b), qv_of(c), &qt, qm);
        *t = (double)qt; m[0] = (double)qm[0]; m[1] = (double)qm[1]; m[2] = (double)qm[2];
        return h;
    }
    m[0] = (double)m0; m[1] = (double)m1; m[2] = (double)m2;
    n = lv_cross(lv_sub(lv3(b), lv3(a)), lv_sub(lv3(c), lv3(a)));
    den = lv_dot(D, n);
    tt = den != 0 ? lv_dot(A, n) / den : -1;
    *t = (double)tt;
    if (den == 0) return 0;
    if ((e0 < 0 || e1 < 0 || e2 < 0) && (e0 > 0 || e1 > 0 || e2 > 0)) return 0;
    return tt > 0;
}

int r_orient(rt_vec3 o, rt_vec3 a, rt_vec3 b, rt_vec3 c)
{
    lv O = lv3(o), A = lv_sub(lv3(a), O), B = lv_sub(lv3(b), O), C = lv_sub(lv3(c), O);
    ldr e = lv_dot(A, lv_cross(B, C));
    if (fabsl(e) > 1e-15L * lv_len(A) * lv_len(B) * lv_len(C)) return e > 0 ? 1 : -1;
    {
        qv qo = qv_of(o), qa = qv_sub(qv_of(a), qo), qb = qv_sub(qv_of(b), qo), qc = qv_sub(qv_of(c), qo);
        qf q = qv_dot(qa, qv_cross(qb, qc));
        return q > 0 ? 1 : q < 0 ? -1 : 0;
    }
}

int q_ray_sphere(qv o, qv d, qv c, qf r, qf *t0, qf *t1, qf *rel)
{
    qv f = qv_sub(o, c);
    qf a = qv_dot(d, d), b = qv_dot(f, d), h, q, cc, s, ta, tb;
    qv l = qv_sub(f, qv_mul(d, b / a));
    qf dist = qv_len(l);
    *rel = (dist - r) / r;
    h = (r - dist) * (r + dist);
    if (h < 0) return 0;
    s = q_sqrt(a * h);
    cc = qv_dot(f, f) - r * r;
    q = -(b + (b >= 0 ? s : -s));
    if (q == 0) { *t0 = *t1 = 0; return 1; }
    ta = q / a; tb = cc / q;
    *t0 = ta < tb ? ta : tb;
    *t1 = ta < tb ? tb : ta;
    return 1;
}

/* ---- scene descriptions ---- */
void sd_init(sd *s)
{
    memset(s, 0, sizeof *s);
    s->set = rt_settings_default();
}
void sd_free(sd *s) { free(s->obj); s->obj = NULL; s->nobj = s->cap = 0; }
int sd_mat(sd *s, rt_material m) { s->mat[s->nmat] = m; return s->nmat++; }
static sd_obj *sd_new(sd *s, int kind, int mat)
{
    sd_obj *o;
    if (s->nobj == s->cap) {
        s->cap = s->cap ? 2 * s->cap : 16;
        s->obj = (sd_obj *)realloc(s->obj, (size_t)s->cap * sizeof *s->obj);
        if (!s->obj) { fprintf(stderr, "out of memory\n"); exit(2); }
    }
    o = &s->obj[s->nobj++];
    memset(o, 0, sizeof *o);
    o->kind = kind; o->mat = mat;
    return o;
}
int sd_sphere(sd *s, rt_vec3 c, rt_real r, int mat) { sd_obj *o = sd_new(s, SD_SPHERE, mat); o->p[0] = c; o->r = r; return s->nobj - 1; }
int sd_tri(sd *s, rt_vec3 a, rt_vec3 b, rt_vec3 c, int mat)
{
    sd_obj *o = sd_new(s, SD_TRI, mat);
    o->p[0] = a; o->p[1] = b; o->p[2] = c;
    return s->nobj - 1;
}
int sd_plane(sd *s, rt_vec3 n, rt_real d, int mat) { sd_obj *o = sd_new(s, SD_PLANE, mat); o->p[0] = n; o->r = d; return s->nobj - 1; }
int sd_box(sd *s, rt_vec3 lo, rt_vec3 hi, int mat) { sd_obj *o = sd_new(s, SD_BOX, mat); o->p[0] = lo; o->p[1] = hi; return s->nobj - 1; }

/* a box as one closed mesh of 12 triangles over 8 shared corners */
static rt_result add_box(rt_scene *sc, rt_vec3 lo, rt_vec3 hi, int mat, unsigned flags)
{
    static const uint32_t idx[36] = {0, 1, 3, 0, 3, 2, 4, 6, 7, 4, 7, 5, 0, 4, 5, 0, 5, 1,
                                     2, 3, 7, 2, 7, 6, 0, 2, 6, 0, 6, 4, 1, 5, 7, 1, 7, 3};
    rt_real v[24];
    rt_mesh_desc md;
    int i;
    for (i = 0; i < 8; i++) {
        v[3 * i] = (i & 4) ? hi.x : lo.x;
        v[3 * i + 1] = (i & 2) ? hi.y : lo.y;
        v[3 * i + 2] = (i & 1) ? hi.z : lo.z;
    }
    memset(&md, 0, sizeof md);
    md.positions = v; md.vertex_count = 8; md.indices = idx; md.triangle_count = 12;
    md.material = mat; md.flags = flags;
    return rt_scene_add_mesh(sc, &md, NULL);
}
void sd_light(sd *s, rt_vec3 p, float k)
{
    rt_light l = rt_light_default();
    l.position = p;
    l.color = rt_rgb(k, k, k);
    s->light[s->nlight++] = l;
}
int sd_cam(sd *s, rt_vec3 loc, rt_vec3 look, double angle) { return sd_cam_r(s, loc, look, angle, 1); }
int sd_cam_r(sd *s, rt_vec3 loc, rt_vec3 look, double angle, double rlen)
{
    rt_camera_desc cd;
    memset(&cd, 0, sizeof cd);
    cd.location = loc; cd.look_at = look; cd.has_look_at = 1;
    cd.right = rt_vec((rt_real)rlen, 0, 0); cd.up = rt_vec(0, 1, 0);
    cd.angle = angle;
    s->cam_ortho = 0;
    return rt_camera_init(&s->cam, &cd) == RT_OK;
}
int sd_cam_vec(sd *s, int ortho, rt_vec3 loc, rt_vec3 dir, rt_vec3 right, rt_vec3 up)
{
    rt_camera_desc cd;
    memset(&cd, 0, sizeof cd);
    cd.type = ortho ? RT_CAMERA_ORTHOGRAPHIC : RT_CAMERA_PERSPECTIVE;
    cd.location = loc; cd.direction = dir; cd.right = right; cd.up = up;
    s->cam_ortho = ortho;
    return rt_camera_init(&s->cam, &cd) == RT_OK;
}

rt_scene *sd_build(const sd *s, int *ids)
{
    rt_scene *sc;
    int i, id, dummy;
    if (rt_scene_create(&sc, NULL) != RT_OK) return NULL;
    if (rt_scene_set_settings(sc, &s->set) != RT_OK) { rt_scene_destroy(sc); return NULL; }
    for (i = 0; i < s->nmat; i++) rt_scene_add_material(sc, &s->mat[i], &dummy);
    id = 0;
    for (i = 0; i < s->nobj; i++) {
        const sd_obj *o = &s->obj[i];
        rt_result r = RT_OK;
        switch (o->kind) {
        case SD_SPHERE: r = rt_scene_add_sphere(sc, o->p[0], o->r, o->mat, o->flags, NULL); break;
        case SD_TRI: r = rt_scene_add_triangle(sc, o->p[0], o->p[1], o->p[2], o->mat, o->flags, NULL); break;
        case SD_PLANE: r = rt_scene_add_plane(sc, o->p[0], o->r, o->mat, o->flags, NULL); break;
        case SD_BOX: r = add_box(sc, o->p[0], o->p[1], o->mat, o->flags); break;
        }
        if (ids) ids[i] = r == RT_OK ? id : -1;
        if (r == RT_OK) id++;
        else if (r != RT_ERROR_DEGENERATE) { rt_scene_destroy(sc); return NULL; }
    }
    for (i = 0; i < s->nlight; i++) rt_scene_add_light(sc, &s->light[i], NULL);
    if (rt_scene_commit(sc) != RT_OK) { rt_scene_destroy(sc); return NULL; }
    return sc;
}

rt_material m_flat(float r, float g, float b)
{
    rt_material m = rt_material_default();
    m.pigment.color[0] = rt_rgbft_rgb(r, g, b);
    m.finish.ambient = rt_rgb(0, 0, 0);
    m.finish.diffuse = 0;
    m.finish.emission = rt_rgb(1, 1, 1);
    return m;
}
rt_material m_diffuse(float r, float g, float b)
{
    rt_material m = rt_material_default();
    m.pigment.color[0] = rt_rgbft_rgb(r, g, b);
    m.finish.ambient = rt_rgb(0, 0, 0);
    m.finish.diffuse = 1;
    return m;
}
rt_material m_mirror(float refl)
{
    rt_material m = rt_material_default();
    m.pigment.color[0] = rt_rgbft_rgb(0, 0, 0);
    m.finish.ambient = rt_rgb(0, 0, 0);
    m.finish.diffuse = 0;
    m.finish.reflection_min = m.finish.reflection_max = rt_rgb(refl, refl, refl);
    return m;
}
rt_material m_glass(float ior)
{
    rt_material m = rt_material_default();
    m.pigment.color[0] = rt_rgbft_rgb(1, 1, 1);
    m.pigment.color[0].t = 1;
    m.finish.ambient = rt_rgb(0, 0, 0);
    m.finish.diffuse = 0;
    m.interior.ior = ior;
    return m;
}
rt_material m_checker(float r0, float g0, float b0, float r1, float g1, float b1, double scale, int flat)
{
    rt_material m = flat ? m_flat(r0, g0, b0) : m_diffuse(r0, g0, b0);
    m.pigment.type = RT_PIGMENT_CHECKER;
    m.pigment.color[1] = rt_rgbft_rgb(r1, g1, b1);
    m.pigment.scale = rt_vec((rt_real)scale, (rt_real)scale, (rt_real)scale);
    return m;
}

/* ---- rendering ---- */
long count_nonfinite(const float *img, int w, int h)
{
    long i, n = 0;
    for (i = 0; i < (long)w * h; i++)
        if (!isfinite(img[3 * i]) || !isfinite(img[3 * i + 1]) || !isfinite(img[3 * i + 2])) n++;
    return n;
}

float *render(const rt_scene *scene, const sd *s, int w, int h, const rt_programs *prog)
{
    rt_render_desc rd;
    float *fb = (float *)calloc((size_t)w * h * 3, sizeof(float));
    if (!fb) { fprintf(stderr, "out of memory\n"); exit(2); }
    memset(&rd, 0, sizeof rd);
    rd.width = w; rd.height = h;
    rd.camera = &s->cam;
    rd.framebuffer = fb;
    if (prog) rd.programs = *prog;
    if (rt_render(scene, &rd) != RT_OK) fprintf(stderr, "rt_render failed\n");
    g_px_total += (long)w * h;
    g_px_nonfinite += count_nonfinite(fb, w, h);
    return fb;
}

/* Camera rays skip hidden objects (POV-Ray's no_image): the ray goes on from just beyond
   the surface; reflected and transmitted rays still see them, and they cast shadows. */
static struct { int ids[8]; int n; } g_hidden;
static int is_hidden(int obj)
{
    int i;
    for (i = 0; i < g_hidden.n; i++) if (g_hidden.ids[i] == obj) return 1;
    return 0;
}
static rt_color ch_no_image(rt_context *ctx, const rt_ray *ray, const rt_hit *hit, const rt_path *path, void *user)
{
    rt_ray r = *ray;
    rt_hit h = *hit;
    int k;
    (void)user;
    for (k = 0; k < 64 && path->type == RT_RAY_PRIMARY && is_hidden(h.object); k++) {
        r.org = rt_offset_origin(&h, r.dir);
        r.tmin = 0;
        if (!rt_intersect(ctx, &r, &h)) return ctx->programs.miss(ctx, &r, path, ctx->programs.user);
    }
    return rt_shade_povray(ctx, &r, &h, path);
}
rt_programs prog_no_image(const int *hidden, int n)
{
    rt_programs p;
    int i;
    memset(&p, 0, sizeof p);
    g_hidden.n = n;
    for (i = 0; i < n; i++) g_hidden.ids[i] = hidden[i];
    p.closest_hit = ch_no_image;
    return p;
}

int px_class(const float *px, const float (*pal)[3], int npal, float tol)
{
    int k, best = -1;
    float bd = tol;
    for (k = 0; k < npal; k++) {
        float d = 0, e;
        int c;
        for (c = 0; c < 3; c++) { e = fabsf(px[c] - pal[k][c]); if (e > d) d = e; }
        if (!(d > bd)) { bd = d; best = k; }
    }
    return best;
}
long count_class(const float *img, int w, int h, const float (*pal)[3], int npal, float tol, int k)
{
    long i, n = 0;
    for (i = 0; i < (long)w * h; i++) n += px_class(img + 3 * i, pal, npal, tol) == k;
    return n;
}
long count_diff_class(const float *a, const float *b, int w, int h, const float (*pal)[3], int npal, float tol)
{
    long i, n = 0;
    for (i = 0; i < (long)w * h; i++)
        n += px_class(a + 3 * i, pal, npal, tol) != px_class(b + 3 * i, pal, npal, tol);
    return n;
}
long count_diff(const float *a, const float *b, int w, int h, float tol)
{
    long i, n = 0;
    for (i = 0; i < (long)w * h; i++) {
        int c, d = 0;
        for (c = 0; c < 3; c++) if (!(fabsf(a[3 * i + c] - b[3 * i + c]) <= tol)) d = 1;
        n += d;
    }
    return n;
}

/* ---- POV-Ray ---- */
#define POV_MAX 32
static struct pov_job { char name[64]; int w, h; float *img; char err[320]; } g_jobs[POV_MAX];
static int g_njobs = 0;
static char g_povdir[64] = "";

static void pv(FILE *f, rt_vec3 v) { fprintf(f, "<%.17g, %.17g, %.17g>", (double)v.x, (double)v.y, (double)v.z); }
static void pc(FILE *f, rt_color c) { fprintf(f, "rgb <%.9g, %.9g, %.9g>", c.r, c.g, c.b); }
static void prgbft(FILE *f, rt_rgbft c) { fprintf(f, "rgbft <%.9g, %.9g, %.9g, %.9g, %.9g>", c.r, c.g, c.b, c.f, c.t); }

static void pov_material(FILE *f, const rt_material *m)
{
    const rt_finish *fi = &m->finish;
    fprintf(f, "texture { pigment { ");
    if (m->pigment.type == RT_PIGMENT_CHECKER) {
        fprintf(f, "checker color ");
        prgbft(f, m->pigment.color[0]);
        fprintf(f, ", color ");
        prgbft(f, m->pigment.color[1]);
        fprintf(f, " scale ");
        pv(f, m->pigment.scale);
        fprintf(f, " translate ");
        pv(f, m->pigment.translate);
    } else {
        fprintf(f, "color ");
        prgbft(f, m->pigment.color[0]);
    }
    fprintf(f, " } finish { ambient ");
    pc(f, fi->ambient);
    fprintf(f, " emission ");
    pc(f, fi->emission);
    fprintf(f, " diffuse %.9g brilliance %.9g", fi->diffuse, fi->brilliance);
    if (fi->phong > 0) fprintf(f, " phong %.9g phong_size %.9g", fi->phong, fi->phong_size);
    if (fi->specular > 0) fprintf(f, " specular %.9g roughness %.9g", fi->specular, fi->roughness);
    if (fi->reflection_min.r || fi->reflection_min.g || fi->reflection_min.b ||
        fi->reflection_max.r || fi->reflection_max.g || fi->reflection_max.b) {
        fprintf(f, " reflection { ");
        pc(f, fi->reflection_min);
        fprintf(f, ", ");
        pc(f, fi->reflection_max);
        if (fi->reflection_fresnel) fprintf(f, " fresnel on");
        fprintf(f, " }");
    }
    if (fi->conserve_energy) fprintf(f, " conserve_energy");
    fprintf(f, " } }");
    if (m->interior.ior != 1) fprintf(f, " interior { ior %.9g }", m->interior.ior);
}

static int pov_write(const char *path, const sd *s, const char *extra)
{
    FILE *f = fopen(path, "w");
    int i;
    if (!f) return 0;
    fprintf(f, "#version 3.7;\nglobal_settings { assumed_gamma 1.0 ambient_light ");
    pc(f, s->set.ambient_light);
    fprintf(f, " max_trace_level %d adc_bailout %.9g }\n", s->set.max_trace_level, s->set.adc_bailout);
    fprintf(f, "background { color ");
    pc(f, s->set.background);
    fprintf(f, " }\ncamera { %s location ", s->cam_ortho ? "orthographic" : "perspective");
    pv(f, s->cam.location);
    fprintf(f, " direction ");
    pv(f, s->cam.direction);
    fprintf(f, " right ");
    pv(f, s->cam.right);
    fprintf(f, " up ");
    pv(f, s->cam.up);
    fprintf(f, " }\n");
    for (i = 0; i < s->nlight; i++) {
        fprintf(f, "light_source { ");
        pv(f, s->light[i].position);
        fprintf(f, " color ");
        pc(f, s->light[i].color);
        fprintf(f, "%s }\n", s->light[i].shadowless ? " shadowless" : "");
    }
    for (i = 0; i < s->nobj; i++) {
        const sd_obj *o = &s->obj[i];
        switch (o->kind) {
        case SD_SPHERE:
            fprintf(f, "sphere { "); pv(f, o->p[0]); fprintf(f, ", %.17g ", (double)o->r); break;
        case SD_TRI:
            fprintf(f, "triangle { "); pv(f, o->p[0]); fprintf(f, ", "); pv(f, o->p[1]);
            fprintf(f, ", "); pv(f, o->p[2]); fprintf(f, " "); break;
        case SD_PLANE:
            fprintf(f, "plane { "); pv(f, o->p[0]); fprintf(f, ", %.17g ", (double)o->r); break;
        case SD_BOX:
            fprintf(f, "box { "); pv(f, o->p[0]); fprintf(f, ", "); pv(f, o->p[1]); fprintf(f, " "); break;
        }
        pov_material(f, &s->mat[o->mat]);
        if (o->flags & RT_OBJECT_NO_SHADOW) fprintf(f, " no_shadow");
        if (o->no_image) fprintf(f, " no_image");
        fprintf(f, " }\n");
    }
    if (extra) fprintf(f, "%s\n", extra);
    return fclose(f) == 0;
}

static int pov_mkdir(void)
{
    if (g_povdir[0]) return 1;
    strcpy(g_povdir, "/tmp/rt-stability-XXXXXX");
    if (!mkdtemp(g_povdir)) { g_povdir[0] = 0; return 0; }
    return 1;
}

int pov_add(const char *name, const sd *s, int w, int h, const char *extra)
{
    struct pov_job *j;
    char path[256];
    if (g_njobs >= POV_MAX || !pov_mkdir()) return -1;
    j = &g_jobs[g_njobs];
    memset(j, 0, sizeof *j);
    snprintf(j->name, sizeof j->name, "%s", name);
    j->w = w; j->h = h;
    snprintf(path, sizeof path, "%s/%s.pov", g_povdir, name);
    if (!pov_write(path, s, extra)) snprintf(j->err, sizeof j->err, "cannot write %s", path);
    return g_njobs++;
}

/* Runs the batch, all at once (POV-Ray spends most of its wall time starting up). */
void pov_run(void)
{
    char cmd[8192], *p = cmd;
    int i;
    if (!g_njobs) return;
    p += sprintf(p, "cd %s && (", g_povdir);
    for (i = 0; i < g_njobs; i++)
        p += sprintf(p, " (povray +I%s.pov +O%s.exr +W%d +H%d -D +FE -A -V -GA -UA +WT1 >%s.log 2>&1; echo $? >%s.rc) &",
                     g_jobs[i].name, g_jobs[i].name, g_jobs[i].w, g_jobs[i].h, g_jobs[i].name, g_jobs[i].name);
    p += sprintf(p, " wait )");
    if (system(cmd) != 0) fprintf(stderr, "povray batch: nonzero status\n");
    for (i = 0; i < g_njobs; i++) {
        struct pov_job *j = &g_jobs[i];
        char path[256], name[64];
        int w = 0, h = 0, rc = -1;
        rt_image_error e;
        FILE *f;
        if (j->err[0]) continue;
        memcpy(name, j->name, sizeof name);
        snprintf(path, sizeof path, "%s/%s.rc", g_povdir, name);
        if ((f = fopen(path, "r")) != NULL) { if (fscanf(f, "%d", &rc) != 1) rc = -1; fclose(f); }
        snprintf(path, sizeof path, "%s/%s.exr", g_povdir, name);
        if (rc != 0 || rt_image_read_exr(path, &j->img, &w, &h, &e) != RT_IMAGE_OK) {
            if (rc > 128) snprintf(j->err, sizeof j->err, "POV-Ray died of signal %d (exit status %d)", rc - 128, rc);
            else snprintf(j->err, sizeof j->err, "POV-Ray gave no image (exit status %d, %s.log)", rc, name);
            j->img = NULL;
        } else if (w != j->w || h != j->h) {
            snprintf(j->err, sizeof j->err, "POV-Ray image is %dx%d", w, h);
            rt_image_free(j->img);
            j->img = NULL;
        }
    }
}
const float *pov_img(int job) { return job >= 0 && job < g_njobs ? g_jobs[job].img : NULL; }
const char *pov_error(int job) { return job >= 0 && job < g_njobs ? g_jobs[job].err : "no job"; }
/* Forgets the batch; the files stay until the end of the run. */
static void pov_reset(void)
{
    int i;
    for (i = 0; i < g_njobs; i++) rt_image_free(g_jobs[i].img);
    g_njobs = 0;
}
void pov_cleanup(void)
{
    char cmd[128];
    pov_reset();
    if (g_povdir[0] && !getenv("STAB_KEEP")) {
        snprintf(cmd, sizeof cmd, "rm -rf %s", g_povdir);
        if (system(cmd) != 0) fprintf(stderr, "could not remove %s\n", g_povdir);
    }
}

/* ---- the cases ---- */
static int want(const char *id)
{
    const char *p;
    size_t n = strlen(id);
    if (!g_only) return 1;
    for (p = g_only; (p = strstr(p, id)) != NULL; p += n)
        if ((p == g_only || p[-1] == ',') && (p[n] == 0 || p[n] == ',')) return 1;
    return 0;
}

#include "case_a.c"
#include "case_bc.c"
#include "case_d.c"
#include "case_e.c"
#include "case_f.c"
#include "case_gh.c"
#include "case_ij.c"

typedef struct stab_case { const char *id; void (*fn)(void); } stab_case;

/* Each case runs in a child process, so that a crash (an assertion, a signal, a sanitizer
   report) becomes a failing row of that case instead of the end of the suite. The child
   sends its pixel counts back through a pipe. */
static void run_case(const stab_case *c)
{
    int fd[2], status = 0;
    pid_t pid;
    fflush(stdout);
    if (pipe(fd) != 0) { c->fn(); return; }
    pid = fork();
    if (pid < 0) { close(fd[0]); close(fd[1]); c->fn(); return; }
    if (pid == 0) {
        char buf[64];
        int n;
        close(fd[0]);
        g_px_total = g_px_nonfinite = 0;
        c->fn();
        pov_reset();
        fflush(stdout);
        n = snprintf(buf, sizeof buf, "%ld %ld", g_px_total, g_px_nonfinite);
        if (write(fd[1], buf, (size_t)n) != n) _exit(3);
        close(fd[1]);
        _exit(0);
    }
    close(fd[1]);
    {
        char buf[64] = "";
        long a = 0, b = 0;
        ssize_t n = read(fd[0], buf, sizeof buf - 1);
        if (n > 0) { buf[n] = 0; if (sscanf(buf, "%ld %ld", &a, &b) == 2) { g_px_total += a; g_px_nonfinite += b; } }
        close(fd[0]);
    }
    if (waitpid(pid, &status, 0) < 0 || !WIFEXITED(status) || WEXITSTATUS(status) != 0) {
        if (WIFSIGNALED(status))
            row(c->id, "the case ran to its end (no crash)", NULL, V_FAIL, "no crash", NULL, "died of signal %d", WTERMSIG(status));
        else
            row(c->id, "the case ran to its end (no crash)", NULL, V_FAIL, "no crash", NULL, "exit status %d", WEXITSTATUS(status));
    }
}
static const stab_case g_cases[] = {
    {"A1", case_a1}, {"A2", case_a2}, {"A3", case_a3}, {"A4", case_a4}, {"A5", case_a5},
    {"A6", case_a6}, {"A7", case_a7},
    {"B1", case_b1}, {"B2", case_b2}, {"B3", case_b3}, {"B4", case_b4},
    {"C1", case_c1}, {"C2", case_c2},
    {"D1", case_d1}, {"D2", case_d2}, {"D3", case_d3}, {"D4", case_d4}, {"D5", case_d5},
    {"E1", case_e1}, {"E2", case_e2}, {"E3", case_e3}, {"E4", case_e4},
    {"F1", case_f1}, {"F2", case_f2}, {"F3", case_f3},
    {"G1", case_g1}, {"G2", case_g2}, {"G3", case_g3},
    {"H1", case_h1},
    {"I1", case_i1}, {"I2", case_i2}, {"I3", case_i3},
    {"J1", case_j1}, {"J2", case_j2}, {"J3", case_j3}, {"J4", case_j4},
};

int main(int argc, char **argv)
{
    int i;
    double t0 = now();
    for (i = 1; i < argc; i++) {
        if (!strcmp(argv[i], "--quick")) g_quick = 1;
        else if (!strcmp(argv[i], "--pov")) g_pov = 1;
        else if (!strcmp(argv[i], "--medium")) g_medium = 1;
        else if (!strncmp(argv[i], "--only=", 7)) g_only = argv[i] + 7;
        else { fprintf(stderr, "usage: %s [--quick | --medium] [--pov] [--only=ID,...]\n", argv[0]); return 2; }
    }
    if (g_pov && !pov_mkdir()) { fprintf(stderr, "cannot make a directory in /tmp\n"); return 2; }
    for (i = 0; i < (int)(sizeof g_cases / sizeof g_cases[0]); i++) {
        double t = now();
        if (!want(g_cases[i].id)) continue;
        run_case(&g_cases[i]);
        fprintf(stderr, "  %s %s: %.1f s\n", BUILD, g_cases[i].id, now() - t);
    }
    if (!g_only || want("G2"))
        row("G2", "non-finite pixels in every render of the suite", NULL,
            g_px_nonfinite == 0 ? V_PASS : V_FAIL, "0", NULL, "%ld of %ld", g_px_nonfinite, g_px_total);
    pov_cleanup();
    printf("TIME\t%s\t%.1f\n", BUILD, now() - t0);
    return 0;
}
