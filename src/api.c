/* The public C ABI: validation of every argument, handles, result codes. Nothing here trusts
 * its input; everything below it may. */
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "character/character.h"
#include "core/error.h"
#include "core/handles.h"
#include "math/pose_math.h"
#include "reaction/controller.h"
#include "reaction/hit.h"
#include "world/world.h"

#ifndef RC_ODE_VERSION_TEXT
#define RC_ODE_VERSION_TEXT "unknown"
#endif
#ifndef RC_ODE_PRECISION_TEXT
#define RC_ODE_PRECISION_TEXT "unknown"
#endif
#ifndef RC_BUILD_TYPE_TEXT
#define RC_BUILD_TYPE_TEXT "unknown"
#endif

#define STR2(x) #x
#define STR(x) STR2(x)

static rc_slot g_world_slot_storage[RC_MAX_WORLDS];
static rc_slot g_character_slot_storage[RC_MAX_CHARACTERS];
static rc_slot_table g_worlds = {g_world_slot_storage, RC_MAX_WORLDS, 0};
static rc_slot_table g_characters = {g_character_slot_storage, RC_MAX_CHARACTERS, 0};
static rc_slot g_shape_slot_storage[RC_MAX_SHAPES];
static rc_slot_table g_shapes = {g_shape_slot_storage, RC_MAX_SHAPES, 0};

/* ------------------------------------------------------------------------------------------ */
/* version                                                                                     */

RC_API uint32_t rc_version(void) { return (uint32_t)RC_VERSION; }

RC_API const char* rc_version_string(void)
{
    return STR(RC_VERSION_MAJOR) "." STR(RC_VERSION_MINOR) "." STR(RC_VERSION_PATCH);
}

RC_API const char* rc_build_info(void)
{
    return "react_c " STR(RC_VERSION_MAJOR) "." STR(RC_VERSION_MINOR) "." STR(RC_VERSION_PATCH)
           "; ODE " RC_ODE_VERSION_TEXT " (" RC_ODE_PRECISION_TEXT " precision, static)"
           "; build " RC_BUILD_TYPE_TEXT
#if defined(__clang__)
           "; clang " __clang_version__
#elif defined(__GNUC__)
           "; gcc " __VERSION__
#endif
        ;
}

/* ------------------------------------------------------------------------------------------ */
/* checks                                                                                      */

#define REQUIRE_PTR(p)                                                                              \
    do {                                                                                            \
        if (!(p)) return rc_fail(RC_ERR_NULL_ARGUMENT, "%s: argument '%s' is NULL", __func__, #p); \
    } while (0)

static int32_t check_finite_n(const char* fn, const char* what, const float* v, int n)
{
    for (int i = 0; i < n; ++i)
        if (!rc_finitef(v[i])) return rc_fail(RC_ERR_NOT_FINITE, "%s: %s[%d] is not finite", fn, what, i);
    return RC_OK;
}

static int32_t check_range(const char* fn, const char* what, float v, float lo, float hi)
{
    if (!rc_finitef(v)) return rc_fail(RC_ERR_NOT_FINITE, "%s: %s is not finite", fn, what);
    if (v < lo || v > hi)
        return rc_fail(RC_ERR_INVALID_ARGUMENT, "%s: %s = %g is not in [%g, %g]", fn, what, (double)v, (double)lo,
                       (double)hi);
    return RC_OK;
}

#define TRY(x)                          \
    do {                                \
        int32_t rc_try_ = (x);          \
        if (rc_try_ != RC_OK) return rc_try_; \
    } while (0)

static rc_world* get_world(rc_world_id id, const char* fn)
{
    rc_world* w = rc_slot_get(&g_worlds, id.index1, id.generation);
    if (!w) rc_fail(RC_ERR_INVALID_HANDLE, "%s: world {%d, %u} is null, destroyed or stale", fn, (int)id.index1,
                    (unsigned)id.generation);
    return w;
}

rc_world* rc_world_lookup(rc_world_id id) { return rc_slot_get(&g_worlds, id.index1, id.generation); }
rc_character* rc_character_lookup(rc_character_id id) { return rc_slot_get(&g_characters, id.index1, id.generation); }

static rc_character* get_character(rc_character_id id, const char* fn)
{
    rc_character* c = rc_slot_get(&g_characters, id.index1, id.generation);
    if (!c) rc_fail(RC_ERR_INVALID_HANDLE, "%s: character {%d, %u} is null, destroyed or stale", fn,
                    (int)id.index1, (unsigned)id.generation);
    return c;
}

#define WORLD_OR_FAIL(var, id)                             \
    rc_world* var = get_world((id), __func__);             \
    if (!var) return RC_ERR_INVALID_HANDLE
#define CHARACTER_OR_FAIL(var, id)                         \
    rc_character* var = get_character((id), __func__);     \
    if (!var) return RC_ERR_INVALID_HANDLE
/* ...and its bodies and state up to date (an idle character's last step caught up) */
#define CHARACTER_LIVE_OR_FAIL(var, id)                    \
    CHARACTER_OR_FAIL(var, id);                            \
    rc_world_catch_up(var)

/* ------------------------------------------------------------------------------------------ */
/* skeleton description                                                                        */

RC_API int32_t rc_body_parent(int32_t body) { return (body >= 0 && body < RC_BODY_COUNT) ? rc_body_parents[body] : -1; }

RC_API const char* rc_body_name(int32_t body) { return (body >= 0 && body < RC_BODY_COUNT) ? rc_body_names[body] : ""; }

RC_API const char* rc_joint_name(int32_t joint)
{
    return (joint >= 0 && joint < RC_JOINT_COUNT) ? rc_joint_names[joint] : "";
}

RC_API const char* rc_phase_name(int32_t phase)
{
    switch (phase) {
    case RC_PHASE_KINEMATIC: return "KINEMATIC";
    case RC_PHASE_REACTING: return "REACTING";
    case RC_PHASE_BLENDING: return "BLENDING";
    case RC_PHASE_FALLEN: return "FALLEN";
    case RC_PHASE_GETTING_UP: return "GETTING_UP";
    default: return "";
    }
}

RC_API const char* rc_event_name(int32_t type)
{
    switch (type) {
    case RC_EVENT_REACT: return "REACT";
    case RC_EVENT_LIFT: return "LIFT";
    case RC_EVENT_PLANT: return "PLANT";
    case RC_EVENT_RECOVERED: return "RECOVERED";
    case RC_EVENT_KINEMATIC: return "KINEMATIC";
    case RC_EVENT_FELL: return "FELL";
    case RC_EVENT_RESET: return "RESET";
    case RC_EVENT_ABSORBED: return "ABSORBED";
    case RC_EVENT_AT_REST: return "AT_REST";
    case RC_EVENT_GET_UP: return "GET_UP";
    case RC_EVENT_HIT: return "HIT";
    default: return "";
    }
}

RC_API int32_t rc_body_from_name(const char* name, int32_t* out_body)
{
    REQUIRE_PTR(name);
    REQUIRE_PTR(out_body);
    for (int i = 0; i < RC_BODY_COUNT; ++i)
        if (strcmp(name, rc_body_names[i]) == 0) return *out_body = i, rc_ok();
    static const struct { const char* alias; int32_t body; } aliases[] = {
        {"belly", RC_BODY_ABDOMEN},          {"left_shoulder", RC_BODY_L_UPPER_ARM},
        {"right_shoulder", RC_BODY_R_UPPER_ARM}, {"left_hand", RC_BODY_L_FOREARM},
        {"right_hand", RC_BODY_R_FOREARM}};
    for (size_t i = 0; i < sizeof aliases / sizeof aliases[0]; ++i)
        if (strcmp(name, aliases[i].alias) == 0) return *out_body = aliases[i].body, rc_ok();
    return rc_fail(RC_ERR_UNKNOWN_NAME, "rc_body_from_name: no body or alias named '%.64s'", name);
}

RC_API int32_t rc_joint_dof(int32_t joint)
{
    if (joint < 0 || joint >= RC_JOINT_COUNT) return 0;
    int32_t dof;
    float lo[2], hi[2];
    rc_humanoid_joint_limits(joint, &dof, lo, hi);
    return dof;
}

RC_API int32_t rc_joint_limits(int32_t joint, float out_limits[4])
{
    REQUIRE_PTR(out_limits);
    if (joint < 0 || joint >= RC_JOINT_COUNT)
        return rc_fail(RC_ERR_INVALID_ARGUMENT, "rc_joint_limits: joint %d is not in [0, %d)", (int)joint, RC_JOINT_COUNT);
    int32_t dof;
    float lo[2], hi[2];
    rc_humanoid_joint_limits(joint, &dof, lo, hi);
    out_limits[0] = lo[0], out_limits[1] = hi[0];
    out_limits[2] = dof == 2 ? lo[1] : 0.0f, out_limits[3] = dof == 2 ? hi[1] : 0.0f;
    return rc_ok();
}

static void bind_pose_for(const rc_humanoid_desc* d, rc_pose* out)
{
    memset(out, 0, sizeof *out);
    memcpy(out->root_position, d->bodies[RC_BODY_PELVIS].center, sizeof out->root_position);
    out->root_rotation[3] = 1.0f;
    for (int j = 0; j < RC_JOINT_COUNT; ++j) out->joint_rotations[j][3] = 1.0f;
    out->foot_contact[0] = out->foot_contact[1] = RC_CONTACT_ON;
}

RC_API int32_t rc_bind_pose(float height, rc_pose* out_pose)
{
    REQUIRE_PTR(out_pose);
    TRY(check_range(__func__, "height", height, 0.5f, 3.0f));
    rc_proportions p;
    rc_humanoid_desc d;
    rc_humanoid_resolve_proportions(height, NULL, &p);
    rc_humanoid_build(height, 70.0f, &p, &d);
    bind_pose_for(&d, out_pose);
    return rc_ok();
}

/* ------------------------------------------------------------------------------------------ */
/* defs                                                                                        */

RC_API rc_world_def rc_default_world_def(void)
{
    rc_world_def d;
    memset(&d, 0, sizeof d);
    d.struct_size = (uint32_t)sizeof d;
    d.gravity[1] = -9.81f;
    d.ground_enabled = 1;
    d.ground_height = 0.0f;
    d.ground_friction = 1.0f;
    d.substep = 1.0f / 480.0f;
    d.max_substeps = 64;
    d.solver_iterations = 50;
    d.solver_sor = 1.3f;
    d.erp = 0.2f;
    d.cfm = 1e-5f;
    d.contact_erp = 0.2f;
    d.contact_cfm = 1e-4f;
    d.seed = 1;
    d.thread_count = 1;
    d.character_collide_mask = ~RC_LAYER_CHARACTERS;
    d.contact_event_impulse = 0.0f;
    return d;
}

RC_API rc_shape_def rc_default_shape_def(void)
{
    rc_shape_def d;
    memset(&d, 0, sizeof d);
    d.struct_size = (uint32_t)sizeof d;
    d.type = RC_SHAPE_BOX;
    d.rotation[3] = 1.0f;
    d.friction = 1.0f;
    d.layer = RC_LAYER_DEFAULT;
    d.collide_mask = 0xFFFFFFFFu;
    d.half_extents[0] = d.half_extents[1] = d.half_extents[2] = 0.5f;
    d.radius = 0.5f;
    d.half_height = 0.5f;
    d.normal[1] = 1.0f;
    d.cell_size_x = d.cell_size_z = 1.0f;
    return d;
}

RC_API rc_params rc_default_params(void)
{
    rc_params p;
    memset(&p, 0, sizeof p);
    p.struct_size = (uint32_t)sizeof p;
    /* eq. 2 gains for the 70 kg, 1.75 m reference: stiff enough to hold a standing posture under
     * gravity, damped near critically for the inertia each joint moves (README: parameters). */
    static const float kp[RC_JOINT_COUNT] = {800, 800, 150, 150, 60, 150, 60, 1000, 1000, 600, 1000, 1000, 600};
    static const float kv[RC_JOINT_COUNT] = {80, 80, 9, 12, 4, 12, 4, 60, 60, 60, 60, 60, 60};
    static const float tq[RC_JOINT_COUNT] = {300, 300, 50, 80, 50, 80, 50, 300, 300, 150, 300, 300, 150};
    memcpy(p.kp, kp, sizeof kp);
    memcpy(p.kv, kv, sizeof kv);
    memcpy(p.max_torque, tq, sizeof tq);
    p.fall_tilt = 1.0f;
    p.fallen_gain_scale = 0.05f;
    p.c_f = 0.0004f;
    p.c_v = 0.3f;
    p.c_d = 0.1f;
    p.phi_max = 0.35f;
    p.tau_max = 120.0f;
    p.lift_time = 0.1f;
    p.lift_hip = 0.6f;
    p.lift_knee = 1.0f;
    p.place_time = 0.35f;
    p.foot_force_rate = 1000.0f;
    p.foot_force_max = 80.0f;
    p.head_force_gain = 300.0f;
    p.head_force_max = 150.0f;
    p.pin_force_max = 1200.0f;
    p.balanced_speed = 0.4f;
    p.blend_time = 0.5f;
    p.max_steps = 12;
    p.placement = RC_PLACEMENT_PAPER;
    p.capture_margin = 0.05f;
    p.handback_speed = 0.08f;
    p.step_delay = 0.1f;
    p.leg_clearance = 0.02f;
    p.ground_feet = 1;
    p.foot_locks = 1;
    p.absorb_limit = 0.10f;
    p.protective_arms = 1;
    p.upper_body_hits = 1;
    p.stance_hip_balance = 0;
    return p;
}

RC_API rc_character_def rc_default_character_def(void)
{
    rc_character_def d;
    memset(&d, 0, sizeof d);
    d.struct_size = (uint32_t)sizeof d;
    d.height = 1.75f;
    d.mass = 70.0f;
    d.heading = 0.0f;
    d.foot_friction = 1.0f;
    d.body_friction = 0.6f;
    d.self_collision = 1;
    d.params = rc_default_params();
    return d;
}

/* Copies a caller's def of any known version into a full one: fields the caller's (older)
 * struct lacks keep their defaults. The smallest accepted size is the first field block. */
static int32_t take_def(const char* fn, const void* def, uint32_t min_size, uint32_t full_size, void* out)
{
    uint32_t size = *(const uint32_t*)def;
    if (size < min_size || size > full_size)
        return rc_fail(RC_ERR_BAD_DEF,
                       "%s: struct_size is %u, expected %u: get the struct from its rc_default_*() function", fn,
                       (unsigned)size, (unsigned)full_size);
    memcpy(out, def, size);
    *(uint32_t*)out = full_size;
    return RC_OK;
}

static int32_t check_params(const char* fn, const rc_params* p)
{
    for (int j = 0; j < RC_JOINT_COUNT; ++j) {
        char what[48];
        snprintf(what, sizeof what, "params.kp[%d]", j);
        TRY(check_range(fn, what, p->kp[j], 0.0f, 1e6f));
        snprintf(what, sizeof what, "params.kv[%d]", j);
        TRY(check_range(fn, what, p->kv[j], 0.0f, 1e5f));
        snprintf(what, sizeof what, "params.max_torque[%d]", j);
        TRY(check_range(fn, what, p->max_torque[j], 0.0f, 1e6f));
    }
    TRY(check_range(fn, "params.fall_tilt", p->fall_tilt, 0.05f, 3.1416f));
    TRY(check_range(fn, "params.fallen_gain_scale", p->fallen_gain_scale, 0.0f, 1.0f));
    TRY(check_range(fn, "params.c_f", p->c_f, 0.0f, 1.0f));
    TRY(check_range(fn, "params.c_v", p->c_v, 0.0f, 10.0f));
    TRY(check_range(fn, "params.c_d", p->c_d, 0.0f, 10.0f));
    TRY(check_range(fn, "params.phi_max", p->phi_max, 0.0f, 1.5708f));
    TRY(check_range(fn, "params.tau_max", p->tau_max, 0.0f, 1e5f));
    TRY(check_range(fn, "params.lift_time", p->lift_time, 0.0f, 5.0f));
    TRY(check_range(fn, "params.lift_hip", p->lift_hip, 0.0f, 1.5708f));
    TRY(check_range(fn, "params.lift_knee", p->lift_knee, 0.0f, 2.7925f));
    TRY(check_range(fn, "params.place_time", p->place_time, 0.01f, 10.0f));
    TRY(check_range(fn, "params.foot_force_rate", p->foot_force_rate, 0.0f, 1e6f));
    TRY(check_range(fn, "params.foot_force_max", p->foot_force_max, 0.0f, 1e5f));
    TRY(check_range(fn, "params.head_force_gain", p->head_force_gain, 0.0f, 1e6f));
    TRY(check_range(fn, "params.head_force_max", p->head_force_max, 0.0f, 1e5f));
    TRY(check_range(fn, "params.pin_force_max", p->pin_force_max, 0.0f, 1e5f));
    TRY(check_range(fn, "params.balanced_speed", p->balanced_speed, 0.0f, 10.0f));
    TRY(check_range(fn, "params.blend_time", p->blend_time, 0.0f, 10.0f));
    TRY(check_range(fn, "params.capture_margin", p->capture_margin, -1.0f, 1.0f));
    TRY(check_range(fn, "params.handback_speed", p->handback_speed, 0.0f, 10.0f));
    TRY(check_range(fn, "params.step_delay", p->step_delay, 0.0f, 2.0f));
    TRY(check_range(fn, "params.leg_clearance", p->leg_clearance, 0.0f, 0.2f));
    TRY(check_range(fn, "params.absorb_limit", p->absorb_limit, 0.0f, 1.0f));
    if (p->max_steps < 0 || p->max_steps > 1000)
        return rc_fail(RC_ERR_INVALID_ARGUMENT, "%s: params.max_steps = %d is not in [0, 1000]", fn, (int)p->max_steps);
    if (p->ground_feet != 0 && p->ground_feet != 1)
        return rc_fail(RC_ERR_INVALID_ARGUMENT, "%s: params.ground_feet = %d is not 0 or 1", fn, (int)p->ground_feet);
    if (p->foot_locks != 0 && p->foot_locks != 1)
        return rc_fail(RC_ERR_INVALID_ARGUMENT, "%s: params.foot_locks = %d is not 0 or 1", fn, (int)p->foot_locks);
    if (p->torque_only != 0 && p->torque_only != 1)
        return rc_fail(RC_ERR_INVALID_ARGUMENT, "%s: params.torque_only = %d is not 0 or 1", fn, (int)p->torque_only);
    if (p->protective_arms != 0 && p->protective_arms != 1)
        return rc_fail(RC_ERR_INVALID_ARGUMENT, "%s: params.protective_arms = %d is not 0 or 1", fn, (int)p->protective_arms);
    if (p->upper_body_hits != 0 && p->upper_body_hits != 1)
        return rc_fail(RC_ERR_INVALID_ARGUMENT, "%s: params.upper_body_hits = %d is not 0 or 1", fn, (int)p->upper_body_hits);
    if (p->stance_hip_balance != 0 && p->stance_hip_balance != 1)
        return rc_fail(RC_ERR_INVALID_ARGUMENT, "%s: params.stance_hip_balance = %d is not 0 or 1", fn, (int)p->stance_hip_balance);
    if (p->placement != RC_PLACEMENT_PAPER && p->placement != RC_PLACEMENT_CAPTURE_POINT)
        return rc_fail(RC_ERR_INVALID_ARGUMENT, "%s: params.placement = %d is not an RC_PLACEMENT_* value", fn,
                       (int)p->placement);
    return RC_OK;
}

#define PARAMS_MIN_SIZE ((uint32_t)offsetof(rc_params, c_f))

static int32_t take_params(const char* fn, const rc_params* in, rc_params* out)
{
    *out = rc_default_params();
    TRY(take_def(fn, in, PARAMS_MIN_SIZE, (uint32_t)sizeof(rc_params), out));
    return check_params(fn, out);
}

/* ------------------------------------------------------------------------------------------ */
/* world                                                                                       */

RC_API int32_t rc_world_create(const rc_world_def* def, rc_world_id* out_world)
{
    REQUIRE_PTR(out_world);
    out_world->index1 = 0, out_world->generation = 0;
    REQUIRE_PTR(def);
    rc_world_def d = rc_default_world_def();
    TRY(take_def(__func__, def, (uint32_t)offsetof(rc_world_def, character_collide_mask), (uint32_t)sizeof(rc_world_def), &d));
    TRY(check_finite_n(__func__, "def.gravity", d.gravity, 3));
    for (int k = 0; k < 3; ++k)
        if (fabsf(d.gravity[k]) > 1000.0f)
            return rc_fail(RC_ERR_INVALID_ARGUMENT, "%s: def.gravity[%d] = %g is beyond 1000 m/s^2", __func__, k,
                           (double)d.gravity[k]);
    if (d.ground_enabled != 0 && d.ground_enabled != 1)
        return rc_fail(RC_ERR_INVALID_ARGUMENT, "%s: def.ground_enabled must be 0 or 1", __func__);
    TRY(check_range(__func__, "def.ground_height", d.ground_height, -1e5f, 1e5f));
    TRY(check_range(__func__, "def.ground_friction", d.ground_friction, 0.0f, 100.0f));
    TRY(check_range(__func__, "def.substep", d.substep, 1.0f / 4000.0f, 1.0f / 30.0f));
    if (d.max_substeps < 1 || d.max_substeps > 10000)
        return rc_fail(RC_ERR_INVALID_ARGUMENT, "%s: def.max_substeps = %d is not in [1, 10000]", __func__, (int)d.max_substeps);
    if (d.solver_iterations < 1 || d.solver_iterations > 1000)
        return rc_fail(RC_ERR_INVALID_ARGUMENT, "%s: def.solver_iterations = %d is not in [1, 1000]", __func__,
                       (int)d.solver_iterations);
    TRY(check_range(__func__, "def.solver_sor", d.solver_sor, 1e-3f, 2.0f));
    TRY(check_range(__func__, "def.erp", d.erp, 0.0f, 1.0f));
    TRY(check_range(__func__, "def.cfm", d.cfm, 0.0f, 1.0f));
    TRY(check_range(__func__, "def.contact_erp", d.contact_erp, 0.0f, 1.0f));
    TRY(check_range(__func__, "def.contact_cfm", d.contact_cfm, 0.0f, 1.0f));
    TRY(check_range(__func__, "def.contact_event_impulse", d.contact_event_impulse, 0.0f, 1e5f));
    if (d.thread_count == 0) d.thread_count = 1;
    if (d.thread_count < 1 || d.thread_count > 64)
        return rc_fail(RC_ERR_INVALID_ARGUMENT, "%s: def.thread_count = %d is not in [1, 64]", __func__, (int)d.thread_count);
    if (!d.enqueue_task != !d.finish_task)
        return rc_fail(RC_ERR_INVALID_ARGUMENT, "%s: def.enqueue_task and def.finish_task go together (one is NULL)", __func__);

    rc_ode_init_once();
    rc_world* w = calloc(1, sizeof *w);
    if (!w) return rc_fail(RC_ERR_OUT_OF_MEMORY, "%s: no memory for a world", __func__);
    int32_t r = rc_world_build(w, &d);
    if (r != RC_OK) {
        rc_world_teardown(w);
        free(w);
        return r;
    }
    rc_global_lock();
    uint32_t gen = 0;
    int32_t index1 = rc_slot_alloc(&g_worlds, w, &gen);
    rc_global_unlock();
    if (!index1) {
        rc_world_teardown(w);
        free(w);
        return rc_fail(RC_ERR_CAPACITY, "%s: %d worlds are alive already", __func__, RC_MAX_WORLDS);
    }
    w->index1 = index1;
    w->generation = gen;
    out_world->index1 = index1, out_world->generation = gen;
    return rc_ok();
}

/* Calls that change what a world holds are refused while it steps (from a callback the step
 * runs), since the step is iterating over it. */
static int32_t refuse_while_stepping(const rc_world* w, const char* fn)
{
    if (w->stepping)
        return rc_fail(RC_ERR_WRONG_STATE, "%s: world {%d, %u} is being stepped (a call from inside its step?)", fn,
                       (int)w->index1, (unsigned)w->generation);
    return RC_OK;
}

RC_API int32_t rc_world_destroy(rc_world_id world)
{
    {
        WORLD_OR_FAIL(live, world);
        TRY(refuse_while_stepping(live, __func__));
    }
    rc_global_lock();
    rc_world* w = rc_slot_free(&g_worlds, world.index1, world.generation);
    if (w) {
        for (int32_t i = 0; i < w->character_count; ++i) {
            rc_character* c = w->characters[i];
            rc_slot_free(&g_characters, c->index1, c->generation);
        }
        for (int32_t i = 0; i < w->shape_count; ++i) rc_slot_free(&g_shapes, w->shapes[i]->index1, w->shapes[i]->generation);
    }
    rc_global_unlock();
    if (!w) return rc_fail(RC_ERR_INVALID_HANDLE, "%s: world {%d, %u} is null, destroyed or stale", __func__,
                           (int)world.index1, (unsigned)world.generation);
    rc_world_teardown(w); /* tears down and frees its characters */
    free(w);
    return rc_ok();
}

RC_API int32_t rc_world_is_valid(rc_world_id world) { return rc_slot_get(&g_worlds, world.index1, world.generation) != NULL; }

RC_API int32_t rc_world_step(rc_world_id world, float dt, int32_t* out_substeps)
{
    if (out_substeps) *out_substeps = 0;
    WORLD_OR_FAIL(w, world);
    TRY(check_range(__func__, "dt", dt, 0.0f, 10.0f));
    TRY(refuse_while_stepping(w, __func__));
    int32_t r = rc_world_advance(w, dt, out_substeps);
    return r == RC_OK ? rc_ok() : r;
}

RC_API int32_t rc_worlds_step(const rc_world_id* worlds, int32_t count, float dt, int32_t* out_failed_index)
{
    if (out_failed_index) *out_failed_index = -1;
    REQUIRE_PTR(worlds);
    if (count < 0) return rc_fail(RC_ERR_INVALID_ARGUMENT, "%s: count = %d is negative", __func__, (int)count);
    TRY(check_range(__func__, "dt", dt, 0.0f, 10.0f));
    for (int32_t i = 0; i < count; ++i) {
        int32_t r = rc_world_step(worlds[i], dt, NULL);
        if (r != RC_OK) {
            if (out_failed_index) *out_failed_index = i;
            return r;
        }
    }
    return rc_ok();
}

RC_API int32_t rc_world_get_time(rc_world_id world, double* out_time)
{
    REQUIRE_PTR(out_time);
    WORLD_OR_FAIL(w, world);
    *out_time = w->time;
    return rc_ok();
}

RC_API int32_t rc_world_set_gravity(rc_world_id world, const float gravity[3])
{
    REQUIRE_PTR(gravity);
    WORLD_OR_FAIL(w, world);
    TRY(check_finite_n(__func__, "gravity", gravity, 3));
    for (int k = 0; k < 3; ++k)
        if (fabsf(gravity[k]) > 1000.0f)
            return rc_fail(RC_ERR_INVALID_ARGUMENT, "%s: gravity[%d] = %g is beyond 1000 m/s^2", __func__, k, (double)gravity[k]);
    rc_world_set_gravity_internal(w, gravity);
    return rc_ok();
}

RC_API int32_t rc_world_get_character_count(rc_world_id world, int32_t* out_count)
{
    REQUIRE_PTR(out_count);
    WORLD_OR_FAIL(w, world);
    *out_count = w->character_count;
    return rc_ok();
}

/* ------------------------------------------------------------------------------------------ */
/* world geometry                                                                              */

static int32_t check_position(const char* fn, const char* what, const float p[3])
{
    TRY(check_finite_n(fn, what, p, 3));
    for (int k = 0; k < 3; ++k)
        if (fabsf(p[k]) > 1e5f) return rc_fail(RC_ERR_INVALID_ARGUMENT, "%s: %s[%d] = %g is beyond 1e5 m", fn, what, k, (double)p[k]);
    return RC_OK;
}

/* A unit quaternion (length within 1e-3 of 1), normalised into out. */
static int32_t check_unit_quat(const char* fn, const char* what, const float q[4], float out[4])
{
    TRY(check_finite_n(fn, what, q, 4));
    double len = sqrt((double)q[0] * q[0] + (double)q[1] * q[1] + (double)q[2] * q[2] + (double)q[3] * q[3]);
    if (fabs(len - 1.0) > 1e-3)
        return rc_fail(RC_ERR_INVALID_ARGUMENT, "%s: %s has length %g; a unit quaternion (x, y, z, w) is needed", fn, what, len);
    for (int k = 0; k < 4; ++k) out[k] = (float)(q[k] / len);
    return RC_OK;
}

static int32_t check_size(const char* fn, const char* what, float v, float hi)
{
    if (!rc_finitef(v)) return rc_fail(RC_ERR_NOT_FINITE, "%s: %s is not finite", fn, what);
    if (!(v > 0.0f) || v > hi)
        return rc_fail(RC_ERR_INVALID_ARGUMENT, "%s: %s = %g is not in (0, %g]", fn, what, (double)v, (double)hi);
    return RC_OK;
}

static int32_t check_shape_def(const char* fn, const rc_shape_def* in, rc_shape_def* d)
{
    *d = rc_default_shape_def();
    TRY(take_def(fn, in, (uint32_t)sizeof(rc_shape_def), (uint32_t)sizeof(rc_shape_def), d));
    if (d->type < RC_SHAPE_BOX || d->type > RC_SHAPE_MESH)
        return rc_fail(RC_ERR_INVALID_ARGUMENT, "%s: def.type = %d is not an RC_SHAPE_* value", fn, (int)d->type);
    TRY(check_position(fn, "def.position", d->position));
    TRY(check_unit_quat(fn, "def.rotation", in->rotation, d->rotation));
    TRY(check_range(fn, "def.friction", d->friction, 0.0f, 100.0f));
    if (d->layer == 0 || (d->layer & RC_LAYER_CHARACTERS))
        return rc_fail(RC_ERR_INVALID_ARGUMENT, "%s: def.layer = 0x%08x must be nonzero and without RC_LAYER_CHARACTERS", fn,
                       (unsigned)d->layer);
    if (d->kinematic != 0 && d->kinematic != 1)
        return rc_fail(RC_ERR_INVALID_ARGUMENT, "%s: def.kinematic = %d is not 0 or 1", fn, (int)d->kinematic);
    switch (d->type) {
    case RC_SHAPE_BOX:
        for (int k = 0; k < 3; ++k) {
            char what[32];
            snprintf(what, sizeof what, "def.half_extents[%d]", k);
            TRY(check_size(fn, what, d->half_extents[k], 1e5f));
        }
        break;
    case RC_SHAPE_SPHERE: TRY(check_size(fn, "def.radius", d->radius, 1e5f)); break;
    case RC_SHAPE_CAPSULE:
        TRY(check_size(fn, "def.radius", d->radius, 1e5f));
        TRY(check_size(fn, "def.half_height", d->half_height, 1e5f));
        break;
    case RC_SHAPE_PLANE: {
        if (d->kinematic) return rc_fail(RC_ERR_INVALID_ARGUMENT, "%s: a plane cannot be kinematic", fn);
        TRY(check_finite_n(fn, "def.normal", d->normal, 3));
        TRY(check_range(fn, "def.offset", d->offset, -1e5f, 1e5f));
        double len = sqrt((double)d->normal[0] * d->normal[0] + (double)d->normal[1] * d->normal[1] +
                          (double)d->normal[2] * d->normal[2]);
        if (!(len > 1e-6)) return rc_fail(RC_ERR_INVALID_ARGUMENT, "%s: def.normal is zero", fn);
        for (int k = 0; k < 3; ++k) d->normal[k] = (float)(d->normal[k] / len);
        break;
    }
    case RC_SHAPE_HEIGHTFIELD: {
        if (!in->heights) return rc_fail(RC_ERR_NULL_ARGUMENT, "%s: def.heights is NULL for a heightfield", fn);
        if (d->count_x < 2 || d->count_x > 4096 || d->count_z < 2 || d->count_z > 4096)
            return rc_fail(RC_ERR_INVALID_ARGUMENT, "%s: def.count_x = %d, def.count_z = %d: each must be in [2, 4096]", fn,
                           (int)d->count_x, (int)d->count_z);
        TRY(check_size(fn, "def.cell_size_x", d->cell_size_x, 1e4f));
        TRY(check_size(fn, "def.cell_size_z", d->cell_size_z, 1e4f));
        int32_t n = d->count_x * d->count_z;
        for (int32_t i = 0; i < n; ++i) {
            float h = in->heights[i];
            if (!rc_finitef(h)) return rc_fail(RC_ERR_NOT_FINITE, "%s: def.heights[%d] is not finite", fn, (int)i);
            if (fabsf(h) > 1e5f) return rc_fail(RC_ERR_INVALID_ARGUMENT, "%s: def.heights[%d] = %g is beyond 1e5 m", fn, (int)i, (double)h);
        }
        d->heights = in->heights;
        break;
    }
    case RC_SHAPE_MESH: {
        if (!in->vertices) return rc_fail(RC_ERR_NULL_ARGUMENT, "%s: def.vertices is NULL for a mesh", fn);
        if (!in->indices) return rc_fail(RC_ERR_NULL_ARGUMENT, "%s: def.indices is NULL for a mesh", fn);
        if (d->vertex_count < 3 || d->vertex_count > (1 << 22))
            return rc_fail(RC_ERR_INVALID_ARGUMENT, "%s: def.vertex_count = %d is not in [3, %d]", fn, (int)d->vertex_count, 1 << 22);
        if (d->index_count < 3 || d->index_count > 3 * (1 << 22) || d->index_count % 3 != 0)
            return rc_fail(RC_ERR_INVALID_ARGUMENT, "%s: def.index_count = %d is not a multiple of 3 in [3, %d]", fn,
                           (int)d->index_count, 3 * (1 << 22));
        for (int32_t i = 0; i < 3 * d->vertex_count; ++i) {
            float v = in->vertices[i];
            if (!rc_finitef(v)) return rc_fail(RC_ERR_NOT_FINITE, "%s: def.vertices[%d] is not finite", fn, (int)i);
            if (fabsf(v) > 1e5f) return rc_fail(RC_ERR_INVALID_ARGUMENT, "%s: def.vertices[%d] = %g is beyond 1e5 m", fn, (int)i, (double)v);
        }
        for (int32_t i = 0; i < d->index_count; ++i)
            if (in->indices[i] < 0 || in->indices[i] >= d->vertex_count)
                return rc_fail(RC_ERR_INVALID_ARGUMENT, "%s: def.indices[%d] = %d is not in [0, %d)", fn, (int)i,
                               (int)in->indices[i], (int)d->vertex_count);
        d->vertices = in->vertices;
        d->indices = in->indices;
        break;
    }
    }
    return RC_OK;
}

static rc_shape* get_shape(const rc_world* w, rc_shape_id id, const char* fn)
{
    rc_shape* s = rc_slot_get(&g_shapes, id.index1, id.generation);
    if (!s || s->world != w) {
        rc_fail(RC_ERR_INVALID_HANDLE, "%s: shape {%d, %u} is null, removed, stale or of another world", fn, (int)id.index1,
                (unsigned)id.generation);
        return NULL;
    }
    return s;
}

#define SHAPE_OR_FAIL(var, w, id)                          \
    rc_shape* var = get_shape((w), (id), __func__);        \
    if (!var) return RC_ERR_INVALID_HANDLE

RC_API int32_t rc_world_add_shape(rc_world_id world, const rc_shape_def* def, rc_shape_id* out_shape)
{
    REQUIRE_PTR(out_shape);
    out_shape->index1 = 0, out_shape->generation = 0;
    REQUIRE_PTR(def);
    WORLD_OR_FAIL(w, world);
    TRY(refuse_while_stepping(w, __func__));
    rc_shape_def d;
    TRY(check_shape_def(__func__, def, &d));
    rc_shape* s = calloc(1, sizeof *s);
    if (!s) return rc_fail(RC_ERR_OUT_OF_MEMORY, "%s: no memory for a shape", __func__);
    rc_global_lock();
    uint32_t gen = 0;
    int32_t index1 = rc_slot_alloc(&g_shapes, s, &gen);
    rc_global_unlock();
    if (!index1) {
        free(s);
        return rc_fail(RC_ERR_CAPACITY, "%s: %d shapes are alive already", __func__, RC_MAX_SHAPES);
    }
    s->index1 = index1;
    s->generation = gen;
    s->world = w; /* before the slot can be looked up through this world */
    int32_t r = rc_world_add_shape_internal(w, &d, s);
    if (r != RC_OK) {
        rc_global_lock();
        rc_slot_free(&g_shapes, index1, gen);
        rc_global_unlock();
        rc_shape_discard(s);
        return r;
    }
    out_shape->index1 = index1, out_shape->generation = gen;
    return rc_ok();
}

RC_API int32_t rc_world_remove_shape(rc_world_id world, rc_shape_id shape)
{
    WORLD_OR_FAIL(w, world);
    TRY(refuse_while_stepping(w, __func__));
    SHAPE_OR_FAIL(s, w, shape);
    rc_global_lock();
    rc_slot_free(&g_shapes, shape.index1, shape.generation);
    rc_global_unlock();
    rc_world_remove_shape_internal(w, s);
    return rc_ok();
}

RC_API int32_t rc_shape_is_valid(rc_world_id world, rc_shape_id shape)
{
    rc_world* w = rc_slot_get(&g_worlds, world.index1, world.generation);
    if (!w) return 0;
    rc_shape* s = rc_slot_get(&g_shapes, shape.index1, shape.generation);
    return s != NULL && s->world == w;
}

RC_API int32_t rc_world_get_shape_count(rc_world_id world, int32_t* out_count)
{
    REQUIRE_PTR(out_count);
    WORLD_OR_FAIL(w, world);
    *out_count = w->shape_count;
    return rc_ok();
}

static int32_t check_velocity(const char* fn, const char* what, const float* v, float hi)
{
    if (!v) return RC_OK;
    TRY(check_finite_n(fn, what, v, 3));
    for (int k = 0; k < 3; ++k)
        if (fabsf(v[k]) > hi) return rc_fail(RC_ERR_INVALID_ARGUMENT, "%s: %s[%d] = %g is beyond %g", fn, what, k, (double)v[k], (double)hi);
    return RC_OK;
}

RC_API int32_t rc_shape_set_transform(rc_world_id world, rc_shape_id shape, const float position[3], const float rotation[4],
                                      const float* linear_velocity, const float* angular_velocity)
{
    REQUIRE_PTR(position);
    REQUIRE_PTR(rotation);
    WORLD_OR_FAIL(w, world);
    SHAPE_OR_FAIL(s, w, shape);
    if (s->def.type == RC_SHAPE_PLANE)
        return rc_fail(RC_ERR_UNSUPPORTED, "%s: a plane is placed by its def's normal and offset; remove and add it again", __func__);
    TRY(check_position(__func__, "position", position));
    float q[4];
    TRY(check_unit_quat(__func__, "rotation", rotation, q));
    TRY(check_velocity(__func__, "linear_velocity", linear_velocity, 1e4f));
    TRY(check_velocity(__func__, "angular_velocity", angular_velocity, 1e4f));
    if (!s->body && (linear_velocity || angular_velocity))
        return rc_fail(RC_ERR_WRONG_STATE, "%s: the shape is static (def.kinematic = 0): it takes no velocity", __func__);
    rc_shape_place(s, position, q, linear_velocity, angular_velocity);
    return rc_ok();
}

RC_API int32_t rc_shape_get_transform(rc_world_id world, rc_shape_id shape, rc_transform* out_transform)
{
    REQUIRE_PTR(out_transform);
    WORLD_OR_FAIL(w, world);
    SHAPE_OR_FAIL(s, w, shape);
    if (s->body) { /* a kinematic shape moves on with its velocity during a step */
        const dReal* p = dBodyGetPosition(s->body);
        const dReal* q = dBodyGetQuaternion(s->body);
        float r[4] = {(float)q[1], (float)q[2], (float)q[3], (float)q[0]};
        for (int k = 0; k < 3; ++k) out_transform->position[k] = (float)p[k];
        memcpy(out_transform->rotation, r, sizeof r);
    } else {
        memcpy(out_transform->position, s->def.position, sizeof out_transform->position);
        memcpy(out_transform->rotation, s->def.rotation, sizeof out_transform->rotation);
    }
    return rc_ok();
}

RC_API int32_t rc_world_raycast(rc_world_id world, const float origin[3], const float direction[3], float max_distance,
                                uint32_t layer_mask, rc_ray_hit* out_hit, int32_t* out_hit_found)
{
    REQUIRE_PTR(out_hit_found);
    *out_hit_found = 0;
    REQUIRE_PTR(out_hit);
    memset(out_hit, 0, sizeof *out_hit);
    out_hit->body = -1;
    REQUIRE_PTR(origin);
    REQUIRE_PTR(direction);
    WORLD_OR_FAIL(w, world);
    TRY(check_position(__func__, "origin", origin));
    TRY(check_finite_n(__func__, "direction", direction, 3));
    double len = sqrt((double)direction[0] * direction[0] + (double)direction[1] * direction[1] +
                      (double)direction[2] * direction[2]);
    if (!(len > 1e-12)) return rc_fail(RC_ERR_INVALID_ARGUMENT, "%s: direction is zero", __func__);
    if (!rc_finitef(max_distance)) return rc_fail(RC_ERR_NOT_FINITE, "%s: max_distance is not finite", __func__);
    if (!(max_distance > 0.0f) || max_distance > 1e6f)
        return rc_fail(RC_ERR_INVALID_ARGUMENT, "%s: max_distance = %g is not in (0, 1e6]", __func__, (double)max_distance);
    float dir[3] = {(float)(direction[0] / len), (float)(direction[1] / len), (float)(direction[2] / len)};
    dAllocateODEDataForThread(dAllocateMaskAll); /* the mesh collider's per-thread data (once per thread) */
    rc_shape* s;
    rc_character* c;
    int32_t body;
    float dist;
    if (layer_mask & RC_LAYER_CHARACTERS) rc_world_catch_up_all(w);
    if (rc_world_ray(w, origin, dir, max_distance, layer_mask, out_hit->position, out_hit->normal, &dist, &s, &c, &body)) {
        out_hit->distance = dist;
        if (s) out_hit->shape.index1 = s->index1, out_hit->shape.generation = s->generation;
        if (c) out_hit->character.index1 = c->index1, out_hit->character.generation = c->generation;
        out_hit->body = body;
        *out_hit_found = 1;
    } else {
        memset(out_hit, 0, sizeof *out_hit);
        out_hit->body = -1;
    }
    return rc_ok();
}

RC_API int32_t rc_world_get_contact_events(rc_world_id world, rc_contact_event* out_events, int32_t capacity,
                                           int32_t* out_count)
{
    REQUIRE_PTR(out_count);
    *out_count = 0;
    WORLD_OR_FAIL(w, world);
    if (capacity < 0) return rc_fail(RC_ERR_INVALID_ARGUMENT, "%s: capacity %d is negative", __func__, (int)capacity);
    *out_count = w->event_count;
    if (capacity == 0 && !out_events) return rc_ok(); /* size query */
    if (!out_events) return rc_fail(RC_ERR_NULL_ARGUMENT, "%s: out_events is NULL with capacity %d", __func__, (int)capacity);
    if (capacity < w->event_count)
        return rc_fail(RC_ERR_BUFFER_TOO_SMALL, "%s: capacity %d is less than the %d events", __func__, (int)capacity,
                       (int)w->event_count);
    memcpy(out_events, w->events, (size_t)w->event_count * sizeof *out_events);
    return rc_ok();
}

/* ------------------------------------------------------------------------------------------ */
/* character                                                                                   */

static int32_t take_character_def(const char* fn, const rc_character_def* def, rc_character_def* d)
{
    *d = rc_default_character_def();
    uint32_t size = def->struct_size;
    uint32_t min_size = (uint32_t)offsetof(rc_character_def, params) + PARAMS_MIN_SIZE;
    if (size < min_size || size > sizeof(rc_character_def))
        return rc_fail(RC_ERR_BAD_DEF, "%s: def.struct_size is %u, expected %u: get it from rc_default_character_def()",
                       fn, (unsigned)size, (unsigned)sizeof(rc_character_def));
    memcpy(d, def, size);
    d->struct_size = (uint32_t)sizeof *d;
    /* The embedded params carry their own size (older callers: a smaller one), which must fit in
     * the def's: only the caller's struct_size bytes may be read. */
    uint32_t room = size - (uint32_t)offsetof(rc_character_def, params);
    if (def->params.struct_size > room)
        return rc_fail(RC_ERR_BAD_DEF, "%s: def.params.struct_size is %u but the def (struct_size %u) has room for %u",
                       fn, (unsigned)def->params.struct_size, (unsigned)size, (unsigned)room);
    rc_params p;
    TRY(take_params(fn, &def->params, &p));
    d->params = p;
    TRY(check_range(fn, "def.height", d->height, 0.5f, 3.0f));
    TRY(check_range(fn, "def.mass", d->mass, 5.0f, 500.0f));
    TRY(check_finite_n(fn, "def.position", d->position, 3));
    for (int k = 0; k < 3; ++k)
        if (fabsf(d->position[k]) > 1e5f)
            return rc_fail(RC_ERR_INVALID_ARGUMENT, "%s: def.position[%d] is beyond 1e5 m", fn, k);
    TRY(check_range(fn, "def.heading", d->heading, -100.0f, 100.0f));
    TRY(check_range(fn, "def.foot_friction", d->foot_friction, 0.0f, 100.0f));
    TRY(check_range(fn, "def.body_friction", d->body_friction, 0.0f, 100.0f));
    if (d->self_collision != 0 && d->self_collision != 1)
        return rc_fail(RC_ERR_INVALID_ARGUMENT, "%s: def.self_collision must be 0 or 1", fn);
    const float* pf = &d->proportions.pelvis_height;
    for (int i = 0; i < (int)(sizeof(rc_proportions) / sizeof(float)); ++i) {
        if (!rc_finitef(pf[i])) return rc_fail(RC_ERR_NOT_FINITE, "%s: def.proportions field %d is not finite", fn, i);
        if (pf[i] < 0.0f) return rc_fail(RC_ERR_INVALID_ARGUMENT, "%s: def.proportions field %d is negative", fn, i);
    }
    rc_proportions r;
    rc_humanoid_resolve_proportions(d->height, &d->proportions, &r);
    char why[200];
    if (!rc_humanoid_check_proportions(&r, why, sizeof why))
        return rc_fail(RC_ERR_INVALID_ARGUMENT, "%s: %s", fn, why);
    return RC_OK;
}

RC_API int32_t rc_resolve_proportions(const rc_character_def* def, rc_proportions* out)
{
    REQUIRE_PTR(def);
    REQUIRE_PTR(out);
    rc_character_def d;
    TRY(take_character_def(__func__, def, &d));
    rc_humanoid_resolve_proportions(d.height, &d.proportions, out);
    return rc_ok();
}

static void initial_pose(const rc_character* c, rc_pose* pose)
{
    bind_pose_for(&c->desc, pose);
    float q[4], up[3] = {0, 1, 0};
    rc_quat_axis_angle(up, c->def.heading, q);
    memcpy(pose->root_rotation, q, sizeof q);
    float p[3];
    rc_qrot(q, pose->root_position, p); /* turn about the feet's origin */
    for (int k = 0; k < 3; ++k) pose->root_position[k] = p[k] + c->def.position[k];
}

RC_API int32_t rc_character_create(rc_world_id world, const rc_character_def* def, rc_character_id* out_character)
{
    REQUIRE_PTR(out_character);
    out_character->index1 = 0, out_character->generation = 0;
    REQUIRE_PTR(def);
    WORLD_OR_FAIL(w, world);
    TRY(refuse_while_stepping(w, __func__));
    rc_character_def d;
    TRY(take_character_def(__func__, def, &d));
    rc_character* c = calloc(1, sizeof *c);
    if (!c) return rc_fail(RC_ERR_OUT_OF_MEMORY, "%s: no memory for a character", __func__);
    int32_t r = rc_character_build(c, w, &d);
    if (r == RC_OK) r = rc_world_add_character(w, c);
    if (r != RC_OK) {
        rc_controller_release(c);
        rc_character_teardown(c);
        free(c);
        return r;
    }
    rc_global_lock();
    uint32_t gen = 0;
    int32_t index1 = rc_slot_alloc(&g_characters, c, &gen);
    rc_global_unlock();
    if (!index1) {
        rc_world_remove_character(w, c);
        rc_controller_release(c);
        rc_character_teardown(c);
        free(c);
        return rc_fail(RC_ERR_CAPACITY, "%s: %d characters are alive already", __func__, RC_MAX_CHARACTERS);
    }
    c->index1 = index1;
    c->generation = gen;
    initial_pose(c, &c->target);
    rc_controller_reset(c, 0);
    c->event_count = 0; /* creation is not a reset event */
    out_character->index1 = index1, out_character->generation = gen;
    return rc_ok();
}

RC_API int32_t rc_character_destroy(rc_character_id character)
{
    {
        CHARACTER_OR_FAIL(live, character);
        TRY(refuse_while_stepping(live->world, __func__));
    }
    rc_global_lock();
    rc_character* c = rc_slot_free(&g_characters, character.index1, character.generation);
    rc_global_unlock();
    if (!c) return rc_fail(RC_ERR_INVALID_HANDLE, "%s: character {%d, %u} is null, destroyed or stale", __func__,
                           (int)character.index1, (unsigned)character.generation);
    rc_world_remove_character(c->world, c);
    rc_controller_release(c);
    rc_character_teardown(c);
    free(c);
    return rc_ok();
}

RC_API int32_t rc_character_is_valid(rc_character_id character)
{
    return rc_slot_get(&g_characters, character.index1, character.generation) != NULL;
}

RC_API int32_t rc_character_get_world(rc_character_id character, rc_world_id* out_world)
{
    REQUIRE_PTR(out_world);
    CHARACTER_OR_FAIL(c, character);
    out_world->index1 = c->world->index1, out_world->generation = c->world->generation;
    return rc_ok();
}

RC_API int32_t rc_character_get_user_data(rc_character_id character, uint32_t* out_user_data)
{
    REQUIRE_PTR(out_user_data);
    CHARACTER_OR_FAIL(c, character);
    *out_user_data = c->def.user_data;
    return rc_ok();
}

/* Checks a pose and gives it normalised in out. known_in, known_out (or NULL): joint rotations that
 * passed these checks before and their normalised form; the same bits again take that form. */
static int32_t check_pose_known(const char* fn, const rc_pose* pose, rc_pose* out, const float (*known_in)[4],
                                const float (*known_out)[4])
{
    TRY(check_finite_n(fn, "pose.root_position", pose->root_position, 3));
    for (int k = 0; k < 3; ++k)
        if (fabsf(pose->root_position[k]) > 1e5f)
            return rc_fail(RC_ERR_INVALID_ARGUMENT, "%s: pose.root_position[%d] is beyond 1e5 m", fn, k);
    *out = *pose;
    TRY(check_finite_n(fn, "pose.root_rotation", pose->root_rotation, 4));
    if (!rc_quat_normalize_checked(out->root_rotation))
        return rc_fail(RC_ERR_INVALID_ARGUMENT, "%s: pose.root_rotation is a zero quaternion", fn);
    if (known_in && memcmp(known_in, pose->joint_rotations, sizeof pose->joint_rotations) == 0)
        memcpy(out->joint_rotations, known_out, sizeof out->joint_rotations);
    else
        for (int j = 0; j < RC_JOINT_COUNT; ++j) {
            if (!rc_finite4(pose->joint_rotations[j]))
                return rc_fail(RC_ERR_NOT_FINITE, "%s: pose.joint_rotations[%d] is not finite", fn, j);
            if (!rc_quat_normalize_checked(out->joint_rotations[j]))
                return rc_fail(RC_ERR_INVALID_ARGUMENT, "%s: pose.joint_rotations[%d] is a zero quaternion", fn, j);
        }
    for (int f = 0; f < 2; ++f)
        if (pose->foot_contact[f] < RC_CONTACT_UNKNOWN || pose->foot_contact[f] > RC_CONTACT_ON)
            return rc_fail(RC_ERR_INVALID_ARGUMENT, "%s: pose.foot_contact[%d] = %d is not an RC_CONTACT_* value", fn, f,
                           (int)pose->foot_contact[f]);
    return RC_OK;
}

static int32_t check_pose(const char* fn, const rc_pose* pose, rc_pose* out) { return check_pose_known(fn, pose, out, NULL, NULL); }

RC_API int32_t rc_character_set_target_pose(rc_character_id character, const rc_pose* pose)
{
    REQUIRE_PTR(pose);
    CHARACTER_OR_FAIL(c, character);
    rc_pose p;
    /* an animation that holds its joints (a crowd standing, a pose sliding) */
    const float(*known_in)[4] = c->target_in_valid ? (const float(*)[4])c->target_in_joints : NULL;
    TRY(check_pose_known(__func__, pose, &p, known_in, (const float(*)[4])c->target.joint_rotations));
    c->target = p;
    memcpy(c->target_in_joints, pose->joint_rotations, sizeof c->target_in_joints);
    c->target_in_valid = 1;
    c->target_changed = 1;
    rc_character_update_aligned(c);
    return rc_ok();
}

RC_API int32_t rc_characters_set_target_poses(const rc_character_id* characters, const rc_pose* poses, int32_t count)
{
    REQUIRE_PTR(characters);
    REQUIRE_PTR(poses);
    if (count < 0) return rc_fail(RC_ERR_INVALID_ARGUMENT, "%s: count = %d is negative", __func__, (int)count);
    for (int32_t i = 0; i < count; ++i) TRY(rc_character_set_target_pose(characters[i], &poses[i]));
    return rc_ok();
}

RC_API int32_t rc_character_get_pose(rc_character_id character, rc_pose* out_pose)
{
    REQUIRE_PTR(out_pose);
    CHARACTER_OR_FAIL(c, character);
    rc_controller_output_pose(c, out_pose);
    return rc_ok();
}

RC_API int32_t rc_characters_get_poses(const rc_character_id* characters, rc_pose* out_poses, int32_t count)
{
    REQUIRE_PTR(characters);
    REQUIRE_PTR(out_poses);
    if (count < 0) return rc_fail(RC_ERR_INVALID_ARGUMENT, "%s: count = %d is negative", __func__, (int)count);
    for (int32_t i = 0; i < count; ++i) TRY(rc_character_get_pose(characters[i], &out_poses[i]));
    return rc_ok();
}

/* The size-query convention shared by the per-body getters. */
static int32_t body_buffer(const char* fn, const void* out, int32_t capacity, int32_t* out_count)
{
    REQUIRE_PTR(out_count);
    *out_count = RC_BODY_COUNT;
    if (capacity == 0 && out == NULL) return 1; /* size query */
    if (!out) return rc_fail(RC_ERR_NULL_ARGUMENT, "%s: the output buffer is NULL with capacity %d", fn, (int)capacity);
    if (capacity < RC_BODY_COUNT)
        return rc_fail(RC_ERR_BUFFER_TOO_SMALL, "%s: capacity %d is less than %d bodies", fn, (int)capacity, RC_BODY_COUNT);
    return 0;
}

RC_API int32_t rc_character_get_body_transforms(rc_character_id character, rc_transform* out_transforms,
                                                int32_t capacity, int32_t* out_count)
{
    int32_t q = body_buffer(__func__, out_transforms, capacity, out_count);
    if (q < 0) return q;
    CHARACTER_LIVE_OR_FAIL(c, character);
    if (q == 1) return rc_ok();
    if (c->phase == RC_PHASE_KINEMATIC && c->lod > 0) { /* (a frozen one's bodies stay where they are) */
        rc_pose p;
        rc_controller_output_pose(c, &p);
        rc_character_pose_to_bodies(c, &p, out_transforms);
    } else {
        rc_character_read_bodies(c, out_transforms);
    }
    return rc_ok();
}

RC_API int32_t rc_character_get_body_sizes(rc_character_id character, float* out_half_extents, int32_t capacity,
                                           int32_t* out_count)
{
    int32_t q = body_buffer(__func__, out_half_extents, capacity, out_count);
    if (q < 0) return q;
    CHARACTER_OR_FAIL(c, character);
    if (q == 1) return rc_ok();
    for (int i = 0; i < RC_BODY_COUNT; ++i) memcpy(&out_half_extents[3 * i], c->desc.bodies[i].half_extents, 3 * sizeof(float));
    return rc_ok();
}

RC_API int32_t rc_character_get_body_masses(rc_character_id character, float* out_masses, int32_t capacity,
                                            int32_t* out_count)
{
    int32_t q = body_buffer(__func__, out_masses, capacity, out_count);
    if (q < 0) return q;
    CHARACTER_OR_FAIL(c, character);
    if (q == 1) return rc_ok();
    for (int i = 0; i < RC_BODY_COUNT; ++i) out_masses[i] = c->desc.bodies[i].mass;
    return rc_ok();
}

static int32_t check_body_point(const char* fn, int32_t body, const float* point, int32_t space)
{
    if (body < 0 || body >= RC_BODY_COUNT)
        return rc_fail(RC_ERR_INVALID_ARGUMENT, "%s: body %d is not in [0, %d)", fn, (int)body, RC_BODY_COUNT);
    if (space != RC_SPACE_WORLD && space != RC_SPACE_LOCAL)
        return rc_fail(RC_ERR_INVALID_ARGUMENT, "%s: point_space %d is not RC_SPACE_WORLD or RC_SPACE_LOCAL", fn, (int)space);
    if (point) {
        TRY(check_finite_n(fn, "point", point, 3));
        for (int k = 0; k < 3; ++k)
            if (fabsf(point[k]) > 1e5f) return rc_fail(RC_ERR_INVALID_ARGUMENT, "%s: point[%d] is beyond 1e5 m", fn, k);
    }
    return RC_OK;
}

static int32_t add_timed_force(rc_character* c, const char* fn, int32_t body, const float force[3], const float* point,
                               int32_t space, float duration)
{
    if (c->lod == 0)
        return rc_fail(RC_ERR_WRONG_STATE, "%s: the character is frozen (level of detail 0); rc_character_set_lod it to 1 or more first", fn);
    if (c->force_count == RC_MAX_TIMED_FORCES)
        return rc_fail(RC_ERR_CAPACITY, "%s: %d forces are pending on this character already", fn, RC_MAX_TIMED_FORCES);
    rc_controller_new_force(c, body, force, duration);
    rc_timed_force* f = &c->forces[c->force_count++];
    f->body = body;
    memcpy(f->force, force, sizeof f->force);
    f->remaining = duration;
    memset(f->local_point, 0, sizeof f->local_point);
    if (point) {
        if (space == RC_SPACE_LOCAL) {
            memcpy(f->local_point, point, sizeof f->local_point);
        } else {
            dVector3 local;
            dBodyGetPosRelPoint(c->body[body], point[0], point[1], point[2], local);
            f->local_point[0] = (float)local[0], f->local_point[1] = (float)local[1], f->local_point[2] = (float)local[2];
        }
    }
    rc_hit_force_added(c, body, f->force, f->local_point, f->remaining);
    return RC_OK;
}

RC_API int32_t rc_character_apply_force(rc_character_id character, int32_t body, const float force[3], const float* point,
                                        int32_t point_space, float duration)
{
    REQUIRE_PTR(force);
    CHARACTER_LIVE_OR_FAIL(c, character);
    TRY(check_body_point(__func__, body, point, point_space));
    TRY(check_finite_n(__func__, "force", force, 3));
    for (int k = 0; k < 3; ++k)
        if (fabsf(force[k]) > 1e6f) return rc_fail(RC_ERR_INVALID_ARGUMENT, "%s: force[%d] is beyond 1e6 N", __func__, k);
    TRY(check_range(__func__, "duration", duration, 0.0f, 60.0f));
    if (duration <= 0.0f) return rc_fail(RC_ERR_INVALID_ARGUMENT, "%s: duration must be > 0", __func__);
    if (duration < c->world->def.substep) duration = c->world->def.substep;
    TRY(add_timed_force(c, __func__, body, force, point, point_space, duration));
    return rc_ok();
}

RC_API int32_t rc_character_apply_impulse(rc_character_id character, int32_t body, const float impulse[3],
                                          const float* point, int32_t point_space)
{
    REQUIRE_PTR(impulse);
    CHARACTER_LIVE_OR_FAIL(c, character);
    TRY(check_body_point(__func__, body, point, point_space));
    TRY(check_finite_n(__func__, "impulse", impulse, 3));
    for (int k = 0; k < 3; ++k)
        if (fabsf(impulse[k]) > 1e4f) return rc_fail(RC_ERR_INVALID_ARGUMENT, "%s: impulse[%d] is beyond 1e4 N*s", __func__, k);
    float h = c->world->def.substep;
    float f[3] = {impulse[0] / h, impulse[1] / h, impulse[2] / h};
    TRY(add_timed_force(c, __func__, body, f, point, point_space, h));
    return rc_ok();
}

RC_API int32_t rc_character_reset(rc_character_id character)
{
    CHARACTER_LIVE_OR_FAIL(c, character);
    rc_controller_reset(c, 0);
    return rc_ok();
}

RC_API int32_t rc_character_activate(rc_character_id character, int32_t go_limp)
{
    CHARACTER_LIVE_OR_FAIL(c, character);
    if (go_limp != 0 && go_limp != 1) return rc_fail(RC_ERR_INVALID_ARGUMENT, "%s: go_limp must be 0 or 1", __func__);
    if (c->phase == RC_PHASE_FALLEN)
        return rc_fail(RC_ERR_WRONG_STATE, "%s: the character has fallen; rc_character_reset it first", __func__);
    if (c->lod == 0)
        return rc_fail(RC_ERR_WRONG_STATE, "%s: the character is frozen (level of detail 0); rc_character_set_lod it to 1 or more first",
                       __func__);
    int was_kinematic = !c->dynamic;
    rc_controller_activate(c, go_limp);
    if (was_kinematic && !go_limp && c->phase == RC_PHASE_REACTING) rc_controller_carry_rates(c);
    return rc_ok();
}

RC_API int32_t rc_character_get_up(rc_character_id character, const rc_pose* poses, int32_t count, float frame_time)
{
    CHARACTER_LIVE_OR_FAIL(c, character);
    TRY(refuse_while_stepping(c->world, __func__));
    if (!poses && count != 0)
        return rc_fail(RC_ERR_INVALID_ARGUMENT, "%s: poses is NULL but count = %d (0 for the built-in get-up)", __func__, (int)count);
    if (poses) {
        if (count < 2 || count > RC_GETUP_MAX_POSES)
            return rc_fail(RC_ERR_INVALID_ARGUMENT, "%s: count = %d is not in [2, %d]", __func__, (int)count, RC_GETUP_MAX_POSES);
        if (!isfinite(frame_time) || frame_time < 0.001f || frame_time > 1.0f)
            return rc_fail(RC_ERR_INVALID_ARGUMENT, "%s: frame_time = %g s is not in [0.001, 1]", __func__, (double)frame_time);
        for (int32_t i = 0; i < count; ++i) {
            rc_pose p;
            int32_t r = check_pose(__func__, &poses[i], &p);
            if (r != RC_OK) {
                char why[256];
                snprintf(why, sizeof why, "%s", rc_last_error());
                return rc_fail(r, "%s (pose %d of %d)", why, (int)i, (int)count);
            }
        }
    }
    if (c->phase != RC_PHASE_FALLEN)
        return rc_fail(RC_ERR_WRONG_STATE, "%s: the character is %s, not FALLEN", __func__, rc_phase_name(c->phase));
    if (c->lod == 0)
        return rc_fail(RC_ERR_WRONG_STATE, "%s: the character is frozen (level of detail 0); rc_character_set_lod it to 1 or more first",
                       __func__);
    return rc_controller_get_up(c, poses, count, frame_time) == RC_OK ? rc_ok() : RC_ERR_OUT_OF_MEMORY;
}

RC_API int32_t rc_character_set_lod(rc_character_id character, int32_t lod)
{
    CHARACTER_LIVE_OR_FAIL(c, character);
    if (lod < 0 || lod > 8) return rc_fail(RC_ERR_INVALID_ARGUMENT, "%s: lod = %d is not in [0, 8]", __func__, (int)lod);
    if (c->lod == 0 && lod > 0) {
        /* back from frozen: the animation it missed is a jump, not a velocity */
        c->kin_reference_valid = 0;
        c->target_changed = 1;
        c->ran_last = 1;
    }
    c->lod = lod;
    return rc_ok();
}

RC_API int32_t rc_character_get_lod(rc_character_id character, int32_t* out_lod)
{
    REQUIRE_PTR(out_lod);
    CHARACTER_OR_FAIL(c, character);
    *out_lod = c->lod;
    return rc_ok();
}

RC_API int32_t rc_character_get_alignment(rc_character_id character, rc_transform* out_alignment)
{
    REQUIRE_PTR(out_alignment);
    CHARACTER_LIVE_OR_FAIL(c, character);
    const float up[3] = {0, 1, 0};
    memcpy(out_alignment->position, c->align_pos, sizeof out_alignment->position);
    rc_quat_axis_angle(up, c->align_yaw, out_alignment->rotation);
    return rc_ok();
}

RC_API int32_t rc_character_set_alignment(rc_character_id character, const rc_transform* alignment)
{
    REQUIRE_PTR(alignment);
    CHARACTER_LIVE_OR_FAIL(c, character);
    TRY(check_finite_n(__func__, "alignment.position", alignment->position, 3));
    TRY(check_finite_n(__func__, "alignment.rotation", alignment->rotation, 4));
    for (int k = 0; k < 3; ++k)
        if (fabsf(alignment->position[k]) > 1e5f)
            return rc_fail(RC_ERR_INVALID_ARGUMENT, "%s: alignment.position[%d] is beyond 1e5 m", __func__, k);
    float q[4];
    memcpy(q, alignment->rotation, sizeof q);
    if (!rc_quat_normalize_checked(q)) return rc_fail(RC_ERR_INVALID_ARGUMENT, "%s: alignment.rotation is a zero quaternion", __func__);
    memcpy(c->align_pos, alignment->position, sizeof c->align_pos);
    c->align_yaw = rc_heading_of(q);
    rc_character_update_aligned(c);
    c->target_changed = 1;
    return rc_ok();
}

RC_API int32_t rc_character_get_params(rc_character_id character, rc_params* out_params)
{
    REQUIRE_PTR(out_params);
    CHARACTER_OR_FAIL(c, character);
    *out_params = c->params;
    return rc_ok();
}

RC_API int32_t rc_character_set_params(rc_character_id character, const rc_params* params)
{
    REQUIRE_PTR(params);
    CHARACTER_OR_FAIL(c, character);
    rc_params p;
    TRY(take_params(__func__, params, &p));
    c->params = p;
    c->def.params = p;
    rc_character_recompute_gains(c);
    return rc_ok();
}

RC_API int32_t rc_character_get_state(rc_character_id character, rc_character_state* out_state)
{
    REQUIRE_PTR(out_state);
    CHARACTER_LIVE_OR_FAIL(c, character);
    *out_state = c->state;
    return rc_ok();
}

RC_API int32_t rc_character_get_state_ext(rc_character_id character, rc_character_state_ext* out_ext)
{
    REQUIRE_PTR(out_ext);
    uint32_t size = out_ext->struct_size;
    if (size < 8u || size > (uint32_t)sizeof(rc_character_state_ext))
        return rc_fail(RC_ERR_INVALID_ARGUMENT, "%s: out_ext->struct_size is %u, expected %u (set it to sizeof(rc_character_state_ext))",
                       __func__, (unsigned)size, (unsigned)sizeof(rc_character_state_ext));
    CHARACTER_LIVE_OR_FAIL(c, character);
    rc_character_state_ext full = c->state_ext;
    full.struct_size = size;
    memcpy(out_ext, &full, size);
    return rc_ok();
}

RC_API int32_t rc_character_poll_events(rc_character_id character, rc_event* out_events, int32_t capacity,
                                        int32_t* out_count)
{
    REQUIRE_PTR(out_count);
    *out_count = 0;
    CHARACTER_OR_FAIL(c, character);
    if (capacity < 0) return rc_fail(RC_ERR_INVALID_ARGUMENT, "%s: capacity %d is negative", __func__, (int)capacity);
    if (capacity > 0 && !out_events) return rc_fail(RC_ERR_NULL_ARGUMENT, "%s: out_events is NULL with capacity %d", __func__, (int)capacity);
    int32_t n = c->event_count < capacity ? c->event_count : capacity;
    for (int32_t i = 0; i < n; ++i) out_events[i] = c->events[(c->event_head + i) % RC_EVENT_QUEUE];
    c->event_head = (c->event_head + n) % RC_EVENT_QUEUE;
    c->event_count -= n;
    *out_count = n;
    return rc_ok();
}
