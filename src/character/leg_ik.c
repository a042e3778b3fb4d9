/* A closed-form two-bone solution. In the built-in model the hip, knee and ankle anchors lie on
 * one vertical line in the bind pose and both bones point along -Y, so in the thigh's frame the
 * ankle sits at (0, -l1 - l2 cos k, -l2 sin k) for a knee flexion k (about +X). The hip is
 * Rx(t1) R(axis2, t2) with axis2 = -Z on the left and +Z on the right: the second angle swings
 * the ankle sideways, the first one turns the leg's plane about X. */
#include "character/leg_ik.h"

#include <math.h>
#include <string.h>

#include "character/character.h"
#include "math/pose_math.h"

static const int32_t k_hip[2] = {RC_JOINT_L_HIP, RC_JOINT_R_HIP};
static const int32_t k_knee[2] = {RC_JOINT_L_KNEE, RC_JOINT_R_KNEE};
static const int32_t k_ankle[2] = {RC_JOINT_L_ANKLE, RC_JOINT_R_ANKLE};
static const int32_t k_foot[2] = {RC_BODY_L_FOOT, RC_BODY_R_FOOT};
static const int32_t k_shin[2] = {RC_BODY_L_SHIN, RC_BODY_R_SHIN};

float rc_leg_ik_pose(const rc_character* c, rc_pose* pose, int32_t leg, const float foot_pos[3], const float foot_rot[4])
{
    const rc_humanoid_desc* d = &c->desc;
    const rc_joint_desc* hip = &d->joints[k_hip[leg]];
    const rc_joint_desc* knee = &d->joints[k_knee[leg]];
    const rc_joint_desc* ankle = &d->joints[k_ankle[leg]];
    const float l1 = hip->anchor[1] - knee->anchor[1], l2 = knee->anchor[1] - ankle->anchor[1];

    /* the ankle anchor wanted: the foot centre less the foot's own offset from its ankle */
    float qf[4], off[3], a[3];
    memcpy(qf, foot_rot, sizeof qf);
    if (!rc_quat_normalize_checked(qf)) qf[0] = qf[1] = qf[2] = 0.0f, qf[3] = 1.0f;
    glm_vec3_sub((float*)d->bodies[k_foot[leg]].center, (float*)ankle->anchor, off);
    rc_qrot(qf, off, off);
    glm_vec3_sub((float*)foot_pos, off, a);

    /* in the pelvis frame, from the hip anchor */
    float qp[4], inv[4], h[3], v[3];
    memcpy(qp, pose->root_rotation, sizeof qp);
    if (!rc_quat_normalize_checked(qp)) qp[0] = qp[1] = qp[2] = 0.0f, qp[3] = 1.0f;
    glm_vec3_sub((float*)hip->anchor, (float*)d->bodies[RC_BODY_PELVIS].center, h);
    rc_qrot(qp, h, h);
    glm_vec3_add(h, pose->root_position, h);
    glm_vec3_sub(a, h, v);
    rc_qconj(qp, inv);
    rc_qrot(inv, v, v);

    /* the knee from the reach */
    float dist = glm_vec3_norm(v);
    dist = glm_clamp(dist, fabsf(l1 - l2) + 1e-4f, 0.9999f * (l1 + l2));
    float ck = (dist * dist - l1 * l1 - l2 * l2) / (2.0f * l1 * l2);
    float kf = acosf(glm_clamp(ck, -1.0f, 1.0f));
    kf = glm_clamp(kf, knee->lo[0], knee->hi[0]);
    float py = -l1 - l2 * cosf(kf), pz = -l2 * sinf(kf);
    /* the hip: the sideways swing, then the turn of the leg's plane */
    float sphi = glm_clamp(-v[0] / py, -1.0f, 1.0f);
    float phi = asinf(sphi);
    float t2 = leg == RC_LEFT ? -phi : phi; /* axis2 = -Z (left), +Z (right) */
    float t1 = atan2f(v[2], v[1]) - atan2f(pz, py * cosf(phi));
    while (t1 > GLM_PIf) t1 -= 2.0f * GLM_PIf;
    while (t1 < -GLM_PIf) t1 += 2.0f * GLM_PIf;
    float ha[2] = {t1, t2};
    rc_character_clamp_to_limits(c, k_hip[leg], ha);
    rc_joint_compose(hip->axis1, hip->axis2, ha[0], ha[1], pose->joint_rotations[k_hip[leg]]);
    rc_joint_compose(knee->axis1, NULL, kf, 0.0f, pose->joint_rotations[k_knee[leg]]);

    /* the ankle: what turns the shin onto the foot's rotation, on the ankle's axes */
    rc_transform b[RC_BODY_COUNT];
    rc_character_pose_to_bodies(c, pose, b);
    float sinv[4], rel[4], aa[2];
    rc_qconj(b[k_shin[leg]].rotation, sinv);
    rc_qmul(sinv, qf, rel);
    rc_joint_decompose(rel, ankle->axis1, ankle->axis2, &aa[0], &aa[1]);
    rc_character_clamp_to_limits(c, k_ankle[leg], aa);
    rc_joint_compose(ankle->axis1, ankle->axis2, aa[0], aa[1], pose->joint_rotations[k_ankle[leg]]);

    rc_character_pose_to_bodies(c, pose, b);
    float e[3];
    glm_vec3_sub(b[k_foot[leg]].position, (float*)foot_pos, e);
    return glm_vec3_norm(e);
}
