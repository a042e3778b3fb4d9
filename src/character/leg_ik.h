/* Leg inverse kinematics on a pose: the hip, knee and ankle rotations that put a
 * foot body where it is wanted, for the pelvis where the pose has it; the leg keeps the twist and
 * knee direction the pose gives it. Pure pose math over the
 * character's description (no ODE): used to keep planted feet where they stand while the
 * character blends back to its animation and after (foot locks), and to set an animation's
 * planted feet on the ground. */
#ifndef RC_CHARACTER_LEG_IK_H
#define RC_CHARACTER_LEG_IK_H

#include "react_c.h"

typedef struct rc_character rc_character;

/* Changes the hip, knee and ankle rotations of leg (RC_LEFT, RC_RIGHT) in pose so that the foot
 * body's centre goes to foot_pos and the foot turns to foot_rot (world) exactly, if the leg reaches
 * (the knee within its limits). Returns the distance
 * (m) left between the foot centre it reached and foot_pos. */
float rc_leg_ik_pose(const rc_character* c, rc_pose* pose, int32_t leg, const float foot_pos[3], const float foot_rot[4]);
/* The same pose, without the distance left (the forward kinematics down to the foot it needs). */
void rc_leg_ik_place(const rc_character* c, rc_pose* pose, int32_t leg, const float foot_pos[3], const float foot_rot[4]);

/* The same within the ragdoll's joints: hip and ankle on their two axes, knee on its one, inside
 * the joint limits (the hip has no twist, so the foot's yaw follows the leg's), for a pose the
 * joints hold as it is (the physics taking over). Returns the distance left (m). */
float rc_leg_ik_joints(const rc_character* c, rc_pose* pose, int32_t leg, const float foot_pos[3], const float foot_rot[4]);

#endif
