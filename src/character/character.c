#include "character/character.h"

#include <math.h>
#include <string.h>

#include "core/error.h"
#include "math/pose_math.h"
#include "world/world.h"

static void to_dq(const float q[4], dQuaternion out) /* ODE: w, x, y, z */
{
    out[0] = q[3], out[1] = q[0], out[2] = q[1], out[3] = q[2];
}

static void from_dq(const dReal* q, float out[4])
{
    out[0] = (float)q[1], out[1] = (float)q[2], out[2] = (float)q[3], out[3] = (float)q[0];
}

/* The joint whose child is `body` (-1 for the pelvis). */
static int32_t joint_above(const rc_character* c, int32_t body)
{
    for (int32_t j = 0; j < RC_JOINT_COUNT; ++j)
        if (c->desc.joints[j].child == body) return j;
    return -1;
}

/* One joint of the forward kinematics: the child's rotation from its parent's and the joint's
 * (normalised; a zero quaternion is the identity), and the offsets parent centre -> anchor and
 * anchor -> child centre in the world. (Shared by the whole-body and the one-chain versions, so
 * both give the same bits.) */
static inline void fk_joint(const rc_humanoid_desc* d, int32_t j, const float parent_rot[4], const float joint_rot[4],
                            float child_rot[4], float to_anchor[3], float to_child[3])
{
    const rc_joint_desc* jd = &d->joints[j];
    float q[4], r[3];
    memcpy(q, joint_rot, sizeof q);
    if (!rc_quat_normalize_checked(q)) q[0] = q[1] = q[2] = 0.0f, q[3] = 1.0f;
    rc_qmul(parent_rot, q, child_rot);
    glm_vec3_sub((float*)jd->anchor, (float*)d->bodies[jd->parent].center, r);
    rc_qrot(parent_rot, r, to_anchor);
    glm_vec3_sub((float*)d->bodies[jd->child].center, (float*)jd->anchor, r);
    rc_qrot(child_rot, r, to_child);
}

static inline void fk_place(const float parent_pos[3], const float to_anchor[3], const float to_child[3], float out[3])
{
    float a[3];
    glm_vec3_add((float*)parent_pos, (float*)to_anchor, a); /* anchor in the world */
    glm_vec3_add(a, (float*)to_child, out);
}

void rc_character_pose_to_bodies(const rc_character* c, const rc_pose* pose, rc_transform out[RC_BODY_COUNT])
{
    const rc_humanoid_desc* d = &c->desc;
    rc_character* m = (rc_character*)c; /* the cache of a pure function of the pose's rotations */
    int root_changed = !c->p2b.valid || memcmp(c->p2b.root_rotation, pose->root_rotation, sizeof c->p2b.root_rotation) != 0;
    /* (the same rotations throughout, the commonest case, takes one comparison) */
    if (root_changed || memcmp(c->p2b.joint_rotations, pose->joint_rotations, sizeof c->p2b.joint_rotations) != 0) {
        /* changed[b]: body b's rotation is not the cached one (each joint's outputs are a function
         * of its parent's rotation and its own, so the others are the same bits as worked out
         * again) */
        uint8_t changed[RC_BODY_COUNT];
        changed[0] = (uint8_t)root_changed;
        if (root_changed) {
            memcpy(m->p2b.rotation[0], pose->root_rotation, sizeof m->p2b.rotation[0]);
            rc_quat_normalize_checked(m->p2b.rotation[0]);
            memcpy(m->p2b.root_rotation, pose->root_rotation, sizeof m->p2b.root_rotation);
        }
        for (int j = 0; j < RC_JOINT_COUNT; ++j) {
            const rc_joint_desc* jd = &d->joints[j];
            /* (an empty cache has changed[0] set, and every joint descends from the pelvis) */
            int redo = changed[jd->parent] ||
                       memcmp(c->p2b.joint_rotations[j], pose->joint_rotations[j], sizeof c->p2b.joint_rotations[j]) != 0;
            changed[jd->child] = (uint8_t)redo;
            if (!redo) continue;
            fk_joint(d, j, m->p2b.rotation[jd->parent], pose->joint_rotations[j], m->p2b.rotation[jd->child],
                     m->p2b.to_anchor[j], m->p2b.to_child[j]);
            memcpy(m->p2b.joint_rotations[j], pose->joint_rotations[j], sizeof m->p2b.joint_rotations[j]);
        }
        m->p2b.valid = 1;
        m->p2b.placed = 0;
    }
    for (int b = 0; b < RC_BODY_COUNT; ++b) memcpy(out[b].rotation, c->p2b.rotation[b], sizeof out[b].rotation);
    /* the same pose as last time (the animation, its grounded form and the goal are often one) */
    if (c->p2b.placed && memcmp(c->p2b.root_position, pose->root_position, sizeof c->p2b.root_position) == 0) {
        for (int b = 0; b < RC_BODY_COUNT; ++b) memcpy(out[b].position, c->p2b.position[b], sizeof out[b].position);
        return;
    }
    memcpy(out[0].position, pose->root_position, sizeof out[0].position);
    for (int j = 0; j < RC_JOINT_COUNT; ++j) {
        const rc_joint_desc* jd = &d->joints[j];
        fk_place(out[jd->parent].position, c->p2b.to_anchor[j], c->p2b.to_child[j], out[jd->child].position);
    }
    memcpy(m->p2b.root_position, pose->root_position, sizeof m->p2b.root_position);
    for (int b = 0; b < RC_BODY_COUNT; ++b) memcpy(m->p2b.position[b], out[b].position, sizeof m->p2b.position[b]);
    m->p2b.placed = 1;
}

void rc_character_pose_to_chain(const rc_character* c, const rc_pose* pose, int32_t body, rc_transform out[RC_BODY_COUNT])
{
    const rc_humanoid_desc* d = &c->desc;
    int32_t chain[RC_JOINT_COUNT], n = 0; /* the joints from the root down to body */
    for (int32_t j = joint_above(c, body); j >= 0 && n < RC_JOINT_COUNT; j = joint_above(c, d->joints[j].parent)) chain[n++] = j;
    memcpy(out[0].position, pose->root_position, sizeof out[0].position);
    memcpy(out[0].rotation, pose->root_rotation, sizeof out[0].rotation);
    rc_quat_normalize_checked(out[0].rotation);
    for (int32_t i = n - 1; i >= 0; --i) rc_character_pose_link(c, pose, chain[i], out);
}

void rc_character_pose_link(const rc_character* c, const rc_pose* pose, int32_t j, rc_transform out[RC_BODY_COUNT])
{
    const rc_humanoid_desc* d = &c->desc;
    const rc_joint_desc* jd = &d->joints[j];
    float to_anchor[3], to_child[3];
    fk_joint(d, j, out[jd->parent].rotation, pose->joint_rotations[j], out[jd->child].rotation, to_anchor, to_child);
    fk_place(out[jd->parent].position, to_anchor, to_child, out[jd->child].position);
}

float rc_character_sole_y(const rc_character* c, const rc_transform* t, int32_t foot)
{
    const float* e = c->desc.bodies[foot].half_extents;
    float lowest = 1e9f;
    for (int i = 0; i < 8; ++i) {
        float v[3] = {(i & 1) ? e[0] : -e[0], (i & 2) ? e[1] : -e[1], (i & 4) ? e[2] : -e[2]};
        rc_qrot(t->rotation, v, v);
        float y = t->position[1] + v[1];
        if (y < lowest) lowest = y; /* (not fminf: a call into libm, and the values are finite) */
    }
    return lowest;
}

void rc_character_mark_overlaps(rc_character* c)
{
    memset(c->start_overlap, 0, sizeof c->start_overlap);
    for (int i = 0; i < RC_BODY_COUNT; ++i) {
        for (int k = i + 1; k < RC_BODY_COUNT; ++k) {
            if (c->no_collide[i] >> k & 1u) continue;
            if (rc_legs_pair(i, k)) continue;
            dContactGeom cg;
            if (dCollide(c->geom[i], c->geom[k], 1, &cg, sizeof cg) > 0) {
                c->start_overlap[i] |= 1u << k;
                c->start_overlap[k] |= 1u << i;
            }
        }
    }
}

void rc_character_read_bodies(const rc_character* c, rc_transform out[RC_BODY_COUNT])
{
    for (int i = 0; i < RC_BODY_COUNT; ++i) {
        const dReal* p = dBodyGetPosition(c->body[i]);
        out[i].position[0] = (float)p[0], out[i].position[1] = (float)p[1], out[i].position[2] = (float)p[2];
        from_dq(dBodyGetQuaternion(c->body[i]), out[i].rotation);
    }
}

void rc_character_joint_angles(const rc_character* c, int32_t j, float angle[2], float rate[2])
{
    const rc_joint_desc* jd = &c->desc.joints[j];
    float qp[4], qc[4], inv[4], rel[4];
    from_dq(dBodyGetQuaternion(c->body[jd->parent]), qp);
    from_dq(dBodyGetQuaternion(c->body[jd->child]), qc);
    rc_qconj(qp, inv);
    rc_qmul(inv, qc, rel);
    rc_joint_decompose(rel, jd->axis1, jd->dof == 2 ? jd->axis2 : NULL, &angle[0], &angle[1]);
    if (rate) {
        const dReal* wp = dBodyGetAngularVel(c->body[jd->parent]);
        const dReal* wc = dBodyGetAngularVel(c->body[jd->child]);
        float w[3] = {(float)(wc[0] - wp[0]), (float)(wc[1] - wp[1]), (float)(wc[2] - wp[2])};
        float a1[3], a2[3];
        rc_qrot(qp, jd->axis1, a1);
        rate[0] = glm_vec3_dot(w, a1);
        if (jd->dof == 2) {
            rc_qrot(qc, jd->axis2, a2);
            rate[1] = glm_vec3_dot(w, a2);
        } else {
            rate[1] = 0.0f;
        }
    }
}

void rc_character_bodies_to_pose(const rc_character* c, rc_pose* out)
{
    const dReal* p = dBodyGetPosition(c->body[0]);
    out->root_position[0] = (float)p[0], out->root_position[1] = (float)p[1], out->root_position[2] = (float)p[2];
    from_dq(dBodyGetQuaternion(c->body[0]), out->root_rotation);
    for (int j = 0; j < RC_JOINT_COUNT; ++j) {
        const rc_joint_desc* jd = &c->desc.joints[j];
        float a[2];
        rc_character_joint_angles(c, j, a, NULL);
        rc_joint_compose(jd->axis1, jd->dof == 2 ? jd->axis2 : NULL, a[0], a[1], out->joint_rotations[j]);
    }
    out->foot_contact[0] = (c->ground_contacts >> RC_BODY_L_FOOT) & 1u;
    out->foot_contact[1] = (c->ground_contacts >> RC_BODY_R_FOOT) & 1u;
}

void rc_character_clamp_to_limits(const rc_character* c, int32_t j, float a[2])
{
    const rc_joint_desc* jd = &c->desc.joints[j];
    for (int k = 0; k < jd->dof; ++k) a[k] = glm_clamp(a[k], jd->lo[k], jd->hi[k]);
    if (jd->dof == 1) a[1] = 0.0f;
}

void rc_character_pose_angles(const rc_character* c, const rc_pose* pose, float out[RC_JOINT_COUNT][2])
{
    for (int j = 0; j < RC_JOINT_COUNT; ++j) {
        const rc_joint_desc* jd = &c->desc.joints[j];
        rc_joint_decompose(pose->joint_rotations[j], jd->axis1, jd->dof == 2 ? jd->axis2 : NULL, &out[j][0],
                           &out[j][1]);
        rc_character_clamp_to_limits(c, j, out[j]);
    }
}

void rc_character_angles_to_rotations(const rc_character* c, const float a[RC_JOINT_COUNT][2], float out[RC_JOINT_COUNT][4])
{
    for (int j = 0; j < RC_JOINT_COUNT; ++j) {
        const rc_joint_desc* jd = &c->desc.joints[j];
        rc_joint_compose(jd->axis1, jd->dof == 2 ? jd->axis2 : NULL, a[j][0], a[j][1], out[j]);
    }
}

void rc_character_place(rc_character* c, const rc_transform t[RC_BODY_COUNT], const float (*lin)[3],
                        const float (*ang)[3])
{
    for (int i = 0; i < RC_BODY_COUNT; ++i) {
        if (!c->dynamic && ((c->sim_bodies >> i) & 1u)) continue; /* simulated by an upper-body hit */
        dQuaternion q;
        to_dq(t[i].rotation, q);
        dBodySetPosition(c->body[i], t[i].position[0], t[i].position[1], t[i].position[2]);
        dBodySetQuaternion(c->body[i], q);
        if (lin) dBodySetLinearVel(c->body[i], lin[i][0], lin[i][1], lin[i][2]);
        else dBodySetLinearVel(c->body[i], 0, 0, 0);
        if (ang) dBodySetAngularVel(c->body[i], ang[i][0], ang[i][1], ang[i][2]);
        else dBodySetAngularVel(c->body[i], 0, 0, 0);
        dBodySetForce(c->body[i], 0, 0, 0);
        dBodySetTorque(c->body[i], 0, 0, 0);
    }
}

void rc_character_set_body_dynamic(rc_character* c, int32_t body, int dynamic)
{
    if (dynamic) {
        dMass m;
        dBodySetDynamic(c->body[body]);
        /* dBodySetDynamic restores the mass ODE kept; set it again to be explicit. */
        dBodyGetMass(c->body[body], &m);
        dBodySetMass(c->body[body], &m);
    } else {
        dBodySetKinematic(c->body[body]);
    }
}

void rc_character_set_dynamic(rc_character* c, int dynamic)
{
    for (int i = 0; i < RC_BODY_COUNT; ++i) rc_character_set_body_dynamic(c, i, dynamic);
    c->dynamic = dynamic;
    c->sim_bodies = 0u;
}

/* eq. 2, tau = kp (theta_d - theta) - kv dtheta, on every axis, realised by the joint's angular
 * motor inside ODE's solver instead of as an explicit torque: a motor row with target velocity
 * vel and constraint force mixing 1/D produces the torque D (vel - dtheta_new). With
 * D = kv + h kp and vel = kp (theta_d - theta) / D that is eq. 2 with the damping (and the
 * stiffness's velocity term) integrated implicitly, so stiff gains stay stable on light bodies
 * (an explicit torque diverges once kv h / I > 2: the pelvis alone has I ~ 0.1 kg m^2). The
 * torque stays capped at max_torque (the motor's FMax). */
/* Joint j's drive gains this substep (the phase's gain scale applied) and its implicit gain
 * D = kv + dt kp. */
static float drive_gains(const rc_character* c, int32_t j, float dt, float* kp, float* kv)
{
    float g = fmaxf(c->gain_scale, c->gain_floor[j]);
    *kp = c->kp[j] * g, *kv = c->kv[j] * g * c->kv_mult[j];
    return *kv + dt * *kp;
}

static const int k_vel_param[2] = {dParamVel, dParamVel2};

void rc_character_apply_pd(rc_character* c, float dt)
{
    static const int fmax_param[2] = {dParamFMax, dParamFMax2};
    static const int cfm_param[2] = {dParamCFM, dParamCFM2};
    for (int j = 0; j < RC_JOINT_COUNT; ++j) {
        const rc_joint_desc* jd = &c->desc.joints[j];
        float a[2], r[2];
        rc_character_joint_angles(c, j, a, r);
        float kp, kv, cap = c->max_torque[j];
        float d = drive_gains(c, j, dt, &kp, &kv);
        for (int k = 0; k < jd->dof; ++k) {
            if (!(d > 1e-6f)) {
                dJointSetAMotorParam(c->motor[j], fmax_param[k], 0);
                continue;
            }
            dJointSetAMotorParam(c->motor[j], k_vel_param[k], (kp * (c->hold[j][k] - a[k]) + kv * c->hold_rate[j][k]) / d);
            dJointSetAMotorParam(c->motor[j], fmax_param[k], cap);
            dJointSetAMotorParam(c->motor[j], cfm_param[k], 1.0f / d);
        }
    }
}

void rc_character_drive_add_torque(rc_character* c, int32_t j, const float torque[3], float dt)
{
    const rc_joint_desc* jd = &c->desc.joints[j];
    dJointID m = c->motor[j];
    dVector3 a0, a1;
    dJointGetAMotorAxis(m, 0, a0);
    float u0[3] = {(float)a0[0], (float)a0[1], (float)a0[2]}, u1[3] = {0.0f, 0.0f, 0.0f};
    if (jd->dof == 2) {
        dJointGetAMotorAxis(m, 1, a1);
        u1[0] = (float)a1[0], u1[1] = (float)a1[1], u1[2] = (float)a1[2];
    }
    float t[3] = {torque[0], torque[1], torque[2]}, kp, kv;
    float d = drive_gains(c, j, dt, &kp, &kv);
    /* the torques about the axes that come nearest to t (least squares; the rest of t lies along
     * what the joint holds rigidly) */
    float b0 = glm_vec3_dot(u0, t), b1 = glm_vec3_dot(u1, t), a00 = glm_vec3_dot(u0, u0);
    float a01 = glm_vec3_dot(u0, u1), a11 = glm_vec3_dot(u1, u1);
    float tau[2] = {0.0f, 0.0f};
    if (jd->dof == 2) {
        float det = a00 * a11 - a01 * a01;
        if (fabsf(det) < 1e-6f) return;
        tau[0] = (b0 * a11 - b1 * a01) / det, tau[1] = (b1 * a00 - b0 * a01) / det;
    } else {
        if (a00 < 1e-6f) return;
        tau[0] = b0 / a00;
    }
    if (!(d > 1e-6f)) return;
    for (int k = 0; k < jd->dof; ++k)
        dJointSetAMotorParam(m, k_vel_param[k], dJointGetAMotorParam(m, k_vel_param[k]) + tau[k] / d);
}

void rc_character_release_drives(rc_character* c)
{
    for (int j = 0; j < RC_JOINT_COUNT; ++j) {
        dJointSetAMotorParam(c->motor[j], dParamFMax, 0);
        dJointSetAMotorParam(c->motor[j], dParamFMax2, 0);
    }
}

void rc_character_com(const rc_character* c, float com[3], float vel[3])
{
    double m = 0, p[3] = {0, 0, 0}, v[3] = {0, 0, 0};
    for (int i = 0; i < RC_BODY_COUNT; ++i) {
        double mi = c->desc.bodies[i].mass;
        const dReal* x = dBodyGetPosition(c->body[i]);
        const dReal* u = dBodyGetLinearVel(c->body[i]);
        for (int k = 0; k < 3; ++k) p[k] += mi * x[k], v[k] += mi * u[k];
        m += mi;
    }
    for (int k = 0; k < 3; ++k) {
        if (com) com[k] = (float)(p[k] / m);
        if (vel) vel[k] = (float)(v[k] / m);
    }
}

float rc_character_tilt(const rc_character* c)
{
    const dReal* a = dBodyGetPosition(c->body[RC_BODY_PELVIS]);
    const dReal* b = dBodyGetPosition(c->body[RC_BODY_HEAD]);
    double d[3] = {b[0] - a[0], b[1] - a[1], b[2] - a[2]};
    double n = sqrt(d[0] * d[0] + d[1] * d[1] + d[2] * d[2]);
    if (!(n > 1e-9)) return 0.0f;
    double cosv = d[1] / n;
    if (cosv > 1) cosv = 1;
    if (cosv < -1) cosv = -1;
    return (float)acos(cosv);
}

float rc_character_heading(const rc_character* c)
{
    float q[4];
    from_dq(dBodyGetQuaternion(c->body[RC_BODY_PELVIS]), q);
    return rc_heading_of(q);
}

int rc_character_is_finite(const rc_character* c)
{
    for (int i = 0; i < RC_BODY_COUNT; ++i) {
        const dReal* p = dBodyGetPosition(c->body[i]);
        const dReal* q = dBodyGetQuaternion(c->body[i]);
        const dReal* v = dBodyGetLinearVel(c->body[i]);
        const dReal* w = dBodyGetAngularVel(c->body[i]);
        for (int k = 0; k < 3; ++k)
            if (!isfinite(p[k]) || !isfinite(v[k]) || !isfinite(w[k]) || fabs(p[k]) > 1e6 || fabs(v[k]) > 1e4 ||
                fabs(w[k]) > 1e4)
                return 0;
        for (int k = 0; k < 4; ++k)
            if (!isfinite(q[k])) return 0;
    }
    return 1;
}

void rc_character_push_event(rc_character* c, int32_t type, int32_t value, const float pos[3])
{
    int32_t slot;
    if (c->event_count == RC_EVENT_QUEUE) { /* drop the oldest */
        c->event_head = (c->event_head + 1) % RC_EVENT_QUEUE;
        c->event_count -= 1;
    }
    slot = (c->event_head + c->event_count) % RC_EVENT_QUEUE;
    rc_event* e = &c->events[slot];
    memset(e, 0, sizeof *e);
    e->type = type;
    e->value = value;
    e->time = c->world->time;
    if (pos) memcpy(e->position, pos, sizeof e->position);
    c->event_count += 1;
}

/* Gains are given for the reference 70 kg, 1.75 m character: torques scale with mass times
 * length (gravity moments), and rotational stiffness with inertia ~ mass * length^2. */
void rc_character_recompute_gains(rc_character* c)
{
    float ms = c->def.mass / 70.0f, ls = c->def.height / 1.75f;
    for (int j = 0; j < RC_JOINT_COUNT; ++j) {
        c->kp[j] = c->params.kp[j] * ms * ls * ls;
        c->kv[j] = c->params.kv[j] * ms * ls * ls;
        c->max_torque[j] = c->params.max_torque[j] * ms * ls;
    }
}

static void make_geom(rc_character* c, int i, dSpaceID space)
{
    const rc_body_desc* b = &c->desc.bodies[i];
    dMass m;
    if (b->shape == RC_SHAPE_CAPSULE) {
        float r = b->half_extents[0];
        float len = 2.0f * b->half_extents[1] - 2.0f * r;
        if (len < 0.01f * r) len = 0.01f * r;
        c->geom[i] = dCreateCapsule(space, r, len);
        dMassSetCapsuleTotal(&m, b->mass, 2, r, len);
    } else {
        c->geom[i] = dCreateBox(space, 2 * b->half_extents[0], 2 * b->half_extents[1], 2 * b->half_extents[2]);
        dMassSetBoxTotal(&m, b->mass, 2 * b->half_extents[0], 2 * b->half_extents[1], 2 * b->half_extents[2]);
    }
    dBodySetMass(c->body[i], &m);
    dGeomSetBody(c->geom[i], c->body[i]);
    if (b->shape == RC_SHAPE_CAPSULE) { /* ODE capsules lie along local Z; ours along Y */
        dMatrix3 R;
        dRFromAxisAndAngle(R, 1, 0, 0, -M_PI / 2);
        dGeomSetOffsetRotation(c->geom[i], R);
    }
    c->tag[i].owner = c;
    c->tag[i].body = i;
    dGeomSetData(c->geom[i], &c->tag[i]);
}

static const int32_t k_leg_body[6] = {RC_BODY_L_THIGH, RC_BODY_L_SHIN, RC_BODY_L_FOOT,
                                      RC_BODY_R_THIGH, RC_BODY_R_SHIN, RC_BODY_R_FOOT};

static void size_probe(rc_character* c, int k, float grow)
{
    const rc_body_desc* b = &c->desc.bodies[k_leg_body[k]];
    if (b->shape == RC_SHAPE_CAPSULE) {
        float r = b->half_extents[0];
        float len = fmaxf(2.0f * b->half_extents[1] - 2.0f * r, 0.01f * r);
        dGeomCapsuleSetParams(c->leg_probe[k], r + grow, len);
    } else {
        dGeomBoxSetLengths(c->leg_probe[k], 2 * b->half_extents[0] + 2 * grow, 2 * b->half_extents[1] + 2 * grow,
                           2 * b->half_extents[2] + 2 * grow);
    }
}

void rc_character_leg_overlap(rc_character* c, const rc_transform t[RC_BODY_COUNT], float margin, rc_leg_overlap* out)
{
    static const float to_y[4] = {-0.70710678f, 0.0f, 0.0f, 0.70710678f}; /* ODE capsules lie along Z */
    for (int k = 0; k < 6; ++k) {
        const rc_transform* b = &t[k_leg_body[k]];
        float q[4];
        if (c->desc.bodies[k_leg_body[k]].shape == RC_SHAPE_CAPSULE) rc_qmul(b->rotation, to_y, q);
        else memcpy(q, b->rotation, sizeof q);
        dQuaternion dq;
        to_dq(q, dq);
        size_probe(c, k, 0.5f * margin);
        dGeomSetPosition(c->leg_probe[k], b->position[0], b->position[1], b->position[2]);
        dGeomSetQuaternion(c->leg_probe[k], dq);
    }
    memset(out, 0, sizeof *out);
    out->left_body = out->right_body = -1;
    for (int l = 0; l < 3; ++l) {
        for (int r = 3; r < 6; ++r) {
            dContactGeom cg[4];
            int n = dCollide(c->leg_probe[l], c->leg_probe[r], 4, cg, sizeof cg[0]);
            for (int i = 0; i < n; ++i) {
                if (cg[i].depth <= out->depth) continue;
                out->depth = (float)cg[i].depth;
                for (int k = 0; k < 3; ++k) out->point[k] = (float)cg[i].pos[k], out->normal[k] = (float)cg[i].normal[k];
                out->left_body = k_leg_body[l];
                out->right_body = k_leg_body[r];
            }
        }
    }
}

/* ODE measures joint angles in its own sign; our PD computes angles from the bodies, but the
 * stops are ODE's. Probe the sign once: turn the child a little about the axis and read ODE. */
static float ode_angle_sign(rc_character* c, int j, int axis)
{
    const rc_joint_desc* jd = &c->desc.joints[j];
    dBodyID child = c->body[jd->child];
    dQuaternion q0;
    memcpy(q0, dBodyGetQuaternion(child), sizeof q0);
    float qa[4];
    rc_quat_axis_angle(axis == 0 ? jd->axis1 : jd->axis2, 0.1f, qa);
    dQuaternion q;
    to_dq(qa, q);
    dBodySetQuaternion(child, q);
    dReal a;
    if (jd->dof == 1) {
        a = dJointGetHingeAngle(c->joint[j]);
    } else {
        dReal a1, a2;
        dJointGetUniversalAngles(c->joint[j], &a1, &a2);
        a = axis == 0 ? a1 : a2;
    }
    dBodySetQuaternion(child, q0);
    return a >= 0 ? 1.0f : -1.0f;
}

static void set_stops(dJointID jt, int dof, int axis, float lo, float hi)
{
    if (dof == 1) {
        dJointSetHingeParam(jt, dParamLoStop, lo);
        dJointSetHingeParam(jt, dParamHiStop, hi);
        dJointSetHingeParam(jt, dParamStopERP, 0.8);
        dJointSetHingeParam(jt, dParamStopCFM, 1e-9);
    } else if (axis == 0) {
        dJointSetUniversalParam(jt, dParamLoStop, lo);
        dJointSetUniversalParam(jt, dParamHiStop, hi);
        dJointSetUniversalParam(jt, dParamStopERP, 0.8);
        dJointSetUniversalParam(jt, dParamStopCFM, 1e-9);
    } else {
        dJointSetUniversalParam(jt, dParamLoStop2, lo);
        dJointSetUniversalParam(jt, dParamHiStop2, hi);
        dJointSetUniversalParam(jt, dParamStopERP2, 0.8);
        dJointSetUniversalParam(jt, dParamStopCFM2, 1e-9);
    }
}

int32_t rc_character_build(rc_character* c, rc_world* w, const rc_character_def* def)
{
    c->world = w;
    c->def = *def;
    c->params = def->params;
    c->lod = 1;
    c->ran_last = 1;
    c->home_slot = rc_world_acquire_slot(w, &c->ode_world);
    if (c->home_slot < 0) return RC_ERR_OUT_OF_MEMORY;
    rc_proportions dims;
    rc_humanoid_resolve_proportions(def->height, &def->proportions, &dims);
    rc_humanoid_build(def->height, def->mass, &dims, &c->desc);
    rc_character_recompute_gains(c);

    /* Bodies in the bind pose at the origin; joints attach there (their zero angles). */
    for (int i = 0; i < RC_BODY_COUNT; ++i) {
        c->body[i] = dBodyCreate(c->ode_world);
        const float* p = c->desc.bodies[i].center;
        dBodySetPosition(c->body[i], p[0], p[1], p[2]);
        dBodySetData(c->body[i], &c->tag[i]);
        make_geom(c, i, w->space);
    }
    for (int k = 0; k < 6; ++k) {
        c->leg_probe[k] = c->desc.bodies[k_leg_body[k]].shape == RC_SHAPE_CAPSULE ? dCreateCapsule(0, 0.01, 0.01)
                                                                              : dCreateBox(0, 0.01, 0.01, 0.01);
        size_probe(c, k, 0.0f);
    }
    for (int j = 0; j < RC_JOINT_COUNT; ++j) {
        const rc_joint_desc* jd = &c->desc.joints[j];
        dJointID jt;
        if (jd->dof == 1) {
            jt = dJointCreateHinge(c->ode_world, 0);
            dJointAttach(jt, c->body[jd->parent], c->body[jd->child]);
            dJointSetHingeAnchor(jt, jd->anchor[0], jd->anchor[1], jd->anchor[2]);
            dJointSetHingeAxis(jt, jd->axis1[0], jd->axis1[1], jd->axis1[2]);
        } else {
            jt = dJointCreateUniversal(c->ode_world, 0);
            dJointAttach(jt, c->body[jd->parent], c->body[jd->child]);
            dJointSetUniversalAnchor(jt, jd->anchor[0], jd->anchor[1], jd->anchor[2]);
            dJointSetUniversalAxis1(jt, jd->axis1[0], jd->axis1[1], jd->axis1[2]);
            dJointSetUniversalAxis2(jt, jd->axis2[0], jd->axis2[1], jd->axis2[2]);
        }
        c->joint[j] = jt;
        /* The drive (eq. 2): an angular motor on the joint's axes, attached child first so that
         * its velocity is the child's rate relative to the parent, as our angles are. */
        dJointID m = dJointCreateAMotor(c->ode_world, 0);
        dJointAttach(m, c->body[jd->child], c->body[jd->parent]);
        dJointSetAMotorMode(m, dAMotorUser);
        dJointSetAMotorNumAxes(m, jd->dof);
        dJointSetAMotorAxis(m, 0, 2, jd->axis1[0], jd->axis1[1], jd->axis1[2]);
        if (jd->dof == 2) dJointSetAMotorAxis(m, 1, 1, jd->axis2[0], jd->axis2[1], jd->axis2[2]);
        dJointSetAMotorParam(m, dParamFMax, 0);
        dJointSetAMotorParam(m, dParamFMax2, 0);
        c->motor[j] = m;
        if (j == RC_JOINT_L_HIP || j == RC_JOINT_R_HIP) dJointSetFeedback(m, &c->hip_fb[j == RC_JOINT_R_HIP]);
        for (int k = 0; k < jd->dof; ++k) {
            float s = ode_angle_sign(c, j, k);
            if (s > 0) set_stops(jt, jd->dof, k, jd->lo[k], jd->hi[k]);
            else set_stops(jt, jd->dof, k, -jd->hi[k], -jd->lo[k]);
        }
    }

    /* Pairs that never collide: joined bodies, and bodies whose shapes already touch in the bind
     * pose (e.g. the upper arms against the abdomen): they would only fight the joints. */
    for (int i = 0; i < RC_BODY_COUNT; ++i) {
        c->no_collide[i] |= 1u << i;
        int p = c->desc.bodies[i].parent;
        if (p >= 0) {
            c->no_collide[i] |= 1u << p;
            c->no_collide[p] |= 1u << i;
        }
    }
    for (int i = 0; i < RC_BODY_COUNT; ++i) {
        for (int k = i + 1; k < RC_BODY_COUNT; ++k) {
            dContactGeom cg;
            if (!def->self_collision || dCollide(c->geom[i], c->geom[k], 1, &cg, sizeof cg) > 0) {
                c->no_collide[i] |= 1u << k;
                c->no_collide[k] |= 1u << i;
            }
        }
    }

    c->gain_scale = 1.0f;
    for (int j = 0; j < RC_JOINT_COUNT; ++j) c->kv_mult[j] = 1.0f;
    c->phase = RC_PHASE_KINEMATIC;
    rc_character_set_dynamic(c, 0);
    return RC_OK;
}

void rc_character_teardown(rc_character* c)
{
    for (int j = 0; j < RC_JOINT_COUNT; ++j) {
        if (c->joint[j]) dJointDestroy(c->joint[j]);
        if (c->motor[j]) dJointDestroy(c->motor[j]);
    }
    for (int i = 0; i < RC_BODY_COUNT; ++i) {
        if (c->geom[i]) dGeomDestroy(c->geom[i]);
        if (c->body[i]) dBodyDestroy(c->body[i]);
    }
    for (int k = 0; k < 6; ++k)
        if (c->leg_probe[k]) dGeomDestroy(c->leg_probe[k]);
    memset(c->leg_probe, 0, sizeof c->leg_probe);
    memset(c->joint, 0, sizeof c->joint);
    memset(c->motor, 0, sizeof c->motor);
    memset(c->geom, 0, sizeof c->geom);
    memset(c->body, 0, sizeof c->body);
    if (c->home_slot >= 0 && c->world) rc_world_release_slot(c->world, c->home_slot);
    c->home_slot = -1;
}

void rc_body_pos(const rc_character* c, int32_t body, float out[3])
{
    const dReal* p = dBodyGetPosition(c->body[body]);
    out[0] = (float)p[0], out[1] = (float)p[1], out[2] = (float)p[2];
}

void rc_body_vel(const rc_character* c, int32_t body, float out[3])
{
    const dReal* v = dBodyGetLinearVel(c->body[body]);
    out[0] = (float)v[0], out[1] = (float)v[1], out[2] = (float)v[2];
}

void rc_body_rot(const rc_character* c, int32_t body, float out[4]) { from_dq(dBodyGetQuaternion(c->body[body]), out); }

void rc_body_point(const rc_character* c, int32_t body, const float local[3], float out[3])
{
    dVector3 w;
    dBodyGetRelPointPos(c->body[body], local[0], local[1], local[2], w);
    out[0] = (float)w[0], out[1] = (float)w[1], out[2] = (float)w[2];
}

void rc_body_add_force(rc_character* c, int32_t body, const float f[3]) { dBodyAddForce(c->body[body], f[0], f[1], f[2]); }

void rc_body_add_torque(rc_character* c, int32_t body, const float t[3]) { dBodyAddTorque(c->body[body], t[0], t[1], t[2]); }

void rc_character_update_aligned(rc_character* c)
{
    c->target_cache_valid = 0;
    c->aligned = c->target;
    if (c->align_yaw == 0.0f && c->align_pos[0] == 0.0f && c->align_pos[1] == 0.0f && c->align_pos[2] == 0.0f) return;
    const float up[3] = {0, 1, 0};
    float q[4], p[3];
    rc_quat_axis_angle(up, c->align_yaw, q);
    rc_qrot(q, c->target.root_position, p);
    for (int k = 0; k < 3; ++k) c->aligned.root_position[k] = p[k] + c->align_pos[k];
    rc_qmul(q, c->target.root_rotation, c->aligned.root_rotation);
}

void rc_body_angvel(const rc_character* c, int32_t body, float out[3])
{
    const dReal* w = dBodyGetAngularVel(c->body[body]);
    out[0] = (float)w[0], out[1] = (float)w[1], out[2] = (float)w[2];
}

static void joint_anchor(const rc_character* c, int32_t j, float out[3])
{
    dVector3 a;
    if (c->desc.joints[j].dof == 1) dJointGetHingeAnchor(c->joint[j], a);
    else dJointGetUniversalAnchor(c->joint[j], a);
    out[0] = (float)a[0], out[1] = (float)a[1], out[2] = (float)a[2];
}

/* One joint's share of a virtual force: the body on the tip's side turns by (p - anchor) x f,
 * the body on the base's side by the opposite. */
static void joint_virtual_torque(rc_character* c, int32_t j, int32_t tip_side, const float p[3], const float f[3])
{
    float a[3], r[3], t[3];
    joint_anchor(c, j, a);
    glm_vec3_sub((float*)p, a, r);
    glm_vec3_cross(r, (float*)f, t);
    int32_t other = c->desc.joints[j].parent == tip_side ? c->desc.joints[j].child : c->desc.joints[j].parent;
    rc_character_torque_pair(c, tip_side, other, t);
}

void rc_character_virtual_force(rc_character* c, int32_t tip, int32_t base, const float p[3], const float f[3])
{
    /* the path: from the tip up to the common ancestor, and from the base up to it */
    int32_t up_tip[RC_BODY_COUNT], up_base[RC_BODY_COUNT], nt = 0, nb = 0;
    for (int32_t b = tip; b >= 0; b = rc_body_parents[b]) up_tip[nt++] = b;
    for (int32_t b = base; b >= 0; b = rc_body_parents[b]) up_base[nb++] = b;
    while (nt > 0 && nb > 0 && up_tip[nt - 1] == up_base[nb - 1]) nt--, nb--;
    /* up_tip[0..nt) and up_base[0..nb) now end below the common ancestor */
    for (int32_t i = 0; i < nt; ++i) { /* joints above the tip's bodies: the child is on the tip's side */
        int32_t j = joint_above(c, up_tip[i]);
        if (j >= 0) joint_virtual_torque(c, j, up_tip[i], p, f);
    }
    for (int32_t i = 0; i < nb; ++i) { /* joints above the base's bodies: the parent is on the tip's side */
        int32_t j = joint_above(c, up_base[i]);
        if (j >= 0) joint_virtual_torque(c, j, c->desc.joints[j].parent, p, f);
    }
}

void rc_character_torque_pair(rc_character* c, int32_t body, int32_t against, const float t[3])
{
    dBodyAddTorque(c->body[body], t[0], t[1], t[2]);
    dBodyAddTorque(c->body[against], -t[0], -t[1], -t[2]);
}
