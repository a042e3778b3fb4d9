// The engine loop through the C# binding: the same work as bench/bench_loop.c (read its comment),
// through bindings/csharp's World and Character classes. Compiled and run by scripts/bench.sh:
//   mcs -optimize+ -out:BenchLoop.exe bench/BenchLoop.cs bindings/csharp/ReactC.Native.cs bindings/csharp/ReactC.cs
//   cp build/libreact_c.so .  &&  mono BenchLoop.exe [--characters N] [--frames F]   (defaults 100, 600)
// per_call: Character.SetTargetPose for each character, World.Step(1/60), Character.GetPose for
// each; batched: a CharacterGroup made once, group.SetTargetPoses(targets), World.Step,
// group.GetPoses(outs) into an array made once (no allocation per frame). Prints the same line
// format as the C one (us_calls: the set/get part alone), binding "csharp". Exit 2 on bad arguments.
using System;
using System.Diagnostics;
using System.Runtime.InteropServices;
using ReactC;

static class BenchLoop
{
    const int Warmup = 60;

    [StructLayout(LayoutKind.Sequential)]
    struct Timespec { public long sec; public long nsec; }

    [DllImport("libc", EntryPoint = "clock_gettime")]
    static extern int ClockGettime(int clock, out Timespec ts);

    // The process's CPU time (s), as the C loop measures it (CLOCK_PROCESS_CPUTIME_ID, to the
    // nanosecond). Process.TotalProcessorTime is counted in the kernel's 10 ms ticks on Linux:
    // over the loop's 25 ms it read 20 or 30 ms, never between; it is the fallback elsewhere.
    static bool s_clockOk = true;
    static double CpuSeconds()
    {
        if (s_clockOk && Environment.OSVersion.Platform == PlatformID.Unix)
        {
            try
            {
                Timespec t;
                if (ClockGettime(2, out t) == 0) return t.sec + t.nsec * 1e-9;
            }
            catch (Exception) { }
            s_clockOk = false;
        }
        var self = Process.GetCurrentProcess();
        self.Refresh();
        return self.TotalProcessorTime.TotalSeconds;
    }

    static void Run(bool batched, int n, int frames)
    {
        using (var w = new World())
        {
            var cs = new Character[n];
            var targets = new rc_pose[n];
            var baseZ = new double[n];
            rc_pose bind = ReactCLib.BindPose(1.75f);
            for (int i = 0; i < n; ++i)
            {
                rc_character_def cd = ReactCLib.DefaultCharacterDef();
                cd.position = new Vec3(4f * (i % 10), 0f, 4f * (i / 10));
                cs[i] = w.AddCharacter(cd);
                targets[i] = bind;
                targets[i].root_position.x += cd.position.x;
                baseZ[i] = (double)(bind.root_position.z + cd.position.z);
            }
            var group = new CharacterGroup(cs);
            var outs = new rc_pose[n];
            double checksum = 0, calls = 0;
            var wall = new Stopwatch();
            var clock = Stopwatch.StartNew();
            double cpu0 = 0;
            for (int f = 0; f < Warmup + frames; ++f)
            {
                if (f == Warmup) { cpu0 = CpuSeconds(); wall.Start(); checksum = 0; calls = 0; }
                double dz = 0.01 * (f % 100);
                double t0 = clock.Elapsed.TotalMilliseconds, t1, t2;
                if (batched)
                {
                    for (int i = 0; i < n; ++i) targets[i].root_position.z = (float)(baseZ[i] + dz);
                    group.SetTargetPoses(targets);
                    t1 = clock.Elapsed.TotalMilliseconds;
                    w.Step(1f / 60f);
                    t2 = clock.Elapsed.TotalMilliseconds;
                    group.GetPoses(outs);
                    for (int i = 0; i < n; ++i) checksum += outs[i].root_position.z;
                }
                else
                {
                    for (int i = 0; i < n; ++i)
                    {
                        targets[i].root_position.z = (float)(baseZ[i] + dz);
                        cs[i].SetTargetPose(ref targets[i]);
                    }
                    t1 = clock.Elapsed.TotalMilliseconds;
                    w.Step(1f / 60f);
                    t2 = clock.Elapsed.TotalMilliseconds;
                    for (int i = 0; i < n; ++i) checksum += cs[i].GetPose().root_position.z;
                }
                calls += (t1 - t0) + (clock.Elapsed.TotalMilliseconds - t2);
            }
            wall.Stop();
            double cpuUs = (CpuSeconds() - cpu0) * 1e6;
            Console.WriteLine(string.Format(System.Globalization.CultureInfo.InvariantCulture, "csharp {0} {1} {2} {3:F1} {4:F1} {5:F1} {6:F6}",
                batched ? "batched" : "per_call", n, frames, wall.Elapsed.TotalMilliseconds * 1000.0 / frames, cpuUs / frames,
                calls * 1000.0 / frames, checksum));
        }
    }

    static int Usage()
    {
        Console.Error.WriteLine("usage: mono BenchLoop.exe [--characters N] [--frames F]   (N in [1, 4096], F in [1, 1000000])");
        return 2;
    }

    static int Main(string[] args)
    {
        int n = 100, frames = 600;
        for (int i = 0; i < args.Length; ++i)
        {
            int v;
            if (args[i] == "--characters" && i + 1 < args.Length && int.TryParse(args[++i], out v) && v >= 1 && v <= RC.MAX_CHARACTERS) n = v;
            else if (args[i] == "--frames" && i + 1 < args.Length && int.TryParse(args[++i], out v) && v >= 1 && v <= 1000000) frames = v;
            else return Usage();
        }
        Console.WriteLine("# bench_loop (C# on mono " + Environment.Version + "): react_c " + ReactCLib.VersionString);
        Run(false, n, frames);
        Run(true, n, frames);
        return 0;
    }
}
