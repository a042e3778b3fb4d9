/* Motion clips played through a character (the motion issue's two acceptance tests):
 *  1. KINEMATIC playback of the CMU walk and run reproduces the clip's feet: every frame, the
 *     ragdoll's ankle joints are within 1 cm of the source skeleton's LeftFoot/RightFoot joints.
 *  2. A pushed character's output pose, recorded onto the walk's skeleton, saved as BVH and
 *     reloaded, has the same frames and hierarchy and retargets back to the recorded poses. */
#include "motion_test_util.h"
#include "test_scene.h"

#define MAX_J 64

/* Source world joint positions at time t: forward kinematics of rc_motion_sample_joints (local
 * rotations, and local translations = OFFSET with the root's position channels) down the parents. */
static void source_fk(rc_motion_id m, double t, int32_t loop, const int32_t* parent, int32_t n, float (*wp)[3])
{
    float lq[MAX_J][4], lp[MAX_J][3], wq[MAX_J][4];
    int32_t cnt = 0;
    CHECK_OK(rc_motion_sample_joints(m, t, loop, &lq[0][0], &lp[0][0], MAX_J, &cnt));
    CHECK(cnt == n);
    for (int32_t j = 0; j < n; ++j) {
        if (parent[j] < 0) {
            memcpy(wq[j], lq[j], sizeof wq[j]);
            memcpy(wp[j], lp[j], sizeof wp[j]);
        } else {
            float d[3];
            qmul_t(wq[parent[j]], lq[j], wq[j]);
            qrot_t(wq[parent[j]], lp[j], d);
            for (int k = 0; k < 3; ++k) wp[j][k] = wp[parent[j]][k] + d[k];
        }
    }
}

/* The built-in humanoid with the height and proportions fitted to a clip's skeleton. */
static rc_character_def fitted_def(float height, const rc_proportions* dims)
{
    rc_character_def cd = rc_default_character_def();
    cd.height = height;
    cd.proportions = *dims;
    return cd;
}

static double dist3(const float a[3], const float b[3])
{
    double x = (double)a[0] - b[0], y = (double)a[1] - b[1], z = (double)a[2] - b[2];
    return sqrt(x * x + y * y + z * z);
}

/* A point given in a body's bind frame (relative to its centre) in the world. */
static void body_point(const rc_transform* t, const float local[3], float out[3])
{
    qrot_t(t->rotation, local, out);
    for (int k = 0; k < 3; ++k) out[k] += t->position[k];
}

/* ---------------------------------------------------------------------------------------------
 * 1. Kinematic playback reproduces the feet
 *
 * The comparison, "after mapping": the character has the proportions and height fitted to the
 * clip's skeleton, so the retarget's root path is not scaled (pelvis heights equal) and the source
 * joint positions are directly the places the ragdoll's joints should be, in the same world frame
 * and units. The ragdoll's ankle joint is the shin-to-foot joint anchor. Its bind position is
 * (+-hip_width/2, pelvis_height - thigh - shin, 0) and the shin body's bind centre is half a shin
 * above it, so in the shin's frame the anchor is (0, -shin/2, 0) from the shin's centre; in the
 * foot's frame it is (0, ankle_height/2, heel - foot_length/2) from the foot's centre (the foot box
 * spans the sole to the ankle, heel to toe). Both are computed from
 * rc_character_get_body_transforms and must agree (the joint holds), and the shin's is compared
 * with the source LeftFoot / RightFoot joint, world positions by forward kinematics. No offset is
 * subtracted: a constant error would be a real misplacement of the foot.
 * What is left is the bone lengths: subject 35's legs differ between its sides (thigh 0.418 /
 * 0.430 m, shin 0.447 / 0.451 m) and the ragdoll has one length each (their means), so with the
 * source's knee bend and hip-to-ankle direction the ankle lands ~7.5 mm off along that line.
 * ------------------------------------------------------------------------------------------- */

static void playback_feet(const char* path, const char* name)
{
    rc_motion_id m = load_cmu(path, 1); /* the T-pose reference frame dropped */
    CHECK(rc_motion_is_valid(m));
    rc_proportions dims;
    float height = 0.0f, ft = 0.0f;
    int32_t frames = 0, n = 0;
    CHECK_OK(rc_motion_fit_proportions(m, &dims, &height));
    CHECK_OK(rc_motion_get_frame_count(m, &frames));
    CHECK_OK(rc_motion_get_frame_time(m, &ft));
    CHECK_OK(rc_motion_get_joint_count(m, &n));
    CHECK(n > 0 && n <= MAX_J);
    int32_t parent[MAX_J], foot_joint[2] = {-1, -1};
    for (int32_t j = 0; j < n; ++j) CHECK_OK(rc_motion_get_joint_parent(m, j, &parent[j]));
    CHECK_OK(rc_motion_find_joint(m, "LeftFoot", &foot_joint[RC_LEFT]));
    CHECK_OK(rc_motion_find_joint(m, "RightFoot", &foot_joint[RC_RIGHT]));

    rc_world_id w = scene_world(1, -9.81f);
    rc_character_def cd = fitted_def(height, &dims);
    cd.params.ground_feet = 0; /* the retarget itself is measured here, not the ground correction */
    rc_character_id c = {0, 0};
    CHECK_OK(rc_character_create(w, &cd, &c));
    rc_proportions res;
    CHECK_OK(rc_resolve_proportions(&cd, &res));

    const int32_t shin[2] = {RC_BODY_L_SHIN, RC_BODY_R_SHIN}, foot[2] = {RC_BODY_L_FOOT, RC_BODY_R_FOOT};
    const float in_shin[3] = {0.0f, -0.5f * res.shin, 0.0f};
    const float in_foot[3] = {0.0f, 0.5f * res.ankle_height, res.heel - 0.5f * res.foot_length};
    double mx[2] = {0, 0}, sum[2] = {0, 0}, joint_gap = 0.0;
    int32_t worst[2] = {0, 0}, not_kinematic = 0, over[2] = {0, 0};
    /* Also reported (not checked): how the limbs are aimed, as angles between the ragdoll's and
     * the source's directions of the upper bone (thigh, upper arm: where the knee and the elbow
     * go) and of the limb's root-to-end line (hip to ankle, shoulder to wrist: where the foot and
     * the hand go). The ragdoll's wrist is the point of its forearm that divides the arm as the
     * source's wrist does (its forearm runs on to the finger tips). */
    static const char* src_names[4][3] = {{"LeftUpLeg", "LeftLeg", "LeftFoot"}, {"RightUpLeg", "RightLeg", "RightFoot"},
                                          {"LeftArm", "LeftForeArm", "LeftHand"}, {"RightArm", "RightForeArm", "RightHand"}};
    const int32_t limb_body[4] = {RC_BODY_L_THIGH, RC_BODY_R_THIGH, RC_BODY_L_UPPER_ARM, RC_BODY_R_UPPER_ARM};
    int32_t sj[4][3];
    float bone_ratio[4];
    for (int l = 0; l < 4; ++l) {
        float o1[3], o2[3];
        for (int k = 0; k < 3; ++k) CHECK_OK(rc_motion_find_joint(m, src_names[l][k], &sj[l][k]));
        CHECK_OK(rc_motion_get_joint_offset(m, sj[l][1], o1));
        CHECK_OK(rc_motion_get_joint_offset(m, sj[l][2], o2));
        bone_ratio[l] = (float)(sqrt(o2[0] * o2[0] + o2[1] * o2[1] + o2[2] * o2[2]) / sqrt(o1[0] * o1[0] + o1[1] * o1[1] + o1[2] * o1[2]));
    }
    double aim_sum[4][2] = {{0}}, aim_max[4][2] = {{0}};
    float (*wp)[3] = (float(*)[3])malloc(sizeof(float) * 3 * (size_t)n);
    for (int32_t f = 0; f < frames; ++f) {
        double t = f * (double)ft;
        rc_pose pose;
        CHECK_OK(rc_motion_sample_pose(m, t, RC_LOOP_NONE, &pose, NULL));
        CHECK_OK(rc_character_set_target_pose(c, &pose));
        CHECK_OK(rc_world_step(w, ft, NULL));
        rc_character_state st = scene_state(c);
        if (st.phase != RC_PHASE_KINEMATIC) not_kinematic++;
        rc_transform bt[RC_BODY_COUNT];
        int32_t cnt = 0;
        CHECK_OK(rc_character_get_body_transforms(c, bt, RC_BODY_COUNT, &cnt));
        source_fk(m, t, RC_LOOP_NONE, parent, n, wp);
        for (int l = 0; l < 4; ++l) {
            const float len1 = l < 2 ? res.thigh : res.upper_arm, len2 = l < 2 ? res.shin : res.upper_arm * bone_ratio[l];
            const float top[3] = {0, 0.5f * len1, 0}, mid[3] = {0, -0.5f * len1, 0};
            const float half_lower = 0.5f * (l < 2 ? res.shin : res.forearm);
            const float lower_end[3] = {0, half_lower - len2, 0};
            float r0[3], r1[3], r2[3];
            body_point(&bt[limb_body[l]], top, r0);
            body_point(&bt[limb_body[l]], mid, r1);
            body_point(&bt[limb_body[l] + 1], lower_end, r2);
            for (int which = 0; which < 2; ++which) {
                const float* re = which == 0 ? r1 : r2;
                const float* se = wp[sj[l][which == 0 ? 1 : 2]];
                double a[3], b[3], na = 0, nb = 0, dot = 0;
                for (int k = 0; k < 3; ++k) a[k] = re[k] - r0[k], b[k] = se[k] - wp[sj[l][0]][k];
                for (int k = 0; k < 3; ++k) na += a[k] * a[k], nb += b[k] * b[k], dot += a[k] * b[k];
                double cs = dot / sqrt(na * nb);
                double ang = acos(cs > 1 ? 1 : (cs < -1 ? -1 : cs)) * 57.29578;
                aim_sum[l][which] += ang / frames;
                if (ang > aim_max[l][which]) aim_max[l][which] = ang;
            }
        }
        for (int s = 0; s < 2; ++s) {
            float a[3], b[3];
            body_point(&bt[shin[s]], in_shin, a);
            body_point(&bt[foot[s]], in_foot, b);
            double g = dist3(a, b);
            if (g > joint_gap) joint_gap = g;
            double d = dist3(a, wp[foot_joint[s]]);
            sum[s] += d;
            if (d > mx[s]) mx[s] = d, worst[s] = f;
            if (d > 0.01) over[s]++;
        }
    }
    for (int s = 0; s < 2; ++s) {
        printf("%s %s ankle vs source %s: max %.2f mm (frame %d), mean %.2f mm, %d of %d frames over 1 cm\n", name,
               s == 0 ? "left" : "right", s == 0 ? "LeftFoot" : "RightFoot", mx[s] * 1e3, (int)worst[s],
               sum[s] / frames * 1e3, (int)over[s], (int)frames);
        CHECK_MSG(mx[s] <= 0.01, "%s %s foot: %.2f mm at frame %d", name, s == 0 ? "left" : "right", mx[s] * 1e3, (int)worst[s]);
    }
    static const char* limb_names[4] = {"left leg", "right leg", "left arm", "right arm"};
    for (int l = 0; l < 4; ++l)
        printf("%s %s aim vs source (deg): %s mean %.1f max %.1f, %s mean %.1f max %.1f\n", name, limb_names[l],
               l < 2 ? "thigh" : "upper arm", aim_sum[l][0], aim_max[l][0], l < 2 ? "hip-ankle" : "shoulder-wrist", aim_sum[l][1],
               aim_max[l][1]);
    printf("%s: shin and foot bodies agree on the ankle within %.2e m\n", name, joint_gap);
    CHECK(joint_gap < 1e-4);
    CHECK_MSG(not_kinematic == 0, "%s: %d frames not KINEMATIC", name, (int)not_kinematic);
    free(wp);
    CHECK_OK(rc_world_destroy(w));
    CHECK_OK(rc_motion_destroy(m));
}

/* ---------------------------------------------------------------------------------------------
 * 2. A pushed character recorded to BVH reloads
 * ------------------------------------------------------------------------------------------- */

static void pushed_recording(void)
{
    rc_motion_id walk = load_cmu(CLIP_WALK, 1);
    rc_proportions dims;
    float height = 0.0f, ft = 0.0f;
    CHECK_OK(rc_motion_fit_proportions(walk, &dims, &height));
    CHECK_OK(rc_motion_get_frame_time(walk, &ft));
    rc_world_id w = scene_world(1, -9.81f);
    rc_character_def cd = fitted_def(height, &dims);
    cd.params.ground_feet = 0; /* the recording is the animation itself until the push */
    /* the hand-back's foot locks hold a foot by leg IK with the thigh's twist and the foot's yaw,
     * rotations the ragdoll's joints (and so a retarget onto them) do not have: what is measured
     * here is the recording and the reload, on poses the joints can hold */
    cd.params.foot_locks = 0;
    rc_character_id c = {0, 0};
    CHECK_OK(rc_character_create(w, &cd, &c));
    rc_motion_id rec = {0, 0};
    CHECK_OK(rc_motion_create_recording(walk, ft, &rec));

    /* 1 s of walking, the push (300 N forward on the chest for 0.1 s), then 3 s more; the target
     * keeps following the walk (looped with its travel) all along. */
    const int32_t before = (int32_t)(1.0f / ft + 0.5f), after = (int32_t)(3.0f / ft + 0.5f), total = before + after;
    rc_pose* poses = (rc_pose*)malloc(sizeof(rc_pose) * (size_t)total);
    int32_t phases[4] = {0, 0, 0, 0}, last_phase = -1;
    char sequence[256] = "";
    for (int32_t f = 0; f < total; ++f) {
        rc_pose target;
        CHECK_OK(rc_motion_sample_pose(walk, f * (double)ft, RC_LOOP_ADVANCE, &target, NULL));
        CHECK_OK(rc_character_set_target_pose(c, &target));
        if (f == before) {
            float fwd[3], z[3] = {0, 0, 1};
            qrot_t(target.root_rotation, z, fwd);
            fwd[1] = 0.0f;
            double l = sqrt((double)fwd[0] * fwd[0] + (double)fwd[2] * fwd[2]);
            float force[3] = {(float)(300.0 * fwd[0] / l), 0.0f, (float)(300.0 * fwd[2] / l)};
            CHECK_OK(rc_character_apply_force(c, RC_BODY_CHEST, force, NULL, RC_SPACE_WORLD, 0.1f));
        }
        int32_t r = rc_world_step(w, ft, NULL);
        CHECK_MSG(r == RC_OK, "step %d: %s", (int)f, rc_result_string(r));
        CHECK_OK(rc_character_get_pose(c, &poses[f]));
        CHECK_OK(rc_motion_append_pose(rec, &poses[f]));
        rc_character_state st = scene_state(c);
        if (st.phase >= 0 && st.phase < 4) phases[st.phase]++;
        if (st.phase != last_phase) {
            static const char* pn[4] = {"KINEMATIC", "REACTING", "BLENDING", "FALLEN"};
            size_t len = strlen(sequence);
            snprintf(sequence + len, sizeof sequence - len, "%s%s@%.2fs", len ? " " : "", st.phase >= 0 && st.phase < 4 ? pn[st.phase] : "?",
                     f * (double)ft);
            last_phase = st.phase;
        }
    }
    /* The controller is being tuned: whether it recovers or falls is reported, not checked. It
     * must at least have left KINEMATIC, so the recording holds simulated poses. */
    printf("pushed walk: phases %s (frames: kinematic %d, reacting %d, blending %d, fallen %d)\n", sequence, (int)phases[0],
           (int)phases[1], (int)phases[2], (int)phases[3]);
    CHECK(phases[RC_PHASE_REACTING] > 0);

    const char* path = "motion_pushed_recording.bvh";
    CHECK_OK(rc_motion_save_bvh(rec, path, CMU_SCALE));
    rc_motion_id back = load_cmu(path, 0);
    CHECK(rc_motion_is_valid(back));
    int32_t rf = 0, bf = 0, has_ref = 1;
    CHECK_OK(rc_motion_get_frame_count(rec, &rf));
    CHECK_OK(rc_motion_get_frame_count(back, &bf));
    CHECK(rf == total && bf == total);
    CHECK_OK(rc_motion_has_reference_frame(back, &has_ref));
    CHECK(has_ref == 0);

    /* The same hierarchy: names, parents, offsets, channels. */
    int32_t nw = 0, nb = 0, cw = 0, cb = 0;
    CHECK_OK(rc_motion_get_joint_count(walk, &nw));
    CHECK_OK(rc_motion_get_joint_count(back, &nb));
    CHECK_OK(rc_motion_get_channel_count(walk, &cw));
    CHECK_OK(rc_motion_get_channel_count(back, &cb));
    CHECK(nw == nb && cw == cb);
    int32_t hierarchy_diffs = 0;
    double offset_diff = 0.0;
    for (int32_t j = 0; j < nw && j < nb; ++j) {
        char a[64], b[64];
        int32_t pa = -2, pb = -3, ta[6], tb[6], na = 0, nbc = 0, fa = 0, fb = 0;
        float oa[3], ob[3];
        CHECK_OK(rc_motion_get_joint_name(walk, j, a, sizeof a, NULL));
        CHECK_OK(rc_motion_get_joint_name(back, j, b, sizeof b, NULL));
        CHECK_OK(rc_motion_get_joint_parent(walk, j, &pa));
        CHECK_OK(rc_motion_get_joint_parent(back, j, &pb));
        CHECK_OK(rc_motion_get_joint_offset(walk, j, oa));
        CHECK_OK(rc_motion_get_joint_offset(back, j, ob));
        CHECK_OK(rc_motion_get_joint_channels(walk, j, ta, &na, &fa));
        CHECK_OK(rc_motion_get_joint_channels(back, j, tb, &nbc, &fb));
        int same = strcmp(a, b) == 0 && pa == pb && na == nbc && fa == fb && memcmp(ta, tb, sizeof(int32_t) * (size_t)na) == 0;
        if (!same) {
            hierarchy_diffs++;
            fprintf(stderr, "joint %d: %s (parent %d) vs %s (parent %d)\n", (int)j, a, (int)pa, b, (int)pb);
        }
        double d = dist3(oa, ob);
        if (d > offset_diff) offset_diff = d;
    }
    printf("reloaded hierarchy: %d joints, %d differ, largest offset difference %.2e m\n", (int)nb, (int)hierarchy_diffs,
           offset_diff);
    CHECK(hierarchy_diffs == 0);
    CHECK(offset_diff < 1e-6);
    float ft_back = 0.0f;
    CHECK_OK(rc_motion_get_frame_time(back, &ft_back));
    CHECK(ft_back == ft);

    /* The reloaded frames retarget back to the recorded poses. What may differ, and by how much:
     *  - The text keeps 9 significant digits and the Euler angles are extracted in double, so a
     *    frame reads back as the same rotations to float precision (~1e-6 rad; test_motion_record).
     *    So the reloaded clip retargets as the recording itself did before it was saved (the same
     *    skeleton, mapping and fitted ragdoll): within 1e-4 rad and 1e-4 m, the ankles apart.
     *  - The ankles differ by the flat-foot calibration, which the reloaded clip redoes on its own
     *    standing contact frames (the source foot's flat frame is not in a BVH): within 0.1 rad.
     *  - Against the recorded poses themselves: the simulated joint angles can sit a little past
     *    the Table 1 stops (ODE's stops are soft; rc_character_get_pose reports the bodies as they
     *    are) and the retarget clamps them, and the joints below a clamped one take up the
     *    difference (the retarget keeps world directions). On the frames where every joint is
     *    within Table 1, the reloaded pose is the recorded one within 1 mrad (the ankles apart);
     *    on the others the difference is reported with the largest excess past a stop. */
    double raw = 0.0, past_stop = 0.0, in_limits = 0.0, vs_rec = 0.0, worst_ankle = 0.0, worst_pos = 0.0, rec_pos = 0.0;
    int32_t frames_in_limits = 0, worst_frame = 0, worst_joint = -1;
    for (int32_t f = 0; f < total; ++f) {
        rc_pose q, r;
        /* at the frame's own time (frame f, weight 1e-4 on its neighbour) */
        CHECK_OK(rc_motion_sample_pose(back, (f + 1e-4) * (double)ft_back, RC_LOOP_NONE, &q, NULL));
        CHECK_OK(rc_motion_sample_pose(rec, (f + 1e-4) * (double)ft, RC_LOOP_NONE, &r, NULL));
        float ang[RC_JOINT_COUNT][2];
        double excess = 0.0;
        scene_joint_angles(&poses[f], ang);
        for (int j = 0; j < RC_JOINT_COUNT; ++j) {
            float lim[4];
            rc_joint_limits(j, lim);
            double e1 = ang[j][0] < lim[0] ? lim[0] - ang[j][0] : (ang[j][0] > lim[1] ? ang[j][0] - lim[1] : 0.0);
            double e2 = rc_joint_dof(j) < 2 ? 0.0 : (ang[j][1] < lim[2] ? lim[2] - ang[j][1] : (ang[j][1] > lim[3] ? ang[j][1] - lim[3] : 0.0));
            if (e1 > excess) excess = e1;
            if (e2 > excess) excess = e2;
        }
        if (excess > past_stop) past_stop = excess;
        int ok_frame = excess < 1e-5;
        frames_in_limits += ok_frame;
        double d_rec = qangle_t(q.root_rotation, r.root_rotation), d_raw = qangle_t(q.root_rotation, poses[f].root_rotation);
        int32_t j_raw = -1;
        for (int j = 0; j < RC_JOINT_COUNT; ++j) {
            double dj = qangle_t(q.joint_rotations[j], poses[f].joint_rotations[j]);
            if (j == RC_JOINT_L_ANKLE || j == RC_JOINT_R_ANKLE) {
                if (dj > worst_ankle) worst_ankle = dj;
                continue;
            }
            if (dj > d_raw) d_raw = dj, j_raw = j;
            double dr = qangle_t(q.joint_rotations[j], r.joint_rotations[j]);
            if (dr > d_rec) d_rec = dr;
        }
        if (d_rec > vs_rec) vs_rec = d_rec;
        if (d_raw > raw) raw = d_raw;
        if (ok_frame && d_raw > in_limits) in_limits = d_raw, worst_frame = f, worst_joint = j_raw;
        for (int k = 0; k < 3; ++k) {
            if (fabs(q.root_position[k] - poses[f].root_position[k]) > worst_pos) worst_pos = fabs(q.root_position[k] - poses[f].root_position[k]);
            if (fabs(q.root_position[k] - r.root_position[k]) > rec_pos) rec_pos = fabs(q.root_position[k] - r.root_position[k]);
        }
    }
    printf("pushed recording reload: vs the recording's own retarget %.2e rad, root %.2e m (ankles apart); ankles vs recorded "
           "%.2e rad\n", vs_rec, rec_pos, worst_ankle);
    printf("pushed recording reload -> recorded poses: %d of %d frames within Table 1: max %.2e rad (frame %d, %s); all frames: "
           "max %.2e rad, the simulated joints up to %.2e rad past a stop; root %.2e m\n",
           (int)frames_in_limits, (int)total, in_limits, (int)worst_frame, worst_joint >= 0 ? rc_joint_name(worst_joint) : "root",
           raw, past_stop, worst_pos);
    CHECK(vs_rec < 1e-4);
    CHECK(rec_pos < 1e-4);
    CHECK(worst_ankle < 0.1);
    CHECK(frames_in_limits >= before); /* at least the kinematic part */
    CHECK(in_limits < 1e-3);
    CHECK(worst_pos < 1e-3);
    remove(path);
    free(poses);
    CHECK_OK(rc_motion_destroy(back));
    CHECK_OK(rc_motion_destroy(rec));
    CHECK_OK(rc_world_destroy(w));
    CHECK_OK(rc_motion_destroy(walk));
}

int main(void)
{
    playback_feet(CLIP_WALK, "35_01 walk");
    playback_feet(CLIP_RUN, "35_17 run");
    pushed_recording();
    return test_finish("test_motion_character");
}
