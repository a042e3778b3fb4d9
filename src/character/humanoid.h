/* The built-in humanoid (METHOD.md section 3): geometry, masses, joint axes and Table 1 limits,
 * computed from a height, a mass and optional proportions. Pure data: no ODE here. */
#ifndef RC_CHARACTER_HUMANOID_H
#define RC_CHARACTER_HUMANOID_H

#include "react_c.h"

/* A body's shape: RC_SHAPE_BOX or RC_SHAPE_CAPSULE (react_c.h; a capsule lies along the body's
 * local Y axis). */

typedef struct rc_body_desc {
    int32_t parent;
    int32_t shape;
    float center[3];       /* bind-pose world position of the body origin (= its centre) */
    float half_extents[3]; /* box; for a capsule: radius, half length incl. caps, radius */
    float mass;
} rc_body_desc;

typedef struct rc_joint_desc {
    int32_t parent, child;
    int32_t dof;
    float anchor[3]; /* bind-pose world position */
    float axis1[3];  /* in the parent's bind frame */
    float axis2[3];  /* in the child's bind frame (dof 2) */
    float lo[2], hi[2];
} rc_joint_desc;

typedef struct rc_humanoid_desc {
    float height, mass;
    rc_proportions dims;
    rc_body_desc bodies[RC_BODY_COUNT];
    rc_joint_desc joints[RC_JOINT_COUNT];
} rc_humanoid_desc;

/* Fills zero fields of dims from the height (anthropometric fractions). */
void rc_humanoid_resolve_proportions(float height, const rc_proportions* in, rc_proportions* out);
/* Checks resolved proportions; returns 0 and writes a message if a dimension is out of range. */
int rc_humanoid_check_proportions(const rc_proportions* p, char* why, int why_size);
/* Builds the description for a height, a mass and resolved proportions, feet on y = 0 at x = z = 0. */
void rc_humanoid_build(float height, float mass, const rc_proportions* dims, rc_humanoid_desc* out);
/* Table 1 limits (radians) and DOF for a joint. */
void rc_humanoid_joint_limits(int32_t joint, int32_t* dof, float lo[2], float hi[2]);

extern const char* const rc_body_names[RC_BODY_COUNT];
extern const char* const rc_joint_names[RC_JOINT_COUNT];
extern const int32_t rc_body_parents[RC_BODY_COUNT];

#endif
