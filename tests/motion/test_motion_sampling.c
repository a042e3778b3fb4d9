/* Clip sampling: exact frames, interpolation (slerp / lerp), clamping, looping. */
#include "motion_test_util.h"

#define NJ 31

static void sample(rc_motion_id m, double t, int32_t loop, float rot[NJ * 4], float tr[NJ * 3])
{
    int32_t n = 0;
    CHECK_OK(rc_motion_sample_joints(m, t, loop, rot, tr, NJ, &n));
    CHECK(n == NJ);
}

static double max_rot_diff(const float* a, const float* b)
{
    double e = 0.0;
    for (int j = 0; j < NJ; ++j) {
        double d = qangle_t(a + 4 * j, b + 4 * j);
        if (d > e) e = d;
    }
    return e;
}

static double max_tr_diff(const float* a, const float* b)
{
    double e = 0.0;
    for (int k = 0; k < NJ * 3; ++k) {
        double d = fabs((double)a[k] - b[k]);
        if (d > e) e = d;
    }
    return e;
}

static void test_interpolation(void)
{
    rc_motion_id m = load_cmu(CLIP_WALK, 1);
    float ft, dur;
    int32_t frames;
    CHECK_OK(rc_motion_get_frame_time(m, &ft));
    CHECK_OK(rc_motion_get_duration(m, &dur));
    CHECK_OK(rc_motion_get_frame_count(m, &frames));
    CHECK(frames == 358);
    CHECK_NEAR(dur, 358 * (double)ft, 1e-5);
    float r0[NJ * 4], t0[NJ * 3], r1[NJ * 4], t1[NJ * 3], rm[NJ * 4], tm[NJ * 3], rq[NJ * 4], tq[NJ * 3];
    double worst_exact = 0.0, worst_mid = 0.0, worst_lerp = 0.0;
    for (int32_t f = 0; f + 1 < frames; f += 7) {
        sample(m, f * (double)ft, RC_LOOP_NONE, r0, t0);
        sample(m, (f + 1) * (double)ft, RC_LOOP_NONE, r1, t1);
        sample(m, (f + 0.5) * (double)ft, RC_LOOP_NONE, rm, tm);
        sample(m, (f + 0.25) * (double)ft, RC_LOOP_NONE, rq, tq);
        /* A whole frame time reproduces the frame's channels. */
        float v[96];
        int32_t n;
        CHECK_OK(rc_motion_get_frame(m, f, v, 96, &n));
        float e[4], a[4], b[4], c[4];
        axis_angle_t(2, v[3], a), axis_angle_t(1, v[4], b), axis_angle_t(0, v[5], c);
        qmul_t(a, b, e), qmul_t(e, c, e);
        double d = qangle_t(e, r0);
        if (d > worst_exact) worst_exact = d;
        CHECK_NEAR(t0[0], v[0], 1e-6);
        CHECK_NEAR(t0[1], v[1], 1e-6);
        /* The half-way rotation is equally far from both frames, half the angle between them. */
        for (int j = 0; j < NJ; ++j) {
            double full = qangle_t(r0 + 4 * j, r1 + 4 * j);
            double h0 = qangle_t(r0 + 4 * j, rm + 4 * j), h1 = qangle_t(rm + 4 * j, r1 + 4 * j);
            double q0 = qangle_t(r0 + 4 * j, rq + 4 * j);
            double dm = fabs(h0 - 0.5 * full) + fabs(h1 - 0.5 * full) + fabs(q0 - 0.25 * full);
            if (dm > worst_mid) worst_mid = dm;
        }
        for (int k = 0; k < NJ * 3; ++k) {
            double dl = fabs(tm[k] - 0.5 * ((double)t0[k] + t1[k])) + fabs(tq[k] - (0.75 * t0[k] + 0.25 * t1[k]));
            if (dl > worst_lerp) worst_lerp = dl;
        }
    }
    printf("sampling: exact-frame error %.2e rad, slerp midpoint error %.2e rad, lerp error %.2e m\n", worst_exact, worst_mid,
           worst_lerp);
    CHECK(worst_exact < 1e-5);
    CHECK(worst_mid < 2e-4);
    CHECK(worst_lerp < 1e-6);

    /* Clamping at both ends. */
    float last_r[NJ * 4], last_t[NJ * 3];
    sample(m, 0.0, RC_LOOP_NONE, r0, t0);
    sample(m, -3.0, RC_LOOP_NONE, r1, t1);
    CHECK(max_rot_diff(r0, r1) < 1e-6 && max_tr_diff(t0, t1) == 0.0);
    sample(m, (frames - 1) * (double)ft, RC_LOOP_NONE, last_r, last_t);
    sample(m, 100.0, RC_LOOP_NONE, r1, t1);
    CHECK(max_rot_diff(last_r, r1) < 1e-6 && max_tr_diff(last_t, t1) == 0.0);

    /* Wrapping: period = duration; the last interval blends the last frame into the first. */
    double worst_wrap = 0.0;
    for (int i = 0; i < 20; ++i) {
        double t = 0.137 * i;
        sample(m, t, RC_LOOP_WRAP, r0, t0);
        sample(m, t + dur, RC_LOOP_WRAP, r1, t1);
        sample(m, t - 3.0 * dur, RC_LOOP_WRAP, rm, tm);
        double d = max_rot_diff(r0, r1) + max_rot_diff(r0, rm);
        if (d > worst_wrap) worst_wrap = d;
        CHECK(max_tr_diff(t0, t1) < 1e-5 && max_tr_diff(t0, tm) < 1e-5);
    }
    printf("looping: wrap error %.2e rad\n", worst_wrap);
    CHECK(worst_wrap < 1e-4);
    sample(m, dur - 0.5 * ft, RC_LOOP_WRAP, rm, tm);
    sample(m, 0.0, RC_LOOP_WRAP, r0, t0);
    for (int k = 0; k < 3; ++k) CHECK_NEAR(tm[k], 0.5 * ((double)last_t[k] + t0[k]), 1e-4); /* float dur */

    /* Advancing: each cycle moves the root by the clip's travel (x, z), nothing else changes. */
    float a0[NJ * 4], p0[NJ * 3], a1[NJ * 4], p1[NJ * 3], a2[NJ * 4], p2[NJ * 3];
    sample(m, 0.5, RC_LOOP_ADVANCE, a0, p0);
    sample(m, 0.5 + dur, RC_LOOP_ADVANCE, a1, p1);
    sample(m, 0.5 + 2 * dur, RC_LOOP_ADVANCE, a2, p2);
    CHECK(max_rot_diff(a0, a1) < 1e-4);
    double step_z = p1[2] - p0[2];
    printf("advance per cycle: %.3f m along z (walk: ~3.85 m per 2.98 s)\n", step_z);
    CHECK(step_z > 3.5 && step_z < 4.2);
    CHECK_NEAR(p2[2] - p1[2], step_z, 1e-3);
    CHECK_NEAR(p1[1], p0[1], 1e-5);
    /* Continuity across the seam: no jump in the root path. */
    sample(m, dur - 0.25 * ft, RC_LOOP_ADVANCE, a1, p1);
    sample(m, dur + 0.25 * ft, RC_LOOP_ADVANCE, a2, p2);
    CHECK(fabs(p2[2] - p1[2]) < 0.03);

    /* The retargeted pose loops the same way. */
    rc_pose pa, pb;
    CHECK_OK(rc_motion_sample_pose(m, 1.234, RC_LOOP_WRAP, &pa, NULL));
    CHECK_OK(rc_motion_sample_pose(m, 1.234 + 5 * (double)dur, RC_LOOP_WRAP, &pb, NULL));
    double pd = qangle_t(pa.root_rotation, pb.root_rotation);
    for (int j = 0; j < RC_JOINT_COUNT; ++j) pd += qangle_t(pa.joint_rotations[j], pb.joint_rotations[j]);
    CHECK(pd < 1e-3);
    CHECK_NEAR(pa.root_position[2], pb.root_position[2], 1e-4);
    CHECK(pa.foot_contact[0] == pb.foot_contact[0] && pa.foot_contact[1] == pb.foot_contact[1]);
    CHECK_OK(rc_motion_destroy(m));
}

static void test_arguments(void)
{
    rc_motion_id m = load_cmu(CLIP_RUN, 0);
    float r[NJ * 4], t[NJ * 3];
    int32_t n = 0;
    rc_pose p;
    CHECK_RC(RC_ERR_NOT_FINITE, rc_motion_sample_joints(m, NAN, RC_LOOP_NONE, r, t, NJ, &n));
    CHECK_RC(RC_ERR_NOT_FINITE, rc_motion_sample_pose(m, INFINITY, RC_LOOP_NONE, &p, NULL));
    CHECK_RC(RC_ERR_INVALID_ARGUMENT, rc_motion_sample_pose(m, 0.0, 3, &p, NULL));
    CHECK_RC(RC_ERR_INVALID_ARGUMENT, rc_motion_sample_pose(m, 1e12, RC_LOOP_WRAP, &p, NULL));
    CHECK_RC(RC_ERR_NULL_ARGUMENT, rc_motion_sample_pose(m, 0.0, RC_LOOP_NONE, NULL, NULL));
    CHECK_RC(RC_ERR_BUFFER_TOO_SMALL, rc_motion_sample_joints(m, 0.0, RC_LOOP_NONE, r, t, NJ - 1, &n));
    CHECK_OK(rc_motion_sample_joints(m, 0.0, RC_LOOP_NONE, NULL, NULL, 0, &n));
    CHECK(n == NJ);
    CHECK_RC(RC_ERR_NULL_ARGUMENT, rc_motion_sample_joints(m, 0.0, RC_LOOP_NONE, NULL, NULL, NJ, &n));
    /* Translations are optional. */
    CHECK_OK(rc_motion_sample_joints(m, 0.3, RC_LOOP_NONE, r, NULL, NJ, &n));
    /* All frames at once. */
    int32_t count = 0;
    CHECK_OK(rc_motion_get_poses(m, NULL, NULL, 0, &count));
    CHECK(count == 168);
    rc_pose* poses = (rc_pose*)malloc(sizeof(rc_pose) * 168);
    rc_retarget_error* errs = (rc_retarget_error*)malloc(sizeof(rc_retarget_error) * 168);
    CHECK_RC(RC_ERR_BUFFER_TOO_SMALL, rc_motion_get_poses(m, poses, NULL, 100, &count));
    CHECK_OK(rc_motion_get_poses(m, poses, errs, 168, &count));
    float ft;
    CHECK_OK(rc_motion_get_frame_time(m, &ft));
    CHECK_OK(rc_motion_sample_pose(m, 77 * (double)ft, RC_LOOP_NONE, &p, NULL));
    CHECK(memcmp(&p, &poses[77], sizeof p) == 0);
    free(poses), free(errs);
    CHECK_OK(rc_motion_destroy(m));
    CHECK_RC(RC_ERR_INVALID_HANDLE, rc_motion_sample_pose(m, 0.0, RC_LOOP_NONE, &p, NULL));
}

int main(void)
{
    test_interpolation();
    test_arguments();
    return test_finish("test_motion_sampling");
}
