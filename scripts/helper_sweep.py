#!/usr/bin/env python3
"""The helper sweep (issue 15): runs the balance suite of rc_eval (the standing push matrix and a
walk pushed at the chest with 20 N*s, 8 directions x 3 gait phases) over a small grid of the
external helpers' caps (the head-upright force, the foot pin), and the torque-only mode, and draws
what each setting recovers against how much the helpers did: docs/figures/helpers.png. The numbers
go to docs/eval/helpers_sweep.json, from which --plot-only redraws the picture.

    python3 scripts/helper_sweep.py [--build DIR] [--placement paper|capture_point] [--jobs N]
                                    [--json OUT.json] [--png OUT.png] [--plot-only]

One point is one run of rc_eval (about 45 s on 2 cores); the default grid has 9 points.
"""
import argparse
import json
import os
import subprocess
import sys
import tempfile

HEAD_CAPS = [0, 34, 68, 150]     # N: 0, 5% and 10% of a 70 kg body's weight, the default
PIN_CAPS = [1200, 0]             # N: the default, and no pin (the feet's friction alone)


def median(v):
    v = sorted(v)
    return v[(len(v) - 1) // 2] if v else 0.0


def measure(cases):
    """What one run recovered and what its helpers did, over the cases that reacted."""
    stand = [c for c in cases if c["motion"] == "stand" and c.get("family", "matrix") == "matrix"]
    walk = [c for c in cases if c.get("family") == "walk20"]
    reacted = [c for c in cases if c["reacted"] and c["assist"]["head_upright"]["peak_fraction_of_weight"] is not None]
    rec = [c for c in reacted if c["recovered"]]
    bc30 = [c for c in stand if c["part"] in ("belly", "chest") and c["impulse_ns"] <= 30]
    return {
        "stand_recovered": sum(c["recovered"] for c in stand), "stand_cases": len(stand),
        "walk20_recovered": sum(c["recovered"] for c in walk), "walk20_cases": len(walk),
        "belly_chest_30_recovered": sum(c["recovered"] for c in bc30), "belly_chest_30_cases": len(bc30),
        "head_peak_p90": sorted(c["assist"]["head_upright"]["peak_fraction_of_weight"] for c in reacted)[
            int(0.9 * (len(reacted) - 1))] if reacted else 0.0,
        "head_impulse_median": median([c["helpers"]["impulse_fraction_of_push"]["head_upright"] for c in rec
                                       if c["helpers"]["impulse_fraction_of_push"]["head_upright"] is not None]),
        "net_momentum_median": median([c["helpers"]["net_momentum_fraction_of_push"] for c in reacted
                                       if c["helpers"]["net_momentum_fraction_of_push"] is not None]),
        "pin_ratio_median": median([c["helpers"]["pin_friction_ratio"] for c in reacted if c["assist"]["foot_pin"]["peak"] > 0]),
    }


def run(build, placement, jobs, params):
    with tempfile.TemporaryDirectory() as d:
        out = os.path.join(d, "r.json")
        cmd = [os.path.join(build, "tools", "rc_eval"), "--suite", "balance", "--placement", placement, "--jobs", str(jobs),
               "--quiet", "--json", out, "--txt", os.path.join(d, "r.txt")]
        for k, v in params.items():
            cmd += ["--param", "%s=%s" % (k, v)]
        subprocess.run(cmd, check=True)
        return json.load(open(out))["cases"]


def plot(data, png):
    import matplotlib
    matplotlib.use("Agg")
    import matplotlib.pyplot as plt

    pts = data["points"]
    fig, ax = plt.subplots(1, 2, figsize=(11, 4.3))
    for pin, style in ((1200, "o-"), (0, "s--")):
        row = sorted([p for p in pts if not p["params"].get("torque_only") and p["params"]["pin_force_max"] == pin],
                     key=lambda p: p["params"]["head_force_max"])
        if not row:
            continue
        lab = "foot pin %s" % ("on (1200 N cap)" if pin else "off")
        ax[0].plot([p["params"]["head_force_max"] / (70 * 9.81) * 100 for p in row],
                   [100.0 * p["stand_recovered"] / p["stand_cases"] for p in row], style, label=lab)
        ax[1].plot([p["net_momentum_median"] for p in row], [100.0 * p["stand_recovered"] / p["stand_cases"] for p in row],
                   style, label=lab)
        for p in row:
            ax[1].annotate("%d N" % p["params"]["head_force_max"], (p["net_momentum_median"], 100.0 * p["stand_recovered"] / p["stand_cases"]),
                           textcoords="offset points", xytext=(4, 4), fontsize=7)
    to = [p for p in pts if p["params"].get("torque_only")]
    for p in to:
        y = 100.0 * p["stand_recovered"] / p["stand_cases"]
        ax[0].axhline(y, color="#d62728", lw=1, ls=":", label="torque-only (no helper from outside)")
        ax[1].plot([0.0], [y], "*", color="#d62728", ms=12, label="torque-only")
    ax[0].axvline(10, color="#888888", lw=0.8, ls="-.")
    ax[0].text(10.3, ax[0].get_ylim()[1] - 3, "10% of body weight", fontsize=7, color="#555555")
    ax[0].set_xlabel("head-upright force cap (% of body weight)")
    ax[0].set_ylabel("standing push matrix recovered (%)")
    ax[0].set_title("recovered vs the head helper's cap", fontsize=10)
    ax[1].set_xlabel("net momentum the external helpers added / the push's impulse (median)")
    ax[1].set_title("recovered vs what the helpers added", fontsize=10)
    for a in ax:
        a.grid(alpha=0.3)
        a.legend(fontsize=7, loc="lower right")
    fig.suptitle("react_c helper sweep, placement %s (%s)" % (data["placement"], data["library"]), fontsize=10)
    fig.tight_layout()
    os.makedirs(os.path.dirname(png) or ".", exist_ok=True)
    fig.savefig(png, dpi=110)


def main():
    repo = os.path.abspath(os.path.join(os.path.dirname(__file__), ".."))
    ap = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    ap.add_argument("--build", default=os.path.join(repo, "build"))
    ap.add_argument("--placement", default="paper", choices=["paper", "capture_point"])
    ap.add_argument("--jobs", type=int, default=os.cpu_count() or 1)
    ap.add_argument("--json", default=os.path.join(repo, "docs", "eval", "helpers_sweep.json"))
    ap.add_argument("--png", default=os.path.join(repo, "docs", "figures", "helpers.png"))
    ap.add_argument("--plot-only", action="store_true", help="redraw the picture from --json")
    a = ap.parse_args()
    if a.plot_only:
        plot(json.load(open(a.json)), a.png)
        return 0
    if not os.path.exists(os.path.join(a.build, "tools", "rc_eval")):
        print("helper_sweep: no rc_eval in %s (build first)" % a.build, file=sys.stderr)
        return 2
    grid = [{"head_force_max": h, "pin_force_max": p} for p in PIN_CAPS for h in HEAD_CAPS] + [{"torque_only": 1}]
    points = []
    for g in grid:
        cases = run(a.build, a.placement, a.jobs, g)
        m = measure(cases)
        m["params"] = g
        points.append(m)
        print("helper_sweep: %-45s stand %3d/%d, walk20 %2d/%d, head p90 %.3f BW, head impulse/push %.2f, net/push %.2f" % (
            json.dumps(g), m["stand_recovered"], m["stand_cases"], m["walk20_recovered"], m["walk20_cases"], m["head_peak_p90"],
            m["head_impulse_median"], m["net_momentum_median"]), flush=True)
    library = subprocess.run(["git", "-C", repo, "describe", "--always", "--dirty"], capture_output=True, text=True).stdout.strip()
    with open(a.json, "w") as f:
        json.dump({"placement": a.placement, "library": "commit " + library, "grid": grid, "points": points}, f, indent=1)
    plot(json.load(open(a.json)), a.png)
    print("helper_sweep: wrote %s and %s" % (a.json, a.png))
    return 0


if __name__ == "__main__":
    sys.exit(main())
