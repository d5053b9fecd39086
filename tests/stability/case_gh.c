/* case_gh.c - G. Data hygiene (G1-G3) and H. Coincident surfaces (H1). Included by stab.c. */

#include <pthread.h>
#include <time.h>

/* ---- G1: NaN, Inf and absurd values among 16 valid spheres ---- */
static void g1_valid(sd *s)
{
    int i, m;
    rt_material mat = m_diffuse(0.8f, 0.5f, 0.3f);
    mat.finish.ambient = rt_rgb(0.1f, 0.1f, 0.1f);
    sd_init(s);
    s->set.background = rt_rgb(0.2f, 0.2f, 0.3f);
    m = sd_mat(s, mat);
    for (i = 0; i < 16; i++) sd_sphere(s, rt_vec((rt_real)(i % 4 - 1.5), (rt_real)(i / 4 - 1.5), 0), (rt_real)0.4, m);
    sd_light(s, rt_vec(5, 5, -5), 1);
    sd_cam(s, rt_vec(0, 0, -6), rt_vec(0, 0, 0), 50);
}

static void case_g1(void)
{
    enum { W = 128 };
    volatile double zero = 0;
    double nan_ = zero / zero, inf_ = 1 / zero;
    rt_scene *a, *b;
    sd s;
    rt_material m = rt_material_default();
    float *ia, *ib;
    rt_scene_info ia_info;
    const char *names[11] = {"NaN vertex", "Inf vertex", "NaN radius", "Inf radius", "radius 0", "radius -1",
                             "zero plane normal", "radius 1e300", "vertex 1e300", "NaN centre", "NaN plane distance"};
    rt_result res[11];
    int k, mat, warned = 0, far_ok;
    char fig[512] = "";
    g1_valid(&s);
    b = sd_build(&s, NULL);
    rt_scene_create(&a, NULL);
    rt_scene_set_settings(a, &s.set);
    m = s.mat[0];
    rt_scene_add_material(a, &m, &mat);
    for (k = 0; k < 16; k++) {
        rt_scene_add_sphere(a, s.obj[k].p[0], s.obj[k].r, mat, 0, NULL);
        if (k % 2 == 1 && k / 2 < 11) {
            /* the bad ones between the valid ones */
            int j = k / 2;
            rt_real big = (rt_real)1e300;
            switch (j) {
            case 0: res[j] = rt_scene_add_triangle(a, rt_vec((rt_real)nan_, 0, 0), rt_vec(1, 0, 0), rt_vec(0, 1, 0), mat, 0, NULL); break;
            case 1: res[j] = rt_scene_add_triangle(a, rt_vec((rt_real)inf_, 0, 0), rt_vec(1, 0, 0), rt_vec(0, 1, 0), mat, 0, NULL); break;
            case 2: res[j] = rt_scene_add_sphere(a, rt_vec(0, 0, -2), (rt_real)nan_, mat, 0, NULL); break;
            case 3: res[j] = rt_scene_add_sphere(a, rt_vec(0, 0, -2), (rt_real)inf_, mat, 0, NULL); break;
            case 4: res[j] = rt_scene_add_sphere(a, rt_vec(0, 0, -2), 0, mat, 0, NULL); break;
            case 5: res[j] = rt_scene_add_sphere(a, rt_vec(0, 0, -2), -1, mat, 0, NULL); break;
            case 6: res[j] = rt_scene_add_plane(a, rt_vec(0, 0, 0), 1, mat, 0, NULL); break;
            case 7: res[j] = rt_scene_add_sphere(a, rt_vec(0, 0, 0), big, mat, 0, NULL); break;
            }
        }
    }
    res[8] = rt_scene_add_triangle(a, rt_vec((rt_real)1e300, (rt_real)1e300, 0), rt_vec((rt_real)-1e300, (rt_real)1e300, 0), rt_vec(0, 0, 1), mat, 0, NULL);
    res[9] = rt_scene_add_sphere(a, rt_vec((rt_real)nan_, 0, 0), 1, mat, 0, NULL);
    res[10] = rt_scene_add_plane(a, rt_vec(0, 1, 0), (rt_real)nan_, mat, 0, NULL);
    /* not bad, only absurd: a unit sphere at 1e300 (far beyond anything); rt may keep it */
    far_ok = rt_scene_add_sphere(a, rt_vec((rt_real)1e300, 0, 0), 1, mat, 0, NULL) == RT_OK;
    rt_scene_add_light(a, &s.light[0], NULL);
    rt_scene_commit(a);
    memset(&ia_info, 0, sizeof ia_info);
    rt_scene_get_info(a, &ia_info);
    for (k = 0; k < 11; k++) {
        warned += res[k] == RT_ERROR_DEGENERATE;
        if (res[k] != RT_ERROR_DEGENERATE) { strcat(fig, names[k]); strcat(fig, " accepted; "); }
    }
    row("G1", "bad primitives rejected with RT_ERROR_DEGENERATE and counted", NULL,
        warned == 11 && ia_info.rejected == (size_t)(11 + !far_ok) ? V_PASS : V_FAIL, "11 of 11", NULL, "%d of 11, %lu counted %s(a unit sphere at 1e300: %s)",
        warned, (unsigned long)ia_info.rejected, fig, far_ok ? "kept" : "rejected");
    ia = render(a, &s, W, W, NULL);
    ib = render(b, &s, W, W, NULL);
    row("G1", "image with them (BVH in use) against the image without: identical; NaN pixels", NULL,
        !memcmp(ia, ib, sizeof(float) * W * W * 3) && count_nonfinite(ia, W, W) == 0 && (ia_info.features & RT_FEATURE_BVH) ? V_PASS : V_FAIL,
        "bit-identical; 0", NULL, "%s; %ld (BVH %s)", memcmp(ia, ib, sizeof(float) * W * W * 3) ? "differ" : "identical",
        count_nonfinite(ia, W, W), (ia_info.features & RT_FEATURE_BVH) ? "in use" : "not used");
    if (g_pov) {
        static const char *bad =
            "#declare Big = 1e300;\n#declare Inf = Big*Big;\n#declare NaN = Inf-Inf;\n"
            "triangle { <NaN,0,0>, <1,0,0>, <0,1,0> pigment { color rgb 1 } }\n"
            "triangle { <Inf,0,0>, <1,0,0>, <0,1,0> pigment { color rgb 1 } }\n"
            "sphere { <0,0,-2>, NaN pigment { color rgb 1 } }\n"
            "sphere { <NaN,0,0>, 1 pigment { color rgb 1 } }\n";
        int jb = pov_add("g1bad", &s, W, W, bad), jg = pov_add("g1good", &s, W, W, NULL);
        pov_run();
        if (pov_img(jb) && pov_img(jg)) {
            long d = count_diff(ia, pov_img(jb), W, W, 0.01f);
            row("G1", "POV-Ray: its image with NaN/Inf objects against without; against rt (> 0.01)", "povray",
                !memcmp(pov_img(jb), pov_img(jg), sizeof(float) * W * W * 3) && d <= W * W / 1000 ? V_PASS : V_FAIL,
                "identical; <= 0.1 %", NULL, "%s; %ld px",
                memcmp(pov_img(jb), pov_img(jg), sizeof(float) * W * W * 3) ? "differ" : "identical", d);
        } else
            row("G1", "POV-Ray render", "povray", V_FAIL, "an image", NULL, "%s", pov_error(jb));
    }
    free(ia); free(ib);
    rt_scene_destroy(a); rt_scene_destroy(b);
    sd_free(&s);
}

/* ---- G2: fuzzed rays ---- */
static rt_real fuzz_val(rng *r)
{
    volatile double zero = 0;
    switch (rng_next(r) % 12) {
    case 0: return 0;
    case 1: return -(rt_real)0;
    case 2: return (rt_real)(zero / zero);
    case 3: return (rt_real)(1 / zero);
    case 4: return (rt_real)(-1 / zero);
    case 5: return (rt_real)1e-310;
    case 6: return (rt_real)-1e-310;
    case 7: return (rt_real)1e308;
    case 8: return (rt_real)-1e308;
    default: return (rt_real)rng_range(r, -3, 3);
    }
}
static int ray_invalid(const rt_ray *ray)
{
    return !vfinite(ray->org) || !vfinite(ray->dir) || (ray->dir.x == 0 && ray->dir.y == 0 && ray->dir.z == 0) ||
           ray->tmax != ray->tmax || ray->tmin != ray->tmin;
}
static void fuzz_ray(rng *r, rt_ray *ray)
{
    int k = (int)(rng_next(r) % 4);
    ray->org = rt_vec((rt_real)rng_range(r, -3, 3), (rt_real)rng_range(r, -3, 3), (rt_real)rng_range(r, -6, -4));
    ray->dir = rng_unit(r);
    ray->tmin = 0; ray->tmax = R_HUGE;
    /* one to three fuzzed fields */
    while (k-- >= 0) {
        switch (rng_next(r) % 8) {
        case 0: ray->dir.x = fuzz_val(r); break;
        case 1: ray->dir.y = fuzz_val(r); break;
        case 2: ray->dir.z = fuzz_val(r); break;
        case 3: ray->dir = rt_vec(fuzz_val(r), fuzz_val(r), fuzz_val(r)); break;
        case 4: ray->org.x = fuzz_val(r); break;
        case 5: ray->org = rt_vec(fuzz_val(r), fuzz_val(r), fuzz_val(r)); break;
        case 6: { volatile double z = 0; ray->tmax = rng_u(r) < 0.5 ? (rt_real)(z / z) : (rt_real)(1 / z); } break;
        default: ray->org.y = fuzz_val(r); break;
        }
    }
}
typedef struct g2_state { rng r; } g2_state;
static rt_color g2_raygen(rt_context *ctx, double x, double y, void *user)
{
    g2_state *g = (g2_state *)user;
    rt_ray ray;
    rt_path path = ctx->primary;
    (void)x; (void)y;
    fuzz_ray(&g->r, &ray);
    return rt_trace(ctx, &ray, &path);
}
static void case_g2(void)
{
    sd s;
    rt_scene *sc;
    rt_context ctx;
    rng r;
    long n = sz(1000000, 100), i, inv = 0, inv_hit = 0, bad_hit = 0, hits = 0;
    int k;
    sd_init(&s);
    {
        rt_material mir = m_mirror(0.5f), gl = m_glass(1.5f), df = m_diffuse(0.7f, 0.7f, 0.7f);
        int a = sd_mat(&s, df), b = sd_mat(&s, mir), c = sd_mat(&s, gl);
        df.finish.ambient = rt_rgb(0.1f, 0.1f, 0.1f);
        for (k = 0; k < 12; k++) sd_sphere(&s, rt_vec((rt_real)(k % 4 - 1.5), (rt_real)(k / 4 - 1), 0), (rt_real)0.4, k % 3 == 0 ? a : k % 3 == 1 ? b : c);
        for (k = 0; k < 12; k++) sd_tri(&s, rt_vec((rt_real)(k - 6), -2, -1), rt_vec((rt_real)(k - 5), -2, 1), rt_vec((rt_real)(k - 5.5), 2, 2), k % 2 ? a : b);
        sd_plane(&s, rt_vec(0, 1, 0), -2.5, b);
        sd_light(&s, rt_vec(3, 5, -4), 1);
        sd_cam(&s, rt_vec(0, 0, -6), rt_vec(0, 0, 0), 60);
    }
    sc = sd_build(&s, NULL);
    ctx_of(&ctx, sc);
    rng_seed(&r, 0x62);
    for (i = 0; i < n; i++) {
        rt_ray ray;
        rt_hit h;
        int got, occ;
        fuzz_ray(&r, &ray);
        if (i < 8) {
            /* finite but beyond float range: the origin alone at 1e308 and 1e300 */
            ray.org = rt_vec((rt_real)(i & 1 ? -1e308 : 1e300), (rt_real)(i & 2 ? 1e308 : -1e300), (rt_real)(i & 4 ? -1e308 : 1));
            ray.dir = rv(dv_norm(dv3(0.486, -2.574, 0.700)));
            ray.tmin = 0; ray.tmax = R_HUGE;
        }
        got = rt_intersect(&ctx, &ray, &h);
        occ = rt_occluded(&ctx, &ray);
        if (ray_invalid(&ray)) { inv++; if (got || occ) inv_hit++; }
        if (got) {
            hits++;
            if (!isfinite((double)h.t) || !vfinite(h.p) || !vfinite(h.ng) || !vfinite(h.n)) {
                bad_hit++;
                if (getenv("STAB_DEBUG") && bad_hit < 6)
                    fprintf(stderr, "G2 o %g %g %g d %g %g %g tmax %g: t %g p %g %g %g ng %g %g %g obj %d\n",
                            (double)ray.org.x, (double)ray.org.y, (double)ray.org.z, (double)ray.dir.x, (double)ray.dir.y,
                            (double)ray.dir.z, (double)ray.tmax, (double)h.t, (double)h.p.x, (double)h.p.y, (double)h.p.z,
                            (double)h.ng.x, (double)h.ng.y, (double)h.ng.z, h.object);
            }
        }
    }
    row("G2", "fuzzed rays (d = 0, NaN, Inf, 1e-310, o = NaN or 1e308, tmax NaN): invalid rays hitting", NULL,
        inv_hit == 0 ? V_PASS : V_FAIL, "0", NULL, "%ld of %ld invalid (of %ld rays)", inv_hit, inv, n);
    row("G2", "fuzzed rays: hits with a non-finite t, point or normal", NULL, bad_hit == 0 ? V_PASS : V_FAIL, "0", NULL,
        "%ld of %ld hits", bad_hit, hits);
    {
        /* and through rt_render: every pixel a fuzzed ray, shaded with reflection and refraction */
        enum { W = 256 };
        rt_programs p;
        g2_state g;
        float *img;
        long nf;
        memset(&p, 0, sizeof p);
        rng_seed(&g.r, 0x6202);
        p.raygen = g2_raygen;
        p.user = &g;
        img = render(sc, &s, W, (int)sz(256, 8), &p);
        nf = count_nonfinite(img, W, (int)sz(256, 8));
        row("G2", "render of fuzzed rays: non-finite pixels", NULL, nf == 0 ? V_PASS : V_FAIL, "0", NULL, "%ld of %ld", nf,
            (long)W * sz(256, 8));
        free(img);
    }
    rt_scene_destroy(sc);
    sd_free(&s);
}

/* ---- G3: denormals ---- */
static void g3_hall(sd *s, float refl, float bailout)
{
    rt_material m = m_mirror(refl);
    int mm;
    sd_init(s);
    m.pigment.color[0] = rt_rgbft_rgb(1, 1, 1);
    m.finish.emission = rt_rgb(0.1f, 0.1f, 0.1f);
    s->set.max_trace_level = 200;
    s->set.adc_bailout = bailout;
    mm = sd_mat(s, m);
    sd_plane(s, rt_vec(1, 0, 0), -1, mm); sd_plane(s, rt_vec(1, 0, 0), 1, mm);
    sd_plane(s, rt_vec(0, 1, 0), -1, mm); sd_plane(s, rt_vec(0, 1, 0), 1, mm);
    sd_plane(s, rt_vec(0, 0, 1), -1, mm); sd_plane(s, rt_vec(0, 0, 1), 1, mm);
    sd_cam(s, rt_vec((rt_real)0.1, (rt_real)0.2, (rt_real)-0.3), rt_vec(1, (rt_real)0.7, (rt_real)0.4), 60);
}
/* processor time, so that other work on the machine counts less */
static double cpu_now(void)
{
    struct timespec ts;
    clock_gettime(CLOCK_PROCESS_CPUTIME_ID, &ts);
    return (double)ts.tv_sec + 1e-9 * (double)ts.tv_nsec;
}
/* the best of 5 renders of each, taken in turns */
static void g3_time(const sd *a, const sd *b, float **ia, float **ib, int W, double *ta, double *tb)
{
    rt_scene *sa = sd_build(a, NULL), *sb = sd_build(b, NULL);
    int k;
    *ta = *tb = 1e30;
    for (k = 0; k < 5; k++) {
        double t0 = cpu_now(), t1;
        free(*ia);
        *ia = render(sa, a, W, W, NULL);
        t1 = cpu_now();
        if (t1 - t0 < *ta) *ta = t1 - t0;
        free(*ib);
        *ib = render(sb, b, W, W, NULL);
        if (cpu_now() - t1 < *tb) *tb = cpu_now() - t1;
    }
    rt_scene_destroy(sa);
    rt_scene_destroy(sb);
}
static void case_g3(void)
{
    int W = 64;
    sd a, b, c;
    float *ia = NULL, *ib = NULL, *ic = NULL;
    double ta, tb;
    long nf;
    rt_scene *scc;
    g3_hall(&a, 0.01f, 0);
    g3_hall(&b, 0.5f, 0);
    g3_hall(&c, 0.01f, 1e-12f);
    g3_time(&a, &b, &ia, &ib, W, &ta, &tb);
    scc = sd_build(&c, NULL);
    ic = render(scc, &c, W, W, NULL);
    rt_scene_destroy(scc);
    nf = count_nonfinite(ia, W, W) + count_nonfinite(ib, W, W);
    row("G3", "(a) hall of mirrors, 200 bounces, reflectance 0.01 (weights underflow): time against 0.5; NaN", NULL,
        ta <= 2 * tb && nf == 0 ? V_PASS : V_FAIL, "<= 2x; 0", NULL, "%.2fx (%.3f s, %.3f s of processor time); %ld", ta / tb, ta, tb, nf);
    row("G3", "(a) ... against the same with the weight cut at 1e-12 (adc_bailout)", NULL,
        !memcmp(ia, ic, sizeof(float) * (size_t)W * W * 3) ? V_PASS : V_FAIL, "identical", NULL, "%s",
        memcmp(ia, ic, sizeof(float) * (size_t)W * W * 3) ? "differ" : "identical");
    if (g_pov) {
        int j = pov_add("g3", &a, W, W, NULL);
        pov_run();
        if (pov_img(j)) {
            long d = count_diff(ia, pov_img(j), W, W, 0.01f);
            row("G3", "POV-Ray, (a) at the same settings: pixels differing by > 0.01", "povray", d <= W * W / 1000 ? V_PASS : V_FAIL,
                "<= 0.1 %", NULL, "%ld of %d", d, W * W);
        } else
            row("G3", "POV-Ray render", "povray", V_FAIL, "an image", NULL, "%s", pov_error(j));
    }
    free(ia); free(ib); free(ic);
    sd_free(&a); sd_free(&b); sd_free(&c);
    /* (b) a scene at 1e-310 */
    {
        rt_scene *s;
        rt_material m = rt_material_default();
        rt_camera cam;
        rt_camera_desc cd;
        rt_result rs, rtri, rc;
        int mat;
        long nf2;
        sd d;
        float *img;
        rt_scene_create(&s, NULL);
        rt_scene_add_material(s, &m, &mat);
        rs = rt_scene_add_sphere(s, rt_vec((rt_real)1e-310, 0, 0), (rt_real)1e-310, mat, 0, NULL);
        rtri = rt_scene_add_triangle(s, rt_vec(0, 0, 0), rt_vec((rt_real)1e-310, 0, 0), rt_vec(0, (rt_real)1e-310, 0), mat, 0, NULL);
        rt_scene_commit(s);
        memset(&cd, 0, sizeof cd);
        cd.location = rt_vec(0, 0, (rt_real)-1e-308); cd.look_at = rt_vec(0, 0, 0); cd.has_look_at = 1;
        rc = rt_camera_init(&cam, &cd);
        sd_init(&d);
        sd_cam(&d, rt_vec(0, 0, -1), rt_vec(0, 0, 0), 1e-3);
        img = render(s, &d, 32, 32, NULL);
        nf2 = count_nonfinite(img, 32, 32);
        row("G3", "(b) scene at 1e-310: rejected (sphere, triangle, camera at 1e-308) or rendered without NaN", NULL,
            nf2 == 0 ? V_PASS : V_FAIL, "rejected or 0 NaN", NULL, "sphere %s, triangle %s, camera %s; %ld NaN px",
            rs == RT_OK ? "kept" : "rejected", rtri == RT_OK ? "kept" : "rejected", rc == RT_OK ? "kept" : "rejected", nf2);
        free(img);
        sd_free(&d);
        rt_scene_destroy(s);
    }
    /* (c) offsets of hit points near 0 on a plane and a triangle through the origin */
    {
        rt_scene *s[2];
        rt_material m = rt_material_default();
        rt_context ctx;
        int mat, k;
        long n = sz(100000, 100), i, sub = 0, rehit = 0, tot = 0;
        rng r;
        rt_real tiny = (rt_real)(R_EPS == DBL_EPSILON ? DBL_MIN : FLT_MIN);
        for (k = 0; k < 2; k++) {
            rt_scene_create(&s[k], NULL);
            rt_scene_add_material(s[k], &m, &mat);
            if (k == 0) rt_scene_add_plane(s[k], rv(dv_norm(dv3(0.1, 1, 0.2))), 0, mat, 0, NULL);
            else rt_scene_add_triangle(s[k], rt_vec(-1, 0, -1), rt_vec(1, 0, -1), rt_vec(0, 0, 1), mat, 0, NULL);
            rt_scene_commit(s[k]);
        }
        rng_seed(&r, 0x63);
        for (k = 0; k < 2; k++) {
            ctx_of(&ctx, s[k]);
            for (i = 0; i < n; i++) {
                /* |p| log-uniform in [1e-300, 1e-1] (float: [1e-36, 1e-1]), and p = 0 */
                double lo = R_EPS == DBL_EPSILON ? -300 : -36, e = rng_range(&r, lo, -1), mag = i == 0 ? 0 : pow(10, e);
                double u[3];
                rt_ray ray;
                rt_hit h, h2;
                rt_vec3 o, d;
                int c;
                rng_unit_d(&r, u);
                ray = mkray(rt_vec((rt_real)(mag * u[0]), 1, (rt_real)(mag * u[2])), rt_vec(0, -1, 0), 0, R_HUGE);
                if (!rt_intersect(&ctx, &ray, &h)) continue;
                /* a point with a subnormal coordinate has subnormal neighbours only */
                if ((h.p.x != 0 && fabs((double)h.p.x) < tiny) || (h.p.y != 0 && fabs((double)h.p.y) < tiny) ||
                    (h.p.z != 0 && fabs((double)h.p.z) < tiny))
                    continue;
                for (c = 0; c < 2; c++) {
                    rng_unit_d(&r, u);
                    d = rt_vec((rt_real)u[0], (rt_real)fabs(u[1]) * (c ? 1 : -1), (rt_real)u[2]);
                    if ((double)d.x * h.ng.x + (double)d.y * h.ng.y + (double)d.z * h.ng.z == 0) continue;
                    o = rt_offset_origin(&h, d);
                    tot++;
                    if ((o.x != 0 && fabs((double)o.x) < tiny) || (o.y != 0 && fabs((double)o.y) < tiny) ||
                        (o.z != 0 && fabs((double)o.z) < tiny))
                        sub++;
                    ray = mkray(o, d, 0, R_HUGE);
                    if (rt_intersect(&ctx, &ray, &h2)) rehit++;
                }
            }
        }
        row("G3", "(c) hits near 0 (|p| 1e-300 ... 0.1, and 0): offset origins with a subnormal coordinate; re-hits", NULL,
            sub == 0 && rehit == 0 ? V_PASS : V_FAIL, "0; 0", NULL, "%ld; %ld of %ld", sub, rehit, tot);
        rt_scene_destroy(s[0]); rt_scene_destroy(s[1]);
    }
}

/* ---- H1: coincident surfaces ---- */
typedef struct h1_job { const rt_scene *s; const sd *d; float *fb; int w, h, y0, y1; } h1_job;
static void *h1_thread(void *p)
{
    h1_job *j = (h1_job *)p;
    rt_render_desc rd;
    memset(&rd, 0, sizeof rd);
    rd.width = j->w; rd.height = j->h; rd.row_begin = j->y0; rd.row_end = j->y1;
    rd.camera = &j->d->cam; rd.framebuffer = j->fb;
    rt_render(j->s, &rd);
    return NULL;
}
/* renders with nt threads on row bands; 0 on failure */
static float *render_threads(const rt_scene *s, const sd *d, int w, int h, int nt)
{
    float *fb = (float *)calloc((size_t)w * h * 3, sizeof(float));
    pthread_t th[8];
    h1_job jobs[8];
    int i;
    for (i = 0; i < nt; i++) {
        jobs[i].s = s; jobs[i].d = d; jobs[i].fb = fb; jobs[i].w = w; jobs[i].h = h;
        jobs[i].y0 = h * i / nt; jobs[i].y1 = h * (i + 1) / nt;
        pthread_create(&th[i], NULL, h1_thread, &jobs[i]);
    }
    for (i = 0; i < nt; i++) pthread_join(th[i], NULL);
    g_px_total += (long)w * h;
    g_px_nonfinite += count_nonfinite(fb, w, h);
    return fb;
}

static void case_h1(void)
{
    enum { W = 128 };
    static const float pal[2][3] = {{1, 0, 0}, {0, 1, 0}};
    int v;
    /* (a) the same triangle twice, vertices permuted (cyclically, and by a swap), red first;
       without and with a BVH */
    for (v = 0; v < 4; v++) {
        sd s;
        rt_scene *sc;
        float *i1, *i2, *i4;
        int mr, mg, k, job = -1;
        long red, green, same;
        rt_vec3 a = rt_vec((rt_real)-1.3, (rt_real)-0.9, (rt_real)0.2), b = rt_vec((rt_real)1.1, (rt_real)-1.2, (rt_real)0.7),
                c = rt_vec((rt_real)0.2, (rt_real)1.4, (rt_real)-0.4);
        char crit[160];
        sd_init(&s);
        s.set.background = rt_rgb(0, 0, 1);
        mr = sd_mat(&s, m_flat(1, 0, 0)); mg = sd_mat(&s, m_flat(0, 1, 0));
        sd_tri(&s, a, b, c, mr);
        if (v % 2 == 0) sd_tri(&s, b, c, a, mg);
        else sd_tri(&s, a, c, b, mg);
        if (v >= 2)
            for (k = 0; k < 20; k++) sd_sphere(&s, rt_vec((rt_real)(k - 10), 5, 3), (rt_real)0.3, mr);
        sd_cam(&s, rt_vec((rt_real)0.3, (rt_real)0.2, -4), rt_vec(0, 0, 0), 50);
        sc = sd_build(&s, NULL);
        i1 = render(sc, &s, W, W, NULL);
        i2 = render(sc, &s, W, W, NULL);
        i4 = render_threads(sc, &s, W, W, 4);
        red = count_class(i1, W, W, pal, 2, 0.05f, 0);
        green = count_class(i1, W, W, pal, 2, 0.05f, 1);
        same = !memcmp(i1, i2, sizeof(float) * W * W * 3) && !memcmp(i1, i4, sizeof(float) * W * W * 3);
        snprintf(crit, sizeof crit, "(a) one triangle twice, vertices %s, %s: pixels of the first; 2 runs and 1 vs 4 threads",
                 v % 2 ? "swapped" : "rotated", v >= 2 ? "BVH" : "no BVH");
        row("H1", crit, NULL, green == 0 && red > 0 && same ? V_PASS : V_FAIL, "100 %; identical", NULL,
            "%.2f %% (%ld of %ld); %s", 100.0 * (double)red / (double)(red + green), red, red + green, same ? "identical" : "differ");
        if (g_pov && v == 0) {
            job = pov_add("h1a", &s, W, W, NULL);
            pov_run();
            if (pov_img(job)) {
                long pr = count_class(pov_img(job), W, W, pal, 2, 0.05f, 0), pg = count_class(pov_img(job), W, W, pal, 2, 0.05f, 1);
                long dd = count_diff_class(i1, pov_img(job), W, W, pal, 2, 0.05f);
                /* compared where POV-Ray meets the bar itself; elsewhere how far it is off */
                if (pg == 0)
                    row("H1", "POV-Ray, (a) rotated: pixels of the first; pixels differing from rt", "povray",
                        dd == 0 ? V_PASS : V_FAIL, "100 %; 0", NULL, "%.2f %%; %ld", 100.0 * (double)pr / (double)(pr + pg), dd);
                else
                    row("H1", "POV-Ray, (a) rotated: pixels of the first", "povray", V_INFO, "100 %",
                        "POV-Ray: a permuted triangle's plane rounds differently", "%.2f %% (%ld of %ld)",
                        100.0 * (double)pr / (double)(pr + pg), pr, pr + pg);
            } else
                row("H1", "POV-Ray render", "povray", V_FAIL, "an image", NULL, "%s", pov_error(job));
            pov_reset();
        }
        free(i1); free(i2); free(i4);
        rt_scene_destroy(sc);
        sd_free(&s);
    }
    /* (b) a tilted plane and a triangle on it; (c) a box face flush with a plane */
    for (v = 0; v < 2; v++) {
        sd s;
        rt_scene *sc;
        float *i1, *i2, *i4;
        int mr, mg, job;
        long green, same, foot;
        char crit[160];
        sd_init(&s);
        s.set.background = rt_rgb(0, 0, 1);
        mr = sd_mat(&s, m_flat(1, 0, 0)); mg = sd_mat(&s, m_flat(0, 1, 0));
        if (v == 0) {
            dv n = dv_norm(dv3(0.2, 1, 0.3)), q[3] = {{-1.5, 0, -1}, {1.4, 0.3, -0.8}, {0.1, -0.2, 1.6}};
            rt_vec3 p[3];
            int k;
            for (k = 0; k < 3; k++) p[k] = rv(dv_sub(q[k], dv_mul(n, dv_dot(n, q[k]) - 0.5)));
            sd_plane(&s, rv(n), (rt_real)0.5, mr);
            sd_tri(&s, p[0], p[1], p[2], mg);
        } else {
            sd_plane(&s, rt_vec(0, 1, 0), 0, mr);
            sd_box(&s, rt_vec(-1, -1, -1), rt_vec(1, 0, 1), mg);
        }
        sd_cam(&s, rt_vec((rt_real)0.4, 3, -3), rt_vec(0, 0, 0), 60);
        sc = sd_build(&s, NULL);
        i1 = render(sc, &s, W, W, NULL);
        i2 = render(sc, &s, W, W, NULL);
        i4 = render_threads(sc, &s, W, W, 4);
        green = count_class(i1, W, W, pal, 2, 0.05f, 1);
        same = !memcmp(i1, i2, sizeof(float) * W * W * 3) && !memcmp(i1, i4, sizeof(float) * W * W * 3);
        {
            /* the later object's footprint: it alone */
            sd s2 = s;
            rt_scene *sc2;
            float *i0;
            s2.obj = s.obj + 1; s2.nobj = 1;
            sc2 = sd_build(&s2, NULL);
            i0 = render(sc2, &s2, W, W, NULL);
            foot = count_class(i0, W, W, pal, 2, 0.05f, 1);
            free(i0);
            rt_scene_destroy(sc2);
        }
        snprintf(crit, sizeof crit, "%s: 2 runs and 1 vs 4 threads; share of the overlap the later object wins",
                 v == 0 ? "(b) tilted plane, triangle on it" : "(c) box face flush with a plane");
        row("H1", crit, NULL, same ? V_PASS : V_FAIL, "identical; (recorded)", NULL, "%s; %.1f %% (%ld of %ld px)",
            same ? "identical" : "differ", 100.0 * (double)green / (double)foot, green, foot);
        if (g_pov) {
            job = pov_add(v ? "h1c" : "h1b", &s, W, W, NULL);
            pov_run();
            if (pov_img(job))
                row("H1", v ? "POV-Ray, (c): share the later object wins" : "POV-Ray, (b): share the later object wins", "povray",
                    V_INFO, "(recorded)", "POV-Ray: coplanar surfaces", "%.1f %% (%ld of %ld px)",
                    100.0 * (double)count_class(pov_img(job), W, W, pal, 2, 0.05f, 1) / (double)foot,
                    count_class(pov_img(job), W, W, pal, 2, 0.05f, 1), foot);
            else
                row("H1", "POV-Ray render", "povray", V_FAIL, "an image", NULL, "%s", pov_error(job));
            pov_reset();
        }
        free(i1); free(i2); free(i4);
        rt_scene_destroy(sc);
        sd_free(&s);
    }
}
