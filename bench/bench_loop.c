#define _POSIX_C_SOURCE 199309L
/* The engine loop through the C ABI, the reference for the bindings' loop benchmarks
 * (bench/bench_loop.py, bench/BenchLoop.cs do exactly the same; scripts/bench.sh runs all three and
 * scripts/bench_table.py divides):
 *
 *   bench_loop [--characters N] [--frames F]      (defaults 100 and 600)
 *
 * N KINEMATIC characters on a 4 m grid follow a moving target (the bind pose, its root moved
 * 0.01 m along +Z a frame, back every 100 frames), 60 frames a second. Each frame, two variants:
 *   per_call: rc_character_set_target_pose for each character, rc_world_step(1/60), then
 *             rc_character_get_pose for each;
 *   batched:  rc_characters_set_target_poses, rc_world_step, rc_characters_get_poses.
 * After a 60-frame warm-up, F frames are timed: wall (CLOCK_MONOTONIC) and process CPU.
 * Prints one line per variant:  binding variant characters frames us_per_frame_wall
 * us_per_frame_cpu us_calls_per_frame checksum  (us_calls: wall time of the set/get part alone, the
 * step left out: what the binding adds shows there; checksum: the sum of the output poses' root z
 * over the timed frames, the same in every binding, as the work is the same). Exit 2 on bad
 * arguments, 1 on a failed call. */
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <time.h>

#include "react_c.h"

#define WARMUP 60

static double now(clockid_t c)
{
    struct timespec ts;
    clock_gettime(c, &ts);
    return (double)ts.tv_sec + 1e-9 * (double)ts.tv_nsec;
}

static int g_failed;
static void check(int32_t r, const char* what)
{
    if (r != RC_OK && !g_failed++) fprintf(stderr, "bench_loop: %s: %s (%s)\n", what, rc_result_string(r), rc_last_error());
}

static void run(int batched, int n, int frames)
{
    rc_world_def wd = rc_default_world_def();
    rc_world_id w;
    check(rc_world_create(&wd, &w), "rc_world_create");
    rc_character_id* cs = (rc_character_id*)calloc((size_t)n, sizeof *cs);
    rc_pose* targets = (rc_pose*)calloc((size_t)n, sizeof *targets);
    rc_pose* outs = (rc_pose*)calloc((size_t)n, sizeof *outs);
    double* base_z = (double*)calloc((size_t)n, sizeof *base_z);
    if (!cs || !targets || !outs || !base_z) {
        fprintf(stderr, "bench_loop: out of memory\n");
        exit(1);
    }
    rc_pose bind;
    check(rc_bind_pose(1.75f, &bind), "rc_bind_pose");
    for (int i = 0; i < n; ++i) {
        rc_character_def cd = rc_default_character_def();
        cd.position[0] = 4.0f * (float)(i % 10);
        cd.position[2] = 4.0f * (float)(i / 10);
        check(rc_character_create(w, &cd, &cs[i]), "rc_character_create");
        targets[i] = bind;
        targets[i].root_position[0] += cd.position[0];
        base_z[i] = (double)(bind.root_position[2] + cd.position[2]);
    }
    double checksum = 0.0, w0 = 0.0, c0 = 0.0, calls = 0.0;
    for (int f = 0; f < WARMUP + frames; ++f) {
        if (f == WARMUP) w0 = now(CLOCK_MONOTONIC), c0 = now(CLOCK_PROCESS_CPUTIME_ID), checksum = 0.0, calls = 0.0;
        double dz = 0.01 * (double)(f % 100);
        double t0 = now(CLOCK_MONOTONIC), t1, t2;
        if (batched) {
            for (int i = 0; i < n; ++i) targets[i].root_position[2] = (float)(base_z[i] + dz);
            check(rc_characters_set_target_poses(cs, targets, n), "rc_characters_set_target_poses");
            t1 = now(CLOCK_MONOTONIC);
            check(rc_world_step(w, 1.0f / 60.0f, NULL), "rc_world_step");
            t2 = now(CLOCK_MONOTONIC);
            check(rc_characters_get_poses(cs, outs, n), "rc_characters_get_poses");
            for (int i = 0; i < n; ++i) checksum += (double)outs[i].root_position[2];
        } else {
            for (int i = 0; i < n; ++i) {
                targets[i].root_position[2] = (float)(base_z[i] + dz);
                check(rc_character_set_target_pose(cs[i], &targets[i]), "rc_character_set_target_pose");
            }
            t1 = now(CLOCK_MONOTONIC);
            check(rc_world_step(w, 1.0f / 60.0f, NULL), "rc_world_step");
            t2 = now(CLOCK_MONOTONIC);
            for (int i = 0; i < n; ++i) {
                rc_pose p;
                check(rc_character_get_pose(cs[i], &p), "rc_character_get_pose");
                checksum += (double)p.root_position[2];
            }
        }
        calls += (t1 - t0) + (now(CLOCK_MONOTONIC) - t2);
    }
    double wall = now(CLOCK_MONOTONIC) - w0, cpu = now(CLOCK_PROCESS_CPUTIME_ID) - c0;
    printf("c %s %d %d %.1f %.1f %.1f %.6f\n", batched ? "batched" : "per_call", n, frames, wall * 1e6 / frames,
           cpu * 1e6 / frames, calls * 1e6 / frames, checksum);
    fflush(stdout);
    check(rc_world_destroy(w), "rc_world_destroy");
    free(cs);
    free(targets);
    free(outs);
    free(base_z);
}

static int usage(void)
{
    fprintf(stderr, "usage: bench_loop [--characters N] [--frames F]   (N in [1, 4096], F in [1, 1000000])\n");
    return 2;
}

static int parse_int(const char* s, int lo, int hi, int* out)
{
    char* end = NULL;
    long v = strtol(s, &end, 10);
    if (!end || *end || end == s || v < lo || v > hi) return 0;
    *out = (int)v;
    return 1;
}

int main(int argc, char** argv)
{
    int n = 100, frames = 600;
    for (int i = 1; i < argc; ++i) {
        if (!strcmp(argv[i], "--characters") && i + 1 < argc) {
            if (!parse_int(argv[++i], 1, RC_MAX_CHARACTERS, &n)) return usage();
        } else if (!strcmp(argv[i], "--frames") && i + 1 < argc) {
            if (!parse_int(argv[++i], 1, 1000000, &frames)) return usage();
        } else {
            return usage();
        }
    }
    printf("# bench_loop (C): react_c %s; %d KINEMATIC characters, target pose set every frame, %d timed frames of "
           "1/60 s after %d\n",
           rc_version_string(), n, frames, WARMUP);

    run(0, n, frames);
    run(1, n, frames);
    return g_failed ? 1 : 0;
}
