/* BVH skeletons and their frames: the in-memory clip, the reader and the writer. No ODE here.
 *
 * Lengths are stored in metres (the reader multiplies by its scale), rotations in degrees exactly
 * as the file has them, one float per channel per frame. */
#ifndef RC_MOTION_BVH_H
#define RC_MOTION_BVH_H

#include <stddef.h>
#include <stdint.h>

#include "react_c.h"

#define RC_BVH_NAME_MAX 64        /* joint names, including the terminating NUL */
#define RC_BVH_MAX_JOINTS 1024    /* more is not a character skeleton */
#define RC_BVH_MAX_DEPTH 128      /* nesting of JOINT blocks */
#define RC_BVH_MAX_FRAMES 10000000
#define RC_BVH_MAX_VALUES 268435456 /* frames x channels (1 GiB of floats) */
#define RC_BVH_MAX_LENGTH 1.0e6f     /* m, after the load scale */
#define RC_BVH_MAX_ANGLE 1.0e6f      /* degrees */
#define RC_BVH_MIN_FRAME_TIME 1.0e-5f /* s */
#define RC_BVH_MAX_FRAME_TIME 60.0f   /* s */

/* Channel types; the public header names the same values RC_CHANNEL_*. */
#define RC_CH_XPOS 0
#define RC_CH_YPOS 1
#define RC_CH_ZPOS 2
#define RC_CH_XROT 3
#define RC_CH_YROT 4
#define RC_CH_ZROT 5

typedef struct rc_bvh_joint {
    char name[RC_BVH_NAME_MAX];
    int32_t parent;        /* -1 for the root; parents come before their children */
    float offset[3];       /* from the parent joint, in the parent's frame (m) */
    int32_t channel_count; /* 0..6 */
    int32_t first_channel; /* index of its first value in a frame */
    int8_t channels[6];    /* RC_CH_*, in the file's order */
    int32_t has_end_site;
    float end_offset[3];   /* End Site offset (m) when has_end_site */
} rc_bvh_joint;

typedef struct rc_clip {
    int32_t joint_count;
    rc_bvh_joint* joints;
    int32_t channel_count; /* values per frame */
    int32_t frame_count;
    int32_t frame_capacity;
    float frame_time; /* s */
    float* data;      /* frame_count * channel_count: metres for positions, degrees for angles */
    int8_t* contacts; /* 2 per frame (left, right): RC_CONTACT_*; NULL until computed */
} rc_clip;

/* Parses BVH text (need not be NUL-terminated). Lengths are multiplied by scale. On failure
 * returns RC_ERR_PARSE / RC_ERR_OUT_OF_MEMORY with the message (and line) in rc_last_error().
 * Text with NUL or other control bytes (but tab, CR, LF, FF, VT), lengths beyond
 * RC_BVH_MAX_LENGTH after scaling, angles beyond RC_BVH_MAX_ANGLE and frame times outside
 * [RC_BVH_MIN_FRAME_TIME, RC_BVH_MAX_FRAME_TIME] are rejected, so every clip that loads samples
 * to finite values and saves to text that loads again. Linear in the length of the text. */
int32_t rc_bvh_parse(const char* text, size_t length, float scale, rc_clip* out);
/* Writes the clip as BVH text; lengths are divided by scale. Returns the text length and writes
 * at most capacity bytes (NUL-terminated when it fits), like snprintf; -1 on an internal error. */
int64_t rc_bvh_write(const rc_clip* clip, float scale, char* buffer, int64_t capacity);

void rc_clip_free(rc_clip* clip);
/* A copy of the skeleton with no frames (contacts NULL). */
int32_t rc_clip_copy_skeleton(const rc_clip* src, rc_clip* out);
/* Makes room for one more frame; returns its data pointer or NULL on out of memory. */
float* rc_clip_push_frame(rc_clip* clip);
/* Removes count frames starting at first (contacts too). */
void rc_clip_erase_frames(rc_clip* clip, int32_t first, int32_t count);

#endif
