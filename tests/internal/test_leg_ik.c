/* Leg IK on a pose (src/character/leg_ik.c): for random leg poses inside the joint limits, the IK
 * finds the foot where forward kinematics put it, from a straight leg; on an animation's leg
 * (twisted hip, turned ankle) it reaches a moved and turned foot, and leaves a leg whose foot is
 * already in place as it is. */
#include <ode/ode.h>

#include "character/character.h"
#include "character/leg_ik.h"
#include "math/pose_math.h"
#include "test_util.h"
#include "world/world.h"

static unsigned g_seed = 12345;
static float uniform(float lo, float hi)
{
    g_seed = g_seed * 1103515245u + 12345u;
    return lo + (hi - lo) * (float)((g_seed >> 8) & 0xffff) / 65535.0f;
}

int main(void)
{
    rc_world_def wd = rc_default_world_def();
    rc_world_id w;
    CHECK_OK(rc_world_create(&wd, &w));
    rc_character_def cd = rc_default_character_def();
    rc_character_id id;
    CHECK_OK(rc_character_create(w, &cd, &id));
    rc_character* c = rc_character_lookup(id);
    CHECK(c != NULL);
    if (!c) return test_finish("test_leg_ik");
    static const int32_t hip[2] = {RC_JOINT_L_HIP, RC_JOINT_R_HIP}, knee[2] = {RC_JOINT_L_KNEE, RC_JOINT_R_KNEE},
                         ankle[2] = {RC_JOINT_L_ANKLE, RC_JOINT_R_ANKLE}, foot[2] = {RC_BODY_L_FOOT, RC_BODY_R_FOOT};
    float worst = 0.0f, worst_rot = 0.0f;
    int tried = 0;
    for (int trial = 0; trial < 400; ++trial) {
        rc_pose p;
        CHECK_OK(rc_character_get_pose(id, &p));
        /* a pelvis somewhere, turned and tilted */
        const float up[3] = {0, 1, 0}, x[3] = {1, 0, 0};
        float qy[4], qx[4];
        rc_quat_axis_angle(up, uniform(-3.0f, 3.0f), qy);
        rc_quat_axis_angle(x, uniform(-0.4f, 0.4f), qx);
        rc_qmul(qy, qx, p.root_rotation);
        p.root_position[0] = uniform(-2, 2), p.root_position[1] = uniform(0.5f, 1.2f), p.root_position[2] = uniform(-2, 2);
        int leg = trial & 1;
        const rc_joint_desc* hd = &c->desc.joints[hip[leg]];
        const rc_joint_desc* kd = &c->desc.joints[knee[leg]];
        const rc_joint_desc* ad = &c->desc.joints[ankle[leg]];
        /* a leg pose well inside the limits (at a limit the IK's clamp is exact too, but the
         * pose it finds need not be the same one) */
        float h1 = uniform(hd->lo[0] + 0.1f, hd->hi[0] - 0.1f), h2 = uniform(hd->lo[1] + 0.1f, hd->hi[1] - 0.1f);
        float k = uniform(0.15f, 2.2f);
        float a1 = uniform(ad->lo[0] + 0.1f, ad->hi[0] - 0.1f), a2 = uniform(ad->lo[1] + 0.1f, ad->hi[1] - 0.1f);
        rc_joint_compose(hd->axis1, hd->axis2, h1, h2, p.joint_rotations[hip[leg]]);
        rc_joint_compose(kd->axis1, NULL, k, 0.0f, p.joint_rotations[knee[leg]]);
        rc_joint_compose(ad->axis1, ad->axis2, a1, a2, p.joint_rotations[ankle[leg]]);
        rc_transform b[RC_BODY_COUNT];
        rc_character_pose_to_bodies(c, &p, b);
        rc_transform want = b[foot[leg]];
        /* from a straight leg */
        for (int j = 0; j < 3; ++j) {
            int32_t jj = j == 0 ? hip[leg] : j == 1 ? knee[leg] : ankle[leg];
            p.joint_rotations[jj][0] = p.joint_rotations[jj][1] = p.joint_rotations[jj][2] = 0.0f;
            p.joint_rotations[jj][3] = 1.0f;
        }
        rc_pose placed = p;
        float left = rc_leg_ik_pose(c, &p, leg, want.position, want.rotation);
        /* without the distance left: the same pose, to the bit */
        rc_leg_ik_place(c, &placed, leg, want.position, want.rotation);
        CHECK_MSG(memcmp(&placed, &p, sizeof p) == 0, "trial %d: rc_leg_ik_place gave another pose than rc_leg_ik_pose", trial);
        rc_character_pose_to_bodies(c, &p, b);
        float rot = rc_quat_angle_between(b[foot[leg]].rotation, want.rotation);
        if (left > worst) worst = left;
        if (rot > worst_rot) worst_rot = rot;
        CHECK_MSG(left < 1e-3f, "trial %d: foot %.4f m off", trial, (double)left);
        CHECK_MSG(rot < 0.02f, "trial %d: foot turned %.4f rad off", trial, (double)rot);
        tried++;
    }
    /* a leg of an animation: the hip twisted (the foot turned out) and the ankle turned about
     * every axis. The IK reaches the foot exactly, and a foot already where it is wanted leaves
     * the leg as it was (the twist and the knee's direction are the pose's own) */
    float worst_keep = 0.0f;
    for (int trial = 0; trial < 200; ++trial) {
        rc_pose p;
        CHECK_OK(rc_character_get_pose(id, &p));
        int leg = trial & 1;
        const float ax[3][3] = {{1, 0, 0}, {0, 1, 0}, {0, 0, 1}};
        float q[4];
        for (int j = 0; j < 3; ++j) {
            int32_t jj = j == 0 ? hip[leg] : j == 1 ? knee[leg] : ankle[leg];
            float lim = j == 1 ? 0.0f : 0.5f;
            p.joint_rotations[jj][0] = p.joint_rotations[jj][1] = p.joint_rotations[jj][2] = 0.0f;
            p.joint_rotations[jj][3] = 1.0f;
            for (int k = 0; k < 3; ++k) {
                rc_quat_axis_angle(ax[k], uniform(-lim, lim), q);
                rc_qmul(p.joint_rotations[jj], q, p.joint_rotations[jj]);
            }
        }
        rc_quat_axis_angle(ax[0], uniform(0.5f, 1.5f), p.joint_rotations[knee[leg]]); /* the moved foot in reach */
        rc_transform b[RC_BODY_COUNT];
        rc_character_pose_to_bodies(c, &p, b);
        rc_transform want = b[foot[leg]];
        rc_pose same = p;
        float left = rc_leg_ik_pose(c, &same, leg, want.position, want.rotation);
        for (int j = 0; j < 3; ++j) {
            int32_t jj = j == 0 ? hip[leg] : j == 1 ? knee[leg] : ankle[leg];
            float d = rc_quat_angle_between(same.joint_rotations[jj], p.joint_rotations[jj]);
            if (d > worst_keep) worst_keep = d;
            CHECK_MSG(d < 0.01f, "trial %d: joint %d moved %.4f rad for a foot already in place", trial, (int)jj, (double)d);
        }
        CHECK_MSG(left < 1e-3f, "trial %d: foot %.4f m off in place", trial, (double)left);
        /* and somewhere else: 8 cm away and turned 0.4 rad about the vertical */
        rc_transform to = want;
        to.position[0] += 0.06f, to.position[2] -= 0.05f, to.position[1] += 0.02f;
        rc_quat_axis_angle(ax[1], 0.4f, q);
        rc_qmul(q, to.rotation, to.rotation);
        left = rc_leg_ik_pose(c, &p, leg, to.position, to.rotation);
        rc_character_pose_to_bodies(c, &p, b);
        float rot = rc_quat_angle_between(b[foot[leg]].rotation, to.rotation);
        CHECK_MSG(left < 1e-3f, "trial %d: moved foot %.4f m off", trial, (double)left);
        CHECK_MSG(rot < 0.02f, "trial %d: moved foot turned %.4f rad off", trial, (double)rot);
    }
    printf("leg IK: a foot in place moves the leg's joints by at most %.2e rad\n", (double)worst_keep);

    /* out of reach: the leg stretches toward it, straight, and says how far it is */
    rc_pose p;
    CHECK_OK(rc_character_get_pose(id, &p));
    float far[3] = {p.root_position[0] + 0.1f, p.root_position[1] - 3.0f, p.root_position[2]}, qid[4] = {0, 0, 0, 1};
    float left = rc_leg_ik_pose(c, &p, RC_LEFT, far, qid);
    CHECK(left > 1.5f);
    float ka = 2.0f * atan2f(p.joint_rotations[RC_JOINT_L_KNEE][0], p.joint_rotations[RC_JOINT_L_KNEE][3]);
    CHECK_MSG(fabsf(ka) < 0.05f, "knee %g", (double)ka);
    printf("leg IK: %d poses, worst foot error %.2e m, %.2e rad\n", tried, (double)worst, (double)worst_rot);
    CHECK_OK(rc_world_destroy(w));
    return test_finish("test_leg_ik");
}
