"""Runs last (see conftest.py): every bound native function was called by the suite."""
from pathlib import Path

import pytest

from react_c import _native as N

from conftest import CALLS


def test_every_bound_function_was_called(request):
    here = Path(__file__).resolve().parent
    files = {Path(str(i.fspath)).name for i in request.session.items}
    expected = {p.name for p in here.glob("test_*.py")}
    opts = request.config.option
    if files != expected or opts.keyword or opts.markexpr:
        pytest.skip("only meaningful when the whole suite runs")
    never = sorted(n for n in N.BOUND if CALLS[n] == 0)
    assert not never, f"bound functions that no test called: {', '.join(never)}"
