#include "core/handles.h"

#include <stddef.h>

#if defined(_WIN32)
#include <windows.h>
static SRWLOCK g_lock = SRWLOCK_INIT;
void rc_global_lock(void) { AcquireSRWLockExclusive(&g_lock); }
void rc_global_unlock(void) { ReleaseSRWLockExclusive(&g_lock); }
#else
#include <pthread.h>
static pthread_mutex_t g_lock = PTHREAD_MUTEX_INITIALIZER;
void rc_global_lock(void) { pthread_mutex_lock(&g_lock); }
void rc_global_unlock(void) { pthread_mutex_unlock(&g_lock); }
#endif

int32_t rc_slot_alloc(rc_slot_table* table, void* object, uint32_t* out_generation)
{
    for (int32_t i = 0; i < table->capacity; ++i) {
        rc_slot* s = &table->slots[i];
        if (s->object == NULL) {
            s->generation += 1; /* even -> odd: live */
            if (s->generation == 0) s->generation = 1;
            s->object = object;
            table->live += 1;
            *out_generation = s->generation;
            return i + 1;
        }
    }
    return 0;
}

void* rc_slot_get(const rc_slot_table* table, int32_t index1, uint32_t generation)
{
    if (index1 <= 0 || index1 > table->capacity) return NULL;
    const rc_slot* s = &table->slots[index1 - 1];
    if (s->object == NULL || s->generation != generation) return NULL;
    return s->object;
}

void* rc_slot_free(rc_slot_table* table, int32_t index1, uint32_t generation)
{
    if (index1 <= 0 || index1 > table->capacity) return NULL;
    rc_slot* s = &table->slots[index1 - 1];
    if (s->object == NULL || s->generation != generation) return NULL;
    void* object = s->object;
    s->object = NULL;
    s->generation += 1; /* odd -> even: free; the old handle is now stale */
    table->live -= 1;
    return object;
}
