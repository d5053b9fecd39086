/* case_e.c - E. Extreme ranges and the camera (E1-E4). Included by stab.c. */

/* The standard scene of E1 and E2: three spheres (diffuse with phong, mirror, glass), a
   two-triangle quad, a checker plane and one light, translated by t and scaled by k. */
static void std_scene(sd *s, dv t, double k)
{
    rt_material red = m_diffuse(0.9f, 0.2f, 0.15f), quad = m_diffuse(0.2f, 0.3f, 0.9f);
    rt_material floor_ = m_checker(0.9f, 0.9f, 0.9f, 0.3f, 0.3f, 0.3f, k, 0), mirror = m_mirror(0.8f);
    int mr, mq, mf, mm, mg;
#define P(x, y, z) rv(dv_add(t, dv_mul(dv3(x, y, z), k)))
    red.finish.phong = 0.5f;
    red.finish.ambient = rt_rgb(0.1f, 0.1f, 0.1f);
    quad.finish.ambient = rt_rgb(0.1f, 0.1f, 0.1f);
    floor_.finish.ambient = rt_rgb(0.1f, 0.1f, 0.1f);
    floor_.pigment.translate = rv(t);
    sd_init(s);
    s->set.background = rt_rgb(0.4f, 0.6f, 0.9f);
    mr = sd_mat(s, red); mq = sd_mat(s, quad); mf = sd_mat(s, floor_); mm = sd_mat(s, mirror);
    mg = sd_mat(s, m_glass(1.5f));
    sd_plane(s, rt_vec(0, 1, 0), (rt_real)t.y, mf);
    sd_sphere(s, P(-1.2, 1, 0), (rt_real)(1 * k), mr);
    sd_sphere(s, P(1.3, 0.8, 0.5), (rt_real)(0.8 * k), mm);
    sd_sphere(s, P(0.1, 0.6, -1.6), (rt_real)(0.6 * k), mg);
    sd_tri(s, P(-3, 0, 2.5), P(3, 0, 2.5), P(3, 3, 2.5), mq);
    sd_tri(s, P(-3, 0, 2.5), P(3, 3, 2.5), P(-3, 3, 2.5), mq);
    sd_light(s, P(5, 8, -6), 1);
    sd_cam(s, P(0, 2.5, -7), P(0, 0.8, 0), 50);
#undef P
}

/* ---- E1: translation invariance ---- */
static void case_e1(void)
{
    static const double Ts[6] = {0, 1e3, 1e4, 1e5, 1e6, 1e7};
    static const char *tn[6] = {"0", "1e3", "1e4", "1e5", "1e6", "1e7"};
    enum { W = 256 };
    dv u = dv_norm(dv3(0.6, 0.3, -0.74));
    sd s[6];
    rt_scene *sc[6];
    float *img[6];
    int j, job[6];
    for (j = 0; j < 6; j++) {
        std_scene(&s[j], dv_mul(u, Ts[j]), 1);
        sc[j] = sd_build(&s[j], NULL);
        img[j] = render(sc[j], &s[j], W, W, NULL);
        if (g_pov && (Ts[j] <= 1e6 || j == 5)) { char nm[16]; snprintf(nm, sizeof nm, "e1_%d", j); job[j] = pov_add(nm, &s[j], W, W, NULL); }
        else job[j] = -1;
    }
    for (j = 1; j < 6; j++) {
        char crit[128];
        long d = count_diff(img[j], img[0], W, W, 1e-3f), nf = count_nonfinite(img[j], W, W);
        double frac = (double)d / (W * W), bar = Ts[j] <= 1e6 ? 0.001 : 0.01;
        snprintf(crit, sizeof crit, "T = %s: pixels differing from T = 0 by > 1e-3; NaN", tn[j]);
#ifdef RT_FLOAT
        if (Ts[j] > 1e4) {
            row("E1", crit, NULL, V_INFO, "none in float beyond 1e4", "float: ulp(T) is 6e-8 T",
                "%.3f %% (%ld px); %ld", 100 * frac, d, nf);
            continue;
        }
#endif
        row("E1", crit, NULL, frac <= bar && nf == 0 ? V_PASS : V_FAIL, Ts[j] <= 1e6 ? "<= 0.1 %; 0" : "<= 1 %; 0",
            frac <= bar && nf == 0 ? NULL : FLOAT_WHY("ulp(T) moves every input; the mirror and glass spheres magnify it"),
            "%.3f %% (%ld px); %ld", 100 * frac, d, nf);
    }
    if (g_pov) {
        pov_run();
        for (j = 0; j < 6; j++) {
            char crit[128];
            const float *p = pov_img(job[j]);
            if (job[j] < 0) continue;
            if (!p) { row("E1", "POV-Ray render", "povray", V_FAIL, "an image", NULL, "%s", pov_error(job[j])); continue; }
            if (Ts[j] <= 1e6) {
                long d = count_diff(img[j], p, W, W, 0.02f);
                snprintf(crit, sizeof crit, "POV-Ray, T = %s: pixels differing from rt by > 0.02", tn[j]);
                row("E1", crit, "povray", d <= W * W / 1000 ? V_PASS : V_FAIL, "<= 0.1 %", NULL, "%.3f %% (%ld px)",
                    100.0 * (double)d / (W * W), d);
            } else if (pov_img(job[0])) {
                long d = count_diff(p, pov_img(job[0]), W, W, 1e-3f);
                snprintf(crit, sizeof crit, "POV-Ray, T = %s: pixels differing from its own T = 0", tn[j]);
                row("E1", crit, "povray", V_INFO, "<= 1 %", "POV-Ray: float bounding boxes", "%.3f %% (%ld px)",
                    100.0 * (double)d / (W * W), d);
            }
        }
    }
    for (j = 0; j < 6; j++) { free(img[j]); rt_scene_destroy(sc[j]); sd_free(&s[j]); }
}

/* ---- E2: scale invariance ---- */
static void case_e2(void)
{
    static const double Ss[6] = {1, 1e-6, 1e-3, 1e-2, 1e3, 1e6};
    static const char *sn[6] = {"1", "1e-6", "1e-3", "1e-2", "1e3", "1e6"};
    enum { W = 256 };
    sd s[6];
    rt_scene *sc[6];
    float *img[6];
    int j, job[6];
    for (j = 0; j < 6; j++) {
        std_scene(&s[j], dv3(0, 0, 0), Ss[j]);
        sc[j] = sd_build(&s[j], NULL);
        img[j] = render(sc[j], &s[j], W, W, NULL);
        if (g_pov) { char nm[16]; snprintf(nm, sizeof nm, "e2_%d", j); job[j] = pov_add(nm, &s[j], W, W, NULL); }
    }
    for (j = 1; j < 6; j++) {
        char crit[128];
        long d = count_diff(img[j], img[0], W, W, 1e-3f);
        double frac = (double)d / (W * W);
        snprintf(crit, sizeof crit, "S = %s: pixels differing from S = 1 by > 1e-3", sn[j]);
        row("E2", crit, NULL, frac <= 0.001 ? V_PASS : V_FAIL, "<= 0.1 %", NULL, "%.3f %% (%ld px)", 100 * frac, d);
    }
    if (g_pov) {
        pov_run();
        for (j = 0; j < 6; j++) {
            char crit[128];
            const float *p = pov_img(job[j]);
            if (!p) { row("E2", "POV-Ray render", "povray", V_FAIL, "an image", NULL, "%s", pov_error(job[j])); continue; }
            if (Ss[j] >= 1e-2 && Ss[j] <= 1e3) {
                long d = count_diff(img[j], p, W, W, 0.02f);
                snprintf(crit, sizeof crit, "POV-Ray, S = %s: pixels differing from rt by > 0.02", sn[j]);
                row("E2", crit, "povray", d <= W * W / 1000 ? V_PASS : V_FAIL, "<= 0.1 %", NULL, "%.3f %% (%ld px)",
                    100.0 * (double)d / (W * W), d);
            } else if (pov_img(job[0])) {
                long d = count_diff(p, pov_img(job[0]), W, W, 1e-3f);
                snprintf(crit, sizeof crit, "POV-Ray, S = %s: pixels differing from its own S = 1", sn[j]);
                row("E2", crit, "povray", V_INFO, "<= 0.1 %", "POV-Ray: tolerances 1e-10 ... 1e-3, MAX_DISTANCE 1e7",
                    "%.3f %% (%ld px)", 100.0 * (double)d / (W * W), d);
            }
        }
    }
    for (j = 0; j < 6; j++) { free(img[j]); rt_scene_destroy(sc[j]); sd_free(&s[j]); }
}

/* ---- E3: a far camera, framing held ---- */
static void case_e3(void)
{
    static const double Ds[5] = {1e3, 1e6, 1e7, 1e8, 1e10};
    static const char *dn[5] = {"1e3", "1e6", "1e7", "1e8", "1e10"};
    enum { W = 256 };
    dv u = dv_norm(dv3(0.5, 0.3, -0.8));
    sd s[5];
    rt_scene *sc[5];
    float *img[5];
    long cnt[5];
    int j, job[5];
    static const float pal[3][3] = {{1, 0, 0}, {1, 1, 1}, {0, 0, 1}};
    for (j = 0; j < 5; j++) {
        sd_init(&s[j]);
        s[j].set.background = rt_rgb(0, 0, 1);
        sd_sphere(&s[j], rt_vec(0, 0, 0), 1, sd_mat(&s[j], m_flat(1, 0, 0)));
        sd_plane(&s[j], rt_vec(0, 1, 0), -1, sd_mat(&s[j], m_flat(1, 1, 1)));
        sd_cam(&s[j], rv(dv_mul(u, Ds[j])), rt_vec(0, 0, 0), 2 * atan(2 / Ds[j]) * 180 / 3.141592653589793);
        sc[j] = sd_build(&s[j], NULL);
        img[j] = render(sc[j], &s[j], W, W, NULL);
        cnt[j] = count_class(img[j], W, W, pal, 3, 0.05f, 0);
        if (g_pov) { char nm[16]; snprintf(nm, sizeof nm, "e3_%d", j); job[j] = pov_add(nm, &s[j], W, W, NULL); }
    }
    for (j = 1; j < 5; j++) {
        char crit[128];
        double rel = (double)(cnt[j] - cnt[0]) / (double)cnt[0];
        long nf = count_nonfinite(img[j], W, W);
        int pass = j < 4 ? fabs(rel) <= 0.005 && nf == 0 : nf == 0;
        snprintf(crit, sizeof crit, "D = %s: silhouette area against D = 1e3; NaN pixels", dn[j]);
        /* in float the silhouette is lost in rounding from about 1e5 on: its area there is
           noise around the bar, pass or fail by chance (and by the compiler's contraction) */
        row("E3", crit, NULL, pass ? V_PASS : V_FAIL, j < 4 ? "+-0.5 %; 0" : "finite (area not required)",
            pass && j < 4 && R_EPS == DBL_EPSILON ? NULL : FLOAT_WHY("ulp(D) is 6e-8 D: the unit sphere is lost in rounding beyond ~1e5"),
            "%+.3f %% (%ld px; D = 1e3: %ld); %ld", 100 * rel, cnt[j], cnt[0], nf);
    }
    if (g_pov) {
        pov_run();
        for (j = 0; j < 5; j++) {
            char crit[128];
            const float *p = pov_img(job[j]);
            long pc;
            if (!p) { row("E3", "POV-Ray render", "povray", V_FAIL, "an image", NULL, "%s", pov_error(job[j])); continue; }
            pc = count_class(p, W, W, pal, 3, 0.05f, 0);
            snprintf(crit, sizeof crit, "POV-Ray, D = %s: silhouette area against rt's D = 1e3", dn[j]);
            if (Ds[j] <= 1e6)
                row("E3", crit, "povray", fabs((double)(pc - cnt[0])) <= 0.005 * (double)cnt[0] ? V_PASS : V_FAIL, "+-0.5 %",
                    NULL, "%+.3f %% (%ld px; %ld px differ from rt)", 100.0 * (double)(pc - cnt[0]) / (double)cnt[0], pc,
                    count_diff_class(img[j], p, W, W, pal, 3, 0.05f));
            else
                row("E3", crit, "povray", V_INFO, "+-0.5 %", "POV-Ray: MAX_DISTANCE 1e7",
                    "%+.1f %% (%ld px)", 100.0 * (double)(pc - cnt[0]) / (double)cnt[0], pc);
        }
    }
    for (j = 0; j < 5; j++) { free(img[j]); rt_scene_destroy(sc[j]); sd_free(&s[j]); }
}

/* ---- E4: a 1e-6 sphere on a triangle 1e7 wide inside a sky sphere of radius 1e5 ---- */
static void case_e4(void)
{
    enum { W = 201 };
    dv P0 = dv3(0.3, 0, -0.2);
    sd s[2];
    rt_scene *sc[2];
    float *img[2];
    long sph[2], shd[2];
    int j, job = -1;
    for (j = 0; j < 2; j++) {
        int mg = 0, k;
        sd_init(&s[j]);
        s[j].set.background = rt_rgb(0, 0, 1);
        mg = sd_mat(&s[j], m_diffuse(1, 1, 1));
        if (j == 0) {
            /* the micro scene alone: a ground triangle 1e-4 wide */
            sd_tri(&s[j], rv(dv_add(P0, dv3(-1e-4, 0, -1e-4))), rv(dv_add(P0, dv3(1e-4, 0, -1e-4))),
                   rv(dv_add(P0, dv3(0, 0, 1e-4))), mg);
        } else {
            int sky = sd_mat(&s[j], m_flat(0, 0, 1));
            sd_tri(&s[j], rt_vec(-5e6, 0, -5e6), rt_vec(5e6, 0, -5e6), rt_vec(0, 0, 5e6), mg);
            sd_sphere(&s[j], rt_vec(0, 0, 0), (rt_real)1e5, sky);
            s[j].obj[s[j].nobj - 1].flags = RT_OBJECT_NO_SHADOW;
            /* out of view, so that a BVH is built over boxes from 1e-6 to 1e7 */
            for (k = 0; k < 10; k++) sd_sphere(&s[j], rt_vec((rt_real)(100 + 10 * k), 5, (rt_real)(50 * k)), 1, sky);
        }
        sd_sphere(&s[j], rv(dv_add(P0, dv3(0, 1e-6, 0))), (rt_real)1e-6, sd_mat(&s[j], m_flat(1, 0, 0)));
        sd_light(&s[j], rv(dv_add(P0, dv3(3e-6, 2e-5, -2e-6))), 1);
        sd_cam(&s[j], rv(dv_add(P0, dv_mul(dv_norm(dv3(0.3, 0.6, -0.74)), 1e-5))), rv(dv_add(P0, dv3(0, 0.5e-6, 0))), 45);
        sc[j] = sd_build(&s[j], NULL);
        img[j] = render(sc[j], &s[j], W, W, NULL);
        sph[j] = count_class(img[j], W, W, g_pal_rgbw, 4, 0.05f, 0);
        shd[j] = count_class(img[j], W, W, g_pal_rgbw, 4, 0.001f, 3);
    }
    {
        rt_scene_info info;
        double a = (double)(sph[1] - sph[0]) / (double)sph[0], b = (double)(shd[1] - shd[0]) / (double)shd[0];
        int pass = fabs(a) <= 0.01 && fabs(b) <= 0.01;
        memset(&info, 0, sizeof info);
        rt_scene_get_info(sc[1], &info);
        row("E4", "sphere and shadow pixels with the 1e7 triangle and the 1e5 sky, against the micro scene alone", NULL,
            pass ? V_PASS : V_FAIL, "+-1 %", pass ? NULL : FLOAT_WHY("ulp(5e6) = 0.5: the ground's hit points carry ~1"),
            "%+.2f %%, %+.2f %% (%ld, %ld px; alone %ld, %ld; BVH %s)", 100 * a, 100 * b, sph[1], shd[1], sph[0], shd[0],
            (info.features & RT_FEATURE_BVH) ? "in use" : "not used");
    }
    if (g_pov) {
        job = pov_add("e4", &s[1], W, W, NULL);
        pov_run();
        if (pov_img(job))
            row("E4", "POV-Ray: sphere and shadow pixels (do not compare)", "povray", V_INFO, "rt's micro scene",
                "POV-Ray: EPSILON 1e-10, MIN_ISECT_DEPTH 1e-4", "%ld, %ld px (rt alone: %ld, %ld)",
                count_class(pov_img(job), W, W, g_pal_rgbw, 4, 0.05f, 0), count_class(pov_img(job), W, W, g_pal_rgbw, 4, 0.001f, 3),
                sph[0], shd[0]);
        else
            row("E4", "POV-Ray render", "povray", V_FAIL, "an image", NULL, "%s", pov_error(job));
    }
    for (j = 0; j < 2; j++) { free(img[j]); rt_scene_destroy(sc[j]); sd_free(&s[j]); }
}
