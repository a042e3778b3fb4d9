#define _POSIX_C_SOURCE 199309L
#include "scenario.h"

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

/* The clip a case plays, retargeted onto the case's character; NULL motion for stand. */
static int32_t load_clip(const rc_scn_env* env, const rc_scn_case* sc, float height, rc_motion_id* out)
{
    char path[1024];
    if (sc->motion == RC_SCN_CLIP) snprintf(path, sizeof path, "%s", sc->clip);
    else snprintf(path, sizeof path, "%s/mocap/cmu/%s", env->shared_dir, sc->motion == RC_SCN_WALK ? "35_01.bvh" : "35_17.bvh");
    rc_motion_load_def ld = rc_default_motion_load_def();
    ld.scale = 0.056444f;
    ld.first_frame = 1; /* the T-pose reference frame */
    int32_t r = rc_motion_load_bvh(path, &ld, out);
    if (r != RC_OK) return r;
    return rc_motion_set_target(*out, height, NULL);
}

/* Onset time in the clip for a gait phase: the first left heel strike inside the clip's own
 * cycle (away from its ends, where a clip that does not loop seamlessly jumps), the following
 * right heel strike, and mid-stance halfway between them. */
static double onset_time(rc_motion_id clip, int32_t onset, double after)
{
    int32_t frames = 0;
    float ft = 0;
    rc_motion_get_frame_count(clip, &frames);
    rc_motion_get_frame_time(clip, &ft);
    double dur = frames * (double)ft;
    int32_t prev[2] = {1, 1};
    double lhs = -1, rhs = -1;
    for (int32_t i = 0; i < frames; ++i) {
        int32_t c[2];
        rc_motion_get_contacts(clip, i, c);
        double t = i * (double)ft;
        if (t >= 0.15 && t <= dur - 0.15) {
            if (c[0] && !prev[0] && lhs < 0) lhs = t;
            if (c[1] && !prev[1] && lhs >= 0 && rhs < 0) rhs = t;
        }
        prev[0] = c[0], prev[1] = c[1];
    }
    if (lhs < 0) lhs = 0.3 * dur;
    if (rhs < 0) rhs = fmin(lhs + 0.3 * dur, dur - 0.15);
    double t = onset == RC_ONSET_LEFT_STRIKE ? lhs : onset == RC_ONSET_MID_STANCE ? 0.5 * (lhs + rhs) : rhs;
    while (t < after) t += dur; /* a later cycle, so that the lead-in plays the clip first */
    return t;
}

typedef struct foot_track {
    int planted;          /* bearing weight while reacting */
    float at[3];          /* where it was when it started bearing weight */
    float lift_pos[3];
    int lifting;          /* a LIFT event was seen and the foot has not planted yet */
    int lifted_1cm;
} foot_track;

int32_t rc_scn_run(const rc_scn_env* env, const rc_scn_case* sc, rc_scn_result* out, rc_scn_frame_fn fn, void* user)
{
    memset(out, 0, sizeof *out);
    out->first_lift_s = -1.0f;
    out->return_err_deg = -1.0f;
    out->recover_time_s = -1.0f;
    const float dt = env->frame_dt > 0 ? env->frame_dt : 1.0f / 60.0f;
    float height = sc->height > 0 ? sc->height : 1.75f, mass = sc->mass > 0 ? sc->mass : 70.0f;

    rc_world_def wd = rc_default_world_def();
    if (env->substep > 0.0f) wd.substep = env->substep;
    if (env->solver_iterations > 0) wd.solver_iterations = env->solver_iterations;
    rc_world_id w;
    int32_t r = rc_world_create(&wd, &w);
    if (r != RC_OK) return out->error = r;
    rc_character_def cd = rc_default_character_def();
    cd.height = height;
    cd.mass = mass;
    cd.params.placement = sc->placement;
    if (sc->no_leg_clearance) cd.params.leg_clearance = 0.0f;
    rc_motion_id clip = {0, 0};
    if (sc->motion != RC_SCN_STAND) {
        r = load_clip(env, sc, height, &clip);
        if (r != RC_OK) {
            rc_world_destroy(w);
            return out->error = r;
        }
    }
    rc_character_id c;
    r = rc_character_create(w, &cd, &c);
    if (r != RC_OK) {
        rc_world_destroy(w);
        if (clip.index1) rc_motion_destroy(clip);
        return out->error = r;
    }
    out->body_weight_n = mass * 9.81f;
    float heel_half = 0;
    {
        float ext[3 * RC_BODY_COUNT];
        int32_t n;
        rc_character_get_body_sizes(c, ext, RC_BODY_COUNT, &n);
        heel_half = ext[3 * RC_BODY_L_FOOT + 1];
    }

    /* timeline: kinematic lead-in, the pushes, then env->after_s */
    double onset = 0.5;
    double clip_offset = 0.0; /* clip time = world time + clip_offset */
    if (clip.index1) {
        double t_on = onset_time(clip, sc->onset, 1.0);
        onset = 1.0; /* a second of walking first */
        clip_offset = t_on - onset;
    }
    double last_end = onset;
    for (int i = 0; i < sc->push_count; ++i) {
        double e = onset + sc->pushes[i].delay_s + sc->pushes[i].duration_s;
        if (e > last_end) last_end = e;
    }
    double t_end = last_end + (env->after_s > 0 ? env->after_s : 6.0);

    rc_pose target;
    rc_character_get_pose(c, &target);
    int pushed[RC_SCN_MAX_PUSHES] = {0};
    float heading_onset = 0;
    foot_track feet[2];
    memset(feet, 0, sizeof feet);
    double cpu = 0;
    int kinematic_again = 0;
    double kinematic_at = -1;
    int reacted = 0;
    int frames = (int)ceil(t_end / dt);
    for (int fr = 0; fr < frames; ++fr) {
        double t = fr * (double)dt;
        if (clip.index1) {
            r = rc_motion_sample_pose(clip, t + clip_offset + dt, RC_LOOP_ADVANCE, &target, NULL);
            if (r == RC_OK) r = rc_character_set_target_pose(c, &target);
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
        int32_t sr = rc_world_step(w, dt, &sub);
        cpu += wall_now() - t0;
        out->substeps += sub;
        if (sr != RC_OK && sr != RC_ERR_SIMULATION) {
            r = sr;
            break;
        }
        rc_character_state st;
        rc_character_get_state(c, &st);
        rc_transform tr[RC_BODY_COUNT];
        int32_t n;
        rc_character_get_body_transforms(c, tr, RC_BODY_COUNT, &n);
        double now = (fr + 1) * (double)dt;

        rc_event ev[64];
        int32_t ne = 0;
        rc_character_poll_events(c, ev, 64, &ne);
        for (int i = 0; i < ne; ++i) {
            if (ev[i].type == RC_EVENT_REACT) reacted = 1;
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
                ft->lifting = 0;
                /* leg cross: in the heading frame at planting, the left foot must be left of the right */
                float a = st.heading, l[2] = {cosf(a), -sinf(a)};
                float pl = tr[RC_BODY_L_FOOT].position[0] * l[0] + tr[RC_BODY_L_FOOT].position[2] * l[1];
                float pr = tr[RC_BODY_R_FOOT].position[0] * l[0] + tr[RC_BODY_R_FOOT].position[2] * l[1];
                if (pl - pr < 0.0f) out->leg_cross += 1, out->crossed_plants += 1;
            }
            if (ev[i].type == RC_EVENT_KINEMATIC && reacted && !kinematic_again) {
                kinematic_again = 1;
                kinematic_at = now;
            }
        }
        /* leg contact counts while the controller is in charge (REACTING, BLENDING): under
         * KINEMATIC the legs are the animation's, and a FALLEN ragdoll is limp */
        if (st.legs_touching && (st.phase == RC_PHASE_REACTING || st.phase == RC_PHASE_BLENDING))
            out->leg_cross += 1, out->leg_contact_frames += 1;
        const uint32_t feet_mask = (1u << RC_BODY_L_FOOT) | (1u << RC_BODY_R_FOOT);
        if (st.ground_contacts & ~feet_mask) out->fell = 1;
        if (st.phase == RC_PHASE_FALLEN) out->fell = 1;
        if (now > onset && st.tilt / DEG > out->max_tilt_deg) out->max_tilt_deg = st.tilt / DEG;

        /* first lift: the stepping foot above 1 cm after its LIFT event */
        for (int leg = 0; leg < 2; ++leg) {
            int32_t b = leg == 0 ? RC_BODY_L_FOOT : RC_BODY_R_FOOT;
            float hgt = tr[b].position[1] - heel_half;
            foot_track* ft = &feet[leg];
            if (ft->lifting && !ft->lifted_1cm && hgt > 0.01f) {
                ft->lifted_1cm = 1;
                if (out->first_lift_s < 0) out->first_lift_s = (float)(now - onset);
            }
            /* foot slide: a foot on the ground, not stepping, while the body is simulated */
            int bearing = st.foot_contact[leg] && st.phase == RC_PHASE_REACTING && !(st.stepping_leg == leg);
            if (bearing && !ft->planted) {
                ft->planted = 1;
                memcpy(ft->at, tr[b].position, sizeof ft->at);
            } else if (!bearing) {
                ft->planted = 0;
            } else {
                float dx = tr[b].position[0] - ft->at[0], dz = tr[b].position[2] - ft->at[2];
                float s = sqrtf(dx * dx + dz * dz);
                if (s > out->foot_slide_m) out->foot_slide_m = s;
            }
        }
        out->assist_peak[0] = fmaxf(out->assist_peak[0], st.assist.peak_head);
        out->assist_peak[1] = fmaxf(out->assist_peak[1], st.assist.peak_foot);
        out->assist_peak[2] = fmaxf(out->assist_peak[2], st.assist.peak_pin);
        out->assist_peak[3] = fmaxf(out->assist_peak[3], st.assist.peak_yaw);
        for (int k = 0; k < 4; ++k) out->assist_impulse[k] = fmaxf(out->assist_impulse[k], st.assist_impulse[k]);

        if (kinematic_again && out->return_err_deg < 0 && now >= kinematic_at + 1.0) {
            /* 1 s after the hand-back: output vs kinematic target, joint by joint */
            rc_pose o;
            rc_character_get_pose(c, &o);
            float sum = 0;
            for (int j = 0; j < RC_JOINT_COUNT; ++j) sum += quat_angle(o.joint_rotations[j], target.joint_rotations[j]);
            out->return_err_deg = sum / RC_JOINT_COUNT / DEG;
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
        if (out->recovered && out->return_err_deg >= 0) break; /* all measured */
    }
    if (!out->recovered) {
        rc_character_state st;
        rc_character_get_state(c, &st);
        out->yaw_deg = wrap_pi(st.heading - heading_onset) / DEG;
    }
    if (out->fell) out->recovered = 0;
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

void rc_scn_write_json(FILE* f, const rc_scn_case* sc, const rc_scn_result* r)
{
    fprintf(f, "{\"name\": \"%s\", \"motion\": \"%s\", \"part\": \"%s\", \"dir_deg\": %.0f, \"impulse_ns\": %.1f, ",
            sc->name, rc_scn_motion_name(sc->motion), sc->pushes[0].part, (double)sc->pushes[0].dir_deg,
            (double)sc->impulse_ns);
    fprintf(f, "\"onset\": \"%s\", \"placement\": \"%s\", ", rc_scn_onset_name(sc->onset),
            sc->placement == RC_PLACEMENT_CAPTURE_POINT ? "capture_point" : "paper");
    fprintf(f, "\"recovered\": %s, \"fell\": %s, \"steps\": %d, \"first_lift_s\": %s", r->recovered ? "true" : "false",
            r->fell ? "true" : "false", (int)r->steps, "");
    if (r->first_lift_s >= 0) fprintf(f, "%.3f", (double)r->first_lift_s);
    else fprintf(f, "null");
    fprintf(f, ", \"step_lengths_m\": [");
    for (int i = 0; i < r->step_length_count; ++i) fprintf(f, "%s%.3f", i ? ", " : "", (double)r->step_lengths_m[i]);
    fprintf(f, "], \"max_tilt_deg\": %.1f, \"yaw_deg\": %.1f, \"leg_cross\": %d, \"crossed_plants\": %d, "
               "\"leg_contact_frames\": %d, \"foot_slide_m\": %.4f, ",
            (double)r->max_tilt_deg, (double)r->yaw_deg, (int)r->leg_cross, (int)r->crossed_plants,
            (int)r->leg_contact_frames, (double)r->foot_slide_m);
    static const char* names[4] = {"head_upright", "foot_guide", "foot_pin", "root_yaw_torque"};
    fprintf(f, "\"assist\": {");
    for (int k = 0; k < 4; ++k) {
        fprintf(f, "%s\"%s\": {\"peak\": %.1f, \"impulse\": %.2f, \"peak_fraction_of_weight\": ", k ? ", " : "", names[k],
                (double)r->assist_peak[k], (double)r->assist_impulse[k]);
        /* a case that failed to run has no body weight: null, not a NaN that is not JSON */
        if (r->body_weight_n > 0.0f) fprintf(f, "%.4f}", (double)(r->assist_peak[k] / r->body_weight_n));
        else fprintf(f, "null}");
    }
    fprintf(f, "}, \"return_err_deg\": ");
    if (r->return_err_deg >= 0) fprintf(f, "%.2f", (double)r->return_err_deg);
    else fprintf(f, "null");
    fprintf(f, ", \"recover_time_s\": ");
    if (r->recover_time_s >= 0) fprintf(f, "%.2f", (double)r->recover_time_s);
    else fprintf(f, "null");
    fprintf(f, ", \"cpu_us_per_step\": %.2f, \"error\": %d}", (double)r->cpu_us_per_step, (int)r->error);
}
