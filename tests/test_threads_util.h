/* Threads for the C tests (POSIX threads, or Win32 threads on Windows), and a watchdog: a call
 * that must not hang runs on a thread of its own, and the test fails (instead of CTest timing
 * out minutes later) if it has not returned in time. */
#ifndef RC_TEST_THREADS_UTIL_H
#define RC_TEST_THREADS_UTIL_H

#if !defined(_WIN32) && !defined(_POSIX_C_SOURCE)
#define _POSIX_C_SOURCE 200809L /* clock_gettime; include this header first */
#endif

#include <stdio.h>
#include <stdlib.h>

#if defined(_WIN32)
#include <windows.h>
typedef HANDLE test_thread;
typedef struct test_thread_start {
    void (*fn)(void*);
    void* arg;
} test_thread_start;
static DWORD WINAPI test_thread_entry(LPVOID p)
{
    test_thread_start s = *(test_thread_start*)p;
    free(p);
    s.fn(s.arg);
    return 0;
}
static inline int test_thread_create(test_thread* t, void (*fn)(void*), void* arg)
{
    test_thread_start* s = (test_thread_start*)malloc(sizeof *s);
    if (!s) return 0;
    s->fn = fn, s->arg = arg;
    *t = CreateThread(NULL, 0, test_thread_entry, s, 0, NULL);
    return *t != NULL;
}
static inline void test_thread_join(test_thread t)
{
    WaitForSingleObject(t, INFINITE);
    CloseHandle(t);
}
/* 1 if the thread ended within ms milliseconds (it is then joined). */
static inline int test_thread_join_within(test_thread t, int ms)
{
    if (WaitForSingleObject(t, (DWORD)ms) != WAIT_OBJECT_0) return 0;
    CloseHandle(t);
    return 1;
}
#else
#include <pthread.h>
#include <time.h>
typedef struct test_thread_state {
    pthread_t id;
    void (*fn)(void*);
    void* arg;
    pthread_mutex_t mu;
    pthread_cond_t cv;
    int done;
} test_thread_state;
typedef test_thread_state* test_thread;
static void* test_thread_entry(void* p)
{
    test_thread_state* s = (test_thread_state*)p;
    s->fn(s->arg);
    pthread_mutex_lock(&s->mu);
    s->done = 1;
    pthread_cond_broadcast(&s->cv);
    pthread_mutex_unlock(&s->mu);
    return NULL;
}
static inline int test_thread_create(test_thread* t, void (*fn)(void*), void* arg)
{
    test_thread_state* s = (test_thread_state*)calloc(1, sizeof *s);
    if (!s) return 0;
    s->fn = fn, s->arg = arg;
    pthread_mutex_init(&s->mu, NULL);
    pthread_cond_init(&s->cv, NULL);
    if (pthread_create(&s->id, NULL, test_thread_entry, s) != 0) {
        free(s);
        return 0;
    }
    *t = s;
    return 1;
}
static inline void test_thread_join(test_thread t)
{
    pthread_join(t->id, NULL);
    pthread_mutex_destroy(&t->mu);
    pthread_cond_destroy(&t->cv);
    free(t);
}
static inline int test_thread_join_within(test_thread t, int ms)
{
    struct timespec until;
    clock_gettime(CLOCK_REALTIME, &until);
    until.tv_sec += ms / 1000;
    until.tv_nsec += (long)(ms % 1000) * 1000000L;
    if (until.tv_nsec >= 1000000000L) until.tv_sec += 1, until.tv_nsec -= 1000000000L;
    pthread_mutex_lock(&t->mu);
    int rc = 0;
    while (!t->done && rc == 0) rc = pthread_cond_timedwait(&t->cv, &t->mu, &until);
    int done = t->done;
    pthread_mutex_unlock(&t->mu);
    if (!done) return 0;
    test_thread_join(t);
    return 1;
}
#endif

/* Runs fn(arg) on a thread and waits up to ms; on a hang prints what and exits the test with a
 * failure (a hung thread cannot be joined or cancelled safely). RC_TEST_WATCHDOG_SCALE
 * (environment, > 1) stretches every limit, for instrumented builds (scripts/check_sanitizers.sh
 * sets 4: ASan and TSan run these calls 5 to 15 times slower). */
static inline void run_with_watchdog(const char* what, void (*fn)(void*), void* arg, int ms)
{
    const char* scale = getenv("RC_TEST_WATCHDOG_SCALE");
    if (scale && atof(scale) > 1.0 && atof(scale) <= 100.0) ms = (int)(ms * atof(scale));
    test_thread t;
    if (!test_thread_create(&t, fn, arg)) {
        fprintf(stderr, "watchdog: cannot start a thread for %s\n", what);
        exit(1);
    }
    if (!test_thread_join_within(t, ms)) {
        fprintf(stderr, "watchdog: %s did not return within %d ms (hang or deadlock)\n", what, ms);
        fflush(stderr);
        _Exit(1);
    }
}

#endif
