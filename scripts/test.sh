#!/usr/bin/env bash
# Quick start 2: installs what is missing, builds everything, and runs every test suite:
# CTest (C), then pytest (Python) and the C# tests under Mono, then the samples; then the
# platform builds: the installed package (pkg-config, find_package), the static library, the
# Linux release library for the glibc baseline (zig) and the Windows DLL with its C tests under
# wine (RC_NO_PLATFORMS=1 skips the static, release and Windows builds); then CTest and pytest
# under ASan+UBSan and the threaded tests under TSan (scripts/check_sanitizers.sh), and 30 s of
# fuzzing per fuzz target (scripts/fuzz.sh --smoke). Each part's wall and CPU time is printed
# ("== time PART: ...").
set -euo pipefail
repo="$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)"
cd "$repo"
status=0
part() { # name, then a command; a failing command fails the run at the end
  local name="$1"; shift
  local TIMEFORMAT="== time $name: %0R s wall, %0U s user, %0S s sys"
  time { "$@" || status=1; }
}
ctest_build() { (cd build && ctest --output-on-failure -j"$(nproc)"); }
build_everyday() {
  cmake -S . -B build -DCMAKE_BUILD_TYPE=Release -DRC_WERROR=ON >/dev/null &&
    cmake --build build -j"$(nproc)"
}
part setup bash scripts/setup.sh
[ $status = 0 ] || exit 1
part build build_everyday
[ $status = 0 ] || exit 1
echo "== CTest"
part ctest ctest_build
if [ -f scripts/test_bindings.sh ]; then
  echo "== bindings and samples"
  part bindings bash scripts/test_bindings.sh build
fi
echo "== installed package (pkg-config, find_package)"
part install bash scripts/test_install.sh build
if [ "${RC_NO_PLATFORMS:-0}" != 1 ]; then
  echo "== static library (RC_STATIC=ON)"
  part static bash scripts/test_static.sh
  echo "== Linux release library (glibc baseline, zig)"
  part release bash scripts/build_release.sh
  echo "== Windows DLL (MinGW-w64; C tests under wine)"
  part windows bash scripts/test_windows.sh
  echo "== Unity package (the release .so and the DLL, both required)"
  part package bash scripts/package_release.sh
fi
# The checks that stay in the project: the suites under ASan+UBSan and TSan, and a short fuzzing
# run of each fuzz target (fuzz/README.md). RC_SKIP_SANITIZERS=1 / RC_SKIP_FUZZ=1 skip them.
if [ "${RC_SKIP_SANITIZERS:-0}" != 1 ]; then
  echo "== sanitizers"
  part sanitizers bash scripts/check_sanitizers.sh
fi
if [ "${RC_SKIP_FUZZ:-0}" != 1 ]; then
  echo "== fuzz smoke"
  part fuzz env RC_FUZZ_SMOKE_SECONDS="${RC_FUZZ_SMOKE_SECONDS:-30}" bash scripts/fuzz.sh --smoke --parallel
fi
exit $status
