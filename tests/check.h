/* check.h - the assertion macros of rt's tests.

   Each test program includes this once. A failed check prints
       FAIL file:line: expression (got ..., expected ...)
   and the program ends with check_summary(), which prints
       <name>: N checks, M failed
   and returns the exit status (nonzero when anything failed).

   CHECK(cond)                         cond must hold.
   CHECK_INT(got, expected)            integer equality (also enums and sizes).
   CHECK_NEAR(got, expected, abs)      |got - expected| <= abs.
   CHECK_REL(got, expected, rel, abs)  |got - expected| <= max(abs, rel * |expected|).
   NaN never passes a numeric check. */
#ifndef RT_TEST_CHECK_H
#define RT_TEST_CHECK_H

#include <math.h>
#include <stdio.h>

/* The counters live in the one test program that includes this header. */
static long check_count_ = 0;
static long check_failed_ = 0;

static inline int check_bool_(int ok, const char *expr, const char *file, int line)
{
    check_count_++;
    if (!ok) {
        check_failed_++;
        printf("FAIL %s:%d: %s (got false, expected true)\n", file, line, expr);
    }
    return ok;
}

static inline int check_int_(long long got, long long expected, const char *expr,
                             const char *file, int line)
{
    check_count_++;
    if (got != expected) {
        check_failed_++;
        printf("FAIL %s:%d: %s (got %lld, expected %lld)\n", file, line, expr, got, expected);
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
    /* written so that a NaN anywhere fails */
    if (!(err <= tol)) {
        check_failed_++;
        printf("FAIL %s:%d: %s (got %.17g, expected %.17g, error %.3g > tolerance %.3g)\n",
               file, line, expr, got, expected, err, tol);
        return 0;
    }
    return 1;
}

#define CHECK(cond) check_bool_((cond) ? 1 : 0, #cond, __FILE__, __LINE__)
#define CHECK_INT(got, expected) \
    check_int_((long long)(got), (long long)(expected), #got " == " #expected, __FILE__, __LINE__)
#define CHECK_NEAR(got, expected, abs_tol) \
    check_near_((double)(got), (double)(expected), 0.0, (double)(abs_tol), \
                #got " ~ " #expected, __FILE__, __LINE__)
#define CHECK_REL(got, expected, rel, abs_tol) \
    check_near_((double)(got), (double)(expected), (double)(rel), (double)(abs_tol), \
                #got " ~ " #expected, __FILE__, __LINE__)

/* Prints the summary line; the return value is the exit status. */
static inline int check_summary(const char *name)
{
    printf("%s: %ld checks, %ld failed\n", name, check_count_, check_failed_);
    return check_failed_ ? 1 : 0;
}

#endif
