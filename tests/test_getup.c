/* Getting up (issue 16): a ragdoll pushed over and at rest gets up with the built-in motion (from
 * its front and from its back) or with a clip, and is handed back to its animation: GET_UP, then
 * RECOVERED with the body upright within 5 degrees, then KINEMATIC, within 4 s of coming to rest,
 * standing near where it lay with the animation aligned to it. The clip is one a test writes: the
 * built-in get-up recorded as a BVH on a CMU skeleton, slowed down by a tenth, loaded back and
 * retargeted, then used by a body that fell another way. A push on its feet starts a reaction, an
 * early one a fall. Bad calls are refused and leave the character as it was. */
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "test_scene.h"

#define FRAME (1.0f / 60.0f)
#define CHECK_EQ(a, b) CHECK_MSG((a) == (b), "%s = %d, expected %d", #a, (int)(a), (int)(b))

typedef struct getup_run {
    int fell, rested, got_up, recovered, kinematic, fell_again, reacted;
    int32_t lying, get_up_value;
    double rest_t, recovered_t, kinematic_t;
    float tilt_at_recovered, max_progress, force, rest_pelvis[3], rest_head[3], rest_feet[3], end_pelvis[3], lying_heading;
    rc_pose* recorded; /* when asked: the pose every frame from GET_UP to RECOVERED */
    int32_t recorded_count;
} getup_run;

/* A push of impulse N*s from dir_deg at the chest of a default character (facing +Z, heading
 * rad), then frames until it rests; then get_up(poses) and frames until KINEMATIC (or 8 s).
 * push_at >= 0: a 60 N*s push forward at that get-up progress. */
static getup_run fall_and_get_up(float dir_deg, float heading, const rc_pose* poses, int32_t count, float push_at,
                                 int record)
{
    getup_run r;
    memset(&r, 0, sizeof r);
    rc_world_id w = scene_world(1, -9.81f);
    rc_character_def cd = rc_default_character_def();
    cd.heading = heading;
    rc_pose p;
    rc_character_id c = scene_character_def(w, &cd, &p);
    for (int f = 0; f < 20; ++f) {
        CHECK_OK(rc_character_set_target_pose(c, &p));
        CHECK_OK(rc_world_step(w, FRAME, NULL));
    }
    float a = dir_deg * 3.14159265f / 180.0f;
    const float force[3] = {2000.0f * sinf(a), 0.0f, 2000.0f * cosf(a)}; /* 200 N*s over 0.1 s */
    CHECK_OK(rc_character_apply_force(c, RC_BODY_CHEST, force, NULL, RC_SPACE_LOCAL, 0.1f));
    int capacity = record ? 600 : 0, pushed = 0;
    if (record) r.recorded = (rc_pose*)calloc((size_t)capacity, sizeof(rc_pose));
    for (int f = 0; f < 60 * 20; ++f) {
        CHECK_OK(rc_character_set_target_pose(c, &p));
        CHECK_OK(rc_world_step(w, FRAME, NULL));
        rc_event ev[64];
        int32_t n = 0;
        CHECK_OK(rc_character_poll_events(c, ev, 64, &n));
        for (int i = 0; i < n; ++i) {
            if (ev[i].type == RC_EVENT_FELL && !r.got_up) r.fell = 1;
            if (ev[i].type == RC_EVENT_FELL && r.got_up) r.fell_again = 1;
            if (ev[i].type == RC_EVENT_REACT && r.got_up) r.reacted = 1;
            if (ev[i].type == RC_EVENT_GET_UP) r.get_up_value = ev[i].value;
            if (ev[i].type == RC_EVENT_RECOVERED && r.got_up && !r.recovered) {
                r.recovered = 1;
                r.recovered_t = ev[i].time;
                r.tilt_at_recovered = scene_state(c).tilt;
            }
            if (ev[i].type == RC_EVENT_KINEMATIC && r.got_up && !r.kinematic) r.kinematic = 1, r.kinematic_t = ev[i].time;
            if (ev[i].type == RC_EVENT_AT_REST && ev[i].value != RC_LYING_NONE && !r.rested) {
                r.rested = 1;
                r.rest_t = ev[i].time;
                r.lying = ev[i].value;
                r.lying_heading = scene_state_ext(c).lying_heading;
                rc_transform t[RC_BODY_COUNT];
                int32_t nb = 0;
                CHECK_OK(rc_character_get_body_transforms(c, t, RC_BODY_COUNT, &nb));
                memcpy(r.rest_pelvis, t[RC_BODY_PELVIS].position, sizeof r.rest_pelvis);
                memcpy(r.rest_head, t[RC_BODY_HEAD].position, sizeof r.rest_head);
                for (int k = 0; k < 3; ++k) r.rest_feet[k] = 0.5f * (t[RC_BODY_L_FOOT].position[k] + t[RC_BODY_R_FOOT].position[k]);
                CHECK_EQ(rc_character_get_up(c, poses, count, FRAME), RC_OK);
                CHECK_EQ(scene_state(c).phase, RC_PHASE_GETTING_UP);
                r.got_up = 1;
            }
        }
        if (r.got_up && !r.recovered && scene_state(c).phase == RC_PHASE_GETTING_UP) {
            rc_character_state_ext x = scene_state_ext(c);
            r.max_progress = fmaxf(r.max_progress, x.get_up_progress);
            r.force = x.get_up_force;
            if (record && r.recorded_count < capacity) CHECK_OK(rc_character_get_pose(c, &r.recorded[r.recorded_count++]));
            if (push_at >= 0.0f && !pushed && x.get_up_progress >= push_at) {
                const float shove[3] = {0.0f, 0.0f, 60.0f};
                CHECK_OK(rc_character_apply_impulse(c, RC_BODY_CHEST, shove, NULL, RC_SPACE_LOCAL));
                pushed = 1;
            }
        }
        if (r.kinematic || r.fell_again || r.reacted) break;
    }
    rc_transform t[RC_BODY_COUNT];
    int32_t nb = 0;
    CHECK_OK(rc_character_get_body_transforms(c, t, RC_BODY_COUNT, &nb));
    memcpy(r.end_pelvis, t[RC_BODY_PELVIS].position, sizeof r.end_pelvis);
    if (r.kinematic) {
        rc_pose out;
        CHECK_OK(rc_character_get_pose(c, &out));
        /* standing on its feet on the ground, not lying */
        CHECK_MSG(out.root_position[1] > 0.8f, "pelvis at %.2f m after the get-up", (double)out.root_position[1]);
    }
    CHECK_OK(rc_world_destroy(w));
    return r;
}

/* How far p is from the segment a-b, along the ground. */
static float dist_to_segment_xz(const float p[3], const float a[3], const float b[3])
{
    float dx = b[0] - a[0], dz = b[2] - a[2], l2 = dx * dx + dz * dz;
    float u = l2 > 0.0f ? ((p[0] - a[0]) * dx + (p[2] - a[2]) * dz) / l2 : 0.0f;
    u = u < 0.0f ? 0.0f : u > 1.0f ? 1.0f : u;
    return hypotf(p[0] - (a[0] + u * dx), p[2] - (a[2] + u * dz));
}

static void check_stood(const char* what, const getup_run* r)
{
    CHECK_MSG(r->fell && r->rested, "%s: the push did not end at rest on the ground", what);
    CHECK_MSG(r->recovered && r->kinematic, "%s: not handed back (recovered %d, kinematic %d, fell again %d)", what, r->recovered,
              r->kinematic, r->fell_again);
    CHECK_MSG(!r->fell_again, "%s: fell again", what);
    CHECK_MSG(r->kinematic_t - r->rest_t <= 4.0, "%s: KINEMATIC %.2f s after coming to rest (at most 4 s)", what,
              r->kinematic_t - r->rest_t);
    CHECK_MSG(r->tilt_at_recovered <= 5.0f * 3.14159265f / 180.0f, "%s: leaning %.1f deg when handed back", what,
              (double)(r->tilt_at_recovered * 180.0f / 3.14159265f));
    CHECK_MSG(r->max_progress > 0.9f, "%s: get_up_progress reached %.2f", what, (double)r->max_progress);
    CHECK_MSG(r->force > 0.0f && r->force <= 2.0f + 1e-4f, "%s: get_up_force %.2f body weights", what, (double)r->force);
    /* it stands up where it lay: its pelvis within a metre of where its pelvis lay (the built-in
     * motion rises over the knees), not somewhere else */
    float off = dist_to_segment_xz(r->end_pelvis, r->rest_head, r->rest_feet);
    float moved = hypotf(r->end_pelvis[0] - r->rest_pelvis[0], r->end_pelvis[2] - r->rest_pelvis[2]);
    CHECK_MSG(moved < 1.0f, "%s: stood up %.2f m from where its pelvis lay", what, (double)moved);
    printf("%s: lying %d, KINEMATIC %.2f s after rest, %.1f deg when handed back, trunk force %.2f BW, %.2f m off the line it lay on, "
           "%.2f m from its pelvis\n", what, (int)r->lying, r->kinematic_t - r->rest_t, (double)(r->tilt_at_recovered * 180.0f / 3.14159265f),
           (double)r->force, (double)off, (double)moved);
}

static void built_in(void)
{
    getup_run front = fall_and_get_up(0.0f, 0.0f, NULL, 0, -1.0f, 0);
    CHECK_EQ(front.get_up_value, 0);
    CHECK_MSG(front.lying == RC_LYING_FACE_DOWN || front.lying == RC_LYING_SIDE, "pushed forward, lying %d", (int)front.lying);
    check_stood("built-in, pushed forward", &front);
    getup_run back = fall_and_get_up(180.0f, 0.0f, NULL, 0, -1.0f, 0);
    CHECK_EQ(back.lying, RC_LYING_FACE_UP);
    check_stood("built-in, pushed from the front (lying on its back)", &back);
    getup_run turned = fall_and_get_up(90.0f, 2.0f, NULL, 0, -1.0f, 0);
    check_stood("built-in, heading 2 rad, pushed from the side", &turned);
}

static void pushes(void)
{
    /* early: still on the ground, a push makes it fall again */
    getup_run early = fall_and_get_up(0.0f, 0.0f, NULL, 0, 0.2f, 0);
    CHECK_MSG(early.fell_again && !early.reacted, "a push early in the get-up: fell again %d, reacted %d", early.fell_again,
              early.reacted);
    /* late: on its feet, the push starts a reaction */
    getup_run late = fall_and_get_up(0.0f, 0.0f, NULL, 0, 0.97f, 0);
    CHECK_MSG(late.reacted && !late.fell_again, "a push on its feet: reacted %d, fell again %d", late.reacted, late.fell_again);
}

/* The recorded get-up written as a BVH on 35_01's skeleton with its frame time a tenth longer,
 * loaded back and retargeted; out: the poses (caller frees). */
static rc_pose* edited_clip(const getup_run* rec, int32_t* out_count, float* out_frame_time)
{
    rc_motion_id skel, m, back;
    rc_motion_load_def ld = rc_default_motion_load_def();
    ld.scale = 0.056444f;
    ld.first_frame = 1;
    CHECK_OK(rc_motion_load_bvh(RC_SHARED_DIR "/mocap/cmu/35_01.bvh", &ld, &skel));
    CHECK_OK(rc_motion_set_target(skel, 1.75f, NULL));
    CHECK_OK(rc_motion_create_recording(skel, FRAME, &m));
    for (int32_t i = 0; i < rec->recorded_count; ++i) CHECK_OK(rc_motion_append_pose(m, &rec->recorded[i]));
    int32_t len = 0;
    CHECK_OK(rc_motion_save_bvh_memory(m, 1.0f, NULL, 0, &len));
    char* text = (char*)malloc((size_t)len + 64);
    CHECK_OK(rc_motion_save_bvh_memory(m, 1.0f, text, len + 1, &len));
    /* the edit: slower by a tenth */
    char* ft = strstr(text, "Frame Time:");
    CHECK(ft != NULL);
    char* eol = strchr(ft, '\n');
    char line[64];
    snprintf(line, sizeof line, "Frame Time: %.6f", (double)(FRAME * 1.1f));
    size_t tail = strlen(eol);
    char* edited = (char*)malloc((size_t)(ft - text) + strlen(line) + tail + 1);
    memcpy(edited, text, (size_t)(ft - text));
    strcpy(edited + (ft - text), line);
    strcat(edited, eol);
    FILE* f = fopen("test_getup_clip.bvh", "wb");
    CHECK(f != NULL);
    if (f) fputs(edited, f), fclose(f);
    rc_motion_load_def plain = rc_default_motion_load_def();
    CHECK_OK(rc_motion_load_bvh("test_getup_clip.bvh", &plain, &back));
    CHECK_OK(rc_motion_set_target(back, 1.75f, NULL));
    int32_t n = 0;
    CHECK_OK(rc_motion_get_poses(back, NULL, NULL, 0, &n));
    CHECK_MSG(n == rec->recorded_count, "the clip has %d frames, recorded %d", (int)n, (int)rec->recorded_count);
    rc_pose* poses = (rc_pose*)calloc((size_t)n, sizeof(rc_pose));
    CHECK_OK(rc_motion_get_poses(back, poses, NULL, n, &n));
    float frame_time = 0.0f;
    CHECK_OK(rc_motion_get_frame_time(back, &frame_time));
    CHECK_NEAR(frame_time, FRAME * 1.1f, 1e-5);
    CHECK_OK(rc_motion_destroy(back));
    CHECK_OK(rc_motion_destroy(m));
    CHECK_OK(rc_motion_destroy(skel));
    free(text);
    free(edited);
    *out_count = n;
    *out_frame_time = frame_time;
    return poses;
}

static void clip(void)
{
    /* the clip: the built-in get-up from a face-down fall, recorded */
    getup_run rec = fall_and_get_up(0.0f, 0.0f, NULL, 0, -1.0f, 1);
    CHECK_MSG(rec.recorded_count > 60, "recorded %d poses", (int)rec.recorded_count);
    int32_t n = 0;
    float ft = 0.0f;
    rc_pose* poses = edited_clip(&rec, &n, &ft);
    free(rec.recorded);
    /* used by a body turned 1 rad that fell forward and a little sideways */
    getup_run used = fall_and_get_up(30.0f, 1.0f, poses, n, -1.0f, 0);
    CHECK_EQ(used.get_up_value, 1);
    check_stood("a recorded, slowed clip, heading 1 rad", &used);
    free(poses);
}

static void refused(void)
{
    rc_world_id w = scene_world(1, -9.81f);
    rc_pose p;
    rc_character_def cd = rc_default_character_def();
    rc_character_id c = scene_character_def(w, &cd, &p);
    CHECK_RC(RC_ERR_WRONG_STATE, rc_character_get_up(c, NULL, 0, 0.0f)); /* KINEMATIC */
    CHECK_OK(rc_character_activate(c, 1));
    CHECK_EQ(scene_state(c).phase, RC_PHASE_FALLEN);
    rc_pose two[2] = {p, p};
    CHECK_RC(RC_ERR_INVALID_ARGUMENT, rc_character_get_up(c, NULL, 3, FRAME));
    CHECK_RC(RC_ERR_INVALID_ARGUMENT, rc_character_get_up(c, two, 1, FRAME));
    CHECK_RC(RC_ERR_INVALID_ARGUMENT, rc_character_get_up(c, two, 5000, FRAME));
    CHECK_RC(RC_ERR_INVALID_ARGUMENT, rc_character_get_up(c, two, 2, 0.0f));
    CHECK_RC(RC_ERR_INVALID_ARGUMENT, rc_character_get_up(c, two, 2, NAN));
    CHECK_RC(RC_ERR_INVALID_ARGUMENT, rc_character_get_up(c, two, 2, 2.0f));
    two[1].root_position[1] = NAN;
    CHECK_RC(RC_ERR_NOT_FINITE, rc_character_get_up(c, two, 2, FRAME));
    CHECK(strstr(rc_last_error(), "pose 1 of 2") != NULL);
    CHECK_EQ(scene_state(c).phase, RC_PHASE_FALLEN); /* unchanged */
    CHECK_OK(rc_character_set_lod(c, 0));
    CHECK_RC(RC_ERR_WRONG_STATE, rc_character_get_up(c, NULL, 0, 0.0f));
    CHECK_OK(rc_character_set_lod(c, 1));
    CHECK_OK(rc_character_get_up(c, NULL, 0, 0.0f));
    CHECK_EQ(scene_state(c).phase, RC_PHASE_GETTING_UP);
    CHECK_RC(RC_ERR_WRONG_STATE, rc_character_get_up(c, NULL, 0, 0.0f)); /* already getting up */
    scene_run(w, 0.5f);
    /* a reset ends it at once */
    CHECK_OK(rc_character_reset(c));
    CHECK_EQ(scene_state(c).phase, RC_PHASE_KINEMATIC);
    CHECK_EQ(scene_state_ext(c).get_up_force, 0.0f);
    CHECK_OK(rc_character_destroy(c));
    CHECK_OK(rc_world_destroy(w));
}

int main(void)
{
    refused();
    built_in();
    pushes();
    clip();
    return test_finish("test_getup");
}
