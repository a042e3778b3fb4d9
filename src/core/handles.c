#include "core/handles.h"

#include <stddef.h>

#include "core/atomic.h"
#include "core/error.h"

#if defined(_WIN32)
#include <windows.h>
static SRWLOCK g_lock = SRWLOCK_INIT;
static void lock_impl(void) { AcquireSRWLockExclusive(&g_lock); }
static void unlock_impl(void) { ReleaseSRWLockExclusive(&g_lock); }
#else
#include <pthread.h>
static pthread_mutex_t g_lock = PTHREAD_MUTEX_INITIALIZER;
static void lock_impl(void) { pthread_mutex_lock(&g_lock); }
static void unlock_impl(void) { pthread_mutex_unlock(&g_lock); }
#endif

/* Holding the lock is a critical region: the log callback (which may call the library) runs
 * only after it is released. */
void rc_global_lock(void)
{
    rc_log_hold();
    lock_impl();
}

void rc_global_unlock(void)
{
    unlock_impl();
    rc_log_release();
}

/* Slots change only under the lock; lookups read them without it, as a sequence lock: the
 * generation before and after the object pointer must agree (a slot freed and reused in
 * between changes it twice). */
int32_t rc_slot_alloc(rc_slot_table* table, void* object, uint32_t* out_generation)
{
    for (int32_t i = 0; i < table->capacity; ++i) {
        rc_slot* s = &table->slots[i];
        if (rc_atomic_load_ptr(&s->object) == NULL) {
            uint32_t g = s->generation + 1; /* even -> odd: live */
            if (g == 0) g = 1;
            rc_atomic_store_ptr(&s->object, object);
            rc_atomic_store_u32(&s->generation, g);
            table->live += 1;
            *out_generation = g;
            return i + 1;
        }
    }
    return 0;
}

void* rc_slot_get(const rc_slot_table* table, int32_t index1, uint32_t generation)
{
    if (index1 <= 0 || index1 > table->capacity) return NULL;
    const rc_slot* s = &table->slots[index1 - 1];
    if ((generation & 1u) == 0 || rc_atomic_load_u32(&s->generation) != generation) return NULL;
    void* object = rc_atomic_load_ptr(&s->object);
    if (rc_atomic_load_u32(&s->generation) != generation) return NULL;
    return object;
}

void* rc_slot_free(rc_slot_table* table, int32_t index1, uint32_t generation)
{
    if (index1 <= 0 || index1 > table->capacity) return NULL;
    rc_slot* s = &table->slots[index1 - 1];
    if (rc_atomic_load_ptr(&s->object) == NULL || s->generation != generation) return NULL;
    void* object = s->object;
    rc_atomic_store_u32(&s->generation, generation + 1); /* odd -> even: free; the old handle is now stale */
    rc_atomic_store_ptr(&s->object, NULL);
    table->live -= 1;
    return object;
}
