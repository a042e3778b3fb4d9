/* Keeping the legs apart: the left and right legs should never touch. While the simulation
 * drives the legs (REACTING) their PD targets, and while blending back the blended pose, are
 * corrected by the least hip abduction that keeps the leg shapes a margin apart. */
#ifndef RC_REACTION_LEG_CLEARANCE_H
#define RC_REACTION_LEG_CLEARANCE_H

#include <stdint.h>

#include "react_c.h"

typedef struct rc_character rc_character;

/* Corrects a pose in place: the hips (both axes) and knees of the legs that may move (RC_LEFT,
 * RC_RIGHT, or -1 for both, each taking half). Returns the overlap (m) left (0 when clear). */
float rc_legs_clear_pose(rc_character* c, rc_pose* pose, float margin, int32_t leg);
/* Corrects the PD targets (c->hold) the same way, with the pelvis where the body is. Only legs in
 * the air move; where the bodies themselves come within half the margin, their targets move
 * further apart in proportion (the drives lag their targets). */
float rc_legs_clear_hold(rc_character* c, float margin, int32_t leg);
/* The overlap (m) of a pose's legs at a margin, with no correction. */
float rc_legs_overlap(rc_character* c, const rc_pose* pose, float margin);

#endif
