/* case_bc.c - B. Spheres (B1-B4) and C. Planes (C1-C2). Included by stab.c. */

static rt_scene *sphere_scene(rt_vec3 c, rt_real r)
{
    rt_scene *s;
    rt_material m = rt_material_default();
    int mat;
    rt_scene_create(&s, NULL);
    rt_scene_add_material(s, &m, &mat);
    rt_scene_add_sphere(s, c, r, mat, 0, NULL);
    rt_scene_commit(s);
    return s;
}

static const float g_pal_rgbw[4][3] = {{1, 0, 0}, {0, 0, 1}, {1, 1, 1}, {0, 0, 0}};

/* a POV-Ray comparison of class maps: a row, pass if at most `maxd` pixels differ */
static void pov_compare_classes(const char *id, const char *crit, int job, const float *img, int w, int h,
                                const float (*pal)[3], int npal, long maxd, const char *bar)
{
    const float *p = pov_img(job);
    if (!p) { row(id, crit, "povray", V_FAIL, bar, NULL, "%s", pov_error(job)); return; }
    {
        long d = count_diff_class(img, p, w, h, pal, npal, 0.05f);
        row(id, crit, "povray", d <= maxd ? V_PASS : V_FAIL, bar, NULL, "%ld of %ld px differ", d, (long)w * h);
    }
}

/* ---- B1: a unit sphere far away ---- */
static void case_b1(void)
{
    static const double Ds[4] = {1e3, 1e6, 1e7, 1e8};
    static const char *dn[4] = {"1e3", "1e6", "1e7", "1e8"};
    long nray = sz(200000, 100);
    dv u = dv_norm(dv3(1, 0.37, -0.21)), e1, e2;
    int k;
    dv_basis(u, &e1, &e2);
    for (k = 0; k < 4; k++) {
        rt_vec3 c = rv(dv_mul(u, Ds[k]));
        rt_scene *s = sphere_scene(c, 1);
        rt_context ctx;
        rng r;
        long i, wrong = 0, excl = 0, hits = 0;
        double terr = 0;
        char crit[128];
        int tpass, fl_relaxed;
        ctx_of(&ctx, s);
        rng_seed(&r, 0xB1 + (uint64_t)k);
        for (i = 0; i < nray; i++) {
            double rho = 1.05 * sqrt(rng_u(&r)), ph = rng_range(&r, 0, 6.283185307179586);
            dv P = dv_add(dv_of(c), dv_add(dv_mul(e1, rho * cos(ph)), dv_mul(e2, rho * sin(ph))));
            rt_vec3 d = rv(dv_norm(P));
            rt_ray ray = mkray(rt_vec(0, 0, 0), d, 0, R_HUGE);
            rt_hit h;
            qf t0, t1, rel;
            int ref = q_ray_sphere(qv_of(ray.org), qv_of(d), qv_of(c), 1, &t0, &t1, &rel);
            int got = rt_intersect(&ctx, &ray, &h);
            if (q_abs(rel) <= (qf)1e-12) { excl++; continue; }
            if (got != ref) wrong++;
            if (got && ref) { hits++; terr = max_d(terr, fabs((double)(((qf)h.t - t0) / t0))); }
        }
#ifdef RT_FLOAT
        /* float has 24 bits: B1 asks t within 1e-5 there, and at D <= 1e3 only */
        fl_relaxed = 1;
        tpass = k == 0 ? terr < 1e-5 : 0;
#else
        fl_relaxed = 0;
        tpass = terr < 1e-12;
#endif
        snprintf(crit, sizeof crit, "D = %s: max relative t error", dn[k]);
        if (fl_relaxed && k > 0)
            row("B1", crit, NULL, V_INFO, "none in float beyond 1e3", "float: ulp(D) is 6e-8 D", "%.2g (%ld hits)", terr, hits);
        else
            row("B1", crit, NULL, tpass ? V_PASS : V_FAIL, fl_relaxed ? "< 1e-5" : "< 1e-12", NULL, "%.2g (%ld hits)", terr, hits);
        snprintf(crit, sizeof crit, "D = %s: wrong hit/miss decisions", dn[k]);
        if (fl_relaxed)
            row("B1", crit, NULL, V_INFO, "none in float", "float: the line's distance is known to ulp(D)", "%ld of %ld", wrong, nray - excl);
        else
            row("B1", crit, NULL, wrong == 0 ? V_PASS : V_FAIL, "0", NULL, "%ld of %ld (%ld within 1e-12 r of tangent)",
                wrong, nray - excl, excl);
        rt_scene_destroy(s);
    }
    /* the image: framing held, FOV = 2 atan(2/D), 401 x 401 */
    {
        static const double Di[5] = {1e3, 1e6, 6e6, 1e7, 1e8};
        static const char *din[5] = {"1e3", "1e6", "6e6", "1e7", "1e8"};
        sd s[5];
        float *img[5];
        rt_scene *sc[5];
        int job[5], j;
        long cnt[5], pcnt[5];
        double area = 0;
        for (j = 0; j < 5; j++) {
            rt_vec3 c = rv(dv_mul(u, Di[j]));
            sd_init(&s[j]);
            s[j].set.background = rt_rgb(0, 0, 1);
            sd_sphere(&s[j], c, 1, sd_mat(&s[j], m_flat(1, 0, 0)));
            sd_cam(&s[j], rt_vec(0, 0, 0), c, 2 * atan(2 / Di[j]) * 180 / 3.141592653589793);
            sc[j] = sd_build(&s[j], NULL);
            img[j] = render(sc[j], &s[j], 401, 401, NULL);
            cnt[j] = count_class(img[j], 401, 401, g_pal_rgbw, 2, 0.05f, 0);
            if (g_pov) {
                char nm[16];
                snprintf(nm, sizeof nm, "b1_%d", j);
                job[j] = pov_add(nm, &s[j], 401, 401, NULL);
            }
        }
        {
            double rp = tan(asin(1 / Di[0])) * Di[0] / 2 * 200.5;
            area = 3.141592653589793 * rp * rp;
        }
        for (j = 0; j < 5; j++) {
            char crit[128];
            double rel = (double)(cnt[j] - cnt[0]) / (double)cnt[0];
            int pass = fabs(rel) <= 0.002;
            snprintf(crit, sizeof crit, "image, D = %s: silhouette area against D = 1e3", din[j]);
            row("B1", crit, NULL, pass ? V_PASS : V_FAIL, "+-0.2 %",
                pass ? NULL : FLOAT_WHY("ray directions carry 6e-8 relative error, 6e-8 D across the sphere"),
                "%+.3f %% (%ld px; analytic %.0f)", 100 * rel, cnt[j], area);
        }
        if (g_pov) {
            pov_run();
            for (j = 0; j < 5; j++) {
                char crit[128];
                const float *p = pov_img(job[j]);
                if (!p) { row("B1", "POV-Ray render", "povray", V_FAIL, "an image", NULL, "%s", pov_error(job[j])); continue; }
                pcnt[j] = count_class(p, 401, 401, g_pal_rgbw, 2, 0.05f, 0);
                if (j < 2) {
                    /* the case's own bar: the area within 0.2 % */
                    double rel = (double)(pcnt[j] - cnt[0]) / (double)cnt[0];
                    snprintf(crit, sizeof crit, "POV-Ray, D = %s: silhouette area against rt's D = 1e3; pixels differing from rt", din[j]);
                    row("B1", crit, "povray", fabs(rel) <= 0.002 ? V_PASS : V_FAIL, "+-0.2 %", NULL, "%+.3f %%; %ld px", 100 * rel,
                        count_diff_class(img[j], p, 401, 401, g_pal_rgbw, 2, 0.05f));
                } else {
                    snprintf(crit, sizeof crit, "POV-Ray, D = %s: silhouette area against rt's D = 1e3", din[j]);
                    row("B1", crit, "povray", V_INFO, "+-0.2 %", "POV-Ray: no cancellation-free sphere test; MAX_DISTANCE 1e7",
                        "%+.3f %% (%ld px)", 100.0 * (double)(pcnt[j] - cnt[0]) / (double)cnt[0], pcnt[j]);
                }
            }
        }
        for (j = 0; j < 5; j++) { free(img[j]); rt_scene_destroy(sc[j]); sd_free(&s[j]); }
    }
}

/* ---- B2: a sphere of radius 1e5, ray origins h above its surface ---- */
static void case_b2(void)
{
    static const double hs[3] = {1e-3, 1, 100};
    static const char *hn[3] = {"1e-3", "1", "100"};
#ifndef RT_FLOAT
    static const double bar[3] = {1e-9, 2e-11, 2e-11};
    static const char *barn[3] = {"<= 1e-9", "<= 2e-11", "<= 2e-11"};
#endif
    double R = 1e5;
    rt_vec3 c = rt_vec((rt_real)(1e5 + 1), (rt_real)40.8, (rt_real)81.6);
    rt_scene *s = sphere_scene(c, (rt_real)R);
    rt_context ctx;
    long nray = sz(200000, 100);
    int k;
    ctx_of(&ctx, s);
    for (k = 0; k < 3; k++) {
        rng r;
        long i, hits = 0, miss = 0, off = 0, ntot = 0;
        double terr = 0, perr = 0, ulp = (double)R_EPS / 2 * 131072.0; /* ulp(1e5) */
        char crit[128];
        rng_seed(&r, 0xB2 + (uint64_t)k);
        for (i = 0; i < nray; i++) {
            /* origin at height h above the surface around -x; target on the visible cap */
            dv n, e1, e2, o, tgt, tn;
            double al = acos(R / (R + hs[k])), a, ph, u3[3];
            rt_vec3 ro, rd;
            rt_ray ray;
            rt_hit h;
            qf t0, t1, rel;
            rng_unit_d(&r, u3);
            n = dv_norm(dv_add(dv3(-1, 0, 0), dv_mul(dv3(u3[0], u3[1], u3[2]), 0.3)));
            dv_basis(n, &e1, &e2);
            o = dv_add(dv_of(c), dv_mul(n, R + hs[k]));
            a = 0.99 * al * sqrt(rng_u(&r));
            ph = rng_range(&r, 0, 6.283185307179586);
            tn = dv_add(dv_mul(n, cos(a)), dv_mul(dv_add(dv_mul(e1, cos(ph)), dv_mul(e2, sin(ph))), sin(a)));
            tgt = dv_add(dv_of(c), dv_mul(tn, R));
            ro = rv(o);
            rd = rv(dv_norm(dv_sub(tgt, dv_of(ro))));
            ray = mkray(ro, rd, 0, R_HUGE);
            if (!q_ray_sphere(qv_of(ro), qv_of(rd), qv_of(c), (qf)R, &t0, &t1, &rel) || !(t0 > 0)) continue;
            ntot++;
            if (!rt_intersect(&ctx, &ray, &h)) { miss++; continue; }
            hits++;
            terr = max_d(terr, fabs((double)(((qf)h.t - t0) / t0)));
            {
                double e = fabs((double)(qv_len(qv_sub(qv_of(h.p), qv_of(c))) - (qf)R));
                perr = max_d(perr, e);
                if (e > 4 * ulp) off++;
            }
        }
        snprintf(crit, sizeof crit, "h = %s: max relative t error", hn[k]);
#ifdef RT_FLOAT
        row("B2", crit, NULL, V_INFO, "none in float (it is asked only to be free of acne)", "float: ulp(1e5) = 0.0078", "%.2g (%ld hits, %ld missed)", terr, hits, miss);
#else
        row("B2", crit, NULL, terr <= bar[k] && miss == 0 ? V_PASS : V_FAIL, barn[k], NULL, "%.2g (%ld hits, %ld missed)", terr, hits, miss);
#endif
        snprintf(crit, sizeof crit, "h = %s: hit point off the surface, | |p-c| - r |", hn[k]);
        row("B2", crit, NULL, off == 0 ? V_PASS : V_FAIL, "<= 4 ulp(r)", NULL, "max %.2g = %.2f ulp (%ld beyond)", perr, perr / ulp, off);
    }
    rt_scene_destroy(s);
    /* the image: a room of six 1e5 spheres, camera and light inside: no acne */
    {
        sd d;
        rt_scene *sc;
        float *img;
        long acne = 0, i;
        int m, job = -1;
        enum { W = 256 };
        sd_init(&d);
        m = sd_mat(&d, m_diffuse(0.75f, 0.75f, 0.75f));
        sd_sphere(&d, rt_vec((rt_real)(1e5 + 1), (rt_real)40.8, (rt_real)81.6), (rt_real)1e5, m);
        sd_sphere(&d, rt_vec((rt_real)(-1e5 + 99), (rt_real)40.8, (rt_real)81.6), (rt_real)1e5, m);
        sd_sphere(&d, rt_vec(50, (rt_real)40.8, (rt_real)-1e5), (rt_real)1e5, m);
        sd_sphere(&d, rt_vec(50, (rt_real)40.8, (rt_real)(1e5 + 170)), (rt_real)1e5, m);
        sd_sphere(&d, rt_vec(50, (rt_real)-1e5, (rt_real)81.6), (rt_real)1e5, m);
        sd_sphere(&d, rt_vec(50, (rt_real)(1e5 + 81.6), (rt_real)81.6), (rt_real)1e5, m);
        sd_light(&d, rt_vec(50, 60, 85), 1);
        sd_cam(&d, rt_vec(50, 45, 165), rt_vec(50, 38, 0), 100);
        sc = sd_build(&d, NULL);
        img = render(sc, &d, W, W, NULL);
        for (i = 0; i < W * W; i++) acne += img[3 * i] < 1e-4f;
        row("B2", "image: smallpt-like room of 1e5 spheres, shadowed (acne) pixels", NULL, acne == 0 ? V_PASS : V_FAIL,
            "0", acne == 0 ? NULL : FLOAT_WHY("ulp(1e5) = 0.0078"), "%ld of %d", acne, W * W);
        if (g_pov) {
            job = pov_add("b2", &d, W, W, NULL);
            pov_run();
            if (pov_img(job)) {
                long diff = count_diff(img, pov_img(job), W, W, 0.01f), pacne = 0;
                for (i = 0; i < W * W; i++) pacne += pov_img(job)[3 * i] < 1e-4f;
                row("B2", "POV-Ray: pixels differing from rt by > 0.01; POV-Ray's acne", "povray",
                    diff <= W * W / 1000 && pacne == 0 ? V_PASS : V_FAIL, "<= 0.1 %; 0", NULL, "%ld px; %ld", diff, pacne);
            } else
                row("B2", "POV-Ray render", "povray", V_FAIL, "an image", NULL, "%s", pov_error(job));
        }
        free(img);
        rt_scene_destroy(sc);
        sd_free(&d);
    }
}

/* ---- B3: tiny spheres, camera at 100 r ---- */
static void case_b3(void)
{
    static const double rs[7] = {1, 1e-3, 1e-4, 3e-5, 1e-5, 1e-6, 1e-9};
    static const char *rn[7] = {"1", "1e-3", "1e-4", "3e-5", "1e-5", "1e-6", "1e-9"};
    enum { W = 256 };
    sd s[7];
    rt_scene *sc[7];
    float *img[7];
    long cnt[7];
    int j, job[7];
    for (j = 0; j < 7; j++) {
        double r = rs[j];
        sd_init(&s[j]);
        s[j].set.background = rt_rgb(0, 0, 1);
        sd_sphere(&s[j], rt_vec(0, 0, 0), (rt_real)r, sd_mat(&s[j], m_flat(1, 0, 0)));
        sd_cam(&s[j], rv(dv_mul(dv_norm(dv3(0.3, 0.4, -1)), 100 * r)), rt_vec(0, 0, 0), 2.3);
        sc[j] = sd_build(&s[j], NULL);
        img[j] = render(sc[j], &s[j], W, W, NULL);
        cnt[j] = count_class(img[j], W, W, g_pal_rgbw, 2, 0.05f, 0);
        if (g_pov) { char nm[16]; snprintf(nm, sizeof nm, "b3_%d", j); job[j] = pov_add(nm, &s[j], W, W, NULL); }
    }
    for (j = 1; j < 7; j++) {
        char crit[128];
        double rel = (double)(cnt[j] - cnt[0]) / (double)cnt[0];
        snprintf(crit, sizeof crit, "r = %s: silhouette pixels against r = 1", rn[j]);
        row("B3", crit, NULL, fabs(rel) <= 0.005 ? V_PASS : V_FAIL, "+-0.5 %", NULL, "%+.3f %% (%ld px, r = 1: %ld)", 100 * rel, cnt[j], cnt[0]);
    }
    if (g_pov) {
        pov_run();
        for (j = 0; j < 7; j++) {
            char crit[128];
            if (j <= 1) {
                snprintf(crit, sizeof crit, "POV-Ray, r = %s: pixels differing from rt", rn[j]);
                pov_compare_classes("B3", crit, job[j], img[j], W, W, g_pal_rgbw, 2, 0, "0");
            } else if (pov_img(job[j])) {
                long pc = count_class(pov_img(job[j]), W, W, g_pal_rgbw, 2, 0.05f, 0);
                snprintf(crit, sizeof crit, "POV-Ray, r = %s: silhouette pixels against rt's r = 1", rn[j]);
                row("B3", crit, "povray", V_INFO, "+-0.5 %", "POV-Ray: half-chord^2 > 1e-10, depth > 1e-4",
                    "%+.1f %% (%ld px)", 100.0 * (double)(pc - cnt[0]) / (double)cnt[0], pc);
            }
        }
    }
    for (j = 0; j < 7; j++) { free(img[j]); rt_scene_destroy(sc[j]); sd_free(&s[j]); }
}

/* ---- B4: tangent rays, rays from the centre and from the surface ---- */
static void case_b4(void)
{
    static const double ds[4] = {1e-4, 1e-8, 1e-12, 1e-15};
    rt_vec3 c = rt_vec((rt_real)0.3, (rt_real)-0.7, (rt_real)0.2);
    rt_scene *s = sphere_scene(c, 1);
    rt_context ctx;
    rng r;
    long n = sz(20000, 20), i, nan = 0, wrong[4] = {0, 0, 0, 0}, ntan[4] = {0, 0, 0, 0};
    long in_miss = 0, in_near = 0, out_hit = 0, nin = 0;
    double cerr = 0, inerr = 0;
    int k, sgn;
    char fig[256];
    ctx_of(&ctx, s);
    rng_seed(&r, 0xB4);
    for (k = 0; k < 4; k++)
        for (sgn = -1; sgn <= 1; sgn += 2)
            for (i = 0; i < n; i++) {
                double u3[3];
                dv d, e1, e2, e, o;
                rt_vec3 rd, ro;
                rt_ray ray;
                rt_hit h;
                qf t0, t1, rel;
                int ref, got;
                rng_unit_d(&r, u3);
                d = dv3(u3[0], u3[1], u3[2]);
                dv_basis(d, &e1, &e2);
                e = dv_add(dv_mul(e1, cos(i * 0.1)), dv_mul(e2, sin(i * 0.1)));
                o = dv_sub(dv_add(dv_of(c), dv_mul(e, 1 + sgn * ds[k])), dv_mul(d, 10));
                rd = rv(d); ro = rv(o);
                ray = mkray(ro, rd, 0, R_HUGE);
                ref = q_ray_sphere(qv_of(ro), qv_of(rd), qv_of(c), 1, &t0, &t1, &rel);
                got = rt_intersect(&ctx, &ray, &h);
                if (got && (!isfinite((double)h.t) || !vfinite(h.p) || !vfinite(h.n))) nan++;
                if (k < 3) { ntan[k]++; if (got != ref) wrong[k]++; }
            }
    snprintf(fig, sizeof fig, "%ld, %ld, %ld of %ld each (delta 1e-4, 1e-8, 1e-12)", wrong[0], wrong[1], wrong[2], ntan[0]);
    row("B4", "tangent rays r(1 -+ delta), delta >= 1e-12: classification differing from Ref", NULL,
        wrong[0] + wrong[1] + wrong[2] == 0 ? V_PASS : V_FAIL, "0",
        wrong[0] + wrong[1] + wrong[2] == 0 ? NULL : FLOAT_WHY("the line's distance carries ~1e-6 absolute error in float"),
        "%s", fig);
    for (i = 0; i < n; i++) {
        /* from the centre */
        rt_ray ray = mkray(c, rng_unit(&r), 0, R_HUGE);
        rt_hit h;
        qf t0, t1, rel;
        q_ray_sphere(qv_of(ray.org), qv_of(ray.dir), qv_of(c), 1, &t0, &t1, &rel);
        if (!rt_intersect(&ctx, &ray, &h)) { cerr = 1; continue; }
        if (!isfinite((double)h.t)) nan++;
        cerr = max_d(cerr, fabs((double)(((qf)h.t - t1) / t1)));
    }
    for (i = 0; i < n; i++) {
        /* from the surface: hit from outside, then inward (as a refracted ray) and outward */
        double u3[3];
        dv o, aim;
        rt_ray ray;
        rt_hit h, h2;
        rt_vec3 din, dout;
        qf t0, t1, rel;
        rng_unit_d(&r, u3);
        o = dv_add(dv_of(c), dv3(5 * u3[0], 5 * u3[1], 5 * u3[2]));
        rng_unit_d(&r, u3);
        aim = dv_add(dv_of(c), dv3(0.9 * u3[0], 0.9 * u3[1], 0.9 * u3[2]));
        ray = mkray(rv(o), rv(dv_sub(aim, o)), 0, R_HUGE);
        if (!rt_intersect(&ctx, &ray, &h)) continue;
        rng_unit_d(&r, u3);
        din = rt_vec((rt_real)u3[0], (rt_real)u3[1], (rt_real)u3[2]);
        if ((double)din.x * h.ng.x + (double)din.y * h.ng.y + (double)din.z * h.ng.z > 0) din = rt_vec(-din.x, -din.y, -din.z);
        dout = rt_vec(-din.x, -din.y, -din.z);
        nin++;
        ray = mkray(rt_offset_origin(&h, din), din, 0, R_HUGE);
        q_ray_sphere(qv_of(ray.org), qv_of(din), qv_of(c), 1, &t0, &t1, &rel);
        if (!rt_intersect(&ctx, &ray, &h2)) in_miss++;
        else {
            if (!isfinite((double)h2.t)) nan++;
            if ((double)h2.t < 0.5 * (double)t1) in_near++;
            else inerr = max_d(inerr, fabs((double)(((qf)h2.t - t1) / t1)));
        }
        ray = mkray(rt_offset_origin(&h, dout), dout, 0, R_HUGE);
        if (rt_intersect(&ctx, &ray, &h2)) out_hit++;
    }
    row("B4", "NaN or infinite t, p, n in any hit (all delta, incl. 1e-15)", NULL, nan == 0 ? V_PASS : V_FAIL, "0", NULL, "%ld", nan);
    row("B4", "rays from the centre: relative t error", NULL, cerr < 1e-12 ? V_PASS : V_FAIL, "< 1e-12",
        cerr < 1e-12 ? NULL : FLOAT_WHY("t is float, ~1e-7 relative"), "max %.2g", cerr);
    row("B4", "inward rays from the surface: missing, or re-hitting the near root", NULL,
        in_miss + in_near == 0 ? V_PASS : V_FAIL, "0", NULL, "%ld missed, %ld near root, of %ld", in_miss, in_near, nin);
    row("B4", "inward rays from the surface: far-root relative t error", NULL, inerr < 1e-12 ? V_PASS : V_FAIL, "< 1e-12",
        inerr < 1e-12 ? NULL : FLOAT_WHY("t is float, ~1e-7 relative"), "max %.2g", inerr);
    row("B4", "outward rays from the surface hitting", NULL, out_hit == 0 ? V_PASS : V_FAIL, "0", NULL, "%ld of %ld", out_hit, nin);
    rt_scene_destroy(s);
    /* image: a glass sphere before a checker wall (inward rays from the surface), rt and POV-Ray */
    if (g_pov) {
        sd d;
        rt_scene *sc;
        float *img;
        int job;
        enum { W = 256 };
        sd_init(&d);
        d.set.background = rt_rgb(0, 0, 1);
        sd_sphere(&d, rt_vec(0, 0, 0), 1, sd_mat(&d, m_glass(1.5f)));
        sd_plane(&d, rt_vec(0, 0, -1), -3, sd_mat(&d, m_checker(1, 0, 0, 1, 1, 1, 0.5, 1)));
        sd_cam(&d, rt_vec(0.3, 0.2, -4), rt_vec(0, 0, 0), 40);
        sc = sd_build(&d, NULL);
        img = render(sc, &d, W, W, NULL);
        job = pov_add("b4", &d, W, W, NULL);
        pov_run();
        if (pov_img(job)) {
            long diff = count_diff(img, pov_img(job), W, W, 0.01f);
            row("B4", "POV-Ray: glass sphere image, pixels differing by > 0.01", "povray", diff <= W * W / 1000 ? V_PASS : V_FAIL,
                "<= 0.1 %", NULL, "%ld of %d", diff, W * W);
        } else
            row("B4", "POV-Ray render", "povray", V_FAIL, "an image", NULL, "%s", pov_error(job));
        free(img);
        rt_scene_destroy(sc);
        sd_free(&d);
    }
}

/* ---- C1: rays parallel to a plane, and hits at 1e9 and beyond ---- */
static void case_c1(void)
{
    rt_scene *s;
    rt_material m = rt_material_default();
    rt_context ctx;
    rng r;
    long n = sz(100000, 100), i, par_hits = 0, nan = 0, far_miss = 0;
    double terr = 0;
    int mat;
    rt_scene_create(&s, NULL);
    rt_scene_add_material(s, &m, &mat);
    rt_scene_add_plane(s, rt_vec(0, 1, 0), 0, mat, 0, NULL);
    rt_scene_commit(s);
    ctx_of(&ctx, s);
    rng_seed(&r, 0xC1);
    for (i = 0; i < n; i++) {
        double ph = rng_range(&r, 0, 6.283185307179586);
        rt_vec3 d = rt_vec((rt_real)cos(ph), 0, (rt_real)sin(ph));
        rt_ray ray = mkray(rt_vec((rt_real)rng_range(&r, -5, 5), (i & 1) ? 1 : 0, (rt_real)rng_range(&r, -5, 5)), d, 0, R_HUGE);
        rt_hit h;
        par_hits += rt_intersect(&ctx, &ray, &h);
    }
    for (i = 0; i < n; i++) {
        double ph = rng_range(&r, 0, 6.283185307179586);
        rt_vec3 d = rt_vec((rt_real)cos(ph), (rt_real)-1e-12, (rt_real)sin(ph));
        rt_ray ray = mkray(rt_vec((rt_real)rng_range(&r, -5, 5), (rt_real)1e-3, (rt_real)rng_range(&r, -5, 5)), d, 0, R_HUGE);
        rt_hit h;
        qf t = -(qf)ray.org.y / (qf)d.y;
        if (!rt_intersect(&ctx, &ray, &h)) { far_miss++; continue; }
        if (!isfinite((double)h.t) || !vfinite(h.p)) nan++;
        terr = max_d(terr, fabs((double)(((qf)h.t - t) / t)));
    }
    row("C1", "rays with d.y = 0 exactly (o.y = 0 and o.y = 1) hitting", NULL, par_hits == 0 ? V_PASS : V_FAIL, "0", NULL,
        "%ld of %ld", par_hits, n);
    row("C1", "d.y = -1e-12 from o.y = 1e-3 (t = 1e9): misses; NaN", NULL, far_miss + nan == 0 ? V_PASS : V_FAIL, "0; 0", NULL,
        "%ld; %ld of %ld", far_miss, nan, n);
    row("C1", "d.y = -1e-12 from o.y = 1e-3: relative t error", NULL, terr < 1e-12 ? V_PASS : V_FAIL, "< 1e-12",
        terr < 1e-12 ? NULL : FLOAT_WHY("t is float, ~1e-7 relative"), "max %.2g", terr);
    rt_scene_destroy(s);
    /* the image: a checker plane seen from h = 1 with a vertical field of +-1e-11 rad around
       the horizon, so that the hits below it reach t = 1e11 ... 3e13 */
    {
        enum { W = 256 };
        sd d[2];
        rt_scene *sc[2];
        float *img[2];
        static const float pal[3][3] = {{1, 0, 0}, {1, 1, 1}, {0, 0, 1}};
        long bad = 0, nbelow = 0;
        int x, y, j, job[2];
        for (j = 0; j < 2; j++) {
            sd_init(&d[j]);
            d[j].set.background = rt_rgb(0, 0, 1);
            sd_plane(&d[j], rt_vec(0, 1, 0), 0, sd_mat(&d[j], m_checker(1, 0, 0, 1, 1, 1, 1, 1)));
            if (j == 0) sd_cam_vec(&d[j], 0, rt_vec(0, 1, 0), rt_vec(0, 0, 1), rt_vec(2, 0, 0), rt_vec(0, (rt_real)2e-11, 0));
            else sd_cam_vec(&d[j], 0, rt_vec(0, 1, 0), rt_vec(0, 0, 1), rt_vec(2, 0, 0), rt_vec(0, 2, 0));
            sc[j] = sd_build(&d[j], NULL);
            img[j] = render(sc[j], &d[j], W, W, NULL);
            if (g_pov) job[j] = pov_add(j ? "c1b" : "c1a", &d[j], W, W, NULL);
        }
        for (y = 0; y < W; y++)
            for (x = 0; x < W; x++) {
                rt_ray ray;
                int cl = px_class(img[0] + 3 * ((long)y * W + x), pal, 3, 0.05f);
                rt_camera_ray(&d[0].cam, x + 0.5, y + 0.5, W, W, &ray);
                if (ray.dir.y < 0) {
                    qf t = -(qf)1 / (qf)ray.dir.y;
                    nbelow++;
                    if (t < (qf)1e15 && cl != 0 && cl != 1) bad++;
                } else if (cl != 2) bad++;
            }
        row("C1", "image, hits up to t = 3e13: pixels below the horizon not showing the plane (or above it not sky)",
            NULL, bad == 0 ? V_PASS : V_FAIL, "0", NULL, "%ld of %d (%ld below)", bad, W * W, nbelow);
        if (g_pov) {
            pov_run();
            if (pov_img(job[0]))
                row("C1", "POV-Ray, hits at t > 1e7 (masked in comparisons): plane pixels shown", "povray", V_INFO,
                    "rt shows all", "POV-Ray: MAX_DISTANCE 1e7", "%ld of %ld",
                    count_class(pov_img(job[0]), W, W, pal, 3, 0.05f, 0) + count_class(pov_img(job[0]), W, W, pal, 3, 0.05f, 1), nbelow);
            pov_compare_classes("C1", "POV-Ray, h = 1, 90 deg field (t < 1e7): pixels differing from rt", job[1], img[1], W, W, pal,
                                3, W * W / 1000, "<= 0.1 %");
        }
        for (j = 0; j < 2; j++) { free(img[j]); rt_scene_destroy(sc[j]); sd_free(&d[j]); }
    }
}

/* ---- C2: a camera grazing the ground ---- */
static void case_c2(void)
{
    static const double hs[5] = {1, 1e-3, 1e-5, 1e-7, 1e-9};
    static const char *hn[5] = {"1", "1e-3", "1e-5", "1e-7", "1e-9"};
    enum { W = 101 };
    sd s[5];
    rt_scene *sc[5];
    float *img[5];
    long cnt[5];
    int j, job[5];
    for (j = 0; j < 5; j++) {
        sd_init(&s[j]);
        s[j].set.background = rt_rgb(0, 0, 1);
        sd_plane(&s[j], rt_vec(0, 1, 0), 0, sd_mat(&s[j], m_flat(1, 1, 1)));
        sd_cam_r(&s[j], rt_vec(0, (rt_real)hs[j], 0), rt_vec(0, (rt_real)(hs[j] - 1), 2), 90, 1.33);
        sc[j] = sd_build(&s[j], NULL);
        img[j] = render(sc[j], &s[j], W, W, NULL);
        cnt[j] = count_class(img[j], W, W, g_pal_rgbw, 4, 0.05f, 2);
        if (g_pov) { char nm[16]; snprintf(nm, sizeof nm, "c2_%d", j); job[j] = pov_add(nm, &s[j], W, W, NULL); }
    }
    for (j = 0; j < 5; j++) {
        char crit[128];
        snprintf(crit, sizeof crit, "h = %s: ground pixels", hn[j]);
        row("C2", crit, NULL, cnt[j] == cnt[0] && cnt[0] == 8484 ? V_PASS : V_FAIL, "8484 (= h 1, = POV-Ray at h 1)", NULL,
            "%ld of %d", cnt[j], W * W);
    }
    if (g_pov) {
        pov_run();
        for (j = 0; j < 5; j++) {
            char crit[128];
            if (j <= 1) {
                snprintf(crit, sizeof crit, "POV-Ray, h = %s: pixels differing from rt", hn[j]);
                pov_compare_classes("C2", crit, job[j], img[j], W, W, g_pal_rgbw, 4, 0, "0");
            } else if (pov_img(job[j])) {
                snprintf(crit, sizeof crit, "POV-Ray, h = %s: ground pixels", hn[j]);
                row("C2", crit, "povray", V_INFO, "8484", "POV-Ray: depth > 1e-4 for camera rays",
                    "%ld of %d", count_class(pov_img(job[j]), W, W, g_pal_rgbw, 4, 0.05f, 2), W * W);
            }
        }
    }
    for (j = 0; j < 5; j++) { free(img[j]); rt_scene_destroy(sc[j]); sd_free(&s[j]); }
}
