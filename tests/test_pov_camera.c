/* camera { normal { } } through build/rt against fresh POV-Ray renders, pixel by pixel: the
   perturbed ray directions of every camera type, which each evaluate the pattern at their
   own point of the image (tests/pov_compare.h's bar: 99.9 % of the pixels within one
   half-float step). The patterns are fine enough that a wrong point or a wrong scale of
   it moves most pixels; a camera transform after the normal does not move the pattern.
   mesh_camera's rays (distributions 0, 1, 2 and 3, smooth) against the same renders.

   build/rt must exist (make builds it first); RT_BIN names another. */
#define _POSIX_C_SOURCE 200809L
#include "rt.h"
#include "rt_image.h"
#include "check.h"
#include "povray.h"
#include "rt_run.h"
#include "pov_compare.h"

#include <stdio.h>
#include <stdlib.h>
#include <string.h>

static const char world[] =
    "plane { y, 0 pigment { checker rgb 1 rgb 0.1 scale 0.5 } finish { ambient 1 diffuse 0 } }\n"
    "sphere { <0, 1, 0>, 1 pigment { gradient x color_map { [0 rgb <1, 0, 0>] [1 rgb <0, 0, 1>] } }\n"
    "  finish { ambient 1 diffuse 0 } }\n"
    "background { rgb <0.2, 0.4, 0.6> }\n";

static void compare(const char *label, const char *camera)
{
    char scene[4096];
    pov_compare_opts o = {96, 72, NULL, 0, 0};
    snprintf(scene, sizeof scene, "#version 3.7;\nglobal_settings { assumed_gamma 1 }\ncamera { %s }\n%s", camera, world);
    pov_compare(label, scene, o);
}

static void test_camera_normal(void)
{
    static const struct { const char *label, *camera; } cases[] = {
        {"perspective, bumps", "location <0, 2, -6> look_at 0 angle 50 normal { bumps 0.5 scale 0.05 }"},
        {"perspective, crackle (the sample's)", "location <0, 2, -6> look_at 0 angle 50 normal { crackle 0.1 }"},
        {"perspective, gradient: its wraps", "location <0, 2, -6> look_at 0 normal { gradient x 2 scale 0.1 }"},
        {"perspective, wood with turbulence", "location <0, 2, -6> look_at 0 normal { wood 1 scale 0.2 turbulence 0.3 }"},
        {"perspective, normal transformed", "location <0, 2, -6> look_at 0 normal { bumps 1 scale 0.1 rotate 30*z translate 0.1 }"},
        {"perspective, camera moved after the normal",
         "location <0, 2, -6> look_at 0 normal { bumps 1 scale 0.1 } rotate 10*y translate <0.3, 0, 0> scale 1.3"},
        {"orthographic", "orthographic location <0, 2, -6> look_at 0 normal { bumps 0.3 scale 0.05 }"},
        {"fisheye", "fisheye location <0, 2, -6> look_at 0 angle 120 normal { bumps 0.3 scale 0.5 }"},
        {"omnimax", "omnimax location <0, 2, -6> look_at 0 angle 160 normal { bumps 0.3 scale 0.5 }"},
        {"ultra_wide_angle", "ultra_wide_angle location <0, 2, -6> look_at 0 angle 120 up 2*y normal { bumps 0.3 scale 0.5 }"},
        {"panoramic", "panoramic location <0, 2, -6> look_at 0 normal { bumps 0.3 scale 0.5 }"},
        {"spherical", "spherical location <0, 2, -6> look_at 0 angle 200 100 normal { bumps 0.3 scale 0.5 }"},
        {"cylinder 1", "cylinder 1 location <0, 2, -6> look_at 0 angle 100 up 2*y normal { bumps 0.3 scale 0.5 }"},
        {"cylinder 2", "cylinder 2 location <0, 2, -6> look_at 0 angle 100 normal { bumps 0.3 scale 0.5 }"},
        {"cylinder 3", "cylinder 3 location <0, 2, -6> look_at 0 angle 100 up 2*y normal { bumps 0.3 scale 0.5 }"},
        {"cylinder 4", "cylinder 4 location <0, 2, -6> look_at 0 angle 100 normal { bumps 0.3 scale 0.5 }"},
    };
    size_t i;
    if (!povray_needed()) return;
    printf("camera normals, 96 x 72, no antialiasing:\n");
    for (i = 0; i < sizeof cases / sizeof *cases; i++) compare(cases[i].label, cases[i].camera);
    printf("  the least share within 1 half step: %.3f %%\n", 100 * pov_compare_worst);
}

/* mesh_camera: faces made in the scene, one a pixel in rows from the top, each a small
   triangle at c = <u, v, 0> facing d = <k u, k v, 1>: POV-Ray's face normal
   (P3 - P1) x (P2 - P1) points along d.
   MC_GRID(name, columns, rows, k, first row) declares such a mesh. Every case's pixels each
   see another part of the world, so a face for the wrong pixel, a wrong origin or a wrong
   direction changes most pixels. */
static const char meshcam_grid[] =
    "#macro MC_GRID(Cols, Rows, K, Row0)\n"
    "  mesh { #local J = Row0; #while (J < Rows)\n"
    "    #local I = 0; #while (I < Cols)\n"
    "      #local C = <(I + 0.5) / Cols * 4 - 2, 1.5 - (J + 0.5) / Rows * 3, 0>;\n"
    "      #local D = vnormalize(<K * C.x, K * C.y, 1>);\n"
    "      #local E1 = vnormalize(vcross(y, D)); #local E2 = vcross(D, E1);\n"
    "      triangle { C - 0.01 * E1, C + 0.01 * E2, C + 0.01 * E1 }\n"
    "    #local I = I + 1; #end\n"
    "  #local J = J + 1; #end }\n"
    "#end\n";

/* A mesh_camera case at 48 x 36: the macros, the meshes declared with them, the camera and
   the world it looks at. */
static void compare_meshcam(const char *label, const char *macros, const char *decl, const char *camera,
                            const char *seen)
{
    static char scene[8192];
    pov_compare_opts o = {48, 36, NULL, 0, 0};
    snprintf(scene, sizeof scene, "#version 3.7;\nglobal_settings { assumed_gamma 1 }\n%s%s\ncamera { %s }\n%s",
             macros, decl, camera, seen);
    pov_compare(label, scene, o);
}

/* Rays that leave tiny faces, seen on a fine pattern: MC_TINY(columns, rows, k, size, drop) is
   MC_GRID's mesh with faces `size` across, moved 1.5 along z (corners whose floats are 1e-7
   apart), and, where drop is 1, two degenerate triangles (a corner twice) before the face of
   pixel (5, 3), which POV-Ray's parser drops. A face normal taken from the corners' floats
   instead of the parsed corners is off by ~1e-4, which moves the hit on the plane by a good
   part of the pattern's period; a dropped face still counted shifts every later pixel's face. */
static const char meshcam_tiny[] =
    "#macro MC_TINY(Cols, Rows, K, S, Drop)\n"
    "  mesh { #local J = 0; #while (J < Rows)\n"
    "    #local I = 0; #while (I < Cols)\n"
    "      #local C = <(I + 0.5) / Cols * 4 - 2, 1.5 - (J + 0.5) / Rows * 3, 1.5>;\n"
    "      #local D = vnormalize(<K * C.x, K * C.y, 1>);\n"
    "      #local E1 = vnormalize(vcross(y, D)); #local E2 = vcross(D, E1);\n"
    "      #if (Drop & I = 5 & J = 3)\n"
    "        triangle { C, C, C + S * E1 }\n"
    "        smooth_triangle { C + S * E1, D, C + S * E2, D, C + S * E1, D }\n"
    "      #end\n"
    "      triangle { C - S * E1, C + S * E2, C + S * E1 }\n"
    "    #local I = I + 1; #end\n"
    "  #local J = J + 1; #end }\n"
    "#end\n";

static const char meshcam_tiny_world[] =
    "plane { -z, -8 pigment { gradient x triangle_wave color_map { [0 rgb 0.2] [1 rgb 0.8] } scale 0.02 }\n"
    "  finish { ambient 1 diffuse 0 } }\n"
    "background { rgb <0.2, 0.4, 0.6> }\n";

/* distribution 3: a bowl of Cols x Rows quads, two faces each, whose uv are the bowl's
   parameters <s, t> squashed into [U0, U1] x [V0, V1]; S 1: smooth_triangles with the bowl's
   normals at the corners. Its faces are large (a pixel's start inside a face is the
   barycentric mix of the corners) and curved enough that flat and interpolated normals
   aim rays at different squares of the world. */
static const char meshcam_bowl[] =
    "#macro MC_P(S, T) <4 * S - 2, 3 * T - 1.5, -0.15 * ((4 * S - 2) * (4 * S - 2) + (3 * T - 1.5) * (3 * T - 1.5))> #end\n"
    "#macro MC_N(S, T) vnormalize(<0.3 * (4 * S - 2), 0.3 * (3 * T - 1.5), 1>) #end\n"
    "#macro MC_UV(S, T) <U0 + (U1 - U0) * S, V0 + (V1 - V0) * T> #end\n"
    "#macro MC_FACES(Cols, Rows, U0, U1, V0, V1, Sm)\n"
    "  #local J = 0; #while (J < Rows)\n"
    "    #local I = 0; #while (I < Cols)\n"
    "      #local S0 = I / Cols; #local S1 = (I + 1) / Cols; #local T0 = J / Rows; #local T1 = (J + 1) / Rows;\n"
    "      #if (Sm)\n"
    "        smooth_triangle { MC_P(S0, T0), MC_N(S0, T0), MC_P(S1, T1), MC_N(S1, T1), MC_P(S1, T0), MC_N(S1, T0)\n"
    "          uv_vectors MC_UV(S0, T0), MC_UV(S1, T1), MC_UV(S1, T0) }\n"
    "        smooth_triangle { MC_P(S0, T0), MC_N(S0, T0), MC_P(S0, T1), MC_N(S0, T1), MC_P(S1, T1), MC_N(S1, T1)\n"
    "          uv_vectors MC_UV(S0, T0), MC_UV(S0, T1), MC_UV(S1, T1) }\n"
    "      #else\n"
    "        triangle { MC_P(S0, T0), MC_P(S1, T1), MC_P(S1, T0) uv_vectors MC_UV(S0, T0), MC_UV(S1, T1), MC_UV(S1, T0) }\n"
    "        triangle { MC_P(S0, T0), MC_P(S0, T1), MC_P(S1, T1) uv_vectors MC_UV(S0, T0), MC_UV(S0, T1), MC_UV(S1, T1) }\n"
    "      #end\n"
    "    #local I = I + 1; #end\n"
    "  #local J = J + 1; #end\n"
    "#end\n"
    "#macro MC_BOWL(Cols, Rows, U0, U1, V0, V1, Sm) mesh { MC_FACES(Cols, Rows, U0, U1, V0, V1, Sm) } #end\n"
    /* the same faces as a mesh2, its uv through uv_indices */
    "#macro MC_BOWL2(Cols, Rows, U0, U1, V0, V1)\n"
    "  mesh2 { vertex_vectors { (Cols + 1) * (Rows + 1)\n"
    "      #local J = 0; #while (J <= Rows) #local I = 0; #while (I <= Cols) , MC_P(I / Cols, J / Rows) #local I = I + 1; #end #local J = J + 1; #end }\n"
    "    uv_vectors { (Cols + 1) * (Rows + 1)\n"
    "      #local J = 0; #while (J <= Rows) #local I = 0; #while (I <= Cols) , MC_UV(I / Cols, J / Rows) #local I = I + 1; #end #local J = J + 1; #end }\n"
    "    face_indices { 2 * Cols * Rows\n"
    "      #local J = 0; #while (J < Rows) #local I = 0; #while (I < Cols) #local A = J * (Cols + 1) + I;\n"
    "        , <A, A + Cols + 2, A + 1>, <A, A + Cols + 1, A + Cols + 2> #local I = I + 1; #end #local J = J + 1; #end }\n"
    "    uv_indices { 2 * Cols * Rows\n"
    "      #local J = 0; #while (J < Rows) #local I = 0; #while (I < Cols) #local A = J * (Cols + 1) + I;\n"
    "        , <A, A + Cols + 2, A + 1>, <A, A + Cols + 1, A + Cols + 2> #local I = I + 1; #end #local J = J + 1; #end } }\n"
    "#end\n";

static void test_mesh_camera_uv(void)
{
    static const struct { const char *label, *decl, *camera; } cases[] = {
        {"distribution 3: the uv map covers the image", "#declare M = MC_BOWL(6, 4, 0, 1, 0, 1, 0)",
         "mesh_camera { 1 3 mesh { M translate <0, 1, -6> } }"},
        {"distribution 3 smooth: the corners' normals interpolated", "#declare M = MC_BOWL(6, 4, 0, 1, 0, 1, 1)",
         "mesh_camera { 1 3 mesh { M translate <0, 1, -6> } smooth }"},
        {"distribution 3: part of the image (no ray elsewhere), a second mesh ignored",
         "#declare M = MC_BOWL(5, 3, 0.1, 0.8, 0.25, 0.9, 1) #declare N = MC_BOWL(2, 2, 0, 1, 0, 1, 0)",
         "mesh_camera { 1 3 mesh { M rotate 20*y translate <0, 1, -6> } mesh { N } }"},
        {"distribution 3: faces overlapping in uv (the first one wins), location.z, direction.z < 0",
         "#declare M = mesh { MC_FACES(4, 4, 0, 1, 0, 1, 1) MC_FACES(3, 2, 0.2, 0.9, 0.1, 0.7, 1) scale <1, 1, -1> }",
         "mesh_camera { 1 3 mesh { M translate <0, 1, -6> } smooth } location <0, 0, 0.8> direction <0, 0, -1>"},
        {"distribution 3: a mesh2 with uv_indices", "#declare M = MC_BOWL2(6, 4, 0.05, 0.95, 0, 1)",
         "mesh_camera { 1 3 mesh { M scale 1.2 translate <0, 1, -6> } }"},
    };
    size_t i;
    if (!povray_needed()) return;
    pov_compare_worst = 1;
    /* uv below 0 are left out: POV-Ray 3.7.0 writes outside its uv index then (it crashed);
       so is smooth over flat faces: POV-Ray reads their corner normals at index -1 */
    printf("mesh_camera distribution 3, 48 x 36, no antialiasing:\n");
    for (i = 0; i < sizeof cases / sizeof *cases; i++)
        compare_meshcam(cases[i].label, meshcam_bowl, cases[i].decl, cases[i].camera, world);
    printf("  the least share within 1 half step: %.3f %%\n", 100 * pov_compare_worst);
}

static void test_mesh_camera(void)
{
    static const struct { const char *label, *decl, *camera; } cases[] = {
        {"distribution 0, one mesh (a pinhole's rays)", "#declare M = MC_GRID(48, 36, 0.3, 0)",
         "mesh_camera { 1 0 mesh { M translate <0, 1, -6> } }"},
        {"distribution 0, 4 rays from 4 meshes moved apart", "#declare M = MC_GRID(48, 36, 0.3, 0)",
         "mesh_camera { 4 0 mesh { M translate <0, 1, -6> } mesh { M translate <0.04, 1, -6> }\n"
         "  mesh { M translate <0, 1.04, -6> } mesh { M translate <0.04, 1.04, -6> } }"},
        {"distribution 0: pixels past a mesh's faces (fewer rays, black)",
         "#declare M = MC_GRID(48, 36, 0.3, 0) #declare N = MC_GRID(48, 20, 0.2, 0)",
         "mesh_camera { 2 0 mesh { M translate <0, 1, -6> } mesh { N translate <0, 1, -6> } mesh { M } }"},
        {"distribution 1: two meshes' faces as one list, 3 rays asked",
         "#declare T = MC_GRID(48, 18, 0.3, 0) #declare B = MC_GRID(48, 36, 0.1, 18)",
         "mesh_camera { 3 1 mesh { T translate <0, 1, -6> } mesh { B translate <0, 1, -6> } }"},
        {"distribution 2: two side by side (stereo)",
         "#declare L = MC_GRID(24, 36, 0.3, 0) #declare R = MC_GRID(36, 36, 0.2, 0)",
         "mesh_camera { 1 2 mesh { L translate <-0.3, 1, -6> } mesh { R translate <0.3, 1, -6> } }"},
        {"location.z along the normals, direction.z < 0 turns them back", "#declare M = MC_GRID(48, 36, -0.3, 0)",
         "mesh_camera { 1 0 mesh { M scale <1, 1, -1> translate <0, 1, -6> } } location <5, 3, 0.7> direction <0.2, 0.3, -1>"},
        {"the mesh's transforms (normals as normals), the camera's rotate", "#declare M = MC_GRID(48, 36, 0.3, 0)",
         "mesh_camera { 1 0 mesh { M matrix <1, 0, 0, 0, 1, 0, 0.3, 0, 1, 0, 0, 0> scale <1.2, 0.8, 2> rotate 10*y translate <0, 1, -6> } }\n"
         "  location <0, 0, 2> rotate 30*x"},
        {"mesh { mesh2 identifier }",
         "#declare M = mesh2 { vertex_vectors { 3, <-1, 0, 0>, <0, 1, 0>, <1, 0, 0> } face_indices { 1, <0, 1, 2> } }",
         "mesh_camera { 1 0 mesh { M rotate 180*y scale 0.5 translate <0, 1, -6> } }"},
    };
    size_t i;
    if (!povray_needed()) return;
    pov_compare_worst = 1;
    printf("mesh_camera, 48 x 36, no antialiasing:\n");
    for (i = 0; i < sizeof cases / sizeof *cases; i++)
        compare_meshcam(cases[i].label, meshcam_grid, cases[i].decl, cases[i].camera, world);
    compare_meshcam("distribution 0, faces 0.002 across: their normals from the parsed corners", meshcam_tiny,
                    "#declare M = MC_TINY(48, 36, 0.3, 0.001, 0)",
                    "mesh_camera { 1 0 mesh { M translate <0, 0, -7.5> } }", meshcam_tiny_world);
    compare_meshcam("distribution 0, 4 meshes: degenerate triangles are not faces", meshcam_tiny,
                    "#declare M = MC_TINY(48, 36, 0.3, 0.001, 1)",
                    "mesh_camera { 4 0 mesh { M translate <0, 0, -7.5> } mesh { M translate <0.003, 0, -7.5> }\n"
                    "  mesh { M translate <0, 0.003, -7.5> } mesh { M translate <0.003, 0.003, -7.5> } }",
                    meshcam_tiny_world);
    printf("  the least share within 1 half step: %.3f %%\n", 100 * pov_compare_worst);
}

int main(int argc, char **argv)
{
    if (pov_compare_begin(argc, argv, "camera")) {
        RUN(test_camera_normal);
        RUN(test_mesh_camera);
        RUN(test_mesh_camera_uv);
        rt_run_end();
    }
    return check_summary("pov_camera");
}
