// Tests of the C# binding (bindings/csharp) against the native library, run under Mono:
//   mcs -out:Tests.exe tests/csharp/Tests.cs bindings/csharp/ReactC.Native.cs bindings/csharp/ReactC.cs
//   cp build/libreact_c.so .  &&  mono Tests.exe --repo . --lib build/libreact_c.so
// The last line printed is "N passed, N failed" (", N skipped" after it when some were); the
// exit code is 1 when any test failed.
using System;
using System.Collections.Generic;
using System.Diagnostics;
using System.IO;
using System.Linq;
using System.Reflection;
using System.Reflection.Emit;
using System.Runtime.InteropServices;
using System.Text;
using System.Text.RegularExpressions;
using ReactC;

class SkipException : Exception { public SkipException(string why) : base(why) { } }

static class Tests
{
    static string Repo = ".";
    static string LibPath = "";
    const float Dt = 1f / 60f;

    // ---------------------------------------------------------------------------------------
    // harness
    // ---------------------------------------------------------------------------------------

    static void Assert(bool ok, string what) { if (!ok) throw new Exception("assertion failed: " + what); }
    static void Eq<T>(T want, T got, string what)
    {
        if (!EqualityComparer<T>.Default.Equals(want, got)) throw new Exception(what + ": expected " + want + ", got " + got);
    }
    static void Near(double want, double got, double tol, string what)
    {
        if (!(Math.Abs(want - got) <= tol)) throw new Exception(what + ": expected " + want + " +- " + tol + ", got " + got);
    }

    /// <summary>The call must throw ReactCException with this code and a message.</summary>
    static ReactCException Throws(int code, Action call, string what)
    {
        try { call(); }
        catch (ReactCException e)
        {
            if (e.Code != code) throw new Exception(what + ": expected " + ReactCLib.ResultString(code) + ", got " + e.Message);
            Assert(e.CodeName == ReactCLib.ResultString(code), what + ": code name");
            Assert(e.NativeMessage.Length > 0, what + ": the library gave no message");
            return e;
        }
        throw new Exception(what + ": no exception (expected " + ReactCLib.ResultString(code) + ")");
    }

    /// <summary>A raw call's result must be this code (and set a message).</summary>
    static void Code(int code, int result, string what)
    {
        if (result != code) throw new Exception(what + ": expected " + ReactCLib.ResultString(code) + ", got " + ReactCLib.ResultString(result) + " " + ReactCLib.LastError);
        if (code < 0) Assert(ReactCLib.LastError.Length > 0, what + ": no message");
    }

    static byte[] Bytes<T>(T value) where T : struct
    {
        int n = Marshal.SizeOf(typeof(T));
        var buf = new byte[n];
        IntPtr p = Marshal.AllocHGlobal(n);
        try { Marshal.StructureToPtr(value, p, false); Marshal.Copy(p, buf, 0, n); }
        finally { Marshal.FreeHGlobal(p); }
        return buf;
    }

    static bool SameBytes<T>(T a, T b) where T : struct { return Bytes(a).SequenceEqual(Bytes(b)); }

    static void Run(World w, float seconds) { for (int i = 0; i < (int)Math.Round(seconds / Dt); ++i) w.Step(Dt); }

    static string HeaderText()
    {
        string inc = Path.Combine(Repo, "include");
        if (!Directory.Exists(inc)) throw new SkipException("no include/ at " + Repo + " (pass --repo)");
        var sb = new StringBuilder();
        foreach (string f in Directory.GetFiles(inc, "react_c*.h").OrderBy(x => x)) sb.Append(File.ReadAllText(f)).Append('\n');
        return sb.ToString();
    }

    static string StripComments(string code)
    {
        code = Regex.Replace(code, @"/\*.*?\*/", " ", RegexOptions.Singleline);
        return Regex.Replace(code, @"//[^\n]*", " ");
    }

    static Dictionary<string, List<string>> HeaderStructs()
    {
        var result = new Dictionary<string, List<string>>();
        string code = StripComments(HeaderText());
        foreach (Match m in Regex.Matches(code, @"typedef\s+struct\s+(rc_\w+)\s*\{(.*?)\}\s*(rc_\w+)\s*;", RegexOptions.Singleline))
        {
            var fields = new List<string>();
            foreach (string d in m.Groups[2].Value.Split(';'))
            {
                string decl = Regex.Replace(d.Trim(), @"\[[^\]]*\]", "");
                if (decl.Length == 0) continue;
                var words = Regex.Matches(decl, @"\w+");
                fields.Add(words[words.Count - 1].Value);
            }
            result[m.Groups[3].Value] = fields;
        }
        return result;
    }

    static string RunProcess(string file, string args)
    {
        var psi = new ProcessStartInfo(file, args) { RedirectStandardOutput = true, RedirectStandardError = true, UseShellExecute = false };
        using (var p = Process.Start(psi))
        {
            string output = p.StandardOutput.ReadToEnd();
            string err = p.StandardError.ReadToEnd();
            p.WaitForExit();
            if (p.ExitCode != 0) throw new Exception(file + " " + args + " failed: " + err);
            return output;
        }
    }

    static Type[] MirroredStructs()
    {
        return typeof(Native).Assembly.GetTypes()
            .Where(t => t.IsValueType && t.Name.StartsWith("rc_", StringComparison.Ordinal) && t.Namespace == "ReactC")
            .OrderBy(t => t.Name).ToArray();
    }

    static string[] NativeFunctionNames()
    {
        return typeof(Native).GetMethods(BindingFlags.Public | BindingFlags.Static)
            .Where(m => (m.Attributes & MethodAttributes.PinvokeImpl) != 0)
            .Select(m => m.Name).Distinct().OrderBy(n => n).ToArray();
    }

    // ---------------------------------------------------------------------------------------
    // layout and coverage
    // ---------------------------------------------------------------------------------------

    static void TestStructLayoutsAgainstNative()
    {
        var unknown = new List<string>();
        foreach (Type t in MirroredStructs())
        {
            int size = ReactCLib.StructSize(t.Name);
            if (size == -1) { unknown.Add(t.Name); continue; }
            Eq(size, Marshal.SizeOf(t), "sizeof " + t.Name);
            foreach (FieldInfo f in t.GetFields(BindingFlags.Public | BindingFlags.Instance))
            {
                int off = ReactCLib.StructOffset(t.Name, f.Name);
                Assert(off != -1, "the library does not know " + t.Name + "." + f.Name);
                Eq(off, (int)Marshal.OffsetOf(t, f.Name), "offsetof " + t.Name + "." + f.Name);
            }
        }
        if (unknown.Count > 0)
            Console.WriteLine("  note: rc_struct_size does not know " + string.Join(", ", unknown) +
                              " (src/abi_layout.c); checked against the C compiler instead");
    }

    static void TestStructLayoutsAgainstCompiler()
    {
        var structs = HeaderStructs();
        Assert(structs.ContainsKey("rc_pose"), "header parser");
        string cc = new[] { "/usr/bin/cc", "/usr/bin/gcc", "/usr/bin/clang" }.FirstOrDefault(File.Exists);
        if (cc == null) throw new SkipException("no C compiler");
        var src = new StringBuilder("#include <stdio.h>\n#include <stddef.h>\n#include \"react_c.h\"\n");
        foreach (string h in Directory.GetFiles(Path.Combine(Repo, "include"), "react_c_*.h"))
            src.Append("#include \"" + Path.GetFileName(h) + "\"\n");
        src.Append("int main(void) {\n");
        foreach (var s in structs)
        {
            src.AppendFormat("printf(\"{0} - %zu\\n\", sizeof({0}));\n", s.Key);
            foreach (string f in s.Value) src.AppendFormat("printf(\"{0} {1} %zu\\n\", offsetof({0}, {1}));\n", s.Key, f);
        }
        src.Append("return 0; }\n");
        string dir = Path.Combine(Path.GetTempPath(), "rc_cs_layout_" + Process.GetCurrentProcess().Id);
        Directory.CreateDirectory(dir);
        string c = Path.Combine(dir, "layout.c"), exe = Path.Combine(dir, "layout");
        File.WriteAllText(c, src.ToString());
        RunProcess(cc, "-std=c11 -I \"" + Path.Combine(Repo, "include") + "\" \"" + c + "\" -o \"" + exe + "\"");
        string output = RunProcess(exe, "");
        Directory.Delete(dir, true);
        var types = MirroredStructs().ToDictionary(t => t.Name);
        int checkedCount = 0;
        foreach (string line in output.Split('\n'))
        {
            string[] p = line.Split(' ');
            if (p.Length != 3) continue;
            Assert(types.ContainsKey(p[0]), "no C# mirror of " + p[0]);
            int want = int.Parse(p[2]);
            int got = p[1] == "-" ? Marshal.SizeOf(types[p[0]]) : (int)Marshal.OffsetOf(types[p[0]], p[1]);
            Eq(want, got, p[0] + "." + p[1]);
            checkedCount++;
        }
        Assert(checkedCount > 100, "few fields checked");
    }

    static void TestEveryHeaderStructIsMirroredInOrder()
    {
        var types = MirroredStructs().ToDictionary(t => t.Name);
        var missing = new List<string>();
        foreach (var s in HeaderStructs())
        {
            if (!types.ContainsKey(s.Key)) { missing.Add(s.Key); continue; }
            string[] mine = types[s.Key].GetFields(BindingFlags.Public | BindingFlags.Instance).Select(f => f.Name).ToArray();
            Assert(mine.SequenceEqual(s.Value), s.Key + ": header fields " + string.Join(",", s.Value) + ", C# " + string.Join(",", mine));
        }
        Assert(missing.Count == 0, "header structs with no C# mirror: " + string.Join(", ", missing));
        foreach (Type t in MirroredStructs())
            foreach (FieldInfo f in t.GetFields(BindingFlags.Public | BindingFlags.Instance))
                Assert(f.FieldType != typeof(bool) && f.FieldType != typeof(char) && !f.FieldType.IsArray,
                       t.Name + "." + f.Name + " is not blittable");
    }

    static void TestEveryExportedFunctionIsBound()
    {
        if (LibPath.Length == 0 || !File.Exists(LibPath)) throw new SkipException("pass --lib PATH to check the exports");
        string nm = new[] { "/usr/bin/nm", "/bin/nm" }.FirstOrDefault(File.Exists);
        if (nm == null) throw new SkipException("nm is not installed");
        var exported = new SortedSet<string>();
        foreach (string line in RunProcess(nm, "-D --defined-only \"" + LibPath + "\"").Split('\n'))
        {
            string[] p = line.Split(new[] { ' ' }, StringSplitOptions.RemoveEmptyEntries);
            if (p.Length >= 3 && (p[1] == "T" || p[1] == "W" || p[1] == "i") && p[2].StartsWith("rc_", StringComparison.Ordinal))
                exported.Add(p[2].Split('@')[0]);
        }
        Assert(exported.Count > 40, "few exports found");
        var missing = exported.Except(NativeFunctionNames()).ToList();
        Assert(missing.Count == 0, missing.Count + " exported function(s) not bound in bindings/csharp/ReactC.Native.cs: " + string.Join(", ", missing));
    }

    static void TestEveryHeaderFunctionIsBound()
    {
        string code = StripComments(HeaderText());
        var declared = new SortedSet<string>();
        foreach (Match m in Regex.Matches(code, @"\bRC_API\b[^;{}()]*?\b(rc_\w+)\s*\(")) declared.Add(m.Groups[1].Value);
        Assert(declared.Contains("rc_world_step"), "header parser");
        var bound = NativeFunctionNames();
        var missing = declared.Except(bound).ToList();
        Assert(missing.Count == 0, missing.Count + " function(s) declared in include/ not bound in C#: " + string.Join(", ", missing));
        var extra = bound.Except(declared).ToList();
        Assert(extra.Count == 0, "bound but not declared (removed from the ABI?): " + string.Join(", ", extra));
    }

    static void TestEveryDefineIsMirrored()
    {
        var consts = typeof(RC).GetFields(BindingFlags.Public | BindingFlags.Static)
            .Where(f => f.IsLiteral && f.FieldType == typeof(int)).ToDictionary(f => f.Name, f => (int)f.GetRawConstantValue());
        var wrong = new List<string>();
        foreach (Match m in Regex.Matches(HeaderText(), @"^\s*#define\s+RC_(\w+)\s+\(?(-?\d+)\)?\s*(?:$|/)", RegexOptions.Multiline))
        {
            int v;
            string name = m.Groups[1].Value;
            if (!consts.TryGetValue(name, out v) || v != int.Parse(m.Groups[2].Value)) wrong.Add(name);
        }
        Assert(wrong.Count == 0, "RC_* defines not mirrored in class RC: " + string.Join(", ", wrong));
    }

    // Every native function is reached from some test: a walk over the IL of the test methods
    // and everything they call in this assembly (wrappers, lambdas), collecting Native targets.
    static void TestEveryBoundFunctionIsCalled()
    {
        var opcodes = new Dictionary<short, OpCode>();
        foreach (FieldInfo f in typeof(OpCodes).GetFields(BindingFlags.Public | BindingFlags.Static))
        {
            var op = (OpCode)f.GetValue(null);
            opcodes[op.Value] = op;
        }
        Module module = typeof(Tests).Module;
        var seen = new HashSet<MethodBase>();
        var called = new HashSet<string>();
        var work = new Stack<MethodBase>(typeof(Tests).GetMethods(BindingFlags.NonPublic | BindingFlags.Static)
                                         .Where(m => m.Name.StartsWith("Test", StringComparison.Ordinal) && m.Name != "TestEveryBoundFunctionIsCalled"));
        while (work.Count > 0)
        {
            MethodBase m = work.Pop();
            if (!seen.Add(m)) continue;
            if (m.DeclaringType == typeof(Native)) { called.Add(m.Name); continue; }
            MethodBody body = m.GetMethodBody();
            if (body == null || m.Module != module) continue;
            byte[] il = body.GetILAsByteArray();
            Type[] targs = m.DeclaringType.IsGenericType ? m.DeclaringType.GetGenericArguments() : null;
            Type[] margs = m.IsGenericMethod ? ((MethodInfo)m).GetGenericArguments() : null;
            for (int i = 0; i < il.Length;)
            {
                short value = il[i] == 0xFE ? (short)(0xFE00 | il[i + 1]) : il[i];
                i += il[i] == 0xFE ? 2 : 1;
                OpCode op = opcodes[value];
                int size;
                switch (op.OperandType)
                {
                    case OperandType.InlineNone: size = 0; break;
                    case OperandType.ShortInlineBrTarget: case OperandType.ShortInlineI: case OperandType.ShortInlineVar: size = 1; break;
                    case OperandType.InlineVar: size = 2; break;
                    case OperandType.InlineI8: case OperandType.InlineR: size = 8; break;
                    case OperandType.InlineSwitch: size = 4 + 4 * BitConverter.ToInt32(il, i); break;
                    default: size = 4; break;
                }
                if (op.OperandType == OperandType.InlineMethod)
                {
                    try
                    {
                        MethodBase target = module.ResolveMethod(BitConverter.ToInt32(il, i), targs, margs);
                        work.Push(target);
                        // a delegate's target (lambdas) and a property's accessors are reached too
                    }
                    catch (ArgumentException) { }
                }
                i += size;
            }
        }
        var never = NativeFunctionNames().Where(n => !called.Contains(n)).ToList();
        Assert(never.Count == 0, "bound functions that no test calls: " + string.Join(", ", never));
    }

    // ---------------------------------------------------------------------------------------
    // library-wide calls
    // ---------------------------------------------------------------------------------------

    static void TestVersionAndNames()
    {
        Eq((uint)RC.VERSION, ReactCLib.Version, "rc_version");
        Eq(RC.VERSION_MAJOR + "." + RC.VERSION_MINOR + "." + RC.VERSION_PATCH, ReactCLib.VersionString, "rc_version_string");
        Assert(ReactCLib.BuildInfo.Contains("ODE"), "rc_build_info mentions ODE");
        foreach (FieldInfo f in typeof(RC).GetFields().Where(f => f.IsLiteral && (f.Name == "OK" || f.Name.StartsWith("ERR_"))))
            Eq("RC_" + f.Name, ReactCLib.ResultString((int)f.GetRawConstantValue()), "rc_result_string");
        Eq("RC_ERR_UNKNOWN_RESULT", ReactCLib.ResultString(999), "unknown code");
        // the body and joint constants name what the library calls them
        foreach (FieldInfo f in typeof(RC).GetFields().Where(f => f.IsLiteral && f.FieldType == typeof(int)))
        {
            string n = f.Name;
            bool body = n.StartsWith("BODY_") && n != "BODY_COUNT", joint = n.StartsWith("JOINT_") && n != "JOINT_COUNT";
            if (!body && !joint) continue;
            string words = n.Substring(body ? 5 : 6).ToLowerInvariant();
            if (words.StartsWith("l_")) words = "left_" + words.Substring(2);
            else if (words.StartsWith("r_")) words = "right_" + words.Substring(2);
            int value = (int)f.GetRawConstantValue();
            Eq(words, body ? ReactCLib.BodyName(value) : ReactCLib.JointName(value), n);
            if (body) Eq(value, ReactCLib.BodyFromName(words), "rc_body_from_name " + words);
        }
        Eq(RC.BODY_ABDOMEN, ReactCLib.BodyFromName("belly"), "alias belly");
        Eq(RC.BODY_L_FOREARM, ReactCLib.BodyFromName("left_hand"), "alias left_hand");
        Eq("", ReactCLib.BodyName(RC.BODY_COUNT), "body name out of range");
        Eq("", ReactCLib.JointName(-1), "joint name out of range");
        Eq(-1, ReactCLib.BodyParent(RC.BODY_PELVIS), "pelvis parent");
        Eq(RC.BODY_L_SHIN, ReactCLib.BodyParent(RC.BODY_L_FOOT), "foot parent");
        Eq(-1, ReactCLib.BodyParent(99), "parent out of range");
        for (int j = 0; j < RC.JOINT_COUNT; ++j)
        {
            int dof = ReactCLib.JointDof(j);
            Assert(dof == 1 || dof == 2, "dof");
            float[] l = ReactCLib.JointLimits(j);
            Assert(l[0] <= 0 && 0 <= l[1], "limits contain 0");
            if (dof == 1) Assert(l[2] == 0 && l[3] == 0, "1-DOF second pair is 0");
        }
        Eq(0, ReactCLib.JointDof(RC.JOINT_COUNT), "dof out of range");
    }

    static void TestPhaseAndEventNames()
    {
        // every RC.PHASE_* / RC.EVENT_* constant is named by the library as its suffix
        int phases = 0, events = 0;
        foreach (FieldInfo f in typeof(RC).GetFields().Where(f => f.IsLiteral && f.FieldType == typeof(int)))
        {
            int value = (int)f.GetRawConstantValue();
            if (f.Name.StartsWith("PHASE_"))
            {
                Eq(f.Name.Substring(6), ReactCLib.PhaseName(value), "rc_phase_name " + f.Name);
                Eq(f.Name.Substring(6), RC.PhaseName(value), "RC.PhaseName " + f.Name);
                phases++;
            }
            if (f.Name.StartsWith("EVENT_"))
            {
                Eq(f.Name.Substring(6), ReactCLib.EventName(value), "rc_event_name " + f.Name);
                Eq(f.Name.Substring(6), RC.EventName(value), "RC.EventName " + f.Name);
                events++;
            }
        }
        Eq(5, phases, "phase constants");
        Eq(11, events, "event constants");
        foreach (int bad in new[] { -1, 5, 99, int.MinValue, int.MaxValue })
        {
            Eq("", ReactCLib.PhaseName(bad), "rc_phase_name out of range " + bad);
            Eq("?", RC.PhaseName(bad), "RC.PhaseName out of range " + bad);
        }
        foreach (int bad in new[] { 0, -1, 12, int.MaxValue })
        {
            Eq("", ReactCLib.EventName(bad), "rc_event_name out of range " + bad);
            Eq("?", RC.EventName(bad), "RC.EventName out of range " + bad);
        }
    }

    static void TestDefaults()
    {
        rc_world_def wd = ReactCLib.DefaultWorldDef();
        Eq((uint)Marshal.SizeOf(typeof(rc_world_def)), wd.struct_size, "world def size");
        Near(-9.81, wd.gravity.y, 1e-5, "gravity");
        rc_character_def cd = ReactCLib.DefaultCharacterDef();
        Eq((uint)Marshal.SizeOf(typeof(rc_character_def)), cd.struct_size, "character def size");
        Eq((uint)Marshal.SizeOf(typeof(rc_params)), cd.@params.struct_size, "params size in def");
        Assert(SameBytes(cd.@params, ReactCLib.DefaultParams()), "def params = default params");
        Eq((uint)Marshal.SizeOf(typeof(rc_contact_def)), ReactCLib.DefaultContactDef().struct_size, "contact def size");
        rc_motion_load_def ld = ReactCLib.DefaultMotionLoadDef();
        Eq((uint)Marshal.SizeOf(typeof(rc_motion_load_def)), ld.struct_size, "motion load def size");
        rc_proportions p = ReactCLib.ResolveProportions(cd);
        Assert(p.thigh > 0.3f && p.pelvis_height > 0.8f, "resolved proportions");
        rc_pose bind = ReactCLib.BindPose();
        Eq(RC.CONTACT_ON, bind.foot_contact.left, "bind contact");
        Eq(1f, bind.joint_rotations[RC.JOINT_L_KNEE].w, "bind identity");
        Assert(ReactCLib.BindPose(1.2f).root_position.y < bind.root_position.y, "smaller bind pose");
    }

    static void TestLogCallback()
    {
        var got = new List<string>();
        ReactCLib.SetLogCallback((level, msg) => { lock (got) got.Add(level + ":" + msg); }, RC.LOG_DEBUG);
        try
        {
            Throws(RC.ERR_UNKNOWN_NAME, () => ReactCLib.BodyFromName("tail"), "unknown body");
            Assert(got.Any(s => s.StartsWith(RC.LOG_DEBUG + ":") && s.Contains("tail")), "debug message for the failure");
            got.Clear();
            using (var w = new World()) w.Step(1f); // beyond max_substeps: a warning
            Assert(got.Any(s => s.StartsWith(RC.LOG_WARNING + ":") && s.Contains("dropped")), "warning for dropped time");
            // a throwing callback does not unwind into the library
            ReactCLib.SetLogCallback((level, msg) => { throw new InvalidOperationException("boom"); }, RC.LOG_DEBUG);
            var stderr = Console.Error;
            Console.SetError(TextWriter.Null);
            try { Throws(RC.ERR_UNKNOWN_NAME, () => ReactCLib.BodyFromName("tail"), "callback throws"); }
            finally { Console.SetError(stderr); }
        }
        finally { ReactCLib.SetLogCallback(null, RC.LOG_WARNING); }
        got.Clear();
        Throws(RC.ERR_UNKNOWN_NAME, () => ReactCLib.BodyFromName("tail"), "after off");
        Eq(0, got.Count, "no messages after turning logging off");
        Throws(RC.ERR_INVALID_ARGUMENT, () => ReactCLib.SetLogCallback(null, 9), "bad level");
        // raw: NULL user data is fine
        Code(RC.OK, Native.rc_set_log_callback(null, IntPtr.Zero, RC.LOG_ERROR), "raw off");
    }

    // ---------------------------------------------------------------------------------------
    // worlds and characters
    // ---------------------------------------------------------------------------------------

    static void TestWorldLifecycle()
    {
        World w = new World();
        Assert(w.IsValid && !w.Id.IsNull, "valid");
        Eq(0.0, w.Time, "time 0");
        Eq(0, w.CharacterCount, "no characters");
        Eq(8, w.Step(Dt), "substeps in 1/60 s");
        Near(8 * ReactCLib.DefaultWorldDef().substep, w.Time, 1e-6, "time");
        w.SetGravity(new Vec3(0, -1.62f, 0));
        Character a = w.AddCharacter();
        rc_character_def d = ReactCLib.DefaultCharacterDef();
        d.user_data = 7;
        d.position = new Vec3(2, 0, 0);
        Character b = w.AddCharacter(d);
        Eq(2, w.CharacterCount, "two characters");
        Eq(7u, b.UserData, "user data");
        Eq(w.Id.index1, b.WorldId.index1, "world of character");
        Assert(b.World == w, "World property");
        b.Dispose();
        b.Dispose();
        Eq(1, w.CharacterCount, "one left");
        Assert(!b.IsValid, "disposed character invalid");
        w.Dispose();
        Assert(!w.IsValid && !a.IsValid, "world and its characters gone");
        w.Dispose();
        a.Dispose(); // no-op
        Throws(RC.ERR_INVALID_HANDLE, () => w.Step(Dt), "step after dispose");
        Throws(RC.ERR_INVALID_HANDLE, () => { var t = w.Time; }, "time after dispose");
        Throws(RC.ERR_INVALID_HANDLE, () => w.AddCharacter(), "add after dispose");
        Throws(RC.ERR_INVALID_HANDLE, () => a.GetPose(), "pose after world dispose");
        Code(RC.ERR_INVALID_HANDLE, Native.rc_world_destroy(w.Id), "destroy twice");

        var worlds = new[] { new World(), new World() };
        World.StepAll(worlds, 0.1f);
        Near(0.1, worlds[1].Time, 1.01 * ReactCLib.DefaultWorldDef().substep, "step all");
        worlds[0].Dispose();
        int failed;
        var ids = new[] { worlds[0].Id, worlds[1].Id };
        Code(RC.ERR_INVALID_HANDLE, Native.rc_worlds_step(ids, 2, 0.1f, out failed), "step all stale");
        Eq(0, failed, "failed index");
        Throws(RC.ERR_INVALID_HANDLE, () => World.StepAll(worlds, 0.1f), "StepAll stale");
        worlds[1].Dispose();
        // NULL out_substeps is allowed
        using (var w2 = new World()) Code(RC.OK, Native.rc_world_step(w2.Id, Dt, IntPtr.Zero), "step NULL substeps");
    }

    // A character pushed in a world from this def: both characters' output poses after 1 s, as bytes.
    static byte[] PushedPoseBytes(rc_world_def wd)
    {
        using (var w = new World(wd))
        {
            var a = w.AddCharacter();
            rc_character_def d = ReactCLib.DefaultCharacterDef();
            d.position = new Vec3(3, 0, 0);
            var b = w.AddCharacter(d);
            a.ApplyForce(RC.BODY_ABDOMEN, new Vec3(0, 0, 600), 0.1f);
            b.ApplyForce(RC.BODY_CHEST, new Vec3(-500, 0, 0), 0.1f);
            for (int f = 0; f < 60; ++f) w.Step(Dt);
            var bytes = new List<byte>();
            foreach (var c in new[] { a, b })
            {
                rc_pose p = c.GetPose();
                int size = Marshal.SizeOf(typeof(rc_pose));
                IntPtr mem = Marshal.AllocHGlobal(size);
                try
                {
                    Marshal.StructureToPtr(p, mem, false);
                    var buf = new byte[size];
                    Marshal.Copy(mem, buf, 0, size);
                    bytes.AddRange(buf);
                }
                finally { Marshal.FreeHGlobal(mem); }
            }
            return bytes.ToArray();
        }
    }

    static void TestWorldDefThreadCountAndTaskFields()
    {
        rc_world_def wd = ReactCLib.DefaultWorldDef();
        Eq(1, wd.thread_count, "default thread_count");
        Eq(IntPtr.Zero, wd.enqueue_task, "default enqueue_task");
        Eq(IntPtr.Zero, wd.finish_task, "default finish_task");
        Eq(IntPtr.Zero, wd.user_task_context, "default user_task_context");
        // the pointer fields sit where the library says: a value written in C# lands at its offset
        wd.user_task_context = new IntPtr(0x1234);
        wd.thread_count = 3;
        IntPtr mem = Marshal.AllocHGlobal(Marshal.SizeOf(typeof(rc_world_def)));
        try
        {
            Marshal.StructureToPtr(wd, mem, false);
            Eq(new IntPtr(0x1234), Marshal.ReadIntPtr(mem, ReactCLib.StructOffset("rc_world_def", "user_task_context")), "user_task_context at its offset");
            Eq(3, Marshal.ReadInt32(mem, ReactCLib.StructOffset("rc_world_def", "thread_count")), "thread_count at its offset");
        }
        finally { Marshal.FreeHGlobal(mem); }
        // the def reaches rc_world_create: 0 means 1 (same simulation); a refused count names the
        // value passed; an accepted one steps bit for bit as 1 worker
        wd = ReactCLib.DefaultWorldDef();
        byte[] one = PushedPoseBytes(wd);
        wd.thread_count = 0;
        Assert(one.SequenceEqual(PushedPoseBytes(wd)), "thread_count 0 steps as 1");
        using (var w = new World(wd)) Eq(1, w.ThreadCount, "ThreadCount of a def with 0");
        foreach (int n in new[] { 2, 4 })
        {
            wd.thread_count = n;
            byte[] got = PushedPoseBytes(wd); /* the built-in pool */
            Assert(one.SequenceEqual(got), "thread_count " + n + " differs from 1");
            using (var w = new World(n)) Eq(n, w.ThreadCount, "ThreadCount");
        }
        wd.thread_count = 65;
        try { new World(wd).Dispose(); throw new Exception("thread_count 65 accepted"); }
        catch (ReactCException e) { Assert(e.NativeMessage.Contains("thread_count"), "65: " + e.NativeMessage); }
    }

    static void TestCharacterQueries()
    {
        using (var w = new World())
        {
            Character c = w.AddCharacter();
            Eq(RC.BODY_COUNT, c.BodyCount, "body count");
            rc_transform[] t = c.GetBodyTransforms();
            Assert(t[RC.BODY_HEAD].position.y > 1.4f && t[RC.BODY_L_FOOT].position.y < 0.2f, "standing");
            Assert(t[RC.BODY_L_THIGH].position.x > 0 && t[RC.BODY_R_THIGH].position.x < 0, "left is +X");
            var copy = new rc_transform[RC.BODY_COUNT];
            c.GetBodyTransforms(copy);
            Assert(SameBytes(copy[5], t[5]), "two transform calls agree");
            Vec3[] sizes = c.GetBodySizes();
            Assert(sizes.All(v => v.x > 0 && v.y > 0 && v.z > 0), "sizes");
            Near(ReactCLib.DefaultCharacterDef().mass, c.GetBodyMasses().Sum(), 1e-2, "masses add up");
            rc_character_state s = c.State;
            Eq(RC.PHASE_KINEMATIC, s.phase, "kinematic at start");
            Eq(RC.STEP_NONE, s.step_phase, "not stepping");
            Assert(s.com.y > 0.8f && s.com.y < 1.2f, "com height");
            Eq(0, c.PollEvents().Count, "no events at start");
            rc_params p = c.Params;
            p.c_v = 0.42f;
            p.max_steps = 3;
            c.Params = p;
            Near(0.42, c.Params.c_v, 1e-6, "params round trip");
            Eq(3, c.Params.max_steps, "max_steps");
        }
    }

    static void TestKinematicPassThroughIsExact()
    {
        using (var w = new World())
        {
            Character c = w.AddCharacter();
            var quats = new[] { new Quat(0, 0, 0, 1), new Quat(1, 0, 0, 0), new Quat(0, 1, 0, 0), new Quat(0.5f, 0.5f, 0.5f, 0.5f), new Quat(-0.5f, 0.5f, -0.5f, 0.5f) };
            var pose = new rc_pose();
            pose.root_position = new Vec3(1.25f, 0.875f, -2.5f);
            pose.root_rotation = quats[2];
            for (int j = 0; j < RC.JOINT_COUNT; ++j) pose.joint_rotations[j] = quats[(j * 3) % quats.Length];
            pose.foot_contact = new Int2(RC.CONTACT_OFF, RC.CONTACT_UNKNOWN);
            c.SetTargetPose(ref pose);
            Assert(SameBytes(pose, c.GetPose()), "pose out = pose in");
            for (int i = 0; i < 10; ++i)
            {
                w.Step(Dt);
                Eq(RC.PHASE_KINEMATIC, c.Phase, "still kinematic");
                Assert(SameBytes(pose, c.GetPose()), "pose out = pose in after steps");
            }
            // bulk calls
            Character d = w.AddCharacter();
            var both = new[] { c, d };
            rc_pose[] poses = Character.GetPoses(both);
            Assert(SameBytes(pose, poses[0]), "bulk get");
            poses[1].root_position.z = 4f;
            Character.SetTargetPoses(both, poses);
            Eq(4f, d.GetPose().root_position.z, "bulk set");
        }
    }

    static void ThrowsArgument(Action call, string what)
    {
        try { call(); }
        catch (ArgumentException) { return; }
        throw new Exception(what + ": no ArgumentException");
    }

    static rc_pose[] DistinctTargets(Character[] cs)
    {
        var poses = new rc_pose[cs.Length];
        for (int i = 0; i < cs.Length; ++i)
        {
            poses[i] = ReactCLib.BindPose(1.6f + 0.05f * i);
            poses[i].root_position.x += 3f * i;
            poses[i].root_position.z += 0.125f * i;
            poses[i].joint_rotations[i % RC.JOINT_COUNT] = new Quat(0f, 0.6f, 0f, 0.8f);
        }
        return poses;
    }

    // CharacterGroup and the caller-owned-array overloads: the same poses as the per-character
    // calls, the lengths checked, a destroyed character the library's error.
    static void TestBatchedPosesMatchPerCharacterCalls()
    {
        using (var w = new World())
        {
            const int n = 5;
            var cs = new Character[n];
            for (int i = 0; i < n; ++i) cs[i] = w.AddCharacter();
            var group = new CharacterGroup(cs);
            Eq(n, group.Count, "group count");
            Assert(ReferenceEquals(cs[3], group[3]), "group indexer");
            rc_pose[] targets = DistinctTargets(cs);
            group.SetTargetPoses(targets);
            for (int i = 0; i < n; ++i) Assert(SameBytes(targets[i], cs[i].GetPose()), "group set = per-character get " + i);
            cs[2].Activate(false);
            Run(w, 0.5f);
            var into = new rc_pose[n];
            var into2 = new rc_pose[n];
            group.GetPoses(into);
            Character.GetPoses(cs, into2);
            rc_pose[] fresh = group.GetPoses();
            rc_pose[] old = Character.GetPoses(cs);
            for (int i = 0; i < n; ++i)
            {
                rc_pose one = cs[i].GetPose();
                Assert(SameBytes(one, into[i]), "group get into = per-character get " + i);
                Assert(SameBytes(one, into2[i]), "Character.GetPoses(into) = per-character get " + i);
                Assert(SameBytes(one, fresh[i]), "group get (new array) = per-character get " + i);
                Assert(SameBytes(one, old[i]), "Character.GetPoses = per-character get " + i);
            }
            Assert(!SameBytes(into[2], into[0]), "the reacting character's pose differs");
            // the same targets set through either path give bit-identical worlds
            for (int i = 0; i < n; ++i) targets[i].root_position.y += 0.01f;
            Character.SetTargetPoses(cs, targets);
            Run(w, 0.1f);
            group.GetPoses(into);
            for (int i = 0; i < n; ++i) Assert(SameBytes(cs[i].GetPose(), into[i]), "after Character.SetTargetPoses " + i);
            // the array is reused, not replaced
            rc_pose[] same = into;
            group.GetPoses(into);
            Assert(ReferenceEquals(same, into), "into reused");
            // lengths
            ThrowsArgument(() => group.SetTargetPoses(new rc_pose[n - 1]), "group set, short");
            ThrowsArgument(() => group.GetPoses(new rc_pose[n + 1]), "group get, long");
            ThrowsArgument(() => Character.GetPoses(cs, new rc_pose[n - 1]), "Character.GetPoses(into), short");
            ThrowsArgument(() => Character.SetTargetPoses(cs, new rc_pose[n + 1]), "Character.SetTargetPoses, long");
            ThrowsArgument(() => group.GetPoses((rc_pose[])null), "group get, null");
            ThrowsArgument(() => new CharacterGroup(new Character[] { cs[0], null }), "null character in group");
            // a bad pose is the library's error through the group too
            rc_pose bad = targets[1];
            bad.root_rotation = new Quat(0, 0, 0, 0);
            var bads = (rc_pose[])targets.Clone();
            bads[1] = bad;
            Throws(RC.ERR_INVALID_ARGUMENT, () => group.SetTargetPoses(bads), "group set with a zero quaternion");
            // an empty group is fine
            var empty = new CharacterGroup(new Character[0]);
            empty.SetTargetPoses(new rc_pose[0]);
            empty.GetPoses(new rc_pose[0]);
            Eq(0, Character.GetPoses(new Character[0]).Length, "empty Character.GetPoses");
            // a stale character (destroyed after the group was made)
            cs[3].Dispose();
            Throws(RC.ERR_INVALID_HANDLE, () => group.GetPoses(into), "group get with a destroyed character");
            Throws(RC.ERR_INVALID_HANDLE, () => group.SetTargetPoses(targets), "group set with a destroyed character");
            Throws(RC.ERR_INVALID_HANDLE, () => Character.GetPoses(cs, into), "Character.GetPoses with a destroyed character");
            var rest = new CharacterGroup(new List<Character> { cs[0], cs[4] });
            var two = new rc_pose[2];
            rest.GetPoses(two);
            Assert(SameBytes(cs[4].GetPose(), two[1]), "a new group without it works");
        }
    }

    static void TestLevelOfDetail()
    {
        using (var w = new World())
        {
            Character c = w.AddCharacter();
            Eq(1, c.Lod, "default level of detail");
            c.Lod = 4;
            Eq(4, c.Lod, "set to 4");
            Throws(RC.ERR_INVALID_ARGUMENT, () => { c.Lod = 9; }, "level 9");
            int raw;
            Code(RC.OK, Native.rc_character_get_lod(c.Id, out raw), "rc_character_get_lod");
            Eq(4, raw, "still 4 after a refused level");
            Code(RC.OK, Native.rc_character_set_lod(c.Id, 0), "freeze");
            Throws(RC.ERR_WRONG_STATE, () => c.Activate(false), "activate a frozen character");
            c.Lod = 1;
            c.Activate(false);
            w.Step(Dt);
            Eq(RC.PHASE_REACTING, c.Phase, "unfrozen, it reacts");
        }
    }

    static void TestPushesReactAndFall()
    {
        using (var w = new World())
        {
            Character c = w.AddCharacter();
            Run(w, 0.2f);
            c.ApplyForce(RC.BODY_ABDOMEN, new Vec3(0, 0, 300f), 0.1f); // 30 N*s
            w.Step(Dt);
            Eq(RC.PHASE_REACTING, c.Phase, "a push starts the reaction");
            List<rc_event> ev = c.PollEvents();
            Assert(ev.Count > 0 && ev[0].type == RC.EVENT_REACT, "REACT event");
            Eq("REACT", RC.EventName(ev[0].type), "event name");
        }
        using (var w = new World())
        {
            Character c = w.AddCharacter();
            c.ApplyForce(ReactCLib.BodyFromName("belly"), new Vec3(0, 0, 2000f), 0.1f); // 200 N*s
            Run(w, 3f);
            rc_character_state s = c.State;
            Eq("FALLEN", RC.PhaseName(s.phase), "a 200 N*s push ends fallen");
            Assert(s.tilt > c.Params.fall_tilt, "tilted past fall_tilt");
            Assert(s.com.z > 0.3f, "fell the way it was pushed");
            Assert(c.PollEvents().Any(e => e.type == RC.EVENT_FELL), "FELL event");
            Throws(RC.ERR_WRONG_STATE, () => c.Activate(false), "activate while fallen");
            c.Reset();
            Eq(RC.PHASE_KINEMATIC, c.Phase, "reset");
            c.Activate(false);
            Eq(RC.PHASE_REACTING, c.Phase, "activate");
            c.Reset();
            c.Activate(true);
            Eq(RC.PHASE_FALLEN, c.Phase, "activate limp");
            c.Reset();
            rc_transform al = c.Alignment;
            Assert(al.rotation.w == 1f && al.position.x == 0f, "identity alignment before any recovery");
            al.position.x = 0.5f;
            c.Alignment = al;
            Assert(Math.Abs(c.Alignment.position.x - 0.5f) < 1e-6f, "alignment round trip");
            al.rotation = new Quat(0, 0, 0, 0);
            Throws(RC.ERR_INVALID_ARGUMENT, () => { c.Alignment = al; }, "zero quaternion alignment");
            c.ApplyImpulse(RC.BODY_CHEST, new Vec3(0, 0, 5f));
            c.ApplyImpulse(RC.BODY_CHEST, new Vec3(0, 0, 1f), new Vec3(0, 0.05f, 0), RC.SPACE_LOCAL);
            c.ApplyForce(RC.BODY_PELVIS, new Vec3(10, 0, 0), c.GetBodyTransforms()[0].position, RC.SPACE_WORLD, 0.05f);
            w.Step(Dt);
            Eq(RC.PHASE_REACTING, c.Phase, "impulse reacts");
        }
    }

    // 0.3: the feet's measured loads, torque-only control and the helpers' momentum

    const float BodyWeight = 70f * 9.81f; // the default character's weight (N)

    static void TestFallenAtRestSaysHowItLies()
    {
        // pushed over backward it comes to rest face up, its head behind (-Z); the event says the same
        using (var w = new World())
        {
            Character c = w.AddCharacter();
            c.ApplyForce(RC.BODY_CHEST, new Vec3(0, 0, -2000f), 0.1f);
            int restValue = -1, events = 0;
            for (int i = 0; i < 480 && events == 0; ++i)
            {
                w.Step(Dt);
                foreach (rc_event e in c.PollEvents())
                    if (e.type == RC.EVENT_AT_REST) { restValue = e.value; events++; }
            }
            Eq(RC.PHASE_FALLEN, c.Phase, "fallen");
            Eq(1, events, "one AT_REST event");
            Eq(RC.LYING_FACE_UP, restValue, "AT_REST value");
            rc_character_state_ext x = c.StateExt;
            Eq(RC.LYING_FACE_UP, x.lying, "state_ext.lying");
            Assert(Math.Abs(Math.Abs(x.lying_heading) - Math.PI) < 0.8, "head toward -Z: " + x.lying_heading);
            Eq("AT_REST", RC.EventName(RC.EVENT_AT_REST), "event name");
            c.Reset();
            Eq(RC.LYING_NONE, c.StateExt.lying, "reset clears lying");
        }
    }

    static void TestFootLoadsCarryTheBodyWeight()
    {
        using (var w = new World())
        {
            Character c = w.AddCharacter();
            rc_pose pose = c.GetPose();
            c.SetTargetPose(ref pose);
            for (int i = 0; i < 10; ++i)
            {
                w.Step(Dt);
                Eq(RC.PHASE_KINEMATIC, c.Phase, "kinematic");
                rc_character_state_ext k = c.StateExt;
                Assert(k.foot_load.left == 0f && k.foot_load.right == 0f, "no load while KINEMATIC: " + k.foot_load);
            }
            c.Activate(false);
            for (int i = 0; i < 20; ++i) { c.SetTargetPose(ref pose); w.Step(Dt); }
            Eq(RC.PHASE_REACTING, c.Phase, "reacting after activate");
            rc_character_state_ext s = c.StateExt;
            Assert(s.foot_load.left > 0f && s.foot_load.right > 0f, "standing on both feet: " + s.foot_load);
            Near(BodyWeight, s.foot_load[RC.LEFT] + s.foot_load[RC.RIGHT], 0.15 * BodyWeight, "foot loads after 20 frames " + s.foot_load);
            // it stays there while it stands, and reads 0 once it blends back to the animation
            bool blended = false;
            for (int i = 0; i < 120; ++i)
            {
                c.SetTargetPose(ref pose);
                w.Step(Dt);
                int phase = c.Phase;
                s = c.StateExt;
                if (phase == RC.PHASE_REACTING)
                    Near(BodyWeight, s.foot_load.left + s.foot_load.right, 0.15 * BodyWeight, "foot loads while standing " + s.foot_load);
                else
                {
                    Assert(phase == RC.PHASE_BLENDING || phase == RC.PHASE_KINEMATIC, "phase " + RC.PhaseName(phase));
                    Assert(s.foot_load.left == 0f && s.foot_load.right == 0f, "no load while " + RC.PhaseName(phase) + ": " + s.foot_load);
                    blended = true;
                }
            }
            Assert(blended, "the unpushed character handed back");
            c.Reset();
            Assert(c.StateExt.foot_load.left == 0f && c.StateExt.foot_load.right == 0f, "no load after reset");
        }
    }

    // torque_only set through Params, then a 20 N*s chest push forward (200 N for 0.1 s) on a
    // standing character: the largest |assist.pin_force| (and peak_pin), |helper_momentum|,
    // |helper_yaw_momentum| and pin_friction_ratio seen over 2 s.
    static float[] ChestPushHelpers(int torqueOnly)
    {
        using (var w = new World())
        {
            Character c = w.AddCharacter();
            rc_params p = c.Params;
            p.torque_only = torqueOnly;
            c.Params = p;
            Eq(torqueOnly, c.Params.torque_only, "torque_only round trip");
            Run(w, 0.1f);
            c.ApplyForce(RC.BODY_CHEST, new Vec3(0, 0, 200f), 0.1f);
            float pin = 0, momentum = 0, yaw = 0, ratio = 0;
            bool reacted = false;
            for (int i = 0; i < (int)Math.Round(2.0 / Dt); ++i)
            {
                w.Step(Dt);
                rc_character_state s = c.State;
                rc_character_state_ext x = c.StateExt;
                reacted |= s.phase != RC.PHASE_KINEMATIC;
                for (int k = 0; k < 3; ++k)
                {
                    pin = Math.Max(pin, Math.Abs(s.assist.pin_force[k]));
                    momentum = Math.Max(momentum, Math.Abs(x.helper_momentum[k]));
                }
                pin = Math.Max(pin, s.assist.peak_pin);
                yaw = Math.Max(yaw, Math.Abs(x.helper_yaw_momentum));
                ratio = Math.Max(ratio, x.pin_friction_ratio);
            }
            Assert(reacted, "the push started the physics");
            return new[] { pin, momentum, yaw, ratio };
        }
    }

    static void TestTorqueOnlyAddsNoExternalHelperMomentum()
    {
        Eq(0, ReactCLib.DefaultParams().torque_only, "default torque_only");
        float[] only = ChestPushHelpers(1);
        Eq(0f, only[0], "pin force with torque_only");
        Eq(0f, only[1], "helper_momentum with torque_only");
        Eq(0f, only[2], "helper_yaw_momentum with torque_only");
        Eq(0f, only[3], "pin_friction_ratio with torque_only");
        float[] paper = ChestPushHelpers(0);
        Assert(paper[1] > 1e-3f, "the same push with the paper's helpers gives helper_momentum, got " + paper[1]);
    }

    // rc_character_state_ext: struct_size set by the caller, in [8, sizeof]; only that many bytes written

    static readonly int StateExtSize = Marshal.SizeOf(typeof(rc_character_state_ext));

    /// <summary>rc_character_get_state_ext (the IntPtr overload) with struct_size = size into a
    /// buffer filled with 0xAB: the result code and the buffer's bytes afterwards.</summary>
    static byte[] StateExtBytes(Character c, uint size, out int result)
    {
        var buf = new byte[StateExtSize];
        for (int i = 0; i < buf.Length; ++i) buf[i] = 0xAB;
        BitConverter.GetBytes(size).CopyTo(buf, 0);
        IntPtr p = Marshal.AllocHGlobal(buf.Length);
        try
        {
            Marshal.Copy(buf, 0, p, buf.Length);
            result = Native.rc_character_get_state_ext(c.Id, p);
            Marshal.Copy(p, buf, 0, buf.Length);
        }
        finally { Marshal.FreeHGlobal(p); }
        return buf;
    }

    static void TestStateExt()
    {
        Eq(68, StateExtSize, "sizeof rc_character_state_ext");
        Eq(172, Marshal.SizeOf(typeof(rc_character_state)), "rc_character_state keeps its 0.1 size");
        Assert(typeof(rc_character_state).GetField("foot_load") == null, "foot_load moved to rc_character_state_ext");
        using (var w = new World())
        {
            Character c = w.AddCharacter();
            rc_character_state_ext k = c.StateExt;
            Eq((uint)StateExtSize, k.struct_size, "StateExt sets struct_size");
            Eq(0, k.absorbing, "not absorbing at start");
            Assert(k.foot_load.left == 0f && k.helper_momentum.Length == 0f && k.pin_friction_ratio == 0f, "zero at start");
            Assert(k.get_up_progress == 0f && k.get_up_force == 0f, "no get-up at start");
            Eq(0u, k.hit_bodies, "no upper-body hit at start");
            // the ref overload with the full size
            var r = new rc_character_state_ext { struct_size = (uint)StateExtSize };
            Code(RC.OK, Native.rc_character_get_state_ext(c.Id, ref r), "ref overload");
            Assert(SameBytes(k, r), "ref overload = StateExt");
            // refused sizes
            foreach (uint bad in new uint[] { 0, 4, 7, (uint)StateExtSize + 1, (uint)StateExtSize + 4, uint.MaxValue })
            {
                var x = new rc_character_state_ext { struct_size = bad };
                Code(RC.ERR_INVALID_ARGUMENT, Native.rc_character_get_state_ext(c.Id, ref x), "struct_size " + bad);
                Assert(ReactCLib.LastError.Contains("struct_size"), "the message names struct_size: " + ReactCLib.LastError);
            }
            // pushed and stepped: the fields are not all 0
            c.ApplyForce(RC.BODY_CHEST, new Vec3(0, 0, 200f), 0.1f);
            Run(w, 0.5f);
            int result;
            byte[] full = StateExtBytes(c, (uint)StateExtSize, out result);
            Code(RC.OK, result, "full size");
            Eq((uint)StateExtSize, BitConverter.ToUInt32(full, 0), "struct_size written back");
            Assert(full.Skip(20).Any(b => b != 0), "foot_load / helper_momentum after the push");
            for (uint size = 8; size <= (uint)StateExtSize; ++size)
            {
                byte[] got = StateExtBytes(c, size, out result);
                Code(RC.OK, result, "struct_size " + size);
                Eq(size, BitConverter.ToUInt32(got, 0), "struct_size " + size + " written back");
                Assert(got.Skip(4).Take((int)size - 4).SequenceEqual(full.Skip(4).Take((int)size - 4)), "the first " + size + " bytes are the state");
                Assert(got.Skip((int)size).All(b => b == 0xAB), "nothing written past struct_size " + size);
            }
            c.Dispose();
            Throws(RC.ERR_INVALID_HANDLE, () => { var unused = c.StateExt; }, "StateExt of a destroyed character");
        }
    }

    // getting up (issue 16): rc_character_get_up, RC.PHASE_GETTING_UP, RC.EVENT_GET_UP,
    // StateExt.get_up_progress and get_up_force

    /// <summary>A chest push of push / 10 N*s along +Z, stepped until RC.EVENT_AT_REST (with a
    /// RC.LYING_* value) or 8 s: that event's value.</summary>
    static int PushOver(World w, Character c, float push)
    {
        c.ApplyForce(RC.BODY_CHEST, new Vec3(0, 0, push), 0.1f);
        for (int i = 0; i < (int)Math.Round(8.0 / Dt); ++i)
        {
            w.Step(Dt);
            foreach (rc_event e in c.PollEvents())
                if (e.type == RC.EVENT_AT_REST && e.value != RC.LYING_NONE)
                {
                    Eq(RC.PHASE_FALLEN, c.Phase, "fallen at rest");
                    return e.value;
                }
        }
        throw new Exception("no AT_REST within 8 s after a " + push / 10 + " N*s push (phase " + RC.PhaseName(c.Phase) + ")");
    }

    /// <summary>Steps until KINEMATIC (at most seconds): the phases gone through (each once, in
    /// order), the events, and the largest get_up_progress and get_up_force read while GETTING_UP
    /// (smallest progress too, and whether every progress was in [0, 1]). With record the output
    /// pose of every frame before KINEMATIC is added to it, the lying pose first.</summary>
    static List<int> FollowGetUp(World w, Character c, float seconds, List<rc_event> events, List<rc_pose> record,
                                 out float maxProgress, out float maxForce, out bool progressInRange)
    {
        var phases = new List<int> { c.Phase };
        maxProgress = 0f; maxForce = 0f; progressInRange = true;
        if (record != null) record.Add(c.GetPose());
        for (int i = 0; i < (int)Math.Round(seconds / Dt); ++i)
        {
            w.Step(Dt);
            int phase = c.Phase;
            if (phase != phases[phases.Count - 1]) phases.Add(phase);
            events.AddRange(c.PollEvents());
            if (phase == RC.PHASE_GETTING_UP)
            {
                rc_character_state_ext x = c.StateExt;
                progressInRange &= x.get_up_progress >= 0f && x.get_up_progress <= 1f;
                maxProgress = Math.Max(maxProgress, x.get_up_progress);
                maxForce = Math.Max(maxForce, x.get_up_force);
            }
            if (phase == RC.PHASE_KINEMATIC) break;
            if (record != null) record.Add(c.GetPose());
        }
        return phases;
    }

    static string Phases(List<int> phases) { return string.Join(",", phases.Select(p => RC.PhaseName(p))); }

    static int[] ReachedKinematic = { RC.PHASE_GETTING_UP, RC.PHASE_BLENDING, RC.PHASE_KINEMATIC };

    static void TestGetUpNamesAndStateExtFields()
    {
        Eq("GETTING_UP", ReactCLib.PhaseName(RC.PHASE_GETTING_UP), "rc_phase_name GETTING_UP");
        Eq("GETTING_UP", RC.PhaseName(4), "RC.PhaseName 4");
        Eq("GET_UP", ReactCLib.EventName(RC.EVENT_GET_UP), "rc_event_name GET_UP");
        Eq("GET_UP", RC.EventName(10), "RC.EventName 10");
        Eq(56, (int)Marshal.OffsetOf(typeof(rc_character_state_ext), "get_up_progress"), "offsetof get_up_progress");
        Eq(60, (int)Marshal.OffsetOf(typeof(rc_character_state_ext), "get_up_force"), "offsetof get_up_force");
        Eq(ReactCLib.StructOffset("rc_character_state_ext", "get_up_force"), (int)Marshal.OffsetOf(typeof(rc_character_state_ext), "get_up_force"),
           "the library's offsetof get_up_force");
        using (var w = new World())
        {
            Character c = w.AddCharacter();
            rc_character_state_ext x = c.StateExt;
            Assert(x.get_up_progress == 0f && x.get_up_force == 0f, "zero before any get-up");
            // an older caller's size (56, through lying_heading) leaves the new fields unwritten
            var old = new rc_character_state_ext { struct_size = 56, get_up_progress = 7f, get_up_force = 8f };
            Code(RC.OK, Native.rc_character_get_state_ext(c.Id, ref old), "struct_size 56");
            Assert(old.get_up_progress == 7f && old.get_up_force == 8f, "nothing written past 56 bytes");
        }
    }

    static void TestBuiltInGetUpAfterAFall()
    {
        foreach (float push in new[] { 2000f, -1500f }) // 200 N*s forward, 150 N*s backward
        {
            using (var w = new World())
            {
                Character c = w.AddCharacter();
                int lying = PushOver(w, c, push);
                Assert(lying == RC.LYING_FACE_UP || lying == RC.LYING_FACE_DOWN || lying == RC.LYING_SIDE, "lying " + lying);
                c.GetUp();
                Eq(RC.PHASE_GETTING_UP, c.Phase, "GetUp starts GETTING_UP");
                var events = new List<rc_event>();
                float maxProgress, maxForce;
                bool inRange;
                List<int> phases = FollowGetUp(w, c, 6f, events, null, out maxProgress, out maxForce, out inRange);
                string what = " (push " + push / 10 + " N*s)";
                Assert(phases.SequenceEqual(ReachedKinematic), "phases " + Phases(phases) + what);
                var types = events.Select(e => e.type).ToList();
                Eq(1, types.Count(t => t == RC.EVENT_GET_UP), "one GET_UP event" + what);
                Assert(!types.Contains(RC.EVENT_FELL), "no FELL" + what);
                Assert(types.IndexOf(RC.EVENT_GET_UP) < types.IndexOf(RC.EVENT_RECOVERED) &&
                       types.IndexOf(RC.EVENT_RECOVERED) < types.IndexOf(RC.EVENT_KINEMATIC), "GET_UP, RECOVERED, KINEMATIC in order" + what);
                rc_event g = events[types.IndexOf(RC.EVENT_GET_UP)];
                Eq(0, g.value, "GET_UP value: the built-in motion");
                Assert(g.position.y < 0.5f, "GET_UP at the pelvis, on the ground: " + g.position);
                Assert(inRange && maxProgress > 0.5f, "get_up_progress in [0, 1], reaching " + maxProgress + what);
                Assert(maxForce > 0f && !float.IsNaN(maxForce) && !float.IsInfinity(maxForce), "get_up_force " + maxForce + what);
                Assert(c.State.com.y > 0.8f && c.State.com.y < 1.2f, "standing: " + c.State.com);
                Eq(0f, c.StateExt.get_up_progress, "get_up_progress 0 once KINEMATIC");
            }
        }
    }

    static void TestGetUpIsRefusedUnlessFallen()
    {
        using (var w = new World())
        {
            Character c = w.AddCharacter();
            Throws(RC.ERR_WRONG_STATE, () => c.GetUp(), "GetUp while KINEMATIC");
            Eq(RC.PHASE_KINEMATIC, c.Phase, "still KINEMATIC");
            rc_pose p = c.GetPose();
            Throws(RC.ERR_WRONG_STATE, () => c.GetUp(new[] { p, p }, Dt), "GetUp(poses) while KINEMATIC");
            c.Activate(false);
            Throws(RC.ERR_WRONG_STATE, () => c.GetUp(), "GetUp while REACTING");
            c.Reset();
            c.Activate(true);
            c.GetUp();
            Eq(RC.PHASE_GETTING_UP, c.Phase, "GetUp from FALLEN");
            Throws(RC.ERR_WRONG_STATE, () => c.GetUp(), "GetUp while GETTING_UP");
            Assert(c.PollEvents().Any(e => e.type == RC.EVENT_GET_UP), "GET_UP event");
            c.Reset();
            c.Activate(true);
            c.Lod = 0;
            Throws(RC.ERR_WRONG_STATE, () => c.GetUp(), "GetUp while frozen");
            c.Lod = 1;
            c.GetUp();
            Eq(RC.PHASE_GETTING_UP, c.Phase, "GetUp after unfreezing");
            c.Dispose();
            Throws(RC.ERR_INVALID_HANDLE, () => c.GetUp(), "GetUp of a destroyed character");
        }
    }

    static void TestGetUpBadArguments()
    {
        using (var w = new World())
        {
            Character c = w.AddCharacter();
            c.Activate(true);
            w.Step(Dt);
            rc_pose p = c.GetPose();
            rc_pose bad = p;
            bad.root_position.x = float.NaN;
            Throws(RC.ERR_INVALID_ARGUMENT, () => c.GetUp(new[] { p }, Dt), "count 1");
            Throws(RC.ERR_INVALID_ARGUMENT, () => c.GetUp(new rc_pose[0], Dt), "count 0 with poses");
            Throws(RC.ERR_INVALID_ARGUMENT, () => c.GetUp(Enumerable.Repeat(p, 4097).ToArray(), Dt), "count 4097");
            Throws(RC.ERR_INVALID_ARGUMENT, () => c.GetUp(new[] { p, p }, 0f), "frame_time 0");
            Throws(RC.ERR_INVALID_ARGUMENT, () => c.GetUp(new[] { p, p }, float.NaN), "frame_time NaN");
            Throws(RC.ERR_INVALID_ARGUMENT, () => c.GetUp(new[] { p, p }, 0.0009f), "frame_time below 0.001");
            Throws(RC.ERR_INVALID_ARGUMENT, () => c.GetUp(new[] { p, p }, 1.5f), "frame_time above 1");
            ReactCException e = Throws(RC.ERR_NOT_FINITE, () => c.GetUp(new[] { p, bad }, Dt), "a NaN pose");
            Assert(e.NativeMessage.Contains("pose 1 of 2"), "the message names the pose: " + e.NativeMessage);
            Assert(e.Function == "rc_character_get_up", "function name " + e.Function);
            try { c.GetUp(null, Dt); throw new Exception("GetUp(null) did not throw"); }
            catch (ArgumentNullException) { }
            // the raw overloads: NULL with a count, and the marshalled array
            Code(RC.ERR_INVALID_ARGUMENT, Native.rc_character_get_up(c.Id, IntPtr.Zero, 3, Dt), "NULL poses, count 3");
            Code(RC.ERR_INVALID_ARGUMENT, Native.rc_character_get_up(c.Id, new[] { p }, 1, Dt), "array overload, count 1");
            Code(RC.ERR_INVALID_ARGUMENT, Native.rc_character_get_up(c.Id, new[] { p, p }, 2, float.NaN), "array overload, frame_time NaN");
            // nothing was started by the refusals; the bounds themselves are accepted
            Eq(RC.PHASE_FALLEN, c.Phase, "still FALLEN after the refusals");
            Assert(!c.PollEvents().Any(ev => ev.type == RC.EVENT_GET_UP), "no GET_UP from a refusal");
            c.GetUp(Enumerable.Repeat(p, 4096).ToArray(), 0.001f);
            Eq(RC.PHASE_GETTING_UP, c.Phase, "4096 poses, frame_time 0.001");
            c.Reset();
            c.Activate(true);
            Code(RC.OK, Native.rc_character_get_up(c.Id, new[] { p, p }, 2, 1f), "array overload, frame_time 1");
            Eq(RC.PHASE_GETTING_UP, c.Phase, "GETTING_UP through the array overload");
        }
    }

    static void TestGetUpFromARecordedClip()
    {
        // the output pose of every frame of a built-in get-up, recorded
        var record = new List<rc_pose>();
        using (var w = new World())
        {
            Character a = w.AddCharacter();
            PushOver(w, a, 2000f);
            a.GetUp();
            float mp, mf;
            bool inRange;
            List<int> phases = FollowGetUp(w, a, 6f, new List<rc_event>(), record, out mp, out mf, out inRange);
            Assert(phases.SequenceEqual(ReachedKinematic), "the recorded get-up: " + Phases(phases));
        }
        rc_pose[] clip = record.ToArray();
        Assert(clip.Length > 60 && clip.Length <= 4096, "recorded " + clip.Length + " poses");
        Assert(clip[0].root_position.y < 0.5f && clip[clip.Length - 1].root_position.y > 0.5f, "lying first, standing last");
        // the same clip through a Motion recording read back with Motion.Poses (rc_motion_get_poses)
        rc_pose[] fromMotion;
        using (Motion skeleton = Motion.FromText(Motion.HumanoidSkeletonBvh(ReactCLib.ResolveProportions(ReactCLib.DefaultCharacterDef()), Dt)))
        using (Motion rec = Motion.Recording(skeleton, Dt))
        {
            foreach (rc_pose p in clip) rec.AppendPose(p);
            rc_retarget_error[] errors;
            fromMotion = rec.Poses(out errors);
        }
        Eq(clip.Length, fromMotion.Length, "Motion.Poses length");
        // a second character falls (the same way, then the other way) and gets up along it
        foreach (var poses in new[] { clip, fromMotion })
            foreach (float push in new[] { 2000f, -1500f })
            {
                using (var w = new World())
                {
                    rc_character_def def = ReactCLib.DefaultCharacterDef();
                    def.position = new Vec3(3f, 0f, 0f);
                    Character b = w.AddCharacter(def);
                    PushOver(w, b, push);
                    b.GetUp(poses, Dt);
                    Eq(RC.PHASE_GETTING_UP, b.Phase, "GetUp(clip) starts GETTING_UP");
                    var events = new List<rc_event>();
                    float maxProgress, maxForce;
                    bool inRange;
                    List<int> phases = FollowGetUp(w, b, 7f, events, null, out maxProgress, out maxForce, out inRange);
                    string what = " (" + (poses == clip ? "recorded poses" : "Motion.Poses") + ", push " + push / 10 + " N*s)";
                    Assert(phases.SequenceEqual(ReachedKinematic), "phases " + Phases(phases) + what);
                    Assert(events.Where(e => e.type == RC.EVENT_GET_UP).Select(e => e.value).SequenceEqual(new[] { 1 }), "one GET_UP, value 1 (a clip)" + what);
                    Assert(!events.Any(e => e.type == RC.EVENT_FELL), "no FELL" + what);
                    Assert(inRange && maxProgress > 0.5f && maxForce > 0f, "progress " + maxProgress + ", force " + maxForce + what);
                    Assert(b.State.com.y > 0.8f && b.State.com.y < 1.2f, "standing: " + b.State.com + what);
                }
            }
    }

    static void TestTorqueOnly2IsRefused()
    {
        using (var w = new World())
        {
            Character c = w.AddCharacter();
            RefusedParamsChangeNothing(c, "torque_only", p => { p.torque_only = 2; return p; });
            Eq(0, c.Params.torque_only, "torque_only still 0");
            rc_character_def d = ReactCLib.DefaultCharacterDef();
            d.@params.torque_only = 2;
            Throws(RC.ERR_INVALID_ARGUMENT, () => w.AddCharacter(d), "a def with torque_only 2");
            Eq(1, w.CharacterCount, "no character made from it");
        }
    }

    // upper-body hits (issue 16): rc_params.upper_body_hits, RC.EVENT_HIT, StateExt.hit_bodies

    static string CmuWalkPath()
    {
        string path = Path.Combine(Path.Combine(Path.Combine(Path.Combine(Repo, "data"), "mocap"), "cmu"), "35_01.bvh");
        if (!File.Exists(path)) throw new SkipException("no " + path + " (pass --repo)");
        return path;
    }

    /// <summary>The CMU walk 35_01 (scale 0.056444, its reference frame dropped) retargeted to a
    /// 1.75 m ragdoll.</summary>
    static Motion LoadCmuWalk()
    {
        rc_motion_load_def ld = ReactCLib.DefaultMotionLoadDef();
        ld.scale = 0.056444f;
        ld.first_frame = 1;
        Motion m = Motion.Load(CmuWalkPath(), ld);
        m.SetTarget(1.75f);
        return m;
    }

    static double QuatAngleDeg(Quat a, Quat b)
    {
        double d = Math.Abs((double)a.x * b.x + (double)a.y * b.y + (double)a.z * b.z + (double)a.w * b.w);
        return 2.0 * Math.Acos(Math.Min(1.0, d)) * 180.0 / Math.PI;
    }

    /// <summary>A default character (upperBodyHits &lt; 0: its default params; else set through
    /// Params) driven by the walk every frame for 1 s, then 20 N*s at the head from the front
    /// (against its heading), then 2 s more of the walk. Per frame after the push: the events
    /// (with the frame they were polled in), StateExt.hit_bodies, the phase, and the neck's angle
    /// from the clip's neck (degrees).</summary>
    static void WalkAndHitTheHead(int upperBodyHits, List<KeyValuePair<int, rc_event>> events, List<uint> bodies,
                                  List<int> phases, List<double> neck)
    {
        using (Motion m = LoadCmuWalk())
        using (var w = new World())
        {
            Character c = w.AddCharacter();
            if (upperBodyHits >= 0)
            {
                rc_params p = c.Params;
                p.upper_body_hits = upperBodyHits;
                c.Params = p;
                Eq(upperBodyHits, c.Params.upper_body_hits, "upper_body_hits round trip");
            }
            double t = 0.0;
            for (int f = 0; f < 60; ++f)
            {
                rc_pose clip = m.SamplePose(t + Dt, RC.LOOP_ADVANCE);
                c.SetTargetPose(ref clip);
                w.Step(Dt);
                t += Dt;
            }
            Eq(RC.PHASE_KINEMATIC, c.Phase, "walking");
            c.PollEvents();
            float h = c.State.heading;
            c.ApplyImpulse(RC.BODY_HEAD, new Vec3(-20f * (float)Math.Sin(h), 0f, -20f * (float)Math.Cos(h)));
            for (int f = 0; f < 120; ++f)
            {
                rc_pose clip = m.SamplePose(t + Dt, RC.LOOP_ADVANCE);
                c.SetTargetPose(ref clip);
                w.Step(Dt);
                t += Dt;
                foreach (rc_event e in c.PollEvents()) events.Add(new KeyValuePair<int, rc_event>(f, e));
                bodies.Add(c.StateExt.hit_bodies);
                phases.Add(c.Phase);
                neck.Add(QuatAngleDeg(c.GetPose().joint_rotations[RC.JOINT_NECK], clip.joint_rotations[RC.JOINT_NECK]));
            }
        }
    }

    static void TestHitNamesParamsAndStateExtFields()
    {
        Eq(11, RC.EVENT_HIT, "RC.EVENT_HIT");
        Eq("HIT", ReactCLib.EventName(RC.EVENT_HIT), "rc_event_name HIT");
        Eq("HIT", RC.EventName(11), "RC.EventName 11");
        Eq(1, ReactCLib.DefaultParams().upper_body_hits, "default upper_body_hits");
        Eq(1, ReactCLib.DefaultCharacterDef().@params.upper_body_hits, "def params upper_body_hits");
        int paramsSize = Marshal.SizeOf(typeof(rc_params));
        Eq(paramsSize - 8, (int)Marshal.OffsetOf(typeof(rc_params), "upper_body_hits"), "upper_body_hits appended (stance_hip_balance after it)");
        Eq(ReactCLib.StructOffset("rc_params", "upper_body_hits"), (int)Marshal.OffsetOf(typeof(rc_params), "upper_body_hits"),
           "the library's offsetof upper_body_hits");
        Eq(64, (int)Marshal.OffsetOf(typeof(rc_character_state_ext), "hit_bodies"), "offsetof hit_bodies");
        Eq(ReactCLib.StructOffset("rc_character_state_ext", "hit_bodies"), (int)Marshal.OffsetOf(typeof(rc_character_state_ext), "hit_bodies"),
           "the library's offsetof hit_bodies");
        using (var w = new World())
        {
            Character c = w.AddCharacter();
            Eq(0u, c.StateExt.hit_bodies, "no hit at start");
            // an older caller's size (64, through get_up_force) leaves hit_bodies unwritten
            var old = new rc_character_state_ext { struct_size = 64, hit_bodies = 0x1234u };
            Code(RC.OK, Native.rc_character_get_state_ext(c.Id, ref old), "struct_size 64");
            Eq(0x1234u, old.hit_bodies, "nothing written past 64 bytes");
        }
    }

    static void TestParamsGetterFillsTheWholeStruct()
    {
        using (var w = new World())
        {
            Character c = w.AddCharacter();
            rc_params p = c.Params;
            Eq((uint)Marshal.SizeOf(typeof(rc_params)), p.struct_size, "Params: struct_size is the binding's sizeof");
            Eq(ReactCLib.StructSize("rc_params"), (int)p.struct_size, "the library's sizeof rc_params");
            Eq(1, p.upper_body_hits, "upper_body_hits 1 by default");
            Eq(1, p.protective_arms, "protective_arms 1 by default");
            // the raw call writes the whole struct
            rc_params raw;
            Code(RC.OK, Native.rc_character_get_params(c.Id, out raw), "rc_character_get_params");
            Assert(SameBytes(p, raw), "the raw call gets the whole struct");
        }
    }

    // rc_params.stance_hip_balance: appended last, 0 by default, 0 or 1 (anything else refused, the
    // params left as they were), a round trip through Params
    static void TestStanceHipBalanceParam()
    {
        int paramsSize = Marshal.SizeOf(typeof(rc_params));
        Eq(paramsSize - 4, (int)Marshal.OffsetOf(typeof(rc_params), "stance_hip_balance"), "stance_hip_balance appended at the end");
        Eq(ReactCLib.StructOffset("rc_params", "stance_hip_balance"), (int)Marshal.OffsetOf(typeof(rc_params), "stance_hip_balance"),
           "the library's offsetof stance_hip_balance");
        Eq(0, ReactCLib.DefaultParams().stance_hip_balance, "default stance_hip_balance");
        using (var w = new World())
        {
            Character c = w.AddCharacter();
            rc_params p = c.Params;
            Eq(0, p.stance_hip_balance, "stance_hip_balance 0 on a new character");
            p.stance_hip_balance = 1;
            c.Params = p;
            Eq(1, c.Params.stance_hip_balance, "stance_hip_balance round trip");
            RefusedParamsChangeNothing(c, "stance_hip_balance", q => { q.stance_hip_balance = 2; return q; });
        }
    }

    // A set of params that spoil() makes invalid in one field is refused with ERR_INVALID_ARGUMENT,
    // names the field, and leaves the character's params as they were.
    static void RefusedParamsChangeNothing(Character c, string field, Func<rc_params, rc_params> spoil)
    {
        rc_params before = c.Params;
        rc_params bad = spoil(before);
        ReactCException e = Throws(RC.ERR_INVALID_ARGUMENT, () => { c.Params = bad; }, field + " invalid");
        Assert(e.NativeMessage.Contains(field), "the message names the field: " + e.NativeMessage);
        Assert(SameBytes(before, c.Params), "params unchanged after the refused set");
    }

    static void TestUpperBodyHits2IsRefused()
    {
        using (var w = new World())
        {
            Character c = w.AddCharacter();
            rc_params before = c.Params;
            foreach (int v in new[] { 2, -1 })
            {
                rc_params bad = before;
                bad.upper_body_hits = v;
                ReactCException e = Throws(RC.ERR_INVALID_ARGUMENT, () => { c.Params = bad; }, "upper_body_hits " + v);
                Assert(e.NativeMessage.Contains("upper_body_hits"), "the message names the field: " + e.NativeMessage);
            }
            Assert(SameBytes(before, c.Params), "params unchanged after the refused set");
            Eq(1, c.Params.upper_body_hits, "upper_body_hits still 1");
            rc_character_def d = ReactCLib.DefaultCharacterDef();
            d.@params.upper_body_hits = 2;
            Throws(RC.ERR_INVALID_ARGUMENT, () => w.AddCharacter(d), "a def with upper_body_hits 2");
            Eq(1, w.CharacterCount, "no character made from it");
        }
    }

    static void TestUpperBodyHitOnTheWalk()
    {
        var events = new List<KeyValuePair<int, rc_event>>();
        var bodies = new List<uint>();
        var phases = new List<int>();
        var neck = new List<double>();
        WalkAndHitTheHead(-1, events, bodies, phases, neck);
        var hits = events.Where(e => e.Value.type == RC.EVENT_HIT).ToList();
        Eq(1, hits.Count, "one HIT event");
        Eq(RC.BODY_HEAD, hits[0].Value.value, "HIT value: the head");
        Assert(hits[0].Key <= 2, "HIT within the first frames, at frame " + hits[0].Key);
        Assert(hits[0].Value.position.y > 1.2f && hits[0].Value.position.y < 2f, "HIT at the head: " + hits[0].Value.position);
        Assert(bodies.Take(5).Contains(0xFEu), "hit_bodies 0xFE within 5 frames: " + string.Join(",", bodies.Take(5).Select(b => b.ToString("X"))));
        Assert(phases.All(p => p == RC.PHASE_KINEMATIC), "KINEMATIC for 2 s: " + string.Join(",", phases.Distinct().Select(p => RC.PhaseName(p))));
        Assert(!events.Any(e => e.Value.type == RC.EVENT_REACT || e.Value.type == RC.EVENT_FELL), "no REACT or FELL");
        double peak = neck.Take(36).Max();
        Assert(peak >= 10.0, "the neck turned " + peak + " deg from the clip's within 0.6 s (want >= 10)");
        Eq(0u, bodies[bodies.Count - 1], "hit_bodies 0 once it is over");
        Assert(neck[neck.Count - 1] < 1.0, "the neck the clip's again 2 s after: " + neck[neck.Count - 1] + " deg");
    }

    static void TestNoUpperBodyHitWithUpperBodyHits0()
    {
        var events = new List<KeyValuePair<int, rc_event>>();
        var bodies = new List<uint>();
        var phases = new List<int>();
        var neck = new List<double>();
        WalkAndHitTheHead(0, events, bodies, phases, neck);
        Assert(!events.Any(e => e.Value.type == RC.EVENT_HIT), "no HIT with upper_body_hits 0");
        Assert(bodies.All(b => b == 0u), "hit_bodies stays 0 with upper_body_hits 0");
        Assert(phases.All(p => p == RC.PHASE_KINEMATIC), "the gait absorbs it: KINEMATIC");
    }

    static void TestErrors()
    {
        using (var w = new World())
        {
            Character c = w.AddCharacter();
            float nan = float.NaN, inf = float.PositiveInfinity;
            // NULL
            rc_world_id wid;
            Code(RC.ERR_NULL_ARGUMENT, Native.rc_world_create(IntPtr.Zero, out wid), "world def NULL");
            Assert(wid.IsNull, "failed create leaves a null handle");
            rc_character_id cid;
            Code(RC.ERR_NULL_ARGUMENT, Native.rc_character_create(w.Id, IntPtr.Zero, out cid), "character def NULL");
            Code(RC.ERR_NULL_ARGUMENT, Native.rc_character_set_target_pose(c.Id, IntPtr.Zero), "pose NULL");
            Code(RC.ERR_NULL_ARGUMENT, Native.rc_character_apply_force(c.Id, 0, IntPtr.Zero, IntPtr.Zero, 0, 0.1f), "force NULL");
            Code(RC.ERR_NULL_ARGUMENT, Native.rc_bind_pose(1.75f, IntPtr.Zero), "bind pose NULL");
            Code(RC.ERR_NULL_ARGUMENT, Native.rc_character_get_state(c.Id, IntPtr.Zero), "state NULL");
            Code(RC.ERR_NULL_ARGUMENT, Native.rc_character_get_state_ext(c.Id, IntPtr.Zero), "state ext NULL");
            Code(RC.ERR_NULL_ARGUMENT, Native.rc_joint_limits(0, null), "limits NULL");
            int body;
            Code(RC.ERR_NULL_ARGUMENT, Native.rc_body_from_name(null, out body), "name NULL");
            int n;
            Code(RC.ERR_NULL_ARGUMENT, Native.rc_character_get_body_transforms(c.Id, null, 14, out n), "transforms NULL");
            Code(RC.ERR_NULL_ARGUMENT, Native.rc_character_poll_events(c.Id, null, 3, out n), "events NULL");
            Code(RC.ERR_NULL_ARGUMENT, Native.rc_worlds_step(null, 1, Dt, out n), "worlds NULL");
            // stale and forged handles
            var forged = new rc_character_id { index1 = c.Id.index1, generation = c.Id.generation + 1 };
            Code(RC.ERR_INVALID_HANDLE, Native.rc_character_reset(forged), "forged generation");
            Code(RC.ERR_INVALID_HANDLE, Native.rc_character_reset(new rc_character_id()), "null handle");
            Code(RC.ERR_INVALID_HANDLE, Native.rc_world_step(new rc_world_id { index1 = 100000, generation = 1 }, Dt, out n), "index out of range");
            Eq(0, Native.rc_world_is_valid(new rc_world_id()), "null world not valid");
            Character gone = w.AddCharacter();
            gone.Dispose();
            var pose = ReactCLib.BindPose();
            Throws(RC.ERR_INVALID_HANDLE, () => gone.SetTargetPose(ref pose), "set pose on disposed");
            Throws(RC.ERR_INVALID_HANDLE, () => gone.ApplyForce(0, new Vec3(1, 0, 0), 0.1f), "force on disposed");
            Throws(RC.ERR_INVALID_HANDLE, () => { var st = gone.State; }, "state of disposed");
            Throws(RC.ERR_INVALID_HANDLE, () => gone.PollEvents(), "events of disposed");
            Throws(RC.ERR_INVALID_HANDLE, () => { var u = gone.UserData; }, "user data of disposed");
            Code(RC.ERR_INVALID_HANDLE, Native.rc_character_destroy(gone.Id), "destroy twice");
            // not finite
            Throws(RC.ERR_NOT_FINITE, () => w.Step(nan), "dt NaN");
            Throws(RC.ERR_NOT_FINITE, () => w.SetGravity(new Vec3(0, nan, 0)), "gravity NaN");
            Throws(RC.ERR_NOT_FINITE, () => c.ApplyForce(0, new Vec3(nan, 0, 0), 0.1f), "force NaN");
            Throws(RC.ERR_NOT_FINITE, () => c.ApplyImpulse(0, new Vec3(0, 0, inf)), "impulse inf");
            Throws(RC.ERR_NOT_FINITE, () => ReactCLib.BindPose(nan), "height NaN");
            var bad = ReactCLib.BindPose();
            bad.joint_rotations[4] = new Quat(nan, 0, 0, 1);
            Throws(RC.ERR_NOT_FINITE, () => c.SetTargetPose(ref bad), "pose NaN");
            rc_character_def d = ReactCLib.DefaultCharacterDef();
            d.height = nan;
            Throws(RC.ERR_NOT_FINITE, () => w.AddCharacter(d), "def height NaN");
            // out of range
            Throws(RC.ERR_INVALID_ARGUMENT, () => w.Step(-1f), "dt < 0");
            Throws(RC.ERR_INVALID_ARGUMENT, () => w.Step(11f), "dt > 10");
            Throws(RC.ERR_INVALID_ARGUMENT, () => c.ApplyForce(RC.BODY_COUNT, new Vec3(1, 0, 0), 0.1f), "body out of range");
            Throws(RC.ERR_INVALID_ARGUMENT, () => c.ApplyForce(0, new Vec3(1, 0, 0), 0f), "duration 0");
            Throws(RC.ERR_INVALID_ARGUMENT, () => c.ApplyForce(0, new Vec3(1, 0, 0), Vec3Zero(), 5, 0.1f), "bad point space");
            Throws(RC.ERR_INVALID_ARGUMENT, () => ReactCLib.JointLimits(RC.JOINT_COUNT), "joint out of range");
            Throws(RC.ERR_INVALID_ARGUMENT, () => ReactCLib.BindPose(9f), "height out of range");
            d = ReactCLib.DefaultCharacterDef();
            d.mass = 1f;
            Throws(RC.ERR_INVALID_ARGUMENT, () => w.AddCharacter(d), "mass out of range");
            rc_world_def wd = ReactCLib.DefaultWorldDef();
            wd.substep = 1f;
            Throws(RC.ERR_INVALID_ARGUMENT, () => new World(wd), "substep out of range");
            bad = ReactCLib.BindPose();
            bad.joint_rotations[2] = new Quat(0, 0, 0, 0);
            Throws(RC.ERR_INVALID_ARGUMENT, () => c.SetTargetPose(ref bad), "zero quaternion");
            bad = ReactCLib.BindPose();
            bad.foot_contact.left = 4;
            Throws(RC.ERR_INVALID_ARGUMENT, () => c.SetTargetPose(ref bad), "bad contact flag");
            rc_params p = c.Params;
            p.fall_tilt = 10f;
            Throws(RC.ERR_INVALID_ARGUMENT, () => c.Params = p, "fall_tilt out of range");
            Code(RC.ERR_INVALID_ARGUMENT, Native.rc_character_activate(c.Id, 2), "go_limp 2");
            Throws(RC.ERR_INVALID_ARGUMENT, () => Character.SetTargetPoses(new[] { c }, new[] { bad }), "bulk with bad pose");
            // other codes
            Throws(RC.ERR_UNKNOWN_NAME, () => ReactCLib.BodyFromName("tail"), "unknown body");
            Code(RC.ERR_BUFFER_TOO_SMALL, Native.rc_character_get_body_transforms(c.Id, new rc_transform[5], 5, out n), "small buffer");
            Eq(RC.BODY_COUNT, n, "count reported with small buffer");
            Code(RC.ERR_BUFFER_TOO_SMALL, Native.rc_character_get_body_sizes(c.Id, new Vec3[13], 13, out n), "small sizes buffer");
            Code(RC.ERR_BUFFER_TOO_SMALL, Native.rc_character_get_body_masses(c.Id, new float[13], 13, out n), "small masses buffer");
            wd = ReactCLib.DefaultWorldDef();
            wd.struct_size = 4;
            Throws(RC.ERR_BAD_DEF, () => new World(wd), "bad struct_size");
            d = ReactCLib.DefaultCharacterDef();
            d.struct_size = 0;
            Throws(RC.ERR_BAD_DEF, () => ReactCLib.ResolveProportions(d), "bad def size");
            wd = ReactCLib.DefaultWorldDef();
            wd.thread_count = 65;
            Throws(RC.ERR_INVALID_ARGUMENT, () => new World(wd), "thread_count 65");
            wd.thread_count = 2;
            wd.enqueue_task = new IntPtr(1); /* without finish_task */
            Throws(RC.ERR_INVALID_ARGUMENT, () => new World(wd), "enqueue_task without finish_task");
            var e = Throws(RC.ERR_INVALID_ARGUMENT, () => w.Step(-1f), "message");
            Eq("rc_world_step", e.Function, "function name");
            Assert(e.NativeMessage.Contains("dt"), "message names the argument");
            Assert(ReactCLib.LastError.Length > 0, "last error kept");
            w.Step(Dt);
            Eq("", ReactCLib.LastError, "last error cleared by success");
        }
    }

    static Vec3 Vec3Zero() { return new Vec3(0, 0, 0); }

    // ---------------------------------------------------------------------------------------
    // world geometry
    // ---------------------------------------------------------------------------------------

    static readonly float[] BoxMeshVertices = { -2, -0.5f, -2, 2, -0.5f, -2, 2, 0.5f, -2, -2, 0.5f, -2,
                                                -2, -0.5f, 2, 2, -0.5f, 2, 2, 0.5f, 2, -2, 0.5f, 2 };
    static readonly int[] BoxMeshIndices = { 0, 2, 1, 0, 3, 2, 4, 5, 6, 4, 6, 7, 0, 1, 5, 0, 5, 4,
                                             3, 7, 6, 3, 6, 2, 0, 4, 7, 0, 7, 3, 1, 2, 6, 1, 6, 5 };

    static float LowestBody(Character c)
    {
        float lo = 1e9f;
        foreach (var t in c.GetBodyTransforms()) lo = Math.Min(lo, t.position.y);
        return lo;
    }

    static void TestShapesHoldARagdoll()
    {
        int[] types = { RC.SHAPE_BOX, RC.SHAPE_SPHERE, RC.SHAPE_HEIGHTFIELD, RC.SHAPE_MESH, RC.SHAPE_PLANE };
        foreach (int type in types)
        {
            rc_world_def wd = ReactCLib.DefaultWorldDef();
            wd.ground_enabled = 0;
            using (var w = new World(wd))
            {
                rc_shape_def d = ReactCLib.DefaultShapeDef();
                d.type = type;
                float[] heights = null, verts = null;
                int[] idx = null;
                if (type == RC.SHAPE_BOX) { d.half_extents = new Vec3(2, 0.5f, 2); d.position = new Vec3(0, -0.5f, 0); }
                if (type == RC.SHAPE_SPHERE) { d.radius = 20; d.position = new Vec3(0, -20, 0); }
                if (type == RC.SHAPE_HEIGHTFIELD) { heights = new float[81]; d.count_x = d.count_z = 9; d.cell_size_x = d.cell_size_z = 0.5f; }
                if (type == RC.SHAPE_MESH) { verts = BoxMeshVertices; idx = BoxMeshIndices; d.position = new Vec3(0, -0.5f, 0); }
                Shape s = w.AddShape(d, heights, verts, idx);
                Assert(s.IsValid, "shape valid");
                Eq(1, w.ShapeCount, "shape count");
                var c = w.AddCharacter();
                c.Activate(true);
                for (int i = 0; i < 150; ++i) w.Step(Dt);
                float lo = LowestBody(c);
                Assert(lo > -0.08f && lo < 0.2f, "shape type " + type + ": lowest body at " + lo);
                Assert(c.State.ground_contacts != 0, "ground contacts on the shape");
            }
        }
    }

    static void TestRaycastAndMovingShapes()
    {
        using (var w = new World())
        {
            rc_shape_def d = ReactCLib.DefaultShapeDef();
            d.position = new Vec3(5, 1, 0); // a 1 m box, top at 1.5
            Shape box = w.AddShape(d);
            rc_ray_hit hit;
            Assert(w.Raycast(new Vec3(5, 4, 0), new Vec3(0, -1, 0), 10, out hit), "hit the box");
            Eq(box.Id.index1, hit.shape.index1, "hit shape");
            Near(2.5, hit.distance, 1e-3, "distance to the box");
            Near(1.0, hit.normal.y, 1e-3, "box normal");
            Eq(-1, hit.body, "no body");
            Assert(w.Raycast(new Vec3(0, 4, 9), new Vec3(0, -1, 0), 10, RC.LAYER_DEFAULT, out hit), "hit the ground plane");
            Assert(hit.shape.IsNull && hit.character.IsNull, "ground: no shape, no character");
            Near(4.0, hit.distance, 1e-4, "distance to the ground");
            Assert(!w.Raycast(new Vec3(0, 4, 9), new Vec3(0, -1, 0), 10, 0u, out hit), "mask 0 hits nothing");
            var c = w.AddCharacter();
            Assert(w.Raycast(new Vec3(0, 1, 5), new Vec3(0, 0, -1), 10, out hit), "hit the character");
            Eq(c.Id.index1, hit.character.index1, "hit character");
            Assert(hit.body >= 0 && hit.body < RC.BODY_COUNT, "hit body");
            Assert(!w.Raycast(new Vec3(0, 1, 5), new Vec3(0, 0, -1), 10, ~RC.LAYER_CHARACTERS, out hit), "characters masked out");

            // a kinematic box moving into the character's back starts its reaction
            d = ReactCLib.DefaultShapeDef();
            d.kinematic = 1;
            d.half_extents = new Vec3(0.3f, 0.2f, 0.2f);
            d.position = new Vec3(0, 1.25f, -0.6f);
            Shape mover = w.AddShape(d);
            float z = -0.6f;
            int reacted = -1;
            for (int i = 0; i < 60; ++i)
            {
                mover.SetTransform(new Vec3(0, 1.25f, z), Quat.Identity, new Vec3(0, 0, 1.5f), Vec3Zero());
                w.Step(Dt);
                z += 1.5f * Dt;
                Near(z, mover.Transform.position.z, 1e-3, "the kinematic box moved with its velocity");
                if (reacted < 0 && c.Phase != RC.PHASE_KINEMATIC) reacted = i;
            }
            Assert(reacted >= 0 && reacted < 30, "reacted at frame " + reacted);
            mover.SetTransform(new Vec3(0, 3, -5), Quat.Identity); // stops
            box.Remove();
            Assert(!box.IsValid, "removed");
            Eq(1, w.ShapeCount, "one shape left");
            Throws(RC.ERR_INVALID_HANDLE, () => box.Remove(), "stale shape");
            for (int i = 0; i < 10; ++i) w.Step(Dt);
        }
    }

    static void TestGeometryErrorsAndContactEvents()
    {
        rc_world_def wd = ReactCLib.DefaultWorldDef();
        Eq(0x7FFFFFFFu, wd.character_collide_mask, "default character mask");
        Eq(0f, wd.contact_event_impulse, "events off by default");
        wd.ground_enabled = 0;
        wd.contact_event_impulse = 5f;
        using (var w = new World(wd))
        {
            rc_shape_def d = ReactCLib.DefaultShapeDef();
            Eq((uint)Marshal.SizeOf(typeof(rc_shape_def)), d.struct_size, "shape def size");
            d.half_extents.y = 0;
            Throws(RC.ERR_INVALID_ARGUMENT, () => w.AddShape(d), "zero size");
            d = ReactCLib.DefaultShapeDef();
            d.position.x = float.NaN;
            Throws(RC.ERR_NOT_FINITE, () => w.AddShape(d), "NaN position");
            d = ReactCLib.DefaultShapeDef();
            d.rotation = new Quat(0, 0, 0, 2);
            Throws(RC.ERR_INVALID_ARGUMENT, () => w.AddShape(d), "non-unit rotation");
            d = ReactCLib.DefaultShapeDef();
            d.friction = -1;
            Throws(RC.ERR_INVALID_ARGUMENT, () => w.AddShape(d), "negative friction");
            d = ReactCLib.DefaultShapeDef();
            d.type = RC.SHAPE_MESH;
            Throws(RC.ERR_INVALID_ARGUMENT, () => w.AddShape(d, null, BoxMeshVertices, new[] { 0, 1, 2, 3 }), "index count not 3n");
            Throws(RC.ERR_INVALID_ARGUMENT, () => w.AddShape(d, null, BoxMeshVertices, new[] { 0, 1, 9 }), "index out of range");
            Throws(RC.ERR_NULL_ARGUMENT, () => w.AddShape(d), "mesh without arrays");
            d = ReactCLib.DefaultShapeDef();
            d.type = RC.SHAPE_HEIGHTFIELD;
            d.count_x = d.count_z = 2;
            Throws(RC.ERR_NOT_FINITE, () => w.AddShape(d, new[] { 0f, float.PositiveInfinity, 0f, 0f }, null, null), "inf height");
            rc_shape_id none;
            Code(RC.ERR_NULL_ARGUMENT, Native.rc_world_add_shape(w.Id, IntPtr.Zero, out none), "null def");
            rc_ray_hit hit;
            Throws(RC.ERR_INVALID_ARGUMENT, () => w.Raycast(new Vec3(0, 1, 0), Vec3Zero(), 10, out hit), "zero direction");

            d = ReactCLib.DefaultShapeDef();
            d.half_extents = new Vec3(2, 0.5f, 2);
            d.position = new Vec3(0, -0.5f, 0);
            Shape floor = w.AddShape(d);
            rc_character_def cd = ReactCLib.DefaultCharacterDef();
            cd.position.y = 1f;
            var c = w.AddCharacter(cd);
            c.Activate(true);
            int seen = 0;
            for (int i = 0; i < 90; ++i)
            {
                w.Step(Dt);
                rc_contact_event[] events = w.GetContactEvents();
                foreach (var e in events)
                {
                    Eq(c.Id.index1, e.character.index1, "event character");
                    Eq(floor.Id.index1, e.other_shape.index1, "event shape");
                    Assert(e.impulse > 5f && e.normal.y > 0.5f, "event impulse and normal");
                    seen++;
                }
                if (events.Length > 1)
                {
                    int n;
                    Code(RC.ERR_BUFFER_TOO_SMALL, Native.rc_world_get_contact_events(w.Id, new rc_contact_event[1], 1, out n), "small event buffer");
                    Eq(events.Length, n, "event count with a small buffer");
                }
            }
            Assert(seen > 0, "contact events seen");
        }
    }

    // ---------------------------------------------------------------------------------------
    // motion
    // ---------------------------------------------------------------------------------------

    static string SkeletonPath() { return Path.Combine(Path.Combine(Path.Combine(Repo, "tests"), "csharp"), "humanoid_skeleton.bvh"); }

    static void TestMotion()
    {
        string text = File.ReadAllText(SkeletonPath());
        using (Motion m = Motion.FromText(text))
        using (Motion f = Motion.Load(SkeletonPath()))
        {
            Assert(m.IsValid && f.IsValid, "loaded");
            Eq(1, m.FrameCount, "frames");
            Eq(19, m.JointCount, "joints");
            Eq(6 + 3 * 18, m.ChannelCount, "channels");
            Near(1.0 / 60, m.FrameTime, 1e-6, "frame time");
            Near(m.FrameTime, m.Duration, 1e-6, "duration");
            Eq(false, m.HasReferenceFrame, "reference frame");
            Eq(RC.SKELETON_UNITY, m.SkeletonConvention, "convention");
            Eq("Hips", m.JointName(0), "joint name");
            Eq(0, m.FindJoint("hips"), "find joint");
            Eq(-1, m.JointParent(0), "root parent");
            Assert(m.JointOffset(1).y > 0, "spine offset");
            int first;
            int[] ch = m.JointChannels(1, out first);
            Eq(3, ch.Length, "spine channels");
            Eq(6, first, "spine first channel");
            Eq(m.ChannelCount, m.Frame(0).Length, "frame values");
            string reason;
            Assert(m.IsMapped(out reason), "mapped: " + reason);
            Eq(m.FindJoint("LeftFoot"), m.BodyJoint(RC.BODY_L_FOOT), "body joint");
            float height;
            rc_proportions p = m.FitProportions(out height);
            Near(ReactCLib.DefaultCharacterDef().height, height, 2e-3, "fitted height");
            Near(ReactCLib.ResolveProportions(ReactCLib.DefaultCharacterDef()).thigh, p.thigh, 1e-3, "fitted thigh");
            m.SetTarget(0f);
            m.SetTarget(1.75f, p);
            rc_retarget_error err;
            rc_pose pose = m.SamplePose(0.0, RC.LOOP_NONE, out err);
            for (int j = 0; j < RC.JOINT_COUNT; ++j) Near(1.0, pose.joint_rotations[j].w, 1e-5, "identity joint " + j);
            Assert(err.max_error < 1e-4f, "no retarget error");
            Assert(SameBytes(pose, m.SamplePose(0.0, RC.LOOP_WRAP)), "sample without error");
            Quat[] rot;
            Vec3[] trans;
            m.SampleJoints(0.0, RC.LOOP_NONE, out rot, out trans);
            Eq(19, rot.Length, "sampled joints");
            rc_retarget_error[] errs;
            Eq(1, m.Poses(out errs).Length, "all poses");
            m.DetectContacts();
            m.DetectContacts(ReactCLib.DefaultContactDef());
            Eq(RC.CONTACT_ON, m.Contacts(0).left, "contact");
            m.SetContacts(0, new Int2(RC.CONTACT_OFF, RC.CONTACT_ON));
            Eq(RC.CONTACT_OFF, m.Contacts(0).left, "set contact");
            m.MapBody(RC.BODY_HEAD, "Chest");
            Assert(!m.IsMapped(out reason) && reason.Length > 0, "conflicting map");
            Throws(RC.ERR_WRONG_STATE, () => m.SamplePose(0, RC.LOOP_NONE), "sample unmapped");
            m.MapBody(RC.BODY_HEAD, "Head");
            Eq(RC.SKELETON_CUSTOM, m.SkeletonConvention, "custom");
            Throws(RC.ERR_UNKNOWN_NAME, () => m.MapBody(RC.BODY_HEAD, "Tail"), "map unknown joint");

            using (Motion rec = Motion.Recording(f, 1f / 60))
            using (var w = new World())
            {
                Character c = w.AddCharacter();
                c.ApplyForce(RC.BODY_ABDOMEN, new Vec3(0, 0, 400), 0.1f);
                for (int i = 0; i < 10; ++i) { w.Step(Dt); rec.AppendPose(c.GetPose()); }
                Vec3 root;
                Eq(19, rec.PoseToJoints(c.GetPose(), out root).Length, "pose to joints");
                float[] values = rec.PoseToChannels(c.GetPose());
                rec.AppendFrame(values);
                Eq(11, rec.FrameCount, "recorded frames");
                string saved = rec.ToText(1f);
                Assert(saved.StartsWith("HIERARCHY") && saved.Contains("Frames: 11"), "BVH text");
                string path = Path.Combine(Path.GetTempPath(), "rc_cs_rec_" + Process.GetCurrentProcess().Id + ".bvh");
                rec.Save(path, 1f);
                Eq(saved, File.ReadAllText(path), "file = memory text");
                using (Motion again = Motion.Load(path, ReactCLib.DefaultMotionLoadDef()))
                {
                    Eq(11, again.FrameCount, "reloaded");
                    again.DropFrames(0, 1);
                    Eq(10, again.FrameCount, "dropped");
                }
                using (Motion again = Motion.FromText(saved, ReactCLib.DefaultMotionLoadDef())) Eq(11, again.FrameCount, "from text with def");
                File.Delete(path);
                Throws(RC.ERR_INVALID_ARGUMENT, () => rec.AppendFrame(new float[3]), "short frame");
            }
            Throws(RC.ERR_IO, () => Motion.Load("/nonexistent/x.bvh"), "missing file");
            Throws(RC.ERR_PARSE, () => Motion.FromText("HIERARCHY\nROOT Hips\n{\n"), "malformed");
            Throws(RC.ERR_INVALID_ARGUMENT, () => m.Frame(5), "frame out of range");
            Throws(RC.ERR_NOT_FINITE, () => m.SamplePose(double.NaN, RC.LOOP_NONE), "t NaN");
            int len;
            Code(RC.ERR_BUFFER_TOO_SMALL, Native.rc_motion_save_bvh_memory(m.Id, 1f, new byte[8], 8, out len), "small text buffer");
            Assert(len > 8, "length reported");
        }
        // the binding's own skeleton generator (for recording without a clip)
        rc_character_def cd = ReactCLib.DefaultCharacterDef();
        using (Motion g = Motion.FromText(Motion.HumanoidSkeletonBvh(ReactCLib.ResolveProportions(cd), 1f / 30)))
        {
            string why;
            Eq(19, g.JointCount, "generated skeleton joints");
            Assert(g.IsMapped(out why), "generated skeleton maps: " + why);
            Near(1.0 / 30, g.FrameTime, 1e-6, "generated frame time");
            float gh;
            g.FitProportions(out gh);
            Near(cd.height, gh, 2e-3, "generated skeleton fits the ragdoll's height");
        }
        Motion d = Motion.FromText(File.ReadAllText(SkeletonPath()));
        d.Dispose();
        Assert(!d.IsValid, "disposed motion");
        Throws(RC.ERR_INVALID_HANDLE, () => { var x = d.FrameCount; }, "motion after dispose");
        Code(RC.ERR_INVALID_HANDLE, Native.rc_motion_destroy(d.Id), "destroy motion twice");
    }

    // ---------------------------------------------------------------------------------------

    static int Main(string[] args)
    {
        for (int i = 0; i + 1 < args.Length; ++i)
        {
            if (args[i] == "--repo") Repo = args[i + 1];
            if (args[i] == "--lib") LibPath = args[i + 1];
        }
        Console.WriteLine("react_c C# tests: library " + ReactCLib.VersionString + ", repo " + Path.GetFullPath(Repo));
        var tests = typeof(Tests).GetMethods(BindingFlags.NonPublic | BindingFlags.Static)
            .Where(m => m.Name.StartsWith("Test", StringComparison.Ordinal) && m.GetParameters().Length == 0)
            .OrderBy(m => m.MetadataToken).ToList();
        int passed = 0, failed = 0, skipped = 0;
        foreach (MethodInfo t in tests)
        {
            try
            {
                t.Invoke(null, null);
                passed++;
                Console.WriteLine("PASS " + t.Name);
            }
            catch (TargetInvocationException e)
            {
                if (e.InnerException is SkipException) { skipped++; Console.WriteLine("SKIP " + t.Name + ": " + e.InnerException.Message); }
                else { failed++; Console.WriteLine("FAIL " + t.Name + ": " + e.InnerException); }
            }
        }
        Console.WriteLine(skipped > 0 ? string.Format("{0} passed, {1} failed, {2} skipped", passed, failed, skipped)
                                      : string.Format("{0} passed, {1} failed", passed, failed));
        return failed > 0 ? 1 : 0;
    }
}
