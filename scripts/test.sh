#!/usr/bin/env bash
# Quick start 2: installs what is missing, builds everything, and runs every test suite:
# CTest (C), then pytest (Python) and the C# tests under Mono, then the samples.
set -euo pipefail
repo="$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)"
cd "$repo"
bash scripts/setup.sh
cmake -S . -B build -DCMAKE_BUILD_TYPE=Release -DRC_WERROR=ON >/dev/null
cmake --build build -j"$(nproc)"
status=0
echo "== CTest"
(cd build && ctest --output-on-failure -j"$(nproc)") || status=1
if [ -f scripts/test_bindings.sh ]; then
  echo "== bindings and samples"
  bash scripts/test_bindings.sh build || status=1
fi
exit $status
