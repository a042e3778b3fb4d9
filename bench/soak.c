/* Soak: many characters in one world for minutes of simulated time, pushed at random, checked
 * every frame, with the memory sampled so that a leak or an unbounded cache shows.
 *
 *   bench_soak [--minutes M] [--characters N] [--seed S] [--clip FILE.bvh] [--warmup S]
 *              [--inject-leak BYTES]   (self-check: leak BYTES every frame; the verdict must fail)
 *
 * Half the characters walk a CMU clip (looped with the root's travel accumulating), the others
 * stand on their bind pose. Each character is pushed at random times (on average every
 * 3 s), on a random body, from a random horizontal direction (tilted up or down by up to 30 deg),
 * with a random impulse of 10 to 150 N*s applied over 0.1 s; one that has lain fallen for 3 s is
 * reset, so the population keeps standing, walking, stepping and falling. The world steps 60 Hz
 * frames at the default 1/480 s substep.
 *
 * Every frame: the step's result must be RC_OK (RC_ERR_SIMULATION is a NaN inside the solver,
 * even though it was reset), and every character's state, output pose and body transforms must be
 * finite with unit quaternions. Every 30 simulated seconds a row of the table is printed: the
 * process's resident set (/proc/self/statm, sampled every 5 s for the verdict) and the heap the
 * process holds (counted by
 * interposing malloc, calloc, realloc and free in this binary, so ODE's and the library's
 * allocations are counted; the loop itself allocates nothing), blocks live, and allocations per
 * simulated second.
 *
 * Memory must stay flat: ODE keeps its step arenas and contact buffers at their high-water mark
 * (a moment with many bodies in contact steps the heap up once, by a megabyte or two, and it
 * stays there), so the verdict compares halves instead of the start: the largest live heap of the
 * second half of the run must be within 5% + 1 MiB of the first half's, the resident set within
 * 10% + 8 MiB, and the live block count after the warm-up (default: the first minute, or a quarter
 * of a shorter run) within 5% + 64 blocks of the warm-up's. A leak of one 40-byte block a frame
 * fails a one-minute run by its blocks (--inject-leak 40 shows it). Exit 1 on a non-finite value, a failed call or memory growth beyond that; the
 * last line says which. */
#if !defined(_WIN32)
#define _GNU_SOURCE /* malloc_usable_size */
#endif
#include <math.h>
#include <stdint.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <time.h>

#include "react_c.h"

/* ---- memory: malloc interposition (glibc) and the resident set (Linux) ----------------------- */

#include "heap_count.h" /* counts from the start of main (RC_HEAP_COUNT: glibc, no sanitizers) */

static double rss_mib(void)
{
#if defined(__linux__)
    FILE* f = fopen("/proc/self/statm", "r");
    long pages = 0, resident = 0;
    if (!f) return -1;
    if (fscanf(f, "%ld %ld", &pages, &resident) != 2) resident = -1;
    fclose(f);
    return resident < 0 ? -1.0 : (double)resident * 4096.0 / (1024.0 * 1024.0);
#else
    return -1.0;
#endif
}

#define RC_SOAK_PI 3.14159265358979323846

static double now(void)
{
    struct timespec ts;
    timespec_get(&ts, TIME_UTC);
    return (double)ts.tv_sec + 1e-9 * (double)ts.tv_nsec;
}

/* ---- a small deterministic generator ---------------------------------------------------------- */

static uint64_t g_rng;
static double rnd(void) /* [0, 1) */
{
    g_rng ^= g_rng << 13, g_rng ^= g_rng >> 7, g_rng ^= g_rng << 17;
    return (double)(g_rng >> 11) * (1.0 / 9007199254740992.0);
}

/* ---- the checks ------------------------------------------------------------------------------- */

static int64_t g_bad;
static char g_first_bad[512];

static void bad(const char* what, int who, double t)
{
    if (g_bad++ == 0) snprintf(g_first_bad, sizeof g_first_bad, "character %d at t = %.3f s: %s", who, t, what);
}

static int finite_n(const float* v, int n)
{
    for (int i = 0; i < n; ++i)
        if (!isfinite(v[i])) return 0;
    return 1;
}

static int unit_q(const float* q)
{
    if (!finite_n(q, 4)) return 0;
    double n = sqrt((double)q[0] * q[0] + (double)q[1] * q[1] + (double)q[2] * q[2] + (double)q[3] * q[3]);
    return fabs(n - 1.0) < 1e-3;
}

static void check_character(rc_character_id c, int who, double t, rc_character_state* st)
{
    if (rc_character_get_state(c, st) != RC_OK) {
        bad("get_state failed", who, t);
        return;
    }
    if (!finite_n(st->com, 3) || !finite_n(st->com_velocity, 3) || !finite_n(st->foot_target, 3) ||
        !isfinite(st->tilt) || !isfinite(st->heading) || !isfinite(st->phase_time) ||
        !finite_n((const float*)&st->assist, (int)(sizeof st->assist / sizeof(float))) ||
        !finite_n(st->root_offset, 3) || !isfinite(st->root_yaw_offset) || !finite_n(st->assist_impulse, 4) ||
        !isfinite(st->last_step_length))
        bad("non-finite state", who, t);
    rc_pose p;
    if (rc_character_get_pose(c, &p) != RC_OK) {
        bad("get_pose failed", who, t);
        return;
    }
    if (!finite_n(p.root_position, 3) || !unit_q(p.root_rotation)) bad("non-finite or non-unit root", who, t);
    for (int j = 0; j < RC_JOINT_COUNT; ++j)
        if (!unit_q(p.joint_rotations[j])) bad("non-finite or non-unit joint rotation", who, t);
    rc_transform tr[RC_BODY_COUNT];
    int32_t n = 0;
    if (rc_character_get_body_transforms(c, tr, RC_BODY_COUNT, &n) != RC_OK || n != RC_BODY_COUNT) {
        bad("get_body_transforms failed", who, t);
        return;
    }
    for (int b = 0; b < n; ++b)
        if (!finite_n(tr[b].position, 3) || !unit_q(tr[b].rotation)) bad("non-finite body transform", who, t);
}

int main(int argc, char** argv)
{
    heap_count_set(1);
    double minutes = 3.0, warmup = -1.0;
    int count = 20, inject_leak = 0;
    uint64_t seed = 1;
    const char* clip_path = RC_SOAK_CLIP;
    for (int i = 1; i < argc; ++i) {
        if (!strcmp(argv[i], "--minutes") && i + 1 < argc) minutes = atof(argv[++i]);
        else if (!strcmp(argv[i], "--characters") && i + 1 < argc) count = atoi(argv[++i]);
        else if (!strcmp(argv[i], "--seed") && i + 1 < argc) seed = (uint64_t)strtoull(argv[++i], NULL, 10);
        else if (!strcmp(argv[i], "--clip") && i + 1 < argc) clip_path = argv[++i];
        else if (!strcmp(argv[i], "--warmup") && i + 1 < argc) warmup = atof(argv[++i]);
        else if (!strcmp(argv[i], "--inject-leak") && i + 1 < argc) inject_leak = atoi(argv[++i]);
        else {
            fprintf(stderr, "usage: bench_soak [--minutes M] [--characters N] [--seed S] [--clip FILE.bvh] [--warmup S] "
                            "[--inject-leak BYTES]\n");
            return 2;
        }
    }
    if (count < 1 || count > 256 || !(minutes > 0)) {
        fprintf(stderr, "bench_soak: --characters in [1, 256], --minutes > 0\n");
        return 2;
    }
    const double total = minutes * 60.0;
    if (warmup < 0) warmup = total >= 240.0 ? 60.0 : total / 4.0;
    if (warmup < 5.0) warmup = 5.0; /* memory is sampled every 5 s */
    g_rng = seed * 0x9E3779B97F4A7C15ull + 1;

    rc_world_def wd = rc_default_world_def();
    rc_world_id w;
    if (rc_world_create(&wd, &w) != RC_OK) {
        fprintf(stderr, "bench_soak: %s\n", rc_last_error());
        return 1;
    }
    rc_motion_load_def ld = rc_default_motion_load_def();
    ld.scale = 0.056444f;
    ld.first_frame = 1;
    rc_motion_id clip = {0, 0};
    if (rc_motion_load_bvh(clip_path, &ld, &clip) != RC_OK || rc_motion_set_target(clip, 1.75f, NULL) != RC_OK) {
        fprintf(stderr, "bench_soak: the clip %s: %s\n", clip_path, rc_last_error());
        return 1;
    }
    rc_character_id* cs = (rc_character_id*)calloc((size_t)count, sizeof *cs);
    double* next_push = (double*)calloc((size_t)count, sizeof *next_push);
    double* fallen_since = (double*)calloc((size_t)count, sizeof *fallen_since);
    rc_pose bind;
    rc_bind_pose(1.75f, &bind);
    for (int i = 0; i < count; ++i) {
        rc_character_def cd = rc_default_character_def();
        cd.position[0] = 2.5f * (float)(i % 10);  /* a row 2.5 m apart per ten characters */
        cd.position[2] = 4.0f * (float)(i / 10);
        if (rc_character_create(w, &cd, &cs[i]) != RC_OK) {
            fprintf(stderr, "bench_soak: character %d: %s\n", i, rc_last_error());
            return 1;
        }
        next_push[i] = 1.0 + 3.0 * rnd();
        fallen_since[i] = -1.0;
    }
    int walkers = count / 2;

    printf("# bench_soak: %d characters (%d walking %s, %d standing), %.1f simulated minutes, seed %llu\n", count,
           walkers, clip_path, count - walkers, minutes, (unsigned long long)seed);
    printf("# %s\n", rc_build_info());
    printf("# heap counted by malloc interposition: %s; warm-up %.0f s\n", HEAP_COUNTED ? "yes" : "no (not glibc)", warmup);
    printf("%8s %8s %6s %7s %6s %6s %6s %7s %6s %9s %9s %9s %8s\n", "sim_s", "wall_s", "x_rt", "pushes", "falls",
           "recov", "resets", "steps", "bad", "rss_MiB", "heap_MiB", "blocks", "alloc/s");

    const float dt = 1.0f / 60.0f;
    const int64_t frames = (int64_t)(total * 60.0 + 0.5);
    int64_t pushes = 0, falls = 0, recovers = 0, resets = 0, steps_planted = 0, step_errors = 0;
    double first_heap = 0, first_rss = 0, second_heap = 0, second_rss = 0, last_allocs = 0;
    int64_t warm_blocks = 0, late_blocks = 0;
    double t0 = now(), last_row_t = 0;
    int rows = 0;
    for (int64_t f = 0; f < frames; ++f) {
        double t = (double)f * dt;
        for (int i = 0; i < count; ++i) {
            if (i < walkers) { /* each walker a little out of phase with the others */
                rc_pose p;
                if (rc_motion_sample_pose(clip, t + 0.37 * i, RC_LOOP_ADVANCE, &p, NULL) == RC_OK) {
                    p.root_position[0] += 2.5f * (float)(i % 10);
                    p.root_position[2] += 4.0f * (float)(i / 10);
                    if (rc_character_set_target_pose(cs[i], &p) != RC_OK) bad("set_target_pose failed", i, t);
                } else {
                    bad("sample_pose failed", i, t);
                }
            }
            if (t >= next_push[i]) {
                double impulse = 10.0 + 140.0 * rnd(), yaw = 2.0 * RC_SOAK_PI * rnd(), pitch = (rnd() - 0.5) * (RC_SOAK_PI / 3.0);
                float force[3] = {(float)(impulse / 0.1 * cos(pitch) * sin(yaw)), (float)(impulse / 0.1 * sin(pitch)),
                                  (float)(impulse / 0.1 * cos(pitch) * cos(yaw))};
                int32_t body = (int32_t)(rnd() * RC_BODY_COUNT);
                if (rc_character_apply_force(cs[i], body, force, NULL, RC_SPACE_WORLD, 0.1f) != RC_OK)
                    bad("apply_force failed", i, t);
                pushes++;
                next_push[i] = t + 0.5 + 5.0 * rnd();
            }
        }
        if (inject_leak > 0) {
            volatile char* lost = (volatile char*)malloc((size_t)inject_leak);
            if (lost) lost[0] = 1;
        }
        int32_t r = rc_world_step(w, dt, NULL);
        if (r != RC_OK) {
            step_errors++;
            bad(rc_result_string(r), -1, t);
        }
        for (int i = 0; i < count; ++i) {
            rc_character_state st;
            check_character(cs[i], i, t + dt, &st);
            rc_event ev[32];
            int32_t ne = 0;
            rc_character_poll_events(cs[i], ev, 32, &ne);
            for (int e = 0; e < ne; ++e) {
                if (ev[e].type == RC_EVENT_FELL) falls++;
                if (ev[e].type == RC_EVENT_RECOVERED) recovers++;
                if (ev[e].type == RC_EVENT_PLANT) steps_planted++;
            }
            if (st.phase == RC_PHASE_FALLEN) {
                if (fallen_since[i] < 0) fallen_since[i] = t;
                if (t - fallen_since[i] > 3.0) {
                    if (i >= walkers) rc_character_set_target_pose(cs[i], &bind);
                    if (rc_character_reset(cs[i]) != RC_OK) bad("reset failed", i, t);
                    rc_character_set_alignment(cs[i], &(rc_transform){{0, 0, 0}, {0, 0, 0, 1}});
                    resets++;
                    fallen_since[i] = -1.0;
                }
            } else {
                fallen_since[i] = -1.0;
            }
        }
        double ts = t + dt;
        if ((f + 1) % 300 == 0 || f == frames - 1) { /* memory every 5 simulated seconds */
            double rss = rss_mib(), heap = (HEAP_COUNTED ? (double)heap_live_bytes() / (1024.0 * 1024.0) : -1.0);
            if (ts <= total / 2 + 1e-6) {
                if (heap > first_heap) first_heap = heap;
                if (rss > first_rss) first_rss = rss;
            } else {
                if (heap > second_heap) second_heap = heap;
                if (rss > second_rss) second_rss = rss;
            }
            if (ts <= warmup + 1e-6) {
                if (heap_live_blocks() > warm_blocks) warm_blocks = heap_live_blocks();
            } else if (heap_live_blocks() > late_blocks) {
                late_blocks = heap_live_blocks();
            }
        }
        if (ts - last_row_t >= 30.0 - 1e-6 || f == frames - 1) {
            double wall = now() - t0, rss = rss_mib(), heap = (HEAP_COUNTED ? (double)heap_live_bytes() / (1024.0 * 1024.0) : -1.0);
            double allocs = (double)heap_allocs(), rate = (allocs - last_allocs) / (ts - last_row_t);
            last_allocs = allocs;
            last_row_t = ts;
            printf("%8.0f %8.1f %6.2f %7lld %6lld %6lld %6lld %7lld %6lld %9.1f %9.2f %9lld %8.0f\n", ts, wall, ts / wall,
                   (long long)pushes, (long long)falls, (long long)recovers, (long long)resets, (long long)steps_planted,
                   (long long)g_bad, rss, heap, (long long)(HEAP_COUNTED ? heap_live_blocks() : -1), HEAP_COUNTED ? rate : -1.0);
            fflush(stdout);
            rows++;
        }
    }
    (void)rows;
    rc_world_destroy(w);
    rc_motion_destroy(clip);
    free(cs);
    free(next_push);
    free(fallen_since);

    int fail = 0;
    double heap_limit = first_heap * 1.05 + 1.0, rss_limit = first_rss * 1.10 + 8.0;
    double block_limit = (double)warm_blocks * 1.05 + 64.0;
    printf("# first half: heap %.2f MiB, rss %.1f MiB; second half: heap %.2f MiB (limit %.2f), rss %.1f MiB (limit %.1f); "
           "live blocks: warm-up %lld, after it %lld (limit %.0f)\n",
           first_heap, first_rss, second_heap, heap_limit, second_rss, rss_limit, (long long)warm_blocks,
           (long long)late_blocks, block_limit);
    if (g_bad) {
        printf("bench_soak: FAILED: %lld bad values or calls (%lld failed steps); first: %s\n", (long long)g_bad,
               (long long)step_errors, g_first_bad);
        fail = 1;
    }
    if (HEAP_COUNTED && second_heap > heap_limit) {
        printf("bench_soak: FAILED: the heap grew: %.2f MiB in the second half > %.2f MiB\n", second_heap, heap_limit);
        fail = 1;
    }
    if (HEAP_COUNTED && (double)late_blocks > block_limit) {
        printf("bench_soak: FAILED: live blocks grew after the warm-up: %lld > %.0f\n", (long long)late_blocks, block_limit);
        fail = 1;
    }
    if (second_rss > 0 && second_rss > rss_limit) {
        printf("bench_soak: FAILED: the resident set grew: %.1f MiB in the second half > %.1f MiB\n", second_rss, rss_limit);
        fail = 1;
    }
    if (!fail)
        printf("bench_soak: ok: %.1f simulated minutes, %lld pushes, %lld falls, %lld recoveries, every frame finite, memory flat\n",
               minutes, (long long)pushes, (long long)falls, (long long)recovers);
    return fail;
}
