#!/usr/bin/env python3
"""Draws the push matrix of an rc_eval report: for stand, per body part and foot placement, a
direction x impulse grid (green: recovered, shade: steps; red: fell; grey: still reacting),
plus the longest step against the impulse per direction (belly, paper placement).

    plot_eval.py report.json out.png
"""
import json
import sys

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402
from matplotlib.colors import to_rgb  # noqa: E402

IMPULSES = [10, 20, 30, 40, 60, 80, 100, 150, 200]
DIRS = [0, 45, 90, 135, 180, 225, 270, 315]
PARTS = ["pelvis", "belly", "chest", "head", "right_shoulder", "left_shoulder"]


def cell_colour(c):
    if c is None:
        return (1, 1, 1)
    if c["fell"]:
        return to_rgb("#d62728")
    if not c["recovered"]:
        return to_rgb("#999999")
    g = to_rgb("#2ca02c")
    k = min(c["steps"], 9) / 9.0
    return tuple(1 - (1 - x) * (0.35 + 0.65 * k) for x in g)


def main():
    rep = json.load(open(sys.argv[1]))
    cases = [c for c in rep["cases"] if c["motion"] == "stand" and not c["name"] and c.get("family", "matrix") == "matrix"]
    index = {(c["placement"], c["part"], int(c["dir_deg"]), float(c["impulse_ns"])): c for c in cases}
    placements = [p for p in ("paper", "capture_point") if any(c["placement"] == p for c in cases)]
    fig, axes = plt.subplots(len(placements) + 1, len(PARTS), figsize=(3.0 * len(PARTS), 3.0 * (len(placements) + 1)))
    if len(placements) == 1:
        axes = [axes[0], axes[1]]
    for r, pl in enumerate(placements):
        for k, part in enumerate(PARTS):
            ax = axes[r][k]
            grid = [[cell_colour(index.get((pl, part, d, float(i)))) for i in IMPULSES] for d in DIRS]
            ax.imshow(grid, aspect="auto")
            for y, d in enumerate(DIRS):
                for x, i in enumerate(IMPULSES):
                    c = index.get((pl, part, d, float(i)))
                    if c:
                        ax.text(x, y, ("F" if c["fell"] else str(c["steps"])), ha="center", va="center", fontsize=6)
            ax.set_xticks(range(len(IMPULSES)))
            ax.set_xticklabels([str(i) for i in IMPULSES], fontsize=6)
            ax.set_yticks(range(len(DIRS)))
            ax.set_yticklabels([str(d) for d in DIRS], fontsize=6)
            ax.set_title("%s (%s)" % (part, pl), fontsize=8)
            if k == 0:
                ax.set_ylabel("direction (deg)", fontsize=7)
            ax.set_xlabel("impulse (N*s)", fontsize=7)
    for k, pl in enumerate(placements + [None]):
        ax = axes[-1][k] if pl else None
        if ax is None:
            break
        for d in DIRS:
            xs, ys = [], []
            for i in IMPULSES:
                c = index.get((pl, "belly", d, float(i)))
                if c and c["recovered"]:
                    xs.append(i)
                    ys.append(max(c["step_lengths_m"]) if c["step_lengths_m"] else 0.0)
            ax.plot(xs, ys, marker="o", ms=3, label="%d" % d)
        ax.set_title("belly (%s): longest step, recovered" % pl, fontsize=8)
        ax.set_xlabel("impulse (N*s)", fontsize=7)
        ax.set_ylabel("m", fontsize=7)
        ax.legend(fontsize=5, ncol=2, title="dir", title_fontsize=6)
    for ax in axes[-1][len(placements):]:
        ax.axis("off")
    fig.suptitle("react_c push matrix, standing: digit = steps, F = fell (green = recovered)", fontsize=10)
    fig.tight_layout()
    fig.savefig(sys.argv[2], dpi=80)


if __name__ == "__main__":
    main()
