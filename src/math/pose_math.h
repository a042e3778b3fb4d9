/* Pose math over cglm: quaternions (x, y, z, w), 1- and 2-DOF joint decomposition, FK. */
#ifndef RC_MATH_POSE_MATH_H
#define RC_MATH_POSE_MATH_H

#include <cglm/cglm.h>
#include <math.h>
#include <stdint.h>

static inline int rc_finitef(float x) { return isfinite(x) != 0; }
static inline int rc_finite3(const float v[3]) { return rc_finitef(v[0]) && rc_finitef(v[1]) && rc_finitef(v[2]); }
static inline int rc_finite4(const float v[4]) { return rc_finite3(v) && rc_finitef(v[3]); }

/* out = a * b (apply b, then a); out may alias a or b. */
static inline void rc_qmul(const float a[4], const float b[4], float out[4])
{
    float x = a[3] * b[0] + a[0] * b[3] + a[1] * b[2] - a[2] * b[1];
    float y = a[3] * b[1] - a[0] * b[2] + a[1] * b[3] + a[2] * b[0];
    float z = a[3] * b[2] + a[0] * b[1] - a[1] * b[0] + a[2] * b[3];
    float w = a[3] * b[3] - a[0] * b[0] - a[1] * b[1] - a[2] * b[2];
    out[0] = x, out[1] = y, out[2] = z, out[3] = w;
}
static inline void rc_qconj(const float q[4], float out[4]) { out[0] = -q[0], out[1] = -q[1], out[2] = -q[2], out[3] = q[3]; }
/* out = q v q*; out may alias v. */
static inline void rc_qrot(const float q[4], const float v[3], float out[3])
{
    /* t = 2 q.xyz x v; out = v + w t + q.xyz x t */
    float tx = 2.0f * (q[1] * v[2] - q[2] * v[1]);
    float ty = 2.0f * (q[2] * v[0] - q[0] * v[2]);
    float tz = 2.0f * (q[0] * v[1] - q[1] * v[0]);
    float x = v[0] + q[3] * tx + (q[1] * tz - q[2] * ty);
    float y = v[1] + q[3] * ty + (q[2] * tx - q[0] * tz);
    float z = v[2] + q[3] * tz + (q[0] * ty - q[1] * tx);
    out[0] = x, out[1] = y, out[2] = z;
}
/* Spherical interpolation along the shorter arc; t in [0, 1]. */
void rc_qslerp(const float a[4], const float b[4], float t, float out[4]);

/* Rotation of angle about a unit axis. */
void rc_quat_axis_angle(const float axis[3], float angle, float out[4]);
/* Angle of q's twist about a unit axis (the rotation about axis that q contains), in (-pi, pi]. */
float rc_quat_twist_angle(const float q[4], const float axis[3]);
/* Normalises q in place; returns 0 if q is (near) zero or not finite. */
int rc_quat_normalize_checked(float q[4]);
/* The shortest rotation taking unit a to unit b (opposite vectors: a half turn about X). */
void rc_quat_arc(const float a[3], const float b[3], float out[4]);
/* Decomposes q ~= R(a1, t1) R(a2, t2) for perpendicular unit axes (the universal joint); for a
 * 1-DOF joint pass a2 = NULL (t2 = 0). Returns the angle of the rotation left over (the part the
 * joint cannot represent), radians. */
float rc_joint_decompose(const float q[4], const float a1[3], const float* a2, float* t1, float* t2);
/* The joint rotation R(a1, t1) R(a2, t2) (a2 NULL: hinge). */
void rc_joint_compose(const float a1[3], const float* a2, float t1, float t2, float out[4]);
/* Heading (rotation about +Y, 0 = facing +Z) of a rotation's forward axis. */
float rc_heading_of(const float q[4]);
/* The angular velocity (world, rad/s) that turns a into b in time dt (dt 1: the rotation b a^-1
 * as axis times angle, the shorter way). */
void rc_quat_angular_velocity(const float a[4], const float b[4], float dt, float out[3]);
/* Angle between two rotations (rad, in [0, pi]). */
float rc_quat_angle_between(const float a[4], const float b[4]);

#endif
