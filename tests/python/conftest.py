"""Test setup: imports react_c from bindings/python (unless installed), counts every native call
so that test_zz_every_function_called.py can tell which functions the suite never reached."""
from __future__ import annotations

import collections
import functools
import os
import re
import sys
from pathlib import Path
from typing import Dict, List

import pytest

REPO = Path(__file__).resolve().parent.parent.parent
BINDING = REPO / "bindings" / "python"
if os.environ.get("REACT_C_TEST_INSTALLED", "") in ("", "0"):
    sys.path.insert(0, str(BINDING))

import react_c  # noqa: E402
from react_c import _native  # noqa: E402

CALLS: "collections.Counter[str]" = collections.Counter()


def _counting(name: str, fn):
    @functools.wraps(fn)
    def wrapper(*args, **kwargs):
        CALLS[name] += 1
        return fn(*args, **kwargs)

    wrapper.native = fn  # type: ignore[attr-defined]
    return wrapper


for _name in _native.BOUND:
    setattr(_native, _name, _counting(_name, getattr(_native, _name)))


def header_paths() -> List[Path]:
    """The public headers: react_c.h and any include/react_c_*.h next to it."""
    inc = REPO / "include"
    return sorted(inc.glob("react_c*.h"))


def header_text() -> str:
    return "\n".join(p.read_text() for p in header_paths())


def strip_comments(text: str) -> str:
    text = re.sub(r"/\*.*?\*/", " ", text, flags=re.S)
    return re.sub(r"//[^\n]*", " ", text)


def header_functions() -> List[str]:
    """Every function the headers declare with RC_API."""
    code = strip_comments(header_text())
    names = re.findall(r"\bRC_API\b[^;{}()]*?\b(rc_\w+)\s*\(", code)
    return sorted(set(names))


def header_defines() -> Dict[str, int]:
    """Every RC_* macro defined as a plain integer."""
    out = {}
    for m in re.finditer(r"^\s*#define\s+RC_(\w+)\s+\(?(-?\d+)\)?\s*(?:$|/)", header_text(), flags=re.M):
        out[m.group(1)] = int(m.group(2))
    return out


def header_structs() -> Dict[str, List[str]]:
    """Struct name -> field names in order, for every `typedef struct rc_x { ... } rc_x;`."""
    code = strip_comments(header_text())
    out = {}
    for m in re.finditer(r"typedef\s+struct\s+(rc_\w+)\s*\{(.*?)\}\s*(rc_\w+)\s*;", code, flags=re.S):
        fields = []
        for decl in m.group(2).split(";"):
            decl = decl.strip()
            if not decl:
                continue
            decl = re.sub(r"\[[^\]]*\]", "", decl)  # array dimensions
            fields.append(re.findall(r"\w+", decl)[-1])
        out[m.group(3)] = fields
    return out


@pytest.fixture
def world():
    w = react_c.World()
    yield w
    w.close()


@pytest.fixture
def character(world):
    return world.add_character()


def pytest_collection_modifyitems(session, config, items):
    # The call-coverage check runs last, after everything else had its chance to call.
    last = [i for i in items if "every_function_called" in i.nodeid]
    rest = [i for i in items if "every_function_called" not in i.nodeid]
    items[:] = rest + last
