#!/usr/bin/env bash
# The static library (RC_STATIC=ON, for iOS/WebGL-style "__Internal" linking): builds
# libreact_c.a alone into build-static/ and checks it.
#
#   bash scripts/test_static.sh
#
#  1. cmake -DRC_STATIC=ON (no tests, samples or benchmarks), build
#  2. the one archive holds the library's objects and ODE's (nm: rc_world_step and dWorldCreate
#     defined), and nothing of it is a shared library
#  3. tests/install/consumer.c linked with the archive alone plus the documented runtime
#     libraries (the C++ runtime, libm, threads) runs: it pushes the character and steps 1 s;
#     the pkg-config file names those libraries and defines RC_STATIC_LIBRARY
#  4. scripts/test_install.sh build-static: installed, through pkg-config and find_package
#
# The last line is "static: N passed, M failed".
set -uo pipefail
repo="$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)"
cd "$repo"
build="$repo/build-static"
cc="${CC:-cc}"
passed=0
failed=0
check() { # name, then a command
  local name="$1"; shift
  if "$@"; then echo "test_static: ok: $name"; passed=$((passed + 1))
  else echo "test_static: FAILED: $name"; failed=$((failed + 1)); fi
}

configure_and_build() {
  cmake -S . -B "$build" -DCMAKE_BUILD_TYPE=Release -DRC_STATIC=ON -DRC_BUILD_TESTS=OFF \
    -DRC_BUILD_SAMPLES=OFF -DRC_BUILD_BENCH=OFF > "$build/configure.log" 2>&1 ||
    { tail -n 30 "$build/configure.log"; return 1; }
  cmake --build "$build" -j2 > "$build/build.log" 2>&1 || { tail -n 30 "$build/build.log"; return 1; }
}
mkdir -p "$build"
check "cmake -DRC_STATIC=ON and build" configure_and_build
lib="$build/libreact_c.a"

archive_contents() {
  [ -f "$lib" ] || { echo "  $lib not built"; return 1; }
  local syms
  syms="$(nm -g --defined-only "$lib" 2>/dev/null)"
  echo "  $(ar t "$lib" | wc -l) members, $(wc -c < "$lib") bytes"
  grep -qE ' T rc_world_step$' <<< "$syms" || { echo "  rc_world_step not defined"; return 1; }
  grep -qE ' T dWorldCreate$' <<< "$syms" || { echo "  ODE's dWorldCreate not defined: ODE not merged"; return 1; }
  grep -qE ' T dWorldQuickStep$' <<< "$syms" || { echo "  ODE's dWorldQuickStep not defined"; return 1; }
}
check "libreact_c.a holds the library's and ODE's objects" archive_contents

link_alone() {
  local exe="$build/consumer_static"
  "$cc" -std=c11 -I"$repo/include" -o "$exe" "$repo/tests/install/consumer.c" "$lib" \
    -lstdc++ -lm -lpthread || return 1
  # (the output is read whole: grep -q in a pipe under pipefail could end objdump early)
  if grep -qE 'NEEDED.*(react_c|ode)' <<< "$(objdump -p "$exe")"; then echo "  needs a shared react_c or ODE"; return 1; fi
  "$exe"
}
check "a C program linked with the archive (+ -lstdc++ -lm -lpthread) runs a step" link_alone

pc_for_static() { # the pkg-config file names the runtime libraries and RC_STATIC_LIBRARY
  local pc="$build/react_c.pc"
  grep -qE '^Libs: .*-lreact_c .*-lstdc\+\+.* -lm' "$pc" || { echo "  Libs: lacks the runtime libraries"; grep '^Libs' "$pc"; return 1; }
  grep -qE '^Cflags: .*-DRC_STATIC_LIBRARY' "$pc" || { echo "  Cflags: lacks -DRC_STATIC_LIBRARY"; return 1; }
}
check "react_c.pc: Libs name the C++ runtime and libm, Cflags define RC_STATIC_LIBRARY" pc_for_static

if bash "$repo/scripts/test_install.sh" "$build" > "$build/test_install.log" 2>&1; then
  r=0; else r=1; fi
grep -E 'FAILED|^  ' "$build/test_install.log" | cut -c1-300
line="$(tail -n 1 "$build/test_install.log")"
echo "test_static: $line"
p="$(echo "$line" | sed -nE 's/^install: ([0-9]+) passed, ([0-9]+) failed$/\1/p')"
f="$(echo "$line" | sed -nE 's/^install: ([0-9]+) passed, ([0-9]+) failed$/\2/p')"
if [ -z "$p" ]; then failed=$((failed + 1)); else passed=$((passed + p)); failed=$((failed + f)); fi
[ $r = 0 ] || [ "${f:-1}" != 0 ] || failed=$((failed + 1))

echo "static: $passed passed, $failed failed"
[ "$failed" -eq 0 ]
