/* The game's world (issue 12, items 6 and 7): one case per terrain family of rc_eval's `terrain`
 * family, through the same scenario runner, each asserting the family's physical property (the
 * terrain holds the bodies, nothing sinks in or passes through, nothing explodes, the bodies meet
 * what is in their way, a moving platform carries what stands on it) and, since the controller
 * asks the world where the ground is (src/reaction/ground.c), that the character stands and
 * recovers on it. On ee991b7, whose controller stood and stepped on the plane y = 0, these failed:
 * the 0.5 m box (targets at -1e9, fell), the four slope pushes (fell), on a kerb (the animation
 * 10 cm inside it, fell), the four wall pushes (an arm on the wall counted as a fall), the bumps
 * (feet 2.6-2.7 cm in them before the push). docs/eval/world.txt has the full sweep. */
#include "scenario.h"
#include "test_util.h"

static rc_scn_env g_env = {RC_SHARED_DIR, 1.0f / 60.0f, 6.0f, 0.0f, 0, 0, 0.0f, 0.0f, 0.0f, 0.0f, 0.0f, 0, {{0}}, {0}, 0, {NULL, NULL}, {0, 0}, {0.0f, 0.0f}};

static rc_scn_result run(rc_scn_case c, const char* what)
{
    rc_scn_result r;
    int32_t e = rc_scn_run(&g_env, &c, &r, NULL, NULL);
    CHECK_MSG(e == RC_OK, "%s: %s", what, rc_result_string(e));
    printf("%-40s %s, %d steps, fastest body %.2f m/s, deepest in a box %.1f cm, feet-ground gap at the push %.1f cm, "
           "at the end %.1f cm, most sunk while simulated %.1f cm\n", what,
           r.recovered ? "recovered" : r.fell ? "fell" : "still reacting", (int)r.steps, (double)r.max_body_speed,
           (double)(100.0f * r.max_shape_depth_m), (double)(100.0f * r.onset_feet_gap_m), (double)(100.0f * r.feet_ground_gap_m),
           (double)(100.0f * r.min_sim_feet_gap_m));
    CHECK_MSG(r.max_body_speed < 20.0f, "%s: a body at %.1f m/s", what, (double)r.max_body_speed);
    return r;
}

/* Standing on a 10 deg slope (the plane through the feet, the world's plane off) and pushed a
 * little: in KINEMATIC, before the push, the feet are on the slope (no sole corner floating or sunk
 * by more than 4 cm: a flat foot on 10 deg lifts its heel or toe 2-3 cm), and while the bodies are
 * simulated no foot sinks into it by more than 2 cm. */
static void test_slope(void)
{
    for (int d = 0; d < 360; d += 90) {
        rc_scn_case c = rc_scn_terrain_case(RC_SCN_TERRAIN_SLOPE, (float)d, 10.0f);
        c.terrain_angle_deg = 10.0f;
        char what[64];
        snprintf(what, sizeof what, "slope 10 deg, 10 N*s at %d deg", d);
        rc_scn_result r = run(c, what);
        CHECK_MSG(fabsf(r.onset_feet_gap_m) <= 0.04f, "%s: a foot %.1f cm off the slope before the push", what,
                  (double)(100.0f * r.onset_feet_gap_m));
        CHECK_MSG(r.min_sim_feet_gap_m >= -0.02f, "%s: a foot %.1f cm into the slope", what, (double)(100.0f * r.min_sim_feet_gap_m));
        CHECK_MSG(r.recovered, "%s: %s", what, r.fell ? "fell" : "still reacting");
    }
    /* steeper, harder: 30 N*s across a 20 deg slope and down it at 45 deg (the stepping foot goes
     * down the slope: the support knee bends for the depth, the swing clears the slope above the
     * target; on ee991b7 all fell, and with the ground queries alone too) */
    /* straight downhill on 15 and 20 deg: on 02c7d11 the 15 deg one kept walking back down the
     * slope for the whole episode (eq. 4's steps kept pace with the drift; the step now lands at
     * least at the capture point on a slope), and the 20 deg one, walking off the slope's end
     * with that guard but without a ground under the animation's foot, was thrown 1e9 m up at
     * the hand-back (run() checks every body's speed) */
    static const struct { float angle, dir; } cases[] = {{20.0f, 90.0f}, {20.0f, 135.0f}, {20.0f, 225.0f}, {20.0f, 270.0f},
                                                         {15.0f, 180.0f}, {20.0f, 180.0f}};
    for (size_t k = 0; k < sizeof cases / sizeof cases[0]; ++k) {
        rc_scn_case c = rc_scn_terrain_case(RC_SCN_TERRAIN_SLOPE, cases[k].dir, 30.0f);
        c.terrain_angle_deg = cases[k].angle;
        char what[64];
        snprintf(what, sizeof what, "slope %.0f deg, 30 N*s at %.0f deg", (double)cases[k].angle, (double)cases[k].dir);
        rc_scn_result r = run(c, what);
        CHECK_MSG(r.recovered, "%s: %s", what, r.fell ? "fell" : "still reacting");
        /* handed back where it stands, down the slope: the animation on the slope, not floating
         * where the ground was under the animation's own foot */
        CHECK_MSG(fabsf(r.feet_ground_gap_m) < 0.1f, "%s: the feet %.1f cm off the slope at the end", what,
                  (double)(100.0f * r.feet_ground_gap_m));
    }
}

/* A kerb (0.10 m) 0.3 m ahead, and the top of a stair (3 x 0.15 m) with its drop 0.3 m ahead,
 * pushed toward them at 30 and 50 N*s: no body inside a step's box by more than 2 cm (a foot is
 * stopped by the riser or stands on the step) and no simulated foot sinks 2 cm into the ground;
 * the animation stands on the step it is on, and (but for 50 N*s toward a stair's drop, printed)
 * the push is recovered with no step on an edge. */
static void test_steps(void)
{
    static const struct { const char* what; int levels; float rise; int down; float imp; int assert_it; } cases[] = {
        {"kerb ahead, 30 N*s toward it", 1, 0.10f, 0, 30.0f, 1},
        {"kerb ahead, 50 N*s toward it", 1, 0.10f, 0, 50.0f, 1},
        {"stair top, 50 N*s toward the drop", 3, 0.15f, 1, 50.0f, 1},
        {"on a kerb, 30 N*s toward the drop", 1, 0.10f, 1, 30.0f, 1}};
    for (size_t k = 0; k < sizeof cases / sizeof cases[0]; ++k) {
        rc_scn_case c = rc_scn_terrain_case(RC_SCN_TERRAIN_STEP, 0.0f, cases[k].imp);
        c.terrain_levels = cases[k].levels, c.terrain_rise_m = cases[k].rise, c.terrain_dist_m = 0.3f;
        c.terrain_down = cases[k].down;
        rc_scn_result r = run(c, cases[k].what);
        printf("  landings:");
        for (int i = 0; i < r.landing_count; ++i) printf(" %s", rc_scn_landing_name(r.landings[i]));
        printf("\n");
        if (!cases[k].assert_it) continue;
        CHECK_MSG(r.max_shape_depth_m <= 0.02f, "%s: a body %.1f cm inside a step", cases[k].what, (double)(100.0f * r.max_shape_depth_m));
        CHECK_MSG(r.min_sim_feet_gap_m >= -0.02f, "%s: a foot %.1f cm into the ground", cases[k].what,
                  (double)(100.0f * r.min_sim_feet_gap_m));
        /* the animation stands on the step it is on (the feet on its top, not inside it) */
        CHECK_MSG(fabsf(r.onset_feet_gap_m) <= 0.01f, "%s: the feet %.1f cm off the ground before the push", cases[k].what,
                  (double)(100.0f * r.onset_feet_gap_m));
        if (cases[k].imp > 40.0f && cases[k].down) continue; /* 50 N*s toward a stair's drop: printed (a limit) */
        CHECK_MSG(r.recovered, "%s: %s", cases[k].what, r.fell ? "fell" : "still reacting");
        CHECK_MSG(r.landings_edge == 0, "%s: %d steps landed on an edge", cases[k].what, (int)r.landings_edge);
    }
}

/* A wall 0.3 m behind and beside, pushed toward it hard: no body passes through, none explodes
 * (run() checks 20 m/s), and no body is deeper than 3 cm in it. */
static void test_wall(void)
{
    static const float dirs[] = {180.0f, 90.0f};
    for (int k = 0; k < 2; ++k)
        for (int imp = 30; imp <= 60; imp += 30) {
            rc_scn_case c = rc_scn_terrain_case(RC_SCN_TERRAIN_WALL, dirs[k], (float)imp);
            c.terrain_dir_deg = dirs[k], c.terrain_dist_m = 0.3f;
            char what[64];
            snprintf(what, sizeof what, "wall %s, %d N*s toward it", k ? "beside" : "behind", imp);
            rc_scn_result r = run(c, what);
            CHECK_MSG(!r.passed_through, "%s: a body passed through the wall", what);
            CHECK_MSG(r.max_shape_depth_m <= 0.03f, "%s: a body %.1f cm in the wall", what, (double)(100.0f * r.max_shape_depth_m));
            /* a body against the wall is not on the ground: leaning on it is not a fall */
            CHECK_MSG(r.recovered, "%s: %s", what, r.fell ? "fell" : "still reacting");
        }
}

/* A 0.4 m crate 0.35 m ahead, pushed toward it at 50 N*s: the bodies meet it (a contact event) and
 * do not pass into it. */
static void test_crate(void)
{
    rc_scn_case c = rc_scn_terrain_case(RC_SCN_TERRAIN_CRATE, 0.0f, 50.0f);
    c.terrain_dist_m = 0.35f, c.terrain_rise_m = 0.4f;
    rc_scn_result r = run(c, "crate ahead, 50 N*s toward it");
    CHECK_MSG(r.shape_touched, "the crate was not touched");
    CHECK_MSG(r.max_shape_depth_m <= 0.03f, "a body %.1f cm in the crate", (double)(100.0f * r.max_shape_depth_m));
}

/* Random bumps up to 4 cm: the heightfield holds the character (no simulated foot more than 2 cm
 * into it), the animation stands on the bumps (within 1 cm) and the push is recovered. */
static void test_heightfield(void)
{
    for (uint32_t seed = 1; seed <= 2; ++seed) {
        rc_scn_case c = rc_scn_terrain_case(RC_SCN_TERRAIN_HEIGHTFIELD, 45.0f * (float)seed, 30.0f);
        c.terrain_rise_m = 0.04f, c.seed = seed;
        char what[64];
        snprintf(what, sizeof what, "bumps (seed %u), 30 N*s", (unsigned)seed);
        rc_scn_result r = run(c, what);
        CHECK_MSG(r.min_sim_feet_gap_m >= -0.02f, "%s: a foot %.1f cm into the bumps", what, (double)(100.0f * r.min_sim_feet_gap_m));
        CHECK_MSG(r.recovered, "%s: %s", what, r.fell ? "fell" : "still reacting");
        CHECK_MSG(fabsf(r.onset_feet_gap_m) <= 0.01f, "%s: the feet %.1f cm off the bumps before the push", what,
                  (double)(100.0f * r.onset_feet_gap_m));
    }
}

/* A platform moving at 0.5 m/s (3 m over the episode): a character on it, activated (physics
 * takes over, no push), moves with it: it drifts less than 0.3 m relative to the platform. */
static void test_platform(void)
{
    rc_scn_case c = rc_scn_activation(RC_SCN_STAND, 0.0, RC_PLACEMENT_PAPER);
    snprintf(c.family, sizeof c.family, "terrain");
    c.terrain = RC_SCN_TERRAIN_PLATFORM, c.terrain_dir_deg = 90.0f, c.terrain_speed = 0.5f;
    rc_scn_result r = run(c, "platform at 0.5 m/s, activated");
    printf("  drift on the platform %.3f m\n", (double)r.platform_drift_m);
    CHECK_MSG(r.reacted, "the physics never took over");
    CHECK_MSG(r.platform_drift_m < 0.3f, "the ragdoll drifted %.2f m off the platform's motion", (double)r.platform_drift_m);
}

/* Two characters 0.8 m apart, one pushed into the other: they meet (the other reacts) and do not
 * interpenetrate deeper than 2 cm after 0.1 s; each ends recovered or fallen. */
static void test_two_characters(void)
{
    static const float imps[] = {40.0f, 80.0f};
    for (int k = 0; k < 2; ++k) {
        rc_scn_case c = rc_scn_terrain_case(RC_SCN_TERRAIN_TWO, 0.0f, imps[k]);
        c.terrain_dist_m = 0.8f;
        char what[64];
        snprintf(what, sizeof what, "two characters, %.0f N*s into the other", (double)imps[k]);
        rc_scn_result r = run(c, what);
        printf("  the other: %s; interpenetration after 0.1 s %.2f cm\n",
               r.other_fell ? "fell" : r.other_recovered ? (r.other_reacted ? "recovered" : "stood") : "still reacting",
               (double)(100.0f * r.max_interpenetration_m));
        CHECK_MSG(r.max_interpenetration_m <= 0.02f, "%s: %.1f cm deep", what, (double)(100.0f * r.max_interpenetration_m));
        if (k == 1) CHECK_MSG(r.other_reacted, "%s: the other was never touched", what);
        CHECK_MSG(r.recovered && (r.other_recovered || r.other_fell), "%s: %s, the other %s", what, r.recovered ? "recovered" : "did not recover",
                  r.other_recovered ? "recovered" : r.other_fell ? "fell" : "still reacting");
    }
}

/* The controller's ground comes from the world's query: on a 0.5 m box, with no ground plane, the
 * character stands on the box (KINEMATIC feet on its top) and a push from behind steps onto it,
 * each step's target at the box's height (on 2101ae2 the targets were at -1e9, the plane's
 * height without a plane, and the character fell). */
static void test_ground_from_the_query(void)
{
    rc_world_def wd = rc_default_world_def();
    wd.ground_enabled = 0;
    rc_world_id w;
    CHECK_RC(RC_OK, rc_world_create(&wd, &w));
    rc_shape_def sd = rc_default_shape_def();
    sd.type = RC_SHAPE_BOX;
    sd.half_extents[0] = 3.0f, sd.half_extents[1] = 0.25f, sd.half_extents[2] = 3.0f;
    sd.position[1] = 0.25f;
    rc_shape_id box;
    CHECK_RC(RC_OK, rc_world_add_shape(w, &sd, &box));
    rc_character_def cd = rc_default_character_def();
    cd.position[1] = 0.5f;
    rc_character_id c;
    CHECK_RC(RC_OK, rc_character_create(w, &cd, &c));
    for (int i = 0; i < 30; ++i) rc_world_step(w, 1.0f / 60.0f, NULL);
    rc_character_state st;
    rc_character_get_state(c, &st);
    const uint32_t feet = (1u << RC_BODY_L_FOOT) | (1u << RC_BODY_R_FOOT);
    CHECK_MSG(st.ground_contacts == feet, "KINEMATIC: bodies on the box 0x%x (the feet only: 0x%x)", (unsigned)st.ground_contacts,
              (unsigned)feet);
    float f[3] = {0.0f, 0.0f, 400.0f}, at[3] = {0.0f, 0.0f, 0.0f};
    CHECK_RC(RC_OK, rc_character_apply_force(c, RC_BODY_CHEST, f, at, RC_SPACE_LOCAL, 0.1f));
    int stepped = 0, targets_on_box = 0, fell = 0;
    for (int i = 0; i < 360; ++i) {
        rc_world_step(w, 1.0f / 60.0f, NULL);
        rc_character_get_state(c, &st);
        if (st.step_phase != RC_STEP_NONE) {
            stepped++;
            targets_on_box += fabsf(st.foot_target[1] - 0.5f) < 0.005f;
        }
        fell |= st.phase == RC_PHASE_FALLEN;
    }
    printf("on a 0.5 m box: %d substeps stepping, %d with the target on the box, %s\n", stepped, targets_on_box,
           fell ? "fell" : rc_phase_name(st.phase));
    CHECK_MSG(stepped > 0 && targets_on_box == stepped, "step targets off the box: %d of %d", stepped - targets_on_box, stepped);
    CHECK_MSG(!fell && st.phase == RC_PHASE_KINEMATIC, "on the box: %s", rc_phase_name(st.phase));
    rc_world_destroy(w);
}

/* A falling ragdoll lands on another character and pushes it: A, 0.6 m behind B, goes limp with a
 * shove toward B; its bodies strike B, which starts reacting (a dynamic body in contact with a
 * kinematic character) and is moved by the blow. */
static void test_ragdoll_falls_onto_another(void)
{
    rc_world_def wd = rc_default_world_def();
    rc_world_id w;
    CHECK_RC(RC_OK, rc_world_create(&wd, &w));
    rc_character_def cd = rc_default_character_def();
    rc_character_id a, b;
    cd.position[2] = -0.6f;
    CHECK_RC(RC_OK, rc_character_create(w, &cd, &a));
    cd.position[2] = 0.0f;
    CHECK_RC(RC_OK, rc_character_create(w, &cd, &b));
    for (int i = 0; i < 10; ++i) rc_world_step(w, 1.0f / 60.0f, NULL);
    rc_character_state sb0, sb;
    rc_character_get_state(b, &sb0);
    const float f[3] = {0.0f, 0.0f, 600.0f}, at[3] = {0.0f, 0.0f, 0.0f};
    CHECK_RC(RC_OK, rc_character_activate(a, 1));
    CHECK_RC(RC_OK, rc_character_apply_force(a, RC_BODY_CHEST, f, at, RC_SPACE_LOCAL, 0.1f));
    int reacted_at = -1;
    float moved = 0.0f; /* the farthest B's COM went from where it stood */
    for (int i = 0; i < 180; ++i) {
        rc_world_step(w, 1.0f / 60.0f, NULL);
        rc_character_get_state(b, &sb);
        if (reacted_at < 0 && sb.phase != RC_PHASE_KINEMATIC) reacted_at = i;
        float dx = sb.com[0] - sb0.com[0], dz = sb.com[2] - sb0.com[2];
        moved = fmaxf(moved, sqrtf(dx * dx + dz * dz));
    }
    printf("ragdoll onto another: B reacted at frame %d, its COM moved up to %.2f m, now %s\n", reacted_at, (double)moved, rc_phase_name(sb.phase));
    CHECK_MSG(reacted_at >= 0, "the other character never reacted to the falling ragdoll");
    CHECK_MSG(moved > 0.05f, "the other character was not pushed (%.3f m)", (double)moved);
    rc_world_destroy(w);
}

int main(void)
{
    test_ragdoll_falls_onto_another();
    test_ground_from_the_query();
    test_slope();
    test_steps();
    test_wall();
    test_crate();
    test_heightfield();
    test_platform();
    test_two_characters();
    return test_finish("test_terrain");
}
