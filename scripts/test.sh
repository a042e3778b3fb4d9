#!/usr/bin/env bash
# Quick start 2: installs what is missing, builds everything, and runs every test suite:
# CTest (C), then pytest (Python) and the C# tests under Mono, then the samples; then the
# platform builds: the installed package (pkg-config, find_package), the static library, the
# Linux release library for the glibc baseline (zig) and the Windows DLL with its C tests under
# wine. RC_NO_PLATFORMS=1 skips the static, release and Windows builds (the slow part).
set -euo pipefail
repo="$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)"
cd "$repo"
times=()
part_start=$SECONDS
part_done() { times+=("$1 $((SECONDS - part_start)) s"); part_start=$SECONDS; }
bash scripts/setup.sh
part_done setup
cmake -S . -B build -DCMAKE_BUILD_TYPE=Release -DRC_WERROR=ON >/dev/null
cmake --build build -j"$(nproc)"
part_done build
status=0
echo "== CTest"
(cd build && ctest --output-on-failure -j"$(nproc)") || status=1
part_done ctest
if [ -f scripts/test_bindings.sh ]; then
  echo "== bindings and samples"
  bash scripts/test_bindings.sh build || status=1
  part_done bindings
fi
echo "== installed package (pkg-config, find_package)"
bash scripts/test_install.sh build || status=1
part_done install
if [ "${RC_NO_PLATFORMS:-0}" != 1 ]; then
  echo "== static library (RC_STATIC=ON)"
  bash scripts/test_static.sh || status=1
  part_done static
  echo "== Linux release library (glibc baseline, zig)"
  bash scripts/build_release.sh || status=1
  part_done release
  echo "== Windows DLL (MinGW-w64; C tests under wine)"
  bash scripts/test_windows.sh || status=1
  part_done windows
fi
echo "== times: ${times[*]/%/,}" | sed 's/,$//'
exit $status
