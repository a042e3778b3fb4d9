#!/usr/bin/env bash
# Quick start 2: installs what is missing, builds everything, and runs every test suite:
# CTest (C), then pytest (Python) and the C# tests under Mono, then the samples; then CTest and
# pytest under ASan+UBSan and the threaded tests under TSan (scripts/check_sanitizers.sh), and
# 30 s of fuzzing per fuzz target (scripts/fuzz.sh --smoke).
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
# The checks that stay in the project: the suites under ASan+UBSan and TSan, and a short fuzzing
# run of each fuzz target (fuzz/README.md). RC_SKIP_SANITIZERS=1 / RC_SKIP_FUZZ=1 skip them.
if [ "${RC_SKIP_SANITIZERS:-0}" != 1 ]; then
  echo "== sanitizers"
  bash scripts/check_sanitizers.sh || status=1
fi
if [ "${RC_SKIP_FUZZ:-0}" != 1 ]; then
  echo "== fuzz smoke"
  RC_FUZZ_SMOKE_SECONDS="${RC_FUZZ_SMOKE_SECONDS:-30}" bash scripts/fuzz.sh --smoke --parallel || status=1
fi
exit $status
