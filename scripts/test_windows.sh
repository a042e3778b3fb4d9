#!/usr/bin/env bash
# Windows, from Linux: cross-builds react_c.dll for x86_64 with MinGW-w64 and the C tests
# (cmake/toolchains/mingw-w64-x86_64.cmake) into build-mingw/, and runs the tests under wine.
#
#   bash scripts/test_windows.sh
#
#  1. scripts/setup.sh --windows (the MinGW-w64 cross compilers and wine)
#  2. cmake + build: react_c.dll (ODE, libgcc, libstdc++ and winpthreads linked in) and the test
#     programs, all in build-mingw/bin/, so each program finds the DLL beside itself
#  3. CTest runs every C test program under wine (the toolchain file makes wine CTest's
#     emulator), in a throwaway wine prefix in build-mingw/wine, WINEDEBUG=-all; the
#     exported_symbols test checks the DLL with objdump -p: only rc_* exported, only Windows
#     system DLLs imported
#
# The last line is "windows: N passed, M failed". The DLL is build-mingw/bin/react_c.dll.
set -uo pipefail
repo="$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)"
cd "$repo"
build="$repo/build-mingw"
bash scripts/setup.sh --windows || exit 1
mkdir -p "$build"

export WINEPREFIX="$build/wine"
export WINEDEBUG=-all
export WINEDLLOVERRIDES="mscoree,mshtml="   # no .NET or browser engine (nothing is downloaded)
export WINEARCH=win64

echo "== configure and build (MinGW-w64)"
cmake -S . -B "$build" -DCMAKE_BUILD_TYPE=Release -DRC_WERROR=ON \
  -DCMAKE_TOOLCHAIN_FILE="$repo/cmake/toolchains/mingw-w64-x86_64.cmake" -DRC_BUILD_BENCH=OFF \
  > "$build/configure.log" 2>&1 ||
  { tail -n 30 "$build/configure.log"; echo "windows: 0 passed, 1 failed"; exit 1; }
if ! cmake --build "$build" -j2 > "$build/build.log" 2>&1; then
  grep -E 'error|Error' "$build/build.log" | head -n 20
  echo "windows: 0 passed, 1 failed"; exit 1
fi
dll="$build/bin/react_c.dll"
echo "  $dll: $(wc -c < "$dll") bytes; imports: $(x86_64-w64-mingw32-objdump -p "$dll" | sed -n 's/^\tDLL Name: //p' | tr '\n' ' ')"

echo "== the tests under wine"
# one prefix, made before the tests start (else the first programs all wait for it at once)
wineboot -i > "$build/wineboot.log" 2>&1 || { cat "$build/wineboot.log"; }
(cd "$build" && ctest --output-on-failure -j2) > "$build/ctest.log" 2>&1
grep -E 'Test +#|tests passed|\*\*\*' "$build/ctest.log" | sed -E 's/^ *[0-9]+\/[0-9]+ //'
wineserver -k 2>/dev/null || true   # the wine prefix's server (this script started it)

line="$(grep -E '[0-9]+% tests passed, [0-9]+ tests? failed out of [0-9]+' "$build/ctest.log" | tail -n 1)"
total="$(echo "$line" | sed -nE 's/.* out of ([0-9]+)$/\1/p')"
nfail="$(echo "$line" | sed -nE 's/.*, ([0-9]+) tests? failed.*/\1/p')"
if [ -z "$total" ] || [ "$total" -eq 0 ]; then
  echo "test_windows: CTest ran no test (see $build/ctest.log)"
  echo "windows: 0 passed, 1 failed"; exit 1
fi
echo "windows: $((total - nfail)) passed, $nfail failed"
[ "$nfail" -eq 0 ]
