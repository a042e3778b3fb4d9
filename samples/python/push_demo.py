#!/usr/bin/env python3
"""Push a standing character and show what it does.

Runs headless (matplotlib's Agg backend) and writes into an output directory (default out/):

  push_demo.gif            animated side and top views: body capsules, COM path, foot target
  push_demo_filmstrip.png  the same at a few moments, side over top
  push_demo.bvh            the simulated motion recorded as BVH (opens in Blender)
  push_demo_timeline.csv   per frame: time, phase, step phase, stepping leg, steps, tilt, COM, foot target

    python3 samples/python/push_demo.py [OUT_DIR] [--impulse 60] [--body belly] [--seconds 3]

The default push, 60 N*s from behind at the belly, makes the character take balance-recovery
steps (two, on the default body) and hand back to its animation; 200 N*s makes it fall.

The library is found as react_c's loader says (REACT_C_LIBRARY, or a build tree of the repo).
"""
from __future__ import annotations

import argparse
import csv
import math
import os
import sys
from pathlib import Path

HERE = Path(__file__).resolve().parent
try:
    import react_c as rc
except ImportError:  # run from a source tree without pip install
    sys.path.insert(0, str(HERE.parent.parent / "bindings" / "python"))
    import react_c as rc

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402
import numpy as np  # noqa: E402
from matplotlib.animation import FuncAnimation, PillowWriter  # noqa: E402

DT = 1.0 / 60.0
LEFT_BODIES = {rc.BODY_L_UPPER_ARM, rc.BODY_L_FOREARM, rc.BODY_L_THIGH, rc.BODY_L_SHIN, rc.BODY_L_FOOT}
RIGHT_BODIES = {rc.BODY_R_UPPER_ARM, rc.BODY_R_FOREARM, rc.BODY_R_THIGH, rc.BODY_R_SHIN, rc.BODY_R_FOOT}
PHASE_COLOURS = {rc.PHASE_KINEMATIC: "tab:green", rc.PHASE_REACTING: "tab:orange",
                 rc.PHASE_BLENDING: "tab:blue", rc.PHASE_FALLEN: "tab:red"}


def quat_rotate(q: np.ndarray, v: np.ndarray) -> np.ndarray:
    """Rotates v (..., 3) by unit quaternions q (..., 4) in (x, y, z, w) order."""
    u, w = q[..., :3], q[..., 3:4]
    t = 2.0 * np.cross(u, v)
    return v + w * t + np.cross(u, t)


def simulate(impulse: float, body: str, seconds: float, push_at: float):
    """Runs the scenario; returns per-frame records, body half extents and the recorded motion."""
    skeleton = rc.Motion.from_text(rc.humanoid_skeleton_bvh())
    recording = rc.Motion.recording(skeleton, DT)
    frames = []
    with rc.World() as world:
        ch = world.add_character()
        half = np.asarray(ch.body_sizes(), dtype=np.float64)
        body_index = rc.body_from_name(body)
        duration = 0.1
        pushed = False
        events = []
        for frame in range(int(round(seconds / DT))):
            t = frame * DT
            if not pushed and t >= push_at:
                # from behind: the character faces +Z, so a push along +Z sends it forward
                ch.apply_force(body_index, (0.0, 0.0, impulse / duration), duration)
                pushed = True
            world.step(DT)
            s = ch.get_state()
            bt = ch.body_transforms()
            frames.append({
                "time": world.time,
                "positions": np.array(bt.positions, dtype=np.float64),
                "rotations": np.array(bt.rotations, dtype=np.float64),
                "phase": s.phase,
                "step_phase": s.step_phase,
                "stepping_leg": s.stepping_leg,
                "step_count": s.step_count,
                "tilt": s.tilt,
                "com": np.array(s.com, dtype=np.float64),
                "foot_target": np.array(s.foot_target, dtype=np.float64),
            })
            recording.append_pose(ch.get_pose())
            events += [(e.time, rc.event_name(e.type), e.value) for e in ch.poll_events()]
    skeleton.close()
    return frames, half, recording, events


def capsule_segments(frame, half):
    """Each body as a segment along its longest box axis, and a thickness (m)."""
    segs = []
    for b in range(rc.BODY_COUNT):
        # the feet lie along their own z (forward); every other body stands along its y
        axis = 2 if b in (rc.BODY_L_FOOT, rc.BODY_R_FOOT) else 1
        local = np.zeros(3)
        local[axis] = half[b][axis] - min(half[b][(axis + 1) % 3], half[b][(axis + 2) % 3]) * 0.5
        d = quat_rotate(frame["rotations"][b], local)
        c = frame["positions"][b]
        thick = 2.0 * np.delete(half[b], axis).mean()
        segs.append((c - d, c + d, thick))
    return segs


def colour(b):
    return "tab:blue" if b in LEFT_BODIES else "tab:red" if b in RIGHT_BODIES else "0.35"


class Views:
    """A side view (forward Z across, Y up) and a top view (Z across, X up)."""

    def __init__(self, axes_side, axes_top, frames, half):
        self.side, self.top = axes_side, axes_top
        self.frames, self.half = frames, half
        com = np.array([f["com"] for f in frames])
        pos = np.concatenate([f["positions"] for f in frames])
        z_lo, z_hi = pos[:, 2].min() - 0.3, pos[:, 2].max() + 0.3
        if z_hi - z_lo < 1.6:  # room to see a step on either side
            mid = 0.5 * (z_lo + z_hi)
            z_lo, z_hi = mid - 0.8, mid + 0.8
        x_span = max(0.8, np.abs(pos[:, 0]).max() + 0.3)
        self.com = com
        for ax in (self.side, self.top):
            ax.set_aspect("equal")
            ax.set_xlim(z_lo, z_hi)
            ax.grid(True, lw=0.3, alpha=0.5)
        self.side.set_ylim(-0.05, 2.0)
        self.side.set_ylabel("height y (m)")
        self.top.set_ylim(-x_span, x_span)
        self.top.set_ylabel("left x (m)")
        self.top.set_xlabel("forward z (m)")
        self.side.axhline(0.0, color="0.2", lw=1)

    def draw(self, i, title=True):
        f = self.frames[i]
        artists = []
        for ax in (self.side, self.top):
            for a in list(ax.lines[1:] if ax is self.side else ax.lines) + list(ax.collections) + list(ax.texts):
                a.remove()
        for b, (p0, p1, thick) in enumerate(capsule_segments(f, self.half)):
            lw = max(2.0, thick * 55.0)
            artists += self.side.plot([p0[2], p1[2]], [p0[1], p1[1]], color=colour(b), lw=lw, solid_capstyle="round", alpha=0.85)
            artists += self.top.plot([p0[2], p1[2]], [p0[0], p1[0]], color=colour(b), lw=lw, solid_capstyle="round", alpha=0.6)
        path = self.com[: i + 1]
        artists += self.side.plot(path[:, 2], path[:, 1], color="k", lw=1, ls="--")
        artists += self.top.plot(path[:, 2], path[:, 0], color="k", lw=1, ls="--")
        artists += self.top.plot([f["com"][2]], [f["com"][0]], "ko", ms=4)
        if f["step_phase"] != rc.STEP_NONE:
            ft = f["foot_target"]
            artists += self.side.plot([ft[2]], [ft[1]], marker="X", color="tab:purple", ms=10)
            artists += self.top.plot([ft[2]], [ft[0]], marker="X", color="tab:purple", ms=10)
        if title:
            leg = {rc.LEFT: " left", rc.RIGHT: " right"}.get(f["stepping_leg"], "")
            step = "" if f["step_phase"] == rc.STEP_NONE else f", {rc.step_name(f['step_phase']).lower()}{leg}"
            text = f"t = {f['time']:.2f} s  {rc.phase_name(f['phase'])}{step}  steps {f['step_count']}  tilt {math.degrees(f['tilt']):.0f}°"
            artists.append(self.side.text(0.02, 0.96, text, transform=self.side.transAxes, va="top", fontsize=9,
                                          color=PHASE_COLOURS.get(f["phase"], "k")))
        return artists


def save_gif(frames, half, path: Path, fps: int):
    fig, (a1, a2) = plt.subplots(2, 1, figsize=(6.4, 6.4), gridspec_kw={"height_ratios": [2.2, 1]})
    fig.suptitle("react_c push demo: side (top panel) and top view; --- COM path, X foot target", fontsize=9)
    views = Views(a1, a2, frames, half)
    every = max(1, int(round(1.0 / (DT * fps))))
    indices = list(range(0, len(frames), every))
    anim = FuncAnimation(fig, lambda k: views.draw(indices[k]), frames=len(indices), blit=False)
    anim.save(str(path), writer=PillowWriter(fps=fps))
    plt.close(fig)


def save_filmstrip(frames, half, path: Path, count: int, push_at: float):
    start = next((i for i, f in enumerate(frames) if f["time"] >= push_at), 0)
    picks = np.linspace(start, len(frames) - 1, count).round().astype(int)
    fig, axes = plt.subplots(2, count, figsize=(2.6 * count, 5.2), gridspec_kw={"height_ratios": [2.2, 1]})
    for k, i in enumerate(picks):
        views = Views(axes[0][k], axes[1][k], frames, half)
        views.draw(i, title=False)
        f = frames[i]
        axes[0][k].set_title(f"{f['time']:.2f} s\n{rc.phase_name(f['phase'])}", fontsize=9,
                             color=PHASE_COLOURS.get(f["phase"], "k"))
        if k:
            axes[0][k].set_ylabel("")
            axes[1][k].set_ylabel("")
    fig.tight_layout()
    fig.savefig(str(path), dpi=110)
    plt.close(fig)


def save_timeline(frames, path: Path):
    with open(path, "w", newline="") as fh:
        w = csv.writer(fh)
        w.writerow(["time", "phase", "step_phase", "stepping_leg", "step_count", "tilt_deg",
                    "com_x", "com_y", "com_z", "foot_target_x", "foot_target_y", "foot_target_z"])
        for f in frames:
            w.writerow([f"{f['time']:.4f}", rc.phase_name(f["phase"]), rc.step_name(f["step_phase"]), f["stepping_leg"],
                        f["step_count"], f"{math.degrees(f['tilt']):.2f}", *(f"{v:.4f}" for v in f["com"]),
                        *(f"{v:.4f}" for v in f["foot_target"])])


def main(argv=None) -> int:
    ap = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    ap.add_argument("out", nargs="?", default="out", help="output directory (default: out/)")
    ap.add_argument("--impulse", type=float, default=60.0, help="push impulse in N*s over 0.1 s (default 60: steps)")
    ap.add_argument("--body", default="belly", help="body name or alias to push (default: belly)")
    ap.add_argument("--seconds", type=float, default=3.0, help="simulated time (default 3)")
    ap.add_argument("--push-at", type=float, default=0.3, help="when the push starts (s, default 0.3)")
    ap.add_argument("--gif-fps", type=int, default=20, help="frames per second of the GIF (default 20)")
    ap.add_argument("--strip", type=int, default=8, help="frames in the filmstrip (default 8)")
    args = ap.parse_args(argv)

    out = Path(args.out)
    out.mkdir(parents=True, exist_ok=True)
    print(f"react_c {rc.version_string()} from {rc.library_path}")
    frames, half, recording, events = simulate(args.impulse, args.body, args.seconds, args.push_at)
    last = frames[-1]
    print(f"push {args.impulse:g} N*s on {args.body}: ended {rc.phase_name(last['phase'])} after "
          f"{last['step_count']} step(s); COM moved {last['com'][2] - frames[0]['com'][2]:+.2f} m forward")
    for t, name, value in events:
        print(f"  {t:6.3f} s  {name}" + (f" ({'left' if value == 0 else 'right'})" if name in ("LIFT", "PLANT") else ""))

    outputs = [out / "push_demo.bvh", out / "push_demo_timeline.csv", out / "push_demo_filmstrip.png", out / "push_demo.gif"]
    recording.save(outputs[0])
    recording.close()
    save_timeline(frames, outputs[1])
    save_filmstrip(frames, half, outputs[2], args.strip, args.push_at)
    save_gif(frames, half, outputs[3], args.gif_fps)
    for p in outputs:
        print(f"wrote {p} ({os.path.getsize(p)} bytes)")
    return 0


if __name__ == "__main__":
    sys.exit(main())
