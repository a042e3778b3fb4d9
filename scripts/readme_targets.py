#!/usr/bin/env python3
"""Writes the targets table of docs/eval/targets.txt (both placements) and the push-matrix counts
of docs/eval/report.json into README.md, between the <!-- targets --> markers, so the README
shows what the committed report measured.   readme_targets.py [README] [targets.txt] [report.json]"""
import json
import re
import sys

readme = sys.argv[1] if len(sys.argv) > 1 else "README.md"
targets = sys.argv[2] if len(sys.argv) > 2 else "docs/eval/targets.txt"
report = sys.argv[3] if len(sys.argv) > 3 else "docs/eval/report.json"


def rows(section):
    out = []
    for line in section.strip().splitlines():
        if line.startswith("info") or line.startswith("targets"):
            continue
        status, rest = line[:4].strip(), line[5:]
        name, detail = rest.split(": ", 1)
        detail = detail.replace("|", "/")
        if len(detail) > 90:
            detail = detail[:87] + "..."
        out.append((name, "met" if status == "MET" else "**not met**", detail))
    return out


t = open(targets).read()
paper_txt, cp_txt = t.split("targets, placement capture_point")
paper, cp = rows(paper_txt), {r[0]: r for r in rows(cp_txt)}
lines = ["| target (default parameters, 70 kg, 1.75 m) | paper (eq. 3/4) | capture point |", "|---|---|---|"]
for name, st, det in paper:
    c = cp.get(name)
    lines.append("| %s | %s: %s | %s: %s |" % (name, st, det, c[1] if c else "-", c[2] if c else "-"))
s = open(readme).read()
a = s.index("<!-- targets -->") + len("<!-- targets -->\n")
b = s.index("<!-- /targets -->")
s = s[:a] + "\n".join(lines) + "\n" + s[b:]
cases = json.load(open(report))["cases"]
stand = lambda pl: [c for c in cases if c.get("family", "matrix") == "matrix" and c["motion"] == "stand" and not c["name"]
                    and c["placement"] == pl]
s = re.sub(r"Standing, \d+ of \d+ cases recover with\nthe paper's placement \(\d+ with the capture point\)",
           "Standing, %d of %d cases recover with\nthe paper's placement (%d with the capture point)" % (
               sum(c["recovered"] for c in stand("paper")), len(stand("paper")),
               sum(c["recovered"] for c in stand("capture_point"))), s)
open(readme, "w").write(s)
