/* Push scenarios and their measures (../shared/design/EVALUATION.md), in one place for the
 * evaluation tool, the CTest scenario suite, the samples and the benchmarks. Public ABI only. */
#ifndef RC_SCENARIO_H
#define RC_SCENARIO_H

#include <stdint.h>
#include <stdio.h>

#include "react_c.h"

#define RC_SCN_MAX_STEPS 64
#define RC_SCN_MAX_PUSHES 8
#define RC_SCN_MAX_PARAMS 8

/* RC_SCN_CLIP: any BVH (rc_scn_case.clip), loaded like the CMU clips (scale 0.056444, frame 0
 * skipped as the reference frame), with an optional skeleton map file (rc_scn_case.map). */
typedef enum { RC_SCN_STAND = 0, RC_SCN_WALK = 1, RC_SCN_RUN = 2, RC_SCN_CLIP = 3 } rc_scn_motion;
typedef enum { RC_ONSET_NONE = 0, RC_ONSET_LEFT_STRIKE = 1, RC_ONSET_MID_STANCE = 2, RC_ONSET_RIGHT_STRIKE = 3 } rc_scn_onset;

/* One push: a body part (any rc_body_from_name name), a direction in the heading frame at its
 * onset (deg about +Y: 0 = forward, 90 = toward the character's left), a force magnitude and
 * duration, a delay after the case's onset. */
typedef struct rc_scn_push {
    char part[24];
    float dir_deg;
    float force_n;
    float duration_s;
    float delay_s;
} rc_scn_push;

typedef struct rc_scn_case {
    char name[48];          /* "" for a matrix case; "successive", "sustained" */
    char family[24];        /* "" (the core matrix), "sweep", "random", "random_small", "activation" */
    rc_scn_motion motion;
    int32_t onset;          /* rc_scn_onset: the core matrix's gait phases */
    double onset_clip_s;    /* >= 0: the clip time at the onset instead (in the clip's second pass) */
    int32_t activate;       /* 1: no push, rc_character_activate(.., 0) at the onset */
    int32_t placement;      /* RC_PLACEMENT_* */
    rc_scn_push pushes[RC_SCN_MAX_PUSHES];
    int32_t push_count;
    float impulse_ns;       /* of the (first) push, for tables */
    float height, mass;     /* the character: 0 = defaults (1.75 m, 70 kg) */
    int32_t no_leg_clearance; /* 1: params.leg_clearance = 0 (to compare with the correction off) */
    int32_t no_absorb;      /* 1: params.absorb_limit = 0 (a push on a moving clip always starts the physics) */
    char clip[256];         /* RC_SCN_CLIP: the BVH file's path */
    char map[256];          /* RC_SCN_CLIP: a skeleton map file ("" = the detected convention) */
    uint32_t seed;          /* random sequences: the seed the case was drawn with */
    /* the game's world (family "terrain"): RC_SCN_TERRAIN_NONE (0) is the flat plane y = 0, run
     * exactly as before; anything else is built with the shape API before the character */
    int32_t terrain;        /* rc_scn_terrain */
    float terrain_dir_deg;  /* where the feature is, in the heading frame (0 = ahead, 90 = left):
                               slope: uphill; step/stair: the edge; wall, crate, the other character:
                               its direction; platform: the way it moves */
    float terrain_angle_deg; /* slope: the angle of the fall line */
    float terrain_dist_m;   /* step/stair: the feet's centre to the (first) edge; wall: to its face;
                               crate: to its near face; two characters: between their roots */
    float terrain_rise_m;   /* step/stair: the rise of a step (> 0); crate: its edge length;
                               heightfield: the largest bump */
    int32_t terrain_levels; /* step/stair: steps (1: a kerb) */
    int32_t terrain_down;   /* step/stair: 1 = the character stands on the upper level, the drop ahead */
    float terrain_speed;    /* platform: m/s */
    int32_t get_up;         /* after a fall at rest: 0 nothing; RC_SCN_GET_UP_BUILT_IN or
                               RC_SCN_GET_UP_CLIP (the env's clips, by how it lies) */
} rc_scn_case;

#define RC_SCN_GET_UP_BUILT_IN 1
#define RC_SCN_GET_UP_CLIP 2

typedef enum {
    RC_SCN_TERRAIN_NONE = 0,
    RC_SCN_TERRAIN_SLOPE = 1,       /* a plane through the feet, rising toward terrain_dir_deg */
    RC_SCN_TERRAIN_STEP = 2,        /* stairs (terrain_levels steps of 0.30 m tread) or a kerb (1 level) */
    RC_SCN_TERRAIN_WALL = 3,        /* a box wall 2.5 m high, 0.2 m thick, 6 m long */
    RC_SCN_TERRAIN_CRATE = 4,       /* a box on the ground in the stepping path */
    RC_SCN_TERRAIN_HEIGHTFIELD = 5, /* 4 x 4 m of random bumps (seed), 5 cm cells */
    RC_SCN_TERRAIN_PLATFORM = 6,    /* a kinematic box 4 x 0.25 x 4 m moving at terrain_speed */
    RC_SCN_TERRAIN_TWO = 7          /* a second character (standing, facing the first) */
} rc_scn_terrain;

#define RC_SCN_MAX_LANDINGS 16
/* where a planted foot landed on a step or stair (rc_scn_result.landings) */
#define RC_SCN_LAND_SAME 0  /* on the level it stood on (in front of the step, or back from the drop) */
#define RC_SCN_LAND_UP 1    /* on a higher level (on the step) */
#define RC_SCN_LAND_DOWN 2  /* on a lower level (down the drop) */
#define RC_SCN_LAND_EDGE 3  /* straddling an edge: more than a third of the sole over the drop */

typedef struct rc_scn_result {
    int32_t recovered, fell, steps;
    int32_t reacted;         /* the physics took over at least once (RC_EVENT_REACT) */
    int32_t absorbed;        /* pushes the moving animation absorbed (RC_EVENT_ABSORBED 1) */
    float first_lift_s;      /* -1 if no foot lifted to step */
    float step_lengths_m[RC_SCN_MAX_STEPS];
    int32_t step_length_count;
    float max_step_length_m, mean_step_length_m;
    float max_tilt_deg, yaw_deg;
    int32_t leg_cross;       /* crossed_plants + leg_contact_frames */
    int32_t crossed_plants;  /* steps planted with the swing foot on the stance foot's side */
    int32_t leg_contact_frames; /* frames with a left-leg body touching a right-leg body */
    float foot_slide_m;      /* whole episode: the largest of the two below */
    float foot_slide_react_m; /* while REACTING: a planted foot (not the stepping one) on the ground */
    float foot_slide_blend_m; /* while BLENDING: a flat foot on the ground the animation has planted */
    float assist_peak[4];    /* head N, foot N, pin N, yaw N*m */
    float assist_impulse[4]; /* N*s, N*s, N*s, N*m*s */
    float helper_momentum[3]; /* the external helpers' net linear impulse over the episode (N*s) */
    float helper_yaw_momentum; /* and the root yaw torque's angular impulse (N*m*s) */
    float pin_friction_ratio; /* largest pin force over mu times the foot's measured load */
    float push_impulse_ns;   /* the pushes' impulses added up (N*s; 0 for an activation) */
    int32_t torque_only;     /* the character ran with rc_params.torque_only */
    float first_plant_s;     /* first push's onset to the first planted step; -1 if none */
    /* falls (issue 16, protective arms) */
    float head_impact_speed; /* the head's speed (frame to frame, the larger of the frame before and
                                the frame of its first ground contact; m/s); -1 if it never touched */
    int32_t hands_first;     /* a forearm touched the ground before the head did (or the head never did) */
    int32_t forearm_touched; /* a forearm touched the ground while the head had not */
    float body_weight_n;
    float return_err_deg;    /* -1 if it never returned */
    float recover_time_s;    /* from the force's end to KINEMATIC; -1 if never */
    float max_push_ns;       /* the largest push of the case (N*s) */
    int32_t small_push_fall; /* fell although every push was under 20 N*s (or there was none) */
    float start_speed_excess; /* activation: the largest body speed after the first substep of physics
                                 minus that body's speed in the animation (m/s); 0 otherwise */
    float walk_on_ratio;     /* clips: the output root's horizontal speed over 1 s after the hand-back
                                over the animation's; -1 if not measured */
    float cpu_us_per_step;
    int32_t substeps;
    int32_t error;           /* RC_OK, or the first failing call's code */
    /* terrain cases (all 0 / -1 on the flat plane) */
    int32_t landing_count;   /* steps: plants classified */
    int32_t landings[RC_SCN_MAX_LANDINGS]; /* RC_SCN_LAND_* of each plant */
    float landing_over_drop[RC_SCN_MAX_LANDINGS]; /* fraction of the sole over the drop at each plant */
    int32_t landings_edge;   /* plants on an edge */
    float max_shape_depth_m; /* deepest point of any body inside a box shape (wall, crate, step) */
    int32_t passed_through;  /* wall: a body's centre crossed the wall's face */
    float max_body_speed;    /* the fastest body over the episode (m/s, frame to frame) */
    int32_t shape_touched;   /* crate: a body touched it (a contact event) */
    float max_interpenetration_m; /* two characters: deepest overlap of their bodies 0.1 s after the push */
    int32_t other_reacted, other_recovered, other_fell; /* two characters: the second one */
    float platform_drift_m;  /* platform: the pelvis's horizontal drift relative to the platform */
    float feet_ground_gap_m; /* terrain: of the two feet's lowest sole corners above the ground under
                                them at the end of the episode, the one farther from 0 (m; < 0: sunk) */
    float onset_feet_gap_m;  /* the same in the frame before the first push (KINEMATIC: the animation
                                stood on the terrain) */
    float min_sim_feet_gap_m; /* the most sunk sole corner (m) over the frames the bodies are simulated
                                 (REACTING, FALLEN); 0 if never below the ground */
    /* getting up (rc_scn_case.get_up; all 0 / -1 otherwise) */
    int32_t getup_tried;     /* it fell, came to rest and rc_character_get_up was called */
    int32_t getup_lying;     /* RC_LYING_* at rest */
    int32_t getup_stood;     /* handed back (KINEMATIC again) */
    int32_t getup_fell_again; /* RC_EVENT_FELL during the get-up */
    float getup_time_s;      /* from coming to rest to KINEMATIC; -1 if never */
    float getup_tilt_deg;    /* the body's lean (pelvis to head) when handed back; -1 if never */
    float getup_force_bw;    /* the largest trunk force of the get-up over the body weight */
    float getup_moved_m;     /* the pelvis from where it lay to where it stands (along the ground) */
    /* upper-body hits (family "hits": written for it only) */
    int32_t hit_events;      /* RC_EVENT_HIT */
    float root_dev_m;        /* clips: the largest horizontal distance of the output pose's root from
                                the clip's, from the first push on */
    float upper_dev_deg;     /* the largest angle of an upper-body joint (waist, back, neck, shoulders,
                                elbows) of the output pose from the clip's, from the first push on */
} rc_scn_result;

/* Per-frame callback (Nullable) for pictures and BVH recordings: called after every frame. A
 * two-character terrain case calls it for the second character as well, first (its user_data is 1;
 * the pushed one's is 0). */
typedef void (*rc_scn_frame_fn)(void* user, double t, rc_character_id c, const rc_character_state* st);

typedef struct rc_scn_env {
    const char* shared_dir; /* where mocap/cmu/ lives (the repository's data/) */
    float frame_dt;         /* 1/60 */
    float after_s;          /* simulated time after the last force ends: 6 s */
    float substep;          /* the world's substep (s); 0: rc_default_world_def's */
    int32_t solver_iterations; /* 0: rc_default_world_def's */
    int32_t lod;            /* the pushed character's level of detail (rc_character_set_lod); 0: 1 */
    /* solver settings, each 0: rc_default_world_def's (rc_eval's --sor, --erp, --cfm,
     * --contact-erp, --contact-cfm, --seed) */
    float solver_sor, erp, cfm, contact_erp, contact_cfm;
    uint32_t seed;
    /* controller parameters set on every character after the defaults (rc_eval's --param
     * name=value; rc_scn_set_param's names) */
    char param_names[RC_SCN_MAX_PARAMS][32];
    float param_values[RC_SCN_MAX_PARAMS];
    int32_t param_count;
    /* RC_SCN_GET_UP_CLIP: the get-up clips for a body lying [0] on its back, [1] on its front or
     * side (retargeted poses, count, frame time) */
    const rc_pose* get_up_poses[2];
    int32_t get_up_count[2];
    float get_up_frame_time[2];
} rc_scn_env;

/* Sets a scalar field of rc_params by its name (as in react_c.h: "head_force_max",
 * "torque_only", ...; integer fields take the value rounded). Returns 0 for an unknown name. */
int32_t rc_scn_set_param(rc_params* p, const char* name, float value);

const char* rc_scn_motion_name(rc_scn_motion m);
const char* rc_scn_onset_name(int32_t onset);
/* Body and local point for a part name: any body name or alias of rc_body_from_name; the
 * shoulders (upper arms) are hit at their top. */
int32_t rc_scn_part_body(const char* part, int32_t* body, int32_t* at_top);
/* A single push of impulse_ns over 0.1 s (the matrix cases). */
rc_scn_case rc_scn_make(rc_scn_motion motion, const char* part, float dir_deg, float impulse_ns, int32_t onset,
                        int32_t placement);
rc_scn_case rc_scn_successive(int32_t placement);
rc_scn_case rc_scn_sustained(int32_t placement);
/* A random push sequence (what a game does), drawn from seed: 1-6 pushes at random parts (limbs
 * included), directions, durations (0.05-0.25 s) and impulses (small: 5-20 N*s, else 10-60),
 * 0.05-1.5 s apart; for a clip, the onset is a random time of the cycle (clip_duration s). */
rc_scn_case rc_scn_random(rc_scn_motion motion, uint32_t seed, int32_t small, int32_t placement, double clip_duration);
/* A bare activation (no force) at clip time clip_s. */
rc_scn_case rc_scn_activation(rc_scn_motion motion, double clip_s, int32_t placement);

/* A terrain case: stand, a chest push of impulse_ns at dir_deg (heading frame), on terrain kind t. */
rc_scn_case rc_scn_terrain_case(int32_t t, float dir_deg, float impulse_ns);
const char* rc_scn_terrain_name(int32_t t);
const char* rc_scn_landing_name(int32_t landing);

/* The clip of a motion, loaded as the cases load it (Nullable: map, a skeleton map file). */
int32_t rc_scn_load_clip(const rc_scn_env* env, rc_scn_motion motion, const char* clip, const char* map, float height,
                         rc_motion_id* out);
/* A gait cycle of a loaded clip: the first left heel strike inside the clip, the cycle's length
 * (to the next left heel strike, or the clip's duration if there is none), the wrap time (the
 * clip's duration) and the duration. Returns 0 if the clip has no contacts to go by. */
int32_t rc_scn_gait_cycle(rc_motion_id clip, double* left_strike, double* cycle, double* duration);

/* The terrain of a case as text, for pictures: lines "box px py pz qx qy qz qw hx hy hz" (every box
 * shape, the platform at its start), "plane nx ny nz offset" and "profile z y" (the ground's height
 * along the character's forward axis x = 0, every 2 cm over z in [-3, 3]). Returns RC_OK or a code. */
int32_t rc_scn_write_terrain(const rc_scn_case* sc, FILE* f);

/* Runs one case; returns RC_OK or an error code (result->error too). */
int32_t rc_scn_run(const rc_scn_env* env, const rc_scn_case* sc, rc_scn_result* out, rc_scn_frame_fn fn, void* user);
/* Writes one case's JSON object (no trailing comma). Wall-time measures are written only when
 * timings is 1 (so that a re-run that changes no verdict writes the same report). */
void rc_scn_write_json(FILE* f, const rc_scn_case* sc, const rc_scn_result* r, int32_t timings);

#endif
