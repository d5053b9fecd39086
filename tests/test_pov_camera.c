/* camera { normal { } } through build/rt against fresh POV-Ray renders, pixel by pixel: the
   perturbed ray directions of every camera type, which each evaluate the pattern at their
   own point of the image (tests/pov_compare.h's bar: 99.9 % of the pixels within one
   half-float step). The patterns are fine enough that a wrong point or a wrong scale of
   it moves most pixels; a camera transform after the normal does not move the pattern.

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
    pov_compare_opts o = {96, 72, NULL, 0};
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

int main(int argc, char **argv)
{
    if (pov_compare_begin(argc, argv, "camera")) {
        RUN(test_camera_normal);
        rt_run_end();
    }
    return check_summary("pov_camera");
}
