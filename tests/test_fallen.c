/* A fallen ragdoll that has come to rest says how it lies (issue 16, the first part of getting
 * up): pushed over forward it ends face down with its head ahead, backward face up with its head
 * behind; RC_EVENT_AT_REST carries the same value as rc_character_state_ext.lying; moving it again
 * clears it (an AT_REST event with value 0) until it rests again; a reset clears it. And the
 * protective arms: falling forward, a hand is down before the head, which lands slower than with
 * rc_params.protective_arms 0 (then the head lands first). */
#include <math.h>
#include <string.h>

#include "test_scene.h"

typedef struct fall_result {
    int fell, rest_events, cleared_events;
    int32_t lying, event_value;
    float heading, rest_after_fall_s;
} fall_result;

static float wrap(float a)
{
    while (a > 3.14159265f) a -= 6.2831853f;
    while (a < -3.14159265f) a += 6.2831853f;
    return a;
}

static fall_result fall_over(float dir_deg, rc_world_id* out_w, rc_character_id* out_c)
{
    fall_result r;
    memset(&r, 0, sizeof r);
    rc_world_id w = scene_world(1, -9.81f);
    /* limp at once (no protective arms: with them this fall ends on its side, tested below) */
    rc_character_def cd = rc_default_character_def();
    cd.params.protective_arms = 0;
    rc_pose p;
    rc_character_id c = scene_character_def(w, &cd, &p);
    for (int f = 0; f < 20; ++f) {
        CHECK_OK(rc_character_set_target_pose(c, &p));
        CHECK_OK(rc_world_step(w, 1.0f / 60.0f, NULL));
    }
    float a = dir_deg * 3.14159265f / 180.0f;
    const float force[3] = {2000.0f * sinf(a), 0.0f, 2000.0f * cosf(a)}; /* 200 N*s over 0.1 s */
    CHECK_OK(rc_character_apply_force(c, RC_BODY_CHEST, force, NULL, RC_SPACE_LOCAL, 0.1f));
    double fell_at = -1.0;
    for (int f = 0; f < 600; ++f) {
        CHECK_OK(rc_character_set_target_pose(c, &p));
        CHECK_OK(rc_world_step(w, 1.0f / 60.0f, NULL));
        rc_event ev[32];
        int32_t n = 0;
        CHECK_OK(rc_character_poll_events(c, ev, 32, &n));
        for (int i = 0; i < n; ++i) {
            if (ev[i].type == RC_EVENT_FELL) r.fell = 1, fell_at = ev[i].time;
            if (ev[i].type == RC_EVENT_AT_REST && ev[i].value != RC_LYING_NONE) {
                r.rest_events++;
                r.event_value = ev[i].value;
                if (r.rest_events == 1) r.rest_after_fall_s = (float)(ev[i].time - fell_at);
            }
            if (ev[i].type == RC_EVENT_AT_REST && ev[i].value == RC_LYING_NONE) r.cleared_events++;
        }
        if (r.rest_events) break;
    }
    rc_character_state_ext x = scene_state_ext(c);
    r.lying = x.lying;
    r.heading = x.lying_heading;
    *out_w = w;
    *out_c = c;
    return r;
}

/* A 200 N*s push forward, with the protective arms on or off: which touches the ground first, a
 * forearm or the head, and the head's speed (frame to frame) when it first touches. */
typedef struct arms_result {
    int forearm_first, head_touched;
    float head_speed;
} arms_result;

static arms_result fall_with_arms(int arms)
{
    arms_result r;
    memset(&r, 0, sizeof r);
    rc_world_id w = scene_world(1, -9.81f);
    rc_character_def cd = rc_default_character_def();
    cd.params.protective_arms = arms;
    rc_pose p;
    rc_character_id c = scene_character_def(w, &cd, &p);
    const float force[3] = {0.0f, 0.0f, 2000.0f};
    CHECK_OK(rc_character_apply_force(c, RC_BODY_CHEST, force, NULL, RC_SPACE_LOCAL, 0.1f));
    float prev[3] = {0, 0, 0}, v_last = 0.0f;
    int forearm = 0;
    for (int f = 0; f < 240 && !r.head_touched; ++f) {
        CHECK_OK(rc_character_set_target_pose(c, &p));
        CHECK_OK(rc_world_step(w, 1.0f / 60.0f, NULL));
        rc_transform tr[RC_BODY_COUNT];
        int32_t n;
        CHECK_OK(rc_character_get_body_transforms(c, tr, RC_BODY_COUNT, &n));
        float d2 = 0.0f;
        for (int k = 0; k < 3; ++k) d2 += (tr[RC_BODY_HEAD].position[k] - prev[k]) * (tr[RC_BODY_HEAD].position[k] - prev[k]);
        float v = f > 0 ? sqrtf(d2) * 60.0f : 0.0f;
        memcpy(prev, tr[RC_BODY_HEAD].position, sizeof prev);
        uint32_t g = scene_state(c).ground_contacts;
        if (g & ((1u << RC_BODY_L_FOREARM) | (1u << RC_BODY_R_FOREARM))) forearm = 1;
        if (g & (1u << RC_BODY_HEAD)) {
            r.head_touched = 1;
            r.head_speed = fmaxf(v, v_last);
            r.forearm_first = forearm;
        }
        v_last = v;
    }
    if (!r.head_touched) r.forearm_first = forearm;
    rc_world_destroy(w);
    return r;
}

int main(void)
{
    {
        arms_result on = fall_with_arms(1), off = fall_with_arms(0);
        printf("forward fall, arms on: forearm first %d, head %s at %.2f m/s; off: forearm first %d, head at %.2f m/s\n",
               on.forearm_first, on.head_touched ? "down" : "never down", (double)on.head_speed, off.forearm_first,
               (double)off.head_speed);
        CHECK(on.forearm_first && !off.forearm_first);
        CHECK(off.head_touched && (!on.head_touched || on.head_speed < 0.85f * off.head_speed));
        /* the switch is validated */
        rc_params prm = rc_default_params();
        CHECK(prm.protective_arms == 1);
    }
    static const struct { float dir; int32_t lying; float heading; } k[] = {
        {0.0f, RC_LYING_FACE_DOWN, 0.0f},      /* pushed forward (+Z): on its front, head ahead */
        {180.0f, RC_LYING_FACE_UP, 3.14159f}}; /* pushed back: on its back, head behind */
    for (int i = 0; i < 2; ++i) {
        rc_world_id w;
        rc_character_id c;
        fall_result r = fall_over(k[i].dir, &w, &c);
        printf("push from %.0f deg: fell %d, at rest after %.2f s, lying %d (event %d), head toward %.2f rad\n", (double)k[i].dir,
               r.fell, (double)r.rest_after_fall_s, (int)r.lying, (int)r.event_value, (double)r.heading);
        CHECK(r.fell);
        CHECK(r.rest_events == 1);
        CHECK(r.rest_after_fall_s > 0.5f && r.rest_after_fall_s < 6.0f);
        CHECK(r.lying == k[i].lying && r.event_value == r.lying);
        CHECK(fabsf(wrap(r.heading - k[i].heading)) < 0.8f);
        if (i == 0) {
            /* kicked while it lies: no longer at rest, then at rest again */
            const float kick[3] = {0.0f, 60.0f, 40.0f};
            CHECK_OK(rc_character_apply_impulse(c, RC_BODY_PELVIS, kick, NULL, RC_SPACE_LOCAL));
            int cleared = 0, again = 0;
            for (int f = 0; f < 600 && !again; ++f) {
                CHECK_OK(rc_world_step(w, 1.0f / 60.0f, NULL));
                rc_event ev[32];
                int32_t n = 0;
                CHECK_OK(rc_character_poll_events(c, ev, 32, &n));
                for (int e = 0; e < n; ++e) {
                    if (ev[e].type == RC_EVENT_AT_REST && ev[e].value == RC_LYING_NONE) cleared++;
                    if (ev[e].type == RC_EVENT_AT_REST && ev[e].value != RC_LYING_NONE && cleared) again = 1;
                }
                if (cleared && !again) CHECK(scene_state_ext(c).lying == RC_LYING_NONE);
            }
            CHECK(cleared == 1 && again == 1);
            CHECK_OK(rc_character_reset(c));
            CHECK(scene_state_ext(c).lying == RC_LYING_NONE);
            CHECK(scene_state_ext(c).lying_heading == 0.0f);
        }
        rc_world_destroy(w);
    }
    CHECK(strcmp(rc_event_name(RC_EVENT_AT_REST), "AT_REST") == 0);
    return test_finish("test_fallen");
}
