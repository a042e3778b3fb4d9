/* rc_eval: runs the push scenarios of EVALUATION.md and writes the JSON report and the
 * direction x impulse tables. One command regenerates docs/eval/ (scripts/eval.sh also draws
 * the push matrix picture from the JSON).
 *
 *   rc_eval [--suite default|quick|stand] [--placement paper|capture_point|both]
 *           [--json FILE] [--txt FILE] [--shared DIR] [--jobs N] [--height M] [--mass KG]
 *           [--substep S] [--iterations N]   (the world's substep and solver iterations)
 *   rc_eval --trace MOTION PART DIR_DEG IMPULSE [ONSET] --out FILE.csv [--placement P] [--height M --mass KG]
 *           MOTION: stand, walk, run, successive, sustained, or clip:PATH.bvh (any BVH)
 *           one case, every frame's body transforms, COM and foot target as CSV (for the
 *           filmstrips of scripts/render_trace.py)
 *
 * Adding cases: append to build_suite() below (rc_scn_make / rc_scn_successive / ...). */
#define _DEFAULT_SOURCE
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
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

typedef struct suite {
    rc_scn_case* cases;
    int count, cap;
} suite;

static void add(suite* s, rc_scn_case c)
{
    if (s->count == s->cap) {
        s->cap = s->cap ? 2 * s->cap : 256;
        s->cases = realloc(s->cases, (size_t)s->cap * sizeof *s->cases);
        if (!s->cases) exit(2);
    }
    s->cases[s->count++] = c;
}

static void build_suite(suite* s, const char* which, int placement)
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

static char cell(const rc_scn_result* r)
{
    if (r->error) return 'E';
    if (r->fell) return 'F';
    if (r->recovered) return 'R';
    return '?'; /* neither: still reacting when the time ran out */
}

static void write_tables(FILE* f, const suite* s, const rc_scn_result* res, int placement)
{
    const char* pname = placement == RC_PLACEMENT_CAPTURE_POINT ? "capture_point" : "paper";
    for (int p = 0; p < N_PARTS; ++p) {
        int any = 0;
        for (int k = 0; k < s->count; ++k)
            any |= s->cases[k].motion == RC_SCN_STAND && !s->cases[k].name[0] && s->cases[k].placement == placement &&
                   strcmp(s->cases[k].pushes[0].part, k_parts[p]) == 0;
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
                    if (c->motion == RC_SCN_STAND && !c->name[0] && c->placement == placement &&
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
            if (s->cases[k].motion == (rc_scn_motion)m && !s->cases[k].name[0] && s->cases[k].placement == placement)
                n++, rec += res[k].recovered;
        if (!n) continue;
        fprintf(f, "\n%s, chest, placement %s: %d of %d recovered\n", rc_scn_motion_name((rc_scn_motion)m), pname, rec, n);
        for (int k = 0; k < s->count; ++k) {
            const rc_scn_case* c = &s->cases[k];
            if (c->motion != (rc_scn_motion)m || c->name[0] || c->placement != placement) continue;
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
        fprintf(tc->f, ",legs_touching,ground_contacts,vx,vz,head_fx,head_fz\n");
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
    fprintf(tc->f, ",%d,%u,%.4f,%.4f,%.2f,%.2f\n", (int)st->legs_touching, (unsigned)st->ground_contacts,
            (double)st->com_velocity[0], (double)st->com_velocity[2], (double)st->assist.head_force[0],
            (double)st->assist.head_force[2]);
}

static int run_trace(int argc, char** argv, int i, rc_scn_env* env)
{
    /* --trace MOTION PART DIR IMPULSE [ONSET] --out FILE [--placement P] */
    if (i + 4 >= argc) return 2;
    const char* motion = argv[i + 1];
    rc_scn_motion m = !strcmp(motion, "walk")        ? RC_SCN_WALK
                      : !strcmp(motion, "run")       ? RC_SCN_RUN
                      : !strncmp(motion, "clip:", 5) ? RC_SCN_CLIP
                                                     : RC_SCN_STAND;
    const char* part = argv[i + 2];
    float dir = (float)atof(argv[i + 3]), imp = (float)atof(argv[i + 4]);
    int onset = m == RC_SCN_STAND ? RC_ONSET_NONE : RC_ONSET_MID_STANCE;
    const char* out = "trace.csv";
    int placement = RC_PLACEMENT_PAPER;
    float height = 0.0f, mass = 0.0f;
    for (int k = i + 5; k < argc; ++k) {
        if (!strcmp(argv[k], "--out") && k + 1 < argc) out = argv[++k];
        else if (!strcmp(argv[k], "--placement") && k + 1 < argc)
            placement = !strcmp(argv[++k], "capture_point") ? RC_PLACEMENT_CAPTURE_POINT : RC_PLACEMENT_PAPER;
        else if (!strcmp(argv[k], "--shared") && k + 1 < argc) env->shared_dir = argv[++k];
        else if (!strcmp(argv[k], "--height") && k + 1 < argc) height = (float)atof(argv[++k]);
        else if (!strcmp(argv[k], "--mass") && k + 1 < argc) mass = (float)atof(argv[++k]);
        else onset = atoi(argv[k]);
    }
    rc_scn_case sc;
    if (!strcmp(motion, "successive")) sc = rc_scn_successive(placement);
    else if (!strcmp(motion, "sustained")) sc = rc_scn_sustained(placement);
    else sc = rc_scn_make(m, part, dir, imp, onset, placement);
    sc.height = height, sc.mass = mass;
    if (m == RC_SCN_CLIP) snprintf(sc.clip, sizeof sc.clip, "%s", motion + 5);
    trace_ctx tc = {0};
    tc.f = fopen(out, "w");
    if (!tc.f) return 1;
    rc_scn_result r;
    int32_t e = rc_scn_run(env, &sc, &r, trace_frame, &tc);
    fclose(tc.f);
    rc_scn_write_json(stdout, &sc, &r);
    printf("\n");
    return e == RC_OK ? 0 : 1;
}

int main(int argc, char** argv)
{
    const char* which = "default";
    const char* json_path = NULL;
    const char* txt_path = NULL;
    const char* placement = "both";
    int jobs = 1;
    float height = 0.0f, mass = 0.0f; /* 0: the defaults (1.75 m, 70 kg) */
    rc_scn_env env = {RC_SHARED_DIR_DEFAULT, 1.0f / 60.0f, 6.0f, 0.0f, 0};
    for (int i = 1; i < argc; ++i)
        if (!strcmp(argv[i], "--shared") && i + 1 < argc) env.shared_dir = argv[i + 1];
    for (int i = 1; i < argc; ++i)
        if (!strcmp(argv[i], "--trace")) return run_trace(argc, argv, i, &env);
    for (int i = 1; i < argc; ++i) {
        if (!strcmp(argv[i], "--suite") && i + 1 < argc) which = argv[++i];
        else if (!strcmp(argv[i], "--json") && i + 1 < argc) json_path = argv[++i];
        else if (!strcmp(argv[i], "--txt") && i + 1 < argc) txt_path = argv[++i];
        else if (!strcmp(argv[i], "--shared") && i + 1 < argc) env.shared_dir = argv[++i];
        else if (!strcmp(argv[i], "--placement") && i + 1 < argc) placement = argv[++i];
        else if (!strcmp(argv[i], "--jobs") && i + 1 < argc) jobs = atoi(argv[++i]);
        else if (!strcmp(argv[i], "--height") && i + 1 < argc) height = (float)atof(argv[++i]);
        else if (!strcmp(argv[i], "--substep") && i + 1 < argc) env.substep = (float)atof(argv[++i]);
        else if (!strcmp(argv[i], "--iterations") && i + 1 < argc) env.solver_iterations = atoi(argv[++i]);
        else if (!strcmp(argv[i], "--mass") && i + 1 < argc) mass = (float)atof(argv[++i]);
        else {
            fprintf(stderr, "usage: rc_eval [--suite default|quick|stand] [--placement paper|capture_point|both] "
                            "[--json FILE] [--txt FILE] [--shared DIR] [--jobs N] [--height M] [--mass KG] "
                            "[--substep S] [--iterations N]\n");
            return 2;
        }
    }
    suite s = {0};
    if (strcmp(placement, "capture_point") != 0) build_suite(&s, which, RC_PLACEMENT_PAPER);
    if (strcmp(placement, "paper") != 0) build_suite(&s, which, RC_PLACEMENT_CAPTURE_POINT);
    for (int k = 0; k < s.count; ++k) s.cases[k].height = height, s.cases[k].mass = mass;
    size_t bytes = (size_t)s.count * sizeof(rc_scn_result);
    rc_scn_result* res = NULL;
    int errors = 0;
#ifdef RC_EVAL_FORK
    /* cases are independent: worker processes fill a shared results array */
    if (jobs > 1) {
        res = mmap(NULL, bytes, PROT_READ | PROT_WRITE, MAP_SHARED | MAP_ANONYMOUS, -1, 0);
        if (res == MAP_FAILED) res = NULL;
    }
    if (res) {
        for (int j = 0; j < jobs; ++j) {
            pid_t pid = fork();
            if (pid == 0) {
                for (int k = j; k < s.count; k += jobs) rc_scn_run(&env, &s.cases[k], &res[k], NULL, NULL);
                _exit(0);
            }
        }
        while (wait(NULL) > 0) {
        }
        for (int k = 0; k < s.count; ++k)
            if (res[k].error) ++errors, fprintf(stderr, "case %d: %s\n", k, rc_result_string(res[k].error));
    } else
#endif
    {
        jobs = 1;
        res = calloc((size_t)s.count, sizeof *res);
        for (int k = 0; k < s.count; ++k) {
            if (rc_scn_run(&env, &s.cases[k], &res[k], NULL, NULL) != RC_OK) {
                ++errors;
                fprintf(stderr, "case %d: %s: %s\n", k, rc_result_string(res[k].error), rc_last_error());
            }
            if ((k + 1) % 50 == 0) fprintf(stderr, "rc_eval: %d/%d cases\n", k + 1, s.count);
        }
    }
    FILE* jf = json_path ? fopen(json_path, "w") : NULL;
    if (json_path && !jf) {
        fprintf(stderr, "cannot write %s\n", json_path);
        return 1;
    }
    if (jf) {
        fprintf(jf, "{\"version\": 1, \"library\": \"%s\", \"cases\": [\n", rc_build_info());
        for (int k = 0; k < s.count; ++k) {
            fprintf(jf, "  ");
            rc_scn_write_json(jf, &s.cases[k], &res[k]);
            fprintf(jf, "%s\n", k + 1 < s.count ? "," : "");
        }
        /* summary per motion and placement */
        fprintf(jf, "], \"summary\": {");
        int first = 1;
        for (int pl = 0; pl < 2; ++pl)
            for (int m = 0; m < 3; ++m) {
                int n = 0, rec = 0, fell = 0, cross = 0;
                float slide = 0, head = 0;
                for (int k = 0; k < s.count; ++k) {
                    if (s.cases[k].placement != pl || s.cases[k].motion != (rc_scn_motion)m) continue;
                    n++, rec += res[k].recovered, fell += res[k].fell, cross += res[k].leg_cross;
                    if (res[k].foot_slide_m > slide) slide = res[k].foot_slide_m;
                    float hf = res[k].assist_peak[0] / res[k].body_weight_n;
                    if (hf > head) head = hf;
                }
                if (!n) continue;
                fprintf(jf, "%s\"%s/%s\": {\"cases\": %d, \"recovered\": %d, \"fell\": %d, \"leg_cross\": %d, "
                            "\"max_foot_slide_m\": %.4f, \"max_head_force_fraction_of_weight\": %.4f}",
                        first ? "" : ", ", rc_scn_motion_name((rc_scn_motion)m), pl ? "capture_point" : "paper", n, rec,
                        fell, cross, (double)slide, (double)head);
                first = 0;
            }
        fprintf(jf, "}}\n");
        fclose(jf);
    }
    FILE* tf = txt_path ? fopen(txt_path, "w") : stdout;
    if (!tf) tf = stdout;
    fprintf(tf, "react_c push matrix (%s)\n", rc_build_info());
    if (strcmp(placement, "capture_point") != 0) write_tables(tf, &s, res, RC_PLACEMENT_PAPER);
    if (strcmp(placement, "paper") != 0) write_tables(tf, &s, res, RC_PLACEMENT_CAPTURE_POINT);
    if (tf != stdout) {
        fclose(tf);
        write_tables(stdout, &s, res, RC_PLACEMENT_PAPER);
    }
#ifdef RC_EVAL_FORK
    if (jobs > 1) munmap(res, bytes);
    else
#endif
        free(res);
    free(s.cases);
    return errors ? 1 : 0;
}
