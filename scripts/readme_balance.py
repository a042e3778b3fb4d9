#!/usr/bin/env python3
"""Writes the honest-balance tables (issue 15) into README.md between the <!-- balance --> markers:
the helpers of the default mode (from docs/eval/report.json), the torque-only mode against the
default on the balance suite (docs/eval/torque_only.json, docs/eval/balance.json) and the helper
sweep (docs/eval/helpers_sweep.json), so the README shows what the committed reports measured.

    readme_balance.py [README] [docs/eval]
"""
import json
import os
import sys

readme = sys.argv[1] if len(sys.argv) > 1 else "README.md"
ev = sys.argv[2] if len(sys.argv) > 2 else "docs/eval"


def load(name):
    p = os.path.join(ev, name)
    return json.load(open(p))["cases"] if os.path.exists(p) else None


def q(v, f):
    v = sorted(v)
    return v[min(len(v) - 1, max(0, int(-(-f * len(v) // 1)) - 1))] if v else float("nan")


def core(cases, pl):
    return [c for c in cases if c["placement"] == pl and c.get("family", "matrix") == "matrix" and not c["name"]]


lines = []
rep = load("report.json")
if rep:
    lines += ["Default mode, the core matrix's cases that reacted (p50 / p90 / max; impulse ratios over the recovered ones):", "",
              "| measure | paper placement | capture point |", "|---|---|---|"]
    cols = {}
    for pl in ("paper", "capture_point"):
        cs = [c for c in core(rep, pl) if c["reacted"] and c["assist"]["head_upright"]["peak_fraction_of_weight"] is not None]
        rec = [c for c in cs if c["recovered"]]
        row = {}
        for key, name in (("head_upright", "head-upright"), ("foot_guide", "foot guide"), ("foot_pin", "foot pin")):
            v = [c["assist"][key]["peak_fraction_of_weight"] for c in cs]
            row["%s peak / body weight" % name] = "%.2f / %.2f / %.2f" % (q(v, .5), q(v, .9), q(v, 1))
            v = [c["helpers"]["impulse_fraction_of_push"][key] for c in rec]
            row["%s impulse / push" % name] = "%.2f / %.2f / %.2f" % (q(v, .5), q(v, .9), q(v, 1))
        v = [c["helpers"]["net_momentum_fraction_of_push"] for c in cs if c["helpers"]["net_momentum_fraction_of_push"] is not None]
        row["net momentum the external helpers added / push"] = "%.2f / %.2f / %.2f" % (q(v, .5), q(v, .9), q(v, 1))
        v = [c["helpers"]["pin_friction_ratio"] for c in cs if c["assist"]["foot_pin"]["peak"] > 0]
        row["largest pin / (mu x measured load)"] = "%.1f / %.1f / %.1f (over 1 in %d of %d)" % (
            q(v, .5), q(v, .9), q(v, 1), sum(x > 1 for x in v), len(v))
        st = [c for c in core(rep, pl) if c["first_lift_s"] is not None]
        v = [c["first_lift_s"] for c in st]
        row["first lift after the push (s)"] = "%.3f / %.3f / %.3f (in 0.15-0.35 s: %d of %d)" % (
            q(v, .5), q(v, .9), q(v, 1), sum(0.15 <= x <= 0.35 for x in v), len(v))
        v = [c["first_plant_s"] for c in st if c.get("first_plant_s") is not None]
        row["first plant after the push (s)"] = "%.3f / %.3f / %.3f" % (q(v, .5), q(v, .9), q(v, 1))
        cols[pl] = row
    for k in cols["paper"]:
        lines.append("| %s | %s | %s |" % (k, cols["paper"][k], cols["capture_point"].get(k, "-")))
to, de = load("torque_only.json"), load("balance.json")
if to and de:
    lines += ["", "The balance suite, default mode against `torque_only` (recovered of the cases):", "",
              "| cases | default, paper | torque-only, paper | default, capture point | torque-only, capture point |",
              "|---|---|---|---|---|"]

    def cnt(cases, pl, f):
        sel = [c for c in cases if c["placement"] == pl and f(c)]
        return "%d / %d" % (sum(c["recovered"] for c in sel), len(sel))
    groups = [("stand, every part and impulse", lambda c: c["motion"] == "stand"),
              ("stand, belly and chest, <= 30 N·s", lambda c: c["motion"] == "stand" and c["part"] in ("belly", "chest") and c["impulse_ns"] <= 30),
              ("stand, belly and chest, 40 N·s forward and back", lambda c: c["motion"] == "stand" and c["part"] in ("belly", "chest") and c["impulse_ns"] == 40 and int(c["dir_deg"]) in (0, 180)),
              ("walk, chest, 20 N·s, 8 directions x 3 phases (physics)", lambda c: c.get("family") == "walk20")]
    for name, f in groups:
        lines.append("| %s | %s | %s | %s | %s |" % (name, cnt(de, "paper", f), cnt(to, "paper", f), cnt(de, "capture_point", f),
                                                     cnt(to, "capture_point", f)))
sw = os.path.join(ev, "helpers_sweep.json")
if os.path.exists(sw):
    d = json.load(open(sw))
    lines += ["", "The helper sweep (`scripts/helper_sweep.py`, placement %s, %s):" % (d["placement"], d["library"]), "",
              "| setting | stand recovered | walk20 recovered | head peak p90 / body weight | head impulse / push (median) | net external momentum / push (median) |",
              "|---|---|---|---|---|---|"]
    for p in d["points"]:
        g = p["params"]
        name = "torque-only" if g.get("torque_only") else "head cap %d N, pin %s" % (g["head_force_max"], "on" if g["pin_force_max"] else "off")
        lines.append("| %s | %d / %d | %d / %d | %.3f | %.2f | %.2f |" % (
            name, p["stand_recovered"], p["stand_cases"], p["walk20_recovered"], p["walk20_cases"], p["head_peak_p90"],
            p["head_impulse_median"], p["net_momentum_median"]))
s = open(readme).read()
a = s.index("<!-- balance -->") + len("<!-- balance -->\n")
b = s.index("<!-- /balance -->")
s = s[:a] + "\n".join(lines) + "\n" + s[b:]
open(readme, "w").write(s)
