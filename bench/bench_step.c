#define _POSIX_C_SOURCE 199309L
/* Cost of one character substep in each phase, and of many characters per world.
 * Prints a CSV (bench/results/ keeps the runs). Usage: bench_step [seconds_per_case]
 * Wall-clock, one thread; compare rows of one run, not numbers across machines. */
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <time.h>

#include "react_c.h"

static double now(void)
{
    struct timespec ts;
    clock_gettime(CLOCK_MONOTONIC, &ts);
    return (double)ts.tv_sec + 1e-9 * (double)ts.tv_nsec;
}

typedef enum { KINEMATIC_STILL, KINEMATIC_MOVING, REACTING, STEPPING, FALLEN } mode;
static const char* mode_name[] = {"kinematic_still", "kinematic_moving", "reacting_standing", "reacting_stepping", "fallen"};

/* Returns microseconds per character substep. */
static double run(mode m, int characters, double seconds, int64_t* out_substeps)
{
    rc_world_def wd = rc_default_world_def();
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
    while (t1 - t0 < seconds) {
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
    printf("# %s\n", rc_build_info());
    printf("# substep %.6f s (rc_default_world_def); wall time per character per substep\n",
           (double)rc_default_world_def().substep);
    printf("mode,characters,substeps,us_per_character_substep,us_per_character_frame_60hz,realtime_factor_per_character\n");
    const int counts[] = {1, 8, 32};
    for (int m = 0; m < 5; ++m) {
        for (size_t k = 0; k < sizeof counts / sizeof counts[0]; ++k) {
            int64_t n = 0;
            double us = run((mode)m, counts[k], seconds, &n);
            double per_frame = us * 8.0; /* 8 substeps per 1/60 s frame at the default substep */
            printf("%s,%d,%lld,%.2f,%.1f,%.0f\n", mode_name[m], counts[k], (long long)n, us, per_frame,
                   (1e6 / 60.0) / per_frame);
        }
    }
    return 0;
}
