#define _POSIX_C_SOURCE 199309L
/* Cost of a triangle-mesh ground: 10 characters standing and pushed (a 40 N*s push every 2 s,
 * alternating sides; reset when fallen) on a 10,082-triangle mesh ground (a 71 x 71 grid of 0.2 m
 * quads, flat at y = 0; the world's plane off), against the same world on the plane alone. Both
 * worlds run the same simulated time, alternately, `rounds` times; the fastest round of each is
 * compared. Usage: bench_terrain [simulated_seconds_per_round] [rounds] [bumps_m] [plane_below_m]
 * (bumps_m > 0: the mesh is gently bumpy, heights within +-bumps_m; plane_below_m: see
 * g_plane_below, default -1: the mesh world has no plane; e.g. 0.005 keeps it 5 mm below). Wall-clock, one thread. */
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <time.h>

#include "react_c.h"

#define CHARACTERS 10
#define GRID 71
#define CELL 0.2f

static double now(void)
{
    struct timespec ts;
    clock_gettime(CLOCK_MONOTONIC, &ts);
    return (double)ts.tv_sec + 1e-9 * (double)ts.tv_nsec;
}

static void place(int i, float p[3])
{
    p[0] = 1.2f * (float)(i % 5);
    p[1] = 0.0f;
    p[2] = 1.5f * (float)(i / 5);
}

/* Returns the wall time (s) of `seconds` of simulation; *out_substeps, *out_falls counted. */
/* The mesh world's plane: this far below the mesh (m), where it never touches the feet, or < 0:
 * off (the default: the mesh is the only ground; the controller asks the world's ground query,
 * so it stands on the mesh). */
static float g_plane_below = -1.0f;

static uint32_t g_seed = 1; /* the solver's seed (rc_world_def.seed): argument 5 */

static double run(int mesh, float bumps, double seconds, long* out_substeps, int* out_falls)
{
    rc_world_def wd = rc_default_world_def();
    wd.seed = g_seed;
    if (mesh && g_plane_below >= 0.0f) wd.ground_height = -g_plane_below;
    else if (mesh) wd.ground_enabled = 0;
    rc_world_id w;
    if (rc_world_create(&wd, &w) != RC_OK) return -1.0;
    if (mesh) {
        const int nv = (GRID + 1) * (GRID + 1), nt = 2 * GRID * GRID;
        float* v = malloc(sizeof(float) * 3 * (size_t)nv);
        int32_t* idx = malloc(sizeof(int32_t) * 3 * (size_t)nt);
        if (!v || !idx) return -1.0;
        const float cx = 2.4f, cz = 0.75f, half = 0.5f * CELL * GRID;
        for (int iz = 0; iz <= GRID; ++iz)
            for (int ix = 0; ix <= GRID; ++ix) {
                float* p = &v[3 * (iz * (GRID + 1) + ix)];
                p[0] = cx - half + CELL * (float)ix;
                p[2] = cz - half + CELL * (float)iz;
                p[1] = bumps * sinf(1.3f * p[0]) * cosf(1.1f * p[2]);
            }
        int k = 0;
        for (int iz = 0; iz < GRID; ++iz)
            for (int ix = 0; ix < GRID; ++ix) {
                int a = iz * (GRID + 1) + ix, b = a + GRID + 1, c = a + 1, d = b + 1; /* b: +z, c: +x */
                idx[k++] = a, idx[k++] = b, idx[k++] = c; /* counter-clockwise from above: normal +Y */
                idx[k++] = c, idx[k++] = b, idx[k++] = d;
            }
        rc_shape_def sd = rc_default_shape_def();
        sd.type = RC_SHAPE_MESH;
        sd.vertices = v, sd.vertex_count = nv;
        sd.indices = idx, sd.index_count = 3 * nt;
        rc_shape_id s;
        int32_t r = rc_world_add_shape(w, &sd, &s);
        free(v);
        free(idx);
        if (r != RC_OK) {
            fprintf(stderr, "bench_terrain: mesh: %s: %s\n", rc_result_string(r), rc_last_error());
            return -1.0;
        }
    }
    rc_character_id cs[CHARACTERS];
    for (int i = 0; i < CHARACTERS; ++i) {
        rc_character_def cd = rc_default_character_def();
        place(i, cd.position);
        if (rc_character_create(w, &cd, &cs[i]) != RC_OK) return -1.0;
    }
    const float dt = 1.0f / 60.0f;
    const int frames = (int)(seconds * 60.0 + 0.5);
    long substeps = 0;
    int falls = 0;
    double t0 = now();
    for (int f = 0; f < frames; ++f) {
        if (f % 120 == 30) {
            for (int i = 0; i < CHARACTERS; ++i) {
                rc_character_state st;
                rc_character_get_state(cs[i], &st);
                if (st.phase == RC_PHASE_FALLEN) rc_character_reset(cs[i]), ++falls;
                float force[3] = {(f / 120 + i) % 2 ? 400.0f : -400.0f, 0.0f, 200.0f};
                rc_character_apply_force(cs[i], RC_BODY_ABDOMEN, force, NULL, RC_SPACE_WORLD, 0.1f);
            }
        }
        int32_t n = 0;
        rc_world_step(w, dt, &n);
        substeps += n;
    }
    double wall = now() - t0;
    rc_world_destroy(w);
    *out_substeps = substeps;
    *out_falls = falls;
    return wall;
}

int main(int argc, char** argv)
{
    double seconds = argc > 1 ? atof(argv[1]) : 20.0;
    int rounds = argc > 2 ? atoi(argv[2]) : 3;
    float bumps = argc > 3 ? (float)atof(argv[3]) : 0.0f;
    if (argc > 4) g_plane_below = (float)atof(argv[4]);
    if (argc > 5) g_seed = (uint32_t)strtoul(argv[5], NULL, 10);
    if (seconds <= 0 || rounds < 1) {
        fprintf(stderr, "usage: bench_terrain [simulated_seconds_per_round] [rounds] [bumps_m] [plane_below_m] [seed]\n");
        return 2;
    }
    printf("# %s\n", rc_build_info());
    printf("# %d characters pushed every 2 s; mesh: %d triangles (%d x %d quads of %.1f m, bumps %.3f m), the plane %s;"
           " %.0f simulated s per round, %d rounds, fastest round of each\n",
           CHARACTERS, 2 * GRID * GRID, GRID, GRID, (double)CELL, (double)bumps,
           g_plane_below >= 0.0f ? "below it" : "off", seconds, rounds);
    if (g_plane_below >= 0.0f) printf("# the mesh world's plane: %.3f m below the mesh\n", (double)g_plane_below);
    printf("# solver seed %u; the two grounds compare equal work only when their characters fall as often (see resets)\n",
           (unsigned)g_seed);
    printf("round,ground,wall_s,substeps,resets_after_falls,us_per_character_substep\n");
    double best[2] = {1e30, 1e30};
    for (int r = 0; r < rounds; ++r)
        for (int mesh = 0; mesh < 2; ++mesh) {
            long sub = 0;
            int falls = 0;
            double t = run(mesh, bumps, seconds, &sub, &falls);
            if (t < 0) return 1;
            if (t < best[mesh]) best[mesh] = t;
            printf("%d,%s,%.3f,%ld,%d,%.2f\n", r, mesh ? "mesh" : "plane", t, sub, falls, t * 1e6 / ((double)sub * CHARACTERS));
            fflush(stdout);
        }
    double ratio = best[1] / best[0];
    printf("# ratio mesh/plane (fastest rounds): %.3f (target <= 1.3): %s\n", ratio, ratio <= 1.3 ? "MET" : "NOT MET");
    return 0;
}
