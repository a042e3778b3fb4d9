// COMPILE-ONLY STAND-IN FOR UNITY. This is NOT Unity and NOT UnityEngine.dll.
//
// It declares just enough of UnityEngine's public surface (names and signatures as Unity
// documents them) for the react_c binding's Unity helpers and the Unity sample to compile with
// mcs outside Unity. Vector3 and Quaternion hold real math so that the frame-conversion tests
// can run; everything that needs the engine (transforms, animators, input, physics, gizmos)
// throws NotSupportedException. Never ship it; inside Unity the real UnityEngine is used.
using System;

namespace AOT
{
    [AttributeUsage(AttributeTargets.Method)]
    public sealed class MonoPInvokeCallbackAttribute : Attribute
    {
        public MonoPInvokeCallbackAttribute(Type type) { }
    }
}

namespace UnityEngine
{
    static class Stub
    {
        public static Exception Fail() { return new NotSupportedException("UnityEngine compile-only stub: not Unity"); }
    }

    public struct Vector3
    {
        public float x, y, z;
        public Vector3(float x, float y, float z) { this.x = x; this.y = y; this.z = z; }
        public static Vector3 zero { get { return new Vector3(0, 0, 0); } }
        public static Vector3 up { get { return new Vector3(0, 1, 0); } }
        public static Vector3 forward { get { return new Vector3(0, 0, 1); } }
        public static Vector3 one { get { return new Vector3(1, 1, 1); } }
        public float magnitude { get { return (float)Math.Sqrt(x * x + y * y + z * z); } }
        public float sqrMagnitude { get { return x * x + y * y + z * z; } }
        public Vector3 normalized { get { float m = magnitude; return m > 1e-5f ? this / m : zero; } }
        public static Vector3 operator +(Vector3 a, Vector3 b) { return new Vector3(a.x + b.x, a.y + b.y, a.z + b.z); }
        public static Vector3 operator -(Vector3 a, Vector3 b) { return new Vector3(a.x - b.x, a.y - b.y, a.z - b.z); }
        public static Vector3 operator -(Vector3 a) { return new Vector3(-a.x, -a.y, -a.z); }
        public static Vector3 operator *(Vector3 a, float s) { return new Vector3(a.x * s, a.y * s, a.z * s); }
        public static Vector3 operator *(float s, Vector3 a) { return new Vector3(a.x * s, a.y * s, a.z * s); }
        public static Vector3 operator /(Vector3 a, float s) { return new Vector3(a.x / s, a.y / s, a.z / s); }
        public static float Dot(Vector3 a, Vector3 b) { return a.x * b.x + a.y * b.y + a.z * b.z; }
        public static Vector3 Cross(Vector3 a, Vector3 b)
        {
            return new Vector3(a.y * b.z - a.z * b.y, a.z * b.x - a.x * b.z, a.x * b.y - a.y * b.x);
        }
        public static float Distance(Vector3 a, Vector3 b) { return (a - b).magnitude; }
        public static Vector3 Scale(Vector3 a, Vector3 b) { return new Vector3(a.x * b.x, a.y * b.y, a.z * b.z); }
        public override string ToString() { return string.Format("({0:F3}, {1:F3}, {2:F3})", x, y, z); }
    }

    public struct Vector2
    {
        public float x, y;
        public Vector2(float x, float y) { this.x = x; this.y = y; }
        public static implicit operator Vector3(Vector2 v) { return new Vector3(v.x, v.y, 0f); }
        public static implicit operator Vector2(Vector3 v) { return new Vector2(v.x, v.y); }
    }

    public struct Quaternion
    {
        public float x, y, z, w;
        public Quaternion(float x, float y, float z, float w) { this.x = x; this.y = y; this.z = z; this.w = w; }
        public static Quaternion identity { get { return new Quaternion(0, 0, 0, 1); } }
        public static Quaternion operator *(Quaternion a, Quaternion b)
        {
            return new Quaternion(
                a.w * b.x + a.x * b.w + a.y * b.z - a.z * b.y,
                a.w * b.y - a.x * b.z + a.y * b.w + a.z * b.x,
                a.w * b.z + a.x * b.y - a.y * b.x + a.z * b.w,
                a.w * b.w - a.x * b.x - a.y * b.y - a.z * b.z);
        }
        public static Vector3 operator *(Quaternion q, Vector3 v)
        {
            // v + 2 w (u x v) + 2 u x (u x v), u = (x, y, z)
            var u = new Vector3(q.x, q.y, q.z);
            Vector3 t = 2f * Vector3.Cross(u, v);
            return v + q.w * t + Vector3.Cross(u, t);
        }
        public static Quaternion Inverse(Quaternion q)
        {
            float n = q.x * q.x + q.y * q.y + q.z * q.z + q.w * q.w;
            return new Quaternion(-q.x / n, -q.y / n, -q.z / n, q.w / n);
        }
        public static Quaternion AngleAxis(float degrees, Vector3 axis)
        {
            Vector3 a = axis.normalized;
            double h = degrees * Math.PI / 360.0;
            float s = (float)Math.Sin(h);
            return new Quaternion(a.x * s, a.y * s, a.z * s, (float)Math.Cos(h));
        }
        public static Quaternion FromToRotation(Vector3 from, Vector3 to)
        {
            Vector3 f = from.normalized, t = to.normalized;
            float d = Vector3.Dot(f, t);
            if (d < -0.999999f)
            {
                Vector3 axis = Vector3.Cross(new Vector3(1, 0, 0), f);
                if (axis.sqrMagnitude < 1e-6f) axis = Vector3.Cross(new Vector3(0, 1, 0), f);
                return AngleAxis(180f, axis);
            }
            Vector3 c = Vector3.Cross(f, t);
            var q = new Quaternion(c.x, c.y, c.z, 1f + d);
            float n = (float)Math.Sqrt(q.x * q.x + q.y * q.y + q.z * q.z + q.w * q.w);
            return new Quaternion(q.x / n, q.y / n, q.z / n, q.w / n);
        }
        public static Quaternion LookRotation(Vector3 forward) { throw Stub.Fail(); }
        public override string ToString() { return string.Format("({0:F4}, {1:F4}, {2:F4}, {3:F4})", x, y, z, w); }
    }

    public struct Color
    {
        public float r, g, b, a;
        public Color(float r, float g, float b, float a) { this.r = r; this.g = g; this.b = b; this.a = a; }
        public Color(float r, float g, float b) : this(r, g, b, 1f) { }
        public static Color red { get { return new Color(1, 0, 0); } }
        public static Color green { get { return new Color(0, 1, 0); } }
        public static Color yellow { get { return new Color(1, 0.92f, 0.016f); } }
        public static Color cyan { get { return new Color(0, 1, 1); } }
    }

    public struct Matrix4x4
    {
        public static Matrix4x4 identity { get { throw Stub.Fail(); } }
        public static Matrix4x4 TRS(Vector3 pos, Quaternion q, Vector3 s) { throw Stub.Fail(); }
    }

    public struct Ray
    {
        public Vector3 origin { get; set; }
        public Vector3 direction { get; set; }
        public Ray(Vector3 origin, Vector3 direction) : this() { this.origin = origin; this.direction = direction; }
        public Vector3 GetPoint(float distance) { return origin + direction * distance; }
    }

    public struct RaycastHit
    {
        public Vector3 point { get { throw Stub.Fail(); } }
        public float distance { get { throw Stub.Fail(); } }
        public Transform transform { get { throw Stub.Fail(); } }
    }

    public enum HumanBodyBones
    {
        Hips = 0, LeftUpperLeg = 1, RightUpperLeg = 2, LeftLowerLeg = 3, RightLowerLeg = 4, LeftFoot = 5,
        RightFoot = 6, Spine = 7, Chest = 8, Neck = 9, Head = 10, LeftShoulder = 11, RightShoulder = 12,
        LeftUpperArm = 13, RightUpperArm = 14, LeftLowerArm = 15, RightLowerArm = 16, LeftHand = 17,
        RightHand = 18, LeftToes = 19, RightToes = 20, LeftEye = 21, RightEye = 22, Jaw = 23,
        LeftThumbProximal = 24, LeftThumbIntermediate = 25, LeftThumbDistal = 26, LeftIndexProximal = 27,
        LeftIndexIntermediate = 28, LeftIndexDistal = 29, LeftMiddleProximal = 30, LeftMiddleIntermediate = 31,
        LeftMiddleDistal = 32, LeftRingProximal = 33, LeftRingIntermediate = 34, LeftRingDistal = 35,
        LeftLittleProximal = 36, LeftLittleIntermediate = 37, LeftLittleDistal = 38, RightThumbProximal = 39,
        RightThumbIntermediate = 40, RightThumbDistal = 41, RightIndexProximal = 42, RightIndexIntermediate = 43,
        RightIndexDistal = 44, RightMiddleProximal = 45, RightMiddleIntermediate = 46, RightMiddleDistal = 47,
        RightRingProximal = 48, RightRingIntermediate = 49, RightRingDistal = 50, RightLittleProximal = 51,
        RightLittleIntermediate = 52, RightLittleDistal = 53, UpperChest = 54, LastBone = 55
    }

    public enum KeyCode { None = 0, Space = 32, R = 114 }

    public class Object
    {
        public string name { get { throw Stub.Fail(); } set { throw Stub.Fail(); } }
        public static implicit operator bool(Object o) { return !ReferenceEquals(o, null); }
    }

    public class Component : Object
    {
        public Transform transform { get { throw Stub.Fail(); } }
        public GameObject gameObject { get { throw Stub.Fail(); } }
        public T GetComponent<T>() { throw Stub.Fail(); }
    }

    public class Behaviour : Component
    {
        public bool enabled { get { throw Stub.Fail(); } set { throw Stub.Fail(); } }
        public bool isActiveAndEnabled { get { throw Stub.Fail(); } }
    }

    public class MonoBehaviour : Behaviour { }

    public class GameObject : Object
    {
        public Transform transform { get { throw Stub.Fail(); } }
    }

    public class Transform : Component
    {
        public Vector3 position { get { throw Stub.Fail(); } set { throw Stub.Fail(); } }
        public Quaternion rotation { get { throw Stub.Fail(); } set { throw Stub.Fail(); } }
        public Vector3 localPosition { get { throw Stub.Fail(); } set { throw Stub.Fail(); } }
        public Quaternion localRotation { get { throw Stub.Fail(); } set { throw Stub.Fail(); } }
        public Vector3 forward { get { throw Stub.Fail(); } }
        public Transform parent { get { throw Stub.Fail(); } }
        public bool IsChildOf(Transform parent) { throw Stub.Fail(); }
        public void SetPositionAndRotation(Vector3 position, Quaternion rotation) { throw Stub.Fail(); }
    }

    public class Animator : Behaviour
    {
        public bool isHuman { get { throw Stub.Fail(); } }
        public float humanScale { get { throw Stub.Fail(); } }
        public Transform GetBoneTransform(HumanBodyBones bone) { throw Stub.Fail(); }
    }

    public class Camera : Behaviour
    {
        public static Camera main { get { throw Stub.Fail(); } }
        public Ray ScreenPointToRay(Vector3 position) { throw Stub.Fail(); }
    }

    public static class Physics
    {
        public static bool Raycast(Ray ray, out RaycastHit hit, float maxDistance) { throw Stub.Fail(); }
    }

    public static class Input
    {
        public static Vector3 mousePosition { get { throw Stub.Fail(); } }
        public static bool GetMouseButtonDown(int button) { throw Stub.Fail(); }
        public static bool GetKeyDown(KeyCode key) { throw Stub.Fail(); }
    }

    public static class Time
    {
        public static float deltaTime { get { throw Stub.Fail(); } }
        public static int frameCount { get { throw Stub.Fail(); } }
    }

    public static class Debug
    {
        public static void Log(object message) { Console.WriteLine(message); }
        public static void LogWarning(object message) { Console.WriteLine(message); }
        public static void LogError(object message) { Console.Error.WriteLine(message); }
    }

    public static class Mathf
    {
        public const float Rad2Deg = 57.29578f, Deg2Rad = 0.01745329f;
        public static float Max(float a, float b) { return a > b ? a : b; }
        public static float Min(float a, float b) { return a < b ? a : b; }
        public static float Abs(float a) { return Math.Abs(a); }
    }

    public static class Gizmos
    {
        public static Color color { get { throw Stub.Fail(); } set { throw Stub.Fail(); } }
        public static Matrix4x4 matrix { get { throw Stub.Fail(); } set { throw Stub.Fail(); } }
        public static void DrawWireCube(Vector3 center, Vector3 size) { throw Stub.Fail(); }
        public static void DrawLine(Vector3 from, Vector3 to) { throw Stub.Fail(); }
        public static void DrawSphere(Vector3 center, float radius) { throw Stub.Fail(); }
    }

    [AttributeUsage(AttributeTargets.Field)] public sealed class SerializeField : Attribute { }
    [AttributeUsage(AttributeTargets.Field)] public sealed class HeaderAttribute : Attribute { public HeaderAttribute(string header) { } }
    [AttributeUsage(AttributeTargets.Field)] public sealed class TooltipAttribute : Attribute { public TooltipAttribute(string tooltip) { } }
    [AttributeUsage(AttributeTargets.Field)] public sealed class RangeAttribute : Attribute { public RangeAttribute(float min, float max) { } }
    [AttributeUsage(AttributeTargets.Class, AllowMultiple = true)] public sealed class RequireComponent : Attribute { public RequireComponent(Type type) { } }
    [AttributeUsage(AttributeTargets.Class)] public sealed class DisallowMultipleComponent : Attribute { }
    [AttributeUsage(AttributeTargets.Class)] public sealed class AddComponentMenu : Attribute { public AddComponentMenu(string menuName) { } }
}
