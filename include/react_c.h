/* react_c: physically reactive humanoid characters over ODE.
 *
 * This header is the manual. Conventions, for every declaration below:
 *  - Right-handed, Y up; metres, seconds, kilograms, newtons, radians (unless a name ends in _deg).
 *  - The built-in character faces +Z; its left is +X.
 *  - Quaternions are (x, y, z, w); vectors are (x, y, z); every real at the ABI is a float.
 *  - Every fallible call returns an int32_t result code: RC_OK (0) or a negative RC_ERR_*.
 *    rc_result_string() names a code; rc_last_error() says what was wrong (per thread).
 *  - Handles are value structs (index + generation); the zero handle is null; a destroyed or
 *    stale handle is reported as RC_ERR_INVALID_HANDLE, never dereferenced.
 *  - Def and params structs start with struct_size; get them from rc_default_*() and change the
 *    fields you need. Fields are only ever appended: a struct from an older released header (a
 *    smaller struct_size) is accepted and the fields it lacks take their defaults (rc_params: its
 *    0.1 core block, its 0.1.0 size, and today's).
 *  - Threads: calls on one world and its characters must not overlap (one thread at a time per
 *    world). Different worlds may be created, stepped and destroyed at the same time on different
 *    threads, and each steps bit for bit as it would alone (every world has its own ODE threading
 *    object and solver random state). Motion calls (react_c_motion.h) may come from any thread.
 *    rc_last_error() is per thread. The log callback is called on the thread whose call logged,
 *    after the call's work is done (never inside a world step or with a lock held), so it may call
 *    the library, even destroy the world that logged.
 *  - Nullable: marks a pointer argument that may be NULL.
 */
#ifndef REACT_C_H
#define REACT_C_H

#include <stddef.h>
#include <stdint.h>

#if defined(_WIN32) && defined(RC_STATIC_LIBRARY)
#define RC_API /* the static library (RC_STATIC=ON; its CMake target and pkg-config define this) */
#elif defined(_WIN32)
#if defined(RC_BUILDING_LIBRARY)
#define RC_API __declspec(dllexport)
#else
#define RC_API __declspec(dllimport)
#endif
#elif defined(__GNUC__)
#define RC_API __attribute__((visibility("default")))
#else
#define RC_API
#endif

#ifdef __cplusplus
extern "C" {
#endif

/* ---------------------------------------------------------------------------------------------
 * Version and build
 * ------------------------------------------------------------------------------------------- */

#define RC_VERSION_MAJOR 0
#define RC_VERSION_MINOR 1
#define RC_VERSION_PATCH 0
/// The version this header describes, as (major << 16) | (minor << 8) | patch.
#define RC_VERSION ((RC_VERSION_MAJOR << 16) | (RC_VERSION_MINOR << 8) | RC_VERSION_PATCH)

/// The library's version at run time, encoded as RC_VERSION. Compare with RC_VERSION to detect a
/// header/library mismatch.
RC_API uint32_t rc_version(void);
/// The library's version as text, e.g. "0.1.0". Static storage.
RC_API const char* rc_version_string(void);
/// Build information: ODE version and precision, compiler, build type. Static storage.
RC_API const char* rc_build_info(void);

/* ---------------------------------------------------------------------------------------------
 * Results, errors, logging
 * ------------------------------------------------------------------------------------------- */

#define RC_OK 0
#define RC_ERR_NULL_ARGUMENT -1     ///< a required pointer was NULL
#define RC_ERR_INVALID_HANDLE -2    ///< null, destroyed or stale handle
#define RC_ERR_INVALID_ARGUMENT -3  ///< a value out of its documented range
#define RC_ERR_NOT_FINITE -4        ///< a NaN or infinity where a finite number is needed
#define RC_ERR_BAD_DEF -5           ///< a def/params struct not from rc_default_*() (struct_size)
#define RC_ERR_OUT_OF_MEMORY -6     ///< an allocation failed; nothing was changed
#define RC_ERR_CAPACITY -7          ///< too many worlds, characters or motions alive
#define RC_ERR_BUFFER_TOO_SMALL -8  ///< a caller buffer is smaller than needed; see the count out
#define RC_ERR_UNKNOWN_NAME -9      ///< a bone or joint name that is not known
#define RC_ERR_SIMULATION -10       ///< the simulation produced non-finite state; it was reset
#define RC_ERR_IO -11               ///< a file could not be opened, read or written
#define RC_ERR_PARSE -12            ///< malformed input text (see rc_last_error for line)
#define RC_ERR_UNSUPPORTED -13      ///< valid input that this version does not handle
#define RC_ERR_WRONG_STATE -14      ///< the call does not apply in the object's current state
#define RC_ERR_INTERNAL -15         ///< an internal error (ODE reported one); the object is usable

/// The name of a result code, e.g. "RC_ERR_INVALID_HANDLE". Static storage; never NULL.
RC_API const char* rc_result_string(int32_t result);
/// The message of the last failed call on this thread ("" when the last call succeeded).
/// Valid until the next library call on this thread.
RC_API const char* rc_last_error(void);

#define RC_LOG_ERROR 0
#define RC_LOG_WARNING 1
#define RC_LOG_INFO 2
#define RC_LOG_DEBUG 3

/// Log callback: level is RC_LOG_*, message is valid only during the call. It runs when the call
/// that logged has finished its work (not inside a step), on that call's thread; it may call the
/// library, and what those calls do to rc_last_error() is undone when it returns.
typedef void (*rc_log_fn)(int32_t level, const char* message, void* user_data);
/// Sets the process-wide log callback (Nullable: fn, NULL turns logging off) and the most verbose
/// level passed to it. user_data is passed back unchanged. Default: no callback.
RC_API int32_t rc_set_log_callback(rc_log_fn fn, void* user_data, int32_t max_level);

/* ---------------------------------------------------------------------------------------------
 * Handles
 * ------------------------------------------------------------------------------------------- */

/// A world: ground, gravity, and the characters in it. {0, 0} is null.
typedef struct rc_world_id {
    int32_t index1;      ///< slot + 1; 0 = null
    uint32_t generation; ///< bumped when the slot is reused
} rc_world_id;

/// A character in a world. {0, 0} is null.
typedef struct rc_character_id {
    int32_t index1;
    uint32_t generation;
} rc_character_id;

/// A motion clip (a BVH skeleton and its frames). {0, 0} is null.
typedef struct rc_motion_id {
    int32_t index1;
    uint32_t generation;
} rc_motion_id;

#define RC_MAX_WORLDS 256
#define RC_MAX_CHARACTERS 4096
#define RC_MAX_MOTIONS 1024

/* ---------------------------------------------------------------------------------------------
 * The built-in humanoid: 14 bodies, 13 joints (METHOD.md section 3, Table 1)
 *
 * Body i > 0 hangs from its parent by joint i - 1; joint j drives body j + 1.
 * ------------------------------------------------------------------------------------------- */

#define RC_BODY_COUNT 14
#define RC_JOINT_COUNT 13

#define RC_BODY_PELVIS 0     ///< the root
#define RC_BODY_ABDOMEN 1    ///< "belly"; joint: waist
#define RC_BODY_CHEST 2      ///< joint: back
#define RC_BODY_HEAD 3       ///< joint: neck
#define RC_BODY_L_UPPER_ARM 4
#define RC_BODY_L_FOREARM 5
#define RC_BODY_R_UPPER_ARM 6
#define RC_BODY_R_FOREARM 7
#define RC_BODY_L_THIGH 8
#define RC_BODY_L_SHIN 9
#define RC_BODY_L_FOOT 10
#define RC_BODY_R_THIGH 11
#define RC_BODY_R_SHIN 12
#define RC_BODY_R_FOOT 13

#define RC_JOINT_WAIST 0       ///< 1 DOF (x)        pelvis -> abdomen
#define RC_JOINT_BACK 1        ///< 1 DOF (x)        abdomen -> chest
#define RC_JOINT_NECK 2        ///< 2 DOF (x, y)     chest -> head
#define RC_JOINT_L_SHOULDER 3  ///< 2 DOF (x, z)     chest -> left upper arm
#define RC_JOINT_L_ELBOW 4     ///< 1 DOF (x)
#define RC_JOINT_R_SHOULDER 5  ///< 2 DOF (x, z)
#define RC_JOINT_R_ELBOW 6     ///< 1 DOF (x)
#define RC_JOINT_L_HIP 7       ///< 2 DOF (x, z)     pelvis -> left thigh
#define RC_JOINT_L_KNEE 8      ///< 1 DOF (x)
#define RC_JOINT_L_ANKLE 9     ///< 2 DOF (x, z)
#define RC_JOINT_R_HIP 10      ///< 2 DOF (x, z)
#define RC_JOINT_R_KNEE 11     ///< 1 DOF (x)
#define RC_JOINT_R_ANKLE 12    ///< 2 DOF (x, z)

#define RC_LEFT 0
#define RC_RIGHT 1

/// The parent body of a body (-1 for the pelvis), or -1 for an index out of range.
RC_API int32_t rc_body_parent(int32_t body);
/// The body's name ("pelvis", "abdomen", "chest", "head", "left_upper_arm", ... "right_foot"),
/// or "" out of range. Static storage.
RC_API const char* rc_body_name(int32_t body);
/// The joint's name ("waist", "back", "neck", "left_shoulder", ... "right_ankle"), or "".
RC_API const char* rc_joint_name(int32_t joint);
/// The body index for a name: a body name above, or an alias: "belly" (abdomen),
/// "left_shoulder"/"right_shoulder" (the upper arm), "left_hand"/"right_hand" (the forearm).
/// Writes the body to *out_body. RC_ERR_UNKNOWN_NAME for anything else.
RC_API int32_t rc_body_from_name(const char* name, int32_t* out_body);
/// Degrees of freedom of a joint (1 or 2), or 0 out of range.
RC_API int32_t rc_joint_dof(int32_t joint);
/// The joint's limits in radians, the defaults of METHOD.md Table 1: out_limits = {lo_x, hi_x,
/// lo_2, hi_2} (the second pair is 0 for 1-DOF joints). Axis conventions are in the README.
RC_API int32_t rc_joint_limits(int32_t joint, float out_limits[4]);
/// The name of a phase: its RC_PHASE_* suffix ("KINEMATIC", "REACTING", "BLENDING", "FALLEN"),
/// or "" for any other value. Static storage; never NULL.
RC_API const char* rc_phase_name(int32_t phase);
/// The name of an event type: its RC_EVENT_* suffix ("REACT", "LIFT", "PLANT", "RECOVERED",
/// "KINEMATIC", "FELL", "RESET", "ABSORBED"), or "" for any other value. Static storage; never NULL.
RC_API const char* rc_event_name(int32_t type);

/* ---------------------------------------------------------------------------------------------
 * Poses
 * ------------------------------------------------------------------------------------------- */

/// A rigid transform: position (m) and rotation (unit quaternion x, y, z, w).
typedef struct rc_transform {
    float position[3];
    float rotation[4];
} rc_transform;

#define RC_CONTACT_UNKNOWN -1 ///< foot contact flag not given; the library estimates it
#define RC_CONTACT_OFF 0
#define RC_CONTACT_ON 1

/// The paper's pose M(t) (section 3.1): the root's world placement plus each joint's rotation of
/// its child body relative to its parent body. All rotations identity is the bind pose: standing
/// upright, facing +Z, arms hanging at the sides, feet flat.
typedef struct rc_pose {
    float root_position[3];                  ///< world position of the pelvis body's origin (m)
    float root_rotation[4];                  ///< world rotation of the pelvis
    float joint_rotations[RC_JOINT_COUNT][4]; ///< child-relative-to-parent rotation per joint
    int32_t foot_contact[2];                  ///< RC_CONTACT_* for [RC_LEFT], [RC_RIGHT]
} rc_pose;

/// The bind pose of a character of the given height (m): root at standing pelvis height above
/// y = 0, identity rotations, feet in contact.
RC_API int32_t rc_bind_pose(float height, rc_pose* out_pose);

/* ---------------------------------------------------------------------------------------------
 * World
 * ------------------------------------------------------------------------------------------- */

/// Worker threads (rc_world_def.thread_count, enqueue_task, finish_task): the shape of Box2D
/// v3's task callbacks, so an engine's job system can run a world's parallel work. A task covers
/// items [start, end) of a range; worker_index is in [0, thread_count) and no two tasks that run
/// at the same time get the same worker_index.
typedef void rc_task_fn(int32_t start, int32_t end, uint32_t worker_index, void* task_context);
/// Runs task over item_count items, split into ranges of at least min_range items, on the
/// engine's workers; returns a handle finish_task waits for, or NULL when it ran the whole task
/// before returning (then finish_task is not called).
typedef void* rc_enqueue_task_fn(rc_task_fn* task, int32_t item_count, int32_t min_range, void* task_context,
                                 void* user_task_context);
/// Waits until the task enqueue_task returned has run over all of its items.
typedef void rc_finish_task_fn(void* user_task, void* user_task_context);

typedef struct rc_world_def {
    uint32_t struct_size;      ///< sizeof(rc_world_def), set by rc_default_world_def()
    float gravity[3];          ///< m/s^2; default (0, -9.81, 0)
    int32_t ground_enabled;    ///< 1: an infinite ground plane y = ground_height; default 1
    float ground_height;       ///< m; default 0
    float ground_friction;     ///< Coulomb friction coefficient, >= 0; default 1.0
    float substep;             ///< fixed internal step (s), in [1/4000, 1/30]; default 1/480
    int32_t max_substeps;      ///< cap of substeps per rc_world_step, in [1, 10000]; default 64;
                               ///  time beyond it is dropped (logged)
    int32_t solver_iterations; ///< QuickStep iterations, in [1, 1000]; default 50
    float solver_sor;          ///< successive over-relaxation, in (0, 2]; default 1.3
    float erp;                 ///< global error reduction, in [0, 1]; default 0.2
    float cfm;                 ///< global constraint force mixing, in [0, 1]; default 1e-5
    float contact_erp;         ///< contact error reduction, in [0, 1]; default 0.2
    float contact_cfm;         ///< contact softness, in [0, 1]; default 1e-4
    uint32_t seed;             ///< seed of the solver's constraint order (determinism); default 1
    int32_t thread_count;      ///< workers that step the world, the calling thread included, in
                               ///  [1, 64] (0 means 1); default 1. Characters that do not touch
                               ///  (and are not touched through a moving shape) step in parallel;
                               ///  results are bit-identical for any count. Without enqueue_task a
                               ///  built-in pool of thread_count - 1 threads is used
    /* appended in 0.2 */
    uint32_t character_collide_mask; ///< the layers (rc_shape_def.layer bits) the characters'
                               ///  bodies collide with; bit 0 (RC_LAYER_DEFAULT) also stands for
                               ///  the ground plane above; by default every layer but
                               ///  RC_LAYER_CHARACTERS (0x7FFFFFFF)
    float contact_event_impulse; ///< N*s; > 0 records contact events (rc_world_get_contact_events)
                               ///  for contacts of a character body with a shape or with another
                               ///  character whose impulse over one rc_world_step exceeds it;
                               ///  0 = off; in [0, 1e5]; default 0 (off)
    /* appended in 0.3 */
    rc_enqueue_task_fn* enqueue_task; ///< nullable: the engine's job system runs the parallel work
                               ///  (with finish_task; both or neither); NULL: the built-in pool
    rc_finish_task_fn* finish_task;
    void* user_task_context;   ///< passed to enqueue_task and finish_task
} rc_world_def;

RC_API rc_world_def rc_default_world_def(void);
/// Creates a world. *out_world is null on failure.
RC_API int32_t rc_world_create(const rc_world_def* def, rc_world_id* out_world);
/// Destroys a world and every character in it.
RC_API int32_t rc_world_destroy(rc_world_id world);
/// 1 if the handle names a live world, else 0.
RC_API int32_t rc_world_is_valid(rc_world_id world);
/// Advances the world by dt seconds (0 <= dt <= 10) in fixed substeps with an accumulator: the
/// remainder is carried to the next call. Nullable: out_substeps receives the number run.
/// Returns RC_ERR_SIMULATION (after stepping) if a character produced non-finite state and was
/// reset to its target pose, and RC_ERR_INTERNAL if ODE reported an internal error during the
/// step (its simulated characters are reset); the world remains usable either way.
/// RC_ERR_WRONG_STATE if called from inside this world's own step.
RC_API int32_t rc_world_step(rc_world_id world, float dt, int32_t* out_substeps);
/// Simulated time (s): substeps run times the substep.
RC_API int32_t rc_world_get_time(rc_world_id world, double* out_time);
/// Sets gravity (m/s^2).
RC_API int32_t rc_world_set_gravity(rc_world_id world, const float gravity[3]);
/// Number of live characters in the world.
RC_API int32_t rc_world_get_character_count(rc_world_id world, int32_t* out_count);
/// Steps several worlds by the same dt in one call (worlds are stepped in order). Stops at the
/// first failing world and returns its code; *out_failed_index (Nullable) is its index or -1.
RC_API int32_t rc_worlds_step(const rc_world_id* worlds, int32_t count, float dt,
                              int32_t* out_failed_index);

/* ---------------------------------------------------------------------------------------------
 * World geometry: static and engine-moved (kinematic) shapes the characters stand on and hit
 *
 * Layers: a shape is on the layers set in its `layer` (bits 0..30; bit 31 is
 * RC_LAYER_CHARACTERS, the characters' own layer). A shape and a character's body collide when
 * (shape.layer & world_def.character_collide_mask) != 0 and
 * (shape.collide_mask & RC_LAYER_CHARACTERS) != 0; shapes never collide with each other. The
 * ground plane of rc_world_def counts as a shape on RC_LAYER_DEFAULT.
 * ------------------------------------------------------------------------------------------- */

/// A shape in a world. {0, 0} is null.
typedef struct rc_shape_id {
    int32_t index1;
    uint32_t generation;
} rc_shape_id;

#define RC_MAX_SHAPES 16384 ///< shapes alive at once, all worlds together

#define RC_SHAPE_BOX 0         ///< half_extents
#define RC_SHAPE_CAPSULE 1     ///< radius, half_height (of the cylinder part, along local Y)
#define RC_SHAPE_SPHERE 2      ///< radius
#define RC_SHAPE_PLANE 3       ///< normal, offset: the points p with dot(normal, p) = offset;
                               ///  solid on the side opposite the normal; position/rotation unused
#define RC_SHAPE_HEIGHTFIELD 4 ///< heights, count_x, count_z, cell_size_x, cell_size_z
#define RC_SHAPE_MESH 5        ///< vertices, vertex_count, indices, index_count

#define RC_LAYER_DEFAULT 0x00000001u    ///< the default layer of shapes (and the ground plane)
#define RC_LAYER_CHARACTERS 0x80000000u ///< the characters' bodies (collide masks, raycasts)

typedef struct rc_shape_def {
    uint32_t struct_size;  ///< sizeof(rc_shape_def), set by rc_default_shape_def()
    int32_t type;          ///< RC_SHAPE_*; default RC_SHAPE_BOX
    float position[3];     ///< the shape's centre (m), |x|, |y|, |z| <= 1e5; default (0, 0, 0)
    float rotation[4];     ///< unit quaternion (length within 1e-3 of 1); default identity
    float friction;        ///< Coulomb friction, in [0, 100]; combined with a body's as the ground's
                           ///  is (square root of the product); default 1.0
    uint32_t layer;        ///< the shape's layers, nonzero, without RC_LAYER_CHARACTERS;
                           ///  default RC_LAYER_DEFAULT
    uint32_t collide_mask; ///< RC_LAYER_CHARACTERS set: the shape collides with characters;
                           ///  by default all bits are set (0xFFFFFFFF)
    int32_t kinematic;     ///< 1: moved by the engine (rc_shape_set_transform) with a velocity
                           ///  that pushes the bodies it meets, and a moving one touching a
                           ///  KINEMATIC character starts its reaction; 0: static; default 0.
                           ///  Planes cannot be kinematic.
    float half_extents[3]; ///< box (m), each in (0, 1e5]; default (0.5, 0.5, 0.5)
    float radius;          ///< sphere, capsule (m), in (0, 1e5]; default 0.5
    float half_height;     ///< capsule: half the length of its cylinder part (m), in (0, 1e5];
                           ///  the capsule's tips are half_height + radius from its centre; 0.5
    float normal[3];       ///< plane: nonzero (normalised); default (0, 1, 0)
    float offset;          ///< plane: dot(normal, p) = offset (m, after normalising); default 0
    const float* heights;  ///< heightfield: count_x * count_z heights (m, local Y), row by row
                           ///  along z: heights[iz * count_x + ix] is at local
                           ///  x = (ix - (count_x - 1) / 2) * cell_size_x, z likewise; copied
    int32_t count_x;       ///< heightfield samples along x, in [2, 4096]; default 0
    int32_t count_z;       ///< heightfield samples along z, in [2, 4096]; default 0
    float cell_size_x;     ///< heightfield sample spacing (m), in (0, 1e4]; default 1
    float cell_size_z;     ///< default 1
    const float* vertices; ///< mesh: vertex_count * 3 floats (local x, y, z); copied
    const int32_t* indices; ///< mesh: 3 vertex indices per triangle, counter-clockwise seen from
                           ///  outside; copied
    int32_t vertex_count;  ///< mesh: in [3, 1 << 22]
    int32_t index_count;   ///< mesh: a multiple of 3, in [3, 3 << 22]
} rc_shape_def;

RC_API rc_shape_def rc_default_shape_def(void);
/// Adds a shape to the world (the world owns it; rc_world_destroy frees it). Arrays the def
/// points at are copied. *out_shape is null on failure. RC_ERR_CAPACITY beyond RC_MAX_SHAPES;
/// RC_ERR_WRONG_STATE from inside this world's step.
RC_API int32_t rc_world_add_shape(rc_world_id world, const rc_shape_def* def, rc_shape_id* out_shape);
/// Removes a shape from its world. RC_ERR_WRONG_STATE from inside this world's step.
RC_API int32_t rc_world_remove_shape(rc_world_id world, rc_shape_id shape);
/// 1 if the handle names a live shape of this world, else 0.
RC_API int32_t rc_shape_is_valid(rc_world_id world, rc_shape_id shape);
/// Number of shapes in the world (the ground plane of rc_world_def is not one).
RC_API int32_t rc_world_get_shape_count(rc_world_id world, int32_t* out_count);
/// Moves a shape (not a plane: RC_ERR_UNSUPPORTED) to a position and unit rotation. A kinematic
/// shape also takes the velocities (Nullable: linear_velocity in m/s, angular_velocity in rad/s
/// about world axes through its centre; NULL = zero) it moves with through the next step: pass
/// the engine's own so contacts push with them. A static shape is placed (teleported); it has
/// no velocity (a non-NULL velocity: RC_ERR_WRONG_STATE).
RC_API int32_t rc_shape_set_transform(rc_world_id world, rc_shape_id shape, const float position[3],
                                      const float rotation[4], const float* linear_velocity,
                                      const float* angular_velocity);
/// The shape's current position and rotation (a plane: its def's position and rotation).
RC_API int32_t rc_shape_get_transform(rc_world_id world, rc_shape_id shape, rc_transform* out_transform);

/// What a ray hit. A shape: shape set, character null, body -1. A character's body: character
/// and body set, shape null. The ground plane of rc_world_def: both null, body -1.
typedef struct rc_ray_hit {
    float position[3];         ///< the hit point
    float normal[3];           ///< the surface normal there, facing the ray (unit)
    float distance;            ///< from the origin along the (normalised) direction (m)
    rc_shape_id shape;
    rc_character_id character;
    int32_t body;              ///< RC_BODY_* or -1
} rc_ray_hit;

/// Casts a ray from origin along direction (nonzero; normalised) up to max_distance (in
/// (0, 1e6]) and reports the nearest hit: shapes whose layer & layer_mask is nonzero, the ground
/// plane when layer_mask has RC_LAYER_DEFAULT, and the characters' bodies when layer_mask has
/// RC_LAYER_CHARACTERS (e.g. 0xFFFFFFFF: everything; 0x7FFFFFFF: everything but characters).
/// *out_hit_found is 1 and *out_hit filled on a hit, else 0 (and *out_hit zeroed, body -1).
RC_API int32_t rc_world_raycast(rc_world_id world, const float origin[3], const float direction[3],
                                float max_distance, uint32_t layer_mask, rc_ray_hit* out_hit,
                                int32_t* out_hit_found);

/// A contact of a character's body with a shape or another character's body during the last
/// rc_world_step whose impulse exceeded rc_world_def.contact_event_impulse: one event per pair of
/// bodies (or body and shape) per step, the impulses of all its contacts and substeps summed.
typedef struct rc_contact_event {
    rc_character_id character;       ///< the character whose body was hit
    int32_t body;                    ///< its body (RC_BODY_*)
    rc_shape_id other_shape;         ///< the shape, or null
    rc_character_id other_character; ///< the other character, or null
    int32_t other_body;              ///< the other character's body, or -1
    float position[3];               ///< the contact point of the strongest contact
    float normal[3];                 ///< its normal, pointing toward the character's body
    float impulse;                   ///< normal impulse over the step (N*s)
} rc_contact_event;

/// The contact events of the last rc_world_step (none when the threshold is 0). *out_count gets
/// the number of events; RC_ERR_BUFFER_TOO_SMALL (nothing written) when capacity is less (a size
/// query: capacity 0, out_events Nullable then). The world keeps at most 1024 per step.
RC_API int32_t rc_world_get_contact_events(rc_world_id world, rc_contact_event* out_events,
                                           int32_t capacity, int32_t* out_count);

/* ---------------------------------------------------------------------------------------------
 * Character definition and parameters
 * ------------------------------------------------------------------------------------------- */

/// Segment dimensions of the humanoid (m). A zero field is derived from the character's height
/// by the proportions of the built-in model (see README); rc_motion_fit_proportions() fills this
/// from an animation skeleton.
typedef struct rc_proportions {
    float pelvis_height;   ///< hip joints' height above the ground in the bind pose
    float hip_width;       ///< distance between the hip joints
    float thigh;           ///< hip to knee
    float shin;            ///< knee to ankle
    float ankle_height;    ///< ankle joint above the sole
    float foot_length;     ///< heel to toe
    float foot_width;
    float heel;            ///< ankle to the back of the heel (horizontal)
    float abdomen;         ///< waist joint (top of pelvis) to back joint
    float chest;           ///< back joint to neck joint
    float neck_head;       ///< neck joint to the top of the head
    float shoulder_width;  ///< distance between the shoulder joints
    float shoulder_drop;   ///< shoulder joints below the neck joint
    float upper_arm;       ///< shoulder to elbow
    float forearm;         ///< elbow to the tip of the hand
    float pelvis_depth;    ///< the pelvis's above-hip height (hip joint to waist joint)
} rc_proportions;

/// Controller parameters; every coefficient of METHOD.md sections 3.2 and 4 lives here.
typedef struct rc_params {
    uint32_t struct_size;               ///< sizeof(rc_params)
    float kp[RC_JOINT_COUNT];           ///< eq. 2 stiffness per joint (N*m/rad), scaled by
                                        ///  (mass/70)*(height/1.75)^2 at creation
    float kv[RC_JOINT_COUNT];           ///< eq. 2 damping per joint (N*m*s/rad), same scaling
    float max_torque[RC_JOINT_COUNT];   ///< cap per joint and axis (N*m), same scaling
    float fall_tilt;                    ///< tilt of pelvis-to-head from vertical that ends in
                                        ///  FALLEN (rad); default 1.0 (57 deg)
    float fallen_gain_scale;            ///< joint gains while FALLEN, fraction of kp/kv; default
                                        ///  0.05 (a limp ragdoll with a little tone)
    /* section 4: stepping (used by the reaction controller) */
    float c_f;                          ///< eq. 3 force coefficient (m/N); default 0.0004
    float c_v;                          ///< eq. 3/4 velocity coefficient (s); default 0.3
    float c_d;                          ///< eq. 4 direction coefficient (m); default 0.1
    float phi_max;                      ///< eq. 5 largest corrected target angle (rad); 0.35
    float tau_max;                      ///< eq. 5 largest root yaw torque (N*m); default 120
    float lift_time;                    ///< 4.3 longest lift phase (s); default 0.1
    float lift_hip;                     ///< 4.3 lifted hip flexion (rad, positive); default 0.6
    float lift_knee;                    ///< 4.3 lifted knee flexion (rad); default 1.0
    float place_time;                   ///< 4.4 longest place phase (s); default 0.35
    float foot_force_rate;              ///< 4.4 growth of the foot guide force (N/s); 1000
    float foot_force_max;               ///< 4.4 cap of the foot guide force (N); default 80
    float head_force_gain;              ///< 4.4 head-upright force per metre off axis (N/m); 300
    float head_force_max;               ///< 4.4 cap of the head-upright force (N); default 150
    float pin_force_max;                ///< 4.4 cap of the planted foot's pin force (N); 1200
    float balanced_speed;               ///< 4.2 COM speed (relative to the kinematic motion) below
                                        ///  which the next step is the recovery step onto the
                                        ///  kinematic motion's foot (m/s); default 0.4
    float blend_time;                   ///< hand-back blend to the kinematic motion (s); 0.5;
                                        ///  it runs on (at most 1 s more) while the animation's
                                        ///  own legs touch, until they part
    int32_t max_steps;                  ///< steps after a push (a new push starts the count
                                        ///  again) before giving up and falling; default 12
    int32_t placement;                  ///< RC_PLACEMENT_*; default RC_PLACEMENT_PAPER
    float capture_margin;               ///< capture-point placement margin (m); default 0.05
    float handback_speed;               ///< COM speed (relative to the kinematic motion) below which,
                                        ///  feet planted, control blends back (m/s); default 0.08
    float step_delay;                   ///< shortest time from a force to the first lift (s): a
                                        ///  person's reaction time; default 0.1
    float leg_clearance;                ///< gap kept between the left and right legs' shapes
                                        ///  while reacting (m): the targets of a leg in the air
                                        ///  turn away (hip, knee) when the legs come closer;
                                        ///  blending keeps them 3 mm apart; 0 turns both off;
                                        ///  default 0.02
    /* appended in 0.2 */
    int32_t ground_feet;                ///< 1: the animation's planted feet are stood on the ground
                                        ///  in KINEMATIC and BLENDING (the pose is shifted up or
                                        ///  down by up to 10% of the height, moving at most 0.5 m/s;
                                        ///  errors under 5 mm are left), so an animation whose feet
                                        ///  float or sink starts the physics without a drop or a pop;
                                        ///  0: the KINEMATIC output is exactly the target; default 1
    int32_t foot_locks;                 ///< 1: a foot on the ground at the hand-back stays where it
                                        ///  stands (leg IK on the output pose) while the animation
                                        ///  has it planted; feet that differ from the animation's
                                        ///  catch up through the air; default 1
    float absorb_limit;                 ///< a push on a moving animation (a walk, a run) that moves
                                        ///  the capture point at most this far (m, for a 1.75 m body)
                                        ///  is absorbed by the animation's own gait: the body sways
                                        ///  (a damped offset and lean driven by the push) and steps
                                        ///  on with its feet locked, no physics; a bigger one starts
                                        ///  the physics (REACTING). Above the walk-run transition
                                        ///  (a Froude number v^2 / (g L) of 0.5, L the leg's
                                        ///  length: about 2.1 m/s for 1.75 m) it grows in
                                        ///  proportion to the gait's speed v (x 1.4 at 3 m/s): a
                                        ///  run's strides take in more. v is the animation COM's
                                        ///  horizontal speed, the least over its last three frames
                                        ///  (a jump of the clip is not a gait). In [0, 1]; 0 never
                                        ///  absorbs; default 0.10 (about 22 N*s on a 70 kg body)
    /* appended in 0.3 */
    int32_t torque_only;                ///< 1: no external helper force at all, only joint torques
                                        ///  and contacts: the head-upright force and the foot guide
                                        ///  are made by the joint torques of the leg chain (a
                                        ///  virtual force, reacted by the feet on the ground), the
                                        ///  root yaw torque acts between the pelvis and the stance
                                        ///  foot, and no pin holds the planted feet (their friction
                                        ///  does); 0: the paper's helpers (rc_assist); default 0
    int32_t protective_arms;            ///< 1: once a fall is certain the arms reach toward where the
                                        ///  body will land (down and along the fall, elbows a
                                        ///  little bent; 80% of their gains), the neck holds the
                                        ///  head away from that side and the legs fold (30%); a
                                        ///  hand down, the elbows yield for 0.4 s; then, or once the
                                        ///  head is down (at most 1.5 s), limp; 0: limp at once
                                        ///  (as rc_character_activate(.., 1) always is); default 1
    int32_t upper_body_hits;            ///< 1: a push on the abdomen, chest, head or an arm that the
                                        ///  moving animation's gait absorbs (absorb_limit) is also
                                        ///  taken physically by the upper body for 0.6 s (its joints'
                                        ///  drives holding the animation, the pelvis and legs
                                        ///  going on with it), then blended back over 0.3 s:
                                        ///  RC_EVENT_HIT, rc_character_state_ext.hit_bodies; 0:
                                        ///  the gait's sway only; default 1
    int32_t stance_hip_balance;         ///< 1: while one foot stands and the other swings, the
                                        ///  stance hip takes the swing hip's reaction off the
                                        ///  pelvis (SIMBICON's stance-hip rule: its drive adds the
                                        ///  opposite of what the swing hip's drive applied to the
                                        ///  pelvis in the last substep, within its own torque cap),
                                        ///  so a swing does not pitch the trunk over the stance
                                        ///  leg; more walks and runs recover from random pushes,
                                        ///  at a cost in side pushes that fall (README, Limits);
                                        ///  0: the paper's drives only; default 0
} rc_params;

#define RC_PLACEMENT_PAPER 0         ///< eq. 3 and eq. 4
#define RC_PLACEMENT_CAPTURE_POINT 1 ///< COM + v*sqrt(h/g) plus a margin

/// Defaults of every parameter for a 70 kg, 1.75 m character (gains are scaled at creation).
RC_API rc_params rc_default_params(void);

typedef struct rc_character_def {
    uint32_t struct_size;       ///< sizeof(rc_character_def)
    float height;               ///< m, in [0.5, 3]; default 1.75
    float mass;                 ///< kg, in [5, 500]; default 70; split by segment fractions
    rc_proportions proportions; ///< zero fields are derived from height; default all zero
    float position[3];          ///< where the feet stand (x, ground y, z); default (0, 0, 0)
    float heading;              ///< rotation about +Y from facing +Z (rad); default 0
    float foot_friction;        ///< friction of the feet, >= 0; default 1.0 (combined by max)
    float body_friction;        ///< friction of the other bodies, >= 0; default 0.6
    int32_t self_collision;     ///< 1: non-adjacent bodies collide (legs, arms); default 1. The
                                ///  contacts between a character's left and right leg are
                                ///  frictionless (a swinging foot that meets the support leg
                                ///  slides off it)
    uint32_t user_data;         ///< any value; returned by rc_character_get_user_data
    rc_params params;           ///< controller parameters; default rc_default_params()
} rc_character_def;

RC_API rc_character_def rc_default_character_def(void);
/// The proportions the character def would resolve to (zero fields derived from height).
RC_API int32_t rc_resolve_proportions(const rc_character_def* def, rc_proportions* out);

/* ---------------------------------------------------------------------------------------------
 * Character
 * ------------------------------------------------------------------------------------------- */

#define RC_PHASE_KINEMATIC 0 ///< output pose = target pose; bodies follow it kinematically
#define RC_PHASE_REACTING 1  ///< physics: PD drives hold the pre-force posture, steps are taken
#define RC_PHASE_BLENDING 2  ///< balanced: blending from the simulated pose back to the target
#define RC_PHASE_FALLEN 3    ///< limp ragdoll
#define RC_PHASE_GETTING_UP 4 ///< physics: following a get-up motion from the ground to standing
                             ///  (rc_character_get_up); then BLENDING back to the target

#define RC_STEP_NONE 0  ///< not stepping (standing on both feet, or not reacting)
#define RC_STEP_LIFT 1  ///< 4.3: lifting the stepping foot
#define RC_STEP_PLACE 2 ///< 4.4: moving the foot to its target

/// Creates a character standing in its bind pose (KINEMATIC) at def->position.
RC_API int32_t rc_character_create(rc_world_id world, const rc_character_def* def,
                                   rc_character_id* out_character);
RC_API int32_t rc_character_destroy(rc_character_id character);
/// 1 if the handle names a live character, else 0.
RC_API int32_t rc_character_is_valid(rc_character_id character);
RC_API int32_t rc_character_get_world(rc_character_id character, rc_world_id* out_world);
RC_API int32_t rc_character_get_user_data(rc_character_id character, uint32_t* out_user_data);

/// Sets the kinematic (animation) pose the character follows: in KINEMATIC (stood on the ground,
/// and with the feet locked after a recovery, see rc_params.ground_feet and foot_locks), as the
/// target to return to while REACTING/BLENDING. Rotations need not be normalised (but nonzero).
RC_API int32_t rc_character_set_target_pose(rc_character_id character, const rc_pose* pose);
/// Sets the target pose of several characters in one call: poses[i] goes to characters[i].
RC_API int32_t rc_characters_set_target_poses(const rc_character_id* characters,
                                              const rc_pose* poses, int32_t count);
/// The output pose: the target in KINEMATIC, else the simulated (or blended) pose. Joint
/// rotations of the simulated pose are exactly representable by the joints' DOF.
RC_API int32_t rc_character_get_pose(rc_character_id character, rc_pose* out_pose);
/// Gets the output pose of several characters in one call.
RC_API int32_t rc_characters_get_poses(const rc_character_id* characters, rc_pose* out_poses,
                                       int32_t count);
/// World transforms of the bodies (collision shapes' frames), RC_BODY_COUNT of them. Size query:
/// pass capacity 0 (out_transforms Nullable then) to get the count in *out_count.
RC_API int32_t rc_character_get_body_transforms(rc_character_id character,
                                                rc_transform* out_transforms, int32_t capacity,
                                                int32_t* out_count);
/// Each body's collision shape, 3 floats per body in the body's own frame (m). The pelvis,
/// abdomen, chest, head and feet are boxes: the floats are the half extents along x, y, z. The
/// arms and legs (upper arms, forearms, thighs, shins) are capsules along the body's y axis:
/// {radius, half length, radius}, where the half length runs from the centre to the tip of a
/// cap (the cylinder between the caps is 2 * (half length - radius) long). capacity counts
/// bodies (the buffer holds 3 * capacity floats). Same size query as above.
RC_API int32_t rc_character_get_body_sizes(rc_character_id character, float* out_half_extents,
                                           int32_t capacity, int32_t* out_count);
/// Each body's mass (kg). Same size query as above.
RC_API int32_t rc_character_get_body_masses(rc_character_id character, float* out_masses,
                                            int32_t capacity, int32_t* out_count);

#define RC_SPACE_WORLD 0 ///< the point is in world coordinates
#define RC_SPACE_LOCAL 1 ///< the point is in the body's frame (its centre is the origin)

/// Applies a constant force (N, world frame) to a body at a point for duration seconds of
/// simulated time (>= one substep; in (0, 60]). Nullable: point (NULL = the body's centre of
/// mass). A KINEMATIC character switches to physics. Forces add up.
RC_API int32_t rc_character_apply_force(rc_character_id character, int32_t body,
                                        const float force[3], const float* point,
                                        int32_t point_space, float duration);
/// Applies an impulse (N*s, world frame) at a point in the next substep. Nullable: point.
RC_API int32_t rc_character_apply_impulse(rc_character_id character, int32_t body,
                                          const float impulse[3], const float* point,
                                          int32_t point_space);
/// Puts the character back into KINEMATIC at its target pose, velocities zero, forces cleared.
RC_API int32_t rc_character_reset(rc_character_id character);
/// Switches to physics now (REACTING) without a force, e.g. to let a character go limp with
/// go_limp = 1 (FALLEN), or to start reacting with go_limp = 0. The bodies start with the
/// animation's velocities, and with go_limp = 0 the joint drives carry the animation's joint
/// rates into the first frame (fading out over 1/60 s) before they hold the pose.
RC_API int32_t rc_character_activate(rc_character_id character, int32_t go_limp);
/// Gets a FALLEN character up (GETTING_UP), from wherever and however it lies, best once it is at
/// rest (RC_EVENT_AT_REST says face up or down, for choosing a clip). poses (count of them,
/// frame_time s apart; count in [2, 4096], frame_time in [0.001, 1]) is a get-up animation
/// retargeted to this ragdoll (rc_motion_get_poses, or the engine's own sampling), lying at its
/// first pose and standing at its last: it is aligned to the body (its first pose's heading from
/// the pelvis to the head turned onto the body's, its pelvis over the body's pelvis, its y = 0 on
/// the ground there) and blended in from the body over 0.4 s at most. NULL poses (count 0): the
/// built-in get-up (rolls onto its front if needed, pushes up onto hands and knees, rocks back
/// into a crouch, stands; about 2.5-3.5 s). The motion is followed physically: the joints' drives
/// at full gain with gravity and contacts, and a force and torque on the trunk pulling it along
/// the motion's root path (an external helper; rc_character_state_ext.get_up_force). Standing
/// still at the end it is handed back (RC_EVENT_RECOVERED, BLENDING, then KINEMATIC with the new
/// alignment, as after a recovery). A push while it is on its feet starts a reaction
/// (REACTING); earlier, or if the body cannot follow the motion, it falls again (RC_EVENT_FELL).
/// The poses are copied. RC_ERR_WRONG_STATE unless FALLEN (or frozen by level of detail 0).
RC_API int32_t rc_character_get_up(rc_character_id character, const rc_pose* poses, int32_t count,
                                   float frame_time);
/// Level of detail, for crowds. 1 (the default) simulates the character every substep. k in
/// [2, 8] simulates it every k-th substep with a k times longer step: about k times cheaper, and
/// coarser (README: the recovery rates measured at those steps). 0 freezes it: not simulated at
/// all (no controller, no step), its bodies stay where they are, target poses are kept for when
/// it is unfrozen, and forces, impulses and rc_character_activate are refused
/// (RC_ERR_WRONG_STATE). In the substeps a character sits out (frozen, or between its coarse
/// steps) other bodies meet its bodies as static geometry, and a hit on a KINEMATIC one starts
/// its reaction at its next step. A KINEMATIC character that nothing moving comes near is not
/// simulated whatever its level (it costs next to nothing).
RC_API int32_t rc_character_set_lod(rc_character_id character, int32_t lod);
RC_API int32_t rc_character_get_lod(rc_character_id character, int32_t* out_lod);

/// The re-alignment of the kinematic motion: after a recovery the character hands back to its
/// animation re-aligned around the planted foot, and the output (and the kinematic bodies) are
/// the target pose moved by this transform (a translation and a turn about +Y). Identity until
/// the first recovery.
RC_API int32_t rc_character_get_alignment(rc_character_id character, rc_transform* out_alignment);
/// Sets the re-alignment, e.g. identity once the engine has moved its own root to where the
/// character stands (state.root_offset) and feeds target poses from there. Only the rotation's
/// heading (about +Y) is used; position in metres, |x|, |y|, |z| <= 1e5.
RC_API int32_t rc_character_set_alignment(rc_character_id character, const rc_transform* alignment);

RC_API int32_t rc_character_get_params(rc_character_id character, rc_params* out_params);
/// Replaces the character's parameters at run time (validated; gains unscaled as in the def).
RC_API int32_t rc_character_set_params(rc_character_id character, const rc_params* params);

/// Helper forces the controller applied in the last substep (all world frame). With
/// rc_params.torque_only these are the virtual forces its joint torques made (and the yaw torque
/// the one between the pelvis and the stance feet): nothing acts from outside the body.
typedef struct rc_assist {
    float head_force[3];  ///< 4.4 head-upright force (N)
    float foot_force[3];  ///< 4.4 swing-foot guide force (N)
    float pin_force[3];   ///< 4.4 planted-foot pin force (N)
    float yaw_torque;     ///< eq. 5 root torque about +Y (N*m)
    float peak_head;      ///< largest |head_force| since the reaction began (N)
    float peak_foot;      ///< largest |foot_force| since the reaction began (N)
    float peak_pin;       ///< largest |pin_force| since the reaction began (N)
    float peak_yaw;       ///< largest |yaw_torque| since the reaction began (N*m)
} rc_assist;

/// The reaction state, every substep (METHOD.md section 4).
typedef struct rc_character_state {
    int32_t phase;            ///< RC_PHASE_*
    int32_t step_phase;       ///< RC_STEP_*
    int32_t stepping_leg;     ///< RC_LEFT, RC_RIGHT, or -1 when not stepping
    int32_t step_count;       ///< steps planted since the reaction began
    float com[3];             ///< centre of mass (m)
    float com_velocity[3];    ///< m/s
    float foot_target[3];     ///< current target of the stepping foot (on the ground)
    float tilt;               ///< pelvis-to-head line from vertical (rad)
    float heading;            ///< facing direction about +Y (rad, 0 = +Z)
    float phase_time;         ///< time in the current phase (s)
    int32_t foot_contact[2];  ///< 1 if the foot touches the ground
    uint32_t ground_contacts; ///< bit i set: body i touches the ground
    rc_assist assist;
    float root_offset[3];     ///< where the character moved: root position minus the target's
    float root_yaw_offset;    ///< heading minus the target's heading (rad)
    float assist_impulse[4];  ///< since the reaction began: |head|, |foot|, |pin| force impulses
                              ///  (N*s) and |yaw torque| impulse (N*m*s)
    int32_t legs_touching;    ///< 1 if a left-leg body touched a right-leg body in the last substep
    float last_step_length;   ///< horizontal lift-to-plant distance of the last planted step (m)
} rc_character_state;

RC_API int32_t rc_character_get_state(rc_character_id character,
                                      rc_character_state* out_state);

/// The state's fields added since 0.1 (rc_character_state keeps its 0.1 size: the library writes
/// it into the caller's memory). Set struct_size to sizeof(rc_character_state_ext) (a caller
/// built against an older header passes its smaller size) and the library writes that many
/// bytes: fields appended later are never written past it.
typedef struct rc_character_state_ext {
    uint32_t struct_size;     ///< sizeof(rc_character_state_ext), set by the caller
    int32_t absorbing;        ///< 1 while a push absorbed by the gait sways the body (KINEMATIC or
                              ///  BLENDING; see rc_params.absorb_limit)
    float sway_offset[3];     ///< that sway: the animation's horizontal offset (m)
    float foot_load[2];       ///< normal contact force on each foot in the last substep, measured
                              ///  by the solver (N; 0 while KINEMATIC or BLENDING)
    float helper_momentum[3]; ///< since the reaction began: the linear impulse the external helpers
                              ///  (head-upright force, foot pins) added to the body (N*s, world;
                              ///  the foot guide is internal: it pulls the pelvis back; 0 with
                              ///  rc_params.torque_only)
    float helper_yaw_momentum; ///< since the reaction began: the root yaw torque's angular impulse
                              ///  about +Y (N*m*s; 0 with torque_only, where it is internal)
    float pin_friction_ratio; ///< since the reaction began: the largest ratio of a foot's pin force
                              ///  to mu times that foot's measured normal force in the same
                              ///  substep (0: no pin acted; capped at 1000 for a foot with no load)
    int32_t lying;            ///< FALLEN and at rest: RC_LYING_* (every body slower than 0.15 m/s
                              ///  and 1 rad/s for 0.5 s); RC_LYING_NONE otherwise
    float lying_heading;      ///< at rest: the direction from the pelvis to the head on the ground
                              ///  (rad about +Y, 0 = +Z), for aligning a get-up; 0 otherwise
    float get_up_progress;    ///< GETTING_UP: how far along the get-up motion (0..1); 0 otherwise
    float get_up_force;       ///< since the get-up began: the largest force the trunk's pull (an
                              ///  external helper) applied, over the body weight; 0 before any
    uint32_t hit_bodies;      ///< the bodies simulated for an upper-body hit (bit per RC_BODY_*:
                              ///  abdomen, chest, head, arms) while the rest follows the
                              ///  animation; 0 otherwise (rc_params.upper_body_hits)
} rc_character_state_ext;

/// Fills out_ext (its struct_size bytes; struct_size in [8, sizeof(rc_character_state_ext)]).
RC_API int32_t rc_character_get_state_ext(rc_character_id character, rc_character_state_ext* out_ext);

#define RC_EVENT_REACT 1     ///< physics took over (a force, an impulse, or activate)
#define RC_EVENT_LIFT 2      ///< a foot starts a step (value: leg; position: the foot)
#define RC_EVENT_PLANT 3     ///< a stepping foot was planted (value: leg; position: the foot)
#define RC_EVENT_RECOVERED 4 ///< balance regained; blending back to the kinematic motion
                             ///  (position: the COM)
#define RC_EVENT_KINEMATIC 5 ///< back under kinematic control (position: the alignment's x, its
                             ///  heading in radians, and its z; see rc_character_get_alignment)
#define RC_EVENT_FELL 6      ///< went ragdoll
#define RC_EVENT_RESET 7     ///< reset (by the caller, or after non-finite state: value 1)
#define RC_EVENT_ABSORBED 8  ///< a push on a moving animation was absorbed by its gait (value 1,
                             ///  position: the COM), or the sway it caused has settled (value 0)
#define RC_EVENT_AT_REST 9   ///< a fallen ragdoll has come to rest (value: RC_LYING_*; position:
                             ///  the pelvis), or has been moved off its rest again (value 0)
#define RC_EVENT_GET_UP 10   ///< a get-up began (value: 0 the built-in motion, 1 a clip; position:
                             ///  the pelvis); it ends with RECOVERED and KINEMATIC, or FELL
#define RC_EVENT_HIT 11      ///< the upper body takes a push physically over the walking legs
                             ///  (value: the body hit; position: that body; see
                             ///  rc_params.upper_body_hits); the phase stays KINEMATIC

#define RC_LYING_NONE 0      ///< not fallen, or not at rest
#define RC_LYING_FACE_UP 1   ///< at rest on its back
#define RC_LYING_FACE_DOWN 2 ///< at rest on its front
#define RC_LYING_SIDE 3      ///< at rest on its side (the chest's left-right axis nearer the
                             ///  vertical than its forward axis)

typedef struct rc_event {
    int32_t type;   ///< RC_EVENT_*
    int32_t value;  ///< type-specific (see above), else 0
    double time;    ///< world time of the event (s)
    float position[3]; ///< where: the planted foot, the COM, ...
    float pad_;     ///< reserved (0)
} rc_event;

/// Takes queued events (oldest first) into the caller's buffer and removes them from the queue;
/// *out_count receives how many were written. The queue keeps the newest 256.
RC_API int32_t rc_character_poll_events(rc_character_id character, rc_event* out_events,
                                        int32_t capacity, int32_t* out_count);

/* ---------------------------------------------------------------------------------------------
 * ABI layout checks for bindings: sizeof and offsetof of public structs, by name.
 * ------------------------------------------------------------------------------------------- */

/// sizeof the named public struct ("rc_pose", "rc_world_def", ...), or -1 if unknown.
RC_API int32_t rc_struct_size(const char* struct_name);
/// offsetof a field ("rc_pose", "foot_contact"), or -1 if unknown.
RC_API int32_t rc_struct_offset(const char* struct_name, const char* field_name);

#ifdef __cplusplus
}
#endif

/* Motion: BVH in and out, clip sampling, foot contacts, retargeting onto the ragdoll. */
#include "react_c_motion.h"

#endif /* REACT_C_H */
