#!/usr/bin/env bash
# The Linux library that players get: libreact_c.so for x86_64 that loads on glibc 2.17 and
# newer (the release baseline), built with zig (cmake/toolchains/zig-x86_64-linux-gnu.2.17.cmake)
# into build-release/, then checked and tested:
#
#   bash scripts/build_release.sh [--bindings]
#
#  1. scripts/setup.sh --zig (zig from the Python package ziglang, pinned there)
#  2. cmake with the zig toolchain, build: the library, ODE inside it, and the C tests
#  3. objdump -T on build-release/libreact_c.so: no GLIBC_ version above 2.17, no GLIBCXX_,
#     CXXABI_ or GCC_ version, nothing needed but glibc's own libraries (cmake/check_glibc.cmake)
#  4. CTest on this build: every C test against the release library itself (glibc_baseline and
#     exported_symbols among them)
#  5. with --bindings: scripts/test_bindings.sh build-release, the Python and C# tests and
#     samples against it (left out of scripts/test.sh for CI's time; about a minute more)
#
# The packaged Linux binary is build-release/libreact_c.so. The last line is
# "release: N passed, M failed".
set -uo pipefail
repo="$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)"
cd "$repo"
build="$repo/build-release"
baseline=2.17
bindings=0
for arg in "$@"; do
  case "$arg" in
    --bindings) bindings=1 ;;
    *) echo "usage: bash scripts/build_release.sh [--bindings]" >&2; exit 2 ;;
  esac
done
bash scripts/setup.sh --zig || exit 1
# the zig executable itself for the compiler wrappers (cmake/toolchains/zig/run), rather than
# starting Python for every compile
if [ -z "${RC_ZIG:-}" ]; then
  RC_ZIG="$("${PYTHON:-python3}" -c 'import os, ziglang; print(os.path.join(os.path.dirname(ziglang.__file__), "zig"))')"
  [ -x "$RC_ZIG" ] && export RC_ZIG || unset RC_ZIG
fi
# zig keeps the C++ runtime it builds for the target in its cache (the first build takes longest)
export ZIG_GLOBAL_CACHE_DIR="${ZIG_GLOBAL_CACHE_DIR:-${XDG_CACHE_HOME:-${HOME:-$build}/.cache}/zig}"
passed=0
failed=0
check() { # name, then a command
  local name="$1"; shift
  if "$@"; then echo "build_release: ok: $name"; passed=$((passed + 1))
  else echo "build_release: FAILED: $name"; failed=$((failed + 1)); fi
}

configure_and_build() {
  mkdir -p "$build"
  cmake -S . -B "$build" -DCMAKE_BUILD_TYPE=Release -DRC_WERROR=ON \
    -DCMAKE_TOOLCHAIN_FILE="$repo/cmake/toolchains/zig-x86_64-linux-gnu.$baseline.cmake" \
    -DRC_BUILD_SAMPLES=OFF -DRC_BUILD_BENCH=OFF > "$build/configure.log" 2>&1 ||
    { tail -n 30 "$build/configure.log"; return 1; }
  cmake --build "$build" -j2 > "$build/build.log" 2>&1 || { grep -E 'error' "$build/build.log" | head -n 20; tail -n 20 "$build/build.log"; return 1; }
}
check "zig build for glibc $baseline" configure_and_build
lib="$build/libreact_c.so"

glibc_check() {
  [ -f "$lib" ] || { echo "  $lib not built"; return 1; }
  echo "  symbol versions the library asks for (objdump -T):"
  objdump -T "$lib" | grep -oE '\((GLIBC|GLIBCXX|CXXABI|GCC)[A-Z]*_[0-9.]+\)' | sort -V | uniq -c | sed 's/^/   /'
  echo "  needed: $(objdump -p "$lib" | awk '/NEEDED/ { printf "%s ", $2 }')"
  cmake -DLIB="$lib" -DBASELINE=$baseline -P cmake/check_glibc.cmake
}
check "objdump -T: glibc $baseline baseline, no libstdc++/libgcc_s" glibc_check

echo "== CTest on the release build"
if [ -f "$lib" ]; then
  (cd "$build" && ctest --output-on-failure -j2) > "$build/ctest.log" 2>&1
  grep -E 'Failed|\*\*\*|tests passed' "$build/ctest.log"
  line="$(grep -E '[0-9]+% tests passed, [0-9]+ tests? failed out of [0-9]+' "$build/ctest.log" | tail -n 1)"
  total="$(echo "$line" | sed -nE 's/.* out of ([0-9]+)$/\1/p')"
  nfail="$(echo "$line" | sed -nE 's/.*, ([0-9]+) tests? failed.*/\1/p')"
  if [ -n "$total" ] && [ "$total" -gt 0 ]; then
    passed=$((passed + total - nfail)); failed=$((failed + nfail))
  else
    echo "build_release: FAILED: CTest ran no test (see $build/ctest.log)"; failed=$((failed + 1))
  fi
fi

if [ $bindings = 1 ] && [ -f "$lib" ]; then
  echo "== the bindings against the release library"
  bash scripts/test_bindings.sh "$build" > "$build/test_bindings.log" 2>&1
  grep -E 'FAILED|^FAIL' "$build/test_bindings.log" | cut -c1-300
  line="$(tail -n 1 "$build/test_bindings.log")"
  echo "  $line"
  p="$(echo "$line" | sed -nE 's/^bindings: ([0-9]+) passed, ([0-9]+) failed$/\1/p')"
  f="$(echo "$line" | sed -nE 's/^bindings: ([0-9]+) passed, ([0-9]+) failed$/\2/p')"
  if [ -n "$p" ] && [ "$p" -gt 0 ]; then passed=$((passed + p)); failed=$((failed + f))
  else echo "build_release: FAILED: the bindings' tests (see $build/test_bindings.log)"; failed=$((failed + 1)); fi
fi

echo "release: $passed passed, $failed failed"
[ "$failed" -eq 0 ]
