/* pov.c - the interface of pov.h (pov_load and its kin), and the reader's errors, warnings
   and memory; see pv.h for how the files fit together and README.md for what each holds. */
#include "pv.h"

#include <math.h>
#include <stdarg.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

/* ---- errors, warnings and memory ---- */
static void pv_vfail(pv_parser *P, const pv_pos *pos, const char *fmt, va_list ap) PV_NORETURN;
static void pv_vfail(pv_parser *P, const pv_pos *pos, const char *fmt, va_list ap)
{
    if (P->err && P->errsize) {
        size_t n = 0;
        if (pos && pos->file) {
            int k = snprintf(P->err, P->errsize, "%s:%d:%d: ", pos->file, pos->line, pos->col);
            n = k < 0 ? 0 : (size_t)k;
            if (n >= P->errsize) n = P->errsize - 1;
        }
        vsnprintf(P->err + n, P->errsize - n, fmt, ap);
    }
    longjmp(*P->jbp, 1);
}

void pv_fail(pv_parser *P, const pv_pos *pos, const char *fmt, ...)
{
    va_list ap;
    P->unsup = 0;
    va_start(ap, fmt);
    pv_vfail(P, pos, fmt, ap);
}

static void pv_fail_unsup(pv_parser *P, const pv_pos *pos, const char *fmt, ...) PV_NORETURN PV_PRINTF(3, 4);
static void pv_fail_unsup(pv_parser *P, const pv_pos *pos, const char *fmt, ...)
{
    va_list ap;
    P->unsup = 1;
    va_start(ap, fmt);
    pv_vfail(P, pos, fmt, ap);
}

void pv_unsupported(pv_parser *P, const pv_pos *pos, const char *what, const char *reason)
{
    snprintf(P->unsup_what, sizeof P->unsup_what, "%s", what);
    snprintf(P->unsup_reason, sizeof P->unsup_reason, "%s", reason);
    pv_fail_unsup(P, pos, "%s %s", P->unsup_what, P->unsup_reason);
}

void pv_unsupported_kw(pv_parser *P, const pv_pos *pos, int kw)
{
    char what[PV_MAX_NAME + 3];
    snprintf(what, sizeof what, "'%s'", pv_kw_name(kw));
    pv_unsupported(P, pos, what, "is not supported by rt");
}

void pv_unusable(pv_parser *P, const pv_pos *pos, const pv_sym *e)
{
    const pv_deferred *d = (const pv_deferred *)e->ptr;
    char what[PV_MAX_NAME + 9], reason[sizeof P->unsup_reason];
    if (e->type == S_MACRO) {
        snprintf(what, sizeof what, "macro '%s'", e->name);
        pv_unsupported(P, pos, what, "cannot be run: #macro is not supported by rt");
    }
    snprintf(what, sizeof what, "'%s'", e->name);
    snprintf(reason, sizeof reason, "cannot be used: its declaration at %s:%d:%d uses %s, which %s",
             d->pos.file, d->pos.line, d->pos.col, d->what, d->reason);
    pv_unsupported(P, pos, what, reason);
}

void pv_beyond(pv_parser *P, const pv_pos *pos, int feature)
{
    static const char *const names[PV_BEYOND_COUNT][2] = {
        { "'radiosity'", "global illumination" },
        { "'photons'", "photon mapping" },
        { "'media'", "participating media" },
        { "'subsurface'", "subsurface scattering" },
        { "'aperture' above 0", "focal blur" },
        { "'crand'", "random graininess, different in every POV-Ray render" },
    };
    char reason[256];
    if (!P->opt.approximate) {
        snprintf(reason, sizeof reason, "is %s, beyond a Whitted tracer; --approximate renders without it",
                 names[feature][1]);
        pv_unsupported(P, pos, names[feature][0], reason);
    }
    if (P->beyond_warned & (1u << feature)) return;
    P->beyond_warned |= 1u << feature;
    pv_warn(P, pos, "approximation: %s (%s, beyond a Whitted tracer) left out", names[feature][0], names[feature][1]);
}

static void pv_oom(pv_parser *P) PV_NORETURN;
static void pv_oom(pv_parser *P)
{
    pv_pos pos = P->tok.pos;
    pv_fail(P, pos.file ? &pos : NULL, "out of memory");
}

void *pv_alloc(pv_parser *P, size_t n)
{
    pv_block *b;
    if (n > (size_t)-1 - PV_HDR - 64) pv_oom(P);
    b = (pv_block *)malloc(PV_HDR + n);
    if (!b) pv_oom(P);
    b->next = P->blocks.next;
    b->prev = &P->blocks;
    P->blocks.next->prev = b;
    P->blocks.next = b;
    return (char *)b + PV_HDR;
}

void *pv_zalloc(pv_parser *P, size_t n)
{
    void *p = pv_alloc(P, n);
    memset(p, 0, n);
    return p;
}

void pv_free(pv_parser *P, void *p)
{
    pv_block *b;
    (void)P;
    if (!p) return;
    b = (pv_block *)(void *)((char *)p - PV_HDR);
    b->prev->next = b->next;
    b->next->prev = b->prev;
    free(b);
}

void *pv_realloc(pv_parser *P, void *p, size_t n)
{
    pv_block *b, *nb;
    if (!p) return pv_alloc(P, n);
    if (n > (size_t)-1 - PV_HDR - 64) pv_oom(P);
    b = (pv_block *)(void *)((char *)p - PV_HDR);
    b->prev->next = b->next;       /* unlinked while it may move */
    b->next->prev = b->prev;
    nb = (pv_block *)realloc(b, PV_HDR + n);
    if (!nb) {
        b->next = P->blocks.next; b->prev = &P->blocks;
        P->blocks.next->prev = b; P->blocks.next = b;
        pv_oom(P);
    }
    nb->next = P->blocks.next; nb->prev = &P->blocks;
    P->blocks.next->prev = nb; P->blocks.next = nb;
    return (char *)nb + PV_HDR;
}

/* Blocks that outlive the load: what the scene's user primitives point into. */
static void pv_free_all(pv_parser *P)
{
    pv_block *b = P->blocks.next;
    while (b != &P->blocks) {
        pv_block *n = b->next;
        free(b);
        b = n;
    }
    P->blocks.next = P->blocks.prev = &P->blocks;
}

/* Room for n + 1 elements in *arr (capacity *cap), growing by doubling. */
void pv_grow(pv_parser *P, void **arr, size_t *cap, size_t n, size_t elem)
{
    size_t nc;
    if (n < *cap) return;
    nc = *cap ? *cap * 2 : 8;
    if (nc < n + 1) nc = n + 1;
    if (nc > ((size_t)-1 >> 2) / elem) pv_oom(P);
    *arr = pv_realloc(P, *arr, nc * elem);
    *cap = nc;
}

char *pv_strndup(pv_parser *P, const char *s, size_t n)
{
    char *d = (char *)pv_alloc(P, n + 1);
    memcpy(d, s, n);
    d[n] = 0;
    return d;
}

void pv_warn(pv_parser *P, const pv_pos *pos, const char *fmt, ...)
{
    char msg[1024];
    size_t n = 0;
    va_list ap;
    P->warnings++;
    if (!P->opt.warning) return;
    if (pos && pos->file) {
        int k = snprintf(msg, sizeof msg, "%s:%d:%d: warning: ", pos->file, pos->line, pos->col);
        n = k < 0 ? 0 : (size_t)k < sizeof msg ? (size_t)k : sizeof msg - 1;
    } else {
        memcpy(msg, "warning: ", 10);
        n = 9;
    }
    va_start(ap, fmt);
    vsnprintf(msg + n, sizeof msg - n, fmt, ap);
    va_end(ap);
    P->opt.warning(P->opt.user, msg);
}

/* ---- the interface ---- */
pov_options pov_options_default(void)
{
    pov_options o;
    memset(&o, 0, sizeof o);
    o.image_width = 320;
    o.image_height = 240;
    return o;
}

static int pv_load(const char *name, const char *text, size_t len, int from_file,
                   const pov_options *opt, pov_scene *out, char *err, size_t errsize)
{
    pv_parser *P;
    if (err && errsize) err[0] = 0;
    if (!out) return 1;
    memset(out, 0, sizeof *out);
    if (!name || (!from_file && !text && len)) {
        if (err && errsize) snprintf(err, errsize, "no scene given");
        return 1;
    }
    P = (pv_parser *)calloc(1, sizeof *P);
    if (!P) {
        if (err && errsize) snprintf(err, errsize, "out of memory");
        return 1;
    }
    P->blocks.next = P->blocks.prev = &P->blocks;
    P->err = err;
    P->errsize = errsize;
    P->opt = opt ? *opt : pov_options_default();
    if (!P->opt.max_file_size) P->opt.max_file_size = (size_t)1 << 30;
    if (!P->opt.max_primitives) P->opt.max_primitives = 100000000;
    P->jbp = &P->jb;
    if (setjmp(P->jb)) {
        if (P->scene) rt_scene_destroy(P->scene);
        pv_traced_free(P);
        pv_keep_free(P->kept);
        pv_free_all(P);
        free(P);
        memset(out, 0, sizeof *out);
        return 1;
    }
    pv_kw_init(P);
    P->version = 3.7;                  /* the value of `version` before any #version */
    P->ok_decl = 1;
    P->g = rt_settings_default();
    P->g.sphere_tangent_tolerance = 1e-10;   /* POV-Ray's: a ray that touches a sphere misses it */
    P->g.min_depth = 1e-4;                   /* POV-Ray's MIN_ISECT_DEPTH */
    P->g.shadow_tolerance = 1e-3;            /* POV-Ray's SHADOW_TOLERANCE and SMALL_TOLERANCE */
    P->g.plane_points_on_ray = 1;
    pv_pigment_default(&P->deftex.pig);
    pv_pigment_default(&P->deftex.pat);
    pv_finish_default(&P->deftex.fin);
    P->cam.d.type = RT_CAMERA_PERSPECTIVE;
    pv_identity(P->cam.m);
    {
        char *buf, *nm = pv_strndup(P, name, strlen(name));
        if (from_file) {
            int missing;
            buf = pv_read_file(P, NULL, name, &len, &missing);
            if (!buf) pv_fail(P, NULL, "%s: cannot open the scene file", name);
        } else {
            buf = (char *)pv_alloc(P, len + 1);
            if (len) memcpy(buf, text, len);
            buf[len] = 0;
        }
        pv_push_source(P, nm, buf, len);
        P->main_dir = P->src[0]->dir;
    }
    pv_frame(P);
    pv_traced_free(P);
    pv_files_close(P);
    pv_build(P, out);
    pv_free_all(P);
    free(P);
    return 0;
}

int pov_load(const char *path, const pov_options *opt, pov_scene *out, char *err, size_t errsize)
{
    return pv_load(path, NULL, 0, 1, opt, out, err, errsize);
}

int pov_load_memory(const char *name, const char *text, size_t len, const pov_options *opt,
                    pov_scene *out, char *err, size_t errsize)
{
    return pv_load(name, text, len, 0, opt, out, err, errsize);
}

void pov_scene_free(pov_scene *ps)
{
    if (!ps) return;
    rt_scene_destroy(ps->scene);
    pv_patterns_release(ps->patterns);
    pv_keep_free(ps->kept);
    memset(ps, 0, sizeof *ps);
}

double pov_value_to_linear(const pov_scene *ps, double v)
{
    double a = fabs(v), l;
    if (ps->gamma_mode == POV_GAMMA_LINEAR) return v;
    if (ps->gamma_mode == POV_GAMMA_POWER) l = pow(a, ps->assumed_gamma);
    else l = a <= 0.04045 ? a / 12.92 : pow((a + 0.055) / 1.055, 2.4);
    return v < 0 ? -l : l;
}

void pov_to_linear(const pov_scene *ps, float *rgb, size_t n)
{
    size_t i;
    if (!ps || !rgb || ps->gamma_mode == POV_GAMMA_LINEAR) return;
    for (i = 0; i < 3 * n; i++) rgb[i] = (float)pov_value_to_linear(ps, rgb[i]);
}
