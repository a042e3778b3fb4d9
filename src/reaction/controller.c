#include "reaction/controller.h"

#include <math.h>
#include <string.h>

#include "character/leg_ik.h"
#include "core/error.h"
#include "math/pose_math.h"
#include "reaction/foot_lock.h"
#include "reaction/getting_up.h"
#include "reaction/hit.h"
#include "reaction/ground.h"
#include "reaction/leg_clearance.h"
#include "reaction/stepping.h"

/* At an activation a foot in the air that the joints' projection of the shown pose moves by more
 * than this (m, for 1.75 m) is put back by leg IK within the joints, as a planted one always is. */
#define RC_ACTIVATION_FOOT_SLACK 0.01f
/* A body whose animated velocity changes faster than this from one target to the next has jumped
 * (a clip's loop seam, a teleport): that frame's velocities are not the motion's (m/s^2, rad/s^2). */
#define RC_KIN_JUMP_ACCEL 300.0f
#define RC_KIN_JUMP_ANG_ACCEL 1800.0f
/* the pelvis does not spin like a foot: a turn of its rate faster than this is a jump (rad/s^2;
 * 5 rad/s from one 60 Hz frame to the next) */
#define RC_KIN_JUMP_ROOT_ANG_ACCEL 300.0f
/* The ground correction of the animation (ground_offset) moves at most this fast (m/s), ignores
 * errors below RC_GROUND_DEADBAND (m) and reaches RC_GROUND_REACH of the height at most. */
#define RC_GROUND_RATE 0.5f
#define RC_GROUND_DEADBAND 0.005f
#define RC_GROUND_REACH 0.1f
/* A swinging foot of the animation keeps its sole this far above the ground (m, for 1.75 m). */
#define RC_SWING_CLEARANCE 0.015f

/* A kinematic character starts to react when a dynamic body pushes into it this deep (m). */
#define RC_KINEMATIC_PUSH_DEPTH 0.002f
/* the gap blending keeps between the legs (at most params.leg_clearance) */
static float blend_leg_gap(const rc_character* c) { return fminf(0.003f, c->params.leg_clearance); }
/* At activation the legs start this many blend gaps apart (see rc_controller_activate). */
#define RC_ACTIVATION_LEG_GAP 10.0f
/* a bare activation's joint rates fade out over a frame (rc_controller_carry_rates) */
#define RC_CARRY_RATE_TIME (1.0f / 60.0f)

static void interpolate(const rc_transform* a, const rc_transform* b, float t, rc_transform* out)
{
    /* a body that does not move stays bit-exactly where it is, whatever t (the frame split) */
    if (memcmp(a, b, sizeof *a) == 0) {
        *out = *a;
        return;
    }
    for (int k = 0; k < 3; ++k) out->position[k] = a->position[k] + t * (b->position[k] - a->position[k]);
    rc_qslerp(a->rotation, b->rotation, t, out->rotation);
}

static void mass_centre(const rc_character* c, const rc_transform t[RC_BODY_COUNT], float out[3])
{
    float m = 0;
    out[0] = out[1] = out[2] = 0;
    for (int i = 0; i < RC_BODY_COUNT; ++i) {
        for (int k = 0; k < 3; ++k) out[k] += c->desc.bodies[i].mass * t[i].position[k];
        m += c->desc.bodies[i].mass;
    }
    for (int k = 0; k < 3; ++k) out[k] /= m;
}

/* Caches of pure functions of a pose and the ground: a hit while the ground has not changed
 * (rc_ground_version) and the pose is the same to the bit. */
static int pose_key_hit(const rc_character* c, const rc_pose_key* k, const rc_pose* p)
{
    uint64_t version = 0;
    return rc_ground_version(c, &version) && k->valid && k->ground_version == version && memcmp(p, &k->pose, sizeof *p) == 0;
}

static void pose_key_store(const rc_character* c, rc_pose_key* k, const rc_pose* p)
{
    k->pose = *p;
    k->valid = rc_ground_version(c, &k->ground_version);
}

static int tilted(const float q[4]) { return q[0] != 0.0f || q[1] != 0.0f || q[2] != 0.0f; }

/* A planted foot's height above the ground under it, once turned onto that ground where it is
 * not level (tilt gets the turn, or zero): the lowest corner of the turned box, measured
 * vertically from the ground's plane there. Level ground: rc_ground_sole_height. */
static float planted_height(const rc_character* c, const rc_transform t[RC_BODY_COUNT], int32_t foot, float tilt[4],
                            const float* level)
{
    float n[3];
    const float* p = t[foot].position;
    float g = rc_ground_under_body(c, t, foot, n);
    memset(tilt, 0, 4 * sizeof(float));
    /* (level: the foot's rc_ground_sole_height when the caller has it already) */
    if ((n[0] == 0.0f && n[2] == 0.0f) || g <= RC_GROUND_NONE) return level ? *level : rc_ground_sole_height(c, t, foot);
    const float up[3] = {0.0f, 1.0f, 0.0f};
    float q[4];
    rc_quat_arc(up, n, tilt);
    rc_qmul(tilt, t[foot].rotation, q);
    const float* e = c->desc.bodies[foot].half_extents;
    float low = 1e9f;
    for (int i = 0; i < 8; ++i) {
        float v[3] = {(i & 1) ? e[0] : -e[0], (i & 2) ? e[1] : -e[1], (i & 4) ? e[2] : -e[2]}, w[3];
        rc_qrot(q, v, w);
        /* the corner's height over the ground's plane through (p.x, g, p.z), along +Y */
        float d = (n[0] * w[0] + n[1] * (p[1] + w[1] - g) + n[2] * w[2]) / fmaxf(n[1], 0.1f);
        if (d < low) low = d;
    }
    return low;
}

/* The animation has a foot planted: its contact flag says so, or, unknown, its sole (low, m
 * above the ground under it) is near the ground. */
static int anim_foot_planted(const rc_character* c, int32_t flag, float low)
{
    return flag == RC_CONTACT_ON || (flag == RC_CONTACT_UNKNOWN && fabsf(low) < 0.3f * (RC_GROUND_REACH * c->def.height));
}

/* The shift that stands the aligned animation's planted feet on the ground (the lower one on it),
 * or `keep` when no foot is planted (a run's flight keeps the shift it had). An animation whose
 * planted feet float or sink a little (a retargeted clip, a hand-made pose) would otherwise start
 * the physics with a drop or a pop. A foot counts as planted by its contact flag, or, unknown,
 * when it is near the ground. */
static float ground_shift(const rc_character* c, float keep)
{
    if (!c->params.ground_feet) return 0.0f;
    static const int32_t feet[2] = {RC_BODY_L_FOOT, RC_BODY_R_FOOT};
    const float reach = RC_GROUND_REACH * c->def.height;
    float lowest = 1e9f;
    rc_character* m = (rc_character*)c; /* a cache of a pure function of the pose and the ground */
    if (pose_key_hit(c, &c->shift_key, &c->aligned)) {
        lowest = c->shift_lowest;
    } else {
        rc_transform t[RC_BODY_COUNT];
        rc_character_pose_to_bodies(c, &c->aligned, t);
        for (int leg = 0; leg < 2; ++leg) {
            float tilt[4];
            float hgt = planted_height(c, t, feet[leg], tilt, NULL);
            if (anim_foot_planted(c, c->aligned.foot_contact[leg], hgt)) lowest = fminf(lowest, hgt);
        }
        pose_key_store(c, &m->shift_key, &c->aligned);
        m->shift_lowest = lowest;
    }
    if (lowest > 1e8f) return keep;
    if (lowest > reach || lowest < -reach || fabsf(lowest) < RC_GROUND_DEADBAND) return 0.0f;
    return -lowest;
}

/* The animation with the ground shift, before the feet are set on the ground. */
static void shifted_pose(const rc_character* c, rc_pose* out)
{
    *out = c->aligned;
    out->root_position[1] += c->ground_offset;
}

/* Each foot's lift: a planted foot onto the ground (a retargeted skeleton with unequal legs
 * stands one foot above the ground and the other in it), a foot the animation swings through
 * the air at least RC_SWING_CLEARANCE above it (a box foot where the capture had a heel grazes
 * the ground late in the swing, and a simulated foot that touches the ground at swing speed
 * trips the body). The lifts move at most twice RC_GROUND_RATE, so the switch between the two
 * at a heel strike or a toe-off is gradual. */
static void update_foot_lifts(rc_character* c, float dt, int snap)
{
    static const int32_t feet[2] = {RC_BODY_L_FOOT, RC_BODY_R_FOOT};
    float want[2] = {0.0f, 0.0f}, tilt[2][4] = {{0}};
    rc_pose p;
    if (c->params.ground_feet) shifted_pose(c, &p);
    /* a pure function of the shifted pose and the world's geometry: an animation that holds still
     * (a crowd standing) does not work it out again every frame */
    if (c->params.ground_feet && pose_key_hit(c, &c->lift_key, &p)) {
        memcpy(want, c->lift_want, sizeof want);
        memcpy(tilt, c->lift_tilt, sizeof tilt);
    } else if (c->params.ground_feet) {
        const float reach = RC_GROUND_REACH * c->def.height, clear = RC_SWING_CLEARANCE * c->def.height / 1.75f;
        rc_transform t[RC_BODY_COUNT];
        rc_character_pose_to_bodies(c, &p, t);
        for (int leg = 0; leg < 2; ++leg) {
            float low = rc_ground_sole_height(c, t, feet[leg]);
            int32_t flag = p.foot_contact[leg];
            if (anim_foot_planted(c, flag, low)) {
                low = planted_height(c, t, feet[leg], tilt[leg], &low);
                want[leg] = fabsf(low) <= reach && (fabsf(low) >= RC_GROUND_DEADBAND || tilted(tilt[leg])) ? -low : 0.0f;
                if (fabsf(low) > reach) memset(tilt[leg], 0, sizeof tilt[leg]);
            } else if (flag == RC_CONTACT_OFF) want[leg] = fmaxf(0.0f, clear - low);
        }
        pose_key_store(c, &c->lift_key, &p);
        memcpy(c->lift_want, want, sizeof want);
        memcpy(c->lift_tilt, tilt, sizeof tilt);
    }
    for (int leg = 0; leg < 2; ++leg) {
        float was = c->foot_lift[leg];
        if (snap) c->foot_lift[leg] = want[leg];
        else c->foot_lift[leg] += glm_clamp(want[leg] - was, -2.0f * RC_GROUND_RATE * dt, 2.0f * RC_GROUND_RATE * dt);
        if (c->foot_lift[leg] != was) c->target_cache_valid = 0;
        if (memcmp(c->foot_tilt[leg], tilt[leg], sizeof tilt[leg]) != 0) c->target_cache_valid = 0;
        memcpy(c->foot_tilt[leg], tilt[leg], sizeof tilt[leg]);
    }
}

static void update_ground_offset(rc_character* c, float dt, int snap)
{
    float want = ground_shift(c, c->ground_offset), was = c->ground_offset;
    if (snap) c->ground_offset = want;
    else c->ground_offset += glm_clamp(want - c->ground_offset, -RC_GROUND_RATE * dt, RC_GROUND_RATE * dt);
    if (c->ground_offset != was) c->target_cache_valid = 0;
    update_foot_lifts(c, dt, snap);
}

void rc_controller_target_pose(const rc_character* c, rc_pose* out)
{
    if (c->target_cache_valid) {
        *out = c->target_cache;
        return;
    }
    static const int32_t feet[2] = {RC_BODY_L_FOOT, RC_BODY_R_FOOT};
    shifted_pose(c, out);
    rc_sway_apply(c, out);
    if (fabsf(c->foot_lift[0]) > 1e-4f || fabsf(c->foot_lift[1]) > 1e-4f || tilted(c->foot_tilt[0]) || tilted(c->foot_tilt[1])) {
        rc_transform t[RC_BODY_COUNT];
        rc_character_pose_to_bodies(c, out, t);
        for (int leg = 0; leg < 2; ++leg) {
            if (fabsf(c->foot_lift[leg]) <= 1e-4f && !tilted(c->foot_tilt[leg])) continue;
            float p[3] = {t[feet[leg]].position[0], t[feet[leg]].position[1] + c->foot_lift[leg], t[feet[leg]].position[2]}, q[4];
            memcpy(q, t[feet[leg]].rotation, sizeof q);
            if (tilted(c->foot_tilt[leg])) rc_qmul(c->foot_tilt[leg], t[feet[leg]].rotation, q); /* onto a slope */
            rc_leg_ik_place(c, out, leg, p, q);
        }
    }
    rc_character* m = (rc_character*)c; /* a cache of a pure function of the state */
    m->target_cache = *out;
    m->target_cache_valid = 1;
}

static void target_pose(const rc_character* c, rc_pose* out) { rc_controller_target_pose(c, out); }

static float blend_weight(const rc_character* c)
{
    return c->params.blend_time > 0 ? fminf(1.0f, c->blend_elapsed / c->params.blend_time) : 1.0f;
}

void rc_controller_output_pose(const rc_character* c, rc_pose* out)
{
    switch (c->phase) {
    case RC_PHASE_KINEMATIC: {
        target_pose(c, out);
        int32_t locked = 0;
        if (rc_foot_locks_any(c)) {
            rc_pose anim = *out;
            locked = rc_foot_locks_apply(c, &anim, out, 1.0f);
        }
        /* a swaying gait keeps its legs apart (with room for the motion within a frame) */
        if (c->sway.active && blend_leg_gap(c) > 0.0f && locked != 3)
            rc_legs_clear_pose((rc_character*)c, out, 5.0f * blend_leg_gap(c), locked == 1 ? RC_RIGHT : locked == 2 ? RC_LEFT : -1);
        rc_hit_output(c, out); /* an upper-body hit's simulated (or blending) upper joints */
        break;
    }
    case RC_PHASE_BLENDING: {
        rc_pose to;
        target_pose(c, &to);
        float w = blend_weight(c);
        rc_stepping_blend_pose(c, &to, w, out);
        int32_t locked = rc_foot_locks_apply(c, &to, out, w);
        /* the legs kept apart, a locked leg staying where it stands */
        if (blend_leg_gap(c) > 0.0f && locked != 3)
            rc_legs_clear_pose((rc_character*)c, out, blend_leg_gap(c), locked == 1 ? RC_RIGHT : locked == 2 ? RC_LEFT : -1);
        break;
    }
    default: rc_character_bodies_to_pose(c, out); break;
    }
}

/* The bodies a kinematic (or blending) character follows this step: the output pose's. */
static void kinematic_goal(rc_character* c, rc_transform out[RC_BODY_COUNT])
{
    rc_pose p;
    rc_controller_output_pose(c, &p);
    rc_character_pose_to_bodies(c, &p, out);
}

/* Every byte of p (n at most one body velocity array) is 0 (floats: +0 only). */
static int zero_bits(const void* p, size_t n)
{
    static const float zero[RC_BODY_COUNT][3];
    return n <= sizeof zero && memcmp(p, zero, n) == 0;
}

void rc_controller_begin_step(rc_character* c, int32_t n, float dt)
{
    if (n <= 0) return;
    /* The kinematic motion's COM velocity (the reaction compares the body's speed with it). */
    rc_transform nb[RC_BODY_COUNT]; /* the target's bodies, reused below when the goal is that pose */
    rc_pose tp;
    int have_nb = 0;
    if (c->target_changed) {
        float a[3], b[3];
        have_nb = 1;
        target_pose(c, &tp);
        rc_character_pose_to_bodies(c, &tp, nb);
        memcpy(a, c->kin_reference_com, sizeof a);
        mass_centre(c, nb, b);
        {
            /* a jump of the target (a clip's seam, a re-alignment, a teleport) is no velocity of
             * the animation: far from both the last frame's difference and the velocity kept, the
             * velocity kept stays (as the bodies' do, RC_KIN_JUMP_ACCEL) */
            float v[3], d_implied = 0.0f, d_kept = 0.0f;
            for (int k = 0; k < 3; ++k) {
                v[k] = c->kin_reference_valid ? (b[k] - a[k]) / dt : 0.0f;
                d_implied += (v[k] - c->kin_com_implied[k]) * (v[k] - c->kin_com_implied[k]);
                d_kept += (v[k] - c->kin_com_vel[k]) * (v[k] - c->kin_com_vel[k]);
            }
            float lim = RC_KIN_JUMP_ACCEL * dt;
            int jump = c->kin_reference_valid && d_implied > lim * lim && d_kept > lim * lim;
            memcpy(c->kin_com_implied, v, sizeof v);
            if (!jump) memcpy(c->kin_com_vel, v, sizeof v);
        }
        c->kin_speeds[2] = c->kin_speeds[1], c->kin_speeds[1] = c->kin_speeds[0];
        c->kin_speeds[0] = sqrtf(c->kin_com_vel[0] * c->kin_com_vel[0] + c->kin_com_vel[2] * c->kin_com_vel[2]);
        memcpy(c->kin_reference_com, b, sizeof b);
        c->kin_reference_valid = 1;
        c->kin_stale_time = 0.0f;
    } else {
        /* no new target this step: an engine stepping twice a rendered frame, or a frame split;
         * the animation is taken to move on as it did, until it has not moved for 0.1 s */
        c->kin_stale_time += dt;
        if (c->kin_stale_time > 0.1f) {
            memset(c->kin_com_vel, 0, sizeof c->kin_com_vel);
            memset(c->kin_speeds, 0, sizeof c->kin_speeds);
        }
    }
    if (c->dynamic) {
        c->target_changed = 0;
        return;
    }
    /* The bodies sit on the previous goal; they travel to the new one over this step's
     * substeps, with the velocities that motion implies (over the engine's frame time). */
    if (c->phase == RC_PHASE_BLENDING) { /* blending advances per substep (pre_substep) */
        update_ground_offset(c, dt, 0);  /* the animation it goes back to stays on the ground */
        c->target_changed = 0;
        return;
    }
    memcpy(c->prev_bodies, c->target_bodies, sizeof c->prev_bodies);
    if (c->hit.active) { /* an upper-body hit: its clock, its targets, its blend back */
        rc_pose anim;
        target_pose(c, &anim);
        rc_hit_begin_step(c, &anim, dt);
        c->target_changed = 1;
    }
    /* the animation's ground correction, a sway and the foot locks move on once per frame */
    if (c->sway.active) {
        rc_sway_advance(c, dt);
        c->target_changed = 1;
    }
    update_ground_offset(c, dt, 0);
    if (rc_foot_locks_any(c) || c->sway.active) {
        rc_pose anim, now;
        rc_controller_output_pose(c, &now);
        target_pose(c, &anim);
        rc_foot_locks_update(c, &anim, &now, 0.0f, dt);
        c->target_changed = 1;
    }
    if (c->target_changed) {
        rc_pose goal;
        rc_controller_output_pose(c, &goal);
        /* the upper body a hit simulates is not placed: its goal (and so its kinematic velocity,
         * the one it would have, for an activation) stays the animation's */
        if (c->hit.active && !c->hit.releasing) {
            rc_pose anim;
            target_pose(c, &anim);
            for (int j = 0; j < RC_JOINT_COUNT; ++j)
                if (rc_hit_joint(c, j)) memcpy(goal.joint_rotations[j], anim.joint_rotations[j], sizeof anim.joint_rotations[j]);
        }
        if (have_nb && memcmp(&goal, &tp, sizeof goal) == 0) memcpy(c->target_bodies, nb, sizeof nb);
        else rc_character_pose_to_bodies(c, &goal, c->target_bodies);
    }
    c->target_changed = 0;
    /* The bodies take the velocities this motion implies. A body whose implied velocity changes by
     * more than RC_KIN_JUMP_ACCEL (RC_KIN_JUMP_*_ANG_ACCEL) allows in one frame has jumped (a clip
     * that does not loop seamlessly, a teleport, a foot snapped by a lock); a steady new velocity
     * is taken a frame later. */
    int jumps = 0, limb_jumps = 0;
    int steady[RC_BODY_COUNT]; /* moved on from its last velocity within the pelvis's bounds */
    /* bodies that stood still and stand still (a crowd that is not animated): every velocity
     * below is +0 and stays +0, so the loop would leave the state as it is, to the bit */
    int still = memcmp(c->target_bodies, c->prev_bodies, sizeof c->prev_bodies) == 0 &&
                zero_bits(c->kin_implied_lin, sizeof c->kin_implied_lin) && zero_bits(c->kin_implied_ang, sizeof c->kin_implied_ang) &&
                zero_bits(c->kin_lin, sizeof c->kin_lin) && zero_bits(c->kin_ang, sizeof c->kin_ang);
    for (int i = 0; !still && i < RC_BODY_COUNT; ++i) {
        float v[3], w[3], dv = 0.0f, dw = 0.0f, dv_kept = 0.0f, dw_kept = 0.0f;
        for (int k = 0; k < 3; ++k) v[k] = (c->target_bodies[i].position[k] - c->prev_bodies[i].position[k]) / dt;
        rc_quat_angular_velocity(c->prev_bodies[i].rotation, c->target_bodies[i].rotation, dt, w);
        for (int k = 0; k < 3; ++k) {
            dv += (v[k] - c->kin_implied_lin[i][k]) * (v[k] - c->kin_implied_lin[i][k]);
            dw += (w[k] - c->kin_implied_ang[i][k]) * (w[k] - c->kin_implied_ang[i][k]);
            dv_kept += (v[k] - c->kin_lin[i][k]) * (v[k] - c->kin_lin[i][k]);
            dw_kept += (w[k] - c->kin_ang[i][k]) * (w[k] - c->kin_ang[i][k]);
        }
        memcpy(c->kin_implied_lin[i], v, sizeof v);
        memcpy(c->kin_implied_ang[i], w, sizeof w);
        float ang_limit = (i == RC_BODY_PELVIS ? RC_KIN_JUMP_ROOT_ANG_ACCEL : RC_KIN_JUMP_ANG_ACCEL) * dt;
        float lin_limit = RC_KIN_JUMP_ACCEL * dt, steady_ang = RC_KIN_JUMP_ROOT_ANG_ACCEL * dt;
        steady[i] = (sqrtf(dv) <= lin_limit && sqrtf(dw) <= steady_ang) || (sqrtf(dv_kept) <= lin_limit && sqrtf(dw_kept) <= steady_ang);
        /* a jump: far from what the last frame implied and from the velocity the body has */
        int agrees = sqrtf(dv) <= lin_limit && sqrtf(dw) <= ang_limit;                /* with the last frame */
        int agrees_kept = sqrtf(dv_kept) <= lin_limit && sqrtf(dw_kept) <= ang_limit; /* with the velocity kept */
        int take = agrees || agrees_kept;
        if (c->kin_jumped[i]) {
            /* The frame after a jump: a jump that a frame split in two (a loop seam between two
             * frames of the clip) has a second half like the first. The motion is taken back when
             * it is the one from before the jump (closer to it than to the jump's), or a new one
             * when it has held for two frames. */
            float to_jump = sqrtf(dv) / lin_limit + sqrtf(dw) / ang_limit;
            float to_kept = sqrtf(dv_kept) / lin_limit + sqrtf(dw_kept) / ang_limit;
            take = (agrees_kept && to_kept <= to_jump) || (agrees && c->kin_agreed[i]);
            if (!take) steady[i] = 0;
        }
        c->kin_agreed[i] = (uint8_t)agrees;
        c->kin_jumped[i] = (uint8_t)!take;
        if (!take) {
            if (i != RC_BODY_PELVIS) limb_jumps++;
            jumps++;
            /* it keeps the velocity it had, or takes the frame's if that is slower (a jump makes a
             * body look faster, never slower: a velocity kept from the first half of a split jump
             * is the jump's), linear and angular each (the pelvis; the limbs follow it, below) */
            if (glm_vec3_norm2(v) < glm_vec3_norm2(c->kin_lin[i])) memcpy(c->kin_lin[i], v, sizeof v);
            if (glm_vec3_norm2(w) < glm_vec3_norm2(c->kin_ang[i])) memcpy(c->kin_ang[i], w, sizeof w);
            continue;
        }
        memcpy(c->kin_lin[i], v, sizeof v);
        memcpy(c->kin_ang[i], w, sizeof w);
    }
    /* In a frame that jumped every limb that did not move on steadily moves with the pelvis: a
     * jumped limb's own velocity from before belonged to another phase of the gait (a loop seam
     * swaps the legs: a foot that was swinging is now planted) and would launch it, and a limb
     * that did not jump by its own threshold may still carry the jump's turn of the whole body.
     * A limb that moved on within the pelvis's own bounds keeps its velocity, and so do all of
     * them if only the pelvis jumped (a clip's pelvis that jerks over planted feet). */
    for (int i = 0; limb_jumps && i < RC_BODY_COUNT; ++i) {
        if (i == RC_BODY_PELVIS || steady[i]) continue;
        float r[3], wxr[3];
        for (int k = 0; k < 3; ++k) r[k] = c->target_bodies[i].position[k] - c->target_bodies[RC_BODY_PELVIS].position[k];
        glm_vec3_cross(c->kin_ang[RC_BODY_PELVIS], r, wxr);
        for (int k = 0; k < 3; ++k) {
            c->kin_lin[i][k] = c->kin_lin[RC_BODY_PELVIS][k] + wxr[k];
            c->kin_ang[i][k] = c->kin_ang[RC_BODY_PELVIS][k];
        }
    }
    /* A foot the animation has planted in the new pose stands on its ground instead (the ground's
     * velocity: a loop seam that swaps the legs puts a foot down that was swinging, and the
     * pelvis's velocity would slide it), and the bodies of its leg between the hip and that foot
     * take velocities in between, by how far down the leg they are. */
    static const int32_t leg_bodies[2][3] = {{RC_BODY_L_THIGH, RC_BODY_L_SHIN, RC_BODY_L_FOOT},
                                             {RC_BODY_R_THIGH, RC_BODY_R_SHIN, RC_BODY_R_FOOT}};
    for (int leg = 0; limb_jumps && leg < 2; ++leg) {
        int32_t foot = leg_bodies[leg][2];
        if (steady[foot]) continue;
        /* (flagged and within reach of its ground, or unflagged and close to it) */
        float low = rc_ground_sole_height(c, c->target_bodies, foot), vg[3];
        if (!anim_foot_planted(c, c->aligned.foot_contact[leg], low) || !(fabsf(low) < RC_GROUND_REACH * c->def.height)) continue;
        rc_ground_velocity_under(c, c->target_bodies[foot].position, vg);
        const float* pf = c->target_bodies[foot].position;
        const float* pp = c->target_bodies[RC_BODY_PELVIS].position;
        for (int j = 0; j < 3; ++j) {
            int32_t i = leg_bodies[leg][j];
            if (steady[i]) continue;
            /* how far down the leg: 0 at the pelvis, 1 at the foot */
            float d[3], len2 = 0.0f, along = 0.0f;
            for (int k = 0; k < 3; ++k) {
                float r = c->target_bodies[i].position[k] - pp[k];
                d[k] = pf[k] - pp[k], len2 += d[k] * d[k], along += r * d[k];
            }
            float u = len2 > 1e-8f ? glm_clamp(along / len2, 0.0f, 1.0f) : 1.0f;
            for (int k = 0; k < 3; ++k) {
                c->kin_lin[i][k] += u * (vg[k] - c->kin_lin[i][k]);
                c->kin_ang[i][k] *= 1.0f - u;
            }
        }
    }
    if (jumps)
        rc_log(RC_LOG_DEBUG, "character %d: %d bodies of the animation jumped this frame (limbs move with the pelvis)", (int)c->index1,
               jumps);
}

void rc_controller_pre_substep(rc_character* c, int32_t s, int32_t n, float h)
{
    if (c->dynamic) return;
    if (c->phase == RC_PHASE_BLENDING) {
        /* the blend moves on by one substep, independent of how the engine splits its frames */
        memcpy(c->prev_bodies, c->target_bodies, sizeof c->prev_bodies);
        c->blend_elapsed += h;
        rc_sway_advance(c, h);
        rc_pose anim, now;
        target_pose(c, &anim);
        rc_controller_output_pose(c, &now);
        rc_foot_locks_update(c, &anim, &now, fmaxf(0.0f, c->params.blend_time - c->blend_elapsed), h);
        kinematic_goal(c, c->target_bodies);
        for (int i = 0; i < RC_BODY_COUNT; ++i) {
            for (int k = 0; k < 3; ++k) c->kin_lin[i][k] = (c->target_bodies[i].position[k] - c->prev_bodies[i].position[k]) / h;
            rc_quat_angular_velocity(c->prev_bodies[i].rotation, c->target_bodies[i].rotation, h, c->kin_ang[i]);
        }
        rc_character_place(c, c->prev_bodies, (const float(*)[3])c->kin_lin, (const float(*)[3])c->kin_ang);
        return;
    }
    rc_transform t[RC_BODY_COUNT];
    for (int i = 0; i < RC_BODY_COUNT; ++i)
        interpolate(&c->prev_bodies[i], &c->target_bodies[i], (float)s / (float)n, &t[i]);
    /* Kinematic bodies are placed at the start-of-substep pose with the animation's velocity:
     * contacts see that velocity, and ODE's step carries them on to the next substep's pose. */
    rc_character_place(c, t, (const float(*)[3])c->kin_lin, (const float(*)[3])c->kin_ang);
}

static void apply_external_forces(rc_character* c, float h)
{
    int32_t kept = 0;
    for (int32_t i = 0; i < c->force_count; ++i) {
        rc_timed_force* f = &c->forces[i];
        float share = f->remaining >= h ? 1.0f : f->remaining / h;
        dBodyAddForceAtRelPos(c->body[f->body], share * f->force[0], share * f->force[1], share * f->force[2],
                              f->local_point[0], f->local_point[1], f->local_point[2]);
        f->remaining -= h;
        if (f->remaining > 1e-7f) c->forces[kept++] = *f;
    }
    c->force_count = kept;
}

void rc_controller_apply(rc_character* c, float h)
{
    if (!c->dynamic) {
        if (c->hit.active && !c->hit.releasing) rc_hit_apply(c, h);
        return;
    }
    if (c->phase == RC_PHASE_REACTING) {
        rc_stepping_apply(c, h);
        int32_t leg = c->state.step_phase != RC_STEP_NONE ? c->step.leg : -1;
        if (c->params.leg_clearance > 0.0f) rc_legs_clear_hold(c, c->params.leg_clearance, leg);
    }
    if (c->phase == RC_PHASE_FALLEN) rc_falling_apply(c, h);
    if (c->phase == RC_PHASE_GETTING_UP) rc_getting_up_apply(c, h);
    int carry = c->carry_left > 0.0f && c->phase == RC_PHASE_REACTING;
    if (carry) { /* a bare activation's rates, fading linearly (full in its first substep) */
        float f = c->carry_left / RC_CARRY_RATE_TIME;
        for (int32_t j = 0; j < RC_JOINT_COUNT; ++j)
            for (int k = 0; k < 2; ++k) c->hold_rate[j][k] = f * c->carry_rate[j][k];
    }
    c->carry_left = fmaxf(0.0f, c->carry_left - h);
    rc_character_apply_pd(c, h);
    if (carry) memset(c->hold_rate, 0, sizeof c->hold_rate);
    if (c->phase == RC_PHASE_REACTING) rc_stepping_hip_balance(c, h);
    apply_external_forces(c, h);
}

void rc_controller_update_state(rc_character* c)
{
    rc_character_state* st = &c->state;
    st->phase = c->phase;
    rc_character_com(c, st->com, st->com_velocity);
    st->tilt = rc_character_tilt(c);
    st->heading = rc_character_heading(c);
    st->ground_contacts = c->ground_contacts;
    st->legs_touching = c->legs_touching;
    st->foot_contact[RC_LEFT] = (c->ground_contacts >> RC_BODY_L_FOOT) & 1u;
    st->foot_contact[RC_RIGHT] = (c->ground_contacts >> RC_BODY_R_FOOT) & 1u;
    const dReal* p = dBodyGetPosition(c->body[RC_BODY_PELVIS]);
    for (int k = 0; k < 3; ++k) st->root_offset[k] = (float)p[k] - c->target.root_position[k];
    float d = st->heading - rc_heading_of(c->target.root_rotation);
    while (d > GLM_PIf) d -= 2.0f * GLM_PIf;
    while (d < -GLM_PIf) d += 2.0f * GLM_PIf;
    st->root_yaw_offset = d;
    rc_character_state_ext* ex = &c->state_ext;
    ex->foot_load[0] = c->dynamic ? c->foot_load[0] : 0.0f;
    ex->foot_load[1] = c->dynamic ? c->foot_load[1] : 0.0f;
    ex->absorbing = c->sway.active;
    ex->hit_bodies = c->dynamic ? 0u : c->sim_bodies;
    ex->get_up_progress = c->phase == RC_PHASE_GETTING_UP ? rc_getting_up_progress(c) : 0.0f;
    ex->get_up_force = c->getup.peak_force;
    ex->sway_offset[0] = c->sway.offset[0], ex->sway_offset[1] = 0.0f, ex->sway_offset[2] = c->sway.offset[2];
}

/* Every drive at its full gains again (after a fall's limp and its protective arms' floors). */
static void full_tone(rc_character* c)
{
    c->gain_scale = 1.0f;
    for (int j = 0; j < RC_JOINT_COUNT; ++j) c->kv_mult[j] = 1.0f;
    memset(c->gain_floor, 0, sizeof c->gain_floor);
}

/* A fall's state gone: no arms bracing, not at rest, not lying. */
static void clear_fallen(rc_character* c)
{
    c->fall.bracing = 0;
    c->rest_time = 0.0f;
    c->state_ext.lying = RC_LYING_NONE;
    c->state_ext.lying_heading = 0.0f;
}

static void set_phase(rc_character* c, int32_t phase)
{
    if (c->phase == phase) return;
    c->phase = phase;
    c->state.phase = phase;
    c->state.phase_time = 0.0f;
}

/* A fallen ragdoll at rest (every body slower than 0.15 m/s and 1 rad/s for 0.5 s, its velocities
 * smoothed over 0.1 s: a body lying on the ground jitters from substep to substep): which way it
 * lies, from the chest's forward axis (its local +Z), and where its head points on the ground. */
static void watch_rest(rc_character* c, float h)
{
    float vmax = 0.0f, wmax = 0.0f, a = fminf(1.0f, h / 0.1f);
    for (int b = 0; b < RC_BODY_COUNT; ++b) {
        float v[3], w[3];
        rc_body_vel(c, b, v);
        rc_body_angvel(c, b, w);
        for (int k = 0; k < 3; ++k) {
            c->rest_v[b][k] += a * (v[k] - c->rest_v[b][k]);
            c->rest_w[b][k] += a * (w[k] - c->rest_w[b][k]);
        }
        vmax = fmaxf(vmax, glm_vec3_norm(c->rest_v[b]));
        wmax = fmaxf(wmax, glm_vec3_norm(c->rest_w[b]));
    }
    rc_character_state_ext* ex = &c->state_ext;
    float still = 0.15f * c->def.height / 1.75f;
    if (vmax > still || wmax > 1.0f) {
        c->rest_time = 0.0f;
        if (ex->lying != RC_LYING_NONE) {
            ex->lying = RC_LYING_NONE;
            ex->lying_heading = 0.0f;
            float p[3];
            rc_body_pos(c, RC_BODY_PELVIS, p);
            rc_character_push_event(c, RC_EVENT_AT_REST, RC_LYING_NONE, p);
        }
        return;
    }
    c->rest_time += h;
    if (c->rest_time < 0.5f || ex->lying != RC_LYING_NONE) return;
    /* on its side when the chest's left-right axis is nearer the vertical than its forward axis */
    rc_transform t[RC_BODY_COUNT];
    rc_character_read_bodies(c, t);
    float fwd[3], lat[3], z[3] = {0.0f, 0.0f, 1.0f}, x[3] = {1.0f, 0.0f, 0.0f};
    rc_qrot(t[RC_BODY_CHEST].rotation, z, fwd);
    rc_qrot(t[RC_BODY_CHEST].rotation, x, lat);
    ex->lying = fabsf(lat[1]) > fabsf(fwd[1]) ? RC_LYING_SIDE : fwd[1] > 0.0f ? RC_LYING_FACE_UP : RC_LYING_FACE_DOWN;
    ex->lying_heading = rc_getting_up_lying_heading(t);
    rc_character_push_event(c, RC_EVENT_AT_REST, ex->lying, t[RC_BODY_PELVIS].position);
}

/* brace: the controller found the fall certain (the protective arms may act); an engine's
 * rc_character_activate(.., 1) asks for a limp ragdoll and gets one */
static void fall(rc_character* c, int brace)
{
    set_phase(c, RC_PHASE_FALLEN);
    c->rest_time = 0.0f;
    for (int b = 0; b < RC_BODY_COUNT; ++b) { /* start from the bodies' motion as they fall */
        rc_body_vel(c, b, c->rest_v[b]);
        rc_body_angvel(c, b, c->rest_w[b]);
    }
    for (int j = 0; j < RC_JOINT_COUNT; ++j) c->kv_mult[j] = 1.0f;
    c->gain_scale = c->params.fallen_gain_scale;
    /* A limp body buckles: with the knees straight on their stops the legs would stay up as
     * props, so the weak drives aim the knees and hips a little bent and gravity does the rest. */
    static const int32_t knees[2] = {RC_JOINT_L_KNEE, RC_JOINT_R_KNEE}, hips[2] = {RC_JOINT_L_HIP, RC_JOINT_R_HIP};
    for (int leg = 0; leg < 2; ++leg) {
        c->hold[knees[leg]][0] = fmaxf(c->hold[knees[leg]][0], 0.6f);
        c->hold[hips[leg]][0] = fminf(c->hold[hips[leg]][0], -0.4f);
    }
    c->state.step_phase = RC_STEP_NONE;
    c->state.stepping_leg = -1;
    rc_falling_begin(c, brace);
    rc_character_push_event(c, RC_EVENT_FELL, 0, c->state.com);
}

/* The animation's own legs (with the locks) are apart: the blend may end. */
static int kinematic_legs_apart(rc_character* c)
{
    rc_pose anim, p;
    target_pose(c, &anim);
    p = anim;
    rc_foot_locks_apply(c, &anim, &p, 1.0f);
    return rc_legs_overlap(c, &p, blend_leg_gap(c)) <= 0.0f;
}

static void start_blending(rc_character* c)
{
    c->blend_start = 0;
    rc_character_update_aligned(c);
    if (c->params.foot_locks) { /* planted feet stay where they stand */
        rc_pose anim;
        target_pose(c, &anim);
        rc_foot_locks_take(c, &anim, c->params.blend_time);
    }
    rc_character_read_bodies(c, c->target_bodies); /* the blend starts where the bodies are */
    rc_character_set_dynamic(c, 0);
    rc_character_release_drives(c);
    c->force_count = 0;
    c->blend_elapsed = 0.0f;
    c->state.step_phase = RC_STEP_NONE;
    c->state.stepping_leg = -1;
    set_phase(c, RC_PHASE_BLENDING);
}

/* After a get-up the animation is aligned to the standing body: its heading turned onto the one
 * the get-up faces, its feet's midpoint onto the body's, raised by the ground's rise from under
 * the animation's feet to under the body's. */
static void align_after_get_up(rc_character* c)
{
    static const int32_t feet[2] = {RC_BODY_L_FOOT, RC_BODY_R_FOOT};
    const float up[3] = {0.0f, 1.0f, 0.0f};
    float yaw = rc_getting_up_heading(c) - rc_heading_of(c->target.root_rotation), q[4];
    rc_quat_axis_angle(up, yaw, q);
    rc_transform tb[RC_BODY_COUNT];
    rc_character_pose_to_bodies(c, &c->target, tb);
    float anim[3] = {0}, body[3] = {0};
    for (int leg = 0; leg < 2; ++leg) {
        float r[3], p[3];
        rc_qrot(q, tb[feet[leg]].position, r);
        rc_body_pos(c, feet[leg], p);
        for (int k = 0; k < 3; ++k) anim[k] += 0.5f * r[k], body[k] += 0.5f * p[k];
    }
    const float reach = 0.5f * c->def.height;
    /* the ground under the body's feet and under the animation's own (unaligned) feet */
    float g_body = rc_ground_y_from(c, body[0], body[2], body[1] + reach, NULL);
    float g_anim = rc_ground_y_from(c, 0.5f * (tb[feet[0]].position[0] + tb[feet[1]].position[0]),
                                    0.5f * (tb[feet[0]].position[2] + tb[feet[1]].position[2]), anim[1] + reach, NULL);
    c->align_yaw = yaw;
    c->align_pos[0] = body[0] - anim[0];
    c->align_pos[1] = g_body > RC_GROUND_NONE && g_anim > RC_GROUND_NONE ? g_body - g_anim : 0.0f;
    c->align_pos[2] = body[2] - anim[2];
}

void rc_controller_post_substep(rc_character* c, float h)
{
    rc_controller_update_state(c);
    c->state.phase_time += h;
    switch (c->phase) {
    case RC_PHASE_KINEMATIC:
        if (c->kinematic_push > RC_KINEMATIC_PUSH_DEPTH) rc_controller_activate(c, 0);
        break;
    case RC_PHASE_REACTING: {
        const uint32_t feet = (1u << RC_BODY_L_FOOT) | (1u << RC_BODY_R_FOOT);
        /* 4.4: balance is judged from the tilt; a body other than a foot on the ground, or a
         * stepping controller that gives up, also ends in a fall */
        if (c->state.tilt > c->params.fall_tilt || (c->ground_contacts & ~feet) != 0 || c->want_fall) {
            fall(c, 1);
            break;
        }
        rc_stepping_post(c, h);
        if (c->blend_start) start_blending(c);
        break;
    }
    case RC_PHASE_BLENDING:
        /* the blend ends once the animation's own legs are apart (the blended pose keeps them
         * apart until then), or at the latest a second later */
        if (c->blend_elapsed >= c->params.blend_time &&
            (c->blend_elapsed >= c->params.blend_time + 1.0f || blend_leg_gap(c) <= 0.0f || kinematic_legs_apart(c))) {
            /* the rest of this frame's substeps hold the animation's pose, wherever in the frame
             * the blend ended (so replays do not depend on how the engine splits its frames) */
            set_phase(c, RC_PHASE_KINEMATIC);
            kinematic_goal(c, c->target_bodies);
            memcpy(c->prev_bodies, c->target_bodies, sizeof c->prev_bodies);
            memset(c->kin_lin, 0, sizeof c->kin_lin);
            memset(c->kin_ang, 0, sizeof c->kin_ang);
            float at[3] = {c->align_pos[0], c->align_yaw, c->align_pos[2]};
            rc_character_push_event(c, RC_EVENT_KINEMATIC, 0, at);
        }
        break;
    case RC_PHASE_FALLEN: watch_rest(c, h); break;
    case RC_PHASE_GETTING_UP: {
        int32_t r = rc_getting_up_post(c, h);
        if (r < 0) fall(c, 1);
        if (r > 0) { /* standing: handed back like after a recovery */
            align_after_get_up(c);
            rc_character_bodies_to_pose(c, &c->step.blend_from);
            rc_character_push_event(c, RC_EVENT_RECOVERED, 0, c->state.com);
            start_blending(c);
        }
        break;
    }
    default: break;
    }
}

void rc_controller_end_step(rc_character* c)
{
    /* A kinematic (or blending) character ends the step exactly on its goal. */
    if (!c->dynamic) rc_character_place(c, c->target_bodies, (const float(*)[3])c->kin_lin, (const float(*)[3])c->kin_ang);
}

/* The dynamic body (hold already set) starts REACTING from where it is. */
static void begin_reacting(rc_character* c)
{
    c->gain_scale = 1.0f;
    memset(&c->state.assist, 0, sizeof c->state.assist);
    memset(c->state.assist_impulse, 0, sizeof c->state.assist_impulse);
    memset(c->state_ext.helper_momentum, 0, sizeof c->state_ext.helper_momentum);
    c->state_ext.helper_yaw_momentum = 0.0f;
    c->state_ext.pin_friction_ratio = 0.0f;
    c->step.pin_now[0] = c->step.pin_now[1] = 0.0f;
    c->state.last_step_length = 0.0f;
    c->state.step_count = 0;
    c->want_fall = 0;
    c->blend_start = 0;
    set_phase(c, RC_PHASE_REACTING);
    rc_controller_update_state(c);
    rc_stepping_begin(c);
    rc_character_push_event(c, RC_EVENT_REACT, 0, c->state.com);
}

void rc_controller_activate(rc_character* c, int go_limp)
{
    if (c->phase == RC_PHASE_FALLEN) return;
    c->carry_left = 0.0f; /* a push's reaction holds the pre-force posture (eq. 2) */
    if (!c->dynamic) {
        /* Start from the kinematic state: the bodies keep the velocities of the animation, and
         * are re-placed on the pose the joints can hold (the target projected onto their DOF and
         * limits), so nothing snaps when the joint constraints take over. */
        float lin[RC_BODY_COUNT][3], ang[RC_BODY_COUNT][3];
        for (int i = 0; i < RC_BODY_COUNT; ++i) {
            const dReal* v = dBodyGetLinearVel(c->body[i]);
            const dReal* w = dBodyGetAngularVel(c->body[i]);
            for (int k = 0; k < 3; ++k) lin[i][k] = (float)v[k], ang[i][k] = (float)w[k];
        }
        /* what the character shows now: the animation on the ground (KINEMATIC) or the blend
         * (BLENDING), with its locked feet where they stand */
        rc_pose from;
        rc_controller_output_pose(c, &from);
        rc_foot_locks_clear(c); /* the stepping controller's pins hold planted feet from here */
        rc_sway_clear(c);       /* the physics carries on from the swaying body */
        /* a hit's upper body goes on from where it is with the animation's velocities: its own
         * motion is the hit's, which the sway has given the whole body already */
        for (int i = 0; c->hit.active && i < RC_BODY_COUNT; ++i) {
            if (!((c->sim_bodies >> i) & 1u)) continue;
            memcpy(lin[i], c->kin_lin[i], sizeof lin[i]);
            memcpy(ang[i], c->kin_ang[i], sizeof ang[i]);
        }
        rc_hit_clear(c);
        rc_character_pose_angles(c, &from, c->hold);
        rc_pose held = from;
        int32_t down = 0; /* bit per leg: its foot is on the ground */
        rc_character_angles_to_rotations(c, (const float(*)[2])c->hold, held.joint_rotations);
        /* the joints cannot hold what the shown pose's legs may have (a hip's twist, an ankle's
         * yaw): a foot on the ground would move when its leg is projected onto them; it is put
         * back where it stands, by leg IK within the joints */
        {
            static const int32_t feet[2] = {RC_BODY_L_FOOT, RC_BODY_R_FOOT};
            rc_transform shown[RC_BODY_COUNT];
            rc_character_pose_to_bodies(c, &from, shown);
            int moved = 0;
            float sole[2];
            rc_transform proj[RC_BODY_COUNT];
            rc_character_pose_to_bodies(c, &held, proj);
            for (int leg = 0; leg < 2; ++leg) {
                sole[leg] = rc_ground_sole_height(c, shown, feet[leg]);
                int on = sole[leg] <= 0.02f * c->def.height / 1.75f;
                /* a foot in the air too, when the joints would move it (a lifting rear leg whose
                 * twist they lack can swing its foot into the ground) */
                float d[3];
                glm_vec3_sub(proj[feet[leg]].position, shown[feet[leg]].position, d);
                if (!on && glm_vec3_norm(d) <= RC_ACTIVATION_FOOT_SLACK * c->def.height / 1.75f) continue;
                rc_leg_ik_joints(c, &held, leg, shown[feet[leg]].position, shown[feet[leg]].rotation);
                moved = 1;
                if (on) down |= 1 << leg;
            }
            if (down == 3) down = sole[RC_LEFT] <= sole[RC_RIGHT] ? 1 : 2; /* the lower one stands */
            if (moved) {
                rc_character_pose_angles(c, &held, c->hold);
                rc_character_angles_to_rotations(c, (const float(*)[2])c->hold, held.joint_rotations);
            }
        }
        /* legs that touch or pass close in the animation start apart by the room a swinging
         * leg covers in a frame (RC_ACTIVATION_LEG_GAP gaps, 3 cm by default): less, and the
         * legs the physics carries on with the animation's velocities meet (the one in the air
         * moves, if the other stands) */
        if (blend_leg_gap(c) > 0.0f) {
            rc_legs_clear_pose(c, &held, RC_ACTIVATION_LEG_GAP * blend_leg_gap(c), down == 1 ? RC_RIGHT : down == 2 ? RC_LEFT : -1);
            rc_character_pose_angles(c, &held, c->hold);
        }
        rc_transform t[RC_BODY_COUNT];
        rc_character_pose_to_bodies(c, &held, t);
        rc_character_set_dynamic(c, 1);
        rc_character_place(c, t, (const float(*)[3])lin, (const float(*)[3])ang);
        rc_character_mark_overlaps(c);
        begin_reacting(c);
    }
    if (go_limp) fall(c, 0);
}

void rc_controller_carry_rates(rc_character* c)
{
    for (int32_t j = 0; j < RC_JOINT_COUNT; ++j) {
        float a[2], r[2] = {0.0f, 0.0f};
        rc_character_joint_angles(c, j, a, r);
        c->carry_rate[j][0] = r[0], c->carry_rate[j][1] = c->desc.joints[j].dof > 1 ? r[1] : 0.0f;
    }
    c->carry_left = RC_CARRY_RATE_TIME;
}

void rc_controller_new_force(rc_character* c, int32_t body, const float force[3], float duration)
{
    if (rc_sway_absorbs(c, force, duration)) {
        rc_sway_take(c);
        if (rc_hit_wanted(c, body)) rc_hit_begin(c, body); /* the upper body takes it too */
        return;
    }
    if (c->phase == RC_PHASE_GETTING_UP) {
        /* on its feet, the stepping controller takes the push from the pose it stands in;
         * earlier it falls again */
        if (!rc_getting_up_on_feet(c) || !c->state.foot_contact[0] || !c->state.foot_contact[1]) {
            fall(c, 1);
            return;
        }
        rc_pose now;
        rc_character_bodies_to_pose(c, &now);
        rc_character_pose_angles(c, &now, c->hold);
        full_tone(c);
        begin_reacting(c);
    }
    if (c->phase == RC_PHASE_KINEMATIC || c->phase == RC_PHASE_BLENDING) rc_controller_activate(c, 0);
    if (c->phase == RC_PHASE_REACTING) rc_stepping_new_force(c, force);
}

void rc_controller_release(rc_character* c) { rc_getting_up_free(c); }

int32_t rc_controller_get_up(rc_character* c, const rc_pose* poses, int32_t count, float frame_time)
{
    int32_t r = rc_getting_up_begin(c, poses, count, frame_time);
    if (r != RC_OK) return r;
    full_tone(c);
    clear_fallen(c);
    c->want_fall = 0;
    c->blend_start = 0;
    set_phase(c, RC_PHASE_GETTING_UP);
    rc_controller_update_state(c);
    float p[3];
    rc_body_pos(c, RC_BODY_PELVIS, p);
    rc_character_push_event(c, RC_EVENT_GET_UP, poses ? 1 : 0, p);
    return RC_OK;
}

void rc_controller_reset(rc_character* c, int nonfinite)
{
    rc_hit_clear(c);
    rc_character_set_dynamic(c, 0);
    rc_character_release_drives(c);
    memset(c->kin_lin, 0, sizeof c->kin_lin);
    memset(c->kin_ang, 0, sizeof c->kin_ang);
    memset(c->kin_implied_lin, 0, sizeof c->kin_implied_lin);
    memset(c->kin_implied_ang, 0, sizeof c->kin_implied_ang);
    memset(c->kin_jumped, 0, sizeof c->kin_jumped);
    memset(c->kin_agreed, 0, sizeof c->kin_agreed);
    rc_character_update_aligned(c);
    rc_foot_locks_clear(c);
    rc_sway_clear(c);
    update_ground_offset(c, 0.0f, 1);
    rc_pose tp;
    target_pose(c, &tp);
    rc_character_pose_to_bodies(c, &tp, c->target_bodies);
    memcpy(c->prev_bodies, c->target_bodies, sizeof c->prev_bodies);
    rc_character_place(c, c->target_bodies, NULL, NULL);
    c->target_changed = 0;
    c->force_count = 0;
    full_tone(c);
    clear_fallen(c);
    c->want_fall = 0;
    c->blend_start = 0;
    c->getup.peak_force = 0.0f;
    set_phase(c, RC_PHASE_KINEMATIC);
    c->state.step_phase = RC_STEP_NONE;
    c->state.stepping_leg = -1;
    c->state.step_count = 0;
    memset(&c->state.assist, 0, sizeof c->state.assist);
    rc_controller_update_state(c);
    rc_character_push_event(c, RC_EVENT_RESET, nonfinite, c->state.com);
}
