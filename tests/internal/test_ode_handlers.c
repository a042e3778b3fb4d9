/* ODE never takes the host down (the reliability issue's finding 2): ODE's dError and dDebug,
 * which print and then call exit() or abort(), return after our handlers (patched ODE); an
 * internal error during a step fails that step with RC_ERR_INTERNAL, resets the simulated
 * characters, and the world steps on. This test links the library's objects and ODE directly
 * (it calls ODE and reaches into the world), so it is built only as an internal test. */
#include <ode/ode.h>

#include "test_util.h"
#include "world/world.h"

static int g_logged;
static char g_last[512];

static void capture(int32_t level, const char* message, void* user)
{
    (void)user;
    if (level == RC_LOG_ERROR) {
        g_logged++;
        snprintf(g_last, sizeof g_last, "%s", message);
    }
}

int main(void)
{
    CHECK_OK(rc_set_log_callback(capture, NULL, RC_LOG_ERROR));
    rc_world_def wd = rc_default_world_def();
    rc_world_id w;
    CHECK_OK(rc_world_create(&wd, &w)); /* installs ODE's handlers */

    dDebug(3, "forced internal error %d", 42); /* aborted the process before */
    CHECK(g_logged == 1);
    CHECK_MSG(strstr(g_last, "forced internal error 42") != NULL, "logged '%s'", g_last);
    dError(4, "forced error %s", "x"); /* exit(1) before */
    CHECK(g_logged == 2);
    dMessage(5, "a message");          /* info: not an error */
    CHECK(g_logged == 2);

    /* during a step: the step fails, the reacting character is reset, the world goes on */
    rc_character_def cd = rc_default_character_def();
    rc_character_id c;
    CHECK_OK(rc_character_create(w, &cd, &c));
    float push[3] = {0, 0, 400};
    CHECK_OK(rc_character_apply_force(c, RC_BODY_CHEST, push, NULL, RC_SPACE_WORLD, 0.1f));
    CHECK_OK(rc_world_step(w, 1.0f / 60.0f, NULL));
    rc_character_state st;
    CHECK_OK(rc_character_get_state(c, &st));
    CHECK(st.phase == RC_PHASE_REACTING);
    rc_world* world = rc_world_lookup(w);
    CHECK(world != NULL);
    if (world) world->inject_ode_debug = 1;
    CHECK_RC(RC_ERR_INTERNAL, rc_world_step(w, 1.0f / 60.0f, NULL));
    CHECK_MSG(strstr(rc_last_error(), "injected") != NULL, "message '%s'", rc_last_error());
    CHECK_OK(rc_character_get_state(c, &st));
    CHECK(st.phase == RC_PHASE_KINEMATIC);
    rc_event ev[8];
    int32_t n = 0, reset = 0;
    CHECK_OK(rc_character_poll_events(c, ev, 8, &n));
    for (int i = 0; i < n; ++i) reset += ev[i].type == RC_EVENT_RESET && ev[i].value == 1;
    CHECK(reset == 1);
    for (int i = 0; i < 60; ++i) CHECK_OK(rc_world_step(w, 1.0f / 60.0f, NULL));
    CHECK_OK(rc_character_apply_force(c, RC_BODY_CHEST, push, NULL, RC_SPACE_WORLD, 0.1f));
    CHECK_OK(rc_world_step(w, 1.0f / 60.0f, NULL));
    CHECK_OK(rc_character_get_state(c, &st));
    CHECK(st.phase == RC_PHASE_REACTING); /* it still reacts */
    CHECK_OK(rc_set_log_callback(NULL, NULL, RC_LOG_WARNING));
    CHECK_OK(rc_world_destroy(w));
    return test_finish("test_ode_handlers");
}
