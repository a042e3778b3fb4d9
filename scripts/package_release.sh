#!/usr/bin/env bash
# The Unity package as it ships: the players' Linux library (build-release/libreact_c.so, glibc
# 2.17 baseline, from scripts/build_release.sh) and the Windows DLL (build-mingw/bin/react_c.dll,
# from scripts/test_windows.sh) put into the UPM layout by scripts/package_unity.py, then checked
# by scripts/check_unity_package.py with both binaries required (no --allow-missing-windows):
# each binary's format and architecture, the licence and notices inside, the .meta files.
#
#   bash scripts/package_release.sh [OUT]      (default OUT: build-package)
#
# Runs after those two builds (scripts/test.sh orders it so); a missing binary fails the run.
# The last line is "package: ok <tarball>" or "package: FAILED".
set -uo pipefail
repo="$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)"
cd "$repo"
out="${1:-build-package}"
py="${PYTHON:-python3}"
linux="$repo/build-release/libreact_c.so"
windows="$repo/build-mingw/bin/react_c.dll"
for f in "$linux" "$windows"; do
  if [ ! -f "$f" ]; then
    echo "package: $f is missing (build it with scripts/build_release.sh / scripts/test_windows.sh)"
    echo "package: FAILED"; exit 1
  fi
done
rm -rf "$out"; mkdir -p "$out"
if "$py" scripts/package_unity.py --linux-lib "$linux" --windows-lib "$windows" --out "$out" \
     > "$out/package.log" 2>&1 &&
   "$py" scripts/check_unity_package.py "$out/com.reactc.reactc" >> "$out/package.log" 2>&1; then
  grep -E 'WARNING|passed|failed' "$out/package.log" | sed 's/^/  /'
  echo "package: ok $(ls "$out"/*.tgz 2>/dev/null | head -n 1)"
else
  cat "$out/package.log"; echo "package: FAILED"; exit 1
fi
