"""Bundles the native library into the package, so that an installed react_c finds it next to
itself, and tags the wheel py3-none-<platform>: the package is pure ctypes (any Python 3.8+)
plus one native library for one platform.

The library is taken from, in order:
  1. REACT_C_LIBRARY (the full path of the built file);
  2. a library already placed in react_c/ (scripts/build_wheel.sh stages one there);
  3. the repository's build trees: build/, then build-*/ newest first (and their Release/,
     RelWithDebInfo/, MinSizeRel/, Debug/ subfolders).
Without one, building a wheel (pip install, pip wheel) fails with a message that says how to
build the library. An editable install (pip install -e) does not need one: it loads the
library from the build trees at import time (react_c/_loader.py).

LICENSE and THIRD_PARTY_NOTICES (any extension) are copied into the package when they exist:
next to this file, where scripts/build_wheel.sh stages them, or else at the repository root.
"""
import os
import shutil
import sys
from pathlib import Path

from setuptools import Distribution, setup
from setuptools.command.build_py import build_py

try:
    from setuptools.command.bdist_wheel import bdist_wheel
except ImportError:  # setuptools < 70.1 (pyproject asks for >= 77; kept for old pins)
    from wheel.bdist_wheel import bdist_wheel

HERE = Path(__file__).resolve().parent
REPO = HERE.parent.parent
PACKAGE = HERE / "react_c"
NOTICE_PATTERNS = ("LICENSE*", "THIRD_PARTY_NOTICES*")  # LICENSE, LICENSE.md, THIRD_PARTY_NOTICES.txt ...


def library_name():
    if sys.platform.startswith("win"):
        return "react_c.dll"
    if sys.platform == "darwin":
        return "libreact_c.dylib"
    return "libreact_c.so"


def find_built_library():
    env = os.environ.get("REACT_C_LIBRARY")
    if env:
        if not Path(env).is_file():
            raise SystemExit(f"react_c: REACT_C_LIBRARY={env!r} does not name a file")
        return Path(env)
    name = library_name()
    if (PACKAGE / name).is_file():
        return PACKAGE / name
    trees = [REPO / "build"] + sorted(
        (p for p in REPO.glob("build-*") if p.is_dir()), key=lambda p: p.stat().st_mtime, reverse=True
    )
    for tree in trees:
        for sub in ("", "Release", "RelWithDebInfo", "MinSizeRel", "Debug"):
            p = tree / sub / name
            if p.is_file():
                return p
    return None


NO_LIBRARY = f"""
react_c: no built native library ({library_name()}) was found to bundle into the package.
The Python package is a ctypes binding: it needs the C library built first. From the
repository root:

    cmake -S . -B build -DCMAKE_BUILD_TYPE=Release && cmake --build build -j2
    pip install ./bindings/python                # finds build/{library_name()}

or name the file:  REACT_C_LIBRARY=/path/to/{library_name()} pip install ./bindings/python
A wheel:           bash scripts/build_wheel.sh   (writes build/dist/react_c-*.whl)
Without installing: REACT_C_LIBRARY=/path/to/{library_name()} PYTHONPATH=bindings/python python3 ...
"""


def notice_files():
    for where in (HERE, REPO):
        found = sorted(p for pattern in NOTICE_PATTERNS for p in where.glob(pattern) if p.is_file())
        if found:
            return found
    return []


LIBRARY = find_built_library()


class build_py_with_library(build_py):
    def run(self):
        super().run()
        if LIBRARY is None:
            if getattr(self, "editable_mode", False):
                print("react_c: editable install without a bundled library; it is looked up at import", file=sys.stderr)
                return
            raise SystemExit(NO_LIBRARY)
        dest = Path(self.build_lib) / "react_c"
        dest.mkdir(parents=True, exist_ok=True)
        if LIBRARY.resolve() != (dest / library_name()).resolve():
            shutil.copyfile(LIBRARY.resolve(), dest / library_name())  # the file itself, not a symlink
        print(f"react_c: bundled {LIBRARY}", file=sys.stderr)
        for f in notice_files():
            shutil.copyfile(f, dest / f.name)


class PlatformDistribution(Distribution):
    """A wheel that carries the native library is platform-specific."""

    def has_ext_modules(self):
        return True


class bdist_wheel_any_python(bdist_wheel):
    """py3-none-<platform>: no Python ABI is used (ctypes only), so one wheel serves every
    Python 3 on the platform; only the native library ties it to the platform."""

    def get_tag(self):
        _python, _abi, platform = super().get_tag()
        return "py3", "none", platform


setup(
    cmdclass={"build_py": build_py_with_library, "bdist_wheel": bdist_wheel_any_python},
    distclass=PlatformDistribution,
)
