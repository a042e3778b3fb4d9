#!/usr/bin/env python3
"""Regenerates the paper's figures (METHOD.md section 5) from the library:

  docs/figures/fig6.png (+ fig6_*.bvh)  stand, belly, pushed from behind, three impulses
  docs/figures/fig7.png (+ fig7_*.bvh)  stand, belly, pushed from the front, the side, behind
  docs/figures/fig8.png (+ fig8.bvh)    walking, head, chest, left shoulder in succession

Each case runs through `rc_eval --trace` (the scenario definitions of scenarios/scenario.c),
is drawn as a filmstrip (side view over top view, COM path, foot target), and its simulated
poses are recorded as a BVH on a skeleton matching the ragdoll (opens in Blender, Y up).

    python3 scripts/figures.py [--build build] [--out docs/figures]
"""
import argparse
import csv
import os
import subprocess
import sys
from pathlib import Path

HERE = Path(__file__).resolve().parent
REPO = HERE.parent
sys.path.insert(0, str(HERE))
sys.path.insert(0, str(REPO / "bindings" / "python"))

import matplotlib  # noqa: E402

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402

import render_trace as rt  # noqa: E402

FIGURES = {
    "fig6": ("Fig. 6: stand, belly, pushed from behind: a larger push, longer steps",
             [("stand", "belly", 0, 50), ("stand", "belly", 0, 70), ("stand", "belly", 0, 80)]),
    "fig7": ("Fig. 7: stand, belly, 50 N*s from the front, the side and behind: side pushes turn",
             [("stand", "belly", 180, 50), ("stand", "belly", 270, 50), ("stand", "belly", 0, 50)]),
    "fig8": ("Fig. 8: walking, pushed on the head (front), the chest and the left shoulder, 0.3 s apart",
             [("successive", "head", 180, 30)]),
}


def run_case(build, case, out_csv, shared, extra=()):
    """`rc_eval --trace` of case (motion, part, direction, impulse), with the trace options extra;
    its summary (JSON)."""
    motion, part, d, imp = case
    cmd = [str(Path(build) / "tools" / "rc_eval"), "--trace", motion, part, str(d), str(imp), "--out", out_csv] + list(extra)
    if shared:
        cmd += ["--shared", shared]
    res = subprocess.run(cmd, capture_output=True, text=True, check=True)
    return res.stdout.strip()


def write_bvh(rows, path):
    import react_c as rc

    skeleton = rc.Motion.from_text(rc.humanoid_skeleton_bvh())
    rec = rc.Motion.recording(skeleton, 1.0 / 60.0)
    joints = [rc.joint_name(j) for j in range(rc.JOINT_COUNT)]
    for r in rows:
        p = rc.Pose()
        p.root_position = [r["root_px"], r["root_py"], r["root_pz"]]
        p.root_rotation = [r["root_qx"], r["root_qy"], r["root_qz"], r["root_qw"]]
        p.joint_rotations = [[r[j + "_qx"], r[j + "_qy"], r[j + "_qz"], r[j + "_qw"]] for j in joints]
        rec.append_pose(p)
    rec.save(str(path))
    rec.close()
    skeleton.close()


def label(case):
    motion, part, d, imp = case
    if motion == "successive":
        return "successive pushes"
    names = {0: "from behind", 90: "toward the left", 180: "from the front", 270: "toward the right"}
    return "%s, %s %s, %g N*s" % (motion, part, names.get(d, "%d deg" % d), imp)


def main():
    ap = argparse.ArgumentParser()
    ap.add_argument("--build", default=str(REPO / "build"))
    ap.add_argument("--out", default=str(REPO / "docs" / "figures"))
    ap.add_argument("--shared", default=str(REPO / "data"))
    ap.add_argument("--frames", type=int, default=9)
    args = ap.parse_args()
    out = Path(args.out)
    out.mkdir(parents=True, exist_ok=True)
    tmp = out / ".traces"
    tmp.mkdir(exist_ok=True)
    for fig, (title, cases) in FIGURES.items():
        traces = []
        for k, case in enumerate(cases):
            csv_path = tmp / ("%s_%d.csv" % (fig, k))
            summary = run_case(args.build, case, str(csv_path), args.shared)
            rows = rt.load(str(csv_path))
            traces.append((case, rows, summary))
            bvh = out / ("%s.bvh" % fig if len(cases) == 1 else "%s_%s_%g.bvh" % (fig, case[1] + "_" + str(case[2]), case[3]))
            write_bvh(rows, bvh)
        n = args.frames
        fig_h = 5.2 * len(traces)
        f, axes = plt.subplots(2 * len(traces), n, figsize=(2.0 * n, fig_h),
                               gridspec_kw={"height_ratios": [1.4, 1] * len(traces)})
        for t, (case, rows, _) in enumerate(traces):
            until = 3.5 if case[0] != "successive" else 3.0
            shown = [r for r in rows if r["t"] <= until] or rows
            rt.draw_strip([axes[2 * t], axes[2 * t + 1]], shown, n, label(case))
        f.suptitle(title, fontsize=12)
        f.tight_layout()
        f.savefig(out / (fig + ".png"), dpi=80)
        plt.close(f)
        print(fig, ":", "; ".join(s for _, _, s in traces)[:400])
    for p in tmp.iterdir():
        p.unlink()
    tmp.rmdir()


if __name__ == "__main__":
    main()
