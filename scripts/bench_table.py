#!/usr/bin/env python3
"""Turns the benchmark results into tables.

    python3 scripts/bench_table.py [--crowd bench/results/crowd.txt] [--loop bench/results/loop.txt]
                                   [--write-readme README.md]
    python3 scripts/bench_table.py --loop-ratios RAW_LOOP_LINES

The first form prints markdown tables of bench_crowd's results (CPU per character per simulated
second by phase and crowd size, allocations per step, worker counts, memory per character) and of
the bindings loop (per-frame times and the ratio to C); with --write-readme it also replaces what
lies between the lines `<!-- bench:begin -->` and `<!-- bench:end -->` of that file with them
(both markers must be there, once each). The second form reads the raw lines of bench_loop,
bench_loop.py and BenchLoop.exe ("binding variant characters frames us_wall us_cpu checksum",
several rounds), and prints the plain-text [ratios] table scripts/bench.sh appends to loop.txt:
the faster round of each, divided by C's, and whether the binding's checksum equals C's (exit 1 if
one differs). Exit 2 on bad arguments, 1 on unreadable or malformed input.
"""
import argparse
import re
import sys
from pathlib import Path

BEGIN, END = "<!-- bench:begin -->", "<!-- bench:end -->"
PHASES = ["kinematic_still", "kinematic_moving", "reacting_standing", "reacting_stepping", "fallen"]
PHASE_LABEL = {
    "kinematic_still": "KINEMATIC, still",
    "kinematic_moving": "KINEMATIC, moving (target pose every frame)",
    "kinematic_clip": "KINEMATIC, playing a clip (35_01, every joint turning)",
    "reacting_standing": "REACTING, standing",
    "reacting_stepping": "REACTING, stepping (40 N·s push every second)",
    "fallen": "FALLEN (limp, lying)",
}


class Malformed(Exception):
    pass


def sections(text):
    """[name] sections of bench_crowd's output: name -> (column names, rows of fields)."""
    out, name, cols = {}, None, None
    for line in text.splitlines():
        m = re.match(r"^\[(\w+)\]", line)
        if m:
            name, cols = m.group(1), None
            out[name] = ([], [])
            continue
        if name is None or not line.strip() or line.startswith("#"):
            continue
        fields = line.split()
        if cols is None:
            cols = fields
            out[name] = (cols, [])
        else:
            out[name][1].append(fields)
    return out


def header_lines(text):
    return [l[2:] for l in text.splitlines() if l.startswith("# ") and ":" in l][:8]


def crowd_markdown(text):
    s = sections(text)
    for need in ("phases", "memory"):
        if need not in s or not s[need][1]:
            raise Malformed(f"no [{need}] table")
    md = []
    cols, rows = s["phases"]
    try:
        ci, ni, ai = cols.index("us_cpu/ch/s"), cols.index("chars"), cols.index("allocs/step")
    except ValueError as e:
        raise Malformed(f"[phases]: {e}")
    counts = sorted({int(r[ni]) for r in rows if len(r) > ai})
    cpu, allocs = {}, {}
    for r in rows:
        if len(r) > ai:
            cpu[(r[0], int(r[ni]))] = float(r[ci])
            allocs[(r[0], int(r[ni]))] = r[ai]
    md.append("CPU per character per simulated second (ms; 1000 would be a whole core for one character), by "
              "characters in one world, one worker:")
    md.append("")
    md.append("| phase | " + " | ".join(str(n) for n in counts) + " | heap allocations per step, per character (%d) |"
              % counts[-1])
    md.append("|---|" + "---|" * len(counts) + "---|")
    for ph in PHASES:
        if not any((ph, n) in cpu for n in counts):
            continue
        cells = ["%.1f" % (cpu[(ph, n)] / 1000.0) if (ph, n) in cpu else "-" for n in counts]
        a = allocs.get((ph, counts[-1]), "n/a")
        a = "%.2f" % (float(a) / counts[-1]) if re.match(r"^[0-9.]+$", a) else a
        md.append(f"| {PHASE_LABEL[ph]} | " + " | ".join(cells) + f" | {a} |")
    if "threads" in s and s["threads"][1]:
        cols, rows = s["threads"]
        md.append("")
        md.append("100 characters REACTING (stepping) with more workers:")
        md.append("")
        md.append("| workers | via | simulated s per wall s | speedup | poses vs 1 worker |")
        md.append("|---|---|---|---|---|")
        for r in rows:
            if len(r) >= 8:
                md.append(f"| {r[0]} | {r[1]} | {r[2]} | {r[3]} | {r[7]} |")
            else:
                md.append(f"| {r[0]} | {r[1]} | {' '.join(r[2:])} | | |")
    if "idle" in s and s["idle"][1]:
        cols, rows = s["idle"]
        md.append("")
        md.append("1000 KINEMATIC characters that nothing touches (idle: not simulated), 60 frames per second:")
        md.append("")
        md.append("| phase | % of one core | µs per character per frame |")
        md.append("|---|---|---|")
        for r in rows:
            if len(r) >= 4:
                md.append(f"| {PHASE_LABEL.get(r[0], r[0])} | {r[2]} | {r[3]} |")
    cols, rows = s["memory"]
    md.append("")
    md.append("Heap in use per character (bytes; the world's own apart), after creation and at most after the "
              "warm-up of a phase:")
    md.append("")
    md.append("| characters | " + " | ".join(r[0] for r in rows) + " |")
    md.append("|---|" + "---|" * len(rows) + "")
    num = re.compile(r"^[0-9.]+$")
    md.append("| created | " + " | ".join(r[2] for r in rows) + " |")
    md.append("| after stepping | " + " | ".join(
        "%.0f" % max(float(x) for x in r[3:]) if r[3:] and all(num.match(x) for x in r[3:]) else "n/a" for r in rows) + " |")
    return md


def read_loop_rows(text):
    rows = []
    for line in text.splitlines():
        if not line.strip() or line.startswith("#"):
            continue
        f = line.split()
        if len(f) != 8 or f[0] == "binding":
            continue
        try:
            rows.append((f[0], f[1], int(f[2]), int(f[3]), float(f[4]), float(f[5]), float(f[6]), float(f[7])))
        except ValueError:
            raise Malformed(f"bad loop line: {line!r}")
    if not rows:
        raise Malformed("no loop rows")
    return rows


def loop_best(rows):
    """(binding, variant) -> (best wall, best cpu, best calls, checksums, rounds)"""
    best = {}
    inf = float("inf")
    for b, v, n, fr, wall, cpu, calls, chk in rows:
        w0, c0, k0, ch, k = best.get((b, v), (inf, inf, inf, set(), 0))
        best[(b, v)] = (min(w0, wall), min(c0, cpu), min(k0, calls), ch | {chk}, k + 1)
    if not any(b == "c" for b, _ in best):
        raise Malformed("no C rows to divide by")
    return best


def loop_ratios(text):
    rows = read_loop_rows(text)
    best = loop_best(rows)
    n, frames = rows[0][2], rows[0][3]
    lines = [f"[ratios] {n} KINEMATIC characters, {frames} frames; the faster of each binding's rounds; "
             "ratio = binding / C, same variant",
             "%-8s %-9s %6s %14s %13s %15s %9s %8s %8s %-9s" % (
                 "binding", "variant", "rounds", "us/frame_wall", "us/frame_cpu", "us_calls/frame", "x_C_wall", "x_C_cpu",
                 "x_C_calls", "checksum")]
    ok = True
    order = {"c": 0, "python": 1, "csharp": 2}
    for (b, v), (w, c, calls, ch, k) in sorted(best.items(), key=lambda kv: (kv[0][1], order.get(kv[0][0], 9), kv[0][0])):
        cw, cc, ck, cch, _ = best.get(("c", v), (None, None, None, set(), 0))
        if cw is None:
            continue
        ref = next(iter(cch))
        same = all(abs(x - ref) <= 1e-9 * max(1.0, abs(ref)) for x in ch | cch)
        ok = ok and same
        lines.append("%-8s %-9s %6d %14.1f %13.1f %15.1f %9.2f %8.2f %8.1f %-9s" % (
            b, v, k, w, c, calls, w / cw, c / cc, calls / ck if ck > 0 else float("nan"), "same" if same else "DIFFERENT"))
    lines.append("# us_calls/frame: wall time of the set-target/get-pose calls alone (the step left out): the "
                 "bindings' own cost shows there")
    return lines, ok


def loop_markdown(text):
    best = loop_best(read_loop_rows(text))
    md = ["The engine loop (100 KINEMATIC characters; every 60 Hz frame a target pose set and the pose read for "
          "each, and the step): µs per frame (CPU, whole loop) and of the set/get calls alone (wall, the step "
          "left out), with the binding / C ratios:", "",
          "| binding | per-character calls: frame | ratio | calls alone | ratio | batched: frame | ratio | calls alone "
          "| ratio |", "|---|---|---|---|---|---|---|---|---|"]
    for b, label in (("c", "C"), ("python", "Python (ctypes)"), ("csharp", "C# (mono)")):
        cells = []
        for v in ("per_call", "batched"):
            if (b, v) in best and ("c", v) in best:
                mine, ref = best[(b, v)], best[("c", v)]
                cells += ["%.0f" % mine[1], "%.2f" % (mine[1] / ref[1]), "%.0f" % mine[2],
                          "%.1f" % (mine[2] / ref[2]) if ref[2] > 0 else "-"]
            else:
                cells += ["-"] * 4
        if any(c != "-" for c in cells):
            md.append(f"| {label} | " + " | ".join(cells) + " |")
    return md


def main():
    ap = argparse.ArgumentParser(description="bench results -> tables")
    ap.add_argument("--crowd", type=Path)
    ap.add_argument("--loop", type=Path)
    ap.add_argument("--write-readme", type=Path, metavar="README")
    ap.add_argument("--loop-ratios", type=Path, metavar="RAW")
    a = ap.parse_args()
    try:
        if a.loop_ratios:
            if a.crowd or a.loop or a.write_readme:
                ap.error("--loop-ratios goes alone")
            lines, ok = loop_ratios(a.loop_ratios.read_text())
            print("\n".join(lines))
            return 0 if ok else 1
        if not a.crowd and not a.loop:
            ap.error("give --crowd and/or --loop (or --loop-ratios)")
        md = []
        if a.crowd:
            text = a.crowd.read_text()
            hdr = {k.strip(): v.strip() for k, v in (l.split(":", 1) for l in header_lines(text))}
            md.append(f"`scripts/bench.sh` ({hdr.get('date', '?')}; {hdr.get('machine', '?')}; "
                      f"results in `bench/results/crowd.txt`, `loop.txt`)")
            md.append("")
            md += crowd_markdown(text)
        if a.loop:
            md.append("")
            md += loop_markdown(a.loop.read_text())
        block = "\n".join(md).strip() + "\n"
        print(block, end="")
        if a.write_readme:
            readme = a.write_readme.read_text()
            if readme.count(BEGIN) != 1 or readme.count(END) != 1 or readme.index(BEGIN) > readme.index(END):
                print(f"bench_table: {a.write_readme} needs one {BEGIN} line and one {END} line after it", file=sys.stderr)
                return 1
            head, rest = readme.split(BEGIN, 1)
            _, tail = rest.split(END, 1)
            a.write_readme.write_text(head + BEGIN + "\n" + block + END + tail)
            print(f"bench_table: wrote the table into {a.write_readme}", file=sys.stderr)
        return 0
    except (OSError, Malformed) as e:
        print(f"bench_table: {e}", file=sys.stderr)
        return 1


if __name__ == "__main__":
    sys.exit(main())
