/* Leg inverse kinematics on a pose: the hip (2 DOF), knee (1) and ankle (2) angles that put a
 * foot body where it is wanted, for the pelvis where the pose has it. Pure pose math over the
 * character's description (no ODE): used to keep planted feet where they stand while the
 * character blends back to its animation and after (foot locks), and to set an animation's
 * planted feet on the ground. */
#ifndef RC_CHARACTER_LEG_IK_H
#define RC_CHARACTER_LEG_IK_H

#include "react_c.h"

typedef struct rc_character rc_character;

/* Changes the hip, knee and ankle rotations of leg (RC_LEFT, RC_RIGHT) in pose so that the foot
 * body's centre goes to foot_pos and the foot turns to foot_rot (world), as near as the joint
 * limits allow (the hip has no twist, so the foot's yaw follows the leg's). Returns the distance
 * (m) left between the foot centre it reached and foot_pos. */
float rc_leg_ik_pose(const rc_character* c, rc_pose* pose, int32_t leg, const float foot_pos[3], const float foot_rot[4]);

#endif
