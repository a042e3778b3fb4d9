"""Copies the native library into the package at build time, so that an installed react_c
finds it next to itself. The library is taken from REACT_C_LIBRARY, or else from the
repository's build trees (build/, then build-*/ newest first). Without one the package
installs as pure Python and looks for the library at import time (see react_c/_loader.py)."""
import os
import shutil
import sys
from pathlib import Path

from setuptools import Distribution, setup
from setuptools.command.build_py import build_py

HERE = Path(__file__).resolve().parent
REPO = HERE.parent.parent


def _names():
    if sys.platform.startswith("win"):
        return ["react_c.dll"]
    if sys.platform == "darwin":
        return ["libreact_c.dylib"]
    return ["libreact_c.so"]


def find_built_library():
    env = os.environ.get("REACT_C_LIBRARY")
    if env:
        return Path(env) if Path(env).is_file() else None
    trees = [REPO / "build"] + sorted(
        (p for p in REPO.glob("build-*") if p.is_dir()), key=lambda p: p.stat().st_mtime, reverse=True
    )
    for tree in trees:
        for sub in ("", "Release", "RelWithDebInfo", "MinSizeRel", "Debug"):
            for name in _names():
                p = tree / sub / name
                if p.is_file():
                    return p
    return None


LIBRARY = find_built_library()


class build_py_with_library(build_py):
    def run(self):
        super().run()
        if LIBRARY is None:
            print("react_c: no built native library found; installing without it", file=sys.stderr)
            return
        dest = Path(self.build_lib) / "react_c" / _names()[0]
        dest.parent.mkdir(parents=True, exist_ok=True)
        shutil.copyfile(LIBRARY.resolve(), dest)  # the file itself, not a symlink
        print(f"react_c: bundled {LIBRARY} as {dest}", file=sys.stderr)


class PlatformDistribution(Distribution):
    """A wheel that carries the native library is platform-specific."""

    def has_ext_modules(self):
        return LIBRARY is not None


setup(cmdclass={"build_py": build_py_with_library}, distclass=PlatformDistribution)
