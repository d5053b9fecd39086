#!/bin/sh
# make install and its pkg-config file: install into a fresh prefix, check that rt.pc names
# its dependencies as pkg-config modules (no paths of this machine), and build and run a
# program that uses rt.h, rt_image.h and rt_obj.h with nothing but
# `pkg-config --cflags --libs rt`.
#
#   tests/install_test.sh WORKDIR      (run from the repository root; MAKE and CC from the
#                                       environment)
set -u
work=${1:?usage: tests/install_test.sh WORKDIR}
MAKE=${MAKE:-make}
CC=${CC:-cc}
prefix=$work/prefix
fail() { echo "install_test: FAILED: $*"; exit 1; }

rm -rf "$work/prefix" "$work/prog" && mkdir -p "$work" || fail "cannot make $work"
$MAKE --no-print-directory install PREFIX="$prefix" DESTDIR= || fail "make install PREFIX=$prefix DESTDIR="
for f in include/rt.h include/rt_image.h include/rt_obj.h lib/pkgconfig/rt.pc; do
    [ -f "$prefix/$f" ] || fail "$prefix/$f was not installed"
done
pc=$prefix/lib/pkgconfig/rt.pc
cat "$pc"
grep -qx 'Requires: libpng OpenEXR' "$pc" || fail "rt.pc does not require libpng and OpenEXR"
grep -q '/usr/include\|-L/' "$pc" && fail "rt.pc names this machine's paths"

flags=$(PKG_CONFIG_PATH=$prefix/lib/pkgconfig pkg-config --cflags --libs rt) || fail "pkg-config --cflags --libs rt"
echo "pkg-config --cflags --libs rt: $flags"
case " $flags " in *" -I$prefix/include "*) ;; *) fail "no -I$prefix/include in: $flags" ;; esac
case " $flags " in *" -lm "*) ;; *) fail "no -lm in: $flags" ;; esac
case " $flags " in *" -lpng"*) ;; *) fail "no libpng in: $flags" ;; esac
case " $flags " in *" -lOpenEXRCore"*) ;; *) fail "no OpenEXRCore in: $flags" ;; esac

cat > "$work/prog.c" <<'PROG'
#define RT_IMPLEMENTATION
#include <rt.h>
#define RT_IMAGE_IMPLEMENTATION
#include <rt_image.h>
#define RT_OBJ_IMPLEMENTATION
#include <rt_obj.h>
#include <stdio.h>

int main(int argc, char **argv)
{
    rt_scene *s = NULL;
    rt_render_desc rd = {0};
    rt_obj_mesh m;
    rt_mesh_desc md = {0};
    rt_image_error err;
    float fb[8 * 8 * 3];
    char msg[1200], path[4096];
    rt_light light = rt_light_default();
    rt_material mat = rt_material_default();
    int id;
    if (argc != 3 || !rt_obj_load(argv[1], &m, msg, sizeof msg)) return fprintf(stderr, "%s\n", argc == 3 ? msg : "usage"), 1;
    md.positions = m.positions;
    md.vertex_count = m.vertex_count;
    md.indices = m.indices;
    md.triangle_count = m.triangle_count;
    mat.pigment.color[0] = rt_rgbft_rgb(1, 1, 1);
    light.position = rt_vec(0, 0, -5);
    if (rt_scene_create(&s, NULL) != RT_OK || rt_scene_add_material(s, &mat, &id) != RT_OK ||
        (md.material = id, rt_scene_add_mesh(s, &md, NULL)) != RT_OK || rt_scene_add_light(s, &light, NULL) != RT_OK ||
        rt_scene_commit(s) != RT_OK)
        return fprintf(stderr, "scene\n"), 1;
    rd.width = rd.height = 8;
    rd.framebuffer = fb;
    if (rt_render(s, &rd) != RT_OK) return fprintf(stderr, "render\n"), 1;
    snprintf(path, sizeof path, "%s.png", argv[2]);
    if (rt_image_write(path, fb, 8, 8, &err) != RT_IMAGE_OK) return fprintf(stderr, "%s\n", err.message), 1;
    snprintf(path, sizeof path, "%s.exr", argv[2]);
    if (rt_image_write(path, fb, 8, 8, &err) != RT_IMAGE_OK) return fprintf(stderr, "%s\n", err.message), 1;
    printf("centre pixel %g\n", fb[3 * (4 * 8 + 4)]);
    rt_obj_free(&m);
    rt_scene_destroy(s);
    return fb[3 * (4 * 8 + 4)] > 0 ? 0 : 1;
}
PROG
printf 'v -1 -1 3\nv 1 -1 3\nv 1 1 3\nv -1 1 3\nf 1 2 3 4\n' > "$work/quad.obj"
# shellcheck disable=SC2086  # flags are word lists
$CC -std=c99 -Wall -Werror "$work/prog.c" -o "$work/prog" $flags || fail "the program did not build with: $flags"
"$work/prog" "$work/quad.obj" "$work/image" || fail "the program failed"
[ -s "$work/image.png" ] && [ -s "$work/image.exr" ] || fail "no image.png and image.exr"
echo "install_test: passed (installed into $prefix, built and ran a program with pkg-config's flags)"
