/* rt_shapes.h - POV-Ray's box, cylinder, cone, disc, torus, quadric, poly (cubic, quartic),
   blob and prism (closed curves swept along y: POV-Ray's prism, polygon and text), and
   affine transforms of them and of spheres, as user geometry for rt.h (rt_scene_add_user).
   MIT licence, as rt.h.

USAGE
   In exactly one C or C++ file, after rt.h:
       #define RT_SHAPES_IMPLEMENTATION
       #include "rt_shapes.h"
   A shape is an rt_shape the caller owns; it must outlive the scene that uses it, and is
   read-only once added (any number of threads may trace it at once):

       rt_shape box, ell, sph;
       rt_real m[12] = { 2, 0, 0, 0,   0, 1, 0, 1,   0, 0, 0.5, 0 }; // scale <2,1,.5>, then up 1
       rt_shape_box(&box, rt_vec(-1, 0, -1), rt_vec(1, 1, 1));
       rt_shape_sphere(&sph, rt_vec(0, 0, 0), 1);
       rt_shape_transform(&ell, &sph, m);                        // an ellipsoid
       rt_scene_add_shape(scene, &box, material, 0, NULL);
       rt_scene_add_shape(scene, &ell, material, 0, NULL);

   Every shape is a solid with an inside (rt_shape_inside) and reports all its hits along a
   ray, nearest first, each with its outward normal and whether the ray enters or leaves the
   solid (rt_shape_intersect), which CSG needs. The parameters, defaults and degenerate cases
   are POV-Ray 3.7's; where POV-Ray stops with an error (a cylinder whose base is its cap),
   the constructor returns RT_ERROR_DEGENERATE and leaves the shape unusable.

   Why a companion header and not rt.h: rt.h's core stays spheres, planes and triangles, and
   these shapes need nothing of rt.h's insides (they are built on its public seam); a C user
   wants a box or a torus without POV-Ray's scene language. CSG with POV-Ray's inside rules
   belongs to the POV-Ray layer, on top of rt_shape_intersect and rt_shape_inside.

SHAPES (as POV-Ray's)
   sphere   { centre, r }                     r > 0.
   box      { corner1, corner2 }              any two opposite corners (sorted per axis, as
                                              POV-Ray swaps them); a flat box is allowed.
   cylinder { base, cap, r [open] }           base != cap, r > 0. open: no end caps (the
                                              inside is still the solid, as in POV-Ray).
   cone     { base, r1, cap, r2 [open] }      base != cap, r1, r2 >= 0, not both 0.
   disc     { centre, normal, r [, hole] }    normal != 0, 0 <= hole < r; infinitely thin;
                                              its inside is the half-space behind it (as a
                                              plane's), its normal the given one.
   torus    { R, r }                          in the x-z plane around y; r > 0, R >= 0;
                                              R < r is POV-Ray's self-intersecting spindle.
   quadric  { <A,B,C>, <D,E,F>, <G,H,I>, J }  A x^2 + B y^2 + C z^2 + D xy + E xz + F yz
                                              + G x + H y + I z + J = 0, inside where < 0;
                                              unbounded; A..I not all 0.
   poly     { order, coefficients }           order 2..35; (n+1)(n+2)(n+3)/6 coefficients of
                                              x^i y^j z^k, i + j + k <= n, in POV-Ray's order
                                              (i descending, then j, then k: for order 2
                                              x^2, xy, xz, x, y^2, yz, y, z^2, z, 1); inside
                                              where the polynomial < 0; unbounded; the
                                              non-constant terms not all 0. POV-Ray's cubic
                                              and quartic are orders 3 and 4.
   blob     { components, threshold }         each component a sphere (centre a) or a
                                              cylinder (axis a to b) of radius r > 0 and any
                                              strength s; its field s (1 - d^2/r^2)^2 where
                                              its distance d (to the centre, or to the axis
                                              segment) is < r; the surface is where the
                                              fields' sum is the threshold (> 0), the inside
                                              where it is more; at least one s > 0.
   prism    (rt_prism)                        closed curves of Bezier segments (degree 1 to 3)
                                              in the x-z plane, in pieces each filled even-odd
                                              between two heights along y (linear sweep) or
                                              scaled by y (conic sweep: apex at the origin, the
                                              curves at y = 1), with caps unless open; a piece
                                              of equal heights is flat (a polygon), never
                                              inside. The shape is the union of its pieces.
                                              A ray may cross it any number of times: it gives
                                              the nearest max hits (and so does a transform
                                              of it). Walls: the curve's points on the plane
                                              through the ray (and the apex): a cubic in the
                                              curve parameter, solved as above. As POV-Ray, a
                                              conic prism's walls are not seen by a ray along y.
   superellipsoid { e, n }                    (|x|^(2/e) + |y|^(2/e))^(e/n) + |z|^(2/n) = 1,
                                              e, n > 0, inside the box [-1, 1]^3; inside
                                              where less. Roots per wedge between the planes
                                              x, y, z = 0, x = +-y, x = +-z, y = +-z (as
                                              POV-Ray), a dip between two outside ends found
                                              by the slope's sign change.
   sphere_sweep (rt_sweep)                    the union of the spheres whose centre and radius
                                              follow a linear, Catmull-Rom (cubic) or uniform
                                              B-spline; the envelope's points are the roots of
                                              one polynomial in the spline parameter (degree
                                              10 per cubic segment), isolated as a poly's.
   lathe    (rt_prism, one piece)            a curve of Bezier segments in the (radius, height)
                                              plane revolved around y, no caps; inside even-odd
                                              as the curve's crossings at the point's height.
                                              Each segment's roots in its parameter (degree 2,
                                              4 or 6) isolated as the torus's, the equation
                                              expanded about the profile's points on (or next
                                              to) the axis, where a line by an apex has a close
                                              pair of roots; a level ray: the curve's points at
                                              its height, then the circle's about the line's
                                              point nearest the axis.
   sor      (rt_sor)                          r^2 a Hermite cubic in y between each two points
                                              (POV-Ray's sor), caps unless open: a cubic in t.
   height field (rt_hfield)                   a grid of heights as two triangles a cell, walked
                                              by a 2-D DDA over the cells, nearest first.
   julia fractal (rt_julia)                   POV-Ray's march through the bounding sphere in
                                              steps of the set's distance bound (at least the
                                              precision step), the boundary bisected; see there.
   transform { shape, M }                     any invertible affine map p -> M p (3x4, row
                                              major, the 4th column the translation):
                                              non-uniform scale and shear included; the ray is
                                              taken into object space, normals by the inverse
                                              transpose. A transform of a transform is one
                                              transform (the matrices are multiplied).

ROOTS AND ERROR BOUNDS
   Quadratics use the stable pair of roots (no cancellation). The torus's quartic is solved
   on the stretch of the ray inside its bounding sphere, in double, with the origin moved to
   that stretch's start (so its coefficients are of the torus's size): its real roots are
   isolated by the roots of its derivative, found the same way recursively (between two
   critical points a polynomial is monotone, so a sign change there holds exactly one root),
   and each bracketed root is found by Newton's method safeguarded by bisection. No closed
   form (which loses roots to cancellation). A tangent double root, which does not change
   sign, is found only where the polynomial reaches 0 exactly.
   A poly's polynomial along the ray is made by Horner's rule on polynomials in the distance
   from the ray's point nearest the object's origin (so the coefficients are of the shape's
   scale), with a bound on each coefficient's rounding: leading coefficients within it are 0
   (the degree drops, as where a quartic's x^4.. terms are all 0); the roots, all within
   the smaller of Cauchy's and Fujiwara's bounds, are isolated as the torus's, for any degree up to 35. A blob's ray is cut
   where a component's stretch begins or ends (a sphere's one, a cylinder's three: its
   ends' half-spheres and its body); between two cuts the field is one quartic, solved as
   above (POV-Ray solves the same intervals by Sturm sequences or in closed form).
   The torus's and the poly's roots are refined by Newton's steps along the ray on the
   surface's own function (the torus's distance from its circle, the poly's polynomial at the
   point), whose rounding is of the point's size where the quartic along the ray carries that
   of its expansion's terms; a step is kept while it lowers the residual and stays within the
   root's error bound: from the residual, the slope f' and the curvature f'' along the ray,
   the nearest root of the quadratic model (res / |f'| for a simple root, up to
   sqrt(2 res / |f''|) for two close roots of a ray near tangency).
   Hit points are moved onto the surface (a face's coordinate set, radial projection on
   cylinders, cones, spheres and the torus's tube (from the circle's farthest point on a
   spindle's inner surface), a Newton step on the quadric, the poly and the blob) and each
   hit reports an error bound (perr) covering that point (with the torus's and poly's root
   error across the normal) and the error of the shape's test at a ray origin next to it,
   so that rt's secondary rays (rt_offset_origin) never find the surface they leave.

FUNCTIONS
   rt_result rt_shape_sphere(rt_shape *s, rt_vec3 centre, rt_real r);
   rt_result rt_shape_box(rt_shape *s, rt_vec3 corner1, rt_vec3 corner2);
   rt_result rt_shape_cylinder(rt_shape *s, rt_vec3 base, rt_vec3 cap, rt_real r, int open);
   rt_result rt_shape_cone(rt_shape *s, rt_vec3 base, rt_real r1, rt_vec3 cap, rt_real r2,
                           int open);
   rt_result rt_shape_disc(rt_shape *s, rt_vec3 centre, rt_vec3 normal, rt_real r,
                           rt_real hole);
   rt_result rt_shape_torus(rt_shape *s, rt_real major, rt_real minor);
   rt_result rt_shape_quadric(rt_shape *s, const rt_real coef[10]);  A, B, ..., J
   rt_result rt_shape_poly(rt_shape *s, int order, const rt_real *coef);
       coef (rt_shape_poly_coefs(order) of them) must outlive s; it is not copied.
   int rt_shape_poly_coefs(int order);   (n+1)(n+2)(n+3)/6, 0 outside 1..35
   rt_result rt_shape_blob(rt_shape *s, const rt_blob_component *c, int n, rt_real threshold);
       c[0..n) must outlive s; it is not copied.
   rt_result rt_blob_tree(rt_blob_node *t, const rt_blob_component *c, int n);
   rt_result rt_shape_blob_tree(rt_shape *s, const rt_blob_node *t);
       a tree of the components' boxes (t, n nodes, the caller's, outliving s): without it
       each ray and each field evaluation visits every component, which for a blob of
       thousands of components is most of a render. The images are the same either way.
   rt_result rt_shape_transform(rt_shape *s, const rt_shape *child, const rt_real m[12]);
   rt_result rt_shape_prism(rt_shape *s, rt_prism *prism);
       fills prism's segments' power forms and bounds and reorders its pieces into a tree
       of their boxes (a ray looks at the pieces near it only); prism must outlive s.
       RT_ERROR_DEGENERATE for the cases above, non-finite values or a singular matrix.
       child must outlive s (unless child is itself a transform, whose child is taken).
   rt_result rt_shape_superellipsoid(rt_shape *s, double e, double n);
   int rt_sweep_segments(int spline, int npoints);   RT_SWEEP_LINEAR (>= 2 points),
       RT_SWEEP_CUBIC or RT_SWEEP_BSPLINE (>= 4); 0 for too few
   rt_result rt_shape_sphere_sweep(rt_shape *s, rt_sweep *sw, int spline, const double *points,
                                   int npoints);
       points: x, y, z, radius each; sw->segs must hold rt_sweep_segments() and outlive s.
   rt_result rt_shape_julia(rt_shape *s, rt_julia *j);
       fills j's exit2 and r2; j must outlive s. RT_ERROR_DEGENERATE for iterations outside
       1..RT_JULIA_MAX_ITERATIONS, a step not above 0, a slice not of unit length or with
       slice[3] = 0, an unknown algebra or function (quaternions have sqr and cube only).
   int rt_shape_intersect(const rt_shape *s, const rt_ray *ray, rt_user_hit *hits, int max);
       rt_user_intersect_fn's contract: the hits in (ray->tmin, ray->tmax], nearest first.
   int rt_shape_inside(const rt_shape *s, rt_vec3 p);
   void rt_shape_desc(const rt_shape *s, int material, unsigned flags, rt_user_desc *d);
   rt_result rt_scene_add_shape(rt_scene *sc, const rt_shape *s, int material,
                                unsigned flags, int *object);
*/
#ifndef RT_INCLUDE_RT_SHAPES_H
#define RT_INCLUDE_RT_SHAPES_H

#ifdef __cplusplus
extern "C" {
#endif

typedef enum rt_shape_type {
    RT_SHAPE_NONE = 0, RT_SHAPE_SPHERE, RT_SHAPE_BOX, RT_SHAPE_CYLINDER, RT_SHAPE_CONE,
    RT_SHAPE_DISC, RT_SHAPE_TORUS, RT_SHAPE_QUADRIC, RT_SHAPE_TRANSFORM,
    RT_SHAPE_POLY,                 /* poly, cubic, quartic (the polynomial section) */
    RT_SHAPE_BLOB,                 /* blob (the blob section) */
    RT_SHAPE_PRISM,                /* an extruded outline: prism, text, polygon (rt_prism) */
    RT_SHAPE_SUPERELLIPSOID,       /* superellipsoid (the superellipsoid section) */
    RT_SHAPE_SWEEP,                /* sphere_sweep (rt_sweep, the sphere sweep section) */
    RT_SHAPE_LATHE,                /* a 2-D curve revolved around y: lathe (an rt_prism's curves) */
    RT_SHAPE_SOR,                  /* a surface of revolution, r^2 a cubic in y: sor (rt_sor) */
    RT_SHAPE_HFIELD,               /* a grid of heights as triangles: height_field (rt_hfield) */
    RT_SHAPE_JULIA                 /* a 3-D slice of a 4-D julia set: julia_fractal (rt_julia) */
} rt_shape_type;

/* A blob's component: a sphere (centre a) or a cylinder (axis from a to b) of the radius,
   whose field is strength (1 - d^2 / radius^2)^2 at distance d < radius from the centre
   or from the axis segment, in the component's own space: the blob's, or where xf is set
   (by rt_blob_component_transform), the space m takes into the blob's (inv back). */
enum { RT_BLOB_SPHERE = 0, RT_BLOB_CYLINDER = 1 };
typedef struct rt_blob_component {
    int type;
    rt_vec3 a, b;
    rt_real radius, strength;
    int xf;
    double m[12], inv[12];         /* 3x4, row major */
} rt_blob_component;

/* A node of a blob's tree of its components' boxes (rt_blob_tree): the nodes of a range
   sorted by their boxes' centres along the range's widest axis, the middle one the range's
   node, the halves either side its subtrees. The components keep their order (the field is
   summed in it); the tree only says which of them a ray or a point may meet. */
typedef struct rt_blob_node {
    int comp;                      /* its component */
    int axis;                      /* the axis its subtree is split along */
    double box[2][3];              /* its component's box in the blob's space, widened by more
                                      than the rounding */
    double sub[2][3];              /* the box of its subtree */
} rt_blob_node;

#define RT_SHAPE_POLY_MAX_ORDER 35 /* POV-Ray's */

/* An extruded outline (POV-Ray's prism, text and polygon), in the shape's own space: closed
   2-D curves in the (u, v) plane, which maps to (x = u, z = v), swept along y. A segment is a
   Bezier curve of degree 1 to 3 (control points p[0..degree]); the constructor fills the rest.
   A piece is a run of segments, filled even-odd, between heights h1 <= h2 (h1 = h2: a flat
   region, hit once, never inside). The shape is the union of its pieces (the glyphs of a
   text). */
typedef struct rt_prism_seg {
    int degree;                    /* 1, 2 or 3 */
    double p[4][2];                /* Bezier control points (u, v) */
    double c[2][4];                /* filled: u(s), v(s) in the power basis, s in [0, 1] */
    double lo[2], hi[2];           /* filled: the control points' bounds */
    double centres[8];             /* filled by rt_shape_lathe: where the revolved equation is */
    int ncentres;                  /* expanded (see rt__la_centres), the same for every ray */
} rt_prism_seg;
typedef struct rt_prism_piece {
    int first, count;              /* its segments */
    double h1, h2;
    double lo[2], hi[2];           /* filled: its segments' bounds */
    double box[2][3];              /* filled: its 3-D box, widened by more than the rounding */
    double sub[2][3];              /* filled: the box of its subtree (see rt_shape_prism) */
    int axis;                      /* filled: the axis its subtree is split along */
} rt_prism_piece;
typedef struct rt_prism {
    rt_prism_seg *segs;
    rt_prism_piece *pieces;
    int nsegs, npieces;
    int conic;                     /* 1: conic_sweep, the outline scaled by y (apex at 0) */
    int open;                      /* 1: no caps */
    double scale;                  /* filled: the largest coordinate of its boxes */
} rt_prism;

/* A sphere sweep (POV-Ray's sphere_sweep): the union of the spheres whose centre and radius
   run along one spline. Its segments are filled by rt_shape_sphere_sweep. */
enum { RT_SWEEP_LINEAR = 0, RT_SWEEP_CUBIC = 1, RT_SWEEP_BSPLINE = 2 };
typedef struct rt_sweep_seg {
    double c[4][4];                /* x, y, z, r as cubics in s in [0, 1], power basis */
    double lo[3], hi[3];           /* bounds of the spheres of the segment */
} rt_sweep_seg;
typedef struct rt_sweep {
    rt_sweep_seg *segs;            /* rt_sweep_segments(spline, n) of them, the caller's */
    int nsegs;
    double scale;                  /* filled: the largest coordinate of the bounds */
} rt_sweep;
/* A surface of revolution around y whose squared radius is, between two heights, a cubic in
   y (POV-Ray's sor): n >= 4 points (radius, height), the heights of p[1..n-2] increasing; the
   surface spans p[1] to p[n-2], p[0] and p[n-1] set the end slopes. segs has room for n - 3
   (the constructor fills them); caps at both ends unless open. */
typedef struct rt_sor_seg {
    double y1, y2;                 /* its heights */
    double c[4];                   /* r^2 = c0 + c1 u + c2 u^2 + c3 u^3, u = y - y1 */
    double r2max;                  /* the largest r^2 on it */
} rt_sor_seg;
typedef struct rt_sor {
    const double (*p)[2];
    int n;
    int open;
    rt_sor_seg *segs;
} rt_sor;

/* A height field (POV-Ray's height_field): w x h heights (w, h >= 2) on the unit square, the
   height of grid point (i, j) at x = i / (w - 1), z = j / (h - 1) being y[j w + i]. Each cell
   is two triangles split from (i + 1, j) to (i, j + 1); no walls or bottom. Hits below water
   are not seen; the inside is under the surface (its heights raised to water). nrm, where
   not NULL, has room for 3 w h floats: the constructor fills it with vertex normals made as
   POV-Ray 3.7 makes them, which are interpolated bilinearly across a cell (smooth). POV-Ray
   makes each vertex normal unit length in world space before it interpolates them: nm, where
   not NULL, is the row-major 3 x 3 matrix that takes the field's normals there (the inverse
   transpose of the field's transform), and each vertex normal n is kept as n / |nm n|. */
typedef struct rt_hfield {
    int w, h;
    const float *y;
    float *nrm;
    const double *nm;
    double water;
    double ylo, yhi;               /* filled: the heights' range */
} rt_hfield;

/* A julia fractal (POV-Ray's julia_fractal): the points p of 3-D space whose 4-D point
   (p, w), w on the slice (slice . (p, w) = slice_dist, slice of unit length and slice[3]
   not 0), stays within the escape radius for `iterations` steps of z -> f(z) + c, in the
   quaternion or the hypercomplex algebra. The constructor fills exit2 and r2. */
enum { RT_JULIA_QUATERNION = 0, RT_JULIA_HYPERCOMPLEX = 1 };
enum { RT_JULIA_SQR = 0, RT_JULIA_CUBE = 1, RT_JULIA_RECIPROCAL = 2 };
#define RT_JULIA_MAX_ITERATIONS 512
typedef struct rt_julia {
    double c[4];                   /* the parameter c */
    int algebra, func;             /* RT_JULIA_QUATERNION (sqr, cube) or _HYPERCOMPLEX (all) */
    int iterations;                /* 1 to RT_JULIA_MAX_ITERATIONS */
    double step;                   /* the least marching step (POV-Ray's 1 / precision) */
    double slice[4], slice_dist;
    double exit2, r2;              /* filled: the squared escape radius, the bounding sphere's r^2 */
} rt_julia;

typedef struct rt_shape {
    rt_shape_type type;            /* RT_SHAPE_NONE after a failed constructor */
    rt_vec3 a, b;                  /* sphere: centre; box: lo, hi; cylinder, cone: base, cap;
                                      disc: centre, unit normal */
    rt_real r1, r2;                /* sphere, cylinder: r1; cone: r1, r2; disc: r, hole;
                                      torus: R, r */
    int open;
    int points_on_ray;             /* sphere: nonzero, its roots and hit points are POV-Ray's (the
                                      closest approach along a unit ray less or plus the half
                                      chord, the point o + t d off the surface by its rounding):
                                      patterns that jump where the surface lies (onion at its
                                      radius) take the side that rounding gives there */
    rt_vec3 axis;                  /* cylinder, cone: unit axis from base to cap */
    rt_real len;                   /* its length */
    double q[10];                  /* quadric: A..J */
    int linear;                    /* quadric: A..F are 0 (a half-space) */
    double inside_tol;             /* quadric: inside where f < inside_tol (0 after the
                                      constructor; POV-Ray's plane holds a thin band past its
                                      surface, on either side when inverted) */
    double m[12], inv[12];         /* transform: object -> world and back (3x4, row major) */
    double mnorm, invnorm;         /* their Frobenius norms (of the 3x3 parts) */
    const struct rt_shape *child;
    const rt_real *poly;           /* poly: the caller's coefficients, in POV-Ray's order */
    int order;                     /* poly: its degree */
    const rt_blob_component *blob; /* blob: the caller's components; r1 the threshold */
    int ncomps;
    const rt_blob_node *btree;     /* blob: the caller's tree of them (rt_shape_blob_tree), or NULL */
    rt_prism *prism;               /* prism, lathe: the caller's (it must outlive the shape) */
    rt_sor *sor;                   /* sor: the caller's */
    rt_hfield *hfield;             /* height field: the caller's */
    rt_sweep *sweep;               /* sphere sweep: the caller's (it must outlive the shape) */
    rt_julia *julia;               /* julia fractal: the caller's */
} rt_shape;

RTDEF rt_result rt_shape_sphere(rt_shape *s, rt_vec3 centre, rt_real r);
RTDEF rt_result rt_shape_box(rt_shape *s, rt_vec3 corner1, rt_vec3 corner2);
RTDEF rt_result rt_shape_cylinder(rt_shape *s, rt_vec3 base, rt_vec3 cap, rt_real r, int open);
RTDEF rt_result rt_shape_cone(rt_shape *s, rt_vec3 base, rt_real r1, rt_vec3 cap, rt_real r2,
                              int open);
RTDEF rt_result rt_shape_disc(rt_shape *s, rt_vec3 centre, rt_vec3 normal, rt_real r,
                              rt_real hole);
RTDEF rt_result rt_shape_torus(rt_shape *s, rt_real major, rt_real minor);
RTDEF rt_result rt_shape_quadric(rt_shape *s, const rt_real coef[10]);
RTDEF rt_result rt_shape_transform(rt_shape *s, const rt_shape *child, const rt_real m[12]);
RTDEF rt_result rt_shape_poly(rt_shape *s, int order, const rt_real *coef);
RTDEF int rt_shape_poly_coefs(int order);
RTDEF rt_result rt_shape_blob(rt_shape *s, const rt_blob_component *c, int n, rt_real threshold);
/* Fills t[0..n) with the tree of c[0..n)'s boxes */
RTDEF rt_result rt_blob_tree(rt_blob_node *t, const rt_blob_component *c, int n);
/* Gives the blob s the tree t (rt_blob_tree of s's components, outliving s): a ray or a point
   then looks at the components near it only, with the same results as without it */
RTDEF rt_result rt_shape_blob_tree(rt_shape *s, const rt_blob_node *t);
/* Gives c its own transform m (3x4, row major: component space to the blob's), after any it
   has; RT_ERROR_DEGENERATE (c unchanged) where the result is singular or not finite. */
RTDEF rt_result rt_blob_component_transform(rt_blob_component *c, const double m[12]);
/* The field of c alone at p (in the blob's space): its share of the blob's field there */
RTDEF double rt_blob_component_field(const rt_blob_component *c, rt_vec3 p);
RTDEF rt_result rt_shape_prism(rt_shape *s, rt_prism *prism);
RTDEF rt_result rt_shape_superellipsoid(rt_shape *s, double e, double n);
RTDEF int rt_sweep_segments(int spline, int npoints);
RTDEF rt_result rt_shape_sphere_sweep(rt_shape *s, rt_sweep *sw, int spline, const double *points, int npoints);
RTDEF rt_result rt_shape_lathe(rt_shape *s, rt_prism *profile);
RTDEF rt_result rt_shape_sor(rt_shape *s, rt_sor *sor);
RTDEF rt_result rt_shape_hfield(rt_shape *s, rt_hfield *hf);
RTDEF rt_result rt_shape_julia(rt_shape *s, rt_julia *j);
RTDEF int rt_shape_intersect(const rt_shape *s, const rt_ray *ray, rt_user_hit *hits, int max);
RTDEF int rt_shape_inside(const rt_shape *s, rt_vec3 p);
RTDEF void rt_shape_desc(const rt_shape *s, int material, unsigned flags, rt_user_desc *d);
RTDEF rt_result rt_scene_add_shape(rt_scene *sc, const rt_shape *s, int material,
                                   unsigned flags, int *object);

#ifdef __cplusplus
}
#endif
#endif /* RT_INCLUDE_RT_SHAPES_H */

#ifdef RT_SHAPES_IMPLEMENTATION
#ifndef RT_SHAPES_IMPLEMENTATION_DONE
#define RT_SHAPES_IMPLEMENTATION_DONE

#include <float.h>
#include <math.h>
#include <stdlib.h>
#include <string.h>

#ifdef RT_FLOAT
#define RT__SH_EPS FLT_EPSILON
#else
#define RT__SH_EPS DBL_EPSILON
#endif
/* how near (relative to the coordinates) a height field's ray origin is to a triangle's plane
   when it lies on it: far above the rounding of an origin moved off a surface in world space */
#ifdef RT_FLOAT
#define RT__HF_ON_PLANE 1e-4
#else
#define RT__HF_ON_PLANE 1e-9
#endif
#define RT__SH_MAXHITS (RT_SHAPE_POLY_MAX_ORDER + 1)  /* a poly has at most its order */

/* The shapes compute in double whatever rt_real is. */
typedef struct rt__sv { double x, y, z; } rt__sv;
static rt__sv rt__sv_of(rt_vec3 a) { rt__sv r; r.x = a.x; r.y = a.y; r.z = a.z; return r; }
static rt_vec3 rt__sv_out(rt__sv a) { return rt_vec((rt_real)a.x, (rt_real)a.y, (rt_real)a.z); }
static rt__sv rt__sv_mk(double x, double y, double z) { rt__sv r; r.x = x; r.y = y; r.z = z; return r; }
static rt__sv rt__sv_add(rt__sv a, rt__sv b) { return rt__sv_mk(a.x + b.x, a.y + b.y, a.z + b.z); }
static rt__sv rt__sv_sub(rt__sv a, rt__sv b) { return rt__sv_mk(a.x - b.x, a.y - b.y, a.z - b.z); }
static rt__sv rt__sv_mul(rt__sv a, double s) { return rt__sv_mk(a.x * s, a.y * s, a.z * s); }
static double rt__sv_dot(rt__sv a, rt__sv b) { return a.x * b.x + a.y * b.y + a.z * b.z; }
static double rt__sv_len(rt__sv a) { return sqrt(rt__sv_dot(a, a)); }
static double rt__sv_max(rt__sv a)
{
    double x = fabs(a.x), y = fabs(a.y), z = fabs(a.z);
    return x > y ? (x > z ? x : z) : (y > z ? y : z);
}
static int rt__sh_finite(double x) { return x - x == 0; }
static int rt__sv_finite(rt__sv a) { return rt__sh_finite(a.x) && rt__sh_finite(a.y) && rt__sh_finite(a.z); }
static double rt__sh_gamma(int n) { double u = RT__SH_EPS * 0.5; return n * u / (1 - n * u); }

/* A hit being collected, in double. */
typedef struct rt__shit { double t; rt__sv p, n; double perr; int entering; uint32_t prim; } rt__shit;
typedef struct rt__shits { rt__shit h[RT__SH_MAXHITS]; int n; } rt__shits;

static void rt__sh_push(rt__shits *l, double t, rt__sv p, rt__sv n, double perr, int entering, uint32_t prim)
{
    rt__shit *h;
    if (l->n >= RT__SH_MAXHITS || !(t - t == 0)) return;
    h = &l->h[l->n++];
    h->t = t; h->p = p; h->n = n; h->perr = perr; h->entering = entering; h->prim = prim;
}

/* h written to *o if it lies in (tmin, tmax] and has a normal; 1 if it was. */
static int rt__sh_emit_one(const rt__shit *h, const rt_ray *ray, rt_user_hit *o)
{
    double nl = rt__sv_len(h->n);
    if (!(h->t > (double)ray->tmin) || !(h->t <= (double)ray->tmax) || !(nl > 0) || !rt__sh_finite(nl))
        return 0;
    o->t = (rt_real)h->t;
    o->p = rt__sv_out(h->p);
    o->n = rt__sv_out(rt__sv_mul(h->n, 1 / nl));
    o->perr = (rt_real)h->perr;
    o->entering = h->entering;
    o->prim = h->prim;
    return 1;
}

/* Sorted by t (stable), those in (tmin, tmax] written out. */
static int rt__sh_emit(rt__shits *l, const rt_ray *ray, rt_user_hit *out, int max)
{
    int i, j, k = 0;
    for (i = 1; i < l->n; i++) {
        rt__shit h = l->h[i];
        for (j = i; j > 0 && l->h[j - 1].t > h.t; j--) l->h[j] = l->h[j - 1];
        l->h[j] = h;
    }
    for (i = 0; i < l->n && k < max; i++) k += rt__sh_emit_one(&l->h[i], ray, &out[k]);
    return k;
}

/* Roots of a t^2 + 2 b t + c, the stable pair; 0, 1 or 2 (r[0] <= r[1]). */
static int rt__sh_quadratic(double a, double b, double c, double r[2])
{
    double disc, q;
    if (a == 0) {
        if (b == 0) return 0;
        r[0] = -c / (2 * b);
        return 1;
    }
    disc = b * b - a * c;
    if (!(disc >= 0)) return 0;
    q = -(b + (b < 0 ? -1 : 1) * sqrt(disc));
    if (q == 0) { r[0] = r[1] = 0; return 2; }
    r[0] = c / q; r[1] = q / a;
    if (r[0] > r[1]) { double t = r[0]; r[0] = r[1]; r[1] = t; }
    return 2;
}

/* The rounding of n operations in double (where the shapes compute, whatever rt_real is). */
static double rt__sh_dgamma(int n) { double u = DBL_EPSILON * 0.5; return n * u / (1 - n * u); }

/* How far a root found at s may be from the true one, given the true function's value
   there is at most res in magnitude, its slope fp and its second derivative fpp: the
   nearest root of the quadratic model res + fp x + fpp x^2 / 2 over the signs. Of a
   well separated root that is res / |fp| (to a factor 2); of two close roots (a ray near
   tangency: fp small) it grows to sqrt(2 res / |fpp|), a double root's sqrt of the
   rounding. */
static double rt__sh_root_dist(double fp, double fpp, double res)
{
    double a = fabs(fp), A = 0.5 * fabs(fpp), disc = a * a - 4 * A * res;
    if (!(res > 0)) return 0;
    if (!(A > 0)) return a > 0 ? res / a : 0;
    if (disc >= 0) return 2 * res / (a + sqrt(disc));
    return sqrt(res / A);
}

/* The second derivative of c (degree n) at x */
static double rt__sh_poly_d2(const double *c, int n, double x)
{
    double v = 0;
    int i;
    for (i = n; i >= 2; i--) v = v * x + (double)i * (i - 1) * c[i];
    return v;
}

/* The error left in a hit point projected onto the surface (along its normal) from a point
   dl from the true hit along the ray: the part across the normal, dl sin(angle), and the
   surface's curving away over it. fp is the cosine of the ray's angle with the normal and
   fpp the distance's second derivative along the ray, as above. */
static double rt__sh_moved(double fp, double fpp, double dl)
{
    double c2 = 1 - fp * fp;
    return dl * (sqrt(c2 > 0 ? c2 : 0) + 0.5 * fabs(fpp) * dl);
}

/* ---- polynomial roots: isolation by the derivative's roots, Newton inside a bracket ---- */
static double rt__sh_peval(const double *c, int n, double x)
{
    double v = c[n];
    int i;
    for (i = n - 1; i >= 0; i--) v = v * x + c[i];
    return v;
}

/* The one root of c (degree n, monotone on [a, b], fa = c(a) and fb = c(b) of opposite
   signs or fb = 0) in (a, b]: Newton's steps from the middle, with the value and the
   derivative in one Horner pass; a step that leaves the bracket bisects it instead. Newton
   most often closes in from one side, so the bracket's other end stays where it was: the
   search ends where a step no longer moves x (x is then the root to its rounding), not
   only at a bracket narrowed to a few ulps, which from that far end takes a bisection per
   bit. */
static double rt__sh_bracket(const double *c, int n, double a, double b, double fa, double fb)
{
    double x = 0.5 * (a + b), fx;
    int it;
    if (fb == 0) return b;
    for (it = 0; it < 200; it++) {
        double d = 0, nx;
        int i;
        fx = c[n];
        for (i = n - 1; i >= 0; i--) { d = d * x + fx; fx = fx * x + c[i]; }
        if (fx == 0) return x;
        if ((fx < 0) == (fa < 0)) { a = x; fa = fx; } else b = x;
        nx = d != 0 ? x - fx / d : 0.5 * (a + b);
        if (nx == x) return x;
        if (!(nx > a && nx < b)) nx = 0.5 * (a + b);   /* Newton left the bracket: bisect */
        if (nx == x || b - a <= 4 * DBL_EPSILON * (fabs(a) > fabs(b) ? fabs(a) : fabs(b))) return nx;
        x = nx;
    }
    return x;
}

/* The real roots of c (degree n <= RT_SHAPE_POLY_MAX_ORDER, c[n] != 0) in (lo, hi],
   ascending; returns their count. c is monotone between its derivative's roots: each
   stretch with a sign change holds one root. */
static int rt__sh_roots(const double *c, int n, double lo, double hi, double *roots)
{
    double dc[RT_SHAPE_POLY_MAX_ORDER], crit[RT_SHAPE_POLY_MAX_ORDER + 1];
    double a = lo, fa;
    int i, nc, k = 0;
    if (n < 1) return 0;
    if (n == 1) {
        double x = -c[0] / c[1];
        if (x > lo && x <= hi) { roots[0] = x; return 1; }
        return 0;
    }
    for (i = 0; i < n; i++) dc[i] = (i + 1) * c[i + 1];
    nc = rt__sh_roots(dc, n - 1, lo, hi, crit);
    crit[nc++] = hi;
    fa = rt__sh_peval(c, n, a);
    for (i = 0; i < nc; i++) {
        double b = crit[i], fb;
        if (!(b > a)) continue;
        fb = rt__sh_peval(c, n, b);
        /* a root at a belongs to the stretch before */
        if ((fb == 0 || (fa < 0) != (fb < 0)) && fa != 0) roots[k++] = rt__sh_bracket(c, n, a, b, fa, fb);
        a = b; fa = fb;
    }
    return k;
}

/* A bound on the magnitude of c's roots (degree n, c[n] != 0): Cauchy's, 1 + max |c_i / c_n|,
   or Fujiwara's, 2 max |c_{n-k} / c_n|^(1/k) (with c_0 / 2 for k = n), whichever is smaller.
   Fujiwara's is of the roots' own size where the leading coefficient is small (a ray almost
   along the cone where the degree drops), where Cauchy's is of their size to the n-th
   power; the smaller the root search's interval, the fewer its bisections. Widened past the
   rounding of its quotients and roots. */
static double rt__sh_root_bound(const double *c, int n)
{
    double cb = 0, fb = 0;
    int k;
    for (k = 1; k <= n; k++) {
        double q = fabs(c[n - k] / c[n]), r;
        if (q > cb) cb = q;
        if (k == n) q *= 0.5;
        r = k == 1 ? q : k == 2 ? sqrt(q) : k == 3 ? cbrt(q) : k == 4 ? sqrt(sqrt(q)) : pow(q, 1.0 / k);
        if (r > fb) fb = r;
    }
    cb += 1;
    fb *= 2 * (1 + 64 * DBL_EPSILON);
    return fb < cb ? fb : cb;
}

/* ---- constructors ---- */
static rt_result rt__sh_fail(rt_shape *s) { s->type = RT_SHAPE_NONE; return RT_ERROR_DEGENERATE; }

RTDEF rt_result rt_shape_sphere(rt_shape *s, rt_vec3 centre, rt_real r)
{
    if (!s) return RT_ERROR_INVALID_ARGUMENT;
    memset(s, 0, sizeof *s);
    if (!rt__sv_finite(rt__sv_of(centre)) || !rt__sh_finite(r) || !(r > 0)) return rt__sh_fail(s);
    s->type = RT_SHAPE_SPHERE; s->a = centre; s->r1 = r;
    return RT_OK;
}

RTDEF rt_result rt_shape_box(rt_shape *s, rt_vec3 c1, rt_vec3 c2)
{
    if (!s) return RT_ERROR_INVALID_ARGUMENT;
    memset(s, 0, sizeof *s);
    if (!rt__sv_finite(rt__sv_of(c1)) || !rt__sv_finite(rt__sv_of(c2))) return rt__sh_fail(s);
    s->type = RT_SHAPE_BOX;
    s->a = rt_vec(c1.x < c2.x ? c1.x : c2.x, c1.y < c2.y ? c1.y : c2.y, c1.z < c2.z ? c1.z : c2.z);
    s->b = rt_vec(c1.x < c2.x ? c2.x : c1.x, c1.y < c2.y ? c2.y : c1.y, c1.z < c2.z ? c2.z : c1.z);
    return RT_OK;
}

static rt_result rt__sh_axis(rt_shape *s, rt_vec3 base, rt_vec3 cap)
{
    rt__sv a = rt__sv_sub(rt__sv_of(cap), rt__sv_of(base));
    double l = rt__sv_len(a);
    if (!rt__sv_finite(rt__sv_of(base)) || !rt__sv_finite(rt__sv_of(cap)) || !(l > 0) || !rt__sh_finite(l))
        return RT_ERROR_DEGENERATE;
    s->a = base; s->b = cap;
    s->axis = rt__sv_out(rt__sv_mul(a, 1 / l));
    s->len = (rt_real)l;
    return RT_OK;
}

RTDEF rt_result rt_shape_cylinder(rt_shape *s, rt_vec3 base, rt_vec3 cap, rt_real r, int open)
{
    if (!s) return RT_ERROR_INVALID_ARGUMENT;
    memset(s, 0, sizeof *s);
    if (rt__sh_axis(s, base, cap) || !rt__sh_finite(r) || !(r > 0)) return rt__sh_fail(s);
    s->type = RT_SHAPE_CYLINDER; s->r1 = r; s->open = open != 0;
    return RT_OK;
}

RTDEF rt_result rt_shape_cone(rt_shape *s, rt_vec3 base, rt_real r1, rt_vec3 cap, rt_real r2, int open)
{
    if (!s) return RT_ERROR_INVALID_ARGUMENT;
    memset(s, 0, sizeof *s);
    if (rt__sh_axis(s, base, cap) || !rt__sh_finite(r1) || !rt__sh_finite(r2) || !(r1 >= 0) ||
        !(r2 >= 0) || !(r1 + r2 > 0))
        return rt__sh_fail(s);
    s->type = RT_SHAPE_CONE; s->r1 = r1; s->r2 = r2; s->open = open != 0;
    return RT_OK;
}

RTDEF rt_result rt_shape_disc(rt_shape *s, rt_vec3 centre, rt_vec3 normal, rt_real r, rt_real hole)
{
    rt__sv n = rt__sv_of(normal);
    double m = rt__sv_max(n);
    if (!s) return RT_ERROR_INVALID_ARGUMENT;
    memset(s, 0, sizeof *s);
    if (!rt__sv_finite(rt__sv_of(centre)) || !rt__sv_finite(n) || !(m > 0) || !rt__sh_finite(r) ||
        !rt__sh_finite(hole) || !(r > 0) || !(hole >= 0) || !(hole < r))
        return rt__sh_fail(s);
    n = rt__sv_mul(n, 1 / m);
    s->type = RT_SHAPE_DISC; s->a = centre; s->b = rt__sv_out(rt__sv_mul(n, 1 / rt__sv_len(n)));
    s->r1 = r; s->r2 = hole;
    return RT_OK;
}

RTDEF rt_result rt_shape_torus(rt_shape *s, rt_real major, rt_real minor)
{
    if (!s) return RT_ERROR_INVALID_ARGUMENT;
    memset(s, 0, sizeof *s);
    if (!rt__sh_finite(major) || !rt__sh_finite(minor) || !(minor > 0) || !(major >= 0)) return rt__sh_fail(s);
    s->type = RT_SHAPE_TORUS; s->r1 = major; s->r2 = minor;
    return RT_OK;
}

RTDEF rt_result rt_shape_quadric(rt_shape *s, const rt_real coef[10])
{
    int i, any = 0;
    if (!s || !coef) return RT_ERROR_INVALID_ARGUMENT;
    memset(s, 0, sizeof *s);
    for (i = 0; i < 10; i++) {
        if (!rt__sh_finite(coef[i])) return rt__sh_fail(s);
        s->q[i] = coef[i];
        if (i < 9 && coef[i] != 0) any = 1;
    }
    if (!any) return rt__sh_fail(s);
    s->type = RT_SHAPE_QUADRIC;
    s->linear = coef[0] == 0 && coef[1] == 0 && coef[2] == 0 && coef[3] == 0 && coef[4] == 0 && coef[5] == 0;
    return RT_OK;
}

static double rt__sh_fro(const double *m)
{
    return sqrt(m[0] * m[0] + m[1] * m[1] + m[2] * m[2] + m[4] * m[4] + m[5] * m[5] + m[6] * m[6] +
                m[8] * m[8] + m[9] * m[9] + m[10] * m[10]);
}

RTDEF rt_result rt_shape_transform(rt_shape *s, const rt_shape *child, const rt_real mr[12])
{
    double m[12], c[9], det, *iv;
    int i;
    if (!s || !child || !mr || child == s) return RT_ERROR_INVALID_ARGUMENT;
    if (child->type == RT_SHAPE_NONE) return RT_ERROR_INVALID_ARGUMENT;
    for (i = 0; i < 12; i++) {
        m[i] = mr[i];
        if (!rt__sh_finite(m[i])) { memset(s, 0, sizeof *s); return rt__sh_fail(s); }
    }
    if (child->type == RT_SHAPE_TRANSFORM) {
        /* M (C p + tc) + t = (M C) p + (M tc + t) */
        const double *k = child->m;
        double r[12];
        int row, col;
        for (row = 0; row < 3; row++) {
            for (col = 0; col < 4; col++)
                r[4 * row + col] = m[4 * row] * k[col] + m[4 * row + 1] * k[4 + col] + m[4 * row + 2] * k[8 + col];
            r[4 * row + 3] += m[4 * row + 3];
        }
        memcpy(m, r, sizeof m);
        child = child->child;
    }
    memset(s, 0, sizeof *s);
    /* the inverse by cofactors; only an exactly singular one is degenerate, as POV-Ray's (a
       box scaled by 1e-14 in x is still seen face on); a nearly singular one's large condition
       number widens its hits' error bounds */
    c[0] = m[5] * m[10] - m[6] * m[9]; c[1] = m[2] * m[9] - m[1] * m[10]; c[2] = m[1] * m[6] - m[2] * m[5];
    c[3] = m[6] * m[8] - m[4] * m[10]; c[4] = m[0] * m[10] - m[2] * m[8]; c[5] = m[2] * m[4] - m[0] * m[6];
    c[6] = m[4] * m[9] - m[5] * m[8]; c[7] = m[1] * m[8] - m[0] * m[9]; c[8] = m[0] * m[5] - m[1] * m[4];
    det = m[0] * c[0] + m[1] * c[3] + m[2] * c[6];
    if (!(det != 0)) return rt__sh_fail(s);
    iv = s->inv;
    for (i = 0; i < 3; i++) {
        iv[4 * i] = c[3 * i] / det; iv[4 * i + 1] = c[3 * i + 1] / det; iv[4 * i + 2] = c[3 * i + 2] / det;
        iv[4 * i + 3] = -(iv[4 * i] * m[3] + iv[4 * i + 1] * m[7] + iv[4 * i + 2] * m[11]);
    }
    for (i = 0; i < 12; i++)
        if (!rt__sh_finite(iv[i])) return rt__sh_fail(s);
    memcpy(s->m, m, sizeof m);
    s->mnorm = rt__sh_fro(s->m);
    s->invnorm = rt__sh_fro(s->inv);
    s->type = RT_SHAPE_TRANSFORM;
    s->child = child;
    return RT_OK;
}

/* ---- intersections; each pushes every hit of the line, rt__sh_emit keeps the interval's ---- */
static void rt__sh_sphere(const rt_shape *s, rt__sv o, rt__sv d, rt__shits *l)
{
    rt__sv c = rt__sv_of(s->a), f = rt__sv_sub(o, c);
    double r = s->r1, a = rt__sv_dot(d, d), b = rt__sv_dot(f, d), ff = rt__sv_dot(f, f), cc = ff - r * r, t[2];
    double disc = b * b - a * cc, ed, et, sn, lf = sqrt(ff), ld = sqrt(a);
    int k, n = rt__sh_quadratic(a, b, cc, t);
    if (s->points_on_ray && n == 2 && fabs(a - 1) < 1e-12) {
        rt__sv oc = rt__sv_sub(c, o);
        double ocs = rt__sv_dot(oc, oc), tca = rt__sv_dot(oc, d), hc2 = r * r - ocs + tca * tca;
        if (hc2 > 0) {
            double hc = sqrt(hc2);
            t[0] = tca - hc; t[1] = tca + hc;
        }
    }
    /* The roots' error: the discriminant's rounding, with that of f (a move of the line by
       its rounding), over its square root (or its own square root, near a tangent); the
       radial projection keeps the part of it across the ray's way in (sn the sine of the
       angle of incidence), large where the ray grazes the sphere. */
    ed = rt__sh_gamma(8) * (b * b + a * (ff + r * r)) +
         2 * (fabs(b) * ld + a * lf) * RT__SH_EPS * (rt__sv_max(o) + rt__sv_max(c));
    et = disc > 0 ? fmin(ed / (2 * sqrt(disc)), sqrt(ed)) : sqrt(ed);
    sn = a > 0 && r > 0 ? sqrt(fmax(1 - fmax(disc, 0) / (a * r * r), 0)) : 1;
    et = a > 0 ? ld * et / a * sn : 0;
    for (k = 0; k < n; k++) {
        rt__sv q = rt__sv_add(o, rt__sv_mul(d, t[k])), p = rt__sv_sub(q, c);
        double len = rt__sv_len(p);
        if (len > 0) p = rt__sv_mul(p, r / len);
        rt__sh_push(l, t[k], s->points_on_ray ? q : rt__sv_add(c, p), p,
                    rt__sh_gamma(16) * (r + rt__sv_max(c) + rt__sv_max(f)) + 2 * et, k == 0 && n == 2, 0);
    }
}

static double rt__sv_c(rt__sv a, int k) { return k == 0 ? a.x : k == 1 ? a.y : a.z; }
static rt__sv rt__sv_set(rt__sv a, int k, double v)
{
    if (k == 0) a.x = v; else if (k == 1) a.y = v; else a.z = v;
    return a;
}
static rt__sv rt__sv_axis(int k, double v) { return rt__sv_set(rt__sv_mk(0, 0, 0), k, v); }

static void rt__sh_box(const rt_shape *s, rt__sv o, rt__sv d, rt__shits *l)
{
    rt__sv lo = rt__sv_of(s->a), hi = rt__sv_of(s->b), p;
    double t0 = -DBL_MAX, t1 = DBL_MAX, v0 = 0, v1 = 0, e;
    int k, k0 = -1, k1 = -1, s0, s1;
    for (k = 0; k < 3; k++) {
        double ok = rt__sv_c(o, k), dk = rt__sv_c(d, k), a, b, va, vb;
        if (dk == 0) {
            if (ok < rt__sv_c(lo, k) || ok > rt__sv_c(hi, k)) return;
            continue;
        }
        a = (rt__sv_c(lo, k) - ok) / dk; b = (rt__sv_c(hi, k) - ok) / dk;
        va = rt__sv_c(lo, k); vb = rt__sv_c(hi, k);
        if (a > b) { double t = a; a = b; b = t; t = va; va = vb; vb = t; }
        if (a > t0) { t0 = a; k0 = k; v0 = va; }
        if (b < t1) { t1 = b; k1 = k; v1 = vb; }
    }
    if (!(t0 <= t1) || k0 < 0) return;
    e = rt__sh_gamma(4) * (rt__sv_max(lo) + rt__sv_max(hi));
    /* on the face: its coordinate exact; the normal faces against the ray where it enters */
    s0 = rt__sv_c(d, k0) < 0 ? 1 : -1;
    s1 = rt__sv_c(d, k1) < 0 ? -1 : 1;
    p = rt__sv_set(rt__sv_add(o, rt__sv_mul(d, t0)), k0, v0);
    rt__sh_push(l, t0, p, rt__sv_axis(k0, s0), e, 1, (uint32_t)(2 * k0 + (s0 > 0)));
    p = rt__sv_set(rt__sv_add(o, rt__sv_mul(d, t1)), k1, v1);
    rt__sh_push(l, t1, p, rt__sv_axis(k1, s1), e, 0, (uint32_t)(2 * k1 + (s1 > 0)));
}

/* Cylinder (r1 = r2) and cone: the side |f_perp + t d_perp| = rho(h), rho linear in the
   height h along the axis, for 0 <= h <= len; the caps unless open. */
static void rt__sh_cone(const rt_shape *s, rt__sv o, rt__sv d, rt__shits *l)
{
    rt__sv B = rt__sv_of(s->a), u = rt__sv_of(s->axis), f = rt__sv_sub(o, B);
    double L = s->len, r1 = s->r1, r2 = s->type == RT_SHAPE_CONE ? s->r2 : s->r1, k = (r2 - r1) / L;
    double h0 = rt__sv_dot(f, u), hd = rt__sv_dot(d, u);
    rt__sv fp = rt__sv_sub(f, rt__sv_mul(u, h0)), dp = rt__sv_sub(d, rt__sv_mul(u, hd));
    double rho0 = r1 + k * h0, rhod = k * hd, t[2];
    double e = rt__sh_gamma(32) * (rt__sv_max(B) + L + (r1 > r2 ? r1 : r2) + rt__sv_max(f));
    int i, n = rt__sh_quadratic(rt__sv_dot(dp, dp) - rhod * rhod, rt__sv_dot(fp, dp) - rho0 * rhod,
                                rt__sv_dot(fp, fp) - rho0 * rho0, t);
    for (i = 0; i < n; i++) {
        double h = h0 + t[i] * hd, rho = r1 + k * h, len;
        rt__sv q, p, rad, nn;
        if (!(h >= 0 && h <= L) || !(rho >= 0)) continue;
        p = rt__sv_add(o, rt__sv_mul(d, t[i]));
        h = rt__sv_dot(rt__sv_sub(p, B), u);
        rho = r1 + k * h;
        q = rt__sv_add(B, rt__sv_mul(u, h));
        rad = rt__sv_sub(p, q);
        len = rt__sv_len(rad);
        if (!(len > 0)) continue;              /* the apex */
        rad = rt__sv_mul(rad, 1 / len);
        p = rt__sv_add(q, rt__sv_mul(rad, rho));
        nn = rt__sv_sub(rad, rt__sv_mul(u, k));
        rt__sh_push(l, t[i], p, nn, e, rt__sv_dot(nn, d) < 0, 0);
    }
    if (!s->open && hd != 0) {
        int c;
        for (c = 0; c < 2; c++) {
            double hc = c ? L : 0, rc = c ? r2 : r1, tc = (hc - h0) / hd;
            rt__sv w = rt__sv_add(fp, rt__sv_mul(dp, tc)), p;
            if (!(rc > 0) || !(rt__sv_dot(w, w) <= rc * rc)) continue;
            p = rt__sv_add(o, rt__sv_mul(d, tc));
            p = rt__sv_sub(p, rt__sv_mul(u, rt__sv_dot(rt__sv_sub(p, B), u) - hc));
            rt__sh_push(l, tc, p, rt__sv_mul(u, c ? 1 : -1), e, c ? hd < 0 : hd > 0, (uint32_t)(1 + c));
        }
    }
}

static void rt__sh_disc(const rt_shape *s, rt__sv o, rt__sv d, rt__shits *l)
{
    rt__sv C = rt__sv_of(s->a), N = rt__sv_of(s->b), p, w;
    double nd = rt__sv_dot(N, d), t, w2;
    if (nd == 0) return;
    t = rt__sv_dot(rt__sv_sub(C, o), N) / nd;
    p = rt__sv_add(o, rt__sv_mul(d, t));
    p = rt__sv_sub(p, rt__sv_mul(N, rt__sv_dot(rt__sv_sub(p, C), N)));
    w = rt__sv_sub(p, C);
    w2 = rt__sv_dot(w, w);
    if (w2 > (double)s->r1 * s->r1 || w2 < (double)s->r2 * s->r2) return;
    rt__sh_push(l, t, p, N, rt__sh_gamma(16) * (rt__sv_max(C) + s->r1 + rt__sv_max(p)), nd < 0, 0);
}

/* A point P + s D of the torus's ray near its surface: the circle's point Q it is measured
   from, X - Q (nn, its length len), the distance's slope fp and second derivative fpp along
   the ray, the residual's bound res and the root's error bound dl. */
typedef struct rt__sh_tpt { double s, len, fp, fpp, res, dl; rt__sv Q, nn; int inner; } rt__sh_tpt;
static int rt__sh_torus_at(double R, double r, rt__sv P, rt__sv D, double s, rt__sh_tpt *o)
{
    rt__sv X = rt__sv_add(P, rt__sv_mul(D, s));
    double rho = sqrt(X.x * X.x + X.z * X.z), w = rho - R, de;
    /* the quartic is (|X - Q| - r) (|X + Q| - r) times positive factors, Q the circle's
       point nearest X: its roots lie at r from the nearest point (the tube) or, where r > R,
       from the farthest (a spindle's inner surface); the point is measured from the one
       whose distance is nearer r */
    o->Q = rho > 0 ? rt__sv_mk(X.x * R / rho, 0, X.z * R / rho) : rt__sv_mk(0, 0, 0);
    o->inner = 0;
    if (r > R && fabs(sqrt((rho + R) * (rho + R) + X.y * X.y) - r) < fabs(sqrt(w * w + X.y * X.y) - r)) {
        o->Q = rt__sv_mul(o->Q, -1);
        o->inner = 1;
        w = rho + R;
    }
    o->nn = rt__sv_sub(X, o->Q);
    o->len = rt__sv_len(o->nn);
    if (!(o->len > 0)) return 0;
    /* the circle's distance curves by 1 / len across the tube and by w / (len rho) around
       the axis; the residual with the rounding of X and of the ray's point P */
    de = rho > 0 ? (D.z * X.x - D.x * X.z) / rho : 0;
    o->s = s;
    o->fp = rt__sv_dot(o->nn, D) / o->len;
    o->fpp = (1 - o->fp * o->fp - de * de) / o->len + (rho > 0 ? w * de * de / (o->len * rho) : 0);
    o->res = fabs(o->len - r) + rt__sh_dgamma(16) * (rt__sv_max(P) + fabs(s) + R + r);
    o->dl = rt__sh_root_dist(o->fp, o->fpp, o->res);
    return 1;
}

static void rt__sh_torus(const rt_shape *s, rt__sv o, rt__sv d, double tmin, double tmax, rt__shits *l)
{
    double R = s->r1, r = s->r2, dn = rt__sv_len(d), bs[2], lo, hi, c[5], roots[4], g, pp, c0, e;
    rt__sv D, P;
    int i, n;
    if (!(dn > 0)) return;
    D = rt__sv_mul(d, 1 / dn);
    /* the stretch inside the bounding sphere, in distances s = t dn along the unit D */
    if (rt__sh_quadratic(1, rt__sv_dot(o, D), rt__sv_dot(o, o) - (R + r) * (R + r), bs) != 2) return;
    lo = bs[0]; hi = bs[1];
    if (tmin * dn > lo) lo = tmin * dn;
    if (tmax * dn < hi) hi = tmax * dn;
    if (!(hi > lo)) return;
    /* a margin below lo so that a root at lo itself is isolated too; the interval's roots
       are filtered by t at the end */
    {
        double m = 1e-9 * (R + r);
        lo -= m; hi += m;
    }
    P = rt__sv_add(o, rt__sv_mul(D, lo));
    g = rt__sv_dot(P, D); pp = rt__sv_dot(P, P); c0 = pp + R * R - r * r;
    c[4] = 1;
    c[3] = 4 * g;
    c[2] = 4 * g * g + 2 * c0 - 4 * R * R * (D.x * D.x + D.z * D.z);
    c[1] = 4 * g * c0 - 8 * R * R * (P.x * D.x + P.z * D.z);
    c[0] = c0 * c0 - 4 * R * R * (P.x * P.x + P.z * P.z);
    n = rt__sh_roots(c, 4, 0, hi - lo, roots);
    /* the error of the quartic next to the surface, as a distance: eps (R + r)^2 / r */
    e = 64 * RT__SH_EPS * ((R + r) * (R + r) / r + R + r);
    for (i = 0; i < n; i++) {
        rt__sh_tpt a, b;
        rt__sv X, nn;
        double rho;
        int it;
        if (!rt__sh_torus_at(R, r, P, D, roots[i], &a)) continue;
        /* Newton's steps on the distance, kept while they stay within the root's error
           bound and lower the residual: the quartic's root carries the rounding of its
           coefficients, of (R + r)^4 where the distance's is of R + r */
        for (it = 0; it < 3 && a.fp != 0; it++) {
            double st = (a.len - r) / a.fp;
            if (!(fabs(st) <= a.dl) || !rt__sh_torus_at(R, r, P, D, a.s - st, &b) || !(b.res < a.res)) break;
            a = b;
        }
        X = rt__sv_add(a.Q, rt__sv_mul(a.nn, r / a.len));
        /* POV-Ray's normal, from the circle's nearest point, also on a spindle's inner
           surface; that surface is inside the solid on both sides: the ray is in after it */
        rho = sqrt(X.x * X.x + X.z * X.z);
        nn = rt__sv_sub(X, rho > 0 ? rt__sv_mk(X.x * R / rho, 0, X.z * R / rho) : rt__sv_mk(0, 0, 0));
        if (!(rt__sv_len(nn) > 0)) nn = a.nn;
        rt__sh_push(l, (lo + a.s) / dn, X, nn, e + rt__sh_moved(a.fp, a.fpp, a.dl),
                    a.inner || rt__sv_dot(nn, D) < 0, 0);
    }
}

static double rt__sh_qeval(const rt_shape *s, rt__sv p, double *abssum, rt__sv *grad)
{
    const double *q = s->q;
    double x = p.x, y = p.y, z = p.z;
    if (s->linear) {
        /* the terms below without the zero ones: the same sums, bit for bit, for finite p */
        if (abssum) *abssum = fabs(q[6] * x) + fabs(q[7] * y) + fabs(q[8] * z) + fabs(q[9]);
        if (grad) *grad = rt__sv_mk(q[6], q[7], q[8]);
        return q[6] * x + q[7] * y + q[8] * z + q[9];
    }
    if (abssum)
        *abssum = fabs(q[0]) * x * x + fabs(q[1]) * y * y + fabs(q[2]) * z * z + fabs(q[3] * x * y) +
                  fabs(q[4] * x * z) + fabs(q[5] * y * z) + fabs(q[6] * x) + fabs(q[7] * y) + fabs(q[8] * z) +
                  fabs(q[9]);
    if (grad)
        *grad = rt__sv_mk(2 * q[0] * x + q[3] * y + q[4] * z + q[6], 2 * q[1] * y + q[3] * x + q[5] * z + q[7],
                          2 * q[2] * z + q[4] * x + q[5] * y + q[8]);
    return q[0] * x * x + q[1] * y * y + q[2] * z * z + q[3] * x * y + q[4] * x * z + q[5] * y * z +
           q[6] * x + q[7] * y + q[8] * z + q[9];
}

static void rt__sh_quadric(const rt_shape *s, rt__sv o, rt__sv d, double tmin, double tmax, rt__shits *l)
{
    const double *q = s->q;
    double a, b, c = rt__sh_qeval(s, o, NULL, NULL), t[2];
    int i, n;
    if (s->linear) {                   /* as below without the zero terms, bit for bit */
        a = 0;
        b = 0.5 * (q[6] * d.x + q[7] * d.y + q[8] * d.z);
    } else {
        a = q[0] * d.x * d.x + q[1] * d.y * d.y + q[2] * d.z * d.z + q[3] * d.x * d.y + q[4] * d.x * d.z +
            q[5] * d.y * d.z;
        b = q[0] * o.x * d.x + q[1] * o.y * d.y + q[2] * o.z * d.z +
            0.5 * (q[3] * (o.x * d.y + o.y * d.x) + q[4] * (o.x * d.z + o.z * d.x) + q[5] * (o.y * d.z + o.z * d.y) +
                   q[6] * d.x + q[7] * d.y + q[8] * d.z);
    }
    n = rt__sh_quadratic(a, b, c, t);
    for (i = 0; i < n; i++) {
        rt__sv p = rt__sv_add(o, rt__sv_mul(d, t[i])), gr;
        double sum, f, g2, e;
        if (!(t[i] > tmin) || !(t[i] <= tmax)) continue;   /* rt__sh_emit would drop it */
        f = rt__sh_qeval(s, p, &sum, &gr);
        g2 = rt__sv_dot(gr, gr);
        if (!(g2 > 0)) continue;
        p = rt__sv_sub(p, rt__sv_mul(gr, f / g2));   /* one Newton step onto the surface */
        f = rt__sh_qeval(s, p, &sum, &gr);
        g2 = rt__sv_dot(gr, gr);
        if (!(g2 > 0)) continue;
        e = 64 * RT__SH_EPS * (sum + fabs(f)) / sqrt(g2) + rt__sh_gamma(16) * rt__sv_max(p);
        rt__sh_push(l, t[i], p, gr, e, rt__sv_dot(gr, d) < 0, 0);
    }
}

/* ---- poly, cubic and quartic: POV-Ray's polynomial surfaces, any order up to 35 ---- */
RTDEF int rt_shape_poly_coefs(int order)
{
    if (order < 1 || order > RT_SHAPE_POLY_MAX_ORDER) return 0;
    return (order + 1) * (order + 2) * (order + 3) / 6;
}

RTDEF rt_result rt_shape_poly(rt_shape *s, int order, const rt_real *coef)
{
    int i, m, any = 0;
    if (!s || !coef) return RT_ERROR_INVALID_ARGUMENT;
    memset(s, 0, sizeof *s);
    if (order < 2 || order > RT_SHAPE_POLY_MAX_ORDER) return rt__sh_fail(s);
    m = rt_shape_poly_coefs(order);
    for (i = 0; i < m; i++) {
        if (!rt__sh_finite(coef[i])) return rt__sh_fail(s);
        if (i + 1 < m && coef[i] != 0) any = 1;
    }
    if (!any) return rt__sh_fail(s);
    s->type = RT_SHAPE_POLY; s->poly = coef; s->order = order;
    return RT_OK;
}

/* The polynomial at p by Horner's rule nested as POV-Ray orders the coefficients
   (x^i y^j z^k, i, then j, then k descending): sum_i x^i sum_j y^j sum_k c z^k; with the
   gradient, and the same sum of absolute values (the scale of its rounding). */
static double rt__sh_poly_eval(const rt_shape *s, rt__sv p, rt__sv *grad, double *abssum)
{
    const rt_real *c = s->poly;
    int n = s->order, i, j, k, idx = 0;
    double ax = fabs(p.x), ay = fabs(p.y), az = fabs(p.z);
    double S = 0, Sx = 0, Sy = 0, Sz = 0, Sa = 0;
    for (i = n; i >= 0; i--) {
        double R = 0, Ry = 0, Rz = 0, Ra = 0;
        for (j = n - i; j >= 0; j--) {
            double Q = 0, Qz = 0, Qa = 0;
            for (k = n - i - j; k >= 0; k--, idx++) {
                Qz = Qz * p.z + Q;
                Q = Q * p.z + (double)c[idx];
                Qa = Qa * az + fabs((double)c[idx]);
            }
            Ry = Ry * p.y + R; R = R * p.y + Q; Rz = Rz * p.y + Qz; Ra = Ra * ay + Qa;
        }
        Sx = Sx * p.x + S; S = S * p.x + R; Sy = Sy * p.x + Ry; Sz = Sz * p.x + Rz; Sa = Sa * ax + Ra;
    }
    if (grad) *grad = rt__sv_mk(Sx, Sy, Sz);
    if (abssum) *abssum = Sa;
    return S;
}

/* acc (degree deg) = acc * (a + b s) + add (degree deg + 1), for the polynomial in s */
static void rt__sh_lin_fma(double *acc, int deg, double a, double b, const double *add)
{
    int k;
    acc[deg + 1] = acc[deg] * b + add[deg + 1];
    for (k = deg; k > 0; k--) acc[k] = acc[k] * a + acc[k - 1] * b + add[k];
    acc[0] = acc[0] * a + add[0];
}

/* The polynomial along P + s D as c[0..n] in s, by the nested Horner rule of
   rt__sh_poly_eval on polynomials; e[] the same on absolute values (each coefficient's
   scale). */
static void rt__sh_poly_line(const rt_shape *s, rt__sv P, rt__sv D, double *c, double *e)
{
    const rt_real *co = s->poly;
    int n = s->order, i, j, k, idx = 0;
    double S[RT_SHAPE_POLY_MAX_ORDER + 1], R[RT_SHAPE_POLY_MAX_ORDER + 1], Q[RT_SHAPE_POLY_MAX_ORDER + 1];
    double Sa[RT_SHAPE_POLY_MAX_ORDER + 1], Ra[RT_SHAPE_POLY_MAX_ORDER + 1], Qa[RT_SHAPE_POLY_MAX_ORDER + 1];
    double zero[RT_SHAPE_POLY_MAX_ORDER + 1];
    double apx = fabs(P.x), apy = fabs(P.y), apz = fabs(P.z), adx = fabs(D.x), ady = fabs(D.y), adz = fabs(D.z);
    memset(zero, 0, sizeof zero);
    for (i = n; i >= 0; i--) {
        for (j = n - i; j >= 0; j--) {
            for (k = n - i - j; k >= 0; k--, idx++) {
                double cv = (double)co[idx];
                int deg = n - i - j - k;        /* Q's degree after this step */
                if (deg == 0) { Q[0] = cv; Qa[0] = fabs(cv); continue; }
                rt__sh_lin_fma(Q, deg - 1, P.z, D.z, zero);
                rt__sh_lin_fma(Qa, deg - 1, apz, adz, zero);
                Q[0] += cv; Qa[0] += fabs(cv);
            }
            /* R (degree n-i-j after) = R y + Q, Q of the same degree */
            if (j == n - i) { memcpy(R, Q, sizeof(double)); memcpy(Ra, Qa, sizeof(double)); continue; }
            rt__sh_lin_fma(R, n - i - j - 1, P.y, D.y, Q);
            rt__sh_lin_fma(Ra, n - i - j - 1, apy, ady, Qa);
        }
        if (i == n) { S[0] = R[0]; Sa[0] = Ra[0]; continue; }
        rt__sh_lin_fma(S, n - i - 1, P.x, D.x, R);
        rt__sh_lin_fma(Sa, n - i - 1, apx, adx, Ra);
    }
    memcpy(c, S, (size_t)(n + 1) * sizeof(double));
    memcpy(e, Sa, (size_t)(n + 1) * sizeof(double));
}

static void rt__sh_poly(const rt_shape *s, rt__sv o, rt__sv d, double tmin, double tmax, rt__shits *l)
{
    double c[RT_SHAPE_POLY_MAX_ORDER + 1], e[RT_SHAPE_POLY_MAX_ORDER + 1], roots[RT_SHAPE_POLY_MAX_ORDER];
    double dn = rt__sv_len(d), s0, lo, hi, B, g;
    int n = s->order, i, nr;
    rt__sv D, P;
    if (!(dn > 0)) return;
    D = rt__sv_mul(d, 1 / dn);
    /* in distances s from the ray's point nearest the object's origin, where the shape's
       features are: the coefficients are then of the shape's own scale */
    s0 = -rt__sv_dot(o, D);
    P = rt__sv_add(o, rt__sv_mul(D, s0));
    rt__sh_poly_line(s, P, D, c, e);
    /* leading coefficients that are 0 within their rounding lower the degree (the line's
       direction is on the cone of the highest terms' zeros) */
    g = rt__sh_gamma(8 * n + 8);
    while (n > 0 && !(fabs(c[n]) > g * e[n])) n--;
    if (n == 0) return;
    B = rt__sh_root_bound(c, n);
    lo = tmin * dn - s0; hi = tmax * dn - s0;
    if (lo < -B) lo = -B;
    if (hi > B) hi = B;
    if (!(hi > lo)) return;
    nr = rt__sh_roots(c, n, lo, hi, roots);
    for (i = 0; i < nr; i++) {
        rt__sv X, gr;
        double sr = roots[i], sum, f, g2, gl, fp, fpp, res, dl, err;
        int it;
        for (it = 0;; it++) {
            /* the root's error bound from the polynomial's residual at the point (with its
               rounding, at most 2n + 3 per term in the nested Horner rule, and that of the
               line's point), slope and curvature along the ray */
            rt__sv Y = rt__sv_add(P, rt__sv_mul(D, sr)), gy;
            double sy, fy = rt__sh_poly_eval(s, Y, &gy, &sy), gly = rt__sv_len(gy), ry, dly, fpy = rt__sv_dot(gy, D);
            ry = fabs(fy) + rt__sh_dgamma(2 * s->order + 4) * sy + gly * rt__sh_dgamma(16) * (rt__sv_max(P) + fabs(sr));
            dly = rt__sh_root_dist(fpy, rt__sh_poly_d2(c, n, sr), ry);
            if (it > 0 && !(ry < res && fabs(sr - roots[i]) <= dl)) { sr = roots[i]; break; }
            X = Y; gr = gy; f = fy; sum = sy; gl = gly; fp = fpy; res = ry; dl = dly; roots[i] = sr;
            /* Newton's steps along the ray while they stay within the bound and lower the
               residual: the line's coefficients carry more rounding than the value at X */
            if (it == 3 || fp == 0) break;
            sr -= f / fp;
        }
        if (!(gl > 0)) continue;               /* a singular point: no normal */
        fpp = rt__sh_poly_d2(c, n, sr) / gl;
        fp /= gl;
        X = rt__sv_sub(X, rt__sv_mul(gr, f / (gl * gl)));   /* one Newton step onto the surface */
        f = rt__sh_poly_eval(s, X, &gr, &sum);
        g2 = rt__sv_dot(gr, gr);
        if (!(g2 > 0)) continue;
        /* the evaluation's rounding as a distance, at X and at a ray origin next to it, and
           the root's error across the normal */
        err = rt__sh_gamma(16 * s->order + 16) * (sum + fabs(f)) / sqrt(g2) + rt__sh_gamma(16) * rt__sv_max(X) +
              rt__sh_moved(fp, fpp, dl);
        rt__sh_push(l, (s0 + sr) / dn, X, gr, err, rt__sv_dot(gr, D) < 0, 0);
    }
}

/* ---- blob: POV-Ray's field of sphere and cylinder components ---- */
RTDEF rt_result rt_shape_blob(rt_shape *s, const rt_blob_component *c, int n, rt_real threshold)
{
    int i, pos = 0;
    if (!s || (!c && n > 0)) return RT_ERROR_INVALID_ARGUMENT;
    memset(s, 0, sizeof *s);
    if (n < 1 || !rt__sh_finite(threshold) || !(threshold > 0)) return rt__sh_fail(s);
    for (i = 0; i < n; i++) {
        if (!rt__sv_finite(rt__sv_of(c[i].a)) || !rt__sh_finite(c[i].radius) || !(c[i].radius > 0) ||
            !rt__sh_finite(c[i].strength))
            return rt__sh_fail(s);
        if (c[i].type == RT_BLOB_CYLINDER) {
            if (!rt__sv_finite(rt__sv_of(c[i].b)) || !(rt__sv_len(rt__sv_sub(rt__sv_of(c[i].b), rt__sv_of(c[i].a))) > 0))
                return rt__sh_fail(s);
        } else if (c[i].type != RT_BLOB_SPHERE) {
            return rt__sh_fail(s);
        }
        pos += c[i].strength > 0;
    }
    if (!pos) return rt__sh_fail(s);   /* no positive field: nothing reaches the threshold */
    s->type = RT_SHAPE_BLOB; s->blob = c; s->ncomps = n; s->r1 = threshold;
    return RT_OK;
}

static rt__sv rt__sh_apply(const double *m, rt__sv p, int point);

RTDEF rt_result rt_blob_component_transform(rt_blob_component *c, const double mt[12])
{
    double m[12], iv[12], cf[9], det;
    int i, row, col;
    if (!c || !mt) return RT_ERROR_INVALID_ARGUMENT;
    for (row = 0; row < 3; row++)      /* mt after c's own */
        for (col = 0; col < 4; col++) {
            if (!c->xf) { m[4 * row + col] = mt[4 * row + col]; continue; }
            m[4 * row + col] = mt[4 * row] * c->m[col] + mt[4 * row + 1] * c->m[4 + col] + mt[4 * row + 2] * c->m[8 + col] +
                               (col == 3 ? mt[4 * row + 3] : 0);
        }
    cf[0] = m[5] * m[10] - m[6] * m[9]; cf[1] = m[2] * m[9] - m[1] * m[10]; cf[2] = m[1] * m[6] - m[2] * m[5];
    cf[3] = m[6] * m[8] - m[4] * m[10]; cf[4] = m[0] * m[10] - m[2] * m[8]; cf[5] = m[2] * m[4] - m[0] * m[6];
    cf[6] = m[4] * m[9] - m[5] * m[8]; cf[7] = m[1] * m[8] - m[0] * m[9]; cf[8] = m[0] * m[5] - m[1] * m[4];
    det = m[0] * cf[0] + m[1] * cf[3] + m[2] * cf[6];
    if (!(det != 0)) return RT_ERROR_DEGENERATE;
    for (i = 0; i < 3; i++) {
        iv[4 * i] = cf[3 * i] / det; iv[4 * i + 1] = cf[3 * i + 1] / det; iv[4 * i + 2] = cf[3 * i + 2] / det;
        iv[4 * i + 3] = -(iv[4 * i] * m[3] + iv[4 * i + 1] * m[7] + iv[4 * i + 2] * m[11]);
    }
    for (i = 0; i < 12; i++)
        if (!rt__sh_finite(m[i]) || !rt__sh_finite(iv[i])) return RT_ERROR_DEGENERATE;
    memcpy(c->m, m, sizeof m);
    memcpy(c->inv, iv, sizeof iv);
    c->xf = 1;
    return RT_OK;
}

/* The box of the component's support (where its field is not 0), in the blob's space */
static void rt__sh_blob_cbox(const rt_blob_component *c, rt__sv *lo, rt__sv *hi)
{
    rt__sv a = rt__sv_of(c->a), b = c->type == RT_BLOB_CYLINDER ? rt__sv_of(c->b) : a;
    rt__sv cl = rt__sv_mk(0, 0, 0), ch = cl;
    double r = c->radius;
    int j, k;
    for (k = 0; k < 3; k++) {
        cl = rt__sv_set(cl, k, (rt__sv_c(a, k) < rt__sv_c(b, k) ? rt__sv_c(a, k) : rt__sv_c(b, k)) - r);
        ch = rt__sv_set(ch, k, (rt__sv_c(a, k) > rt__sv_c(b, k) ? rt__sv_c(a, k) : rt__sv_c(b, k)) + r);
    }
    if (!c->xf) { *lo = cl; *hi = ch; return; }
    *lo = rt__sv_mk(DBL_MAX, DBL_MAX, DBL_MAX); *hi = rt__sv_mk(-DBL_MAX, -DBL_MAX, -DBL_MAX);
    for (j = 0; j < 8; j++) {          /* a transformed one's: its box's corners' */
        rt__sv q = rt__sh_apply(c->m, rt__sv_mk(j & 1 ? ch.x : cl.x, j & 2 ? ch.y : cl.y, j & 4 ? ch.z : cl.z), 1);
        for (k = 0; k < 3; k++) {
            if (rt__sv_c(q, k) < rt__sv_c(*lo, k)) *lo = rt__sv_set(*lo, k, rt__sv_c(q, k));
            if (rt__sv_c(q, k) > rt__sv_c(*hi, k)) *hi = rt__sv_set(*hi, k, rt__sv_c(q, k));
        }
    }
}

/* The tree's order along one axis: by the boxes' centres, ties by the component (so that the
   tree does not depend on the sort) */
static int rt__sh_bcmp(const rt_blob_node *a, const rt_blob_node *b, int k)
{
    double ca = a->box[0][k] + a->box[1][k], cb = b->box[0][k] + b->box[1][k];
    if (ca != cb) return ca < cb ? -1 : 1;
    return (a->comp > b->comp) - (a->comp < b->comp);
}
static int rt__sh_bcmp0(const void *a, const void *b) { return rt__sh_bcmp((const rt_blob_node *)a, (const rt_blob_node *)b, 0); }
static int rt__sh_bcmp1(const void *a, const void *b) { return rt__sh_bcmp((const rt_blob_node *)a, (const rt_blob_node *)b, 1); }
static int rt__sh_bcmp2(const void *a, const void *b) { return rt__sh_bcmp((const rt_blob_node *)a, (const rt_blob_node *)b, 2); }

static void rt__sh_bsubtree(rt_blob_node *t, int a, int b)
{
    static int (*const cmp[3])(const void *, const void *) = { rt__sh_bcmp0, rt__sh_bcmp1, rt__sh_bcmp2 };
    double lo[3], hi[3];
    int i, k, m, axis = 0;
    rt_blob_node *q;
    if (b - a < 1) return;
    for (k = 0; k < 3; k++) { lo[k] = DBL_MAX; hi[k] = -DBL_MAX; }
    for (i = a; i < b; i++)
        for (k = 0; k < 3; k++) {
            double c = t[i].box[0][k] + t[i].box[1][k];
            if (c < lo[k]) lo[k] = c;
            if (c > hi[k]) hi[k] = c;
        }
    for (k = 1; k < 3; k++) if (hi[k] - lo[k] > hi[axis] - lo[axis]) axis = k;
    qsort(t + a, (size_t)(b - a), sizeof *t, cmp[axis]);
    m = a + (b - a) / 2;
    rt__sh_bsubtree(t, a, m);
    rt__sh_bsubtree(t, m + 1, b);
    q = &t[m];
    q->axis = axis;
    memcpy(q->sub, q->box, sizeof q->sub);
    for (i = 0; i < 2; i++) {
        const rt_blob_node *c;
        if (i == 0 ? m == a : m + 1 == b) continue;
        c = &t[i == 0 ? a + (m - a) / 2 : m + 1 + (b - m - 1) / 2];
        for (k = 0; k < 3; k++) {
            if (c->sub[0][k] < q->sub[0][k]) q->sub[0][k] = c->sub[0][k];
            if (c->sub[1][k] > q->sub[1][k]) q->sub[1][k] = c->sub[1][k];
        }
    }
}

RTDEF rt_result rt_blob_tree(rt_blob_node *t, const rt_blob_component *c, int n)
{
    int i, k;
    if (!t || !c || n < 1) return RT_ERROR_INVALID_ARGUMENT;
    for (i = 0; i < n; i++) {
        rt__sv lo, hi;
        rt__sh_blob_cbox(&c[i], &lo, &hi);
        t[i].comp = i;
        for (k = 0; k < 3; k++) {
            double a = rt__sv_c(lo, k), b = rt__sv_c(hi, k), e = 1e-9 * (fabs(a) + fabs(b)) + 1e-12;
            t[i].box[0][k] = a - e; t[i].box[1][k] = b + e;
        }
    }
    rt__sh_bsubtree(t, 0, n);
    return RT_OK;
}

RTDEF rt_result rt_shape_blob_tree(rt_shape *s, const rt_blob_node *t)
{
    if (!s || !t || s->type != RT_SHAPE_BLOB) return RT_ERROR_INVALID_ARGUMENT;
    s->btree = t;
    return RT_OK;
}

/* The components whose boxes the ray o + s d meets for s in [lo, hi] (d = 0: those whose
   boxes hold the point o), each box widened by pad, which is more than the rounding of
   the components' own tests (theirs in their space, these in the blob's) */
typedef struct rt__bwalk {
    const rt_blob_node *t;
    double o[3], d[3], inv[3], lo, hi, pad;
    int *ix, n, cap;
} rt__bwalk;

static int rt__sh_bmeets(const rt__bwalk *w, const double b[2][3])
{
    double lo = w->lo, hi = w->hi;
    int k;
    for (k = 0; k < 3; k++) {
        double l = b[0][k] - w->pad, h = b[1][k] + w->pad, t0, t1;
        if (w->d[k] == 0) {
            if (w->o[k] < l || w->o[k] > h) return 0;
            continue;
        }
        t0 = (l - w->o[k]) * w->inv[k]; t1 = (h - w->o[k]) * w->inv[k];
        if (t0 > t1) { double u = t0; t0 = t1; t1 = u; }
        if (t0 > lo) lo = t0;
        if (t1 < hi) hi = t1;
        if (lo > hi) return 0;
    }
    return 1;
}

static void rt__sh_bwalk(rt__bwalk *w, int a, int b)
{
    while (a < b) {
        int m = a + (b - a) / 2;
        const rt_blob_node *q = &w->t[m];
        if (!rt__sh_bmeets(w, q->sub)) return;
        if (rt__sh_bmeets(w, q->box)) {
            if (w->n < w->cap) w->ix[w->n] = q->comp;
            w->n++;
        }
        rt__sh_bwalk(w, a, m);
        a = m + 1;
    }
}

static int rt__sh_icmp(const void *a, const void *b)
{
    int x = *(const int *)a, y = *(const int *)b;
    return (x > y) - (x < y);
}

#define RT__SH_BLOB_NEAR 64        /* components near a ray or point, on the stack; more take the heap */

/* The components near the ray (or point, d = 0), in their order, in buf or (more than
   RT__SH_BLOB_NEAR) in *heap, which the caller frees; all of them (*ix NULL) without a tree
   or without memory. Returns how many. */
static int rt__sh_blob_gather(const rt_shape *s, rt__sv o, rt__sv d, double lo, double hi, int *buf, int **heap, const int **ix)
{
    rt__bwalk w;
    int i, j;
    *heap = NULL; *ix = NULL;
    if (!s->btree) return s->ncomps;
    w.t = s->btree;
    w.o[0] = o.x; w.o[1] = o.y; w.o[2] = o.z;
    w.d[0] = d.x; w.d[1] = d.y; w.d[2] = d.z;
    for (i = 0; i < 3; i++) w.inv[i] = w.d[i] != 0 ? 1 / w.d[i] : 0;
    w.lo = lo; w.hi = hi;
    w.pad = 1e-8 * (1 + rt__sv_max(o));
    w.ix = buf; w.n = 0; w.cap = RT__SH_BLOB_NEAR;
    rt__sh_bwalk(&w, 0, s->ncomps);
    if (w.n > w.cap) {
        *heap = (int *)malloc((size_t)w.n * sizeof **heap);
        if (!*heap) return s->ncomps;
        w.ix = *heap; w.cap = w.n; w.n = 0;
        rt__sh_bwalk(&w, 0, s->ncomps);
    }
    if (w.n > 16) {
        qsort(w.ix, (size_t)w.n, sizeof *w.ix, rt__sh_icmp);
    } else {
        for (i = 1; i < w.n; i++) {
            int v = w.ix[i];
            for (j = i; j > 0 && w.ix[j - 1] > v; j--) w.ix[j] = w.ix[j - 1];
            w.ix[j] = v;
        }
    }
    *ix = w.ix;
    return w.n;
}

/* One component's nearest point to p (its centre, or on a cylinder's axis segment) */
static rt__sv rt__sh_blob_near(const rt_blob_component *c, rt__sv p)
{
    rt__sv A = rt__sv_of(c->a), ax, f;
    double L2, h;
    if (c->type != RT_BLOB_CYLINDER) return A;
    ax = rt__sv_sub(rt__sv_of(c->b), A);
    f = rt__sv_sub(p, A);
    L2 = rt__sv_dot(ax, ax);
    h = rt__sv_dot(f, ax) / L2;
    if (h <= 0) return A;
    if (h >= 1) return rt__sv_of(c->b);
    return rt__sv_add(A, rt__sv_mul(ax, h));
}

RTDEF double rt_blob_component_field(const rt_blob_component *c, rt_vec3 pw)
{
    rt__sv p = rt__sv_of(pw), w;
    double q;
    if (c->xf) p = rt__sh_apply(c->inv, p, 1);
    w = rt__sv_sub(p, rt__sh_blob_near(c, p));
    q = rt__sv_dot(w, w) / ((double)c->radius * c->radius);
    return q < 1 ? c->strength * (1 - q) * (1 - q) : 0;
}

/* The field less the threshold at p, its gradient, and the sum of the terms' magnitudes */
static double rt__sh_blob_eval(const rt_shape *s, rt__sv p, rt__sv *grad, double *abssum)
{
    double F = -(double)s->r1, sum = s->r1;
    rt__sv g = rt__sv_mk(0, 0, 0);
    int buf[RT__SH_BLOB_NEAR], *heap, i, n;
    const int *ix;
    n = rt__sh_blob_gather(s, p, rt__sv_mk(0, 0, 0), -DBL_MAX, DBL_MAX, buf, &heap, &ix);
    for (i = 0; i < n; i++) {
        const rt_blob_component *c = &s->blob[ix ? ix[i] : i];
        rt__sv pc = c->xf ? rt__sh_apply(c->inv, p, 1) : p, w = rt__sv_sub(pc, rt__sh_blob_near(c, pc)), gc;
        double R2 = (double)c->radius * c->radius, q = rt__sv_dot(w, w) / R2, k;
        if (!(q < 1)) continue;
        k = 1 - q;
        F += c->strength * k * k;
        sum += fabs((double)c->strength);
        gc = rt__sv_mul(w, -4 * c->strength * k / R2);
        if (c->xf)                     /* the gradient goes by the inverse's transpose */
            gc = rt__sv_mk(c->inv[0] * gc.x + c->inv[4] * gc.y + c->inv[8] * gc.z,
                           c->inv[1] * gc.x + c->inv[5] * gc.y + c->inv[9] * gc.z,
                           c->inv[2] * gc.x + c->inv[6] * gc.y + c->inv[10] * gc.z);
        g = rt__sv_add(g, gc);
    }
    free(heap);
    if (grad) *grad = g;
    if (abssum) *abssum = sum;
    return F;
}

/* A stretch of the ray where one component's distance is |w + s v| (s from the ray's
   start): its contribution there is strength (1 - |w + s v|^2 / R^2)^2. */
typedef struct rt__bpiece { double s0, s1; rt__sv w, v; double R2, str; } rt__bpiece;

/* The part of [s0, s1] where |w + s v| < R, if any */
static void rt__sh_bpiece(rt__bpiece *pc, int *np, int cap, double s0, double s1, rt__sv w, rt__sv v, double R2, double str)
{
    double t[2];
    if (*np >= cap || !(s1 > s0)) return;
    if (rt__sv_dot(v, v) == 0) {        /* along a cylinder's axis: a constant distance */
        if (!(rt__sv_dot(w, w) < R2)) return;
        t[0] = -DBL_MAX; t[1] = DBL_MAX;
    } else if (rt__sh_quadratic(rt__sv_dot(v, v), rt__sv_dot(w, v), rt__sv_dot(w, w) - R2, t) != 2) {
        return;
    }
    if (t[0] > s0) s0 = t[0];
    if (t[1] < s1) s1 = t[1];
    if (!(s1 > s0)) return;
    pc[*np].s0 = s0; pc[*np].s1 = s1; pc[*np].w = w; pc[*np].v = v; pc[*np].R2 = R2; pc[*np].str = str;
    (*np)++;
}

static int rt__sh_dcmp(const void *a, const void *b)
{
    double x = *(const double *)a, y = *(const double *)b;
    return x < y ? -1 : x > y;
}

/* Each component's stretches along the unit D in (lo, hi]: a sphere's one, a cylinder's
   three (its base's half-sphere, its body, its cap's half-sphere: the field of the distance
   to the axis segment). Returns how many, or -1 where more than cap. A transformed
   component's are found in its own space, where the ray's direction is no longer of unit
   length but its distances are the same. The components looked at are ix[0..n) (all of
   them where ix is NULL). */
static int rt__sh_blob_pieces(const rt_shape *s, const int *ix, int n, rt__sv ow, rt__sv Dw, double lo, double hi,
                              rt__bpiece *pc, int cap)
{
    int i, np = 0;
    for (i = 0; i < n; i++) {
        const rt_blob_component *c = &s->blob[ix ? ix[i] : i];
        double R2 = (double)c->radius * c->radius, str = c->strength;
        rt__sv o = c->xf ? rt__sh_apply(c->inv, ow, 1) : ow, D = c->xf ? rt__sh_apply(c->inv, Dw, 0) : Dw;
        rt__sv A = rt__sv_of(c->a), f = rt__sv_sub(o, A);
        if (np + 3 > cap) return -1;
        if (c->type != RT_BLOB_CYLINDER) {
            rt__sh_bpiece(pc, &np, cap, lo, hi, f, D, R2, str);
        } else {
            rt__sv ax = rt__sv_sub(rt__sv_of(c->b), A), u, wp, vp, fb = rt__sv_sub(o, rt__sv_of(c->b));
            double L = rt__sv_len(ax), h0, hd, sa, sb;
            int base_first;
            u = rt__sv_mul(ax, 1 / L);
            h0 = rt__sv_dot(f, u); hd = rt__sv_dot(D, u);
            base_first = hd > 0 || (hd == 0 && h0 < 0);
            if (hd != 0) {
                sa = (0 - h0) / hd; sb = (L - h0) / hd;
                if (sa > sb) { double t = sa; sa = sb; sb = t; }
            } else if (h0 >= 0 && h0 <= L) {
                sa = -DBL_MAX; sb = DBL_MAX;
            } else {
                sa = sb = DBL_MAX;             /* beyond one end all along */
            }
            wp = rt__sv_sub(f, rt__sv_mul(u, h0)); vp = rt__sv_sub(D, rt__sv_mul(u, hd));
            rt__sh_bpiece(pc, &np, cap, lo, sa < hi ? sa : hi, base_first ? f : fb, D, R2, str);
            rt__sh_bpiece(pc, &np, cap, sa > lo ? sa : lo, sb < hi ? sb : hi, wp, vp, R2, str);
            rt__sh_bpiece(pc, &np, cap, sb > lo ? sb : lo, hi, base_first ? fb : f, D, R2, str);
        }
    }
    return np;
}

/* Between two consecutive ends of the stretches the active set is fixed and the field is a
   quartic in the distance: each such interval is solved on its own, as POV-Ray does, with
   the roots isolated by rt__sh_roots. */
static void rt__sh_blob_solve(const rt_shape *s, rt__sv o, rt__sv D, double dn, double lo, double hi,
                              const rt__bpiece *pc, int np, double *ends, rt__shits *l)
{
    int j, ne = 0;
    for (j = 0; j < np; j++) { ends[ne++] = pc[j].s0; ends[ne++] = pc[j].s1; }
    qsort(ends, (size_t)ne, sizeof *ends, rt__sh_dcmp);
    for (j = 0; j + 1 < ne; j++) {
        double a = ends[j], b = ends[j + 1], c[5] = { 0, 0, 0, 0, 0 }, e[5] = { 0, 0, 0, 0, 0 }, roots[4];
        int k, n = 4, nr, active = 0;
        if (!(b > a)) continue;
        c[0] = -(double)s->r1; e[0] = s->r1;
        for (k = 0; k < np; k++) {
            const rt__bpiece *p = &pc[k];
            rt__sv w;
            double A, B, C, r2 = 1 / p->R2, st = p->str, as = fabs(st);
            if (!(p->s0 <= a && p->s1 >= b)) continue;
            active += st > 0;
            w = rt__sv_add(p->w, rt__sv_mul(p->v, a));
            A = rt__sv_dot(p->v, p->v) * r2; B = rt__sv_dot(w, p->v) * r2; C = rt__sv_dot(w, w) * r2;
            /* st (1 - q)^2 with q = A u^2 + 2 B u + C, u = s - a */
            c[4] += st * A * A; c[3] += st * 4 * A * B; c[2] += st * (4 * B * B + 2 * A * C - 2 * A);
            c[1] += st * (4 * B * C - 4 * B); c[0] += st * (1 - 2 * C + C * C);
            e[4] += as * A * A; e[3] += as * 4 * A * fabs(B); e[2] += as * (4 * B * B + 2 * A * C + 2 * A);
            e[1] += as * (4 * fabs(B) * C + 4 * fabs(B)); e[0] += as * (1 + 2 * C + C * C);
        }
        if (!active) continue;             /* only negative fields: below the threshold */
        while (n > 0 && !(fabs(c[n]) > rt__sh_gamma(64) * e[n])) n--;
        if (n == 0) continue;
        nr = rt__sh_roots(c, n, 0, b - a, roots);
        for (k = 0; k < nr; k++) {
            double sv = a + roots[k], f, g2, sum, err;
            rt__sv X = rt__sv_add(o, rt__sv_mul(D, sv)), gr;
            if (!(sv > lo && sv <= hi)) continue;
            f = rt__sh_blob_eval(s, X, &gr, &sum);
            g2 = rt__sv_dot(gr, gr);
            if (!(g2 > 0)) continue;
            X = rt__sv_sub(X, rt__sv_mul(gr, f / g2));   /* one Newton step onto the surface */
            f = rt__sh_blob_eval(s, X, &gr, &sum);
            g2 = rt__sv_dot(gr, gr);
            if (!(g2 > 0)) continue;
            err = rt__sh_gamma(32 + 8 * s->ncomps) * (sum + fabs(f)) / sqrt(g2) + rt__sh_gamma(16) * rt__sv_max(X);
            /* the normal is minus the field's gradient (outward: the field falls) */
            rt__sh_push(l, sv / dn, X, rt__sv_mul(gr, -1), err, rt__sv_dot(gr, D) > 0, 0);
        }
    }
}

#define RT__SH_BLOB_PIECES 48      /* on the stack; more take the heap */

static void rt__sh_blob(const rt_shape *s, rt__sv o, rt__sv d, double tmin, double tmax, rt__shits *l)
{
    rt__bpiece buf[RT__SH_BLOB_PIECES];
    double ends[2 * RT__SH_BLOB_PIECES], dn = rt__sv_len(d), lo, hi;
    rt__sv D;
    int np, n, ibuf[RT__SH_BLOB_NEAR], *iheap;
    const int *ix;
    if (!(dn > 0)) return;
    D = rt__sv_mul(d, 1 / dn);
    lo = tmin * dn; hi = tmax * dn;
    n = rt__sh_blob_gather(s, o, D, lo, hi, ibuf, &iheap, &ix);
    np = rt__sh_blob_pieces(s, ix, n, o, D, lo, hi, buf, RT__SH_BLOB_PIECES);
    if (np >= 0) {
        rt__sh_blob_solve(s, o, D, dn, lo, hi, buf, np, ends, l);
    } else {
        size_t cap = 3 * (size_t)n;
        rt__bpiece *pc = (rt__bpiece *)malloc(cap * (sizeof *pc + 2 * sizeof(double)));
        if (pc) {                          /* out of memory: no hits rather than wrong ones */
            np = rt__sh_blob_pieces(s, ix, n, o, D, lo, hi, pc, (int)cap);
            rt__sh_blob_solve(s, o, D, dn, lo, hi, pc, np, (double *)(void *)(pc + cap), l);
            free(pc);
        }
    }
    free(iheap);
}

/* ---- superellipsoid: ( |x|^(2/e) + |y|^(2/e) )^(e/n) + |z|^(2/n) = 1 in the box [-1, 1]^3 ----
   As the function h = g(g(|x|, |y|, 2/e), |z|, 2/n), g(a, b, p) = (a^p + b^p)^(1/p), whose
   level 1 is the surface: h is homogeneous of degree 1 (so p . grad h = h, and the surface is
   never flat in h) and g is computed from the ratio min / max <= 1, which neither overflows
   nor underflows for exponents near 0 or large. Along a ray, the box's stretch is cut where
   the ray crosses the planes x = 0, y = 0, z = 0, x = +-y, x = +-z and y = +-z (as POV-Ray
   does): inside one such piece h is smooth, the signs of x, y, z are fixed and |x|, |y|, |z|
   are linear in t. Two facts then settle every piece:
   - h grows with each of |x|, |y|, |z|, so over a stretch of the ray it lies between h at the
     least and h at the greatest magnitudes, which are those at the stretch's ends: a cheap,
     rigorous bound. Where all three magnitudes move the same way h is monotone: one root at
     most, where the ends differ in sign.
   - g is convex for p >= 1 (a norm) and concave for p <= 1 (the reverse Minkowski inequality),
     and nondecreasing, so h is convex along the ray when 2/e and 2/n are both >= 1 (at most
     one dip below 1 between two outside ends) and concave when both are <= 1 (at most one
     bump above 1 between two inside ends). The extremum is found where the slope changes
     sign, and the bound on the shrinking bracket stops the search as soon as it cannot reach 1.
   The mixed shapes (one exponent below 1, the other above: pinched in one direction and round
   in the other) have neither shape along the ray, and a piece can hold several dips on a
   needle-thin cusp: the piece is halved RT__SE_DEPTH times where the bound does not exclude
   the level 1, and each leaf is then treated as above. */
#define RT__SE_DEPTH 12

/* g for magnitudes a, b >= 0, ip = 1 / p; p = 1 and p = 2 (e or n = 2 or 1) exactly */
static double rt__se_g(double a, double b, double p, double ip)
{
    double m = a > b ? a : b, k = a > b ? b : a, r;
    if (!(k > 0)) return m;
    r = k / m;
    if (p == 2) return m * sqrt(1 + r * r);
    if (p == 1) return m + k;
    return m * exp2(ip * log2(1 + exp2(p * log2(r))));
}

static double rt__se_ha(const rt_shape *s, double ax, double ay, double az)
{
    return rt__se_g(rt__se_g(ax, ay, s->q[0], s->q[2]), az, s->q[1], s->q[3]);
}

static double rt__se_h(const rt_shape *s, rt__sv p) { return rt__se_ha(s, fabs(p.x), fabs(p.y), fabs(p.z)); }

/* (ratio)^(ex) for 0 <= ratio <= 1, kept finite where ratio is 0 and ex < 0 (a cusp) */
static double rt__se_pw(double ratio, double ex)
{
    if (ratio > 0) return ex == 0 ? 1 : ex == 1 ? ratio : exp2(ex * log2(ratio));
    return ex > 0 ? 0 : ex == 0 ? 1 : 1e150;
}

/* h's gradient in the magnitudes (dg/da = (a / g)^(p - 1)), and h in *hp */
static rt__sv rt__se_grada(const rt_shape *s, double ax, double ay, double az, double *hp)
{
    double pe = s->q[0], pn = s->q[1], r = rt__se_g(ax, ay, pe, s->q[2]), h = rt__se_g(r, az, pn, s->q[3]), dr;
    *hp = h;
    if (!(h > 0)) return rt__sv_mk(0, 0, 0);
    dr = rt__se_pw(r / h, pn - 1);
    return rt__sv_mk(r > 0 ? dr * rt__se_pw(ax / r, pe - 1) : 0, r > 0 ? dr * rt__se_pw(ay / r, pe - 1) : 0,
                     rt__se_pw(az / h, pn - 1));
}

static rt__sv rt__se_grad(const rt_shape *s, rt__sv p, double *hp)
{
    rt__sv g = rt__se_grada(s, fabs(p.x), fabs(p.y), fabs(p.z), hp);
    return rt__sv_mk(p.x < 0 ? -g.x : g.x, p.y < 0 ? -g.y : g.y, p.z < 0 ? -g.z : g.z);
}

RTDEF rt_result rt_shape_superellipsoid(rt_shape *s, double e, double n)
{
    if (!s) return RT_ERROR_INVALID_ARGUMENT;
    memset(s, 0, sizeof *s);
    if (!rt__sh_finite(e) || !rt__sh_finite(n) || !(e > 0) || !(n > 0)) return rt__sh_fail(s);
    s->q[0] = 2 / e; s->q[1] = 2 / n; s->q[2] = e / 2; s->q[3] = n / 2;
    if (!rt__sh_finite(s->q[0]) || !rt__sh_finite(s->q[1]) || !(s->q[2] > 0) || !(s->q[3] > 0)) return rt__sh_fail(s);
    s->type = RT_SHAPE_SUPERELLIPSOID;
    return RT_OK;
}

typedef struct rt__se_ray {
    const rt_shape *s;
    rt__sv o, d;
    rt__shits *l;
    int kind;                      /* 1: h convex along rays, -1: concave, 0: neither */
    rt__sv rate;                   /* the piece's d(|x|, |y|, |z|) / dt */
} rt__se_ray;

static rt__sv rt__se_at(const rt__se_ray *r, double t) { return rt__sv_add(r->o, rt__sv_mul(r->d, t)); }
static double rt__se_f(const rt__se_ray *r, double t) { return rt__se_h(r->s, rt__se_at(r, t)) - 1; }

/* the slope of h along the ray, from the piece's signs: at a piece's end on a plane x = 0 the
   sign of x is rounding, and with an exponent below 1 the gradient there is huge */
static double rt__se_slope(const rt__se_ray *r, double t, double *h)
{
    rt__sv p = rt__se_at(r, t);
    return rt__sv_dot(rt__se_grada(r->s, fabs(p.x), fabs(p.y), fabs(p.z), h), r->rate);
}

/* the least (high = 0) or greatest (high = 1) h over [a, b] inside one piece */
static double rt__se_bound(const rt__se_ray *r, double a, double b, int high)
{
    rt__sv pa = rt__se_at(r, a), pb = rt__se_at(r, b);
    double xa = fabs(pa.x), xb = fabs(pb.x), ya = fabs(pa.y), yb = fabs(pb.y), za = fabs(pa.z), zb = fabs(pb.z);
    if (high) return rt__se_ha(r->s, xa > xb ? xa : xb, ya > yb ? ya : yb, za > zb ? za : zb);
    return rt__se_ha(r->s, xa < xb ? xa : xb, ya < yb ? ya : yb, za < zb ? za : zb);
}

/* Whether h over [a, b] (inside one piece) stays off the level 1: the bound on the ends' side
   (outside: the least, inside: the greatest) first, as it is the one that usually settles it */
static int rt__se_off(const rt__se_ray *r, double a, double b, double fa)
{
    if (fa > 0) return rt__se_bound(r, a, b, 0) > 1 || rt__se_bound(r, a, b, 1) < 1;
    return rt__se_bound(r, a, b, 1) < 1 || rt__se_bound(r, a, b, 0) > 1;
}

/* The root of h(o + t d) - 1 in (a, b], fa and fb (the function at a and b) of opposite signs
   or fb = 0; *w the last bracket's width in t. */
static double rt__se_root(const rt__se_ray *r, double a, double b, double fa, double fb, double *w)
{
    int it, side = 0;
    if (fb == 0) { *w = 0; return b; }
    for (it = 0; it < 200 && b - a > 2 * DBL_EPSILON * (fabs(a) > fabs(b) ? fabs(a) : fabs(b)); it++) {
        double x = (it & 7) == 7 ? 0.5 * (a + b) : (a * fb - b * fa) / (fb - fa), fx;
        if (!(x > a && x < b)) x = 0.5 * (a + b);
        if (!(x > a && x < b)) break;
        fx = rt__se_f(r, x);
        if (fx == 0) { *w = 0; return x; }
        if ((fx < 0) == (fa < 0)) {
            a = x; fa = fx;
            if (side == -1) fb *= 0.5;     /* Illinois: the end that stays is pulled in */
            side = -1;
        } else {
            b = x; fb = fx;
            if (side == 1) fa *= 0.5;
            side = 1;
        }
    }
    *w = b - a;
    return 0.5 * (a + b);
}

static void rt__se_push(const rt__se_ray *r, double a, double b, double fa, double fb)
{
    double w, t = rt__se_root(r, a, b, fa, fb, &w), h, m;
    rt__sv p = rt__se_at(r, t), g = rt__se_grad(r->s, p, &h), o = r->o, d = r->d;
    m = rt__sv_max(g);
    if (!(m > 0) || !rt__sh_finite(m)) return;
    g = rt__sv_mul(g, 1 / m);
    rt__sh_push(r->l, t, p, g, rt__sh_gamma(64) * (1 + rt__sv_max(o) + fabs(t) * rt__sv_max(d)) + w * rt__sv_max(d),
                rt__sv_dot(g, d) < 0, 0);
}

/* A dip below 1 between two outside ends (sg = 1) or a bump above 1 between two inside ends
   (sg = -1) of [a, b], where the slope of sg h goes from falling to rising once: its two roots. */
static void rt__se_extremum(const rt__se_ray *r, double a, double b, double fa, double fb, int sg)
{
    double lo = a, hi = b, m, fm;
    int it;
    if (sg > 0 ? rt__se_bound(r, a, b, 0) > 1 : rt__se_bound(r, a, b, 1) < 1) return;
    if (!(sg * rt__se_slope(r, a, &fm) < 0) || !(sg * rt__se_slope(r, b, &fm) > 0)) return;
    for (it = 0; it < 60 && hi - lo > 1e-12 * (hi - a + fabs(a)); it++) {
        double sl;
        m = 0.5 * (lo + hi);
        sl = rt__se_slope(r, m, &fm);
        fm -= 1;
        if (sg * fm < 0) {
            rt__se_push(r, a, m, fa, fm);
            rt__se_push(r, m, b, fm, fb);
            return;
        }
        if (sg * sl < 0) lo = m; else hi = m;
        if (sg > 0 ? rt__se_bound(r, lo, hi, 0) > 1 : rt__se_bound(r, lo, hi, 1) < 1) return;
    }
}

/* the slope of the inner r = g(|x|, |y|, 2/e) along the ray; with f, h - 1 there too (r is
   h's inner g, made once for both) */
static double rt__se_rslope_g(const rt__se_ray *r, double t, double g)
{
    rt__sv p = rt__se_at(r, t);
    double pe = r->s->q[0];
    if (!(g > 0)) return 0;
    return r->rate.x * rt__se_pw(fabs(p.x) / g, pe - 1) + r->rate.y * rt__se_pw(fabs(p.y) / g, pe - 1);
}

/* r = g(|x|, |y|, 2/e) at distance t; with f, h - 1 there (from that r) */
static double rt__se_inner(const rt__se_ray *r, double t, double *f)
{
    rt__sv p = rt__se_at(r, t);
    double g = rt__se_g(fabs(p.x), fabs(p.y), r->s->q[0], r->s->q[2]);
    if (f) *f = rt__se_g(g, fabs(p.z), r->s->q[1], r->s->q[3]) - 1;
    return g;
}

static double rt__se_rslope_f(const rt__se_ray *r, double t, double *f)
{
    return rt__se_rslope_g(r, t, rt__se_inner(r, t, f));
}

/* [a, b] with h - 1 = fa, fb at its ends; sa, sb: r's slope there (mixed shapes only) */
static void rt__se_piece(const rt__se_ray *r, double a, double b, double fa, double fb, double sa, double sb, int depth)
{
    int change = fa != 0 && (fb == 0 || (fa < 0) != (fb < 0));
    if (r->kind == 0 && depth > 0) {
        double m = 0.5 * (a + b), fm, sm;
        /* r is convex or concave along the ray, so its slope lies between those at the ends:
           where both have the sign of |z|'s rate, h = g(r, |z|, 2/n) is monotone on [a, b] */
        if ((sa >= 0 && sb >= 0 && r->rate.z >= 0) || (sa <= 0 && sb <= 0 && r->rate.z <= 0)) {
            if (change) rt__se_push(r, a, b, fa, fb);
            return;
        }
        if (!change && rt__se_off(r, a, b, fa)) return;
        if (m > a && m < b) {
            sm = rt__se_rslope_f(r, m, &fm);
            rt__se_piece(r, a, m, fa, fm, sa, sm, depth - 1);
            rt__se_piece(r, m, b, fm, fb, sm, sb, depth - 1);
            return;
        }
    }
    if (change) rt__se_push(r, a, b, fa, fb);
    else if (fa > 0 && fb > 0 && r->kind >= 0) rt__se_extremum(r, a, b, fa, fb, 1);
    else if (fa < 0 && fb < 0 && r->kind <= 0) rt__se_extremum(r, a, b, fa, fb, -1);
}

static void rt__sh_superellipsoid(const rt_shape *s, rt__sv o, rt__sv d, double tmin, double tmax, rt__shits *l)
{
    static const double planes[9][3] = { { 1, 0, 0 }, { 0, 1, 0 }, { 0, 0, 1 }, { 1, -1, 0 }, { 1, 1, 0 },
                                         { 1, 0, -1 }, { 1, 0, 1 }, { 0, 1, -1 }, { 0, 1, 1 } };
    const double W = 1 + 1e-7;         /* outside the box h > 1: its ends are outside */
    double t0 = tmin, t1 = tmax, cuts[11], fc[11], gc[11];   /* gc: r = g(|x|, |y|, 2/e) at the cuts */
    int k, nc = 0;
    rt__se_ray r;
    for (k = 0; k < 3; k++) {
        double ok = rt__sv_c(o, k), dk = rt__sv_c(d, k), a, b;
        if (dk == 0) {
            if (fabs(ok) > W) return;
            continue;
        }
        a = (-W - ok) / dk; b = (W - ok) / dk;
        if (a > b) { double x = a; a = b; b = x; }
        if (a > t0) t0 = a;
        if (b < t1) t1 = b;
    }
    if (!(t0 < t1)) return;
    r.s = s; r.o = o; r.d = d; r.l = l;
    r.kind = s->q[0] >= 1 && s->q[1] >= 1 ? 1 : s->q[0] <= 1 && s->q[1] <= 1 ? -1 : 0;
    cuts[nc++] = t0;
    for (k = 0; k < 9; k++) {
        double lo = planes[k][0] * o.x + planes[k][1] * o.y + planes[k][2] * o.z;
        double ld = planes[k][0] * d.x + planes[k][1] * d.y + planes[k][2] * d.z, t;
        if (ld == 0) continue;
        t = -lo / ld;
        if (t > t0 && t < t1) cuts[nc++] = t;
    }
    cuts[nc++] = t1;
    qsort(cuts, (size_t)nc, sizeof *cuts, rt__sh_dcmp);
    for (k = 0; k < nc; k++) gc[k] = rt__se_inner(&r, cuts[k], &fc[k]);
    for (k = 0; k + 1 < nc; k++) {
        double a = cuts[k], b = cuts[k + 1], fa = fc[k], fb = fc[k + 1];
        rt__sv pm;
        int up, down;
        if (!(b > a)) continue;
        pm = rt__se_at(&r, 0.5 * (a + b));
        /* which way |x|, |y|, |z| move: all one way, h is monotone on the piece */
        up = pm.x * d.x >= 0 && pm.y * d.y >= 0 && pm.z * d.z >= 0;
        down = pm.x * d.x <= 0 && pm.y * d.y <= 0 && pm.z * d.z <= 0;
        r.rate = rt__sv_mk(pm.x < 0 ? -d.x : d.x, pm.y < 0 ? -d.y : d.y, pm.z < 0 ? -d.z : d.z);
        if (up || down) {
            if (fa != 0 && (fb == 0 || (fa < 0) != (fb < 0))) rt__se_push(&r, a, b, fa, fb);
        } else
            rt__se_piece(&r, a, b, fa, fb, r.kind == 0 ? rt__se_rslope_g(&r, a, gc[k]) : 0,
                         r.kind == 0 ? rt__se_rslope_g(&r, b, gc[k + 1]) : 0, RT__SE_DEPTH);
    }
}

static rt__sv rt__sh_apply(const double *m, rt__sv p, int point)
{
    double w = point ? 1 : 0;
    return rt__sv_mk(m[0] * p.x + m[1] * p.y + m[2] * p.z + w * m[3], m[4] * p.x + m[5] * p.y + m[6] * p.z + w * m[7],
                     m[8] * p.x + m[9] * p.y + m[10] * p.z + w * m[11]);
}

/* ---- prism: closed curves swept along y (POV-Ray's prism, text and polygon) ----
   A ray can cross an outline many times, so these shapes write their hits straight into
   the caller's array, keeping the nearest max of them (and a transform of one does too). */
static double rt__pr_eval(const rt_prism_seg *g, int k, double s)
{
    if (s == 0) return g->p[0][k];
    if (s == 1) return g->p[g->degree][k];        /* the next segment's start, exactly */
    return ((g->c[k][3] * s + g->c[k][2]) * s + g->c[k][1]) * s + g->c[k][0];
}
static double rt__pr_deriv(const rt_prism_seg *g, int k, double s)
{
    return (3 * g->c[k][3] * s + 2 * g->c[k][2]) * s + g->c[k][1];
}

static void rt__pr_build(rt_prism *pr);

RTDEF rt_result rt_shape_prism(rt_shape *s, rt_prism *pr)
{
    int i, j, k;
    if (!s || !pr) return RT_ERROR_INVALID_ARGUMENT;
    memset(s, 0, sizeof *s);
    if (pr->npieces < 1 || pr->nsegs < 1 || !pr->segs || !pr->pieces) return rt__sh_fail(s);
    for (i = 0; i < pr->nsegs; i++) {
        rt_prism_seg *g = &pr->segs[i];
        if (g->degree < 1 || g->degree > 3) return rt__sh_fail(s);
        for (k = 0; k < 2; k++) {
            double *c = g->c[k], p0 = g->p[0][k], p1 = g->p[1][k], p2 = g->p[2][k], p3 = g->p[3][k];
            g->lo[k] = DBL_MAX; g->hi[k] = -DBL_MAX;
            for (j = 0; j <= g->degree; j++) {
                if (!rt__sh_finite(g->p[j][k])) return rt__sh_fail(s);
                if (g->p[j][k] < g->lo[k]) g->lo[k] = g->p[j][k];
                if (g->p[j][k] > g->hi[k]) g->hi[k] = g->p[j][k];
            }
            c[2] = c[3] = 0;
            c[0] = p0;
            if (g->degree == 1) c[1] = p1 - p0;
            else if (g->degree == 2) { c[1] = 2 * (p1 - p0); c[2] = p0 - 2 * p1 + p2; }
            else { c[1] = 3 * (p1 - p0); c[2] = 3 * (p0 - 2 * p1 + p2); c[3] = p3 - p0 + 3 * (p1 - p2); }
        }
    }
    for (i = 0; i < pr->npieces; i++) {
        rt_prism_piece *q = &pr->pieces[i];
        if (q->first < 0 || q->count < 1 || q->first > pr->nsegs - q->count) return rt__sh_fail(s);
        if (!rt__sh_finite(q->h1) || !rt__sh_finite(q->h2) || q->h1 > q->h2) return rt__sh_fail(s);
        if (pr->conic && q->h1 == q->h2) return rt__sh_fail(s);
        for (k = 0; k < 2; k++) { q->lo[k] = DBL_MAX; q->hi[k] = -DBL_MAX; }
        for (j = q->first; j < q->first + q->count; j++)
            for (k = 0; k < 2; k++) {
                if (pr->segs[j].lo[k] < q->lo[k]) q->lo[k] = pr->segs[j].lo[k];
                if (pr->segs[j].hi[k] > q->hi[k]) q->hi[k] = pr->segs[j].hi[k];
            }
    }
    rt__pr_build(pr);
    s->type = RT_SHAPE_PRISM;
    s->prism = pr;
    return RT_OK;
}

/* Whether (u, v) lies inside the piece's curves, even-odd: the curves' crossings of the
   half-line from it toward +u. A point counts as above the line where v >= pv, so a
   crossing is a change of that between two points of a curve, and a curve that touches the
   line or runs along it counts right. */
static int rt__pr_in2(const rt_prism *pr, const rt_prism_piece *q, double pu, double pv)
{
    int i, j, odd = 0;
    if (pu >= q->hi[0] || pv < q->lo[1] || pv > q->hi[1]) return 0;
    for (i = q->first; i < q->first + q->count; i++) {
        const rt_prism_seg *g = &pr->segs[i];
        double c[4], r[5], bp[6];
        int n = g->degree, nr, nb, was, now;
        if (g->hi[0] <= pu || pv < g->lo[1] || pv > g->hi[1]) continue;
        if (g->lo[0] > pu + 1e-9 * (fabs(g->lo[0]) + fabs(g->hi[0]) + fabs(pu) + 1)) {
            /* the whole curve right of the point (well past the rounding of its points):
               every change counts, and their number's parity is the ends' */
            odd ^= (g->p[0][1] >= pv) != (g->p[g->degree][1] >= pv);
            continue;
        }
        for (j = 0; j < 4; j++) c[j] = g->c[1][j];
        c[0] -= pv;
        while (n > 0 && c[n] == 0) n--;
        nr = n > 0 ? rt__sh_roots(c, n, 0, 1, r) : 0;
        if (nr > 0 && r[nr - 1] >= 1) nr--;
        bp[0] = 0;
        for (j = 0; j < nr; j++) bp[j + 1] = r[j];
        bp[nr + 1] = 1;
        nb = nr + 2;
        was = rt__pr_eval(g, 1, 0) >= pv;
        for (j = 0; j + 1 < nb; j++) {
            now = rt__pr_eval(g, 1, 0.5 * (bp[j] + bp[j + 1])) >= pv;
            if (now != was && rt__pr_eval(g, 0, bp[j]) > pu) odd ^= 1;
            was = now;
        }
        now = rt__pr_eval(g, 1, 1) >= pv;
        if (now != was && rt__pr_eval(g, 0, 1) > pu) odd ^= 1;
    }
    return odd;
}

static int rt__pr_inside(const rt_prism *pr, rt__sv p)
{
    int i;
    for (i = 0; i < pr->npieces; i++) {
        const rt_prism_piece *q = &pr->pieces[i];
        double u = p.x, v = p.z;
        if (!(p.y >= q->h1 && p.y <= q->h2) || q->h1 == q->h2) continue;
        if (pr->conic) {
            if (!(p.y > 0)) continue;
            u /= p.y; v /= p.y;
        }
        if (rt__pr_in2(pr, q, u, v)) return 1;
    }
    return 0;
}

/* A piece's box in 3-D (the conic one at both its heights). */
static void rt__pr_box(const rt_prism *pr, const rt_prism_piece *q, rt__sv *lo, rt__sv *hi)
{
    if (pr->conic) {
        double a = q->h1 * q->lo[0], b = q->h2 * q->lo[0], c = q->h1 * q->hi[0], d = q->h2 * q->hi[0];
        double e = q->h1 * q->lo[1], f = q->h2 * q->lo[1], g = q->h1 * q->hi[1], h = q->h2 * q->hi[1];
        *lo = rt__sv_mk(fmin(fmin(a, b), fmin(c, d)), q->h1, fmin(fmin(e, f), fmin(g, h)));
        *hi = rt__sv_mk(fmax(fmax(a, b), fmax(c, d)), q->h2, fmax(fmax(e, f), fmax(g, h)));
    } else {
        *lo = rt__sv_mk(q->lo[0], q->h1, q->lo[1]); *hi = rt__sv_mk(q->hi[0], q->h2, q->hi[1]);
    }
}

/* The pieces' tree (a text has a piece a glyph, and a ray meets few of them): the pieces
   of a range sorted by their boxes' centres along the range's widest axis, the middle one
   the range's node, the halves either side its subtrees, each node holding the box of its
   subtree. Ties go by the first segment, so that building it again (a second shape of the
   same prism) leaves the order as it is. */
static double rt__pr_centre(const rt_prism_piece *q, int k) { return q->box[0][k] + q->box[1][k]; }
static int rt__pr_before(const rt_prism_piece *a, const rt_prism_piece *b, int k)
{
    double ca = rt__pr_centre(a, k), cb = rt__pr_centre(b, k);
    return ca < cb || (ca == cb && a->first < b->first);
}
static void rt__pr_subtree(rt_prism *pr, int a, int b)
{
    rt_prism_piece *q;
    double lo[3], hi[3];
    int i, j, k, m, axis = 0;
    if (b - a < 1) return;
    for (k = 0; k < 3; k++) { lo[k] = DBL_MAX; hi[k] = -DBL_MAX; }
    for (i = a; i < b; i++)
        for (k = 0; k < 3; k++) {
            double c = rt__pr_centre(&pr->pieces[i], k);
            if (c < lo[k]) lo[k] = c;
            if (c > hi[k]) hi[k] = c;
        }
    for (k = 1; k < 3; k++) if (hi[k] - lo[k] > hi[axis] - lo[axis]) axis = k;
    for (i = a + 1; i < b; i++) {  /* insertion sort: the order is nearly sorted already */
        rt_prism_piece t = pr->pieces[i];
        for (j = i; j > a && rt__pr_before(&t, &pr->pieces[j - 1], axis); j--) pr->pieces[j] = pr->pieces[j - 1];
        pr->pieces[j] = t;
    }
    m = a + (b - a) / 2;
    rt__pr_subtree(pr, a, m);
    rt__pr_subtree(pr, m + 1, b);
    q = &pr->pieces[m];
    q->axis = axis;
    memcpy(q->sub, q->box, sizeof q->sub);
    for (i = 0; i < 2; i++) {
        const rt_prism_piece *c;
        if (i == 0 ? m == a : m + 1 == b) continue;
        c = &pr->pieces[i == 0 ? a + (m - a) / 2 : m + 1 + (b - m - 1) / 2];
        for (k = 0; k < 3; k++) {
            if (c->sub[0][k] < q->sub[0][k]) q->sub[0][k] = c->sub[0][k];
            if (c->sub[1][k] > q->sub[1][k]) q->sub[1][k] = c->sub[1][k];
        }
    }
}
static void rt__pr_build(rt_prism *pr)
{
    int i, k;
    pr->scale = 0;
    for (i = 0; i < pr->npieces; i++) {
        rt_prism_piece *q = &pr->pieces[i];
        rt__sv lo, hi;
        rt__pr_box(pr, q, &lo, &hi);
        if (rt__sv_max(lo) > pr->scale) pr->scale = rt__sv_max(lo);
        if (rt__sv_max(hi) > pr->scale) pr->scale = rt__sv_max(hi);
        for (k = 0; k < 3; k++) {
            double a = rt__sv_c(lo, k), b = rt__sv_c(hi, k), e = 1e-9 * (fabs(a) + fabs(b)) + 1e-12;
            q->box[0][k] = a - e; q->box[1][k] = b + e;
        }
    }
    rt__pr_subtree(pr, 0, pr->npieces);
}

/* Inserts a hit into out (sorted by t, n of at most max); returns the new count. */
static int rt__pr_insert(rt_user_hit *out, int n, int max, const rt_user_hit *h)
{
    int j;
    if (n == max) {
        if (!(h->t < out[n - 1].t)) return n;
        n--;
    }
    for (j = n; j > 0 && out[j - 1].t > h->t; j--) out[j] = out[j - 1];
    out[j] = *h;
    return n + 1;
}

typedef struct rt__pr_ctx {
    const rt_prism *pr;
    rt__sv o, d;
    double oc[3], dc[3], inv[3];   /* o and d by axis, and 1 / d */
    double tmin, tmax, scale;
    rt_user_hit *out;
    int n, max;
} rt__pr_ctx;

/* A hit; entering as the geometric normal g says (nrm may be a shading normal). */
static void rt__pr_adde(rt__pr_ctx *x, double t, rt__sv p, rt__sv nrm, rt__sv g, uint32_t prim, double extra)
{
    rt_user_hit h;
    double nl = rt__sv_len(nrm);
    if (!(t > x->tmin) || !(t <= x->tmax) || !(nl > 0) || !rt__sv_finite(p)) return;
    if (x->n == x->max && !(t < x->out[x->n - 1].t)) return;
    h.t = (rt_real)t;
    if (!((double)h.t > x->tmin)) return;
    h.p = rt__sv_out(p);
    h.n = rt__sv_out(rt__sv_mul(nrm, 1 / nl));
    h.perr = (rt_real)(64 * RT__SH_EPS * (rt__sv_max(p) + x->scale) + extra);
    h.entering = rt__sv_dot(g, x->d) < 0;
    h.prim = prim;
    x->n = rt__pr_insert(x->out, x->n, x->max, &h);
}
static void rt__pr_addh(rt__pr_ctx *x, double t, rt__sv p, rt__sv nrm, rt__sv g, uint32_t prim) { rt__pr_adde(x, t, p, nrm, g, prim, 0); }
static void rt__pr_add(rt__pr_ctx *x, double t, rt__sv p, rt__sv nrm, uint32_t prim) { rt__pr_addh(x, t, p, nrm, nrm, prim); }

/* A wall's outward normal: the curve's normal turned toward the outside of its piece, which
   lies on the side where the points next to the curve are not inside (even-odd). */
static rt__sv rt__pr_wall_normal(const rt__pr_ctx *x, const rt_prism_piece *q, const rt_prism_seg *g, double s)
{
    const rt_prism *pr = x->pr;
    double du = rt__pr_deriv(g, 0, s), dv = rt__pr_deriv(g, 1, s), l = sqrt(du * du + dv * dv);
    double u = rt__pr_eval(g, 0, s), v = rt__pr_eval(g, 1, s), eps;
    rt__sv n;
    if (!(l > 0)) return rt__sv_mk(0, 0, 0);
    eps = 1e-7 * (q->hi[0] - q->lo[0] + q->hi[1] - q->lo[1]);
    /* (dv, -du) is the curve's right; the solid on that side makes it the inner normal */
    if (rt__pr_in2(pr, q, u + eps * dv / l, v - eps * du / l)) { du = -du; dv = -dv; }
    if (pr->conic) n = rt__sv_mk(dv, du * v - dv * u, -du);
    else n = rt__sv_mk(dv, 0, -du);
    return n;
}

/* Whether the line's stretch in the box (widened) can hold a hit nearer than those kept. */
static int rt__pr_meets(const rt__pr_ctx *x, const double (*box)[3])
{
    double t0 = -DBL_MAX, t1 = DBL_MAX, tmax = x->n == x->max ? (double)x->out[x->n - 1].t : x->tmax;
    int k;
    for (k = 0; k < 3; k++) {
        double ok = x->oc[k], ta, tb;
        if (x->dc[k] == 0) { if (ok < box[0][k] || ok > box[1][k]) return 0; continue; }
        ta = (box[0][k] - ok) * x->inv[k]; tb = (box[1][k] - ok) * x->inv[k];
        if (ta > tb) { double t = ta; ta = tb; tb = t; }
        if (ta > t0) t0 = ta;
        if (tb < t1) t1 = tb;
    }
    t0 -= 1e-9 * (fabs(t0) + 1); t1 += 1e-9 * (fabs(t1) + 1);
    return !(t0 > t1 || t1 <= x->tmin || t0 > tmax);
}

static void rt__pr_piece(rt__pr_ctx *x, int qi)
{
    const rt_prism *pr = x->pr;
    const rt_prism_piece *q = &pr->pieces[qi];
    rt__sv o = x->o, d = x->d;
    double m[3] = {0, 0, 0};
    int k, i, j;
    if (!rt__pr_meets(x, q->box)) return;
    /* caps */
    if (!pr->open && d.y != 0) {
        int nc = q->h1 == q->h2 ? 1 : 2;
        for (k = 0; k < nc; k++) {
            double h = k ? q->h2 : q->h1, t = (h - o.y) / d.y, u = o.x + t * d.x, v = o.z + t * d.z;
            rt__sv p = rt__sv_mk(u, h, v), nrm = rt__sv_mk(0, k ? 1 : -1, 0);
            if (pr->conic) { u /= h; v /= h; }
            if (nc == 1) nrm = rt__sv_mk(0, d.y < 0 ? 1 : -1, 0);   /* flat: faces the ray */
            if (rt__pr_in2(pr, q, u, v)) rt__pr_add(x, t, p, nrm, 0);
        }
    }
    if (q->h1 == q->h2) return;
    /* walls: the curve's points on the plane that holds the line (and, conic, the apex) */
    if (pr->conic) {
        /* as POV-Ray: a ray along the axis sees the caps only */
        if (d.x == 0 && d.z == 0) return;
        m[0] = o.y * d.z - o.z * d.y; m[1] = o.z * d.x - o.x * d.z; m[2] = o.x * d.y - o.y * d.x;
        if (m[0] == 0 && m[1] == 0 && m[2] == 0) return;
    } else if (d.x == 0 && d.z == 0) return;
    for (i = q->first; i < q->first + q->count; i++) {
        const rt_prism_seg *g = &pr->segs[i];
        double c[4], r[3], a0, a1, b0, b1;
        int n = 3, nr, side = 0;
        /* the plane's side of the segment's control box: one side, no crossing */
        for (j = 0; j < 4; j++) {
            double u = j & 1 ? g->hi[0] : g->lo[0], v = j & 2 ? g->hi[1] : g->lo[1], f;
            f = pr->conic ? m[0] * u + m[1] + m[2] * v : -d.z * (u - o.x) + d.x * (v - o.z);
            side |= f > 0 ? 1 : f < 0 ? 2 : 3;
        }
        if (side != 3) continue;
        for (j = 0; j < 4; j++)
            c[j] = pr->conic ? m[0] * g->c[0][j] + m[2] * g->c[1][j] : -d.z * g->c[0][j] + d.x * g->c[1][j];
        if (pr->conic) c[0] += m[1];
        else c[0] -= -d.z * o.x + d.x * o.z;
        while (n > 0 && c[n] == 0) n--;
        if (n == 0) continue;      /* the line runs along the curve: an edge-on wall */
        nr = rt__sh_roots(c, n, 0, 1, r);
        for (j = 0; j < nr; j++) {
            double s = r[j], u = rt__pr_eval(g, 0, s), v = rt__pr_eval(g, 1, s), t, y;
            rt__sv p;
            if (pr->conic) {
                a0 = o.y * u - o.x; a1 = d.x - d.y * u; b0 = o.y * v - o.z; b1 = d.z - d.y * v;
                t = fabs(a1) >= fabs(b1) ? a0 / a1 : b0 / b1;
                y = o.y + t * d.y;
                p = rt__sv_mk(y * u, y, y * v);
            } else {
                double dd = d.x * d.x + d.z * d.z;
                t = ((u - o.x) * d.x + (v - o.z) * d.z) / dd;
                y = o.y + t * d.y;
                p = rt__sv_mk(u, y, v);
            }
            if (!(y >= q->h1 && y <= q->h2)) continue;
            if (!(t > x->tmin) || !(t <= x->tmax)) continue;
            if (x->n == x->max && !(t < x->out[x->n - 1].t)) continue;
            rt__pr_add(x, t, p, rt__pr_wall_normal(x, q, g, s), 0);
        }
    }
}

/* The pieces of the range [a, b) of the tree, the subtree on the ray's side first. */
static void rt__pr_walk(rt__pr_ctx *x, int a, int b)
{
    while (a < b) {
        int m = a + (b - a) / 2;
        const rt_prism_piece *q = &x->pr->pieces[m];
        if (!rt__pr_meets(x, q->sub)) return;
        rt__pr_piece(x, m);
        if (x->dc[q->axis] < 0) { rt__pr_walk(x, m + 1, b); b = m; }
        else { rt__pr_walk(x, a, m); a = m + 1; }
    }
}

static int rt__pr_intersect(const rt_prism *pr, const rt_ray *ray, rt_user_hit *out, int max)
{
    rt__pr_ctx x;
    int k;
    x.pr = pr;
    x.o = rt__sv_of(ray->org); x.d = rt__sv_of(ray->dir);
    x.oc[0] = x.o.x; x.oc[1] = x.o.y; x.oc[2] = x.o.z;
    x.dc[0] = x.d.x; x.dc[1] = x.d.y; x.dc[2] = x.d.z;
    for (k = 0; k < 3; k++) x.inv[k] = x.dc[k] != 0 ? 1 / x.dc[k] : 0;
    x.tmin = (double)ray->tmin; x.tmax = (double)ray->tmax;
    x.scale = pr->scale;
    x.out = out; x.n = 0; x.max = max;
    rt__pr_walk(&x, 0, pr->npieces);
    return x.n;
}

/* ---- lathe, sor and height field: their hits, like a prism's, go straight into the
   caller's array (a ray may cross them many times) ---- */

/* a * b, of degrees na and nb */
static void rt__sh_pmul(const double *a, int na, const double *b, int nb, double *out)
{
    int i, j;
    for (i = 0; i <= na + nb; i++) out[i] = 0;
    for (i = 0; i <= na; i++)
        for (j = 0; j <= nb; j++) out[i + j] += a[i] * b[j];
}

/* The line's stretch [t0, t1] in the cylinder rho <= R around y between heights ylo and
   yhi, widened by more than its rounding; 0 where it misses. */
static int rt__sh_cylclip(rt__sv o, rt__sv d, double R, double ylo, double yhi, double *t0, double *t1)
{
    double e = 1e-9 * (fabs(ylo) + fabs(yhi) + R) + 1e-12, lo = -DBL_MAX, hi = DBL_MAX, r[2];
    double a = d.x * d.x + d.z * d.z, b = o.x * d.x + o.z * d.z, c = o.x * o.x + o.z * o.z - (R + e) * (R + e);
    if (d.y != 0) {
        double ta = (ylo - e - o.y) / d.y, tb = (yhi + e - o.y) / d.y;
        if (ta > tb) { double t = ta; ta = tb; tb = t; }
        lo = ta; hi = tb;
    } else if (o.y < ylo - e || o.y > yhi + e) return 0;
    if (a > 0) {
        if (rt__sh_quadratic(a, b, c, r) < 2) return 0;
        if (r[0] > lo) lo = r[0];
        if (r[1] < hi) hi = r[1];
    } else if (c > 0) return 0;
    if (!(lo <= hi)) return 0;
    *t0 = lo - 1e-9 * (fabs(lo) + 1); *t1 = hi + 1e-9 * (fabs(hi) + 1);
    return 1;
}

static int rt__la_centres(const rt_prism_seg *g, double *sc);

RTDEF rt_result rt_shape_lathe(rt_shape *s, rt_prism *pr)
{
    rt_result r;
    int i;
    double R = 0;
    if (!s || !pr) return RT_ERROR_INVALID_ARGUMENT;
    memset(s, 0, sizeof *s);
    if (pr->npieces != 1 || pr->conic || !pr->pieces) return rt__sh_fail(s);
    pr->pieces[0].h1 = pr->pieces[0].h2 = 0;
    r = rt_shape_prism(s, pr);
    if (r != RT_OK) return r;
    for (i = 0; i < pr->nsegs; i++) R = fmax(R, fmax(fabs(pr->segs[i].lo[0]), fabs(pr->segs[i].hi[0])));
    if (!(R > 0)) return rt__sh_fail(s);       /* all on the axis: nothing to see */
    for (i = 0; i < pr->nsegs; i++) pr->segs[i].ncentres = rt__la_centres(&pr->segs[i], pr->segs[i].centres);
    s->type = RT_SHAPE_LATHE;
    return RT_OK;
}

/* The outward normal at curve parameter s of g, the hit point p: the profile's normal
   turned away from the inside (even-odd, as the lathe's inside), revolved to p. */
static rt__sv rt__la_normal(const rt_prism *pr, const rt_prism_seg *g, double s, rt__sv p)
{
    const rt_prism_piece *q = &pr->pieces[0];
    double dr = rt__pr_deriv(g, 0, s), dy = rt__pr_deriv(g, 1, s), l = sqrt(dr * dr + dy * dy);
    double r = rt__pr_eval(g, 0, s), y = rt__pr_eval(g, 1, s), rho = sqrt(p.x * p.x + p.z * p.z), nr, ny, eps;
    if (!(l > 0)) return rt__sv_mk(0, 0, 0);
    nr = dy / l; ny = -dr / l;
    if (r < 0) { nr = -nr; r = -r; }       /* a point left of the axis revolves as its mirror */
    eps = 1e-7 * (q->hi[0] - q->lo[0] + q->hi[1] - q->lo[1]);
    /* a probe past the axis is the point across it (near an apex, where r < eps) */
    if (rt__pr_in2(pr, q, fabs(r + eps * nr), y + eps * ny)) { nr = -nr; ny = -ny; }
    if (!(rho > 0)) return rt__sv_mk(0, ny >= 0 ? 1 : -1, 0);
    return rt__sv_mk(nr * p.x / rho, ny, nr * p.z / rho);
}

/* A hit at curve parameter s whose point on the line is o + t d: moved onto the surface
   (the profile's height, its radius about the axis). */
static void rt__la_hit(rt__pr_ctx *x, const rt_prism_seg *g, double s, double t, double t0, rt__sv o, double extra)
{
    rt__sv p = rt__sv_add(o, rt__sv_mul(x->d, t));
    double rv = fabs(rt__pr_eval(g, 0, s)), rho = sqrt(p.x * p.x + p.z * p.z), tt = t0 + t;
    /* rt__pr_adde's tests of t first: the normal costs an inside test of the profile */
    if (!(tt > x->tmin) || !(tt <= x->tmax) || (x->n == x->max && !(tt < x->out[x->n - 1].t))) return;
    if (rho > 0) { p.x *= rv / rho; p.z *= rv / rho; }
    p.y = rt__pr_eval(g, 1, s);
    {
        rt__sv nrm = rt__la_normal(x->pr, g, s, p);
        rt__pr_adde(x, t0 + t, p, nrm, nrm, 0, extra);
    }
}

/* p (degree n, the power basis in s) in the power basis in u = s - sc; pa the same for the
   coefficients' magnitudes at |sc| (their rounding's scale). The constant at the segment's
   ends is its control point, exactly. */
static void rt__la_shift(const rt_prism_seg *g, int k, double sc, double *q, double *qa)
{
    int i, j, n = g->degree;
    for (i = 0; i <= n; i++) { q[i] = g->c[k][i]; qa[i] = fabs(g->c[k][i]); }
    for (i = 0; i < n && sc != 0; i++)
        for (j = n - 1; j >= i; j--) { q[j] += sc * q[j + 1]; qa[j] += fabs(sc) * qa[j + 1]; }
    if (sc == 0 || sc == 1) { q[0] = g->p[sc == 0 ? 0 : n][k]; qa[0] = fabs(q[0]); }
}

/* The points of the segment (s in [0, 1]) where its radius vanishes or is smallest near
   the axis, ascending: there the revolved equation rho^2 = r(s)^2 has (nearly) a double
   root, whose pair of roots for a line passing by only comes out of rounding's noise if
   the equation is expanded about that very point. */
static int rt__la_centres(const rt_prism_seg *g, double *sc)
{
    double cand[8], d[3], tol = 1e-3 * fmax(fabs(g->lo[0]), fabs(g->hi[0]));
    int n = g->degree, i, j, k = 0, m = 0;
    while (n > 0 && g->c[0][n] == 0) n--;
    cand[m++] = 0; cand[m++] = 1;
    m += rt__sh_roots(g->c[0], n, 0, 1, cand + m);
    for (i = 0; i < n; i++) d[i] = (i + 1) * g->c[0][i + 1];
    if (n > 1) m += rt__sh_roots(d, n - 1, 0, 1, cand + m);
    for (i = 0; i < m; i++) {
        double s = cand[i];
        if (!(s >= 0 && s <= 1) || !(fabs(rt__pr_eval(g, 0, s)) <= tol)) continue;
        for (j = k; j > 0 && sc[j - 1] > s; j--) sc[j] = sc[j - 1];
        sc[j] = s;
        k++;
    }
    for (i = j = 0; i < k; i++)            /* the ends may also be roots found */
        if (j == 0 || sc[i] - sc[j - 1] > 1e-9) sc[j++] = sc[i];
    return j;
}

/* The segment's roots in s in (sa, sb], the equation expanded about the curve's point at
   sc and the line's point at its height (the stretch's start t0 where sc is not a centre);
   each hit's bound covers the root's error from the equation's rounding. */
static void rt__la_solve(rt__pr_ctx *x, const rt_prism_seg *g, double t0, double t1, double sa, double sb, double sc,
                         int centred)
{
    rt__sv o, d = x->d;
    double Y[4], Ya[4], Rr[4], Ra[4], Y2[7], R2[7], Y2a[7], R2a[7], F[7] = {0, 0, 0, 0, 0, 0, 0}, Fa[7], roots[6];
    double hs[6], ht[6], he[6];
    double dxz = d.x * d.x + d.z * d.z, dy = d.y, b, c, ta = t0, gl = 2 * DBL_EPSILON, ec, dxy, dyy, eR;
    int n = g->degree, m = 2 * n, i, nr, nh = 0;
    rt__la_shift(g, 1, sc, Y, Ya);
    rt__la_shift(g, 0, sc, Rr, Ra);
    if (centred) ta = fmin(fmax((Y[0] - x->o.y) / dy, t0), t1);
    o = rt__sv_add(x->o, rt__sv_mul(d, ta));
    /* the rounding of the line's point o (a move of the line) and of the curve's point at sc
       (none at the segment's ends, its control points) */
    ec = sc == 0 || sc == 1 ? 0 : rt__sh_gamma(2 * n + 2);
    dxy = gl * (fmax(fabs(x->o.x), fabs(x->o.z)) + fabs(ta) * sqrt(dxz));
    dyy = gl * (fabs(x->o.y) + fabs(ta * dy)) + ec * Ya[0];
    eR = ec * Ra[0];
    Y[0] -= o.y;
    Ya[0] = fabs(Y[0]);
    b = o.x * d.x + o.z * d.z; c = o.x * o.x + o.z * o.z;
    /* the line's height y(s) gives t; its squared radius there is the curve's: degree 2n in s */
    rt__sh_pmul(Y, n, Y, n, Y2);
    rt__sh_pmul(Rr, n, Rr, n, R2);
    rt__sh_pmul(Ya, n, Ya, n, Y2a);
    rt__sh_pmul(Ra, n, Ra, n, R2a);
    for (i = 0; i <= m; i++) {
        F[i] = dxz * Y2[i] - dy * dy * R2[i] + (i <= n ? 2 * b * dy * Y[i] : 0);
        Fa[i] = dxz * Y2a[i] + dy * dy * R2a[i] + (i <= n ? 2 * fabs(b * dy) * Ya[i] : 0);
    }
    F[0] += c * dy * dy;
    Fa[0] += c * dy * dy;
    while (m > 0 && F[m] == 0) m--;
    if (m == 0) return;
    nr = rt__sh_roots(F, m, sa - sc, sb - sc, roots);
    for (i = 0; i < nr; i++) {
        double u = roots[i], s = sc + u, au = fabs(u), df = 0, d2 = 0, fa = 0, yu = 0, ru = 0, e, ds;
        int k;
        for (k = m; k >= 1; k--) df = df * u + k * F[k];
        for (k = m; k >= 2; k--) d2 = d2 * u + k * (k - 1) * F[k];
        for (k = m; k >= 0; k--) fa = fa * au + Fa[k];
        for (k = n; k >= 0; k--) { yu = yu * u + Y[k]; ru = ru * u + Rr[k]; }
        /* F's error at the root: its terms' rounding, and the moves of the line and the curve */
        e = rt__sh_gamma(4 * m + 16) * fa + 2 * (2 * dy * dy * fabs(ru) * (1.5 * dxy + eR) + fabs(2 * dxz * yu + 2 * b * dy) * dyy);
        ds = df != 0 ? fabs(e / df) : DBL_MAX;
        if (d2 != 0) ds = fmin(ds, sqrt(fabs(2 * e / d2)));
        if (!(ds < 1)) ds = 1;
        {
            double cr = rt__pr_deriv(g, 0, s), cy = rt__pr_deriv(g, 1, s);
            double t = yu / dy, ext = 2 * ds * (sqrt(cr * cr + cy * cy) + sqrt(dxz) * fabs(cy / dy));
            for (k = nh; k > 0 && ht[k - 1] > t; k--) { hs[k] = hs[k - 1]; ht[k] = ht[k - 1]; he[k] = he[k - 1]; }
            hs[k] = s; ht[k] = t; he[k] = ext;
            nh++;
        }
    }
    /* nearest first: a pair by an apex may round to one t, where the nearer must win */
    for (i = 0; i < nh; i++) rt__la_hit(x, g, hs[i], ht[i], ta, o, he[i]);
}

static void rt__la_seg(rt__pr_ctx *x, const rt_prism_seg *g, int first)
{
    rt__sv o, d = x->d;
    double t0, t1, R = fmax(fabs(g->lo[0]), fabs(g->hi[0])), s0 = first ? -1e-12 : 0, roots[6];
    double Y[4], dxz = d.x * d.x + d.z * d.z, dy = d.y, b, c, tc;
    int n = g->degree, i, j, nr;
    if (!rt__sh_cylclip(x->o, d, R, g->lo[1], g->hi[1], &t0, &t1)) return;
    if (t1 <= x->tmin || t0 > x->tmax) return;
    if (x->n == x->max && !(t0 < x->out[x->n - 1].t)) return;
    if (fabs(dy) > 1e-7 * sqrt(dxz + dy * dy)) {
        const double *sc = g->centres;
        int k = g->ncentres;
        if (k == 0) rt__la_solve(x, g, t0, t1, s0, 1, 0, 0);
        for (i = 0; i < k; i++)
            rt__la_solve(x, g, t0, t1, i == 0 ? s0 : 0.5 * (sc[i - 1] + sc[i]), i == k - 1 ? 1 : 0.5 * (sc[i] + sc[i + 1]), sc[i], 1);
        return;
    }
    /* (nearly) across the axis: the curve's points at the line's height, then the circle's
       crossings, about the line's point nearest the axis (where a line by an apex has them
       close together); a line not quite level is followed by Newton steps on the height */
    tc = dxz > 0 ? fmin(fmax(-(x->o.x * d.x + x->o.z * d.z) / dxz, t0), t1) : t0;
    o = rt__sv_add(x->o, rt__sv_mul(d, tc));
    for (i = 0; i < 4; i++) Y[i] = g->c[1][i];
    Y[0] -= o.y;
    b = o.x * d.x + o.z * d.z; c = o.x * o.x + o.z * o.z;
    while (n > 0 && Y[n] == 0) n--;
    if (n == 0) return;            /* the curve runs level at the line's height: edge on */
    nr = rt__sh_roots(Y, n, s0, 1, roots);
    for (i = 0; i < nr; i++) {
        double rv = rt__pr_eval(g, 0, roots[i]), tq[2];
        int k, nq = dxz > 0 ? rt__sh_quadratic(dxz, b, c - rv * rv, tq) : 0;
        for (k = 0; k < nq; k++) {
            double s = roots[i], t = tq[k];
            for (j = 0; j < 3 && dy != 0; j++) {
                double dys = rt__pr_deriv(g, 1, s), r2[2], best;
                int m;
                if (dys == 0) break;
                s -= (rt__pr_eval(g, 1, s) - (o.y + t * dy)) / dys;
                rv = rt__pr_eval(g, 0, s);
                m = rt__sh_quadratic(dxz, b, c - rv * rv, r2);
                if (m < 2) break;
                best = fabs(r2[0] - t) < fabs(r2[1] - t) ? r2[0] : r2[1];
                t = best;
            }
            if (!(s >= s0 && s <= 1)) continue;
            rt__la_hit(x, g, s, t, tc, o, 0);
        }
    }
}

static double rt__la_scale(const rt_prism *pr)
{
    const rt_prism_piece *q = &pr->pieces[0];
    return fmax(fmax(fabs(q->lo[0]), fabs(q->hi[0])), fmax(fabs(q->lo[1]), fabs(q->hi[1])));
}

static int rt__la_intersect(const rt_prism *pr, const rt_ray *ray, rt_user_hit *out, int max)
{
    rt__pr_ctx x;
    int i;
    x.pr = pr;
    x.o = rt__sv_of(ray->org); x.d = rt__sv_of(ray->dir);
    x.tmin = (double)ray->tmin; x.tmax = (double)ray->tmax;
    x.scale = rt__la_scale(pr);
    x.out = out; x.n = 0; x.max = max;
    for (i = 0; i < pr->nsegs; i++) rt__la_seg(&x, &pr->segs[i], i == 0);
    return x.n;
}

static int rt__la_inside(const rt_prism *pr, rt__sv p)
{
    return rt__pr_in2(pr, &pr->pieces[0], sqrt(p.x * p.x + p.z * p.z), p.y);
}

/* ---- sor ---- */
static double rt__so_f(const rt_sor_seg *g, double u) { return ((g->c[3] * u + g->c[2]) * u + g->c[1]) * u + g->c[0]; }
static double rt__so_df(const rt_sor_seg *g, double u) { return (3 * g->c[3] * u + 2 * g->c[2]) * u + g->c[1]; }

RTDEF rt_result rt_shape_sor(rt_shape *s, rt_sor *so)
{
    const double (*p)[2];
    int i, n;
    double big = 0;
    if (!s || !so) return RT_ERROR_INVALID_ARGUMENT;
    memset(s, 0, sizeof *s);
    p = so->p; n = so->n;
    if (n < 4 || !p || !so->segs) return rt__sh_fail(s);
    for (i = 0; i < n; i++)
        if (!rt__sh_finite(p[i][0]) || !rt__sh_finite(p[i][1]) || p[i][0] < 0) return rt__sh_fail(s);
    for (i = 1; i + 2 < n; i++)
        if (!(p[i + 1][1] > p[i][1])) return rt__sh_fail(s);
    for (i = 0; i + 3 < n; i++) {
        rt_sor_seg *g = &so->segs[i];
        double x0 = p[i][0], x1 = p[i + 1][0], x2 = p[i + 2][0], x3 = p[i + 3][0];
        double y0 = p[i][1], y1 = p[i + 1][1], y2 = p[i + 2][1], y3 = p[i + 3][1];
        double h = y2 - y1, f1 = x1 * x1, f2 = x2 * x2, m1, m2, cr[2], a, bb, cc;
        int k, nc;
        if (y2 == y0 || y3 == y1) return rt__sh_fail(s);
        /* Hermite: r^2 and its slope at both ends, the slopes from the neighbours */
        m1 = 2 * x1 * (x2 - x0) / (y2 - y0);
        m2 = 2 * x2 * (x3 - x1) / (y3 - y1);
        g->y1 = y1; g->y2 = y2;
        g->c[0] = f1; g->c[1] = m1;
        g->c[2] = 3 * (f2 - f1) / (h * h) - (2 * m1 + m2) / h;
        g->c[3] = (m1 + m2) / (h * h) - 2 * (f2 - f1) / (h * h * h);
        for (k = 0; k < 4; k++) if (!rt__sh_finite(g->c[k])) return rt__sh_fail(s);
        g->r2max = fmax(f1, f2);
        a = 3 * g->c[3]; bb = g->c[2]; cc = g->c[1];   /* f' = a u^2 + 2 bb u + cc */
        nc = rt__sh_quadratic(a, bb, cc, cr);
        for (k = 0; k < nc; k++)
            if (cr[k] > 0 && cr[k] < h) g->r2max = fmax(g->r2max, rt__so_f(g, cr[k]));
        big = fmax(big, g->r2max);
    }
    if (!(big > 0)) return rt__sh_fail(s);
    s->type = RT_SHAPE_SOR;
    s->sor = so;
    return RT_OK;
}

static double rt__so_scale(const rt_sor *so)
{
    int i;
    double r = 0;
    for (i = 0; i < so->n - 3; i++) r = fmax(r, so->segs[i].r2max);
    return fmax(sqrt(r), fmax(fabs(so->segs[0].y1), fabs(so->segs[so->n - 4].y2)));
}

static int rt__so_intersect(const rt_sor *so, const rt_ray *ray, rt_user_hit *out, int max)
{
    rt__pr_ctx x;
    rt__sv d = rt__sv_of(ray->dir);
    int i, j, k, ns = so->n - 3;
    double dxz = d.x * d.x + d.z * d.z;
    x.pr = NULL;
    x.o = rt__sv_of(ray->org); x.d = d;
    x.tmin = (double)ray->tmin; x.tmax = (double)ray->tmax;
    x.scale = rt__so_scale(so);
    x.out = out; x.n = 0; x.max = max;
    for (i = 0; i < ns; i++) {
        const rt_sor_seg *g = &so->segs[i];
        double t0, t1, u0, b, c, P[4], G[4], roots[3], h = g->y2 - g->y1;
        rt__sv o;
        int m, nr;
        if (!(g->r2max > 0) || !rt__sh_cylclip(x.o, d, sqrt(g->r2max), g->y1, g->y2, &t0, &t1)) continue;
        if (t1 <= x.tmin || t0 > x.tmax) continue;
        o = rt__sv_add(x.o, rt__sv_mul(d, t0));
        u0 = o.y - g->y1;
        b = o.x * d.x + o.z * d.z; c = o.x * o.x + o.z * o.z;
        /* r^2(u0 + tau dy) by Horner on polynomials in tau */
        P[0] = g->c[3]; P[1] = P[2] = P[3] = 0;
        for (k = 2; k >= 0; k--) {
            for (j = 3; j >= 1; j--) P[j] = P[j] * u0 + P[j - 1] * d.y;
            P[0] = P[0] * u0 + g->c[k];
        }
        G[0] = c - P[0]; G[1] = 2 * b - P[1]; G[2] = dxz - P[2]; G[3] = -P[3];
        m = 3;
        while (m > 0 && G[m] == 0) m--;
        if (m == 0) continue;
        nr = rt__sh_roots(G, m, 0, t1 - t0, roots);
        for (j = 0; j < nr; j++) {
            rt__sv p = rt__sv_add(o, rt__sv_mul(d, roots[j]));
            double u = p.y - g->y1, rho, rv;
            if (!(u >= 0 && (u < h || (i == ns - 1 && u <= h)))) continue;
            rho = sqrt(p.x * p.x + p.z * p.z);
            rv = sqrt(fmax(rt__so_f(g, u), 0));
            if (rho > 0) { p.x *= rv / rho; p.z *= rv / rho; }
            rt__pr_add(&x, t0 + roots[j], p, rt__sv_mk(p.x, -0.5 * rt__so_df(g, u), p.z), 0);
        }
    }
    if (!so->open && d.y != 0) {
        for (k = 0; k < 2; k++) {
            const rt_sor_seg *g = &so->segs[k ? ns - 1 : 0];
            double yc = k ? g->y2 : g->y1, r2 = fmax(rt__so_f(g, k ? g->y2 - g->y1 : 0), 0), t = (yc - x.o.y) / d.y;
            rt__sv p = rt__sv_add(x.o, rt__sv_mul(d, t));
            p.y = yc;
            if (p.x * p.x + p.z * p.z < r2) rt__pr_add(&x, t, p, rt__sv_mk(0, k ? 1 : -1, 0), 0);
        }
    }
    return x.n;
}

static int rt__so_inside(const rt_sor *so, rt__sv p)
{
    int lo = 0, hi = so->n - 4;
    const rt_sor_seg *g;
    if (!(p.y >= so->segs[0].y1 && p.y <= so->segs[hi].y2)) return 0;
    while (lo < hi) {              /* the segment whose span holds y */
        int mid = (lo + hi + 1) / 2;
        if (so->segs[mid].y1 <= p.y) lo = mid; else hi = mid - 1;
    }
    g = &so->segs[lo];
    return p.x * p.x + p.z * p.z < rt__so_f(g, p.y - g->y1);
}

/* ---- height field ---- */
RTDEF rt_result rt_shape_hfield(rt_shape *s, rt_hfield *hf)
{
    int i, j, w, h;
    if (!s || !hf) return RT_ERROR_INVALID_ARGUMENT;
    memset(s, 0, sizeof *s);
    w = hf->w; h = hf->h;
    if (w < 2 || h < 2 || !hf->y || (size_t)w > ((size_t)-1 / 12) / (size_t)h || !rt__sh_finite(hf->water))
        return rt__sh_fail(s);
    hf->ylo = DBL_MAX; hf->yhi = -DBL_MAX;
    for (i = 0; i < w * h; i++) {
        double v = hf->y[i];
        if (!rt__sh_finite(v)) return rt__sh_fail(s);
        hf->ylo = fmin(hf->ylo, v); hf->yhi = fmax(hf->yhi, v);
    }
    if (hf->yhi < hf->water) return rt__sh_fail(s);   /* all under water: nothing to see */
    if (hf->nrm)
        for (j = 0; j < h; j++)
            for (i = 0; i < w; i++) {
                /* POV-Ray's vertex normals: in the grid's own units (a step per grid point,
                   heights times 65536), the sum of the unit normals of the four quadrants
                   between the neighbours on +x, +z, -x, -z (those whose two neighbours
                   exist), made unit length and cut toward zero to 1/32767 steps (stored as
                   shorts); then in the unit square's units and unit length again. */
                static const int nb[5][2] = {{1, 0}, {0, 1}, {-1, 0}, {0, -1}, {1, 0}};
                double c = hf->y[j * w + i] * 65536.0, sx = 0, sy = 0, sz = 0, l;
                float *n = hf->nrm + 3 * ((size_t)j * w + i);
                int k;
                for (k = 0; k < 4; k++) {
                    int ax = i + nb[k][0], az = j + nb[k][1], bx = i + nb[k + 1][0], bz = j + nb[k + 1][1];
                    double ay, by, qx, qy, qz;
                    if (ax < 0 || ax >= w || az < 0 || az >= h || bx < 0 || bx >= w || bz < 0 || bz >= h) continue;
                    ay = hf->y[az * w + ax] * 65536.0 - c;
                    by = hf->y[bz * w + bx] * 65536.0 - c;
                    /* (b - v) x (a - v), turned up */
                    qx = by * nb[k][1] - nb[k + 1][1] * ay;
                    qy = nb[k + 1][1] * nb[k][0] - nb[k + 1][0] * nb[k][1];
                    qz = nb[k + 1][0] * ay - by * nb[k][0];
                    if (qy < 0) { qx = -qx; qy = -qy; qz = -qz; }
                    l = sqrt(qx * qx + qy * qy + qz * qz);
                    sx += qx / l; sy += qy / l; sz += qz / l;
                }
                l = sqrt(sx * sx + sy * sy + sz * sz);
                sx = (double)(int)(sx / l * 32767) * (w - 1);
                sy = (double)(int)(sy / l * 32767) * 65536.0;
                sz = (double)(int)(sz / l * 32767) * (h - 1);
                l = sqrt(sx * sx + sy * sy + sz * sz);
                sx /= l; sy /= l; sz /= l;
                if (hf->nm) {
                    const double *m = hf->nm;
                    double tx = m[0] * sx + m[1] * sy + m[2] * sz, ty = m[3] * sx + m[4] * sy + m[5] * sz,
                           tz = m[6] * sx + m[7] * sy + m[8] * sz;
                    l = sqrt(tx * tx + ty * ty + tz * tz);
                    if (!(l > 0) || !rt__sh_finite(l)) return rt__sh_fail(s);
                    sx /= l; sy /= l; sz /= l;
                }
                n[0] = (float)sx; n[1] = (float)sy; n[2] = (float)sz;
            }
    s->type = RT_SHAPE_HFIELD;
    s->hfield = hf;
    return RT_OK;
}

static double rt__hf_y(const rt_hfield *hf, int i, int j) { return hf->y[(size_t)j * hf->w + i]; }

/* The surface's height over (x, z) in cell (i, j), at fractions fx, fz across it. */
static double rt__hf_height(const rt_hfield *hf, int i, int j, double fx, double fz)
{
    if (fx + fz <= 1)
        return rt__hf_y(hf, i, j) + fx * (rt__hf_y(hf, i + 1, j) - rt__hf_y(hf, i, j)) + fz * (rt__hf_y(hf, i, j + 1) - rt__hf_y(hf, i, j));
    return rt__hf_y(hf, i + 1, j + 1) + (1 - fx) * (rt__hf_y(hf, i, j + 1) - rt__hf_y(hf, i + 1, j + 1))
           + (1 - fz) * (rt__hf_y(hf, i + 1, j) - rt__hf_y(hf, i + 1, j + 1));
}

static void rt__hf_cell(rt__pr_ctx *x, const rt_hfield *hf, int i, int j, double *last)
{
    double sx = 1.0 / (hf->w - 1), sz = 1.0 / (hf->h - 1), th[2];
    rt__sv v[4], o = x->o, d = x->d, pt[2], gn[2];
    int k, nh = 0;
    for (k = 0; k < 4; k++) {
        int a = i + (k & 1), b = j + (k >> 1);
        v[k] = rt__sv_mk(a * sx, rt__hf_y(hf, a, b), b * sz);
    }
    /* (0,0) (1,0) (0,1) below the diagonal, (1,0) (1,1) (0,1) above it */
    for (k = 0; k < 2; k++) {
        rt__sv A = v[k ? 1 : 0], B = v[k ? 3 : 1], C = v[2], e1 = rt__sv_sub(B, A), e2 = rt__sv_sub(C, A), pv, tv, qv, n;
        double det, u, w, t, tol = 1e-12;
        pv = rt__sv_mk(d.y * e2.z - d.z * e2.y, d.z * e2.x - d.x * e2.z, d.x * e2.y - d.y * e2.x);
        det = rt__sv_dot(e1, pv);
        if (det == 0) continue;
        tv = rt__sv_sub(o, A);
        u = rt__sv_dot(tv, pv) / det;
        if (u < -tol || u > 1 + tol) continue;
        qv = rt__sv_mk(tv.y * e1.z - tv.z * e1.y, tv.z * e1.x - tv.x * e1.z, tv.x * e1.y - tv.y * e1.x);
        w = rt__sv_dot(d, qv) / det;
        if (w < -tol || u + w > 1 + tol) continue;
        t = rt__sv_dot(e2, qv) / det;
        n = rt__sv_mk(e2.y * e1.z - e2.z * e1.y, e2.z * e1.x - e2.x * e1.z, e2.x * e1.y - e2.y * e1.x);
        /* A ray that starts on this triangle's plane, within what its origin is known to,
           meets the plane only where it starts: no hit. Such are the rays that leave the
           field: their origins are moved off along the smooth normal, which on a steep
           triangle barely leaves (or even crosses) the plane, and taking the start as a
           hit made each continuation of a shadow or refracted ray find it again. */
        if (fabs(rt__sv_dot(tv, n)) <= RT__HF_ON_PLANE * (rt__sv_max(o) + x->scale) * rt__sv_len(n)) continue;
        if (n.y < 0) n = rt__sv_mul(n, -1);
        th[nh] = t; gn[nh] = n;
        pt[nh] = rt__sv_add(o, rt__sv_mul(d, t));
        nh++;
    }
    if (nh == 2 && th[1] < th[0]) {
        double t = th[0]; rt__sv p = pt[0], n = gn[0];
        th[0] = th[1]; pt[0] = pt[1]; gn[0] = gn[1]; th[1] = t; pt[1] = p; gn[1] = n;
    }
    for (k = 0; k < nh; k++) {
        rt__sv p = pt[k], sn = gn[k];
        double fx = p.x / sx - i, fz = p.z / sz - j;
        if (fabs(th[k] - *last) <= 1e-12 * (fabs(th[k]) + 1)) continue;   /* an edge two triangles share */
        fx = fmin(fmax(fx, 0), 1); fz = fmin(fmax(fz, 0), 1);
        p.y = rt__hf_height(hf, i, j, fx, fz);       /* onto the triangle's plane */
        if (p.y < hf->water) continue;
        if (hf->nrm) {
            const float *n00 = hf->nrm + 3 * ((size_t)j * hf->w + i), *n10 = n00 + 3, *n01 = n00 + 3 * hf->w, *n11 = n01 + 3;
            double c00 = (1 - fx) * (1 - fz), c10 = fx * (1 - fz), c01 = (1 - fx) * fz, c11 = fx * fz;
            sn = rt__sv_mk(c00 * n00[0] + c10 * n10[0] + c01 * n01[0] + c11 * n11[0],
                           c00 * n00[1] + c10 * n10[1] + c01 * n01[1] + c11 * n11[1],
                           c00 * n00[2] + c10 * n10[2] + c01 * n01[2] + c11 * n11[2]);
        }
        *last = th[k];
        rt__pr_addh(x, th[k], p, sn, gn[k], 0);
    }
}

#define RT__HF_MIN(a, b) ((a) < (b) ? (a) : (b))
#define RT__HF_MAX(a, b) ((a) > (b) ? (a) : (b))

/* The cells along the ray by a 2-D DDA over the grid, nearest first; a cell whose heights
   the ray passes over or under is skipped. */
static int rt__hf_intersect(const rt_hfield *hf, const rt_ray *ray, rt_user_hit *out, int max)
{
    rt__pr_ctx x;
    rt__sv o = rt__sv_of(ray->org), d = rt__sv_of(ray->dir), lo, hi;
    double t0 = (double)ray->tmin, t1 = (double)ray->tmax, last = -DBL_MAX, tnx, tnz, tdx, tdz, te;
    int k, ci, cj, stx, stz, W = hf->w - 1, H = hf->h - 1;
    x.pr = NULL; x.o = o; x.d = d; x.tmin = t0; x.tmax = t1;
    x.scale = fmax(1, fmax(fabs(hf->ylo), fabs(hf->yhi)));
    x.out = out; x.n = 0; x.max = max;
    lo = rt__sv_mk(0, fmax(hf->ylo, hf->water), 0); hi = rt__sv_mk(1, hf->yhi, 1);
    for (k = 0; k < 3; k++) {
        double a = rt__sv_c(lo, k) - 1e-9 * x.scale, b = rt__sv_c(hi, k) + 1e-9 * x.scale, ok = rt__sv_c(o, k), dk = rt__sv_c(d, k);
        if (dk == 0) { if (ok < a || ok > b) return 0; continue; }
        {
            double ta = (a - ok) / dk, tb = (b - ok) / dk;
            if (ta > tb) { double t = ta; ta = tb; tb = t; }
            if (ta > t0) t0 = ta;
            if (tb < t1) t1 = tb;
        }
    }
    if (!(t0 <= t1)) return 0;
    {
        double gx = (o.x + t0 * d.x) * W, gz = (o.z + t0 * d.z) * H;
        ci = gx < 0 ? 0 : gx >= W ? W - 1 : (int)gx;
        cj = gz < 0 ? 0 : gz >= H ? H - 1 : (int)gz;
    }
    stx = d.x > 0 ? 1 : d.x < 0 ? -1 : 0;
    stz = d.z > 0 ? 1 : d.z < 0 ? -1 : 0;
    tdx = stx ? 1.0 / (W * fabs(d.x)) : DBL_MAX;
    tdz = stz ? 1.0 / (H * fabs(d.z)) : DBL_MAX;
    tnx = stx ? ((double)(ci + (stx > 0)) / W - o.x) / d.x : DBL_MAX;
    tnz = stz ? ((double)(cj + (stz > 0)) / H - o.z) / d.z : DBL_MAX;
    te = t0;
    for (;;) {
        /* the cell test is most of a height field's time: no libm calls (nothing here is NaN) */
        double tx = RT__HF_MIN(RT__HF_MIN(tnx, tnz), t1), ya = o.y + te * d.y, yb = o.y + tx * d.y;
        double c0 = rt__hf_y(hf, ci, cj), c1 = rt__hf_y(hf, ci + 1, cj), c2 = rt__hf_y(hf, ci, cj + 1), c3 = rt__hf_y(hf, ci + 1, cj + 1);
        double cmin = RT__HF_MIN(RT__HF_MIN(c0, c1), RT__HF_MIN(c2, c3)), cmax = RT__HF_MAX(RT__HF_MAX(c0, c1), RT__HF_MAX(c2, c3));
        double e = 1e-9 * x.scale;
        if (x.n == max && te > (double)out[max - 1].t) break;
        if (RT__HF_MAX(ya, yb) >= cmin - e && RT__HF_MIN(ya, yb) <= cmax + e && cmax >= hf->water) rt__hf_cell(&x, hf, ci, cj, &last);
        if (tx >= t1) break;
        if (tnx < tnz) {
            ci += stx;
            if (ci < 0 || ci >= W) break;
            te = tnx; tnx += tdx;
        } else {
            cj += stz;
            if (cj < 0 || cj >= H) break;
            te = tnz; tnz += tdz;
        }
    }
    return x.n;
}

static int rt__hf_inside(const rt_hfield *hf, rt__sv p)
{
    int W = hf->w - 1, H = hf->h - 1, i, j;
    double gx = p.x * W, gz = p.z * H;
    if (!(p.x >= 0 && p.x <= 1 && p.z >= 0 && p.z <= 1)) return 0;
    i = gx >= W ? W - 1 : (int)gx; j = gz >= H ? H - 1 : (int)gz;
    return p.y < fmax(rt__hf_height(hf, i, j, gx - i, gz - j), hf->water);
}

/* ---- julia fractal ----
   POV-Ray 3.7's: the ray (its direction made unit length in the fractal's space) is clipped
   to the bounding sphere and marched from the sphere (or just past the origin), each step
   the larger of `step` and a lower bound on the distance to the set, the set's boundary
   bisected down to 1e-7 where a step crosses it. The hit is the inside end of that last
   stretch, its normal the gradient of the last iterate (the chain rule along the orbit).
   Outside points' distance bounds: for quaternions |z| log |z| / |z'| (halved or divided by
   3 per step), for hypercomplex numbers a Newton step on |z|^2 along the ray, where it lies
   within 1 to 30 steps. As in POV-Ray, outside CSG only the first crossing is a hit, and a
   hit nearer than 1e-4 (a ray leaving the fractal's surface) is none: such rays see nothing
   more of the fractal, so it casts no shadow on itself where lit and a refracted ray that
   leaves it at once goes on as if still inside. The hypercomplex `cube` iterates z^2 as
   POV-Ray 3.7 does. */
#define RT__JU_TOL 1e-7
#define RT__JU_MIN_DEPTH 1e-4

typedef double rt__ju_stack[RT_JULIA_MAX_ITERATIONS + 1][4];

RTDEF rt_result rt_shape_julia(rt_shape *s, rt_julia *j)
{
    double r, l;
    int k;
    if (!s || !j) return RT_ERROR_INVALID_ARGUMENT;
    memset(s, 0, sizeof *s);
    if (j->iterations < 1 || j->iterations > RT_JULIA_MAX_ITERATIONS || !(j->step > 0) || !rt__sh_finite(j->step) ||
        j->func < RT_JULIA_SQR || j->func > RT_JULIA_RECIPROCAL || (j->algebra == RT_JULIA_QUATERNION && j->func == RT_JULIA_RECIPROCAL) ||
        (j->algebra != RT_JULIA_QUATERNION && j->algebra != RT_JULIA_HYPERCOMPLEX) || !rt__sh_finite(j->slice_dist))
        return rt__sh_fail(s);
    for (k = 0, l = 0; k < 4; k++) {
        if (!rt__sh_finite(j->c[k]) || !rt__sh_finite(j->slice[k])) return rt__sh_fail(s);
        l += j->slice[k] * j->slice[k];
    }
    if (!(fabs(l - 1) < 1e-9) || j->slice[3] == 0) return rt__sh_fail(s);
    if (j->algebra == RT_JULIA_QUATERNION) {
        /* |c| + 1 (and a little, for c = 0) bounds the set, and 2 always */
        r = 1 + sqrt(j->c[0] * j->c[0] + j->c[1] * j->c[1] + j->c[2] * j->c[2] + j->c[3] * j->c[3]) + RT__JU_TOL;
        if (r > 2) r = 2;
        j->exit2 = r * r + RT__JU_TOL;
    } else {
        r = 4;
        j->exit2 = 16;
    }
    j->r2 = r * r;
    s->type = RT_SHAPE_JULIA;
    s->julia = j;
    return RT_OK;
}

/* q <- a b for hypercomplex numbers */
static void rt__ju_hmul(double q[4], const double a[4], const double b[4])
{
    double x = a[0] * b[0] - a[1] * b[1] - a[2] * b[2] + a[3] * b[3];
    double y = a[1] * b[0] + a[0] * b[1] - a[3] * b[2] - a[2] * b[3];
    double z = a[2] * b[0] - a[3] * b[1] + a[0] * b[2] - a[1] * b[3];
    double w = a[3] * b[0] + a[2] * b[1] + a[1] * b[2] + a[0] * b[3];
    q[0] = x; q[1] = y; q[2] = z; q[3] = w;
}

static void rt__ju_hsqr(double q[4], const double a[4])
{
    double x = a[0] * a[0] - a[1] * a[1] - a[2] * a[2] + a[3] * a[3];
    double y = 2.0 * (a[0] * a[1] - a[2] * a[3]);
    double z = 2.0 * (a[2] * a[0] - a[3] * a[1]);
    double w = 2.0 * (a[3] * a[0] + a[2] * a[1]);
    q[0] = x; q[1] = y; q[2] = z; q[3] = w;
}

/* 1 / a for hypercomplex numbers; 0 where a has none (then q is 0) */
static int rt__ju_hrecip(double q[4], const double a[4])
{
    double x = a[0], y = a[1], z = a[2], w = a[3], det, mod, xw_yz;
    det = ((x - w) * (x - w) + (y + z) * (y + z)) * ((x + w) * (x + w) + (y - z) * (y - z));
    if (det == 0.0) { q[0] = q[1] = q[2] = q[3] = 0; return 0; }
    mod = x * x + y * y + z * z + w * w;
    xw_yz = x * w - y * z;
    q[0] = (x * mod - 2 * w * xw_yz) / det;
    q[1] = (-y * mod - 2 * z * xw_yz) / det;
    q[2] = (-z * mod - 2 * y * xw_yz) / det;
    q[3] = (w * mod - 2 * x * xw_yz) / det;
    return 1;
}

/* The orbit of p into st[0..]: 0 if it stays within the escape radius for every iteration,
   else the iteration i (1..) at whose start it is outside, *norm being |z|^2 there */
static int rt__ju_orbit(const rt_julia *J, const double p[3], rt__ju_stack st, double *norm)
{
    double x = p[0], y = p[1], z = p[2], w, e = J->exit2;
    const double *c = J->c;
    int i;
    w = (J->slice_dist - J->slice[0] * x - J->slice[1] * y - J->slice[2] * z) / J->slice[3];
    st[0][0] = x; st[0][1] = y; st[0][2] = z; st[0][3] = w;
    for (i = 1; i <= J->iterations; i++) {
        if (J->algebra == RT_JULIA_QUATERNION) {
            double d = y * y + z * z + w * w, x2 = x * x;
            if (d + x2 > e) { *norm = d + x2; return i; }
            if (J->func == RT_JULIA_SQR) {
                x *= 2.0;
                y = x * y + c[1]; z = x * z + c[2]; w = x * w + c[3];
                x = x2 - d + c[0];
            } else {
                double t = 3.0 * x2 - d;
                x = x * (x2 - 3.0 * d) + c[0];
                y = y * t + c[1]; z = z * t + c[2]; w = w * t + c[3];
            }
        } else if (J->func == RT_JULIA_SQR) {
            double yz = y * y + z * z, xw = x * x + w * w, nx, ny, nz, nw;
            if (xw + yz > e) { *norm = xw + yz; return i; }
            nx = xw - yz + c[0];
            ny = 2.0 * (x * y - z * w) + c[1];
            nz = 2.0 * (x * z - w * y) + c[2];
            nw = 2.0 * (x * w + y * z) + c[3];
            x = nx; y = ny; z = nz; w = nw;
        } else {
            double n2 = x * x + y * y + z * z + w * w, a[4], q[4];
            if (n2 > e) { *norm = n2; return i; }
            a[0] = x; a[1] = y; a[2] = z; a[3] = w;
            if (J->func == RT_JULIA_CUBE) rt__ju_hsqr(q, a);
            else rt__ju_hrecip(q, a);
            x = q[0] + c[0]; y = q[1] + c[1]; z = q[2] + c[2]; w = q[3] + c[3];
        }
        st[i][0] = x; st[i][1] = y; st[i][2] = z; st[i][3] = w;
    }
    return 0;
}

/* The normal from the orbit st[0..nmax] */
static void rt__ju_normal(const rt_julia *J, rt__ju_stack st, int nmax, double n[3])
{
    int i, k;
    if (J->algebra == RT_JULIA_QUATERNION) {
        /* the rows of the orbit's Jacobian, carried along it */
        double m[3][4] = {{1, 0, 0, 0}, {0, 1, 0, 0}, {0, 0, 1, 0}};
        for (i = 1; i <= nmax; i++) {
            double x = st[i - 1][0], y = st[i - 1][1], z = st[i - 1][2], w = st[i - 1][3];
            for (k = 0; k < 3; k++) {
                double *r = m[k];
                if (J->func == RT_JULIA_SQR) {
                    double t = r[0] * x - r[1] * y - r[2] * z - r[3] * w;
                    r[1] = r[0] * y + x * r[1];
                    r[2] = r[0] * z + x * r[2];
                    r[3] = r[0] * w + x * r[3];
                    r[0] = t;
                } else {
                    double d = y * y + z * z + w * w, x2 = x * x, x3 = x2 - d, x4 = 3.0 * x2 - d;
                    double dt = 2.0 * (r[1] * y + r[2] * z + r[3] * w), dt2 = 6.0 * x * r[0] - dt;
                    r[0] = (r[0] * x3 - x * dt) * 3.0;
                    r[1] = r[1] * x4 + y * dt2;
                    r[2] = r[2] * x4 + z * dt2;
                    r[3] = r[3] * x4 + w * dt2;
                }
            }
        }
        for (k = 0; k < 3; k++)
            n[k] = m[k][0] * st[nmax][0] + m[k][1] * st[nmax][1] + m[k][2] * st[nmax][2] + m[k][3] * st[nmax][3];
    } else {
        double q[4], pw = J->func == RT_JULIA_SQR ? 2.0 : 1.0, v[4];
        for (k = 0; k < 4; k++) q[k] = st[0][k];
        for (i = 1; i < nmax; i++) {
            if (J->func == RT_JULIA_RECIPROCAL) {
                double r[4], r2[4];
                rt__ju_hrecip(r, st[i]);
                rt__ju_hsqr(r2, r);
                for (k = 0; k < 4; k++) r2[k] = -r2[k];
                rt__ju_hmul(q, q, r2);
            } else rt__ju_hmul(q, st[i], q);
            if (J->func == RT_JULIA_SQR) pw *= 2.0;
        }
        for (k = 0; k < 4; k++) v[k] = st[nmax][k] * pw;
        n[0] = q[0] * v[0] + q[1] * v[1] + q[2] * v[2] + q[3] * v[3];
        n[1] = -q[1] * v[0] + q[0] * v[1] - q[3] * v[2] + q[2] * v[3];
        n[2] = -q[2] * v[0] - q[3] * v[1] + q[0] * v[2] + q[1] * v[3];
    }
}

/* Whether p is in the set; *dist the step to take from it along the unit direction d */
static int rt__ju_probe(const rt_julia *J, const double p[3], const double d[3], rt__ju_stack st, double *dist)
{
    double norm;
    int i = rt__ju_orbit(J, p, st, &norm), j;
    *dist = J->step;
    if (!i) return 1;
    if (J->algebra == RT_JULIA_QUATERNION) {
        /* |z_i| log |z_i| / |dz_i/dz_0|, dz/dz_0 the product of the orbit's points */
        double q[4], pw = J->func == RT_JULIA_SQR ? 0.5 : 1.0 / 3.0, f = J->func == RT_JULIA_SQR ? 2.0 : 3.0;
        int k;
        for (k = 0; k < 4; k++) q[k] = st[0][k];
        for (j = 1; j < i; j++) {
            const double *s = st[j];
            double x = q[0] * s[0] - q[1] * s[1] - q[2] * s[2] - q[3] * s[3];
            double y = q[0] * s[1] + q[1] * s[0] + q[3] * s[2] - q[2] * s[3];
            double z = q[0] * s[2] + q[2] * s[0] + q[1] * s[3] - q[3] * s[1];
            double w = q[0] * s[3] + q[3] * s[0] + q[2] * s[1] - q[1] * s[2];
            q[0] = x; q[1] = y; q[2] = z; q[3] = w;
            pw /= f;
        }
        *dist = pw * sqrt(norm / (q[0] * q[0] + q[1] * q[1] + q[2] * q[2] + q[3] * q[3])) * log(norm);
    } else {
        double g[3], st1;
        rt__ju_normal(J, st, i - 1, g);
        st1 = g[0] * d[0] + g[1] * d[1] + g[2] * d[2];
        if (st1 < -1e-8) {
            st1 = -2.0 * st1;
            if (norm > J->step * st1 && norm < 30 * J->step * st1) *dist = norm / st1;
        }
    }
    return 0;
}

static int rt__ju_intersect(const rt_julia *J, const rt_ray *ray, rt_user_hit *out, int max)
{
    rt__ju_stack st;
    double o[3], d[3], L, b, oc, h, depth, dmax, dist, dnext, ip[3], nx[3], mid[3];
    int cur, next, k, n = 0;
    o[0] = ray->org.x; o[1] = ray->org.y; o[2] = ray->org.z;
    d[0] = ray->dir.x; d[1] = ray->dir.y; d[2] = ray->dir.z;
    L = sqrt(d[0] * d[0] + d[1] * d[1] + d[2] * d[2]);
    if (!(L > 0) || !rt__sh_finite(L)) return 0;
    for (k = 0; k < 3; k++) d[k] /= L;
    /* the bounding sphere, as POV-Ray clips to it */
    oc = o[0] * o[0] + o[1] * o[1] + o[2] * o[2];
    b = -(o[0] * d[0] + o[1] * d[1] + o[2] * d[2]);
    if (oc >= J->r2 && b < 1e-10) return 0;
    h = J->r2 - oc + b * b;
    if (!(h > 1e-10)) return 0;
    h = sqrt(h);
    depth = b - h; dmax = b + h;
    if (dmax < RT__JU_TOL) return 0;
    if (depth < RT__JU_TOL) depth = RT__JU_TOL;
    for (k = 0; k < 3; k++) nx[k] = o[k] + d[k] * depth;
    cur = rt__ju_probe(J, nx, d, st, &dist);
    if (cur) {                         /* starting inside: just past the origin */
        for (k = 0; k < 3; k++) nx[k] += 2.0 * RT__JU_TOL * d[k];
        depth += 2.0 * RT__JU_TOL;
        if (depth > dmax) return 0;
        cur = rt__ju_probe(J, nx, d, st, &dist);
    }
    while (depth < dmax) {
        double nrm[3], t;
        for (;;) {                     /* to the next crossing */
            if (dist < J->step) dist = J->step;
            depth += dist;
            if (depth > dmax) return n;
            for (k = 0; k < 3; k++) { ip[k] = nx[k]; nx[k] += dist * d[k]; }
            next = rt__ju_probe(J, nx, d, st, &dnext);
            if (next != cur) { depth -= dist; break; }
            dist = dnext;
        }
        while (dist > RT__JU_TOL) {    /* bisected: ip keeps cur's side */
            double nrm2;
            dist *= 0.5;
            for (k = 0; k < 3; k++) mid[k] = ip[k] + dist * d[k];
            if (rt__ju_orbit(J, mid, st, &nrm2) == 0 ? cur : !cur) {
                for (k = 0; k < 3; k++) ip[k] = mid[k];
                depth += dist;
                if (depth > dmax) return n;
            }
        }
        if (!cur) {                    /* the hit is the inside end */
            for (k = 0; k < 3; k++) ip[k] += dist * d[k];
            depth += dist;
        }
        {
            double nrm2;
            (void)rt__ju_orbit(J, ip, st, &nrm2);
        }
        rt__ju_normal(J, st, J->iterations, nrm);
        t = depth / L;
        if (t >= RT__JU_MIN_DEPTH && t > (double)ray->tmin && t <= (double)ray->tmax && rt__sh_finite(t)) {
            rt_user_hit *u = &out[n];
            double s = nrm[0] * d[0] + nrm[1] * d[1] + nrm[2] * d[2];
            /* outward: against the ray where it enters */
            if ((!cur && s > 0) || (cur && s < 0)) for (k = 0; k < 3; k++) nrm[k] = -nrm[k];
            if (!(nrm[0] != 0 || nrm[1] != 0 || nrm[2] != 0)) nrm[0] = 1;
            u->t = (rt_real)t;
            u->p = rt_vec((rt_real)ip[0], (rt_real)ip[1], (rt_real)ip[2]);
            u->n = rt_vec((rt_real)nrm[0], (rt_real)nrm[1], (rt_real)nrm[2]);
            /* the point is the iteration's own, the boundary within 1e-7 of it; secondary
               rays leave from it as POV-Ray's do */
            u->perr = (rt_real)(1e-12 * (1 + fabs(ip[0]) + fabs(ip[1]) + fabs(ip[2])));
            u->entering = !cur;
            u->prim = 0;
            if (++n == max) return n;
        } else if (max == 1) return 0;     /* outside CSG the search ends at the first crossing */
        for (k = 0; k < 3; k++) ip[k] = nx[k];
        dist = dnext;
        cur = next;
    }
    return n;
}

static int rt__ju_inside(const rt_julia *J, rt__sv p)
{
    rt__ju_stack st;
    double q[3], norm;
    q[0] = p.x; q[1] = p.y; q[2] = p.z;
    return rt__ju_orbit(J, q, st, &norm) == 0;
}

static int rt__sh_is_direct(const rt_shape *s)
{
    return s->type == RT_SHAPE_PRISM || s->type == RT_SHAPE_LATHE || s->type == RT_SHAPE_SOR || s->type == RT_SHAPE_HFIELD ||
           s->type == RT_SHAPE_JULIA;
}

static int rt__sh_direct(const rt_shape *s, const rt_ray *ray, rt_user_hit *out, int max)
{
    switch (s->type) {
    case RT_SHAPE_PRISM: return rt__pr_intersect(s->prism, ray, out, max);
    case RT_SHAPE_LATHE: return rt__la_intersect(s->prism, ray, out, max);
    case RT_SHAPE_SOR: return rt__so_intersect(s->sor, ray, out, max);
    case RT_SHAPE_HFIELD: return rt__hf_intersect(s->hfield, ray, out, max);
    case RT_SHAPE_JULIA: return rt__ju_intersect(s->julia, ray, out, max);
    default: return 0;
    }
}

/* A transform of a prism: the object-space hits mapped back in place (t is the same in both
   spaces, the direction being mapped unnormalised). */
static int rt__pr_transformed(const rt_shape *s, const rt_ray *ray, rt_user_hit *out, int max)
{
    const double *m = s->m, *iv = s->inv;
    rt__sv o = rt__sv_of(ray->org), d = rt__sv_of(ray->dir), T = rt__sv_mk(m[3], m[7], m[11]);
    double back = rt__sh_gamma(8) * (1 + s->mnorm * s->invnorm);
    rt_ray ob;
    int i, n, k = 0;
    ob.org = rt__sv_out(rt__sh_apply(iv, o, 1));
    ob.dir = rt__sv_out(rt__sh_apply(iv, d, 0));
    ob.tmin = ray->tmin; ob.tmax = ray->tmax;
    n = rt__sh_direct(s->child, &ob, out, max);
    for (i = 0; i < n; i++) {
        rt__sv po = rt__sv_of(out[i].p), no = rt__sv_of(out[i].n), p, nn;
        double nl;
        p = rt__sh_apply(m, po, 1);
        nn = rt__sv_mk(iv[0] * no.x + iv[4] * no.y + iv[8] * no.z, iv[1] * no.x + iv[5] * no.y + iv[9] * no.z,
                       iv[2] * no.x + iv[6] * no.y + iv[10] * no.z);
        nl = rt__sv_len(nn);
        if (!(nl > 0) || !rt__sv_finite(p) || !rt__sh_finite(nl)) continue;
        out[k] = out[i];
        out[k].p = rt__sv_out(p);
        out[k].n = rt__sv_out(rt__sv_mul(nn, 1 / nl));
        out[k].perr = (rt_real)(s->mnorm * (double)out[i].perr + back * (rt__sv_max(p) + rt__sv_max(T) + rt__sv_max(o)));
        k++;
    }
    return k;
}

/* ---- sphere sweep: the union of the spheres of centre c(s) and radius r(s) along a spline ----
   Along the unit ray o + t D, the sphere of parameter s is met where
       t^2 + 2 b(s) t + q(s) = 0,   b = D . (o - c),   q = |o - c|^2 - r^2,
   a cubic segment giving b of degree 3 and q of degree 6. The union's surface is met on the
   end spheres or where the ray touches the envelope: where t(s) is stationary, d/ds of the
   above, 2 t b' + q' = 0. Eliminating t leaves one polynomial in s of degree 10 (2 for a
   linear segment), q'^2 - 4 b b' q' + 4 q b'^2 = 0, whose roots in [0, 1] are isolated as a
   poly's (rt__sh_roots). Each such point, and each end sphere's, is on the union's surface
   unless another sphere of the sweep holds it: that is tested by the least of
   |p - c(s)|^2 - r(s)^2 over each segment's s (a degree-6 polynomial, least where its
   derivative's roots are). The normal is the sphere's at the point, as the envelope touches
   each sphere along a circle. */
RTDEF int rt_sweep_segments(int spline, int npoints)
{
    if (spline == RT_SWEEP_LINEAR) return npoints >= 2 ? npoints - 1 : 0;
    if (spline == RT_SWEEP_CUBIC || spline == RT_SWEEP_BSPLINE) return npoints >= 4 ? npoints - 3 : 0;
    return 0;
}

RTDEF rt_result rt_shape_sphere_sweep(rt_shape *s, rt_sweep *sw, int spline, const double *pts, int npoints)
{
    int i, j, k, ns;
    if (!s || !sw || !sw->segs || !pts) return RT_ERROR_INVALID_ARGUMENT;
    memset(s, 0, sizeof *s);
    ns = rt_sweep_segments(spline, npoints);
    if (ns < 1) return rt__sh_fail(s);
    for (i = 0; i < 4 * npoints; i++)
        if (!rt__sh_finite(pts[i])) return rt__sh_fail(s);
    sw->nsegs = ns;
    sw->scale = 0;
    for (i = 0; i < ns; i++) {
        rt_sweep_seg *g = &sw->segs[i];
        double rb = 0;
        for (k = 0; k < 4; k++) {
            const double *P = pts + 4 * i + k;  /* P[4 j]: point i + j's coordinate k */
            double *c = g->c[k];
            if (spline == RT_SWEEP_LINEAR) {
                c[0] = P[0]; c[1] = P[4] - P[0]; c[2] = c[3] = 0;
            } else if (spline == RT_SWEEP_CUBIC) { /* Catmull-Rom from point i + 1 to i + 2 */
                c[0] = P[4]; c[1] = 0.5 * (P[8] - P[0]);
                c[2] = P[0] - 2.5 * P[4] + 2 * P[8] - 0.5 * P[12];
                c[3] = 0.5 * (-P[0] + 3 * P[4] - 3 * P[8] + P[12]);
            } else {                       /* uniform cubic B-spline */
                c[0] = (P[0] + 4 * P[4] + P[8]) / 6; c[1] = 0.5 * (P[8] - P[0]);
                c[2] = 0.5 * (P[0] - 2 * P[4] + P[8]); c[3] = (-P[0] + 3 * P[4] - 3 * P[8] + P[12]) / 6;
            }
        }
        /* the Bezier control points bound the curve and the radius */
        for (j = 0; j < 4; j++) {
            const double *c = g->c[3];
            double b = j == 0 ? c[0] : j == 1 ? c[0] + c[1] / 3 : j == 2 ? c[0] + 2 * c[1] / 3 + c[2] / 3 : c[0] + c[1] + c[2] + c[3];
            if (fabs(b) > rb) rb = fabs(b);
        }
        for (k = 0; k < 3; k++) {
            const double *c = g->c[k];
            double b[4], lo, hi;
            b[0] = c[0]; b[1] = c[0] + c[1] / 3; b[2] = c[0] + 2 * c[1] / 3 + c[2] / 3; b[3] = c[0] + c[1] + c[2] + c[3];
            lo = hi = b[0];
            for (j = 1; j < 4; j++) { if (b[j] < lo) lo = b[j]; if (b[j] > hi) hi = b[j]; }
            g->lo[k] = lo - rb; g->hi[k] = hi + rb;
            if (fabs(g->lo[k]) > sw->scale) sw->scale = fabs(g->lo[k]);
            if (fabs(g->hi[k]) > sw->scale) sw->scale = fabs(g->hi[k]);
        }
    }
    s->type = RT_SHAPE_SWEEP;
    s->sweep = sw;
    return RT_OK;
}

/* r = a b (degrees na, nb) */
static void rt__sw_mul(const double *a, int na, const double *b, int nb, double *r)
{
    int i, j;
    for (i = 0; i <= na + nb; i++) r[i] = 0;
    for (i = 0; i <= na; i++)
        for (j = 0; j <= nb; j++) r[i + j] += a[i] * b[j];
}

/* The degree of c (at most n) once leading terms that are 0 next to the others are dropped */
static int rt__sw_degree(const double *c, int n)
{
    double m = 0;
    int i;
    for (i = 0; i <= n; i++) if (fabs(c[i]) > m) m = fabs(c[i]);
    while (n > 0 && !(fabs(c[n]) > 1e-15 * m)) n--;
    return n;
}

/* |p - c(s)|^2 - r(s)^2 of a segment, degree 6 in s */
static void rt__sw_gap(const rt_sweep_seg *g, rt__sv p, double *q)
{
    double w[3][4], sq[7];
    int k, i;
    for (i = 0; i < 7; i++) q[i] = 0;
    for (k = 0; k < 3; k++) {
        for (i = 0; i < 4; i++) w[k][i] = -g->c[k][i];
        w[k][0] += rt__sv_c(p, k);
        rt__sw_mul(w[k], 3, w[k], 3, sq);
        for (i = 0; i < 7; i++) q[i] += sq[i];
    }
    rt__sw_mul(g->c[3], 3, g->c[3], 3, sq);
    for (i = 0; i < 7; i++) q[i] -= sq[i];
}

/* The least of |p - c(s)|^2 - r(s)^2 over the sweep, stopping once below stop */
static double rt__sw_least(const rt_sweep *sw, rt__sv p, double stop)
{
    double best = DBL_MAX;
    int i, j, k;
    for (i = 0; i < sw->nsegs && !(best < stop); i++) {
        const rt_sweep_seg *g = &sw->segs[i];
        double q[7], dq[6], roots[6], v;
        int n, nr;
        if (p.x < g->lo[0] || p.x > g->hi[0] || p.y < g->lo[1] || p.y > g->hi[1] || p.z < g->lo[2] || p.z > g->hi[2])
            continue;              /* outside every sphere of the segment */
        rt__sw_gap(g, p, q);
        v = q[0]; if (v < best) best = v;
        v = q[0] + q[1] + q[2] + q[3] + q[4] + q[5] + q[6]; if (v < best) best = v;
        for (j = 1; j <= 6; j++) dq[j - 1] = j * q[j];
        n = rt__sw_degree(dq, 5);
        if (n < 1) continue;
        nr = rt__sh_roots(dq, n, 0, 1, roots);
        for (k = 0; k < nr; k++) {
            v = rt__sh_peval(q, 6, roots[k]);
            if (v < best) best = v;
        }
    }
    return best;
}

static double rt__sw_at(const rt_sweep_seg *g, int k, double s) { return rt__sh_peval(g->c[k], 3, s); }

typedef struct rt__sw_ctx {
    const rt_sweep *sw;
    rt__sv o, D;                   /* the ray, D of unit length */
    double dn, lo, hi;             /* |d|, and the interval along D */
    rt_user_hit *out;
    int n, max;
} rt__sw_ctx;

/* The point at t (along D) on the sphere of parameter s of segment g, if on the surface */
static void rt__sw_add(rt__sw_ctx *x, const rt_sweep_seg *g, double s, double t)
{
    rt__sv c = rt__sv_mk(rt__sw_at(g, 0, s), rt__sw_at(g, 1, s), rt__sw_at(g, 2, s)), p, nr;
    double r = fabs(rt__sw_at(g, 3, s)), len, tol;
    rt_user_hit h;
    if (!(t > x->lo && t <= x->hi) || !(r > 0)) return;
    if (x->n == x->max && !(t / x->dn < (double)x->out[x->n - 1].t)) return;
    p = rt__sv_add(x->o, rt__sv_mul(x->D, t));
    nr = rt__sv_sub(p, c);
    len = rt__sv_len(nr);
    if (!(len > 0)) return;
    /* inside another of the spheres: not on the surface (the tolerance is far above the
       rounding of the test, and far below any sphere's depth a pixel could show) */
    tol = 1e-7 * r * (r + x->sw->scale);
    if (rt__sw_least(x->sw, p, -tol) < -tol) return;
    p = rt__sv_add(c, rt__sv_mul(nr, r / len));
    h.t = (rt_real)(t / x->dn);
    {   /* one sphere met again (the end of several segments that are one point) */
        int i;
        for (i = 0; i < x->n; i++)
            if (fabs((double)x->out[i].t - (double)h.t) * x->dn <= 1e-9 * (r + x->sw->scale) &&
                x->out[i].entering == (rt__sv_dot(nr, x->D) < 0))
                return;
    }
    if (!((double)h.t * x->dn > x->lo)) return;
    h.p = rt__sv_out(p);
    h.n = rt__sv_out(rt__sv_mul(nr, 1 / len));
    h.perr = (rt_real)(rt__sh_gamma(64) * (rt__sv_max(p) + x->sw->scale + r));
    h.entering = rt__sv_dot(nr, x->D) < 0;
    h.prim = 0;
    x->n = rt__pr_insert(x->out, x->n, x->max, &h);
}

static void rt__sw_segment(rt__sw_ctx *x, int i)
{
    const rt_sweep_seg *g = &x->sw->segs[i];
    double ta = x->lo, tb = x->hi, tc, w[3][4], b[4], db[3], q[7], dq[6], sq[7], P[11], t1[6], t2[11], t3[6];
    double roots[10];
    int k, j, nr, n;
    rt__sv oc;
    for (k = 0; k < 3; k++) {      /* the ray's stretch in the segment's box */
        double ok = rt__sv_c(x->o, k), dk = rt__sv_c(x->D, k), a, bb;
        if (dk == 0) {
            if (ok < g->lo[k] || ok > g->hi[k]) return;
            continue;
        }
        a = (g->lo[k] - ok) / dk; bb = (g->hi[k] - ok) / dk;
        if (a > bb) { double y = a; a = bb; bb = y; }
        if (a > ta) ta = a;
        if (bb < tb) tb = bb;
    }
    if (!(ta <= tb)) return;
    /* the polynomials about a point of the ray in the box, so that their terms are of the
       segment's size */
    tc = 0.5 * (ta + tb);
    oc = rt__sv_add(x->o, rt__sv_mul(x->D, tc));
    for (j = 0; j < 4; j++) b[j] = 0;
    for (j = 0; j < 7; j++) q[j] = 0;
    for (k = 0; k < 3; k++) {
        for (j = 0; j < 4; j++) w[k][j] = -g->c[k][j];
        w[k][0] += rt__sv_c(oc, k);
        for (j = 0; j < 4; j++) b[j] += rt__sv_c(x->D, k) * w[k][j];
        rt__sw_mul(w[k], 3, w[k], 3, sq);
        for (j = 0; j < 7; j++) q[j] += sq[j];
    }
    rt__sw_mul(g->c[3], 3, g->c[3], 3, sq);
    for (j = 0; j < 7; j++) q[j] -= sq[j];
    for (j = 1; j <= 3; j++) db[j - 1] = j * b[j];
    for (j = 1; j <= 6; j++) dq[j - 1] = j * q[j];
    /* q'^2 - 4 b b' q' + 4 q b'^2 */
    rt__sw_mul(dq, 5, dq, 5, P);
    rt__sw_mul(b, 3, db, 2, t1);
    rt__sw_mul(t1, 5, dq, 5, t2);
    for (j = 0; j <= 10; j++) P[j] -= 4 * t2[j];
    rt__sw_mul(db, 2, db, 2, t3);
    rt__sw_mul(q, 6, t3, 4, t2);
    for (j = 0; j <= 10; j++) P[j] += 4 * t2[j];
    n = rt__sw_degree(P, 10);
    nr = n >= 1 ? rt__sh_roots(P, n, 0, 1, roots) : 0;
    for (j = 0; j < nr; j++) {
        double s = roots[j], bs = rt__sh_peval(b, 3, s), qs = rt__sh_peval(q, 6, s), disc = bs * bs - qs;
        double dbs = rt__sh_peval(db, 2, s), dqs = rt__sh_peval(dq, 5, s), tp, tm, r;
        if (!(s > 0 && s < 1)) continue;
        r = rt__sw_at(g, 3, s);
        if (disc < 0) {
            if (!(disc > -1e-9 * r * r)) continue;   /* a touch lost to rounding */
            disc = 0;
        }
        tp = -bs - sqrt(disc); tm = -bs + sqrt(disc);
        /* the root of the pair that is stationary */
        rt__sw_add(x, g, s, tc + (fabs(2 * tp * dbs + dqs) <= fabs(2 * tm * dbs + dqs) ? tp : tm));
    }
    for (j = i == 0 ? 0 : 1; j <= 1; j++) {   /* the end spheres (one shared with the next segment) */
        double bs = rt__sh_peval(b, 3, j), qs = rt__sh_peval(q, 6, j), disc = bs * bs - qs;
        if (!(disc > 0)) continue;
        rt__sw_add(x, g, j, tc - bs - sqrt(disc));
        rt__sw_add(x, g, j, tc - bs + sqrt(disc));
    }
}

static int rt__sw_intersect(const rt_sweep *sw, const rt_ray *ray, rt_user_hit *out, int max)
{
    rt__sw_ctx x;
    rt__sv d = rt__sv_of(ray->dir);
    int i;
    x.sw = sw;
    x.o = rt__sv_of(ray->org);
    x.dn = rt__sv_len(d);
    if (!(x.dn > 0) || !rt__sh_finite(x.dn)) return 0;
    x.D = rt__sv_mul(d, 1 / x.dn);
    x.lo = (double)ray->tmin * x.dn; x.hi = (double)ray->tmax * x.dn;
    x.out = out; x.n = 0; x.max = max;
    for (i = 0; i < sw->nsegs; i++) rt__sw_segment(&x, i);
    return x.n;
}

/* Whether rt__sh_collect finds a shape's hits itself (the others write theirs to the
   caller's array through rt_shape_intersect). */
static int rt__sh_collects(const rt_shape *s)
{
    switch (s->type) {
    case RT_SHAPE_SPHERE: case RT_SHAPE_BOX: case RT_SHAPE_CYLINDER: case RT_SHAPE_CONE: case RT_SHAPE_DISC:
    case RT_SHAPE_TORUS: case RT_SHAPE_QUADRIC: case RT_SHAPE_POLY: case RT_SHAPE_BLOB: case RT_SHAPE_SUPERELLIPSOID:
        return 1;
    default:
        return 0;
    }
}

/* A plain shape's hit *c mapped out of the transform s where it is collected (ob: the ray in
   object space, o: its origin in world space): what rt_shape_intersect would hand back of it
   (rounded to rt_real, its normal of unit length), without a second buffer; 0 where it
   would drop it. */
static int rt__sh_xf_hit(const rt_shape *s, const rt_ray *ob, rt__sv o, rt__shit *c)
{
    const double *m = s->m, *iv = s->inv;
    rt__sv T = rt__sv_mk(m[3], m[7], m[11]), no;
    /* the rounding of the way into object space and back, as a distance in world space */
    double back = rt__sh_gamma(8) * (1 + s->mnorm * s->invnorm);
    rt_real t = (rt_real)c->t, pe = (rt_real)c->perr;
    double nl = rt__sv_len(c->n);
    if (!(c->t > (double)ob->tmin) || !(c->t <= (double)ob->tmax) || !(nl > 0) || !rt__sh_finite(nl)) return 0;
    no = rt__sv_of(rt__sv_out(rt__sv_mul(c->n, 1 / nl)));
    if (!(pe > 0)) {
        rt_user_hit u;
        u.t = t; u.p = rt__sv_out(c->p); u.n = rt__sv_out(no); u.perr = pe;
        u.entering = c->entering; u.prim = c->prim;
        pe = rt_user_default_perr(ob, &u);
    }
    c->p = rt__sh_apply(m, rt__sv_of(rt__sv_out(c->p)), 1);
    c->n = rt__sv_mk(iv[0] * no.x + iv[4] * no.y + iv[8] * no.z, iv[1] * no.x + iv[5] * no.y + iv[9] * no.z,
                     iv[2] * no.x + iv[6] * no.y + iv[10] * no.z);
    c->perr = s->mnorm * (double)pe + back * (rt__sv_max(c->p) + rt__sv_max(T) + rt__sv_max(o));
    c->t = (double)t;
    return 1;
}

static int rt__sh_collect(const rt_shape *s, const rt_ray *ray, rt__shits *l)
{
    rt__sv o = rt__sv_of(ray->org), d = rt__sv_of(ray->dir);
    l->n = 0;
    switch (s->type) {
    case RT_SHAPE_SPHERE: rt__sh_sphere(s, o, d, l); break;
    case RT_SHAPE_BOX: rt__sh_box(s, o, d, l); break;
    case RT_SHAPE_CYLINDER: case RT_SHAPE_CONE: rt__sh_cone(s, o, d, l); break;
    case RT_SHAPE_DISC: rt__sh_disc(s, o, d, l); break;
    case RT_SHAPE_TORUS: rt__sh_torus(s, o, d, (double)ray->tmin, (double)ray->tmax, l); break;
    case RT_SHAPE_QUADRIC: rt__sh_quadric(s, o, d, (double)ray->tmin, (double)ray->tmax, l); break;
    case RT_SHAPE_POLY: rt__sh_poly(s, o, d, (double)ray->tmin, (double)ray->tmax, l); break;
    case RT_SHAPE_BLOB: rt__sh_blob(s, o, d, (double)ray->tmin, (double)ray->tmax, l); break;
    case RT_SHAPE_SUPERELLIPSOID: rt__sh_superellipsoid(s, o, d, (double)ray->tmin, (double)ray->tmax, l); break;
    case RT_SHAPE_TRANSFORM: {
        rt_ray ob;
        rt_user_hit h[RT__SH_MAXHITS];
        const double *m = s->m, *iv = s->inv;
        rt__sv T = rt__sv_mk(m[3], m[7], m[11]);
        /* the rounding of the way into object space and back, as a distance in world space */
        double back = rt__sh_gamma(8) * (1 + s->mnorm * s->invnorm);
        int i, n;
        ob.org = rt__sv_out(rt__sh_apply(iv, o, 1));
        ob.dir = rt__sv_out(rt__sh_apply(iv, d, 0));
        ob.tmin = ray->tmin; ob.tmax = ray->tmax;
        if (rt__sh_collects(s->child)) {
            if (!rt__sh_collect(s->child, &ob, l)) return 0;
            for (i = n = 0; i < l->n; i++)
                if (rt__sh_xf_hit(s, &ob, o, &l->h[i])) l->h[n++] = l->h[i];
            l->n = n;
            break;
        }
        n = rt_shape_intersect(s->child, &ob, h, RT__SH_MAXHITS);
        for (i = 0; i < n; i++) {
            rt__sv po = rt__sv_of(h[i].p), no = rt__sv_of(h[i].n), p, nn;
            double pe = h[i].perr > 0 ? (double)h[i].perr : (double)rt_user_default_perr(&ob, &h[i]);
            p = rt__sh_apply(m, po, 1);
            /* normals by the inverse transpose */
            nn = rt__sv_mk(iv[0] * no.x + iv[4] * no.y + iv[8] * no.z, iv[1] * no.x + iv[5] * no.y + iv[9] * no.z,
                           iv[2] * no.x + iv[6] * no.y + iv[10] * no.z);
            rt__sh_push(l, (double)h[i].t, p, nn, s->mnorm * pe + back * (rt__sv_max(p) + rt__sv_max(T) + rt__sv_max(o)),
                        h[i].entering, h[i].prim);
        }
        break;
    }
    default: return 0;
    }
    return 1;
}

RTDEF int rt_shape_intersect(const rt_shape *s, const rt_ray *ray, rt_user_hit *hits, int max)
{
    rt__shits l;
    if (!s || !ray || !hits || max < 1) return 0;
    if (rt__sh_is_direct(s)) return rt__sh_direct(s, ray, hits, max);
    if (s->type == RT_SHAPE_SWEEP) return rt__sw_intersect(s->sweep, ray, hits, max);
    if (s->type == RT_SHAPE_TRANSFORM && rt__sh_is_direct(s->child)) return rt__pr_transformed(s, ray, hits, max);
    if (s->type == RT_SHAPE_TRANSFORM && rt__sh_collects(s->child)) {
        /* a plain shape's hits sorted in object space (t is the same in both spaces, and the
           key is t as rt_real, as rt__sh_emit sorts them once mapped), so that only those
           handed back are mapped: the same hits in the same order */
        rt_ray ob;
        rt__sv o = rt__sv_of(ray->org);
        int i, j, k = 0;
        ob.org = rt__sv_out(rt__sh_apply(s->inv, o, 1));
        ob.dir = rt__sv_out(rt__sh_apply(s->inv, rt__sv_of(ray->dir), 0));
        ob.tmin = ray->tmin; ob.tmax = ray->tmax;
        l.n = 0;
        if (!rt__sh_collect(s->child, &ob, &l)) return 0;
        for (i = 1; i < l.n; i++) {
            rt__shit h = l.h[i];
            double key = (double)(rt_real)h.t;
            for (j = i; j > 0 && (double)(rt_real)l.h[j - 1].t > key; j--) l.h[j] = l.h[j - 1];
            l.h[j] = h;
        }
        for (i = 0; i < l.n && k < max; i++)
            if (rt__sh_xf_hit(s, &ob, o, &l.h[i])) k += rt__sh_emit_one(&l.h[i], ray, &hits[k]);
        return k;
    }
    if (!rt__sh_collect(s, ray, &l)) return 0;
    return rt__sh_emit(&l, ray, hits, max);
}

RTDEF int rt_shape_inside(const rt_shape *s, rt_vec3 pr)
{
    rt__sv p = rt__sv_of(pr);
    if (!s) return 0;
    switch (s->type) {
    case RT_SHAPE_SPHERE: {
        rt__sv f = rt__sv_sub(p, rt__sv_of(s->a));
        return rt__sv_dot(f, f) < (double)s->r1 * s->r1;
    }
    case RT_SHAPE_BOX:
        return p.x >= s->a.x && p.x <= s->b.x && p.y >= s->a.y && p.y <= s->b.y && p.z >= s->a.z && p.z <= s->b.z;
    case RT_SHAPE_CYLINDER: case RT_SHAPE_CONE: {
        rt__sv f = rt__sv_sub(p, rt__sv_of(s->a)), u = rt__sv_of(s->axis), w;
        double h = rt__sv_dot(f, u), r2 = s->type == RT_SHAPE_CONE ? s->r2 : s->r1, rho;
        if (!(h >= 0 && h <= s->len)) return 0;
        rho = s->r1 + (r2 - s->r1) * h / s->len;
        w = rt__sv_sub(f, rt__sv_mul(u, h));
        return rt__sv_dot(w, w) <= rho * rho;
    }
    case RT_SHAPE_DISC:
        return rt__sv_dot(rt__sv_sub(p, rt__sv_of(s->a)), rt__sv_of(s->b)) < 0;
    case RT_SHAPE_TORUS: {
        double rho = sqrt(p.x * p.x + p.z * p.z) - s->r1;
        return rho * rho + p.y * p.y < (double)s->r2 * s->r2;
    }
    case RT_SHAPE_QUADRIC: return rt__sh_qeval(s, p, NULL, NULL) < s->inside_tol;
    case RT_SHAPE_POLY: return rt__sh_poly_eval(s, p, NULL, NULL) < 0;
    case RT_SHAPE_BLOB: return rt__sh_blob_eval(s, p, NULL, NULL) > 0;
    case RT_SHAPE_TRANSFORM: return rt_shape_inside(s->child, rt__sv_out(rt__sh_apply(s->inv, p, 1)));
    case RT_SHAPE_PRISM: return rt__pr_inside(s->prism, p);
    case RT_SHAPE_SUPERELLIPSOID: return rt__se_h(s, p) < 1;
    case RT_SHAPE_SWEEP: return rt__sw_least(s->sweep, p, 0) < 0;
    case RT_SHAPE_LATHE: return rt__la_inside(s->prism, p);
    case RT_SHAPE_SOR: return rt__so_inside(s->sor, p);
    case RT_SHAPE_HFIELD: return rt__hf_inside(s->hfield, p);
    case RT_SHAPE_JULIA: return rt__ju_inside(s->julia, p);
    default: return 0;
    }
}

/* The bounds: 0 for an unbounded shape. */
static int rt__sh_bounds(const rt_shape *s, rt__sv *lo, rt__sv *hi)
{
    int k;
    switch (s->type) {
    case RT_SHAPE_SPHERE: {
        rt__sv r = rt__sv_mk(s->r1, s->r1, s->r1);
        *lo = rt__sv_sub(rt__sv_of(s->a), r); *hi = rt__sv_add(rt__sv_of(s->a), r);
        break;
    }
    case RT_SHAPE_BOX: *lo = rt__sv_of(s->a); *hi = rt__sv_of(s->b); break;
    case RT_SHAPE_CYLINDER: case RT_SHAPE_CONE: case RT_SHAPE_DISC: {
        /* a circle of radius r around axis u reaches r sqrt(1 - u_k^2) along axis k */
        rt__sv a = rt__sv_of(s->a), b = s->type == RT_SHAPE_DISC ? a : rt__sv_of(s->b);
        rt__sv u = rt__sv_of(s->type == RT_SHAPE_DISC ? s->b : s->axis);
        double ra = s->r1, rb = s->type == RT_SHAPE_CONE ? s->r2 : s->r1;
        for (k = 0; k < 3; k++) {
            double uk = rt__sv_c(u, k), e = sqrt(1 - uk * uk > 0 ? 1 - uk * uk : 0);
            double l0 = rt__sv_c(a, k) - ra * e, l1 = rt__sv_c(b, k) - rb * e;
            double h0 = rt__sv_c(a, k) + ra * e, h1 = rt__sv_c(b, k) + rb * e;
            *lo = rt__sv_set(*lo, k, l0 < l1 ? l0 : l1);
            *hi = rt__sv_set(*hi, k, h0 > h1 ? h0 : h1);
        }
        break;
    }
    case RT_SHAPE_TORUS: {
        double R = s->r1 + s->r2;
        *lo = rt__sv_mk(-R, -s->r2, -R); *hi = rt__sv_mk(R, s->r2, R);
        break;
    }
    case RT_SHAPE_BLOB: {
        /* the positive components' boxes: only they raise the field to the threshold */
        int i;
        *lo = rt__sv_mk(DBL_MAX, DBL_MAX, DBL_MAX); *hi = rt__sv_mk(-DBL_MAX, -DBL_MAX, -DBL_MAX);
        for (i = 0; i < s->ncomps; i++) {
            rt__sv cl, ch;
            if (!(s->blob[i].strength > 0)) continue;
            rt__sh_blob_cbox(&s->blob[i], &cl, &ch);
            for (k = 0; k < 3; k++) {
                if (rt__sv_c(cl, k) < rt__sv_c(*lo, k)) *lo = rt__sv_set(*lo, k, rt__sv_c(cl, k));
                if (rt__sv_c(ch, k) > rt__sv_c(*hi, k)) *hi = rt__sv_set(*hi, k, rt__sv_c(ch, k));
            }
        }
        break;
    }
    case RT_SHAPE_PRISM: {
        rt__sv bl, bh;
        *lo = rt__sv_mk(DBL_MAX, DBL_MAX, DBL_MAX); *hi = rt__sv_mk(-DBL_MAX, -DBL_MAX, -DBL_MAX);
        for (k = 0; k < s->prism->npieces; k++) {
            rt__pr_box(s->prism, &s->prism->pieces[k], &bl, &bh);
            *lo = rt__sv_mk(fmin(lo->x, bl.x), fmin(lo->y, bl.y), fmin(lo->z, bl.z));
            *hi = rt__sv_mk(fmax(hi->x, bh.x), fmax(hi->y, bh.y), fmax(hi->z, bh.z));
        }
        break;
    }
    case RT_SHAPE_SUPERELLIPSOID: *lo = rt__sv_mk(-1, -1, -1); *hi = rt__sv_mk(1, 1, 1); break;
    case RT_SHAPE_SWEEP: {
        const rt_sweep *sw = s->sweep;
        *lo = rt__sv_mk(DBL_MAX, DBL_MAX, DBL_MAX); *hi = rt__sv_mk(-DBL_MAX, -DBL_MAX, -DBL_MAX);
        for (k = 0; k < sw->nsegs; k++) {
            const rt_sweep_seg *g = &sw->segs[k];
            *lo = rt__sv_mk(fmin(lo->x, g->lo[0]), fmin(lo->y, g->lo[1]), fmin(lo->z, g->lo[2]));
            *hi = rt__sv_mk(fmax(hi->x, g->hi[0]), fmax(hi->y, g->hi[1]), fmax(hi->z, g->hi[2]));
        }
        break;
    }
    case RT_SHAPE_LATHE: {
        double R = 0;
        for (k = 0; k < s->prism->nsegs; k++)
            R = fmax(R, fmax(fabs(s->prism->segs[k].lo[0]), fabs(s->prism->segs[k].hi[0])));
        *lo = rt__sv_mk(-R, s->prism->pieces[0].lo[1], -R); *hi = rt__sv_mk(R, s->prism->pieces[0].hi[1], R);
        break;
    }
    case RT_SHAPE_SOR: {
        double R = 0;
        for (k = 0; k < s->sor->n - 3; k++) R = fmax(R, s->sor->segs[k].r2max);
        R = sqrt(R);
        *lo = rt__sv_mk(-R, s->sor->segs[0].y1, -R); *hi = rt__sv_mk(R, s->sor->segs[s->sor->n - 4].y2, R);
        break;
    }
    case RT_SHAPE_HFIELD:
        *lo = rt__sv_mk(0, fmax(s->hfield->ylo, s->hfield->water), 0); *hi = rt__sv_mk(1, s->hfield->yhi, 1);
        break;
    case RT_SHAPE_JULIA: {
        double r = sqrt(s->julia->r2);
        *lo = rt__sv_mk(-r, -r, -r); *hi = rt__sv_mk(r, r, r);
        break;
    }
    case RT_SHAPE_TRANSFORM: {
        rt__sv cl, ch;
        int i;
        if (!rt__sh_bounds(s->child, &cl, &ch)) return 0;
        *lo = rt__sv_mk(DBL_MAX, DBL_MAX, DBL_MAX); *hi = rt__sv_mk(-DBL_MAX, -DBL_MAX, -DBL_MAX);
        for (i = 0; i < 8; i++) {
            rt__sv c = rt__sh_apply(s->m, rt__sv_mk(i & 1 ? ch.x : cl.x, i & 2 ? ch.y : cl.y, i & 4 ? ch.z : cl.z), 1);
            for (k = 0; k < 3; k++) {
                if (rt__sv_c(c, k) < rt__sv_c(*lo, k)) *lo = rt__sv_set(*lo, k, rt__sv_c(c, k));
                if (rt__sv_c(c, k) > rt__sv_c(*hi, k)) *hi = rt__sv_set(*hi, k, rt__sv_c(c, k));
            }
        }
        break;
    }
    default: return 0;
    }
    /* widened by more than their rounding, and by a hit point's error bound */
    {
        double m = rt__sv_max(*lo) > rt__sv_max(*hi) ? rt__sv_max(*lo) : rt__sv_max(*hi);
        double e = 1e-6 * m + 1e-30;
        *lo = rt__sv_sub(*lo, rt__sv_mk(e, e, e));
        *hi = rt__sv_add(*hi, rt__sv_mk(e, e, e));
    }
    return 1;
}

static int rt__sh_intersect_fn(const void *user, const rt_ray *ray, rt_user_hit *hits, int max)
{
    return rt_shape_intersect((const rt_shape *)user, ray, hits, max);
}
static int rt__sh_inside_fn(const void *user, rt_vec3 p) { return rt_shape_inside((const rt_shape *)user, p); }

RTDEF void rt_shape_desc(const rt_shape *s, int material, unsigned flags, rt_user_desc *d)
{
    rt__sv lo, hi;
    memset(d, 0, sizeof *d);
    d->intersect = rt__sh_intersect_fn;
    d->inside = rt__sh_inside_fn;
    d->user = s;
    d->material = material;
    d->flags = flags;
    if (rt__sh_bounds(s, &lo, &hi)) { d->lo = rt__sv_out(lo); d->hi = rt__sv_out(hi); }
    else d->unbounded = 1;
}

RTDEF rt_result rt_scene_add_shape(rt_scene *sc, const rt_shape *s, int material, unsigned flags, int *object)
{
    rt_user_desc d;
    if (object) *object = -1;
    if (!sc || !s || s->type == RT_SHAPE_NONE) return RT_ERROR_INVALID_ARGUMENT;
    rt_shape_desc(s, material, flags, &d);
    return rt_scene_add_user(sc, &d, object);
}

#endif /* RT_SHAPES_IMPLEMENTATION_DONE */
#endif /* RT_SHAPES_IMPLEMENTATION */
