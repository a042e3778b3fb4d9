/* Leg clearance: the least joint motion (mostly hip abduction) that keeps the left and right
 * legs a margin apart. The deepest overlap of the leg shapes gives a point and a separating
 * direction (the contact normal; between the lower legs of uncrossed legs, sideways); each leg
 * that may move takes its share of the separation through its hip (both axes) and, below the
 * thigh, its knee: a least-squares step, weighted toward abduction. While reacting, the same
 * step also acts on where the legs will be 40 ms ahead, so a fast swing turns away in time. */
#include "reaction/leg_clearance.h"

#include <string.h>

#include "character/character.h"
#include "math/pose_math.h"

static const int32_t k_hip[2] = {RC_JOINT_L_HIP, RC_JOINT_R_HIP};
static const int32_t k_knee[2] = {RC_JOINT_L_KNEE, RC_JOINT_R_KNEE};
static const int32_t k_ankle[2] = {RC_JOINT_L_ANKLE, RC_JOINT_R_ANKLE};
static const int32_t k_thigh[2] = {RC_BODY_L_THIGH, RC_BODY_R_THIGH};
static const int32_t k_foot[2] = {RC_BODY_L_FOOT, RC_BODY_R_FOOT};

#define MAX_ITER 8
#define MAX_STEP 0.1f   /* rad per joint axis and iteration */
#define MAX_BOOST 4.0f
#define MAX_TOTAL 0.3f  /* rad per joint axis and call */
#define RC_LOOKAHEAD 0.04f /* s */
#define FEEDBACK 10.0f  /* REACTING: target change per metre the bodies overlap, as a multiple */
/* weights of the least-squares step: hip flexion, hip abduction, knee */
static const float k_weight[3] = {0.5f, 1.0f, 0.5f};

static void joint_anchor(const rc_character* c, const rc_transform b[RC_BODY_COUNT], int32_t j, float out[3])
{
    const rc_joint_desc* jd = &c->desc.joints[j];
    const rc_transform* ch = &b[jd->child];
    float r[3];
    glm_vec3_sub((float*)jd->anchor, (float*)c->desc.bodies[jd->child].center, r);
    rc_qrot(ch->rotation, r, r);
    glm_vec3_add((float*)ch->position, r, out);
}

/* The joint changes (hip flexion, hip abduction axis, knee) that move the overlap point of leg
 * `leg` by `dist` along dir, to first order. */
static void leg_step(const rc_character* c, const rc_transform b[RC_BODY_COUNT], int leg, int32_t body,
                     const float p[3], const float dir[3], float dist, float out[3])
{
    const rc_joint_desc* hip = &c->desc.joints[k_hip[leg]];
    const rc_joint_desc* knee = &c->desc.joints[k_knee[leg]];
    float axis[3][3], anchor[3][3];
    rc_qrot(b[RC_BODY_PELVIS].rotation, hip->axis1, axis[0]);
    rc_qrot(b[k_thigh[leg]].rotation, hip->axis2, axis[1]);
    rc_qrot(b[k_thigh[leg]].rotation, knee->axis1, axis[2]);
    joint_anchor(c, b, k_hip[leg], anchor[0]);
    memcpy(anchor[1], anchor[0], sizeof anchor[1]);
    joint_anchor(c, b, k_knee[leg], anchor[2]);
    int n = body == k_thigh[leg] ? 2 : 3; /* the knee does not move a point on the thigh */
    float g[3] = {0, 0, 0}, sum = 0.0f;
    for (int k = 0; k < n; ++k) {
        float r[3], v[3];
        glm_vec3_sub((float*)p, anchor[k], r);
        glm_vec3_cross(axis[k], r, v);
        g[k] = glm_vec3_dot(v, (float*)dir);
        sum += k_weight[k] * g[k] * g[k];
    }
    for (int k = 0; k < 3; ++k)
        out[k] = sum > 1e-8f ? glm_clamp(dist * k_weight[k] * g[k] / sum, -MAX_STEP, MAX_STEP) : 0.0f;
}

/* Applies joint changes to a leg: on the pose's rotations, or on the PD targets. */
static void apply_step(rc_character* c, rc_pose* p, int use_hold, int leg, const float d[3])
{
    const int32_t hj = k_hip[leg], kj = k_knee[leg];
    const rc_joint_desc* hip = &c->desc.joints[hj];
    const rc_joint_desc* knee = &c->desc.joints[kj];
    if (use_hold) {
        c->hold[hj][0] = glm_clamp(c->hold[hj][0] + d[0], hip->lo[0], hip->hi[0]);
        c->hold[hj][1] = glm_clamp(c->hold[hj][1] + d[1], hip->lo[1], hip->hi[1]);
        c->hold[kj][0] = glm_clamp(c->hold[kj][0] + d[2], knee->lo[0], knee->hi[0]);
        rc_joint_compose(hip->axis1, hip->axis2, c->hold[hj][0], c->hold[hj][1], p->joint_rotations[hj]);
        rc_joint_compose(knee->axis1, NULL, c->hold[kj][0], 0.0f, p->joint_rotations[kj]);
    } else {
        float r[4];
        rc_quat_axis_angle(hip->axis1, d[0], r); /* about the pelvis' axis: before */
        rc_qmul(r, p->joint_rotations[hj], p->joint_rotations[hj]);
        rc_quat_axis_angle(hip->axis2, d[1], r); /* about the thigh's axis: after */
        rc_qmul(p->joint_rotations[hj], r, p->joint_rotations[hj]);
        rc_quat_axis_angle(knee->axis1, d[2], r);
        rc_qmul(r, p->joint_rotations[kj], p->joint_rotations[kj]);
    }
}

/* The legs are crossed: the left shin is right of the right one, in the pelvis' frame. */
static int crossed(const rc_transform b[RC_BODY_COUNT])
{
    float left[3], x[3] = {1, 0, 0}, d[3];
    rc_qrot(b[RC_BODY_PELVIS].rotation, x, left);
    glm_vec3_sub((float*)b[RC_BODY_L_SHIN].position, (float*)b[RC_BODY_R_SHIN].position, d);
    return glm_vec3_dot(d, left) <= 0.0f;
}

/* One separating step for the overlap ov, shared between the legs with weight w. */
static void separate(rc_character* c, const rc_transform b[RC_BODY_COUNT], rc_pose* p, int use_hold,
                     const rc_leg_overlap* ov, const float w[2], float dist, float used[2][3])
{
    const int32_t body[2] = {ov->left_body, ov->right_body};
    float share = w[0] + w[1];
    /* The direction the left leg moves away in: the contact's normal, except between the lower
     * legs of uncrossed legs, where a foot passing the other foot or shin (over it, in front or
     * behind) goes by at its side: the pelvis' left axis. */
    float away[3];
    memcpy(away, ov->normal, sizeof away);
    int lower = ov->left_body != RC_BODY_L_THIGH && ov->right_body != RC_BODY_R_THIGH;
    if (lower && !crossed(b)) {
        const float x[3] = {1, 0, 0};
        rc_qrot(b[RC_BODY_PELVIS].rotation, x, away);
    }
    for (int l = 0; l < 2; ++l) {
        if (w[l] == 0.0f) continue;
        float dir[3], d[3];
        glm_vec3_scale(away, l == RC_LEFT ? 1.0f : -1.0f, dir);
        leg_step(c, b, l, body[l], ov->point, dir, dist * w[l] / share, d);
        for (int k = 0; k < 3; ++k) { /* no joint axis turns by more than MAX_TOTAL in one call */
            d[k] = glm_clamp(d[k], -MAX_TOTAL - used[l][k], MAX_TOTAL - used[l][k]);
            used[l][k] += d[k];
        }
        apply_step(c, p, use_hold, l, d);
    }
}

static float clear(rc_character* c, rc_pose* p, int use_hold, float margin, const float w[2])
{
    rc_transform b[RC_BODY_COUNT];
    rc_leg_overlap ov;
    float last = 0.0f, boost = 1.0f, used[2][3] = {{0}};
    for (int it = 0;; ++it) {
        rc_character_pose_to_bodies(c, p, b);
        rc_character_leg_overlap(c, b, margin, &ov);
        if (ov.depth <= 0.1f * margin || it == MAX_ITER) break;
        /* a little more than the linear estimate; an overlap that shrinks more slowly than that
         * (the shapes' deepest direction changing as they move) gets bolder steps */
        if (it > 0 && last - ov.depth < 0.5f * last) boost = fminf(2.0f * boost, MAX_BOOST);
        last = ov.depth;
        separate(c, b, p, use_hold, &ov, w, 1.1f * boost * ov.depth, used);
    }
    return ov.depth;
}

float rc_legs_clear_pose(rc_character* c, rc_pose* pose, float margin, int32_t leg)
{
    const float w[2] = {leg == RC_RIGHT ? 0.0f : 1.0f, leg == RC_LEFT ? 0.0f : 1.0f};
    return clear(c, pose, 0, margin, w);
}

/* The pose the drives aim at: the PD targets, on the pelvis where it is and, for legs on the
 * ground, the legs where they are (a planted leg's joints follow the body, not their targets). */
static void pose_from_hold(const rc_character* c, rc_pose* p)
{
    memset(p, 0, sizeof *p);
    rc_body_pos(c, RC_BODY_PELVIS, p->root_position);
    rc_body_rot(c, RC_BODY_PELVIS, p->root_rotation);
    float a[RC_JOINT_COUNT][2];
    memcpy(a, c->hold, sizeof a);
    for (int l = 0; l < 2; ++l) {
        if (!((c->ground_contacts >> k_foot[l]) & 1u)) continue;
        rc_character_joint_angles(c, k_hip[l], a[k_hip[l]], NULL);
        rc_character_joint_angles(c, k_knee[l], a[k_knee[l]], NULL);
        rc_character_joint_angles(c, k_ankle[l], a[k_ankle[l]], NULL);
    }
    rc_character_angles_to_rotations(c, (const float(*)[2])a, p->joint_rotations);
}

float rc_legs_clear_hold(rc_character* c, float margin, int32_t leg)
{
    /* only legs in the air move: a planted leg stays where it stands */
    float w[2];
    for (int l = 0; l < 2; ++l) w[l] = (leg < 0 || leg == l) && !((c->ground_contacts >> k_foot[l]) & 1u) ? 1.0f : 0.0f;
    if (w[0] + w[1] == 0.0f) return 0.0f;
    rc_pose p;
    pose_from_hold(c, &p);
    /* The legs lag their targets: where the bodies themselves come within half the margin, the
     * moving legs' targets move further apart, in proportion, so the drives pull them apart. */
    rc_transform b[RC_BODY_COUNT];
    rc_leg_overlap ov;
    rc_character_read_bodies(c, b);
    /* where the legs are about to be: a fast swing is turned away before it reaches the other
     * leg, not after */
    for (int i = RC_BODY_L_THIGH; i < RC_BODY_COUNT; ++i) {
        float v[3];
        rc_body_vel(c, i, v);
        for (int k = 0; k < 3; ++k) b[i].position[k] += RC_LOOKAHEAD * v[k];
    }
    rc_character_leg_overlap(c, b, 0.5f * margin, &ov);
    if (ov.depth > 0.0f) {
        float used[2][3] = {{0}};
        separate(c, b, &p, 1, &ov, w, FEEDBACK * ov.depth, used);
    }
    return clear(c, &p, 1, margin, w);
}

float rc_legs_overlap(rc_character* c, const rc_pose* pose, float margin)
{
    rc_transform b[RC_BODY_COUNT];
    rc_leg_overlap ov;
    rc_character_pose_to_bodies(c, pose, b);
    rc_character_leg_overlap(c, b, margin, &ov);
    return ov.depth;
}
