#!/usr/bin/env bash
# Runs the crowd and the bindings-loop benchmarks and writes their results:
#
#   bash scripts/bench.sh [BUILD_DIR]        (default: build; configured Release if it is new)
#
#  1. builds libreact_c, bench_crowd and bench_loop in BUILD_DIR (configures it, Release, if it
#     has no CMakeCache.txt; an up-to-date build is a no-op)
#  2. bench/results/crowd.txt: build/bench/bench_crowd (phases, worker counts, heap; read
#     bench/bench_crowd.c), about 3 minutes
#  3. bench/results/loop.txt: the step + get-pose loop of 100 KINEMATIC characters through C
#     (bench_loop), Python (bench/bench_loop.py with bindings/python) and C# (bench/BenchLoop.cs,
#     mcs + mono), two rounds in turn (C, Python, C#, C, Python, C#), and the bindings' ratios to
#     C from the faster round of each (scripts/bench_table.py --loop-ratios); C# is left out,
#     saying so, without mcs or mono
#  4. prints the markdown tables (scripts/bench_table.py; --write-readme README.md puts them into
#     README.md's bench block)
#
# Environment: BENCH_SCALE (bench_crowd --scale, default 1), BENCH_LOOP_FRAMES (default 240).
# Run it on a quiet machine, e.g. under `nice -n 10` when others share it; times are CPU and wall,
# and ratios between rows of one run are what they are for. Exit: 0, 1 when a benchmark failed, 2
# on bad arguments.
set -uo pipefail

usage() { echo "usage: bash scripts/bench.sh [BUILD_DIR]" >&2; exit 2; }
[ $# -le 1 ] || usage
case "${1:-}" in -*) usage ;; esac
repo="$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)"
build="${1:-build}"
scale="${BENCH_SCALE:-1}"
frames="${BENCH_LOOP_FRAMES:-240}"
py="${PYTHON:-python3}"
results="$repo/bench/results"
mkdir -p "$results"

# 1. build -------------------------------------------------------------------------------------
if [ ! -f "$build/CMakeCache.txt" ]; then
  echo "== configuring $build (Release)"
  cmake -S "$repo" -B "$build" -DCMAKE_BUILD_TYPE=Release > /dev/null || exit 1
fi
build="$(cd "$build" && pwd)"
btype="$(sed -n 's/^CMAKE_BUILD_TYPE:[A-Z]*=//p' "$build/CMakeCache.txt")"
[ "$btype" = "Release" ] || echo "bench: warning: $build is a '$btype' build, not Release" >&2
echo "== building react_c, bench_crowd, bench_loop in $build"
cmake --build "$build" -j2 --target react_c bench_crowd bench_loop > "$build/bench_build.log" 2>&1 ||
  { tail -n 30 "$build/bench_build.log"; exit 1; }
case "$(uname -s)" in Darwin) libname=libreact_c.dylib ;; *) libname=libreact_c.so ;; esac
lib="$build/$libname"

cpu="$(sed -n 's/^model name[[:space:]]*: //p' /proc/cpuinfo 2>/dev/null | head -n 1)"
rev="$(git -C "$repo" rev-parse --short HEAD 2>/dev/null || echo '?')"
git -C "$repo" diff --quiet HEAD -- src include bench 2>/dev/null || rev="$rev + uncommitted changes"
started="$(date -u '+%Y-%m-%d %H:%M:%S UTC')"
header() { # the header of a results file
  echo "# command: scripts/bench.sh $*"
  echo "# date: started $started, this file written $(date -u '+%H:%M:%S UTC')"
  echo "# machine: $(uname -m); cpu: ${cpu:-?}; $(getconf _NPROCESSORS_ONLN 2>/dev/null || echo '?') cpus online; load average $(cut -d' ' -f1-3 /proc/loadavg 2>/dev/null)"
  echo "# source: git $rev; build: $build ($btype)"
}
status=0

# 2. the crowd ---------------------------------------------------------------------------------
echo "== bench_crowd (--scale $scale)"
tmp="$(mktemp)"
trap 'rm -f "$tmp" "$tmp.loop"' EXIT
"$build/bench/bench_crowd" --scale "$scale" --clip "$repo/data/mocap/cmu/35_01.bvh" "$results/crowd.txt" || status=1
{ header "$@"; cat "$results/crowd.txt"; } > "$tmp" && cp "$tmp" "$results/crowd.txt"
echo "== wrote $results/crowd.txt"

# 3. the bindings loop ----------------------------------------------------------------------------
echo "== bindings loop: 100 KINEMATIC characters, $frames frames, C / Python / C#, two rounds"
cs_dir="$build/bench_loop_cs"
have_cs=0
if command -v mcs > /dev/null && command -v mono > /dev/null; then
  mkdir -p "$cs_dir"
  cp "$lib" "$cs_dir/"
  if mcs -nologo -optimize+ -warnaserror+ -out:"$cs_dir/BenchLoop.exe" "$repo/bench/BenchLoop.cs" \
       "$repo/bindings/csharp/ReactC.Native.cs" "$repo/bindings/csharp/ReactC.cs"; then
    have_cs=1
  else
    echo "bench: compiling bench/BenchLoop.cs failed" >&2; status=1
  fi
fi
: > "$tmp.loop"
for round in 1 2; do
  "$build/bench/bench_loop" --frames "$frames" >> "$tmp.loop" || status=1
  REACT_C_LIBRARY="$lib" "$py" "$repo/bench/bench_loop.py" --frames "$frames" >> "$tmp.loop" || status=1
  if [ $have_cs = 1 ]; then
    ( cd "$cs_dir" && LD_LIBRARY_PATH="$build${LD_LIBRARY_PATH:+:$LD_LIBRARY_PATH}" mono BenchLoop.exe --frames "$frames" ) >> "$tmp.loop" || status=1
  fi
done
[ $have_cs = 1 ] || echo "# C#: not run (mcs or mono not installed)" >> "$tmp.loop"
{
  header "$@"
  echo "# the loop: bench/bench_loop.c (C), bench/bench_loop.py (Python), bench/BenchLoop.cs (C#, mono); rounds in turn"
  grep '^#' "$tmp.loop" | sort -u
  echo "binding variant characters frames us_per_frame_wall us_per_frame_cpu us_calls_per_frame checksum"
  grep -v '^#' "$tmp.loop"
  echo
  "$py" "$repo/scripts/bench_table.py" --loop-ratios "$tmp.loop" || status=1
} > "$results/loop.txt"
cat "$results/loop.txt" | sed -n '/^\[ratios\]/,$p'
echo "== wrote $results/loop.txt"

# 4. markdown --------------------------------------------------------------------------------------
echo "== markdown (scripts/bench_table.py)"
"$py" "$repo/scripts/bench_table.py" --crowd "$results/crowd.txt" --loop "$results/loop.txt" || status=1
exit $status
