/* case_f.c - F. Refraction and recursion (F1-F3). Included by stab.c. */

/* Records what a render's rays do: for each pixel, the rays of every level (type, weight,
   direction, origin, hit point). The raygen program maps a pixel to a ray through a
   callback; closest-hit and miss record, then shade as POV-Ray does. */
#define REC_MAX 300
typedef struct rec_ray { int level, type, hit; float weight; rt_vec3 dir, org, p; } rec_ray;
typedef struct recorder {
    rec_ray *r;                    /* per pixel REC_MAX entries */
    int *n;
    int w, cur;
    int (*gen)(void *user, int px, rt_ray *ray);
    void *user;
} recorder;

static void rec_add(recorder *rc, const rt_ray *ray, const rt_path *path, const rt_hit *h)
{
    int k = rc->n[rc->cur];
    rec_ray *e;
    if (k >= REC_MAX) return;
    e = &rc->r[(size_t)rc->cur * REC_MAX + (size_t)k];
    e->level = path->level; e->type = path->type; e->weight = path->weight;
    e->dir = ray->dir; e->org = ray->org; e->hit = h != NULL;
    if (h) e->p = h->p;
    rc->n[rc->cur] = k + 1;
}
static rt_color rec_closest(rt_context *ctx, const rt_ray *ray, const rt_hit *hit, const rt_path *path, void *user)
{
    rec_add((recorder *)user, ray, path, hit);
    return rt_shade_povray(ctx, ray, hit, path);
}
static rt_color rec_miss(rt_context *ctx, const rt_ray *ray, const rt_path *path, void *user)
{
    rec_add((recorder *)user, ray, path, NULL);
    return ctx->scene ? rt_rgb(0, 0, 0) : rt_rgb(0, 0, 0);
}
static rt_color rec_raygen(rt_context *ctx, double x, double y, void *user)
{
    recorder *rc = (recorder *)user;
    rt_ray ray;
    rt_path path = ctx->primary;
    rc->cur = (int)y * rc->w + (int)x;
    rc->n[rc->cur] = 0;
    if (!rc->gen(rc->user, rc->cur, &ray)) return rt_rgb(0, 0, 0);
    return rt_trace(ctx, &ray, &path);
}

/* Traces n rays (from gen) through scene s, recording them. The camera only sets the
   location whose interiors the primary rays start in. */
static void record(recorder *rc, const rt_scene *s, rt_vec3 camloc, int n, int (*gen)(void *, int, rt_ray *), void *user)
{
    rt_render_desc rd;
    rt_camera cam;
    rt_camera_desc cd;
    float *fb = (float *)calloc((size_t)n * 3, sizeof(float));
    memset(&cd, 0, sizeof cd);
    cd.location = camloc;
    cd.look_at = rt_vec(camloc.x, camloc.y, camloc.z + 1);
    cd.has_look_at = 1;
    rt_camera_init(&cam, &cd);
    rc->r = (rec_ray *)calloc((size_t)n * REC_MAX, sizeof(rec_ray));
    rc->n = (int *)calloc((size_t)n, sizeof(int));
    rc->w = n; rc->gen = gen; rc->user = user;
    memset(&rd, 0, sizeof rd);
    rd.width = n; rd.height = 1; rd.framebuffer = fb; rd.camera = &cam;
    rd.programs.raygen = rec_raygen; rd.programs.closest_hit = rec_closest; rd.programs.miss = rec_miss;
    rd.programs.user = rc;
    rt_render(s, &rd);
    g_px_total += n;
    g_px_nonfinite += count_nonfinite(fb, n, 1);
    free(fb);
}
static void rec_free(recorder *rc) { free(rc->r); free(rc->n); }
static const rec_ray *rec_get(const recorder *rc, int px, int k) { return k < rc->n[px] ? &rc->r[(size_t)px * REC_MAX + (size_t)k] : NULL; }
static const rec_ray *rec_find(const recorder *rc, int px, int level, int type)
{
    int k;
    for (k = 0; k < rc->n[px]; k++) {
        const rec_ray *e = rec_get(rc, px, k);
        if (e->level == level && (type < 0 || e->type == type)) return e;
    }
    return NULL;
}
static int finite_rec(const rec_ray *e) { return vfinite(e->dir) && vfinite(e->org) && isfinite(e->weight) && (!e->hit || vfinite(e->p)); }

/* ---- F1: the TIR threshold, the centre ray of a glass sphere, grazing incidence ---- */
typedef struct f1_gen { double th0; int n; int mode; } f1_gen;
static int f1_rays(void *user, int px, rt_ray *ray)
{
    f1_gen *g = (f1_gen *)user;
    double th;
    ray->org = rt_vec(0, -1, 0);
    ray->tmin = 0; ray->tmax = R_HUGE;
    if (px == g->n) {
        /* exactly at the double-rounded critical cosine */
        double c = sqrt(1 - 1 / (1.5 * 1.5));
        ray->dir = rt_vec((rt_real)sqrt(1 - c * c), (rt_real)c, 0);
        return 1;
    }
    th = g->th0 + (px - g->n / 2) * 1e-9;
    ray->dir = rt_vec((rt_real)sin(th), (rt_real)cos(th), 0);
    return 1;
}
typedef struct f1_sph { rng r; rt_vec3 *d; } f1_sph;
static int f1_centre_rays(void *user, int px, rt_ray *ray)
{
    f1_sph *g = (f1_sph *)user;
    rt_vec3 d = g->d[px];
    ray->dir = d;
    ray->org = rt_vec(-5 * d.x, -5 * d.y, -5 * d.z);
    ray->tmin = 0; ray->tmax = R_HUGE;
    return 1;
}
static const double g_cgraze[4] = {1e-3, 1e-8, 1e-16, 0};
static int f1_graze_rays(void *user, int px, rt_ray *ray)
{
    double c = g_cgraze[px];
    (void)user;
    ray->org = rt_vec(0, 1, 0);
    ray->dir = rt_vec((rt_real)sqrt(1 - c * c), (rt_real)-c, 0);
    ray->tmin = 0; ray->tmax = R_HUGE;
    return 1;
}

static rt_scene *glass_plane_scene(int fresnel)
{
    rt_scene *s;
    rt_material m = m_glass(1.5f);
    rt_settings g = rt_settings_default();
    int mat;
    if (fresnel) {
        m.finish.reflection_min = rt_rgb(0, 0, 0);
        m.finish.reflection_max = rt_rgb(1, 1, 1);
        m.finish.reflection_fresnel = 1;
        m.finish.conserve_energy = 1;
    }
    g.adc_bailout = 0;
    rt_scene_create(&s, NULL);
    rt_scene_set_settings(s, &g);
    rt_scene_add_material(s, &m, &mat);
    rt_scene_add_plane(s, rt_vec(0, 1, 0), 0, mat, 0, NULL);
    rt_scene_commit(s);
    return s;
}

static void case_f1(void)
{
    int n = (int)sz(20000, 20) / 2 * 2, i;
    double thc = asin(1 / 1.5);
    f1_gen g;
    recorder rc, rf;
    rt_scene *s = glass_plane_scene(0), *sf = glass_plane_scene(1);
    long wrong = 0, excl = 0, nanc = 0, ntir = 0, nref = 0;
    double unit = 0, rt_sum = 0, r_tir = 0;
    qf eta = (qf)1.5f;
    g.th0 = thc; g.n = n; g.mode = 0;
    memset(&rc, 0, sizeof rc);
    memset(&rf, 0, sizeof rf);
    record(&rc, s, rt_vec(0, -1, 0), n + 1, f1_rays, &g);
    record(&rf, sf, rt_vec(0, -1, 0), n + 1, f1_rays, &g);
    for (i = 0; i <= n; i++) {
        /* the primary ray is shaded at level 1, the rays it spawns at level 2 */
        const rec_ray *p = rec_get(&rc, i, 0), *sec = rec_find(&rc, i, 2, -1);
        const rec_ray *pr = rec_find(&rf, i, 2, RT_RAY_REFLECTED), *pt = rec_find(&rf, i, 2, RT_RAY_TRANSMITTED);
        qv d;
        qf c, K, tol;
        int tir;
        int k;
        for (k = 0; k < rc.n[i]; k++) if (!finite_rec(rec_get(&rc, i, k))) nanc++;
        for (k = 0; k < rf.n[i]; k++) if (!finite_rec(rec_get(&rf, i, k))) nanc++;
        if (!p || !sec) { wrong++; continue; }
        d = qv_of(p->dir);
        c = d.y / qv_len(d);
        K = 1 - eta * eta * (1 - c * c);
        tol = 4 * (qf)DBL_EPSILON * (1 + eta * eta);
        tir = K < 0;
        if (i == n || q_abs(K) <= tol) { excl++; }
        else if (tir != (sec->type == RT_RAY_REFLECTED)) wrong++;
        if (sec->type == RT_RAY_TRANSMITTED) {
            nref++;
            unit = max_d(unit, fabs((double)(qv_len(qv_of(sec->dir)) - 1)));
        } else ntir++;
        /* with Fresnel reflection and conserve_energy: R + T = 1, and R = 1 under TIR */
        {
            double R = pr ? pr->weight : 0, T = pt ? pt->weight : 0;
            rt_sum = max_d(rt_sum, fabs(R + T - 1));
            if (tir && q_abs(K) > tol) r_tir = max_d(r_tir, fabs(R - 1));
        }
    }
    row("F1", "(a) TIR decisions at critical + k 1e-9 rad, |k| <= 1e4, differing from Ref", NULL, wrong == 0 ? V_PASS : V_FAIL,
        "0", wrong == 0 ? NULL : FLOAT_WHY("cos theta carries 6e-8: +-1e-9 rad is below float resolution"),
        "%ld of %ld (%ld TIR, %ld refracted; %ld within 4 ulp of the threshold, incl. the exact critical cosine)", wrong,
        (long)n + 1 - excl, ntir, nref, excl);
    row("F1", "(a) NaN or Inf in any ray (plain and Fresnel glass)", NULL, nanc == 0 ? V_PASS : V_FAIL, "0", NULL, "%ld", nanc);
    row("F1", "(a) transmitted direction: | |d| - 1 |", NULL, unit <= 1e-15 ? V_PASS : V_FAIL, "<= 1e-15",
        unit <= 1e-15 ? NULL : FLOAT_WHY("directions are float, 6e-8"), "max %.2g", unit);
    row("F1", "(a) Fresnel: |R + T - 1| (R, T: the ray weights)", NULL, rt_sum <= 1e-12 ? V_PASS : V_FAIL, "<= 1e-12",
        rt_sum <= 1e-12 ? NULL : "rt's colours and ray weights are float by design (rt_color, rt_path.weight)",
        "max %.2g", rt_sum);
    row("F1", "(a) Fresnel under TIR: |R - 1|", NULL, r_tir <= 1e-12 ? V_PASS : V_FAIL, "<= 1e-12", NULL, "max %.2g", r_tir);
    rec_free(&rc); rec_free(&rf);
    rt_scene_destroy(s); rt_scene_destroy(sf);
    /* (b) rays through the centre of a glass sphere */
    {
        rt_scene *ss;
        rt_material m = m_glass(1.5f);
        int mat, nb = (int)sz(10000, 20);
        f1_sph gs;
        recorder rb;
        double derr = 0;
        long bad = 0;
        rt_scene_create(&ss, NULL);
        rt_scene_add_material(ss, &m, &mat);
        rt_scene_add_sphere(ss, rt_vec(0, 0, 0), 1, mat, 0, NULL);
        rt_scene_commit(ss);
        rng_seed(&gs.r, 0xF1B);
        gs.d = (rt_vec3 *)malloc((size_t)nb * sizeof(rt_vec3));
        for (i = 0; i < nb; i++) gs.d[i] = rng_unit(&gs.r);
        memset(&rb, 0, sizeof rb);
        record(&rb, ss, rt_vec(0, 0, -5), nb, f1_centre_rays, &gs);
        for (i = 0; i < nb; i++) {
            const rec_ray *in = rec_find(&rb, i, 2, RT_RAY_TRANSMITTED), *out = rec_find(&rb, i, 3, RT_RAY_TRANSMITTED);
            qv d0 = qv_norm(qv_of(gs.d[i]));
            if (!in || !out || !finite_rec(in) || !finite_rec(out)) { bad++; continue; }
            derr = max_d(derr, (double)qv_len(qv_sub(qv_of(in->dir), d0)));
            derr = max_d(derr, (double)qv_len(qv_sub(qv_of(out->dir), d0)));
        }
        row("F1", "(b) glass sphere, rays through the centre: direction error inside and after", NULL,
            derr < 1e-15 && bad == 0 ? V_PASS : V_FAIL, "< 1e-15",
            derr < 1e-15 && bad == 0 ? NULL : FLOAT_WHY("directions are float, 6e-8"), "max %.2g (%ld rays lost)", derr, bad);
        free(gs.d);
        rec_free(&rb);
        rt_scene_destroy(ss);
    }
    /* (c) grazing incidence on a glass plane from outside, with Fresnel */
    {
        rt_scene *sg;
        rt_material m = m_glass(1.5f);
        rt_settings st = rt_settings_default();
        recorder rg;
        int mat, mono = 1, snell = 1, nan2 = 0;
        double lastR = -1, lastgap = 10, gaps[4] = {0, 0, 0, 0}, Rs[4] = {0, 0, 0, 0}, serr = 0;
        char fig[256];
        m.finish.reflection_max = rt_rgb(1, 1, 1);
        m.finish.reflection_fresnel = 1;
        m.finish.conserve_energy = 1;
        st.adc_bailout = 0;
        rt_scene_create(&sg, NULL);
        rt_scene_set_settings(sg, &st);
        rt_scene_add_material(sg, &m, &mat);
        rt_scene_add_plane(sg, rt_vec(0, 1, 0), 0, mat, 0, NULL);
        rt_scene_commit(sg);
        memset(&rg, 0, sizeof rg);
        record(&rg, sg, rt_vec(0, 1, 0), 4, f1_graze_rays, NULL);
        for (i = 0; i < 4; i++) {
            const rec_ray *pr = rec_find(&rg, i, 2, RT_RAY_REFLECTED), *pt = rec_find(&rg, i, 2, RT_RAY_TRANSMITTED);
            int k;
            for (k = 0; k < rg.n[i]; k++) if (!finite_rec(rec_get(&rg, i, k))) nan2++;
            if (i == 3) continue;              /* cos 0: parallel, a miss */
            Rs[i] = pr ? pr->weight : 0;
            if (Rs[i] < lastR) mono = 0;
            lastR = Rs[i];
            if (pt) {
                /* the refracted angle against Snell's law (Ref) and the critical angle */
                qv dt = qv_of(pt->dir), d0 = qv_of(rt_vec((rt_real)sqrt(1 - g_cgraze[i] * g_cgraze[i]), (rt_real)-g_cgraze[i], 0));
                qf s0 = d0.x / qv_len(d0), st_ = dt.x / qv_len(dt), sref = s0 / (qf)1.5f;
                serr = max_d(serr, fabs((double)((st_ - sref) / sref)));
                gaps[i] = asin(1 / 1.5) - asin((double)st_);
                if (gaps[i] > lastgap || gaps[i] < -1e-15) snell = 0;
                lastgap = gaps[i];
            }
        }
        snprintf(fig, sizeof fig, "R = %.9g, %.9g, %.9g; critical angle - theta_t = %.2g, %.2g, %.2g rad; Snell error %.2g; NaN %d",
                 Rs[0], Rs[1], Rs[2], gaps[0], gaps[1], gaps[2], serr, nan2);
        row("F1", "(c) cos theta_i = 1e-3, 1e-8, 1e-16, 0: R rising to 1, theta_t to the critical angle, no NaN", NULL,
            mono && snell && nan2 == 0 && serr < 1e-12 ? V_PASS : V_FAIL, "monotone; Snell 1e-12; 0 NaN",
            mono && snell && nan2 == 0 && serr < 1e-12 ? NULL : FLOAT_WHY("directions are float, 6e-8"), "%s", fig);
        rec_free(&rg);
        rt_scene_destroy(sg);
    }
    /* POV-Ray: the Snell window, seen from inside the glass: sky through the window (refracted),
       the floor by TIR outside it */
    if (g_pov) {
        enum { W = 201 };
        sd d;
        rt_scene *sc;
        float *img;
        int job;
        static const float pal[2][3] = {{0, 0, 1}, {0, 1, 0}};
        sd_init(&d);
        d.set.background = rt_rgb(0, 0, 1);
        sd_plane(&d, rt_vec(0, 1, 0), 0, sd_mat(&d, m_glass(1.5f)));
        sd_plane(&d, rt_vec(0, 1, 0), -10, sd_mat(&d, m_flat(0, 1, 0)));
        sd_cam(&d, rt_vec(0, -1, 0), rt_vec(1, -0.05, 0), 120);
        sc = sd_build(&d, NULL);
        img = render(sc, &d, W, W, NULL);
        job = pov_add("f1", &d, W, W, NULL);
        pov_run();
        pov_compare_classes("F1", "POV-Ray: Snell window from inside glass, pixels differing from rt", job, img, W, W, pal, 2, 0, "0");
        free(img);
        rt_scene_destroy(sc);
        sd_free(&d);
    }
}

/* ---- F2: two facing mirrors (256 bounces, and 1e4 by hand); light trapped in a sphere ---- */
static int f2_ray(void *user, int px, rt_ray *ray)
{
    (void)user; (void)px;
    ray->org = rt_vec(0, (rt_real)0.5, 0);
    ray->dir = rv(dv_norm(dv3(sin(1.0), cos(1.0), 0.1)));
    ray->tmin = 0; ray->tmax = R_HUGE;
    return 1;
}
static void case_f2(void)
{
    rt_scene *s;
    rt_material m = m_mirror(1);
    rt_settings st = rt_settings_default();
    recorder rc;
    int mat, k, nb;
    double drift = 0, perr = 0, t0 = now(), dt;
    qv o, d;
    rt_color dummy = rt_rgb(0, 0, 0);
    st.max_trace_level = 256;
    st.adc_bailout = 0;
    m.finish.emission = rt_rgb(0.01f, 0.01f, 0.01f);
    m.pigment.color[0] = rt_rgbft_rgb(1, 1, 1);
    rt_scene_create(&s, NULL);
    rt_scene_set_settings(s, &st);
    rt_scene_add_material(s, &m, &mat);
    rt_scene_add_plane(s, rt_vec(0, 1, 0), 0, mat, 0, NULL);
    rt_scene_add_plane(s, rt_vec(0, 1, 0), 1, mat, 0, NULL);
    rt_scene_commit(s);
    memset(&rc, 0, sizeof rc);
    record(&rc, s, rt_vec(0, (rt_real)0.5, 0), 1, f2_ray, NULL);
    dt = now() - t0;
    nb = rc.n[0];
    /* the exact path: reflections off y = 0 and y = 1 in quad precision */
    o = qv_of(rt_vec(0, (rt_real)0.5, 0));
    d = qv_of(rec_get(&rc, 0, 0)->dir);
    for (k = 0; k < nb; k++) {
        const rec_ray *e = rec_get(&rc, 0, k);
        qf t = d.y > 0 ? (1 - o.y) / d.y : -o.y / d.y;
        qv p = qv_add(o, qv_mul(d, t));
        if (!e->hit) break;
        perr = max_d(perr, (double)(qv_len(qv_sub(qv_of(e->p), p)) / qv_len(p)));
        drift = max_d(drift, fabs((double)(qv_len(qv_of(e->dir)) - 1)));
        o = p;
        d.y = -d.y;
    }
    row("F2", "(a) facing mirrors, max_trace_level 256: bounces traced; |d| - 1 after them; time", NULL,
        nb == 256 && drift < 1e-13 ? V_PASS : V_FAIL, "256; < 1e-13; bounded",
        nb == 256 && drift < 1e-13 ? NULL : FLOAT_WHY("directions are float, 6e-8"), "%d; %.2g; %.3f s", nb, drift, dt);
    row("F2", "(a) k-th bounce position against the exact path (relative)", NULL, perr < 1e-10 ? V_PASS : V_FAIL, "< 1e-10",
        perr < 1e-10 ? NULL : FLOAT_WHY("positions are float, 6e-8 relative"), "max %.2g over %d bounces", perr, nb);
    rec_free(&rc);
    /* 1e4 bounces by hand: rt_intersect, the mirror direction, rt_offset_origin */
    {
        rt_context ctx;
        rt_ray ray;
        rt_hit h;
        int nbounce = (int)sz(10000, 10), lost = 0;
        double perr2 = 0, drift2 = 0;
        ctx_of(&ctx, s);
        f2_ray(NULL, 0, &ray);
        o = qv_of(ray.org); d = qv_of(ray.dir);
        t0 = now();
        for (k = 0; k < nbounce; k++) {
            qf t = d.y > 0 ? (1 - o.y) / d.y : -o.y / d.y;
            qv p = qv_add(o, qv_mul(d, t));
            rt_vec3 rd;
            double nd;
            if (!rt_intersect(&ctx, &ray, &h)) { lost = 1; break; }
            perr2 = max_d(perr2, (double)(qv_len(qv_sub(qv_of(h.p), p)) / qv_len(p)));
            nd = (double)ray.dir.x * h.ng.x + (double)ray.dir.y * h.ng.y + (double)ray.dir.z * h.ng.z;
            rd = rv(dv_norm(dv_sub(dv_of(ray.dir), dv_mul(dv_of(h.ng), 2 * nd))));
            drift2 = max_d(drift2, fabs(vlen(rd) - 1));
            ray.org = rt_offset_origin(&h, rd);
            ray.dir = rd;
            o = p; d.y = -d.y;
        }
        dt = now() - t0;
        row("F2", "(a) 1e4 bounces (rt_intersect, rt_offset_origin): rays lost; position error; time", NULL,
            !lost && perr2 < 1e-10 ? V_PASS : V_FAIL, "0; < 1e-10; bounded",
            !lost && perr2 < 1e-10 ? NULL : FLOAT_WHY("positions are float, 6e-8 relative"), "%d; %.2g; %.3f s (%d bounces)",
            lost, perr2, dt, k);
    }
    rt_scene_destroy(s);
    (void)dummy;
    /* (b) a camera inside a glass sphere, rays trapped by TIR, max_trace_level 256 */
    {
        enum { W = 64 };
        sd dd;
        rt_scene *sc;
        float *img;
        long nf;
        int job;
        sd_init(&dd);
        dd.set.background = rt_rgb(0, 0, 1);
        dd.set.max_trace_level = 256;
        dd.set.adc_bailout = 0;
        sd_sphere(&dd, rt_vec(0, 0, 0), 1, sd_mat(&dd, m_glass(1.5f)));
        sd_cam(&dd, rt_vec((rt_real)0.8, 0, 0), rt_vec((rt_real)0.8, 0, 1), 60);
        sc = sd_build(&dd, NULL);
        t0 = now();
        img = render(sc, &dd, W, W, NULL);
        dt = now() - t0;
        nf = count_nonfinite(img, W, W);
        row("F2", "(b) camera inside a glass sphere, TIR-trapped rays to level 256: NaN pixels; time", NULL,
            nf == 0 ? V_PASS : V_FAIL, "0; bounded", NULL, "%ld; %.3f s (%ld trapped px)", nf, dt,
            count_class(img, W, W, g_pal_rgbw, 4, 0.001f, 3));
        if (g_pov) {
            /* POV-Ray at 256 and, as it does not survive that, at 200 for the comparison */
            sd d2 = dd;
            rt_scene *sc2;
            float *img2;
            int job2;
            d2.set.max_trace_level = 200;
            sc2 = sd_build(&d2, NULL);
            img2 = render(sc2, &d2, W, W, NULL);
            job = pov_add("f2b", &dd, W, W, NULL);
            job2 = pov_add("f2b200", &d2, W, W, NULL);
            pov_run();
            row("F2", "POV-Ray, (b) at max_trace_level 256: it renders", "povray", V_INFO, "an image", NULL, "%s",
                pov_img(job) ? "yes" : pov_error(job));
            if (pov_img(job2)) {
                long df = count_diff(img2, pov_img(job2), W, W, 0.01f);
                row("F2", "POV-Ray, (b) at the same max_trace_level 200: pixels differing by > 0.01", "povray",
                    df <= W * W / 1000 ? V_PASS : V_FAIL, "<= 0.1 %", NULL, "%ld of %d", df, W * W);
            } else
                row("F2", "POV-Ray render (max_trace_level 200)", "povray", V_FAIL, "an image", NULL, "%s", pov_error(job2));
            pov_reset();
            free(img2);
            rt_scene_destroy(sc2);
        }
        free(img);
        rt_scene_destroy(sc);
        sd_free(&dd);
    }
    /* POV-Ray: facing mirrors with reflection 0.9 and emission 0.1, to level 256 */
    if (g_pov) {
        enum { W = 64 };
        sd dd;
        rt_scene *sc;
        float *img;
        rt_material mm = m_mirror(0.9f);
        int job;
        mm.pigment.color[0] = rt_rgbft_rgb(1, 1, 1);
        mm.finish.emission = rt_rgb(0.1f, 0.1f, 0.1f);
        sd_init(&dd);
        dd.set.max_trace_level = 256;
        dd.set.adc_bailout = 0;
        sd_plane(&dd, rt_vec(0, 1, 0), 0, sd_mat(&dd, mm));
        sd_plane(&dd, rt_vec(0, 1, 0), 1, 0);
        sd_cam(&dd, rt_vec(0, (rt_real)0.5, 0), rt_vec(1, (rt_real)0.5, 0.3), 90);
        sc = sd_build(&dd, NULL);
        img = render(sc, &dd, W, W, NULL);
        job = pov_add("f2a", &dd, W, W, NULL);
        pov_run();
        if (pov_img(job)) {
            long df = count_diff(img, pov_img(job), W, W, 0.01f);
            row("F2", "POV-Ray, (a) mirrors 0.9 to level 256: pixels differing by > 0.01", "povray",
                df <= W * W / 1000 ? V_PASS : V_FAIL, "<= 0.1 %", NULL, "%ld of %d (rt centre %.4f)", df, W * W, img[3 * (W / 2 * W + W / 2)]);
        } else
            row("F2", "POV-Ray render", "povray", V_FAIL, "an image", NULL, "%s", pov_error(job));
        free(img);
        rt_scene_destroy(sc);
        sd_free(&dd);
    }
}

/* ---- F3: nested dielectrics ---- */
typedef struct f3_gen { rt_vec3 o, *d; } f3_gen;
static int f3_rays(void *user, int px, rt_ray *ray)
{
    f3_gen *g = (f3_gen *)user;
    ray->org = g->o; ray->dir = g->d[px];
    ray->tmin = 0; ray->tmax = R_HUGE;
    return 1;
}
/* the exact refraction of unit d at unit normal n (facing d), eta = n1 / n2; 0 under TIR */
static int q_refract(qv d, qv n, qf eta, qv *out)
{
    qf c = -qv_dot(d, n), k = 1 - eta * eta * (1 - c * c);
    if (c < 0) { n = qv_mul(n, -1); c = -c; }
    if (k < 0) return 0;
    *out = qv_norm(qv_add(qv_mul(d, eta), qv_mul(n, eta * c - q_sqrt(k))));
    return 1;
}

static void case_f3(void)
{
    qf n_g = (qf)1.5f, n_w = (qf)1.33f;
    int i;
    /* (a) air | glass | water | glass | air: a water box nested in a glass box */
    {
        rt_scene *s;
        sd d;
        f3_gen g;
        recorder rc;
        int n = (int)sz(2000, 20), lost = 0;
        rng r;
        double exit_err = 0, snell = 0;
        sd_init(&d);
        sd_box(&d, rt_vec(-10, -10, 0), rt_vec(10, 10, 3), sd_mat(&d, m_glass(1.5f)));
        sd_box(&d, rt_vec(-9, -9, 1), rt_vec(9, 9, 2), sd_mat(&d, m_glass(1.33f)));
        s = sd_build(&d, NULL);
        g.o = rt_vec((rt_real)0.1, (rt_real)0.2, -1);
        g.d = (rt_vec3 *)malloc((size_t)n * sizeof(rt_vec3));
        rng_seed(&r, 0xF3A);
        for (i = 0; i < n; i++) {
            double th = rng_range(&r, 0, 1.2), ph = rng_range(&r, 0, 6.283185307179586);
            g.d[i] = rv(dv3(sin(th) * cos(ph), sin(th) * sin(ph), cos(th)));
        }
        memset(&rc, 0, sizeof rc);
        record(&rc, s, g.o, n, f3_rays, &g);
        for (i = 0; i < n; i++) {
            /* segment k (after k surfaces) is in air, glass, water, glass, air */
            static const int med[5] = {0, 1, 2, 1, 0};
            qv d0 = qv_norm(qv_of(g.d[i]));
            qf s0 = q_sqrt(d0.x * d0.x + d0.y * d0.y);
            int k;
            if (rc.n[i] < 5) { lost++; continue; }
            for (k = 0; k < 5; k++) {
                const rec_ray *e = rec_get(&rc, i, k);
                qv dk = qv_norm(qv_of(e->dir));
                qf nk = med[k] == 0 ? 1 : med[k] == 1 ? n_g : n_w;
                qf sk = q_sqrt(dk.x * dk.x + dk.y * dk.y);
                if (s0 > 0) snell = max_d(snell, fabs((double)((nk * sk - s0) / s0)));
                if (k == 4) exit_err = max_d(exit_err, (double)qv_len(qv_sub(dk, d0)));
            }
        }
        row("F3", "(a) slabs air|glass|water|glass|air: exit direction error; Snell n sin(theta) at each interface", NULL,
            exit_err < 1e-12 && snell < 1e-12 && lost == 0 ? V_PASS : V_FAIL, "< 1e-12; < 1e-12 relative",
            exit_err < 1e-12 && snell < 1e-12 && lost == 0 ? NULL : FLOAT_WHY("directions are float, 6e-8"),
            "%.2g; %.2g (%d rays lost of %d)", exit_err, snell, lost, n);
        free(g.d);
        rec_free(&rc);
        rt_scene_destroy(s);
        if (g_pov) {
            enum { W = 128 };
            float *img;
            rt_scene *sc;
            int job;
            d.set.background = rt_rgb(0, 0, 1);
            sd_plane(&d, rt_vec(0, 0, 1), 6, sd_mat(&d, m_checker(1, 0, 0, 1, 1, 1, 0.5, 1)));
            sd_cam(&d, rt_vec(-1, 1.5, -4), rt_vec(0, 0, 3), 60);
            sc = sd_build(&d, NULL);
            img = render(sc, &d, W, W, NULL);
            job = pov_add("f3a", &d, W, W, NULL);
            pov_run();
            if (pov_img(job)) {
                long df = count_diff(img, pov_img(job), W, W, 0.02f);
                row("F3", "POV-Ray, (a) checker seen through the slabs: pixels differing by > 0.02", "povray",
                    df <= W * W / 1000 ? V_PASS : V_FAIL, "<= 0.1 %", NULL, "%ld of %d", df, W * W);
            } else
                row("F3", "POV-Ray render", "povray", V_FAIL, "an image", NULL, "%s", pov_error(job));
            pov_reset();
            free(img);
            rt_scene_destroy(sc);
        }
        sd_free(&d);
    }
    /* (b) a glass sphere with a concentric air bubble of half its radius */
    {
        rt_scene *s;
        sd d;
        f3_gen g;
        recorder rc;
        int n = (int)sz(2000, 20), lost = 0;
        rng r;
        double cerr = 0, oerr = 0;
        sd_init(&d);
        sd_sphere(&d, rt_vec(0, 0, 0), 1, sd_mat(&d, m_glass(1.5f)));
        sd_sphere(&d, rt_vec(0, 0, 0), (rt_real)0.5, sd_mat(&d, m_glass(1)));
        d.mat[1].interior.ior = 1;
        s = sd_build(&d, NULL);
        g.o = rt_vec(0, 0, -3);
        g.d = (rt_vec3 *)malloc((size_t)n * sizeof(rt_vec3));
        rng_seed(&r, 0xF3B);
        for (i = 0; i < n; i++) {
            /* half through the bubble, half through the glass only; ray 0 through the centre */
            /* impact 0.5 ... 0.75 would meet the bubble beyond its critical angle (TIR) */
            double b = i == 0 ? 0 : i % 2 ? rng_range(&r, 0, 0.45) : rng_range(&r, 0.8, 0.95);
            double ph = rng_range(&r, 0, 6.283185307179586);
            g.d[i] = rv(dv_norm(dv_sub(dv3(b * cos(ph), b * sin(ph), 0), dv_of(g.o))));
        }
        memset(&rc, 0, sizeof rc);
        record(&rc, s, g.o, n, f3_rays, &g);
        for (i = 0; i < n; i++) {
            /* the exact trace: sphere in, bubble in and out if met, sphere out */
            qv o = qv_of(g.o), dd = qv_norm(qv_of(g.d[i])), last;
            qf t0, t1, rel;
            const rec_ray *e;
            int ok = 1, k;
            if (!q_ray_sphere(o, dd, qv3(0, 0, 0), 1, &t0, &t1, &rel)) { lost++; continue; }
            o = qv_add(o, qv_mul(dd, t0));
            ok &= q_refract(dd, qv_norm(o), 1 / n_g, &dd);
            if (q_ray_sphere(o, dd, qv3(0, 0, 0), (qf)0.5, &t0, &t1, &rel) && t0 > 0) {
                o = qv_add(o, qv_mul(dd, t0));
                ok &= q_refract(dd, qv_norm(o), n_g, &dd);
                q_ray_sphere(o, dd, qv3(0, 0, 0), (qf)0.5, &t0, &t1, &rel);
                o = qv_add(o, qv_mul(dd, t1));
                ok &= q_refract(dd, qv_norm(o), 1 / n_g, &dd);
            }
            q_ray_sphere(o, dd, qv3(0, 0, 0), 1, &t0, &t1, &rel);
            o = qv_add(o, qv_mul(dd, t1));
            ok &= q_refract(dd, qv_norm(o), n_g, &dd);
            last = dd;
            e = NULL;
            for (k = 0; k < rc.n[i]; k++) if (!rec_get(&rc, i, k)->hit) e = rec_get(&rc, i, k);
            if (!ok || !e) { lost++; continue; }
            if (i == 0) cerr = (double)qv_len(qv_sub(qv_norm(qv_of(e->dir)), qv_norm(qv_of(g.d[0]))));
            else oerr = max_d(oerr, (double)qv_len(qv_sub(qv_norm(qv_of(e->dir)), last)));
        }
        row("F3", "(b) glass sphere with an air bubble: centre ray deviation; off-centre against the exact trace", NULL,
            cerr < 1e-15 && oerr < 1e-10 && lost == 0 ? V_PASS : V_FAIL, "< 1e-15; < 1e-10",
            cerr < 1e-15 && oerr < 1e-10 && lost == 0 ? NULL : FLOAT_WHY("directions are float, 6e-8"),
            "%.2g; %.2g (%d lost of %d)", cerr, oerr, lost, n);
        free(g.d);
        rec_free(&rc);
        rt_scene_destroy(s);
        if (g_pov) {
            enum { W = 128 };
            float *img;
            rt_scene *sc;
            int job;
            d.set.background = rt_rgb(0, 0, 1);
            sd_plane(&d, rt_vec(0, 0, 1), 3, sd_mat(&d, m_checker(1, 0, 0, 1, 1, 1, 0.25, 1)));
            sd_cam(&d, rt_vec(0.2, 0.3, -4), rt_vec(0, 0, 0), 40);
            sc = sd_build(&d, NULL);
            img = render(sc, &d, W, W, NULL);
            job = pov_add("f3b", &d, W, W, NULL);
            pov_run();
            if (pov_img(job)) {
                long df = count_diff(img, pov_img(job), W, W, 0.02f);
                row("F3", "POV-Ray, (b) checker through the bubble sphere: pixels differing by > 0.02", "povray",
                    df <= W * W / 1000 ? V_PASS : V_FAIL, "<= 0.1 %", NULL, "%ld of %d", df, W * W);
            } else
                row("F3", "POV-Ray render", "povray", V_FAIL, "an image", NULL, "%s", pov_error(job));
            pov_reset();
            free(img);
            rt_scene_destroy(sc);
        }
        sd_free(&d);
    }
    /* (c) glass and water overlapping by 1e-6: deterministic, and as the exact trace */
    {
        enum { W = 128 };
        sd d;
        rt_scene *sc;
        float *img, *img2;
        static const float pal[2][3] = {{1, 0, 0}, {1, 1, 1}};
        long bad = 0, near_edge = 0;
        int x, y, job = -1, same;
        sd_init(&d);
        d.set.background = rt_rgb(0, 0, 1);
        sd_box(&d, rt_vec(-10, -10, 0), rt_vec(10, 10, (rt_real)(1 + 1e-6)), sd_mat(&d, m_glass(1.5f)));
        sd_box(&d, rt_vec(-10, -10, 1), rt_vec(10, 10, 2), sd_mat(&d, m_glass(1.33f)));
        sd_plane(&d, rt_vec(0, 0, 1), 3, sd_mat(&d, m_checker(1, 0, 0, 1, 1, 1, 0.25, 1)));
        sd_cam(&d, rt_vec(-0.5, 0.4, -3), rt_vec(0, 0, 3), 50);
        sc = sd_build(&d, NULL);
        img = render(sc, &d, W, W, NULL);
        img2 = render(sc, &d, W, W, NULL);
        same = !memcmp(img, img2, (size_t)W * W * 3 * sizeof(float));
        for (y = 0; y < W; y++)
            for (x = 0; x < W; x++) {
                rt_ray ray;
                qv o, dd, n = qv3(0, 0, -1);
                qf zs[4], eta[4], t, cx, cy, fx, fy;
                int k, expect, got;
                zs[0] = 0; zs[1] = 1; zs[2] = (qf)(rt_real)(1 + 1e-6); zs[3] = 2;
                eta[0] = 1 / n_g; eta[1] = n_g / n_w; eta[2] = 1; eta[3] = n_w;
                rt_camera_ray(&d.cam, x + 0.5, y + 0.5, W, W, &ray);
                o = qv_of(ray.org); dd = qv_norm(qv_of(ray.dir));
                for (k = 0; k < 4; k++) {
                    t = (zs[k] - o.z) / dd.z;
                    o = qv_add(o, qv_mul(dd, t));
                    if (eta[k] != 1) q_refract(dd, n, eta[k], &dd);
                }
                t = (3 - o.z) / dd.z;
                o = qv_add(o, qv_mul(dd, t));
                /* checker of scale 0.25 (rt's and POV-Ray's 1e-6 tolerance in pattern space) */
                cx = o.x / (qf)0.25 + (qf)1e-6; cy = o.y / (qf)0.25 + (qf)1e-6;
                fx = cx - (qf)floor((double)cx); fy = cy - (qf)floor((double)cy);
                expect = ((long)floor((double)cx) + (long)floor((double)cy) + (long)floor((double)((qf)3 / (qf)0.25 + (qf)1e-6))) & 1;
                got = px_class(img + 3 * (y * W + x), pal, 2, 0.05f);
                if (fx < (qf)1e-7 || fx > 1 - (qf)1e-7 || fy < (qf)1e-7 || fy > 1 - (qf)1e-7) { near_edge++; continue; }
                if (got != expect) bad++;
            }
        row("F3", "(c) glass and water overlapping by 1e-6: two renders identical; pixels against the exact trace", NULL,
            same && bad == 0 ? V_PASS : V_FAIL, "identical; 0",
            same && bad == 0 ? NULL : FLOAT_WHY("1e-6 is 8 ulps at z = 1: the offset of a hit point steps over the overlap"), "%s; %ld of %d (%ld within 1e-7 of a cell edge)",
            same ? "identical" : "differ", bad, W * W, near_edge);
        if (g_pov) {
            job = pov_add("f3c", &d, W, W, NULL);
            pov_run();
            if (pov_img(job)) {
                long df = count_diff_class(img, pov_img(job), W, W, pal, 2, 0.05f);
                row("F3", "POV-Ray, (c) the 1e-6 overlap: pixels differing from rt", "povray", V_INFO, "mask the overlap",
                    "POV-Ray: MIN_ISECT_DEPTH 1e-4 skips the overlap", "%ld of %d", df, W * W);
            } else
                row("F3", "POV-Ray render", "povray", V_FAIL, "an image", NULL, "%s", pov_error(job));
        }
        free(img); free(img2);
        rt_scene_destroy(sc);
        sd_free(&d);
    }
}
