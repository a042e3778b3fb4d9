/* Worlds on threads (the reliability issue's finding 1): four worlds stepped at the same time on
 * four threads, each with pushed characters (one follows a walk clip sampled every frame, so the
 * motion calls cross threads too), give bit for bit the results the same worlds give stepped one
 * at a time. Before each world had its own ODE threading object and random generator, this
 * crashed or hung most runs, and the runs that finished differed from the first push on.
 *
 * RC_TEST_THREAD_ROUNDS (environment) sets how many concurrent rounds run (default 3). */
#include "test_threads_util.h" /* first: it sets _POSIX_C_SOURCE */

#include <stdint.h>

#include "test_util.h"

#define N_WORLDS 4
#define FRAMES 300

typedef struct job {
    int index;
    uint64_t hash;      /* of every body transform and state after every frame */
    int32_t error;      /* first failing call */
    char message[256];
    int recovered, fell; /* from the events, for a sanity check of the scenario */
} job;

static uint64_t fnv(uint64_t h, const void* data, size_t n)
{
    const unsigned char* p = (const unsigned char*)data;
    for (size_t i = 0; i < n; ++i) h = (h ^ p[i]) * 1099511628211ull;
    return h;
}

#define TRY_JOB(call)                                                                 \
    do {                                                                              \
        int32_t r_ = (call);                                                          \
        if (r_ != RC_OK && j->error == RC_OK) {                                       \
            j->error = r_;                                                            \
            snprintf(j->message, sizeof j->message, "%s: %s", #call, rc_last_error()); \
        }                                                                             \
    } while (0)

static void run_world(void* arg)
{
    job* j = (job*)arg;
    j->hash = 1469598103934665603ull;
    j->error = RC_OK;
    j->recovered = j->fell = 0;
    rc_world_def wd = rc_default_world_def();
    wd.seed = 7u + (uint32_t)j->index;
    rc_world_id w = {0, 0};
    TRY_JOB(rc_world_create(&wd, &w));
    /* world i: i % 2 + 1 characters standing side by side; world 1 walks a clip */
    int n = j->index % 2 + 1;
    rc_character_id c[2];
    for (int k = 0; k < n; ++k) {
        rc_character_def cd = rc_default_character_def();
        cd.position[0] = 2.0f * (float)k;
        cd.mass = 60.0f + 10.0f * (float)j->index;
        TRY_JOB(rc_character_create(w, &cd, &c[k]));
    }
    rc_motion_id clip = {0, 0};
    if (j->index == 1) {
        rc_motion_load_def ld = rc_default_motion_load_def();
        ld.scale = 0.056444f;
        ld.first_frame = 1;
        TRY_JOB(rc_motion_load_bvh(RC_SHARED_DIR "/mocap/cmu/35_01.bvh", &ld, &clip));
        TRY_JOB(rc_motion_set_target(clip, 1.75f, NULL));
    }
    static const int32_t parts[N_WORLDS] = {RC_BODY_CHEST, RC_BODY_ABDOMEN, RC_BODY_HEAD, RC_BODY_PELVIS};
    for (int f = 0; f < FRAMES && j->error == RC_OK; ++f) {
        if (clip.index1) {
            rc_pose p;
            TRY_JOB(rc_motion_sample_pose(clip, 1.0 + f / 60.0, RC_LOOP_ADVANCE, &p, NULL));
            TRY_JOB(rc_character_set_target_pose(c[0], &p));
        }
        if (f == 60 || f == 150) { /* a push of 30 N*s, and a second one later */
            float a = 0.7f * (float)j->index + (f == 150 ? 2.0f : 0.0f);
            float force[3] = {300.0f * sinf(a), 0.0f, 300.0f * cosf(a)};
            for (int k = 0; k < n; ++k) TRY_JOB(rc_character_apply_force(c[k], parts[j->index], force, NULL, RC_SPACE_WORLD, 0.1f));
        }
        TRY_JOB(rc_world_step(w, 1.0f / 60.0f, NULL));
        for (int k = 0; k < n; ++k) {
            rc_transform t[RC_BODY_COUNT];
            int32_t count;
            rc_character_state st;
            TRY_JOB(rc_character_get_body_transforms(c[k], t, RC_BODY_COUNT, &count));
            TRY_JOB(rc_character_get_state(c[k], &st));
            j->hash = fnv(j->hash, t, sizeof t);
            j->hash = fnv(j->hash, &st, sizeof st);
            rc_event ev[16];
            int32_t ne = 0;
            TRY_JOB(rc_character_poll_events(c[k], ev, 16, &ne));
            for (int e = 0; e < ne; ++e) {
                if (ev[e].type == RC_EVENT_RECOVERED) j->recovered++;
                if (ev[e].type == RC_EVENT_FELL) j->fell++;
            }
        }
    }
    if (clip.index1) TRY_JOB(rc_motion_destroy(clip));
    if (w.index1) TRY_JOB(rc_world_destroy(w));
}

int main(void)
{
    int rounds = 3;
    const char* env = getenv("RC_TEST_THREAD_ROUNDS");
    if (env && atoi(env) > 0) rounds = atoi(env);

    /* the reference: each world alone, one after the other, on this thread */
    job alone[N_WORLDS];
    for (int i = 0; i < N_WORLDS; ++i) {
        alone[i].index = i;
        run_world(&alone[i]);
        CHECK_MSG(alone[i].error == RC_OK, "world %d alone: %s", i, alone[i].message);
        CHECK_MSG(alone[i].recovered + alone[i].fell >= 1, "world %d: the pushes made no reaction that ended", i);
    }
    /* a second single-threaded run gives the same (replay) */
    job again;
    again.index = 2;
    run_world(&again);
    CHECK(again.hash == alone[2].hash);

    for (int r = 0; r < rounds; ++r) {
        job together[N_WORLDS];
        test_thread t[N_WORLDS];
        for (int i = 0; i < N_WORLDS; ++i) {
            together[i].index = i;
            CHECK(test_thread_create(&t[i], run_world, &together[i]));
        }
        for (int i = 0; i < N_WORLDS; ++i) test_thread_join(t[i]);
        for (int i = 0; i < N_WORLDS; ++i) {
            CHECK_MSG(together[i].error == RC_OK, "round %d world %d: %s", r, i, together[i].message);
            CHECK_MSG(together[i].hash == alone[i].hash, "round %d world %d: %016llx on 4 threads, %016llx alone", r, i,
                      (unsigned long long)together[i].hash, (unsigned long long)alone[i].hash);
        }
    }
    return test_finish("test_threads");
}
