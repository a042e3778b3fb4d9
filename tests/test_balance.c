/* Issue 15's measures and the torque-only mode, through the public ABI: the feet's measured loads
 * carry the body weight while it stands reacting and are 0 when it is kinematic; a push in the
 * default mode shows the external helpers' momentum and the pins against friction, the same push
 * with rc_params.torque_only none of it (no pin, no momentum from outside) and the body still
 * recovers a small push; rc_character_get_state_ext writes only struct_size bytes and refuses
 * sizes out of range. */
#include <math.h>
#include <string.h>

#include "test_scene.h"

static const float k_weight = 70.0f * 9.81f;

static void hold(rc_character_id c, const rc_pose* p, int frames, rc_world_id w)
{
    for (int f = 0; f < frames; ++f) {
        CHECK_OK(rc_character_set_target_pose(c, p));
        CHECK_OK(rc_world_step(w, 1.0f / 60.0f, NULL));
    }
}

typedef struct push_result {
    int recovered;
    float max_helper_momentum, max_pin, max_pin_ratio, min_load_sum, max_load_sum;
} push_result;

static push_result push(int torque_only, float impulse_ns)
{
    push_result out;
    memset(&out, 0, sizeof out);
    out.min_load_sum = 1e9f;
    rc_world_id w = scene_world(1, -9.81f);
    rc_character_def cd = rc_default_character_def();
    cd.params.torque_only = torque_only;
    rc_pose p;
    rc_character_id c = scene_character_def(w, &cd, &p);
    hold(c, &p, 30, w);
    rc_character_state_ext x = scene_state_ext(c);
    CHECK(x.foot_load[0] == 0.0f && x.foot_load[1] == 0.0f); /* kinematic: nothing measured */
    const float force[3] = {0.0f, 0.0f, 10.0f * impulse_ns}; /* forward (+Z), over 0.1 s */
    CHECK_OK(rc_character_apply_force(c, RC_BODY_CHEST, force, NULL, RC_SPACE_LOCAL, 0.1f));
    for (int f = 0; f < 360; ++f) {
        hold(c, &p, 1, w);
        rc_character_state st = scene_state(c);
        x = scene_state_ext(c);
        float hm = sqrtf(x.helper_momentum[0] * x.helper_momentum[0] + x.helper_momentum[1] * x.helper_momentum[1] +
                         x.helper_momentum[2] * x.helper_momentum[2]);
        if (hm > out.max_helper_momentum) out.max_helper_momentum = hm;
        if (st.assist.peak_pin > out.max_pin) out.max_pin = st.assist.peak_pin;
        if (x.pin_friction_ratio > out.max_pin_ratio) out.max_pin_ratio = x.pin_friction_ratio;
        if (st.phase == RC_PHASE_REACTING && st.step_phase == RC_STEP_NONE && f > 30 && st.foot_contact[0] && st.foot_contact[1]) {
            float sum = x.foot_load[0] + x.foot_load[1];
            if (sum < out.min_load_sum) out.min_load_sum = sum;
            if (sum > out.max_load_sum) out.max_load_sum = sum;
        }
        if (st.phase == RC_PHASE_FALLEN) break;
        if (st.phase == RC_PHASE_KINEMATIC && f > 30) {
            out.recovered = 1;
            break;
        }
    }
    rc_world_destroy(w);
    return out;
}

int main(void)
{
    /* standing reacting, no push: the loads carry the weight */
    {
        rc_world_id w = scene_world(1, -9.81f);
        rc_character_id c = scene_character(w, 0, 0, 0);
        rc_pose p;
        CHECK_OK(rc_character_get_pose(c, &p));
        hold(c, &p, 20, w);
        CHECK_OK(rc_character_activate(c, 0));
        hold(c, &p, 20, w);
        rc_character_state_ext x = scene_state_ext(c);
        CHECK(scene_state(c).phase == RC_PHASE_REACTING);
        float sum = x.foot_load[0] + x.foot_load[1];
        printf("standing: loads %.1f + %.1f N (weight %.1f)\n", (double)x.foot_load[0], (double)x.foot_load[1], (double)k_weight);
        CHECK(fabsf(sum - k_weight) < 0.1f * k_weight);
        CHECK(x.foot_load[0] > 0.3f * k_weight && x.foot_load[1] > 0.3f * k_weight);
        /* the ext's struct_size: only that many bytes are written; out of range is refused */
        unsigned char buf[sizeof(rc_character_state_ext) + 8];
        memset(buf, 0xAB, sizeof buf);
        uint32_t small = 8;
        memcpy(buf, &small, sizeof small);
        CHECK_OK(rc_character_get_state_ext(c, (rc_character_state_ext*)(void*)buf));
        for (size_t i = 8; i < sizeof buf; ++i) CHECK(buf[i] == 0xAB);
        rc_character_state_ext bad;
        memset(&bad, 0, sizeof bad);
        CHECK_RC(RC_ERR_INVALID_ARGUMENT, rc_character_get_state_ext(c, &bad));
        bad.struct_size = (uint32_t)sizeof bad + 4;
        CHECK_RC(RC_ERR_INVALID_ARGUMENT, rc_character_get_state_ext(c, &bad));
        CHECK_RC(RC_ERR_NULL_ARGUMENT, rc_character_get_state_ext(c, NULL));
        rc_character_id stale = c;
        CHECK_OK(rc_character_destroy(c));
        bad.struct_size = (uint32_t)sizeof bad;
        CHECK(rc_character_get_state_ext(stale, &bad) != RC_OK);
        rc_world_destroy(w);
    }
    /* a 20 N*s push forward: the default mode's helpers add momentum from outside, torque-only's do not */
    push_result d = push(0, 20.0f), t = push(1, 20.0f);
    printf("default: recovered %d, helper momentum %.2f N*s, pin peak %.0f N, pin/friction %.2f\n", d.recovered,
           (double)d.max_helper_momentum, (double)d.max_pin, (double)d.max_pin_ratio);
    printf("torque-only: recovered %d, helper momentum %.2f N*s, pin peak %.0f N, pin/friction %.2f\n", t.recovered,
           (double)t.max_helper_momentum, (double)t.max_pin, (double)t.max_pin_ratio);
    CHECK(d.recovered && t.recovered);
    CHECK(d.max_helper_momentum > 1.0f && d.max_pin > 0.0f && d.max_pin_ratio > 0.0f);
    CHECK(t.max_helper_momentum == 0.0f && t.max_pin == 0.0f && t.max_pin_ratio == 0.0f);
    /* bad values are refused and leave the params as they were */
    {
        rc_world_id w = scene_world(1, -9.81f);
        rc_character_id c = scene_character(w, 0, 0, 0);
        rc_params prm;
        CHECK_OK(rc_character_get_params(c, &prm));
        prm.torque_only = 2;
        CHECK_RC(RC_ERR_INVALID_ARGUMENT, rc_character_set_params(c, &prm));
        rc_params now;
        CHECK_OK(rc_character_get_params(c, &now));
        CHECK(now.torque_only == 0);
        prm.torque_only = 1;
        CHECK_OK(rc_character_set_params(c, &prm));
        CHECK_OK(rc_character_get_params(c, &now));
        CHECK(now.torque_only == 1);
        rc_world_destroy(w);
    }
    return test_finish("test_balance");
}
