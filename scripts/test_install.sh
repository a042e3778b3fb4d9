#!/usr/bin/env bash
# Installs a built react_c into a temporary prefix and uses it from outside the project, as a
# user would:
#
#   bash scripts/test_install.sh BUILD_DIR      (e.g. build, or build-static for RC_STATIC=ON)
#
#  1. cmake --install BUILD_DIR --prefix P: header, library, CMake package, pkg-config file, and
#     LICENSE and THIRD_PARTY_NOTICES in P/share/doc/react_c (the notices carry ODE's
#     LICENSE-BSD.TXT as the source tree has it)
#  2. PKG_CONFIG_PATH=P/lib/pkgconfig pkg-config --cflags --libs react_c names P, and
#     tests/install/consumer.c compiled with those flags links and runs (pushes, steps 1 s)
#  3. the prefix moved elsewhere: pkg-config names the new place, and the program builds again
#  4. find_package(react_c) from the tiny CMake project tests/install/CMakeLists.txt, with
#     CMAKE_PREFIX_PATH at the moved prefix, builds the same program, which runs
#
# Everything goes to BUILD_DIR/install-test/. The last line is "install: N passed, M failed".
set -uo pipefail
if [ $# -ne 1 ]; then echo "usage: bash scripts/test_install.sh BUILD_DIR" >&2; exit 2; fi
repo="$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)"
build="$(cd "$1" 2>/dev/null && pwd)" || { echo "test_install: no build directory '$1'" >&2; exit 2; }
out="$build/install-test"
rm -rf "$out"
mkdir -p "$out"
cc="${CC:-cc}"

passed=0
failed=0
check() { # name, then a command
  local name="$1"; shift
  if "$@"; then echo "test_install: ok: $name"; passed=$((passed + 1))
  else echo "test_install: FAILED: $name"; failed=$((failed + 1)); fi
}

P="$out/prefix"
check "cmake --install --prefix $P" cmake --install "$build" --prefix "$P" > "$out/install.log"
pc="$(find "$P" -name react_c.pc -path '*/pkgconfig/*' | head -n 1)"
static=0
if ls "$P"/lib*/libreact_c.a >/dev/null 2>&1; then static=1; fi
echo "test_install: $( [ $static = 1 ] && echo static || echo shared ) library; pkg-config file ${pc#$P/}"

installed_files() {
  local ok=0 f
  for f in include/react_c.h include/react_c_motion.h share/doc/react_c/LICENSE \
           share/doc/react_c/THIRD_PARTY_NOTICES; do
    [ -s "$P/$f" ] || { echo "  missing: $f"; ok=1; }
  done
  [ -n "$pc" ] || { echo "  no react_c.pc"; ok=1; }
  ls "$P"/lib*/cmake/react_c/react_c-config.cmake >/dev/null 2>&1 || { echo "  no react_c-config.cmake"; ok=1; }
  return $ok
}
check "installed: headers, library package files, LICENSE, THIRD_PARTY_NOTICES" installed_files

notices_carry_ode_licence() {
  local ode
  ode="$(sed -n 's/^RC_ODE_SOURCE_DIR:PATH=//p' "$build/CMakeCache.txt")"
  [ -f "$ode/LICENSE-BSD.TXT" ] || { echo "  ODE source not found from $build/CMakeCache.txt"; return 1; }
  python3 - "$ode/LICENSE-BSD.TXT" "$P/share/doc/react_c/THIRD_PARTY_NOTICES" <<'PY'
import sys
lic, notices = (open(p, encoding="utf-8").read() for p in sys.argv[1:])
sys.exit(0 if lic.strip() in notices else 1)
PY
}
check "THIRD_PARTY_NOTICES holds ODE's LICENSE-BSD.TXT verbatim" notices_carry_ode_licence

# 2. pkg-config: the flags name the prefix, and a program builds with them alone
pkg_flags() { # prefix: pkg-config's flags for an install at that prefix
  PKG_CONFIG_PATH="$(dirname "$(find "$1" -name react_c.pc | head -n 1)")" pkg-config --cflags --libs react_c
}
flags_name_prefix() { # prefix
  local prefix="$1" flags f dir real want_inc want_lib ok=0
  flags="$(pkg_flags "$prefix")" || { echo "  pkg-config failed"; return 1; }
  echo "  pkg-config --cflags --libs react_c: $flags"
  want_inc="$(realpath "$prefix/include")"
  want_lib="$(realpath "$(dirname "$(find "$prefix" -name 'libreact_c.*' | head -n 1)")")"
  for f in $flags; do
    case "$f" in
      -I*|-L*)
        dir="${f:2}"
        case "$dir" in "$prefix"/*) ;; *) echo "  $f is not under $prefix"; ok=1 ;; esac
        real="$(realpath "$dir" 2>/dev/null)" || { echo "  $dir does not exist"; ok=1; continue; }
        if [ "${f:0:2}" = -I ] && [ "$real" != "$want_inc" ]; then echo "  $f is not $want_inc"; ok=1; fi
        if [ "${f:0:2}" = -L ] && [ "$real" != "$want_lib" ]; then echo "  $f is not $want_lib"; ok=1; fi ;;
    esac
  done
  grep -q -- '-I' <<< "$flags" && grep -q -- '-L' <<< "$flags" && grep -q -- '-lreact_c' <<< "$flags" ||
    { echo "  -I, -L or -lreact_c missing"; ok=1; }
  return $ok
}
build_and_run_with_pkg_config() { # prefix, output name
  local prefix="$1" exe="$out/$2" libdir
  # shellcheck disable=SC2046
  "$cc" -std=c11 -o "$exe" "$repo/tests/install/consumer.c" $(pkg_flags "$prefix") -lm || return 1
  libdir="$(dirname "$(find "$prefix" -name 'libreact_c.*' | head -n 1)")"
  if [ $static = 1 ]; then
    if grep -q 'NEEDED.*libreact_c' <<< "$(objdump -p "$exe")"; then echo "  linked to a shared react_c"; return 1; fi
    "$exe"
  else
    LD_LIBRARY_PATH="$libdir" "$exe"
  fi
}
check "pkg-config flags name the prefix $P" flags_name_prefix "$P"
check "a program built with pkg-config's flags runs" build_and_run_with_pkg_config "$P" consumer_pc

# 3. relocated
P2="$out/moved/elsewhere"
mkdir -p "$(dirname "$P2")"
mv "$P" "$P2"
check "after moving the prefix, pkg-config names the new place" flags_name_prefix "$P2"
check "after moving the prefix, the program builds and runs" build_and_run_with_pkg_config "$P2" consumer_moved

# 4. find_package
find_package_consumer() {
  cmake -S "$repo/tests/install" -B "$out/cmake-consumer" -DCMAKE_PREFIX_PATH="$P2" \
    -DCMAKE_BUILD_TYPE=Release > "$out/cmake-consumer.log" 2>&1 &&
    cmake --build "$out/cmake-consumer" >> "$out/cmake-consumer.log" 2>&1 ||
    { tail -n 20 "$out/cmake-consumer.log"; return 1; }
  grep -q "react_c_DIR:PATH=$P2/" "$out/cmake-consumer/CMakeCache.txt" ||
    { echo "  react_c was not found in $P2"; return 1; }
  "$out/cmake-consumer/consumer"
}
check "find_package(react_c) from a CMake project, and its program runs" find_package_consumer

echo "install: $passed passed, $failed failed"
[ "$failed" -eq 0 ]
