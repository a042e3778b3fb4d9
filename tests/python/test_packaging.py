"""One version everywhere (header, CMake, Python package, C# constants, changelog), and the
SONAME the ABI policy (docs/ABI.md) promises: libreact_c.so.<major>."""
import re
import shutil
import subprocess
import sys

import pytest

import react_c as rc
from react_c import _native as N

from conftest import REPO


def header_version():
    text = (REPO / "include" / "react_c.h").read_text()
    return tuple(int(re.search(rf"#define RC_VERSION_{k}\s+(\d+)", text).group(1)) for k in ("MAJOR", "MINOR", "PATCH"))


def test_one_version_everywhere():
    v = header_version()
    text = ".".join(map(str, v))
    cmake = re.search(r"project\(\s*react_c\s+VERSION\s+([0-9.]+)", (REPO / "CMakeLists.txt").read_text()).group(1)
    assert cmake == text
    pyproject = re.search(r'^version\s*=\s*"([^"]+)"', (REPO / "bindings/python/pyproject.toml").read_text(), re.M).group(1)
    assert pyproject == text == rc.__version__
    assert (rc.VERSION_MAJOR, rc.VERSION_MINOR, rc.VERSION_PATCH) == v
    cs = (REPO / "bindings/csharp/ReactC.cs").read_text()
    m = re.search(r"VERSION_MAJOR = (\d+), VERSION_MINOR = (\d+), VERSION_PATCH = (\d+)", cs)
    assert tuple(map(int, m.groups())) == v
    assert rc.version_string() == text


def test_changelog_has_unreleased_and_this_version():
    log = (REPO / "CHANGELOG.md").read_text()
    headings = re.findall(r"^## (.+)$", log, re.M)
    assert headings[0] == "Unreleased"
    v = ".".join(map(str, header_version()))
    assert any(h.split()[0] == v for h in headings[1:]), headings
    for needed in ("rc_phase_name", "rc_event_name", "package_unity.py", "build_wheel.sh"):
        assert needed in log.split("## " + v)[0], needed


def test_readme_links_the_abi_policy_and_the_changelog():
    readme = (REPO / "README.md").read_text()
    assert "docs/ABI.md" in readme and "CHANGELOG.md" in readme
    assert (REPO / "docs" / "ABI.md").is_file()


@pytest.mark.skipif(not sys.platform.startswith("linux") or shutil.which("readelf") is None, reason="ELF only")
def test_soname_is_the_major_version():
    out = subprocess.run(["readelf", "-d", N.library_path], check=True, capture_output=True, text=True).stdout
    soname = re.search(r"\(SONAME\)\s+Library soname: \[([^\]]+)\]", out).group(1)
    assert soname == f"libreact_c.so.{header_version()[0]}"
