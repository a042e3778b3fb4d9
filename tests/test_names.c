/* rc_phase_name and rc_event_name: every RC_PHASE_* / RC_EVENT_* value is named by its macro's
 * suffix, anything else is "", and the names of a real reaction's phases and events come out
 * in the order the header documents. Also what rc_character_get_body_sizes' floats mean for
 * the capsule limbs (radius, half length) and the box bodies (half extents). */
#include "test_scene.h"

#define PHASE(N) CHECK_MSG(strcmp(rc_phase_name(RC_PHASE_##N), #N) == 0, "%s", rc_phase_name(RC_PHASE_##N))
#define EVENT(N) CHECK_MSG(strcmp(rc_event_name(RC_EVENT_##N), #N) == 0, "%s", rc_event_name(RC_EVENT_##N))

static void names(void)
{
    PHASE(KINEMATIC); PHASE(REACTING); PHASE(BLENDING); PHASE(FALLEN); PHASE(GETTING_UP);
    EVENT(REACT); EVENT(LIFT); EVENT(PLANT); EVENT(RECOVERED); EVENT(KINEMATIC); EVENT(FELL); EVENT(RESET); EVENT(ABSORBED); EVENT(AT_REST); EVENT(GET_UP); EVENT(HIT);
    const int32_t bad[] = {-1, 5, 99, INT32_MIN, INT32_MAX};
    for (size_t i = 0; i < sizeof bad / sizeof bad[0]; ++i) {
        CHECK(rc_phase_name(bad[i]) != NULL && rc_phase_name(bad[i])[0] == '\0');
    }
    const int32_t bad_event[] = {0, -1, 12, 99, INT32_MIN, INT32_MAX};
    for (size_t i = 0; i < sizeof bad_event / sizeof bad_event[0]; ++i) {
        CHECK(rc_event_name(bad_event[i]) != NULL && rc_event_name(bad_event[i])[0] == '\0');
    }
    /* static storage: the same pointer every time */
    CHECK(rc_phase_name(RC_PHASE_FALLEN) == rc_phase_name(RC_PHASE_FALLEN));
    CHECK(rc_event_name(RC_EVENT_FELL) == rc_event_name(RC_EVENT_FELL));
}

/* A 200 N*s push: KINEMATIC, then REACTING, then FALLEN; the first event is REACT and FELL
 * comes after it; every event the library queues has a name. */
static void names_of_a_fall(void)
{
    rc_world_id w = scene_world(1, -9.81f);
    rc_character_id c = scene_character(w, 0, 0, 0);
    CHECK(strcmp(rc_phase_name(scene_state(c).phase), "KINEMATIC") == 0);
    float f[3] = {0, 0, 2000.0f};
    CHECK_OK(rc_character_apply_force(c, RC_BODY_CHEST, f, NULL, RC_SPACE_WORLD, 0.1f));
    scene_run(w, 0.1f);
    CHECK(strcmp(rc_phase_name(scene_state(c).phase), "REACTING") == 0);
    scene_run(w, 3.0f);
    CHECK(strcmp(rc_phase_name(scene_state(c).phase), "FALLEN") == 0);
    rc_event ev[64];
    int32_t n = 0;
    CHECK_OK(rc_character_poll_events(c, ev, 64, &n));
    CHECK(n >= 2);
    int fell_at = -1;
    for (int32_t i = 0; i < n; ++i) {
        CHECK_MSG(rc_event_name(ev[i].type)[0] != '\0', "event %d has type %d", (int)i, (int)ev[i].type);
        if (fell_at < 0 && strcmp(rc_event_name(ev[i].type), "FELL") == 0) fell_at = (int)i;
    }
    CHECK(n > 0 && strcmp(rc_event_name(ev[0].type), "REACT") == 0);
    CHECK(fell_at > 0);
    rc_world_destroy(w);
}

/* Limbs are capsules along y: x == z is the radius, y the half length (centre to cap tip), so
 * two bodies joined end to end in the bind pose are y1 + y2 apart; boxes are half extents. */
static void body_sizes(void)
{
    rc_world_id w = scene_world(1, -9.81f);
    rc_character_id c = scene_character(w, 0, 0, 0);
    float h[RC_BODY_COUNT][3];
    rc_transform t[RC_BODY_COUNT];
    int32_t n = 0;
    CHECK_OK(rc_character_get_body_sizes(c, &h[0][0], RC_BODY_COUNT, &n));
    CHECK(n == RC_BODY_COUNT);
    CHECK_OK(rc_character_get_body_transforms(c, t, RC_BODY_COUNT, &n));
    const int32_t limbs[8] = {RC_BODY_L_UPPER_ARM, RC_BODY_L_FOREARM, RC_BODY_R_UPPER_ARM, RC_BODY_R_FOREARM,
                              RC_BODY_L_THIGH, RC_BODY_L_SHIN, RC_BODY_R_THIGH, RC_BODY_R_SHIN};
    for (int k = 0; k < 8; ++k) {
        const float* s = h[limbs[k]];
        CHECK_MSG(s[0] == s[2] && s[1] > s[0], "%s: %g %g %g", rc_body_name(limbs[k]), s[0], s[1], s[2]);
    }
    /* upper arm -> forearm and thigh -> shin hang end to end along -y */
    const int32_t pairs[4][2] = {{RC_BODY_L_UPPER_ARM, RC_BODY_L_FOREARM}, {RC_BODY_R_UPPER_ARM, RC_BODY_R_FOREARM},
                                 {RC_BODY_L_THIGH, RC_BODY_L_SHIN}, {RC_BODY_R_THIGH, RC_BODY_R_SHIN}};
    for (int k = 0; k < 4; ++k) {
        const rc_transform *a = &t[pairs[k][0]], *b = &t[pairs[k][1]];
        CHECK_NEAR(a->position[1] - b->position[1], h[pairs[k][0]][1] + h[pairs[k][1]][1], 1e-4);
    }
    /* the thigh's top is the hip, its half length half the thigh's length */
    rc_character_def cd = rc_default_character_def();
    rc_proportions p;
    CHECK_OK(rc_resolve_proportions(&cd, &p));
    CHECK_NEAR(2.0f * h[RC_BODY_L_THIGH][1], p.thigh, 1e-4);
    CHECK_NEAR(t[RC_BODY_L_THIGH].position[1] + h[RC_BODY_L_THIGH][1], p.pelvis_height, 1e-4);
    /* a foot is a box: its half extents are half the foot's width, the ankle height, its length */
    CHECK_NEAR(2.0f * h[RC_BODY_L_FOOT][0], p.foot_width, 1e-4);
    CHECK_NEAR(2.0f * h[RC_BODY_L_FOOT][2], p.foot_length, 1e-4);
    rc_world_destroy(w);
}

int main(void)
{
    names();
    names_of_a_fall();
    body_sizes();
    return test_finish("test_names");
}
