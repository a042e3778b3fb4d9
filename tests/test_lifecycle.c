/* Worlds and characters: many created and destroyed, stale and double-destroyed handles, the
 * capacity limit, and that a world stays usable after every failure. */
#include "test_util.h"

static void test_many_worlds_and_characters(void)
{
    for (int round = 0; round < 3; ++round) {
        rc_world_id worlds[20];
        rc_character_id chars[20][5];
        rc_world_def wd = rc_default_world_def();
        rc_character_def cd = rc_default_character_def();
        for (int i = 0; i < 20; ++i) {
            CHECK_OK(rc_world_create(&wd, &worlds[i]));
            for (int k = 0; k < 5; ++k) {
                cd.position[0] = 1.5f * (float)k;
                CHECK_OK(rc_character_create(worlds[i], &cd, &chars[i][k]));
            }
            int32_t n = -1;
            CHECK_OK(rc_world_get_character_count(worlds[i], &n));
            CHECK(n == 5);
        }
        /* destroy some characters directly, the rest with their worlds */
        for (int i = 0; i < 20; ++i) {
            CHECK_OK(rc_character_destroy(chars[i][2]));
            CHECK(!rc_character_is_valid(chars[i][2]));
            CHECK_OK(rc_world_step(worlds[i], 1.0f / 60.0f, NULL));
        }
        for (int i = 0; i < 20; ++i) {
            CHECK_OK(rc_world_destroy(worlds[i]));
            CHECK(!rc_world_is_valid(worlds[i]));
            for (int k = 0; k < 5; ++k) CHECK(!rc_character_is_valid(chars[i][k]));
        }
    }
}

static void test_stale_handles(void)
{
    rc_world_def wd = rc_default_world_def();
    rc_world_id w1, w2;
    CHECK_OK(rc_world_create(&wd, &w1));
    CHECK_OK(rc_world_destroy(w1));
    CHECK_RC(RC_ERR_INVALID_HANDLE, rc_world_destroy(w1)); /* double destroy */
    CHECK_RC(RC_ERR_INVALID_HANDLE, rc_world_step(w1, 0.01f, NULL));
    CHECK_OK(rc_world_create(&wd, &w2)); /* very likely reuses the slot */
    CHECK(w2.index1 != w1.index1 || w2.generation != w1.generation);
    CHECK_RC(RC_ERR_INVALID_HANDLE, rc_world_step(w1, 0.01f, NULL)); /* stale, not w2 */
    CHECK(strstr(rc_last_error(), "stale") != NULL);

    rc_character_def cd = rc_default_character_def();
    rc_character_id c1, c2;
    CHECK_OK(rc_character_create(w2, &cd, &c1));
    CHECK_OK(rc_character_destroy(c1));
    CHECK_RC(RC_ERR_INVALID_HANDLE, rc_character_destroy(c1));
    CHECK_OK(rc_character_create(w2, &cd, &c2));
    rc_pose pose;
    CHECK_RC(RC_ERR_INVALID_HANDLE, rc_character_get_pose(c1, &pose));
    CHECK_OK(rc_character_get_pose(c2, &pose));
    rc_character_id null_char = {0, 0};
    rc_world_id null_world = {0, 0};
    CHECK_RC(RC_ERR_INVALID_HANDLE, rc_character_get_pose(null_char, &pose));
    CHECK_RC(RC_ERR_INVALID_HANDLE, rc_world_step(null_world, 0.01f, NULL));
    rc_character_id garbage = {123456, 77};
    CHECK_RC(RC_ERR_INVALID_HANDLE, rc_character_get_pose(garbage, &pose));
    rc_world_id wgot;
    CHECK_OK(rc_character_get_world(c2, &wgot));
    CHECK(wgot.index1 == w2.index1 && wgot.generation == w2.generation);
    CHECK_OK(rc_world_destroy(w2));
    CHECK_RC(RC_ERR_INVALID_HANDLE, rc_character_get_pose(c2, &pose)); /* died with its world */
}

static void test_world_capacity(void)
{
    rc_world_def wd = rc_default_world_def();
    static rc_world_id ws[RC_MAX_WORLDS + 1];
    int created = 0;
    int32_t last = RC_OK;
    for (int i = 0; i < RC_MAX_WORLDS + 1; ++i) {
        last = rc_world_create(&wd, &ws[i]);
        if (last != RC_OK) break;
        ++created;
    }
    CHECK(created == RC_MAX_WORLDS);
    CHECK(last == RC_ERR_CAPACITY);
    for (int i = 0; i < created; ++i) CHECK_OK(rc_world_destroy(ws[i]));
    rc_world_id again;
    CHECK_OK(rc_world_create(&wd, &again)); /* usable after the failure */
    CHECK_OK(rc_world_destroy(again));
}

static void test_version(void)
{
    CHECK(rc_version() == RC_VERSION);
    CHECK(strcmp(rc_version_string(), "0.1.0") == 0 || rc_version() != 0x000100);
    CHECK(strstr(rc_build_info(), "ODE 0.16") != NULL);
    CHECK(strcmp(rc_result_string(RC_ERR_INVALID_HANDLE), "RC_ERR_INVALID_HANDLE") == 0);
    CHECK(strcmp(rc_result_string(12345), "RC_ERR_UNKNOWN_RESULT") == 0);
    for (int32_t code = RC_ERR_INTERNAL; code <= RC_OK; ++code)
        CHECK(strncmp(rc_result_string(code), "RC_", 3) == 0 && strcmp(rc_result_string(code), "RC_ERR_UNKNOWN_RESULT") != 0);
}

static int g_log_calls = 0;
static void on_log(int32_t level, const char* message, void* user)
{
    (void)level;
    if (message && message[0]) ++*(int*)user;
}

static void test_log_callback(void)
{
    CHECK_OK(rc_set_log_callback(on_log, &g_log_calls, RC_LOG_DEBUG));
    rc_world_id bad = {0, 0};
    rc_world_step(bad, 0.1f, NULL); /* failures are logged at debug level */
    CHECK(g_log_calls > 0);
    CHECK_RC(RC_ERR_INVALID_ARGUMENT, rc_set_log_callback(on_log, NULL, 99));
    CHECK_OK(rc_set_log_callback(NULL, NULL, RC_LOG_ERROR));
    int before = g_log_calls;
    rc_world_step(bad, 0.1f, NULL);
    CHECK(g_log_calls == before);
}

int main(void)
{
    test_version();
    test_many_worlds_and_characters();
    test_stale_handles();
    test_world_capacity();
    test_log_callback();
    return test_finish("test_lifecycle");
}
