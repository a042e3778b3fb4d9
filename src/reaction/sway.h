/* Pushes a moving animation absorbs. A walking or running person takes a small push in stride:
 * the body sways and the next footfalls land a little off, but the gait goes on. So a push on a
 * moving animation that moves the capture point at most rc_params.absorb_limit is not handed to
 * the physics (whose stepping is made for a standing body): the animation is shifted by a
 * critically damped offset that the push's momentum drives (and leans the way the body is
 * thrown), and its planted feet are locked where they land, so the shift is made up in the
 * legs and in the air, never by a foot sliding. A bigger push, or one that adds up with an
 * earlier one past the limit, starts the physics from where the swaying body is. */
#ifndef RC_REACTION_SWAY_H
#define RC_REACTION_SWAY_H

#include <stdint.h>

#include "react_c.h"

typedef struct rc_character rc_character;

typedef struct rc_sway {
    int32_t active;
    float offset[3]; /* the animation's horizontal shift (m) */
    float vel[3];    /* its rate (m/s) */
} rc_sway;

/* Would the gait absorb a force of this size acting for duration s (with the sway there is
 * and the forces still acting)? */
int32_t rc_sway_absorbs(const rc_character* c, const float force[3], float duration);
/* The push starts (or adds to) a sway. */
void rc_sway_take(rc_character* c);
/* Advances the sway by dt: the acting forces drive it, the spring brings it back; it ends
 * (RC_EVENT_ABSORBED, value 0) when it has settled. */
void rc_sway_advance(rc_character* c, float dt);
/* The sway on a pose: shifted and leaned. */
void rc_sway_apply(const rc_character* c, rc_pose* pose);
void rc_sway_clear(rc_character* c);

#endif
