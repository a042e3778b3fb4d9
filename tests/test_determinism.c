/* Two runs with the same inputs give bit-identical poses, also with other worlds in between
 * and with different frame splits of the same substeps. */
#include "test_scene.h"

typedef struct { rc_pose a, b; double time; } outcome;

static outcome run_scene(int noise_world, float frame_dt)
{
    outcome o;
    memset(&o, 0, sizeof o);
    rc_world_id noise = {0, 0};
    if (noise_world) {
        noise = scene_world(1, -9.81f);
        rc_character_id x = scene_character(noise, 0, 0, 0);
        float f[3] = {300, 0, 0};
        rc_character_apply_force(x, RC_BODY_HEAD, f, NULL, RC_SPACE_WORLD, 0.2f);
    }
    rc_world_id w = scene_world(1, -9.81f);
    rc_character_id a = scene_character(w, 0, 0, 0);
    rc_character_id b = scene_character(w, 0.2f, 0.8f, 3.0f);
    float f[3] = {150, 0, 900};
    rc_character_apply_force(a, RC_BODY_CHEST, f, NULL, RC_SPACE_WORLD, 0.1f);
    int frames = (int)(2.5f / frame_dt + 0.5f);
    for (int i = 0; i < frames; ++i) {
        rc_world_step(w, frame_dt, NULL);
        if (noise_world) rc_world_step(noise, frame_dt, NULL);
    }
    rc_character_get_pose(a, &o.a);
    rc_character_get_pose(b, &o.b);
    rc_world_get_time(w, &o.time);
    rc_world_destroy(w);
    if (noise_world) rc_world_destroy(noise);
    return o;
}

int main(void)
{
    outcome r1 = run_scene(0, 1.0f / 60.0f);
    outcome r2 = run_scene(0, 1.0f / 60.0f);
    outcome r3 = run_scene(1, 1.0f / 60.0f);
    outcome r4 = run_scene(0, 1.0f / 120.0f); /* same substeps, other frame split */
    CHECK(memcmp(&r1, &r2, sizeof r1) == 0);
    CHECK(memcmp(&r1, &r3, sizeof r1) == 0);
    CHECK(r1.time == r4.time);
    CHECK(memcmp(&r1.a, &r4.a, sizeof r1.a) == 0);
    /* and the scene did something: A moved off its start */
    CHECK(hypotf(r1.a.root_position[0], r1.a.root_position[2]) > 0.05f);
    return test_finish("test_determinism");
}
