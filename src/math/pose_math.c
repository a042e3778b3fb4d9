#include "math/pose_math.h"

#include <string.h>

void rc_quat_axis_angle(const float axis[3], float angle, float out[4])
{
    float s = sinf(0.5f * angle);
    out[0] = axis[0] * s;
    out[1] = axis[1] * s;
    out[2] = axis[2] * s;
    out[3] = cosf(0.5f * angle);
}

float rc_quat_twist_angle(const float q[4], const float axis[3])
{
    float d = q[0] * axis[0] + q[1] * axis[1] + q[2] * axis[2];
    float a = 2.0f * atan2f(d, q[3]);
    if (a > GLM_PIf) a -= 2.0f * GLM_PIf;
    if (a <= -GLM_PIf) a += 2.0f * GLM_PIf;
    return a;
}

int rc_quat_normalize_checked(float q[4])
{
    if (!rc_finite4(q)) return 0;
    float n2 = q[0] * q[0] + q[1] * q[1] + q[2] * q[2] + q[3] * q[3];
    if (n2 > 1e-12f && n2 < 1e30f) {
        float inv = 1.0f / sqrtf(n2);
        for (int i = 0; i < 4; ++i) q[i] *= inv;
        return 1;
    }
    /* A float's square overflows from 1.8e19 on, and a huge quaternion is a valid direction all
     * the same: in double. */
    double d2 = (double)q[0] * q[0] + (double)q[1] * q[1] + (double)q[2] * q[2] + (double)q[3] * q[3];
    if (!(d2 > 1e-12)) return 0;
    double inv = 1.0 / sqrt(d2);
    for (int i = 0; i < 4; ++i) q[i] = (float)(q[i] * inv);
    return 1;
}

void rc_joint_compose(const float a1[3], const float* a2, float t1, float t2, float out[4])
{
    rc_quat_axis_angle(a1, t1, out);
    if (a2) {
        float q2[4];
        rc_quat_axis_angle(a2, t2, q2);
        rc_qmul(out, q2, out);
    }
}

float rc_joint_decompose(const float q[4], const float a1[3], const float* a2, float* t1, float* t2)
{
    float qq[4] = {q[0], q[1], q[2], q[3]};
    if (!rc_quat_normalize_checked(qq)) qq[0] = qq[1] = qq[2] = 0.0f, qq[3] = 1.0f;
    if (!a2) {
        *t1 = rc_quat_twist_angle(qq, a1);
        *t2 = 0.0f;
    } else {
        /* R a2 = R(a1, t1) a2: the direction of a2 fixes t1; the twist left about a2 is t2. */
        float a3[3], w[3];
        glm_vec3_cross((float*)a1, (float*)a2, a3);
        rc_qrot(qq, a2, w);
        float c = glm_vec3_dot(w, (float*)a2), s = glm_vec3_dot(w, a3);
        *t1 = (fabsf(c) + fabsf(s) > 1e-6f) ? atan2f(s, c) : 0.0f;
        float inv1[4], rest[4];
        rc_quat_axis_angle(a1, -*t1, inv1);
        rc_qmul(inv1, qq, rest);
        *t2 = rc_quat_twist_angle(rest, a2);
    }
    float back[4];
    rc_joint_compose(a1, a2, *t1, *t2, back);
    return rc_quat_angle_between(back, qq);
}

float rc_quat_angle_between(const float a[4], const float b[4])
{
    float d = fabsf(a[0] * b[0] + a[1] * b[1] + a[2] * b[2] + a[3] * b[3]);
    if (d > 1.0f) d = 1.0f;
    return 2.0f * acosf(d);
}

void rc_quat_angular_velocity(const float a[4], const float b[4], float dt, float out[3])
{
    /* the same rotation, bit for bit (a kinematic crowd's bodies that do not turn): no turn,
     * exactly (the product below leaves a rounding's 1e-8 of one, and costs an atan2f) */
    if (memcmp(a, b, 4 * sizeof *a) == 0) {
        out[0] = out[1] = out[2] = 0.0f;
        return;
    }
    float inv[4], d[4];
    rc_qconj(a, inv);
    rc_qmul(b, inv, d);
    if (d[3] < 0) d[0] = -d[0], d[1] = -d[1], d[2] = -d[2], d[3] = -d[3];
    float s = sqrtf(d[0] * d[0] + d[1] * d[1] + d[2] * d[2]);
    if (!(s > 1e-9f)) { /* no turn (a body that holds still: a crowd standing) */
        out[0] = out[1] = out[2] = 0.0f;
        return;
    }
    float angle = 2.0f * atan2f(s, d[3]);
    for (int k = 0; k < 3; ++k) out[k] = d[k] / s * angle / dt;
}

float rc_heading_of(const float q[4])
{
    float fwd[3], z[3] = {0.0f, 0.0f, 1.0f};
    rc_qrot(q, z, fwd);
    return atan2f(fwd[0], fwd[2]);
}

void rc_qslerp(const float a[4], const float b[4], float t, float out[4])
{
    float d = a[0] * b[0] + a[1] * b[1] + a[2] * b[2] + a[3] * b[3];
    float s = 1.0f;
    if (d < 0.0f) d = -d, s = -1.0f;
    float wa, wb;
    if (d > 0.9995f) {
        wa = 1.0f - t, wb = t;
    } else {
        float th = acosf(d), sn = sinf(th);
        wa = sinf((1.0f - t) * th) / sn, wb = sinf(t * th) / sn;
    }
    for (int i = 0; i < 4; ++i) out[i] = wa * a[i] + s * wb * b[i];
    rc_quat_normalize_checked(out);
}

void rc_quat_arc(const float a[3], const float b[3], float out[4])
{
    out[0] = a[1] * b[2] - a[2] * b[1];
    out[1] = a[2] * b[0] - a[0] * b[2];
    out[2] = a[0] * b[1] - a[1] * b[0];
    out[3] = 1.0f + a[0] * b[0] + a[1] * b[1] + a[2] * b[2];
    if (!rc_quat_normalize_checked(out) || out[3] < 1e-4f) out[0] = 1.0f, out[1] = out[2] = out[3] = 0.0f;
}
