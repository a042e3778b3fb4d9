/* A world: ODE world, collision space, ground, the characters in it, and the fixed-step loop. */
#ifndef RC_WORLD_WORLD_H
#define RC_WORLD_WORLD_H

#include <ode/ode.h>

#include "character/character.h"
#include "react_c.h"

#define RC_MAX_CONTACTS_PER_PAIR 4
/* A contact with the world counts as standing on ground when its normal's vertical part is at
 * least this (cos 50 deg); steeper is a wall. */
#define RC_GROUND_NORMAL_MIN_Y 0.643f
#define RC_MAX_CONTACT_EVENTS 1024   /* per step */
#define RC_CONTACTS_PER_GROUP 1024   /* contact joints per ODE joint group (see rc_world.contact_groups) */
#define RC_MAX_EVENT_FEEDBACK 4096   /* contact joints watched per substep */

/* A piece of the world's geometry (rc_world_add_shape). */
typedef struct rc_shape {
    rc_geom_tag tag;       /* owner NULL, shape = this: near_callback tells it from a character */
    rc_world* world;
    int32_t index1;
    uint32_t generation;
    rc_shape_def def;      /* as validated; its array pointers are NULL (the copies are below) */
    dGeomID geom;
    dBodyID body;          /* kinematic shapes: an ODE kinematic body; else 0 */
    dHeightfieldDataID heightfield;
    dTriMeshDataID mesh;
    float* vertices;       /* the mesh's copies */
    dTriIndex* indices;
    float lin[3], ang[3];  /* a kinematic shape's velocities */
    int32_t node;          /* this substep's node in the touch groups (kinematic shapes) */
} rc_shape;

/* One ODE world of the world: the main one (kinematic shapes nothing touches) or a character
 * slot's (the characters of one touch group step in the world of the group's lowest slot). */
typedef struct rc_ode_slot {
    dWorldID world;
    dThreadingImplementationID threading; /* its own (ODE's default one is process-wide) */
    int32_t used;          /* a character's home (slots only) */
    int32_t bodies;        /* bodies in it this substep */
    int32_t lod;           /* its characters' level of detail: it steps lod substeps at once */
    dBodyID* moved;        /* the bodies its step moved, in order (their geoms move after) */
    int32_t moved_count, moved_capacity;
    int32_t ok;            /* the last step did not run out of memory */
} rc_ode_slot;

/* A contact found by the collision pass, made into a joint once its bodies share a world. */
typedef struct rc_pending_contact {
    dContact contact;
    dBodyID a, b;
    const rc_geom_tag* watch_tag; /* contact events: the character body watched, else NULL */
    rc_shape* watch_shape;
    const rc_geom_tag* watch_other;
    int32_t watch_is_body1;
    float watch_sign;
    rc_character* foot_owner;     /* a dynamic character's foot is in it (its load is measured) */
    int32_t foot_leg;             /* 0 left, 1 right */
    int32_t foot_is_a;            /* the foot is geom a (the normal points into it) */
} rc_pending_contact;

/* A contact joint watched for contact events in this substep. */
typedef struct rc_event_feedback {
    dJointFeedback fb;
    rc_character* c;
    int32_t body;
    rc_shape* shape;
    rc_character* other;
    int32_t other_body;
    int32_t c_is_body1;    /* the character's body is the joint's first body */
    float position[3], normal[3]; /* the normal toward the character's body */
} rc_event_feedback;

/* A contact event being summed over the step (character ids resolved when it is read). */
typedef struct rc_pending_event {
    rc_character* c;
    int32_t body;
    rc_shape* shape;
    rc_character* other;
    int32_t other_body;
    float position[3], normal[3];
    float impulse, strongest;
} rc_pending_event;

struct rc_world {
    int32_t index1;
    uint32_t generation;
    rc_world_def def;
    dWorldID ode_world;   /* the main ODE world (slot 0's), home of kinematic shapes */
    rc_ode_slot main_slot;
    rc_ode_slot** slots;  /* character slots (each character steps in its own unless it touches others) */
    int32_t slot_count, slot_capacity;
    rc_ode_slot** step_list; /* this substep's worlds to step, in order */
    int32_t step_count, step_capacity;
    rc_pending_contact* contacts; /* this substep's contacts */
    int32_t contact_count, contact_capacity;
    struct rc_box* movers; /* this step's boxes of what moves (the idle check) */
    int32_t mover_capacity;
    rc_character** active; /* this step's characters that take part in the substeps (not idle, not frozen) */
    int32_t active_count, active_capacity;
    int32_t* node_parent; /* touch groups: union-find over the active characters then shapes */
    int32_t* node_slot;   /* per group root: its lowest slot, or -1 */
    int32_t node_capacity;
    struct rc_task_pool* pool; /* the built-in workers (thread_count > 1, no callbacks) */
    int32_t ode_error_claim;
    int32_t bookkeeping_only; /* the collision callback only records contacts' bookkeeping (catch-up) */
    int32_t idle_enabled;  /* characters may sit out steps (rc_world_set_idle; internal tests) */
    dSpaceID space;
    dGeomID ground;
    /* The substep's contact joints, at most RC_CONTACTS_PER_GROUP in each group: ODE's
     * dJointGroupEmpty lists a group's joints on its stack up to 1024 and takes them from the
     * heap beyond that, so a crowd's contacts in one group would cost a heap allocation every
     * substep. Groups are added when a substep needs more (the high-water mark) and kept. */
    dJointGroupID* contact_groups;
    int32_t contact_group_count, contact_group_capacity;
    int32_t contact_groups_used; /* groups holding joints this substep */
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
    rc_shape** shapes;    /* in the order they were added (queries visit them in this order) */
    int32_t shape_count, shape_capacity;
    uint64_t geometry_version; /* bumped when a shape is added, removed or moved (ground query memos) */
    int32_t any_moving_shape;  /* a kinematic shape has a velocity (ODE moves it between versions) */
    dGeomID ray;          /* for queries; never in the space */
    rc_event_feedback* feedback; /* contact events: the joints watched this substep */
    int32_t feedback_count;
    rc_pending_event* pending;   /* this step's events, summed */
    int32_t pending_count;
    rc_contact_event* events;    /* the last step's events, ids resolved */
    int32_t event_count;
};

int32_t rc_world_build(rc_world* w, const rc_world_def* def);
/* Destroys the ODE objects and frees the characters (the world owns them). */
void rc_world_teardown(rc_world* w);
int32_t rc_world_add_character(rc_world* w, rc_character* c);
/* A character's home: a slot with its own ODE world (-1 and a message when out of memory). */
int32_t rc_world_acquire_slot(rc_world* w, dWorldID* out_world);
void rc_world_release_slot(rc_world* w, int32_t slot);
/* Every ODE world of the world gets the gravity. */
void rc_world_set_gravity_internal(rc_world* w, const float gravity[3]);
void rc_world_remove_character(rc_world* w, rc_character* c);
/* Idle characters (KINEMATIC, nothing that moves near them: a broad-phase check per step) are
 * not simulated: no placement, collision or ODE step in the substeps. What the step would have
 * left of them (the bodies, the state, the ground contacts) is worked out when something reads
 * it: rc_world_catch_up runs that step's last substep for the character alone (the substeps of a
 * kinematic character do not depend on the ones before), so the result is the same bit for bit.
 * Every call that reads a character's bodies or state calls it first. */
void rc_world_catch_up(rc_character* c);
void rc_world_catch_up_all(rc_world* w);
/* Runs the accumulator loop; returns RC_OK or RC_ERR_SIMULATION (a character was reset). */
int32_t rc_world_advance(rc_world* w, float dt, int32_t* out_substeps);

/* The ground's height (the plane; -1e9 without one). */
float rc_world_ground_y(const rc_world* w);
/* The ground below (x, y_from, z): the highest of the ground plane (when enabled; a point below
 * it is inside the ground, so the plane always counts) and the nearest hit of a ray cast
 * straight down from y_from against the static and kinematic shapes that collide with
 * characters (never character bodies; a box, sphere or capsule the point is inside, and a mesh's
 * triangles seen from behind, do not count). Returns 1 and the hit's height and upward normal, or 0
 * when nothing is below: *out_y = rc_world_ground_y(w), normal (0, 1, 0). Nullable:
 * out_normal. Allocation-free and deterministic; the ray is never in the world's space. */
int32_t rc_world_ground_at(const rc_world* w, float x, float z, float y_from, float* out_y, float out_normal[3]);

/* The velocity of the ground under (x, z) seen from y_from down (what rc_world_ground_at finds):
 * a moving (kinematic) shape's velocity at the point; zero for the plane and static shapes (and
 * returns 0). */
int32_t rc_world_ground_velocity(const rc_world* w, float x, float z, float y_from, float out_vel[3]);

/* Shapes (validated defs only; see api.c). add writes a message on failure. */
int32_t rc_world_add_shape_internal(rc_world* w, const rc_shape_def* def, rc_shape* s);
void rc_world_remove_shape_internal(rc_world* w, rc_shape* s);
void rc_shape_discard(rc_shape* s); /* frees a shape rc_world_add_shape_internal refused */
void rc_shape_place(rc_shape* s, const float position[3], const float rotation[4], const float* lin, const float* ang);

/* The nearest hit of a ray (direction unit) among the plane, the shapes with layer & mask and,
 * with RC_LAYER_CHARACTERS in mask, the characters' bodies. Returns 1 on a hit. Fills
 * hit->shape/character with pointers through the out parameters. */
int32_t rc_world_ray(rc_world* w, const float origin[3], const float dir[3], float max_distance, uint32_t mask,
                     float out_pos[3], float out_normal[3], float* out_distance, rc_shape** out_shape,
                     rc_character** out_character, int32_t* out_body);

/* The world or character behind a handle, or NULL (for the library's internal tests). */
rc_world* rc_world_lookup(rc_world_id id);
rc_character* rc_character_lookup(rc_character_id id);

/* Installs ODE's error, debug and message handlers once (they log; they never exit). */
void rc_ode_init_once(void);

/* Patched into ODE (cmake/patch_ode.cmake): the seed of the constraint shuffle of island 0 in the
 * next step (island i gets a seed derived from it and i). */
void dWorldSetIslandSeed(dWorldID w, unsigned long seed);
/* Patched into ODE: move a body or a joint (with all of its state) to another world's list. */
void dBodyMoveToWorld(dBodyID b, dWorldID w);
void dJointMoveToWorld(dJointID j, dWorldID w);
/* Patched into ODE: with defer set, a step does not call dGeomMoved for the bodies it moves. */
void dWorldSetDeferGeomMoved(dWorldID w, int defer);

#endif
