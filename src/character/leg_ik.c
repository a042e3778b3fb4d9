/* Two-bone leg IK that keeps the pose's own leg: the knee bends to the reach (about its hinge
 * axis), then the thigh turns by the smallest rotation that points the hip-to-ankle line at the
 * wanted ankle, so the leg keeps the twist and the knee direction the pose gave it (a foot turned
 * out stays turned out), and the ankle takes whatever rotation turns the shin onto the foot's.
 * The result is a pose to show (and to hold once projected onto the ragdoll's joints, as every
 * animation pose is), not one limited to the ragdoll's degrees of freedom. */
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

/* The ankle anchor wanted: the foot centre less the foot's own offset from its ankle, for the
 * foot turned to foot_rot (normalised into qf). */
static void ankle_wanted(const rc_character* c, int32_t leg, const float foot_pos[3], const float foot_rot[4], float qf[4],
                         float a[3])
{
    const rc_humanoid_desc* d = &c->desc;
    float off[3];
    memcpy(qf, foot_rot, 4 * sizeof(float));
    if (!rc_quat_normalize_checked(qf)) qf[0] = qf[1] = qf[2] = 0.0f, qf[3] = 1.0f;
    glm_vec3_sub((float*)d->bodies[k_foot[leg]].center, (float*)d->joints[k_ankle[leg]].anchor, off);
    rc_qrot(qf, off, off);
    glm_vec3_sub((float*)foot_pos, off, a);
}

/* The knee flexion that makes the hip-to-ankle distance dist (|hip -> ankle|^2 = l1^2 + l2^2 +
 * 2 l1 l2 cos(flexion)), the reach clamped to what the leg can do and the flexion to the knee's
 * limits. */
static float knee_for_reach(const rc_joint_desc* knee, float l1, float l2, float dist)
{
    dist = glm_clamp(dist, fabsf(l1 - l2) + 1e-4f, 0.9999f * (l1 + l2));
    float kf = acosf(glm_clamp((dist * dist - l1 * l1 - l2 * l2) / (2.0f * l1 * l2), -1.0f, 1.0f));
    return glm_clamp(kf, knee->lo[0], knee->hi[0]);
}

/* An anchor point (bind coordinates) carried by body i at transform t. */
static void anchor_world(const rc_humanoid_desc* d, const rc_transform* t, int32_t i, const float anchor[3], float out[3])
{
    float v[3];
    glm_vec3_sub((float*)anchor, (float*)d->bodies[i].center, v);
    rc_qrot(t->rotation, v, v);
    glm_vec3_add(v, (float*)t->position, out);
}

/* The pose's leg turned onto foot_pos, foot_rot; b holds the pelvis, thigh and shin of the pose
 * it leaves (each link worked out as rc_character_pose_to_chain does, to the same bits). */
static void leg_ik(const rc_character* c, rc_pose* pose, int32_t leg, const float foot_pos[3], const float foot_rot[4],
                   rc_transform b[RC_BODY_COUNT])
{
    static const int32_t k_thigh[2] = {RC_BODY_L_THIGH, RC_BODY_R_THIGH};
    const rc_humanoid_desc* d = &c->desc;
    const rc_joint_desc* hip = &d->joints[k_hip[leg]];
    const rc_joint_desc* knee = &d->joints[k_knee[leg]];
    const rc_joint_desc* ankle = &d->joints[k_ankle[leg]];
    const float l1 = hip->anchor[1] - knee->anchor[1], l2 = knee->anchor[1] - ankle->anchor[1];
    float qf[4], a[3];
    ankle_wanted(c, leg, foot_pos, foot_rot, qf, a);

    /* the thigh's twist about its bone (bones point along -Y in the bind pose) */
    static const float bone[3] = {0.0f, 1.0f, 0.0f};
    const float twist0 = rc_quat_twist_angle(pose->joint_rotations[k_hip[leg]], bone);
    rc_character_pose_to_chain(c, pose, RC_BODY_PELVIS, b); /* (only the leg's chain is filled in) */
    float h[3];
    anchor_world(d, &b[RC_BODY_PELVIS], RC_BODY_PELVIS, hip->anchor, h);

    /* the knee from the reach */
    float v[3];
    glm_vec3_sub(a, h, v);
    const float kf = knee_for_reach(knee, l1, l2, glm_vec3_norm(v));
    rc_joint_compose(knee->axis1, NULL, kf, 0.0f, pose->joint_rotations[k_knee[leg]]);

    /* the thigh: the smallest turn that takes the ankle where it is now onto the line to the wanted one */
    rc_character_pose_link(c, pose, k_hip[leg], b);
    rc_character_pose_link(c, pose, k_knee[leg], b);
    float now[3], u[3];
    anchor_world(d, &b[k_shin[leg]], k_shin[leg], ankle->anchor, now);
    glm_vec3_sub(now, h, u);
    float lu = glm_vec3_norm(u), lv = glm_vec3_norm(v);
    if (lu > 1e-6f && lv > 1e-6f) {
        glm_vec3_scale(u, 1.0f / lu, u);
        glm_vec3_scale(v, 1.0f / lv, v);
        float axis[3], cosang = glm_clamp(glm_vec3_dot(u, v), -1.0f, 1.0f), s[4], pinv[4], t[4];
        glm_vec3_cross(u, v, axis);
        float sn = glm_vec3_norm(axis);
        if (sn < 1e-6f) { /* straight on, or straight back: any axis across the line */
            float side[3] = {1.0f, 0.0f, 0.0f};
            rc_qrot(b[RC_BODY_PELVIS].rotation, side, side);
            glm_vec3_cross(u, side, axis);
            sn = glm_vec3_norm(axis);
        }
        if (sn > 1e-9f) {
            glm_vec3_scale(axis, 1.0f / sn, axis);
            rc_quat_axis_angle(axis, acosf(cosang), s);
            /* new thigh = s * thigh; in the pelvis's frame */
            rc_qmul(s, b[k_thigh[leg]].rotation, t);
            rc_qconj(b[RC_BODY_PELVIS].rotation, pinv);
            rc_qmul(pinv, t, pose->joint_rotations[k_hip[leg]]);
            rc_quat_normalize_checked(pose->joint_rotations[k_hip[leg]]);
            /* that turn can twist the thigh about its own bone; the leg turns back about the
             * hip-to-ankle line (which leaves the ankle where it is) until the thigh's twist is
             * the pose's own again (a recording of the output keeps it, and so does a retarget) */
            float line[3], r[4];
            rc_qrot(pinv, v, line);
            for (int it = 0; it < 6; ++it) {
                float* qh = pose->joint_rotations[k_hip[leg]];
                float dt = rc_quat_twist_angle(qh, bone) - twist0;
                if (dt > GLM_PIf) dt -= 2.0f * GLM_PIf;
                if (dt < -GLM_PIf) dt += 2.0f * GLM_PIf;
                if (fabsf(dt) < 1e-5f) break;
                float along[3];
                rc_qrot(qh, bone, along); /* the line runs down the leg, the twist axis up it */
                rc_quat_axis_angle(line, glm_vec3_dot(along, line) < 0.0f ? dt : -dt, r);
                rc_qmul(r, qh, qh);
                rc_quat_normalize_checked(qh);
            }
        }
    }

    /* the ankle: what turns the shin onto the foot's rotation */
    rc_character_pose_link(c, pose, k_hip[leg], b);
    rc_character_pose_link(c, pose, k_knee[leg], b);
    float sinv[4];
    rc_qconj(b[k_shin[leg]].rotation, sinv);
    rc_qmul(sinv, qf, pose->joint_rotations[k_ankle[leg]]);
    rc_quat_normalize_checked(pose->joint_rotations[k_ankle[leg]]);
}

/* The distance (m) between the foot centre of the chain b (pelvis to shin) and foot_pos. */
static float foot_error(const rc_character* c, const rc_pose* pose, int32_t leg, const float foot_pos[3], rc_transform b[RC_BODY_COUNT])
{
    float e[3];
    rc_character_pose_link(c, pose, k_ankle[leg], b);
    glm_vec3_sub(b[k_foot[leg]].position, (float*)foot_pos, e);
    return glm_vec3_norm(e);
}

float rc_leg_ik_pose(const rc_character* c, rc_pose* pose, int32_t leg, const float foot_pos[3], const float foot_rot[4])
{
    rc_transform b[RC_BODY_COUNT];
    leg_ik(c, pose, leg, foot_pos, foot_rot, b);
    return foot_error(c, pose, leg, foot_pos, b);
}

void rc_leg_ik_place(const rc_character* c, rc_pose* pose, int32_t leg, const float foot_pos[3], const float foot_rot[4])
{
    rc_transform b[RC_BODY_COUNT];
    leg_ik(c, pose, leg, foot_pos, foot_rot, b);
}

/* Within the ragdoll's joints: in the built-in model the hip, knee and ankle anchors lie on one
 * vertical line in the bind pose and both bones point along -Y, so in the thigh's frame the ankle
 * sits at (0, -l1 - l2 cos k, -l2 sin k) for a knee flexion k (about +X). The hip is
 * Rx(t1) R(axis2, t2) with axis2 = -Z on the left and +Z on the right: the second angle swings
 * the ankle sideways, the first one turns the leg's plane about X. The ankle takes the foot's
 * rotation on its two axes. */
float rc_leg_ik_joints(const rc_character* c, rc_pose* pose, int32_t leg, const float foot_pos[3], const float foot_rot[4])
{
    const rc_humanoid_desc* d = &c->desc;
    const rc_joint_desc* hip = &d->joints[k_hip[leg]];
    const rc_joint_desc* knee = &d->joints[k_knee[leg]];
    const rc_joint_desc* ankle = &d->joints[k_ankle[leg]];
    const float l1 = hip->anchor[1] - knee->anchor[1], l2 = knee->anchor[1] - ankle->anchor[1];
    float qf[4], a[3];
    ankle_wanted(c, leg, foot_pos, foot_rot, qf, a);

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
    const float kf = knee_for_reach(knee, l1, l2, glm_vec3_norm(v));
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
    rc_character_pose_to_chain(c, pose, k_shin[leg], b);
    float sinv[4], rel[4], aa[2];
    rc_qconj(b[k_shin[leg]].rotation, sinv);
    rc_qmul(sinv, qf, rel);
    rc_joint_decompose(rel, ankle->axis1, ankle->axis2, &aa[0], &aa[1]);
    rc_character_clamp_to_limits(c, k_ankle[leg], aa);
    rc_joint_compose(ankle->axis1, ankle->axis2, aa[0], aa[1], pose->joint_rotations[k_ankle[leg]]);
    return foot_error(c, pose, leg, foot_pos, b);
}
