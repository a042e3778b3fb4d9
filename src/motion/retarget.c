#include "motion/retarget.h"

#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "math/pose_math.h"
#include "motion/clip.h"
#include "motion/contacts.h"

#define RAD2DEG 57.29577951308232
#define PI_F 3.14159265358979f
#define SLOT_OK(map, s) ((map)->joint[s] >= 0)

static float len3(const float v[3]) { return sqrtf(v[0] * v[0] + v[1] * v[1] + v[2] * v[2]); }
static void sub3(const float a[3], const float b[3], float o[3]) { o[0] = a[0] - b[0], o[1] = a[1] - b[1], o[2] = a[2] - b[2]; }
static float dot3(const float a[3], const float b[3]) { return a[0] * b[0] + a[1] * b[1] + a[2] * b[2]; }
static void cross3(const float a[3], const float b[3], float o[3])
{
    float x = a[1] * b[2] - a[2] * b[1], y = a[2] * b[0] - a[0] * b[2], z = a[0] * b[1] - a[1] * b[0];
    o[0] = x, o[1] = y, o[2] = z;
}
static int norm3(float v[3])
{
    float n = len3(v);
    if (!(n > 1e-9f)) return 0;
    v[0] /= n, v[1] /= n, v[2] /= n;
    return 1;
}

/* ---------------------------------------------------------------------------------------------
 * Bind-pose geometry of the source skeleton
 * ------------------------------------------------------------------------------------------- */

typedef struct bind_geom {
    float (*wp)[3]; /* joint positions, all channels zero */
    int32_t n;
} bind_geom;

static int bind_init(const rc_clip* clip, bind_geom* g)
{
    g->n = clip->joint_count;
    g->wp = (float(*)[3])malloc((size_t)g->n * sizeof *g->wp);
    if (!g->wp) return 0;
    rc_clip_bind_positions(clip, g->wp);
    return 1;
}

/* The end points below joint j: End Sites, and joints without children. pick: 0 = farthest from
 * j, 1 = highest. Writes the point and returns 1, or 0 if j has no descendants. */
static int end_point(const rc_clip* clip, const bind_geom* g, int32_t j, int pick, float out[3])
{
    int found = 0;
    float best = -1e30f;
    for (int32_t d = j; d < clip->joint_count; ++d) {
        if (!rc_skeleton_is_descendant(clip, d, j)) continue;
        int has_child = 0;
        for (int32_t c = d + 1; c < clip->joint_count && !has_child; ++c) has_child = clip->joints[c].parent == d;
        float pts[2][3];
        int np = 0;
        if (clip->joints[d].has_end_site) {
            for (int k = 0; k < 3; ++k) pts[np][k] = g->wp[d][k] + clip->joints[d].end_offset[k];
            np++;
        }
        if (!has_child && d != j) memcpy(pts[np++], g->wp[d], sizeof pts[0]);
        for (int i = 0; i < np; ++i) {
            float dv[3];
            sub3(pts[i], g->wp[j], dv);
            float score = pick == 0 ? len3(dv) : pts[i][1];
            if (len3(dv) > 1e-6f && score > best) best = score, memcpy(out, pts[i], sizeof pts[0]), found = 1;
        }
    }
    return found;
}

/* The source's bind character frame: left from the hips, up +Y, forward = left x up. */
static void char_frame(const bind_geom* g, const rc_skeleton_map* m, float left[3], float up[3], float fwd[3])
{
    up[0] = 0, up[1] = 1, up[2] = 0;
    sub3(g->wp[m->joint[RC_BODY_L_THIGH]], g->wp[m->joint[RC_BODY_R_THIGH]], left);
    left[1] = 0.0f;
    if (!norm3(left)) left[0] = 1, left[1] = 0, left[2] = 0;
    cross3(left, up, fwd);
}

/* The point a limb body points at in the bind pose (the next mapped joint, or its end). */
static void toe_point(const rc_clip* clip, const bind_geom* g, const rc_skeleton_map* m, int left, float out[3])
{
    int32_t foot = m->joint[left ? RC_BODY_L_FOOT : RC_BODY_R_FOOT];
    int32_t toe = m->joint[left ? RC_SLOT_L_TOE : RC_SLOT_R_TOE];
    if (toe >= 0 && rc_skeleton_is_descendant(clip, toe, foot)) {
        if (!end_point(clip, g, toe, 0, out)) memcpy(out, g->wp[toe], sizeof(float) * 3);
    } else if (!end_point(clip, g, foot, 0, out)) {
        memcpy(out, g->wp[foot], sizeof(float) * 3);
        out[2] += 0.1f;
    }
}

static void hand_point(const rc_clip* clip, const bind_geom* g, const rc_skeleton_map* m, int left, float out[3])
{
    int32_t fore = m->joint[left ? RC_BODY_L_FOREARM : RC_BODY_R_FOREARM];
    int32_t hand = m->joint[left ? RC_SLOT_L_HAND : RC_SLOT_R_HAND];
    if (hand >= 0 && rc_skeleton_is_descendant(clip, hand, fore) && hand != fore) memcpy(out, g->wp[hand], sizeof(float) * 3);
    else if (!end_point(clip, g, fore, 0, out)) memcpy(out, g->wp[fore], sizeof(float) * 3), out[1] -= 0.1f;
}

static float dist(const float a[3], const float b[3])
{
    float d[3];
    sub3(a, b, d);
    return len3(d);
}

int rc_retarget_fit(const rc_clip* clip, const rc_skeleton_map* m, rc_proportions* o, float* out_height, char* why,
                    int why_size)
{
    if (!rc_skeleton_map_check(clip, m, why, why_size)) return 0;
    bind_geom g;
    if (!bind_init(clip, &g)) {
        snprintf(why, (size_t)why_size, "out of memory");
        return 0;
    }
    float(*wp)[3] = g.wp;
    const int32_t* J = m->joint;
    float left[3], up[3], fwd[3];
    char_frame(&g, m, left, up, fwd);
    memset(o, 0, sizeof *o);

    o->thigh = 0.5f * (dist(wp[J[RC_BODY_L_SHIN]], wp[J[RC_BODY_L_THIGH]]) + dist(wp[J[RC_BODY_R_SHIN]], wp[J[RC_BODY_R_THIGH]]));
    o->shin = 0.5f * (dist(wp[J[RC_BODY_L_FOOT]], wp[J[RC_BODY_L_SHIN]]) + dist(wp[J[RC_BODY_R_FOOT]], wp[J[RC_BODY_R_SHIN]]));
    /* The foot: ankle to toe tip along the ground is the part in front of the ankle; the heel
     * behind it is not in a BVH, so it takes the built-in model's ratio (heel = front / 3). */
    float front = 0.0f, drop = 0.0f;
    for (int s = 0; s < 2; ++s) {
        float tip[3], d[3];
        int32_t ankle = J[s == 0 ? RC_BODY_L_FOOT : RC_BODY_R_FOOT];
        toe_point(clip, &g, m, s == 0, tip);
        sub3(tip, wp[ankle], d);
        front += 0.5f * sqrtf(dot3(d, fwd) * dot3(d, fwd) + dot3(d, left) * dot3(d, left));
        drop += 0.5f * (wp[ankle][1] - tip[1]);
    }
    if (front < 0.01f) front = 0.01f;
    /* Ankle height: the ankle's drop to the toe tip plus the tip's own thickness above the sole,
     * taken as a fifth of the front foot (CMU toe joints sit 3-5 cm over the floor). */
    o->ankle_height = (drop > 0.0f ? drop : 0.0f) + 0.2f * front;
    o->heel = front / 3.0f;
    o->foot_length = front + o->heel;
    o->foot_width = o->foot_length * (0.055f / 0.152f);
    o->pelvis_height = o->thigh + o->shin + o->ankle_height;
    o->hip_width = dist(wp[J[RC_BODY_L_THIGH]], wp[J[RC_BODY_R_THIGH]]);

    o->shoulder_width = dist(wp[J[RC_BODY_L_UPPER_ARM]], wp[J[RC_BODY_R_UPPER_ARM]]);
    o->upper_arm = 0.5f * (dist(wp[J[RC_BODY_L_FOREARM]], wp[J[RC_BODY_L_UPPER_ARM]]) +
                           dist(wp[J[RC_BODY_R_FOREARM]], wp[J[RC_BODY_R_UPPER_ARM]]));
    float fore = 0.0f;
    for (int s = 0; s < 2; ++s) {
        int32_t elbow = J[s == 0 ? RC_BODY_L_FOREARM : RC_BODY_R_FOREARM];
        float wrist[3], tip[3];
        hand_point(clip, &g, m, s == 0, wrist);
        float bone = dist(wrist, wp[elbow]);
        /* The ragdoll forearm ends at the finger tips. BVH hands are often stubs: at least half
         * the forearm bone (a human hand is ~0.75 of it). */
        int32_t hand = J[s == 0 ? RC_SLOT_L_HAND : RC_SLOT_R_HAND];
        float hand_len = 0.0f;
        if (hand >= 0 && end_point(clip, &g, hand, 0, tip)) hand_len = dist(tip, wrist);
        if (hand_len < 0.5f * bone) hand_len = 0.5f * bone;
        fore += 0.5f * (bone + hand_len);
    }
    o->forearm = fore;

    /* Trunk heights above the hip joints. The neck joint sits a little above the shoulders;
     * the built-in model's ratios split the trunk into pelvis, abdomen and chest. */
    float hip_y = 0.5f * (wp[J[RC_BODY_L_THIGH]][1] + wp[J[RC_BODY_R_THIGH]][1]);
    float sh_y = 0.5f * (wp[J[RC_BODY_L_UPPER_ARM]][1] + wp[J[RC_BODY_R_UPPER_ARM]][1]);
    float top[3];
    int32_t head = J[RC_BODY_HEAD];
    if (!end_point(clip, &g, head, 1, top) || top[1] <= wp[head][1]) {
        memcpy(top, wp[head], sizeof top);
        top[1] += 0.5f * (wp[head][1] - sh_y > 0.05f ? wp[head][1] - sh_y : 0.1f);
    }
    float above_sh = top[1] - sh_y;
    if (above_sh < 0.05f) above_sh = 0.05f;
    o->shoulder_drop = 0.176f * above_sh; /* 0.032 / (0.032 + 0.150) of the built-in model */
    o->neck_head = above_sh - o->shoulder_drop;
    float trunk = sh_y + o->shoulder_drop - hip_y;
    if (trunk < 0.1f) trunk = 0.1f;
    o->pelvis_depth = trunk * (5.0f / 32.0f);
    o->abdomen = trunk * (10.0f / 32.0f);
    o->chest = trunk * (17.0f / 32.0f);
    *out_height = o->pelvis_height + (top[1] - hip_y);
    free(g.wp);

    if (!rc_humanoid_check_proportions(o, why, why_size)) return 0;
    if (!(*out_height >= 0.5f && *out_height <= 3.0f)) {
        snprintf(why, (size_t)why_size, "fitted height %g m is not in [0.5, 3] (is the load scale right?)", (double)*out_height);
        return 0;
    }
    return 1;
}

/* ---------------------------------------------------------------------------------------------
 * Bind-frame corrections
 * ------------------------------------------------------------------------------------------- */

/* Rotation matrix (rows r, columns c) to a unit quaternion. */
static void mat_to_quat(float m[3][3], float q[4])
{
    float tr = m[0][0] + m[1][1] + m[2][2];
    if (tr > 0.0f) {
        float s = sqrtf(tr + 1.0f) * 2.0f;
        q[3] = 0.25f * s, q[0] = (m[2][1] - m[1][2]) / s, q[1] = (m[0][2] - m[2][0]) / s, q[2] = (m[1][0] - m[0][1]) / s;
    } else if (m[0][0] > m[1][1] && m[0][0] > m[2][2]) {
        float s = sqrtf(1.0f + m[0][0] - m[1][1] - m[2][2]) * 2.0f;
        q[3] = (m[2][1] - m[1][2]) / s, q[0] = 0.25f * s, q[1] = (m[0][1] + m[1][0]) / s, q[2] = (m[0][2] + m[2][0]) / s;
    } else if (m[1][1] > m[2][2]) {
        float s = sqrtf(1.0f + m[1][1] - m[0][0] - m[2][2]) * 2.0f;
        q[3] = (m[0][2] - m[2][0]) / s, q[0] = (m[0][1] + m[1][0]) / s, q[1] = 0.25f * s, q[2] = (m[1][2] + m[2][1]) / s;
    } else {
        float s = sqrtf(1.0f + m[2][2] - m[0][0] - m[1][1]) * 2.0f;
        q[3] = (m[1][0] - m[0][1]) / s, q[0] = (m[0][2] + m[2][0]) / s, q[1] = (m[1][2] + m[2][1]) / s, q[2] = 0.25f * s;
    }
    rc_quat_normalize_checked(q);
}

/* Orthonormal frame with columns (p, s, p x s), s from axis made perpendicular to p. */
static void frame_of(const float p[3], const float axis[3], float f[3][3])
{
    float s[3] = {axis[0], axis[1], axis[2]}, t[3];
    float d = dot3(s, p);
    for (int k = 0; k < 3; ++k) s[k] -= d * p[k];
    norm3(s);
    cross3(p, s, t);
    for (int r = 0; r < 3; ++r) f[r][0] = p[r], f[r][1] = s[r], f[r][2] = t[r];
}

/* corr = F_src F_rag^T: takes the ragdoll bone's bind frame to the source bone's bind frame. The
 * frames share the bone direction and one character axis (the one least parallel to it). */
static void correction(const float p_rag[3], const float p_src[3], const float src_axes[3][3], float q[4])
{
    static const float rag_axes[3][3] = {{1, 0, 0}, {0, 1, 0}, {0, 0, 1}};
    int best = 0;
    float best_v = 2.0f;
    for (int k = 0; k < 3; ++k) {
        float a = fabsf(dot3(p_rag, rag_axes[k])), b = fabsf(dot3(p_src, src_axes[k]));
        float v = a > b ? a : b;
        if (v < best_v - 1e-4f) best_v = v, best = k;
    }
    float fr[3][3], fs[3][3], m[3][3];
    frame_of(p_rag, rag_axes[best], fr);
    frame_of(p_src, src_axes[best], fs);
    for (int r = 0; r < 3; ++r)
        for (int c = 0; c < 3; ++c) m[r][c] = fs[r][0] * fr[c][0] + fs[r][1] * fr[c][1] + fs[r][2] * fr[c][2];
    mat_to_quat(m, q);
}

/* The flat foot of a BVH is not its bind pose: CMU's ankle-to-toe bone is level in the bind but
 * points 15-55 deg down when the foot stands flat. So the foot's correction is calibrated on the
 * frames where the foot is in contact: there, the ragdoll's foot is flat (up = +Y) and points
 * along the source foot's horizontal direction. seg is the ankle-to-toe bind direction. Returns 1
 * and writes the correction, or 0 when the clip has no contact frames for that foot. */
static int foot_from_stance(const rc_clip* clip, const rc_skeleton_map* m, int side, const float seg[3], float corr[4])
{
    if (!clip->contacts || clip->frame_count == 0) return 0;
    const int32_t foot = m->joint[side == 0 ? RC_BODY_L_FOOT : RC_BODY_R_FOOT];
    const int32_t n = clip->joint_count;
    float(*q)[4] = (float(*)[4])malloc((size_t)n * sizeof *q);
    float(*p)[3] = (float(*)[3])malloc((size_t)n * sizeof *p);
    float(*wq)[4] = (float(*)[4])malloc((size_t)n * sizeof *wq);
    float(*wp)[3] = (float(*)[3])malloc((size_t)n * sizeof *wp);
    int used = 0;
    float acc_f[3] = {0, 0, 0}, acc_u[3] = {0, 0, 0};
    /* Only frames where the character stands: the hips at least 60% of the leg above the ankle.
     * A contact flag alone also marks a foot lying still on the ground after a fall (a recorded
     * ragdoll), which is not flat. */
    const int32_t hip = m->joint[side == 0 ? RC_BODY_L_THIGH : RC_BODY_R_THIGH];
    const int32_t knee = m->joint[side == 0 ? RC_BODY_L_SHIN : RC_BODY_R_SHIN];
    float(*fa)[3] = NULL, (*fu)[3] = NULL;
    int32_t cap = 0;
    if (q && p && wq && wp) {
        rc_clip_bind_positions(clip, wp);
        const float leg = dist(wp[hip], wp[knee]) + dist(wp[knee], wp[foot]);
        int32_t first = rc_clip_has_reference_frame(clip) ? 1 : 0;
        int32_t stride = clip->frame_count / 2000 + 1; /* a bounded cost on long clips */
        cap = (clip->frame_count - first) / stride + 1;
        fa = (float(*)[3])malloc((size_t)cap * sizeof *fa);
        fu = (float(*)[3])malloc((size_t)cap * sizeof *fu);
        for (int32_t f = first; fa && fu && f < clip->frame_count && used < cap; f += stride) {
            if (clip->contacts[2 * f + side] != RC_CONTACT_ON) continue;
            const float* row = clip->data + (size_t)f * (size_t)clip->channel_count;
            for (int32_t j = 0; j < n; ++j) rc_clip_joint_local(clip, row, j, q[j], p[j]);
            rc_clip_fk(clip, (const float(*)[4])q, (const float(*)[3])p, wq, wp);
            if (wp[hip][1] - wp[foot][1] < 0.6f * leg) continue;
            float w[3], inv[4], h[3], upv[3] = {0, 1, 0};
            rc_qrot(wq[foot], seg, w);
            h[0] = w[0], h[1] = 0.0f, h[2] = w[2];
            if (!norm3(h)) continue;
            rc_qconj(wq[foot], inv);
            rc_qrot(inv, h, fa[used]);   /* the flat forward direction, in the foot's bind frame */
            rc_qrot(inv, upv, fu[used]); /* and the world's up */
            for (int k = 0; k < 3; ++k) acc_f[k] += fa[used][k], acc_u[k] += fu[used][k];
            used++;
        }
    }
    /* Then again without the outliers (a foot on its edge or toes): frames whose up is more than
     * 25 deg from the mean. */
    if (used >= 3 && norm3(acc_u) && norm3(acc_f)) {
        float mu[3] = {acc_u[0], acc_u[1], acc_u[2]};
        int kept = 0;
        memset(acc_f, 0, sizeof acc_f), memset(acc_u, 0, sizeof acc_u);
        for (int i = 0; i < used; ++i) {
            if (dot3(fu[i], mu) < 0.906f) continue;
            for (int k = 0; k < 3; ++k) acc_f[k] += fa[i][k], acc_u[k] += fu[i][k];
            kept++;
        }
        used = kept;
    }
    free(q), free(p), free(wq), free(wp), free(fa), free(fu);
    if (used < 3 || !norm3(acc_f) || !norm3(acc_u)) return 0;
    /* corr maps the ragdoll foot frame (forward +Z, up +Y) to (acc_f, acc_u). */
    float fr[3][3], fs[3][3], mm[3][3];
    const float z[3] = {0, 0, 1}, y[3] = {0, 1, 0};
    frame_of(z, y, fr);
    frame_of(acc_f, acc_u, fs);
    for (int r = 0; r < 3; ++r)
        for (int c = 0; c < 3; ++c) mm[r][c] = fs[r][0] * fr[c][0] + fs[r][1] * fr[c][1] + fs[r][2] * fr[c][2];
    mat_to_quat(mm, corr);
    return 1;
}

/* The limbs: root joint (2 DOF), its body, then the middle hinge drives body upper + 1. */
static const struct { int32_t joint, upper; } k_limbs[4] = {
    {RC_JOINT_L_HIP, RC_BODY_L_THIGH}, {RC_JOINT_R_HIP, RC_BODY_R_THIGH},
    {RC_JOINT_L_SHOULDER, RC_BODY_L_UPPER_ARM}, {RC_JOINT_R_SHOULDER, RC_BODY_R_UPPER_ARM}};

void rc_retarget_prepare(const rc_clip* clip, const rc_skeleton_map* m, float target_height,
                         const rc_proportions* target, rc_retarget* rt)
{
    memset(rt, 0, sizeof *rt);
    if (!rc_retarget_fit(clip, m, &rt->src_dims, &rt->src_height, rt->why, (int)sizeof rt->why)) return;
    if (target_height > 0.0f) {
        rt->height = target_height;
        rc_humanoid_resolve_proportions(target_height, target, &rt->dims);
        if (!rc_humanoid_check_proportions(&rt->dims, rt->why, (int)sizeof rt->why)) return;
    } else {
        rt->height = rt->src_height;
        rt->dims = rt->src_dims;
    }
    rc_humanoid_build(rt->height, 70.0f, &rt->dims, &rt->desc);
    rt->pelvis_offset[0] = rt->desc.bodies[RC_BODY_PELVIS].center[0];
    rt->pelvis_offset[1] = rt->desc.bodies[RC_BODY_PELVIS].center[1] - rt->dims.pelvis_height;
    rt->pelvis_offset[2] = rt->desc.bodies[RC_BODY_PELVIS].center[2];
    rt->scale = rt->dims.pelvis_height / rt->src_dims.pelvis_height;

    bind_geom g;
    if (!bind_init(clip, &g)) {
        snprintf(rt->why, sizeof rt->why, "out of memory");
        return;
    }
    const int32_t* J = m->joint;
    float left[3], up[3], fwd[3], axes[3][3];
    char_frame(&g, m, left, up, fwd);
    memcpy(axes[0], left, sizeof left), memcpy(axes[1], up, sizeof up), memcpy(axes[2], fwd, sizeof fwd);
    for (int b = 0; b < RC_BODY_COUNT; ++b) {
        float pr[3] = {0, 0, 0}, ps[3] = {0, 0, 0}, tip[3];
        switch (b) {
        case RC_BODY_PELVIS:
            pr[0] = 1.0f;
            memcpy(ps, left, sizeof ps);
            break;
        case RC_BODY_ABDOMEN: pr[1] = 1.0f, sub3(g.wp[J[RC_BODY_CHEST]], g.wp[J[b]], ps); break;
        case RC_BODY_CHEST: {
            /* Towards the neck's base when the rig has one a real segment above the chest joint
             * (CMU's Neck sits on Spine1), else towards the head joint. */
            int32_t neck = J[RC_SLOT_NECK];
            int use_neck = neck >= 0 && rc_skeleton_is_descendant(clip, neck, J[b]) &&
                           rc_skeleton_is_descendant(clip, J[RC_BODY_HEAD], neck) && dist(g.wp[neck], g.wp[J[b]]) > 0.02f;
            pr[1] = 1.0f, sub3(g.wp[use_neck ? neck : J[RC_BODY_HEAD]], g.wp[J[b]], ps);
            break;
        }
        case RC_BODY_HEAD:
            pr[1] = 1.0f;
            if (end_point(clip, &g, J[b], 1, tip)) sub3(tip, g.wp[J[b]], ps);
            break;
        case RC_BODY_L_UPPER_ARM:
        case RC_BODY_R_UPPER_ARM:
        case RC_BODY_L_THIGH:
        case RC_BODY_R_THIGH:
        case RC_BODY_L_SHIN:
        case RC_BODY_R_SHIN: pr[1] = -1.0f, sub3(g.wp[J[b + 1]], g.wp[J[b]], ps); break;
        case RC_BODY_L_FOREARM:
        case RC_BODY_R_FOREARM:
            pr[1] = -1.0f;
            hand_point(clip, &g, m, b == RC_BODY_L_FOREARM, tip);
            sub3(tip, g.wp[J[b]], ps);
            break;
        default: /* feet: flat on the ground, pointing along the toes */
            pr[2] = 1.0f;
            toe_point(clip, &g, m, b == RC_BODY_L_FOOT, tip);
            sub3(tip, g.wp[J[b]], ps);
            if (foot_from_stance(clip, m, b == RC_BODY_L_FOOT ? 0 : 1, ps, rt->corr[b])) continue;
            ps[1] = 0.0f;
            break;
        }
        if (!norm3(ps)) /* a zero-length bone: assume it is already where the ragdoll's is */
            for (int k = 0; k < 3; ++k) ps[k] = pr[0] * left[k] + pr[1] * up[k] + pr[2] * fwd[k];
        correction(pr, ps, (const float(*)[3])axes, rt->corr[b]);
    }
    /* The limbs placed by their ends (see rc_retarget). The solver assumes the built-in axes: the
     * root joint about +X then +-Z, the middle hinge about +-X, the bones along -Y. */
    for (int l = 0; l < 4; ++l) {
        const rc_joint_desc* jr = &rt->desc.joints[k_limbs[l].joint];
        const rc_joint_desc* jm = &rt->desc.joints[k_limbs[l].joint + 1];
        int32_t su = J[k_limbs[l].upper], sm = J[k_limbs[l].upper + 1], se;
        if (l < 2) {
            se = J[k_limbs[l].upper + 2];
        } else {
            se = J[l == 2 ? RC_SLOT_L_HAND : RC_SLOT_R_HAND];
            if (se < 0 || se == sm || !rc_skeleton_is_descendant(clip, se, sm)) se = -1;
        }
        rt->limb_end[l] = se;
        if (se < 0) continue;
        float a = dist(g.wp[sm], g.wp[su]), c = dist(g.wp[se], g.wp[sm]);
        int axes_ok = jr->dof == 2 && jm->dof == 1 && jr->axis1[0] == 1.0f && jr->axis1[1] == 0.0f && jr->axis1[2] == 0.0f &&
                      jr->axis2[0] == 0.0f && jr->axis2[1] == 0.0f && fabsf(jr->axis2[2]) == 1.0f && fabsf(jm->axis1[0]) == 1.0f &&
                      jm->axis1[1] == 0.0f && jm->axis1[2] == 0.0f;
        if (!(a > 1e-4f && c > 1e-4f) || !axes_ok) continue;
        rt->limb_src_len[l][0] = a, rt->limb_src_len[l][1] = c;
        if (l < 2) {
            rt->limb_len[l][0] = rt->dims.thigh, rt->limb_len[l][1] = rt->dims.shin;
        } else {
            /* The ragdoll's forearm runs to the finger tips: its wrist is the point that divides
             * the arm as the source's wrist does, so the elbow and the wrist line up with the
             * source's where the joints allow. */
            rt->limb_len[l][0] = rt->dims.upper_arm, rt->limb_len[l][1] = rt->dims.upper_arm * c / a;
        }
        rt->limb_ok[l] = 1;
    }
    free(g.wp);
    rt->ready = 1;
}

/* ---------------------------------------------------------------------------------------------
 * Source -> ragdoll
 * ------------------------------------------------------------------------------------------- */

static float wrap_pi(float a)
{
    while (a > PI_F) a -= 2.0f * PI_F;
    while (a <= -PI_F) a += 2.0f * PI_F;
    return a;
}

static float excess(float a, float lo, float hi) { return a < lo ? lo - a : (a > hi ? a - hi : 0.0f); }

static int limb_of_joint(const rc_retarget* rt, int32_t j)
{
    for (int l = 0; l < 4; ++l)
        if (k_limbs[l].joint == j) return rt->limb_ok[l] ? l : -1;
    return -1;
}

/* The limb's bone vector from its root joint to its end in the root body's bind frame, for a
 * middle hinge angle k: (0, -len0, 0) + R(hinge axis, k) (0, -len1, 0). */
static void limb_vector(const rc_joint_desc* jm, const float len[2], float k, float u[3])
{
    float qk[4], down[3] = {0.0f, -len[1], 0.0f}, s[3];
    rc_quat_axis_angle(jm->axis1, k, qk);
    rc_qrot(qk, down, s);
    u[0] = s[0], u[1] = s[1] - len[0], u[2] = s[2];
}

/* Places limb l: the middle hinge takes the source's bend (the angle between its two bones), and
 * the root joint's two angles turn the limb's root-to-end vector onto the source's root-to-end
 * direction. That is exact (no twist is needed to aim a vector with X then Z): R_x(t1) R_z(b) u =
 * v gives sin b = -v_x / u_y (u_x = 0), then t1 from the angles in the y-z plane. Of the two
 * solutions (b, pi - b) the one within Table 1 (or nearest to it) is used. Writes both joints,
 * their errors and the bodies' projected world rotations; returns 0 (nothing written) for
 * degenerate input, leaving the limb to the plain projection. */
static int limb_place(const rc_skeleton_map* m, const rc_retarget* rt, int l, const float (*wp)[3], float P[RC_BODY_COUNT][4],
                      float R[RC_BODY_COUNT][4], rc_pose* out, float err[RC_JOINT_COUNT])
{
    const int32_t jr_i = k_limbs[l].joint, up = k_limbs[l].upper, p = rc_body_parents[up];
    const rc_joint_desc* jr = &rt->desc.joints[jr_i];
    const rc_joint_desc* jm = &rt->desc.joints[jr_i + 1];
    const int32_t su = m->joint[up], sm = m->joint[up + 1], se = rt->limb_end[l];
    float d1[3], d2[3], dir[3], cr[3];
    sub3(wp[sm], wp[su], d1);
    sub3(wp[se], wp[sm], d2);
    sub3(wp[se], wp[su], dir);
    if (!norm3(d1) || !norm3(d2) || !norm3(dir)) return 0;
    cross3(d1, d2, cr);
    /* The bend, signed about the hinge axis as the source's upper bone carries it (a knee
     * bent the wrong way is over-extended: the stop holds it straight). */
    float hinge[3];
    rc_qrot(R[up], jm->axis1, hinge);
    float k = atan2f(len3(cr), dot3(d1, d2));
    if (dot3(cr, hinge) < 0.0f) k = -k;
    if (k < jm->lo[0]) k = jm->lo[0];
    if (k > jm->hi[0]) k = jm->hi[0];
    float u[3], v[3], inv[4];
    limb_vector(jm, rt->limb_len[l], k, u);
    if (!(fabsf(u[1]) > 1e-6f)) return 0;
    rc_qconj(P[p], inv);
    rc_qrot(inv, dir, v);
    float d = len3(u);
    for (int i = 0; i < 3; ++i) v[i] *= d;
    float sb = -v[0] / u[1];
    if (sb > 1.0f) sb = 1.0f;
    if (sb < -1.0f) sb = -1.0f;
    const float sigma = jr->axis2[2];
    float best_t1 = 0.0f, best_t2 = 0.0f, best_x = 1e30f, best_n = 1e30f;
    float qsrc[4], t1g, t2g;
    rc_qmul(inv, R[up], qsrc);
    rc_joint_decompose(qsrc, jr->axis1, jr->axis2, &t1g, &t2g);
    for (int branch = 0; branch < 2; ++branch) {
        float b = branch == 0 ? asinf(sb) : wrap_pi(PI_F - asinf(sb));
        float wy = u[1] * cosf(b), wz = u[2];
        float t1 = (fabsf(v[1]) + fabsf(v[2]) > 1e-7f && fabsf(wy) + fabsf(wz) > 1e-7f) ? wrap_pi(atan2f(v[2], v[1]) - atan2f(wz, wy))
                                                                                        : 0.0f;
        float t2 = wrap_pi(sigma * b);
        float x = excess(t1, jr->lo[0], jr->hi[0]) + excess(t2, jr->lo[1], jr->hi[1]);
        float n = fabsf(t1) + fabsf(t2);
        if (x < best_x - 1e-6f || (fabsf(x - best_x) <= 1e-6f && n < best_n)) best_x = x, best_n = n, best_t1 = t1, best_t2 = t2;
    }
    /* Near the first axis (an arm straight out sideways) the first angle only twists the limb
     * about its own line and is not fixed by the direction: there it comes from the plain
     * projection of the source rotation, and the second angle is solved again for it. */
    float rho = sqrtf(v[1] * v[1] + v[2] * v[2]) / d;
    float wdir = rho >= 0.25f ? 1.0f : (rho <= 0.05f ? 0.0f : (rho - 0.05f) / 0.2f);
    if (wdir < 1.0f) {
        wdir = wdir * wdir * (3.0f - 2.0f * wdir);
        best_t1 = wrap_pi(t1g + wdir * wrap_pi(best_t1 - t1g));
        float qx[4], vv[3];
        rc_quat_axis_angle(jr->axis1, -best_t1, qx);
        rc_qrot(qx, v, vv); /* R_z(b) u should be vv: the angle from u to vv in the x-y plane */
        best_t2 = wrap_pi(sigma * (atan2f(vv[1], vv[0]) - atan2f(u[1], u[0])));
    }
    if (best_t1 < jr->lo[0]) best_t1 = jr->lo[0];
    if (best_t1 > jr->hi[0]) best_t1 = jr->hi[0];
    if (best_t2 < jr->lo[1]) best_t2 = jr->lo[1];
    if (best_t2 > jr->hi[1]) best_t2 = jr->hi[1];
    float proj[4], q[4], pk[4];
    rc_joint_compose(jr->axis1, jr->axis2, best_t1, best_t2, proj);
    err[jr_i] = rc_quat_angle_between(proj, qsrc);
    memcpy(out->joint_rotations[jr_i], proj, sizeof proj);
    rc_qmul(P[p], proj, P[up]);
    rc_joint_compose(jm->axis1, NULL, k, 0.0f, pk);
    /* The hinge's own error: against the source's lower bone relative to its upper bone (the
     * turn of the limb's plane that the root joint made is in the root joint's error). */
    rc_qconj(R[up], inv);
    rc_qmul(inv, R[up + 1], q);
    err[jr_i + 1] = rc_quat_angle_between(pk, q);
    memcpy(out->joint_rotations[jr_i + 1], pk, sizeof pk);
    rc_qmul(P[up], pk, P[up + 1]);
    return 1;
}

void rc_retarget_to_pose(const rc_clip* clip, const rc_skeleton_map* m, const rc_retarget* rt,
                         const float (*wq)[4], const float (*wp)[3], rc_pose* out, float err[RC_JOINT_COUNT])
{
    (void)clip;
    float R[RC_BODY_COUNT][4], P[RC_BODY_COUNT][4];
    for (int b = 0; b < RC_BODY_COUNT; ++b) {
        rc_qmul(wq[m->joint[b]], rt->corr[b], R[b]);
        rc_quat_normalize_checked(R[b]);
    }
    memcpy(out->root_rotation, R[0], sizeof R[0]);
    float off[3];
    rc_qrot(R[0], rt->pelvis_offset, off);
    for (int k = 0; k < 3; ++k)
        out->root_position[k] = rt->scale * 0.5f * (wp[m->joint[RC_BODY_L_THIGH]][k] + wp[m->joint[RC_BODY_R_THIGH]][k]) + off[k];
    /* Joint by joint down the tree, each relative to the parent as projected, so one joint's
     * lost DOF is not passed on to the bodies below it. */
    memcpy(P[0], R[0], sizeof R[0]);
    for (int j = 0; j < RC_JOINT_COUNT; ++j) {
        const rc_joint_desc* jd = &rt->desc.joints[j];
        int c = j + 1, p = rc_body_parents[c];
        float inv[4], q[4], t1, t2, proj[4];
        rc_qconj(P[p], inv);
        rc_qmul(inv, R[c], q);
        int l = limb_of_joint(rt, j);
        if (l >= 0 && limb_place(m, rt, l, wp, P, R, out, err)) {
            j++; /* the middle hinge is placed too */
            continue;
        }
        const float* a2 = jd->dof == 2 ? jd->axis2 : NULL;
        rc_joint_decompose(q, jd->axis1, a2, &t1, &t2);
        if (t1 < jd->lo[0]) t1 = jd->lo[0];
        if (t1 > jd->hi[0]) t1 = jd->hi[0];
        if (a2) {
            if (t2 < jd->lo[1]) t2 = jd->lo[1];
            if (t2 > jd->hi[1]) t2 = jd->hi[1];
        }
        rc_joint_compose(jd->axis1, a2, t1, a2 ? t2 : 0.0f, proj);
        err[j] = rc_quat_angle_between(proj, q);
        memcpy(out->joint_rotations[j], proj, sizeof proj);
        rc_qmul(P[p], proj, P[c]);
    }
}

/* ---------------------------------------------------------------------------------------------
 * Ragdoll -> source
 * ------------------------------------------------------------------------------------------- */

void rc_retarget_from_pose(const rc_clip* clip, const rc_skeleton_map* m, const rc_retarget* rt, const rc_pose* pose,
                           float (*lq)[4], float root_translation[3])
{
    float R[RC_BODY_COUNT][4];
    memcpy(R[0], pose->root_rotation, sizeof R[0]);
    if (!rc_quat_normalize_checked(R[0])) R[0][0] = R[0][1] = R[0][2] = 0.0f, R[0][3] = 1.0f;
    for (int j = 0; j < RC_JOINT_COUNT; ++j) {
        float q[4];
        memcpy(q, pose->joint_rotations[j], sizeof q);
        if (!rc_quat_normalize_checked(q)) q[0] = q[1] = q[2] = 0.0f, q[3] = 1.0f;
        rc_qmul(R[rc_body_parents[j + 1]], q, R[j + 1]);
    }
    /* The limbs placed by their ends: the source's bones differ in length from the ragdoll's (and
     * between its sides), so with the same joint rotations its end would land elsewhere. The
     * source limb is turned as a whole (its bend kept) to point its end along the ragdoll's: then
     * rc_retarget_to_pose gives back the same hinge angle and the same root joint angles. */
    for (int l = 0; l < 4; ++l) {
        if (!rt->limb_ok[l]) continue;
        const int32_t up = k_limbs[l].upper;
        float a[3], b[3], rag[3], src[3], dq[4];
        const float r0[3] = {0.0f, -rt->limb_len[l][0], 0.0f}, r1[3] = {0.0f, -rt->limb_len[l][1], 0.0f};
        const float s0[3] = {0.0f, -rt->limb_src_len[l][0], 0.0f}, s1[3] = {0.0f, -rt->limb_src_len[l][1], 0.0f};
        rc_qrot(R[up], r0, a), rc_qrot(R[up + 1], r1, b);
        for (int k = 0; k < 3; ++k) rag[k] = a[k] + b[k];
        rc_qrot(R[up], s0, a), rc_qrot(R[up + 1], s1, b);
        for (int k = 0; k < 3; ++k) src[k] = a[k] + b[k];
        cross3(src, rag, dq);
        dq[3] = len3(src) * len3(rag) + dot3(src, rag);
        if (!rc_quat_normalize_checked(dq) || dq[3] < 0.5f) continue;
        rc_qmul(dq, R[up], R[up]);
        rc_qmul(dq, R[up + 1], R[up + 1]);
    }
    const int32_t n = clip->joint_count;
    float(*W)[4] = (float(*)[4])malloc((size_t)n * sizeof *W);
    float(*P)[3] = (float(*)[3])malloc((size_t)n * sizeof *P);
    if (!W || !P) { /* identity pose rather than nothing */
        for (int32_t j = 0; j < n; ++j) lq[j][0] = lq[j][1] = lq[j][2] = 0.0f, lq[j][3] = 1.0f;
        memset(root_translation, 0, 3 * sizeof(float));
        free(W), free(P);
        return;
    }
    for (int32_t j = 0; j < n; ++j) {
        int32_t pa = clip->joints[j].parent;
        float ident[4] = {0, 0, 0, 1};
        const float* pw = pa >= 0 ? W[pa] : ident;
        int body = -1;
        for (int b = 0; b < RC_BODY_COUNT; ++b)
            if (m->joint[b] == j) body = b;
        if (body >= 0) {
            float target[4], ic[4], ip[4];
            rc_qconj(rt->corr[body], ic);
            rc_qmul(R[body], ic, target);
            rc_qconj(pw, ip);
            rc_qmul(ip, target, lq[j]);
            rc_quat_normalize_checked(lq[j]);
        } else {
            lq[j][0] = lq[j][1] = lq[j][2] = 0.0f, lq[j][3] = 1.0f;
        }
        rc_qmul(pw, lq[j], W[j]);
        /* Positions with the root at the origin (joint translations = offsets). */
        if (pa < 0) {
            P[j][0] = P[j][1] = P[j][2] = 0.0f;
        } else {
            float d[3];
            rc_qrot(W[pa], clip->joints[j].offset, d);
            for (int k = 0; k < 3; ++k) P[j][k] = P[pa][k] + d[k];
        }
    }
    float off[3];
    rc_qrot(R[0], rt->pelvis_offset, off);
    for (int k = 0; k < 3; ++k) {
        float hip_world = (pose->root_position[k] - off[k]) / rt->scale;
        float hip_rel = 0.5f * (P[m->joint[RC_BODY_L_THIGH]][k] + P[m->joint[RC_BODY_R_THIGH]][k]);
        root_translation[k] = hip_world - hip_rel;
    }
    free(W), free(P);
}

void rc_quat_to_euler(const float q[4], const int8_t* axes, int32_t count, float out[3])
{
    static const float E[3][3] = {{1, 0, 0}, {0, 1, 0}, {0, 0, 1}};
    out[0] = out[1] = out[2] = 0.0f;
    if (count == 1) {
        out[0] = rc_quat_twist_angle(q, E[axes[0]]);
    } else if (count == 2) {
        float t1, t2;
        rc_joint_decompose(q, E[axes[0]], E[axes[1]], &t1, &t2);
        out[0] = t1, out[1] = t2;
    } else if (count == 3) {
        /* R = R_i(a) R_j(b) R_k(c); s = +1 for an even permutation (xyz, yzx, zxy). In double,
         * and b from atan2 rather than asin: near b = +-90 deg (where a and c turn about nearly
         * the same axis) asin in float loses ~1e-3 rad and the written frame would not read back
         * as the same rotation. */
        int i = axes[0], j = axes[1], k = axes[2];
        double s = ((j - i + 3) % 3 == 1) ? 1.0 : -1.0;
        double x = q[0], y = q[1], z = q[2], w = q[3];
        double n2 = x * x + y * y + z * z + w * w;
        if (n2 > 0.0) {
            double r = 1.0 / sqrt(n2);
            x *= r, y *= r, z *= r, w *= r;
        }
        double mtx[3][3] = {{1 - 2 * (y * y + z * z), 2 * (x * y - z * w), 2 * (x * z + y * w)},
                            {2 * (x * y + z * w), 1 - 2 * (x * x + z * z), 2 * (y * z - x * w)},
                            {2 * (x * z - y * w), 2 * (y * z + x * w), 1 - 2 * (x * x + y * y)}};
        double cb = sqrt(mtx[i][i] * mtx[i][i] + mtx[i][j] * mtx[i][j]);
        out[1] = (float)atan2(s * mtx[i][k], cb);
        if (cb > 1e-7) {
            out[0] = (float)atan2(-s * mtx[j][k], mtx[k][k]);
            out[2] = (float)atan2(-s * mtx[i][j], mtx[i][i]);
        } else { /* gimbal lock: put the whole remaining turn on the first axis */
            float qj[4], inv[4], rest[4];
            rc_quat_axis_angle(E[j], out[1], qj);
            rc_qconj(qj, inv);
            rc_qmul(q, inv, rest);
            out[0] = rc_quat_twist_angle(rest, E[i]);
            out[2] = 0.0f;
        }
    }
}

static float unwrap_deg(float v, float prev)
{
    return v + 360.0f * roundf((prev - v) / 360.0f);
}

void rc_retarget_locals_to_channels(const rc_clip* clip, const float (*lq)[4], const float root_translation[3],
                                    const float* prev_row, float* row)
{
    for (int32_t ji = 0; ji < clip->joint_count; ++ji) {
        const rc_bvh_joint* j = &clip->joints[ji];
        int8_t axes[6];
        int32_t slot[6], nrot = 0;
        for (int32_t k = 0; k < j->channel_count; ++k) {
            int c = j->channels[k];
            if (c <= RC_CH_ZPOS) {
                row[j->first_channel + k] = (j->parent < 0) ? root_translation[c] : j->offset[c];
            } else {
                axes[nrot] = (int8_t)(c - RC_CH_XROT);
                slot[nrot++] = j->first_channel + k;
            }
        }
        if (nrot == 0) continue;
        float e[3];
        rc_quat_to_euler(lq[ji], axes, nrot, e);
        float deg[3] = {(float)(e[0] * RAD2DEG), (float)(e[1] * RAD2DEG), (float)(e[2] * RAD2DEG)};
        if (prev_row) {
            float a[3], b[3], da = 0.0f, db = 0.0f;
            for (int32_t k = 0; k < nrot; ++k) a[k] = unwrap_deg(deg[k], prev_row[slot[k]]), da += fabsf(a[k] - prev_row[slot[k]]);
            memcpy(b, a, sizeof b);
            if (nrot == 3) { /* the other Euler solution (a + 180, 180 - b, c + 180) may be nearer */
                float alt[3] = {deg[0] + 180.0f, 180.0f - deg[1], deg[2] + 180.0f};
                db = 0.0f;
                for (int k = 0; k < 3; ++k) b[k] = unwrap_deg(alt[k], prev_row[slot[k]]), db += fabsf(b[k] - prev_row[slot[k]]);
                if (db < da) memcpy(a, b, sizeof a);
            }
            memcpy(deg, a, sizeof deg);
        }
        for (int32_t k = 0; k < nrot; ++k) row[slot[k]] = deg[k];
    }
}
