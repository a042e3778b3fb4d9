/* Retargeting onto the ragdoll: naming conventions, fitted proportions, bind-frame corrections,
 * DOF projection error, and the inverse mapping back onto the source skeleton. */
#include "motion_test_util.h"

static void body_axis(const float q[4], int axis, float sign, float out[3])
{
    float v[3] = {0, 0, 0};
    v[axis] = sign;
    qrot_t(q, v, out);
}

static void print_dims(const char* name, const rc_proportions* p, float h)
{
    printf("%s: height %.3f pelvis_height %.3f thigh %.3f shin %.3f ankle %.3f hip_w %.3f foot %.3f "
           "abdomen %.3f chest %.3f neck_head %.3f shoulder_w %.3f upper_arm %.3f forearm %.3f\n",
           name, h, p->pelvis_height, p->thigh, p->shin, p->ankle_height, p->hip_width, p->foot_length, p->abdomen, p->chest,
           p->neck_head, p->shoulder_width, p->upper_arm, p->forearm);
}

static void test_fit(void)
{
    rc_motion_id walk = load_cmu(CLIP_WALK, 0), tpose = load_cmu(CLIP_TPOSE, 0), run = load_cmu(CLIP_RUN, 0);
    int32_t conv = -1;
    CHECK_OK(rc_motion_get_skeleton_convention(walk, &conv));
    CHECK(conv == RC_SKELETON_CMU);
    CHECK_OK(rc_motion_get_skeleton_convention(tpose, &conv));
    CHECK(conv == RC_SKELETON_CMU);
    rc_proportions a, b, c;
    float ha = 0, hb = 0, hc = 0;
    CHECK_OK(rc_motion_fit_proportions(walk, &a, &ha));
    CHECK_OK(rc_motion_fit_proportions(tpose, &b, &hb));
    CHECK_OK(rc_motion_fit_proportions(run, &c, &hc));
    print_dims("35 fitted", &a, ha);
    print_dims("87 fitted", &b, hb);
    /* Same subject, same skeleton. */
    CHECK(memcmp(&a, &c, sizeof a) == 0 && ha == hc);
    /* Subject 35: hips at 0.99-1.03 m in the walk, head top ~1.52 m. Subject 87: hips 0.82 m,
     * head 1.31 m. The hip joints sit ~0.1 m under the Hips joint and the knees flex a little in
     * motion, so the fitted leg is a few cm longer than the hip joints' height in the clip. */
    CHECK(ha > 1.45f && ha < 1.70f);
    CHECK(hb > 1.20f && hb < 1.42f);
    CHECK(hb < ha - 0.1f);
    CHECK(b.pelvis_height < a.pelvis_height - 0.08f);
    CHECK(b.thigh < a.thigh && b.shin < a.shin && b.upper_arm < a.upper_arm && b.chest < a.chest);
    CHECK_NEAR(a.pelvis_height, a.thigh + a.shin + a.ankle_height, 0.05 * a.pelvis_height);
    CHECK_NEAR(b.pelvis_height, b.thigh + b.shin + b.ankle_height, 0.05 * b.pelvis_height);
    /* The ratio of leg lengths matches the ratio of the hips' heights in the clips (0.82 / 1.0). */
    double ratio = b.pelvis_height / a.pelvis_height;
    printf("leg ratio 87/35 = %.3f (hips in the clips: 0.82 / 0.99-1.03 = 0.80-0.83)\n", ratio);
    CHECK(ratio > 0.76 && ratio < 0.88);
    /* Fitted proportions make a valid character. */
    rc_character_def def = rc_default_character_def();
    def.height = hb;
    def.proportions = b;
    rc_proportions resolved;
    CHECK_OK(rc_resolve_proportions(&def, &resolved));
    CHECK(memcmp(&resolved, &b, sizeof b) == 0);
    CHECK_RC(RC_ERR_NULL_ARGUMENT, rc_motion_fit_proportions(walk, NULL, &ha));
    CHECK_OK(rc_motion_fit_proportions(walk, &a, NULL));
    CHECK_OK(rc_motion_destroy(walk));
    CHECK_OK(rc_motion_destroy(tpose));
    CHECK_OK(rc_motion_destroy(run));
}

/* Projection error over a whole clip. */
static void clip_errors(const char* name, rc_motion_id m, double* out_mean, double* out_max, double joint_mean[RC_JOINT_COUNT])
{
    int32_t frames = 0;
    CHECK_OK(rc_motion_get_frame_count(m, &frames));
    float ft;
    CHECK_OK(rc_motion_get_frame_time(m, &ft));
    double sum = 0.0, mx = 0.0;
    int worst = 0;
    memset(joint_mean, 0, sizeof(double) * RC_JOINT_COUNT);
    for (int32_t f = 0; f < frames; ++f) {
        rc_pose p;
        rc_retarget_error e;
        CHECK_OK(rc_motion_sample_pose(m, f * (double)ft, RC_LOOP_NONE, &p, &e));
        double s = 0.0, local_max = 0.0;
        for (int j = 0; j < RC_JOINT_COUNT; ++j) {
            s += e.joint_error[j];
            joint_mean[j] += e.joint_error[j] / frames;
            if (e.joint_error[j] > local_max) local_max = e.joint_error[j];
            if (e.joint_error[j] > mx) mx = e.joint_error[j], worst = j;
        }
        CHECK_NEAR(e.mean_error, s / RC_JOINT_COUNT, 1e-5);
        CHECK_NEAR(e.max_error, local_max, 1e-7);
        sum += e.mean_error;
        /* Every output joint is representable by its DOF and within Table 1. */
        for (int j = 0; j < RC_JOINT_COUNT; ++j) {
            float lim[4];
            rc_joint_limits(j, lim);
            double n = sqrt(p.joint_rotations[j][0] * p.joint_rotations[j][0] + p.joint_rotations[j][1] * p.joint_rotations[j][1] +
                            p.joint_rotations[j][2] * p.joint_rotations[j][2] + p.joint_rotations[j][3] * p.joint_rotations[j][3]);
            CHECK(fabs(n - 1.0) < 1e-4);
            if (rc_joint_dof(j) == 1) { /* a hinge about x (elbows -x): only one axis component */
                CHECK(fabs(p.joint_rotations[j][1]) < 1e-5 && fabs(p.joint_rotations[j][2]) < 1e-5);
                double ang = 2.0 * atan2(p.joint_rotations[j][0], p.joint_rotations[j][3]);
                if (j == RC_JOINT_L_ELBOW || j == RC_JOINT_R_ELBOW) ang = -ang;
                CHECK(ang >= lim[0] - 1e-4 && ang <= lim[1] + 1e-4);
            }
        }
    }
    *out_mean = sum / frames;
    *out_max = mx;
    printf("%s: projection error mean %.4f rad (%.2f deg), max %.4f rad (%.1f deg, %s)\n  per joint mean (deg):", name,
           *out_mean, *out_mean * 57.29578, mx, mx * 57.29578, rc_joint_name(worst));
    for (int j = 0; j < RC_JOINT_COUNT; ++j) printf(" %s %.1f", rc_joint_name(j), joint_mean[j] * 57.29578);
    printf("\n");
}

static void test_errors(void)
{
    const char* clips[3] = {CLIP_WALK, CLIP_RUN, CLIP_TPOSE};
    const char* names[3] = {"35_01 walk", "35_17 run", "87_02 T-pose"};
    for (int c = 0; c < 3; ++c) {
        rc_motion_id m = load_cmu(clips[c], 1);
        double mean, mx, jm[RC_JOINT_COUNT];
        clip_errors(names[c], m, &mean, &mx, jm);
        CHECK(mean > 0.0);     /* the source has DOF the ragdoll lacks */
        CHECK(mean < 0.35);    /* measured: walk 0.17, run 0.28, T-pose 0.09 rad */
        CHECK(mx < 1.6);
        /* The knees are hinges in both skeletons: their error is small. */
        CHECK(jm[RC_JOINT_L_KNEE] < 0.12 && jm[RC_JOINT_R_KNEE] < 0.12);
        CHECK_OK(rc_motion_destroy(m));
    }
}

/* Geometry: 87_02 faces +X with its arms out, the pelvis upright and the feet flat; the walk's
 * pelvis origin moves along +Z at hip height. */
static void test_geometry(void)
{
    rc_motion_id m = load_cmu(CLIP_TPOSE, 1);
    rc_pose p;
    rc_retarget_error e;
    CHECK_OK(rc_motion_sample_pose(m, 1.0, RC_LOOP_NONE, &p, &e));
    float R[RC_BODY_COUNT][4], v[3];
    pose_body_rotations(&p, R);
    body_axis(R[RC_BODY_PELVIS], 2, 1.0f, v); /* forward */
    printf("87_02 pelvis forward (%.2f %.2f %.2f)", v[0], v[1], v[2]);
    CHECK(v[0] > 0.95f);
    body_axis(R[RC_BODY_PELVIS], 1, 1.0f, v);
    CHECK(v[1] > 0.98f);
    /* Facing +X, the character's left is -Z: the left arm points there, the right one to +Z. */
    body_axis(R[RC_BODY_L_UPPER_ARM], 1, -1.0f, v);
    printf(", left arm (%.2f %.2f %.2f)", v[0], v[1], v[2]);
    CHECK(v[2] < -0.9f);
    body_axis(R[RC_BODY_R_FOREARM], 1, -1.0f, v);
    printf(", right forearm (%.2f %.2f %.2f)", v[0], v[1], v[2]);
    CHECK(v[2] > 0.9f);
    body_axis(R[RC_BODY_L_FOOT], 1, 1.0f, v);
    printf(", left foot up (%.2f %.2f %.2f)", v[0], v[1], v[2]);
    CHECK(v[1] > 0.9f);
    body_axis(R[RC_BODY_HEAD], 1, 1.0f, v);
    printf(", head up (%.2f %.2f %.2f)\n", v[0], v[1], v[2]);
    CHECK(v[1] > 0.9f);
    /* The subject stands with bent knees (LeftLeg Xrotation ~57 deg in the data). */
    for (int s = 0; s < 2; ++s) {
        const float* k = p.joint_rotations[s == 0 ? RC_JOINT_L_KNEE : RC_JOINT_R_KNEE];
        double knee = 2.0 * atan2(k[0], k[3]) * 57.29578;
        CHECK_MSG(knee > 40.0 && knee < 70.0, "knee %g deg", knee);
    }
    /* The pelvis origin is the hip height plus the pelvis box's half above the hips. */
    rc_proportions d;
    float h;
    CHECK_OK(rc_motion_fit_proportions(m, &d, &h));
    printf("87_02 root (%.3f %.3f %.3f), pelvis_height %.3f\n", p.root_position[0], p.root_position[1], p.root_position[2],
           d.pelvis_height);
    CHECK(p.root_position[1] > d.pelvis_height - 0.05f && p.root_position[1] < d.pelvis_height + d.pelvis_depth + 0.05f);
    CHECK_OK(rc_motion_destroy(m));

    m = load_cmu(CLIP_WALK, 1);
    rc_pose a, b;
    CHECK_OK(rc_motion_sample_pose(m, 0.2, RC_LOOP_NONE, &a, NULL));
    CHECK_OK(rc_motion_sample_pose(m, 2.2, RC_LOOP_NONE, &b, NULL));
    double dz = b.root_position[2] - a.root_position[2];
    printf("walk: root moved %.3f m in 2 s (z), heights %.3f %.3f\n", dz, a.root_position[1], b.root_position[1]);
    CHECK(dz > 2.2 && dz < 3.0);
    CHECK(fabs(b.root_position[0] - a.root_position[0]) < 0.3);
    pose_body_rotations(&a, R);
    body_axis(R[RC_BODY_PELVIS], 2, 1.0f, v);
    CHECK(v[2] > 0.9f);
    /* A taller target ragdoll scales the root path. */
    CHECK_OK(rc_motion_set_target(m, 1.95f, NULL));
    rc_pose t;
    CHECK_OK(rc_motion_sample_pose(m, 0.2, RC_LOOP_NONE, &t, NULL));
    CHECK(t.root_position[1] > a.root_position[1] * 1.05f); /* pelvis heights 1.033 / 0.945 */
    CHECK_RC(RC_ERR_INVALID_ARGUMENT, rc_motion_set_target(m, 5.0f, NULL));
    CHECK_RC(RC_ERR_NOT_FINITE, rc_motion_set_target(m, NAN, NULL));
    CHECK_OK(rc_motion_set_target(m, 0.0f, NULL));
    CHECK_OK(rc_motion_sample_pose(m, 0.2, RC_LOOP_NONE, &t, NULL));
    CHECK(memcmp(&t, &a, sizeof t) == 0);
    CHECK_OK(rc_motion_destroy(m));
}

/* Synthetic rigs of every naming convention standing with the arms down: the convention is
 * detected and the bind pose maps to the ragdoll's bind pose (identity joints), whichever way the
 * rig faces and whatever its size. (A Biovision-style rig was taken for Unity and could not be
 * sampled; a rig of no known convention had no mapping.) */
static void test_conventions(void)
{
    static char buf[32768];
    static const int32_t expect[6] = {RC_SKELETON_MIXAMO, RC_SKELETON_UNITY, RC_SKELETON_BIPED, RC_SKELETON_BIPED,
                                      RC_SKELETON_UNREAL, RC_SKELETON_GUESSED};
    for (int names = 0; names < 6; ++names) {
        for (int v = 0; v < 3; ++v) {
            float scale = v == 2 ? 1.95f / 1.75f : (v == 1 ? 1.5f / 1.75f : 1.0f);
            double yaw = v == 1 ? 90.0 : (v == 2 ? -135.0 : 0.0);
            int len = synth_humanoid(buf, sizeof buf, names, scale, yaw);
            CHECK(len > 0 && len < (int)sizeof buf);
            rc_motion_id m;
            CHECK_OK(rc_motion_load_bvh_memory(buf, len, NULL, &m));
            int32_t conv = -1, ready = 0;
            CHECK_OK(rc_motion_get_skeleton_convention(m, &conv));
            CHECK_MSG(conv == expect[names], "names %d: convention %d", names, conv);
            CHECK_OK(rc_motion_is_mapped(m, &ready));
            CHECK_MSG(ready == 1, "%s", rc_last_error());
            rc_proportions d;
            float h;
            CHECK_OK(rc_motion_fit_proportions(m, &d, &h));
            CHECK_NEAR(h, 1.75 * scale, 0.08 * scale);
            rc_pose p;
            rc_retarget_error e;
            CHECK_OK(rc_motion_sample_pose(m, 0.0, RC_LOOP_NONE, &p, &e));
            CHECK_MSG(e.max_error < 1e-3, "bind pose error %g at %s", e.max_error, rc_joint_name(e.worst_joint));
            for (int j = 0; j < RC_JOINT_COUNT; ++j) {
                float id[4] = {0, 0, 0, 1};
                CHECK_MSG(qangle_t(p.joint_rotations[j], id) < 2e-3, "names %d v %d joint %s %g", names, v, rc_joint_name(j),
                          qangle_t(p.joint_rotations[j], id));
            }
            float fwd[3];
            body_axis(p.root_rotation, 2, 1.0f, fwd);
            double heading = atan2(fwd[0], fwd[2]) * 57.29578;
            CHECK_NEAR(heading, yaw, 0.1);
            CHECK_NEAR(p.root_position[1], d.pelvis_height + 0.5 * d.pelvis_depth, 0.05 * scale);
            if (v == 0) {
                /* Frame 1: the left knee bends 40 deg and the root turns 30 deg. */
                CHECK_OK(rc_motion_sample_pose(m, 0.033333, RC_LOOP_NONE, &p, &e));
                double knee = 2.0 * atan2(p.joint_rotations[RC_JOINT_L_KNEE][0], p.joint_rotations[RC_JOINT_L_KNEE][3]);
                CHECK_NEAR(knee * 57.29578, 40.0, 0.05);
                body_axis(p.root_rotation, 2, 1.0f, fwd);
                CHECK_NEAR(atan2(fwd[0], fwd[2]) * 57.29578, 30.0, 0.05);
                CHECK(e.max_error < 1e-3);
            }
            CHECK_OK(rc_motion_destroy(m));
        }
    }
}

/* A rig with a one-joint spine (Hips, Chest, Neck, Head), as many BVH exports have: the ragdoll's
 * abdomen and chest both follow the one joint, and its bind pose is the ragdoll's. */
static void test_one_joint_spine(void)
{
    static const char* head =
        "HIERARCHY\nROOT Hips\n{\nOFFSET 0 0 0\nCHANNELS 6 Xposition Yposition Zposition Zrotation Xrotation Yrotation\n"
        "JOINT Chest\n{\nOFFSET 0 0.12 0\nCHANNELS 3 Zrotation Xrotation Yrotation\n"
        "JOINT Neck\n{\nOFFSET 0 0.36 0\nCHANNELS 3 Zrotation Xrotation Yrotation\n"
        "JOINT Head\n{\nOFFSET 0 0.10 0.02\nCHANNELS 3 Zrotation Xrotation Yrotation\nEnd Site\n{\nOFFSET 0 0.12 0\n}\n}\n}\n"
        "JOINT LeftCollar\n{\nOFFSET 0.04 0.33 0\nCHANNELS 3 Zrotation Xrotation Yrotation\n"
        "JOINT LeftShoulder\n{\nOFFSET 0.14 0 0\nCHANNELS 3 Zrotation Xrotation Yrotation\n"
        "JOINT LeftElbow\n{\nOFFSET 0 -0.28 0\nCHANNELS 3 Zrotation Xrotation Yrotation\n"
        "JOINT LeftWrist\n{\nOFFSET 0 -0.26 0\nCHANNELS 3 Zrotation Xrotation Yrotation\nEnd Site\n{\nOFFSET 0 -0.15 0\n}\n}\n}\n}\n}\n"
        "JOINT RightCollar\n{\nOFFSET -0.04 0.33 0\nCHANNELS 3 Zrotation Xrotation Yrotation\n"
        "JOINT RightShoulder\n{\nOFFSET -0.14 0 0\nCHANNELS 3 Zrotation Xrotation Yrotation\n"
        "JOINT RightElbow\n{\nOFFSET 0 -0.28 0\nCHANNELS 3 Zrotation Xrotation Yrotation\n"
        "JOINT RightWrist\n{\nOFFSET 0 -0.26 0\nCHANNELS 3 Zrotation Xrotation Yrotation\nEnd Site\n{\nOFFSET 0 -0.15 0\n}\n}\n}\n}\n}\n"
        "}\n"
        "JOINT LeftHip\n{\nOFFSET 0.09 -0.06 0\nCHANNELS 3 Zrotation Xrotation Yrotation\n"
        "JOINT LeftKnee\n{\nOFFSET 0 -0.43 0\nCHANNELS 3 Zrotation Xrotation Yrotation\n"
        "JOINT LeftAnkle\n{\nOFFSET 0 -0.42 0\nCHANNELS 3 Zrotation Xrotation Yrotation\nEnd Site\n{\nOFFSET 0 -0.06 0.14\n}\n}\n}\n}\n"
        "JOINT RightHip\n{\nOFFSET -0.09 -0.06 0\nCHANNELS 3 Zrotation Xrotation Yrotation\n"
        "JOINT RightKnee\n{\nOFFSET 0 -0.43 0\nCHANNELS 3 Zrotation Xrotation Yrotation\n"
        "JOINT RightAnkle\n{\nOFFSET 0 -0.42 0\nCHANNELS 3 Zrotation Xrotation Yrotation\nEnd Site\n{\nOFFSET 0 -0.06 0.14\n}\n}\n}\n}\n"
        "}\nMOTION\nFrames: 2\nFrame Time: 0.033333\n";
    /* 57 channels: the root's 6 and 3 for each of 17 joints; frame 1 turns the chest 3 deg about X */
    static char text[8192];
    size_t len = (size_t)snprintf(text, sizeof text, "%s", head);
    for (int f = 0; f < 2; ++f) {
        len += (size_t)snprintf(text + len, sizeof text - len, "0 1 0 0 0 0");
        for (int k = 0; k < 51; ++k) len += (size_t)snprintf(text + len, sizeof text - len, " %d", (f == 1 && k == 1) ? 3 : 0);
        len += (size_t)snprintf(text + len, sizeof text - len, "\n");
    }
    rc_motion_id m;
    CHECK_OK(rc_motion_load_bvh_memory(text, (int32_t)strlen(text), NULL, &m));
    int32_t conv = -1, ready = 0, ab = -1, ch = -2;
    CHECK_OK(rc_motion_get_skeleton_convention(m, &conv));
    CHECK(conv == RC_SKELETON_BIPED);
    CHECK_OK(rc_motion_is_mapped(m, &ready));
    CHECK_MSG(ready == 1, "%s", rc_last_error());
    CHECK_OK(rc_motion_get_body_joint(m, RC_BODY_ABDOMEN, &ab));
    CHECK_OK(rc_motion_get_body_joint(m, RC_BODY_CHEST, &ch));
    CHECK(ab == ch && ab == 1);
    rc_pose p;
    rc_retarget_error e;
    CHECK_OK(rc_motion_sample_pose(m, 0.0, RC_LOOP_NONE, &p, &e));
    for (int j = 0; j < RC_JOINT_COUNT; ++j) {
        float id[4] = {0, 0, 0, 1};
        CHECK_MSG(qangle_t(p.joint_rotations[j], id) < 2e-3, "joint %s %g", rc_joint_name(j), qangle_t(p.joint_rotations[j], id));
    }
    /* frame 1 turns the chest 3 deg about X (inside Table 1's waist range): the waist takes it all */
    CHECK_OK(rc_motion_sample_pose(m, 0.033333, RC_LOOP_NONE, &p, &e));
    double waist = 2.0 * atan2(p.joint_rotations[RC_JOINT_WAIST][0], p.joint_rotations[RC_JOINT_WAIST][3]) * 57.29578;
    double back = 2.0 * atan2(p.joint_rotations[RC_JOINT_BACK][0], p.joint_rotations[RC_JOINT_BACK][3]) * 57.29578;
    CHECK_MSG(fabs(waist - 3.0) < 0.2 && fabs(back) < 0.2, "waist %g back %g deg", waist, back);
    CHECK_OK(rc_motion_destroy(m));
}

static void test_mapping_overrides(void)
{
    rc_motion_id m = load_cmu(CLIP_WALK, 1);
    int32_t j = -1, spine = -1, ready = 0, conv = 0;
    CHECK_OK(rc_motion_get_body_joint(m, RC_BODY_CHEST, &j));
    CHECK_OK(rc_motion_find_joint(m, "Spine1", &spine));
    CHECK(j == spine);
    CHECK_OK(rc_motion_get_body_joint(m, RC_MOTION_SLOT_LEFT_TOE, &j));
    CHECK_OK(rc_motion_find_joint(m, "LeftToeBase", &spine));
    CHECK(j == spine);
    rc_pose before, after;
    CHECK_OK(rc_motion_sample_pose(m, 0.5, RC_LOOP_NONE, &before, NULL));
    /* Drive the chest from Neck1 instead: a different chest rotation, still a valid pose. */
    CHECK_OK(rc_motion_map_body(m, RC_BODY_CHEST, "neck1"));
    CHECK_OK(rc_motion_get_skeleton_convention(m, &conv));
    CHECK(conv == RC_SKELETON_CUSTOM);
    CHECK_OK(rc_motion_is_mapped(m, &ready));
    CHECK(ready == 0); /* the arms hang from Spine1, not from Neck1 */
    CHECK(strstr(rc_last_error(), "left_upper_arm") != NULL);
    CHECK_RC(RC_ERR_WRONG_STATE, rc_motion_sample_pose(m, 0.5, RC_LOOP_NONE, &after, NULL));
    CHECK_OK(rc_motion_map_body(m, RC_BODY_CHEST, "Spine"));
    CHECK_OK(rc_motion_map_body(m, RC_BODY_ABDOMEN, "LowerBack"));
    CHECK_OK(rc_motion_is_mapped(m, &ready));
    CHECK(ready == 1);
    CHECK_OK(rc_motion_sample_pose(m, 0.5, RC_LOOP_NONE, &after, NULL));
    CHECK(qangle_t(before.joint_rotations[RC_JOINT_BACK], after.joint_rotations[RC_JOINT_BACK]) < 1e-6); /* locked joint */
    CHECK(memcmp(before.joint_rotations[RC_JOINT_WAIST], after.joint_rotations[RC_JOINT_WAIST], 16) != 0);
    CHECK_RC(RC_ERR_UNKNOWN_NAME, rc_motion_map_body(m, RC_BODY_CHEST, "Tail"));
    CHECK_RC(RC_ERR_INVALID_ARGUMENT, rc_motion_map_body(m, RC_MOTION_SLOT_COUNT, "Spine"));
    CHECK_OK(rc_motion_map_body(m, RC_BODY_HEAD, NULL));
    CHECK_OK(rc_motion_is_mapped(m, &ready));
    CHECK(ready == 0);
    CHECK_RC(RC_ERR_WRONG_STATE, rc_motion_fit_proportions(m, &(rc_proportions){0}, NULL));
    CHECK_OK(rc_motion_map_body(m, RC_BODY_HEAD, "Head"));
    CHECK_OK(rc_motion_map_body(m, RC_BODY_L_FOOT, "Head")); /* two bodies on one joint */
    CHECK_OK(rc_motion_is_mapped(m, &ready));
    CHECK(ready == 0);
    CHECK_OK(rc_motion_destroy(m));
}

/* The inverse: a retargeted pose mapped back onto the source skeleton and retargeted again gives
 * the same pose (the pose is already on the ragdoll's DOF). */
static void test_inverse(void)
{
    rc_motion_id m = load_cmu(CLIP_WALK, 1);
    int32_t channels = 0, joints = 0, n = 0;
    CHECK_OK(rc_motion_get_channel_count(m, &channels));
    CHECK_OK(rc_motion_get_joint_count(m, &joints));
    float* values = (float*)malloc(sizeof(float) * (size_t)channels);
    float* rot = (float*)malloc(sizeof(float) * 4 * (size_t)joints);
    rc_motion_id rec;
    CHECK_OK(rc_motion_create_recording(m, 1.0f / 30.0f, &rec));
    double worst_rot = 0.0, worst_pos = 0.0;
    for (int i = 0; i < 20; ++i) {
        rc_pose p, q;
        CHECK_OK(rc_motion_sample_pose(m, 0.137 * i, RC_LOOP_NONE, &p, NULL));
        float root[3];
        CHECK_OK(rc_motion_pose_to_joints(m, &p, rot, root, joints, &n));
        CHECK(n == joints);
        CHECK_OK(rc_motion_pose_to_channels(m, &p, values, channels, &n));
        CHECK(n == channels);
        CHECK_NEAR(values[0], root[0], 1e-6);
        CHECK_NEAR(values[1], root[1], 1e-6);
        CHECK_OK(rc_motion_append_frame(rec, values, channels));
        CHECK_OK(rc_motion_sample_pose(rec, i / 30.0, RC_LOOP_NONE, &q, NULL));
        double d = qangle_t(p.root_rotation, q.root_rotation);
        for (int j = 0; j < RC_JOINT_COUNT; ++j) {
            double dj = qangle_t(p.joint_rotations[j], q.joint_rotations[j]);
            if (dj > d) d = dj;
        }
        if (d > worst_rot) worst_rot = d;
        for (int k = 0; k < 3; ++k)
            if (fabs(p.root_position[k] - q.root_position[k]) > worst_pos) worst_pos = fabs(p.root_position[k] - q.root_position[k]);
    }
    printf("pose -> source channels -> pose: max rotation difference %.2e rad, root %.2e m\n", worst_rot, worst_pos);
    CHECK(worst_rot < 1e-3);
    CHECK(worst_pos < 1e-4);
    /* The ragdoll bind pose is the source's upright stance: arms down, so the CMU arm joints turn
     * by ~90 deg from the T-pose bind. */
    rc_pose bind;
    CHECK_OK(rc_bind_pose(1.6f, &bind));
    CHECK_OK(rc_motion_pose_to_joints(m, &bind, rot, NULL, joints, &n));
    int32_t larm = -1;
    CHECK_OK(rc_motion_find_joint(m, "LeftArm", &larm));
    float id[4] = {0, 0, 0, 1};
    double arm = qangle_t(rot + 4 * larm, id) * 57.29578;
    printf("ragdoll bind pose on CMU: LeftArm turns %.1f deg from the T-pose\n", arm);
    CHECK(arm > 70.0 && arm < 110.0);
    /* Bad poses. */
    rc_pose bad = bind;
    bad.joint_rotations[3][0] = NAN;
    CHECK_RC(RC_ERR_NOT_FINITE, rc_motion_pose_to_channels(m, &bad, values, channels, &n));
    bad = bind;
    memset(bad.root_rotation, 0, sizeof bad.root_rotation);
    CHECK_RC(RC_ERR_INVALID_ARGUMENT, rc_motion_pose_to_joints(m, &bad, rot, NULL, joints, &n));
    bad = bind;
    bad.foot_contact[1] = 7;
    CHECK_RC(RC_ERR_INVALID_ARGUMENT, rc_motion_append_pose(rec, &bad));
    CHECK_RC(RC_ERR_BUFFER_TOO_SMALL, rc_motion_pose_to_channels(m, &bind, values, channels - 1, &n));
    CHECK_RC(RC_ERR_NULL_ARGUMENT, rc_motion_pose_to_channels(m, NULL, values, channels, &n));
    CHECK_RC(RC_ERR_INVALID_ARGUMENT, rc_motion_append_frame(rec, values, channels - 1));
    values[5] = INFINITY;
    CHECK_RC(RC_ERR_NOT_FINITE, rc_motion_append_frame(rec, values, channels));
    free(values), free(rot);
    CHECK_OK(rc_motion_destroy(rec));
    CHECK_OK(rc_motion_destroy(m));
}

int main(void)
{
    test_fit();
    test_errors();
    test_geometry();
    test_conventions();
    test_one_joint_spine();
    test_mapping_overrides();
    test_inverse();
    return test_finish("test_motion_retarget");
}
