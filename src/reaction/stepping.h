/* The acting half of the stepping method (METHOD.md 4.3, 4.4): joint targets for lift and
 * place, the helper forces, planting, and the hand-back to the kinematic motion. */
#ifndef RC_REACTION_STEPPING_H
#define RC_REACTION_STEPPING_H

#include <stdint.h>

#include "react_c.h"

typedef struct rc_character rc_character;

typedef struct rc_step_state {
    int32_t leg;              /* stepping leg, or -1 */
    int32_t last_leg;         /* the leg that stepped last, or -1 */
    float target[3];          /* current foot target on the ground */
    float tau;                /* eq. 5 root yaw torque of this step (N*m) */
    float heading_at_lift;
    float guide;              /* foot guide force magnitude (N), ramps up in PLACE */
    float pin[2][3];          /* where each planted foot is held */
    int32_t pinned[2];
    float pin_now[2];         /* the pin force on each foot in this substep (N) */
    float lift_from[3];       /* the swing foot when it lifted (for step lengths) */
    int32_t lifted;           /* the swing foot has left the ground this step */
    int32_t first;            /* the next step is the first after a force: eq. 3 */
    float force_seen[3];      /* the force that eq. 3 uses (N) */
    float force_off_time;     /* time since the last external force ended (s; 0 while one acts) */
    int32_t steps_since_force; /* steps planted since the last new force (for max_steps) */
    int32_t recovering;       /* this step goes to the kinematic motion's foot */
    float airborne_time;      /* time with no foot on the ground (s) */
    float foot_air[2];        /* time each foot has been off the ground (s) */
    float quiet_time;         /* time spent balanced in double support (s) */
    float pre_hold[RC_JOINT_COUNT][2]; /* the posture just before the force */
    float settle_ankle[2][2];  /* double support: the ankles of the stance taken at the last plant */
    float settle_knee[2];
    float settle_hip[2][2];
    float pelvis_tilt[4];     /* the pre-force pelvis rotation without its heading */
    float head_offset[3];     /* pre-force head position relative to the pelvis, heading frame */
    float start_heading;
    float want_heading;       /* the heading the root yaw torque holds (eq. 5 turns it) */
    rc_pose blend_from;       /* BLENDING: the simulated pose it starts from */
} rc_step_state;

/* A reaction begins (bodies already dynamic): stores the pre-force posture. */
void rc_stepping_begin(rc_character* c);
/* A new external force arrived during a reaction: the next (or current) step re-plans (eq. 3). */
void rc_stepping_new_force(rc_character* c, const float force[3]);
/* Before the ODE step: joint targets and helper forces for this substep. */
void rc_stepping_apply(rc_character* c, float h);
/* After the drives are set: the stance hip takes the swing hip's reaction off the pelvis. */
void rc_stepping_hip_balance(rc_character* c, float h);
/* After the ODE step: plants, phase changes, recovery, falls. */
void rc_stepping_post(rc_character* c, float h);
/* BLENDING: the pose at blend weight w in [0, 1] from the simulated pose the blend started from
 * to the animation `to`. */
void rc_stepping_blend_pose(const rc_character* c, const rc_pose* to, float w, rc_pose* out);

#endif
