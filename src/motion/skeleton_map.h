/* Which source (BVH) joint drives each ragdoll body: name tables for the common skeleton
 * conventions, auto-detection, and caller overrides. */
#ifndef RC_MOTION_SKELETON_MAP_H
#define RC_MOTION_SKELETON_MAP_H

#include "motion/bvh.h"

/* Slots 0..13 are the ragdoll bodies (RC_BODY_*); the rest are helper points. The public header
 * names the same values RC_MOTION_SLOT_*. */
#define RC_SLOT_L_HAND 14 /* wrist: the forearm's far end */
#define RC_SLOT_R_HAND 15
#define RC_SLOT_L_TOE 16  /* ball of the foot: contacts and the foot's direction */
#define RC_SLOT_R_TOE 17
#define RC_SLOT_NECK 18   /* base of the neck */
#define RC_SLOT_COUNT 19

/* Conventions; the public header names the same values RC_SKELETON_*. */
#define RC_CONV_UNKNOWN 0
#define RC_CONV_CMU 1
#define RC_CONV_MIXAMO 2
#define RC_CONV_UNITY 3
#define RC_CONV_CUSTOM 4 /* auto-detected, then changed by the caller */
#define RC_CONV_BIPED 5
#define RC_CONV_UNREAL 6
#define RC_CONV_GUESSED 7 /* no convention: from the names' words and the hierarchy */

typedef struct rc_skeleton_map {
    int32_t convention;
    int32_t joint[RC_SLOT_COUNT]; /* source joint index or -1 */
} rc_skeleton_map;

/* Detects the convention with the most matching names and fills the map (unmatched slots -1).
 * A convention that maps every body wins; if none does, the map is guessed from the words of
 * the joint names (side: left/l/right/r; part: thigh/upleg, calf/knee/leg, foot/ankle, upperarm/
 * arm, forearm/elbow, hand/wrist, head, neck, toe/ball) and the hierarchy (each limb from its end
 * up; the pelvis where the legs meet, the chest where the arms meet). */
void rc_skeleton_map_detect(const rc_clip* clip, rc_skeleton_map* map);
/* The joint whose name matches (exactly, else case-insensitively ignoring a "prefix:"), or -1. */
int32_t rc_skeleton_find_joint(const rc_clip* clip, const char* name);
/* Checks that all 14 bodies are mapped, to distinct joints (but the chest may share the
 * abdomen's: a one-joint spine), each below its parent body's joint. Returns 1, or 0 with a
 * message. */
int rc_skeleton_map_check(const rc_clip* clip, const rc_skeleton_map* map, char* why, int why_size);
/* 1 if joint a is b or one of b's descendants. */
int rc_skeleton_is_descendant(const rc_clip* clip, int32_t a, int32_t b);

#endif
