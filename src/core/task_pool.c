#include "core/task_pool.h"

#include <stdlib.h>
#include <string.h>

#include "core/atomic.h"

#if defined(_WIN32)
#include <windows.h>
typedef SRWLOCK rc_mutex;
typedef CONDITION_VARIABLE rc_cond;
typedef HANDLE rc_thread;
static void mutex_init(rc_mutex* m) { InitializeSRWLock(m); }
static void mutex_free(rc_mutex* m) { (void)m; }
static void mutex_lock(rc_mutex* m) { AcquireSRWLockExclusive(m); }
static void mutex_unlock(rc_mutex* m) { ReleaseSRWLockExclusive(m); }
static void cond_init(rc_cond* c) { InitializeConditionVariable(c); }
static void cond_free(rc_cond* c) { (void)c; }
static void cond_wait(rc_cond* c, rc_mutex* m) { SleepConditionVariableSRW(c, m, INFINITE, 0); }
static void cond_broadcast(rc_cond* c) { WakeAllConditionVariable(c); }
#else
#include <pthread.h>
typedef pthread_mutex_t rc_mutex;
typedef pthread_cond_t rc_cond;
typedef pthread_t rc_thread;
static void mutex_init(rc_mutex* m) { pthread_mutex_init(m, NULL); }
static void mutex_free(rc_mutex* m) { pthread_mutex_destroy(m); }
static void mutex_lock(rc_mutex* m) { pthread_mutex_lock(m); }
static void mutex_unlock(rc_mutex* m) { pthread_mutex_unlock(m); }
static void cond_init(rc_cond* c) { pthread_cond_init(c, NULL); }
static void cond_free(rc_cond* c) { pthread_cond_destroy(c); }
static void cond_wait(rc_cond* c, rc_mutex* m) { pthread_cond_wait(c, m); }
static void cond_broadcast(rc_cond* c) { pthread_cond_broadcast(c); }
#endif

#define RC_POOL_MAX 64

typedef struct rc_pool_worker {
    rc_task_pool* pool;
    uint32_t index;
    rc_thread thread;
    int32_t started;
} rc_pool_worker;

struct rc_task_pool {
    rc_mutex lock;
    rc_cond wake;  /* a task was enqueued, or quit */
    rc_cond idle;  /* no worker holds the last task any more */
    rc_cond done;  /* every item of the task has run */
    int32_t workers;
    int32_t quit;
    uint32_t generation; /* bumped per task */
    int32_t active;      /* workers that took the current task's description */
    /* the task (written under the lock while no worker is active) */
    rc_task_fn* fn;
    void* context;
    int32_t count, chunk;
    int32_t next;        /* atomic: the first item not yet taken */
    int32_t finished;    /* atomic: items that have run */
    rc_pool_worker worker[RC_POOL_MAX];
};

/* Takes ranges of the task until none are left. */
static void work(rc_task_pool* p, rc_task_fn* fn, void* context, int32_t count, int32_t chunk, uint32_t index)
{
    for (;;) {
        int32_t start = rc_atomic_add_i32(&p->next, chunk) - chunk;
        if (start >= count) return;
        int32_t end = start + chunk < count ? start + chunk : count;
        fn(start, end, index, context);
        if (rc_atomic_add_i32(&p->finished, end - start) == count) {
            mutex_lock(&p->lock);
            cond_broadcast(&p->done);
            mutex_unlock(&p->lock);
        }
    }
}

static void worker_loop(rc_pool_worker* wk)
{
    rc_task_pool* p = wk->pool;
    uint32_t seen = 0;
    mutex_lock(&p->lock);
    for (;;) {
        while (!p->quit && seen == p->generation) cond_wait(&p->wake, &p->lock);
        if (p->quit) break;
        seen = p->generation;
        rc_task_fn* fn = p->fn;
        void* context = p->context;
        int32_t count = p->count, chunk = p->chunk;
        p->active += 1;
        mutex_unlock(&p->lock);
        work(p, fn, context, count, chunk, wk->index);
        mutex_lock(&p->lock);
        p->active -= 1;
        if (p->active == 0) cond_broadcast(&p->idle);
    }
    mutex_unlock(&p->lock);
}

#if defined(_WIN32)
static DWORD WINAPI thread_main(LPVOID arg)
{
    worker_loop(arg);
    return 0;
}
static int thread_start(rc_pool_worker* wk)
{
    wk->thread = CreateThread(NULL, 0, thread_main, wk, 0, NULL);
    return wk->thread != NULL;
}
static void thread_join(rc_pool_worker* wk)
{
    WaitForSingleObject(wk->thread, INFINITE);
    CloseHandle(wk->thread);
}
#else
static void* thread_main(void* arg)
{
    worker_loop(arg);
    return NULL;
}
static int thread_start(rc_pool_worker* wk) { return pthread_create(&wk->thread, NULL, thread_main, wk) == 0; }
static void thread_join(rc_pool_worker* wk) { pthread_join(wk->thread, NULL); }
#endif

rc_task_pool* rc_task_pool_create(int32_t workers)
{
    if (workers < 2 || workers > RC_POOL_MAX) return NULL;
    rc_task_pool* p = calloc(1, sizeof *p);
    if (!p) return NULL;
    mutex_init(&p->lock);
    cond_init(&p->wake);
    cond_init(&p->idle);
    cond_init(&p->done);
    p->workers = workers;
    for (int32_t k = 1; k < workers; ++k) {
        rc_pool_worker* wk = &p->worker[k];
        wk->pool = p;
        wk->index = (uint32_t)k;
        wk->started = thread_start(wk);
        if (!wk->started) {
            rc_task_pool_destroy(p);
            return NULL;
        }
    }
    return p;
}

void rc_task_pool_destroy(rc_task_pool* p)
{
    if (!p) return;
    mutex_lock(&p->lock);
    p->quit = 1;
    cond_broadcast(&p->wake);
    mutex_unlock(&p->lock);
    for (int32_t k = 1; k < p->workers; ++k)
        if (p->worker[k].started) thread_join(&p->worker[k]);
    cond_free(&p->done);
    cond_free(&p->idle);
    cond_free(&p->wake);
    mutex_free(&p->lock);
    free(p);
}

void* rc_task_pool_enqueue(rc_task_fn* task, int32_t item_count, int32_t min_range, void* task_context,
                           void* user_task_context)
{
    rc_task_pool* p = user_task_context;
    mutex_lock(&p->lock);
    while (p->active > 0) cond_wait(&p->idle, &p->lock); /* a late worker still holds the last task */
    p->fn = task;
    p->context = task_context;
    p->count = item_count;
    p->chunk = min_range > 0 ? min_range : 1;
    rc_atomic_store_i32(&p->next, 0);
    rc_atomic_store_i32(&p->finished, 0);
    p->generation += 1;
    cond_broadcast(&p->wake);
    mutex_unlock(&p->lock);
    return p;
}

void rc_task_pool_finish(void* user_task, void* user_task_context)
{
    (void)user_task_context;
    rc_task_pool* p = user_task;
    work(p, p->fn, p->context, p->count, p->chunk, 0);
    mutex_lock(&p->lock);
    while (rc_atomic_load_i32(&p->finished) < p->count) cond_wait(&p->done, &p->lock);
    mutex_unlock(&p->lock);
}
