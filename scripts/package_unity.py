#!/usr/bin/env python3
"""Builds the Unity package (UPM layout) of react_c:

  python3 scripts/package_unity.py [--linux-lib PATH] [--windows-lib PATH]
                                   [--allow-missing-windows] [--out DIR] [--no-tarball]

  --linux-lib PATH         libreact_c.so for Linux x86_64 (default: build/libreact_c.so)
  --windows-lib PATH       react_c.dll for Windows x86_64 (default: build-mingw/react_c.dll,
                           the MinGW-w64 cross-build)
  --allow-missing-windows  build without the DLL when there is none (a Linux-only package, for
                           local use); without it a missing DLL is an error
  --out DIR                where to write (default: build/unity)
  --no-tarball             only the folder, no .tgz

Writes DIR/com.reactc.reactc/ (removed and rebuilt every run) and DIR/com.reactc.reactc-<version>.tgz
(the same files under package/, what Unity's "Add package from tarball..." takes):

  package.json                     name, version (RC_VERSION_* of include/react_c.h), displayName,
                                   description, unity, license, samples
  README.md, CHANGELOG.md          the package's documentation; the repository's CHANGELOG.md
  LICENSE*, THIRD_PARTY_NOTICES*   copied from the repository root when they exist
  Runtime/ReactC.asmdef            the runtime assembly (no unsafe code is needed)
  Runtime/*.cs                     bindings/csharp/*.cs
  Runtime/Plugins/x86_64/libreact_c.so   PluginImporter: Linux x86_64 player and the Editor on Linux
  Runtime/Plugins/x86_64/react_c.dll     PluginImporter: Windows x86_64 player and the Editor on Windows
  Samples~/ReactiveHumanoid/       samples/unity/ (ReactiveHumanoid.cs, README.md)

Every file and folder Unity imports gets a .meta whose GUID is derived from the package name and
the path (so a second run writes the same package, byte for byte, and a project that used one
version keeps its references with the next). Samples~ is hidden from Unity (its name ends in ~)
and has no .meta itself; the files in it have theirs, so an imported sample keeps stable GUIDs.
"""
from __future__ import annotations

import argparse
import gzip
import hashlib
import io
import json
import re
import shutil
import struct
import sys
import tarfile
from pathlib import Path
from typing import Dict, List, Optional

REPO = Path(__file__).resolve().parent.parent
PACKAGE_NAME = "com.reactc.reactc"
UNITY_MIN = "2020.3"
SAMPLE_DIR = "Samples~/ReactiveHumanoid"
PLUGIN_DIR = "Runtime/Plugins/x86_64"
TAR_MTIME = 1700000000  # fixed, so the tarball is reproducible


class PackageError(Exception):
    """A required input is missing or wrong; the message says which and what to do."""


def header_version(repo: Path = REPO) -> str:
    text = (repo / "include" / "react_c.h").read_text()
    parts = []
    for key in ("MAJOR", "MINOR", "PATCH"):
        m = re.search(rf"^#define RC_VERSION_{key}\s+(\d+)", text, flags=re.M)
        if not m:
            raise PackageError(f"include/react_c.h has no RC_VERSION_{key}")
        parts.append(m.group(1))
    return ".".join(parts)


def guid_for(relpath: str) -> str:
    """A Unity GUID (32 lowercase hex digits) derived from the package name and the path."""
    return hashlib.md5(f"{PACKAGE_NAME}/{relpath}".encode("utf-8")).hexdigest()


# ---------------------------------------------------------------------------------------------
# binaries
# ---------------------------------------------------------------------------------------------


def elf_machine(data: bytes) -> Optional[int]:
    """e_machine of a 64-bit little-endian ELF file (62 = x86-64), or None if it is not one."""
    if len(data) < 20 or data[:4] != b"\x7fELF" or data[4] != 2 or data[5] != 1:
        return None
    return struct.unpack_from("<H", data, 18)[0]


def pe_machine(data: bytes) -> Optional[int]:
    """The COFF machine of a PE file (0x8664 = x86-64), or None if it is not one."""
    if len(data) < 64 or data[:2] != b"MZ":
        return None
    off = struct.unpack_from("<I", data, 0x3C)[0]
    if off + 6 > len(data) or data[off : off + 4] != b"PE\0\0":
        return None
    return struct.unpack_from("<H", data, off + 4)[0]


def check_linux_lib(path: Optional[Path]) -> Path:
    if path is None or not path.is_file():
        raise PackageError(
            f"package_unity: the Linux library {path} does not exist. Build it "
            "(cmake -S . -B build -DCMAKE_BUILD_TYPE=Release && cmake --build build -j2) or pass --linux-lib PATH."
        )
    if elf_machine(path.read_bytes()) != 62:
        raise PackageError(f"package_unity: {path} is not a 64-bit x86-64 ELF shared library (--linux-lib)")
    return path


def check_windows_lib(path: Optional[Path], allow_missing: bool) -> Optional[Path]:
    if path is None or not path.is_file():
        if allow_missing:
            print(f"package_unity: WARNING: no Windows DLL at {path}: the package is Linux-only", file=sys.stderr)
            return None
        raise PackageError(
            f"package_unity: the Windows library {path} does not exist. Cross-build it with MinGW-w64 "
            "(expected at build-mingw/react_c.dll) and pass --windows-lib PATH, or pass "
            "--allow-missing-windows for a Linux-only package."
        )
    if pe_machine(path.read_bytes()) != 0x8664:
        raise PackageError(f"package_unity: {path} is not an x86-64 PE DLL (--windows-lib)")
    return path


# ---------------------------------------------------------------------------------------------
# .meta files
# ---------------------------------------------------------------------------------------------

_TAIL = "  userData: \n  assetBundleName: \n  assetBundleVariant: \n"


def _head(relpath: str) -> str:
    return f"fileFormatVersion: 2\nguid: {guid_for(relpath)}\n"


def folder_meta(relpath: str) -> str:
    return _head(relpath) + "folderAsset: yes\nDefaultImporter:\n  externalObjects: {}\n" + _TAIL


def script_meta(relpath: str) -> str:
    return (
        _head(relpath)
        + "MonoImporter:\n  externalObjects: {}\n  serializedVersion: 2\n  defaultReferences: []\n"
        + "  executionOrder: 0\n  icon: {instanceID: 0}\n"
        + _TAIL
    )


def asmdef_meta(relpath: str) -> str:
    return _head(relpath) + "AssemblyDefinitionImporter:\n  externalObjects: {}\n" + _TAIL


def text_meta(relpath: str) -> str:
    return _head(relpath) + "TextScriptImporter:\n  externalObjects: {}\n" + _TAIL


def default_meta(relpath: str) -> str:
    return _head(relpath) + "DefaultImporter:\n  externalObjects: {}\n" + _TAIL


# The players and the Editor a native plugin is enabled for. Standalone targets: Linux64, Win64
# (x86_64), Win (32-bit), OSXUniversal; the Editor entry names the OS it loads in.
PLUGIN_PLATFORMS = {
    "linux": {"editor_os": "Linux", "standalone": "Linux64"},
    "windows": {"editor_os": "Windows", "standalone": "Win64"},
}


def plugin_meta(relpath: str, kind: str) -> str:
    p = PLUGIN_PLATFORMS[kind]
    enabled = {"Linux64": 0, "OSXUniversal": 0, "Win": 0, "Win64": 0}
    enabled[p["standalone"]] = 1
    exclude = "".join(
        f"        Exclude {name}: {0 if on else 1}\n" for name, on in [("Editor", 1)] + sorted(enabled.items())
    )
    standalone = "".join(
        "  - first:\n"
        f"      Standalone: {name}\n"
        "    second:\n"
        f"      enabled: {on}\n"
        "      settings:\n"
        f"        CPU: {'x86_64' if on else 'None'}\n"
        for name, on in sorted(enabled.items())
    )
    return (
        _head(relpath)
        + "PluginImporter:\n"
        "  externalObjects: {}\n"
        "  serializedVersion: 2\n"
        "  iconMap: {}\n"
        "  executionOrder: {}\n"
        "  defineConstraints: []\n"
        "  isPreloaded: 0\n"
        "  isOverridable: 0\n"
        "  isExplicitlyReferenced: 0\n"
        "  validateReferences: 1\n"
        "  platformData:\n"
        "  - first:\n"
        "      : Any\n"
        "    second:\n"
        "      enabled: 0\n"
        "      settings:\n" + exclude + "  - first:\n"
        "      Any: \n"
        "    second:\n"
        "      enabled: 0\n"
        "      settings: {}\n"
        "  - first:\n"
        "      Editor: Editor\n"
        "    second:\n"
        "      enabled: 1\n"
        "      settings:\n"
        "        CPU: x86_64\n"
        "        DefaultValueInitialized: true\n"
        f"        OS: {p['editor_os']}\n" + standalone + _TAIL
    )


def meta_for(relpath: str, is_dir: bool) -> str:
    if is_dir:
        return folder_meta(relpath)
    name = relpath.rsplit("/", 1)[-1]
    if name.endswith(".cs"):
        return script_meta(relpath)
    if name.endswith(".asmdef"):
        return asmdef_meta(relpath)
    if name.endswith(".so"):
        return plugin_meta(relpath, "linux")
    if name.endswith(".dll"):
        return plugin_meta(relpath, "windows")
    if name.endswith((".json", ".md", ".txt")):
        return text_meta(relpath)
    return default_meta(relpath)


def needs_meta(relpath: str) -> bool:
    """Every file and folder Unity imports: not a .meta, not a folder named ...~ (hidden)."""
    return not relpath.endswith(".meta") and not relpath.rsplit("/", 1)[-1].endswith("~")


# ---------------------------------------------------------------------------------------------
# contents
# ---------------------------------------------------------------------------------------------


def package_json(version: str) -> Dict:
    return {
        "name": PACKAGE_NAME,
        "version": version,
        "displayName": "react_c Reactive Characters",
        "description": (
            "Physically reactive humanoid characters: pushed, a character takes balance-recovery "
            "steps, turns, blends back into its animation, or falls as a ragdoll. The react_c C "
            "library (ODE inside) with its C# binding and Unity helpers (frame conversion, "
            "Humanoid bone mapping)."
        ),
        "unity": UNITY_MIN,
        "license": "MIT",
        "keywords": ["physics", "animation", "ragdoll", "balance", "active ragdoll", "humanoid"],
        "author": {"name": "the react_c developers"},
        "samples": [
            {
                "displayName": "Reactive Humanoid",
                "description": (
                    "A MonoBehaviour that drives a Humanoid from its Animator, pushes it where you "
                    "click and writes the simulated pose back; both input systems."
                ),
                "path": SAMPLE_DIR,
            }
        ],
    }


ASMDEF = {
    "name": "ReactC",
    "rootNamespace": "ReactC",
    "references": [],
    "includePlatforms": [],
    "excludePlatforms": [],
    "allowUnsafeCode": False,  # the binding's structs are blittable without unsafe code
    "overrideReferences": False,
    "precompiledReferences": [],
    "autoReferenced": True,
    "defineConstraints": [],
    "versionDefines": [],
    "noEngineReferences": False,
}


def package_readme(version: str, has_windows: bool) -> str:
    platforms = "Linux x86_64 and Windows x86_64" if has_windows else "Linux x86_64 (this build has no Windows DLL)"
    return f"""# react_c Reactive Characters ({PACKAGE_NAME} {version})

Physically reactive humanoid characters for Unity: pushed, a character takes balance-recovery
steps, turns when pushed from the side, blends back into its animation, or falls as a ragdoll.
The native react_c library (ODE linked in) for {platforms}, its C# binding
(`Runtime/`, assembly `ReactC`) and Unity helpers (`ReactC.Unity.UnityFrame`,
`ReactC.Unity.HumanoidMap`).

Install: **Window > Package Manager > + > Add package from tarball...** and pick
`{PACKAGE_NAME}-{version}.tgz` (or **Add package from disk...** and pick this folder's
`package.json`). Then **Samples > Reactive Humanoid > Import** in the package's page, and add
**react_c > Reactive Humanoid** to a Humanoid character (see the sample's README.md).

API: every C call is in `ReactC.Native`; `ReactC.World`, `ReactC.Character` and `ReactC.Motion`
are IDisposable wrappers. The library is right-handed (Y up, the character faces +Z); convert
at the edge with `ReactC.Unity.UnityFrame`.
"""


def collect(repo: Path, linux_lib: Path, windows_lib: Optional[Path], version: str) -> Dict[str, bytes]:
    """Package-relative path -> contents, for every file (no .meta yet)."""
    files: Dict[str, bytes] = {}
    files["package.json"] = (json.dumps(package_json(version), indent=2) + "\n").encode()
    files["README.md"] = package_readme(version, windows_lib is not None).encode()
    if (repo / "CHANGELOG.md").is_file():
        files["CHANGELOG.md"] = (repo / "CHANGELOG.md").read_bytes()
    for pattern in ("LICENSE*", "THIRD_PARTY_NOTICES*"):
        for p in sorted(repo.glob(pattern)):
            if p.is_file():
                files[p.name] = p.read_bytes()
    files["Runtime/ReactC.asmdef"] = (json.dumps(ASMDEF, indent=2) + "\n").encode()
    sources = sorted((repo / "bindings" / "csharp").glob("*.cs"))
    if not sources:
        raise PackageError("package_unity: no bindings/csharp/*.cs")
    for p in sources:
        files[f"Runtime/{p.name}"] = p.read_bytes()
    files[f"{PLUGIN_DIR}/libreact_c.so"] = linux_lib.resolve().read_bytes()
    if windows_lib is not None:
        files[f"{PLUGIN_DIR}/react_c.dll"] = windows_lib.resolve().read_bytes()
    sample = repo / "samples" / "unity"
    for p in sorted(sample.iterdir()):
        if p.is_file() and p.suffix in (".cs", ".md"):
            files[f"{SAMPLE_DIR}/{p.name}"] = p.read_bytes()
    if f"{SAMPLE_DIR}/ReactiveHumanoid.cs" not in files:
        raise PackageError("package_unity: samples/unity/ReactiveHumanoid.cs is missing")
    return files


def with_metas(files: Dict[str, bytes]) -> Dict[str, bytes]:
    """files plus a .meta for every file and every folder that needs one."""
    out = dict(files)
    folders = set()
    for rel in files:
        parts = rel.split("/")
        for i in range(1, len(parts)):
            folders.add("/".join(parts[:i]))
    for rel in sorted(set(files) | folders):
        if needs_meta(rel):
            out[rel + ".meta"] = meta_for(rel, rel in folders).encode()
    return out


def write_tree(root: Path, files: Dict[str, bytes]) -> None:
    if root.exists():
        shutil.rmtree(root)
    for rel in sorted(files):
        dest = root / rel
        dest.parent.mkdir(parents=True, exist_ok=True)
        dest.write_bytes(files[rel])


def write_tarball(path: Path, files: Dict[str, bytes]) -> None:
    """An npm-style tarball (everything under package/), reproducible: sorted entries, fixed
    times and owners, a gzip header without a time stamp."""
    raw = io.BytesIO()
    with tarfile.open(fileobj=raw, mode="w", format=tarfile.USTAR_FORMAT) as tar:
        dirs = sorted({"/".join(r.split("/")[:i]) for r in files for i in range(1, r.count("/") + 1)})
        for d in dirs:
            info = tarfile.TarInfo(f"package/{d}")
            info.type, info.mode, info.mtime = tarfile.DIRTYPE, 0o755, TAR_MTIME
            tar.addfile(info)
        for rel in sorted(files):
            info = tarfile.TarInfo(f"package/{rel}")
            info.size, info.mode, info.mtime = len(files[rel]), 0o644, TAR_MTIME
            tar.addfile(info, io.BytesIO(files[rel]))
    with open(path, "wb") as fh:
        with gzip.GzipFile(filename="", mode="wb", fileobj=fh, mtime=0) as gz:
            gz.write(raw.getvalue())


def build(
    out: Path,
    linux_lib: Optional[Path],
    windows_lib: Optional[Path],
    allow_missing_windows: bool = False,
    tarball: bool = True,
    repo: Path = REPO,
) -> Path:
    """Builds the package; returns its folder. Raises PackageError with a message."""
    linux = check_linux_lib(linux_lib)
    windows = check_windows_lib(windows_lib, allow_missing_windows)
    version = header_version(repo)
    files = with_metas(collect(repo, linux, windows, version))
    root = out / PACKAGE_NAME
    out.mkdir(parents=True, exist_ok=True)
    write_tree(root, files)
    tgz = out / f"{PACKAGE_NAME}-{version}.tgz"
    if tarball:
        write_tarball(tgz, files)
    elif tgz.exists():
        tgz.unlink()
    return root


def main(argv: Optional[List[str]] = None) -> int:
    ap = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    ap.add_argument("--linux-lib", type=Path, default=REPO / "build" / "libreact_c.so")
    ap.add_argument("--windows-lib", type=Path, default=REPO / "build-mingw" / "react_c.dll")
    ap.add_argument("--allow-missing-windows", action="store_true")
    ap.add_argument("--out", type=Path, default=REPO / "build" / "unity")
    ap.add_argument("--no-tarball", action="store_true")
    args = ap.parse_args(argv)
    try:
        root = build(args.out, args.linux_lib, args.windows_lib, args.allow_missing_windows, not args.no_tarball)
    except PackageError as e:
        print(e, file=sys.stderr)
        return 1
    count = sum(1 for p in root.rglob("*") if p.is_file())
    print(f"package_unity: {root} ({count} files)")
    if not args.no_tarball:
        print(f"package_unity: {args.out / f'{PACKAGE_NAME}-{header_version()}.tgz'}")
    return 0


if __name__ == "__main__":
    sys.exit(main())
