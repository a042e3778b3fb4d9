#include "motion/contacts.h"

#include <math.h>
#include <stdlib.h>
#include <string.h>

#include "math/pose_math.h"
#include "motion/clip.h"

int32_t rc_clip_has_reference_frame(const rc_clip* clip)
{
    if (clip->frame_count < 3) return 0;
    int frac[2] = {0, 0};
    for (int f = 0; f < 2; ++f) {
        const float* row = clip->data + (size_t)f * (size_t)clip->channel_count;
        for (int32_t i = 0; i < clip->joint_count; ++i) {
            const rc_bvh_joint* j = &clip->joints[i];
            for (int32_t k = 0; k < j->channel_count; ++k) {
                if (j->channels[k] <= RC_CH_ZPOS) continue;
                float v = row[j->first_channel + k];
                if (fabsf(v - roundf(v)) > 1e-4f) frac[f] = 1;
            }
        }
    }
    return !frac[0] && frac[1];
}

static int cmp_float(const void* a, const void* b)
{
    float x = *(const float*)a, y = *(const float*)b;
    return (x > y) - (x < y);
}

/* Removes runs (of either value) shorter than min_frames, shortest first would be ideal; one pass
 * in order is enough for the few-frame blips mocap produces. The clip's ends are left alone. */
static void remove_short_runs(int8_t* flag, int32_t n, int32_t stride, int32_t first, int32_t min_frames)
{
    if (min_frames <= 1) return;
    int32_t start = first;
    while (start < n) {
        int32_t end = start;
        while (end + 1 < n && flag[(end + 1) * stride] == flag[start * stride]) end++;
        int32_t len = end - start + 1;
        if (len < min_frames && start > first && end < n - 1) {
            int8_t v = flag[(start - 1) * stride];
            for (int32_t f = start; f <= end; ++f) flag[f * stride] = v;
            /* Re-scan from the merged run's beginning. */
            while (start > first && flag[(start - 1) * stride] == v) start--;
            continue;
        }
        start = end + 1;
    }
}

int32_t rc_contacts_detect(rc_clip* clip, const int32_t points[2][2], int32_t first_frame,
                           const rc_contact_params* prm)
{
    const int32_t n = clip->frame_count, nj = clip->joint_count;
    if (!clip->contacts || clip->frame_capacity < n) {
        int8_t* c = (int8_t*)realloc(clip->contacts, (size_t)(clip->frame_capacity > n ? clip->frame_capacity : n) * 2 + 2);
        if (!c) return RC_ERR_OUT_OF_MEMORY;
        clip->contacts = c;
    }
    if (n == 0) return RC_OK;
    if (first_frame < 0 || first_frame >= n) first_frame = 0;
    float(*q)[4] = (float(*)[4])malloc((size_t)nj * sizeof *q);
    float(*p)[3] = (float(*)[3])malloc((size_t)nj * sizeof *p);
    float(*wq)[4] = (float(*)[4])malloc((size_t)nj * sizeof *wq);
    float(*wp)[3] = (float(*)[3])malloc((size_t)nj * sizeof *wp);
    float* pos = (float*)malloc((size_t)n * 4 * 3 * sizeof(float)); /* frame x point x xyz */
    float* sorted = (float*)malloc((size_t)n * sizeof(float));
    int32_t* chain = (int32_t*)malloc((size_t)nj * sizeof(int32_t));
    if (!q || !p || !wq || !wp || !pos || !sorted || !chain) {
        free(q), free(p), free(wq), free(wp), free(pos), free(sorted), free(chain);
        return RC_ERR_OUT_OF_MEMORY;
    }
    /* Only the joints from the root to the four points are needed: the cost per frame is bounded
     * by the hierarchy's depth, not its size (a hostile file with a thousand joints and a
     * million frames must not take minutes). Parents precede children, so the marked joints in
     * index order are a valid forward-kinematics order. */
    int32_t chain_len = 0;
    {
        uint8_t* need = (uint8_t*)calloc((size_t)nj, 1);
        if (!need) {
            free(q), free(p), free(wq), free(wp), free(pos), free(sorted), free(chain);
            return RC_ERR_OUT_OF_MEMORY;
        }
        for (int k = 0; k < 4; ++k)
            for (int32_t j = points[k / 2][k % 2]; j >= 0 && !need[j]; j = clip->joints[j].parent) need[j] = 1;
        for (int32_t j = 0; j < nj; ++j)
            if (need[j]) chain[chain_len++] = j;
        free(need);
    }
    for (int32_t f = 0; f < n; ++f) {
        const float* row = clip->data + (size_t)f * (size_t)clip->channel_count;
        for (int32_t i = 0; i < chain_len; ++i) {
            int32_t j = chain[i], pa = clip->joints[j].parent;
            rc_clip_joint_local(clip, row, j, q[j], p[j]);
            if (pa < 0) {
                memcpy(wq[j], q[j], sizeof wq[j]);
                memcpy(wp[j], p[j], sizeof wp[j]);
            } else {
                float d[3];
                rc_qmul(wq[pa], q[j], wq[j]);
                rc_qrot(wq[pa], p[j], d);
                for (int k = 0; k < 3; ++k) wp[j][k] = wp[pa][k] + d[k];
            }
        }
        for (int k = 0; k < 4; ++k) {
            int32_t j = points[k / 2][k % 2];
            float* dst = pos + ((size_t)f * 4 + (size_t)k) * 3;
            if (j >= 0) memcpy(dst, wp[j], 3 * sizeof(float));
            else memset(dst, 0, 3 * sizeof(float));
        }
    }
    const int32_t m = n - first_frame;
    const float dt = clip->frame_time;
    for (int foot = 0; foot < 2; ++foot) {
        float rest[2] = {0, 0};
        for (int k = 0; k < 2; ++k) {
            if (points[foot][k] < 0) continue;
            /* Resting height: a low percentile of the point's height, robust to a few bad frames. */
            for (int32_t f = 0; f < m; ++f) sorted[f] = pos[((size_t)(f + first_frame) * 4 + (size_t)(foot * 2 + k)) * 3 + 1];
            qsort(sorted, (size_t)m, sizeof(float), cmp_float);
            rest[k] = sorted[(m - 1) / 20];
        }
        int8_t state = RC_CONTACT_OFF;
        for (int32_t f = first_frame; f < n; ++f) {
            int low_slow_on = 0, held = 0;
            for (int k = 0; k < 2; ++k) {
                if (points[foot][k] < 0) continue;
                /* Central differences (one-sided at the ends) so one noisy frame counts half. */
                int32_t a = f > first_frame ? f - 1 : f, b = f + 1 < n ? f + 1 : f;
                float speed = 0.0f;
                if (b > a) {
                    const float* pa = pos + ((size_t)a * 4 + (size_t)(foot * 2 + k)) * 3;
                    const float* pb = pos + ((size_t)b * 4 + (size_t)(foot * 2 + k)) * 3;
                    float dx = pb[0] - pa[0], dy = pb[1] - pa[1], dz = pb[2] - pa[2];
                    speed = sqrtf(dx * dx + dy * dy + dz * dz) / ((float)(b - a) * dt);
                }
                float h = pos[((size_t)f * 4 + (size_t)(foot * 2 + k)) * 3 + 1] - rest[k];
                if (h < prm->height_on && speed < prm->speed_on) low_slow_on = 1;
                if (h < prm->height_off && speed < prm->speed_off) held = 1;
            }
            if (state == RC_CONTACT_OFF && low_slow_on) state = RC_CONTACT_ON;
            else if (state == RC_CONTACT_ON && !held) state = RC_CONTACT_OFF;
            clip->contacts[2 * f + foot] = state;
        }
        remove_short_runs(clip->contacts + foot, n, 2, first_frame, prm->min_frames);
        for (int32_t f = 0; f < first_frame; ++f) clip->contacts[2 * f + foot] = clip->contacts[2 * first_frame + foot];
    }
    free(q), free(p), free(wq), free(wp), free(pos), free(sorted), free(chain);
    return RC_OK;
}
