/* Result codes with a per-thread message, and the process-wide log callback. */
#ifndef RC_CORE_ERROR_H
#define RC_CORE_ERROR_H

#include "react_c.h"

#if defined(__GNUC__)
#define RC_PRINTF(a, b) __attribute__((format(printf, a, b)))
#else
#define RC_PRINTF(a, b)
#endif

/* Records a failure message for rc_last_error() and returns code, so a check reads
 * `return rc_fail(RC_ERR_..., "what: %g", x);`. */
int32_t rc_fail(int32_t code, const char* fmt, ...) RC_PRINTF(2, 3);
/* Clears the message: every public entry point that succeeds calls it. */
int32_t rc_ok(void);
void rc_log(int32_t level, const char* fmt, ...) RC_PRINTF(2, 3);
int32_t rc_log_enabled(int32_t level);

#endif
