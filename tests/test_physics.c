/* Physics mode: joint limits hold under large forces, a small impulse stays finite and calm,
 * a large push ends FALLEN, tilt beyond the threshold falls, and non-finite state is reset. */
#include "test_scene.h"

#define DEG2RAD 0.017453292519943295f

/* Largest violation (rad) of any joint limit in a pose. */
static float limit_violation(const rc_pose* p, int* worst_joint)
{
    float a[RC_JOINT_COUNT][2], worst = 0;
    scene_joint_angles(p, a);
    for (int j = 0; j < RC_JOINT_COUNT; ++j) {
        float lim[4];
        rc_joint_limits(j, lim);
        for (int k = 0; k < rc_joint_dof(j); ++k) {
            float over = fmaxf(lim[2 * k] - a[j][k], a[j][k] - lim[2 * k + 1]);
            if (over > worst) worst = over, *worst_joint = j;
        }
    }
    return worst;
}

static void test_joint_limits_hold(void)
{
    /* Each limb is pulled, one at a time, with a force of many times its weight toward and past
     * the end of its range, standing on the ground under gravity. ODE's stops act once a joint
     * is past them, so a joint may overshoot by its rate times one substep; the hold afterwards
     * must be tight. */
    const struct { int body; float f[3]; const char* what; } pulls[] = {
        {RC_BODY_L_FOREARM, {0, 0, -1500}, "elbow hyperextension"},
        {RC_BODY_R_FOREARM, {0, 1500, 1500}, "elbow flexion"},
        {RC_BODY_L_SHIN, {0, 0, 1500}, "knee hyperextension"},
        {RC_BODY_R_SHIN, {0, 1500, -1500}, "knee flexion"},
        {RC_BODY_L_THIGH, {1500, 0, 0}, "hip abduction"},
        {RC_BODY_R_THIGH, {0, 0, -1500}, "hip extension"},
        {RC_BODY_HEAD, {1500, 0, 1500}, "neck"},
        {RC_BODY_L_FOOT, {1500, 0, 0}, "ankle roll"},
        {RC_BODY_R_FOOT, {0, 1500, 1500}, "ankle pitch"},
        {RC_BODY_R_UPPER_ARM, {0, 1500, 0}, "shoulder abduction"},
        {RC_BODY_L_UPPER_ARM, {0, 0, -1500}, "shoulder extension"},
    };
    float worst_peak = 0, worst_hold = 0;
    for (size_t i = 0; i < sizeof pulls / sizeof pulls[0]; ++i) {
        rc_world_id w = scene_world(1, -9.81f);
        rc_character_id c = scene_character(w, 0, 0, 0);
        CHECK_OK(rc_character_apply_force(c, pulls[i].body, pulls[i].f, NULL, RC_SPACE_WORLD, 0.5f));
        float peak = 0, hold = 0, hold_sum = 0;
        int jp = -1, jh = -1, hold_n = 0;
        for (int frame = 0; frame < 30; ++frame) {
            CHECK_OK(rc_world_step(w, 1.0f / 60.0f, NULL));
            rc_pose p;
            CHECK_OK(rc_character_get_pose(c, &p));
            int j = -1;
            float v = limit_violation(&p, &j);
            if (v > peak) peak = v, jp = j;
            if (frame >= 15) { /* the last quarter second of the pull */
                hold_sum += v, hold_n += 1;
                if (v > hold) hold = v, jh = j;
            }
        }
        float hold_mean = hold_sum / (float)hold_n;
        printf("%-20s peak %.2f deg (%s), while held: mean %.2f deg, largest %.2f deg (%s)\n", pulls[i].what,
               (double)(peak / DEG2RAD), jp >= 0 ? rc_joint_name(jp) : "-", (double)(hold_mean / DEG2RAD),
               (double)(hold / DEG2RAD), jh >= 0 ? rc_joint_name(jh) : "-");
        worst_peak = fmaxf(worst_peak, peak);
        worst_hold = fmaxf(worst_hold, hold_mean);
        CHECK_OK(rc_world_destroy(w));
    }
    /* Bounds: a pull swings limbs (and may topple the character), at up to ~50 rad/s, i.e.
     * 6 deg per 1/480 s substep before a stop engages (the largest peak measured is 3.5 deg);
     * while a pull is held the stop must keep the joints within 2 deg on average over the
     * last quarter second (measured: under 1 deg). Values are printed above for the record. */
    CHECK_MSG(worst_peak < 6.0f * DEG2RAD, "a limit was overshot by %g deg", (double)(worst_peak / DEG2RAD));
    CHECK_MSG(worst_hold < 2.0f * DEG2RAD, "a limit yielded by %g deg on average under a sustained pull", (double)(worst_hold / DEG2RAD));
}

static float max_body_speed(rc_character_id c, rc_transform prev[RC_BODY_COUNT], float dt)
{
    rc_transform t[RC_BODY_COUNT];
    int32_t n;
    rc_character_get_body_transforms(c, t, RC_BODY_COUNT, &n);
    float v = 0;
    for (int i = 0; i < RC_BODY_COUNT; ++i) {
        float d[3];
        glm_vec3_sub(t[i].position, prev[i].position, d);
        v = fmaxf(v, glm_vec3_norm(d) / dt);
        prev[i] = t[i];
    }
    return v;
}

static void test_small_impulse_stays_finite(void)
{
    rc_world_id w = scene_world(1, -9.81f);
    rc_character_id c = scene_character(w, 0, 0, 0);
    rc_transform prev[RC_BODY_COUNT];
    int32_t n;
    CHECK_OK(rc_character_get_body_transforms(c, prev, RC_BODY_COUNT, &n));
    float imp[3] = {0, 0, 10.0f};
    CHECK_OK(rc_character_apply_impulse(c, RC_BODY_CHEST, imp, NULL, RC_SPACE_WORLD));
    float vmax = 0;
    for (int frame = 0; frame < 180; ++frame) {
        CHECK_OK(rc_world_step(w, 1.0f / 60.0f, NULL));
        vmax = fmaxf(vmax, max_body_speed(c, prev, 1.0f / 60.0f));
        rc_character_state st = scene_state(c);
        CHECK(isfinite(st.com[0]) && isfinite(st.com[1]) && isfinite(st.com[2]));
    }
    printf("10 N*s chest impulse: fastest body %.2f m/s over 3 s\n", (double)vmax);
    CHECK(vmax < 6.0f); /* a 10 N*s push gives the COM ~0.14 m/s: nothing flies off */
    rc_character_state st = scene_state(c);
    CHECK(fabsf(st.com[0]) < 1.0f && fabsf(st.com[2]) < 1.0f);
    /* it reacted, and the push was small enough to be absorbed and handed back */
    rc_event ev[32];
    int32_t ne = 0, react = 0, fell = 0;
    CHECK_OK(rc_character_poll_events(c, ev, 32, &ne));
    for (int i = 0; i < ne; ++i) react += ev[i].type == RC_EVENT_REACT, fell += ev[i].type == RC_EVENT_FELL;
    CHECK(react == 1 && fell == 0);
    CHECK_OK(rc_world_destroy(w));
}

static void test_large_push_falls(void)
{
    for (int dir = 0; dir < 4; ++dir) {
        rc_world_id w = scene_world(1, -9.81f);
        rc_character_id c = scene_character(w, 0, 0, 0);
        float a = (float)dir * 1.5707963f;
        float f[3] = {2000.0f * sinf(a), 0, 2000.0f * cosf(a)}; /* 200 N*s over 0.1 s */
        CHECK_OK(rc_character_apply_force(c, RC_BODY_ABDOMEN, f, NULL, RC_SPACE_WORLD, 0.1f));
        scene_run(w, 2.0f);
        rc_character_state st = scene_state(c);
        CHECK_MSG(st.phase == RC_PHASE_FALLEN, "direction %d: phase %d", dir, (int)st.phase);
        CHECK(st.tilt > 1.0f);
        rc_event ev[16];
        int32_t n = 0, fell = 0, react = 0;
        CHECK_OK(rc_character_poll_events(c, ev, 16, &n));
        for (int i = 0; i < n; ++i) fell += ev[i].type == RC_EVENT_FELL, react += ev[i].type == RC_EVENT_REACT;
        CHECK(fell == 1 && react == 1);
        CHECK_OK(rc_character_poll_events(c, ev, 16, &n));
        CHECK(n == 0); /* polled events are gone */
        /* reset brings it back to the target */
        CHECK_OK(rc_character_reset(c));
        st = scene_state(c);
        CHECK(st.phase == RC_PHASE_KINEMATIC && st.tilt < 0.05f);
        CHECK_OK(rc_world_destroy(w));
    }
}

static void test_tilt_threshold(void)
{
    /* The same moderate push: a small fall_tilt makes it FALLEN, the default does not (yet). */
    float tilt_at_fall[2] = {0, 0};
    for (int v = 0; v < 2; ++v) {
        rc_world_id w = scene_world(1, -9.81f);
        rc_character_id c = scene_character(w, 0, 0, 0);
        rc_params p;
        CHECK_OK(rc_character_get_params(c, &p));
        p.fall_tilt = v == 0 ? 0.1f : 1.0f;
        CHECK_OK(rc_character_set_params(c, &p));
        float f[3] = {0, 0, 300.0f};
        CHECK_OK(rc_character_apply_force(c, RC_BODY_CHEST, f, NULL, RC_SPACE_WORLD, 0.1f));
        for (int i = 0; i < 60 && scene_state(c).phase != RC_PHASE_FALLEN; ++i) rc_world_step(w, 1.0f / 60.0f, NULL);
        rc_character_state st = scene_state(c);
        tilt_at_fall[v] = st.phase == RC_PHASE_FALLEN ? st.tilt : -1.0f;
        CHECK_OK(rc_world_destroy(w));
    }
    CHECK_MSG(tilt_at_fall[0] > 0.1f && tilt_at_fall[0] < 0.2f, "fell at tilt %g with fall_tilt 0.1", (double)tilt_at_fall[0]);
    CHECK_MSG(tilt_at_fall[1] < 0.0f, "fell within 1 s with the default fall_tilt after a 30 N*s push");
}

static void test_nonfinite_state_is_reset(void)
{
    rc_world_id w = scene_world(1, -9.81f);
    rc_character_id c = scene_character(w, 0, 0, 0);
    rc_character_id other = scene_character(w, 3, 0, 0);
    float f[3] = {0, 900000.0f, 0}; /* within the API's range, far beyond anything physical */
    CHECK_OK(rc_character_apply_force(c, RC_BODY_L_FOREARM, f, NULL, RC_SPACE_WORLD, 2.0f));
    int32_t got = RC_OK;
    for (int i = 0; i < 60 && got == RC_OK; ++i) got = rc_world_step(w, 1.0f / 60.0f, NULL);
    CHECK_RC(RC_ERR_SIMULATION, got);
    rc_character_state st = scene_state(c);
    CHECK(st.phase == RC_PHASE_KINEMATIC);
    CHECK(isfinite(st.com[1]) && st.com[1] > 0.5f && st.com[1] < 1.5f);
    rc_event ev[8];
    int32_t n = 0, reset_nonfinite = 0;
    CHECK_OK(rc_character_poll_events(c, ev, 8, &n));
    for (int i = 0; i < n; ++i) reset_nonfinite += ev[i].type == RC_EVENT_RESET && ev[i].value == 1;
    CHECK(reset_nonfinite == 1);
    /* the world and the other character are fine */
    CHECK_OK(rc_world_step(w, 1.0f / 60.0f, NULL));
    CHECK(scene_state(other).phase == RC_PHASE_KINEMATIC);
    CHECK_OK(rc_world_destroy(w));
}

int main(void)
{
    test_joint_limits_hold();
    test_small_impulse_stays_finite();
    test_large_push_falls();
    test_tilt_threshold();
    test_nonfinite_state_is_reset();
    return test_finish("test_physics");
}
