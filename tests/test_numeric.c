/* Numerical sanity at the ends of the range: tiny, huge and far spheres against a
   long-double reference; no self-intersection from rt_offset_origin() at scales 1e-6 to 1e6
   (and no shadow acne in renders); axis-parallel rays with -0.0 components through a BVH,
   starting on its slab planes; watertight shared edges. */
#include "rt.h"
#include "check.h"
#include "ref.h"

#include <stdlib.h>
#include <string.h>

/* The t error allowed against the reference: T_REL relative to t, and R_REL relative to
   the radius over the cosine of incidence (a root's error grows as 1/cos towards the
   silhouette). Double: 1e-9 and 1e-6. The second is the one that tells a sound sphere test
   from the textbook quadratic b^2 - 4ac: for a sphere 1e6 radii away that cancels to an
   error of about 1e-4 radii (a robust form stays near 1e-10), while its error relative to
   t stays small because t is large. Float: 1e-5 and 1e-3, and the distances in units of
   the radius stop at 1e3, as float cannot resolve a unit sphere 1e6 away (its ulp there is
   0.06); the textbook form errs by some 1e-2 radii at 1e3. */
#ifdef RT_FLOAT
#define T_REL 1e-5
#define R_REL 1e-3
#define FAR 1e3
#define TINY_FAR 1e-3
#define CHORD_REL 1e-4
#define EXACT_T 1e-6
#else
#define T_REL 1e-9
#define R_REL 1e-6
#define FAR 1e6
#define TINY_FAR 1.0
#define CHORD_REL 1e-9
#define EXACT_T 1e-12
#endif

static rt_scene *scene_begin(int *mat)
{
    rt_scene *s = NULL;
    rt_material m = rt_material_default();
    m.pigment.color[0] = rt_rgbft_rgb(0.8f, 0.8f, 0.8f);
    CHECK_INT(rt_scene_create(&s, NULL), RT_OK);
    CHECK_INT(rt_scene_add_material(s, &m, mat), RT_OK);
    return s;
}

/* rays from distance dist (from the centre) through points within 0.9 r of the centre,
   and (one in four) between 0.9 r and 0.999 r, near the silhouette */
static void sphere_accuracy(const char *name, rt_vec3 c, rt_real r, double dist)
{
    int mat, i, missed = 0, bad = 0;
    double worst = 0, worst_r = 0;
    rt_scene *s = scene_begin(&mat);
    rt_context ctx;
    test_rng rng;
    rng.s = 31;
    CHECK_INT(rt_scene_add_sphere(s, c, r, mat, 0, NULL), RT_OK);
    CHECK_INT(rt_scene_commit(s), RT_OK);
    make_context(&ctx, s);
    for (i = 0; i < 2000; i++) {
        rt_vec3 o = v_add(c, rng_dir_len(&rng, dist, 1.5 * dist));
        double off = (i % 4 == 3) ? rng_range(&rng, 0.9, 0.999) : rng_range(&rng, 0, 0.9);
        rt_vec3 aim, d;
        rt_ray ray;
        rt_hit h;
        ld t0 = 0, t1 = 0, g = 0;
        /* the aim point off the centre, across the line of sight */
        ldvec los = ld_norm(ld_sub(ldv(c), ldv(o))), side = ld_norm(ld_cross(los, ldv(rng_dir(&rng))));
        aim = v_add(c, rt_vec((rt_real)(side.x * r * off), (rt_real)(side.y * r * off), (rt_real)(side.z * r * off)));
        d = v_norm(v_sub(aim, o));
        ray = make_ray(o, d, 0, TEST_TMAX);
        if (!ref_sphere(o, d, c, r, &t0, &t1, &g) || g < 1e-3L) continue; /* rounding of aim */
        if (!rt_intersect(&ctx, &ray, &h)) { missed++; continue; }
        {
            double e = (double)(fabsl((ld)h.t - t0) / t0), er = (double)(fabsl((ld)h.t - t0) / (ld)r * sqrtl(g));
            if (e > worst) worst = e;
            if (er > worst_r) worst_r = er;
            if (e > T_REL || er > R_REL) bad++;
        }
    }
    printf("%s: worst t error %.3g relative to t, %.3g relative to the radius (times cos)\n", name, worst, worst_r);
    CHECK_INT(missed, 0);
    CHECK_INT(bad, 0);
    rt_scene_destroy(s);
}

static void spheres(void)
{
    sphere_accuracy("sphere r=1e-6 seen from 1e-5", rt_vec(0, 0, 0), (rt_real)1e-6, 1e-5);
    sphere_accuracy("sphere r=1e-6 seen from afar", rt_vec(0, 0, 0), (rt_real)1e-6, TINY_FAR);
    sphere_accuracy("sphere r=1e6", rt_vec(0, 0, 0), (rt_real)1e6, 3e6);
    sphere_accuracy("unit sphere far away", rt_vec(0, 0, 0), 1, FAR);
    sphere_accuracy("unit sphere far from the origin", rt_vec((rt_real)FAR, (rt_real)-FAR, (rt_real)FAR), 1, 10);
}

/* ---- self-intersection ---- */

/* Random hits on one convex primitive at scale sc; from each, rt_offset_origin() towards a
   direction on the ray's side must see nothing (a convex primitive cannot shadow itself),
   and towards the other side must see nothing for a flat one, or the far side of the
   sphere (not the near side again). */
static void offsets(int kind, double sc, double shift)
{
    int mat, i, self_hits = 0, wrong_far = 0, tested = 0;
    rt_scene *s = scene_begin(&mat);
    rt_context ctx;
    test_rng rng;
    rt_vec3 c = rt_vec((rt_real)shift, (rt_real)(0.5 * shift), (rt_real)(-0.25 * shift));
    rng.s = 41 + (uint64_t)kind;
    if (kind == 0) CHECK_INT(rt_scene_add_sphere(s, c, (rt_real)sc, mat, 0, NULL), RT_OK);
    if (kind == 1)
        CHECK_INT(rt_scene_add_triangle(s, v_add(c, rt_vec((rt_real)(-sc), (rt_real)(-0.3 * sc), (rt_real)(0.2 * sc))),
                                        v_add(c, rt_vec((rt_real)(1.3 * sc), (rt_real)(-0.9 * sc), (rt_real)(-0.4 * sc))),
                                        v_add(c, rt_vec((rt_real)(0.1 * sc), (rt_real)(1.1 * sc), (rt_real)(0.7 * sc))), mat, 0, NULL), RT_OK);
    if (kind == 2) CHECK_INT(rt_scene_add_plane(s, rt_vec((rt_real)0.3, 1, (rt_real)-0.45), (rt_real)(0.7 * shift), mat, 0, NULL), RT_OK);
    CHECK_INT(rt_scene_commit(s), RT_OK);
    make_context(&ctx, s);
    for (i = 0; i < 4000; i++) {
        rt_vec3 aim = v_add(c, rng_dir_len(&rng, 0, 0.5 * sc));
        rt_vec3 o = v_add(aim, rng_dir_len(&rng, 2 * sc, 6 * sc));
        rt_vec3 d = v_norm(v_sub(aim, o)), l, ng;
        rt_ray ray = make_ray(o, d, 0, TEST_TMAX), sray;
        rt_hit h, h2;
        rt_real side;
        int k;
        if (!rt_intersect(&ctx, &ray, &h)) continue;
        ng = h.ng;
        side = v_dot(d, ng) < 0 ? 1 : -1; /* the ray's side of the surface */
        for (k = 0; k < 2; k++) {
            /* a direction on the wanted side, down to half a degree from the surface */
            rt_real want = k == 0 ? side : -side, cs;
            do {
                l = rng_dir(&rng);
                cs = v_dot(l, ng) * want;
            } while (cs < (rt_real)0.01);
            sray = make_ray(rt_offset_origin(&h, l), l, 0, TEST_TMAX);
            tested++;
            if (k == 0 || kind != 0 || side < 0) {
                /* into the open: nothing to hit */
                if (rt_intersect(&ctx, &sray, &h2)) self_hits++;
                if (rt_occluded(&ctx, &sray)) self_hits++;
            } else {
                /* into the sphere: out through the far side, a chord 2 r cos away; an
                   offset e of the origin changes it by about e / cos */
                double tol = CHORD_REL * (sc + fabs((double)c.x) + fabs((double)c.y) + fabs((double)c.z)) / (double)cs;
                if (!rt_intersect(&ctx, &sray, &h2) || fabs((double)h2.t - 2 * sc * (double)cs) > tol) wrong_far++;
            }
        }
    }
    printf("offsets (%s, scale %g, shift %g): %d spawned rays, %d self-hits, %d wrong exits\n",
           kind == 0 ? "sphere" : kind == 1 ? "triangle" : "plane", sc, shift, tested, self_hits, wrong_far);
    CHECK(tested > 2000);
    CHECK_INT(self_hits, 0);
    CHECK_INT(wrong_far, 0);
    rt_scene_destroy(s);
}

/* Shadow acne in renders: a lone sphere and a flat tessellated square, lit; convex or
   flat, nothing can shadow them, so a shadow-casting light must give the same image as a
   shadowless one (which only skips the shadow rays; without highlights the two are the
   same light). */
static void render_acne(double sc)
{
    enum { IW = 40, IH = 30, G = 6 };
    int pass, mat, i, j, acne = 0, lit = 0;
    float *fb[2];
    rt_real pos[3 * (G + 1) * (G + 1)];
    uint32_t idx[6 * G * G];
    rt_mesh_desc md;
    for (j = 0; j <= G; j++)
        for (i = 0; i <= G; i++) {
            /* the square in the tilted plane z = 0.2 x + 0.3 y + 2, at x < 0 */
            double x = -2.2 + 1.8 * i / G, y = -0.9 + 1.8 * j / G;
            pos[3 * (j * (G + 1) + i)] = (rt_real)(sc * x);
            pos[3 * (j * (G + 1) + i) + 1] = (rt_real)(sc * y);
            pos[3 * (j * (G + 1) + i) + 2] = (rt_real)(sc * (0.2 * x + 0.3 * y + 2));
        }
    for (j = 0; j < G; j++)
        for (i = 0; i < G; i++) {
            uint32_t a = (uint32_t)(j * (G + 1) + i), *t = idx + 6 * (j * G + i);
            t[0] = a; t[1] = a + 1; t[2] = a + G + 2;
            t[3] = a; t[4] = a + G + 2; t[5] = a + G + 1;
        }
    memset(&md, 0, sizeof md);
    md.positions = pos;
    md.vertex_count = (G + 1) * (G + 1);
    md.indices = idx;
    md.triangle_count = 2 * G * G;
    for (pass = 0; pass < 2; pass++) {
        rt_scene *s = scene_begin(&mat);
        check_case("pass %d", pass);
        rt_light l = rt_light_default();
        rt_camera_desc cd;
        rt_camera cam;
        rt_render_desc rd;
        int obj;
        md.material = mat;
        CHECK_INT(rt_scene_add_mesh(s, &md, &obj), RT_OK);
        CHECK_INT(rt_scene_add_sphere(s, rt_vec((rt_real)(1.2 * sc), 0, (rt_real)(2 * sc)), (rt_real)sc, mat, 0, NULL), RT_OK);
        /* in front, so that the sphere cannot shadow the square */
        l.position = rt_vec((rt_real)(-1 * sc), (rt_real)(2 * sc), (rt_real)(-6 * sc));
        l.shadowless = pass;
        CHECK_INT(rt_scene_add_light(s, &l, NULL), RT_OK);
        CHECK_INT(rt_scene_commit(s), RT_OK);
        memset(&cd, 0, sizeof cd);
        cd.location = rt_vec(0, 0, (rt_real)(-3 * sc));
        cd.look_at = rt_vec(0, 0, (rt_real)(2 * sc));
        cd.has_look_at = 1;
        cd.right = rt_vec((rt_real)(4.0 / 3), 0, 0);
        CHECK_INT(rt_camera_init(&cam, &cd), RT_OK);
        fb[pass] = (float *)malloc(sizeof(float) * 3 * IW * IH);
        memset(&rd, 0, sizeof rd);
        rd.width = IW;
        rd.height = IH;
        rd.camera = &cam;
        rd.framebuffer = fb[pass];
        CHECK_INT(rt_render(s, &rd), RT_OK);
        rt_scene_destroy(s);
    }
    check_case(NULL);
    for (i = 0; i < IW * IH; i++) {
        if (fb[0][3 * i] != fb[1][3 * i] || fb[0][3 * i + 1] != fb[1][3 * i + 1] || fb[0][3 * i + 2] != fb[1][3 * i + 2]) acne++;
        if (fb[1][3 * i] > 0.2f) lit++;
    }
    printf("acne (scale %g): %d of %d pixels differ from the shadowless render, %d lit\n", sc, acne, IW * IH, lit);
    CHECK_INT(acne, 0);
    CHECK(lit > IW * IH / 8);
    free(fb[0]);
    free(fb[1]);
}

/* ---- axis-parallel rays and -0.0 ---- */

/* (row, across, depth) -> (x, y, z) for one of the six assignments of the axes */
static rt_vec3 perm_vec(int perm, rt_real row, rt_real across, rt_real depth)
{
    static const int axes[6][3] = { { 0, 1, 2 }, { 0, 2, 1 }, { 1, 0, 2 }, { 1, 2, 0 }, { 2, 0, 1 }, { 2, 1, 0 } };
    rt_real v[3];
    v[axes[perm][0]] = row;
    v[axes[perm][1]] = across;
    v[axes[perm][2]] = depth;
    return rt_vec(v[0], v[1], v[2]);
}

/* A row of 64 unit squares (two triangles each) at alternating depths: square i covers
   row in [i, i+1], across in [0, 1], at depth 3 + 2 (i % 2). Rays along the depth axis with
   the row coordinate exactly an integer lie on slab planes of the BVH's boxes, where
   (b - o) / d is 0 * inf = NaN for the zero direction components; the across coordinate
   is on the squares' bottom or top edge or inside. Every assignment of the three axes is
   tried, so that the NaN turns up in each position of the slab loop. Edges are inclusive
   (POV-Ray), so the ray at row k hits the nearer of squares k-1 and k. */
static void axis_parallel_row(int perm)
{
    int mat, i, bad = 0, k;
    rt_scene *s = scene_begin(&mat);
    check_case("axes %d", perm);
    rt_context ctx;
    rt_scene_info info;
    for (i = 0; i < 64; i++) {
        rt_real z = (rt_real)(3 + 2 * (i % 2)), x0 = (rt_real)i, x1 = (rt_real)(i + 1);
        CHECK_INT(rt_scene_add_triangle(s, perm_vec(perm, x0, 0, z), perm_vec(perm, x1, 0, z), perm_vec(perm, x1, 1, z), mat, 0, NULL), RT_OK);
        CHECK_INT(rt_scene_add_triangle(s, perm_vec(perm, x0, 0, z), perm_vec(perm, x1, 1, z), perm_vec(perm, x0, 1, z), mat, 0, NULL), RT_OK);
    }
    CHECK_INT(rt_scene_commit(s), RT_OK);
    memset(&info, 0, sizeof info);
    CHECK_INT(rt_scene_get_info(s, &info), RT_OK);
    CHECK(info.features & RT_FEATURE_BVH);
    make_context(&ctx, s);
    for (k = 0; k <= 64; k++) {
        int v;
        for (v = 0; v < 8; v++) {
            rt_real zr = (v & 1) ? -(rt_real)0.0 : (rt_real)0.0, za = (v & 2) ? -(rt_real)0.0 : (rt_real)0.0;
            rt_real y = (v & 4) ? (rt_real)0.5 : (rt_real)((k % 2) ? 0 : 1);
            rt_ray ray = make_ray(perm_vec(perm, (rt_real)k, y, 0), perm_vec(perm, zr, za, 1), 0, TEST_TMAX);
            rt_hit h;
            int got;
            /* from depth 0 the nearer square is the even one of k-1 and k (depth 3); from
               depth 10 the odd one (depth 5) */
            int front = (k == 0) ? 0 : (k == 64) ? 63 : ((k % 2) ? k - 1 : k);
            int back = (k == 0) ? 0 : (k == 64) ? 63 : ((k % 2) ? k : k - 1);
            got = rt_intersect(&ctx, &ray, &h);
            if (!got || (h.object != 2 * front && h.object != 2 * front + 1) ||
                fabs((double)h.t - (3 + 2 * (front % 2))) > EXACT_T * 5) {
                if (bad++ < 3)
                    printf("  axes %d, ray at row %d across %g, direction (%s0, %s0, 1) in (row, across, "
                           "depth): %s object %d t %g, expected object %d or %d\n", perm, k, (double)y,
                           (v & 1) ? "-" : "", (v & 2) ? "-" : "", got ? "hit" : "missed",
                           got ? h.object : -1, got ? (double)h.t : 0.0, 2 * front, 2 * front + 1);
            }
            ray = make_ray(perm_vec(perm, (rt_real)k, y, 10), perm_vec(perm, zr, za, -1), 0, TEST_TMAX);
            if (!rt_intersect(&ctx, &ray, &h) || (h.object != 2 * back && h.object != 2 * back + 1) ||
                fabs((double)h.t - (10 - (3 + 2 * (back % 2)))) > EXACT_T * 10)
                bad++;
            /* across, in the plane of the even squares: edge-on to them, so no hit; the
               origin lies on the slab planes depth = 3 of their boxes */
            ray = make_ray(perm_vec(perm, (rt_real)k + (rt_real)0.5, -1, 3), perm_vec(perm, zr, 1, za), 0, TEST_TMAX);
            if (rt_intersect(&ctx, &ray, &h)) bad++;
        }
    }
    CHECK_INT(bad, 0);
    rt_scene_destroy(s);
}

static void axis_parallel(void)
{
    int mat, perm;
    rt_scene *s;
    rt_context ctx;
    for (perm = 0; perm < 6; perm++) axis_parallel_row(perm);
    check_case(NULL);

    /* a unit sphere and a triangle met by rays with -0.0 components */
    s = scene_begin(&mat);
    CHECK_INT(rt_scene_add_sphere(s, rt_vec(0, 0, 0), 1, mat, 0, NULL), RT_OK);
    CHECK_INT(rt_scene_add_triangle(s, rt_vec(5, 0, 0), rt_vec(6, 0, 0), rt_vec(5, 1, 0), mat, 0, NULL), RT_OK);
    CHECK_INT(rt_scene_commit(s), RT_OK);
    make_context(&ctx, s);
    {
        rt_hit h;
        rt_ray ray = make_ray(rt_vec((rt_real)0.6, 0, -5), rt_vec(-(rt_real)0.0, -(rt_real)0.0, 1), 0, TEST_TMAX);
        CHECK(rt_intersect(&ctx, &ray, &h));
        CHECK_REL(h.t, 5 - 0.8, EXACT_T, 0);
        ray = make_ray(rt_vec((rt_real)5.25, (rt_real)0.25, 5), rt_vec(-(rt_real)0.0, (rt_real)0.0, -1), 0, TEST_TMAX);
        CHECK(rt_intersect(&ctx, &ray, &h));
        CHECK_INT(h.object, 1);
        CHECK_REL(h.t, 5, EXACT_T, 0);
        ray = make_ray(rt_vec(-5, (rt_real)0.6, 0), rt_vec(1, -(rt_real)0.0, -(rt_real)0.0), 0, TEST_TMAX);
        CHECK(rt_intersect(&ctx, &ray, &h));
        CHECK_REL(h.t, 5 - 0.8, EXACT_T, 0);
    }
    rt_scene_destroy(s);
}

/* ---- watertightness ---- */

/* Two triangles sharing the edge ab, folded along it. Rays aim at points of the edge's
   interior from origins that see c and d on opposite sides of the edge, so the two
   triangles together cover a neighbourhood of every aim point, and rounding of the aim
   point cannot lead outside their union. */
static void watertight(int as_mesh, double shift, int with_bvh)
{
    int mat, i, misses = 0, rays = 0;
    rt_scene *s = scene_begin(&mat);
    rt_context ctx;
    test_rng rng;
    rt_vec3 a, b, c, d, sh = rt_vec((rt_real)shift, (rt_real)(-0.7 * shift), (rt_real)(0.3 * shift));
    rng.s = 51 + (uint64_t)as_mesh;
    /* random, not round, coordinates */
    a = v_add(sh, rng_box(&rng, -1, -0.5, -1, 1, -0.2, 0.2));
    b = v_add(sh, rng_box(&rng, 0.5, 1, -1, 1, -0.2, 0.2));
    c = v_add(sh, rng_box(&rng, -0.5, 0.5, 1.5, 2, 0.3, 0.8));
    d = v_add(sh, rng_box(&rng, -0.5, 0.5, -2, -1.5, 0.3, 0.8));
    if (as_mesh) {
        rt_real pos[12];
        uint32_t idx[6] = { 0, 1, 2, 1, 0, 3 };
        rt_mesh_desc md;
        int obj;
        rt_vec3 v4[4];
        v4[0] = a; v4[1] = b; v4[2] = c; v4[3] = d;
        for (i = 0; i < 4; i++) { pos[3 * i] = v4[i].x; pos[3 * i + 1] = v4[i].y; pos[3 * i + 2] = v4[i].z; }
        memset(&md, 0, sizeof md);
        md.positions = pos;
        md.vertex_count = 4;
        md.indices = idx;
        md.triangle_count = 2;
        md.material = mat;
        CHECK_INT(rt_scene_add_mesh(s, &md, &obj), RT_OK);
    } else {
        CHECK_INT(rt_scene_add_triangle(s, a, b, c, mat, 0, NULL), RT_OK);
        CHECK_INT(rt_scene_add_triangle(s, b, a, d, mat, 0, NULL), RT_OK);
    }
    if (with_bvh)
        for (i = 0; i < 500; i++) {
            /* clutter well away from the rays, to put the pair into a BVH */
            rt_vec3 q = v_add(sh, rng_box(&rng, 50, 80, -30, 30, -30, 30));
            CHECK_INT(rt_scene_add_triangle(s, q, v_add(q, rt_vec(1, 0, 0)), v_add(q, rt_vec(0, 1, (rt_real)0.5)), mat, 0, NULL), RT_OK);
        }
    CHECK_INT(rt_scene_commit(s), RT_OK);
    make_context(&ctx, s);
    while (rays < 25000) {
        rt_vec3 aim = v_add(a, v_mul(v_sub(b, a), (rt_real)rng_range(&rng, 0.01, 0.99)));
        rt_vec3 o = v_add(aim, rng_dir_len(&rng, 1, 10));
        ldvec O = ldv(o), A = ldv(a), B = ldv(b);
        ldvec pn = ld_cross(ld_sub(A, O), ld_sub(B, O));
        ld sc = ld_dot(pn, ld_sub(ldv(c), O)), sd = ld_dot(pn, ld_sub(ldv(d), O));
        rt_ray ray;
        rt_hit h;
        /* c and d must be clearly on opposite sides of the plane through o and the edge */
        if (!(sc * sd < 0) || fabsl(sc) < 1e-3L * ld_len(pn) || fabsl(sd) < 1e-3L * ld_len(pn)) continue;
        if (o.x > sh.x + 40) continue;
        ray = make_ray(o, v_norm(v_sub(aim, o)), 0, TEST_TMAX);
        rays++;
        if (!rt_intersect(&ctx, &ray, &h)) misses++;
        else if (h.object > 1) misses++;
    }
    printf("watertight (%s, shift %g%s): %d rays through the shared edge, %d missed both\n",
           as_mesh ? "mesh" : "two triangles", shift, with_bvh ? ", in a BVH" : "", rays, misses);
    CHECK_INT(misses, 0);
    rt_scene_destroy(s);
}

int main(int argc, char **argv)
{
    check_init(argc, argv);
    RUN(spheres);
    RUN_CALL(offsets(0, 1e-6, 0));
    RUN_CALL(offsets(1, 1e-6, 0));
    RUN_CALL(offsets(2, 1e-6, 0));
    RUN_CALL(offsets(0, 1e6, 0));
    RUN_CALL(offsets(1, 1e6, 0));
    RUN_CALL(offsets(2, 1e6, 0));
    RUN_CALL(offsets(0, 1, 0));
    RUN_CALL(offsets(1, 1, 1e4));
    RUN_CALL(offsets(0, 1e-3, 1));
    RUN_CALL(render_acne(1e-6));
    RUN_CALL(render_acne(1));
    RUN_CALL(render_acne(1e6));
    RUN(axis_parallel);
    RUN_CALL(watertight(0, 0, 0));
    RUN_CALL(watertight(1, 0, 0));
    RUN_CALL(watertight(0, 1e3, 0));
    RUN_CALL(watertight(1, 0, 1));
    return check_summary("numeric");
}
