/* The main demo: a standing character on the built-in humanoid is pushed and its reaction is
 * printed as a timeline, then one "result:" line per push. No data, no flags. */
#include <math.h>
#include <stdio.h>

#include "react_c.h"

static int run(const char* title, float impulse_ns)
{
    rc_world_def wd = rc_default_world_def();
    rc_world_id world;
    if (rc_world_create(&wd, &world) != RC_OK) {
        fprintf(stderr, "world: %s\n", rc_last_error());
        return 1;
    }
    rc_character_def cd = rc_default_character_def();
    rc_character_id ch;
    if (rc_character_create(world, &cd, &ch) != RC_OK) {
        fprintf(stderr, "character: %s\n", rc_last_error());
        rc_world_destroy(world);
        return 1;
    }
    printf("\n== %s: %.0f N*s on the belly, pushed from behind (force along +Z) for 0.1 s\n", title, impulse_ns);
    printf("%6s  %-9s %5s %6s %6s  %-7s %s\n", "t(s)", "phase", "steps", "tilt", "speed", "feet", "COM (m)");
    const float dt = 1.0f / 60.0f;
    float force[3] = {0.0f, 0.0f, impulse_ns / 0.1f};
    int32_t last_phase = -1;
    rc_character_state st;
    for (int frame = 0; frame <= 240; ++frame) {
        if (frame == 30) rc_character_apply_force(ch, RC_BODY_ABDOMEN, force, NULL, RC_SPACE_WORLD, 0.1f);
        rc_world_step(world, dt, NULL);
        rc_character_get_state(ch, &st);
        if (frame % 15 == 0 || st.phase != last_phase) {
            float speed = sqrtf(st.com_velocity[0] * st.com_velocity[0] + st.com_velocity[2] * st.com_velocity[2]);
            printf("%6.3f  %-9s %5d %5.1f° %5.2f  %s%s  (%.2f, %.2f, %.2f)\n", (frame + 1) * dt, rc_phase_name(st.phase),
                   (int)st.step_count, st.tilt * 57.29578f, speed, st.foot_contact[0] ? "L" : "-",
                   st.foot_contact[1] ? "R" : "-", st.com[0], st.com[1], st.com[2]);
            last_phase = st.phase;
        }
    }
    rc_event ev[64];
    int32_t n = 0;
    rc_character_poll_events(ch, ev, 64, &n);
    printf("events:");
    for (int32_t i = 0; i < n; ++i) printf(" %s@%.2fs", rc_event_name(ev[i].type), ev[i].time);
    printf("\nresult: %.0f N*s: %s after %d step(s)\n", impulse_ns, rc_phase_name(st.phase), (int)st.step_count);
    rc_world_destroy(world);
    return 0;
}

int main(void)
{
    printf("react_c %s\n%s\n", rc_version_string(), rc_build_info());
    int r = run("a light push: the ankles absorb it", 10.0f);
    r |= run("a firm push: balance-recovery steps", 60.0f);
    r |= run("a strong push: it falls", 200.0f);
    return r;
}
