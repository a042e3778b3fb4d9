/* BVH reader and writer through the public API: the CMU clips, channel orders, End Sites, round
 * trips, and every kind of malformed input (RC_ERR_PARSE with a line number, never a crash). */
#include "motion_test_util.h"

static const char* k_small =
    "HIERARCHY\n"
    "ROOT Root\n"
    "{\n"
    "  OFFSET 0 0 0\n"
    "  CHANNELS 6 Yrotation Xposition Zrotation Yposition Xrotation Zposition\n"
    "  JOINT A\n"
    "  {\n"
    "    OFFSET 1 2 3\n"
    "    CHANNELS 1 Xrotation\n"
    "    JOINT B\n"
    "    {\n"
    "      OFFSET 0 -1 0\n"
    "      CHANNELS 0\n"
    "      End Site\n"
    "      {\n"
    "        OFFSET 0 -0.5 0\n"
    "      }\n"
    "    }\n"
    "  }\n"
    "  JOINT C\n"
    "  {\n"
    "    OFFSET -1 0 0\n"
    "    CHANNELS 3 Xposition Yrotation Zrotation\n"
    "  }\n"
    "}\n"
    "MOTION\n"
    "Frames: 2\n"
    "Frame Time: 0.5\n"
    "10 1 20 2 30 3 45 7 -90 60\n"
    "0 0 0 0 0 0 0 0 0 0\n";

static int32_t load_text(const char* text, int32_t len, float scale, rc_motion_id* m)
{
    rc_motion_load_def def = rc_default_motion_load_def();
    def.scale = scale;
    return rc_motion_load_bvh_memory(text, len, &def, m);
}

static void test_cmu_clips(void)
{
    const char* paths[3] = {CLIP_WALK, CLIP_RUN, CLIP_TPOSE};
    const int32_t frames[3] = {359, 168, 345};
    for (int c = 0; c < 3; ++c) {
        rc_motion_id m = load_cmu(paths[c], 0);
        CHECK(rc_motion_is_valid(m));
        int32_t n = 0, joints = 0, channels = 0, sum = 0, ref = 0;
        float ft = 0, dur = 0;
        CHECK_OK(rc_motion_get_frame_count(m, &n));
        CHECK(n == frames[c]);
        CHECK_OK(rc_motion_get_joint_count(m, &joints));
        CHECK(joints == 31);
        CHECK_OK(rc_motion_get_channel_count(m, &channels));
        CHECK(channels == 96);
        for (int32_t j = 0; j < joints; ++j) {
            int32_t types[6], count = -1, first = -1;
            CHECK_OK(rc_motion_get_joint_channels(m, j, types, &count, &first));
            CHECK(first == sum);
            if (j == 0) {
                CHECK(count == 6);
                CHECK(types[0] == RC_CHANNEL_XPOSITION && types[1] == RC_CHANNEL_YPOSITION && types[2] == RC_CHANNEL_ZPOSITION);
                CHECK(types[3] == RC_CHANNEL_ZROTATION && types[4] == RC_CHANNEL_YROTATION && types[5] == RC_CHANNEL_XROTATION);
            } else {
                CHECK(count == 3 && types[0] == RC_CHANNEL_ZROTATION && types[2] == RC_CHANNEL_XROTATION);
            }
            sum += count;
        }
        CHECK(sum == 96);
        CHECK_OK(rc_motion_get_frame_time(m, &ft));
        CHECK_NEAR(ft, 0.0083333, 1e-7);
        CHECK_OK(rc_motion_get_duration(m, &dur));
        CHECK_NEAR(dur, frames[c] * 0.0083333, 1e-4);
        CHECK_OK(rc_motion_has_reference_frame(m, &ref));
        CHECK(ref == 1);
        char name[64];
        int32_t len = 0, j = -1, parent = -2;
        CHECK_OK(rc_motion_get_joint_name(m, 0, name, sizeof name, &len));
        CHECK(strcmp(name, "Hips") == 0 && len == 4);
        CHECK_OK(rc_motion_find_joint(m, "LeftToeBase", &j));
        CHECK_OK(rc_motion_get_joint_parent(m, j, &parent));
        CHECK_OK(rc_motion_get_joint_name(m, parent, name, sizeof name, NULL));
        CHECK(strcmp(name, "LeftFoot") == 0);
        CHECK_RC(RC_ERR_BUFFER_TOO_SMALL, rc_motion_get_joint_name(m, 0, name, 4, &len));
        CHECK_RC(RC_ERR_UNKNOWN_NAME, rc_motion_find_joint(m, "Tail", &j));
        CHECK_OK(rc_motion_destroy(m));
    }
    /* Raw values: 35_01 data line 2 starts "4.4005 17.8934 -21.0986 -7.4261 -8.3796 -0.9440". */
    rc_motion_id m = load_cmu(CLIP_WALK, 0);
    float v[96];
    int32_t count = 0;
    CHECK_OK(rc_motion_get_frame(m, 1, NULL, 0, &count));
    CHECK(count == 96);
    CHECK_OK(rc_motion_get_frame(m, 1, v, 96, &count));
    CHECK_NEAR(v[0], 4.4005 * CMU_SCALE, 1e-6);
    CHECK_NEAR(v[1], 17.8934 * CMU_SCALE, 1e-6);
    CHECK_NEAR(v[3], -7.4261, 1e-5);
    CHECK_NEAR(v[5], -0.9440, 1e-5);
    float off[3];
    int32_t ll = -1;
    CHECK_OK(rc_motion_find_joint(m, "LeftLeg", &ll));
    CHECK_OK(rc_motion_get_joint_offset(m, ll, off));
    CHECK_NEAR(off[0], 2.53442 * CMU_SCALE, 1e-6);
    CHECK_NEAR(off[1], -6.96327 * CMU_SCALE, 1e-6);
    CHECK_RC(RC_ERR_BUFFER_TOO_SMALL, rc_motion_get_frame(m, 1, v, 95, &count));
    CHECK_RC(RC_ERR_INVALID_ARGUMENT, rc_motion_get_frame(m, 359, v, 96, &count));
    /* Dropping the reference frame. */
    CHECK_OK(rc_motion_drop_frames(m, 0, 1));
    CHECK_OK(rc_motion_get_frame_count(m, &count));
    CHECK(count == 358);
    CHECK_OK(rc_motion_get_frame(m, 0, v, 96, &count));
    CHECK_NEAR(v[3], -7.4261, 1e-5);
    int32_t ref = 1;
    CHECK_OK(rc_motion_has_reference_frame(m, &ref));
    CHECK(ref == 0);
    CHECK_RC(RC_ERR_INVALID_ARGUMENT, rc_motion_drop_frames(m, 0, 359));
    CHECK_OK(rc_motion_destroy(m));
    /* ... or at load. */
    m = load_cmu(CLIP_WALK, 1);
    CHECK_OK(rc_motion_get_frame_count(m, &count));
    CHECK(count == 358);
    CHECK_OK(rc_motion_destroy(m));
}

/* Channel order and subsets: the local rotation is the listed channels' product. */
static void test_channel_orders(void)
{
    rc_motion_id m;
    CHECK_OK(load_text(k_small, (int32_t)strlen(k_small), 1.0f, &m));
    int32_t joints = 0, channels = 0;
    CHECK_OK(rc_motion_get_joint_count(m, &joints));
    CHECK_OK(rc_motion_get_channel_count(m, &channels));
    CHECK(joints == 4 && channels == 10);
    float rot[4 * 4], tr[4 * 3];
    int32_t n = 0;
    CHECK_OK(rc_motion_sample_joints(m, 0.0, RC_LOOP_NONE, rot, tr, 4, &n));
    CHECK(n == 4);
    /* Root: Ry(10) Rz(20) Rx(30), translation (1, 2, 3) from the position channels. */
    float a[4], b[4], c[4], e[4];
    axis_angle_t(1, 10, a), axis_angle_t(2, 20, b), axis_angle_t(0, 30, c);
    qmul_t(a, b, e), qmul_t(e, c, e);
    CHECK(qangle_t(e, rot) < 1e-5);
    CHECK_NEAR(tr[0], 1, 1e-6); CHECK_NEAR(tr[1], 2, 1e-6); CHECK_NEAR(tr[2], 3, 1e-6);
    /* A: Rx(45); translation = OFFSET. */
    axis_angle_t(0, 45, e);
    CHECK(qangle_t(e, rot + 4) < 1e-5);
    CHECK_NEAR(tr[3], 1, 1e-6); CHECK_NEAR(tr[4], 2, 1e-6); CHECK_NEAR(tr[5], 3, 1e-6);
    /* B: no channels. */
    CHECK_NEAR(rot[11], 1, 1e-6);
    CHECK_NEAR(tr[7], -1, 1e-6);
    /* C: Xposition replaces the offset's x; Ry(-90) Rz(60). */
    axis_angle_t(1, -90, a), axis_angle_t(2, 60, b);
    qmul_t(a, b, e);
    CHECK(qangle_t(e, rot + 12) < 1e-5);
    CHECK_NEAR(tr[9], 7, 1e-6); CHECK_NEAR(tr[10], 0, 1e-6);
    /* The End Site survives a round trip. */
    int32_t len = 0;
    CHECK_OK(rc_motion_save_bvh_memory(m, 1.0f, NULL, 0, &len));
    char* text = (char*)malloc((size_t)len + 1);
    CHECK_OK(rc_motion_save_bvh_memory(m, 1.0f, text, len + 1, &len));
    CHECK(strstr(text, "End Site") != NULL);
    CHECK(strstr(text, "CHANNELS 6 Yrotation Xposition Zrotation Yposition Xrotation Zposition") != NULL);
    CHECK(strstr(text, "CHANNELS 0") != NULL);
    CHECK_RC(RC_ERR_BUFFER_TOO_SMALL, rc_motion_save_bvh_memory(m, 1.0f, text, len, &len));
    free(text);
    /* Scale applies to offsets and position channels, not angles. */
    rc_motion_id s;
    CHECK_OK(load_text(k_small, (int32_t)strlen(k_small), 0.5f, &s));
    float v[10];
    CHECK_OK(rc_motion_get_frame(s, 0, v, 10, &n));
    CHECK_NEAR(v[0], 10, 1e-6); CHECK_NEAR(v[1], 0.5, 1e-6); CHECK_NEAR(v[9], 60, 1e-6);
    CHECK_NEAR(v[7], 3.5, 1e-6);
    float off[3];
    CHECK_OK(rc_motion_get_joint_offset(s, 1, off));
    CHECK_NEAR(off[2], 1.5, 1e-6);
    CHECK_OK(rc_motion_destroy(s));
    CHECK_OK(rc_motion_destroy(m));
}

static void compare_motions(rc_motion_id a, rc_motion_id b, double tol_rel, double* max_err)
{
    int32_t ja = 0, jb = 0, na = 0, nb = 0, ca = 0, cb = 0;
    CHECK_OK(rc_motion_get_joint_count(a, &ja)); CHECK_OK(rc_motion_get_joint_count(b, &jb));
    CHECK_OK(rc_motion_get_frame_count(a, &na)); CHECK_OK(rc_motion_get_frame_count(b, &nb));
    CHECK_OK(rc_motion_get_channel_count(a, &ca)); CHECK_OK(rc_motion_get_channel_count(b, &cb));
    CHECK(ja == jb && na == nb && ca == cb);
    if (ja != jb || na != nb || ca != cb) return;
    float fa, fb;
    CHECK_OK(rc_motion_get_frame_time(a, &fa)); CHECK_OK(rc_motion_get_frame_time(b, &fb));
    CHECK(fa == fb);
    for (int32_t j = 0; j < ja; ++j) {
        char n1[64], n2[64];
        int32_t p1, p2, t1[6], t2[6], c1, c2, f1, f2;
        float o1[3], o2[3];
        CHECK_OK(rc_motion_get_joint_name(a, j, n1, 64, NULL)); CHECK_OK(rc_motion_get_joint_name(b, j, n2, 64, NULL));
        CHECK(strcmp(n1, n2) == 0);
        CHECK_OK(rc_motion_get_joint_parent(a, j, &p1)); CHECK_OK(rc_motion_get_joint_parent(b, j, &p2));
        CHECK(p1 == p2);
        CHECK_OK(rc_motion_get_joint_channels(a, j, t1, &c1, &f1)); CHECK_OK(rc_motion_get_joint_channels(b, j, t2, &c2, &f2));
        CHECK(c1 == c2 && f1 == f2 && memcmp(t1, t2, (size_t)c1 * sizeof(int32_t)) == 0);
        CHECK_OK(rc_motion_get_joint_offset(a, j, o1)); CHECK_OK(rc_motion_get_joint_offset(b, j, o2));
        for (int k = 0; k < 3; ++k) CHECK(fabs(o1[k] - o2[k]) <= tol_rel * (1.0 + fabs(o1[k])));
    }
    float* va = (float*)malloc((size_t)ca * sizeof(float));
    float* vb = (float*)malloc((size_t)ca * sizeof(float));
    int bad = 0;
    int32_t cnt;
    for (int32_t f = 0; f < na; ++f) {
        rc_motion_get_frame(a, f, va, ca, &cnt);
        rc_motion_get_frame(b, f, vb, ca, &cnt);
        for (int32_t k = 0; k < ca; ++k) {
            double d = fabs((double)va[k] - vb[k]) / (1.0 + fabs(va[k]));
            if (d > *max_err) *max_err = d;
            if (d > tol_rel) bad++;
        }
    }
    CHECK_MSG(bad == 0, "%d values differ by more than %g (relative)", bad, tol_rel);
    free(va), free(vb);
}

static void test_round_trip(void)
{
    /* Same scale both ways: exact floats. */
    rc_motion_load_def def = rc_default_motion_load_def();
    rc_motion_id a, b;
    CHECK_OK(rc_motion_load_bvh(CLIP_WALK, &def, &a));
    int32_t len = 0;
    CHECK_OK(rc_motion_save_bvh_memory(a, 1.0f, NULL, 0, &len));
    CHECK(len > 100000);
    char* text = (char*)malloc((size_t)len + 1);
    CHECK_OK(rc_motion_save_bvh_memory(a, 1.0f, text, len + 1, &len));
    CHECK(text[len] == '\0');
    CHECK_OK(rc_motion_load_bvh_memory(text, len, &def, &b));
    double err = 0.0;
    compare_motions(a, b, 0.0, &err);
    printf("round trip at scale 1: max relative difference %g\n", err);
    free(text);
    CHECK_OK(rc_motion_destroy(b)); CHECK_OK(rc_motion_destroy(a));

    /* Metres in memory, CMU units in the file, through a file on disk. */
    a = load_cmu(CLIP_RUN, 0);
    const char* path = "motion_round_trip_35_17.bvh";
    CHECK_OK(rc_motion_save_bvh(a, path, CMU_SCALE));
    b = load_cmu(path, 0);
    err = 0.0;
    compare_motions(a, b, 1e-6, &err);
    printf("round trip at scale 0.056444 via a file: max relative difference %g\n", err);
    CHECK(err < 1e-6);
    CHECK_OK(rc_motion_destroy(b)); CHECK_OK(rc_motion_destroy(a));
    remove(path);
}

typedef struct bad_case {
    const char* what;
    const char* text;
    int32_t code;
    const char* expect; /* substring of rc_last_error(), e.g. "line 7" */
} bad_case;

#define HEAD "HIERARCHY\nROOT Hips\n{\n  OFFSET 0 0 0\n  CHANNELS 3 Xposition Yposition Zposition\n"
#define TAIL "}\nMOTION\nFrames: 2\nFrame Time: 0.1\n1 2 3\n4 5 6\n"

static void test_malformed(void)
{
    static const bad_case cases[] = {
        {"empty", "   \n\n", RC_ERR_PARSE, "HIERARCHY"},
        {"no HIERARCHY", "ROOT Hips\n{\n}\n", RC_ERR_PARSE, "line 1"},
        {"missing MOTION", HEAD "}\n", RC_ERR_PARSE, "MOTION"},
        {"truncated frames", HEAD "}\nMOTION\nFrames: 3\nFrame Time: 0.1\n1 2 3\n4 5 6\n", RC_ERR_PARSE, "truncated"},
        {"trailing text", HEAD TAIL "}\n", RC_ERR_PARSE, "line 12"},
        {"short frame line", HEAD "}\nMOTION\nFrames: 2\nFrame Time: 0.1\n1 2 3\n4 5\n", RC_ERR_PARSE, "line 11: frame 2 has 2 values"},
        {"long frame line", HEAD "}\nMOTION\nFrames: 2\nFrame Time: 0.1\n1 2 3 4\n4 5 6\n", RC_ERR_PARSE, "line 10"},
        {"extra frames", HEAD "}\nMOTION\nFrames: 1\nFrame Time: 0.1\n1 2 3\n4 5 6\n", RC_ERR_PARSE, "line 11"},
        {"channel count larger than names",
         "HIERARCHY\nROOT Hips\n{\n  OFFSET 0 0 0\n  CHANNELS 3 Xposition Yposition\n  JOINT A\n  {\n  }\n}\n", RC_ERR_PARSE, "line 6"},
        {"channel count 7", "HIERARCHY\nROOT Hips\n{\n  OFFSET 0 0 0\n  CHANNELS 7 Xposition\n", RC_ERR_PARSE, "line 5"},
        {"unknown channel", "HIERARCHY\nROOT Hips\n{\n  OFFSET 0 0 0\n  CHANNELS 1 Wrotation\n", RC_ERR_PARSE, "line 5"},
        {"repeated channel", "HIERARCHY\nROOT Hips\n{\n  OFFSET 0 0 0\n  CHANNELS 2 Xrotation Xrotation\n", RC_ERR_PARSE, "repeats"},
        {"offset not a number", "HIERARCHY\nROOT Hips\n{\n  OFFSET 0 zero 0\n", RC_ERR_PARSE, "line 4"},
        {"offset too short", "HIERARCHY\nROOT Hips\n{\n  OFFSET 0 0\n  CHANNELS 0\n", RC_ERR_PARSE, "line 5"},
        {"data not a number", HEAD "}\nMOTION\nFrames: 2\nFrame Time: 0.1\n1 2 3\n4 x 6\n", RC_ERR_PARSE, "line 11"},
        {"data nan", HEAD "}\nMOTION\nFrames: 2\nFrame Time: 0.1\n1 2 3\n4 nan 6\n", RC_ERR_PARSE, "line 11"},
        {"data overflow", HEAD "}\nMOTION\nFrames: 2\nFrame Time: 0.1\n1e999 2 3\n4 5 6\n", RC_ERR_PARSE, "line 10"},
        {"data 1.5.2", HEAD "}\nMOTION\nFrames: 2\nFrame Time: 0.1\n1.5.2 2 3\n4 5 6\n", RC_ERR_PARSE, "line 10"},
        {"absurd frame count", HEAD "}\nMOTION\nFrames: 99999999999\nFrame Time: 0.1\n1 2 3\n", RC_ERR_PARSE, "line 8"},
        {"negative frame count", HEAD "}\nMOTION\nFrames: -2\nFrame Time: 0.1\n1 2 3\n", RC_ERR_PARSE, "line 8"},
        {"zero frame time", HEAD "}\nMOTION\nFrames: 2\nFrame Time: 0\n1 2 3\n4 5 6\n", RC_ERR_PARSE, "line 9"},
        {"missing frame time", HEAD "}\nMOTION\nFrames: 2\n1 2 3\n4 5 6\n", RC_ERR_PARSE, "Frame Time"},
        {"missing Frames", HEAD "}\nMOTION\nFrame Time: 0.1\n1 2 3\n", RC_ERR_PARSE, "Frames:"},
        {"two roots", HEAD "}\nROOT Other\n{\n  OFFSET 0 0 0\n  CHANNELS 0\n}\nMOTION\n", RC_ERR_PARSE, "line 7: a second ROOT"},
        {"unbalanced brace", HEAD "}\n}\nMOTION\n", RC_ERR_PARSE, "line 7"},
        {"unclosed block", HEAD "MOTION\nFrames: 0\nFrame Time: 0.1\n", RC_ERR_PARSE, "line 6"},
        {"JOINT outside root", "HIERARCHY\nJOINT A\n{\n", RC_ERR_PARSE, "line 2"},
        {"no name", "HIERARCHY\nROOT\n{\n", RC_ERR_PARSE, "line 2"},
        {"duplicate names", HEAD "  JOINT Hips\n  {\n    OFFSET 0 1 0\n    CHANNELS 0\n  }\n" TAIL, RC_ERR_PARSE, "duplicate"},
        {"garbage keyword", HEAD "  BONE A\n" TAIL, RC_ERR_PARSE, "line 6"},
        {"End without Site", HEAD "  End Point\n" TAIL, RC_ERR_PARSE, "line 6"},
        {"no channels", "HIERARCHY\nROOT Hips\n{\n  OFFSET 0 0 0\n  CHANNELS 0\n}\nMOTION\nFrames: 0\nFrame Time: 0.1\n", RC_ERR_PARSE, "no channels"},
        {"data on Frame Time line", HEAD "}\nMOTION\nFrames: 1\nFrame Time: 0.1 1 2 3\n", RC_ERR_PARSE, "line 9"},
    };
    for (size_t i = 0; i < sizeof cases / sizeof cases[0]; ++i) {
        rc_motion_id m = {7, 7};
        int32_t r = rc_motion_load_bvh_memory(cases[i].text, (int32_t)strlen(cases[i].text), NULL, &m);
        CHECK_MSG(r == cases[i].code, "%s: got %s (%s)", cases[i].what, rc_result_string(r), rc_last_error());
        CHECK_MSG(strstr(rc_last_error(), cases[i].expect) != NULL, "%s: message '%s' lacks '%s'", cases[i].what,
                  rc_last_error(), cases[i].expect);
        CHECK(m.index1 == 0 && m.generation == 0);
    }
    /* The good twin of the cases above loads. */
    rc_motion_id ok;
    CHECK_OK(rc_motion_load_bvh_memory(HEAD TAIL, (int32_t)strlen(HEAD TAIL), NULL, &ok));
    CHECK_OK(rc_motion_destroy(ok));
    /* CRLF line ends and a BOM are fine. */
    const char* crlf = "\xEF\xBB\xBFHIERARCHY\r\nROOT Hips\r\n{\r\n OFFSET 0 0 0\r\n CHANNELS 1 Xrotation\r\n}\r\nMOTION\r\n"
                       "Frames: 1\r\nFrame Time: 0.1\r\n5\r\n";
    CHECK_OK(rc_motion_load_bvh_memory(crlf, (int32_t)strlen(crlf), NULL, &ok));
    CHECK_OK(rc_motion_destroy(ok));

    /* Joint count, nesting depth. */
    size_t cap = 200000;
    char* big = (char*)malloc(cap);
    size_t len = (size_t)snprintf(big, cap, "HIERARCHY\nROOT R\n{\nOFFSET 0 0 0\nCHANNELS 1 Xrotation\n");
    for (int i = 0; i < 1100; ++i) len += (size_t)snprintf(big + len, cap - len, "JOINT J%d\n{\nOFFSET 0 1 0\nCHANNELS 0\n}\n", i);
    len += (size_t)snprintf(big + len, cap - len, "}\nMOTION\nFrames: 1\nFrame Time: 0.1\n0\n");
    CHECK_RC(RC_ERR_PARSE, rc_motion_load_bvh_memory(big, (int32_t)len, NULL, &ok));
    CHECK(strstr(rc_last_error(), "more than 1024 joints") != NULL);
    len = (size_t)snprintf(big, cap, "HIERARCHY\nROOT R\n{\nOFFSET 0 0 0\nCHANNELS 1 Xrotation\n");
    for (int i = 0; i < 200; ++i) len += (size_t)snprintf(big + len, cap - len, "JOINT J%d\n{\nOFFSET 0 1 0\nCHANNELS 0\n", i);
    CHECK_RC(RC_ERR_PARSE, rc_motion_load_bvh_memory(big, (int32_t)len, NULL, &ok));
    CHECK(strstr(rc_last_error(), "deeper than 128") != NULL);
    /* A lying frame count with little data fails without allocating for it. */
    len = (size_t)snprintf(big, cap, HEAD "}\nMOTION\nFrames: 9000000\nFrame Time: 0.1\n1 2 3\n");
    CHECK_RC(RC_ERR_PARSE, rc_motion_load_bvh_memory(big, (int32_t)len, NULL, &ok));
    CHECK(strstr(rc_last_error(), "truncated") != NULL);
    free(big);

    /* Every prefix of a valid file, and byte mutations of it: a code, never a crash. The length
     * argument is honoured: bytes after it are not read (the copies are exact-sized). */
    const size_t n = strlen(k_small);
    int parse_errors = 0;
    for (size_t cut = 1; cut < n; ++cut) {
        char* copy = (char*)malloc(cut);
        memcpy(copy, k_small, cut);
        int32_t r = rc_motion_load_bvh_memory(copy, (int32_t)cut, NULL, &ok);
        if (r == RC_OK) rc_motion_destroy(ok);
        else parse_errors += (r == RC_ERR_PARSE);
        CHECK(r == RC_OK || r == RC_ERR_PARSE);
        free(copy);
    }
    CHECK(parse_errors > (int)n - 5); /* only cuts inside the last number's newline can succeed */
    uint32_t seed = 12345;
    for (int it = 0; it < 3000; ++it) {
        char* copy = (char*)malloc(n);
        memcpy(copy, k_small, n);
        for (int k = 0; k < 3; ++k) {
            seed = seed * 1664525u + 1013904223u;
            size_t at = (seed >> 8) % n;
            seed = seed * 1664525u + 1013904223u;
            copy[at] = (char)(seed >> 24);
        }
        int32_t r = rc_motion_load_bvh_memory(copy, (int32_t)n, NULL, &ok);
        CHECK(r == RC_OK || r == RC_ERR_PARSE);
        if (r == RC_OK) rc_motion_destroy(ok);
        free(copy);
    }
}

static void test_arguments(void)
{
    rc_motion_id m;
    CHECK_RC(RC_ERR_IO, rc_motion_load_bvh("/nonexistent/dir/clip.bvh", NULL, &m));
    CHECK(strstr(rc_last_error(), "/nonexistent/dir/clip.bvh") != NULL);
    CHECK_RC(RC_ERR_NULL_ARGUMENT, rc_motion_load_bvh(NULL, NULL, &m));
    CHECK_RC(RC_ERR_NULL_ARGUMENT, rc_motion_load_bvh(CLIP_WALK, NULL, NULL));
    CHECK_RC(RC_ERR_INVALID_ARGUMENT, rc_motion_load_bvh("", NULL, &m));
    CHECK_RC(RC_ERR_NULL_ARGUMENT, rc_motion_load_bvh_memory(NULL, 10, NULL, &m));
    CHECK_RC(RC_ERR_INVALID_ARGUMENT, rc_motion_load_bvh_memory("x", 0, NULL, &m));
    CHECK_RC(RC_ERR_INVALID_ARGUMENT, rc_motion_load_bvh_memory("x", -5, NULL, &m));
    rc_motion_load_def def = rc_default_motion_load_def();
    def.scale = NAN;
    CHECK_RC(RC_ERR_NOT_FINITE, rc_motion_load_bvh(CLIP_WALK, &def, &m));
    def.scale = -1.0f;
    CHECK_RC(RC_ERR_INVALID_ARGUMENT, rc_motion_load_bvh(CLIP_WALK, &def, &m));
    def = rc_default_motion_load_def();
    def.struct_size = 3;
    CHECK_RC(RC_ERR_BAD_DEF, rc_motion_load_bvh(CLIP_WALK, &def, &m));
    def = rc_default_motion_load_def();
    def.first_frame = 359;
    CHECK_RC(RC_ERR_INVALID_ARGUMENT, rc_motion_load_bvh(CLIP_WALK, &def, &m));
    def.first_frame = -1;
    CHECK_RC(RC_ERR_INVALID_ARGUMENT, rc_motion_load_bvh(CLIP_WALK, &def, &m));
    def = rc_default_motion_load_def();
    def.contact.speed_off = 0.1f; /* below speed_on */
    CHECK_RC(RC_ERR_INVALID_ARGUMENT, rc_motion_load_bvh(CLIP_WALK, &def, &m));

    m = load_cmu(CLIP_RUN, 0);
    CHECK_RC(RC_ERR_NULL_ARGUMENT, rc_motion_save_bvh(m, NULL, 1.0f));
    CHECK_RC(RC_ERR_INVALID_ARGUMENT, rc_motion_save_bvh(m, "x.bvh", 0.0f));
    CHECK_RC(RC_ERR_NOT_FINITE, rc_motion_save_bvh(m, "x.bvh", INFINITY));
    CHECK_RC(RC_ERR_IO, rc_motion_save_bvh(m, "/nonexistent/dir/x.bvh", 1.0f));
    int32_t len;
    CHECK_RC(RC_ERR_NULL_ARGUMENT, rc_motion_save_bvh_memory(m, 1.0f, NULL, 10, &len));
    CHECK_RC(RC_ERR_NULL_ARGUMENT, rc_motion_get_frame_count(m, NULL));
    CHECK_RC(RC_ERR_INVALID_ARGUMENT, rc_motion_get_joint_offset(m, 31, (float[3]){0}));
    CHECK_RC(RC_ERR_INVALID_ARGUMENT, rc_motion_get_joint_name(m, -1, NULL, 0, &len));
    rc_motion_id stale = m;
    CHECK_OK(rc_motion_destroy(m));
    int32_t count;
    CHECK(!rc_motion_is_valid(stale));
    CHECK_RC(RC_ERR_INVALID_HANDLE, rc_motion_get_frame_count(stale, &count));
    CHECK_RC(RC_ERR_INVALID_HANDLE, rc_motion_destroy(stale));
    rc_motion_id null_id = {0, 0}, wild = {99999, 3};
    CHECK_RC(RC_ERR_INVALID_HANDLE, rc_motion_get_frame_count(null_id, &count));
    CHECK_RC(RC_ERR_INVALID_HANDLE, rc_motion_get_frame_count(wild, &count));
    /* A new motion in the same slot does not revive the old handle. */
    m = load_cmu(CLIP_RUN, 0);
    CHECK(m.index1 == stale.index1 && m.generation != stale.generation);
    CHECK_RC(RC_ERR_INVALID_HANDLE, rc_motion_get_frame_count(stale, &count));
    CHECK_OK(rc_motion_destroy(m));
}

int main(void)
{
    test_cmu_clips();
    test_channel_orders();
    test_round_trip();
    test_malformed();
    test_arguments();
    return test_finish("test_motion_bvh");
}
