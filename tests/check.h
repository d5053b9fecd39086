/* check.h - the checks and the named tests of rt's test programs.

   Each test program includes this once. Its main names its tests:

       int main(int argc, char **argv)
       {
           check_init(argc, argv);
           RUN(test_sphere);              named test_sphere
           RUN_CALL(offsets(1, 1e6, 0));  named offsets(1, 1e6, 0)
           return check_summary("intersect");
       }

   and runs as  prog [--list] [PATTERN...]: only the tests whose name contains a PATTERN (or
   matches it, where it has * or ?) run; --list prints the names. A main without check_init
   and RUN still works: it runs everything, and its failures name no test.

   A failed check prints
       FAIL file:line: [test; case] expression (got ..., expected ...)
   where case is what check_case() last set (a ray, a pixel, a scene: inside loops). After
   10 failures at one line the rest are counted, not printed, and the end of the test says
   "... and N more failures at file:line". check_note() adds a line of detail to a failure
   that was printed. The program ends with check_summary(), which prints
       <name>: N checks, M failed
   and returns the exit status (nonzero when anything failed).

   CHECK(cond)                         cond must hold.
   CHECK_INT(got, expected)            integer equality (also enums and sizes).
   CHECK_NEAR(got, expected, abs)      |got - expected| <= abs.
   CHECK_REL(got, expected, rel, abs)  |got - expected| <= max(abs, rel * |expected|).
   CHECK_AT(file, line, cond) and CHECK_INT_AT, CHECK_NEAR_AT, CHECK_REL_AT: the same with
   the position given, for checks in helpers that report their caller's line.
   Each returns whether it passed. NaN never passes a numeric check. */
#ifndef RT_TEST_CHECK_H
#define RT_TEST_CHECK_H

#include <math.h>
#include <stdarg.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

/* The state lives in the one test program that includes this header. */
static long check_count_ = 0;
static long check_failed_ = 0;
static char check_test_[256];
static char check_case_[256];
static long check_test_count_ = 0, check_test_failed_ = 0;
static int check_last_shown_ = 0;

static int check_list_ = 0;
static int check_npat_ = 0;    /* the arguments that are not options */
static int check_argc_ = 0;
static char **check_argv_ = NULL;
static int check_tests_run_ = 0;

/* failures per check site, so that a check failing in a loop prints a few, then a count */
#define CHECK_SHOWN_ 10
#define CHECK_SITES_ 256
static struct { const char *file; int line; long failed; } check_site_[CHECK_SITES_];
static int check_nsite_ = 0;

/* Counts a failure at file:line and, unless that site has printed enough, starts its FAIL
   line; returns whether it did. */
static inline int check_fail_(const char *file, int line)
{
    int i;
    long n = 1;
    check_failed_++;
    check_test_failed_++;
    for (i = 0; i < check_nsite_; i++)
        if (check_site_[i].line == line && strcmp(check_site_[i].file, file) == 0) break;
    if (i < check_nsite_) n = ++check_site_[i].failed;
    else if (check_nsite_ < CHECK_SITES_) {
        check_site_[check_nsite_].file = file;
        check_site_[check_nsite_].line = line;
        check_site_[check_nsite_++].failed = 1;
    }
    check_last_shown_ = n <= CHECK_SHOWN_;
    if (!check_last_shown_) return 0;
    printf("FAIL %s:%d: ", file, line);
    if (check_test_[0] && check_case_[0]) printf("[%s; %s] ", check_test_, check_case_);
    else if (check_test_[0] || check_case_[0]) printf("[%s] ", check_test_[0] ? check_test_ : check_case_);
    return 1;
}

/* the counts of the failures that were not printed */
static inline void check_flush_(void)
{
    int i;
    for (i = 0; i < check_nsite_; i++)
        if (check_site_[i].failed > CHECK_SHOWN_)
            printf("  ... and %ld more failures at %s:%d\n", check_site_[i].failed - CHECK_SHOWN_,
                   check_site_[i].file, check_site_[i].line);
    check_nsite_ = 0;
}

/* Names the case that the following checks are about (printf format); NULL clears it. */
static inline void check_case(const char *fmt, ...)
{
    va_list ap;
    check_case_[0] = 0;
    if (!fmt) return;
    va_start(ap, fmt);
    vsnprintf(check_case_, sizeof check_case_, fmt, ap);
    va_end(ap);
}

/* A line of detail under the failure just printed (printf format; nothing if it was not). */
static inline void check_note(const char *fmt, ...)
{
    va_list ap;
    if (!check_last_shown_) return;
    va_start(ap, fmt);
    printf("    ");
    vprintf(fmt, ap);
    printf("\n");
    va_end(ap);
}

static inline int check_bool_(int ok, const char *expr, const char *file, int line)
{
    check_count_++;
    check_test_count_++;
    if (!ok && check_fail_(file, line)) printf("%s (got false, expected true)\n", expr);
    return ok;
}

static inline int check_int_(long long got, long long expected, const char *expr,
                             const char *file, int line)
{
    check_count_++;
    check_test_count_++;
    if (got != expected) {
        if (check_fail_(file, line)) printf("%s (got %lld, expected %lld)\n", expr, got, expected);
        return 0;
    }
    return 1;
}

static inline int check_near_(double got, double expected, double rel, double abs_tol,
                              const char *expr, const char *file, int line)
{
    double tol = rel * fabs(expected);
    double err = fabs(got - expected);
    if (tol < abs_tol) tol = abs_tol;
    check_count_++;
    check_test_count_++;
    /* written so that a NaN anywhere fails */
    if (!(err <= tol)) {
        if (check_fail_(file, line))
            printf("%s (got %.17g, expected %.17g, error %.3g > tolerance %.3g)\n", expr, got,
                   expected, err, tol);
        return 0;
    }
    return 1;
}

#define CHECK_AT(file, line, cond) check_bool_((cond) ? 1 : 0, #cond, file, line)
#define CHECK_INT_AT(file, line, got, expected) \
    check_int_((long long)(got), (long long)(expected), #got " == " #expected, file, line)
#define CHECK_NEAR_AT(file, line, got, expected, abs_tol) \
    check_near_((double)(got), (double)(expected), 0.0, (double)(abs_tol), \
                #got " ~ " #expected, file, line)
#define CHECK_REL_AT(file, line, got, expected, rel, abs_tol) \
    check_near_((double)(got), (double)(expected), (double)(rel), (double)(abs_tol), \
                #got " ~ " #expected, file, line)

#define CHECK(cond) CHECK_AT(__FILE__, __LINE__, cond)
#define CHECK_INT(got, expected) CHECK_INT_AT(__FILE__, __LINE__, got, expected)
#define CHECK_NEAR(got, expected, abs_tol) CHECK_NEAR_AT(__FILE__, __LINE__, got, expected, abs_tol)
#define CHECK_REL(got, expected, rel, abs_tol) \
    CHECK_REL_AT(__FILE__, __LINE__, got, expected, rel, abs_tol)

/* ---- tests: names, the filter, --list */

/* glob with * and ? (the whole name), else substring */
static inline int check_glob_(const char *p, const char *s)
{
    for (; *p; p++, s++) {
        if (*p == '*') {
            for (;; s++) {
                if (check_glob_(p + 1, s)) return 1;
                if (!*s) return 0;
            }
        }
        if (!*s || (*p != '?' && *p != *s)) return 0;
    }
    return !*s;
}

static inline int check_selected_(const char *name)
{
    int i;
    if (check_npat_ == 0) return 1;
    for (i = 1; i < check_argc_; i++) {
        const char *p = check_argv_[i];
        if (p[0] == '-') continue;
        if (strpbrk(p, "*?") ? check_glob_(p, name) : strstr(name, p) != NULL) return 1;
    }
    return 0;
}

/* prog [--list] [PATTERN...] */
static inline void check_init(int argc, char **argv)
{
    int i;
    for (i = 1; i < argc; i++) {
        if (strcmp(argv[i], "--list") == 0) check_list_ = 1;
        else if (argv[i][0] == '-') {
            fprintf(stderr, "usage: %s [--list] [PATTERN...]\n"
                            "  runs the tests whose name contains a PATTERN (a glob where it has * or ?)\n",
                    argv[0]);
            exit(strcmp(argv[i], "-h") == 0 || strcmp(argv[i], "--help") == 0 ? 0 : 2);
        } else check_npat_++;
    }
    check_argc_ = argc;
    check_argv_ = argv;
}

/* With --list, or where nothing runs, setup that only the tests need can be skipped. */
static inline int check_listing(void) { return check_list_; }

static inline int check_begin_(const char *name)
{
    if (!check_selected_(name)) return 0;
    if (check_list_) { printf("%s\n", name); return 0; }
    snprintf(check_test_, sizeof check_test_, "%s", name);
    check_case_[0] = 0;
    check_test_count_ = check_test_failed_ = 0;
    check_tests_run_++;
    return 1;
}

static inline void check_end_(void)
{
    check_flush_();
    if (check_test_failed_)
        printf("-- %s: %ld of %ld checks failed\n", check_test_, check_test_failed_, check_test_count_);
    check_test_[0] = check_case_[0] = 0;
}

/* RUN(fn): the test void fn(void), named fn. RUN_CALL(fn(args)): a test with arguments,
   named by the call as written. RUN_NAMED(name, statement): a name made at run time, as in a
   loop over cases (name is copied). */
#define RUN(fn) RUN_NAMED(#fn, fn())
#define RUN_CALL(call) RUN_NAMED(#call, call)
#define RUN_NAMED(name, stmt) do { if (check_begin_(name)) { stmt; check_end_(); } } while (0)

/* Prints the summary line; the return value is the exit status. With --list it prints
   nothing more; a filter that matched no test is a failure. */
static inline int check_summary(const char *name)
{
    int none = check_npat_ > 0 && check_tests_run_ == 0;
    check_flush_();
    if (check_list_) return 0;
    if (none) printf("%s: no test matches the names given\n", name);
    printf("%s: %ld checks, %ld failed\n", name, check_count_, check_failed_);
    return check_failed_ || none ? 1 : 0;
}

#endif
