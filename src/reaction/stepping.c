#include "reaction/stepping.h"

#include <math.h>
#include <string.h>

#include "character/character.h"
#include "math/pose_math.h"
#include "reaction/ground.h"
#include "reaction/step_planning.h"

#define RC_SUPPORT_AIR_TIME 0.03f /* s: a support foot off the ground this long holds its stance */
#define RC_FOOT_BRAKE_SPEED 1.0f /* m/s: foot speed the guide force brakes with its full cap, at the target */
#define RC_FORCE_FADE 0.1f /* s: eq. 3's force term fades this fast once the push is over */
#define RC_HIP_STRATEGY_GAIN 0.3f /* rad of forward pelvis pitch per m/s of backward COM speed */
#define RC_HIP_STRATEGY_MAX 0.25f /* rad */
#define RC_ANKLE_BALANCE_GAIN 1.5f /* rad of ankle tilt per metre of capture-point offset */
#define RC_ANKLE_BALANCE_MAX 0.15f /* rad */
#define RC_SWING_LEAD 0.05f /* s: the swing foot's goal is set back by its velocity times this */
#define RC_HALT_STEPS 4 /* steps after a push that a moving animation has to be rejoined in */

static const int32_t k_hip[2] = {RC_JOINT_L_HIP, RC_JOINT_R_HIP};
static const int32_t k_knee[2] = {RC_JOINT_L_KNEE, RC_JOINT_R_KNEE};
static const int32_t k_ankle[2] = {RC_JOINT_L_ANKLE, RC_JOINT_R_ANKLE};
static const int32_t k_thigh[2] = {RC_BODY_L_THIGH, RC_BODY_R_THIGH};
static const int32_t k_shin[2] = {RC_BODY_L_SHIN, RC_BODY_R_SHIN};
static const int32_t k_foot[2] = {RC_BODY_L_FOOT, RC_BODY_R_FOOT};

#define UP_Y {0.0f, 1.0f, 0.0f}

static void yaw_quat(float heading, float q[4])
{
    const float up[3] = UP_Y;
    rc_quat_axis_angle(up, heading, q);
}

/* The ground's height under a point (the world's ground query, from the hip level down). */
static float ground_at(const rc_character* c, float x, float z)
{
    const float p[3] = {x, -1e9f, z};
    return rc_ground_under(c, p, NULL);
}

/* The capture point's time constant sqrt(h / g) for a COM at com (the linear inverted pendulum):
 * the capture point is COM + v * capture_time. */
static float capture_time(const rc_character* c, const float com[3])
{
    return sqrtf(fmaxf(com[1] - ground_at(c, com[0], com[2]), 0.1f) / fmaxf(rc_ground_gravity(c), 0.1f));
}

static int on_ground(const rc_character* c, int leg) { return (c->ground_contacts >> k_foot[leg]) & 1u; }

/* The foot's centre on the ground under it. */
static void foot_ground(const rc_character* c, int leg, float out[3])
{
    rc_body_pos(c, k_foot[leg], out);
    out[1] = ground_at(c, out[0], out[2]);
}

static float foot_height(const rc_character* c, int leg)
{
    float p[3];
    rc_body_pos(c, k_foot[leg], p);
    return p[1] - c->desc.bodies[k_foot[leg]].half_extents[1] - ground_at(c, p[0], p[2]);
}


/* Target angles of a joint for a desired child-relative-to-parent rotation. */
static void joint_target(const rc_character* c, int32_t j, const float q[4], float out[2])
{
    const rc_joint_desc* jd = &c->desc.joints[j];
    rc_joint_decompose(q, jd->axis1, jd->dof == 2 ? jd->axis2 : NULL, &out[0], &out[1]);
    rc_character_clamp_to_limits(c, j, out);
}


static void hip_world(const rc_character* c, int leg, float out[3])
{
    const rc_joint_desc* jd = &c->desc.joints[k_hip[leg]];
    float local[3];
    glm_vec3_sub((float*)jd->anchor, (float*)c->desc.bodies[RC_BODY_PELVIS].center, local);
    rc_body_point(c, RC_BODY_PELVIS, local, out);
}

/* The pelvis rotation the reaction keeps: upright as before the force, at today's heading.
 * Beyond the paper, moving backward it pitches forward (the hip strategy: bending at the hips
 * brings the trunk's weight forward, over the feet that step back under it). */
static void desired_pelvis(const rc_character* c, float q[4])
{
    float y[4], b[4], cm[3], v[3];
    const float h = rc_character_heading(c), x[3] = {1, 0, 0};
    rc_character_com(c, cm, v);
    float back = -(v[0] * sinf(h) + v[2] * cosf(h));
    yaw_quat(h, y);
    rc_quat_axis_angle(x, glm_clamp(RC_HIP_STRATEGY_GAIN * back, 0.0f, RC_HIP_STRATEGY_MAX), b);
    rc_qmul(y, b, y);
    rc_qmul(y, c->step.pelvis_tilt, q);
}

/* Support leg: the hip angle that brings the pelvis to its desired rotation over this thigh
 * (the stance hip carries the trunk, so the trunk is balanced through it, not by a hand). */
static void stance_hip(rc_character* c, int leg)
{
    float pd[4], inv[4], t[4], q[4];
    desired_pelvis(c, pd);
    rc_qconj(pd, inv);
    rc_body_rot(c, k_thigh[leg], t);
    rc_qmul(inv, t, q);
    joint_target(c, k_hip[leg], q, c->hold[k_hip[leg]]);
}

/* 4.3: an ankle that keeps its foot parallel to the ground, whatever the shin does: the ground
 * under the foot, or for the stepping foot the ground where it lands (its normal from the
 * world's ground query; a foot on a slope lies on the slope, at today's heading). */
static void flat_ankle(rc_character* c, int leg)
{
    float fd[4], s[4], inv[4], q[4], at[3], n[3];
    yaw_quat(rc_character_heading(c), fd);
    if (c->state.step_phase != RC_STEP_NONE && leg == c->step.leg) memcpy(at, c->step.target, sizeof at);
    else rc_body_pos(c, k_foot[leg], at);
    rc_ground_under(c, at, n);
    if (n[0] != 0.0f || n[2] != 0.0f) {
        const float up[3] = UP_Y;
        float tilt[4];
        rc_quat_arc(up, n, tilt);
        rc_qmul(tilt, fd, fd);
    }
    rc_body_rot(c, k_shin[leg], s);
    rc_qconj(s, inv);
    rc_qmul(inv, fd, q);
    joint_target(c, k_ankle[leg], q, c->hold[k_ankle[leg]]);
}

/* 4.4: swing leg toward a desired ankle position by two-link inverse kinematics in the leg's
 * plane (knee forward); the hip angles are relative to the actual pelvis. */
static void swing_leg_ik(rc_character* c, int leg, const float ankle_goal[3])
{
    const float l1 = c->desc.dims.thigh, l2 = c->desc.dims.shin;
    float hip[3], u[3];
    hip_world(c, leg, hip);
    glm_vec3_sub((float*)ankle_goal, hip, u);
    float d = glm_vec3_norm(u);
    if (d < 1e-5f) return;
    glm_vec3_scale(u, 1.0f / d, u);
    d = glm_clamp(d, 0.35f * (l1 + l2), 0.995f * (l1 + l2));
    float cos_knee = (l1 * l1 + l2 * l2 - d * d) / (2 * l1 * l2);
    float knee = GLM_PIf - acosf(glm_clamp(cos_knee, -1.0f, 1.0f));
    float cos_a = (l1 * l1 + d * d - l2 * l2) / (2 * l1 * d);
    float alpha = acosf(glm_clamp(cos_a, -1.0f, 1.0f));
    float h = rc_character_heading(c);
    float f[3] = {sinf(h), 0, cosf(h)}, r[3];
    glm_vec3_cross(f, u, r);
    if (glm_vec3_norm(r) < 1e-4f) r[0] = cosf(h), r[1] = 0, r[2] = -sinf(h);
    glm_vec3_normalize(r);
    float qa[4], thigh_dir[3];
    rc_quat_axis_angle(r, -alpha, qa);
    rc_qrot(qa, u, thigh_dir);
    float pr[4], inv[4], tl[3], q[4];
    const float down[3] = {0, -1, 0};
    rc_body_rot(c, RC_BODY_PELVIS, pr);
    rc_qconj(pr, inv);
    rc_qrot(inv, thigh_dir, tl);
    rc_quat_arc(down, tl, q);
    joint_target(c, k_hip[leg], q, c->hold[k_hip[leg]]);
    c->hold[k_knee[leg]][0] = glm_clamp(knee, 0.0f, c->desc.joints[k_knee[leg]].hi[0]);
    c->hold[k_knee[leg]][1] = 0.0f;
}

/* The ankle position that puts the foot's centre over (x, z) at today's heading, at height y. */
static void ankle_goal(const rc_character* c, int leg, float x, float y, float z, float goal[3])
{
    const rc_joint_desc* ankle = &c->desc.joints[k_ankle[leg]];
    float fwd = c->desc.bodies[k_foot[leg]].center[2] - ankle->anchor[2]; /* foot centre ahead of the ankle */
    float hh = rc_character_heading(c);
    goal[0] = x - fwd * sinf(hh);
    goal[1] = y;
    goal[2] = z - fwd * cosf(hh);
}

static float dist_xz(const float a[3], const float b[3])
{
    float dx = a[0] - b[0], dz = a[2] - b[2];
    return sqrtf(dx * dx + dz * dz);
}

/* The swing foot's path keeps clear of the support foot: a goal closer than the gap across
 * the heading is moved out to its own side (a swinging foot that brushes the support ankle
 * would catch on it). */
static void clear_of_stance(const rc_character* c, int leg, float goal[3])
{
    float st[3];
    foot_ground(c, 1 - leg, st);
    float hh = rc_character_heading(c);
    float l[2] = {cosf(hh), -sinf(hh)};
    float side = leg == 0 ? 1.0f : -1.0f, gap = 1.0f * c->desc.dims.hip_width;
    float lat = ((goal[0] - st[0]) * l[0] + (goal[2] - st[2]) * l[1]) * side;
    if (lat < gap) goal[0] += side * (gap - lat) * l[0], goal[2] += side * (gap - lat) * l[1];
}

/* The lateral capture guard of plan_target(): the target moved out across the heading to at
 * least the capture point (plus a margin) on the stepping leg's side; vel relative to the
 * animation's. */
static void lateral_guard(const rc_character* c, int leg, const float com[3], const float vel[3], float target[3])
{
    float hh = rc_character_heading(c);
    float l[2] = {cosf(hh), -sinf(hh)};
    float t = capture_time(c, com);
    float cp_l = (com[0] + t * vel[0]) * l[0] + (com[2] + t * vel[2]) * l[1];
    float tg_l = target[0] * l[0] + target[2] * l[1];
    float side = leg == 0 ? 1.0f : -1.0f, margin = 0.3f * c->desc.dims.foot_width;
    float need = (cp_l + side * margin - tg_l) * side;
    if (need > 0) target[0] += side * need * l[0], target[2] += side * need * l[1];
}

/* Where the stepping foot goes (4.2), with the leg-crossing constraint (eq. 5). */
static void plan_target(rc_character* c, int leg)
{
    rc_step_state* s = &c->step;
    const rc_params* p = &c->params;
    float com[3], vel[3], fl[3], fr[3], stance[3];
    rc_character_com(c, com, vel);
    foot_ground(c, 0, fl);
    foot_ground(c, 1, fr);
    foot_ground(c, 1 - leg, stance);
    /* Beyond the paper: with a moving animation (a walk) the equations see the velocity relative
     * to it, and the target moves on with the animation by the time the foot lands (about half a
     * stance), so the character keeps walking instead of stopping dead. */
    /* If RC_HALT_STEPS steps have not brought the body back to the animation's speed, it stops
     * instead (the equations see the absolute velocity), and the animation is blended back in
     * from a stand: shuffling on at neither speed would step until max_steps ran out. */
    float kv = (s->steps_since_force >= RC_HALT_STEPS) ? 0.0f : 1.0f;
    const float lead = 0.18f * kv;
    float base[3] = {com[0] + lead * c->kin_com_vel[0], com[1], com[2] + lead * c->kin_com_vel[2]};
    for (int k = 0; k < 3; k += 2) vel[k] -= kv * c->kin_com_vel[k];
    if (p->placement == RC_PLACEMENT_CAPTURE_POINT) {
        float hgt = com[1] - ground_at(c, com[0], com[2]);
        rc_target_capture_point(base, vel, hgt, rc_ground_gravity(c), p->capture_margin, s->target);
    } else if (s->first) {
        /* eq. 3. The target is re-planned while the foot swings; once the push is over, its
         * effect is in the COM velocity, so its own term fades (over 0.1 s) instead of being
         * counted twice. */
        float fk = c->force_count > 0 ? 1.0f : expf(-s->force_off_time / RC_FORCE_FADE);
        float f[3] = {fk * s->force_seen[0], 0.0f, fk * s->force_seen[2]};
        rc_target_first_step(base, vel, f, p->c_v, p->c_f, s->target);
    } else {
        rc_target_next_step(base, vel, fl, fr, p->c_v, p->c_d, s->target); /* eq. 4 */
    }
    /* Beyond the paper: a lateral capture guard. Over one foot the body tips toward the swing
     * side, so the swing foot must land at least as far out as the capture point
     * COM + v sqrt(h / g) (plus a margin), measured across the heading; eq. 3/4 do not see
     * sideways speed that builds up during the swing. */
    lateral_guard(c, leg, com, vel, s->target);
    /* On a slope eq. 3/4 (made for level ground) can settle into steps that keep pace with a
     * body drifting down it instead of stopping it: there the step lands at least at the capture
     * point, plus capture_margin, along the way the body moves. */
    {
        float n[3];
        rc_ground_under(c, com, n);
        float sp = sqrtf(vel[0] * vel[0] + vel[2] * vel[2]);
        if ((n[0] != 0.0f || n[2] != 0.0f) && sp > 1e-3f) {
            float t = capture_time(c, com), d[2] = {vel[0] / sp, vel[2] / sp};
            float need = (com[0] - s->target[0]) * d[0] + (com[2] - s->target[2]) * d[1] + t * sp + p->capture_margin;
            if (need > 0.0f) s->target[0] += need * d[0], s->target[2] += need * d[1];
        }
    }
    /* A step no longer than the legs allow. */
    float reach = 0.9f * (c->desc.dims.thigh + c->desc.dims.shin);
    float dx = s->target[0] - stance[0], dz = s->target[2] - stance[2], dn = sqrtf(dx * dx + dz * dz);
    if (dn > reach) s->target[0] = stance[0] + dx * reach / dn, s->target[2] = stance[2] + dz * reach / dn;
    float tau = 0.0f;
    rc_apply_leg_crossing(s->target, stance, rc_character_heading(c), leg, p->phi_max, p->tau_max,
                          1.0f * c->desc.dims.hip_width, &tau);
    s->tau = tau * (c->def.mass / 70.0f) * (c->def.height / 1.75f);
    s->target[1] = ground_at(c, s->target[0], s->target[2]);
    /* onto ground a foot can stand on (not over a hole or an edge, not up a step too high) */
    rc_ground_foothold(c, k_foot[leg], rc_character_heading(c), stance[1], stance, s->target);
    memcpy(c->state.foot_target, s->target, sizeof s->target);
}

/* Double support holds the stance the feet were planted in: the ankle (and knee) angles at
 * that moment. The pre-force ankles would stand the shins up straight again, which a wider
 * stance cannot do without pushing the body around. */
static void take_settle(rc_character* c)
{
    for (int leg = 0; leg < 2; ++leg) {
        float a[2], r[2];
        rc_character_joint_angles(c, k_ankle[leg], a, r);
        c->step.settle_ankle[leg][0] = a[0], c->step.settle_ankle[leg][1] = a[1];
        rc_character_joint_angles(c, k_knee[leg], a, r);
        c->step.settle_knee[leg] = a[0];
        rc_character_joint_angles(c, k_hip[leg], a, r);
        c->step.settle_hip[leg][0] = a[0], c->step.settle_hip[leg][1] = a[1];
    }
}

static void begin_step(rc_character* c, int leg)
{
    rc_step_state* s = &c->step;
    s->leg = leg;
    s->guide = 0.0f;
    s->lifted = 0;
    s->pinned[leg] = 0;
    s->heading_at_lift = rc_character_heading(c);
    foot_ground(c, leg, s->lift_from);
    plan_target(c, leg);
    /* eq. 5: the turn this step's crossing correction asks for (its torque's sign, up to phi_max) */
    float turn = 0.0f;
    if (s->tau != 0.0f)
        turn = (s->tau > 0 ? 1.0f : -1.0f) * c->params.phi_max * fminf(1.0f, fabsf(s->tau) / fmaxf(c->params.tau_max, 1e-3f));
    if (s->first) {
        /* Fig. 7: a push from the side turns the body from its first step, away from the push's
         * direction as eq. 5 turns the outer leg's crossing step, in proportion to the push's
         * sideways share; a larger crossing turn the same way wins */
        float fh = sqrtf(s->force_seen[0] * s->force_seen[0] + s->force_seen[2] * s->force_seen[2]);
        if (fh > 1e-3f) {
            float hh = s->heading_at_lift;
            float lat = (s->force_seen[0] * cosf(hh) - s->force_seen[2] * sinf(hh)) / fh; /* + toward the left */
            float side = -(lat > 0 ? 1.0f : -1.0f) * c->params.phi_max * fabsf(lat);
            if (fabsf(lat) > 0.5f && (turn == 0.0f || (turn * side > 0 && fabsf(side) > fabsf(turn)))) turn = side;
        }
    } else if (turn != 0.0f) {
        /* A later step's crossing correction may turn the body further, not back: the turn a
         * push has made stays (Fig. 7); the target is corrected all the same (eq. 5), and the
         * heading is held while the foot goes there. */
        float made = s->want_heading - s->start_heading;
        while (made > GLM_PIf) made -= 2 * GLM_PIf;
        while (made < -GLM_PIf) made += 2 * GLM_PIf;
        if (made * turn < 0.0f) turn = 0.0f;
    }
    if (turn != 0.0f) s->want_heading = s->heading_at_lift + turn;
    c->state.step_phase = RC_STEP_LIFT;
    c->state.stepping_leg = leg;
    c->state.phase_time = 0.0f;
    c->step_time = 0.0f;
    rc_character_push_event(c, RC_EVENT_LIFT, leg, s->lift_from);
}

void rc_stepping_begin(rc_character* c)
{
    rc_step_state* s = &c->step;
    memset(s, 0, sizeof *s);
    s->leg = -1;
    s->last_leg = -1;
    memcpy(s->pre_hold, c->hold, sizeof s->pre_hold);
    float pr[4], y[4], inv[4];
    rc_body_rot(c, RC_BODY_PELVIS, pr);
    s->start_heading = rc_heading_of(pr);
    s->want_heading = s->start_heading;
    yaw_quat(s->start_heading, y);
    rc_qconj(y, inv);
    rc_qmul(inv, pr, s->pelvis_tilt);
    float head[3], fl[3], fr[3], mid[3], d[3];
    rc_body_pos(c, RC_BODY_HEAD, head);
    foot_ground(c, 0, fl);
    foot_ground(c, 1, fr);
    glm_vec3_add(fl, fr, mid);
    glm_vec3_scale(mid, 0.5f, mid);
    glm_vec3_sub(head, mid, d);
    d[1] = 0.0f;
    rc_qrot(inv, d, s->head_offset);
    c->state.step_phase = RC_STEP_NONE;
    c->state.stepping_leg = -1;
    c->step_time = 0.0f;
    for (int leg = 0; leg < 2; ++leg) {
        if (on_ground(c, leg) || foot_height(c, leg) < 0.02f) {
            foot_ground(c, leg, s->pin[leg]);
            s->pinned[leg] = 1;
        }
    }
    s->first = 1;
    c->reaction_time = 0.0f;
    take_settle(c);
    for (int leg = 0; leg < 2; ++leg) { /* before any step: the pre-force stance */
        memcpy(s->settle_ankle[leg], s->pre_hold[k_ankle[leg]], sizeof s->settle_ankle[leg]);
        memcpy(s->settle_hip[leg], s->pre_hold[k_hip[leg]], sizeof s->settle_hip[leg]);
        s->settle_knee[leg] = s->pre_hold[k_knee[leg]][0];
    }
}

void rc_stepping_new_force(rc_character* c, const float force[3])
{
    rc_step_state* s = &c->step;
    s->force_seen[0] = force[0], s->force_seen[1] = 0.0f, s->force_seen[2] = force[2];
    s->first = 1;
    s->steps_since_force = 0;
    s->recovering = 0;
    s->quiet_time = 0.0f;
    c->reaction_time = 0.0f;
    if (c->state.step_phase != RC_STEP_NONE && s->leg >= 0) plan_target(c, s->leg); /* re-plan */
}

/* A helper's force added to what the state reports of it (this substep's sum, its peak). */
static void note_assist(const float f[3], float* store, float* peak)
{
    glm_vec3_add(store, (float*)f, store);
    float m = glm_vec3_norm(store);
    if (m > *peak) *peak = m;
}

/* A helper force on a body; with `against` >= 0 the opposite force acts on that body, so the
 * pair is internal (like a muscle) and adds no momentum to the character as a whole. */
static void add_assist(rc_character* c, int32_t body, const float f[3], float* store, float* peak, int32_t against)
{
    rc_body_add_force(c, body, f);
    if (against >= 0) {
        float r[3] = {-f[0], -f[1], -f[2]};
        rc_body_add_force(c, against, r);
    }
    note_assist(f, store, peak);
}

/* Beyond the paper: standing on both feet, the ankles move the body over its support. The
 * capture point's offset from the middle of the feet (heading frame) tilts both ankles' targets
 * the way that brings it back (the legs and trunk hold their posture, so the body leans as one
 * piece over the ankles): a body that has slowed down settles over its feet instead of drifting
 * off the edge of the stance and stepping again. */
static void balance_on_ankles(rc_character* c, int over)
{
    float com[3], v[3], fl[3], fr[3];
    rc_character_com(c, com, v);
    foot_ground(c, RC_LEFT, fl);
    foot_ground(c, RC_RIGHT, fr);
    float t = capture_time(c, com);
    float w = over == RC_LEFT ? 1.0f : over == RC_RIGHT ? 0.0f : 0.5f;
    float ex = com[0] + t * v[0] - (w * fl[0] + (1.0f - w) * fr[0]);
    float ez = com[2] + t * v[2] - (w * fl[2] + (1.0f - w) * fr[2]);
    float hh = rc_character_heading(c);
    float e_fwd = ex * sinf(hh) + ez * cosf(hh), e_left = ex * cosf(hh) - ez * sinf(hh);
    const float k = RC_ANKLE_BALANCE_GAIN / (c->def.height / 1.75f);
    /* the ankles' first axis (+X): a positive angle tips the shin back; their second: a positive
     * angle tips the shin toward the midline (toward -X on the left leg, +X on the right) */
    float pitch = glm_clamp(-k * e_fwd, -RC_ANKLE_BALANCE_MAX, RC_ANKLE_BALANCE_MAX);
    float roll = glm_clamp(k * e_left, -RC_ANKLE_BALANCE_MAX, RC_ANKLE_BALANCE_MAX);
    for (int leg = 0; leg < 2; ++leg) {
        if (over >= 0 && leg != over) continue;
        float* a = c->hold[k_ankle[leg]];
        a[0] -= pitch;
        a[1] += leg == RC_LEFT ? roll : -roll;
        rc_character_clamp_to_limits(c, k_ankle[leg], a);
    }
}

/* The swing hip's drive applies to the pelvis the opposite of the torque it swings the leg with:
 * driving the leg forward pitches the trunk forward (the reaction of the swing at the hip), and a
 * push that lands mid-swing has the trunk pitch over the stance leg. As in SIMBICON, where the stance hip's
 * torque is the torso's minus the swing hip's, the stance hip takes that reaction off the pelvis:
 * its drive adds the opposite of what the swing hip's drive applied to the pelvis in the last
 * substep (read from the solver), and the drive's torque cap holds the sum
 * (rc_character_drive_add_torque). On with
 * rc_params.stance_hip_balance. */
void rc_stepping_hip_balance(rc_character* c, float h)
{
    const rc_step_state* s = &c->step;
    if (!c->params.stance_hip_balance || c->state.step_phase == RC_STEP_NONE || s->leg < 0) return;
    const int sw = s->leg, st = 1 - sw;
    if (!on_ground(c, st) || on_ground(c, sw)) return;
    const dJointFeedback* fb = &c->hip_fb[sw];
    const float t[3] = {(float)fb->t2[0], (float)fb->t2[1], (float)fb->t2[2]}; /* on the pelvis */
    rc_character_drive_add_torque(c, k_hip[st], t, h); /* on the stance thigh, and -t on the pelvis */
}

void rc_stepping_apply(rc_character* c, float h)
{
    rc_step_state* s = &c->step;
    const rc_params* p = &c->params;
    rc_assist* as = &c->state.assist;
    memset(as->head_force, 0, sizeof as->head_force);
    memset(as->foot_force, 0, sizeof as->foot_force);
    memset(as->pin_force, 0, sizeof as->pin_force);
    as->yaw_torque = 0.0f;
    const float scale = c->def.mass / 70.0f;

    /* Upper body: the posture it had just before the force (section 4). */
    memcpy(c->hold, s->pre_hold, sizeof c->hold);
    /* In the air (a run's flight, or no ground): the whole body keeps that posture, ready to
     * land; the stepping starts when a foot touches down. */
    if (!on_ground(c, 0) && !on_ground(c, 1) && c->state.step_phase == RC_STEP_NONE) return;

    int stepping = c->state.step_phase != RC_STEP_NONE && s->leg >= 0;
    for (int leg = 0; leg < 2; ++leg) {
        if (stepping && leg == s->leg) continue;
        /* 4.3: the support leg is extended (knee nearly straight) and, on one foot, carries
         * the pelvis upright. On two feet the legs hold the stance they were planted in, so
         * body and legs form one frame that the feet can brace. */
        /* (a support foot that has been off the ground for a moment holds its stance instead:
         * carrying the pelvis through a hip whose foot is in the air only swings the leg, and
         * a hop's swinging support leg tipped walks and strong pushes over) */
        if (stepping && s->foot_air[leg] < RC_SUPPORT_AIR_TIME) stance_hip(c, leg);
        else memcpy(c->hold[k_hip[leg]], s->settle_hip[leg], sizeof c->hold[k_hip[leg]]);
        if (stepping) c->hold[k_knee[leg]][0] = fminf(s->pre_hold[k_knee[leg]][0], 0.05f);
        /* In double support the ankles keep the pre-force posture: their torque holds the body
         * over the feet (ankle strategy) and absorbs small pushes without a step. While a leg
         * steps, the support ankle only keeps its foot flat (4.3): the body pivots over it like
         * an inverted pendulum toward the step, which brings the swing foot down to the ground. */
        /* planted in double support the ankles are damped more: they soak up a push without
         * springing the body back into a second, needless step */
        c->kv_mult[k_ankle[leg]] = stepping ? 1.0f : 2.5f;
        if (stepping || !on_ground(c, leg)) {
            flat_ankle(c, leg);
        } else {
            memcpy(c->hold[k_ankle[leg]], s->settle_ankle[leg], sizeof c->hold[k_ankle[leg]]);
        }
        /* a leg that is not stepping holds the knee it stood on; after a plant, also in the air
         * (a just-planted foot that bounces off the ground comes back down, instead of taking
         * the pre-force knee, which in a walk may be a swing's, and staying up) */
        if (!stepping && (on_ground(c, leg) || s->last_leg >= 0)) c->hold[k_knee[leg]][0] = fminf(s->settle_knee[leg], 0.5f);
        /* a foot planted on its heel or toe edge that has come off the ground holding the leg's
         * posture at the plant would hover there and leave the body on the other foot, falling
         * toward it: it reaches down onto its pin instead, so the stance has both feet */
        if (!stepping && s->last_leg >= 0 && s->pinned[leg] && s->foot_air[leg] > RC_SUPPORT_AIR_TIME &&
            (on_ground(c, 1 - leg))) {
            float goal[3];
            ankle_goal(c, leg, s->pin[leg][0], ground_at(c, s->pin[leg][0], s->pin[leg][2]) + c->desc.dims.ankle_height - 0.03f * c->def.height / 1.75f,
                       s->pin[leg][2], goal);
            swing_leg_ik(c, leg, goal);
            flat_ankle(c, leg);
        }
    }
    if (!stepping && on_ground(c, 0) && on_ground(c, 1)) balance_on_ankles(c, -1);
    /* A recovery step is taken in balance: the support ankle holds the body over its foot (the
     * ankle strategy on one foot) instead of letting it tip toward the step, so the body is at
     * rest when the feet are together again, not moving off into another step. */
    if (stepping && s->recovering && on_ground(c, 1 - s->leg)) balance_on_ankles(c, 1 - s->leg);
    if (stepping) {
        int leg = s->leg;
        c->kv_mult[k_ankle[leg]] = 1.0f;
        if (c->state.step_phase == RC_STEP_LIFT) {
            /* 4.3: hip and knee to a lifted posture. The paper's posture flexes the hip and the
             * knee; here the lifted foot is also moved a third of the way toward the target, so
             * that a step backward or sideways does not first swing the foot forward. */
            float foot[3], goal[3];
            rc_body_pos(c, k_foot[leg], foot);
            const float hs = c->def.height / 1.75f;
            float hh = rc_character_heading(c);
            float px = s->lift_from[0] + 0.33f * (s->target[0] - s->lift_from[0]);
            float pz = s->lift_from[2] + 0.33f * (s->target[2] - s->lift_from[2]);
            /* lifted over the higher of the ground below it and the ground it goes to (a step up) */
            float under = fmaxf(ground_at(c, px, pz), s->target[1]);
            ankle_goal(c, leg, px, under + c->desc.dims.ankle_height + 0.1f * hs * p->lift_knee, pz, goal);
            clear_of_stance(c, leg, goal);
            swing_leg_ik(c, leg, goal);
            /* the knee bends at least as the paper's lifted posture asks; a step straight back,
             * the body moving straight back, bends it fully, so the toes clear the ground as the
             * foot swings back */
            float sx = s->target[0] - s->lift_from[0], sz = s->target[2] - s->lift_from[2];
            float back = -(sx * sinf(hh) + sz * cosf(hh)), len = sqrtf(sx * sx + sz * sz);
            float cm[3], cv[3];
            rc_character_com(c, cm, cv);
            float vb = -(cv[0] * sinf(hh) + cv[2] * cosf(hh)), vs = sqrtf(cv[0] * cv[0] + cv[2] * cv[2]);
            int backward = back > 0.1f * hs && back > 0.8f * len && vb > 0.8f * vs;
            float knee_min = backward ? p->lift_knee : 0.5f * p->lift_knee;
            c->hold[k_knee[leg]][0] = fmaxf(c->hold[k_knee[leg]][0], knee_min);
        } else {
            /* 4.4: the foot travels to the target, coming down as it arrives. */
            float foot[3], goal[3];
            rc_body_pos(c, k_foot[leg], foot);
            float remaining = dist_xz(foot, s->target);
            /* clearance shrinks as the foot arrives and as the place phase runs out; at the end
             * the goal is a little below the ground so the foot is set down firmly */
            float hs = c->def.height / 1.75f;
            float late = fminf(1.0f, c->step_time / fmaxf(0.05f, 0.6f * p->place_time));
            /* A foot stepping back that has not yet passed under its hip swings through with its
             * knee bent and clear of the ground: a leg straightening toward a target behind the
             * hip strikes the ground short of it, which a body falling back fast always does to a
             * foot that lags it (the short steps then made longer pushes take shorter steps).
             * Forward and side steps go without it: measured, it brought the legs into contact
             * in two side-push falls and helped nothing there. */
            float hip0[3], sd[2] = {s->target[0] - s->lift_from[0], s->target[2] - s->lift_from[2]};
            hip_world(c, leg, hip0);
            float sn = sqrtf(sd[0] * sd[0] + sd[1] * sd[1]);
            int through = 1;
            float hh = rc_character_heading(c);
            int back_step = -(sd[0] * sinf(hh) + sd[1] * cosf(hh)) > 0.5f * sn;
            if (sn > 0.1f * hs && back_step) {
                float ahead = ((foot[0] - hip0[0]) * sd[0] + (foot[2] - hip0[2]) * sd[1]) / sn;
                float beyond = ((s->target[0] - hip0[0]) * sd[0] + (s->target[2] - hip0[2]) * sd[1]) / sn;
                through = ahead > 0.0f || beyond < 0.1f * hs;
            }
            if (!through) late = 0.0f;
            float clearance = fminf(0.07f * hs, 0.6f * remaining) * (1.0f - late) - 0.03f * hs * fmaxf(late, 1.0f - remaining / (0.1f * hs));
            /* the goal leads the foot's own motion a little (a damping in space), so a fast
             * swing slows onto the target instead of overshooting it */
            float fvel[3];
            rc_body_vel(c, k_foot[leg], fvel);
            /* over ground that is higher on the way than at the target (a step back down a
             * slope, off a kerb) the clearance is over the ground under the foot, fading into the
             * target's as the foot arrives: the swing does not scuff the ground short of it */
            float base = s->target[1];
            {
                float over = ground_at(c, foot[0], foot[2]) - s->target[1];
                float fade = glm_clamp(remaining / (0.15f * hs), 0.0f, 1.0f);
                if (over > 0.0f) base += over * fade * fade * (3.0f - 2.0f * fade);
            }
            ankle_goal(c, leg, s->target[0], base + c->desc.dims.ankle_height + clearance, s->target[2], goal);
            goal[0] -= RC_SWING_LEAD * fvel[0], goal[2] -= RC_SWING_LEAD * fvel[2];
            clear_of_stance(c, leg, goal);
            swing_leg_ik(c, leg, goal);
            if (!through) c->hold[k_knee[leg]][0] = fmaxf(c->hold[k_knee[leg]][0], 0.5f * p->lift_knee);
            /* With a straight support leg the swing foot reaches the ground only right under
             * the hip; a step of length d needs the hip lower by about h - sqrt(L^2 - d^2). The
             * support knee yields that much (a knee bend t lowers the hip by ~L t^2 / 4). */
            {
                float hip[3];
                hip_world(c, leg, hip);
                float L = 0.98f * (c->desc.dims.thigh + c->desc.dims.shin);
                float dxz = dist_xz(hip, goal);
                float reach_y = dxz < L ? sqrtf(L * L - dxz * dxz) : 0.0f;
                float drop = (hip[1] - (goal[1] - 0.01f)) - reach_y;
                if (drop > 0) {
                    int st = 1 - leg;
                    /* falling backward, a bent support knee would sit the body down onto it: it
                     * yields less there */
                    float cm[3], cv[3];
                    rc_character_com(c, cm, cv);
                    float fv = cv[0] * sinf(hh) + cv[2] * cosf(hh), sp = sqrtf(cv[0] * cv[0] + cv[2] * cv[2]);
                    float cap = fv < -0.7f * sp ? 0.25f : 0.8f;
                    /* a step down (ground lower at the target than under the support foot) needs
                     * the bend for its depth on top of a level step's, backward too (up to 1.1
                     * rad) */
                    float st_ground[3];
                    foot_ground(c, st, st_ground);
                    float down = st_ground[1] - s->target[1];
                    if (down > 0.0f) cap = fmaxf(cap, fminf(1.1f, 2.0f * sqrtf(down / L) + 0.8f));
                    /* stepping down, drop is what is still missing after the knee's bend now
                     * (which has lowered the hip by ~L k^2 / 4 already): it bends to the angle
                     * that lowers it by both. (On level ground the bend is taken from straight:
                     * measured, the cumulative bend there cost four of the flat report's
                     * targets: slides, leg contact, step counts, return error.) */
                    float kb = 0.0f;
                    if (down > 0.0f) {
                        float k_now[2], k_rate[2];
                        rc_character_joint_angles(c, k_knee[st], k_now, k_rate);
                        kb = fmaxf(k_now[0], 0.0f);
                    }
                    float bend = fminf(cap, kb > 0.0f ? sqrtf(kb * kb + 4.0f * drop / L) : 2.0f * sqrtf(drop / L));
                    c->hold[k_knee[st]][0] = fmaxf(c->hold[k_knee[st]][0], bend);
                }
            }
            /* the gradually increasing guide force toward the target */
            s->guide = fminf(s->guide + p->foot_force_rate * scale * h, p->foot_force_max * scale);
            float dir[3] = {s->target[0] - foot[0], 0.0f, s->target[2] - foot[2]};
            float n = sqrtf(dir[0] * dir[0] + dir[2] * dir[2]);
            /* near the target it also brakes the foot's horizontal motion, so a fast swing comes
             * to rest on the target instead of carrying on past it */
            float fv[3];
            rc_body_vel(c, k_foot[leg], fv);
            float pull = n > 1e-4f ? fminf(1.0f, n / 0.05f) / n : 0.0f;
            float brake = fmaxf(0.0f, 1.0f - n / (0.15f * hs)) / RC_FOOT_BRAKE_SPEED;
            float f[3] = {s->guide * (pull * dir[0] - brake * fv[0]), 0.0f, s->guide * (pull * dir[2] - brake * fv[2])};
            float fm = sqrtf(f[0] * f[0] + f[2] * f[2]);
            if (fm > s->guide) f[0] *= s->guide / fm, f[2] *= s->guide / fm;
            if (fm > 1e-3f) {
                if (p->torque_only) { /* the hip, knee and ankle make it, against the pelvis */
                    rc_character_virtual_force(c, k_foot[leg], RC_BODY_PELVIS, foot, f);
                    note_assist(f, as->foot_force, &as->peak_foot);
                } else {
                    add_assist(c, k_foot[leg], f, as->foot_force, &as->peak_foot, RC_BODY_PELVIS);
                }
            }
        }
        flat_ankle(c, leg);
    }

    /* 4.4, eq. 5: the root yaw torque turns the body to the heading the leg-crossing constraint
     * asks for. Beyond the paper it also holds that heading at other times: the hips have no
     * twist axis, so a swinging leg would otherwise spin the body on its support foot. */
    {
        float w[3];
        rc_body_angvel(c, RC_BODY_PELVIS, w);
        float err = s->want_heading - rc_character_heading(c);
        while (err > GLM_PIf) err -= 2 * GLM_PIf;
        while (err < -GLM_PIf) err += 2 * GLM_PIf;
        float tmax = p->tau_max * scale * c->def.height / 1.75f;
        float k = tmax / fmaxf(p->phi_max, 0.05f), d = 0.12f * k;
        float tq = glm_clamp(k * err - d * w[1], -tmax, tmax);
        float t[3] = {0.0f, tq, 0.0f};
        if (p->torque_only) {
            /* between the pelvis and the feet it stands on (their friction takes it); in the air
             * there is nothing to turn against */
            int feet[2], nf = 0;
            for (int leg = 0; leg < 2; ++leg)
                if (on_ground(c, leg) && !(stepping && leg == s->leg)) feet[nf++] = leg;
            if (nf == 0) tq = 0.0f;
            for (int i = 0; i < nf; ++i) {
                float ti[3] = {0.0f, tq / (float)nf, 0.0f};
                rc_character_torque_pair(c, RC_BODY_PELVIS, k_foot[feet[i]], ti);
            }
        } else {
            rc_body_add_torque(c, RC_BODY_PELVIS, t);
        }
        as->yaw_torque = tq;
        if (fabsf(tq) > as->peak_yaw) as->peak_yaw = fabsf(tq);
    }

    /* 4.4: a force on the head toward the vertical axis through the body's support keeps the
     * upper body up and "stops gravity from toppling it": the one helper that holds the body
     * as a whole, so it is capped (head_force_max) and reported. The axis passes through the
     * feet on the ground (their midpoint, or the support foot), offset as the head was over
     * the feet before the force. */
    {
        float head[3], sup[3] = {0, 0, 0}, want[3], y[4];
        int n = 0, legs[2];
        for (int leg = 0; leg < 2; ++leg) {
            if (stepping && leg == s->leg) continue;
            if (!on_ground(c, leg) && stepping) continue;
            float f[3];
            foot_ground(c, leg, f);
            glm_vec3_add(sup, f, sup);
            legs[n++] = leg;
        }
        if (n > 0) {
            glm_vec3_scale(sup, 1.0f / (float)n, sup);
            rc_body_pos(c, RC_BODY_HEAD, head);
            yaw_quat(rc_character_heading(c), y);
            rc_qrot(y, s->head_offset, want);
            float ex = head[0] - sup[0] - want[0], ez = head[2] - sup[2] - want[2];
            float g = p->head_force_gain * scale, cap = p->head_force_max * scale;
            float mag = g * sqrtf(ex * ex + ez * ez);
            float k = mag > cap && mag > 0 ? cap / mag : 1.0f;
            float f[3] = {-g * ex * k, 0.0f, -g * ez * k};
            if (p->torque_only) {
                /* the joints from the head down to each support foot make it: the trunk is held
                 * against the stance legs, whose feet take the reaction on the ground */
                float fs[3] = {f[0] / (float)n, 0.0f, f[2] / (float)n};
                /* (measured on the standing matrix, paper placement: with only this helper made
                 * internal, the chain ending at the stance thigh (the hip taking the reaction, as
                 * in SIMBICON's torso control) recovered 150 of 432, at the pelvis 146, down to the
                 * foot 227; with every helper internal, ending at the shin 95, capping the force
                 * so that the ankle torque keeps the centre of pressure inside the foot 116, and
                 * this 134) */
                for (int i = 0; i < n; ++i) rc_character_virtual_force(c, RC_BODY_HEAD, k_foot[legs[i]], head, fs);
                note_assist(f, as->head_force, &as->peak_head);
            } else {
                add_assist(c, RC_BODY_HEAD, f, as->head_force, &as->peak_head, -1);
            }
        }
    }

    /* 4.4: a planted foot is held where it landed; so is a foot that was in the air when the
     * reaction began (a walk's swing) and has come down since without a step of the controller. */
    s->pin_now[0] = s->pin_now[1] = 0.0f;
    for (int leg = 0; leg < 2; ++leg) {
        if ((stepping && leg == s->leg) || !on_ground(c, leg)) continue;
        if (!s->pinned[leg]) {
            foot_ground(c, leg, s->pin[leg]);
            s->pinned[leg] = 1;
        }
        float foot[3], v[3], vg[3];
        rc_body_pos(c, k_foot[leg], foot);
        rc_body_vel(c, k_foot[leg], v);
        /* on moving ground (a platform) the anchor goes with it and the foot is damped against it */
        rc_ground_velocity_under(c, foot, vg);
        s->pin[leg][0] += vg[0] * h, s->pin[leg][2] += vg[2] * h;
        v[0] -= vg[0], v[2] -= vg[2];
        const float k = 75000.0f * scale, d = 600.0f * scale;
        /* The pin acts like static friction: beyond its cap the foot slips, and the anchor slips
         * with it (to where the spring pulls at the cap), so a foot that did slip is not yanked
         * back to where it first landed when its load changes. */
        float ex = foot[0] - s->pin[leg][0], ez = foot[2] - s->pin[leg][2], e = sqrtf(ex * ex + ez * ez);
        float cap = p->pin_force_max * scale;
        float emax = cap / k;
        if (e > emax) {
            s->pin[leg][0] = foot[0] - ex * emax / e;
            s->pin[leg][2] = foot[2] - ez * emax / e;
        }
        float f[3] = {-k * (foot[0] - s->pin[leg][0]) - d * v[0], 0.0f, -k * (foot[2] - s->pin[leg][2]) - d * v[2]};
        float m = sqrtf(f[0] * f[0] + f[2] * f[2]);
        if (m > cap) f[0] *= cap / m, f[2] *= cap / m;
        if (p->torque_only) continue; /* the anchor is kept (a foot reaches for it), not the force */
        add_assist(c, k_foot[leg], f, as->pin_force, &as->peak_pin, -1);
        s->pin_now[leg] = sqrtf(f[0] * f[0] + f[2] * f[2]);
    }
    if (!p->torque_only) { /* what the forces from outside the body added to its momentum */
        rc_character_state_ext* st = &c->state_ext;
        for (int k = 0; k < 3; ++k) st->helper_momentum[k] += (as->head_force[k] + as->pin_force[k]) * h;
        st->helper_yaw_momentum += as->yaw_torque * h;
    }
    float* imp = c->state.assist_impulse;
    imp[0] += glm_vec3_norm(as->head_force) * h;
    imp[1] += glm_vec3_norm(as->foot_force) * h;
    imp[2] += glm_vec3_norm(as->pin_force) * h;
    imp[3] += fabsf(as->yaw_torque) * h;
}

static float horizontal_speed_rel(const rc_character* c)
{
    float com[3], v[3];
    rc_character_com(c, com, v);
    float dx = v[0] - c->kin_com_vel[0], dz = v[2] - c->kin_com_vel[2];
    return sqrtf(dx * dx + dz * dz);
}

static void plant(rc_character* c)
{
    rc_step_state* s = &c->step;
    int leg = s->leg;
    foot_ground(c, leg, s->pin[leg]);
    s->pinned[leg] = 1;
    c->state.step_count += 1;
    s->steps_since_force += 1;
    float len = dist_xz(s->pin[leg], s->lift_from);
    float at[3] = {s->pin[leg][0], ground_at(c, s->pin[leg][0], s->pin[leg][2]), s->pin[leg][2]};
    rc_character_push_event(c, RC_EVENT_PLANT, leg, at);
    take_settle(c);
    c->state.last_step_length = len;
    s->last_leg = leg;
    s->leg = -1;
    s->first = 0;
    c->state.step_phase = RC_STEP_NONE;
    c->state.stepping_leg = -1;
    c->state.phase_time = 0.0f;
    c->step_time = 0.0f;
}

/* Beyond the paper: a recovery step taken while the body still drifts sideways lands no
 * closer in than the lateral capture point, as the other steps do (onto the kinematic foot
 * position exactly, the drift would carry the body past its new stance and into another step). */
static void recovery_guard(rc_character* c)
{
    float com[3], vel[3];
    rc_character_com(c, com, vel);
    for (int k = 0; k < 3; k += 2) vel[k] -= c->kin_com_vel[k];
    lateral_guard(c, c->step.leg, com, vel, c->step.target);
    c->step.target[1] = ground_at(c, c->step.target[0], c->step.target[2]);
    float stance[3];
    foot_ground(c, 1 - c->step.leg, stance);
    rc_ground_foothold(c, k_foot[c->step.leg], rc_character_heading(c), stance[1], stance, c->step.target);
    memcpy(c->state.foot_target, c->step.target, sizeof c->step.target);
}

/* Recovery (4.2): align the kinematic motion around the planted foot; if the other foot is
 * already where the aligned motion has it, hand back; else step there. */
static void try_recover(rc_character* c, int may_hand_back)
{
    rc_step_state* s = &c->step;
    int stance = s->last_leg >= 0 ? s->last_leg : (on_ground(c, 0) || !on_ground(c, 1) ? 0 : 1);
    if (!on_ground(c, stance) && on_ground(c, 1 - stance)) stance = 1 - stance;
    int other = 1 - stance;
    /* the alignment: the target's heading turned onto today's, its stance foot onto ours */
    float kin_heading = rc_heading_of(c->target.root_rotation);
    float yaw = rc_character_heading(c) - kin_heading;
    rc_transform tb[RC_BODY_COUNT];
    rc_character_pose_to_bodies(c, &c->target, tb);
    float q[4], ks[3], ko[3];
    yaw_quat(yaw, q);
    rc_qrot(q, tb[k_foot[stance]].position, ks);
    rc_qrot(q, tb[k_foot[other]].position, ko);
    float actual[3];
    foot_ground(c, stance, actual);
    float t[3] = {actual[0] - ks[0], 0.0f, actual[2] - ks[2]};
    float kin_other[3] = {ko[0] + t[0], 0.0f, ko[2] + t[2]};
    float now_other[3];
    foot_ground(c, other, now_other);
    float kin_speed = sqrtf(c->kin_com_vel[0] * c->kin_com_vel[0] + c->kin_com_vel[2] * c->kin_com_vel[2]);
    const float hs = c->def.height / 1.75f;
    /* A moving animation is rejoined on the go, whichever foot stands where: the blend back
     * makes up the difference in the air (src/reaction/foot_lock.c) */
    int in_place = dist_xz(kin_other, now_other) < 0.06f * hs || kin_speed > 0.3f;
    if (!may_hand_back && (in_place || s->recovering)) return; /* nothing to step; wait to settle */
    if (in_place || s->recovering) {
        /* hand back: BLENDING from the simulated pose to the aligned kinematic motion */
        c->align_yaw = yaw;
        /* raised by the ground's rise from under the animation's stance foot to under ours (a
         * step up a stair; 0 on level ground) */
        const float* kf = tb[k_foot[stance]].position;
        /* (the animation's ground is looked for from above its own foot: the character may have
         * stepped far down a slope from it; no ground under either foot: no rise) */
        float anim_ground = rc_ground_y_from(c, kf[0], kf[2], kf[1] + RC_FOOTHOLD_RISE * hs, NULL), rise = 0.0f;
        if (actual[1] > RC_GROUND_NONE && anim_ground > RC_GROUND_NONE) rise = actual[1] - anim_ground;
        c->align_pos[0] = t[0], c->align_pos[1] = rise, c->align_pos[2] = t[2];
        rc_character_bodies_to_pose(c, &s->blend_from);
        rc_character_push_event(c, RC_EVENT_RECOVERED, 0, c->state.com);
        c->blend_start = 1;
        return;
    }
    /* the recovery step onto the kinematic foot */
    s->recovering = 1;
    begin_step(c, other);
    memcpy(s->target, kin_other, sizeof kin_other);
    s->tau = 0.0f;
    recovery_guard(c); /* also reports the target in the state */
}

/* Is the capture point outside the feet's support area (shrunk by a margin)? */
static int needs_step(const rc_character* c, float margin_scale)
{
    float com[3], v[3];
    rc_character_com(c, com, v);
    float g = fmaxf(rc_ground_gravity(c), 0.1f);
    float t = capture_time(c, com);
    float cp[2] = {com[0] + t * v[0], com[2] + t * v[2]};
    /* A push still acting needs the centre of pressure moved by F h / (m g) (h: its height over
     * the ground) to be resisted by the feet; where that leaves the feet, a sustained push is
     * stepped into instead of leaned on. */
    float m = c->def.mass;
    for (int32_t i = 0; i < c->force_count; ++i) {
        const rc_timed_force* f = &c->forces[i];
        float at[3];
        rc_body_point(c, f->body, f->local_point, at);
        float hgt = fmaxf(at[1] - ground_at(c, at[0], at[2]), 0.0f);
        cp[0] += f->force[0] * hgt / (m * g);
        cp[1] += f->force[2] * hgt / (m * g);
    }
    /* the support area in the heading frame: between the feet laterally, heel to toe */
    float h = rc_character_heading(c);
    float f[2] = {sinf(h), cosf(h)}, l[2] = {cosf(h), -sinf(h)};
    float lo_l = 1e9f, hi_l = -1e9f, lo_f = 1e9f, hi_f = -1e9f;
    for (int leg = 0; leg < 2; ++leg) {
        float p[3];
        rc_body_pos(c, k_foot[leg], p);
        const float* e = c->desc.bodies[k_foot[leg]].half_extents;
        float pl = p[0] * l[0] + p[2] * l[1], pf = p[0] * f[0] + p[2] * f[1];
        lo_l = fminf(lo_l, pl - e[0]), hi_l = fmaxf(hi_l, pl + e[0]);
        lo_f = fminf(lo_f, pf - e[2]), hi_f = fmaxf(hi_f, pf + e[2]);
    }
    const float margin = margin_scale * c->desc.dims.foot_width;
    float cl = cp[0] * l[0] + cp[1] * l[1], cf = cp[0] * f[0] + cp[1] * f[1];
    return cl < lo_l + margin || cl > hi_l - margin || cf < lo_f + margin || cf > hi_f - margin;
}

void rc_stepping_post(rc_character* c, float h)
{
    rc_step_state* s = &c->step;
    const rc_params* p = &c->params;
    c->step_time += h;
    c->reaction_time += h;
    /* each pin against the friction its foot could give in the same substep (what the solver
     * measured: mu times the normal force on the foot) */
    for (int leg = 0; leg < 2; ++leg) {
        if (s->pin_now[leg] <= 1e-3f) continue;
        float r = c->foot_grip[leg] > 1e-3f ? fminf(s->pin_now[leg] / c->foot_grip[leg], 1000.0f) : 1000.0f;
        if (r > c->state_ext.pin_friction_ratio) c->state_ext.pin_friction_ratio = r;
    }
    s->force_off_time = c->force_count > 0 ? 0.0f : s->force_off_time + h;
    int down[2] = {on_ground(c, 0), on_ground(c, 1)};
    for (int leg = 0; leg < 2; ++leg) s->foot_air[leg] = down[leg] ? 0.0f : s->foot_air[leg] + h;
    switch (c->state.step_phase) {
    case RC_STEP_NONE: {
        if (!down[0] && !down[1]) {
            /* beyond the paper: in flight (a run), wait for a foot to land */
            s->airborne_time += h;
            if (s->airborne_time > 0.6f) c->want_fall = 1;
            break;
        }
        s->airborne_time = 0.0f;
        if (c->reaction_time < p->step_delay) break; /* a person's reaction time */
        float speed = horizontal_speed_rel(c);
        int both = down[0] && down[1];
        /* A moving animation (a walk, a run) is rejoined on the go: once the body moves with it
         * again (within balanced_speed) and the foot it just planted is one the animation has
         * on the ground, the animation is re-aligned around that foot and blended back in. */
        float kin_speed = sqrtf(c->kin_com_vel[0] * c->kin_com_vel[0] + c->kin_com_vel[2] * c->kin_com_vel[2]);
        /* the faster the animation, the larger the disturbance its own next strides absorb: the
         * blend back takes over once the body is within 40% of the animation's speed of it */
        float rejoin = fmaxf(p->balanced_speed, 0.4f * kin_speed);
        int planted = s->last_leg >= 0 ? down[s->last_leg] : (down[0] || down[1]);
        if (kin_speed > 0.3f && planted && speed < rejoin && c->force_count == 0) {
            try_recover(c, 1);
            break;
        }
        /* right after a plant, the stance gets a moment to absorb the motion: step again at
         * once only if the capture point is well outside the feet */
        float margin = c->state.step_count > 0 && c->step_time < 0.15f ? -0.5f : 0.25f;
        int outside = needs_step(c, margin);
        if (both && !outside) {
            /* a moving animation, and the body has come to a stop on both feet: walk on by
             * blending back into the re-aligned animation */
            float absolute = sqrtf((c->state.com_velocity[0]) * (c->state.com_velocity[0]) +
                                   (c->state.com_velocity[2]) * (c->state.com_velocity[2]));
            if (kin_speed > 0.3f && absolute < p->handback_speed && c->force_count == 0) {
                s->quiet_time += h;
                if (s->quiet_time > 0.25f) try_recover(c, 1);
                break;
            }
            if (speed < p->handback_speed && c->force_count == 0) {
                s->quiet_time += h;
                if (s->quiet_time > 0.25f) try_recover(c, 1); /* hand back, or the recovery step */
            } else {
                s->quiet_time = 0.0f;
                /* 4.2: balance is being regained: the next step goes onto the kinematic foot */
                if (speed < p->balanced_speed && c->step_time > 0.15f && c->force_count == 0) try_recover(c, 0);
            }
            break;
        }
        s->quiet_time = 0.0f;
        if (s->steps_since_force >= p->max_steps) { /* each new push gets its own budget */
            c->want_fall = 1;
            break;
        }
        if (both && !outside) break;
        int32_t leg;
        if (s->first || s->last_leg < 0) {
            rc_plan_input in;
            memset(&in, 0, sizeof in);
            rc_character_com(c, in.com, in.com_vel);
            foot_ground(c, 0, in.foot[0]);
            foot_ground(c, 1, in.foot[1]);
            in.contact[0] = down[0], in.contact[1] = down[1];
            memcpy(in.force, s->force_seen, sizeof in.force);
            in.heading = rc_character_heading(c);
            leg = rc_choose_leg(&in); /* 4.1 */
        } else {
            leg = 1 - s->last_leg; /* then the other leg, and so on */
            if (!down[1 - leg]) break; /* wait until the foot just planted bears weight */
        }
        if (leg >= 0) {
            s->recovering = 0; /* an eq. 3/4 step: balance is not there yet */
            begin_step(c, leg);
        }
        break;
    }
    case RC_STEP_LIFT: {
        int leg = s->leg;
        if (!down[leg] || foot_height(c, leg) > 0.01f) s->lifted = 1;
        /* the lift ends on time, or when the foot is up (hip and knee at their targets) */
        int reached = s->lifted && foot_height(c, leg) > 0.06f * c->def.height / 1.75f;
        if (!s->recovering) plan_target(c, leg); /* the target tracks the COM while the foot lifts */
        else recovery_guard(c);
        if (c->step_time >= p->lift_time || reached) {
            c->state.step_phase = RC_STEP_PLACE;
            c->state.phase_time = 0.0f;
            c->step_time = 0.0f;
        }
        break;
    }
    case RC_STEP_PLACE: {
        int leg = s->leg;
        if (!down[leg] || foot_height(c, leg) > 0.01f) s->lifted = 1;
        /* The COM keeps moving (and, over one foot, tipping) while the foot swings: the target
         * follows it until the foot is about to land, so the step catches the motion there is
         * at touch-down, not the one there was at lift-off. */
        if (foot_height(c, leg) > 0.015f * c->def.height / 1.75f) {
            if (!s->recovering) plan_target(c, leg);
            else recovery_guard(c);
        }
        float foot[3];
        rc_body_pos(c, k_foot[leg], foot);
        float remaining = dist_xz(foot, s->target);
        int touching = down[leg] || foot_height(c, leg) < 0.004f;
        /* a foot still skidding over the ground is not planted yet: it would slide out from under
         * the body as soon as the other foot lifts */
        float fv[3];
        rc_body_vel(c, k_foot[leg], fv);
        int settled = fv[0] * fv[0] + fv[2] * fv[2] < 0.36f || c->step_time > p->place_time;
        if (s->lifted && touching && settled && (remaining < 0.06f || c->step_time > 0.5f * p->place_time)) plant(c);
        else if (c->step_time > p->place_time && touching) plant(c);
        else if (c->step_time > 2.0f * p->place_time) c->want_fall = 1;
        break;
    }
    default: break;
    }
}

void rc_stepping_blend_pose(const rc_character* c, const rc_pose* to, float w, rc_pose* out)
{
    const rc_pose* a = &c->step.blend_from;
    const rc_pose* b = to;
    float sm = w * w * (3.0f - 2.0f * w);
    for (int k = 0; k < 3; ++k) out->root_position[k] = a->root_position[k] + sm * (b->root_position[k] - a->root_position[k]);
    rc_qslerp(a->root_rotation, b->root_rotation, sm, out->root_rotation);
    /* Joints blend in their own angles, so a blended pose stays one the joints can take; the
     * part of the animation's rotation the joint cannot represent (if any) fades in on top and
     * is whole at the end, where the output becomes the animation itself. */
    for (int j = 0; j < RC_JOINT_COUNT; ++j) {
        const rc_joint_desc* jd = &c->desc.joints[j];
        const float* a2 = jd->dof == 2 ? jd->axis2 : NULL;
        float ta[2], tb[2], qb[4], inv[4], res[4], id[4] = {0, 0, 0, 1}, part[4];
        rc_joint_decompose(a->joint_rotations[j], jd->axis1, a2, &ta[0], &ta[1]);
        rc_joint_decompose(b->joint_rotations[j], jd->axis1, a2, &tb[0], &tb[1]);
        rc_joint_compose(jd->axis1, a2, ta[0] + sm * (tb[0] - ta[0]), ta[1] + sm * (tb[1] - ta[1]), out->joint_rotations[j]);
        rc_joint_compose(jd->axis1, a2, tb[0], tb[1], qb);
        rc_qconj(qb, inv);
        rc_qmul(inv, b->joint_rotations[j], res);
        if (rc_quat_angle_between(res, id) > 1e-6f) {
            rc_qslerp(id, res, sm, part);
            rc_qmul(out->joint_rotations[j], part, out->joint_rotations[j]);
        }
    }
    out->foot_contact[0] = b->foot_contact[0];
    out->foot_contact[1] = b->foot_contact[1];
}
