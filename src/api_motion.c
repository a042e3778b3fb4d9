/* The public motion API (include/react_c_motion.h): argument validation, the motion slot table,
 * and the calls into src/motion/. Every call holds the global lock while it uses a motion, so a
 * motion destroyed on another thread is never touched half-way. */
#if !defined(_WIN32)
#define _POSIX_C_SOURCE 200809L
#endif
#include <limits.h>
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <sys/stat.h>
#if !defined(_WIN32)
#include <fcntl.h>
#include <unistd.h>
#endif

#include "core/error.h"
#include "core/handles.h"
#include "math/pose_math.h"
#include "motion/bvh.h"
#include "motion/clip.h"
#include "motion/contacts.h"
#include "motion/retarget.h"
#include "motion/skeleton_map.h"
#include "react_c.h"
#include "react_c_motion.h"

_Static_assert(RC_CHANNEL_ZROTATION == RC_CH_ZROT && RC_CHANNEL_XPOSITION == RC_CH_XPOS, "channel ids");
_Static_assert(RC_LOOP_ADVANCE == RC_CLIP_ADVANCE && RC_LOOP_WRAP == RC_CLIP_WRAP, "loop ids");
_Static_assert(RC_MOTION_SLOT_COUNT == RC_SLOT_COUNT && RC_MOTION_SLOT_LEFT_TOE == RC_SLOT_L_TOE, "slot ids");
_Static_assert(RC_SKELETON_CUSTOM == RC_CONV_CUSTOM && RC_SKELETON_UNITY == RC_CONV_UNITY, "convention ids");
_Static_assert(RC_SKELETON_BIPED == RC_CONV_BIPED && RC_SKELETON_UNREAL == RC_CONV_UNREAL && RC_SKELETON_GUESSED == RC_CONV_GUESSED,
               "convention ids");
_Static_assert(RC_MOTION_MAX_JOINTS == RC_BVH_MAX_JOINTS && RC_MOTION_MAX_FRAMES == RC_BVH_MAX_FRAMES, "limits");
_Static_assert(RC_MOTION_MAX_VALUES == RC_BVH_MAX_VALUES, "limits");

typedef struct rc_motion {
    rc_clip clip;
    rc_skeleton_map map;
    rc_retarget rt;
    float target_height;        /* 0 = fitted */
    rc_proportions target_dims; /* used when target_height > 0 */
    int32_t has_target_dims;
    rc_contact_params contact;
    /* scratch for sampling, joint_count entries each */
    float (*lq)[4], (*lp)[3], (*wq)[4], (*wp)[3];
} rc_motion;

static rc_slot g_motion_slots[RC_MAX_MOTIONS];
static rc_slot_table g_motions = {g_motion_slots, RC_MAX_MOTIONS, 0};

/* ---------------------------------------------------------------------------------------------
 * Helpers
 * ------------------------------------------------------------------------------------------- */

static void motion_free(rc_motion* m)
{
    if (!m) return;
    rc_clip_free(&m->clip);
    free(m->lq), free(m->lp), free(m->wq), free(m->wp);
    free(m);
}

/* Looks the handle up and takes the lock; on failure the lock is released. */
static int32_t acquire(rc_motion_id id, rc_motion** out)
{
    rc_global_lock();
    rc_motion* m = (rc_motion*)rc_slot_get(&g_motions, id.index1, id.generation);
    if (!m) {
        rc_global_unlock();
        *out = NULL;
        return rc_fail(RC_ERR_INVALID_HANDLE, "motion handle {%d, %u} is null, destroyed or stale", (int)id.index1,
                       (unsigned)id.generation);
    }
    *out = m;
    return RC_OK;
}

static int32_t release(int32_t code)
{
    rc_global_unlock();
    return code;
}

static void update_retarget(rc_motion* m)
{
    rc_retarget_prepare(&m->clip, &m->map, m->target_height, m->has_target_dims ? &m->target_dims : NULL, &m->rt);
}

static int32_t run_contacts(rc_motion* m)
{
    const int32_t* J = m->map.joint;
    int32_t pts[2][2] = {{J[RC_BODY_L_FOOT], J[RC_SLOT_L_TOE]}, {J[RC_BODY_R_FOOT], J[RC_SLOT_R_TOE]}};
    if (pts[0][0] < 0) pts[0][0] = pts[0][1], pts[0][1] = -1;
    if (pts[1][0] < 0) pts[1][0] = pts[1][1], pts[1][1] = -1;
    if (pts[0][0] < 0 || pts[1][0] < 0) { /* nothing to measure: flags unknown */
        if (!m->clip.contacts) {
            int32_t cap = m->clip.frame_capacity > m->clip.frame_count ? m->clip.frame_capacity : m->clip.frame_count;
            m->clip.contacts = (int8_t*)malloc((size_t)cap * 2 + 2);
            if (!m->clip.contacts) return RC_ERR_OUT_OF_MEMORY;
        }
        memset(m->clip.contacts, RC_CONTACT_UNKNOWN, (size_t)m->clip.frame_count * 2);
        return RC_OK;
    }
    return rc_contacts_detect(&m->clip, (const int32_t(*)[2])pts, rc_clip_has_reference_frame(&m->clip), &m->contact);
}

static int32_t alloc_scratch(rc_motion* m)
{
    size_t n = (size_t)m->clip.joint_count;
    m->lq = (float(*)[4])malloc(n * sizeof *m->lq);
    m->lp = (float(*)[3])malloc(n * sizeof *m->lp);
    m->wq = (float(*)[4])malloc(n * sizeof *m->wq);
    m->wp = (float(*)[3])malloc(n * sizeof *m->wp);
    return (m->lq && m->lp && m->wq && m->wp) ? RC_OK : RC_ERR_OUT_OF_MEMORY;
}

/* Stores a finished motion in the table. Takes ownership of m. */
static int32_t publish(rc_motion* m, rc_motion_id* out)
{
    rc_global_lock();
    uint32_t gen = 0;
    int32_t index1 = rc_slot_alloc(&g_motions, m, &gen);
    rc_global_unlock();
    if (index1 == 0) {
        motion_free(m);
        return rc_fail(RC_ERR_CAPACITY, "more than %d motions alive", RC_MAX_MOTIONS);
    }
    out->index1 = index1;
    out->generation = gen;
    return rc_ok();
}

static int32_t check_contact_def(const rc_contact_def* d, rc_contact_params* out)
{
    rc_contact_def def = rc_default_contact_def();
    if (d) {
        if (d->struct_size < sizeof(uint32_t) || d->struct_size > sizeof(rc_contact_def))
            return rc_fail(RC_ERR_BAD_DEF, "rc_contact_def.struct_size %u is not from rc_default_contact_def()",
                           (unsigned)d->struct_size);
        memcpy(&def, d, d->struct_size); /* an older, smaller struct keeps the newer defaults */
        def.struct_size = sizeof def;
    }
    const float* f[4] = {&def.height_on, &def.height_off, &def.speed_on, &def.speed_off};
    for (int i = 0; i < 4; ++i)
        if (!rc_finitef(*f[i])) return rc_fail(RC_ERR_NOT_FINITE, "rc_contact_def has a non-finite threshold");
    if (!(def.height_on >= 0.0f && def.height_on <= 1.0f) || !(def.height_off >= def.height_on && def.height_off <= 1.0f))
        return rc_fail(RC_ERR_INVALID_ARGUMENT, "contact heights must satisfy 0 <= height_on (%g) <= height_off (%g) <= 1 m",
                       (double)def.height_on, (double)def.height_off);
    if (!(def.speed_on >= 0.0f && def.speed_on <= 100.0f) || !(def.speed_off >= def.speed_on && def.speed_off <= 100.0f))
        return rc_fail(RC_ERR_INVALID_ARGUMENT, "contact speeds must satisfy 0 <= speed_on (%g) <= speed_off (%g) <= 100 m/s",
                       (double)def.speed_on, (double)def.speed_off);
    if (def.min_frames < 1 || def.min_frames > 1000)
        return rc_fail(RC_ERR_INVALID_ARGUMENT, "contact min_frames %d is not in [1, 1000]", (int)def.min_frames);
    out->height_on = def.height_on, out->height_off = def.height_off;
    out->speed_on = def.speed_on, out->speed_off = def.speed_off;
    out->min_frames = def.min_frames;
    return RC_OK;
}

static int32_t check_load_def(const rc_motion_load_def* d, rc_motion_load_def* out, rc_contact_params* cp)
{
    *out = rc_default_motion_load_def();
    if (d) {
        if (d->struct_size < sizeof(uint32_t) || d->struct_size > sizeof(rc_motion_load_def))
            return rc_fail(RC_ERR_BAD_DEF, "rc_motion_load_def.struct_size %u is not from rc_default_motion_load_def()",
                           (unsigned)d->struct_size);
        memcpy(out, d, d->struct_size);
        out->struct_size = sizeof *out;
    }
    if (!rc_finitef(out->scale)) return rc_fail(RC_ERR_NOT_FINITE, "load scale is not finite");
    if (!(out->scale >= 1e-6f && out->scale <= 1e6f))
        return rc_fail(RC_ERR_INVALID_ARGUMENT, "load scale %g is not in [1e-6, 1e6]", (double)out->scale);
    if (out->first_frame < 0) return rc_fail(RC_ERR_INVALID_ARGUMENT, "first_frame %d is negative", (int)out->first_frame);
    return check_contact_def(&out->contact, cp);
}

static int32_t load_text(const char* text, size_t length, const rc_motion_load_def* d, rc_motion_id* out)
{
    rc_motion_load_def def;
    rc_contact_params cp;
    int32_t r = check_load_def(d, &def, &cp);
    if (r != RC_OK) return r;
    rc_motion* m = (rc_motion*)calloc(1, sizeof *m);
    if (!m) return rc_fail(RC_ERR_OUT_OF_MEMORY, "out of memory");
    r = rc_bvh_parse(text, length, def.scale, &m->clip);
    if (r != RC_OK) {
        free(m);
        return r; /* the parser set the message */
    }
    if (def.first_frame > 0) {
        if (def.first_frame >= m->clip.frame_count) {
            int32_t n = m->clip.frame_count;
            motion_free(m);
            return rc_fail(RC_ERR_INVALID_ARGUMENT, "first_frame %d leaves no frames (the clip has %d)",
                           (int)def.first_frame, (int)n);
        }
        rc_clip_erase_frames(&m->clip, 0, def.first_frame);
    }
    m->contact = cp;
    rc_skeleton_map_detect(&m->clip, &m->map);
    if (alloc_scratch(m) != RC_OK || run_contacts(m) != RC_OK) {
        motion_free(m);
        return rc_fail(RC_ERR_OUT_OF_MEMORY, "out of memory");
    }
    update_retarget(m);
    return publish(m, out);
}

/* ---------------------------------------------------------------------------------------------
 * Loading, saving, lifetime
 * ------------------------------------------------------------------------------------------- */

RC_API rc_contact_def rc_default_contact_def(void)
{
    rc_contact_def d;
    memset(&d, 0, sizeof d);
    d.struct_size = sizeof d;
    d.height_on = 0.035f;
    d.height_off = 0.06f;
    d.speed_on = 1.0f;
    d.speed_off = 1.4f;
    d.min_frames = 3;
    return d;
}

RC_API rc_motion_load_def rc_default_motion_load_def(void)
{
    rc_motion_load_def d;
    memset(&d, 0, sizeof d);
    d.struct_size = sizeof d;
    d.scale = 1.0f;
    d.first_frame = 0;
    d.contact = rc_default_contact_def();
    return d;
}

/* Reads a whole file, refusing early what is not a regular file or is too large: a FIFO with no
 * writer must not block, and /dev/zero must not grow a buffer without end. */
static int32_t read_file(const char* path, char** out_buf, size_t* out_len)
{
    *out_buf = NULL, *out_len = 0;
    FILE* f = NULL;
    int64_t size = -1;
#if defined(_WIN32)
    struct _stat64 st;
    if (_stat64(path, &st) != 0) return rc_fail(RC_ERR_IO, "cannot open '%s'", path);
    if ((st.st_mode & _S_IFMT) != _S_IFREG) return rc_fail(RC_ERR_IO, "'%s' is not a regular file", path);
    size = (int64_t)st.st_size;
    if (size > RC_MOTION_MAX_FILE_BYTES) return rc_fail(RC_ERR_IO, "'%s' is %lld bytes, larger than the limit of %d", path, (long long)size, RC_MOTION_MAX_FILE_BYTES);
    f = fopen(path, "rb");
    if (!f) return rc_fail(RC_ERR_IO, "cannot open '%s'", path);
#else
    /* opened without blocking (a FIFO), then checked on the descriptor itself (no race) */
    int fd = open(path, O_RDONLY | O_NONBLOCK | O_CLOEXEC);
    if (fd < 0) return rc_fail(RC_ERR_IO, "cannot open '%s'", path);
    struct stat st;
    if (fstat(fd, &st) != 0 || !S_ISREG(st.st_mode)) {
        close(fd);
        return rc_fail(RC_ERR_IO, "'%s' is not a regular file", path);
    }
    size = (int64_t)st.st_size;
    if (size > RC_MOTION_MAX_FILE_BYTES) {
        close(fd);
        return rc_fail(RC_ERR_IO, "'%s' is %lld bytes, larger than the limit of %d", path, (long long)size, RC_MOTION_MAX_FILE_BYTES);
    }
    int fl = fcntl(fd, F_GETFL);
    if (fl >= 0) fcntl(fd, F_SETFL, fl & ~O_NONBLOCK);
    f = fdopen(fd, "rb");
    if (!f) {
        close(fd);
        return rc_fail(RC_ERR_IO, "cannot open '%s'", path);
    }
#endif
    /* The size is known: one buffer, one byte more to see a file that grew meanwhile. */
    size_t cap = (size_t)size + 1;
    char* buf = (char*)malloc(cap);
    if (!buf) {
        fclose(f);
        return rc_fail(RC_ERR_OUT_OF_MEMORY, "out of memory reading '%s' (%lld bytes)", path, (long long)size);
    }
    size_t len = 0;
    while (len < cap) {
        size_t got = fread(buf + len, 1, cap - len, f);
        if (got == 0) break;
        len += got;
    }
    int err = ferror(f);
    fclose(f);
    if (err) {
        free(buf);
        return rc_fail(RC_ERR_IO, "error reading '%s'", path);
    }
    if (len > (size_t)size) {
        free(buf);
        return rc_fail(RC_ERR_IO, "'%s' grew while it was read", path);
    }
    *out_buf = buf, *out_len = len;
    return RC_OK;
}

RC_API int32_t rc_motion_load_bvh(const char* path, const rc_motion_load_def* def, rc_motion_id* out_motion)
{
    if (!out_motion) return rc_fail(RC_ERR_NULL_ARGUMENT, "out_motion is NULL");
    out_motion->index1 = 0, out_motion->generation = 0;
    if (!path) return rc_fail(RC_ERR_NULL_ARGUMENT, "path is NULL");
    if (!path[0]) return rc_fail(RC_ERR_INVALID_ARGUMENT, "path is empty");
    char* buf;
    size_t len;
    int32_t r = read_file(path, &buf, &len);
    if (r != RC_OK) return r;
    r = load_text(buf, len, def, out_motion);
    free(buf);
    return r;
}

RC_API int32_t rc_motion_load_bvh_memory(const char* data, int32_t length, const rc_motion_load_def* def,
                                         rc_motion_id* out_motion)
{
    if (!out_motion) return rc_fail(RC_ERR_NULL_ARGUMENT, "out_motion is NULL");
    out_motion->index1 = 0, out_motion->generation = 0;
    if (!data) return rc_fail(RC_ERR_NULL_ARGUMENT, "data is NULL");
    if (length <= 0) return rc_fail(RC_ERR_INVALID_ARGUMENT, "length %d is not positive", (int)length);
    if (length > RC_MOTION_MAX_FILE_BYTES)
        return rc_fail(RC_ERR_INVALID_ARGUMENT, "length %d is larger than the limit of %d", (int)length, RC_MOTION_MAX_FILE_BYTES);
    return load_text(data, (size_t)length, def, out_motion);
}

static int32_t check_save_scale(float scale)
{
    if (!rc_finitef(scale)) return rc_fail(RC_ERR_NOT_FINITE, "save scale is not finite");
    if (!(scale >= 1e-6f && scale <= 1e6f))
        return rc_fail(RC_ERR_INVALID_ARGUMENT, "save scale %g is not in [1e-6, 1e6] (the load range: what is saved reloads)", (double)scale);
    return RC_OK;
}

RC_API int32_t rc_motion_save_bvh(rc_motion_id motion, const char* path, float scale)
{
    if (!path) return rc_fail(RC_ERR_NULL_ARGUMENT, "path is NULL");
    if (!path[0]) return rc_fail(RC_ERR_INVALID_ARGUMENT, "path is empty");
    int32_t r = check_save_scale(scale);
    if (r != RC_OK) return r;
    rc_motion* m;
    if ((r = acquire(motion, &m)) != RC_OK) return r;
    int64_t n = rc_bvh_write(&m->clip, scale, NULL, 0);
    if (n < 0) return release(rc_fail(RC_ERR_INTERNAL, "BVH writer failed"));
    char* buf = (char*)malloc((size_t)n + 1);
    if (!buf) return release(rc_fail(RC_ERR_OUT_OF_MEMORY, "out of memory for %lld bytes of BVH", (long long)n));
    rc_bvh_write(&m->clip, scale, buf, n + 1);
    rc_global_unlock();
    FILE* f = fopen(path, "wb");
    if (!f) {
        free(buf);
        return rc_fail(RC_ERR_IO, "cannot open '%s' for writing", path);
    }
    size_t put = fwrite(buf, 1, (size_t)n, f);
    int close_err = fclose(f);
    free(buf);
    if (put != (size_t)n || close_err != 0) return rc_fail(RC_ERR_IO, "error writing '%s'", path);
    return rc_ok();
}

RC_API int32_t rc_motion_save_bvh_memory(rc_motion_id motion, float scale, char* buffer, int32_t capacity,
                                         int32_t* out_length)
{
    if (!out_length) return rc_fail(RC_ERR_NULL_ARGUMENT, "out_length is NULL");
    *out_length = 0;
    if (capacity < 0) return rc_fail(RC_ERR_INVALID_ARGUMENT, "capacity %d is negative", (int)capacity);
    if (capacity > 0 && !buffer) return rc_fail(RC_ERR_NULL_ARGUMENT, "buffer is NULL with capacity %d", (int)capacity);
    int32_t r = check_save_scale(scale);
    if (r != RC_OK) return r;
    rc_motion* m;
    if ((r = acquire(motion, &m)) != RC_OK) return r;
    int64_t n = rc_bvh_write(&m->clip, scale, NULL, 0);
    if (n < 0) return release(rc_fail(RC_ERR_INTERNAL, "BVH writer failed"));
    if (n >= INT32_MAX) return release(rc_fail(RC_ERR_UNSUPPORTED, "the BVH text (%lld bytes) exceeds 2 GiB", (long long)n));
    *out_length = (int32_t)n;
    if (capacity == 0) return release(rc_ok());
    if ((int64_t)capacity <= n)
        return release(rc_fail(RC_ERR_BUFFER_TOO_SMALL, "the BVH text needs %lld bytes + NUL, capacity is %d", (long long)n,
                               (int)capacity));
    rc_bvh_write(&m->clip, scale, buffer, capacity);
    return release(rc_ok());
}

RC_API int32_t rc_motion_destroy(rc_motion_id motion)
{
    rc_global_lock();
    rc_motion* m = (rc_motion*)rc_slot_free(&g_motions, motion.index1, motion.generation);
    rc_global_unlock();
    if (!m)
        return rc_fail(RC_ERR_INVALID_HANDLE, "motion handle {%d, %u} is null, destroyed or stale", (int)motion.index1,
                       (unsigned)motion.generation);
    motion_free(m);
    return rc_ok();
}

RC_API int32_t rc_motion_is_valid(rc_motion_id motion)
{
    rc_global_lock();
    int32_t ok = rc_slot_get(&g_motions, motion.index1, motion.generation) != NULL;
    rc_global_unlock();
    return ok;
}

/* ---------------------------------------------------------------------------------------------
 * Clip information and raw data
 * ------------------------------------------------------------------------------------------- */

/* A getter of one value of a motion: NULL check, handle, the value, release. */
#define GET_VALUE(fn, type, expr)                                                                  \
    RC_API int32_t fn(rc_motion_id motion, type* out)                                              \
    {                                                                                              \
        if (!out) return rc_fail(RC_ERR_NULL_ARGUMENT, "output pointer is NULL");                  \
        rc_motion* m;                                                                              \
        int32_t r = acquire(motion, &m);                                                           \
        if (r != RC_OK) return r;                                                                  \
        *out = (expr);                                                                             \
        return release(rc_ok());                                                                   \
    }
#define GET_INT(fn, expr) GET_VALUE(fn, int32_t, expr)

GET_INT(rc_motion_get_frame_count, m->clip.frame_count)
GET_INT(rc_motion_get_joint_count, m->clip.joint_count)
GET_INT(rc_motion_get_channel_count, m->clip.channel_count)
GET_INT(rc_motion_has_reference_frame, rc_clip_has_reference_frame(&m->clip))
GET_INT(rc_motion_get_skeleton_convention, m->map.convention)

GET_VALUE(rc_motion_get_frame_time, float, m->clip.frame_time)
GET_VALUE(rc_motion_get_duration, float, (float)((double)m->clip.frame_count * (double)m->clip.frame_time))

RC_API int32_t rc_motion_drop_frames(rc_motion_id motion, int32_t first, int32_t count)
{
    rc_motion* m;
    int32_t r = acquire(motion, &m);
    if (r != RC_OK) return r;
    if (first < 0 || first > m->clip.frame_count)
        return release(rc_fail(RC_ERR_INVALID_ARGUMENT, "first %d is not in [0, %d]", (int)first, (int)m->clip.frame_count));
    if (count < 0 || count > m->clip.frame_count - first)
        return release(rc_fail(RC_ERR_INVALID_ARGUMENT, "count %d is not in [0, %d]", (int)count,
                               (int)(m->clip.frame_count - first)));
    rc_clip_erase_frames(&m->clip, first, count);
    return release(rc_ok());
}

static int32_t check_joint(const rc_motion* m, int32_t joint)
{
    if (joint < 0 || joint >= m->clip.joint_count)
        return rc_fail(RC_ERR_INVALID_ARGUMENT, "joint %d is not in [0, %d)", (int)joint, (int)m->clip.joint_count);
    return RC_OK;
}

RC_API int32_t rc_motion_get_joint_name(rc_motion_id motion, int32_t joint, char* buffer, int32_t capacity,
                                        int32_t* out_length)
{
    if (out_length) *out_length = 0;
    if (capacity < 0) return rc_fail(RC_ERR_INVALID_ARGUMENT, "capacity %d is negative", (int)capacity);
    if (capacity > 0 && !buffer) return rc_fail(RC_ERR_NULL_ARGUMENT, "buffer is NULL with capacity %d", (int)capacity);
    rc_motion* m;
    int32_t r = acquire(motion, &m);
    if (r != RC_OK) return r;
    if ((r = check_joint(m, joint)) != RC_OK) return release(r);
    int32_t n = (int32_t)strlen(m->clip.joints[joint].name);
    if (out_length) *out_length = n;
    if (capacity == 0 && out_length) return release(rc_ok());
    if (capacity <= n)
        return release(rc_fail(RC_ERR_BUFFER_TOO_SMALL, "joint name needs %d bytes + NUL, capacity is %d", (int)n, (int)capacity));
    memcpy(buffer, m->clip.joints[joint].name, (size_t)n + 1);
    return release(rc_ok());
}

RC_API int32_t rc_motion_find_joint(rc_motion_id motion, const char* name, int32_t* out_joint)
{
    if (!out_joint) return rc_fail(RC_ERR_NULL_ARGUMENT, "out_joint is NULL");
    *out_joint = -1;
    if (!name) return rc_fail(RC_ERR_NULL_ARGUMENT, "name is NULL");
    rc_motion* m;
    int32_t r = acquire(motion, &m);
    if (r != RC_OK) return r;
    int32_t j = rc_skeleton_find_joint(&m->clip, name);
    if (j < 0) return release(rc_fail(RC_ERR_UNKNOWN_NAME, "no joint named '%.80s'", name));
    *out_joint = j;
    return release(rc_ok());
}

RC_API int32_t rc_motion_get_joint_parent(rc_motion_id motion, int32_t joint, int32_t* out_parent)
{
    if (!out_parent) return rc_fail(RC_ERR_NULL_ARGUMENT, "out_parent is NULL");
    rc_motion* m;
    int32_t r = acquire(motion, &m);
    if (r != RC_OK) return r;
    if ((r = check_joint(m, joint)) != RC_OK) return release(r);
    *out_parent = m->clip.joints[joint].parent;
    return release(rc_ok());
}

RC_API int32_t rc_motion_get_joint_offset(rc_motion_id motion, int32_t joint, float out_offset[3])
{
    if (!out_offset) return rc_fail(RC_ERR_NULL_ARGUMENT, "out_offset is NULL");
    rc_motion* m;
    int32_t r = acquire(motion, &m);
    if (r != RC_OK) return r;
    if ((r = check_joint(m, joint)) != RC_OK) return release(r);
    memcpy(out_offset, m->clip.joints[joint].offset, 3 * sizeof(float));
    return release(rc_ok());
}

RC_API int32_t rc_motion_get_joint_channels(rc_motion_id motion, int32_t joint, int32_t* out_types, int32_t* out_count,
                                            int32_t* out_first)
{
    if (!out_count) return rc_fail(RC_ERR_NULL_ARGUMENT, "out_count is NULL");
    rc_motion* m;
    int32_t r = acquire(motion, &m);
    if (r != RC_OK) return r;
    if ((r = check_joint(m, joint)) != RC_OK) return release(r);
    const rc_bvh_joint* j = &m->clip.joints[joint];
    *out_count = j->channel_count;
    if (out_types)
        for (int32_t k = 0; k < j->channel_count; ++k) out_types[k] = j->channels[k];
    if (out_first) *out_first = j->first_channel;
    return release(rc_ok());
}

RC_API int32_t rc_motion_get_frame(rc_motion_id motion, int32_t frame, float* out_values, int32_t capacity,
                                   int32_t* out_count)
{
    if (!out_count) return rc_fail(RC_ERR_NULL_ARGUMENT, "out_count is NULL");
    *out_count = 0;
    if (capacity < 0) return rc_fail(RC_ERR_INVALID_ARGUMENT, "capacity %d is negative", (int)capacity);
    if (capacity > 0 && !out_values) return rc_fail(RC_ERR_NULL_ARGUMENT, "out_values is NULL with capacity %d", (int)capacity);
    rc_motion* m;
    int32_t r = acquire(motion, &m);
    if (r != RC_OK) return r;
    *out_count = m->clip.channel_count;
    if (capacity == 0) return release(rc_ok());
    if (frame < 0 || frame >= m->clip.frame_count)
        return release(rc_fail(RC_ERR_INVALID_ARGUMENT, "frame %d is not in [0, %d)", (int)frame, (int)m->clip.frame_count));
    if (capacity < m->clip.channel_count)
        return release(rc_fail(RC_ERR_BUFFER_TOO_SMALL, "a frame has %d values, capacity is %d", (int)m->clip.channel_count,
                               (int)capacity));
    memcpy(out_values, m->clip.data + (size_t)frame * (size_t)m->clip.channel_count,
           (size_t)m->clip.channel_count * sizeof(float));
    return release(rc_ok());
}

/* ---------------------------------------------------------------------------------------------
 * Sampling
 * ------------------------------------------------------------------------------------------- */

/* Every value a call writes is finite, or the call fails. The inputs are bounded (lengths, angles,
 * times), so this is the last line, not the first. */
static int32_t check_output(const float* v, size_t n, const char* what)
{
    for (size_t i = 0; i < n; ++i)
        if (!rc_finitef(v[i]))
            return rc_fail(RC_ERR_INVALID_ARGUMENT, "the %s would not be finite (value %d): the time or the clip's values are out of range",
                           what, (int)i);
    return RC_OK;
}

static int32_t check_pose_output(const rc_pose* p)
{
    int32_t r = check_output(p->root_position, 3, "sampled pose");
    if (r == RC_OK) r = check_output(p->root_rotation, 4, "sampled pose");
    if (r == RC_OK) r = check_output(&p->joint_rotations[0][0], 4 * RC_JOINT_COUNT, "sampled pose");
    return r;
}

static int32_t check_time(double t, int32_t loop)
{
    if (!isfinite(t)) return rc_fail(RC_ERR_NOT_FINITE, "time is not finite");
    if (fabs(t) > RC_MOTION_MAX_TIME) return rc_fail(RC_ERR_INVALID_ARGUMENT, "time %g s is beyond +-%g s", t, RC_MOTION_MAX_TIME);
    if (loop < RC_LOOP_NONE || loop > RC_LOOP_ADVANCE) return rc_fail(RC_ERR_INVALID_ARGUMENT, "loop %d is not an RC_LOOP_*", (int)loop);
    return RC_OK;
}

RC_API int32_t rc_motion_sample_joints(rc_motion_id motion, double t, int32_t loop, float* out_rotations,
                                       float* out_translations, int32_t capacity, int32_t* out_count)
{
    if (!out_count) return rc_fail(RC_ERR_NULL_ARGUMENT, "out_count is NULL");
    *out_count = 0;
    if (capacity < 0) return rc_fail(RC_ERR_INVALID_ARGUMENT, "capacity %d is negative", (int)capacity);
    if (capacity > 0 && !out_rotations) return rc_fail(RC_ERR_NULL_ARGUMENT, "out_rotations is NULL with capacity %d", (int)capacity);
    int32_t r = check_time(t, loop);
    if (r != RC_OK) return r;
    rc_motion* m;
    if ((r = acquire(motion, &m)) != RC_OK) return r;
    *out_count = m->clip.joint_count;
    if (capacity == 0) return release(rc_ok());
    if (capacity < m->clip.joint_count)
        return release(rc_fail(RC_ERR_BUFFER_TOO_SMALL, "%d joints, capacity is %d", (int)m->clip.joint_count, (int)capacity));
    if (m->clip.frame_count == 0) return release(rc_fail(RC_ERR_WRONG_STATE, "the motion has no frames"));
    rc_clip_sample_local(&m->clip, t, loop, m->lq, m->lp);
    size_t nj = (size_t)m->clip.joint_count;
    if ((r = check_output(&m->lq[0][0], 4 * nj, "sampled rotations")) != RC_OK ||
        (r = check_output(&m->lp[0][0], 3 * nj, "sampled translations")) != RC_OK)
        return release(r);
    memcpy(out_rotations, m->lq, (size_t)m->clip.joint_count * sizeof *m->lq);
    if (out_translations) memcpy(out_translations, m->lp, (size_t)m->clip.joint_count * sizeof *m->lp);
    return release(rc_ok());
}

static void fill_error(const float err[RC_JOINT_COUNT], rc_retarget_error* e)
{
    float sum = 0.0f;
    e->max_error = -1.0f;
    e->worst_joint = 0;
    for (int j = 0; j < RC_JOINT_COUNT; ++j) {
        e->joint_error[j] = err[j];
        sum += err[j];
        if (err[j] > e->max_error) e->max_error = err[j], e->worst_joint = j;
    }
    e->mean_error = sum / (float)RC_JOINT_COUNT;
}

/* Retargets time t into *pose (lock held, mapping ready). */
static void sample_pose_locked(rc_motion* m, double t, int32_t loop, rc_pose* pose, rc_retarget_error* e)
{
    float err[RC_JOINT_COUNT];
    rc_clip_sample_local(&m->clip, t, loop, m->lq, m->lp);
    rc_clip_fk(&m->clip, (const float(*)[4])m->lq, (const float(*)[3])m->lp, m->wq, m->wp);
    rc_retarget_to_pose(&m->clip, &m->map, &m->rt, (const float(*)[4])m->wq, (const float(*)[3])m->wp, pose, err);
    int32_t f0, f1;
    float alpha;
    int64_t cycle;
    rc_clip_locate(&m->clip, t, loop, &f0, &f1, &alpha, &cycle);
    int32_t f = alpha < 0.5f ? f0 : f1;
    for (int s = 0; s < 2; ++s) pose->foot_contact[s] = m->clip.contacts ? m->clip.contacts[2 * f + s] : RC_CONTACT_UNKNOWN;
    if (e) fill_error(err, e);
}

RC_API int32_t rc_motion_sample_pose(rc_motion_id motion, double t, int32_t loop, rc_pose* out_pose,
                                     rc_retarget_error* out_error)
{
    if (!out_pose) return rc_fail(RC_ERR_NULL_ARGUMENT, "out_pose is NULL");
    int32_t r = check_time(t, loop);
    if (r != RC_OK) return r;
    rc_motion* m;
    if ((r = acquire(motion, &m)) != RC_OK) return r;
    if (m->clip.frame_count == 0) return release(rc_fail(RC_ERR_WRONG_STATE, "the motion has no frames"));
    if (!m->rt.ready) return release(rc_fail(RC_ERR_WRONG_STATE, "cannot retarget: %s", m->rt.why));
    rc_pose pose;
    rc_retarget_error e;
    sample_pose_locked(m, t, loop, &pose, &e);
    if ((r = check_pose_output(&pose)) != RC_OK) return release(r);
    *out_pose = pose;
    if (out_error) *out_error = e;
    return release(rc_ok());
}

RC_API int32_t rc_motion_get_poses(rc_motion_id motion, rc_pose* out_poses, rc_retarget_error* out_errors,
                                   int32_t capacity, int32_t* out_count)
{
    if (!out_count) return rc_fail(RC_ERR_NULL_ARGUMENT, "out_count is NULL");
    *out_count = 0;
    if (capacity < 0) return rc_fail(RC_ERR_INVALID_ARGUMENT, "capacity %d is negative", (int)capacity);
    if (capacity > 0 && !out_poses) return rc_fail(RC_ERR_NULL_ARGUMENT, "out_poses is NULL with capacity %d", (int)capacity);
    rc_motion* m;
    int32_t r = acquire(motion, &m);
    if (r != RC_OK) return r;
    *out_count = m->clip.frame_count;
    if (capacity == 0) return release(rc_ok());
    if (capacity < m->clip.frame_count)
        return release(rc_fail(RC_ERR_BUFFER_TOO_SMALL, "%d frames, capacity is %d", (int)m->clip.frame_count, (int)capacity));
    if (!m->rt.ready) return release(rc_fail(RC_ERR_WRONG_STATE, "cannot retarget: %s", m->rt.why));
    for (int32_t f = 0; f < m->clip.frame_count; ++f) {
        sample_pose_locked(m, (double)f * (double)m->clip.frame_time, RC_LOOP_NONE, &out_poses[f], out_errors ? &out_errors[f] : NULL);
        if ((r = check_pose_output(&out_poses[f])) != RC_OK) return release(r);
    }
    return release(rc_ok());
}

/* ---------------------------------------------------------------------------------------------
 * Foot contacts
 * ------------------------------------------------------------------------------------------- */

RC_API int32_t rc_motion_detect_contacts(rc_motion_id motion, const rc_contact_def* def)
{
    rc_contact_params cp;
    int32_t r = check_contact_def(def, &cp);
    if (r != RC_OK) return r;
    rc_motion* m;
    if ((r = acquire(motion, &m)) != RC_OK) return r;
    m->contact = cp;
    if (run_contacts(m) != RC_OK) return release(rc_fail(RC_ERR_OUT_OF_MEMORY, "out of memory"));
    return release(rc_ok());
}

RC_API int32_t rc_motion_get_contacts(rc_motion_id motion, int32_t frame, int32_t out_contact[2])
{
    if (!out_contact) return rc_fail(RC_ERR_NULL_ARGUMENT, "out_contact is NULL");
    rc_motion* m;
    int32_t r = acquire(motion, &m);
    if (r != RC_OK) return r;
    if (frame < 0 || frame >= m->clip.frame_count)
        return release(rc_fail(RC_ERR_INVALID_ARGUMENT, "frame %d is not in [0, %d)", (int)frame, (int)m->clip.frame_count));
    for (int s = 0; s < 2; ++s) out_contact[s] = m->clip.contacts ? m->clip.contacts[2 * frame + s] : RC_CONTACT_UNKNOWN;
    return release(rc_ok());
}

RC_API int32_t rc_motion_set_contacts(rc_motion_id motion, int32_t frame, const int32_t contact[2])
{
    if (!contact) return rc_fail(RC_ERR_NULL_ARGUMENT, "contact is NULL");
    for (int s = 0; s < 2; ++s)
        if (contact[s] < RC_CONTACT_UNKNOWN || contact[s] > RC_CONTACT_ON)
            return rc_fail(RC_ERR_INVALID_ARGUMENT, "contact[%d] = %d is not an RC_CONTACT_*", s, (int)contact[s]);
    rc_motion* m;
    int32_t r = acquire(motion, &m);
    if (r != RC_OK) return r;
    if (frame < 0 || frame >= m->clip.frame_count)
        return release(rc_fail(RC_ERR_INVALID_ARGUMENT, "frame %d is not in [0, %d)", (int)frame, (int)m->clip.frame_count));
    if (!m->clip.contacts) {
        m->clip.contacts = (int8_t*)malloc((size_t)m->clip.frame_capacity * 2 + 2);
        if (!m->clip.contacts) return release(rc_fail(RC_ERR_OUT_OF_MEMORY, "out of memory"));
        memset(m->clip.contacts, RC_CONTACT_UNKNOWN, (size_t)m->clip.frame_capacity * 2 + 2);
    }
    for (int s = 0; s < 2; ++s) m->clip.contacts[2 * frame + s] = (int8_t)contact[s];
    return release(rc_ok());
}

/* ---------------------------------------------------------------------------------------------
 * Mapping and the fitted ragdoll
 * ------------------------------------------------------------------------------------------- */

RC_API int32_t rc_motion_map_body(rc_motion_id motion, int32_t slot, const char* joint_name)
{
    if (slot < 0 || slot >= RC_MOTION_SLOT_COUNT)
        return rc_fail(RC_ERR_INVALID_ARGUMENT, "slot %d is not a body (0..13) or an RC_MOTION_SLOT_*", (int)slot);
    rc_motion* m;
    int32_t r = acquire(motion, &m);
    if (r != RC_OK) return r;
    int32_t j = -1;
    if (joint_name && joint_name[0]) {
        j = rc_skeleton_find_joint(&m->clip, joint_name);
        if (j < 0) return release(rc_fail(RC_ERR_UNKNOWN_NAME, "no joint named '%.80s'", joint_name));
    }
    m->map.joint[slot] = j;
    m->map.convention = RC_CONV_CUSTOM;
    update_retarget(m);
    if (slot == RC_BODY_L_FOOT || slot == RC_BODY_R_FOOT || slot == RC_SLOT_L_TOE || slot == RC_SLOT_R_TOE) {
        if (run_contacts(m) != RC_OK) return release(rc_fail(RC_ERR_OUT_OF_MEMORY, "out of memory"));
    }
    return release(rc_ok());
}

RC_API int32_t rc_motion_get_body_joint(rc_motion_id motion, int32_t slot, int32_t* out_joint)
{
    if (!out_joint) return rc_fail(RC_ERR_NULL_ARGUMENT, "out_joint is NULL");
    if (slot < 0 || slot >= RC_MOTION_SLOT_COUNT)
        return rc_fail(RC_ERR_INVALID_ARGUMENT, "slot %d is not a body (0..13) or an RC_MOTION_SLOT_*", (int)slot);
    rc_motion* m;
    int32_t r = acquire(motion, &m);
    if (r != RC_OK) return r;
    *out_joint = m->map.joint[slot];
    return release(rc_ok());
}

RC_API int32_t rc_motion_is_mapped(rc_motion_id motion, int32_t* out_ready)
{
    if (!out_ready) return rc_fail(RC_ERR_NULL_ARGUMENT, "out_ready is NULL");
    rc_motion* m;
    int32_t r = acquire(motion, &m);
    if (r != RC_OK) return r;
    *out_ready = m->rt.ready;
    if (!m->rt.ready) {
        rc_fail(RC_OK, "%s", m->rt.why); /* the reason, for the caller; the call itself succeeded */
        return release(RC_OK);
    }
    return release(rc_ok());
}

RC_API int32_t rc_motion_fit_proportions(rc_motion_id motion, rc_proportions* out, float* out_height)
{
    if (!out) return rc_fail(RC_ERR_NULL_ARGUMENT, "out is NULL");
    rc_motion* m;
    int32_t r = acquire(motion, &m);
    if (r != RC_OK) return r;
    char why[200];
    rc_proportions p;
    float h = 0.0f;
    if (!rc_retarget_fit(&m->clip, &m->map, &p, &h, why, (int)sizeof why))
        return release(rc_fail(RC_ERR_WRONG_STATE, "cannot fit proportions: %s", why));
    *out = p;
    if (out_height) *out_height = h;
    return release(rc_ok());
}

RC_API int32_t rc_motion_set_target(rc_motion_id motion, float height, const rc_proportions* proportions)
{
    if (!rc_finitef(height)) return rc_fail(RC_ERR_NOT_FINITE, "height is not finite");
    if (height != 0.0f && !(height >= 0.5f && height <= 3.0f))
        return rc_fail(RC_ERR_INVALID_ARGUMENT, "height %g m is not 0 or in [0.5, 3]", (double)height);
    if (height == 0.0f && proportions)
        return rc_fail(RC_ERR_INVALID_ARGUMENT, "proportions need a height (0 means the fitted ragdoll)");
    rc_proportions resolved;
    if (height > 0.0f) {
        if (proportions) {
            const float* f = &proportions->pelvis_height;
            for (int i = 0; i < (int)(sizeof *proportions / sizeof(float)); ++i)
                if (!rc_finitef(f[i]) || f[i] < 0.0f) return rc_fail(RC_ERR_INVALID_ARGUMENT, "proportions field %d is negative or not finite", i);
        }
        char why[200];
        rc_humanoid_resolve_proportions(height, proportions, &resolved);
        if (!rc_humanoid_check_proportions(&resolved, why, (int)sizeof why)) return rc_fail(RC_ERR_INVALID_ARGUMENT, "%s", why);
    }
    rc_motion* m;
    int32_t r = acquire(motion, &m);
    if (r != RC_OK) return r;
    m->target_height = height;
    m->has_target_dims = proportions != NULL;
    if (proportions) m->target_dims = *proportions;
    update_retarget(m);
    return release(rc_ok());
}

/* ---------------------------------------------------------------------------------------------
 * Ragdoll poses back onto the source skeleton, and recording
 * ------------------------------------------------------------------------------------------- */

/* Checks a ragdoll pose and copies it with its rotations normalised (so that a huge but valid
 * quaternion cannot overflow what is computed from it). */
static int32_t check_pose(const rc_pose* p, rc_pose* out)
{
    if (!p) return rc_fail(RC_ERR_NULL_ARGUMENT, "pose is NULL");
    if (!rc_finite3(p->root_position) || !rc_finite4(p->root_rotation))
        return rc_fail(RC_ERR_NOT_FINITE, "pose root is not finite");
    for (int k = 0; k < 3; ++k)
        if (fabsf(p->root_position[k]) > 1e5f)
            return rc_fail(RC_ERR_INVALID_ARGUMENT, "pose root_position[%d] = %g is beyond 1e5 m", k, (double)p->root_position[k]);
    *out = *p;
    if (!rc_quat_normalize_checked(out->root_rotation)) return rc_fail(RC_ERR_INVALID_ARGUMENT, "pose root_rotation is zero");
    for (int j = 0; j < RC_JOINT_COUNT; ++j) {
        if (!rc_finite4(p->joint_rotations[j])) return rc_fail(RC_ERR_NOT_FINITE, "pose joint_rotations[%d] is not finite", j);
        if (!rc_quat_normalize_checked(out->joint_rotations[j]))
            return rc_fail(RC_ERR_INVALID_ARGUMENT, "pose joint_rotations[%d] is zero", j);
    }
    for (int s = 0; s < 2; ++s)
        if (p->foot_contact[s] < RC_CONTACT_UNKNOWN || p->foot_contact[s] > RC_CONTACT_ON)
            return rc_fail(RC_ERR_INVALID_ARGUMENT, "pose foot_contact[%d] = %d is not an RC_CONTACT_*", s, (int)p->foot_contact[s]);
    return RC_OK;
}

/* The shared front of the pose -> source-skeleton calls: checks the arguments and the size
 * query, takes the motion (released by the caller on RC_OK with *out_m set) and maps the pose
 * onto the source joints (m->lq, root). RC_OK with *out_m NULL: a size query, answered. */
static int32_t pose_to_source(rc_motion_id motion, const rc_pose* pose, const void* out, const char* out_name,
                              int32_t capacity, int32_t* out_count, int per_channel, rc_motion** out_m, float root[3])
{
    *out_m = NULL;
    if (!out_count) return rc_fail(RC_ERR_NULL_ARGUMENT, "out_count is NULL");
    *out_count = 0;
    if (capacity < 0) return rc_fail(RC_ERR_INVALID_ARGUMENT, "capacity %d is negative", (int)capacity);
    if (capacity > 0 && !out) return rc_fail(RC_ERR_NULL_ARGUMENT, "%s is NULL with capacity %d", out_name, (int)capacity);
    rc_pose pn;
    int32_t r = check_pose(pose, &pn);
    if (r != RC_OK) return r;
    rc_motion* m;
    if ((r = acquire(motion, &m)) != RC_OK) return r;
    int32_t need = per_channel ? m->clip.channel_count : m->clip.joint_count;
    *out_count = need;
    if (capacity == 0) return release(rc_ok());
    if (capacity < need)
        return release(rc_fail(RC_ERR_BUFFER_TOO_SMALL, "%d %s, capacity is %d", (int)need, per_channel ? "channels" : "joints",
                               (int)capacity));
    if (!m->rt.ready) return release(rc_fail(RC_ERR_WRONG_STATE, "cannot retarget: %s", m->rt.why));
    rc_retarget_from_pose(&m->clip, &m->map, &m->rt, &pn, m->lq, root);
    *out_m = m;
    return RC_OK;
}

RC_API int32_t rc_motion_pose_to_joints(rc_motion_id motion, const rc_pose* pose, float* out_rotations,
                                        float* out_root_translation, int32_t capacity, int32_t* out_count)
{
    rc_motion* m;
    float root[3];
    int32_t r = pose_to_source(motion, pose, out_rotations, "out_rotations", capacity, out_count, 0, &m, root);
    if (r != RC_OK || !m) return r;
    memcpy(out_rotations, m->lq, (size_t)m->clip.joint_count * sizeof *m->lq);
    if (out_root_translation) memcpy(out_root_translation, root, sizeof root);
    return release(rc_ok());
}

RC_API int32_t rc_motion_pose_to_channels(rc_motion_id motion, const rc_pose* pose, float* out_values, int32_t capacity,
                                          int32_t* out_count)
{
    rc_motion* m;
    float root[3];
    int32_t r = pose_to_source(motion, pose, out_values, "out_values", capacity, out_count, 1, &m, root);
    if (r != RC_OK || !m) return r;
    rc_retarget_locals_to_channels(&m->clip, (const float(*)[4])m->lq, root, NULL, out_values);
    return release(rc_ok());
}

RC_API int32_t rc_motion_create_recording(rc_motion_id source, float frame_time, rc_motion_id* out_motion)
{
    if (!out_motion) return rc_fail(RC_ERR_NULL_ARGUMENT, "out_motion is NULL");
    out_motion->index1 = 0, out_motion->generation = 0;
    if (!rc_finitef(frame_time)) return rc_fail(RC_ERR_NOT_FINITE, "frame_time is not finite");
    if (!(frame_time >= RC_MOTION_MIN_FRAME_TIME && frame_time <= 60.0f))
        return rc_fail(RC_ERR_INVALID_ARGUMENT, "frame_time %g s is not in [%g, 60]", (double)frame_time,
                       (double)RC_MOTION_MIN_FRAME_TIME);
    rc_motion* n = (rc_motion*)calloc(1, sizeof *n);
    if (!n) return rc_fail(RC_ERR_OUT_OF_MEMORY, "out of memory");
    rc_motion* m;
    int32_t r = acquire(source, &m);
    if (r != RC_OK) {
        free(n);
        return r;
    }
    if (rc_clip_copy_skeleton(&m->clip, &n->clip) != RC_OK) {
        rc_global_unlock();
        motion_free(n);
        return rc_fail(RC_ERR_OUT_OF_MEMORY, "out of memory");
    }
    n->clip.frame_time = frame_time;
    n->map = m->map;
    n->rt = m->rt;
    n->target_height = m->target_height;
    n->target_dims = m->target_dims;
    n->has_target_dims = m->has_target_dims;
    n->contact = m->contact;
    rc_global_unlock();
    n->clip.contacts = (int8_t*)malloc(2);
    if (!n->clip.contacts || alloc_scratch(n) != RC_OK) {
        motion_free(n);
        return rc_fail(RC_ERR_OUT_OF_MEMORY, "out of memory");
    }
    return publish(n, out_motion);
}

RC_API int32_t rc_motion_append_pose(rc_motion_id motion, const rc_pose* pose)
{
    rc_pose pn;
    int32_t r = check_pose(pose, &pn);
    if (r != RC_OK) return r;
    rc_motion* m;
    if ((r = acquire(motion, &m)) != RC_OK) return r;
    if (!m->rt.ready) return release(rc_fail(RC_ERR_WRONG_STATE, "cannot retarget: %s", m->rt.why));
    float root[3];
    rc_retarget_from_pose(&m->clip, &m->map, &m->rt, &pn, m->lq, root);
    float* row = rc_clip_push_frame(&m->clip);
    if (!row) return release(rc_fail(RC_ERR_OUT_OF_MEMORY, "cannot grow the motion past %d frames", (int)m->clip.frame_count));
    const float* prev = m->clip.frame_count >= 2 ? row - m->clip.channel_count : NULL;
    rc_retarget_locals_to_channels(&m->clip, (const float(*)[4])m->lq, root, prev, row);
    if (m->clip.contacts)
        for (int s = 0; s < 2; ++s) m->clip.contacts[2 * (m->clip.frame_count - 1) + s] = (int8_t)pose->foot_contact[s];
    return release(rc_ok());
}

RC_API int32_t rc_motion_append_frame(rc_motion_id motion, const float* values, int32_t count)
{
    if (!values) return rc_fail(RC_ERR_NULL_ARGUMENT, "values is NULL");
    rc_motion* m;
    int32_t r = acquire(motion, &m);
    if (r != RC_OK) return r;
    if (count != m->clip.channel_count)
        return release(rc_fail(RC_ERR_INVALID_ARGUMENT, "count %d is not the channel count %d", (int)count, (int)m->clip.channel_count));
    for (int32_t i = 0; i < count; ++i)
        if (!rc_finitef(values[i])) return release(rc_fail(RC_ERR_NOT_FINITE, "values[%d] is not finite", (int)i));
    for (int32_t i = 0; i < m->clip.joint_count; ++i) {
        const rc_bvh_joint* j = &m->clip.joints[i];
        for (int32_t c = 0; c < j->channel_count; ++c) {
            int length = j->channels[c] <= RC_CH_ZPOS;
            float v = values[j->first_channel + c], lim = length ? RC_MOTION_MAX_LENGTH : RC_MOTION_MAX_ANGLE;
            if (!(fabsf(v) <= lim))
                return release(rc_fail(RC_ERR_INVALID_ARGUMENT, "values[%d] = %g (joint '%s', a %s) is beyond +-%g %s",
                                       (int)(j->first_channel + c), (double)v, j->name, length ? "position" : "rotation",
                                       (double)lim, length ? "m" : "deg"));
        }
    }
    float* row = rc_clip_push_frame(&m->clip);
    if (!row) return release(rc_fail(RC_ERR_OUT_OF_MEMORY, "cannot grow the motion past %d frames", (int)m->clip.frame_count));
    memcpy(row, values, (size_t)count * sizeof(float));
    return release(rc_ok());
}
