#include "character/humanoid.h"

#include <math.h>
#include <stdio.h>
#include <string.h>

const char* const rc_body_names[RC_BODY_COUNT] = {
    "pelvis", "abdomen", "chest", "head", "left_upper_arm", "left_forearm", "right_upper_arm",
    "right_forearm", "left_thigh", "left_shin", "left_foot", "right_thigh", "right_shin", "right_foot"};
const char* const rc_joint_names[RC_JOINT_COUNT] = {
    "waist", "back", "neck", "left_shoulder", "left_elbow", "right_shoulder", "right_elbow",
    "left_hip", "left_knee", "left_ankle", "right_hip", "right_knee", "right_ankle"};
const int32_t rc_body_parents[RC_BODY_COUNT] = {-1, 0, 1, 2, 2, 4, 2, 6, 0, 8, 9, 0, 11, 12};

#define DEG(x) ((float)(x) * 0.017453292519943295f)

/* METHOD.md Table 1, in degrees. Axis conventions (README): x is about the character's +X (its
 * left axis), except the elbows (-X, so flexion is positive); the second axis of the neck is +Y
 * (turn); of shoulders, hips and ankles it is -Z on the left and +Z on the right, so a positive
 * angle moves the limb toward the midline (adduction) and a negative one away (abduction). */
static const struct { int32_t dof; float lo0, hi0, lo1, hi1; } k_table1[RC_JOINT_COUNT] = {
    {1, -2.5f, 5.0f, 0, 0},      /* waist */
    {1, 0, 0, 0, 0},             /* back */
    {2, -20, 20, -60, 60},       /* neck */
    {2, -100, 30, -120, 100},    /* left shoulder */
    {1, 0, 120, 0, 0},           /* left elbow */
    {2, -100, 30, -120, 100},    /* right shoulder */
    {1, 0, 120, 0, 0},           /* right elbow */
    {2, -90, 30, -80, 20},       /* left hip */
    {1, 0, 160, 0, 0},           /* left knee */
    {2, -60, 60, -40, 40},       /* left ankle */
    {2, -90, 30, -80, 20},       /* right hip */
    {1, 0, 160, 0, 0},           /* right knee */
    {2, -60, 60, -40, 40},       /* right ankle */
};

void rc_humanoid_joint_limits(int32_t joint, int32_t* dof, float lo[2], float hi[2])
{
    *dof = k_table1[joint].dof;
    lo[0] = DEG(k_table1[joint].lo0), hi[0] = DEG(k_table1[joint].hi0);
    lo[1] = DEG(k_table1[joint].lo1), hi[1] = DEG(k_table1[joint].hi1);
}

/* Segment lengths as fractions of height (Winter, Biomechanics and Motor Control of Human
 * Movement, segment-length figure), joint-centre distances where the figure gives them. */
void rc_humanoid_resolve_proportions(float h, const rc_proportions* in, rc_proportions* o)
{
    rc_proportions z;
    memset(&z, 0, sizeof z);
    if (!in) in = &z;
    *o = *in;
#define FILL(f, frac) if (!(o->f > 0.0f)) o->f = (frac) * h
    FILL(thigh, 0.245f);
    FILL(shin, 0.246f);
    FILL(ankle_height, 0.039f);
    FILL(hip_width, 0.100f);
    FILL(foot_length, 0.152f);
    FILL(foot_width, 0.055f);
    FILL(heel, 0.038f);
    FILL(pelvis_depth, 0.050f);
    FILL(abdomen, 0.100f);
    FILL(chest, 0.170f);
    FILL(neck_head, 0.150f);
    FILL(shoulder_width, 0.220f);
    FILL(shoulder_drop, 0.032f);
    FILL(upper_arm, 0.186f);
    FILL(forearm, 0.254f);
#undef FILL
    if (!(o->pelvis_height > 0.0f)) o->pelvis_height = o->thigh + o->shin + o->ankle_height;
}

int rc_humanoid_check_proportions(const rc_proportions* p, char* why, int why_size)
{
    const float* f = &p->pelvis_height;
    static const char* names[] = {"pelvis_height", "hip_width", "thigh", "shin", "ankle_height",
                                  "foot_length", "foot_width", "heel", "abdomen", "chest",
                                  "neck_head", "shoulder_width", "shoulder_drop", "upper_arm",
                                  "forearm", "pelvis_depth"};
    for (int i = 0; i < (int)(sizeof(rc_proportions) / sizeof(float)); ++i) {
        if (!isfinite(f[i]) || f[i] < 0.005f || f[i] > 2.0f) {
            snprintf(why, (size_t)why_size, "proportions.%s = %g m is not in [0.005, 2]", names[i], (double)f[i]);
            return 0;
        }
    }
    if (p->heel >= p->foot_length) {
        snprintf(why, (size_t)why_size, "proportions.heel (%g) must be shorter than foot_length (%g)",
                 (double)p->heel, (double)p->foot_length);
        return 0;
    }
    if (p->shoulder_drop >= p->chest) {
        snprintf(why, (size_t)why_size, "proportions.shoulder_drop must be less than chest");
        return 0;
    }
    float legs = p->thigh + p->shin + p->ankle_height;
    if (fabsf(p->pelvis_height - legs) > 0.05f * legs) {
        snprintf(why, (size_t)why_size,
                 "proportions.pelvis_height (%g) differs from thigh + shin + ankle_height (%g) by more than 5%%",
                 (double)p->pelvis_height, (double)legs);
        return 0;
    }
    return 1;
}

static void set3(float v[3], float x, float y, float z) { v[0] = x, v[1] = y, v[2] = z; }

/* A capsule hanging from a joint at top down to bottom (along -Y), centred between them. */
static void limb(rc_body_desc* b, float x, float top, float bottom, float radius)
{
    b->shape = RC_SHAPE_CAPSULE;
    set3(b->center, x, 0.5f * (top + bottom), 0.0f);
    set3(b->half_extents, radius, 0.5f * (top - bottom), radius);
}

static void box(rc_body_desc* b, float cx, float cy, float cz, float hx, float hy, float hz)
{
    b->shape = RC_SHAPE_BOX;
    set3(b->center, cx, cy, cz);
    set3(b->half_extents, hx, hy, hz);
}

void rc_humanoid_build(float h, float mass, const rc_proportions* d, rc_humanoid_desc* o)
{
    memset(o, 0, sizeof *o);
    o->height = h;
    o->mass = mass;
    o->dims = *d;
    /* Segment mass fractions (Winter, anthropometric table): the trunk split into pelvis,
     * abdomen and thorax; the forearm carries the hand. They add up to 1. */
    static const float mass_frac[RC_BODY_COUNT] = {0.142f, 0.139f, 0.216f, 0.081f, 0.028f, 0.022f, 0.028f,
                                                  0.022f, 0.100f, 0.0465f, 0.0145f, 0.100f, 0.0465f, 0.0145f};
    for (int i = 0; i < RC_BODY_COUNT; ++i) {
        o->bodies[i].parent = rc_body_parents[i];
        o->bodies[i].mass = mass_frac[i] * mass;
    }

    const float hip_y = d->pelvis_height;
    const float knee_y = hip_y - d->thigh;
    const float ankle_y = knee_y - d->shin;
    const float waist_y = hip_y + d->pelvis_depth;
    const float back_y = waist_y + d->abdomen;
    const float neck_y = back_y + d->chest;
    const float top_y = neck_y + d->neck_head;
    const float shoulder_y = neck_y - d->shoulder_drop;
    const float elbow_y = shoulder_y - d->upper_arm;
    const float hand_y = elbow_y - d->forearm;
    const float hx = 0.5f * d->hip_width, sx = 0.5f * d->shoulder_width;
    const float thigh_r = 0.12f * d->thigh, shin_r = 0.10f * d->shin;
    const float arm_r = 0.12f * d->upper_arm, fore_r = 0.075f * d->forearm;
    const float torso_hz = 0.34f * d->hip_width + 0.5f * thigh_r;

    box(&o->bodies[RC_BODY_PELVIS], 0.0f, 0.5f * (hip_y - 0.6f * thigh_r + waist_y), 0.0f, hx + thigh_r,
        0.5f * (waist_y - hip_y + 0.6f * thigh_r), torso_hz);
    box(&o->bodies[RC_BODY_ABDOMEN], 0.0f, 0.5f * (waist_y + back_y), 0.0f, 0.8f * (hx + thigh_r),
        0.5f * (back_y - waist_y), 0.92f * torso_hz);
    box(&o->bodies[RC_BODY_CHEST], 0.0f, 0.5f * (back_y + neck_y), 0.0f, sx - arm_r, 0.5f * (neck_y - back_y),
        torso_hz);
    box(&o->bodies[RC_BODY_HEAD], 0.0f, 0.5f * (neck_y + top_y), 0.01f * h, 0.35f * d->neck_head,
        0.5f * (top_y - neck_y), 0.4f * d->neck_head);
    limb(&o->bodies[RC_BODY_L_UPPER_ARM], sx, shoulder_y, elbow_y, arm_r);
    limb(&o->bodies[RC_BODY_L_FOREARM], sx, elbow_y, hand_y, fore_r);
    limb(&o->bodies[RC_BODY_R_UPPER_ARM], -sx, shoulder_y, elbow_y, arm_r);
    limb(&o->bodies[RC_BODY_R_FOREARM], -sx, elbow_y, hand_y, fore_r);
    limb(&o->bodies[RC_BODY_L_THIGH], hx, hip_y, knee_y, thigh_r);
    limb(&o->bodies[RC_BODY_L_SHIN], hx, knee_y, ankle_y, shin_r);
    limb(&o->bodies[RC_BODY_R_THIGH], -hx, hip_y, knee_y, thigh_r);
    limb(&o->bodies[RC_BODY_R_SHIN], -hx, knee_y, ankle_y, shin_r);
    const float foot_cz = 0.5f * d->foot_length - d->heel;
    box(&o->bodies[RC_BODY_L_FOOT], hx, 0.5f * d->ankle_height, foot_cz, 0.5f * d->foot_width,
        0.5f * d->ankle_height, 0.5f * d->foot_length);
    box(&o->bodies[RC_BODY_R_FOOT], -hx, 0.5f * d->ankle_height, foot_cz, 0.5f * d->foot_width,
        0.5f * d->ankle_height, 0.5f * d->foot_length);

    /* Joints: anchors and axes in the bind pose (see k_table1 for the conventions). */
    const float X[3] = {1, 0, 0}, NX[3] = {-1, 0, 0}, Y[3] = {0, 1, 0}, Z[3] = {0, 0, 1}, NZ[3] = {0, 0, -1};
    struct { float x, y; const float* a1; const float* a2; } j[RC_JOINT_COUNT] = {
        {0, waist_y, X, NULL},  {0, back_y, X, NULL},      {0, neck_y, X, Y},
        {sx, shoulder_y, X, NZ}, {sx, elbow_y, NX, NULL},  {-sx, shoulder_y, X, Z},
        {-sx, elbow_y, NX, NULL}, {hx, hip_y, X, NZ},      {hx, knee_y, X, NULL},
        {hx, ankle_y, X, NZ},   {-hx, hip_y, X, Z},        {-hx, knee_y, X, NULL},
        {-hx, ankle_y, X, Z},
    };
    for (int i = 0; i < RC_JOINT_COUNT; ++i) {
        rc_joint_desc* jd = &o->joints[i];
        jd->child = i + 1;
        jd->parent = rc_body_parents[i + 1];
        set3(jd->anchor, j[i].x, j[i].y, 0.0f);
        memcpy(jd->axis1, j[i].a1, sizeof jd->axis1);
        if (j[i].a2) memcpy(jd->axis2, j[i].a2, sizeof jd->axis2);
        rc_humanoid_joint_limits(i, &jd->dof, jd->lo, jd->hi);
    }
}
