"""Every rc_* function the library exports and the headers declare must be bound in Python."""
import shutil
import subprocess

import pytest

from react_c import _native as N

from conftest import header_functions


def exported_functions(path):
    out = subprocess.run(["nm", "-D", "--defined-only", path], check=True, capture_output=True, text=True).stdout
    names = set()
    for line in out.splitlines():
        parts = line.split()
        if len(parts) >= 3 and parts[1] in ("T", "t", "W", "i") and parts[2].startswith("rc_"):
            names.add(parts[2].split("@")[0])
    return sorted(names)


@pytest.mark.skipif(shutil.which("nm") is None, reason="nm (binutils) is not installed")
def test_every_exported_function_is_bound():
    exported = exported_functions(N.library_path)
    assert len(exported) > 40
    missing = sorted(set(exported) - set(N.BOUND))
    assert not missing, (
        f"{len(missing)} function(s) exported by {N.library_path} are not bound in "
        f"bindings/python/react_c/_native.py: {', '.join(missing)}"
    )


def test_every_header_function_is_declared():
    declared = header_functions()
    assert "rc_world_step" in declared  # the parser works
    missing = sorted(set(declared) - set(N.DECLARED))
    assert not missing, (
        f"{len(missing)} function(s) declared RC_API in include/ have no prototype in "
        f"bindings/python/react_c/_native.py: {', '.join(missing)}"
    )


def test_no_declared_function_is_missing_from_the_library():
    assert not N.MISSING, f"the library lacks: {', '.join(N.MISSING)} (an older build?)"


def test_nothing_bound_that_the_header_does_not_declare():
    extra = sorted(set(N.DECLARED) - set(header_functions()))
    assert not extra, f"bound but not in the headers (removed from the ABI?): {', '.join(extra)}"
