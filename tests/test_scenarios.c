/* The reduced scenario suite: representative push cases through the same scenario runner as
 * the evaluation tool, asserting the measures of EVALUATION.md against the targets of the
 * reaction-controller issue on a few cases each; the full matrix and every target, for both
 * placements, are in docs/eval/report.txt and targets.txt. The walk and run cases read the CMU
 * clips in data/mocap/cmu. */
#include "scenario.h"
#include "test_util.h"

static rc_scn_env g_env = {RC_SHARED_DIR, 1.0f / 60.0f, 6.0f, 0.0f, 0, 0, 0.0f, 0.0f, 0.0f, 0.0f, 0.0f, 0, {{0}}, {0}, 0, {NULL, NULL}, {0, 0}, {0.0f, 0.0f}};

static rc_scn_result run(rc_scn_case c)
{
    rc_scn_result r;
    int32_t e = rc_scn_run(&g_env, &c, &r, NULL, NULL);
    CHECK_MSG(e == RC_OK, "case %s %s %.0f %.0f: %s", rc_scn_motion_name(c.motion), c.pushes[0].part,
              (double)c.pushes[0].dir_deg, (double)c.impulse_ns, rc_result_string(e));
    printf("%-6s %-6s dir %3.0f %5.0f N*s: %s, %d steps, longest %.3f m, first lift %.3f s, yaw %.1f deg, "
           "leg_cross %d, slide %.4f m, head %.1f%% of weight\n",
           rc_scn_motion_name(c.motion), c.pushes[0].part, (double)c.pushes[0].dir_deg, (double)c.impulse_ns,
           r.recovered ? "recovered" : r.fell ? "fell" : "still reacting", (int)r.steps, (double)r.max_step_length_m,
           (double)r.first_lift_s, (double)r.yaw_deg, (int)r.leg_cross, (double)r.foot_slide_m,
           (double)(100.0f * r.assist_peak[0] / r.body_weight_n));
    return r;
}

static void test_push_from_behind(void)
{
    /* stand, chest, from behind: recovers by stepping, no leg crossing, planted feet hold, the
     * first step lifts within [0.1, 0.4] s, and the hand-back matches the animation */
    rc_scn_result r = run(rc_scn_make(RC_SCN_STAND, "chest", 0.0f, 60.0f, RC_ONSET_NONE, RC_PLACEMENT_PAPER));
    CHECK(r.recovered);
    CHECK(r.steps >= 1);
    CHECK(r.leg_cross == 0);
    CHECK(r.foot_slide_m <= 0.02f);
    CHECK(r.first_lift_s >= 0.1f && r.first_lift_s <= 0.4f);
    CHECK(r.return_err_deg >= 0.0f && r.return_err_deg <= 5.0f);
}

static void test_push_from_front(void)
{
    /* stand, chest and belly, from the front at 60 N*s: stepping backward recovers too, with the
     * planted feet holding and the legs apart */
    const char* parts[2] = {"chest", "belly"};
    for (int i = 0; i < 2; ++i) {
        rc_scn_result r = run(rc_scn_make(RC_SCN_STAND, parts[i], 180.0f, 60.0f, RC_ONSET_NONE, RC_PLACEMENT_PAPER));
        CHECK(r.recovered);
        CHECK(r.steps >= 1);
        CHECK(r.leg_cross == 0);
        CHECK(r.foot_slide_m <= 0.02f);
    }
}

/* Along one row of the push matrix (one part, one direction, growing impulses): every case
 * recovers, the longest step never gets shorter (1 cm tolerance) and the step count never
 * drops, as the monotonicity targets ask of the whole matrix. */
static void monotone_row(const char* part, float dir, const float* impulses, int n)
{
    float last_len = 0;
    int last_steps = 0;
    for (int i = 0; i < n; ++i) {
        rc_scn_result r = run(rc_scn_make(RC_SCN_STAND, part, dir, impulses[i], RC_ONSET_NONE, RC_PLACEMENT_PAPER));
        CHECK(r.recovered);
        CHECK_MSG(r.max_step_length_m + 0.01f >= last_len, "%s %g deg %g N*s: longest step %g m after %g m", part,
                  (double)dir, (double)impulses[i], (double)r.max_step_length_m, (double)last_len);
        CHECK_MSG(r.steps >= last_steps, "%s %g deg %g N*s: %d steps after %d", part, (double)dir, (double)impulses[i],
                  (int)r.steps, last_steps);
        if (r.max_step_length_m > last_len) last_len = r.max_step_length_m;
        if (r.steps > last_steps) last_steps = r.steps;
    }
}

static void test_bigger_push_longer_steps(void)
{
    /* Fig. 6: a larger push, longer (and more) steps. Forward on the belly; and the rows that
     * step backward (pushed from the front, and from the front diagonal), where a foot that lags
     * a body falling back used to land short, and a recovery step taken with the body still
     * drifting used to need more steps after it, so smaller pushes took longer or more steps. */
    const float fwd[] = {20, 40, 60}, back[] = {20, 30, 40, 60}, diag[] = {20, 30, 40};
    monotone_row("belly", 0.0f, fwd, 3);
    monotone_row("belly", 180.0f, back, 4);
    monotone_row("chest", 180.0f, back, 4);
    monotone_row("belly", 135.0f, diag, 3);
    monotone_row("belly", 225.0f, diag, 3);
}

static void test_side_push_turns(void)
{
    /* Fig. 7: side pushes turn the character by at least 10 degrees, both ways */
    rc_scn_result l = run(rc_scn_make(RC_SCN_STAND, "belly", 90.0f, 40.0f, RC_ONSET_NONE, RC_PLACEMENT_PAPER));
    rc_scn_result r = run(rc_scn_make(RC_SCN_STAND, "belly", 270.0f, 40.0f, RC_ONSET_NONE, RC_PLACEMENT_PAPER));
    CHECK(l.recovered && r.recovered);
    CHECK(l.leg_cross == 0 && r.leg_cross == 0);
    CHECK(l.foot_slide_m <= 0.02f && r.foot_slide_m <= 0.02f);
    CHECK(fabsf(l.yaw_deg) >= 10.0f);
    CHECK(fabsf(r.yaw_deg) >= 10.0f);
    CHECK(l.yaw_deg * r.yaw_deg < 0.0f); /* opposite pushes, opposite turns */
}

static void test_too_strong_falls(void)
{
    /* 200 N*s: no invisible hand holds it up, from any side */
    for (int d = 0; d < 4; ++d) {
        rc_scn_result r = run(rc_scn_make(RC_SCN_STAND, d % 2 ? "chest" : "belly", 90.0f * (float)d, 200.0f,
                                          RC_ONSET_NONE, RC_PLACEMENT_PAPER));
        CHECK(r.fell && !r.recovered);
    }
}

static void test_capture_point_placement(void)
{
    rc_scn_result r = run(rc_scn_make(RC_SCN_STAND, "belly", 0.0f, 60.0f, RC_ONSET_NONE, RC_PLACEMENT_CAPTURE_POINT));
    CHECK(r.recovered);
    CHECK(r.steps >= 1);
}

static void test_small_push_no_step(void)
{
    /* a 20 N*s push from the side is taken on the ankles, both feet planted: no step, back to
     * the animation, and the feet stay where they stood */
    rc_scn_result r = run(rc_scn_make(RC_SCN_STAND, "belly", 90.0f, 20.0f, RC_ONSET_NONE, RC_PLACEMENT_PAPER));
    CHECK(r.recovered);
    CHECK(r.steps == 0);
    CHECK(r.foot_slide_m <= 0.01f);
    CHECK(r.return_err_deg >= 0.0f && r.return_err_deg <= 5.0f);
}

static void test_successive_pushes(void)
{
    /* Fig. 8: walking, three pushes 0.3 s apart (head, chest, shoulder): it recovers and walks
     * on, the legs never touch and planted feet hold */
    rc_scn_result r = run(rc_scn_successive(RC_PLACEMENT_PAPER));
    CHECK(r.recovered);
    CHECK(r.steps >= 2);
    CHECK(r.leg_cross == 0);
    CHECK(r.foot_slide_m <= 0.02f);
}

static void test_floating_clip(void)
{
    /* CMU 87_02 (standing, T-pose), retargeted onto the 1.75 m body, has its planted feet 4 cm
     * above the ground; the reaction starts with them on the ground instead of dropping the
     * body (which hopped and fell at 20 N*s before) */
    rc_scn_case c = rc_scn_make(RC_SCN_CLIP, "belly", 0.0f, 20.0f, RC_ONSET_NONE, RC_PLACEMENT_PAPER);
    snprintf(c.clip, sizeof c.clip, "%s/mocap/cmu/87_02.bvh", RC_SHARED_DIR);
    rc_scn_result r = run(c);
    CHECK(r.recovered);
    CHECK(r.leg_cross == 0);
    CHECK(r.foot_slide_m <= 0.02f);
}

static void test_sustained_push(void)
{
    /* 60 N for 2 s at the chest: it keeps stepping through the push, at least 3 steps */
    rc_scn_result r = run(rc_scn_sustained(RC_PLACEMENT_PAPER));
    CHECK(r.recovered);
    CHECK(r.steps >= 3);
}

static void test_walk_and_run(void)
{
    /* the rates: walk, chest, 30 N*s, 4 directions x 3 gait phases: >= 90% recovered and
     * walking on; run, chest, 20 N*s: >= 75% */
    for (int m = RC_SCN_WALK; m <= RC_SCN_RUN; ++m) {
        int n = 0, rec = 0;
        for (int d = 0; d < 4; ++d)
            for (int o = RC_ONSET_LEFT_STRIKE; o <= RC_ONSET_RIGHT_STRIKE; ++o) {
                rc_scn_result r = run(rc_scn_make((rc_scn_motion)m, "chest", 90.0f * (float)d, m == RC_SCN_WALK ? 30.0f : 20.0f,
                                                  o, RC_PLACEMENT_PAPER));
                n++, rec += r.recovered;
                /* the legs never touch while reacting or blending back, though the clips' own
                 * legs brush each other on this body (see test_leg_clearance_matters) */
                CHECK(r.leg_cross == 0);
            }
        printf("%s: %d of %d recovered\n", rc_scn_motion_name((rc_scn_motion)m), rec, n);
        CHECK(rec * 100 >= (m == RC_SCN_WALK ? 90 : 75) * n);
    }
}

static void test_walk_halts_when_it_cannot_rejoin(void)
{
    /* walk, chest, from the right at left heel strike: the push turns the body and slows it to
     * a shuffle below the walk's speed; after 4 steps it stops and blends back into the walk
     * instead of shuffling on until max_steps runs out and it falls */
    rc_scn_result r = run(rc_scn_make(RC_SCN_WALK, "chest", 270.0f, 30.0f, RC_ONSET_LEFT_STRIKE, RC_PLACEMENT_PAPER));
    CHECK(r.recovered);
    CHECK_MSG(r.steps <= 8, "%d steps", (int)r.steps);
    CHECK(r.leg_cross == 0);
    CHECK(r.foot_slide_m <= 0.02f);
}

static void test_leg_clearance_matters(void)
{
    /* The run's own legs brush each other on this body: with the leg clearance off, the hand-back
     * blend lets them touch; with it on (the default) they never do, and the case still recovers. */
    rc_scn_case off = rc_scn_make(RC_SCN_RUN, "chest", 0.0f, 20.0f, RC_ONSET_LEFT_STRIKE, RC_PLACEMENT_PAPER);
    off.no_leg_clearance = 1;
    rc_scn_result a = run(off);
    rc_scn_result b = run(rc_scn_make(RC_SCN_RUN, "chest", 0.0f, 20.0f, RC_ONSET_LEFT_STRIKE, RC_PLACEMENT_PAPER));
    printf("run, leg clearance off: %d contact frames; on: %d\n", (int)a.leg_contact_frames, (int)b.leg_contact_frames);
    CHECK(a.leg_contact_frames > 0);
    CHECK(b.leg_contact_frames == 0 && b.recovered);
}

int main(void)
{
    test_push_from_behind();
    test_push_from_front();
    test_bigger_push_longer_steps();
    test_side_push_turns();
    test_too_strong_falls();
    test_capture_point_placement();
    test_small_push_no_step();
    test_successive_pushes();
    test_floating_clip();
    test_sustained_push();
    test_walk_and_run();
    test_walk_halts_when_it_cannot_rejoin();
    test_leg_clearance_matters();
    return test_finish("test_scenarios");
}
