/* The built-in worker pool (rc_world_def.thread_count > 1 without the engine's own task
 * callbacks): thread_count - 1 threads that sleep until a task is enqueued, then take ranges of
 * its items with the calling thread. One task at a time per pool; enqueue and finish have the
 * shape of rc_enqueue_task_fn and rc_finish_task_fn (react_c.h), so the world drives either the
 * same way. No allocation after creation. */
#ifndef RC_CORE_TASK_POOL_H
#define RC_CORE_TASK_POOL_H

#include <stdint.h>

#include "react_c.h"

typedef struct rc_task_pool rc_task_pool;

/* workers: the calling thread included, in [2, 64]. NULL when threads could not be started. */
rc_task_pool* rc_task_pool_create(int32_t workers);
/* Stops and joins the threads. Not while a task is enqueued. */
void rc_task_pool_destroy(rc_task_pool* pool);
/* rc_enqueue_task_fn: user_task_context is the pool. Returns the pool (finish waits on it). */
void* rc_task_pool_enqueue(rc_task_fn* task, int32_t item_count, int32_t min_range, void* task_context,
                           void* user_task_context);
/* rc_finish_task_fn: the calling thread works on the task too (as worker 0), then waits. */
void rc_task_pool_finish(void* user_task, void* user_task_context);

#endif
