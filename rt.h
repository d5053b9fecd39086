/* rt.h - a minimal Whitted ray tracer with POV-Ray 3.7's camera and finish model.
   MIT licence (see the end of this file). Its version is RT_VERSION (see VERSION).

   A scene of spheres, planes, triangles and meshes, with POV-Ray's pigments, finishes,
   interiors, point lights and cameras, rendered into a float framebuffer as POV-Ray 3.7
   renders it: ambient, diffuse, phong and specular light with shadows through transparent
   objects, reflection, refraction and interior fade. The tracer can be driven piece by
   piece through replaceable programs (ray generation, closest hit, any hit, miss).

CONTENTS
   USAGE, CONFIGURATION, COORDINATES AND UNITS, OPTION STRUCTS, OBJECT IDS, ERRORS,
   THREADS, BVH, PROGRAMS, VERSION, and FUNCTIONS: the contract of every public function,
   in the groups of the declarations below (results, scene, objects, materials, lights,
   camera, render, programs, image output, vector helpers).

USAGE
   In exactly one C or C++ file:
       #define RT_IMPLEMENTATION
       #include "rt.h"
   Everywhere else just #include "rt.h". Needs libc and libm only (link with -lm).

   The data path is: scene -> BVH -> camera rays -> trace -> shade -> float framebuffer.

       rt_scene *s;
       rt_material m = rt_material_default();          // POV-Ray's defaults
       int mat;
       rt_light light = rt_light_default();
       rt_camera cam;
       rt_camera_desc cd = {0};                          // zero: POV-Ray's camera{}
       float *fb = malloc(640 * 480 * 3 * sizeof(float));
       rt_render_desc rd = {0};

       rt_scene_create(&s, NULL);
       m.pigment.color[0] = rt_rgbft_rgb(1, 0, 0);
       rt_scene_add_material(s, &m, &mat);
       rt_scene_add_sphere(s, rt_vec(0, 0, 0), 1, mat, 0, NULL);  // NULL: no id wanted
       light.position = rt_vec(10, 10, -10);
       rt_scene_add_light(s, &light, NULL);
       rt_scene_commit(s);                               // validates, builds the BVH

       cd.location = rt_vec(0, 0, -5); cd.look_at = rt_vec(0, 0, 0); cd.has_look_at = 1;
       cd.right = rt_vec(640.0 / 480.0, 0, 0);
       rt_camera_init(&cam, &cd);
       rd.width = 640; rd.height = 480; rd.camera = &cam; rd.framebuffer = fb;
       rt_render(s, &rd);                                // linear RGB, row 0 at the top
       rt_write_pfm("out.pfm", fb, 640, 480);
       rt_scene_destroy(s);

   Every call above returns an rt_result that real code checks (see ERRORS).

CONFIGURATION (define before including the implementation)
   RT_FLOAT          compute in float instead of double (rt_real). Double is the default: it
                     matches POV-Ray, which computes in double, and survives extreme scenes.
   RT_STATIC         make every function static (RTDEF), for private use in one file.
   RTDEF             linkage of the public functions (default: extern).
   RT_MALLOC(sz,u), RT_FREE(p,u)
                     the allocator used when a scene has none (u is the user pointer).
   RT_ASSERT(x)      internal invariants (default: assert from <assert.h>).
   RT_MAX_INTERIORS  depth of the interior (ior) stack a ray carries (default 16).
   RT_SECONDS()      a clock in seconds for the build and render times in rt_stats.
   The compile-out macros, each of which removes code and its cost:
   RT_NO_TRIANGLES, RT_NO_SPHERES, RT_NO_PLANES
                     compile out a primitive type; adding one then fails with
                     RT_ERROR_UNSUPPORTED.
   RT_NO_REFRACTION  compile out filter/transmit, refraction and transparent shadows;
                     every surface is then opaque.
   RT_NO_BVH         compile out the BVH; bounded primitives are tested one by one.
   RT_NO_USER_GEOMETRY
                     compile out user geometry; rt_scene_add_user() then fails with
                     RT_ERROR_UNSUPPORTED.
   RT_NO_IRID        compile out the iridescence of finishes (rt_finish.irid is ignored).
   RT_NO_INSIDE_MATERIAL
                     compile out the material seen from behind a surface (rt_material.inside
                     is ignored).
   RT_NO_SIMD        no SIMD in the BVH (by default its box test uses AVX where the compiler
                     targets AVX, e.g. -mavx2, else SSE2 on x86-64, and its build SSE2); the
                     portable C computes the very same bits.
   (RT_OBJECT_NO_SHADOW, and its deprecated old name RT_NO_SHADOW, is not one of them: it
   is a run-time flag of one object.)

   Features a scene does not use cost nothing at run time: rt_scene_commit() derives what
   the scene uses (rt_scene_info.features), and no transmission code runs without a
   transparent material, no reflection ray is cast without a reflective finish, no shadow
   ray without a light or for a shadowless light, and a scene of a few primitives has no BVH.

COORDINATES AND UNITS
   POV-Ray's: left-handed, +x right, +y up, +z into the screen with the default camera.
   Colours are linear floats and nothing is clamped. Angles are in degrees.

OPTION STRUCTS
   Description structs (rt_scene_desc, rt_camera_desc, rt_render_desc, rt_mesh_desc) mean
   "defaults" when zero-initialised: = {0} in C, memset or = {} in C++. Material, light and
   settings structs start from rt_material_default(), rt_light_default() and
   rt_settings_default(), because POV-Ray's defaults are not zero.

OBJECT IDS
   Each rt_scene_add_* function ends in an optional int *id (NULL: not wanted) and stores
   there the id of what it added, or -1 when it fails. Objects (spheres, planes, triangles,
   smooth triangles, meshes) share one numbering, 0, 1, 2, ... in the order they are added;
   a failed add takes no id. It is the id a hit reports (rt_hit.object), and so what the
   record program, and the ray tree of build/rt --ray-tree, calls an object. Materials and
   lights are numbered the same way, each on its own.
   The flags argument of an object takes RT_OBJECT_NO_SHADOW: the object casts no shadow
   (it is still seen, reflected and refracted); RT_OBJECT_NO_IMAGE: camera rays and the rays
   refracted from them do not see it; RT_OBJECT_NO_REFLECTION: reflected rays and the rays
   that go on from them do not see it (rt_path.reflected); RT_OBJECT_HOLLOW (see fog);
   RT_OBJECT_DOUBLE_ILLUMINATE: lights behind its surface light it as those in front.
   RT_OBJECT_LIGHT_GROUP(k) (POV-Ray's light_group, k 1..RT_OBJECT_LIGHT_GROUP_MAX): only
   the lights of group k (rt_light.group) light it, and the lights of no group too with
   RT_OBJECT_GLOBAL_LIGHTS; an object of no group is lit by the lights of no group only.
   Shadows do not depend on groups: every object casts them from every light.

ERRORS
   Every call that can fail returns an rt_result; RT_OK is 0. rt_result_string() names it.
   Invalid primitives (NaN or infinite coordinates, zero-area triangles, radius <= 0, a zero
   plane normal) are rejected: the add call returns RT_ERROR_DEGENERATE, or, for a mesh,
   skips the triangle; either way it is counted in rt_scene_info.rejected and never reaches
   the BVH.

THREADS
   No global or static mutable state. A committed scene is read-only: any number of threads
   may call rt_render() on disjoint rectangles (row and column ranges) of one framebuffer at
   once, each with its own rt_render_desc (and its own rt_stats). The result does not depend
   on the split, antialiased or not; the one exception is POV-Ray's shadow cache, on only with
   rt_settings.shadow_tolerance: there a point within that tolerance of an opaque occluder is
   shadowed or not by what the same call (or rt_render_desc.shadow_cache) shaded before it,
   as in POV-Ray, whose images also depend on its threads' blocks there.
   rt_scene_commit() builds the BVH on the calling thread, or on the caller's threads through
   rt_scene_desc.parallel_for; the BVH is the same either way.

BVH
   Binned SAH (16 bins) over the primitives' bounds, collapsed into nodes of 8 children whose
   boxes are tested together; the triangles are stored in leaf order. The boxes are floats
   rounded outward and the box test is conservative in both precisions, so the BVH only
   decides what is tested, never what is hit. Building is O(n log n); the BVH and the triangles
   take about 100 bytes per triangle in double, 64 in float. make bench measures it all
   against Embree.

USER GEOMETRY (the seam for new shapes, as OptiX's intersection programs, Embree's user geometry)
   rt's own primitives are spheres, planes and triangles. Any other surface is a user
   primitive (rt_scene_add_user, rt_user_desc): its bounds, a box or none (like a plane), an
   intersection program that writes the hits of a ray in (tmin, tmax] nearest first, each with
   its point, outward normal, an error bound for the point, and whether the ray enters or
   leaves the solid (all of them, for CSG; the tracer asks for the nearest only), an optional
   inside test, a user pointer, a material and object flags, and optionally parts with their
   own materials and flags (a CSG's children). Bounded ones share the BVH with
   the spheres. Secondary rays leave a user hit as they leave rt's own (rt_offset_origin):
   past the point's error bound, which the program reports or rt_user_default_perr() assumes.
   A scene without user primitives runs none of it (RT_FEATURE_USER is clear).
   examples/rt_shapes.h builds POV-Ray's box, cylinder, cone, disc, torus and quadric, and
   affine transforms of them and of spheres, on it.

PIGMENT PROGRAMS (the seam for patterns)
   rt's own pigments are a solid colour and the checker. Any other colouring is a pigment
   program (rt_pigment.program): a function from the hit point in world space (and the hit,
   for programs that want the object or the triangle) to a colour with filter and transmit,
   called with rt_pigment.user wherever rt would evaluate the built-in pigment (shading, and
   shadow rays through transparent surfaces). The caller keeps what user points to alive
   and unchanged as long as the scene is used; the program is called from any number of
   render threads at once, so it may only read it. Filter and transmit work as a solid
   colour's, point by point. rt_pigment.opaque promises that the program never returns a
   nonzero filter or transmit: shadow rays then stop at the surface without calling it, and
   a scene of such surfaces needs no transmission. A NULL program costs nothing: the
   built-in pigments run as before. validate/pov builds POV-Ray's pattern pigments on it.

NORMAL PROGRAMS (the seam for bumps)
   A material may perturb its shading normal, as POV-Ray's `normal { bumps }` does: its
   normal program (rt_material.normal.program) gets the hit point in world space, the hit,
   and the unit shading normal already turned to face the ray, and returns the perturbed
   normal in world space (any nonzero length: rt normalises it). As in POV-Ray 3.7 the
   result is not turned to face the ray again: a steep bump may face away from it, and
   lights then leave it dark. The perturbed normal is what the lights (diffuse and
   highlights), the Fresnel term, the reflected and the refracted rays use (refraction
   turns it to face the ray for the bending); a mirror ray (reflection or total internal
   reflection) that the perturbed normal would send below the surface is mended with the
   unperturbed one: mirrored about it instead where the perturbed normal faces away from
   that ray too, else mirrored once more about it. Shadow rays and the offset of secondary
   rays keep the geometry. A result that is not finite or is zero leaves the normal
   unperturbed. The same rules as for pigment programs apply to user (read-only, called
   from any thread); a NULL program costs nothing.

LAYERED MATERIALS (POV-Ray's layered textures)
   rt_material.layer_below, when nonzero, is 1 + the id of the material of the layer
   beneath, which must have been added before (so layers never form a loop). The default
   shading then works through the layers top-down as POV-Ray 3.7 does: each layer's
   ambient, emission, diffuse and highlights, with its own pigment and finish, are added
   scaled by F, the product of the filter colours (c*f + t, with conserve_energy also
   1 - reflectivity) of the layers above it; each layer's reflection is added, unfiltered,
   with the ray weight scaled by F's grey; the layers stop where F's grey falls to
   adc_bailout; the transmitted ray is filtered by the whole product. Shadow rays pass the
   product of all layers' filter colours. The object's interior is the top material's.
   With RT_NO_REFRACTION only the top layer is seen. A material without layer_below costs
   one test.

MATERIAL MAPS (POV-Ray's texture_map and average textures)
   rt_material.map, when set, makes the material a blend of others: called with the hit
   point (world space, which it may move: the point the materials' pigments are then
   evaluated at, their lighting staying at the hit), the hit (its n facing the ray, not
   perturbed: but once a material with a normal program has been shaded at the point, that
   perturbed normal, not made unit, as POV-Ray's slope pattern sees it) and map_user, it
   writes up to RT_MATERIAL_MAP_MAX material ids and their weights and returns how many (at
   least 1). Each of those materials is shaded in full, in that order (layers, lights,
   reflection, transmission; its rays keep the weight of the ray that hit, as POV-Ray's do;
   a later one's maps and pigments without a normal of their own see the last perturbed
   normal too) and the colours are summed with the weights; shadow rays pass the weighted
   sum of their filter colours. The map material's own pigment and finish are not used, its
   interior is the object's. As pigment programs, it is called from render threads at once.
   A scene with a map is treated as one that may reflect and transmit.

INSIDE MATERIALS (POV-Ray's interior_texture)
   rt_material.inside, when nonzero, is 1 + the id of a material added before: a hit whose
   unperturbed normal (rt_hit.n before any normal program: the geometric normal, the
   interpolated one of smooth triangles, the outward normal of user geometry, which CSG
   turns for subtracted and inverted parts) points along the ray gets that material as
   rt_hit.material, for shading and for shadow rays alike. The inside material's own inside
   is not followed. The medium a surface bounds stays the one of the object or part.
   Without any inside material it costs nothing; RT_NO_INSIDE_MATERIAL compiles it out.

PROGRAMS (the OptiX-like seams)
   A render is driven by four programs, each replaceable through rt_programs in the render
   description (NULL means the default), all receiving rt_programs.user:
     raygen       (ctx, x, y)          -> colour of the image point (x, y);
                  default: POV-Ray's camera ray, then rt_trace().
     closest_hit  (ctx, ray, hit, path)-> colour of a surface hit;
                  default: rt_shade_povray(), the POV-Ray 3.7 finish model.
     any_hit      (ctx, ray, hit, att) -> for each occluder a shadow ray meets, in order of
                  distance: multiply *att by what passes and return RT_CONTINUE, or return
                  RT_STOP for full shadow. Default: POV-Ray's filter/transmit shadows.
     miss         (ctx, ray, path)     -> colour of a ray that hits nothing;
                  default: the scene's sky (rt_settings.sky), else its background.
   and one observer, for debugging (build/rt --ray-tree draws what it sees):
     record       (ctx, rec)           -> called for every ray traced, shadow rays too, once
                  its colour is known (rt_ray_record); default: none. With it, shadow rays
                  always find their occluder, so they cost a little more.
   Inside them, rt_trace(), rt_intersect(), rt_occluded() and rt_shadow() may be called.

VERSION
   RT_VERSION_MAJOR, RT_VERSION_MINOR, RT_VERSION_PATCH (integers) and RT_VERSION, the
   string "MAJOR.MINOR.PATCH" made from them.

FUNCTIONS (all RTDEF; the declarations below repeat each contract in a line)

   Results
   const char *rt_result_string(rt_result r);
       A constant English name of r; "unknown result" for a value that is none.

   Scene
   rt_result rt_scene_create(rt_scene **out, const rt_scene_desc *desc);
       A new empty scene with POV-Ray's global defaults (rt_settings_default()). desc may be
       NULL; a zero desc means the default allocator and a build on the calling thread. With
       desc->parallel_for, rt_scene_commit() hands the BVH build's independent parts to it
       (see rt_scene_desc). *out is NULL on failure.
   void rt_scene_destroy(rt_scene *s);
       Frees everything the scene owns. NULL is allowed.
   rt_settings rt_settings_default(void);
       POV-Ray 3.7's global settings: ambient_light 1, max_trace_level 5, adc_bailout 1/255,
       a black background.
   rt_result rt_scene_set_settings(rt_scene *s, const rt_settings *g);
       Global settings: background, ambient_light, max_trace_level, adc_bailout,
       sphere_tangent_tolerance, min_depth, shadow_tolerance, plane_points_on_ray and the sky
       program. Fails with RT_ERROR_INVALID_ARGUMENT for NaN values, a max_trace_level outside
       1..256, a sphere_tangent_tolerance outside [0, 1) or a min_depth or shadow_tolerance
       that is negative or infinite.
   rt_result rt_scene_commit(rt_scene *s);
       Validates material references, derives the features in use and builds the BVH. Must be
       called after the last add and before rendering; adding again needs another commit.
   rt_result rt_scene_get_info(const rt_scene *s, rt_scene_info *info);
       Counts of objects, rejected primitives, BVH nodes and depth, the features in use.

   Objects (each stores its object id in *id, see OBJECT IDS; flags: RT_OBJECT_NO_SHADOW, _NO_IMAGE, _NO_REFLECTION, _HOLLOW)
   rt_result rt_scene_add_sphere(rt_scene *s, rt_vec3 centre, rt_real radius, int material,
                                 unsigned flags, int *id);
       A sphere; its inside is the ball.
   rt_result rt_scene_add_plane(rt_scene *s, rt_vec3 normal, rt_real d, int material,
                                unsigned flags, int *id);
       POV-Ray's plane { normal, d }: the points p with normalize(normal).p = d (d is not
       divided by |normal|), seen from both sides; its inside is the half-space behind it.
   rt_result rt_scene_add_triangle(rt_scene *s, rt_vec3 a, rt_vec3 b, rt_vec3 c, int material,
                                   unsigned flags, int *id);
       A flat triangle, seen from both sides.
   rt_result rt_scene_add_smooth_triangle(rt_scene *s, const rt_vec3 p[3], const rt_vec3 n[3],
                                          int material, unsigned flags, int *id);
       A triangle with vertex normals, which are normalised and interpolated. As in POV-Ray,
       one whose normals do not all lie strictly on one side of its plane is rejected
       (RT_ERROR_DEGENERATE).
   rt_result rt_scene_add_mesh(rt_scene *s, const rt_mesh_desc *mesh, int *id);
       An indexed triangle mesh; vertices (and normals, if given) are copied. It is one object
       (one id, one interior for refraction; rt_hit.prim tells its triangles apart). Invalid
       triangles are skipped and counted; an index out of range fails the call with
       RT_ERROR_INVALID_ARGUMENT and adds nothing. With normals, shading interpolates them; a
       zero or non-finite vertex normal, or an interpolated normal that cancels to zero, falls
       back to the face normal.
   rt_result rt_scene_add_user(rt_scene *s, const rt_user_desc *desc, int *id);
       A user primitive: bounds and an intersection program (see USER GEOMETRY and its
       prototype for the contract).
   rt_real rt_user_default_perr(const rt_ray *ray, const rt_user_hit *hit);
       The error bound assumed for a user hit's point that reports none.

   Materials
   rt_material rt_material_default(void);
       POV-Ray 3.7's defaults: a black opaque pigment, ambient 0.1, diffuse 0.6, phong_size
       40, roughness 0.05, brilliance 1, reflection falloff and exponent 1, ior 1.
   rt_result rt_scene_add_material(rt_scene *s, const rt_material *m, int *id);
       Copies m; its id (0, 1, ...) goes in *id and is what the add functions take as
       material. References are checked by rt_scene_commit().
   rt_rgbft rt_pigment_eval(const rt_pigment *p, rt_vec3 point);
       The pigment's colour at a point: the solid colour, or, for the checker, color[0] on
       the unit cubes whose lowest corner's coordinates sum to an even number and color[1]
       on the others, the pattern scaled by scale, then moved by translate; with a program,
       what the program returns for the point (its hit argument NULL).

   Lights
   rt_light rt_light_default(void);
       A white point light at the origin, without fade, casting shadows.
   rt_result rt_scene_add_light(rt_scene *s, const rt_light *light, int *id);
       Copies a light; its id (0, 1, ...) goes in *id. RT_ERROR_INVALID_ARGUMENT for a NaN
       or infinite field, an unknown type or an area grid outside 1..1024 per axis.
       Zero type, parallel and area: a point light. As POV-Ray 3.7 computes them:
       spot (cos g = the angle's cosine between point_at - position and the way to the
       point): cos g ^ tightness, times a cubic step in the cosine from cos falloff to
       cos radius; cylinder: beams parallel to the axis, (1 - r / falloff) ^ tightness at
       a distance r from the axis, with a cubic step from r = radius to falloff; parallel:
       one direction for every point and a shadow ray projected on it. fade_distance and
       fade_power act on the shadow ray's length. An area light averages the shadow of its
       samples by POV-Ray's recursive subdivision (adaptive levels, corners that differ by
       more than 0.1), which weighs them unevenly unless the sizes are 2^k; the cone, beam,
       fade and highlights come from the centre ray, except with area.illumination.
       Jitter is rt's own (a hash of the point and the sample): POV-Ray's is random.
   rt_result rt_scene_add_fog(rt_scene *s, const rt_fog *fog, int *id);
       Adds one of POV-Ray's fogs (type 1: constant, 2: ground fog over up, fog_offset and
       fog_alt). Every ray segment outside any object with an interior gets
       C = sum (1 - att_i) rgb_i + prod T_i * C, att = max(exp(-w rho / distance), transmit),
       T = att ((1 - filter) + filter rgb), w the segment's length (2e10 for a miss);
       fog.turbulence, if set, thins w as the rt_fog comment says.
       Shadow rays see no fog, except those of a point light with media_attenuation: from
       the last transparent occluder to the light they pass prod T_i.
   rt_result rt_scene_add_rainbow(rt_scene *s, const rt_rainbow *rainbow, int *id);
       Adds one of POV-Ray's rainbows. Like a fog it covers every ray segment outside any
       object with an interior (that is not hollow), under the fogs: a ray at theta
       degrees from direction (theta <= 90) takes the colour c at the point (i, 0, 0),
       i = (theta - angle + width / 2) / width (+ jitter in [-jitter, jitter), a hash of the
       ray), for 0 <= i < 1 - 1e-10, and within arc_angle / 2 of up around direction, its
       transmit raised by a cubic step from falloff_angle / 2 to arc_angle / 2. With
       k = max(exp(-w / distance), c.t), w the segment's length (2e10 for a miss):
       C = (1 - k) rgb + k ((1 - (1 - k) f) + (1 - k) f rgb) C.
       Where several rainbows cover a ray, C is the mean of what each makes of it.

   Camera
   rt_result rt_camera_init(rt_camera *cam, const rt_camera_desc *desc);
       Resolves a camera description as POV-Ray's parser does (defaults, angle, look_at/sky,
       handedness). RT_ERROR_INVALID_ARGUMENT for degenerate vectors or angle >= 180.
   int rt_camera_ray(const rt_camera *cam, double x, double y, int width, int height,
                     rt_ray *ray);
       The ray through image point (x, y), in pixels from the top-left corner (the centre of
       pixel (i, j) is (i + 0.5, j + 0.5)). Returns 0 where the camera has no ray (outside a
       fisheye circle); the pixel is then black.

   Render
   rt_result rt_render(const rt_scene *s, const rt_render_desc *desc);
       Renders rows [row_begin, row_end) and columns [col_begin, col_end) of a width x height
       image into desc->framebuffer (width*height*3 floats, RGB, row 0 at the top; only that
       rectangle is written): one sample at each pixel centre, samples x samples stratified
       samples when samples > 1, or POV-Ray's antialiasing when antialias.method is 1 or 2
       (rt_antialias). The pixels do not depend on how an image is split into calls (but see
       THREADS for rt_settings.shadow_tolerance); desc->shadow_cache keeps that cache across
       calls; with
       method 1 a call computes the whole of each block it touches (antialias.block_size),
       so calls on whole blocks waste nothing. RT_ERROR_INVALID_ARGUMENT for a rectangle
       outside the image (with antialiasing: outside antialias.rect_begin..rect_end) or an
       antialias field out of its range; RT_ERROR_OUT_OF_MEMORY where antialiasing's
       scratch space (of about (block_size + 1)^2 + (2^(depth-1) + 1)^2 samples) is not there.
       Adds to *desc->stats if given. render_seconds is the call's wall-clock time where
       <time.h> offers CLOCK_MONOTONIC (POSIX), else its processor time (clock()), which with
       several threads at once counts the others' work too; define RT_SECONDS() to choose.
   void rt_context_init(rt_context *ctx, const rt_scene *s, const rt_render_desc *desc);
   rt_color rt_sample(rt_context *ctx, double x, double y);
       For callers that drive their own sampling: a context for one thread, and the colour of
       image point (x, y) through the raygen program.
   rt_sample_result rt_sample_ex(rt_context *ctx, double x, double y);
       The same sample with what antialiasing compares: with the default raygen, a point
       where the camera has no ray (rt_camera_ray returns 0, e.g. outside a fisheye circle)
       is black with transmit 1 and has_ray 0, and the raygen program does not run; a custom
       raygen's samples have a ray (has_ray 1, transmit 0) unless it calls rt_no_ray().

   Programs: what a program may call (see PROGRAMS)
   rt_color rt_trace_camera(rt_context *ctx, const rt_ray *ray);
       What a raygen program traces for a camera ray of its own: rt_trace() of the ray with
       the primary path, which starts inside the objects whose inside holds ray->org, as
       the default raygen's rays do.
   void rt_no_ray(rt_context *ctx);
       Called by a raygen program: the sample being taken has no ray (rt_sample_ex gives it
       has_ray 0 and transmit 1, POV-Ray's transparent black); the raygen returns black.
   rt_color rt_trace(rt_context *ctx, const rt_ray *ray, const rt_path *path);
       Traces one ray as POV-Ray does: black when path->level >= max_trace_level or
       path->weight < adc_bailout, the miss program when nothing is hit, else the closest-hit
       program. ray->tmin is usually 0: spawned rays start from rt_offset_origin().
   int rt_intersect(rt_context *ctx, const rt_ray *ray, rt_hit *hit);
       Closest hit in (tmin, tmax); 1 on a hit (hit filled), else 0. Of hits at the very
       same distance, the first-added object's (then its lowest triangle's) wins, whatever
       the BVH. A ray with a NaN or infinite component, or a zero direction, hits nothing.
   int rt_occluded(rt_context *ctx, const rt_ray *ray);
       1 if any object that casts shadows lies in (tmin, tmax).
   uint64_t rt_intersect_packet(rt_context *ctx, const rt_ray *rays, int n, rt_hit *hits);
   uint64_t rt_occluded_packet(rt_context *ctx, const rt_ray *rays, int n);
       rt_intersect() and rt_occluded() of rays[0 .. n), n <= RT_PACKET_MAX (64), traced
       together: bit i of the result is ray i's return value (hits[i] filled where it is 1).
       The answers are the very ones of the single-ray calls, bit for bit, in every case;
       only the speed differs. Coherent rays (a tile's camera rays, shadow rays from a tile
       to one light) share the BVH's nodes and are culled as a bundle where none of them
       can meet a box; scattered rays gain nothing. A scene with user geometry takes them
       one by one. The shadow cache (rt_render_desc.shadow_cache) is left holding the
       occluder of the last ray the BVH found occluded, as rt_occluded() leaves its own.
   rt_color rt_shadow(rt_context *ctx, const rt_hit *hit, const rt_path *path, rt_vec3 l,
                      rt_real dist, rt_color light);
       The part of `light` that reaches hit->p from a point light at distance dist in unit
       direction l: the shadow ray starts just off the surface (rt_offset_origin) and meets
       each shadow-casting object in order of distance through the any_hit program. It starts
       in the interiors of path (the ray that hit; NULL: none), and where it leaves an
       interior with a fade, the light fades over the distance inside, as in POV-Ray.
   rt_vec3 rt_offset_origin(const rt_hit *hit, rt_vec3 dir);
       A point next to hit->p, on the side of the surface that dir points to, far enough that
       a ray from it never hits the same surface again through rounding (error-bounded, so it
       works at every scale).
   rt_color rt_shade_povray(rt_context *ctx, const rt_ray *ray, const rt_hit *hit,
                            const rt_path *path);
       The default closest-hit program, for custom programs that extend it: ambient and
       emission, each light's diffuse and highlights past its shadow, then the transmitted
       and the reflected ray, traced with rt_trace().

   Image output
   rt_result rt_write_ppm(const char *path, const float *rgb, int width, int height);
   rt_result rt_write_pfm(const char *path, const float *rgb, int width, int height);
       Binary PPM (8-bit, sRGB-encoded, rounded to nearest) and PFM (linear float) of a
       framebuffer as rt_render() writes it. The file is written to path + ".tmp" and
       renamed, so it is either whole or absent (two writers of one path at the same time
       would share that temporary); RT_ERROR_IO when it cannot be.

   Vector helpers (static inline, in every file that includes rt.h)
   rt_vec3 rt_vec(rt_real x, rt_real y, rt_real z);
   rt_color rt_rgb(float r, float g, float b);
   rt_rgbft rt_rgbft_rgb(float r, float g, float b);
       Constructors; rt_rgbft_rgb's filter and transmit are 0 (opaque).
*/
#ifndef RT_INCLUDE_RT_H
#define RT_INCLUDE_RT_H

/* The version of rt.h: the one place it is written (the Makefile reads it from here). */
#define RT_VERSION_MAJOR 0
#define RT_VERSION_MINOR 1
#define RT_VERSION_PATCH 0
#define RT__STR(x) #x
#define RT__XSTR(x) RT__STR(x)
#define RT_VERSION \
    RT__XSTR(RT_VERSION_MAJOR) "." RT__XSTR(RT_VERSION_MINOR) "." RT__XSTR(RT_VERSION_PATCH)

#include <stddef.h>
#include <stdint.h>

#ifndef RTDEF
#ifdef RT_STATIC
#if defined(__GNUC__) || defined(__clang__)
#define RTDEF static __attribute__((unused))
#else
#define RTDEF static
#endif
#else
#define RTDEF extern
#endif
#endif

#ifndef RT_MAX_INTERIORS
#define RT_MAX_INTERIORS 16
#endif

#ifdef __cplusplus
extern "C" {
#endif

#ifdef RT_FLOAT
typedef float rt_real;
#else
typedef double rt_real;
#endif

typedef struct rt_vec3 { rt_real x, y, z; } rt_vec3;
typedef struct rt_color { float r, g, b; } rt_color;
/* A POV-Ray colour: rgb, filter (tints what passes), transmit (lets it pass untinted). */
typedef struct rt_rgbft { float r, g, b, f, t; } rt_rgbft;

typedef enum rt_result {
    RT_OK = 0,
    RT_ERROR_INVALID_ARGUMENT, /* NULL pointer, bad size, NaN where a number is needed */
    RT_ERROR_OUT_OF_MEMORY,
    RT_ERROR_DEGENERATE,       /* the primitive was rejected (and counted) */
    RT_ERROR_UNSUPPORTED,      /* compiled out, or not implemented for this camera type */
    RT_ERROR_NOT_COMMITTED,    /* render before rt_scene_commit() */
    RT_ERROR_IO                /* a file could not be written */
} rt_result;

typedef struct rt_allocator {
    void *(*alloc)(size_t size, void *user); /* NULL: RT_MALLOC */
    void (*free)(void *ptr, void *user);
    void *user;
} rt_allocator;

typedef struct rt_scene_desc {
    rt_allocator allocator;
    /* Optional: the caller's threads for rt_scene_commit(). parallel_for must call
       task(i, data) once for every i in [0, n), on any threads in any order, and return when
       all have returned. NULL: the BVH is built on the calling thread. The BVH is the same
       either way. */
    void (*parallel_for)(int n, void (*task)(int i, void *data), void *data, void *user);
    void *parallel_user;           /* passed to parallel_for as user */
} rt_scene_desc;

/* ---- materials: POV-Ray's pigment, finish and interior ---- */
typedef enum rt_pigment_type { RT_PIGMENT_SOLID = 0, RT_PIGMENT_CHECKER } rt_pigment_type;
struct rt_hit;
/* A pigment program (see PIGMENT PROGRAMS): the colour at `point`, the hit point in world
   space. hit is the hit being shaded (its object, material, triangle and barycentrics; its
   n the shading normal facing the ray, perturbed by the material's normal), or NULL when
   called through rt_pigment_eval(). Called concurrently from render threads: it
   may read user, never change it. */
typedef rt_rgbft (*rt_pigment_program)(rt_vec3 point, const struct rt_hit *hit, void *user);
typedef struct rt_pigment {
    rt_pigment_type type;
    rt_rgbft color[2];   /* solid: color[0]; checker: the two colours */
    rt_vec3 scale;       /* checker pattern transform: scale (zero components mean 1), */
    rt_vec3 translate;   /* then translate */
    rt_pigment_program program;   /* non-NULL: the pigment; type, color, scale, translate unused */
    void *user;                   /* passed to program */
    int opaque;                   /* program only: it never returns filter or transmit != 0 */
} rt_pigment;

/* A normal program (see NORMAL PROGRAMS): the perturbed shading normal at `point` (world
   space) for the unit normal n, which faces the ray; hit is the hit being shaded. Called
   concurrently from render threads: it may read user, never change it. */
typedef rt_vec3 (*rt_normal_program)(rt_vec3 point, const struct rt_hit *hit, rt_vec3 n, void *user);
typedef struct rt_normal {
    rt_normal_program program;     /* NULL: the surface's own normal */
    void *user;                    /* passed to program */
} rt_normal;

/* The factor of the iridescent film's thickness at a point (world space), as POV-Ray's irid
   turbulence varies it. */
typedef double (*rt_irid_program)(rt_vec3 point, void *user);

typedef struct rt_finish {
    rt_color ambient, emission;
    float diffuse, brilliance;
    float phong, phong_size;
    float specular, roughness;     /* roughness 0 makes specular a constant */
    float metallic;                /* highlight tint by the pigment, 0..1 */
    rt_color reflection_min, reflection_max;
    int reflection_fresnel;        /* fresnel on: min/max blended by the Fresnel term */
    float reflection_falloff;      /* 1 by default */
    float reflection_exponent;     /* 1 by default */
    float reflection_metallic;
    int conserve_energy;
    /* POV-Ray's irid: thin-film interference tints each light's colour before the diffuse
       term and highlights, by 1 + irid cos(2 pi t (|n.l| + |n.v|) / wavelength) per channel
       (t: irid_thickness, times irid_film(point) where that is set), and so the colour seen by
       a mirror ray (reflection, total internal reflection; l its direction); irid 0: none */
    float irid, irid_thickness;
    rt_color irid_wavelength;      /* rt_material_default(): 0.70, 0.52, 0.48 */
    rt_irid_program irid_film;     /* NULL: the film is irid_thickness everywhere */
    void *irid_user;               /* passed to irid_film */
} rt_finish;

typedef struct rt_interior {
    float ior;                     /* 1 by default: transparent surfaces do not bend rays */
    float fade_distance, fade_power;
    rt_color fade_color;
    float caustics;                /* 0, or the exponent e of POV-Ray's fake caustics: a shadow
                                      ray crossing the surface carries 1 + |n.l|^e times the
                                      light (n: the perturbed normal; POV-Ray's caustics c
                                      is e = 45 c) */
} rt_interior;

/* A material map (see MATERIAL MAPS): the ids of the materials the surface is made of at
   point and their weights; returns their number, 1..RT_MATERIAL_MAP_MAX. */
#define RT_MATERIAL_MAP_MAX 8
typedef int (*rt_material_map_program)(rt_vec3 *point, const struct rt_hit *hit, void *user, int *ids, float *weights);

typedef struct rt_material {
    rt_pigment pigment;
    rt_finish finish;
    rt_interior interior;
    rt_normal normal;              /* optional perturbation of the shading normal */
    int layer_below;               /* 0, or 1 + the id of the layer beneath (LAYERED MATERIALS) */
    rt_material_map_program map;   /* non-NULL: a blend of materials (MATERIAL MAPS) */
    void *map_user;                /* passed to map */
    int inside;                    /* 0, or 1 + the id of the material seen where a ray meets
                                      the surface from behind its normal (INSIDE MATERIALS) */
} rt_material;

/* object flags (the flags argument of the rt_scene_add_* functions, rt_mesh_desc.flags) */
#define RT_OBJECT_NO_SHADOW 1u     /* the object casts no shadow (it is still seen) */
#define RT_OBJECT_HOLLOW 2u        /* POV-Ray's hollow: rays inside it still get the fog */
/* POV-Ray's no_image: not seen by camera rays, nor by the see-through and refracted rays that
   go on from them (it still casts shadows and is seen in reflections) */
#define RT_OBJECT_NO_IMAGE 4u
/* POV-Ray's no_reflection: not seen by reflected rays, nor by the rays that go on from them */
#define RT_OBJECT_NO_REFLECTION 8u
/* POV-Ray's double_illuminate: lit from both sides, a light behind the surface as one in
   front (diffuse by |n.l|) */
#define RT_OBJECT_DOUBLE_ILLUMINATE 16u
/* POV-Ray's light_group: lit only by the lights of group k (rt_light.group), k from 1 to
   RT_OBJECT_LIGHT_GROUP_MAX; with RT_OBJECT_GLOBAL_LIGHTS by the lights of no group too */
#define RT_OBJECT_GLOBAL_LIGHTS 32u
#define RT_OBJECT_LIGHT_GROUP(k) ((unsigned)(k) << 8)
#define RT_OBJECT_LIGHT_GROUP_MAX 0xffffffu
/* Deprecated: the old name of RT_OBJECT_NO_SHADOW, kept so that existing code compiles. It
   is a run-time flag, not one of the compile-time RT_NO_* macros. */
#define RT_NO_SHADOW RT_OBJECT_NO_SHADOW

typedef struct rt_mesh_desc {
    const rt_real *positions;      /* 3 per vertex */
    const rt_real *normals;        /* optional, 3 per vertex: smooth shading */
    size_t vertex_count;
    const uint32_t *indices;       /* 3 per triangle */
    size_t triangle_count;
    int material;
    unsigned flags;
} rt_mesh_desc;

typedef enum rt_light_type { RT_LIGHT_POINT = 0, RT_LIGHT_SPOT, RT_LIGHT_CYLINDER } rt_light_type;

/* POV-Ray's area_light: size1 x size2 point lights spread over axis1 and axis2 around the
   light's position; size1 = size2 = 0: none. */
typedef struct rt_area_light {
    rt_vec3 axis1, axis2;
    int size1, size2;                /* 1..1024 each (both 0: not an area light) */
    int adaptive;                    /* POV-Ray's adaptive level; rt_light_default(): 100 */
    int jitter;                      /* move each sample by rt's own deterministic sequence */
    int circular;                    /* the grid mapped onto a disc */
    int orient;                      /* the disc faced to each shaded point (implies circular) */
    int illumination;                /* area_illumination: diffuse and highlights per sample */
} rt_area_light;

typedef struct rt_light {
    rt_vec3 position;
    rt_color color;
    float fade_distance, fade_power; /* both > 0: colour * 2 / (1 + (dist/fd)^fp) */
    int shadowless;                  /* no shadow rays, no highlights */
    rt_light_type type;              /* zero: a point light */
    int parallel;                    /* rays parallel to point_at - position (cylinder: always) */
    rt_vec3 point_at;                /* spot, cylinder, parallel: the point aimed at */
    /* spot: the cone's radius and falloff in degrees; cylinder: in world units */
    float radius, falloff, tightness;
    rt_area_light area;
    int media_attenuation;           /* point lights: the fogs dim the light on its way (POV-Ray's
                                        media_attenuation on), past the last transparent occluder */
    /* POV-Ray's projected_through: non-NULL, the light reaches a point (each area sample on
       its own, shadowless lights too) only along rays that meet an object of this committed
       scene on their way to it, and only what lies before the first such meeting shades it
       (a copy of the projector in the scene casts no shadow from this light); the caller
       keeps the scene alive as long as this one */
    const struct rt_scene *projected_through;
    unsigned group;                  /* 0: lights the objects of no light group (and those with
                                        RT_OBJECT_GLOBAL_LIGHTS); k: only those of RT_OBJECT_LIGHT_GROUP(k) */
} rt_light;

/* POV-Ray's fog (type 1 constant, type 2 ground fog). */
typedef struct rt_fog {
    int type;                      /* 1 or 2 */
    float distance;                /* > 0 */
    rt_rgbft color;                /* filter and transmit: what the fog lets through */
    rt_vec3 up;                    /* type 2: the height axis (normalised by rt) */
    float offset, alt;             /* type 2: full density below offset, 1/(1+h^2) above, h = (y-offset)/alt */
    /* POV-Ray's fog turbulence (NULL: none): its value at the middle of a segment of length
       w (turbulence times turb_depth) thins the fog there, w -> w (1 - exp(-w/distance)
       min(1, value)), so near segments vary and far ones keep their full depth. */
    double (*turbulence)(rt_vec3 middle, void *user);
    void *turbulence_user;
} rt_fog;

/* POV-Ray's rainbow (see rt_scene_add_rainbow); angles in degrees. */
typedef struct rt_rainbow {
    rt_vec3 direction;             /* towards the rainbow's centre (normalised by rt) */
    rt_vec3 up;                    /* where the arc is centred (made perpendicular to direction) */
    float angle, width;            /* the band: its middle's angle from direction, its width > 0 */
    float distance;                /* > 0: a segment of length w gets (1 - exp(-w / distance)) of it */
    float jitter;                  /* >= 0: noise on the colour map's index */
    float arc_angle, falloff_angle;   /* 0 <= falloff_angle <= arc_angle (360: all round) */
    rt_pigment_program color;      /* the colour map, at (index, 0, 0) */
    void *color_user;
} rt_rainbow;

typedef struct rt_settings {
    rt_color background;
    rt_color ambient_light;
    int max_trace_level;           /* 1..256 */
    float adc_bailout;
    int legacy_opacity;            /* POV-Ray 3.6 scenes (no #version): a = 1 - (f*max(rgb) + t) */
    /* a ray whose squared half chord through a sphere (in units of its direction's length) is
       at most this misses the sphere. 0, the default: only rays that miss it do. POV-Ray
       uses 1e-10, so that a ray that just touches a sphere misses it (pixel centres tangent
       to spheres in symmetric scenes); its scene reader sets that. */
    double sphere_tangent_tolerance;
    /* a hit nearer than this along a camera, reflected or transmitted ray (in units of its
       direction's length; rt's directions are unit) is none. 0, the default: rt's offset
       origins alone keep a ray off the surface it leaves. POV-Ray uses 1e-4 for every such
       ray (MIN_ISECT_DEPTH), so that what lies within 1e-4 past a surface (a cone's tip
       inside a glass torus scaled that small) is not seen; its scene reader sets that. */
    double min_depth;
    /* a shadow ray's occluder counts only farther than this from where the ray (or its part
       past a transparent occluder) starts and nearer than this to the light; but the bounded
       primitive that last stopped a shadow ray to that light (the context's shadow cache,
       tried first in a scene without transmission) counts from min_depth on up to the light
       itself. 0, the default: rt's offset origins and a gap before the light of 1e-4 of its
       distance (at most 1e-3). POV-Ray 3.7 uses 1e-3 and keeps such a cache, so that a leaf
       3.5e-5 thick casts no shadow on itself, a sphere touching the floor filters none of the
       light the floor gets within 1e-3 of it, and an opaque occluder 5e-4 above a surface
       shadows it where that occluder shadowed the point before; its scene reader sets this. */
    double shadow_tolerance;
    /* nonzero: a plane's hit point is o + t d as the ray gives it, off the plane by its
       rounding, instead of being put back onto it. 0, the default: on the plane. POV-Ray
       keeps o + t d, and patterns that jump where the plane lies (quilted's cells on y = 0)
       take the side that rounding gives; its scene reader sets this. */
    int plane_points_on_ray;
    /* The sky (POV-Ray's sky_sphere): non-NULL, what the default miss program returns, called
       with the ray's unit direction as the point, hit NULL and sky_user; its rgb is used,
       filter and transmit are not (it composes the background itself). NULL: background. */
    rt_pigment_program sky;
    void *sky_user;
} rt_settings;

/* what a scene uses, derived by rt_scene_commit() */
#define RT_FEATURE_SPHERES     0x01u
#define RT_FEATURE_TRIANGLES   0x02u
#define RT_FEATURE_PLANES      0x04u
#define RT_FEATURE_LIGHTS      0x08u
#define RT_FEATURE_SHADOWS     0x10u  /* a light that casts shadows */
#define RT_FEATURE_REFLECTION  0x20u
#define RT_FEATURE_TRANSMISSION 0x40u /* filter or transmit somewhere */
#define RT_FEATURE_REFRACTION  0x80u  /* an ior other than 1 */
#define RT_FEATURE_BVH         0x100u
#define RT_FEATURE_USER        0x200u /* user geometry (rt_scene_add_user) */

typedef struct rt_scene_info {
    size_t spheres, triangles, planes, objects, lights, materials;
    size_t rejected;               /* invalid primitives dropped */
    size_t bvh_nodes;              /* nodes of up to 8 children */
    int bvh_depth;
    unsigned features;
} rt_scene_info;

/* ---- camera ---- */
typedef enum rt_camera_type {
    RT_CAMERA_PERSPECTIVE = 0,
    RT_CAMERA_ORTHOGRAPHIC,
    RT_CAMERA_FISHEYE,
    RT_CAMERA_ULTRA_WIDE_ANGLE,
    RT_CAMERA_OMNIMAX,
    RT_CAMERA_PANORAMIC,
    RT_CAMERA_SPHERICAL,
    RT_CAMERA_CYLINDER_1,
    RT_CAMERA_CYLINDER_2,
    RT_CAMERA_CYLINDER_3,
    RT_CAMERA_CYLINDER_4
} rt_camera_type;

/* POV-Ray's camera block. Zero vectors mean "not written", i.e. POV-Ray's defaults:
   direction <0,0,1>, up <0,1,0>, right <1.33,0,0>, sky <0,1,0>. */
typedef struct rt_camera_desc {
    rt_vec3 location, direction, up, right, sky;
    rt_vec3 look_at;
    int has_look_at;
    double angle;                  /* horizontal full angle in degrees; 0: not given */
    double angle_v;                /* spherical only: vertical angle; 0: angle / 2 */
    rt_camera_type type;           /* last, so that a leading 0 initialises a vector */
} rt_camera_desc;

/* A resolved camera. Transforms may be applied to its vectors before rendering. */
typedef struct rt_camera {
    rt_camera_type type;
    rt_vec3 location, direction, up, right;
    double angle, angle_v;         /* degrees */
    /* POV-Ray's camera normal: perturbs each ray's unit direction (as n, with hit NULL) at
       a point (p, q, 0) of the image, not of the scene, and the result is normalised. p, q:
       the screen coordinates u, v from -0.5 to 0.5 (v up) for perspective and orthographic;
       the angles phi, theta of fisheye and omnimax; u and v times the angle for
       ultra_wide_angle (v also times |up|/|right|), spherical (its two angles), panoramic
       (alpha, beta) and along the cylinders' curved axis, u |right| or v |up| along the
       straight one. NULL program (rt_camera_init's): the directions as they are. */
    rt_normal normal;
} rt_camera;

/* ---- rays, hits, programs ---- */
typedef struct rt_ray {
    rt_vec3 org, dir;              /* dir is unit length for the default programs */
    rt_real tmin, tmax;
} rt_ray;

typedef struct rt_hit {
    rt_real t;
    rt_vec3 p;                     /* the hit point, computed from the primitive */
    rt_vec3 ng;                    /* unit geometric normal (the primitive's own side) */
    rt_vec3 n;                     /* unit shading normal (interpolated for smooth triangles) */
    rt_real perr;                  /* bound on the rounding error of p, per axis */
    int object;                    /* object id, in the order objects were added */
    int material;
    uint32_t prim;                 /* triangle index within a mesh */
    rt_real u, v;                  /* barycentrics of vertices 1 and 2 (triangles) */
} rt_hit;

/* User geometry (the seam for new kinds of surface, as OptiX's intersection programs and
   Embree's user geometry): a primitive given by its bounds and an intersection program.
   A hit of the program: */
typedef struct rt_user_hit {
    rt_real t;                     /* distance along the ray, in (ray->tmin, ray->tmax] */
    rt_vec3 p;                     /* the hit point, best computed on the surface itself */
    rt_vec3 n;                     /* outward normal, any nonzero finite length */
    rt_real perr;                  /* bound on the rounding error of p, per axis; 0: the
                                      default relative bound (see rt_scene_add_user) */
    int entering;                  /* 1: the ray enters the solid here, 0: it leaves it */
    uint32_t prim;                 /* reported as rt_hit.prim (a part of the shape) */
} rt_user_hit;

/* The intersection program: writes the hits of ray in (ray->tmin, ray->tmax], nearest
   first, at most max_hits of them (max_hits >= 1), and returns how many it wrote. The
   tracer asks for one; a caller that wants every hit (CSG) asks for more, and where the
   array fills, asks again from the last t. It must be safe to call from several threads at
   once (user is shared and must not be written). ray->dir need not be of unit length. */
typedef int (*rt_user_intersect_fn)(const void *user, const rt_ray *ray, rt_user_hit *hits,
                                    int max_hits);
/* The optional inside test: 1 if the point lies inside the solid. */
typedef int (*rt_user_inside_fn)(const void *user, rt_vec3 p);
/* The optional parts: a primitive made of parts with their own material and flags (a CSG's
   children keep theirs) says which a hit's prim is. *material and *flags come in as the
   primitive's (desc's) and are changed for parts that differ; a material that is no valid
   id is ignored. A shadow ray passes through a part flagged RT_OBJECT_NO_SHADOW (the
   program is asked again from that hit on). */
typedef void (*rt_user_part_fn)(const void *user, uint32_t prim, int *material, unsigned *flags);

typedef struct rt_user_desc {
    rt_vec3 lo, hi;                /* the bounds: every hit lies in the box [lo, hi] */
    int unbounded;                 /* 1: no bounds (lo, hi unused), tested by every ray */
    rt_user_intersect_fn intersect;
    rt_user_inside_fn inside;      /* optional (NULL: never inside) */
    const void *user;              /* passed to all three; must outlive the scene */
    int material;
    unsigned flags;
    rt_user_part_fn part;          /* optional (NULL: one part, desc's material and flags) */
} rt_user_desc;

typedef enum rt_ray_type {
    RT_RAY_PRIMARY = 0, RT_RAY_REFLECTED, RT_RAY_TRANSMITTED, RT_RAY_SHADOW, RT_RAY_TYPES
} rt_ray_type;

/* The state a ray carries down the ray tree. */
typedef struct rt_path {
    int level;                     /* surfaces shaded so far along this path */
    float weight;                  /* POV-Ray's ray weight, compared with adc_bailout */
    rt_ray_type type;
    int continued;                 /* a see-through ray (ior 1): does not count a level */
    int interior_count;            /* the objects (with their interiors) the ray is inside */
    int interiors[RT_MAX_INTERIORS];
    int interior_materials[RT_MAX_INTERIORS]; /* the material whose interior each one is: the
                                      object's, or a part's where a user primitive has parts
                                      (a CSG's children keep their own interiors) */
    int reflected;                 /* a reflection lies on this path: rt_trace's rays skip
                                      objects flagged RT_OBJECT_NO_REFLECTION; 0: they skip
                                      RT_OBJECT_NO_IMAGE */
} rt_path;

typedef struct rt_stats {
    uint64_t rays[RT_RAY_TYPES];
    uint64_t nodes_visited, prims_tested; /* BVH nodes (of up to 8 children) whose children's
                                      boxes were tested; primitive tests */
    double build_seconds, render_seconds;
    uint64_t samples;              /* image points sampled (rt_sample, rt_sample_ex) */
} rt_stats;

#define RT_CONTINUE 0
#define RT_STOP 1

/* One traced ray, as the record program sees it once the ray has its colour. A ray's
   children (the reflected, transmitted and shadow rays of the surface it hit) are recorded
   before it, with depth + 1; a see-through continuation (path->continued) has the depth of
   the ray it continues. */
typedef struct rt_ray_record {
    rt_ray_type type;
    int depth;                     /* 1 for a primary ray */
    const rt_ray *ray;
    const rt_hit *hit;             /* NULL: nothing hit (a shadow ray: reached the light) */
    const rt_path *path;           /* the ray's path (a shadow ray: its surface's) */
    rt_color color;                /* what it returned, before its parent's weighting; a
                                      shadow ray: the light left past this segment */
} rt_ray_record;

typedef struct rt_context rt_context;
typedef struct rt_programs {
    rt_color (*raygen)(rt_context *ctx, double x, double y, void *user);
    rt_color (*closest_hit)(rt_context *ctx, const rt_ray *ray, const rt_hit *hit,
                            const rt_path *path, void *user);
    int (*any_hit)(rt_context *ctx, const rt_ray *ray, const rt_hit *hit, rt_color *att,
                   void *user);
    rt_color (*miss)(rt_context *ctx, const rt_ray *ray, const rt_path *path, void *user);
    void (*record)(rt_context *ctx, const rt_ray_record *rec, void *user); /* optional */
    void *user;
} rt_programs;

typedef struct rt_scene rt_scene;

/* POV-Ray 3.7's antialiasing (+A +AM +R +J +AG +BS). Zero: off. The difference of two
   samples is sum over r, g, b of |E(c1) - E(c2)|, plus |t1 - t2| of their transmits, with
   E(v) = max(linear(v), 0)^(1/gamma); a pixel (method 1) or a square (method 2) is refined
   where it is >= threshold.
   Method 1 traces each pixel's centre and, where it differs from its left or upper neighbour,
   replaces both pixels by depth x depth samples averaged with the centre. The image is
   tiled in blocks of block_size x block_size from (0, rect_begin), as POV-Ray's render
   blocks are: a block compares its first row and column with the centres of the row above
   and the column left of it, which it never refines.
   Method 2 traces every pixel corner and subdivides a pixel's square while any two of its
   corners differ, down to depth - 1 levels; an unrefined square is the mean of its corners.
   Jitter moves method 1's sub-samples and method 2's square centres by a deterministic
   sequence of rt's own (POV-Ray's tables are its own too), a function of the pixel alone. */
typedef struct rt_antialias {
    int method;                    /* 0: off; 1: +AM1 (non-adaptive); 2: +AM2 (adaptive) */
    double threshold;              /* +A<t>; 0 refines everywhere. POV-Ray's +A means 0.3 */
    int depth;                     /* +R: 1..9; 0: 3 */
    int jitter;                    /* +J: nonzero moves the sub-samples; -J: 0 */
    double jitter_amount;          /* +J<a>: 0..1; 0: 1 */
    double gamma;                  /* +AG; 0: 2.5 */
    /* the framebuffer's values as linear light, for the difference; NULL: they are linear */
    double (*to_linear)(double v, void *user);
    void *to_linear_user;
    int block_size;                /* +BS; 0: 32 */
    int rect_begin, rect_end;      /* the rows the blocks tile (+SR/+ER); 0, 0: every row */
} rt_antialias;

typedef struct rt_render_desc {
    int width, height;
    int row_begin, row_end;        /* 0, 0: every row */
    int samples;                   /* 0 or 1: pixel centres; n: n x n stratified */
    const rt_camera *camera;       /* NULL: POV-Ray's default camera */
    float *framebuffer;
    rt_programs programs;
    rt_stats *stats;               /* optional, added to */
    int col_begin, col_end;        /* 0, 0: every column */
    rt_antialias antialias;        /* zero: off; replaces samples when on */
    /* optional: the shadow cache (rt_settings.shadow_tolerance) kept from one call to the
       next, 8 entries, zero at first: a thread that renders block after block keeps it, as
       POV-Ray's render threads do. NULL: each call starts with an empty one. */
    uint32_t *shadow_cache;
} rt_render_desc;

/* One image sample, as antialiasing compares it. */
typedef struct rt_sample_result {
    rt_color color;
    float transmit;                /* 1 where the camera has no ray (POV-Ray's transparent
                                      black), else 0 */
    int has_ray;                   /* 0 where the camera has no ray for the point */
} rt_sample_result;

struct rt_context {                /* one per thread; fields are read-only for programs */
    const rt_scene *scene;
    const rt_camera *camera;
    rt_camera default_camera;
    rt_programs programs;
    int width, height;
    rt_stats stats;
    int fixed_origin;              /* every primary ray starts at the camera location */
    rt_path primary;               /* the primary path, with the objects around the camera */
    /* private: POV-Ray's shadow cache, the bounded primitive (+1) that last stopped a
       shadow ray of a light (slot: its index), tried first: the next point's ray to that
       light most often meets it again */
    uint32_t rt__occluder[8];
    unsigned rt__light;
    int rt__no_ray;                /* rt_no_ray() was called for the sample being taken */
};

/* ========================================================================================
   RESULTS
   ======================================================================================== */
/* A constant English name of r. */
RTDEF const char *rt_result_string(rt_result r);

/* ========================================================================================
   SCENE: create, configure, commit (after the last add), inspect, destroy
   ======================================================================================== */
/* A new empty scene with POV-Ray's global defaults; desc may be NULL. */
RTDEF rt_result rt_scene_create(rt_scene **out, const rt_scene_desc *desc);
/* Frees everything the scene owns; NULL is allowed. */
RTDEF void rt_scene_destroy(rt_scene *s);
/* POV-Ray 3.7's global settings. */
RTDEF rt_settings rt_settings_default(void);
/* Background, ambient light, max_trace_level (1..256), adc_bailout (0..1). */
RTDEF rt_result rt_scene_set_settings(rt_scene *s, const rt_settings *g);
/* Checks material references, derives the features used, builds the BVH. */
RTDEF rt_result rt_scene_commit(rt_scene *s);
/* Counts of objects and rejected primitives, BVH size and depth, features used. */
RTDEF rt_result rt_scene_get_info(const rt_scene *s, rt_scene_info *info);

/* ========================================================================================
   OBJECTS: each stores its object id (0, 1, ... in the order added; -1 on failure) in *id
   unless id is NULL; flags: RT_OBJECT_* (see OBJECT IDS)
   ======================================================================================== */
/* A sphere; radius > 0. */
RTDEF rt_result rt_scene_add_sphere(rt_scene *s, rt_vec3 centre, rt_real radius, int material,
                                    unsigned flags, int *id);
/* POV-Ray's plane { normal, d }: normalize(normal).p = d; inside behind it. */
RTDEF rt_result rt_scene_add_plane(rt_scene *s, rt_vec3 normal, rt_real d, int material,
                                   unsigned flags, int *id);
/* A flat triangle; a zero-area one is rejected. */
RTDEF rt_result rt_scene_add_triangle(rt_scene *s, rt_vec3 a, rt_vec3 b, rt_vec3 c,
                                      int material, unsigned flags, int *id);
/* A triangle with vertex normals, all on one side of its plane. */
RTDEF rt_result rt_scene_add_smooth_triangle(rt_scene *s, const rt_vec3 p[3], const rt_vec3 n[3],
                                             int material, unsigned flags, int *id);
/* An indexed mesh, copied: one object; invalid triangles are skipped and counted. */
RTDEF rt_result rt_scene_add_mesh(rt_scene *s, const rt_mesh_desc *mesh, int *id);
/* A user primitive (see rt_user_desc): copies desc (not desc->user) and returns its object id
   in *id (may be NULL; -1 on failure). RT_ERROR_INVALID_ARGUMENT without an intersect
   program; bounds that are not finite or have lo > hi are rejected (RT_ERROR_DEGENERATE,
   counted). Bounded primitives go into the BVH with the spheres, unbounded ones are tested
   by every ray, as planes are. The closest hit the program reports becomes the rt_hit: the
   normal is normalised and taken for both ng and n (so the shading normal is the program's,
   and secondary rays leave on the side of it that they head to, rt_offset_origin), p and
   perr are the program's. A hit whose t, p or n is not finite, or whose n is zero, is none.
   Where the program leaves perr at 0, rt_user_default_perr() bounds it. The inside test
   decides whether the camera starts inside the object (its interior, for refraction).
   RT_ERROR_UNSUPPORTED where RT_NO_USER_GEOMETRY compiles user geometry out. */
RTDEF rt_result rt_scene_add_user(rt_scene *s, const rt_user_desc *desc, int *id);
/* The default error bound of a user hit's point: that of p = org + t dir with t accurate to
   a few ulps, 64 eps (max|org| + |t| max|dir|) (eps = RT_FLOAT ? FLT_EPSILON : DBL_EPSILON).
   A program whose t is less accurate (an iterative root) or whose p is projected onto its
   surface reports its own. */
RTDEF rt_real rt_user_default_perr(const rt_ray *ray, const rt_user_hit *hit);

/* ========================================================================================
   MATERIALS
   ======================================================================================== */
/* POV-Ray 3.7's default pigment, finish and interior. */
RTDEF rt_material rt_material_default(void);
/* Copies m; its material id (0, 1, ...) goes in *id (id may be NULL). A layer_below or
   inside that names no material added before is RT_ERROR_INVALID_ARGUMENT. */
RTDEF rt_result rt_scene_add_material(rt_scene *s, const rt_material *m, int *id);
/* The pigment's colour at a point. */
RTDEF rt_rgbft rt_pigment_eval(const rt_pigment *p, rt_vec3 point);

/* ========================================================================================
   LIGHTS
   ======================================================================================== */
/* A white point light at the origin, casting shadows, without fade. */
RTDEF rt_light rt_light_default(void);
/* Copies a point light; its light id (0, 1, ...) goes in *id (id may be NULL). */
RTDEF rt_result rt_scene_add_light(rt_scene *s, const rt_light *light, int *id);
/* Adds a fog; its id (0, 1, ...) goes in *id (id may be NULL). */
RTDEF rt_result rt_scene_add_fog(rt_scene *s, const rt_fog *fog, int *id);
/* Adds a rainbow; its id (0, 1, ...) goes in *id (id may be NULL). */
RTDEF rt_result rt_scene_add_rainbow(rt_scene *s, const rt_rainbow *rainbow, int *id);

/* ========================================================================================
   CAMERA
   ======================================================================================== */
/* Resolves a camera description as POV-Ray's parser does. */
RTDEF rt_result rt_camera_init(rt_camera *cam, const rt_camera_desc *desc);
/* The ray through image point (x, y) in pixels from the top left; 0: no ray there. */
RTDEF int rt_camera_ray(const rt_camera *cam, double x, double y, int width, int height,
                        rt_ray *ray);

/* ========================================================================================
   RENDER
   ======================================================================================== */
/* Renders a rectangle of the image into desc->framebuffer (RGB floats, row 0 at the top),
   with POV-Ray's antialiasing when desc->antialias.method is 1 or 2. */
RTDEF rt_result rt_render(const rt_scene *s, const rt_render_desc *desc);
/* A context for one thread that drives its own sampling. */
RTDEF void rt_context_init(rt_context *ctx, const rt_scene *s, const rt_render_desc *desc);
/* The colour of image point (x, y) through the raygen program. */
RTDEF rt_color rt_sample(rt_context *ctx, double x, double y);
/* The same sample with transmit and whether the camera had a ray there (antialiasing). */
RTDEF rt_sample_result rt_sample_ex(rt_context *ctx, double x, double y);

/* ========================================================================================
   PROGRAMS: what raygen, closest_hit, any_hit and miss programs may call
   ======================================================================================== */
/* A raygen's own camera ray, traced from inside the objects that hold its origin. */
RTDEF rt_color rt_trace_camera(rt_context *ctx, const rt_ray *ray);
/* The sample being taken has no ray (transparent black). */
RTDEF void rt_no_ray(rt_context *ctx);
/* The colour along one ray, as POV-Ray traces it (levels, bailout, miss, closest hit). */
RTDEF rt_color rt_trace(rt_context *ctx, const rt_ray *ray, const rt_path *path);
/* The closest hit in (tmin, tmax): 1 and *hit filled, else 0. */
RTDEF int rt_intersect(rt_context *ctx, const rt_ray *ray, rt_hit *hit);
/* 1 if an object that casts shadows lies in (tmin, tmax). */
RTDEF int rt_occluded(rt_context *ctx, const rt_ray *ray);
/* rt_intersect() / rt_occluded() of n <= RT_PACKET_MAX rays at once: bit i is ray i's answer. */
#define RT_PACKET_MAX 64
RTDEF uint64_t rt_intersect_packet(rt_context *ctx, const rt_ray *rays, int n, rt_hit *hits);
RTDEF uint64_t rt_occluded_packet(rt_context *ctx, const rt_ray *rays, int n);
/* What reaches hit->p of a point light's colour at distance dist in unit direction l. */
RTDEF rt_color rt_shadow(rt_context *ctx, const rt_hit *hit, const rt_path *path, rt_vec3 l,
                         rt_real dist, rt_color light);
/* A ray origin next to hit->p on dir's side that cannot hit the same surface again. */
RTDEF rt_vec3 rt_offset_origin(const rt_hit *hit, rt_vec3 dir);
/* The default closest-hit program: POV-Ray 3.7's finish model. */
RTDEF rt_color rt_shade_povray(rt_context *ctx, const rt_ray *ray, const rt_hit *hit,
                               const rt_path *path);

/* ========================================================================================
   IMAGE OUTPUT: written to path.tmp, then renamed, so a file is whole or absent
   ======================================================================================== */
/* Binary PPM, 8-bit sRGB-encoded, rounded to nearest. */
RTDEF rt_result rt_write_ppm(const char *path, const float *rgb, int width, int height);
/* PFM, linear float. */
RTDEF rt_result rt_write_pfm(const char *path, const float *rgb, int width, int height);

/* ========================================================================================
   VECTOR HELPERS: constructors, static inline
   ======================================================================================== */
static inline rt_vec3 rt_vec(rt_real x, rt_real y, rt_real z) { rt_vec3 v; v.x = x; v.y = y; v.z = z; return v; }
static inline rt_color rt_rgb(float r, float g, float b) { rt_color c; c.r = r; c.g = g; c.b = b; return c; }
/* filter and transmit 0: opaque */
static inline rt_rgbft rt_rgbft_rgb(float r, float g, float b) { rt_rgbft c; c.r = r; c.g = g; c.b = b; c.f = 0; c.t = 0; return c; }

#ifdef __cplusplus
}
#endif
#endif /* RT_INCLUDE_RT_H */

/* ======================================================================================== */
#ifdef RT_IMPLEMENTATION
#ifndef RT_IMPLEMENTATION_DONE
#define RT_IMPLEMENTATION_DONE

#include <float.h>
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <time.h>

/* SIMD where the compiler targets it: the box test 8 floats at a time with AVX, else 4 at a
   time with SSE2 (every x86-64), and the build's binning with SSE2. RT_NO_SIMD keeps the
   portable C, which computes the same bits. */
#if defined(__AVX__) && !defined(RT_NO_SIMD) && !defined(RT_NO_BVH)
#include <immintrin.h>
#define RT__AVX 1
#endif
#if (defined(__SSE2__) || defined(_M_X64)) && !defined(RT_NO_SIMD) && !defined(RT_NO_BVH)
#include <emmintrin.h>
#define RT__SSE 1
#endif

#ifndef RT_MALLOC
#define RT_MALLOC(sz, u) ((void)(u), malloc(sz))
#define RT_FREE(p, u) ((void)(u), free(p))
#endif
#ifndef RT_ASSERT
#include <assert.h>
#define RT_ASSERT(x) assert(x)
#endif

#ifndef RT_SECONDS
#if defined(CLOCK_MONOTONIC)
static double rt__seconds(void)
{
    struct timespec ts;
    clock_gettime(CLOCK_MONOTONIC, &ts);
    return (double)ts.tv_sec + 1e-9 * (double)ts.tv_nsec;
}
#define RT_SECONDS() rt__seconds()
#else
#define RT_SECONDS() ((double)clock() / CLOCKS_PER_SEC)
#endif
#endif

#ifdef RT_FLOAT
#define RT__EPS FLT_EPSILON
#define RT__HUGE FLT_MAX
#define RT__MIN FLT_MIN
#define rt__sqrt sqrtf
#define rt__fabs fabsf
#else
#define RT__EPS DBL_EPSILON
#define RT__HUGE DBL_MAX
#define RT__MIN DBL_MIN
#define rt__sqrt sqrt
#define rt__fabs fabs
#endif

/* POV-Ray's EPSILON: the cut-offs of its shading model (back-facing lights, black lights). */
#define RT__POV_EPSILON 1e-10
/* Deepest BVH the builder makes; the traversal stack is sized for it. */
#define RT__MAX_DEPTH 64
/* Up to this many bounded primitives are tested one by one, without a BVH. */
#define RT__BVH_MIN_PRIMS 8
/* The BVH: nodes of RT__WIDTH children; leaves of up to RT__LEAF_MAX primitives (always
   split above it, never below RT__LEAF_MIN), chosen by the surface area heuristic with these
   costs of a node visit and a primitive test, RT__BINS bins per axis. In the collapse a wide
   node's visit costs RT__SAH_WIDE primitive tests, and a small subtree cheaper as one leaf
   becomes one.
   (Measured on the bunny and the torus of make bench, node costs from 0.5 to 2 and leaves of
   4 to 8 trace alike; these values keep the float build within 64 bytes per triangle.) */
#define RT__WIDTH 8
#define RT__LEAF_MAX 8
#define RT__LEAF_MIN 2
#define RT__SAH_NODE 1.0
#define RT__SAH_PRIM 1.0
#define RT__SAH_WIDE 4.0
#define RT__BINS 16
/* A shadow ray crosses at most this many transparent surfaces; past it, it is black. */
#define RT__MAX_SHADOW_STEPS 1024

/* gamma(n) of Higham / pbrt: a bound on the relative error of n rounded operations. */
static rt_real rt__gamma(int n) { rt_real u = (rt_real)(RT__EPS * 0.5); return (n * u) / (1 - n * u); }

/* ---- vectors ---- */
static rt_vec3 rt__add(rt_vec3 a, rt_vec3 b) { return rt_vec(a.x + b.x, a.y + b.y, a.z + b.z); }
static rt_vec3 rt__sub(rt_vec3 a, rt_vec3 b) { return rt_vec(a.x - b.x, a.y - b.y, a.z - b.z); }
static rt_vec3 rt__mul(rt_vec3 a, rt_real s) { return rt_vec(a.x * s, a.y * s, a.z * s); }
static rt_real rt__dot(rt_vec3 a, rt_vec3 b) { return a.x * b.x + a.y * b.y + a.z * b.z; }
static rt_vec3 rt__cross(rt_vec3 a, rt_vec3 b)
{
    return rt_vec(a.y * b.z - a.z * b.y, a.z * b.x - a.x * b.z, a.x * b.y - a.y * b.x);
}
static rt_real rt__len(rt_vec3 a) { return rt__sqrt(rt__dot(a, a)); }
static rt_vec3 rt__norm(rt_vec3 a)
{
    rt_real l = rt__len(a);
    return l > 0 ? rt__mul(a, 1 / l) : a;
}
static rt_real rt__comp(rt_vec3 a, int i) { return i == 0 ? a.x : i == 1 ? a.y : a.z; }
static rt_real rt__maxabs(rt_vec3 a)
{
    rt_real x = rt__fabs(a.x), y = rt__fabs(a.y), z = rt__fabs(a.z);
    return x > y ? (x > z ? x : z) : (y > z ? y : z);
}
static int rt__finite(rt_real x) { return x - x == 0; } /* false for NaN and +-Inf */
static int rt__finite3(rt_vec3 a) { return rt__finite(a.x) && rt__finite(a.y) && rt__finite(a.z); }

/* ---- colours ---- */
static rt_color rt__cadd(rt_color a, rt_color b) { return rt_rgb(a.r + b.r, a.g + b.g, a.b + b.b); }
static rt_color rt__cmul(rt_color a, rt_color b) { return rt_rgb(a.r * b.r, a.g * b.g, a.b * b.b); }
static rt_color rt__cscale(rt_color a, float s) { return rt_rgb(a.r * s, a.g * s, a.b * s); }
static float rt__cmax(rt_color a) { return a.r > a.g ? (a.r > a.b ? a.r : a.b) : (a.g > a.b ? a.g : a.b); }
#ifndef RT_NO_REFRACTION
static float rt__grey(rt_color a) { return 0.297f * a.r + 0.589f * a.g + 0.114f * a.b; }
#endif
static int rt__cnonzero(rt_color a) { return a.r != 0 || a.g != 0 || a.b != 0; }
/* near black: by magnitude, as a light of negative colour (one that takes light away) is
   no light only where it is near zero */
static int rt__cdark(rt_color a, float e) { return fabsf(a.r) <= e && fabsf(a.g) <= e && fabsf(a.b) <= e; }

/* ---- the scene ---- */
enum { RT__OBJ_SPHERE, RT__OBJ_PLANE, RT__OBJ_MESH, RT__OBJ_USER, RT__OBJ_USER_UNBOUNDED };

typedef struct rt__object {
    int kind, material;
    unsigned flags;
    uint32_t first, count;         /* sphere/plane index, or the mesh's triangles */
    rt_vec3 *normals;              /* smooth meshes: per vertex (owned) */
    uint32_t *indices;             /* smooth meshes: 3 per triangle (owned) */
} rt__object;

typedef struct rt__sphere { rt_vec3 c; rt_real r; int object; } rt__sphere;
typedef struct rt__plane { rt_vec3 n; rt_real d; int object; } rt__plane;
typedef struct rt__tri { rt_real v[3][3]; int object; uint32_t prim; } rt__tri;
typedef struct rt__fbox { float lo[3], hi[3]; } rt__fbox;
#ifndef RT_NO_USER_GEOMETRY
/* fb: the bounds rounded outward to float once, for the box test of a scene without a BVH */
typedef struct rt__user { rt_user_desc d; int object; rt__fbox fb; } rt__user;
#define RT__NUSERS(s) ((s)->nusers)
#define RT__NUINF(s) ((s)->nuinf)
#else
#define RT__NUSERS(s) ((size_t)0)
#define RT__NUINF(s) ((size_t)0)
#endif

/* A BVH node: the boxes of its children (rounded outward from the exact bounds) in SoA
   rows lo x, hi x, lo y, hi y, lo z, hi z, so that one node's children are tested at once;
   256 bytes, four cache lines. An empty slot has an empty box (lo > hi). */
typedef struct rt__node {
    float box[6][RT__WIDTH];
    uint32_t child[RT__WIDTH];     /* inner: node index; leaf: first triangle (or sphere ref) */
    uint32_t count[RT__WIDTH];     /* 0: inner; else the leaf's primitives | RT__LEAF_SPHERES */
} rt__node;
#define RT__LEAF_SPHERES 0x80000000u
#define RT__LEAF_USERS 0x40000000u /* a sphere leaf that holds user primitives too */
/* a rainbow with its frame: up made perpendicular to direction, and right */
typedef struct rt__rainbow { rt_rainbow r; rt_vec3 right; } rt__rainbow;

struct rt_scene {
    rt_allocator al;
    rt_settings settings;
    rt_material *materials; size_t nmaterials, cmaterials;
    rt__object *objects; size_t nobjects, cobjects;
    rt__sphere *spheres; size_t nspheres, cspheres;
    rt__plane *planes; size_t nplanes, cplanes;
    rt__tri *tris; size_t ntris, ctris;
#ifndef RT_NO_USER_GEOMETRY
    rt__user *users; size_t nusers, cusers; /* bounded: in the BVH, after the spheres */
    rt__user *uinf; size_t nuinf, cuinf;    /* unbounded: tested by every ray */
#endif
    rt_light *lights; size_t nlights, clights;
    rt_fog *fogs; size_t nfogs, cfogs;
    rt__rainbow *rainbows; size_t nrainbows, crainbows;
    rt__node *nodes; size_t nnodes;
    void *nodes_raw;               /* the allocation that holds nodes (aligned within it) */
    uint32_t *srefs;               /* the spheres in BVH leaf order (triangles are moved) */
    int tris_permuted;             /* tris are in leaf order, not in the order added */
    void (*parallel_for)(int n, void (*task)(int i, void *data), void *data, void *user);
    void *parallel_user;
    int depth;
    size_t rejected;
    unsigned features;
    unsigned view_flags;           /* RT_OBJECT_NO_IMAGE and _NO_REFLECTION where some object or
                                      part may have them: else rt_trace's rays test no flags */
    int interiors;                 /* some ior != 1 or an interior fade: rays track interiors */
    int insides;                   /* some material has an inside material */
    int committed;
    double build_seconds;
};

static void *rt__alloc(const rt_allocator *al, size_t size)
{
    if (size == 0) size = 1;
    return al->alloc ? al->alloc(size, al->user) : RT_MALLOC(size, al->user);
}
static void rt__free(const rt_allocator *al, void *p)
{
    if (!p) return;
    if (al->free) al->free(p, al->user); else RT_FREE(p, al->user);
}
/* Makes room for one more element of an array; the allocator has no realloc on purpose. */
static int rt__grow(const rt_allocator *al, void **arr, size_t *cap, size_t n, size_t elem)
{
    size_t ncap;
    void *p;
    if (n < *cap) return 1;
    ncap = *cap ? *cap * 2 : 16;
    if (ncap < n + 1) ncap = n + 1;
    if (ncap > (size_t)-1 / elem) return 0;
    p = rt__alloc(al, ncap * elem);
    if (!p) return 0;
    if (*arr) memcpy(p, *arr, n * elem);
    rt__free(al, *arr);
    *arr = p;
    *cap = ncap;
    return 1;
}
#define RT__GROW(s, arr, n, cap) rt__grow(&(s)->al, (void **)&(s)->arr, &(s)->cap, (s)->n, sizeof(*(s)->arr))

RTDEF const char *rt_result_string(rt_result r)
{
    switch (r) {
    case RT_OK: return "ok";
    case RT_ERROR_INVALID_ARGUMENT: return "invalid argument";
    case RT_ERROR_OUT_OF_MEMORY: return "out of memory";
    case RT_ERROR_DEGENERATE: return "degenerate primitive rejected";
    case RT_ERROR_UNSUPPORTED: return "not supported by this build";
    case RT_ERROR_NOT_COMMITTED: return "scene not committed";
    case RT_ERROR_IO: return "file could not be written";
    }
    return "unknown result";
}

RTDEF rt_material rt_material_default(void)
{
    rt_material m;
    memset(&m, 0, sizeof m);
    m.pigment.type = RT_PIGMENT_SOLID;
    m.pigment.scale = rt_vec(1, 1, 1);
    m.finish.ambient = rt_rgb(0.1f, 0.1f, 0.1f);
    m.finish.diffuse = 0.6f;
    m.finish.brilliance = 1;
    m.finish.phong_size = 40;
    m.finish.roughness = 0.05f;
    m.finish.reflection_falloff = 1;
    m.finish.reflection_exponent = 1;
    m.finish.irid_wavelength = rt_rgb(0.70f, 0.52f, 0.48f);
    m.interior.ior = 1;
    return m;
}

RTDEF rt_light rt_light_default(void)
{
    rt_light l;
    memset(&l, 0, sizeof l);
    l.color = rt_rgb(1, 1, 1);
    l.point_at = rt_vec(0, 0, 1);
    l.area.adaptive = 100;
    return l;
}

RTDEF rt_settings rt_settings_default(void)
{
    rt_settings g;
    memset(&g, 0, sizeof g);
    g.ambient_light = rt_rgb(1, 1, 1);
    g.max_trace_level = 5;
    g.adc_bailout = 1.0f / 255.0f;
    return g;
}

RTDEF rt_result rt_scene_create(rt_scene **out, const rt_scene_desc *desc)
{
    rt_allocator al;
    rt_scene *s;
    if (!out) return RT_ERROR_INVALID_ARGUMENT;
    *out = NULL;
    memset(&al, 0, sizeof al);
    if (desc) al = desc->allocator;
    if ((al.alloc == NULL) != (al.free == NULL)) return RT_ERROR_INVALID_ARGUMENT;
    s = (rt_scene *)rt__alloc(&al, sizeof *s);
    if (!s) return RT_ERROR_OUT_OF_MEMORY;
    memset(s, 0, sizeof *s);
    s->al = al;
    if (desc) { s->parallel_for = desc->parallel_for; s->parallel_user = desc->parallel_user; }
    s->settings = rt_settings_default();
    *out = s;
    return RT_OK;
}

static void rt__drop_bvh(rt_scene *s)
{
    rt__free(&s->al, s->nodes_raw);
    rt__free(&s->al, s->srefs);
    s->nodes = NULL; s->nodes_raw = NULL; s->srefs = NULL;
    s->nnodes = 0;
    s->depth = 0;
}

RTDEF void rt_scene_destroy(rt_scene *s)
{
    size_t i;
    if (!s) return;
    for (i = 0; i < s->nobjects; i++) {
        rt__free(&s->al, s->objects[i].normals);
        rt__free(&s->al, s->objects[i].indices);
    }
    rt__drop_bvh(s);
    rt__free(&s->al, s->materials);
    rt__free(&s->al, s->objects);
    rt__free(&s->al, s->spheres);
    rt__free(&s->al, s->planes);
    rt__free(&s->al, s->tris);
#ifndef RT_NO_USER_GEOMETRY
    rt__free(&s->al, s->users);
    rt__free(&s->al, s->uinf);
#endif
    rt__free(&s->al, s->lights);
    rt__free(&s->al, s->fogs);
    rt__free(&s->al, s->rainbows);
    rt__free(&s->al, s);
}

static int rt__cfinite(rt_color c) { return rt__finite((rt_real)c.r) && rt__finite((rt_real)c.g) && rt__finite((rt_real)c.b); }

RTDEF rt_result rt_scene_set_settings(rt_scene *s, const rt_settings *g)
{
    if (!s || !g) return RT_ERROR_INVALID_ARGUMENT;
    if (!rt__cfinite(g->background) || !rt__cfinite(g->ambient_light) ||
        !(g->adc_bailout >= 0 && g->adc_bailout <= 1) ||
        !(g->sphere_tangent_tolerance >= 0 && g->sphere_tangent_tolerance < 1) ||
        !(g->min_depth >= 0 && g->min_depth <= DBL_MAX) ||
        !(g->shadow_tolerance >= 0 && g->shadow_tolerance <= DBL_MAX) || g->max_trace_level < 1 || g->max_trace_level > 256)
        return RT_ERROR_INVALID_ARGUMENT;
    s->settings = *g;
    return RT_OK;
}

RTDEF rt_result rt_scene_add_material(rt_scene *s, const rt_material *m, int *id)
{
    if (id) *id = -1;
    if (!s || !m) return RT_ERROR_INVALID_ARGUMENT;
    if (m->pigment.type != RT_PIGMENT_SOLID && m->pigment.type != RT_PIGMENT_CHECKER)
        return RT_ERROR_INVALID_ARGUMENT;
    if (m->layer_below < 0 || (size_t)m->layer_below > s->nmaterials) return RT_ERROR_INVALID_ARGUMENT;
    if (m->inside < 0 || (size_t)m->inside > s->nmaterials) return RT_ERROR_INVALID_ARGUMENT;
    if (s->nmaterials >= 0x7fffffff || !RT__GROW(s, materials, nmaterials, cmaterials))
        return RT_ERROR_OUT_OF_MEMORY;
    s->materials[s->nmaterials] = *m;
    if (id) *id = (int)s->nmaterials;
    s->nmaterials++;
    s->committed = 0;
    return RT_OK;
}

#if !defined(RT_NO_SPHERES) || !defined(RT_NO_PLANES) || !defined(RT_NO_TRIANGLES) || \
    !defined(RT_NO_USER_GEOMETRY)
static rt_result rt__add_object(rt_scene *s, int kind, int material, unsigned flags,
                                uint32_t first, uint32_t count, int *id)
{
    rt__object *o;
    if (s->nobjects >= 0x7fffffff || !RT__GROW(s, objects, nobjects, cobjects))
        return RT_ERROR_OUT_OF_MEMORY;
    o = &s->objects[s->nobjects];
    memset(o, 0, sizeof *o);
    o->kind = kind; o->material = material; o->flags = flags;
    o->first = first; o->count = count;
    *id = (int)s->nobjects++;
    s->committed = 0;
    return RT_OK;
}
#endif

RTDEF rt_result rt_scene_add_sphere(rt_scene *s, rt_vec3 centre, rt_real radius, int material,
                                    unsigned flags, int *id)
{
#ifdef RT_NO_SPHERES
    (void)s; (void)centre; (void)radius; (void)material; (void)flags;
    if (id) *id = -1;
    return RT_ERROR_UNSUPPORTED;
#else
    int obj;
    rt_result r;
    if (id) *id = -1;
    if (!s) return RT_ERROR_INVALID_ARGUMENT;
    if (!rt__finite3(centre) || !rt__finite(radius) || !(radius > 0) ||
        !rt__finite(radius * radius)) {
        s->rejected++;
        return RT_ERROR_DEGENERATE;
    }
    if (s->nspheres >= 0x7fffffff || !RT__GROW(s, spheres, nspheres, cspheres))
        return RT_ERROR_OUT_OF_MEMORY;
    r = rt__add_object(s, RT__OBJ_SPHERE, material, flags, (uint32_t)s->nspheres, 1, &obj);
    if (r) return r;
    s->spheres[s->nspheres].c = centre;
    s->spheres[s->nspheres].r = radius;
    s->spheres[s->nspheres].object = obj;
    s->nspheres++;
    if (id) *id = obj;
    return RT_OK;
#endif
}

RTDEF rt_result rt_scene_add_plane(rt_scene *s, rt_vec3 normal, rt_real d, int material,
                                   unsigned flags, int *id)
{
#ifdef RT_NO_PLANES
    (void)s; (void)normal; (void)d; (void)material; (void)flags;
    if (id) *id = -1;
    return RT_ERROR_UNSUPPORTED;
#else
    int obj;
    rt_result r;
    rt_real scale;
    if (id) *id = -1;
    if (!s) return RT_ERROR_INVALID_ARGUMENT;
    scale = rt__maxabs(normal);   /* pre-scaled so that |n|^2 cannot overflow or underflow */
    if (!rt__finite3(normal) || !rt__finite(d) || !(scale > 0)) {
        s->rejected++;
        return RT_ERROR_DEGENERATE;
    }
    if (s->nplanes >= 0x7fffffff || !RT__GROW(s, planes, nplanes, cplanes))
        return RT_ERROR_OUT_OF_MEMORY;
    r = rt__add_object(s, RT__OBJ_PLANE, material, flags, (uint32_t)s->nplanes, 1, &obj);
    if (r) return r;
    s->planes[s->nplanes].n = rt__norm(rt__mul(normal, 1 / scale));
    s->planes[s->nplanes].d = d;
    s->planes[s->nplanes].object = obj;
    s->nplanes++;
    if (id) *id = obj;
    return RT_OK;
#endif
}

#ifndef RT_NO_TRIANGLES
static rt_vec3 rt__tri_vertex(const rt__tri *t, int k) { return rt_vec(t->v[k][0], t->v[k][1], t->v[k][2]); }

/* A triangle reaches the BVH only if its corners are finite and its area is not zero. */
static int rt__tri_valid(rt_vec3 a, rt_vec3 b, rt_vec3 c)
{
    rt_vec3 n;
    if (!rt__finite3(a) || !rt__finite3(b) || !rt__finite3(c)) return 0;
    n = rt__cross(rt__sub(b, a), rt__sub(c, a));
    return rt__finite3(n) && (n.x != 0 || n.y != 0 || n.z != 0);
}
#endif

RTDEF rt_result rt_scene_add_mesh(rt_scene *s, const rt_mesh_desc *m, int *id)
{
#ifdef RT_NO_TRIANGLES
    (void)s; (void)m;
    if (id) *id = -1;
    return RT_ERROR_UNSUPPORTED;
#else
    size_t i, kept = 0, first;
    rt__object *o;
    int obj;
    rt_result r;
    if (id) *id = -1;
    if (!s || !m || (m->triangle_count && (!m->positions || !m->indices))) return RT_ERROR_INVALID_ARGUMENT;
    if (m->triangle_count > 0x7fffffff || m->vertex_count > 0x7fffffff ||
        s->ntris + m->triangle_count > 0x7fffffff)
        return RT_ERROR_INVALID_ARGUMENT;
    for (i = 0; i < 3 * m->triangle_count; i++)
        if (m->indices[i] >= m->vertex_count) return RT_ERROR_INVALID_ARGUMENT;
    first = s->ntris;
    if (s->ntris + m->triangle_count > s->ctris) {
        size_t want = s->ntris + m->triangle_count;
        rt__tri *p;
        if (want < 2 * s->ctris) want = 2 * s->ctris;  /* many small meshes: amortised */
        p = (rt__tri *)rt__alloc(&s->al, want * sizeof *p);
        if (!p) return RT_ERROR_OUT_OF_MEMORY;
        if (s->tris) memcpy(p, s->tris, s->ntris * sizeof *p);
        rt__free(&s->al, s->tris);
        s->tris = p;
        s->ctris = want;
    }
    r = rt__add_object(s, RT__OBJ_MESH, m->material, m->flags, (uint32_t)first, 0, &obj);
    if (r) return r;
    o = &s->objects[obj];
    if (m->normals) {
        o->normals = (rt_vec3 *)rt__alloc(&s->al, m->vertex_count * sizeof(rt_vec3));
        o->indices = (uint32_t *)rt__alloc(&s->al, 3 * m->triangle_count * sizeof(uint32_t));
        if (!o->normals || !o->indices) {
            rt__free(&s->al, o->normals); rt__free(&s->al, o->indices);
            s->nobjects--;
            return RT_ERROR_OUT_OF_MEMORY;
        }
        for (i = 0; i < m->vertex_count; i++) {
            rt_vec3 n = rt_vec(m->normals[3 * i], m->normals[3 * i + 1], m->normals[3 * i + 2]);
            rt_real sc = rt__maxabs(n);
            /* a zero or invalid normal falls back to the face normal at shading time */
            o->normals[i] = rt__finite3(n) && sc > 0 ? rt__norm(rt__mul(n, 1 / sc)) : rt_vec(0, 0, 0);
        }
        memcpy(o->indices, m->indices, 3 * m->triangle_count * sizeof(uint32_t));
    }
    for (i = 0; i < m->triangle_count; i++) {
        rt__tri *t = &s->tris[s->ntris];
        int k;
        for (k = 0; k < 3; k++)
            memcpy(t->v[k], m->positions + 3 * (size_t)m->indices[3 * i + k], sizeof t->v[k]);
        if (!rt__tri_valid(rt__tri_vertex(t, 0), rt__tri_vertex(t, 1), rt__tri_vertex(t, 2))) {
            s->rejected++;
            continue;
        }
        t->object = obj;
        t->prim = (uint32_t)i;
        s->ntris++;
        kept++;
    }
    o->count = (uint32_t)kept;
    if (id) *id = obj;
    return RT_OK;
#endif
}

RTDEF rt_result rt_scene_add_triangle(rt_scene *s, rt_vec3 a, rt_vec3 b, rt_vec3 c, int material,
                                      unsigned flags, int *id)
{
#ifdef RT_NO_TRIANGLES
    (void)s; (void)a; (void)b; (void)c; (void)material; (void)flags;
    if (id) *id = -1;
    return RT_ERROR_UNSUPPORTED;
#else
    rt_real p[9];
    uint32_t idx[3] = {0, 1, 2};
    rt_mesh_desc m;
    if (id) *id = -1;
    if (!s) return RT_ERROR_INVALID_ARGUMENT;
    if (!rt__tri_valid(a, b, c)) { s->rejected++; return RT_ERROR_DEGENERATE; }
    p[0] = a.x; p[1] = a.y; p[2] = a.z; p[3] = b.x; p[4] = b.y; p[5] = b.z;
    p[6] = c.x; p[7] = c.y; p[8] = c.z;
    memset(&m, 0, sizeof m);
    m.positions = p; m.vertex_count = 3; m.indices = idx; m.triangle_count = 1;
    m.material = material; m.flags = flags;
    return rt_scene_add_mesh(s, &m, id);
#endif
}

RTDEF rt_result rt_scene_add_smooth_triangle(rt_scene *s, const rt_vec3 p[3], const rt_vec3 n[3],
                                             int material, unsigned flags, int *id)
{
#ifdef RT_NO_TRIANGLES
    (void)s; (void)p; (void)n; (void)material; (void)flags;
    if (id) *id = -1;
    return RT_ERROR_UNSUPPORTED;
#else
    rt_real pv[9], nv[9];
    uint32_t idx[3] = {0, 1, 2};
    rt_mesh_desc m;
    rt_vec3 ng;
    int k, pos = 0, neg = 0;
    if (id) *id = -1;
    if (!s || !p || !n) return RT_ERROR_INVALID_ARGUMENT;
    if (!rt__tri_valid(p[0], p[1], p[2])) { s->rejected++; return RT_ERROR_DEGENERATE; }
    ng = rt__cross(rt__sub(p[1], p[0]), rt__sub(p[2], p[0]));
    for (k = 0; k < 3; k++) {
        rt_real d = rt__dot(ng, n[k]);
        if (!rt__finite3(n[k])) { s->rejected++; return RT_ERROR_DEGENERATE; }
        pos += d > 0; neg += d < 0;
        pv[3 * k] = p[k].x; pv[3 * k + 1] = p[k].y; pv[3 * k + 2] = p[k].z;
        nv[3 * k] = n[k].x; nv[3 * k + 1] = n[k].y; nv[3 * k + 2] = n[k].z;
    }
    /* POV-Ray makes such a triangle invisible; rt rejects it so the caller can tell. */
    if (pos != 3 && neg != 3) { s->rejected++; return RT_ERROR_DEGENERATE; }
    memset(&m, 0, sizeof m);
    m.positions = pv; m.normals = nv; m.vertex_count = 3; m.indices = idx; m.triangle_count = 1;
    m.material = material; m.flags = flags;
    return rt_scene_add_mesh(s, &m, id);
#endif
}

RTDEF rt_result rt_scene_add_fog(rt_scene *s, const rt_fog *f, int *id)
{
    rt_fog c;
    rt_real len;
    if (id) *id = -1;
    if (!s || !f) return RT_ERROR_INVALID_ARGUMENT;
    c = *f;
    len = rt__len(c.up);
    if ((c.type != 1 && c.type != 2) || !(c.distance > 0) || !rt__finite((rt_real)c.distance) ||
        !rt__finite((rt_real)c.color.r) || !rt__finite((rt_real)c.color.g) || !rt__finite((rt_real)c.color.b) ||
        !rt__finite((rt_real)c.color.f) || !rt__finite((rt_real)c.color.t) ||
        (c.type == 2 && (!(len > 0) || !rt__finite(len) || !(c.alt != 0) || !rt__finite((rt_real)c.alt) ||
                         !rt__finite((rt_real)c.offset))))
        return RT_ERROR_INVALID_ARGUMENT;
    if (c.type == 2) c.up = rt__mul(c.up, 1 / len);
    if (s->nfogs >= 0x7fffffff || !RT__GROW(s, fogs, nfogs, cfogs)) return RT_ERROR_OUT_OF_MEMORY;
    s->fogs[s->nfogs] = c;
    if (id) *id = (int)s->nfogs;
    s->nfogs++;
    s->committed = 0;
    return RT_OK;
}

RTDEF rt_result rt_scene_add_rainbow(rt_scene *s, const rt_rainbow *r, int *id)
{
    rt__rainbow c;
    rt_vec3 n, right;
    rt_real len, rl;
    if (id) *id = -1;
    if (!s || !r || !r->color) return RT_ERROR_INVALID_ARGUMENT;
    len = rt__len(r->direction);
    if (!(len > 0) || !rt__finite(len) || !rt__finite3(r->up) || !(r->width > 0) || !rt__finite((rt_real)r->width) ||
        !rt__finite((rt_real)r->angle) || !(r->distance > 0) || !rt__finite((rt_real)r->distance) ||
        !(r->jitter >= 0) || !rt__finite((rt_real)r->jitter) || !(r->falloff_angle >= 0) ||
        !(r->falloff_angle <= r->arc_angle) || !rt__finite((rt_real)r->arc_angle))
        return RT_ERROR_INVALID_ARGUMENT;
    n = rt__mul(r->direction, 1 / len);
    right = rt__cross(r->up, n);
    rl = rt__len(right);
    if (!(rl > 0) || !rt__finite(rl)) return RT_ERROR_INVALID_ARGUMENT;   /* up along direction */
    c.r = *r;
    c.r.direction = n;
    c.right = rt__mul(right, 1 / rl);
    c.r.up = rt__cross(n, c.right);
    if (s->nrainbows >= 0x7fffffff || !RT__GROW(s, rainbows, nrainbows, crainbows)) return RT_ERROR_OUT_OF_MEMORY;
    s->rainbows[s->nrainbows] = c;
    if (id) *id = (int)s->nrainbows;
    s->nrainbows++;
    s->committed = 0;
    return RT_OK;
}

RTDEF rt_result rt_scene_add_light(rt_scene *s, const rt_light *l, int *id)
{
    if (id) *id = -1;
    if (!s || !l) return RT_ERROR_INVALID_ARGUMENT;
    if (!rt__finite3(l->position) || !rt__cfinite(l->color) ||
        !rt__finite((rt_real)l->fade_distance) || !rt__finite((rt_real)l->fade_power))
        return RT_ERROR_INVALID_ARGUMENT;
    if ((unsigned)l->type > RT_LIGHT_CYLINDER || !rt__finite3(l->point_at) ||
        !rt__finite((rt_real)l->radius) || !rt__finite((rt_real)l->falloff) ||
        !rt__finite((rt_real)l->tightness) || !rt__finite3(l->area.axis1) || !rt__finite3(l->area.axis2) ||
        l->group > RT_OBJECT_LIGHT_GROUP_MAX ||
        l->area.size1 < 0 || l->area.size1 > 1024 || l->area.size2 < 0 || l->area.size2 > 1024 ||
        (l->area.size1 == 0) != (l->area.size2 == 0) || l->area.adaptive < 0)
        return RT_ERROR_INVALID_ARGUMENT;
    if (s->nlights >= 0x7fffffff || !RT__GROW(s, lights, nlights, clights)) return RT_ERROR_OUT_OF_MEMORY;
    s->lights[s->nlights] = *l;
    if (id) *id = (int)s->nlights;
    s->nlights++;
    s->committed = 0;
    return RT_OK;
}

#if !defined(RT_NO_BVH) || !defined(RT_NO_USER_GEOMETRY)
/* Float boxes must contain the exact ones, so every bound is rounded outward. The float
   just above f, for any f below +inf (-0 becomes +0 first, so that the step from zero is the
   smallest denormal); the one just below is the negated step up from -f. */
static float rt__float_up(float f)
{
    uint32_t u;
    f += 0.0f;
    memcpy(&u, &f, sizeof u);
    u += (u >> 31) ? (uint32_t)-1 : 1u;  /* the bit pattern of a negative float counts down */
    memcpy(&f, &u, sizeof f);
    return f;
}
static float rt__next_float(float f, int up) { return up ? rt__float_up(f) : -rt__float_up(-f); }
static float rt__round_down(rt_real x)
{
    float f = (float)x;
    if (x != x) return -FLT_MAX;
    if ((rt_real)f > x) f = rt__next_float(f, 0);
    return f;
}
static float rt__round_up(rt_real x)
{
    float f = (float)x;
    if (x != x) return FLT_MAX;
    if ((rt_real)f < x) f = rt__next_float(f, 1);
    return f;
}
#endif

RTDEF rt_result rt_scene_add_user(rt_scene *s, const rt_user_desc *desc, int *object)
{
#ifdef RT_NO_USER_GEOMETRY
    (void)s; (void)desc;
    if (object) *object = -1;
    return RT_ERROR_UNSUPPORTED;
#else
    int id;
    rt_result r;
    rt__user *u;
    if (object) *object = -1;
    if (!s || !desc || !desc->intersect) return RT_ERROR_INVALID_ARGUMENT;
    if (!desc->unbounded &&
        (!rt__finite3(desc->lo) || !rt__finite3(desc->hi) || !(desc->lo.x <= desc->hi.x) ||
         !(desc->lo.y <= desc->hi.y) || !(desc->lo.z <= desc->hi.z))) {
        s->rejected++;
        return RT_ERROR_DEGENERATE;
    }
    /* candidates name a user primitive after the planes: RT__UREF | (nplanes + index) */
    if (s->nusers + s->nuinf + s->nplanes >= 0x7fffffff) return RT_ERROR_OUT_OF_MEMORY;
    if (desc->unbounded ? !RT__GROW(s, uinf, nuinf, cuinf) : !RT__GROW(s, users, nusers, cusers))
        return RT_ERROR_OUT_OF_MEMORY;
    r = rt__add_object(s, desc->unbounded ? RT__OBJ_USER_UNBOUNDED : RT__OBJ_USER, desc->material,
                       desc->flags, (uint32_t)(desc->unbounded ? s->nuinf : s->nusers), 1, &id);
    if (r) return r;
    u = desc->unbounded ? &s->uinf[s->nuinf++] : &s->users[s->nusers++];
    u->d = *desc;
    u->object = id;
    u->fb.lo[0] = rt__round_down(desc->lo.x); u->fb.hi[0] = rt__round_up(desc->hi.x);
    u->fb.lo[1] = rt__round_down(desc->lo.y); u->fb.hi[1] = rt__round_up(desc->hi.y);
    u->fb.lo[2] = rt__round_down(desc->lo.z); u->fb.hi[2] = rt__round_up(desc->hi.z);
    if (object) *object = id;
    return RT_OK;
#endif
}

RTDEF rt_real rt_user_default_perr(const rt_ray *ray, const rt_user_hit *hit)
{
    return 64 * RT__EPS * (rt__maxabs(ray->org) + rt__fabs(hit->t) * rt__maxabs(ray->dir));
}

#ifndef RT_NO_BVH
/* ---- BVH build ----
   A binary BVH is built first by binned SAH over the primitives' bounds; it is then
   collapsed into the BVH that rays traverse, whose nodes hold up to RT__WIDTH children in
   SoA order so that all their boxes are tested at once, and the triangles are moved into
   leaf order, so that a leaf is a run of consecutive rt__tri records (no index array).

   The binary build is deterministic whatever the threads: it first splits the largest open
   nodes one at a time (their binning spread over the caller's parallel_for, if any) until
   there are enough subtrees, then builds those as independent tasks, each in its own
   preassigned range of nodes. A scene is built into the same BVH with or without threads. */
typedef struct rt__box { rt_vec3 lo, hi; } rt__box;

static rt__box rt__box_empty(void)
{
    rt__box b;
    b.lo = rt_vec(RT__HUGE, RT__HUGE, RT__HUGE);
    b.hi = rt_vec(-RT__HUGE, -RT__HUGE, -RT__HUGE);
    return b;
}
static void rt__box_grow(rt__box *b, rt_vec3 p)
{
    if (p.x < b->lo.x) b->lo.x = p.x;
    if (p.y < b->lo.y) b->lo.y = p.y;
    if (p.z < b->lo.z) b->lo.z = p.z;
    if (p.x > b->hi.x) b->hi.x = p.x;
    if (p.y > b->hi.y) b->hi.y = p.y;
    if (p.z > b->hi.z) b->hi.z = p.z;
}

/* The floats just below and above a finite x (equal when x is a float): one conversion, at
   most one step. */
static void rt__bracket(rt_real x, float *lo, float *hi)
{
    float f = (float)x;
    *lo = *hi = f;
    if ((rt_real)f < x) *hi = rt__next_float(f, 1);
    else if ((rt_real)f > x) *lo = rt__next_float(f, 0);
}

/* A primitive as the builder sees it: its box (rounded outward), the centre of the box
   (kept finite where the box reaches infinity) and its reference (< ntris: a triangle,
   else ntris + a sphere). */
typedef struct rt__bprim { float lo[4], hi[4], c[3]; uint32_t ref; } rt__bprim; /* lo[3] = hi[3] = 0 */
/* A binary node: inner nodes have children index and index + 1; leaves a run of bprims. */
typedef struct rt__bnode { float lo[3], hi[3]; uint32_t index, count; } rt__bnode;
typedef struct rt__bbin { float lo[4], hi[4]; uint32_t count; } rt__bbin;
/* An open node: its prims, its centroid bounds, and where its descendants go. */
typedef struct rt__btask {
    uint32_t node, first, count, next; /* next: its descendants' first node */
    float clo[3], chi[3];
    int depth;
} rt__btask;

typedef struct rt__build {
    rt_scene *s;
    rt__bprim *prims;
    rt__bnode *bnodes;
    rt__btask *tasks;
    int ntasks, depth;
    /* collapse */
    rt__node *nodes;
    size_t nnodes;
    /* the current binning job, shared with parallel_for */
    const rt__btask *job;
    rt__bbin (*chunk_bins)[3][RT__BINS];
    uint32_t chunk;
    /* the set-up and the final copy, also in chunks */
    struct rt__bounds *cb;
    rt__tri *newtris;
} rt__build;

/* The centre of a box, finite also for boxes that reach infinity. */
static float rt__centroid(const rt__bprim *p, int k)
{
    const float big = 1.0e38f;
    float lo = p->lo[k] < -big ? -big : p->lo[k], hi = p->hi[k] > big ? big : p->hi[k];
    return 0.5f * lo + 0.5f * hi;
}

/* The bin of a centroid coordinate; binning and partitioning use this one function, so a
   split always has prims on both sides. */
static int rt__bin_of(float c, float lo, float scale)
{
    int b = (int)((c - lo) * scale);
    return b < 0 ? 0 : b >= RT__BINS ? RT__BINS - 1 : b;
}

static void rt__bins_clear(rt__bbin bins[3][RT__BINS])
{
    int a, k, j;
    for (a = 0; a < 3; a++)
        for (k = 0; k < RT__BINS; k++) {
            for (j = 0; j < 4; j++) { bins[a][k].lo[j] = FLT_MAX; bins[a][k].hi[j] = -FLT_MAX; }
            bins[a][k].count = 0;
        }
}

static void rt__bbin_add(rt__bbin *b, const float *lo, const float *hi, uint32_t count)
{
    int j;
    for (j = 0; j < 3; j++) {
        if (lo[j] < b->lo[j]) b->lo[j] = lo[j];
        if (hi[j] > b->hi[j]) b->hi[j] = hi[j];
    }
    b->count += count;
}

/* Each primitive grows one bin per axis by its box; the bin is rt__bin_of() of its centre. */
#ifdef RT__SSE
static void rt__bin_one(const rt__bprim *p, __m128 c0, __m128 sc, rt__bbin bins[3][RT__BINS])
{
    const __m128 xyz = _mm_castsi128_ps(_mm_setr_epi32(-1, -1, -1, 0));  /* drops ref */
    const __m128i top = _mm_set1_epi32(RT__BINS - 1), zero = _mm_setzero_si128();
    __m128 lo = _mm_loadu_ps(p->lo), hi = _mm_loadu_ps(p->hi);
    __m128i k = _mm_cvttps_epi32(_mm_mul_ps(_mm_sub_ps(_mm_and_ps(_mm_loadu_ps(p->c), xyz), c0), sc));
    __m128i over = _mm_cmpgt_epi32(k, top);
    int32_t idx[4];
    int a;
    k = _mm_andnot_si128(_mm_cmplt_epi32(k, zero), k);                    /* below 0: 0 */
    k = _mm_or_si128(_mm_and_si128(over, top), _mm_andnot_si128(over, k)); /* above: the last */
    _mm_storeu_si128((__m128i *)(void *)idx, k);
    for (a = 0; a < 3; a++) {
        rt__bbin *bb = &bins[a][idx[a]];
        _mm_storeu_ps(bb->lo, _mm_min_ps(lo, _mm_loadu_ps(bb->lo)));
        _mm_storeu_ps(bb->hi, _mm_max_ps(hi, _mm_loadu_ps(bb->hi)));
        bb->count++;
    }
}
static void rt__bin_prims(const rt__bprim *p, uint32_t n, const float clo[3], const float scale[3],
                          rt__bbin bins[3][RT__BINS])
{
    const __m128 c0 = _mm_setr_ps(clo[0], clo[1], clo[2], 0), sc = _mm_setr_ps(scale[0], scale[1], scale[2], 0);
    uint32_t i = 0;
    if (n >= 256) {
        /* neighbours often share a bin: odd ones go to a second set, so that one bin's
           update need not wait for the previous one */
        rt__bbin b2[3][RT__BINS];
        int a, k;
        rt__bins_clear(b2);
        for (; i + 1 < n; i += 2) {
            rt__bin_one(p + i, c0, sc, bins);
            rt__bin_one(p + i + 1, c0, sc, b2);
        }
        for (a = 0; a < 3; a++)
            for (k = 0; k < RT__BINS; k++) {
                _mm_storeu_ps(bins[a][k].lo, _mm_min_ps(_mm_loadu_ps(b2[a][k].lo), _mm_loadu_ps(bins[a][k].lo)));
                _mm_storeu_ps(bins[a][k].hi, _mm_max_ps(_mm_loadu_ps(b2[a][k].hi), _mm_loadu_ps(bins[a][k].hi)));
                bins[a][k].count += b2[a][k].count;
            }
    }
    for (; i < n; i++) rt__bin_one(p + i, c0, sc, bins);
}
#else
static void rt__bin_prims(const rt__bprim *p, uint32_t n, const float clo[3], const float scale[3],
                          rt__bbin bins[3][RT__BINS])
{
    uint32_t i;
    int a;
    for (i = 0; i < n; i++, p++)
        for (a = 0; a < 3; a++) {
            rt__bbin *bb = &bins[a][rt__bin_of(p->c[a], clo[a], scale[a])];
            bb->lo[0] = p->lo[0] < bb->lo[0] ? p->lo[0] : bb->lo[0];
            bb->lo[1] = p->lo[1] < bb->lo[1] ? p->lo[1] : bb->lo[1];
            bb->lo[2] = p->lo[2] < bb->lo[2] ? p->lo[2] : bb->lo[2];
            bb->hi[0] = p->hi[0] > bb->hi[0] ? p->hi[0] : bb->hi[0];
            bb->hi[1] = p->hi[1] > bb->hi[1] ? p->hi[1] : bb->hi[1];
            bb->hi[2] = p->hi[2] > bb->hi[2] ? p->hi[2] : bb->hi[2];
            bb->count++;
        }
}
#endif

static void rt__bin_scale(const rt__btask *t, float scale[3])
{
    int a;
    for (a = 0; a < 3; a++) {
        float ext = t->chi[a] - t->clo[a];
        scale[a] = ext > 0 ? (float)RT__BINS / ext : 0;
        if (!(scale[a] < FLT_MAX)) scale[a] = 0;   /* an extent that underflowed */
    }
}

/* one chunk of a large node's binning (parallel_for task) */
#define RT__BIN_CHUNK 16384
static void rt__bin_task(int i, void *data)
{
    rt__build *b = (rt__build *)data;
    const rt__btask *t = b->job;
    uint32_t lo = (uint32_t)i * b->chunk, n = t->count - lo < b->chunk ? t->count - lo : b->chunk;
    float scale[3];
    rt__bin_scale(t, scale);
    rt__bins_clear(b->chunk_bins[i]);
    rt__bin_prims(b->prims + t->first + lo, n, t->clo, scale, b->chunk_bins[i]);
}

static double rt__bbin_area(const float *lo, const float *hi)
{
    double x = (double)hi[0] - lo[0], y = (double)hi[1] - lo[1], z = (double)hi[2] - lo[2];
    if (!(x >= 0)) return 0;
    return x * y + y * z + z * x;
}

static void rt__set_leaf(rt__bnode *n, const rt__btask *t) { n->index = t->first; n->count = t->count; }

/* Splits the node of t by the cheapest SAH plane of its bins (or in the middle where all
   centroids coincide), or leaves it a leaf. On a split the two children are written to
   bnodes[t->next], bnodes[t->next + 1] with their bounds, and their tasks to l and r. */
/* Four floats (a box corner and a spare lane that stays 0) for the SAH sweep: SSE where
   there is SSE2, else plain C with the same operations in the same order. */
#ifdef RT__SSE
typedef __m128 rt__v4;
#define rt__v4_load(p) _mm_loadu_ps(p)
#define rt__v4_store(p, v) _mm_storeu_ps(p, v)
#define rt__v4_min(a, b) _mm_min_ps(a, b)
#define rt__v4_max(a, b) _mm_max_ps(a, b)
#define rt__v4_set1(x) _mm_set1_ps(x)
#define rt__v4_xyz(a) _mm_and_ps(a, _mm_castsi128_ps(_mm_setr_epi32(-1, -1, -1, 0)))
static float rt__v4_area(rt__v4 lo, rt__v4 hi)
{
    __m128 d = _mm_sub_ps(hi, lo), p = _mm_mul_ps(d, _mm_shuffle_ps(d, d, _MM_SHUFFLE(3, 0, 2, 1)));
    float f[4];
    _mm_storeu_ps(f, p);
    return (f[0] + f[1]) + f[2];
}
#else
typedef struct rt__v4 { float v[4]; } rt__v4;
static rt__v4 rt__v4_load(const float *p) { rt__v4 r; memcpy(r.v, p, sizeof r.v); return r; }
static void rt__v4_store(float *p, rt__v4 a) { memcpy(p, a.v, sizeof a.v); }
static rt__v4 rt__v4_min(rt__v4 a, rt__v4 b)
{
    int j;
    for (j = 0; j < 4; j++) a.v[j] = a.v[j] < b.v[j] ? a.v[j] : b.v[j];
    return a;
}
static rt__v4 rt__v4_max(rt__v4 a, rt__v4 b)
{
    int j;
    for (j = 0; j < 4; j++) a.v[j] = a.v[j] > b.v[j] ? a.v[j] : b.v[j];
    return a;
}
static rt__v4 rt__v4_set1(float x) { rt__v4 r; r.v[0] = r.v[1] = r.v[2] = r.v[3] = x; return r; }
static rt__v4 rt__v4_xyz(rt__v4 a) { a.v[3] = 0; return a; }
static float rt__v4_area(rt__v4 lo, rt__v4 hi)
{
    float x = hi.v[0] - lo.v[0], y = hi.v[1] - lo.v[1], z = hi.v[2] - lo.v[2];
    return (x * y + y * z) + z * x;
}
#endif

static void rt__task_set_c(rt__btask *t, rt__v4 lo, rt__v4 hi)
{
    float f[4];
    rt__v4_store(f, lo); memcpy(t->clo, f, sizeof t->clo);
    rt__v4_store(f, hi); memcpy(t->chi, f, sizeof t->chi);
}

/* Splits the node of t by the cheapest SAH plane of its bins (or in the middle where all
   centroids coincide), or leaves it a leaf. On a split the two children are written to
   bnodes[t->next], bnodes[t->next + 1] with their bounds, and their tasks to l and r. The
   sweep minimises area x count summed over the two sides, in float. */
static int rt__split(rt__build *b, const rt__btask *t, rt__bbin bins[3][RT__BINS], rt__btask *l, rt__btask *r)
{
    rt__bnode *node = &b->bnodes[t->node];
    const rt__v4 elo = rt__v4_set1(FLT_MAX), ehi = rt__v4_set1(-FLT_MAX);
    rt__v4 lblo = elo, lbhi = ehi, rblo = elo, rbhi = ehi, lclo = elo, lchi = ehi, rclo = elo, rchi = ehi;
    float scale[3], best = FLT_MAX, area;
    double cost;
    int a, k, best_axis = -1, best_k = 0, j;
    uint32_t i, mid, nl;
    rt__bprim *p = b->prims;
    rt__set_leaf(node, t);
    if (t->depth > b->depth) b->depth = t->depth;
    if (t->count <= RT__LEAF_MIN || t->depth >= RT__MAX_DEPTH - 1) return 0;
    rt__bin_scale(t, scale);
    for (a = 0; a < 3; a++) {
        /* the sweep runs over the bins in use only: a plane between two of them splits the
           same way wherever it lies */
        int use[RT__BINS], m = 0;
        rt__v4 llo[RT__BINS], lhi[RT__BINS], alo = elo, ahi = ehi;
        float lcost[RT__BINS];
        uint32_t n = 0;
        if (scale[a] == 0) continue;
        for (k = 0; k < RT__BINS; k++) if (bins[a][k].count) use[m++] = k;
        for (j = 0; j < m - 1; j++) {
            const rt__bbin *bb = &bins[a][use[j]];
            alo = rt__v4_min(alo, rt__v4_load(bb->lo));
            ahi = rt__v4_max(ahi, rt__v4_load(bb->hi));
            n += bb->count;
            llo[j] = alo; lhi[j] = ahi;
            lcost[j] = rt__v4_area(alo, ahi) * (float)n;
        }
        alo = elo; ahi = ehi; n = 0;
        for (j = m - 1; j > 0; j--) {
            const rt__bbin *bb = &bins[a][use[j]];
            float c;
            alo = rt__v4_min(alo, rt__v4_load(bb->lo));
            ahi = rt__v4_max(ahi, rt__v4_load(bb->hi));
            n += bb->count;
            c = lcost[j - 1] + rt__v4_area(alo, ahi) * (float)n;
            if (c < best) {
                best = c; best_axis = a; best_k = use[j];
                lblo = llo[j - 1]; lbhi = lhi[j - 1]; rblo = alo; rbhi = ahi;
            }
        }
    }
    area = (float)rt__bbin_area(node->lo, node->hi);
    cost = area > 0 ? RT__SAH_NODE + RT__SAH_PRIM * (double)best / area : RT__SAH_NODE + RT__SAH_PRIM * (double)t->count;
    if (best_axis < 0 && t->count <= RT__LEAF_MAX) return 0;
    if (best_axis >= 0 && cost >= RT__SAH_PRIM * (double)t->count && t->count <= RT__LEAF_MAX) return 0;
    if (best_axis < 0) {
        /* all centroids coincide: split in the middle, so that the depth stays bounded */
        mid = t->first + t->count / 2;
        for (i = t->first; i < t->first + t->count; i++) {
            rt__v4 c = rt__v4_xyz(rt__v4_load(p[i].c));
            if (i < mid) {
                lblo = rt__v4_min(lblo, rt__v4_load(p[i].lo)); lbhi = rt__v4_max(lbhi, rt__v4_load(p[i].hi));
                lclo = rt__v4_min(lclo, c); lchi = rt__v4_max(lchi, c);
            } else {
                rblo = rt__v4_min(rblo, rt__v4_load(p[i].lo)); rbhi = rt__v4_max(rbhi, rt__v4_load(p[i].hi));
                rclo = rt__v4_min(rclo, c); rchi = rt__v4_max(rchi, c);
            }
        }
    } else {
        /* the child boxes are the bins' on either side; the centroid bounds come along */
        uint32_t lo = t->first, hi = t->first + t->count;
        float c0 = t->clo[best_axis], sc = scale[best_axis];
        while (lo < hi) {
            if (rt__bin_of(p[lo].c[best_axis], c0, sc) < best_k) {
                rt__v4 c = rt__v4_xyz(rt__v4_load(p[lo].c));
                lclo = rt__v4_min(lclo, c); lchi = rt__v4_max(lchi, c);
                lo++;
                continue;
            }
            hi--;
            { rt__bprim tmp = p[lo]; p[lo] = p[hi]; p[hi] = tmp; }
            {
                rt__v4 c = rt__v4_xyz(rt__v4_load(p[hi].c));
                rclo = rt__v4_min(rclo, c); rchi = rt__v4_max(rchi, c);
            }
        }
        mid = lo;
        RT_ASSERT(mid > t->first && mid < t->first + t->count);
    }
    rt__task_set_c(l, lclo, lchi);
    rt__task_set_c(r, rclo, rchi);
    nl = mid - t->first;
    node->index = t->next;
    node->count = 0;
    l->node = t->next; r->node = t->next + 1;
    l->first = t->first; l->count = nl;
    r->first = mid; r->count = t->count - nl;
    /* a subtree of m prims has at most 2m - 1 nodes: the left one's descendants first */
    l->next = t->next + 2;
    r->next = l->next + 2 * (nl - 1);
    l->depth = r->depth = t->depth + 1;
    {
        float f[4];
        rt__v4_store(f, lblo); memcpy(b->bnodes[l->node].lo, f, sizeof b->bnodes[l->node].lo);
        rt__v4_store(f, lbhi); memcpy(b->bnodes[l->node].hi, f, sizeof b->bnodes[l->node].hi);
        rt__v4_store(f, rblo); memcpy(b->bnodes[r->node].lo, f, sizeof b->bnodes[r->node].lo);
        rt__v4_store(f, rbhi); memcpy(b->bnodes[r->node].hi, f, sizeof b->bnodes[r->node].hi);
    }
    return 1;
}

static void rt__build_rec(rt__build *b, const rt__btask *t)
{
    rt__bbin bins[3][RT__BINS];
    rt__btask l, r;
    float scale[3];
    rt__bin_scale(t, scale);
    rt__bins_clear(bins);
    if (t->count > RT__LEAF_MIN) rt__bin_prims(b->prims + t->first, t->count, t->clo, scale, bins);
    if (!rt__split(b, t, bins, &l, &r)) return;
    rt__build_rec(b, &l);
    rt__build_rec(b, &r);
}

/* a subtree task of the second phase, with its own depth counter, merged after */
static void rt__subtree_task(int i, void *data)
{
    rt__build *b = (rt__build *)data, sub = *b;
    sub.depth = 0;
    rt__build_rec(&sub, &b->tasks[i]);
    b->tasks[i].depth = sub.depth;     /* read back once every task is done */
}

static void rt__run(const rt_scene *s, int n, void (*task)(int i, void *data), void *data)
{
    int i;
    if (s->parallel_for && n > 1) s->parallel_for(n, task, data, s->parallel_user);
    else for (i = 0; i < n; i++) task(i, data);
}

/* the first phase: split the largest open node until there are RT__TASKS of them or all are
   small; returns 0 when out of memory */
#define RT__TASKS 64
#define RT__TASK_MIN 4096
static int rt__build_top(rt__build *b)
{
    rt__bbin (*cb)[3][RT__BINS] = NULL;
    size_t ncb = (b->s->ntris + b->s->nspheres + RT__NUSERS(b->s) + RT__BIN_CHUNK - 1) / RT__BIN_CHUNK;
    if (ncb > 1) {
        cb = (rt__bbin (*)[3][RT__BINS])rt__alloc(&b->s->al, ncb * sizeof *cb);
        if (!cb) return 0;
    }
    b->chunk_bins = cb;
    b->chunk = RT__BIN_CHUNK;
    while (b->ntasks < RT__TASKS - 1) {
        rt__bbin bins[3][RT__BINS];
        rt__btask t, l, r;
        int i, big = 0;
        for (i = 1; i < b->ntasks; i++)
            if (b->tasks[i].count > b->tasks[big].count) big = i;
        if (b->tasks[big].count < RT__TASK_MIN) break;
        t = b->tasks[big];
        b->job = &t;
        if (t.count > RT__BIN_CHUNK && cb) {
            int nc = (int)((t.count + RT__BIN_CHUNK - 1) / RT__BIN_CHUNK), c, a, k;
            rt__run(b->s, nc, rt__bin_task, b);
            rt__bins_clear(bins);
            for (c = 0; c < nc; c++)     /* merged in a fixed order: the same bins always */
                for (a = 0; a < 3; a++)
                    for (k = 0; k < RT__BINS; k++)
                        rt__bbin_add(&bins[a][k], cb[c][a][k].lo, cb[c][a][k].hi, cb[c][a][k].count);
        } else {
            float scale[3];
            rt__bin_scale(&t, scale);
            rt__bins_clear(bins);
            rt__bin_prims(b->prims + t.first, t.count, t.clo, scale, bins);
        }
        if (!rt__split(b, &t, bins, &l, &r)) {
            /* it stays a leaf: take it off the list */
            b->tasks[big] = b->tasks[--b->ntasks];
            if (b->ntasks == 0) break;
            continue;
        }
        b->tasks[big] = l;
        b->tasks[b->ntasks++] = r;
    }
    rt__free(&b->s->al, cb);
    b->chunk_bins = NULL;
    return 1;
}

/* Area of a binary node's box, for the collapse. */
static double rt__bnode_area(const rt__bnode *n) { return rt__bbin_area(n->lo, n->hi); }

/* Empty child slots have an empty box (lo > hi), which every box test misses. */
static void rt__node_clear(rt__node *node)
{
    int i, k;
    for (i = 0; i < RT__WIDTH; i++) {
        for (k = 0; k < 3; k++) { node->box[2 * k][i] = FLT_MAX; node->box[2 * k + 1][i] = -FLT_MAX; }
        node->child[i] = 0;
        node->count[i] = 0;
    }
}

/* A leaf child: its triangles are moved to positions [first, first + count) at the end of
   the build; a sphere leaf counts from the first sphere, which follows every triangle. */
static void rt__set_leaf_slot(const rt__build *b, rt__node *node, int i, const rt__bnode *x)
{
    uint32_t first = x->index, nt = (uint32_t)b->s->ntris;
    int k;
    for (k = 0; k < 3; k++) { node->box[2 * k][i] = x->lo[k]; node->box[2 * k + 1][i] = x->hi[k]; }
    if (b->prims[first].ref < nt) { node->child[i] = first; node->count[i] = x->count; }
    else { node->child[i] = first - nt; node->count[i] = x->count | RT__LEAF_SPHERES; }
#ifndef RT_NO_USER_GEOMETRY
    if (b->s->nusers) {
        uint32_t j;
        for (j = first; j < first + x->count; j++)
            if (b->prims[j].ref >= nt + b->s->nspheres) { node->count[i] |= RT__LEAF_USERS; break; }
    }
#endif
}

/* The primitives under a binary node: a contiguous run of b->prims. */
static void rt__bnode_range(const rt__build *b, uint32_t bi, uint32_t *first, uint32_t *count)
{
    uint32_t l = bi, r = bi;
    while (b->bnodes[l].count == 0) l = b->bnodes[l].index;
    while (b->bnodes[r].count == 0) r = b->bnodes[r].index + 1;
    *first = b->bnodes[l].index;
    *count = b->bnodes[r].index + b->bnodes[r].count - *first;
}

/* The SAH cost (times the area of bi) of a small binary subtree kept as a node of its own
   with its leaves as children: one node visit and the leaves' primitive tests. */
static double rt__small_cost(const rt__build *b, uint32_t bi)
{
    const rt__bnode *x = &b->bnodes[bi];
    if (x->count) return RT__SAH_PRIM * x->count * rt__bbin_area(x->lo, x->hi);
    return rt__small_cost(b, x->index) + rt__small_cost(b, x->index + 1);
}

/* Collapses the binary subtree at bi into node o of the wide BVH: the child of largest area
   is opened until there are RT__WIDTH children. Opening keeps the left-to-right order, so
   the leaves stay in the order of b->prims. A small inner child that would cost more as a
   node of its own than as one leaf (by the SAH) becomes that leaf: without it the bottom of
   the BVH fills with nodes of two or three leaves. */
static void rt__collapse(rt__build *b, uint32_t bi, size_t o, int depth)
{
    uint32_t c[RT__WIDTH];
    int n = 2, i, j, k;
    rt__node *node = &b->nodes[o];
    if (depth > b->depth) b->depth = depth;
    c[0] = b->bnodes[bi].index;
    c[1] = c[0] + 1;
    while (n < RT__WIDTH) {
        int best = -1;
        double ba = -1;
        for (i = 0; i < n; i++) {
            const rt__bnode *x = &b->bnodes[c[i]];
            if (x->count == 0 && rt__bnode_area(x) > ba) { ba = rt__bnode_area(x); best = i; }
        }
        if (best < 0) break;
        for (j = n; j > best + 1; j--) c[j] = c[j - 1];
        c[best + 1] = b->bnodes[c[best]].index + 1;
        c[best] = b->bnodes[c[best]].index;
        n++;
    }
    rt__node_clear(node);
    for (i = 0; i < n; i++) {
        const rt__bnode *x = &b->bnodes[c[i]];
        uint32_t first, count;
        if (x->count == 0) {
            rt__bnode_range(b, c[i], &first, &count);
            if (count <= RT__LEAF_MAX) {
                double a = rt__bbin_area(x->lo, x->hi);
                if (RT__SAH_PRIM * count * a <= RT__SAH_WIDE * a + rt__small_cost(b, x->index) + rt__small_cost(b, x->index + 1)) {
                    rt__bnode leaf = *x;
                    leaf.index = first;
                    leaf.count = count;
                    rt__set_leaf_slot(b, node, i, &leaf);
                    continue;
                }
            }
        }
        if (x->count) {
            rt__set_leaf_slot(b, node, i, x);
        } else {
            size_t ci = b->nnodes++;
            for (k = 0; k < 3; k++) { node->box[2 * k][i] = x->lo[k]; node->box[2 * k + 1][i] = x->hi[k]; }
            node->child[i] = (uint32_t)ci;
            rt__collapse(b, c[i], ci, depth + 1);
            node = &b->nodes[o];
        }
    }
}

/* Allocates n nodes aligned for the SIMD box test; *raw is what to free. */
static rt__node *rt__alloc_nodes(const rt_allocator *al, size_t n, void **raw)
{
    uintptr_t p;
    *raw = rt__alloc(al, n * sizeof(rt__node) + 64);
    if (!*raw) return NULL;
    p = ((uintptr_t)*raw + 63) & ~(uintptr_t)63;
    return (rt__node *)p;
}

/* The bounds of a run of primitives: their boxes and their centres. */
typedef struct rt__bounds { float lo[3], hi[3], clo[3], chi[3]; } rt__bounds;
static void rt__bounds_clear(rt__bounds *b)
{
    int k;
    for (k = 0; k < 3; k++) { b->lo[k] = b->clo[k] = FLT_MAX; b->hi[k] = b->chi[k] = -FLT_MAX; }
}
static void rt__bounds_merge(rt__bounds *b, const rt__bounds *o)
{
    int k;
    for (k = 0; k < 3; k++) {
        if (o->lo[k] < b->lo[k]) b->lo[k] = o->lo[k];
        if (o->hi[k] > b->hi[k]) b->hi[k] = o->hi[k];
        if (o->clo[k] < b->clo[k]) b->clo[k] = o->clo[k];
        if (o->chi[k] > b->chi[k]) b->chi[k] = o->chi[k];
    }
}
static void rt__bounds_set(rt__btask *t, rt__bnode *node, const rt__bounds *b)
{
    memcpy(t->clo, b->clo, sizeof t->clo); memcpy(t->chi, b->chi, sizeof t->chi);
    memcpy(node->lo, b->lo, sizeof node->lo); memcpy(node->hi, b->hi, sizeof node->hi);
}

/* One chunk of the set-up (parallel_for task): the boxes of primitives [c, c + 1) *
   RT__BIN_CHUNK, and their bounds, the triangles' in cb[2c], the spheres' in cb[2c + 1]. */
static void rt__prims_task(int c, void *data)
{
    rt__build *b = (rt__build *)data;
    const rt_scene *s = b->s;
    size_t n = s->ntris + s->nspheres + RT__NUSERS(s), i, lo = (size_t)c * RT__BIN_CHUNK;
    size_t hi = n - lo < RT__BIN_CHUNK ? n : lo + RT__BIN_CHUNK;
    int k;
    rt__bounds_clear(&b->cb[2 * c]);
    rt__bounds_clear(&b->cb[2 * c + 1]);
    for (i = lo; i < hi; i++) {
        rt__box bx = rt__box_empty();
        rt__bprim *p = &b->prims[i];
        rt__bounds *bb = &b->cb[2 * c + (i >= s->ntris)];
        p->ref = (uint32_t)i;
        p->lo[3] = p->hi[3] = 0;
#ifndef RT_NO_TRIANGLES
        if (i < s->ntris) {
            const rt__tri *tr = &s->tris[i];
            rt__box_grow(&bx, rt__tri_vertex(tr, 0));
            rt__box_grow(&bx, rt__tri_vertex(tr, 1));
            rt__box_grow(&bx, rt__tri_vertex(tr, 2));
        }
#endif
#ifndef RT_NO_SPHERES
        if (i >= s->ntris && i - s->ntris < s->nspheres) {
            const rt__sphere *sp = &s->spheres[i - s->ntris];
            rt_vec3 r = rt_vec(sp->r, sp->r, sp->r);
            rt__box_grow(&bx, rt__sub(sp->c, r));
            rt__box_grow(&bx, rt__add(sp->c, r));
        }
#endif
#ifndef RT_NO_USER_GEOMETRY
        if (i >= s->ntris + s->nspheres) {
            const rt__user *u = &s->users[i - s->ntris - s->nspheres];
            rt__box_grow(&bx, u->d.lo);
            rt__box_grow(&bx, u->d.hi);
        }
#endif
        for (k = 0; k < 3; k++) {
            float cc;
            p->lo[k] = rt__round_down(rt__comp(bx.lo, k));
            p->hi[k] = rt__round_up(rt__comp(bx.hi, k));
            cc = p->c[k] = rt__centroid(p, k);
            if (cc < bb->clo[k]) bb->clo[k] = cc;
            if (cc > bb->chi[k]) bb->chi[k] = cc;
            if (p->lo[k] < bb->lo[k]) bb->lo[k] = p->lo[k];
            if (p->hi[k] > bb->hi[k]) bb->hi[k] = p->hi[k];
        }
    }
    (void)rt__box_grow;            /* unused where triangles and spheres are compiled out */
}

#ifndef RT_NO_TRIANGLES
/* One chunk of the move of the triangles into leaf order (parallel_for task). */
static void rt__move_task(int c, void *data)
{
    rt__build *b = (rt__build *)data;
    size_t i, lo = (size_t)c * RT__BIN_CHUNK, n = b->s->ntris;
    size_t hi = n - lo < RT__BIN_CHUNK ? n : lo + RT__BIN_CHUNK;
    for (i = lo; i < hi; i++) b->newtris[i] = b->s->tris[b->prims[i].ref];
}

/* Insertion order (object, then triangle index), to which a new commit first returns. */
static int rt__tri_order(const void *a, const void *b)
{
    const rt__tri *x = (const rt__tri *)a, *y = (const rt__tri *)b;
    if (x->object != y->object) return x->object < y->object ? -1 : 1;
    return x->prim < y->prim ? -1 : x->prim > y->prim;
}
#endif

static rt_result rt__build_bvh(rt_scene *s)
{
    rt__build b;
    size_t n = s->ntris + s->nspheres + RT__NUSERS(s), inner, ntasks_space;
    rt__btask root;
    rt__bounds tb, sb, all;
    int t, nchunks;
    void *raw = NULL;
    rt__node *nodes;
    memset(&b, 0, sizeof b);
    b.s = s;
#ifndef RT_NO_TRIANGLES
    /* a scene committed before has its triangles in the old leaf order */
    if (s->tris_permuted) {
        qsort(s->tris, s->ntris, sizeof *s->tris, rt__tri_order);
        s->tris_permuted = 0;
    }
#endif
    b.prims = (rt__bprim *)rt__alloc(&s->al, n * sizeof *b.prims);
    b.bnodes = (rt__bnode *)rt__alloc(&s->al, 2 * n * sizeof *b.bnodes);
    ntasks_space = RT__TASKS + 2;
    b.tasks = (rt__btask *)rt__alloc(&s->al, ntasks_space * sizeof *b.tasks);
    if (!b.prims || !b.bnodes || !b.tasks) goto oom;
    /* the primitives' boxes, in chunks (on the caller's threads, if any), and the bounds of
       the triangles' and the spheres' */
    nchunks = (int)((n + RT__BIN_CHUNK - 1) / RT__BIN_CHUNK);
    b.cb = (rt__bounds *)rt__alloc(&s->al, 2 * (size_t)nchunks * sizeof *b.cb);
    if (!b.cb) goto oom;
    rt__run(s, nchunks, rt__prims_task, &b);
    rt__bounds_clear(&tb);
    rt__bounds_clear(&sb);
    for (t = 0; t < nchunks; t++) { rt__bounds_merge(&tb, &b.cb[2 * t]); rt__bounds_merge(&sb, &b.cb[2 * t + 1]); }
    rt__free(&s->al, b.cb);
    b.cb = NULL;
    all = tb;
    rt__bounds_merge(&all, &sb);
    rt__bounds_set(&root, &b.bnodes[0], &all);
    root.node = 0; root.first = 0; root.count = (uint32_t)n; root.next = 1; root.depth = 1;
    b.tasks[0] = root;
    b.ntasks = 1;
    b.depth = 0;
    if (s->ntris && s->nspheres + RT__NUSERS(s)) {
        /* triangles and spheres never share a leaf: the root splits them (triangles come
           first in b.prims), then each side is built on its own */
        rt__btask l = root, r = root;
        rt__bounds_set(&l, &b.bnodes[1], &tb);
        rt__bounds_set(&r, &b.bnodes[2], &sb);
        b.bnodes[0].index = 1; b.bnodes[0].count = 0;
        l.node = 1; l.first = 0; l.count = (uint32_t)s->ntris; l.next = 3; l.depth = 2;
        r.node = 2; r.first = (uint32_t)s->ntris; r.count = (uint32_t)(s->nspheres + RT__NUSERS(s));
        r.next = l.next + 2 * (l.count - 1); r.depth = 2;
        b.tasks[0] = l; b.tasks[1] = r; b.ntasks = 2;
    }
    if (!rt__build_top(&b)) goto oom;
    rt__run(s, b.ntasks, rt__subtree_task, &b);
    for (t = 0; t < b.ntasks; t++) if (b.tasks[t].depth > b.depth) b.depth = b.tasks[t].depth;
    rt__free(&s->al, b.tasks);
    b.tasks = NULL;

    /* the wide BVH: at most one node per inner binary node */
    inner = n;
    b.nodes = rt__alloc_nodes(&s->al, inner, &raw);
    if (!b.nodes) goto oom;
    b.depth = 0;
    b.nnodes = 1;
    if (b.bnodes[0].count) {
        /* the root is a leaf: one node with one child */
        rt__node_clear(&b.nodes[0]);
        rt__set_leaf_slot(&b, &b.nodes[0], 0, &b.bnodes[0]);
        b.depth = 1;
    } else {
        rt__collapse(&b, 0, 0, 1);
    }
    /* copied into an array of the exact size: the scene keeps no slack */
    {
        void *raw2;
        nodes = rt__alloc_nodes(&s->al, b.nnodes, &raw2);
        if (!nodes) { rt__free(&s->al, raw); goto oom; }
        memcpy(nodes, b.nodes, b.nnodes * sizeof *nodes);
        rt__free(&s->al, raw);
        raw = raw2;
    }

    /* leaf order: triangles moved, sphere references listed */
#if !defined(RT_NO_SPHERES) || !defined(RT_NO_USER_GEOMETRY)
    if (s->nspheres + RT__NUSERS(s)) {
        size_t i;
        s->srefs = (uint32_t *)rt__alloc(&s->al, (s->nspheres + RT__NUSERS(s)) * sizeof *s->srefs);
        if (!s->srefs) { rt__free(&s->al, raw); goto oom; }
        for (i = s->ntris; i < n; i++) s->srefs[i - s->ntris] = b.prims[i].ref - (uint32_t)s->ntris;
    }
#endif
#ifndef RT_NO_TRIANGLES
    if (s->ntris) {
        rt__tri *nt = (rt__tri *)rt__alloc(&s->al, s->ntris * sizeof *nt);
        if (!nt) { rt__free(&s->al, raw); rt__free(&s->al, s->srefs); s->srefs = NULL; goto oom; }
        b.newtris = nt;
        rt__run(s, (int)((s->ntris + RT__BIN_CHUNK - 1) / RT__BIN_CHUNK), rt__move_task, &b);
        rt__free(&s->al, s->tris);
        s->tris = nt;
        s->ctris = s->ntris;         /* no slack: the next rt_scene_add_mesh grows it */
        s->tris_permuted = 1;
    }
#endif
    rt__free(&s->al, b.prims);
    rt__free(&s->al, b.bnodes);
    s->nodes = nodes;
    s->nodes_raw = raw;
    s->nnodes = b.nnodes;
    s->depth = b.depth;
    return RT_OK;
oom:
    rt__free(&s->al, b.prims);
    rt__free(&s->al, b.bnodes);
    rt__free(&s->al, b.tasks);
    return RT_ERROR_OUT_OF_MEMORY;
}
#endif

static int rt__material_transparent(const rt_material *m)
{
    int k;
    if (m->map) return 1;          /* its materials may be */
    if (m->pigment.program) return !m->pigment.opaque;
    for (k = 0; k < (m->pigment.type == RT_PIGMENT_CHECKER ? 2 : 1); k++)
        if (m->pigment.color[k].f != 0 || m->pigment.color[k].t != 0) return 1;
    return 0;
}

RTDEF rt_result rt_scene_commit(rt_scene *s)
{
    size_t i;
    double t0 = RT_SECONDS();
    unsigned f = 0;
    int parts = 0;
    if (!s) return RT_ERROR_INVALID_ARGUMENT;
    for (i = 0; i < s->nobjects; i++)
        if (s->objects[i].material < 0 || (size_t)s->objects[i].material >= s->nmaterials)
            return RT_ERROR_INVALID_ARGUMENT;
    rt__drop_bvh(s);
    s->interiors = 0;
    s->insides = 0;
#ifndef RT_NO_INSIDE_MATERIAL
    for (i = 0; i < s->nmaterials; i++) s->insides |= s->materials[i].inside != 0;
#endif
    s->view_flags = 0;
    for (i = 0; i < s->nobjects; i++) s->view_flags |= s->objects[i].flags;
#ifndef RT_NO_USER_GEOMETRY
    for (i = 0; i < s->nusers + s->nuinf; i++)   /* parts have their own flags */
        if ((i < s->nusers ? &s->users[i] : &s->uinf[i - s->nusers])->d.part) s->view_flags = ~0u;
#endif
    s->view_flags &= RT_OBJECT_NO_IMAGE | RT_OBJECT_NO_REFLECTION;
    if (s->nspheres) f |= RT_FEATURE_SPHERES;
    if (s->ntris) f |= RT_FEATURE_TRIANGLES;
    if (s->nplanes) f |= RT_FEATURE_PLANES;
#ifndef RT_NO_USER_GEOMETRY
    if (s->nusers || s->nuinf) f |= RT_FEATURE_USER;
#endif
    if (s->nlights) f |= RT_FEATURE_LIGHTS;
    for (i = 0; i < s->nlights; i++)
        if (!s->lights[i].shadowless) f |= RT_FEATURE_SHADOWS;
#ifndef RT_NO_USER_GEOMETRY
    /* a user primitive with parts (CSG) may show any material: then every one counts */
    for (i = 0; i < s->nusers; i++) parts |= s->users[i].d.part != NULL;
    for (i = 0; i < s->nuinf; i++) parts |= s->uinf[i].d.part != NULL;
#endif
    parts |= s->insides;           /* an object may show its material's inside one: every one counts */
    for (i = 0; i < (parts ? s->nmaterials : s->nobjects); i++) {
        const rt_material *m = &s->materials[parts ? (int)i : s->objects[i].material], *l;
        if (m->map) f |= RT_FEATURE_REFLECTION | RT_FEATURE_TRANSMISSION;
        for (l = m;; l = &s->materials[l->layer_below - 1]) {  /* a reflection in any layer */
            if (rt__cnonzero(l->finish.reflection_min) || rt__cnonzero(l->finish.reflection_max))
                f |= RT_FEATURE_REFLECTION;
            if (!l->layer_below) break;
        }
#ifndef RT_NO_REFRACTION
        if (rt__material_transparent(m)) {
            f |= RT_FEATURE_TRANSMISSION;
            if (m->interior.ior != 1) f |= RT_FEATURE_REFRACTION;
        }
        /* Interiors matter when a surface bends light or fades it, and for Fresnel
           reflection, whose strength depends on the ior on both sides. */
        if (m->interior.ior != 1 || m->interior.fade_distance != 0) s->interiors = 1;
#endif
    }
#ifndef RT_NO_REFRACTION
    if (s->nfogs || s->nrainbows) s->interiors = 1;  /* fog and rainbows stop inside objects that are not hollow */
#endif
#ifdef RT_NO_REFRACTION
    (void)rt__material_transparent;
#endif
#ifndef RT_NO_BVH
    if (s->ntris + s->nspheres + RT__NUSERS(s) > RT__BVH_MIN_PRIMS) {
        rt_result r = rt__build_bvh(s);
        if (r) return r;
        f |= RT_FEATURE_BVH;
    }
#endif
    s->features = f;
    s->committed = 1;
    s->build_seconds = RT_SECONDS() - t0;
    return RT_OK;
}

RTDEF rt_result rt_scene_get_info(const rt_scene *s, rt_scene_info *info)
{
    if (!s || !info) return RT_ERROR_INVALID_ARGUMENT;
    memset(info, 0, sizeof *info);
    info->spheres = s->nspheres;
    info->triangles = s->ntris;
    info->planes = s->nplanes;
    info->objects = s->nobjects;
    info->lights = s->nlights;
    info->materials = s->nmaterials;
    info->rejected = s->rejected;
    info->bvh_nodes = s->nnodes;
    info->bvh_depth = s->depth;
    info->features = s->features;
    return RT_OK;
}

/* ---- intersection ---- */

/* What a ray needs for the slab and watertight triangle tests, computed once per ray. */
typedef struct rt__rayprep {
    rt_vec3 o, d;
    rt_real org[3], inv[3];        /* for the slab test */
    int kx, ky, kz;                /* the axis of the largest |d| becomes z (Woop et al.) */
    rt_real sx, sy, sz;
    int sheared;                   /* kx .. sz set (rt__shear, before the first triangle test) */
    unsigned skip;                 /* skip objects with any of these flags (RT_OBJECT_NO_*) */
    rt_real tangent;               /* rt_settings.sphere_tangent_tolerance */
} rt__rayprep;

typedef struct rt__cand {          /* the closest hit found so far */
    rt_real t, b1, b2;
    uint32_t ref;                  /* < ntris: triangle; else sphere; plane: see rt__PLANE */
    uint64_t key;                  /* object << 32 | prim: an equal t goes to the first added */
#ifndef RT_NO_USER_GEOMETRY
    rt_user_hit uh;                /* a user primitive's hit, as its program reported it */
#endif
} rt__cand;

/* Closer than the candidate, or as close and added before it: a surface given twice (the
   same triangle with its corners in another order, say) resolves in scene order, whatever
   the order in which the BVH meets the two. */
#if !defined(RT_NO_TRIANGLES) || !defined(RT_NO_SPHERES) || !defined(RT_NO_PLANES) || \
    !defined(RT_NO_USER_GEOMETRY)
static int rt__closer(rt_real t, uint64_t key, const rt__cand *c)
{
    return t < c->t || (t == c->t && key < c->key);
}
#endif

/* 0 for a ray that can meet nothing: a NaN or infinite origin or direction, a zero
   direction, or a NaN tmin or tmax. It is a miss before any test runs: its NaNs would make
   every box of the BVH count as hit. */
static int rt__prepare(rt__rayprep *rp, const rt_ray *ray, unsigned skip)
{
    rt_vec3 o = ray->org, d = ray->dir;
    /* one branch for the lot, as | and & of the tests: 0 * x is 0 for every finite x and a
       NaN for the others */
    rt_real zero = ((o.x * 0 + o.y * 0) + (o.z * 0 + d.x * 0)) + (d.y * 0 + d.z * 0);
    if (!((zero == 0) & ((d.x != 0) | (d.y != 0) | (d.z != 0)) & (ray->tmin == ray->tmin) &
          (ray->tmax == ray->tmax)))
        return 0;
    rp->o = ray->org; rp->d = d; rp->skip = skip;
    rp->org[0] = ray->org.x; rp->org[1] = ray->org.y; rp->org[2] = ray->org.z;
    /* 1/+-0 is +-inf, which the slab test handles (see rt__box_hit) */
    rp->inv[0] = 1 / d.x; rp->inv[1] = 1 / d.y; rp->inv[2] = 1 / d.z;
    rp->sheared = 0;               /* a ray that meets no triangle never needs the shear */
    (void)rt__comp;                /* used by rt__shear(), where triangles are compiled in */
    return 1;
}

#ifndef RT_NO_TRIANGLES
/* The shear of the watertight triangle test, made when the ray reaches its first triangle. */
static void rt__shear(rt__rayprep *rp)
{
    rt_vec3 d = rp->d;
    rt_real ax = rt__fabs(d.x), ay = rt__fabs(d.y), az = rt__fabs(d.z), dz;
    rp->kz = ax > ay ? (ax > az ? 0 : 2) : (ay > az ? 1 : 2);
    rp->kx = (rp->kz + 1) % 3;
    rp->ky = (rp->kx + 1) % 3;
    dz = rt__comp(d, rp->kz);
    if (dz < 0) { int t = rp->kx; rp->kx = rp->ky; rp->ky = t; }
    rp->sx = rt__comp(d, rp->kx) / dz;
    rp->sy = rt__comp(d, rp->ky) / dz;
    rp->sz = 1 / dz;
    rp->sheared = 1;
}
#endif

#ifndef RT_NO_TRIANGLES
/* s ? x : y, chosen by bits instead of a branch (see rt__sum3) */
static rt_real rt__pick(int s, rt_real x, rt_real y)
{
#ifdef RT_FLOAT
    uint32_t m = (uint32_t)0 - (uint32_t)s, ux, uy;
#else
    uint64_t m = (uint64_t)0 - (uint64_t)s, ux, uy;
#endif
    memcpy(&ux, &x, sizeof x);
    memcpy(&uy, &y, sizeof y);
    ux = (ux & m) | (uy & ~m);
    memcpy(&x, &ux, sizeof x);
    return x;
}

/* a + b + c, smallest magnitudes first (equal ones by value): the result depends on the
   three values only, not on their order. Only the largest needs finding, as the last term:
   the sum of the other two is the same in either order. Without branches, for the outcome
   of each comparison is a coin toss to the branch predictor (5% slower bunny traces). */
static inline rt_real rt__sum3(rt_real a, rt_real b, rt_real c)
{
    int s;
    rt_real lo, hi;
#define RT__BEFORE(x, y) ((rt__fabs(x) < rt__fabs(y)) | ((rt__fabs(x) == rt__fabs(y)) & ((x) < (y))))
    s = RT__BEFORE(b, a);          /* lo, hi: a and b in order */
    lo = rt__pick(s, b, a);
    hi = rt__pick(s, a, b);
    s = RT__BEFORE(c, hi);         /* the largest of the three is hi or c */
#undef RT__BEFORE
    return (lo + rt__pick(s, c, hi)) + rt__pick(s, hi, c);
}

/* Watertight ray/triangle test (Woop, Benthin, Wald 2013): edge functions in a sheared space
   where the ray is the +z axis. A shared edge gives exactly negated edge functions in its
   two triangles, so no ray slips between them; there is no determinant epsilon. */
static int rt__hit_tri(const rt__rayprep *rp, const rt__tri *tr, rt_real tmin, rt__cand *c, uint32_t ref)
{
    const rt_real *o = rp->org, *p0 = tr->v[0], *p1 = tr->v[1], *p2 = tr->v[2];
    int kx = rp->kx, ky = rp->ky, kz = rp->kz;
    rt_real az = p0[kz] - o[kz], bz = p1[kz] - o[kz], cz = p2[kz] - o[kz];
    rt_real ax = (p0[kx] - o[kx]) - rp->sx * az, ay = (p0[ky] - o[ky]) - rp->sy * az;
    rt_real bx = (p1[kx] - o[kx]) - rp->sx * bz, by = (p1[ky] - o[ky]) - rp->sy * bz;
    rt_real cx = (p2[kx] - o[kx]) - rp->sx * cz, cy = (p2[ky] - o[ky]) - rp->sy * cz;
    /* Each edge function is the difference of two products, and its sign is taken from
       comparing them. A product that is also compared is never fused into a multiply-add, so
       a shared edge gives exactly negated edge functions in its two triangles, and a triangle
       given with its corners in another order the same ones, whatever the compiler's
       contraction (-ffp-contract, -march with FMA). */
    rt_real u1 = cx * by, u2 = cy * bx, v1 = ax * cy, v2 = ay * cx, w1 = bx * ay, w2 = by * ax;
    rt_real u, v, w, det, t;
    uint64_t key;
#ifdef RT_FLOAT
    /* in float an edge function that rounds to 0 has its sign decided in double, where the
       products of floats are exact */
    if ((u1 == u2) | (v1 == v2) | (w1 == w2)) {
        u = (float)((double)cx * by - (double)cy * bx);
        v = (float)((double)ax * cy - (double)ay * cx);
        w = (float)((double)bx * ay - (double)by * ax);
        if ((u < 0 || v < 0 || w < 0) && (u > 0 || v > 0 || w > 0)) return 0;
    } else
#endif
    {
        /* | and &, not || and &&: the six comparisons become one branch, where most triangles
           a ray is tested against are missed in an order no branch predictor learns (a sixth
           faster traces) */
        if (((u1 < u2) | (v1 < v2) | (w1 < w2)) & ((u1 > u2) | (v1 > v2) | (w1 > w2))) return 0;
        u = u1 - u2; v = v1 - v2; w = w1 - w2;
    }
    /* the sums in an order set by their terms, so that the same triangle with its corners
       in another order gives the very same t */
    det = rt__sum3(u, v, w);
    if (det == 0) return 0;
    t = rt__sum3(u * az, v * bz, w * cz) * rp->sz / det;
    key = (uint64_t)(uint32_t)tr->object << 32 | tr->prim;
    if (!(t > tmin) || !rt__closer(t, key, c)) return 0; /* also rejects NaN */
    c->t = t; c->b1 = v / det; c->b2 = w / det; c->ref = ref; c->key = key;
    return 1;
}
#endif

#ifndef RT_NO_SPHERES
/* c = |f|^2 - r^2 and b = f.d for an origin near the surface, where the plain c keeps only
   rounding and b cancels for a ray across the surface: computed as if f = o - centre were
   exact. The rounding error of each component of f is recovered exactly (Knuth's TwoSum),
   each product is split exactly into its rounded value and its error, and the sums
   carry the errors of their own additions along. In float the same values are exact, or
   nearly, in double. */
#ifndef RT_FLOAT
static rt_real rt__diff_err(rt_real a, rt_real b, rt_real s) /* (a - b) - s, with s = fl(a - b) */
{
    rt_real bb = s - a;
    return (a - (s - bb)) - (b + bb);
}
/* a b - p, with p = fl(a b), exactly: fma where the target has it in hardware, else
   Dekker's split (a library fma would cost a call); both are exact, so the result is the
   same either way */
static rt_real rt__prod_err(rt_real a, rt_real b, rt_real p)
{
#if defined(FP_FAST_FMA) || defined(__FP_FAST_FMA)
    return fma(a, b, -p);
#else
    const rt_real k = 134217729.0; /* 2^27 + 1 */
    rt_real ca = k * a, cb = k * b, ah = ca - (ca - a), al = a - ah, bh = cb - (cb - b), bl = b - bh;
    return ((ah * bh - p) + ah * bl + al * bh) + al * bl;
#endif
}
#endif
/* kept out of line: it runs for origins near the surface only, and inlined its size would
   push the common path of rt__hit_sphere() out of the callers (a quarter slower renders) */
#if defined(__GNUC__) || defined(__clang__)
__attribute__((noinline))
#endif
static rt_real rt__near_surface(rt_vec3 o, rt_vec3 ctr, rt_vec3 d, rt_real r, rt_vec3 f, rt_real *b)
{
#ifdef RT_FLOAT
    double fx = (double)o.x - ctr.x, fy = (double)o.y - ctr.y, fz = (double)o.z - ctr.z;
    (void)f;
    *b = (rt_real)(fx * d.x + fy * d.y + fz * d.z);
    return (rt_real)(fx * fx + fy * fy + fz * fz - (double)r * r);
#else
    rt_real lx = rt__diff_err(o.x, ctr.x, f.x), ly = rt__diff_err(o.y, ctr.y, f.y), lz = rt__diff_err(o.z, ctr.z, f.z);
    rt_real hx = f.x * f.x, hy = f.y * f.y, hz = f.z * f.z, hr = r * r, s, t, u, bb;
    rt_real px = f.x * d.x, py = f.y * d.y, pz = f.z * d.z;
    rt_real e = (rt__prod_err(f.x, f.x, hx) + rt__prod_err(f.y, f.y, hy)) +
                (rt__prod_err(f.z, f.z, hz) - rt__prod_err(r, r, hr));
    rt_real eb = (rt__prod_err(f.x, d.x, px) + rt__prod_err(f.y, d.y, py)) +
                 (rt__prod_err(f.z, d.z, pz) + (lx * d.x + ly * d.y + lz * d.z));
    e += 2 * (f.x * lx + f.y * ly + f.z * lz);
    s = hx + hy; bb = s - hx; e += (hx - (s - bb)) + (hy - bb);
    t = s + hz; bb = t - s; e += (s - (t - bb)) + (hz - bb);
    u = t - hr; bb = u - t; e += (t - (u - bb)) + (-hr - bb);
    s = px + py; bb = s - px; eb += (px - (s - bb)) + (py - bb);
    t = s + pz; bb = t - s; eb += (s - (t - bb)) + (pz - bb);
    *b = t + eb;
    return u + e;
#endif
}

/* Ray/sphere with the stable root pair (Haines, Guenther, Akenine-Moeller, Ray Tracing Gems
   ch. 7) and the discriminant b^2 - a c in whichever form cancels less. A line that passes
   the centre by about r while |b| is large (a far sphere) takes Hearn and Baker's
   a (r - |l|)(r + |l|), l the perpendicular from the centre: its error is eps |f| r where
   b^2 - a c has eps |f|^2. Near the sphere, |b| < r |d| (the origin close to the surface, as
   for every secondary ray, or a ray across a huge sphere's cap), b^2 - a c with c and b as
   if f were exact errs by eps |b| |f| only, where the perpendicular form still errs by
   eps |f| r. Both roots count, so rays from inside hit. */
static int rt__hit_sphere(const rt__rayprep *rp, const rt__sphere *sp, rt_real tmin, rt__cand *c, uint32_t ref)
{
    rt_vec3 f = rt__sub(rp->o, sp->c), l;
    rt_real r = sp->r, a = rt__dot(rp->d, rp->d), b = rt__dot(f, rp->d), ff = rt__dot(f, f);
    rt_real cc = ff - r * r, disc, q, t0, t1, len;
    /* Most tests are misses; two sure ones are taken first. The plain discriminant, when it
       lies below zero by more than its rounding error (under 14 eps a (|f|^2 + r^2) with f's
       own rounding, plus a few smallest normals for underflow), is a miss whatever form
       would compute it better. */
    if (b * b - a * cc < -((rt_real)(32 * RT__EPS) * (ff + r * r) + 64 * RT__MIN) * (a + 1)) return 0;
    /* the error-free c and b where c cancels: an origin near the surface. Not for a ray that
       surely starts outside and heads away, the miss below: c above its rounding error (under
       8 eps (|f|^2 + r^2), f's own included) and b above its own (under 2 eps |f| |d|) have
       the signs of the exact values, which the error-free ones share (their errors are of
       order eps^2). The margins are twice those, and a few smallest normals for underflow. */
    if (rt__fabs(cc) < (rt_real)0.5 * ff) {
        if (tmin >= 0 && cc > 16 * RT__EPS * (ff + r * r) + 64 * RT__MIN && b > 0 &&
            b * b > 16 * RT__EPS * RT__EPS * ff * a + 64 * RT__MIN)
            return 0;
        cc = rt__near_surface(rp->o, sp->c, rp->d, r, f, &b);
    }
    /* From outside (cc > 0), heading away (b > 0), both roots are negative. Their signs are
       right here: accurate near the surface, and farther out a wrong sign of b is a ray that
       passes the centre at about |f| >= sqrt(2) r. */
    if (cc > 0 && b > 0 && tmin >= 0) return 0;
    if (b * b < r * r * a) {
        disc = b * b - a * cc;
    } else {
        l = rt__sub(f, rt__mul(rp->d, b / a));
        len = rt__len(l);
        disc = a * ((r - len) * (r + len));
    }
    if (!(disc >= 0) || (rp->tangent > 0 && !(disc > rp->tangent * a))) return 0;
    q = -(b + (b < 0 ? -1 : 1) * rt__sqrt(disc));
    t0 = cc / q;
    t1 = q / a;
    if (t0 > t1) { rt_real t = t0; t0 = t1; t1 = t; }
    if (!(t0 > tmin)) t0 = t1;
    if (!(t0 > tmin) || !rt__closer(t0, (uint64_t)(uint32_t)sp->object << 32, c)) return 0;
    c->t = t0; c->ref = ref;
    c->key = (uint64_t)(uint32_t)sp->object << 32;
    return 1;
}
#endif

/* Slab test made conservative (Ize 2013): the far distance is enlarged by the rounding
   error of the three operations that computed it. Where the direction has no component
   along an axis (inv is infinite), the origin alone decides, faces included: an origin on a
   face would otherwise give 0 * inf, a NaN and an invalid-operation exception. */
#ifndef RT_NO_BVH
static int rt__box_hit(const rt__rayprep *rp, const rt__fbox *n, rt_real tmin, rt_real tmax, rt_real *tnear)
{
    const rt_real widen = 1 + 2 * (rt_real)(3 * 0.5 * RT__EPS / (1 - 3 * 0.5 * RT__EPS)); /* 1 + 2 gamma(3) */
    /* lo is rounded to nearest, not down, so it is compared against a widened tmax too: a box
       the ray enters just before the closest hit so far (a flat box, a coplanar neighbour)
       is kept */
    rt_real t0 = tmin, t1 = tmax * widen, lo, hi;
    int k;
    for (k = 0; k < 3; k++) {
        rt_real o = rp->org[k], inv = rp->inv[k];
        if (rt__fabs(inv) > RT__HUGE) {
            if (o < (rt_real)n->lo[k] || o > (rt_real)n->hi[k]) return 0;
            continue;
        }
        lo = ((rt_real)n->lo[k] - o) * inv;
        hi = ((rt_real)n->hi[k] - o) * inv;
        if (inv < 0) { rt_real t = lo; lo = hi; hi = t; }
        hi *= widen;
        t0 = lo > t0 ? lo : t0;
        t1 = hi < t1 ? hi : t1;
    }
    *tnear = t0;
    return t0 <= t1;
}
#endif

#ifndef RT_NO_USER_GEOMETRY
#define RT__UREF 0x80000000u       /* as RT__PLANE: a user candidate is RT__UREF | (nplanes + i) */
/* A user primitive: its program asked for the nearest hit in (tmin, closest so far]; what it
   reports is checked, so that a broken program cannot hand the shading a NaN. */
static int rt__hit_user(const rt_scene *s, const rt__rayprep *rp, const rt__user *u, uint32_t ref,
                        rt_real tmin, rt__cand *c)
{
    rt_ray ray;
    rt_user_hit h;
    uint64_t key;
    if (rp->skip && (s->objects[u->object].flags & rp->skip)) return 0;
    ray.org = rp->o; ray.dir = rp->d; ray.tmin = tmin; ray.tmax = c->t;
    for (;;) {
        int m = u->d.material;
        unsigned f = u->d.flags;
        h.perr = 0; h.prim = 0; h.entering = 0;
        if (u->d.intersect(u->d.user, &ray, &h, 1) < 1) return 0;
        if (!rp->skip || !u->d.part) break;
        u->d.part(u->d.user, h.prim, &m, &f);
        if (!(f & rp->skip)) break;
        if (!(h.t > ray.tmin) || !(h.t < ray.tmax)) return 0;   /* no way on past it */
        ray.tmin = h.t;
    }
    key = (uint64_t)(uint32_t)u->object << 32 | h.prim;
    if (!(h.t > tmin) || !(h.t <= c->t) || !rt__closer(h.t, key, c)) return 0;
    if (!rt__finite3(h.p) || !rt__finite3(h.n) || rt__maxabs(h.n) == 0 || !rt__finite(h.perr)) return 0;
    c->t = h.t; c->ref = RT__UREF | (uint32_t)(s->nplanes + ref); c->key = key;
    c->uh = h;
    return 1;
}
#endif

static int rt__ref_visible(const rt_scene *s, const rt__rayprep *rp, uint32_t ref)
{
    int obj;
    if (!rp->skip) return 1;
    obj = ref < s->ntris ? s->tris[ref].object : s->spheres[ref - s->ntris].object;
    return !(s->objects[obj].flags & rp->skip);
}

static int rt__hit_ref(const rt_scene *s, const rt__rayprep *rp, uint32_t ref, rt_real tmin, rt__cand *c)
{
#ifndef RT_NO_USER_GEOMETRY
    if (ref >= s->ntris + s->nspheres) {
        ref -= (uint32_t)(s->ntris + s->nspheres);
        return rt__hit_user(s, rp, &s->users[ref], ref, tmin, c);
    }
#endif
    if (!rt__ref_visible(s, rp, ref)) return 0;
#if !defined(RT_NO_TRIANGLES) && !defined(RT_NO_SPHERES)
    return ref < s->ntris ? rt__hit_tri(rp, &s->tris[ref], tmin, c, ref)
                          : rt__hit_sphere(rp, &s->spheres[ref - s->ntris], tmin, c, ref);
#elif !defined(RT_NO_TRIANGLES)
    return rt__hit_tri(rp, &s->tris[ref], tmin, c, ref);
#elif !defined(RT_NO_SPHERES)
    return rt__hit_sphere(rp, &s->spheres[ref - s->ntris], tmin, c, ref);
#else
    (void)s; (void)rp; (void)ref; (void)tmin; (void)c;
    return 0;
#endif
}

#ifndef RT_NO_BVH
/* ---- BVH traversal ----
   The boxes of a node's children are tested together in float, for the double build too:
   the bounds are floats already (rounded outward), and the ray is made conservative for
   them. Its origin is bracketed by the two floats around it, the one that makes a distance
   smaller taken for the near plane and the other for the far plane; the far distance is
   enlarged by more than the relative rounding error of 1/d, the subtraction and the
   product, plus FLT_MIN for an underflow. So a box the exact ray meets is never missed,
   and the closest hit is the one the primitive tests find, whatever the BVH. A ray whose
   direction has a component below 2^-40 or above 2^40 (double only) could make 1/d leave
   that error bound in float, so it takes rt__box_hit() in rt_real instead, box by box. */
#define RT__WIDEN (1.0f + 1.0f / 1048576.0f)   /* 1 + 2^-20 > 1 + 2 gamma(3) + an ulp, float */
#define RT__STACK ((RT__WIDTH - 1) * RT__MAX_DEPTH + 1)

typedef struct rt__boxray {
    float olo[3], ohi[3];          /* the origin, rounded down and up */
    float inv[3];
    int zero[3];                   /* no direction along the axis: the origin alone decides */
    int any_zero;                  /* some zero[k] */
    int exact;                     /* boxes tested in rt_real (rt__box_hit) */
} rt__boxray;

/* One axis of the ray for the box tests; returns 1 if the axis needs the rt_real test: a
   direction component of magnitude below 2^-40 or above 2^40, i.e. 1/d outside float
   exponents 87 .. 167 (double only). Inline: three calls a ray were a tenth of a primary
   ray's time, which is mostly set-up for the many that miss after a node or two. */
static inline int rt__boxray_axis(rt__boxray *br, const rt__rayprep *rp, int k)
{
    rt_real inv = rp->inv[k];
    int zero = !(rt__fabs(inv) <= RT__HUGE);       /* as rt__box_hit(): inv infinite */
    float fi = (float)inv;
    rt__bracket(rp->org[k], &br->olo[k], &br->ohi[k]);   /* the origin is finite */
    br->zero[k] = zero;
    br->inv[k] = fi;
#ifndef RT_FLOAT
    {
        uint32_t u, e;
        memcpy(&u, &fi, sizeof u);
        e = (u >> 23) & 0xffu;
        return !zero & ((e - 87u) > 80u);
    }
#else
    return 0;
#endif
}

static void rt__boxray_init(rt__boxray *br, const rt__rayprep *rp)
{
    int ex = rt__boxray_axis(br, rp, 0) | rt__boxray_axis(br, rp, 1) | rt__boxray_axis(br, rp, 2);
    br->any_zero = br->zero[0] | br->zero[1] | br->zero[2];
    br->exact = ex;
}

/* On each axis (lo - ohi) * inv and (hi - olo) * inv are the two plane distances: whatever
   the sign of inv, the smaller is a lower bound of the near one and the larger an upper
   bound of the far one. Min and max pick them, so no row depends on the ray's direction,
   and empty slots (lo > hi) are masked out instead. rt__box8() takes rays with a direction
   along every axis; rt__box8_zero() the others, where an axis without one is a test of the
   origin against the slab. */
#ifdef RT__AVX
/* the near and far distances of one axis's planes, for the eight boxes */
static void rt__slab8(const rt__node *n, const rt__boxray *r, int k, __m256 *near, __m256 *far)
{
    __m256 lo = _mm256_load_ps(n->box[2 * k]), hi = _mm256_load_ps(n->box[2 * k + 1]);
    __m256 inv = _mm256_set1_ps(r->inv[k]);
    __m256 a = _mm256_mul_ps(_mm256_sub_ps(lo, _mm256_set1_ps(r->ohi[k])), inv);
    __m256 b = _mm256_mul_ps(_mm256_sub_ps(hi, _mm256_set1_ps(r->olo[k])), inv);
    *near = _mm256_min_ps(a, b);
    *far = _mm256_max_ps(a, b);
}
/* The traversal waits for each node's test, so its latency counts more than its work: the
   three axes are combined two by two, not in a chain, and the far bound is compared with
   tmax apart from the widened far distance instead of after a min with it. */
static unsigned rt__box8_end(const __m256 *near, const __m256 *far, __m256 ok, float tmin, float tmax, float *tn)
{
    __m256 t0 = _mm256_max_ps(_mm256_max_ps(near[0], near[1]), _mm256_max_ps(near[2], _mm256_set1_ps(tmin)));
    __m256 t1 = _mm256_min_ps(_mm256_min_ps(far[0], far[1]), far[2]);
    __m256 f = _mm256_add_ps(_mm256_mul_ps(t1, _mm256_set1_ps(RT__WIDEN)), _mm256_set1_ps(FLT_MIN));
    ok = _mm256_and_ps(ok, _mm256_cmp_ps(t0, _mm256_set1_ps(tmax), _CMP_LE_OQ));
    _mm256_storeu_ps(tn, t0);
    return (unsigned)_mm256_movemask_ps(_mm256_and_ps(_mm256_cmp_ps(t0, f, _CMP_LE_OQ), ok));
}
static unsigned rt__box8(const rt__node *n, const rt__boxray *r, float tmin, float tmax, float *tn)
{
    __m256 near[3], far[3];
    __m256 ok = _mm256_cmp_ps(_mm256_load_ps(n->box[0]), _mm256_load_ps(n->box[1]), _CMP_LE_OQ);
    rt__slab8(n, r, 0, &near[0], &far[0]);
    rt__slab8(n, r, 1, &near[1], &far[1]);
    rt__slab8(n, r, 2, &near[2], &far[2]);
    return rt__box8_end(near, far, ok, tmin, tmax, tn);
}
static unsigned rt__box8_zero(const rt__node *n, const rt__boxray *r, float tmin, float tmax, float *tn)
{
    __m256 near[3], far[3];
    __m256 ok = _mm256_cmp_ps(_mm256_load_ps(n->box[0]), _mm256_load_ps(n->box[1]), _CMP_LE_OQ);
    int k;
    for (k = 0; k < 3; k++) {
        if (r->zero[k]) {
            __m256 lo = _mm256_load_ps(n->box[2 * k]), hi = _mm256_load_ps(n->box[2 * k + 1]);
            ok = _mm256_and_ps(ok, _mm256_and_ps(_mm256_cmp_ps(lo, _mm256_set1_ps(r->ohi[k]), _CMP_LE_OQ),
                                                 _mm256_cmp_ps(hi, _mm256_set1_ps(r->olo[k]), _CMP_GE_OQ)));
            near[k] = _mm256_set1_ps(-HUGE_VALF);   /* no bound from this axis */
            far[k] = _mm256_set1_ps(HUGE_VALF);
        } else {
            rt__slab8(n, r, k, &near[k], &far[k]);
        }
    }
    return rt__box8_end(near, far, ok, tmin, tmax, tn);
}
#elif defined(RT__SSE)
/* SSE2 (every x86-64): the same test on the two halves of a node, four children at a time.
   No operand is ever a NaN here (axes without a direction take the origin test), so the
   signalling compares raise nothing. */
static unsigned rt__box4(const rt__node *n, const rt__boxray *r, int h, int zeros, float tmin, float tmax,
                         float *tn)
{
    __m128 near[3], far[3], t0, t1, f;
    __m128 ok = _mm_cmple_ps(_mm_load_ps(n->box[0] + h), _mm_load_ps(n->box[1] + h));
    int k;
    for (k = 0; k < 3; k++) {
        __m128 lo = _mm_load_ps(n->box[2 * k] + h), hi = _mm_load_ps(n->box[2 * k + 1] + h);
        if (zeros && r->zero[k]) {
            ok = _mm_and_ps(ok, _mm_and_ps(_mm_cmple_ps(lo, _mm_set1_ps(r->ohi[k])),
                                           _mm_cmpge_ps(hi, _mm_set1_ps(r->olo[k]))));
            near[k] = _mm_set1_ps(-HUGE_VALF);
            far[k] = _mm_set1_ps(HUGE_VALF);
        } else {
            __m128 inv = _mm_set1_ps(r->inv[k]);
            __m128 a = _mm_mul_ps(_mm_sub_ps(lo, _mm_set1_ps(r->ohi[k])), inv);
            __m128 b = _mm_mul_ps(_mm_sub_ps(hi, _mm_set1_ps(r->olo[k])), inv);
            near[k] = _mm_min_ps(a, b);
            far[k] = _mm_max_ps(a, b);
        }
    }
    /* combined as rt__box8_end() does with AVX */
    t0 = _mm_max_ps(_mm_max_ps(near[0], near[1]), _mm_max_ps(near[2], _mm_set1_ps(tmin)));
    t1 = _mm_min_ps(_mm_min_ps(far[0], far[1]), far[2]);
    f = _mm_add_ps(_mm_mul_ps(t1, _mm_set1_ps(RT__WIDEN)), _mm_set1_ps(FLT_MIN));
    ok = _mm_and_ps(ok, _mm_cmple_ps(t0, _mm_set1_ps(tmax)));
    _mm_storeu_ps(tn + h, t0);
    return (unsigned)_mm_movemask_ps(_mm_and_ps(_mm_cmple_ps(t0, f), ok)) << h;
}
static unsigned rt__box8(const rt__node *n, const rt__boxray *r, float tmin, float tmax, float *tn)
{
    return rt__box4(n, r, 0, 0, tmin, tmax, tn) | rt__box4(n, r, 4, 0, tmin, tmax, tn);
}
static unsigned rt__box8_zero(const rt__node *n, const rt__boxray *r, float tmin, float tmax, float *tn)
{
    return rt__box4(n, r, 0, 1, tmin, tmax, tn) | rt__box4(n, r, 4, 1, tmin, tmax, tn);
}
#else
/* The portable test: the same operations as the SIMD one, lane by lane, so the two agree
   bit for bit (x < y ? x : y is what the SIMD min does, x > y ? x : y its max). */
#define RT__FMIN(x, y) ((x) < (y) ? (x) : (y))
#define RT__FMAX(x, y) ((x) > (y) ? (x) : (y))
static unsigned rt__box8_zero(const rt__node *n, const rt__boxray *r, float tmin, float tmax, float *tn)
{
    /* lanes innermost, as the compiler can vectorise them */
    float near[3][RT__WIDTH], far[3][RT__WIDTH];
    unsigned ok = 0, m = 0;
    int i, k;
    for (i = 0; i < RT__WIDTH; i++)
        if (n->box[0][i] <= n->box[1][i]) ok |= 1u << i;
    for (k = 0; k < 3; k++) {
        const float *lo = n->box[2 * k], *hi = n->box[2 * k + 1];
        float olo = r->olo[k], ohi = r->ohi[k], inv = r->inv[k];
        if (r->zero[k]) {
            for (i = 0; i < RT__WIDTH; i++) {
                if (!(lo[i] <= ohi && hi[i] >= olo)) ok &= ~(1u << i);
                near[k][i] = -HUGE_VALF;
                far[k][i] = HUGE_VALF;
            }
        } else {
            for (i = 0; i < RT__WIDTH; i++) {
                float a = (lo[i] - ohi) * inv, b = (hi[i] - olo) * inv;
                near[k][i] = RT__FMIN(a, b);
                far[k][i] = RT__FMAX(a, b);
            }
        }
    }
    for (i = 0; i < RT__WIDTH; i++) {
        float t0 = RT__FMAX(RT__FMAX(near[0][i], near[1][i]), RT__FMAX(near[2][i], tmin));
        float t1 = RT__FMIN(RT__FMIN(far[0][i], far[1][i]), far[2][i]);
        float f = t1 * RT__WIDEN;  /* two statements: no contraction within an expression */
        f += FLT_MIN;
        tn[i] = t0;
        if (t0 <= tmax && t0 <= f) m |= 1u << i;
    }
    return m & ok;
}
#undef RT__FMIN
#undef RT__FMAX
#define rt__box8 rt__box8_zero
#endif

/* a node's boxes one by one in rt_real, for the rays rt__box8() cannot take (double only) */
static unsigned rt__box8_exact(const rt__node *n, const rt__rayprep *rp, rt_real tmin, rt_real tmax, float *tn)
{
    unsigned m = 0;
    int i, k;
    for (i = 0; i < RT__WIDTH; i++) {
        rt__fbox b;
        rt_real t;
        for (k = 0; k < 3; k++) { b.lo[k] = n->box[2 * k][i]; b.hi[k] = n->box[2 * k + 1][i]; }
        if (rt__box_hit(rp, &b, tmin, tmax, &t)) { m |= 1u << i; tn[i] = rt__round_down(t); }
    }
    return m;
}

typedef struct rt__entry { uint32_t child, count; float t; } rt__entry;

#if defined(__GNUC__) || defined(__clang__)
#define RT__PREFETCH(p) __builtin_prefetch(p)
#else
#define RT__PREFETCH(p) ((void)(p))
#endif

#if defined(__GNUC__) || defined(__clang__)
#define rt__ctz(x) __builtin_ctz(x)
#else
static int rt__ctz(unsigned x) { int n = 0; while (!(x & 1)) { x >>= 1; n++; } return n; }
#endif

/* Tests the primitives of a leaf; 1 if one of them became the candidate. */
static int rt__hit_leaf(rt_context *ctx, rt__rayprep *rp, const rt__entry *e, rt_real tmin, rt__cand *c, int any)
{
    const rt_scene *s = ctx->scene;
    uint32_t first = e->child, n = e->count & ~(RT__LEAF_SPHERES | RT__LEAF_USERS);
    int found = 0;
    ctx->stats.prims_tested += n;
#ifndef RT_NO_USER_GEOMETRY
    if (e->count & RT__LEAF_USERS) {
        uint32_t i, ns = (uint32_t)s->nspheres;
        for (i = 0; i < n; i++) {
            uint32_t sp = s->srefs[first + i];
            int hit;
#ifndef RT_NO_SPHERES
            if (sp < ns) {
                if (rp->skip && (s->objects[s->spheres[sp].object].flags & rp->skip)) continue;
                hit = rt__hit_sphere(rp, &s->spheres[sp], tmin, c, (uint32_t)s->ntris + sp);
            } else
#endif
                hit = rt__hit_user(s, rp, &s->users[sp - ns], sp - ns, tmin, c);
            if (hit) {
                found = 1;
                if (any) return 1;
            }
        }
        return found;
    }
#endif
#ifndef RT_NO_SPHERES
    if (e->count & RT__LEAF_SPHERES) {
        uint32_t i;
        for (i = 0; i < n; i++) {
            uint32_t sp = s->srefs[first + i];
            if (rp->skip && (s->objects[s->spheres[sp].object].flags & rp->skip)) continue;
            if (rt__hit_sphere(rp, &s->spheres[sp], tmin, c, (uint32_t)s->ntris + sp)) {
                found = 1;
                if (any) return 1;
            }
        }
        return found;
    }
#endif
#ifndef RT_NO_TRIANGLES
    {
      uint32_t i;
      if (!rp->sheared) rt__shear(rp);
      for (i = first; i < first + n; i++) {
        const rt__tri *tr = &s->tris[i];
        if (rp->skip && (s->objects[tr->object].flags & rp->skip)) continue;
        if (rt__hit_tri(rp, tr, tmin, c, i)) {
            found = 1;
            if (any) return 1;
        }
      }
    }
#endif
    (void)s; (void)rp; (void)tmin; (void)c; (void)any; (void)first;
    return found;
}
#endif

/* Bounded primitives: the closest hit (any = 0) or the first one found (any = 1). Children
   are visited nearest first; an entry whose box starts beyond the closest hit so far is
   dropped when it comes off the stack. */
static int rt__hit_bounded(rt_context *ctx, rt__rayprep *rp, rt_real tmin, rt__cand *c, int any)
{
    const rt_scene *s = ctx->scene;
    int found = 0;
#ifndef RT_NO_BVH
    if (s->nnodes) {
        rt__entry stack[RT__STACK], cur;
        rt__boxray br;
        int sp = 0;
        /* the near distances of the box tests are rounded, not lower bounds: a box is dropped
           only when it starts beyond the closest hit widened as the far distances are */
        float ftmin = rt__round_down(tmin), ftmax = rt__round_up(c->t) * RT__WIDEN + FLT_MIN;
        rt__boxray_init(&br, rp);
        cur.child = 0; cur.count = 0; cur.t = ftmin;
        for (;;) {
            if (cur.count == 0) {
                const rt__node *n = &s->nodes[cur.child];
                float tn[RT__WIDTH];
                unsigned m;
                int i, k0 = sp;
                ctx->stats.nodes_visited++;
                /* the children's indices lie in the node's last cache line, whose load would
                   otherwise wait for the box test's outcome */
                RT__PREFETCH(n->child);
                if (br.exact) m = rt__box8_exact(n, rp, tmin, c->t, tn);
                else if (br.any_zero) m = rt__box8_zero(n, &br, ftmin, ftmax, tn);
                else m = rt__box8(n, &br, ftmin, ftmax, tn);
                if (m) {
                    i = rt__ctz(m);
                    cur.child = n->child[i];
                    cur.count = n->count[i];
                    cur.t = tn[i];
                    if (!(m &= m - 1)) continue;        /* one child hit: no stack */
                    /* depth <= RT__MAX_DEPTH, so the stack holds (RT__WIDTH - 1) per level */
                    RT_ASSERT(sp + RT__WIDTH <= RT__STACK);
                    stack[sp++] = cur;
                    do {
                        i = rt__ctz(m);
                        stack[sp].child = n->child[i];
                        stack[sp].count = n->count[i];
                        stack[sp].t = tn[i];
                        sp++;
                    } while (m &= m - 1);
                    /* nearest on top: insertion sort of the few just pushed, farthest first */
                    if (!any)
                        for (i = k0 + 1; i < sp; i++) {
                            rt__entry e = stack[i];
                            int j = i;
                            while (j > k0 && stack[j - 1].t < e.t) { stack[j] = stack[j - 1]; j--; }
                            stack[j] = e;
                        }
                    cur = stack[--sp];
                    continue;
                }
            } else if (rt__hit_leaf(ctx, rp, &cur, tmin, c, any)) {
                found = 1;
                if (any) return 1;
                ftmax = rt__round_up(c->t) * RT__WIDEN + FLT_MIN;
            }
            do {
                if (sp == 0) return found;
                cur = stack[--sp];
            } while (cur.t > ftmax);
        }
    }
#endif
    {
        uint32_t i, n = (uint32_t)(s->ntris + s->nspheres + RT__NUSERS(s));
#ifndef RT_NO_TRIANGLES
        if (s->ntris && !rp->sheared) rt__shear(rp);
#endif
        for (i = 0; i < n; i++) {
#if !defined(RT_NO_USER_GEOMETRY) && !defined(RT_NO_BVH)
            /* a user primitive's own test may be costly (a poly, a CSG): its box first, as
               the BVH's leaves have it, rounded outward to float as there */
            if (i >= s->ntris + s->nspheres) {
                rt_real tn;
                if (!rt__box_hit(rp, &s->users[i - s->ntris - s->nspheres].fb, tmin, c->t, &tn)) continue;
            }
#endif
            ctx->stats.prims_tested++;
            if (rt__hit_ref(s, rp, i, tmin, c)) {
                found = 1;
                if (any) return 1;
            }
        }
    }
    return found;
}

#define RT__PLANE 0x80000000u      /* a candidate ref that names a plane */

#ifndef RT_NO_PLANES
static int rt__hit_planes(rt_context *ctx, const rt__rayprep *rp, rt_real tmin, rt__cand *c, int any)
{
    const rt_scene *s = ctx->scene;
    size_t i;
    int found = 0;
    for (i = 0; i < s->nplanes; i++) {
        const rt__plane *p = &s->planes[i];
        rt_real nd = rt__dot(p->n, rp->d), t;
        if (rp->skip && (s->objects[p->object].flags & rp->skip)) continue;
        ctx->stats.prims_tested++;
        if (nd == 0) continue;
        t = (p->d - rt__dot(p->n, rp->o)) / nd;
        if (!(t > tmin) || !rt__closer(t, (uint64_t)(uint32_t)p->object << 32, c)) continue;
        /* a hit point beyond the range of rt_real (an extreme origin or direction) is none */
        if (!(t * rt__maxabs(rp->d) + rt__maxabs(rp->o) <= RT__HUGE)) continue;
        c->t = t; c->ref = RT__PLANE | (uint32_t)i;
        c->key = (uint64_t)(uint32_t)p->object << 32;
        found = 1;
        if (any) return 1;
    }
    return found;
}
#endif

static int rt__find(rt_context *ctx, const rt_ray *ray, unsigned skip, int any, rt__cand *c)
{
    rt__rayprep rp;
    int found = 0;
    if (!rt__prepare(&rp, ray, skip)) return 0;
    rp.tangent = (rt_real)ctx->scene->settings.sphere_tangent_tolerance;
    c->t = ray->tmax;
    c->b1 = c->b2 = 0;
    c->ref = 0;
    c->key = 0;                    /* so that nothing at t = tmax itself wins a tie */
#ifndef RT_NO_PLANES
    found = rt__hit_planes(ctx, &rp, ray->tmin, c, any);
    if (found && any) return 1;
#endif
    if (any && ctx->rt__occluder[ctx->rt__light & 7]) {
        uint32_t ref = ctx->rt__occluder[ctx->rt__light & 7] - 1;
#ifndef RT_NO_TRIANGLES
        if (ref < ctx->scene->ntris && !rp.sheared) rt__shear(&rp);
#endif
        if (rt__hit_ref(ctx->scene, &rp, ref, ray->tmin, c)) return 1;
    }
#ifndef RT_NO_USER_GEOMETRY
    if (ctx->scene->nuinf) {
        const rt_scene *s = ctx->scene;
        size_t i;
        for (i = 0; i < s->nuinf; i++) {
            ctx->stats.prims_tested++;
            if (rt__hit_user(s, &rp, &s->uinf[i], (uint32_t)(s->nusers + i), ray->tmin, c)) {
                found = 1;
                if (any) return 1;
            }
        }
    }
#endif
    if (rt__hit_bounded(ctx, &rp, ray->tmin, c, any)) {
        found = 1;
        if (any) {
            const rt_scene *s = ctx->scene;
            uint32_t ref = c->ref;
#ifndef RT_NO_USER_GEOMETRY
            if (ref & RT__UREF) ref = (uint32_t)(s->ntris + s->nspheres + (ref & ~RT__UREF) - s->nplanes);
#endif
            (void)s;
            ctx->rt__occluder[ctx->rt__light & 7] = ref + 1;
        }
    }
    return found;
}

/* Turns the closest candidate into a hit: the point is recomputed from the primitive itself,
   never as o + t*d, and perr bounds its rounding error for rt_offset_origin(). */
static void rt__finish_geom(const rt_scene *s, const rt_ray *ray, const rt__cand *c, rt_hit *h)
{
    rt_real g = rt__gamma(8);
    memset(h, 0, sizeof *h);
    h->t = c->t;
#ifndef RT_NO_USER_GEOMETRY
    if ((c->ref & RT__UREF) && (c->ref & ~RT__UREF) >= s->nplanes) {
        uint32_t i = (uint32_t)((c->ref & ~RT__UREF) - s->nplanes);
        const rt__user *u = i < s->nusers ? &s->users[i] : &s->uinf[i - s->nusers];
        h->p = c->uh.p;
        h->perr = c->uh.perr > 0 ? c->uh.perr : rt_user_default_perr(ray, &c->uh);
        h->ng = h->n = rt__norm(rt__mul(c->uh.n, 1 / rt__maxabs(c->uh.n)));
        h->object = u->object;
        h->material = s->objects[u->object].material;
        h->prim = c->uh.prim;
        if (u->d.part) {
            int m = h->material;
            unsigned f = s->objects[u->object].flags;
            u->d.part(u->d.user, c->uh.prim, &m, &f);
            if (m >= 0 && (size_t)m < s->nmaterials) h->material = m;
        }
        return;
    }
#endif
#ifndef RT_NO_PLANES
    if (c->ref & RT__PLANE) {
        const rt__plane *pl = &s->planes[c->ref & ~RT__PLANE];
        rt_vec3 td = rt__mul(ray->dir, c->t), p = rt__add(ray->org, td);
        if (s->settings.plane_points_on_ray) {
            /* off the plane by the rounding of t, of t d and of the sum */
            h->perr = g * (rt__fabs(ray->org.x) + rt__fabs(ray->org.y) + rt__fabs(ray->org.z) +
                           rt__fabs(td.x) + rt__fabs(td.y) + rt__fabs(td.z) + rt__fabs(pl->d));
        } else {
            p = rt__sub(p, rt__mul(pl->n, rt__dot(pl->n, p) - pl->d)); /* back onto the plane */
            h->perr = g * (rt__fabs(p.x) + rt__fabs(p.y) + rt__fabs(p.z) + rt__fabs(pl->d));
        }
        h->p = p;
        h->ng = h->n = pl->n;
        h->object = pl->object;
        h->material = s->objects[pl->object].material;
        return;
    }
#endif
#ifndef RT_NO_TRIANGLES
    if (c->ref < s->ntris) {
        const rt__tri *tr = &s->tris[c->ref];
        const rt__object *o = &s->objects[tr->object];
        rt_real b0 = 1 - c->b1 - c->b2;
        rt_vec3 v0 = rt__tri_vertex(tr, 0), v1 = rt__tri_vertex(tr, 1), v2 = rt__tri_vertex(tr, 2);
        rt_vec3 p0 = rt__mul(v0, b0), p1 = rt__mul(v1, c->b1), p2 = rt__mul(v2, c->b2);
        h->p = rt__add(rt__add(p0, p1), p2);
        h->perr = g * (rt__maxabs(p0) + rt__maxabs(p1) + rt__maxabs(p2));
        /* POV-Ray's orientation: (p3 - p1) x (p2 - p1), scaled to a largest component of 1
           first: for a sliver or a huge triangle its squared length would underflow to 0 or
           overflow to inf, and the normal would not come out of unit length */
        {
            rt_vec3 nc = rt__cross(rt__sub(v2, v0), rt__sub(v1, v0));
            rt_real m = rt__maxabs(nc);
            h->ng = rt__norm(rt_vec(nc.x / m, nc.y / m, nc.z / m));
        }
        h->n = h->ng;
        if (o->normals) {
            const uint32_t *ix = o->indices + 3 * (size_t)tr->prim;
            rt_vec3 n = rt__add(rt__add(rt__mul(o->normals[ix[0]], b0), rt__mul(o->normals[ix[1]], c->b1)),
                                rt__mul(o->normals[ix[2]], c->b2));
            if (rt__dot(n, n) > 0) h->n = rt__norm(n);
        }
        h->object = tr->object;
        h->material = o->material;
        h->prim = tr->prim;
        h->u = c->b1; h->v = c->b2;
        return;
    }
#endif
#ifndef RT_NO_SPHERES
    {
        const rt__sphere *sp = &s->spheres[c->ref - s->ntris];
        /* the hit relative to the centre, (o - c) + t d, not (o + t d) - c: for a sphere small
           against its distance from the origin, o + t d would round by a good part of its
           radius, and the normal with it */
        rt_vec3 r = rt__add(rt__sub(ray->org, sp->c), rt__mul(ray->dir, c->t)), p = rt__add(sp->c, r);
        rt_real len = rt__len(r);
        /* back onto the surface: across it, what is left is the rounding of the scaled radius
           (a few ulps of r) and of the sum with the centre (half an ulp of p); a slide along
           the surface moves nothing across it */
        if (len > 0) p = rt__add(sp->c, rt__mul(r, sp->r / len));
        h->p = p;
        h->perr = g * sp->r + rt__gamma(2) * rt__maxabs(p);
        h->ng = h->n = len > 0 ? rt__mul(r, 1 / len) : rt_vec(0, 0, 1);
        h->object = sp->object;
        h->material = s->objects[sp->object].material;
    }
#endif
    (void)s; (void)ray; (void)g;
}

static void rt__finish_hit(const rt_scene *s, const rt_ray *ray, const rt__cand *c, rt_hit *h)
{
    rt__finish_geom(s, ray, c, h);
#ifndef RT_NO_INSIDE_MATERIAL
    if (s->insides) {
        int in = s->materials[h->material].inside;
        if (in && rt__dot(h->n, ray->dir) > 0) h->material = in - 1;
    }
#endif
}

static int rt__intersect(rt_context *ctx, const rt_ray *ray, unsigned skip, rt_hit *hit)
{
    rt__cand c;
#if defined(RT_NO_TRIANGLES) && defined(RT_NO_SPHERES) && defined(RT_NO_PLANES)
    memset(hit, 0, sizeof *hit);   /* nothing can be hit; says so to the compiler's flow analysis */
#endif
    if (!rt__find(ctx, ray, skip, 0, &c)) return 0;
    rt__finish_hit(ctx->scene, ray, &c, hit);
    return 1;
}

RTDEF int rt_intersect(rt_context *ctx, const rt_ray *ray, rt_hit *hit)
{
    return rt__intersect(ctx, ray, 0, hit);
}

RTDEF int rt_occluded(rt_context *ctx, const rt_ray *ray)
{
    rt__cand c;
    ctx->stats.rays[RT_RAY_SHADOW]++;
    return rt__find(ctx, ray, RT_OBJECT_NO_SHADOW, 1, &c);
}

/* ---- packets ----
   A packet walks the BVH as one: each node's boxes are tested for every ray still in the
   entry's mask, with the single-ray box test, and a child is pushed with the rays that met
   it. So every ray tests every primitive the single-ray walk would test and maybe a few
   more; as the closest hit is the least (t, key) of the primitives tested, whatever their
   order, the answers are the same. Before the rays' own tests, the bundle's: interval bounds
   of the rays' origins and inverse directions give, through the same rounded operations
   (monotone in each operand, so the bounds hold after rounding too), a near distance no ray
   goes below and a far one no ray goes above; a box missed so is missed by every ray. */
#if defined(__GNUC__) || defined(__clang__)
#define rt__ctz64(x) __builtin_ctzll(x)
#else
static int rt__ctz64(uint64_t x) { int n = 0; while (!(x & 1)) { x >>= 1; n++; } return n; }
#endif

#if !defined(RT_NO_BVH) && !defined(RT_NO_TRIANGLES)
typedef struct rt__pentry { uint32_t child, count; float t; uint64_t mask; } rt__pentry;
typedef struct rt__bundle { float olo[3], ohi[3], ilo[3], ihi[3], tmin; int on; } rt__bundle;

/* the children of node n that some ray of the bundle may meet before tmax */
static unsigned rt__bundle_box8(const rt__node *n, const rt__bundle *b, float tmax)
{
    float t0[RT__WIDTH], t1[RT__WIDTH];
    unsigned m = 0;
    int i, k;
    for (i = 0; i < RT__WIDTH; i++) { t0[i] = b->tmin; t1[i] = HUGE_VALF; }
    for (k = 0; k < 3; k++) {
        const float *lo = n->box[2 * k], *hi = n->box[2 * k + 1];
        float olo = b->olo[k], ohi = b->ohi[k], ilo = b->ilo[k], ihi = b->ihi[k];
        for (i = 0; i < RT__WIDTH; i++) {
            /* a ray's (lo - ohi) inv and (hi - olo) inv lie between these corners */
            float a1 = lo[i] - ohi, a2 = lo[i] - olo, b1 = hi[i] - ohi, b2 = hi[i] - olo;
            float p0 = a1 * ilo, p1 = a1 * ihi, p2 = a2 * ilo, p3 = a2 * ihi;
            float q0 = b1 * ilo, q1 = b1 * ihi, q2 = b2 * ilo, q3 = b2 * ihi;
            float lmin = p0 < p1 ? p0 : p1, lmax = p0 > p1 ? p0 : p1;
            float hmin = q0 < q1 ? q0 : q1, hmax = q0 > q1 ? q0 : q1;
            lmin = p2 < lmin ? p2 : lmin; lmin = p3 < lmin ? p3 : lmin;
            lmax = p2 > lmax ? p2 : lmax; lmax = p3 > lmax ? p3 : lmax;
            hmin = q2 < hmin ? q2 : hmin; hmin = q3 < hmin ? q3 : hmin;
            hmax = q2 > hmax ? q2 : hmax; hmax = q3 > hmax ? q3 : hmax;
            lmin = lmin < hmin ? lmin : hmin;        /* below every ray's near distance */
            lmax = lmax > hmax ? lmax : hmax;        /* above every ray's far distance */
            t0[i] = lmin > t0[i] ? lmin : t0[i];
            t1[i] = lmax < t1[i] ? lmax : t1[i];
        }
    }
    for (i = 0; i < RT__WIDTH; i++) {
        float f = t1[i] * RT__WIDEN;  /* as the single-ray test: two roundings */
        f += FLT_MIN;
        if (n->box[0][i] <= n->box[1][i] && t0[i] <= tmax && t0[i] <= f) m |= 1u << i;
    }
    return m;
}

/* The bounded primitives for the rays of `live` (prepared, with boxray br; no user geometry
   in the scene). Returns the rays that found a hit (any: that were occluded). */
static uint64_t rt__hit_bounded_packet(rt_context *ctx, rt__rayprep *rp, const rt__boxray *br,
                                       const rt_ray *rays, rt__cand *c, uint64_t live, int any)
{
    const rt_scene *s = ctx->scene;
    rt__pentry stack[RT__STACK], cur;
    float ftmin[RT_PACKET_MAX], ftmax[RT_PACKET_MAX];
    rt__bundle b;
    uint64_t found = 0, m;
    int sp = 0, i, k;
    b.on = 1;
    b.tmin = HUGE_VALF;
    for (k = 0; k < 3; k++) { b.olo[k] = b.ilo[k] = HUGE_VALF; b.ohi[k] = b.ihi[k] = -HUGE_VALF; }
    for (m = live; m; m &= m - 1) {
        i = rt__ctz64(m);
        ftmin[i] = rt__round_down(rays[i].tmin);
        ftmax[i] = rt__round_up(c[i].t) * RT__WIDEN + FLT_MIN;
        if (br[i].any_zero) b.on = 0;      /* an infinite 1/d has no useful interval */
        b.tmin = ftmin[i] < b.tmin ? ftmin[i] : b.tmin;
        for (k = 0; k < 3; k++) {
            b.olo[k] = br[i].olo[k] < b.olo[k] ? br[i].olo[k] : b.olo[k];
            b.ohi[k] = br[i].ohi[k] > b.ohi[k] ? br[i].ohi[k] : b.ohi[k];
            b.ilo[k] = br[i].inv[k] < b.ilo[k] ? br[i].inv[k] : b.ilo[k];
            b.ihi[k] = br[i].inv[k] > b.ihi[k] ? br[i].inv[k] : b.ihi[k];
        }
    }
    cur.child = 0; cur.count = 0; cur.t = b.tmin; cur.mask = live;
    for (;;) {
        if (cur.count == 0) {
            const rt__node *n = &s->nodes[cur.child];
            uint64_t cm[RT__WIDTH] = {0};
            float ct[RT__WIDTH], tn[RT__WIDTH], tmax = -HUGE_VALF;
            unsigned bm = (1u << RT__WIDTH) - 1, hit = 0;
            int k0 = sp;
            ctx->stats.nodes_visited++;
            for (m = cur.mask; m; m &= m - 1) {
                i = rt__ctz64(m);
                tmax = ftmax[i] > tmax ? ftmax[i] : tmax;
            }
            if (b.on) bm = rt__bundle_box8(n, &b, tmax);
            if (bm) {
                for (k = 0; k < RT__WIDTH; k++) ct[k] = HUGE_VALF;
                for (m = cur.mask; m; m &= m - 1) {
                    unsigned h;
                    i = rt__ctz64(m);
                    h = (br[i].any_zero ? rt__box8_zero(n, &br[i], ftmin[i], ftmax[i], tn)
                                        : rt__box8(n, &br[i], ftmin[i], ftmax[i], tn)) & bm;
                    hit |= h;
                    for (; h; h &= h - 1) {
                        k = rt__ctz(h);
                        cm[k] |= (uint64_t)1 << i;
                        ct[k] = tn[k] < ct[k] ? tn[k] : ct[k];
                    }
                }
            }
            /* the children met, nearest (by the nearest ray) on top */
            for (; hit; hit &= hit - 1) {
                k = rt__ctz(hit);
                stack[sp].child = n->child[k];
                stack[sp].count = n->count[k];
                stack[sp].t = ct[k];
                stack[sp].mask = cm[k];
                if (!any) {
                    rt__pentry e = stack[sp];
                    int j = sp;
                    while (j > k0 && stack[j - 1].t < e.t) { stack[j] = stack[j - 1]; j--; }
                    stack[j] = e;
                }
                sp++;
            }
        } else {
            rt__entry e;
            e.child = cur.child; e.count = cur.count; e.t = cur.t;
            for (m = cur.mask; m; m &= m - 1) {
                i = rt__ctz64(m);
                if (rt__hit_leaf(ctx, &rp[i], &e, rays[i].tmin, &c[i], any)) {
                    found |= (uint64_t)1 << i;
                    if (any) live &= ~((uint64_t)1 << i);
                    else ftmax[i] = rt__round_up(c[i].t) * RT__WIDEN + FLT_MIN;
                }
            }
            if (!live) return found;
        }
        /* next entry, with the rays that are still looking and may reach its box */
        for (;;) {
            if (sp == 0) return found;
            cur = stack[--sp];
            cur.mask &= live;
            for (m = cur.mask; m; m &= m - 1) {
                i = rt__ctz64(m);
                if (cur.t > ftmax[i]) cur.mask &= ~((uint64_t)1 << i);
            }
            if (cur.mask) break;
        }
    }
}
#endif

/* rt__find() for a packet: the planes and the shadow cache ray by ray as there, then the BVH
   for the packet; rays it cannot take (user geometry in the scene, a direction tested in
   rt_real) go through rt__find() itself. */
static uint64_t rt__find_packet(rt_context *ctx, const rt_ray *rays, int n, unsigned skip, int any, rt__cand *c)
{
    uint64_t found = 0;
    int i;
#if !defined(RT_NO_BVH) && !defined(RT_NO_TRIANGLES)
    const rt_scene *s = ctx->scene;
    rt__rayprep rp[RT_PACKET_MAX];
    rt__boxray br[RT_PACKET_MAX];
    uint64_t live = 0, got;
    if (s->nnodes && !RT__NUSERS(s) && !RT__NUINF(s)) {
        for (i = 0; i < n; i++) {
            uint64_t bit = (uint64_t)1 << i;
            if (!rt__prepare(&rp[i], &rays[i], skip)) continue;
            rt__boxray_init(&br[i], &rp[i]);
            if (br[i].exact) {
                if (rt__find(ctx, &rays[i], skip, any, &c[i])) found |= bit;
                continue;
            }
            rp[i].tangent = (rt_real)s->settings.sphere_tangent_tolerance;
            c[i].t = rays[i].tmax;
            c[i].b1 = c[i].b2 = 0;
            c[i].ref = 0;
            c[i].key = 0;
#ifndef RT_NO_PLANES
            if (rt__hit_planes(ctx, &rp[i], rays[i].tmin, &c[i], any)) {
                found |= bit;
                if (any) continue;
            }
#endif
            if (any && ctx->rt__occluder[ctx->rt__light & 7]) {
                uint32_t ref = ctx->rt__occluder[ctx->rt__light & 7] - 1;
                if (ref < s->ntris && !rp[i].sheared) rt__shear(&rp[i]);
                if (rt__hit_ref(s, &rp[i], ref, rays[i].tmin, &c[i])) { found |= bit; continue; }
            }
            live |= bit;
        }
        got = live ? rt__hit_bounded_packet(ctx, rp, br, rays, c, live, any) : 0;
        /* the shadow cache as the single calls leave it: the last occluder the BVH found */
        if (any && got) {
            for (i = n - 1; !(got >> i & 1); i--) {}
            ctx->rt__occluder[ctx->rt__light & 7] = c[i].ref + 1;
        }
        return found | got;
    }
#endif
    for (i = 0; i < n; i++)
        if (rt__find(ctx, &rays[i], skip, any, &c[i])) found |= (uint64_t)1 << i;
    return found;
}

RTDEF uint64_t rt_intersect_packet(rt_context *ctx, const rt_ray *rays, int n, rt_hit *hits)
{
    rt__cand c[RT_PACKET_MAX];
    uint64_t found, m;
    RT_ASSERT(n >= 0 && n <= RT_PACKET_MAX);
    found = rt__find_packet(ctx, rays, n, 0, 0, c);
    for (m = found; m; m &= m - 1) {
        int i = rt__ctz64(m);
        rt__finish_hit(ctx->scene, &rays[i], &c[i], &hits[i]);
    }
    return found;
}

RTDEF uint64_t rt_occluded_packet(rt_context *ctx, const rt_ray *rays, int n)
{
    rt__cand c[RT_PACKET_MAX];
    RT_ASSERT(n >= 0 && n <= RT_PACKET_MAX);
    ctx->stats.rays[RT_RAY_SHADOW] += (uint64_t)n;
    return rt__find_packet(ctx, rays, n, RT_OBJECT_NO_SHADOW, 1, c);
}

RTDEF rt_vec3 rt_offset_origin(const rt_hit *hit, rt_vec3 dir)
{
    rt_vec3 n = hit->ng, p = hit->p;
    /* the error box of p, projected on the normal, plus the rounding of the sum itself */
    rt_real d = (hit->perr + 2 * RT__EPS * rt__maxabs(p)) *
                (rt__fabs(n.x) + rt__fabs(n.y) + rt__fabs(n.z));
    if (rt__dot(n, dir) < 0) d = -d;
    return rt__add(p, rt__mul(n, d));
}

/* ---- camera ---- */
#define RT__PI 3.14159265358979323846

RTDEF rt_result rt_camera_init(rt_camera *cam, const rt_camera_desc *desc)
{
    rt_camera_desc dd;
    rt_vec3 zero = rt_vec(0, 0, 0), look;
    int has_angle, has_up, has_right;
    if (!cam || !desc) return RT_ERROR_INVALID_ARGUMENT;
    if ((unsigned)desc->type > (unsigned)RT_CAMERA_CYLINDER_4) return RT_ERROR_INVALID_ARGUMENT;
    dd = *desc;
    has_angle = dd.angle != 0;
    has_up = rt__dot(dd.up, dd.up) != 0;
    has_right = rt__dot(dd.right, dd.right) != 0;
    if (!rt__finite3(dd.location) || !rt__finite3(dd.direction) || !rt__finite3(dd.up) ||
        !rt__finite3(dd.right) || !rt__finite3(dd.sky) || !rt__finite3(dd.look_at) ||
        !rt__finite((rt_real)dd.angle) || !rt__finite((rt_real)dd.angle_v))
        return RT_ERROR_INVALID_ARGUMENT;
    if (rt__dot(dd.direction, dd.direction) == 0) dd.direction = rt_vec(0, 0, 1);
    if (!has_up) dd.up = rt_vec(0, 1, 0);
    if (!has_right) dd.right = rt_vec((rt_real)1.33, 0, 0);
    if (rt__dot(dd.sky, dd.sky) == 0) dd.sky = rt_vec(0, 1, 0);
    look = dd.has_look_at ? dd.look_at : rt_vec(0, 0, 1);
    memset(cam, 0, sizeof *cam);
    cam->type = dd.type;
    cam->angle = has_angle ? dd.angle : 90;
    cam->angle_v = dd.angle_v;
    if (dd.type == RT_CAMERA_SPHERICAL) {
        if (!has_angle) { cam->angle = 360; cam->angle_v = 180; }
        else if (dd.angle_v == 0) cam->angle_v = dd.angle / 2;
    }
    if (has_angle && (dd.type == RT_CAMERA_PERSPECTIVE || dd.type == RT_CAMERA_ORTHOGRAPHIC)) {
        /* POV-Ray: the angle is the horizontal field across `right` */
        if (!(dd.angle > 0 && dd.angle < 180)) return RT_ERROR_INVALID_ARGUMENT;
        dd.direction = rt__mul(rt__norm(dd.direction),
                               rt__len(dd.right) / (rt_real)(2 * tan(dd.angle * RT__PI / 360)));
    }
    if (dd.has_look_at) {
        rt_real d0 = rt__len(dd.direction), u0 = rt__len(dd.up), r0 = rt__len(dd.right);
        /* POV-Ray mirrors unless up x direction points along right (a zero product too) */
        rt_real h = rt__dot(rt__cross(dd.up, dd.direction), dd.right);
        rt_vec3 dn = rt__sub(dd.look_at, dd.location), rn;
        if (rt__dot(dn, dn) == 0) return RT_ERROR_INVALID_ARGUMENT;
        dn = rt__norm(dn);
        rn = rt__cross(dd.sky, dn);
        if (rt__len(rn) > (rt_real)1e-10) {
            rn = rt__norm(rn);
            dd.direction = rt__mul(dn, d0);
            dd.up = rt__mul(rt__cross(dn, rn), u0);
            dd.right = rt__mul(rn, h <= 0 ? -r0 : r0);
        } else {
            /* sky along the view: POV-Ray keeps the old right (and warns) */
            dd.direction = rt__mul(dn, d0);
            dd.up = rt__mul(rt__norm(rt__cross(dn, dd.right)), h <= 0 ? -u0 : u0);
        }
    }
    if (dd.type == RT_CAMERA_ORTHOGRAPHIC && ((!has_up && !has_right) || has_angle)) {
        rt_real k = rt__len(rt__sub(look, dd.location)) / rt__len(dd.direction);
        if (k > 0) { dd.right = rt__mul(dd.right, k); dd.up = rt__mul(dd.up, k); }
    }
    if (rt__len(rt__cross(dd.up, dd.right)) == 0 && dd.type != RT_CAMERA_PERSPECTIVE)
        return RT_ERROR_INVALID_ARGUMENT;
    cam->location = dd.location;
    cam->direction = dd.direction;
    cam->up = dd.up;
    cam->right = dd.right;
    (void)zero;
    return RT_OK;
}

/* Rodrigues' rotation of p about the unit axis a by angle th (radians). */
static rt_vec3 rt__rotate(rt_vec3 p, rt_vec3 a, double th)
{
    rt_real c = (rt_real)cos(th), s = (rt_real)sin(th);
    return rt__add(rt__add(rt__mul(p, c), rt__mul(rt__cross(a, p), s)), rt__mul(a, rt__dot(a, p) * (1 - c)));
}

RTDEF int rt_camera_ray(const rt_camera *cam, double x, double y, int width, int height, rt_ray *ray)
{
    double u = x / width - 0.5, v = (height - y) / height - 0.5;  /* POV-Ray's screen coordinates */
    double xf = 2 * x / width - 1, yf = 1 - 2 * y / height; /* fisheye-type coordinates */
    double a = cam->angle * RT__PI / 180;
    /* where a camera normal is evaluated: POV-Ray's two screen variables as each camera
       type leaves them (angles for the angular types) */
    double pu = u, pv = v;
    rt_vec3 o = cam->location, d, R = o, U = o, D = o;
    rt_real lr = 0, lu = 0;
    /* the frame's lengths and unit vectors: for the cameras that are not a plane's */
    if (cam->type != RT_CAMERA_PERSPECTIVE && cam->type != RT_CAMERA_ORTHOGRAPHIC) {
        lr = rt__len(cam->right); lu = rt__len(cam->up);
        R = rt__norm(cam->right); U = rt__norm(cam->up); D = rt__norm(cam->direction);
    }
    switch (cam->type) {
    case RT_CAMERA_PERSPECTIVE:
        d = rt__add(rt__add(cam->direction, rt__mul(cam->right, (rt_real)u)), rt__mul(cam->up, (rt_real)v));
        break;
    case RT_CAMERA_ORTHOGRAPHIC:
        d = cam->direction;
        o = rt__add(o, rt__add(rt__mul(cam->right, (rt_real)u), rt__mul(cam->up, (rt_real)v)));
        break;
    case RT_CAMERA_FISHEYE:
    case RT_CAMERA_OMNIMAX: {
        double rho, phi, th;
        if (cam->type == RT_CAMERA_FISHEYE) {
            xf *= lr; yf *= lu;
        } else {       /* omnimax corrects only for the aspect ratio */
            double A = lr / lu;
            if (A > 1) {
                if (A > 1.283458) { xf *= A / 1.283458; yf = (yf - 1) / 1.283458 + 1; }
                else yf = (yf - 1) / A + 1;
            } else yf /= A;
        }
        rho = sqrt(xf * xf + yf * yf);
        if (rho > 1) return 0;
        phi = rho == 0 ? 0 : (xf >= 0 ? asin(yf / rho) : RT__PI - asin(yf / rho));
        th = cam->type == RT_CAMERA_FISHEYE ? rho * a / 2
                                            : 1.411269 * rho - 0.09439 * pow(rho, 3) + 0.25674 * pow(rho, 5);
        if (cam->type == RT_CAMERA_OMNIMAX && sin(phi) * sin(th) < -cos(th)) return 0;
        d = rt__add(rt__add(rt__mul(R, (rt_real)(cos(phi) * sin(th))), rt__mul(U, (rt_real)(sin(phi) * sin(th)))),
                    rt__mul(D, (rt_real)cos(th)));
        pu = phi; pv = th;
        break;
    }
    case RT_CAMERA_ULTRA_WIDE_ANGLE: {
        double xa = u * a, ya = v * a * (lu / lr);
        d = rt__add(rt__add(rt__mul(R, (rt_real)sin(xa)), rt__mul(U, (rt_real)sin(ya))),
                    rt__mul(D, (rt_real)(cos(xa) * cos(ya))));
        pu = xa; pv = ya;
        break;
    }
    case RT_CAMERA_PANORAMIC: {
        double al = (1 - x / width) * RT__PI, be = (RT__PI / 2) * (1 - 2 * y / height), tb;
        tb = fabs(RT__PI / 2 - fabs(be)) < 1e-10 ? (be < 0 ? -2e10 : 2e10) : tan(be);
        pu = al; pv = be;
        d = rt__add(rt__add(rt__mul(cam->right, (rt_real)cos(al)), rt__mul(cam->up, (rt_real)tb)),
                    rt__mul(cam->direction, (rt_real)sin(al)));
        break;
    }
    case RT_CAMERA_SPHERICAL: {
        double lam = u * cam->angle * RT__PI / 180, mu = v * cam->angle_v * RT__PI / 180;
        d = rt__rotate(rt__rotate(cam->direction, R, -mu), U, lam);
        pu = lam; pv = mu;
        break;
    }
    case RT_CAMERA_CYLINDER_1:
    case RT_CAMERA_CYLINDER_3: {
        double xa = u * a;
        d = rt__add(rt__mul(R, (rt_real)sin(xa)), rt__mul(D, (rt_real)cos(xa)));
        pu = xa; pv = v * lu;
        if (cam->type == RT_CAMERA_CYLINDER_1) d = rt__add(d, rt__mul(U, (rt_real)(v * lu)));
        else o = rt__add(o, rt__mul(U, (rt_real)(v * lu)));
        break;
    }
    case RT_CAMERA_CYLINDER_2:
    case RT_CAMERA_CYLINDER_4: {
        double ya = v * a;
        d = rt__add(rt__mul(U, (rt_real)sin(ya)), rt__mul(D, (rt_real)cos(ya)));
        pv = ya; pu = u * lr;
        if (cam->type == RT_CAMERA_CYLINDER_2) d = rt__add(d, rt__mul(R, (rt_real)(u * lr)));
        else o = rt__add(o, rt__mul(R, (rt_real)(u * lr)));
        break;
    }
    default:
        return 0;
    }
    ray->org = o;
    ray->dir = rt__norm(d);
    if (cam->normal.program)
        ray->dir = rt__norm(cam->normal.program(rt_vec((rt_real)pu, (rt_real)pv, 0), NULL, ray->dir, cam->normal.user));
    ray->tmin = 0;
    ray->tmax = RT__HUGE;
    return rt__finite3(ray->dir) && rt__dot(ray->dir, ray->dir) > 0;
}

/* ---- pigments ---- */
RTDEF rt_rgbft rt_pigment_eval(const rt_pigment *p, rt_vec3 q)
{
    if (p->program) return p->program(q, NULL, p->user);
    if (p->type == RT_PIGMENT_CHECKER) {
        rt_vec3 s = p->scale;
        double sum;
        long k;
        q = rt__sub(q, p->translate);
        q = rt_vec(q.x / (s.x != 0 ? s.x : 1), q.y / (s.y != 0 ? s.y : 1), q.z / (s.z != 0 ? s.z : 1));
        /* POV-Ray's tolerance (measured): a point a hair below an integer counts as on it, so
           a floor at y = 0 does not flicker between two cells */
        sum = floor((double)q.x + 1e-10) + floor((double)q.y + 1e-10) + floor((double)q.z + 1e-10);
        if (!(fabs(sum) < 4e18)) return p->color[0];
        k = (long)fmod(sum, 2.0);
        return p->color[k != 0];
    }
    return p->color[0];
}

/* The pigment at a hit: a program sees the hit too. */
static rt_rgbft rt__pigment_at(const rt_pigment *p, const rt_hit *hit)
{
    if (p->program) return p->program(hit->p, hit, p->user);
    return rt_pigment_eval(p, hit->p);
}

/* ---- tracing ---- */
static const rt_color rt__black = {0, 0, 0};

static void rt__record(rt_context *ctx, rt_ray_type type, int depth, const rt_ray *ray, const rt_hit *hit,
                       const rt_path *path, rt_color color)
{
    rt_ray_record rec;
    rec.type = type; rec.depth = depth; rec.ray = ray; rec.hit = hit; rec.path = path; rec.color = color;
    ctx->programs.record(ctx, &rec, ctx->programs.user);
}

/* A see-through ray (ior 1) that the default shading hands back to rt_trace() instead of
   tracing it itself: such rays cost no trace level, so a recursion per surface would let a
   stack of thin panes exhaust the call stack. */
typedef struct rt__cont {
    int pending;
    rt_ray ray;
    rt_path path;
    rt_color filter;               /* what the surface passes of the light behind it */
} rt__cont;

struct rt__lit;
static rt_color rt__shade(rt_context *ctx, const rt_ray *ray, const rt_hit *hit, const rt_path *path,
                          rt__cont *cont, const rt_vec3 *pig_at, struct rt__lit *lit, rt_vec3 *pn);

/* POV-Ray's rainbows over a segment of length w (2e10 for a miss) along dir: what they add
   (C = add + *through C, the mean of what each rainbow over the ray makes of C; see
   rt_scene_add_rainbow) */
static rt_color rt__rainbows(const rt_scene *s, rt_vec3 dir, double w, rt_color *through)
{
    const double deg = 180 / RT__PI;
    double sum[3] = {0, 0, 0}, pass[3] = {0, 0, 0}, l = rt__len(dir), d[3];
    int n = 0, ch;
    size_t i;
    *through = rt_rgb(1, 1, 1);
    if (!(l > 0) || !rt__finite((rt_real)l)) return rt__black;
    d[0] = dir.x / l; d[1] = dir.y / l; d[2] = dir.z / l;
    for (i = 0; i < s->nrainbows; i++) {
        const rt__rainbow *R = &s->rainbows[i];
        const rt_rainbow *r = &R->r;
        double x = d[0] * R->right.x + d[1] * R->right.y + d[2] * R->right.z;
        double y = d[0] * r->up.x + d[1] * r->up.y + d[2] * r->up.z;
        double cd = d[0] * r->direction.x + d[1] * r->direction.y + d[2] * r->direction.z;
        double h = sqrt(x * x + y * y), arc = 90, idx, t, k, ki;   /* along direction: 90 (measured) */
        float rgb[3];
        rt_rgbft m;
        if (h > 0) arc = acos(y / h > 1 ? 1 : y / h < -1 ? -1 : y / h) * deg;
        if (arc > r->arc_angle / 2 || cd < 0) continue;
        idx = (acos(cd > 1 ? 1 : cd) * deg - r->angle + r->width / 2) / r->width;
        if (r->jitter > 0) {       /* rt's own noise, a hash of the direction: POV-Ray's is random */
            float f[3];
            uint32_t b[3], hh;
            f[0] = (float)d[0]; f[1] = (float)d[1]; f[2] = (float)d[2];
            memcpy(b, f, sizeof b);
            hh = b[0] * 0x9e3779b1u ^ (b[1] + 0x165667b1u) * 0xc2b2ae3du ^ (b[2] + 0x27d4eb2fu) * 0x85ebca77u;
            hh ^= hh >> 15; hh *= 0x2c1b3c6du; hh ^= hh >> 12; hh *= 0x297a2d39u; hh ^= hh >> 15;
            idx += r->jitter * (hh / 2147483648.0 - 1);
        }
        if (!(idx >= 0 && idx <= 1 - 1e-10)) continue;
        m = r->color(rt_vec((rt_real)idx, 0, 0), NULL, r->color_user);
        t = m.t;
        if (arc > r->falloff_angle / 2 && r->arc_angle > r->falloff_angle) {
            double f = (arc - r->falloff_angle / 2) / ((r->arc_angle - r->falloff_angle) / 2);
            t += (1 - t) * f * f * (3 - 2 * f);
        }
        k = exp(-w / r->distance);
        if (k < t) k = t;
        ki = 1 - k;
        rgb[0] = m.r; rgb[1] = m.g; rgb[2] = m.b;
        for (ch = 0; ch < 3; ch++) {
            sum[ch] += ki * rgb[ch];
            pass[ch] += k * ((1 - ki * m.f) + ki * m.f * rgb[ch]);
        }
        n++;
    }
    if (!n) return rt__black;
    *through = rt_rgb((float)(pass[0] / n), (float)(pass[1] / n), (float)(pass[2] / n));
    return rt_rgb((float)(sum[0] / n), (float)(sum[1] / n), (float)(sum[2] / n));
}

/* POV-Ray's fogs over a segment of length w from org along the unit dir: what they add
   (the return value) and what they pass of the colour behind (*through). */
static rt_color rt__fog(const rt_scene *s, rt_vec3 org, rt_vec3 dir, double w, rt_color *through)
{
    rt_color add = {0, 0, 0}, T = {1, 1, 1};
    size_t i;
    for (i = 0; i < s->nfogs; i++) {
        const rt_fog *f = &s->fogs[i];
        double depth = w / f->distance, att;
        if (f->turbulence) {
            double v = f->turbulence(rt__add(org, rt__mul(dir, (rt_real)(0.5 * w))), f->turbulence_user);
            depth *= 1 - exp(-depth) * (v < 1 ? v : 1);
        }
        if (f->type == 2) {        /* the mean density along the segment */
            double y1 = rt__dot(org, f->up), y2 = y1 + w * rt__dot(dir, f->up), a = f->offset, rho;
            double st = (y1 - a) / f->alt, en = (y2 - a) / f->alt;
            if (st <= 0 && en <= 0) rho = 1;
            else if (st <= 0) rho = (atan(en) - st) / (en - st);
            else if (en <= 0) rho = (atan(st) - en) / (st - en);
            else rho = fabs(st - en) <= RT__POV_EPSILON ? 1 / (1 + st * st) : (atan(st) - atan(en)) / (st - en);
            depth *= rho;
        }
        att = exp(-depth);
        if (att < f->color.t) att = f->color.t;
        add = rt__cadd(add, rt__cscale(rt_rgb(f->color.r, f->color.g, f->color.b), (float)(1 - att)));
        T = rt__cmul(T, rt__cscale(rt_rgb(1 - f->color.f + f->color.f * f->color.r,
                                          1 - f->color.f + f->color.f * f->color.g,
                                          1 - f->color.f + f->color.f * f->color.b), (float)att));
    }
    *through = T;
    return add;
}

static rt_color rt__closest_hit_povray(rt_context *ctx, const rt_ray *ray, const rt_hit *hit,
                                       const rt_path *path, void *user);

/* POV-Ray fogs a ray unless it is inside an object that is not hollow. */
static int rt__fog_here(const rt_scene *s, const rt_path *path)
{
    int i;
    for (i = 0; i < path->interior_count; i++)
        if (!(s->objects[path->interiors[i]].flags & RT_OBJECT_HOLLOW)) return 0;
    return 1;
}

RTDEF rt_color rt_trace(rt_context *ctx, const rt_ray *ray, const rt_path *path)
{
    const rt_settings *g = &ctx->scene->settings;
    rt_color sum = rt__black, through = rt_rgb(1, 1, 1), c;
    rt_ray r = *ray;
    rt_path sub = *path;
    rt__cont cont;
    rt_hit hit;
    unsigned skip;
    for (;;) {
        if (sub.level >= g->max_trace_level || sub.weight < g->adc_bailout) return sum;
        ctx->stats.rays[sub.type]++;
        if (!sub.continued) sub.level++;
        cont.pending = 0;
        skip = ctx->scene->view_flags & (sub.reflected ? RT_OBJECT_NO_REFLECTION : RT_OBJECT_NO_IMAGE);
        if (r.tmin < g->min_depth) r.tmin = (rt_real)g->min_depth;
        if (!rt__intersect(ctx, &r, skip, &hit)) {
            hit.t = (rt_real)2e10;     /* POV-Ray's depth of a ray that hits nothing, for fog */
            c = ctx->programs.miss(ctx, &r, &sub, ctx->programs.user);
            if (ctx->programs.record) rt__record(ctx, sub.type, sub.level, &r, NULL, &sub, c);
        } else {
            c = ctx->programs.closest_hit == rt__closest_hit_povray
                    ? rt__shade(ctx, &r, &hit, &sub, &cont, NULL, NULL, NULL)
                    : ctx->programs.closest_hit(ctx, &r, &hit, &sub, ctx->programs.user);
            if (ctx->programs.record) rt__record(ctx, sub.type, sub.level, &r, &hit, &sub, c);
        }
        if ((ctx->scene->nfogs || ctx->scene->nrainbows) && rt__fog_here(ctx->scene, &sub)) {
            rt_color pass;
            rt_real dl = rt__len(r.dir);
            if (ctx->scene->nfogs) {   /* over the rainbows */
                sum = rt__cadd(sum, rt__cmul(through, rt__fog(ctx->scene, r.org, rt__mul(r.dir, 1 / dl),
                                                              (double)hit.t * dl, &pass)));
                through = rt__cmul(through, pass);
            }
            if (ctx->scene->nrainbows) {
                sum = rt__cadd(sum, rt__cmul(through, rt__rainbows(ctx->scene, r.dir, (double)hit.t * dl, &pass)));
                through = rt__cmul(through, pass);
            }
        }
        sum = rt__cadd(sum, rt__cmul(through, c));
        if (!cont.pending) return sum;
        through = rt__cmul(through, cont.filter);
        r = cont.ray;
        sub = cont.path;
    }
}

static rt_color rt__miss_background(rt_context *ctx, const rt_ray *ray, const rt_path *path, void *user)
{
    const rt_settings *g = &ctx->scene->settings;
    (void)path; (void)user;
    if (g->sky) {
        rt_real l = rt__len(ray->dir);
        if (l > 0 && l * 0 == 0) {       /* a ray that is not one sees the background */
            rt_rgbft c = g->sky(rt__mul(ray->dir, 1 / l), NULL, g->sky_user);
            return rt_rgb(c.r, c.g, c.b);
        }
    }
    return g->background;
}

#ifndef RT_NO_REFRACTION
/* POV-Ray's interior fade over a distance travelled inside */
static rt_color rt__fade(const rt_interior *in, double dist)
{
    double depth = dist / in->fade_distance;
    float k[3];
    const float *fc = &in->fade_color.r;
    int ch;
    for (ch = 0; ch < 3; ch++)
        k[ch] = in->fade_power >= 1000 ? (float)exp(-(1 - fc[ch]) * depth)
                                       : (float)(fc[ch] + (1 - fc[ch]) / (1 + pow(depth, in->fade_power)));
    return rt_rgb(k[0], k[1], k[2]);
}

/* The material whose interior a hit's surface bounds: the object's, but a part's where a
   user primitive has parts, as POV-Ray keeps each CSG child's own interior. */
static int rt__medium(const rt_scene *s, const rt_hit *hit)
{
#ifndef RT_NO_USER_GEOMETRY
    const rt__object *o = &s->objects[hit->object];
    if (o->kind == RT__OBJ_USER || o->kind == RT__OBJ_USER_UNBOUNDED) {
        const rt__user *u = o->kind == RT__OBJ_USER ? &s->users[o->first] : &s->uinf[o->first];
        if (u->d.part) {
#ifndef RT_NO_INSIDE_MATERIAL
            /* hit->material may be the part's inside material: the part's own is asked again */
            if (s->insides) {
                int m = o->material;
                unsigned f = o->flags;
                u->d.part(u->d.user, hit->prim, &m, &f);
                return m >= 0 && (size_t)m < s->nmaterials ? m : o->material;
            }
#endif
            return hit->material;
        }
    }
#endif
    return s->objects[hit->object].material;
}

static int rt__in_path(const rt_path *p, int obj, int mat)
{
    int i;
    for (i = 0; i < p->interior_count; i++)
        if (p->interiors[i] == obj && p->interior_materials[i] == mat) return i;
    return -1;
}

static void rt__path_drop(rt_path *p, int at)
{
    int i;
    for (i = at; i + 1 < p->interior_count; i++) {
        p->interiors[i] = p->interiors[i + 1];
        p->interior_materials[i] = p->interior_materials[i + 1];
    }
    p->interior_count--;
}

static void rt__path_push(rt_path *p, int obj, int mat)
{
    if (p->interior_count >= RT_MAX_INTERIORS) return;
    p->interiors[p->interior_count] = obj;
    p->interior_materials[p->interior_count++] = mat;
}

static double rt__ior(const rt_scene *s, int mat) { return s->materials[mat].interior.ior; }

/* The ior ratio n_to / n_from that POV-Ray's Fresnel term uses at a surface of obj (its
   interior: material mat's). It is not the refraction's: leaving the innermost of several
   interiors it is n_obj / n_obj. */
static double rt__fresnel_eta(const rt_scene *s, const rt_path *in, int obj, int mat)
{
    int at = rt__in_path(in, obj, mat);
    if (in->interior_count == 0) return rt__ior(s, mat);
    if (at < 0) return rt__ior(s, mat) / rt__ior(s, in->interior_materials[in->interior_count - 1]);
    if (in->interior_count == 1) return 1 / rt__ior(s, mat);
    return rt__ior(s, in->interior_materials[in->interior_count - 1]) / rt__ior(s, mat);
}

/* POV-Ray's interior bookkeeping at a surface of object obj (its interior: material mat's):
   the path beyond the surface and eta = n_from / n_to. */
static double rt__cross_interior(const rt_scene *s, const rt_path *in, int obj, int mat, rt_path *out)
{
    double n_obj = rt__ior(s, mat);
    int at = rt__in_path(in, obj, mat);
    *out = *in;
    if (in->interior_count == 0) {                       /* from the atmosphere */
        rt__path_push(out, obj, mat);
        return 1 / n_obj;
    }
    if (at == in->interior_count - 1) {                  /* leaving the innermost */
        out->interior_count--;
        return out->interior_count ? n_obj / rt__ior(s, out->interior_materials[out->interior_count - 1]) : n_obj;
    }
    if (at >= 0) {                                       /* leaving an overlap */
        rt__path_drop(out, at);
        return 1;
    }
    {                                                    /* entering a nested object */
        double n_top = rt__ior(s, in->interior_materials[in->interior_count - 1]);
        rt__path_push(out, obj, mat);
        return n_top / n_obj;
    }
}
#endif

#ifndef RT_NO_REFRACTION
/* What a surface of material m passes of a shadow ray's light: the product of its layers'
   filter colours c*f + t (a map: their weighted sum) in *F; 0 where it is opaque. */
static int rt__filter(const rt_scene *s, const rt_material *m, const rt_hit *hit, rt_color *F, int depth)
{
    *F = rt_rgb(1, 1, 1);
    if (m->map) {
        int ids[RT_MATERIAL_MAP_MAX], n, k, any = 0;
        float w[RT_MATERIAL_MAP_MAX];
        rt_color sum = rt__black, Fk;
        rt_hit h = *hit;           /* its p: where the pigments are evaluated */
        if (depth > 16) return 0;
        n = m->map(&h.p, hit, m->map_user, ids, w);
        for (k = 0; k < n && k < RT_MATERIAL_MAP_MAX; k++)
            if (rt__filter(s, &s->materials[ids[k]], &h, &Fk, depth + 1)) {
                sum = rt__cadd(sum, rt__cscale(Fk, w[k]));
                any = 1;
            }
        *F = sum;
        return any;
    }
    for (;;) {                     /* every layer's filter colour */
        rt_rgbft c;
        if (!rt__material_transparent(m)) return 0;
        c = rt__pigment_at(&m->pigment, hit);
        *F = rt__cmul(*F, rt_rgb(c.r * c.f + c.t, c.g * c.f + c.t, c.b * c.f + c.t));
        if (!m->layer_below) return 1;
        m = &s->materials[m->layer_below - 1];
    }
}
#endif

#ifndef RT_NO_REFRACTION
/* POV-Ray's fake caustics where a shadow ray of direction d crosses a surface of material m:
   the light gains |n.d|^e, n the normal as shading perturbs it (faced to the ray first), so
   that a glass ball gathers light under its middle without refracting the shadow ray. */
static float rt__caustic(const rt_material *m, const rt_hit *hit, rt_vec3 d)
{
    rt_vec3 n = hit->n;
    rt_real c;
    if (rt__dot(n, d) > 0) n = rt__mul(n, -1);
    if (m->normal.program) {
        rt_vec3 q = m->normal.program(hit->p, hit, n, m->normal.user);
        rt_real len = rt__len(q);
        if (len > 0 && len < RT__HUGE) n = rt__mul(q, 1 / len);
    }
    c = fabs(rt__dot(n, d));
    return (float)(1 + pow(c < 1 ? c : 1, m->interior.caustics));
}
#endif

/* POV-Ray's shadow test for one occluder: an opaque surface blocks the light, a
   transparent one multiplies it by its filter colour c*f + t (no refraction), and by its
   fake caustics (rt_interior.caustics). */
static int rt__any_hit_povray(rt_context *ctx, const rt_ray *ray, const rt_hit *hit, rt_color *att, void *user)
{
#ifndef RT_NO_REFRACTION
    rt_color F;
    (void)ray; (void)user;
    const rt_material *m = &ctx->scene->materials[hit->material];
    rt_hit faced = *hit;           /* the pigments see the normal facing the shadow ray */
    if (rt__dot(faced.n, ray->dir) > 0) faced.n = rt__mul(faced.n, -1);
    if (!rt__filter(ctx->scene, m, &faced, &F, 0)) return RT_STOP;
    *att = rt__cmul(*att, F);
    if (m->interior.caustics != 0) *att = rt__cscale(*att, rt__caustic(m, hit, ray->dir));
    return rt__cdark(*att, (float)RT__POV_EPSILON) ? RT_STOP : RT_CONTINUE;
#else
    (void)ctx; (void)ray; (void)hit; (void)att; (void)user;
    return RT_STOP;
#endif
}

/* How near the light an occluder may be and not count: a light that lies on a surface (a
   bulb in its lamp's cap) is not shadowed by it through rounding, pixel by pixel. POV-Ray
   leaves out 1e-3 at that end; at a smaller scale a part of the way, so that shadows stay. */
static rt_real rt__light_gap(rt_real dist)
{
    rt_real rel = dist * (rt_real)1e-4;
    return rel < (rt_real)1e-3 ? rel : (rt_real)1e-3;
}

/* POV-Ray's projected_through: how far along l from the hit the way to the light at dist first
   meets an object of the light's projector scene (which is not otherwise seen), or -1 where it
   meets none. Only what lies before that point shades the hit from this light: whatever is
   beyond it (a copy of the projector in the scene too) casts no shadow. */
static rt_real rt__projects(rt_context *ctx, const rt_light *L, const rt_hit *hit, rt_vec3 l, rt_real dist)
{
    rt_context sub = *ctx;
    rt_vec3 target = rt__add(hit->p, rt__mul(l, dist));
    rt_ray ray;
    rt__cand c;
    sub.scene = L->projected_through;
    memset(sub.rt__occluder, 0, sizeof sub.rt__occluder);
    ray.org = rt_offset_origin(hit, l);
    ray.dir = l;
    ray.tmin = 0;
    ray.tmax = rt__len(rt__sub(target, ray.org)) - rt__light_gap(dist);
    ctx->stats.rays[RT_RAY_SHADOW]++;
    if (!rt__find(&sub, &ray, 0, 0, &c)) return -1;
    return c.t + rt__dot(rt__sub(ray.org, hit->p), l);
}

/* Whether the primitive in the context's shadow cache for the light now shaded meets the
   shadow ray within its range (POV-Ray tries its cached occluder with none of the shadow
   tolerances: from min_depth on, up to the light). */
static int rt__cache_stops(rt_context *ctx, const rt_ray *ray)
{
    uint32_t slot = ctx->rt__occluder[ctx->rt__light & 7];
    rt__rayprep rp;
    rt__cand c;
    if (!slot || !rt__prepare(&rp, ray, RT_OBJECT_NO_SHADOW)) return 0;
    rp.tangent = (rt_real)ctx->scene->settings.sphere_tangent_tolerance;
    c.t = ray->tmax;
    c.b1 = c.b2 = 0;
    c.ref = 0;
    c.key = 0;
#ifndef RT_NO_TRIANGLES
    if (slot - 1 < ctx->scene->ntris && !rp.sheared) rt__shear(&rp);
#endif
    return rt__hit_ref(ctx->scene, &rp, slot - 1, ray->tmin, &c);
}

/* rt_shadow, and in *fogged how much of the way to the light POV-Ray's fog would dim: what
   lies outside the objects that are not hollow */
static rt_color rt__shadow(rt_context *ctx, const rt_hit *hit, const rt_path *path, rt_vec3 l,
                           rt_real dist, rt_color light, rt_real *fogged)
{
    rt_vec3 target = rt__add(hit->p, rt__mul(l, dist));
    rt_ray ray;
    rt_color att = light;
    int step, depth = (path ? path->level : 0) + 1;
    rt_real from = 0;              /* where the part of the way now looked at begins */
    rt_real tol = (rt_real)ctx->scene->settings.shadow_tolerance, full;
#ifndef RT_NO_REFRACTION
    rt_path inside;                /* the interiors the shadow ray is in */
    inside.interior_count = 0;
    if (path) inside = *path;
#define RT__FOG_ON_WAY() (!ctx->scene->interiors || rt__fog_here(ctx->scene, &inside))
#else
    (void)path;
#define RT__FOG_ON_WAY() 1
#endif
    *fogged = 0;
    ray.org = rt_offset_origin(hit, l);
    ray.dir = l;
    full = rt__len(rt__sub(target, ray.org));
    ray.tmin = tol;
    ray.tmax = full - (tol > 0 ? tol : rt__light_gap(dist));
    /* without transparency or a custom any-hit, any occluder is the answer */
    if (!(ctx->scene->features & RT_FEATURE_TRANSMISSION) && ctx->programs.any_hit == rt__any_hit_povray &&
        !ctx->programs.record)
    {
        if (tol > 0) {
            rt_ray cached = ray;
            cached.tmin = (rt_real)ctx->scene->settings.min_depth;
            cached.tmax = full;
            if (rt__cache_stops(ctx, &cached)) {
                ctx->stats.rays[RT_RAY_SHADOW]++;
                return rt__black;
            }
        }
        if (ray.tmax > ray.tmin && rt_occluded(ctx, &ray)) return rt__black;
        if (RT__FOG_ON_WAY()) *fogged = dist;
        return light;
    }
    ctx->stats.rays[RT_RAY_SHADOW]++;
    for (step = 0; step < RT__MAX_SHADOW_STEPS; step++) {
        rt__cand c;
        rt_hit h;
        int stop;
        if (!rt__find(ctx, &ray, RT_OBJECT_NO_SHADOW, 0, &c)) {
            if (ctx->programs.record) rt__record(ctx, RT_RAY_SHADOW, depth, &ray, NULL, path, att);
            if (RT__FOG_ON_WAY()) *fogged += dist - from;
            return att;
        }
        rt__finish_hit(ctx->scene, &ray, &c, &h);
        if (RT__FOG_ON_WAY()) *fogged += rt__dot(rt__sub(h.p, hit->p), l) - from;
        from = rt__dot(rt__sub(h.p, hit->p), l);
        stop = ctx->programs.any_hit(ctx, &ray, &h, &att, ctx->programs.user) == RT_STOP;
        if (ctx->programs.record) rt__record(ctx, RT_RAY_SHADOW, depth, &ray, &h, path, stop ? rt__black : att);
        if (stop) return rt__black;
#ifndef RT_NO_REFRACTION
        if (ctx->scene->interiors) {
            int med = rt__medium(ctx->scene, &h), at = rt__in_path(&inside, h.object, med);
            const rt_interior *in = &ctx->scene->materials[med].interior;
            if (at >= 0) {       /* leaving: fade over the way inside, which began at ray.org */
                /* POV-Ray fades shadow rays only with fade_power > 0, seen rays with any
                   fade_power: fade_power 0 keeps (1 + fade_color) / 2 of what is seen through
                   the interior and all of the light that shines through it */
                if (in->fade_power > 0 && fabs(in->fade_distance) > RT__POV_EPSILON)
                    att = rt__cmul(att, rt__fade(in, h.t));
                rt__path_drop(&inside, at);
            } else {
                rt__path_push(&inside, h.object, med);
            }
        }
#endif
        /* go on from just beyond the occluder */
        ray.org = rt_offset_origin(&h, l);
        ray.tmax = rt__len(rt__sub(target, ray.org)) - (tol > 0 ? tol : rt__light_gap(dist));
        if (rt__dot(rt__sub(target, ray.org), l) <= 0 || ray.tmax <= ray.tmin) {
            if (RT__FOG_ON_WAY() && from < dist) *fogged += dist - from;
            return att;
        }
    }
    return rt__black;
#undef RT__FOG_ON_WAY
}

RTDEF rt_color rt_shadow(rt_context *ctx, const rt_hit *hit, const rt_path *path, rt_vec3 l,
                         rt_real dist, rt_color light)
{
    rt_real fogged;
    return rt__shadow(ctx, hit, path, l, dist, light, &fogged);
}

/* POV-Ray's metallic factor F of the angle x in [0, 1] (x = angle / 90 degrees). */
static float rt__metal_f(double cosang)
{
    double x, f;
    if (cosang > 1) cosang = 1;
    if (cosang < -1) cosang = -1;
    x = acos(cosang) / (RT__PI / 2);
    f = 0.014567225 / ((x - 1.12) * (x - 1.12)) - 0.011612903;
    return (float)(f < 0 ? 0 : f > 1 ? 1 : f);
}

static rt_color rt__metal_tint(rt_color h, float m, float F, rt_color c)
{
    float k = m * (1 - F);
    return rt_rgb(h.r * (1 + k * (c.r - 1)), h.g * (1 + k * (c.g - 1)), h.b * (1 + k * (c.b - 1)));
}

/* The light that reaches one shaded point past the shadow test, light by light (the first
   RT__LIT_MAX lights): the layers of a layered material and the materials of a map shaded
   there all see the same, so it is traced once per point, as POV-Ray does. */
#define RT__LIT_MAX 32
typedef struct rt__lit { uint32_t have; rt_color c[RT__LIT_MAX]; } rt__lit;

/* What the parts of POV-Ray's shading share about one surface hit. */
typedef struct rt__surface {
    const rt_hit *hit;
    const rt_path *path;           /* the path of the ray that hit */
    const rt_vec3 *pig_at;         /* NULL, or where a material map moved the pigments' point */
    rt__lit *lit;                  /* NULL, or the light found at the point so far */
    const rt_finish *fin;
    rt_vec3 d, n;                  /* the ray's direction; the normal, turned to face the ray */
    rt_vec3 rn;                    /* n before the material's normal program */
    rt_rgbft pig;                  /* the pigment at the hit point */
    rt_color c;                    /* its colour */
    float a;                       /* opacity: what diffuse, ambient and emission are scaled by */
    float cosi;                    /* cosine of the angle of incidence */
} rt__surface;

static rt_vec3 rt__mirror(rt_vec3 d, rt_vec3 n) { return rt__sub(d, rt__mul(n, 2 * rt__dot(d, n))); }

#ifndef RT_NO_IRID
/* The light colour cl through POV-Ray's iridescent film: the phase of each channel's
   wavelength over the film's path to the light and to the eye. */
static rt_color rt__irid(const rt__surface *sf, rt_vec3 l, rt_color cl)
{
    const rt_finish *fin = sf->fin;
    double t = fin->irid_thickness, k;
    if (fin->irid_film) t *= fin->irid_film(sf->hit->p, fin->irid_user);
    k = 2 * 3.14159265358979323846 * t * (fabs(rt__dot(sf->n, l)) + fabs(rt__dot(sf->n, sf->d)));
    return rt_rgb(cl.r * (float)(1 + fin->irid * cos(k / fin->irid_wavelength.r)),
                  cl.g * (float)(1 + fin->irid * cos(k / fin->irid_wavelength.g)),
                  cl.b * (float)(1 + fin->irid * cos(k / fin->irid_wavelength.b)));
}
#endif

/* One light's diffuse term and highlights for the unit direction l to it (nl = n.l) and the
   colour cl that reaches the point. */
static rt_color rt__light_terms(const rt__surface *sf, const rt_light *L, rt_vec3 l, rt_real nl, rt_color cl,
                                rt_color col)
{
    const rt_finish *fin = sf->fin;
    rt_vec3 d = sf->d, n = sf->n;
#ifndef RT_NO_IRID
    if (fin->irid != 0) cl = rt__irid(sf, l, cl);
#endif
    if (fin->diffuse != 0) {
        float id = fin->diffuse * (float)(fin->brilliance == 1 ? nl : pow(nl, fin->brilliance)) * sf->a;
        col = rt__cadd(col, rt__cscale(rt__cmul(sf->c, cl), id));
    }
    if (L->shadowless) return col;               /* fill lights give no highlights */
    if (fin->phong > 0 || fin->specular > 0) {
        rt_color h = fin->metallic != 0 ? rt__metal_tint(cl, fin->metallic, rt__metal_f(nl), sf->c) : cl;
        if (fin->phong > 0) {
            double ca = rt__dot(rt__mirror(d, n), l);
            if (ca > 0 && !(fin->phong_size >= 60 && ca <= 0.0008))
                col = rt__cadd(col, rt__cscale(h, fin->phong * (float)pow(ca, fin->phong_size)));
        }
        if (fin->specular > 0) {
            rt_vec3 hv = rt__mul(rt__sub(l, d), (rt_real)0.5);
            rt_real hl = rt__len(hv);
            if (hl > 0) {
                double cb = rt__dot(hv, n) / hl;
                if (cb > 0) {
                    double e = fin->roughness != 0 ? 1.0 / fin->roughness : 0;
                    col = rt__cadd(col, rt__cscale(h, fin->specular * (float)pow(cb, e)));
                }
            }
        }
    }
    return col;
}

/* The unit direction from position to point_at (POV-Ray leaves a zero one as it is). */
static rt_vec3 rt__light_axis(const rt_light *L)
{
    rt_vec3 a = rt__sub(L->point_at, L->position);
    rt_real len = rt__len(a);
    return len > RT__POV_EPSILON ? rt__mul(a, 1 / len) : a;
}

static int rt__light_beams(const rt_light *L) { return L->parallel || L->type == RT_LIGHT_CYLINDER; }

/* The direction l from p to the light point q (the position, or an area sample) and the
   length of the shadow ray: parallel beams have the direction of point_at to q and a length
   projected on it. */
static rt_real rt__light_ray(const rt_light *L, rt_vec3 axis, rt_vec3 q, rt_vec3 p, rt_vec3 *l)
{
    rt_vec3 v = rt__sub(q, p);
    rt_real len;
    if (rt__light_beams(L)) {
        rt_vec3 b = rt__sub(q, L->point_at);
        len = rt__len(b);
        *l = len > 0 ? rt__mul(b, 1 / len) : rt__mul(axis, -1);
        return rt__dot(v, *l);
    }
    len = rt__len(v);
    *l = rt__mul(v, 1 / len);
    return len;
}

/* POV-Ray's cubic step from 0 at lo to 1 at hi. */
static double rt__smoothstep(double lo, double hi, double x)
{
    double t;
    if (x < lo) return 0;
    if (x >= hi) return 1;
    t = (x - lo) / (hi - lo);
    return t * t * (3 - 2 * t);
}

/* The share of a light's colour that its cone, beam and fade let reach p (direction l to
   the light, shadow-ray length dist). */
static double rt__light_atten(const rt_light *L, rt_vec3 axis, rt_vec3 p, rt_vec3 l, rt_real dist)
{
    double a = 1;
    if (L->type == RT_LIGHT_SPOT) {
        double cg = -rt__dot(l, axis), cr = cos(L->radius * (RT__PI / 180)), cf;
        if (cg <= 0) return 0;
        if (L->tightness != 0) a = pow(cg, L->tightness);
        cf = cos(L->falloff * (RT__PI / 180));
        if (cr > 0 && cg < cr) a *= rt__smoothstep(cf, cr, cg);
    } else if (L->type == RT_LIGHT_CYLINDER) {
        rt_vec3 v = rt__sub(p, L->position);
        double k = rt__dot(v, axis), r, q;
        if (k <= 0) return 0;
        r = rt__len(rt__sub(v, rt__mul(axis, (rt_real)k)));
        if (r >= L->falloff) return 0;
        q = 1 - r / L->falloff;
        if (L->tightness != 0) a = pow(q, L->tightness);
        if (L->radius > 0 && r > L->radius) a *= rt__smoothstep(0, 1 - L->radius / L->falloff, q);
    }
    if (a > 0 && L->fade_power > 0 && fabs(L->fade_distance) > RT__POV_EPSILON)
        a *= 2 / (1 + pow(dist / L->fade_distance, L->fade_power));
    return a;
}

#define RT__AREA_CACHE 256         /* samples remembered per shaded point (on the stack) */

/* One shaded point's view of an area light: its sample grid and the samples seen so far. */
typedef struct rt__area {
    rt_context *ctx;
    const rt__surface *sf;
    const rt_light *L;
    rt_vec3 axis, a1, a2;
    rt_color c;                    /* the light's colour past the centre ray's attenuation */
    int n1, n2, circular;
    uint32_t seed;
    /* the samples seen: a grid larger than the stack's cache gets one on the heap, since a
       sample shared by neighbouring squares of the subdivision is otherwise traced again */
    rt_color *cache;
    unsigned char *have;
    int ncache;
    void *heap;
    rt_color cache0[RT__AREA_CACHE];
    unsigned char have0[RT__AREA_CACHE];
} rt__area;

/* rt's own jitter: a hash of the shaded point and the sample, in [-0.5, 0.5). */
static double rt__area_jitter(uint32_t seed, uint32_t k)
{
    uint32_t h = seed ^ (k + 0x7f4a7c15u) * 0x85ebca77u;
    h ^= h >> 15; h *= 0x2c1b3c6du; h ^= h >> 12; h *= 0x297a2d39u; h ^= h >> 15;
    return h / 4294967296.0 - 0.5;
}

/* The offset of grid sample (u, v) from the light's position. */
static rt_vec3 rt__area_offset(const rt__area *A, int u, int v)
{
    double x = u, y = v;
    if (A->L->area.jitter) {
        uint32_t k = 2u * (uint32_t)(v * A->n1 + u);
        x += rt__area_jitter(A->seed, k);
        y += rt__area_jitter(A->seed, k + 1);
    }
    x = A->n1 > 1 ? x / (A->n1 - 1) - 0.5 : 0;
    y = A->n2 > 1 ? y / (A->n2 - 1) - 0.5 : 0;
    if (A->circular) {             /* concentric squares onto circles */
        double m;
        x += 0.001; y += 0.001;
        m = (fabs(x) > fabs(y) ? fabs(x) : fabs(y)) / sqrt(x * x + y * y);
        x *= m; y *= m;
    }
    return rt__add(rt__mul(A->a1, (rt_real)x), rt__mul(A->a2, (rt_real)y));
}

/* What reaches the point of sample (u, v): the centre-attenuated colour past the shadow. */
static rt_color rt__area_sample(rt__area *A, int u, int v)
{
    int k = v * A->n1 + u, cached = k < A->ncache;
    rt_vec3 q, l;
    rt_real dist, shade;           /* shade: how far along l what lies there may shade the point */
    rt_color c;
    if (cached && A->have[k]) return A->cache[k];
    q = rt__add(A->L->position, rt__area_offset(A, u, v));
    dist = rt__light_ray(A->L, A->axis, q, A->sf->hit->p, &l);
    shade = A->L->projected_through ? rt__projects(A->ctx, A->L, A->sf->hit, l, dist) : dist;
    if (shade < 0) c = rt__black;
    else c = rt__light_beams(A->L) && dist <= 1e-3 ? A->c : rt_shadow(A->ctx, A->sf->hit, A->sf->path, l, shade, A->c);
    if (cached) { A->cache[k] = c; A->have[k] = 1; }
    return c;
}

static int rt__area_differ(rt_color a, rt_color b)
{
    return fabsf(a.r - b.r) + fabsf(a.g - b.g) + fabsf(a.b - b.b) > 0.1f;
}

/* POV-Ray's recursive subdivision of the sample grid [u1, u2] x [v1, v2]: quadrants while
   the level is below adaptive or two neighbouring corners differ, else the corners' mean. */
static rt_color rt__area_sub(rt__area *A, int u1, int v1, int u2, int v2, int level)
{
    rt_color c00 = rt__area_sample(A, u1, v1), c10 = rt__area_sample(A, u2, v1);
    rt_color c01 = rt__area_sample(A, u1, v2), c11 = rt__area_sample(A, u2, v2), sum;
    if ((u2 - u1 > 1 || v2 - v1 > 1) &&
        (level < A->L->area.adaptive || rt__area_differ(c00, c10) || rt__area_differ(c10, c11) ||
         rt__area_differ(c11, c01) || rt__area_differ(c01, c00))) {
        int ml = (u1 + u2) / 2, mh = (u1 + u2 + 1) / 2, nl = (v1 + v2) / 2, nh = (v1 + v2 + 1) / 2;
        sum = rt__area_sub(A, u1, v1, ml, nl, level + 1);
        sum = rt__cadd(sum, rt__area_sub(A, mh, v1, u2, nl, level + 1));
        sum = rt__cadd(sum, rt__area_sub(A, u1, nh, ml, v2, level + 1));
        sum = rt__cadd(sum, rt__area_sub(A, mh, nh, u2, v2, level + 1));
    } else {
        sum = rt__cadd(rt__cadd(c00, c10), rt__cadd(c01, c11));
    }
    return rt__cscale(sum, 0.25f);
}

static void rt__area_init(rt__area *A, rt_context *ctx, const rt__surface *sf, const rt_light *L, rt_vec3 axis,
                          rt_vec3 l0, rt_color c)
{
    rt_vec3 p = sf->hit->p;
    A->ctx = ctx; A->sf = sf; A->L = L; A->axis = axis; A->c = c;
    A->n1 = L->area.size1; A->n2 = L->area.size2;
    A->a1 = L->area.axis1; A->a2 = L->area.axis2;
    A->circular = (L->area.circular || L->area.orient) && A->n1 > 1 && A->n2 > 1;
    if (L->area.orient && A->circular) {         /* the disc faces the point */
        rt_vec3 t = fabs(fabs((double)l0.z) - 1) < 0.01 ? rt_vec(0, 1, 0) : rt_vec(0, 0, 1);
        rt_real len = rt__len(A->a1);
        A->a1 = rt__mul(rt__norm(rt__cross(l0, t)), len);
        A->a2 = rt__mul(rt__norm(rt__cross(l0, A->a1)), len);
    }
    A->seed = 0;
    if (L->area.jitter) {
        float f[3];
        uint32_t b[3];
        f[0] = (float)p.x; f[1] = (float)p.y; f[2] = (float)p.z;
        memcpy(b, f, sizeof b);
        A->seed = b[0] * 0x9e3779b1u ^ (b[1] + 0x165667b1u) * 0xc2b2ae3du ^ (b[2] + 0x27d4eb2fu) * 0x85ebca77u;
    }
    A->cache = A->cache0; A->have = A->have0; A->heap = NULL;
    A->ncache = A->n1 * A->n2 < RT__AREA_CACHE ? A->n1 * A->n2 : RT__AREA_CACHE;
    memset(A->have, 0, (size_t)A->ncache);
}

/* A cache for every sample of the grid (where the stack's is too small and memory allows). */
static void rt__area_cache_all(rt__area *A, const rt_allocator *al)
{
    size_t n = (size_t)A->n1 * (size_t)A->n2;
    if (n <= RT__AREA_CACHE || !(A->heap = rt__alloc(al, n * (sizeof(rt_color) + 1)))) return;
    A->cache = (rt_color *)A->heap;
    A->have = (unsigned char *)(A->cache + n);
    A->ncache = (int)n;
    memset(A->have, 0, n);
}

/* Direct light: each light's diffuse term and highlights, added to col light by light, past
   the shadow test. POV-Ray's order: the centre ray's colour after the cone, beam and fade;
   the back-facing cut-off on it; the shadow (an area light: the subdivided mean of its
   samples); diffuse and highlights along the centre ray (area_illumination: per sample). */
static rt_color rt__direct(rt_context *ctx, const rt__surface *sf, rt_color col)
{
    const rt_scene *s = ctx->scene;
    rt_vec3 n = sf->n, p = sf->hit->p;
    unsigned oflags = s->objects[sf->hit->object].flags, group = oflags >> 8;
    int both = (oflags & RT_OBJECT_DOUBLE_ILLUMINATE) != 0;
    int global = group == 0 || (oflags & RT_OBJECT_GLOBAL_LIGHTS) != 0;
    size_t i;
    /* a finish without diffuse and highlights takes nothing from the lights (rt__light_terms):
       their shadow rays are not traced, as POV-Ray does not (but for the programs that see
       each shadow ray, sf->lit NULL) */
    if (sf->lit && sf->fin->diffuse == 0 && !(sf->fin->phong > 0) && !(sf->fin->specular > 0)) return col;
    for (i = 0; i < s->nlights; i++) {
        const rt_light *L = &s->lights[i];
        if (L->group ? L->group != group : !global) continue;   /* light groups */
        int shaped = L->type != RT_LIGHT_POINT || L->parallel, area = L->area.size1 > 0;
        int illum = area && L->area.illumination;
        rt_vec3 axis = shaped || area ? rt__light_axis(L) : rt_vec(0, 0, 0), l;
        rt_real dist, nl, shade;   /* shade: how far along l what lies there may shade p */
        rt_color cl = L->color;
        if (shaped) {
            dist = rt__light_ray(L, axis, L->position, p, &l);
        } else {
            rt_vec3 lv = rt__sub(L->position, p);
            dist = rt__len(lv);
            l = rt__mul(lv, 1 / dist);
        }
        nl = rt__dot(n, l);
        if (both) nl = fabs(nl);
        if (shaped && !illum) {
            double a = rt__light_atten(L, axis, p, l, dist);
            if (a != 1) cl = rt__cscale(cl, (float)a);
        } else if (!illum && L->fade_power > 0 && fabs(L->fade_distance) > RT__POV_EPSILON) {
            cl = rt__cscale(cl, (float)(2 / (1 + pow(dist / L->fade_distance, L->fade_power))));
        }
        if (fabsf(cl.r) < RT__POV_EPSILON && fabsf(cl.g) < RT__POV_EPSILON && fabsf(cl.b) < RT__POV_EPSILON)
            continue;
        if (!illum && !(nl >= RT__POV_EPSILON)) continue;  /* back-facing light: nothing at all */
        shade = dist;
        if (L->projected_through && (L->shadowless || !area) && (shade = rt__projects(ctx, L, sf->hit, l, dist)) < 0)
            continue;
        if (!L->shadowless && sf->lit && i < RT__LIT_MAX && (sf->lit->have >> i & 1)) {
            cl = sf->lit->c[i];
            if (rt__cdark(cl, (float)RT__POV_EPSILON)) continue;
        } else if (!L->shadowless) {
            if (area) {
                rt__area A;
                ctx->rt__light = (unsigned)i;
                rt__area_init(&A, ctx, sf, L, axis, l, cl);
                rt__area_cache_all(&A, &ctx->scene->al);
                cl = rt__area_sub(&A, 0, 0, A.n1 - 1, A.n2 - 1, 0);
                rt__free(&ctx->scene->al, A.heap);
            } else if (!(rt__light_beams(L) && dist <= 1e-3)) {  /* behind a parallel light: lit */
                rt_real fogged;
                ctx->rt__light = (unsigned)i;
                cl = rt__shadow(ctx, sf->hit, sf->path, l, shade, cl, &fogged);
                if (fogged > 0) fogged += dist - shade;   /* past a projector: open air */
                if (L->media_attenuation && s->nfogs && fogged > 0) {
                    rt_color through;   /* as one way from p (for a ground fog too) */
                    rt__fog(s, p, l, fogged, &through);
                    cl = rt__cmul(cl, through);
                }
            }
            if (sf->lit && i < RT__LIT_MAX) { sf->lit->c[i] = cl; sf->lit->have |= 1u << i; }
            if (rt__cdark(cl, (float)RT__POV_EPSILON)) continue;
        }
        if (illum) {               /* the mean visibility, shared out over the samples */
            rt__area A;
            int u, v;
            rt_color share = rt__cscale(cl, 1.0f / (float)(L->area.size1 * L->area.size2));
            rt__area_init(&A, ctx, sf, L, axis, l, cl);
            for (v = 0; v < A.n2; v++)
                for (u = 0; u < A.n1; u++) {
                    rt_vec3 q = rt__add(L->position, rt__area_offset(&A, u, v)), ls;
                    rt_real ds = rt__light_ray(L, axis, q, p, &ls), ns = rt__dot(n, ls);
                    double a = rt__light_atten(L, axis, p, ls, ds);
                    if (both) ns = fabs(ns);
                    if (!(ns >= RT__POV_EPSILON)) continue;
                    col = rt__light_terms(sf, L, ls, ns, rt__cscale(share, (float)a), col);
                }
            continue;
        }
        col = rt__light_terms(sf, L, l, nl, cl, col);
    }
    return col;
}

/* The reflectivity R of POV-Ray 3.7's finish: reflection_min to reflection_max by the
   Fresnel term (eta: POV-Ray's ior ratio at this surface) or by the falloff, then tinted
   by reflection_metallic. */
static rt_color rt__reflectivity(const rt__surface *sf, double eta)
{
    const rt_finish *fin = sf->fin;
    float cosi = sf->cosi;
    rt_color refl;
    if (fin->reflection_fresnel) {
        double gg = eta * eta + (double)cosi * cosi - 1, fr = 1;
        if (gg > 0) {
            double q = sqrt(gg), num = cosi * (q + cosi) - 1, den = cosi * (q - cosi) + 1;
            fr = 0.5 * ((q - cosi) * (q - cosi)) / ((q + cosi) * (q + cosi)) * (1 + (num * num) / (den * den));
            fr = fr < 0 ? 0 : fr > 1 ? 1 : fr;
        }
        refl = rt__cadd(rt__cscale(fin->reflection_max, (float)fr), rt__cscale(fin->reflection_min, (float)(1 - fr)));
    } else {
        double fo = pow(1 - cosi < 0 ? 0 : 1 - cosi, fin->reflection_falloff);
        if (fabs(fo) < RT__POV_EPSILON) refl = fin->reflection_min;
        else if (fabs(fo - 1) < RT__POV_EPSILON) refl = fin->reflection_max;
        else refl = rt__cadd(rt__cscale(fin->reflection_max, (float)fo), rt__cscale(fin->reflection_min, (float)(1 - fo)));
    }
    if (fin->reflection_metallic != 0)
        refl = rt__metal_tint(refl, fin->reflection_metallic, rt__metal_f(cosi), sf->c);
    return refl;
}

/* The mirror direction; as POV-Ray, where a perturbed normal sends it below the surface it
   is reflected about the unperturbed normal (the perturbed one faces away from it too) or
   reflected once more, about the unperturbed one. */
static rt_vec3 rt__mirror_dir(const rt__surface *sf)
{
    rt_vec3 r = rt__mirror(sf->d, sf->n);
    if (rt__dot(r, sf->rn) < 0) {
        if (rt__dot(r, sf->n) < 0) r = rt__mirror(sf->d, sf->rn);
        else r = rt__mirror(r, sf->rn);
    }
    return rt__norm(r);
}

/* The mirror ray, weighted by the reflectivity refl and added to col; lw scales the ray's
   weight (the grey of the filter colour of the layers above, 1 for the top one). */
static rt_color rt__reflect(rt_context *ctx, const rt__surface *sf, rt_color refl, float lw, rt_color col)
{
    const rt_finish *fin = sf->fin;
    float w = fin->reflection_fresnel
                  ? rt__cmax(refl)
                  : (rt__cmax(fin->reflection_max) > rt__cmax(fin->reflection_min) ? rt__cmax(fin->reflection_max)
                                                                                  : rt__cmax(fin->reflection_min));
    rt_path rp = *sf->path;
    rp.type = RT_RAY_REFLECTED;
    rp.reflected = 1;
    rp.weight = sf->path->weight * w * lw;
    rp.continued = 0;
    if (rp.weight >= ctx->scene->settings.adc_bailout && rt__cnonzero(refl)) {
        rt_ray rr;
        rt_color cr;
        rr.dir = rt__mirror_dir(sf);
        rr.org = rt_offset_origin(sf->hit, rr.dir);
        rr.tmin = 0; rr.tmax = RT__HUGE;
        cr = rt_trace(ctx, &rr, &rp);
        if (fin->reflection_exponent != 1 && fin->reflection_exponent != 0) {
            double e = 1.0 / fin->reflection_exponent;
            cr = rt_rgb((float)pow(cr.r > 0 ? cr.r : 0, e), (float)pow(cr.g > 0 ? cr.g : 0, e),
                        (float)pow(cr.b > 0 ? cr.b : 0, e));
        }
#ifndef RT_NO_IRID
        /* POV-Ray's film tints what the mirror sees too, the mirror ray taking the light's part */
        if (fin->irid != 0) cr = rt__irid(sf, rr.dir, cr);
#endif
        col = rt__cadd(col, rt__cmul(refl, cr));
    }
    return col;
}

#ifndef RT_NO_REFRACTION
/* F times the layer's filter colour c*f + t, less the reflected part with conserve_energy
   (refl NULL: no reflection). */
static rt_color rt__layer_filter(const rt__surface *sf, const rt_color *refl, rt_color F)
{
    rt_color c = sf->c;
    F = rt_rgb(F.r * (c.r * sf->pig.f + sf->pig.t), F.g * (c.g * sf->pig.f + sf->pig.t),
               F.b * (c.b * sf->pig.f + sf->pig.t));
    if (sf->fin->conserve_energy && refl) {
        F.r *= refl->r < 0 ? 1 : 1 - refl->r > 1 ? 1 : 1 - refl->r;
        F.g *= refl->g < 0 ? 1 : 1 - refl->g > 1 ? 1 : 1 - refl->g;
        F.b *= refl->b < 0 ? 1 : 1 - refl->b > 1 ? 1 : 1 - refl->b;
    }
    return F;
}

/* The transmitted ray, filtered by F (the layers' filter colours, rt__layer_filter) and
   added to col. through is the path beyond the surface and eta = n_from / n_to. With ior
   1 the ray goes straight on; with cont it is then handed back to rt_trace(), not traced.
   Past the critical angle it becomes the mirror ray and *tir is set: the finish's own
   reflection is then skipped. */
static rt_color rt__transmit(rt_context *ctx, const rt__surface *sf, const rt_path *through, double eta,
                             rt_color F, rt__cont *cont, int *tir, rt_color col)
{
    const rt_hit *hit = sf->hit;
    const rt_path *path = sf->path;
    rt_vec3 d = sf->d, n = sf->n;
    rt_color A = rt_rgb(1, 1, 1);
    float T = fabsf(rt__grey(F));
    if (T > 1) T = 1;
    if (T > ctx->scene->settings.adc_bailout) {
        int med = rt__medium(ctx->scene, hit);
        const rt_interior *in = &ctx->scene->materials[med].interior;
        rt_ray tr;
        rt_path tp = *through;
        float fm = fabsf(F.r) > fabsf(F.g) ? fabsf(F.r) : fabsf(F.g);
        if (fabsf(F.b) > fm) fm = fabsf(F.b);
        /* leaving this object's interior: POV-Ray's fade over the distance inside */
        if (in->fade_distance != 0 && rt__in_path(path, hit->object, med) >= 0)
            A = rt__fade(in, hit->t);
        tp.type = RT_RAY_TRANSMITTED;
        tp.weight = path->weight * fm;
        tp.continued = 0;
        tr.tmin = 0; tr.tmax = RT__HUGE;
        if (fabs(eta - 1) < RT__POV_EPSILON) {
            /* ior 1: straight on, and it does not count as a trace level */
            tp.continued = 1;
            tp.level = path->level;
            tr.dir = d;
        } else {
            double c1 = fabs(rt__dot(d, n)), k = 1 + eta * eta * (c1 * c1 - 1);
            if (rt__dot(d, n) > 0) n = rt__mul(n, -1);   /* a perturbed normal may face away */
            tp.level = path->level;
            if (k < 0) {
                /* total internal reflection: a mirror ray with the transmission weight and
                   the interiors as they were */
                *tir = 1;
                tp.interior_count = path->interior_count;
                memcpy(tp.interiors, path->interiors, sizeof tp.interiors);
                memcpy(tp.interior_materials, path->interior_materials, sizeof tp.interior_materials);
                tp.type = RT_RAY_REFLECTED;
                tp.reflected = 1;
                tr.dir = rt__mirror_dir(sf);
            } else {
                tr.dir = rt__norm(rt__add(rt__mul(d, (rt_real)eta), rt__mul(n, (rt_real)(eta * c1 - sqrt(k)))));
            }
        }
        tr.org = rt_offset_origin(hit, tr.dir);
        if (cont && tp.continued) {
            cont->pending = 1;
            cont->ray = tr;
            cont->path = tp;
            cont->filter = rt__cmul(A, F);
        } else {
            rt_color ct = rt_trace(ctx, &tr, &tp);
#ifndef RT_NO_IRID
            if (*tir && sf->fin->irid != 0) ct = rt__irid(sf, tr.dir, ct);   /* a mirror ray, as above */
#endif
            col = rt__cadd(col, *tir ? rt__cmul(A, ct) : rt__cmul(rt__cmul(A, ct), F));
        }
    }
    return col;
}
#endif

RTDEF rt_color rt_shade_povray(rt_context *ctx, const rt_ray *ray, const rt_hit *hit, const rt_path *path)
{
    return rt__shade(ctx, ray, hit, path, NULL, NULL, NULL, NULL);
}

/* One layer's pigment, finish and opacity on sf. pn: the point's last perturbed normal (see
   rt__shade), which a layer without a normal of its own hands its pigment, and a layer with
   one sets. */
static void rt__layer(const rt_settings *g, const rt_material *m, rt__surface *sf, rt_vec3 *pn)
{
    rt_hit h = *sf->hit;
    sf->fin = &m->finish;
    sf->n = sf->rn;                /* each layer has its own normal */
    h.n = *pn;
    if (m->normal.program) {
        rt_vec3 q = m->normal.program(sf->hit->p, sf->hit, sf->rn, m->normal.user);
        rt_real len = rt__len(q);
        if (len > 0 && len < RT__HUGE) {
            sf->n = rt__mul(q, 1 / len);
            *pn = q;
        }
        h.n = sf->n;
    }
    /* the pigment sees the layer's normal (POV-Ray's slope pattern does) */
    if (sf->pig_at) h.p = *sf->pig_at;
    sf->pig = rt__pigment_at(&m->pigment, &h);
    sf->c = rt_rgb(sf->pig.r, sf->pig.g, sf->pig.b);
    sf->cosi = (float)-rt__dot(sf->d, sf->n);
#ifdef RT_NO_REFRACTION
    (void)g;
    sf->a = 1;
#else
    sf->a = g->legacy_opacity ? 1 - (sf->pig.f * rt__cmax(sf->c) + sf->pig.t) : 1 - sf->pig.f - sf->pig.t;
#endif
}

static int rt__has_reflection(const rt_scene *s, const rt_finish *f)
{
    return (s->features & RT_FEATURE_REFLECTION) && (rt__cnonzero(f->reflection_min) || rt__cnonzero(f->reflection_max));
}

/* The unlit terms and the direct light of the layer on sf. */
static rt_color rt__layer_light(rt_context *ctx, const rt__surface *sf)
{
    const rt_scene *s = ctx->scene;
    rt_color col = rt__cscale(rt__cadd(rt__cmul(rt__cmul(sf->c, sf->fin->ambient), s->settings.ambient_light),
                                       rt__cmul(sf->c, sf->fin->emission)), sf->a);
    if (s->features & RT_FEATURE_LIGHTS) col = rt__direct(ctx, sf, col);
    return col;
}

/* POV-Ray's shading: ambient and emission, direct light, then transmission and
   reflection; layer by layer for a layered material (LAYERED MATERIALS). With cont, a
   straight see-through ray is handed back, not traced. pig_at (NULL: the hit point) is
   where the pigments are evaluated (MATERIAL MAPS). lit (NULL: the shading's own) is the light
   found at the point, shared with the map's materials. pn (NULL: the shading's own) is the
   normal a map's pattern and a pigment without a normal of its own see at the point: POV-Ray
   keeps one per hit, the normal facing the ray until a layer with a normal is shaded, then
   that layer's perturbed normal (not made unit), so a slope pattern evaluated after such a
   layer (a map's second material, in the order the map gives them) sees it. */
static rt_color rt__shade(rt_context *ctx, const rt_ray *ray, const rt_hit *hit, const rt_path *path,
                          rt__cont *cont, const rt_vec3 *pig_at, rt__lit *lit, rt_vec3 *pn)
{
    const rt_scene *s = ctx->scene;
    const rt_material *m = &s->materials[hit->material];
    rt__surface sf;
    rt_color col, refl = rt__black;
    int have_refl, tir = 0;
    double eta_fresnel = 1;
#ifndef RT_NO_REFRACTION
    const rt_material *top = m;
    rt_color F = rt_rgb(1, 1, 1);
    rt_path through;
    double eta = 1;
    int layers = 1, see_through;
    rt_vec3 pn_top;                /* the normal before the first layer: the second pass's */
#endif
    rt__lit own;
    rt_vec3 own_pn;
    if (!pn) {
        own_pn = hit->n;
        if (rt__dot(own_pn, ray->dir) > 0) own_pn = rt__mul(own_pn, -1);
        pn = &own_pn;
    }
    if (!lit) {
        /* a program that sees each shadow ray (a custom any-hit, a recorder) gets them all */
        lit = ctx->programs.any_hit == rt__any_hit_povray && !ctx->programs.record ? &own : NULL;
        own.have = 0;
    }
    if (m->map) {                  /* a blend of materials, each shaded in full */
        int ids[RT_MATERIAL_MAP_MAX], n, k;
        float w[RT_MATERIAL_MAP_MAX];
        rt_color sum = rt__black;
        rt_vec3 at = pig_at ? *pig_at : hit->p;
        rt_hit faced = *hit;       /* the map sees the normal facing the ray, or the last perturbed one */
        faced.n = *pn;
        n = m->map(&at, &faced, m->map_user, ids, w);
        for (k = 0; k < n && k < RT_MATERIAL_MAP_MAX; k++) {
            rt_hit h = *hit;
            h.material = ids[k];
            sum = rt__cadd(sum, rt__cscale(rt__shade(ctx, ray, &h, path, NULL, &at, lit, pn), w[k]));
        }
        return sum;
    }
    sf.hit = hit; sf.path = path; sf.pig_at = pig_at; sf.lit = lit;
    sf.d = ray->dir; sf.n = hit->n;
    if (rt__dot(sf.n, sf.d) > 0) sf.n = rt__mul(sf.n, -1);   /* POV-Ray always faces the normal to the ray */
    sf.rn = sf.n;
#ifndef RT_NO_REFRACTION
    if (s->interiors) {
        int med = rt__medium(s, hit);
        eta = rt__cross_interior(s, path, hit->object, med, &through);
        eta_fresnel = rt__fresnel_eta(s, path, hit->object, med);
    } else {
        through = *path;
    }
    pn_top = *pn;
#endif
    rt__layer(&s->settings, m, &sf, pn);
    col = rt__layer_light(ctx, &sf);
    have_refl = rt__has_reflection(s, sf.fin);
    if (have_refl) refl = rt__reflectivity(&sf, eta_fresnel);
#ifndef RT_NO_REFRACTION
    if (m->layer_below) {
        rt__surface top_sf = sf;
        for (;;) {                 /* the layers beneath, while light gets through */
            F = rt__layer_filter(&sf, rt__has_reflection(s, sf.fin) ? &refl : NULL, F);
            if (!m->layer_below || !(fabsf(rt__grey(F)) > s->settings.adc_bailout)) break;
            m = &s->materials[m->layer_below - 1];
            layers++;
            rt__layer(&s->settings, m, &sf, pn);
            col = rt__cadd(col, rt__cmul(F, rt__layer_light(ctx, &sf)));
            if (rt__has_reflection(s, sf.fin)) refl = rt__reflectivity(&sf, eta_fresnel);
        }
        see_through = sf.pig.f != 0 || sf.pig.t != 0;
        sf = top_sf;
        if (have_refl) refl = rt__reflectivity(&sf, eta_fresnel);
    } else {
        F = rt__layer_filter(&sf, have_refl ? &refl : NULL, F);
        see_through = sf.pig.f != 0 || sf.pig.t != 0;
    }
    if ((s->features & RT_FEATURE_TRANSMISSION) && see_through)
        col = rt__transmit(ctx, &sf, &through, eta, F, cont, &tir, col);
#else
    (void)cont;
#endif
    if (tir) return col;
    if (have_refl) col = rt__reflect(ctx, &sf, refl, 1, col);
#ifndef RT_NO_REFRACTION
    if (layers > 1 && (s->features & RT_FEATURE_REFLECTION)) {
        /* the reflections of the layers beneath, each with the filter of those above */
        int k;
        F = rt__layer_filter(&sf, have_refl ? &refl : NULL, rt_rgb(1, 1, 1));
        m = top;
        rt__layer(&s->settings, m, &sf, &pn_top);    /* the layers' normals as in the first pass */
        for (k = 1; k < layers; k++) {
            int r;
            m = &s->materials[m->layer_below - 1];
            rt__layer(&s->settings, m, &sf, &pn_top);
            r = rt__has_reflection(s, sf.fin);
            if (r) {
                refl = rt__reflectivity(&sf, eta_fresnel);
                col = rt__reflect(ctx, &sf, refl, fabsf(rt__grey(F)), col);
            }
            F = rt__layer_filter(&sf, r ? &refl : NULL, F);
        }
    }
#endif
    return col;
}

static rt_color rt__closest_hit_povray(rt_context *ctx, const rt_ray *ray, const rt_hit *hit,
                                       const rt_path *path, void *user)
{
    (void)user;
    return rt_shade_povray(ctx, ray, hit, path);
}

/* The objects whose inside holds the point: POV-Ray starts camera rays inside them. */
static void rt__containers(const rt_scene *s, rt_vec3 p, rt_path *path)
{
    size_t i;
    path->interior_count = 0;
    if (!s->interiors) return;
    for (i = 0; i < s->nobjects && path->interior_count < RT_MAX_INTERIORS; i++) {
        const rt__object *o = &s->objects[i];
        int inside = 0;
        (void)o; (void)p;
#ifndef RT_NO_SPHERES
        if (o->kind == RT__OBJ_SPHERE) {
            const rt__sphere *sp = &s->spheres[o->first];
            rt_vec3 f = rt__sub(p, sp->c);
            inside = rt__dot(f, f) < sp->r * sp->r;
        }
#endif
#ifndef RT_NO_PLANES
        if (o->kind == RT__OBJ_PLANE) {
            const rt__plane *pl = &s->planes[o->first];
            inside = rt__dot(pl->n, p) < pl->d;
        }
#endif
#ifndef RT_NO_USER_GEOMETRY
        if (o->kind == RT__OBJ_USER || o->kind == RT__OBJ_USER_UNBOUNDED) {
            const rt__user *u = o->kind == RT__OBJ_USER ? &s->users[o->first] : &s->uinf[o->first];
            inside = u->d.inside && u->d.inside(u->d.user, p);
        }
#endif
        if (inside) {
            path->interiors[path->interior_count] = (int)i;
            path->interior_materials[path->interior_count++] = o->material;
        }
    }
}

/* The default raygen; 0 where the camera has no ray for (x, y) (*c is then black). */
static int rt__camera_sample(rt_context *ctx, double x, double y, rt_color *c)
{
    rt_ray ray;
    rt_path path;
    *c = rt__black;
    if (!rt_camera_ray(ctx->camera, x, y, ctx->width, ctx->height, &ray)) return 0;
    path = ctx->primary;
    if (!ctx->fixed_origin) rt__containers(ctx->scene, ray.org, &path);
    *c = rt_trace(ctx, &ray, &path);
    return 1;
}

RTDEF rt_color rt_trace_camera(rt_context *ctx, const rt_ray *ray)
{
    rt_path path = ctx->primary;
    rt__containers(ctx->scene, ray->org, &path);
    return rt_trace(ctx, ray, &path);
}

RTDEF void rt_no_ray(rt_context *ctx) { ctx->rt__no_ray = 1; }

static rt_color rt__raygen_camera(rt_context *ctx, double x, double y, void *user)
{
    rt_color c;
    (void)user;
    rt__camera_sample(ctx, x, y, &c);
    return c;
}

RTDEF void rt_context_init(rt_context *ctx, const rt_scene *s, const rt_render_desc *desc)
{
    rt_camera_desc cd;
    memset(ctx, 0, sizeof *ctx);
    ctx->scene = s;
    ctx->width = desc->width;
    ctx->height = desc->height;
    ctx->programs = desc->programs;
    if (!ctx->programs.raygen) ctx->programs.raygen = rt__raygen_camera;
    if (!ctx->programs.closest_hit) ctx->programs.closest_hit = rt__closest_hit_povray;
    if (!ctx->programs.any_hit) ctx->programs.any_hit = rt__any_hit_povray;
    if (!ctx->programs.miss) ctx->programs.miss = rt__miss_background;
    memset(&cd, 0, sizeof cd);
    rt_camera_init(&ctx->default_camera, &cd);
    ctx->camera = desc->camera ? desc->camera : &ctx->default_camera;
    ctx->primary.weight = 1;
    ctx->primary.type = RT_RAY_PRIMARY;
    ctx->fixed_origin = ctx->camera->type != RT_CAMERA_ORTHOGRAPHIC &&
                        ctx->camera->type != RT_CAMERA_CYLINDER_3 && ctx->camera->type != RT_CAMERA_CYLINDER_4;
    rt__containers(s, ctx->camera->location, &ctx->primary);
}

RTDEF rt_color rt_sample(rt_context *ctx, double x, double y)
{
    ctx->stats.samples++;
    return ctx->programs.raygen(ctx, x, y, ctx->programs.user);
}

RTDEF rt_sample_result rt_sample_ex(rt_context *ctx, double x, double y)
{
    rt_sample_result r;
    ctx->stats.samples++;
    if (ctx->programs.raygen == rt__raygen_camera) r.has_ray = rt__camera_sample(ctx, x, y, &r.color);
    else {
        ctx->rt__no_ray = 0;
        r.color = ctx->programs.raygen(ctx, x, y, ctx->programs.user);
        r.has_ray = !ctx->rt__no_ray;
    }
    r.transmit = r.has_ray ? 0.0f : 1.0f;
    return r;
}

/* ---- POV-Ray's antialiasing ---- */
typedef struct rt__aa {
    rt_context *ctx;
    const rt_antialias *a;
    double inv_gamma, jitter;      /* jitter: the amount, 0 for none */
    int depth;
    float *fb;
    int width;
    int wx0, wx1, wy0, wy1;        /* the rectangle to write */
    rt_sample_result *v;           /* method 1: a block and its border; method 2: a grid */
    unsigned char *flag;           /* and per entry: done (1) or traced (2) */
    rt_sample_result *corner;      /* method 2: a block's pixel corners */
    double *enc;                   /* per entry of v and corner: its colour as rt__aa_enc() has it,
                                      kept with the entry because each is compared several times
                                      and the encoding costs two pow() a channel */
} rt__aa;

/* A deterministic jitter in [-0.5, 0.5), a hash of the pixel and the sample's number: the
   same whatever the order of the work. */
static double rt__aa_jitter(uint32_t a, uint32_t b, uint32_t c)
{
    uint32_t h = a * 0x9e3779b1u ^ (b + 0x7f4a7c15u) * 0x85ebca77u ^ (c + 0x165667b1u) * 0xc2b2ae3du;
    h ^= h >> 15; h *= 0x2c1b3c6du; h ^= h >> 12; h *= 0x297a2d39u; h ^= h >> 15;
    return h / 4294967296.0 - 0.5;
}

static double rt__aa_enc(const rt__aa *A, float v)
{
    double l = A->a->to_linear ? A->a->to_linear(v, A->a->to_linear_user) : (double)v;
    return l > 0 ? pow(l, A->inv_gamma) : 0;
}

/* an entry of v or corner was written: its encoding */
static void rt__aa_encode(rt__aa *A, const rt_sample_result *p)
{
    double *e = A->enc + 3 * (size_t)(p - A->v);
    e[0] = rt__aa_enc(A, p->color.r);
    e[1] = rt__aa_enc(A, p->color.g);
    e[2] = rt__aa_enc(A, p->color.b);
}

/* the antialiasing difference >= threshold, of two entries of v */
static int rt__aa_differ(const rt__aa *A, const rt_sample_result *p, const rt_sample_result *q)
{
    const double *a = A->enc + 3 * (size_t)(p - A->v), *b = A->enc + 3 * (size_t)(q - A->v);
    double d = fabs(a[0] - b[0]) + fabs(a[1] - b[1]) + fabs(a[2] - b[2]) + fabs(p->transmit - q->transmit);
    return d >= A->a->threshold;
}

static void rt__aa_put(rt__aa *A, int x, int y, rt_color c)
{
    if (x >= A->wx0 && x < A->wx1 && y >= A->wy0 && y < A->wy1) {
        float *p = A->fb + ((size_t)y * A->width + x) * 3;
        p[0] = c.r; p[1] = c.g; p[2] = c.b;
    }
}

/* Method 1's supersampling of pixel (px, py): n x n samples around the centre, averaged
   with it (*v). */
static void rt__aa_supersample(rt__aa *A, int px, int py, rt_sample_result *v)
{
    int n = A->depth, i, j;
    double h = 0.5 - 1.0 / (2 * n), r = v->color.r, g = v->color.g, b = v->color.b, t = v->transmit;
    for (j = 0; j < n; j++)
        for (i = 0; i < n; i++) {
            double dx = -h + (double)i / n, dy = -h + (double)j / n;
            rt_sample_result s;
            if (A->jitter > 0) {
                uint32_t k = (uint32_t)(j * n + i);
                dx += rt__aa_jitter((uint32_t)px, (uint32_t)py, 2 * k) * A->jitter / n;
                dy += rt__aa_jitter((uint32_t)px, (uint32_t)py, 2 * k + 1) * A->jitter / n;
            }
            s = rt_sample_ex(A->ctx, px + 0.5 + dx, py + 0.5 + dy);
            r += s.color.r; g += s.color.g; b += s.color.b; t += s.transmit;
        }
    n = n * n + 1;
    v->color = rt_rgb((float)(r / n), (float)(g / n), (float)(b / n));
    v->transmit = (float)(t / n);
    rt__aa_encode(A, v);
}

/* Method 1 on the block at (x0, y0) of bw x bh pixels */
static void rt__aa_block1(rt__aa *A, int x0, int y0, int bw, int bh)
{
    int W = bw + 1, i, j;
    rt_sample_result *v = A->v;
    unsigned char *done = A->flag;
    /* the row above and the column left of the block, at pixel centres, taken as final */
    for (i = 0; i < bw; i++) {
        v[i + 1] = rt_sample_ex(A->ctx, x0 + i + 0.5, y0 - 0.5);
        rt__aa_encode(A, &v[i + 1]);
        done[i + 1] = 1;
    }
    for (j = 0; j < bh; j++) {
        v[(j + 1) * W] = rt_sample_ex(A->ctx, x0 - 0.5, y0 + j + 0.5);
        rt__aa_encode(A, &v[(j + 1) * W]);
        done[(j + 1) * W] = 1;
    }
    for (j = 0; j < bh; j++)
        for (i = 0; i < bw; i++) {
            size_t k = (size_t)(j + 1) * W + i + 1;
            rt_sample_result *p = &v[k];
            int ld, td;
            *p = rt_sample_ex(A->ctx, x0 + i + 0.5, y0 + j + 0.5);
            rt__aa_encode(A, p);
            done[k] = 0;
            ld = rt__aa_differ(A, p - 1, p);
            td = rt__aa_differ(A, p - W, p);
            if (ld && !done[k - 1]) { rt__aa_supersample(A, x0 + i - 1, y0 + j, p - 1); done[k - 1] = 1; }
            if (td && !done[k - W]) { rt__aa_supersample(A, x0 + i, y0 + j - 1, p - W); done[k - W] = 1; }
            if (ld || td) { rt__aa_supersample(A, x0 + i, y0 + j, p); done[k] = 1; }
        }
    for (j = 0; j < bh; j++)
        for (i = 0; i < bw; i++) rt__aa_put(A, x0 + i, y0 + j, v[(size_t)(j + 1) * W + i + 1].color);
}

/* Method 2: point (a, b) of pixel (px, py)'s grid of g x g cells; a square's centre is
   jittered, corners and edge midpoints are not. */
static const rt_sample_result *rt__aa_point(rt__aa *A, int px, int py, int g, int a, int b, int centre)
{
    size_t k = (size_t)b * (g + 1) + a;
    if (!A->flag[k]) {
        double x = px + (double)a / g, y = py + (double)b / g;
        if (centre && A->jitter > 0) {
            double s = A->jitter / ((1 << A->depth) + 1);
            x += rt__aa_jitter((uint32_t)px, (uint32_t)py, (uint32_t)(2 * k)) * s;
            y += rt__aa_jitter((uint32_t)px, (uint32_t)py, (uint32_t)(2 * k + 1)) * s;
        }
        A->v[k] = rt_sample_ex(A->ctx, x, y);
        rt__aa_encode(A, &A->v[k]);
        A->flag[k] = 1;
    }
    return &A->v[k];
}

/* The mean over the square at (a, b) of size cells, refined down to level 0 */
static void rt__aa_subdivide(rt__aa *A, int px, int py, int g, int a, int b, int size, int level, double acc[4])
{
    const rt_sample_result *c[4];
    int i, j, refine = 0;
    c[0] = rt__aa_point(A, px, py, g, a, b, 0);
    c[1] = rt__aa_point(A, px, py, g, a + size, b, 0);
    c[2] = rt__aa_point(A, px, py, g, a, b + size, 0);
    c[3] = rt__aa_point(A, px, py, g, a + size, b + size, 0);
    if (level > 0)
        for (i = 0; i < 4 && !refine; i++)
            for (j = i + 1; j < 4 && !refine; j++) refine = rt__aa_differ(A, c[i], c[j]);
    if (refine) {
        double sub[4][4];
        int h = size / 2, k;
        rt__aa_point(A, px, py, g, a + h, b + h, 1);
        for (k = 0; k < 4; k++) rt__aa_subdivide(A, px, py, g, a + (k & 1) * h, b + (k >> 1) * h, h, level - 1, sub[k]);
        for (k = 0; k < 4; k++) for (i = 0; i < 4; i++) acc[i] = (k ? acc[i] : 0) + sub[k][i] / 4;
        return;
    }
    acc[0] = (c[0]->color.r + c[1]->color.r + c[2]->color.r + c[3]->color.r) / 4.0;
    acc[1] = (c[0]->color.g + c[1]->color.g + c[2]->color.g + c[3]->color.g) / 4.0;
    acc[2] = (c[0]->color.b + c[1]->color.b + c[2]->color.b + c[3]->color.b) / 4.0;
    acc[3] = (c[0]->transmit + c[1]->transmit + c[2]->transmit + c[3]->transmit) / 4.0;
}

/* entry k of v becomes a copy of *p, its encoding with it */
static void rt__aa_copy(rt__aa *A, size_t k, const rt_sample_result *p)
{
    A->v[k] = *p;
    memcpy(A->enc + 3 * k, A->enc + 3 * (size_t)(p - A->v), 3 * sizeof *A->enc);
}

/* Method 2 on the pixels at (x0, y0), bw x bh: a pixel depends on its own square only */
static void rt__aa_block2(rt__aa *A, int x0, int y0, int bw, int bh)
{
    int g = 1 << (A->depth - 1), i, j;
    size_t n = (size_t)(g + 1) * (g + 1), G = (size_t)g * (g + 1);
    rt_sample_result *corner = A->corner;
    /* the pixel corners, traced once and copied into each pixel's grid */
    for (j = 0; j <= bh; j++)
        for (i = 0; i <= bw; i++) {
            corner[j * (bw + 1) + i] = rt_sample_ex(A->ctx, x0 + i, y0 + j);
            rt__aa_encode(A, &corner[j * (bw + 1) + i]);
        }
    for (j = 0; j < bh; j++)
        for (i = 0; i < bw; i++) {
            double acc[4];
            memset(A->flag, 0, n);
            rt__aa_copy(A, 0, &corner[j * (bw + 1) + i]);
            rt__aa_copy(A, g, &corner[j * (bw + 1) + i + 1]);
            rt__aa_copy(A, G, &corner[(j + 1) * (bw + 1) + i]);
            rt__aa_copy(A, G + g, &corner[(j + 1) * (bw + 1) + i + 1]);
            A->flag[0] = A->flag[g] = A->flag[G] = A->flag[G + g] = 1;
            rt__aa_subdivide(A, x0 + i, y0 + j, g, 0, 0, g, A->depth - 1, acc);
            rt__aa_put(A, x0 + i, y0 + j, rt_rgb((float)acc[0], (float)acc[1], (float)acc[2]));
        }
}

static int rt__aa_valid(const rt_antialias *a, int height)
{
    if (a->method < 0 || a->method > 2) return 0;
    if (a->method == 0) return 1;
    return !(a->threshold != a->threshold) && a->depth >= 0 && a->depth <= 9 && a->jitter_amount >= 0 &&
           a->jitter_amount <= 1 && a->gamma >= 0 && a->gamma <= 1e30 && a->block_size >= 0 &&
           a->block_size <= 1 << 20 && ((a->rect_begin == 0 && a->rect_end == 0) ||
           (a->rect_begin >= 0 && a->rect_begin < a->rect_end && a->rect_end <= height));
}

/* Antialiasing of columns [x0, x1) and rows [y0, y1), which lie in the blocks' rows */
static rt_result rt__aa_render(const rt_scene *s, rt_context *ctx, const rt_render_desc *desc, int x0, int x1,
                               int y0, int y1)
{
    const rt_antialias *a = &desc->antialias;
    rt__aa A;
    int bs = a->block_size ? a->block_size : 32, r0 = a->rect_begin, r1 = a->rect_end, bx, by;
    size_t nb, nv, g1;
    if (r0 == 0 && r1 == 0) r1 = desc->height;
    if (y0 < r0 || y1 > r1) return RT_ERROR_INVALID_ARGUMENT;
    memset(&A, 0, sizeof A);
    A.ctx = ctx;
    A.a = a;
    A.depth = a->depth ? a->depth : 3;
    A.inv_gamma = 1 / (a->gamma > 0 ? a->gamma : 2.5);
    A.jitter = !a->jitter ? 0 : a->jitter_amount > 0 ? a->jitter_amount : 1;
    A.fb = desc->framebuffer;
    A.width = desc->width;
    A.wx0 = x0; A.wx1 = x1; A.wy0 = y0; A.wy1 = y1;
    if (y0 >= y1 || x0 >= x1) return RT_OK;
    /* a block and its border (method 1), or a pixel's grid and a block's corners (method 2) */
    nb = ((size_t)(bs < desc->width ? bs : desc->width) + 1) * ((size_t)(bs < r1 - r0 ? bs : r1 - r0) + 1);
    g1 = ((size_t)1 << (A.depth - 1)) + 1;
    nv = a->method == 2 ? g1 * g1 : nb;
    A.v = (rt_sample_result *)rt__alloc(&s->al, (nv + (a->method == 2 ? nb : 0)) * sizeof *A.v);
    A.flag = (unsigned char *)rt__alloc(&s->al, nv);
    A.enc = (double *)rt__alloc(&s->al, 3 * (nv + (a->method == 2 ? nb : 0)) * sizeof *A.enc);
    if (!A.v || !A.flag || !A.enc) {
        rt__free(&s->al, A.v);
        rt__free(&s->al, A.flag);
        rt__free(&s->al, A.enc);
        return RT_ERROR_OUT_OF_MEMORY;
    }
    A.corner = A.v + nv;
    for (by = r0 + (y0 - r0) / bs * bs; by < y1; by += bs)
        for (bx = x0 / bs * bs; bx < x1; bx += bs) {
            int bw = desc->width - bx < bs ? desc->width - bx : bs, bh = r1 - by < bs ? r1 - by : bs;
            if (a->method == 1) rt__aa_block1(&A, bx, by, bw, bh);
            else {              /* only the pixels wanted: method 2 has no blocks */
                int cx0 = bx > x0 ? bx : x0, cy0 = by > y0 ? by : y0;
                int cx1 = bx + bw < x1 ? bx + bw : x1, cy1 = by + bh < y1 ? by + bh : y1;
                rt__aa_block2(&A, cx0, cy0, cx1 - cx0, cy1 - cy0);
            }
        }
    rt__free(&s->al, A.v);
    rt__free(&s->al, A.flag);
    rt__free(&s->al, A.enc);
    return RT_OK;
}

RTDEF rt_result rt_render(const rt_scene *s, const rt_render_desc *desc)
{
    rt_context ctx;
    rt_result res = RT_OK;
    int x, y, x0, x1, y0, y1, n, i, j;
    double t0 = RT_SECONDS();
    if (!s || !desc || !desc->framebuffer || desc->width <= 0 || desc->height <= 0 ||
        desc->width > 1 << 20 || desc->height > 1 << 20 || desc->samples < 0 || desc->samples > 256 ||
        !rt__aa_valid(&desc->antialias, desc->height))
        return RT_ERROR_INVALID_ARGUMENT;
    if (!s->committed) return RT_ERROR_NOT_COMMITTED;
    y0 = desc->row_begin; y1 = desc->row_end;
    if (y0 == 0 && y1 == 0) y1 = desc->height;
    if (y0 < 0 || y1 > desc->height || y0 > y1) return RT_ERROR_INVALID_ARGUMENT;
    x0 = desc->col_begin; x1 = desc->col_end;
    if (x0 == 0 && x1 == 0) x1 = desc->width;
    if (x0 < 0 || x1 > desc->width || x0 > x1) return RT_ERROR_INVALID_ARGUMENT;
    rt_context_init(&ctx, s, desc);
    if (desc->shadow_cache) memcpy(ctx.rt__occluder, desc->shadow_cache, sizeof ctx.rt__occluder);
    n = desc->samples > 1 ? desc->samples : 1;
    if (desc->antialias.method) res = rt__aa_render(s, &ctx, desc, x0, x1, y0, y1);
    else
        for (y = y0; y < y1; y++) {
            float *row = desc->framebuffer + (size_t)y * desc->width * 3;
            for (x = x0; x < x1; x++) {
                double r = 0, g = 0, b = 0;
                for (j = 0; j < n; j++)
                    for (i = 0; i < n; i++) {
                        rt_color c = rt_sample(&ctx, x + (i + 0.5) / n, y + (j + 0.5) / n);
                        r += c.r; g += c.g; b += c.b;
                    }
                row[3 * x] = (float)(r / (n * n)); row[3 * x + 1] = (float)(g / (n * n));
                row[3 * x + 2] = (float)(b / (n * n));
            }
        }
    if (desc->shadow_cache) memcpy(desc->shadow_cache, ctx.rt__occluder, sizeof ctx.rt__occluder);
    if (desc->stats) {
        rt_stats *st = desc->stats;
        for (i = 0; i < RT_RAY_TYPES; i++) st->rays[i] += ctx.stats.rays[i];
        st->nodes_visited += ctx.stats.nodes_visited;
        st->prims_tested += ctx.stats.prims_tested;
        st->samples += ctx.stats.samples;
        st->build_seconds = s->build_seconds;
        st->render_seconds += RT_SECONDS() - t0;
    }
    return res;
}

/* ---- image files: written to path.tmp, then renamed, so they are whole or absent ---- */
static rt_result rt__write_file(const char *path, const float *rgb, int w, int h, int pfm)
{
    char tmp[4096];
    FILE *f;
    int x, y, ok;
    size_t len;
    if (!path || !rgb || w <= 0 || h <= 0) return RT_ERROR_INVALID_ARGUMENT;
    len = strlen(path);
    if (len + 5 > sizeof tmp) return RT_ERROR_INVALID_ARGUMENT;
    memcpy(tmp, path, len);
    memcpy(tmp + len, ".tmp", 5);
    f = fopen(tmp, "wb");
    if (!f) return RT_ERROR_IO;
    ok = fprintf(f, pfm ? "PF\n%d %d\n-1.0\n" : "P6\n%d %d\n255\n", w, h) > 0;
    for (y = 0; ok && y < h; y++) {
        /* PFM stores the bottom row first, little-endian */
        const float *row = rgb + (size_t)(pfm ? h - 1 - y : y) * w * 3;
        for (x = 0; ok && x < 3 * w; x++) {
            if (pfm) {
                uint32_t b;
                unsigned char o[4];
                memcpy(&b, &row[x], 4);
                o[0] = (unsigned char)b; o[1] = (unsigned char)(b >> 8);
                o[2] = (unsigned char)(b >> 16); o[3] = (unsigned char)(b >> 24);
                ok = fwrite(o, 1, 4, f) == 4;
            } else {
                double v = row[x];
                v = v > 0.0031308 ? 1.055 * pow(v, 1 / 2.4) - 0.055 : 12.92 * v;
                v = v < 0 ? 0 : v > 1 ? 1 : v;   /* NaN stays NaN and becomes 0 below */
                ok = fputc(v == v ? (int)floor(v * 255 + 0.5) : 0, f) != EOF;
            }
        }
    }
    ok = (fclose(f) == 0) && ok;
    if (!ok || rename(tmp, path) != 0) {
        remove(tmp);
        return RT_ERROR_IO;
    }
    return RT_OK;
}

RTDEF rt_result rt_write_ppm(const char *path, const float *rgb, int width, int height)
{
    return rt__write_file(path, rgb, width, height, 0);
}

RTDEF rt_result rt_write_pfm(const char *path, const float *rgb, int width, int height)
{
    return rt__write_file(path, rgb, width, height, 1);
}

#endif /* RT_IMPLEMENTATION_DONE */
#endif /* RT_IMPLEMENTATION */

/*
------------------------------------------------------------------------------
MIT License

Copyright (c) 2026 the rt authors

Permission is hereby granted, free of charge, to any person obtaining a copy of
this software and associated documentation files (the "Software"), to deal in
the Software without restriction, including without limitation the rights to
use, copy, modify, merge, publish, distribute, sublicense, and/or sell copies
of the Software, and to permit persons to whom the Software is furnished to do
so, subject to the following conditions:

The above copyright notice and this permission notice shall be included in all
copies or substantial portions of the Software.

THE SOFTWARE IS PROVIDED "AS IS", WITHOUT WARRANTY OF ANY KIND, EXPRESS OR
IMPLIED, INCLUDING BUT NOT LIMITED TO THE WARRANTIES OF MERCHANTABILITY,
FITNESS FOR A PARTICULAR PURPOSE AND NONINFRINGEMENT. IN NO EVENT SHALL THE
AUTHORS OR COPYRIGHT HOLDERS BE LIABLE FOR ANY CLAIM, DAMAGES OR OTHER
LIABILITY, WHETHER IN AN ACTION OF CONTRACT, TORT OR OTHERWISE, ARISING FROM,
OUT OF OR IN CONNECTION WITH THE SOFTWARE OR THE USE OR OTHER DEALINGS IN THE
SOFTWARE.
------------------------------------------------------------------------------
*/
