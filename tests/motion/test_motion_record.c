/* Recording: simulated-style poses appended to a motion on a source skeleton, saved as BVH, and
 * read back with the same frames. */
#include "motion_test_util.h"

int main(void)
{
    rc_motion_id src = load_cmu(CLIP_WALK, 1);
    rc_motion_id rec;
    CHECK_RC(RC_ERR_INVALID_ARGUMENT, rc_motion_create_recording(src, 0.0f, &rec));
    CHECK_RC(RC_ERR_NOT_FINITE, rc_motion_create_recording(src, NAN, &rec));
    CHECK_OK(rc_motion_create_recording(src, 1.0f / 60.0f, &rec));
    int32_t frames = -1, joints = 0, channels = 0;
    CHECK_OK(rc_motion_get_frame_count(rec, &frames));
    CHECK(frames == 0);
    CHECK_OK(rc_motion_get_joint_count(rec, &joints));
    CHECK(joints == 31);
    rc_pose pose;
    CHECK_RC(RC_ERR_WRONG_STATE, rc_motion_sample_pose(rec, 0.0, RC_LOOP_NONE, &pose, NULL));
    /* 150 poses at 60 Hz: the walk, with the contact flags it carries, plus a spin of the root so
     * that the Euler angles must unwrap past +-180 deg. */
    const int n = 150;
    rc_pose* poses = (rc_pose*)malloc(sizeof(rc_pose) * n);
    for (int i = 0; i < n; ++i) {
        CHECK_OK(rc_motion_sample_pose(src, i / 60.0, RC_LOOP_ADVANCE, &poses[i], NULL));
        float spin[4];
        axis_angle_t(1, 4.0 * i, spin);
        qmul_t(spin, poses[i].root_rotation, poses[i].root_rotation);
        CHECK_OK(rc_motion_append_pose(rec, &poses[i]));
    }
    CHECK_OK(rc_motion_get_frame_count(rec, &frames));
    CHECK(frames == n);
    CHECK_OK(rc_motion_get_channel_count(rec, &channels));
    /* Unwrapped: no joint angle jumps by a turn between frames. (The spinning root passes the ZYX
     * gimbal point twice a turn, where its Z and X channels swing: it is checked as rotations.) */
    float* a = (float*)malloc(sizeof(float) * (size_t)channels);
    float* b = (float*)malloc(sizeof(float) * (size_t)channels);
    int32_t cnt = 0;
    double max_jump = 0.0;
    for (int i = 1; i < n; ++i) {
        CHECK_OK(rc_motion_get_frame(rec, i - 1, a, channels, &cnt));
        CHECK_OK(rc_motion_get_frame(rec, i, b, channels, &cnt));
        for (int k = 6; k < channels; ++k)
            if (fabs(b[k] - a[k]) > max_jump) max_jump = fabs(b[k] - a[k]);
    }
    printf("recording: largest angle step between frames %.1f deg\n", max_jump);
    CHECK(max_jump < 60.0);

    /* Save in CMU units, reload with the CMU scale. */
    const char* path = "motion_recording.bvh";
    CHECK_OK(rc_motion_save_bvh(rec, path, CMU_SCALE));
    rc_motion_id back = load_cmu(path, 0);
    CHECK(rc_motion_is_valid(back));
    int32_t bf = 0;
    float ft = 0;
    CHECK_OK(rc_motion_get_frame_count(back, &bf));
    CHECK(bf == n);
    CHECK_OK(rc_motion_get_frame_time(back, &ft));
    CHECK_NEAR(ft, 1.0 / 60.0, 1e-8);
    double max_val = 0.0;
    for (int i = 0; i < n; ++i) {
        CHECK_OK(rc_motion_get_frame(rec, i, a, channels, &cnt));
        CHECK_OK(rc_motion_get_frame(back, i, b, channels, &cnt));
        for (int k = 0; k < channels; ++k) {
            double d = fabs((double)a[k] - b[k]) / (1.0 + fabs(a[k]));
            if (d > max_val) max_val = d;
        }
    }
    printf("recording reload: max relative channel difference %.2e\n", max_val);
    CHECK(max_val < 1e-6);
    /* The reloaded clip retargets back to the recorded poses. */
    double worst = 0.0, worst_pos = 0.0, worst_ankle = 0.0;
    for (int i = 0; i < n; i += 7) {
        rc_pose q;
        CHECK_OK(rc_motion_sample_pose(back, i / 60.0, RC_LOOP_NONE, &q, NULL));
        double d = qangle_t(q.root_rotation, poses[i].root_rotation);
        for (int j = 0; j < RC_JOINT_COUNT; ++j) {
            double dj = qangle_t(q.joint_rotations[j], poses[i].joint_rotations[j]);
            /* The ankles differ a little: the reloaded clip calibrates its flat foot on its own
             * contact frames (a few degrees from the source clip's calibration). */
            if (j == RC_JOINT_L_ANKLE || j == RC_JOINT_R_ANKLE) {
                if (dj > worst_ankle) worst_ankle = dj;
                continue;
            }
            if (dj > d) d = dj;
        }
        if (d > worst) worst = d;
        for (int k = 0; k < 3; ++k)
            if (fabs(q.root_position[k] - poses[i].root_position[k]) > worst_pos) worst_pos = fabs(q.root_position[k] - poses[i].root_position[k]);
    }
    printf("recording reload -> poses: max rotation difference %.2e rad (ankles %.2e), root %.2e m\n", worst, worst_ankle,
           worst_pos);
    CHECK(worst < 2e-3);
    CHECK(worst_ankle < 0.15);
    CHECK(worst_pos < 1e-3);
    /* The recording kept the poses' contact flags. */
    int same = 0;
    for (int i = 0; i < n; ++i) {
        int32_t c[2];
        CHECK_OK(rc_motion_get_contacts(rec, i, c));
        same += c[0] == poses[i].foot_contact[0] && c[1] == poses[i].foot_contact[1];
    }
    CHECK(same == n);
    /* The text is a plain Y-up BVH with the source's hierarchy. */
    int32_t len = 0;
    CHECK_OK(rc_motion_save_bvh_memory(rec, CMU_SCALE, NULL, 0, &len));
    char* text = (char*)malloc((size_t)len + 1);
    CHECK_OK(rc_motion_save_bvh_memory(rec, CMU_SCALE, text, len + 1, &len));
    CHECK(strncmp(text, "HIERARCHY\nROOT Hips\n", 20) == 0);
    CHECK(strstr(text, "MOTION\nFrames: 150\nFrame Time: 0.0166666675\n") != NULL);
    free(text);
    remove(path);
    free(a), free(b), free(poses);
    CHECK_OK(rc_motion_destroy(back));
    CHECK_OK(rc_motion_destroy(rec));
    CHECK_OK(rc_motion_destroy(src));
    return test_finish("test_motion_record");
}
