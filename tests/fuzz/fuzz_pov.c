/* fuzz_pov.c - libFuzzer harness for the scene reader (validate/pov).

       make fuzz FUZZ_SECONDS=1800
   or by hand:
       clang -std=c99 -g -O1 -fsanitize=fuzzer,address,undefined -I. \
           tests/fuzz/fuzz_pov.c $(find validate/pov -name '*.c') -o build/fuzz/fuzz_pov -lm
       build/fuzz/fuzz_pov -dict=tests/fuzz/pov.dict build/fuzz/corpus

   Each input is read as a scene; a scene that reads is built and rendered at 4 x 3, so that
   what the reader hands to rt.h is exercised too. An input that ever crashed or hung goes
   into tests/fuzz/corpus, which tests/test_pov.c reads again on every test run. */
#include "validate/pov/pov.h"
#include <stdint.h>
#include <string.h>
#define RT_IMPLEMENTATION
#include "rt.h"

int LLVMFuzzerTestOneInput(const uint8_t *data, size_t size);

int LLVMFuzzerTestOneInput(const uint8_t *data, size_t size)
{
    pov_options opt = pov_options_default();
    pov_scene ps;
    char err[512];
    opt.max_primitives = 20000;
    opt.no_file_writes = 1;      /* an input must not write files */
    opt.max_file_size = 1 << 20;
    opt.image_width = 4;
    opt.image_height = 3;
    if (pov_load_memory("fuzz.pov", (const char *)data, size, &opt, &ps, err, sizeof err) == 0) {
        float fb[4 * 3 * 3];
        rt_render_desc rd;
        memset(&rd, 0, sizeof rd);
        rd.width = 4;
        rd.height = 3;
        rd.camera = &ps.camera;
        rd.framebuffer = fb;
        /* the ray tree grows as 2^max_trace_level with reflection and refraction: a deep one
           is slow, not wrong, and the reader is what is fuzzed here */
        if (ps.settings.max_trace_level > 4) {
            ps.settings.max_trace_level = 4;
            rt_scene_set_settings(ps.scene, &ps.settings);
        }
        if (rt_scene_commit(ps.scene) == RT_OK) rt_render(ps.scene, &rd);
        pov_to_linear(&ps, fb, 12);
        pov_scene_free(&ps);
    } else if (!err[0]) {
        __builtin_trap();              /* every failure must say why */
    }
    return 0;
}
