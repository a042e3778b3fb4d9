#define _POSIX_C_SOURCE 199309L
/* Cost of one character substep in each phase, and of many characters per world.
 * Prints a CSV (bench/results/ keeps the runs).
 * Usage: bench_step [seconds_per_case [substep [iterations [sor [modes [characters]]]]]]
 *   substep, iterations, sor: the world's (0 or absent: rc_default_world_def's); modes: a
 *   comma-separated subset of the mode names below (default all), e.g. reacting_standing
 *   characters: one count instead of 1, 8 and 32
 *   Environment RC_BENCH_CLOCK=cpu: the process's CPU time instead of wall time (a shared machine);
 *   RC_BENCH_FRAMES=N: N frames per case instead of seconds_per_case (for instruction counts
 *   under valgrind: the difference of two N over the difference of their substeps)
 * Wall-clock, one thread; compare rows of one run, not numbers across machines. */
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <time.h>

#include "react_c.h"

static clockid_t g_clock = CLOCK_MONOTONIC;

static double now(void)
{
    struct timespec ts;
    clock_gettime(g_clock, &ts);
    return (double)ts.tv_sec + 1e-9 * (double)ts.tv_nsec;
}

typedef enum { KINEMATIC_STILL, KINEMATIC_MOVING, REACTING, STEPPING, FALLEN } mode;
static const char* mode_name[] = {"kinematic_still", "kinematic_moving", "reacting_standing", "reacting_stepping", "fallen"};

/* Returns microseconds per character substep. */
static float g_substep, g_sor;
static int g_iterations, g_frames;

static double run(mode m, int characters, double seconds, int64_t* out_substeps)
{
    rc_world_def wd = rc_default_world_def();
    if (g_substep > 0.0f) wd.substep = g_substep;
    if (g_iterations > 0) wd.solver_iterations = g_iterations;
    if (g_sor > 0.0f) wd.solver_sor = g_sor;
    rc_world_id w;
    if (rc_world_create(&wd, &w) != RC_OK) return -1;
    rc_character_id* cs = calloc((size_t)characters, sizeof *cs);
    rc_character_def cd = rc_default_character_def();
    for (int i = 0; i < characters; ++i) {
        cd.position[0] = 1.2f * (float)(i % 16);
        cd.position[2] = 1.2f * (float)(i / 16);
        /* physics throughout: no hand-back to the animation (handback_speed 0) */
        if (m == REACTING || m == STEPPING) cd.params.handback_speed = 0.0f, cd.params.max_steps = 1000;
        rc_character_create(w, &cd, &cs[i]);
        if (m == REACTING) rc_character_activate(cs[i], 0);
        if (m == FALLEN) rc_character_activate(cs[i], 1);
    }
    rc_pose pose;
    rc_character_get_pose(cs[0], &pose);
    const float dt = 1.0f / 60.0f;
    /* warm up: let fallen characters land, reacting ones settle */
    for (int f = 0; f < 30; ++f) rc_world_step(w, dt, NULL);
    int64_t substeps = 0;
    int frames = 0;
    double t0 = now(), t1 = t0;
    while (g_frames > 0 ? frames < g_frames : t1 - t0 < seconds) {
        if (m == KINEMATIC_MOVING) {
            for (int i = 0; i < characters; ++i) {
                rc_pose p = pose;
                p.root_position[0] += 1.2f * (float)(i % 16);
                p.root_position[2] += 1.2f * (float)(i / 16) + 0.01f * (float)(frames % 100);
                rc_character_set_target_pose(cs[i], &p);
            }
        }
        if (m == STEPPING && frames % 120 == 0) {
            for (int i = 0; i < characters; ++i) { /* a 40 N*s push every 2 s, alternating sides */
                rc_character_state st;
                rc_character_get_state(cs[i], &st);
                if (st.phase == RC_PHASE_FALLEN) rc_character_reset(cs[i]);
                float f[3] = {(frames / 120) % 2 ? 400.0f : -400.0f, 0.0f, 200.0f};
                rc_character_apply_force(cs[i], RC_BODY_ABDOMEN, f, NULL, RC_SPACE_WORLD, 0.1f);
            }
        }
        int32_t n = 0;
        rc_world_step(w, dt, &n);
        substeps += n;
        ++frames;
        t1 = now();
    }
    rc_world_destroy(w);
    free(cs);
    *out_substeps = substeps;
    return (t1 - t0) * 1e6 / ((double)substeps * characters);
}

int main(int argc, char** argv)
{
    double seconds = argc > 1 ? atof(argv[1]) : 1.0;
    g_substep = argc > 2 ? (float)atof(argv[2]) : 0.0f;
    g_iterations = argc > 3 ? atoi(argv[3]) : 0;
    g_sor = argc > 4 ? (float)atof(argv[4]) : 0.0f;
    const char* modes = argc > 5 ? argv[5] : NULL;
    const char* clk = getenv("RC_BENCH_CLOCK");
    if (clk && !strcmp(clk, "cpu")) g_clock = CLOCK_PROCESS_CPUTIME_ID;
    const char* fr = getenv("RC_BENCH_FRAMES");
    if (fr) g_frames = atoi(fr);
    rc_world_def wd = rc_default_world_def();
    if (g_substep > 0.0f) wd.substep = g_substep;
    if (g_iterations > 0) wd.solver_iterations = g_iterations;
    if (g_sor > 0.0f) wd.solver_sor = g_sor;
    printf("# %s\n", rc_build_info());
    printf("# substep %.6f s, %d iterations, sor %.2f; %s time per character per substep\n", (double)wd.substep,
           (int)wd.solver_iterations, (double)wd.solver_sor, g_clock == CLOCK_MONOTONIC ? "wall" : "CPU");
    printf("mode,characters,substeps,us_per_character_substep,us_per_character_frame_60hz,realtime_factor_per_character\n");
    int counts[] = {1, 8, 32};
    size_t count_n = sizeof counts / sizeof counts[0];
    if (argc > 6) counts[0] = atoi(argv[6]), count_n = 1;
    for (int m = 0; m < 5; ++m) {
        if (modes && !strstr(modes, mode_name[m])) continue;
        for (size_t k = 0; k < count_n; ++k) {
            int64_t n = 0;
            double us = run((mode)m, counts[k], seconds, &n);
            double per_frame = us * (1.0 / 60.0) / (double)wd.substep; /* substeps per 1/60 s frame */
            printf("%s,%d,%lld,%.2f,%.1f,%.0f\n", mode_name[m], counts[k], (long long)n, us, per_frame,
                   (1e6 / 60.0) / per_frame);
        }
    }
    return 0;
}
