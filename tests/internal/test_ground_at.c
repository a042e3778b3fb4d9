/* rc_world_ground_at (internal, for the controller): the ground plane's height exactly as
 * rc_world_ground_y gives it, the top of static and kinematic shapes below the point, never a
 * character's body, nothing below (0), and shapes the characters do not collide with are not
 * ground. Linked with the library's objects (the function is not exported). */
#include <ode/ode.h>

#include "test_util.h"
#include "world/world.h"

static void check_ground(const rc_world* w, float x, float z, float y_from, int32_t want_found, float want_y,
                         float want_ny, const char* what)
{
    float y = -123, n[3] = {9, 9, 9};
    int32_t found = rc_world_ground_at(w, x, z, y_from, &y, n);
    CHECK_MSG(found == want_found, "%s: found %d", what, (int)found);
    CHECK_MSG(fabsf(y - want_y) < 1e-4f, "%s: y %g, expected %g", what, (double)y, (double)want_y);
    CHECK_MSG(fabsf(n[1] - want_ny) < 1e-3f, "%s: normal y %g, expected %g", what, (double)n[1], (double)want_ny);
    float len = sqrtf(n[0] * n[0] + n[1] * n[1] + n[2] * n[2]);
    CHECK_NEAR(len, 1.0, 1e-4);
}

int main(void)
{
    rc_world_def wd = rc_default_world_def();
    wd.ground_height = 0.25f;
    rc_world_id id;
    CHECK_OK(rc_world_create(&wd, &id));
    rc_world* w = rc_world_lookup(id);
    CHECK(w != NULL);
    /* only the plane: exactly its height, from above and from below it */
    check_ground(w, 3, 4, 10, 1, rc_world_ground_y(w), 1, "plane");
    CHECK(rc_world_ground_y(w) == 0.25f);
    check_ground(w, 3, 4, -2, 1, 0.25f, 1, "plane from below");

    /* a static box (top 1.25), a kinematic sphere (top 2.0), a box characters pass through */
    rc_shape_def d = rc_default_shape_def();
    d.position[0] = 10, d.position[1] = 0.75f;
    rc_shape_id s;
    CHECK_OK(rc_world_add_shape(id, &d, &s));
    d = rc_default_shape_def();
    d.type = RC_SHAPE_SPHERE;
    d.kinematic = 1;
    d.radius = 1;
    d.position[0] = 20, d.position[1] = 1;
    CHECK_OK(rc_world_add_shape(id, &d, &s));
    d = rc_default_shape_def();
    d.position[0] = 30, d.position[1] = 0.75f;
    d.collide_mask = 0;
    CHECK_OK(rc_world_add_shape(id, &d, &s));
    /* a tilted box: 30 degrees about z */
    d = rc_default_shape_def();
    d.position[0] = 40, d.position[1] = 2;
    d.rotation[2] = sinf(0.2617994f), d.rotation[3] = cosf(0.2617994f);
    CHECK_OK(rc_world_add_shape(id, &d, &s));

    /* a heightfield (flat at 0.5) and a closed box mesh (top 1.25) */
    float heights[9] = {0.5f, 0.5f, 0.5f, 0.5f, 0.5f, 0.5f, 0.5f, 0.5f, 0.5f};
    d = rc_default_shape_def();
    d.type = RC_SHAPE_HEIGHTFIELD;
    d.heights = heights;
    d.count_x = d.count_z = 3;
    d.position[0] = 60;
    CHECK_OK(rc_world_add_shape(id, &d, &s));
    static const float v[8 * 3] = {-1, -1, -1, 1, -1, -1, 1, 1, -1, -1, 1, -1, -1, -1, 1, 1, -1, 1, 1, 1, 1, -1, 1, 1};
    static const int32_t t[12 * 3] = {0, 2, 1, 0, 3, 2, 4, 5, 6, 4, 6, 7, 0, 1, 5, 0, 5, 4,
                                      3, 7, 6, 3, 6, 2, 0, 4, 7, 0, 7, 3, 1, 2, 6, 1, 6, 5};
    float half[8 * 3];
    for (int i = 0; i < 24; ++i) half[i] = 0.5f * v[i];
    d = rc_default_shape_def();
    d.type = RC_SHAPE_MESH;
    d.vertices = half, d.vertex_count = 8, d.indices = t, d.index_count = 36;
    d.position[0] = 70, d.position[1] = 0.75f;
    CHECK_OK(rc_world_add_shape(id, &d, &s));
    check_ground(w, 60.3f, 0.2f, 5, 1, 0.5f, 1, "heightfield");
    check_ground(w, 70.1f, 0.1f, 5, 1, 1.25f, 1, "mesh");
    check_ground(w, 70.1f, 0.1f, 1.0f, 1, 0.25f, 1, "inside the mesh: the plane below");

    check_ground(w, 10, 0, 5, 1, 1.25f, 1, "static box");
    check_ground(w, 10, 0, 1.0f, 1, 0.25f, 1, "inside the box: the plane below");
    check_ground(w, 20, 0, 5, 1, 2.0f, 1, "kinematic sphere");
    check_ground(w, 30, 0, 5, 1, 0.25f, 1, "a box characters do not meet");
    check_ground(w, 40, 0, 5, 1, 2.0f + 0.5f / cosf(0.5235988f), cosf(0.5235988f), "tilted box");

    /* a character is never ground */
    rc_character_def cd = rc_default_character_def();
    cd.position[0] = 50;
    rc_character_id c;
    CHECK_OK(rc_character_create(id, &cd, &c));
    check_ground(w, 50, 0, 5, 1, 0.25f, 1, "over a character");
    CHECK_OK(rc_world_destroy(id));

    /* no plane */
    wd = rc_default_world_def();
    wd.ground_enabled = 0;
    CHECK_OK(rc_world_create(&wd, &id));
    w = rc_world_lookup(id);
    check_ground(w, 0, 0, 5, 0, -1e9f, 1, "nothing");
    d = rc_default_shape_def();
    CHECK_OK(rc_world_add_shape(id, &d, &s));
    check_ground(w, 0, 0, 5, 1, 0.5f, 1, "a box over the hole");
    check_ground(w, 0, 0, 0.4f, 0, -1e9f, 1, "below the box's top: the ray starts inside");
    check_ground(w, 2, 0, 5, 0, -1e9f, 1, "beside the box");
    float y;
    CHECK(rc_world_ground_at(w, 0, 0, 5, &y, NULL) == 1 && fabsf(y - 0.5f) < 1e-4f); /* Nullable normal */
    CHECK_OK(rc_world_destroy(id));
    return test_finish("test_ground_at");
}
