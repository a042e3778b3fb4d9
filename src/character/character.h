/* A character: the humanoid's ODE bodies, joints and shapes, its kinematic/physics state, and
 * the PD drives (eq. 2). ODE types stay in src/character and src/world. */
#ifndef RC_CHARACTER_CHARACTER_H
#define RC_CHARACTER_CHARACTER_H

#include <ode/ode.h>

#include "character/humanoid.h"
#include "reaction/falling.h"
#include "reaction/getting_up.h"
#include "reaction/hit.h"
#include "reaction/foot_lock.h"
#include "reaction/stepping.h"
#include "reaction/sway.h"
#include "react_c.h"

typedef struct rc_world rc_world;
typedef struct rc_character rc_character;

/* What a geom belongs to, for the collision callback. */
#define RC_FOOT_FEEDBACK 12

typedef struct rc_geom_tag {
    rc_character* owner;     /* NULL for a shape of the world */
    int32_t body;
    struct rc_shape* shape;  /* the world's shape (owner NULL), else NULL */
} rc_geom_tag;

typedef struct rc_timed_force {
    int32_t body;
    float force[3];
    float local_point[3]; /* in the body frame, relative to its centre of mass */
    float remaining;      /* seconds of simulated time left */
} rc_timed_force;

/* The key of a cached pure function of a pose and the world's ground (controller.c). */
typedef struct rc_pose_key {
    rc_pose pose;
    uint64_t ground_version; /* rc_ground_version's */
    int32_t valid;
} rc_pose_key;

#define RC_MAX_TIMED_FORCES 32
#define RC_EVENT_QUEUE 256

struct rc_character {
    rc_world* world;
    int32_t index1;
    uint32_t generation;
    rc_character_def def;
    rc_params params;                /* as given (unscaled) */
    float kp[RC_JOINT_COUNT], kv[RC_JOINT_COUNT], max_torque[RC_JOINT_COUNT]; /* scaled */
    rc_humanoid_desc desc;
    dBodyID body[RC_BODY_COUNT];
    dGeomID geom[RC_BODY_COUNT];
    dGeomID leg_probe[6];           /* the leg shapes, unattached, for clearance queries */
    dJointID joint[RC_JOINT_COUNT];
    dJointID motor[RC_JOINT_COUNT]; /* eq. 2 drives */
    int32_t home_slot;              /* the world's slot whose ODE world is its own (-1: none) */
    dWorldID ode_world;             /* the ODE world its bodies and joints are in this substep */
    int32_t node;                   /* this substep's node in the world's touch groups */
    int32_t idle;                   /* this step: KINEMATIC with nothing that moves near; not
                                       simulated (rc_world_catch_up brings it up to date) */
    int32_t stale;                  /* sat out the last step: bodies and state not yet updated */
    int32_t stale_n;                /* that step's substeps */
    int64_t stale_substep;          /* the world's index of that step's last substep */
    int32_t geoms_off;              /* its geoms are disabled (idle) */
    int32_t lod;                    /* rc_character_set_lod: 0 frozen, 1 every substep, k every k-th */
    int32_t run;                    /* simulated in this substep */
    int32_t ran_last;               /* was simulated in the last substep (its contact bookkeeping starts afresh) */
    rc_geom_tag tag[RC_BODY_COUNT];
    uint32_t no_collide[RC_BODY_COUNT]; /* bit b set: never collide with own body b */
    uint32_t start_overlap[RC_BODY_COUNT]; /* bit b set: overlapped own body b when physics took
                                              over; not solved until the two have parted */
    uint32_t overlap_seen[RC_BODY_COUNT];  /* those pairs still touching this substep */

    int32_t phase;
    int32_t dynamic;                 /* bodies are dynamic (REACTING, BLENDING or FALLEN) */
    /* rc_character_pose_to_bodies' cache: what a pose's rotations give (every body's rotation and
     * each joint's two rotated offsets), for the last root rotation and joint rotations it was
     * asked, joint by joint: a joint whose rotation and parent's rotation are those of the last
     * call is not worked out again. A pose that differs only in its root position (the same pose
     * aligned, shifted onto the ground, a crowd's animation carried along) then costs the
     * additions alone, and one whose legs a leg IK changed only the legs, bit for bit the same
     * result */
    struct {
        float root_rotation[4];
        float joint_rotations[RC_JOINT_COUNT][4];
        float rotation[RC_BODY_COUNT][4];
        float to_anchor[RC_JOINT_COUNT][3], to_child[RC_JOINT_COUNT][3];
        int32_t valid;
        /* the bodies' positions last placed from root_position with these rotations (placed) */
        float root_position[3], position[RC_BODY_COUNT][3];
        int32_t placed;
    } p2b;
    rc_pose target;                  /* the animation pose last set */
    /* the joint rotations it was set with, as given (target_in_valid: they passed the checks, and
     * target's are those normalised): the same ones again are not checked or normalised again */
    float target_in_joints[RC_JOINT_COUNT][4];
    int32_t target_in_valid;
    rc_transform target_bodies[RC_BODY_COUNT];
    rc_transform prev_bodies[RC_BODY_COUNT]; /* kinematic bodies at the start of this step */
    int32_t target_changed;
    float kin_lin[RC_BODY_COUNT][3], kin_ang[RC_BODY_COUNT][3]; /* the animation's velocities */
    float kin_implied_lin[RC_BODY_COUNT][3], kin_implied_ang[RC_BODY_COUNT][3]; /* what the last target
                                        change implied, jump or not (the next one is judged against it) */
    uint8_t kin_jumped[RC_BODY_COUNT]; /* the last target change was a jump for the body (its
                                        velocity was not taken) */
    uint8_t kin_agreed[RC_BODY_COUNT]; /* the last implied velocity agreed with the one before it */
    float hold[RC_JOINT_COUNT][2];   /* PD targets (radians per axis) */
    float hold_rate[RC_JOINT_COUNT][2]; /* and their rates (rad/s; 0 but for an upper-body hit, which
                                        follows the moving animation) */
    float carry_rate[RC_JOINT_COUNT][2]; /* a bare activation: the joints' rates it started with */
    float carry_left;                /* and the time left of their fade (s; 0: none) */
    float gain_scale;                /* 1 while reacting, params.fallen_gain_scale when FALLEN */
    float kv_mult[RC_JOINT_COUNT];   /* the controller's damping multiplier per joint (1 by default) */
    float gain_floor[RC_JOINT_COUNT]; /* the least gain scale per joint (0 by default; protective arms) */
    rc_fall_state fall;              /* FALLEN: the protective arms */
    rc_getup_state getup;            /* GETTING_UP: the motion it follows */
    rc_hit hit;                      /* KINEMATIC: an upper-body hit (reaction/hit.h) */
    uint32_t sim_bodies;             /* bodies simulated while the character is otherwise kinematic (an
                                        upper-body hit): rc_character_place leaves them alone */

    rc_timed_force forces[RC_MAX_TIMED_FORCES];
    int32_t force_count;

    rc_character_state state;
    uint32_t ground_contacts;        /* gathered by the collision callback this substep */
    int32_t legs_touching;           /* a left-leg body touched a right-leg body this substep */
    float kinematic_push;            /* largest contact depth from a dynamic body while kinematic */
    /* the feet's contact forces, measured by the solver (joint feedback on their contacts) */
    dJointFeedback foot_fb[2][RC_FOOT_FEEDBACK];
    float foot_fb_normal[2][RC_FOOT_FEEDBACK][3]; /* the contact normal, pointing into the foot */
    float foot_fb_mu[2][RC_FOOT_FEEDBACK];
    int8_t foot_fb_first[2][RC_FOOT_FEEDBACK];   /* 1: the foot is the joint's first body (f1) */
    int32_t foot_fb_count[2];
    dJointFeedback hip_fb[2];        /* the hips' drives: what each applied in the last substep */
    int32_t foot_fb_stamp;           /* the world substep the counts belong to */
    float foot_load[2];              /* normal contact force on each foot in the last substep (N) */
    float foot_grip[2];              /* sum of mu times normal force: the friction it could give (N) */
    rc_character_state_ext state_ext; /* the state's fields added since 0.1 (rc_character_get_state_ext) */

    /* the reaction (src/reaction) */
    rc_step_state step;
    float step_time;                 /* time in the current step phase (s) */
    float reaction_time;             /* time since the reaction (or the last force) began (s) */
    int32_t want_fall;               /* the stepping controller gave up */
    float rest_time;                 /* FALLEN: how long every body has been nearly still (s) */
    float rest_v[RC_BODY_COUNT][3];  /* FALLEN: each body's velocity, smoothed over 0.1 s (m/s) */
    float rest_w[RC_BODY_COUNT][3];  /* and its angular velocity (rad/s) */
    int32_t blend_start;             /* the stepping controller asks to hand back */
    float blend_elapsed;
    float align_yaw;                 /* the kinematic motion re-aligned after a recovery */
    float align_pos[3];
    rc_pose aligned;                 /* the target with the alignment applied */
    float ground_offset;             /* KINEMATIC/BLENDING: the vertical shift that stands the animation's
                                        planted feet on the ground (m) */
    float foot_lift[2];              /* then each foot raised (or lowered) by leg IK: a planted foot onto
                                        the ground, a swinging one above it (m) */
    struct { float x, z, from, y, n[3]; } ground_memo[8]; /* this substep's ground queries (reaction/ground.c) */
    int32_t ground_memo_count;
    int64_t ground_memo_substep;
    uint64_t ground_memo_version;
    rc_pose_key shift_key;           /* the aligned pose the ground shift's lowest planted foot was worked out for */
    float shift_lowest;
    rc_pose_key lift_key;            /* the shifted pose the feet's wanted lifts were last worked out for */
    float lift_want[2], lift_tilt[2][4]; /* what they were */
    float foot_tilt[2][4];           /* and a planted foot turned onto the ground under it where that is not
                                        level (the shortest rotation from +Y to its normal; 0 or identity: none) */
    rc_pose target_cache;            /* rc_controller_target_pose(), while target_cache_valid */
    int32_t target_cache_valid;
    rc_foot_locks locks;             /* planted feet held through the hand-back and after it */
    rc_sway sway;                    /* a push the moving animation absorbs */
    float kin_com_vel[3];            /* the kinematic motion's COM velocity */
    float kin_speeds[3];             /* its horizontal speed over the last three frames (m/s) */
    float kin_com_implied[3];        /* the last frame's own COM difference over dt, jump or not */
    float kin_stale_time;            /* time since the target last changed (s) */
    float kin_reference_com[3]; /* the kinematic bodies' mass centre last step (for it) */
    int32_t kin_reference_valid;

    rc_event events[RC_EVENT_QUEUE];
    int32_t event_head, event_count;
};

/* Creation and teardown (the world's ODE objects must exist). Writes a message on failure. */
int32_t rc_character_build(rc_character* c, rc_world* w, const rc_character_def* def);
void rc_character_teardown(rc_character* c);

/* Forward kinematics of a pose into body transforms (the bind geometry of the character). */
void rc_character_pose_to_bodies(const rc_character* c, const rc_pose* pose, rc_transform out[RC_BODY_COUNT]);
/* The same for the bodies from the pelvis down to `body` only (a leg's, for the leg IK), to the
 * same bits; the other entries of out are left as they were. */
void rc_character_pose_to_chain(const rc_character* c, const rc_pose* pose, int32_t body, rc_transform out[RC_BODY_COUNT]);
/* One link of that chain: out[child of joint j] from out[parent of j] and the pose's rotation of j,
 * to the same bits as rc_character_pose_to_chain (a chain worked out again below a joint that
 * changed). */
void rc_character_pose_link(const rc_character* c, const rc_pose* pose, int32_t j, rc_transform out[RC_BODY_COUNT]);
/* The output pose read from the simulated bodies: joint rotations from the joints' angles. */
void rc_character_bodies_to_pose(const rc_character* c, rc_pose* out);
/* Places the bodies (kinematic or dynamic) at transforms with given velocities (NULL: zero). */
void rc_character_place(rc_character* c, const rc_transform t[RC_BODY_COUNT], const float (*lin)[3],
                        const float (*ang)[3]);
void rc_character_read_bodies(const rc_character* c, rc_transform out[RC_BODY_COUNT]);
/* The lowest point (world y) of a foot's box at transform t. */
float rc_character_sole_y(const rc_character* c, const rc_transform* t, int32_t foot);
/* Bodies a and b are one of each leg (thigh, shin or foot, left against right). */
static inline int rc_legs_pair(int32_t a, int32_t b)
{
    const uint32_t left = (1u << RC_BODY_L_THIGH) | (1u << RC_BODY_L_SHIN) | (1u << RC_BODY_L_FOOT);
    const uint32_t right = (1u << RC_BODY_R_THIGH) | (1u << RC_BODY_R_SHIN) | (1u << RC_BODY_R_FOOT);
    return ((left >> a & 1u) && (right >> b & 1u)) || ((right >> a & 1u) && (left >> b & 1u));
}
/* Marks the pairs of the character's own bodies that overlap where the bodies are now (a pose
 * whose arms pass through the trunk): the world does not solve them until they have parted, so
 * physics taking over does not throw them apart. Pairs of a left-leg and a right-leg body are
 * left out (those contacts keep the legs from crossing; leg clearance puts them apart). */
void rc_character_mark_overlaps(rc_character* c);
void rc_character_set_dynamic(rc_character* c, int dynamic);
/* One body only (an upper-body hit's); rc_character_set_dynamic sets them all and the phase's flag. */
void rc_character_set_body_dynamic(rc_character* c, int32_t body, int dynamic);
/* Joint angle per axis of the simulated joint (dof 1: [1] = 0) and its rate. */
void rc_character_joint_angles(const rc_character* c, int32_t j, float angle[2], float rate[2]);
/* Clamps PD targets to the joint limits. */
void rc_character_clamp_to_limits(const rc_character* c, int32_t j, float a[2]);
/* The target pose's joint angles, projected onto each joint's DOF and clamped (for holding). */
void rc_character_pose_angles(const rc_character* c, const rc_pose* pose, float out[RC_JOINT_COUNT][2]);
/* The other way: each joint's rotation from its per-axis angles (e.g. the PD targets). */
void rc_character_angles_to_rotations(const rc_character* c, const float a[RC_JOINT_COUNT][2], float out[RC_JOINT_COUNT][4]);

/* eq. 2 drives toward c->hold for this substep (set on the joint motors before the ODE step). */
void rc_character_apply_pd(rc_character* c, float dt);
/* After rc_character_apply_pd: joint j's drive also applies torque (world, N*m) to its child body
 * and the opposite to its parent, this substep: the part about the drive's axes goes in through
 * its target rate (torque / D), so the drive's torque cap holds the sum. */
void rc_character_drive_add_torque(rc_character* c, int32_t j, const float torque[3], float dt);
/* Drives off (kinematic bodies need none). */
void rc_character_release_drives(rc_character* c);
/* Whole-body measures. */
void rc_character_com(const rc_character* c, float com[3], float vel[3]);
float rc_character_tilt(const rc_character* c);
float rc_character_heading(const rc_character* c);
int rc_character_is_finite(const rc_character* c);
void rc_character_push_event(rc_character* c, int32_t type, int32_t value, const float pos[3]);
void rc_character_recompute_gains(rc_character* c);
/* Recomputes c->aligned from c->target and the alignment. */
void rc_character_update_aligned(rc_character* c);

/* The deepest overlap between a left-leg and a right-leg shape (thigh, shin, foot), each grown
 * by half of margin (m), with the legs' bodies at the given transforms. depth is 0 when every
 * left/right pair is at least margin apart. Moving the left body along normal by depth (or the
 * right one against it) would separate them. */
typedef struct rc_leg_overlap {
    float depth;
    float point[3];
    float normal[3];
    int32_t left_body, right_body;
} rc_leg_overlap;
void rc_character_leg_overlap(rc_character* c, const rc_transform t[RC_BODY_COUNT], float margin, rc_leg_overlap* out);

/* Body access for the reaction controller (which calls no ODE function itself). */
void rc_body_pos(const rc_character* c, int32_t body, float out[3]);
void rc_body_vel(const rc_character* c, int32_t body, float out[3]);
void rc_body_rot(const rc_character* c, int32_t body, float out[4]);
void rc_body_angvel(const rc_character* c, int32_t body, float out[3]);
/* The world position of a point given in the body's bind-pose frame offset from its centre. */
void rc_body_point(const rc_character* c, int32_t body, const float local[3], float out[3]);
void rc_body_add_force(rc_character* c, int32_t body, const float f[3]);
void rc_body_add_torque(rc_character* c, int32_t body, const float t[3]);
/* A virtual force f at the world point p on body `tip`, made by joint torques alone (Jacobian
 * transpose): every joint on the path from `tip` to `base` turns the body on the tip's side by
 * (p - anchor) x f and the body on the base's side by the opposite. With the base braced (a foot
 * on the ground) the tip feels f; the whole character gains no momentum from it. */
void rc_character_virtual_force(rc_character* c, int32_t tip, int32_t base, const float p[3], const float f[3]);
/* A torque on `body` and the opposite one on `against` (internal: no momentum from outside). */
void rc_character_torque_pair(rc_character* c, int32_t body, int32_t against, const float t[3]);

#endif
