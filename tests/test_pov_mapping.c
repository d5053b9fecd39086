/* The scene reader's texture selection through build/rt against fresh POV-Ray renders, pixel
   by pixel:
   - interior_texture: the texture where a ray meets a surface from behind its normal (the
     outward normal of the solid, turned by inverse and for difference's subtracted objects;
     a mesh's triangle normal, the interpolated one of smooth mesh triangles), on spheres,
     planes, triangles, meshes, boxes and CSG; handed down like texture (a child's own
     texture keeps the interior texture handed down); layered and texture_map interior
     textures; shadow rays filtered by the side they cross; the interior's ior on both sides;
   - tiles { texture tile2 texture }: a checker of two (layered) textures, with transforms;
   - uv_mapping pigments on mesh2 with uv_vectors (with uv_indices and without): the
     corners' uv interpolated with the hit's barycentrics, only the pigment's own transforms
     applied (not the texture's, not the object's); uv_mapping normals (a texture's, a normal's
     own, a normal_map's), their patterns at the uv; mesh {}'s triangles with uv_vectors;
   at least 99.9 % of the pixels within one half-float step.

   build/rt must exist (make builds it first); RT_BIN names another. */
#define _POSIX_C_SOURCE 200809L
#include "rt.h"
#include "rt_image.h"
#include "check.h"
#include "povray.h"
#include "rt_run.h"
#include "pov_compare.h"

#include <stdio.h>
#include <string.h>

static const char stage[] =
    "#version 3.7;\n"
    "global_settings { assumed_gamma 1.0 }\n"
    "camera { location <0.3, 2.1, -4.7> look_at <0, 0.2, 0> }\n"
    "light_source { <3.1, 6.3, -4.2> rgb 1 }\n"
    "plane { y, -1.01 pigment { checker rgb 0.9, rgb <0.2, 0.3, 0.6> scale 0.71 } }\n"
    "#declare Out = texture { pigment { rgb <1, 0.4, 0.2> } finish { phong 0.6 } }\n"
    "#declare In = texture { pigment { rgb <0.2, 0.7, 1> } normal { bumps 0.6 scale 0.1 } }\n"
    /* the front of an object cut away, so that its inside shows */
    "#declare Cut = box { <-5, -5, -5>, <5, 5, -0.2> inverse }\n";

static const struct {
    const char *label;
    const char *object;            /* objects in stage */
} cases[] = {
    {"interior_texture: a sphere, clipped; an inverse sphere",
     "sphere { <-1, 0, 0>, 0.9 texture { Out } interior_texture { In } clipped_by { object { Cut } } }\n"
     "sphere { <1.1, 0, 0>, 0.9 inverse texture { Out } interior_texture { In } clipped_by { object { Cut } } }\n"},
    {"interior_texture: handed down a union to children with their own texture",
     "union { sphere { <-1, 0, 0>, 0.9 clipped_by { object { Cut } } }\n"
     "  box { <0.3, -0.9, -0.6>, <1.9, 0.9, 0.6> texture { pigment { rgb <1, 1, 0.3> } } clipped_by { object { Cut } } }\n"
     "  texture { Out } interior_texture { In } }\n"},
    {"interior_texture: difference (the cut surfaces), intersection with an inverse plane",
     "difference { box { <-1.9, -0.9, -0.8>, <-0.1, 0.9, 0.8> } sphere { <-1, 0.3, -0.8>, 0.7 }\n"
     "  cylinder { <-1.9, -0.5, -0.3>, <-0.1, -0.5, -0.3>, 0.25 texture { Out }\n"
     "    interior_texture { pigment { rgb <1, 0, 1> } } }\n"
     "  texture { Out } interior_texture { In } }\n"
     "intersection { sphere { <1, 0, 0>, 0.9 } plane { z, 0 inverse } texture { Out } interior_texture { In } }\n"
     "merge { sphere { <1, 0, -1.2>, 0.3 } sphere { <1.3, 0, -1.2>, 0.3 } texture { Out } interior_texture { In }\n"
     "  clipped_by { plane { z, -1.2 inverse } } }\n"},
    {"interior_texture: planes from both sides, an inverse plane",
     "plane { z, 1.5 texture { Out } interior_texture { In } }\n"
     "plane { -x, 1.6 texture { Out } interior_texture { In } }\n"
     "plane { x, -1.8 inverse texture { Out } interior_texture { In } }\n"},
    {"interior_texture: triangles, a mesh, smooth mesh triangles with turned normals",
     "triangle { <-2, -1, 0>, <-1, 1, 0>, <-0.2, -1, 0> texture { Out } interior_texture { In } }\n"
     "triangle { <-0.1, -1, 0>, <0.7, 1, 0>, <-0.9, 1, 0> texture { Out } interior_texture { In } }\n"
     "mesh { triangle { <0.2, -1, 0>, <1, 1, 0>, <1.8, -1, 0> }\n"
     "  triangle { <1.9, -1, 0>, <1.1, 1, 0>, <2.7, 1, 0> }\n"
     "  smooth_triangle { <0.2, -1, -1>, <0.3, 0.2, 1>, <1, 0.6, -1>, <0, 0.1, 1>, <1.8, -1, -1>, <-0.2, 0.3, 1> }\n"
     "  texture { Out } interior_texture { In } }\n"},
    {"interior_texture: layered and texture_map interior textures",
     "sphere { <-1, 0, 0>, 0.9 texture { Out } clipped_by { object { Cut } }\n"
     "  interior_texture { pigment { rgb <0.2, 0.7, 1> } } interior_texture { pigment { gradient y color_map {\n"
     "    [0 rgbt <1, 1, 1, 1>] [0.5 rgbt <1, 1, 1, 1>] [0.5 rgb <1, 0, 0>] [1 rgb <1, 0, 0>] } scale 0.4 } } }\n"
     "sphere { <1.1, 0, 0>, 0.9 texture { Out } clipped_by { object { Cut } }\n"
     "  interior_texture { checker texture { In } texture { pigment { rgb <0, 1, 0> } } scale 0.3 } }\n"},
    {"interior_texture: shadows through both sides, the interior's ior",
     "sphere { <-1, 0, 0>, 0.9 texture { pigment { rgbf <1, 0.6, 0.2, 0.8> } }\n"
     "  interior_texture { pigment { rgbf <0.2, 0.6, 1, 0.7> } } }\n"
     "sphere { <1.1, 0, 0>, 0.9 texture { pigment { rgbf <1, 1, 1, 0.9> } finish { phong 0.5 } }\n"
     "  interior_texture { pigment { rgbt <0.3, 1, 0.3, 0.6> } } interior { ior 1.4 } }\n"},
    {"tiles: two textures in a checker, layered tiles, transforms, a declared texture",
     "#declare Tiles = texture { tiles { texture { Out } tile2 texture { pigment { rgb <0.1, 0.2, 0.3> } finish { reflection 0.3 } }\n"
     "  texture { pigment { gradient x color_map { [0.5 rgbt 1] [0.5 rgb <1, 1, 0>] } scale 0.2 } } } scale 0.6 rotate y * 30 }\n"
     "box { <-2, -1, -1>, <-0.1, 0.4, 1> texture { Tiles } }\n"
     "sphere { <1, 0, 0>, 0.9 texture { tiles { texture { In } tile2 texture { pigment { rgbf <1, 1, 1, 0.8> } } }\n"
     "  scale 0.5 translate 0.1 } interior { ior 1.3 } }\n"
     "plane { -z, -2 texture { tiles { texture { In } tile2 texture { pigment { rgb 1 } } } scale 0.3 }\n"
     "  interior_texture { tiles { texture { pigment { rgb <1, 0, 0> } } tile2 texture { In } } } }\n"},
    {"uv_mapping: mesh2 uv_vectors with uv_indices and without, the pigment's own transforms only",
     "#declare M = mesh2 { vertex_vectors { 5, <-1, -1, 0>, <1, -1, 0>, <1, 1, 0>, <-1, 1, 0>, <0, 0, -0.6> }\n"
     "  uv_vectors { 5, <0, 0>, <1, 0>, <1, 1>, <0, 1>, <0.5, 0.5> }\n"
     "  face_indices { 4, <0, 1, 4>, <1, 2, 4>, <2, 3, 4>, <3, 0, 4> } }\n"
     "#declare N = mesh2 { vertex_vectors { 4, <-1, -1, 0>, <1, -1, 0>, <1, 1, 0>, <-1, 1, 0> }\n"
     "  normal_vectors { 4, <-0.3, -0.3, -1>, <0.3, -0.3, -1>, <0.3, 0.3, -1>, <-0.3, 0.3, -1> }\n"
     "  uv_vectors { 3, <0, 0>, <2, 0.5>, <0.3, 1.7> }\n"
     "  face_indices { 2, <0, 1, 2>, <0, 2, 3> } uv_indices { 2, <0, 1, 2>, <2, 1, 0> } }\n"
     "#declare UV = texture { pigment { uv_mapping spiral2 8 color_map { [0.5 rgb <0.2, 0, 0>] [0.5 rgb 1] } scale 0.3\n"
     "  translate <0.5, 0.5, 0> } finish { phong 0.5 } }\n"
     "object { M texture { UV scale 3 } rotate x * 60 rotate y * 20 translate <-1.1, 0, 0> }\n"
     "object { N texture { pigment { uv_mapping checker rgb <0, 0.4, 1>, rgb 1 scale 0.25 } } scale 0.8 rotate x * 50\n"
     "  translate <1.1, 0, 0> }\n"},
    /* the perturbation is the pattern's in uv space, added to the world normal (a normal's
       own uv_mapping) or to the normal in the frame of the transforms given to a uv-mapped
       texture after it (here a union's scale and rotations, not its children's own) */
    {"uv_mapping normals: a texture's (quilted, balcony's table cloth), a normal's own, a normal_map's",
     "#declare M = mesh2 { vertex_vectors { 5, <-1, -1, 0>, <1, -1, 0>, <1, 1, 0>, <-1, 1, 0>, <0, 0, -0.6> }\n"
     "  uv_vectors { 5, <0, 0>, <1, 0>, <1, 1>, <0, 1>, <0.5, 0.5> }\n"
     "  face_indices { 4, <0, 1, 4>, <1, 2, 4>, <2, 3, 4>, <3, 0, 4> } }\n"
     "union { object { M scale <1.1, 0.7, 1> rotate 10*z } object { M scale 0.3 translate <0.8, 0.8, -0.5> }\n"
     "  texture { uv_mapping pigment { rgb <1, 0.8, 0.6> } finish { phong 0.6 } normal { quilted 0.9 scale 0.12 } rotate 20*z }\n"
     "  scale <0.9, 1.3, 0.8> rotate x * 60 rotate y * 20 translate <-1.3, 0.1, 0> }\n"
     "object { M texture { pigment { rgb <0.6, 0.9, 1> } finish { phong 0.6 } normal { uv_mapping bumps 0.8 scale 0.07 } }\n"
     "  scale 0.8 rotate x * 50 translate <0.4, 0.2, 0> }\n"
     "mesh { triangle { <-1, -1, 0>, <1, -1, 0>, <0, 1.2, 0> uv_vectors <0, 0>, <1, 0.2>, <0.3, 1> }\n"
     "  uv_mapping texture { pigment { rgb 1 } normal { gradient x normal_map { [0.5 ripples 1 scale 0.05] [0.5 dents 2 scale 0.1] } scale 0.5 } }\n"
     "  scale 0.7 rotate x * 40 translate <1.7, 0, 0> }\n"},
};

static void test_interior_texture(void)
{
    int i;
    if (!povray_needed()) return;
    printf("interior_texture, tiles and uv_mapping, no antialiasing:\n");
    for (i = 0; i < (int)(sizeof cases / sizeof *cases); i++) {
        char scene[8192];
        pov_compare_opts o;
        o.w = 160; o.h = 120; o.rt_options = NULL; o.exact = 0; o.threads = 0;
        snprintf(scene, sizeof scene, "%s%s", stage, cases[i].object);
        pov_compare(cases[i].label, scene, o);
    }
}

int main(int argc, char **argv)
{
    if (pov_compare_begin(argc, argv, "mapping")) {
        RUN(test_interior_texture);
        rt_run_end();
    }
    return check_summary("pov_mapping");
}
