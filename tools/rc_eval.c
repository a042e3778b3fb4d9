/* rc_eval: runs the push scenarios of EVALUATION.md and writes the JSON report and the text
 * tables. One command regenerates docs/eval/ (scripts/eval.sh also draws the pictures and checks
 * the targets). `rc_eval --help` lists every option.
 *
 * Suites: "core" is the reaction-controller matrix (stand: 6 parts x 8 directions x 9 impulses;
 * walk and run at 3 gait phases; the successive and sustained sequences); "wild" is what a game
 * does (gait-phase sweeps over a whole cycle, random push sequences, bare activations at many
 * clip times); "default" is both; "world" is the game's world (family terrain: slopes, stairs,
 * kerbs, walls, a crate, bumps, a moving platform, two characters; build_terrain_suite()), also
 * added to any suite by --family terrain. Adding cases: append to build_core() / build_wild() /
 * build_terrain_suite(). */
#define _DEFAULT_SOURCE
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <time.h>
#if defined(__unix__) || defined(__APPLE__)
#include <sys/mman.h>
#include <sys/wait.h>
#include <unistd.h>
#define RC_EVAL_FORK 1
#endif

#include "scenario.h"

static const char* k_parts[] = {"pelvis", "belly", "chest", "head", "right_shoulder", "left_shoulder"};
static const float k_impulses[] = {10, 20, 30, 40, 60, 80, 100, 150, 200};
#define N_PARTS 6
#define N_IMP 9
#define N_DIR 8

typedef struct options {
    const char* suite;
    const char* families; /* comma-separated family filter, NULL: all of the suite */
    const char* placement;
    const char* json_path;
    const char* txt_path;
    const char* timings_path;
    const char* clip;     /* the wild families run on this clip instead of the CMU walk and run */
    const char* map;
    const char* getup_bvh_dir; /* --getup-bvh DIR: where the get-up clips are written */
    int jobs;
    int randoms;          /* random sequences per motion and family */
    int sweep_onsets;     /* onsets per gait cycle */
    float sweep_impulse;  /* the sweep's push (N*s); 0: walk 30, run 20 */
    int activations;      /* bare activations per clip */
    int quiet;
    float height, mass;
} options;

typedef struct suite {
    rc_scn_case* cases;
    int count, cap;
} suite;

static void add(suite* s, rc_scn_case c)
{
    if (s->count == s->cap) {
        s->cap = s->cap ? 2 * s->cap : 256;
        rc_scn_case* n = realloc(s->cases, (size_t)s->cap * sizeof *s->cases);
        if (!n) {
            fprintf(stderr, "rc_eval: out of memory\n");
            exit(2);
        }
        s->cases = n;
    }
    s->cases[s->count++] = c;
}

static int family_wanted(const options* o, const char* family)
{
    if (!o->families) return 1;
    const char* f = family[0] ? family : "matrix";
    size_t n = strlen(f);
    for (const char* p = o->families; (p = strstr(p, f)) != NULL; p += n)
        if ((p == o->families || p[-1] == ',') && (p[n] == ',' || p[n] == '\0')) return 1;
    return 0;
}

static void build_core(suite* s, const char* which, int placement)
{
    int quick = strcmp(which, "quick") == 0;
    int balance = strcmp(which, "balance") == 0;
    int stand_only = strcmp(which, "stand") == 0 || balance;
    /* stand: the whole push matrix (quick: two parts, fewer impulses) */
    for (int p = 0; p < N_PARTS; ++p) {
        if (quick && p != 1 && p != 2) continue;
        for (int d = 0; d < N_DIR; ++d)
            for (int i = 0; i < N_IMP; ++i) {
                if (quick && !(i == 1 || i == 3 || i == 4 || i == 8)) continue;
                add(s, rc_scn_make(RC_SCN_STAND, k_parts[p], 45.0f * (float)d, k_impulses[i], RC_ONSET_NONE, placement));
            }
    }
    /* balance (issue 15's set, for rc_params.torque_only and the helper sweep): the stand matrix
     * and a walk pushed at the chest with 20 N*s in 8 directions at the 3 gait phases (family
     * walk20), with absorb_limit 0: the gait's sway would take these pushes without physics */
    if (balance)
        for (int d = 0; d < N_DIR; ++d)
            for (int o = RC_ONSET_LEFT_STRIKE; o <= RC_ONSET_RIGHT_STRIKE; ++o) {
                rc_scn_case c = rc_scn_make(RC_SCN_WALK, "chest", 45.0f * (float)d, 20.0f, o, placement);
                snprintf(c.family, sizeof c.family, "walk20");
                c.no_absorb = 1; /* the physics, not the gait's sway (which takes up to ~22 N*s) */
                add(s, c);
            }
    if (stand_only) return;
    /* walk: chest, 30 N*s, 4 directions x 3 onsets; run: chest, 20 N*s */
    for (int m = RC_SCN_WALK; m <= RC_SCN_RUN; ++m)
        for (int d = 0; d < 4; ++d)
            for (int o = RC_ONSET_LEFT_STRIKE; o <= RC_ONSET_RIGHT_STRIKE; ++o)
                add(s, rc_scn_make((rc_scn_motion)m, "chest", 90.0f * (float)d, m == RC_SCN_WALK ? 30.0f : 20.0f, o, placement));
    add(s, rc_scn_successive(placement));
    add(s, rc_scn_sustained(placement));
}

/* The wild families on one moving motion (a CMU clip, or --clip). */
static void build_wild_motion(suite* s, const options* o, const rc_scn_env* env, rc_scn_motion m, float impulse, int placement)
{
    rc_motion_id clip;
    const char* path = m == RC_SCN_CLIP ? o->clip : "";
    if (rc_scn_load_clip(env, m, path, o->map, o->height > 0 ? o->height : 1.75f, &clip) != RC_OK) {
        fprintf(stderr, "rc_eval: cannot load the clip for %s: %s\n", rc_scn_motion_name(m), rc_last_error());
        exit(2);
    }
    double lhs, cycle, dur;
    rc_scn_gait_cycle(clip, &lhs, &cycle, &dur);
    rc_motion_destroy(clip);
    /* the gait-phase sweep: onsets spread over a whole cycle centred on the clip's wrap (the wrap
     * itself is one of them), chest, 8 directions */
    for (int d = 0; d < N_DIR; ++d)
        for (int k = 0; k < o->sweep_onsets; ++k) {
            rc_scn_case c = rc_scn_make(m, "chest", 45.0f * (float)d, o->sweep_impulse > 0.0f ? o->sweep_impulse : impulse,
                                        RC_ONSET_NONE, placement);
            snprintf(c.family, sizeof c.family, "sweep");
            c.onset_clip_s = fmod(dur - 0.5 * cycle + cycle * (double)k / (double)o->sweep_onsets, dur);
            if (m == RC_SCN_CLIP) snprintf(c.clip, sizeof c.clip, "%s", o->clip);
            if (o->map) snprintf(c.map, sizeof c.map, "%s", o->map);
            add(s, c);
        }
    for (int small = 1; small >= 0; --small)
        for (int k = 0; k < o->randoms; ++k) {
            rc_scn_case c = rc_scn_random(m, (uint32_t)(1000 * m + k), small, placement, dur);
            if (m == RC_SCN_CLIP) snprintf(c.clip, sizeof c.clip, "%s", o->clip);
            if (o->map) snprintf(c.map, sizeof c.map, "%s", o->map);
            add(s, c);
        }
    for (int k = 0; k < o->activations; ++k) {
        rc_scn_case c = rc_scn_activation(m, dur * (double)k / (double)o->activations, placement);
        if (m == RC_SCN_CLIP) snprintf(c.clip, sizeof c.clip, "%s", o->clip);
        if (o->map) snprintf(c.map, sizeof c.map, "%s", o->map);
        add(s, c);
    }
}

static void build_wild(suite* s, const options* o, const rc_scn_env* env, int placement)
{
    for (int small = 1; small >= 0; --small)
        for (int k = 0; k < o->randoms; ++k) add(s, rc_scn_random(RC_SCN_STAND, (uint32_t)k, small, placement, 0.0));
    if (o->clip) {
        build_wild_motion(s, o, env, RC_SCN_CLIP, 30.0f, placement);
        return;
    }
    build_wild_motion(s, o, env, RC_SCN_WALK, 30.0f, placement);
    build_wild_motion(s, o, env, RC_SCN_RUN, 20.0f, placement);
}

static char cell(const rc_scn_result* r)
{
    if (r->error) return 'E';
    if (r->fell) return 'F';
    if (r->recovered) return 'R';
    return '?'; /* neither: still reacting when the time ran out */
}

static int is_core(const rc_scn_case* c) { return c->family[0] == '\0'; }

static void write_core_tables(FILE* f, const suite* s, const rc_scn_result* res, int placement)
{
    const char* pname = placement == RC_PLACEMENT_CAPTURE_POINT ? "capture_point" : "paper";
    for (int p = 0; p < N_PARTS; ++p) {
        int any = 0;
        for (int k = 0; k < s->count; ++k)
            any |= is_core(&s->cases[k]) && s->cases[k].motion == RC_SCN_STAND && !s->cases[k].name[0] &&
                   s->cases[k].placement == placement && strcmp(s->cases[k].pushes[0].part, k_parts[p]) == 0;
        if (!any) continue;
        fprintf(f, "\nstand, %s, placement %s: R = recovered, F = fell, ? = still reacting at 6 s; digit = steps\n",
                k_parts[p], pname);
        fprintf(f, "%8s", "dir\\N*s");
        for (int i = 0; i < N_IMP; ++i) fprintf(f, "%6.0f", (double)k_impulses[i]);
        fprintf(f, "\n");
        for (int d = 0; d < N_DIR; ++d) {
            fprintf(f, "%8d", 45 * d);
            for (int i = 0; i < N_IMP; ++i) {
                int found = -1;
                for (int k = 0; k < s->count; ++k) {
                    const rc_scn_case* c = &s->cases[k];
                    if (is_core(c) && c->motion == RC_SCN_STAND && !c->name[0] && c->placement == placement &&
                        strcmp(c->pushes[0].part, k_parts[p]) == 0 && (int)c->pushes[0].dir_deg == 45 * d &&
                        c->impulse_ns == k_impulses[i])
                        found = k;
                }
                if (found < 0) fprintf(f, "%6s", ".");
                else fprintf(f, "%5c%d", cell(&res[found]), res[found].steps > 9 ? 9 : (int)res[found].steps);
            }
            fprintf(f, "\n");
        }
    }
    for (int m = RC_SCN_WALK; m <= RC_SCN_RUN; ++m) {
        int n = 0, rec = 0;
        for (int k = 0; k < s->count; ++k)
            if (is_core(&s->cases[k]) && s->cases[k].motion == (rc_scn_motion)m && !s->cases[k].name[0] &&
                s->cases[k].placement == placement)
                n++, rec += res[k].recovered;
        if (!n) continue;
        fprintf(f, "\n%s, chest, placement %s: %d of %d recovered\n", rc_scn_motion_name((rc_scn_motion)m), pname, rec, n);
        for (int k = 0; k < s->count; ++k) {
            const rc_scn_case* c = &s->cases[k];
            if (!is_core(c) || c->motion != (rc_scn_motion)m || c->name[0] || c->placement != placement) continue;
            fprintf(f, "  dir %3.0f  onset %-18s  %c  steps %d\n", (double)c->pushes[0].dir_deg, rc_scn_onset_name(c->onset),
                    cell(&res[k]), (int)res[k].steps);
        }
    }
    for (int k = 0; k < s->count; ++k) {
        if (!s->cases[k].name[0] || !is_core(&s->cases[k]) || s->cases[k].placement != placement) continue;
        fprintf(f, "\n%s (placement %s): %c, %d steps, max tilt %.1f deg\n", s->cases[k].name, pname, cell(&res[k]),
                (int)res[k].steps, (double)res[k].max_tilt_deg);
    }
}

static const char* motion_label(const rc_scn_case* c)
{
    if (c->motion == RC_SCN_CLIP) {
        const char* slash = strrchr(c->clip, '/');
        return slash ? slash + 1 : c->clip;
    }
    return rc_scn_motion_name(c->motion);
}

/* The wild families: the gait-phase sweep as a direction x onset grid, and one line of counts
 * for each random family and the activations, per motion. */
static void write_wild_tables(FILE* f, const suite* s, const rc_scn_result* res, int placement)
{
    const char* pname = placement == RC_PLACEMENT_CAPTURE_POINT ? "capture_point" : "paper";
    for (int m = RC_SCN_STAND; m <= RC_SCN_CLIP; ++m) {
        int first = -1, n = 0, rec = 0, onsets = 0;
        for (int k = 0; k < s->count; ++k) {
            const rc_scn_case* c = &s->cases[k];
            if (strcmp(c->family, "sweep") || c->motion != (rc_scn_motion)m || c->placement != placement) continue;
            if (first < 0) first = k;
            if ((int)c->pushes[0].dir_deg == 0) onsets++;
            n++, rec += res[k].recovered;
        }
        if (!n) continue;
        const rc_scn_case* c0 = &s->cases[first];
        fprintf(f, "\ngait-phase sweep, %s, %s %.0f N*s, placement %s: %d of %d recovered (rows: direction; columns: "
                   "onsets over one cycle, the wrap in the middle)\n",
                motion_label(c0), c0->pushes[0].part, (double)c0->impulse_ns, pname, rec, n);
        for (int d = 0; d < N_DIR; ++d) {
            fprintf(f, "%8d  ", 45 * d);
            for (int k = 0; k < s->count; ++k) {
                const rc_scn_case* c = &s->cases[k];
                if (strcmp(c->family, "sweep") || c->motion != (rc_scn_motion)m || c->placement != placement ||
                    (int)c->pushes[0].dir_deg != 45 * d)
                    continue;
                fprintf(f, "%c", cell(&res[k]));
            }
            fprintf(f, "\n");
        }
        (void)onsets;
    }
    static const char* fams[] = {"random_small", "random", "activation"};
    for (int fi = 0; fi < 3; ++fi)
        for (int m = RC_SCN_STAND; m <= RC_SCN_CLIP; ++m) {
            int n = 0, rec = 0, fell = 0, slide = 0, contact = 0, small_fall = 0, first = -1;
            float excess = 0.0f;
            for (int k = 0; k < s->count; ++k) {
                const rc_scn_case* c = &s->cases[k];
                if (strcmp(c->family, fams[fi]) || c->motion != (rc_scn_motion)m || c->placement != placement) continue;
                if (first < 0) first = k;
                n++, rec += res[k].recovered, fell += res[k].fell, small_fall += res[k].small_push_fall;
                slide += res[k].recovered && res[k].foot_slide_m > 0.02f;
                contact += res[k].recovered && res[k].leg_contact_frames > 0;
                if (res[k].start_speed_excess > excess) excess = res[k].start_speed_excess;
            }
            if (!n) continue;
            fprintf(f, "\n%s, %s, placement %s: %d of %d recovered, %d fell", fams[fi], motion_label(&s->cases[first]), pname,
                    rec, n, fell);
            if (fi == 0) fprintf(f, " (falls after only small pushes: %d)", small_fall);
            fprintf(f, "; recovered with a foot sliding > 2 cm: %d, with leg contact: %d", slide, contact);
            if (fi == 2) fprintf(f, "; largest start speed over the animation's: %.2f m/s", (double)excess);
            fprintf(f, "\n");
            if (fi < 2) {
                fprintf(f, "  not recovered (seed: pushes as part/dir/N*s):");
                int shown = 0;
                for (int k = 0; k < s->count && shown < 12; ++k) {
                    const rc_scn_case* c = &s->cases[k];
                    if (strcmp(c->family, fams[fi]) || c->motion != (rc_scn_motion)m || c->placement != placement ||
                        res[k].recovered)
                        continue;
                    fprintf(f, "%s %u%c", shown ? "," : "", (unsigned)c->seed, cell(&res[k]));
                    shown++;
                }
                fprintf(f, "%s\n", shown ? "" : " none");
            }
        }
}

/* The game's world (family "terrain", --suite world): standing on slopes, before stairs and
 * kerbs and on top of them, against walls, before a crate, on bumps, on a moving platform, and
 * two characters; chest pushes (30 N*s unless said). */
static rc_scn_case terrain_case(const char* name, int32_t kind, float push_dir, float impulse)
{
    rc_scn_case c = rc_scn_terrain_case(kind, push_dir, impulse);
    snprintf(c.name, sizeof c.name, "%s", name);
    return c;
}

static void build_terrain_suite(suite* s, int placement)
{
    static const float angles[] = {5, 10, 15, 20};
    for (int a = 0; a < 4; ++a)
        for (int d = 0; d < N_DIR; ++d) {
            /* uphill ahead: 0 = pushed uphill, 180 = downhill, 90/270 = across the fall line */
            char name[48];
            snprintf(name, sizeof name, "slope_%.0f", (double)angles[a]);
            rc_scn_case c = terrain_case(name, RC_SCN_TERRAIN_SLOPE, 45.0f * (float)d, 30.0f);
            c.terrain_angle_deg = angles[a];
            c.placement = placement;
            add(s, c);
        }
    /* stairs (3 steps of 0.15 m, 0.30 m tread) and a kerb (0.10 m), up and down: the edge ahead or
     * behind at two distances, pushed toward it and 45 deg either side */
    static const struct { const char* name; int levels; float rise; int down; } steps[] = {
        {"stair_up", 3, 0.15f, 0}, {"stair_down", 3, 0.15f, 1}, {"kerb_up", 1, 0.10f, 0}, {"kerb_down", 1, 0.10f, 1}};
    static const float dists[] = {0.3f, 0.5f};
    for (int k = 0; k < 4; ++k)
        for (int side = 0; side < 2; ++side)
            for (int di = 0; di < 2; ++di)
                for (int off = -1; off <= 1; ++off) {
                    float edge = side ? 180.0f : 0.0f;
                    rc_scn_case c = terrain_case(steps[k].name, RC_SCN_TERRAIN_STEP, fmodf(edge + 45.0f * (float)off + 360.0f, 360.0f), 30.0f);
                    c.terrain_dir_deg = edge;
                    c.terrain_dist_m = dists[di];
                    c.terrain_levels = steps[k].levels;
                    c.terrain_rise_m = steps[k].rise;
                    c.terrain_down = steps[k].down;
                    c.placement = placement;
                    add(s, c);
                }
    /* walls 0.3 m behind, left and right, pushed toward them at 30 and 60 N*s */
    static const float walls[] = {180.0f, 90.0f, 270.0f};
    for (int k = 0; k < 3; ++k)
        for (int i = 0; i < 2; ++i) {
            rc_scn_case c = terrain_case(k ? "wall_side" : "wall_behind", RC_SCN_TERRAIN_WALL, walls[k], i ? 60.0f : 30.0f);
            c.terrain_dir_deg = walls[k];
            c.terrain_dist_m = 0.3f;
            c.placement = placement;
            add(s, c);
        }
    /* a 0.4 m crate 0.35 m ahead, in the path of the first step */
    static const struct { float dir, imp; } crates[] = {{0, 30}, {-30, 30}, {30, 30}, {0, 50}};
    for (int k = 0; k < 4; ++k) {
        rc_scn_case c = terrain_case("crate", RC_SCN_TERRAIN_CRATE, fmodf(crates[k].dir + 360.0f, 360.0f), crates[k].imp);
        c.terrain_dist_m = 0.35f;
        c.terrain_rise_m = 0.4f;
        c.placement = placement;
        add(s, c);
    }
    /* random bumps up to 4 cm (seeded), 8 directions */
    for (int k = 0; k < 8; ++k) {
        rc_scn_case c = terrain_case("heightfield", RC_SCN_TERRAIN_HEIGHTFIELD, 45.0f * (float)k, 30.0f);
        c.terrain_rise_m = 0.04f;
        c.seed = (uint32_t)(k + 1);
        c.placement = placement;
        add(s, c);
    }
    /* a platform moving to the character's left at 0.5 m/s, pushes in 4 directions */
    for (int k = 0; k < 4; ++k) {
        rc_scn_case c = terrain_case("platform", RC_SCN_TERRAIN_PLATFORM, 90.0f * (float)k, 30.0f);
        c.terrain_dir_deg = 90.0f;
        c.terrain_speed = 0.5f;
        c.placement = placement;
        add(s, c);
    }
    /* two characters 0.8 m apart (ahead, left, behind), the first pushed into the second, 40 N*s */
    for (int k = 0; k < 3; ++k) {
        rc_scn_case c = terrain_case("two_characters", RC_SCN_TERRAIN_TWO, 90.0f * (float)k, 40.0f);
        c.terrain_dir_deg = 90.0f * (float)k;
        c.terrain_dist_m = 0.8f;
        c.placement = placement;
        add(s, c);
    }
}

/* A trace's --terrain SPEC onto a case: slope:ANGLE[:UPHILL_DIR], stair_up|stair_down|kerb_up|
 * kerb_down[:DIST[:EDGE_DIR]], wall[:DIR[:DIST]], crate[:DIST], heightfield[:SEED], platform[:SPEED],
 * two[:DIR] (DIR in the heading frame, deg). Returns 0 if SPEC is unknown. */
static int parse_terrain(const char* spec, rc_scn_case* c)
{
    char kind[32] = {0};
    float v1 = NAN, v2 = NAN;
    const char* colon = strchr(spec, ':');
    size_t n = colon ? (size_t)(colon - spec) : strlen(spec);
    if (n >= sizeof kind) return 0;
    memcpy(kind, spec, n);
    if (colon) sscanf(colon + 1, "%f:%f", &v1, &v2);
    snprintf(c->family, sizeof c->family, "terrain");
    snprintf(c->name, sizeof c->name, "%s", kind);
    if (!strcmp(kind, "slope")) {
        c->terrain = RC_SCN_TERRAIN_SLOPE;
        c->terrain_angle_deg = isnan(v1) ? 10.0f : v1;
        c->terrain_dir_deg = isnan(v2) ? 0.0f : v2;
        snprintf(c->name, sizeof c->name, "slope_%.0f", (double)c->terrain_angle_deg);
    } else if (!strcmp(kind, "stair_up") || !strcmp(kind, "stair_down") || !strcmp(kind, "kerb_up") || !strcmp(kind, "kerb_down")) {
        c->terrain = RC_SCN_TERRAIN_STEP;
        int stair = kind[0] == 's';
        c->terrain_levels = stair ? 3 : 1;
        c->terrain_rise_m = stair ? 0.15f : 0.10f;
        c->terrain_down = strstr(kind, "down") != NULL;
        c->terrain_dist_m = isnan(v1) ? 0.3f : v1;
        c->terrain_dir_deg = isnan(v2) ? 0.0f : v2;
    } else if (!strcmp(kind, "wall")) {
        c->terrain = RC_SCN_TERRAIN_WALL;
        c->terrain_dir_deg = isnan(v1) ? 180.0f : v1;
        c->terrain_dist_m = isnan(v2) ? 0.3f : v2;
        snprintf(c->name, sizeof c->name, "%s", c->terrain_dir_deg == 180.0f ? "wall_behind" : "wall_side");
    } else if (!strcmp(kind, "crate")) {
        c->terrain = RC_SCN_TERRAIN_CRATE;
        c->terrain_dist_m = isnan(v1) ? 0.35f : v1;
        c->terrain_rise_m = 0.4f;
    } else if (!strcmp(kind, "heightfield")) {
        c->terrain = RC_SCN_TERRAIN_HEIGHTFIELD;
        c->terrain_rise_m = 0.04f;
        c->seed = isnan(v1) ? 1u : (uint32_t)v1;
    } else if (!strcmp(kind, "platform")) {
        c->terrain = RC_SCN_TERRAIN_PLATFORM;
        c->terrain_speed = isnan(v1) ? 0.5f : v1;
        c->terrain_dir_deg = 90.0f;
    } else if (!strcmp(kind, "two")) {
        c->terrain = RC_SCN_TERRAIN_TWO;
        c->terrain_dir_deg = isnan(v1) ? 0.0f : v1;
        c->terrain_dist_m = 0.8f;
        snprintf(c->name, sizeof c->name, "two_characters");
    } else {
        return 0;
    }
    return 1;
}

static int is_terrain(const rc_scn_case* c) { return c->terrain != RC_SCN_TERRAIN_NONE; }

/* The terrain tables: one block per family of the world, the measures of its targets. */
static void write_terrain_tables(FILE* f, const suite* s, const rc_scn_result* res, int placement)
{
    const char* pname = placement == RC_PLACEMENT_CAPTURE_POINT ? "capture_point" : "paper";
    int any = 0;
    for (int k = 0; k < s->count; ++k) any |= is_terrain(&s->cases[k]) && s->cases[k].placement == placement;
    if (!any) return;
    fprintf(f, "\nthe game's world (family terrain), placement %s: R = recovered, F = fell, ? = still reacting\n", pname);
    static const char* families[] = {"slope_5", "slope_10", "slope_15", "slope_20", "stair_up", "stair_down", "kerb_up",
                                     "kerb_down", "wall_behind", "wall_side", "crate", "heightfield", "platform",
                                     "two_characters"};
    fprintf(f, "  %-15s %4s %4s %4s %5s %8s %9s %10s  %s\n", "family", "n", "rec", "fell", "slide", "speed", "depth_cm",
            "landings", "notes");
    for (int fi = 0; fi < (int)(sizeof families / sizeof families[0]); ++fi) {
        int n = 0, rec = 0, fell = 0, slide = 0, land[4] = {0, 0, 0, 0}, passed = 0, touched = 0, b_ok = 0;
        float speed = 0.0f, depth = -1.0f, pen = 0.0f, drift = 0.0f, gap = 0.0f;
        char cells[64] = {0};
        int nc = 0;
        for (int k = 0; k < s->count; ++k) {
            const rc_scn_case* c = &s->cases[k];
            if (!is_terrain(c) || c->placement != placement || strcmp(c->name, families[fi])) continue;
            const rc_scn_result* r = &res[k];
            n++, rec += r->recovered, fell += r->fell, slide += r->recovered && r->foot_slide_m > 0.02f;
            if (nc < 63) cells[nc++] = cell(r);
            for (int i = 0; i < r->landing_count; ++i) land[r->landings[i]]++;
            passed += r->passed_through, touched += r->shape_touched;
            b_ok += r->other_recovered || r->other_fell;
            speed = fmaxf(speed, r->max_body_speed), depth = fmaxf(depth, r->max_shape_depth_m);
            pen = fmaxf(pen, r->max_interpenetration_m), drift = fmaxf(drift, r->platform_drift_m);
            if (fabsf(r->feet_ground_gap_m) > fabsf(gap)) gap = r->feet_ground_gap_m;
        }
        if (!n) continue;
        char lands[32] = "-";
        if (land[0] + land[1] + land[2] + land[3])
            snprintf(lands, sizeof lands, "%d/%d/%d/%d", land[RC_SCN_LAND_UP], land[RC_SCN_LAND_SAME], land[RC_SCN_LAND_DOWN],
                     land[RC_SCN_LAND_EDGE]);
        fprintf(f, "  %-15s %4d %4d %4d %5d %8.2f %9.1f %10s  %s", families[fi], n, rec, fell, slide, (double)speed,
                depth > -1.0f ? (double)(100.0f * depth) : 0.0, lands, cells);
        if (!strncmp(families[fi], "wall", 4)) fprintf(f, "; passed through: %d", passed);
        if (!strcmp(families[fi], "crate")) fprintf(f, "; touched in %d of %d", touched, n);
        if (!strcmp(families[fi], "platform")) fprintf(f, "; largest drift on the platform %.2f m", (double)drift);
        if (!strcmp(families[fi], "two_characters"))
            fprintf(f, "; the other recovered or fell in %d of %d; interpenetration after 0.1 s %.1f cm", b_ok, n, (double)(100.0f * pen));
        fprintf(f, "; feet-ground gap at the end %.1f cm\n", (double)(100.0f * gap));
    }
    fprintf(f, "  (slide: recovered with a planted foot sliding > 2 cm; speed: the fastest body, m/s; depth: the deepest\n"
               "   body point in a box shape; landings: steps planted up/same level/down/on an edge)\n");
    /* the slopes as angle x direction (0 = pushed uphill, 180 = downhill) */
    fprintf(f, "\n  slopes, chest 30 N*s, placement %s (columns: push direction from uphill, deg)\n  %8s", pname, "angle");
    for (int d = 0; d < N_DIR; ++d) fprintf(f, "%5d", 45 * d);
    fprintf(f, "\n");
    for (int a = 5; a <= 20; a += 5) {
        int shown = 0;
        for (int d = 0; d < N_DIR; ++d)
            for (int k = 0; k < s->count; ++k) {
                const rc_scn_case* c = &s->cases[k];
                if (c->terrain != RC_SCN_TERRAIN_SLOPE || c->placement != placement || (int)c->terrain_angle_deg != a ||
                    (int)c->pushes[0].dir_deg != 45 * d)
                    continue;
                if (!shown) fprintf(f, "  %8d", a), shown = 1;
                fprintf(f, "%4c%d", cell(&res[k]), res[k].steps > 9 ? 9 : (int)res[k].steps);
            }
        if (shown) fprintf(f, "\n");
    }
    /* steps: each case */
    fprintf(f, "\n  stairs and kerbs (edge: where the step is; dist: feet to the first edge; dir: the push)\n");
    for (int k = 0; k < s->count; ++k) {
        const rc_scn_case* c = &s->cases[k];
        if (c->terrain != RC_SCN_TERRAIN_STEP || c->placement != placement) continue;
        fprintf(f, "  %-10s edge %3.0f dist %.2f dir %3.0f: %c, %d steps, landings", c->name, (double)c->terrain_dir_deg,
                (double)c->terrain_dist_m, (double)c->pushes[0].dir_deg, cell(&res[k]), (int)res[k].steps);
        for (int i = 0; i < res[k].landing_count; ++i) fprintf(f, " %s", rc_scn_landing_name(res[k].landings[i]));
        fprintf(f, "%s\n", res[k].landing_count ? "" : " -");
    }
    fprintf(f, "\n  walls, crate, platform, two characters\n");
    for (int k = 0; k < s->count; ++k) {
        const rc_scn_case* c = &s->cases[k];
        if (c->placement != placement || (c->terrain != RC_SCN_TERRAIN_WALL && c->terrain != RC_SCN_TERRAIN_CRATE &&
                                          c->terrain != RC_SCN_TERRAIN_PLATFORM && c->terrain != RC_SCN_TERRAIN_TWO))
            continue;
        const rc_scn_result* r = &res[k];
        fprintf(f, "  %-15s at %3.0f, push %3.0f deg %3.0f N*s: %c, %d steps, fastest body %.2f m/s", c->name,
                (double)c->terrain_dir_deg, (double)c->pushes[0].dir_deg, (double)c->impulse_ns, cell(r), (int)r->steps,
                (double)r->max_body_speed);
        if (c->terrain == RC_SCN_TERRAIN_WALL)
            fprintf(f, ", deepest in the wall %.1f cm, passed through: %s", (double)(100.0f * r->max_shape_depth_m),
                    r->passed_through ? "yes" : "no");
        if (c->terrain == RC_SCN_TERRAIN_CRATE)
            fprintf(f, ", crate touched: %s, deepest in it %.1f cm", r->shape_touched ? "yes" : "no", (double)(100.0f * r->max_shape_depth_m));
        if (c->terrain == RC_SCN_TERRAIN_PLATFORM) fprintf(f, ", drift on the platform %.2f m", (double)r->platform_drift_m);
        if (c->terrain == RC_SCN_TERRAIN_TWO)
            fprintf(f, ", the other %s, interpenetration after 0.1 s %.1f cm",
                    r->other_fell ? "fell" : r->other_recovered ? (r->other_reacted ? "recovered" : "stood") : "still reacting",
                    (double)(100.0f * r->max_interpenetration_m));
        fprintf(f, "\n");
    }
}

typedef struct trace_ctx {
    FILE* f;
    float ext[3 * RC_BODY_COUNT];
    int header;
    struct trace_ctx* other; /* two characters: the second one's trace (user_data 1) */
} trace_ctx;

static void trace_frame(void* user, double t, rc_character_id c, const rc_character_state* st)
{
    trace_ctx* tc = user;
    uint32_t ud = 0;
    rc_character_get_user_data(c, &ud);
    if (ud == 1) {
        if (!tc->other) return;
        tc = tc->other;
    }
    rc_transform tr[RC_BODY_COUNT];
    int32_t n;
    if (!tc->header) {
        rc_character_get_body_sizes(c, tc->ext, RC_BODY_COUNT, &n);
        fprintf(tc->f, "t,phase,step_phase,leg,steps,com_x,com_y,com_z,target_x,target_z,tilt,heading");
        for (int i = 0; i < RC_BODY_COUNT; ++i)
            fprintf(tc->f, ",%s_px,%s_py,%s_pz,%s_qx,%s_qy,%s_qz,%s_qw,%s_hx,%s_hy,%s_hz", rc_body_name(i), rc_body_name(i),
                    rc_body_name(i), rc_body_name(i), rc_body_name(i), rc_body_name(i), rc_body_name(i), rc_body_name(i),
                    rc_body_name(i), rc_body_name(i));
        fprintf(tc->f, ",root_px,root_py,root_pz,root_qx,root_qy,root_qz,root_qw");
        for (int j = 0; j < RC_JOINT_COUNT; ++j)
            fprintf(tc->f, ",%s_qx,%s_qy,%s_qz,%s_qw", rc_joint_name(j), rc_joint_name(j), rc_joint_name(j), rc_joint_name(j));
        fprintf(tc->f, ",legs_touching,ground_contacts,vx,vz,head_fx,head_fz,absorbing,sway_x,sway_z\n");
        tc->header = 1;
    }
    rc_character_get_body_transforms(c, tr, RC_BODY_COUNT, &n);
    fprintf(tc->f, "%.4f,%d,%d,%d,%d,%.4f,%.4f,%.4f,%.4f,%.4f,%.4f,%.4f", t, (int)st->phase, (int)st->step_phase,
            (int)st->stepping_leg, (int)st->step_count, (double)st->com[0], (double)st->com[1], (double)st->com[2],
            (double)st->foot_target[0], (double)st->foot_target[2], (double)st->tilt, (double)st->heading);
    for (int i = 0; i < RC_BODY_COUNT; ++i)
        fprintf(tc->f, ",%.4f,%.4f,%.4f,%.5f,%.5f,%.5f,%.5f,%.4f,%.4f,%.4f", (double)tr[i].position[0],
                (double)tr[i].position[1], (double)tr[i].position[2], (double)tr[i].rotation[0], (double)tr[i].rotation[1],
                (double)tr[i].rotation[2], (double)tr[i].rotation[3], (double)tc->ext[3 * i], (double)tc->ext[3 * i + 1],
                (double)tc->ext[3 * i + 2]);
    rc_pose pose;
    rc_character_get_pose(c, &pose);
    rc_character_state_ext stx;
    stx.struct_size = (uint32_t)sizeof stx;
    rc_character_get_state_ext(c, &stx);
    fprintf(tc->f, ",%.5f,%.5f,%.5f,%.6f,%.6f,%.6f,%.6f", (double)pose.root_position[0], (double)pose.root_position[1],
            (double)pose.root_position[2], (double)pose.root_rotation[0], (double)pose.root_rotation[1],
            (double)pose.root_rotation[2], (double)pose.root_rotation[3]);
    for (int j = 0; j < RC_JOINT_COUNT; ++j)
        fprintf(tc->f, ",%.6f,%.6f,%.6f,%.6f", (double)pose.joint_rotations[j][0], (double)pose.joint_rotations[j][1],
                (double)pose.joint_rotations[j][2], (double)pose.joint_rotations[j][3]);
    fprintf(tc->f, ",%d,%u,%.4f,%.4f,%.2f,%.2f,%d,%.4f,%.4f\n", (int)st->legs_touching, (unsigned)st->ground_contacts,
            (double)st->com_velocity[0], (double)st->com_velocity[2], (double)st->assist.head_force[0],
            (double)st->assist.head_force[2], (int)stx.absorbing, (double)stx.sway_offset[0], (double)stx.sway_offset[2]);
}

static rc_scn_motion parse_motion(const char* motion)
{
    return !strcmp(motion, "walk") ? RC_SCN_WALK : !strcmp(motion, "run") ? RC_SCN_RUN
                                                 : !strncmp(motion, "clip:", 5) ? RC_SCN_CLIP
                                                                                 : RC_SCN_STAND;
}

/* --param NAME=VALUE: a controller parameter for every character of the run */
static int parse_param(rc_scn_env* env, const char* spec)
{
    const char* eq = strchr(spec, '=');
    rc_params probe = rc_default_params();
    char name[32];
    size_t len = eq ? (size_t)(eq - spec) : 0;
    if (!eq || len == 0 || len >= sizeof name || env->param_count >= RC_SCN_MAX_PARAMS) {
        fprintf(stderr, "rc_eval: --param wants NAME=VALUE (at most %d)\n", RC_SCN_MAX_PARAMS);
        return 0;
    }
    memcpy(name, spec, len);
    name[len] = '\0';
    if (!rc_scn_set_param(&probe, name, (float)atof(eq + 1))) {
        fprintf(stderr, "rc_eval: --param: no parameter '%s' (names as in rc_params)\n", name);
        return 0;
    }
    memcpy(env->param_names[env->param_count], name, len + 1);
    env->param_values[env->param_count++] = (float)atof(eq + 1);
    return 1;
}

static int run_trace(int argc, char** argv, int i, rc_scn_env* env)
{
    /* --trace MOTION PART DIR IMPULSE [ONSET] --out FILE [options], or
     * --trace MOTION --random SEED | --random-small SEED | --activate CLIP_S */
    if (i + 1 >= argc) return 2;
    const char* motion = argv[i + 1];
    rc_scn_motion m = parse_motion(motion);
    const char* out = "trace.csv";
    int placement = RC_PLACEMENT_PAPER, onset = m == RC_SCN_STAND ? RC_ONSET_NONE : RC_ONSET_MID_STANCE;
    float height = 0.0f, mass = 0.0f;
    double onset_clip = -1.0;
    int random = -1, small = 0, activate = 0, get_up = 0;
    const char* map = NULL;
    const char* terrain_spec = NULL;
    int k = i + 2;
    const char* part = "chest";
    float dir = 0.0f, imp = 0.0f;
    if (k + 2 < argc && argv[k][0] != '-') part = argv[k], dir = (float)atof(argv[k + 1]), imp = (float)atof(argv[k + 2]), k += 3;
    for (; k < argc; ++k) {
        if (!strcmp(argv[k], "--out") && k + 1 < argc) out = argv[++k];
        else if (!strcmp(argv[k], "--placement") && k + 1 < argc)
            placement = !strcmp(argv[++k], "capture_point") ? RC_PLACEMENT_CAPTURE_POINT : RC_PLACEMENT_PAPER;
        else if (!strcmp(argv[k], "--shared") && k + 1 < argc) env->shared_dir = argv[++k];
        else if (!strcmp(argv[k], "--height") && k + 1 < argc) height = (float)atof(argv[++k]);
        else if (!strcmp(argv[k], "--mass") && k + 1 < argc) mass = (float)atof(argv[++k]);
        else if (!strcmp(argv[k], "--onset-clip") && k + 1 < argc) onset_clip = atof(argv[++k]);
        else if (!strcmp(argv[k], "--random") && k + 1 < argc) random = atoi(argv[++k]);
        else if (!strcmp(argv[k], "--random-small") && k + 1 < argc) random = atoi(argv[++k]), small = 1;
        else if (!strcmp(argv[k], "--activate") && k + 1 < argc) activate = 1, onset_clip = atof(argv[++k]);
        else if (!strcmp(argv[k], "--map") && k + 1 < argc) map = argv[++k];
        else if (!strcmp(argv[k], "--terrain") && k + 1 < argc) terrain_spec = argv[++k];
        else if (!strcmp(argv[k], "--get-up")) get_up = RC_SCN_GET_UP_BUILT_IN;
        else if (!strcmp(argv[k], "--param") && k + 1 < argc) {
            if (!parse_param(env, argv[++k])) return 2;
        } else onset = atoi(argv[k]);
    }
    rc_scn_case sc;
    double dur = 0.0;
    if (m != RC_SCN_STAND) {
        rc_motion_id clip;
        if (rc_scn_load_clip(env, m, m == RC_SCN_CLIP ? motion + 5 : "", map, height > 0 ? height : 1.75f, &clip) == RC_OK) {
            double lhs, cycle;
            rc_scn_gait_cycle(clip, &lhs, &cycle, &dur);
            rc_motion_destroy(clip);
        }
    }
    if (!strcmp(motion, "successive")) sc = rc_scn_successive(placement);
    else if (!strcmp(motion, "sustained")) sc = rc_scn_sustained(placement);
    else if (random >= 0) sc = rc_scn_random(m, (uint32_t)random, small, placement, dur);
    else if (activate) sc = rc_scn_activation(m, onset_clip, placement);
    else sc = rc_scn_make(m, part, dir, imp, onset, placement);
    if (onset_clip >= 0.0) sc.onset_clip_s = onset_clip;
    sc.height = height, sc.mass = mass;
    sc.get_up = get_up;
    if (m == RC_SCN_CLIP) snprintf(sc.clip, sizeof sc.clip, "%s", motion + 5);
    if (map) snprintf(sc.map, sizeof sc.map, "%s", map);
    trace_ctx tc = {0}, tb = {0};
    char side_path[1100];
    if (terrain_spec) {
        if (m != RC_SCN_STAND || !parse_terrain(terrain_spec, &sc)) {
            fprintf(stderr, "rc_eval: --terrain '%s': unknown, or not with MOTION stand\n", terrain_spec);
            return 2;
        }
        /* the terrain beside the trace, for the pictures; two characters: the second one's trace too */
        snprintf(side_path, sizeof side_path, "%s.terrain", out);
        FILE* tf = fopen(side_path, "w");
        if (!tf || rc_scn_write_terrain(&sc, tf) != RC_OK) {
            if (tf) fclose(tf);
            return 1;
        }
        fclose(tf);
        if (sc.terrain == RC_SCN_TERRAIN_TWO) {
            snprintf(side_path, sizeof side_path, "%s.other.csv", out);
            if (!(tb.f = fopen(side_path, "w"))) return 1;
            tc.other = &tb;
        }
    }
    tc.f = fopen(out, "w");
    if (!tc.f) return 1;
    rc_scn_result r;
    int32_t e = rc_scn_run(env, &sc, &r, trace_frame, &tc);
    fclose(tc.f);
    if (tb.f) fclose(tb.f);
    rc_scn_write_json(stdout, &sc, &r, 1);
    printf("\n");
    return e == RC_OK ? 0 : 1;
}

static void usage(FILE* f)
{
    fprintf(f,
            "usage: rc_eval [options]                   run a suite, write the report\n"
            "       rc_eval --trace MOTION [PART DIR_DEG IMPULSE [ONSET]] [trace options]   one case, frame by frame\n"
            "\n"
            "suite options:\n"
            "  --suite NAME         default (core + wild), core (the reaction-controller matrix), wild (sweeps,\n"
            "                       random sequences, activations), world (the game's world: family terrain),\n"
            "                       quick (a small core), stand (the stand matrix), balance (the stand matrix and\n"
            "                       a walk pushed at the chest with 20 N*s, 8 directions x 3 gait phases:\n"
            "                       family walk20; for --param torque_only=1 and scripts/helper_sweep.py),\n"
            "                       getup (the stand matrix at 100-200 N*s; each fall at rest gets up with the\n"
            "                       built-in motion, family getup, and with a recorded clip, family getup_clip),\n"
            "                       hits (the walk hit at the chest, a shoulder or the head with 5-20 N*s, 8\n"
            "                       directions x 4 gait moments: family hits)\n"
            "  --family LIST        only these families, comma-separated: matrix, sweep, random, random_small,\n"
            "                       activation (the sequences 'successive' and 'sustained' belong to matrix),\n"
            "                       terrain (slopes, stairs, kerbs, walls, a crate, bumps, a moving platform,\n"
            "                       two characters; selected with any suite)\n"
            "  --placement P        paper, capture_point or both (default both)\n"
            "  --randoms N          random sequences per motion and family (default 200)\n"
            "  --sweep-onsets N     gait-phase sweep onsets per cycle (default 16)\n"
            "  --sweep-impulse I    the sweep's push (N*s; default: walk 30, run 20)\n"
            "  --activations N      bare activations per clip (default 200)\n"
            "  --clip FILE.bvh      the wild families on this clip (any BVH) instead of the CMU walk and run\n"
            "  --map FILE           a skeleton map for --clip: lines 'slot = joint' (slot: a body name, or\n"
            "                       left_hand, right_hand, left_toe, right_toe, neck; '#' comments)\n"
            "  --getup-bvh DIR      getup: write the clips (getup_clip_face_up.bvh, getup_clip_face_down.bvh) there\n"
            "  --height M --mass KG another body (default 1.75 m, 70 kg)\n");
    fprintf(f,
            "  --substep S          the world's substep (s); --iterations N: the solver's iterations\n"
            "  --lod K              the pushed character's level of detail (rc_character_set_lod, 2..8)\n"
            "  --sor W --erp E --cfm C --contact-erp E --contact-cfm C   the solver's SOR and the world's\n"
            "                       (global, contact) ERP and CFM (rc_world_def; > 0, default its defaults)\n"
            "  --seed N             the solver's constraint-order seed (rc_world_def.seed; default 1)\n"
            "  --jobs N             worker processes (default 1)\n"
            "  --json FILE          the report (no wall times, so a re-run that changes no verdict writes the same)\n"
            "  --timings FILE       wall time per case (cpu_us_per_step) as JSON\n"
            "  --txt FILE           the text tables (default: standard output)\n"
            "  --shared DIR         where mocap/cmu/ lives (default: the repository's data/)\n"
            "  --quiet              no progress line\n"
            "  --param NAME=VALUE   a controller parameter on every character (rc_params' names, e.g.\n"
            "                       torque_only=1, head_force_max=60; up to 8)\n"
            "\n"
            "trace options: --out FILE.csv, --placement P, --height M, --mass KG, --param NAME=VALUE, --get-up (a fall gets up\n"
            "  with the built-in motion once at rest), --onset-clip S (clip time at\n"
            "  the onset), --random SEED / --random-small SEED (a random sequence), --activate CLIP_S (a bare\n"
            "  activation), --map FILE. MOTION: stand, walk, run, successive, sustained, clip:FILE.bvh\n"
            "  --terrain SPEC (MOTION stand): the case on terrain, SPEC one of slope:ANGLE[:UPHILL_DIR],\n"
            "  stair_up, stair_down, kerb_up, kerb_down [:DIST[:EDGE_DIR]] (feet to the first edge, m; where the\n"
            "  edge is), wall[:DIR[:DIST]] (default 180 = behind, 0.3 m), crate[:DIST], heightfield[:SEED],\n"
            "  platform[:SPEED] (moving left), two[:DIR] (a second character 0.8 m away); directions in degrees\n"
            "  in the heading frame (0 = ahead, 90 = left). Also writes FILE.csv.terrain (the shapes and the\n"
            "  ground's profile along z at x = 0) and, for two, FILE.csv.other.csv (the second character).\n"
            "  e.g. rc_eval --trace stand chest 0 30 --terrain stair_up:0.3 --out t.csv\n");
}

static double now_s(void)
{
    struct timespec ts;
    clock_gettime(CLOCK_MONOTONIC, &ts);
    return (double)ts.tv_sec + 1e-9 * (double)ts.tv_nsec;
}

static void progress(const options* o, int done, int total, double t0, int final)
{
    if (o->quiet) return;
#ifdef RC_EVAL_FORK
    if (!isatty(2) && !final) return;
#endif
    double el = now_s() - t0, rate = el > 0 ? done / el : 0.0;
    double left = rate > 0 ? (total - done) / rate : 0.0;
    fprintf(stderr, "\rrc_eval: %d/%d cases (%.0f%%), %.1f cases/s, %dm%02ds left   %s", done, total,
            total ? 100.0 * done / total : 100.0, rate, (int)left / 60, (int)left % 60, final ? "\n" : "");
    fflush(stderr);
}

static int cmp_float(const void* a, const void* b)
{
    float x = *(const float*)a, y = *(const float*)b;
    return x < y ? -1 : x > y;
}

/* The q-quantile (nearest rank) of n values, sorted in place; -1 for none. */
static float quantile(float* v, int n, float q)
{
    if (n <= 0) return -1.0f;
    qsort(v, (size_t)n, sizeof *v, cmp_float);
    int i = (int)ceilf(q * (float)n) - 1;
    return v[i < 0 ? 0 : i >= n ? n - 1 : i];
}

/* Issue 15's measures of the helpers, over the core matrix's cases that reacted: each external
 * helper's peak against body weight and impulse against the pushes', the net momentum the
 * helpers added, the pins against the friction the feet could give, and the step timing. */
/* A case of the core matrix (no named sequence) at this placement. */
static int matrix_case(const suite* s, int k, int placement)
{
    return is_core(&s->cases[k]) && !s->cases[k].name[0] && s->cases[k].placement == placement;
}

/* ... that reacted and ran (it has a body weight). */
static int reacted_case(const suite* s, const rc_scn_result* res, int k, int placement)
{
    return matrix_case(s, k, placement) && res[k].reacted && res[k].body_weight_n > 0.0f;
}

static void write_helper_tables(FILE* f, const suite* s, const rc_scn_result* res, int placement)
{
    int n = 0;
    for (int k = 0; k < s->count; ++k) n += reacted_case(s, res, k, placement);
    if (!n) return;
    /* room for every case: the impulse ratios also take recovered cases a moving clip's gait absorbed */
    float* v = malloc((size_t)s->count * sizeof *v);
    if (!v) return;
    const char* pname = placement == RC_PLACEMENT_CAPTURE_POINT ? "capture_point" : "paper";
    int torque_only = 0;
    for (int k = 0; k < s->count; ++k) torque_only |= res[k].torque_only;
    fprintf(f, "\nhelpers, placement %s%s: the core matrix's %d cases that reacted (recovered ones for the impulse "
               "ratios); p50 / p90 / max\n",
            pname, torque_only ? " (torque_only: no force from outside the body; the peaks are the virtual forces the joints make)" : "",
            n);
    static const char* names[4] = {"head-upright", "foot guide", "foot pin", "root yaw"};
    for (int h = 0; h < 4; ++h) {
        int m = 0, over = 0;
        for (int k = 0; k < s->count; ++k)
            if (reacted_case(s, res, k, placement)) {
                float x = h < 3 ? res[k].assist_peak[h] / res[k].body_weight_n : res[k].assist_peak[h];
                v[m++] = x;
                over += h < 3 && x > 0.10f;
            }
        float p50 = quantile(v, m, 0.5f), p90 = quantile(v, m, 0.9f), mx = quantile(v, m, 1.0f);
        m = 0;
        for (int k = 0; k < s->count; ++k)
            if (matrix_case(s, k, placement) && res[k].recovered && res[k].push_impulse_ns > 0.0f)
                v[m++] = res[k].assist_impulse[h] / res[k].push_impulse_ns;
        float i50 = quantile(v, m, 0.5f), i90 = quantile(v, m, 0.9f), imx = quantile(v, m, 1.0f);
        if (h < 3)
            fprintf(f, "  %-13s peak / body weight %6.3f %6.3f %6.3f (over 0.10 in %d); impulse / push %6.3f %6.3f %6.3f\n",
                    names[h], (double)p50, (double)p90, (double)mx, over, (double)i50, (double)i90, (double)imx);
        else
            fprintf(f, "  %-13s peak (N*m)         %6.1f %6.1f %6.1f;                 impulse / push (m) %6.3f %6.3f %6.3f\n",
                    names[h], (double)p50, (double)p90, (double)mx, (double)i50, (double)i90, (double)imx);
    }
    int m = 0;
    for (int k = 0; k < s->count; ++k)
        if (matrix_case(s, k, placement) && res[k].reacted && res[k].push_impulse_ns > 0.0f) {
            const float* hm = res[k].helper_momentum;
            v[m++] = sqrtf(hm[0] * hm[0] + hm[1] * hm[1] + hm[2] * hm[2]) / res[k].push_impulse_ns;
        }
    fprintf(f, "  net momentum the external helpers added / push %6.3f %6.3f %6.3f\n", (double)quantile(v, m, 0.5f),
            (double)quantile(v, m, 0.9f), (double)quantile(v, m, 1.0f));
    m = 0;
    int over1 = 0, pinned = 0;
    for (int k = 0; k < s->count; ++k)
        if (matrix_case(s, k, placement) && res[k].reacted && res[k].assist_peak[2] > 0.0f) {
            v[m++] = res[k].pin_friction_ratio;
            over1 += res[k].pin_friction_ratio > 1.0f;
            pinned++;
        }
    fprintf(f, "  foot pin / (mu x the foot's measured normal force) %6.3f %6.3f %6.3f (over 1 in %d of %d cases with a pin)\n",
            (double)quantile(v, m, 0.5f), (double)quantile(v, m, 0.9f), (double)quantile(v, m, 1.0f), over1, pinned);
    for (int t = 0; t < 2; ++t) {
        m = 0;
        int in = 0;
        for (int k = 0; k < s->count; ++k) {
            if (!matrix_case(s, k, placement)) continue;
            float x = t ? res[k].first_plant_s : res[k].first_lift_s;
            if (x < 0.0f || res[k].first_lift_s < 0.0f) continue;
            v[m++] = x;
            in += t ? x >= 0.3f : (x >= 0.15f && x <= 0.35f);
        }
        if (!m) continue;
        float q10 = quantile(v, m, 0.1f), q50 = quantile(v, m, 0.5f), q90 = quantile(v, m, 0.9f);
        fprintf(f, "  first %-5s after the push (s), %d stepping cases: p10 %.3f p50 %.3f p90 %.3f; %s %d (%.0f%%)\n",
                t ? "plant" : "lift", m, (double)q10, (double)q50, (double)q90, t ? "at least 0.3 s:" : "in [0.15, 0.35] s:", in,
                100.0 * in / m);
    }
    free(v);
}

/* The balance suite's walk (family walk20): directions x gait phases. */
static void write_walk20_table(FILE* f, const suite* s, const rc_scn_result* res, int placement)
{
    int n = 0, rec = 0;
    for (int k = 0; k < s->count; ++k)
        if (!strcmp(s->cases[k].family, "walk20") && s->cases[k].placement == placement) n++, rec += res[k].recovered;
    if (!n) return;
    fprintf(f, "\nwalk, chest, 20 N*s (family walk20), placement %s: %d of %d recovered\n%8s", placement ? "capture_point" : "paper",
            rec, n, "dir\\onset");
    for (int o = RC_ONSET_LEFT_STRIKE; o <= RC_ONSET_RIGHT_STRIKE; ++o) fprintf(f, "%19s", rc_scn_onset_name(o));
    fprintf(f, "\n");
    for (int d = 0; d < N_DIR; ++d) {
        fprintf(f, "%8d", 45 * d);
        for (int o = RC_ONSET_LEFT_STRIKE; o <= RC_ONSET_RIGHT_STRIKE; ++o) {
            int found = -1;
            for (int k = 0; k < s->count; ++k)
                if (!strcmp(s->cases[k].family, "walk20") && s->cases[k].placement == placement && s->cases[k].onset == o &&
                    (int)s->cases[k].pushes[0].dir_deg == 45 * d)
                    found = k;
            if (found < 0) fprintf(f, "%19s", ".");
            else fprintf(f, "%18c%d", cell(&res[found]), res[found].steps > 9 ? 9 : (int)res[found].steps);
        }
        fprintf(f, "\n");
    }
}

/* One line per family, motion and placement: the counts a reader looks for first. */

/* Getting up (issue 16, --suite getup): every case of the stand matrix at 100-200 N*s, and when
 * it falls and comes to rest it is asked to get up: with the built-in motion (family getup) and
 * with a clip (family getup_clip). The clips are the built-in get-up recorded from one fall onto
 * the back and one onto the front, written as BVH on the CMU skeleton with their frame time a
 * tenth longer (an edit: slower), loaded back and retargeted, as an engine would supply them. */
static void build_getup(suite* s, int placement)
{
    for (int g = RC_SCN_GET_UP_BUILT_IN; g <= RC_SCN_GET_UP_CLIP; ++g)
        for (int p = 0; p < N_PARTS; ++p)
            for (int d = 0; d < N_DIR; ++d)
                for (int i = N_IMP - 3; i < N_IMP; ++i) {
                    rc_scn_case c = rc_scn_make(RC_SCN_STAND, k_parts[p], 45.0f * (float)d, k_impulses[i], RC_ONSET_NONE, placement);
                    c.get_up = g;
                    snprintf(c.family, sizeof c.family, "%s", g == RC_SCN_GET_UP_CLIP ? "getup_clip" : "getup");
                    add(s, c);
                }
}

typedef struct getup_record {
    rc_pose* poses;
    int32_t count, cap, done;
} getup_record;

static void record_getup(void* user, double t, rc_character_id c, const rc_character_state* st)
{
    (void)t;
    getup_record* r = user;
    if (r->done) return;
    if (st->phase == RC_PHASE_GETTING_UP) {
        if (r->count == r->cap) {
            r->cap = r->cap ? 2 * r->cap : 256;
            rc_pose* n = realloc(r->poses, (size_t)r->cap * sizeof *n);
            if (!n) exit(2);
            r->poses = n;
        }
        rc_character_get_pose(c, &r->poses[r->count++]);
    } else if (r->count > 0) {
        r->done = 1;
    }
}

/* One get-up clip: the built-in get-up of the first of the cases that comes to rest lying as
 * wanted, through BVH and back (slowed by a tenth). 0 if none did. bvh_out (Nullable): the
 * edited BVH's path. */
static int make_getup_clip(rc_scn_env* env, int placement, float height, int32_t want, int side, const char* bvh_out)
{
    static const struct { const char* part; float dir; float imp; } tries[] = {
        {"chest", 0, 200}, {"chest", 180, 200}, {"chest", 45, 200}, {"chest", 315, 200}, {"belly", 180, 200},
        {"head", 0, 200}, {"pelvis", 0, 200}, {"chest", 135, 200}, {"head", 180, 150}, {"belly", 0, 150}};
    for (size_t k = 0; k < sizeof tries / sizeof tries[0]; ++k) {
        rc_scn_case c = rc_scn_make(RC_SCN_STAND, tries[k].part, tries[k].dir, tries[k].imp, RC_ONSET_NONE, placement);
        c.get_up = RC_SCN_GET_UP_BUILT_IN;
        c.height = height;
        getup_record rec = {NULL, 0, 0, 0};
        rc_scn_result res;
        rc_scn_env plain = *env;
        if (rc_scn_run(&plain, &c, &res, record_getup, &rec) != RC_OK || !res.getup_stood || res.getup_lying != want || rec.count < 2) {
            free(rec.poses);
            continue;
        }
        rc_motion_id skel, m, back;
        int ok = rc_scn_load_clip(env, RC_SCN_WALK, NULL, NULL, height, &skel) == RC_OK;
        ok = ok && rc_motion_create_recording(skel, env->frame_dt, &m) == RC_OK;
        for (int32_t i = 0; ok && i < rec.count; ++i) ok = rc_motion_append_pose(m, &rec.poses[i]) == RC_OK;
        free(rec.poses);
        int32_t len = 0;
        ok = ok && rc_motion_save_bvh_memory(m, 1.0f, NULL, 0, &len) == RC_OK;
        char* text = ok ? malloc((size_t)len + 64) : NULL;
        ok = ok && text && rc_motion_save_bvh_memory(m, 1.0f, text, len + 1, &len) == RC_OK;
        char* ft = ok ? strstr(text, "Frame Time:") : NULL;
        ok = ok && ft;
        if (ok) { /* the edit: a tenth slower */
            char* eol = strchr(ft, '\n');
            char line[64];
            int n = snprintf(line, sizeof line, "Frame Time: %.6f", (double)(env->frame_dt * 1.1f));
            memmove(ft + n, eol, strlen(eol) + 1);
            memcpy(ft, line, (size_t)n);
            if (bvh_out) {
                FILE* f = fopen(bvh_out, "w");
                if (f) fputs(text, f), fclose(f);
            }
        }
        ok = ok && rc_motion_load_bvh_memory(text, (int32_t)strlen(text), NULL, &back) == RC_OK;
        free(text);
        int32_t n = 0;
        float frame_time = 0.0f;
        ok = ok && rc_motion_set_target(back, height, NULL) == RC_OK && rc_motion_get_poses(back, NULL, NULL, 0, &n) == RC_OK &&
             rc_motion_get_frame_time(back, &frame_time) == RC_OK;
        rc_pose* poses = ok ? calloc((size_t)n, sizeof *poses) : NULL;
        ok = ok && poses && rc_motion_get_poses(back, poses, NULL, n, &n) == RC_OK;
        if (!ok) {
            fprintf(stderr, "rc_eval: the get-up clip: %s\n", rc_last_error());
            free(poses);
            return 0;
        }
        rc_motion_destroy(back);
        rc_motion_destroy(m);
        rc_motion_destroy(skel);
        env->get_up_poses[side] = poses;
        env->get_up_count[side] = n;
        env->get_up_frame_time[side] = frame_time;
        fprintf(stderr, "rc_eval: get-up clip for lying %s: %d frames (stand %s %.0f %.0f)\n", side ? "face down" : "face up", (int)n,
                tries[k].part, (double)tries[k].dir, (double)tries[k].imp);
        return 1;
    }
    return 0;
}

/* A get-up counts when it stood (KINEMATIC) within 4 s of coming to rest, upright within 5 deg. */
static int getup_ok(const rc_scn_result* r) { return r->getup_stood && r->getup_time_s <= 4.0f && r->getup_tilt_deg <= 5.0f; }

static void write_getup_tables(FILE* f, const suite* s, const rc_scn_result* res, int placement)
{
    const char* pname = placement == RC_PLACEMENT_CAPTURE_POINT ? "capture_point" : "paper";
    static const char* fams[2] = {"getup", "getup_clip"};
    static const char* lying[4] = {"-", "face up", "face down", "side"};
    for (int fi = 0; fi < 2; ++fi) {
        int any = 0;
        for (int k = 0; k < s->count && !any; ++k) any = s->cases[k].placement == placement && !strcmp(s->cases[k].family, fams[fi]);
        if (!any) continue;
        fprintf(f, "\nget up (%s), stand matrix at 100-200 N*s, placement %s: of the falls that came to rest, stood\n"
                   "(KINEMATIC) within 4 s of rest and upright within 5 deg at the hand-back\n",
                fi ? "a recorded clip, slowed by a tenth" : "built-in motion", pname);
        fprintf(f, "%8s %6s %6s %6s %6s %9s %9s %9s %11s %9s\n", "from", "falls", "stood", "<=4 s", "again", "t p50 s", "t max s",
                "tilt max", "force p50", "moved p50");
        float* tv = malloc(sizeof(float) * (size_t)(s->count + 1));
        float* fv = malloc(sizeof(float) * (size_t)(s->count + 1));
        float* mv = malloc(sizeof(float) * (size_t)(s->count + 1));
        int tot[4] = {0};
        for (int d = 0; d <= N_DIR; ++d) {
            int falls = 0, stood = 0, ok = 0, again = 0, nt = 0, nf = 0, nm = 0;
            float tmax = 0.0f, tilt = 0.0f;
            for (int k = 0; k < s->count; ++k) {
                const rc_scn_case* c = &s->cases[k];
                const rc_scn_result* r = &res[k];
                if (c->placement != placement || strcmp(c->family, fams[fi]) || !r->getup_tried) continue;
                if (d < N_DIR && (int)c->pushes[0].dir_deg != 45 * d) continue;
                falls++, stood += r->getup_stood, ok += getup_ok(r), again += r->getup_fell_again;
                if (r->getup_stood) tv[nt++] = r->getup_time_s, tmax = fmaxf(tmax, r->getup_time_s), tilt = fmaxf(tilt, r->getup_tilt_deg),
                                    mv[nm++] = r->getup_moved_m;
                fv[nf++] = r->getup_force_bw;
            }
            if (d == N_DIR) fprintf(f, "%8s", "all"), tot[0] = falls, tot[1] = ok;
            else fprintf(f, "%8d", 45 * d);
            fprintf(f, " %6d %6d %6d %6d %9.2f %9.2f %9.1f %11.2f %9.2f\n", falls, stood, ok, again, (double)quantile(tv, nt, 0.5f),
                    (double)tmax, (double)tilt, (double)quantile(fv, nf, 0.5f), (double)quantile(mv, nm, 0.5f));
        }
        fprintf(f, "  by how it lay:");
        for (int l = 1; l < 4; ++l) {
            int n = 0, ok = 0;
            for (int k = 0; k < s->count; ++k) {
                const rc_scn_case* c = &s->cases[k];
                if (c->placement != placement || strcmp(c->family, fams[fi]) || !res[k].getup_tried || res[k].getup_lying != l) continue;
                n++, ok += getup_ok(&res[k]);
            }
            fprintf(f, "  %s %d of %d", lying[l], ok, n);
        }
        fprintf(f, "\n  stood within 4 s, upright: %d of %d falls (%.1f%%; target 95%%)\n", tot[1], tot[0],
                tot[0] ? 100.0 * tot[1] / tot[0] : 0.0);
        free(tv), free(fv), free(mv);
    }
}

/* Upper-body hits (issue 16, --suite hits): a walk (35_01) hit at the chest, a shoulder or the
 * head with 5, 10 and 20 N*s from 8 directions at 4 moments of its gait cycle (family hits). The
 * walk must go on: no reaction of the whole body (the phase stays KINEMATIC), no fall, the shown
 * root within 5 cm of the clip's. */
static const char* k_hit_parts[] = {"chest", "left_shoulder", "right_shoulder", "head"};
static const float k_hit_impulses[] = {5, 10, 20};

static void build_hits(suite* s, const options* o, const rc_scn_env* env, int placement)
{
    rc_motion_id clip;
    if (rc_scn_load_clip(env, RC_SCN_WALK, "", NULL, o->height > 0 ? o->height : 1.75f, &clip) != RC_OK) {
        fprintf(stderr, "rc_eval: cannot load the walk: %s\n", rc_last_error());
        exit(2);
    }
    double lhs, cycle, dur;
    rc_scn_gait_cycle(clip, &lhs, &cycle, &dur);
    rc_motion_destroy(clip);
    for (int p = 0; p < 4; ++p)
        for (int i = 0; i < 3; ++i)
            for (int d = 0; d < N_DIR; ++d)
                for (int k = 0; k < 4; ++k) {
                    rc_scn_case c = rc_scn_make(RC_SCN_WALK, k_hit_parts[p], 45.0f * (float)d, k_hit_impulses[i], RC_ONSET_NONE, placement);
                    snprintf(c.family, sizeof c.family, "hits");
                    c.onset_clip_s = fmod(lhs + cycle * (double)k / 4.0, dur);
                    add(s, c);
                }
}

/* The walk went on: never REACTING (no RC_EVENT_REACT), no fall, and the shown root within 5 cm of
 * the clip's. */
static int hit_walk_on(const rc_scn_result* r) { return !r->reacted && !r->fell && r->root_dev_m <= 0.05f; }

static void write_hit_tables(FILE* f, const suite* s, const rc_scn_result* res, int placement)
{
    const char* pname = placement == RC_PLACEMENT_CAPTURE_POINT ? "capture_point" : "paper";
    int any = 0;
    for (int k = 0; k < s->count && !any; ++k) any = s->cases[k].placement == placement && !strcmp(s->cases[k].family, "hits");
    if (!any) return;
    fprintf(f, "\nupper-body hits on the walk (35_01), 8 directions x 4 moments of the gait, placement %s: the walk goes on\n"
               "(no whole-body reaction, no fall, the shown root within 5 cm of the clip's); root and upper-body joints'\n"
               "largest distance from the clip's\n", pname);
    fprintf(f, "%16s %6s %6s %8s %7s %6s %11s %11s %12s %12s\n", "part", "N*s", "cases", "walk on", "reacted", "fell", "root p50 cm",
            "root max cm", "upper p50 deg", "upper max deg");
    float* rv = malloc(sizeof(float) * (size_t)(s->count + 1));
    float* uv = malloc(sizeof(float) * (size_t)(s->count + 1));
    int tot = 0, ok = 0;
    for (int p = 0; p < 4; ++p)
        for (int i = 0; i < 3; ++i) {
            int n = 0, on = 0, reacted = 0, fell = 0;
            float rmax = 0.0f, umax = 0.0f;
            for (int k = 0; k < s->count; ++k) {
                const rc_scn_case* c = &s->cases[k];
                const rc_scn_result* r = &res[k];
                if (c->placement != placement || strcmp(c->family, "hits") || strcmp(c->pushes[0].part, k_hit_parts[p]) ||
                    c->impulse_ns != k_hit_impulses[i])
                    continue;
                rv[n] = r->root_dev_m * 100.0f, uv[n] = r->upper_dev_deg;
                rmax = fmaxf(rmax, rv[n]), umax = fmaxf(umax, uv[n]);
                n++, on += hit_walk_on(r), reacted += r->reacted, fell += r->fell;
            }
            if (!n) continue;
            tot += n, ok += on;
            fprintf(f, "%16s %6.0f %6d %8d %7d %6d %11.1f %11.1f %12.1f %12.1f\n", k_hit_parts[p], (double)k_hit_impulses[i], n, on,
                    reacted, fell, (double)quantile(rv, n, 0.5f), (double)rmax, (double)quantile(uv, n, 0.5f), (double)umax);
        }
    fprintf(f, "  the walk went on in %d of %d (target: all)\n", ok, tot);
    free(rv), free(uv);
}

static void summary(FILE* f, const suite* s, const rc_scn_result* res)
{
    const char* fams[] = {"matrix", "sweep", "random_small", "random", "activation", "terrain", "walk20"};
    for (int pl = 0; pl < 2; ++pl)
        for (int fi = 0; fi < 7; ++fi)
            for (int m = 0; m <= RC_SCN_CLIP; ++m) {
                int n = 0, rec = 0, fell = 0, slide = 0, contact = 0;
                for (int k = 0; k < s->count; ++k) {
                    const rc_scn_case* c = &s->cases[k];
                    const char* fam = c->family[0] ? c->family : "matrix";
                    if (c->placement != pl || c->motion != (rc_scn_motion)m || strcmp(fam, fams[fi])) continue;
                    n++, rec += res[k].recovered, fell += res[k].fell;
                    slide += res[k].recovered && res[k].foot_slide_m > 0.02f;
                    contact += res[k].recovered && res[k].leg_contact_frames > 0;
                }
                if (!n) continue;
                fprintf(f, "  %-13s %-6s %-13s %4d of %4d recovered, %4d fell; recovered with slide > 2 cm: %d, leg contact: %d\n",
                        fams[fi], rc_scn_motion_name((rc_scn_motion)m), pl ? "capture_point" : "paper", rec, n, fell, slide,
                        contact);
            }
}

int main(int argc, char** argv)
{
    options o;
    memset(&o, 0, sizeof o);
    o.suite = "default";
    o.placement = "both";
    o.jobs = 1;
    o.randoms = 200;
    o.sweep_onsets = 16;
    o.activations = 200;
    rc_scn_env env = {RC_SHARED_DIR_DEFAULT, 1.0f / 60.0f, 6.0f, 0.0f, 0, 0, 0.0f, 0.0f, 0.0f, 0.0f, 0.0f, 0, {{0}}, {0}, 0, {NULL, NULL}, {0, 0}, {0.0f, 0.0f}};
    for (int i = 1; i < argc; ++i)
        if (!strcmp(argv[i], "--shared") && i + 1 < argc) env.shared_dir = argv[i + 1];
    for (int i = 1; i < argc; ++i)
        if (!strcmp(argv[i], "--trace")) return run_trace(argc, argv, i, &env);
    for (int i = 1; i < argc; ++i) {
        const char* a = argv[i];
        int more = i + 1 < argc;
        if (!strcmp(a, "--help") || !strcmp(a, "-h")) {
            usage(stdout);
            return 0;
        } else if (!strcmp(a, "--suite") && more) o.suite = argv[++i];
        else if (!strcmp(a, "--family") && more) o.families = argv[++i];
        else if (!strcmp(a, "--json") && more) o.json_path = argv[++i];
        else if (!strcmp(a, "--txt") && more) o.txt_path = argv[++i];
        else if (!strcmp(a, "--timings") && more) o.timings_path = argv[++i];
        else if (!strcmp(a, "--shared") && more) env.shared_dir = argv[++i];
        else if (!strcmp(a, "--placement") && more) o.placement = argv[++i];
        else if (!strcmp(a, "--jobs") && more) o.jobs = atoi(argv[++i]);
        else if (!strcmp(a, "--height") && more) o.height = (float)atof(argv[++i]);
        else if (!strcmp(a, "--mass") && more) o.mass = (float)atof(argv[++i]);
        else if (!strcmp(a, "--substep") && more) env.substep = (float)atof(argv[++i]);
        else if (!strcmp(a, "--iterations") && more) env.solver_iterations = atoi(argv[++i]);
        else if (!strcmp(a, "--lod") && more) env.lod = atoi(argv[++i]);
        else if (!strcmp(a, "--sor") && more) env.solver_sor = (float)atof(argv[++i]);
        else if (!strcmp(a, "--erp") && more) env.erp = (float)atof(argv[++i]);
        else if (!strcmp(a, "--cfm") && more) env.cfm = (float)atof(argv[++i]);
        else if (!strcmp(a, "--contact-erp") && more) env.contact_erp = (float)atof(argv[++i]);
        else if (!strcmp(a, "--contact-cfm") && more) env.contact_cfm = (float)atof(argv[++i]);
        else if (!strcmp(a, "--seed") && more) env.seed = (uint32_t)strtoul(argv[++i], NULL, 10);
        else if (!strcmp(a, "--randoms") && more) o.randoms = atoi(argv[++i]);
        else if (!strcmp(a, "--sweep-onsets") && more) o.sweep_onsets = atoi(argv[++i]);
        else if (!strcmp(a, "--sweep-impulse") && more) o.sweep_impulse = (float)atof(argv[++i]);
        else if (!strcmp(a, "--activations") && more) o.activations = atoi(argv[++i]);
        else if (!strcmp(a, "--clip") && more) o.clip = argv[++i];
        else if (!strcmp(a, "--map") && more) o.map = argv[++i];
        else if (!strcmp(a, "--getup-bvh") && more) o.getup_bvh_dir = argv[++i];
        else if (!strcmp(a, "--quiet")) o.quiet = 1;
        else if (!strcmp(a, "--param") && more) {
            if (!parse_param(&env, argv[++i])) return 2;
        }
        else {
            fprintf(stderr, "rc_eval: unknown option '%s'\n", a);
            usage(stderr);
            return 2;
        }
    }
    if (!(o.sweep_impulse >= 0.0f && o.sweep_impulse <= 1000.0f)) {
        fprintf(stderr, "rc_eval: --sweep-impulse must be in [0, 1000] N*s\n");
        return 2;
    }
    int getup = !strcmp(o.suite, "getup"), hits = !strcmp(o.suite, "hits");
    int core = strcmp(o.suite, "wild") != 0 && strcmp(o.suite, "world") != 0 && !getup && !hits;
    int wild = !strcmp(o.suite, "default") || !strcmp(o.suite, "wild");
    int world = !strcmp(o.suite, "world") || (o.families && family_wanted(&o, "terrain"));
    if (strcmp(o.suite, "default") && strcmp(o.suite, "core") && strcmp(o.suite, "wild") && strcmp(o.suite, "quick") &&
        strcmp(o.suite, "stand") && strcmp(o.suite, "world") && strcmp(o.suite, "balance") && strcmp(o.suite, "getup") &&
        strcmp(o.suite, "hits")) {
        fprintf(stderr, "rc_eval: unknown suite '%s'\n", o.suite);
        return 2;
    }
    suite all = {0}, s = {0};
    for (int pl = 0; pl < 2; ++pl) {
        if (!strcmp(o.placement, pl ? "paper" : "capture_point")) continue;
        if (core) build_core(&all, !strcmp(o.suite, "default") ? "core" : o.suite, pl);
        if (wild) build_wild(&all, &o, &env, pl);
        if (world) build_terrain_suite(&all, pl);
        if (getup) build_getup(&all, pl);
        if (hits) build_hits(&all, &o, &env, pl);
    }
    for (int k = 0; k < all.count; ++k) {
        all.cases[k].height = o.height, all.cases[k].mass = o.mass;
        if (family_wanted(&o, all.cases[k].family)) add(&s, all.cases[k]);
    }
    free(all.cases);
    /* the get-up clips, made before the cases that use them (both placements use the paper's) */
    for (int k = 0; k < s.count; ++k) {
        if (s.cases[k].get_up != RC_SCN_GET_UP_CLIP) continue;
        float h = o.height > 0 ? o.height : 1.75f;
        char up[1024], down[1024];
        snprintf(up, sizeof up, "%s/getup_clip_face_up.bvh", o.getup_bvh_dir ? o.getup_bvh_dir : ".");
        snprintf(down, sizeof down, "%s/getup_clip_face_down.bvh", o.getup_bvh_dir ? o.getup_bvh_dir : ".");
        if (!make_getup_clip(&env, RC_PLACEMENT_PAPER, h, RC_LYING_FACE_UP, 0, o.getup_bvh_dir ? up : NULL) ||
            !make_getup_clip(&env, RC_PLACEMENT_PAPER, h, RC_LYING_FACE_DOWN, 1, o.getup_bvh_dir ? down : NULL)) {
            fprintf(stderr, "rc_eval: no fall came to rest lying as the get-up clips need\n");
            return 1;
        }
        break;
    }
    size_t bytes = (size_t)s.count * sizeof(rc_scn_result);
    rc_scn_result* res = NULL;
    int errors = 0, jobs = o.jobs < 1 ? 1 : o.jobs;
    double t0 = now_s();
#ifdef RC_EVAL_FORK
    /* cases are independent: worker processes fill a shared results array, and a counter each */
    if (jobs > 1) {
        res = mmap(NULL, bytes + 64 * sizeof(int), PROT_READ | PROT_WRITE, MAP_SHARED | MAP_ANONYMOUS, -1, 0);
        if (res == MAP_FAILED) res = NULL;
    }
    if (res) {
        if (jobs > 64) jobs = 64;
        volatile int* done = (volatile int*)(void*)((char*)res + bytes);
        for (int j = 0; j < jobs; ++j) {
            pid_t pid = fork();
            if (pid == 0) {
                for (int k = j; k < s.count; k += jobs) {
                    rc_scn_run(&env, &s.cases[k], &res[k], NULL, NULL);
                    done[j] += 1;
                }
                _exit(0);
            }
        }
        int alive = jobs;
        while (alive > 0) {
            while (waitpid(-1, NULL, WNOHANG) > 0) alive--;
            int sum = 0;
            for (int j = 0; j < jobs; ++j) sum += done[j];
            progress(&o, sum, s.count, t0, 0);
            if (alive > 0) usleep(500000);
        }
        for (int k = 0; k < s.count; ++k)
            if (res[k].error) ++errors, fprintf(stderr, "\ncase %d: %s\n", k, rc_result_string(res[k].error));
    } else
#endif
    {
        jobs = 1;
        res = calloc((size_t)s.count > 0 ? (size_t)s.count : 1, sizeof *res);
        for (int k = 0; k < s.count; ++k) {
            if (rc_scn_run(&env, &s.cases[k], &res[k], NULL, NULL) != RC_OK) {
                ++errors;
                fprintf(stderr, "\ncase %d: %s: %s\n", k, rc_result_string(res[k].error), rc_last_error());
            }
            progress(&o, k + 1, s.count, t0, 0);
        }
    }
    progress(&o, s.count, s.count, t0, 1);
    double wall = now_s() - t0;

    FILE* jf = o.json_path ? fopen(o.json_path, "w") : NULL;
    if (o.json_path && !jf) {
        fprintf(stderr, "rc_eval: cannot write %s\n", o.json_path);
        return 1;
    }
    if (jf) {
        fprintf(jf, "{\"version\": 2, \"library\": \"%s\", \"cases\": [\n", rc_version_string());
        for (int k = 0; k < s.count; ++k) {
            fprintf(jf, "  ");
            rc_scn_write_json(jf, &s.cases[k], &res[k], 0);
            fprintf(jf, "%s\n", k + 1 < s.count ? "," : "");
        }
        fprintf(jf, "]}\n");
        fclose(jf);
    }
    if (o.timings_path) {
        FILE* tf = fopen(o.timings_path, "w");
        if (tf) {
            fprintf(tf, "{\"library\": \"%s\", \"jobs\": %d, \"wall_s\": %.1f, \"cpu_us_per_step\": [", rc_build_info(), jobs, wall);
            for (int k = 0; k < s.count; ++k) fprintf(tf, "%s%.2f", k ? ", " : "", (double)res[k].cpu_us_per_step);
            fprintf(tf, "]}\n");
            fclose(tf);
        }
    }
    FILE* tf = o.txt_path ? fopen(o.txt_path, "w") : stdout;
    if (!tf) tf = stdout;
    fprintf(tf, "react_c push matrix (react_c %s)\n", rc_version_string());
    for (int pl = 0; pl < 2; ++pl) {
        write_core_tables(tf, &s, res, pl);
        write_walk20_table(tf, &s, res, pl);
        write_helper_tables(tf, &s, res, pl);
        write_wild_tables(tf, &s, res, pl);
        write_terrain_tables(tf, &s, res, pl);
        write_getup_tables(tf, &s, res, pl);
        write_hit_tables(tf, &s, res, pl);
    }
    if (tf != stdout) fclose(tf);
    if (!o.quiet) {
        fprintf(stderr, "rc_eval: %d cases in %.0f s (%d job%s)%s\n", s.count, wall, jobs, jobs > 1 ? "s" : "",
                errors ? ", some failed to run" : "");
        summary(stderr, &s, res);
    }
#ifdef RC_EVAL_FORK
    if (jobs > 1) munmap(res, bytes + 64 * sizeof(int));
    else
#endif
        free(res);
    free(s.cases);
    return errors ? 1 : 0;
}
