#!/usr/bin/env python3
"""The game's world as a figure: filmstrips of a few terrain cases of rc_eval's `terrain` family
(a slope, a stair, a wall, two characters), each through `rc_eval --trace ... --terrain SPEC`,
drawn as scripts/figures.py draws the paper's (side view over top view, COM path, foot target)
with the terrain's profile in the side view and its boxes in the top view; each case's simulated
poses are recorded as a BVH beside the picture (the pushed character; for two characters the
other one too).

    python3 scripts/terrain_figure.py [--build build] [--out docs/figures]

writes docs/figures/terrain.png and docs/figures/terrain_*.bvh.
"""
import argparse
import json
import os
import subprocess
import sys
from pathlib import Path

HERE = Path(__file__).resolve().parent
REPO = HERE.parent
sys.path.insert(0, str(HERE))

import matplotlib  # noqa: E402

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402

import figures  # noqa: E402  (write_bvh, and the binding's path)
import render_trace as rt  # noqa: E402

# (file tag, label, --terrain SPEC, part, push direction (deg, heading frame), impulse N*s)
CASES = [
    ("slope15_across", "slope 15 deg (uphill ahead), chest 30 N*s pushed across it, to the left", "slope:15", "chest", 90, 30),
    ("stair_up_behind", "3 steps of 0.15 m, the first edge 0.3 m behind, chest 30 N*s toward it", "stair_up:0.3:180",
     "chest", 180, 30),
    ("wall_behind", "wall 0.3 m behind, chest 60 N*s toward it", "wall:180:0.3", "chest", 180, 60),
    ("two_characters", "two characters 0.8 m apart (the other at the left), chest 40 N*s into it", "two:90", "chest",
     90, 40),
]


def run_case(build, case, out_csv, shared):
    tag, _, spec, part, d, imp = case
    cmd = [str(Path(build) / "tools" / "rc_eval"), "--trace", "stand", part, str(d), str(imp), "--terrain", spec,
           "--out", out_csv]
    if shared:
        cmd += ["--shared", shared]
    res = subprocess.run(cmd, capture_output=True, text=True, check=True)
    return json.loads(res.stdout.strip())


def verdict(r):
    s = "recovered" if r["recovered"] else "fell" if r["fell"] else "still reacting"
    s += ", %d steps" % r["steps"]
    if r.get("landings"):
        s += ", landings " + " ".join(l[0] for l in r["landings"])
    if r["terrain"]["kind"] == "wall":
        s += ", deepest in the wall %.1f cm" % (100 * r["max_shape_depth_m"])
    if r["terrain"]["kind"] == "two_characters":
        s += ", the other %s, overlap %.1f cm" % ("fell" if r["other_fell"] else "recovered" if r["other_recovered"]
                                                  else "still reacting", 100 * r["max_interpenetration_m"])
    return s


def main():
    ap = argparse.ArgumentParser()
    ap.add_argument("--build", default=str(REPO / "build"))
    ap.add_argument("--out", default=str(REPO / "docs" / "figures"))
    ap.add_argument("--shared", default=str(REPO / "data"))
    ap.add_argument("--frames", type=int, default=9)
    ap.add_argument("--until", type=float, default=3.0, help="last time shown (s)")
    args = ap.parse_args()
    if "REACT_C_LIBRARY" not in os.environ:  # the binding loads the library of this build
        for name in ("libreact_c.so", "libreact_c.dylib", "react_c.dll"):
            if (Path(args.build) / name).exists():
                os.environ["REACT_C_LIBRARY"] = str(Path(args.build) / name)
                break
    out = Path(args.out)
    out.mkdir(parents=True, exist_ok=True)
    tmp = out / ".traces_terrain"
    tmp.mkdir(exist_ok=True)
    traces = []
    for case in CASES:
        csv_path = tmp / ("%s.csv" % case[0])
        result = run_case(args.build, case, str(csv_path), args.shared)
        rows = rt.load(str(csv_path))
        terrain = rt.load_terrain(str(csv_path) + ".terrain")
        other_path = Path(str(csv_path) + ".other.csv")
        others = rt.load(str(other_path)) if other_path.exists() else None
        figures.write_bvh(rows, out / ("terrain_%s.bvh" % case[0]))
        if others:
            figures.write_bvh(others, out / ("terrain_%s_other.bvh" % case[0]))
        traces.append((case, rows, terrain, others, result))
        print("%s: %s" % (case[0], verdict(result)))
    n = args.frames
    f, axes = plt.subplots(2 * len(traces), n, figsize=(2.0 * n, 5.2 * len(traces)),
                           gridspec_kw={"height_ratios": [1.4, 1] * len(traces)})
    for t, (case, rows, terrain, others, result) in enumerate(traces):
        shown = [r for r in rows if r["t"] <= args.until] or rows
        other_shown = others[: len(shown)] if others else None
        rt.draw_strip([axes[2 * t], axes[2 * t + 1]], shown, n, case[1] + "\n(" + verdict(result) + ")", terrain,
                      other_shown)
    f.suptitle("The game's world: terrain cases of rc_eval --suite world (the controller stands and steps on the ground the world's query finds)",
               fontsize=12)
    f.tight_layout()
    f.savefig(out / "terrain.png", dpi=80)
    plt.close(f)
    for p in tmp.iterdir():
        p.unlink()
    tmp.rmdir()


if __name__ == "__main__":
    main()
