/* The ABI layout the bindings rely on: sizes and offsets reported by the library equal the
 * compiler's, the body/joint tables are consistent, the defaults validate. */
#include <stddef.h>

#include "test_util.h"

#define SIZE(S) CHECK_MSG(rc_struct_size(#S) == (int32_t)sizeof(S), "%s: %d vs %d", #S, (int)rc_struct_size(#S), (int)sizeof(S))
#define OFF(S, F) CHECK_MSG(rc_struct_offset(#S, #F) == (int32_t)offsetof(S, F), "%s.%s", #S, #F)

int main(void)
{
    SIZE(rc_world_id); SIZE(rc_character_id); SIZE(rc_motion_id); SIZE(rc_transform); SIZE(rc_pose);
    SIZE(rc_world_def); SIZE(rc_proportions); SIZE(rc_params); SIZE(rc_character_def); SIZE(rc_assist);
    SIZE(rc_character_state); SIZE(rc_event);
    OFF(rc_pose, foot_contact); OFF(rc_pose, joint_rotations); OFF(rc_world_def, seed);
    OFF(rc_world_def, thread_count); OFF(rc_character_def, params); OFF(rc_character_def, user_data);
    OFF(rc_params, capture_margin); OFF(rc_params, max_torque); OFF(rc_character_state, assist);
    OFF(rc_character_state, root_yaw_offset); OFF(rc_event, time); OFF(rc_event, position);
    /* 0.3: the task callbacks, pointer-aligned after the 0.2 block */
    OFF(rc_world_def, contact_event_impulse); OFF(rc_world_def, enqueue_task); OFF(rc_world_def, finish_task);
    OFF(rc_world_def, user_task_context);
    CHECK(offsetof(rc_world_def, enqueue_task) % sizeof(void*) == 0);
    CHECK(offsetof(rc_world_def, enqueue_task) >= offsetof(rc_world_def, contact_event_impulse) + sizeof(float));
    CHECK(offsetof(rc_world_def, finish_task) == offsetof(rc_world_def, enqueue_task) + sizeof(void*));
    CHECK(offsetof(rc_world_def, user_task_context) == offsetof(rc_world_def, finish_task) + sizeof(void*));
    CHECK(sizeof(rc_world_def) == offsetof(rc_world_def, user_task_context) + sizeof(void*));
    CHECK(rc_struct_size("no_such_struct") == -1);
    CHECK(rc_struct_offset("rc_pose", "no_such_field") == -1);
    CHECK(rc_struct_size(NULL) == -1);

    /* The skeleton tables. */
    CHECK(rc_body_parent(RC_BODY_PELVIS) == -1);
    for (int b = 1; b < RC_BODY_COUNT; ++b) CHECK(rc_body_parent(b) >= 0 && rc_body_parent(b) < b);
    CHECK(rc_body_parent(RC_BODY_COUNT) == -1 && rc_body_parent(-1) == -1);
    CHECK(strcmp(rc_body_name(RC_BODY_R_FOOT), "right_foot") == 0 && rc_body_name(99)[0] == '\0');
    CHECK(strcmp(rc_joint_name(RC_JOINT_L_KNEE), "left_knee") == 0 && rc_joint_name(-1)[0] == '\0');
    int dof2 = 0;
    for (int j = 0; j < RC_JOINT_COUNT; ++j) {
        CHECK(rc_joint_dof(j) == 1 || rc_joint_dof(j) == 2);
        dof2 += rc_joint_dof(j) == 2;
        float lim[4];
        CHECK_OK(rc_joint_limits(j, lim));
        CHECK(lim[0] <= lim[1] && lim[2] <= lim[3]);
    }
    CHECK(dof2 == 7); /* neck, 2 shoulders, 2 hips, 2 ankles (Table 1) */
    float lim[4];
    CHECK_OK(rc_joint_limits(RC_JOINT_R_KNEE, lim));
    CHECK_NEAR(lim[1], 160.0 * 3.14159265 / 180.0, 1e-4);
    CHECK_RC(RC_ERR_INVALID_ARGUMENT, rc_joint_limits(RC_JOINT_COUNT, lim));
    int32_t b = -1;
    CHECK_OK(rc_body_from_name("belly", &b));
    CHECK(b == RC_BODY_ABDOMEN);
    CHECK_OK(rc_body_from_name("right_shoulder", &b));
    CHECK(b == RC_BODY_R_UPPER_ARM);
    for (int i = 0; i < RC_BODY_COUNT; ++i) {
        CHECK_OK(rc_body_from_name(rc_body_name(i), &b));
        CHECK(b == i);
    }
    CHECK_RC(RC_ERR_UNKNOWN_NAME, rc_body_from_name("tail", &b));

    /* Defaults carry their sizes. */
    rc_world_def wd = rc_default_world_def();
    rc_character_def cd = rc_default_character_def();
    rc_params p = rc_default_params();
    CHECK(wd.struct_size == sizeof wd && cd.struct_size == sizeof cd && p.struct_size == sizeof p);
    CHECK(wd.thread_count == 1 && wd.enqueue_task == NULL && wd.finish_task == NULL && wd.user_task_context == NULL);
    {
        /* a def from the 0.2 header (no task callbacks) is accepted; the callbacks take their defaults */
        rc_world_def old = rc_default_world_def();
        old.struct_size = (uint32_t)offsetof(rc_world_def, enqueue_task);
        old.enqueue_task = (rc_enqueue_task_fn*)(uintptr_t)1; /* beyond its struct_size: never read */
        rc_world_id ow;
        CHECK_OK(rc_world_create(&old, &ow));
        CHECK_OK(rc_world_step(ow, 1.0f / 60.0f, NULL));
        CHECK_OK(rc_world_destroy(ow));
    }
    CHECK(cd.params.struct_size == sizeof p);
    rc_proportions pr;
    CHECK_OK(rc_resolve_proportions(&cd, &pr));
    CHECK_NEAR(pr.pelvis_height, pr.thigh + pr.shin + pr.ankle_height, 1e-5);
    CHECK(pr.pelvis_height > 0.8f && pr.pelvis_height < 1.0f);
    rc_pose bind;
    CHECK_OK(rc_bind_pose(1.75f, &bind));
    CHECK(bind.root_rotation[3] == 1.0f && bind.foot_contact[0] == RC_CONTACT_ON);

    /* Masses add up to the character's mass, for any mass and height. */
    rc_world_id w;
    CHECK_OK(rc_world_create(&wd, &w));
    float masses[2][3] = {{70, 1.75f, 0}, {45, 1.5f, 0}};
    for (int m = 0; m < 2; ++m) {
        cd.mass = masses[m][0];
        cd.height = masses[m][1];
        rc_character_id c;
        CHECK_OK(rc_character_create(w, &cd, &c));
        float ms[RC_BODY_COUNT];
        int32_t n = 0;
        CHECK_OK(rc_character_get_body_masses(c, NULL, 0, &n));
        CHECK(n == RC_BODY_COUNT);
        CHECK_OK(rc_character_get_body_masses(c, ms, RC_BODY_COUNT, &n));
        double sum = 0;
        for (int i = 0; i < n; ++i) sum += ms[i];
        CHECK_NEAR(sum, masses[m][0], 1e-3 * masses[m][0]);
        float ext[3 * RC_BODY_COUNT];
        CHECK_OK(rc_character_get_body_sizes(c, ext, RC_BODY_COUNT, &n));
        rc_transform t[RC_BODY_COUNT];
        CHECK_OK(rc_character_get_body_transforms(c, t, RC_BODY_COUNT, &n));
        /* head top is at the height; soles at the ground */
        float top = t[RC_BODY_HEAD].position[1] + ext[3 * RC_BODY_HEAD + 1];
        float sole = t[RC_BODY_L_FOOT].position[1] - ext[3 * RC_BODY_L_FOOT + 1];
        CHECK_NEAR(top, masses[m][1], 0.01 * masses[m][1]);
        CHECK_NEAR(sole, 0.0, 1e-4);
    }
    CHECK_OK(rc_world_destroy(w));
    return test_finish("test_abi");
}
