/* scene.c - the items of a scene besides objects (camera, global_settings, background) and
   the top level of a scene file. */
#include "pv.h"

#include <math.h>
#include <string.h>

/* ---- camera, global settings, background ---- */
/* camera { [camera identifier] items }; P->tok is camera. The identifier's camera is copied and
   the items after it change the copy, as if they followed its own items. */
void *pv_parse_camera(pv_parser *P)
{
    pv_camera C, *out;
    pv_pos pos = P->tok.pos, angle_pos = pos;
    int first = 1;
    memset(&C, 0, sizeof C);
    C.pos = pos;
    pv_identity(C.m);
    pv_expect(P, '{');
    pv_enter(P);
    for (;;) {
        double v[3];
        pv_pos kp;
        int kw;
        pv_next(P);
        kp = P->tok.pos;
        if (P->tok.type == '}') break;
        if (first && P->tok.type == TK_IDENT) {
            pv_sym *e = pv_tok_sym(P, &P->tok);
            if (e && e->type == S_CAMERA) {
                C = *(const pv_camera *)e->ptr;
                C.pos = pos;
                first = 0;
                continue;
            }
            pv_expected(P, "a camera identifier, a camera item or '}'");
        }
        first = 0;
        if (P->tok.type != TK_KW) pv_expected(P, "a camera item or '}'");
        kw = P->tok.kw;
        if (pv_is_transform_kw(kw)) {
            pv_mat t;
            pv_transform_op(P, kw, t);
            pv_compose(C.m, t, C.m);
            continue;
        }
        if (kw == K_perspective || kw == K_orthographic || kw == K_fisheye || kw == K_ultra_wide_angle ||
            kw == K_omnimax || kw == K_panoramic || kw == K_spherical || kw == K_cylinder)
            C.mc = NULL;               /* the last camera type given counts */
        switch (kw) {
        case K_mesh_camera: C.d.type = RT_CAMERA_PERSPECTIVE; pv_meshcam_parse(P, &C); break;
        case K_perspective: C.d.type = RT_CAMERA_PERSPECTIVE; break;
        case K_orthographic: C.d.type = RT_CAMERA_ORTHOGRAPHIC; break;
        case K_fisheye: C.d.type = RT_CAMERA_FISHEYE; break;
        case K_ultra_wide_angle: C.d.type = RT_CAMERA_ULTRA_WIDE_ANGLE; break;
        case K_omnimax: C.d.type = RT_CAMERA_OMNIMAX; break;
        case K_panoramic: C.d.type = RT_CAMERA_PANORAMIC; break;
        case K_spherical: C.d.type = RT_CAMERA_SPHERICAL; break;
        case K_cylinder: {
            double k = pv_float(P);
            if (k != 1 && k != 2 && k != 3 && k != 4) pv_fail(P, &kp, "cylinder camera type %g is not 1, 2, 3 or 4", k);
            C.d.type = k == 1 ? RT_CAMERA_CYLINDER_1 : k == 2 ? RT_CAMERA_CYLINDER_2
                     : k == 3 ? RT_CAMERA_CYLINDER_3 : RT_CAMERA_CYLINDER_4;
            break;
        }
        case K_location: pv_vector(P, v); C.d.location = rt_vec(v[0], v[1], v[2]); break;
        case K_look_at: pv_vector(P, v); C.d.look_at = rt_vec(v[0], v[1], v[2]); C.d.has_look_at = 1; break;
        case K_right: case K_up: case K_direction: case K_sky:
            pv_vector(P, v);
            if (v[0] == 0 && v[1] == 0 && v[2] == 0) pv_fail(P, &kp, "camera %s is a zero vector", pv_kw_name(kw));
            if (kw == K_right) C.d.right = rt_vec(v[0], v[1], v[2]);
            else if (kw == K_up) C.d.up = rt_vec(v[0], v[1], v[2]);
            else if (kw == K_direction) C.d.direction = rt_vec(v[0], v[1], v[2]);
            else C.d.sky = rt_vec(v[0], v[1], v[2]);
            break;
        case K_angle:
            angle_pos = kp;
            C.d.angle = pv_float(P);
            if (!(C.d.angle > 0)) pv_fail(P, &kp, "camera angle must be greater than 0");
            C.d.angle_v = 0;
            if (C.d.type == RT_CAMERA_SPHERICAL) {   /* angle H [, V] */
                pv_comma(P);
                pv_next(P);
                pv_unget(P);
                if (pv_starts_expr(P, &P->tok)) {
                    C.d.angle_v = pv_float(P);
                    if (!(C.d.angle_v > 0)) pv_fail(P, &kp, "camera angle must be greater than 0");
                }
            }
            break;
        /* focal blur; its other items only matter when the aperture is above 0 */
        case K_aperture:
            if (pv_float(P) > 0) pv_beyond(P, &kp, PV_BEYOND_FOCAL_BLUR);
            break;
        case K_blur_samples:           /* [minimum,] maximum */
            pv_float(P);
            if (pv_is(P, ',')) pv_float(P);
            break;
        case K_focal_point: pv_vector(P, v); break;
        case K_confidence: case K_variance: pv_float(P); break;
        case K_bokeh: pv_skip_block(P); break;
        case K_normal:
            pv_parse_normal(P, &C.normal);
            break;
        default:
            pv_expected(P, "a camera item or '}'");
        }
    }
    if ((C.d.type == RT_CAMERA_PERSPECTIVE || C.d.type == RT_CAMERA_ORTHOGRAPHIC) && C.d.angle >= 180)
        pv_fail(P, &angle_pos, "camera angle must be less than 180 degrees");
    pv_leave(P);
    out = (pv_camera *)pv_alloc(P, sizeof *out);
    *out = C;
    return out;
}

static void pv_global_settings(pv_parser *P)
{
    pv_expect(P, '{');
    pv_enter(P);
    for (;;) {
        double c[5], v;
        pv_pos kp;
        pv_next(P);
        kp = P->tok.pos;
        if (P->tok.type == '}') break;
        if (P->tok.type != TK_KW) pv_expected(P, "a global setting or '}'");
        switch (P->tok.kw) {
        case K_assumed_gamma:
            v = pv_float(P);
            if (!(v > 0) || !isfinite(v)) pv_fail(P, &kp, "assumed_gamma must be greater than 0");
            P->has_gamma = 1;
            P->gamma = v;
            break;
        case K_max_trace_level:
            v = pv_float(P);
            if (v != v) pv_fail(P, &kp, "max_trace_level is not a number");
            P->g.max_trace_level = v < 1 ? 1 : v > 256 ? 256 : (int)v;   /* clamped as POV-Ray */
            break;
        case K_adc_bailout:
            v = pv_float(P);
            if (!(v <= 1)) pv_fail(P, &kp, "adc_bailout above 1 is not supported by rt");
            P->g.adc_bailout = v < 0 ? 0 : (float)v;
            break;
        case K_ambient_light:
            pv_colour(P, c, 0);
            P->g.ambient_light = pv_rgb(c);
            break;
        case K_irid_wavelength: pv_parse_irid_wavelength(P); break;
        case K_charset:
            /* strings are bytes: POV-Ray reads ASCII text the same under ascii and utf8 */
            pv_next(P);
            if (P->tok.type != TK_KW || (P->tok.kw != K_ascii && P->tok.kw != K_utf8 && P->tok.kw != K_sys))
                pv_expected(P, "ascii, utf8 or sys after charset");
            P->charset_sys = P->tok.kw == K_sys;
            break;
        case K_hf_gray_16:
            /* POV-Ray 3.7 takes the 16-bit grey output from the command line (+FNg), and
               ignores this setting with a warning */
            pv_next(P);
            pv_unget(P);
            if (pv_starts_expr(P, &P->tok)) (void)pv_float(P);
            pv_warn(P, &kp, "hf_gray_16 in global_settings is ignored, as in POV-Ray 3.7 (the grey output is a command-line option, +FNg)");
            break;
        case K_radiosity: pv_beyond(P, &kp, PV_BEYOND_RADIOSITY); pv_skip_block(P); break;
        case K_photons: pv_beyond(P, &kp, PV_BEYOND_PHOTONS); pv_skip_block(P); break;
        case K_subsurface: pv_beyond(P, &kp, PV_BEYOND_SUBSURFACE); pv_skip_block(P); break;
        case K_mm_per_unit:
            /* the scale of subsurface scattering, its only user (the subsurface of a finish or
               of global_settings is left out or refused there): read, no effect here */
            (void)pv_float(P);
            break;
        default:
            if (pv_global_pattern_setting(P)) break;   /* noise_generator, number_of_waves */
            pv_expected(P, "assumed_gamma, max_trace_level, adc_bailout, ambient_light or '}'");
        }
    }
    pv_leave(P);
}

double pv_effective_version(const pv_parser *P) { return P->version_set ? P->version : 3.62; }

static void pv_background(pv_parser *P)
{
    double c[5];
    pv_expect(P, '{');
    pv_colour(P, c, 1);
    pv_expect(P, '}');
    if (pv_effective_version(P) < 3.7 - 1e-9) {
        /* 3.6 scenes: filter and transmit are dropped */
    } else if (!P->opt.output_alpha) {
        int i;                         /* 3.7: composed over black */
        for (i = 0; i < 3; i++) c[i] *= 1 - c[4];
    }
    P->g.background = pv_rgb(c);
}

/* ---- the scene ---- */
static void pv_add_top(pv_parser *P, pv_node *n)
{
    pv_prims_add(P, &n->pos, &P->prims, n->prims);
    pv_grow(P, (void **)&P->objs, &P->cobjs, P->nobjs, sizeof *P->objs);
    P->objs[P->nobjs++] = n;
}

void pv_frame(pv_parser *P)
{
    for (;;) {
        pv_node *n;
        pv_next(P);
        if (P->tok.type == TK_EOF) break;
        n = pv_object(P);
        if (n) { pv_add_top(P, n); continue; }
        if (P->tok.type == TK_KW) {
            switch (P->tok.kw) {
            case K_camera: P->cam = *(const pv_camera *)pv_parse_camera(P); continue;
            case K_global_settings: pv_global_settings(P); continue;
            case K_background: pv_background(P); continue;
            case K_fog: pv_parse_fog(P); continue;
            case K_rainbow: pv_parse_rainbow(P); continue;
            case K_sky_sphere: pv_sky_sphere(P); continue;
            case K_media:              /* atmospheric media */
                pv_beyond(P, &P->tok.pos, PV_BEYOND_MEDIA);
                pv_skip_block(P);
                continue;
            }
            /* default { } without '#', which POV-Ray also reads */
            if (strcmp(pv_kw_name(P->tok.kw), "default") == 0) { pv_default(P); continue; }
        }
        if (P->tok.type == TK_IDENT) {
            pv_sym *e = pv_tok_sym(P, &P->tok);
            if (e && e->type == S_OBJECT)
                pv_fail(P, &P->tok.pos, "expected an object or a scene item, found object identifier '%s' (write object { %s })", e->name, e->name);
        }
        pv_expected(P, "an object, a light_source, camera, background, global_settings or a directive");
    }
    if (P->ncond > 0) {
        static const char *const what[] = { "#if", "#while", "#for", "#switch" };
        pv_fail(P, &P->cond[P->ncond - 1].pos, "this %s has no #end", what[P->cond[P->ncond - 1].kind]);
    }
    pv_sky_build(P);
}
