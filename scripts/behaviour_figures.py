#!/usr/bin/env python3
"""Draws issue 16's behaviours from the library, each case through `rc_eval --trace`:

  docs/figures/getup.png (+ getup_*.bvh)        a fall onto the back and one onto the front, at rest,
                                                 then the built-in get-up to standing (KINEMATIC)
  docs/figures/catch_fall.png (+ catch_fall_*.bvh)  the same forward fall with the protective arms
                                                 and without (rc_params.protective_arms 0)
  docs/figures/hits.png (+ hits_*.bvh)          the walk hit on the head with 20 N*s: the upper body
                                                 takes it (rc_params.upper_body_hits) or only the sway

Each filmstrip is a side view over a top view; the simulated (shown) poses are recorded as BVH on
a skeleton matching the ragdoll (opens in Blender, Y up).

    python3 scripts/behaviour_figures.py [--build build] [--out docs/figures]
"""
import argparse
import sys
from pathlib import Path

HERE = Path(__file__).resolve().parent
REPO = HERE.parent
sys.path.insert(0, str(HERE))
sys.path.insert(0, str(REPO / "bindings" / "python"))

import matplotlib  # noqa: E402

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402

import figures  # noqa: E402  (run_case, write_bvh)
import render_trace as rt  # noqa: E402

GETTING_UP = 4

# name: (title, [(label, case, trace options, bvh name, window)]); window(rows) -> the rows shown
def _from_get_up(rows):
    first = next((i for i, r in enumerate(rows) if int(r["phase"]) == GETTING_UP), 0)
    start = max(0, first - 30)
    return rows[start:]


def _fall(rows):
    return [r for r in rows if 0.5 <= r["t"] <= 1.4]


def _hit(rows):
    return [r for r in rows if 0.98 <= r["t"] <= 1.38]


FIGURES = {
    "getup": ("Getting up (built-in motion): at rest on its back (top) and its front, to standing",
              [("stand, chest 200 N*s from the front, lying face up", ("stand", "chest", 180, 200), ["--get-up"],
                "getup_face_up", _from_get_up),
               ("stand, chest 200 N*s from behind, lying face down", ("stand", "chest", 0, 200), ["--get-up"],
                "getup_face_down", _from_get_up)]),
    "catch_fall": ("Protective arms: the same forward fall with the arms reaching (top) and limp",
                   [("protective_arms 1 (default)", ("stand", "chest", 0, 200), [], "catch_fall_arms", _fall),
                    ("protective_arms 0", ("stand", "chest", 0, 200), ["--param", "protective_arms=0"],
                     "catch_fall_limp", _fall)]),
    "hits": ("Upper-body hit: walking, the head hit with 20 N*s from the front; the upper body takes it (top), "
             "or the gait's sway only",
             [("upper_body_hits 1 (default)", ("walk", "head", 180, 20), [], "hits_upper_body", _hit),
              ("upper_body_hits 0", ("walk", "head", 180, 20), ["--param", "upper_body_hits=0"], "hits_sway_only",
               _hit)]),
}


def main():
    ap = argparse.ArgumentParser()
    ap.add_argument("--build", default=str(REPO / "build"))
    ap.add_argument("--out", default=str(REPO / "docs" / "figures"))
    ap.add_argument("--shared", default=str(REPO / "data"))
    ap.add_argument("--frames", type=int, default=9)
    ap.add_argument("--only", default="", help="comma-separated figure names")
    args = ap.parse_args()
    out = Path(args.out)
    out.mkdir(parents=True, exist_ok=True)
    tmp = out / ".behaviour_traces"
    tmp.mkdir(exist_ok=True)
    for name, (title, cases) in FIGURES.items():
        if args.only and name not in args.only.split(","):
            continue
        strips = []
        for k, (label, case, extra, bvh, window) in enumerate(cases):
            csv_path = tmp / ("%s_%d.csv" % (name, k))
            summary = figures.run_case(args.build, case, str(csv_path), args.shared, extra)
            rows = rt.load(str(csv_path))
            figures.write_bvh(rows, out / (bvh + ".bvh"))
            strips.append((label, window(rows) or rows, summary))
        n = args.frames
        f, axes = plt.subplots(2 * len(strips), n, figsize=(2.0 * n, 5.2 * len(strips)),
                               gridspec_kw={"height_ratios": [1.4, 1] * len(strips)})
        for t, (label, rows, _) in enumerate(strips):
            rt.draw_strip([axes[2 * t], axes[2 * t + 1]], rows, n, label)
        f.suptitle(title, fontsize=12)
        f.tight_layout()
        f.savefig(out / (name + ".png"), dpi=80)
        plt.close(f)
        print(name, ":", "; ".join(s[:160] for _, _, s in strips))
    for p in tmp.iterdir():
        p.unlink()
    tmp.rmdir()


if __name__ == "__main__":
    main()
