/* Each shading term of POV-Ray 3.7's model, one 1x1 render at a time, against the
   single-pixel values that POV-Ray 3.7.0.10 produced for the same scenes (cases T02-T19b,
   the functions t02_ambient() to t19_opacity() below) and against the closed-form value of
   each term.

   Tolerances:
   * POV_REL / POV_ABS: POV-Ray's values come from half-float EXR files, so they carry up to
     half a half-float step of rounding (relative 2^-11 = 4.9e-4; absolute 3e-4 covers the
     values near 0.5 whose step is 2.4e-4). Relative 1e-3 or absolute 3e-4 is about one step.
   * EXACT_REL: rt's colours are floats in both builds, so the closed forms must hold to float
     rounding accumulated over a few dozen operations (1e-5 relative). */
#include "rt.h"
#include "check.h"
#include "ref.h"

#include <stdlib.h>
#include <string.h>

#define POV_REL 1e-3
#define POV_ABS 3e-4
#define EXACT_REL 1e-5
#define EXACT_ABS 1e-7

static const double PI = 3.14159265358979323846;

/* ---- scene helpers ---- */

static rt_camera_desc cam_desc(rt_vec3 loc, rt_vec3 look_at)
{
    rt_camera_desc cd;
    memset(&cd, 0, sizeof cd);
    cd.type = RT_CAMERA_PERSPECTIVE;
    cd.location = loc;
    cd.look_at = look_at;
    cd.has_look_at = 1;
    cd.right = rt_vec(1, 0, 0);
    cd.up = rt_vec(0, 1, 0);
    return cd;
}

/* the cases' camera: camera { location <0,0,-5> look_at 0 right x up y } */
static rt_camera_desc cam_std(void) { return cam_desc(rt_vec(0, 0, -5), rt_vec(0, 0, 0)); }

static rt_material finish_material(float r, float g, float b, float ambient, float diffuse)
{
    rt_material m = rt_material_default();
    m.pigment.color[0] = rt_rgbft_rgb(r, g, b);
    m.finish.ambient = rt_rgb(ambient, ambient, ambient);
    m.finish.diffuse = diffuse;
    return m;
}

static rt_rgbft rgbft(float r, float g, float b, float f, float t)
{
    rt_rgbft c;
    c.r = r; c.g = g; c.b = b; c.f = f; c.t = t;
    return c;
}

static int add_mat(rt_scene *s, const rt_material *m)
{
    int id = -1;
    CHECK_INT(rt_scene_add_material(s, m, &id), RT_OK);
    return id;
}

/* the cases' light: light_source { <10,10,-10> rgb 1 } */
static void add_std_light(rt_scene *s)
{
    rt_light l = rt_light_default();
    l.position = rt_vec(10, 10, -10);
    l.color = rt_rgb(1, 1, 1);
    CHECK_INT(rt_scene_add_light(s, &l, NULL), RT_OK);
}

static rt_scene *new_scene(void)
{
    rt_scene *s = NULL;
    CHECK_INT(rt_scene_create(&s, NULL), RT_OK);
    return s;
}

static void set_background(rt_scene *s, float r, float g, float b)
{
    rt_settings g_ = rt_settings_default();
    g_.background = rt_rgb(r, g, b);
    CHECK_INT(rt_scene_set_settings(s, &g_), RT_OK);
}

/* commits, renders the one pixel, destroys the scene */
static rt_color render1(rt_scene *s, rt_camera_desc cd, const rt_programs *prog)
{
    rt_camera cam;
    rt_render_desc rd;
    float fb[3] = { -1, -1, -1 };
    CHECK_INT(rt_scene_commit(s), RT_OK);
    CHECK_INT(rt_camera_init(&cam, &cd), RT_OK);
    memset(&rd, 0, sizeof rd);
    rd.width = 1;
    rd.height = 1;
    rd.camera = &cam;
    rd.framebuffer = fb;
    if (prog) rd.programs = *prog;
    CHECK_INT(rt_render(s, &rd), RT_OK);
    rt_scene_destroy(s);
    return rt_rgb(fb[0], fb[1], fb[2]);
}

#define CHECK_POV(c, er, eg, eb) do { \
        CHECK_REL((c).r, er, POV_REL, POV_ABS); \
        CHECK_REL((c).g, eg, POV_REL, POV_ABS); \
        CHECK_REL((c).b, eb, POV_REL, POV_ABS); \
    } while (0)
#define CHECK_EXACT(c, er, eg, eb) do { \
        CHECK_REL((c).r, er, EXACT_REL, EXACT_ABS); \
        CHECK_REL((c).g, eg, EXACT_REL, EXACT_ABS); \
        CHECK_REL((c).b, eb, EXACT_REL, EXACT_ABS); \
    } while (0)

/* ---- closed forms of the model ---- */

/* n.l at the hit (0,0,-1) of the unit sphere for the light at (10,10,-10) */
static double std_nl(void) { return 9.0 / sqrt(281.0); }

/* POV-Ray's metallic attenuation curve F(x), x in [0,1] from normal to grazing */
static double metal_F(double x)
{
    double f = 0.014567225 / ((x - 1.12) * (x - 1.12)) - 0.011612903;
    return f < 0 ? 0 : f > 1 ? 1 : f;
}

/* the unpolarised Fresnel reflectance POV-Ray uses, eta = n_to / n_from */
static double fresnel(double cosi, double eta)
{
    double g2 = eta * eta + cosi * cosi - 1, g, a, b;
    if (g2 <= 0) return 1;
    g = sqrt(g2);
    a = (g - cosi) / (g + cosi);
    b = (cosi * (g + cosi) - 1) / (cosi * (g - cosi) + 1);
    return 0.5 * a * a * (1 + b * b);
}

/* the mean of the s- and p-polarised Fresnel reflectances, from Snell's law */
static double fresnel_sp(double ti, double eta)
{
    double tt = asin(sin(ti) / eta), ci = cos(ti), ct = cos(tt);
    double rs = (ci - eta * ct) / (ci + eta * ct), rp = (ct - eta * ci) / (ct + eta * ci);
    return 0.5 * (rs * rs + rp * rp);
}

static const float C0 = 0.5f, C1 = 0.6f, C2 = 0.7f; /* Sph's pigment */

/* Cam, Lt and Sph(F) with the given material */
static rt_color sph_scene(const rt_material *m)
{
    rt_scene *s = new_scene();
    int id = add_mat(s, m);
    CHECK_INT(rt_scene_add_sphere(s, rt_vec(0, 0, 0), 1, id, 0, NULL), RT_OK);
    add_std_light(s);
    return render1(s, cam_std(), NULL);
}

static void t02_ambient(void)
{
    rt_scene *s = new_scene();
    rt_settings g = rt_settings_default();
    rt_material m = finish_material(0.8f, 0.6f, 0.4f, 3, 0);
    rt_color c;
    g.ambient_light = rt_rgb(1, 0.5f, 0.25f);
    CHECK_INT(rt_scene_set_settings(s, &g), RT_OK);
    CHECK_INT(rt_scene_add_sphere(s, rt_vec(0, 0, 0), 1, add_mat(s, &m), 0, NULL), RT_OK);
    c = render1(s, cam_std(), NULL);
    CHECK_POV(c, 2.40039, 0.89990, 0.30005);
    CHECK_EXACT(c, 0.8 * 3 * 1, 0.6 * 3 * 0.5, 0.4 * 3 * 0.25);
}

static void t02b_emission(void)
{
    /* emission is scaled by the pigment but not by ambient_light */
    rt_scene *s = new_scene();
    rt_settings g = rt_settings_default();
    rt_material m = finish_material(0.8f, 0.6f, 0.4f, 0, 0);
    rt_color c;
    m.finish.emission = rt_rgb(0.5f, 1, 2);
    g.ambient_light = rt_rgb(1, 0.5f, 0.25f);
    CHECK_INT(rt_scene_set_settings(s, &g), RT_OK);
    CHECK_INT(rt_scene_add_sphere(s, rt_vec(0, 0, 0), 1, add_mat(s, &m), 0, NULL), RT_OK);
    c = render1(s, cam_std(), NULL);
    CHECK_EXACT(c, 0.8 * 0.5, 0.6 * 1, 0.4 * 2);
}

static void t03_diffuse(void)
{
    rt_material m = finish_material(C0, C1, C2, 0, 0.8f);
    rt_color c = sph_scene(&m);
    double k = 0.8 * std_nl();
    CHECK_POV(c, 0.21472, 0.25781, 0.30078);
    CHECK_EXACT(c, k * C0, k * C1, k * C2);
}

static void t04_brilliance(void)
{
    rt_material m = finish_material(C0, C1, C2, 0, 0.8f);
    rt_color c;
    double k = 0.8 * pow(std_nl(), 2.5);
    m.finish.brilliance = 2.5f;
    c = sph_scene(&m);
    CHECK_POV(c, 0.08447, 0.10138, 0.11829);
    CHECK_EXACT(c, k * C0, k * C1, k * C2);
}

static void t05_phong(void)
{
    rt_material m = finish_material(C0, C1, C2, 0, 0);
    rt_color c;
    /* the mirrored view ray is (0,0,-1), so cos(alpha) = n.l */
    double k = pow(std_nl(), 10);
    m.finish.phong = 1;
    m.finish.phong_size = 10;
    c = sph_scene(&m);
    CHECK_POV(c, 0.00199, 0.00199, 0.00199);
    CHECK_EXACT(c, k, k, k);
}

static void t06_specular(void)
{
    rt_material m = finish_material(C0, C1, C2, 0, 0);
    rt_color c;
    ldvec l = ld_norm(ldv3(10, 10, -9)), v = ldv3(0, 0, -1), n = ldv3(0, 0, -1);
    ldvec h = ld_mul(ld_add(v, l), 0.5L);
    double k = pow((double)(ld_dot(h, n) / ld_len(h)), 1 / 0.1);
    m.finish.specular = 1;
    m.finish.roughness = 0.1f;
    c = sph_scene(&m);
    CHECK_POV(c, 0.26807, 0.26807, 0.26807);
    CHECK_EXACT(c, k, k, k);
}

static void t07_metallic(void)
{
    rt_material m = finish_material(C0, C1, C2, 0, 0);
    rt_color c;
    double k = pow(std_nl(), 10);
    /* x is the light's incidence angle over 90 degrees */
    double F = metal_F(acos(std_nl()) / (PI / 2));
    m.finish.phong = 1;
    m.finish.phong_size = 10;
    m.finish.metallic = 1;
    c = sph_scene(&m);
    CHECK_POV(c, 0.00105, 0.00124, 0.00142);
    CHECK_EXACT(c, k * (1 + (1 - F) * (C0 - 1)), k * (1 + (1 - F) * (C1 - 1)), k * (1 + (1 - F) * (C2 - 1)));
}

static void t08_light_fade(void)
{
    rt_scene *s = new_scene();
    rt_material m = finish_material(C0, C1, C2, 0, 0.8f);
    rt_light l = rt_light_default();
    rt_color c;
    double dist = sqrt(281.0), att = 2 / (1 + pow(dist / 5, 2)), k = 0.8 * std_nl() * att;
    l.position = rt_vec(10, 10, -10);
    l.color = rt_rgb(1, 0.5f, 0.25f);
    l.fade_distance = 5;
    l.fade_power = 2;
    CHECK_INT(rt_scene_add_light(s, &l, NULL), RT_OK);
    CHECK_INT(rt_scene_add_sphere(s, rt_vec(0, 0, 0), 1, add_mat(s, &m), 0, NULL), RT_OK);
    c = render1(s, cam_std(), NULL);
    CHECK_POV(c, 0.03510, 0.02106, 0.01228);
    CHECK_EXACT(c, k * C0, k * C1 * 0.5, k * C2 * 0.25);
}

/* T09/T10: a small sphere between the light and the lit point */
static rt_color blocker_scene(rt_rgbft blocker, unsigned flags)
{
    rt_scene *s = new_scene();
    rt_material m = finish_material(C0, C1, C2, 0.1f, 0.8f);
    rt_material b = rt_material_default();
    b.pigment.color[0] = blocker;
    CHECK_INT(rt_scene_add_sphere(s, rt_vec(0, 0, 0), 1, add_mat(s, &m), 0, NULL), RT_OK);
    CHECK_INT(rt_scene_add_sphere(s, rt_vec(2, 2, -3), 0.5, add_mat(s, &b), flags, NULL), RT_OK);
    add_std_light(s);
    return render1(s, cam_std(), NULL);
}

static void t09_shadow(void)
{
    rt_color c = blocker_scene(rt_rgbft_rgb(1, 1, 1), 0);
    double k = 0.8 * std_nl();
    CHECK_POV(c, 0.04999, 0.06, 0.07001);
    CHECK_EXACT(c, 0.1 * C0, 0.1 * C1, 0.1 * C2);
    /* the same blocker with no_shadow: fully lit */
    c = blocker_scene(rt_rgbft_rgb(1, 1, 1), RT_OBJECT_NO_SHADOW);
    CHECK_EXACT(c, (0.1 + k) * C0, (0.1 + k) * C1, (0.1 + k) * C2);
    /* the deprecated name of the flag still means the same */
    c = blocker_scene(rt_rgbft_rgb(1, 1, 1), RT_NO_SHADOW);
    CHECK_EXACT(c, (0.1 + k) * C0, (0.1 + k) * C1, (0.1 + k) * C2);
}

static void t10_transparent_shadow(void)
{
    rt_color c = blocker_scene(rgbft(1, 0.5f, 0.25f, 0.6f, 0.3f), 0);
    double k = 0.8 * std_nl();
    /* the blocker is crossed twice; each surface passes c*f + t */
    double a0 = 1 * 0.6 + 0.3, a1 = 0.5 * 0.6 + 0.3, a2 = 0.25 * 0.6 + 0.3;
    CHECK_POV(c, 0.22400, 0.15283, 0.13086);
    CHECK_EXACT(c, 0.1 * C0 + k * C0 * a0 * a0, 0.1 * C1 + k * C1 * a1 * a1, 0.1 * C2 + k * C2 * a2 * a2);
}

static void t11_reflection(void)
{
    rt_scene *s = new_scene();
    rt_material m = finish_material(1, 1, 1, 0, 0);
    rt_color c;
    m.finish.reflection_min = m.finish.reflection_max = rt_rgb(0.5f, 0.5f, 0.5f);
    set_background(s, 0.2f, 0.4f, 0.6f);
    CHECK_INT(rt_scene_add_plane(s, rt_vec(0, 0, 1), 1, add_mat(s, &m), 0, NULL), RT_OK);
    c = render1(s, cam_std(), NULL);
    CHECK_POV(c, 0.09998, 0.19995, 0.30005);
    CHECK_EXACT(c, 0.1, 0.2, 0.3);
}

static void t12_fresnel(void)
{
    rt_scene *s = new_scene();
    rt_material m = finish_material(0, 0, 0, 0, 0);
    rt_color c;
    double R = fresnel(1, 1.5);
    m.finish.reflection_min = rt_rgb(0, 0, 0);
    m.finish.reflection_max = rt_rgb(1, 1, 1);
    m.finish.reflection_fresnel = 1;
    m.interior.ior = 1.5f;
    set_background(s, 0.2f, 0.4f, 0.6f);
    CHECK_INT(rt_scene_add_plane(s, rt_vec(0, 0, 1), 1, add_mat(s, &m), 0, NULL), RT_OK);
    c = render1(s, cam_std(), NULL);
    CHECK_NEAR(R, 0.04, 1e-12); /* the closed form itself, at normal incidence */
    CHECK_POV(c, 0.00800, 0.01601, 0.02400);
    CHECK_EXACT(c, R * 0.2, R * 0.4, R * 0.6);
}

/* Fresnel off normal incidence, where eta and 1/eta differ (T12 cannot tell them apart):
   45 degrees onto the plane of T13. Seen from outside the glass half-space the closed form
   of the Fresnel reflectance for unpolarised light applies (as in t12_fresnel); with the
   camera inside it (a plane's inside is the half-space behind its normal, as in T16) the
   ray leaves glass beyond the critical angle and the reflection is total. POV-Ray 3.7.0.10
   gives .01004 .02010 .03014 and .2 .4 .6 for the two (16-bit linear PNG, 1x1). */
static rt_color fresnel_45_scene(rt_real nz)
{
    rt_scene *s = new_scene();
    rt_material m = finish_material(0, 0, 0, 0, 0);
    m.finish.reflection_min = rt_rgb(0, 0, 0);
    m.finish.reflection_max = rt_rgb(1, 1, 1);
    m.finish.reflection_fresnel = 1;
    m.interior.ior = 1.5f;
    set_background(s, 0.2f, 0.4f, 0.6f);
    CHECK_INT(rt_scene_add_plane(s, rt_vec(0, 0, nz), 0, add_mat(s, &m), 0, NULL), RT_OK);
    return render1(s, cam_desc(rt_vec(0, 0, -1), rt_vec(1, 0, 0)), NULL);
}

static void t12b_fresnel_45(void)
{
    double R = fresnel(cos(PI / 4), 1.5);
    rt_color c = fresnel_45_scene(-1);
    CHECK_REL(R, fresnel_sp(PI / 4, 1.5), 1e-12, 0); /* the formula is the usual one */
    CHECK_POV(c, 0.01004, 0.02010, 0.03014);
    CHECK_EXACT(c, R * 0.2, R * 0.4, R * 0.6);
    c = fresnel_45_scene(1);
    CHECK_EXACT(c, 0.2, 0.4, 0.6);
}

static void t13_falloff(void)
{
    rt_scene *s = new_scene();
    rt_material m = finish_material(0, 0, 0, 0, 0);
    rt_color c;
    double sfall = pow(1 - cos(PI / 4), 2), R = sfall * 0.9 + (1 - sfall) * 0.1;
    m.finish.reflection_min = rt_rgb(0.1f, 0.1f, 0.1f);
    m.finish.reflection_max = rt_rgb(0.9f, 0.9f, 0.9f);
    m.finish.reflection_falloff = 2;
    set_background(s, 0.2f, 0.4f, 0.6f);
    CHECK_INT(rt_scene_add_plane(s, rt_vec(0, 0, 1), 0, add_mat(s, &m), 0, NULL), RT_OK);
    c = render1(s, cam_desc(rt_vec(0, 0, -1), rt_vec(1, 0, 0)), NULL);
    CHECK_POV(c, 0.03372, 0.06744, 0.10120);
    CHECK_EXACT(c, R * 0.2, R * 0.4, R * 0.6);
}

static void t14_filter_transmit(void)
{
    rt_scene *s = new_scene();
    rt_material m = rt_material_default();
    rt_color c;
    m.pigment.color[0] = rgbft(1, 0.5f, 0.25f, 0.6f, 0.3f);
    m.finish.ambient = rt_rgb(1, 1, 1);
    m.finish.diffuse = 0;
    set_background(s, 0.2f, 0.4f, 0.6f);
    CHECK_INT(rt_scene_add_plane(s, rt_vec(0, 0, 1), 1, add_mat(s, &m), 0, NULL), RT_OK);
    c = render1(s, cam_std(), NULL);
    /* own colour times a = 1 - f - t, plus the background through c*f + t */
    CHECK_POV(c, 0.28003, 0.29004, 0.29492);
    CHECK_EXACT(c, 0.1 * 1 + 0.9 * 0.2, 0.1 * 0.5 + 0.6 * 0.4, 0.1 * 0.25 + 0.45 * 0.6);
}

/* T15/T16 used a pigment function of x on the back plane to read the hit point back.
   Here a closest-hit program does the same: it answers the back plane's hit with
   scale * p.x and leaves every other surface to the POV-Ray shader. */
typedef struct probe { int material; double scale; } probe;

static rt_color probe_hit(rt_context *ctx, const rt_ray *ray, const rt_hit *hit, const rt_path *path, void *user)
{
    const probe *pr = (const probe *)user;
    if (hit->material == pr->material) {
        float v = (float)(pr->scale * (double)hit->p.x);
        return rt_rgb(v, v, v);
    }
    return rt_shade_povray(ctx, ray, hit, path);
}

static rt_color glass_plane_scene(rt_camera_desc cd, rt_real back_d, double scale, rt_rgbft glass_pigment)
{
    rt_scene *s = new_scene();
    rt_material glass = rt_material_default(), back = rt_material_default();
    rt_programs prog;
    probe pr;
    glass.pigment.color[0] = glass_pigment;
    glass.finish.ambient = rt_rgb(0, 0, 0);
    glass.finish.diffuse = 0;
    glass.interior.ior = 1.5f;
    back.pigment.color[0] = rt_rgbft_rgb(1, 0, 0);
    CHECK_INT(rt_scene_add_plane(s, rt_vec(0, 0, -1), 0, add_mat(s, &glass), 0, NULL), RT_OK);
    pr.material = add_mat(s, &back);
    pr.scale = scale;
    CHECK_INT(rt_scene_add_plane(s, rt_vec(0, 0, -1), back_d, pr.material, 0, NULL), RT_OK);
    memset(&prog, 0, sizeof prog);
    prog.closest_hit = probe_hit;
    prog.user = &pr;
    return render1(s, cd, &prog);
}

static void t15_refraction(void)
{
    /* 45 degrees onto ior 1.5, then 2 units of glass to the plane z = 2 */
    rt_color c = glass_plane_scene(cam_desc(rt_vec(0, 0, -1), rt_vec(1, 0, 0)), -2, 0.25, rgbft(1, 1, 1, 0, 1));
    double x = 1 + 2 * tan(asin(sin(PI / 4) / 1.5));
    CHECK_POV(c, 0.51709, 0.51709, 0.51709);
    CHECK_REL(c.r, 0.25 * x, EXACT_REL, EXACT_ABS);
    /* with a filtering pigment the refracted light is multiplied by F = c f + t */
    c = glass_plane_scene(cam_desc(rt_vec(0, 0, -1), rt_vec(1, 0, 0)), -2, 0.25, rgbft(1, 0.8f, 0.6f, 1, 0));
    CHECK_EXACT(c, 0.25 * x, 0.8 * 0.25 * x, 0.6 * 0.25 * x);
}

static void t16_total_internal_reflection(void)
{
    /* The camera is inside the glass half-space z > 0 and meets its surface at 60 degrees,
       beyond the critical angle: the mirror ray goes on to the plane z = 3. */
    rt_camera_desc cd = cam_desc(rt_vec(0, 0, 1), rt_vec((rt_real)0.866025403784, 0, (rt_real)0.5));
    rt_color c = glass_plane_scene(cd, -3, 0.1, rgbft(1, 1, 1, 0, 1));
    double x = sqrt(3.0) + 3 * tan(PI / 3);
    CHECK_POV(c, 0.69287, 0.69287, 0.69287);
    CHECK_REL(c.r, 0.1 * x, EXACT_REL, EXACT_ABS);
    /* the mirror ray of total internal reflection is not filtered by F: POV-Ray adds it
       at full strength */
    c = glass_plane_scene(cd, -3, 0.1, rgbft(1, 0.8f, 0.6f, 1, 0));
    CHECK_EXACT(c, 0.1 * x, 0.1 * x, 0.1 * x);
}

static rt_color mirrors_scene(int max_trace_level)
{
    rt_scene *s = new_scene();
    rt_settings g = rt_settings_default();
    rt_material m = finish_material(1, 1, 1, 1, 0);
    int id;
    m.finish.reflection_min = m.finish.reflection_max = rt_rgb(0.5f, 0.5f, 0.5f);
    if (max_trace_level) g.max_trace_level = max_trace_level;
    CHECK_INT(rt_scene_set_settings(s, &g), RT_OK);
    id = add_mat(s, &m);
    CHECK_INT(rt_scene_add_plane(s, rt_vec(0, 0, 1), 1, id, 0, NULL), RT_OK);
    CHECK_INT(rt_scene_add_plane(s, rt_vec(0, 0, 1), -2, id, 0, NULL), RT_OK);
    return render1(s, cam_desc(rt_vec(0, 0, -1), rt_vec(0, 0, 0)), NULL);
}

static void t17_max_trace_level(void)
{
    rt_color c = mirrors_scene(0); /* the default, 5 */
    CHECK_POV(c, 1.9375, 1.9375, 1.9375);
    CHECK_EXACT(c, 1 + 0.5 + 0.25 + 0.125 + 0.0625, 1.9375, 1.9375);
    c = mirrors_scene(2);
    CHECK_EXACT(c, 1.5, 1.5, 1.5);
    c = mirrors_scene(1);
    CHECK_EXACT(c, 1.0, 1.0, 1.0);
}

static void t18_colour_promotion(void)
{
    /* pigment { color 0.5 } is rgbft .5 in all five channels, and background { color 0.5 }
       is .5 * (1 - .5) = .25: that conversion belongs to a scene reader, so it is
       written out here */
    rt_scene *s = new_scene();
    rt_material m = rt_material_default();
    rt_color c;
    m.pigment.color[0] = rgbft(0.5f, 0.5f, 0.5f, 0.5f, 0.5f);
    m.finish.ambient = rt_rgb(1, 1, 1);
    m.finish.diffuse = 0;
    set_background(s, 0.25f, 0.25f, 0.25f);
    CHECK_INT(rt_scene_add_sphere(s, rt_vec(0, 0, 0), 1, add_mat(s, &m), 0, NULL), RT_OK);
    c = render1(s, cam_std(), NULL);
    CHECK_POV(c, 0.14062, 0.14062, 0.14062);
    CHECK_EXACT(c, 0.140625, 0.140625, 0.140625);
}

static rt_color opacity_scene(int legacy)
{
    rt_scene *s = new_scene();
    rt_settings g = rt_settings_default();
    rt_material m = rt_material_default();
    m.pigment.color[0] = rgbft(0.5f, 0.5f, 0.25f, 0.6f, 0.3f);
    m.finish.ambient = rt_rgb(1, 1, 1);
    m.finish.diffuse = 0;
    g.background = rt_rgb(0.2f, 0.4f, 0.6f);
    g.legacy_opacity = legacy;
    CHECK_INT(rt_scene_set_settings(s, &g), RT_OK);
    CHECK_INT(rt_scene_add_plane(s, rt_vec(0, 0, 1), 1, add_mat(s, &m), 0, NULL), RT_OK);
    return render1(s, cam_std(), NULL);
}

static void t19_opacity(void)
{
    /* 3.6 scenes: a = 1 - (f * max(r,g,b) + t) = .4; 3.7: a = 1 - f - t = .1 */
    rt_color c = opacity_scene(1);
    CHECK_POV(c, 0.32007, 0.43994, 0.37012);
    CHECK_EXACT(c, 0.4 * 0.5 + 0.6 * 0.2, 0.4 * 0.5 + 0.6 * 0.4, 0.4 * 0.25 + 0.45 * 0.6);
    c = opacity_scene(0);
    CHECK_POV(c, 0.17004, 0.29004, 0.29492);
    CHECK_EXACT(c, 0.1 * 0.5 + 0.6 * 0.2, 0.1 * 0.5 + 0.6 * 0.4, 0.1 * 0.25 + 0.45 * 0.6);
}

/* Interior fade, as POV-Ray 3.7 computes it: a ray leaving an object it travelled
   inside for a depth D is scaled by fade_color + (1 - fade_color) / (1 + (D/fd)^fp), or
   by exp(-(1 - fade_color) D / fd) for fade_power >= 1000; and shadow rays through it are
   faded the same way. A fully transmitting sphere of radius 1 with ior 1 has
   D = 2 along a diameter. POV-Ray 3.7.0.10 gives .6 .4 .2 for the first and for the
   shadow (16-bit linear PNG, 1x1). */
static rt_material fade_glass(float power)
{
    rt_material g = rt_material_default();
    g.pigment.color[0] = rgbft(1, 1, 1, 0, 1);
    g.finish.ambient = rt_rgb(0, 0, 0);
    g.finish.diffuse = 0;
    g.interior.fade_distance = 1;
    g.interior.fade_power = power;
    g.interior.fade_color = rt_rgb(0.5f, 0.25f, 0);
    return g;
}

static void interior_fade(void)
{
    rt_scene *s;
    rt_material m = finish_material(1, 1, 1, 1, 0), g = fade_glass(2);
    rt_light l = rt_light_default();
    rt_color c;
    /* seen through, along a diameter, against a white ambient plane */
    s = new_scene();
    CHECK_INT(rt_scene_add_sphere(s, rt_vec(0, 0, 0), 1, add_mat(s, &g), 0, NULL), RT_OK);
    CHECK_INT(rt_scene_add_plane(s, rt_vec(0, 0, 1), 3, add_mat(s, &m), 0, NULL), RT_OK);
    c = render1(s, cam_std(), NULL);
    CHECK_EXACT(c, 0.5 + 0.5 / 5, 0.25 + 0.75 / 5, 0 + 1.0 / 5);
    s = new_scene();
    g = fade_glass(1000);
    CHECK_INT(rt_scene_add_sphere(s, rt_vec(0, 0, 0), 1, add_mat(s, &g), 0, NULL), RT_OK);
    CHECK_INT(rt_scene_add_plane(s, rt_vec(0, 0, 1), 3, add_mat(s, &m), 0, NULL), RT_OK);
    c = render1(s, cam_std(), NULL);
    CHECK_EXACT(c, exp(-0.5 * 2), exp(-0.75 * 2), exp(-1.0 * 2));
    /* in a shadow ray: the light behind the camera, the sphere between it and the lit
       point, out of the camera's view */
    s = new_scene();
    m = finish_material(1, 1, 1, 0, 1);
    g = fade_glass(2);
    CHECK_INT(rt_scene_add_plane(s, rt_vec(0, 0, 1), 1, add_mat(s, &m), 0, NULL), RT_OK);
    CHECK_INT(rt_scene_add_sphere(s, rt_vec(0, 0, -7), 1, add_mat(s, &g), 0, NULL), RT_OK);
    l.position = rt_vec(0, 0, -10);
    CHECK_INT(rt_scene_add_light(s, &l, NULL), RT_OK);
    c = render1(s, cam_std(), NULL);
    CHECK_POV(c, 0.6, 0.4, 0.2);
    CHECK_EXACT(c, 0.5 + 0.5 / 5, 0.25 + 0.75 / 5, 0 + 1.0 / 5);
}

/* Fresnel reflectivity in nested interiors. POV-Ray 3.7 takes the relative ior for the
   Fresnel term from its ComputeRelativeIOR(), which differs from the refraction's
   bookkeeping (a stack of the interiors the ray is in) when the ray is inside more than
   one object: leaving the innermost object it divides that object's ior by itself (1, so R = reflection_min),
   and leaving an object that is not the innermost it uses n_innermost / n_object. The
   scenes: an opaque, self-lit (ambient .5) core with reflection {0, 1 fresnel}, ior 2.4,
   seen from its centre, alone and inside a clear shell of ior 1.33; and an opaque sphere
   (ior 1.5) seen from inside where its surface lies within an overlapping clear sphere
   (ior 1.2). POV-Ray 3.7.0.10 gives .60159, .50001 and .50617 (16-bit linear PNG, 1x1). */
static rt_color nested_fresnel_scene(int variant)
{
    rt_scene *s = new_scene();
    rt_material core = finish_material(1, 1, 1, 0.5f, 0), clear = rt_material_default();
    rt_camera_desc cd = cam_desc(rt_vec(0, 0, 0), rt_vec(0, 0, 1));
    core.finish.reflection_min = rt_rgb(0, 0, 0);
    core.finish.reflection_max = rt_rgb(1, 1, 1);
    core.finish.reflection_fresnel = 1;
    core.interior.ior = variant == 2 ? 1.5f : 2.4f;
    clear.pigment.color[0] = rgbft(1, 1, 1, 0, 1);
    clear.finish.ambient = rt_rgb(0, 0, 0);
    clear.finish.diffuse = 0;
    clear.interior.ior = variant == 2 ? 1.2f : 1.33f;
    set_background(s, 0.2f, 0.4f, 0.6f);
    if (variant == 1) CHECK_INT(rt_scene_add_sphere(s, rt_vec(0, 0, 0), 2, add_mat(s, &clear), 0, NULL), RT_OK);
    CHECK_INT(rt_scene_add_sphere(s, rt_vec(0, 0, 0), 1, add_mat(s, &core), 0, NULL), RT_OK);
    if (variant == 2) {
        CHECK_INT(rt_scene_add_sphere(s, rt_vec(0, 0, 1), 1.5, add_mat(s, &clear), 0, NULL), RT_OK);
        cd = cam_desc(rt_vec(0, 0, (rt_real)0.3), rt_vec(0, 0, 1));
    }
    return render1(s, cd, NULL);
}

static void nested_fresnel(void)
{
    /* alone: R at normal incidence from inside, bounced until the weight R^k falls below
       adc_bailout (1/255): 1 + R + R^2 + R^3 */
    double R = fresnel(1, 1 / 2.4), r2;
    rt_color c = nested_fresnel_scene(0);
    CHECK_POV(c, 0.60159, 0.60159, 0.60159);
    CHECK_EXACT(c, 0.5 * (1 + R + R * R + R * R * R), 0.5 * (1 + R + R * R + R * R * R), 0.5 * (1 + R + R * R + R * R * R));
    /* inside the shell: relative ior 1, no reflection */
    c = nested_fresnel_scene(1);
    CHECK_POV(c, 0.50001, 0.50001, 0.50001);
    CHECK_EXACT(c, 0.5, 0.5, 0.5);
    /* leaving the outer of two overlapping objects: n = 1.2 / 1.5; the one reflection sees
       the far side of the sphere (its own reflection is below adc_bailout) */
    r2 = fresnel(1, 1.2 / 1.5);
    c = nested_fresnel_scene(2);
    CHECK_POV(c, 0.50617, 0.50617, 0.50617);
    CHECK_EXACT(c, 0.5 + 0.5 * r2, 0.5 + 0.5 * r2, 0.5 + 0.5 * r2);
}

/* Model facts that the single-pixel table does not cover. */
static void lights_extra(void)
{
    rt_scene *s;
    rt_material m = finish_material(C0, C1, C2, 0.1f, 0.8f);
    rt_light l = rt_light_default();
    rt_color c;
    double k = 0.8 * std_nl(), ph = pow(std_nl(), 10);
    m.finish.phong = 1;
    m.finish.phong_size = 10;

    /* a shadowless light lights diffusely but adds no highlight */
    s = new_scene();
    l.position = rt_vec(10, 10, -10);
    l.shadowless = 1;
    CHECK_INT(rt_scene_add_light(s, &l, NULL), RT_OK);
    CHECK_INT(rt_scene_add_sphere(s, rt_vec(0, 0, 0), 1, add_mat(s, &m), 0, NULL), RT_OK);
    c = render1(s, cam_std(), NULL);
    CHECK_EXACT(c, (0.1 + k) * C0, (0.1 + k) * C1, (0.1 + k) * C2);

    /* the same with shadows: the highlight is back */
    s = new_scene();
    l.shadowless = 0;
    CHECK_INT(rt_scene_add_light(s, &l, NULL), RT_OK);
    CHECK_INT(rt_scene_add_sphere(s, rt_vec(0, 0, 0), 1, add_mat(s, &m), 0, NULL), RT_OK);
    c = render1(s, cam_std(), NULL);
    CHECK_EXACT(c, (0.1 + k) * C0 + ph, (0.1 + k) * C1 + ph, (0.1 + k) * C2 + ph);

    /* a light behind the surface adds nothing, highlights included */
    s = new_scene();
    l.position = rt_vec(10, 10, 10);
    CHECK_INT(rt_scene_add_light(s, &l, NULL), RT_OK);
    CHECK_INT(rt_scene_add_sphere(s, rt_vec(0, 0, 0), 1, add_mat(s, &m), 0, NULL), RT_OK);
    c = render1(s, cam_std(), NULL);
    CHECK_EXACT(c, 0.1 * C0, 0.1 * C1, 0.1 * C2);

    /* a plane lit from behind, seen from the front: the normal faces the viewer, so the
       light is back-facing and POV-Ray drops it, shadow test and all, so only the ambient
       term is left, although
       nothing stands between the light and the surface */
    s = new_scene();
    l.position = rt_vec(2, 1, 10);
    CHECK_INT(rt_scene_add_light(s, &l, NULL), RT_OK);
    CHECK_INT(rt_scene_add_plane(s, rt_vec(0, 0, 1), -1, add_mat(s, &m), 0, NULL), RT_OK);
    c = render1(s, cam_std(), NULL);
    CHECK_EXACT(c, 0.1 * C0, 0.1 * C1, 0.1 * C2);

    /* two lights simply add; a plane with a non-unit normal is lit like a unit one */
    s = new_scene();
    l.position = rt_vec(0, 0, -10);
    l.color = rt_rgb(0.25f, 0.5f, 1);
    CHECK_INT(rt_scene_add_light(s, &l, NULL), RT_OK);
    l.position = rt_vec(10, 0, -10);
    l.color = rt_rgb(1, 1, 1);
    CHECK_INT(rt_scene_add_light(s, &l, NULL), RT_OK);
    m.finish.phong = 0;
    CHECK_INT(rt_scene_add_plane(s, rt_vec(0, 0, -7), 1, add_mat(s, &m), 0, NULL), RT_OK); /* z = -1 */
    c = render1(s, cam_std(), NULL);
    {
        double k2 = 0.8 * (9.0 / sqrt(181.0));
        CHECK_EXACT(c, (0.1 + 0.8 * 0.25 + k2) * C0, (0.1 + 0.8 * 0.5 + k2) * C1, (0.1 + 0.8 + k2) * C2);
    }
}

static void pigments(void)
{
    rt_pigment p;
    rt_rgbft c;
    memset(&p, 0, sizeof p);
    p.type = RT_PIGMENT_SOLID;
    p.color[0] = rgbft(0.1f, 0.2f, 0.3f, 0.4f, 0.5f);
    c = rt_pigment_eval(&p, rt_vec(3, -7, 11));
    CHECK_EXACT(c, 0.1, 0.2, 0.3);
    CHECK_REL(c.f, 0.4, EXACT_REL, 0);
    CHECK_REL(c.t, 0.5, EXACT_REL, 0);

    /* POV-Ray's checker, measured with POV-Ray 3.7.0.10 (orthographic 1x1 renders of a
       checker plane): the first colour where floor(x) + floor(y) + floor(z) is even, with
       a tolerance of 1e-10 on each floor (x = -0.9e-10 still gives the first colour, -1.1e-10
       the second), so points a hair below an integer, as plane hits at y = 0 are, count as
       on it, and points 1e-8 below do not */
    p.type = RT_PIGMENT_CHECKER;
    p.color[0] = rt_rgbft_rgb(1, 1, 1);
    p.color[1] = rt_rgbft_rgb(0, 0, 0);
    CHECK_REL(rt_pigment_eval(&p, rt_vec(0.5, 0.5, 0.5)).r, 1, 0, 0);
    CHECK_REL(rt_pigment_eval(&p, rt_vec(1.5, 0.5, 0.5)).r, 0, 0, 0);
    CHECK_REL(rt_pigment_eval(&p, rt_vec(-0.5, 0.5, 0.5)).r, 0, 0, 0);
    CHECK_REL(rt_pigment_eval(&p, rt_vec(0.5, 0.5, 1)).r, 0, 0, 0);
    CHECK_REL(rt_pigment_eval(&p, rt_vec(-0.5, -0.5, 0.5)).r, 1, 0, 0);
    CHECK_REL(rt_pigment_eval(&p, rt_vec(0.5, 0.5, (rt_real)-1e-12)).r, 1, 0, 0);
    CHECK_REL(rt_pigment_eval(&p, rt_vec(0.5, 0.5, (rt_real)-1e-8)).r, 0, 0, 0);
    CHECK_REL(rt_pigment_eval(&p, rt_vec((rt_real)-1e-12, 0.5, 0.5)).r, 1, 0, 0);
    CHECK_REL(rt_pigment_eval(&p, rt_vec((rt_real)-5e-11, 0.5, 0.5)).r, 1, 0, 0);
    CHECK_REL(rt_pigment_eval(&p, rt_vec((rt_real)-1e-7, 0.5, 0.5)).r, 0, 0, 0);
    /* pattern transform: scale, then translate, i.e. evaluated at (p - translate) / scale */
    p.scale = rt_vec(2, 2, 2);
    p.translate = rt_vec(1, 0, 0);
    CHECK_REL(rt_pigment_eval(&p, rt_vec(1.5, 0.5, 0.5)).r, 1, 0, 0);  /* (0.25, .25, .25) */
    CHECK_REL(rt_pigment_eval(&p, rt_vec(0.5, 0.5, 0.5)).r, 0, 0, 0);  /* (-0.25, .25, .25) */
    CHECK_REL(rt_pigment_eval(&p, rt_vec(3.5, 0.5, 0.5)).r, 0, 0, 0);  /* (1.25, .25, .25) */
    /* a zero component of scale means 1 */
    p.scale = rt_vec(0, 0, 0);
    p.translate = rt_vec(0, 0, 0);
    CHECK_REL(rt_pigment_eval(&p, rt_vec(1.5, 0.5, 0.5)).r, 0, 0, 0);
}

/* ---- normal programs: the shading normal perturbed ---- */
/* What a normal program answers (user): `to` scaled by `len` where it is called with the
   hit point and normal it expects (the unit sphere's (0,0,-1), facing the camera at z = -5,
   or the plane's), else the normal unchanged, so that a wrong argument shows in the colour. */
typedef struct tilt { rt_vec3 at, n, to; double len; } tilt;

static rt_vec3 tilt_normal(rt_vec3 p, const struct rt_hit *hit, rt_vec3 n, void *user)
{
    const tilt *t = (const tilt *)user;
    rt_vec3 d = rt_vec(p.x - t->at.x, p.y - t->at.y, p.z - t->at.z), e = rt_vec(n.x - t->n.x, n.y - t->n.y, n.z - t->n.z);
    if (!hit || fabs(d.x) + fabs(d.y) + fabs(d.z) > 1e-5 || fabs(e.x) + fabs(e.y) + fabs(e.z) > 1e-5) return n;
    return rt_vec((rt_real)(t->to.x * t->len), (rt_real)(t->to.y * t->len), (rt_real)(t->to.z * t->len));
}

static rt_color tilted_sphere(const tilt *t, int seen_from_inside)
{
    rt_material m = finish_material(C0, C1, C2, 0.1f, 0.8f);
    m.normal.program = tilt_normal;
    m.normal.user = (void *)t;
    if (seen_from_inside) {
        rt_scene *s = new_scene();
        CHECK_INT(rt_scene_add_sphere(s, rt_vec(0, 0, 0), 1, add_mat(s, &m), RT_OBJECT_NO_SHADOW, NULL), RT_OK);
        add_std_light(s);
        return render1(s, cam_desc(rt_vec(0, 0, 0), rt_vec(0, 0, -1)), NULL);
    }
    return sph_scene(&m);
}

/* A mirror plane z = 0 facing the camera at z = -1, its normal tilted by the program; a red
   sphere where the mirror ray goes (dir), blue behind the camera, green background. */
static rt_color tilted_mirror(const tilt *t, rt_vec3 dir)
{
    rt_scene *s = new_scene();
    rt_material m = finish_material(0, 0, 0, 0, 0), red = finish_material(1, 0, 0, 1, 0);
    rt_material blue = finish_material(0, 0, 1, 1, 0);
    m.finish.reflection_min = m.finish.reflection_max = rt_rgb(1, 1, 1);
    m.normal.program = tilt_normal;
    m.normal.user = (void *)t;
    set_background(s, 0, 1, 0);
    CHECK_INT(rt_scene_add_plane(s, rt_vec(0, 0, -1), 0, add_mat(s, &m), 0, NULL), RT_OK);
    CHECK_INT(rt_scene_add_sphere(s, rt_vec(8 * dir.x, 8 * dir.y, 8 * dir.z), 1.5f, add_mat(s, &red), 0, NULL), RT_OK);
    CHECK_INT(rt_scene_add_sphere(s, rt_vec(0, 0, -9), 1.5f, add_mat(s, &blue), 0, NULL), RT_OK);
    return render1(s, cam_desc(rt_vec(0, 0, -1), rt_vec(0, 0, 0)), NULL);
}

static void normal_programs(void)
{
    double k0 = 0.8 * std_nl() + 0.1, s281 = sqrt(281.0);
    tilt t;
    rt_vec3 r;
    rt_color c;
    /* tilted towards the light: full diffuse, whatever length the program returns */
    t.at = rt_vec(0, 0, -1); t.n = rt_vec(0, 0, -1);
    t.to = rt_vec((rt_real)(10 / s281), (rt_real)(10 / s281), (rt_real)(-9 / s281));
    t.len = 7;
    c = tilted_sphere(&t, 0);
    CHECK_EXACT(c, 0.9 * C0, 0.9 * C1, 0.9 * C2);
    /* half way: n.l = cos of half the angle between the normal and the light */
    t.to = rt_vec((rt_real)(10 / s281), (rt_real)(10 / s281), (rt_real)(-9 / s281 - 1));
    t.len = 1;
    {
        double nl = (100.0 / 281 + 100.0 / 281 + (9 / s281 + 1) * 9 / s281) /
                    sqrt(200.0 / 281 + (9 / s281 + 1) * (9 / s281 + 1));
        c = tilted_sphere(&t, 0);
        CHECK_EXACT(c, (0.8 * nl + 0.1) * C0, (0.8 * nl + 0.1) * C1, (0.8 * nl + 0.1) * C2);
    }
    /* a zero or non-finite answer leaves the normal as it was */
    t.len = 0;
    c = tilted_sphere(&t, 0);
    CHECK_EXACT(c, k0 * C0, k0 * C1, k0 * C2);
    t.len = HUGE_VAL;
    c = tilted_sphere(&t, 0);
    CHECK_EXACT(c, k0 * C0, k0 * C1, k0 * C2);
    /* facing away from the ray: not turned back (POV-Ray 3.7), so unlit, ambient only */
    t.to = rt_vec(0, 0, 1);
    t.len = 1;
    c = tilted_sphere(&t, 0);
    CHECK_EXACT(c, 0.1 * C0, 0.1 * C1, 0.1 * C2);
    /* seen from inside (a sphere casting no shadow), the normal handed to the program faces
       the ray: (0,0,1) at (0,0,-1); turned to the light, fully lit */
    t.n = rt_vec(0, 0, 1);
    t.to = rt_vec((rt_real)(10 / s281), (rt_real)(10 / s281), (rt_real)(-9 / s281));
    c = tilted_sphere(&t, 1);
    CHECK_EXACT(c, 0.9 * C0, 0.9 * C1, 0.9 * C2);

    /* the mirror ray follows the tilted normal: to (1,0,-1)/sqrt 2 from straight back */
    t.at = rt_vec(0, 0, 0); t.n = rt_vec(0, 0, -1);
    r = rt_vec((rt_real)sqrt(0.5), 0, (rt_real)-sqrt(0.5));
    t.to = rt_vec(r.x, r.y, r.z - 1);   /* the half vector of r and -d */
    t.len = 1;
    c = tilted_mirror(&t, r);
    CHECK_EXACT(c, 1, 0, 0);
    t.len = 0;
    c = tilted_mirror(&t, r);
    CHECK_EXACT(c, 0, 0, 1);
    /* a tilt that would send it below the surface: mirrored once more about the plane's
       own normal, to (0.550, 0, -0.835) */
    t.to = rt_vec(1, 0, -0.3f);
    t.len = 1;
    {
        double nx = 1 / sqrt(1.09), nz = -0.3 / sqrt(1.09), dn = nz;
        r = rt_vec((rt_real)(-2 * dn * nx), 0, (rt_real)-(1 - 2 * dn * nz));
    }
    c = tilted_mirror(&t, r);
    CHECK_EXACT(c, 1, 0, 0);
}

/* ---- the record program: every traced ray, children before their parent ---- */
typedef struct recorded { rt_ray_type type; int depth, hit, object; rt_color color; } recorded;
typedef struct recorder { int n; recorded r[16]; } recorder;

static void record_ray(rt_context *ctx, const rt_ray_record *rec, void *user)
{
    recorder *k = (recorder *)user;
    (void)ctx;
    if (k->n < 16) {
        recorded *r = &k->r[k->n];
        r->type = rec->type; r->depth = rec->depth; r->hit = rec->hit != NULL;
        r->object = rec->hit ? rec->hit->object : -1; r->color = rec->color;
    }
    k->n++;
}

static int same_color(rt_color a, rt_color b) { return a.r == b.r && a.g == b.g && a.b == b.b; }

/* The scene of T09/T10 (a sphere lit past a blocker) with and without the record program. */
static void blocker_records(rt_rgbft blocker, recorder *k, rt_color *plain, rt_color *recorded_px)
{
    int pass;
    for (pass = 0; pass < 2; pass++) {
        rt_scene *s = new_scene();
        rt_material m = finish_material(C0, C1, C2, 0.1f, 0.8f), b = rt_material_default();
        check_case("pass %d", pass);
        rt_programs prog;
        b.pigment.color[0] = blocker;
        CHECK_INT(rt_scene_add_sphere(s, rt_vec(0, 0, 0), 1, add_mat(s, &m), 0, NULL), RT_OK);
        CHECK_INT(rt_scene_add_sphere(s, rt_vec(2, 2, -3), 0.5, add_mat(s, &b), 0, NULL), RT_OK);
        add_std_light(s);
        memset(&prog, 0, sizeof prog);
        memset(k, 0, sizeof *k);
        prog.record = record_ray;
        prog.user = k;
        if (pass == 0) *plain = render1(s, cam_std(), NULL);
        else *recorded_px = render1(s, cam_std(), &prog);
    }
    check_case(NULL);
}

static void ray_records(void)
{
    recorder k;
    rt_color plain, px;
    double a0 = 1 * 0.6 + 0.3, a1 = 0.5 * 0.6 + 0.3, a2 = 0.25 * 0.6 + 0.3;

    /* an opaque blocker: the shadow ray stops at it (black), then the primary ray */
    blocker_records(rt_rgbft_rgb(1, 1, 1), &k, &plain, &px);
    CHECK(same_color(plain, px));
    if (CHECK_INT(k.n, 2)) {
        CHECK(k.r[0].type == RT_RAY_SHADOW && k.r[0].depth == 2 && k.r[0].hit && k.r[0].object == 1);
        CHECK(same_color(k.r[0].color, rt_rgb(0, 0, 0)));
        CHECK(k.r[1].type == RT_RAY_PRIMARY && k.r[1].depth == 1 && k.r[1].hit && k.r[1].object == 0);
        CHECK(same_color(k.r[1].color, px));
    }

    /* a transparent one: two segments end on its surfaces, the third reaches the light */
    blocker_records(rgbft(1, 0.5f, 0.25f, 0.6f, 0.3f), &k, &plain, &px);
    CHECK(same_color(plain, px));
    if (CHECK_INT(k.n, 4)) {
        int i;
        for (i = 0; i < 3; i++) CHECK(k.r[i].type == RT_RAY_SHADOW && k.r[i].depth == 2);
        CHECK(k.r[0].hit && k.r[0].object == 1 && k.r[1].hit && k.r[1].object == 1 && !k.r[2].hit);
        CHECK_EXACT(k.r[0].color, a0, a1, a2);
        CHECK_EXACT(k.r[1].color, a0 * a0, a1 * a1, a2 * a2);
        CHECK(same_color(k.r[2].color, k.r[1].color));
        CHECK(k.r[3].type == RT_RAY_PRIMARY && k.r[3].depth == 1 && same_color(k.r[3].color, px));
    }

    /* T11's mirror: the reflected ray (depth 2) misses and returns the background */
    {
        rt_scene *s = new_scene();
        rt_material m = finish_material(1, 1, 1, 0, 0);
        rt_programs prog;
        m.finish.reflection_min = m.finish.reflection_max = rt_rgb(0.5f, 0.5f, 0.5f);
        set_background(s, 0.2f, 0.4f, 0.6f);
        CHECK_INT(rt_scene_add_plane(s, rt_vec(0, 0, 1), 1, add_mat(s, &m), 0, NULL), RT_OK);
        memset(&prog, 0, sizeof prog);
        memset(&k, 0, sizeof k);
        prog.record = record_ray;
        prog.user = &k;
        px = render1(s, cam_std(), &prog);
        if (CHECK_INT(k.n, 2)) {
            CHECK(k.r[0].type == RT_RAY_REFLECTED && k.r[0].depth == 2 && !k.r[0].hit);
            CHECK(same_color(k.r[0].color, rt_rgb(0.2f, 0.4f, 0.6f)));
            CHECK(k.r[1].type == RT_RAY_PRIMARY && k.r[1].hit && same_color(k.r[1].color, px));
        }
    }
}

/* The light past the shadow test is found once per shaded point: a layered material's
   layers share it, and a layer whose finish takes nothing from the lights traces no shadow
   ray. The pixel is the one of tracing them all, as a record program (which sees every
   shadow ray) has them traced. */
static void shared_light(void)
{
    int pass;
    rt_color px[2];
    uint64_t shadow[2];
    for (pass = 0; pass < 2; pass++) {
        rt_scene *s = new_scene();
        rt_material top = finish_material(1, 0.5f, 0.25f, 0.1f, 0.6f), mid = finish_material(0.2f, 0.9f, 0.4f, 0.2f, 0);
        rt_material low = finish_material(0.3f, 0.3f, 0.9f, 0.1f, 0.8f), b = rt_material_default();
        rt_programs prog;
        rt_camera cam;
        rt_render_desc rd;
        rt_stats st;
        recorder k;
        float fb[3] = { -1, -1, -1 };
        rt_camera_desc cd = cam_std();
        check_case("pass %d", pass);
        low.finish.phong = 0.5f;
        mid.pigment.color[0].t = 0.5f;
        top.pigment.color[0].f = 0.4f;
        mid.layer_below = add_mat(s, &low) + 1;
        top.layer_below = add_mat(s, &mid) + 1;
        b.pigment.color[0] = rgbft(1, 1, 1, 0.5f, 0.3f);        /* a transparent blocker: its filter on the way */
        CHECK_INT(rt_scene_add_sphere(s, rt_vec(0, 0, 0), 1, add_mat(s, &top), 0, NULL), RT_OK);
        CHECK_INT(rt_scene_add_sphere(s, rt_vec(2, 2, -3), 1, add_mat(s, &b), 0, NULL), RT_OK);
        add_std_light(s);
        CHECK_INT(rt_scene_commit(s), RT_OK);
        CHECK_INT(rt_camera_init(&cam, &cd), RT_OK);
        memset(&rd, 0, sizeof rd);
        memset(&st, 0, sizeof st);
        memset(&prog, 0, sizeof prog);
        memset(&k, 0, sizeof k);
        prog.record = record_ray;
        prog.user = &k;
        rd.width = rd.height = 1;
        rd.camera = &cam;
        rd.framebuffer = fb;
        rd.stats = &st;
        if (pass == 1) rd.programs = prog;
        CHECK_INT(rt_render(s, &rd), RT_OK);
        rt_scene_destroy(s);
        px[pass] = rt_rgb(fb[0], fb[1], fb[2]);
        shadow[pass] = st.rays[RT_RAY_SHADOW];
    }
    check_case(NULL);
    CHECK(same_color(px[0], px[1]));
    CHECK(px[0].r > 0.01f && px[0].g > 0.01f && px[0].b > 0.01f);
    CHECK_INT((int)shadow[0], 1);          /* the top layer's, shared with the lowest */
    CHECK_INT((int)shadow[1], 3);          /* every layer's, as each is shaded */
}

int main(int argc, char **argv)
{
    check_init(argc, argv);
    RUN(t02_ambient);
    RUN(t02b_emission);
    RUN(t03_diffuse);
    RUN(t04_brilliance);
    RUN(t05_phong);
    RUN(t06_specular);
    RUN(t07_metallic);
    RUN(t08_light_fade);
    RUN(t09_shadow);
    RUN(t10_transparent_shadow);
    RUN(t11_reflection);
    RUN(t12_fresnel);
    RUN(t12b_fresnel_45);
    RUN(t13_falloff);
    RUN(t14_filter_transmit);
    RUN(t15_refraction);
    RUN(t16_total_internal_reflection);
    RUN(t17_max_trace_level);
    RUN(t18_colour_promotion);
    RUN(t19_opacity);
    RUN(interior_fade);
    RUN(nested_fresnel);
    RUN(lights_extra);
    RUN(pigments);
    RUN(normal_programs);
    RUN(ray_records);
    RUN(shared_light);
    return check_summary("shading");
}
