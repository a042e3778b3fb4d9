// react_c for C#: constants, errors, and IDisposable wrappers (World, Character, Motion) over
// the raw ABI in ReactC.Native.cs. Every failing call throws ReactCException with the
// library's result code and message; defaults always come from the rc_default_*() calls.
//
// Lifetime: Dispose() destroys the native object. There are no finalizers on purpose: a
// finalizer runs on the GC thread and could overlap a step of the same world, which the
// library forbids. Dispose what you create (a world's Dispose also destroys its characters).
using System;
using System.Collections.Generic;
using System.Runtime.InteropServices;
using System.Text;
using AOT;

namespace ReactC
{
    /// <summary>The #define values of react_c.h and react_c_motion.h (RC_ prefix dropped).</summary>
    public static class RC
    {
        public const int VERSION_MAJOR = 0, VERSION_MINOR = 1, VERSION_PATCH = 0;
        public const int VERSION = (VERSION_MAJOR << 16) | (VERSION_MINOR << 8) | VERSION_PATCH;

        public const int OK = 0;
        public const int ERR_NULL_ARGUMENT = -1;
        public const int ERR_INVALID_HANDLE = -2;
        public const int ERR_INVALID_ARGUMENT = -3;
        public const int ERR_NOT_FINITE = -4;
        public const int ERR_BAD_DEF = -5;
        public const int ERR_OUT_OF_MEMORY = -6;
        public const int ERR_CAPACITY = -7;
        public const int ERR_BUFFER_TOO_SMALL = -8;
        public const int ERR_UNKNOWN_NAME = -9;
        public const int ERR_SIMULATION = -10;
        public const int ERR_IO = -11;
        public const int ERR_PARSE = -12;
        public const int ERR_UNSUPPORTED = -13;
        public const int ERR_WRONG_STATE = -14;
        public const int ERR_INTERNAL = -15;

        public const int LOG_ERROR = 0, LOG_WARNING = 1, LOG_INFO = 2, LOG_DEBUG = 3;

        public const int MAX_WORLDS = 256, MAX_CHARACTERS = 4096, MAX_MOTIONS = 1024, MAX_SHAPES = 16384;

        public const int SHAPE_BOX = 0, SHAPE_CAPSULE = 1, SHAPE_SPHERE = 2, SHAPE_PLANE = 3, SHAPE_HEIGHTFIELD = 4, SHAPE_MESH = 5;
        public const uint LAYER_DEFAULT = 0x00000001u, LAYER_CHARACTERS = 0x80000000u;

        public const int BODY_COUNT = 14, JOINT_COUNT = 13;
        public const int BODY_PELVIS = 0, BODY_ABDOMEN = 1, BODY_CHEST = 2, BODY_HEAD = 3;
        public const int BODY_L_UPPER_ARM = 4, BODY_L_FOREARM = 5, BODY_R_UPPER_ARM = 6, BODY_R_FOREARM = 7;
        public const int BODY_L_THIGH = 8, BODY_L_SHIN = 9, BODY_L_FOOT = 10;
        public const int BODY_R_THIGH = 11, BODY_R_SHIN = 12, BODY_R_FOOT = 13;

        public const int JOINT_WAIST = 0, JOINT_BACK = 1, JOINT_NECK = 2;
        public const int JOINT_L_SHOULDER = 3, JOINT_L_ELBOW = 4, JOINT_R_SHOULDER = 5, JOINT_R_ELBOW = 6;
        public const int JOINT_L_HIP = 7, JOINT_L_KNEE = 8, JOINT_L_ANKLE = 9;
        public const int JOINT_R_HIP = 10, JOINT_R_KNEE = 11, JOINT_R_ANKLE = 12;

        public const int LEFT = 0, RIGHT = 1;
        public const int CONTACT_UNKNOWN = -1, CONTACT_OFF = 0, CONTACT_ON = 1;
        public const int PLACEMENT_PAPER = 0, PLACEMENT_CAPTURE_POINT = 1;
        public const int PHASE_KINEMATIC = 0, PHASE_REACTING = 1, PHASE_BLENDING = 2, PHASE_FALLEN = 3, PHASE_GETTING_UP = 4;
        public const int STEP_NONE = 0, STEP_LIFT = 1, STEP_PLACE = 2;
        public const int SPACE_WORLD = 0, SPACE_LOCAL = 1;
        public const int EVENT_REACT = 1, EVENT_LIFT = 2, EVENT_PLANT = 3, EVENT_RECOVERED = 4;
        public const int EVENT_KINEMATIC = 5, EVENT_FELL = 6, EVENT_RESET = 7, EVENT_ABSORBED = 8, EVENT_AT_REST = 9, EVENT_GET_UP = 10, EVENT_HIT = 11;
        public const int LYING_NONE = 0, LYING_FACE_UP = 1, LYING_FACE_DOWN = 2, LYING_SIDE = 3;

        // react_c_motion.h
        public const int CHANNEL_XPOSITION = 0, CHANNEL_YPOSITION = 1, CHANNEL_ZPOSITION = 2;
        public const int CHANNEL_XROTATION = 3, CHANNEL_YROTATION = 4, CHANNEL_ZROTATION = 5;
        public const int LOOP_NONE = 0, LOOP_WRAP = 1, LOOP_ADVANCE = 2;
        public const int SKELETON_UNKNOWN = 0, SKELETON_CMU = 1, SKELETON_MIXAMO = 2, SKELETON_UNITY = 3, SKELETON_CUSTOM = 4,
            SKELETON_BIPED = 5, SKELETON_UNREAL = 6, SKELETON_GUESSED = 7;
        public const int MOTION_SLOT_LEFT_HAND = 14, MOTION_SLOT_RIGHT_HAND = 15, MOTION_SLOT_LEFT_TOE = 16;
        public const int MOTION_SLOT_RIGHT_TOE = 17, MOTION_SLOT_NECK = 18, MOTION_SLOT_COUNT = 19;
        public const int MOTION_MAX_JOINTS = 1024, MOTION_MAX_DEPTH = 128, MOTION_MAX_FRAMES = 10000000;
        public const int MOTION_MAX_VALUES = 268435456, MOTION_MAX_FILE_BYTES = 1073741824;
        public const float MOTION_MAX_LENGTH = 1.0e6f, MOTION_MAX_ANGLE = 1.0e6f, MOTION_MIN_FRAME_TIME = 1.0e-5f;
        public const double MOTION_MAX_TIME = 1.0e9;

        /// <summary>The library's name of a phase (rc_phase_name), e.g. "KINEMATIC"; "?" for a
        /// value that is not a phase (ReactCLib.PhaseName gives the library's "" then).</summary>
        public static string PhaseName(int phase) { string n = ReactCLib.PhaseName(phase); return n.Length > 0 ? n : "?"; }
        /// <summary>The library's name of an event type (rc_event_name), e.g. "RECOVERED"; "?"
        /// for any other value.</summary>
        public static string EventName(int type) { string n = ReactCLib.EventName(type); return n.Length > 0 ? n : "?"; }
    }

    /// <summary>A react_c call returned a negative result code.</summary>
    public sealed class ReactCException : Exception
    {
        /// <summary>The RC_ERR_* value.</summary>
        public readonly int Code;
        /// <summary>rc_result_string(Code), e.g. "RC_ERR_INVALID_HANDLE".</summary>
        public readonly string CodeName;
        /// <summary>rc_last_error() right after the failing call.</summary>
        public readonly string NativeMessage;
        /// <summary>The C function that failed.</summary>
        public readonly string Function;

        public ReactCException(int code, string codeName, string nativeMessage, string function)
            : base(codeName + " (" + code + "): " + nativeMessage)
        {
            Code = code; CodeName = codeName; NativeMessage = nativeMessage; Function = function;
        }
    }

    /// <summary>Library-wide calls: version, names, defaults, logging, layout.</summary>
    public static class ReactCLib
    {
        static string Str(IntPtr p) { return p == IntPtr.Zero ? "" : Marshal.PtrToStringAnsi(p); }

        /// <summary>Throws ReactCException for a negative result; returns it otherwise.</summary>
        public static int Check(int result, string function)
        {
            if (result < 0)
                throw new ReactCException(result, Str(Native.rc_result_string(result)), Str(Native.rc_last_error()), function);
            return result;
        }

        public static uint Version { get { return Native.rc_version(); } }
        public static string VersionString { get { return Str(Native.rc_version_string()); } }
        public static string BuildInfo { get { return Str(Native.rc_build_info()); } }
        public static string ResultString(int result) { return Str(Native.rc_result_string(result)); }
        public static string LastError { get { return Str(Native.rc_last_error()); } }

        public static int BodyParent(int body) { return Native.rc_body_parent(body); }
        public static string BodyName(int body) { return Str(Native.rc_body_name(body)); }
        public static string JointName(int joint) { return Str(Native.rc_joint_name(joint)); }
        public static int JointDof(int joint) { return Native.rc_joint_dof(joint); }
        /// <summary>rc_phase_name: "KINEMATIC", "REACTING", "BLENDING", "FALLEN", "GETTING_UP", or "".</summary>
        public static string PhaseName(int phase) { return Str(Native.rc_phase_name(phase)); }
        /// <summary>rc_event_name: "REACT", "LIFT", "PLANT", "RECOVERED", "KINEMATIC", "FELL",
        /// "RESET", "ABSORBED", "AT_REST", "GET_UP", "HIT", or "".</summary>
        public static string EventName(int type) { return Str(Native.rc_event_name(type)); }
        public static int BodyFromName(string name)
        {
            int body;
            Check(Native.rc_body_from_name(name, out body), "rc_body_from_name");
            return body;
        }
        /// <summary>{lo_x, hi_x, lo_2, hi_2} (rad).</summary>
        public static float[] JointLimits(int joint)
        {
            var limits = new float[4];
            Check(Native.rc_joint_limits(joint, limits), "rc_joint_limits");
            return limits;
        }
        public static rc_pose BindPose(float height)
        {
            rc_pose p;
            Check(Native.rc_bind_pose(height, out p), "rc_bind_pose");
            return p;
        }
        public static rc_pose BindPose() { return BindPose(Native.rc_default_character_def().height); }

        public static rc_world_def DefaultWorldDef() { return Native.rc_default_world_def(); }
        public static rc_shape_def DefaultShapeDef() { return Native.rc_default_shape_def(); }
        public static rc_params DefaultParams() { return Native.rc_default_params(); }
        public static rc_character_def DefaultCharacterDef() { return Native.rc_default_character_def(); }
        public static rc_contact_def DefaultContactDef() { return Native.rc_default_contact_def(); }
        public static rc_motion_load_def DefaultMotionLoadDef() { return Native.rc_default_motion_load_def(); }
        public static rc_proportions ResolveProportions(rc_character_def def)
        {
            rc_proportions p;
            Check(Native.rc_resolve_proportions(ref def, out p), "rc_resolve_proportions");
            return p;
        }

        public static int StructSize(string name) { return Native.rc_struct_size(name); }
        public static int StructOffset(string name, string field) { return Native.rc_struct_offset(name, field); }

        // Logging: one static callback (IL2CPP needs a static method marked MonoPInvokeCallback)
        // and the user's delegate reached through a GCHandle passed as user_data.
        static readonly rc_log_fn s_trampoline = LogTrampoline; // kept alive for the library
        static GCHandle s_logHandle;

        [MonoPInvokeCallback(typeof(rc_log_fn))]
        static void LogTrampoline(int level, IntPtr message, IntPtr userData)
        {
            try
            {
                if (userData == IntPtr.Zero) return;
                var fn = GCHandle.FromIntPtr(userData).Target as Action<int, string>;
                if (fn != null) fn(level, Str(message));
            }
            catch (Exception e)
            {
                // never unwind into native code
                Console.Error.WriteLine("react_c log callback threw: " + e);
            }
        }

        /// <summary>Sets the process-wide log callback (null: off) and the most verbose level
        /// (RC.LOG_*). The callback may run on any thread that calls the library.</summary>
        public static void SetLogCallback(Action<int, string> fn, int maxLevel)
        {
            GCHandle old = s_logHandle;
            if (fn == null)
            {
                Check(Native.rc_set_log_callback(null, IntPtr.Zero, maxLevel), "rc_set_log_callback");
                s_logHandle = default(GCHandle);
            }
            else
            {
                GCHandle h = GCHandle.Alloc(fn);
                try { Check(Native.rc_set_log_callback(s_trampoline, GCHandle.ToIntPtr(h), maxLevel), "rc_set_log_callback"); }
                catch { h.Free(); throw; }
                s_logHandle = h;
            }
            if (old.IsAllocated) old.Free();
        }
    }

    /// <summary>A world: ground, gravity and characters (rc_world_*).</summary>
    public sealed class World : IDisposable
    {
        rc_world_id _id;
        bool _disposed;
        readonly int _threadCount;

        /// <summary>A world from rc_default_world_def().</summary>
        public World() : this(Native.rc_default_world_def()) { }

        /// <summary>A world from rc_default_world_def() stepped by threadCount workers (the calling
        /// thread included, in [1, 64]) of the built-in pool: def.thread_count.</summary>
        public World(int threadCount) : this(WithThreadCount(threadCount)) { }

        /// <summary>A world from a def: start from ReactCLib.DefaultWorldDef() and change fields
        /// (thread_count; enqueue_task, finish_task and user_task_context for an engine's job
        /// system: native function pointers, e.g. from Marshal.GetFunctionPointerForDelegate).</summary>
        public World(rc_world_def def)
        {
            ReactCLib.Check(Native.rc_world_create(ref def, out _id), "rc_world_create");
            _threadCount = def.thread_count == 0 ? 1 : def.thread_count;
        }

        static rc_world_def WithThreadCount(int threadCount)
        {
            rc_world_def d = Native.rc_default_world_def();
            d.thread_count = threadCount;
            return d;
        }

        /// <summary>The workers the world steps with (its def's thread_count; 0 counts as 1).</summary>
        public int ThreadCount { get { return _threadCount; } }

        public rc_world_id Id { get { return _id; } }
        public bool IsValid { get { return Native.rc_world_is_valid(_id) != 0; } }

        /// <summary>Advances by dt seconds; returns the substeps run.</summary>
        public int Step(float dt)
        {
            int n;
            ReactCLib.Check(Native.rc_world_step(_id, dt, out n), "rc_world_step");
            return n;
        }

        /// <summary>Steps several worlds in one native call.</summary>
        public static void StepAll(World[] worlds, float dt)
        {
            var ids = new rc_world_id[worlds.Length];
            for (int i = 0; i < worlds.Length; ++i) ids[i] = worlds[i]._id;
            int failed;
            ReactCLib.Check(Native.rc_worlds_step(ids, ids.Length, dt, out failed), "rc_worlds_step");
        }

        public double Time
        {
            get { double t; ReactCLib.Check(Native.rc_world_get_time(_id, out t), "rc_world_get_time"); return t; }
        }

        public void SetGravity(Vec3 gravity)
        {
            ReactCLib.Check(Native.rc_world_set_gravity(_id, ref gravity), "rc_world_set_gravity");
        }

        public int CharacterCount
        {
            get { int n; ReactCLib.Check(Native.rc_world_get_character_count(_id, out n), "rc_world_get_character_count"); return n; }
        }

        /// <summary>Adds a box, sphere, capsule or plane (rc_world_add_shape).</summary>
        public Shape AddShape(rc_shape_def def) { return AddShape(def, null, null, null); }

        /// <summary>Adds any shape: heights for a heightfield (count_x * count_z, row by row along z),
        /// vertices (3 per vertex) and indices (3 per triangle) for a mesh; the counts of def left 0
        /// are taken from the arrays. The arrays are pinned for the call; the library copies them.</summary>
        public Shape AddShape(rc_shape_def def, float[] heights, float[] vertices, int[] indices)
        {
            var pins = new List<GCHandle>();
            try
            {
                if (heights != null) { var h = GCHandle.Alloc(heights, GCHandleType.Pinned); pins.Add(h); def.heights = h.AddrOfPinnedObject(); }
                if (vertices != null)
                {
                    var h = GCHandle.Alloc(vertices, GCHandleType.Pinned); pins.Add(h); def.vertices = h.AddrOfPinnedObject();
                    if (def.vertex_count == 0) def.vertex_count = vertices.Length / 3;
                }
                if (indices != null)
                {
                    var h = GCHandle.Alloc(indices, GCHandleType.Pinned); pins.Add(h); def.indices = h.AddrOfPinnedObject();
                    if (def.index_count == 0) def.index_count = indices.Length;
                }
                rc_shape_id id;
                ReactCLib.Check(Native.rc_world_add_shape(_id, ref def, out id), "rc_world_add_shape");
                return new Shape(this, id);
            }
            finally
            {
                foreach (var h in pins) h.Free();
            }
        }

        public int ShapeCount
        {
            get { int n; ReactCLib.Check(Native.rc_world_get_shape_count(_id, out n), "rc_world_get_shape_count"); return n; }
        }

        /// <summary>The nearest hit of a ray (rc_world_raycast): shapes with layer &amp; layerMask,
        /// the ground plane with RC.LAYER_DEFAULT, characters' bodies with RC.LAYER_CHARACTERS.
        /// Returns false (hit zeroed, body -1) when nothing is hit.</summary>
        public bool Raycast(Vec3 origin, Vec3 direction, float maxDistance, uint layerMask, out rc_ray_hit hit)
        {
            int found;
            ReactCLib.Check(Native.rc_world_raycast(_id, ref origin, ref direction, maxDistance, layerMask, out hit, out found), "rc_world_raycast");
            return found != 0;
        }

        public bool Raycast(Vec3 origin, Vec3 direction, float maxDistance, out rc_ray_hit hit)
        {
            return Raycast(origin, direction, maxDistance, 0xFFFFFFFFu, out hit);
        }

        /// <summary>The contact events of the last Step (rc_world_get_contact_events); the world
        /// def's contact_event_impulse turns them on.</summary>
        public rc_contact_event[] GetContactEvents()
        {
            int n;
            ReactCLib.Check(Native.rc_world_get_contact_events(_id, null, 0, out n), "rc_world_get_contact_events");
            var events = new rc_contact_event[n];
            if (n > 0) ReactCLib.Check(Native.rc_world_get_contact_events(_id, events, n, out n), "rc_world_get_contact_events");
            return events;
        }

        public Character AddCharacter() { return new Character(this, Native.rc_default_character_def()); }
        public Character AddCharacter(rc_character_def def) { return new Character(this, def); }

        /// <summary>Destroys the world and its characters. Idempotent.</summary>
        public void Dispose()
        {
            if (_disposed) return;
            _disposed = true;
            if (Native.rc_world_is_valid(_id) != 0) ReactCLib.Check(Native.rc_world_destroy(_id), "rc_world_destroy");
        }
    }

    /// <summary>A piece of world geometry (rc_shape_*), made by World.AddShape; it lives until
    /// Remove or until its world is disposed.</summary>
    public sealed class Shape
    {
        readonly rc_shape_id _id;

        public Shape(World world, rc_shape_id id) { World = world; _id = id; }

        public World World { get; private set; }
        public rc_shape_id Id { get { return _id; } }
        public bool IsValid { get { return Native.rc_shape_is_valid(World.Id, _id) != 0; } }

        /// <summary>Removes the shape from its world (rc_world_remove_shape).</summary>
        public void Remove() { ReactCLib.Check(Native.rc_world_remove_shape(World.Id, _id), "rc_world_remove_shape"); }

        /// <summary>Places the shape; a kinematic one stops (zero velocity).</summary>
        public void SetTransform(Vec3 position, Quat rotation)
        {
            ReactCLib.Check(Native.rc_shape_set_transform(World.Id, _id, ref position, ref rotation, IntPtr.Zero, IntPtr.Zero), "rc_shape_set_transform");
        }

        /// <summary>Moves a kinematic shape with the velocities it moves at (m/s, rad/s) through the next step.</summary>
        public void SetTransform(Vec3 position, Quat rotation, Vec3 linearVelocity, Vec3 angularVelocity)
        {
            ReactCLib.Check(Native.rc_shape_set_transform(World.Id, _id, ref position, ref rotation, ref linearVelocity, ref angularVelocity), "rc_shape_set_transform");
        }

        public rc_transform Transform
        {
            get { rc_transform t; ReactCLib.Check(Native.rc_shape_get_transform(World.Id, _id, out t), "rc_shape_get_transform"); return t; }
        }
    }

    /// <summary>A fixed list of characters for the batched calls, with no allocation per call:
    /// one native call sets or reads the poses of all of them, from and into caller-owned
    /// rc_pose arrays (the ids are built once, here). The arrays are pinned for the call and
    /// handed over as they are (no marshalling copy). A character destroyed after the group was
    /// made makes the calls fail with the library's RC_ERR_INVALID_HANDLE (characters before it
    /// in the list have been set or read by then).</summary>
    public sealed class CharacterGroup
    {
        readonly Character[] _characters;
        readonly rc_character_id[] _ids;

        public CharacterGroup(params Character[] characters)
        {
            if (characters == null) throw new ArgumentNullException("characters");
            _characters = (Character[])characters.Clone();
            _ids = IdsOf(_characters);
        }

        public CharacterGroup(IEnumerable<Character> characters) : this(ToArray(characters)) { }

        static Character[] ToArray(IEnumerable<Character> characters)
        {
            if (characters == null) throw new ArgumentNullException("characters");
            return new List<Character>(characters).ToArray();
        }

        public int Count { get { return _characters.Length; } }
        public Character this[int i] { get { return _characters[i]; } }

        /// <summary>poses[i] becomes the target of this[i] (rc_characters_set_target_poses).</summary>
        public void SetTargetPoses(rc_pose[] poses)
        {
            if (poses == null) throw new ArgumentNullException("poses");
            if (poses.Length != _ids.Length) throw new ArgumentException("the poses and the group differ in length");
            SetTargetPoses(_ids, poses);
        }

        /// <summary>The output poses of the group's characters into into (reused; its length
        /// is Count) (rc_characters_get_poses).</summary>
        public void GetPoses(rc_pose[] into)
        {
            if (into == null) throw new ArgumentNullException("into");
            if (into.Length != _ids.Length) throw new ArgumentException("the poses and the group differ in length");
            GetPoses(_ids, into);
        }

        /// <summary>The output poses into a new array.</summary>
        public rc_pose[] GetPoses()
        {
            var poses = new rc_pose[_ids.Length];
            GetPoses(_ids, poses);
            return poses;
        }

        internal static rc_character_id[] IdsOf(Character[] characters)
        {
            var ids = new rc_character_id[characters.Length];
            for (int i = 0; i < ids.Length; ++i)
            {
                if (characters[i] == null) throw new ArgumentNullException("characters", "characters[" + i + "] is null");
                ids[i] = characters[i].Id;
            }
            return ids;
        }

        // Pinned, not marshalled: mono copies an array of structs field by field (see
        // ReactC.Native.cs); GCHandle pinning (no unsafe code) passes the arrays' memory itself.
        internal static void SetTargetPoses(rc_character_id[] ids, rc_pose[] poses)
        {
            GCHandle hi = GCHandle.Alloc(ids, GCHandleType.Pinned);
            GCHandle hp = GCHandle.Alloc(poses, GCHandleType.Pinned);
            try
            {
                ReactCLib.Check(Native.rc_characters_set_target_poses(hi.AddrOfPinnedObject(), hp.AddrOfPinnedObject(), ids.Length),
                                "rc_characters_set_target_poses");
            }
            finally { hp.Free(); hi.Free(); }
        }

        internal static void GetPoses(rc_character_id[] ids, rc_pose[] into)
        {
            GCHandle hi = GCHandle.Alloc(ids, GCHandleType.Pinned);
            GCHandle hp = GCHandle.Alloc(into, GCHandleType.Pinned);
            try
            {
                ReactCLib.Check(Native.rc_characters_get_poses(hi.AddrOfPinnedObject(), hp.AddrOfPinnedObject(), ids.Length),
                                "rc_characters_get_poses");
            }
            finally { hp.Free(); hi.Free(); }
        }
    }

    /// <summary>A character in a world (rc_character_*).</summary>
    public sealed class Character : IDisposable
    {
        rc_character_id _id;
        bool _disposed;
        readonly rc_transform[] _transforms = new rc_transform[RC.BODY_COUNT];

        public Character(World world, rc_character_def def)
        {
            World = world;
            ReactCLib.Check(Native.rc_character_create(world.Id, ref def, out _id), "rc_character_create");
        }

        public World World { get; private set; }
        public rc_character_id Id { get { return _id; } }
        public bool IsValid { get { return Native.rc_character_is_valid(_id) != 0; } }

        public rc_world_id WorldId
        {
            get { rc_world_id w; ReactCLib.Check(Native.rc_character_get_world(_id, out w), "rc_character_get_world"); return w; }
        }

        public uint UserData
        {
            get { uint u; ReactCLib.Check(Native.rc_character_get_user_data(_id, out u), "rc_character_get_user_data"); return u; }
        }

        public void SetTargetPose(ref rc_pose pose)
        {
            ReactCLib.Check(Native.rc_character_set_target_pose(_id, ref pose), "rc_character_set_target_pose");
        }

        public rc_pose GetPose()
        {
            rc_pose p;
            ReactCLib.Check(Native.rc_character_get_pose(_id, out p), "rc_character_get_pose");
            return p;
        }

        /// <summary>poses[i] becomes the target of characters[i], in one native call
        /// (rc_characters_set_target_poses). Builds the id array on each call; a
        /// <see cref="CharacterGroup"/> keeps it.</summary>
        public static void SetTargetPoses(Character[] characters, rc_pose[] poses)
        {
            if (characters == null) throw new ArgumentNullException("characters");
            if (poses == null) throw new ArgumentNullException("poses");
            if (characters.Length != poses.Length) throw new ArgumentException("characters and poses differ in length");
            CharacterGroup.SetTargetPoses(CharacterGroup.IdsOf(characters), poses);
        }

        /// <summary>The output poses of the characters into a new array (rc_characters_get_poses).</summary>
        public static rc_pose[] GetPoses(Character[] characters)
        {
            if (characters == null) throw new ArgumentNullException("characters");
            var poses = new rc_pose[characters.Length];
            GetPoses(characters, poses);
            return poses;
        }

        /// <summary>The output poses of the characters into a caller-owned array of the same
        /// length, reused from frame to frame (rc_characters_get_poses).</summary>
        public static void GetPoses(Character[] characters, rc_pose[] into)
        {
            if (characters == null) throw new ArgumentNullException("characters");
            if (into == null) throw new ArgumentNullException("into");
            if (characters.Length != into.Length) throw new ArgumentException("characters and poses differ in length");
            CharacterGroup.GetPoses(CharacterGroup.IdsOf(characters), into);
        }

        /// <summary>The number of bodies (size query).</summary>
        public int BodyCount
        {
            get { int n; ReactCLib.Check(Native.rc_character_get_body_transforms(_id, null, 0, out n), "rc_character_get_body_transforms"); return n; }
        }

        /// <summary>World transforms of the bodies into a buffer this object owns (no allocation
        /// per call); the array is overwritten by the next call.</summary>
        public rc_transform[] GetBodyTransforms()
        {
            int n;
            ReactCLib.Check(Native.rc_character_get_body_transforms(_id, _transforms, _transforms.Length, out n), "rc_character_get_body_transforms");
            return _transforms;
        }

        public void GetBodyTransforms(rc_transform[] output)
        {
            int n;
            ReactCLib.Check(Native.rc_character_get_body_transforms(_id, output, output.Length, out n), "rc_character_get_body_transforms");
        }

        /// <summary>Each body's collision shape (m, body frame): half extents of the boxes (pelvis,
        /// abdomen, chest, head, feet); {radius, half length, radius} of the capsules along y
        /// (upper arms, forearms, thighs, shins), the half length from the centre to a cap's tip.
        /// Either way, the half extents of the shape's bounding box.</summary>
        public Vec3[] GetBodySizes()
        {
            var sizes = new Vec3[RC.BODY_COUNT];
            int n;
            ReactCLib.Check(Native.rc_character_get_body_sizes(_id, sizes, sizes.Length, out n), "rc_character_get_body_sizes");
            return sizes;
        }

        public float[] GetBodyMasses()
        {
            var masses = new float[RC.BODY_COUNT];
            int n;
            ReactCLib.Check(Native.rc_character_get_body_masses(_id, masses, masses.Length, out n), "rc_character_get_body_masses");
            return masses;
        }

        /// <summary>A constant force (N, world) on a body's centre of mass for duration s.</summary>
        public void ApplyForce(int body, Vec3 force, float duration)
        {
            ReactCLib.Check(Native.rc_character_apply_force(_id, body, ref force, IntPtr.Zero, RC.SPACE_WORLD, duration), "rc_character_apply_force");
        }

        /// <summary>A constant force (N, world) at a point (RC.SPACE_*) for duration s.</summary>
        public void ApplyForce(int body, Vec3 force, Vec3 point, int pointSpace, float duration)
        {
            ReactCLib.Check(Native.rc_character_apply_force(_id, body, ref force, ref point, pointSpace, duration), "rc_character_apply_force");
        }

        public void ApplyImpulse(int body, Vec3 impulse)
        {
            ReactCLib.Check(Native.rc_character_apply_impulse(_id, body, ref impulse, IntPtr.Zero, RC.SPACE_WORLD), "rc_character_apply_impulse");
        }

        public void ApplyImpulse(int body, Vec3 impulse, Vec3 point, int pointSpace)
        {
            ReactCLib.Check(Native.rc_character_apply_impulse(_id, body, ref impulse, ref point, pointSpace), "rc_character_apply_impulse");
        }

        public void Reset() { ReactCLib.Check(Native.rc_character_reset(_id), "rc_character_reset"); }

        /// <summary>The re-alignment of the animation after a recovery (translation, turn about +Y).</summary>
        public rc_transform Alignment
        {
            get { rc_transform t; ReactCLib.Check(Native.rc_character_get_alignment(_id, out t), "rc_character_get_alignment"); return t; }
            set { ReactCLib.Check(Native.rc_character_set_alignment(_id, ref value), "rc_character_set_alignment"); }
        }

        /// <summary>Sets the alignment to identity: call it once the engine has moved its own
        /// root by Alignment, so that the target poses it sends are where the character is.</summary>
        public void ClearAlignment()
        {
            var identity = new rc_transform { position = new Vec3(0, 0, 0), rotation = new Quat(0, 0, 0, 1) };
            ReactCLib.Check(Native.rc_character_set_alignment(_id, ref identity), "rc_character_set_alignment");
        }

        /// <summary>Switches to physics now: REACTING, or FALLEN with goLimp. The bodies start with
        /// the animation's velocities and, reacting, the drives carry its joint rates into the
        /// first frame (rc_character_activate).</summary>
        public void Activate(bool goLimp)
        {
            ReactCLib.Check(Native.rc_character_activate(_id, goLimp ? 1 : 0), "rc_character_activate");
        }

        /// <summary>Gets a FALLEN character up with the built-in get-up (rc_character_get_up with
        /// no poses): onto its front, hands and knees, a crouch, standing (about 2.5-3.5 s), best
        /// once it is at rest (RC.EVENT_AT_REST). Phase GETTING_UP (RC.EVENT_GET_UP, value 0), then
        /// RECOVERED, BLENDING and KINEMATIC; StateExt.get_up_progress and get_up_force follow it.
        /// Throws ReactCException RC_ERR_WRONG_STATE unless FALLEN (or frozen, Lod 0).</summary>
        public void GetUp()
        {
            ReactCLib.Check(Native.rc_character_get_up(_id, IntPtr.Zero, 0, 0f), "rc_character_get_up");
        }

        /// <summary>Gets a FALLEN character up along a get-up animation retargeted to this ragdoll
        /// (e.g. Motion.Poses, or poses recorded with GetPose), lying at its first pose and standing
        /// at its last, frameTime seconds apart: 2 to 4096 poses, frameTime in [0.001, 1]. The
        /// library aligns it to the lying body and copies it; the array is pinned for the call (no
        /// marshalling copy). RC.EVENT_GET_UP has value 1. Throws ReactCException:
        /// RC_ERR_WRONG_STATE unless FALLEN, RC_ERR_INVALID_ARGUMENT for a bad length or frameTime,
        /// RC_ERR_NOT_FINITE for a pose that is not finite; ArgumentNullException for null poses
        /// (GetUp() is the built-in get-up).</summary>
        public void GetUp(rc_pose[] poses, float frameTime)
        {
            if (poses == null) throw new ArgumentNullException("poses");
            GCHandle hp = GCHandle.Alloc(poses, GCHandleType.Pinned);
            try
            {
                ReactCLib.Check(Native.rc_character_get_up(_id, hp.AddrOfPinnedObject(), poses.Length, frameTime), "rc_character_get_up");
            }
            finally { hp.Free(); }
        }

        /// <summary>Level of detail: 1 every substep, 2..8 every k-th substep with a k times longer
        /// step, 0 frozen (rc_character_set_lod).</summary>
        public int Lod
        {
            get { int l; ReactCLib.Check(Native.rc_character_get_lod(_id, out l), "rc_character_get_lod"); return l; }
            set { ReactCLib.Check(Native.rc_character_set_lod(_id, value), "rc_character_set_lod"); }
        }

        /// <summary>The controller parameters: get is rc_character_get_params (the whole struct);
        /// set is rc_character_set_params (validated: e.g. upper_body_hits other than 0 or 1 throws
        /// RC_ERR_INVALID_ARGUMENT).</summary>
        public rc_params Params
        {
            get { rc_params p; ReactCLib.Check(Native.rc_character_get_params(_id, out p), "rc_character_get_params"); return p; }
            set { ReactCLib.Check(Native.rc_character_set_params(_id, ref value), "rc_character_set_params"); }
        }

        /// <summary>The reaction state (rc_character_state, the 0.1 fields; the later ones are in StateExt).</summary>
        public rc_character_state State
        {
            get { rc_character_state s; ReactCLib.Check(Native.rc_character_get_state(_id, out s), "rc_character_get_state"); return s; }
        }

        /// <summary>The state's fields added since 0.1 (absorbing, sway_offset, foot_load,
        /// helper_momentum, helper_yaw_momentum, pin_friction_ratio, lying, lying_heading,
        /// get_up_progress, get_up_force, hit_bodies): rc_character_get_state_ext
        /// with struct_size = Marshal.SizeOf(typeof(rc_character_state_ext)).</summary>
        public rc_character_state_ext StateExt
        {
            get
            {
                var s = new rc_character_state_ext { struct_size = (uint)Marshal.SizeOf(typeof(rc_character_state_ext)) };
                ReactCLib.Check(Native.rc_character_get_state_ext(_id, ref s), "rc_character_get_state_ext");
                return s;
            }
        }

        public int Phase { get { return State.phase; } }

        /// <summary>Takes the queued events (oldest first) off the queue.</summary>
        public List<rc_event> PollEvents()
        {
            var buffer = new rc_event[64];
            var events = new List<rc_event>();
            int n;
            do
            {
                ReactCLib.Check(Native.rc_character_poll_events(_id, buffer, buffer.Length, out n), "rc_character_poll_events");
                for (int i = 0; i < n; ++i) events.Add(buffer[i]);
            } while (n == buffer.Length);
            return events;
        }

        /// <summary>Destroys the character. Idempotent; a no-op once its world is disposed.</summary>
        public void Dispose()
        {
            if (_disposed) return;
            _disposed = true;
            if (Native.rc_character_is_valid(_id) != 0) ReactCLib.Check(Native.rc_character_destroy(_id), "rc_character_destroy");
        }
    }

    /// <summary>A motion clip (react_c_motion.h): BVH load/save, sampling, recording.</summary>
    public sealed class Motion : IDisposable
    {
        rc_motion_id _id;
        bool _disposed;

        Motion(rc_motion_id id) { _id = id; }

        public rc_motion_id Id { get { return _id; } }
        public bool IsValid { get { return Native.rc_motion_is_valid(_id) != 0; } }

        public static Motion Load(string path)
        {
            rc_motion_id id;
            ReactCLib.Check(Native.rc_motion_load_bvh(path, IntPtr.Zero, out id), "rc_motion_load_bvh");
            return new Motion(id);
        }

        public static Motion Load(string path, rc_motion_load_def def)
        {
            rc_motion_id id;
            ReactCLib.Check(Native.rc_motion_load_bvh(path, ref def, out id), "rc_motion_load_bvh");
            return new Motion(id);
        }

        public static Motion FromText(string text)
        {
            byte[] data = Encoding.UTF8.GetBytes(text);
            rc_motion_id id;
            ReactCLib.Check(Native.rc_motion_load_bvh_memory(data, data.Length, IntPtr.Zero, out id), "rc_motion_load_bvh_memory");
            return new Motion(id);
        }

        public static Motion FromText(string text, rc_motion_load_def def)
        {
            byte[] data = Encoding.UTF8.GetBytes(text);
            rc_motion_id id;
            ReactCLib.Check(Native.rc_motion_load_bvh_memory(data, data.Length, ref def, out id), "rc_motion_load_bvh_memory");
            return new Motion(id);
        }

        /// <summary>An empty motion on source's skeleton, for recording.</summary>
        public static Motion Recording(Motion source, float frameTime)
        {
            rc_motion_id id;
            ReactCLib.Check(Native.rc_motion_create_recording(source._id, frameTime, out id), "rc_motion_create_recording");
            return new Motion(id);
        }

        public void Save(string path, float scale)
        {
            ReactCLib.Check(Native.rc_motion_save_bvh(_id, path, scale), "rc_motion_save_bvh");
        }

        public string ToText(float scale)
        {
            int n;
            ReactCLib.Check(Native.rc_motion_save_bvh_memory(_id, scale, null, 0, out n), "rc_motion_save_bvh_memory");
            var buf = new byte[n + 1];
            ReactCLib.Check(Native.rc_motion_save_bvh_memory(_id, scale, buf, buf.Length, out n), "rc_motion_save_bvh_memory");
            return Encoding.UTF8.GetString(buf, 0, n);
        }

        int GetInt(int result, int value, string fn) { ReactCLib.Check(result, fn); return value; }

        public int FrameCount { get { int n; return GetInt(Native.rc_motion_get_frame_count(_id, out n), n, "rc_motion_get_frame_count"); } }
        public int JointCount { get { int n; return GetInt(Native.rc_motion_get_joint_count(_id, out n), n, "rc_motion_get_joint_count"); } }
        public int ChannelCount { get { int n; return GetInt(Native.rc_motion_get_channel_count(_id, out n), n, "rc_motion_get_channel_count"); } }
        public bool HasReferenceFrame { get { int n; return GetInt(Native.rc_motion_has_reference_frame(_id, out n), n, "rc_motion_has_reference_frame") != 0; } }
        public int SkeletonConvention { get { int n; return GetInt(Native.rc_motion_get_skeleton_convention(_id, out n), n, "rc_motion_get_skeleton_convention"); } }
        public float FrameTime { get { float f; ReactCLib.Check(Native.rc_motion_get_frame_time(_id, out f), "rc_motion_get_frame_time"); return f; } }
        public float Duration { get { float f; ReactCLib.Check(Native.rc_motion_get_duration(_id, out f), "rc_motion_get_duration"); return f; } }

        public void DropFrames(int first, int count) { ReactCLib.Check(Native.rc_motion_drop_frames(_id, first, count), "rc_motion_drop_frames"); }

        public string JointName(int joint)
        {
            var buf = new byte[256];
            int n;
            ReactCLib.Check(Native.rc_motion_get_joint_name(_id, joint, buf, buf.Length, out n), "rc_motion_get_joint_name");
            return Encoding.UTF8.GetString(buf, 0, n);
        }

        public int FindJoint(string name) { int j; return GetInt(Native.rc_motion_find_joint(_id, name, out j), j, "rc_motion_find_joint"); }
        public int JointParent(int joint) { int p; return GetInt(Native.rc_motion_get_joint_parent(_id, joint, out p), p, "rc_motion_get_joint_parent"); }
        public Vec3 JointOffset(int joint) { Vec3 o; ReactCLib.Check(Native.rc_motion_get_joint_offset(_id, joint, out o), "rc_motion_get_joint_offset"); return o; }

        /// <summary>The joint's RC.CHANNEL_* types in file order; first: its first value's index.</summary>
        public int[] JointChannels(int joint, out int first)
        {
            var types = new int[6];
            int n;
            ReactCLib.Check(Native.rc_motion_get_joint_channels(_id, joint, types, out n, out first), "rc_motion_get_joint_channels");
            Array.Resize(ref types, n);
            return types;
        }

        public float[] Frame(int frame)
        {
            int n;
            ReactCLib.Check(Native.rc_motion_get_frame(_id, frame, null, 0, out n), "rc_motion_get_frame");
            var values = new float[n];
            ReactCLib.Check(Native.rc_motion_get_frame(_id, frame, values, n, out n), "rc_motion_get_frame");
            return values;
        }

        public void SampleJoints(double t, int loop, out Quat[] rotations, out Vec3[] translations)
        {
            int j = JointCount, n;
            rotations = new Quat[j];
            translations = new Vec3[j];
            ReactCLib.Check(Native.rc_motion_sample_joints(_id, t, loop, rotations, translations, j, out n), "rc_motion_sample_joints");
        }

        public rc_pose SamplePose(double t, int loop)
        {
            rc_pose p;
            ReactCLib.Check(Native.rc_motion_sample_pose(_id, t, loop, out p, IntPtr.Zero), "rc_motion_sample_pose");
            return p;
        }

        public rc_pose SamplePose(double t, int loop, out rc_retarget_error error)
        {
            rc_pose p;
            ReactCLib.Check(Native.rc_motion_sample_pose(_id, t, loop, out p, out error), "rc_motion_sample_pose");
            return p;
        }

        public rc_pose[] Poses(out rc_retarget_error[] errors)
        {
            int n;
            ReactCLib.Check(Native.rc_motion_get_poses(_id, null, null, 0, out n), "rc_motion_get_poses");
            var poses = new rc_pose[n];
            errors = new rc_retarget_error[n];
            ReactCLib.Check(Native.rc_motion_get_poses(_id, poses, errors, n, out n), "rc_motion_get_poses");
            return poses;
        }

        public void DetectContacts() { ReactCLib.Check(Native.rc_motion_detect_contacts(_id, IntPtr.Zero), "rc_motion_detect_contacts"); }
        public void DetectContacts(rc_contact_def def) { ReactCLib.Check(Native.rc_motion_detect_contacts(_id, ref def), "rc_motion_detect_contacts"); }
        public Int2 Contacts(int frame) { Int2 c; ReactCLib.Check(Native.rc_motion_get_contacts(_id, frame, out c), "rc_motion_get_contacts"); return c; }
        public void SetContacts(int frame, Int2 contact) { ReactCLib.Check(Native.rc_motion_set_contacts(_id, frame, ref contact), "rc_motion_set_contacts"); }

        public void MapBody(int slot, string jointName) { ReactCLib.Check(Native.rc_motion_map_body(_id, slot, jointName), "rc_motion_map_body"); }
        public int BodyJoint(int slot) { int j; return GetInt(Native.rc_motion_get_body_joint(_id, slot, out j), j, "rc_motion_get_body_joint"); }

        /// <summary>True if sampling poses works; otherwise reason says why.</summary>
        public bool IsMapped(out string reason)
        {
            int ready;
            ReactCLib.Check(Native.rc_motion_is_mapped(_id, out ready), "rc_motion_is_mapped");
            reason = ready != 0 ? "" : ReactCLib.LastError;
            return ready != 0;
        }

        public rc_proportions FitProportions(out float height)
        {
            rc_proportions p;
            ReactCLib.Check(Native.rc_motion_fit_proportions(_id, out p, out height), "rc_motion_fit_proportions");
            return p;
        }

        public void SetTarget(float height) { ReactCLib.Check(Native.rc_motion_set_target(_id, height, IntPtr.Zero), "rc_motion_set_target"); }
        public void SetTarget(float height, rc_proportions proportions) { ReactCLib.Check(Native.rc_motion_set_target(_id, height, ref proportions), "rc_motion_set_target"); }

        public Quat[] PoseToJoints(rc_pose pose, out Vec3 rootTranslation)
        {
            int j = JointCount, n;
            var rotations = new Quat[j];
            ReactCLib.Check(Native.rc_motion_pose_to_joints(_id, ref pose, rotations, out rootTranslation, j, out n), "rc_motion_pose_to_joints");
            return rotations;
        }

        public float[] PoseToChannels(rc_pose pose)
        {
            int c = ChannelCount, n;
            var values = new float[c];
            ReactCLib.Check(Native.rc_motion_pose_to_channels(_id, ref pose, values, c, out n), "rc_motion_pose_to_channels");
            return values;
        }

        public void AppendPose(rc_pose pose) { ReactCLib.Check(Native.rc_motion_append_pose(_id, ref pose), "rc_motion_append_pose"); }
        public void AppendFrame(float[] values) { ReactCLib.Check(Native.rc_motion_append_frame(_id, values, values.Length), "rc_motion_append_frame"); }

        public void Dispose()
        {
            if (_disposed) return;
            _disposed = true;
            if (Native.rc_motion_is_valid(_id) != 0) ReactCLib.Check(Native.rc_motion_destroy(_id), "rc_motion_destroy");
        }

        /// <summary>BVH text of a one-frame bind-pose skeleton with Unity Humanoid joint names that
        /// matches the ragdoll of these proportions (rc_motion_fit_proportions gives them back):
        /// a source skeleton for Recording() when there is no clip. Same as the Python binding's
        /// react_c.humanoid_skeleton_bvh().</summary>
        public static string HumanoidSkeletonBvh(rc_proportions p, float frameTime)
        {
            var inv = System.Globalization.CultureInfo.InvariantCulture;
            var sb = new StringBuilder("HIERARCHY\n");
            int channels = 0;
            Action<string, string, float, float, float, int, bool> joint = (kind, name, x, y, z, depth, root) =>
            {
                string ind = new string('\t', depth);
                sb.Append(ind).Append(kind).Append(' ').Append(name).Append('\n').Append(ind).Append("{\n");
                sb.Append(ind).Append(string.Format(inv, "\tOFFSET {0:F6} {1:F6} {2:F6}\n", x, y, z));
                sb.Append(ind).Append(root ? "\tCHANNELS 6 Xposition Yposition Zposition Zrotation Xrotation Yrotation\n"
                                           : "\tCHANNELS 3 Zrotation Xrotation Yrotation\n");
                channels += root ? 6 : 3;
            };
            Action<float, float, float, int> end = (x, y, z, depth) =>
            {
                string ind = new string('\t', depth);
                sb.Append(ind).Append("End Site\n").Append(ind).Append("{\n");
                sb.Append(ind).Append(string.Format(inv, "\tOFFSET {0:F6} {1:F6} {2:F6}\n", x, y, z)).Append(ind).Append("}\n");
            };
            Action<int> close = depth => sb.Append(new string('\t', depth)).Append("}\n");

            joint("ROOT", "Hips", 0, 0, 0, 0, true);
            joint("JOINT", "Spine", 0, p.pelvis_depth, 0, 1, false);
            joint("JOINT", "Chest", 0, p.abdomen, 0, 2, false);
            joint("JOINT", "Neck", 0, p.chest, 0, 3, false);
            joint("JOINT", "Head", 0, 0.25f * p.neck_head, 0, 4, false);
            end(0, 0.75f * p.neck_head, 0, 5);
            close(4);
            close(3);
            foreach (var side in new[] { "Left", "Right" })
            {
                float sx = side == "Left" ? 1f : -1f;
                joint("JOINT", side + "UpperArm", sx * 0.5f * p.shoulder_width, p.chest - p.shoulder_drop, 0, 3, false);
                joint("JOINT", side + "LowerArm", 0, -p.upper_arm, 0, 4, false);
                joint("JOINT", side + "Hand", 0, -p.forearm * 2f / 3f, 0, 5, false); // the fitter's wrist
                end(0, -p.forearm / 3f, 0, 6);
                close(5);
                close(4);
                close(3);
            }
            close(2);
            close(1);
            foreach (var side in new[] { "Left", "Right" })
            {
                float sx = side == "Left" ? 1f : -1f;
                float front = p.foot_length - p.heel;
                joint("JOINT", side + "UpperLeg", sx * 0.5f * p.hip_width, 0, 0, 1, false);
                joint("JOINT", side + "LowerLeg", 0, -p.thigh, 0, 2, false);
                joint("JOINT", side + "Foot", 0, -p.shin, 0, 3, false);
                // the fitter takes the toe tip to sit a fifth of the front foot above the sole
                joint("JOINT", side + "Toes", 0, -(p.ankle_height - 0.2f * front), 0.75f * front, 4, false);
                end(0, 0, 0.25f * front, 5);
                close(4);
                close(3);
                close(2);
                close(1);
            }
            close(0);
            var values = new float[channels];
            values[1] = p.pelvis_height; // Hips Yposition: the hip joints' standing height
            sb.Append("MOTION\nFrames: 1\n").Append(string.Format(inv, "Frame Time: {0:F7}\n", frameTime));
            for (int i = 0; i < values.Length; ++i) sb.Append(i > 0 ? " " : "").Append(values[i].ToString("F6", inv));
            return sb.Append('\n').ToString();
        }
    }
}
