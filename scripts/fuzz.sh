#!/usr/bin/env bash
# Builds and runs the libFuzzer targets in fuzz/ (fuzz/README.md says what each one checks).
#
#   bash scripts/fuzz.sh --smoke              CI: the regression inputs, then 45 s per target
#   bash scripts/fuzz.sh --minutes 60         a long run: 60 min per target, one after the other
#
# Options:
#   --smoke             short run for CI (default 45 s per target, RC_FUZZ_SMOKE_SECONDS overrides)
#   --minutes M | --seconds S   time per target (long run; default 60 minutes)
#   --target NAME       bvh or api (repeat for both; default both)
#   --parallel          run the targets at the same time (one process each) instead of in turn
#   --tree DIR          fuzz another react_c checkout (e.g. an old commit; nothing is written there)
#   --build DIR         build directory (default build-fuzz; build-*/ is git-ignored)
#
# A finding (crash, sanitizer report, broken promise, leak, timeout, out-of-memory) is saved in
# BUILD/findings/TARGET/; the smoke run stops at the first, a long run (libFuzzer's fork mode)
# records it and goes on fuzzing until its time is up, then runs each saved input again and
# prints the distinct causes. The corpus that grows is BUILD/corpus/TARGET (kept between runs); the committed
# seeds (fuzz/corpus/TARGET), the regression inputs (fuzz/regressions/TARGET) and, for bvh, the
# full CMU clips of data/mocap/cmu (behind a control prefix) are read, never written.
# Each target prints "fuzz TARGET: N executions in S s, F findings"; the last line is
# "fuzz: N passed, M failed" (a target passes with no finding). Exit 1 on any finding.
# Needs clang-14 and libclang-rt-14-dev (installed here when missing) and the ODE source cache
# of scripts/setup.sh (RC_DEPS_DIR).
set -uo pipefail
repo="$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)"
tree="$repo"
build="$repo/build-fuzz"
smoke=0
seconds=3600
targets=()
parallel=0
while [ $# -gt 0 ]; do
  case "$1" in
    --smoke) smoke=1; seconds="${RC_FUZZ_SMOKE_SECONDS:-45}" ;;
    --minutes) seconds=$(( $2 * 60 )); shift ;;
    --seconds) seconds="$2"; shift ;;
    --target) targets+=("$2"); shift ;;
    --parallel) parallel=1 ;;
    --tree) tree="$(cd "$2" && pwd)"; shift ;;
    --build) build="$2"; shift ;;
    -h|--help) sed -n '2,26p' "${BASH_SOURCE[0]}"; exit 0 ;;
    *) echo "fuzz.sh: unknown option $1" >&2; exit 2 ;;
  esac
  shift
done
[ ${#targets[@]} -gt 0 ] || targets=(bvh api)
mkdir -p "$build"
build="$(cd "$build" && pwd)"

# clang and libFuzzer
if ! command -v clang-14 >/dev/null || ! ls /usr/lib/llvm-14/lib/clang/*/lib/linux/libclang_rt.fuzzer-x86_64.a >/dev/null 2>&1; then
  echo "fuzz.sh: installing clang-14 and libclang-rt-14-dev"
  SUDO=""; [ "$(id -u)" != 0 ] && command -v sudo >/dev/null && SUDO=sudo
  $SUDO apt-get update -qq && DEBIAN_FRONTEND=noninteractive $SUDO apt-get install -y -qq --no-install-recommends \
    clang-14 libclang-rt-14-dev >/dev/null || { echo "fuzz.sh: could not install clang-14" >&2; exit 1; }
fi

echo "== fuzz: building $tree into $build"
if ! { cmake -S "$repo/fuzz" -B "$build" -DCMAKE_C_COMPILER=clang-14 -DCMAKE_CXX_COMPILER=clang++-14 \
         -DRC_FUZZ_TREE="$tree" -DRC_FUZZ_DATA_DIR="$repo/data" > "$build/configure.log" 2>&1 &&
       cmake --build "$build" -j2 > "$build/build.log" 2>&1; }; then
  tail -n 30 "$build/configure.log" "$build/build.log"
  echo "fuzz: 0 passed, ${#targets[@]} failed"
  exit 1
fi

# bvh seeds made at run time from the CMU clips, cut to their first 40 frames (about 20 KB: whole
# clips of 250 KB made the fuzzer 20 times slower): the 16 control bytes (defaults; CMU scale and
# first frame 1) and the clip
rm -rf "$build/seeds"
mkdir -p "$build/seeds/bvh" "$build/seeds/api"
clip40() { awk 'BEGIN { n = -1 } /^Frames:/ { print "Frames: 40"; next } n >= 0 { if (n++ >= 40) exit } /^Frame Time:/ { n = 0 } { print }' "$1"; }
for clip in "$repo"/data/mocap/cmu/*.bvh; do
  [ -f "$clip" ] || continue
  name="$(basename "$clip" .bvh)"
  { head -c 16 /dev/zero; clip40 "$clip"; } > "$build/seeds/bvh/$name-40f-default"
  { printf '\x80\x01\x01\x00\x00\x00\x00\x00\x05\xff\x81\x00\x00\x00\x00\x00'; clip40 "$clip"; } > "$build/seeds/bvh/$name-40f-cmu"
done

# libFuzzer options per target: the API programs step physics (slower), the BVH inputs may be
# whole clips
opts_for() {
  case "$1" in
    bvh) echo "-timeout=20 -rss_limit_mb=2560 -max_len=32768" ;;
    api) echo "-timeout=30 -rss_limit_mb=2560 -max_len=4096" ;;
  esac
}

run_target() { # target -> prints the summary line, returns 1 on a finding
  local t="$1" bin="$build/fuzz_$1"
  local corpus="$build/corpus/$t" findings="$build/findings/$t" logs="$build/logs/$t"
  mkdir -p "$corpus" "$findings" "$logs"
  [ $smoke = 1 ] && { rm -rf "$corpus"; mkdir -p "$corpus"; }
  local regress=() seeds=("$repo/fuzz/corpus/$t" "$build/seeds/$t")
  if [ -d "$repo/fuzz/regressions/$t" ]; then
    for f in "$repo/fuzz/regressions/$t"/*; do [ -f "$f" ] && regress+=("$f"); done
    seeds+=("$repo/fuzz/regressions/$t")
  fi
  local bad=0 execs=0 start now elapsed
  # 1. every regression input once
  if [ ${#regress[@]} -gt 0 ]; then
    if "$bin" $(opts_for "$t") -artifact_prefix="$findings/" "${regress[@]}" > "$logs/regressions.log" 2>&1; then
      echo "fuzz $t: ${#regress[@]} regression inputs pass"
    else
      echo "fuzz $t: a regression input fails (log: $logs/regressions.log)"
      grep -E "ERROR: |SUMMARY: |promise broken|Running: " "$logs/regressions.log" | head -n 10
      bad=$((bad + 1))
    fi
  fi
  # 2. fuzzing for the time given. The smoke run stops at the first finding; a long run uses
  # libFuzzer's fork mode, which records a finding and goes on fuzzing
  start=$(date +%s)
  touch "$logs/.start"
  local log="$logs/run.log" rc
  if [ $smoke = 1 ]; then
    "$bin" $(opts_for "$t") -max_total_time="$seconds" -print_final_stats=1 -artifact_prefix="$findings/" \
      "$corpus" "${seeds[@]}" > "$log" 2>&1
    rc=$?
    execs=$(grep -oE 'stat::number_of_executed_units: [0-9]+' "$log" | grep -oE '[0-9]+$' | tail -n 1)
    [ -n "$execs" ] || execs=$(grep -oE '^#[0-9]+' "$log" | tail -n 1 | tr -d '#')
    if [ $rc -ne 0 ]; then
      bad=$((bad + 1))
      echo "fuzz $t: a finding (log: $log):"
      grep -E "ERROR: |SUMMARY: |promise broken|Test unit written|runtime error" "$log" | head -n 6 | sed 's/^/  /'
    fi
  else
    "$bin" $(opts_for "$t") -max_total_time="$seconds" -fork=1 -ignore_crashes=1 -ignore_timeouts=1 -ignore_ooms=1 \
      -artifact_prefix="$findings/" "$corpus" "${seeds[@]}" > "$log" 2>&1
    execs=$(grep -oE '^#[0-9]+:' "$log" | tail -n 1 | tr -d '#:')
    now=$(date +%s)
    elapsed=$(( now - start ))
    # every input saved in this run, run again to say what it found (one line per distinct cause:
    # the broken promise, the sanitizer's error, or for a signal (an abort, a SEGV) the first
    # frame of the library or ODE under it)
    local f out key
    : > "$logs/findings.txt"
    for f in $(find "$findings" -type f -newer "$logs/.start" \( -name "crash-*" -o -name "leak-*" -o -name "timeout-*" -o -name "oom-*" \) 2>/dev/null); do
      bad=$((bad + 1))
      out="$(timeout 120 "$bin" $(opts_for "$t") "$f" 2>&1)"
      key="$(grep -m1 -oE "promise broken at [^ ]+ .*|ERROR: (AddressSanitizer|LeakSanitizer): [a-z-]+|runtime error: .*" <<< "$out" | cut -c1-200)"
      if [ -z "$key" ] && grep -qE "ERROR: libFuzzer: [a-z-]+" <<< "$out"; then
        key="$(grep -m1 -oE "ERROR: libFuzzer: [a-z-]+ [a-z]+" <<< "$out") in $(grep -oE " in (d[A-Z]|rc_|dx)[A-Za-z0-9_]*" <<< "$out" | head -n 4 | sed 's/^ in //' | paste -sd '<' -)"
      fi
      echo "${key:-no longer reproduces (timeout or flaky)} | $(basename "$f")" >> "$logs/findings.txt"
    done
    if [ $bad -gt 0 ]; then
      echo "fuzz $t: $bad inputs saved in $findings, by cause (count | cause | one input):"
      sed 's/ [|] /\t/' "$logs/findings.txt" | sort | awk -F'\t' '{ n[$1]++; ex[$1] = $2 } END { for (k in n) printf "  %5d | %s | %s\n", n[k], k, ex[k] }' | sort -rn
    fi
  fi
  execs=${execs:-0}
  [ $smoke = 1 ] && elapsed=$(( $(date +%s) - start ))
  echo "fuzz $t: $execs executions in $elapsed s, $bad findings (corpus $(ls "$corpus" | wc -l) inputs)"
  [ $bad -eq 0 ]
}

passed=0
failed=0
if [ $parallel = 1 ]; then
  pids=()
  for t in "${targets[@]}"; do run_target "$t" > "$build/summary-$t.txt" 2>&1 & pids+=($!); done
  for i in "${!targets[@]}"; do
    if wait "${pids[$i]}"; then passed=$((passed + 1)); else failed=$((failed + 1)); fi
    cat "$build/summary-${targets[$i]}.txt"
  done
else
  for t in "${targets[@]}"; do
    echo "== fuzz $t for $seconds s"
    if run_target "$t"; then passed=$((passed + 1)); else failed=$((failed + 1)); fi
  done
fi
echo "fuzz: $passed passed, $failed failed"
[ $failed -eq 0 ]
