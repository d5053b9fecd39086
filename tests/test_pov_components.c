/* Against fresh POV-Ray renders, pixel by pixel: blob components with their own transforms
   and textures (blended by the components' fields), nearly singular object transforms (a ring scaled to 1e-14 and one seen
   face on) and lights projected_through an object.

   build/rt must exist (make builds it first); RT_BIN names another. The bar is
   tests/pov_compare.h's. */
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

#define W 96
#define H 72

static const char stage[] = POV_COMPARE_STAGE;

static void compare(const char *label, const char *object)
{
    char scene[8192];
    pov_compare_opts o = {W, H, NULL, 0, 0};
    snprintf(scene, sizeof scene, "%s%s\n", stage, object);
    pov_compare(label, scene, o);
}

static const struct { const char *label, *object; } cases[] = {
    {"blob, components rotated, scaled, translated",
     "blob { threshold 0.6 sphere { 0, 0.8, 1 scale <1.6, 0.7, 1> rotate z * 30 translate <-0.3, 0.1, 0> } "
     "sphere { <0.7, 0, 0>, 0.7, 1 rotate y * 50 } "
     "cylinder { <-0.5, 0, 0>, <0.5, 0, 0>, 0.4, 1.3 scale <1, 1.5, 1> rotate <20, 70, 0> translate <0.2, 0.4, -0.2> } "
     "sphere { <0, 0.3, 0>, 0.5, -0.8 scale 1.3 translate <0.1, 0, -0.5> } "
     "rotate y * 15 pigment { rgb <1, 0.3, 0.2> } finish { Hi } }"},
    {"blob, a ring of rotated components, as advanced/biscuit's",
     "blob { threshold 0.7 #declare I = 0; #while (I < 359) sphere { <1, 0, 0>, 0.3, 1 rotate y * I } "
     "#declare I = I + 360 / 14; #end pigment { rgb <1, 0.8, 0.5> } finish { Hi } }"},
    /* the blend: each component's |field| its texture's weight, the blob's texture for those
       without; a texture wrongly weighted, or a negative component left out, moves the colours */
    {"blob components' own textures, blended by their fields (a negative one too, as abyss's)",
     "blob { threshold 0.5 sphere { <-0.5, 0, 0>, 1, 1 pigment { rgb <1, 0.1, 0.1> } } "
     "sphere { <0.5, 0.1, 0>, 0.9, 1 texture { pigment { gradient y color_map { [0 rgb <0, 0, 1>] [1 rgb <0, 1, 0>] } } finish { phong 0.8 } } translate 0.1 * y } "
     "cylinder { <-0.2, -0.5, 0>, <0.2, 0.8, 0>, 0.5, 0.8 finish { ambient 0.4 } } "
     "cylinder { -z * 2, z, 0.25, -1 translate <0.1, 0.2, -0.2> pigment { rgb 0 } } "
     "sphere { <0, 0.6, 0>, 0.6, 0.7 } "
     "pigment { rgb <1, 1, 0.4> } finish { Hi } rotate y * 20 translate <0, 0.1, 0> }"},
    {"blob component textures: a union's texture handed down, component and blob transforms",
     "union { blob { threshold 0.6 sphere { 0, 1, 1 texture { pigment { checker rgb 1 rgb <0.8, 0, 0.5> scale 0.2 } } scale <1.3, 0.8, 1> } "
     "sphere { <0.8, 0.3, 0>, 0.8, 1 } component 1, 0.7, <-0.6, 0.4, -0.2> scale 1.1 rotate z * 20 } "
     "pigment { bozo color_map { [0 rgb <0.2, 0.9, 0.2>] [1 rgb <0.9, 0.9, 0.2>] } scale 0.3 } translate -0.2 * x }"},
    {"blob component textures inside CSG",
     "difference { blob { threshold 0.6 sphere { 0, 1, 1 pigment { rgb <0.2, 0.4, 1> } } sphere { <0.9, 0.2, 0>, 0.9, 1 } "
     "pigment { rgb <1, 0.5, 0.1> } scale 1.2 } box { <-2, 0.3, -2>, <0, 2, 0> } finish { Hi } rotate y * 30 }"},
    {"box scaled by 1e-14 in x, seen face on",
     "box { <-1, -1, -1>, <1, 1, 1> scale <1e-14, 0.8, 0.8> rotate y * 80 translate 0.3 * y "
     "pigment { rgb <1, 0.3, 0.2> } finish { Hi } }"},
    {"ring of boxes whose last is scaled to 1e-15",
     "#declare C = 0; #while (C <= 1) "
     "intersection { box { -1, 1 scale <1, 0.1, 1> } box { -1, 1 scale <0.9, 1.1, 0.9> inverse } "
     "scale <(1 - C) * 1.3, 1, (1 - C) * 1.3> translate <(1 - C) * 0.5, C * 1.5 - 0.8, 0> rotate 300 * C * y "
     "pigment { rgb <1 - C, 0.5, C> } finish { Hi } } #declare C = C + 1 / 10; #end"},
};

static void test_components_vs_povray(void)
{
    size_t i;
    if (!povray_needed()) return;
    printf("components, %d x %d, no antialiasing:\n", W, H);
    for (i = 0; i < sizeof cases / sizeof *cases; i++) compare(cases[i].label, cases[i].object);
    printf("  the least share within 1 half step: %.3f %%\n", 100 * pov_compare_worst);
}

int main(int argc, char **argv)
{
    if (pov_compare_begin(argc, argv, "components")) {
        RUN(test_components_vs_povray);
        rt_run_end();
    }
    return check_summary("pov_components");
}
