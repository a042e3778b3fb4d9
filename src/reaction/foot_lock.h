/* The feet through the hand-back (BLENDING) and after it (KINEMATIC). When the simulation hands
 * control back to the animation, each foot is one of:
 *  - locked: it is on the ground: it stays where it stands (leg IK on the output pose) for as
 *    long as the animation has that foot planted too;
 *  - swinging: through the air from where it was to where the animation has the foot, arriving
 *    as the blend ends (at least a quarter second): a foot in the air at the hand-back, a locked
 *    foot the animation lifts or stands somewhere else, and a foot the animation puts down
 *    somewhere else than it is;
 *  - free: the animation's own foot (blended).
 * So a planted foot never slides: the blend's differences are made up in the air. While the
 * simulation runs, the stepping controller's pin holds planted feet; the locks take over at the
 * hand-back. */
#ifndef RC_REACTION_FOOT_LOCK_H
#define RC_REACTION_FOOT_LOCK_H

#include <stdint.h>

#include "react_c.h"

typedef struct rc_character rc_character;

#define RC_FOOT_FREE 0
#define RC_FOOT_LOCKED 1
#define RC_FOOT_SWING 2

typedef struct rc_foot_locks {
    int32_t mode[2];    /* RC_FOOT_*, [RC_LEFT], [RC_RIGHT] */
    rc_transform at[2]; /* locked: where it stands; swinging: where it left from */
    float swing_t[2];   /* swinging: time since it left (s) */
    float swing_T[2];   /* swinging: how long it takes (s): it lands when the blend ends */
    int32_t planted[2]; /* the animation had this foot planted at the last update */
} rc_foot_locks;

/* At the hand-back: each foot locked (on the ground) or swinging (in the air). anim: the
 * animation the blend goes to, over blend_time seconds. */
void rc_foot_locks_take(rc_character* c, const rc_pose* anim, float blend_time);
/* A push the gait absorbs (sway.h): each free foot the animation has planted is locked where the
 * character shows it; a foot in the air stays free (and is locked where it lands, for as long as
 * the sway lasts). Locks already held stay. */
void rc_foot_locks_hold_planted(rc_character* c);
/* Lets go of every lock at once (a reset, the physics taking over). */
void rc_foot_locks_clear(rc_character* c);
/* Advances the feet by dt, with blend_left seconds of blend to go (0 once KINEMATIC), against the
 * animation `anim` (and the output pose `out` the character shows now, for a foot that starts to
 * swing). */
void rc_foot_locks_update(rc_character* c, const rc_pose* anim, const rc_pose* out, float blend_left, float dt);
/* Applies the feet to a pose by leg IK, at blend weight w; returns a bit mask of the locked legs
 * (those that must not move further). */
int32_t rc_foot_locks_apply(const rc_character* c, const rc_pose* anim, rc_pose* pose, float w);
/* 1 if any foot is locked or swinging. */
int32_t rc_foot_locks_any(const rc_character* c);

#endif
