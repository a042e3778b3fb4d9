/* Crowd benchmark: what many characters in one world cost, per phase and per worker count, in one
 * run (compare rows of one run; absolute times vary between machines and with the load on them).
 *
 *   bench_crowd [--scale S] [--no-threads] [--only SECTION] [--clip BVH] OUT_FILE
 *
 * Prints a plain-text table and writes the same text to OUT_FILE. Sections:
 *  [phases]  (a) CPU time per character per simulated second in each phase, for 1, 10, 100 and
 *            300 characters in one world, and (c) heap allocations per rc_world_step after the
 *            warm-up. A bare ODE ragdoll is not reachable through the C ABI, so the floor is the
 *            library's own phases: KINEMATIC (still, and moving: a new target pose every frame),
 *            REACTING standing (activated, no push, no hand-back), REACTING stepping (pushed
 *            40 N*s every simulated second, staggered over the crowd; a fallen one is reset at
 *            its next push), FALLEN (limp).
 *  [idle]    1000 KINEMATIC characters that nothing touches (idle: they sit out the substeps), still,
 *            moving (the bind pose sliding 1 cm a frame) and, with --clip, playing a clip (every
 *            joint turning every frame, as a crowd's animation does): % of one core at 60 frames
 *            per second and us per character per frame.
 *  [threads] (b) 100 characters REACTING stepping with thread_count 1, 2 and 4 (the built-in
 *            pool) and 2 workers through enqueue_task/finish_task (a small job system of this
 *            file, pthreads): simulated seconds per wall second, the speedup over 1 worker, and
 *            whether the final poses are bit-identical to 1 worker's (the header promises it). A
 *            worker count the library refuses (RC_ERR_UNSUPPORTED) is printed "unsupported".
 *  [memory]  (d) heap bytes in use per character: after creating N characters, after stepping
 *            them KINEMATIC, and after the REACTING stepping run (ODE's step arenas grow with
 *            the bodies in contact and stay at their high-water mark).
 * Heap numbers come from interposing malloc/calloc/realloc/free in this binary (glibc, not under
 * the sanitizers: bench/CMakeLists.txt defines RC_HEAP_COUNT for bench/heap_count.h), like bench/soak.c; without
 * it they print "n/a".
 *
 * Frames are 1/60 s (8 substeps at the default 1/480 s). Characters stand on a 4 m grid, so none
 * touches another (not even lying down). --scale multiplies every simulated duration (default 1;
 * the whole run then takes about 3 minutes of CPU on a 2-core AMD EPYC virtual machine).
 * Exit 0 when every run succeeded (an "unsupported" row is a success), 1 when a step failed or a
 * multi-worker run differed from 1 worker, 2 on bad arguments. */
#if !defined(_WIN32)
#define _GNU_SOURCE /* malloc_usable_size, clock_gettime */
#endif
#include <math.h>
#include <pthread.h>
#include <stdarg.h>
#include <stdint.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <sys/utsname.h>
#include <time.h>
#include <unistd.h>

#include "react_c.h"
#include "react_c_motion.h"

/* ---- heap counting: malloc interposition (glibc), as in bench/soak.c ------------------------- */

/* Counting is switched on only where heap numbers are taken (scene creation, warm-up, the
 * allocation window), so the timed frames do not pay for it. */
#include "heap_count.h"

/* ---- output: stdout and the results file ---------------------------------------------------- */

static FILE* g_out;
static void out(const char* fmt, ...)
{
    va_list a;
    va_start(a, fmt);
    vprintf(fmt, a);
    va_end(a);
    va_start(a, fmt);
    vfprintf(g_out, fmt, a);
    va_end(a);
    fflush(stdout);
}

static double wall_now(void)
{
    struct timespec ts;
    clock_gettime(CLOCK_MONOTONIC, &ts);
    return (double)ts.tv_sec + 1e-9 * (double)ts.tv_nsec;
}
static double cpu_now(void) /* the process: every thread of it */
{
    struct timespec ts;
    clock_gettime(CLOCK_PROCESS_CPUTIME_ID, &ts);
    return (double)ts.tv_sec + 1e-9 * (double)ts.tv_nsec;
}

/* ---- the engine's job system for enqueue_task/finish_task ------------------------------------- */

/* thread_count workers: the thread that steps the world is worker 0 (it runs ranges inside
 * finish_task), the pool's threads are 1..thread_count-1. Each thread has a fixed worker index
 * and runs one range at a time, so ranges that run at the same time never share an index. */
#define JOB_SLOTS 64
typedef struct job {
    rc_task_fn* task;
    void* context;
    int32_t count, range, ranges, next, done, in_use;
} job;

typedef struct job_system {
    pthread_mutex_t mu;
    pthread_cond_t work, finished;
    job jobs[JOB_SLOTS];
    int workers, quit;
    pthread_t threads[64];
    int64_t enqueued, inline_runs, ranges_run, pool_ranges; /* pool_ranges: run by the pool's threads */
} job_system;

static _Thread_local uint32_t t_worker_index; /* 0 on the stepping thread */

typedef struct worker_start {
    job_system* js;
    uint32_t index;
} worker_start;
static worker_start g_starts[64];

static void run_range(job_system* js, job* j, int32_t r) /* called unlocked */
{
    int32_t start = r * j->range, end = start + j->range;
    if (end > j->count) end = j->count;
    j->task(start, end, t_worker_index, j->context);
    (void)js;
}

static void* worker_main(void* arg)
{
    worker_start* ws = (worker_start*)arg;
    job_system* js = ws->js;
    t_worker_index = ws->index;
    pthread_mutex_lock(&js->mu);
    for (;;) {
        job* j = NULL;
        for (int k = 0; k < JOB_SLOTS && !j; ++k)
            if (js->jobs[k].in_use && js->jobs[k].next < js->jobs[k].ranges) j = &js->jobs[k];
        if (!j) {
            if (js->quit) break;
            pthread_cond_wait(&js->work, &js->mu);
            continue;
        }
        int32_t r = j->next++;
        js->ranges_run++, js->pool_ranges++;
        pthread_mutex_unlock(&js->mu);
        run_range(js, j, r);
        pthread_mutex_lock(&js->mu);
        if (++j->done == j->ranges) pthread_cond_broadcast(&js->finished);
    }
    pthread_mutex_unlock(&js->mu);
    return NULL;
}

static void* js_enqueue(rc_task_fn* task, int32_t item_count, int32_t min_range, void* task_context, void* user)
{
    job_system* js = (job_system*)user;
    if (min_range < 1) min_range = 1;
    int32_t ranges = item_count / min_range;
    if (ranges > js->workers) ranges = js->workers;
    if (ranges <= 1) { /* not worth splitting: run it here, now */
        __atomic_add_fetch(&js->inline_runs, 1, __ATOMIC_RELAXED);
        task(0, item_count, t_worker_index, task_context);
        return NULL;
    }
    pthread_mutex_lock(&js->mu);
    job* j = NULL;
    for (int k = 0; k < JOB_SLOTS && !j; ++k)
        if (!js->jobs[k].in_use) j = &js->jobs[k];
    if (!j) {
        pthread_mutex_unlock(&js->mu);
        __atomic_add_fetch(&js->inline_runs, 1, __ATOMIC_RELAXED);
        task(0, item_count, t_worker_index, task_context);
        return NULL;
    }
    j->task = task, j->context = task_context, j->count = item_count;
    j->range = (item_count + ranges - 1) / ranges;
    j->ranges = (item_count + j->range - 1) / j->range;
    j->next = 0, j->done = 0, j->in_use = 1;
    js->enqueued++;
    pthread_cond_broadcast(&js->work);
    pthread_mutex_unlock(&js->mu);
    return j;
}

static void js_finish(void* user_task, void* user)
{
    job_system* js = (job_system*)user;
    job* j = (job*)user_task;
    pthread_mutex_lock(&js->mu);
    while (j->next < j->ranges) { /* help with its ranges instead of waiting idle */
        int32_t r = j->next++;
        js->ranges_run++;
        pthread_mutex_unlock(&js->mu);
        run_range(js, j, r);
        pthread_mutex_lock(&js->mu);
        ++j->done;
    }
    while (j->done < j->ranges) pthread_cond_wait(&js->finished, &js->mu);
    j->in_use = 0;
    pthread_mutex_unlock(&js->mu);
}

static int js_start(job_system* js, int workers)
{
    memset(js, 0, sizeof *js);
    js->workers = workers;
    pthread_mutex_init(&js->mu, NULL);
    pthread_cond_init(&js->work, NULL);
    pthread_cond_init(&js->finished, NULL);
    for (int i = 1; i < workers; ++i) {
        g_starts[i].js = js, g_starts[i].index = (uint32_t)i;
        if (pthread_create(&js->threads[i], NULL, worker_main, &g_starts[i]) != 0) return -1;
    }
    return 0;
}

static void js_stop(job_system* js)
{
    pthread_mutex_lock(&js->mu);
    js->quit = 1;
    pthread_cond_broadcast(&js->work);
    pthread_mutex_unlock(&js->mu);
    for (int i = 1; i < js->workers; ++i) pthread_join(js->threads[i], NULL);
    pthread_cond_destroy(&js->finished);
    pthread_cond_destroy(&js->work);
    pthread_mutex_destroy(&js->mu);
}

/* The job system checked on its own (the library may not call it yet): tasks enqueued together and
 * finished out of order cover each item exactly once, with worker indices in range and never two
 * ranges at once on one index. Returns 0 when it holds. */
typedef struct selftest_task {
    int32_t* hits;
    int32_t bad_index, overlap;
    int32_t* busy; /* per worker index: ranges running on it now */
    int workers;
} selftest_task;

static void selftest_fn(int32_t start, int32_t end, uint32_t worker_index, void* context)
{
    selftest_task* t = (selftest_task*)context;
    if (worker_index >= (uint32_t)t->workers) {
        __atomic_add_fetch(&t->bad_index, 1, __ATOMIC_RELAXED);
        return;
    }
    if (__atomic_fetch_add(&t->busy[worker_index], 1, __ATOMIC_ACQ_REL) != 0) __atomic_add_fetch(&t->overlap, 1, __ATOMIC_RELAXED);
    for (int32_t i = start; i < end; ++i) __atomic_add_fetch(&t->hits[i], 1, __ATOMIC_RELAXED);
    __atomic_sub_fetch(&t->busy[worker_index], 1, __ATOMIC_ACQ_REL);
}

static int js_selftest(job_system* js, char* why, size_t why_size)
{
    static const int32_t counts[3] = {10000, 7, 1000}, min_ranges[3] = {1, 10, 64};
    static int32_t hits[3][10000];
    int32_t busy[64] = {0};
    selftest_task t[3];
    void* handles[3];
    memset(hits, 0, sizeof hits);
    for (int round = 0; round < 200; ++round) {
        for (int k = 0; k < 3; ++k) {
            memset(hits[k], 0, sizeof hits[k]);
            t[k].hits = hits[k], t[k].bad_index = 0, t[k].overlap = 0, t[k].busy = busy, t[k].workers = js->workers;
            handles[k] = js_enqueue(selftest_fn, counts[k], min_ranges[k], &t[k], js);
        }
        for (int k = 2; k >= 0; --k)
            if (handles[k]) js_finish(handles[k], js);
        for (int k = 0; k < 3; ++k) {
            if (t[k].bad_index || t[k].overlap) {
                snprintf(why, why_size, "round %d, task %d: %d ranges with a worker index out of range, %d on a busy index",
                         round, k, (int)t[k].bad_index, (int)t[k].overlap);
                return -1;
            }
            for (int32_t i = 0; i < counts[k]; ++i)
                if (hits[k][i] != 1) {
                    snprintf(why, why_size, "round %d, task %d: item %d ran %d times", round, k, (int)i, (int)hits[k][i]);
                    return -1;
                }
        }
    }
    return 0;
}

/* ---- scenes ----------------------------------------------------------------------------------- */

/* (K_CLIP: the idle section only, with --clip) */
typedef enum { K_STILL, K_MOVING, R_STANDING, R_STEPPING, P_FALLEN, PHASE_COUNT, K_CLIP = PHASE_COUNT } phase_kind;
static const char* k_phase_names[] = {"kinematic_still", "kinematic_moving", "reacting_standing", "reacting_stepping",
                                      "fallen", "kinematic_clip"};

/* --clip: the clip's frames retargeted to the built-in character, once */
static rc_pose* g_clip = NULL;
static int32_t g_clip_count = 0, g_clip_stride = 1; /* frames per 1/60 s frame */

static int32_t load_clip(const char* path)
{
    rc_motion_load_def ld = rc_default_motion_load_def();
    ld.scale = 0.056444f; /* the CMU clips' inches (as rc_eval loads them), and their T-pose frame skipped */
    ld.first_frame = 1;
    rc_motion_id m;
    int32_t r = rc_motion_load_bvh(path, &ld, &m);
    if (r != RC_OK) return r;
    r = rc_motion_set_target(m, 1.75f, NULL);
    int32_t n = 0;
    float ft = 0.0f;
    if (r == RC_OK) r = rc_motion_get_frame_count(m, &n);
    if (r == RC_OK) r = rc_motion_get_frame_time(m, &ft);
    if (r == RC_OK && n < 2) r = RC_ERR_INVALID_ARGUMENT;
    if (r == RC_OK) {
        g_clip = (rc_pose*)calloc((size_t)n, sizeof *g_clip);
        if (!g_clip) r = RC_ERR_OUT_OF_MEMORY;
    }
    if (r == RC_OK) r = rc_motion_get_poses(m, g_clip, NULL, n, &g_clip_count);
    if (r == RC_OK && ft > 0.0f) g_clip_stride = (int32_t)floor(1.0 / 60.0 / ft + 0.5);
    if (g_clip_stride < 1) g_clip_stride = 1;
    rc_motion_destroy(m);
    return r;
}

/* character i's target in frame f of the clip row: the clip looping (its seam jumps back, as a
 * game's clip without root motion does), started at a frame of its own, its first frame's root
 * over the character's grid cell */
static rc_pose clip_pose(int i, int f, const float cell[3])
{
    int32_t k = (int32_t)(((int64_t)f * g_clip_stride + 37 * (int64_t)i) % g_clip_count);
    rc_pose p = g_clip[k];
    p.root_position[0] += cell[0] - g_clip[0].root_position[0];
    p.root_position[2] += cell[2] - g_clip[0].root_position[2];
    return p;
}

#define SPACING 4.0f
#define WARMUP_FRAMES 30        /* 0.5 s: activated characters settle, pushes begin */
#define FALLEN_WARMUP_FRAMES 60 /* 1 s: limp characters have landed */
#define ALLOC_FRAMES 15 /* (c): counted after the timed frames */
static const float k_dt = 1.0f / 60.0f;

typedef struct scene {
    rc_world_id world;
    rc_character_id* cs;
    rc_pose* poses; /* kinematic_moving: each character's target */
    float (*cells)[3]; /* kinematic_clip: each character's grid cell */
    int n, cols, frame;
    phase_kind kind;
    int64_t heap_before_world, heap_world, heap_characters; /* live heap bytes at those points */
    int failures;
    char first_failure[256];
} scene;

static void fail(scene* s, const char* what, int32_t r)
{
    if (s->failures++ == 0)
        snprintf(s->first_failure, sizeof s->first_failure, "%s: %s (%s)", what, rc_result_string(r), rc_last_error());
}

/* 0, or the rc_world_create result (RC_ERR_UNSUPPORTED: the def's worker count is refused) */
static int32_t scene_create(scene* s, phase_kind kind, int n, const rc_world_def* wd)
{
    memset(s, 0, sizeof *s);
    s->kind = kind, s->n = n;
    s->cols = (int)ceil(sqrt((double)n));
    s->cs = (rc_character_id*)calloc((size_t)n, sizeof *s->cs);
    s->poses = (rc_pose*)calloc((size_t)n, sizeof *s->poses);
    s->cells = (float(*)[3])calloc((size_t)n, sizeof *s->cells);
    if (!s->cs || !s->poses || !s->cells) return RC_ERR_OUT_OF_MEMORY;
    s->heap_before_world = heap_live_bytes();
    int32_t r = rc_world_create(wd, &s->world);
    if (r != RC_OK) return r;
    s->heap_world = heap_live_bytes();
    rc_pose bind;
    rc_bind_pose(1.75f, &bind);
    for (int i = 0; i < n; ++i) {
        rc_character_def cd = rc_default_character_def();
        cd.position[0] = SPACING * (float)(i % s->cols);
        cd.position[2] = SPACING * (float)(i / s->cols);
        if (kind == R_STANDING || kind == R_STEPPING) /* physics throughout: no hand-back */
            cd.params.handback_speed = 0.0f, cd.params.max_steps = 1000;
        r = rc_character_create(s->world, &cd, &s->cs[i]);
        if (r != RC_OK) return r;
        memcpy(s->cells[i], cd.position, sizeof s->cells[i]);
        s->poses[i] = bind;
        s->poses[i].root_position[0] += cd.position[0];
        s->poses[i].root_position[2] += cd.position[2];
    }
    s->heap_characters = heap_live_bytes();
    for (int i = 0; i < n; ++i) {
        if (kind == R_STANDING) r = rc_character_activate(s->cs[i], 0);
        if (kind == P_FALLEN) r = rc_character_activate(s->cs[i], 1);
        if (r != RC_OK) return r;
    }
    return RC_OK;
}

static void scene_destroy(scene* s)
{
    if (s->world.index1) rc_world_destroy(s->world);
    free(s->cs);
    free(s->poses);
    free(s->cells);
    s->cs = NULL, s->poses = NULL, s->cells = NULL;
}

/* the engine's input for this frame (before the step) */
static void scene_input(scene* s)
{
    int f = s->frame;
    if (s->kind == K_MOVING) {
        for (int i = 0; i < s->n; ++i) {
            rc_pose p = s->poses[i];
            p.root_position[2] = (float)((double)s->poses[i].root_position[2] + 0.01 * (double)(f % 100));
            int32_t r = rc_character_set_target_pose(s->cs[i], &p);
            if (r != RC_OK) fail(s, "rc_character_set_target_pose", r);
        }
    }
    if (s->kind == K_CLIP) {
        for (int i = 0; i < s->n; ++i) {
            rc_pose p = clip_pose(i, f, s->cells[i]);
            int32_t r = rc_character_set_target_pose(s->cs[i], &p);
            if (r != RC_OK) fail(s, "rc_character_set_target_pose", r);
        }
    }
    if (s->kind == R_STEPPING) {
        static const float dirs[4][3] = {{400, 0, 0}, {0, 0, 400}, {-400, 0, 0}, {0, 0, -400}};
        for (int i = 0; i < s->n; ++i) {
            int k = f + 7 * i; /* each pushed once a second, the crowd staggered */
            if (k % 60) continue;
            rc_character_state st;
            int32_t r = rc_character_get_state(s->cs[i], &st);
            if (r == RC_OK && st.phase == RC_PHASE_FALLEN) r = rc_character_reset(s->cs[i]);
            if (r == RC_OK)
                r = rc_character_apply_force(s->cs[i], RC_BODY_ABDOMEN, dirs[(k / 60) % 4], NULL, RC_SPACE_WORLD, 0.1f);
            if (r != RC_OK) fail(s, "pushing", r);
        }
    }
}

typedef struct measure {
    int frames;
    double wall_s, cpu_s;
    int64_t allocs; /* during rc_world_step only */
} measure;

static void scene_run(scene* s, int frames, measure* m)
{
    memset(m, 0, sizeof *m);
    double w0 = wall_now(), c0 = cpu_now();
    for (int k = 0; k < frames; ++k) {
        scene_input(s);
        int64_t a0 = heap_allocs();
        int32_t r = rc_world_step(s->world, k_dt, NULL);
        m->allocs += heap_allocs() - a0;
        if (r != RC_OK) fail(s, "rc_world_step", r);
        s->frame++;
    }
    m->wall_s = wall_now() - w0, m->cpu_s = cpu_now() - c0;
    m->frames = frames;
}

static uint64_t poses_hash(scene* s)
{
    rc_pose* p = (rc_pose*)calloc((size_t)s->n, sizeof *p);
    uint64_t h = 1469598103934665603ull;
    if (!p) return 0;
    int32_t r = rc_characters_get_poses(s->cs, p, s->n);
    if (r != RC_OK) fail(s, "rc_characters_get_poses", r);
    const unsigned char* b = (const unsigned char*)p;
    for (size_t i = 0; i < (size_t)s->n * sizeof *p; ++i) h = (h ^ b[i]) * 1099511628211ull;
    free(p);
    return h;
}

/* ---- the report ------------------------------------------------------------------------------- */

static void print_header(int argc, char** argv, const rc_world_def* wd, double scale)
{
    char date[64];
    time_t t = time(NULL);
    strftime(date, sizeof date, "%Y-%m-%d %H:%M:%S UTC", gmtime(&t));
    struct utsname u;
    const char* machine = uname(&u) == 0 ? u.machine : "?";
    char cpu[256] = "?";
    FILE* f = fopen("/proc/cpuinfo", "r");
    if (f) {
        char line[512];
        while (fgets(line, sizeof line, f)) {
            if (strncmp(line, "model name", 10) == 0) {
                const char* c = strchr(line, ':');
                if (c) {
                    c++;
                    while (*c == ' ' || *c == '\t') c++;
                    snprintf(cpu, sizeof cpu, "%s", c);
                    cpu[strcspn(cpu, "\n")] = '\0';
                }
                break;
            }
        }
        fclose(f);
    }
    out("# bench_crowd: react_c %s\n", rc_version_string());
    out("# command: ");
    for (int i = 0; i < argc; ++i) out("%s%s", i ? " " : "", argv[i]);
    out("\n# date: %s\n", date);
    out("# machine: %s; cpu: %s; %ld cpus online\n", machine, cpu, sysconf(_SC_NPROCESSORS_ONLN));
    out("# build: %s\n", rc_build_info());
    out("# world def: substep %.6f s (1/%.0f), solver_iterations %d, max_substeps %d; frames of 1/60 s; --scale %g\n",
        (double)wd->substep, 1.0 / (double)wd->substep, (int)wd->solver_iterations, (int)wd->max_substeps, scale);
    out("# heap counted by malloc interposition: %s\n", HEAP_COUNTED ? "yes" : "no (n/a below)");
    out("# times: CPU of the whole process (clock_gettime CLOCK_PROCESS_CPUTIME_ID) and wall (CLOCK_MONOTONIC),\n"
        "# over the measured frames (input calls + rc_world_step), after a %d-frame warm-up (fallen: %d)\n", WARMUP_FRAMES,
        FALLEN_WARMUP_FRAMES);
}

static void usage(void)
{
    fprintf(stderr, "usage: bench_crowd [--scale S] [--no-threads] [--only SECTION] [--clip BVH] OUT_FILE\n"
                    "  --scale S     multiply every simulated duration by S, in (0, 100] (default 1)\n"
                    "  --no-threads  skip the worker-count section\n"
                    "  --only S      only this section: phases, idle or threads (for a profiler)\n"
                    "  --clip BVH    the idle section also plays this clip on every character\n"
                    "  OUT_FILE      where the table is written (it is also printed)\n");
}

int main(int argc, char** argv)
{
    double scale = 1.0;
    int threads_section = 1, phases_section = 1, idle_section = 1;
    const char* out_path = NULL;
    const char* clip_path = NULL;
    for (int i = 1; i < argc; ++i) {
        if (!strcmp(argv[i], "--scale") && i + 1 < argc) {
            char* end = NULL;
            scale = strtod(argv[++i], &end);
            if (!end || *end || !(scale > 0.0 && scale <= 100.0)) {
                fprintf(stderr, "bench_crowd: --scale must be a number in (0, 100], not '%s'\n", argv[i]);
                usage();
                return 2;
            }
        } else if (!strcmp(argv[i], "--clip") && i + 1 < argc) {
            clip_path = argv[++i];
        } else if (!strcmp(argv[i], "--no-threads")) {
            threads_section = 0;
        } else if (!strcmp(argv[i], "--only") && i + 1 < argc) {
            const char* w = argv[++i];
            if (strcmp(w, "phases") && strcmp(w, "idle") && strcmp(w, "threads")) {
                fprintf(stderr, "bench_crowd: --only takes phases, idle or threads, not '%s'\n", w);
                usage();
                return 2;
            }
            phases_section = !strcmp(w, "phases"), idle_section = !strcmp(w, "idle"), threads_section = !strcmp(w, "threads");
        } else if (!strcmp(argv[i], "--help") || !strcmp(argv[i], "-h")) {
            usage();
            return 0;
        } else if (argv[i][0] == '-' || out_path) {
            fprintf(stderr, "bench_crowd: unexpected argument '%s'\n", argv[i]);
            usage();
            return 2;
        } else {
            out_path = argv[i];
        }
    }
    if (!out_path) {
        fprintf(stderr, "bench_crowd: no OUT_FILE\n");
        usage();
        return 2;
    }
    g_out = fopen(out_path, "w");
    if (!g_out) {
        fprintf(stderr, "bench_crowd: cannot write %s\n", out_path);
        return 1;
    }
    const rc_world_def wd = rc_default_world_def();
    print_header(argc, argv, &wd, scale);
    int failed = 0;

    /* (a) + (c): phases ------------------------------------------------------------------------ */
    static const int counts[] = {1, 10, 100, 300};
    static const double seconds[] = {5.0, 3.0, 1.0, 0.5}; /* measured simulated seconds per count */
    int64_t mem_world[4] = {0}, mem_created[4] = {0}, mem_after[PHASE_COUNT][4] = {{0}};
    out("\n[phases] (a) CPU per character per simulated second; (c) heap allocations per rc_world_step after the "
        "warm-up\n");
    out("%-18s %6s %6s %12s %12s %10s %12s\n", "phase", "chars", "sim_s", "us_cpu/ch/s", "us_wall/ch/s", "x_realtime",
        "allocs/step");
    for (int ph = 0; phases_section && ph < PHASE_COUNT; ++ph) {
        for (int k = 0; k < 4; ++k) {
            int n = counts[k];
            int frames = (int)(seconds[k] * scale * 60.0 + 0.5);
            if (frames < 1) frames = 1;
            scene s;
            heap_count_set(1); /* creation and warm-up: heap counted (d) */
            int32_t r = scene_create(&s, (phase_kind)ph, n, &wd);
            if (r != RC_OK) {
                heap_count_set(0);
                out("%-18s %6d  failed to create: %s (%s)\n", k_phase_names[ph], n, rc_result_string(r), rc_last_error());
                scene_destroy(&s);
                failed = 1;
                continue;
            }
            measure m, a;
            scene_run(&s, ph == P_FALLEN ? FALLEN_WARMUP_FRAMES : WARMUP_FRAMES, &m);
            mem_after[ph][k] = heap_live_bytes() - s.heap_world;
            if (ph == K_STILL) {
                mem_world[k] = s.heap_world - s.heap_before_world;
                mem_created[k] = s.heap_characters - s.heap_world;
            }
            heap_count_set(0); /* (a): timed without the counting */
            scene_run(&s, frames, &m);
            heap_count_set(1); /* (c): allocations per step, right after */
            scene_run(&s, ALLOC_FRAMES, &a);
            heap_count_set(0);
            double sim = frames * (double)k_dt;
            char allocs[32];
            if (HEAP_COUNTED) snprintf(allocs, sizeof allocs, "%.1f", (double)a.allocs / a.frames);
            else snprintf(allocs, sizeof allocs, "n/a");
            out("%-18s %6d %6.2f %12.0f %12.0f %10.2f %12s\n", k_phase_names[ph], n, sim, m.cpu_s * 1e6 / (n * sim),
                m.wall_s * 1e6 / (n * sim), sim / m.wall_s, allocs);
            if (s.failures) {
                out("#   ^ %d failed calls; first: %s\n", s.failures, s.first_failure);
                failed = 1;
            }
            scene_destroy(&s);
        }
    }
    out("# us_cpu/ch/s: microseconds of CPU per character per simulated second (1e6 = one core for one character in "
        "real time);\n# x_realtime: simulated seconds per wall second of the whole world; allocs/step: malloc, calloc, "
        "realloc and\n# aligned allocations inside rc_world_step (1/60 s = 8 substeps), over %d frames after the timed "
        "ones\n",
        ALLOC_FRAMES);

    /* idle crowds: 1000 KINEMATIC characters that nothing touches ------------------------------ */
    if (idle_section) {
        const int n = 1000;
        int frames = (int)(2.0 * scale * 60.0 + 0.5);
        if (frames < 1) frames = 1;
        out("\n[idle] %d KINEMATIC characters that nothing touches, %.2f simulated s at 60 frames per second\n", n,
            frames * (double)k_dt);
        out("%-18s %6s %14s %16s\n", "phase", "chars", "core_percent", "us_cpu/ch/frame");
        for (int ph = K_STILL; ph <= K_CLIP; ++ph) {
            if (ph > K_MOVING && ph < K_CLIP) continue;
            if (ph == K_CLIP && !clip_path) break;
            if (ph == K_CLIP && !g_clip) {
                int32_t r = load_clip(clip_path);
                if (r != RC_OK) {
                    out("%-18s %6d  cannot load the clip %s: %s (%s)\n", k_phase_names[ph], n, clip_path, rc_result_string(r),
                        rc_last_error());
                    failed = 1;
                    break;
                }
            }
            scene s;
            int32_t r = scene_create(&s, (phase_kind)ph, n, &wd);
            if (r != RC_OK) {
                out("%-18s %6d  failed to create: %s (%s)\n", k_phase_names[ph], n, rc_result_string(r), rc_last_error());
                scene_destroy(&s);
                failed = 1;
                continue;
            }
            measure m;
            scene_run(&s, WARMUP_FRAMES, &m);
            scene_run(&s, frames, &m);
            double sim = frames * (double)k_dt;
            out("%-18s %6d %14.2f %16.2f\n", k_phase_names[ph], n, 100.0 * m.cpu_s / sim, m.cpu_s * 1e6 / ((double)n * frames));
            if (s.failures) {
                out("#   ^ %d failed calls; first: %s\n", s.failures, s.first_failure);
                failed = 1;
            }
            scene_destroy(&s);
        }
        out("# core_percent: CPU of the whole world's rc_world_step (and the moving and clip cases' "
            "rc_character_set_target_pose calls) over simulated time\n");
        if (clip_path)
            out("# kinematic_clip: %s, %d frames, every %d-th at 60 frames per second, each character from a frame of its "
                "own, looping\n", clip_path, (int)g_clip_count, (int)g_clip_stride);
    }

    /* (b): worker counts ------------------------------------------------------------------------ */
    if (threads_section) {
        const int n = 100;
        int frames = (int)(1.0 * scale * 60.0 + 0.5);
        if (frames < 1) frames = 1;
        out("\n[threads] (b) %d characters REACTING stepping, %.2f simulated s after the warm-up; speedup = wall time of 1 "
            "worker / this\n",
            n, frames * (double)k_dt);
        out("%-7s %-10s %11s %8s %12s %11s %13s %-10s\n", "workers", "via", "sim_s/wall_s", "speedup", "cpu_s/sim_s",
            "allocs/step", "tasks/step", "poses");
        static const struct { int workers, callbacks; } configs[] = {{1, 0}, {2, 0}, {4, 0}, {2, 1}};
        double base_wall = 0.0;
        uint64_t base_hash = 0;
        for (size_t c = 0; c < sizeof configs / sizeof configs[0]; ++c) {
            rc_world_def d = rc_default_world_def();
            d.thread_count = configs[c].workers;
            static job_system js; /* large; static storage */
            memset(&js, 0, sizeof js);
            int js_up = 0;
            if (configs[c].callbacks) {
                if (js_start(&js, configs[c].workers) != 0) {
                    out("%-7d %-10s  could not start the job system's threads\n", configs[c].workers, "callbacks");
                    failed = 1;
                    continue;
                }
                js_up = 1;
                char why[160];
                if (js_selftest(&js, why, sizeof why) != 0) {
                    out("%-7d %-10s  the job system's self-test failed: %s\n", configs[c].workers, "callbacks", why);
                    js_stop(&js);
                    failed = 1;
                    continue;
                }
                int64_t self_ranges = js.ranges_run, self_pool = js.pool_ranges;
                js.enqueued = 0, js.inline_runs = 0, js.ranges_run = 0, js.pool_ranges = 0;
                out("# job system (%d workers) self-test: ok (200 rounds of 3 tasks, each item once; %lld ranges, %lld of "
                    "them on the pool's threads)\n",
                    configs[c].workers, (long long)self_ranges, (long long)self_pool);
                d.enqueue_task = js_enqueue, d.finish_task = js_finish, d.user_task_context = &js;
            }
            const char* via = configs[c].callbacks ? "callbacks" : "built-in";
            scene s;
            int32_t r = scene_create(&s, R_STEPPING, n, &d);
            if (r == RC_ERR_UNSUPPORTED && configs[c].workers > 1) {
                out("%-7d %-10s %11s\n", configs[c].workers, via, "unsupported");
            } else if (r != RC_OK) {
                out("%-7d %-10s  failed to create: %s (%s)\n", configs[c].workers, via, rc_result_string(r), rc_last_error());
                failed = 1;
            } else {
                measure m, a;
                scene_run(&s, WARMUP_FRAMES, &m);
                int64_t enq0 = js_up ? js.enqueued + js.inline_runs : 0;
                scene_run(&s, frames, &m);
                int64_t enq1 = js_up ? js.enqueued + js.inline_runs : 0;
                heap_count_set(1);
                scene_run(&s, ALLOC_FRAMES, &a);
                heap_count_set(0);
                double sim = frames * (double)k_dt;
                uint64_t h = poses_hash(&s);
                if (c == 0) base_wall = m.wall_s, base_hash = h;
                const char* same = c == 0 ? "reference" : h == base_hash ? "identical" : "DIFFERENT";
                if (c > 0 && h != base_hash) failed = 1;
                char allocs[32], tasks[32];
                if (HEAP_COUNTED) snprintf(allocs, sizeof allocs, "%.1f", (double)a.allocs / a.frames);
                else snprintf(allocs, sizeof allocs, "n/a");
                if (js_up) snprintf(tasks, sizeof tasks, "%.1f", (double)(enq1 - enq0) / frames);
                else snprintf(tasks, sizeof tasks, "-");
                out("%-7d %-10s %11.3f %8.2f %12.2f %11s %13s %-10s\n", configs[c].workers, via, sim / m.wall_s,
                    base_wall > 0 ? base_wall / m.wall_s : 0.0, m.cpu_s / sim, allocs, tasks, same);
                if (js_up && enq1 == enq0)
                    out("#   ^ the world was made with enqueue_task but never called it\n");
                if (s.failures) {
                    out("#   ^ %d failed calls; first: %s\n", s.failures, s.first_failure);
                    failed = 1;
                }
            }
            scene_destroy(&s);
            if (js_up) js_stop(&js);
        }
        out("# tasks/step: enqueue_task calls per rc_world_step (callbacks only)\n");
    }

    /* (d): memory per character ----------------------------------------------------------------- */
    if (phases_section) {
        out("\n[memory] (d) heap bytes in use per character, the world's own bytes apart\n");
        out("# created/ch: after rc_character_create; a phase: after its warm-up (%d frames, fallen %d); ODE's step arenas\n"
            "# grow with the bodies in contact and stay at their high-water mark\n",
            WARMUP_FRAMES, FALLEN_WARMUP_FRAMES);
        out("%6s %12s %11s", "chars", "world_bytes", "created/ch");
        for (int ph = 0; ph < PHASE_COUNT; ++ph) out(" %18s", k_phase_names[ph]);
        out("\n");
        for (int k = 0; k < 4; ++k) {
            if (!HEAP_COUNTED) {
                out("%6d %12s %11s", counts[k], "n/a", "n/a");
                for (int ph = 0; ph < PHASE_COUNT; ++ph) out(" %18s", "n/a");
            } else {
                out("%6d %12lld %11.0f", counts[k], (long long)mem_world[k], (double)mem_created[k] / counts[k]);
                for (int ph = 0; ph < PHASE_COUNT; ++ph) out(" %18.0f", (double)mem_after[ph][k] / counts[k]);
            }
            out("\n");
        }
    }
    out("# bench_crowd: %s\n", failed ? "FAILED (see the rows above)" : "ok");
    fclose(g_out);
    free(g_clip);
    return failed;
}
