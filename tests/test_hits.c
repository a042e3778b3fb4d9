/* Upper-body hit reactions (issue 16): a walk (35_01) hit at the head, a shoulder or the chest with
 * a push its gait absorbs goes on walking (the phase stays KINEMATIC, no step, the shown root
 * within 5 cm of the clip's) while the upper body takes the hit physically: the bodies simulated
 * are in rc_character_state_ext.hit_bodies, RC_EVENT_HIT names the body, the hit joint turns away
 * from the clip's by more than the gait's sway alone turns it (upper_body_hits 0), and 1.2 s later
 * the pose is the clip's again. A push too big for the gait starts the whole body's reaction; a
 * push on the pelvis sways only. */
#include <math.h>
#include <string.h>

#include "test_scene.h"

#define FRAME (1.0f / 60.0f)

static float qangle_deg(const float a[4], const float b[4])
{
    float d = fabsf(a[0] * b[0] + a[1] * b[1] + a[2] * b[2] + a[3] * b[3]);
    return 2.0f * acosf(d > 1.0f ? 1.0f : d) * 57.2957795f;
}

typedef struct hit_run {
    int hit_events, hit_body, reacted, fell, not_kinematic;
    uint32_t bodies_during, bodies_after;
    float joint_peak_deg, root_dev_m, end_dev_deg;
} hit_run;

/* Walks 1 s, pushes `part` with impulse N*s from dir_deg (heading frame), walks 2 s more;
 * joint: the joint whose turn from the clip is measured. */
static hit_run walk_hit(const char* part, float dir_deg, float impulse, int hits, int32_t joint)
{
    hit_run r;
    memset(&r, 0, sizeof r);
    rc_motion_load_def ld = rc_default_motion_load_def();
    ld.scale = 0.056444f;
    ld.first_frame = 1;
    rc_motion_id m;
    CHECK_OK(rc_motion_load_bvh(RC_SHARED_DIR "/mocap/cmu/35_01.bvh", &ld, &m));
    CHECK_OK(rc_motion_set_target(m, 1.75f, NULL));
    rc_world_id w = scene_world(1, -9.81f);
    rc_character_def cd = rc_default_character_def();
    cd.params.upper_body_hits = hits;
    rc_pose p;
    rc_character_id c = scene_character_def(w, &cd, &p);
    int32_t body = -1;
    CHECK_OK(rc_body_from_name(part, &body));
    for (int f = 0; f < 180; ++f) {
        CHECK_OK(rc_motion_sample_pose(m, (f + 1) * (double)FRAME, RC_LOOP_ADVANCE, &p, NULL));
        CHECK_OK(rc_character_set_target_pose(c, &p));
        if (f == 60) {
            float a = scene_state(c).heading + dir_deg * 3.14159265f / 180.0f;
            const float j[3] = {impulse * sinf(a), 0.0f, impulse * cosf(a)};
            CHECK_OK(rc_character_apply_impulse(c, body, j, NULL, RC_SPACE_LOCAL));
        }
        CHECK_OK(rc_world_step(w, FRAME, NULL));
        rc_event ev[32];
        int32_t n = 0;
        CHECK_OK(rc_character_poll_events(c, ev, 32, &n));
        for (int i = 0; i < n; ++i) {
            if (ev[i].type == RC_EVENT_HIT) r.hit_events++, r.hit_body = ev[i].value;
            if (ev[i].type == RC_EVENT_REACT) r.reacted = 1;
            if (ev[i].type == RC_EVENT_FELL) r.fell = 1;
        }
        if (f < 60) continue;
        rc_pose o;
        CHECK_OK(rc_character_get_pose(c, &o));
        rc_character_state_ext x = scene_state_ext(c);
        r.not_kinematic |= scene_state(c).phase != RC_PHASE_KINEMATIC;
        if (f <= 80) r.bodies_during |= x.hit_bodies;
        if (f == 179) r.bodies_after = x.hit_bodies, r.end_dev_deg = qangle_deg(o.joint_rotations[joint], p.joint_rotations[joint]);
        if (f <= 100) r.joint_peak_deg = fmaxf(r.joint_peak_deg, qangle_deg(o.joint_rotations[joint], p.joint_rotations[joint]));
        r.root_dev_m = fmaxf(r.root_dev_m, hypotf(o.root_position[0] - p.root_position[0], o.root_position[2] - p.root_position[2]));
    }
    CHECK_OK(rc_world_destroy(w));
    CHECK_OK(rc_motion_destroy(m));
    return r;
}

static void check_walk_on(const char* what, const hit_run* r)
{
    CHECK_MSG(!r->reacted && !r->fell && !r->not_kinematic, "%s: the walk stopped (reacted %d, fell %d, left KINEMATIC %d)", what,
              r->reacted, r->fell, r->not_kinematic);
    CHECK_MSG(r->root_dev_m <= 0.05f, "%s: the root went %.1f cm from the clip's", what, (double)(r->root_dev_m * 100.0f));
}

static void hits_on_the_walk(void)
{
    static const struct { const char* part; float dir; int32_t joint; } cases[] = {
        {"head", 180.0f, RC_JOINT_NECK}, {"left_upper_arm", 180.0f, RC_JOINT_L_SHOULDER}, {"right_upper_arm", 0.0f, RC_JOINT_R_SHOULDER}};
    for (size_t k = 0; k < sizeof cases / sizeof cases[0]; ++k) {
        hit_run on = walk_hit(cases[k].part, cases[k].dir, 20.0f, 1, cases[k].joint);
        hit_run off = walk_hit(cases[k].part, cases[k].dir, 20.0f, 0, cases[k].joint);
        check_walk_on(cases[k].part, &on);
        check_walk_on(cases[k].part, &off);
        int32_t body = -1;
        CHECK_OK(rc_body_from_name(cases[k].part, &body));
        CHECK_MSG(on.hit_events == 1 && on.hit_body == body, "%s: %d HIT events, body %d", cases[k].part, on.hit_events, on.hit_body);
        CHECK_MSG(off.hit_events == 0, "%s: HIT events with upper_body_hits 0", cases[k].part);
        CHECK_MSG(on.bodies_during == 0xFEu, "%s: hit_bodies 0x%x while hit (abdomen, chest, head, arms: 0xfe)", cases[k].part,
                  (unsigned)on.bodies_during);
        CHECK_MSG(on.bodies_after == 0u && off.bodies_during == 0u, "%s: hit_bodies after 0x%x, without 0x%x", cases[k].part,
                  (unsigned)on.bodies_after, (unsigned)off.bodies_during);
        /* the hit shows: the joint turns twice as far from the clip as with the gait's sway alone, by 10 deg at least */
        CHECK_MSG(on.joint_peak_deg >= 10.0f && on.joint_peak_deg >= 2.0f * off.joint_peak_deg,
                  "%s: the joint turned %.1f deg from the clip (%.1f without the upper-body hit)", cases[k].part,
                  (double)on.joint_peak_deg, (double)off.joint_peak_deg);
        CHECK_MSG(on.end_dev_deg < 0.5f, "%s: %.2f deg from the clip 2 s after the hit", cases[k].part, (double)on.end_dev_deg);
        printf("%s 20 N*s: joint %.1f deg from the clip (%.1f without), root %.1f cm\n", cases[k].part, (double)on.joint_peak_deg,
               (double)off.joint_peak_deg, (double)(on.root_dev_m * 100.0f));
    }
    /* a push the gait cannot absorb: the whole body reacts, no upper-body hit */
    hit_run big = walk_hit("chest", 180.0f, 60.0f, 1, RC_JOINT_WAIST);
    CHECK_MSG(big.reacted && big.hit_events == 0, "60 N*s at the chest: reacted %d, HIT events %d", big.reacted, big.hit_events);
    /* the pelvis is not the upper body: the gait sways, nothing is simulated */
    hit_run pelvis = walk_hit("pelvis", 180.0f, 10.0f, 1, RC_JOINT_WAIST);
    check_walk_on("pelvis", &pelvis);
    CHECK_MSG(pelvis.hit_events == 0 && pelvis.bodies_during == 0u, "a push on the pelvis: %d HIT events", pelvis.hit_events);
}

static void standing_reacts_as_before(void)
{
    /* a standing character has no gait to absorb a push: it reacts with the whole body */
    rc_world_id w = scene_world(1, -9.81f);
    rc_character_def cd = rc_default_character_def();
    rc_pose p;
    rc_character_id c = scene_character_def(w, &cd, &p);
    const float j[3] = {0.0f, 0.0f, -10.0f};
    CHECK_OK(rc_character_apply_impulse(c, RC_BODY_HEAD, j, NULL, RC_SPACE_LOCAL));
    CHECK_OK(rc_world_step(w, FRAME, NULL));
    CHECK(scene_state(c).phase == RC_PHASE_REACTING);
    CHECK(scene_state_ext(c).hit_bodies == 0u);
    rc_params bad = rc_default_params();
    bad.upper_body_hits = 2;
    CHECK_RC(RC_ERR_INVALID_ARGUMENT, rc_character_set_params(c, &bad));
    CHECK_OK(rc_world_destroy(w));
}

int main(void)
{
    CHECK(strcmp(rc_event_name(RC_EVENT_HIT), "HIT") == 0);
    CHECK(rc_default_params().upper_body_hits == 1);
    hits_on_the_walk();
    standing_reacts_as_before();
    return test_finish("test_hits");
}
