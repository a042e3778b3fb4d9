/* The planning half of the stepping method (METHOD.md 4.1, 4.2): which leg steps and where its
 * foot goes. Pure functions on ground-plane vectors, so each equation is testable on its own.
 * Angles are about +Y; headings as in the ABI (0 = facing +Z, +pi/2 = facing +X). */
#ifndef RC_REACTION_STEP_PLANNING_H
#define RC_REACTION_STEP_PLANNING_H

#include <stdint.h>

typedef struct rc_plan_input {
    float com[3], com_vel[3];  /* world */
    float foot[2][3];          /* foot centres on the ground, [RC_LEFT], [RC_RIGHT] */
    int32_t contact[2];        /* 1 if the foot is on the ground */
    float load[2];             /* share of the weight each foot carries (>= 0); may be 0, 0 */
    float force[3];            /* the external force (N), world; zero for a step after the first */
    float heading;             /* the character's facing (rad) */
} rc_plan_input;

#define RC_LEG_NONE (-1)

/* 4.1: both feet down: the outer leg, on the side the force acted from (a force pointing to
 * the character's left moves the right leg); a force straight ahead or behind: the leg
 * carrying less weight, else the one behind along the force. One foot down: the other leg.
 * None: RC_LEG_NONE. */
int32_t rc_choose_leg(const rc_plan_input* in);

/* eq. 3: D0 = lambda(COM + c_v v + c_f F), the first step after a force. */
void rc_target_first_step(const float com[3], const float vel[3], const float force[3], float c_v, float c_f,
                          float out[3]);
/* eq. 4: Dk = lambda(COM + c_v v + c_d d), d the unit direction from the foot farther from the
 * COM to the COM (ground plane). */
void rc_target_next_step(const float com[3], const float vel[3], const float foot_l[3], const float foot_r[3],
                         float c_v, float c_d, float out[3]);
/* Beyond the paper: the capture point COM + v sqrt(h / g) plus margin along v. */
void rc_target_capture_point(const float com[3], const float vel[3], float com_height, float gravity, float margin,
                             float out[3]);

/* eq. 5, the leg-crossing constraint. phi: angle of the target seen from the stance foot,
 * measured from the facing direction toward the character's left, in [0, 2 pi). For the
 * stepping leg w, returns 1 and writes the corrected angle phi_d and the root yaw torque tau
 * (N*m, + turns toward the left) when the target lies on the stance leg's side; returns 0
 * (phi_d = phi, tau = 0) when no correction is needed. */
int rc_leg_crossing(float phi, int32_t w, float phi_max, float tau_max, float* phi_d, float* tau);

/* Applies eq. 5 to a target: the angle is taken about the stance foot; the distance is kept.
 * Also keeps the swing foot at least min_gap to its own side of the stance foot (lateral, in
 * the heading frame turned by the expected yaw), so the legs cannot collide. Writes tau. */
void rc_apply_leg_crossing(float target[3], const float stance[3], float heading, int32_t w, float phi_max,
                           float tau_max, float min_gap, float* tau);

/* Angle of v (ground plane) from the facing direction, toward the left, in [0, 2 pi). */
float rc_angle_from_heading(const float v[3], float heading);

#endif
