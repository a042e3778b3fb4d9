/* Where the ground is (and how hard things fall), for the reaction controller. Every height and normal the controller uses
 * comes from the world's ground query (rc_world_ground_at: the plane, the static shapes and the
 * engine-driven ones), asked at the point it concerns, straight down from the character's hip
 * level; nothing here knows what the ground is made of. */
#ifndef RC_REACTION_GROUND_H
#define RC_REACTION_GROUND_H

#include "character/character.h"

/* The world's downward gravity (m/s^2, >= 0): what the controller's pendulum falls with. */
float rc_ground_gravity(const rc_character* c);

/* No ground under the point: the height the controller takes (a pit as deep as no body reaches). */
#define RC_GROUND_NONE -1e9f

/* The ground's height under (x, z), asked from y_from down (RC_GROUND_NONE if nothing is below);
 * normal (Nullable) gets its unit normal there, +Y where there is none. */
float rc_ground_y_from(const rc_character* c, float x, float z, float y_from, float normal[3]);
/* The same, asked from the character's hip level (its pelvis body, or higher if p is higher). */
float rc_ground_under(const rc_character* c, const float p[3], float normal[3]);
/* The lowest point of a foot's box at transform t above the ground under it (m), asked from the
 * hip level of the same set of transforms. */
float rc_ground_sole_height(const rc_character* c, const rc_transform t[RC_BODY_COUNT], int32_t foot);

#endif
