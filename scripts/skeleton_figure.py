#!/usr/bin/env python3
"""Draws the built-in humanoid's 14 bodies and 13 joints from the library itself:

  python3 scripts/skeleton_figure.py [--out docs/figures/skeleton.png] [--height 1.75]

Everything drawn is asked from the library through the Python binding:

- the bodies' bind-pose transforms and collision shapes (rc_character_get_body_transforms,
  rc_character_get_body_sizes: boxes are half extents; the arms and legs are capsules of
  {radius, half length, radius} along their y axis);
- each joint's name, degrees of freedom and limits (rc_joint_name, rc_joint_dof,
  rc_joint_limits);
- each joint's pivot: the joint is turned in a kinematic target pose and the axis its child
  body turns about is solved from the child's transform (rc_character_set_target_pose, then the
  body transforms), so the pivot is the library's, not a copy of its geometry.

The joint axes are the README's conventions (waist, back, knees +X; elbows -X; neck +X then
+Y; shoulders, hips, ankles +X then -Z on the left, +Z on the right). The script checks them
against the library before drawing (check_axes): the simulated pose's joint rotations
(exactly representable by each joint's DOF) must decompose onto these axes with no residue,
and a joint driven past its nearer limit must stop inside its limits as read on the assumed
axis (a reversed axis would go past them); a wrong axis or sign stops the script.

Front view (the character faces the viewer, its left on the right of the picture) and side
view (seen from its right, forward to the right); red arrows: first axis, blue: second axis
(a dot: the axis points at the viewer; a cross: away); a table of joints with their limits.
"""
from __future__ import annotations

import argparse
import math
import sys
from pathlib import Path

HERE = Path(__file__).resolve().parent
REPO = HERE.parent
sys.path.insert(0, str(REPO / "bindings" / "python"))

import matplotlib  # noqa: E402

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402
import numpy as np  # noqa: E402
from matplotlib.patches import Circle, Polygon  # noqa: E402

import react_c as rc  # noqa: E402

X, NX, Y, Z, NZ = (1, 0, 0), (-1, 0, 0), (0, 1, 0), (0, 0, 1), (0, 0, -1)
# The README's joint axes, in the bind pose (first axis, second axis or None).
AXES = {
    "waist": (X, None), "back": (X, None), "neck": (X, Y),
    "left_shoulder": (X, NZ), "left_elbow": (NX, None), "right_shoulder": (X, Z), "right_elbow": (NX, None),
    "left_hip": (X, NZ), "left_knee": (X, None), "left_ankle": (X, NZ),
    "right_hip": (X, Z), "right_knee": (X, None), "right_ankle": (X, Z),
}
CAPSULES = {rc.BODY_L_UPPER_ARM, rc.BODY_L_FOREARM, rc.BODY_R_UPPER_ARM, rc.BODY_R_FOREARM,
            rc.BODY_L_THIGH, rc.BODY_L_SHIN, rc.BODY_R_THIGH, rc.BODY_R_SHIN}


# ---------------------------------------------------------------------------------------------
# quaternions (x, y, z, w)
# ---------------------------------------------------------------------------------------------


def qmul(a, b):
    ax, ay, az, aw = a
    bx, by, bz, bw = b
    return np.array([aw * bx + ax * bw + ay * bz - az * by, aw * by - ax * bz + ay * bw + az * bx,
                     aw * bz + ax * by - ay * bx + az * bw, aw * bw - ax * bx - ay * by - az * bz])


def qaxis(axis, angle):
    a = np.asarray(axis, dtype=float)
    return np.concatenate([a * math.sin(angle / 2), [math.cos(angle / 2)]])


def qmat(q):
    x, y, z, w = q / np.linalg.norm(q)
    return np.array([[1 - 2 * (y * y + z * z), 2 * (x * y - z * w), 2 * (x * z + y * w)],
                     [2 * (x * y + z * w), 1 - 2 * (x * x + z * z), 2 * (y * z - x * w)],
                     [2 * (x * z - y * w), 2 * (y * z + x * w), 1 - 2 * (x * x + y * y)]])


def twist_angle(q, axis):
    a = np.asarray(axis, dtype=float)
    return 2 * math.atan2(float(np.dot(q[:3], a)), float(q[3]))


def decompose(q, a1, a2):
    """q = R(a1, t1) R(a2, t2) (the library's convention); returns t1, t2 and the residue (rad)."""
    q = q / np.linalg.norm(q)
    if a2 is None:
        t1, t2 = twist_angle(q, a1), 0.0
        back = qaxis(a1, t1)
    else:
        a3 = np.cross(a1, a2)
        w = qmat(q) @ np.asarray(a2, dtype=float)
        t1 = math.atan2(float(np.dot(w, a3)), float(np.dot(w, a2)))
        rest = qmul(qaxis(a1, -t1), q)
        t2 = twist_angle(rest, a2)
        back = qmul(qaxis(a1, t1), qaxis(a2, t2))
    residue = 2 * math.acos(min(1.0, abs(float(np.dot(back, q)))))
    return t1, t2, residue


def wrap(a):
    return (a + math.pi) % (2 * math.pi) - math.pi


# ---------------------------------------------------------------------------------------------
# asking the library
# ---------------------------------------------------------------------------------------------


def bind_bodies(height):
    with rc.World() as w:
        ch = w.add_character(height=height)
        t = ch.body_transforms()
        return np.array(t.positions, dtype=float), np.array(t.rotations, dtype=float), np.array(ch.body_sizes(), dtype=float)


def joint_pivots(height, positions):
    """Per joint, the point its child body turns about (on the first axis, nearest the child)."""
    pivots = []
    with rc.World() as w:
        ch = w.add_character(height=height)
        bind = ch.pose
        for j in range(rc.JOINT_COUNT):
            child = j + 1
            axis = np.asarray(AXES[rc.joint_name(j)][0], dtype=float)
            angle = 0.4
            pose = bind.copy()
            pose.joint_rotations[j] = qaxis(axis, angle)
            ch.set_target_pose(pose)
            t = ch.body_transforms()
            p0, p1 = positions[child], np.array(t.positions[child], dtype=float)
            r = qmat(qaxis(axis, angle))  # the bind pose's frames are the world's (heading 0)
            # p1 = x + R (p0 - x) for every x on the axis: (I - R) x = p1 - R p0
            x, *_ = np.linalg.lstsq(np.eye(3) - r, p1 - r @ p0, rcond=None)
            residual = np.linalg.norm((np.eye(3) - r) @ x - (p1 - r @ p0))
            if residual > 1e-4:
                raise SystemExit(f"skeleton_figure: {rc.joint_name(j)}: the child does not turn about {axis} ({residual:.2g} m)")
            pivots.append(x + axis * np.dot(p0 - x, axis))  # the axis point nearest the child's centre
        ch.set_target_pose(bind)
    return np.array(pivots)


def check_axes(height):
    """Checks AXES against the library; returns how many joint rotations were looked at.

    1. Lines: after pushes, every simulated joint rotation decomposes onto the joint's axes with
       no residue (a wrong axis direction leaves one).
    2. Signs: in a world without gravity or ground, each joint is driven toward an angle past
       its nearer limit; read back on the assumed axis it must stay inside the limits (with the
       axis reversed, it would go past them toward the other limit instead).
    """
    looked, problems = check_axis_lines(height)
    more_looked, more_problems = check_axis_signs(height)
    problems += more_problems
    if problems:
        raise SystemExit("skeleton_figure: the joint axes do not match the library:\n  " + "\n  ".join(problems))
    return looked + more_looked


def check_axis_lines(height):
    """(rotations looked at, problems): 1. of check_axes."""
    problems = []
    looked = 0
    worst = {}
    with rc.World() as w:
        for body, force in ((rc.BODY_CHEST, (0, 0, 1200.0)), (rc.BODY_ABDOMEN, (2000.0, 0, 0)),
                            (rc.BODY_HEAD, (-300.0, 0, 700.0))):
            ch = w.add_character(height=height)
            ch.apply_force(body, force, duration=0.1)
            for _ in range(90):
                w.step(1 / 60)
                if ch.phase == rc.Phase.KINEMATIC:
                    continue
                pose = ch.pose
                for j in range(rc.JOINT_COUNT):
                    a1, a2 = AXES[rc.joint_name(j)]
                    worst[j] = max(worst.get(j, 0.0), decompose(np.array(pose.joint_rotations[j], dtype=float), a1, a2)[2])
                    looked += 1
            ch.close()
    for j, res in worst.items():
        if res > 2e-3:
            problems.append(f"{rc.joint_name(j)}: rotations off its axes by {math.degrees(res):.2f} deg")
    return looked, problems


def check_axis_signs(height):
    """(joint angles looked at, problems): 2. of check_axes."""
    problems = []
    looked = 0
    trials = []
    with rc.World(gravity=(0, 0, 0), ground_enabled=0) as w:
        for j in range(rc.JOINT_COUNT):
            name = rc.joint_name(j)
            if rc.joint_dof(j) != (1 if AXES[name][1] is None else 2):
                problems.append(f"{name}: {rc.joint_dof(j)} DOF in the library")
                continue
            lim = rc.joint_limits(j)
            for k in range(rc.joint_dof(j)):
                lo, hi = lim[2 * k], lim[2 * k + 1]
                if abs(abs(lo) - abs(hi)) < math.radians(2):
                    continue  # symmetric limits: the sign is a naming convention only
                beyond = lo - math.radians(20) if abs(lo) < abs(hi) else hi + math.radians(20)
                ch = w.add_character(height=height, position=(4.0 * len(trials), 0, 0))
                pose = ch.pose
                pose.joint_rotations[j] = qaxis(AXES[name][k], beyond)
                ch.set_target_pose(pose)
                ch.activate(False)
                trials.append((ch, j, k, lo, hi, beyond))
        for _ in range(60):
            w.step(1 / 60)
        for ch, j, k, lo, hi, beyond in trials:
            a1, a2 = AXES[rc.joint_name(j)]
            angle = decompose(np.array(ch.pose.joint_rotations[j], dtype=float), a1, a2)[k]
            looked += 1
            if not lo - math.radians(1.5) <= angle <= hi + math.radians(1.5):
                problems.append(f"{rc.joint_name(j)}: driven toward {math.degrees(beyond):.0f} deg on axis {k + 1}, it "
                                f"reads {math.degrees(angle):.1f} deg, outside [{math.degrees(lo):.0f}, {math.degrees(hi):.0f}]: "
                                "is the axis reversed?")
    if len(trials) < 10:
        problems.append(f"only {len(trials)} joint axes have asymmetric limits to check signs with")
    return looked, problems


# ---------------------------------------------------------------------------------------------
# drawing
# ---------------------------------------------------------------------------------------------

VIEWS = {  # screen right, screen up, towards the viewer
    "front": (np.array([1.0, 0, 0]), np.array([0, 1.0, 0]), np.array([0, 0, 1.0])),
    "side": (np.array([0, 0, 1.0]), np.array([0, 1.0, 0]), np.array([-1.0, 0, 0])),
}


def colour(b):
    name = rc.body_name(b)
    return "tab:blue" if name.startswith("left") else "tab:red" if name.startswith("right") else "0.45"


def cross2(a, b):
    return float(a[0] * b[1] - a[1] * b[0])


def shape_outline(b, pos, rot, half, right, up):
    """The body's outline projected onto the view plane (a polygon)."""
    r = qmat(rot)
    if b in CAPSULES:
        radius, hl = half[0], half[1]
        ends = [pos + r @ np.array([0, s * (hl - radius), 0]) for s in (-1, 1)]
        e = [np.array([np.dot(p, right), np.dot(p, up)]) for p in ends]
        d = e[1] - e[0]
        n = np.array([-d[1], d[0]]) / (np.linalg.norm(d) + 1e-12)
        base = math.atan2(n[1], n[0])
        pts = [e[1] + radius * np.array([math.cos(base - k * math.pi / 12), math.sin(base - k * math.pi / 12)]) for k in range(13)]
        pts += [e[0] + radius * np.array([math.cos(base + math.pi - k * math.pi / 12), math.sin(base + math.pi - k * math.pi / 12)]) for k in range(13)]
        return np.array(pts)
    corners = [pos + r @ (half * np.array([sx, sy, sz])) for sx in (-1, 1) for sy in (-1, 1) for sz in (-1, 1)]
    pts = np.array([[np.dot(c, right), np.dot(c, up)] for c in corners])
    # convex hull (monotone chain)
    pts = pts[np.lexsort((pts[:, 1], pts[:, 0]))]

    def half_hull(points):
        out = []
        for p in points:
            while len(out) >= 2 and cross2(out[-1] - out[-2], p - out[-2]) <= 1e-12:
                out.pop()
            out.append(p)
        return out

    lower, upper = half_hull(pts), half_hull(pts[::-1])
    return np.array(lower[:-1] + upper[:-1])


def draw_axis(ax, origin2, axis, right, up, toward, colour_, scale):
    a = np.asarray(axis, dtype=float)
    d = np.array([np.dot(a, right), np.dot(a, up)])
    if np.linalg.norm(d) > 0.5:
        ax.annotate("", xy=origin2 + scale * d, xytext=origin2,
                    arrowprops=dict(arrowstyle="-|>", color=colour_, lw=1.6, shrinkA=0, shrinkB=0), zorder=6)
    else:  # along the line of sight
        ax.add_patch(Circle(origin2, 0.018, fill=False, ec=colour_, lw=1.4, zorder=6))
        if np.dot(a, toward) > 0:
            ax.plot(*origin2, marker="o", ms=2.5, color=colour_, zorder=7)
        else:
            ax.plot(*origin2, marker="x", ms=5, mew=1.4, color=colour_, zorder=7)


def draw(out, height, positions, rotations, sizes, pivots, checked):
    fig = plt.figure(figsize=(17, 8.6))
    gs = fig.add_gridspec(1, 3, width_ratios=[1.5, 0.85, 1.75], wspace=0.12)
    for k, (view, (right, up, toward)) in enumerate(VIEWS.items()):
        ax = fig.add_subplot(gs[0, k])
        for b in range(rc.BODY_COUNT):
            poly = shape_outline(b, positions[b], rotations[b], sizes[b], right, up)
            ax.add_patch(Polygon(poly, closed=True, fc=colour(b), ec="k", lw=0.7, alpha=0.35, zorder=2))
        for j in range(rc.JOINT_COUNT):
            o = np.array([np.dot(pivots[j], right), np.dot(pivots[j], up)])
            ax.plot(*o, "ko", ms=3.5, zorder=5)
            a1, a2 = AXES[rc.joint_name(j)]
            draw_axis(ax, o, a1, right, up, toward, "tab:red", 0.09)
            if a2 is not None:
                draw_axis(ax, o, a2, right, up, toward, "tab:blue", 0.07)
        if view == "front":
            for b in range(rc.BODY_COUNT):
                c = np.array([np.dot(positions[b], right), np.dot(positions[b], up)])
                side = 1 if positions[b][0] > 0.01 else -1 if positions[b][0] < -0.01 else 0
                name = rc.body_name(b).replace("left_", "L ").replace("right_", "R ").replace("_", " ")
                if side:
                    ax.annotate(f"{b} {name}", xy=c, xytext=(c[0] + side * 0.2, c[1]), fontsize=7.5,
                                ha="left" if side > 0 else "right", va="center", color=colour(b),
                                arrowprops=dict(arrowstyle="-", color="0.6", lw=0.6))
                else:
                    ax.text(c[0] + 0.17, c[1] + 0.03, f"{b} {name}", fontsize=7.5, color="0.25")
            ax.set_title("front: the character faces you (its left, +X, on the right)", fontsize=9.5)
            ax.set_xlabel("x (m), the character's left")
            ax.set_xlim(-0.72, 0.72)
        else:
            ax.set_title("side: seen from its right (forward, +Z, to the right)", fontsize=9.5)
            ax.set_xlabel("z (m), forward")
            ax.set_xlim(-0.35, 0.45)
        ax.set_ylabel("y (m), up")
        ax.set_ylim(-0.05, height + 0.08)
        ax.axhline(0, color="0.3", lw=1)
        ax.set_aspect("equal")
        ax.grid(True, lw=0.3, alpha=0.5)
    # the table of joints
    tx = fig.add_subplot(gs[0, 2])
    tx.axis("off")
    rows = []
    for j in range(rc.JOINT_COUNT):
        name = rc.joint_name(j)
        a1, a2 = AXES[name]
        lim = [math.degrees(v) for v in rc.joint_limits(j)]
        fmt = lambda a: {X: "+X", NX: "-X", Y: "+Y", Z: "+Z", NZ: "-Z"}[a]  # noqa: E731
        parent, child = (rc.body_name(b).replace("left_", "l_").replace("right_", "r_") for b in (rc.body_parent(j + 1), j + 1))
        r = [str(j), name, f"{parent} -> {child}", str(rc.joint_dof(j)), fmt(a1), f"{lim[0]:.0f} .. {lim[1]:.0f}"]
        r += [fmt(a2), f"{lim[2]:.0f} .. {lim[3]:.0f}"] if a2 is not None else ["", ""]
        rows.append(r)
    table = tx.table(cellText=rows, colLabels=["#", "joint", "parent -> child", "DOF", "axis 1", "limits 1 (°)",
                                               "axis 2", "limits 2 (°)"],
                     cellLoc="left", colLoc="left", bbox=[0.0, 0.36, 1.0, 0.64],
                     colWidths=[0.035, 0.17, 0.31, 0.05, 0.07, 0.125, 0.07, 0.125])
    table.auto_set_font_size(False)
    table.set_fontsize(8)
    note = (f"{rc.BODY_COUNT} bodies, {rc.JOINT_COUNT} joints; height {height:g} m (react_c {rc.version_string()}).\n"
            "Boxes: pelvis, abdomen, chest, head, feet. Capsules along y: arms, legs\n"
            "(rc_character_get_body_sizes: radius, half length, radius).\n"
            "Joint rotation = R(axis 1, angle 1) * R(axis 2, angle 2), child relative to parent;\n"
            "knee and elbow flexion positive, hip flexion negative (thigh forward),\n"
            "a positive second angle is adduction. Red: axis 1; blue: axis 2;\n"
            "a dot points at you, a cross away. Pivots and shapes from the library;\n"
            f"axes and signs checked on {checked} simulated joint rotations.")
    tx.text(0.0, 0.32, note, fontsize=8.6, va="top", family="monospace", transform=tx.transAxes)
    fig.suptitle("The built-in humanoid: 14 bodies, 13 joints and their axes (bind pose)", fontsize=12)
    out.parent.mkdir(parents=True, exist_ok=True)
    fig.savefig(str(out), dpi=100, bbox_inches="tight")
    plt.close(fig)


def main(argv=None) -> int:
    ap = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    ap.add_argument("--out", type=Path, default=REPO / "docs" / "figures" / "skeleton.png")
    ap.add_argument("--height", type=float, default=None, help="character height (m; default: the library's)")
    args = ap.parse_args(argv)
    height = args.height if args.height is not None else rc.default_character_def().height
    positions, rotations, sizes = bind_bodies(height)
    pivots = joint_pivots(height, positions)
    checked = check_axes(height)
    draw(args.out, height, positions, rotations, sizes, pivots, checked)
    print(f"skeleton_figure: wrote {args.out} ({checked} joint rotations checked against the axes)")
    return 0


if __name__ == "__main__":
    sys.exit(main())
