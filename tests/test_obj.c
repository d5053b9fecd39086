/* examples/rt_obj.h, the OBJ reader of examples/bunny.c and validate/harness/gen_scene.c:
   what it reads (fanned polygons, every corner form, negative indices, skipped statements,
   CRLF) and its errors, each as file:line:column. Files go to $TMPDIR (or /tmp). */
#include "rt_obj.h"
#include "check.h"

#include <stdio.h>
#include <stdlib.h>
#include <string.h>

/* Writes text to $TMPDIR/name and returns its path (in a static buffer). */
static const char *write_tmp(const char *name, const char *text)
{
    static char path[1024];
    const char *dir = getenv("TMPDIR");
    FILE *f;
    snprintf(path, sizeof path, "%s/%s", dir && *dir ? dir : "/tmp", name);
    if ((f = fopen(path, "wb"))) {
        fputs(text, f);
        fclose(f);
    }
    return path;
}

static void test_reads(void)
{
    static const uint32_t want[] = {0, 1, 2, 0, 2, 3, 1, 2, 3, 0, 1, 3, 3, 2, 1};
    const char *path = write_tmp("good.obj",
                                 "# a quad and three triangles\r\n"
                                 "mtllib none.mtl\n"
                                 "o thing\n"
                                 "v 0 0 0\n"
                                 "v 1 0 0 1.0\n"
                                 "  v\t1 1 0\n"
                                 "v -1e0 2.5 -3\n"
                                 "vn 0 0 1\n"
                                 "vt 0 0\n"
                                 "usemtl x\n"
                                 "f 1 2 3 4 # a comment\n"
                                 "f 2/1 3/1/1 4//1\r\n"
                                 "f -4 -3 -1\n"
                                 "s off\n"
                                 "f -1 3 +2\n");
    rt_obj_mesh m;
    char err[1200];
    size_t i;
    if (!CHECK(rt_obj_load(path, &m, err, sizeof err))) {
        printf("  %s\n", err);
        return;
    }
    CHECK_INT(m.vertex_count, 4);
    CHECK_INT(m.triangle_count, 5);
    CHECK_NEAR(m.positions[9], -1, 0);
    CHECK_NEAR(m.positions[10], 2.5, 0);
    CHECK_NEAR(m.positions[11], -3, 0);
    for (i = 0; i < sizeof want / sizeof want[0] && i < 3 * m.triangle_count; i++) CHECK_INT(m.indices[i], want[i]);
    rt_obj_free(&m);
    CHECK(m.positions == NULL && m.indices == NULL && m.vertex_count == 0);
    remove(path);
}

/* The load must fail with "path:where: what..." and leave the mesh empty. */
static void check_error(const char *text, const char *where, const char *what)
{
    const char *path = write_tmp("bad.obj", text);
    char err[1200], want[1200];
    rt_obj_mesh m;
    snprintf(want, sizeof want, "%s:%s: %s", path, where, what);
    CHECK(!rt_obj_load(path, &m, err, sizeof err));
    CHECK(m.positions == NULL && m.indices == NULL && m.triangle_count == 0);
    if (!CHECK(strncmp(err, want, strlen(want)) == 0)) printf("  got \"%s\"\n  expected \"%s...\"\n", err, want);
    remove(path);
}

static void test_errors(void)
{
    char err[1200], missing[1100];
    rt_obj_mesh m;
    check_error("v 0 0 0\nv 1 x 0\n", "2:5", "found 'x', expected the y coordinate of a vertex");
    check_error("v 0 0\n", "1:6", "found the end of the line, expected the z coordinate");
    check_error("v 0 0 1e999\n", "1:7", "found '1e999', expected the z coordinate of a vertex (a finite");
    check_error("v 0 0 nan\n", "1:7", "found 'nan', expected the z coordinate");
    check_error("v 0 0 0\nv 1 0 0\nv 0 1 0\nf 1 2 4\n", "4:7", "found vertex 4, expected one of the 3 vertices");
    check_error("v 0 0 0\nv 1 0 0\nv 0 1 0\nf 1 2 -4\n", "4:7", "found vertex -4, expected one of the 3 vertices");
    check_error("v 0 0 0\nv 1 0 0\nv 0 1 0\nf 0 1 2\n", "4:3", "found index 0, expected a vertex index from 1");
    check_error("v 0 0 0\nv 1 0 0\nf 1 2\n", "3:6", "found a face of 2 corners, expected at least 3");
    check_error("v 0 0 0\nf 1 # only one\n", "2:5", "found a face of 1 corner, expected at least 3");
    check_error("v 0 0 0\nv 1 0 0\nv 0 1 0\nf 1 2 x\n", "4:7", "found 'x', expected a vertex index");
    check_error("v 0 0 0\nv 1 0 0\nv 0 1 0\nf 1 2 3/\n", "4:7", "found '3/', expected a face corner");
    check_error("v 0 0 0\nv 1 0 0\nv 0 1 0\nf 1 2 3/1/x\n", "4:7", "found '3/1/x', expected a face corner");
    /* a face may only use the vertices before it */
    check_error("v 0 0 0\nv 1 0 0\nf 1 2 3\nv 0 1 0\n", "3:7", "found vertex 3, expected one of the 2 vertices");
    {
        const char *path = write_tmp("nofaces.obj", "v 0 0 0\nv 1 0 0\nv 0 1 0\n");
        char want[1200];
        snprintf(want, sizeof want, "%s: found no faces, expected at least one f line", path);
        CHECK(!rt_obj_load(path, &m, err, sizeof err));
        if (!CHECK(strcmp(err, want) == 0)) printf("  got \"%s\"\n", err);
        remove(path);
    }
    snprintf(missing, sizeof missing, "%s", write_tmp("gone.obj", ""));
    remove(missing);
    CHECK(!rt_obj_load(missing, &m, err, sizeof err));
    CHECK(strncmp(err, missing, strlen(missing)) == 0 && strstr(err, ": cannot open it") != NULL);
}

int main(void)
{
    test_reads();
    test_errors();
    return check_summary("obj");
}
