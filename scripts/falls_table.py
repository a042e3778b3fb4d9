#!/usr/bin/env python3
"""The falls of the standing matrix with and without protective arms (issue 16): the head's speed at
its first ground contact and whether a hand (forearm) was down first, per push direction, from the
default report (protective_arms on) and docs/eval/falls_no_arms.json (rc_eval --suite stand --param
protective_arms=0); prints the table and the issue's two targets, and writes them into README.md
between the <!-- falls --> markers with --write-readme.

    falls_table.py docs/eval/report.json docs/eval/falls_no_arms.json [--write-readme README.md]
"""
import json
import statistics
import sys

FORWARD_AND_SIDE = (0, 45, 90, 270, 315)  # push directions (heading frame) of forward and sideways falls


def falls(path):
    cases = json.load(open(path))["cases"]
    return {(c["placement"], c["part"], int(c["dir_deg"]), c["impulse_ns"]): c for c in cases
            if c["motion"] == "stand" and c.get("family", "matrix") == "matrix" and not c["name"] and c["fell"]}


def main():
    on, off = falls(sys.argv[1]), falls(sys.argv[2])
    common = [k for k in on if k in off]
    lines = ["| push from (deg) | falls | head speed at impact, arms off (m/s, mean) | arms on | change | hands first, off | on |",
             "|---|---|---|---|---|---|---|"]
    tot_on, tot_off = [], []
    for d in range(0, 360, 45):
        ks = [k for k in common if k[2] == d]
        a = [off[k]["fall"]["head_impact_speed"] for k in ks if off[k]["fall"]["head_impact_speed"] is not None]
        b = [on[k]["fall"]["head_impact_speed"] for k in ks if on[k]["fall"]["head_impact_speed"] is not None]
        tot_off += a
        tot_on += b
        ha = sum(off[k]["fall"]["hands_first"] for k in ks)
        hb = sum(on[k]["fall"]["hands_first"] for k in ks)
        ma, mb = statistics.mean(a) if a else float("nan"), statistics.mean(b) if b else float("nan")
        lines.append("| %d | %d | %.2f | %.2f | %+.0f%% | %d | %d |" % (d, len(ks), ma, mb, 100 * (mb / ma - 1), ha, hb))
    ma, mb = statistics.mean(tot_off), statistics.mean(tot_on)
    fs = [k for k in common if k[2] in FORWARD_AND_SIDE]
    hf = sum(on[k]["fall"]["hands_first"] for k in fs)
    lines.append("| all | %d | %.2f | %.2f | %+.0f%% | %d | %d |" % (len(common), ma, mb, 100 * (mb / ma - 1),
                                                                   sum(off[k]["fall"]["hands_first"] for k in common),
                                                                   sum(on[k]["fall"]["hands_first"] for k in common)))
    t1 = mb <= 0.7 * ma
    t2 = hf >= 0.8 * len(fs)
    lines += ["", "%s head's speed at its first ground contact at least 30%% lower with protective arms: %.2f -> %.2f m/s (%+.0f%%), "
              "median %.2f -> %.2f, over %d falls (both placements)" % ("MET " if t1 else "NOT ", ma, mb, 100 * (mb / ma - 1),
                                                                       statistics.median(tot_off), statistics.median(tot_on), len(common)),
              "%s hands (forearms) down before the head in at least 80%% of forward and sideways falls: %d of %d (%.0f%%)" % (
                  "MET " if t2 else "NOT ", hf, len(fs), 100.0 * hf / max(1, len(fs)))]
    text = "\n".join(lines)
    print(text)
    if "--write-readme" in sys.argv:
        readme = sys.argv[sys.argv.index("--write-readme") + 1]
        s = open(readme).read()
        a = s.index("<!-- falls -->") + len("<!-- falls -->\n")
        b = s.index("<!-- /falls -->")
        open(readme, "w").write(s[:a] + text + "\n" + s[b:])


if __name__ == "__main__":
    main()
