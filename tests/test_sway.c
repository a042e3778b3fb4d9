/* Pushes a moving animation absorbs (rc_params.absorb_limit): a small push on a character whose
 * animation moves sways it (RC_EVENT_ABSORBED 1, state.absorbing, state.sway_offset along the
 * push) without the physics; the sway settles back onto the animation (RC_EVENT_ABSORBED 0); a
 * standing animation, absorb_limit 0, or a push past the limit react with the physics; pushes
 * that add up past the limit hand over to the physics from the swaying body. */
#include "test_scene.h"

#define DT (1.0f / 60.0f)

/* The bind pose gliding forward (+Z) at speed m/s: an animation that moves. */
static void glide(rc_character_id c, rc_pose* p, float speed)
{
    p->root_position[2] += speed * DT;
    p->foot_contact[0] = p->foot_contact[1] = RC_CONTACT_UNKNOWN;
    CHECK_OK(rc_character_set_target_pose(c, p));
    rc_world_id w;
    CHECK_OK(rc_character_get_world(c, &w));
    CHECK_OK(rc_world_step(w, DT, NULL));
}

typedef struct seen {
    int absorbed, settled, reacted;
} seen;

static void poll(rc_character_id c, seen* s)
{
    rc_event ev[64];
    int32_t n = 0;
    CHECK_OK(rc_character_poll_events(c, ev, 64, &n));
    for (int i = 0; i < n; ++i) {
        if (ev[i].type == RC_EVENT_ABSORBED && ev[i].value == 1) s->absorbed++;
        if (ev[i].type == RC_EVENT_ABSORBED && ev[i].value == 0) s->settled++;
        if (ev[i].type == RC_EVENT_REACT) s->reacted++;
    }
}

static rc_character_id moving_character(rc_world_id w, float absorb_limit, rc_pose* p)
{
    rc_character_id c = scene_character(w, 0, 0, 0);
    rc_params prm;
    CHECK_OK(rc_character_get_params(c, &prm));
    prm.absorb_limit = absorb_limit;
    CHECK_OK(rc_character_set_params(c, &prm));
    CHECK_OK(rc_character_get_pose(c, p));
    return c;
}

static void test_small_push_is_absorbed_and_settles(void)
{
    rc_world_id w = scene_world(1, -9.81f);
    rc_pose p;
    rc_character_id c = moving_character(w, 0.10f, &p);
    seen s = {0, 0, 0};
    for (int f = 0; f < 30; ++f) glide(c, &p, 1.2f), poll(c, &s);
    /* 10 N*s to the left (+X) on the chest */
    const float impulse[3] = {10.0f, 0.0f, 0.0f};
    CHECK_OK(rc_character_apply_impulse(c, RC_BODY_CHEST, impulse, NULL, RC_SPACE_LOCAL));
    float peak = 0.0f;
    int absorbing_frames = 0;
    for (int f = 0; f < 240; ++f) {
        glide(c, &p, 1.2f);
        poll(c, &s);
        rc_character_state st = scene_state(c);
        rc_character_state_ext sx = scene_state_ext(c);
        CHECK(st.phase == RC_PHASE_KINEMATIC);
        absorbing_frames += sx.absorbing;
        if (sx.sway_offset[0] > peak) peak = sx.sway_offset[0];
        CHECK(fabsf(sx.sway_offset[2]) < 0.01f); /* along the push, not across it */
    }
    rc_character_state_ext st = scene_state_ext(c);
    printf("absorbed 10 N*s: sway peak %.3f m, %d frames swaying; events absorbed %d settled %d react %d\n", (double)peak,
           absorbing_frames, s.absorbed, s.settled, s.reacted);
    CHECK(s.absorbed == 1 && s.settled == 1 && s.reacted == 0);
    /* the momentum's sway: 10 N*s on 70 kg is 0.14 m/s; a critically damped return at 4 rad/s
     * peaks at v / (e w) = 1.3 cm */
    CHECK(peak > 0.008f && peak < 0.02f);
    CHECK(absorbing_frames > 20 && absorbing_frames < 200);
    CHECK(!st.absorbing);
    CHECK(fabsf(st.sway_offset[0]) < 1e-6f);
    /* settled: the output is the animation again */
    rc_pose out;
    CHECK_OK(rc_character_get_pose(c, &out));
    CHECK_NEAR(out.root_position[0], p.root_position[0], 1e-4);
    CHECK_OK(rc_world_destroy(w));
}

static void test_physics_reacts_where_it_should(void)
{
    const float impulse[3] = {10.0f, 0.0f, 0.0f}, big[3] = {40.0f, 0.0f, 0.0f};
    for (int which = 0; which < 3; ++which) {
        /* 0: absorb_limit 0; 1: a standing animation; 2: a push past the limit */
        rc_world_id w = scene_world(1, -9.81f);
        rc_pose p;
        rc_character_id c = moving_character(w, which == 0 ? 0.0f : 0.10f, &p);
        seen s = {0, 0, 0};
        float speed = which == 1 ? 0.0f : 1.2f;
        for (int f = 0; f < 30; ++f) glide(c, &p, speed), poll(c, &s);
        CHECK_OK(rc_character_apply_impulse(c, RC_BODY_CHEST, which == 2 ? big : impulse, NULL, RC_SPACE_LOCAL));
        glide(c, &p, speed);
        poll(c, &s);
        CHECK_MSG(s.reacted == 1 && s.absorbed == 0, "case %d: reacted %d absorbed %d", which, s.reacted, s.absorbed);
        CHECK(scene_state(c).phase == RC_PHASE_REACTING);
        CHECK_OK(rc_world_destroy(w));
    }
}

static void test_pushes_add_up(void)
{
    /* three 12 N*s pushes 0.1 s apart: each alone is absorbed; together their momentum is past the
     * limit, and the physics takes over from the swaying body, moving with the sway */
    rc_world_id w = scene_world(1, -9.81f);
    rc_pose p;
    rc_character_id c = moving_character(w, 0.10f, &p);
    seen s = {0, 0, 0};
    for (int f = 0; f < 30; ++f) glide(c, &p, 1.2f), poll(c, &s);
    const float impulse[3] = {12.0f, 0.0f, 0.0f};
    float vx_at_react = 0.0f;
    for (int k = 0; k < 3 && !s.reacted; ++k) {
        CHECK_OK(rc_character_apply_impulse(c, RC_BODY_CHEST, impulse, NULL, RC_SPACE_LOCAL));
        for (int f = 0; f < 6; ++f) {
            glide(c, &p, 1.2f);
            int before = s.reacted;
            poll(c, &s);
            if (!before && s.reacted) vx_at_react = scene_state(c).com_velocity[0];
        }
    }
    printf("pushes add up: absorbed %d, then the physics (COM sideways %.2f m/s)\n", s.absorbed, (double)vx_at_react);
    CHECK(s.absorbed >= 1);
    CHECK(s.reacted == 1);
    CHECK(vx_at_react > 0.1f); /* the sway's momentum carries into the physics */
    CHECK_OK(rc_world_destroy(w));
}

static void test_bad_limit(void)
{
    rc_world_id w = scene_world(1, -9.81f);
    rc_character_id c = scene_character(w, 0, 0, 0);
    rc_params prm;
    CHECK_OK(rc_character_get_params(c, &prm));
    CHECK_NEAR(prm.absorb_limit, 0.10, 1e-6);
    prm.absorb_limit = -0.1f;
    CHECK(rc_character_set_params(c, &prm) == RC_ERR_INVALID_ARGUMENT);
    prm.absorb_limit = NAN;
    CHECK(rc_character_set_params(c, &prm) == RC_ERR_NOT_FINITE);
    rc_params now;
    CHECK_OK(rc_character_get_params(c, &now));
    CHECK_NEAR(now.absorb_limit, 0.10, 1e-6); /* refused, unchanged */
    CHECK_OK(rc_world_destroy(w));
}

static void test_limit_grows_with_a_run(void)
{
    /* 30 N*s at the chest moves the capture point 0.13 m, past the walk's limit (0.10 m); a run's
     * strides take it in: above the walk-run transition (Froude number 0.5, about 2.1 m/s for the
     * default body) the limit grows with the speed (x 1.4 at 3 m/s) */
    const float impulse[3] = {30.0f, 0.0f, 0.0f};
    const float speeds[3] = {1.2f, 2.0f, 3.0f};
    for (int k = 0; k < 3; ++k) {
        rc_world_id w = scene_world(1, -9.81f);
        rc_pose p;
        rc_character_id c = moving_character(w, 0.10f, &p);
        seen s = {0, 0, 0};
        for (int f = 0; f < 30; ++f) glide(c, &p, speeds[k]), poll(c, &s);
        CHECK_OK(rc_character_apply_impulse(c, RC_BODY_CHEST, impulse, NULL, RC_SPACE_LOCAL));
        glide(c, &p, speeds[k]);
        poll(c, &s);
        printf("30 N*s at %.1f m/s: absorbed %d reacted %d\n", (double)speeds[k], s.absorbed, s.reacted);
        if (speeds[k] < 2.1f) CHECK_MSG(s.reacted == 1 && s.absorbed == 0, "%.1f m/s: the physics takes it", (double)speeds[k]);
        else CHECK_MSG(s.absorbed == 1 && s.reacted == 0, "%.1f m/s: the run absorbs it", (double)speeds[k]);
        CHECK_OK(rc_world_destroy(w));
    }
}

static void test_a_jump_of_the_animation_is_not_a_gait(void)
{
    /* a standing animation moved 0.5 m in one frame (a teleport, a re-alignment, a clip's seam):
     * that frame's difference is no speed of the animation, and a push right after it is taken by
     * the physics, not swayed as if the body walked at 30 m/s */
    const float impulse[3] = {10.0f, 0.0f, 0.0f};
    rc_world_id w = scene_world(1, -9.81f);
    rc_pose p;
    rc_character_id c = moving_character(w, 0.10f, &p);
    seen s = {0, 0, 0};
    for (int f = 0; f < 30; ++f) glide(c, &p, 0.0f), poll(c, &s);
    p.root_position[2] += 0.5f;
    glide(c, &p, 0.0f);
    CHECK_OK(rc_character_apply_impulse(c, RC_BODY_CHEST, impulse, NULL, RC_SPACE_LOCAL));
    glide(c, &p, 0.0f);
    poll(c, &s);
    CHECK_MSG(s.reacted == 1 && s.absorbed == 0, "after a jump: reacted %d absorbed %d", s.reacted, s.absorbed);
    CHECK_OK(rc_world_destroy(w));
}

int main(void)
{
    test_small_push_is_absorbed_and_settles();
    test_physics_reacts_where_it_should();
    test_pushes_add_up();
    test_limit_grows_with_a_run();
    test_a_jump_of_the_animation_is_not_a_gait();
    test_bad_limit();
    return test_finish("test_sway");
}
