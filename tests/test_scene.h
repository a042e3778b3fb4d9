/* Small scene helpers shared by the C tests. */
#ifndef RC_TEST_SCENE_H
#define RC_TEST_SCENE_H

#include "math/pose_math.h"
#include "test_util.h"

static inline rc_world_id scene_world(int ground, float gravity_y)
{
    rc_world_def wd = rc_default_world_def();
    wd.ground_enabled = ground;
    wd.gravity[1] = gravity_y;
    rc_world_id w = {0, 0};
    if (rc_world_create(&wd, &w) != RC_OK) fprintf(stderr, "world: %s\n", rc_last_error());
    return w;
}

static inline rc_character_id scene_character(rc_world_id w, float x, float z, float heading)
{
    rc_character_def cd = rc_default_character_def();
    cd.position[0] = x;
    cd.position[2] = z;
    cd.heading = heading;
    rc_character_id c = {0, 0};
    if (rc_character_create(w, &cd, &c) != RC_OK) fprintf(stderr, "character: %s\n", rc_last_error());
    return c;
}

/* A character at the origin with its defaults but for the def the caller filled (get it from
 * rc_default_character_def), and its pose. */
static inline rc_character_id scene_character_def(rc_world_id w, const rc_character_def* cd, rc_pose* out_pose)
{
    rc_character_id c = {0, 0};
    CHECK_OK(rc_character_create(w, cd, &c));
    CHECK_OK(rc_character_get_pose(c, out_pose));
    return c;
}

static inline void scene_run(rc_world_id w, float seconds)
{
    int frames = (int)(seconds * 60.0f + 0.5f);
    for (int i = 0; i < frames; ++i) rc_world_step(w, 1.0f / 60.0f, NULL);
}

static inline rc_character_state_ext scene_state_ext(rc_character_id c)
{
    rc_character_state_ext x;
    memset(&x, 0, sizeof x);
    x.struct_size = (uint32_t)sizeof x;
    CHECK_OK(rc_character_get_state_ext(c, &x));
    return x;
}

static inline rc_character_state scene_state(rc_character_id c)
{
    rc_character_state st;
    memset(&st, 0, sizeof st);
    rc_character_get_state(c, &st);
    return st;
}

/* Angles of every joint of a pose, on the joint's own axes (see README: conventions). */
static inline void scene_joint_angles(const rc_pose* p, float out[RC_JOINT_COUNT][2])
{
    static const float X[3] = {1, 0, 0}, NX[3] = {-1, 0, 0}, Y[3] = {0, 1, 0}, Z[3] = {0, 0, 1}, NZ[3] = {0, 0, -1};
    const float* a1[RC_JOINT_COUNT] = {X, X, X, X, NX, X, NX, X, X, X, X, X, X};
    const float* a2[RC_JOINT_COUNT] = {NULL, NULL, Y, NZ, NULL, Z, NULL, NZ, NULL, NZ, Z, NULL, Z};
    for (int j = 0; j < RC_JOINT_COUNT; ++j) rc_joint_decompose(p->joint_rotations[j], a1[j], a2[j], &out[j][0], &out[j][1]);
}

static inline void scene_set_joint(rc_pose* p, int j, float t1, float t2)
{
    static const float X[3] = {1, 0, 0}, NX[3] = {-1, 0, 0}, Y[3] = {0, 1, 0}, Z[3] = {0, 0, 1}, NZ[3] = {0, 0, -1};
    const float* a1[RC_JOINT_COUNT] = {X, X, X, X, NX, X, NX, X, X, X, X, X, X};
    const float* a2[RC_JOINT_COUNT] = {NULL, NULL, Y, NZ, NULL, Z, NULL, NZ, NULL, NZ, Z, NULL, Z};
    rc_joint_compose(a1[j], a2[j], t1, t2, p->joint_rotations[j]);
}

#endif
