/* Result codes with a per-thread message, and the process-wide log callback.
 *
 * The log callback never runs inside the library's critical regions (the global lock held, or a
 * world being stepped): messages are queued and delivered when the thread leaves the outermost
 * region, so a callback may call the library (even destroy the world that logged) without a
 * deadlock or a use-after-free. A callback also never changes the message rc_last_error()
 * reports for the call that logged. */
#ifndef RC_CORE_ERROR_H
#define RC_CORE_ERROR_H

#include "react_c.h"

#if defined(__GNUC__)
#define RC_PRINTF(a, b) __attribute__((format(printf, a, b)))
#else
#define RC_PRINTF(a, b)
#endif

#if defined(_MSC_VER)
#define RC_THREAD_LOCAL __declspec(thread)
#else
#define RC_THREAD_LOCAL _Thread_local
#endif

/* Records a failure message for rc_last_error() and returns code, so a check reads
 * `return rc_fail(RC_ERR_..., "what: %g", x);`. */
int32_t rc_fail(int32_t code, const char* fmt, ...) RC_PRINTF(2, 3);
/* Clears the message: every public entry point that succeeds calls it. */
int32_t rc_ok(void);
void rc_log(int32_t level, const char* fmt, ...) RC_PRINTF(2, 3);
int32_t rc_log_enabled(int32_t level);

/* A critical region of this thread (nestable): log messages wait until the outermost one ends. */
void rc_log_hold(void);
void rc_log_release(void);

#endif
