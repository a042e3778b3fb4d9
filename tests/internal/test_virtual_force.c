/* rc_character_virtual_force and rc_character_torque_pair (the torque-only mode's helpers) are
 * internal: applied to a floating character (no gravity, no ground, drives off) they leave its
 * linear and angular momentum where they were, while they do move its bodies; and a virtual
 * force at the head with a foot held still pushes the head along the force, as a force there
 * would. Linked with the library's objects (the functions are hidden). */
#include <math.h>
#include <ode/ode.h>
#include <string.h>

#include "character/character.h"
#include "test_util.h"
#include "world/world.h"

static void momentum(const rc_character* c, double lin[3], double ang[3])
{
    memset(lin, 0, 3 * sizeof *lin);
    memset(ang, 0, 3 * sizeof *ang);
    for (int b = 0; b < RC_BODY_COUNT; ++b) {
        dBodyID body = c->body[b];
        dMass m;
        dBodyGetMass(body, &m);
        const dReal* p = dBodyGetPosition(body);
        const dReal* v = dBodyGetLinearVel(body);
        const dReal* w = dBodyGetAngularVel(body);
        const dReal* R = dBodyGetRotation(body);
        /* world inertia: R I R^T, times w */
        double Iw[3] = {0, 0, 0}, lw[3];
        for (int i = 0; i < 3; ++i) lw[i] = R[0 * 4 + i] * w[0] + R[1 * 4 + i] * w[1] + R[2 * 4 + i] * w[2]; /* R^T w */
        double li[3];
        for (int i = 0; i < 3; ++i) li[i] = m.I[i * 4 + 0] * lw[0] + m.I[i * 4 + 1] * lw[1] + m.I[i * 4 + 2] * lw[2];
        for (int i = 0; i < 3; ++i) Iw[i] = R[i * 4 + 0] * li[0] + R[i * 4 + 1] * li[1] + R[i * 4 + 2] * li[2];
        for (int k = 0; k < 3; ++k) lin[k] += m.mass * v[k];
        ang[0] += Iw[0] + m.mass * (p[1] * v[2] - p[2] * v[1]);
        ang[1] += Iw[1] + m.mass * (p[2] * v[0] - p[0] * v[2]);
        ang[2] += Iw[2] + m.mass * (p[0] * v[1] - p[1] * v[0]);
    }
}

static rc_character* floating(rc_world_id* wid, rc_character_id* cid)
{
    rc_world_def wd = rc_default_world_def();
    wd.gravity[1] = 0.0f;
    wd.ground_enabled = 0;
    CHECK_OK(rc_world_create(&wd, wid));
    rc_character_def cd = rc_default_character_def();
    cd.position[1] = 1.0f;
    CHECK_OK(rc_character_create(*wid, &cd, cid));
    CHECK_OK(rc_character_activate(*cid, 1)); /* limp: the drives are nearly off */
    rc_character* c = rc_character_lookup(*cid);
    CHECK(c != NULL);
    for (int b = 0; b < RC_BODY_COUNT; ++b) {
        dBodySetLinearVel(c->body[b], 0, 0, 0);
        dBodySetAngularVel(c->body[b], 0, 0, 0);
    }
    rc_character_release_drives(c);
    return c;
}

int main(void)
{
    rc_world_id wid;
    rc_character_id cid;
    rc_character* c = floating(&wid, &cid);
    float head0[3];
    rc_body_pos(c, RC_BODY_HEAD, head0);
    double lin0[3], ang0[3];
    momentum(c, lin0, ang0);
    /* 200 substeps of a 40 N virtual force at the head toward +X down to the left foot, a
     * 30 N virtual force at the right foot toward +Z against the pelvis, and a 20 N*m yaw pair
     * between the pelvis and the left foot */
    for (int s = 0; s < 200; ++s) {
        float head[3], foot[3];
        rc_body_pos(c, RC_BODY_HEAD, head);
        rc_body_pos(c, RC_BODY_R_FOOT, foot);
        const float fh[3] = {40.0f, 0.0f, 0.0f}, ff[3] = {0.0f, 0.0f, 30.0f}, ty[3] = {0.0f, 20.0f, 0.0f};
        rc_character_virtual_force(c, RC_BODY_HEAD, RC_BODY_L_FOOT, head, fh);
        rc_character_virtual_force(c, RC_BODY_R_FOOT, RC_BODY_PELVIS, foot, ff);
        rc_character_torque_pair(c, RC_BODY_PELVIS, RC_BODY_L_FOOT, ty);
        dWorldQuickStep(c->ode_world, 1.0 / 480.0);
    }
    double lin[3], ang[3];
    momentum(c, lin, ang);
    for (int k = 0; k < 3; ++k) {
        CHECK_NEAR(lin[k], lin0[k], 1e-3);  /* N*s: a real 40 N for 200/480 s would be 16.7 */
        /* N*m*s: a real 20 N*m yaw would give 8.3; the solver's joint error correction moves it
         * by about 0.02 over the bending this makes */
        CHECK_NEAR(ang[k], ang0[k], 0.05);
    }
    float head1[3];
    rc_body_pos(c, RC_BODY_HEAD, head1);
    float moved = sqrtf((head1[0] - head0[0]) * (head1[0] - head0[0]) + (head1[2] - head0[2]) * (head1[2] - head0[2]));
    CHECK(moved > 0.01f); /* the torques did act: the body bent */
    rc_world_destroy(wid);

    /* a foot held in place (kinematic, as a foot on the ground would be): the head goes the way
     * the virtual force points, and the held foot takes the reaction */
    c = floating(&wid, &cid);
    dBodySetKinematic(c->body[RC_BODY_L_FOOT]);
    rc_body_pos(c, RC_BODY_HEAD, head0);
    for (int s = 0; s < 120; ++s) {
        float head[3];
        rc_body_pos(c, RC_BODY_HEAD, head);
        const float fh[3] = {0.0f, 0.0f, 20.0f};
        rc_character_virtual_force(c, RC_BODY_HEAD, RC_BODY_L_FOOT, head, fh);
        dWorldQuickStep(c->ode_world, 1.0 / 480.0);
    }
    rc_body_pos(c, RC_BODY_HEAD, head1);
    CHECK(head1[2] - head0[2] > 0.01f);                  /* along +Z */
    CHECK(fabsf(head1[0] - head0[0]) < 0.5f * (head1[2] - head0[2]));
    rc_world_destroy(wid);
    return test_finish("test_virtual_force");
}
