/* rc_eval: runs the push scenarios of EVALUATION.md and writes the JSON report and the text
 * tables. One command regenerates docs/eval/ (scripts/eval.sh also draws the pictures and checks
 * the targets). `rc_eval --help` lists every option.
 *
 * Suites: "core" is the reaction-controller matrix (stand: 6 parts x 8 directions x 9 impulses;
 * walk and run at 3 gait phases; the successive and sustained sequences); "wild" is what a game
 * does (gait-phase sweeps over a whole cycle, random push sequences, bare activations at many
 * clip times); "default" is both. Adding cases: append to build_core() / build_wild(). */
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
    int jobs;
    int randoms;          /* random sequences per motion and family */
    int sweep_onsets;     /* onsets per gait cycle */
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
    int stand_only = strcmp(which, "stand") == 0;
    /* stand: the whole push matrix (quick: two parts, fewer impulses) */
    for (int p = 0; p < N_PARTS; ++p) {
        if (quick && p != 1 && p != 2) continue;
        for (int d = 0; d < N_DIR; ++d)
            for (int i = 0; i < N_IMP; ++i) {
                if (quick && !(i == 1 || i == 3 || i == 4 || i == 8)) continue;
                add(s, rc_scn_make(RC_SCN_STAND, k_parts[p], 45.0f * (float)d, k_impulses[i], RC_ONSET_NONE, placement));
            }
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
            rc_scn_case c = rc_scn_make(m, "chest", 45.0f * (float)d, impulse, RC_ONSET_NONE, placement);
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
        if (!s->cases[k].name[0] || s->cases[k].placement != placement) continue;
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

typedef struct trace_ctx {
    FILE* f;
    float ext[3 * RC_BODY_COUNT];
    int header;
} trace_ctx;

static void trace_frame(void* user, double t, rc_character_id c, const rc_character_state* st)
{
    trace_ctx* tc = user;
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
    fprintf(tc->f, ",%.5f,%.5f,%.5f,%.6f,%.6f,%.6f,%.6f", (double)pose.root_position[0], (double)pose.root_position[1],
            (double)pose.root_position[2], (double)pose.root_rotation[0], (double)pose.root_rotation[1],
            (double)pose.root_rotation[2], (double)pose.root_rotation[3]);
    for (int j = 0; j < RC_JOINT_COUNT; ++j)
        fprintf(tc->f, ",%.6f,%.6f,%.6f,%.6f", (double)pose.joint_rotations[j][0], (double)pose.joint_rotations[j][1],
                (double)pose.joint_rotations[j][2], (double)pose.joint_rotations[j][3]);
    fprintf(tc->f, ",%d,%u,%.4f,%.4f,%.2f,%.2f,%d,%.4f,%.4f\n", (int)st->legs_touching, (unsigned)st->ground_contacts,
            (double)st->com_velocity[0], (double)st->com_velocity[2], (double)st->assist.head_force[0],
            (double)st->assist.head_force[2], (int)st->absorbing, (double)st->sway_offset[0], (double)st->sway_offset[2]);
}

static rc_scn_motion parse_motion(const char* motion)
{
    return !strcmp(motion, "walk") ? RC_SCN_WALK : !strcmp(motion, "run") ? RC_SCN_RUN
                                                 : !strncmp(motion, "clip:", 5) ? RC_SCN_CLIP
                                                                                 : RC_SCN_STAND;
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
    int random = -1, small = 0, activate = 0;
    const char* map = NULL;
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
        else onset = atoi(argv[k]);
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
    if (m == RC_SCN_CLIP) snprintf(sc.clip, sizeof sc.clip, "%s", motion + 5);
    if (map) snprintf(sc.map, sizeof sc.map, "%s", map);
    trace_ctx tc = {0};
    tc.f = fopen(out, "w");
    if (!tc.f) return 1;
    rc_scn_result r;
    int32_t e = rc_scn_run(env, &sc, &r, trace_frame, &tc);
    fclose(tc.f);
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
            "                       random sequences, activations), quick (a small core), stand (the stand matrix)\n"
            "  --family LIST        only these families, comma-separated: matrix, sweep, random, random_small,\n"
            "                       activation (the sequences 'successive' and 'sustained' belong to matrix)\n"
            "  --placement P        paper, capture_point or both (default both)\n"
            "  --randoms N          random sequences per motion and family (default 200)\n"
            "  --sweep-onsets N     gait-phase sweep onsets per cycle (default 16)\n"
            "  --activations N      bare activations per clip (default 200)\n"
            "  --clip FILE.bvh      the wild families on this clip (any BVH) instead of the CMU walk and run\n"
            "  --map FILE           a skeleton map for --clip: lines 'slot = joint' (slot: a body name, or\n"
            "                       left_hand, right_hand, left_toe, right_toe, neck; '#' comments)\n"
            "  --height M --mass KG another body (default 1.75 m, 70 kg)\n"
            "  --substep S          the world's substep (s); --iterations N: the solver's iterations\n"
            "  --jobs N             worker processes (default 1)\n"
            "  --json FILE          the report (no wall times, so a re-run that changes no verdict writes the same)\n"
            "  --timings FILE       wall time per case (cpu_us_per_step) as JSON\n"
            "  --txt FILE           the text tables (default: standard output)\n"
            "  --shared DIR         where mocap/cmu/ lives (default: the repository's data/)\n"
            "  --quiet              no progress line\n"
            "\n"
            "trace options: --out FILE.csv, --placement P, --height M, --mass KG, --onset-clip S (clip time at\n"
            "  the onset), --random SEED / --random-small SEED (a random sequence), --activate CLIP_S (a bare\n"
            "  activation), --map FILE. MOTION: stand, walk, run, successive, sustained, clip:FILE.bvh\n");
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

/* One line per family, motion and placement: the counts a reader looks for first. */
static void summary(FILE* f, const suite* s, const rc_scn_result* res)
{
    const char* fams[] = {"matrix", "sweep", "random_small", "random", "activation"};
    for (int pl = 0; pl < 2; ++pl)
        for (int fi = 0; fi < 5; ++fi)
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
    rc_scn_env env = {RC_SHARED_DIR_DEFAULT, 1.0f / 60.0f, 6.0f, 0.0f, 0};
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
        else if (!strcmp(a, "--randoms") && more) o.randoms = atoi(argv[++i]);
        else if (!strcmp(a, "--sweep-onsets") && more) o.sweep_onsets = atoi(argv[++i]);
        else if (!strcmp(a, "--activations") && more) o.activations = atoi(argv[++i]);
        else if (!strcmp(a, "--clip") && more) o.clip = argv[++i];
        else if (!strcmp(a, "--map") && more) o.map = argv[++i];
        else if (!strcmp(a, "--quiet")) o.quiet = 1;
        else {
            fprintf(stderr, "rc_eval: unknown option '%s'\n", a);
            usage(stderr);
            return 2;
        }
    }
    int core = strcmp(o.suite, "wild") != 0;
    int wild = !strcmp(o.suite, "default") || !strcmp(o.suite, "wild");
    if (strcmp(o.suite, "default") && strcmp(o.suite, "core") && strcmp(o.suite, "wild") && strcmp(o.suite, "quick") &&
        strcmp(o.suite, "stand")) {
        fprintf(stderr, "rc_eval: unknown suite '%s'\n", o.suite);
        return 2;
    }
    suite all = {0}, s = {0};
    for (int pl = 0; pl < 2; ++pl) {
        if (!strcmp(o.placement, pl ? "paper" : "capture_point")) continue;
        if (core) build_core(&all, !strcmp(o.suite, "default") ? "core" : o.suite, pl);
        if (wild) build_wild(&all, &o, &env, pl);
    }
    for (int k = 0; k < all.count; ++k) {
        all.cases[k].height = o.height, all.cases[k].mass = o.mass;
        if (family_wanted(&o, all.cases[k].family)) add(&s, all.cases[k]);
    }
    free(all.cases);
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
        write_wild_tables(tf, &s, res, pl);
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
