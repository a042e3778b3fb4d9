/* Fuzz target: the BVH loader and everything a loaded motion offers.
 *
 * Input: 16 control bytes, then the BVH text (not NUL-terminated: libFuzzer's buffer is exactly
 * the input, so ASan sees any read past its end). The control bytes choose the load def (scale,
 * first frame, contact thresholds, odd struct sizes, NULL), the sampling times, the target
 * ragdoll, a body remapping, dropped frames and a recording's frame time.
 *
 * Checked on every call: a documented result code, a message with every failure. After RC_OK:
 * every value written is finite, rotations are unit quaternions, contact flags are flags; the
 * clip's structure is consistent (parents precede children, channel ranges inside the frame); a
 * text the motion saves loads again and gives the same frames (bit for bit at scale 1). */
#include "fuzz_common.h"

#define CTRL 16
#define MAX_CHECK_JOINTS 2048

static const float k_scales[16] = {1.0f, 0.056444f, 0.01f, 0.001f, 100.0f, 1e-6f, 1e6f, 2.54f,
                                   0.0f, -1.0f, NAN, INFINITY, 1e-7f, 1e7f, 0.5f, 3.0f};
static const float k_contact[16] = {0.0f, 0.035f, 0.06f, 1.0f, 1.4f, 100.0f, -1.0f, NAN,
                                    INFINITY, 1e-9f, 0.5f, 101.0f, 2.0f, 0.01f, 1e30f, 3.0f};
static const int32_t k_min_frames[8] = {3, 1, 0, 1000, 1001, -1, 2, 50};
static const int32_t k_first[8] = {0, 1, 2, 3, -1, 1000, INT32_MAX, 5};
static const float k_heights[8] = {0.0f, 1.75f, 0.5f, 3.0f, 0.49f, 1.5f, NAN, 1.95f};
static const float k_frame_times[8] = {1.0f / 60.0f, 1e-5f, 60.0f, 0.0f, 1e-20f, 61.0f, NAN, 1.0f / 120.0f};

static float* g_buf;       /* scratch, grown as needed */
static size_t g_buf_cap;

static float* scratch(size_t floats)
{
    if (floats > g_buf_cap) {
        free(g_buf);
        g_buf = (float*)malloc(floats * sizeof(float));
        g_buf_cap = g_buf ? floats : 0;
        if (!g_buf) abort();
    }
    return g_buf;
}

static rc_contact_def contact_def(const uint8_t* c)
{
    rc_contact_def d = rc_default_contact_def();
    if (c[3] % 4 != 0) {
        d.height_on = k_contact[c[4] % 16];
        d.height_off = k_contact[c[4] >> 4];
        d.speed_on = k_contact[c[5] % 16];
        d.speed_off = k_contact[c[5] >> 4];
        d.min_frames = k_min_frames[c[6] % 8];
        if (c[6] >> 7) d.struct_size = (c[6] & 0x40) ? 4u : (uint32_t)sizeof d + 8u;
    }
    return d;
}

/* Structure and raw data of a loaded motion. Returns the channel count. */
static int32_t check_structure(rc_motion_id m, int32_t* out_frames)
{
    int32_t frames = -1, joints = -1, channels = -1;
    float ft = -1.0f, dur = -1.0f;
    CALL(rc_motion_get_frame_count(m, &frames));
    CALL(rc_motion_get_joint_count(m, &joints));
    CALL(rc_motion_get_channel_count(m, &channels));
    CALL(rc_motion_get_frame_time(m, &ft));
    CALL(rc_motion_get_duration(m, &dur));
    FUZZ_ASSERT(frames >= 0 && joints >= 1 && channels >= 0, "frames %d joints %d channels %d", frames, joints, channels);
    FUZZ_ASSERT(isfinite(ft) && ft > 0.0f, "frame time %g", (double)ft);
    FUZZ_ASSERT(isfinite(dur) && dur >= 0.0f, "duration %g", (double)dur);
    int32_t flag = -1;
    CALL(rc_motion_has_reference_frame(m, &flag));
    FUZZ_ASSERT(flag == 0 || flag == 1, "reference flag %d", flag);
    int32_t total = 0;
    for (int32_t j = 0; j < joints && j < MAX_CHECK_JOINTS; ++j) {
        char name[256];
        int32_t len = -1, parent = -2, types[6], n = -1, first = -1;
        int32_t r = CALL(rc_motion_get_joint_name(m, j, name, (int32_t)sizeof name, &len));
        if (r == RC_OK) {
            FUZZ_ASSERT(len >= 0 && (size_t)len == strlen(name), "joint %d: length %d, strlen %zu", j, len, strlen(name));
            FUZZ_ASSERT(len > 0, "joint %d has an empty name", j);
            int32_t found = -1;
            if (CALL(rc_motion_find_joint(m, name, &found)) == RC_OK)
                FUZZ_ASSERT(found >= 0 && found < joints, "find_joint('%s') = %d", name, found);
        } else {
            FUZZ_ASSERT(r == RC_ERR_BUFFER_TOO_SMALL, "get_joint_name %d: %s", j, rc_result_string(r));
        }
        CALL(rc_motion_get_joint_parent(m, j, &parent));
        FUZZ_ASSERT(j == 0 ? parent == -1 : (parent >= 0 && parent < j), "joint %d: parent %d", j, parent);
        float off[3];
        if (CALL(rc_motion_get_joint_offset(m, j, off)) == RC_OK) fuzz_finite(off, 3, "joint offset");
        CALL(rc_motion_get_joint_channels(m, j, types, &n, &first));
        FUZZ_ASSERT(n >= 0 && n <= 6, "joint %d: %d channels", j, n);
        FUZZ_ASSERT(first == total, "joint %d: first channel %d, expected %d", j, first, total);
        for (int k = 0; k < n; ++k) FUZZ_ASSERT(types[k] >= 0 && types[k] <= 5, "channel type %d", types[k]);
        total += n;
    }
    if (joints <= MAX_CHECK_JOINTS) FUZZ_ASSERT(total == channels, "channels add up to %d of %d", total, channels);
    /* first and last frame, and one past the end */
    int32_t n = -1;
    float* v = scratch((size_t)channels + 1);
    const int32_t probe[3] = {0, frames - 1, frames};
    for (int k = 0; k < 3; ++k) {
        if (probe[k] < 0) continue;
        int32_t r = CALL(rc_motion_get_frame(m, probe[k], v, channels, &n));
        if (probe[k] >= frames) {
            FUZZ_ASSERT(r != RC_OK, "get_frame(%d) of %d frames returned RC_OK", probe[k], frames);
        } else if (r == RC_OK) {
            FUZZ_ASSERT(n == channels, "get_frame: %d values of %d", n, channels);
            fuzz_finite(v, n, "frame value");
        }
        int32_t fl[2] = {7, 7};
        if (CALL(rc_motion_get_contacts(m, probe[k], fl)) == RC_OK) {
            fuzz_contact_flag(fl[0], "contact[0]");
            fuzz_contact_flag(fl[1], "contact[1]");
        }
    }
    *out_frames = frames;
    return channels;
}

static void check_sampling(rc_motion_id m, const uint8_t* c, int mapped, rc_pose* out_pose)
{
    int32_t joints = 0;
    float dur = 0.0f;
    CALL(rc_motion_get_joint_count(m, &joints));
    CALL(rc_motion_get_duration(m, &dur));
    float* q = scratch((size_t)joints * 7);
    float* t = q + (size_t)joints * 4;
    const double times[8] = {0.0, (double)dur * 0.5, (double)dur * 1.37, -0.25, 1e8, 1e-300,
                             (double)dur - 1e-9, (double)c[8] * 0.173};
    int have_pose = 0;
    for (int i = 0; i < 8; ++i) {
        if (!((c[9] >> i) & 1) && i > 1) continue;
        for (int32_t loop = RC_LOOP_NONE; loop <= RC_LOOP_ADVANCE; ++loop) {
            int32_t n = -1;
            if (CALL(rc_motion_sample_joints(m, times[i], loop, q, t, joints, &n)) == RC_OK) {
                FUZZ_ASSERT(n == joints, "sample_joints: %d of %d", n, joints);
                for (int32_t j = 0; j < n; ++j) fuzz_unit_quat(q + 4 * j, "sampled joint", j);
                fuzz_finite(t, 3 * n, "sampled translation");
            }
            if (mapped) {
                rc_pose p;
                rc_retarget_error e;
                if (CALL(rc_motion_sample_pose(m, times[i], loop, &p, &e)) == RC_OK) {
                    fuzz_check_pose(&p, "sampled pose");
                    fuzz_finite(e.joint_error, RC_JOINT_COUNT, "retarget error");
                    fuzz_finite(&e.mean_error, 2, "retarget mean/max");
                    FUZZ_ASSERT(e.worst_joint >= 0 && e.worst_joint < RC_JOINT_COUNT, "worst joint %d", e.worst_joint);
                    if (!have_pose) *out_pose = p, have_pose = 1;
                }
            }
        }
    }
    /* a sampling time out of range is refused */
    int32_t n;
    int32_t r = CALL(rc_motion_sample_joints(m, 2e9, RC_LOOP_WRAP, q, t, joints, &n));
    (void)r;
    r = CALL(rc_motion_sample_joints(m, NAN, RC_LOOP_NONE, q, t, joints, &n));
    FUZZ_ASSERT(r != RC_OK, "sampling at NaN returned RC_OK");
    r = CALL(rc_motion_sample_joints(m, 0.0, 3, q, t, joints, &n));
    FUZZ_ASSERT(r != RC_OK, "loop mode 3 returned RC_OK");
}

static void check_poses_all(rc_motion_id m, int32_t frames)
{
    if (frames <= 0 || frames > 64) return;
    rc_pose* poses = (rc_pose*)malloc(sizeof(rc_pose) * (size_t)frames);
    rc_retarget_error* errs = (rc_retarget_error*)malloc(sizeof(rc_retarget_error) * (size_t)frames);
    int32_t n = -1;
    if (CALL(rc_motion_get_poses(m, poses, errs, frames, &n)) == RC_OK) {
        FUZZ_ASSERT(n == frames, "get_poses: %d of %d", n, frames);
        for (int32_t i = 0; i < n; ++i) {
            fuzz_check_pose(&poses[i], "get_poses");
            fuzz_finite(errs[i].joint_error, RC_JOINT_COUNT, "get_poses error");
        }
    }
    free(poses);
    free(errs);
}

static void check_pose_back(rc_motion_id m, const rc_pose* p)
{
    int32_t joints = 0, channels = 0, n = -1;
    CALL(rc_motion_get_joint_count(m, &joints));
    CALL(rc_motion_get_channel_count(m, &channels));
    float* q = scratch((size_t)joints * 4 + (size_t)channels + 3);
    float root[3];
    if (CALL(rc_motion_pose_to_joints(m, p, q, root, joints, &n)) == RC_OK) {
        FUZZ_ASSERT(n == joints, "pose_to_joints: %d of %d", n, joints);
        for (int32_t j = 0; j < n; ++j) fuzz_unit_quat(q + 4 * j, "pose_to_joints", j);
        fuzz_finite(root, 3, "pose_to_joints root");
    }
    if (CALL(rc_motion_pose_to_channels(m, p, q, channels, &n)) == RC_OK) {
        FUZZ_ASSERT(n == channels, "pose_to_channels: %d of %d", n, channels);
        fuzz_finite(q, n, "pose_to_channels");
    }
}

/* Saves the motion, reloads the text and compares. */
static void check_roundtrip(rc_motion_id m, float save_scale, const char* what)
{
    int32_t len = -1;
    int32_t r = CALL(rc_motion_save_bvh_memory(m, save_scale, NULL, 0, &len));
    if (r != RC_OK) {
        FUZZ_ASSERT(!(save_scale > 0.0f && save_scale <= 1e6f), "%s: save size query at scale %g: %s (%s)", what,
                    (double)save_scale, rc_result_string(r), rc_last_error());
        return;
    }
    FUZZ_ASSERT(len > 0, "%s: saved length %d", what, len);
    char* text = (char*)malloc((size_t)len + 1);
    int32_t len2 = -1;
    r = CALL(rc_motion_save_bvh_memory(m, save_scale, text, len, &len2));
    FUZZ_ASSERT(r == RC_ERR_BUFFER_TOO_SMALL, "%s: a buffer of exactly the length (no room for NUL): %s", what,
                rc_result_string(r));
    r = CALL(rc_motion_save_bvh_memory(m, save_scale, text, len + 1, &len2));
    FUZZ_ASSERT(r == RC_OK && len2 == len && text[len] == '\0' && strlen(text) == (size_t)len,
                "%s: save gave %s, length %d of %d", what, rc_result_string(r), len2, len);
    rc_motion_load_def ld = rc_default_motion_load_def();
    ld.scale = save_scale;
    rc_motion_id again = {0, 0};
    r = CALL(rc_motion_load_bvh_memory(text, len, &ld, &again));
    if (r != RC_OK) {
        fprintf(stderr, "---- saved text (scale %g) ----\n%.*s\n----\n", (double)save_scale, len > 4000 ? 4000 : len, text);
        FUZZ_FAIL("%s: the saved text does not load: %s (%s)", what, rc_result_string(r), rc_last_error());
    }
    int32_t f1 = 0, f2 = 0, c1 = 0, c2 = 0, j1 = 0, j2 = 0;
    CALL(rc_motion_get_frame_count(m, &f1));
    CALL(rc_motion_get_frame_count(again, &f2));
    CALL(rc_motion_get_channel_count(m, &c1));
    CALL(rc_motion_get_channel_count(again, &c2));
    CALL(rc_motion_get_joint_count(m, &j1));
    CALL(rc_motion_get_joint_count(again, &j2));
    FUZZ_ASSERT(f1 == f2 && c1 == c2 && j1 == j2, "%s: reload has %d frames %d channels %d joints, was %d %d %d", what, f2,
                c2, j2, f1, c1, j1);
    float ft1 = 0, ft2 = 0;
    CALL(rc_motion_get_frame_time(m, &ft1));
    CALL(rc_motion_get_frame_time(again, &ft2));
    FUZZ_ASSERT(ft1 == ft2, "%s: frame time %.9g reloads as %.9g", what, (double)ft1, (double)ft2);
    if (f1 > 0 && c1 > 0) {
        float* a = (float*)malloc(sizeof(float) * (size_t)c1 * 2);
        float* b = a + c1;
        const int32_t frames[2] = {0, f1 - 1};
        for (int k = 0; k < 2; ++k) {
            int32_t n;
            if (CALL(rc_motion_get_frame(m, frames[k], a, c1, &n)) != RC_OK) continue;
            if (CALL(rc_motion_get_frame(again, frames[k], b, c1, &n)) != RC_OK) continue;
            for (int32_t i = 0; i < c1; ++i) {
                /* lengths go through the scale twice (divided on save, multiplied on load) */
                double tol = save_scale == 1.0f ? 0.0 : 1e-5 * fabs((double)a[i]) + 1e-30;
                FUZZ_ASSERT(fabs((double)a[i] - (double)b[i]) <= tol, "%s: frame %d value %d: %.9g reloads as %.9g", what,
                            frames[k], i, (double)a[i], (double)b[i]);
            }
        }
        free(a);
    }
    for (int32_t j = 0; j < j1 && j < 64; ++j) {
        char n1[256], n2[256];
        if (CALL(rc_motion_get_joint_name(m, j, n1, sizeof n1, NULL)) != RC_OK) continue;
        if (CALL(rc_motion_get_joint_name(again, j, n2, sizeof n2, NULL)) != RC_OK) continue;
        FUZZ_ASSERT(strcmp(n1, n2) == 0, "%s: joint %d '%s' reloads as '%s'", what, j, n1, n2);
    }
    CALL(rc_motion_destroy(again));
    free(text);
}

int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size)
{
    uint8_t c[CTRL] = {0};
    memcpy(c, data, size < CTRL ? size : CTRL);
    const char* text = (const char*)data + (size < CTRL ? size : CTRL);
    int32_t length = (int32_t)(size < CTRL ? 0 : size - CTRL);

    rc_motion_load_def def = rc_default_motion_load_def();
    const rc_motion_load_def* pdef = &def;
    switch (c[0] % 8) {
    case 4: pdef = NULL; break;
    case 5: def.struct_size = 8; break;
    case 6: def.struct_size = (uint32_t)sizeof def + 4; break;
    case 7: def.struct_size = 0; break;
    default: break;
    }
    if (c[0] & 0x80) def.scale = k_scales[c[1] % 16];
    def.first_frame = k_first[c[2] % 8];
    def.contact = contact_def(c);

    rc_motion_id m = {0, 0};
    int32_t r = CALL(rc_motion_load_bvh_memory(length > 0 ? text : "", length, pdef, &m));
    if (length == 0) FUZZ_ASSERT(r != RC_OK, "an empty text loaded");
    if (r != RC_OK) {
        FUZZ_ASSERT(!rc_motion_is_valid(m), "a failed load left a valid handle");
        return 0;
    }
    FUZZ_ASSERT(rc_motion_is_valid(m), "a loaded motion is not valid");
    int32_t frames = 0;
    check_structure(m, &frames);

    int32_t conv = -1, ready = -1;
    CALL(rc_motion_get_skeleton_convention(m, &conv));
    FUZZ_ASSERT(conv >= RC_SKELETON_UNKNOWN && conv <= RC_SKELETON_GUESSED, "convention %d", conv);
    CALL(rc_motion_is_mapped(m, &ready));
    FUZZ_ASSERT(ready == 0 || ready == 1, "is_mapped %d", ready);
    for (int32_t s = 0; s < RC_MOTION_SLOT_COUNT; ++s) {
        int32_t j = -5, joints = 0;
        CALL(rc_motion_get_joint_count(m, &joints));
        if (CALL(rc_motion_get_body_joint(m, s, &j)) == RC_OK)
            FUZZ_ASSERT(j >= -1 && j < joints, "slot %d maps joint %d of %d", s, j, joints);
    }

    rc_pose pose;
    CALL(rc_bind_pose(1.75f, &pose));
    check_sampling(m, c, ready, &pose);
    if (ready) check_poses_all(m, frames);
    check_pose_back(m, &pose);

    rc_proportions pr;
    float height = -1.0f;
    int fitted = 0;
    if (CALL(rc_motion_fit_proportions(m, &pr, &height)) == RC_OK) {
        fuzz_finite(&pr.pelvis_height, (int)(sizeof pr / sizeof(float)), "fitted proportions");
        FUZZ_ASSERT(isfinite(height), "fitted height %g", (double)height);
        fitted = 1;
    }
    if (CALL(rc_motion_set_target(m, k_heights[c[10] % 8], (c[10] & 0x80) && fitted ? &pr : NULL)) == RC_OK && ready)
        check_sampling(m, c, ready, &pose);

    /* contacts again with the fuzzed thresholds */
    rc_contact_def cd = contact_def(c);
    if (CALL(rc_motion_detect_contacts(m, (c[3] & 0x40) ? NULL : &cd)) == RC_OK && frames > 0) {
        int32_t fl[2];
        if (CALL(rc_motion_get_contacts(m, frames / 2, fl)) == RC_OK) {
            fuzz_contact_flag(fl[0], "contact[0]");
            fuzz_contact_flag(fl[1], "contact[1]");
        }
    }

    /* save and reload: metres, and the load's own scale */
    check_roundtrip(m, 1.0f, "save at scale 1");
    if (pdef && (c[0] & 0x80) && def.scale != 1.0f && def.scale > 0.0f && def.scale <= 1e6f)
        check_roundtrip(m, def.scale, "save at the load scale");

    /* a recording on the skeleton: a pose and a raw frame appended, saved, reloaded */
    rc_motion_id rec = {0, 0};
    if (CALL(rc_motion_create_recording(m, k_frame_times[c[14] % 8], &rec)) == RC_OK) {
        if (ready) CALL(rc_motion_append_pose(rec, &pose));
        int32_t channels = 0, n = 0;
        CALL(rc_motion_get_channel_count(m, &channels));
        if (frames > 0) {
            float* v = (float*)malloc(sizeof(float) * ((size_t)channels + 1));
            if (CALL(rc_motion_get_frame(m, 0, v, channels, &n)) == RC_OK) CALL(rc_motion_append_frame(rec, v, n));
            free(v);
        }
        int32_t rf = 0;
        CALL(rc_motion_get_frame_count(rec, &rf));
        check_roundtrip(rec, 1.0f, "recording saved");
        CALL(rc_motion_destroy(rec));
    }

    /* remap a slot onto some joint, then sample again */
    int32_t joints = 0;
    CALL(rc_motion_get_joint_count(m, &joints));
    if (c[11] & 0x80) {
        char name[256];
        int32_t slot = c[11] % (RC_MOTION_SLOT_COUNT + 1);
        if (CALL(rc_motion_get_joint_name(m, c[12] % joints, name, sizeof name, NULL)) == RC_OK) {
            if (CALL(rc_motion_map_body(m, slot, (c[12] & 0x80) ? "" : name)) == RC_OK) {
                CALL(rc_motion_is_mapped(m, &ready));
                check_sampling(m, c, ready, &pose);
            }
        }
    }
    /* drop frames, then everything must still hold */
    if (c[13] & 0x80) {
        int32_t first = (c[13] & 0x0f) % (frames + 1), count = (c[13] >> 4) & 7;
        if (CALL(rc_motion_drop_frames(m, first, count)) == RC_OK) {
            check_structure(m, &frames);
            check_sampling(m, c, ready, &pose);
            check_roundtrip(m, 1.0f, "save after dropping frames");
        }
    }
    CALL(rc_motion_destroy(m));
    FUZZ_ASSERT(!rc_motion_is_valid(m), "a destroyed motion is valid");
    int32_t n = 0;
    r = CALL(rc_motion_get_frame_count(m, &n));
    FUZZ_ASSERT(r == RC_ERR_INVALID_HANDLE, "a destroyed motion's frame count: %s", rc_result_string(r));
    return 0;
}
