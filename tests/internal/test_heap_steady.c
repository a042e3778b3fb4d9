/* No heap allocation inside rc_world_step after the warm-up, with a crowd whose contacts in one
 * substep are more than ODE keeps on its stack when it empties a joint group (1024): 100 limp
 * characters lying on the ground, 20 standing REACTING (activated a second time, so their ODE
 * worlds have grown already) and 20 KINEMATIC ones, one world. Before the contacts were spread
 * over several groups this took one allocation every substep (ODE's dJointGroupEmpty lists more
 * than 1024 joints on the heap). Counts by defining malloc, calloc,
 * realloc and the aligned allocations in this program, which is linked with the library's
 * objects and ODE (glibc; not under the sanitizers, which define them themselves: then the test
 * says so and checks nothing). */
#include <string.h>

#include "test_util.h"
#include "world/world.h"

#include "heap_count.h" /* bench/: malloc and the others defined here, counting (RC_HEAP_COUNT) */

#define FALLEN 100
#define REACTING 20
#define KINEMATIC 20
#define WARMUP_FRAMES 90
#define COUNTED_FRAMES 20

int main(void)
{
#if !HEAP_COUNTED
    printf("test_heap_steady: heap not counted in this build (sanitizers or not glibc): nothing checked\n");
    return 0;
#else
    rc_world_def wd = rc_default_world_def();
    rc_world_id wid;
    CHECK_OK(rc_world_create(&wd, &wid));
    rc_world* w = rc_world_lookup(wid);
    enum { N = FALLEN + REACTING + KINEMATIC };
    rc_character_id c[N];
    for (int i = 0; i < N; ++i) {
        rc_character_def cd = rc_default_character_def();
        cd.position[0] = 3.0f * (float)(i % 12);
        cd.position[2] = 3.0f * (float)(i / 12);
        CHECK_OK(rc_character_create(wid, &cd, &c[i]));
        if (i < FALLEN) CHECK_OK(rc_character_activate(c[i], 1));
        else if (i < FALLEN + REACTING) CHECK_OK(rc_character_activate(c[i], 0));
    }
    const float dt = 1.0f / 60.0f;
    for (int f = 0; f < WARMUP_FRAMES; ++f) {
        /* the standing ones have blended back by now: activated again, they react through the
         * counted frames (their ODE worlds already grew to their size the first time) */
        if (f == WARMUP_FRAMES - 10)
            for (int i = FALLEN; i < FALLEN + REACTING; ++i) CHECK_OK(rc_character_activate(c[i], 0));
        CHECK_OK(rc_world_step(wid, dt, NULL));
    }
    /* the case this is about: a substep had more contact joints than one group takes */
    CHECK_MSG(w->contact_group_count >= 2, "only %d contact group(s): the crowd never had more than %d contacts",
              (int)w->contact_group_count, RC_CONTACTS_PER_GROUP);
    int phases[RC_PHASE_FALLEN + 1];
    memset(phases, 0, sizeof phases);
    for (int i = 0; i < N; ++i) {
        rc_character_state st;
        CHECK_OK(rc_character_get_state(c[i], &st));
        if (st.phase >= 0 && st.phase <= RC_PHASE_FALLEN) phases[st.phase] += 1;
    }
    CHECK_MSG(phases[RC_PHASE_FALLEN] >= FALLEN / 2, "%d of %d limp characters read FALLEN", phases[RC_PHASE_FALLEN], FALLEN);
    CHECK_MSG(phases[RC_PHASE_REACTING] + phases[RC_PHASE_BLENDING] == REACTING, "%d REACTING, %d BLENDING",
              phases[RC_PHASE_REACTING], phases[RC_PHASE_BLENDING]);
    CHECK_MSG(phases[RC_PHASE_KINEMATIC] == KINEMATIC, "%d KINEMATIC", phases[RC_PHASE_KINEMATIC]);

    heap_count_set(1);
    int32_t bad = 0;
    for (int f = 0; f < COUNTED_FRAMES; ++f)
        if (rc_world_step(wid, dt, NULL) != RC_OK) bad += 1;
    heap_count_set(0);
    long allocs = (long)heap_allocs();
    CHECK(bad == 0);
    CHECK_MSG(allocs == 0, "%ld heap allocations in %d frames (%d substeps) after the warm-up", allocs, COUNTED_FRAMES,
              COUNTED_FRAMES * 8);
    printf("test_heap_steady: %ld allocations in %d frames, %d contact groups\n", allocs, COUNTED_FRAMES,
           (int)w->contact_group_count);
    CHECK_OK(rc_world_destroy(wid));
    return test_finish("test_heap_steady");
#endif
}
