#!/usr/bin/env python3
"""Checks a built react_c wheel (scripts/build_wheel.sh) without installing it:

  python3 scripts/check_wheel.py WHEEL [--repo DIR]

- the file name and the WHEEL file's Tag are py3-none-<platform> (not a CPython ABI, not "any"),
  and Root-Is-Purelib is false (it carries a native library);
- METADATA: the version is the C header's RC_VERSION_*, License-Expression MIT,
  Requires-Python >=3.8, numpy a dependency;
- the package carries the native library for its platform, py.typed, and every module of
  bindings/python/react_c; LICENSE* and THIRD_PARTY_NOTICES* when the repository root has them
  (byte for byte);
- RECORD lists every file of the wheel with its right sha256 and size;
- every module parses as Python 3.8 (ast feature_version).

Prints one line per check and "wheel: N passed, M failed"; exit code 1 if any failed.
"""
from __future__ import annotations

import argparse
import ast
import base64
import csv
import hashlib
import io
import re
import sys
import zipfile
from pathlib import Path
from typing import Callable, List

REPO = Path(__file__).resolve().parent.parent
LIBRARIES = {"linux": "libreact_c.so", "win": "react_c.dll", "macosx": "libreact_c.dylib"}


def header_version(repo: Path) -> str:
    text = (repo / "include" / "react_c.h").read_text()
    parts = [re.search(rf"#define RC_VERSION_{k}\s+(\d+)", text).group(1) for k in ("MAJOR", "MINOR", "PATCH")]
    return ".".join(parts)


def main(argv: List[str] = None) -> int:
    ap = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    ap.add_argument("wheel", type=Path)
    ap.add_argument("--repo", type=Path, default=REPO)
    args = ap.parse_args(argv)
    results = []

    def check(name: str, fn: Callable[[], object]) -> None:
        try:
            problem = fn()
        except Exception as e:  # a failed check, not a crash of the checker
            problem = f"{type(e).__name__}: {e}"
        results.append(not problem)
        print(f"check_wheel: {'ok' if not problem else 'FAILED'}: {name}" + (f": {problem}" if problem else ""))

    wheel = args.wheel
    z = zipfile.ZipFile(wheel)
    names = z.namelist()
    m = re.fullmatch(r"react_c-([0-9.]+)-py3-none-([a-z0-9_]+)\.whl", wheel.name)
    version = header_version(args.repo)
    platform = m.group(2) if m else ""
    distinfo = f"react_c-{version}.dist-info"
    notices = sorted(p for pat in ("LICENSE*", "THIRD_PARTY_NOTICES*") for p in args.repo.glob(pat) if p.is_file())

    def file_name():
        if not m:
            return f"{wheel.name} is not react_c-<version>-py3-none-<platform>.whl"
        if platform == "any":
            return "platform tag 'any': the native library makes it platform-specific"
        if m.group(1) != version:
            return f"version {m.group(1)} in the file name, {version} in include/react_c.h"
        return None

    def wheel_file():
        text = z.read(f"{distinfo}/WHEEL").decode()
        tags = re.findall(r"^Tag: (.+)$", text, flags=re.M)
        if tags != [f"py3-none-{platform}"]:
            return f"Tag lines {tags}"
        if "Root-Is-Purelib: false" not in text:
            return "Root-Is-Purelib is not false"
        return None

    def metadata():
        text = z.read(f"{distinfo}/METADATA").decode()
        want = [f"Version: {version}", "License-Expression: MIT", "Requires-Python: >=3.8"]
        missing = [w for w in want if not re.search(rf"^{re.escape(w)}$", text, flags=re.M)]
        if not re.search(r"^Requires-Dist: numpy(\s|$|[<>=!;])", text, flags=re.M):
            missing.append("Requires-Dist: numpy")
        return f"METADATA lacks {missing}" if missing else None

    def contents():
        lib = next((v for k, v in LIBRARIES.items() if platform.startswith(k)), None)
        if lib is None:
            return f"unknown platform {platform}"
        src = args.repo / "bindings" / "python" / "react_c"
        want = [f"react_c/{lib}", "react_c/py.typed"] + [f"react_c/{p.name}" for p in sorted(src.glob("*.py"))]
        want += [f"react_c/{p.name}" for p in notices]
        missing = [w for w in want if w not in names]
        if missing:
            return f"missing {missing}"
        if z.getinfo(f"react_c/{lib}").file_size < 100_000:
            return f"react_c/{lib} is only {z.getinfo(f'react_c/{lib}').file_size} bytes"
        for p in notices:
            if z.read(f"react_c/{p.name}") != p.read_bytes():
                return f"react_c/{p.name} differs from the repository's {p.name}"
        return None

    def record():
        rows = list(csv.reader(io.StringIO(z.read(f"{distinfo}/RECORD").decode())))
        listed = {r[0]: r for r in rows}
        unlisted = [n for n in names if n not in listed and not n.endswith("/")]
        if unlisted:
            return f"not in RECORD: {unlisted}"
        for path, digest, size in rows:
            if path == f"{distinfo}/RECORD":
                continue
            data = z.read(path)
            want = "sha256=" + base64.urlsafe_b64encode(hashlib.sha256(data).digest()).rstrip(b"=").decode()
            if digest != want or int(size) != len(data):
                return f"{path}: RECORD says {digest} {size}, the file is {want} {len(data)}"
        return None

    def python38():
        bad = []
        for n in names:
            if n.endswith(".py"):
                try:
                    ast.parse(z.read(n).decode(), filename=n, feature_version=(3, 8))
                except SyntaxError as e:
                    bad.append(f"{n}:{e.lineno}: {e.msg}")
        return "; ".join(bad) or None

    check(f"file name {wheel.name}", file_name)
    check("WHEEL: Tag py3-none-<platform>, not purelib", wheel_file)
    check("METADATA: version, licence, Python 3.8+, numpy", metadata)
    check("contents: library, modules, py.typed, notices", contents)
    check("RECORD: every file with its sha256 and size", record)
    check("modules parse as Python 3.8", python38)
    passed = sum(results)
    print(f"wheel: {passed} passed, {len(results) - passed} failed")
    return 0 if passed == len(results) else 1


if __name__ == "__main__":
    sys.exit(main())
