#include "reaction/hit.h"

#include <math.h>
#include <string.h>

#include "character/character.h"
#include "math/pose_math.h"

/* How long the upper body is simulated after a hit, and how long it blends back (s). */
#define RC_HIT_TIME 0.6f
#define RC_HIT_BLEND 0.3f
/* The upper body's drives go slack at the hit to this fraction of their gains and firm up again
 * over RC_HIT_TIME (a hit is felt before the muscles take it). */
#define RC_HIT_GAIN 0.25f

/* the joints whose child an upper-body hit simulates */
int32_t rc_hit_joint(const rc_character* c, int32_t j) { return (RC_HIT_BODIES >> c->desc.joints[j].child) & 1u; }

int32_t rc_hit_wanted(const rc_character* c, int32_t body)
{
    return c->params.upper_body_hits && !c->dynamic && c->phase == RC_PHASE_KINEMATIC && body >= 0 && body < RC_BODY_COUNT &&
           ((RC_HIT_BODIES >> body) & 1u);
}

static void set_simulated(rc_character* c, uint32_t bodies)
{
    for (int32_t b = 0; b < RC_BODY_COUNT; ++b) {
        int want = (bodies >> b) & 1u, is = (c->sim_bodies >> b) & 1u;
        if (want != is) rc_character_set_body_dynamic(c, b, want);
    }
    c->sim_bodies = bodies;
}

void rc_hit_begin(rc_character* c, int32_t body)
{
    rc_hit* h = &c->hit;
    if (!h->active || h->releasing) {
        /* the bodies go on from where they are with the animation's velocities (the kinematic
         * bodies carry them) */
        rc_pose now;
        rc_character_bodies_to_pose(c, &now);
        rc_character_pose_angles(c, &now, h->anim);
        set_simulated(c, RC_HIT_BODIES);
        h->active = 1;
        h->releasing = 0;
        h->blend = 0.0f;
    }
    h->time = 0.0f;
    h->armed = 1;
    float p[3];
    rc_body_pos(c, body, p);
    rc_character_push_event(c, RC_EVENT_HIT, body, p);
}

void rc_hit_force_added(rc_character* c, int32_t body, const float force[3], const float local_point[3], float duration)
{
    rc_hit* h = &c->hit;
    if (!h->armed) return;
    h->armed = 0;
    if (h->force_count == RC_HIT_MAX_FORCES) return; /* the oldest ones are still acting; this one moves the sway only */
    rc_hit_force* f = &h->forces[h->force_count++];
    f->body = body;
    memcpy(f->force, force, sizeof f->force);
    memcpy(f->local_point, local_point, sizeof f->local_point);
    f->remaining = duration;
}

void rc_hit_begin_step(rc_character* c, const rc_pose* anim, float dt)
{
    rc_hit* h = &c->hit;
    if (!h->active) return;
    float angles[RC_JOINT_COUNT][2];
    rc_character_pose_angles(c, anim, angles);
    for (int32_t j = 0; j < RC_JOINT_COUNT; ++j)
        for (int k = 0; k < 2; ++k) h->anim_rate[j][k] = dt > 0.0f ? (angles[j][k] - h->anim[j][k]) / dt : 0.0f;
    memcpy(h->anim, angles, sizeof angles);
    if (h->releasing) {
        h->blend += dt / RC_HIT_BLEND;
        if (h->blend >= 1.0f) rc_hit_clear(c);
        return;
    }
    h->time += dt;
    if (h->time < RC_HIT_TIME || h->force_count > 0) return;
    /* back to the animation: the simulated pose's difference from it fades out (the animation
     * goes on under it), from this frame's start */
    rc_pose p;
    rc_character_bodies_to_pose(c, &p);
    for (int32_t j = 0; j < RC_JOINT_COUNT; ++j) {
        float inv[4];
        rc_qconj(anim->joint_rotations[j], inv);
        rc_qmul(inv, p.joint_rotations[j], h->from[j]);
    }
    uint32_t was = c->sim_bodies;
    set_simulated(c, 0u);
    h->releasing = 1;
    h->blend = 0.0f;
    /* this frame's motion of those bodies starts where they are */
    rc_transform now[RC_BODY_COUNT];
    rc_character_read_bodies(c, now);
    for (int32_t b = 0; b < RC_BODY_COUNT; ++b)
        if ((was >> b) & 1u) c->prev_bodies[b] = now[b];
}

void rc_hit_apply(rc_character* c, float hstep)
{
    rc_hit* h = &c->hit;
    for (int32_t j = 0; j < RC_JOINT_COUNT; ++j) {
        if (!rc_hit_joint(c, j)) continue;
        memcpy(c->hold[j], h->anim[j], sizeof c->hold[j]);
        memcpy(c->hold_rate[j], h->anim_rate[j], sizeof c->hold_rate[j]); /* the drives follow the moving animation */
    }
    c->gain_scale = RC_HIT_GAIN + (1.0f - RC_HIT_GAIN) * fminf(1.0f, h->time / RC_HIT_TIME);
    rc_character_apply_pd(c, hstep);
    c->gain_scale = 1.0f;
    memset(c->hold_rate, 0, sizeof c->hold_rate);
    int32_t kept = 0;
    for (int32_t i = 0; i < h->force_count; ++i) {
        rc_hit_force* f = &h->forces[i];
        float share = f->remaining >= hstep ? 1.0f : f->remaining / hstep;
        if ((c->sim_bodies >> f->body) & 1u)
            dBodyAddForceAtRelPos(c->body[f->body], share * f->force[0], share * f->force[1], share * f->force[2], f->local_point[0],
                                  f->local_point[1], f->local_point[2]);
        f->remaining -= hstep;
        if (f->remaining > 1e-7f) h->forces[kept++] = *f;
    }
    h->force_count = kept;
}

void rc_hit_output(const rc_character* c, rc_pose* out)
{
    const rc_hit* h = &c->hit;
    if (!h->active) return;
    if (!h->releasing) {
        rc_pose p;
        rc_character_bodies_to_pose(c, &p);
        for (int32_t j = 0; j < RC_JOINT_COUNT; ++j)
            if (rc_hit_joint(c, j)) memcpy(out->joint_rotations[j], p.joint_rotations[j], sizeof p.joint_rotations[j]);
        return;
    }
    float w = fminf(1.0f, h->blend), s = w * w * (3.0f - 2.0f * w);
    const float id[4] = {0.0f, 0.0f, 0.0f, 1.0f};
    for (int32_t j = 0; j < RC_JOINT_COUNT; ++j) {
        if (!rc_hit_joint(c, j)) continue;
        float d[4], q[4];
        rc_qslerp(h->from[j], id, s, d);
        rc_qmul(out->joint_rotations[j], d, q);
        memcpy(out->joint_rotations[j], q, sizeof q);
    }
}

void rc_hit_clear(rc_character* c)
{
    set_simulated(c, 0u);
    memset(&c->hit, 0, sizeof c->hit);
}
