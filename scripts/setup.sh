#!/usr/bin/env bash
# Installs what a fresh Debian 12 machine lacks to build and test react_c, and fetches the ODE
# 0.16.x source from Debian's source archive into a cache outside git.
# Idempotent: a second run installs nothing and downloads nothing.
#
#   bash scripts/setup.sh [--windows] [--zig]
#
#   --windows     also the MinGW-w64 cross compilers (posix threads) and wine, for the Windows DLL
#                 and its tests (scripts/test_windows.sh)
#   --zig         also zig, from the Python package ziglang (the version pinned below), for the
#                 Linux release build against glibc 2.17 (scripts/build_release.sh)
#
# Environment:
#   RC_DEPS_DIR   where the ODE source is cached (default: <repo>/.deps, ignored by git)
#   RC_NO_APT=1   skip apt-get (packages are already there)
#   RC_NO_PIP=1   skip pip
set -euo pipefail

want_windows=0
want_zig=0
for arg in "$@"; do
  case "$arg" in
    --windows) want_windows=1 ;;
    --zig) want_zig=1 ;;
    *) echo "usage: bash scripts/setup.sh [--windows] [--zig]" >&2; exit 2 ;;
  esac
done
# zig for the release build: one version, so every machine builds the same library
ZIGLANG_VERSION=0.15.2

repo="$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)"
deps="${RC_DEPS_DIR:-$repo/.deps}"
mkdir -p "$deps"

SUDO=""
if [ "$(id -u)" != 0 ] && command -v sudo >/dev/null 2>&1; then SUDO="sudo"; fi

packages=(build-essential cmake pkg-config dpkg-dev libcglm-dev mono-mcs mono-runtime
          libmono-system-core4.0-cil python3 python3-pip
          clang-14 libclang-rt-14-dev)   # the fuzz targets (libFuzzer; scripts/fuzz.sh)
if [ $want_windows = 1 ]; then
  packages+=(gcc-mingw-w64-x86-64-posix g++-mingw-w64-x86-64-posix binutils-mingw-w64-x86-64
             mingw-w64-x86-64-dev wine wine64)
fi

missing=()
for p in "${packages[@]}"; do
  dpkg-query -W -f='${Status}' "$p" 2>/dev/null | grep -q "install ok installed" || missing+=("$p")
done

have_ode_src() { ls "$deps"/ode-0.16*/CMakeLists.txt >/dev/null 2>&1; }

# A deb-src entry is derived from the machine's own deb entry, so no mirror is named here.
ensure_deb_src() {
  if grep -rqsE '^(Types:.*deb-src|deb-src )' /etc/apt/sources.list /etc/apt/sources.list.d/; then
    return 1   # already present: no new entry
  fi
  if [ -f /etc/apt/sources.list.d/debian.sources ]; then
    sed -e 's/^Types: deb$/Types: deb-src/' /etc/apt/sources.list.d/debian.sources |
      $SUDO tee /etc/apt/sources.list.d/react-c-src.sources >/dev/null
  elif [ -f /etc/apt/sources.list ]; then
    grep -E '^deb ' /etc/apt/sources.list | sed -e 's/^deb /deb-src /' |
      $SUDO tee /etc/apt/sources.list.d/react-c-src.list >/dev/null
  fi
  return 0
}

if [ "${RC_NO_APT:-0}" != 1 ]; then
  need_update=0
  if ! have_ode_src && ensure_deb_src; then need_update=1; fi
  if [ ${#missing[@]} -gt 0 ] || ! have_ode_src; then need_update=1; fi
  if [ $need_update = 1 ]; then
    echo "setup: apt-get update"
    $SUDO apt-get update -qq
  fi
  if [ ${#missing[@]} -gt 0 ]; then
    echo "setup: installing ${missing[*]}"
    DEBIAN_FRONTEND=noninteractive $SUDO apt-get install -y -qq --no-install-recommends "${missing[@]}" >/dev/null
  fi
fi

if ! have_ode_src; then
  echo "setup: fetching the ODE source package"
  tmp="$(mktemp -d)"
  ( cd "$tmp" && apt-get source --download-only ode >/dev/null )
  tarball="$(ls "$tmp"/ode_0.16*.orig.tar.* | head -n 1)"
  tar -xf "$tarball" -C "$deps"
  rm -rf "$tmp"
  have_ode_src || { echo "setup: ODE 0.16 source not found after download" >&2; exit 1; }
fi
echo "setup: ODE source at $(ls -d "$deps"/ode-0.16*)"

if [ "${RC_NO_PIP:-0}" != 1 ]; then
  py="${PYTHON:-python3}"
  if ! "$py" -c 'import pytest, numpy, matplotlib' >/dev/null 2>&1; then
    echo "setup: pip install pytest numpy matplotlib"
    "$py" -m pip install -q pytest numpy matplotlib 2>/dev/null ||
      "$py" -m pip install -q --break-system-packages pytest numpy matplotlib
  fi
fi
if [ $want_zig = 1 ]; then
  py="${PYTHON:-python3}"
  have_zig() {
    "$py" -c 'import sys, importlib.metadata as m; sys.exit(m.version("ziglang") != sys.argv[1])' \
      "$ZIGLANG_VERSION" >/dev/null 2>&1
  }
  if ! have_zig && [ "${RC_NO_PIP:-0}" = 1 ]; then
    echo "setup: ziglang $ZIGLANG_VERSION is not installed (RC_NO_PIP=1)" >&2; exit 1
  fi
  if ! have_zig; then
    echo "setup: pip install ziglang==$ZIGLANG_VERSION"
    "$py" -m pip install -q "ziglang==$ZIGLANG_VERSION" 2>/dev/null ||
      "$py" -m pip install -q --break-system-packages "ziglang==$ZIGLANG_VERSION"
    have_zig || { echo "setup: ziglang $ZIGLANG_VERSION not importable after pip install" >&2; exit 1; }
  fi
  echo "setup: zig $("$py" -m ziglang version)"
fi
echo "setup: done"
