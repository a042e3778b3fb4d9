/* Retargeting between a BVH skeleton and the ragdoll (METHOD.md section 3.1): fitted proportions,
 * per-bone bind-frame corrections, projection of each joint onto its DOF with Table 1 clamping,
 * and the inverse (a ragdoll pose back onto the source skeleton's channels). */
#ifndef RC_MOTION_RETARGET_H
#define RC_MOTION_RETARGET_H

#include "character/humanoid.h"
#include "motion/bvh.h"
#include "motion/skeleton_map.h"

typedef struct rc_retarget {
    int32_t ready;                /* 1 when the map is complete and the corrections are computed */
    char why[200];                /* why not ready */
    float corr[RC_BODY_COUNT][4]; /* rotation taking the ragdoll body's bind frame to the source bone's */
    float src_height;             /* fitted from the source skeleton */
    rc_proportions src_dims;
    float height;                 /* the ragdoll the poses are for */
    rc_proportions dims;
    rc_humanoid_desc desc;
    float pelvis_offset[3]; /* pelvis body origin minus the hip joints' midpoint (ragdoll bind frame) */
    float scale;            /* ragdoll pelvis height / source pelvis height: applied to the root path */
    /* The four limbs (0 left leg, 1 right leg, 2 left arm, 3 right arm) are placed by their end:
     * the limb's middle joint (knee, elbow) takes the source's bend, and the 2-DOF root joint (hip,
     * shoulder) swings the limb so that its end (ankle, wrist) lies along the source's root-to-end
     * line, at the distance the ragdoll's bones give. */
    int32_t limb_ok[4];      /* 1 when the limb has usable bones (else the plain DOF projection) */
    int32_t limb_end[4];     /* source joint of the limb's end: the foot joint, the hand slot */
    float limb_len[4][2];    /* ragdoll: root to middle, middle to end (m) */
    float limb_src_len[4][2]; /* source bind bones: root to middle, middle to end (m) */
} rc_retarget;

/* Fits ragdoll proportions to the source skeleton's bind offsets. Returns 1, or 0 with a message. */
int rc_retarget_fit(const rc_clip* clip, const rc_skeleton_map* map, rc_proportions* out, float* out_height,
                    char* why, int why_size);

/* Prepares a retarget for a ragdoll of target_height and target proportions (0 / NULL: the fitted
 * ones; zero fields of target are derived from the height). Sets out->ready and out->why. */
void rc_retarget_prepare(const rc_clip* clip, const rc_skeleton_map* map, float target_height,
                         const rc_proportions* target, rc_retarget* out);

/* Source world transforms (from rc_clip_fk) to a ragdoll pose; err receives the per-joint
 * projection error (rad). foot_contact is left to the caller. */
void rc_retarget_to_pose(const rc_clip* clip, const rc_skeleton_map* map, const rc_retarget* rt,
                         const float (*wq)[4], const float (*wp)[3], rc_pose* out, float err[RC_JOINT_COUNT]);

/* A ragdoll pose to source local rotations (joint_count entries; unmapped joints identity) and the
 * root joint's translation (m). */
void rc_retarget_from_pose(const rc_clip* clip, const rc_skeleton_map* map, const rc_retarget* rt,
                           const rc_pose* pose, float (*lq)[4], float root_translation[3]);

/* Local rotations and the root translation to one frame of channel values (degrees, metres).
 * Nullable prev_row: angles are unwrapped to be nearest the previous frame's. */
void rc_retarget_locals_to_channels(const rc_clip* clip, const float (*lq)[4], const float root_translation[3],
                                    const float* prev_row, float* row);

/* Euler angles (rad) of q for rotation channels applied in the listed order (axes 0..2 = x..z):
 * q = R(axes[0], out[0]) R(axes[1], out[1]) ... for count = 1, 2 or 3 channels. */
void rc_quat_to_euler(const float q[4], const int8_t* axes, int32_t count, float out[3]);

#endif
