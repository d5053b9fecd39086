/* CSG (examples/rt_csg.h) over the shapes of examples/rt_shapes.h and closed meshes.

   1. Random trees (merge, intersection, difference, inverse, clipped_by; spheres, boxes,
      cylinders, tori, planes as linear quadrics, transforms, a closed mesh) along random
      rays: the hits come in order, each lies on the boundary of the tree's solid as its
      brute-force inside test (rt_csg_inside) sees it, with the solid behind the normal and
      empty space in front, and between two hits the inside test agrees with what the list
      says (the last hit entered or left).
   2. A union keeps every child's surface (inner ones too); parts name their leaves, the
      material and flags of each part reach rt.h (a hit's material; a no_shadow part lets a
      shadow ray through to the part behind it).
   3. Coincident faces: difference { box { -1, 1 } box { <-1,-1,-1>, <0,1,1> } } keeps the
      second box's faces where they lie on the first box's (a point on a box counts as
      inside), as POV-Ray renders it (see tests/test_rt_cli.c for the render). */
#include "rt.h"
#include "rt_shapes.h"
#include "rt_csg.h"
#include "check.h"
#define RNG_SEED 0x2545f4914f6cdd1dull
#include "shapes_ref.h"

#include <math.h>
#include <stdio.h>
#include <string.h>

/* A probe off a hit point, in units of the scene (~1). It goes along the normal, not the
   ray, so where another surface passes within STEP of the point it may cross it: in float
   (the larger step) a few in 10^4 such probes are let pass. */
#ifdef RT_FLOAT
#define STEP 1e-4
#define SIDE_SLACK 1e-4
#else
#define STEP 1e-6
#define SIDE_SLACK 0
#endif

static rt_vec3 vadd(rt_vec3 a, rt_vec3 b) { return rt_vec(a.x + b.x, a.y + b.y, a.z + b.z); }
/* in double whatever rt_real is, unlike shapes_ref.h's vdot */
static double ddot(rt_vec3 a, rt_vec3 b) { return (double)a.x * b.x + (double)a.y * b.y + (double)a.z * b.z; }
static rt_vec3 rnd_vec(double a, double b) { return rt_vec(rnd_in(a, b), rnd_in(a, b), rnd_in(a, b)); }

/* ---- a pool of nodes for random trees ---- */
#define POOL 256
static rt_shape shapes[2 * POOL];
static rt_csg nodes[POOL];
static const rt_csg *kidv[POOL * 4];
static int nshapes, nnodes, nkidv;

/* closed octahedra, as meshes */
static rt_real octa_pos[POOL][18];
static const uint32_t octa_idx[24] = { 0, 2, 4, 2, 1, 4, 1, 3, 4, 3, 0, 4, 2, 0, 5, 1, 2, 5, 3, 1, 5, 0, 3, 5 };
static rt_csg_mesh octa[POOL];
static int nocta, use_clip;

static rt_csg *new_node(void)
{
    rt_csg *n = &nodes[nnodes++];
    memset(n, 0, sizeof *n);
    n->material = -1;
    return n;
}

static rt_csg *random_leaf(void)
{
    rt_csg *n = new_node();
    rt_shape *s = &shapes[nshapes++];
    int kind = (int)(rnd() * 7);
    n->op = RT_CSG_SHAPE;
    n->shape = s;
    switch (kind) {
    case 0: rt_shape_sphere(s, rnd_vec(-0.5, 0.5), rnd_in(0.3, 1)); break;
    case 1: rt_shape_box(s, rnd_vec(-1, 0), rnd_vec(0, 1)); break;
    case 2: rt_shape_cylinder(s, rnd_vec(-1, 0), rnd_vec(0, 1), rnd_in(0.2, 0.7), 0); break;
    case 3: {                       /* a torus, turned and moved */
        rt_shape *t = &shapes[nshapes++];
        rt_real m[12] = { 1, 0, 0, 0, 0, 0, -1, 0, 0, 1, 0, 0 };
        m[3] = rnd_in(-0.3, 0.3); m[7] = rnd_in(-0.3, 0.3); m[11] = rnd_in(-0.3, 0.3);
        rt_shape_torus(t, rnd_in(0.4, 0.8), rnd_in(0.1, 0.35));
        rt_shape_transform(s, t, m);
        break;
    }
    case 4: {                       /* a plane: a half-space, unbounded */
        rt_vec3 nn = rnd_vec(-1, 1);
        rt_real q[10] = { 0 };
        q[6] = nn.x; q[7] = nn.y; q[8] = nn.z; q[9] = rnd_in(-0.3, 0.3);
        rt_shape_quadric(s, q);
        break;
    }
    case 5: {                       /* an ellipsoid: a sphere under a sheared scale */
        rt_shape *t = &shapes[nshapes++];
        rt_real m[12] = { 1.2, 0.3, 0, 0.1, 0, 0.6, 0.2, 0, 0.1, 0, 0.9, -0.1 };
        rt_shape_sphere(t, rt_vec(0, 0, 0), rnd_in(0.5, 1));
        rt_shape_transform(s, t, m);
        break;
    }
    default:
        n->op = RT_CSG_MESH;
        n->shape = NULL;
        {
            rt_csg_mesh *m = &octa[nocta];
            rt_vec3 c = rnd_vec(-0.4, 0.4);
            double r = rnd_in(0.5, 1.1);
            int i;
            memset(octa_pos[nocta], 0, sizeof octa_pos[nocta]);
            for (i = 0; i < 3; i++) {
                octa_pos[nocta][3 * (2 * i) + i] = (rt_real)r;
                octa_pos[nocta][3 * (2 * i + 1) + i] = (rt_real)-r;
            }
            for (i = 0; i < 6; i++) {
                octa_pos[nocta][3 * i] += c.x; octa_pos[nocta][3 * i + 1] += c.y; octa_pos[nocta][3 * i + 2] += c.z;
            }
            m->pos = octa_pos[nocta++]; m->idx = octa_idx; m->nt = 8; m->solid = 1;
            m->inside_vector = rt_vec(0.3, 0.5, 1);
            CHECK(rt_csg_mesh_init(m) == RT_OK);
            n->mesh = m;
        }
        nshapes--;
        break;
    }
    return n;
}

static rt_csg *random_tree(int depth)
{
    rt_csg *n;
    int i, k;
    if (depth == 0 || rnd() < 0.25) {
        n = random_leaf();
    } else {
        static const rt_csg_op ops[3] = { RT_CSG_MERGE, RT_CSG_INTERSECTION, RT_CSG_DIFFERENCE };
        n = new_node();
        n->op = ops[(int)(rnd() * 3)];
        k = 2 + (rnd() < 0.3);
        n->kids = &kidv[nkidv];
        n->nkids = k;
        nkidv += k;
        for (i = 0; i < k; i++) kidv[n->kids - kidv + i] = random_tree(depth - 1);
    }
    n->inverse = depth < 3 && rnd() < 0.15;
    if (use_clip && rnd() < 0.15) n->clip = random_leaf();
    return n;
}

static int inside_at(const rt_csg *root, rt_vec3 o, rt_vec3 d, double t)
{
    return rt_csg_inside(root, rt_vec(o.x + t * d.x, o.y + t * d.y, o.z + t * d.z));
}

/* 1 */
static void test_random_trees(void)
{
    int tree, ray, i, bad_order = 0, bad_between = 0, bad_side = 0, checked = 0, hits = 0;
    for (tree = 0; tree < 600; tree++) {
        rt_csg *root;
        /* a clipped object is open (its inside ends at the clip without a surface): the
           second half checks only the order and sides of their hits */
        use_clip = tree >= 300;
        nshapes = nnodes = nkidv = nocta = 0;
        root = random_tree(3);
        root->inverse = 0;
        CHECK(rt_csg_prepare(root) == RT_OK);
        for (ray = 0; ray < 200; ray++) {
            rt_user_hit h[64];
            rt_ray r;
            int n;
            double prev = 0;
            r.org = rnd_vec(-3, 3);
            r.dir = vsub(rnd_vec(-0.6, 0.6), r.org);
            r.tmin = 0; r.tmax = 10;
            n = rt_csg_intersect(root, &r, h, 64);
            hits += n;
            for (i = 0; i < n; i++) {
                double t = h[i].t, dl = sqrt(ddot(r.dir, r.dir));
                double dn = ddot(h[i].n, r.dir) / (dl * sqrt(ddot(h[i].n, h[i].n)));
                if (t < prev) bad_order++;
                /* the solid is behind the normal: probe along the normal (not grazing) */
                if (fabs(dn) > 0.05) {
                    rt_vec3 nn = vmul(h[i].n, (rt_real)(STEP / sqrt(ddot(h[i].n, h[i].n))));
                    int in_front = rt_csg_inside(root, vadd(h[i].p, nn));
                    int behind = rt_csg_inside(root, vsub(h[i].p, nn));
                    int near_next = (i + 1 < n && (h[i + 1].t - t) * dl < 10 * STEP) ||
                                    (i > 0 && (t - h[i - 1].t) * dl < 10 * STEP);
                    if (!near_next) {
                        checked++;
                        if (!use_clip && (in_front || !behind)) bad_side++;
                        /* entering: the ray was outside before and is inside after */
                        if ((dn < 0) != (h[i].entering != 0)) bad_side++;
                    }
                }
                prev = t;
            }
            /* between hits: inside as the last hit says */
            for (i = 0; i <= n; i++) {
                double a = i == 0 ? 0 : h[i - 1].t, b = i == n ? 10 : h[i].t, dl = sqrt(ddot(r.dir, r.dir));
                int expect;
                if ((b - a) * dl < 100 * STEP) continue;
                expect = i > 0 ? h[i - 1].entering : !h[0].entering;
                if (n == 0) expect = inside_at(root, r.org, r.dir, 0.5 * (a + b));
                if (!use_clip && inside_at(root, r.org, r.dir, 0.5 * (a + b)) != (expect != 0)) bad_between++;
            }
        }
    }
    check_case("random trees");
    CHECK(hits > 10000);
    CHECK(checked > 5000);
    CHECK(bad_order == 0);
    CHECK(bad_side <= SIDE_SLACK * checked);
    CHECK(bad_between == 0);
    if (bad_side || bad_between) printf("  %d hits, %d checked: %d on the wrong side, %d between\n", hits, checked, bad_side, bad_between);
}

/* 2 */
static void test_union_and_parts(void)
{
    rt_shape a, b, f;
    rt_csg la, lb, lf, u, d;
    const rt_csg *ukids[2] = { &la, &lb };
    const rt_csg *dkids[2] = { &lf, &lb };
    rt_ray r;
    rt_user_hit h[8];
    rt_scene *sc;
    rt_material m = rt_material_default();
    int m0, m1, m2, obj, n;
    rt_hit hit;
    rt_context ctx;
    rt_render_desc rd;
    memset(&la, 0, sizeof la); memset(&lb, 0, sizeof lb); memset(&lf, 0, sizeof lf);
    memset(&u, 0, sizeof u); memset(&d, 0, sizeof d);
    rt_shape_sphere(&a, rt_vec(-0.5, 0, 0), 1);
    rt_shape_sphere(&b, rt_vec(0.5, 0, 0), 1);
    rt_shape_box(&f, rt_vec(-2, -2, -2), rt_vec(2, 2, 0));
    la.op = lb.op = lf.op = RT_CSG_SHAPE;
    la.shape = &a; lb.shape = &b; lf.shape = &f;
    u.op = RT_CSG_UNION; u.kids = ukids; u.nkids = 2;
    CHECK(rt_csg_prepare(&u) == RT_OK);
    r.org = rt_vec(-5, 0, 0); r.dir = rt_vec(1, 0, 0); r.tmin = 0; r.tmax = 100;
    n = rt_csg_intersect(&u, &r, h, 8);
    check_case("union keeps inner surfaces");
    CHECK(n == 4);
    if (n == 4) {
        CHECK(fabs(h[0].t - 3.5) < 1e-6 && fabs(h[1].t - 4.5) < 1e-6 && fabs(h[2].t - 5.5) < 1e-6);
        CHECK(h[0].prim == 0 && h[1].prim == 1 && h[2].prim == 0 && h[3].prim == 1);
    }
    u.op = RT_CSG_MERGE;
    n = rt_csg_intersect(&u, &r, h, 8);
    check_case("merge drops them");
    CHECK(n == 2);
    CHECK(rt_csg_part(&u, 1) == &lb && rt_csg_part(&u, 2) == NULL);

    /* a difference in a scene: the cut shows the cutter's material; a no_shadow cutter lets
       shadow rays through to the floor box's face behind it */
    check_case("parts in a scene");
    CHECK(rt_scene_create(&sc, NULL) == RT_OK);
    m.pigment.color[0].r = 1;
    CHECK(rt_scene_add_material(sc, &m, &m0) == RT_OK);
    m.pigment.color[0].g = 1;
    CHECK(rt_scene_add_material(sc, &m, &m1) == RT_OK);
    m.pigment.color[0].b = 1;
    CHECK(rt_scene_add_material(sc, &m, &m2) == RT_OK);
    lf.material = m1; lb.material = m2; lb.flags = RT_OBJECT_NO_SHADOW;
    d.op = RT_CSG_DIFFERENCE; d.kids = dkids; d.nkids = 2;
    CHECK(rt_csg_prepare(&d) == RT_OK);
    CHECK(rt_scene_add_csg(sc, &d, m0, 0, &obj) == RT_OK);
    CHECK(rt_scene_commit(sc) == RT_OK);
    memset(&rd, 0, sizeof rd);
    rd.width = rd.height = 1;
    rt_context_init(&ctx, sc, &rd);
    /* down the z axis at x = 0.5: the box's top at z = 0 is removed inside the sphere, so
       the first surface is the sphere's turned face at z = -1, then the box's bottom */
    r.org = rt_vec(0.5, 0, 5); r.dir = rt_vec(0, 0, -1); r.tmin = 0; r.tmax = 100;
    CHECK(rt_intersect(&ctx, &r, &hit));
    CHECK(fabs(hit.t - 6) < 1e-5);
    CHECK(hit.material == m2 && hit.object == obj);
    CHECK(hit.n.z > 0.99);
    r.tmax = 6.5;
    CHECK(!rt_occluded(&ctx, &r));     /* the no_shadow cut lets it through */
    r.tmax = 7.5;
    CHECK(rt_occluded(&ctx, &r));      /* the box's bottom does not */
    r.tmax = 100;
    r.org = rt_vec(1.8, 1.8, 5);
    CHECK(rt_intersect(&ctx, &r, &hit));
    CHECK(fabs(hit.t - 5) < 1e-5 && hit.material == m1);
    rt_scene_destroy(sc);
}

/* 3 */
static void test_coincident(void)
{
    rt_shape a, b;
    rt_csg la, lb, d;
    const rt_csg *kids[2] = { &la, &lb };
    rt_ray r;
    rt_user_hit h[8];
    int n;
    memset(&la, 0, sizeof la); memset(&lb, 0, sizeof lb); memset(&d, 0, sizeof d);
    rt_shape_box(&a, rt_vec(-1, -1, -1), rt_vec(1, 1, 1));
    rt_shape_box(&b, rt_vec(-1, -1, -1), rt_vec(0, 1, 1));
    la.op = lb.op = RT_CSG_SHAPE; la.shape = &a; lb.shape = &b;
    d.op = RT_CSG_DIFFERENCE; d.kids = kids; d.nkids = 2;
    CHECK(rt_csg_prepare(&d) == RT_OK);
    check_case("coincident faces");
    /* down onto the top face at x = -0.5: the second box's top (on the first's) shows */
    r.org = rt_vec(-0.5, 5, 0.2); r.dir = rt_vec(0, -1, 0); r.tmin = 0; r.tmax = 100;
    n = rt_csg_intersect(&d, &r, h, 8);
    CHECK(n == 2);
    if (n == 2) {
        CHECK(h[0].t == 4 && h[0].prim == 1 && h[0].n.y < 0);
        CHECK(h[1].t == 6 && h[1].prim == 1 && h[1].n.y > 0);
    }
    /* at x = 0.5 the first box's faces */
    r.org = rt_vec(0.5, 5, 0.2);
    n = rt_csg_intersect(&d, &r, h, 8);
    CHECK(n == 2 && h[0].prim == 0 && h[0].n.y > 0 && h[1].prim == 0);
    /* along x: the left shared face (the second box's, turned), the cut at 0, the right face */
    r.org = rt_vec(-5, 0.2, 0.3); r.dir = rt_vec(1, 0, 0);
    n = rt_csg_intersect(&d, &r, h, 8);
    CHECK(n == 3);
    if (n == 3) {
        CHECK(h[0].t == 4 && h[0].prim == 1);
        CHECK(h[1].t == 5 && h[1].prim == 1 && h[1].n.x < 0);
        CHECK(h[2].t == 6 && h[2].prim == 0);
    }
    CHECK(rt_csg_inside(&d, rt_vec(0, 0, 0)) == 0);
    CHECK(rt_csg_inside(&d, rt_vec(0.5, 0, 0)) == 1);
}

static int same_hit(const rt_user_hit *a, const rt_user_hit *b);

/* a user leaf (RT_CSG_USER): the second box through its rt_user_desc gives the same hits
   and insides as the shape leaf, and one without an inside function is never inside */
static void test_user_leaf(void)
{
    rt_shape a, b;
    rt_user_desc ud;
    rt_csg la, lb, lu, d, du;
    const rt_csg *kids[2] = { &la, &lb }, *ukids[2] = { &la, &lu };
    rt_ray r;
    rt_user_hit h[8], hu[8];
    int n, nu, i, k, bad = 0;
    memset(&la, 0, sizeof la); memset(&lb, 0, sizeof lb); memset(&lu, 0, sizeof lu);
    memset(&d, 0, sizeof d); memset(&du, 0, sizeof du);
    rt_shape_box(&a, rt_vec(-1, -1, -1), rt_vec(1, 1, 1));
    rt_shape_sphere(&b, rt_vec(0.3, 0.2, -0.4), 0.9);
    rt_shape_desc(&b, 0, 0, &ud);
    la.op = lb.op = RT_CSG_SHAPE; la.shape = &a; lb.shape = &b;
    lu.op = RT_CSG_USER; lu.user = &ud;
    d.op = du.op = RT_CSG_DIFFERENCE; d.kids = kids; du.kids = ukids; d.nkids = du.nkids = 2;
    check_case("user leaf");
    CHECK(rt_csg_prepare(&d) == RT_OK && rt_csg_prepare(&du) == RT_OK);
    CHECK(du.bounded && lu.bounded && lu.lo.x == ud.lo.x && lu.hi.z == ud.hi.z);
    for (k = 0; k < 2000; k++) {
        rt_vec3 p = rnd_vec(-1.5, 1.5);
        r.org = rnd_vec(-4, 4); r.dir = vsub(rnd_vec(-1, 1), r.org); r.tmin = 0; r.tmax = 100;
        n = rt_csg_intersect(&d, &r, h, 8);
        nu = rt_csg_intersect(&du, &r, hu, 8);
        if (n != nu || rt_csg_inside(&d, p) != rt_csg_inside(&du, p)) { bad++; continue; }
        for (i = 0; i < n; i++)
            if (!same_hit(&h[i], &hu[i])) { bad++; break; }
    }
    CHECK(bad == 0);
    ud.inside = NULL;             /* never inside: nothing is cut away */
    CHECK(rt_csg_inside(&du, rt_vec(0.3, 0.2, -0.4)) == 1);
    ud.intersect = NULL;
    CHECK(rt_csg_prepare(&du) == RT_ERROR_INVALID_ARGUMENT);
}

/* 4 */
static int same_hit(const rt_user_hit *a, const rt_user_hit *b)
{
    return a->t == b->t && a->p.x == b->p.x && a->p.y == b->p.y && a->p.z == b->p.z && a->n.x == b->n.x &&
           a->n.y == b->n.y && a->n.z == b->n.z && a->entering == b->entering && a->prim == b->prim &&
           a->perr == b->perr;
}

static void test_halfspaces(void)
{
    int tree, ray, i, bad = 0, hits = 0, total = 0, closed = 0, n3 = 0, open3 = 0, outside = 0;
    for (tree = 0; tree < 300; tree++) {
        rt_csg *fast, *slow;
        const rt_csg **fk = &kidv[0], **sk = &kidv[32];
        int np = 3 + tree % 18, extra = tree % 5 == 0;
        nshapes = nnodes = nkidv = 0;
        fast = new_node(); slow = new_node();
        fast->op = slow->op = RT_CSG_INTERSECTION;
        for (i = 0; i < np + extra; i++) {
            rt_shape *sh = &shapes[nshapes++];
            rt_csg *a = new_node(), *b = new_node();
            if (i < np) {
                rt_vec3 nr = rnd_vec(-1, 1);
                double l = sqrt(ddot(nr, nr));
                rt_real q[10] = {0, 0, 0, 0, 0, 0, 0, 0, 0, 0};
                q[6] = (rt_real)(nr.x / l); q[7] = (rt_real)(nr.y / l); q[8] = (rt_real)(nr.z / l);
                q[9] = (rt_real)-rnd_in(0.5, 1.5);
                CHECK(rt_shape_quadric(sh, q) == RT_OK);
            } else if (tree % 2) {
                CHECK(rt_shape_sphere(sh, rnd_vec(-0.3, 0.3), (rt_real)rnd_in(0.8, 1.4)) == RT_OK);
            } else {
                CHECK(rt_shape_box(sh, rnd_vec(-1.2, -0.7), rnd_vec(0.7, 1.2)) == RT_OK);
            }
            a->op = b->op = RT_CSG_SHAPE;
            a->shape = b->shape = sh;
            sk[i] = b;
            fk[i] = a;
        }
        /* the wrapped tree's children: the unions */
        {
            static const rt_csg *wk[32];
            for (i = 0; i < np + extra; i++) {
                rt_csg *w = new_node();
                w->op = RT_CSG_UNION;
                w->kids = &sk[i]; w->nkids = 1;
                wk[i] = w;
            }
            slow->kids = wk;
        }
        fast->kids = fk;
        fast->nkids = slow->nkids = np + extra;
        CHECK(rt_csg_prepare(fast) == RT_OK);
        CHECK(rt_csg_prepare(slow) == RT_OK);
        closed += fast->polytope;
        if (np == 3 && !extra) { n3++; open3 += !fast->bounded; }   /* three planes never close a solid */
        for (ray = 0; ray < 300; ray++) {
            rt_user_hit a[64], b[64];
            rt_ray r;
            int na, nb, max = ray % 2 ? 64 : 1;
            r.org = ray % 3 ? rnd_vec(-4, 4) : rnd_vec(-0.2, 0.2);   /* some from inside */
            r.dir = vsub(rnd_vec(-0.8, 0.8), r.org);
            if (ray % 3 == 0) r.dir = rnd_vec(-1, 1);
            r.tmin = ray % 7 == 0 ? (rt_real)0.3 : 0;
            r.tmax = ray % 11 == 0 ? (rt_real)0.9 : 100;
            na = rt_csg_intersect(fast, &r, a, max);
            nb = rt_csg_intersect(slow, &r, b, max);
            total++;
            hits += na;
            /* the slow tree's hits (its unions unbounded) within the fast one's corners' box */
            for (i = 0; fast->polytope && i < nb; i++)
                outside += b[i].p.x < fast->lo.x || b[i].p.x > fast->hi.x || b[i].p.y < fast->lo.y ||
                           b[i].p.y > fast->hi.y || b[i].p.z < fast->lo.z || b[i].p.z > fast->hi.z;
            if (na != nb) { bad++; continue; }
            for (i = 0; i < na; i++)
                if (!same_hit(&a[i], &b[i])) { bad++; break; }
        }
    }
    check_case("intersections of half-spaces: the box of a closed one holds its hits");
    CHECK(closed > 50);
    CHECK(n3 > 0 && open3 == n3);
    CHECK(outside == 0);
    check_case("intersections of half-spaces");
    CHECK(hits > total / 4);
    CHECK(bad == 0);
    if (bad) printf("  %d of %d rays differ\n", bad, total);
}

int main(int argc, char **argv)
{
    check_init(argc, argv);
    RUN(test_random_trees);
    RUN(test_union_and_parts);
    RUN(test_coincident);
    RUN(test_halfspaces);
    RUN(test_user_leaf);
    return check_summary("csg");
}
