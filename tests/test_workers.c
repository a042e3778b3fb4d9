/* Worker threads (rc_world_def.thread_count, enqueue_task/finish_task): one world of ten
 * characters (some far apart, a pair pushed into each other, a limp one falling onto another, one
 * walking a clip, one standing on a moving platform) steps bit for bit the same with 1, 2 and 4
 * workers of the built-in pool, and with 2 workers of an engine's job system (the callbacks).
 * The callbacks are seen running more than one world at a time, and fewer while the characters
 * that touch are gathered into one world. Under the sanitizers (RC_TEST_THREAD_ROUNDS=1) a shorter
 * scene with 1 and 2 workers of the pool and 2 of the callbacks. */
#include "test_threads_util.h" /* first: it sets _POSIX_C_SOURCE */

#include <math.h>
#include <stdint.h>
#include <stdlib.h>
#include <string.h>

#include "test_util.h"

#define N_CHARS 10
static int g_frames = 240; /* RC_TEST_THREAD_ROUNDS=1 (the sanitizer runs): 150 */

static uint64_t fnv(uint64_t h, const void* data, size_t n)
{
    const unsigned char* p = (const unsigned char*)data;
    for (size_t i = 0; i < n; ++i) h = (h ^ p[i]) * 1099511628211ull;
    return h;
}

/* An engine's job system, as small as it gets: enqueue starts one thread on the first half of
 * the items (worker 1), finish runs the second half here (worker 0) and joins. */
typedef struct job_task {
    rc_task_fn* fn;
    void* context;
    int32_t count, half;
    test_thread thread;
    int used;
} job_task;

typedef struct job_system {
    job_task task;
    int32_t enqueued, max_items, min_items;
    int inline_small; /* run every other task in place (enqueue returns NULL) */
} job_system;

static void job_run_first_half(void* arg)
{
    job_task* t = (job_task*)arg;
    t->fn(0, t->half, 1, t->context);
}

static void* job_enqueue(rc_task_fn* fn, int32_t count, int32_t min_range, void* context, void* user)
{
    job_system* js = (job_system*)user;
    (void)min_range;
    js->enqueued += 1;
    if (count > js->max_items) js->max_items = count;
    if (count < js->min_items) js->min_items = count;
    if (js->inline_small && js->enqueued % 2) {
        fn(0, count, 0, context);
        return NULL;
    }
    job_task* t = &js->task;
    t->fn = fn, t->context = context, t->count = count, t->half = count / 2;
    if (!test_thread_create(&t->thread, job_run_first_half, t)) { /* no thread: all of it here */
        fn(0, count, 0, context);
        return NULL;
    }
    t->used = 1;
    return t;
}

static void job_finish(void* handle, void* user)
{
    (void)user;
    job_task* t = (job_task*)handle;
    t->fn(t->half, t->count, 0, t->context);
    test_thread_join(t->thread);
    t->used = 0;
}

typedef struct run_result {
    uint64_t hash;
    int reacted[N_CHARS];
    int ok;
} run_result;

static run_result run(int32_t workers, job_system* js)
{
    run_result out;
    memset(&out, 0, sizeof out);
    out.hash = 1469598103934665603ull;
    rc_world_def wd = rc_default_world_def();
    wd.thread_count = workers;
    if (js) {
        wd.enqueue_task = job_enqueue;
        wd.finish_task = job_finish;
        wd.user_task_context = js;
    }
    rc_world_id w;
    if (rc_world_create(&wd, &w) != RC_OK) {
        fprintf(stderr, "world with %d workers: %s\n", (int)workers, rc_last_error());
        return out;
    }
    /* a platform that moves under character 9 */
    rc_shape_def sd = rc_default_shape_def();
    sd.type = RC_SHAPE_BOX;
    sd.kinematic = 1;
    sd.half_extents[0] = 0.8f, sd.half_extents[1] = 0.05f, sd.half_extents[2] = 0.8f;
    sd.position[0] = 12.0f, sd.position[1] = 0.05f, sd.position[2] = 0.0f;
    rc_shape_id platform;
    CHECK(rc_world_add_shape(w, &sd, &platform) == RC_OK);

    static const float pos[N_CHARS][3] = {
        {0, 0, 0}, {3, 0, 0}, {-3, 0, 0}, /* alone */
        {0, 0, 4}, {0.75f, 0, 4},         /* a pair pushed into each other */
        {6, 0, 0}, {6, 0, 0.9f},          /* 6 falls limp onto 5 */
        {-6, 0, 3},                       /* walks a clip */
        {-6, 0, -3},                      /* pushed twice */
        {12, 0.1f, 0},                    /* on the platform */
    };
    rc_character_id c[N_CHARS];
    for (int i = 0; i < N_CHARS; ++i) {
        rc_character_def cd = rc_default_character_def();
        memcpy(cd.position, pos[i], sizeof cd.position);
        cd.mass = 60.0f + 2.0f * (float)i;
        CHECK(rc_character_create(w, &cd, &c[i]) == RC_OK);
    }
    rc_motion_id clip = {0, 0};
    rc_motion_load_def ld = rc_default_motion_load_def();
    ld.scale = 0.056444f;
    ld.first_frame = 1;
    CHECK(rc_motion_load_bvh(RC_SHARED_DIR "/mocap/cmu/35_01.bvh", &ld, &clip) == RC_OK);
    CHECK(rc_motion_set_target(clip, 1.75f, NULL) == RC_OK);

    const float dt = 1.0f / 60.0f;
    for (int f = 0; f < g_frames; ++f) {
        rc_pose p;
        if (rc_motion_sample_pose(clip, 1.0 + f * dt, RC_LOOP_ADVANCE, &p, NULL) == RC_OK) {
            p.root_position[0] += pos[7][0], p.root_position[2] += pos[7][2];
            rc_character_set_target_pose(c[7], &p);
        }
        float t = (float)f * dt;
        float ppos[3] = {12.0f + 0.4f * t, 0.05f, 0.0f}, prot[4] = {0, 0, 0, 1}, plin[3] = {0.4f, 0, 0}, pang[3] = {0, 0, 0};
        rc_shape_set_transform(w, platform, ppos, prot, plin, pang);
        if (f == 20) {
            float f0[3] = {350, 0, 100}, f1[3] = {-300, 0, 250}, f2[3] = {0, 0, -300};
            rc_character_apply_force(c[0], RC_BODY_CHEST, f0, NULL, RC_SPACE_WORLD, 0.1f);
            rc_character_apply_force(c[1], RC_BODY_PELVIS, f1, NULL, RC_SPACE_WORLD, 0.1f);
            rc_character_apply_force(c[2], RC_BODY_HEAD, f2, NULL, RC_SPACE_WORLD, 0.1f);
            float toward[3] = {450, 0, 0}, back[3] = {-450, 0, 0};
            rc_character_apply_force(c[3], RC_BODY_CHEST, toward, NULL, RC_SPACE_WORLD, 0.1f);
            rc_character_apply_force(c[4], RC_BODY_CHEST, back, NULL, RC_SPACE_WORLD, 0.1f);
            rc_character_activate(c[6], 1);
            float tip[3] = {0, 0, -400};
            rc_character_apply_force(c[6], RC_BODY_CHEST, tip, NULL, RC_SPACE_WORLD, 0.1f);
            float walk[3] = {0, 0, 300}, side[3] = {250, 0, 0};
            rc_character_apply_force(c[7], RC_BODY_CHEST, walk, NULL, RC_SPACE_WORLD, 0.1f);
            rc_character_apply_force(c[8], RC_BODY_ABDOMEN, side, NULL, RC_SPACE_WORLD, 0.1f);
            rc_character_apply_force(c[9], RC_BODY_CHEST, side, NULL, RC_SPACE_WORLD, 0.1f);
        }
        if (f == 110) {
            float again[3] = {-300, 0, -200};
            rc_character_apply_force(c[8], RC_BODY_CHEST, again, NULL, RC_SPACE_WORLD, 0.1f);
        }
        if (rc_world_step(w, dt, NULL) != RC_OK) {
            fprintf(stderr, "step %d with %d workers: %s\n", f, (int)workers, rc_last_error());
            rc_world_destroy(w);
            return out;
        }
        for (int i = 0; i < N_CHARS; ++i) {
            rc_transform tr[RC_BODY_COUNT];
            int32_t count;
            rc_character_state st;
            rc_character_get_body_transforms(c[i], tr, RC_BODY_COUNT, &count);
            rc_character_get_state(c[i], &st);
            out.hash = fnv(out.hash, tr, sizeof tr);
            out.hash = fnv(out.hash, &st, sizeof st);
            rc_event ev[16];
            int32_t ne = 0;
            rc_character_poll_events(c[i], ev, 16, &ne);
            for (int e = 0; e < ne; ++e)
                if (ev[e].type == RC_EVENT_REACT) out.reacted[i] = 1;
        }
    }
    rc_motion_destroy(clip);
    CHECK(rc_world_destroy(w) == RC_OK);
    out.ok = 1;
    return out;
}

int main(void)
{
    /* under the sanitizers (RC_TEST_THREAD_ROUNDS=1, 10x slower) a shorter scene and the
     * essential counts: 1 and 2 workers of the pool, 2 of an engine's callbacks */
    const char* env = getenv("RC_TEST_THREAD_ROUNDS");
    int quick = env && atoi(env) == 1;
    if (quick) g_frames = 150;
    run_result one = run(1, NULL);
    CHECK_MSG(one.ok, "1 worker: the run failed");
    /* the scene does what it is for: every pushed character reacts, and so does the one the limp
     * ragdoll falls on (5, never pushed) */
    for (int i = 0; i < N_CHARS; ++i) CHECK_MSG(one.reacted[i], "character %d never reacted", i);

    if (!quick) {
        run_result again = run(1, NULL);
        CHECK_MSG(again.hash == one.hash, "1 worker twice: %016llx, %016llx", (unsigned long long)again.hash,
                  (unsigned long long)one.hash);
    }
    static const int32_t counts[] = {2, 4};
    for (int k = 0; k < (quick ? 1 : 2); ++k) {
        run_result r = run(counts[k], NULL);
        CHECK_MSG(r.ok, "%d workers: the run failed", (int)counts[k]);
        CHECK_MSG(r.hash == one.hash, "%d workers (built-in pool): %016llx, 1 worker: %016llx", (int)counts[k],
                  (unsigned long long)r.hash, (unsigned long long)one.hash);
    }
    job_system js;
    memset(&js, 0, sizeof js);
    js.min_items = 1 << 30;
    run_result cb = run(2, &js);
    CHECK_MSG(cb.ok, "2 workers (callbacks): the run failed");
    CHECK_MSG(cb.hash == one.hash, "2 workers (engine callbacks): %016llx, 1 worker: %016llx", (unsigned long long)cb.hash,
              (unsigned long long)one.hash);
    CHECK_MSG(js.enqueued > 0, "the engine's enqueue_task was never called");
    /* ten characters alone and the platform: eleven worlds; fewer while some are gathered */
    CHECK_MSG(js.max_items >= N_CHARS, "at most %d worlds stepped at once (10 characters apart)", (int)js.max_items);
    CHECK_MSG(js.min_items < js.max_items, "the touching characters were never gathered into one world (%d..%d)",
              (int)js.min_items, (int)js.max_items);

    if (quick) return test_finish("test_workers");
    job_system inl;
    memset(&inl, 0, sizeof inl);
    inl.min_items = 1 << 30;
    inl.inline_small = 1;
    run_result in = run(3, &inl);
    CHECK_MSG(in.ok && in.hash == one.hash, "3 workers, callbacks that run every other task in place: %016llx",
              (unsigned long long)in.hash);
    return test_finish("test_workers");
}
