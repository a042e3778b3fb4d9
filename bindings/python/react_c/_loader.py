"""Finding and loading the native library (libreact_c.so / react_c.dll / libreact_c.dylib).

Search order (the first hit wins):

1. the environment variable ``REACT_C_LIBRARY``: the full path of the library file;
2. next to this package (``pip install`` copies the library found at build time here);
3. the build trees of the repository this package sits in: ``build/`` then every ``build-*/``
   (newest first), including multi-config subfolders ``Release/``, ``RelWithDebInfo/``, ``Debug/``;
4. the system's library path (``ctypes.util.find_library("react_c")``).
"""
from __future__ import annotations

import ctypes
import ctypes.util
import os
import sys
from pathlib import Path
from typing import List, Optional

ENV_VAR = "REACT_C_LIBRARY"


def library_names() -> List[str]:
    """File names the library has on this platform, preferred first."""
    if sys.platform.startswith("win"):
        return ["react_c.dll", "libreact_c.dll"]
    if sys.platform == "darwin":
        return ["libreact_c.dylib", "libreact_c.0.dylib"]
    return ["libreact_c.so", "libreact_c.so.0"]


def _repo_root() -> Optional[Path]:
    # bindings/python/react_c/_loader.py -> the repository root, when run from a source tree.
    root = Path(__file__).resolve().parent.parent.parent.parent
    return root if (root / "include" / "react_c.h").is_file() else None


def candidate_paths() -> List[Path]:
    """Every path that is tried after the environment variable, in order."""
    names = library_names()
    here = Path(__file__).resolve().parent
    paths = [here / n for n in names]
    root = _repo_root()
    if root is not None:
        trees = [root / "build"]
        others = [p for p in root.glob("build-*") if p.is_dir()]
        others.sort(key=lambda p: p.stat().st_mtime, reverse=True)
        trees += others
        for tree in trees:
            for sub in ("", "Release", "RelWithDebInfo", "MinSizeRel", "Debug"):
                for n in names:
                    paths.append(tree / sub / n if sub else tree / n)
    return paths


def find_library() -> str:
    """The path of the library that :func:`load_library` would load. Raises OSError if none."""
    env = os.environ.get(ENV_VAR)
    if env:
        if not os.path.isfile(env):
            raise OSError(f"{ENV_VAR}={env!r} does not name a file")
        return env
    for p in candidate_paths():
        if p.is_file():
            return str(p)
    found = ctypes.util.find_library("react_c")
    if found:
        return found
    tried = "\n  ".join(str(p) for p in candidate_paths())
    raise OSError(
        "react_c: the native library was not found. Set "
        f"{ENV_VAR} to its full path, or build it (cmake) in the repository's build/ folder.\n"
        f"Tried:\n  {tried}"
    )


def load_library() -> "tuple[ctypes.CDLL, str]":
    """Loads the library; returns it and its path."""
    path = find_library()
    return ctypes.CDLL(path), path
