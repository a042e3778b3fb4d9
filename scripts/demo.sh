#!/usr/bin/env bash
# Quick start 1: installs what is missing, builds, and runs the demo on the built-in character.
set -euo pipefail
repo="$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)"
cd "$repo"
bash scripts/setup.sh
cmake -S . -B build -DCMAKE_BUILD_TYPE=Release >/dev/null
cmake --build build -j"$(nproc)" --target rc_demo
./build/samples/c/rc_demo
