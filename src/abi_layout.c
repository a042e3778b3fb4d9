/* The ABI's layout, asserted at compile time and reported at run time so the C# and Python
 * bindings can check their mirrors of every struct against the library they load. */
#include <stddef.h>
#include <string.h>

#include "react_c.h"

_Static_assert(sizeof(float) == 4 && sizeof(int32_t) == 4 && sizeof(double) == 8, "ABI scalars");
_Static_assert(sizeof(rc_world_id) == 8 && sizeof(rc_character_id) == 8 && sizeof(rc_motion_id) == 8, "handles");
_Static_assert(sizeof(rc_transform) == 28, "rc_transform");
_Static_assert(sizeof(rc_pose) == 4 * (3 + 4 + 4 * RC_JOINT_COUNT + 2), "rc_pose");
_Static_assert(offsetof(rc_pose, foot_contact) == 4 * (3 + 4 + 4 * RC_JOINT_COUNT), "rc_pose.foot_contact");
#define RC_PTR_ALIGN(n) (((n) + sizeof(void*) - 1) / sizeof(void*) * sizeof(void*))
_Static_assert(offsetof(rc_world_def, enqueue_task) == RC_PTR_ALIGN(4 * 19) &&
                   sizeof(rc_world_def) == RC_PTR_ALIGN(4 * 19) + 3 * sizeof(void*), "rc_world_def");
_Static_assert(sizeof(rc_shape_id) == 8 && sizeof(rc_ray_hit) == 4 * 7 + 8 + 8 + 4, "rc_shape_id, rc_ray_hit");
_Static_assert(sizeof(rc_contact_event) == 4 * (2 + 1 + 2 + 2 + 1 + 3 + 3 + 1), "rc_contact_event");
_Static_assert(sizeof(rc_proportions) == 4 * 16, "rc_proportions");
_Static_assert(sizeof(rc_params) == 4 * (1 + 3 * RC_JOINT_COUNT + 31), "rc_params");
_Static_assert(offsetof(rc_character_def, params) == 4 * (3 + 16 + 3 + 1 + 2 + 2), "rc_character_def.params");
_Static_assert(sizeof(rc_character_def) == offsetof(rc_character_def, params) + sizeof(rc_params), "rc_character_def");
_Static_assert(sizeof(rc_assist) == 4 * 14, "rc_assist");
_Static_assert(sizeof(rc_character_state) == 4 * (4 + 3 + 3 + 3 + 3 + 2 + 1 + 14 + 4 + 4 + 1 + 1), "rc_character_state");
_Static_assert(sizeof(rc_character_state_ext) == 4 * (1 + 1 + 3 + 2 + 3 + 1 + 1 + 1 + 1 + 1 + 1 + 1), "rc_character_state_ext");
_Static_assert(sizeof(rc_event) == 32 && offsetof(rc_event, time) == 8, "rc_event");

typedef struct field { const char* s; const char* f; int32_t off; } field;
#define F(S, M) {#S, #M, (int32_t)offsetof(S, M)}

static const field k_fields[] = {
    F(rc_world_id, index1), F(rc_world_id, generation),
    F(rc_character_id, index1), F(rc_character_id, generation),
    F(rc_motion_id, index1), F(rc_motion_id, generation),
    F(rc_transform, position), F(rc_transform, rotation),
    F(rc_pose, root_position), F(rc_pose, root_rotation), F(rc_pose, joint_rotations), F(rc_pose, foot_contact),
    F(rc_world_def, struct_size), F(rc_world_def, gravity), F(rc_world_def, ground_enabled),
    F(rc_world_def, ground_height), F(rc_world_def, ground_friction), F(rc_world_def, substep),
    F(rc_world_def, max_substeps), F(rc_world_def, solver_iterations), F(rc_world_def, solver_sor),
    F(rc_world_def, erp), F(rc_world_def, cfm), F(rc_world_def, contact_erp), F(rc_world_def, contact_cfm),
    F(rc_world_def, seed), F(rc_world_def, thread_count), F(rc_world_def, character_collide_mask),
    F(rc_world_def, contact_event_impulse), F(rc_world_def, enqueue_task), F(rc_world_def, finish_task),
    F(rc_world_def, user_task_context),
    F(rc_shape_id, index1), F(rc_shape_id, generation),
    F(rc_shape_def, struct_size), F(rc_shape_def, type), F(rc_shape_def, position), F(rc_shape_def, rotation),
    F(rc_shape_def, friction), F(rc_shape_def, layer), F(rc_shape_def, collide_mask), F(rc_shape_def, kinematic),
    F(rc_shape_def, half_extents), F(rc_shape_def, radius), F(rc_shape_def, half_height), F(rc_shape_def, normal),
    F(rc_shape_def, offset), F(rc_shape_def, heights), F(rc_shape_def, count_x), F(rc_shape_def, count_z),
    F(rc_shape_def, cell_size_x), F(rc_shape_def, cell_size_z), F(rc_shape_def, vertices), F(rc_shape_def, indices),
    F(rc_shape_def, vertex_count), F(rc_shape_def, index_count),
    F(rc_ray_hit, position), F(rc_ray_hit, normal), F(rc_ray_hit, distance), F(rc_ray_hit, shape),
    F(rc_ray_hit, character), F(rc_ray_hit, body),
    F(rc_contact_event, character), F(rc_contact_event, body), F(rc_contact_event, other_shape),
    F(rc_contact_event, other_character), F(rc_contact_event, other_body), F(rc_contact_event, position),
    F(rc_contact_event, normal), F(rc_contact_event, impulse),
    F(rc_proportions, pelvis_height), F(rc_proportions, hip_width), F(rc_proportions, thigh),
    F(rc_proportions, shin), F(rc_proportions, ankle_height), F(rc_proportions, foot_length),
    F(rc_proportions, foot_width), F(rc_proportions, heel), F(rc_proportions, abdomen), F(rc_proportions, chest),
    F(rc_proportions, neck_head), F(rc_proportions, shoulder_width), F(rc_proportions, shoulder_drop),
    F(rc_proportions, upper_arm), F(rc_proportions, forearm), F(rc_proportions, pelvis_depth),
    F(rc_params, struct_size), F(rc_params, kp), F(rc_params, kv), F(rc_params, max_torque),
    F(rc_params, fall_tilt), F(rc_params, fallen_gain_scale), F(rc_params, c_f), F(rc_params, c_v),
    F(rc_params, c_d), F(rc_params, phi_max), F(rc_params, tau_max), F(rc_params, lift_time),
    F(rc_params, lift_hip), F(rc_params, lift_knee), F(rc_params, place_time), F(rc_params, foot_force_rate),
    F(rc_params, foot_force_max), F(rc_params, head_force_gain), F(rc_params, head_force_max),
    F(rc_params, pin_force_max), F(rc_params, balanced_speed), F(rc_params, blend_time), F(rc_params, max_steps),
    F(rc_params, placement), F(rc_params, capture_margin), F(rc_params, handback_speed), F(rc_params, step_delay), F(rc_params, leg_clearance),
    F(rc_params, ground_feet), F(rc_params, foot_locks), F(rc_params, absorb_limit), F(rc_params, torque_only), F(rc_params, protective_arms), F(rc_params, upper_body_hits), F(rc_params, stance_hip_balance),
    F(rc_character_def, struct_size), F(rc_character_def, height), F(rc_character_def, mass),
    F(rc_character_def, proportions), F(rc_character_def, position), F(rc_character_def, heading),
    F(rc_character_def, foot_friction), F(rc_character_def, body_friction), F(rc_character_def, self_collision),
    F(rc_character_def, user_data), F(rc_character_def, params),
    F(rc_assist, head_force), F(rc_assist, foot_force), F(rc_assist, pin_force), F(rc_assist, yaw_torque),
    F(rc_assist, peak_head), F(rc_assist, peak_foot), F(rc_assist, peak_pin), F(rc_assist, peak_yaw),
    F(rc_character_state, phase), F(rc_character_state, step_phase), F(rc_character_state, stepping_leg),
    F(rc_character_state, step_count), F(rc_character_state, com), F(rc_character_state, com_velocity),
    F(rc_character_state, foot_target), F(rc_character_state, tilt), F(rc_character_state, heading),
    F(rc_character_state, phase_time), F(rc_character_state, foot_contact), F(rc_character_state, ground_contacts),
    F(rc_character_state, assist), F(rc_character_state, root_offset), F(rc_character_state, root_yaw_offset),
    F(rc_character_state, assist_impulse), F(rc_character_state, legs_touching), F(rc_character_state, last_step_length),
    F(rc_character_state_ext, struct_size), F(rc_character_state_ext, absorbing), F(rc_character_state_ext, sway_offset),
    F(rc_character_state_ext, foot_load), F(rc_character_state_ext, helper_momentum),
    F(rc_character_state_ext, helper_yaw_momentum), F(rc_character_state_ext, pin_friction_ratio),
    F(rc_character_state_ext, lying), F(rc_character_state_ext, lying_heading), F(rc_character_state_ext, get_up_progress),
    F(rc_character_state_ext, get_up_force), F(rc_character_state_ext, hit_bodies),
    F(rc_event, type), F(rc_event, value), F(rc_event, time), F(rc_event, position), F(rc_event, pad_),
    F(rc_contact_def, struct_size), F(rc_contact_def, height_on), F(rc_contact_def, height_off),
    F(rc_contact_def, speed_on), F(rc_contact_def, speed_off), F(rc_contact_def, min_frames),
    F(rc_motion_load_def, struct_size), F(rc_motion_load_def, scale), F(rc_motion_load_def, first_frame),
    F(rc_motion_load_def, contact),
    F(rc_retarget_error, joint_error), F(rc_retarget_error, mean_error), F(rc_retarget_error, max_error),
    F(rc_retarget_error, worst_joint),
};

static const struct { const char* s; int32_t size; } k_sizes[] = {
    {"rc_world_id", sizeof(rc_world_id)}, {"rc_character_id", sizeof(rc_character_id)},
    {"rc_motion_id", sizeof(rc_motion_id)}, {"rc_transform", sizeof(rc_transform)},
    {"rc_pose", sizeof(rc_pose)}, {"rc_world_def", sizeof(rc_world_def)},
    {"rc_proportions", sizeof(rc_proportions)}, {"rc_params", sizeof(rc_params)},
    {"rc_character_def", sizeof(rc_character_def)}, {"rc_assist", sizeof(rc_assist)},
    {"rc_character_state", sizeof(rc_character_state)}, {"rc_character_state_ext", sizeof(rc_character_state_ext)},
    {"rc_event", sizeof(rc_event)},
    {"rc_contact_def", sizeof(rc_contact_def)}, {"rc_motion_load_def", sizeof(rc_motion_load_def)},
    {"rc_retarget_error", sizeof(rc_retarget_error)},
    {"rc_shape_id", sizeof(rc_shape_id)}, {"rc_shape_def", sizeof(rc_shape_def)},
    {"rc_ray_hit", sizeof(rc_ray_hit)}, {"rc_contact_event", sizeof(rc_contact_event)},
};

RC_API int32_t rc_struct_size(const char* struct_name)
{
    if (!struct_name) return -1;
    for (size_t i = 0; i < sizeof k_sizes / sizeof k_sizes[0]; ++i)
        if (strcmp(k_sizes[i].s, struct_name) == 0) return k_sizes[i].size;
    return -1;
}

RC_API int32_t rc_struct_offset(const char* struct_name, const char* field_name)
{
    if (!struct_name || !field_name) return -1;
    for (size_t i = 0; i < sizeof k_fields / sizeof k_fields[0]; ++i)
        if (strcmp(k_fields[i].s, struct_name) == 0 && strcmp(k_fields[i].f, field_name) == 0) return k_fields[i].off;
    return -1;
}
