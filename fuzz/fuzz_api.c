/* Fuzz target: random sequences of API calls.
 *
 * The input is a program: each byte picks an operation, the bytes after it its arguments (which
 * world, character or motion slot -- live, destroyed, forged or null --, defs and params with any
 * field set to an extreme or raw float, poses with extreme quaternions, forces, frame times,
 * buffer sizes (a def with a smaller struct_size is passed as exactly that many heap bytes, so
 * ASan sees a read past it), log callbacks that call back into the library: read state, step, destroy the
 * world or a character or a motion, load a motion, switch logging off).
 *
 * Checked after every call (fuzz_common.h): a documented result code, a message with every
 * failure (also when a log callback made calls of its own in between); after RC_OK every value
 * written is finite, every quaternion is unit, flags and enums are in range. At the end of each
 * input every live world must still step (RC_OK, or RC_ERR_SIMULATION after a reset) with finite
 * state, and everything is destroyed again (so ASan's leak check sees any leak of the library).
 *
 * To keep one input fast (ODE's solver dominates, the more so under ASan), valid world defs are
 * capped at 8 substeps per step and 20 solver iterations, the world every program starts with
 * steps at 1/120 s with 10 iterations, and an input runs at most 24 steps. */
#include "fuzz_common.h"

#include <stddef.h>

#define NW 3
#define NC 6
#define NM 3
#define MAX_OPS 200
#define MAX_STEPS 24

static rc_world_id W[NW];
static rc_character_id C[NC];
static rc_motion_id M[NM];
static rc_pose g_pose; /* the last pose read or sampled: a base for targets */
static char* g_clip;   /* a CMU clip trimmed to a few frames (or a tiny clip if not found) */
static int32_t g_clip_len;
static int g_steps;
static int g_internal_reported;

/* log callback state */
static int g_cb_mode, g_cb_arg, g_cb_calls, g_in_cb;

static const char k_tiny[] =
    "HIERARCHY\nROOT Hips\n{\n  OFFSET 0 0 0\n  CHANNELS 6 Xposition Yposition Zposition Zrotation Yrotation Xrotation\n"
    "  JOINT Spine\n  {\n    OFFSET 0 1 0\n    CHANNELS 3 Zrotation Yrotation Xrotation\n"
    "    End Site\n    {\n      OFFSET 0 1 0\n    }\n  }\n}\nMOTION\nFrames: 3\nFrame Time: 0.033333\n"
    "0 1 0 0 0 0 10 0 0\n0 1 0.1 0 5 0 20 0 0\n0 1 0.2 0 10 0 30 0 0\n";

static char* read_trimmed_clip(const char* path, int keep_frames, int32_t* out_len)
{
    FILE* f = fopen(path, "rb");
    if (!f) return NULL;
    fseek(f, 0, SEEK_END);
    long n = ftell(f);
    fseek(f, 0, SEEK_SET);
    char* all = (char*)malloc((size_t)n + 1);
    if (fread(all, 1, (size_t)n, f) != (size_t)n) n = 0;
    fclose(f);
    all[n] = '\0';
    char* motion = strstr(all, "MOTION");
    char* ft = motion ? strstr(motion, "Frame Time:") : NULL;
    char* line = ft ? strchr(ft, '\n') : NULL;
    if (!line) {
        free(all);
        return NULL;
    }
    char* end = line + 1;
    for (int i = 0; i < keep_frames && *end; ++i) {
        char* nl = strchr(end, '\n');
        end = nl ? nl + 1 : end + strlen(end);
    }
    char* out = (char*)malloc((size_t)n + 64);
    int len = snprintf(out, (size_t)n + 64, "%.*sMOTION\nFrames: %d\n%.*s", (int)(motion - all), all, keep_frames,
                       (int)(end - ft), ft);
    free(all);
    *out_len = len;
    return out;
}

int LLVMFuzzerInitialize(int* argc, char*** argv)
{
    g_clip = read_trimmed_clip(RC_FUZZ_DATA_DIR "/mocap/cmu/35_01.bvh", 24, &g_clip_len);
    if (!g_clip) {
        fprintf(stderr, "fuzz_api: %s not found; using a tiny clip\n", RC_FUZZ_DATA_DIR "/mocap/cmu/35_01.bvh");
        g_clip = (char*)malloc(sizeof k_tiny);
        memcpy(g_clip, k_tiny, sizeof k_tiny);
        g_clip_len = (int32_t)sizeof k_tiny - 1;
    }
    return 0;
}

/* ---- checks of outputs ---------------------------------------------------------------------- */

static void check_state(const rc_character_state* s)
{
    FUZZ_ASSERT(s->phase >= RC_PHASE_KINEMATIC && s->phase <= RC_PHASE_FALLEN, "phase %d", s->phase);
    FUZZ_ASSERT(s->step_phase >= RC_STEP_NONE && s->step_phase <= RC_STEP_PLACE, "step_phase %d", s->step_phase);
    FUZZ_ASSERT(s->stepping_leg >= -1 && s->stepping_leg <= 1, "stepping_leg %d", s->stepping_leg);
    FUZZ_ASSERT(s->step_count >= 0, "step_count %d", s->step_count);
    fuzz_finite(s->com, 3, "state.com");
    fuzz_finite(s->com_velocity, 3, "state.com_velocity");
    fuzz_finite(s->foot_target, 3, "state.foot_target");
    fuzz_finite(&s->tilt, 1, "state.tilt");
    fuzz_finite(&s->heading, 1, "state.heading");
    fuzz_finite(&s->phase_time, 1, "state.phase_time");
    FUZZ_ASSERT((s->foot_contact[0] & ~1) == 0 && (s->foot_contact[1] & ~1) == 0, "foot_contact %d %d",
                s->foot_contact[0], s->foot_contact[1]);
    FUZZ_ASSERT(s->ground_contacts < (1u << RC_BODY_COUNT), "ground_contacts %#x", s->ground_contacts);
    fuzz_finite((const float*)&s->assist, (int)(sizeof s->assist / sizeof(float)), "state.assist");
    fuzz_finite(s->root_offset, 3, "state.root_offset");
    fuzz_finite(&s->root_yaw_offset, 1, "state.root_yaw_offset");
    fuzz_finite(s->assist_impulse, 4, "state.assist_impulse");
    FUZZ_ASSERT(s->legs_touching == 0 || s->legs_touching == 1, "legs_touching %d", s->legs_touching);
    fuzz_finite(&s->last_step_length, 1, "state.last_step_length");
}

static void check_state_ext(const rc_character_state_ext* x, const rc_character_state* s)
{
    FUZZ_ASSERT(x->absorbing == 0 || x->absorbing == 1, "absorbing %d", x->absorbing);
    FUZZ_ASSERT(!x->absorbing || s->phase == RC_PHASE_KINEMATIC || s->phase == RC_PHASE_BLENDING, "absorbing in phase %d",
                s->phase);
    fuzz_finite(x->sway_offset, 3, "state.sway_offset");
    fuzz_finite(x->foot_load, 2, "state.foot_load");
    FUZZ_ASSERT(x->foot_load[0] >= 0.0f && x->foot_load[1] >= 0.0f, "negative foot load %g %g", (double)x->foot_load[0],
                (double)x->foot_load[1]);
    fuzz_finite(x->helper_momentum, 3, "state.helper_momentum");
    fuzz_finite(&x->helper_yaw_momentum, 1, "state.helper_yaw_momentum");
    FUZZ_ASSERT(x->pin_friction_ratio >= 0.0f && x->pin_friction_ratio <= 1000.0f, "pin_friction_ratio %g",
                (double)x->pin_friction_ratio);
}

static void check_transform(const rc_transform* t, const char* what, int i)
{
    fuzz_finite(t->position, 3, what);
    fuzz_unit_quat(t->rotation, what, i);
}

/* ---- handles -------------------------------------------------------------------------------- */

static rc_world_id pick_world(fuzz_stream* s)
{
    uint8_t b = fs_u8(s) % (NW + 2);
    if (b < NW) return W[b];
    if (b == NW) return (rc_world_id){0, 0};
    rc_world_id f = {fs_int(s, 1, RC_MAX_WORLDS), fs_u32(s)};
    return f;
}

static rc_character_id pick_char(fuzz_stream* s)
{
    uint8_t b = fs_u8(s) % (NC + 2);
    if (b < NC) return C[b];
    if (b == NC) return (rc_character_id){0, 0};
    rc_character_id f = {fs_int(s, 1, RC_MAX_CHARACTERS), fs_u32(s)};
    return f;
}

static rc_motion_id pick_motion(fuzz_stream* s)
{
    uint8_t b = fs_u8(s) % (NM + 2);
    if (b < NM) return M[b];
    if (b == NM) return (rc_motion_id){0, 0};
    rc_motion_id f = {fs_int(s, 1, RC_MAX_MOTIONS), fs_u32(s)};
    return f;
}

/* ---- struct mutation: any 32-bit field set to an extreme ------------------------------------- */

static int is_int_field(size_t off, const size_t* ints, int n)
{
    for (int i = 0; i < n; ++i)
        if (ints[i] == off) return 1;
    return 0;
}

static void mutate_words(fuzz_stream* s, void* obj, size_t size, const size_t* ints, int nints)
{
    int k = fs_u8(s) % 4; /* how many fields */
    for (int i = 0; i < k; ++i) {
        size_t off = 4u * (size_t)(fs_u8(s) % (size / 4));
        if (off == 0 || is_int_field(off, ints, nints)) {
            int32_t v = off == 0 || (ints[0] != 0 && off == ints[0]) ? (int32_t)(fs_u8(s) * 4) : fs_int(s, -2, 16);
            memcpy((char*)obj + off, &v, 4);
        } else {
            float v = fs_float(s);
            memcpy((char*)obj + off, &v, 4);
        }
    }
}

/* A def whose struct_size is smaller than the struct is passed as exactly that many bytes on the
 * heap (as an older caller would have them), so ASan sees any read past what the caller gave. */
static const void* caller_bytes(const void* def, size_t full, void** owned)
{
    uint32_t size;
    memcpy(&size, def, sizeof size);
    *owned = NULL;
    if (size == 0 || size >= full) return def;
    *owned = malloc(size);
    memcpy(*owned, def, size);
    return *owned;
}

static rc_world_def world_def(fuzz_stream* s)
{
    rc_world_def d = rc_default_world_def();
    static const size_t ints[] = {0, offsetof(rc_world_def, ground_enabled), offsetof(rc_world_def, max_substeps),
                                  offsetof(rc_world_def, solver_iterations), offsetof(rc_world_def, seed),
                                  offsetof(rc_world_def, thread_count)};
    mutate_words(s, &d, sizeof d, ints, 6);
    if (fs_u8(s) < 16) d.struct_size = sizeof d; /* mostly keep the size right, so the rest is reached */
    else if (d.struct_size != sizeof d && (fs_u8(s) & 1)) d.struct_size = sizeof d;
    /* bounded cost per step */
    if (d.max_substeps > 8 && d.max_substeps <= 10000) d.max_substeps = 8;
    if (d.solver_iterations > 20 && d.solver_iterations <= 1000) d.solver_iterations = 20;
    return d;
}

static void mutate_params(fuzz_stream* s, rc_params* p)
{
    static const size_t ints[] = {0, offsetof(rc_params, max_steps), offsetof(rc_params, placement)};
    mutate_words(s, p, sizeof *p, ints, 3);
    if (p->struct_size != sizeof *p && (fs_u8(s) & 3)) p->struct_size = sizeof *p;
}

static rc_character_def character_def(fuzz_stream* s)
{
    rc_character_def d = rc_default_character_def();
    static const size_t ints[] = {0, offsetof(rc_character_def, self_collision), offsetof(rc_character_def, user_data),
                                  offsetof(rc_character_def, params) + offsetof(rc_params, struct_size),
                                  offsetof(rc_character_def, params) + offsetof(rc_params, max_steps),
                                  offsetof(rc_character_def, params) + offsetof(rc_params, placement)};
    uint8_t how = fs_u8(s);
    d.position[0] = (float)(how % 5) * 1.5f;
    d.position[2] = (float)((how >> 3) % 3) * 1.5f;
    if (how & 0x80) mutate_words(s, &d, sizeof d, ints, 6);
    if (d.struct_size != sizeof d && (fs_u8(s) & 3)) d.struct_size = sizeof d;
    if (d.params.struct_size != sizeof d.params && (fs_u8(s) & 3)) d.params.struct_size = sizeof d.params;
    return d;
}

static void pose_from(fuzz_stream* s, rc_pose* p)
{
    uint8_t b = fs_u8(s);
    switch (b % 4) {
    case 0: *p = g_pose; break;
    case 1: CALL(rc_bind_pose(1.75f, p)); break;
    case 2: memset(p, 0, sizeof *p); p->root_rotation[3] = 1.0f; for (int j = 0; j < RC_JOINT_COUNT; ++j) p->joint_rotations[j][3] = 1.0f; break;
    default: {
        rc_character_id c = pick_char(s);
        if (rc_character_get_pose(c, p) != RC_OK) *p = g_pose;
    }
    }
    if (b & 0x80) {
        int k = fs_u8(s) % 6;
        for (int i = 0; i < k; ++i) {
            uint8_t w = fs_u8(s) % 61;
            if (w >= 59) p->foot_contact[w - 59] = fs_int(s, -1, 1);
            else ((float*)p)[w] = fs_float(s);
        }
    }
    if (b & 0x40) { /* a whole quaternion extreme: huge, tiny, zero */
        static const float qs[6][4] = {{0, 0, 0, 1e30f}, {3e19f, 0, 0, 0}, {3.4e38f, 3.4e38f, 0, 0},
                                       {1e-3f, 0, 0, 1e-3f}, {0, 0, 0, 0}, {1e-30f, 1e-30f, 1e-30f, 1e-30f}};
        uint8_t j = fs_u8(s) % (RC_JOINT_COUNT + 1);
        float* q = j == RC_JOINT_COUNT ? p->root_rotation : p->joint_rotations[j];
        memcpy(q, qs[fs_u8(s) % 6], sizeof qs[0]);
    }
}

/* ---- the log callback ----------------------------------------------------------------------- */

static void track_motion(rc_motion_id m)
{
    for (int i = 0; i < NM; ++i)
        if (!rc_motion_is_valid(M[i])) {
            M[i] = m;
            return;
        }
    CALL(rc_motion_destroy(m));
}

static void log_cb(int32_t level, const char* message, void* user)
{
    FUZZ_ASSERT(level >= RC_LOG_ERROR && level <= RC_LOG_DEBUG, "log level %d", level);
    FUZZ_ASSERT(message != NULL && message[0] != '\0', "an empty log message");
    FUZZ_ASSERT(user == (void*)&g_cb_calls, "log user data %p", user);
    FUZZ_ASSERT(!g_in_cb, "the log callback was entered from inside itself");
    g_cb_calls++;
    if (g_cb_calls > 4000) return;
    g_in_cb = 1;
    int k = g_cb_arg;
    switch (g_cb_mode) {
    case 1: {
        rc_character_state st;
        if (CALL(rc_character_get_state(C[k % NC], &st)) == RC_OK) check_state(&st);
        break;
    }
    case 2:
        if (g_steps < MAX_STEPS) {
            g_steps++;
            CALL(rc_world_step(W[k % NW], 1.0f / 60.0f, NULL));
        }
        break;
    case 3: CALL(rc_world_destroy(W[k % NW])); break;
    case 4: CALL(rc_character_destroy(C[k % NC])); break;
    case 5: CALL(rc_motion_destroy(M[k % NM])); break;
    case 6: CALL(rc_set_log_callback(NULL, NULL, RC_LOG_WARNING)); break;
    case 7: {
        rc_motion_id m;
        if (!rc_motion_is_valid(M[k % NM]) && CALL(rc_motion_load_bvh_memory(k_tiny, (int32_t)sizeof k_tiny - 1, NULL, &m)) == RC_OK)
            track_motion(m);
        break;
    }
    case 8: {
        float f[3] = {0, 0, 300};
        CALL(rc_character_apply_force(C[k % NC], RC_BODY_CHEST, f, NULL, RC_SPACE_WORLD, 0.1f));
        break;
    }
    default: break;
    }
    g_in_cb = 0;
}

/* ---- operations ----------------------------------------------------------------------------- */

enum {
    OP_WORLD_CREATE, OP_WORLD_DESTROY, OP_STEP, OP_WORLDS_STEP, OP_GRAVITY, OP_WORLD_QUERY,
    OP_CHAR_CREATE, OP_CHAR_DESTROY, OP_SET_TARGET, OP_SET_TARGETS, OP_GET_POSE, OP_GET_POSES,
    OP_BODIES, OP_FORCE, OP_IMPULSE, OP_RESET, OP_ACTIVATE, OP_ALIGNMENT, OP_PARAMS, OP_STATE,
    OP_EVENTS, OP_LOG, OP_MOTION_LOAD, OP_MOTION_SAMPLE, OP_MOTION_TARGET, OP_MOTION_RECORD,
    OP_MOTION_SAVE, OP_MOTION_MISC, OP_MOTION_DESTROY, OP_NAMES, OP_COUNT
};

static void op_world_create(fuzz_stream* s)
{
    int i = fs_u8(s) % NW;
    if (rc_world_is_valid(W[i]) && (fs_u8(s) & 1)) CALL(rc_world_destroy(W[i]));
    if (rc_world_is_valid(W[i])) return;
    rc_world_def d = world_def(s);
    rc_world_id w = {77, 77};
    void* owned;
    int32_t r = CALL(rc_world_create((const rc_world_def*)caller_bytes(&d, sizeof d, &owned), &w));
    free(owned);
    if (r == RC_OK) W[i] = w;
    else FUZZ_ASSERT(w.index1 == 0 && w.generation == 0, "a failed world_create left a handle");
}

static void op_step(fuzz_stream* s)
{
    rc_world_id w = pick_world(s);
    float dt = fs_float(s);
    int32_t n = -1;
    if (g_steps >= MAX_STEPS) return;
    g_steps++;
    int32_t r = CALL(rc_world_step(w, dt, (fs_u8(s) & 1) ? NULL : &n));
    if (r == RC_OK) FUZZ_ASSERT(n == -1 || (n >= 0 && n <= 10000), "substeps %d", n);
}

static void op_worlds_step(fuzz_stream* s)
{
    rc_world_id ws[4];
    int32_t count = fs_int(s, 0, 4);
    for (int i = 0; i < 4; ++i) ws[i] = pick_world(s);
    if (count > 4) count = 4;
    float dt = fs_float(s);
    if (g_steps + 2 >= MAX_STEPS) return;
    g_steps += 2;
    int32_t failed = 99;
    int32_t r = CALL(rc_worlds_step((fs_u8(s) & 7) ? ws : NULL, count, dt, &failed));
    if (r == RC_OK) FUZZ_ASSERT(failed == -1, "worlds_step OK with failed index %d", failed);
}

static void op_world_query(fuzz_stream* s)
{
    rc_world_id w = pick_world(s);
    double t = -1;
    int32_t n = -1;
    if (CALL(rc_world_get_time(w, &t)) == RC_OK) FUZZ_ASSERT(isfinite(t) && t >= 0, "world time %g", t);
    if (CALL(rc_world_get_character_count(w, &n)) == RC_OK) FUZZ_ASSERT(n >= 0 && n <= RC_MAX_CHARACTERS, "count %d", n);
    FUZZ_ASSERT(rc_world_is_valid(w) == (CALL(rc_world_get_time(w, &t)) == RC_OK), "is_valid disagrees with get_time");
}

static void op_char_create(fuzz_stream* s)
{
    int i = fs_u8(s) % NC;
    if (rc_character_is_valid(C[i]) && (fs_u8(s) & 1)) CALL(rc_character_destroy(C[i]));
    if (rc_character_is_valid(C[i])) return;
    rc_world_id w = pick_world(s);
    rc_character_def d = character_def(s);
    rc_character_id c = {77, 77};
    void* owned;
    int32_t r = CALL(rc_character_create(w, (const rc_character_def*)caller_bytes(&d, sizeof d, &owned), &c));
    free(owned);
    if (r == RC_OK) {
        C[i] = c;
        rc_world_id got;
        CALL(rc_character_get_world(c, &got));
        FUZZ_ASSERT(got.index1 == w.index1 && got.generation == w.generation, "character's world differs");
        uint32_t ud = 0;
        CALL(rc_character_get_user_data(c, &ud));
        FUZZ_ASSERT(ud == d.user_data, "user data %u, def %u", ud, d.user_data);
    }
    rc_proportions pr;
    r = CALL(rc_resolve_proportions((const rc_character_def*)caller_bytes(&d, sizeof d, &owned), &pr));
    free(owned);
    if (r == RC_OK) fuzz_finite((const float*)&pr, (int)(sizeof pr / 4), "proportions");
}

static void op_set_targets(fuzz_stream* s)
{
    rc_character_id cs[4];
    rc_pose ps[4];
    int32_t count = fs_int(s, 0, 4);
    if (count > 4) count = 4;
    for (int i = 0; i < 4; ++i) {
        cs[i] = pick_char(s);
        pose_from(s, &ps[i]);
    }
    CALL(rc_characters_set_target_poses(cs, ps, count));
}

static void op_get_poses(fuzz_stream* s)
{
    rc_character_id cs[4];
    rc_pose ps[4];
    int32_t count = fs_int(s, 0, 4);
    if (count > 4) count = 4;
    for (int i = 0; i < 4; ++i) cs[i] = pick_char(s);
    if (CALL(rc_characters_get_poses(cs, ps, count)) == RC_OK)
        for (int i = 0; i < count; ++i) fuzz_check_pose(&ps[i], "get_poses");
}

static void op_bodies(fuzz_stream* s)
{
    rc_character_id c = pick_char(s);
    rc_transform t[RC_BODY_COUNT + 2];
    float v[3 * (RC_BODY_COUNT + 2)];
    int32_t cap = fs_int(s, 0, RC_BODY_COUNT);
    if (cap > RC_BODY_COUNT + 2) cap = RC_BODY_COUNT + 2;
    int32_t n = -1;
    uint8_t which = fs_u8(s) % 3;
    int null_buf = (fs_u8(s) & 7) == 0;
    int32_t r;
    if (which == 0) {
        r = CALL(rc_character_get_body_transforms(c, null_buf ? NULL : t, cap, &n));
        if (r == RC_OK && !null_buf && cap > 0)
            for (int i = 0; i < n; ++i) check_transform(&t[i], "body transform", i);
    } else if (which == 1) {
        r = CALL(rc_character_get_body_sizes(c, null_buf ? NULL : v, cap, &n));
        if (r == RC_OK && !null_buf && cap > 0) {
            fuzz_finite(v, 3 * n, "body size");
            for (int i = 0; i < 3 * n; ++i) FUZZ_ASSERT(v[i] > 0, "body size %g", (double)v[i]);
        }
    } else {
        r = CALL(rc_character_get_body_masses(c, null_buf ? NULL : v, cap, &n));
        if (r == RC_OK && !null_buf && cap > 0) {
            fuzz_finite(v, n, "body mass");
            for (int i = 0; i < n; ++i) FUZZ_ASSERT(v[i] > 0, "body mass %g", (double)v[i]);
        }
    }
    if (r == RC_OK) FUZZ_ASSERT(n == RC_BODY_COUNT, "body count %d", n);
}

static void op_force(fuzz_stream* s, int impulse)
{
    rc_character_id c = pick_char(s);
    int32_t body = fs_int(s, 0, RC_BODY_COUNT - 1);
    float f[3], pt[3];
    for (int i = 0; i < 3; ++i) f[i] = fs_float(s) * (float)(1 + fs_u8(s) % 4) * 50.0f;
    uint8_t b = fs_u8(s);
    for (int i = 0; i < 3; ++i) pt[i] = (b & 1) ? fs_float(s) * 0.1f : 0.0f;
    int32_t space = fs_int(s, RC_SPACE_WORLD, RC_SPACE_LOCAL);
    const float* point = (b & 2) ? pt : NULL;
    const float* force = (b & 0xF0) == 0xF0 ? NULL : f;
    if (impulse) CALL(rc_character_apply_impulse(c, body, force, point, space));
    else CALL(rc_character_apply_force(c, body, force, point, space, fs_float(s)));
}

static void op_alignment(fuzz_stream* s)
{
    rc_character_id c = pick_char(s);
    rc_transform t;
    if (CALL(rc_character_get_alignment(c, &t)) == RC_OK) check_transform(&t, "alignment", 0);
    else memset(&t, 0, sizeof t), t.rotation[3] = 1;
    if (fs_u8(s) & 1) {
        int k = fs_u8(s) % 4;
        for (int i = 0; i < k; ++i) ((float*)&t)[fs_u8(s) % 7] = fs_float(s);
        CALL(rc_character_set_alignment(c, (fs_u8(s) & 15) ? &t : NULL));
        if (CALL(rc_character_get_alignment(c, &t)) == RC_OK) check_transform(&t, "alignment after set", 0);
    }
}

static void op_params(fuzz_stream* s)
{
    rc_character_id c = pick_char(s);
    rc_params p;
    if (CALL(rc_character_get_params(c, &p)) == RC_OK) {
        FUZZ_ASSERT(p.struct_size == sizeof p, "params struct_size %u", p.struct_size);
        fuzz_finite(p.kp, 3 * RC_JOINT_COUNT + 2, "params kp/kv/max_torque");
    } else {
        p = rc_default_params();
    }
    mutate_params(s, &p);
    void* owned;
    const rc_params* pp = (const rc_params*)caller_bytes(&p, sizeof p, &owned);
    CALL(rc_character_set_params(c, (fs_u8(s) & 31) ? pp : NULL));
    free(owned);
}

static void op_events(fuzz_stream* s)
{
    rc_character_id c = pick_char(s);
    rc_event ev[8];
    int32_t cap = fs_int(s, 0, 8), n = -1;
    if (cap > 8) cap = 8;
    if (CALL(rc_character_poll_events(c, ev, cap, &n)) == RC_OK) {
        FUZZ_ASSERT(n >= 0 && n <= cap, "%d events in %d", n, cap);
        for (int i = 0; i < n; ++i) {
            FUZZ_ASSERT(ev[i].type >= RC_EVENT_REACT && ev[i].type <= RC_EVENT_ABSORBED, "event type %d", ev[i].type);
            FUZZ_ASSERT(isfinite(ev[i].time) && ev[i].time >= 0, "event time %g", ev[i].time);
            fuzz_finite(ev[i].position, 3, "event position");
        }
    }
}

static void op_log(fuzz_stream* s)
{
    uint8_t b = fs_u8(s);
    g_cb_mode = b % 9;
    g_cb_arg = fs_u8(s);
    int32_t level = fs_int(s, RC_LOG_ERROR, RC_LOG_DEBUG);
    CALL(rc_set_log_callback((b & 0x80) ? NULL : log_cb, (void*)&g_cb_calls, level));
}

static rc_motion_load_def load_def(fuzz_stream* s)
{
    static const float scales[8] = {1.0f, 0.056444f, 0.01f, 1e-6f, 1e6f, 0.0f, NAN, 2.0f};
    rc_motion_load_def d = rc_default_motion_load_def();
    uint8_t b = fs_u8(s);
    d.scale = (b & 0x80) ? scales[b % 8] : 0.056444f;
    d.first_frame = (b & 0x40) ? fs_int(s, 0, 30) : 1;
    if (b & 0x20) {
        float* c = &d.contact.height_on;
        c[fs_u8(s) % 4] = fs_float(s);
    }
    return d;
}

static void op_motion_load(fuzz_stream* s)
{
    int i = fs_u8(s) % NM;
    if (rc_motion_is_valid(M[i]) && (fs_u8(s) & 1)) CALL(rc_motion_destroy(M[i]));
    if (rc_motion_is_valid(M[i])) return;
    uint8_t which = fs_u8(s);
    rc_motion_load_def d = load_def(s);
    rc_motion_id m = {77, 77};
    int32_t r;
    if (which % 4 == 3) { /* a text from the input */
        int32_t len = fs_u8(s);
        if ((size_t)len > s->n) len = (int32_t)s->n;
        r = CALL(rc_motion_load_bvh_memory(len ? (const char*)s->p : "", len, &d, &m));
        s->p += len, s->n -= (size_t)len;
    } else if (which % 4 == 2) {
        d.scale = 1.0f, d.first_frame = 0;
        r = CALL(rc_motion_load_bvh_memory(k_tiny, (int32_t)sizeof k_tiny - 1, (which & 0x80) ? NULL : &d, &m));
    } else {
        r = CALL(rc_motion_load_bvh_memory(g_clip, g_clip_len, &d, &m));
    }
    if (r == RC_OK) M[i] = m;
}

static void op_motion_sample(fuzz_stream* s)
{
    rc_motion_id m = pick_motion(s);
    double t = (double)fs_float(s);
    int32_t loop = fs_int(s, RC_LOOP_NONE, RC_LOOP_ADVANCE);
    rc_pose p;
    rc_retarget_error e;
    if (CALL(rc_motion_sample_pose(m, t, loop, &p, (fs_u8(s) & 1) ? &e : NULL)) == RC_OK) {
        fuzz_check_pose(&p, "sample_pose");
        g_pose = p;
    }
    float q[4 * 64], tr[3 * 64];
    int32_t n = -1, cap = fs_int(s, 0, 64);
    if (cap > 64) cap = 64;
    if (CALL(rc_motion_sample_joints(m, t, loop, q, tr, cap, &n)) == RC_OK && cap > 0)
        for (int j = 0; j < n; ++j) fuzz_unit_quat(q + 4 * j, "sample_joints", j);
}

static void op_motion_target(fuzz_stream* s)
{
    rc_motion_id m = pick_motion(s);
    uint8_t b = fs_u8(s);
    if (b & 1) {
        rc_proportions pr;
        float h = 0;
        if (CALL(rc_motion_fit_proportions(m, &pr, &h)) == RC_OK) {
            fuzz_finite((const float*)&pr, (int)(sizeof pr / 4), "fitted proportions");
            if (b & 2) ((float*)&pr)[fs_u8(s) % 16] = fs_float(s);
            CALL(rc_motion_set_target(m, (b & 4) ? fs_float(s) : h, (b & 8) ? &pr : NULL));
        }
    } else {
        CALL(rc_motion_set_target(m, fs_float(s), NULL));
    }
    if (b & 0x10) {
        rc_contact_def cd = rc_default_contact_def();
        if (b & 0x20) (&cd.height_on)[fs_u8(s) % 4] = fs_float(s);
        if (b & 0x40) cd.min_frames = fs_int(s, 1, 1000);
        CALL(rc_motion_detect_contacts(m, (b & 0x80) ? NULL : &cd));
    }
}

static void op_motion_record(fuzz_stream* s)
{
    rc_motion_id src = pick_motion(s);
    uint8_t b = fs_u8(s);
    if (b & 1) { /* a new recording into a free slot */
        rc_motion_id rec;
        if (CALL(rc_motion_create_recording(src, fs_float(s), &rec)) == RC_OK) track_motion(rec);
        return;
    }
    if (b & 2) {
        rc_pose p;
        pose_from(s, &p);
        CALL(rc_motion_append_pose(src, (b & 0x80) ? NULL : &p));
    } else {
        float v[64];
        int32_t count = fs_int(s, 0, 64);
        if (count > 64) count = 64;
        for (int i = 0; i < 64; ++i) v[i] = (i < 8) ? fs_float(s) : 0.0f;
        CALL(rc_motion_append_frame(src, v, count));
    }
    if (b & 4) {
        rc_pose p;
        pose_from(s, &p);
        float q[4 * 64], root[3];
        int32_t n = -1;
        if (CALL(rc_motion_pose_to_joints(src, &p, q, root, 64, &n)) == RC_OK) {
            for (int j = 0; j < n; ++j) fuzz_unit_quat(q + 4 * j, "pose_to_joints", j);
            fuzz_finite(root, 3, "pose_to_joints root");
        }
        float v[256];
        if (CALL(rc_motion_pose_to_channels(src, &p, v, 256, &n)) == RC_OK) fuzz_finite(v, n, "pose_to_channels");
    }
}

static void op_motion_save(fuzz_stream* s)
{
    rc_motion_id m = pick_motion(s);
    float scale = (fs_u8(s) & 1) ? fs_float(s) : 1.0f;
    int32_t len = -1;
    if (CALL(rc_motion_save_bvh_memory(m, scale, NULL, 0, &len)) != RC_OK) return;
    FUZZ_ASSERT(len > 0, "saved length %d", len);
    char* text = (char*)malloc((size_t)len + 1);
    int32_t len2 = -1;
    int32_t r = CALL(rc_motion_save_bvh_memory(m, scale, text, len + 1, &len2));
    FUZZ_ASSERT(r == RC_OK && len2 == len, "save: %s, %d of %d", rc_result_string(r), len2, len);
    /* the save takes scales in (0, 1e6], a load only [1e-6, 1e6]: reload where a load can */
    if (!(scale >= 1e-6f)) {
        free(text);
        return;
    }
    rc_motion_load_def d = rc_default_motion_load_def();
    d.scale = scale;
    rc_motion_id again;
    r = CALL(rc_motion_load_bvh_memory(text, len, &d, &again));
    if (r != RC_OK) {
        fprintf(stderr, "---- saved text ----\n%.*s\n----\n", len > 4000 ? 4000 : len, text);
        FUZZ_FAIL("a saved text (scale %g) does not load: %s (%s)", (double)scale, rc_result_string(r), rc_last_error());
    }
    free(text);
    track_motion(again);
}

static void op_motion_misc(fuzz_stream* s)
{
    rc_motion_id m = pick_motion(s);
    uint8_t b = fs_u8(s);
    switch (b % 5) {
    case 0: {
        static const char* names[] = {"Hips", "LeftFoot", "RightToeBase", "Spine1", "head", "mixamorig:LeftArm", "", "Nope", NULL};
        int32_t slot = fs_int(s, 0, RC_MOTION_SLOT_COUNT - 1);
        CALL(rc_motion_map_body(m, slot, names[fs_u8(s) % 9]));
        int32_t ready = -1;
        if (CALL(rc_motion_is_mapped(m, &ready)) == RC_OK) FUZZ_ASSERT(ready == 0 || ready == 1, "mapped %d", ready);
        break;
    }
    case 1: {
        int32_t frames = 0;
        CALL(rc_motion_get_frame_count(m, &frames));
        CALL(rc_motion_drop_frames(m, fs_int(s, 0, frames), fs_int(s, 0, frames)));
        break;
    }
    case 2: {
        float v[512];
        int32_t n = -1, cap = fs_int(s, 0, 512);
        if (cap > 512) cap = 512;
        if (CALL(rc_motion_get_frame(m, fs_int(s, 0, 30), v, cap, &n)) == RC_OK && cap > 0) fuzz_finite(v, n, "frame");
        break;
    }
    case 3: {
        int32_t fl[2] = {0, 0}, frame = fs_int(s, 0, 30);
        if (b & 0x80) {
            fl[0] = fs_int(s, -1, 1), fl[1] = fs_int(s, -1, 1);
            CALL(rc_motion_set_contacts(m, frame, fl));
        } else if (CALL(rc_motion_get_contacts(m, frame, fl)) == RC_OK) {
            fuzz_contact_flag(fl[0], "contact");
            fuzz_contact_flag(fl[1], "contact");
        }
        break;
    }
    default: {
        char name[64];
        int32_t len = -1, joint = fs_int(s, 0, 40), cap = fs_int(s, 0, 64);
        if (cap > 64) cap = 64;
        if (CALL(rc_motion_get_joint_name(m, joint, name, cap, &len)) == RC_OK && cap > 0) /* 0: a size query */
            FUZZ_ASSERT((size_t)len == strlen(name), "joint name length %d of '%s'", len, name);
        float off[3];
        if (CALL(rc_motion_get_joint_offset(m, joint, off)) == RC_OK) fuzz_finite(off, 3, "joint offset");
    }
    }
}

static void op_names(fuzz_stream* s)
{
    char str[24];
    int32_t len = fs_u8(s) % (int32_t)sizeof str;
    for (int32_t i = 0; i < len; ++i) str[i] = (char)fs_u8(s);
    str[len] = '\0';
    int32_t body = -1;
    if (CALL(rc_body_from_name(str, &body)) == RC_OK) FUZZ_ASSERT(body >= 0 && body < RC_BODY_COUNT, "body %d", body);
    int32_t k = fs_int(s, 0, RC_JOINT_COUNT);
    FUZZ_ASSERT(rc_body_name(k) != NULL && rc_joint_name(k) != NULL, "a NULL name");
    FUZZ_ASSERT(rc_result_string(fs_int(s, -20, 5)) != NULL, "a NULL result string");
    int32_t sz = rc_struct_size(str);
    FUZZ_ASSERT(sz == -1 || sz > 0, "struct size %d", sz);
    int32_t off = rc_struct_offset("rc_pose", str);
    FUZZ_ASSERT(off == -1 || (off >= 0 && off < (int32_t)sizeof(rc_pose)), "offset %d", off);
    float lim[4];
    if (CALL(rc_joint_limits(k, lim)) == RC_OK) fuzz_finite(lim, 4, "joint limits");
    rc_pose p;
    if (CALL(rc_bind_pose(fs_float(s), &p)) == RC_OK) fuzz_check_pose(&p, "bind pose");
}

static void run_op(fuzz_stream* s, int op)
{
    switch (op) {
    case OP_WORLD_CREATE: op_world_create(s); break;
    case OP_WORLD_DESTROY: CALL(rc_world_destroy(pick_world(s))); break;
    case OP_STEP: op_step(s); break;
    case OP_WORLDS_STEP: op_worlds_step(s); break;
    case OP_GRAVITY: {
        rc_world_id w = pick_world(s);
        float g[3] = {fs_float(s), -9.81f * fs_float(s), fs_float(s)};
        CALL(rc_world_set_gravity(w, (fs_u8(s) & 15) ? g : NULL));
        break;
    }
    case OP_WORLD_QUERY: op_world_query(s); break;
    case OP_CHAR_CREATE: op_char_create(s); break;
    case OP_CHAR_DESTROY: CALL(rc_character_destroy(pick_char(s))); break;
    case OP_SET_TARGET: {
        rc_character_id c = pick_char(s);
        rc_pose p;
        pose_from(s, &p);
        CALL(rc_character_set_target_pose(c, (fs_u8(s) & 31) ? &p : NULL));
        break;
    }
    case OP_SET_TARGETS: op_set_targets(s); break;
    case OP_GET_POSE: {
        rc_pose p;
        if (CALL(rc_character_get_pose(pick_char(s), &p)) == RC_OK) {
            fuzz_check_pose(&p, "get_pose");
            g_pose = p;
        }
        break;
    }
    case OP_GET_POSES: op_get_poses(s); break;
    case OP_BODIES: op_bodies(s); break;
    case OP_FORCE: op_force(s, 0); break;
    case OP_IMPULSE: op_force(s, 1); break;
    case OP_RESET: CALL(rc_character_reset(pick_char(s))); break;
    case OP_ACTIVATE: {
        rc_character_id c = pick_char(s);
        CALL(rc_character_activate(c, fs_int(s, 0, 1)));
        break;
    }
    case OP_ALIGNMENT: op_alignment(s); break;
    case OP_PARAMS: op_params(s); break;
    case OP_STATE: {
        rc_character_state st;
        rc_character_id who = pick_char(s);
        if (CALL(rc_character_get_state(who, &st)) == RC_OK) {
            check_state(&st);
            rc_character_state_ext x;
            /* any struct_size: in range, only that many bytes are written; else refused */
            uint32_t size = (uint32_t)fs_int(s, 0, (int32_t)sizeof x + 8);
            memset(&x, 0xAB, sizeof x);
            x.struct_size = size;
            int32_t r = CALL(rc_character_get_state_ext(who, &x));
            if (size >= 8 && size <= sizeof x) {
                FUZZ_ASSERT(r == RC_OK, "get_state_ext(size %u) returned %d", (unsigned)size, (int)r);
                if (size == sizeof x) check_state_ext(&x, &st);
                for (uint32_t b = size; b < sizeof x; ++b)
                    FUZZ_ASSERT(((unsigned char*)&x)[b] == 0xAB, "get_state_ext wrote byte %u past struct_size %u", (unsigned)b,
                                (unsigned)size);
            } else {
                FUZZ_ASSERT(r == RC_ERR_INVALID_ARGUMENT, "get_state_ext(size %u) returned %d", (unsigned)size, (int)r);
            }
        }
        break;
    }
    case OP_EVENTS: op_events(s); break;
    case OP_LOG: op_log(s); break;
    case OP_MOTION_LOAD: op_motion_load(s); break;
    case OP_MOTION_SAMPLE: op_motion_sample(s); break;
    case OP_MOTION_TARGET: op_motion_target(s); break;
    case OP_MOTION_RECORD: op_motion_record(s); break;
    case OP_MOTION_SAVE: op_motion_save(s); break;
    case OP_MOTION_MISC: op_motion_misc(s); break;
    case OP_MOTION_DESTROY: CALL(rc_motion_destroy(pick_motion(s))); break;
    default: op_names(s); break;
    }
}

/* The promises at the end of an input: every live world steps, its characters are finite. */
static void final_checks(void)
{
    CALL(rc_set_log_callback(NULL, NULL, RC_LOG_WARNING));
    for (int i = 0; i < NW; ++i) {
        if (!rc_world_is_valid(W[i])) continue;
        for (int k = 0; k < 2; ++k) {
            int32_t r = CALL(rc_world_step(W[i], 1.0f / 60.0f, NULL));
            if (r == RC_ERR_INTERNAL && g_internal_reported < 5) {
                g_internal_reported++;
                fprintf(stderr, "fuzz_api: note: a world step reported RC_ERR_INTERNAL: %s\n", rc_last_error());
            }
            FUZZ_ASSERT(r == RC_OK || r == RC_ERR_SIMULATION || r == RC_ERR_INTERNAL,
                        "a live world no longer steps: %s (%s)", rc_result_string(r), rc_last_error());
        }
    }
    for (int i = 0; i < NC; ++i) {
        if (!rc_character_is_valid(C[i])) continue;
        rc_character_state st;
        rc_pose p;
        FUZZ_ASSERT(CALL(rc_character_get_state(C[i], &st)) == RC_OK, "get_state of a live character failed");
        check_state(&st);
        FUZZ_ASSERT(CALL(rc_character_get_pose(C[i], &p)) == RC_OK, "get_pose of a live character failed");
        fuzz_check_pose(&p, "final pose");
        rc_transform t[RC_BODY_COUNT];
        int32_t n;
        FUZZ_ASSERT(CALL(rc_character_get_body_transforms(C[i], t, RC_BODY_COUNT, &n)) == RC_OK, "body transforms failed");
        for (int b = 0; b < n; ++b) check_transform(&t[b], "final body", b);
    }
}

int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size)
{
    fuzz_stream s = {data, size};
    memset(W, 0, sizeof W);
    memset(C, 0, sizeof C);
    memset(M, 0, sizeof M);
    g_steps = 0;
    g_cb_mode = g_cb_arg = g_cb_calls = g_in_cb = 0;
    CALL(rc_bind_pose(1.75f, &g_pose));
    /* most programs want a world with a character to act on: the first byte's top bit skips it */
    if (!(fs_u8(&s) & 0x80)) {
        rc_world_def wd = rc_default_world_def();
        wd.max_substeps = 8, wd.substep = 1.0f / 120.0f, wd.solver_iterations = 10;
        FUZZ_ASSERT(CALL(rc_world_create(&wd, &W[0])) == RC_OK, "the default world");
        rc_character_def cd = rc_default_character_def();
        FUZZ_ASSERT(CALL(rc_character_create(W[0], &cd, &C[0])) == RC_OK, "the default character");
    }
    for (int ops = 0; ops < MAX_OPS && s.n > 0; ++ops) run_op(&s, fs_u8(&s) % OP_COUNT);
    final_checks();
    for (int i = 0; i < NW; ++i)
        if (rc_world_is_valid(W[i])) FUZZ_ASSERT(CALL(rc_world_destroy(W[i])) == RC_OK, "destroying a live world");
    for (int i = 0; i < NM; ++i)
        if (rc_motion_is_valid(M[i])) FUZZ_ASSERT(CALL(rc_motion_destroy(M[i])) == RC_OK, "destroying a live motion");
    for (int i = 0; i < NC; ++i) FUZZ_ASSERT(!rc_character_is_valid(C[i]), "a character outlived its world");
    return 0;
}
