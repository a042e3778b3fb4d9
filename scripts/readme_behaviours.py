#!/usr/bin/env python3
"""Issue 16's measured behaviours as Markdown tables: getting up (docs/eval/getup.json, rc_eval
--suite getup) and upper-body hits (docs/eval/hits.json, and hits_no_upper.json with
rc_params.upper_body_hits 0), with the targets' lines. Prints them, and with --write-readme FILE
puts them between the <!-- behaviours --> and <!-- /behaviours --> markers of FILE.

    python3 scripts/readme_behaviours.py docs/eval [--write-readme README.md]
"""
import json
import re
import subprocess
import sys
from pathlib import Path

HERE = Path(__file__).resolve().parent


def median(v):
    v = sorted(v)
    if not v:
        return float("nan")
    n = len(v)
    return v[n // 2] if n % 2 else 0.5 * (v[n // 2 - 1] + v[n // 2])


def getup_table(cases):
    rows = ["| get-up | placement | falls at rest | stood within 4 s, upright | face up | face down | side | fell again | "
            "time to stand p50 / max (s) | trunk force p50 / max (body weights) | moved p50 (m) |",
            "|---|---|---|---|---|---|---|---|---|---|---|"]
    for fam, name in (("getup", "built-in"), ("getup_clip", "recorded clip, slowed 10%")):
        for pl in ("paper", "capture_point"):
            cs = [c for c in cases if c.get("family") == fam and c["placement"] == pl and c["get_up"]["tried"]]
            if not cs:
                continue

            def ok(c):
                g = c["get_up"]
                return g["stood"] and g["time_s"] is not None and g["time_s"] <= 4.0 and g["tilt_deg"] <= 5.0

            by = {}
            for lying in ("face_up", "face_down", "side"):
                sub = [c for c in cs if c["get_up"]["lying"] == lying]
                by[lying] = "%d / %d" % (sum(ok(c) for c in sub), len(sub))
            times = [c["get_up"]["time_s"] for c in cs if c["get_up"]["time_s"] is not None]
            forces = [c["get_up"]["force_bw"] for c in cs]
            moved = [c["get_up"]["moved_m"] for c in cs if c["get_up"]["stood"]]
            rows.append("| %s | %s | %d | %d (%.1f%%) | %s | %s | %s | %d | %.2f / %.2f | %.2f / %.2f | %.2f |" % (
                name, pl, len(cs), sum(ok(c) for c in cs), 100.0 * sum(ok(c) for c in cs) / len(cs), by["face_up"],
                by["face_down"], by["side"], sum(c["get_up"]["fell_again"] for c in cs), median(times),
                max(times) if times else float("nan"), median(forces), max(forces), median(moved)))
    return rows


def hits_table(on, off):
    rows = ["| part | N*s | cases | walk went on | root from the clip's, max (cm) | upper joints from the clip's, p50 / max (deg) | "
            "the same with `upper_body_hits` 0 (deg) |", "|---|---|---|---|---|---|---|"]
    key = lambda c: (c["part"], c["impulse_ns"], c["dir_deg"], c.get("onset_clip_s"))
    offd = {key(c): c for c in off if c["placement"] == "paper"}
    parts = []
    for c in on:
        if c["part"] not in parts:
            parts.append(c["part"])
    for part in parts:
        for imp in sorted({c["impulse_ns"] for c in on}):
            cs = [c for c in on if c["placement"] == "paper" and c["part"] == part and c["impulse_ns"] == imp]
            if not cs:
                continue
            went = sum(not c["reacted"] and not c["fell"] and c["hits"]["root_dev_m"] <= 0.05 for c in cs)
            up = [c["hits"]["upper_dev_deg"] for c in cs]
            uo = [offd[key(c)]["hits"]["upper_dev_deg"] for c in cs if key(c) in offd]
            rows.append("| %s | %g | %d | %d | %.1f | %.1f / %.1f | %.1f / %.1f |" % (
                part, imp, len(cs), went, 100 * max(c["hits"]["root_dev_m"] for c in cs), median(up), max(up),
                median(uo) if uo else float("nan"), max(uo) if uo else float("nan")))
    return rows


def main():
    d = Path(sys.argv[1] if len(sys.argv) > 1 and not sys.argv[1].startswith("--") else "docs/eval")
    getup = json.load(open(d / "getup.json"))["cases"]
    hits = json.load(open(d / "hits.json"))["cases"]
    off = json.load(open(d / "hits_no_upper.json"))["cases"]
    lines = ["Getting up, every fall of the standing matrix at 100-200 N*s that came to rest (`docs/eval/getup.json`):", ""]
    lines += getup_table(getup)
    lines += ["", "Upper-body hits on the walk (35_01), 8 directions x 4 moments of the gait, paper placement "
              "(`docs/eval/hits.json`, `hits_no_upper.json`):", ""]
    lines += hits_table(hits, off)
    lines += [""]
    for rep in ("getup.json", "hits.json"):
        res = subprocess.run([sys.executable, str(HERE / "check_targets.py"), str(d / rep), "paper"], capture_output=True,
                             text=True, check=True).stdout.splitlines()
        lines += [l for l in res if "get up with" in l or "upper-body hits" in l]
    block = "\n".join(lines)
    print(block)
    if "--write-readme" in sys.argv:
        path = Path(sys.argv[sys.argv.index("--write-readme") + 1])
        text = path.read_text()
        new, n = re.subn(r"(<!-- behaviours -->\n).*?(<!-- /behaviours -->)", lambda m: m.group(1) + block + "\n" + m.group(2),
                         text, flags=re.S)
        if n != 1:
            sys.exit("readme_behaviours: no <!-- behaviours --> block in %s" % path)
        path.write_text(new)


if __name__ == "__main__":
    main()
