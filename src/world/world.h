/* A world: ODE world, collision space, ground, the characters in it, and the fixed-step loop. */
#ifndef RC_WORLD_WORLD_H
#define RC_WORLD_WORLD_H

#include <ode/ode.h>

#include "character/character.h"
#include "react_c.h"

#define RC_MAX_CONTACTS_PER_PAIR 4

struct rc_world {
    int32_t index1;
    uint32_t generation;
    rc_world_def def;
    dWorldID ode_world;
    dSpaceID space;
    dGeomID ground;
    dJointGroupID contact_group;
    double time;
    double accumulator;
    int64_t substeps;
    rc_character** characters;
    int32_t character_count, character_capacity;
    int32_t ode_error; /* set by ODE's handlers during a step */
};

int32_t rc_world_build(rc_world* w, const rc_world_def* def);
/* Destroys the ODE objects and frees the characters (the world owns them). */
void rc_world_teardown(rc_world* w);
int32_t rc_world_add_character(rc_world* w, rc_character* c);
void rc_world_remove_character(rc_world* w, rc_character* c);
/* Runs the accumulator loop; returns RC_OK or RC_ERR_SIMULATION (a character was reset). */
int32_t rc_world_advance(rc_world* w, float dt, int32_t* out_substeps);

/* Installs ODE's error, debug and message handlers once (they log; they never exit). */
void rc_ode_init_once(void);

#endif
