/* Heckbert's business card (minray) through rt's programs: the card's closest-hit and any-hit
   programs of examples/minray_card.h must reproduce what the card prints
   (examples/data/minray_card_32.txt, see examples/data/README.md), within 1/255 on at least
   99 % of the pixels. The card prints its values rounded to integers, so an exact rendition
   is within 0.5/255 everywhere; 1/255 leaves room for the rounding of rt's float colours and
   of the float build's geometry. Also: without the card's shadow rule the image is not the
   card's (so the comparison can tell), and the reader of the card's format names the line
   of a bad file. Files go to $TMPDIR (or /tmp). */
#include "rt.h"
#include "check.h"
#include "minray_card.h"

#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#define CARD_DATA "examples/data/minray_card_32.txt"

static int render_card(rt_programs programs, float *fb)
{
    rt_scene *scene = NULL;
    rt_camera camera;
    rt_render_desc rd;
    int ok;
    memset(&rd, 0, sizeof rd);
    ok = rt_scene_create(&scene, NULL) == RT_OK && minray_card_scene(scene) == RT_OK &&
         minray_camera(&camera, MINRAY_CARD_N) == RT_OK;
    if (ok) {
        rd.width = rd.height = MINRAY_CARD_N;
        rd.camera = &camera;
        rd.framebuffer = fb;
        rd.programs = programs;
        ok = rt_render(scene, &rd) == RT_OK;
    }
    rt_scene_destroy(scene);
    return ok;
}

static void test_card(void)
{
    static int card[MINRAY_CARD_N * MINRAY_CARD_N * 3];
    static float fb[MINRAY_CARD_N * MINRAY_CARD_N * 3];
    char msg[512];
    double share, max_err;
    rt_programs p = minray_card_programs();
    int i, exact = 0;
    if (!CHECK(minray_card_read(CARD_DATA, card, msg, sizeof msg) == 0)) {
        printf("  %s\n", msg);
        return;
    }
    CHECK(render_card(p, fb));
    minray_card_compare(fb, card, &share, &max_err);
    for (i = 0; i < MINRAY_CARD_N * MINRAY_CARD_N; i++) {
        char line[64];    /* printed as the card prints it */
        int v[3];
        snprintf(line, sizeof line, "%.0f %.0f %.0f", 255.0 * fb[3 * i], 255.0 * fb[3 * i + 1], 255.0 * fb[3 * i + 2]);
        exact += sscanf(line, "%d %d %d", &v[0], &v[1], &v[2]) == 3 && v[0] == card[3 * i] &&
                 v[1] == card[3 * i + 1] && v[2] == card[3 * i + 2];
    }
    printf("card's rules: %.2f %% of the pixels within 1/255 of the card, largest difference %.3f/255; "
           "%d of %d pixels printed exactly as the card prints them\n",
           100 * share, max_err, exact, MINRAY_CARD_N * MINRAY_CARD_N);
    CHECK(share >= 0.99);

    /* the card's closest-hit program with rt's own shadows: light passes the glass ball */
    p.any_hit = NULL;
    CHECK(render_card(p, fb));
    minray_card_compare(fb, card, &share, &max_err);
    printf("without the card's any-hit program: %.2f %% within 1/255, largest difference %.1f/255\n",
           100 * share, max_err);
    CHECK(share < 0.99);
}

/* Writes text to $TMPDIR/name and returns its path (in a static buffer). */
static const char *write_tmp(const char *name, const char *text)
{
    static char path[1024];
    const char *dir = getenv("TMPDIR");
    FILE *f;
    snprintf(path, sizeof path, "%s/%s", dir && *dir ? dir : "/tmp", name);
    f = fopen(path, "w");
    if (f) {
        fputs(text, f);
        fclose(f);
    }
    return path;
}

static void check_error(const char *name, const char *text, int line, const char *what)
{
    static int rgb[MINRAY_CARD_N * MINRAY_CARD_N * 3];
    char msg[1200], want[1100];
    const char *path = write_tmp(name, text);
    snprintf(want, sizeof want, "%s:%d: %s", path, line, what);
    msg[0] = 0;
    CHECK(minray_card_read(path, rgb, msg, sizeof msg) != 0);
    if (!CHECK(strncmp(msg, want, strlen(want)) == 0)) printf("  got \"%s\", expected \"%s...\"\n", msg, want);
    remove(path);
}

static void test_reader_errors(void)
{
    char *text = (char *)malloc(20 * 1026), *p;
    int i;
    if (!CHECK(text != NULL)) return;
    check_error("size.txt", "32 31\n", 1, "expected the size");
    check_error("empty.txt", "", 1, "expected the size");
    check_error("pixel.txt", "32 32\n1 2 3\n4 5\n", 3, "expected pixel 2 of 1024");
    check_error("trailing.txt", "32 32\n1 2 3 x\n", 2, "expected pixel 1 of 1024");
    check_error("short.txt", "32 32\n1 2 3\n", 3, "expected pixel 2 of 1024");
    p = text + sprintf(text, "32 32\n");
    for (i = 0; i < 1025; i++) p += sprintf(p, "%d 0 0\n", i);
    check_error("long.txt", text, 1026, "expected the end of the file");
    free(text);
}

int main(void)
{
    test_card();
    test_reader_errors();
    return check_summary("minray");
}
