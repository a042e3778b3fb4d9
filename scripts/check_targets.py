#!/usr/bin/env python3
"""Checks an rc_eval report against the targets and prints one line per target: met or not, with
the measured numbers. First the reaction controller's 13 (the paper's stepping method), on the
core matrix and its sequences; then those of the reactions in the wild (gait-phase sweeps, random
push sequences, bare activations, slide and leg contact over whole episodes), when the report has
those families; then those of the game's world (family terrain: slopes, stairs and kerbs, walls,
two characters; rc_eval --suite world), when the report has it; then the behaviours' (issue 16:
getting up, rc_eval --suite getup; upper-body hits, --suite hits), when it has those families.

    check_targets.py docs/eval/report.json [placement]      (placement: paper | capture_point)
"""
import json
import sys


def main():
    rep = json.load(open(sys.argv[1]))
    pl = sys.argv[2] if len(sys.argv) > 2 else "paper"
    every = [c for c in rep["cases"] if c["placement"] == pl and c.get("family") != "terrain"]
    world = [c for c in rep["cases"] if c["placement"] == pl and c.get("family") == "terrain"]
    cs = [c for c in every if c.get("family", "matrix") == "matrix"]  # the core matrix and its sequences
    stand = [c for c in cs if c["motion"] == "stand" and not c["name"]]
    out = []

    def line(name, ok, detail):
        out.append("%-4s %s: %s" % ("MET" if ok else "NOT", name, detail))

    if cs:
        core_targets(cs, stand, line, out)
    wild_targets(every, line, out)
    balance_targets(every, cs, stand, line, out)
    terrain_targets(world, line, out)
    behaviour_targets(every, line, out)
    print("targets, placement %s" % pl)
    print("\n".join(out))


def core_targets(cs, stand, line, out):
    bc = [c for c in stand if c["part"] in ("belly", "chest")]
    t1 = [c for c in bc if c["impulse_ns"] <= 40]
    miss = [(c["part"], int(c["dir_deg"]), c["impulse_ns"]) for c in t1 if not c["recovered"]]
    line("stand belly/chest, 8 directions, <= 40 N*s recovered", not miss,
         "%d of %d; not: %s" % (len(t1) - len(miss), len(t1), miss or "-"))
    t2 = [c for c in bc if c["impulse_ns"] == 60 and int(c["dir_deg"]) in (0, 180)]
    miss = [(c["part"], int(c["dir_deg"])) for c in t2 if not c["recovered"]]
    line("stand belly/chest forward and backward 60 N*s recovered", not miss,
         "%d of %d; not: %s" % (len(t2) - len(miss), len(t2), miss or "-"))
    t3 = [c for c in stand if c["impulse_ns"] == 200]
    line("every stand case at 200 N*s falls", all(c["fell"] for c in t3),
         "%d of %d fell" % (sum(c["fell"] for c in t3), len(t3)))
    # step length never decreases with impulse, per part and direction, among recovered (1 cm)
    bad = []
    more_steps_bad = []
    # (in a fixed order, so that the same report always prints the same lines)
    for part in sorted({c["part"] for c in stand}):
        for d in sorted({int(c["dir_deg"]) for c in stand}):
            row = sorted([c for c in stand if c["part"] == part and int(c["dir_deg"]) == d and c["recovered"]],
                         key=lambda c: c["impulse_ns"])
            last, last_steps = -1.0, -1
            for c in row:
                ln = max(c["step_lengths_m"]) if c["step_lengths_m"] else 0.0
                if ln + 0.01 < last:
                    bad.append((part, d, c["impulse_ns"], round(ln, 3), round(last, 3)))
                if c["steps"] < last_steps:
                    more_steps_bad.append((part, d, c["impulse_ns"], c["steps"], last_steps))
                last, last_steps = max(last, ln), max(last_steps, c["steps"])
    line("longest step never decreases as the impulse grows (1 cm)", not bad, "%d violations%s" % (
        len(bad), (": " + str(bad[:6]) + (" ..." if len(bad) > 6 else "")) if bad else ""))
    line("bigger pushes take more steps (never fewer)", not more_steps_bad, "%d violations%s" % (
        len(more_steps_bad), (": " + str(more_steps_bad[:6]) + (" ..." if len(more_steps_bad) > 6 else "")) if more_steps_bad else ""))
    side = [c for c in stand if c["part"] in ("belly", "chest") and int(c["dir_deg"]) in (90, 270) and c["recovered"] and c["steps"] > 0]
    turned = [c for c in side if abs(c["yaw_deg"]) >= 10]
    line("side pushes turn the character >= 10 deg (recovered, stepping, belly/chest)", len(turned) == len(side),
         "%d of %d; yaw range %.1f..%.1f deg" % (len(turned), len(side), min(abs(c["yaw_deg"]) for c in side) if side else 0,
                                                  max(abs(c["yaw_deg"]) for c in side) if side else 0))
    allc = cs  # the whole suite: the matrix and the successive and sustained sequences
    lc = sum(c["leg_cross"] for c in allc)
    lc_rec = [c for c in allc if c["recovered"] and c["leg_cross"] > 0]
    line("leg_cross 0 over the whole suite", lc == 0,
         "total %d (recovered cases with any: %d of %d)" % (lc, len(lc_rec), sum(c["recovered"] for c in allc)))
    rec = [c for c in allc if c["recovered"]]
    sl = [c for c in rec if c["foot_slide_m"] > 0.02]
    line("foot_slide_m <= 0.02 (recovered cases)", not sl,
         "%d of %d over; max %.3f m" % (len(sl), len(rec), max([c["foot_slide_m"] for c in rec] or [0])))
    fl = [c["first_lift_s"] for c in rec if c["first_lift_s"] is not None]
    badfl = [f for f in fl if f < 0.1 or f > 0.4]
    line("first_lift_s in [0.1, 0.4] (recovered, stepping)", not badfl,
         "%d of %d outside; range %.3f..%.3f s" % (len(badfl), len(fl), min(fl or [0]), max(fl or [0])))
    re = [c["return_err_deg"] for c in rec if c["return_err_deg"] is not None]
    line("return_err_deg <= 5", all(r <= 5 for r in re), "max %.2f deg over %d returns" % (max(re or [0]), len(re)))
    walk = [c for c in cs if c["motion"] == "walk" and not c["name"]]
    run = [c for c in cs if c["motion"] == "run" and not c["name"]]
    wr = sum(c["recovered"] for c in walk)
    rr = sum(c["recovered"] for c in run)
    if walk:  # (a stand-only report, e.g. --suite balance, has neither)
        line("walk chest 30 N*s, 4 dirs x 3 onsets: >= 90% recovered", wr >= 0.9 * len(walk), "%d of %d" % (wr, len(walk)))
    if run:
        line("run chest 20 N*s: >= 75% recovered", rr >= 0.75 * len(run), "%d of %d" % (rr, len(run)))
    su = [c for c in cs if c["name"] == "sustained"]
    if su:
        s = su[0]
        line("sustained 60 N for 2 s: >= 3 steps and recovered", s["recovered"] and s["steps"] >= 3,
             "%s, %d steps" % ("recovered" if s["recovered"] else "not recovered", s["steps"]))
    hp = max([c["assist"]["head_upright"]["peak_fraction_of_weight"] for c in rec] or [0])
    hp_all = max([c["assist"]["head_upright"]["peak_fraction_of_weight"] for c in allc if c["assist"]["head_upright"]["peak_fraction_of_weight"] is not None] or [0])
    out.append("info head-upright force peak: %.1f%% of body weight in recovered cases (%.1f%% over all cases)" % (
        100 * hp, 100 * hp_all))


def median(v):
    v = sorted(v)
    return v[(len(v) - 1) // 2] if v else 0.0


def balance_targets(every, cs, stand, line, out):
    """Issue 15 (honest balance): the helpers against body weight and the push, the pins against
    friction, the first lift's timing; with rc_params.torque_only (helpers.torque_only in the
    report, rc_eval --suite balance --param torque_only=1) the torque-only mode's own targets."""
    if not cs or "helpers" not in cs[0]:
        return
    reacted = [c for c in cs if c["reacted"] and c["assist"]["head_upright"]["peak_fraction_of_weight"] is not None]
    torque_only = any(c["helpers"]["torque_only"] for c in cs)
    if torque_only:
        bc = [c for c in stand if c["part"] in ("belly", "chest")]
        t30 = [c for c in bc if c["impulse_ns"] <= 30]
        miss = [(c["part"], int(c["dir_deg"]), c["impulse_ns"]) for c in t30 if not c["recovered"]]
        line("torque-only: stand belly/chest, 8 directions, <= 30 N*s recovered", not miss,
             "%d of %d; not: %s" % (len(t30) - len(miss), len(t30), (str(miss[:8]) + (" ..." if len(miss) > 8 else "")) if miss else "-"))
        t40 = [c for c in bc if c["impulse_ns"] == 40 and int(c["dir_deg"]) in (0, 180)]
        miss = [(c["part"], int(c["dir_deg"])) for c in t40 if not c["recovered"]]
        line("torque-only: stand belly/chest forward and backward 40 N*s recovered", not miss,
             "%d of %d; not: %s" % (len(t40) - len(miss), len(t40), miss or "-"))
        w = [c for c in every if c.get("family") == "walk20"]
        if w:
            r = sum(c["recovered"] for c in w)
            line("torque-only: walk chest 20 N*s, 8 dirs x 3 onsets (physics, no sway): >= 75% recovered",
                 r >= 0.75 * len(w), "%d of %d (%.0f%%)" % (r, len(w), 100.0 * r / len(w)))
        ext = max([abs(x) for c in cs for x in c["helpers"]["net_momentum_ns"]] or [0])
        line("torque-only: no momentum from outside the body (helpers' net impulse 0)", ext == 0.0, "largest %.3f N*s" % ext)
        return
    for key, name in (("head_upright", "head-upright"), ("foot_guide", "foot guide")):
        over = [c for c in reacted if c["assist"][key]["peak_fraction_of_weight"] > 0.10]
        line("%s force peak <= 10%% of body weight in every case that reacted" % name, not over,
             "%d of %d over; max %.1f%%" % (len(over), len(reacted),
                                            100 * max([c["assist"][key]["peak_fraction_of_weight"] for c in reacted] or [0])))
    rec = [c for c in cs if c["recovered"] and c["helpers"]["impulse_fraction_of_push"]["head_upright"] is not None and c["reacted"]]
    m = median([c["helpers"]["impulse_fraction_of_push"]["head_upright"] for c in rec])
    line("head-upright impulse <= 25% of the push's in the median recovered case", m <= 0.25,
         "median %.0f%% over %d recovered cases that reacted" % (100 * m, len(rec)))
    pinned = [c for c in reacted if c["assist"]["foot_pin"]["peak"] > 0]
    over = [c for c in pinned if c["helpers"]["pin_friction_ratio"] > 1.0]
    line("foot pin <= mu x the foot's measured normal force (ratio <= 1) in every case", not over,
         "%d of %d cases with a pin over; median of the largest ratio %.1f (1000: a pin on a foot with no load)" % (
             len(over), len(pinned), median([c["helpers"]["pin_friction_ratio"] for c in pinned])))
    net = [c["helpers"]["net_momentum_fraction_of_push"] for c in reacted if c["helpers"]["net_momentum_fraction_of_push"] is not None]
    out.append("info net momentum the external helpers added, over the push's impulse: median %.2f, max %.2f (%d cases)" % (
        median(net), max(net or [0]), len(net)))
    stepping = [c for c in cs if c["first_lift_s"] is not None]
    inside = [c for c in stepping if 0.15 <= c["first_lift_s"] <= 0.35]
    line("first lift 0.15-0.35 s after the push in >= 80% of stepping cases", len(inside) >= 0.8 * len(stepping),
         "%d of %d (%.0f%%); median %.3f s" % (len(inside), len(stepping), 100.0 * len(inside) / max(1, len(stepping)),
                                              median([c["first_lift_s"] for c in stepping])))
    plants = [c["first_plant_s"] for c in stepping if c.get("first_plant_s") is not None]
    out.append("info first plant after the push: median %.3f s, %d of %d at least 0.3 s" % (
        median(plants), sum(p >= 0.3 for p in plants), len(plants)))


def wild_targets(every, line, out):
    fam = lambda f, m=None: [c for c in every if c.get("family") == f and (m is None or c["motion"] == m)]
    if not any(c.get("family", "matrix") not in ("matrix", "walk20") for c in every):
        return  # no wild family (walk20 is the balance suite's)
    act = fam("activation")
    if act:
        fell = [round(c.get("onset_clip_s", -1), 3) for c in act if c["fell"]]
        fast = [c for c in act if c.get("start_speed_excess", 0) > 0.5]
        per = ", ".join("%s %d of %d" % (m, sum(not c["fell"] for c in fam("activation", m)), len(fam("activation", m)))
                        for m in ("walk", "run") if fam("activation", m))
        line("bare activations: no fall, no body faster than the animation + 0.5 m/s", not fell and not fast,
             "standing on: %s; falls at clip times %s; %d over the speed (max %.2f m/s)" % (
                 per, fell[:6] or "-", len(fast), max([c.get("start_speed_excess", 0) for c in act] or [0])))
    for m in ("stand", "walk", "run"):
        sm = fam("random_small", m)
        if sm:
            f = sum(c["fell"] for c in sm)
            line("random small pushes (< 20 N*s), %s: 0 falls" % m, f == 0, "%d of %d fell (%d with a push absorbed)" % (
                f, len(sm), sum(c.get("absorbed", 0) > 0 for c in sm)))
    for m in ("stand", "walk", "run"):
        rr = fam("random", m)
        if rr:
            r = sum(c["recovered"] for c in rr)
            if m == "run":
                out.append("info random 10-60 N*s sequences, run: %d of %d recovered (%.0f%%)" % (r, len(rr), 100.0 * r / len(rr)))
            else:
                line("random 10-60 N*s sequences, %s: >= 85%% recovered" % m, r >= 0.85 * len(rr),
                     "%d of %d (%.0f%%)" % (r, len(rr), 100.0 * r / len(rr)))
    for m, need in (("walk", 0.97), ("run", 0.90)):
        sw = fam("sweep", m)
        if sw:
            r = sum(c["recovered"] for c in sw)
            line("%s gait-phase sweep, chest, 8 directions x %d onsets: >= %d%% recovered" % (
                m, len(sw) // 8, round(100 * need)), r >= need * len(sw), "%d of %d (%d with the push absorbed)" % (
                r, len(sw), sum(c.get("absorbed", 0) > 0 for c in sw)))
    walks = [c for c in every if c["motion"] == "walk" and c["recovered"] and c.get("walk_on_ratio") is not None]
    if walks:
        bad = [c for c in walks if abs(c["walk_on_ratio"] - 1.0) > 0.1]
        line("every recovered walk walks on at the clip's speed (within 10%)", not bad, "%d of %d off; range %.2f..%.2f" % (
            len(bad), len(walks), min(c["walk_on_ratio"] for c in walks), max(c["walk_on_ratio"] for c in walks)))
    rec = [c for c in every if c["recovered"]]
    sl = [c for c in rec if c["foot_slide_m"] > 0.02]
    line("planted-foot slide <= 2 cm over the whole episode in >= 99% of recovered cases (whole suite)",
         len(sl) <= 0.01 * len(rec), "%d of %d over (%.1f%%); reacting %d, blending or swaying %d" % (
             len(sl), len(rec), 100.0 * len(sl) / max(1, len(rec)), sum(c.get("foot_slide_react_m", 0) > 0.02 for c in rec),
             sum(c.get("foot_slide_blend_m", 0) > 0.02 for c in rec)))
    lc = [c for c in rec if c["leg_contact_frames"] > 0]
    line("leg contact in <= 1% of recovered cases (whole suite)", len(lc) <= 0.01 * len(rec),
         "%d of %d (%.1f%%)" % (len(lc), len(rec), 100.0 * len(lc) / max(1, len(rec))))


def terrain_targets(world, line, out):
    """The game's world (issue 12): the family terrain of rc_eval (--suite world)."""
    if not world:
        return
    by = lambda name: [c for c in world if c["name"] == name]
    cell = lambda c: "R" if c["recovered"] else "F" if c["fell"] else "?"
    low = [c for a in (5, 10, 15) for c in by("slope_%d" % a)]
    if low:
        miss = [(c["terrain"]["angle_deg"], int(c["dir_deg"])) for c in low if not c["recovered"]]
        line("slopes up to 15 deg: standing, chest 30 N*s in 8 directions all recover", not miss,
             "%d of %d; not (angle, push dir from uphill): %s" % (len(low) - len(miss), len(low), miss[:12] or "-"))
    s20 = by("slope_20")
    if s20:
        r = sum(c["recovered"] for c in s20)
        line("slope 20 deg: standing, chest 30 N*s in 8 directions: >= 80% recover", r >= 0.8 * len(s20),
             "%d of %d" % (r, len(s20)))
    steps = [c for n in ("stair_up", "stair_down", "kerb_up", "kerb_down") for c in by(n)]
    if steps:
        r = sum(c["recovered"] for c in steps)
        edge = sum(c.get("landings_edge", 0) for c in steps)
        lands = [l[0] for c in steps for l in c.get("landings", [])]
        per = ", ".join("%s %d of %d" % (n, sum(c["recovered"] for c in by(n)), len(by(n)))
                        for n in ("stair_up", "stair_down", "kerb_up", "kerb_down") if by(n))
        line("stairs and kerbs: 30 N*s toward the step (or the drop) recover in >= 90% of directions x distances",
             r >= 0.9 * len(steps), "%d of %d (%s)" % (r, len(steps), per))
        line("stairs and kerbs: no step lands on an edge (> 1/3 of the sole over the drop)", edge == 0,
             "%d of %d steps on an edge; up %d, same level %d, down %d" % (
                 edge, len(lands), lands.count("up"), lands.count("same"), lands.count("down")))
    walls = by("wall_behind") + by("wall_side")
    if walls:
        passed = [(c["terrain"]["dir_deg"], c["impulse_ns"]) for c in walls if c.get("passed_through")]
        fast = [c for c in walls if c.get("max_body_speed", 0) > 20]
        open_ = [c for c in walls if cell(c) == "?"]
        line("wall behind or beside, pushed toward it: no body passes through, recovered or fallen, no body > 20 m/s",
             not passed and not fast and not open_,
             "%d recovered, %d fell, %d neither of %d; passed through: %s; fastest body %.2f m/s; deepest in the wall %.1f cm" % (
                 sum(c["recovered"] for c in walls), sum(c["fell"] for c in walls), len(open_), len(walls), passed or "none",
                 max(c.get("max_body_speed", 0) for c in walls), 100 * max(c.get("max_shape_depth_m", 0) for c in walls)))
    two = by("two_characters")
    if two:
        deep = max(c.get("max_interpenetration_m", 0) for c in two)
        ends = [c for c in two if (c["recovered"] or c["fell"]) and (c.get("other_recovered") or c.get("other_fell"))]
        line("two characters, one pushed into the other at 40 N*s: both end recovered or fallen, interpenetration <= 2 cm after 0.1 s",
             len(ends) == len(two) and deep <= 0.02,
             "%d of %d end so (the other reacted in %d); deepest %.2f cm" % (
                 len(ends), len(two), sum(bool(c.get("other_reacted")) for c in two), 100 * deep))
    fast = [c for c in world if c.get("max_body_speed", 0) > 20]
    out.append("info the whole world family: %d of %d recovered, %d fell; bodies faster than 20 m/s in %d cases (max %.2f m/s)" % (
        sum(c["recovered"] for c in world), len(world), sum(c["fell"] for c in world), len(fast),
        max(c.get("max_body_speed", 0) for c in world)))
    for name in ("crate", "heightfield", "platform"):
        cs = by(name)
        if not cs:
            continue
        extra = ""
        if name == "crate":
            extra = "; touched in %d" % sum(bool(c.get("shape_touched")) for c in cs)
        if name == "platform":
            extra = "; largest drift on the platform %.2f m" % max(c.get("platform_drift_m", 0) for c in cs)
        out.append("info %s: %d of %d recovered, %d fell%s" % (name, sum(c["recovered"] for c in cs), len(cs),
                                                              sum(c["fell"] for c in cs), extra))


def behaviour_targets(every, line, out):
    """Issue 16: every fall of the stand matrix at 100-200 N*s that came to rest stands again
    (KINEMATIC, upright within 5 deg when handed back) within 4 s of rest in >= 95%, with the
    built-in motion and with a clip; the walk hit at the upper body with 5-20 N*s goes on in every
    case (no whole-body reaction, no fall, the root within 5 cm of the clip's)."""
    for fam, what in (("getup", "the built-in get-up"), ("getup_clip", "a recorded get-up clip")):
        cs = [c for c in every if c.get("family") == fam and c.get("get_up", {}).get("tried")]
        if not cs:
            continue
        ok = [c for c in cs if c["get_up"]["stood"] and c["get_up"]["time_s"] is not None and c["get_up"]["time_s"] <= 4.0
              and c["get_up"]["tilt_deg"] is not None and c["get_up"]["tilt_deg"] <= 5.0]
        times = sorted(c["get_up"]["time_s"] for c in cs if c["get_up"]["time_s"] is not None)
        line("get up with %s: standing (KINEMATIC, upright within 5 deg) within 4 s of rest in >= 95%% of the stand "
             "matrix's falls at 100-200 N*s" % what, len(ok) >= 0.95 * len(cs),
             "%d of %d (%.1f%%); fell again %d; time median %.2f s, max %.2f s" % (
                 len(ok), len(cs), 100.0 * len(ok) / len(cs), sum(c["get_up"]["fell_again"] for c in cs),
                 median(times) if times else -1, times[-1] if times else -1))
    hits = [c for c in every if c.get("family") == "hits"]
    if hits:
        on = [c for c in hits if not c["reacted"] and not c["fell"] and c["hits"]["root_dev_m"] <= 0.05]
        line("upper-body hits of 5-20 N*s at the chest, shoulders and head while walking: the walk goes on (no whole-body "
             "reaction, no fall, root within 5 cm of the clip's) in every case", len(on) == len(hits),
             "%d of %d; root at most %.1f cm from the clip's; upper joints up to %.1f deg from the clip's" % (
                 len(on), len(hits), 100 * max(c["hits"]["root_dev_m"] for c in hits),
                 max(c["hits"]["upper_dev_deg"] for c in hits)))


if __name__ == "__main__":
    main()
