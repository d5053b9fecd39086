/* main.c - build/rt, a POV-Ray-like command line for rt.h.

       rt +Iscene.pov +Oout.exr +FE +W640 +H480 +A0.3 +AM2 +R3 -J

   Reads the scene with validate/pov, builds its BVH and renders it with rt.h on all cores
   (or +WT<n>) with POV-Ray's antialiasing methods, and writes PNG, OpenEXR or PPM with
   rt_image.h.
   With --ray-tree X,Y it traces one pixel's centre sample instead and writes the tree of rays
   it spawned as JSON, SVG and a page with a small render (validate/cli/raytree.c). rt --help
   lists the options. */
#define _POSIX_C_SOURCE 200809L
#include "pov/pov.h"
#include "raytree.h"
#define RT_IMPLEMENTATION
#include "rt.h"
#define RT_IMAGE_STATIC
#define RT_IMAGE_IMPLEMENTATION
#include "rt_image.h"

#include <errno.h>
#include <math.h>
#include <pthread.h>
#include <signal.h>
#include <stdarg.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <time.h>
#include <unistd.h>

#define MAX_LIBS 32

typedef struct options {
    const char *input, *output;
    int width, height;
    char type;                     /* 'N' png, 'E' exr, 'P' ppm; 0: from the output name */
    int half;                      /* EXR as half floats */
    int antialias, method, depth, jitter, samples;
    double threshold, jitter_amount, aa_gamma;
    int threads, block;
    double start_row, end_row;     /* +SR/+ER: a row number, or a fraction when in (0, 1] */
    int verbose, quiet;
    int no_debug, no_warnings;        /* -GD, -GW: POV-Ray's debug and warning streams off */
    int approximate;               /* --approximate: leave out what is beyond Whitted */
    const char *libs[MAX_LIBS + 1];   /* and the standard includes' folder */
    int nlibs;
    int ray_tree, tree_x, tree_y;  /* --ray-tree X,Y */
    const char *tree_out;          /* --ray-tree-out PREFIX */
    const char *tree_arg;          /* X,Y as given */
    /* animation: +K, +KI, +KF, +KFI, +KFF, +SF, +EF (the has_ flags: given) */
    double clock, initial_clock, final_clock;
    int has_clock, has_kfi, has_kff, initial_frame, final_frame, start_frame, end_frame;
    int animated, frame;           /* from them: an animation's frame, the one rendered */
} options;

/* ---- errors and messages ---- */
static void die(int code, const char *fmt, ...)
{
    va_list ap;
    fputs("rt: ", stderr);
    va_start(ap, fmt);
    vfprintf(stderr, fmt, ap);
    va_end(ap);
    fputc('\n', stderr);
    exit(code);
}

static char *xmalloc(size_t n)
{
    char *p = (char *)malloc(n);
    if (!p) die(1, "out of memory");
    return p;
}

static int ieq(const char *a, const char *b)
{
    for (; *a && *b; a++, b++) {
        int x = *a >= 'A' && *a <= 'Z' ? *a + 32 : *a, y = *b >= 'A' && *b <= 'Z' ? *b + 32 : *b;
        if (x != y) return 0;
    }
    return *a == *b;
}

/* ---- option values ---- */
static int parse_int(const char *opt, const char *s, int lo, int hi)
{
    char *end;
    long v;
    errno = 0;
    v = strtol(s, &end, 10);
    if (!*s || *end || errno || v < lo || v > hi) die(2, "%s: '%s' is not a whole number from %d to %d", opt, s, lo, hi);
    return (int)v;
}

static double parse_real(const char *opt, const char *s, double lo, double hi)
{
    char *end;
    double v;
    errno = 0;
    v = strtod(s, &end);
    if (!*s || *end || errno || !(v >= lo && v <= hi)) die(2, "%s: '%s' is not a number from %g to %g", opt, s, lo, hi);
    return v;
}

static int parse_bool(const char *opt, const char *s)
{
    if (ieq(s, "on") || ieq(s, "true") || ieq(s, "yes") || ieq(s, "1")) return 1;
    if (ieq(s, "off") || ieq(s, "false") || ieq(s, "no") || ieq(s, "0")) return 0;
    die(2, "%s: '%s' is not on or off", opt, s);
    return 0;
}

static void set_type(options *o, const char *opt, const char *s)
{
    char t = (char)(s[0] >= 'a' && s[0] <= 'z' ? s[0] - 32 : s[0]);
    if (t == 'N' || t == 'E' || t == 'P') {
        if (t == 'N' && s[1] && strcmp(s + 1, "8") != 0)
            die(2, "%s%s: only 8-bit PNG is supported by rt", opt, s);
        if (t != 'N' && s[1]) die(2, "%s%s: unknown output type", opt, s);
        o->type = t;
        return;
    }
    die(2, "%s%s: output type '%c' is not supported by rt (use N for PNG, E for OpenEXR, P for PPM)", opt, s, s[0] ? s[0] : ' ');
}

static void add_lib(options *o, const char *path)
{
    if (o->nlibs >= MAX_LIBS) die(2, "more than %d library paths", MAX_LIBS);
    o->libs[o->nlibs++] = path;
}

/* One POV-Ray switch: arg is "+X..." or "-X..." */
static void parse_switch(options *o, const char *arg)
{
    int on = arg[0] == '+';
    const char *s = arg + 1;
    char up[8];
    size_t i;
    for (i = 0; i < sizeof up - 1 && s[i]; i++) up[i] = (char)(s[i] >= 'a' && s[i] <= 'z' ? s[i] - 32 : s[i]);
    up[i] = 0;
#define HAS(name) (strncmp(up, name, strlen(name)) == 0)
#define VAL(name) (s + strlen(name))
    if (HAS("KFI")) { o->initial_frame = parse_int(arg, VAL("KFI"), -1000000000, 1000000000); o->has_kfi = 1; return; }
    if (HAS("KFF")) { o->final_frame = parse_int(arg, VAL("KFF"), -1000000000, 1000000000); o->has_kff = 1; return; }
    if (HAS("KI")) { o->initial_clock = parse_real(arg, VAL("KI"), -1e300, 1e300); return; }
    if (HAS("KF")) { o->final_clock = parse_real(arg, VAL("KF"), -1e300, 1e300); return; }
    if (HAS("KC")) die(2, "%s: cyclic animation is not supported by rt", arg);
    if (HAS("K")) { o->clock = parse_real(arg, VAL("K"), -1e300, 1e300); o->has_clock = 1; return; }
    if (HAS("SF")) { o->start_frame = parse_int(arg, VAL("SF"), -1000000000, 1000000000); return; }
    if (HAS("EF")) { o->end_frame = parse_int(arg, VAL("EF"), -1000000000, 1000000000); return; }
    if (HAS("WT")) { o->threads = parse_int(arg, VAL("WT"), 1, 512); return; }
    if (HAS("W")) { o->width = parse_int(arg, VAL("W"), 1, 1 << 16); return; }
    if (HAS("H")) { o->height = parse_int(arg, VAL("H"), 1, 1 << 16); return; }
    if (HAS("I") || HAS("O")) {
        if (!*VAL("I")) die(2, "%s: no file name", arg);
        if (strcmp(VAL("I"), "-") == 0) die(2, "%s: standard input and output are not supported by rt", arg);
        if (HAS("I")) o->input = VAL("I");
        else o->output = VAL("O");
        return;
    }
    if (HAS("F")) {
        if (!on) die(2, "-F: rt always writes a file");
        if (*VAL("F")) set_type(o, "+F", VAL("F"));
        return;
    }
    if (HAS("AM")) { o->method = parse_int(arg, VAL("AM"), 1, 2); return; }
    if (HAS("AG")) { o->aa_gamma = (float)parse_real(arg, VAL("AG"), 0.01, 100); return; }
    if (HAS("A")) {
        o->antialias = on;
        if (*VAL("A")) {
            o->threshold = parse_real(arg, VAL("A"), -1e300, 1e300);
            if (o->threshold < 0) o->threshold = 0;   /* clipped to 0..1 as POV-Ray */
            if (o->threshold > 1) o->threshold = 1;
            o->threshold = (float)o->threshold;       /* POV-Ray keeps it as a float */
        }
        return;
    }
    if (HAS("R")) { o->depth = parse_int(arg, VAL("R"), -1000000, 1000000); if (o->depth < 1) o->depth = 1; if (o->depth > 9) o->depth = 9; return; }
    if (HAS("J")) {
        o->jitter = on;
        if (*VAL("J")) {
            o->jitter_amount = parse_real(arg, VAL("J"), -1e300, 1e300);
            if (o->jitter_amount < 0) o->jitter_amount = 0;
            if (o->jitter_amount > 1) o->jitter_amount = 1;
        }
        return;
    }
    if (HAS("SR")) { o->start_row = parse_real(arg, VAL("SR"), 0, 1 << 16); return; }
    if (HAS("ER")) { o->end_row = parse_real(arg, VAL("ER"), 0, 1 << 16); return; }
    if (HAS("BS")) { o->block = parse_int(arg, VAL("BS"), 1, 1 << 16); if (o->block < 4) o->block = 4; return; }
    if (HAS("L")) { if (!*VAL("L")) die(2, "%s: no folder", arg); add_lib(o, VAL("L")); return; }
    if (HAS("Q")) { if (parse_int(arg, VAL("Q"), 0, 11) < 9) die(2, "%s: rt renders at quality 9 only", arg); return; }
    if (HAS("UA")) { if (on) die(2, "+UA: alpha output is not supported by rt"); return; }
    if (HAS("GA") || HAS("GS") || HAS("GR") || HAS("GW") || HAS("GD")) {
        if (HAS("GA") || HAS("GS")) o->quiet = !on;
        if (HAS("GA") || HAS("GD")) o->no_debug = !on;
        if (HAS("GA") || HAS("GW")) o->no_warnings = !on;
        return;
    }
    if (HAS("D")) { if (on) die(2, "+D: rt has no display; use -D"); return; }
    if (HAS("V")) { o->verbose = on; return; }
    if (HAS("P") && !*VAL("P")) return;               /* pause at the end: nothing to pause */
    die(2, "%s: option not supported by rt (rt --help lists the options)", arg);
#undef HAS
#undef VAL
}

static void parse_args(options *o, int argc, char **argv, int depth);

/* --ray-tree X,Y: two whole numbers from 0 */
static void parse_pixel(options *o, const char *s)
{
    const char *p = s;
    long v[2];
    int k;
    for (k = 0; k < 2; k++) {
        char *end;
        if (*p < '0' || *p > '9') break;
        errno = 0;
        v[k] = strtol(p, &end, 10);
        if (errno) break;
        if (v[k] > 1 << 20) v[k] = 1 << 20;     /* outside any image */
        p = end;
        if (k == 0 && *p++ != ',') break;
    }
    if (k < 2 || *p) die(2, "--ray-tree: '%s' is not a pixel X,Y (two whole numbers from 0)", s);
    o->ray_tree = 1;
    o->tree_arg = s;
    o->tree_x = (int)v[0];
    o->tree_y = (int)v[1];
}

/* KEY=value, POV-Ray's INI form */
static void parse_key(options *o, const char *key, const char *v)
{
    char buf[64];
    if (ieq(key, "Input_File_Name")) o->input = v;
    else if (ieq(key, "Output_File_Name")) o->output = v;
    else if (ieq(key, "Width")) o->width = parse_int(key, v, 1, 1 << 16);
    else if (ieq(key, "Height")) o->height = parse_int(key, v, 1, 1 << 16);
    else if (ieq(key, "Antialias")) o->antialias = parse_bool(key, v);
    else if (ieq(key, "Antialias_Threshold")) {
        int on = o->antialias;         /* the threshold alone does not turn antialiasing on */
        snprintf(buf, sizeof buf, "+A%s", v);
        parse_switch(o, buf);
        o->antialias = on;
    }
    else if (ieq(key, "Antialias_Depth")) { snprintf(buf, sizeof buf, "+R%s", v); parse_switch(o, buf); }
    else if (ieq(key, "Sampling_Method")) o->method = parse_int(key, v, 1, 2);
    else if (ieq(key, "Antialias_Gamma")) { snprintf(buf, sizeof buf, "+AG%s", v); parse_switch(o, buf); }
    else if (ieq(key, "Jitter")) o->jitter = parse_bool(key, v);
    else if (ieq(key, "Jitter_Amount")) {
        int on = o->jitter;
        snprintf(buf, sizeof buf, "+J%s", v);
        parse_switch(o, buf);
        o->jitter = on;
    }
    else if (ieq(key, "Output_File_Type")) set_type(o, "Output_File_Type=", v);
    else if (ieq(key, "Work_Threads")) o->threads = parse_int(key, v, 1, 512);
    else if (ieq(key, "Start_Row")) o->start_row = parse_real(key, v, 0, 1 << 16);
    else if (ieq(key, "End_Row")) o->end_row = parse_real(key, v, 0, 1 << 16);
    else if (ieq(key, "Render_Block_Size")) { snprintf(buf, sizeof buf, "+BS%s", v); parse_switch(o, buf); }
    else if (ieq(key, "Library_Path")) add_lib(o, v);
    else if (ieq(key, "Clock")) { snprintf(buf, sizeof buf, "+K%s", v); parse_switch(o, buf); }
    else if (ieq(key, "Initial_Clock")) { snprintf(buf, sizeof buf, "+KI%s", v); parse_switch(o, buf); }
    else if (ieq(key, "Final_Clock")) { snprintf(buf, sizeof buf, "+KF%s", v); parse_switch(o, buf); }
    else if (ieq(key, "Initial_Frame")) { snprintf(buf, sizeof buf, "+KFI%s", v); parse_switch(o, buf); }
    else if (ieq(key, "Final_Frame")) { snprintf(buf, sizeof buf, "+KFF%s", v); parse_switch(o, buf); }
    else if (ieq(key, "Subset_Start_Frame")) { snprintf(buf, sizeof buf, "+SF%s", v); parse_switch(o, buf); }
    else if (ieq(key, "Subset_End_Frame")) { snprintf(buf, sizeof buf, "+EF%s", v); parse_switch(o, buf); }
    else if (ieq(key, "Verbose")) o->verbose = parse_bool(key, v);
    else if (ieq(key, "Display")) { if (parse_bool(key, v)) die(2, "Display=on: rt has no display"); }
    else if (ieq(key, "Output_Alpha")) { if (parse_bool(key, v)) die(2, "Output_Alpha=on: alpha output is not supported by rt"); }
    else if (ieq(key, "Output_to_File")) { if (!parse_bool(key, v)) die(2, "Output_to_File=off: rt always writes a file"); }
    else if (ieq(key, "Bits_Per_Color")) { if (parse_int(key, v, 1, 16) != 8) die(2, "Bits_Per_Color=%s: rt writes 8-bit PNG", v); }
    else if (ieq(key, "Quality")) { snprintf(buf, sizeof buf, "+Q%s", v); parse_switch(o, buf); }
    else if (ieq(key, "All_Console")) o->quiet = o->no_debug = o->no_warnings = !parse_bool(key, v);
    else if (ieq(key, "Statistic_Console")) o->quiet = !parse_bool(key, v);
    else if (ieq(key, "Debug_Console")) o->no_debug = !parse_bool(key, v);
    else if (ieq(key, "Warning_Console")) o->no_warnings = !parse_bool(key, v);
    else if (ieq(key, "Pause_When_Done") || ieq(key, "Render_Console")) parse_bool(key, v);
    else die(2, "%s: INI key not supported by rt", key);
}

static char *trim(char *s)
{
    char *e;
    while (*s == ' ' || *s == '\t') s++;
    e = s + strlen(s);
    while (e > s && (e[-1] == ' ' || e[-1] == '\t' || e[-1] == '\r' || e[-1] == '\n')) *--e = 0;
    if (e - s >= 2 && ((s[0] == '"' && e[-1] == '"') || (s[0] == '\'' && e[-1] == '\''))) { e[-1] = 0; s++; }
    return s;
}

/* An INI file: KEY=value lines, switches, ';' comments, [sections] ignored. Its strings live
   until the program ends. */
static void parse_ini(options *o, const char *path, int depth)
{
    FILE *f = fopen(path, "r");
    char line[4096];
    int n = 0;
    if (depth > 8) die(2, "%s: INI files nested too deep", path);
    if (!f) die(2, "%s: cannot open the INI file", path);
    while (fgets(line, sizeof line, f)) {
        char *s = line, *semi, *eq;
        n++;
        if ((semi = strchr(s, ';')) != NULL) *semi = 0;
        s = trim(s);
        if (!*s || *s == '[') continue;
        s = strcpy(xmalloc(strlen(s) + 1), s);
        if ((eq = strchr(s, '=')) != NULL && s[0] != '+' && s[0] != '-') {
            *eq = 0;
            parse_key(o, trim(s), trim(eq + 1));
        } else {
            char *argv[1];
            argv[0] = s;
            parse_args(o, 1, argv, depth + 1);
        }
    }
    fclose(f);
    (void)n;
}

static void usage(void)
{
    puts("usage: rt [options] [scene.pov | file.ini | KEY=value ...]\n"
         "POV-Ray's options, with POV-Ray's meaning:\n"
         "  +I<file>        scene file (or give it as an argument)\n"
         "  +O<file>        output file (default: the scene's name with the type's extension)\n"
         "  +W<n> +H<n>     image size (default 320 x 240)\n"
         "  +FN +FE +FP     PNG (8-bit sRGB, default), OpenEXR (linear, 32-bit float), PPM\n"
         "  +A[t] -A        antialiasing on, threshold t (default 0.3) / off (default)\n"
         "  +AM1 +AM2       antialiasing method: 1 non-recursive, 2 recursive (default 1)\n"
         "  +R<n>           antialiasing depth 1..9 (default 3)\n"
         "  +J[a] -J        jitter on (default with +A; rt's own sequence) / off\n"
         "  +AG<g>          antialiasing gamma (default 2.5)\n"
         "  +WT<n>          threads for the BVH build and the render (default: all cores)\n"
         "  +SR<n> +ER<n>   render rows n..m only (from 1; fractions of the height below 1); the rest is black\n"
         "  +BS<n>          block size (default 32)\n"
         "  +K<c>           the clock (default 0) of a scene that is not an animation; Clock=<c>\n"
         "  +KFI<n> +KFF<n> +KI<c> +KF<c>   an animation's frames and clock; +SF<n> +EF<n>: the one\n"
         "                  frame rendered (Initial_Frame= Final_Frame= Initial_Clock= Final_Clock=\n"
         "                  Subset_Start_Frame= Subset_End_Frame=); its number goes into the output\n"
         "                  name (+Oa.png, frame 7 of 1..20: a07.png), as in POV-Ray\n"
         "  +L<dir>         folder searched for #include, before /usr/share/povray-3.7/include\n"
         "  +V -V -GA -D -UA +Q9   accepted\n"
         "INI forms: Input_File_Name= Output_File_Name= Width= Height= Antialias= Antialias_Threshold=\n"
         "  Antialias_Depth= Sampling_Method= Jitter= Jitter_Amount= Output_File_Type= Work_Threads= ...\n"
         "Long options:\n"
         "  --input FILE --output FILE --width N --height N --threads N\n"
         "  --samples N     N x N stratified samples per pixel instead of POV-Ray's antialiasing\n"
         "  --half          OpenEXR as 16-bit half floats, as POV-Ray writes it\n"
         "  --ray-tree X,Y  no image: trace the centre of pixel (X, Y) (from the top-left, from 0;\n"
         "                  no antialiasing) and write every ray it spawns to PREFIX.json,\n"
         "                  PREFIX.svg and PREFIX.html (with a render); PREFIX is the output\n"
         "                  name without its extension, plus .ray-tree (scene.pov ->\n"
         "                  scene.ray-tree.json, scene.ray-tree.svg, scene.ray-tree.html)\n"
         "  --ray-tree-out PREFIX   the files' names for --ray-tree, without .json, .svg, .html\n"
         "  --approximate   render without what is beyond a Whitted tracer (radiosity, photons,\n"
         "                  media, subsurface, focal blur), warning of each (otherwise an error)\n"
         "  --quiet         no statistics    --help    --version");
}

static const char *long_value(int argc, char **argv, int *i, const char *arg, const char *name)
{
    size_t n = strlen(name);
    if (strncmp(arg, name, n) != 0) return NULL;
    if (arg[n] == '=') return arg + n + 1;
    if (arg[n] != 0) return NULL;
    if (*i + 1 >= argc) die(2, "%s needs a value", name);
    return argv[++*i];
}

static void parse_args(options *o, int argc, char **argv, int depth)
{
    int i;
    for (i = 0; i < argc; i++) {
        const char *a = argv[i], *v;
        size_t n = strlen(a);
        if (a[0] == '-' && a[1] == '-') {
            if (strcmp(a, "--help") == 0) { usage(); exit(0); }
            if (strcmp(a, "--version") == 0) { puts("rt " RT_VERSION); exit(0); }
            if (strcmp(a, "--half") == 0) { o->half = 1; continue; }
            if (strcmp(a, "--quiet") == 0) { o->quiet = 1; continue; }
            if (strcmp(a, "--approximate") == 0) { o->approximate = 1; continue; }
            if ((v = long_value(argc, argv, &i, a, "--input")) != NULL) { o->input = v; continue; }
            if ((v = long_value(argc, argv, &i, a, "--output")) != NULL) { o->output = v; continue; }
            if ((v = long_value(argc, argv, &i, a, "--width")) != NULL) { o->width = parse_int("--width", v, 1, 1 << 16); continue; }
            if ((v = long_value(argc, argv, &i, a, "--height")) != NULL) { o->height = parse_int("--height", v, 1, 1 << 16); continue; }
            if ((v = long_value(argc, argv, &i, a, "--threads")) != NULL) { o->threads = parse_int("--threads", v, 1, 512); continue; }
            if ((v = long_value(argc, argv, &i, a, "--samples")) != NULL) { o->samples = parse_int("--samples", v, 1, 64); continue; }
            if ((v = long_value(argc, argv, &i, a, "--ray-tree-out")) != NULL) {
                if (!*v) die(2, "--ray-tree-out: no file name");
                o->tree_out = v;
                continue;
            }
            if ((v = long_value(argc, argv, &i, a, "--ray-tree")) != NULL) { parse_pixel(o, v); continue; }
            die(2, "%s: unknown option (rt --help lists the options)", a);
        }
        if ((a[0] == '+' || a[0] == '-') && a[1]) { parse_switch(o, a); continue; }
        if (strchr(a, '=')) {
            char *k = strcpy(xmalloc(n + 1), a), *eq = strchr(k, '=');
            *eq = 0;
            parse_key(o, trim(k), trim(eq + 1));
            continue;
        }
        if (n > 4 && ieq(a + n - 4, ".ini")) { parse_ini(o, a, depth); continue; }
        o->input = a;
    }
}

static double now(void)
{
    struct timespec ts;
    clock_gettime(CLOCK_MONOTONIC, &ts);
    return ts.tv_sec + ts.tv_nsec * 1e-9;
}

/* processor time of the whole process, all threads: the trace's work, which a loaded machine
   does not stretch as it does the wall clock */
static double cpu_now(void)
{
    struct timespec ts;
    clock_gettime(CLOCK_PROCESS_CPUTIME_ID, &ts);
    return ts.tv_sec + ts.tv_nsec * 1e-9;
}

/* ---- rendering: rt_render on every thread, one block at a time ---- */
typedef struct job {
    const rt_scene *scene;
    rt_render_desc rd;             /* the image; each block's call sets its rectangle */
    int block, row0, row1;
    int bx, nblocks;
    int next;                      /* next block to take */
    int done_blocks;
    rt_result failed;
    pthread_mutex_t lock;
    pthread_cond_t cond;
    int running;
    rt_stats stats;
} job;

/* The scene's working space (POV-Ray's gamma handling) to linear, for antialiasing. */
static double to_linear(double v, void *user)
{
    return pov_value_to_linear((const pov_scene *)user, v);
}

/* The blocks are POV-Ray's render blocks, from (0, row0): method 1 depends on them, and
   rt_render wastes nothing on whole ones. */
static void *work(void *arg)
{
    job *J = (job *)arg;
    rt_stats st;
    rt_render_desc rd = J->rd;
    uint32_t shadow_cache[8] = {0};
    int k, i;
    memset(&st, 0, sizeof st);
    rd.stats = &st;
    rd.shadow_cache = shadow_cache;
    for (;;) {
        rt_result r;
        pthread_mutex_lock(&J->lock);
        k = J->next < J->nblocks && J->failed == RT_OK ? J->next++ : -1;
        pthread_mutex_unlock(&J->lock);
        if (k < 0) break;
        rd.col_begin = (k % J->bx) * J->block;
        rd.row_begin = J->row0 + (k / J->bx) * J->block;
        rd.col_end = rd.width - rd.col_begin < J->block ? rd.width : rd.col_begin + J->block;
        rd.row_end = J->row1 - rd.row_begin < J->block ? J->row1 : rd.row_begin + J->block;
        r = rt_render(J->scene, &rd);
        pthread_mutex_lock(&J->lock);
        if (r != RT_OK) J->failed = r;
        J->done_blocks++;
        pthread_cond_signal(&J->cond);
        pthread_mutex_unlock(&J->lock);
    }
    pthread_mutex_lock(&J->lock);
    for (i = 0; i < RT_RAY_TYPES; i++) J->stats.rays[i] += st.rays[i];
    J->stats.nodes_visited += st.nodes_visited;
    J->stats.prims_tested += st.prims_tested;
    J->stats.samples += st.samples;
    J->running--;
    pthread_cond_signal(&J->cond);
    pthread_mutex_unlock(&J->lock);
    return NULL;
}

/* ---- no partial output: a signal removes the temporary file being written ---- */
/* (static because a signal handler can reach nothing else) */
static char tmp_exr[4200], tmp_rt[4200], tmp_json[4200], tmp_svg[4200], tmp_html[4200];
static volatile sig_atomic_t writing;

static void on_signal(int sig)
{
    if (writing) { unlink(tmp_exr); unlink(tmp_rt); unlink(tmp_json); unlink(tmp_svg); unlink(tmp_html); }
    signal(sig, SIG_DFL);
    raise(sig);
}

static void catch_signals(const char *out)
{
    static const int sigs[] = {SIGINT, SIGTERM, SIGHUP, SIGQUIT, SIGPIPE};
    size_t i;
    struct sigaction sa;
    snprintf(tmp_exr, sizeof tmp_exr, "%s.tmp.%ld", out, (long)getpid());   /* rt_image.h's name */
    snprintf(tmp_rt, sizeof tmp_rt, "%s.tmp", out);                        /* rt.h's name (PPM) */
    memset(&sa, 0, sizeof sa);
    sa.sa_handler = on_signal;
    sigemptyset(&sa.sa_mask);
    for (i = 0; i < sizeof sigs / sizeof *sigs; i++) sigaction(sigs[i], &sa, NULL);
}

static void warning(void *user, const char *msg)
{
    const options *o = (const options *)user;
    /* what --approximate left out is said even with --quiet: the image is not the scene's */
    if (!o->quiet || strstr(msg, "warning: approximation: ")) fprintf(stderr, "rt: %s\n", msg);
}

/* The scene's own console output, as POV-Ray prints it: #debug text as it is (its newlines
   are the scene's), each #warning a line. */
static void debug_text(void *user, const char *text)
{
    const options *o = (const options *)user;
    if (!o->no_debug) fputs(text, stderr);
}

static void scene_warning(void *user, const char *line)
{
    const options *o = (const options *)user;
    if (!o->no_warnings) fprintf(stderr, "%s\n", line);
}

static const char *ext_of(char type) { return type == 'E' ? ".exr" : type == 'P' ? ".ppm" : ".png"; }

/* POV-Ray's render rectangle: a value in [0, 1) (start) or [0, 1] (end) is a fraction of
   the height, anything else a row number from 1. Returns a row index from 0. POV-Ray keeps
   the value as a float, which decides the rounding of fractions (0.9 * 30 is 26.99999...). */
static int start_row(double v, int height)
{
    float f = (float)v;
    return f >= 0 && f < 1 ? (int)(height * (double)f) : (int)(f - 1);
}

static int end_row(double v, int height)
{
    float f = (float)v;
    return f >= 0 && f <= 1 ? (int)(height * (double)f) - 1 : (int)(f - 1);
}

/* ---- the BVH build on every thread: rt_scene_desc.parallel_for over a pool of threads ---- */
typedef struct pool {
    pthread_mutex_t lock;
    pthread_cond_t work, done;
    pthread_t *th;
    int nth;                       /* helper threads (the caller works too) */
    int n, next, finished, busy, quit;
    void (*task)(int i, void *data);
    void *data;
} pool;

static void *pool_main(void *arg)
{
    pool *p = (pool *)arg;
    pthread_mutex_lock(&p->lock);
    for (;;) {
        void (*task)(int, void *);
        void *data;
        int i;
        while (!p->quit && p->next >= p->n) pthread_cond_wait(&p->work, &p->lock);
        if (p->quit) break;
        i = p->next++;
        task = p->task;
        data = p->data;
        pthread_mutex_unlock(&p->lock);
        task(i, data);
        pthread_mutex_lock(&p->lock);
        if (++p->finished == p->n) pthread_cond_broadcast(&p->done);
    }
    pthread_mutex_unlock(&p->lock);
    return NULL;
}

static void pool_for(int n, void (*task)(int i, void *data), void *data, void *user)
{
    pool *p = (pool *)user;
    int i;
    pthread_mutex_lock(&p->lock);
    if (p->busy) {                 /* called from a task: no nesting, run it here */
        pthread_mutex_unlock(&p->lock);
        for (i = 0; i < n; i++) task(i, data);
        return;
    }
    p->busy = 1;
    p->task = task;
    p->data = data;
    p->n = n;
    p->next = 0;
    p->finished = 0;
    pthread_cond_broadcast(&p->work);
    while (p->next < p->n) {
        i = p->next++;
        pthread_mutex_unlock(&p->lock);
        task(i, data);
        pthread_mutex_lock(&p->lock);
        p->finished++;
    }
    while (p->finished < p->n) pthread_cond_wait(&p->done, &p->lock);
    p->n = p->next = p->finished = 0;
    p->busy = 0;
    pthread_mutex_unlock(&p->lock);
}

/* nthreads - 1 helpers; returns 0 when none could be started (the build then runs alone) */
static int pool_start(pool *p, int nthreads)
{
    int i;
    memset(p, 0, sizeof *p);
    if (nthreads < 2) return 0;
    p->th = (pthread_t *)calloc((size_t)nthreads - 1, sizeof *p->th);
    if (!p->th) return 0;
    pthread_mutex_init(&p->lock, NULL);
    pthread_cond_init(&p->work, NULL);
    pthread_cond_init(&p->done, NULL);
    for (i = 0; i < nthreads - 1; i++) {
        if (pthread_create(&p->th[i], NULL, pool_main, p) != 0) break;
        p->nth++;
    }
    return p->nth > 0;
}

static void pool_stop(pool *p)
{
    int i;
    if (!p->th) return;
    pthread_mutex_lock(&p->lock);
    p->quit = 1;
    pthread_cond_broadcast(&p->work);
    pthread_mutex_unlock(&p->lock);
    for (i = 0; i < p->nth; i++) pthread_join(p->th[i], NULL);
    pthread_mutex_destroy(&p->lock);
    pthread_cond_destroy(&p->work);
    pthread_cond_destroy(&p->done);
    free(p->th);
    p->th = NULL;
}

/* ---- --ray-tree: one sample's rays, as JSON, SVG and a page with a render ---- */

static void tree_to_linear(const void *user, float *rgb, size_t n) { pov_to_linear((const pov_scene *)user, rgb, n); }

/* The page's render: one sample at each pixel's centre, as the tree's sample is taken, so
   that at full size the marked pixel is the tree's colour; a longer side over
   TREE_RENDER_MAX is scaled down to it (the same view, fewer samples). Linear light. */
#define TREE_RENDER_MAX 480

static float *tree_render(const options *o, const pov_scene *ps, int *w, int *h)
{
    rt_render_desc rd;
    rt_context ctx;
    int i, j, big = o->width > o->height ? o->width : o->height;
    float *img;
    *w = o->width;
    *h = o->height;
    if (big > TREE_RENDER_MAX) {
        *w = (int)((double)o->width * TREE_RENDER_MAX / big + 0.5);
        *h = (int)((double)o->height * TREE_RENDER_MAX / big + 0.5);
        if (*w < 1) *w = 1;
        if (*h < 1) *h = 1;
    }
    img = (float *)malloc((size_t)*w * *h * 3 * sizeof *img);
    if (!img) die(1, "--ray-tree: out of memory");
    memset(&rd, 0, sizeof rd);
    rd.width = o->width;
    rd.height = o->height;
    rd.camera = &ps->camera;
    rd.programs.raygen = ps->raygen;
    rd.programs.user = ps->raygen_user;
    rt_context_init(&ctx, ps->scene, &rd);
    for (j = 0; j < *h; j++)
        for (i = 0; i < *w; i++) {
            double x = *w == o->width ? i + 0.5 : (i + 0.5) * o->width / *w;
            double y = *h == o->height ? j + 0.5 : (j + 0.5) * o->height / *h;
            rt_color c = rt_sample_ex(&ctx, x, y).color;
            float *p = img + 3 * ((size_t)j * *w + i);
            p[0] = c.r; p[1] = c.g; p[2] = c.b;
        }
    pov_to_linear(ps, img, (size_t)*w * *h);
    return img;
}

/* The page's render as the bytes of a PNG file (libpng, through rt_image.h), written to a
   temporary file and read back. */
static unsigned char *tree_png(const options *o, const pov_scene *ps, size_t *size,
                               int *w, int *h)
{
    char path[4200];
    rt_image_error ierr;
    float *img = tree_render(o, ps, w, h);
    unsigned char *png;
    FILE *f;
    long n = 0;
    const char *dir = getenv("TMPDIR");
    snprintf(path, sizeof path, "%s/rt-ray-tree-%ld.png", dir && *dir ? dir : "/tmp", (long)getpid());
    if (rt_image_write_png(path, img, *w, *h, &ierr) != RT_IMAGE_OK) die(1, "%s", ierr.message);
    free(img);
    f = fopen(path, "rb");
    if (!f || fseek(f, 0, SEEK_END) != 0 || (n = ftell(f)) <= 0 || fseek(f, 0, SEEK_SET) != 0) {
        if (f) fclose(f);
        unlink(path);
        die(1, "%s: cannot read the page's render back", path);
    }
    png = (unsigned char *)xmalloc((size_t)n);
    *size = fread(png, 1, (size_t)n, f);
    fclose(f);
    unlink(path);
    if (*size != (size_t)n) die(1, "%s: cannot read the page's render back", path);
    return png;
}

/* Writes path through path.tmp (the name is in tmp, for the signal handler); 0 on success. */
static int write_tree_file(const char *path, char *tmp, const raytree *t, const raytree_info *info,
                           int (*writer)(const raytree *, const raytree_info *, FILE *))
{
    FILE *f;
    int bad;
    snprintf(tmp, 4200, "%s.tmp", path);
    f = fopen(tmp, "w");
    if (!f) return -1;
    bad = writer(t, info, f) != 0;
    bad |= fclose(f) != 0;
    if (bad) unlink(tmp);
    return bad ? -1 : 0;
}

/* --ray-tree's programs share rt_programs.user: the recorder's tree and the scene's raygen */
typedef struct tree_user { raytree *t; const pov_scene *ps; } tree_user;

static void tree_record(rt_context *ctx, const rt_ray_record *rec, void *user)
{
    raytree_record(ctx, rec, ((tree_user *)user)->t);
}

static rt_color tree_raygen(rt_context *ctx, double x, double y, void *user)
{
    const pov_scene *ps = ((tree_user *)user)->ps;
    return ps->raygen(ctx, x, y, ps->raygen_user);
}

static void ray_tree(const options *o, const pov_scene *ps, const char *out, double t_parse, double t_build)
{
    raytree t;
    tree_user tu;
    raytree_info info;
    rt_render_desc rd;
    rt_context ctx;
    char *json, *svg, *html;
    size_t n = strlen(out);
    unsigned char *image;
    float lin[3];
    rt_sample_result sample;
    const char *dot = strrchr(out, '.'), *slash = strrchr(out, '/');
    /* the files: PREFIX.json and PREFIX.svg */
    if (o->tree_out) n = strlen(o->tree_out);
    else if (dot && (!slash || dot > slash)) n = (size_t)(dot - out);
    json = xmalloc(n + 32);
    svg = xmalloc(n + 32);
    html = xmalloc(n + 32);
    memcpy(json, o->tree_out ? o->tree_out : out, n);
    strcpy(json + n, o->tree_out ? ".json" : ".ray-tree.json");
    memcpy(svg, json, n);
    strcpy(svg + n, o->tree_out ? ".svg" : ".ray-tree.svg");
    memcpy(html, json, n);
    strcpy(html + n, o->tree_out ? ".html" : ".ray-tree.html");
    if (strlen(json) > 4000) die(2, "--ray-tree: file name too long");

    raytree_init(&t);
    memset(&rd, 0, sizeof rd);
    rd.width = o->width;
    rd.height = o->height;
    rd.camera = &ps->camera;
    tu.t = &t;
    tu.ps = ps;
    rd.programs.record = tree_record;
    if (ps->raygen) rd.programs.raygen = tree_raygen;
    rd.programs.user = &tu;
    rt_context_init(&ctx, ps->scene, &rd);
    memset(&info, 0, sizeof info);
    info.scene = o->input;
    info.x = o->tree_x;
    info.y = o->tree_y;
    info.width = o->width;
    info.height = o->height;
    info.camera = &ps->camera;
    info.max_trace_level = ps->settings.max_trace_level;
    info.adc_bailout = ps->settings.adc_bailout;
    info.to_linear = tree_to_linear;
    info.to_linear_user = ps;
    /* the very sample the render takes at the pixel's centre */
    sample = rt_sample_ex(&ctx, o->tree_x + 0.5, o->tree_y + 0.5);
    info.has_ray = sample.has_ray;
    info.color = sample.color;
    lin[0] = info.color.r; lin[1] = info.color.g; lin[2] = info.color.b;
    pov_to_linear(ps, lin, 1);
    info.file_color = rt_rgb(lin[0], lin[1], lin[2]);
    if (t.out_of_memory) die(1, "--ray-tree: out of memory");
    if (raytree_link(&t) != 0) die(1, "--ray-tree: the recorded rays do not form a tree");
    image = tree_png(o, ps, &info.image_png_size, &info.image_width, &info.image_height);
    info.image_png = image;

    catch_signals(json);
    writing = 1;
    if (write_tree_file(json, tmp_json, &t, &info, raytree_write_json) != 0) die(1, "%s: cannot write the file", json);
    if (write_tree_file(svg, tmp_svg, &t, &info, raytree_write_svg) != 0) {
        unlink(tmp_json);
        die(1, "%s: cannot write the file", svg);
    }
    if (write_tree_file(html, tmp_html, &t, &info, raytree_write_html) != 0) {
        unlink(tmp_json); unlink(tmp_svg);
        die(1, "%s: cannot write the file", html);
    }
    /* all three are complete: now they take their names */
    if (rename(tmp_json, json) != 0) {
        unlink(tmp_json); unlink(tmp_svg); unlink(tmp_html);
        die(1, "%s: cannot write the file", json);
    }
    if (rename(tmp_svg, svg) != 0) {
        unlink(tmp_svg); unlink(tmp_html); unlink(json);
        die(1, "%s: cannot write the file", svg);
    }
    if (rename(tmp_html, html) != 0) {
        unlink(tmp_html); unlink(json); unlink(svg);
        die(1, "%s: cannot write the file", html);
    }
    writing = 0;
    if (!o->quiet)
        fprintf(stderr,
                "rt: %s, pixel (%d, %d) of %d x %d -> %s, %s, %s\n"
                "  Parse Time: %10.3f s\n"
                "  Build Time: %10.3f s\n"
                "  Rays:       %10lu primary, %lu reflected, %lu transmitted, %lu shadow\n"
                "  Colour:     %g %g %g\n",
                o->input, o->tree_x, o->tree_y, o->width, o->height, json, svg, html, t_parse, t_build,
                (unsigned long)raytree_count(&t, RT_RAY_PRIMARY), (unsigned long)raytree_count(&t, RT_RAY_REFLECTED),
                (unsigned long)raytree_count(&t, RT_RAY_TRANSMITTED), (unsigned long)raytree_count(&t, RT_RAY_SHADOW),
                (double)info.file_color.r, (double)info.file_color.g, (double)info.file_color.b);
    raytree_free(&t);
    free(image);
    free(json);
    free(svg);
    free(html);
}

/* ---- the steps of a run: options -> load -> render -> write -> statistics ---- */
typedef struct run {
    char *out;                     /* the output file */
    int nthreads;
    double t_parse, t_build, t_trace, cpu_trace;
    int row0, row1;                /* the rows rendered (+SR/+ER) */
    float *fb;
    rt_stats stats;
} run;

/* POV-Ray 3.7's frames: an animation unless Initial_Frame and Final_Frame are both unset
   (0) or both 1; its frames run from max(initial, 0) to max(final, that), the unset ones 1.
   rt renders one frame: the subset's first (+SF), else the animation's first. */
static void animation(options *o)
{
    int i = o->has_kfi ? o->initial_frame : 0, f = o->has_kff ? o->final_frame : 0;
    if ((i == 0 && f == 0) || (i == 1 && f == 1)) return;
    o->animated = 1;
    o->initial_frame = o->has_kfi && o->initial_frame > 0 ? o->initial_frame : o->has_kfi ? 0 : 1;
    f = o->has_kff ? o->final_frame : 1;
    o->final_frame = f > o->initial_frame ? f : o->initial_frame;
    o->frame = o->start_frame >= -1000000000 ? o->start_frame : o->initial_frame;
    if (o->end_frame >= -1000000000 && o->end_frame != o->frame)
        die(2, "+SF%d +EF%d: rt renders one frame of an animation; give +SF and +EF the same frame", o->frame, o->end_frame);
    if (o->frame < o->initial_frame || o->frame > o->final_frame)
        die(2, "+SF%d: the frame is outside %d..%d", o->frame, o->initial_frame, o->final_frame);
    if (o->final_frame == o->initial_frame)
        fprintf(stderr, "rt: warning: frames %d..%d: the clock is NaN, as POV-Ray 3.7 makes it for one frame\n",
                o->initial_frame, o->final_frame);
}

static void parse_options(options *o, int argc, char **argv, run *R)
{
    memset(o, 0, sizeof *o);
    o->width = 320; o->height = 240;
    o->method = 1; o->depth = 3; o->threshold = 0.3f; o->jitter = 1; o->jitter_amount = 1; o->aa_gamma = 2.5;
    o->block = 32; o->start_row = -1; o->end_row = -1;
    o->final_clock = 1; o->initial_frame = 1; o->start_frame = o->end_frame = -1000000001;
    if (argc < 2) { usage(); exit(2); }
    parse_args(o, argc - 1, argv + 1, 0);
    if (!o->input) die(2, "no scene file (+I<file>)");
    animation(o);
    if (!o->type) {
        size_t n = o->output ? strlen(o->output) : 0;
        o->type = n > 4 && ieq(o->output + n - 4, ".exr") ? 'E' : n > 4 && ieq(o->output + n - 4, ".ppm") ? 'P' : 'N';
    }
    {   /* POV-Ray's default output name: the scene's, with the type's extension; an
           animation's frame number before the extension, as many digits as the last frame's */
        const char *base = o->output ? o->output : o->input, *slash = strrchr(base, '/');
        const char *dot = strrchr(slash ? slash : base, '.');
        size_t n = dot ? (size_t)(dot - base) : strlen(base);
        char num[16] = "";
        if (o->animated) {
            int digits = 1, f;
            for (f = o->final_frame; f >= 10; f /= 10) digits++;
            snprintf(num, sizeof num, "%0*d", digits, o->frame);
        }
        R->out = xmalloc(strlen(base) + strlen(num) + 5);
        memcpy(R->out, base, n);
        strcpy(R->out + n, num);
        strcat(R->out, o->output && dot ? dot : ext_of(o->type));
    }
    if (strlen(R->out) > 4000) die(2, "output file name too long");
    if (o->ray_tree && (o->tree_x >= o->width || o->tree_y >= o->height))
        die(2, "--ray-tree %s: the pixel is outside the %d x %d image", o->tree_arg, o->width, o->height);
    R->nthreads = o->threads ? o->threads : (int)sysconf(_SC_NPROCESSORS_ONLN);
    if (R->nthreads < 1) R->nthreads = 1;
}

/* The scene, read and with its BVH built on every thread */
static void load(options *o, pov_scene *ps, run *R)
{
    pov_options po;
    rt_scene_desc sd;
    pool bp;
    char err[1024];
    double t0;
    po = pov_options_default();
    po.image_width = o->width;
    po.image_height = o->height;
    /* POV-Ray's +L adds to the library paths of its povray.ini, which hold the standard
       includes; rt has no povray.ini, so their folder comes after the given ones */
    if (o->nlibs) o->libs[o->nlibs++] = "/usr/share/povray-3.7/include";
    po.library_paths = o->nlibs ? o->libs : NULL;
    po.library_path_count = o->nlibs;
    po.warning = warning;
    po.debug = debug_text;
    po.scene_warning = scene_warning;
    po.user = o;
    if (o->animated) {
        int first = o->initial_frame, last = o->final_frame;
        double span = o->final_clock - o->initial_clock;
        /* one frame: POV-Ray 3.7.0 divides the clock's span by 0 frames (x86's 0/0 and
           inf*0 are the NaN with the sign bit: str() writes -nan) */
        po.clock_delta = last > first ? span / (last - first) : span != 0 ? copysign(HUGE_VAL, span) : -NAN;
        po.clock = last > first ? o->initial_clock + po.clock_delta * (o->frame - first) : -NAN;
        po.clock_on = 1;
        po.frame_number = o->frame;
        po.initial_frame = first;
        po.final_frame = last;
        po.initial_clock = o->initial_clock;
        po.final_clock = o->final_clock;
    }
    else if (o->has_clock) { po.clock = o->clock; po.clock_on = 1; }   /* POV-Ray: frames set it */
    po.approximate = o->approximate;
    memset(&sd, 0, sizeof sd);
    if (pool_start(&bp, R->nthreads)) {
        sd.parallel_for = pool_for;
        sd.parallel_user = &bp;
    }
    po.scene_desc = &sd;
    t0 = now();
    if (pov_load(o->input, &po, ps, err, sizeof err) != 0) die(1, "%s", err);
    R->t_parse = now() - t0;
    t0 = now();
    if (rt_scene_commit(ps->scene) != RT_OK) die(1, "%s: the scene could not be built", o->input);
    R->t_build = now() - t0;
    pool_stop(&bp);
}

/* The image (working-space values), with a progress bar on a terminal */
static void render(const options *o, const pov_scene *ps, run *R)
{
    job J;
    rt_antialias *aa = &J.rd.antialias;
    pthread_t *th;
    double t0, c0, last = 0;
    int i, nthreads = R->nthreads, tty = isatty(2), progress = 0;
    memset(&J, 0, sizeof J);
    R->row0 = o->start_row >= 0 ? start_row(o->start_row, o->height) : 0;
    R->row1 = o->end_row >= 0 ? end_row(o->end_row, o->height) + 1 : o->height;
    if (R->row0 < 0 || R->row0 >= o->height) die(2, "+SR: the start row is outside the image");
    if (R->row1 < 1 || R->row1 > o->height) die(2, "+ER: the end row is outside the image");
    if (R->row0 >= R->row1) die(2, "+SR/+ER: the start row is after the end row");
    R->fb = (float *)calloc((size_t)o->width * o->height * 3, sizeof(float));
    if (!R->fb) die(1, "out of memory for a %d x %d image", o->width, o->height);
    J.scene = ps->scene;
    J.rd.width = o->width;
    J.rd.height = o->height;
    J.rd.camera = &ps->camera;
    J.rd.programs.raygen = ps->raygen;
    J.rd.programs.user = ps->raygen_user;
    J.rd.framebuffer = R->fb;
    J.rd.samples = o->samples;
    if (o->samples < 1 && o->antialias) {
        aa->method = o->method;
        aa->threshold = o->threshold;
        aa->depth = o->depth;
        aa->jitter = o->jitter && o->jitter_amount > 0;
        aa->jitter_amount = o->jitter_amount;
        aa->gamma = o->aa_gamma;
        if (ps->gamma_mode != POV_GAMMA_LINEAR) {
            aa->to_linear = to_linear;
            aa->to_linear_user = (void *)ps;
        }
        aa->block_size = o->block;
        aa->rect_begin = R->row0;
        aa->rect_end = R->row1;
    }
    J.block = o->block;
    J.row0 = R->row0;
    J.row1 = R->row1;
    J.bx = (o->width + o->block - 1) / o->block;
    J.nblocks = J.bx * ((R->row1 - R->row0 + o->block - 1) / o->block);
    if (nthreads > J.nblocks) nthreads = J.nblocks;
    pthread_mutex_init(&J.lock, NULL);
    pthread_cond_init(&J.cond, NULL);
    th = (pthread_t *)calloc((size_t)nthreads, sizeof *th);
    if (!th) die(1, "out of memory");

    t0 = now();
    c0 = cpu_now();
    J.running = nthreads;
    for (i = 0; i < nthreads; i++)
        if (pthread_create(&th[i], NULL, work, &J) != 0) die(1, "cannot start a thread");
    pthread_mutex_lock(&J.lock);
    while (J.running > 0) {
        struct timespec ts;
        double t;
        clock_gettime(CLOCK_REALTIME, &ts);
        ts.tv_nsec += 200000000;
        if (ts.tv_nsec >= 1000000000) { ts.tv_sec++; ts.tv_nsec -= 1000000000; }
        pthread_cond_timedwait(&J.cond, &J.lock, &ts);
        t = now() - t0;
        if (tty && !o->quiet && t > 1 && t - last >= 0.2) {
            int pct = (int)(100.0 * J.done_blocks / J.nblocks), bar = pct / 5;
            fprintf(stderr, "\rrt: rendering [%.*s%*s] %3d%%  %.1f s", bar, "====================", 20 - bar, "", pct, t);
            last = t;
            progress = 1;
        }
    }
    pthread_mutex_unlock(&J.lock);
    for (i = 0; i < nthreads; i++) pthread_join(th[i], NULL);
    R->t_trace = now() - t0;
    R->cpu_trace = cpu_now() - c0;
    if (progress) fprintf(stderr, "\r%60s\r", "");
    pthread_mutex_destroy(&J.lock);
    pthread_cond_destroy(&J.cond);
    free(th);
    if (J.failed != RT_OK) die(1, "%s: %s", o->input, rt_result_string(J.failed));
    R->stats = J.stats;
    R->nthreads = nthreads;
}

/* The file, linear, whole or not at all */
static void write_image(const options *o, const pov_scene *ps, run *R)
{
    rt_image_error ierr;
    rt_image_result ir;
    const char *out = R->out;
    pov_to_linear(ps, R->fb, (size_t)o->width * o->height);
    catch_signals(out);
    writing = 1;
    if (o->type == 'E' && o->half) ir = rt_image_write_exr_half(out, R->fb, o->width, o->height, &ierr);
    else if (o->type == 'E') ir = rt_image_write_exr(out, R->fb, o->width, o->height, &ierr);
    else if (o->type == 'P') {
        rt_result r = rt_write_ppm(out, R->fb, o->width, o->height);
        ir = r == RT_OK ? RT_IMAGE_OK : RT_IMAGE_ERROR_IO;
        snprintf(ierr.message, sizeof ierr.message, "%s: %s", out, rt_result_string(r));
    } else ir = rt_image_write_png(out, R->fb, o->width, o->height, &ierr);
    writing = 0;
    if (ir != RT_IMAGE_OK) die(1, "%s", ierr.message);
}

static void statistics(const options *o, const pov_scene *ps, const run *R)
{
    const uint64_t *r = R->stats.rays;
    size_t rendered = (size_t)o->width * (R->row1 - R->row0);
    uint64_t samples = R->stats.samples;
    if (o->quiet) return;
    fprintf(stderr,
            "rt: %s -> %s (%d x %d, %s)\n"
            "  Scene:      spheres %lu, planes %lu, triangles %lu, lights %lu%s\n"
            "  Parse Time: %10.3f s\n"
            "  Build Time: %10.3f s\n"
            "  Trace Time: %10.3f s  (%d thread%s, %.3f CPU-seconds)\n"
            "  Pixels:     %10lu   Samples: %12llu   Smpls/Pxl: %.2f\n"
            "  Rays:       %10llu primary, %llu reflected, %llu transmitted, %llu shadow\n",
            o->input, R->out, o->width, o->height,
            o->samples > 1 ? "stratified samples" : !o->antialias ? "no antialiasing" : o->method == 2 ? "antialiasing method 2" : "antialiasing method 1",
            (unsigned long)ps->spheres, (unsigned long)ps->planes, (unsigned long)ps->triangles,
            (unsigned long)ps->lights, ps->rejected ? " (some degenerate ones dropped)" : "",
            R->t_parse, R->t_build, R->t_trace, R->nthreads, R->nthreads == 1 ? "" : "s", R->cpu_trace,
            (unsigned long)rendered, (unsigned long long)samples, rendered ? (double)samples / rendered : 0.0,
            (unsigned long long)r[RT_RAY_PRIMARY], (unsigned long long)r[RT_RAY_REFLECTED],
            (unsigned long long)r[RT_RAY_TRANSMITTED], (unsigned long long)r[RT_RAY_SHADOW]);
}

int main(int argc, char **argv)
{
    options o;
    pov_scene ps;
    run R;
    memset(&R, 0, sizeof R);
    parse_options(&o, argc, argv, &R);
    load(&o, &ps, &R);
    if (o.ray_tree) ray_tree(&o, &ps, R.out, R.t_parse, R.t_build);
    else {
        render(&o, &ps, &R);
        write_image(&o, &ps, &R);
        statistics(&o, &ps, &R);
    }
    pov_scene_free(&ps);
    free(R.fb);
    free(R.out);
    return 0;
}
