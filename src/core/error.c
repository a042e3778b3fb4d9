#include "core/error.h"

#include "core/atomic.h"

#include <stdarg.h>
#include <stdio.h>
#include <string.h>

#if defined(_WIN32)
#include <windows.h>
static SRWLOCK g_log_lock = SRWLOCK_INIT;
static void log_lock(void) { AcquireSRWLockExclusive(&g_log_lock); }
static void log_unlock(void) { ReleaseSRWLockExclusive(&g_log_lock); }
#else
#include <pthread.h>
static pthread_mutex_t g_log_lock = PTHREAD_MUTEX_INITIALIZER;
static void log_lock(void) { pthread_mutex_lock(&g_log_lock); }
static void log_unlock(void) { pthread_mutex_unlock(&g_log_lock); }
#endif

#define RC_MESSAGE_CAP 512
#define RC_LOG_LINE_CAP 640
#define RC_LOG_QUEUE 64

static RC_THREAD_LOCAL char g_last_error[RC_MESSAGE_CAP];
static RC_THREAD_LOCAL int32_t t_hold;        /* critical regions this thread is in */
static RC_THREAD_LOCAL int32_t t_in_callback; /* this thread is running the log callback */

/* The callback and the queue of messages waiting for it, under g_log_lock. */
static rc_log_fn g_log_fn = NULL;
static void* g_log_user = NULL;
static int32_t g_log_level = RC_LOG_WARNING;
static struct {
    int32_t level;
    char text[RC_LOG_LINE_CAP];
} g_queue[RC_LOG_QUEUE];
static int32_t g_queue_head, g_queue_count, g_queue_dropped;
static int32_t g_pending; /* g_queue_count, readable without the lock (the fast path of flush) */

int32_t rc_log_enabled(int32_t level)
{
    log_lock();
    int32_t on = g_log_fn != NULL && level <= g_log_level;
    log_unlock();
    return on;
}

static void enqueue(int32_t level, const char* text)
{
    log_lock();
    if (g_log_fn && level <= g_log_level) {
        if (g_queue_count == RC_LOG_QUEUE) { /* keep the newest */
            g_queue_head = (g_queue_head + 1) % RC_LOG_QUEUE;
            g_queue_count -= 1;
            g_queue_dropped += 1;
        }
        int32_t slot = (g_queue_head + g_queue_count) % RC_LOG_QUEUE;
        g_queue[slot].level = level;
        snprintf(g_queue[slot].text, sizeof g_queue[slot].text, "%s", text);
        g_queue_count += 1;
        rc_atomic_store_i32(&g_pending, g_queue_count);
    }
    log_unlock();
}

/* Delivers the queued messages, outside every critical region, one at a time without the log
 * lock held. A message the callback itself causes is delivered after it returns (by this loop),
 * not from inside it. */
static void flush(void)
{
    if (t_hold > 0 || t_in_callback || rc_atomic_load_i32(&g_pending) == 0) return;
    char saved[RC_MESSAGE_CAP];
    memcpy(saved, g_last_error, sizeof saved);
    t_in_callback = 1;
    for (;;) {
        int32_t level = 0, dropped = 0;
        char text[RC_LOG_LINE_CAP];
        rc_log_fn fn;
        void* user;
        log_lock();
        fn = g_log_fn, user = g_log_user;
        if (!fn) g_queue_count = 0, g_queue_dropped = 0;
        if (g_queue_count == 0) {
            rc_atomic_store_i32(&g_pending, 0);
            log_unlock();
            break;
        }
        level = g_queue[g_queue_head].level;
        memcpy(text, g_queue[g_queue_head].text, sizeof text);
        g_queue_head = (g_queue_head + 1) % RC_LOG_QUEUE;
        g_queue_count -= 1;
        rc_atomic_store_i32(&g_pending, g_queue_count);
        dropped = g_queue_dropped;
        g_queue_dropped = 0;
        log_unlock();
        if (dropped > 0) {
            char note[96];
            snprintf(note, sizeof note, "react_c: %d older log messages were dropped (queue full)", (int)dropped);
            fn(RC_LOG_WARNING, note, user);
        }
        fn(level, text, user);
    }
    t_in_callback = 0;
    memcpy(g_last_error, saved, sizeof saved); /* a call the callback made does not clear ours */
}

void rc_log_hold(void) { t_hold += 1; }

void rc_log_release(void)
{
    if (t_hold > 0) t_hold -= 1;
    if (t_hold == 0) flush();
}

int32_t rc_fail(int32_t code, const char* fmt, ...)
{
    char msg[RC_MESSAGE_CAP];
    va_list ap;
    va_start(ap, fmt);
    vsnprintf(msg, sizeof msg, fmt, ap);
    va_end(ap);
    memcpy(g_last_error, msg, sizeof msg);
    if (rc_log_enabled(RC_LOG_DEBUG)) {
        char line[RC_LOG_LINE_CAP];
        snprintf(line, sizeof line, "%s: %s", rc_result_string(code), msg);
        enqueue(RC_LOG_DEBUG, line);
        flush();
    }
    return code;
}

int32_t rc_ok(void)
{
    g_last_error[0] = '\0';
    return RC_OK;
}

void rc_log(int32_t level, const char* fmt, ...)
{
    if (!rc_log_enabled(level)) return;
    char line[RC_LOG_LINE_CAP];
    va_list ap;
    va_start(ap, fmt);
    vsnprintf(line, sizeof line, fmt, ap);
    va_end(ap);
    enqueue(level, line);
    flush();
}

RC_API const char* rc_last_error(void) { return g_last_error; }

RC_API int32_t rc_set_log_callback(rc_log_fn fn, void* user_data, int32_t max_level)
{
    if (max_level < RC_LOG_ERROR || max_level > RC_LOG_DEBUG)
        return rc_fail(RC_ERR_INVALID_ARGUMENT, "max_level %d is not in [RC_LOG_ERROR, RC_LOG_DEBUG]",
                       (int)max_level);
    log_lock();
    g_log_fn = fn;
    g_log_user = user_data;
    g_log_level = max_level;
    if (!fn) g_queue_count = 0, g_queue_dropped = 0; /* nobody to deliver them to */
    rc_atomic_store_i32(&g_pending, g_queue_count);
    log_unlock();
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
