/* Getting up (issue 16): a fallen ragdoll follows a get-up motion physically, from the way it
 * lies to standing, and is then handed back to its animation like after a recovery.
 *
 * The motion is a list of keys (root placement and joint angles over time): the engine's clip
 * (poses, aligned to where and how the body lies: its heading from the pelvis to the head, its
 * pelvis over the same spot, the clip's ground on the world's), or the built-in one: roll onto
 * the front (if it lies on its back or side), push up onto hands and knees, sit back into a
 * crouch over the knees, stand. The built-in keys are placed from the body's own dimensions: each
 * key stands its supporting bodies on the ground (the world's ground query) and puts its anchor
 * where the simulated body has it as the key before is reached (the pelvis while pushing up, the
 * knees into the crouch, the feet while standing), so the plan follows the body, not the reverse.
 *
 * Tracking is physical (gravity, contacts, joint limits): the joints' PD drives take the key's
 * angles at full gain, and a force and a torque on the trunk pull the pelvis along the key's root
 * path, the character's weight fed forward in proportion to the key's pelvis height. That force
 * comes from outside the body (like the default mode's head force); the state reports its peak. */
#ifndef RC_REACTION_GETTING_UP_H
#define RC_REACTION_GETTING_UP_H

#include <stdint.h>

#include "react_c.h"

typedef struct rc_character rc_character;

typedef struct rc_getup_key {
    float time;              /* s from the start of the get-up */
    float root_position[3];  /* world */
    float root_rotation[4];  /* world */
    float angles[RC_JOINT_COUNT][2];
    int32_t feet_down;       /* the feet stand from this key on (a push then starts a reaction) */
    uint32_t anchor;         /* built-in keys: the bodies (bit per RC_BODY_*) it is placed by: as the
                                motion reaches the key before, their mean (x, z) is put where the
                                simulated bodies are then */
    uint32_t support;        /* and the bodies that stand it on the ground */
} rc_getup_key;

typedef struct rc_getup_state {
    rc_getup_key* keys;      /* heap; grown by rc_getting_up_begin, freed with the character */
    int32_t count, capacity;
    int32_t procedural;      /* 1: the built-in keys (eased between keys); 0: a clip (linear) */
    rc_getup_key start;      /* the body as it lay (a clip blends from it over blend_in) */
    float blend_in;
    float time, duration;
    float hold_time;         /* time spent past the last key, waiting to stand still */
    float ref_pos[3], ref_rot[4], ref_vel[3], ref_angvel[3];
    float heading;           /* the heading it stands up to (rad) */
    float peak_force;        /* largest trunk force so far / body weight */
    float error_time;        /* how long the pelvis has been far from its key (s) */
    int32_t segment;         /* the key the motion has passed last */
} rc_getup_state;

/* The largest clip a get-up takes (poses). */
#define RC_GETUP_MAX_POSES 4096

/* Starts the get-up from the bodies as they lie: poses (count of them, frame_time apart) is the
 * engine's clip, or NULL for the built-in motion. RC_OK, or an error code with the message set
 * (no memory); the character is unchanged on failure. */
int32_t rc_getting_up_begin(rc_character* c, const rc_pose* poses, int32_t count, float frame_time);
/* Every substep while getting up, before the drives: the key's angles and the trunk's force. */
void rc_getting_up_apply(rc_character* c, float h);
/* After the substep: 1 when the body stands and can be handed back, -1 when the get-up failed
 * (a fall again), 0 to go on. */
int32_t rc_getting_up_post(rc_character* c, float h);
/* 1 while the feet stand (the last part): a push then starts a reaction, not a fall. */
int32_t rc_getting_up_on_feet(const rc_character* c);
/* The heading it stands up facing (rad), for the hand-back's alignment. */
float rc_getting_up_heading(const rc_character* c);
/* Where the head points from the pelvis, along the ground (rad about +Y, 0 = +Z), in the
 * bodies' transforms t; the chest's forward axis if the two are one above the other. */
float rc_getting_up_lying_heading(const rc_transform t[RC_BODY_COUNT]);
/* 0..1 of the motion. */
float rc_getting_up_progress(const rc_character* c);
void rc_getting_up_free(rc_character* c);

#endif
