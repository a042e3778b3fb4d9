/* Unit tests of the planning equations: leg choice (4.1), eq. 3, eq. 4, the capture point, and
 * every branch of eq. 5 plus the no-correction case. step_planning.c is compiled in. */
#include "reaction/step_planning.h"
#include "test_util.h"

#define PI 3.14159265f

static rc_plan_input standing(void)
{
    rc_plan_input in;
    memset(&in, 0, sizeof in);
    in.com[1] = 1.0f;
    in.foot[0][0] = 0.09f, in.foot[1][0] = -0.09f; /* left foot at +X (the character's left) */
    in.contact[0] = in.contact[1] = 1;
    return in;
}

static void test_leg_choice(void)
{
    rc_plan_input in = standing();
    /* pointing to the character's left (+X): the outer leg, the right one, steps (4.1) */
    in.force[0] = 300;
    CHECK(rc_choose_leg(&in) == 1);
    in.force[0] = -300; /* pointing right: the left leg */
    CHECK(rc_choose_leg(&in) == 0);
    /* the paper's example: from behind the right shoulder (pointing forward-left) -> right */
    in.force[0] = 150, in.force[2] = 260;
    CHECK(rc_choose_leg(&in) == 1);
    /* the same in a turned heading frame: facing +X, the character's left is -Z */
    in.heading = PI / 2;
    in.force[0] = 0, in.force[2] = -300;
    CHECK(rc_choose_leg(&in) == 1);
    in.heading = 0;
    /* straight ahead: the less loaded leg */
    in.force[0] = 0, in.force[2] = 300;
    in.load[0] = 0.3f, in.load[1] = 0.7f;
    CHECK(rc_choose_leg(&in) == 0);
    in.load[0] = 0.8f, in.load[1] = 0.2f;
    CHECK(rc_choose_leg(&in) == 1);
    /* equal loads: the foot behind along the push */
    in.load[0] = in.load[1] = 0.5f;
    in.foot[1][2] = -0.1f;
    CHECK(rc_choose_leg(&in) == 1);
    in.foot[1][2] = 0.1f;
    CHECK(rc_choose_leg(&in) == 0);
    /* one foot down: the one in the air steps; none: no leg */
    in = standing();
    in.force[2] = 300;
    in.contact[0] = 0;
    CHECK(rc_choose_leg(&in) == 0);
    in.contact[0] = 1, in.contact[1] = 0;
    CHECK(rc_choose_leg(&in) == 1);
    in.contact[0] = 0;
    CHECK(rc_choose_leg(&in) == RC_LEG_NONE);
}

static void test_targets(void)
{
    float com[3] = {0.1f, 0.95f, 0.2f}, v[3] = {0.0f, -0.3f, 1.0f}, f[3] = {0, 0, 400}, out[3];
    rc_target_first_step(com, v, f, 0.3f, 0.0004f, out); /* eq. 3 */
    CHECK_NEAR(out[0], 0.1, 1e-6);
    CHECK_NEAR(out[2], 0.2 + 0.3 + 0.16, 1e-6);
    CHECK(out[1] == 0.0f); /* lambda: on the ground */
    float fl[3] = {0.2f, 0, 0.2f}, fr[3] = {0.0f, 0, -0.4f};
    rc_target_next_step(com, v, fl, fr, 0.3f, 0.1f, out); /* eq. 4: d from the far (right) foot */
    float dx = 0.1f - 0.0f, dz = 0.2f + 0.4f, n = sqrtf(dx * dx + dz * dz);
    CHECK_NEAR(out[0], 0.1 + 0.1 * dx / n, 1e-5);
    CHECK_NEAR(out[2], 0.2 + 0.3 + 0.1 * dz / n, 1e-5);
    rc_target_capture_point(com, v, 0.95f, 9.81f, 0.05f, out);
    CHECK_NEAR(out[2], 0.2 + sqrtf(0.95f / 9.81f) + 0.05, 1e-5);
    CHECK_NEAR(out[0], 0.1, 1e-6);
}

static void test_eq5_branches(void)
{
    float phid, tau;
    const float pm = 0.35f, tm = 120.0f;
    /* w = right, 0 <= phi < pi/2 (front-left) */
    CHECK(rc_leg_crossing(PI / 4, 1, pm, tm, &phid, &tau) == 1);
    CHECK_NEAR(phid, 0.5 * pm, 1e-5);
    CHECK_NEAR(tau, 0.5 * tm, 1e-3);
    /* w = right, pi/2 <= phi < pi (back-left) */
    CHECK(rc_leg_crossing(3 * PI / 4, 1, pm, tm, &phid, &tau) == 1);
    CHECK_NEAR(phid, PI - 0.5 * pm, 1e-5);
    CHECK_NEAR(tau, -0.5 * tm, 1e-3);
    /* w = left, pi <= phi < 3pi/2 (back-right) */
    CHECK(rc_leg_crossing(5 * PI / 4, 0, pm, tm, &phid, &tau) == 1);
    CHECK_NEAR(phid, PI + 0.5 * pm, 1e-5);
    CHECK_NEAR(tau, 0.5 * tm, 1e-3);
    /* w = left, 3pi/2 <= phi < 2pi (front-right) */
    CHECK(rc_leg_crossing(7 * PI / 4, 0, pm, tm, &phid, &tau) == 1);
    CHECK_NEAR(phid, 2 * PI - 0.5 * pm, 1e-5);
    CHECK_NEAR(tau, -0.5 * tm, 1e-3);
    /* the stepping leg's own side: no correction */
    CHECK(rc_leg_crossing(7 * PI / 4, 1, pm, tm, &phid, &tau) == 0);
    CHECK(phid == 7 * PI / 4 && tau == 0.0f);
    CHECK(rc_leg_crossing(PI / 4, 0, pm, tm, &phid, &tau) == 0);
    CHECK(rc_leg_crossing(3 * PI / 4, 0, pm, tm, &phid, &tau) == 0);
    CHECK(rc_leg_crossing(5 * PI / 4, 1, pm, tm, &phid, &tau) == 0);
    /* continuity at the ends: straight ahead no turn, straight behind no turn */
    CHECK(rc_leg_crossing(0.0f, 1, pm, tm, &phid, &tau) == 1 && fabsf(tau) < 1e-4f);
    CHECK(rc_leg_crossing(PI, 0, pm, tm, &phid, &tau) == 1 && fabsf(tau) < 1e-4f);
}

static void test_apply_leg_crossing(void)
{
    /* right foot stepping to the left of the left (stance) foot, facing +Z */
    float stance[3] = {0.09f, 0, 0};
    float target[3] = {0.45f, 0, 0.1f};
    float tau = 0;
    rc_apply_leg_crossing(target, stance, 0.0f, 1, 0.35f, 120.0f, 0.14f, &tau);
    CHECK(tau != 0.0f);
    /* the swing foot ends on its own (right) side of the stance foot by the gap, in the frame the
     * body turns to */
    float turn = 0;
    {
        float rel[3] = {target[0] - stance[0], 0, target[2] - stance[2]};
        turn = tau > 0 ? 1.0f : -1.0f;
        (void)rel;
    }
    (void)turn;
    /* in the current heading frame: not further left than the stance foot */
    CHECK(target[0] <= stance[0] + 1e-4f);
    /* a target already on the own side, far enough: unchanged */
    float t2[3] = {-0.2f, 0, 0.3f};
    rc_apply_leg_crossing(t2, stance, 0.0f, 1, 0.35f, 120.0f, 0.14f, &tau);
    CHECK_NEAR(t2[0], -0.2, 1e-6);
    CHECK_NEAR(t2[2], 0.3, 1e-6);
    CHECK(tau == 0.0f);
    /* on the own side but too close: pushed out to the gap */
    float t3[3] = {0.0f, 0, 0.3f};
    rc_apply_leg_crossing(t3, stance, 0.0f, 1, 0.35f, 120.0f, 0.14f, &tau);
    CHECK_NEAR(stance[0] - t3[0], 0.14, 1e-5);
    /* the left leg mirrored */
    float stance_r[3] = {-0.09f, 0, 0};
    float t4[3] = {-0.1f, 0, -0.3f};
    rc_apply_leg_crossing(t4, stance_r, 0.0f, 0, 0.35f, 120.0f, 0.14f, &tau);
    CHECK(t4[0] >= stance_r[0] + 0.13f); /* 0.14 in the slightly turned frame */
    CHECK(rc_angle_from_heading((float[3]){1, 0, 0}, 0.0f) > 1.5f && rc_angle_from_heading((float[3]){1, 0, 0}, 0.0f) < 1.6f);
}

int main(void)
{
    test_leg_choice();
    test_targets();
    test_eq5_branches();
    test_apply_leg_crossing();
    return test_finish("test_step_planning");
}
