#include "reaction/sway.h"

#include <math.h>
#include <string.h>

#include "character/character.h"
#include "math/pose_math.h"
#include "reaction/foot_lock.h"
#include "reaction/ground.h"

#define RC_SWAY_OMEGA 4.0f   /* rad/s: the sway's return (critically damped: settled in about 1.5 s, two or three steps) */
#define RC_SWAY_LEAN 0.3f    /* rad of trunk lean (at the waist) per m/s of sway */
#define RC_SWAY_LEAN_MAX 0.15f /* rad */
#define RC_SWAY_MOVING 0.3f  /* m/s: the animation's speed from which it counts as moving */
#define RC_SWAY_RUN_FROUDE 0.5f /* v^2 / (g L) of the walk-run transition: above it absorb_limit grows with v */

static float horizontal(const float v[3]) { return sqrtf(v[0] * v[0] + v[2] * v[2]); }

/* The linear inverted pendulum's rate sqrt(g / h) for the animation's centre of mass. */
static float lip_omega(const rc_character* c)
{
    float h = 0.55f * c->def.height; /* a standing body's centre of mass */
    return sqrtf(fmaxf(rc_ground_gravity(c), 0.1f) / h);
}

/* The animation's gait speed: its COM's horizontal speed, the least over the last three frames
 * (a jump of the clip or of its alignment is one frame's difference, not a gait). */
static float gait_speed(const rc_character* c) { return fminf(c->kin_speeds[0], fminf(c->kin_speeds[1], c->kin_speeds[2])); }

int32_t rc_sway_absorbs(const rc_character* c, const float force[3], float duration)
{
    if (c->dynamic || c->params.absorb_limit <= 0.0f || c->phase == RC_PHASE_FALLEN) return 0;
    float speed = gait_speed(c);
    if (speed < RC_SWAY_MOVING) return 0; /* a standing body steps for real */
    /* the momentum still to come: this force and the ones acting */
    float v[3] = {c->sway.vel[0] + force[0] * duration / c->def.mass, 0.0f, c->sway.vel[2] + force[2] * duration / c->def.mass};
    for (int32_t i = 0; i < c->force_count; ++i) {
        const rc_timed_force* f = &c->forces[i];
        v[0] += f->force[0] * f->remaining / c->def.mass;
        v[2] += f->force[2] * f->remaining / c->def.mass;
    }
    float w = lip_omega(c);
    float cp[3] = {c->sway.offset[0] + v[0] / w, 0.0f, c->sway.offset[2] + v[2] / w};
    /* Above the walk-run transition (a Froude number v^2 / (g L) of 0.5, L the leg's length) the
     * strides grow with the speed, and so does the push the next footfalls take in. */
    float limit = c->params.absorb_limit * c->def.height / 1.75f;
    const float L = c->desc.dims.thigh + c->desc.dims.shin + c->desc.dims.ankle_height;
    const float v_run = sqrtf(RC_SWAY_RUN_FROUDE * fmaxf(rc_ground_gravity(c), 0.1f) * L);
    if (speed > v_run) limit *= speed / v_run;
    return horizontal(cp) <= limit;
}

void rc_sway_take(rc_character* c)
{
    if (!c->sway.active) {
        c->sway.active = 1;
        if (c->params.foot_locks) rc_foot_locks_hold_planted(c);
    }
    c->target_cache_valid = 0;
    rc_character_push_event(c, RC_EVENT_ABSORBED, 1, c->state.com);
}

void rc_sway_clear(rc_character* c)
{
    memset(&c->sway, 0, sizeof c->sway);
    c->target_cache_valid = 0;
}

void rc_sway_advance(rc_character* c, float dt)
{
    rc_sway* s = &c->sway;
    if (!s->active || dt <= 0.0f) return;
    /* the forces acting push the sway (their momentum, spread over the frame) */
    int32_t kept = 0;
    for (int32_t i = 0; i < c->force_count; ++i) {
        rc_timed_force* f = &c->forces[i];
        float share = fminf(f->remaining, dt);
        s->vel[0] += f->force[0] * share / c->def.mass;
        s->vel[2] += f->force[2] * share / c->def.mass;
        f->remaining -= dt;
        if (f->remaining > 1e-7f) c->forces[kept++] = *f;
    }
    c->force_count = kept;
    /* the gait brings the body back under the animation: a critically damped return */
    const float w = RC_SWAY_OMEGA;
    for (int k = 0; k < 3; k += 2) {
        s->vel[k] += (-w * w * s->offset[k] - 2.0f * w * s->vel[k]) * dt;
        s->offset[k] += s->vel[k] * dt;
    }
    c->target_cache_valid = 0;
    if (c->force_count == 0 && horizontal(s->offset) < 0.002f && horizontal(s->vel) < 0.01f) {
        memset(s, 0, sizeof *s);
        rc_character_push_event(c, RC_EVENT_ABSORBED, 0, c->state.com);
    }
}

void rc_sway_apply(const rc_character* c, rc_pose* pose)
{
    const rc_sway* s = &c->sway;
    if (!s->active) return;
    pose->root_position[0] += s->offset[0];
    pose->root_position[2] += s->offset[2];
    /* the trunk leans at the waist the way the sway throws it, about the horizontal axis across
     * its motion (a world turn taken into the pelvis's frame) */
    float sp = horizontal(s->vel);
    if (sp < 1e-4f) return;
    float axis[3] = {s->vel[2] / sp, 0.0f, -s->vel[0] / sp}, q[4], inv[4], t[4];
    rc_quat_axis_angle(axis, fminf(RC_SWAY_LEAN * sp, RC_SWAY_LEAN_MAX), q);
    const float* r = pose->root_rotation;
    rc_qconj(r, inv);
    rc_qmul(inv, q, t);
    rc_qmul(t, r, t);
    float* waist = pose->joint_rotations[RC_JOINT_WAIST];
    rc_qmul(t, waist, waist);
}
