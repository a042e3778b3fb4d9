/* Foot-contact preprocessing (METHOD.md section 4) against hand labels of the CMU walk and run
 * (contacts_35_01.csv, contacts_35_17.csv: read from printed foot heights and speeds). */
#include "motion_test_util.h"

/* Fraction of labelled (frame, foot) pairs where the motion's flags agree with the fixture. */
static double agreement(rc_motion_id m, const char* csv, int* out_labels)
{
    FILE* f = fopen(csv, "r");
    CHECK_MSG(f != NULL, "cannot open %s", csv);
    if (!f) return 0.0;
    char line[256];
    int ok = 0, total = 0;
    while (fgets(line, sizeof line, f)) {
        int frame, l, r;
        if (line[0] == '#' || sscanf(line, "%d,%d,%d", &frame, &l, &r) != 3) continue;
        int32_t c[2] = {-5, -5};
        CHECK_OK(rc_motion_get_contacts(m, frame - 1, c)); /* the fixture counts data lines from 1 */
        ok += (c[0] == l) + (c[1] == r);
        total += 2;
    }
    fclose(f);
    *out_labels = total;
    return total ? (double)ok / total : 0.0;
}

static void test_labels(void)
{
    const char* clips[2] = {CLIP_WALK, CLIP_RUN};
    const char* csvs[2] = {RC_MOTION_TEST_DIR "/contacts_35_01.csv", RC_MOTION_TEST_DIR "/contacts_35_17.csv"};
    const int expect_labels[2] = {2 * 358, 2 * 167};
    for (int c = 0; c < 2; ++c) {
        rc_motion_id m = load_cmu(clips[c], 0);
        int labels = 0;
        double acc = agreement(m, csvs[c], &labels);
        printf("%s: contact flags agree with %d hand labels on %.1f%%\n", c == 0 ? "35_01 walk" : "35_17 run", labels, 100.0 * acc);
        CHECK(labels == expect_labels[c]);
        CHECK_MSG(acc >= 0.95, "agreement %.3f < 0.95", acc);
        /* Sampling returns the flags of the nearest frame. */
        float ft;
        CHECK_OK(rc_motion_get_frame_time(m, &ft));
        int mismatch = 0;
        for (int32_t f = 1; f < 160; ++f) {
            rc_pose p;
            int32_t fl[2];
            CHECK_OK(rc_motion_get_contacts(m, f, fl));
            CHECK_OK(rc_motion_sample_pose(m, (f + 0.3) * (double)ft, RC_LOOP_NONE, &p, NULL));
            mismatch += p.foot_contact[0] != fl[0] || p.foot_contact[1] != fl[1];
        }
        CHECK(mismatch == 0);
        /* Dropping the reference frame at load shifts the flags, it does not change them much. */
        rc_motion_id d = load_cmu(clips[c], 1);
        int same = 0, n = 0;
        int32_t frames;
        CHECK_OK(rc_motion_get_frame_count(d, &frames));
        for (int32_t f = 0; f < frames; ++f) {
            int32_t a[2], b[2];
            CHECK_OK(rc_motion_get_contacts(d, f, a));
            CHECK_OK(rc_motion_get_contacts(m, f + 1, b));
            same += (a[0] == b[0]) + (a[1] == b[1]);
            n += 2;
        }
        CHECK((double)same / n > 0.97);
        CHECK_OK(rc_motion_destroy(d));
        /* Stricter thresholds find fewer contact frames. */
        int before = 0, after = 0;
        for (int32_t f = 0; f < frames; ++f) {
            int32_t a[2];
            CHECK_OK(rc_motion_get_contacts(m, f, a));
            before += a[0] + a[1];
        }
        rc_contact_def strict = rc_default_contact_def();
        strict.speed_on = 0.3f, strict.speed_off = 0.5f;
        CHECK_OK(rc_motion_detect_contacts(m, &strict));
        for (int32_t f = 0; f < frames; ++f) {
            int32_t a[2];
            CHECK_OK(rc_motion_get_contacts(m, f, a));
            after += a[0] + a[1];
        }
        CHECK_MSG(after < before, "strict %d, default %d", after, before);
        CHECK_OK(rc_motion_destroy(m));
    }
}

/* Standing still (87_02): both feet down nearly all the time. */
static void test_standing(void)
{
    rc_motion_id m = load_cmu(CLIP_TPOSE, 0);
    int32_t frames, on = 0;
    CHECK_OK(rc_motion_get_frame_count(m, &frames));
    for (int32_t f = 0; f < frames; ++f) {
        int32_t c[2];
        CHECK_OK(rc_motion_get_contacts(m, f, c));
        on += c[0] + c[1];
    }
    printf("87_02 standing: %.1f%% of foot-frames in contact\n", 100.0 * on / (2.0 * frames));
    CHECK(on >= 0.95 * 2 * frames);
    CHECK_OK(rc_motion_destroy(m));
}

static void test_arguments(void)
{
    rc_motion_id m = load_cmu(CLIP_RUN, 0);
    rc_contact_def d = rc_default_contact_def();
    d.height_on = NAN;
    CHECK_RC(RC_ERR_NOT_FINITE, rc_motion_detect_contacts(m, &d));
    d = rc_default_contact_def();
    d.min_frames = 0;
    CHECK_RC(RC_ERR_INVALID_ARGUMENT, rc_motion_detect_contacts(m, &d));
    d = rc_default_contact_def();
    d.height_off = 0.01f;
    CHECK_RC(RC_ERR_INVALID_ARGUMENT, rc_motion_detect_contacts(m, &d));
    d.struct_size = 0;
    CHECK_RC(RC_ERR_BAD_DEF, rc_motion_detect_contacts(m, &d));
    CHECK_OK(rc_motion_detect_contacts(m, NULL));
    int32_t c[2] = {RC_CONTACT_ON, RC_CONTACT_UNKNOWN}, g[2];
    CHECK_OK(rc_motion_set_contacts(m, 20, c));
    CHECK_OK(rc_motion_get_contacts(m, 20, g));
    CHECK(g[0] == RC_CONTACT_ON && g[1] == RC_CONTACT_UNKNOWN);
    c[0] = 2;
    CHECK_RC(RC_ERR_INVALID_ARGUMENT, rc_motion_set_contacts(m, 20, c));
    CHECK_RC(RC_ERR_INVALID_ARGUMENT, rc_motion_get_contacts(m, 168, g));
    CHECK_RC(RC_ERR_INVALID_ARGUMENT, rc_motion_get_contacts(m, -1, g));
    CHECK_RC(RC_ERR_NULL_ARGUMENT, rc_motion_get_contacts(m, 0, NULL));
    CHECK_OK(rc_motion_destroy(m));
}

int main(void)
{
    test_labels();
    test_standing();
    test_arguments();
    return test_finish("test_motion_contacts");
}
