/* World geometry: every shape type holds a ragdoll up over a hole in the ground (no ground plane),
 * raycasts hit each shape at its analytic distance and normal, a moving kinematic shape starts a
 * standing character's reaction (a static one does not), layers stop collisions, bad input is
 * refused with the right code and leaves the world steppable, removing a shape mid-simulation is
 * safe, and contact events report a hit. */
#include "test_scene.h"

static const float k_identity[4] = {0, 0, 0, 1};

static rc_world_id hole_world(float contact_event_impulse)
{
    rc_world_def wd = rc_default_world_def();
    wd.ground_enabled = 0;
    wd.contact_event_impulse = contact_event_impulse;
    rc_world_id w = {0, 0};
    CHECK_OK(rc_world_create(&wd, &w));
    return w;
}

/* A closed box mesh: 8 corners, 12 triangles, counter-clockwise seen from outside. */
static const float k_box_vertices[8 * 3] = {-1, -1, -1, 1, -1, -1, 1, 1, -1, -1, 1, -1,
                                            -1, -1, 1,  1, -1, 1,  1, 1, 1,  -1, 1, 1};
static const int32_t k_box_indices[12 * 3] = {0, 2, 1, 0, 3, 2, /* -z */ 4, 5, 6, 4, 6, 7, /* +z */
                                              0, 1, 5, 0, 5, 4, /* -y */ 3, 7, 6, 3, 6, 2, /* +y */
                                              0, 4, 7, 0, 7, 3, /* -x */ 1, 2, 6, 1, 6, 5 /* +x */};

static float g_mesh_vertices[8 * 3];

/* A shape whose top surface is y = 0 under the origin (about 4 m across). */
static rc_shape_def top_at_zero(int32_t type, float* heights)
{
    rc_shape_def d = rc_default_shape_def();
    d.type = type;
    switch (type) {
    case RC_SHAPE_BOX:
        d.half_extents[0] = 2, d.half_extents[1] = 0.5f, d.half_extents[2] = 2;
        d.position[1] = -0.5f;
        break;
    case RC_SHAPE_SPHERE:
        d.radius = 20;
        d.position[1] = -20;
        break;
    case RC_SHAPE_CAPSULE: { /* lying along x: a quarter turn about z */
        d.radius = 4;
        d.half_height = 2;
        d.position[1] = -4;
        d.rotation[2] = 0.70710678f, d.rotation[3] = 0.70710678f;
        break;
    }
    case RC_SHAPE_PLANE: break;
    case RC_SHAPE_HEIGHTFIELD:
        for (int i = 0; i < 9 * 9; ++i) heights[i] = 0.0f;
        d.heights = heights;
        d.count_x = d.count_z = 9;
        d.cell_size_x = d.cell_size_z = 0.5f;
        break;
    case RC_SHAPE_MESH:
        for (int i = 0; i < 8; ++i) {
            g_mesh_vertices[3 * i + 0] = 2.0f * k_box_vertices[3 * i + 0];
            g_mesh_vertices[3 * i + 1] = 0.5f * k_box_vertices[3 * i + 1];
            g_mesh_vertices[3 * i + 2] = 2.0f * k_box_vertices[3 * i + 2];
        }
        d.vertices = g_mesh_vertices;
        d.vertex_count = 8;
        d.indices = k_box_indices;
        d.index_count = 36;
        d.position[1] = -0.5f;
        break;
    }
    return d;
}

static const char* k_type_names[] = {"box", "capsule", "sphere", "plane", "heightfield", "mesh"};

static void lowest_body(rc_character_id c, float* out_min_y, float* out_pelvis_y)
{
    rc_transform t[RC_BODY_COUNT];
    int32_t n;
    CHECK_OK(rc_character_get_body_transforms(c, t, RC_BODY_COUNT, &n));
    float lo = 1e9f;
    for (int i = 0; i < RC_BODY_COUNT; ++i) lo = fminf(lo, t[i].position[1]);
    *out_min_y = lo;
    *out_pelvis_y = t[RC_BODY_PELVIS].position[1];
}

static void test_each_shape_holds_a_ragdoll(void)
{
    for (int32_t type = RC_SHAPE_BOX; type <= RC_SHAPE_MESH; ++type) {
        rc_world_id w = hole_world(0);
        float heights[81];
        rc_shape_def d = top_at_zero(type, heights);
        rc_shape_id s;
        CHECK_OK(rc_world_add_shape(w, &d, &s));
        rc_character_id c = scene_character(w, 0, 0, 0);
        CHECK_OK(rc_character_activate(c, 1));
        scene_run(w, 3.0f);
        float lo, pelvis;
        lowest_body(c, &lo, &pelvis);
        rc_character_state st = scene_state(c);
        float speed = sqrtf(st.com_velocity[0] * st.com_velocity[0] + st.com_velocity[1] * st.com_velocity[1] +
                            st.com_velocity[2] * st.com_velocity[2]);
        printf("%-11s lowest body centre y = %.3f, pelvis y = %.3f, COM speed %.3f m/s, ground contacts 0x%x\n",
               k_type_names[type], (double)lo, (double)pelvis, (double)speed, (unsigned)st.ground_contacts);
        /* the bodies lie on the top surface: centres above it (limbs are about 0.05 m thick), none
         * far above, at rest. The sphere's and the capsule's tops fall away from the middle (the
         * capsule's by 13 cm 1 m off its axis's top, across it), so there the test is that no body
         * centre is inside the shape by more than a limb's half thickness, whichever way the
         * ragdoll fell. */
        if (type == RC_SHAPE_SPHERE || type == RC_SHAPE_CAPSULE) {
            rc_transform t[RC_BODY_COUNT];
            int32_t nb;
            CHECK_OK(rc_character_get_body_transforms(c, t, RC_BODY_COUNT, &nb));
            float deepest = -1e9f;
            for (int i = 0; i < RC_BODY_COUNT; ++i) {
                const float* p = t[i].position;
                /* distance to the sphere's centre, or to the capsule's axis (along x, |x| <= 2) */
                float ax = type == RC_SHAPE_CAPSULE ? fmaxf(0.0f, fabsf(p[0]) - d.half_height) : p[0] - d.position[0];
                float dy = p[1] - d.position[1], dz = p[2] - d.position[2];
                float depth = d.radius - sqrtf(ax * ax + dy * dy + dz * dz);
                deepest = fmaxf(deepest, depth);
            }
            CHECK_MSG(deepest < 0.03f && lo < 0.2f, "%s: a body centre %.3f m inside the shape (lowest at y = %g)", k_type_names[type],
                      (double)deepest, (double)lo);
        } else {
            CHECK_MSG(lo > -0.08f && lo < 0.2f, "%s: lowest body centre at y = %g", k_type_names[type], (double)lo);
        }
        CHECK_MSG(pelvis > 0.0f && pelvis < 0.5f, "%s: pelvis at y = %g", k_type_names[type], (double)pelvis);
        CHECK_MSG(speed < 0.3f, "%s: still moving at %g m/s", k_type_names[type], (double)speed);
        CHECK_MSG(st.ground_contacts != 0, "%s: no body counts the shape as ground", k_type_names[type]);
        CHECK_OK(rc_world_destroy(w)); /* frees the shape */
        CHECK(!rc_shape_is_valid(w, s));
    }
}

static void check_hit(rc_world_id w, const float o[3], const float dir[3], uint32_t mask, float want_distance,
                      const float want_normal[3], rc_shape_id want_shape, const char* what)
{
    rc_ray_hit hit;
    int32_t found = -1;
    CHECK_OK(rc_world_raycast(w, o, dir, 100.0f, mask, &hit, &found));
    CHECK_MSG(found == 1, "%s: no hit", what);
    if (found != 1) return;
    CHECK_MSG(fabsf(hit.distance - want_distance) < 2e-3f, "%s: distance %g, expected %g", what, (double)hit.distance,
              (double)want_distance);
    for (int k = 0; k < 3; ++k)
        CHECK_MSG(fabsf(hit.normal[k] - want_normal[k]) < 2e-3f, "%s: normal (%g, %g, %g)", what, (double)hit.normal[0],
                  (double)hit.normal[1], (double)hit.normal[2]);
    for (int k = 0; k < 3; ++k) CHECK_NEAR(hit.position[k], o[k] + want_distance * dir[k], 3e-3);
    CHECK_MSG(hit.shape.index1 == want_shape.index1 && hit.shape.generation == want_shape.generation,
              "%s: hit shape {%d, %u}", what, (int)hit.shape.index1, (unsigned)hit.shape.generation);
    CHECK(hit.character.index1 == 0 && hit.body == -1);
}

static void test_raycasts(void)
{
    rc_world_id w = hole_world(0);
    const float down[3] = {0, -1, 0}, up_n[3] = {0, 1, 0};
    rc_shape_id ids[6];
    /* each shape at its own x, its top at y = 0 */
    float heights[81];
    for (int32_t type = RC_SHAPE_BOX; type <= RC_SHAPE_MESH; ++type) {
        rc_shape_def d = top_at_zero(type, heights);
        if (type == RC_SHAPE_PLANE) continue; /* below: one plane under everything */
        if (type == RC_SHAPE_HEIGHTFIELD) {   /* a slope: height = 0.1 * ix at x = (ix - 4) * 0.5 */
            for (int iz = 0; iz < 9; ++iz)
                for (int ix = 0; ix < 9; ++ix) heights[iz * 9 + ix] = 0.1f * (float)ix;
        }
        d.position[0] = 50.0f * (float)type;
        CHECK_OK(rc_world_add_shape(w, &d, &ids[type]));
    }
    rc_shape_def pd = rc_default_shape_def();
    pd.type = RC_SHAPE_PLANE;
    pd.normal[0] = 0, pd.normal[1] = 2, pd.normal[2] = 0; /* normalised */
    pd.offset = -10.0f;
    CHECK_OK(rc_world_add_shape(w, &pd, &ids[RC_SHAPE_PLANE]));
    int32_t count = 0;
    CHECK_OK(rc_world_get_shape_count(w, &count));
    CHECK(count == 6);

    for (int32_t type = RC_SHAPE_BOX; type <= RC_SHAPE_MESH; ++type) {
        if (type == RC_SHAPE_PLANE || type == RC_SHAPE_HEIGHTFIELD) continue;
        float o[3] = {50.0f * (float)type, 3.0f, 0.0f};
        check_hit(w, o, down, 0xFFFFFFFFu, 3.0f, up_n, ids[type], k_type_names[type]);
    }
    {   /* the plane, between the shapes */
        float o[3] = {25.0f, 0.0f, 0.0f};
        check_hit(w, o, down, RC_LAYER_DEFAULT, 10.0f, up_n, ids[RC_SHAPE_PLANE], "plane");
    }
    {   /* the heightfield at a grid sample (ix = 6: height 0.6) and midway between two (0.55) */
        float o[3] = {50.0f * RC_SHAPE_HEIGHTFIELD + 1.0f, 2.0f, 0.5f};
        float slope = 0.1f / 0.5f, nl = sqrtf(1 + slope * slope);
        float n[3] = {-slope / nl, 1 / nl, 0};
        check_hit(w, o, down, 0xFFFFFFFFu, 2.0f - 0.6f, n, ids[RC_SHAPE_HEIGHTFIELD], "heightfield sample");
        o[0] -= 0.25f;
        check_hit(w, o, down, 0xFFFFFFFFu, 2.0f - 0.55f, n, ids[RC_SHAPE_HEIGHTFIELD], "heightfield midway");
    }
    {   /* sideways: the box's -x face (at x = -2), the sphere 30 degrees off its top, the mesh's +z face, the capsule's cap */
        float o[3] = {-5.0f, -0.5f, 0.0f}, px[3] = {1, 0, 0}, nx[3] = {-1, 0, 0};
        check_hit(w, o, px, 0xFFFFFFFFu, 3.0f, nx, ids[RC_SHAPE_BOX], "box side");
        float s30 = sinf(0.5235988f), c30 = cosf(0.5235988f);
        float os[3] = {50.0f * RC_SHAPE_SPHERE + 20.0f * s30, 5.0f, 0.0f};
        float n[3] = {s30, c30, 0};
        check_hit(w, os, down, 0xFFFFFFFFu, 5.0f - (20.0f * c30 - 20.0f), n, ids[RC_SHAPE_SPHERE], "sphere at 30 deg");
        float om[3] = {50.0f * RC_SHAPE_MESH, -0.25f, 10.0f}, mz[3] = {0, 0, -1}, nz[3] = {0, 0, 1};
        check_hit(w, om, mz, 0xFFFFFFFFu, 8.0f, nz, ids[RC_SHAPE_MESH], "mesh side");
        float oc[3] = {50.0f * RC_SHAPE_CAPSULE + 5.0f, 3.0f, 0.0f}; /* beyond the cylinder: the cap */
        float capx = 5.0f - 2.0f, capy = sqrtf(16.0f - capx * capx);
        float nc[3] = {capx / 4.0f, capy / 4.0f, 0};
        check_hit(w, oc, down, 0xFFFFFFFFu, 3.0f - (capy - 4.0f), nc, ids[RC_SHAPE_CAPSULE], "capsule cap");
    }
    /* layer masks: the box on layer 2 is only hit with 2 in the mask; 0 hits nothing */
    {
        rc_shape_def d = rc_default_shape_def();
        d.layer = 2;
        d.position[0] = 500, d.position[1] = 0.5f;
        rc_shape_id b2;
        CHECK_OK(rc_world_add_shape(w, &d, &b2));
        float o[3] = {500, 5, 0};
        check_hit(w, o, down, 2u, 4.0f, up_n, b2, "layer 2 box");
        check_hit(w, o, down, RC_LAYER_DEFAULT, 15.0f, up_n, ids[RC_SHAPE_PLANE], "layer 1: the plane under it");
        rc_ray_hit hit;
        int32_t found = -1;
        CHECK_OK(rc_world_raycast(w, o, down, 100.0f, 0u, &hit, &found));
        CHECK(found == 0 && hit.body == -1 && hit.shape.index1 == 0);
        CHECK_OK(rc_world_raycast(w, o, down, 3.0f, 0xFFFFFFFFu, &hit, &found)); /* too short */
        CHECK(found == 0);
    }
    /* a character's body: only with RC_LAYER_CHARACTERS in the mask */
    {
        rc_character_id c = scene_character(w, 300, 0, 0);
        float o[3] = {300, 1.0f, 5.0f}, mz[3] = {0, 0, -1};
        rc_ray_hit hit;
        int32_t found = -1;
        CHECK_OK(rc_world_raycast(w, o, mz, 10.0f, 0xFFFFFFFFu, &hit, &found));
        CHECK(found == 1 && hit.character.index1 == c.index1 && hit.character.generation == c.generation);
        CHECK(hit.body >= 0 && hit.body < RC_BODY_COUNT && hit.shape.index1 == 0);
        CHECK(hit.distance > 4.5f && hit.distance < 5.0f && hit.normal[2] > 0.9f);
        printf("ray at the character hit %s at %.3f m\n", rc_body_name(hit.body), (double)hit.distance);
        CHECK_OK(rc_world_raycast(w, o, mz, 10.0f, ~RC_LAYER_CHARACTERS, &hit, &found));
        CHECK(found == 0);
    }
    CHECK_OK(rc_world_destroy(w));

    /* the ground plane of rc_world_def: shape and character null */
    rc_world_id g = scene_world(1, -9.81f);
    float o[3] = {1, 2, 3};
    rc_ray_hit hit;
    int32_t found = -1;
    CHECK_OK(rc_world_raycast(g, o, down, 5.0f, RC_LAYER_DEFAULT, &hit, &found));
    CHECK(found == 1 && hit.shape.index1 == 0 && hit.character.index1 == 0 && hit.body == -1);
    CHECK_NEAR(hit.distance, 2.0, 1e-4);
    CHECK_NEAR(hit.normal[1], 1.0, 1e-5);
    CHECK_OK(rc_world_destroy(g));
}

static void test_moving_shape_starts_a_reaction(void)
{
    rc_world_id w = scene_world(1, -9.81f);
    rc_character_id c = scene_character(w, 0, 0, 0);
    /* a static box through the character's shins and a resting kinematic box at its chest: no
     * reaction (they do not push) */
    rc_shape_def sd = rc_default_shape_def();
    sd.half_extents[0] = 0.3f, sd.half_extents[1] = 0.1f, sd.half_extents[2] = 0.3f;
    sd.position[1] = 0.3f;
    rc_shape_id st_box;
    CHECK_OK(rc_world_add_shape(w, &sd, &st_box));
    rc_shape_def kd = rc_default_shape_def();
    kd.kinematic = 1;
    kd.half_extents[0] = 0.3f, kd.half_extents[1] = 0.2f, kd.half_extents[2] = 0.2f;
    kd.position[1] = 1.25f, kd.position[2] = -0.25f; /* touching the chest's back */
    rc_shape_id kb;
    CHECK_OK(rc_world_add_shape(w, &kd, &kb));
    scene_run(w, 1.0f);
    CHECK_MSG(scene_state(c).phase == RC_PHASE_KINEMATIC, "a static or resting shape started a reaction");

    /* now the kinematic box moves forward (+z) at 1.5 m/s, driven frame by frame */
    float pos[3] = {0, 1.25f, -0.6f}, vel[3] = {0, 0, 1.5f};
    CHECK_OK(rc_shape_set_transform(w, kb, pos, k_identity, vel, NULL));
    rc_transform pelvis0[RC_BODY_COUNT];
    int32_t n;
    CHECK_OK(rc_character_get_body_transforms(c, pelvis0, RC_BODY_COUNT, &n));
    int reacted_at = -1;
    for (int frame = 0; frame < 90; ++frame) {
        CHECK_OK(rc_world_step(w, 1.0f / 60.0f, NULL));
        rc_transform t;
        CHECK_OK(rc_shape_get_transform(w, kb, &t));
        float v = frame <= 40 ? vel[2] : 0.0f;
        CHECK_NEAR(t.position[2], pos[2] + v / 60.0f, 1e-3); /* ODE moved it with its velocity */
        pos[2] += v / 60.0f;
        if (frame < 40) CHECK_OK(rc_shape_set_transform(w, kb, pos, k_identity, vel, NULL));
        else CHECK_OK(rc_shape_set_transform(w, kb, pos, k_identity, NULL, NULL)); /* stops */
        if (reacted_at < 0 && scene_state(c).phase != RC_PHASE_KINEMATIC) reacted_at = frame;
    }
    rc_transform t1[RC_BODY_COUNT];
    CHECK_OK(rc_character_get_body_transforms(c, t1, RC_BODY_COUNT, &n));
    printf("the moving box started the reaction at frame %d; the chest moved %.3f m forward\n", reacted_at,
           (double)(t1[RC_BODY_CHEST].position[2] - pelvis0[RC_BODY_CHEST].position[2]));
    CHECK_MSG(reacted_at >= 0 && reacted_at < 30, "reaction at frame %d", reacted_at);
    CHECK(t1[RC_BODY_CHEST].position[2] - pelvis0[RC_BODY_CHEST].position[2] > 0.05f);
    CHECK_OK(rc_world_destroy(w));
}

static void test_layers_stop_collisions(void)
{
    for (int mode = 0; mode < 3; ++mode) {
        rc_world_def wd = rc_default_world_def();
        wd.ground_enabled = 0;
        if (mode == 1) wd.character_collide_mask = RC_LAYER_DEFAULT; /* characters meet layer 1 only */
        rc_world_id w;
        CHECK_OK(rc_world_create(&wd, &w));
        float heights[81];
        rc_shape_def d = top_at_zero(RC_SHAPE_BOX, heights);
        if (mode == 1) d.layer = 4;
        if (mode == 2) d.collide_mask = ~RC_LAYER_CHARACTERS;
        rc_shape_id s;
        CHECK_OK(rc_world_add_shape(w, &d, &s));
        rc_character_id c = scene_character(w, 0, 0, 0);
        CHECK_OK(rc_character_activate(c, 1));
        scene_run(w, 1.5f);
        float lo, pelvis;
        lowest_body(c, &lo, &pelvis);
        if (mode == 0) CHECK_MSG(lo > -0.1f, "mode 0: fell to %g", (double)lo);
        else CHECK_MSG(pelvis < -3.0f, "mode %d: the masked-out box held the body (pelvis at %g)", mode, (double)pelvis);
        CHECK_OK(rc_world_destroy(w));
    }
}

static void test_bad_input(void)
{
    rc_world_id w = scene_world(1, -9.81f);
    rc_character_id c = scene_character(w, 0, 0, 0);
    rc_shape_id s = {7, 7};
    const float nan = NAN, inf = INFINITY;
    rc_shape_def d;
#define BAD(code, edit)                                                   \
    do {                                                                  \
        d = rc_default_shape_def();                                       \
        edit;                                                             \
        CHECK_RC(code, rc_world_add_shape(w, &d, &s));                    \
        CHECK(s.index1 == 0 && s.generation == 0);                        \
        CHECK(strlen(rc_last_error()) > 0);                               \
    } while (0)
    BAD(RC_ERR_BAD_DEF, d.struct_size = 8);
    BAD(RC_ERR_INVALID_ARGUMENT, d.type = 6);
    BAD(RC_ERR_INVALID_ARGUMENT, d.type = -1);
    BAD(RC_ERR_NOT_FINITE, d.position[1] = nan);
    BAD(RC_ERR_INVALID_ARGUMENT, d.position[0] = 1e6f);
    BAD(RC_ERR_NOT_FINITE, d.rotation[0] = inf);
    BAD(RC_ERR_INVALID_ARGUMENT, d.rotation[3] = 0);
    BAD(RC_ERR_INVALID_ARGUMENT, d.rotation[3] = 2);
    BAD(RC_ERR_NOT_FINITE, d.friction = nan);
    BAD(RC_ERR_INVALID_ARGUMENT, d.friction = -0.1f);
    BAD(RC_ERR_INVALID_ARGUMENT, d.layer = 0);
    BAD(RC_ERR_INVALID_ARGUMENT, d.layer = RC_LAYER_CHARACTERS | 1u);
    BAD(RC_ERR_INVALID_ARGUMENT, d.kinematic = 2);
    BAD(RC_ERR_INVALID_ARGUMENT, d.half_extents[1] = 0);
    BAD(RC_ERR_INVALID_ARGUMENT, d.half_extents[2] = -1);
    BAD(RC_ERR_NOT_FINITE, d.half_extents[0] = nan);
    BAD(RC_ERR_INVALID_ARGUMENT, (d.type = RC_SHAPE_SPHERE, d.radius = 0));
    BAD(RC_ERR_NOT_FINITE, (d.type = RC_SHAPE_SPHERE, d.radius = inf));
    BAD(RC_ERR_INVALID_ARGUMENT, (d.type = RC_SHAPE_CAPSULE, d.half_height = -0.5f));
    BAD(RC_ERR_INVALID_ARGUMENT, (d.type = RC_SHAPE_PLANE, d.normal[1] = 0));
    BAD(RC_ERR_NOT_FINITE, (d.type = RC_SHAPE_PLANE, d.normal[2] = nan));
    BAD(RC_ERR_NOT_FINITE, (d.type = RC_SHAPE_PLANE, d.offset = nan));
    BAD(RC_ERR_INVALID_ARGUMENT, (d.type = RC_SHAPE_PLANE, d.kinematic = 1));
    float heights[16] = {0};
    BAD(RC_ERR_NULL_ARGUMENT, (d.type = RC_SHAPE_HEIGHTFIELD, d.count_x = d.count_z = 4));
    BAD(RC_ERR_INVALID_ARGUMENT, (d.type = RC_SHAPE_HEIGHTFIELD, d.heights = heights, d.count_x = 1, d.count_z = 4));
    BAD(RC_ERR_INVALID_ARGUMENT, (d.type = RC_SHAPE_HEIGHTFIELD, d.heights = heights, d.count_x = d.count_z = 4, d.cell_size_x = 0));
    heights[9] = nan;
    BAD(RC_ERR_NOT_FINITE, (d.type = RC_SHAPE_HEIGHTFIELD, d.heights = heights, d.count_x = d.count_z = 4));
    heights[9] = 0;
    float verts[9] = {0, 0, 0, 1, 0, 0, 0, 0, 1};
    int32_t idx[6] = {0, 2, 1, 0, 1, 2};
#define MESH(vc, ic) (d.type = RC_SHAPE_MESH, d.vertices = verts, d.indices = idx, d.vertex_count = (vc), d.index_count = (ic))
    BAD(RC_ERR_NULL_ARGUMENT, (MESH(3, 3), d.vertices = NULL));
    BAD(RC_ERR_NULL_ARGUMENT, (MESH(3, 3), d.indices = NULL));
    BAD(RC_ERR_INVALID_ARGUMENT, MESH(3, 4));
    BAD(RC_ERR_INVALID_ARGUMENT, MESH(2, 3));
    BAD(RC_ERR_INVALID_ARGUMENT, MESH(3, 0));
    idx[4] = 3;
    BAD(RC_ERR_INVALID_ARGUMENT, MESH(3, 6));
    idx[4] = -1;
    BAD(RC_ERR_INVALID_ARGUMENT, MESH(3, 6));
    idx[4] = 1;
    verts[4] = inf;
    BAD(RC_ERR_NOT_FINITE, MESH(3, 6));
    verts[4] = 0;
#undef BAD
    d = rc_default_shape_def();
    CHECK_RC(RC_ERR_NULL_ARGUMENT, rc_world_add_shape(w, NULL, &s));
    CHECK_RC(RC_ERR_NULL_ARGUMENT, rc_world_add_shape(w, &d, NULL));
    rc_world_id nullw = {0, 0};
    CHECK_RC(RC_ERR_INVALID_HANDLE, rc_world_add_shape(nullw, &d, &s));

    /* a good mesh; then the stale handle after removal, and handles of another world */
    CHECK_OK(rc_world_add_shape(w, (MESH(3, 6), &d), &s));
    rc_world_id other = scene_world(0, -9.81f);
    CHECK_RC(RC_ERR_INVALID_HANDLE, rc_world_remove_shape(other, s));
    CHECK(!rc_shape_is_valid(other, s) && rc_shape_is_valid(w, s));
    float p[3] = {0, 0, 0}, q[4] = {0, 0, 0, 1}, v[3] = {0, 0, 0};
    CHECK_RC(RC_ERR_WRONG_STATE, rc_shape_set_transform(w, s, p, q, v, NULL)); /* static: no velocity */
    CHECK_OK(rc_shape_set_transform(w, s, p, q, NULL, NULL));
    float badq[4] = {0, 0, 0, 0}, nanp[3] = {0, nan, 0};
    CHECK_RC(RC_ERR_INVALID_ARGUMENT, rc_shape_set_transform(w, s, p, badq, NULL, NULL));
    CHECK_RC(RC_ERR_NOT_FINITE, rc_shape_set_transform(w, s, nanp, q, NULL, NULL));
    CHECK_RC(RC_ERR_NULL_ARGUMENT, rc_shape_set_transform(w, s, NULL, q, NULL, NULL));
    CHECK_OK(rc_world_remove_shape(w, s));
    CHECK_RC(RC_ERR_INVALID_HANDLE, rc_world_remove_shape(w, s));
    CHECK_RC(RC_ERR_INVALID_HANDLE, rc_shape_set_transform(w, s, p, q, NULL, NULL));
    rc_transform t;
    CHECK_RC(RC_ERR_INVALID_HANDLE, rc_shape_get_transform(w, s, &t));
    CHECK(!rc_shape_is_valid(w, s));
    CHECK_OK(rc_world_destroy(other));

    /* a kinematic shape: bad velocities */
    d = rc_default_shape_def();
    d.kinematic = 1;
    d.position[0] = 5;
    CHECK_OK(rc_world_add_shape(w, &d, &s));
    float nv[3] = {0, inf, 0}, big[3] = {1e5f, 0, 0};
    CHECK_RC(RC_ERR_NOT_FINITE, rc_shape_set_transform(w, s, p, q, nv, NULL));
    CHECK_RC(RC_ERR_NOT_FINITE, rc_shape_set_transform(w, s, p, q, NULL, nv));
    CHECK_RC(RC_ERR_INVALID_ARGUMENT, rc_shape_set_transform(w, s, p, q, big, NULL));
    /* a plane is not moved */
    rc_shape_id plane;
    d = rc_default_shape_def();
    d.type = RC_SHAPE_PLANE;
    d.offset = -5;
    CHECK_OK(rc_world_add_shape(w, &d, &plane));
    CHECK_RC(RC_ERR_UNSUPPORTED, rc_shape_set_transform(w, plane, p, q, NULL, NULL));

    /* raycast arguments */
    rc_ray_hit hit;
    int32_t found;
    float o[3] = {0, 1, 0}, dn[3] = {0, -1, 0}, zero[3] = {0, 0, 0}, nd[3] = {nan, -1, 0};
    CHECK_RC(RC_ERR_INVALID_ARGUMENT, rc_world_raycast(w, o, zero, 10, ~0u, &hit, &found));
    CHECK_RC(RC_ERR_NOT_FINITE, rc_world_raycast(w, o, nd, 10, ~0u, &hit, &found));
    CHECK_RC(RC_ERR_NOT_FINITE, rc_world_raycast(w, nanp, dn, 10, ~0u, &hit, &found));
    CHECK_RC(RC_ERR_NOT_FINITE, rc_world_raycast(w, o, dn, inf, ~0u, &hit, &found));
    CHECK_RC(RC_ERR_INVALID_ARGUMENT, rc_world_raycast(w, o, dn, 0, ~0u, &hit, &found));
    CHECK_RC(RC_ERR_INVALID_ARGUMENT, rc_world_raycast(w, o, dn, -1, ~0u, &hit, &found));
    CHECK_RC(RC_ERR_NULL_ARGUMENT, rc_world_raycast(w, NULL, dn, 10, ~0u, &hit, &found));
    CHECK_RC(RC_ERR_NULL_ARGUMENT, rc_world_raycast(w, o, dn, 10, ~0u, NULL, &found));
    CHECK_RC(RC_ERR_NULL_ARGUMENT, rc_world_raycast(w, o, dn, 10, ~0u, &hit, NULL));
    CHECK_RC(RC_ERR_INVALID_HANDLE, rc_world_raycast(nullw, o, dn, 10, ~0u, &hit, &found));
    /* contact events: arguments */
    int32_t count = -1;
    CHECK_RC(RC_ERR_NULL_ARGUMENT, rc_world_get_contact_events(w, NULL, 0, NULL));
    CHECK_RC(RC_ERR_INVALID_ARGUMENT, rc_world_get_contact_events(w, NULL, -1, &count));
    CHECK_RC(RC_ERR_NULL_ARGUMENT, rc_world_get_contact_events(w, NULL, 4, &count));
    CHECK_OK(rc_world_get_contact_events(w, NULL, 0, &count));
    CHECK(count == 0); /* events are off by default */
    rc_world_def wd = rc_default_world_def();
    wd.contact_event_impulse = nan;
    rc_world_id w2;
    CHECK_RC(RC_ERR_NOT_FINITE, rc_world_create(&wd, &w2));
    wd.contact_event_impulse = -1;
    CHECK_RC(RC_ERR_INVALID_ARGUMENT, rc_world_create(&wd, &w2));
    /* an older world def (without the fields appended in 0.2) takes their defaults */
    wd = rc_default_world_def();
    wd.struct_size = (uint32_t)offsetof(rc_world_def, character_collide_mask);
    wd.character_collide_mask = 0;
    CHECK_OK(rc_world_create(&wd, &w2));
    CHECK_OK(rc_world_destroy(w2));

    /* the world is still steppable and the character stands */
    CHECK_OK(rc_character_activate(c, 0));
    for (int i = 0; i < 60; ++i) CHECK_OK(rc_world_step(w, 1.0f / 60.0f, NULL));
    CHECK(scene_state(c).phase != RC_PHASE_FALLEN);
    int32_t shapes = -1;
    CHECK_OK(rc_world_get_shape_count(w, &shapes));
    CHECK(shapes == 2);
    CHECK_OK(rc_world_destroy(w));
#undef MESH
}

static void test_capacity(void)
{
    rc_world_id w = hole_world(0);
    rc_shape_def d = rc_default_shape_def();
    d.half_extents[0] = d.half_extents[1] = d.half_extents[2] = 0.1f;
    rc_shape_id first = {0, 0}, s;
    int32_t added = 0, r = RC_OK;
    for (int i = 0; i < RC_MAX_SHAPES + 1; ++i) {
        d.position[0] = (float)(i % 128), d.position[2] = (float)(i / 128);
        r = rc_world_add_shape(w, &d, &s);
        if (r != RC_OK) break;
        if (i == 0) first = s;
        ++added;
    }
    CHECK_MSG(r == RC_ERR_CAPACITY && added == RC_MAX_SHAPES, "%d added, then %s", (int)added, rc_result_string(r));
    CHECK(s.index1 == 0);
    CHECK_OK(rc_world_remove_shape(w, first)); /* room for one again */
    CHECK_OK(rc_world_add_shape(w, &d, &s));
    CHECK_OK(rc_world_step(w, 1.0f / 60.0f, NULL));
    CHECK_OK(rc_world_destroy(w)); /* frees them all: the next world can add again */
    rc_world_id w2 = hole_world(0);
    CHECK_OK(rc_world_add_shape(w2, &d, &s));
    CHECK_OK(rc_world_destroy(w2));
}

static void test_remove_mid_simulation(void)
{
    rc_world_id w = hole_world(0);
    float heights[81];
    rc_shape_def d = top_at_zero(RC_SHAPE_MESH, heights);
    rc_shape_id s;
    CHECK_OK(rc_world_add_shape(w, &d, &s));
    rc_character_id c = scene_character(w, 0, 0, 0);
    CHECK_OK(rc_character_activate(c, 1));
    scene_run(w, 1.0f);
    float lo, pelvis;
    lowest_body(c, &lo, &pelvis);
    CHECK(lo > -0.1f);
    CHECK_OK(rc_world_remove_shape(w, s)); /* the ragdoll lies on it */
    for (int i = 0; i < 60; ++i) CHECK_OK(rc_world_step(w, 1.0f / 60.0f, NULL));
    float lo2, pelvis2;
    lowest_body(c, &lo2, &pelvis2);
    CHECK_MSG(pelvis2 < pelvis - 2.0f, "pelvis %g -> %g after the floor went", (double)pelvis, (double)pelvis2);
    CHECK_OK(rc_world_destroy(w));
}

/* A log callback that adds a shape to the world that logged (the callback runs after the step). */
typedef struct adder { rc_world_id w; int32_t rc; int calls; } adder;
static void adding_log(int32_t level, const char* message, void* user)
{
    (void)level, (void)message;
    adder* a = user;
    if (a->calls++) return;
    rc_shape_def d = rc_default_shape_def();
    d.position[1] = -3;
    rc_shape_id s;
    a->rc = rc_world_add_shape(a->w, &d, &s);
}

static void test_add_from_log_callback(void)
{
    rc_world_def wd = rc_default_world_def();
    wd.max_substeps = 2; /* a long dt is capped: a warning from inside the step */
    adder a = {{0, 0}, -100, 0};
    CHECK_OK(rc_world_create(&wd, &a.w));
    CHECK_OK(rc_set_log_callback(adding_log, &a, RC_LOG_WARNING));
    CHECK_OK(rc_world_step(a.w, 1.0f, NULL));
    CHECK_OK(rc_set_log_callback(NULL, NULL, RC_LOG_WARNING));
    CHECK_MSG(a.calls >= 1 && a.rc == RC_OK, "calls %d, add returned %s", a.calls, rc_result_string(a.rc));
    int32_t n = 0;
    CHECK_OK(rc_world_get_shape_count(a.w, &n));
    CHECK(n == 1);
    CHECK_OK(rc_world_step(a.w, 1.0f / 60.0f, NULL));
    CHECK_OK(rc_world_destroy(a.w));
}

static void test_contact_events(void)
{
    rc_world_id w = hole_world(5.0f);
    float heights[81];
    rc_shape_def d = top_at_zero(RC_SHAPE_BOX, heights);
    rc_shape_id s;
    CHECK_OK(rc_world_add_shape(w, &d, &s));
    rc_character_def cd = rc_default_character_def();
    cd.position[1] = 1.0f; /* dropped from 1 m */
    rc_character_id c;
    CHECK_OK(rc_character_create(w, &cd, &c));
    CHECK_OK(rc_character_activate(c, 1));
    int frames_with_events = 0;
    float strongest = 0;
    int32_t max_count = 0;
    for (int frame = 0; frame < 120; ++frame) {
        CHECK_OK(rc_world_step(w, 1.0f / 60.0f, NULL));
        rc_contact_event ev[64];
        int32_t count = -1;
        CHECK_OK(rc_world_get_contact_events(w, NULL, 0, &count));
        int32_t got = -1;
        CHECK_OK(rc_world_get_contact_events(w, ev, 64, &got));
        CHECK(got == count);
        if (got > 1) {
            int32_t small = -1;
            CHECK_RC(RC_ERR_BUFFER_TOO_SMALL, rc_world_get_contact_events(w, ev, 1, &small));
            CHECK(small == got);
        }
        if (got > 0) ++frames_with_events;
        if (got > max_count) max_count = got;
        for (int i = 0; i < got && i < 64; ++i) {
            CHECK(ev[i].character.index1 == c.index1 && ev[i].character.generation == c.generation);
            CHECK(ev[i].body >= 0 && ev[i].body < RC_BODY_COUNT);
            CHECK(ev[i].other_shape.index1 == s.index1 && ev[i].other_shape.generation == s.generation);
            CHECK(ev[i].other_character.index1 == 0 && ev[i].other_body == -1);
            CHECK(ev[i].impulse > 5.0f);
            CHECK(ev[i].normal[1] > 0.5f); /* the box pushes the body up */
            CHECK(fabsf(ev[i].position[1]) < 0.1f);
            strongest = fmaxf(strongest, ev[i].impulse);
        }
    }
    printf("contact events: %d frames had some (at most %d in a step), strongest %.1f N*s\n", frames_with_events,
           (int)max_count, (double)strongest);
    CHECK(frames_with_events > 0);
    CHECK(strongest > 5.0f && strongest < 500.0f);
    CHECK_OK(rc_world_destroy(w));

    /* two characters: one falls onto the other */
    rc_world_def wd = rc_default_world_def();
    wd.contact_event_impulse = 2.0f;
    CHECK_OK(rc_world_create(&wd, &w));
    rc_character_id a = scene_character(w, 0, 0, 0);
    rc_character_id b = scene_character(w, 0, 0.75f, 3.14159265f);
    float f[3] = {0, 0, 1200.0f};
    CHECK_OK(rc_character_apply_force(a, RC_BODY_CHEST, f, NULL, RC_SPACE_WORLD, 0.1f));
    int between = 0;
    for (int frame = 0; frame < 120; ++frame) {
        CHECK_OK(rc_world_step(w, 1.0f / 60.0f, NULL));
        rc_contact_event ev[256];
        int32_t got = 0;
        CHECK_OK(rc_world_get_contact_events(w, ev, 256, &got));
        for (int i = 0; i < got; ++i)
            if (ev[i].other_character.index1 != 0) {
                ++between;
                CHECK(ev[i].other_body >= 0 && ev[i].other_shape.index1 == 0);
                CHECK((ev[i].character.index1 == a.index1 && ev[i].other_character.index1 == b.index1) ||
                      (ev[i].character.index1 == b.index1 && ev[i].other_character.index1 == a.index1));
            }
    }
    printf("character-to-character contact events: %d\n", between);
    CHECK(between > 0);
    CHECK_OK(rc_world_destroy(w));
}

int main(void)
{
    test_each_shape_holds_a_ragdoll();
    test_raycasts();
    test_moving_shape_starts_a_reaction();
    test_layers_stop_collisions();
    test_bad_input();
    test_capacity();
    test_remove_mid_simulation();
    test_add_from_log_callback();
    test_contact_events();
    return test_finish("test_geometry");
}
