"""The Unity package (scripts/package_unity.py) built into a temporary folder and checked by
scripts/check_unity_package.py: package.json, every .meta (guid, importer, plugin platforms),
a .meta for every file and folder and none orphaned, reproducible output; and the checker
itself catches broken packages."""
import json
import shutil
import struct
import subprocess
import sys
from pathlib import Path

import pytest

from react_c import _native as N

from conftest import REPO

sys.path.insert(0, str(REPO / "scripts"))
import check_unity_package as cu  # noqa: E402
import package_unity as pu  # noqa: E402

REAL_DLL = REPO / "build-mingw" / "react_c.dll"


def fake_dll(path: Path) -> Path:
    """A minimal PE header for x86-64 (what the packager and checker look at), not a real DLL."""
    data = bytearray(256)
    data[0:2] = b"MZ"
    struct.pack_into("<I", data, 0x3C, 0x80)
    data[0x80:0x84] = b"PE\0\0"
    struct.pack_into("<H", data, 0x84, 0x8664)
    path.write_bytes(bytes(data))
    return path


@pytest.fixture(scope="module")
def linux_lib():
    return Path(N.library_path).resolve()


@pytest.fixture(scope="module")
def windows_lib(tmp_path_factory):
    return REAL_DLL if REAL_DLL.is_file() else fake_dll(tmp_path_factory.mktemp("dll") / "react_c.dll")


@pytest.fixture(scope="module")
def package(tmp_path_factory, linux_lib, windows_lib):
    out = tmp_path_factory.mktemp("unity")
    return pu.build(out, linux_lib, windows_lib)


def problems(root, **kw):
    return {name: p for name, p in cu.run_checks(root, REPO, **kw) if p is not None}


def test_the_package_passes_every_check(package):
    results = cu.run_checks(package, REPO)
    assert len(results) >= 10
    assert problems(package) == {}
    data = json.loads((package / "package.json").read_text())
    assert data["name"] == "com.reactc.reactc" and data["version"] == pu.header_version()
    assert (package / data["samples"][0]["path"] / "ReactiveHumanoid.cs").is_file()
    for rel in ("Runtime/ReactC.cs", "Runtime/ReactC.Native.cs", "Runtime/ReactC.Unity.cs", "Runtime/ReactC.asmdef",
                "Runtime/Plugins/x86_64/libreact_c.so", "Runtime/Plugins/x86_64/react_c.dll"):
        assert (package / rel).is_file() and (package / (rel + ".meta")).is_file(), rel
    assert not (package / "Samples~.meta").exists()
    for name in ("LICENSE", "THIRD_PARTY_NOTICES"):
        if (REPO / name).is_file():  # required once the repository has them
            assert (package / name).read_bytes() == (REPO / name).read_bytes()


def test_plugin_metas_name_their_platforms(package):
    so = cu.plugin_platforms(cu.parse_meta((package / "Runtime/Plugins/x86_64/libreact_c.so.meta").read_text()))
    dll = cu.plugin_platforms(cu.parse_meta((package / "Runtime/Plugins/x86_64/react_c.dll.meta").read_text()))
    assert so[("Editor", "Editor")]["settings"]["OS"] == "Linux"
    assert dll[("Editor", "Editor")]["settings"]["OS"] == "Windows"
    assert so[("Standalone", "Linux64")]["enabled"] == "1" and so[("Standalone", "Win64")]["enabled"] == "0"
    assert dll[("Standalone", "Win64")]["enabled"] == "1" and dll[("Standalone", "Linux64")]["enabled"] == "0"
    assert so[("Standalone", "Linux64")]["settings"]["CPU"] == "x86_64" == dll[("Standalone", "Win64")]["settings"]["CPU"]


def test_a_second_run_writes_the_same_package(tmp_path, package, linux_lib, windows_lib):
    again = pu.build(tmp_path, linux_lib, windows_lib)
    a = {p.relative_to(package).as_posix(): p.read_bytes() for p in package.rglob("*") if p.is_file()}
    b = {p.relative_to(again).as_posix(): p.read_bytes() for p in again.rglob("*") if p.is_file()}
    assert a == b
    tgz = f"{pu.PACKAGE_NAME}-{pu.header_version()}.tgz"
    assert (package.parent / tgz).read_bytes() == (tmp_path / tgz).read_bytes()
    # guids come from the path: different paths, different guids; the same path, the same guid
    assert pu.guid_for("Runtime/ReactC.cs") == pu.guid_for("Runtime/ReactC.cs") != pu.guid_for("Runtime/ReactC.Native.cs")


def _script(*args):
    return subprocess.run([sys.executable, str(REPO / "scripts" / "package_unity.py"), *map(str, args)],
                          capture_output=True, text=True)


def test_a_missing_windows_dll_is_an_error_unless_allowed(tmp_path, linux_lib):
    out = _script("--linux-lib", linux_lib, "--windows-lib", tmp_path / "none.dll", "--out", tmp_path / "u")
    assert out.returncode == 1
    assert "none.dll does not exist" in out.stderr and "--allow-missing-windows" in out.stderr
    assert not (tmp_path / "u" / pu.PACKAGE_NAME).exists()
    out = _script("--linux-lib", linux_lib, "--windows-lib", tmp_path / "none.dll", "--out", tmp_path / "u",
                  "--allow-missing-windows")
    assert out.returncode == 0, out.stderr
    root = tmp_path / "u" / pu.PACKAGE_NAME
    assert not (root / "Runtime/Plugins/x86_64/react_c.dll").exists()
    assert problems(root, allow_missing_windows=True) == {}
    assert list(problems(root)) == ["react_c.dll: PluginImporter Windows x86_64 + Editor on Windows"]


def test_wrong_or_missing_binaries_are_refused(tmp_path, linux_lib):
    dll = fake_dll(tmp_path / "react_c.dll")
    out = _script("--linux-lib", dll, "--windows-lib", dll, "--out", tmp_path / "u")
    assert out.returncode == 1 and "is not a 64-bit x86-64 ELF" in out.stderr
    out = _script("--linux-lib", linux_lib, "--windows-lib", linux_lib, "--out", tmp_path / "u")
    assert out.returncode == 1 and "is not an x86-64 PE DLL" in out.stderr
    out = _script("--linux-lib", tmp_path / "nope.so", "--allow-missing-windows", "--out", tmp_path / "u")
    assert out.returncode == 1 and "nope.so does not exist" in out.stderr and "cmake" in out.stderr


def test_the_checker_catches_broken_packages(tmp_path, package):
    def broken(edit):
        root = tmp_path / f"case{len(list(tmp_path.iterdir()))}" / pu.PACKAGE_NAME
        shutil.copytree(package, root)
        tgz = f"{pu.PACKAGE_NAME}-{pu.header_version()}.tgz"
        shutil.copyfile(package.parent / tgz, root.parent / tgz)
        edit(root)
        return problems(root)

    meta_check = "every file and folder has a .meta, none orphaned"
    assert meta_check in broken(lambda r: (r / "Runtime/ReactC.cs.meta").unlink())
    assert meta_check in broken(lambda r: (r / "Runtime/Gone.cs.meta").write_text((r / "Runtime/ReactC.cs.meta").read_text()))
    assert meta_check in broken(lambda r: (r / "Samples~.meta").write_text((r / "Runtime.meta").read_text()))
    assert "guids unique" in broken(
        lambda r: (r / "Runtime/ReactC.cs.meta").write_text((r / "Runtime/ReactC.Unity.cs.meta").read_text()))
    assert "every .meta parses: fileFormatVersion 2, guid" in broken(
        lambda r: (r / "README.md.meta").write_text((r / "README.md.meta").read_text().replace("guid: ", "guid: x")))
    so_meta = "Runtime/Plugins/x86_64/libreact_c.so.meta"
    assert "libreact_c.so: PluginImporter Linux x86_64 + Editor on Linux" in broken(
        lambda r: (r / so_meta).write_text((r / so_meta).read_text().replace("OS: Linux", "OS: Windows")))
    assert "libreact_c.so: PluginImporter Linux x86_64 + Editor on Linux" in broken(
        lambda r: (r / so_meta).write_text((r / so_meta).read_text().replace("Exclude Win64: 1", "Exclude Win64: 0")))

    def bad_version(r):
        data = json.loads((r / "package.json").read_text())
        data["version"] = "9.9.9"
        data["samples"][0]["path"] = "Samples~/Nothing"
        (r / "package.json").write_text(json.dumps(data))

    assert "package.json: fields, version, samples" in broken(bad_version)
    assert "Runtime: the C# binding and its asmdef" in broken(lambda r: (r / "Runtime/ReactC.cs").write_text("//"))
    assert "tarball: the folder's files under package/" in broken(lambda r: (r / "README.md").write_text("changed"))


def test_meta_parser_reads_unity_yaml():
    text = ("fileFormatVersion: 2\nguid: 0123456789abcdef0123456789abcdef\nPluginImporter:\n"
            "  iconMap: {}\n  defineConstraints: []\n  icon: {instanceID: 0}\n  platformData:\n"
            "  - first:\n      : Any\n    second:\n      enabled: 0\n      settings:\n        Exclude Win: 1\n"
            "  - first:\n      Any: \n    second:\n      settings: {}\n  userData: \n")
    d = cu.parse_meta(text)
    assert d["fileFormatVersion"] == "2" and d["PluginImporter"]["icon"] == {"instanceID": "0"}
    pd = d["PluginImporter"]["platformData"]
    assert pd[0]["first"] == {"": "Any"} and pd[0]["second"]["settings"]["Exclude Win"] == "1"
    assert pd[1]["first"] == {"Any": ""} and pd[1]["second"]["settings"] == {}
    assert d["PluginImporter"]["userData"] == ""
    with pytest.raises(cu.MetaError):
        cu.parse_meta("a: 1\n   b: 2\n")  # stray indentation
    with pytest.raises(cu.MetaError):
        cu.parse_meta("a: 1\na: 2\n")
