/* The reaction controller's phase machine (ARCHITECTURE.md): KINEMATIC -> REACTING -> BLENDING
 * -> KINEMATIC, or -> FALLEN. Called by the world's step loop at fixed points of each substep. */
#ifndef RC_REACTION_CONTROLLER_H
#define RC_REACTION_CONTROLLER_H

#include "character/character.h"

/* Once per rc_world_step of dt seconds, before its n substeps. */
void rc_controller_begin_step(rc_character* c, int32_t n, float dt);
/* Before collision detection of substep s of n: kinematic bodies move along the target. */
void rc_controller_pre_substep(rc_character* c, int32_t s, int32_t n, float h);
/* After collision detection: PD drives, helper forces, external forces. */
void rc_controller_apply(rc_character* c, float h);
/* After the ODE step: measures, events, phase changes. */
void rc_controller_post_substep(rc_character* c, float h);
void rc_controller_end_step(rc_character* c);

/* Physics takes over now (a force, an impulse, a collision, or activate). */
void rc_controller_activate(rc_character* c, int go_limp);
/* After a bare activation (rc_character_activate, no push): the drives' rate targets start at
 * the rates the joints have (the animation's) and fade to the held pose's zero over
 * RC_CARRY_RATE_TIME, so the first substeps do not brake every joint at its torque cap. A
 * reaction to a push holds the pre-force posture from the start (eq. 2). */
void rc_controller_carry_rates(rc_character* c);
/* An external force arrives on body, to act for duration s (horizontal part used for planning): a
 * moving animation absorbs it (sway.h; the upper body takes a hit on it, hit.h), or the physics
 * reacts, or re-plans. */
void rc_controller_new_force(rc_character* c, int32_t body, const float force[3], float duration);
/* Frees what the reaction holds on the heap (a get-up's keys); before rc_character_teardown. */
void rc_controller_release(rc_character* c);
/* FALLEN -> GETTING_UP along poses (NULL: the built-in motion); RC_OK or an error (message set). */
int32_t rc_controller_get_up(rc_character* c, const rc_pose* poses, int32_t count, float frame_time);
/* Back to KINEMATIC at the target pose; nonfinite = 1 when caused by a bad simulation state. */
void rc_controller_reset(rc_character* c, int nonfinite);
/* The animation the character follows when it is not simulated (and returns to): aligned, and
 * stood on the ground (params.ground_feet). */
void rc_controller_target_pose(const rc_character* c, rc_pose* out);
/* What the character shows: the aligned animation on the ground with its locked feet
 * (KINEMATIC), the blend back to it (BLENDING), or the simulated pose. */
void rc_controller_output_pose(const rc_character* c, rc_pose* out);
/* Refreshes c->state from the bodies (also used right after creation and reset). */
void rc_controller_update_state(rc_character* c);

#endif
