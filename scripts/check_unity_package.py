#!/usr/bin/env python3
"""Checks a Unity package built by scripts/package_unity.py:

  python3 scripts/check_unity_package.py PACKAGE_DIR [--repo DIR] [--allow-missing-windows]

- package.json: valid JSON; name, version (= RC_VERSION_* of include/react_c.h and CMake's
  project version), displayName, description, unity ("YYYY.N"), license (MIT); every sample's
  path exists under Samples~/ and holds a script;
- every .meta parses (the YAML subset Unity writes), has fileFormatVersion 2 and a guid of 32
  lowercase hex digits, unique in the package; folder metas say folderAsset yes; .cs files have
  a MonoImporter, .asmdef an AssemblyDefinitionImporter;
- the native plugins have PluginImporter metas: libreact_c.so enabled for the Linux x86_64
  player and the Editor on Linux only, react_c.dll for the Windows x86_64 player and the Editor
  on Windows only, CPU x86_64; the binaries are ELF x86-64 / PE x86-64;
- every file and folder Unity imports has a .meta, and no .meta is orphaned (Samples~ itself,
  hidden from Unity, has none);
- Runtime/ has bindings/csharp/*.cs byte for byte and an asmdef (allowUnsafeCode true if any
  of the sources uses unsafe code); Samples~ has samples/unity's files byte for byte; LICENSE*
  and THIRD_PARTY_NOTICES* are there when the repository root has them;
- the tarball beside the folder (if any) holds exactly the folder's files under package/.

Prints one line per check and "unity package: N passed, M failed"; exit code 1 if any failed.
"""
from __future__ import annotations

import argparse
import json
import re
import sys
import tarfile
from pathlib import Path
from typing import Any, Callable, Dict, List, Optional, Tuple

REPO = Path(__file__).resolve().parent.parent
sys.path.insert(0, str(Path(__file__).resolve().parent))
import package_unity as pu  # noqa: E402

GUID = re.compile(r"^[0-9a-f]{32}$")

# ---------------------------------------------------------------------------------------------
# The YAML subset of Unity's .meta files: block mappings, block sequences ("- " items, also at
# the parent key's indent), empty keys (": Any"), and the inline forms {}, [] and {a: b}.
# ---------------------------------------------------------------------------------------------


class MetaError(Exception):
    pass


def _scalar(text: str) -> Any:
    text = text.strip()
    if text == "{}":
        return {}
    if text == "[]":
        return []
    if text.startswith("{") and text.endswith("}"):
        out = {}
        for part in text[1:-1].split(","):
            k, sep, v = part.partition(":")
            if not sep:
                raise MetaError(f"bad inline mapping {text!r}")
            out[k.strip()] = v.strip()
        return out
    if text.startswith(("[", "{", "'", '"', "&", "*", "!", "|", ">")):
        raise MetaError(f"unsupported YAML value {text!r}")
    return text


def _split_key(content: str, lineno: int) -> Tuple[str, str]:
    if content == ":" or content.startswith(": "):
        return "", content[1:]
    m = re.match(r"^([^:]*?):(?: (.*)|)$", content)
    if not m:
        raise MetaError(f"line {lineno}: expected 'key: value', got {content!r}")
    return m.group(1), m.group(2) or ""


def parse_meta(text: str) -> Dict[str, Any]:
    lines: List[Tuple[int, str, int]] = []
    for n, raw in enumerate(text.split("\n"), start=1):
        if not raw.strip() or raw.lstrip().startswith("#"):
            continue
        if "\t" in raw[: len(raw) - len(raw.lstrip())]:
            raise MetaError(f"line {n}: tab in the indentation")
        lines.append((len(raw) - len(raw.lstrip(" ")), raw.strip(" ").rstrip("\r"), n))
    pos = 0

    def block(indent: int) -> Any:
        nonlocal pos
        if pos < len(lines) and lines[pos][0] == indent and (lines[pos][1] == "-" or lines[pos][1].startswith("- ")):
            items = []
            while pos < len(lines) and lines[pos][0] == indent and (lines[pos][1] == "-" or lines[pos][1].startswith("- ")):
                ind, content, n = lines[pos]
                rest = content[1:].lstrip(" ")
                inner = ind + (len(content) - len(rest))
                lines[pos] = (inner, rest, n)  # the item's first line, at its own indent
                items.append(block(inner))
            return items
        out: Dict[str, Any] = {}
        while pos < len(lines) and lines[pos][0] == indent and not lines[pos][1].startswith("- "):
            _, content, n = lines[pos]
            key, value = _split_key(content, n)
            if key in out:
                raise MetaError(f"line {n}: duplicate key {key!r}")
            pos += 1
            if value.strip():
                out[key] = _scalar(value)
            elif pos < len(lines) and (lines[pos][0] > indent or (lines[pos][0] == indent and lines[pos][1].startswith("- "))):
                out[key] = block(lines[pos][0])
            else:
                out[key] = ""
        return out

    result = block(lines[0][0] if lines else 0)
    if pos != len(lines):
        raise MetaError(f"line {lines[pos][2]}: unexpected indentation")
    if not isinstance(result, dict):
        raise MetaError("the top level is not a mapping")
    return result


def plugin_platforms(meta: Dict[str, Any]) -> Dict[Tuple[str, str], Dict[str, Any]]:
    """PluginImporter.platformData as {(first key, first value): second}."""
    out = {}
    for item in meta["PluginImporter"]["platformData"]:
        (k, v), = item["first"].items()
        out[(k, v)] = item["second"]
    return out


# ---------------------------------------------------------------------------------------------
# checks
# ---------------------------------------------------------------------------------------------

EXPECTED_PLUGINS = {
    "libreact_c.so": {"editor_os": "Linux", "standalone": "Linux64", "machine": ("elf", 62)},
    "react_c.dll": {"editor_os": "Windows", "standalone": "Win64", "machine": ("pe", 0x8664)},
}


def cmake_version(repo: Path) -> Optional[str]:
    m = re.search(r"project\(\s*react_c\s+VERSION\s+([0-9.]+)", (repo / "CMakeLists.txt").read_text())
    return m.group(1) if m else None


def run_checks(root: Path, repo: Path = REPO, allow_missing_windows: bool = False) -> List[Tuple[str, Optional[str]]]:
    """[(check name, None if it passed or what is wrong)]."""
    results: List[Tuple[str, Optional[str]]] = []

    def check(name: str, fn: Callable[[], Optional[str]]) -> None:
        try:
            problem = fn()
        except Exception as e:  # a failed check, not a crash of the checker
            problem = f"{type(e).__name__}: {e}"
        results.append((name, problem))

    all_paths = sorted(p.relative_to(root).as_posix() for p in root.rglob("*"))
    metas = [p for p in all_paths if p.endswith(".meta")]
    assets = [p for p in all_paths if not p.endswith(".meta")]
    parsed: Dict[str, Dict[str, Any]] = {}

    def package_json() -> Optional[str]:
        data = json.loads((root / "package.json").read_text())
        problems = []
        for key in ("name", "version", "displayName", "description", "unity", "license"):
            if not isinstance(data.get(key), str) or not data[key].strip():
                problems.append(f"no {key}")
        if not re.fullmatch(r"[a-z0-9-]+(\.[a-z0-9-]+){2,}", data.get("name", "")):
            problems.append(f"name {data.get('name')!r} is not reverse-domain lowercase")
        version = pu.header_version(repo)
        if data.get("version") != version:
            problems.append(f"version {data.get('version')} but the header says {version}")
        if cmake_version(repo) not in (None, version):
            problems.append(f"CMake's project version {cmake_version(repo)} differs from the header's {version}")
        if not re.fullmatch(r"20\d\d\.\d+", data.get("unity", "")):
            problems.append(f"unity {data.get('unity')!r} is not YYYY.N")
        if data.get("license") != "MIT":
            problems.append(f"license {data.get('license')!r}")
        samples = data.get("samples")
        if not isinstance(samples, list) or not samples:
            problems.append("no samples")
        for s in samples or []:
            path = s.get("path", "")
            if not s.get("displayName") or not s.get("description"):
                problems.append(f"sample {path}: no displayName/description")
            if not path.startswith("Samples~/") or not (root / path).is_dir():
                problems.append(f"sample path {path!r} is not a folder under Samples~/")
            elif not list((root / path).glob("*.cs")):
                problems.append(f"sample {path} has no script")
        return "; ".join(problems) or None

    def metas_parse() -> Optional[str]:
        problems = []
        for m in metas:
            try:
                parsed[m] = parse_meta((root / m).read_text())
            except MetaError as e:
                problems.append(f"{m}: {e}")
                continue
            d = parsed[m]
            if d.get("fileFormatVersion") != "2":
                problems.append(f"{m}: fileFormatVersion {d.get('fileFormatVersion')!r}")
            if not GUID.match(str(d.get("guid", ""))):
                problems.append(f"{m}: guid {d.get('guid')!r}")
        return "; ".join(problems) or None

    def guids_unique() -> Optional[str]:
        seen: Dict[str, str] = {}
        dup = []
        for m, d in parsed.items():
            g = d.get("guid")
            if g in seen:
                dup.append(f"{m} and {seen[g]}")
            seen[g] = m
        if len(parsed) != len(metas):
            return "some metas did not parse"
        return ("duplicate guids: " + ", ".join(dup)) if dup else None

    def every_asset_has_a_meta() -> Optional[str]:
        need = [a for a in assets if pu.needs_meta(a)]
        missing = [a for a in need if a + ".meta" not in metas]
        orphans = [m for m in metas if m[: -len(".meta")] not in assets]
        hidden = [m for m in metas if not pu.needs_meta(m[: -len(".meta")])]
        problems = []
        if missing:
            problems.append(f"no .meta for {missing}")
        if orphans:
            problems.append(f"orphaned {orphans}")
        if hidden:
            problems.append(f"metas for hidden folders {hidden}")
        if "Samples~" not in assets:
            problems.append("no Samples~ folder")
        return "; ".join(problems) or None

    def importers() -> Optional[str]:
        problems = []
        for m, d in parsed.items():
            asset = m[: -len(".meta")]
            is_dir = (root / asset).is_dir()
            if is_dir and (d.get("folderAsset") != "yes" or "DefaultImporter" not in d):
                problems.append(f"{m}: a folder needs folderAsset: yes and a DefaultImporter")
            if not is_dir and d.get("folderAsset") == "yes":
                problems.append(f"{m}: folderAsset on a file")
            if asset.endswith(".cs") and "MonoImporter" not in d:
                problems.append(f"{m}: no MonoImporter")
            if asset.endswith(".asmdef") and "AssemblyDefinitionImporter" not in d:
                problems.append(f"{m}: no AssemblyDefinitionImporter")
            if asset.endswith((".so", ".dll")) and "PluginImporter" not in d:
                problems.append(f"{m}: no PluginImporter")
        return "; ".join(problems) or None

    def plugin(name: str) -> Callable[[], Optional[str]]:
        def fn() -> Optional[str]:
            want = EXPECTED_PLUGINS[name]
            rel = f"{pu.PLUGIN_DIR}/{name}"
            if not (root / rel).is_file():
                if name == "react_c.dll" and allow_missing_windows:
                    return None
                return f"{rel} is missing"
            data = (root / rel).read_bytes()
            kind, machine = want["machine"]
            got = pu.elf_machine(data) if kind == "elf" else pu.pe_machine(data)
            if got != machine:
                return f"{rel}: machine {got} (want {machine:#x})"
            d = parsed.get(rel + ".meta")
            if d is None:
                return f"{rel}.meta did not parse"
            plat = plugin_platforms(d)
            problems = []
            editor = plat.get(("Editor", "Editor"), {})
            if editor.get("enabled") != "1":
                problems.append("Editor not enabled")
            es = editor.get("settings", {})
            if es.get("OS") != want["editor_os"] or es.get("CPU") != "x86_64":
                problems.append(f"Editor settings {es} (want OS {want['editor_os']}, CPU x86_64)")
            standalone = {v: s for (k, v), s in plat.items() if k == "Standalone"}
            for target in ("Linux64", "Win64", "Win", "OSXUniversal"):
                s = standalone.get(target)
                if s is None:
                    problems.append(f"no Standalone {target} entry")
                    continue
                on = target == want["standalone"]
                if s.get("enabled") != ("1" if on else "0"):
                    problems.append(f"Standalone {target} enabled={s.get('enabled')}")
                if on and s.get("settings", {}).get("CPU") != "x86_64":
                    problems.append(f"Standalone {target} CPU {s.get('settings', {}).get('CPU')}")
            anyp = plat.get(("", "Any"), {})
            if anyp.get("enabled") != "0":
                problems.append("enabled for Any platform")
            excl = anyp.get("settings", {})
            for target in ("Linux64", "Win64", "Win", "OSXUniversal"):
                want_ex = "0" if target == want["standalone"] else "1"
                if excl.get(f"Exclude {target}") != want_ex:
                    problems.append(f"Exclude {target}: {excl.get(f'Exclude {target}')} (want {want_ex})")
            if excl.get("Exclude Editor") != "0":
                problems.append("Exclude Editor is not 0")
            return "; ".join(problems) or None

        return fn

    def runtime() -> Optional[str]:
        problems = []
        sources = sorted((repo / "bindings" / "csharp").glob("*.cs"))
        for p in sources:
            rel = root / "Runtime" / p.name
            if not rel.is_file() or rel.read_bytes() != p.read_bytes():
                problems.append(f"Runtime/{p.name} missing or not bindings/csharp/{p.name}")
        asmdefs = list((root / "Runtime").glob("*.asmdef"))
        if len(asmdefs) != 1:
            return f"{len(asmdefs)} asmdefs in Runtime/"
        a = json.loads(asmdefs[0].read_text())
        if not a.get("name"):
            problems.append("the asmdef has no name")
        uses_unsafe = any(re.search(r"\bunsafe\b", re.sub(r"//[^\n]*", "", p.read_text())) for p in sources)
        if uses_unsafe and a.get("allowUnsafeCode") is not True:
            problems.append("the sources use unsafe code but allowUnsafeCode is not true")
        if a.get("autoReferenced") is False:
            problems.append("not autoReferenced: the imported sample (Assembly-CSharp) could not see it")
        return "; ".join(problems) or None

    def samples_and_notices() -> Optional[str]:
        problems = []
        for p in sorted((repo / "samples" / "unity").iterdir()):
            if p.suffix in (".cs", ".md"):
                got = root / pu.SAMPLE_DIR / p.name
                if not got.is_file() or got.read_bytes() != p.read_bytes():
                    problems.append(f"{pu.SAMPLE_DIR}/{p.name} missing or not samples/unity/{p.name}")
        for pattern in ("LICENSE*", "THIRD_PARTY_NOTICES*"):
            for p in repo.glob(pattern):
                if p.is_file() and (not (root / p.name).is_file() or (root / p.name).read_bytes() != p.read_bytes()):
                    problems.append(f"{p.name} is at the repository root but not in the package")
        return "; ".join(problems) or None

    def tarball() -> Optional[str]:
        tgz = root.parent / f"{root.name}-{pu.header_version(repo)}.tgz"
        if not tgz.is_file():
            return None  # built with --no-tarball
        with tarfile.open(tgz) as tar:
            members = {m.name: m for m in tar.getmembers()}
            files = {n[len("package/"):]: m for n, m in members.items() if m.isfile()}
            if any(not n.startswith("package/") for n in members):
                return "entries outside package/"
            want = [p for p in all_paths if (root / p).is_file()]
            if sorted(files) != want:
                return f"tarball files differ: {sorted(set(files) ^ set(want))[:5]}"
            for rel, m in files.items():
                if tar.extractfile(m).read() != (root / rel).read_bytes():
                    return f"package/{rel} differs from the folder"
        return None

    check("package.json: fields, version, samples", package_json)
    check("every .meta parses: fileFormatVersion 2, guid", metas_parse)
    check("guids unique", guids_unique)
    check("every file and folder has a .meta, none orphaned", every_asset_has_a_meta)
    check("importers: folders, scripts, asmdef, plugins", importers)
    check("libreact_c.so: PluginImporter Linux x86_64 + Editor on Linux", plugin("libreact_c.so"))
    check("react_c.dll: PluginImporter Windows x86_64 + Editor on Windows", plugin("react_c.dll"))
    check("Runtime: the C# binding and its asmdef", runtime)
    check("Samples~ and licence files", samples_and_notices)
    check("tarball: the folder's files under package/", tarball)
    return results


def main(argv: Optional[List[str]] = None) -> int:
    ap = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    ap.add_argument("package", type=Path)
    ap.add_argument("--repo", type=Path, default=REPO)
    ap.add_argument("--allow-missing-windows", action="store_true")
    args = ap.parse_args(argv)
    results = run_checks(args.package, args.repo, args.allow_missing_windows)
    for name, problem in results:
        print(f"check_unity_package: {'ok' if problem is None else 'FAILED'}: {name}" + (f": {problem}" if problem else ""))
    failed = sum(1 for _, p in results if p is not None)
    print(f"unity package: {len(results) - failed} passed, {failed} failed")
    return 1 if failed else 0


if __name__ == "__main__":
    sys.exit(main())
