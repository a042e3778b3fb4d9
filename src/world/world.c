#include "world/world.h"

#include <math.h>
#include <stdarg.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "core/atomic.h"
#include "core/error.h"
#include "core/task_pool.h"
#include "core/handles.h"
#include "math/pose_math.h"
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
    /* the first error of the step keeps its message (the handlers may run on several workers) */
    if (w && level == RC_LOG_ERROR && rc_atomic_add_i32(&w->ode_error_claim, 1) == 1) {
        snprintf(w->ode_message, sizeof w->ode_message, "ODE %s %d: %s", kind, errnum, text);
        rc_atomic_store_i32(&w->ode_error, 1);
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

/* Records the bodies a step moved, in order, for their geoms to be moved after (patched ODE:
 * the step itself must not touch the collision space all worlds share). */
static void body_moved(dBodyID b)
{
    rc_ode_slot* slot = dWorldGetData(dBodyGetWorld(b));
    /* (room is reserved for every body of a world before it steps: groups_settle, catch-up) */
    if (slot->moved_count < slot->moved_capacity) slot->moved[slot->moved_count++] = b;
}

/* The geoms of the bodies a world's step moved, on this thread, in the order it moved them. */
static void slot_move_geoms(rc_ode_slot* slot)
{
    for (int32_t i = 0; i < slot->moved_count; ++i)
        for (dGeomID g = dBodyGetFirstGeom(slot->moved[i]); g; g = dBodyGetNextGeom(g)) dGeomMoved(g);
}

/* An ODE world configured from the def, stepping with its own threading object: ODE's default
 * one is process-wide, and its job list would be shared by worlds stepped on different threads. */
static int32_t slot_init(rc_ode_slot* slot, const rc_world_def* def)
{
    slot->world = dWorldCreate();
    slot->threading = dThreadingAllocateSelfThreadedImplementation();
    if (!slot->world || !slot->threading) return rc_fail(RC_ERR_OUT_OF_MEMORY, "ODE world creation failed");
    dWorldSetStepThreadingImplementation(slot->world, dThreadingImplementationGetFunctions(slot->threading), slot->threading);
    dWorldSetGravity(slot->world, def->gravity[0], def->gravity[1], def->gravity[2]);
    dWorldSetERP(slot->world, def->erp);
    dWorldSetCFM(slot->world, def->cfm);
    dWorldSetQuickStepNumIterations(slot->world, def->solver_iterations);
    dWorldSetQuickStepW(slot->world, def->solver_sor);
    dWorldSetContactSurfaceLayer(slot->world, 0.001);
    dWorldSetContactMaxCorrectingVel(slot->world, 2.0);
    dWorldSetAutoDisableFlag(slot->world, 0);
    dWorldSetData(slot->world, slot);
    dWorldSetDeferGeomMoved(slot->world, 1);
    slot->ok = 1;
    return RC_OK;
}

static void slot_free(rc_ode_slot* slot)
{
    if (slot->world) dWorldDestroy(slot->world);
    if (slot->threading) dThreadingFreeImplementation(slot->threading); /* after the world that used it */
    free(slot->moved);
}

int32_t rc_world_acquire_slot(rc_world* w, dWorldID* out_world)
{
    *out_world = NULL;
    for (int32_t i = 0; i < w->slot_count; ++i) {
        if (!w->slots[i]->used) {
            w->slots[i]->used = 1;
            *out_world = w->slots[i]->world;
            return i;
        }
    }
    if (w->slot_count == w->slot_capacity) {
        int32_t cap = w->slot_capacity ? 2 * w->slot_capacity : 8;
        rc_ode_slot** p = realloc(w->slots, (size_t)cap * sizeof *p);
        if (!p) return rc_fail(RC_ERR_OUT_OF_MEMORY, "no memory for the world's character slots"), -1;
        w->slots = p;
        w->slot_capacity = cap;
    }
    rc_ode_slot* slot = calloc(1, sizeof *slot);
    if (!slot) return rc_fail(RC_ERR_OUT_OF_MEMORY, "no memory for a character slot"), -1;
    if (slot_init(slot, &w->def) != RC_OK) {
        slot_free(slot);
        free(slot);
        return -1;
    }
    slot->used = 1;
    w->slots[w->slot_count] = slot;
    *out_world = slot->world;
    return w->slot_count++;
}

void rc_world_release_slot(rc_world* w, int32_t slot)
{
    if (slot >= 0 && slot < w->slot_count) w->slots[slot]->used = 0;
}

void rc_world_set_gravity_internal(rc_world* w, const float g[3])
{
    w->def.gravity[0] = g[0], w->def.gravity[1] = g[1], w->def.gravity[2] = g[2];
    dWorldSetGravity(w->ode_world, g[0], g[1], g[2]);
    for (int32_t i = 0; i < w->slot_count; ++i) dWorldSetGravity(w->slots[i]->world, g[0], g[1], g[2]);
}

/* At least n contact groups (see rc_world.contact_groups); RC_ERR_OUT_OF_MEMORY if not. */
static int32_t ensure_contact_groups(rc_world* w, int32_t n)
{
    if (n > w->contact_group_capacity) {
        int32_t cap = w->contact_group_capacity ? 2 * w->contact_group_capacity : 4;
        while (cap < n) cap *= 2;
        dJointGroupID* p = realloc(w->contact_groups, (size_t)cap * sizeof *p);
        if (!p) return RC_ERR_OUT_OF_MEMORY;
        w->contact_groups = p;
        w->contact_group_capacity = cap;
    }
    while (w->contact_group_count < n) {
        dJointGroupID g = dJointGroupCreate(0);
        if (!g) return RC_ERR_OUT_OF_MEMORY;
        w->contact_groups[w->contact_group_count++] = g;
    }
    return RC_OK;
}

int32_t rc_world_build(rc_world* w, const rc_world_def* def)
{
    w->def = *def;
    w->space = dHashSpaceCreate(0);
    if (!w->space || ensure_contact_groups(w, 1) != RC_OK) return rc_fail(RC_ERR_OUT_OF_MEMORY, "ODE world creation failed");
    if (slot_init(&w->main_slot, def) != RC_OK) return RC_ERR_OUT_OF_MEMORY;
    w->ode_world = w->main_slot.world;
    w->threading = w->main_slot.threading;
    w->idle_enabled = 1;
    if (def->thread_count > 1 && !def->enqueue_task) {
        w->pool = rc_task_pool_create(def->thread_count);
        if (!w->pool) return rc_fail(RC_ERR_OUT_OF_MEMORY, "could not start %d worker threads", (int)def->thread_count - 1);
    }
    if (def->ground_enabled) w->ground = dCreatePlane(w->space, 0, 1, 0, def->ground_height);
    /* the query ray: never in the space, so it takes no part in a step */
    w->ray = dCreateRay(0, 1.0);
    if (!w->ray) return rc_fail(RC_ERR_OUT_OF_MEMORY, "ODE world creation failed (query ray)");
    dGeomRaySetFirstContact(w->ray, 0);
    dGeomRaySetBackfaceCull(w->ray, 0);
    dGeomRaySetClosestHit(w->ray, 1);
    if (def->contact_event_impulse > 0.0f) {
        w->feedback = calloc(RC_MAX_EVENT_FEEDBACK, sizeof *w->feedback);
        w->pending = calloc(RC_MAX_CONTACT_EVENTS, sizeof *w->pending);
        w->events = calloc(RC_MAX_CONTACT_EVENTS, sizeof *w->events);
        if (!w->feedback || !w->pending || !w->events)
            return rc_fail(RC_ERR_OUT_OF_MEMORY, "no memory for the world's contact events");
    }
    return RC_OK;
}

static void shape_free(rc_shape* s)
{
    /* the geom first (it refers to the data), then its body and data */
    if (s->geom) dGeomDestroy(s->geom);
    if (s->body) dBodyDestroy(s->body);
    if (s->heightfield) dGeomHeightfieldDataDestroy(s->heightfield);
    if (s->mesh) dGeomTriMeshDataDestroy(s->mesh);
    free(s->vertices);
    free(s->indices);
    free(s);
}

void rc_world_teardown(rc_world* w)
{
    for (int32_t i = 0; i < w->character_count; ++i) {
        rc_controller_release(w->characters[i]);
        rc_character_teardown(w->characters[i]);
        free(w->characters[i]);
    }
    for (int32_t i = 0; i < w->shape_count; ++i) shape_free(w->shapes[i]);
    free(w->shapes);
    if (w->ray) dGeomDestroy(w->ray);
    free(w->feedback);
    free(w->pending);
    free(w->events);
    for (int32_t i = 0; i < w->contact_group_count; ++i) dJointGroupDestroy(w->contact_groups[i]);
    free(w->contact_groups);
    if (w->space) dSpaceDestroy(w->space); /* destroys the ground and any geoms left */
    for (int32_t i = 0; i < w->slot_count; ++i) {
        slot_free(w->slots[i]);
        free(w->slots[i]);
    }
    free(w->slots);
    slot_free(&w->main_slot);
    rc_task_pool_destroy(w->pool);
    free(w->step_list);
    free(w->contacts);
    free(w->node_parent);
    free(w->node_slot);
    free(w->active);
    free(w->movers);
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
    for (int b = 0; b < RC_BODY_COUNT; ++b) dBodySetMovedCallback(c->body[b], body_moved);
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

/* A shape and the characters' bodies collide (react_c.h: layers). */
static int shape_meets_characters(const rc_world* w, const rc_shape* s)
{
    return (s->def.layer & w->def.character_collide_mask) != 0 && (s->def.collide_mask & RC_LAYER_CHARACTERS) != 0;
}

static int shape_moving(const rc_shape* s)
{
    return s->body && (s->lin[0] != 0.0f || s->lin[1] != 0.0f || s->lin[2] != 0.0f || s->ang[0] != 0.0f ||
                       s->ang[1] != 0.0f || s->ang[2] != 0.0f);
}

/* Watches a contact joint for contact events: character body ta against a shape or another
 * character's body. normal_to_a: the contact normal points toward a's body. */
static void watch_contact(rc_world* w, dJointID j, const dContactGeom* g, const rc_geom_tag* ta, rc_shape* sb,
                          const rc_geom_tag* tb, int a_is_body1, float sign)
{
    if (w->feedback_count >= RC_MAX_EVENT_FEEDBACK) return;
    rc_event_feedback* f = &w->feedback[w->feedback_count++];
    memset(f, 0, sizeof *f);
    f->c = ta->owner;
    f->body = ta->body;
    f->shape = sb;
    f->other = tb ? tb->owner : NULL;
    f->other_body = tb ? tb->body : -1;
    f->c_is_body1 = a_is_body1;
    for (int k = 0; k < 3; ++k) f->position[k] = (float)g->pos[k], f->normal[k] = sign * (float)g->normal[k];
    dJointSetFeedback(j, &f->fb);
}

/* ------------------------------------------------------------------------------------------ */
/* touch groups: characters (and the moving shapes between them) that touch step in one ODE world */

static int32_t group_find(rc_world* w, int32_t n)
{
    while (w->node_parent[n] != n) {
        w->node_parent[n] = w->node_parent[w->node_parent[n]];
        n = w->node_parent[n];
    }
    return n;
}

static void group_join(rc_world* w, int32_t a, int32_t b)
{
    a = group_find(w, a), b = group_find(w, b);
    if (a == b) return;
    if (a < b) w->node_parent[b] = a;
    else w->node_parent[a] = b;
}

static int reserve_contacts(rc_world* w, int32_t more)
{
    if (w->contact_count + more <= w->contact_capacity) return 1;
    int32_t cap = w->contact_capacity ? 2 * w->contact_capacity : 256;
    while (cap < w->contact_count + more) cap *= 2;
    rc_pending_contact* p = realloc(w->contacts, (size_t)cap * sizeof *p);
    if (!p) return 0;
    w->contacts = p;
    w->contact_capacity = cap;
    return 1;
}

static int reserve_moved(rc_ode_slot* slot, int32_t n)
{
    if (n <= slot->moved_capacity) return 1;
    int32_t cap = slot->moved_capacity ? slot->moved_capacity : 32;
    while (cap < n) cap *= 2;
    dBodyID* p = realloc(slot->moved, (size_t)cap * sizeof *p);
    if (!p) return 0;
    slot->moved = p;
    slot->moved_capacity = cap;
    return 1;
}

static void move_character(rc_character* c, dWorldID to);

/* Numbers this substep's nodes: the step's active characters, then the shapes. 0 when out of
 * memory. */
static int groups_begin(rc_world* w)
{
    int32_t na = w->active_count, n = na + w->shape_count;
    if (n > w->node_capacity) {
        int32_t cap = w->node_capacity ? w->node_capacity : 16;
        while (cap < n) cap *= 2;
        int32_t* p = realloc(w->node_parent, (size_t)cap * sizeof *p);
        if (!p) return 0;
        w->node_parent = p;
        p = realloc(w->node_slot, (size_t)cap * sizeof *p);
        if (!p) return 0;
        w->node_slot = p;
        w->node_capacity = cap;
    }
    for (int32_t i = 0; i < n; ++i) w->node_parent[i] = i, w->node_slot[i] = -1;
    for (int32_t i = 0; i < na; ++i) w->active[i]->node = i;
    for (int32_t k = 0; k < w->shape_count; ++k) w->shapes[k]->node = na + k;
    return 1;
}

/* Moves each character and moving shape into its group's ODE world (the lowest home slot among
 * the group's characters; the main world for a shape no character touches), and lists the
 * worlds to step in a fixed order: the main one, then the slots. Moving keeps each world's
 * lists in creation order, so the result does not depend on how often things moved. */
static int32_t groups_settle(rc_world* w)
{
    int32_t nc = w->active_count;
    for (int32_t i = 0; i < nc; ++i) {
        if (!w->active[i]->run) continue;
        int32_t r = group_find(w, i), slot = w->active[i]->home_slot;
        if (w->node_slot[r] < 0 || slot < w->node_slot[r]) w->node_slot[r] = slot;
    }
    w->main_slot.bodies = 0;
    w->main_slot.lod = 1;
    for (int32_t k = 0; k < w->slot_count; ++k) w->slots[k]->bodies = 0, w->slots[k]->lod = 1;
    for (int32_t i = 0; i < nc; ++i) {
        rc_character* c = w->active[i];
        if (!c->run) { /* alone in its own world, not stepped */
            move_character(c, w->slots[c->home_slot]->world);
            continue;
        }
        rc_ode_slot* t = w->slots[w->node_slot[group_find(w, i)]];
        move_character(c, t->world);
        t->bodies += RC_BODY_COUNT;
        t->lod = c->lod; /* one level for a world's characters (near_callback) */
    }
    for (int32_t k = 0; k < w->shape_count; ++k) {
        rc_shape* s = w->shapes[k];
        if (!s->body) continue;
        int32_t slot = w->node_slot[group_find(w, nc + k)];
        rc_ode_slot* t = slot >= 0 ? w->slots[slot] : &w->main_slot;
        if (dBodyGetWorld(s->body) != t->world) dBodyMoveToWorld(s->body, t->world);
        t->bodies += 1;
    }
    int32_t need = w->slot_count + 1;
    if (need > w->step_capacity) {
        rc_ode_slot** p = realloc(w->step_list, (size_t)need * sizeof *p);
        if (!p) return rc_fail(RC_ERR_OUT_OF_MEMORY, "no memory for the world's step list");
        w->step_list = p;
        w->step_capacity = need;
    }
    w->step_count = 0;
    if (w->main_slot.bodies > 0) w->step_list[w->step_count++] = &w->main_slot;
    for (int32_t k = 0; k < w->slot_count; ++k)
        if (w->slots[k]->bodies > 0) w->step_list[w->step_count++] = w->slots[k];
    for (int32_t k = 0; k < w->step_count; ++k) {
        rc_ode_slot* t = w->step_list[k];
        if (!reserve_moved(t, t->bodies)) return rc_fail(RC_ERR_OUT_OF_MEMORY, "no memory for the world's step");
        t->moved_count = 0;
    }
    return RC_OK;
}

typedef struct rc_step_task {
    rc_world* w;
    double h;
} rc_step_task;

/* Steps worlds [start, end) of the step list: they share no body or joint. */
static void step_worlds(int32_t start, int32_t end, uint32_t worker_index, void* context)
{
    (void)worker_index;
    rc_step_task* t = context;
    rc_world* outer = t_stepping_world;
    t_stepping_world = t->w; /* ODE's handlers report to it, on whichever thread */
    rc_log_hold();
    for (int32_t k = start; k < end; ++k) {
        rc_ode_slot* slot = t->w->step_list[k];
        slot->ok = dWorldQuickStep(slot->world, t->h * slot->lod) != 0;
    }
    rc_log_release();
    t_stepping_world = outer;
}

/* Runs the step list on the world's workers: the engine's callbacks, the built-in pool, or the
 * calling thread alone. */
static void run_steps(rc_world* w, double h)
{
    rc_step_task t = {w, h};
    int32_t n = w->step_count;
    if (w->def.thread_count <= 1 || n <= 1) {
        step_worlds(0, n, 0, &t);
    } else if (w->def.enqueue_task) {
        void* task = w->def.enqueue_task(step_worlds, n, 1, &t, w->def.user_task_context);
        if (task) w->def.finish_task(task, w->def.user_task_context);
    } else {
        void* task = rc_task_pool_enqueue(step_worlds, n, 1, &t, w->pool);
        rc_task_pool_finish(task, w->pool);
    }
    for (int32_t k = 0; k < n; ++k) slot_move_geoms(w->step_list[k]); /* world by world, in list order */
}

static void near_callback(void* data, dGeomID a, dGeomID b)
{
    rc_world* w = data;
    if (a == b) return;
    rc_geom_tag* ga = dGeomGetData(a);
    rc_geom_tag* gb = dGeomGetData(b);
    /* a geom's data: a character's tag, a shape's tag (owner NULL), or none (the ground plane) */
    rc_shape* sa = ga ? ga->shape : NULL;
    rc_shape* sb = gb ? gb->shape : NULL;
    rc_geom_tag* ta = sa ? NULL : ga;
    rc_geom_tag* tb = sb ? NULL : gb;
    if (!ta && !tb) return; /* the world's own pieces never collide with each other */
    if (sa && !shape_meets_characters(w, sa)) return;
    if (sb && !shape_meets_characters(w, sb)) return;
    if ((!ga || !gb) && !(w->def.character_collide_mask & RC_LAYER_DEFAULT)) return; /* the ground plane */
    dBodyID ba = dGeomGetBody(a), bb = dGeomGetBody(b);
    /* a character that sits out this substep (frozen, or between its coarse steps) is met as
     * static geometry */
    if (ta && !ta->owner->run) ba = 0;
    if (tb && !tb->owner->run) bb = 0;
    /* worlds step at one rate: of two characters at different levels of detail the coarser one
     * is met as static geometry by the finer one (and feels nothing), and a coarse character meets
     * moving shapes as static ones */
    if (ba && bb && ta && tb && ta->owner != tb->owner && ta->owner->lod != tb->owner->lod) {
        if (ta->owner->lod > tb->owner->lod) ba = 0;
        else bb = 0;
    }
    if (ta && sb && ta->owner->lod > 1) bb = 0;
    if (tb && sa && tb->owner->lod > 1) ba = 0;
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

    /* Bookkeeping first: ground contacts (the plane or any shape, where a contact's normal is
     * within RC_GROUND_NORMAL_MIN_Y of vertical: a wall or a crate's side is not ground, and a body
     * that leans on one has not fallen) and kinematic characters touched by dynamic bodies or by
     * moving kinematic shapes. */
    if (!ta != !tb) {
        int ground_like = 0;
        for (int i = 0; i < n; ++i) ground_like |= fabs(contact[i].geom.normal[1]) >= RC_GROUND_NORMAL_MIN_Y;
        rc_geom_tag* t = ta ? ta : tb;
        if (ground_like) t->owner->ground_contacts |= 1u << t->body;
    }
    if (ta && tb && ta->owner != tb->owner) {
        for (int i = 0; i < n; ++i) {
            float depth = (float)contact[i].geom.depth;
            if (!ta->owner->dynamic && dyn_b && depth > ta->owner->kinematic_push) ta->owner->kinematic_push = depth;
            if (!tb->owner->dynamic && dyn_a && depth > tb->owner->kinematic_push) tb->owner->kinematic_push = depth;
        }
    }
    if ((ta && sb && !ta->owner->dynamic && shape_moving(sb)) || (tb && sa && !tb->owner->dynamic && shape_moving(sa))) {
        rc_character* c = ta ? ta->owner : tb->owner;
        for (int i = 0; i < n; ++i) {
            float depth = (float)contact[i].geom.depth;
            if (depth > c->kinematic_push) c->kinematic_push = depth;
        }
    }
    if (!dyn_a && !dyn_b) return; /* nothing to solve between kinematic/static geoms */
    if (w->bookkeeping_only) return;

    /* bodies joined by a contact step in one ODE world: their touch groups join */
    if (ba && bb) {
        int32_t na = ta ? ta->owner->node : sa->node, nb = tb ? tb->owner->node : sb->node;
        group_join(w, na, nb);
    }
    if (!reserve_contacts(w, n)) return; /* out of memory: the pair is not solved this substep */
    float mu_a = ta ? geom_friction(ta) : sa ? sa->def.friction : w->def.ground_friction;
    float mu_b = tb ? geom_friction(tb) : sb ? sb->def.friction : w->def.ground_friction;
    float mu = sqrtf(mu_a * mu_b);
    /* A character's legs slide along each other: their contacts keep them from passing through
     * each other, and a swinging foot that meets the support foot or shin slides off it. With the
     * feet's friction a toe that met the support heel caught there and held the swing back while
     * the body fell forward over it (walk random 1157: a 26 N*s push on the forearm). */
    if (ta && tb && ta->owner == tb->owner && rc_legs_pair(ta->body, tb->body)) mu = 0.0f;
    /* contact events: a character's body against a shape or another character's body */
    int watch = w->feedback && ((ta && (sb || (tb && tb->owner != ta->owner))) || (tb && sa));
    for (int i = 0; i < n; ++i) {
        contact[i].surface.mode = dContactSoftERP | dContactSoftCFM | dContactApprox1;
        contact[i].surface.mu = mu;
        contact[i].surface.soft_erp = w->def.contact_erp;
        contact[i].surface.soft_cfm = w->def.contact_cfm;
        rc_pending_contact* pc = &w->contacts[w->contact_count++];
        pc->contact = contact[i];
        pc->a = ba, pc->b = bb;
        pc->watch_tag = NULL;
        pc->foot_owner = NULL;
        {
            const rc_geom_tag* ft = ta && dyn_a && (ta->body == RC_BODY_L_FOOT || ta->body == RC_BODY_R_FOOT) ? ta
                                  : tb && dyn_b && (tb->body == RC_BODY_L_FOOT || tb->body == RC_BODY_R_FOOT) ? tb : NULL;
            if (ft && !(ta && tb && ta->owner == tb->owner)) {
                pc->foot_owner = ft->owner;
                pc->foot_leg = ft->body == RC_BODY_R_FOOT;
                pc->foot_is_a = ft == ta;
            }
        }
        if (watch) { /* ODE's normal points toward geom a */
            pc->watch_tag = ta ? ta : tb;
            pc->watch_shape = ta ? sb : sa;
            pc->watch_other = ta ? tb : NULL;
            pc->watch_is_body1 = ta ? 1 : 0;
            pc->watch_sign = ta ? 1.0f : -1.0f;
        }
    }
}

/* Makes the substep's contacts into joints, each in the ODE world its bodies are in. */
static void make_contact_joints(rc_world* w)
{
    /* groups of RC_CONTACTS_PER_GROUP joints; with no memory for more groups the last one takes
     * the rest (and ODE empties it with a heap list, as it would one group) */
    int32_t groups = (w->contact_count + RC_CONTACTS_PER_GROUP - 1) / RC_CONTACTS_PER_GROUP;
    if (groups > w->contact_group_count && ensure_contact_groups(w, groups) != RC_OK) groups = w->contact_group_count;
    if (groups < 1) groups = 1;
    w->contact_groups_used = groups;
    for (int32_t i = 0; i < w->contact_count; ++i) {
        rc_pending_contact* pc = &w->contacts[i];
        dWorldID ow = dBodyGetWorld(pc->a ? pc->a : pc->b);
        if (pc->a && pc->b && dBodyGetWorld(pc->b) != ow) continue; /* cannot happen: they were grouped */
        int32_t g = i / RC_CONTACTS_PER_GROUP;
        dJointID j = dJointCreateContact(ow, w->contact_groups[g < groups ? g : groups - 1], &pc->contact);
        dJointAttach(j, pc->a, pc->b);
        if (pc->foot_owner) { /* the foot's load: the solver's force on it along the normal */
            rc_character* c = pc->foot_owner;
            if (c->foot_fb_stamp != w->substeps) {
                c->foot_fb_stamp = w->substeps;
                c->foot_fb_count[0] = c->foot_fb_count[1] = 0;
            }
            int32_t leg = pc->foot_leg, k = c->foot_fb_count[leg];
            if (k < RC_FOOT_FEEDBACK) {
                c->foot_fb_count[leg] = k + 1;
                dJointSetFeedback(j, &c->foot_fb[leg][k]);
                float sg = pc->foot_is_a ? 1.0f : -1.0f;
                for (int q = 0; q < 3; ++q) c->foot_fb_normal[leg][k][q] = sg * (float)pc->contact.geom.normal[q];
                c->foot_fb_mu[leg][k] = (float)pc->contact.surface.mu;
                /* ODE puts a body-less side second: the foot is the first body unless it was b
                 * beside a body a */
                c->foot_fb_first[leg][k] = pc->foot_is_a || !pc->a;
            }
        }
        if (pc->watch_tag)
            watch_contact(w, j, &pc->contact.geom, pc->watch_tag, pc->watch_shape, pc->watch_other, pc->watch_is_body1,
                          pc->watch_sign);
    }
    w->contact_count = 0;
}

/* The normal force on each foot and the friction it could give (mu times that force), summed
 * over the substep's contacts of the foot, from the solver's joint feedback. */
static void measure_foot_loads(rc_character* c, int32_t substep)
{
    for (int leg = 0; leg < 2; ++leg) {
        float load = 0.0f, grip = 0.0f;
        int32_t n = c->foot_fb_stamp == substep ? c->foot_fb_count[leg] : 0;
        for (int32_t k = 0; k < n; ++k) {
            const dReal* f = c->foot_fb_first[leg][k] ? c->foot_fb[leg][k].f1 : c->foot_fb[leg][k].f2;
            const float* nn = c->foot_fb_normal[leg][k];
            float fn = (float)(f[0] * nn[0] + f[1] * nn[1] + f[2] * nn[2]);
            if (!(fn > 0.0f)) continue; /* (a contact cannot pull; NaN too) */
            load += fn;
            grip += c->foot_fb_mu[leg][k] * fn;
        }
        c->foot_load[leg] = load;
        c->foot_grip[leg] = grip;
    }
    c->foot_fb_count[0] = c->foot_fb_count[1] = 0;
}

/* Sums this substep's watched contacts into the step's events. */
static void gather_contact_events(rc_world* w, float h)
{
    for (int32_t i = 0; i < w->feedback_count; ++i) {
        const rc_event_feedback* f = &w->feedback[i];
        float n1 = 0.0f, n2 = 0.0f;
        for (int k = 0; k < 3; ++k) {
            n1 += (float)f->fb.f1[k] * f->normal[k];
            n2 += (float)f->fb.f2[k] * f->normal[k];
        }
        float impulse = fmaxf(fabsf(n1), fabsf(n2)) * h;
        if (!rc_finitef(impulse) || impulse <= 0.0f) continue;
        rc_pending_event* e = NULL;
        for (int32_t k = 0; k < w->pending_count; ++k) {
            rc_pending_event* p = &w->pending[k];
            if (p->c == f->c && p->body == f->body && p->shape == f->shape && p->other == f->other &&
                p->other_body == f->other_body) {
                e = p;
                break;
            }
        }
        if (!e) {
            if (w->pending_count >= RC_MAX_CONTACT_EVENTS) continue;
            e = &w->pending[w->pending_count++];
            memset(e, 0, sizeof *e);
            e->c = f->c, e->body = f->body, e->shape = f->shape, e->other = f->other, e->other_body = f->other_body;
        }
        e->impulse += impulse;
        if (impulse > e->strongest) {
            e->strongest = impulse;
            memcpy(e->position, f->position, sizeof e->position);
            memcpy(e->normal, f->normal, sizeof e->normal);
        }
    }
    w->feedback_count = 0;
}

static void finish_contact_events(rc_world* w)
{
    w->event_count = 0;
    for (int32_t i = 0; i < w->pending_count; ++i) {
        const rc_pending_event* p = &w->pending[i];
        if (!(p->impulse > w->def.contact_event_impulse)) continue;
        rc_contact_event* e = &w->events[w->event_count++];
        memset(e, 0, sizeof *e);
        e->character.index1 = p->c->index1, e->character.generation = p->c->generation;
        e->body = p->body;
        if (p->shape) e->other_shape.index1 = p->shape->index1, e->other_shape.generation = p->shape->generation;
        if (p->other) e->other_character.index1 = p->other->index1, e->other_character.generation = p->other->generation;
        e->other_body = p->other_body;
        memcpy(e->position, p->position, sizeof e->position);
        memcpy(e->normal, p->normal, sizeof e->normal);
        e->impulse = p->impulse;
    }
    w->pending_count = 0;
}

/* ------------------------------------------------------------------------------------------ */
/* idle characters                                                                              */

#define RC_IDLE_BODY_REACH 0.4f /* m: a body's farthest point from its centre (a thigh, scaled up) */
#define RC_IDLE_MARGIN 0.5f     /* m: room beyond what the frame's motion reaches */

typedef struct rc_box { float lo[3], hi[3]; } rc_box;

static void box_empty(rc_box* b)
{
    for (int k = 0; k < 3; ++k) b->lo[k] = 1e30f, b->hi[k] = -1e30f;
}
static void box_add(rc_box* b, const float p[3])
{
    for (int k = 0; k < 3; ++k) b->lo[k] = fminf(b->lo[k], p[k]), b->hi[k] = fmaxf(b->hi[k], p[k]);
}
static void box_grow(rc_box* b, float r)
{
    for (int k = 0; k < 3; ++k) b->lo[k] -= r, b->hi[k] += r;
}
static int box_overlap(const rc_box* a, const rc_box* b)
{
    for (int k = 0; k < 3; ++k)
        if (a->hi[k] < b->lo[k] || b->hi[k] < a->lo[k]) return 0;
    return 1;
}

static int idle_candidate(const rc_character* c)
{
    return c->lod > 0 && !c->dynamic && c->phase == RC_PHASE_KINEMATIC && c->force_count == 0 && !c->sway.active && !c->hit.active &&
           !rc_foot_locks_any(c) && c->kinematic_push <= 0.0f;
}

static void set_geoms(rc_character* c, int on)
{
    if (c->geoms_off == !on) return;
    for (int b = 0; b < RC_BODY_COUNT; ++b) {
        if (on) dGeomEnable(c->geom[b]);
        else dGeomDisable(c->geom[b]);
    }
    c->geoms_off = !on;
}

static void move_character(rc_character* c, dWorldID to)
{
    if (c->ode_world == to) return;
    for (int b = 0; b < RC_BODY_COUNT; ++b) dBodyMoveToWorld(c->body[b], to);
    for (int j = 0; j < RC_JOINT_COUNT; ++j) {
        dJointMoveToWorld(c->joint[j], to);
        dJointMoveToWorld(c->motor[j], to);
    }
    c->ode_world = to;
}

/* Which kinematic characters sit out this step: nothing dynamic (another character's simulated
 * bodies) or moving (a kinematic shape with a velocity) comes within reach of where the
 * animation takes them over the frame (frame_time s). */
static int32_t decide_idle(rc_world* w, float frame_time)
{
    int32_t nc = w->character_count;
    if (nc > w->active_capacity) {
        rc_character** p = realloc(w->active, (size_t)nc * sizeof *p);
        if (!p) return rc_fail(RC_ERR_OUT_OF_MEMORY, "no memory for the world's step");
        w->active = p;
        w->active_capacity = nc;
    }
    int any_candidate = 0;
    for (int32_t i = 0; i < nc; ++i) {
        rc_character* c = w->characters[i];
        c->idle = w->idle_enabled && idle_candidate(c);
        any_candidate |= c->idle;
    }
    if (!any_candidate) goto apply;
    /* the boxes of what moves: other characters' simulated bodies, moving shapes */
    int32_t need = nc + w->shape_count, nm = 0;
    if (need > w->mover_capacity) {
        rc_box* p = realloc(w->movers, (size_t)need * sizeof *p);
        if (!p) return rc_fail(RC_ERR_OUT_OF_MEMORY, "no memory for the world's step");
        w->movers = p;
        w->mover_capacity = need;
    }
    for (int32_t j = 0; j < nc; ++j) {
        rc_character* d = w->characters[j];
        if (!d->dynamic || d->lod == 0) continue; /* a frozen one does not move */
        rc_box* db = &w->movers[nm++];
        box_empty(db);
        float vmax = 0.0f;
        for (int b = 0; b < RC_BODY_COUNT; ++b) {
            float p[3], v[3];
            rc_body_pos(d, b, p);
            rc_body_vel(d, b, v);
            box_add(db, p);
            vmax = fmaxf(vmax, sqrtf(v[0] * v[0] + v[1] * v[1] + v[2] * v[2]));
        }
        box_grow(db, RC_IDLE_BODY_REACH + vmax * frame_time + RC_IDLE_MARGIN);
    }
    for (int32_t k = 0; k < w->shape_count; ++k) {
        rc_shape* s = w->shapes[k];
        if (!shape_moving(s) || !shape_meets_characters(w, s)) continue;
        dReal aabb[6];
        dGeomGetAABB(s->geom, aabb);
        float lin = sqrtf(s->lin[0] * s->lin[0] + s->lin[1] * s->lin[1] + s->lin[2] * s->lin[2]);
        float ang = sqrtf(s->ang[0] * s->ang[0] + s->ang[1] * s->ang[1] + s->ang[2] * s->ang[2]);
        float size = 0.0f;
        for (int a = 0; a < 3; ++a) size = fmaxf(size, (float)(aabb[2 * a + 1] - aabb[2 * a]));
        if (!(size < 1e6f)) size = 1e6f; /* an unbounded plane */
        rc_box* sb = &w->movers[nm++];
        *sb = (rc_box){{(float)aabb[0], (float)aabb[2], (float)aabb[4]}, {(float)aabb[1], (float)aabb[3], (float)aabb[5]}};
        box_grow(sb, (lin + ang * size) * frame_time + RC_IDLE_MARGIN);
    }
    /* each candidate's box: where the animation takes its bodies over the frame */
    for (int32_t i = 0; i < nc && nm > 0; ++i) {
        rc_character* c = w->characters[i];
        if (!c->idle) continue;
        rc_box cb;
        box_empty(&cb);
        for (int b = 0; b < RC_BODY_COUNT; ++b) box_add(&cb, c->prev_bodies[b].position), box_add(&cb, c->target_bodies[b].position);
        box_grow(&cb, RC_IDLE_BODY_REACH);
        for (int32_t m = 0; m < nm && c->idle; ++m)
            if (box_overlap(&cb, &w->movers[m])) c->idle = 0;
    }
apply:
    w->active_count = 0;
    for (int32_t i = 0; i < nc; ++i) {
        rc_character* c = w->characters[i];
        c->run = 0;
        if (!c->idle && c->lod > 0) w->active[w->active_count++] = c;
        else move_character(c, w->slots[c->home_slot]->world); /* idle or frozen: alone, out of any stepped world */
        if (c->idle) {
            set_geoms(c, 0);
        } else {
            set_geoms(c, 1);
            c->stale = 0; /* this step places and steps it from its goal, as always */
        }
    }
    return RC_OK;
}

void rc_world_catch_up(rc_character* c)
{
    if (!c || !c->stale) return;
    rc_world* w = c->world;
    c->stale = 0;
    int32_t n = c->stale_n;
    const double h = w->def.substep;
    rc_world* outer = t_stepping_world;
    t_stepping_world = w;
    rc_log_hold();
    /* the step's last substep, as the step would have run it for this character */
    c->ground_contacts = 0;
    c->legs_touching = 0;
    c->kinematic_push = 0.0f;
    memset(c->overlap_seen, 0, sizeof c->overlap_seen);
    rc_controller_pre_substep(c, n - 1, n, (float)h);
    int was_off = c->geoms_off;
    set_geoms(c, 1);
    w->bookkeeping_only = 1;
    for (int b = 0; b < RC_BODY_COUNT; ++b) dSpaceCollide2(c->geom[b], (dGeomID)w->space, w, near_callback);
    w->bookkeeping_only = 0;
    for (int b = 0; b < RC_BODY_COUNT; ++b) c->start_overlap[b] &= c->overlap_seen[b];
    rc_ode_slot* slot = w->slots[c->home_slot];
    if (reserve_moved(slot, RC_BODY_COUNT)) {
        slot->moved_count = 0;
        dWorldSetIslandSeed(slot->world, w->def.seed + (unsigned long)c->stale_substep);
        dWorldQuickStep(slot->world, h);
        slot_move_geoms(slot);
    }
    rc_controller_update_state(c);
    rc_controller_end_step(c);
    if (was_off) set_geoms(c, 0);
    rc_log_release();
    t_stepping_world = outer;
}

void rc_world_catch_up_all(rc_world* w)
{
    for (int32_t i = 0; i < w->character_count; ++i) rc_world_catch_up(w->characters[i]);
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
    w->any_moving_shape = 0;
    for (int32_t k = 0; k < w->shape_count; ++k) w->any_moving_shape |= shape_moving(w->shapes[k]);
    for (int32_t i = 0; i < w->character_count; ++i)
        if (w->characters[i]->lod > 0) rc_controller_begin_step(w->characters[i], n, frame_time);
    if (n > 0 && decide_idle(w, frame_time) != RC_OK) n = 0;
    int32_t ran = 0;
    for (int32_t s = 0; s < n; ++s) {
        /* only the step's active characters (not idle, not frozen) take part in the substeps */
        for (int32_t i = 0; i < w->active_count; ++i) {
            rc_character* c = w->active[i];
            int32_t k = c->lod;
            c->run = k == 1 || (w->substeps + 1) % k == 0;
            if (c->ran_last) { /* contacts seen while it sat out count at its next step */
                c->ground_contacts = 0;
                c->legs_touching = 0;
                c->kinematic_push = 0.0f;
                memset(c->overlap_seen, 0, sizeof c->overlap_seen);
            }
            c->ran_last = c->run;
            /* a coarse step covers this substep and the k - 1 before it */
            if (c->run) rc_controller_pre_substep(c, s - (k - 1) > 0 ? s - (k - 1) : 0, n, (float)(k * h));
        }
        if (!groups_begin(w)) {
            result = rc_fail(RC_ERR_OUT_OF_MEMORY, "no memory for the world's touch groups");
            break;
        }
        /* with no character simulated in this substep (all idle, frozen or between coarse steps)
         * no pair can make a contact or a record: the pass is skipped */
        int any_run = 0;
        for (int32_t i = 0; i < w->active_count && !any_run; ++i) any_run = w->active[i]->run;
        if (any_run) dSpaceCollide(w->space, w, near_callback);
        int32_t settled = groups_settle(w);
        if (settled != RC_OK) {
            w->contact_count = 0;
            result = settled;
            break;
        }
        make_contact_joints(w);
        for (int32_t i = 0; i < w->active_count; ++i) { /* pairs that parted are solved again */
            rc_character* c = w->active[i];
            if (!c->run) continue;
            for (int b = 0; b < RC_BODY_COUNT; ++b) c->start_overlap[b] &= c->overlap_seen[b];
        }
        for (int32_t i = 0; i < w->active_count; ++i)
            if (w->active[i]->run) rc_controller_apply(w->active[i], (float)(w->active[i]->lod * h));
        /* The solver shuffles constraints from a seed per island (patched ODE): set per step for
         * replay, whichever thread steps the world. */
        for (int32_t k = 0; k < w->step_count; ++k) dWorldSetIslandSeed(w->step_list[k]->world, w->def.seed + (unsigned long)w->substeps);
        w->ode_error = 0;
        w->ode_error_claim = 0;
        if (w->inject_ode_debug) { /* what an internal assertion of ODE's does, for the tests */
            w->inject_ode_debug = 0;
            dDebug(0, "injected internal error (test)");
        }
        run_steps(w, h);
        for (int32_t k = 0; k < w->step_count; ++k)
            if (!w->step_list[k]->ok) result = rc_fail(RC_ERR_OUT_OF_MEMORY, "ODE step ran out of memory");
        if (w->feedback) gather_contact_events(w, (float)h);
        for (int32_t i = 0; i < w->active_count; ++i)
            if (w->active[i]->run) measure_foot_loads(w->active[i], w->substeps);
        for (int32_t g = 0; g < w->contact_groups_used; ++g) dJointGroupEmpty(w->contact_groups[g]);
        w->contact_groups_used = 0;
        w->substeps += 1;
        w->time = (double)w->substeps * h;
        int32_t ode_failed = w->ode_error;
        if (ode_failed) result = rc_fail(RC_ERR_INTERNAL, "%s (simulated characters were reset to their target pose)", w->ode_message);
        ran += 1;
        for (int32_t i = 0; i < w->active_count; ++i) {
            rc_character* c = w->active[i];
            if (!c->run) continue;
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
            rc_controller_post_substep(c, (float)(c->lod * h));
        }
    }
    for (int32_t i = 0; i < w->character_count; ++i) {
        rc_character* c = w->characters[i];
        if (c->idle) {
            /* what its post-substeps would have added up; the rest waits for rc_world_catch_up */
            for (int32_t s = 0; s < ran; ++s) c->state.phase_time += (float)h;
            c->idle = 0;
            c->stale = ran > 0;
            c->stale_n = n;
            c->stale_substep = w->substeps - 1;
            continue;
        }
        if (c->lod > 0) rc_controller_end_step(c);
    }
    if (w->feedback) finish_contact_events(w);
    if (out_substeps) *out_substeps = n;
    return result;
}

/* ------------------------------------------------------------------------------------------ */
/* shapes                                                                                      */

/* ODE capsules lie along their local Z; ours along Y (as the characters' limbs). */
static const float k_capsule_offset[4] = {-0.70710678f, 0.0f, 0.0f, 0.70710678f}; /* -90 deg about X */

static void quat_mul(const float a[4], const float b[4], float out[4])
{
    float r[4];
    r[0] = a[3] * b[0] + a[0] * b[3] + a[1] * b[2] - a[2] * b[1];
    r[1] = a[3] * b[1] - a[0] * b[2] + a[1] * b[3] + a[2] * b[0];
    r[2] = a[3] * b[2] + a[0] * b[1] - a[1] * b[0] + a[2] * b[3];
    r[3] = a[3] * b[3] - a[0] * b[0] - a[1] * b[1] - a[2] * b[2];
    memcpy(out, r, sizeof r);
}

void rc_shape_place(rc_shape* s, const float position[3], const float rotation[4], const float* lin, const float* ang)
{
    s->world->geometry_version += 1;
    memcpy(s->def.position, position, sizeof s->def.position);
    memcpy(s->def.rotation, rotation, sizeof s->def.rotation);
    if (s->def.type == RC_SHAPE_PLANE) return;
    for (int k = 0; k < 3; ++k) {
        s->lin[k] = lin ? lin[k] : 0.0f;
        s->ang[k] = ang ? ang[k] : 0.0f;
    }
    if (s->body) {
        dQuaternion q = {rotation[3], rotation[0], rotation[1], rotation[2]};
        dBodySetPosition(s->body, position[0], position[1], position[2]);
        dBodySetQuaternion(s->body, q);
        dBodySetLinearVel(s->body, s->lin[0], s->lin[1], s->lin[2]);
        dBodySetAngularVel(s->body, s->ang[0], s->ang[1], s->ang[2]);
        return;
    }
    float r[4];
    memcpy(r, rotation, sizeof r);
    if (s->def.type == RC_SHAPE_CAPSULE) quat_mul(rotation, k_capsule_offset, r);
    dQuaternion q = {r[3], r[0], r[1], r[2]};
    dGeomSetPosition(s->geom, position[0], position[1], position[2]);
    dGeomSetQuaternion(s->geom, q);
}

int32_t rc_world_add_shape_internal(rc_world* w, const rc_shape_def* def, rc_shape* s)
{
    w->geometry_version += 1;
    if (w->shape_count == w->shape_capacity) {
        int32_t cap = w->shape_capacity ? 2 * w->shape_capacity : 16;
        rc_shape** p = realloc(w->shapes, (size_t)cap * sizeof *p);
        if (!p) return rc_fail(RC_ERR_OUT_OF_MEMORY, "no memory for the world's shape list");
        w->shapes = p;
        w->shape_capacity = cap;
    }
    s->world = w;
    s->def = *def;
    s->def.heights = NULL, s->def.vertices = NULL, s->def.indices = NULL;
    s->tag.owner = NULL;
    s->tag.body = -1;
    s->tag.shape = s;
    switch (def->type) {
    case RC_SHAPE_BOX:
        s->geom = dCreateBox(w->space, 2 * def->half_extents[0], 2 * def->half_extents[1], 2 * def->half_extents[2]);
        break;
    case RC_SHAPE_SPHERE: s->geom = dCreateSphere(w->space, def->radius); break;
    case RC_SHAPE_CAPSULE: s->geom = dCreateCapsule(w->space, def->radius, 2 * def->half_height); break;
    case RC_SHAPE_PLANE: s->geom = dCreatePlane(w->space, def->normal[0], def->normal[1], def->normal[2], def->offset); break;
    case RC_SHAPE_HEIGHTFIELD: {
        float lo = def->heights[0], hi = def->heights[0];
        int32_t n = def->count_x * def->count_z;
        for (int32_t i = 1; i < n; ++i) lo = fminf(lo, def->heights[i]), hi = fmaxf(hi, def->heights[i]);
        s->heightfield = dGeomHeightfieldDataCreate();
        if (!s->heightfield) return rc_fail(RC_ERR_OUT_OF_MEMORY, "no memory for a heightfield");
        /* the heights are copied (bCopyHeightData); the grid is centred on the origin */
        dGeomHeightfieldDataBuildSingle(s->heightfield, def->heights, 1, (dReal)(def->count_x - 1) * def->cell_size_x,
                                        (dReal)(def->count_z - 1) * def->cell_size_z, def->count_x, def->count_z, 1.0, 0.0,
                                        1.0, 0);
        dGeomHeightfieldDataSetBounds(s->heightfield, lo, hi);
        s->geom = dCreateHeightfield(w->space, s->heightfield, 1);
        break;
    }
    case RC_SHAPE_MESH: {
        s->vertices = malloc((size_t)def->vertex_count * 3 * sizeof *s->vertices);
        s->indices = malloc((size_t)def->index_count * sizeof *s->indices);
        if (!s->vertices || !s->indices) return rc_fail(RC_ERR_OUT_OF_MEMORY, "no memory for a mesh's copy");
        memcpy(s->vertices, def->vertices, (size_t)def->vertex_count * 3 * sizeof *s->vertices);
        for (int32_t i = 0; i < def->index_count; ++i) s->indices[i] = (dTriIndex)def->indices[i];
        s->mesh = dGeomTriMeshDataCreate();
        if (!s->mesh) return rc_fail(RC_ERR_OUT_OF_MEMORY, "no memory for a mesh");
        dGeomTriMeshDataBuildSingle(s->mesh, s->vertices, 3 * sizeof(float), def->vertex_count, s->indices,
                                    def->index_count, 3 * sizeof(dTriIndex));
        s->geom = dCreateTriMesh(w->space, s->mesh, NULL, NULL, NULL);
        break;
    }
    default: return rc_fail(RC_ERR_INVALID_ARGUMENT, "unknown shape type %d", (int)def->type);
    }
    if (!s->geom) return rc_fail(RC_ERR_OUT_OF_MEMORY, "ODE could not create the shape");
    dGeomSetData(s->geom, &s->tag);
    if (def->kinematic) {
        s->body = dBodyCreate(w->ode_world);
        if (!s->body) return rc_fail(RC_ERR_OUT_OF_MEMORY, "ODE could not create the shape's body");
        dBodySetKinematic(s->body);
        dBodySetMovedCallback(s->body, body_moved);
        dGeomSetBody(s->geom, s->body);
        if (def->type == RC_SHAPE_CAPSULE) {
            dQuaternion q = {k_capsule_offset[3], k_capsule_offset[0], k_capsule_offset[1], k_capsule_offset[2]};
            dGeomSetOffsetQuaternion(s->geom, q);
        }
    }
    rc_shape_place(s, def->position, def->rotation, NULL, NULL);
    w->shapes[w->shape_count++] = s;
    return RC_OK;
}

/* Frees a shape that failed to be added (not in the list). */
void rc_shape_discard(rc_shape* s) { shape_free(s); }

void rc_world_remove_shape_internal(rc_world* w, rc_shape* s)
{
    w->geometry_version += 1;
    for (int32_t i = 0; i < w->shape_count; ++i) {
        if (w->shapes[i] == s) {
            memmove(&w->shapes[i], &w->shapes[i + 1], (size_t)(w->shape_count - i - 1) * sizeof *w->shapes);
            w->shape_count -= 1;
            break;
        }
    }
    shape_free(s);
}

/* ------------------------------------------------------------------------------------------ */
/* queries                                                                                     */

/* The nearest hit of the world's query ray (already set) against one geom. */
static int ray_geom(dGeomID ray, dGeomID g, const float dir[3], float* best, float pos[3], float normal[3])
{
    dContactGeom cg[RC_MAX_CONTACTS_PER_PAIR];
    int n = dCollide(ray, g, RC_MAX_CONTACTS_PER_PAIR, cg, sizeof cg[0]);
    int found = 0;
    for (int i = 0; i < n; ++i) {
        float d = (float)cg[i].depth;
        if (!(d >= 0.0f) || !(d < *best)) continue;
        float nn[3] = {(float)cg[i].normal[0], (float)cg[i].normal[1], (float)cg[i].normal[2]};
        float len = sqrtf(nn[0] * nn[0] + nn[1] * nn[1] + nn[2] * nn[2]);
        if (!(len > 0.0f) || !rc_finitef(len)) continue;
        float side = nn[0] * dir[0] + nn[1] * dir[1] + nn[2] * dir[2] > 0.0f ? -1.0f : 1.0f; /* facing the ray */
        for (int k = 0; k < 3; ++k) pos[k] = (float)cg[i].pos[k], normal[k] = side * nn[k] / len;
        *best = d;
        found = 1;
    }
    return found;
}

#define RAY_LAYERS 0     /* shapes with layer & mask; the plane with RC_LAYER_DEFAULT in mask */
#define RAY_GROUND 1     /* shapes that collide with characters; the plane always */

/* The point is inside the (solid) shape: a box, sphere or capsule. */
static int starts_inside(const rc_shape* s, const float p[3])
{
    switch (s->def.type) {
    case RC_SHAPE_BOX: return dGeomBoxPointDepth(s->geom, p[0], p[1], p[2]) > 0;
    case RC_SHAPE_SPHERE: return dGeomSpherePointDepth(s->geom, p[0], p[1], p[2]) > 0;
    case RC_SHAPE_CAPSULE: return dGeomCapsulePointDepth(s->geom, p[0], p[1], p[2]) > 0;
    default: return 0;
    }
}

static int32_t cast(rc_world* w, const float origin[3], const float dir[3], float max_distance, uint32_t mask,
                    int mode, float out_pos[3], float out_normal[3], float* out_distance, rc_shape** out_shape,
                    rc_character** out_character, int32_t* out_body)
{
    dGeomRaySetLength(w->ray, max_distance);
    dGeomRaySet(w->ray, origin[0], origin[1], origin[2], dir[0], dir[1], dir[2]);
    /* the ground is what is under a point: seen from above only (ODE reports the far side of a
     * solid the ray starts in, and a mesh's triangles from behind) */
    dGeomRaySetBackfaceCull(w->ray, mode == RAY_GROUND);
    float best = max_distance * 1.0000001f + 1e-6f;
    int32_t found = 0;
    *out_shape = NULL, *out_character = NULL, *out_body = -1;
    if (w->ground && mode == RAY_LAYERS && (mask & RC_LAYER_DEFAULT)) {
        if (ray_geom(w->ray, w->ground, dir, &best, out_pos, out_normal)) found = 1;
    }
    for (int32_t i = 0; i < w->shape_count; ++i) {
        rc_shape* s = w->shapes[i];
        int take = mode == RAY_LAYERS ? (s->def.layer & mask) != 0 : shape_meets_characters(w, s) && !starts_inside(s, origin);
        if (!take) continue;
        if (ray_geom(w->ray, s->geom, dir, &best, out_pos, out_normal)) {
            found = 1;
            *out_shape = s;
        }
    }
    if (mode == RAY_LAYERS && (mask & RC_LAYER_CHARACTERS)) {
        for (int32_t i = 0; i < w->character_count; ++i) {
            rc_character* c = w->characters[i];
            for (int32_t b = 0; b < RC_BODY_COUNT; ++b) {
                if (ray_geom(w->ray, c->geom[b], dir, &best, out_pos, out_normal)) {
                    found = 1;
                    *out_shape = NULL, *out_character = c, *out_body = b;
                }
            }
        }
    }
    if (found && best > max_distance) best = max_distance;
    *out_distance = found ? best : 0.0f;
    return found;
}

int32_t rc_world_ray(rc_world* w, const float origin[3], const float dir[3], float max_distance, uint32_t mask,
                     float out_pos[3], float out_normal[3], float* out_distance, rc_shape** out_shape,
                     rc_character** out_character, int32_t* out_body)
{
    return cast(w, origin, dir, max_distance, mask, RAY_LAYERS, out_pos, out_normal, out_distance, out_shape,
                out_character, out_body);
}

int32_t rc_world_ground_at(const rc_world* cw, float x, float z, float y_from, float* out_y, float out_normal[3])
{
    rc_world* w = (rc_world*)cw; /* only the query ray changes */
    int32_t found = 0;
    float y = rc_world_ground_y(w), n[3] = {0.0f, 1.0f, 0.0f};
    if (w->ground && (w->def.character_collide_mask & RC_LAYER_DEFAULT)) found = 1; /* exactly the plane's height */
    if (w->shape_count > 0) {
        const float origin[3] = {x, y_from, z}, down[3] = {0.0f, -1.0f, 0.0f};
        float pos[3], normal[3], dist;
        rc_shape* s;
        rc_character* c;
        int32_t body;
        if (cast(w, origin, down, 2e5f, 0u, RAY_GROUND, pos, normal, &dist, &s, &c, &body) && (!found || pos[1] > y)) {
            y = pos[1];
            memcpy(n, normal, sizeof n);
            found = 1;
        }
    }
    if (out_y) *out_y = y;
    if (out_normal) memcpy(out_normal, n, sizeof n);
    return found;
}

int32_t rc_world_ground_velocity(const rc_world* cw, float x, float z, float y_from, float out_vel[3])
{
    rc_world* w = (rc_world*)cw;
    out_vel[0] = out_vel[1] = out_vel[2] = 0.0f;
    if (w->shape_count == 0) return 0;
    const float origin[3] = {x, y_from, z}, down[3] = {0.0f, -1.0f, 0.0f};
    float pos[3], normal[3], dist;
    rc_shape* s;
    rc_character* c;
    int32_t body;
    if (!cast(w, origin, down, 2e5f, 0u, RAY_GROUND, pos, normal, &dist, &s, &c, &body) || !s || !s->body) return 0;
    if (w->ground && (w->def.character_collide_mask & RC_LAYER_DEFAULT) && pos[1] <= rc_world_ground_y(w)) return 0;
    dVector3 v;
    dBodyGetPointVel(s->body, pos[0], pos[1], pos[2], v);
    for (int k = 0; k < 3; ++k) out_vel[k] = (float)v[k];
    return 1;
}
