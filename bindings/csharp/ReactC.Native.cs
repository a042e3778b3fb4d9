// react_c for C#: the raw C ABI (react_c.h and react_c_motion.h), one to one.
//
// Struct and function names are the C names so that the tests can check every struct's layout
// and every export by name against the native library. Structs are blittable (no bool, no
// managed arrays): fixed-size C arrays are nested structs of explicit fields (Vec3, Quat, Int2,
// Float2, JointQuats, JointFloats) with indexers, so no `unsafe` code is needed (Unity: no "Allow
// unsafe code"). Conventions are the library's: right-handed, Y up, metres, quaternions
// (x, y, z, w). Unity is left-handed: convert at the edge with ReactC.Unity.UnityFrame.
//
// const char* results are static library storage: they are declared IntPtr and copied with
// Marshal.PtrToStringAnsi, never returned as string (the marshaller would free them).
using System;
using System.Runtime.InteropServices;

#if !UNITY_5_3_OR_NEWER
namespace AOT
{
    /// <summary>Marks a static method that native code calls back (IL2CPP/Mono AOT need it).
    /// Unity defines this attribute itself; this definition is for builds outside Unity.</summary>
    [AttributeUsage(AttributeTargets.Method)]
    public sealed class MonoPInvokeCallbackAttribute : Attribute
    {
        public MonoPInvokeCallbackAttribute(Type delegateType) { DelegateType = delegateType; }
        public Type DelegateType { get; private set; }
    }
}
#endif

namespace ReactC
{
    // ---------------------------------------------------------------------------------------
    // Fixed-size arrays as blittable structs
    // ---------------------------------------------------------------------------------------

    /// <summary>float[3]: a vector (x, y, z).</summary>
    [Serializable, StructLayout(LayoutKind.Sequential)]
    public struct Vec3
    {
        public float x, y, z;
        public Vec3(float x, float y, float z) { this.x = x; this.y = y; this.z = z; }
        public float this[int i]
        {
            get { switch (i) { case 0: return x; case 1: return y; case 2: return z; default: throw new IndexOutOfRangeException(); } }
            set { switch (i) { case 0: x = value; break; case 1: y = value; break; case 2: z = value; break; default: throw new IndexOutOfRangeException(); } }
        }
        public static Vec3 operator +(Vec3 a, Vec3 b) { return new Vec3(a.x + b.x, a.y + b.y, a.z + b.z); }
        public static Vec3 operator -(Vec3 a, Vec3 b) { return new Vec3(a.x - b.x, a.y - b.y, a.z - b.z); }
        public static Vec3 operator *(Vec3 a, float s) { return new Vec3(a.x * s, a.y * s, a.z * s); }
        public float Length { get { return (float)Math.Sqrt(x * x + y * y + z * z); } }
        public override string ToString() { return string.Format("({0:0.###}, {1:0.###}, {2:0.###})", x, y, z); }
    }

    /// <summary>float[4]: a quaternion (x, y, z, w).</summary>
    [Serializable, StructLayout(LayoutKind.Sequential)]
    public struct Quat
    {
        public float x, y, z, w;
        public Quat(float x, float y, float z, float w) { this.x = x; this.y = y; this.z = z; this.w = w; }
        public static Quat Identity { get { return new Quat(0, 0, 0, 1); } }
        public float this[int i]
        {
            get { switch (i) { case 0: return x; case 1: return y; case 2: return z; case 3: return w; default: throw new IndexOutOfRangeException(); } }
            set { switch (i) { case 0: x = value; break; case 1: y = value; break; case 2: z = value; break; case 3: w = value; break; default: throw new IndexOutOfRangeException(); } }
        }
        public override string ToString() { return string.Format("({0:0.###}, {1:0.###}, {2:0.###}, {3:0.###})", x, y, z, w); }
    }

    /// <summary>float[4] that is not a quaternion.</summary>
    [Serializable, StructLayout(LayoutKind.Sequential)]
    public struct Float4
    {
        public float v0, v1, v2, v3;
        public float this[int i]
        {
            get { switch (i) { case 0: return v0; case 1: return v1; case 2: return v2; case 3: return v3; default: throw new IndexOutOfRangeException(); } }
            set { switch (i) { case 0: v0 = value; break; case 1: v1 = value; break; case 2: v2 = value; break; case 3: v3 = value; break; default: throw new IndexOutOfRangeException(); } }
        }
    }

    /// <summary>int32_t[2] indexed by RC_LEFT (0) and RC_RIGHT (1).</summary>
    [Serializable, StructLayout(LayoutKind.Sequential)]
    public struct Int2
    {
        public int left, right;
        public Int2(int left, int right) { this.left = left; this.right = right; }
        public int this[int i]
        {
            get { switch (i) { case 0: return left; case 1: return right; default: throw new IndexOutOfRangeException(); } }
            set { switch (i) { case 0: left = value; break; case 1: right = value; break; default: throw new IndexOutOfRangeException(); } }
        }
    }

    /// <summary>float[2] indexed by RC_LEFT (0) and RC_RIGHT (1).</summary>
    [Serializable, StructLayout(LayoutKind.Sequential)]
    public struct Float2
    {
        public float left, right;
        public Float2(float left, float right) { this.left = left; this.right = right; }
        public float this[int i]
        {
            get { switch (i) { case 0: return left; case 1: return right; default: throw new IndexOutOfRangeException(); } }
            set { switch (i) { case 0: left = value; break; case 1: right = value; break; default: throw new IndexOutOfRangeException(); } }
        }
        public override string ToString() { return string.Format("({0:0.###}, {1:0.###})", left, right); }
    }

    /// <summary>float[RC_JOINT_COUNT][4]: one quaternion per joint (RC_JOINT_*).</summary>
    [Serializable, StructLayout(LayoutKind.Sequential)]
    public struct JointQuats
    {
        public Quat j0, j1, j2, j3, j4, j5, j6, j7, j8, j9, j10, j11, j12;
        public const int Length = RC.JOINT_COUNT;
        public Quat this[int i]
        {
            get
            {
                switch (i)
                {
                    case 0: return j0; case 1: return j1; case 2: return j2; case 3: return j3; case 4: return j4;
                    case 5: return j5; case 6: return j6; case 7: return j7; case 8: return j8; case 9: return j9;
                    case 10: return j10; case 11: return j11; case 12: return j12;
                    default: throw new IndexOutOfRangeException();
                }
            }
            set
            {
                switch (i)
                {
                    case 0: j0 = value; break; case 1: j1 = value; break; case 2: j2 = value; break; case 3: j3 = value; break;
                    case 4: j4 = value; break; case 5: j5 = value; break; case 6: j6 = value; break; case 7: j7 = value; break;
                    case 8: j8 = value; break; case 9: j9 = value; break; case 10: j10 = value; break; case 11: j11 = value; break;
                    case 12: j12 = value; break;
                    default: throw new IndexOutOfRangeException();
                }
            }
        }
    }

    /// <summary>float[RC_JOINT_COUNT]: one value per joint (RC_JOINT_*).</summary>
    [Serializable, StructLayout(LayoutKind.Sequential)]
    public struct JointFloats
    {
        public float j0, j1, j2, j3, j4, j5, j6, j7, j8, j9, j10, j11, j12;
        public const int Length = RC.JOINT_COUNT;
        public float this[int i]
        {
            get
            {
                switch (i)
                {
                    case 0: return j0; case 1: return j1; case 2: return j2; case 3: return j3; case 4: return j4;
                    case 5: return j5; case 6: return j6; case 7: return j7; case 8: return j8; case 9: return j9;
                    case 10: return j10; case 11: return j11; case 12: return j12;
                    default: throw new IndexOutOfRangeException();
                }
            }
            set
            {
                switch (i)
                {
                    case 0: j0 = value; break; case 1: j1 = value; break; case 2: j2 = value; break; case 3: j3 = value; break;
                    case 4: j4 = value; break; case 5: j5 = value; break; case 6: j6 = value; break; case 7: j7 = value; break;
                    case 8: j8 = value; break; case 9: j9 = value; break; case 10: j10 = value; break; case 11: j11 = value; break;
                    case 12: j12 = value; break;
                    default: throw new IndexOutOfRangeException();
                }
            }
        }
    }

    // ---------------------------------------------------------------------------------------
    // The public structs of react_c.h (C names and C field names)
    // ---------------------------------------------------------------------------------------

    /// <summary>A world handle; {0, 0} is null.</summary>
    [StructLayout(LayoutKind.Sequential)]
    public struct rc_world_id { public int index1; public uint generation; public bool IsNull { get { return index1 == 0; } } }

    /// <summary>A character handle; {0, 0} is null.</summary>
    [StructLayout(LayoutKind.Sequential)]
    public struct rc_character_id { public int index1; public uint generation; public bool IsNull { get { return index1 == 0; } } }

    /// <summary>A motion clip handle; {0, 0} is null.</summary>
    [StructLayout(LayoutKind.Sequential)]
    public struct rc_motion_id { public int index1; public uint generation; public bool IsNull { get { return index1 == 0; } } }

    /// <summary>A rigid transform: position (m) and rotation.</summary>
    [StructLayout(LayoutKind.Sequential)]
    public struct rc_transform { public Vec3 position; public Quat rotation; }

    /// <summary>The pose M(t): root placement and each joint's child-relative-to-parent rotation.</summary>
    [StructLayout(LayoutKind.Sequential)]
    public struct rc_pose
    {
        public Vec3 root_position;        // world position of the pelvis body's origin (m)
        public Quat root_rotation;        // world rotation of the pelvis
        public JointQuats joint_rotations; // per RC_JOINT_*
        public Int2 foot_contact;         // RC_CONTACT_* for [RC_LEFT], [RC_RIGHT]
    }

    [StructLayout(LayoutKind.Sequential)]
    public struct rc_world_def
    {
        public uint struct_size;
        public Vec3 gravity;
        public int ground_enabled;
        public float ground_height;
        public float ground_friction;
        public float substep;
        public int max_substeps;
        public int solver_iterations;
        public float solver_sor;
        public float erp;
        public float cfm;
        public float contact_erp;
        public float contact_cfm;
        public uint seed;
        public int thread_count;
        // appended in 0.2
        public uint character_collide_mask;
        public float contact_event_impulse;
        // appended in 0.3: the engine's job system (rc_enqueue_task_fn*, rc_finish_task_fn* and
        // their context; IntPtr.Zero: the built-in pool of thread_count - 1 threads)
        public IntPtr enqueue_task;
        public IntPtr finish_task;
        public IntPtr user_task_context;
    }

    /// <summary>A shape handle (world geometry); {0, 0} is null.</summary>
    [StructLayout(LayoutKind.Sequential)]
    public struct rc_shape_id { public int index1; public uint generation; public bool IsNull { get { return index1 == 0; } } }

    /// <summary>World geometry. heights, vertices and indices point at arrays the library copies
    /// in rc_world_add_shape (World.AddShape pins managed arrays for the call).</summary>
    [StructLayout(LayoutKind.Sequential)]
    public struct rc_shape_def
    {
        public uint struct_size;
        public int type;            // RC.SHAPE_*
        public Vec3 position;
        public Quat rotation;
        public float friction;
        public uint layer;
        public uint collide_mask;
        public int kinematic;
        public Vec3 half_extents;   // box
        public float radius;        // sphere, capsule
        public float half_height;   // capsule: half its cylinder part, along local Y
        public Vec3 normal;         // plane
        public float offset;        // plane
        public IntPtr heights;      // heightfield: count_x * count_z floats
        public int count_x;
        public int count_z;
        public float cell_size_x;
        public float cell_size_z;
        public IntPtr vertices;     // mesh: 3 floats per vertex
        public IntPtr indices;      // mesh: 3 int32 per triangle
        public int vertex_count;
        public int index_count;
    }

    [StructLayout(LayoutKind.Sequential)]
    public struct rc_ray_hit
    {
        public Vec3 position;
        public Vec3 normal;
        public float distance;
        public rc_shape_id shape;          // null unless a shape was hit
        public rc_character_id character;  // null unless a character's body was hit
        public int body;                   // RC.BODY_* or -1
    }

    [StructLayout(LayoutKind.Sequential)]
    public struct rc_contact_event
    {
        public rc_character_id character;
        public int body;
        public rc_shape_id other_shape;
        public rc_character_id other_character;
        public int other_body;
        public Vec3 position;
        public Vec3 normal;
        public float impulse;
    }

    [StructLayout(LayoutKind.Sequential)]
    public struct rc_proportions
    {
        public float pelvis_height, hip_width, thigh, shin, ankle_height, foot_length, foot_width, heel;
        public float abdomen, chest, neck_head, shoulder_width, shoulder_drop, upper_arm, forearm, pelvis_depth;
    }

    [StructLayout(LayoutKind.Sequential)]
    public struct rc_params
    {
        public uint struct_size;
        public JointFloats kp;
        public JointFloats kv;
        public JointFloats max_torque;
        public float fall_tilt;
        public float fallen_gain_scale;
        public float c_f;
        public float c_v;
        public float c_d;
        public float phi_max;
        public float tau_max;
        public float lift_time;
        public float lift_hip;
        public float lift_knee;
        public float place_time;
        public float foot_force_rate;
        public float foot_force_max;
        public float head_force_gain;
        public float head_force_max;
        public float pin_force_max;
        public float balanced_speed;
        public float blend_time;
        public int max_steps;
        public int placement;
        public float capture_margin;
        public float handback_speed;
        public float step_delay;
        public float leg_clearance;
        public int ground_feet;
        public int foot_locks;
        public float absorb_limit;
        // appended in 0.3
        public int torque_only;             // 1: no external helper force, only joint torques and contacts; default 0
        public int protective_arms;         // 1: once a fall is certain the arms reach toward the ground ahead of it; default 1
        public int upper_body_hits;         // 1: a push the walking gait absorbs on the abdomen, chest, head or an arm is also taken physically by the upper body (RC_EVENT_HIT); 0 or 1, default 1
        public int stance_hip_balance;      // 1: the stance hip takes the swing hip's reaction off the pelvis (SIMBICON's stance-hip rule, within its torque cap); 0 or 1, default 0
    }

    [StructLayout(LayoutKind.Sequential)]
    public struct rc_character_def
    {
        public uint struct_size;
        public float height;
        public float mass;
        public rc_proportions proportions;
        public Vec3 position;
        public float heading;
        public float foot_friction;
        public float body_friction;
        public int self_collision;
        public uint user_data;
        public rc_params @params;
    }

    [StructLayout(LayoutKind.Sequential)]
    public struct rc_assist
    {
        public Vec3 head_force;
        public Vec3 foot_force;
        public Vec3 pin_force;
        public float yaw_torque;
        public float peak_head;
        public float peak_foot;
        public float peak_pin;
        public float peak_yaw;
    }

    [StructLayout(LayoutKind.Sequential)]
    public struct rc_character_state
    {
        public int phase;
        public int step_phase;
        public int stepping_leg;
        public int step_count;
        public Vec3 com;
        public Vec3 com_velocity;
        public Vec3 foot_target;
        public float tilt;
        public float heading;
        public float phase_time;
        public Int2 foot_contact;
        public uint ground_contacts;
        public rc_assist assist;
        public Vec3 root_offset;
        public float root_yaw_offset;
        public Float4 assist_impulse; // |head|, |foot|, |pin| force impulses (N*s), |yaw torque| impulse (N*m*s)
        public int legs_touching;
        public float last_step_length;
    }

    /// <summary>The state's fields added since 0.1 (rc_character_state keeps its 0.1 layout).
    /// The caller sets struct_size (Marshal.SizeOf(typeof(rc_character_state_ext)); Character.StateExt
    /// does) and rc_character_get_state_ext writes that many bytes.</summary>
    [StructLayout(LayoutKind.Sequential)]
    public struct rc_character_state_ext
    {
        public uint struct_size;
        public int absorbing;               // 1 while a push absorbed by the gait sways the body (KINEMATIC or BLENDING)
        public Vec3 sway_offset;            // that sway: the animation's horizontal offset (m)
        public Float2 foot_load;            // normal contact force on each foot in the last substep (N; 0 while KINEMATIC/BLENDING)
        public Vec3 helper_momentum;        // since the reaction began: linear impulse of the external helpers (N*s, world; 0 with torque_only)
        public float helper_yaw_momentum;   // since the reaction began: the root yaw torque's angular impulse about +Y (N*m*s)
        public float pin_friction_ratio;    // largest |pin force| / (mu * that foot's normal force); 0 when no pin acted, capped at 1000
        public int lying;                   // FALLEN and at rest: RC_LYING_* (0 none, 1 face up, 2 face down, 3 side)
        public float lying_heading;         // at rest: pelvis-to-head direction on the ground (rad about +Y)
        public float get_up_progress;       // GETTING_UP: how far along the get-up motion (0..1); 0 otherwise
        public float get_up_force;          // since the get-up began: the largest trunk helper force over the body weight
        public uint hit_bodies;             // the bodies simulated for an upper-body hit (bit per RC_BODY_*: 0xFE while one acts); 0 otherwise
    }

    [StructLayout(LayoutKind.Sequential)]
    public struct rc_event
    {
        public int type;
        public int value;
        public double time;
        public Vec3 position;
        public float pad_;
    }

    // react_c_motion.h

    [StructLayout(LayoutKind.Sequential)]
    public struct rc_contact_def
    {
        public uint struct_size;
        public float height_on;
        public float height_off;
        public float speed_on;
        public float speed_off;
        public int min_frames;
    }

    [StructLayout(LayoutKind.Sequential)]
    public struct rc_motion_load_def
    {
        public uint struct_size;
        public float scale;
        public int first_frame;
        public rc_contact_def contact;
    }

    [StructLayout(LayoutKind.Sequential)]
    public struct rc_retarget_error
    {
        public JointFloats joint_error;
        public float mean_error;
        public float max_error;
        public int worst_joint;
    }

    /// <summary>typedef void (*rc_log_fn)(int32_t level, const char* message, void* user_data);</summary>
    [UnmanagedFunctionPointer(CallingConvention.Cdecl)]
    public delegate void rc_log_fn(int level, IntPtr message, IntPtr user_data);

    // ---------------------------------------------------------------------------------------
    // Every exported function. Overloads taking IntPtr pass NULL where the header says Nullable.
    // ---------------------------------------------------------------------------------------

    public static class Native
    {
#if (UNITY_IOS || UNITY_WEBGL) && !UNITY_EDITOR
        public const string Lib = "__Internal"; // statically linked into the player
#else
        public const string Lib = "react_c"; // libreact_c.so / react_c.dll / libreact_c.dylib
#endif
        const CallingConvention CC = CallingConvention.Cdecl;

        // version and build
        [DllImport(Lib, CallingConvention = CC)] public static extern uint rc_version();
        [DllImport(Lib, CallingConvention = CC)] public static extern IntPtr rc_version_string();
        [DllImport(Lib, CallingConvention = CC)] public static extern IntPtr rc_build_info();

        // results, errors, logging
        [DllImport(Lib, CallingConvention = CC)] public static extern IntPtr rc_result_string(int result);
        [DllImport(Lib, CallingConvention = CC)] public static extern IntPtr rc_last_error();
        [DllImport(Lib, CallingConvention = CC)] public static extern int rc_set_log_callback(rc_log_fn fn, IntPtr user_data, int max_level);

        // the built-in humanoid
        [DllImport(Lib, CallingConvention = CC)] public static extern int rc_body_parent(int body);
        [DllImport(Lib, CallingConvention = CC)] public static extern IntPtr rc_body_name(int body);
        [DllImport(Lib, CallingConvention = CC)] public static extern IntPtr rc_joint_name(int joint);
        [DllImport(Lib, CallingConvention = CC)] public static extern int rc_body_from_name([MarshalAs(UnmanagedType.LPStr)] string name, out int out_body);
        [DllImport(Lib, CallingConvention = CC)] public static extern int rc_joint_dof(int joint);
        [DllImport(Lib, CallingConvention = CC)] public static extern int rc_joint_limits(int joint, [Out] float[] out_limits);
        [DllImport(Lib, CallingConvention = CC)] public static extern IntPtr rc_phase_name(int phase);
        [DllImport(Lib, CallingConvention = CC)] public static extern IntPtr rc_event_name(int type);

        // poses
        [DllImport(Lib, CallingConvention = CC)] public static extern int rc_bind_pose(float height, out rc_pose out_pose);
        [DllImport(Lib, CallingConvention = CC)] public static extern int rc_bind_pose(float height, IntPtr out_pose);

        // world
        [DllImport(Lib, CallingConvention = CC)] public static extern rc_world_def rc_default_world_def();
        [DllImport(Lib, CallingConvention = CC)] public static extern int rc_world_create(ref rc_world_def def, out rc_world_id out_world);
        [DllImport(Lib, CallingConvention = CC)] public static extern int rc_world_create(IntPtr def, out rc_world_id out_world);
        [DllImport(Lib, CallingConvention = CC)] public static extern int rc_world_destroy(rc_world_id world);
        [DllImport(Lib, CallingConvention = CC)] public static extern int rc_world_is_valid(rc_world_id world);
        [DllImport(Lib, CallingConvention = CC)] public static extern int rc_world_step(rc_world_id world, float dt, out int out_substeps);
        [DllImport(Lib, CallingConvention = CC)] public static extern int rc_world_step(rc_world_id world, float dt, IntPtr out_substeps);
        [DllImport(Lib, CallingConvention = CC)] public static extern int rc_world_get_time(rc_world_id world, out double out_time);
        [DllImport(Lib, CallingConvention = CC)] public static extern int rc_world_set_gravity(rc_world_id world, ref Vec3 gravity);
        [DllImport(Lib, CallingConvention = CC)] public static extern int rc_world_get_character_count(rc_world_id world, out int out_count);
        [DllImport(Lib, CallingConvention = CC)] public static extern int rc_worlds_step([In] rc_world_id[] worlds, int count, float dt, out int out_failed_index);

        // world geometry
        [DllImport(Lib, CallingConvention = CC)] public static extern rc_shape_def rc_default_shape_def();
        [DllImport(Lib, CallingConvention = CC)] public static extern int rc_world_add_shape(rc_world_id world, ref rc_shape_def def, out rc_shape_id out_shape);
        [DllImport(Lib, CallingConvention = CC)] public static extern int rc_world_add_shape(rc_world_id world, IntPtr def, out rc_shape_id out_shape);
        [DllImport(Lib, CallingConvention = CC)] public static extern int rc_world_remove_shape(rc_world_id world, rc_shape_id shape);
        [DllImport(Lib, CallingConvention = CC)] public static extern int rc_shape_is_valid(rc_world_id world, rc_shape_id shape);
        [DllImport(Lib, CallingConvention = CC)] public static extern int rc_world_get_shape_count(rc_world_id world, out int out_count);
        [DllImport(Lib, CallingConvention = CC)] public static extern int rc_shape_set_transform(rc_world_id world, rc_shape_id shape, ref Vec3 position, ref Quat rotation, ref Vec3 linear_velocity, ref Vec3 angular_velocity);
        [DllImport(Lib, CallingConvention = CC)] public static extern int rc_shape_set_transform(rc_world_id world, rc_shape_id shape, ref Vec3 position, ref Quat rotation, IntPtr linear_velocity, IntPtr angular_velocity);
        [DllImport(Lib, CallingConvention = CC)] public static extern int rc_shape_get_transform(rc_world_id world, rc_shape_id shape, out rc_transform out_transform);
        [DllImport(Lib, CallingConvention = CC)] public static extern int rc_world_raycast(rc_world_id world, ref Vec3 origin, ref Vec3 direction, float max_distance, uint layer_mask, out rc_ray_hit out_hit, out int out_hit_found);
        [DllImport(Lib, CallingConvention = CC)] public static extern int rc_world_get_contact_events(rc_world_id world, [Out] rc_contact_event[] out_events, int capacity, out int out_count);

        // character definition and parameters
        [DllImport(Lib, CallingConvention = CC)] public static extern rc_params rc_default_params();
        [DllImport(Lib, CallingConvention = CC)] public static extern rc_character_def rc_default_character_def();
        [DllImport(Lib, CallingConvention = CC)] public static extern int rc_resolve_proportions(ref rc_character_def def, out rc_proportions @out);

        // character
        [DllImport(Lib, CallingConvention = CC)] public static extern int rc_character_create(rc_world_id world, ref rc_character_def def, out rc_character_id out_character);
        [DllImport(Lib, CallingConvention = CC)] public static extern int rc_character_create(rc_world_id world, IntPtr def, out rc_character_id out_character);
        [DllImport(Lib, CallingConvention = CC)] public static extern int rc_character_destroy(rc_character_id character);
        [DllImport(Lib, CallingConvention = CC)] public static extern int rc_character_is_valid(rc_character_id character);
        [DllImport(Lib, CallingConvention = CC)] public static extern int rc_character_get_world(rc_character_id character, out rc_world_id out_world);
        [DllImport(Lib, CallingConvention = CC)] public static extern int rc_character_get_user_data(rc_character_id character, out uint out_user_data);
        [DllImport(Lib, CallingConvention = CC)] public static extern int rc_character_set_target_pose(rc_character_id character, ref rc_pose pose);
        [DllImport(Lib, CallingConvention = CC)] public static extern int rc_character_set_target_pose(rc_character_id character, IntPtr pose);
        // The batched calls take arrays of structs. Mono's P/Invoke marshaller copies an array of
        // structs element by element, field by field, into a native buffer and back (about 0.7 us
        // per rc_pose, [In] or [Out] alike), though the structs are blittable; the IntPtr
        // overloads take the arrays pinned by the caller (GCHandle, see ReactC.cs's
        // CharacterGroup), with no copy. The array overloads are kept for existing callers.
        [DllImport(Lib, CallingConvention = CC)] public static extern int rc_characters_set_target_poses([In] rc_character_id[] characters, [In] rc_pose[] poses, int count);
        [DllImport(Lib, CallingConvention = CC)] public static extern int rc_characters_set_target_poses(IntPtr characters, IntPtr poses, int count);
        [DllImport(Lib, CallingConvention = CC)] public static extern int rc_character_get_pose(rc_character_id character, out rc_pose out_pose);
        [DllImport(Lib, CallingConvention = CC)] public static extern int rc_characters_get_poses([In] rc_character_id[] characters, [Out] rc_pose[] out_poses, int count);
        [DllImport(Lib, CallingConvention = CC)] public static extern int rc_characters_get_poses(IntPtr characters, IntPtr out_poses, int count);
        /// <summary>capacity in bodies; size query: null and 0.</summary>
        [DllImport(Lib, CallingConvention = CC)] public static extern int rc_character_get_body_transforms(rc_character_id character, [Out] rc_transform[] out_transforms, int capacity, out int out_count);
        /// <summary>capacity in bodies (3 floats each); size query: null and 0.</summary>
        [DllImport(Lib, CallingConvention = CC)] public static extern int rc_character_get_body_sizes(rc_character_id character, [Out] Vec3[] out_half_extents, int capacity, out int out_count);
        [DllImport(Lib, CallingConvention = CC)] public static extern int rc_character_get_body_masses(rc_character_id character, [Out] float[] out_masses, int capacity, out int out_count);
        [DllImport(Lib, CallingConvention = CC)] public static extern int rc_character_apply_force(rc_character_id character, int body, ref Vec3 force, ref Vec3 point, int point_space, float duration);
        [DllImport(Lib, CallingConvention = CC)] public static extern int rc_character_apply_force(rc_character_id character, int body, ref Vec3 force, IntPtr point, int point_space, float duration);
        [DllImport(Lib, CallingConvention = CC)] public static extern int rc_character_apply_force(rc_character_id character, int body, IntPtr force, IntPtr point, int point_space, float duration);
        [DllImport(Lib, CallingConvention = CC)] public static extern int rc_character_apply_impulse(rc_character_id character, int body, ref Vec3 impulse, ref Vec3 point, int point_space);
        [DllImport(Lib, CallingConvention = CC)] public static extern int rc_character_apply_impulse(rc_character_id character, int body, ref Vec3 impulse, IntPtr point, int point_space);
        [DllImport(Lib, CallingConvention = CC)] public static extern int rc_character_reset(rc_character_id character);
        [DllImport(Lib, CallingConvention = CC)] public static extern int rc_character_get_alignment(rc_character_id character, out rc_transform out_alignment);
        [DllImport(Lib, CallingConvention = CC)] public static extern int rc_character_set_alignment(rc_character_id character, ref rc_transform alignment);
        [DllImport(Lib, CallingConvention = CC)] public static extern int rc_character_activate(rc_character_id character, int go_limp);
        /// <summary>poses: count rc_pose, frame_time s apart (count in [2, 4096]); IntPtr.Zero with count 0 for
        /// the built-in get-up. The IntPtr overload also takes an array pinned by the caller (no marshalling copy).</summary>
        [DllImport(Lib, CallingConvention = CC)] public static extern int rc_character_get_up(rc_character_id character, [In] rc_pose[] poses, int count, float frame_time);
        [DllImport(Lib, CallingConvention = CC)] public static extern int rc_character_get_up(rc_character_id character, IntPtr poses, int count, float frame_time);
        [DllImport(Lib, CallingConvention = CC)] public static extern int rc_character_set_lod(rc_character_id character, int lod);
        [DllImport(Lib, CallingConvention = CC)] public static extern int rc_character_get_lod(rc_character_id character, out int lod);
        [DllImport(Lib, CallingConvention = CC)] public static extern int rc_character_get_params(rc_character_id character, out rc_params out_params);
        [DllImport(Lib, CallingConvention = CC)] public static extern int rc_character_set_params(rc_character_id character, ref rc_params @params);
        [DllImport(Lib, CallingConvention = CC)] public static extern int rc_character_get_state(rc_character_id character, out rc_character_state out_state);
        [DllImport(Lib, CallingConvention = CC)] public static extern int rc_character_get_state(rc_character_id character, IntPtr out_state);
        /// <summary>out_ext.struct_size must be set (8 .. Marshal.SizeOf(typeof(rc_character_state_ext))) before the call.</summary>
        [DllImport(Lib, CallingConvention = CC)] public static extern int rc_character_get_state_ext(rc_character_id character, ref rc_character_state_ext out_ext);
        [DllImport(Lib, CallingConvention = CC)] public static extern int rc_character_get_state_ext(rc_character_id character, IntPtr out_ext);
        [DllImport(Lib, CallingConvention = CC)] public static extern int rc_character_poll_events(rc_character_id character, [Out] rc_event[] out_events, int capacity, out int out_count);

        // ABI layout
        [DllImport(Lib, CallingConvention = CC)] public static extern int rc_struct_size([MarshalAs(UnmanagedType.LPStr)] string struct_name);
        [DllImport(Lib, CallingConvention = CC)] public static extern int rc_struct_offset([MarshalAs(UnmanagedType.LPStr)] string struct_name, [MarshalAs(UnmanagedType.LPStr)] string field_name);

        // react_c_motion.h: loading, saving, lifetime
        [DllImport(Lib, CallingConvention = CC)] public static extern rc_contact_def rc_default_contact_def();
        [DllImport(Lib, CallingConvention = CC)] public static extern rc_motion_load_def rc_default_motion_load_def();
        [DllImport(Lib, CallingConvention = CC)] public static extern int rc_motion_load_bvh([MarshalAs(UnmanagedType.LPStr)] string path, ref rc_motion_load_def def, out rc_motion_id out_motion);
        [DllImport(Lib, CallingConvention = CC)] public static extern int rc_motion_load_bvh([MarshalAs(UnmanagedType.LPStr)] string path, IntPtr def, out rc_motion_id out_motion);
        [DllImport(Lib, CallingConvention = CC)] public static extern int rc_motion_load_bvh_memory([In] byte[] data, int length, ref rc_motion_load_def def, out rc_motion_id out_motion);
        [DllImport(Lib, CallingConvention = CC)] public static extern int rc_motion_load_bvh_memory([In] byte[] data, int length, IntPtr def, out rc_motion_id out_motion);
        [DllImport(Lib, CallingConvention = CC)] public static extern int rc_motion_save_bvh(rc_motion_id motion, [MarshalAs(UnmanagedType.LPStr)] string path, float scale);
        [DllImport(Lib, CallingConvention = CC)] public static extern int rc_motion_save_bvh_memory(rc_motion_id motion, float scale, [Out] byte[] buffer, int capacity, out int out_length);
        [DllImport(Lib, CallingConvention = CC)] public static extern int rc_motion_destroy(rc_motion_id motion);
        [DllImport(Lib, CallingConvention = CC)] public static extern int rc_motion_is_valid(rc_motion_id motion);

        // clip information and raw data
        [DllImport(Lib, CallingConvention = CC)] public static extern int rc_motion_get_frame_count(rc_motion_id motion, out int out_count);
        [DllImport(Lib, CallingConvention = CC)] public static extern int rc_motion_get_frame_time(rc_motion_id motion, out float out_seconds);
        [DllImport(Lib, CallingConvention = CC)] public static extern int rc_motion_get_duration(rc_motion_id motion, out float out_seconds);
        [DllImport(Lib, CallingConvention = CC)] public static extern int rc_motion_get_joint_count(rc_motion_id motion, out int out_count);
        [DllImport(Lib, CallingConvention = CC)] public static extern int rc_motion_get_channel_count(rc_motion_id motion, out int out_count);
        [DllImport(Lib, CallingConvention = CC)] public static extern int rc_motion_has_reference_frame(rc_motion_id motion, out int out_flag);
        [DllImport(Lib, CallingConvention = CC)] public static extern int rc_motion_drop_frames(rc_motion_id motion, int first, int count);
        [DllImport(Lib, CallingConvention = CC)] public static extern int rc_motion_get_joint_name(rc_motion_id motion, int joint, [Out] byte[] buffer, int capacity, out int out_length);
        [DllImport(Lib, CallingConvention = CC)] public static extern int rc_motion_find_joint(rc_motion_id motion, [MarshalAs(UnmanagedType.LPStr)] string name, out int out_joint);
        [DllImport(Lib, CallingConvention = CC)] public static extern int rc_motion_get_joint_parent(rc_motion_id motion, int joint, out int out_parent);
        [DllImport(Lib, CallingConvention = CC)] public static extern int rc_motion_get_joint_offset(rc_motion_id motion, int joint, out Vec3 out_offset);
        [DllImport(Lib, CallingConvention = CC)] public static extern int rc_motion_get_joint_channels(rc_motion_id motion, int joint, [Out] int[] out_types, out int out_count, out int out_first);
        [DllImport(Lib, CallingConvention = CC)] public static extern int rc_motion_get_frame(rc_motion_id motion, int frame, [Out] float[] out_values, int capacity, out int out_count);

        // sampling
        /// <summary>capacity in joints.</summary>
        [DllImport(Lib, CallingConvention = CC)] public static extern int rc_motion_sample_joints(rc_motion_id motion, double t, int loop, [Out] Quat[] out_rotations, [Out] Vec3[] out_translations, int capacity, out int out_count);
        [DllImport(Lib, CallingConvention = CC)] public static extern int rc_motion_sample_pose(rc_motion_id motion, double t, int loop, out rc_pose out_pose, out rc_retarget_error out_error);
        [DllImport(Lib, CallingConvention = CC)] public static extern int rc_motion_sample_pose(rc_motion_id motion, double t, int loop, out rc_pose out_pose, IntPtr out_error);
        [DllImport(Lib, CallingConvention = CC)] public static extern int rc_motion_get_poses(rc_motion_id motion, [Out] rc_pose[] out_poses, [Out] rc_retarget_error[] out_errors, int capacity, out int out_count);

        // foot contacts
        [DllImport(Lib, CallingConvention = CC)] public static extern int rc_motion_detect_contacts(rc_motion_id motion, ref rc_contact_def def);
        [DllImport(Lib, CallingConvention = CC)] public static extern int rc_motion_detect_contacts(rc_motion_id motion, IntPtr def);
        [DllImport(Lib, CallingConvention = CC)] public static extern int rc_motion_get_contacts(rc_motion_id motion, int frame, out Int2 out_contact);
        [DllImport(Lib, CallingConvention = CC)] public static extern int rc_motion_set_contacts(rc_motion_id motion, int frame, ref Int2 contact);

        // skeleton mapping and the fitted ragdoll
        [DllImport(Lib, CallingConvention = CC)] public static extern int rc_motion_get_skeleton_convention(rc_motion_id motion, out int out_convention);
        [DllImport(Lib, CallingConvention = CC)] public static extern int rc_motion_map_body(rc_motion_id motion, int slot, [MarshalAs(UnmanagedType.LPStr)] string joint_name);
        [DllImport(Lib, CallingConvention = CC)] public static extern int rc_motion_get_body_joint(rc_motion_id motion, int slot, out int out_joint);
        [DllImport(Lib, CallingConvention = CC)] public static extern int rc_motion_is_mapped(rc_motion_id motion, out int out_ready);
        [DllImport(Lib, CallingConvention = CC)] public static extern int rc_motion_fit_proportions(rc_motion_id motion, out rc_proportions @out, out float out_height);
        [DllImport(Lib, CallingConvention = CC)] public static extern int rc_motion_set_target(rc_motion_id motion, float height, ref rc_proportions proportions);
        [DllImport(Lib, CallingConvention = CC)] public static extern int rc_motion_set_target(rc_motion_id motion, float height, IntPtr proportions);

        // ragdoll poses back onto the source skeleton, and recording
        [DllImport(Lib, CallingConvention = CC)] public static extern int rc_motion_pose_to_joints(rc_motion_id motion, ref rc_pose pose, [Out] Quat[] out_rotations, out Vec3 out_root_translation, int capacity, out int out_count);
        [DllImport(Lib, CallingConvention = CC)] public static extern int rc_motion_pose_to_channels(rc_motion_id motion, ref rc_pose pose, [Out] float[] out_values, int capacity, out int out_count);
        [DllImport(Lib, CallingConvention = CC)] public static extern int rc_motion_create_recording(rc_motion_id source, float frame_time, out rc_motion_id out_motion);
        [DllImport(Lib, CallingConvention = CC)] public static extern int rc_motion_append_pose(rc_motion_id motion, ref rc_pose pose);
        [DllImport(Lib, CallingConvention = CC)] public static extern int rc_motion_append_frame(rc_motion_id motion, [In] float[] values, int count);
    }
}
