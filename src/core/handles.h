/* Slot tables behind the public handles: index + generation, so a stale handle is detected.
 * Lookups are lock-free reads of fixed arrays; allocation and release take a process-wide lock. */
#ifndef RC_CORE_HANDLES_H
#define RC_CORE_HANDLES_H

#include <stdint.h>

typedef struct rc_slot {
    void* object;        /* NULL when free */
    uint32_t generation; /* odd = live; even = free (starts at 0) */
} rc_slot;

typedef struct rc_slot_table {
    rc_slot* slots;
    int32_t capacity;
    int32_t live;
} rc_slot_table;

/* Stores object in a free slot; returns index1 (>= 1) and writes the generation, or 0 when full. */
int32_t rc_slot_alloc(rc_slot_table* table, void* object, uint32_t* out_generation);
/* The object for a handle, or NULL if the handle is null, out of range, stale or freed. */
void* rc_slot_get(const rc_slot_table* table, int32_t index1, uint32_t generation);
/* Frees the slot if the handle is live; returns the object or NULL. */
void* rc_slot_free(rc_slot_table* table, int32_t index1, uint32_t generation);

void rc_global_lock(void);
void rc_global_unlock(void);

#endif
