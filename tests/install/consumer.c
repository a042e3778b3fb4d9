/* A program outside the project, built against an installed react_c (scripts/test_install.sh:
 * pkg-config flags, then find_package(react_c) through CMakeLists.txt beside this file). It pushes
 * the built-in character and steps one simulated second; exits 1 if anything is off. */
#include <math.h>
#include <stdio.h>

#include "react_c.h"

static int fails = 0;
#define EXPECT(cond)                                                                 \
    do {                                                                             \
        if (!(cond)) {                                                               \
            fprintf(stderr, "consumer: FAILED: %s (line %d): %s\n", #cond, __LINE__, \
                    rc_last_error());                                                \
            ++fails;                                                                 \
        }                                                                            \
    } while (0)

int main(void)
{
    rc_world_def wd = rc_default_world_def();
    rc_world_id world;
    EXPECT(rc_world_create(&wd, &world) == RC_OK);
    rc_character_def cd = rc_default_character_def();
    rc_character_id ch;
    EXPECT(rc_character_create(world, &cd, &ch) == RC_OK);
    float push[3] = {0.0f, 0.0f, 600.0f}; /* 60 N*s from behind */
    EXPECT(rc_character_apply_force(ch, RC_BODY_ABDOMEN, push, NULL, RC_SPACE_WORLD, 0.1f) == RC_OK);
    int substeps = 0;
    for (int frame = 0; frame < 60; ++frame) {
        int32_t n = 0;
        EXPECT(rc_world_step(world, 1.0f / 60.0f, &n) == RC_OK);
        substeps += n;
    }
    double t = 0.0;
    EXPECT(rc_world_get_time(world, &t) == RC_OK);
    EXPECT(fabs(t - 1.0) < 1e-3);
    EXPECT(substeps == 480); /* the default 1/480 s substep */
    rc_character_state st;
    EXPECT(rc_character_get_state(ch, &st) == RC_OK);
    EXPECT(isfinite(st.com[0]) && isfinite(st.com[1]) && isfinite(st.com[2]));
    EXPECT(st.com[2] > 0.05f);      /* pushed forward (+Z) */
    EXPECT(st.phase != RC_PHASE_KINEMATIC); /* and reacting to it */
    EXPECT(rc_world_destroy(world) == RC_OK);
    printf("consumer: react_c %s, t = %.3f s, %d substeps, com z = %.3f m, phase %d: %s\n",
           rc_version_string(), t, substeps, (double)st.com[2], (int)st.phase, fails ? "FAILED" : "ok");
    return fails ? 1 : 0;
}
