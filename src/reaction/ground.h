/* Where the ground is (and how hard things fall), for the reaction controller. Every height and normal the controller uses
 * comes from the world's ground query (rc_world_ground_at: the plane, the static shapes and the
 * engine-driven ones), asked at the point it concerns, straight down from the character's hip
 * level; nothing here knows what the ground is made of. */
#ifndef RC_REACTION_GROUND_H
#define RC_REACTION_GROUND_H

#include "character/character.h"

/* The world's downward gravity (m/s^2, >= 0): what the controller's pendulum falls with. */
float rc_ground_gravity(const rc_character* c);
/* A key of the world's ground: 1 and *out_version while the ground can change only with that
 * version (shapes added, removed or moved by the engine); 0 while a kinematic shape moves on
 * its own velocity (between versions). For caches of pure functions of the ground. */
int32_t rc_ground_version(const rc_character* c, uint64_t* out_version);

/* No ground under the point: the height the controller takes (a pit as deep as no body reaches). */
#define RC_GROUND_NONE -1e9f

/* The ground's height under (x, z), asked from y_from down (RC_GROUND_NONE if nothing is below);
 * normal (Nullable) gets its unit normal there, +Y where there is none. */
float rc_ground_y_from(const rc_character* c, float x, float z, float y_from, float normal[3]);
/* The same, asked from the character's hip level (its pelvis body, or higher if p is higher). */
float rc_ground_under(const rc_character* c, const float p[3], float normal[3]);
/* The velocity of the ground under p (a moving platform's there; zero for still ground), asked
 * from the hip level as rc_ground_under. */
void rc_ground_velocity_under(const rc_character* c, const float p[3], float v[3]);
/* The ground's height under body b of a set of transforms t, asked from the hip level of that
 * set (its pelvis, or higher if the body is higher); normal (Nullable) as rc_ground_y_from. */
float rc_ground_under_body(const rc_character* c, const rc_transform t[RC_BODY_COUNT], int32_t b, float normal[3]);
/* The lowest point of a foot's box at transform t above the ground under it (m), asked from the
 * hip level of the same set of transforms. */
float rc_ground_sole_height(const rc_character* c, const rc_transform t[RC_BODY_COUNT], int32_t foot);

/* Where a foot can stand (the foothold rule). A foot placed with its centre at (x, z) at the
 * given heading can stand there when:
 *  - there is ground under every point of its sole (3 x 3 points over the foot box's length and
 *    width): no hole;
 *  - the sole lies on one surface: each point's ground is within RC_FOOTHOLD_FLAT (scaled with
 *    the character's height) of the plane the centre's ground and normal give: not across an
 *    edge or a step;
 *  - that surface is no steeper than RC_FOOTHOLD_SLOPE;
 *  - it is at most RC_FOOTHOLD_RISE above and RC_FOOTHOLD_DROP below ref_y (the stance foot's
 *    ground): not a step too high, not a drop too deep.
 * rc_ground_foothold leaves target where a foot can stand, and otherwise moves it to the nearest
 * place that can (rings 3 cm apart up to RC_FOOTHOLD_SEARCH, 16 directions each; the nearest ring
 * wins, then the direction closest to the way back toward the stance foot), with target[1] its
 * ground height. Nowhere near: target stays (returns -1). Returns 1 if it moved the target. */
#define RC_FOOTHOLD_FLAT 0.02f    /* m, for 1.75 m */
#define RC_FOOTHOLD_SLOPE 0.61f   /* rad (35 deg) */
#define RC_FOOTHOLD_RISE 0.30f    /* m, for 1.75 m */
#define RC_FOOTHOLD_DROP 0.40f    /* m, for 1.75 m */
#define RC_FOOTHOLD_SEARCH 0.30f  /* m, for 1.75 m */
int32_t rc_ground_foothold(const rc_character* c, int32_t foot, float heading, float ref_y, const float toward[3], float target[3]);

#endif
