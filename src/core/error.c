#include "core/error.h"

#include <stdarg.h>
#include <stdio.h>
#include <string.h>

#if defined(_MSC_VER)
#define RC_THREAD_LOCAL __declspec(thread)
#else
#define RC_THREAD_LOCAL _Thread_local
#endif

static RC_THREAD_LOCAL char g_last_error[512];

/* The log callback is set rarely and read on every log call; a torn read of two words is
 * harmless here because both are replaced together only while no world is stepping (documented). */
static rc_log_fn g_log_fn = NULL;
static void* g_log_user = NULL;
static int32_t g_log_level = RC_LOG_WARNING;

int32_t rc_fail(int32_t code, const char* fmt, ...)
{
    va_list ap;
    va_start(ap, fmt);
    vsnprintf(g_last_error, sizeof g_last_error, fmt, ap);
    va_end(ap);
    if (g_log_fn && g_log_level >= RC_LOG_DEBUG) {
        char line[600];
        snprintf(line, sizeof line, "%s: %s", rc_result_string(code), g_last_error);
        g_log_fn(RC_LOG_DEBUG, line, g_log_user);
    }
    return code;
}

int32_t rc_ok(void)
{
    g_last_error[0] = '\0';
    return RC_OK;
}

int32_t rc_log_enabled(int32_t level) { return g_log_fn != NULL && level <= g_log_level; }

void rc_log(int32_t level, const char* fmt, ...)
{
    if (!rc_log_enabled(level)) return;
    char line[600];
    va_list ap;
    va_start(ap, fmt);
    vsnprintf(line, sizeof line, fmt, ap);
    va_end(ap);
    g_log_fn(level, line, g_log_user);
}

RC_API const char* rc_last_error(void) { return g_last_error; }

RC_API int32_t rc_set_log_callback(rc_log_fn fn, void* user_data, int32_t max_level)
{
    if (max_level < RC_LOG_ERROR || max_level > RC_LOG_DEBUG)
        return rc_fail(RC_ERR_INVALID_ARGUMENT, "max_level %d is not in [RC_LOG_ERROR, RC_LOG_DEBUG]",
                       (int)max_level);
    g_log_fn = fn;
    g_log_user = user_data;
    g_log_level = max_level;
    return rc_ok();
}

RC_API const char* rc_result_string(int32_t result)
{
    switch (result) {
    case RC_OK: return "RC_OK";
    case RC_ERR_NULL_ARGUMENT: return "RC_ERR_NULL_ARGUMENT";
    case RC_ERR_INVALID_HANDLE: return "RC_ERR_INVALID_HANDLE";
    case RC_ERR_INVALID_ARGUMENT: return "RC_ERR_INVALID_ARGUMENT";
    case RC_ERR_NOT_FINITE: return "RC_ERR_NOT_FINITE";
    case RC_ERR_BAD_DEF: return "RC_ERR_BAD_DEF";
    case RC_ERR_OUT_OF_MEMORY: return "RC_ERR_OUT_OF_MEMORY";
    case RC_ERR_CAPACITY: return "RC_ERR_CAPACITY";
    case RC_ERR_BUFFER_TOO_SMALL: return "RC_ERR_BUFFER_TOO_SMALL";
    case RC_ERR_UNKNOWN_NAME: return "RC_ERR_UNKNOWN_NAME";
    case RC_ERR_SIMULATION: return "RC_ERR_SIMULATION";
    case RC_ERR_IO: return "RC_ERR_IO";
    case RC_ERR_PARSE: return "RC_ERR_PARSE";
    case RC_ERR_UNSUPPORTED: return "RC_ERR_UNSUPPORTED";
    case RC_ERR_WRONG_STATE: return "RC_ERR_WRONG_STATE";
    case RC_ERR_INTERNAL: return "RC_ERR_INTERNAL";
    default: return "RC_ERR_UNKNOWN_RESULT";
    }
}
