/* The few atomic operations the library needs (C11 <stdatomic.h> is not in every compiler a game
 * engine uses): 32-bit loads and stores with acquire/release order, and a pointer pair of the
 * same. */
#ifndef RC_CORE_ATOMIC_H
#define RC_CORE_ATOMIC_H

#include <stdint.h>

#if defined(_MSC_VER) && !defined(__clang__)
#include <intrin.h>
/* On x86 and x64, aligned loads and stores are atomic; the barrier keeps the compiler's order. */
static __inline int32_t rc_atomic_load_i32(const volatile int32_t* p) { int32_t v = *p; _ReadWriteBarrier(); return v; }
static __inline void rc_atomic_store_i32(volatile int32_t* p, int32_t v) { _ReadWriteBarrier(); *p = v; }
static __inline uint32_t rc_atomic_load_u32(const volatile uint32_t* p) { uint32_t v = *p; _ReadWriteBarrier(); return v; }
static __inline void rc_atomic_store_u32(volatile uint32_t* p, uint32_t v) { _ReadWriteBarrier(); *p = v; }
static __inline void* rc_atomic_load_ptr(void* const volatile* p) { void* v = *p; _ReadWriteBarrier(); return v; }
static __inline void rc_atomic_store_ptr(void* volatile* p, void* v) { _ReadWriteBarrier(); *p = v; }
static __inline int32_t rc_atomic_add_i32(volatile int32_t* p, int32_t v) { return _InterlockedExchangeAdd((volatile long*)p, v) + v; }
#else
static inline int32_t rc_atomic_load_i32(const int32_t* p) { return __atomic_load_n(p, __ATOMIC_ACQUIRE); }
static inline void rc_atomic_store_i32(int32_t* p, int32_t v) { __atomic_store_n(p, v, __ATOMIC_RELEASE); }
static inline uint32_t rc_atomic_load_u32(const uint32_t* p) { return __atomic_load_n(p, __ATOMIC_ACQUIRE); }
static inline void rc_atomic_store_u32(uint32_t* p, uint32_t v) { __atomic_store_n(p, v, __ATOMIC_RELEASE); }
static inline void* rc_atomic_load_ptr(void* const* p) { return __atomic_load_n(p, __ATOMIC_ACQUIRE); }
static inline void rc_atomic_store_ptr(void** p, void* v) { __atomic_store_n(p, v, __ATOMIC_RELEASE); }
static inline int32_t rc_atomic_add_i32(int32_t* p, int32_t v) { return __atomic_add_fetch(p, v, __ATOMIC_ACQ_REL); }
#endif

#endif
