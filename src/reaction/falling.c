#include "reaction/falling.h"

#include <math.h>
#include <string.h>

#include "character/character.h"
#include "math/pose_math.h"

/* the longest the arms reach (s): a fall from standing is down in about 0.8 s */
#define RC_BRACE_TIME 1.5f
/* the tone the arms and the neck keep while they brace, and the legs while they fold, as fractions
 * of their gains (measured on the standing matrix's falls: arms at 0.4 lowered the head's impact
 * speed by 11%, at 0.8 by 14%, with the legs folding at 0.3 by 17%, at 0.6 by 18%) */
#define RC_BRACE_GAIN 0.8f
#define RC_BRACE_LEG_GAIN 0.3f
#define RC_BRACE_KNEE 1.3f
#define RC_BRACE_HIP 1.0f
/* the arms point this far below the horizontal (rad), the head leans this far away from the fall */
#define RC_BRACE_DOWN 0.6f
#define RC_BRACE_ELBOW 0.35f
/* once the hands are down: the elbows' target (they yield) and for how long the arms hold (s) */
#define RC_BRACE_YIELD 1.2f
#define RC_BRACE_ABSORB 0.4f

static const int32_t k_shoulder[2] = {RC_JOINT_L_SHOULDER, RC_JOINT_R_SHOULDER};
static const int32_t k_elbow[2] = {RC_JOINT_L_ELBOW, RC_JOINT_R_ELBOW};
static const int32_t k_forearm[2] = {RC_BODY_L_FOREARM, RC_BODY_R_FOREARM};
static const int32_t k_knee[2] = {RC_JOINT_L_KNEE, RC_JOINT_R_KNEE};
static const int32_t k_hip[2] = {RC_JOINT_L_HIP, RC_JOINT_R_HIP};

static void set_floor(rc_character* c, float g)
{
    c->gain_floor[RC_JOINT_NECK] = g;
    for (int s = 0; s < 2; ++s) {
        c->gain_floor[k_shoulder[s]] = g, c->gain_floor[k_elbow[s]] = g;
        c->gain_floor[k_knee[s]] = g > 0.0f ? RC_BRACE_LEG_GAIN : 0.0f, c->gain_floor[k_hip[s]] = g > 0.0f ? RC_BRACE_LEG_GAIN : 0.0f;
    }
}

void rc_falling_begin(rc_character* c, int brace)
{
    rc_fall_state* f = &c->fall;
    memset(f, 0, sizeof *f);
    if (!brace || !c->params.protective_arms) return;
    /* the way it falls: the COM's horizontal motion, or (slow) the way it leans */
    float com[3], v[3], pelvis[3], head[3];
    rc_character_com(c, com, v);
    rc_body_pos(c, RC_BODY_PELVIS, pelvis);
    rc_body_pos(c, RC_BODY_HEAD, head);
    float dx = v[0], dz = v[2];
    if (dx * dx + dz * dz < 0.04f) dx = head[0] - pelvis[0], dz = head[2] - pelvis[2];
    float n = sqrtf(dx * dx + dz * dz);
    if (n < 1e-4f) { /* straight down: forward */
        float hh = rc_character_heading(c);
        dx = sinf(hh), dz = cosf(hh), n = 1.0f;
    }
    f->dir[0] = dx / n, f->dir[1] = 0.0f, f->dir[2] = dz / n;
    f->bracing = 1;
    f->landed_at = -1.0f;
    set_floor(c, RC_BRACE_GAIN);
}

/* A joint's target that turns its child so that the child's bind-pose axis `from` points along
 * the world direction `to` (through the parent's current rotation), on the joint's own axes. */
static void aim(rc_character* c, int32_t j, const float from[3], const float to[3])
{
    const rc_joint_desc* jd = &c->desc.joints[j];
    float qp[4], qi[4], local[3], q[4];
    rc_body_rot(c, jd->parent, qp);
    rc_qconj(qp, qi);
    rc_qrot(qi, to, local);
    rc_quat_arc(from, local, q);
    float a[2] = {0.0f, 0.0f};
    rc_joint_decompose(q, jd->axis1, jd->dof == 2 ? jd->axis2 : NULL, &a[0], &a[1]);
    rc_character_clamp_to_limits(c, j, a);
    c->hold[j][0] = a[0], c->hold[j][1] = a[1];
}

void rc_falling_apply(rc_character* c, float h)
{
    rc_fall_state* f = &c->fall;
    if (!f->bracing) return;
    f->time += h;
    /* the hands are down: the arms then yield (the elbows bend under the load, their drives
     * damping the fall) for RC_BRACE_ABSORB; the head down or the time up: limp */
    uint32_t hands = (1u << k_forearm[0]) | (1u << k_forearm[1]);
    if (f->landed_at < 0.0f && (c->ground_contacts & hands) && f->time > 0.1f) f->landed_at = f->time;
    if (f->time > RC_BRACE_TIME || (f->landed_at >= 0.0f && f->time > f->landed_at + RC_BRACE_ABSORB) ||
        ((c->ground_contacts >> RC_BODY_HEAD) & 1u)) {
        f->bracing = 0;
        set_floor(c, 0.0f);
        return;
    }
    /* the arms: down and along the fall, so the hands meet the ground ahead of the head */
    const float down = RC_BRACE_DOWN, arm_bind[3] = {0.0f, -1.0f, 0.0f}, up[3] = {0.0f, 1.0f, 0.0f};
    float reach[3] = {f->dir[0] * cosf(down), -sinf(down), f->dir[2] * cosf(down)};
    for (int s = 0; s < 2; ++s) {
        aim(c, k_shoulder[s], arm_bind, reach);
        float e[2] = {f->landed_at >= 0.0f ? RC_BRACE_YIELD : RC_BRACE_ELBOW, 0.0f};
        rc_character_clamp_to_limits(c, k_elbow[s], e);
        c->hold[k_elbow[s]][0] = e[0], c->hold[k_elbow[s]][1] = 0.0f;
    }
    /* the legs fold (knees and hips toward a crouch), which lowers the body before it lands */
    for (int l = 0; l < 2; ++l) {
        c->hold[k_knee[l]][0] = RC_BRACE_KNEE;
        c->hold[k_hip[l]][0] = -RC_BRACE_HIP;
    }
    /* the head: tilted away from the side it falls to (chin up falling forward, tucked falling back) */
    float head_up[3] = {-0.7f * f->dir[0], 1.0f, -0.7f * f->dir[2]};
    float n = sqrtf(head_up[0] * head_up[0] + 1.0f + head_up[2] * head_up[2]);
    for (int k = 0; k < 3; ++k) head_up[k] /= n;
    aim(c, RC_JOINT_NECK, up, head_up);
}
