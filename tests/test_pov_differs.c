/* Sample scenes that rendered but differed from POV-Ray, each cut down to the part that
   differed, through build/rt against fresh POV-Ray renders, pixel by pixel (each case fails
   without its fix):
   - an inverted union seen from inside one of its kids (qtvr/qtvrpanorama's hollow box):
     POV-Ray inverts a union into the intersection of its inverted kids, so a kid's surface
     inside another kid does not show; the same for a union subtracted in a difference
     (advanced/glasschess's knight, cut out of a glass block), which POV-Ray inverts;
   - a slope texture_map inside a gradient texture_map whose two ends are that same texture
     (textures/patterns/slopemt_37's mountain): POV-Ray shades a map's upper texture first, and
     a hit keeps the last perturbed normal (not made unit) for the slope patterns evaluated
     after it, so where the first pass picked the bumpy texture the second sees its normal;
   - an orthographic view of a magnet pattern (textures/patterns/fractals1's floor): the
     pattern's edge is chaotic, so a pixel's point must be POV-Ray's to the last bit, and the
     rows above and below the middle are mirror images only as POV-Ray rounds them, and a
     perspective ray's direction is summed in POV-Ray's order;
   - a deep zoom into a magnet 2 pattern (textures/patterns/fractals2's wall): each step's
     terms must be rounded as POV-Ray groups them;
   - what lies within 1e-4 past a see-through surface (incdemo/screen's cones inside a glass
     torus that screen.inc scales to 0.01): POV-Ray's rays see no hit nearer than 1e-4;
   - a text's walls under a phong highlight (the text glyphs of templates/Basic_Scenes/Squared_*,
     animations/ambient and incdemo/shapes): POV-Ray turns every text a little;
   - finely sampled function height fields, grey and colour (advanced/wallstucco's walls):
     POV-Ray truncates each sample to 16 bits, and one level more or less tilts a triangle
     of a 400 x 400 field enough to show;
   - a glass merge of a torus clipped by a plane sitting on a cone cut by a plane (the rim of
     advanced/wineglass): POV-Ray's plane holds the points within 1e-10 past it (either side
     when inverted), so the cone's top, which lies on the torus's clip plane, is inside the
     clipped torus and the merge drops it.
   - an iridescent finish's mirror rays, reflected and totally reflected inside a glass box
     (advanced/diffract's box): POV-Ray's film tints what they see as it tints a light.

   - shadow rays' tolerances (advanced/landscape's leaves, textures/pigments/filtfun's sphere on
     the floor): POV-Ray's shadow ray ignores an occluder within 1e-3 of where it (or its part
     past a transparent occluder) starts, but tries the object that last stopped a shadow ray
     to that light first, from 1e-4 on: a triangle rising from the floor shadows it from 1e-4
     above it once it has shadowed anything; a filter triangle filters only from 1e-3 up; a
     filter wedge thinner than 1e-3 filters once.
   - an onion pigment whose colour jumps at the radius of the sphere it lies on, in a CSG
     intersection (textures/pigments/cantelop's rind): POV-Ray's hit point is o + t d with its
     own sphere roots, off the surface by their rounding, and the onion's wrap takes the side
     that rounding gives.

   build/rt must exist (make builds it first); RT_BIN names another. */
#define _POSIX_C_SOURCE 200809L
#include "rt.h"
#include "rt_image.h"
#include "check.h"
#include "povray.h"
#include "rt_run.h"
#include "pov_compare.h"

#include <stdio.h>

static const struct { const char *label, *scene; } cases[] = {
    {"inverted union of cylinders in a box, seen from inside a cylinder",
     "#version 3.7;\n"
     "global_settings { assumed_gamma 1.0 }\n"
     "camera { location 0 look_at <1, 0.2, 0.3> angle 120 }\n"
     "sky_sphere { pigment { gradient x color_map { [0 rgb 0] [1 rgb 1] } } }\n"
     "intersection { box { -1, 1 }\n"
     "  union { cylinder { -z, z, 1 } cylinder { -z, z, 1 translate x + y } scale <0.4, 0.4, 1.1> inverse }\n"
     "  pigment { rgb <1, 0, 0> } finish { ambient 1 diffuse 0 } }\n"},
    {"a union cut out of a glass box, seen through (advanced/glasschess's knight)",
     "#version 3.7;\n"
     "global_settings { assumed_gamma 1.0 max_trace_level 10 }\n"
     "camera { location <0.6, 0.4, -3> look_at 0 angle 40 }\n"
     "light_source { <50, 30, -20> rgb 1 }\n"
     "background { rgb <0.2, 0.3, 0.5> }\n"
     "plane { y, -1 pigment { checker rgb 1 rgb <0, 0, 1> scale 0.5 } }\n"
     "difference {\n"
     "  box { -0.8, 0.8 pigment { rgbf 1 } finish { ambient 0 diffuse 0 } interior { ior 1.5 } }\n"
     "  union { sphere { -0.2 * y, 0.4 } sphere { 0.25 * y, 0.4 } pigment { rgbt <0.9, 0.9, 0.6, 0.6> } } }\n"},
    {"a slope texture_map with a bumpy texture, twice in a gradient texture_map (textures/patterns/slopemt_37)",
     "#version 3.7;\n"
     "global_settings { assumed_gamma 1.0 }\n"
     "camera { location <0, 1.5, -4> look_at 0 angle 40 }\n"
     "light_source { <20, 30, -20> rgb 1 }\n"
     "background { rgb <0.2, 0.3, 0.5> }\n"
     "#declare T = texture { slope { -y, 0, 0.5 } texture_map {\n"
     "  [0.5 pigment { rgb <0.2, 0.5, 0.1> } normal { bumps 0.5 scale 0.02 }] [0.5 pigment { rgb <0.8, 0.6, 0.3> }] } }\n"
     "sphere { 0, 1 texture { gradient y translate -0.5 * y scale 2 texture_map { [0 T] [1 T] } } }\n"},
    {"magnet 1 mandel, orthographic",
     "#version 3.7;\n"
     "global_settings { assumed_gamma 1.0 }\n"
     "camera { orthographic location <0, 0, -5> right 4 * x up 3 * y direction z look_at 0 }\n"
     "plane { -z, 0 pigment { magnet 1 mandel 50 color_map { [0 rgb 0] [1 rgb 1] } interior 1, 200 exterior 5, 1 }\n"
     "  finish { ambient 1 diffuse 0 } }\n"},
    {"magnet 1 mandel, perspective, look_at",
     "#version 3.7;\n"
     "global_settings { assumed_gamma 1.0 }\n"
     "camera { location <0.3, 0.2, -3> look_at <0.1, 0.1, 0> }\n"
     "plane { -z, 0 pigment { magnet 1 mandel 50 color_map { [0 rgb 0] [1 rgb 1] } interior 1, 200 exterior 5, 1 }\n"
     "  finish { ambient 1 diffuse 0 } }\n"},
    {"magnet 2 mandel, zoomed 10000 times",
     "#version 3.7;\n"
     "global_settings { assumed_gamma 1.0 }\n"
     "camera { orthographic location <0, 0, -10> look_at 0 right 4 * x up 3 * y }\n"
     "plane { -z, 0 pigment { magnet 2 mandel 300 color_map { [0 rgb 0] [1 rgb 1] } interior 1, 200000\n"
     "  translate <-1.693285, -0.69524> scale 10000 } finish { ambient 1 diffuse 0 } }\n"},
    {"a sphere 5e-5 behind a see-through sheet",
     "#version 3.7;\n"
     "global_settings { assumed_gamma 1.0 }\n"
     "camera { location <0, 0, -3> look_at 0 angle 40 }\n"
     "background { rgb <0.2, 0.3, 0.5> }\n"
     "box { <-2, -2, -0.01>, <2, 2, 0> pigment { rgbt <1, 0.8, 0.6, 0.9> } finish { ambient 0 diffuse 0 } }\n"
     "sphere { <0, 0, 100 + 5e-5>, 100 pigment { checker rgb <1, 0.2, 0.1> rgb <0.1, 0.8, 0.2> scale 0.1 }\n"
     "  finish { ambient 1 diffuse 0 } }\n"},
    {"text's walls under a highlight",
     "#version 3.7;\n"
     "global_settings { assumed_gamma 1.0 }\n"
     "camera { location <1.2, 1.0, -2.2> look_at <0.3, 0.3, 0> angle 40 }\n"
     "light_source { <1500, 2500, -2500> rgb 1 }\n"
     "background { rgb <0.2, 0.3, 0.5> }\n"
     "text { ttf \"cyrvetic.ttf\", \"y\", 0.15, 0 pigment { rgb <1, 0.45, 0> } finish { phong 1 } rotate <20, -45, 0> }\n"},
    {"height field of a fine float function",
     "#version 3.7;\n"
     "global_settings { assumed_gamma 1.0 }\n"
     "camera { location <0.3, 3, -2.5> look_at <0.3, 0.9, 0.3> angle 12 }\n"
     "light_source { <200, 1000, -300> rgb 1 }\n"
     "#declare F = function { pattern { granite scale 0.05 } }\n"
     "height_field { function 400, 400 { 0.96 + 0.04 * F(x, y, z) } pigment { rgb 0.8 } }\n"},
    {"height field of a fine pigment function",
     "#version 3.7;\n"
     "global_settings { assumed_gamma 1.0 }\n"
     "camera { location <0.3, 3, -2.5> look_at <0.3, 0.9, 0.3> angle 12 }\n"
     "light_source { <200, 1000, -300> rgb 1 }\n"
     "height_field { function 400, 400 { pigment { granite scale 0.05 colour_map { [0 rgb <0.9, 0.95, 0.96>] [1 rgb 1] } } }\n"
     "  pigment { rgb 0.8 } }\n"},
    {"glass merge of a clipped torus on a cone's top (wineglass's rim)",
     "#version 3.7;\n"
     "global_settings { assumed_gamma 1.0 max_trace_level 5 }\n"
     "camera { location <50, 55, -75> angle 12 right x * 4 / 3 look_at <0, 36, -15> }\n"
     "light_source { <10, 50, 35> rgb 1 }\n"
     "light_source { <-35, 30, -150> rgb 1 }\n"
     "background { rgb <0.2, 0.3, 0.5> }\n"
     "plane { y, 0 pigment { checker rgb 0.9, rgb <0.2, 0.3, 0.6> scale 5 } }\n"
     "#declare T = texture { pigment { rgbf <1, 1, 1, 0.95> }\n"
     "  finish { ambient 0 diffuse 0 reflection 0.1 phong 0.3 phong_size 90 } }\n"
     "merge {\n"
     "  torus { 0.975, 0.025 clipped_by { plane { -y, 0 } } scale <15, 10, 15> translate 24 * y\n"
     "    texture { T } interior { ior 1.51 fade_distance 0.025 fade_power 1 } }\n"
     "  intersection { plane { y, 1 } quadric { <1, -1, 1>, 0, 0, 0 }\n"
     "    quadric { <1, -1, 1>, 0, 0, 0 scale <0.97, 1, 0.97> inverse }\n"
     "    clipped_by { plane { y, 0 inverse } } scale <15, 10, 15> translate 14 * y\n"
     "    texture { T } interior { ior 1.51 fade_distance 1.5 fade_power 1 } }\n"
     "  scale <1, 1.5, 1> }\n"},
    {"an iridescent mirror",
     "#version 3.7;\n"
     "global_settings { assumed_gamma 1.0 }\n"
     "camera { location <0, 1, -4> look_at 0 angle 50 }\n"
     "sky_sphere { pigment { gradient y color_map { [0 rgb <0.2, 0.3, 0.9>] [1 rgb <1, 0.9, 0.7>] } } }\n"
     "plane { y, -1 pigment { rgb 1 } finish { ambient 0 diffuse 0 reflection 0.6 irid { 0.65 thickness 0.8 turbulence 0.3 } } }\n"},
    {"an iridescent glass box, rays reflected inside it",
     "#version 3.7;\n"
     "global_settings { assumed_gamma 1.0 max_trace_level 5 }\n"
     "camera { location <3.5, -15, 3> sky z up z right 4 / 3 * x angle 30 look_at <0, 0, -2.75> }\n"
     "sky_sphere { pigment { gradient y color_map { [0 rgb 0.1] [1 rgb <0.3, 0.4, 0.2>] } } }\n"
     "box { -1, 1 texture { pigment { rgbf 1 } finish { ambient 0 diffuse 0 irid { 0.65 thickness 0.8 turbulence 0.1 } } }\n"
     "  interior { ior 1.45 fade_distance 2 fade_power 3 } translate <0, -1.5, -1.75> }\n"
     "plane { z, -2 pigment { checker rgb 0.9 rgb 0.3 } finish { ambient 1 diffuse 0 } }\n"},
    {"an onion pigment wrapping on its sphere's surface (textures/pigments/cantelop's rind)",
     "#version 3.7;\n"
     "global_settings { assumed_gamma 1.0 }\n"
     "camera { location <-2, 3, -3> look_at 0 angle 40 }\n"
     "light_source { <-20, 30, -100> rgb 1 }\n"
     "background { rgb <0.2, 0.3, 0.5> }\n"
     "intersection { sphere { 0, 1 } plane { y, 0 }\n"
     "  pigment { onion color_map { [0 rgb <1, 0.5, 0>] [0.95 rgb <1, 0.5, 0>] [0.95 rgb <0.2, 0.1, 0>] [1 rgb <0.2, 0.1, 0>] } } }\n"},
};

/* POV-Ray's shadow cache makes these depend on the order of the blocks: one thread each */
static const struct { const char *label, *scene; } cases_in_order[] = {
    {"an opaque triangle rising from the floor, in the shadow cache",
     "#version 3.7;\n"
     "global_settings { assumed_gamma 1.0 }\n"
     "camera { orthographic location <0, 0.0075, -1> right 0.02*x up 0.015*y direction z }\n"
     "light_source { <0.3, 0.2, -100> rgb 1 }\n"
     "plane { z, 0 pigment { rgb 1 } finish { ambient 0 diffuse 1 } }\n"
     "triangle { <-1, 0, 0>, <1, 0, 0>, <0, 1, -0.1> pigment { rgb <1, 0, 0> } no_image }\n"},
    {"a filter triangle rising from the floor",
     "#version 3.7;\n"
     "global_settings { assumed_gamma 1.0 }\n"
     "camera { orthographic location <0, 0.0075, -1> right 0.02*x up 0.015*y direction z }\n"
     "light_source { <0.3, 0.2, -100> rgb 1 }\n"
     "plane { z, 0 pigment { rgb 1 } finish { ambient 0 diffuse 1 } }\n"
     "triangle { <-1, 0, 0>, <1, 0, 0>, <0, 1, -0.1> pigment { rgbf <1, 0.5, 0.2, 0.8> } no_image }\n"},
    {"a filter wedge, chords from 0 to 2e-3",
     "#version 3.7;\n"
     "global_settings { assumed_gamma 1.0 }\n"
     "camera { orthographic location <0.008, 0, -1> right 0.02*x up 0.015*y direction z }\n"
     "light_source { <0, 0.1, -100> rgb 1 }\n"
     "plane { z, 0 pigment { rgb 1 } finish { ambient 0 diffuse 1 } }\n"
     "intersection { plane { z, -0.5 } plane { <-0.1, 0, -1>, 0.5 / sqrt(1.01) }\n"
     "  pigment { rgbf <1, 0.5, 0.2, 0.8> } no_image }\n"},
};

static void test_differs_vs_povray(void)
{
    size_t i;
    pov_compare_opts o = {160, 120, NULL, 0, 0};
    if (!povray_needed()) return;
    printf("cut-down sample scenes, %d x %d, no antialiasing:\n", o.w, o.h);
    for (i = 0; i < sizeof cases / sizeof *cases; i++) pov_compare(cases[i].label, cases[i].scene, o);
    o.threads = 1;
    for (i = 0; i < sizeof cases_in_order / sizeof *cases_in_order; i++)
        pov_compare(cases_in_order[i].label, cases_in_order[i].scene, o);
    printf("  the least share within 1 half step: %.3f %%\n", 100 * pov_compare_worst);
}

int main(int argc, char **argv)
{
    if (pov_compare_begin(argc, argv, "differs")) {
        RUN(test_differs_vs_povray);
        rt_run_end();
    }
    return check_summary("pov_differs");
}
