#include "world/world.h"

#include <math.h>
#include <stdarg.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "core/error.h"
#include "core/handles.h"
#include "reaction/controller.h"

/* The world this thread is stepping (ODE's handlers report to it). */
static RC_THREAD_LOCAL rc_world* t_stepping_world;

/* ODE's default handlers print and call exit() or abort(): a host editor must never see that.
 * Ours log and return (ODE is patched so that dError and dDebug return after them); every
 * argument is validated before ODE sees it, so these only report. An error or an internal
 * assertion during a step fails that step (RC_ERR_INTERNAL) and resets the world's simulated
 * characters: what ODE was computing can no longer be trusted. */
static void ode_message(int errnum, const char* msg, va_list ap, int32_t level, const char* kind)
{
    char text[200];
    vsnprintf(text, sizeof text, msg, ap);
    rc_log(level, "ODE %s %d: %s", kind, errnum, text);
    rc_world* w = t_stepping_world;
    if (w && level == RC_LOG_ERROR && !w->ode_error) {
        w->ode_error = 1;
        snprintf(w->ode_message, sizeof w->ode_message, "ODE %s %d: %s", kind, errnum, text);
    }
}
static void ode_error_handler(int errnum, const char* msg, va_list ap) { ode_message(errnum, msg, ap, RC_LOG_ERROR, "error"); }
static void ode_debug_handler(int errnum, const char* msg, va_list ap) { ode_message(errnum, msg, ap, RC_LOG_ERROR, "debug"); }
static void ode_info_handler(int errnum, const char* msg, va_list ap) { ode_message(errnum, msg, ap, RC_LOG_INFO, "message"); }

static int g_ode_ready = 0;

void rc_ode_init_once(void)
{
    rc_global_lock();
    if (!g_ode_ready) {
        dSetErrorHandler(ode_error_handler);
        dSetDebugHandler(ode_debug_handler);
        dSetMessageHandler(ode_info_handler);
        dInitODE2(0);
        g_ode_ready = 1;
    }
    rc_global_unlock();
    dAllocateODEDataForThread(dAllocateMaskAll);
}

float rc_world_ground_y(const rc_world* w) { return w->def.ground_enabled ? w->def.ground_height : -1e9f; }

int32_t rc_world_build(rc_world* w, const rc_world_def* def)
{
    w->def = *def;
    w->ode_world = dWorldCreate();
    w->space = dHashSpaceCreate(0);
    w->contact_group = dJointGroupCreate(0);
    w->threading = dThreadingAllocateSelfThreadedImplementation();
    if (!w->ode_world || !w->space || !w->contact_group || !w->threading)
        return rc_fail(RC_ERR_OUT_OF_MEMORY, "ODE world creation failed");
    /* Every world steps with its own threading object: ODE's default one is process-wide, and its
     * job list would be shared by worlds stepped on different threads. */
    dWorldSetStepThreadingImplementation(w->ode_world, dThreadingImplementationGetFunctions(w->threading), w->threading);
    dWorldSetGravity(w->ode_world, def->gravity[0], def->gravity[1], def->gravity[2]);
    dWorldSetERP(w->ode_world, def->erp);
    dWorldSetCFM(w->ode_world, def->cfm);
    dWorldSetQuickStepNumIterations(w->ode_world, def->solver_iterations);
    dWorldSetQuickStepW(w->ode_world, def->solver_sor);
    dWorldSetContactSurfaceLayer(w->ode_world, 0.001);
    dWorldSetContactMaxCorrectingVel(w->ode_world, 2.0);
    dWorldSetAutoDisableFlag(w->ode_world, 0);
    if (def->ground_enabled) w->ground = dCreatePlane(w->space, 0, 1, 0, def->ground_height);
    return RC_OK;
}

void rc_world_teardown(rc_world* w)
{
    for (int32_t i = 0; i < w->character_count; ++i) {
        rc_character_teardown(w->characters[i]);
        free(w->characters[i]);
    }
    if (w->contact_group) dJointGroupDestroy(w->contact_group);
    if (w->space) dSpaceDestroy(w->space); /* destroys the ground and any geoms left */
    if (w->ode_world) dWorldDestroy(w->ode_world);
    if (w->threading) dThreadingFreeImplementation(w->threading); /* after the world that used it */
    free(w->characters);
    memset(w, 0, sizeof *w);
}

int32_t rc_world_add_character(rc_world* w, rc_character* c)
{
    if (w->character_count == w->character_capacity) {
        int32_t cap = w->character_capacity ? 2 * w->character_capacity : 8;
        rc_character** p = realloc(w->characters, (size_t)cap * sizeof *p);
        if (!p) return rc_fail(RC_ERR_OUT_OF_MEMORY, "no memory for the world's character list");
        w->characters = p;
        w->character_capacity = cap;
    }
    w->characters[w->character_count++] = c;
    return RC_OK;
}

void rc_world_remove_character(rc_world* w, rc_character* c)
{
    for (int32_t i = 0; i < w->character_count; ++i) {
        if (w->characters[i] == c) {
            /* keep order: stepping order is part of determinism */
            memmove(&w->characters[i], &w->characters[i + 1], (size_t)(w->character_count - i - 1) * sizeof *w->characters);
            w->character_count -= 1;
            return;
        }
    }
}

static float geom_friction(const rc_geom_tag* t)
{
    if (!t) return 1.0f;
    const rc_character* c = t->owner;
    return (t->body == RC_BODY_L_FOOT || t->body == RC_BODY_R_FOOT) ? c->def.foot_friction : c->def.body_friction;
}

static void near_callback(void* data, dGeomID a, dGeomID b)
{
    rc_world* w = data;
    rc_geom_tag* ta = dGeomGetData(a);
    rc_geom_tag* tb = dGeomGetData(b);
    dBodyID ba = dGeomGetBody(a), bb = dGeomGetBody(b);
    int dyn_a = ba && !dBodyIsKinematic(ba), dyn_b = bb && !dBodyIsKinematic(bb);
    if (ta && tb && ta->owner == tb->owner && (ta->owner->no_collide[ta->body] >> tb->body & 1u)) return;
    /* the legs of one character: left thigh, shin, foot against right (for the leg-cross measure) */
    int legs_pair = ta && tb && ta->owner == tb->owner && rc_legs_pair(ta->body, tb->body);

    dContact contact[RC_MAX_CONTACTS_PER_PAIR];
    int n = dCollide(a, b, RC_MAX_CONTACTS_PER_PAIR, &contact[0].geom, sizeof(dContact));
    if (n <= 0) return;
    if (legs_pair) ta->owner->legs_touching = 1;
    if (ta && tb && ta->owner == tb->owner && (ta->owner->start_overlap[ta->body] >> tb->body & 1u)) {
        ta->owner->overlap_seen[ta->body] |= 1u << tb->body; /* still overlapping since the start */
        ta->owner->overlap_seen[tb->body] |= 1u << ta->body;
        return;
    }

    /* Bookkeeping first: ground contacts and kinematic characters touched by dynamic bodies. */
    if (ta && !tb) ta->owner->ground_contacts |= 1u << ta->body;
    if (tb && !ta) tb->owner->ground_contacts |= 1u << tb->body;
    if (ta && tb && ta->owner != tb->owner) {
        for (int i = 0; i < n; ++i) {
            float depth = (float)contact[i].geom.depth;
            if (!ta->owner->dynamic && dyn_b && depth > ta->owner->kinematic_push) ta->owner->kinematic_push = depth;
            if (!tb->owner->dynamic && dyn_a && depth > tb->owner->kinematic_push) tb->owner->kinematic_push = depth;
        }
    }
    if (!dyn_a && !dyn_b) return; /* nothing to solve between kinematic/static geoms */

    float mu_a = ta ? geom_friction(ta) : w->def.ground_friction;
    float mu_b = tb ? geom_friction(tb) : w->def.ground_friction;
    float mu = sqrtf(mu_a * mu_b);
    for (int i = 0; i < n; ++i) {
        contact[i].surface.mode = dContactSoftERP | dContactSoftCFM | dContactApprox1;
        contact[i].surface.mu = mu;
        contact[i].surface.soft_erp = w->def.contact_erp;
        contact[i].surface.soft_cfm = w->def.contact_cfm;
        dJointID j = dJointCreateContact(w->ode_world, w->contact_group, &contact[i]);
        dJointAttach(j, ba, bb);
    }
}

static int32_t advance(rc_world* w, float dt, int32_t* out_substeps);

int32_t rc_world_advance(rc_world* w, float dt, int32_t* out_substeps)
{
    /* A step is a critical region: the log callback runs after it, never in the middle. */
    rc_log_hold();
    rc_world* outer = t_stepping_world;
    t_stepping_world = w;
    w->stepping = 1;
    int32_t r = advance(w, dt, out_substeps);
    w->stepping = 0;
    t_stepping_world = outer;
    rc_log_release();
    return r;
}

static int32_t advance(rc_world* w, float dt, int32_t* out_substeps)
{
    const double h = w->def.substep;
    w->accumulator += dt;
    int32_t n = (int32_t)((w->accumulator + 1e-9) / h);
    if (n > w->def.max_substeps) {
        rc_log(RC_LOG_WARNING, "rc_world_step: %d substeps needed, capped at %d; %.4f s dropped", (int)n,
               (int)w->def.max_substeps, (double)((n - w->def.max_substeps) * h));
        n = w->def.max_substeps;
        w->accumulator = n * h;
    }
    w->accumulator -= n * h;
    if (w->accumulator < 0) w->accumulator = 0;

    dAllocateODEDataForThread(dAllocateMaskAll);
    int32_t result = RC_OK;
    /* The frame time the animation moved over; a tiny dt that only tips the accumulator over a
     * substep must not turn a frame's displacement into a huge velocity. */
    float frame_time = fmaxf(dt, 0.5f * (float)(n * h));
    for (int32_t i = 0; i < w->character_count; ++i) rc_controller_begin_step(w->characters[i], n, frame_time);
    for (int32_t s = 0; s < n; ++s) {
        for (int32_t i = 0; i < w->character_count; ++i) {
            rc_character* c = w->characters[i];
            c->ground_contacts = 0;
            c->legs_touching = 0;
            c->kinematic_push = 0.0f;
            memset(c->overlap_seen, 0, sizeof c->overlap_seen);
            rc_controller_pre_substep(c, s, n, (float)h);
        }
        dSpaceCollide(w->space, w, near_callback);
        for (int32_t i = 0; i < w->character_count; ++i) { /* pairs that parted are solved again */
            rc_character* c = w->characters[i];
            for (int b = 0; b < RC_BODY_COUNT; ++b) c->start_overlap[b] &= c->overlap_seen[b];
        }
        for (int32_t i = 0; i < w->character_count; ++i) rc_controller_apply(w->characters[i], (float)h);
        /* The solver shuffles constraints from a seed per island (patched ODE): set per step for
         * replay, whichever thread steps the world. */
        dWorldSetIslandSeed(w->ode_world, w->def.seed + (unsigned long)w->substeps);
        w->ode_error = 0;
        if (w->inject_ode_debug) { /* what an internal assertion of ODE's does, for the tests */
            w->inject_ode_debug = 0;
            dDebug(0, "injected internal error (test)");
        }
        if (!dWorldQuickStep(w->ode_world, h)) result = rc_fail(RC_ERR_OUT_OF_MEMORY, "ODE step ran out of memory");
        dJointGroupEmpty(w->contact_group);
        w->substeps += 1;
        w->time = (double)w->substeps * h;
        int32_t ode_failed = w->ode_error;
        if (ode_failed) result = rc_fail(RC_ERR_INTERNAL, "%s (simulated characters were reset to their target pose)", w->ode_message);
        for (int32_t i = 0; i < w->character_count; ++i) {
            rc_character* c = w->characters[i];
            if (ode_failed && c->dynamic) {
                rc_controller_reset(c, 1);
                continue;
            }
            if (!rc_character_is_finite(c)) {
                rc_controller_reset(c, 1);
                if (result != RC_ERR_INTERNAL)
                    result = rc_fail(RC_ERR_SIMULATION, "character %d produced non-finite state and was reset to its target pose",
                                     (int)c->index1);
                rc_log(RC_LOG_ERROR, "%s", rc_last_error());
                continue;
            }
            rc_controller_post_substep(c, (float)h);
        }
    }
    for (int32_t i = 0; i < w->character_count; ++i) rc_controller_end_step(w->characters[i]);
    if (out_substeps) *out_substeps = n;
    return result;
}
