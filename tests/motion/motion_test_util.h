/* Shared helpers of the motion tests: clip paths, loading, small synthetic skeletons. */
#ifndef RC_MOTION_TEST_UTIL_H
#define RC_MOTION_TEST_UTIL_H

#include <stdint.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "react_c.h"
#include "react_c_motion.h"
#include "test_util.h"

#define CMU_SCALE 0.056444f
#define CLIP_WALK RC_SHARED_DIR "/mocap/cmu/35_01.bvh"
#define CLIP_RUN RC_SHARED_DIR "/mocap/cmu/35_17.bvh"
#define CLIP_TPOSE RC_SHARED_DIR "/mocap/cmu/87_02.bvh"

static inline rc_motion_id load_cmu(const char* path, int32_t first_frame)
{
    rc_motion_load_def def = rc_default_motion_load_def();
    def.scale = CMU_SCALE;
    def.first_frame = first_frame;
    rc_motion_id m = {0, 0};
    int32_t r = rc_motion_load_bvh(path, &def, &m);
    if (r != RC_OK) fprintf(stderr, "loading %s: %s: %s\n", path, rc_result_string(r), rc_last_error());
    return m;
}

static inline void qmul_t(const float a[4], const float b[4], float o[4])
{
    float x = a[3] * b[0] + a[0] * b[3] + a[1] * b[2] - a[2] * b[1];
    float y = a[3] * b[1] - a[0] * b[2] + a[1] * b[3] + a[2] * b[0];
    float z = a[3] * b[2] + a[0] * b[1] - a[1] * b[0] + a[2] * b[3];
    float w = a[3] * b[3] - a[0] * b[0] - a[1] * b[1] - a[2] * b[2];
    o[0] = x, o[1] = y, o[2] = z, o[3] = w;
}

static inline void qrot_t(const float q[4], const float v[3], float o[3])
{
    float p[4] = {v[0], v[1], v[2], 0.0f}, c[4] = {-q[0], -q[1], -q[2], q[3]}, t[4];
    qmul_t(q, p, t);
    qmul_t(t, c, p);
    o[0] = p[0], o[1] = p[1], o[2] = p[2];
}

/* Angle between two rotations (rad), accurate near zero. */
static inline double qangle_t(const float a[4], const float b[4])
{
    float c[4] = {-a[0], -a[1], -a[2], a[3]}, d[4];
    qmul_t(c, b, d);
    double v = sqrt((double)d[0] * d[0] + (double)d[1] * d[1] + (double)d[2] * d[2]);
    return 2.0 * atan2(v, fabs((double)d[3]));
}

static inline void axis_angle_t(int axis, double deg, float q[4])
{
    double h = 0.5 * deg * 3.14159265358979323846 / 180.0;
    q[0] = q[1] = q[2] = 0.0f;
    q[axis] = (float)sin(h);
    q[3] = (float)cos(h);
}

/* World rotations of the 14 ragdoll bodies from a pose. */
static inline void pose_body_rotations(const rc_pose* p, float out[RC_BODY_COUNT][4])
{
    memcpy(out[0], p->root_rotation, sizeof out[0]);
    for (int j = 0; j < RC_JOINT_COUNT; ++j) qmul_t(out[rc_body_parent(j + 1)], p->joint_rotations[j], out[j + 1]);
}

/* A humanoid BVH in a chosen naming convention: standing, arms hanging down, facing +Z, with
 * lengths (m) scaled by s (toe joints 3 cm above the floor). names: 0 = Mixamo ("mixamorig:"
 * prefix), 1 = Unity Humanoid, 2 = Biovision-style (Hips, LeftHip, LeftKnee, LeftShoulder = the
 * upper arm, LeftElbow...), 3 = 3ds Max Biped ("Bip01 L Thigh", names with spaces), 4 = the
 * Unreal mannequin (thigh_l, calf_l...), 5 = no known convention (words only: "leg_upper_left").
 * yaw_deg turns the whole bind skeleton about +Y (a rig that faces another way). Frame 0 is all
 * zero; frame 1 bends the left knee 40 deg (about X) and turns the root 30 deg about Y. */
static inline int synth_humanoid(char* buf, size_t cap, int names, float s, double yaw_deg)
{
    const char* pre = names == 0 ? "mixamorig:" : "";
    static const char* const T[6][22] = {
        {"Hips", "Spine", "Spine1", "Spine2", "Neck", "Head", "LeftShoulder", "LeftArm", "LeftForeArm", "LeftHand",
         "RightShoulder", "RightArm", "RightForeArm", "RightHand", "LeftUpLeg", "LeftLeg", "LeftFoot", "LeftToeBase",
         "RightUpLeg", "RightLeg", "RightFoot", "RightToeBase"},
        {"Hips", "Spine", "Chest", "UpperChest", "Neck", "Head", "LeftShoulder", "LeftUpperArm", "LeftLowerArm", "LeftHand",
         "RightShoulder", "RightUpperArm", "RightLowerArm", "RightHand", "LeftUpperLeg", "LeftLowerLeg", "LeftFoot", "LeftToes",
         "RightUpperLeg", "RightLowerLeg", "RightFoot", "RightToes"},
        {"Hips", "Chest", "Chest2", "Chest3", "Neck", "Head", "LeftCollar", "LeftShoulder", "LeftElbow", "LeftWrist",
         "RightCollar", "RightShoulder", "RightElbow", "RightWrist", "LeftHip", "LeftKnee", "LeftAnkle", "LeftToe",
         "RightHip", "RightKnee", "RightAnkle", "RightToe"},
        {"Bip01 Pelvis", "Bip01 Spine", "Bip01 Spine1", "Bip01 Spine2", "Bip01 Neck", "Bip01 Head", "Bip01 L Clavicle",
         "Bip01 L UpperArm", "Bip01 L Forearm", "Bip01 L Hand", "Bip01 R Clavicle", "Bip01 R UpperArm", "Bip01 R Forearm",
         "Bip01 R Hand", "Bip01 L Thigh", "Bip01 L Calf", "Bip01 L Foot", "Bip01 L Toe0", "Bip01 R Thigh", "Bip01 R Calf",
         "Bip01 R Foot", "Bip01 R Toe0"},
        {"pelvis", "spine_01", "spine_02", "spine_03", "neck_01", "head", "clavicle_l", "upperarm_l", "lowerarm_l", "hand_l",
         "clavicle_r", "upperarm_r", "lowerarm_r", "hand_r", "thigh_l", "calf_l", "foot_l", "ball_l", "thigh_r", "calf_r",
         "foot_r", "ball_r"},
        {"body_root", "back_low", "back_mid", "back_high", "neck_joint", "head_joint", "clav_left", "arm_upper_left",
         "arm_lower_left", "hand_left", "clav_right", "arm_upper_right", "arm_lower_right", "hand_right", "leg_upper_left",
         "leg_lower_left", "foot_left", "toe_left", "leg_upper_right", "leg_lower_right", "foot_right", "toe_right"}};
    const char* const* N = T[names];
    /* parent index and offset (x, y, z) in metres for a 1.0-scale, ~1.75 m figure */
    static const int P[] = {-1, 0, 1, 2, 3, 4, 3, 6, 7, 8, 3, 10, 11, 12, 0, 14, 15, 16, 0, 18, 19, 20};
    static const float O[][3] = {{0, 1.0f, 0},     {0, 0.10f, 0},      {0, 0.12f, 0},     {0, 0.12f, 0},    {0, 0.14f, 0},
                                 {0, 0.10f, 0.02f}, {0.04f, 0.10f, 0},  {0.14f, 0, 0},     {0, -0.28f, 0},   {0, -0.26f, 0},
                                 {-0.04f, 0.10f, 0}, {-0.14f, 0, 0},    {0, -0.28f, 0},    {0, -0.26f, 0},   {0.09f, -0.06f, 0},
                                 {0, -0.43f, 0},    {0, -0.42f, 0},     {0, -0.06f, 0.14f}, {-0.09f, -0.06f, 0}, {0, -0.43f, 0},
                                 {0, -0.42f, 0},    {0, -0.06f, 0.14f}};
    const int n = 22;
    double c = cos(yaw_deg * 3.14159265358979 / 180.0), sn = sin(yaw_deg * 3.14159265358979 / 180.0);
    size_t len = 0;
#define EMIT(...) len += (size_t)snprintf(buf + len, len < cap ? cap - len : 0, __VA_ARGS__)
    EMIT("HIERARCHY\n");
    int depth = 0, stack[32];
    for (int i = 0; i < n; ++i) {
        while (depth > 0 && stack[depth - 1] != P[i]) {
            depth--;
            EMIT("%*s}\n", depth * 2, "");
        }
        float ox = O[i][0] * s, oy = O[i][1] * s, oz = O[i][2] * s;
        double rx = c * ox + sn * oz, rz = -sn * ox + c * oz;
        EMIT("%*s%s %s%s\n%*s{\n", depth * 2, "", i == 0 ? "ROOT" : "JOINT", pre, N[i], depth * 2, "");
        EMIT("%*sOFFSET %.6f %.6f %.6f\n", depth * 2 + 2, "", i == 0 ? 0.0 : rx, i == 0 ? 0.0 : (double)oy, i == 0 ? 0.0 : rz);
        EMIT("%*sCHANNELS %s\n", depth * 2 + 2, "",
             i == 0 ? "6 Xposition Yposition Zposition Zrotation Xrotation Yrotation" : "3 Zrotation Xrotation Yrotation");
        int leaf = (i == 5 || i == 9 || i == 13 || i == 17 || i == 21);
        if (leaf) {
            float e[3] = {0, 0.1f * s, 0};
            if (i == 17 || i == 21) e[1] = 0, e[2] = 0.06f * s;
            if (i == 9) e[0] = 0, e[1] = -0.15f * s;
            if (i == 13) e[0] = 0, e[1] = -0.15f * s;
            double ex = c * e[0] + sn * e[2], ez = -sn * e[0] + c * e[2];
            EMIT("%*sEnd Site\n%*s{\n%*sOFFSET %.6f %.6f %.6f\n%*s}\n", depth * 2 + 2, "", depth * 2 + 2, "", depth * 2 + 4, "",
                 ex, (double)e[1], ez, depth * 2 + 2, "");
        }
        stack[depth++] = i;
    }
    while (depth > 0) {
        depth--;
        EMIT("%*s}\n", depth * 2, "");
    }
    EMIT("MOTION\nFrames: 2\nFrame Time: 0.033333\n");
    for (int f = 0; f < 2; ++f) {
        for (int i = 0; i < n; ++i) {
            if (i == 0) EMIT("%.4f %.4f %.4f %d 0 %d ", 0.0, 1.0 * s, 0.0, 0, f == 1 ? 30 : 0);
            else EMIT("0 %d 0%s", (f == 1 && i == 15) ? 40 : 0, i + 1 < n ? " " : "\n");
        }
    }
#undef EMIT
    return (int)len;
}

#endif
