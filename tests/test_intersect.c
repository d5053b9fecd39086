/* Each primitive's intersection through rt_intersect(), against closed-form answers and
   the long-double references of ref.h: t, p (and its error bound perr), ng, n, u, v,
   object, material and prim. */
#include "rt.h"
#include "check.h"
#include "ref.h"

#include <stdlib.h>
#include <string.h>

/* Relative accuracy asked of t, p and the normals at unit scale: about 5000 ulps in double,
   room for any sound formula (the extreme scales are test_numeric.c's); 1e-5 in float
   (RT_FLOAT), about 170 ulps. */
#ifdef RT_FLOAT
#define T_REL 1e-5
#define N_TOL 1e-5
#else
#define T_REL 1e-12
#define N_TOL 1e-12
#endif

static int add_material(rt_scene *s, float r, float g, float b)
{
    rt_material m = rt_material_default();
    int id = -1;
    m.pigment.color[0] = rt_rgbft_rgb(r, g, b);
    CHECK_INT(rt_scene_add_material(s, &m, &id), RT_OK);
    return id;
}

static int intersect(const rt_scene *s, rt_vec3 o, rt_vec3 d, rt_real tmin, rt_real tmax, rt_hit *h)
{
    rt_context ctx;
    rt_ray ray = make_ray(o, d, tmin, tmax);
    make_context(&ctx, s);
    memset(h, 0, sizeof *h);
    return rt_intersect(&ctx, &ray, h);
}

static double vlen(rt_vec3 a) { return sqrt((double)a.x * a.x + (double)a.y * a.y + (double)a.z * a.z); }

/* hit->p against the exact hit point. Across the surface it must lie within the error
   bound perr (projected on the unit normal n, as an offset along the normal uses it);
   along the surface it may slide by the rounding of the barycentrics or angles, which
   perr does not claim to cover. */
#define CHECK_POINT(h, exact, n) check_point_(h, exact, n, __FILE__, __LINE__)
static void check_point_(const rt_hit *h, ldvec exact, ldvec n, const char *file, int line)
{
    double scale = (double)(fabsl(exact.x) + fabsl(exact.y) + fabsl(exact.z));
    ldvec e = ld_sub(ldv(h->p), exact);
    double across = (double)fabsl(ld_dot(e, n));
    double bound = (double)((ld)h->perr * (fabsl(n.x) + fabsl(n.y) + fabsl(n.z))) + 1e-18 * scale;
    CHECK_AT(file, line, h->perr >= 0);
    CHECK_NEAR_AT(file, line, across, 0, bound);
    CHECK_NEAR_AT(file, line, (double)ld_len(e), 0, 100 * T_REL * scale);
    /* a bound that is not much of one would make rt_offset_origin useless */
    CHECK_AT(file, line, (double)h->perr <= 1e3 * T_REL * (scale + 1e-300));
}

static void test_sphere_analytic(void)
{
    rt_scene *s = NULL;
    rt_hit h;
    int mat;
    CHECK_INT(rt_scene_create(&s, NULL), RT_OK);
    mat = add_material(s, 1, 1, 1);
    CHECK_INT(rt_scene_add_sphere(s, rt_vec(0, 0, 0), 1, mat, 0, NULL), RT_OK);
    CHECK_INT(rt_scene_commit(s), RT_OK);

    /* head-on from outside: near root */
    CHECK(intersect(s, rt_vec(0, 0, -5), rt_vec(0, 0, 1), 0, TEST_TMAX, &h));
    CHECK_REL(h.t, 4.0, T_REL, 0);
    CHECK_NEAR(h.p.z, -1.0, T_REL);
    CHECK_NEAR(h.p.x, 0.0, T_REL);
    CHECK_NEAR(h.ng.z, -1.0, N_TOL);
    CHECK_NEAR(h.n.z, -1.0, N_TOL);
    CHECK_INT(h.object, 0);
    CHECK_INT(h.material, mat);

    /* from inside (both roots are reported, as POV-Ray does): the far root, normal outward */
    CHECK(intersect(s, rt_vec(0, 0, 0), rt_vec(1, 0, 0), 0, TEST_TMAX, &h));
    CHECK_REL(h.t, 1.0, T_REL, 0);
    CHECK_NEAR(h.ng.x, 1.0, N_TOL);

    /* tmin past the near root gives the far one; tmax short of the near root gives none */
    CHECK(intersect(s, rt_vec(0, 0, -5), rt_vec(0, 0, 1), (rt_real)4.5, TEST_TMAX, &h));
    CHECK_REL(h.t, 6.0, T_REL, 0);
    CHECK_NEAR(h.ng.z, 1.0, N_TOL);
    CHECK(!intersect(s, rt_vec(0, 0, -5), rt_vec(0, 0, 1), 0, (rt_real)3.9, &h));
    CHECK(!intersect(s, rt_vec(0, 0, -5), rt_vec(0, 0, 1), (rt_real)6.1, TEST_TMAX, &h));

    /* behind the origin and beside the sphere */
    CHECK(!intersect(s, rt_vec(0, 0, -5), rt_vec(0, 0, -1), 0, TEST_TMAX, &h));
    CHECK(!intersect(s, rt_vec(0, (rt_real)1.001, -5), rt_vec(0, 0, 1), 0, TEST_TMAX, &h));
    /* just inside the silhouette: t = 5 - sqrt(1 - y^2) */
    CHECK(intersect(s, rt_vec(0, (rt_real)0.999, -5), rt_vec(0, 0, 1), 0, TEST_TMAX, &h));
    CHECK_REL(h.t, 5.0 - sqrt(1.0 - (double)(rt_real)0.999 * (double)(rt_real)0.999), 1e3 * T_REL, 0);
    rt_scene_destroy(s);
}

static void test_sphere_random(void)
{
    rt_scene *s = NULL;
    rt_hit h;
    test_rng rng;
    int i, mat, bad_t = 0, bad_n = 0, missed = 0;
    double worst = 0;
    rt_vec3 c = rt_vec((rt_real)1.25, (rt_real)-2.5, (rt_real)3.75);
    rt_real r = (rt_real)2.3;
    rng.s = 11;
    CHECK_INT(rt_scene_create(&s, NULL), RT_OK);
    mat = add_material(s, 1, 1, 1);
    CHECK_INT(rt_scene_add_sphere(s, c, r, mat, 0, NULL), RT_OK);
    CHECK_INT(rt_scene_commit(s), RT_OK);
    for (i = 0; i < 2000; i++) {
        /* from outside, through a point well inside the silhouette */
        rt_vec3 o = v_add(c, rng_dir_len(&rng, 1.5 * r, 6 * r));
        rt_vec3 aim = v_add(c, rng_dir_len(&rng, 0, 0.9 * r));
        rt_vec3 d = v_norm(v_sub(aim, o));
        ld t0 = 0, t1 = 0, g = 0;
        int hit;
        if (i % 4 == 3) o = v_add(c, rng_dir_len(&rng, 0, 0.9 * r));
        hit = ref_sphere(o, d, c, r, &t0, &t1, &g);
        CHECK(hit && t1 > 0);
        if (!intersect(s, o, d, 0, TEST_TMAX, &h)) { missed++; continue; }
        {
            ld t = t0 > 0 ? t0 : t1;
            ldvec p = ld_at(ldv(o), ldv(d), t);
            ldvec n = ld_mul(ld_sub(p, ldv(c)), 1.0L / (ld)r);
            double e = (double)(fabsl((ld)h.t - t) / t);
            if (e > worst) worst = e;
            if (e > T_REL) bad_t++;
            if (fabsl((ld)h.ng.x - n.x) > N_TOL * 10 || fabsl((ld)h.ng.y - n.y) > N_TOL * 10 ||
                fabsl((ld)h.ng.z - n.z) > N_TOL * 10)
                bad_n++;
            if (i < 200) {
                check_case("ray %d", i);
                CHECK_POINT(&h, p, n);
            }
        }
    }
    check_case(NULL);
    CHECK_INT(missed, 0);
    CHECK_INT(bad_t, 0);
    CHECK_INT(bad_n, 0);
    printf("sphere: worst relative t error %.3g over 2000 rays\n", worst);
    rt_scene_destroy(s);
}

static void test_plane(void)
{
    rt_scene *s = NULL;
    rt_hit h;
    test_rng rng;
    int i, mat, bad = 0;
    rt_vec3 nrm = rt_vec(1, 2, -2); /* |n| = 3 */
    rng.s = 12;
    CHECK_INT(rt_scene_create(&s, NULL), RT_OK);
    mat = add_material(s, 1, 1, 1);
    /* POV-Ray's d is not divided by |normal|: plane{<0,2,0>,1} is y = 1 */
    CHECK_INT(rt_scene_add_plane(s, rt_vec(0, 2, 0), 1, mat, 0, NULL), RT_OK);
    CHECK_INT(rt_scene_commit(s), RT_OK);
    CHECK(intersect(s, rt_vec(0, 5, 0), rt_vec(0, -1, 0), 0, TEST_TMAX, &h));
    CHECK_REL(h.t, 4.0, T_REL, 0);
    CHECK_NEAR(h.p.y, 1.0, T_REL);
    CHECK_NEAR(h.ng.y, 1.0, N_TOL);
    CHECK_NEAR(h.n.y, 1.0, N_TOL);
    CHECK_INT(h.object, 0);
    /* seen from both sides; ng keeps the plane's own orientation */
    CHECK(intersect(s, rt_vec(3, -3, 2), rt_vec(0, 1, 0), 0, TEST_TMAX, &h));
    CHECK_REL(h.t, 4.0, T_REL, 0);
    CHECK_NEAR(h.ng.y, 1.0, N_TOL);
    /* parallel, and pointing away */
    CHECK(!intersect(s, rt_vec(0, 5, 0), rt_vec(1, 0, 0), 0, TEST_TMAX, &h));
    CHECK(!intersect(s, rt_vec(0, 5, 0), rt_vec(0, 1, 0), 0, TEST_TMAX, &h));
    rt_scene_destroy(s);

    /* an oblique plane against the reference */
    CHECK_INT(rt_scene_create(&s, NULL), RT_OK);
    mat = add_material(s, 1, 1, 1);
    CHECK_INT(rt_scene_add_plane(s, nrm, 3, mat, 0, NULL), RT_OK);
    CHECK_INT(rt_scene_commit(s), RT_OK);
    for (i = 0; i < 1000; i++) {
        rt_vec3 o = rng_cube(&rng, -20, 20);
        rt_vec3 d = rng_dir(&rng);
        ld t = 0;
        int want = ref_plane(o, d, nrm, 3, &t) && t > 0;
        int got = intersect(s, o, d, 0, TEST_TMAX, &h);
        ld cosang = fabsl(ld_dot(ld_norm(ldv(nrm)), ldv(d)));
        /* t carries the rounding of the origin's distance to the plane: about
           eps * (|o| + 3) / cos in absolute terms */
        ld tol = T_REL * (fabsl(t) + 40) / cosang;
        if (cosang < 1e-3L || fabsl(t) < tol) continue; /* near-parallel, or starting on it */
        if (got != want) { bad++; printf("  plane ray %d: rt %s, reference t %.17Lg\n", i, got ? "hit" : "missed", t); continue; }
        if (!got) continue;
        if (fabsl((ld)h.t - t) > tol) { bad++; printf("  plane ray %d: t %.17g, reference %.17Lg\n", i, (double)h.t, t); }
        if (fabs(h.ng.x - 1.0 / 3) > N_TOL || fabs(h.ng.y - 2.0 / 3) > N_TOL || fabs(h.ng.z + 2.0 / 3) > N_TOL)
            bad++;
        if (i < 100) {
            check_case("ray %d", i);
            CHECK_POINT(&h, ld_at(ldv(o), ldv(d), t), ld_norm(ldv(nrm)));
        }
    }
    check_case(NULL);
    CHECK_INT(bad, 0);
    rt_scene_destroy(s);
}

static void test_triangle(void)
{
    rt_scene *s = NULL;
    rt_hit h, h2;
    test_rng rng;
    int i, mat, bad = 0, checked = 0;
    rt_vec3 a = rt_vec(0, 0, 0), b = rt_vec(1, 0, 0), c = rt_vec(0, 1, 0);
    rng.s = 13;
    CHECK_INT(rt_scene_create(&s, NULL), RT_OK);
    mat = add_material(s, 1, 1, 1);
    CHECK_INT(rt_scene_add_triangle(s, a, b, c, mat, 0, NULL), RT_OK);
    CHECK_INT(rt_scene_commit(s), RT_OK);
    CHECK(intersect(s, rt_vec((rt_real)0.25, (rt_real)0.5, -1), rt_vec(0, 0, 1), 0, TEST_TMAX, &h));
    CHECK_REL(h.t, 1.0, T_REL, 0);
    CHECK_NEAR(h.u, 0.25, T_REL);
    CHECK_NEAR(h.v, 0.5, T_REL);
    CHECK_NEAR(h.p.x, 0.25, T_REL);
    CHECK_NEAR(h.p.y, 0.5, T_REL);
    CHECK_NEAR(h.p.z, 0.0, T_REL);
    CHECK_NEAR(fabs(h.ng.z), 1.0, N_TOL);
    /* flat: the shading normal is the geometric one */
    CHECK_NEAR(h.n.z, h.ng.z, N_TOL);
    CHECK_INT(h.object, 0);
    CHECK_INT(h.material, mat);
    /* two-sided, and ng does not turn with the ray */
    CHECK(intersect(s, rt_vec((rt_real)0.25, (rt_real)0.5, 1), rt_vec(0, 0, -1), 0, TEST_TMAX, &h2));
    CHECK_REL(h2.t, 1.0, T_REL, 0);
    CHECK_NEAR(h2.ng.z, h.ng.z, N_TOL);
    /* outside each edge */
    CHECK(!intersect(s, rt_vec((rt_real)0.6, (rt_real)0.6, -1), rt_vec(0, 0, 1), 0, TEST_TMAX, &h));
    CHECK(!intersect(s, rt_vec((rt_real)-0.01, (rt_real)0.5, -1), rt_vec(0, 0, 1), 0, TEST_TMAX, &h));
    CHECK(!intersect(s, rt_vec((rt_real)0.5, (rt_real)-0.01, -1), rt_vec(0, 0, 1), 0, TEST_TMAX, &h));
    /* POV-Ray's edges are inclusive: a ray exactly on an edge or a vertex hits */
    CHECK(intersect(s, rt_vec((rt_real)0.5, 0, -1), rt_vec(0, 0, 1), 0, TEST_TMAX, &h));
    CHECK(intersect(s, rt_vec((rt_real)0.5, (rt_real)0.5, -1), rt_vec(0, 0, 1), 0, TEST_TMAX, &h));
    CHECK(intersect(s, rt_vec(0, 0, -1), rt_vec(0, 0, 1), 0, TEST_TMAX, &h));
    /* in the plane of the triangle: no hit */
    CHECK(!intersect(s, rt_vec(-1, (rt_real)0.25, 0), rt_vec(1, 0, 0), 0, TEST_TMAX, &h));
    rt_scene_destroy(s);

    /* random triangles and rays against the reference */
    for (i = 0; i < 300; i++) {
        rt_vec3 p0 = rng_cube(&rng, -3, 3);
        rt_vec3 p1 = rng_cube(&rng, -3, 3);
        rt_vec3 p2 = rng_cube(&rng, -3, 3);
        ldvec ng = ref_triangle_normal(p0, p1, p2);
        int k;
        CHECK_INT(rt_scene_create(&s, NULL), RT_OK);
        mat = add_material(s, 1, 1, 1);
        if (!CHECK_INT(rt_scene_add_triangle(s, p0, p1, p2, mat, 0, NULL), RT_OK)) { rt_scene_destroy(s); continue; }
        CHECK_INT(rt_scene_commit(s), RT_OK);
        for (k = 0; k < 20; k++) {
            /* aim at a random barycentric point, sometimes outside */
            double bu = rng_range(&rng, -0.3, 1.1), bv = rng_range(&rng, -0.3, 1.1);
            rt_vec3 aim = v_add(p0, v_add(v_mul(v_sub(p1, p0), (rt_real)bu), v_mul(v_sub(p2, p0), (rt_real)bv)));
            rt_vec3 o = v_add(aim, rng_dir_len(&rng, 0.5, 10));
            rt_vec3 d = v_norm(v_sub(aim, o));
            ld t, u, v, m;
            int want = ref_triangle(o, d, p0, p1, p2, &t, &u, &v, &m);
            int got = intersect(s, o, d, 0, TEST_TMAX, &h);
            ld cosang = fabsl(ld_dot(ng, ldv(d)));
            if (!want || fabsl(m) < 1e-6L || cosang < 1e-3L) continue; /* ill-conditioned */
            want = m > 0 && t > 0;
            checked++;
            if (got != want) { bad++; continue; }
            if (!got) continue;
            if (fabsl((ld)h.t - t) > T_REL * 10 * t) bad++;
            if (fabsl((ld)h.u - u) > T_REL * 100 || fabsl((ld)h.v - v) > T_REL * 100) bad++;
            if (fabsl(fabsl(ld_dot(ldv(h.ng), ng)) - 1) > N_TOL * 10) bad++;
            if (k < 3) {
                check_case("triangle %d, ray %d", i, k);
                CHECK_POINT(&h, ld_at(ldv(o), ldv(d), t), ng);
            }
        }
        check_case(NULL);
        rt_scene_destroy(s);
    }
    CHECK(checked > 3000);
    CHECK_INT(bad, 0);
}

/* normalize(w0 n0 + w1 n1 + w2 n2) with the vertex normals normalised first */
static ldvec smooth_normal(const rt_vec3 n[3], ld u, ld v)
{
    ldvec m = ld_add(ld_add(ld_mul(ld_norm(ldv(n[0])), 1 - u - v), ld_mul(ld_norm(ldv(n[1])), u)),
                     ld_mul(ld_norm(ldv(n[2])), v));
    return ld_norm(m);
}

static void test_smooth_triangle(void)
{
    rt_scene *s = NULL;
    rt_hit h, h2;
    rt_scene_info info;
    int mat, i;
    rt_vec3 p[3], n[3], bad[3];
    p[0] = rt_vec(0, 0, 0); p[1] = rt_vec(2, 0, 0); p[2] = rt_vec(0, 2, 0);
    /* unnormalised on purpose: rt must normalise them */
    n[0] = rt_vec(0, 0, -3); n[1] = rt_vec(1, 0, -1); n[2] = rt_vec(0, (rt_real)0.5, -2);
    /* one normal on the other side of the face plane: POV-Ray drops the triangle */
    bad[0] = n[0]; bad[1] = rt_vec(1, 0, (rt_real)0.2); bad[2] = n[2];
    CHECK_INT(rt_scene_create(&s, NULL), RT_OK);
    mat = add_material(s, 1, 1, 1);
    CHECK_INT(rt_scene_add_smooth_triangle(s, p, n, mat, 0, NULL), RT_OK);
    CHECK_INT(rt_scene_add_smooth_triangle(s, p, bad, mat, 0, NULL), RT_ERROR_DEGENERATE);
    CHECK_INT(rt_scene_commit(s), RT_OK);
    memset(&info, 0, sizeof info);
    CHECK_INT(rt_scene_get_info(s, &info), RT_OK);
    CHECK_INT(info.rejected, 1);
    CHECK_INT(info.triangles, 1);
    for (i = 0; i < 5; i++) {
        static const double uv[5][2] = { { 0.1, 0.1 }, { 0.5, 0.25 }, { 0.2, 0.7 }, { 0.01, 0.98 }, { 0.33, 0.33 } };
        rt_vec3 o = rt_vec((rt_real)(2 * uv[i][0]), (rt_real)(2 * uv[i][1]), -2);
        ldvec want = smooth_normal(n, (ld)uv[i][0], (ld)uv[i][1]);
        check_case("u %g v %g", uv[i][0], uv[i][1]);
        CHECK(intersect(s, o, rt_vec(0, 0, 1), 0, TEST_TMAX, &h));
        CHECK_NEAR(h.u, uv[i][0], 10 * T_REL);
        CHECK_NEAR(h.v, uv[i][1], 10 * T_REL);
        CHECK_NEAR(fabs(h.ng.z), 1.0, N_TOL);
        CHECK_NEAR(h.n.x, want.x, 10 * N_TOL);
        CHECK_NEAR(h.n.y, want.y, 10 * N_TOL);
        CHECK_NEAR(h.n.z, want.z, 10 * N_TOL);
        CHECK_NEAR(vlen(h.n), 1.0, 10 * N_TOL);
        /* the shading normal belongs to the surface, not to the ray */
        o.z = 2;
        CHECK(intersect(s, o, rt_vec(0, 0, -1), 0, TEST_TMAX, &h2));
        CHECK_NEAR(h2.n.x, want.x, 10 * N_TOL);
        CHECK_NEAR(h2.n.z, want.z, 10 * N_TOL);
    }
    check_case(NULL);
    rt_scene_destroy(s);
}

/* a unit cube [0,1]^3 as 12 triangles, with a degenerate triangle spliced in as number 5 */
static const rt_real cube_v[8 * 3] = { 0, 0, 0, 1, 0, 0, 1, 1, 0, 0, 1, 0, 0, 0, 1, 1, 0, 1, 1, 1, 1, 0, 1, 1 };
static const uint32_t cube_i[13 * 3] = {
    0, 2, 1, 0, 3, 2, /* z = 0 */
    4, 5, 6, 4, 6, 7, /* z = 1 */
    0, 1, 5,          /* y = 0 */
    1, 1, 2,          /* degenerate: repeated index */
    0, 5, 4,          /* y = 0 */
    3, 7, 6, 3, 6, 2, /* y = 1 */
    0, 4, 7, 0, 7, 3, /* x = 0 */
    1, 2, 6, 1, 6, 5  /* x = 1 */
};

static void test_mesh(void)
{
    rt_scene *s = NULL;
    rt_mesh_desc md;
    rt_scene_info info;
    rt_hit h;
    test_rng rng;
    int mat, mat2, obj = -1, i, bad_prim = 0, bad_uv = 0, bad_t = 0, hits = 0;
    rt_real normals[8 * 3];
    rng.s = 14;
    for (i = 0; i < 8; i++) { /* radial vertex normals, as for a rounded box */
        normals[3 * i + 0] = cube_v[3 * i + 0] - (rt_real)0.5;
        normals[3 * i + 1] = cube_v[3 * i + 1] - (rt_real)0.5;
        normals[3 * i + 2] = cube_v[3 * i + 2] - (rt_real)0.5;
    }
    CHECK_INT(rt_scene_create(&s, NULL), RT_OK);
    mat = add_material(s, 1, 0, 0);
    mat2 = add_material(s, 0, 1, 0);
    /* objects are numbered in the order they are added */
    CHECK_INT(rt_scene_add_sphere(s, rt_vec(10, 0, 0), 1, mat, 0, NULL), RT_OK);
    CHECK_INT(rt_scene_add_plane(s, rt_vec(0, 1, 0), -10, mat, 0, NULL), RT_OK);
    CHECK_INT(rt_scene_add_triangle(s, rt_vec(-10, 0, 0), rt_vec(-9, 0, 0), rt_vec(-10, 1, 0), mat, 0, NULL), RT_OK);
    memset(&md, 0, sizeof md);
    md.positions = cube_v;
    md.vertex_count = 8;
    md.indices = cube_i;
    md.triangle_count = 13;
    md.material = mat2;
    CHECK_INT(rt_scene_add_mesh(s, &md, &obj), RT_OK);
    CHECK_INT(obj, 3);
    CHECK_INT(rt_scene_commit(s), RT_OK);
    memset(&info, 0, sizeof info);
    CHECK_INT(rt_scene_get_info(s, &info), RT_OK);
    CHECK_INT(info.spheres, 1);
    CHECK_INT(info.planes, 1);
    CHECK_INT(info.triangles, 1 + 12);
    CHECK_INT(info.objects, 4);
    CHECK_INT(info.rejected, 1);
    CHECK_INT(info.materials, 2);

    CHECK(intersect(s, rt_vec(10, 0, -5), rt_vec(0, 0, 1), 0, TEST_TMAX, &h));
    CHECK_INT(h.object, 0);
    CHECK_INT(h.material, mat);
    CHECK(intersect(s, rt_vec(50, 0, 0), rt_vec(0, -1, 0), 0, TEST_TMAX, &h));
    CHECK_INT(h.object, 1);
    CHECK(intersect(s, rt_vec((rt_real)-9.75, (rt_real)0.25, -1), rt_vec(0, 0, 1), 0, TEST_TMAX, &h));
    CHECK_INT(h.object, 2);

    /* rays at the cube from every side; the reference finds the nearest of its 12 faces */
    for (i = 0; i < 3000; i++) {
        rt_vec3 aim = rng_cube(&rng, 0.02, 0.98);
        rt_vec3 dir = rng_dir(&rng);
        rt_vec3 o = v_sub(aim, v_mul(dir, 4));
        ld best = 1e30L, bu = 0, bv = 0, bm = 0;
        int k, bestk = -1;
        /* keep the rays away from the sphere, the triangle and the plane */
        if (o.y < -5) continue;
        for (k = 0; k < 13; k++) {
            rt_vec3 q0, q1, q2;
            ld t, u, v, m;
            const uint32_t *ix = cube_i + 3 * k;
            q0 = rt_vec(cube_v[3 * ix[0]], cube_v[3 * ix[0] + 1], cube_v[3 * ix[0] + 2]);
            q1 = rt_vec(cube_v[3 * ix[1]], cube_v[3 * ix[1] + 1], cube_v[3 * ix[1] + 2]);
            q2 = rt_vec(cube_v[3 * ix[2]], cube_v[3 * ix[2] + 1], cube_v[3 * ix[2] + 2]);
            if (k == 5) continue;
            if (ref_triangle(o, dir, q0, q1, q2, &t, &u, &v, &m) && m >= 0 && t > 0 && t < best) {
                best = t; bestk = k; bu = u; bv = v; bm = m;
            }
        }
        if (bestk < 0 || bm < 1e-9L) continue; /* on a cube edge: either face is right */
        if (!intersect(s, o, dir, 0, TEST_TMAX, &h)) { bad_prim++; continue; }
        hits++;
        if (h.object != 3 || h.prim != (uint32_t)bestk) bad_prim++;
        if (fabsl((ld)h.u - bu) > 1e3 * T_REL || fabsl((ld)h.v - bv) > 1e3 * T_REL) bad_uv++;
        if (fabsl((ld)h.t - best) > T_REL * best) bad_t++;
        if (h.material != mat2) bad_prim++;
    }
    CHECK(hits > 2000);
    CHECK_INT(bad_prim, 0);
    CHECK_INT(bad_uv, 0);
    CHECK_INT(bad_t, 0);
    rt_scene_destroy(s);

    /* with vertex normals: n interpolates the (normalised) vertex normals */
    md.normals = normals;
    CHECK_INT(rt_scene_create(&s, NULL), RT_OK);
    mat = add_material(s, 1, 1, 1);
    md.material = mat;
    CHECK_INT(rt_scene_add_mesh(s, &md, &obj), RT_OK);
    CHECK_INT(obj, 0);
    CHECK_INT(rt_scene_commit(s), RT_OK);
    {
        rt_vec3 vn[3];
        ldvec want;
        /* the face z = 0, triangle 0 = (0, 2, 1): aim at u = 0.2 (of v2), v = 0.3 (of v1) */
        rt_vec3 P = rt_vec((rt_real)(0.2 * 1 + 0.3 * 1), (rt_real)(0.2 * 1), -1);
        vn[0] = rt_vec(normals[0], normals[1], normals[2]);
        vn[1] = rt_vec(normals[6], normals[7], normals[8]);
        vn[2] = rt_vec(normals[3], normals[4], normals[5]);
        want = smooth_normal(vn, (ld)0.2, (ld)0.3);
        CHECK(intersect(s, P, rt_vec(0, 0, 1), 0, TEST_TMAX, &h));
        CHECK_INT(h.prim, 0);
        CHECK_NEAR(h.u, 0.2, 10 * T_REL);
        CHECK_NEAR(h.v, 0.3, 10 * T_REL);
        CHECK_NEAR(h.n.x, want.x, 10 * N_TOL);
        CHECK_NEAR(h.n.y, want.y, 10 * N_TOL);
        CHECK_NEAR(h.n.z, want.z, 10 * N_TOL);
        CHECK_NEAR(fabs(h.ng.z), 1.0, N_TOL);
    }
    rt_scene_destroy(s);
}

/* The ids the add functions return: objects numbered 0, 1, ... in the order they were
   added, whatever their kind, and the very ids a hit (and so the record program and the ray
   tree) reports; a failed add returns -1 and uses no id. Lights and materials have their own
   numbering. */
static int last_hit_object;
static void record_object(rt_context *ctx, const rt_ray_record *rec, void *user)
{
    (void)ctx; (void)user;
    if (rec->type == RT_RAY_PRIMARY) last_hit_object = rec->hit ? rec->hit->object : -1;
}

static void test_ids(void)
{
    static const rt_real quad_v[4 * 3] = { 10, -1, 5, 12, -1, 5, 12, 1, 5, 10, 1, 5 };
    static const uint32_t quad_i[2 * 3] = { 0, 1, 2, 0, 2, 3 };
    rt_scene *s;
    rt_mesh_desc md;
    rt_light light = rt_light_default();
    rt_render_desc rd;
    rt_context ctx;
    rt_vec3 sp[3], sn[3];
    rt_hit h;
    int mat, id, i, ids[5];
    /* where a ray along +z (the plane's: down at 45 degrees) meets each object first, and
       the object's id */
    static const struct { rt_real x, y; int id; } aim[] = {
        { 0, 0, 0 }, { 0, 40, 1 }, { 5, 0, 2 }, { -5, 0, 3 }, { 11, 0, 4 }, { -11, 0, 5 },
    };
    CHECK_INT(rt_scene_create(&s, NULL), RT_OK);
    if (!s) return;
    mat = add_material(s, 1, 1, 1);
    CHECK_INT(mat, 0);
    CHECK_INT(add_material(s, 1, 0, 0), 1);
    id = 7;
    CHECK_INT(rt_scene_add_material(s, NULL, &id), RT_ERROR_INVALID_ARGUMENT);
    CHECK_INT(id, -1);

    CHECK_INT(rt_scene_add_sphere(s, rt_vec(0, 0, 5), 1, mat, 0, &ids[0]), RT_OK);
    /* the plane y = 30, seen only by a ray above it */
    CHECK_INT(rt_scene_add_plane(s, rt_vec(0, 1, 0), 30, mat, 0, &ids[1]), RT_OK);
    CHECK_INT(rt_scene_add_triangle(s, rt_vec(4, -1, 5), rt_vec(6, -1, 5), rt_vec(5, 1, 5), mat, 0,
                                    &ids[2]), RT_OK);
    /* rejected: they take no id */
    id = 7;
    CHECK_INT(rt_scene_add_sphere(s, rt_vec(0, 0, 0), -1, mat, 0, &id), RT_ERROR_DEGENERATE);
    CHECK_INT(id, -1);
    id = 7;
    CHECK_INT(rt_scene_add_triangle(s, rt_vec(0, 0, 0), rt_vec(1, 1, 1), rt_vec(2, 2, 2), mat, 0, &id),
              RT_ERROR_DEGENERATE);
    CHECK_INT(id, -1);
    id = 7;
    CHECK_INT(rt_scene_add_plane(s, rt_vec(0, 0, 0), 1, mat, 0, &id), RT_ERROR_DEGENERATE);
    CHECK_INT(id, -1);
    sp[0] = rt_vec(-6, -1, 5); sp[1] = rt_vec(-4, -1, 5); sp[2] = rt_vec(-5, 1, 5);
    for (i = 0; i < 3; i++) sn[i] = rt_vec(0, 0, -1);
    CHECK_INT(rt_scene_add_smooth_triangle(s, sp, sn, mat, 0, &ids[3]), RT_OK);
    memset(&md, 0, sizeof md);
    md.positions = quad_v; md.vertex_count = 4; md.indices = quad_i; md.triangle_count = 2;
    md.material = mat;
    CHECK_INT(rt_scene_add_mesh(s, &md, &ids[4]), RT_OK);
    /* NULL: no id wanted, yet the object still takes the next one */
    CHECK_INT(rt_scene_add_sphere(s, rt_vec(-11, 0, 5), 1, mat, 0, NULL), RT_OK);
    for (i = 0; i < 5; i++) CHECK_INT(ids[i], i);

    light.position = rt_vec(0, 10, -10);
    CHECK_INT(rt_scene_add_light(s, &light, &id), RT_OK);
    CHECK_INT(id, 0);
    CHECK_INT(rt_scene_add_light(s, &light, &id), RT_OK);
    CHECK_INT(id, 1);
    light.position.x = (rt_real)NAN;
    id = 7;
    CHECK_INT(rt_scene_add_light(s, &light, &id), RT_ERROR_INVALID_ARGUMENT);
    CHECK_INT(id, -1);
    CHECK_INT(rt_scene_commit(s), RT_OK);

    memset(&rd, 0, sizeof rd);
    rd.width = rd.height = 1;
    rd.programs.record = record_object;
    rt_context_init(&ctx, s, &rd);
    for (i = 0; i < (int)(sizeof aim / sizeof aim[0]); i++) {
        rt_vec3 o = rt_vec(aim[i].x, aim[i].y, -10);
        rt_ray ray = make_ray(o, rt_vec(0, 0, 1), 0, TEST_TMAX);
        rt_path path;
        if (aim[i].id == 1) ray.dir = rt_vec(0, -(rt_real)sqrt(0.5), (rt_real)sqrt(0.5));
        CHECK(intersect(s, ray.org, ray.dir, 0, TEST_TMAX, &h));
        CHECK_INT(h.object, aim[i].id);
        memset(&path, 0, sizeof path);
        path.weight = 1;
        path.type = RT_RAY_PRIMARY;
        last_hit_object = -2;
        rt_trace(&ctx, &ray, &path);
        CHECK_INT(last_hit_object, aim[i].id);
    }
    rt_scene_destroy(s);
}

/* rt_settings.sphere_tangent_tolerance: 0 keeps every ray that meets a sphere, even one that
   only touches it; POV-Ray's 1e-10 drops rays whose squared half chord is at most that (in
   units of the direction's length), and no other. Rays along z at height y past a unit sphere. */
static void test_sphere_tangent(void)
{
    rt_scene *s;
    rt_settings g = rt_settings_default();
    rt_material m = rt_material_default();
    rt_hit h;
    int mat, k;
    /* squared half chords 0 (touching), 0.5e-10, 4e-10 and 0.25 */
    const double y[] = {1, sqrt(1 - 0.5e-10), sqrt(1 - 4e-10), sqrt(0.75)};
    const int exact[] = {1, 1, 1, 1}, pov[] = {0, 0, 1, 1};
    CHECK_INT(rt_scene_create(&s, NULL), RT_OK);
    CHECK_INT(rt_scene_add_material(s, &m, &mat), RT_OK);
    CHECK_INT(rt_scene_add_sphere(s, rt_vec(0, 0, 0), 1, mat, 0, NULL), RT_OK);
    CHECK_INT(rt_scene_commit(s), RT_OK);
    for (k = 0; k < 4; k++) {
        check_case("exact, y = %.17g", y[k]);
        CHECK_INT(intersect(s, rt_vec(0, (rt_real)y[k], -5), rt_vec(0, 0, 1), 0, TEST_TMAX, &h), exact[k]);
    }
    g.sphere_tangent_tolerance = 1e-10;
    CHECK_INT(rt_scene_set_settings(s, &g), RT_OK);
    for (k = 0; k < 4; k++) {
#ifdef RT_FLOAT
        if (k == 1 || k == 2) continue;   /* float cannot place rays 1e-10 apart in half chord */
#endif
        check_case("tolerance 1e-10, y = %.17g", y[k]);
        CHECK_INT(intersect(s, rt_vec(0, (rt_real)y[k], -5), rt_vec(0, 0, 1), 0, TEST_TMAX, &h), pov[k]);
        /* the direction's length does not matter */
        CHECK_INT(intersect(s, rt_vec(0, (rt_real)y[k], -5), rt_vec(0, 0, 7), 0, TEST_TMAX, &h), pov[k]);
    }
    check_case(NULL);
    g.sphere_tangent_tolerance = -1;
    CHECK_INT(rt_scene_set_settings(s, &g), RT_ERROR_INVALID_ARGUMENT);
    rt_scene_destroy(s);
}

/* rt_settings.min_depth: a traced ray sees nothing nearer than that (POV-Ray's 1e-4); 0 sees
   a sphere 5e-5 to 9e-5 ahead of the ray, 1e-4 the one behind it. rt_intersect() keeps the
   ray's own tmin. */
static void test_min_depth(void)
{
    rt_scene *s;
    rt_settings g = rt_settings_default();
    rt_material m = rt_material_default();
    rt_render_desc rd;
    rt_context ctx;
    rt_hit h;
    int mat, near_id, far_id;
    const double depth[] = {0, 1e-4};
    const int *want[2];
    int k;
    CHECK_INT(rt_scene_create(&s, NULL), RT_OK);
    CHECK_INT(rt_scene_add_material(s, &m, &mat), RT_OK);
    CHECK_INT(rt_scene_add_sphere(s, rt_vec(0, 0, (rt_real)7e-5), (rt_real)2e-5, mat, 0, &near_id), RT_OK);
    CHECK_INT(rt_scene_add_sphere(s, rt_vec(0, 0, 10), 1, mat, 0, &far_id), RT_OK);
    want[0] = &near_id; want[1] = &far_id;
    for (k = 0; k < 2; k++) {
        rt_ray ray = make_ray(rt_vec(0, 0, 0), rt_vec(0, 0, 1), 0, TEST_TMAX);
        rt_path path;
        check_case("min_depth %g", depth[k]);
        g.min_depth = depth[k];
        CHECK_INT(rt_scene_set_settings(s, &g), RT_OK);
        CHECK_INT(rt_scene_commit(s), RT_OK);
        memset(&rd, 0, sizeof rd);
        rd.width = rd.height = 1;
        rd.programs.record = record_object;
        rt_context_init(&ctx, s, &rd);
        memset(&path, 0, sizeof path);
        path.weight = 1;
        path.type = RT_RAY_PRIMARY;
        last_hit_object = -2;
        rt_trace(&ctx, &ray, &path);
        CHECK_INT(last_hit_object, *want[k]);
        CHECK(intersect(s, ray.org, ray.dir, 0, TEST_TMAX, &h));
        CHECK_INT(h.object, near_id);
    }
    check_case(NULL);
    g.min_depth = -1;
    CHECK_INT(rt_scene_set_settings(s, &g), RT_ERROR_INVALID_ARGUMENT);
    g.min_depth = (double)INFINITY;
    CHECK_INT(rt_scene_set_settings(s, &g), RT_ERROR_INVALID_ARGUMENT);
    rt_scene_destroy(s);
}

/* rt_settings.plane_points_on_ray: a plane's hit point is o + t d, off the plane by its
   rounding but within perr of it; 0 puts it onto the plane. */
static void test_plane_points_on_ray(void)
{
    rt_scene *s;
    rt_settings g = rt_settings_default();
    int mat, k, i, off[2] = {0, 0};
    CHECK_INT(rt_scene_create(&s, NULL), RT_OK);
    mat = add_material(s, 1, 1, 1);
    CHECK_INT(rt_scene_add_plane(s, rt_vec(0, 1, 0), 0, mat, 0, NULL), RT_OK);
    for (k = 0; k < 2; k++) {
        check_case("plane_points_on_ray %d", k);
        g.plane_points_on_ray = k;
        CHECK_INT(rt_scene_set_settings(s, &g), RT_OK);
        CHECK_INT(rt_scene_commit(s), RT_OK);
        for (i = 0; i < 200; i++) {
            rt_vec3 o = rt_vec((rt_real)50, (rt_real)55, (rt_real)-75);
            rt_vec3 d = rt_vec((rt_real)(-0.5 + 0.0037 * i), (rt_real)-0.6, (rt_real)(0.7 - 0.0021 * i));
            rt_real l = (rt_real)vlen(d);
            rt_hit h;
            rt_vec3 q;
            d = rt_vec(d.x / l, d.y / l, d.z / l);
            CHECK(intersect(s, o, d, 0, TEST_TMAX, &h));
            q = rt_vec(o.x + h.t * d.x, o.y + h.t * d.y, o.z + h.t * d.z);
            CHECK(fabs((double)h.p.x - q.x) <= (double)h.perr && fabs((double)h.p.z - q.z) <= (double)h.perr);
            CHECK(fabs((double)h.p.y) <= (double)h.perr);
            if (h.p.y != 0) off[k]++;
        }
    }
    check_case(NULL);
    CHECK(off[1] > 0);
    CHECK_INT(off[0], 0);
    rt_scene_destroy(s);
}

/* rt_material.inside: the material of a hit met from behind its normal (the interpolated one
   of a smooth triangle); a material named before it is added is refused. */
static void test_inside_material(void)
{
    rt_scene *s;
    rt_material m = rt_material_default();
    rt_hit h;
    rt_vec3 p[3], n[3];
    int inner, outer, plain;
    CHECK_INT(rt_scene_create(&s, NULL), RT_OK);
    CHECK_INT(rt_scene_add_material(s, &m, &plain), RT_OK);
    CHECK_INT(rt_scene_add_material(s, &m, &inner), RT_OK);
    m.inside = 3;
    CHECK_INT(rt_scene_add_material(s, &m, &outer), RT_ERROR_INVALID_ARGUMENT);
    m.inside = -1;
    CHECK_INT(rt_scene_add_material(s, &m, &outer), RT_ERROR_INVALID_ARGUMENT);
    m.inside = 1 + inner;
    CHECK_INT(rt_scene_add_material(s, &m, &outer), RT_OK);
    CHECK_INT(rt_scene_add_sphere(s, rt_vec(0, 0, 0), 1, outer, 0, NULL), RT_OK);
    CHECK_INT(rt_scene_add_plane(s, rt_vec(0, 1, 0), -5, outer, 0, NULL), RT_OK);
    p[0] = rt_vec(5, -1, 0); p[1] = rt_vec(6, 1, 0); p[2] = rt_vec(7, -1, 0);
    n[0] = n[1] = n[2] = rt_vec(0, 0, -1);   /* against the face normal (+z) */
    CHECK_INT(rt_scene_add_smooth_triangle(s, p, n, outer, 0, NULL), RT_OK);
    CHECK_INT(rt_scene_add_sphere(s, rt_vec(0, 3, 0), 1, plain, 0, NULL), RT_OK);
    CHECK_INT(rt_scene_commit(s), RT_OK);
    CHECK(intersect(s, rt_vec(0, 0, -5), rt_vec(0, 0, 1), 0, TEST_TMAX, &h));
    CHECK_INT(h.material, outer);
    CHECK(intersect(s, rt_vec(0, 0, 0), rt_vec(0, 0, 1), 0, TEST_TMAX, &h));   /* from inside */
    CHECK_INT(h.material, inner);
    CHECK(intersect(s, rt_vec(0, 0, -1.5), rt_vec(0, -1, 0), 0, TEST_TMAX, &h));
    CHECK_INT(h.material, outer);
    CHECK(intersect(s, rt_vec(0, -9, -1.5), rt_vec(0, 1, 0), 0, TEST_TMAX, &h));  /* the plane's back */
    CHECK_INT(h.material, inner);
    CHECK(intersect(s, rt_vec(6, 0, -5), rt_vec(0, 0, 1), 0, TEST_TMAX, &h));
    CHECK_INT(h.material, outer);
    CHECK(intersect(s, rt_vec(6, 0, 5), rt_vec(0, 0, -1), 0, TEST_TMAX, &h));
    CHECK_INT(h.material, inner);
    CHECK(intersect(s, rt_vec(0, 3, 0), rt_vec(0, 0, 1), 0, TEST_TMAX, &h));   /* no inside: its own */
    CHECK_INT(h.material, plain);
    rt_scene_destroy(s);
}

int main(int argc, char **argv)
{
    check_init(argc, argv);
    RUN(test_sphere_analytic);
    RUN(test_sphere_random);
    RUN(test_plane);
    RUN(test_triangle);
    RUN(test_smooth_triangle);
    RUN(test_mesh);
    RUN(test_ids);
    RUN(test_sphere_tangent);
    RUN(test_min_depth);
    RUN(test_plane_points_on_ray);
    RUN(test_inside_material);
    return check_summary("intersect");
}
