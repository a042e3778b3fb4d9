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
    dThreadingImplementationID threading; /* this world's own (ODE's default one is shared) */
    int32_t ode_error;    /* set by ODE's error and debug handlers during this world's step */
    char ode_message[256]; /* the first such message of the step */
    int32_t stepping;     /* inside rc_world_advance (the world must not be destroyed now) */
    int32_t inject_ode_debug; /* internal tests only: the next substep calls ODE's dDebug once */
};

int32_t rc_world_build(rc_world* w, const rc_world_def* def);
/* Destroys the ODE objects and frees the characters (the world owns them). */
void rc_world_teardown(rc_world* w);
int32_t rc_world_add_character(rc_world* w, rc_character* c);
void rc_world_remove_character(rc_world* w, rc_character* c);
/* Runs the accumulator loop; returns RC_OK or RC_ERR_SIMULATION (a character was reset). */
int32_t rc_world_advance(rc_world* w, float dt, int32_t* out_substeps);

/* The ground's height (the plane; -1e9 without one). */
float rc_world_ground_y(const rc_world* w);

/* The world or character behind a handle, or NULL (for the library's internal tests). */
rc_world* rc_world_lookup(rc_world_id id);
rc_character* rc_character_lookup(rc_character_id id);

/* Installs ODE's error, debug and message handlers once (they log; they never exit). */
void rc_ode_init_once(void);

/* Patched into ODE (cmake/patch_ode.cmake): the seed of the constraint shuffle of island 0 in the
 * next step (island i gets a seed derived from it and i). */
void dWorldSetIslandSeed(dWorldID w, unsigned long seed);

#endif
