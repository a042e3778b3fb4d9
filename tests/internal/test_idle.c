/* Idle characters (world.c: KINEMATIC with nothing that moves near them sit out the substeps and
 * are caught up when read): a world with idle characters gives bit for bit what the same world
 * gives with idling turned off, whether it is read every frame or only now and then, through a
 * walk, a push onto an idle character, a limp character that falls onto an idle one (which
 * then wakes), and a moving platform that comes near. Also checks that they do sit out: after a
 * step, the far-away characters are stale and the ones near moving things are not. Linked with
 * the library's objects (w->idle_enabled is internal). */
#include <ode/ode.h>
#include <string.h>

#include "test_util.h"
#include "world/world.h"

#define N 5
#define FRAMES 200

static uint64_t fnv(uint64_t h, const void* data, size_t n)
{
    const unsigned char* p = (const unsigned char*)data;
    for (size_t i = 0; i < n; ++i) h = (h ^ p[i]) * 1099511628211ull;
    return h;
}

typedef struct result {
    uint64_t hash;
    int stale_far, stale_near, stale_before; /* frames the far walker sat out; character 1 with the
                                                box moving beside it, and before it moved */
    int woke;                  /* character 3 reacted after character 2 fell onto it */
} result;

static result run(int idle, int read_every)
{
    result out;
    memset(&out, 0, sizeof out);
    out.hash = 1469598103934665603ull;
    rc_world_def wd = rc_default_world_def();
    rc_world_id wid;
    CHECK_OK(rc_world_create(&wd, &wid));
    rc_world* w = rc_world_lookup(wid);
    w->idle_enabled = idle;
    rc_shape_def sd = rc_default_shape_def();
    sd.type = RC_SHAPE_BOX;
    sd.kinematic = 1;
    sd.half_extents[0] = 0.3f, sd.half_extents[1] = 0.3f, sd.half_extents[2] = 0.3f;
    sd.position[0] = 4.0f, sd.position[1] = 0.3f, sd.position[2] = -1.2f;
    rc_shape_id box;
    CHECK_OK(rc_world_add_shape(wid, &sd, &box));
    static const float pos[N][3] = {{0, 0, 0}, {4, 0, 0}, {-4, 0, 0}, {-4, 0, 0.9f}, {10, 0, 10}};
    rc_character_id c[N];
    for (int i = 0; i < N; ++i) {
        rc_character_def cd = rc_default_character_def();
        memcpy(cd.position, pos[i], sizeof cd.position);
        CHECK_OK(rc_character_create(wid, &cd, &c[i]));
    }
    rc_motion_id clip;
    rc_motion_load_def ld = rc_default_motion_load_def();
    ld.scale = 0.056444f;
    ld.first_frame = 1;
    CHECK_OK(rc_motion_load_bvh(RC_SHARED_DIR "/mocap/cmu/35_01.bvh", &ld, &clip));
    CHECK_OK(rc_motion_set_target(clip, 1.75f, NULL));
    const float dt = 1.0f / 60.0f;
    rc_character* far = rc_character_lookup(c[4]);
    rc_character* near = rc_character_lookup(c[1]);
    for (int f = 0; f < FRAMES; ++f) {
        rc_pose p;
        CHECK_OK(rc_motion_sample_pose(clip, 0.5 + f * dt, RC_LOOP_ADVANCE, &p, NULL));
        rc_pose p4 = p;
        p4.root_position[0] += pos[4][0], p4.root_position[2] += pos[4][2];
        CHECK_OK(rc_character_set_target_pose(c[4], &p4)); /* walks, far from everything */
        /* the box, still at 1.2 m, slides toward character 1 from frame 60 to 150 and stops short */
        float t = f < 60 ? 0.0f : fminf((float)(f - 60) * dt, 1.5f);
        float bp[3] = {4.0f, 0.3f, -1.2f + 0.2f * t}, br[4] = {0, 0, 0, 1}, bl[3] = {0, 0, f >= 60 && t < 1.5f ? 0.2f : 0.0f},
              ba[3] = {0, 0, 0};
        CHECK_OK(rc_shape_set_transform(wid, box, bp, br, bl, ba));
        if (f == 30) { /* a push on a character that has been idle for 30 frames */
            float push[3] = {0, 0, 300};
            CHECK_OK(rc_character_apply_force(c[0], RC_BODY_CHEST, push, NULL, RC_SPACE_WORLD, 0.1f));
        }
        if (f == 40) { /* 2 falls limp onto 3 (which stands idle 0.9 m away) */
            CHECK_OK(rc_character_activate(c[2], 1));
            float push[3] = {0, 0, 400};
            CHECK_OK(rc_character_apply_force(c[2], RC_BODY_CHEST, push, NULL, RC_SPACE_WORLD, 0.1f));
        }
        CHECK_OK(rc_world_step(wid, dt, NULL));
        if (idle) {
            out.stale_far += far->stale;
            if (f > 60 && f < 150) out.stale_near += near->stale;
            if (f > 5 && f < 59) out.stale_before += near->stale;
        }
        if (read_every || f % 37 == 36 || f == FRAMES - 1) {
            for (int i = 0; i < N; ++i) {
                rc_transform tr[RC_BODY_COUNT];
                int32_t count;
                rc_character_state st;
                CHECK_OK(rc_character_get_body_transforms(c[i], tr, RC_BODY_COUNT, &count));
                CHECK_OK(rc_character_get_state(c[i], &st));
                out.hash = fnv(out.hash, tr, sizeof tr);
                out.hash = fnv(out.hash, &st, sizeof st);
            }
        }
        rc_event ev[16];
        int32_t ne = 0;
        CHECK_OK(rc_character_poll_events(c[3], ev, 16, &ne));
        for (int e = 0; e < ne; ++e)
            if (ev[e].type == RC_EVENT_REACT) out.woke = 1;
    }
    CHECK_OK(rc_motion_destroy(clip));
    CHECK_OK(rc_world_destroy(wid));
    return out;
}

int main(void)
{
    for (int read_every = 1; read_every >= 0; --read_every) {
        result on = run(1, read_every), off = run(0, read_every);
        CHECK_MSG(on.hash == off.hash, "read %s: idling %016llx, not idling %016llx", read_every ? "every frame" : "now and then",
                  (unsigned long long)on.hash, (unsigned long long)off.hash);
        CHECK_MSG(on.woke && off.woke, "character 3 did not react to 2 falling onto it (%d, %d)", on.woke, off.woke);
        CHECK_MSG(on.stale_far >= FRAMES - 2, "the far walker sat out %d of %d frames", on.stale_far, FRAMES);
        CHECK_MSG(on.stale_near == 0, "character 1 sat out %d of 89 frames with the box moving beside it", on.stale_near);
        CHECK_MSG(on.stale_before >= 50, "character 1 sat out %d of 53 frames before the box moved", on.stale_before);
    }
    return test_finish("test_idle");
}
