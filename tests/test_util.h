/* Assertion helpers for the C tests: each failed check prints where and why, and the test's
 * exit code is the number of failures (CTest treats nonzero as failure). */
#ifndef RC_TEST_UTIL_H
#define RC_TEST_UTIL_H

#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "react_c.h"

static int g_failures = 0;
static int g_checks = 0;

#define CHECK(cond)                                                                        \
    do {                                                                                   \
        ++g_checks;                                                                        \
        if (!(cond)) {                                                                     \
            ++g_failures;                                                                  \
            fprintf(stderr, "%s:%d: CHECK failed: %s\n", __FILE__, __LINE__, #cond);       \
        }                                                                                  \
    } while (0)

#define CHECK_MSG(cond, ...)                                                               \
    do {                                                                                   \
        ++g_checks;                                                                        \
        if (!(cond)) {                                                                     \
            ++g_failures;                                                                  \
            fprintf(stderr, "%s:%d: CHECK failed: %s: ", __FILE__, __LINE__, #cond);       \
            fprintf(stderr, __VA_ARGS__);                                                  \
            fputc('\n', stderr);                                                           \
        }                                                                                  \
    } while (0)

#define CHECK_RC(expected, call)                                                           \
    do {                                                                                   \
        int32_t rc_got_ = (call);                                                          \
        ++g_checks;                                                                        \
        if (rc_got_ != (expected)) {                                                       \
            ++g_failures;                                                                  \
            fprintf(stderr, "%s:%d: %s returned %s, expected %s (%s)\n", __FILE__, __LINE__, \
                    #call, rc_result_string(rc_got_), rc_result_string(expected),          \
                    rc_last_error());                                                      \
        }                                                                                  \
    } while (0)

#define CHECK_OK(call) CHECK_RC(RC_OK, call)

#define CHECK_NEAR(a, b, tol)                                                              \
    do {                                                                                   \
        double a_ = (a), b_ = (b);                                                         \
        ++g_checks;                                                                        \
        if (!(fabs(a_ - b_) <= (tol))) {                                                   \
            ++g_failures;                                                                  \
            fprintf(stderr, "%s:%d: |%s - %s| = |%g - %g| > %g\n", __FILE__, __LINE__, #a, \
                    #b, a_, b_, (double)(tol));                                            \
        }                                                                                  \
    } while (0)

static inline int test_finish(const char* name)
{
    printf("%s: %d checks, %d failed\n", name, g_checks, g_failures);
    return g_failures == 0 ? 0 : 1;
}

#endif
