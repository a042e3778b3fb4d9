"""The header is the manual: every default it documents for rc_params and rc_world_def must be
the value rc_default_*() returns (so the documentation cannot drift from the code)."""
import re
from pathlib import Path

import react_c._native as N

HEADER = Path(__file__).resolve().parents[2] / "include" / "react_c.h"


def documented_defaults(struct):
    text = HEADER.read_text()
    body = text[text.index("typedef struct %s {" % struct):]
    body = body[: body.index("} %s;" % struct)]
    out = {}
    # a field line, then its comment (possibly continued on "///" lines): the last number
    # after "default" (or the number right before the end of the comment) is the default
    field = None
    comment = ""
    for line in body.splitlines()[1:]:
        m = re.match(r"\s*(?:float|int32_t|uint32_t)\s+(\w+)(\[[^\]]*\])?;\s*///<(.*)", line)
        if m:
            if field:
                out[field] = comment
            field, comment = (None if m.group(2) else m.group(1)), m.group(3)
        elif line.strip().startswith("///") and field:
            comment += " " + line.strip()[3:]
    if field:
        out[field] = comment
    values = {}
    for name, c in out.items():
        m = re.search(r"default\s+\(?(-?[0-9.]+(?:e-?[0-9]+)?)", c) or re.search(r";\s*(-?[0-9.]+)\s*$", c.strip())
        if m:
            values[name] = float(m.group(1))
    return values


def check(struct, defaults):
    docs = documented_defaults(struct)
    assert len(docs) >= 10, docs
    wrong = {k: (v, getattr(defaults, k)) for k, v in docs.items() if abs(getattr(defaults, k) - v) > 1e-6 * max(1, abs(v))}
    assert not wrong, "header default != rc_default_*() value: %r" % wrong


def test_params_defaults_match_header():
    check("rc_params", N.rc_default_params())


def test_world_defaults_match_header():
    d = N.rc_default_world_def()
    docs = documented_defaults("rc_world_def")
    docs.pop("substep", None)  # documented as a fraction (1/480)
    assert abs(d.substep - 1.0 / 480.0) < 1e-9
    wrong = {k: (v, getattr(d, k)) for k, v in docs.items() if abs(getattr(d, k) - v) > 1e-6 * max(1, abs(v))}
    assert not wrong, wrong


def test_shape_defaults_match_header():
    d = N.rc_default_shape_def()
    docs = documented_defaults("rc_shape_def")
    assert {"friction", "radius", "half_height", "cell_size_x", "offset"} <= set(docs), docs
    wrong = {k: (v, getattr(d, k)) for k, v in docs.items() if abs(getattr(d, k) - v) > 1e-6 * max(1, abs(v))}
    assert not wrong, wrong
