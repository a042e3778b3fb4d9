#include "reaction/foot_lock.h"

#include <math.h>
#include <string.h>

#include "character/character.h"
#include "character/leg_ik.h"
#include "math/pose_math.h"
#include "reaction/controller.h"
#include "reaction/ground.h"

#define RC_LOCK_REACH 0.35f        /* of the leg's length: a lock this far from the animation's foot lets go */
#define RC_LOCK_LIFTED 0.02f       /* m: an animation foot of unknown contact this far up is lifted */
#define RC_SWING_HEIGHT 0.06f      /* of the height / 1.75 m: the top of a swing through the air (m) */
#define RC_SWING_MIN_TIME 0.25f    /* s: the shortest swing (after the blend, or late in it) */
#define RC_SWING_NEEDED 0.02f      /* m: a foot this far from where the animation plants it swings there */

static const int32_t k_foot[2] = {RC_BODY_L_FOOT, RC_BODY_R_FOOT};

static float smooth(float x)
{
    x = glm_clamp(x, 0.0f, 1.0f);
    return x * x * (3.0f - 2.0f * x);
}

static int anim_planted(const rc_character* c, const rc_pose* anim, const rc_transform b[RC_BODY_COUNT], int leg)
{
    int32_t flag = anim->foot_contact[leg];
    if (flag != RC_CONTACT_UNKNOWN) return flag == RC_CONTACT_ON;
    return rc_ground_sole_height(c, b, k_foot[leg]) < RC_LOCK_LIFTED;
}

static void start_swing(rc_foot_locks* L, int leg, const rc_transform* from, float duration)
{
    L->mode[leg] = RC_FOOT_SWING;
    L->at[leg] = *from;
    L->swing_t[leg] = 0.0f;
    L->swing_T[leg] = fmaxf(duration, RC_SWING_MIN_TIME);
}

void rc_foot_locks_take(rc_character* c, const rc_pose* anim, float blend_time)
{
    rc_foot_locks* L = &c->locks;
    rc_transform b[RC_BODY_COUNT], a[RC_BODY_COUNT];
    rc_character_read_bodies(c, b);
    rc_character_pose_to_bodies(c, anim, a);
    for (int leg = 0; leg < 2; ++leg) {
        int planted = anim_planted(c, anim, a, leg);
        L->planted[leg] = planted;
        L->at[leg] = b[k_foot[leg]];
        /* a foot in the air goes to the animation's through the air: blending its leg's angles
         * instead could scrape it along the ground on the way */
        if ((c->ground_contacts >> k_foot[leg]) & 1u) L->mode[leg] = RC_FOOT_LOCKED;
        else start_swing(L, leg, &b[k_foot[leg]], blend_time);
    }
}

void rc_foot_locks_hold_planted(rc_character* c)
{
    rc_foot_locks* L = &c->locks;
    rc_pose anim, out;
    rc_transform a[RC_BODY_COUNT], o[RC_BODY_COUNT];
    rc_controller_target_pose(c, &anim);
    rc_controller_output_pose(c, &out);
    rc_character_pose_to_bodies(c, &anim, a);
    rc_character_pose_to_bodies(c, &out, o);
    for (int leg = 0; leg < 2; ++leg) {
        int planted = anim_planted(c, &anim, a, leg);
        if (L->mode[leg] == RC_FOOT_FREE && planted) {
            L->mode[leg] = RC_FOOT_LOCKED;
            L->at[leg] = o[k_foot[leg]];
        }
        if (L->mode[leg] == RC_FOOT_FREE) L->planted[leg] = planted;
    }
}

void rc_foot_locks_clear(rc_character* c) { memset(&c->locks, 0, sizeof c->locks); }

int32_t rc_foot_locks_any(const rc_character* c) { return c->locks.mode[0] != RC_FOOT_FREE || c->locks.mode[1] != RC_FOOT_FREE; }

void rc_foot_locks_update(rc_character* c, const rc_pose* anim, const rc_pose* out, float blend_left, float dt)
{
    rc_foot_locks* L = &c->locks;
    if (!c->params.foot_locks) { /* off (perhaps just now, by rc_character_set_params) */
        memset(L, 0, sizeof *L);
        return;
    }
    rc_transform a[RC_BODY_COUNT], o[RC_BODY_COUNT];
    rc_character_pose_to_bodies(c, anim, a);
    int have_out = 0;
    const float leg_len = c->desc.dims.thigh + c->desc.dims.shin;
    for (int leg = 0; leg < 2; ++leg) {
        int planted = anim_planted(c, anim, a, leg);
        const rc_transform* af = &a[k_foot[leg]];
        if (L->mode[leg] == RC_FOOT_LOCKED) {
            /* a foot on moving ground (a platform) is carried with it */
            float vg[3];
            rc_ground_velocity_under(c, L->at[leg].position, vg);
            for (int k = 0; k < 3; k += 2) L->at[leg].position[k] += vg[k] * dt;
            /* the animation lifts the foot, or stands it somewhere else: it goes there through the air */
            float dx = af->position[0] - L->at[leg].position[0], dz = af->position[2] - L->at[leg].position[2];
            int far = sqrtf(dx * dx + dz * dz) > RC_LOCK_REACH * leg_len;
            if ((!planted || far) && out) {
                if (!have_out) rc_character_pose_to_bodies(c, out, o), have_out = 1;
                start_swing(L, leg, &o[k_foot[leg]], blend_left);
            }
        } else if (L->mode[leg] == RC_FOOT_SWING) {
            L->swing_t[leg] += dt;
            /* arrived, or down on the ground near the end with the animation's foot planted: it
             * stands there (the animation's own planted foot may still drift a little, rolling
             * onto its sole; the character's does not) */
            int done = L->swing_t[leg] >= L->swing_T[leg];
            if (!done && planted && out && L->swing_t[leg] > 0.7f * L->swing_T[leg]) {
                if (!have_out) rc_character_pose_to_bodies(c, out, o), have_out = 1;
                done = rc_character_sole_y(c, &o[k_foot[leg]], k_foot[leg]) - rc_character_sole_y(c, af, k_foot[leg]) < 0.005f;
                if (done) {
                    L->mode[leg] = RC_FOOT_LOCKED;
                    L->at[leg] = o[k_foot[leg]];
                    done = 0;
                }
            }
            if (done) {
                L->mode[leg] = planted ? RC_FOOT_LOCKED : RC_FOOT_FREE;
                L->at[leg] = *af;
            }
        } else if (planted && !L->planted[leg] && out && c->sway.active) {
            /* a swaying gait puts a foot down: it stands where it lands (the sway's return is made
             * up in the legs, not by the foot sliding with it) */
            if (!have_out) rc_character_pose_to_bodies(c, out, o), have_out = 1;
            L->mode[leg] = RC_FOOT_LOCKED;
            L->at[leg] = o[k_foot[leg]];
        } else if (planted && !L->planted[leg] && out) {
            /* the animation puts this foot down somewhere else than the character shows it (the
             * blend not over yet): the foot would land short of it and slide there; it swings to it */
            if (!have_out) rc_character_pose_to_bodies(c, out, o), have_out = 1;
            const rc_transform* of = &o[k_foot[leg]];
            float dx = af->position[0] - of->position[0], dz = af->position[2] - of->position[2];
            if (sqrtf(dx * dx + dz * dz) > RC_SWING_NEEDED) start_swing(L, leg, of, blend_left);
        }
        L->planted[leg] = planted;
    }
}

/* q's turn about +Y, and the rest (its tilt) */
static void split_yaw(const float q[4], float yaw[4], float tilt[4])
{
    const float up[3] = {0, 1, 0};
    float inv[4];
    rc_quat_axis_angle(up, rc_heading_of(q), yaw);
    rc_qconj(yaw, inv);
    rc_qmul(inv, q, tilt);
}

int32_t rc_foot_locks_apply(const rc_character* c, const rc_pose* anim, rc_pose* pose, float w)
{
    const rc_foot_locks* L = &c->locks;
    if (!rc_foot_locks_any(c)) return 0;
    rc_transform a[RC_BODY_COUNT], b[RC_BODY_COUNT];
    rc_character_pose_to_bodies(c, anim, a);
    rc_character_pose_to_bodies(c, pose, b);
    int32_t moved = 0;
    const float sw_h = RC_SWING_HEIGHT * c->def.height / 1.75f;
    for (int leg = 0; leg < 2; ++leg) {
        const rc_transform* af = &a[k_foot[leg]];
        const rc_transform* at = &L->at[leg];
        float p[3], q[4];
        if (L->mode[leg] == RC_FOOT_LOCKED) {
            /* where it stands; over the blend its height and tilt settle to the animation's (a foot
             * planted on its edge comes down flat), its place and heading stay */
            float s = smooth(w), yaw[4], tilt[4], ay[4], at_tilt[4], settled[4];
            split_yaw(at->rotation, yaw, at_tilt);
            split_yaw(af->rotation, ay, tilt);
            rc_qmul(yaw, tilt, settled);
            rc_qslerp(at->rotation, settled, s, q);
            p[0] = at->position[0], p[2] = at->position[2];
            p[1] = at->position[1] + s * (af->position[1] - at->position[1]);
        } else if (L->mode[leg] == RC_FOOT_SWING) {
            /* through the air from where it left to the animation's foot, landing as the blend ends */
            float s = smooth(L->swing_t[leg] / L->swing_T[leg]);
            float dx = af->position[0] - at->position[0], dz = af->position[2] - at->position[2];
            float top = fminf(sw_h, 0.5f * sqrtf(dx * dx + dz * dz));
            for (int i = 0; i < 3; ++i) p[i] = at->position[i] + s * (af->position[i] - at->position[i]);
            p[1] += 4.0f * top * s * (1.0f - s);
            rc_qslerp(at->rotation, af->rotation, s, q);
        } else {
            continue;
        }
        rc_leg_ik_place(c, pose, leg, p, q);
        if (L->mode[leg] == RC_FOOT_LOCKED) moved |= 1 << leg;
    }
    return moved;
}
