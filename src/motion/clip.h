/* Clip evaluation: channels to local joint transforms, time to frames (with looping), forward
 * kinematics. Pure math over rc_clip. */
#ifndef RC_MOTION_CLIP_H
#define RC_MOTION_CLIP_H

#include "motion/bvh.h"

/* Loop modes; the public header names the same values RC_LOOP_*. */
#define RC_CLIP_CLAMP 0   /* t is clamped to [0, (frames - 1) * frame_time] */
#define RC_CLIP_WRAP 1    /* t wraps with period frames * frame_time; last frame blends into the first */
#define RC_CLIP_ADVANCE 2 /* as WRAP, and the root's horizontal travel accumulates per cycle */

/* The local rotation (unit quaternion) and translation (m) of one joint in one frame. The
 * translation is the joint's OFFSET with each position channel it has replacing that axis. */
void rc_clip_joint_local(const rc_clip* clip, const float* row, int32_t joint, float q[4], float t[3]);

/* Where time t (s) falls: frames f0, f1, blend weight alpha of f1, and the loop cycle (0 unless
 * looping). Requires frame_count >= 1. */
void rc_clip_locate(const rc_clip* clip, double t, int32_t loop, int32_t* f0, int32_t* f1, float* alpha,
                    int64_t* cycle);

/* Local transforms of every joint at time t: rotations slerped, translations lerped. q and p hold
 * joint_count entries. */
void rc_clip_sample_local(const rc_clip* clip, double t, int32_t loop, float (*q)[4], float (*p)[3]);

/* World transforms from local ones (parents come first in the joint array). */
void rc_clip_fk(const rc_clip* clip, const float (*q)[4], const float (*p)[3], float (*wq)[4], float (*wp)[3]);

/* The bind pose (every channel zero, translations = offsets) in world space: joint positions only. */
void rc_clip_bind_positions(const rc_clip* clip, float (*wp)[3]);

/* Root horizontal travel per loop cycle for RC_CLIP_ADVANCE (x, z; y = 0). */
void rc_clip_cycle_advance(const rc_clip* clip, float out[3]);

#endif
