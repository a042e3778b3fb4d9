// react_c for Unity: conversion between the library's right-handed frame and Unity's
// left-handed one, and the mapping of Unity Humanoid bones onto the 14 ragdoll bodies.
// Compiled only inside Unity (UNITY_5_3_OR_NEWER).
//
// Both frames are Y up with the same X; Unity's Z is the library's -Z. A point or vector
// converts as (x, y, z) -> (x, y, -z); a rotation as (x, y, z, w) -> (-x, -y, z, w) (the
// mirror of a rotation about an axis a is the rotation about -mirror(a)). Both maps are their
// own inverse. The library's character faces +Z, which is Unity's -Z: create a character that
// faces a Unity transform's forward with heading = UnityFrame.HeadingFromUnityForward(forward).
#if UNITY_5_3_OR_NEWER
using System;
using UnityEngine;

namespace ReactC.Unity
{
    public static class UnityFrame
    {
        public static Vector3 ToUnity(Vec3 v) { return new Vector3(v.x, v.y, -v.z); }
        public static Vec3 ToReact(Vector3 v) { return new Vec3(v.x, v.y, -v.z); }
        public static Quaternion ToUnity(Quat q) { return new Quaternion(-q.x, -q.y, q.z, q.w); }
        public static Quat ToReact(Quaternion q) { return new Quat(-q.x, -q.y, q.z, q.w); }

        public static void ToUnity(rc_transform t, out Vector3 position, out Quaternion rotation)
        {
            position = ToUnity(t.position);
            rotation = ToUnity(t.rotation);
        }

        /// <summary>The rc_character_def.heading (rad about +Y, 0 = the library's +Z) that makes
        /// the character face a Unity forward direction.</summary>
        public static float HeadingFromUnityForward(Vector3 forward)
        {
            Vec3 f = ToReact(forward);
            return (float)Math.Atan2(f.x, f.z);
        }

        /// <summary>Moves a Unity pose (a root transform's position and rotation) by the library's
        /// re-alignment (rc_character_get_alignment): p -> R p + t, r -> R r, in Unity's frame.
        /// After a recovery the character stands where the animation, moved by the alignment,
        /// puts it; move the engine's own root by it, then clear it (Character.ClearAlignment)
        /// and feed the target pose from the moved root.</summary>
        public static void ApplyAlignment(rc_transform alignment, ref Vector3 position, ref Quaternion rotation)
        {
            Quaternion r = ToUnity(alignment.rotation);
            position = r * position + ToUnity(alignment.position);
            rotation = r * rotation;
        }

        /// <summary>True for the identity transform (within eps in position and rotation).</summary>
        public static bool IsIdentity(rc_transform t, float eps)
        {
            float w = Math.Abs(t.rotation.w);
            return Math.Abs(t.position.x) <= eps && Math.Abs(t.position.y) <= eps && Math.Abs(t.position.z) <= eps &&
                   Math.Abs(t.rotation.x) <= eps && Math.Abs(t.rotation.y) <= eps && Math.Abs(t.rotation.z) <= eps &&
                   Math.Abs(w - 1f) <= eps;
        }
    }

    /// <summary>Unity Humanoid bones for the ragdoll's bodies.</summary>
    public static class HumanoidMap
    {
        /// <summary>The bone that carries each body, indexed by RC.BODY_*.</summary>
        public static readonly HumanBodyBones[] BodyBones =
        {
            HumanBodyBones.Hips,          // RC_BODY_PELVIS
            HumanBodyBones.Spine,         // RC_BODY_ABDOMEN
            HumanBodyBones.Chest,         // RC_BODY_CHEST
            HumanBodyBones.Head,          // RC_BODY_HEAD
            HumanBodyBones.LeftUpperArm,  // RC_BODY_L_UPPER_ARM
            HumanBodyBones.LeftLowerArm,  // RC_BODY_L_FOREARM
            HumanBodyBones.RightUpperArm, // RC_BODY_R_UPPER_ARM
            HumanBodyBones.RightLowerArm, // RC_BODY_R_FOREARM
            HumanBodyBones.LeftUpperLeg,  // RC_BODY_L_THIGH
            HumanBodyBones.LeftLowerLeg,  // RC_BODY_L_SHIN
            HumanBodyBones.LeftFoot,      // RC_BODY_L_FOOT
            HumanBodyBones.RightUpperLeg, // RC_BODY_R_THIGH
            HumanBodyBones.RightLowerLeg, // RC_BODY_R_SHIN
            HumanBodyBones.RightFoot,     // RC_BODY_R_FOOT
        };

        /// <summary>The bone at the far end of each body (to align bone directions at
        /// calibration), or LastBone where there is none (pelvis, head).</summary>
        public static readonly HumanBodyBones[] BodyEndBones =
        {
            HumanBodyBones.LastBone,
            HumanBodyBones.Chest,
            HumanBodyBones.Neck,
            HumanBodyBones.LastBone,
            HumanBodyBones.LeftLowerArm,
            HumanBodyBones.LeftHand,
            HumanBodyBones.RightLowerArm,
            HumanBodyBones.RightHand,
            HumanBodyBones.LeftLowerLeg,
            HumanBodyBones.LeftFoot,
            HumanBodyBones.LeftToes,
            HumanBodyBones.RightLowerLeg,
            HumanBodyBones.RightFoot,
            HumanBodyBones.RightToes,
        };

        /// <summary>The direction from each body's bone to its end bone in the library's bind
        /// pose, in the character's own frame (library axes, facing +Z): limbs hang down, the
        /// spine points up, the feet point forward.</summary>
        public static readonly Vec3[] BindDirections =
        {
            new Vec3(0, 1, 0), new Vec3(0, 1, 0), new Vec3(0, 1, 0), new Vec3(0, 1, 0),
            new Vec3(0, -1, 0), new Vec3(0, -1, 0), new Vec3(0, -1, 0), new Vec3(0, -1, 0),
            new Vec3(0, -1, 0), new Vec3(0, -1, 0), new Vec3(0, 0, 1),
            new Vec3(0, -1, 0), new Vec3(0, -1, 0), new Vec3(0, 0, 1),
        };

        /// <summary>The ragdoll body (RC.BODY_*) a bone moves with, or -1 (eyes, jaw and fingers
        /// follow their parents; a push on them goes to the nearest body).</summary>
        public static int BodyForBone(HumanBodyBones bone)
        {
            switch (bone)
            {
                case HumanBodyBones.Hips: return RC.BODY_PELVIS;
                case HumanBodyBones.Spine: return RC.BODY_ABDOMEN;
                case HumanBodyBones.Chest:
                case HumanBodyBones.UpperChest:
                case HumanBodyBones.LeftShoulder:
                case HumanBodyBones.RightShoulder: return RC.BODY_CHEST;
                case HumanBodyBones.Neck:
                case HumanBodyBones.Head:
                case HumanBodyBones.Jaw:
                case HumanBodyBones.LeftEye:
                case HumanBodyBones.RightEye: return RC.BODY_HEAD;
                case HumanBodyBones.LeftUpperArm: return RC.BODY_L_UPPER_ARM;
                case HumanBodyBones.LeftLowerArm:
                case HumanBodyBones.LeftHand: return RC.BODY_L_FOREARM;
                case HumanBodyBones.RightUpperArm: return RC.BODY_R_UPPER_ARM;
                case HumanBodyBones.RightLowerArm:
                case HumanBodyBones.RightHand: return RC.BODY_R_FOREARM;
                case HumanBodyBones.LeftUpperLeg: return RC.BODY_L_THIGH;
                case HumanBodyBones.LeftLowerLeg: return RC.BODY_L_SHIN;
                case HumanBodyBones.LeftFoot:
                case HumanBodyBones.LeftToes: return RC.BODY_L_FOOT;
                case HumanBodyBones.RightUpperLeg: return RC.BODY_R_THIGH;
                case HumanBodyBones.RightLowerLeg: return RC.BODY_R_SHIN;
                case HumanBodyBones.RightFoot:
                case HumanBodyBones.RightToes: return RC.BODY_R_FOOT;
                default:
                    string n = bone.ToString();
                    if (n.StartsWith("Left", StringComparison.Ordinal)) return RC.BODY_L_FOREARM;   // left fingers
                    if (n.StartsWith("Right", StringComparison.Ordinal)) return RC.BODY_R_FOREARM; // right fingers
                    return -1;
            }
        }
    }
}
#endif
