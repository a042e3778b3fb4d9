/* Every bad argument of every function gets its specific code and a message, and the world
 * is still usable afterwards (it steps and a character in it still reacts). */
#include <float.h>

#include "test_util.h"

static rc_world_id g_world;
static rc_character_id g_char;

#define BAD(code, call)                                                            \
    do {                                                                           \
        CHECK_RC(code, call);                                                      \
        CHECK_MSG(rc_last_error()[0] != '\0', "no message after %s", #call);      \
    } while (0)

static void* bad_enqueue(rc_task_fn* task, int32_t n, int32_t min_range, void* ctx, void* user)
{
    (void)min_range, (void)user;
    task(0, n, 0, ctx);
    return NULL;
}

static void world_defs(void)
{
    rc_world_id w;
    rc_world_def d;
    const float nan = NAN, inf = INFINITY;
    BAD(RC_ERR_NULL_ARGUMENT, rc_world_create(NULL, &w));
    d = rc_default_world_def();
    BAD(RC_ERR_NULL_ARGUMENT, rc_world_create(&d, NULL));
    d.struct_size = 0;
    BAD(RC_ERR_BAD_DEF, rc_world_create(&d, &w));
    CHECK(w.index1 == 0); /* null on failure */
    d = rc_default_world_def(); d.struct_size = 9999;
    BAD(RC_ERR_BAD_DEF, rc_world_create(&d, &w));
    d = rc_default_world_def(); d.gravity[1] = nan;
    BAD(RC_ERR_NOT_FINITE, rc_world_create(&d, &w));
    d = rc_default_world_def(); d.gravity[0] = 5000;
    BAD(RC_ERR_INVALID_ARGUMENT, rc_world_create(&d, &w));
    d = rc_default_world_def(); d.substep = 0;
    BAD(RC_ERR_INVALID_ARGUMENT, rc_world_create(&d, &w));
    d = rc_default_world_def(); d.substep = inf;
    BAD(RC_ERR_NOT_FINITE, rc_world_create(&d, &w));
    d = rc_default_world_def(); d.max_substeps = 0;
    BAD(RC_ERR_INVALID_ARGUMENT, rc_world_create(&d, &w));
    d = rc_default_world_def(); d.solver_iterations = -3;
    BAD(RC_ERR_INVALID_ARGUMENT, rc_world_create(&d, &w));
    d = rc_default_world_def(); d.solver_sor = 3;
    BAD(RC_ERR_INVALID_ARGUMENT, rc_world_create(&d, &w));
    d = rc_default_world_def(); d.erp = -0.1f;
    BAD(RC_ERR_INVALID_ARGUMENT, rc_world_create(&d, &w));
    d = rc_default_world_def(); d.cfm = 2;
    BAD(RC_ERR_INVALID_ARGUMENT, rc_world_create(&d, &w));
    d = rc_default_world_def(); d.contact_cfm = nan;
    BAD(RC_ERR_NOT_FINITE, rc_world_create(&d, &w));
    d = rc_default_world_def(); d.ground_enabled = 2;
    BAD(RC_ERR_INVALID_ARGUMENT, rc_world_create(&d, &w));
    d = rc_default_world_def(); d.ground_friction = -1;
    BAD(RC_ERR_INVALID_ARGUMENT, rc_world_create(&d, &w));
    d = rc_default_world_def(); d.thread_count = 65;
    BAD(RC_ERR_INVALID_ARGUMENT, rc_world_create(&d, &w));
    d = rc_default_world_def(); d.thread_count = -2;
    BAD(RC_ERR_INVALID_ARGUMENT, rc_world_create(&d, &w));
    d = rc_default_world_def(); d.thread_count = 2; d.enqueue_task = bad_enqueue; /* no finish_task */
    BAD(RC_ERR_INVALID_ARGUMENT, rc_world_create(&d, &w));
}

static void world_calls(void)
{
    const float nan = NAN;
    rc_world_id dead = {g_world.index1 + 100, 1};
    int32_t n;
    double t;
    BAD(RC_ERR_INVALID_ARGUMENT, rc_world_step(g_world, -0.1f, NULL));
    BAD(RC_ERR_INVALID_ARGUMENT, rc_world_step(g_world, 11.0f, NULL));
    BAD(RC_ERR_NOT_FINITE, rc_world_step(g_world, nan, &n));
    CHECK(n == 0);
    BAD(RC_ERR_INVALID_HANDLE, rc_world_step(dead, 0.01f, NULL));
    BAD(RC_ERR_NULL_ARGUMENT, rc_world_get_time(g_world, NULL));
    BAD(RC_ERR_INVALID_HANDLE, rc_world_get_time(dead, &t));
    BAD(RC_ERR_NULL_ARGUMENT, rc_world_set_gravity(g_world, NULL));
    float g[3] = {0, nan, 0};
    BAD(RC_ERR_NOT_FINITE, rc_world_set_gravity(g_world, g));
    g[1] = -2000;
    BAD(RC_ERR_INVALID_ARGUMENT, rc_world_set_gravity(g_world, g));
    BAD(RC_ERR_NULL_ARGUMENT, rc_world_get_character_count(g_world, NULL));
    BAD(RC_ERR_NULL_ARGUMENT, rc_worlds_step(NULL, 1, 0.01f, NULL));
    BAD(RC_ERR_INVALID_ARGUMENT, rc_worlds_step(&g_world, -1, 0.01f, NULL));
    rc_world_id two[2] = {g_world, dead};
    int32_t failed = 7;
    BAD(RC_ERR_INVALID_HANDLE, rc_worlds_step(two, 2, 0.01f, &failed));
    CHECK(failed == 1);
}

static void character_defs(void)
{
    rc_character_id c;
    rc_character_def d;
    const float nan = NAN;
    BAD(RC_ERR_NULL_ARGUMENT, rc_character_create(g_world, NULL, &c));
    d = rc_default_character_def();
    BAD(RC_ERR_NULL_ARGUMENT, rc_character_create(g_world, &d, NULL));
    rc_world_id dead = {0, 0};
    BAD(RC_ERR_INVALID_HANDLE, rc_character_create(dead, &d, &c));
    d.struct_size = 4;
    BAD(RC_ERR_BAD_DEF, rc_character_create(g_world, &d, &c));
    d = rc_default_character_def(); d.params.struct_size = 0;
    BAD(RC_ERR_BAD_DEF, rc_character_create(g_world, &d, &c));
    d = rc_default_character_def(); d.height = 0.1f;
    BAD(RC_ERR_INVALID_ARGUMENT, rc_character_create(g_world, &d, &c));
    d = rc_default_character_def(); d.height = nan;
    BAD(RC_ERR_NOT_FINITE, rc_character_create(g_world, &d, &c));
    d = rc_default_character_def(); d.mass = 1;
    BAD(RC_ERR_INVALID_ARGUMENT, rc_character_create(g_world, &d, &c));
    d = rc_default_character_def(); d.position[2] = nan;
    BAD(RC_ERR_NOT_FINITE, rc_character_create(g_world, &d, &c));
    d = rc_default_character_def(); d.position[0] = 1e7f;
    BAD(RC_ERR_INVALID_ARGUMENT, rc_character_create(g_world, &d, &c));
    d = rc_default_character_def(); d.foot_friction = -1;
    BAD(RC_ERR_INVALID_ARGUMENT, rc_character_create(g_world, &d, &c));
    d = rc_default_character_def(); d.self_collision = 5;
    BAD(RC_ERR_INVALID_ARGUMENT, rc_character_create(g_world, &d, &c));
    d = rc_default_character_def(); d.proportions.thigh = -0.3f;
    BAD(RC_ERR_INVALID_ARGUMENT, rc_character_create(g_world, &d, &c));
    d = rc_default_character_def(); d.proportions.thigh = 1.9f; /* legs no longer match pelvis height */
    d.proportions.pelvis_height = 0.9f;
    BAD(RC_ERR_INVALID_ARGUMENT, rc_character_create(g_world, &d, &c));
    d = rc_default_character_def(); d.proportions.heel = 0.5f;
    BAD(RC_ERR_INVALID_ARGUMENT, rc_character_create(g_world, &d, &c));
    d = rc_default_character_def(); d.params.kp[3] = -1;
    BAD(RC_ERR_INVALID_ARGUMENT, rc_character_create(g_world, &d, &c));
    d = rc_default_character_def(); d.params.c_v = nan;
    BAD(RC_ERR_NOT_FINITE, rc_character_create(g_world, &d, &c));
    d = rc_default_character_def(); d.params.placement = 7;
    BAD(RC_ERR_INVALID_ARGUMENT, rc_character_create(g_world, &d, &c));
    d = rc_default_character_def(); d.params.max_steps = -1;
    BAD(RC_ERR_INVALID_ARGUMENT, rc_character_create(g_world, &d, &c));
    d = rc_default_character_def(); d.params.fall_tilt = 0;
    BAD(RC_ERR_INVALID_ARGUMENT, rc_character_create(g_world, &d, &c));
    d = rc_default_character_def(); d.params.leg_clearance = -0.01f;
    BAD(RC_ERR_INVALID_ARGUMENT, rc_character_create(g_world, &d, &c));
    d = rc_default_character_def(); d.params.leg_clearance = 0.5f;
    BAD(RC_ERR_INVALID_ARGUMENT, rc_character_create(g_world, &d, &c));
    rc_proportions pr;
    BAD(RC_ERR_NULL_ARGUMENT, rc_resolve_proportions(NULL, &pr));
    d = rc_default_character_def();
    BAD(RC_ERR_NULL_ARGUMENT, rc_resolve_proportions(&d, NULL));
    /* an older caller's def: params with a smaller struct_size still works (defaults fill in) */
    d = rc_default_character_def();
    d.params.struct_size = (uint32_t)offsetof(rc_params, c_f);
    CHECK_OK(rc_character_create(g_world, &d, &c));
    rc_params got;
    CHECK_OK(rc_character_get_params(c, &got));
    CHECK(got.struct_size == sizeof got && got.c_v == rc_default_params().c_v);
    CHECK_OK(rc_character_destroy(c));
}

static void character_calls(void)
{
    const float nan = NAN;
    rc_character_id dead = {g_char.index1 + 1000, 3};
    rc_pose pose;
    CHECK_OK(rc_character_get_pose(g_char, &pose));
    BAD(RC_ERR_NULL_ARGUMENT, rc_character_set_target_pose(g_char, NULL));
    BAD(RC_ERR_INVALID_HANDLE, rc_character_set_target_pose(dead, &pose));
    rc_pose p = pose; p.root_position[1] = nan;
    BAD(RC_ERR_NOT_FINITE, rc_character_set_target_pose(g_char, &p));
    p = pose; p.root_position[0] = 1e8f;
    BAD(RC_ERR_INVALID_ARGUMENT, rc_character_set_target_pose(g_char, &p));
    p = pose; p.root_rotation[0] = p.root_rotation[1] = p.root_rotation[2] = p.root_rotation[3] = 0;
    BAD(RC_ERR_INVALID_ARGUMENT, rc_character_set_target_pose(g_char, &p));
    p = pose; p.joint_rotations[5][2] = INFINITY;
    BAD(RC_ERR_NOT_FINITE, rc_character_set_target_pose(g_char, &p));
    p = pose; memset(p.joint_rotations[7], 0, sizeof p.joint_rotations[7]);
    BAD(RC_ERR_INVALID_ARGUMENT, rc_character_set_target_pose(g_char, &p));
    p = pose; p.foot_contact[1] = 3;
    BAD(RC_ERR_INVALID_ARGUMENT, rc_character_set_target_pose(g_char, &p));
    BAD(RC_ERR_NULL_ARGUMENT, rc_characters_set_target_poses(NULL, &pose, 1));
    BAD(RC_ERR_INVALID_ARGUMENT, rc_characters_set_target_poses(&g_char, &pose, -2));
    BAD(RC_ERR_NULL_ARGUMENT, rc_character_get_pose(g_char, NULL));
    BAD(RC_ERR_NULL_ARGUMENT, rc_characters_get_poses(&g_char, NULL, 1));

    rc_transform t[RC_BODY_COUNT];
    int32_t n = 0;
    BAD(RC_ERR_NULL_ARGUMENT, rc_character_get_body_transforms(g_char, t, RC_BODY_COUNT, NULL));
    BAD(RC_ERR_BUFFER_TOO_SMALL, rc_character_get_body_transforms(g_char, t, 3, &n));
    CHECK(n == RC_BODY_COUNT); /* the count is reported even when too small */
    BAD(RC_ERR_NULL_ARGUMENT, rc_character_get_body_transforms(g_char, NULL, 5, &n));
    BAD(RC_ERR_INVALID_HANDLE, rc_character_get_body_transforms(dead, t, RC_BODY_COUNT, &n));
    float buf[3 * RC_BODY_COUNT];
    BAD(RC_ERR_BUFFER_TOO_SMALL, rc_character_get_body_sizes(g_char, buf, 2, &n));
    BAD(RC_ERR_BUFFER_TOO_SMALL, rc_character_get_body_masses(g_char, buf, 13, &n));

    float f[3] = {0, 0, 100};
    float bad[3] = {0, nan, 0};
    float pt[3] = {0, 1, 0};
    BAD(RC_ERR_NULL_ARGUMENT, rc_character_apply_force(g_char, 0, NULL, NULL, RC_SPACE_WORLD, 0.1f));
    BAD(RC_ERR_INVALID_ARGUMENT, rc_character_apply_force(g_char, RC_BODY_COUNT, f, NULL, RC_SPACE_WORLD, 0.1f));
    BAD(RC_ERR_INVALID_ARGUMENT, rc_character_apply_force(g_char, -1, f, NULL, RC_SPACE_WORLD, 0.1f));
    BAD(RC_ERR_NOT_FINITE, rc_character_apply_force(g_char, 0, bad, NULL, RC_SPACE_WORLD, 0.1f));
    BAD(RC_ERR_NOT_FINITE, rc_character_apply_force(g_char, 0, f, bad, RC_SPACE_WORLD, 0.1f));
    BAD(RC_ERR_INVALID_ARGUMENT, rc_character_apply_force(g_char, 0, f, pt, 9, 0.1f));
    BAD(RC_ERR_INVALID_ARGUMENT, rc_character_apply_force(g_char, 0, f, NULL, RC_SPACE_WORLD, 0.0f));
    BAD(RC_ERR_INVALID_ARGUMENT, rc_character_apply_force(g_char, 0, f, NULL, RC_SPACE_WORLD, 100.0f));
    BAD(RC_ERR_NOT_FINITE, rc_character_apply_force(g_char, 0, f, NULL, RC_SPACE_WORLD, nan));
    float huge[3] = {1e9f, 0, 0};
    BAD(RC_ERR_INVALID_ARGUMENT, rc_character_apply_force(g_char, 0, huge, NULL, RC_SPACE_WORLD, 0.1f));
    BAD(RC_ERR_INVALID_ARGUMENT, rc_character_apply_impulse(g_char, 0, huge, NULL, RC_SPACE_WORLD));
    BAD(RC_ERR_NULL_ARGUMENT, rc_character_apply_impulse(g_char, 0, NULL, NULL, RC_SPACE_WORLD));
    BAD(RC_ERR_INVALID_HANDLE, rc_character_apply_impulse(dead, 0, f, NULL, RC_SPACE_WORLD));
    rc_character_state st;
    CHECK_OK(rc_character_get_state(g_char, &st));
    CHECK(st.phase == RC_PHASE_KINEMATIC); /* none of the bad pushes switched it */

    BAD(RC_ERR_INVALID_ARGUMENT, rc_character_activate(g_char, 3));
    BAD(RC_ERR_INVALID_HANDLE, rc_character_reset(dead));
    BAD(RC_ERR_NULL_ARGUMENT, rc_character_get_state(g_char, NULL));
    BAD(RC_ERR_NULL_ARGUMENT, rc_character_get_params(g_char, NULL));
    BAD(RC_ERR_NULL_ARGUMENT, rc_character_set_params(g_char, NULL));
    rc_params prm = rc_default_params();
    prm.head_force_max = -5;
    BAD(RC_ERR_INVALID_ARGUMENT, rc_character_set_params(g_char, &prm));
    prm = rc_default_params(); prm.struct_size = 1;
    BAD(RC_ERR_BAD_DEF, rc_character_set_params(g_char, &prm));
    rc_event ev[4];
    BAD(RC_ERR_NULL_ARGUMENT, rc_character_poll_events(g_char, ev, 4, NULL));
    BAD(RC_ERR_NULL_ARGUMENT, rc_character_poll_events(g_char, NULL, 4, &n));
    BAD(RC_ERR_INVALID_ARGUMENT, rc_character_poll_events(g_char, ev, -1, &n));
    uint32_t ud;
    BAD(RC_ERR_NULL_ARGUMENT, rc_character_get_user_data(g_char, NULL));
    BAD(RC_ERR_INVALID_HANDLE, rc_character_get_user_data(dead, &ud));
    rc_world_id wo;
    BAD(RC_ERR_NULL_ARGUMENT, rc_character_get_world(g_char, NULL));
    BAD(RC_ERR_INVALID_HANDLE, rc_character_get_world(dead, &wo));
    int32_t body;
    BAD(RC_ERR_NULL_ARGUMENT, rc_body_from_name(NULL, &body));
    BAD(RC_ERR_NULL_ARGUMENT, rc_body_from_name("head", NULL));
    BAD(RC_ERR_NULL_ARGUMENT, rc_bind_pose(1.7f, NULL));
    BAD(RC_ERR_INVALID_ARGUMENT, rc_bind_pose(40.0f, &pose));
    BAD(RC_ERR_NULL_ARGUMENT, rc_joint_limits(0, NULL));
}

int main(void)
{
    rc_world_def wd = rc_default_world_def();
    CHECK_OK(rc_world_create(&wd, &g_world));
    rc_character_def cd = rc_default_character_def();
    CHECK_OK(rc_character_create(g_world, &cd, &g_char));
    world_defs();
    world_calls();
    character_defs();
    character_calls();

    /* Still usable: steps, and a real push makes the character react and stay finite. */
    int32_t n = 0;
    CHECK_OK(rc_world_step(g_world, 0.1f, &n));
    CHECK(n == 48);
    float f[3] = {0, 0, 200};
    CHECK_OK(rc_character_apply_force(g_char, RC_BODY_CHEST, f, NULL, RC_SPACE_WORLD, 0.1f));
    for (int i = 0; i < 30; ++i) CHECK_OK(rc_world_step(g_world, 1.0f / 60.0f, NULL));
    rc_character_state st;
    CHECK_OK(rc_character_get_state(g_char, &st));
    CHECK(st.phase != RC_PHASE_KINEMATIC);
    CHECK(isfinite(st.com[0]) && isfinite(st.com[1]) && isfinite(st.com[2]));
    CHECK_OK(rc_world_destroy(g_world));
    return test_finish("test_bad_input");
}
