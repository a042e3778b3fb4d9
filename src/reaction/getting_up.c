#include "reaction/getting_up.h"

#include <math.h>
#include <stdlib.h>
#include <string.h>

#include "character/character.h"
#include "core/error.h"
#include "math/pose_math.h"
#include "reaction/ground.h"

/* The trunk's pull toward the key's root path: a critically damped spring of this frequency
 * (Hz) on the whole character's mass, capped at RC_GETUP_MAX_FORCE body weights; the turn, the
 * same spring on a rod of the character's height and mass, capped at RC_GETUP_MAX_TORQUE body
 * weights times the height. */
#define RC_GETUP_FREQ 1.5f
#define RC_GETUP_MAX_FORCE 2.0f
#define RC_GETUP_MAX_TORQUE 0.5f
/* Built-in motion: seconds per quarter turn of the roll, and for each later key. */
#define RC_GETUP_ROLL_TIME 0.35f
#define RC_GETUP_PRONE_TIME 0.4f
#define RC_GETUP_PUSH_TIME 0.6f
#define RC_GETUP_CROUCH_TIME 0.7f
#define RC_GETUP_STAND_TIME 0.7f
/* A clip blends in from the lying body over this long (s; at most a quarter of the clip). */
#define RC_GETUP_BLEND_IN 0.4f
/* Failure: the pelvis farther than this from its key (m, for 1.75 m) for RC_GETUP_STUCK_TIME. */
#define RC_GETUP_STUCK_DIST 0.35f
#define RC_GETUP_STUCK_TIME 0.5f
/* Standing at the end: leaning at most this (rad) with both feet down and the COM slower than
 * RC_GETUP_STILL (m/s); past the last key for RC_GETUP_HOLD_MAX at most (then, leaning less than
 * RC_GETUP_HOLD_TILT, it is handed back anyway, else it falls). */
#define RC_GETUP_TILT 0.0873f
#define RC_GETUP_STILL 0.25f
#define RC_GETUP_HOLD_MAX 1.5f
#define RC_GETUP_HOLD_TILT 0.26f

#define DEG(x) ((float)(x) * 0.017453292519943295f)
#define BIT(b) (1u << (b))

static const float k_up[3] = {0.0f, 1.0f, 0.0f};

static float smooth(float u) { return u * u * (3.0f - 2.0f * u); }

static void yaw_pitch(float heading, float pitch, float roll, float out[4])
{
    const float x[3] = {1.0f, 0.0f, 0.0f};
    float y[4], p[4], r[4], yp[4];
    rc_quat_axis_angle(k_up, heading, y);
    rc_quat_axis_angle(x, pitch, p);
    rc_quat_axis_angle(k_up, roll, r); /* about the body's own long axis */
    rc_qmul(y, p, yp);
    rc_qmul(yp, r, out);
}

static void key_bodies(const rc_character* c, const rc_getup_key* k, rc_transform t[RC_BODY_COUNT])
{
    rc_pose p;
    memset(&p, 0, sizeof p);
    memcpy(p.root_position, k->root_position, sizeof p.root_position);
    memcpy(p.root_rotation, k->root_rotation, sizeof p.root_rotation);
    rc_character_angles_to_rotations(c, (const float(*)[2])k->angles, p.joint_rotations);
    rc_character_pose_to_bodies(c, &p, t);
}

/* The lowest point of a body's shape at transform t (world y). */
static float shape_low(const rc_character* c, const rc_transform* t, int32_t b)
{
    const rc_body_desc* d = &c->desc.bodies[b];
    const float ax[3][3] = {{1, 0, 0}, {0, 1, 0}, {0, 0, 1}};
    float w[3][3];
    for (int k = 0; k < 3; ++k) rc_qrot(t->rotation, ax[k], w[k]);
    if (d->shape == RC_SHAPE_CAPSULE) {
        float r = d->half_extents[0], half = fmaxf(d->half_extents[1] - r, 0.0f);
        return t->position[1] - fabsf(w[1][1]) * half - r;
    }
    return t->position[1] - fabsf(w[0][1]) * d->half_extents[0] - fabsf(w[1][1]) * d->half_extents[1] -
           fabsf(w[2][1]) * d->half_extents[2];
}

/* The lowest height above the ground of the bodies in mask (the ground asked for above each). */
static float mask_low(const rc_character* c, const rc_transform t[RC_BODY_COUNT], uint32_t mask)
{
    float low = 1e9f;
    for (int32_t b = 0; b < RC_BODY_COUNT; ++b) {
        if (!(mask & BIT(b))) continue;
        float g = rc_ground_y_from(c, t[b].position[0], t[b].position[2], t[b].position[1] + 0.5f * c->def.height, NULL);
        if (g <= RC_GROUND_NONE) g = 0.0f;
        low = fminf(low, shape_low(c, &t[b], b) - g);
    }
    return low;
}

static void mask_mean(const rc_transform t[RC_BODY_COUNT], uint32_t mask, float out[3])
{
    int n = 0;
    out[0] = out[1] = out[2] = 0.0f;
    for (int32_t b = 0; b < RC_BODY_COUNT; ++b) {
        if (!(mask & BIT(b))) continue;
        for (int k = 0; k < 3; ++k) out[k] += t[b].position[k];
        ++n;
    }
    for (int k = 0; k < 3 && n; ++k) out[k] /= (float)n;
}

/* Puts a key's root so that the bodies in anchor have their mean (x, z) at anchor_xz and the
 * lowest body in support touches the ground. */
static void place_key(const rc_character* c, rc_getup_key* k, uint32_t anchor, const float anchor_xz[3], uint32_t support)
{
    rc_transform t[RC_BODY_COUNT];
    for (int pass = 0; pass < 2; ++pass) { /* the second pass sees the ground where the key stands */
        key_bodies(c, k, t);
        float m[3];
        mask_mean(t, anchor, m);
        k->root_position[0] += anchor_xz[0] - m[0];
        k->root_position[2] += anchor_xz[2] - m[2];
        key_bodies(c, k, t);
        k->root_position[1] -= mask_low(c, t, support) - 0.002f * c->def.height / 1.75f;
    }
}

static void set_angles(const rc_character* c, rc_getup_key* k, const float deg[RC_JOINT_COUNT][2])
{
    for (int j = 0; j < RC_JOINT_COUNT; ++j) {
        k->angles[j][0] = DEG(deg[j][0]), k->angles[j][1] = DEG(deg[j][1]);
        rc_character_clamp_to_limits(c, j, k->angles[j]);
    }
}

/* Joint angles of the built-in keys (degrees; the README's axis conventions: hips and shoulders
 * flex forward with negative x, adduct with positive z; knees and elbows flex positive; ankles
 * point the toes down with positive x). Order: waist, back, neck, left shoulder, left elbow,
 * right shoulder, right elbow, left hip, left knee, left ankle, right hip, right knee, right
 * ankle. */
static const float k_tuck[RC_JOINT_COUNT][2] = {{0, 0}, {0, 0}, {0, 0}, {0, 10}, {10, 0}, {0, 10}, {10, 0},
                                               {0, 0}, {5, 0}, {40, 0}, {0, 0}, {5, 0}, {40, 0}};
static const float k_prone[RC_JOINT_COUNT][2] = {{0, 0}, {0, 0}, {-15, 0}, {-40, -40}, {100, 0}, {-40, -40}, {100, 0},
                                                {0, 0}, {10, 0}, {50, 0}, {0, 0}, {10, 0}, {50, 0}};
static const float k_fours[RC_JOINT_COUNT][2] = {{0, 0}, {0, 0}, {-15, 0}, {-90, 0}, {5, 0}, {-90, 0}, {5, 0},
                                                {-88, 0}, {95, 0}, {50, 0}, {-88, 0}, {95, 0}, {50, 0}};
static const float k_crouch[RC_JOINT_COUNT][2] = {{0, 0}, {0, 0}, {0, 0}, {-60, 0}, {20, 0}, {-60, 0}, {20, 0},
                                                 {-88, 0}, {110, 0}, {-55, 0}, {-88, 0}, {110, 0}, {-55, 0}};
static const float k_stand[RC_JOINT_COUNT][2] = {{0, 0}, {0, 0}, {0, 0}, {0, 0}, {5, 0}, {0, 0}, {5, 0},
                                                {0, 0}, {3, 0}, {0, 0}, {0, 0}, {3, 0}, {0, 0}};
#define RC_CROUCH_PITCH DEG(35)

#define TRUNK (BIT(RC_BODY_PELVIS) | BIT(RC_BODY_ABDOMEN) | BIT(RC_BODY_CHEST) | BIT(RC_BODY_L_THIGH) | BIT(RC_BODY_R_THIGH))
#define HANDS (BIT(RC_BODY_L_FOREARM) | BIT(RC_BODY_R_FOREARM))
#define SHINS (BIT(RC_BODY_L_SHIN) | BIT(RC_BODY_R_SHIN))
#define FEET (BIT(RC_BODY_L_FOOT) | BIT(RC_BODY_R_FOOT))

static rc_getup_key* add_key(rc_getup_state* g, float dt)
{
    rc_getup_key* k = &g->keys[g->count];
    *k = g->keys[g->count - 1];
    k->time += dt;
    k->anchor = k->support = 0;
    g->count++;
    return k;
}

/* The built-in get-up, from key 0 (the body as it lies, already in g->keys[0]). */
static void build_procedural(rc_character* c, rc_getup_state* g, float heading)
{
    rc_transform t[RC_BODY_COUNT];
    float pelvis[3], anchor[3];
    memcpy(pelvis, g->keys[0].root_position, sizeof pelvis);
    /* how far round its long axis the body lies from face down (0: face down, pi: face up) */
    float prone[4], inv[4], rel[4];
    yaw_pitch(heading, DEG(90), 0.0f, prone);
    rc_qconj(prone, inv);
    rc_qmul(inv, g->keys[0].root_rotation, rel);
    float roll = rc_quat_twist_angle(rel, k_up);
    int quarters = (int)ceilf(fabsf(roll) / DEG(90) - 0.1f);
    for (int q = 1; q <= quarters; ++q) { /* the roll, a quarter turn at most per key */
        rc_getup_key* k = add_key(g, RC_GETUP_ROLL_TIME);
        set_angles(c, k, k_tuck);
        yaw_pitch(heading, DEG(90), roll * (1.0f - (float)q / (float)quarters), k->root_rotation);
        k->anchor = BIT(RC_BODY_PELVIS), k->support = TRUNK;
        place_key(c, k, k->anchor, pelvis, k->support);
    }
    rc_getup_key* k = add_key(g, RC_GETUP_PRONE_TIME);
    set_angles(c, k, k_prone);
    yaw_pitch(heading, DEG(90), 0.0f, k->root_rotation);
    k->anchor = BIT(RC_BODY_PELVIS), k->support = TRUNK;
    place_key(c, k, k->anchor, pelvis, k->support);
    /* onto hands and knees: the trunk pitched so that both touch the ground */
    k = add_key(g, RC_GETUP_PUSH_TIME);
    set_angles(c, k, k_fours);
    float best = 1e9f, best_pitch = DEG(90);
    for (float pitch = DEG(40); pitch <= DEG(100); pitch += DEG(2)) {
        yaw_pitch(heading, pitch, 0.0f, k->root_rotation);
        key_bodies(c, k, t);
        float d = fabsf(mask_low(c, t, HANDS) - mask_low(c, t, SHINS));
        if (d < best) best = d, best_pitch = pitch;
    }
    yaw_pitch(heading, best_pitch, 0.0f, k->root_rotation);
    k->anchor = BIT(RC_BODY_PELVIS), k->support = HANDS | SHINS;
    place_key(c, k, k->anchor, pelvis, k->support);
    key_bodies(c, k, t);
    mask_mean(t, SHINS, anchor);
    /* back into a crouch over the knees, then stand */
    k = add_key(g, RC_GETUP_CROUCH_TIME);
    set_angles(c, k, k_crouch);
    yaw_pitch(heading, RC_CROUCH_PITCH, 0.0f, k->root_rotation);
    k->anchor = SHINS, k->support = FEET;
    place_key(c, k, k->anchor, anchor, k->support);
    k->feet_down = 1;
    key_bodies(c, k, t);
    mask_mean(t, FEET, anchor);
    k = add_key(g, RC_GETUP_STAND_TIME);
    set_angles(c, k, k_stand);
    yaw_pitch(heading, 0.0f, 0.0f, k->root_rotation);
    k->anchor = FEET, k->support = FEET;
    place_key(c, k, k->anchor, anchor, k->support);
    k->feet_down = 1;
}

float rc_getting_up_lying_heading(const rc_transform t[RC_BODY_COUNT])
{
    float dx = t[RC_BODY_HEAD].position[0] - t[RC_BODY_PELVIS].position[0];
    float dz = t[RC_BODY_HEAD].position[2] - t[RC_BODY_PELVIS].position[2];
    if (dx * dx + dz * dz < 1e-4f) {
        float fwd[3], z[3] = {0.0f, 0.0f, 1.0f};
        rc_qrot(t[RC_BODY_CHEST].rotation, z, fwd);
        dx = fwd[0], dz = fwd[2];
    }
    return atan2f(dx, dz);
}

static int32_t reserve(rc_getup_state* g, int32_t n)
{
    if (n <= g->capacity) return RC_OK;
    rc_getup_key* k = realloc(g->keys, (size_t)n * sizeof *k);
    if (!k) return rc_fail(RC_ERR_OUT_OF_MEMORY, "rc_character_get_up: no memory for %d keys", (int)n);
    g->keys = k;
    g->capacity = n;
    return RC_OK;
}

static void key_from_pose(const rc_character* c, const rc_pose* p, rc_getup_key* k)
{
    memset(k, 0, sizeof *k);
    memcpy(k->root_position, p->root_position, sizeof k->root_position);
    memcpy(k->root_rotation, p->root_rotation, sizeof k->root_rotation);
    rc_character_pose_angles(c, p, k->angles);
}

int32_t rc_getting_up_begin(rc_character* c, const rc_pose* poses, int32_t count, float frame_time)
{
    rc_getup_state* g = &c->getup;
    int32_t r = reserve(g, poses ? count : 16);
    if (r != RC_OK) return r;
    rc_pose now;
    rc_transform t[RC_BODY_COUNT];
    rc_character_bodies_to_pose(c, &now);
    rc_character_read_bodies(c, t);
    float heading = rc_getting_up_lying_heading(t);
    key_from_pose(c, &now, &g->start);
    g->count = 1;
    g->keys[0] = g->start;
    g->time = 0.0f, g->hold_time = 0.0f, g->error_time = 0.0f, g->peak_force = 0.0f;
    g->segment = 0;
    if (!poses) {
        g->procedural = 1;
        g->blend_in = 0.0f;
        build_procedural(c, g, heading);
        g->heading = heading;
    } else {
        /* the clip aligned: its first frame's heading (pelvis to head) turned onto the body's,
         * its pelvis over the body's, its ground (y = 0) onto the world's there */
        g->procedural = 0;
        rc_transform ct[RC_BODY_COUNT];
        rc_character_pose_to_bodies(c, &poses[0], ct);
        float yaw = heading - rc_getting_up_lying_heading(ct), q[4];
        rc_quat_axis_angle(k_up, yaw, q);
        const float* p0 = poses[0].root_position;
        float ground = rc_ground_y_from(c, now.root_position[0], now.root_position[2], now.root_position[1] + 0.5f * c->def.height, NULL);
        if (ground <= RC_GROUND_NONE) ground = 0.0f;
        for (int32_t i = 0; i < count; ++i) {
            rc_getup_key* k = &g->keys[i];
            key_from_pose(c, &poses[i], k);
            k->time = (float)i * frame_time;
            float d[3] = {poses[i].root_position[0] - p0[0], 0.0f, poses[i].root_position[2] - p0[2]}, dr[3];
            rc_qrot(q, d, dr);
            k->root_position[0] = now.root_position[0] + dr[0];
            k->root_position[1] = poses[i].root_position[1] + ground;
            k->root_position[2] = now.root_position[2] + dr[2];
            rc_qmul(q, poses[i].root_rotation, k->root_rotation);
            k->feet_down = poses[i].foot_contact[0] == RC_CONTACT_ON && poses[i].foot_contact[1] == RC_CONTACT_ON &&
                           i >= count / 2;
        }
        g->count = count;
        g->duration = g->keys[count - 1].time;
        g->blend_in = fminf(RC_GETUP_BLEND_IN, 0.25f * g->duration);
        /* it stands up facing the way the clip's last frame faces */
        g->heading = rc_heading_of(g->keys[count - 1].root_rotation);
    }
    g->duration = g->keys[g->count - 1].time;
    return RC_OK;
}

/* The key path at time t: root and joint angles. */
static void sample(const rc_character* c, float t, float pos[3], float rot[4], float angles[RC_JOINT_COUNT][2])
{
    const rc_getup_state* g = &c->getup;
    int32_t i = 0;
    while (i + 1 < g->count && g->keys[i + 1].time <= t) ++i;
    const rc_getup_key* a = &g->keys[i];
    const rc_getup_key* b = i + 1 < g->count ? &g->keys[i + 1] : a;
    float u = b->time > a->time ? glm_clamp((t - a->time) / (b->time - a->time), 0.0f, 1.0f) : 0.0f;
    if (g->procedural) u = smooth(u);
    for (int k = 0; k < 3; ++k) pos[k] = a->root_position[k] + u * (b->root_position[k] - a->root_position[k]);
    rc_qslerp(a->root_rotation, b->root_rotation, u, rot);
    for (int j = 0; j < RC_JOINT_COUNT; ++j)
        for (int k = 0; k < 2; ++k) angles[j][k] = a->angles[j][k] + u * (b->angles[j][k] - a->angles[j][k]);
    if (g->blend_in > 0.0f && t < g->blend_in) { /* a clip blends in from the body as it lay */
        float w = smooth(glm_clamp(t / g->blend_in, 0.0f, 1.0f));
        const rc_getup_key* s = &g->start;
        for (int k = 0; k < 3; ++k) pos[k] = s->root_position[k] + w * (pos[k] - s->root_position[k]);
        float r[4];
        rc_qslerp(s->root_rotation, rot, w, r);
        memcpy(rot, r, sizeof r);
        for (int j = 0; j < RC_JOINT_COUNT; ++j)
            for (int k = 0; k < 2; ++k) angles[j][k] = s->angles[j][k] + w * (angles[j][k] - s->angles[j][k]);
    }
}

static float total_mass(const rc_character* c)
{
    float m = 0.0f;
    for (int b = 0; b < RC_BODY_COUNT; ++b) m += c->desc.bodies[b].mass;
    return m;
}

/* As the motion reaches a key, the next one is placed by where the body's anchor bodies are
 * now (the hands it pushes up from, the feet it rises over), not where the plan had them. */
static void follow_body(rc_character* c)
{
    rc_getup_state* g = &c->getup;
    while (g->segment + 1 < g->count && g->keys[g->segment + 1].time <= g->time) {
        g->segment++;
        if (g->segment + 1 >= g->count) break;
        rc_getup_key* next = &g->keys[g->segment + 1];
        if (!next->anchor) continue;
        rc_transform t[RC_BODY_COUNT];
        float at[3];
        rc_character_read_bodies(c, t);
        mask_mean(t, next->anchor, at);
        place_key(c, next, next->anchor, at, next->support);
    }
}

void rc_getting_up_apply(rc_character* c, float h)
{
    rc_getup_state* g = &c->getup;
    follow_body(c);
    float pos[3], rot[4], pos2[3], rot2[4], angles[RC_JOINT_COUNT][2], angles2[RC_JOINT_COUNT][2];
    sample(c, g->time, pos, rot, angles);
    sample(c, g->time + h, pos2, rot2, angles2);
    memcpy(g->ref_pos, pos, sizeof pos);
    memcpy(g->ref_rot, rot, sizeof rot);
    for (int k = 0; k < 3; ++k) g->ref_vel[k] = (pos2[k] - pos[k]) / h;
    rc_quat_angular_velocity(rot, rot2, h, g->ref_angvel);
    for (int j = 0; j < RC_JOINT_COUNT; ++j) {
        memcpy(c->hold[j], angles[j], sizeof c->hold[j]);
        rc_character_clamp_to_limits(c, j, c->hold[j]);
    }
    /* the trunk's pull along the root path */
    const float m = total_mass(c), grav = fmaxf(rc_ground_gravity(c), 0.0f), weight = m * fmaxf(grav, 0.1f);
    const float w = 2.0f * GLM_PIf * RC_GETUP_FREQ, kp = w * w, kd = 2.0f * w;
    float p[3], v[3], f[3];
    rc_body_pos(c, RC_BODY_PELVIS, p);
    rc_body_vel(c, RC_BODY_PELVIS, v);
    float ground = rc_ground_y_from(c, pos[0], pos[2], pos[1] + 0.5f * c->def.height, NULL);
    if (ground <= RC_GROUND_NONE) ground = pos[1] - c->desc.dims.pelvis_height;
    /* the weight fed forward as the key's pelvis is high (all of it standing) */
    float lift = glm_clamp((pos[1] - ground) / c->desc.dims.pelvis_height, 0.0f, 1.0f);
    /* standing up, the legs take the weight over: none is fed forward at the end */
    if (g->count >= 2 && g->time >= g->keys[g->count - 2].time) {
        const rc_getup_key* a = &g->keys[g->count - 2];
        float span = fmaxf(g->keys[g->count - 1].time - a->time, 1e-3f);
        lift *= 1.0f - smooth(glm_clamp((g->time - a->time) / span, 0.0f, 1.0f));
    }
    for (int k = 0; k < 3; ++k) f[k] = m * (kp * (pos[k] - p[k]) + kd * (g->ref_vel[k] - v[k])) + k_up[k] * lift * m * grav;
    float n = glm_vec3_norm(f), cap = RC_GETUP_MAX_FORCE * weight;
    if (n > cap) glm_vec3_scale(f, cap / n, f);
    g->peak_force = fmaxf(g->peak_force, fminf(n, cap) / weight);
    rc_body_add_force(c, RC_BODY_PELVIS, f);
    /* and its turn: spread over the trunk's three bodies by mass */
    float q[4], err[3], wnow[3], tq[3];
    rc_body_rot(c, RC_BODY_PELVIS, q);
    rc_body_angvel(c, RC_BODY_PELVIS, wnow);
    rc_quat_angular_velocity(q, rot, 1.0f, err); /* the turn still to make, axis times angle */
    const float inertia = m * c->def.height * c->def.height / 12.0f;
    for (int k = 0; k < 3; ++k) tq[k] = inertia * (kp * err[k] + kd * (g->ref_angvel[k] - wnow[k]));
    float tn = glm_vec3_norm(tq), tcap = RC_GETUP_MAX_TORQUE * weight * c->def.height;
    if (tn > tcap) glm_vec3_scale(tq, tcap / tn, tq);
    static const int32_t trunk[3] = {RC_BODY_PELVIS, RC_BODY_ABDOMEN, RC_BODY_CHEST};
    float tm = 0.0f;
    for (int i = 0; i < 3; ++i) tm += c->desc.bodies[trunk[i]].mass;
    for (int i = 0; i < 3; ++i) {
        float part[3];
        glm_vec3_scale(tq, c->desc.bodies[trunk[i]].mass / tm, part);
        rc_body_add_torque(c, trunk[i], part);
    }
}

int32_t rc_getting_up_post(rc_character* c, float h)
{
    rc_getup_state* g = &c->getup;
    g->time += h;
    float p[3];
    rc_body_pos(c, RC_BODY_PELVIS, p);
    float d = sqrtf((p[0] - g->ref_pos[0]) * (p[0] - g->ref_pos[0]) + (p[1] - g->ref_pos[1]) * (p[1] - g->ref_pos[1]) +
                    (p[2] - g->ref_pos[2]) * (p[2] - g->ref_pos[2]));
    g->error_time = d > RC_GETUP_STUCK_DIST * c->def.height / 1.75f ? g->error_time + h : 0.0f;
    if (g->error_time > RC_GETUP_STUCK_TIME) return -1;
    if (g->time < g->duration) return 0;
    g->hold_time += h;
    float com[3], v[3];
    rc_character_com(c, com, v);
    int feet = c->state.foot_contact[0] && c->state.foot_contact[1];
    float speed = sqrtf(v[0] * v[0] + v[2] * v[2]);
    if (c->state.tilt <= RC_GETUP_TILT && feet && speed < RC_GETUP_STILL * c->def.height / 1.75f) return 1;
    if (g->hold_time < RC_GETUP_HOLD_MAX) return 0;
    return c->state.tilt < RC_GETUP_HOLD_TILT && feet ? 1 : -1;
}

int32_t rc_getting_up_on_feet(const rc_character* c)
{
    const rc_getup_state* g = &c->getup;
    for (int32_t i = 0; i < g->count; ++i)
        if (g->keys[i].feet_down) return g->time >= g->keys[i].time;
    return 0;
}

float rc_getting_up_heading(const rc_character* c) { return c->getup.heading; }

float rc_getting_up_progress(const rc_character* c)
{
    const rc_getup_state* g = &c->getup;
    return g->duration > 0.0f ? glm_clamp(g->time / g->duration, 0.0f, 1.0f) : 1.0f;
}

void rc_getting_up_free(rc_character* c)
{
    free(c->getup.keys);
    memset(&c->getup, 0, sizeof c->getup);
}
