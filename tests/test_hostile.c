/* Hostile and extreme input, as an attacker or a stress test would send it (the reliability
 * issue's findings 3 to 10): every case is refused with a specific code and message, or
 * accepted with finite output; nothing crashes, hangs or deadlocks, and a log callback may call
 * the library. Each block names the finding it covers. */
#include "test_threads_util.h" /* first: it sets _POSIX_C_SOURCE */

#include <float.h>
#include <stdint.h>
#if !defined(_WIN32)
#include <sys/stat.h>
#include <unistd.h>
#endif

#include "test_util.h"

#define BAD(code, call)                                                            \
    do {                                                                           \
        CHECK_RC(code, call);                                                      \
        CHECK_MSG(rc_last_error()[0] != '\0', "no message after %s", #call);      \
    } while (0)

static const char* k_tiny =
    "HIERARCHY\nROOT Hips\n{\n  OFFSET 0 0 0\n  CHANNELS 3 Zrotation Yrotation Xrotation\n"
    "  JOINT Spine\n  {\n    OFFSET 0 1 0\n    CHANNELS 3 Zrotation Yrotation Xrotation\n"
    "    End Site\n    {\n      OFFSET 0 1 0\n    }\n  }\n}\nMOTION\nFrames: 3\nFrame Time: %s\n"
    "0 0 0 10 0 0\n0 5 0 20 0 0\n0 10 0 30 0 0\n";

static int32_t load_text(const char* text, float scale, rc_motion_id* m)
{
    rc_motion_load_def d = rc_default_motion_load_def();
    d.scale = scale;
    return rc_motion_load_bvh_memory(text, (int32_t)strlen(text), &d, m);
}

static int all_finite(const float* v, int n)
{
    for (int i = 0; i < n; ++i)
        if (!isfinite(v[i])) return 0;
    return 1;
}

/* 3: a looped clip with a tiny frame time read past the clip (the wrap lost precision). */
static void tiny_frame_time(void)
{
    char text[1024];
    rc_motion_id m;
    snprintf(text, sizeof text, k_tiny, "1e-20");
    BAD(RC_ERR_PARSE, load_text(text, 1.0f, &m));
    CHECK(strstr(rc_last_error(), "Frame Time") != NULL);
    /* the smallest frame time accepted, sampled far away and in between, wraps inside the clip */
    snprintf(text, sizeof text, k_tiny, "1e-5");
    CHECK_OK(load_text(text, 1.0f, &m));
    float q[2 * 4], p[2 * 3];
    int32_t n = 0;
    const double times[] = {0.0, 1e-5, 2.5e-5, 3e-5 - 1e-18, 7.77, -3.3, 1e9, -1e9, 123456.789, 1e-300};
    for (size_t i = 0; i < sizeof times / sizeof times[0]; ++i)
        for (int32_t loop = RC_LOOP_NONE; loop <= RC_LOOP_ADVANCE; ++loop) {
            CHECK_OK(rc_motion_sample_joints(m, times[i], loop, q, p, 2, &n));
            CHECK_MSG(all_finite(q, 8) && all_finite(p, 6), "t = %g loop %d: non-finite sample", times[i], (int)loop);
            float len = sqrtf(q[0] * q[0] + q[1] * q[1] + q[2] * q[2] + q[3] * q[3]);
            CHECK_MSG(fabsf(len - 1.0f) < 1e-4f, "t = %g loop %d: |q| = %g", times[i], (int)loop, (double)len);
            /* the root's rotation is one of the frames' or between two neighbours */
            float ang = 2.0f * acosf(fminf(1.0f, fabsf(q[3]))) * 57.29578f;
            CHECK_MSG(ang <= 30.0f + 1e-3f, "t = %g loop %d: %g deg is outside the clip's 10..30", times[i], (int)loop, (double)ang);
        }
    BAD(RC_ERR_INVALID_ARGUMENT, rc_motion_sample_joints(m, 2e9, RC_LOOP_WRAP, q, p, 2, &n));
    /* a recording with a tiny frame time is refused too */
    rc_motion_id rec;
    BAD(RC_ERR_INVALID_ARGUMENT, rc_motion_create_recording(m, 1e-20f, &rec));
    CHECK_OK(rc_motion_create_recording(m, 1e-5f, &rec));
    CHECK_OK(rc_motion_destroy(rec));
    CHECK_OK(rc_motion_destroy(m));
}

/* 4: a DEBUG-level log callback that calls the library deadlocked on the first failing motion
 * call (logged under the process-wide lock); a re-entrant call cleared the outer message. */
typedef struct reentry {
    rc_motion_id motion;
    rc_world_id world;
    int calls, inner_ok;
    char message[256]; /* rc_last_error() on the thread that made the failing call */
} reentry;

static void reentrant_log(int32_t level, const char* msg, void* user)
{
    reentry* r = (reentry*)user;
    r->calls++;
    int32_t frames = 0;
    double t = 0;
    if (rc_motion_get_frame_count(r->motion, &frames) == RC_OK && frames == 3) r->inner_ok++;
    if (r->world.index1) rc_world_get_time(r->world, &t); /* succeeds, so it clears its own message */
}

static void failing_motion_call(void* arg)
{
    reentry* r = (reentry*)arg;
    float v[8];
    int32_t n;
    CHECK_RC(RC_ERR_INVALID_ARGUMENT, rc_motion_get_frame(r->motion, 99, v, 8, &n));
    snprintf(r->message, sizeof r->message, "%s", rc_last_error());
}

static void log_reentry(void)
{
    char text[1024];
    reentry r;
    memset(&r, 0, sizeof r);
    snprintf(text, sizeof text, k_tiny, "0.01");
    CHECK_OK(load_text(text, 1.0f, &r.motion));
    rc_world_def wd = rc_default_world_def();
    CHECK_OK(rc_world_create(&wd, &r.world));
    CHECK_OK(rc_set_log_callback(reentrant_log, &r, RC_LOG_DEBUG));
    run_with_watchdog("a failing motion call with a re-entrant log callback", failing_motion_call, &r, 10000);
    CHECK_MSG(r.calls >= 1 && r.inner_ok >= 1, "callback calls %d, inner calls that worked %d", r.calls, r.inner_ok);
    CHECK_MSG(strstr(r.message, "frame") != NULL, "the outer message is '%s'", r.message);
    /* a failing world call keeps its message although the callback made a call that succeeded */
    int before = r.calls;
    CHECK_RC(RC_ERR_INVALID_ARGUMENT, rc_world_step(r.world, -1.0f, NULL));
    CHECK(r.calls > before);
    CHECK_MSG(strstr(rc_last_error(), "dt") != NULL, "the outer message is '%s'", rc_last_error());
    CHECK_OK(rc_set_log_callback(NULL, NULL, RC_LOG_WARNING));
    CHECK_OK(rc_world_destroy(r.world));
    CHECK_OK(rc_motion_destroy(r.motion));
}

/* 5: a log callback that destroyed the world being stepped (use after free). */
typedef struct destroyer {
    rc_world_id world;
    int calls;
    int32_t destroy_rc;
} destroyer;

static void destroying_log(int32_t level, const char* msg, void* user)
{
    destroyer* d = (destroyer*)user;
    d->calls++;
    if (rc_world_is_valid(d->world)) d->destroy_rc = rc_world_destroy(d->world);
}

static void log_destroys_world(void)
{
    destroyer d;
    memset(&d, 0, sizeof d);
    d.destroy_rc = -999;
    rc_world_def wd = rc_default_world_def();
    wd.max_substeps = 2; /* a long dt is capped: a warning from inside the step */
    CHECK_OK(rc_world_create(&wd, &d.world));
    rc_character_def cd = rc_default_character_def();
    rc_character_id c;
    CHECK_OK(rc_character_create(d.world, &cd, &c));
    float push[3] = {0, 0, 400};
    CHECK_OK(rc_character_apply_force(c, RC_BODY_CHEST, push, NULL, RC_SPACE_WORLD, 0.1f));
    CHECK_OK(rc_set_log_callback(destroying_log, &d, RC_LOG_WARNING));
    int32_t sub = -1;
    int32_t r = rc_world_step(d.world, 0.5f, &sub);
    CHECK_MSG(r == RC_OK, "step returned %s", rc_result_string(r));
    /* the step ran to its end (its capped 2 substeps) before the callback destroyed the world;
     * before, the rest of the step ran on the freed world */
    CHECK_MSG(sub == 2, "%d substeps", (int)sub);
    CHECK_OK(rc_set_log_callback(NULL, NULL, RC_LOG_WARNING));
    CHECK_MSG(d.calls >= 1, "the capped step logged nothing");
    CHECK_MSG(d.destroy_rc == RC_OK, "the callback's destroy returned %s", rc_result_string(d.destroy_rc));
    CHECK(!rc_world_is_valid(d.world));
    CHECK(!rc_character_is_valid(c));
    BAD(RC_ERR_INVALID_HANDLE, rc_world_step(d.world, 1.0f / 60.0f, NULL));
}

/* 6: a def of the smallest accepted size whose params claim the full size was read past its
 * end. */
static void def_sizes_disagree(void)
{
    rc_world_def wd = rc_default_world_def();
    rc_world_id w;
    CHECK_OK(rc_world_create(&wd, &w));
    rc_character_def full = rc_default_character_def();
    size_t small = offsetof(rc_character_def, params) + offsetof(rc_params, c_f);
    unsigned char* buf = (unsigned char*)malloc(small); /* exactly the caller's bytes */
    memcpy(buf, &full, small);
    const size_t at_params = offsetof(rc_character_def, params);
    uint32_t size = (uint32_t)small, psize = (uint32_t)sizeof(rc_params);
    memcpy(buf, &size, sizeof size);
    memcpy(buf + at_params, &psize, sizeof psize);
    const rc_character_def* d = (const rc_character_def*)(const void*)buf;
    rc_character_id c;
    BAD(RC_ERR_BAD_DEF, rc_character_create(w, d, &c));
    CHECK(strstr(rc_last_error(), "params.struct_size") != NULL);
    psize = (uint32_t)offsetof(rc_params, c_f); /* the old params block: fine */
    memcpy(buf + at_params, &psize, sizeof psize);
    CHECK_OK(rc_character_create(w, d, &c));
    rc_proportions pr;
    psize = (uint32_t)sizeof(rc_params);
    memcpy(buf + at_params, &psize, sizeof psize);
    BAD(RC_ERR_BAD_DEF, rc_resolve_proportions(d, &pr));
    free(buf);
    CHECK_OK(rc_world_destroy(w));
}

/* 7: huge quaternions were accepted and came out as (0, 0, 0, 0). */
static void huge_quaternions(void)
{
    rc_world_def wd = rc_default_world_def();
    rc_world_id w;
    CHECK_OK(rc_world_create(&wd, &w));
    rc_character_def cd = rc_default_character_def();
    rc_character_id c;
    CHECK_OK(rc_character_create(w, &cd, &c));
    rc_pose p;
    CHECK_OK(rc_character_get_pose(c, &p));
    const float big[4][4] = {{0, 0, 0, 1e30f}, {3e19f, 0, 0, 0}, {FLT_MAX, FLT_MAX, 0, 0}, {1e-3f, 0, 0, 1e-3f}};
    for (int k = 0; k < 4; ++k) memcpy(p.joint_rotations[k], big[k], sizeof big[k]);
    memcpy(p.root_rotation, big[0], sizeof big[0]);
    CHECK_OK(rc_character_set_target_pose(c, &p));
    CHECK_OK(rc_world_step(w, 1.0f / 60.0f, NULL));
    rc_pose o;
    CHECK_OK(rc_character_get_pose(c, &o));
    for (int j = -1; j < RC_JOINT_COUNT; ++j) {
        const float* q = j < 0 ? o.root_rotation : o.joint_rotations[j];
        float n = sqrtf(q[0] * q[0] + q[1] * q[1] + q[2] * q[2] + q[3] * q[3]);
        CHECK_MSG(fabsf(n - 1.0f) < 1e-5f, "joint %d: |q| = %g", j, (double)n);
    }
    CHECK_NEAR(o.joint_rotations[0][3], 1.0, 1e-6);   /* (0,0,0,1e30) is the identity */
    CHECK_NEAR(fabs(o.joint_rotations[1][0]), 1.0, 1e-6); /* (3e19,0,0,0): half a turn about x */
    p.joint_rotations[5][0] = p.joint_rotations[5][1] = p.joint_rotations[5][2] = p.joint_rotations[5][3] = 0.0f;
    BAD(RC_ERR_INVALID_ARGUMENT, rc_character_set_target_pose(c, &p));
    /* the motion side: a huge pose appended to a recording is a finite frame */
    rc_motion_id m, rec;
    rc_motion_load_def ld = rc_default_motion_load_def();
    ld.scale = 0.056444f;
    ld.first_frame = 1;
    CHECK_OK(rc_motion_load_bvh(RC_SHARED_DIR "/mocap/cmu/35_01.bvh", &ld, &m));
    CHECK_OK(rc_motion_create_recording(m, 1.0f / 60.0f, &rec));
    p.joint_rotations[5][3] = 1.0f;
    CHECK_OK(rc_motion_append_pose(rec, &p));
    int32_t nch = 0;
    CHECK_OK(rc_motion_get_frame(rec, 0, NULL, 0, &nch));
    float* row = (float*)malloc((size_t)nch * sizeof(float));
    CHECK_OK(rc_motion_get_frame(rec, 0, row, nch, &nch));
    CHECK_MSG(all_finite(row, nch), "a recorded frame of a huge-quaternion pose is not finite");
    free(row);
    float* rot = (float*)malloc(4 * 64 * sizeof(float));
    int32_t nj = 0;
    CHECK_OK(rc_motion_pose_to_joints(m, &p, rot, NULL, 64, &nj));
    CHECK(all_finite(rot, 4 * nj));
    free(rot);
    CHECK_OK(rc_motion_destroy(rec));
    CHECK_OK(rc_motion_destroy(m));
    CHECK_OK(rc_world_destroy(w));
}

/* 8: huge finite values gave infinity or NaN from calls that returned RC_OK. */
static void huge_values(void)
{
    char text[1024];
    rc_motion_id m;
    /* an OFFSET of 3e38 */
    const char* off = "HIERARCHY\nROOT Hips\n{\n  OFFSET 0 3e38 0\n  CHANNELS 1 Xrotation\n}\nMOTION\nFrames: 1\nFrame Time: 0.01\n0\n";
    BAD(RC_ERR_PARSE, load_text(off, 1.0f, &m));
    /* a load scale that makes an ordinary offset infinite, or just too large */
    const char* ten = "HIERARCHY\nROOT Hips\n{\n  OFFSET 0 10 0\n  CHANNELS 1 Xposition\n}\nMOTION\nFrames: 1\nFrame Time: 0.01\n1\n";
    BAD(RC_ERR_PARSE, load_text(ten, 1e6f, &m));
    CHECK_OK(load_text(ten, 1e4f, &m)); /* 1e5 m: inside the range */
    CHECK_OK(rc_motion_destroy(m));
    /* a channel value of 1e38 (looped with ADVANCE it was summed into infinity) */
    snprintf(text, sizeof text,
             "HIERARCHY\nROOT Hips\n{\n  OFFSET 0 0 0\n  CHANNELS 2 Zposition Xrotation\n}\nMOTION\nFrames: 2\n"
             "Frame Time: 0.01\n0 0\n%s 0\n", "1e38");
    BAD(RC_ERR_PARSE, load_text(text, 1.0f, &m));
    snprintf(text, sizeof text,
             "HIERARCHY\nROOT Hips\n{\n  OFFSET 0 0 0\n  CHANNELS 2 Zposition Xrotation\n}\nMOTION\nFrames: 2\n"
             "Frame Time: 0.01\n0 0\n0 %s\n", "2e6");
    BAD(RC_ERR_PARSE, load_text(text, 1.0f, &m)); /* an angle beyond 1e6 degrees */
    /* the largest accepted values, looped far: finite */
    snprintf(text, sizeof text,
             "HIERARCHY\nROOT Hips\n{\n  OFFSET 0 0 0\n  CHANNELS 2 Zposition Xrotation\n}\nMOTION\nFrames: 2\n"
             "Frame Time: 0.01\n-1e6 -1e6\n1e6 1e6\n");
    CHECK_OK(load_text(text, 1.0f, &m));
    float q[4], p[3];
    int32_t n;
    CHECK_OK(rc_motion_sample_joints(m, 1e9, RC_LOOP_ADVANCE, q, p, 1, &n));
    CHECK(all_finite(q, 4) && all_finite(p, 3));
    /* a recording frame of 3e38 */
    rc_motion_id rec;
    CHECK_OK(rc_motion_create_recording(m, 0.01f, &rec));
    float row[2] = {3e38f, 0.0f};
    BAD(RC_ERR_INVALID_ARGUMENT, rc_motion_append_frame(rec, row, 2));
    row[0] = 0.0f, row[1] = 3e38f;
    BAD(RC_ERR_INVALID_ARGUMENT, rc_motion_append_frame(rec, row, 2));
    row[0] = 5.0f, row[1] = 90.0f;
    CHECK_OK(rc_motion_append_frame(rec, row, 2));
    /* what was accepted saves to text that loads again */
    int32_t len = 0;
    CHECK_OK(rc_motion_save_bvh_memory(rec, 1.0f, NULL, 0, &len));
    char* saved = (char*)malloc((size_t)len + 1);
    CHECK_OK(rc_motion_save_bvh_memory(rec, 1.0f, saved, len + 1, &len));
    rc_motion_id again;
    CHECK_OK(rc_motion_load_bvh_memory(saved, len, NULL, &again));
    CHECK_OK(rc_motion_destroy(again));
    free(saved);
    /* a save scale the loader would refuse (the fuzzer's finding: saved at 1e-30, the text could
     * not be loaded back at that scale) is refused; the smallest one that loads saves and reloads */
    BAD(RC_ERR_INVALID_ARGUMENT, rc_motion_save_bvh_memory(rec, 1e-30f, NULL, 0, &len));
    CHECK_OK(rc_motion_save_bvh_memory(rec, 1e-6f, NULL, 0, &len));
    saved = (char*)malloc((size_t)len + 1);
    CHECK_OK(rc_motion_save_bvh_memory(rec, 1e-6f, saved, len + 1, &len));
    rc_motion_load_def ld = rc_default_motion_load_def();
    ld.scale = 1e-6f;
    CHECK_OK(rc_motion_load_bvh_memory(saved, len, &ld, &again));
    CHECK_OK(rc_motion_destroy(again));
    free(saved);
    CHECK_OK(rc_motion_destroy(rec));
    CHECK_OK(rc_motion_destroy(m));
}

/* 9: a joint name starting with a NUL byte loaded as "" and saved as text that did not load. */
static void nul_in_name(void)
{
    static const char text[] = "HIERARCHY\nROOT \0Hips\n{\n  OFFSET 0 0 0\n  CHANNELS 1 Xrotation\n}\nMOTION\nFrames: 1\nFrame Time: 0.01\n0\n";
    rc_motion_id m;
    BAD(RC_ERR_PARSE, rc_motion_load_bvh_memory(text, (int32_t)sizeof text - 1, NULL, &m));
    CHECK(strstr(rc_last_error(), "0x00") != NULL);
    static const char bell[] = "HIERARCHY\nROOT Hi\aps\n{\n  OFFSET 0 0 0\n  CHANNELS 1 Xrotation\n}\nMOTION\nFrames: 1\nFrame Time: 0.01\n0\n";
    BAD(RC_ERR_PARSE, rc_motion_load_bvh_memory(bell, (int32_t)sizeof bell - 1, NULL, &m));
}

/* 10: hostile files: a large skeleton with a million frames took 20 s (contact detection at
 * load walked every joint of every frame); special files grew without bound or blocked. */
typedef struct load_job {
    const char* path;
    int32_t result;
} load_job;

static void load_job_run(void* arg)
{
    load_job* j = (load_job*)arg;
    rc_motion_id m;
    rc_motion_load_def d = rc_default_motion_load_def();
    j->result = rc_motion_load_bvh(j->path, &d, &m);
    if (j->result == RC_OK) rc_motion_destroy(m);
}

static void hostile_files(void)
{
    const char* path = "hostile_big.bvh";
    FILE* f = fopen(path, "wb");
    CHECK(f != NULL);
    if (!f) return;
    /* a CMU-named leg (so the feet are found and contacts are detected) under a root with a
     * thousand other joints, and a million frames of one value each */
    fprintf(f, "HIERARCHY\nROOT Hips\n{\nOFFSET 0 1 0\nCHANNELS 1 Yrotation\n");
    const char* legs[2][4] = {{"LeftUpLeg", "LeftLeg", "LeftFoot", "LeftToeBase"}, {"RightUpLeg", "RightLeg", "RightFoot", "RightToeBase"}};
    for (int s = 0; s < 2; ++s) {
        for (int k = 0; k < 4; ++k) fprintf(f, "JOINT %s\n{\nOFFSET %d -0.25 0\nCHANNELS 0\n", legs[s][k], k == 0 ? (s ? -1 : 1) : 0);
        fprintf(f, "End Site\n{\nOFFSET 0 0 0.1\n}\n}\n}\n}\n}\n");
    }
    for (int i = 0; i < 1014; ++i) fprintf(f, "JOINT extra%d\n{\nOFFSET 0 0.001 0\nCHANNELS 0\n}\n", i);
    fprintf(f, "}\nMOTION\nFrames: 1000000\nFrame Time: 0.008333\n");
    for (int i = 0; i < 1000000; ++i) fputs((i & 1) ? "1\n" : "0\n", f);
    fclose(f);
    load_job j = {path, -999};
    run_with_watchdog("loading 1024 joints x 1e6 frames", load_job_run, &j, 15000);
    CHECK_MSG(j.result == RC_OK, "the big file: %s (%s)", rc_result_string(j.result), rc_last_error());
    remove(path);
#if !defined(_WIN32)
    /* a FIFO with no writer must not block in open; /dev/zero must not be read without end */
    const char* fifo = "hostile_fifo.bvh";
    remove(fifo);
    CHECK(mkfifo(fifo, 0600) == 0);
    load_job jf = {fifo, -999};
    run_with_watchdog("loading a FIFO with no writer", load_job_run, &jf, 10000);
    CHECK_MSG(jf.result == RC_ERR_IO, "the FIFO: %s", rc_result_string(jf.result));
    remove(fifo);
    const char* devs[] = {"/dev/zero", "/dev/urandom", "/dev/null", "/", "."};
    for (size_t i = 0; i < sizeof devs / sizeof devs[0]; ++i) {
        load_job jd = {devs[i], -999};
        run_with_watchdog(devs[i], load_job_run, &jd, 10000);
        CHECK_MSG(jd.result == RC_ERR_IO, "%s: %s", devs[i], rc_result_string(jd.result));
    }
#else
    /* Windows has no FIFOs to mkfifo and no /dev: its null device and folders must be refused */
    printf("test_hostile: FIFO and /dev checks are POSIX-only; on Windows NUL and folders instead\n");
    const char* devs[] = {"NUL", ".", "C:\\"};
    for (size_t i = 0; i < sizeof devs / sizeof devs[0]; ++i) {
        load_job jd = {devs[i], -999};
        run_with_watchdog(devs[i], load_job_run, &jd, 10000);
        CHECK_MSG(jd.result == RC_ERR_IO, "%s: %s", devs[i], rc_result_string(jd.result));
    }
#endif
    /* a lying frame count in a tiny text allocates nothing large and fails as truncated */
    const char* liar = "HIERARCHY\nROOT Hips\n{\nOFFSET 0 0 0\nCHANNELS 6 Xposition Yposition Zposition Zrotation Yrotation Xrotation\n}\nMOTION\nFrames: 10000000\nFrame Time: 0.01\n0 0 0 0 0 0\n";
    rc_motion_id m;
    BAD(RC_ERR_PARSE, rc_motion_load_bvh_memory(liar, (int32_t)strlen(liar), NULL, &m));
    CHECK(strstr(rc_last_error(), "truncated") != NULL);
}

/* test_hostile [NAME...]: only the named blocks (each finding can be run on its own). */
int main(int argc, char** argv)
{
    static const struct {
        const char* name;
        void (*fn)(void);
    } blocks[] = {{"tiny_frame_time", tiny_frame_time}, {"log_reentry", log_reentry},
                  {"log_destroys_world", log_destroys_world}, {"def_sizes_disagree", def_sizes_disagree},
                  {"huge_quaternions", huge_quaternions}, {"huge_values", huge_values},
                  {"nul_in_name", nul_in_name}, {"hostile_files", hostile_files}};
    for (size_t i = 0; i < sizeof blocks / sizeof blocks[0]; ++i) {
        int run = argc < 2;
        for (int a = 1; a < argc; ++a) run |= strcmp(argv[a], blocks[i].name) == 0;
        if (run) blocks[i].fn();
    }
    return test_finish("test_hostile");
}
