#!/usr/bin/env bash
# Builds the Python wheel of react_c with the native library bundled:
#
#   bash scripts/build_wheel.sh [--lib PATH] [--out DIR]
#
#   --lib PATH  the built library (default: build/libreact_c.so; .dylib on macOS)
#   --out DIR   where the wheel goes (default: build/dist)
#
# Writes DIR/react_c-<version>-py3-none-<platform>.whl (e.g. py3-none-linux_x86_64: pure ctypes,
# so any Python 3.8+ on that platform) and prints its path on the last line. The package source
# (bindings/python), the library, and LICENSE / THIRD_PARTY_NOTICES when the repository has them
# are staged in a scratch folder first, so the source tree gets no build/ or .egg-info.
# Needs python3 with pip, and setuptools >= 77: the installed one if it is that new, else pip
# fetches it into an isolated build env.
set -euo pipefail
repo="$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)"
py="${PYTHON:-python3}"
case "$(uname -s)" in
  Darwin) libname=libreact_c.dylib ;;
  MINGW*|MSYS*|CYGWIN*) libname=react_c.dll ;;
  *) libname=libreact_c.so ;;
esac
lib="$repo/build/$libname"
out="$repo/build/dist"
while [ $# -gt 0 ]; do
  case "$1" in
    --lib) lib="$2"; shift 2 ;;
    --out) out="$2"; shift 2 ;;
    -h|--help) sed -n '2,14p' "$0"; exit 0 ;;
    *) echo "build_wheel: unknown argument '$1' (see --help)" >&2; exit 2 ;;
  esac
done
if [ ! -f "$lib" ]; then
  echo "build_wheel: no library at $lib: build it first (cmake -S . -B build -DCMAKE_BUILD_TYPE=Release && cmake --build build -j2) or pass --lib PATH" >&2
  exit 1
fi
lib="$(cd "$(dirname "$lib")" && pwd)/$(basename "$lib")"
mkdir -p "$out"
out="$(cd "$out" && pwd)"
stage="$(mktemp -d)"
trap 'rm -rf "$stage"' EXIT

src="$repo/bindings/python"
cp "$src/pyproject.toml" "$src/setup.py" "$src/README.md" "$stage/"
mkdir "$stage/react_c"
cp "$src"/react_c/*.py "$src/react_c/py.typed" "$stage/react_c/"
cp "$lib" "$stage/react_c/$libname"
for f in "$repo"/LICENSE* "$repo"/THIRD_PARTY_NOTICES*; do
  if [ -f "$f" ]; then cp "$f" "$stage/"; fi
done

rm -f "$out"/react_c-*.whl
# With a new enough setuptools here, build with it (offline, faster); else pip's isolated build env.
isolation=()
if "$py" -c 'import setuptools, sys; sys.exit(int(setuptools.__version__.split(".")[0]) < 77)' 2>/dev/null; then
  isolation=(--no-build-isolation)
fi
REACT_C_LIBRARY="$lib" "$py" -m pip wheel -q --disable-pip-version-check --no-deps "${isolation[@]}" -w "$out" "$stage" >&2
wheel="$(ls "$out"/react_c-*.whl)"
echo "$wheel"
