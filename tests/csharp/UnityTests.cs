// Tests of the Unity helpers (bindings/csharp/ReactC.Unity.cs) outside Unity: compiled with
// UNITY_5_3_OR_NEWER against the compile-only UnityEngine stand-in in UnityStub/ (NOT Unity;
// its Vector3/Quaternion do plain quaternion math), and run under Mono with the native library.
// The last line printed is "N passed, N failed".
using System;
using System.Linq;
using System.Reflection;
using ReactC;
using ReactC.Unity;
using UnityEngine;

static class UnityTests
{
    static void Assert(bool ok, string what) { if (!ok) throw new Exception("assertion failed: " + what); }
    static void Near(float want, float got, string what)
    {
        if (Math.Abs(want - got) > 1e-5f) throw new Exception(what + ": expected " + want + ", got " + got);
    }
    static void Near(Vector3 a, Vector3 b, string what) { Near(a.x, b.x, what + ".x"); Near(a.y, b.y, what + ".y"); Near(a.z, b.z, what + ".z"); }

    static Quat Mul(Quat a, Quat b)
    {
        return new Quat(a.w * b.x + a.x * b.w + a.y * b.z - a.z * b.y,
                        a.w * b.y - a.x * b.z + a.y * b.w + a.z * b.x,
                        a.w * b.z + a.x * b.y - a.y * b.x + a.z * b.w,
                        a.w * b.w - a.x * b.x - a.y * b.y - a.z * b.z);
    }

    // the library's convention: v' = q v q* (right-handed)
    static Vec3 Rotate(Quat q, Vec3 v)
    {
        Quat r = Mul(Mul(q, new Quat(v.x, v.y, v.z, 0)), new Quat(-q.x, -q.y, -q.z, q.w));
        return new Vec3(r.x, r.y, r.z);
    }

    static Quat RandomQuat(Random rng)
    {
        var q = new Quat((float)rng.NextDouble() * 2 - 1, (float)rng.NextDouble() * 2 - 1, (float)rng.NextDouble() * 2 - 1, (float)rng.NextDouble() * 2 - 1);
        float n = (float)Math.Sqrt(q.x * q.x + q.y * q.y + q.z * q.z + q.w * q.w);
        return new Quat(q.x / n, q.y / n, q.z / n, q.w / n);
    }

    static void TestPointsAndVectors()
    {
        Vector3 u = UnityFrame.ToUnity(new Vec3(1, 2, 3));
        Near(new Vector3(1, 2, -3), u, "z -> -z");
        Vec3 back = UnityFrame.ToReact(u);
        Assert(back.x == 1 && back.y == 2 && back.z == 3, "round trip");
    }

    static void TestQuaternions()
    {
        Quaternion q = UnityFrame.ToUnity(new Quat(0.1f, 0.2f, 0.3f, 0.9f));
        Assert(q.x == -0.1f && q.y == -0.2f && q.z == 0.3f && q.w == 0.9f, "(x, y, z, w) -> (-x, -y, z, w)");
        Quat r = UnityFrame.ToReact(q);
        Assert(r.x == 0.1f && r.y == 0.2f && r.z == 0.3f && r.w == 0.9f, "round trip");
        var rng = new Random(3);
        for (int i = 0; i < 100; ++i)
        {
            Quat a = RandomQuat(rng), b = RandomQuat(rng);
            var v = new Vec3((float)rng.NextDouble(), (float)rng.NextDouble(), (float)rng.NextDouble());
            // converting then rotating equals rotating then converting
            Near(UnityFrame.ToUnity(Rotate(a, v)), UnityFrame.ToUnity(a) * UnityFrame.ToUnity(v), "rotation commutes with the mirror");
            // composition is kept (so relative joint rotations convert like world ones)
            Quaternion ab = UnityFrame.ToUnity(Mul(a, b)), aub = UnityFrame.ToUnity(a) * UnityFrame.ToUnity(b);
            Near(ab.x, aub.x, "compose x"); Near(ab.y, aub.y, "compose y"); Near(ab.z, aub.z, "compose z"); Near(ab.w, aub.w, "compose w");
        }
        rc_transform t = new rc_transform { position = new Vec3(1, 2, 3), rotation = new Quat(0, 0, 0, 1) };
        Vector3 p; Quaternion rot;
        UnityFrame.ToUnity(t, out p, out rot);
        Near(new Vector3(1, 2, -3), p, "transform position");
        Near(1f, rot.w, "transform rotation");
    }

    static void TestHeadingFacesUnityForward()
    {
        float heading = UnityFrame.HeadingFromUnityForward(Vector3.forward);
        Near((float)Math.PI, Math.Abs(heading), "Unity +Z is the library's -Z");
        using (var w = new World())
        {
            rc_character_def d = ReactCLib.DefaultCharacterDef();
            d.heading = heading;
            Character c = w.AddCharacter(d);
            rc_transform[] t = c.GetBodyTransforms();
            // the library's character forward is its +Z: in Unity it must be the Unity forward
            Quaternion pelvis = UnityFrame.ToUnity(t[RC.BODY_PELVIS].rotation);
            Near(Vector3.forward, pelvis * UnityFrame.ToUnity(new Vec3(0, 0, 1)), "facing");
            // and its left is Unity's -X when facing +Z
            Assert(UnityFrame.ToUnity(t[RC.BODY_L_THIGH].position).x < 0, "left thigh on Unity's left");
            Assert(UnityFrame.ToUnity(t[RC.BODY_L_FOOT].position).z > UnityFrame.ToUnity(t[RC.BODY_L_SHIN].position).z - 0.001f, "toes forward");
        }
    }

    static Vector3 V(Vec3 v) { return UnityFrame.ToUnity(v); }

    // The sample's step 4: after a recovery the engine moves its root by the alignment, clears
    // it and sends the target from the moved root; the output must not move (no snap back).
    static void TestAlignmentMovesTheRootWhereTheCharacterRecovered()
    {
        Assert(UnityFrame.IsIdentity(new rc_transform { rotation = new Quat(0, 0, 0, 1) }, 1e-6f), "identity");
        Assert(!UnityFrame.IsIdentity(new rc_transform { position = new Vec3(0, 0, 0.01f), rotation = new Quat(0, 0, 0, 1) }, 1e-6f), "moved");
        using (var w = new World())
        {
            rc_character_def d = ReactCLib.DefaultCharacterDef();
            d.heading = 0.5f;
            d.position = new Vec3(1.5f, 0f, -2f); // away from the origin: the turn moves the root
            Character c = w.AddCharacter(d);
            rc_pose target = c.GetPose(); // a standing "animation": the same pose every frame
            c.ApplyForce(RC.BODY_ABDOMEN, new Vec3(0, 0, 600f), 0.1f); // 60 N*s from behind: steps
            bool back = false;
            for (int i = 0; i < 600 && !back; ++i)
            {
                c.SetTargetPose(ref target);
                w.Step(1f / 60f);
                back = i > 10 && c.Phase == RC.PHASE_KINEMATIC;
            }
            Assert(back, "back in KINEMATIC within 10 s");
            Assert(c.State.step_count >= 1, "the push took steps");
            rc_transform a = c.Alignment;
            Assert(!UnityFrame.IsIdentity(a, 1e-4f), "a recovery leaves an alignment");
            rc_pose output = c.GetPose();
            var before = (rc_transform[])c.GetBodyTransforms().Clone(); // the wrapper reuses its buffer
            // the engine's root (here: the hips) moved by the alignment lands on the output's root
            Vector3 p = V(target.root_position);
            Quaternion r = UnityFrame.ToUnity(target.root_rotation);
            UnityFrame.ApplyAlignment(a, ref p, ref r);
            Near(V(output.root_position), p, "root position realigned");
            Quaternion o = UnityFrame.ToUnity(output.root_rotation);
            Near(Math.Abs(o.x * r.x + o.y * r.y + o.z * r.z + o.w * r.w), 1f, "root rotation realigned");
            // a point carried by the root (a child bone) moves with it: same world transform
            Vector3 local = new Vector3(0.1f, 0.5f, -0.2f);
            Vector3 child = V(target.root_position) + UnityFrame.ToUnity(target.root_rotation) * local;
            Quaternion dummy = Quaternion.identity;
            UnityFrame.ApplyAlignment(a, ref child, ref dummy);
            Near(p + r * local, child, "child follows the root");
            // clear it and send the target from the moved root: the output stays put
            c.ClearAlignment();
            Assert(UnityFrame.IsIdentity(c.Alignment, 1e-6f), "cleared");
            rc_pose moved = target;
            moved.root_position = UnityFrame.ToReact(p);
            moved.root_rotation = UnityFrame.ToReact(r);
            c.SetTargetPose(ref moved);
            var after = (rc_transform[])c.GetBodyTransforms().Clone();
            float worst = 0f;
            for (int b = 0; b < RC.BODY_COUNT; ++b) worst = Math.Max(worst, (V(after[b].position) - V(before[b].position)).magnitude);
            Assert(worst < 1e-3f, "bodies moved " + worst + " m when the alignment was handed to the engine");
            // what the old sample did (target from the old root, alignment cleared): a snap back
            c.SetTargetPose(ref target);
            var snapped = (rc_transform[])c.GetBodyTransforms().Clone();
            float snap = (V(snapped[RC.BODY_PELVIS].position) - V(before[RC.BODY_PELVIS].position)).magnitude;
            Assert(snap > 0.1f, "without the root moved the pelvis would jump " + snap + " m");
            w.Step(1f / 60f);
            Eq(RC.PHASE_KINEMATIC, c.Phase, "still kinematic");
        }
    }

    static void Eq(int want, int got, string what) { if (want != got) throw new Exception(what + ": expected " + want + ", got " + got); }

    static void TestHumanoidMap()
    {
        Assert(HumanoidMap.BodyBones.Length == RC.BODY_COUNT, "14 bones");
        Assert(HumanoidMap.BodyBones.Distinct().Count() == RC.BODY_COUNT, "distinct bones");
        Assert(HumanoidMap.BodyEndBones.Length == RC.BODY_COUNT && HumanoidMap.BindDirections.Length == RC.BODY_COUNT, "tables");
        for (int b = 0; b < RC.BODY_COUNT; ++b)
            Assert(HumanoidMap.BodyForBone(HumanoidMap.BodyBones[b]) == b, "BodyForBone(BodyBones[" + b + "])");
        Assert(HumanoidMap.BodyForBone(HumanBodyBones.LeftHand) == RC.BODY_L_FOREARM, "left hand");
        Assert(HumanoidMap.BodyForBone(HumanBodyBones.RightIndexDistal) == RC.BODY_R_FOREARM, "right finger");
        Assert(HumanoidMap.BodyForBone(HumanBodyBones.LeftToes) == RC.BODY_L_FOOT, "left toes");
        Assert(HumanoidMap.BodyForBone(HumanBodyBones.Neck) == RC.BODY_HEAD, "neck");
        Assert(HumanoidMap.BodyForBone(HumanBodyBones.UpperChest) == RC.BODY_CHEST, "upper chest");
        Assert(HumanoidMap.BodyForBone(HumanBodyBones.LastBone) == -1, "no body");
        // the library's body names agree with the Humanoid bone names' sides
        for (int b = 0; b < RC.BODY_COUNT; ++b)
        {
            string rc = ReactCLib.BodyName(b), unity = HumanoidMap.BodyBones[b].ToString();
            Assert(rc.StartsWith("left") == unity.StartsWith("Left") && rc.StartsWith("right") == unity.StartsWith("Right"), rc + " vs " + unity);
        }
    }

    static int Main()
    {
        int passed = 0, failed = 0;
        foreach (MethodInfo t in typeof(UnityTests).GetMethods(BindingFlags.NonPublic | BindingFlags.Static)
                     .Where(m => m.Name.StartsWith("Test", StringComparison.Ordinal)).OrderBy(m => m.MetadataToken))
        {
            try { t.Invoke(null, null); passed++; Console.WriteLine("PASS " + t.Name); }
            catch (TargetInvocationException e) { failed++; Console.WriteLine("FAIL " + t.Name + ": " + e.InnerException); }
        }
        Console.WriteLine(string.Format("{0} passed, {1} failed", passed, failed));
        return failed > 0 ? 1 : 0;
    }
}
