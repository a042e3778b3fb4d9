#!/usr/bin/env bash
# Regenerates the evaluation report (docs/eval/report.json, report.txt) and the push-matrix
# picture (docs/eval/push_matrix.png) with the default suite of rc_eval, both placements, and
# the game's world report (docs/eval/world.json, world.txt, world_targets.txt: --suite world), the
# default suite with rc_params.stance_hip_balance = 1 (docs/eval/stance_hip_balance.*), and the
# balance reports (docs/eval/balance.*, torque_only.*: --suite balance, default and torque-only), and
# the behaviours' (docs/eval/getup.*, hits.*: --suite getup, --suite hits).
#   bash scripts/eval.sh [BUILD_DIR]      (default: build; builds it first)
set -euo pipefail
repo="$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)"
build="${1:-$repo/build}"
cd "$repo"
cmake -S . -B "$build" -DCMAKE_BUILD_TYPE=Release >/dev/null
cmake --build "$build" -j"$(nproc)" --target rc_eval >/dev/null
mkdir -p docs/eval
"$build/tools/rc_eval" --suite default --placement both --jobs "$(nproc)" \
  --json docs/eval/report.json --txt docs/eval/report.txt > /dev/null
python3 scripts/plot_eval.py docs/eval/report.json docs/eval/push_matrix.png
{ python3 scripts/check_targets.py docs/eval/report.json paper; python3 scripts/check_targets.py docs/eval/report.json capture_point; } > docs/eval/targets.txt
python3 scripts/readme_targets.py README.md docs/eval/targets.txt docs/eval/report.json
# the game's world (family terrain: slopes, stairs, kerbs, walls, a crate, bumps, a moving platform,
# two characters), its tables and its targets
"$build/tools/rc_eval" --suite world --placement both --jobs "$(nproc)" \
  --json docs/eval/world.json --txt docs/eval/world.txt > /dev/null
{ python3 scripts/check_targets.py docs/eval/world.json paper; python3 scripts/check_targets.py docs/eval/world.json capture_point; } > docs/eval/world_targets.txt
# the default suite again with rc_params.stance_hip_balance = 1 (off by default: README, Limits)
"$build/tools/rc_eval" --suite default --placement both --jobs "$(nproc)" --param stance_hip_balance=1 \
  --json docs/eval/stance_hip_balance.json --txt docs/eval/stance_hip_balance.txt > /dev/null
{ python3 scripts/check_targets.py docs/eval/stance_hip_balance.json paper; python3 scripts/check_targets.py docs/eval/stance_hip_balance.json capture_point; } > docs/eval/stance_hip_balance_targets.txt
# honest balance (issue 15): the balance suite (the stand matrix and family walk20) in the default
# mode and with rc_params.torque_only, that mode's targets, the README's tables; RC_EVAL_SWEEP=1 also
# reruns the helper sweep (scripts/helper_sweep.py, about 7 minutes) and redraws docs/figures/helpers.png
"$build/tools/rc_eval" --suite balance --placement both --jobs "$(nproc)" \
  --json docs/eval/balance.json --txt docs/eval/balance.txt > /dev/null
"$build/tools/rc_eval" --suite balance --placement both --jobs "$(nproc)" --param torque_only=1 \
  --json docs/eval/torque_only.json --txt docs/eval/torque_only.txt > /dev/null
{ python3 scripts/check_targets.py docs/eval/torque_only.json paper; python3 scripts/check_targets.py docs/eval/torque_only.json capture_point; } > docs/eval/torque_only_targets.txt
if [ "${RC_EVAL_SWEEP:-0}" = 1 ]; then python3 scripts/helper_sweep.py --build "$build" --jobs "$(nproc)"; fi
python3 scripts/readme_balance.py README.md docs/eval
# falls with and without the protective arms (issue 16): the stand matrix with protective_arms 0, the
# head's impact speed and hands-first against the default report's falls
"$build/tools/rc_eval" --suite stand --placement both --jobs "$(nproc)" --param protective_arms=0 \
  --json docs/eval/falls_no_arms.json --txt /dev/null > /dev/null
python3 scripts/falls_table.py docs/eval/report.json docs/eval/falls_no_arms.json --write-readme README.md > docs/eval/falls.txt
# getting up and upper-body hits (issue 16): every fall of the stand matrix at 100-200 N*s gets up
# with the built-in motion and with a recorded clip (written beside the report); the walk hit at the
# upper body with and without rc_params.upper_body_hits; their targets and the README's tables
"$build/tools/rc_eval" --suite getup --placement both --jobs "$(nproc)" --getup-bvh docs/eval \
  --json docs/eval/getup.json --txt docs/eval/getup.txt > /dev/null
"$build/tools/rc_eval" --suite hits --placement both --jobs "$(nproc)" \
  --json docs/eval/hits.json --txt docs/eval/hits.txt > /dev/null
"$build/tools/rc_eval" --suite hits --placement paper --jobs "$(nproc)" --param upper_body_hits=0 \
  --json docs/eval/hits_no_upper.json --txt /dev/null > /dev/null
{ for r in getup hits; do python3 scripts/check_targets.py docs/eval/$r.json paper; python3 scripts/check_targets.py docs/eval/$r.json capture_point; done; } > docs/eval/behaviour_targets.txt
python3 scripts/readme_behaviours.py docs/eval --write-readme README.md > /dev/null
echo "wrote docs/eval/report.json, report.txt, push_matrix.png, targets.txt, world.json, world.txt, world_targets.txt, balance.json, balance.txt, torque_only.json, torque_only.txt, torque_only_targets.txt, falls_no_arms.json, falls.txt, getup.json, getup.txt, getup_clip_face_up.bvh, getup_clip_face_down.bvh, hits.json, hits.txt, hits_no_upper.json, behaviour_targets.txt"
