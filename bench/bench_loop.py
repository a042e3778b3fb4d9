#!/usr/bin/env python3
"""The engine loop through the Python binding: the same work as bench/bench_loop.c (read its
comment), through the react_c package's Pythonic layer.

    python3 bench/bench_loop.py [--characters N] [--frames F]      (defaults 100 and 600)

per_call: Character.set_target_pose for each character, World.step(1/60), Character.get_pose (into
a Pose kept per character) for each; batched: the poses in a PoseBatch (one C array, numpy views:
the roots moved by one numpy operation), CharacterGroup.set_target_poses, World.step,
CharacterGroup.get_poses into a kept batch. Imports react_c from bindings/python unless REACT_C_TEST_INSTALLED=1; the
library is found as the package finds it (REACT_C_LIBRARY, or the repository's build/).
Prints the same line format as the C one (us_calls: the set/get part alone), binding "python"."""
import argparse
import os
import sys
import time
from pathlib import Path

REPO = Path(__file__).resolve().parent.parent
if os.environ.get("REACT_C_TEST_INSTALLED", "") in ("", "0"):
    sys.path.insert(0, str(REPO / "bindings" / "python"))

import numpy as np  # noqa: E402
import react_c as rc  # noqa: E402

WARMUP = 60


def run(batched: bool, n: int, frames: int) -> None:
    with rc.World() as w:
        cs, targets, outs, base_z = [], [], [], []
        bind = rc.Pose.bind(1.75)
        for i in range(n):
            x, z = 4.0 * (i % 10), 4.0 * (i // 10)
            cs.append(w.add_character(position=(x, 0.0, z)))
            p = bind.copy()
            p.raw.root_position[0] = p.raw.root_position[0] + x
            base_z.append(float(p.raw.root_position[2]) + z)
            targets.append(p)
            outs.append(rc.Pose())
        # batched: the poses in one C array (numpy views), the ids built once
        group = rc.CharacterGroup(cs)
        batch, out = rc.PoseBatch(n), rc.PoseBatch(n)
        for i in range(n):
            batch.raw[i] = targets[i].raw
        zs = np.array(base_z, dtype=np.float32)
        checksum = 0.0
        w0 = c0 = calls = 0.0
        clock = time.perf_counter
        for f in range(WARMUP + frames):
            if f == WARMUP:
                w0, c0, checksum, calls = clock(), time.process_time(), 0.0, 0.0
            dz = 0.01 * (f % 100)
            t0 = clock()
            if batched:
                batch.root_positions[:, 2] = zs + dz
                group.set_target_poses(batch)
                t1 = clock()
                w.step(1.0 / 60.0)
                t2 = clock()
                checksum += float(group.get_poses(out).root_positions[:, 2].astype(np.float64).sum())
            else:
                for i in range(n):
                    targets[i].raw.root_position[2] = base_z[i] + dz
                    cs[i].set_target_pose(targets[i])
                t1 = clock()
                w.step(1.0 / 60.0)
                t2 = clock()
                for i in range(n):
                    checksum += float(cs[i].get_pose(outs[i]).raw.root_position[2])
            calls += (t1 - t0) + (clock() - t2)
        wall, cpu = clock() - w0, time.process_time() - c0
        print("python %s %d %d %.1f %.1f %.1f %.6f" % ("batched" if batched else "per_call", n, frames, wall * 1e6 / frames,
                                                        cpu * 1e6 / frames, calls * 1e6 / frames, checksum), flush=True)


def main() -> int:
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--characters", type=int, default=100)
    ap.add_argument("--frames", type=int, default=600)
    a = ap.parse_args()  # bad arguments: usage, exit 2
    if not 1 <= a.characters <= rc.MAX_CHARACTERS or not 1 <= a.frames <= 1000000:
        ap.print_usage(sys.stderr)
        print("bench_loop.py: --characters in [1, 4096], --frames in [1, 1000000]", file=sys.stderr)
        return 2
    print("# bench_loop (python %s): react_c %s from %s; library %s"
          % (sys.version.split()[0], rc.version_string(), Path(rc.__file__).parent, rc.library_path))
    run(False, a.characters, a.frames)
    run(True, a.characters, a.frames)
    return 0


if __name__ == "__main__":
    sys.exit(main())
