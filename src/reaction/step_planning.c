#include "reaction/step_planning.h"

#include <math.h>

#define PI_F 3.14159265358979f
#define HALF_PI_F 1.57079632679490f

/* The heading frame: forward f = (sin h, 0, cos h); left l = (cos h, 0, -sin h) (+X at h = 0). */
static void frame(float heading, float f[3], float l[3])
{
    f[0] = sinf(heading), f[1] = 0, f[2] = cosf(heading);
    l[0] = cosf(heading), l[1] = 0, l[2] = -sinf(heading);
}

static float dot_xz(const float a[3], const float b[3]) { return a[0] * b[0] + a[2] * b[2]; }

float rc_angle_from_heading(const float v[3], float heading)
{
    float f[3], l[3];
    frame(heading, f, l);
    float a = atan2f(dot_xz(v, l), dot_xz(v, f));
    if (a < 0) a += 2.0f * PI_F;
    if (a >= 2.0f * PI_F) a -= 2.0f * PI_F;
    return a;
}

int32_t rc_choose_leg(const rc_plan_input* in)
{
    if (in->contact[0] && !in->contact[1]) return 1;
    if (in->contact[1] && !in->contact[0]) return 0;
    if (!in->contact[0] && !in->contact[1]) return RC_LEG_NONE;
    float f[3], l[3];
    frame(in->heading, f, l);
    float fh = sqrtf(in->force[0] * in->force[0] + in->force[2] * in->force[2]);
    /* The lateral share of the force decides when it is clear (more than ~10 degrees off the
     * sagittal axis). The paper (4.1): the body tips toward the force's direction, the inner
     * leg carries it, and the leg on the side the force acted from, the outer one, comes up by
     * itself, so that leg steps; its example is a force from behind the right shoulder, and the
     * right leg steps. (METHOD.md's English reads the example as a force "pointing to the
     * right"; the original says it acted from the right side.) So a force pointing to the left
     * moves the right leg, which then crosses and eq. 5 turns the body (Fig. 7). */
    if (fh > 1e-6f) {
        float lat = dot_xz(in->force, l) / fh;
        if (fabsf(lat) > 0.17f) return lat > 0 ? 1 : 0; /* pointing left: the right leg */
    }
    /* Sagittal (or no) force: the less loaded leg, if the loads say so. */
    float dl = in->load[0] - in->load[1];
    if (fabsf(dl) > 0.1f * (in->load[0] + in->load[1]) && in->load[0] + in->load[1] > 0) return dl < 0 ? 0 : 1;
    /* Else the foot behind along the push (it would be left behind). With no force, along v. */
    float dir[3] = {in->force[0], 0, in->force[2]};
    if (fh < 1e-6f) dir[0] = in->com_vel[0], dir[2] = in->com_vel[2];
    float al = dot_xz(in->foot[0], dir), ar = dot_xz(in->foot[1], dir);
    if (fabsf(al - ar) > 1e-4f) return al < ar ? 0 : 1;
    /* Else the foot farther from the COM. */
    float dxl = in->foot[0][0] - in->com[0], dzl = in->foot[0][2] - in->com[2];
    float dxr = in->foot[1][0] - in->com[0], dzr = in->foot[1][2] - in->com[2];
    return dxl * dxl + dzl * dzl > dxr * dxr + dzr * dzr ? 0 : 1;
}

void rc_target_first_step(const float com[3], const float vel[3], const float force[3], float c_v, float c_f,
                          float out[3])
{
    /* eq. 3; lambda drops the vertical component */
    out[0] = com[0] + c_v * vel[0] + c_f * force[0];
    out[1] = 0.0f;
    out[2] = com[2] + c_v * vel[2] + c_f * force[2];
}

void rc_target_next_step(const float com[3], const float vel[3], const float foot_l[3], const float foot_r[3],
                         float c_v, float c_d, float out[3])
{
    /* eq. 4 */
    float dl = (foot_l[0] - com[0]) * (foot_l[0] - com[0]) + (foot_l[2] - com[2]) * (foot_l[2] - com[2]);
    float dr = (foot_r[0] - com[0]) * (foot_r[0] - com[0]) + (foot_r[2] - com[2]) * (foot_r[2] - com[2]);
    const float* far = dl > dr ? foot_l : foot_r;
    float d[2] = {com[0] - far[0], com[2] - far[2]};
    float n = sqrtf(d[0] * d[0] + d[1] * d[1]);
    if (n > 1e-6f) d[0] /= n, d[1] /= n;
    else d[0] = d[1] = 0.0f;
    out[0] = com[0] + c_v * vel[0] + c_d * d[0];
    out[1] = 0.0f;
    out[2] = com[2] + c_v * vel[2] + c_d * d[1];
}

void rc_target_capture_point(const float com[3], const float vel[3], float com_height, float gravity, float margin,
                             float out[3])
{
    float t = sqrtf(fmaxf(com_height, 0.01f) / fmaxf(gravity, 0.01f));
    float v = sqrtf(vel[0] * vel[0] + vel[2] * vel[2]);
    float m[2] = {0, 0};
    if (v > 1e-6f) m[0] = margin * vel[0] / v, m[1] = margin * vel[2] / v;
    out[0] = com[0] + t * vel[0] + m[0];
    out[1] = 0.0f;
    out[2] = com[2] + t * vel[2] + m[1];
}

int rc_leg_crossing(float phi, int32_t w, float phi_max, float tau_max, float* phi_d, float* tau)
{
    /* eq. 5, case by case; w = 1 is the right leg */
    if (w == 1 && phi >= 0 && phi < HALF_PI_F) {
        *phi_d = (phi / HALF_PI_F) * phi_max;
        *tau = (phi / HALF_PI_F) * tau_max;
        return 1;
    }
    if ((w == 1 && phi >= HALF_PI_F && phi < PI_F) || (w == 0 && phi >= PI_F && phi < 1.5f * PI_F)) {
        *phi_d = ((phi - PI_F) / HALF_PI_F) * phi_max + PI_F;
        *tau = ((phi - PI_F) / HALF_PI_F) * tau_max;
        return 1;
    }
    if (w == 0 && phi >= 1.5f * PI_F && phi < 2.0f * PI_F) {
        *phi_d = ((phi - 2.0f * PI_F) / HALF_PI_F) * phi_max + 2.0f * PI_F;
        *tau = ((phi - 2.0f * PI_F) / HALF_PI_F) * tau_max;
        return 1;
    }
    /* the target is on the stepping leg's own side: no correction */
    *phi_d = phi;
    *tau = 0.0f;
    return 0;
}

void rc_apply_leg_crossing(float target[3], const float stance[3], float heading, int32_t w, float phi_max,
                           float tau_max, float min_gap, float* tau)
{
    float rel[3] = {target[0] - stance[0], 0, target[2] - stance[2]};
    float dist = sqrtf(rel[0] * rel[0] + rel[2] * rel[2]);
    float phi = rc_angle_from_heading(rel, heading), phi_d = phi;
    *tau = 0.0f;
    if (dist > 1e-4f && rc_leg_crossing(phi, w, phi_max, tau_max, &phi_d, tau)) {
        float f[3], l[3];
        frame(heading, f, l);
        float c = cosf(phi_d), s = sinf(phi_d);
        target[0] = stance[0] + dist * (c * f[0] + s * l[0]);
        target[2] = stance[2] + dist * (c * f[2] + s * l[2]);
    }
    /* Clearance: in the frame the body will face once the yaw torque has turned it (the
     * corrected angle phi_d says where the target sits, so turning by it brings the target
     * in line), keep the swing foot min_gap on its own side of the stance foot. */
    float f[3], l[3];
    float turn = 0.0f;
    if (dist > 1e-4f && *tau != 0.0f) {
        turn = phi_d > PI_F ? phi_d - 2.0f * PI_F : phi_d; /* (-pi, pi] */
        if (turn > HALF_PI_F) turn -= PI_F;                 /* a target behind: the back turns to it */
        if (turn < -HALF_PI_F) turn += PI_F;
    }
    frame(heading + turn, f, l);
    float side = w == 1 ? -1.0f : 1.0f; /* the right foot belongs on the right (-left) */
    float rx = target[0] - stance[0], rz = target[2] - stance[2];
    float lat = (rx * l[0] + rz * l[2]) * side;
    if (lat < min_gap) {
        float add = (min_gap - lat) * side;
        target[0] += add * l[0];
        target[2] += add * l[2];
    }
    target[1] = 0.0f;
}
