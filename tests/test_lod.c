/* Level of detail (rc_character_set_lod): bad levels are refused; a frozen character does not
 * move whatever its target pose, refuses pushes, other bodies meet it as solid, and once unfrozen
 * it reacts to a push; at levels 2 and 4 a standing character still recovers 30 N*s
 * from 4 directions, and its motion is not the level-1 motion (it is really stepped coarser). */
#include <math.h>
#include <string.h>

#include "test_util.h"

static int pushed_recovers(int32_t lod, float dir_deg, float* out_pelvis_x)
{
    rc_world_def wd = rc_default_world_def();
    rc_world_id w;
    CHECK_OK(rc_world_create(&wd, &w));
    rc_character_def cd = rc_default_character_def();
    rc_character_id c;
    CHECK_OK(rc_character_create(w, &cd, &c));
    CHECK_OK(rc_character_set_lod(c, lod));
    for (int f = 0; f < 30; ++f) CHECK_OK(rc_world_step(w, 1.0f / 60.0f, NULL));
    float a = dir_deg * 3.14159265f / 180.0f;
    float force[3] = {300.0f * sinf(a), 0.0f, 300.0f * cosf(a)}; /* 30 N*s */
    CHECK_OK(rc_character_apply_force(c, RC_BODY_CHEST, force, NULL, RC_SPACE_WORLD, 0.1f));
    int recovered = 0, fell = 0;
    for (int f = 0; f < 300; ++f) {
        CHECK_OK(rc_world_step(w, 1.0f / 60.0f, NULL));
        rc_event ev[16];
        int32_t ne = 0;
        CHECK_OK(rc_character_poll_events(c, ev, 16, &ne));
        for (int e = 0; e < ne; ++e) {
            if (ev[e].type == RC_EVENT_RECOVERED) recovered = 1;
            if (ev[e].type == RC_EVENT_FELL) fell = 1;
        }
        if (f == 20 && out_pelvis_x) { /* mid-reaction */
            rc_transform t[RC_BODY_COUNT];
            int32_t n;
            CHECK_OK(rc_character_get_body_transforms(c, t, RC_BODY_COUNT, &n));
            *out_pelvis_x = t[RC_BODY_PELVIS].position[0] + t[RC_BODY_PELVIS].position[2];
        }
    }
    CHECK_OK(rc_world_destroy(w));
    return recovered && !fell;
}

static void bad_levels(void)
{
    rc_world_def wd = rc_default_world_def();
    rc_world_id w;
    CHECK_OK(rc_world_create(&wd, &w));
    rc_character_def cd = rc_default_character_def();
    rc_character_id c;
    CHECK_OK(rc_character_create(w, &cd, &c));
    int32_t lod = -5;
    CHECK_OK(rc_character_get_lod(c, &lod));
    CHECK(lod == 1);
    CHECK(rc_character_set_lod(c, -1) == RC_ERR_INVALID_ARGUMENT);
    CHECK(rc_character_set_lod(c, 9) == RC_ERR_INVALID_ARGUMENT);
    CHECK(rc_character_get_lod(c, NULL) == RC_ERR_NULL_ARGUMENT);
    rc_character_id stale = c;
    stale.generation += 7;
    CHECK(rc_character_set_lod(stale, 2) == RC_ERR_INVALID_HANDLE);
    CHECK_OK(rc_character_get_lod(c, &lod));
    CHECK(lod == 1);
    CHECK_OK(rc_world_destroy(w));
}

static void frozen(void)
{
    rc_world_def wd = rc_default_world_def();
    wd.contact_event_impulse = 0.01f;
    rc_world_id w;
    CHECK_OK(rc_world_create(&wd, &w));
    rc_character_def cd = rc_default_character_def();
    rc_character_id still, mover;
    CHECK_OK(rc_character_create(w, &cd, &still));
    cd.position[2] = -0.9f;
    CHECK_OK(rc_character_create(w, &cd, &mover));
    for (int f = 0; f < 10; ++f) CHECK_OK(rc_world_step(w, 1.0f / 60.0f, NULL));
    CHECK_OK(rc_character_set_lod(still, 0));
    rc_transform before[RC_BODY_COUNT], after[RC_BODY_COUNT];
    int32_t n;
    CHECK_OK(rc_character_get_body_transforms(still, before, RC_BODY_COUNT, &n));
    /* a new target 1 m away, a push, and a limp neighbour shoved into it: it stays put */
    rc_pose p;
    CHECK_OK(rc_character_get_pose(still, &p));
    p.root_position[0] += 1.0f;
    CHECK_OK(rc_character_set_target_pose(still, &p));
    float push[3] = {0, 0, 300};
    CHECK(rc_character_apply_force(still, RC_BODY_CHEST, push, NULL, RC_SPACE_WORLD, 0.1f) == RC_ERR_WRONG_STATE);
    CHECK(rc_character_apply_impulse(still, RC_BODY_CHEST, push, NULL, RC_SPACE_WORLD) == RC_ERR_WRONG_STATE);
    CHECK(rc_character_activate(still, 0) == RC_ERR_WRONG_STATE);
    CHECK_OK(rc_character_activate(mover, 1));
    float shove[3] = {0, 0, 600};
    CHECK_OK(rc_character_apply_force(mover, RC_BODY_CHEST, shove, NULL, RC_SPACE_WORLD, 0.1f));
    int touched = 0;
    float mover_max_z = -10.0f;
    for (int f = 0; f < 90; ++f) {
        CHECK_OK(rc_world_step(w, 1.0f / 60.0f, NULL));
        rc_contact_event ev[64];
        int32_t ne = 0;
        CHECK_OK(rc_world_get_contact_events(w, ev, 64, &ne));
        for (int e = 0; e < ne; ++e)
            if (ev[e].character.index1 == mover.index1 && ev[e].other_character.index1 == still.index1) touched = 1;
        rc_transform t[RC_BODY_COUNT];
        CHECK_OK(rc_character_get_body_transforms(mover, t, RC_BODY_COUNT, &n));
        for (int b = 0; b < RC_BODY_COUNT; ++b) mover_max_z = fmaxf(mover_max_z, t[b].position[2]);
    }
    CHECK_OK(rc_character_get_body_transforms(still, after, RC_BODY_COUNT, &n));
    CHECK_MSG(memcmp(before, after, sizeof before) == 0, "a frozen character's bodies moved");
    CHECK_MSG(touched, "the limp neighbour never touched the frozen character");
    /* it was stopped by it: no body got past the frozen one's chest (z 0) by more than 0.3 m */
    CHECK_MSG(mover_max_z < 0.3f, "the neighbour went through the frozen character (z %.2f)", (double)mover_max_z);
    rc_character_state st;
    CHECK_OK(rc_character_get_state(still, &st));
    float tilt_frozen = st.tilt;
    /* unfrozen, it walks to its new target and takes a push */
    CHECK_OK(rc_character_set_lod(still, 1));
    CHECK_OK(rc_character_apply_force(still, RC_BODY_CHEST, push, NULL, RC_SPACE_WORLD, 0.1f));
    int reacted = 0;
    float max_tilt = 0.0f;
    for (int f = 0; f < 60; ++f) {
        CHECK_OK(rc_world_step(w, 1.0f / 60.0f, NULL));
        CHECK_OK(rc_character_get_state(still, &st));
        max_tilt = fmaxf(max_tilt, st.tilt);
        if (st.phase != RC_PHASE_KINEMATIC) reacted = 1;
    }
    CHECK_MSG(reacted, "unfrozen, the character did not react to a push");
    CHECK_MSG(max_tilt > tilt_frozen + 0.03f, "unfrozen, the push did not tilt it (%.3f -> %.3f rad)", (double)tilt_frozen,
              (double)max_tilt);
    CHECK_OK(rc_world_destroy(w));
}

/* Frozen while it leans on another character (the two step in one ODE world then): its bodies
 * stay exactly where they are while the other goes on being simulated. */
static void frozen_while_touching(void)
{
    rc_world_def wd = rc_default_world_def();
    rc_world_id w;
    CHECK_OK(rc_world_create(&wd, &w));
    rc_character_def cd = rc_default_character_def();
    rc_character_id a, b;
    cd.position[2] = 0.7f;
    CHECK_OK(rc_character_create(w, &cd, &b)); /* first: the two are gathered in b's world */
    cd.position[2] = 0.0f;
    CHECK_OK(rc_character_create(w, &cd, &a));
    CHECK_OK(rc_character_activate(a, 1));
    float shove[3] = {0, 0, 500};
    CHECK_OK(rc_character_apply_force(a, RC_BODY_CHEST, shove, NULL, RC_SPACE_WORLD, 0.1f));
    for (int f = 0; f < 20; ++f) CHECK_OK(rc_world_step(w, 1.0f / 60.0f, NULL)); /* a falls against b */
    CHECK_OK(rc_character_set_lod(a, 0));
    rc_transform before[RC_BODY_COUNT], after[RC_BODY_COUNT], bb[RC_BODY_COUNT], ba[RC_BODY_COUNT];
    int32_t n;
    CHECK_OK(rc_character_get_body_transforms(a, before, RC_BODY_COUNT, &n));
    CHECK_OK(rc_character_get_body_transforms(b, bb, RC_BODY_COUNT, &n));
    for (int f = 0; f < 30; ++f) CHECK_OK(rc_world_step(w, 1.0f / 60.0f, NULL));
    CHECK_OK(rc_character_get_body_transforms(a, after, RC_BODY_COUNT, &n));
    CHECK_OK(rc_character_get_body_transforms(b, ba, RC_BODY_COUNT, &n));
    CHECK_MSG(memcmp(before, after, sizeof before) == 0, "a character frozen against another moved");
    CHECK_MSG(memcmp(bb, ba, sizeof bb) != 0, "the other one was not simulated on");
    CHECK_OK(rc_world_destroy(w));
}

int main(void)
{
    bad_levels();
    frozen();
    frozen_while_touching();
    static const float dirs[4] = {0, 90, 180, 270};
    float x1 = 0, x2 = 0;
    for (int d = 0; d < 4; ++d) {
        CHECK_MSG(pushed_recovers(2, dirs[d], d == 0 ? &x2 : NULL), "level 2, 30 N*s from %g deg: did not recover", (double)dirs[d]);
        CHECK_MSG(pushed_recovers(4, dirs[d], NULL), "level 4, 30 N*s from %g deg: did not recover", (double)dirs[d]);
    }
    CHECK(pushed_recovers(1, 0, &x1));
    CHECK_MSG(x1 != x2, "level 2 moved exactly as level 1 (%.6f)", (double)x1);
    return test_finish("test_lod");
}
