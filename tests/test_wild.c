/* Reactions in the wild (the failures on 86670f3, each as a case): bare activations at
 * many moments of a walk, at the loop seam too; small pushes again and again while walking; the
 * blend back with planted feet; a clip whose feet sink into the floor. Through the same scenario
 * runner as rc_eval (docs/eval has the full sweeps). */
#include "scenario.h"
#include "test_scene.h"
#include "test_util.h"

static rc_scn_env g_env = {RC_SHARED_DIR, 1.0f / 60.0f, 6.0f, 0.0f, 0, 0, 0.0f, 0.0f, 0.0f, 0.0f, 0.0f, 0, {{0}}, {0}, 0, {NULL, NULL}, {0, 0}, {0.0f, 0.0f}};

static rc_scn_result run_in(const rc_scn_env* env, rc_scn_case c, const char* what)
{
    rc_scn_result r;
    int32_t e = rc_scn_run(env, &c, &r, NULL, NULL);
    CHECK_MSG(e == RC_OK, "%s: %s", what, rc_result_string(e));
    printf("%-40s %s, %d steps, slide %.4f m (blend %.4f), leg contact %d, start excess %.2f m/s\n", what,
           r.recovered ? "recovered" : r.fell ? "fell" : "still reacting", (int)r.steps, (double)r.foot_slide_m,
           (double)r.foot_slide_blend_m, (int)r.leg_contact_frames, (double)r.start_speed_excess);
    return r;
}

static rc_scn_result run(rc_scn_case c, const char* what) { return run_in(&g_env, c, what); }

static double clip_duration(rc_scn_motion m)
{
    rc_motion_id clip;
    double lhs = 0, cycle = 0, dur = 0;
    if (rc_scn_load_clip(&g_env, m, "", NULL, 1.75f, &clip) == RC_OK) {
        rc_scn_gait_cycle(clip, &lhs, &cycle, &dur);
        rc_motion_destroy(clip);
    }
    return dur;
}

/* A bare rc_character_activate, no force: 35_01 fell at 2.094 s and 2.144 s of its second pass
 * (50 ms either side it recovered), and 14-24 ms after the loop wrapped the feet were launched
 * 0.7-0.9 m up. No fall, and no body faster than the animation's own speed plus 0.5 m/s. */
static void test_bare_activation(void)
{
    double dur = clip_duration(RC_SCN_WALK);
    CHECK(dur > 2.5);
    const double times[] = {2.044, 2.094, 2.144, 2.194, 0.014, 0.019, 0.024, dur - 0.01};
    for (size_t i = 0; i < sizeof times / sizeof times[0]; ++i) {
        char what[64];
        snprintf(what, sizeof what, "walk, activation at %.3f s", times[i]);
        rc_scn_result r = run(rc_scn_activation(RC_SCN_WALK, times[i], RC_PLACEMENT_PAPER), what);
        CHECK_MSG(!r.fell && r.recovered, "%s", what);
        CHECK_MSG(r.start_speed_excess <= 0.5f, "%s: a body %.2f m/s faster than in the animation", what,
                  (double)r.start_speed_excess);
    }
}

/* Bare activations of the run (35_17) where, on 1f396cd, a body started 0.6-1.1 m/s faster than
 * the animation: the clip's arms pass through the trunk (the contacts threw them out), or its
 * pelvis jerked in one frame over planted feet (the kinematic velocities of the whole body were
 * replaced by the pelvis's, and a planted foot started at the run's speed). */
static void test_run_activation_starts_at_the_animation_speed(void)
{
    const double times[] = {0.3201, 0.5915, 1.1064};
    for (size_t i = 0; i < sizeof times / sizeof times[0]; ++i) {
        char what[64];
        snprintf(what, sizeof what, "run, activation at %.4f s", times[i]);
        rc_scn_result r = run(rc_scn_activation(RC_SCN_RUN, times[i], RC_PLACEMENT_PAPER), what);
        CHECK_MSG(!r.fell, "%s", what);
        CHECK_MSG(r.start_speed_excess <= 0.5f, "%s: a body %.2f m/s faster than in the animation", what,
                  (double)r.start_speed_excess);
    }
}

/* Bare activations in the frames right after the loop seam (clip time 0 of the second pass), where
 * on a721e7c a body started 1.3-5.3 m/s faster than the animation (and the walk at 0.028 s fell): a
 * 60 Hz frame split the seam of the 120 Hz clip in two, the second half was taken as the
 * animation's velocity (the pelvis turning at 5-8 rad/s, the legs carried with it), and the foot
 * the seam put down kept the swing's speed. Every activation from the second frame after the seam
 * to 70 ms starts at the animation's speed (in the seam's own frame the new phase's velocity is not
 * shown yet). */
static void test_activation_after_the_loop_seam(void)
{
    for (int m = 0; m < 2; ++m) {
        rc_scn_motion motion = m == 0 ? RC_SCN_WALK : RC_SCN_RUN;
        for (int k = 3; k <= 10; ++k) {
            double t = 0.007 * k; /* 7 ms apart: the seam at every phase of the 60 Hz frame */
            char what[64];
            snprintf(what, sizeof what, "%s, activation at %.3f s", m == 0 ? "walk" : "run", t);
            rc_scn_result r = run(rc_scn_activation(motion, t, RC_PLACEMENT_PAPER), what);
            CHECK_MSG(!r.fell, "%s", what);
            CHECK_MSG(r.start_speed_excess <= 0.5f, "%s: a body %.2f m/s faster than in the animation", what,
                      (double)r.start_speed_excess);
        }
    }
}

/* Bare activations where, on 9d33a57, a body started 0.5-0.8 m/s faster than the animation: the
 * drives aimed at the held pose with no rate and braked every joint at its torque cap in the
 * first substep (a planted foot was flung on by the braking of the leg above it). The joints'
 * own rates now fade out of the drives over a frame. */
static void test_bare_activation_keeps_the_joints_turning(void)
{
    static const struct { rc_scn_motion m; double t; } cases[] = {
        {RC_SCN_WALK, 0.7607}, {RC_SCN_WALK, 0.8055}, {RC_SCN_WALK, 0.8652},
        {RC_SCN_RUN, 0.4940}, {RC_SCN_RUN, 0.8559}, {RC_SCN_RUN, 1.2247}};
    for (size_t i = 0; i < sizeof cases / sizeof cases[0]; ++i) {
        char what[64];
        snprintf(what, sizeof what, "%s, activation at %.4f s", cases[i].m == RC_SCN_RUN ? "run" : "walk", cases[i].t);
        rc_scn_result r = run(rc_scn_activation(cases[i].m, cases[i].t, RC_PLACEMENT_PAPER), what);
        CHECK_MSG(r.recovered, "%s", what);
        CHECK_MSG(r.start_speed_excess <= 0.5f, "%s: a body %.2f m/s faster than in the animation", what,
                  (double)r.start_speed_excess);
    }
}

/* Bare activations where, on 1b870a8, the legs touched for 3-5 frames right after physics took
 * over: the clip's legs pass a few millimetres apart, the activation set them 3 mm apart, and
 * the physics carried them on into each other. They start 3 cm apart now: no contact. */
static void test_activation_legs_start_apart(void)
{
    static const struct { rc_scn_motion m; double t; } cases[] = {
        {RC_SCN_WALK, 1.4767}, {RC_SCN_RUN, 0.7306}, {RC_SCN_RUN, 0.7445}, {RC_SCN_RUN, 1.1203}};
    for (size_t i = 0; i < sizeof cases / sizeof cases[0]; ++i) {
        char what[64];
        snprintf(what, sizeof what, "%s, activation at %.4f s", cases[i].m == RC_SCN_RUN ? "run" : "walk", cases[i].t);
        rc_scn_result r = run(rc_scn_activation(cases[i].m, cases[i].t, RC_PLACEMENT_PAPER), what);
        CHECK_MSG(r.recovered, "%s", what);
        CHECK_MSG(r.leg_contact_frames == 0, "%s: the legs touched in %d frames", what, (int)r.leg_contact_frames);
    }
}

/* Sequences that fell on 20e85f9 by a rule that gave up whenever both feet were off the ground
 * with the body 29 degrees over and tipping (a run's flight, a walk between two steps): 190 of the
 * 250 falls of the random families, none of them hopeless. Each recovers now. */
static void test_pushed_with_both_feet_in_the_air(void)
{
    static const struct { rc_scn_motion m; uint32_t seed; int small; } cases[] = {
        {RC_SCN_RUN, 2015, 1}, {RC_SCN_RUN, 2046, 1}, {RC_SCN_RUN, 2066, 1},
        {RC_SCN_WALK, 1007, 0}, {RC_SCN_WALK, 1054, 0}, {RC_SCN_WALK, 1066, 0}};
    for (size_t i = 0; i < sizeof cases / sizeof cases[0]; ++i) {
        rc_scn_case c = rc_scn_random(cases[i].m, cases[i].seed, cases[i].small, RC_PLACEMENT_PAPER, clip_duration(cases[i].m));
        char what[64];
        snprintf(what, sizeof what, "%s, %s pushes, seed %u", cases[i].m == RC_SCN_RUN ? "run" : "walk",
                 cases[i].small ? "small" : "random", (unsigned)cases[i].seed);
        rc_scn_result r = run(c, what);
        CHECK_MSG(r.recovered, "%s: %s", what, r.fell ? "fell" : "still reacting");
    }
}

/* An activation starts the bodies on the shown pose projected onto the joints. A rear foot lifting
 * off while the walk swayed from two absorbed pushes (its centre 17 cm up, its sole 3 cm) was
 * swung 18 cm forward and 7 cm into the ground by that projection, and the body hopped off both
 * feet: the walk's random small pushes seed 1029 (a forearm pushed 18 N*s) fell so on dfb1f3e.
 * A foot the projection moves is put back where it was shown, in the air as on the ground. Over
 * a cycle of the plain walk no foot starts deeper in the ground than shown (that held before). */
static void test_activation_keeps_the_feet_where_shown(void)
{
    rc_motion_id clip;
    double lhs = 0, cycle = 0, dur = 0;
    CHECK_OK(rc_scn_load_clip(&g_env, RC_SCN_WALK, "", NULL, 1.75f, &clip));
    rc_scn_gait_cycle(clip, &lhs, &cycle, &dur);
    CHECK(cycle > 0.5 && dur > cycle);
    /* sink: how much deeper into the ground than shown a foot starts (reported: how far a foot shown
     * on the ground moves, and any foot: one in the air may move by the room the legs are kept apart) */
    float sink = 0.0f, sink_t = 0.0f, planted_move = 0.0f, moved = 0.0f;
    const int tries = 32;
    for (int k = 0; k < tries; ++k) {
        rc_world_id w = scene_world(1, -9.81f);
        rc_character_id c = scene_character(w, 0.0f, 0.0f, 0.0f);
        double at = dur + lhs + cycle * (double)k / (double)tries; /* the second pass */
        rc_pose p;
        for (int f = 30; f >= 0; --f) { /* half a second of the walk */
            CHECK_OK(rc_motion_sample_pose(clip, at - f / 60.0, RC_LOOP_ADVANCE, &p, NULL));
            CHECK_OK(rc_character_set_target_pose(c, &p));
            CHECK_OK(rc_world_step(w, 1.0f / 60.0f, NULL));
        }
        rc_transform shown[RC_BODY_COUNT], held[RC_BODY_COUNT];
        float ext[3 * RC_BODY_COUNT];
        int32_t n = 0;
        CHECK_OK(rc_character_get_body_sizes(c, ext, RC_BODY_COUNT, &n));
        CHECK_OK(rc_character_get_body_transforms(c, shown, RC_BODY_COUNT, &n));
        CHECK_OK(rc_character_activate(c, 0));
        CHECK_OK(rc_character_get_body_transforms(c, held, RC_BODY_COUNT, &n));
        static const int32_t feet[2] = {RC_BODY_L_FOOT, RC_BODY_R_FOOT};
        for (int leg = 0; leg < 2; ++leg) {
            float low[2] = {1e9f, 1e9f}; /* the lowest corner of the foot's box, shown and held */
            for (int which = 0; which < 2; ++which) {
                const rc_transform* t = which ? &held[feet[leg]] : &shown[feet[leg]];
                const float *e = &ext[3 * feet[leg]], *q = t->rotation;
                for (int i = 0; i < 8; ++i) {
                    float v[3] = {(i & 1) ? e[0] : -e[0], (i & 2) ? e[1] : -e[1], (i & 4) ? e[2] : -e[2]};
                    /* the y of q v */
                    float y = 2.0f * (q[0] * q[1] + q[3] * q[2]) * v[0] + (1.0f - 2.0f * (q[0] * q[0] + q[2] * q[2])) * v[1] +
                              2.0f * (q[1] * q[2] - q[3] * q[0]) * v[2];
                    if (t->position[1] + y < low[which]) low[which] = t->position[1] + y;
                }
            }
            float d2 = 0.0f;
            for (int i = 0; i < 3; ++i) {
                float d = held[feet[leg]].position[i] - shown[feet[leg]].position[i];
                d2 += d * d;
            }
            float s = fminf(low[0], 0.0f) - low[1];
            if (s > sink) sink = s, sink_t = (float)(at - dur);
            if (low[0] < 0.02f && sqrtf(d2) > planted_move) planted_move = sqrtf(d2);
            if (sqrtf(d2) > moved) moved = sqrtf(d2);
        }
        CHECK_OK(rc_world_destroy(w));
    }
    rc_motion_destroy(clip);
    printf("activation at %d moments of the walk: a foot %.4f m deeper than shown (clip time %.3f s); a planted one moved "
           "%.4f m, any %.4f m\n",
           tries, (double)sink, (double)sink_t, (double)planted_move, (double)moved);
    CHECK_MSG(sink <= 0.01f, "a foot started %.3f m deeper in the ground than shown (clip time %.3f s)", (double)sink, (double)sink_t);
    rc_scn_result r = run(rc_scn_random(RC_SCN_WALK, 1029, 1, RC_PLACEMENT_PAPER, dur), "walk, small pushes, seed 1029");
    CHECK_MSG(r.recovered, "walk, small pushes, seed 1029: %s", r.fell ? "fell" : "still reacting");
}

/* Walks whose swinging foot met the support foot: its toe caught on the support heel (the feet's
 * friction held it there) and the trunk pitched over the stuck leg. Each fell on 6ffe58b (walk
 * 1157: one 26 N*s push on the forearm); the contacts between a character's left and right leg
 * are frictionless now, the foot slides off, and each recovers. */
static void test_swing_foot_slides_off_the_support_foot(void)
{
    static const uint32_t seeds[] = {1157, 1012, 1027, 1051};
    double dur = clip_duration(RC_SCN_WALK);
    for (size_t i = 0; i < sizeof seeds / sizeof seeds[0]; ++i) {
        rc_scn_case c = rc_scn_random(RC_SCN_WALK, seeds[i], 0, RC_PLACEMENT_PAPER, dur);
        char what[64];
        snprintf(what, sizeof what, "walk, random pushes, seed %u", (unsigned)seeds[i]);
        rc_scn_result r = run(c, what);
        CHECK_MSG(r.recovered, "%s: %s", what, r.fell ? "fell" : "still reacting");
    }
}

/* rc_params.stance_hip_balance: random sequences of 10-60 N*s that fall with the paper's drives
 * (each fell on 5235c48, the default then and now) recover once the stance hip takes the swing
 * hip's reaction off the pelvis: the trunk no longer pitches over the stance leg while the foot
 * swings. */
static void test_stance_hip_balance(void)
{
    static const struct { rc_scn_motion m; uint32_t seed; } cases[] = {
        {RC_SCN_WALK, 1013}, {RC_SCN_WALK, 1041}, {RC_SCN_WALK, 1149}, {RC_SCN_WALK, 1160}, {RC_SCN_RUN, 2064}, {RC_SCN_RUN, 2158}};
    rc_scn_env env = g_env;
    snprintf(env.param_names[0], sizeof env.param_names[0], "%s", "stance_hip_balance");
    env.param_values[0] = 1.0f;
    env.param_count = 1;
    for (size_t i = 0; i < sizeof cases / sizeof cases[0]; ++i) {
        rc_scn_case c = rc_scn_random(cases[i].m, cases[i].seed, 0, RC_PLACEMENT_PAPER, clip_duration(cases[i].m));
        char what[80];
        snprintf(what, sizeof what, "%s, random pushes, seed %u, stance_hip_balance", cases[i].m == RC_SCN_RUN ? "run" : "walk",
                 (unsigned)cases[i].seed);
        rc_scn_result r = run_in(&env, c, what);
        CHECK_MSG(r.recovered, "%s: %s", what, r.fell ? "fell" : "still reacting");
    }
}

/* Small pushes again and again while walking (all under 20 N*s, random parts, directions and
 * times 0.05-1.5 s apart): 8 of 50 fell on 86670f3. None may. */
static void test_small_pushes_while_walking(void)
{
    double dur = clip_duration(RC_SCN_WALK);
    int fell = 0, n = 0;
    for (uint32_t seed = 0; seed < 24; ++seed) {
        rc_scn_case c = rc_scn_random(RC_SCN_WALK, 7000u + seed, 1, RC_PLACEMENT_PAPER, dur);
        char what[64];
        snprintf(what, sizeof what, "walk, small pushes, seed %u", (unsigned)c.seed);
        rc_scn_result r = run(c, what);
        fell += r.fell, n++;
        CHECK_MSG(!r.small_push_fall, "%s fell after %d pushes under 20 N*s", what, (int)c.push_count);
    }
    printf("small pushes while walking: %d of %d fell\n", fell, n);
}

/* The blend back keeps planted feet where they stand: 35_17, chest, 30 N*s forward at clip time
 * 2.042 s slid the left foot 0.62 m; standing, head, 40 N*s from 315 deg, 8 cm. At most 2 cm
 * over the whole episode. */
static void test_blend_keeps_feet(void)
{
    double dur = clip_duration(RC_SCN_RUN);
    rc_scn_case run_case = rc_scn_make(RC_SCN_RUN, "chest", 0.0f, 30.0f, RC_ONSET_NONE, RC_PLACEMENT_PAPER);
    run_case.onset_clip_s = 2.042 > dur ? 2.042 - dur : 2.042;
    rc_scn_result a = run(run_case, "run, chest 30 N*s forward at 2.042 s");
    if (a.recovered) CHECK_MSG(a.foot_slide_m <= 0.02f, "run: slide %.3f m", (double)a.foot_slide_m);
    CHECK(!a.fell);
    rc_scn_result b = run(rc_scn_make(RC_SCN_STAND, "head", 315.0f, 40.0f, RC_ONSET_NONE, RC_PLACEMENT_PAPER),
                          "stand, head 40 N*s from 315 deg");
    CHECK(b.recovered);
    CHECK_MSG(b.foot_slide_m <= 0.02f, "stand: slide %.3f m", (double)b.foot_slide_m);
    /* the standing matrix's recoveries of the belly and chest at 20-60 N*s: none slides */
    const float imp[] = {20, 40, 60};
    for (int d = 0; d < 8; ++d)
        for (int i = 0; i < 3; ++i) {
            char what[64];
            snprintf(what, sizeof what, "stand, chest %.0f N*s from %d deg", (double)imp[i], 45 * d);
            rc_scn_result r = run(rc_scn_make(RC_SCN_STAND, "chest", 45.0f * (float)d, imp[i], RC_ONSET_NONE, RC_PLACEMENT_PAPER), what);
            if (r.recovered) CHECK_MSG(r.foot_slide_m <= 0.02f, "%s: slide %.3f m", what, (double)r.foot_slide_m);
        }
}

int main(void)
{
    test_bare_activation();
    test_run_activation_starts_at_the_animation_speed();
    test_activation_after_the_loop_seam();
    test_pushed_with_both_feet_in_the_air();
    test_swing_foot_slides_off_the_support_foot();
    test_activation_legs_start_apart();
    test_activation_keeps_the_feet_where_shown();
    test_bare_activation_keeps_the_joints_turning();
    test_blend_keeps_feet();
    test_small_pushes_while_walking();
    test_stance_hip_balance();
    return test_finish("test_wild");
}
