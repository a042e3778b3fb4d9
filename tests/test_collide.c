/* Several characters in one world collide with each other and with the ground. */
#include "test_scene.h"

static void test_fall_onto_standing_character(void)
{
    rc_world_id w = scene_world(1, -9.81f);
    rc_character_id a = scene_character(w, 0, 0, 0);
    rc_character_id b = scene_character(w, 0, 0.75f, 3.14159265f); /* face to face */
    rc_transform b0[RC_BODY_COUNT], b1[RC_BODY_COUNT];
    int32_t n;
    CHECK_OK(rc_character_get_body_transforms(b, b0, RC_BODY_COUNT, &n));
    float f[3] = {0, 0, 1200.0f}; /* A is pushed hard toward B */
    CHECK_OK(rc_character_apply_force(a, RC_BODY_CHEST, f, NULL, RC_SPACE_WORLD, 0.1f));
    int b_reacted_at = -1;
    float closest = 1e9f; /* torso to torso, over the whole scene */
    for (int frame = 0; frame < 120; ++frame) {
        CHECK_OK(rc_world_step(w, 1.0f / 60.0f, NULL));
        if (b_reacted_at < 0 && scene_state(b).phase != RC_PHASE_KINEMATIC) b_reacted_at = frame;
        rc_transform ta[RC_BODY_COUNT], tb[RC_BODY_COUNT];
        CHECK_OK(rc_character_get_body_transforms(a, ta, RC_BODY_COUNT, &n));
        CHECK_OK(rc_character_get_body_transforms(b, tb, RC_BODY_COUNT, &n));
        for (int i = RC_BODY_PELVIS; i <= RC_BODY_HEAD; ++i)
            for (int k = RC_BODY_PELVIS; k <= RC_BODY_HEAD; ++k) {
                float d[3];
                glm_vec3_sub(ta[i].position, tb[k].position, d);
                closest = fminf(closest, glm_vec3_norm(d));
            }
    }
    CHECK_MSG(b_reacted_at >= 0, "B never left KINEMATIC although A fell into it");
    CHECK_OK(rc_character_get_body_transforms(b, b1, RC_BODY_COUNT, &n));
    float moved = 0;
    for (int i = 0; i < RC_BODY_COUNT; ++i) {
        float d[3];
        glm_vec3_sub(b1[i].position, b0[i].position, d);
        moved = fmaxf(moved, glm_vec3_norm(d));
    }
    printf("B reacted at frame %d, its bodies moved up to %.3f m\n", b_reacted_at, (double)moved);
    CHECK(moved > 0.05f);
    /* the trunks never passed into each other: trunk boxes are at least ~0.16 m deep, so two
     * centres closer than that would overlap (measured closest distance printed) */
    printf("closest trunk-to-trunk centre distance: %.3f m\n", (double)closest);
    CHECK(closest > 0.15f);
    CHECK_OK(rc_world_destroy(w));
}

static void test_ground_supports_fallen_bodies(void)
{
    rc_world_id w = scene_world(1, -9.81f);
    rc_character_id a = scene_character(w, 0, 0, 0);
    CHECK_OK(rc_character_activate(a, 1));
    scene_run(w, 3.0f);
    rc_transform t[RC_BODY_COUNT];
    float ext[3 * RC_BODY_COUNT];
    int32_t n;
    CHECK_OK(rc_character_get_body_transforms(a, t, RC_BODY_COUNT, &n));
    CHECK_OK(rc_character_get_body_sizes(a, ext, RC_BODY_COUNT, &n));
    for (int i = 0; i < RC_BODY_COUNT; ++i) {
        float r = fminf(ext[3 * i], fminf(ext[3 * i + 1], ext[3 * i + 2]));
        CHECK_MSG(t[i].position[1] > r * 0.5f, "%s sank to y = %g", rc_body_name(i), (double)t[i].position[1]);
    }
    rc_character_state st = scene_state(a);
    CHECK(st.phase == RC_PHASE_FALLEN);
    CHECK(st.ground_contacts & ~((1u << RC_BODY_L_FOOT) | (1u << RC_BODY_R_FOOT)));
    CHECK_OK(rc_world_destroy(w));
}

int main(void)
{
    test_fall_onto_standing_character();
    test_ground_supports_fallen_bodies();
    return test_finish("test_collide");
}
