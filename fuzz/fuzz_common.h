/* Shared by the fuzz targets: the library's promises as checks. A broken promise prints what
 * was called and what came back, then aborts, which libFuzzer reports as a crash (and saves the
 * input). */
#ifndef RC_FUZZ_COMMON_H
#define RC_FUZZ_COMMON_H

#include <math.h>
#include <stdint.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "react_c.h"

#define FUZZ_FAIL(...)                                                     \
    do {                                                                   \
        fprintf(stderr, "\n== react_c promise broken at %s:%d: ", __FILE__, __LINE__); \
        fprintf(stderr, __VA_ARGS__);                                      \
        fprintf(stderr, "\n");                                             \
        abort();                                                           \
    } while (0)

#define FUZZ_ASSERT(cond, ...)                                             \
    do {                                                                   \
        if (!(cond)) FUZZ_FAIL(__VA_ARGS__);                               \
    } while (0)

/* A code react_c.h documents. */
static inline int fuzz_documented(int32_t r) { return r <= 0 && r >= RC_ERR_INTERNAL; }

/* Checks one call's result: a documented code, and a message with every failure. Returns r. */
static inline int32_t fuzz_result(int32_t r, const char* call)
{
    FUZZ_ASSERT(fuzz_documented(r), "%s returned %d, not a documented code", call, (int)r);
    if (r != RC_OK) {
        const char* m = rc_last_error();
        FUZZ_ASSERT(m != NULL && m[0] != '\0', "%s returned %s with an empty rc_last_error()", call,
                    rc_result_string(r));
        FUZZ_ASSERT(strlen(m) < 4096, "%s: rc_last_error() is %zu chars", call, strlen(m));
    }
    return r;
}
#define CALL(expr) fuzz_result((expr), #expr)

static inline void fuzz_finite(const float* v, int n, const char* what)
{
    for (int i = 0; i < n; ++i) FUZZ_ASSERT(isfinite(v[i]), "%s[%d] = %g after RC_OK", what, i, (double)v[i]);
}

static inline void fuzz_unit_quat(const float* q, const char* what, int index)
{
    fuzz_finite(q, 4, what);
    double n = sqrt((double)q[0] * q[0] + (double)q[1] * q[1] + (double)q[2] * q[2] + (double)q[3] * q[3]);
    FUZZ_ASSERT(fabs(n - 1.0) < 1e-3, "%s %d: |q| = %g (%g %g %g %g) after RC_OK", what, index, n, (double)q[0],
                (double)q[1], (double)q[2], (double)q[3]);
}

static inline void fuzz_contact_flag(int32_t f, const char* what)
{
    FUZZ_ASSERT(f == RC_CONTACT_UNKNOWN || f == RC_CONTACT_OFF || f == RC_CONTACT_ON, "%s = %d", what, (int)f);
}

static inline void fuzz_check_pose(const rc_pose* p, const char* what)
{
    fuzz_finite(p->root_position, 3, what);
    fuzz_unit_quat(p->root_rotation, what, -1);
    for (int j = 0; j < RC_JOINT_COUNT; ++j) fuzz_unit_quat(p->joint_rotations[j], what, j);
    fuzz_contact_flag(p->foot_contact[0], "foot_contact[0]");
    fuzz_contact_flag(p->foot_contact[1], "foot_contact[1]");
}

/* Reads bytes off the front of the input; zeros past its end. */
typedef struct fuzz_stream {
    const uint8_t* p;
    size_t n;
} fuzz_stream;

static inline uint8_t fs_u8(fuzz_stream* s)
{
    if (s->n == 0) return 0;
    s->n--;
    return *s->p++;
}

static inline uint32_t fs_u32(fuzz_stream* s)
{
    uint32_t v = 0;
    for (int i = 0; i < 4; ++i) v |= (uint32_t)fs_u8(s) << (8 * i);
    return v;
}

/* A float: mostly from a table of ordinary and extreme values, sometimes raw bits. */
static inline float fs_float(fuzz_stream* s)
{
    static const float table[] = {0.0f, 1.0f, -1.0f, 0.5f, 1.75f, 1.0f / 60.0f, 1.0f / 480.0f, 10.0f,
                                  100.0f, 1000.0f, 1e5f, 1e6f, 1e9f, 3e38f, -3e38f, 1e-30f,
                                  1e-45f, -0.0f, 0.1f, 0.999f, 2.0f, 60.0f, 70.0f, 500.0f,
                                  5.0f, 1e-5f, 1e-6f, -1e5f, 3.0f, 0.35f, 1.0e-3f, 0.0f};
    uint8_t b = fs_u8(s);
    if (b < 0xE0) return table[b % (sizeof table / sizeof table[0])] * (b >= 0x80 && b < 0xA0 ? -1.0f : 1.0f);
    if (b < 0xE8) return (b & 1) ? NAN : (b & 2 ? -INFINITY : INFINITY);
    uint32_t u = fs_u32(s);
    float f;
    memcpy(&f, &u, sizeof f);
    return f;
}

/* An integer near the interesting edges of a range [lo, hi]. */
static inline int32_t fs_int(fuzz_stream* s, int32_t lo, int32_t hi)
{
    uint8_t b = fs_u8(s);
    switch (b >> 5) {
    case 0: return lo;
    case 1: return hi;
    case 2: return lo - 1;
    case 3: return (int32_t)((int64_t)hi + 1 > INT32_MAX ? INT32_MAX : hi + 1);
    case 4: return (b & 1) ? INT32_MIN : INT32_MAX;
    default: {
        int64_t span = (int64_t)hi - lo + 1;
        return (int32_t)(lo + (int64_t)(fs_u8(s) | (fs_u8(s) << 8)) % (span > 0 ? span : 1));
    }
    }
}

#endif
