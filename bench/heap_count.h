/* Counting a program's heap (glibc): included in one file of a program, this defines malloc,
 * calloc, realloc, free and the aligned allocations over glibc's own (__libc_*), exported so that
 * the library linked into the program (its objects, or the shared library with -rdynamic)
 * allocates through them too. Used by bench/soak.c, bench/bench_crowd.c and
 * tests/internal/test_heap_steady.c.
 *
 * Nothing is counted until heap_count_set(1), so frames that are timed with counting off do not
 * pay for it. While it is on: the allocations made (heap_allocs) and the bytes and blocks in use
 * (heap_live_bytes, heap_live_blocks). Their difference across a window with counting on is the
 * heap's net change over it (blocks from before the window that are freed in it count too); their
 * absolute values mean nothing.
 *
 * Define RC_HEAP_COUNT before including it. Without it (the sanitizers define malloc themselves),
 * or without glibc, nothing is defined, the counts read 0 and HEAP_COUNTED is 0. */
#ifndef RC_BENCH_HEAP_COUNT_H
#define RC_BENCH_HEAP_COUNT_H

#include <stdint.h>
#include <stdlib.h>

#if defined(__GLIBC__) && defined(RC_HEAP_COUNT)
#include <malloc.h>
extern void* __libc_malloc(size_t);
extern void* __libc_calloc(size_t, size_t);
extern void* __libc_realloc(void*, size_t);
extern void __libc_free(void*);
extern void* __libc_memalign(size_t, size_t);

#define HEAP_COUNTED 1
#define RC_HEAP_EXPORT __attribute__((visibility("default")))

static int64_t g_heap_live_bytes, g_heap_live_blocks, g_heap_allocs;
static int g_heap_counting;
static inline int heap_counting(void) { return __atomic_load_n(&g_heap_counting, __ATOMIC_RELAXED); }
static void heap_in(void* p)
{
    if (!p || !heap_counting()) return;
    __atomic_add_fetch(&g_heap_live_bytes, (int64_t)malloc_usable_size(p), __ATOMIC_RELAXED);
    __atomic_add_fetch(&g_heap_live_blocks, 1, __ATOMIC_RELAXED);
    __atomic_add_fetch(&g_heap_allocs, 1, __ATOMIC_RELAXED);
}
static void heap_out(void* p)
{
    if (!p || !heap_counting()) return;
    __atomic_sub_fetch(&g_heap_live_bytes, (int64_t)malloc_usable_size(p), __ATOMIC_RELAXED);
    __atomic_sub_fetch(&g_heap_live_blocks, 1, __ATOMIC_RELAXED);
}
RC_HEAP_EXPORT void* malloc(size_t n)
{
    void* p = __libc_malloc(n);
    heap_in(p);
    return p;
}
RC_HEAP_EXPORT void* calloc(size_t a, size_t b)
{
    void* p = __libc_calloc(a, b);
    heap_in(p);
    return p;
}
RC_HEAP_EXPORT void* realloc(void* old, size_t n)
{
    if (!heap_counting()) return __libc_realloc(old, n);
    int64_t old_size = old ? (int64_t)malloc_usable_size(old) : 0;
    void* p = __libc_realloc(old, n);
    /* moved or resized: the old block is out, the new one in; realloc(p, 0) may free it and
     * return NULL; a failure keeps the old block */
    if (old && (p || n == 0)) {
        __atomic_sub_fetch(&g_heap_live_bytes, old_size, __ATOMIC_RELAXED);
        __atomic_sub_fetch(&g_heap_live_blocks, 1, __ATOMIC_RELAXED);
    }
    heap_in(p);
    return p;
}
RC_HEAP_EXPORT void free(void* p)
{
    heap_out(p);
    __libc_free(p);
}
RC_HEAP_EXPORT void* memalign(size_t a, size_t n)
{
    void* p = __libc_memalign(a, n);
    heap_in(p);
    return p;
}
RC_HEAP_EXPORT void* aligned_alloc(size_t a, size_t n) { return memalign(a, n); }
RC_HEAP_EXPORT int posix_memalign(void** out, size_t a, size_t n)
{
    void* p = __libc_memalign(a, n);
    if (!p) return 12; /* ENOMEM */
    heap_in(p);
    *out = p;
    return 0;
}

static inline void heap_count_set(int on) { __atomic_store_n(&g_heap_counting, on, __ATOMIC_RELAXED); }
static inline int64_t heap_live_bytes(void) { return __atomic_load_n(&g_heap_live_bytes, __ATOMIC_RELAXED); }
static inline int64_t heap_live_blocks(void) { return __atomic_load_n(&g_heap_live_blocks, __ATOMIC_RELAXED); }
static inline int64_t heap_allocs(void) { return __atomic_load_n(&g_heap_allocs, __ATOMIC_RELAXED); }
#else
#define HEAP_COUNTED 0
static inline void heap_count_set(int on) { (void)on; }
static inline int64_t heap_live_bytes(void) { return 0; }
static inline int64_t heap_live_blocks(void) { return 0; }
static inline int64_t heap_allocs(void) { return 0; }
#endif

#endif
