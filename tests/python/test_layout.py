"""Every ctypes mirror against the loaded library's own sizeof/offsetof, and against the header."""
import ctypes

import pytest

import react_c
from react_c import _native as N

from conftest import header_defines, header_structs


def _native_knows(name):
    if react_c.struct_size(name) == -1:
        # The ctypes mirror is still checked against the compiler below; the library's own
        # table (src/abi_layout.c) should list it too.
        pytest.xfail(f"rc_struct_size does not know {name} (src/abi_layout.c lacks it)")


@pytest.mark.parametrize("name", sorted(N.STRUCTS))
def test_struct_size_matches_native(name):
    _native_knows(name)
    assert ctypes.sizeof(N.STRUCTS[name]) == react_c.struct_size(name)


@pytest.mark.parametrize("name", sorted(N.STRUCTS))
def test_every_field_offset_matches_native(name):
    _native_knows(name)
    cls = N.STRUCTS[name]
    for field, *_ in cls._fields_:
        native = react_c.struct_offset(name, field)
        assert native != -1, f"the library does not know {name}.{field}"
        assert getattr(cls, field).offset == native, f"{name}.{field}"


@pytest.mark.parametrize("name", sorted(N.STRUCTS))
def test_field_sizes_cover_the_struct(name):
    # no field is mistyped: consecutive offsets leave no gap but C alignment padding
    cls = N.STRUCTS[name]
    end = 0
    for field, ctype in cls._fields_:
        off = getattr(cls, field).offset
        assert 0 <= off - end < ctypes.alignment(ctype), f"{name}.{field}: gap {off - end}"
        end = off + ctypes.sizeof(ctype)
    assert 0 <= ctypes.sizeof(cls) - end < ctypes.alignment(cls)


def test_unknown_names_are_minus_one():
    assert react_c.struct_size("rc_no_such_struct") == -1
    assert react_c.struct_offset("rc_pose", "no_such_field") == -1
    assert react_c.struct_offset("rc_no_such_struct", "index1") == -1
    assert N.rc_struct_size(None) == -1
    assert N.rc_struct_offset(None, None) == -1


def test_every_header_struct_is_mirrored_with_its_fields_in_order():
    structs = header_structs()
    assert "rc_pose" in structs  # the parser works
    missing = sorted(set(structs) - set(N.STRUCTS))
    assert not missing, f"structs in the header with no ctypes mirror: {', '.join(missing)}"
    for name, fields in structs.items():
        mirrored = [f for f, *_ in N.STRUCTS[name]._fields_]
        assert mirrored == fields, f"{name}: header fields {fields}, mirror {mirrored}"


def test_every_integer_define_is_mirrored():
    defines = header_defines()
    assert defines["BODY_COUNT"] == 14
    wrong = {}
    for name, value in defines.items():
        if getattr(react_c, name, None) != value:
            wrong[name] = (value, getattr(react_c, name, "missing"))
    assert not wrong, f"RC_* defines not mirrored (header value, python value): {wrong}"


def test_version_matches_header():
    assert react_c.VERSION == (react_c.VERSION_MAJOR << 16) | (react_c.VERSION_MINOR << 8) | react_c.VERSION_PATCH
    assert react_c.version() >> 16 == react_c.VERSION_MAJOR


def test_layout_against_the_c_compiler(tmp_path):
    """Independent of the library's own layout table: compile the headers' structs and print
    sizeof/offsetof of every field, then compare with the ctypes mirrors."""
    import shutil
    import subprocess

    from conftest import REPO

    cc = shutil.which("cc") or shutil.which("gcc") or shutil.which("clang")
    if cc is None:
        pytest.skip("no C compiler")
    structs = header_structs()
    lines = ["#include <stdio.h>", "#include <stddef.h>", '#include "react_c.h"']
    lines += ['#include "%s"' % p.name for p in sorted((REPO / "include").glob("react_c_*.h"))]
    lines.append("int main(void) {")
    for name, fields in structs.items():
        lines.append(f'printf("{name} - %zu\\n", sizeof({name}));')
        for f in fields:
            lines.append(f'printf("{name} {f} %zu\\n", offsetof({name}, {f}));')
    lines.append("return 0; }")
    src = tmp_path / "layout.c"
    src.write_text("\n".join(lines))
    exe = tmp_path / "layout"
    subprocess.run([cc, "-std=c11", "-I", str(REPO / "include"), str(src), "-o", str(exe)], check=True)
    out = subprocess.run([str(exe)], check=True, capture_output=True, text=True).stdout
    for line in out.splitlines():
        name, field, value = line.split()
        cls = N.STRUCTS[name]
        got = ctypes.sizeof(cls) if field == "-" else getattr(cls, field).offset
        assert got == int(value), f"{name}.{field}: C says {value}, ctypes {got}"
