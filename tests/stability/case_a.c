/* case_a.c - A. Triangles and BVH (A1-A7). Included by stab.c. */

static rt_ray mkray(rt_vec3 o, rt_vec3 d, rt_real tmin, rt_real tmax)
{
    rt_ray r;
    r.org = o; r.dir = d; r.tmin = tmin; r.tmax = tmax;
    return r;
}

static void ctx_of(rt_context *ctx, const rt_scene *s)
{
    rt_render_desc rd;
    memset(&rd, 0, sizeof rd);
    rd.width = rd.height = 1;
    rt_context_init(ctx, s, &rd);
}

/* A scene of n triangles (v: 3 corners each) with one default material; NULL if any was
   rejected (then *rejected, if given, counts them). */
static rt_scene *tri_scene(const rt_vec3 *v, int n, int *rejected)
{
    rt_scene *s;
    rt_material m = rt_material_default();
    int i, mat, bad = 0;
    rt_scene_create(&s, NULL);
    rt_scene_add_material(s, &m, &mat);
    for (i = 0; i < n; i++)
        if (rt_scene_add_triangle(s, v[3 * i], v[3 * i + 1], v[3 * i + 2], mat, 0, NULL) != RT_OK) bad++;
    if (rejected) *rejected = bad;
    rt_scene_commit(s);
    return s;
}

static dv rand_box(rng *r, double h) { return dv3(rng_range(r, -h, h), rng_range(r, -h, h), rng_range(r, -h, h)); }

static double max_d(double a, double b) { return a > b ? a : b; }

static void a1_image(void);

/* ---- A1: two triangles sharing an edge PQ; rays aimed at the edge's interior ---- */
static void case_a1(void)
{
    static const double offs[3] = {0, 1e3, 1e6};
    static const char *names[3] = {"0", "1e3", "1e6"};
    long nconf = sz(100, 10), nray = sz(10000, 10);
    int k;
    for (k = 0; k < 3; k++) {
        rng r;
        long miss = 0, total = 0, folded = 0, excl = 0, both = 0, dropped = 0, conf;
        double tdiff = 0;
        char crit[128];
        dv off = dv3(offs[k], offs[k], offs[k]);
        rng_seed(&r, 0xA1000 + (uint64_t)k);
        for (conf = 0; conf < nconf; conf++) {
            dv P = rand_box(&r, 1), Q = rand_box(&r, 1), R1 = rand_box(&r, 1), u, w, n1, R2;
            rt_vec3 v[6], tri1[3], tri2[3];
            rt_scene *s12, *s1, *s2;
            rt_context c12, c1, c2;
            int bad = 0, b1 = 0, b2 = 0;
            long i;
            double beta;
            u = dv_norm(dv_sub(Q, P));
            w = dv_sub(dv_sub(R1, P), dv_mul(u, dv_dot(dv_sub(R1, P), u)));
            n1 = dv_norm(dv_cross(dv_sub(Q, P), dv_sub(R1, P)));
            beta = rng_range(&r, 0.05, 0.7) * (rng_u(&r) < 0.5 ? -1 : 1);
            /* the third corner on the other side of the edge, out of the first plane */
            R2 = dv_add(dv_add(P, dv_mul(dv_sub(Q, P), rng_range(&r, 0.2, 0.8))),
                        dv_add(dv_mul(w, -rng_range(&r, 0.3, 1.5)), dv_mul(n1, beta * dv_len(w))));
            v[0] = rv(dv_add(P, off)); v[1] = rv(dv_add(Q, off));
            v[2] = rv(dv_add(R1, off)); v[3] = v[0]; v[4] = v[1]; v[5] = rv(dv_add(R2, off));
            tri1[0] = v[0]; tri1[1] = v[1]; tri1[2] = v[2];
            tri2[0] = v[3]; tri2[1] = v[4]; tri2[2] = v[5];
            s12 = tri_scene(v, 2, &bad);
            s1 = tri_scene(tri1, 1, &b1);
            s2 = tri_scene(tri2, 1, &b2);
            if (bad || b1 || b2) {
                dropped++;
                rt_scene_destroy(s12); rt_scene_destroy(s1); rt_scene_destroy(s2);
                continue;
            }
            ctx_of(&c12, s12); ctx_of(&c1, s1); ctx_of(&c2, s2);
            for (i = 0; i < nray; i++) {
                dv O = dv_add(rand_box(&r, 10), off), aim;
                double sp = rng_range(&r, 0.001, 0.999);
                rt_vec3 o, d;
                rt_ray ray;
                rt_hit h, h1, h2;
                double t1, t2, m1[3], m2[3];
                int rh1, rh2, hit1, hit2;
                o = rv(O);
                aim = dv_add(dv_of(v[0]), dv_mul(dv_sub(dv_of(v[1]), dv_of(v[0])), sp));
                d = rv(dv_sub(aim, dv_of(o)));
                /* from this origin, are the two corners on opposite sides of the edge? */
                if (r_orient(o, v[2], v[0], v[1]) == r_orient(o, v[5], v[0], v[1])) { folded++; continue; }
                rh1 = r_ray_tri_shared(o, d, v[0], v[1], v[2], &t1, m1);
                rh2 = r_ray_tri_shared(o, d, v[0], v[1], v[5], &t2, m2);
                /* the ray must cross the union unless it passes within rounding of an
                   outer edge (the shared edge is m[2]) */
                if ((!rh1 && !rh2) || m1[0] < 4 * R_EPS || m1[1] < 4 * R_EPS || m2[0] < 4 * R_EPS ||
                    m2[1] < 4 * R_EPS) { excl++; continue; }
                total++;
                ray = mkray(o, d, 0, R_HUGE);
                if (!rt_intersect(&c12, &ray, &h)) miss++;
                hit1 = rt_intersect(&c1, &ray, &h1);
                hit2 = rt_intersect(&c2, &ray, &h2);
                if (hit1 && hit2) {
                    both++;
                    tdiff = max_d(tdiff, fabs((double)h1.t - (double)h2.t) / max_d(fabs((double)h1.t), fabs((double)h2.t)));
                }
            }
            rt_scene_destroy(s12); rt_scene_destroy(s1); rt_scene_destroy(s2);
        }
        snprintf(crit, sizeof crit, "rays missing both triangles, offset %s", names[k]);
        row("A1", crit, NULL, miss == 0 ? V_PASS : V_FAIL, "0", NULL,
            "%ld of %ld (%ld folded from the origin, %ld at an outer edge, %ld pairs dropped)",
            miss, total, folded, excl, dropped);
        snprintf(crit, sizeof crit, "t agreement where both are hit, offset %s", names[k]);
        if (both == 0)
            row("A1", crit, NULL, V_INFO, "rel. 1e-12", "no ray hit both triangles", "no ray hit both");
        else
            row("A1", crit, NULL, tdiff <= 1e-12 ? V_PASS : V_FAIL, "rel. 1e-12",
                tdiff <= 1e-12 ? NULL : FLOAT_WHY("each t carries float rounding, ~1e-7 relative"),
                    "max %.2g (%ld rays hit both)", tdiff, both);
    }
    a1_image();
}

/* the image of A1: a non-folded pair sharing the edge x = 0, seen along +z by an orthographic
   camera whose centre column lies exactly on the edge; rt and POV-Ray must show no crack */
static void a1_image(void)
{
    enum { W = 101 };
    static const float pal[2][3] = {{1, 0, 0}, {0, 0, 1}};
    sd s;
    rt_scene *sc;
    float *img;
    long crack = 0, pc = 0;
    int y, job, m;
    sd_init(&s);
    s.set.background = rt_rgb(0, 0, 1);
    m = sd_mat(&s, m_flat(1, 0, 0));
    sd_tri(&s, rt_vec(0, -1, 5), rt_vec(0, 1, 5), rt_vec((rt_real)-0.9713, (rt_real)0.1137, (rt_real)4.5), m);
    sd_tri(&s, rt_vec(0, -1, 5), rt_vec(0, 1, 5), rt_vec((rt_real)0.9871, (rt_real)0.3071, (rt_real)5.6), m);
    sd_cam_vec(&s, 1, rt_vec(0, 0, 0), rt_vec(0, 0, 1), rt_vec(1, 0, 0), rt_vec(0, 1, 0));
    sc = sd_build(&s, NULL);
    img = render(sc, &s, W, W, NULL);
    for (y = 0; y < W; y++) crack += px_class(img + 3 * (y * W + W / 2), pal, 2, 0.05f) != 0;
    row("A1", "image: the edge column of a shared-edge pair (rays exactly on the edge), background pixels", NULL,
        crack == 0 ? V_PASS : V_FAIL, "0", NULL, "%ld of %d", crack, W);
    if (g_pov) {
        job = pov_add("a1", &s, W, W, NULL);
        pov_run();
        if (pov_img(job)) {
            for (y = 0; y < W; y++) pc += px_class(pov_img(job) + 3 * (y * W + W / 2), pal, 2, 0.05f) != 0;
            row("A1", "POV-Ray: the edge column, background pixels; pixels differing from rt", "povray",
                pc == 0 && count_diff_class(img, pov_img(job), W, W, pal, 2, 0.05f) == 0 ? V_PASS : V_FAIL, "0; 0", NULL,
                "%ld; %ld", pc, count_diff_class(img, pov_img(job), W, W, pal, 2, 0.05f));
        } else
            row("A1", "POV-Ray render", "povray", V_FAIL, "an image", NULL, "%s", pov_error(job));
    }
    free(img);
    rt_scene_destroy(sc);
    sd_free(&s);
}

/* ---- A2: closed fans around a shared vertex V ---- */
static void case_a2(void)
{
    long nfan = 200, f, miss_exact = 0, miss_grid = 0, n_exact = 0, n_grid = 0, skipped = 0;
#ifdef RT_FLOAT
    double hw = 450 * FLT_EPSILON;        /* the same 450 ulps as 5e-14 in double */
#else
    double hw = 5e-14;
#endif
    rng r;
    rng_seed(&r, 0xA2);
    for (f = 0; f < nfan; f++) {
        dv V = rand_box(&r, 1), D, e1, e2;
        int n = 3 + (int)(rng_next(&r) % 7), i, j, axis = (f % 2) == 0, tries = 0;
        double th[9];
        rt_real pos[3 * 10];
        uint32_t idx[3 * 9];
        rt_mesh_desc md;
        rt_scene *s;
        rt_material m = rt_material_default();
        rt_context ctx;
        rt_scene_info info;
        int mat;
        if (axis) D = dv3(0, 0, -1);
        else { double t[3]; rng_unit_d(&r, t); D = dv3(t[0], t[1], t[2]); }
        dv_basis(D, &e1, &e2);
        /* angles around V with every gap below pi: the fan's projection along D covers a
           neighbourhood of V */
        for (;;) {
            int ok = 1;
            for (i = 0; i < n; i++) th[i] = rng_range(&r, 0, 6.283185307179586);
            for (i = 1; i < n; i++) { double x = th[i]; j = i - 1; while (j >= 0 && th[j] > x) { th[j + 1] = th[j]; j--; } th[j + 1] = x; }
            for (i = 0; i < n; i++) {
                double g = (i + 1 < n ? th[i + 1] : th[0] + 6.283185307179586) - th[i];
                if (g > 0.9 * 3.141592653589793 || g < 0.05) ok = 0;
            }
            if (ok || ++tries > 1000) break;
        }
        pos[0] = (rt_real)V.x; pos[1] = (rt_real)V.y; pos[2] = (rt_real)V.z;
        for (i = 0; i < n; i++) {
            double rho = rng_range(&r, 0.2, 1), hh = rng_range(&r, -0.3, 0.3);
            dv P = dv_add(dv_add(V, dv_mul(dv_add(dv_mul(e1, cos(th[i])), dv_mul(e2, sin(th[i]))), rho)), dv_mul(D, hh));
            pos[3 * (i + 1)] = (rt_real)P.x; pos[3 * (i + 1) + 1] = (rt_real)P.y; pos[3 * (i + 1) + 2] = (rt_real)P.z;
            idx[3 * i] = 0; idx[3 * i + 1] = (uint32_t)(i + 1); idx[3 * i + 2] = (uint32_t)((i + 1) % n + 1);
        }
        rt_scene_create(&s, NULL);
        rt_scene_add_material(s, &m, &mat);
        memset(&md, 0, sizeof md);
        md.positions = pos; md.vertex_count = (size_t)n + 1; md.indices = idx; md.triangle_count = (size_t)n;
        md.material = mat;
        rt_scene_add_mesh(s, &md, NULL);
        rt_scene_commit(s);
        memset(&info, 0, sizeof info);
        rt_scene_get_info(s, &info);
        if (info.rejected) { skipped++; rt_scene_destroy(s); continue; }
        ctx_of(&ctx, s);
        {
            rt_vec3 v0 = rt_vec(pos[0], pos[1], pos[2]);
            for (i = -1; i < 21 * 21; i++) {
                rt_vec3 o, d;
                rt_ray ray;
                rt_hit h;
                int k, refhit = 0;
                if (i < 0) {
                    /* exactly at V: along -z the ray passes V exactly; otherwise as exactly as
                       the origin V - 10 D rounds */
                    o = axis ? rt_vec(v0.x, v0.y, v0.z + 10) : rv(dv_sub(dv_of(v0), dv_mul(D, 10)));
                } else {
                    double a = hw * ((i % 21) - 10) / 10.0, b = hw * ((i / 21) - 10) / 10.0;
                    o = rv(dv_add(dv_sub(dv_of(v0), dv_mul(D, 10)), dv_add(dv_mul(e1, a), dv_mul(e2, b))));
                }
                d = rv(D);
                /* the reference: does the exact ray meet the fan? (it always should) */
                for (k = 0; k < n && !refhit; k++) {
                    double t, mm[3];
                    refhit = r_ray_tri(o, d, v0, rt_vec(pos[3 * (k + 1)], pos[3 * (k + 1) + 1], pos[3 * (k + 1) + 2]),
                                       rt_vec(pos[3 * ((k + 1) % n + 1)], pos[3 * ((k + 1) % n + 1) + 1], pos[3 * ((k + 1) % n + 1) + 2]),
                                       &t, mm);
                }
                if (!refhit) continue;
                ray = mkray(o, d, 0, R_HUGE);
                if (i < 0) { n_exact++; if (!rt_intersect(&ctx, &ray, &h)) miss_exact++; }
                else { n_grid++; if (!rt_intersect(&ctx, &ray, &h)) miss_grid++; }
            }
        }
        rt_scene_destroy(s);
    }
    row("A2", "rays exactly at the shared vertex missing the fan", NULL, miss_exact == 0 ? V_PASS : V_FAIL,
        "0", NULL, "%ld of %ld (%ld fans rejected)", miss_exact, n_exact, skipped);
#ifdef RT_FLOAT
    row("A2", "rays within +-450 ulps (2.7e-5) of the vertex missing the fan", NULL,
        miss_grid == 0 ? V_PASS : V_FAIL, "0", NULL, "%ld of %ld", miss_grid, n_grid);
#else
    row("A2", "rays within +-5e-14 of the vertex missing the fan", NULL, miss_grid == 0 ? V_PASS : V_FAIL,
        "0", NULL, "%ld of %ld", miss_grid, n_grid);
#endif
}

/* ---- A3: a closed icosphere (level 6, shared vertices): no ray escapes ---- */
typedef struct ico { double *v; size_t nv, cv; uint32_t *t; size_t nt; } ico;
static uint32_t ico_vert(ico *m, double x, double y, double z)
{
    double l = sqrt(x * x + y * y + z * z);
    if (m->nv == m->cv) { m->cv = m->cv ? 2 * m->cv : 64; m->v = (double *)realloc(m->v, m->cv * 3 * sizeof(double)); }
    m->v[3 * m->nv] = x / l; m->v[3 * m->nv + 1] = y / l; m->v[3 * m->nv + 2] = z / l;
    return (uint32_t)m->nv++;
}
static void ico_build(ico *m, int level)
{
    static const int f0[20][3] = {{0,11,5},{0,5,1},{0,1,7},{0,7,10},{0,10,11},{1,5,9},{5,11,4},{11,10,2},{10,7,6},{7,1,8},
                                  {3,9,4},{3,4,2},{3,2,6},{3,6,8},{3,8,9},{4,9,5},{2,4,11},{6,2,10},{8,6,7},{9,8,1}};
    double p = (1 + sqrt(5.0)) / 2;
    int i, l;
    memset(m, 0, sizeof *m);
    ico_vert(m, -1, p, 0); ico_vert(m, 1, p, 0); ico_vert(m, -1, -p, 0); ico_vert(m, 1, -p, 0);
    ico_vert(m, 0, -1, p); ico_vert(m, 0, 1, p); ico_vert(m, 0, -1, -p); ico_vert(m, 0, 1, -p);
    ico_vert(m, p, 0, -1); ico_vert(m, p, 0, 1); ico_vert(m, -p, 0, -1); ico_vert(m, -p, 0, 1);
    m->nt = 20;
    m->t = (uint32_t *)malloc(20 * 3 * sizeof(uint32_t));
    for (i = 0; i < 20; i++) { m->t[3 * i] = (uint32_t)f0[i][0]; m->t[3 * i + 1] = (uint32_t)f0[i][1]; m->t[3 * i + 2] = (uint32_t)f0[i][2]; }
    for (l = 0; l < level; l++) {
        /* each edge's midpoint once (open addressing on the vertex pair), so that the
           triangles share their vertices */
        size_t hs = 1, nt = 0, k;
        uint64_t *key;
        uint32_t *val, *t2 = (uint32_t *)malloc(m->nt * 4 * 3 * sizeof(uint32_t));
        while (hs < m->nt * 4) hs <<= 1;
        key = (uint64_t *)calloc(hs, sizeof *key);
        val = (uint32_t *)calloc(hs, sizeof *val);
        for (k = 0; k < m->nt; k++) {
            uint32_t a[3], mid[3];
            int e;
            for (e = 0; e < 3; e++) a[e] = m->t[3 * k + e];
            for (e = 0; e < 3; e++) {
                uint32_t x = a[e], y = a[(e + 1) % 3], lo = x < y ? x : y, hi = x < y ? y : x;
                uint64_t kk = ((uint64_t)lo << 32 | hi) + 1;
                size_t hsh = (size_t)((kk * 0x9e3779b97f4a7c15ull) >> 20) & (hs - 1);
                while (key[hsh] && key[hsh] != kk) hsh = (hsh + 1) & (hs - 1);
                if (!key[hsh]) {
                    key[hsh] = kk;
                    val[hsh] = ico_vert(m, (m->v[3 * x] + m->v[3 * y]) / 2, (m->v[3 * x + 1] + m->v[3 * y + 1]) / 2,
                                        (m->v[3 * x + 2] + m->v[3 * y + 2]) / 2);
                }
                mid[e] = val[hsh];
            }
            t2[3 * nt] = a[0]; t2[3 * nt + 1] = mid[0]; t2[3 * nt + 2] = mid[2]; nt++;
            t2[3 * nt] = a[1]; t2[3 * nt + 1] = mid[1]; t2[3 * nt + 2] = mid[0]; nt++;
            t2[3 * nt] = a[2]; t2[3 * nt + 1] = mid[2]; t2[3 * nt + 2] = mid[1]; nt++;
            t2[3 * nt] = mid[0]; t2[3 * nt + 1] = mid[1]; t2[3 * nt + 2] = mid[2]; nt++;
        }
        free(key); free(val); free(m->t);
        m->t = t2; m->nt = nt;
    }
}

static void case_a3(void)
{
    static const double cs[3] = {0, 1e3, 1e6};
    static const char *names[3] = {"0", "1e3", "1e6"};
    long nray = sz(1000000, 100);
    ico m;
    int k;
    ico_build(&m, 6);
    for (k = 0; k < 3; k++) {
        rt_real *pos = (rt_real *)malloc(m.nv * 3 * sizeof(rt_real));
        rt_scene *s;
        rt_material mat = rt_material_default();
        rt_mesh_desc md;
        rt_context ctx;
        rt_scene_info info;
        rng r;
        long i, esc = 0, miss = 0;
        int mi;
        char crit[128];
        size_t v;
        dv C = dv3(cs[k], cs[k] * 0.5, -cs[k] * 0.25);
        rt_vec3 c = rv(C);
        for (v = 0; v < m.nv; v++) {
            pos[3 * v] = (rt_real)(m.v[3 * v] + C.x);
            pos[3 * v + 1] = (rt_real)(m.v[3 * v + 1] + C.y);
            pos[3 * v + 2] = (rt_real)(m.v[3 * v + 2] + C.z);
        }
        rt_scene_create(&s, NULL);
        rt_scene_add_material(s, &mat, &mi);
        memset(&md, 0, sizeof md);
        md.positions = pos; md.vertex_count = m.nv; md.indices = m.t; md.triangle_count = m.nt; md.material = mi;
        rt_scene_add_mesh(s, &md, NULL);
        rt_scene_commit(s);
        memset(&info, 0, sizeof info);
        rt_scene_get_info(s, &info);
        ctx_of(&ctx, s);
        rng_seed(&r, 0xA3 + (uint64_t)k);
        for (i = 0; i < nray; i++) {
            rt_ray ray = mkray(c, rng_unit(&r), 0, R_HUGE);
            rt_hit h;
            if (!rt_intersect(&ctx, &ray, &h)) esc++;
        }
        for (i = 0; i < nray; i++) {
            double u[3], b[3], l;
            dv o, aim;
            rt_ray ray;
            rt_hit h;
            rng_unit_d(&r, u);
            do { b[0] = rng_range(&r, -1, 1); b[1] = rng_range(&r, -1, 1); b[2] = rng_range(&r, -1, 1); l = b[0] * b[0] + b[1] * b[1] + b[2] * b[2]; } while (l > 1);
            o = dv_add(C, dv3(3 * u[0], 3 * u[1], 3 * u[2]));
            aim = dv_add(C, dv3(0.9 * b[0], 0.9 * b[1], 0.9 * b[2]));
            ray = mkray(rv(o), rv(dv_sub(aim, dv_of(rv(o)))), 0, R_HUGE);
            if (!rt_intersect(&ctx, &ray, &h)) miss++;
        }
        snprintf(crit, sizeof crit, "rays from the centre escaping, centre at %s", names[k]);
        row("A3", crit, NULL, esc == 0 ? V_PASS : V_FAIL, "0",
            esc == 0 ? NULL : FLOAT_WHY("at 1e6 the vertices snap to a 0.0625 grid"),
            "%ld of %ld (%lu triangles, %lu rejected)", esc, nray, (unsigned long)info.triangles,
            (unsigned long)info.rejected);
        snprintf(crit, sizeof crit, "outside rays aimed within 0.9r missing, centre at %s", names[k]);
        row("A3", crit, NULL, miss == 0 ? V_PASS : V_FAIL, "0",
            miss == 0 ? NULL : FLOAT_WHY("at 1e6 the vertices snap to a 0.0625 grid"), "%ld of %ld", miss, nray);
        rt_scene_destroy(s);
        free(pos);
    }
    free(m.v); free(m.t);
}

/* ---- A4: BVH against brute force ---- */
static float round_out(rt_real x, int up)
{
    float f = (float)x;
    if (up && (rt_real)f < x) f = nextafterf(f, HUGE_VALF);
    if (!up && (rt_real)f > x) f = nextafterf(f, -HUGE_VALF);
    return f;
}

/* Compares the closest hit of the BVH scene and of the brute-force scene: the very same t;
   at a tie (a shared edge) either triangle. rt breaks ties in scene order among the
   triangles it tests, but the BVH may skip a box whose entry distance lies above a t that
   rounded below it, so a tie need not come out the same with and without the BVH. */
static int same_hit(int h1, const rt_hit *a, int h2, const rt_hit *b)
{
    if (h1 != h2) return 0;
    if (!h1) return 1;
    return a->t == b->t;
}

static void a4_print(const char *what, long i, const rt_ray *ray, int a, const rt_hit *h1, int c, const rt_hit *h2)
{
    fprintf(stderr, "A4 %s %ld: o %.17g %.17g %.17g d %.17g %.17g %.17g: bvh %d t %.17g obj %d; brute %d t %.17g obj %d\n",
            what, i, (double)ray->org.x, (double)ray->org.y, (double)ray->org.z, (double)ray->dir.x, (double)ray->dir.y,
            (double)ray->dir.z, a, a ? (double)h1->t : 0., a ? h1->object : -1, c, c ? (double)h2->t : 0., c ? h2->object : -1);
}

static void a4_triangles(rng *r, rt_vec3 *v, int n)
{
    int i;
    for (i = 0; i < n; i++) {
        dv c = rand_box(r, 1), a, b, e;
        double s = rng_range(r, 0.01, 0.2), kind = rng_u(r);
        if (kind < 0.3) {
            /* axis-aligned: all corners in one plane x, y or z = const (often on a 1/8 grid,
               so that several triangles and box faces share the plane) */
            int ax = (int)(rng_next(r) % 3), k;
            double pl = rng_u(r) < 0.5 ? floor(vcomp(rv(c), ax) * 8) / 8 : vcomp(rv(c), ax);
            dv p[3];
            for (k = 0; k < 3; k++) {
                p[k] = dv_add(c, rand_box(r, s));
                if (ax == 0) p[k].x = pl; else if (ax == 1) p[k].y = pl; else p[k].z = pl;
                v[3 * i + k] = rv(p[k]);
            }
        } else if (kind < 0.4) {
            /* a sliver: width 1e-9 of its length */
            double u[3], w[3];
            rng_unit_d(r, u); rng_unit_d(r, w);
            a = dv3(u[0] * s, u[1] * s, u[2] * s);
            e = dv3(w[0], w[1], w[2]);
            b = dv_add(dv_mul(a, 0.5), dv_mul(e, s * 1e-9 * rng_range(r, 1, 10)));
            v[3 * i] = rv(dv_sub(c, a)); v[3 * i + 1] = rv(dv_add(c, a)); v[3 * i + 2] = rv(dv_add(c, b));
        } else {
            v[3 * i] = rv(dv_add(c, rand_box(r, s)));
            v[3 * i + 1] = rv(dv_add(c, rand_box(r, s)));
            v[3 * i + 2] = rv(dv_add(c, rand_box(r, s)));
        }
    }
}

static void case_a4(void)
{
    int ntri = 10000, i;
    long nrand = sz(1000000, 50), ngraze = sz(100000, 10), bad_r = 0, bad_g = 0, hits = 0;
    rt_vec3 *v = (rt_vec3 *)malloc((size_t)ntri * 3 * sizeof *v);
    rt_scene *s;
    brute *b = brute_create();
    rt_context ctx;
    rt_scene_info info;
    int rej = 0, brute_ok;
    rng r;
    rng_seed(&r, 0xA4);
    a4_triangles(&r, v, ntri);
    s = tri_scene(v, ntri, &rej);
    for (i = 0; i < ntri; i++) brute_add_triangle(b, v[3 * i], v[3 * i + 1], v[3 * i + 2]);
    brute_ok = brute_commit(b);
    memset(&info, 0, sizeof info);
        rt_scene_get_info(s, &info);
    ctx_of(&ctx, s);
    for (i = 0; i < nrand; i++) {
        rt_ray ray = mkray(rv(rand_box(&r, 2)), rng_unit(&r), 0, R_HUGE);
        rt_hit h1, h2;
        int a = rt_intersect(&ctx, &ray, &h1), c = brute_intersect(b, &ray, &h2);
        hits += a;
        if (!same_hit(a, &h1, c, &h2)) {
            bad_r++;
            if (getenv("STAB_DEBUG")) a4_print("random", i, &ray, a, &h1, c, &h2);
        }
    }
    for (i = 0; i < ngraze; i++) {
        /* origin on a face of a triangle's box (exact, or rounded outward to float as the
           BVH stores it), direction in the face's plane or within 1e-12 of it */
        int t = (int)(rng_next(&r) % (uint64_t)ntri), ax = (int)(rng_next(&r) % 3), up = (int)(rng_next(&r) % 2), k;
        rt_real lo = vcomp(v[3 * t], ax), hi = lo, face, o3[3], d3[3];
        double dd[3], l;
        rt_ray ray;
        rt_hit h1, h2;
        int a, c;
        for (k = 1; k < 3; k++) {
            rt_real x = vcomp(v[3 * t + k], ax);
            if (x < lo) lo = x;
            if (x > hi) hi = x;
        }
        face = up ? hi : lo;
        if (rng_u(&r) < 0.5) face = (rt_real)round_out(face, up);
        for (k = 0; k < 3; k++) o3[k] = (rt_real)rng_range(&r, -1.2, 1.2);
        o3[ax] = face;
        rng_unit_d(&r, dd);
        dd[ax] = 0;
        l = sqrt(dd[0] * dd[0] + dd[1] * dd[1] + dd[2] * dd[2]);
        for (k = 0; k < 3; k++) d3[k] = (rt_real)(dd[k] / l);
        if (rng_u(&r) < 0.5) d3[ax] = (rt_real)(rng_range(&r, -1e-12, 1e-12));
        ray = mkray(rt_vec(o3[0], o3[1], o3[2]), rt_vec(d3[0], d3[1], d3[2]), 0, R_HUGE);
        a = rt_intersect(&ctx, &ray, &h1);
        c = brute_intersect(b, &ray, &h2);
        hits += a;
        if (!same_hit(a, &h1, c, &h2)) {
            bad_g++;
            if (getenv("STAB_DEBUG")) a4_print("grazing", i, &ray, a, &h1, c, &h2);
        }
    }
    row("A4", "random rays: BVH closest hit differing from brute force", NULL,
        bad_r == 0 && brute_ok ? V_PASS : V_FAIL, "0", NULL, "%ld of %ld (%lu triangles, %lu rejected, BVH depth %d)",
        bad_r, nrand, (unsigned long)info.triangles, (unsigned long)info.rejected, info.bvh_depth);
    row("A4", "rays grazing box faces: BVH differing from brute force", NULL,
        bad_g == 0 && brute_ok ? V_PASS : V_FAIL, "0", NULL, "%ld of %ld", bad_g, ngraze);
    rt_scene_destroy(s);
    brute_destroy(b);
    free(v);
    (void)hits;
}

/* ---- A5: axis-parallel rays exactly on slab planes ---- */
typedef struct a5_state { long centre_rays, centre_exact; } a5_state;
static rt_color a5_raygen(rt_context *ctx, double x, double y, void *user)
{
    a5_state *st = (a5_state *)user;
    rt_ray ray;
    rt_path path = ctx->primary;
    if (!rt_camera_ray(ctx->camera, x, y, ctx->width, ctx->height, &ray)) return rt_rgb(0, 0, 0);
    if ((int)x == ctx->width / 2) {
        st->centre_rays++;
        st->centre_exact += ray.org.x == 0 && ray.dir.x == 0 && ray.dir.y == 0 && ray.dir.z == 1;
    }
    return rt_trace(ctx, &ray, &path);
}

static void case_a5(void)
{
    enum { W = 1001, H = 101, N = 8 };
    sd s;
    rt_scene *sc;
    rt_context ctx;
    rt_scene_info info;
    rt_programs prog;
    a5_state st = {0, 0};
    brute *b = brute_create();
    float *img;
    static const float pal[2][3] = {{1, 0, 0}, {0, 0, 1}};
    long quad_px = 0, centre_hit = 0, exp_px = 0, bad = 0, nrays = 0, i;
    int x, y, k, mat, inval;
    rng r;
    sd_init(&s);
    s.set.background = rt_rgb(0, 0, 1);
    mat = sd_mat(&s, m_flat(1, 0, 0));
    /* the quad [-1,1]^2 at z = 5 as 8 x 8 cells of two triangles: cell and BVH box faces on
       every x, y = k/4, including x = 0 */
    for (y = 0; y < N; y++)
        for (x = 0; x < N; x++) {
            rt_real x0 = (rt_real)(-1 + x * 0.25), x1 = (rt_real)(-1 + (x + 1) * 0.25);
            rt_real y0 = (rt_real)(-1 + y * 0.25), y1 = (rt_real)(-1 + (y + 1) * 0.25);
            sd_tri(&s, rt_vec(x0, y0, 5), rt_vec(x1, y0, 5), rt_vec(x1, y1, 5), mat);
            sd_tri(&s, rt_vec(x0, y0, 5), rt_vec(x1, y1, 5), rt_vec(x0, y1, 5), mat);
            brute_add_triangle(b, rt_vec(x0, y0, 5), rt_vec(x1, y0, 5), rt_vec(x1, y1, 5));
            brute_add_triangle(b, rt_vec(x0, y0, 5), rt_vec(x1, y1, 5), rt_vec(x0, y1, 5));
        }
    brute_commit(b);
    /* orthographic along +z: the centre column has o.x == 0 and d == (0,0,1) exactly */
    sd_cam_vec(&s, 1, rt_vec(0, 0, 0), rt_vec(0, 0, 1), rt_vec(2.3, 0, 0), rt_vec(0, (rt_real)(2.3 * H / W), 0));
    sc = sd_build(&s, NULL);
    memset(&info, 0, sizeof info);
    rt_scene_get_info(sc, &info);
    memset(&prog, 0, sizeof prog);
    prog.raygen = a5_raygen;
    prog.user = &st;
    feclearexcept(FE_ALL_EXCEPT);
    img = render(sc, &s, W, H, &prog);
    inval = fetestexcept(FE_INVALID) != 0;
    for (y = 0; y < H; y++)
        for (x = 0; x < W; x++) {
            int c = px_class(img + 3 * ((long)y * W + x), pal, 2, 0.01f);
            double u = (x + 0.5) / W - 0.5, wx = 2.3 * u;
            quad_px += c == 0;
            if (x == W / 2) centre_hit += c == 0;
            exp_px += fabs(wx) <= 1; /* every row lies inside the quad (|y| < 0.12) */
        }
    /* origins exactly on every box min and max, direction exactly +z or in the face plane */
    ctx_of(&ctx, sc);
    rng_seed(&r, 0xA5);
    feclearexcept(FE_ALL_EXCEPT);
    for (k = -N / 2; k <= N / 2; k++)
        for (i = 0; i < sz(2000, 10); i++) {
            rt_real f = (rt_real)(k * 0.25), t = (rt_real)rng_range(&r, -1.1, 1.1);
            rt_vec3 os[4];
            int j;
            os[0] = rt_vec(f, t, 0); os[1] = rt_vec(t, f, 0); os[2] = rt_vec(f, t, 5); os[3] = rt_vec(t, f, 5);
            for (j = 0; j < 4; j++) {
                rt_vec3 d = j < 2 ? rt_vec(0, 0, 1) : (j == 2 ? rt_vec(0, 1, 0) : rt_vec(1, 0, 0));
                rt_ray ray = mkray(j < 2 ? os[j] : rt_vec(os[j].x, os[j].y, 5), d, 0, R_HUGE);
                rt_hit h1, h2;
                int a = rt_intersect(&ctx, &ray, &h1), c = brute_intersect(b, &ray, &h2);
                nrays++;
                if (!same_hit(a, &h1, c, &h2) || (j < 2 && fabs((double)f) < 1 && fabs((double)t) < 1 && !a)) {
                    bad++;
                    if (getenv("STAB_DEBUG"))
                        fprintf(stderr, "A5 o %.9g %.9g %.9g d %g %g %g: bvh %d t %.9g obj %d, brute %d t %.9g obj %d\n",
                                (double)ray.org.x, (double)ray.org.y, (double)ray.org.z, (double)d.x, (double)d.y, (double)d.z,
                                a, a ? (double)h1.t : 0., a ? h1.object : -1, c, c ? (double)h2.t : 0., c ? h2.object : -1);
                }
            }
        }
    inval |= fetestexcept(FE_INVALID) != 0;
    row("A5", "centre column (o.x = 0, d = +z exactly) hit", NULL,
        centre_hit == H && st.centre_exact == H ? V_PASS : V_FAIL, "100 %", NULL,
        "%ld of %d px (%ld rays exact)", centre_hit, H, st.centre_exact);
    row("A5", "quad pixels (1001 x 101, BVH in use)", NULL,
        quad_px == exp_px && (info.features & RT_FEATURE_BVH) ? V_PASS : V_FAIL, "all", NULL,
        "%ld of %ld", quad_px, exp_px);
    row("A5", "rays with origins on box faces differing from brute force", NULL, bad == 0 ? V_PASS : V_FAIL,
        "0", NULL, "%ld of %ld", bad, nrays);
    row("A5", "invalid operation (NaN) raised in traversal (fetestexcept)", NULL, !inval ? V_PASS : V_FAIL,
        "none", NULL, "%s", inval ? "FE_INVALID raised" : "none");
    if (g_pov) {
        int j = pov_add("a5", &s, W, H, NULL);
        pov_run();
        if (pov_img(j)) {
            long pc = 0, d = count_diff_class(img, pov_img(j), W, H, pal, 2, 0.01f);
            for (y = 0; y < H; y++) pc += px_class(pov_img(j) + 3 * ((long)y * W + W / 2), pal, 2, 0.01f) == 0;
            row("A5", "POV-Ray: centre column hit; pixels differing from rt", "povray",
                pc == H && d == 0 ? V_PASS : V_FAIL, "100 %; 0 px", NULL, "%ld of %d; %ld px", pc, H, d);
        } else
            row("A5", "POV-Ray render", "povray", V_FAIL, "an image", NULL, "%s", pov_error(j));
    }
    free(img);
    rt_scene_destroy(sc);
    brute_destroy(b);
    sd_free(&s);
}

/* ---- A6: degenerate triangles ---- */
static void case_a6(void)
{
    /* 0 repeated vertex, 1 collinear, 2 sliver (1e-300 off the line), 3 needle (aspect 1e15),
       4 size 1e-200 at the origin; each placed on its own */
    static const char *names[5] = {"repeated vertex", "collinear", "sliver 1e-300", "needle 1e15", "size 1e-200"};
    dv tv[5][3] = {
        {{0, 0, 0}, {1, 0, 0}, {1, 0, 0}},
        {{0, 0, 0}, {1, 1, 1}, {2, 2, 2}},
        {{0, 0, 0}, {1, 1, 0}, {2, 2, 1e-300}},
        {{0, 0, 0}, {1, 0, 0}, {0.5, 1e-15, 0}},
        {{0, 0, 0}, {1e-200, 0, 0}, {0, 1e-200, 0}}};
    dv shift[5] = {{10, 0, 0}, {20, 0, 0}, {0, 0, 0}, {0, 10, 0}, {0, 0, 0}};
    rt_scene *s;
    rt_material m = rt_material_default();
    rt_context ctx;
    rt_scene_info info;
    rt_result res[5];
    int mat, k, zero_area[5];
    long nray = sz(200000, 100), nan_hits = 0, hits[5] = {0, 0, 0, 0, 0};
    double terr[5] = {0, 0, 0, 0, 0};
    rt_vec3 v[5][3];
    rng r;
    char dropped[256] = "", kept[256] = "";
    rt_scene_create(&s, NULL);
    m.finish.ambient = rt_rgb(1, 1, 1);
    rt_scene_add_material(s, &m, &mat);
    for (k = 0; k < 5; k++) {
        int j;
        qv nq;
        for (j = 0; j < 3; j++) v[k][j] = rv(dv_add(tv[k][j], shift[k]));
        /* exactly zero area after rounding (in float the sliver and the needle become so) */
        nq = qv_cross(qv_sub(qv_of(v[k][1]), qv_of(v[k][0])), qv_sub(qv_of(v[k][2]), qv_of(v[k][0])));
        zero_area[k] = nq.x == 0 && nq.y == 0 && nq.z == 0;
        res[k] = rt_scene_add_triangle(s, v[k][0], v[k][1], v[k][2], mat, 0, NULL);
        strcat(res[k] == RT_OK ? kept : dropped, names[k]);
        strcat(res[k] == RT_OK ? kept : dropped, "; ");
    }
    rt_scene_commit(s);
    memset(&info, 0, sizeof info);
        rt_scene_get_info(s, &info);
    ctx_of(&ctx, s);
    rng_seed(&r, 0xA6);
    for (k = 0; k < 5; k++) {
        long i;
        for (i = 0; i < nray; i++) {
            double b1 = rng_u(&r), b2 = rng_u(&r), u[3];
            dv aim, o;
            rt_vec3 d;
            rt_ray ray;
            rt_hit h;
            if (b1 + b2 > 1) { b1 = 1 - b1; b2 = 1 - b2; }
            aim = dv_add(dv_add(dv_mul(dv_of(v[k][0]), 1 - b1 - b2), dv_mul(dv_of(v[k][1]), b1)), dv_mul(dv_of(v[k][2]), b2));
            rng_unit_d(&r, u);
            o = dv_add(aim, dv3(3 * u[0], 3 * u[1], 3 * u[2]));
            d = rv(dv_sub(aim, dv_of(rv(o))));
            ray = mkray(rv(o), d, 0, R_HUGE);
            if (!rt_intersect(&ctx, &ray, &h)) continue;
            if (!isfinite((double)h.t) || !vfinite(h.p) || !vfinite(h.ng) || !vfinite(h.n) ||
                fabs(vlen(h.ng) - 1) > 1e-3) { nan_hits++; continue; }
            {
                /* which triangle: the one whose reference hit agrees */
                int j;
                for (j = 0; j < 5; j++) {
                    double t, mm[3];
                    if (res[j] != RT_OK) continue;
                    if (r_ray_tri(ray.org, ray.dir, v[j][0], v[j][1], v[j][2], &t, mm) && fabs(((double)h.t - t) / t) < 1e-3) {
                        hits[j]++;
                        if (mm[0] > 4 * R_EPS && mm[1] > 4 * R_EPS && mm[2] > 4 * R_EPS) {
                            qf qt, qm[3];   /* the t error itself in quad */
                            q_ray_tri(qv_of(ray.org), qv_of(ray.dir), qv_of(v[j][0]), qv_of(v[j][1]), qv_of(v[j][2]), &qt, qm);
                            terr[j] = max_d(terr[j], fabs((double)(((qf)h.t - qt) / qt)));
                        }
                        break;
                    }
                }
            }
        }
    }
    {
        int ok = 1, nrej = 0;
        for (k = 0; k < 5; k++) { ok &= !zero_area[k] || res[k] == RT_ERROR_DEGENERATE; nrej += res[k] != RT_OK; }
        ok &= info.rejected == (size_t)nrej;
        row("A6", "exactly zero-area triangles rejected at load (RT_ERROR_DEGENERATE, counted)", NULL,
            ok ? V_PASS : V_FAIL, "all", NULL, "rejected: %s kept: %s", dropped, kept);
    }
    row("A6", "hits with non-finite t, point or normals, or a non-unit normal", NULL,
        nan_hits == 0 ? V_PASS : V_FAIL, "0", NULL, "%ld of %ld rays", nan_hits, 5 * nray);
    for (k = 2; k < 4; k++) {
        char crit[128];
        if (res[k] != RT_OK) continue;
        snprintf(crit, sizeof crit, "%s: relative t error of hits", names[k]);
        row("A6", crit, NULL, terr[k] < 1e-9 ? V_PASS : V_FAIL, "< 1e-9",
            terr[k] < 1e-9 ? NULL : FLOAT_WHY("t is float, ~1e-7 relative"), "max %.2g (%ld hits)", terr[k], hits[k]);
    }
    rt_scene_destroy(s);
    /* image: the degenerate set seen by a camera, rt against POV-Ray (expect nothing) */
    {
        sd s2;
        rt_scene *sc;
        float *img;
        static const float pal[2][3] = {{1, 1, 1}, {0, 0, 0}};
        long vis, nf;
        int j;
        sd_init(&s2);
        j = sd_mat(&s2, m_flat(1, 1, 1));
        for (k = 0; k < 5; k++) sd_tri(&s2, v[k][0], v[k][1], v[k][2], j);
        sd_cam(&s2, rt_vec(5, 3, -20), rt_vec(5, 3, 0), 80);
        sc = sd_build(&s2, NULL);
        img = render(sc, &s2, 256, 256, NULL);
        vis = count_class(img, 256, 256, pal, 2, 0.5f, 0);
        nf = count_nonfinite(img, 256, 256);
        row("A6", "image: NaN pixels; pixels showing a degenerate triangle", NULL, nf == 0 ? V_PASS : V_FAIL,
            "0 NaN", NULL, "%ld NaN; %ld visible", nf, vis);
        if (g_pov) {
            int pj = pov_add("a6", &s2, 256, 256, NULL);
            pov_run();
            if (pov_img(pj)) {
                long d = count_diff_class(img, pov_img(pj), 256, 256, pal, 2, 0.5f);
                row("A6", "POV-Ray: pixels differing from rt", "povray", d == 0 ? V_PASS : V_FAIL, "0", NULL,
                    "%ld px (POV-Ray shows %ld)", d, count_class(pov_img(pj), 256, 256, pal, 2, 0.5f, 0));
            } else
                row("A6", "POV-Ray render", "povray", V_FAIL, "an image", NULL, "%s", pov_error(pj));
        }
        free(img);
        rt_scene_destroy(sc);
        sd_free(&s2);
    }
}

/* ---- A7: in-plane and near-parallel rays on the unit triangle at z = 0 ---- */
static void case_a7(void)
{
    rt_vec3 v[3];
    rt_scene *s;
    rt_context ctx;
    rng r;
    long i, n = sz(100000, 100), inplane_hits = 0, ninplane = 0;
    static const double elev[3] = {1e-8, 1e-12, 1e-15};
    static const char *en[3] = {"1e-8", "1e-12", "1e-15"};
    int k;
    v[0] = rt_vec(0, 0, 0); v[1] = rt_vec(1, 0, 0); v[2] = rt_vec(0, 1, 0);
    s = tri_scene(v, 1, NULL);
    ctx_of(&ctx, s);
    rng_seed(&r, 0xA7);
    for (i = 0; i < n; i++) {
        /* d.z = 0 exactly; o.z = 0 (in the plane) or 1e-3 (parallel above) */
        double ph = rng_range(&r, 0, 6.283185307179586);
        rt_vec3 aim = rt_vec((rt_real)rng_u(&r) * (rt_real)0.5, (rt_real)rng_u(&r) * (rt_real)0.5, 0);
        rt_vec3 d = rt_vec((rt_real)cos(ph), (rt_real)sin(ph), 0);
        rt_vec3 o = rt_vec(aim.x - 2 * d.x, aim.y - 2 * d.y, (i & 1) ? (rt_real)1e-3 : 0);
        rt_ray ray = mkray(o, d, 0, R_HUGE);
        rt_hit h;
        ninplane++;
        inplane_hits += rt_intersect(&ctx, &ray, &h);
    }
    row("A7", "rays with d.z = 0 (in the plane or above it) hitting", NULL, inplane_hits == 0 ? V_PASS : V_FAIL,
        "0", NULL, "%ld of %ld", inplane_hits, ninplane);
    for (k = 0; k < 3; k++) {
        long wrong = 0, excl = 0, both = 0;
        double terr = 0;
        char crit[128];
        for (i = 0; i < n; i++) {
            /* aimed at the interior and a little beyond its edges, at elevation e */
            double ph = rng_range(&r, 0, 6.283185307179586), e = elev[k];
            dv aim = dv3(rng_range(&r, -0.1, 1.1), rng_range(&r, -0.1, 1.1), 0);
            dv d = dv3(cos(e) * cos(ph), cos(e) * sin(ph), -sin(e));
            rt_vec3 rd = rv(d), ro = rv(dv_sub(aim, d));
            rt_ray ray = mkray(ro, rd, 0, R_HUGE);
            rt_hit h;
            qf t, mm[3];
            int ref = q_ray_tri(qv_of(ro), qv_of(rd), qv_of(v[0]), qv_of(v[1]), qv_of(v[2]), &t, mm);
            int got = rt_intersect(&ctx, &ray, &h);
            if (mm[0] < 4 * R_EPS || mm[1] < 4 * R_EPS || mm[2] < 4 * R_EPS) { excl++; continue; }
            if (got != ref) wrong++;
            if (got && ref) { both++; terr = max_d(terr, fabs((double)(((qf)h.t - t) / t))); }
        }
        snprintf(crit, sizeof crit, "elevation %s rad: hit decisions differing from Ref", en[k]);
        if (n == excl)
            row("A7", crit, NULL, V_INFO, "0", "every ray is within 4 ulp of an edge at this precision",
                "0 of 0 (%ld within 4 ulp of an edge)", excl);
        else
            row("A7", crit, NULL, wrong == 0 ? V_PASS : V_FAIL, "0", NULL, "%ld of %ld (%ld within 4 ulp of an edge)",
                wrong, n - excl, excl);
        snprintf(crit, sizeof crit, "elevation %s rad: relative t error", en[k]);
        if (both == 0)
            row("A7", crit, NULL, V_INFO, "< 1e-9", "no decidable hit at this precision", "no hits");
        else
            row("A7", crit, NULL, terr < 1e-9 ? V_PASS : V_FAIL, "< 1e-9",
                terr < 1e-9 ? NULL : FLOAT_WHY("t is float, ~1e-7 relative"), "max %.2g (%ld hits)", terr, both);
    }
    rt_scene_destroy(s);
    /* POV-Ray: an orthographic view at elevation 1e-8 and 1e-12 (POV-Ray misses below 1e-10) */
    if (g_pov) {
        static const float pal[2][3] = {{1, 0, 0}, {0, 0, 1}};
        static const double pe[2] = {1e-8, 1e-12};
        int jobs[2], j;
        sd ss[2];
        float *img[2];
        rt_scene *sc[2];
        for (j = 0; j < 2; j++) {
            double e = pe[j];
            dv d = dv3(0, cos(e), -sin(e)), up = dv3(0, sin(e), cos(e));
            sd_init(&ss[j]);
            ss[j].set.background = rt_rgb(0, 0, 1);
            sd_tri(&ss[j], v[0], v[1], v[2], sd_mat(&ss[j], m_flat(1, 0, 0)));
            /* 201 x 201 px over x in [-0.1, 1.1] and an elevation band holding the triangle */
            sd_cam_vec(&ss[j], 1, rv(dv_sub(dv3(0.5, 0.5, 0), dv_mul(d, 2))), rv(d), rt_vec(1.2, 0, 0),
                       rv(dv_mul(up, 1.2 * sin(e))));
            sc[j] = sd_build(&ss[j], NULL);
            img[j] = render(sc[j], &ss[j], 201, 201, NULL);
            jobs[j] = pov_add(j ? "a7b" : "a7a", &ss[j], 201, 201, NULL);
        }
        pov_run();
        for (j = 0; j < 2; j++) {
            const float *p = pov_img(jobs[j]);
            if (p) {
                long d = count_diff_class(img[j], p, 201, 201, pal, 2, 0.01f);
                long rc = count_class(img[j], 201, 201, pal, 2, 0.01f, 0), pc = count_class(p, 201, 201, pal, 2, 0.01f, 0);
                if (j == 0)
                    row("A7", "POV-Ray, elevation 1e-8: pixels differing from rt", "povray",
                        d <= 201 ? V_PASS : V_FAIL, "<= 1 px per row", NULL, "%ld px (rt %ld, POV-Ray %ld triangle px)", d, rc, pc);
                else
                    row("A7", "POV-Ray, elevation 1e-12 (|n.d| < 1e-10: POV-Ray misses)", "povray", V_INFO,
                        "rt's count", NULL, "POV-Ray %ld triangle px, rt %ld", pc, rc);
            } else
                row("A7", "POV-Ray render", "povray", V_FAIL, "an image", NULL, "%s", pov_error(jobs[j]));
            free(img[j]);
            rt_scene_destroy(sc[j]);
            sd_free(&ss[j]);
        }
    }
}
