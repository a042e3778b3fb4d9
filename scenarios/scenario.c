#define _POSIX_C_SOURCE 199309L
#include "scenario.h"

#include <stddef.h>
#include <math.h>
#include <stdlib.h>
#include <string.h>
#include <time.h>

#define DEG 0.017453292519943295f

static double wall_now(void)
{
    struct timespec ts;
    clock_gettime(CLOCK_MONOTONIC, &ts);
    return (double)ts.tv_sec + 1e-9 * (double)ts.tv_nsec;
}

const char* rc_scn_motion_name(rc_scn_motion m)
{
    static const char* n[] = {"stand", "walk", "run", "clip"};
    return (m >= 0 && m <= 3) ? n[m] : "?";
}

const char* rc_scn_onset_name(int32_t onset)
{
    static const char* n[] = {"none", "left_heel_strike", "mid_stance", "right_heel_strike"};
    return (onset >= 0 && onset <= 3) ? n[onset] : "?";
}

int32_t rc_scn_part_body(const char* part, int32_t* body, int32_t* at_top)
{
    *at_top = strstr(part, "shoulder") != NULL; /* the shoulders are hit at the top of the arm */
    return rc_body_from_name(part, body);
}

rc_scn_case rc_scn_make(rc_scn_motion motion, const char* part, float dir_deg, float impulse_ns, int32_t onset,
                        int32_t placement)
{
    rc_scn_case c;
    memset(&c, 0, sizeof c);
    c.motion = motion;
    c.onset = onset;
    c.onset_clip_s = -1.0; /* the gait phase decides */
    c.placement = placement;
    c.push_count = 1;
    snprintf(c.pushes[0].part, sizeof c.pushes[0].part, "%s", part);
    c.pushes[0].dir_deg = dir_deg;
    c.pushes[0].force_n = impulse_ns / 0.1f;
    c.pushes[0].duration_s = 0.1f;
    c.impulse_ns = impulse_ns;
    return c;
}

rc_scn_case rc_scn_successive(int32_t placement)
{
    /* paper Fig. 8: walking, head from the front, then chest, then left shoulder, 0.3 s apart */
    rc_scn_case c = rc_scn_make(RC_SCN_WALK, "head", 180.0f, 30.0f, RC_ONSET_MID_STANCE, placement);
    snprintf(c.name, sizeof c.name, "successive");
    c.push_count = 3;
    snprintf(c.pushes[1].part, sizeof c.pushes[1].part, "chest");
    c.pushes[1].dir_deg = 180.0f, c.pushes[1].force_n = 300.0f, c.pushes[1].duration_s = 0.1f, c.pushes[1].delay_s = 0.3f;
    snprintf(c.pushes[2].part, sizeof c.pushes[2].part, "left_shoulder");
    c.pushes[2].dir_deg = 270.0f, c.pushes[2].force_n = 300.0f, c.pushes[2].duration_s = 0.1f, c.pushes[2].delay_s = 0.6f;
    return c;
}

rc_scn_case rc_scn_sustained(int32_t placement)
{
    rc_scn_case c = rc_scn_make(RC_SCN_STAND, "chest", 0.0f, 120.0f, RC_ONSET_NONE, placement);
    snprintf(c.name, sizeof c.name, "sustained");
    c.pushes[0].force_n = 60.0f;
    c.pushes[0].duration_s = 2.0f;
    return c;
}

/* A small deterministic generator for the random sequences (the same seed, the same case on
 * every machine). */
static uint32_t lcg_next(uint32_t* state)
{
    *state = *state * 1664525u + 1013904223u;
    return *state;
}

static float lcg_uniform(uint32_t* state, float lo, float hi)
{
    return lo + (hi - lo) * (float)((lcg_next(state) >> 8) & 0xFFFFFFu) / 16777216.0f;
}

rc_scn_case rc_scn_random(rc_scn_motion motion, uint32_t seed, int32_t small, int32_t placement, double clip_duration)
{
    static const char* parts[] = {"pelvis",         "belly",          "chest",         "head",
                                  "left_shoulder",  "right_shoulder", "left_forearm",  "right_forearm",
                                  "left_thigh",     "right_thigh",    "left_shin",     "right_shin"};
    const int n_parts = (int)(sizeof parts / sizeof parts[0]);
    uint32_t st = seed * 2654435761u + 12345u;
    for (int i = 0; i < 4; ++i) lcg_next(&st);
    rc_scn_case c;
    memset(&c, 0, sizeof c);
    snprintf(c.family, sizeof c.family, "%s", small ? "random_small" : "random");
    c.motion = motion;
    c.placement = placement;
    c.seed = seed;
    c.onset_clip_s = motion == RC_SCN_STAND ? -1.0 : (double)lcg_uniform(&st, 0.0f, (float)clip_duration);
    c.push_count = 1 + (int32_t)(lcg_next(&st) % 6u);
    float delay = 0.0f;
    for (int i = 0; i < c.push_count; ++i) {
        rc_scn_push* p = &c.pushes[i];
        snprintf(p->part, sizeof p->part, "%s", parts[lcg_next(&st) % (uint32_t)n_parts]);
        p->dir_deg = lcg_uniform(&st, 0.0f, 360.0f);
        p->duration_s = lcg_uniform(&st, 0.05f, 0.25f);
        float imp = small ? lcg_uniform(&st, 5.0f, 19.9f) : lcg_uniform(&st, 10.0f, 60.0f);
        p->force_n = imp / p->duration_s;
        if (i > 0) delay += lcg_uniform(&st, 0.05f, 1.5f);
        p->delay_s = delay;
    }
    c.impulse_ns = c.pushes[0].force_n * c.pushes[0].duration_s;
    return c;
}

rc_scn_case rc_scn_activation(rc_scn_motion motion, double clip_s, int32_t placement)
{
    rc_scn_case c;
    memset(&c, 0, sizeof c);
    snprintf(c.family, sizeof c.family, "activation");
    c.motion = motion;
    c.placement = placement;
    c.onset_clip_s = clip_s;
    c.activate = 1;
    return c;
}

static float wrap_pi(float a)
{
    while (a > 3.14159265f) a -= 6.2831853f;
    while (a < -3.14159265f) a += 6.2831853f;
    return a;
}

static float quat_angle(const float a[4], const float b[4])
{
    float d = fabsf(a[0] * b[0] + a[1] * b[1] + a[2] * b[2] + a[3] * b[3]);
    return 2.0f * acosf(d > 1.0f ? 1.0f : d);
}

/* A skeleton map file: one "slot = joint" per line ('#' starts a comment), where slot is a body
 * name (pelvis, abdomen, ..., right_foot) or left_hand, right_hand, left_toe, right_toe, neck. */
static int32_t apply_map_file(rc_motion_id m, const char* path)
{
    FILE* f = fopen(path, "r");
    if (!f) return RC_ERR_IO;
    char line[512];
    int32_t r = RC_OK;
    while (r == RC_OK && fgets(line, sizeof line, f)) {
        char* hash = strchr(line, '#');
        if (hash) *hash = '\0';
        char* eq = strchr(line, '=');
        if (!eq) continue;
        *eq = '\0';
        char slot[64] = {0}, joint[256] = {0};
        if (sscanf(line, " %63s", slot) != 1 || sscanf(eq + 1, " %255[^\r\n]", joint) != 1) continue;
        for (size_t k = strlen(joint); k > 0 && (joint[k - 1] == ' ' || joint[k - 1] == '\t'); --k) joint[k - 1] = '\0';
        int32_t id = -1;
        static const struct { const char* name; int32_t slot; } extra[] = {
            {"left_hand", RC_MOTION_SLOT_LEFT_HAND}, {"right_hand", RC_MOTION_SLOT_RIGHT_HAND},
            {"left_toe", RC_MOTION_SLOT_LEFT_TOE},   {"right_toe", RC_MOTION_SLOT_RIGHT_TOE},
            {"neck", RC_MOTION_SLOT_NECK}};
        for (size_t k = 0; k < sizeof extra / sizeof extra[0]; ++k)
            if (strcmp(slot, extra[k].name) == 0) id = extra[k].slot;
        for (int32_t b = 0; b < RC_BODY_COUNT && id < 0; ++b)
            if (strcmp(slot, rc_body_name(b)) == 0) id = b;
        r = id < 0 ? RC_ERR_UNKNOWN_NAME : rc_motion_map_body(m, id, joint);
    }
    fclose(f);
    return r;
}

int32_t rc_scn_load_clip(const rc_scn_env* env, rc_scn_motion motion, const char* clip, const char* map, float height,
                         rc_motion_id* out)
{
    char path[1024];
    if (motion == RC_SCN_CLIP) snprintf(path, sizeof path, "%s", clip);
    else snprintf(path, sizeof path, "%s/mocap/cmu/%s", env->shared_dir, motion == RC_SCN_WALK ? "35_01.bvh" : "35_17.bvh");
    rc_motion_load_def ld = rc_default_motion_load_def();
    ld.scale = 0.056444f;
    ld.first_frame = 1; /* the T-pose reference frame of CMU/cgspeed files (one frame lost elsewhere) */
    int32_t r = rc_motion_load_bvh(path, &ld, out);
    if (r != RC_OK) return r;
    if (map && map[0] && (r = apply_map_file(*out, map)) != RC_OK) {
        rc_motion_destroy(*out);
        return r;
    }
    if ((r = rc_motion_set_target(*out, height, NULL)) != RC_OK) rc_motion_destroy(*out);
    return r;
}

/* The heel strikes of a clip, inside its own cycle (away from its ends, where a clip that does
 * not loop seamlessly jumps). */
static void heel_strikes(rc_motion_id clip, double after_start, double* lhs, double* rhs, double* lhs2, double* dur)
{
    int32_t frames = 0;
    float ft = 0;
    rc_motion_get_frame_count(clip, &frames);
    rc_motion_get_frame_time(clip, &ft);
    *dur = frames * (double)ft;
    int32_t prev[2] = {1, 1};
    *lhs = *rhs = *lhs2 = -1;
    for (int32_t i = 0; i < frames; ++i) {
        int32_t c[2];
        rc_motion_get_contacts(clip, i, c);
        double t = i * (double)ft;
        if (t >= after_start && t <= *dur - 0.15) {
            if (c[0] == RC_CONTACT_ON && prev[0] != RC_CONTACT_ON) {
                if (*lhs < 0) *lhs = t;
                else if (*rhs >= 0 && *lhs2 < 0) *lhs2 = t;
            }
            if (c[1] == RC_CONTACT_ON && prev[1] != RC_CONTACT_ON && *lhs >= 0 && *rhs < 0) *rhs = t;
        }
        prev[0] = c[0], prev[1] = c[1];
    }
}

int32_t rc_scn_gait_cycle(rc_motion_id clip, double* left_strike, double* cycle, double* duration)
{
    double lhs, rhs, lhs2, dur;
    heel_strikes(clip, 0.15, &lhs, &rhs, &lhs2, &dur);
    *duration = dur;
    *left_strike = lhs >= 0 ? lhs : 0.0;
    *cycle = (lhs >= 0 && lhs2 > lhs) ? lhs2 - lhs : dur;
    return lhs >= 0;
}

/* Onset time in the clip for a gait phase: the first left heel strike inside the clip's own
 * cycle, the following right heel strike, and mid-stance halfway between them. */
static double onset_time(rc_motion_id clip, int32_t onset, double after)
{
    double lhs, rhs, lhs2, dur;
    heel_strikes(clip, 0.15, &lhs, &rhs, &lhs2, &dur);
    if (lhs < 0) lhs = 0.3 * dur;
    if (rhs < 0) rhs = fmin(lhs + 0.3 * dur, dur - 0.15);
    double t = onset == RC_ONSET_LEFT_STRIKE ? lhs : onset == RC_ONSET_MID_STANCE ? 0.5 * (lhs + rhs) : rhs;
    while (t < after) t += dur; /* a later cycle, so that the lead-in plays the clip first */
    return t;
}

typedef struct foot_track {
    int planted;          /* bearing weight (see rc_scn_run) */
    int corner_on[9];     /* while planted: this corner of the foot box (8: the sole's centre) is on the ground */
    float corner_at[9][3]; /* where it was when it came down */
    float lift_pos[3];
    int lifting;          /* a LIFT event was seen and the foot has not planted yet */
    int lifted_1cm;
} foot_track;

/* The angle of a foot body's up axis from vertical (rad). */
static float foot_tilt(const rc_transform* t)
{
    const float* q = t->rotation;
    float up_y = 1.0f - 2.0f * (q[0] * q[0] + q[2] * q[2]);
    return acosf(up_y > 1.0f ? 1.0f : up_y < -1.0f ? -1.0f : up_y);
}

/* v = q v q* (in place) */
static void rotate(const float q[4], float v[3])
{
    float tx = 2.0f * (q[1] * v[2] - q[2] * v[1]), ty = 2.0f * (q[2] * v[0] - q[0] * v[2]), tz = 2.0f * (q[0] * v[1] - q[1] * v[0]);
    float x = v[0] + q[3] * tx + (q[1] * tz - q[2] * ty), y = v[1] + q[3] * ty + (q[2] * tx - q[0] * tz),
          z = v[2] + q[3] * tz + (q[0] * ty - q[1] * tx);
    v[0] = x, v[1] = y, v[2] = z;
}

/* ---- the game's world: terrain cases ------------------------------------------------------- */

#define TERRAIN_MAX_BOXES 8
#define NO_GROUND -1e9f

const char* rc_scn_terrain_name(int32_t t)
{
    static const char* n[] = {"none", "slope", "step", "wall", "crate", "heightfield", "platform", "two_characters"};
    return (t >= 0 && t <= RC_SCN_TERRAIN_TWO) ? n[t] : "?";
}

const char* rc_scn_landing_name(int32_t landing)
{
    static const char* n[] = {"same", "up", "down", "edge"};
    return (landing >= 0 && landing <= RC_SCN_LAND_EDGE) ? n[landing] : "?";
}

rc_scn_case rc_scn_terrain_case(int32_t t, float dir_deg, float impulse_ns)
{
    rc_scn_case c = rc_scn_make(RC_SCN_STAND, "chest", dir_deg, impulse_ns, RC_ONSET_NONE, RC_PLACEMENT_PAPER);
    snprintf(c.family, sizeof c.family, "terrain");
    c.terrain = t;
    return c;
}

typedef struct terrain_box {
    float pos[3], rot[4], half[3];
} terrain_box;

typedef struct terrain {
    int kind;
    float u[3];             /* the feature's direction (horizontal, unit) */
    float level;            /* the ground height the character starts on */
    terrain_box boxes[TERRAIN_MAX_BOXES];
    int box_count;
    rc_shape_id box_ids[TERRAIN_MAX_BOXES];
    rc_shape_id platform;   /* kinematic */
    float platform_start[3], platform_vel[3];
    float wall_face;        /* wall: the face's offset along u */
} terrain;

static void yaw_quat(float a, float q[4])
{
    q[0] = 0.0f, q[1] = sinf(0.5f * a), q[2] = 0.0f, q[3] = cosf(0.5f * a);
}

static int32_t add_box(rc_world_id w, terrain* t, const float pos[3], float yaw, const float half[3], int kinematic)
{
    if (t->box_count >= TERRAIN_MAX_BOXES) return RC_ERR_CAPACITY;
    terrain_box* b = &t->boxes[t->box_count];
    memcpy(b->pos, pos, sizeof b->pos);
    yaw_quat(yaw, b->rot);
    memcpy(b->half, half, sizeof b->half);
    rc_shape_def d = rc_default_shape_def();
    d.type = RC_SHAPE_BOX;
    memcpy(d.position, b->pos, sizeof d.position);
    memcpy(d.rotation, b->rot, sizeof d.rotation);
    memcpy(d.half_extents, half, sizeof d.half_extents);
    d.kinematic = kinematic;
    int32_t r = rc_world_add_shape(w, &d, &t->box_ids[t->box_count]);
    if (r == RC_OK) t->box_count++;
    return r;
}

/* A smooth random field in [0, 1] (cosine-interpolated lattice values every `cell` m). */
static float bump_value(const float* lattice, int n, float x, float z, float cell)
{
    float gx = x / cell + 0.5f * (float)(n - 1), gz = z / cell + 0.5f * (float)(n - 1);
    int ix = (int)floorf(gx), iz = (int)floorf(gz);
    if (ix < 0) ix = 0;
    if (iz < 0) iz = 0;
    if (ix > n - 2) ix = n - 2;
    if (iz > n - 2) iz = n - 2;
    float fx = gx - (float)ix, fz = gz - (float)iz;
    fx = 0.5f - 0.5f * cosf(3.14159265f * fx), fz = 0.5f - 0.5f * cosf(3.14159265f * fz);
    float a = lattice[iz * n + ix], b = lattice[iz * n + ix + 1], c = lattice[(iz + 1) * n + ix], d = lattice[(iz + 1) * n + ix + 1];
    return (a * (1 - fx) + b * fx) * (1 - fz) + (c * (1 - fx) + d * fx) * fz;
}

/* The ground under (x, z) from y_from down (shapes and the plane, not characters). */
static float ground_below(rc_world_id w, float x, float y_from, float z)
{
    float o[3] = {x, y_from, z}, down[3] = {0.0f, -1.0f, 0.0f};
    rc_ray_hit hit;
    int32_t found = 0;
    if (rc_world_raycast(w, o, down, 50.0f, ~RC_LAYER_CHARACTERS, &hit, &found) != RC_OK || !found) return NO_GROUND;
    return hit.position[1];
}

/* Builds the case's terrain into w (before any character); *wd is what w was created with. */
static int32_t build_terrain(rc_world_id w, const rc_scn_case* sc, terrain* t)
{
    memset(t, 0, sizeof *t);
    t->kind = sc->terrain;
    float a = sc->terrain_dir_deg * DEG;
    t->u[0] = sinf(a), t->u[1] = 0.0f, t->u[2] = cosf(a);
    const float* u = t->u;
    int32_t r = RC_OK;
    switch (sc->terrain) {
    case RC_SCN_TERRAIN_SLOPE: {
        /* a plane y = tan(angle) * dot(u, p) through the feet (the world's plane is off) */
        float th = sc->terrain_angle_deg * DEG;
        rc_shape_def d = rc_default_shape_def();
        d.type = RC_SHAPE_PLANE;
        d.normal[0] = -sinf(th) * u[0], d.normal[1] = cosf(th), d.normal[2] = -sinf(th) * u[2];
        d.offset = 0.0f;
        rc_shape_id id;
        r = rc_world_add_shape(w, &d, &id);
        break;
    }
    case RC_SCN_TERRAIN_STEP: {
        const float tread = 0.30f, far = 4.0f;
        int levels = sc->terrain_levels > 0 ? sc->terrain_levels : 1;
        float rise = sc->terrain_rise_m, d0 = sc->terrain_dist_m;
        for (int k = 0; k < levels && r == RC_OK; ++k) {
            float s0, s1, top;
            if (!sc->terrain_down) s0 = d0 + tread * (float)k, s1 = d0 + tread * (float)levels + far, top = rise * (float)(k + 1);
            else s0 = -far, s1 = d0 + tread * (float)k, top = rise * (float)(levels - k);
            /* (down to 1 m below the plane: a body's depth in a step is to its riser or its top) */
            float sm = 0.5f * (s0 + s1), half[3] = {far, 0.5f * (top + 1.0f), 0.5f * (s1 - s0)};
            float pos[3] = {sm * u[0], 0.5f * (top - 1.0f), sm * u[2]};
            r = add_box(w, t, pos, a, half, 0);
        }
        t->level = sc->terrain_down ? rise * (float)levels : 0.0f;
        break;
    }
    case RC_SCN_TERRAIN_WALL: {
        float half[3] = {3.0f, 1.75f, 0.1f}, s = sc->terrain_dist_m + 0.1f; /* 2.5 m up, 1 m into the ground */
        float pos[3] = {s * u[0], 0.75f, s * u[2]};
        t->wall_face = sc->terrain_dist_m;
        r = add_box(w, t, pos, a, half, 0);
        break;
    }
    case RC_SCN_TERRAIN_CRATE: {
        float e = sc->terrain_rise_m > 0 ? sc->terrain_rise_m : 0.4f, s = sc->terrain_dist_m + 0.5f * e;
        float half[3] = {0.5f * e, 0.5f * e, 0.5f * e}, pos[3] = {s * u[0], 0.5f * e, s * u[2]};
        r = add_box(w, t, pos, a, half, 0);
        break;
    }
    case RC_SCN_TERRAIN_HEIGHTFIELD: {
        /* 4 x 4 m, 5 cm cells, bumps up to terrain_rise_m from a 0.25 m lattice drawn from the seed */
        enum { N = 81, L = 17 };
        float lattice[L * L];
        uint32_t st = sc->seed * 2654435761u + 777u;
        for (int i = 0; i < 4; ++i) lcg_next(&st);
        for (int i = 0; i < L * L; ++i) lattice[i] = lcg_uniform(&st, 0.0f, 1.0f);
        float* h = malloc(sizeof(float) * N * N);
        if (!h) return RC_ERR_OUT_OF_MEMORY;
        for (int iz = 0; iz < N; ++iz)
            for (int ix = 0; ix < N; ++ix)
                h[iz * N + ix] = sc->terrain_rise_m * bump_value(lattice, L, 0.05f * (float)(ix - (N - 1) / 2),
                                                                 0.05f * (float)(iz - (N - 1) / 2), 0.25f);
        rc_shape_def d = rc_default_shape_def();
        d.type = RC_SHAPE_HEIGHTFIELD;
        d.heights = h;
        d.count_x = N, d.count_z = N;
        d.cell_size_x = 0.05f, d.cell_size_z = 0.05f;
        rc_shape_id id;
        r = rc_world_add_shape(w, &d, &id);
        free(h);
        break;
    }
    case RC_SCN_TERRAIN_PLATFORM: {
        float half[3] = {2.0f, 0.125f, 2.0f}, pos[3] = {0.0f, 0.125f, 0.0f};
        r = add_box(w, t, pos, 0.0f, half, 1);
        if (r != RC_OK) break;
        t->platform = t->box_ids[t->box_count - 1];
        memcpy(t->platform_start, pos, sizeof pos);
        for (int k = 0; k < 3; ++k) t->platform_vel[k] = sc->terrain_speed * u[k];
        t->level = 0.25f;
        break;
    }
    default: break;
    }
    return r;
}

/* Signed depth of a point in a box: > 0 inside (to the nearest face), < 0 outside (minus the
 * distance to the box). */
static float box_depth(const float pos[3], const float rot[4], const float half[3], const float p[3])
{
    float qi[4] = {-rot[0], -rot[1], -rot[2], rot[3]}, l[3] = {p[0] - pos[0], p[1] - pos[1], p[2] - pos[2]};
    rotate(qi, l);
    float inside = 1e9f, out2 = 0.0f;
    int in = 1;
    for (int k = 0; k < 3; ++k) {
        float d = half[k] - fabsf(l[k]);
        if (d < inside) inside = d;
        if (d < 0) in = 0, out2 += d * d;
    }
    return in ? inside : -sqrtf(out2);
}

static int is_box_body(int b)
{
    return b <= RC_BODY_HEAD || b == RC_BODY_L_FOOT || b == RC_BODY_R_FOOT;
}

/* Sample points of a body: a box's 8 corners, 12 edge midpoints, 6 face centres and centre (27,
 * radius 0); a capsule's axis at 9 points (radius r). Returns the count. */
static int body_points(const rc_transform* t, const float* ext, int b, float pts[27][3], float* radius)
{
    int n = 0;
    if (is_box_body(b)) {
        *radius = 0.0f;
        for (int i = -1; i <= 1; ++i)
            for (int j = -1; j <= 1; ++j)
                for (int k = -1; k <= 1; ++k) {
                    float v[3] = {(float)i * ext[0], (float)j * ext[1], (float)k * ext[2]};
                    rotate(t->rotation, v);
                    for (int m = 0; m < 3; ++m) pts[n][m] = t->position[m] + v[m];
                    n++;
                }
    } else {
        *radius = ext[0];
        float hy = ext[1] - ext[0];
        for (int i = 0; i < 9; ++i) {
            float v[3] = {0.0f, hy * (-1.0f + 0.25f * (float)i), 0.0f};
            rotate(t->rotation, v);
            for (int m = 0; m < 3; ++m) pts[n][m] = t->position[m] + v[m];
            n++;
        }
    }
    return n;
}

/* The deepest point of a body in a box shape (m; < 0: its distance outside). */
static float body_box_depth(const rc_transform* t, const float* ext, int b, const terrain_box* box)
{
    float pts[27][3], rad;
    int n = body_points(t, ext, b, pts, &rad);
    float best = -1e9f;
    for (int i = 0; i < n; ++i) {
        float d = box_depth(box->pos, box->rot, box->half, pts[i]) + rad;
        if (d > best) best = d;
    }
    return best;
}

static float point_segment_dist(const float p[3], const float a[3], const float b[3])
{
    float ab[3], ap[3], dd = 0.0f, t = 0.0f;
    for (int k = 0; k < 3; ++k) ab[k] = b[k] - a[k], ap[k] = p[k] - a[k], dd += ab[k] * ab[k], t += ab[k] * ap[k];
    t = dd > 1e-12f ? t / dd : 0.0f;
    t = t < 0 ? 0 : t > 1 ? 1 : t;
    float s = 0.0f;
    for (int k = 0; k < 3; ++k) {
        float x = a[k] + t * ab[k] - p[k];
        s += x * x;
    }
    return sqrtf(s);
}

/* How deep two bodies (of two characters) overlap (m; <= 0: apart), from sample points. */
static float body_pair_depth(const rc_transform* ta, const float* ea, int ba, const rc_transform* tb, const float* eb, int bb)
{
    float pa[27][3], pb[27][3], ra, rb;
    int na = body_points(ta, ea, ba, pa, &ra), nb = body_points(tb, eb, bb, pb, &rb);
    float best = -1e9f;
    if (!is_box_body(ba) && !is_box_body(bb)) {
        for (int i = 0; i < na; ++i) {
            float d = ra + rb - point_segment_dist(pa[i], pb[0], pb[nb - 1]);
            if (d > best) best = d;
        }
        for (int i = 0; i < nb; ++i) {
            float d = ra + rb - point_segment_dist(pb[i], pa[0], pa[na - 1]);
            if (d > best) best = d;
        }
        return best;
    }
    /* a box against a box or a capsule: the other's points in the box */
    for (int s = 0; s < 2; ++s) {
        const rc_transform* tbx = s ? tb : ta;
        const float* ebx = s ? eb : ea;
        int bbx = s ? bb : ba;
        if (!is_box_body(bbx)) continue;
        float(*po)[3] = s ? pa : pb;
        int no = s ? na : nb;
        float ro = s ? ra : rb;
        for (int i = 0; i < no; ++i) {
            float d = box_depth(tbx->position, tbx->rotation, ebx, po[i]) + ro;
            if (d > best) best = d;
        }
    }
    return best;
}

/* Where a planted foot landed: the ground under 21 points of its sole, each looked for from half
 * a rise above the point (a sole point can stand on nothing higher: a heel pressed against a
 * riser is in front of the step, not on it); the highest is what it stands on, and the points
 * more than half a rise below it are over the drop. */
static int32_t classify_landing(rc_world_id w, const rc_transform* foot, const float ext[3], float start_level, float rise,
                                float* over_drop)
{
    float h[21], support = NO_GROUND;
    int n = 0;
    for (int i = 0; i < 3; ++i)
        for (int j = 0; j < 7; ++j) {
            float v[3] = {0.8f * ext[0] * (float)(i - 1), -ext[1], ext[2] * (-1.0f + (float)j / 3.0f)};
            rotate(foot->rotation, v);
            for (int k = 0; k < 3; ++k) v[k] += foot->position[k];
            h[n] = ground_below(w, v[0], v[1] + 0.5f * rise, v[2]);
            if (h[n] > support) support = h[n];
            n++;
        }
    int drop = 0;
    for (int i = 0; i < n; ++i) drop += h[i] < support - 0.5f * rise;
    *over_drop = (float)drop / (float)n;
    if (*over_drop > 1.0f / 3.0f) return RC_SCN_LAND_EDGE;
    if (support > start_level + 0.5f * rise) return RC_SCN_LAND_UP;
    if (support < start_level - 0.5f * rise) return RC_SCN_LAND_DOWN;
    return RC_SCN_LAND_SAME;
}

/* The lowest corner of a foot's sole above the ground under it (m; < 0: sunk). A corner inside one
 * of the terrain's boxes (Nullable: t) is as deep as it is in the box (a toe against a riser is
 * not under the step's top). */
static float sole_gap(rc_world_id w, const terrain* t, const rc_transform* foot, const float ext[3])
{
    float best = 1e9f;
    for (int i = 0; i < 4; ++i) {
        float v[3] = {(i & 1) ? ext[0] : -ext[0], -ext[1], (i & 2) ? ext[2] : -ext[2]};
        rotate(foot->rotation, v);
        for (int k = 0; k < 3; ++k) v[k] += foot->position[k];
        float inside = 0.0f;
        for (int b = 0; t && b < t->box_count; ++b) {
            rc_transform bt;
            if (rc_shape_get_transform(w, t->box_ids[b], &bt) != RC_OK) continue;
            float d = box_depth(bt.position, bt.rotation, t->boxes[b].half, v);
            if (d > inside) inside = d;
        }
        if (inside > 0.0f) {
            if (-inside < best) best = -inside;
            continue;
        }
        float g = ground_below(w, v[0], v[1] + 0.3f, v[2]);
        if (g > NO_GROUND && v[1] - g < best) best = v[1] - g;
    }
    return best;
}

static void terrain_world_def(const rc_scn_case* sc, rc_world_def* wd)
{
    if (sc->terrain == RC_SCN_TERRAIN_SLOPE) wd->ground_enabled = 0; /* the slope replaces it */
    if (sc->terrain == RC_SCN_TERRAIN_TWO) wd->character_collide_mask = 0xFFFFFFFFu;
    if (sc->terrain == RC_SCN_TERRAIN_CRATE) wd->contact_event_impulse = 0.001f;
}

int32_t rc_scn_write_terrain(const rc_scn_case* sc, FILE* f)
{
    rc_world_def wd = rc_default_world_def();
    terrain_world_def(sc, &wd);
    rc_world_id w;
    int32_t r = rc_world_create(&wd, &w);
    if (r != RC_OK) return r;
    terrain t;
    r = build_terrain(w, sc, &t);
    if (r == RC_OK) {
        for (int i = 0; i < t.box_count; ++i) {
            const terrain_box* b = &t.boxes[i];
            fprintf(f, "box %.4f %.4f %.4f %.5f %.5f %.5f %.5f %.4f %.4f %.4f\n", (double)b->pos[0], (double)b->pos[1],
                    (double)b->pos[2], (double)b->rot[0], (double)b->rot[1], (double)b->rot[2], (double)b->rot[3],
                    (double)b->half[0], (double)b->half[1], (double)b->half[2]);
        }
        if (sc->terrain == RC_SCN_TERRAIN_SLOPE) {
            float th = sc->terrain_angle_deg * DEG;
            fprintf(f, "plane %.5f %.5f %.5f 0\n", (double)(-sinf(th) * t.u[0]), (double)cosf(th), (double)(-sinf(th) * t.u[2]));
        }
        for (int i = 0; i <= 300; ++i) {
            float z = -3.0f + 0.02f * (float)i, g = ground_below(w, 0.0f, 5.0f, z);
            if (g > NO_GROUND) fprintf(f, "profile %.3f %.4f\n", (double)z, (double)g);
        }
    }
    rc_world_destroy(w);
    return r;
}

int32_t rc_scn_run(const rc_scn_env* env, const rc_scn_case* sc, rc_scn_result* out, rc_scn_frame_fn fn, void* user)
{
    memset(out, 0, sizeof *out);
    out->first_lift_s = -1.0f;
    out->first_plant_s = -1.0f;
    out->head_impact_speed = -1.0f;
    out->return_err_deg = -1.0f;
    out->recover_time_s = -1.0f;
    out->walk_on_ratio = -1.0f;
    const float dt = env->frame_dt > 0 ? env->frame_dt : 1.0f / 60.0f;
    float height = sc->height > 0 ? sc->height : 1.75f, mass = sc->mass > 0 ? sc->mass : 70.0f;

    rc_world_def wd = rc_default_world_def();
    if (env->substep > 0.0f) wd.substep = env->substep;
    if (env->solver_iterations > 0) wd.solver_iterations = env->solver_iterations;
    if (env->solver_sor > 0.0f) wd.solver_sor = env->solver_sor;
    if (env->erp > 0.0f) wd.erp = env->erp;
    if (env->cfm > 0.0f) wd.cfm = env->cfm;
    if (env->contact_erp > 0.0f) wd.contact_erp = env->contact_erp;
    if (env->contact_cfm > 0.0f) wd.contact_cfm = env->contact_cfm;
    if (env->seed > 0) wd.seed = env->seed;
    if (sc->terrain) terrain_world_def(sc, &wd);
    rc_world_id w;
    int32_t r = rc_world_create(&wd, &w);
    if (r != RC_OK) return out->error = r;
    terrain tw;
    memset(&tw, 0, sizeof tw);
    if (sc->terrain && (r = build_terrain(w, sc, &tw)) != RC_OK) {
        rc_world_destroy(w);
        return out->error = r;
    }
    rc_character_def cd = rc_default_character_def();
    cd.height = height;
    cd.mass = mass;
    cd.params.placement = sc->placement;
    if (sc->no_leg_clearance) cd.params.leg_clearance = 0.0f;
    if (sc->no_absorb) cd.params.absorb_limit = 0.0f;
    for (int32_t i = 0; i < env->param_count; ++i) rc_scn_set_param(&cd.params, env->param_names[i], env->param_values[i]);
    out->torque_only = cd.params.torque_only;
    rc_motion_id clip = {0, 0};
    if (sc->motion != RC_SCN_STAND) {
        r = rc_scn_load_clip(env, sc->motion, sc->clip, sc->map, height, &clip);
        if (r != RC_OK) {
            rc_world_destroy(w);
            return out->error = r;
        }
    }
    rc_character_id c, other = {0, 0};
    cd.position[1] = tw.level;
    r = rc_character_create(w, &cd, &c);
    if (r == RC_OK && env->lod > 1) r = rc_character_set_lod(c, env->lod);
    if (r == RC_OK && sc->terrain && sc->terrain != RC_SCN_TERRAIN_SLOPE) {
        /* stand the soles on the terrain: lift the character by the most the ground under any sole
         * corner is above def.position's y (bumps); a slope is stood on at the feet's centre. (The
         * bodies are placed at the first step: only their x and z are used here.) */
        rc_transform ft[RC_BODY_COUNT];
        float ext[3 * RC_BODY_COUNT], lift = 0.0f;
        int32_t n;
        rc_character_get_body_transforms(c, ft, RC_BODY_COUNT, &n);
        rc_character_get_body_sizes(c, ext, RC_BODY_COUNT, &n);
        for (int leg = 0; leg < 2; ++leg) {
            rc_transform foot = ft[leg ? RC_BODY_R_FOOT : RC_BODY_L_FOOT];
            foot.position[1] = cd.position[1] + ext[3 * RC_BODY_L_FOOT + 1];
            float g = -sole_gap(w, &tw, &foot, &ext[3 * RC_BODY_L_FOOT]);
            if (g > lift && g < 1.0f) lift = g;
        }
        if (lift > 0.001f) {
            rc_character_destroy(c);
            cd.position[1] += lift;
            r = rc_character_create(w, &cd, &c);
        }
    }
    if (r == RC_OK && sc->terrain == RC_SCN_TERRAIN_TWO) {
        /* the second character faces the first, terrain_dist_m away toward terrain_dir_deg */
        rc_character_def od = cd;
        od.position[0] = sc->terrain_dist_m * tw.u[0], od.position[2] = sc->terrain_dist_m * tw.u[2];
        od.heading = sc->terrain_dir_deg * DEG + 3.14159265f;
        od.user_data = 1;
        r = rc_character_create(w, &od, &other);
    }
    if (r != RC_OK) {
        rc_world_destroy(w);
        if (clip.index1) rc_motion_destroy(clip);
        return out->error = r;
    }
    out->body_weight_n = mass * 9.81f;
    float heel_half = 0, foot_ext[3] = {0, 0, 0};
    {
        float ext[3 * RC_BODY_COUNT];
        int32_t n;
        rc_character_get_body_sizes(c, ext, RC_BODY_COUNT, &n);
        heel_half = ext[3 * RC_BODY_L_FOOT + 1];
        memcpy(foot_ext, &ext[3 * RC_BODY_L_FOOT], sizeof foot_ext);
    }

    /* timeline: kinematic lead-in, the pushes, then env->after_s */
    double onset = 0.5;
    double clip_offset = 0.0; /* clip time = world time + clip_offset */
    if (clip.index1) {
        double t_on;
        if (sc->onset_clip_s >= 0.0) {
            float d = 0.0f;
            rc_motion_get_duration(clip, &d);
            t_on = sc->onset_clip_s + (double)d; /* in the clip's second pass */
        } else {
            t_on = onset_time(clip, sc->onset, 1.0);
        }
        onset = 1.0; /* a second of the animation first */
        clip_offset = t_on - onset;
    }
    double last_end = onset;
    out->max_push_ns = 0.0f;
    for (int i = 0; i < sc->push_count; ++i) {
        double e = onset + sc->pushes[i].delay_s + sc->pushes[i].duration_s;
        if (e > last_end) last_end = e;
        float imp = sc->pushes[i].force_n * sc->pushes[i].duration_s;
        if (imp > out->max_push_ns) out->max_push_ns = imp;
        out->push_impulse_ns += imp;
    }
    double t_end = last_end + (env->after_s > 0 ? env->after_s : 6.0);
    if (sc->get_up) t_end = last_end + 16.0; /* to rest (a few s), then up to 8 s to stand */
    double getup_rest_t = -1.0, getup_done_t = -1.0;
    float getup_rest_pelvis[3] = {0.0f, 0.0f, 0.0f};
    out->getup_time_s = -1.0f;
    out->getup_tilt_deg = -1.0f;

    rc_pose target;
    rc_character_get_pose(c, &target);
    rc_pose platform_base = target;
    float ext_all[3 * RC_BODY_COUNT];
    {
        int32_t n;
        rc_character_get_body_sizes(c, ext_all, RC_BODY_COUNT, &n);
    }
    rc_transform prev_tr[RC_BODY_COUNT];
    int have_prev = 0, other_done = 0;
    float head_v_last = 0.0f; /* the head's speed over the frame before */
    float drift_from[3] = {0.0f, 0.0f, 0.0f};
    if (sc->terrain) {
        out->max_interpenetration_m = 0.0f;
        out->max_shape_depth_m = -1.0f;
    }
    int pushed[RC_SCN_MAX_PUSHES] = {0};
    int activated = 0;
    float heading_onset = 0;
    foot_track feet[2];
    memset(feet, 0, sizeof feet);
    double cpu = 0;
    int kinematic_again = 0;
    double kinematic_at = -1;
    float walk_from[2][3] = {{0}}; /* output root and animation root at the hand-back */
    int reacted = 0, absorbed = 0;
    /* the kinematic bodies of the last frames (the animation's own body speeds at an activation) */
    rc_transform hist[3][RC_BODY_COUNT];
    int hist_n = 0;
    int frames = (int)ceil(t_end / dt);
    for (int fr = 0; fr < frames; ++fr) {
        double t = fr * (double)dt;
        /* a bare activation starts this frame: its first substep runs on the frame before's
         * target (what the bodies show), then the frame goes on with the new one */
        int activating = sc->activate && !activated && t + 1e-9 >= onset;
        rc_pose next = target;
        if (tw.platform.index1) {
            /* the platform moves on; the game carries the character's animation with it */
            float pp[3], q[4] = {0.0f, 0.0f, 0.0f, 1.0f};
            for (int k = 0; k < 3; ++k) pp[k] = tw.platform_start[k] + tw.platform_vel[k] * (float)t;
            if ((r = rc_shape_set_transform(w, tw.platform, pp, q, tw.platform_vel, NULL)) != RC_OK) break;
            next = platform_base;
            for (int k = 0; k < 3; ++k) next.root_position[k] += tw.platform_vel[k] * (float)(t + dt);
            if ((r = rc_character_set_target_pose(c, &next)) != RC_OK) break;
            target = next;
        }
        if (clip.index1) {
            r = rc_motion_sample_pose(clip, t + clip_offset + dt, RC_LOOP_ADVANCE, &next, NULL);
            if (r == RC_OK && !activating) r = rc_character_set_target_pose(c, &next), target = next;
            if (r != RC_OK) break;
        }
        for (int i = 0; i < sc->push_count; ++i) {
            const rc_scn_push* p = &sc->pushes[i];
            if (pushed[i] || t + 1e-9 < onset + p->delay_s) continue;
            pushed[i] = 1;
            rc_character_state st;
            rc_character_get_state(c, &st);
            if (i == 0) heading_onset = st.heading;
            float a = st.heading, d = p->dir_deg * DEG;
            float fwd[3] = {sinf(a), 0, cosf(a)}, left[3] = {cosf(a), 0, -sinf(a)};
            float f[3] = {p->force_n * (cosf(d) * fwd[0] + sinf(d) * left[0]), 0.0f,
                          p->force_n * (cosf(d) * fwd[2] + sinf(d) * left[2])};
            int32_t body, top;
            r = rc_scn_part_body(p->part, &body, &top);
            if (r != RC_OK) break;
            float ext[3 * RC_BODY_COUNT];
            int32_t n;
            rc_character_get_body_sizes(c, ext, RC_BODY_COUNT, &n);
            float local[3] = {0, top ? 0.8f * ext[3 * body + 1] : 0.0f, 0};
            r = rc_character_apply_force(c, body, f, local, RC_SPACE_LOCAL, p->duration_s);
            if (r != RC_OK) break;
        }
        if (r != RC_OK) break;
        int32_t sub = 0;
        double t0 = wall_now();
        int32_t sr = RC_OK;
        if (activating) {
            /* a bare activation: physics takes over with the animation's state; its first substep
             * shows what velocities the bodies start with */
            activated = 1;
            rc_character_state st;
            rc_character_get_state(c, &st);
            heading_onset = st.heading;
            rc_transform a[RC_BODY_COUNT], b[RC_BODY_COUNT];
            int32_t n;
            r = rc_character_activate(c, 0);
            if (r != RC_OK) break;
            rc_character_get_body_transforms(c, a, RC_BODY_COUNT, &n);
            sr = rc_world_step(w, wd.substep, &sub);
            out->substeps += sub;
            rc_character_get_body_transforms(c, b, RC_BODY_COUNT, &n);
            if (clip.index1 && (r = rc_character_set_target_pose(c, &next)) != RC_OK) break;
            target = next;
            for (int i = 0; i < RC_BODY_COUNT; ++i) {
                float v = 0.0f, va[3] = {0.0f, 0.0f, 0.0f};
                for (int k = 0; k < 3; ++k) v += (b[i].position[k] - a[i].position[k]) * (b[i].position[k] - a[i].position[k]);
                v = sqrtf(v) / wd.substep;
                /* the animation's speed of this body over its last two frames: the larger, unless the
                 * two differ by more than 3 m/s (a jump of the clip in one frame is not its speed) */
                for (int h = 0; h + 1 < hist_n; ++h) {
                    float dd = 0.0f;
                    for (int k = 0; k < 3; ++k) {
                        float x = hist[h + 1][i].position[k] - hist[h][i].position[k];
                        dd += x * x;
                    }
                    va[h] = sqrtf(dd) / dt;
                }
                float anim = hist_n < 2 ? 0.0f : va[0];
                if (hist_n == 3) anim = fabsf(va[1] - va[0]) > 3.0f ? fminf(va[0], va[1]) : fmaxf(va[0], va[1]);
                if (v - anim > out->start_speed_excess) out->start_speed_excess = v - anim;
            }
        }
        if (sr == RC_OK) sr = rc_world_step(w, activating ? dt - wd.substep : dt, &sub);
        cpu += wall_now() - t0;
        out->substeps += sub;
        if (sr != RC_OK && sr != RC_ERR_SIMULATION) {
            r = sr;
            break;
        }
        rc_character_state st;
        rc_character_get_state(c, &st);
        rc_character_state_ext stx;
        stx.struct_size = (uint32_t)sizeof stx;
        rc_character_get_state_ext(c, &stx);
        rc_transform tr[RC_BODY_COUNT];
        int32_t n;
        rc_character_get_body_transforms(c, tr, RC_BODY_COUNT, &n);
        /* each body's speed over the frame (0 in the first): the fastest body, the head's impact */
        float body_speed[RC_BODY_COUNT] = {0.0f};
        for (int i = 0; i < RC_BODY_COUNT && have_prev; ++i) {
            float d2 = 0.0f;
            for (int k = 0; k < 3; ++k) d2 += (tr[i].position[k] - prev_tr[i].position[k]) * (tr[i].position[k] - prev_tr[i].position[k]);
            body_speed[i] = sqrtf(d2) / dt;
        }
        memcpy(prev_tr, tr, sizeof prev_tr);
        have_prev = 1;
        if (!activated && !reacted) {
            if (hist_n == 3) memmove(hist[0], hist[1], 2 * sizeof hist[0]), hist_n = 2;
            memcpy(hist[hist_n++], tr, sizeof tr);
        }
        double now = (fr + 1) * (double)dt;

        rc_event ev[64];
        int32_t ne = 0;
        rc_character_poll_events(c, ev, 64, &ne);
        for (int i = 0; i < ne; ++i) {
            if (ev[i].type == RC_EVENT_REACT) reacted = 1, out->reacted = 1;
            if (ev[i].type == RC_EVENT_FELL) out->fell = 1;
            if (ev[i].type == RC_EVENT_LIFT && ev[i].value >= 0 && ev[i].value < 2) {
                foot_track* ft = &feet[ev[i].value];
                ft->lifting = 1;
                ft->lifted_1cm = 0;
                ft->planted = 0;
                memcpy(ft->lift_pos, ev[i].position, sizeof ft->lift_pos);
            }
            if (ev[i].type == RC_EVENT_PLANT && ev[i].value >= 0 && ev[i].value < 2) {
                int leg = ev[i].value;
                foot_track* ft = &feet[leg];
                float dx = ev[i].position[0] - ft->lift_pos[0], dz = ev[i].position[2] - ft->lift_pos[2];
                float len = sqrtf(dx * dx + dz * dz);
                if (out->step_length_count < RC_SCN_MAX_STEPS) out->step_lengths_m[out->step_length_count++] = len;
                out->steps += 1;
                if (out->first_plant_s < 0) out->first_plant_s = (float)(ev[i].time - onset);
                ft->lifting = 0;
                /* leg cross: in the heading frame at planting, the left foot must be left of the right */
                float a = st.heading, l[2] = {cosf(a), -sinf(a)};
                float pl = tr[RC_BODY_L_FOOT].position[0] * l[0] + tr[RC_BODY_L_FOOT].position[2] * l[1];
                float pr = tr[RC_BODY_R_FOOT].position[0] * l[0] + tr[RC_BODY_R_FOOT].position[2] * l[1];
                if (pl - pr < 0.0f) out->leg_cross += 1, out->crossed_plants += 1;
                if (sc->terrain == RC_SCN_TERRAIN_STEP && out->landing_count < RC_SCN_MAX_LANDINGS) {
                    float od = 0.0f;
                    int32_t land = classify_landing(w, &tr[leg ? RC_BODY_R_FOOT : RC_BODY_L_FOOT], foot_ext, tw.level,
                                                    sc->terrain_rise_m, &od);
                    out->landing_over_drop[out->landing_count] = od;
                    out->landings[out->landing_count++] = land;
                    out->landings_edge += land == RC_SCN_LAND_EDGE;
                }
            }
            if (ev[i].type == RC_EVENT_ABSORBED && ev[i].value == 1) absorbed = 1, out->absorbed += 1;
            if (ev[i].type == RC_EVENT_HIT) out->hit_events += 1;
            if (!sc->get_up || getup_done_t >= 0.0) continue;
            /* getting up: at rest it is asked to, then timed to KINEMATIC */
            if (ev[i].type == RC_EVENT_AT_REST && ev[i].value != RC_LYING_NONE && !out->getup_tried) {
                const rc_pose* poses = NULL;
                int32_t count = 0;
                float ft = 0.0f;
                if (sc->get_up == RC_SCN_GET_UP_CLIP) {
                    int side = ev[i].value == RC_LYING_FACE_UP ? 0 : 1;
                    poses = env->get_up_poses[side], count = env->get_up_count[side], ft = env->get_up_frame_time[side];
                }
                if ((r = rc_character_get_up(c, poses, count, ft)) != RC_OK) break;
                out->getup_tried = 1;
                out->getup_lying = ev[i].value;
                getup_rest_t = ev[i].time;
                memcpy(getup_rest_pelvis, tr[RC_BODY_PELVIS].position, sizeof getup_rest_pelvis);
            }
            if (!out->getup_tried) continue;
            if (ev[i].type == RC_EVENT_FELL) out->getup_fell_again = 1, getup_done_t = now;
            if (ev[i].type == RC_EVENT_RECOVERED) out->getup_tilt_deg = st.tilt / DEG;
            if (ev[i].type == RC_EVENT_KINEMATIC) {
                out->getup_stood = 1;
                out->getup_time_s = (float)(ev[i].time - getup_rest_t);
                out->getup_moved_m = hypotf(tr[RC_BODY_PELVIS].position[0] - getup_rest_pelvis[0],
                                            tr[RC_BODY_PELVIS].position[2] - getup_rest_pelvis[2]);
                getup_done_t = now;
            }
        }
        if (r != RC_OK) break;
        if (out->getup_tried) out->getup_force_bw = fmaxf(out->getup_force_bw, stx.get_up_force);
        if (clip.index1 && now + 1e-9 >= onset && !strcmp(sc->family, "hits")) {
            /* the walk goes on: the shown root against the clip's, and how far the upper body
             * moves from the clip's */
            rc_pose o;
            rc_character_get_pose(c, &o);
            out->root_dev_m = fmaxf(out->root_dev_m, hypotf(o.root_position[0] - target.root_position[0],
                                                            o.root_position[2] - target.root_position[2]));
            for (int j = 0; j <= RC_JOINT_R_ELBOW; ++j)
                out->upper_dev_deg = fmaxf(out->upper_dev_deg, quat_angle(o.joint_rotations[j], target.joint_rotations[j]) / DEG);
        }
        if (sc->terrain) {
            /* the world's measures: the fastest body, bodies in the boxes, the wall's face, the crate
             * touched, the second character */
            for (int i = 0; i < RC_BODY_COUNT; ++i) out->max_body_speed = fmaxf(out->max_body_speed, body_speed[i]);
            for (int bx = 0; bx < tw.box_count; ++bx) {
                terrain_box box = tw.boxes[bx];
                if (tw.platform.index1 && tw.box_ids[bx].index1 == tw.platform.index1) {
                    rc_transform pt;
                    if (rc_shape_get_transform(w, tw.platform, &pt) == RC_OK) memcpy(box.pos, pt.position, sizeof box.pos);
                }
                for (int i = 0; i < RC_BODY_COUNT; ++i) {
                    float d = body_box_depth(&tr[i], &ext_all[3 * i], i, &box);
                    if (d > out->max_shape_depth_m) out->max_shape_depth_m = d;
                }
            }
            if (sc->terrain == RC_SCN_TERRAIN_WALL)
                for (int i = 0; i < RC_BODY_COUNT; ++i)
                    if (tr[i].position[0] * tw.u[0] + tr[i].position[2] * tw.u[2] > tw.wall_face) out->passed_through = 1;
            if (sc->terrain == RC_SCN_TERRAIN_CRATE) {
                rc_contact_event cev[64];
                int32_t nc = 0;
                if (rc_world_get_contact_events(w, cev, 64, &nc) == RC_OK)
                    for (int i = 0; i < nc; ++i)
                        if (cev[i].other_shape.index1 == tw.box_ids[0].index1 && cev[i].other_shape.generation == tw.box_ids[0].generation)
                            out->shape_touched = 1;
            }
            if (now <= onset + 1e-9 || st.phase == RC_PHASE_REACTING || st.phase == RC_PHASE_FALLEN) {
                float worst = 0.0f;
                for (int leg = 0; leg < 2; ++leg) {
                    float g = sole_gap(w, &tw, &tr[leg ? RC_BODY_R_FOOT : RC_BODY_L_FOOT], foot_ext);
                    if (g > 1e8f) continue;
                    if (fabsf(g) > fabsf(worst)) worst = g;
                    if (now > onset + 1e-9 && g < out->min_sim_feet_gap_m) out->min_sim_feet_gap_m = g;
                }
                if (now <= onset + 1e-9) out->onset_feet_gap_m = worst;
            }
            if (tw.platform.index1 && now <= onset + 1e-9) {
                rc_transform pt;
                rc_shape_get_transform(w, tw.platform, &pt);
                for (int k = 0; k < 3; ++k) drift_from[k] = tr[RC_BODY_PELVIS].position[k] - pt.position[k];
            }
            if (other.index1) {
                rc_character_state so;
                rc_character_get_state(other, &so);
                rc_event oe[64];
                int32_t one = 0;
                rc_character_poll_events(other, oe, 64, &one);
                for (int i = 0; i < one; ++i) {
                    if (oe[i].type == RC_EVENT_REACT) out->other_reacted = 1;
                    if (oe[i].type == RC_EVENT_FELL) out->other_fell = 1;
                }
                if (so.phase == RC_PHASE_FALLEN || (so.ground_contacts & ~((1u << RC_BODY_L_FOOT) | (1u << RC_BODY_R_FOOT))))
                    out->other_fell = 1;
                other_done = out->other_fell || (so.phase == RC_PHASE_KINEMATIC && now + 1e-9 >= last_end);
                if (now >= onset + 0.1 - 1e-9) {
                    rc_transform to[RC_BODY_COUNT];
                    rc_character_get_body_transforms(other, to, RC_BODY_COUNT, &n);
                    for (int i = 0; i < RC_BODY_COUNT; ++i)
                        for (int j = 0; j < RC_BODY_COUNT; ++j) {
                            float d = body_pair_depth(&tr[i], &ext_all[3 * i], i, &to[j], &ext_all[3 * j], j);
                            if (d > out->max_interpenetration_m) out->max_interpenetration_m = d;
                        }
                }
                if (fn) fn(user, now, other, &so);
            }
        }
        /* the episode is over when every push has been given and ended and the character is back
         * on its animation: handed back (after a reaction) or settled (after a sway) */
        int quiet = st.phase == RC_PHASE_KINEMATIC && !stx.absorbing && now + 1e-9 >= last_end;
        if (quiet && (reacted || absorbed) && !kinematic_again) {
            kinematic_again = 1;
            kinematic_at = now;
            rc_pose o;
            rc_character_get_pose(c, &o);
            memcpy(walk_from[0], o.root_position, sizeof walk_from[0]);
            memcpy(walk_from[1], target.root_position, sizeof walk_from[1]);
        }
        /* leg contact counts while the controller is in charge (REACTING, BLENDING): under
         * KINEMATIC the legs are the animation's, and a FALLEN ragdoll is limp */
        if (st.legs_touching && (st.phase == RC_PHASE_REACTING || st.phase == RC_PHASE_BLENDING || stx.absorbing))
            out->leg_cross += 1, out->leg_contact_frames += 1;
        const uint32_t feet_mask = (1u << RC_BODY_L_FOOT) | (1u << RC_BODY_R_FOOT);
        if (st.ground_contacts & ~feet_mask) out->fell = 1;
        if (st.phase == RC_PHASE_FALLEN) out->fell = 1;
        {
            /* the head's first ground contact, and whether a forearm (the hands are their tips) was down first */
            float hv = body_speed[RC_BODY_HEAD];
            const uint32_t forearms = (1u << RC_BODY_L_FOREARM) | (1u << RC_BODY_R_FOREARM);
            if (out->head_impact_speed < 0.0f) {
                if (st.ground_contacts & forearms) out->forearm_touched = 1;
                if (st.ground_contacts & (1u << RC_BODY_HEAD)) out->head_impact_speed = fmaxf(hv, head_v_last);
            }
            head_v_last = hv;
        }
        if (now > onset && st.tilt / DEG > out->max_tilt_deg) out->max_tilt_deg = st.tilt / DEG;

        for (int leg = 0; leg < 2; ++leg) {
            int32_t b = leg == 0 ? RC_BODY_L_FOOT : RC_BODY_R_FOOT;
            float hgt = tr[b].position[1] - heel_half;
            if (sc->terrain) hgt -= ground_below(w, tr[b].position[0], tr[b].position[1] + 0.3f, tr[b].position[2]);
            foot_track* ft = &feet[leg];
            /* first lift: the stepping foot above 1 cm after its LIFT event */
            if (ft->lifting && !ft->lifted_1cm && hgt > 0.01f) {
                ft->lifted_1cm = 1;
                if (out->first_lift_s < 0) out->first_lift_s = (float)(now - onset);
            }
            /* foot slide, over the whole episode: while REACTING, a foot on the ground that is not
             * stepping; while BLENDING back, a flat foot on the ground that the animation has
             * planted (its heel-to-toe roll is not a slide). A foot that bears weight through the
             * hand-back keeps its anchor: it must not move from the reaction into the blend. */
            int bearing = 0;
            if (st.phase == RC_PHASE_REACTING) bearing = st.foot_contact[leg] && st.stepping_leg != leg;
            else if (st.phase == RC_PHASE_BLENDING || stx.absorbing) /* kinematic bodies: on the ground, or within 5 mm of it */
                bearing = (st.foot_contact[leg] || hgt < 0.005f) && target.foot_contact[leg] != RC_CONTACT_OFF &&
                          foot_tilt(&tr[b]) < 10.0f * DEG;
            if (!bearing) {
                ft->planted = 0;
                continue;
            }
            if (!ft->planted) {
                ft->planted = 1;
                memset(ft->corner_on, 0, sizeof ft->corner_on);
            }
            /* the slip of the foot is that of its contact: of the corners of its box on the ground
             * (within 5 mm), the one that moved least since it came down. A foot that rolls onto
             * its toes or its heel turns about corners that stay; a foot that slides moves them all. */
            float slip = -1.0f;
            int sole_down = 0;
            /* on a moving platform the slip is against the platform: its motion is taken out */
            float carry[3] = {0.0f, 0.0f, 0.0f};
            if (tw.platform.index1) {
                rc_transform pt;
                if (rc_shape_get_transform(w, tw.platform, &pt) == RC_OK)
                    for (int k = 0; k < 3; ++k) carry[k] = pt.position[k] - tw.platform_start[k];
            }
            for (int i = 0; i < 9; ++i) {
                /* the corners, then the centre of the sole, which bears weight when the foot is flat
                 * (its four sole corners down): a foot that turns on the spot turns about it */
                float v[3] = {(i & 1) ? foot_ext[0] : -foot_ext[0], (i & 2) ? foot_ext[1] : -foot_ext[1],
                              (i & 4) ? foot_ext[2] : -foot_ext[2]}, q[4];
                if (i == 8) v[0] = 0.0f, v[1] = -foot_ext[1], v[2] = 0.0f;
                memcpy(q, tr[b].rotation, sizeof q);
                rotate(q, v);
                for (int k = 0; k < 3; ++k) v[k] += tr[b].position[k];
                float under = wd.ground_height;
                if (sc->terrain && i < 8) under = ground_below(w, v[0], v[1] + 0.3f, v[2]);
                int on = i < 8 ? v[1] - under < 0.005f : sole_down == 4;
                if (i < 8 && !(i & 2) && on) sole_down++;
                float rel[3] = {v[0] - carry[0], v[1] - carry[1], v[2] - carry[2]};
                if (on && !ft->corner_on[i]) memcpy(ft->corner_at[i], rel, sizeof rel);
                ft->corner_on[i] = on;
                if (!on) continue;
                float dx = rel[0] - ft->corner_at[i][0], dz = rel[2] - ft->corner_at[i][2];
                float d = sqrtf(dx * dx + dz * dz);
                if (slip < 0.0f || d < slip) slip = d;
            }
            if (slip > 0.0f) {
                float* m = st.phase == RC_PHASE_REACTING ? &out->foot_slide_react_m : &out->foot_slide_blend_m;
                if (slip > *m) *m = slip;
                if (slip > out->foot_slide_m) out->foot_slide_m = slip;
            }
        }
        out->assist_peak[0] = fmaxf(out->assist_peak[0], st.assist.peak_head);
        out->assist_peak[1] = fmaxf(out->assist_peak[1], st.assist.peak_foot);
        out->assist_peak[2] = fmaxf(out->assist_peak[2], st.assist.peak_pin);
        out->assist_peak[3] = fmaxf(out->assist_peak[3], st.assist.peak_yaw);
        for (int k = 0; k < 4; ++k) out->assist_impulse[k] = fmaxf(out->assist_impulse[k], st.assist_impulse[k]);
        {
            const float* hm = stx.helper_momentum;
            const float* om = out->helper_momentum;
            if (hm[0] * hm[0] + hm[1] * hm[1] + hm[2] * hm[2] > om[0] * om[0] + om[1] * om[1] + om[2] * om[2])
                memcpy(out->helper_momentum, hm, sizeof out->helper_momentum);
            if (fabsf(stx.helper_yaw_momentum) > fabsf(out->helper_yaw_momentum)) out->helper_yaw_momentum = stx.helper_yaw_momentum;
            out->pin_friction_ratio = fmaxf(out->pin_friction_ratio, stx.pin_friction_ratio);
        }

        if (kinematic_again && out->return_err_deg < 0 && now >= kinematic_at + 1.0) {
            /* 1 s after the hand-back: output vs kinematic target, joint by joint */
            rc_pose o;
            rc_character_get_pose(c, &o);
            float sum = 0;
            for (int j = 0; j < RC_JOINT_COUNT; ++j) sum += quat_angle(o.joint_rotations[j], target.joint_rotations[j]);
            out->return_err_deg = sum / RC_JOINT_COUNT / DEG;
            /* and a clip walks on at its own speed: the output root against the animation's */
            if (clip.index1) {
                float dout = 0.0f, danim = 0.0f;
                for (int k = 0; k < 3; k += 2) {
                    dout += (o.root_position[k] - walk_from[0][k]) * (o.root_position[k] - walk_from[0][k]);
                    danim += (target.root_position[k] - walk_from[1][k]) * (target.root_position[k] - walk_from[1][k]);
                }
                out->walk_on_ratio = danim > 1e-6f ? sqrtf(dout / danim) : -1.0f;
            }
        }
        if (kinematic_again && !out->recovered && !out->fell) {
            /* speed relative to the kinematic motion (a walk recovers into walking): under
             * kinematic control the body moves exactly with the clip */
            float vx = clip.index1 ? 0.0f : st.com_velocity[0], vz = clip.index1 ? 0.0f : st.com_velocity[2];
            if (sqrtf(vx * vx + vz * vz) < 0.1f && now - last_end <= 6.0) {
                out->recovered = 1;
                out->recover_time_s = (float)(now - last_end);
                out->yaw_deg = wrap_pi(st.heading - heading_onset) / DEG;
            }
        }
        if (fn) fn(user, now, c, &st);
        if (out->recovered && out->return_err_deg >= 0 && (!other.index1 || other_done)) break; /* all measured */
        if (sc->get_up && getup_done_t >= 0.0 && now >= getup_done_t + 0.5) break; /* stood (or fell again), shown */
        if (sc->get_up && getup_rest_t >= 0.0 && now >= getup_rest_t + 8.0) break;  /* did not stand in 8 s */
    }
    if (!out->recovered) {
        rc_character_state st;
        rc_character_get_state(c, &st);
        out->yaw_deg = wrap_pi(st.heading - heading_onset) / DEG;
    }
    if (sc->terrain) {
        rc_transform tr[RC_BODY_COUNT];
        int32_t n;
        rc_character_get_body_transforms(c, tr, RC_BODY_COUNT, &n);
        for (int leg = 0; leg < 2; ++leg) {
            float g = sole_gap(w, &tw, &tr[leg ? RC_BODY_R_FOOT : RC_BODY_L_FOOT], foot_ext);
            if (g < 1e8f && fabsf(g) > fabsf(out->feet_ground_gap_m)) out->feet_ground_gap_m = g;
        }
        if (tw.platform.index1) {
            rc_transform pt;
            rc_shape_get_transform(w, tw.platform, &pt);
            float dx = tr[RC_BODY_PELVIS].position[0] - pt.position[0] - drift_from[0];
            float dz = tr[RC_BODY_PELVIS].position[2] - pt.position[2] - drift_from[2];
            out->platform_drift_m = sqrtf(dx * dx + dz * dz);
        }
        if (other.index1) {
            rc_character_state so;
            rc_character_get_state(other, &so);
            out->other_recovered = !out->other_fell && so.phase == RC_PHASE_KINEMATIC;
        }
    }
    if (out->fell) out->recovered = 0;
    out->hands_first = out->fell && out->forearm_touched;
    out->small_push_fall = out->fell && out->max_push_ns < 20.0f;
    float sum = 0;
    for (int i = 0; i < out->step_length_count; ++i) {
        sum += out->step_lengths_m[i];
        if (out->step_lengths_m[i] > out->max_step_length_m) out->max_step_length_m = out->step_lengths_m[i];
    }
    out->mean_step_length_m = out->step_length_count ? sum / out->step_length_count : 0.0f;
    out->cpu_us_per_step = out->substeps ? (float)(cpu * 1e6 / out->substeps) : 0.0f;
    rc_world_destroy(w);
    if (clip.index1) rc_motion_destroy(clip);
    out->error = r;
    return r;
}

int32_t rc_scn_set_param(rc_params* p, const char* name, float value)
{
    static const struct { const char* name; size_t off; int is_int; } k[] = {
#define PF(n) {#n, offsetof(rc_params, n), 0}
#define PI(n) {#n, offsetof(rc_params, n), 1}
        PF(fall_tilt), PF(fallen_gain_scale), PF(c_f), PF(c_v), PF(c_d), PF(phi_max), PF(tau_max), PF(lift_time),
        PF(lift_hip), PF(lift_knee), PF(place_time), PF(foot_force_rate), PF(foot_force_max), PF(head_force_gain),
        PF(head_force_max), PF(pin_force_max), PF(balanced_speed), PF(blend_time), PI(max_steps), PI(placement),
        PF(capture_margin), PF(handback_speed), PF(step_delay), PF(leg_clearance), PI(ground_feet), PI(foot_locks),
        PF(absorb_limit), PI(torque_only), PI(protective_arms), PI(upper_body_hits), PI(stance_hip_balance),
#undef PF
#undef PI
    };
    for (size_t i = 0; i < sizeof k / sizeof k[0]; ++i) {
        if (strcmp(k[i].name, name) != 0) continue;
        char* at = (char*)p + k[i].off;
        if (k[i].is_int) {
            int32_t v = (int32_t)lroundf(value);
            memcpy(at, &v, sizeof v);
        } else {
            memcpy(at, &value, sizeof value);
        }
        return 1;
    }
    return 0;
}

void rc_scn_write_json(FILE* f, const rc_scn_case* sc, const rc_scn_result* r, int32_t timings)
{
    fprintf(f, "{\"name\": \"%s\", \"family\": \"%s\", \"motion\": \"%s\", \"part\": \"%s\", \"dir_deg\": %.0f, \"impulse_ns\": %.1f, ",
            sc->name, sc->family[0] ? sc->family : "matrix", rc_scn_motion_name(sc->motion), sc->push_count ? sc->pushes[0].part : "",
            sc->push_count ? (double)sc->pushes[0].dir_deg : 0.0, (double)sc->impulse_ns);
    fprintf(f, "\"onset\": \"%s\", ", rc_scn_onset_name(sc->onset));
    if (sc->onset_clip_s >= 0.0) fprintf(f, "\"onset_clip_s\": %.4f, ", sc->onset_clip_s);
    if (sc->family[0] && strncmp(sc->family, "random", 6) == 0) {
        fprintf(f, "\"seed\": %u, \"pushes\": [", (unsigned)sc->seed);
        for (int i = 0; i < sc->push_count; ++i)
            fprintf(f, "%s[\"%s\", %.0f, %.1f, %.3f, %.3f]", i ? ", " : "", sc->pushes[i].part, (double)sc->pushes[i].dir_deg,
                    (double)(sc->pushes[i].force_n * sc->pushes[i].duration_s), (double)sc->pushes[i].duration_s,
                    (double)sc->pushes[i].delay_s);
        fprintf(f, "], ");
    }
    if (sc->clip[0]) fprintf(f, "\"clip\": \"%s\", ", sc->clip);
    fprintf(f, "\"placement\": \"%s\", ", sc->placement == RC_PLACEMENT_CAPTURE_POINT ? "capture_point" : "paper");
    if (sc->no_absorb) fprintf(f, "\"no_absorb\": true, ");
    fprintf(f, "\"recovered\": %s, \"fell\": %s, \"reacted\": %s, \"absorbed\": %d, \"steps\": %d, \"first_lift_s\": ",
            r->recovered ? "true" : "false", r->fell ? "true" : "false", r->reacted ? "true" : "false", (int)r->absorbed,
            (int)r->steps);
    if (r->first_lift_s >= 0) fprintf(f, "%.3f", (double)r->first_lift_s);
    else fprintf(f, "null");
    fprintf(f, ", \"step_lengths_m\": [");
    for (int i = 0; i < r->step_length_count; ++i) fprintf(f, "%s%.3f", i ? ", " : "", (double)r->step_lengths_m[i]);
    fprintf(f, "], \"max_tilt_deg\": %.1f, \"yaw_deg\": %.1f, \"leg_cross\": %d, \"crossed_plants\": %d, "
               "\"leg_contact_frames\": %d, \"foot_slide_m\": %.4f, \"foot_slide_react_m\": %.4f, \"foot_slide_blend_m\": %.4f, ",
            (double)r->max_tilt_deg, (double)r->yaw_deg, (int)r->leg_cross, (int)r->crossed_plants,
            (int)r->leg_contact_frames, (double)r->foot_slide_m, (double)r->foot_slide_react_m, (double)r->foot_slide_blend_m);
    fprintf(f, "\"max_push_ns\": %.1f, \"small_push_fall\": %s, ", (double)r->max_push_ns, r->small_push_fall ? "true" : "false");
    if (sc->activate) fprintf(f, "\"start_speed_excess\": %.3f, ", (double)r->start_speed_excess);
    fprintf(f, "\"walk_on_ratio\": ");
    if (r->walk_on_ratio >= 0) fprintf(f, "%.3f, ", (double)r->walk_on_ratio);
    else fprintf(f, "null, ");
    static const char* names[4] = {"head_upright", "foot_guide", "foot_pin", "root_yaw_torque"};
    fprintf(f, "\"assist\": {");
    for (int k = 0; k < 4; ++k) {
        fprintf(f, "%s\"%s\": {\"peak\": %.1f, \"impulse\": %.2f, \"peak_fraction_of_weight\": ", k ? ", " : "", names[k],
                (double)r->assist_peak[k], (double)r->assist_impulse[k]);
        /* a case that failed to run has no body weight: null, not a NaN that is not JSON */
        if (r->body_weight_n > 0.0f) fprintf(f, "%.4f}", (double)(r->assist_peak[k] / r->body_weight_n));
        else fprintf(f, "null}");
    }
    /* what a physicist checks first: the momentum the forces from outside the body added, and
     * each helper's impulse against the pushes' */
    fprintf(f, "}, \"helpers\": {\"torque_only\": %s, \"net_momentum_ns\": [%.2f, %.2f, %.2f], \"net_momentum_fraction_of_push\": ",
            r->torque_only ? "true" : "false", (double)r->helper_momentum[0], (double)r->helper_momentum[1],
            (double)r->helper_momentum[2]);
    float hm = sqrtf(r->helper_momentum[0] * r->helper_momentum[0] + r->helper_momentum[1] * r->helper_momentum[1] +
                     r->helper_momentum[2] * r->helper_momentum[2]);
    if (r->push_impulse_ns > 0.0f) fprintf(f, "%.3f", (double)(hm / r->push_impulse_ns));
    else fprintf(f, "null");
    fprintf(f, ", \"yaw_momentum_nms\": %.2f, \"pin_friction_ratio\": %.3f, \"impulse_fraction_of_push\": {", (double)r->helper_yaw_momentum,
            (double)r->pin_friction_ratio);
    for (int k = 0; k < 3; ++k) {
        fprintf(f, "%s\"%s\": ", k ? ", " : "", names[k]);
        if (r->push_impulse_ns > 0.0f) fprintf(f, "%.3f", (double)(r->assist_impulse[k] / r->push_impulse_ns));
        else fprintf(f, "null");
    }
    fprintf(f, "}}, ");
    if (r->fell) {
        fprintf(f, "\"fall\": {\"head_impact_speed\": ");
        if (r->head_impact_speed >= 0.0f) fprintf(f, "%.2f", (double)r->head_impact_speed);
        else fprintf(f, "null");
        fprintf(f, ", \"hands_first\": %s}, ", r->hands_first ? "true" : "false");
    }
    fprintf(f, "\"first_plant_s\": ");
    if (r->first_plant_s >= 0) fprintf(f, "%.3f", (double)r->first_plant_s);
    else fprintf(f, "null");
    fprintf(f, ", \"return_err_deg\": ");
    if (r->return_err_deg >= 0) fprintf(f, "%.2f", (double)r->return_err_deg);
    else fprintf(f, "null");
    fprintf(f, ", \"recover_time_s\": ");
    if (r->recover_time_s >= 0) fprintf(f, "%.2f", (double)r->recover_time_s);
    else fprintf(f, "null");
    if (sc->terrain) {
        fprintf(f, ", \"terrain\": {\"kind\": \"%s\", \"dir_deg\": %.1f, \"angle_deg\": %.1f, \"dist_m\": %.3f, "
                   "\"rise_m\": %.3f, \"levels\": %d, \"down\": %d, \"speed\": %.2f, \"seed\": %u}",
                rc_scn_terrain_name(sc->terrain), (double)sc->terrain_dir_deg, (double)sc->terrain_angle_deg,
                (double)sc->terrain_dist_m, (double)sc->terrain_rise_m, (int)sc->terrain_levels, (int)sc->terrain_down,
                (double)sc->terrain_speed, (unsigned)sc->seed);
        fprintf(f, ", \"landings\": [");
        for (int i = 0; i < r->landing_count; ++i)
            fprintf(f, "%s[\"%s\", %.2f]", i ? ", " : "", rc_scn_landing_name(r->landings[i]), (double)r->landing_over_drop[i]);
        fprintf(f, "], \"landings_edge\": %d, \"max_shape_depth_m\": %.4f, \"passed_through\": %s, \"max_body_speed\": %.2f, "
                   "\"shape_touched\": %s, \"feet_ground_gap_m\": %.4f, \"onset_feet_gap_m\": %.4f, \"min_sim_feet_gap_m\": %.4f",
                (int)r->landings_edge, (double)r->max_shape_depth_m, r->passed_through ? "true" : "false",
                (double)r->max_body_speed, r->shape_touched ? "true" : "false", (double)r->feet_ground_gap_m,
                (double)r->onset_feet_gap_m, (double)r->min_sim_feet_gap_m);
        if (sc->terrain == RC_SCN_TERRAIN_TWO)
            fprintf(f, ", \"max_interpenetration_m\": %.4f, \"other_reacted\": %s, \"other_recovered\": %s, \"other_fell\": %s",
                    (double)r->max_interpenetration_m, r->other_reacted ? "true" : "false", r->other_recovered ? "true" : "false",
                    r->other_fell ? "true" : "false");
        if (sc->terrain == RC_SCN_TERRAIN_PLATFORM) fprintf(f, ", \"platform_drift_m\": %.3f", (double)r->platform_drift_m);
    }
    if (!strcmp(sc->family, "hits"))
        fprintf(f, ", \"hits\": {\"events\": %d, \"root_dev_m\": %.4f, \"upper_dev_deg\": %.1f}", (int)r->hit_events,
                (double)r->root_dev_m, (double)r->upper_dev_deg);
    if (sc->get_up) {
        static const char* lying[4] = {"none", "face_up", "face_down", "side"};
        fprintf(f, ", \"get_up\": {\"motion\": \"%s\", \"tried\": %s, \"lying\": \"%s\", \"stood\": %s, \"fell_again\": %s, "
                   "\"time_s\": ", sc->get_up == RC_SCN_GET_UP_CLIP ? "clip" : "built_in", r->getup_tried ? "true" : "false",
                lying[r->getup_lying >= 0 && r->getup_lying < 4 ? r->getup_lying : 0], r->getup_stood ? "true" : "false",
                r->getup_fell_again ? "true" : "false");
        if (r->getup_time_s >= 0.0f) fprintf(f, "%.2f", (double)r->getup_time_s);
        else fprintf(f, "null");
        fprintf(f, ", \"tilt_deg\": ");
        if (r->getup_tilt_deg >= 0.0f) fprintf(f, "%.2f", (double)r->getup_tilt_deg);
        else fprintf(f, "null");
        fprintf(f, ", \"force_bw\": %.3f, \"moved_m\": %.2f}", (double)r->getup_force_bw, (double)r->getup_moved_m);
    }
    if (timings) fprintf(f, ", \"cpu_us_per_step\": %.2f", (double)r->cpu_us_per_step);
    fprintf(f, ", \"error\": %d}", (int)r->error);
}
