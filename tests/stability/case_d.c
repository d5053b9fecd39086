/* case_d.c - D. Secondary rays and self-intersection (D1-D5). Included by stab.c. */

/* ---- D1: shadow, mirror and refraction rays from a sphere, a triangle and a plane,
   translated by T and scaled by S: none may meet its own surface again ---- */
static void case_d1(void)
{
    static const double Ts[4] = {0, 1e3, 1e6, 1e9}, Ss[4] = {1e-6, 1e-3, 1, 1e3};
    static const char *kn[3] = {"sphere", "triangle", "plane"};
    long n = sz(1000000 / 16, 100);
    long shadow[3] = {0, 0, 0}, mirror[3] = {0, 0, 0}, refr[3] = {0, 0, 0}, refr_miss = 0, pts[3] = {0, 0, 0};
    long nlit[3] = {0, 0, 0};
    char worst[3][160] = {"", "", ""}, fmiss[160] = "";
    int it, is, k;
    for (it = 0; it < 4; it++)
        for (is = 0; is < 4; is++)
            for (k = 0; k < 3; k++) {
                double T = Ts[it], S = Ss[is];
                dv tv = dv3(T, 0.6 * T, -0.8 * T), pn = dv_norm(dv3(0.1, 1, 0.05));
                rt_vec3 c = rv(dv_add(tv, dv3(0, S, 0))), v[3], L, E;
                rt_scene *s;
                rt_material m = rt_material_default();
                rt_context ctx;
                rng r;
                int mat;
                long i, bad_s = 0, bad_m = 0, bad_r = 0, bad_f = 0;
                v[0] = rv(dv_add(tv, dv_mul(dv3(-2, 0.5, -1), S)));
                v[1] = rv(dv_add(tv, dv_mul(dv3(2, 0.3, -1.5), S)));
                v[2] = rv(dv_add(tv, dv_mul(dv3(0.2, 0.4, 2), S)));
                L = rv(dv_add(tv, dv_mul(dv3(5, 10, -5), S)));
                E = rv(dv_add(tv, dv_mul(dv3(0.5, 4, -8), S)));
                rt_scene_create(&s, NULL);
                rt_scene_add_material(s, &m, &mat);
                if (k == 0) rt_scene_add_sphere(s, c, (rt_real)S, mat, 0, NULL);
                else if (k == 1) rt_scene_add_triangle(s, v[0], v[1], v[2], mat, 0, NULL);
                else rt_scene_add_plane(s, rv(pn), (rt_real)dv_dot(pn, tv), mat, 0, NULL);
                rt_scene_commit(s);
                ctx_of(&ctx, s);
                rng_seed(&r, 0xD1 + (uint64_t)(16 * it + 4 * is + k));
                for (i = 0; i < n; i++) {
                    dv aim;
                    rt_ray ray;
                    rt_hit h, h2;
                    rt_vec3 l, rd, td;
                    double dist, cosi, sgn, eta = 1 / 1.5, kk, nd;
                    dv d, nn;
                    if (k == 0) { double u[3]; rng_unit_d(&r, u); aim = dv_add(dv_of(c), dv_mul(dv3(u[0], u[1], u[2]), 0.99 * S)); }
                    else if (k == 1) {
                        double b1 = rng_u(&r), b2 = rng_u(&r);
                        if (b1 + b2 > 1) { b1 = 1 - b1; b2 = 1 - b2; }
                        aim = dv_add(dv_add(dv_mul(dv_of(v[0]), 1 - b1 - b2), dv_mul(dv_of(v[1]), b1)), dv_mul(dv_of(v[2]), b2));
                    } else aim = dv_add(tv, dv_mul(dv3(rng_range(&r, -3, 3), 0, rng_range(&r, -3, 3)), S));
                    ray = mkray(E, rv(dv_norm(dv_sub(aim, dv_of(E)))), 0, R_HUGE);
                    if (!rt_intersect(&ctx, &ray, &h)) continue;
                    pts[k]++;
                    d = dv_of(ray.dir);
                    nn = dv_of(h.ng);
                    sgn = dv_dot(nn, d) < 0 ? 1 : -1;        /* the side the ray came from */
                    nn = dv_mul(nn, sgn);
                    dist = dv_len(dv_sub(dv_of(L), dv_of(h.p)));
                    l = rv(dv_mul(dv_sub(dv_of(L), dv_of(h.p)), 1 / dist));
                    if (dv_dot(nn, dv_of(l)) > 1e-6) {
                        /* the light on the viewer's side: nothing else can shadow this point */
                        rt_color att = rt_shadow(&ctx, &h, NULL, l, (rt_real)dist, rt_rgb(1, 1, 1));
                        nlit[k]++;
                        if (att.r == 0) bad_s++;
                    }
                    /* mirror ray */
                    nd = dv_dot(d, nn);
                    rd = rv(dv_norm(dv_sub(d, dv_mul(nn, 2 * nd))));
                    ray = mkray(rt_offset_origin(&h, rd), rd, 0, R_HUGE);
                    if (rt_intersect(&ctx, &ray, &h2)) bad_m++;
                    /* refracted ray into the surface (ior 1.5) */
                    cosi = -nd;
                    kk = 1 - eta * eta * (1 - cosi * cosi);
                    td = rv(dv_norm(dv_add(dv_mul(d, eta), dv_mul(nn, eta * cosi - sqrt(kk)))));
                    ray = mkray(rt_offset_origin(&h, td), td, 0, R_HUGE);
                    if (rt_intersect(&ctx, &ray, &h2)) {
                        if (k != 0 || (double)h2.t < 0.1 * S) bad_r++;
                    } else if (k == 0) { refr_miss++; bad_f++; }
                }
                if (bad_f && strlen(fmiss) < 100) {
                    char b[128];
                    snprintf(b, sizeof b, " T %g S %g: %ld;", T, S, bad_f);
                    strcat(fmiss, b);
                }
                shadow[k] += bad_s; mirror[k] += bad_m; refr[k] += bad_r;
                if (bad_s + bad_m + bad_r && strlen(worst[k]) < 100) {
                    char b[128];
                    snprintf(b, sizeof b, " T %g S %g: %ld/%ld/%ld;", T, S, bad_s, bad_m, bad_r);
                    strcat(worst[k], b);
                }
                rt_scene_destroy(s);
            }
    for (k = 0; k < 3; k++) {
        char crit[128];
        int ok = shadow[k] + mirror[k] + refr[k] == 0;
        snprintf(crit, sizeof crit, "%s, 16 (T, S): self-shadowing; mirror and refracted rays re-hitting", kn[k]);
        row("D1", crit, NULL, ok ? V_PASS : V_FAIL, "0; 0; 0", NULL, "%ld of %ld; %ld, %ld of %ld%s%s", shadow[k], nlit[k],
            mirror[k], refr[k], pts[k], ok ? "" : " (T, S: shadow/mirror/refr.)", worst[k]);
    }
    row("D1", "sphere: refracted rays missing the far side", NULL, refr_miss == 0 ? V_PASS : V_FAIL, "0",
        refr_miss == 0 ? NULL : FLOAT_WHY("where S < 1e3 ulp(T) the sphere is a few ulps across"),
        "%ld of %ld%s", refr_miss, pts[0], fmiss);
}

/* ---- D2: a contact shadow: an occluder at height h over the ground, hidden from the camera ---- */
static void case_d2(void)
{
    static const double hs[8] = {1e-1, 2e-3, 1.1e-3, 9e-4, 5e-4, 1e-4, 1e-6, 1e-9};
    static const char *hn[8] = {"1e-1", "2e-3", "1.1e-3", "9e-4", "5e-4", "1e-4", "1e-6", "1e-9"};
    enum { W = 201 };
    int j;
    for (j = 0; j < 8; j++) {
        sd s;
        rt_scene *sc;
        rt_programs prog;
        int ids[3], mg, mo, occ, x, y, job = -1;
        float *img;
        long cnt = 0, ana = 0, diff = 0;
        rt_vec3 tri[3], L;
        char crit[128];
        double h = hs[j];
        sd_init(&s);
        mg = sd_mat(&s, m_diffuse(1, 1, 1));
        mo = sd_mat(&s, m_flat(1, 0, 0));
        sd_plane(&s, rt_vec(0, 1, 0), 0, mg);
        tri[0] = rt_vec((rt_real)-0.5, (rt_real)h, (rt_real)-0.4);
        tri[1] = rt_vec((rt_real)0.6, (rt_real)h, (rt_real)-0.3);
        tri[2] = rt_vec((rt_real)0.1, (rt_real)h, (rt_real)0.6);
        occ = sd_tri(&s, tri[0], tri[1], tri[2], mo);
        s.obj[occ].no_image = 1;
        L = rt_vec((rt_real)0.05, 50, (rt_real)0.02);
        sd_light(&s, L, 1);
        sd_cam(&s, rt_vec(0, 3, -1), rt_vec(0, 0, 0), 40);
        sc = sd_build(&s, ids);
        prog = prog_no_image(&ids[occ], 1);
        img = render(sc, &s, W, W, &prog);
        for (y = 0; y < W; y++)
            for (x = 0; x < W; x++) {
                rt_ray ray;
                qv o, d, g, ld;
                qf t, mm[3];
                int shad;
                rt_camera_ray(&s.cam, x + 0.5, y + 0.5, W, W, &ray);
                o = qv_of(ray.org); d = qv_of(ray.dir);
                t = -o.y / d.y;
                g = qv_add(o, qv_mul(d, t));
                ld = qv_sub(qv_of(L), g);
                shad = q_ray_tri(g, ld, qv_of(tri[0]), qv_of(tri[1]), qv_of(tri[2]), &t, mm) && t < 1;
                ana += shad;
                cnt += img[3 * (y * W + x)] < 1e-3f;
                diff += shad != (img[3 * (y * W + x)] < 1e-3f);
            }
        snprintf(crit, sizeof crit, "h = %s: shadow pixels against the analytic count", hn[j]);
        row("D2", crit, NULL, fabs((double)(cnt - ana)) <= 0.01 * (double)ana ? V_PASS : V_FAIL, "+-1 %",
            fabs((double)(cnt - ana)) <= 0.01 * (double)ana ? NULL : FLOAT_WHY("the ground point's error, ~1e-7 |p|, exceeds h"),
            "%ld of %ld (%+.2f %%; %ld px differ)", cnt, ana, 100.0 * (double)(cnt - ana) / (double)ana, diff);
        if (g_pov) {
            job = pov_add("d2", &s, W, W, NULL);
            pov_run();
            if (pov_img(job)) {
                long pc = 0, i;
                for (i = 0; i < W * W; i++) pc += pov_img(job)[3 * i] < 1e-3f;
                snprintf(crit, sizeof crit, "POV-Ray, h = %s: shadow pixels against the analytic count", hn[j]);
                if (h >= 2e-3)
                    row("D2", crit, "povray", fabs((double)(pc - ana)) <= 0.01 * (double)ana ? V_PASS : V_FAIL, "+-1 %", NULL,
                        "%ld of %ld (%+.2f %%)", pc, ana, 100.0 * (double)(pc - ana) / (double)ana);
                else
                    row("D2", crit, "povray", V_INFO, "+-1 %", "POV-Ray: SHADOW_TOLERANCE 1e-3",
                        "%ld of %ld (%+.1f %%)", pc, ana, 100.0 * (double)(pc - ana) / (double)ana);
            } else
                row("D2", "POV-Ray render", "povray", V_FAIL, "an image", NULL, "%s", pov_error(job));
            pov_reset();
        }
        free(img);
        rt_scene_destroy(sc);
        sd_free(&s);
    }
}

/* ---- D3: a sphere of radius S resting on the ground, everything scaled by S ---- */
static void case_d3(void)
{
    static const double Ss[6] = {1, 1e-2, 1e-3, 5e-4, 1e-4, 1e-6};
    static const char *sn[6] = {"1", "1e-2", "1e-3", "5e-4", "1e-4", "1e-6"};
    enum { W = 201 };
    sd s[6];
    rt_scene *sc[6];
    float *img[6];
    long sph[6], shd[6];
    int j, job[6];
    for (j = 0; j < 6; j++) {
        double S = Ss[j];
        long i;
        sd_init(&s[j]);
        s[j].set.background = rt_rgb(0, 0, 1);
        sd_plane(&s[j], rt_vec(0, 1, 0), 0, sd_mat(&s[j], m_diffuse(1, 1, 1)));
        sd_sphere(&s[j], rt_vec(0, (rt_real)S, 0), (rt_real)S, sd_mat(&s[j], m_flat(1, 0, 0)));
        sd_light(&s[j], rv(dv_mul(dv3(10, 50, -5), S)), 1);
        sd_cam(&s[j], rv(dv_mul(dv3(0, 2, -4.6), S)), rv(dv_mul(dv3(-0.3, 0.5, 0.6), S)), 60);
        sc[j] = sd_build(&s[j], NULL);
        img[j] = render(sc[j], &s[j], W, W, NULL);
        sph[j] = shd[j] = 0;
        for (i = 0; i < W * W; i++) {
            const float *p = img[j] + 3 * i;
            sph[j] += p[0] > 0.5f && p[1] < 0.1f && p[2] < 0.1f;
            shd[j] += p[0] < 1e-3f && p[1] < 1e-3f && p[2] < 1e-3f;
        }
        if (g_pov) { char nm[16]; snprintf(nm, sizeof nm, "d3_%d", j); job[j] = pov_add(nm, &s[j], W, W, NULL); }
    }
    for (j = 1; j < 6; j++) {
        char crit[128];
        double a = (double)(sph[j] - sph[0]) / (double)sph[0], b = (double)(shd[j] - shd[0]) / (double)shd[0];
        snprintf(crit, sizeof crit, "S = %s: sphere and shadow pixels against S = 1", sn[j]);
        row("D3", crit, NULL, fabs(a) <= 0.005 && fabs(b) <= 0.005 ? V_PASS : V_FAIL, "+-0.5 %", NULL,
            "%+.2f %%, %+.2f %% (%ld, %ld px; S = 1: %ld, %ld)", 100 * a, 100 * b, sph[j], shd[j], sph[0], shd[0]);
    }
    if (g_pov) {
        pov_run();
        for (j = 0; j < 6; j++) {
            const float *p = pov_img(job[j]);
            long ps = 0, pd = 0, i;
            char crit[128];
            if (!p) { row("D3", "POV-Ray render", "povray", V_FAIL, "an image", NULL, "%s", pov_error(job[j])); continue; }
            for (i = 0; i < W * W; i++) {
                ps += p[3 * i] > 0.5f && p[3 * i + 1] < 0.1f && p[3 * i + 2] < 0.1f;
                pd += p[3 * i] < 1e-3f && p[3 * i + 1] < 1e-3f && p[3 * i + 2] < 1e-3f;
            }
            snprintf(crit, sizeof crit, "POV-Ray, S = %s: sphere and shadow pixels against rt's S = 1", sn[j]);
            {
                double a = (double)(ps - sph[0]) / (double)sph[0], b = (double)(pd - shd[0]) / (double)shd[0];
                if (Ss[j] >= 1e-2)
                    row("D3", crit, "povray", fabs(a) <= 0.005 && fabs(b) <= 0.005 ? V_PASS : V_FAIL, "+-0.5 %", NULL,
                        "%+.2f %%, %+.2f %% (%ld, %ld px)", 100 * a, 100 * b, ps, pd);
                else
                    row("D3", crit, "povray", V_INFO, "+-0.5 %", "POV-Ray: SHADOW_TOLERANCE 1e-3, MIN_ISECT_DEPTH 1e-4",
                        "%+.1f %%, %+.1f %% (%ld, %ld px)", 100 * a, 100 * b, ps, pd);
            }
        }
    }
    for (j = 0; j < 6; j++) { free(img[j]); rt_scene_destroy(sc[j]); sd_free(&s[j]); }
}

/* ---- D4: a clear sheet with an opaque sheet g behind it; a thin glass pane ---- */
static void case_d4(void)
{
    static const double gs[6] = {1e-2, 2e-4, 1.1e-4, 9e-5, 5e-5, 1e-8};
    static const char *gn[6] = {"1e-2", "2e-4", "1.1e-4", "9e-5", "5e-5", "1e-8"};
    enum { W = 101 };
    int j;
    for (j = 0; j < 6; j++) {
        sd s;
        rt_scene *sc;
        rt_material clear = m_glass(1);
        float *img;
        long cnt;
        int mc, job;
        char crit[128];
        sd_init(&s);
        s.set.background = rt_rgb(0, 0, 1);
        mc = sd_mat(&s, clear);
        sd_tri(&s, rt_vec(-10, -10, 0), rt_vec(10, -10, 0), rt_vec(10, 10, 0), mc);
        sd_tri(&s, rt_vec(-10, -10, 0), rt_vec(10, 10, 0), rt_vec(-10, 10, 0), mc);
        sd_plane(&s, rt_vec(0, 0, -1), (rt_real)-gs[j], sd_mat(&s, m_flat(0, 1, 0)));
        sd_cam(&s, rt_vec((rt_real)0.3, (rt_real)0.2, -3), rt_vec(0, 0, 0), 40);
        sc = sd_build(&s, NULL);
        img = render(sc, &s, W, W, NULL);
        {
            static const float pal[2][3] = {{0, 1, 0}, {0, 0, 1}};
            cnt = count_class(img, W, W, pal, 2, 0.05f, 0);
            snprintf(crit, sizeof crit, "g = %s: pixels showing the back sheet", gn[j]);
            row("D4", crit, NULL, cnt == W * W ? V_PASS : V_FAIL, "100 %",
                cnt == W * W ? NULL : FLOAT_WHY("the hit point's error, ~1e-7 |p|, exceeds g"), "%ld of %d", cnt, W * W);
            if (g_pov) {
                job = pov_add("d4", &s, W, W, NULL);
                pov_run();
                if (pov_img(job)) {
                    long pc = count_class(pov_img(job), W, W, pal, 2, 0.05f, 0);
                    snprintf(crit, sizeof crit, "POV-Ray, g = %s: pixels showing the back sheet", gn[j]);
                    if (gs[j] >= 2e-4)
                        row("D4", crit, "povray", pc == W * W ? V_PASS : V_FAIL, "100 %", NULL, "%ld of %d", pc, W * W);
                    else
                        row("D4", crit, "povray", V_INFO, "100 %", "POV-Ray: MIN_ISECT_DEPTH 1e-4", "%ld of %d", pc, W * W);
                } else
                    row("D4", "POV-Ray render", "povray", V_FAIL, "an image", NULL, "%s", pov_error(job));
                pov_reset();
            }
        }
        free(img);
        rt_scene_destroy(sc);
        sd_free(&s);
    }
    /* a glass pane 1e-5 thick (ior 1.5) 1e-5 before a board whose colour changes at x = 0;
       an orthographic view at 45 degrees over a window 2e-4 wide: the pane shifts the edge by
       1e-5 (1 - tan(asin(sin 45 / 1.5))) = 4.66e-6, 4.7 px */
    {
        enum { WP = 201 };
        sd s;
        rt_scene *sc;
        float *img;
        static const float pal[2][3] = {{1, 0, 0}, {1, 1, 1}};
        double th = 3.141592653589793 / 4, win = 2e-4, maxrow = 0, shiftpx;
        dv d = dv3(sin(th), 0, cos(th)), right = dv3(cos(th), 0, -sin(th));
        /* the window's centre on the pane's front face: where the exact path meets the edge,
           moved by 0.37 px, so that no pixel centre lies on the edge itself */
        dv centre = dv3(-1e-5 * (1 + tan(asin(sin(th) / 1.5))) + 0.37 * win / WP / cos(th), 0.5e-3, 0);
        long bad = 0;
        int x, y, job = -1, mg;
        rt_material board = m_checker(1, 0, 0, 1, 1, 1, 1e-3, 1);
        rt_vec3 loc;
        sd_init(&s);
        s.set.background = rt_rgb(0, 0, 1);
        mg = sd_mat(&s, m_glass(1.5f));
        sd_box(&s, rt_vec(-1, -1, 0), rt_vec(1, 1, (rt_real)1e-5), mg);
        sd_plane(&s, rt_vec(0, 0, 1), (rt_real)2e-5, sd_mat(&s, board));
        loc = rv(dv_sub(centre, dv_mul(d, 1e-4)));
        sd_cam_vec(&s, 1, loc, rv(d), rv(dv_mul(right, win)), rt_vec(0, (rt_real)win, 0));
        sc = sd_build(&s, NULL);
        img = render(sc, &s, WP, WP, NULL);
        for (y = 0; y < WP; y++) {
            long rb = 0;
            for (x = 0; x < WP; x++) {
                /* the exact path: refract into the pane at z = 0, out at z = 1e-5, to the board */
                rt_ray ray;
                qv o, dd, p;
                qf t, s1, c1, s2, c2, xb;
                int expect, got;
                rt_camera_ray(&s.cam, x + 0.5, y + 0.5, WP, WP, &ray);
                o = qv_of(ray.org); dd = qv_norm(qv_of(ray.dir));
                t = -o.z / dd.z;
                p = qv_add(o, qv_mul(dd, t));
                s1 = q_sqrt(dd.x * dd.x + dd.y * dd.y); c1 = dd.z;
                s2 = s1 / (qf)1.5f; c2 = q_sqrt(1 - s2 * s2);
                xb = p.x + (qf)1e-5 * (dd.x / s1) * (s2 / c2) + (qf)1e-5 * (dd.x / c1);
                (void)c1;
                expect = xb >= 0 ? 0 : 1; /* the cell [0, 1e-3) has colour 0 */
                got = px_class(img + 3 * (y * WP + x), pal, 2, 0.05f);
                if (got != expect) rb++;
            }
            bad += rb;
            if ((double)rb > maxrow) maxrow = (double)rb;
        }
        shiftpx = 1e-5 * (1 - tan(asin(sin(th) / 1.5))) * cos(th) / (win / WP);
        row("D4", "glass pane 1e-5 thick: edge position against the exact path (widest error in a row)", NULL,
            maxrow <= 1 ? V_PASS : V_FAIL, "<= 1 px", maxrow <= 1 ? NULL : FLOAT_WHY("the pane's hit points carry ~1e-7 |p|"),
            "%.0f px (%ld px differ; the pane shifts the edge %.1f px)", maxrow, bad, shiftpx);
        if (g_pov) {
            job = pov_add("d4pane", &s, WP, WP, NULL);
            pov_run();
            if (pov_img(job)) {
                long d2 = count_diff_class(img, pov_img(job), WP, WP, pal, 2, 0.05f);
                row("D4", "POV-Ray, glass pane 1e-5 thick: pixels differing from rt", "povray", V_INFO, "0",
                    "POV-Ray: MIN_ISECT_DEPTH 1e-4 > the pane", "%ld of %d (about %ld px per row)", d2, WP * WP, d2 / WP);
            } else
                row("D4", "POV-Ray render", "povray", V_FAIL, "an image", NULL, "%s", pov_error(job));
        }
        free(img);
        rt_scene_destroy(sc);
        sd_free(&s);
    }
}

/* ---- D5: an inside corner of two mirrors, zoomed to 1e-2, 1e-4 and 1e-6 ---- */
static void case_d5(void)
{
    static const double ws[3] = {1e-2, 1e-4, 1e-6};
    static const char *wn[3] = {"1e-2", "1e-4", "1e-6"};
    static const float pal[3][3] = {{0, 1, 0}, {1, 0, 0}, {0, 0, 1}};
    enum { W = 201 };
    int j;
    for (j = 0; j < 3; j++) {
        sd s;
        rt_scene *sc;
        float *img;
        int mm, x, y, job;
        long bad = 0, widest = 0;
        dv corner = dv3(1, 2, 0.25), loc = dv3(1 - 3, 2 - 2.6, 1.2), D, R, U;
        double dist;
        char crit[128];
        sd_init(&s);
        s.set.background = rt_rgb(0, 0, 1);
        mm = sd_mat(&s, m_mirror(1));
        sd_plane(&s, rt_vec(1, 0, 0), 1, mm);
        sd_plane(&s, rt_vec(0, 1, 0), 2, mm);
        /* what the rays see after two reflections (green), or after one, escaping (red) */
        sd_plane(&s, rv(dv_norm(dv3(1, 1, 0))), (rt_real)(-100 / sqrt(2.0)), sd_mat(&s, m_flat(0, 1, 0)));
        sd_plane(&s, rt_vec(0, 1, 0), 100, sd_mat(&s, m_flat(1, 0, 0)));
        sd_plane(&s, rt_vec(1, 0, 0), 100, sd_mat(&s, m_flat(1, 0, 0)));
        D = dv_sub(corner, loc);
        dist = dv_len(D);
        D = dv_norm(D);
        R = dv_norm(dv_cross(dv3(0, 0, 1), D));
        U = dv_cross(D, R);
        /* aim 0.37 px beside the corner line, so that no pixel centre looks exactly at it */
        D = dv_norm(dv_add(D, dv_mul(R, 0.37 * ws[j] / W / dist)));
        sd_cam_vec(&s, 0, rv(loc), rv(dv_mul(D, dist / ws[j])), rv(R), rv(U));
        sc = sd_build(&s, NULL);
        img = render(sc, &s, W, W, NULL);
        for (y = 0; y < W; y++) {
            long rb = 0;
            for (x = 0; x < W; x++) rb += px_class(img + 3 * (y * W + x), pal, 3, 0.05f) != 0;
            bad += rb;
            if (rb > widest) widest = rb;
        }
        snprintf(crit, sizeof crit, "window %s: widest band of wrong colour (2 reflections expected)", wn[j]);
        row("D5", crit, NULL, widest <= 1 ? V_PASS : V_FAIL, "<= 1 px", NULL, "%ld px (%ld px in all)", widest, bad);
        if (g_pov) {
            job = pov_add("d5", &s, W, W, NULL);
            pov_run();
            if (pov_img(job)) {
                long pw = 0, pb = 0;
                for (y = 0; y < W; y++) {
                    long rb = 0;
                    for (x = 0; x < W; x++) rb += px_class(pov_img(job) + 3 * (y * W + x), pal, 3, 0.05f) != 0;
                    pb += rb;
                    if (rb > pw) pw = rb;
                }
                snprintf(crit, sizeof crit, "POV-Ray, window %s: widest band of wrong colour", wn[j]);
                /* compared where POV-Ray meets the bar itself; elsewhere how far it is off */
                if (j == 0 && pw <= 1)
                    row("D5", crit, "povray", count_diff_class(img, pov_img(job), W, W, pal, 3, 0.05f) <= W ? V_PASS : V_FAIL,
                        "<= 1 px", NULL, "%ld px (%ld in all)", pw, pb);
                else
                    row("D5", crit, "povray", V_INFO, "<= 1 px", "POV-Ray: MIN_ISECT_DEPTH 1e-4 (1e-2 window: 2 px)",
                        "%ld px (%ld in all)", pw, pb);
            } else
                row("D5", "POV-Ray render", "povray", V_FAIL, "an image", NULL, "%s", pov_error(job));
            pov_reset();
        }
        free(img);
        rt_scene_destroy(sc);
        sd_free(&s);
    }
}
