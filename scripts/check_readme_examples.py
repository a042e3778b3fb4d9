#!/usr/bin/env python3
"""Compiles and runs every C, Python and C# example in the READMEs against a built library:

  python3 scripts/check_readme_examples.py --build BUILD_DIR [FILE.md ...]

Files default to README.md, bindings/python/README.md and bindings/csharp/README.md. Every
fenced block tagged ```c, ```python or ```csharp is a complete program:

- c: compiled with `cc -std=c11 -Wall -Wextra -Werror -Iinclude`, linked with -lreact_c, run;
- python: run with bindings/python on PYTHONPATH and REACT_C_LIBRARY set to the build's library;
- csharp: compiled with `mcs -warnaserror+` with bindings/csharp/ReactC.Native.cs and ReactC.cs,
  run with mono.

Each must exit 0 within 120 s. An HTML comment right after the closing fence,
`<!-- expect: REGEX -->`, also requires the program's output to match REGEX (re.search; ^ and $
match at line ends); one right before the opening fence, `<!-- no-run: why -->`, skips the
block (reported). README.md must hold at least one block of each of the three languages.

Prints one line per block and "readme examples: N passed, M failed"; exit code 1 if any failed.
"""
from __future__ import annotations

import argparse
import os
import re
import shutil
import subprocess
import sys
import tempfile
from dataclasses import dataclass
from pathlib import Path
from typing import List, Optional, Tuple

REPO = Path(__file__).resolve().parent.parent
LANGS = {"c": "c", "python": "python", "py": "python", "csharp": "csharp", "cs": "csharp", "c#": "csharp"}
DEFAULT_FILES = ["README.md", "bindings/python/README.md", "bindings/csharp/README.md"]
TIMEOUT = 120


@dataclass
class Example:
    path: Path
    line: int  # of the opening fence, 1-based
    lang: str
    code: str
    expect: Optional[str]
    skip: Optional[str]


def examples(path: Path) -> List[Example]:
    lines = path.read_text().split("\n")
    out = []
    i = 0
    while i < len(lines):
        m = re.match(r"^(\s*)(```+|~~~+)\s*([\w#+-]*)", lines[i])
        if not m:
            i += 1
            continue
        fence, lang, start = m.group(2), m.group(3).lower(), i
        j = i + 1
        while j < len(lines) and not lines[j].strip().startswith(fence):
            j += 1
        if lang in LANGS:
            before = lines[start - 1].strip() if start > 0 else ""
            after = lines[j + 1].strip() if j + 1 < len(lines) else ""
            skip = re.fullmatch(r"<!--\s*no-run:\s*(.*?)\s*-->", before)
            expect = re.fullmatch(r"<!--\s*expect:\s*(.*?)\s*-->", after)
            indent = len(m.group(1))
            code = "\n".join(l[indent:] if l[:indent].isspace() else l for l in lines[start + 1 : j]) + "\n"
            out.append(Example(path, start + 1, LANGS[lang], code, expect.group(1) if expect else None,
                               skip.group(1) if skip else None))
        i = j + 1
    return out


def run(cmd: List[str], cwd: Path, env: dict) -> Tuple[int, str]:
    try:
        p = subprocess.run(cmd, cwd=str(cwd), env=env, capture_output=True, text=True, timeout=TIMEOUT)
    except subprocess.TimeoutExpired:
        return 124, f"timed out after {TIMEOUT} s: {' '.join(cmd)}"
    except FileNotFoundError as e:
        return 127, str(e)
    return p.returncode, p.stdout + p.stderr


def library_name() -> str:
    return {"darwin": "libreact_c.dylib", "win32": "react_c.dll"}.get(sys.platform, "libreact_c.so")


def check(ex: Example, work: Path, build: Path) -> Optional[str]:
    """None if the example ran (and matched), else what went wrong."""
    lib = build / library_name()
    env = dict(os.environ)
    env["LD_LIBRARY_PATH"] = f"{build}{os.pathsep}{env['LD_LIBRARY_PATH']}" if env.get("LD_LIBRARY_PATH") else str(build)
    env["REACT_C_LIBRARY"] = str(lib)
    env["PYTHONPATH"] = str(REPO / "bindings" / "python")
    env["PYTHONDONTWRITEBYTECODE"] = "1"
    env["MPLBACKEND"] = "Agg"
    work.mkdir(parents=True)
    if ex.lang == "c":
        src = work / "example.c"
        src.write_text(ex.code)
        cc = os.environ.get("CC", "cc")
        rc, log = run([cc, "-std=c11", "-Wall", "-Wextra", "-Werror", f"-I{REPO / 'include'}", str(src), "-o",
                       str(work / "example"), f"-L{build}", "-lreact_c", "-lm", f"-Wl,-rpath,{build}"], work, env)
        if rc != 0:
            return f"does not compile:\n{log}"
        rc, out = run([str(work / "example")], work, env)
    elif ex.lang == "python":
        src = work / "example.py"
        src.write_text(ex.code)
        rc, out = run([sys.executable, str(src)], work, env)
    else:
        src = work / "Example.cs"
        src.write_text(ex.code)
        cs = REPO / "bindings" / "csharp"
        rc, log = run(["mcs", "-nologo", "-warnaserror+", f"-out:{work / 'example.exe'}", str(src),
                       str(cs / "ReactC.Native.cs"), str(cs / "ReactC.cs")], work, env)
        if rc != 0:
            return f"does not compile:\n{log}"
        shutil.copyfile(lib.resolve(), work / library_name())
        rc, out = run(["mono", str(work / "example.exe")], work, env)
    if rc != 0:
        return f"exits {rc}:\n{out[-3000:]}"
    if ex.expect is not None and not re.search(ex.expect, out, flags=re.M):
        return f"output does not match /{ex.expect}/:\n{out[-3000:]}"
    return None


def main(argv: Optional[List[str]] = None) -> int:
    ap = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    ap.add_argument("--build", type=Path, default=REPO / "build", help="where the library is (default: build)")
    ap.add_argument("files", nargs="*", type=Path)
    args = ap.parse_args(argv)
    build = args.build.resolve()
    files = args.files or [REPO / f for f in DEFAULT_FILES]
    passed = failed = 0
    with tempfile.TemporaryDirectory(prefix="readme-examples-") as tmp:
        for n, f in enumerate(files):
            exs = examples(f)
            name = os.path.relpath(f, REPO)
            if f.resolve() == (REPO / "README.md").resolve():
                missing = {"c", "python", "csharp"} - {e.lang for e in exs if not e.skip}
                if missing:
                    print(f"check_readme_examples: FAILED: {name} has no runnable {', '.join(sorted(missing))} example")
                    failed += 1
            for k, ex in enumerate(exs):
                where = f"{name}:{ex.line} ({ex.lang})"
                if ex.skip:
                    print(f"check_readme_examples: skipped: {where}: {ex.skip}")
                    continue
                # the file's index too: README.md and bindings/python/README.md share a stem
                problem = check(ex, Path(tmp) / f"{n}-{f.stem}-{k}-{ex.lang}", build)
                if problem:
                    failed += 1
                    print(f"check_readme_examples: FAILED: {where} {problem}")
                else:
                    passed += 1
                    print(f"check_readme_examples: ok: {where}" + (f", output matches /{ex.expect}/" if ex.expect else ""))
    print(f"readme examples: {passed} passed, {failed} failed")
    return 1 if failed else 0


if __name__ == "__main__":
    sys.exit(main())
