// react_c console push demo (Mono / .NET): a standing character is pushed from behind and its
// reaction is printed as a timeline; the simulated motion is saved as BVH and the timeline as
// CSV into an output directory.
//
//   mcs -out:PushDemo.exe samples/csharp/PushDemo.cs bindings/csharp/ReactC.Native.cs bindings/csharp/ReactC.cs
//   cp build/libreact_c.so .   # or LD_LIBRARY_PATH=build
//   mono PushDemo.exe [OUT_DIR] [IMPULSE_NS]        (defaults: out, 60: it takes steps)
//
// Writes OUT_DIR/push_demo_cs.bvh and OUT_DIR/push_demo_cs_timeline.csv.
using System;
using System.Globalization;
using System.IO;
using System.Text;
using ReactC;

static class PushDemo
{
    static int Main(string[] args)
    {
        string outDir = args.Length > 0 ? args[0] : "out";
        float impulse = args.Length > 1 ? float.Parse(args[1], CultureInfo.InvariantCulture) : 60f;
        const float dt = 1f / 60f, duration = 0.1f, pushAt = 0.3f, seconds = 5f;
        var inv = CultureInfo.InvariantCulture;
        Directory.CreateDirectory(outDir);
        Console.WriteLine("react_c " + ReactCLib.VersionString + "; " + ReactCLib.BuildInfo);
        ReactCLib.SetLogCallback((level, message) => Console.WriteLine("  [log " + level + "] " + message), RC.LOG_WARNING);
        try
        {
            rc_character_def def = ReactCLib.DefaultCharacterDef();
            rc_proportions props = ReactCLib.ResolveProportions(def);
            using (var world = new World())
            using (var skeleton = Motion.FromText(Motion.HumanoidSkeletonBvh(props, dt)))
            using (var recording = Motion.Recording(skeleton, dt))
            {
                Character ch = world.AddCharacter(def);
                Console.WriteLine(string.Format(inv, "\n{0:0} N*s on the belly from behind (+Z) over {1} s at t = {2} s", impulse, duration, pushAt));
                Console.WriteLine(string.Format("{0,6}  {1,-9} {2,-11} {3,5} {4,6} {5,6}  {6,-4} {7}", "t(s)", "phase", "step", "steps", "tilt", "speed", "feet", "COM (m)"));
                var csv = new StringBuilder("time,phase,step_phase,stepping_leg,step_count,tilt_deg,com_x,com_y,com_z,foot_target_x,foot_target_y,foot_target_z\n");
                int lastPhase = -1, lastStep = -1;
                bool pushed = false;
                for (int frame = 0; frame < (int)(seconds / dt); ++frame)
                {
                    if (!pushed && frame * dt >= pushAt)
                    {
                        ch.ApplyForce(RC.BODY_ABDOMEN, new Vec3(0, 0, impulse / duration), duration);
                        pushed = true;
                    }
                    world.Step(dt);
                    rc_character_state s = ch.State;
                    recording.AppendPose(ch.GetPose());
                    string step = s.step_phase == RC.STEP_NONE ? "-" :
                        (s.step_phase == RC.STEP_LIFT ? "lift " : "place ") + (s.stepping_leg == RC.LEFT ? "L" : "R");
                    csv.Append(string.Format(inv, "{0:F4},{1},{2},{3},{4},{5:F2},{6:F4},{7:F4},{8:F4},{9:F4},{10:F4},{11:F4}\n",
                        world.Time, RC.PhaseName(s.phase), s.step_phase, s.stepping_leg, s.step_count, s.tilt * 57.29578f,
                        s.com.x, s.com.y, s.com.z, s.foot_target.x, s.foot_target.y, s.foot_target.z));
                    if (frame % 15 == 0 || s.phase != lastPhase || s.step_phase != lastStep)
                    {
                        float speed = (float)Math.Sqrt(s.com_velocity.x * s.com_velocity.x + s.com_velocity.z * s.com_velocity.z);
                        Console.WriteLine(string.Format(inv, "{0,6:F3}  {1,-9} {2,-11} {3,5} {4,5:F1}° {5,6:F2}  {6}{7}   {8}",
                            world.Time, RC.PhaseName(s.phase), step, s.step_count, s.tilt * 57.29578f, speed,
                            s.foot_contact.left != 0 ? "L" : "-", s.foot_contact.right != 0 ? "R" : "-", s.com));
                        lastPhase = s.phase;
                        lastStep = s.step_phase;
                    }
                }
                Console.Write("events:");
                foreach (rc_event e in ch.PollEvents())
                    Console.Write(string.Format(inv, " {0}@{1:F3}s", RC.EventName(e.type), e.time));
                Console.WriteLine();
                rc_character_state end = ch.State;
                Console.WriteLine(string.Format(inv, "result: {0} after {1} step(s)", RC.PhaseName(end.phase), end.step_count));
                string bvh = Path.Combine(outDir, "push_demo_cs.bvh"), timeline = Path.Combine(outDir, "push_demo_cs_timeline.csv");
                recording.Save(bvh, 1f);
                File.WriteAllText(timeline, csv.ToString());
                Console.WriteLine("wrote " + bvh + " (" + new FileInfo(bvh).Length + " bytes)");
                Console.WriteLine("wrote " + timeline + " (" + new FileInfo(timeline).Length + " bytes)");
            }
        }
        catch (ReactCException e)
        {
            Console.Error.WriteLine("react_c: " + e.Message);
            return 1;
        }
        finally
        {
            ReactCLib.SetLogCallback(null, RC.LOG_WARNING);
        }
        return 0;
    }
}
