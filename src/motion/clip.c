#include "motion/clip.h"

#include <math.h>
#include <string.h>

#include "math/pose_math.h"

#define DEG2RAD 0.017453292519943295

void rc_clip_joint_local(const rc_clip* clip, const float* row, int32_t joint, float q[4], float t[3])
{
    static const float axes[3][3] = {{1, 0, 0}, {0, 1, 0}, {0, 0, 1}};
    const rc_bvh_joint* j = &clip->joints[joint];
    q[0] = q[1] = q[2] = 0.0f, q[3] = 1.0f;
    memcpy(t, j->offset, 3 * sizeof(float));
    for (int32_t k = 0; k < j->channel_count; ++k) {
        int c = j->channels[k];
        float v = row[j->first_channel + k];
        if (c <= RC_CH_ZPOS) {
            t[c] = v;
        } else {
            float r[4];
            rc_quat_axis_angle(axes[c - RC_CH_XROT], (float)(v * DEG2RAD), r);
            rc_qmul(q, r, q); /* listed order: the first channel is outermost */
        }
    }
}

void rc_clip_locate(const rc_clip* clip, double t, int32_t loop, int32_t* f0, int32_t* f1, float* alpha,
                    int64_t* cycle)
{
    const int32_t n = clip->frame_count;
    const double ft = clip->frame_time;
    *cycle = 0;
    if (n <= 1) {
        *f0 = *f1 = 0, *alpha = 0.0f;
        return;
    }
    double u = t / ft;
    if (!isfinite(u)) u = 0.0; /* the API bounds t and frame_time; this only keeps the index safe */
    if (loop == RC_CLIP_CLAMP) {
        if (!(u > 0.0)) u = 0.0;
        if (u > (double)(n - 1)) u = (double)(n - 1);
    } else {
        /* fmod is exact, so the phase within the cycle stays in [0, n) however many cycles t is
         * away; the cycle count is only used for a root's travel */
        double c = floor(u / (double)n);
        u = fmod(u, (double)n);
        if (u < 0.0) u += (double)n;
        if (!(u < (double)n)) u = 0.0; /* -tiny + n rounds to n: the next cycle's start */
        *cycle = (c > -9.0e18 && c < 9.0e18) ? (int64_t)c : 0;
    }
    double fl = floor(u);
    double a = u - fl;
    int64_t i0 = (int64_t)fl;
    /* Times within 1e-4 frames of a frame (float rounding of a time, e.g. a float duration) land
     * exactly on it. */
    if (a > 1.0 - 1e-4) i0 += 1, a = 0.0;
    if (a < 1e-4) a = 0.0;
    if (loop == RC_CLIP_CLAMP) {
        if (i0 >= n - 1) i0 = n - 1, a = 0.0;
        if (i0 < 0) i0 = 0;
        *f0 = (int32_t)i0;
        *f1 = (int32_t)(i0 + 1 < n ? i0 + 1 : n - 1);
    } else {
        if (i0 >= n) i0 -= n, *cycle += 1;
        if (i0 < 0 || i0 >= n) i0 = 0;
        *f0 = (int32_t)i0;
        *f1 = (int32_t)((i0 + 1) % n);
    }
    *alpha = (float)a;
}

void rc_clip_cycle_advance(const rc_clip* clip, float out[3])
{
    out[0] = out[1] = out[2] = 0.0f;
    const int32_t n = clip->frame_count;
    if (n < 2) return;
    float q[4], a[3], b[3], c[3];
    rc_clip_joint_local(clip, clip->data, 0, q, a);
    rc_clip_joint_local(clip, clip->data + (size_t)(n - 1) * (size_t)clip->channel_count, 0, q, b);
    rc_clip_joint_local(clip, clip->data + (size_t)(n - 2) * (size_t)clip->channel_count, 0, q, c);
    /* From the first frame to the last, plus the one frame step that wraps last -> first. */
    out[0] = (b[0] - a[0]) + (b[0] - c[0]);
    out[2] = (b[2] - a[2]) + (b[2] - c[2]);
}

void rc_clip_sample_local(const rc_clip* clip, double t, int32_t loop, float (*q)[4], float (*p)[3])
{
    int32_t f0, f1;
    float alpha;
    int64_t cycle;
    rc_clip_locate(clip, t, loop, &f0, &f1, &alpha, &cycle);
    const float* r0 = clip->data + (size_t)f0 * (size_t)clip->channel_count;
    const float* r1 = clip->data + (size_t)f1 * (size_t)clip->channel_count;
    float adv[3] = {0, 0, 0};
    if (loop == RC_CLIP_ADVANCE) rc_clip_cycle_advance(clip, adv);
    for (int32_t j = 0; j < clip->joint_count; ++j) {
        float q0[4], t0[3];
        rc_clip_joint_local(clip, r0, j, q0, t0);
        if (alpha == 0.0f) {
            memcpy(q[j], q0, sizeof q0);
            memcpy(p[j], t0, sizeof t0);
        } else {
            float q1[4], t1[3];
            rc_clip_joint_local(clip, r1, j, q1, t1);
            rc_qslerp(q0, q1, alpha, q[j]);
            if (j == 0 && loop == RC_CLIP_ADVANCE && f1 < f0) /* the next cycle's first frame */
                t1[0] += adv[0], t1[2] += adv[2];
            for (int k = 0; k < 3; ++k) p[j][k] = t0[k] + alpha * (t1[k] - t0[k]);
        }
        if (j == 0 && loop == RC_CLIP_ADVANCE && cycle != 0) {
            p[0][0] += (float)cycle * adv[0];
            p[0][2] += (float)cycle * adv[2];
        }
    }
}

void rc_clip_fk(const rc_clip* clip, const float (*q)[4], const float (*p)[3], float (*wq)[4], float (*wp)[3])
{
    for (int32_t j = 0; j < clip->joint_count; ++j) {
        int32_t pa = clip->joints[j].parent;
        if (pa < 0) {
            memcpy(wq[j], q[j], 4 * sizeof(float));
            memcpy(wp[j], p[j], 3 * sizeof(float));
        } else {
            float d[3];
            rc_qmul(wq[pa], q[j], wq[j]);
            rc_qrot(wq[pa], p[j], d);
            for (int k = 0; k < 3; ++k) wp[j][k] = wp[pa][k] + d[k];
        }
    }
}

void rc_clip_bind_positions(const rc_clip* clip, float (*wp)[3])
{
    for (int32_t j = 0; j < clip->joint_count; ++j) {
        int32_t pa = clip->joints[j].parent;
        for (int k = 0; k < 3; ++k) wp[j][k] = (pa < 0 ? 0.0f : wp[pa][k]) + clip->joints[j].offset[k];
    }
}
