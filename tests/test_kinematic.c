/* KINEMATIC pass-through: the output pose is the target; bodies follow it (FK) with the
 * velocities of the motion, which carry over when physics takes over. */
#include "test_scene.h"

/* A character standing in a world, with the ground correction off (it stands planted feet on the
 * ground, which the poses made up here do not have). */
static rc_character_id ungrounded_character(rc_world_id* w)
{
    *w = scene_world(1, -9.81f);
    rc_character_id c = scene_character(*w, 0, 0, 0);
    rc_params prm;
    CHECK_OK(rc_character_get_params(c, &prm));
    prm.ground_feet = 0;
    CHECK_OK(rc_character_set_params(c, &prm));
    return c;
}

static void test_pass_through_exact(void)
{
    rc_world_id w;
    rc_character_id c = ungrounded_character(&w);
    rc_pose target;
    CHECK_OK(rc_character_get_pose(c, &target));
    /* arbitrary 3-DOF rotations, including ones the joints cannot represent */
    unsigned seed = 7;
    for (int frame = 0; frame < 120; ++frame) {
        for (int j = 0; j < RC_JOINT_COUNT; ++j) {
            float q[4];
            for (int k = 0; k < 4; ++k) {
                seed = seed * 1103515245u + 12345u;
                q[k] = (float)((seed >> 8) & 0xffff) / 65535.0f - 0.5f;
            }
            rc_quat_normalize_checked(q);
            memcpy(target.joint_rotations[j], q, sizeof q);
        }
        target.root_position[2] = 0.01f * (float)frame;
        CHECK_OK(rc_character_set_target_pose(c, &target));
        CHECK_OK(rc_world_step(w, 1.0f / 60.0f, NULL));
        rc_pose out;
        CHECK_OK(rc_character_get_pose(c, &out));
        float err = 0;
        for (int k = 0; k < 3; ++k) err = fmaxf(err, fabsf(out.root_position[k] - target.root_position[k]));
        for (int j = 0; j < RC_JOINT_COUNT; ++j)
            for (int k = 0; k < 4; ++k) err = fmaxf(err, fabsf(out.joint_rotations[j][k] - target.joint_rotations[j][k]));
        CHECK_MSG(err <= 1e-6f, "frame %d: pass-through error %g", frame, (double)err);
        CHECK(out.foot_contact[0] == target.foot_contact[0]);
    }
    CHECK(scene_state(c).phase == RC_PHASE_KINEMATIC);
    CHECK_OK(rc_world_destroy(w));
}

/* The same joint rotations set again (a crowd that holds its joints) are taken as the checks and
 * the normalisation made them the first time, and nothing else: a changed joint, a joint that is
 * not finite or zero, another root all count. */
static float joints_error(const rc_pose* out, float want[RC_JOINT_COUNT][4])
{
    float err = 0.0f;
    for (int j = 0; j < RC_JOINT_COUNT; ++j)
        for (int k = 0; k < 4; ++k) err = fmaxf(err, fabsf(out->joint_rotations[j][k] - want[j][k]));
    return err;
}

static void test_repeated_joints(void)
{
    rc_world_id w;
    rc_character_id c = ungrounded_character(&w);
    rc_pose t, out;
    CHECK_OK(rc_character_get_pose(c, &t));
    float unit[RC_JOINT_COUNT][4];
    for (int j = 0; j < RC_JOINT_COUNT; ++j) {
        float q[4] = {0.1f * (float)(j % 3), -0.05f * (float)(j % 4), 0.02f * (float)j, 1.0f};
        rc_quat_normalize_checked(q);
        memcpy(unit[j], q, sizeof q);
        for (int k = 0; k < 4; ++k) t.joint_rotations[j][k] = 2.5f * q[k]; /* given unnormalised */
    }
    for (int frame = 0; frame < 3; ++frame) { /* the same joints, the root moving on */
        t.root_position[2] = 0.02f * (float)frame;
        CHECK_OK(rc_character_set_target_pose(c, &t));
        CHECK_OK(rc_world_step(w, 1.0f / 60.0f, NULL));
        CHECK_OK(rc_character_get_pose(c, &out));
        CHECK_MSG(joints_error(&out, unit) <= 1e-6f, "frame %d: joints %g off their normalised rotations", frame,
                  (double)joints_error(&out, unit));
        CHECK_MSG(fabsf(out.root_position[2] - t.root_position[2]) <= 1e-6f, "frame %d: the root did not follow", frame);
    }
    /* one joint changed: taken, normalised */
    rc_pose t2 = t;
    float q5[4] = {0.3f, 0.1f, -0.2f, 0.9f};
    memcpy(t2.joint_rotations[5], q5, sizeof q5);
    CHECK_OK(rc_character_set_target_pose(c, &t2));
    CHECK_OK(rc_world_step(w, 1.0f / 60.0f, NULL));
    CHECK_OK(rc_character_get_pose(c, &out));
    float want[RC_JOINT_COUNT][4];
    memcpy(want, unit, sizeof want);
    rc_quat_normalize_checked(q5);
    memcpy(want[5], q5, sizeof q5);
    CHECK_MSG(joints_error(&out, want) <= 1e-6f, "a changed joint: %g off", (double)joints_error(&out, want));
    /* the same joints but one not finite, or zero: refused, the target kept */
    rc_pose bad = t2;
    bad.joint_rotations[3][1] = NAN;
    CHECK(rc_character_set_target_pose(c, &bad) == RC_ERR_NOT_FINITE);
    bad = t2;
    memset(bad.joint_rotations[3], 0, sizeof bad.joint_rotations[3]);
    CHECK(rc_character_set_target_pose(c, &bad) == RC_ERR_INVALID_ARGUMENT);
    CHECK_OK(rc_world_step(w, 1.0f / 60.0f, NULL));
    CHECK_OK(rc_character_get_pose(c, &out));
    CHECK_MSG(joints_error(&out, want) <= 1e-6f, "after refused poses: %g off", (double)joints_error(&out, want));
    /* and back to the first joints */
    CHECK_OK(rc_character_set_target_pose(c, &t));
    CHECK_OK(rc_world_step(w, 1.0f / 60.0f, NULL));
    CHECK_OK(rc_character_get_pose(c, &out));
    CHECK_MSG(joints_error(&out, unit) <= 1e-6f, "back to the first joints: %g off", (double)joints_error(&out, unit));
    CHECK_OK(rc_world_destroy(w));
}

static void test_bodies_follow(void)
{
    rc_world_id w = scene_world(1, -9.81f);
    rc_character_id c = scene_character(w, 0, 0, 0);
    rc_pose p;
    CHECK_OK(rc_character_get_pose(c, &p));
    rc_transform before[RC_BODY_COUNT], after[RC_BODY_COUNT];
    int32_t n;
    CHECK_OK(rc_character_get_body_transforms(c, before, RC_BODY_COUNT, &n));
    scene_set_joint(&p, RC_JOINT_L_KNEE, 1.0f, 0);
    scene_set_joint(&p, RC_JOINT_L_HIP, -0.5f, 0);
    p.root_position[0] += 0.3f;
    CHECK_OK(rc_character_set_target_pose(c, &p));
    CHECK_OK(rc_world_step(w, 1.0f / 60.0f, NULL));
    CHECK_OK(rc_character_get_body_transforms(c, after, RC_BODY_COUNT, &n));
    CHECK_NEAR(after[RC_BODY_PELVIS].position[0] - before[RC_BODY_PELVIS].position[0], 0.3, 1e-5);
    CHECK_NEAR(after[RC_BODY_R_FOOT].position[0] - before[RC_BODY_R_FOOT].position[0], 0.3, 1e-5);
    CHECK_NEAR(after[RC_BODY_R_FOOT].position[1], before[RC_BODY_R_FOOT].position[1], 1e-5);
    /* hip flexed forward and knee bent: the left foot is lifted and behind the knee */
    CHECK(after[RC_BODY_L_FOOT].position[1] > before[RC_BODY_L_FOOT].position[1] + 0.05f);
    CHECK(after[RC_BODY_L_SHIN].position[2] > before[RC_BODY_L_SHIN].position[2]);
    CHECK_OK(rc_world_destroy(w));
}

static void test_velocity_carries_into_physics(void)
{
    rc_world_id w = scene_world(0, 0.0f); /* no gravity, no ground: pure carry-over */
    rc_character_id c = scene_character(w, 0, 0, 0);
    rc_pose p;
    CHECK_OK(rc_character_get_pose(c, &p));
    const float speed = 1.2f, dt = 1.0f / 60.0f;
    for (int i = 0; i < 30; ++i) {
        p.root_position[2] += speed * dt;
        CHECK_OK(rc_character_set_target_pose(c, &p));
        CHECK_OK(rc_world_step(w, dt, NULL));
    }
    CHECK_OK(rc_character_activate(c, 0));
    CHECK_OK(rc_world_step(w, dt, NULL));
    rc_character_state st = scene_state(c);
    CHECK(st.phase == RC_PHASE_REACTING);
    CHECK_NEAR(st.com_velocity[2], speed, 0.02);
    CHECK_NEAR(st.com_velocity[0], 0.0, 0.02);
    CHECK_OK(rc_world_destroy(w));
}

static void test_animation_jump_is_not_a_velocity(void)
{
    /* A clip that jumps (a loop seam, a teleport) must not fling the bodies: the jump frame keeps
     * the previous velocity; and a motion that starts with a jump (the first frame of a clip far
     * from the bind pose) still carries its steady speed a few frames later. */
    for (int variant = 0; variant < 2; ++variant) {
        rc_world_id w = scene_world(0, 0.0f);
        rc_character_id c = scene_character(w, 0, 0, 0);
        rc_pose p;
        CHECK_OK(rc_character_get_pose(c, &p));
        const float speed = 3.0f, dt = 1.0f / 60.0f;
        if (variant == 1) p.root_position[2] += 4.0f; /* the clip starts 4 m away */
        for (int i = 0; i < 20; ++i) {
            p.root_position[2] += speed * dt;
            if (variant == 0 && i == 19) p.root_position[0] += 2.0f; /* a seam right before the push */
            CHECK_OK(rc_character_set_target_pose(c, &p));
            CHECK_OK(rc_world_step(w, dt, NULL));
        }
        CHECK_OK(rc_character_activate(c, 0));
        rc_character_state st = scene_state(c);
        CHECK_MSG(fabsf(st.com_velocity[2] - speed) < 0.1f && fabsf(st.com_velocity[0]) < 0.1f,
                  "variant %d: velocity (%g, %g) after activation, animation speed %g", variant,
                  (double)st.com_velocity[0], (double)st.com_velocity[2], (double)speed);
        CHECK_OK(rc_world_destroy(w));
    }
}

static void test_alignment_after_recovery(void)
{
    /* After a push that takes steps and recovers, the animation is re-aligned around the planted
     * foot: the output root is the target's moved by the alignment, which the engine can read
     * and clear once it has moved its own root there. */
    rc_world_id w = scene_world(1, -9.81f);
    rc_character_id c = scene_character(w, 0, 0, 0);
    rc_transform a;
    CHECK_OK(rc_character_get_alignment(c, &a));
    CHECK(a.position[0] == 0 && a.position[2] == 0 && a.rotation[3] == 1.0f);
    rc_pose target;
    CHECK_OK(rc_character_get_pose(c, &target));
    float f[3] = {0, 0, 600.0f};
    CHECK_OK(rc_character_apply_force(c, RC_BODY_CHEST, f, NULL, RC_SPACE_WORLD, 0.1f));
    int back = 0;
    for (int i = 0; i < 480 && !back; ++i) {
        CHECK_OK(rc_world_step(w, 1.0f / 60.0f, NULL));
        back = scene_state(c).phase == RC_PHASE_KINEMATIC;
    }
    CHECK(back);
    rc_character_state st = scene_state(c);
    CHECK(st.step_count >= 1);
    CHECK_OK(rc_character_get_alignment(c, &a));
    float moved = hypotf(a.position[0], a.position[2]);
    CHECK_MSG(moved > 0.05f, "aligned only %g m after %d steps", (double)moved, (int)st.step_count);
    rc_pose out;
    CHECK_OK(rc_character_get_pose(c, &out));
    float dz = out.root_position[2] - target.root_position[2];
    CHECK(dz > 0.05f);                              /* it stands where it stepped to */
    CHECK_NEAR(st.root_offset[2], dz, 1e-4);        /* and the state says so */
    /* the engine moves its root there and clears the alignment */
    rc_transform id = {{0, 0, 0}, {0, 0, 0, 1}};
    CHECK_OK(rc_character_set_alignment(c, &id));
    target.root_position[2] += dz;
    CHECK_OK(rc_character_set_target_pose(c, &target));
    CHECK_OK(rc_world_step(w, 1.0f / 60.0f, NULL));
    CHECK_OK(rc_character_get_pose(c, &out));
    CHECK_NEAR(out.root_position[2], target.root_position[2], 1e-5);
    /* bad input */
    CHECK_RC(RC_ERR_NULL_ARGUMENT, rc_character_set_alignment(c, NULL));
    CHECK_RC(RC_ERR_NULL_ARGUMENT, rc_character_get_alignment(c, NULL));
    rc_transform bad = id;
    bad.position[1] = NAN;
    CHECK_RC(RC_ERR_NOT_FINITE, rc_character_set_alignment(c, &bad));
    bad = id;
    bad.rotation[3] = 0;
    CHECK_RC(RC_ERR_INVALID_ARGUMENT, rc_character_set_alignment(c, &bad));
    rc_character_id dead = {c.index1 + 50, 9};
    CHECK_RC(RC_ERR_INVALID_HANDLE, rc_character_get_alignment(dead, &a));
    CHECK_OK(rc_world_destroy(w));
}

static void test_posture_held_in_physics(void)
{
    /* Without gravity the PD drives (eq. 2) hold the pre-force posture, joint by joint. */
    rc_world_id w = scene_world(0, 0.0f);
    rc_character_id c = scene_character(w, 0, 0, 0);
    rc_pose p;
    CHECK_OK(rc_character_get_pose(c, &p));
    scene_set_joint(&p, RC_JOINT_L_KNEE, 0.8f, 0);
    scene_set_joint(&p, RC_JOINT_R_HIP, -0.4f, -0.2f);
    scene_set_joint(&p, RC_JOINT_L_SHOULDER, -0.6f, -0.5f);
    scene_set_joint(&p, RC_JOINT_R_ELBOW, 1.0f, 0);
    scene_set_joint(&p, RC_JOINT_NECK, 0.2f, 0.5f);
    scene_set_joint(&p, RC_JOINT_L_ANKLE, 0.3f, 0.2f);
    CHECK_OK(rc_character_set_target_pose(c, &p));
    /* two frames: the first moves to the pose, the second holds it (zero velocity) */
    CHECK_OK(rc_world_step(w, 1.0f / 60.0f, NULL));
    CHECK_OK(rc_world_step(w, 1.0f / 60.0f, NULL));
    CHECK_OK(rc_character_activate(c, 0));
    /* half a second (about eight time constants kv/kp of the drives): with no ground under it
     * the reaction controller treats the character as airborne and lets it go limp after 0.6 s */
    scene_run(w, 0.5f);
    CHECK(scene_state(c).phase == RC_PHASE_REACTING);
    rc_pose out;
    CHECK_OK(rc_character_get_pose(c, &out));
    float want[RC_JOINT_COUNT][2], got[RC_JOINT_COUNT][2];
    scene_joint_angles(&p, want);
    scene_joint_angles(&out, got);
    for (int j = 0; j < RC_JOINT_COUNT; ++j)
        for (int k = 0; k < rc_joint_dof(j); ++k)
            CHECK_MSG(fabsf(got[j][k] - want[j][k]) < 0.02f, "%s axis %d: %g vs %g", rc_joint_name(j), k,
                      (double)got[j][k], (double)want[j][k]);
    CHECK_OK(rc_world_destroy(w));
}

static void test_animation_jump_does_not_move_the_step(void)
{
    /* The stepping controller plans against the animation's COM velocity (eq. 3/4 see the body's
     * velocity relative to it). A target that jumps 1 m sideways in one frame while the body
     * steps (an engine snapping its animation) is no velocity of the animation: the step's target
     * stays where the push sends it. On 4d3c2cc that frame's 60 m/s threw the target 0.24 m
     * toward the jump. */
    rc_world_id w = scene_world(1, -9.81f);
    rc_character_id c = scene_character(w, 0, 0, 0);
    rc_pose p;
    CHECK_OK(rc_character_get_pose(c, &p));
    const float dt = 1.0f / 60.0f;
    for (int i = 0; i < 10; ++i) {
        CHECK_OK(rc_character_set_target_pose(c, &p));
        CHECK_OK(rc_world_step(w, dt, NULL));
    }
    const float impulse[3] = {0.0f, 0.0f, 60.0f}; /* from behind */
    CHECK_OK(rc_character_apply_impulse(c, RC_BODY_CHEST, impulse, NULL, RC_SPACE_WORLD));
    float before[3] = {0, 0, 0}, worst = 0.0f;
    int stepping_at_jump = 0;
    for (int i = 0; i < 30; ++i) {
        if (i == 12) p.root_position[0] += 1.0f; /* the jump, then the animation stays there */
        CHECK_OK(rc_character_set_target_pose(c, &p));
        CHECK_OK(rc_world_step(w, dt, NULL));
        rc_character_state st = scene_state(c);
        if (i == 11) {
            memcpy(before, st.foot_target, sizeof before);
            stepping_at_jump = st.phase == RC_PHASE_REACTING && st.step_phase != RC_STEP_NONE;
        }
        if (i >= 12 && i <= 14 && st.step_phase != RC_STEP_NONE) {
            float dx = st.foot_target[0] - before[0];
            if (fabsf(dx) > worst) worst = fabsf(dx);
        }
    }
    printf("step target across a 1 m jump of the animation: moved %.3f m sideways (stepping at the jump: %d)\n",
           (double)worst, stepping_at_jump);
    CHECK(stepping_at_jump);
    CHECK_MSG(worst < 0.1f, "the step's target moved %.2f m with the animation's jump", (double)worst);
    CHECK_OK(rc_world_destroy(w));
}

int main(void)
{
    test_pass_through_exact();
    test_repeated_joints();
    test_bodies_follow();
    test_velocity_carries_into_physics();
    test_animation_jump_is_not_a_velocity();
    test_animation_jump_does_not_move_the_step();
    test_alignment_after_recovery();
    test_posture_held_in_physics();
    return test_finish("test_kinematic");
}
