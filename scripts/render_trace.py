#!/usr/bin/env python3
"""Filmstrip of a react_c trace (rc_eval --trace ... --out FILE.csv): the capsule/box figure
from the side and from above at evenly spaced times, with the COM path and the foot targets.

    render_trace.py TRACE.csv OUT.png [--frames N] [--title TEXT] [--every SECONDS]

A terrain trace (rc_eval --trace ... --terrain SPEC) has TRACE.csv.terrain beside it: the ground's
profile is drawn in the side view and the box shapes' footprints in the top view; a two-character
trace's TRACE.csv.other.csv is drawn too (lighter).
"""
import argparse
import csv
import math

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402

BODIES = ["pelvis", "abdomen", "chest", "head", "left_upper_arm", "left_forearm", "right_upper_arm",
          "right_forearm", "left_thigh", "left_shin", "left_foot", "right_thigh", "right_shin", "right_foot"]
CAPSULES = {"left_upper_arm", "left_forearm", "right_upper_arm", "right_forearm", "left_thigh", "left_shin",
            "right_thigh", "right_shin"}
PHASES = ["kinematic", "reacting", "blending", "fallen", "getting up"]
COLOURS = {"left": "#1f77b4", "right": "#d62728", "": "#555555"}


def rotate(q, v):
    x, y, z, w = q
    tx, ty, tz = 2 * (y * v[2] - z * v[1]), 2 * (z * v[0] - x * v[2]), 2 * (x * v[1] - y * v[0])
    return (v[0] + w * tx + (y * tz - z * ty), v[1] + w * ty + (z * tx - x * tz), v[2] + w * tz + (x * ty - y * tx))


def load(path):
    with open(path) as f:
        rows = list(csv.DictReader(f))
    return [{k: float(v) for k, v in r.items()} for r in rows]


def body_outline(r, name):
    """Corner points of the body's box (capsules: their bounding box) in world space."""
    p = (r[name + "_px"], r[name + "_py"], r[name + "_pz"])
    q = (r[name + "_qx"], r[name + "_qy"], r[name + "_qz"], r[name + "_qw"])
    h = (r[name + "_hx"], r[name + "_hy"], r[name + "_hz"])
    pts = []
    for sx in (-1, 1):
        for sy in (-1, 1):
            for sz in (-1, 1):
                d = rotate(q, (sx * h[0], sy * h[1], sz * h[2]))
                pts.append((p[0] + d[0], p[1] + d[1], p[2] + d[2]))
    return p, q, h, pts


def segment(r, name):
    p = (r[name + "_px"], r[name + "_py"], r[name + "_pz"])
    q = (r[name + "_qx"], r[name + "_qy"], r[name + "_qz"], r[name + "_qw"])
    hy = r[name + "_hy"] - r[name + "_hx"]
    a, b = rotate(q, (0, hy, 0)), rotate(q, (0, -hy, 0))
    return (p[0] + a[0], p[1] + a[1], p[2] + a[2]), (p[0] + b[0], p[1] + b[1], p[2] + b[2]), r[name + "_hx"]


def load_terrain(path):
    """The lines of rc_scn_write_terrain: boxes (centre, rotation, half extents) and the profile."""
    boxes, profile = [], []
    with open(path) as f:
        for line in f:
            w = line.split()
            if w and w[0] == "box":
                v = [float(x) for x in w[1:]]
                boxes.append((v[0:3], v[3:7], v[7:10]))
            elif w and w[0] == "profile":
                profile.append((float(w[1]), float(w[2])))
    return {"boxes": boxes, "profile": profile}


def draw_terrain(ax, terrain, view):
    if view == "side":
        prof = terrain["profile"]
        if prof:
            zs, ys = [p[0] for p in prof], [min(p[1], 3.0) for p in prof]
            ax.fill_between(zs, ys, [-2.0] * len(zs), color="#bbbbbb", lw=0, zorder=0)
            ax.plot(zs, ys, color="#777777", lw=1, zorder=0)
        return
    for pos, q, h in terrain["boxes"]:
        corners = [rotate(q, (sx * h[0], -h[1], sz * h[2])) for sx, sz in ((-1, -1), (1, -1), (1, 1), (-1, 1))]
        ax.fill([-(pos[0] + c[0]) for c in corners], [pos[2] + c[2] for c in corners], color="#bbbbbb", alpha=0.6,
                lw=0.5, ec="#777777", zorder=0)


def side(name):
    return "left" if name.startswith("left") else "right" if name.startswith("right") else ""


def draw(ax, r, view, alpha=1.0):
    # view "side": horizontal = z (forward at heading 0), vertical = y; "top": x right-left flipped, z up
    def proj(v):
        return (v[2], v[1]) if view == "side" else (-v[0], v[2])

    order = BODIES if view == "side" else sorted(BODIES, key=lambda n: r[n + "_py"])
    for name in order:
        col = COLOURS[side(name)]
        if name in CAPSULES:
            a, b, rad = segment(r, name)
            pa, pb = proj(a), proj(b)
            ax.plot([pa[0], pb[0]], [pa[1], pb[1]], color=col, lw=max(1.0, rad * 110), alpha=alpha,
                    solid_capstyle="round")
        else:
            _, _, _, pts = body_outline(r, name)
            pp = [proj(v) for v in pts]
            xs, ys = [v[0] for v in pp], [v[1] for v in pp]
            ax.fill([min(xs), max(xs), max(xs), min(xs)], [min(ys), min(ys), max(ys), max(ys)], color=col,
                    alpha=0.55 * alpha, lw=0)


def draw_strip(axes_rows, rows, n, title="", terrain=None, others=None):
    """One filmstrip into two rows of axes (side, top): n frames evenly spaced over rows. Nullable:
    terrain (load_terrain), others (the second character's rows, frame for frame)."""
    n = max(2, n)
    idx = [round(i * (len(rows) - 1) / (n - 1)) for i in range(n)]
    zs = [r["com_z"] for r in rows] + [r["target_z"] for r in rows if int(r["step_phase"]) > 0]
    xs = [-r["com_x"] for r in rows] + [-r["target_x"] for r in rows if int(r["step_phase"]) > 0]
    zmid, xmid = 0.5 * (min(zs) + max(zs)), 0.5 * (min(xs) + max(xs))
    half = max(1.0, 0.5 * (max(zs) - min(zs)) + 0.6, 0.5 * (max(xs) - min(xs)) + 0.6)
    for k, i in enumerate(idx):
        r = rows[i]
        for row, view in enumerate(("side", "top")):
            ax = axes_rows[row][k]
            if terrain is not None:
                draw_terrain(ax, terrain, view)
            if others:
                draw(ax, others[min(i, len(others) - 1)], view, alpha=0.45)
            draw(ax, r, view)
            if view == "side":
                lo = -0.05
                if terrain is None:
                    ax.axhline(0, color="#888", lw=1)
                else:
                    seen = [p[1] for p in terrain["profile"] if zmid - half <= p[0] <= zmid + half]
                    lo = min([0.0] + seen) - 0.05
                ax.set_xlim(zmid - half, zmid + half)
                ax.set_ylim(lo, lo + 2.0)
                ax.set_title("%.2f s\n%s, %d steps" % (r["t"], PHASES[int(r["phase"])], int(r["steps"])), fontsize=8)
            else:
                ax.plot([-q["com_x"] for q in rows[: i + 1]], [q["com_z"] for q in rows[: i + 1]], color="#2ca02c",
                        lw=1)
                if int(r["step_phase"]) > 0:
                    ax.plot([-r["target_x"]], [r["target_z"]], marker="x", color="k", ms=7, mew=2)
                ax.set_xlim(xmid - half, xmid + half)
                ax.set_ylim(zmid - half, zmid + half)
            ax.set_aspect("equal")
            ax.set_xticks([])
            ax.set_yticks([])
    axes_rows[0][0].set_ylabel((title + "\n" if title else "") + "side (forward ->)", fontsize=8)
    axes_rows[1][0].set_ylabel("top (COM path, x = foot target)", fontsize=8)


def main():
    ap = argparse.ArgumentParser()
    ap.add_argument("trace")
    ap.add_argument("out")
    ap.add_argument("--frames", type=int, default=8)
    ap.add_argument("--title", default="")
    ap.add_argument("--until", type=float, default=0.0, help="last time to show (s); 0 = end")
    args = ap.parse_args()
    rows = load(args.trace)
    if args.until > 0:
        rows = [r for r in rows if r["t"] <= args.until] or rows
    n = max(2, args.frames)
    fig, axes = plt.subplots(2, n, figsize=(2.1 * n, 5.6), gridspec_kw={"height_ratios": [1.4, 1]})
    draw_strip(axes, rows, n, args.title)
    fig.tight_layout()
    fig.savefig(args.out, dpi=90)


if __name__ == "__main__":
    main()
