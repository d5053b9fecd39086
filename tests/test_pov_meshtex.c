/* Textures per mesh triangle (validate/pov/meshtex.c) through build/rt against fresh POV-Ray
   renders, pixel by pixel: mesh2's texture_list with one or three texture indices per face
   (three: the textures blended across the face by POV-Ray's corner weights) and faces with
   none (the mesh's own texture, or the one handed down by a union); mesh {}'s triangle and
   smooth_triangle textures (texture { T }, texture_list { T1 T2 T3 }); the textures moved with
   the mesh and with a copy of it (object { M transforms }); uv_mapping in a texture (the rest
   of the texture seen at the uv, its transforms in uv space), listed or the mesh's own;
   see-through textures and their shadows; a mesh so small in its own space that POV-Ray's
   weights fall back to their degenerate cases. Bad lists and indices are refused at their
   place.

   build/rt must exist (make builds it first); RT_BIN names another. The bar: at least
   99.9 % of the pixels within one half-float step of POV-Ray's. */
#define _POSIX_C_SOURCE 200809L
#include "rt.h"
#include "rt_image.h"
#include "check.h"
#include "povray.h"
#include "rt_run.h"
#include "pov_compare.h"

#include <stdio.h>
#include <string.h>

#define W 96
#define H 72

#define TEXS                                                                                       \
    "#declare TR = texture { pigment { rgb <1, 0.15, 0.1> } finish { Hi } };\n"                    \
    "#declare TG = texture { pigment { checker rgb <0.1, 0.9, 0.2>, rgb 0.25 scale 0.23 } };\n"    \
    "#declare TB = texture { pigment { gradient y color_map { [0 rgb <0.1, 0.2, 1>] [1 rgb 1] } } finish { reflection 0.2 } };\n"

#define FAN                                                                                        \
    "  vertex_vectors { 6, <-1.2, -0.4, 0>, <1.1, -0.5, 0.2>, <0.1, 1.5, 0.3>, <-0.6, -1, -0.4>, <0.8, -1, -0.6>, <-1.6, 1, 0.4> }\n"

static const struct { const char *label, *object; } cases[] = {
    {"mesh2: one texture, three, none (the mesh's own); turned, moved",
     "mesh2 {\n" FAN
     "  texture_list { 3, texture { TR }, texture { TG }, texture { TB } }\n"
     "  face_indices { 4, <0, 1, 2>, 0, 1, 2, <0, 3, 1>, 1, <3, 4, 1>, <5, 0, 2>, 2 }\n"
     "  pigment { rgb <1, 1, 0.3> } rotate y * 25 translate 0.1 * x }"},
    {"mesh2 without a texture of its own: the union's; the textures scaled with the mesh",
     "union { mesh2 {\n" FAN
     "  texture_list { 2, texture { TG } texture { TB } }\n"
     "  face_indices { 4, <0, 1, 2>, 1, 0, 0, <0, 3, 1>, <3, 4, 1>, 0, <5, 0, 2>, 0, 1, 1 }\n"
     "  scale <1.2, 0.9, 1> rotate -x * 20 } texture { TR } }"},
    {"mesh {}: triangle and smooth_triangle textures, a list of three, none",
     "mesh {\n"
     "  triangle { <-1.8, 0, 0.5>, <-0.6, 0, 0.5>, <-1.3, 1.3, 0.5> texture_list { TB TR TG } }\n"
     "  triangle { <1.8, 0, 0.5>, <0.6, 0, 0.5>, <1.5, 1.3, 0.5> texture { TG } }\n"
     "  smooth_triangle { <1.8, 0, 0.5>, y, <1.8, 1.3, 0.5>, x, <1.5, 1.3, 0.5>, z texture_list { TR, TG, TB } }\n"
     "  triangle { <-1.8, -0.5, 0.2>, <1.8, -0.5, 0.2>, <0, -1, -0.6> }\n"
     "  triangle { <-0.6, 0, 0.5>, <0.6, 0, 0.5>, <0, 1.2, 0.5> texture { TR } }\n"
     "  texture { pigment { rgb 0.8 } } }"},
    {"copies of a declared mesh, each moved: its textures move with it",
     "#declare M = mesh2 {\n" FAN
     "  texture_list { 3, texture { TR }, texture { TG }, texture { TB } }\n"
     "  face_indices { 4, <0, 1, 2>, 2, 1, 0, <0, 3, 1>, 0, 2, 1, <3, 4, 1>, 1, <5, 0, 2>, 1, 2, 0 } };\n"
     "object { M scale 0.6 translate <-1, 0.3, 0> }\n"
     "object { M scale 0.6 rotate y * 60 translate <1, 0.3, 0> }"},
    {"uv_mapping in a texture (mesh2 with uv_vectors): listed, the mesh's own; turned in uv space after it",
     "mesh2 {\n" FAN
     "  uv_vectors { 6, <0, 0>, <1, 0>, <0.5, 1>, <0, 1>, <1, 1>, <0.2, 0.7> }\n"
     "  texture_list { 2, texture { uv_mapping pigment { checker rgb <1, 0.5, 0>, rgb 0.1 scale 0.2 } rotate z * 30 }, texture { TB } }\n"
     "  face_indices { 4, <0, 1, 2>, 0, <0, 3, 1>, 0, 1, 0, <3, 4, 1>, <5, 0, 2>, 0 }\n"
     "  texture { uv_mapping pigment { radial frequency 4 color_map { [0.5 rgb <0.2, 0.4, 1>] [0.5 rgb 0.9] } }\n"
     "    finish { Hi } translate <0.5, 0.5, 0> } scale 1.1 rotate y * 30 }"},
    {"see-through listed textures: their shadows blended too",
     "mesh2 {\n" FAN
     "  texture_list { 3, texture { pigment { rgbf <1, 0.3, 0.3, 0.8> } }, texture { pigment { rgbt <0.3, 1, 0.3, 0.6> } }, texture { TR } }\n"
     "  face_indices { 4, <0, 1, 2>, 0, 1, 2, <0, 3, 1>, 1, <3, 4, 1>, 2, 1, 0, <5, 0, 2>, 0 } translate 0.2 * y }"},
    {"a mesh tiny in its own space (POV-Ray's degenerate weights: 568 pixels otherwise), scaled up",
     "mesh2 { vertex_vectors { 4, <-1.2e-3, -0.4e-3, 0>, <1.1e-3, -0.5e-3, 0.2e-3>, <0.1e-3, 1.5e-3, 0.3e-3>, <-0.6e-3, -1e-3, -0.4e-3> }\n"
     "  texture_list { 3, texture { TR scale 1e-3 }, texture { TG scale 1e-3 }, texture { TB scale 1e-3 } }\n"
     "  face_indices { 2, <0, 1, 2>, 0, 1, 2, <0, 3, 1>, 2, 0, 1 } scale 1000 }"},};

static void test_meshtex_vs_povray(void)
{
    char scene[8192];
    pov_compare_opts o = {W, H, NULL, 0, 0};
    size_t i;
    if (!povray_needed()) return;
    printf("textures per mesh triangle, %d x %d, no antialiasing:\n", W, H);
    for (i = 0; i < sizeof cases / sizeof *cases; i++) {
        snprintf(scene, sizeof scene, "%s%s%s\n", POV_COMPARE_STAGE, TEXS, cases[i].object);
        pov_compare(cases[i].label, scene, o);
    }
}

static void test_meshtex_errors(void)
{
#define V3 "vertex_vectors { 3, 0, x, y } "
    static const rt_refused bad[] = {
        {"mesh2 { " V3 "texture_list { 1, texture { } } face_indices { 1, <0, 1, 2>, 1 } }\n", "s.pov:1:100:",
         "texture index 1 out of range (the texture_list has 1)"},
        {"mesh2 { " V3 "texture_list { 1, texture { } } face_indices { 1, <0, 1, 2>, -1 } }\n", "s.pov:1:100:",
         "texture index -1 out of range"},
        {"mesh2 { " V3 "face_indices { 1, <0, 1, 2>, 0 } }\n", "s.pov:1:68:",
         "a texture index in face_indices needs a texture_list before it"},
        {"mesh2 { " V3 "texture_list { 1, texture { } } face_indices { 1, <0, 1, 2>, 0, 0 } }\n", "s.pov:1:105:",
         "a face with two texture indices"},
        {"mesh2 { " V3 "face_indices { 1, <0, 1, 2> } texture_list { 1, texture { } } }\n", "s.pov:1:69:",
         "texture_list after face_indices"},
        {"mesh2 { texture_list { 1, texture { } } " V3 "face_indices { 1, <0, 1, 2> } }\n", "s.pov:1:41:",
         "vertex_vectors after texture_list"},
        {"mesh2 { " V3 "texture_list { 1, pigment { } } face_indices { 1, <0, 1, 2> } }\n", "s.pov:1:57:",
         "expected texture (1 of the texture_list's 1)"},
        {"mesh2 { " V3 "texture_list { 1.5, texture { } } face_indices { 1, <0, 1, 2> } }\n", "s.pov:1:54:",
         "texture_list count 1.5 is not a whole number"},
        {"mesh2 { " V3 "texture_list { 1, texture { } } texture_list { 1, texture { } } face_indices { 1, <0, 1, 2> } }\n",
         "s.pov:1:71:", "a second texture_list"},
        {"mesh2 { vertex_vectors { 3, 0, x, y } uv_vectors { 3, 0, x, y } face_indices { 1, <0, 1, 2> }\n"
         "  texture { pigment { rgb 1 } uv_mapping pigment { rgb 1 } } }\n", "s.pov:2:31:", "uv_mapping must come first in the texture"},
        {"mesh { triangle { 0, x, y texture { pigment { rgb 1 } } } }\n", "s.pov:1:37:", "expected a texture identifier"},
        {"#declare T = texture { };\nmesh { triangle { 0, x, y texture_list { T T } } }\n", "s.pov:2:46:",
         "expected a texture identifier"},
    };
#undef V3
    check_refused(bad, sizeof bad / sizeof *bad);
}

int main(int argc, char **argv)
{
    if (pov_compare_begin(argc, argv, "meshtex")) {
        RUN(test_meshtex_errors);
        RUN(test_meshtex_vs_povray);
        printf("  the least share within 1 half step: %.3f %%\n", 100 * pov_compare_worst);
        rt_run_end();
    }
    return check_summary("pov_meshtex");
}
