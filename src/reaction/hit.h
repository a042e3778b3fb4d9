/* Upper-body hit reactions (issue 16): a push on the trunk above the pelvis, an arm or the head
 * that the moving animation's gait absorbs (rc_sway_absorbs: the balance state's bound on the
 * capture point, rc_params.absorb_limit) is also taken physically by the upper body. Its bodies
 * (abdomen, chest, head, arms) are simulated, their joints' drives at full gain holding the
 * animation's angles, while the pelvis and the legs go on with the animation (kinematic, with the
 * gait's sway and its foot locks): no step, no phase change. The push acts on the body it hit; the
 * pelvis, which the legs carry, takes what reaches it. After RC_HIT_TIME the upper body blends
 * back into the animation over RC_HIT_BLEND. rc_params.upper_body_hits turns it off. */
#ifndef RC_REACTION_HIT_H
#define RC_REACTION_HIT_H

#include <stdint.h>

#include "react_c.h"

typedef struct rc_character rc_character;

#define RC_HIT_MAX_FORCES 8

typedef struct rc_hit_force {
    int32_t body;
    float force[3];
    float local_point[3];
    float remaining; /* s */
} rc_hit_force;

typedef struct rc_hit {
    int32_t active;    /* the upper body is simulated (or blending back) */
    int32_t releasing; /* blending back: kinematic again, from `from` to the animation */
    float time;        /* since the (last) hit (s) */
    float blend;       /* releasing: 0..1 */
    int32_t armed;     /* the force being added acts on the upper body too (rc_hit_force_added) */
    rc_hit_force forces[RC_HIT_MAX_FORCES];
    int32_t force_count;
    float from[RC_JOINT_COUNT][4]; /* the upper joints' rotations from the animation's when the blend back began */
    float anim[RC_JOINT_COUNT][2]; /* the animation's joint angles this frame (the drives' targets) */
    float anim_rate[RC_JOINT_COUNT][2]; /* and their rates over the last frame (rad/s) */
} rc_hit;

/* The bodies an upper-body hit simulates (bit per RC_BODY_*). */
#define RC_HIT_BODIES 0xFEu

/* Is joint j one whose child an upper-body hit simulates? */
int32_t rc_hit_joint(const rc_character* c, int32_t j);
/* Should a push on `body` (the gait absorbing it) be taken by the upper body? */
int32_t rc_hit_wanted(const rc_character* c, int32_t body);
/* It is: the upper body becomes physical now (or stays, the hit's clock restarted). */
void rc_hit_begin(rc_character* c, int32_t body);
/* The force just recorded (after rc_controller_new_force) acts on the upper body if armed. */
void rc_hit_force_added(rc_character* c, int32_t body, const float force[3], const float local_point[3], float duration);
/* Once per frame, before the kinematic goal: ends the physics after RC_HIT_TIME (the blend back
 * starts at a frame's start), advances the blend back; anim: the animation's pose this frame. */
void rc_hit_begin_step(rc_character* c, const rc_pose* anim, float dt);
/* Every substep while active and simulated: the upper joints' targets (the animation's, anim)
 * and the hit's forces. */
void rc_hit_apply(rc_character* c, float h);
/* The output pose's upper joints: the simulated ones, or the blend back. */
void rc_hit_output(const rc_character* c, rc_pose* out);
void rc_hit_clear(rc_character* c);

#endif
