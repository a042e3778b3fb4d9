/* react_c motion: BVH clips, sampling, foot contacts, retargeting onto the ragdoll, recording.
 *
 * Included by react_c.h; the conventions at the top of react_c.h apply to everything here.
 * A motion is a source skeleton (a BVH hierarchy) with frames of channel values. Lengths are held
 * in metres (the load scale converts), angles in degrees exactly as the file has them.
 *  - Channels of a joint apply in their listed order: "Zrotation Yrotation Xrotation" is the local
 *    rotation Rz * Ry * Rx. A joint's local translation is its OFFSET, with each position channel
 *    it has replacing that axis (so a root's position channels are its position in its parent
 *    space, as Blender and MotionBuilder read them).
 *  - The source skeleton must be Y up (BVH's convention); its bind pose is every channel zero.
 *  - Threads: motion calls are serialised by a process-wide lock; any thread may use any motion.
 */
#ifndef REACT_C_MOTION_H
#define REACT_C_MOTION_H

#include "react_c.h"

#ifdef __cplusplus
extern "C" {
#endif

/* ---------------------------------------------------------------------------------------------
 * Constants
 * ------------------------------------------------------------------------------------------- */

#define RC_CHANNEL_XPOSITION 0
#define RC_CHANNEL_YPOSITION 1
#define RC_CHANNEL_ZPOSITION 2
#define RC_CHANNEL_XROTATION 3
#define RC_CHANNEL_YROTATION 4
#define RC_CHANNEL_ZROTATION 5

#define RC_LOOP_NONE 0    ///< t is clamped to [0, (frames - 1) * frame_time]
#define RC_LOOP_WRAP 1    ///< t wraps with period frames * frame_time; the last frame blends into the first
#define RC_LOOP_ADVANCE 2 ///< as WRAP, and the root's horizontal travel accumulates each cycle (walks)

#define RC_SKELETON_UNKNOWN 0 ///< no known naming convention matched; map the bodies yourself
#define RC_SKELETON_CMU 1     ///< CMU / cgspeed BVH: Hips, LowerBack, Spine, Spine1, LeftUpLeg, LeftArm, ...
#define RC_SKELETON_MIXAMO 2  ///< Mixamo: [mixamorig:]Hips, Spine, Spine1, Spine2, LeftUpLeg, LeftArm, ...
#define RC_SKELETON_UNITY 3   ///< Unity Humanoid: Hips, Spine, Chest, UpperChest, LeftUpperLeg, LeftUpperArm, ...
#define RC_SKELETON_CUSTOM 4  ///< a mapping the caller changed with rc_motion_map_body()
#define RC_SKELETON_BIPED 5   ///< 3ds Max Biped (Bip01 Pelvis, Bip01 L Thigh, ...) or Biovision-style names
                              ///  (Hips, LeftHip, LeftKnee, LeftAnkle, Chest, LeftShoulder, LeftElbow, ...)
#define RC_SKELETON_UNREAL 6  ///< the Unreal mannequin: pelvis, spine_01..03, thigh_l, calf_l, upperarm_l, ...
#define RC_SKELETON_GUESSED 7 ///< no convention matched: mapped from the words of the joint names (left/
                              ///  right, thigh, calf, foot, arm, forearm, hand, ...) and the hierarchy

/// Mapping slots beyond the 14 bodies (RC_BODY_* are slots 0..13): helper joints the retarget uses.
#define RC_MOTION_SLOT_LEFT_HAND 14  ///< left wrist: the forearm's far end
#define RC_MOTION_SLOT_RIGHT_HAND 15 ///< right wrist
#define RC_MOTION_SLOT_LEFT_TOE 16   ///< left ball of the foot: contacts and the foot's direction
#define RC_MOTION_SLOT_RIGHT_TOE 17  ///< right ball of the foot
#define RC_MOTION_SLOT_NECK 18       ///< base of the neck
#define RC_MOTION_SLOT_COUNT 19

#define RC_MOTION_MAX_JOINTS 1024   ///< larger hierarchies are rejected (RC_ERR_PARSE)
#define RC_MOTION_MAX_DEPTH 128     ///< deeper JOINT nesting is rejected (RC_ERR_PARSE)
#define RC_MOTION_MAX_FRAMES 10000000 ///< larger 'Frames:' counts are rejected (RC_ERR_PARSE)
#define RC_MOTION_MAX_VALUES 268435456 ///< frames x channels beyond this are rejected (1 GiB of floats)
#define RC_MOTION_MAX_FILE_BYTES 1073741824 ///< files (and memory texts) larger than 1 GiB are refused
                                            ///  before they are read (RC_ERR_IO / RC_ERR_INVALID_ARGUMENT)
#define RC_MOTION_MAX_LENGTH 1.0e6f   ///< m: an OFFSET, End Site or position channel beyond +-1e6 m
                                      ///  (after the load scale) is rejected
#define RC_MOTION_MAX_ANGLE 1.0e6f    ///< degrees: a rotation channel beyond +-1e6 deg is rejected
#define RC_MOTION_MIN_FRAME_TIME 1.0e-5f ///< s: 'Frame Time:' and recording frame times are in
                                         ///  [1e-5, 60] s (100 kHz down to one frame a minute)
#define RC_MOTION_MAX_TIME 1.0e9      ///< s: sampling times beyond +-1e9 s are rejected

/* ---------------------------------------------------------------------------------------------
 * Loading, saving, lifetime
 * ------------------------------------------------------------------------------------------- */

/// Foot-contact detection (METHOD.md section 4). A foot's contact starts when its ankle or toe joint
/// is within height_on of that joint's resting height (the 5th percentile of its height over the
/// clip) and slower than speed_on; it ends when neither joint is within height_off and slower than
/// speed_off. Runs shorter than min_frames are merged into their neighbours.
typedef struct rc_contact_def {
    uint32_t struct_size; ///< sizeof(rc_contact_def), set by rc_default_contact_def()
    float height_on;      ///< m, in [0, 1]; default 0.035
    float height_off;     ///< m, in [height_on, 1]; default 0.06
    float speed_on;       ///< m/s, in [0, 100]; default 1.0
    float speed_off;      ///< m/s, in [speed_on, 100]; default 1.4
    int32_t min_frames;   ///< frames, in [1, 1000]; default 3
} rc_contact_def;

RC_API rc_contact_def rc_default_contact_def(void);

typedef struct rc_motion_load_def {
    uint32_t struct_size;   ///< sizeof(rc_motion_load_def), set by rc_default_motion_load_def()
    float scale;            ///< metres per file length unit, in [1e-6, 1e6]; default 1 (CMU: 0.056444)
    int32_t first_frame;    ///< frames dropped from the start, >= 0; default 0. CMU/cgspeed files start
                            ///  with a T-pose reference frame: pass 1 (see rc_motion_has_reference_frame)
    rc_contact_def contact; ///< contact detection run at load; default rc_default_contact_def()
} rc_motion_load_def;

RC_API rc_motion_load_def rc_default_motion_load_def(void);

/// Loads a BVH file. Nullable: def (NULL = defaults). The skeleton mapping is auto-detected and the
/// foot contacts computed. RC_ERR_IO if the file cannot be read; RC_ERR_PARSE (line number in
/// rc_last_error) for malformed text: missing HIERARCHY/MOTION, a second ROOT, bad CHANNELS, non-
/// numbers, truncated or extra frame data, counts or nesting beyond RC_MOTION_MAX_*.
RC_API int32_t rc_motion_load_bvh(const char* path, const rc_motion_load_def* def, rc_motion_id* out_motion);
/// Loads BVH text from memory: length bytes at data (need not be NUL-terminated; length in
/// [1, INT32_MAX]). Otherwise as rc_motion_load_bvh.
RC_API int32_t rc_motion_load_bvh_memory(const char* data, int32_t length, const rc_motion_load_def* def,
                                         rc_motion_id* out_motion);
/// Writes the motion as BVH text (Y up; opens in Blender). Lengths are divided by scale (1 = metres;
/// the load scale gives the original units), in [1e-6, 1e6] (the load range). Values print with 9 significant digits,
/// so a reload gives the same floats.
RC_API int32_t rc_motion_save_bvh(rc_motion_id motion, const char* path, float scale);
/// The BVH text into a caller buffer. *out_length (required) receives the text length without the
/// NUL. Size query: capacity 0 (buffer Nullable then). RC_ERR_BUFFER_TOO_SMALL if capacity <=
/// length (the text and its NUL do not fit).
RC_API int32_t rc_motion_save_bvh_memory(rc_motion_id motion, float scale, char* buffer, int32_t capacity,
                                         int32_t* out_length);
RC_API int32_t rc_motion_destroy(rc_motion_id motion);
/// 1 if the handle names a live motion, else 0.
RC_API int32_t rc_motion_is_valid(rc_motion_id motion);

/* ---------------------------------------------------------------------------------------------
 * Clip information and raw data
 * ------------------------------------------------------------------------------------------- */

RC_API int32_t rc_motion_get_frame_count(rc_motion_id motion, int32_t* out_count);
/// Seconds per frame (> 0).
RC_API int32_t rc_motion_get_frame_time(rc_motion_id motion, float* out_seconds);
/// frames * frame_time (s): the loop period. The last frame is at duration - frame_time.
RC_API int32_t rc_motion_get_duration(rc_motion_id motion, float* out_seconds);
RC_API int32_t rc_motion_get_joint_count(rc_motion_id motion, int32_t* out_count);
/// Values per frame (the sum of the joints' CHANNELS counts).
RC_API int32_t rc_motion_get_channel_count(rc_motion_id motion, int32_t* out_count);
/// 1 in *out_flag if frame 0 looks like the cgspeed T-pose reference frame that CMU BVH files start
/// with (every rotation a whole number of degrees while frame 1's are not), else 0. Such a frame is
/// not captured motion: drop it (load_def.first_frame = 1 or rc_motion_drop_frames).
RC_API int32_t rc_motion_has_reference_frame(rc_motion_id motion, int32_t* out_flag);
/// Removes count frames starting at first (count in [0, frames - first]); contacts go with them.
RC_API int32_t rc_motion_drop_frames(rc_motion_id motion, int32_t first, int32_t count);

/// A joint's name into a caller buffer (NUL-terminated). *out_length (Nullable) receives its
/// length. Size query: capacity 0 (buffer Nullable then) returns RC_OK with only *out_length.
/// RC_ERR_BUFFER_TOO_SMALL if 0 < capacity <= length.
RC_API int32_t rc_motion_get_joint_name(rc_motion_id motion, int32_t joint, char* buffer, int32_t capacity,
                                        int32_t* out_length);
/// The joint index for a name (exact, else case-insensitive ignoring a "namespace:" prefix).
/// RC_ERR_UNKNOWN_NAME if none.
RC_API int32_t rc_motion_find_joint(rc_motion_id motion, const char* name, int32_t* out_joint);
/// The parent joint (-1 for the root). Parents always precede children.
RC_API int32_t rc_motion_get_joint_parent(rc_motion_id motion, int32_t joint, int32_t* out_parent);
/// The joint's OFFSET (m) from its parent, in the parent's frame.
RC_API int32_t rc_motion_get_joint_offset(rc_motion_id motion, int32_t joint, float out_offset[3]);
/// The joint's channels: out_types (Nullable, room for 6) receives RC_CHANNEL_* in file order,
/// *out_count their number (0..6), *out_first (Nullable) the index of its first value in a frame.
RC_API int32_t rc_motion_get_joint_channels(rc_motion_id motion, int32_t joint, int32_t* out_types,
                                            int32_t* out_count, int32_t* out_first);
/// One frame's raw channel values (metres, degrees). Size query: capacity 0 (out_values Nullable)
/// writes the channel count to *out_count.
RC_API int32_t rc_motion_get_frame(rc_motion_id motion, int32_t frame, float* out_values, int32_t capacity,
                                   int32_t* out_count);

/* ---------------------------------------------------------------------------------------------
 * Sampling
 * ------------------------------------------------------------------------------------------- */

/// Each source joint's local rotation (x, y, z, w; 4 floats per joint) and local translation (m; 3
/// floats per joint; Nullable) at time t (s), rotations slerped and translations lerped between the
/// two nearest frames. loop is RC_LOOP_*. capacity is in joints; size query as rc_motion_get_frame.
RC_API int32_t rc_motion_sample_joints(rc_motion_id motion, double t, int32_t loop, float* out_rotations,
                                       float* out_translations, int32_t capacity, int32_t* out_count);

/// How closely a retargeted pose follows the source (radians).
typedef struct rc_retarget_error {
    float joint_error[RC_JOINT_COUNT]; ///< angle between the joint's source rotation (relative to the
                                       ///  retargeted parent) and its projection onto the joint's DOF
                                       ///  clamped to Table 1 limits. Knees and elbows: against the
                                       ///  source's lower bone relative to its upper bone (the turn of
                                       ///  the limb's plane is in the hip's / shoulder's error)
    float mean_error;                  ///< mean of joint_error
    float max_error;                   ///< largest joint_error
    int32_t worst_joint;               ///< RC_JOINT_* with max_error
} rc_retarget_error;

/// Samples the motion at time t (s) and retargets it to the ragdoll: root_position = the pelvis body
/// origin, root_rotation = the pelvis's world rotation, and per joint the child-relative-to-parent
/// rotation, projected onto its 1 or 2 DOF and clamped to Table 1. The limbs are aimed by their
/// ends: a knee (elbow) takes the source's bend, and the hip (shoulder) points the hip-to-ankle
/// (shoulder-to-wrist) line along the source's, so the feet and hands land where the source's do
/// (up to the difference in bone lengths) although the 2-DOF joints have no twist. The ragdoll is
/// the one set by rc_motion_set_target (default: fitted to the source). foot_contact comes from the contact flags
/// of the nearest frame. Nullable: out_error. RC_ERR_WRONG_STATE if the mapping is incomplete.
RC_API int32_t rc_motion_sample_pose(rc_motion_id motion, double t, int32_t loop, rc_pose* out_pose,
                                     rc_retarget_error* out_error);
/// Retargets every frame into a caller array: out_poses[i] is frame i (capacity in poses; size query
/// as rc_motion_get_frame). Nullable: out_errors (capacity entries).
RC_API int32_t rc_motion_get_poses(rc_motion_id motion, rc_pose* out_poses, rc_retarget_error* out_errors,
                                   int32_t capacity, int32_t* out_count);

/* ---------------------------------------------------------------------------------------------
 * Foot contacts
 * ------------------------------------------------------------------------------------------- */

/// Recomputes the contact flags (from the ankle and toe joints the mapping names; frames before a
/// detected reference frame take the flags of the first real frame). Nullable: def (defaults).
RC_API int32_t rc_motion_detect_contacts(rc_motion_id motion, const rc_contact_def* def);
/// A frame's flags: out_contact[RC_LEFT], [RC_RIGHT] = RC_CONTACT_ON / OFF (UNKNOWN if never computed).
RC_API int32_t rc_motion_get_contacts(rc_motion_id motion, int32_t frame, int32_t out_contact[2]);
/// Overrides a frame's flags (each RC_CONTACT_OFF, ON or UNKNOWN).
RC_API int32_t rc_motion_set_contacts(rc_motion_id motion, int32_t frame, const int32_t contact[2]);

/* ---------------------------------------------------------------------------------------------
 * Skeleton mapping and the fitted ragdoll
 * ------------------------------------------------------------------------------------------- */

/// The convention detected at load (RC_SKELETON_*), or RC_SKELETON_CUSTOM after an override. A
/// convention that maps every body wins; with none, the mapping is guessed (RC_SKELETON_GUESSED)
/// or left incomplete (RC_SKELETON_UNKNOWN: rc_motion_is_mapped says which body is missing).
RC_API int32_t rc_motion_get_skeleton_convention(rc_motion_id motion, int32_t* out_convention);
/// Sets the source joint that drives a mapping slot: a ragdoll body (RC_BODY_*) or an
/// RC_MOTION_SLOT_*. joint_name is matched as in rc_motion_find_joint; NULL or "" clears the slot.
/// RC_ERR_UNKNOWN_NAME if no joint has the name. The retarget is recomputed.
RC_API int32_t rc_motion_map_body(rc_motion_id motion, int32_t slot, const char* joint_name);
/// The joint a slot maps to, or -1 in *out_joint when unmapped.
RC_API int32_t rc_motion_get_body_joint(rc_motion_id motion, int32_t slot, int32_t* out_joint);
/// 1 in *out_ready if every body is mapped consistently (sampling poses works), else 0 and the
/// reason is in rc_last_error() (the call still returns RC_OK).
RC_API int32_t rc_motion_is_mapped(rc_motion_id motion, int32_t* out_ready);
/// Ragdoll proportions fitted to the source skeleton's bind offsets (so a 1.5 m or a 1.95 m
/// skeleton gets a matching ragdoll) and the height (m) they imply. pelvis_height equals
/// thigh + shin + ankle_height. Nullable: out_height. Use them in rc_character_def.proportions.
RC_API int32_t rc_motion_fit_proportions(rc_motion_id motion, rc_proportions* out, float* out_height);
/// The ragdoll that sampled poses are for: height (m, in [0.5, 3]) and proportions (Nullable; zero
/// fields derived from the height), or height 0 for the fitted ragdoll (the default). The root path
/// is scaled by the ratio of pelvis heights so that the feet stay on the ground.
RC_API int32_t rc_motion_set_target(rc_motion_id motion, float height, const rc_proportions* proportions);

/* ---------------------------------------------------------------------------------------------
 * Ragdoll poses back onto the source skeleton, and recording
 * ------------------------------------------------------------------------------------------- */

/// Maps a ragdoll pose (e.g. rc_character_get_pose) onto the source skeleton: each source joint's
/// local rotation (4 floats per joint; joints no body maps to get identity) and the root joint's
/// translation (m) into out_root_translation[3] (Nullable). capacity in joints; size query as
/// rc_motion_get_frame.
RC_API int32_t rc_motion_pose_to_joints(rc_motion_id motion, const rc_pose* pose, float* out_rotations,
                                        float* out_root_translation, int32_t capacity, int32_t* out_count);
/// The same as one frame of channel values (degrees, metres) in the skeleton's channel order.
RC_API int32_t rc_motion_pose_to_channels(rc_motion_id motion, const rc_pose* pose, float* out_values,
                                          int32_t capacity, int32_t* out_count);
/// Creates an empty motion on source's skeleton (same hierarchy, mapping and target ragdoll) with
/// frame_time seconds per frame (in (0, 60]), for recording.
RC_API int32_t rc_motion_create_recording(rc_motion_id source, float frame_time, rc_motion_id* out_motion);
/// Appends a ragdoll pose as one frame (mapped back as rc_motion_pose_to_channels; angles unwrapped
/// to follow the previous frame) with its foot_contact flags.
RC_API int32_t rc_motion_append_pose(rc_motion_id motion, const rc_pose* pose);
/// Appends one frame of raw channel values (channel count floats, finite).
RC_API int32_t rc_motion_append_frame(rc_motion_id motion, const float* values, int32_t count);

#ifdef __cplusplus
}
#endif

#endif /* REACT_C_MOTION_H */
