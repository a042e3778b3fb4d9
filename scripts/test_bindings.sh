#!/usr/bin/env bash
# Tests the Python and C# bindings and samples against a built library:
#
#   bash scripts/test_bindings.sh BUILD_DIR      (e.g. build, where libreact_c.so is)
#
#  1. pytest on tests/python (its summary line is printed)
#  2. the wheel (scripts/build_wheel.sh): its tag (py3-none-<platform>), metadata, contents and
#     RECORD (scripts/check_wheel.py); installable for Python 3.8 and 3.13; installed into a
#     temporary target it imports and finds its bundled library (REACT_C_LIBRARY unset); and
#     pip install of the source without any built library fails with a message saying how
#  3. the C# tests (tests/csharp/Tests.cs) compiled with mcs and run with mono ("N passed, N failed")
#  4. the Unity helpers' tests, compiled against the compile-only UnityEngine stand-in
#     (tests/csharp/UnityStub, not Unity), and the Unity sample compiled against it twice: with
#     the legacy Input class, and with ENABLE_INPUT_SYSTEM against an Input System stand-in
#  4b. the Unity package (scripts/package_unity.py) from this build, checked by
#     scripts/check_unity_package.py (without a Windows DLL unless build-mingw/bin/react_c.dll exists)
#  5. the Python, C# and C samples, run headless; their output files must exist and be non-empty,
#     and their default push (60 N*s from behind) must take at least one step
#  6. every ```c, ```python and ```csharp example of README.md, bindings/python/README.md and
#     bindings/csharp/README.md compiled and run (scripts/check_readme_examples.py)
#
# Everything it writes goes to BUILD_DIR/test_bindings/ (sample outputs included, for a look).
# The last line totals every test and check: "bindings: N passed, M failed". Exit code 1 if any
# failed. Needs python3 with pytest, numpy, matplotlib; mono-mcs and mono-runtime; nm, readelf;
# a C compiler (scripts/setup.sh installs them); and for step 2 setuptools >= 77, which pip
# fetches from the package registry into its isolated build env unless it is installed.
set -uo pipefail

if [ $# -lt 1 ]; then
  echo "usage: bash scripts/test_bindings.sh BUILD_DIR" >&2
  exit 2
fi
repo="$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)"
build="$(cd "$1" 2>/dev/null && pwd)" || { echo "test_bindings: no build directory '$1'" >&2; exit 2; }
case "$(uname -s)" in
  Darwin) libname=libreact_c.dylib ;;
  *) libname=libreact_c.so ;;
esac
lib="$build/$libname"
if [ ! -f "$lib" ]; then
  echo "test_bindings: $lib not found: build the library first" >&2
  exit 2
fi
py="${PYTHON:-python3}"
out="$build/test_bindings"
rm -rf "$out"
mkdir -p "$out/cs" "$out/unity" "$out/samples/python" "$out/samples/csharp"
export REACT_C_LIBRARY="$lib"
export PYTHONDONTWRITEBYTECODE=1
export LD_LIBRARY_PATH="$build${LD_LIBRARY_PATH:+:$LD_LIBRARY_PATH}"

passed=0
failed=0
check() { # name, then a command: one check
  local name="$1"; shift
  if "$@"; then
    echo "test_bindings: ok: $name"; passed=$((passed + 1))
  else
    echo "test_bindings: FAILED: $name"; failed=$((failed + 1))
  fi
}
count_line() { # adds "N passed, M failed" from a log's last such line to the totals
  local line p f
  line="$(grep -E '[0-9]+ (passed|failed)' "$1" | tail -n 1)"
  p="$(echo "$line" | grep -oE '[0-9]+ passed' | grep -oE '[0-9]+' || true)"
  f="$(echo "$line" | grep -oE '[0-9]+ (failed|errors?)' | awk '{ s += $1 } END { print s + 0 }')"
  passed=$((passed + ${p:-0}))
  failed=$((failed + ${f:-0}))
}
nonempty() { # files that must exist and be non-empty
  local ok=0 f
  for f in "$@"; do
    if [ -s "$f" ]; then echo "  $f ($(wc -c < "$f") bytes)"; else echo "  missing or empty: $f"; ok=1; fi
  done
  return $ok
}

echo "== react_c bindings against $lib"

# 1. pytest ---------------------------------------------------------------------------------
echo "== pytest tests/python"
( cd "$repo" && "$py" -m pytest -q -p no:cacheprovider tests/python ) > "$out/pytest.log" 2>&1
rc=$?
tail -n 15 "$out/pytest.log" | grep -vE '^\s*$' | tail -n 8
count_line "$out/pytest.log"
if [ $rc -ne 0 ] && ! grep -qE '[0-9]+ failed' "$out/pytest.log"; then
  echo "test_bindings: pytest exited $rc (see $out/pytest.log)"; failed=$((failed + 1))
fi

# 2. wheel and pip install ---------------------------------------------------------------------
echo "== Python wheel (scripts/build_wheel.sh) and pip install"
mkdir -p "$out/wheel"
wheel_check() {
  local whl
  whl="$(bash "$repo/scripts/build_wheel.sh" --lib "$lib" --out "$out/wheel/dist" 2> "$out/wheel/build.log")" ||
    { tail -n 20 "$out/wheel/build.log"; return 1; }
  echo "  $(basename "$whl")"
  "$py" "$repo/scripts/check_wheel.py" "$whl" --repo "$repo" > "$out/wheel/check.log" 2>&1
  local rc=$?
  grep -E 'FAILED' "$out/wheel/check.log"
  count_line "$out/wheel/check.log"
  [ $rc -eq 0 ] || return 1
  # the py3-none tag: pip takes it for another Python 3 (a dry install for 3.8 and for 3.13)
  local v
  for v in 3.8 3.13; do
    "$py" -m pip install -q --disable-pip-version-check --no-deps --only-binary=:all: --python-version "$v" \
      --target "$out/wheel/py$v" "$whl" > "$out/wheel/py$v.log" 2>&1 || { echo "  not installable for Python $v:"; tail -n 5 "$out/wheel/py$v.log"; return 1; }
  done
  "$py" -m pip install -q --disable-pip-version-check --no-deps --target "$out/wheel/site" "$whl" > "$out/wheel/install.log" 2>&1 ||
    { tail -n 20 "$out/wheel/install.log"; return 1; }
  # imported from outside the repository, REACT_C_LIBRARY unset: the bundled library is used
  ( cd "$out/wheel" && env -u REACT_C_LIBRARY PYTHONPATH="$out/wheel/site" "$py" -c '
import sys, numpy as np, react_c as rc
assert rc.library_path.startswith(sys.argv[1]), rc.library_path
assert rc.__file__.startswith(sys.argv[1]), rc.__file__
with rc.World() as w:
    ch = w.add_character()
    ch.apply_force(rc.BODY_ABDOMEN, (0, 0, 600), duration=0.1)
    for _ in range(120):
        w.step(1 / 60)
    st = ch.state
    assert isinstance(st.com, np.ndarray) and st.phase in tuple(rc.Phase), (type(st.com), st.phase)
    assert st.step_count >= 1, st.step_count
print("  installed react_c", rc.version_string(), "loads", rc.library_path, "; after 60 N*s:", st.phase, st.step_count, "step(s)")
' "$out/wheel/site" )
}
check "wheel: built, tag py3-none-<platform>, contents, installs and imports with its library" wheel_check

nolib_check() {
  # a copy of the package source away from any build tree, REACT_C_LIBRARY unset: must fail, saying how
  rm -rf "$out/wheel/nolib-src" "$out/wheel/nolib-site"
  mkdir -p "$out/wheel/nolib-src"
  cp -r "$repo/bindings/python/." "$out/wheel/nolib-src/"
  rm -rf "$out/wheel/nolib-src/build" "$out/wheel/nolib-src"/*.egg-info
  if ( cd "$out/wheel" && env -u REACT_C_LIBRARY "$py" -m pip install --disable-pip-version-check --no-deps \
         --target "$out/wheel/nolib-site" "$out/wheel/nolib-src" ) > "$out/wheel/nolib.log" 2>&1; then
    echo "  pip install succeeded without a library"; return 1
  fi
  grep -q "no built native library" "$out/wheel/nolib.log" && grep -q "REACT_C_LIBRARY=" "$out/wheel/nolib.log" &&
    grep -q "cmake --build" "$out/wheel/nolib.log" || { tail -n 20 "$out/wheel/nolib.log"; return 1; }
  echo "  fails with: $(grep -m1 'no built native library' "$out/wheel/nolib.log" | sed 's/^ *//')"
}
check "pip install ./bindings/python without a built library fails with how to build it" nolib_check

# 3. C# tests -------------------------------------------------------------------------------
echo "== C# tests (mcs + mono)"
cp "$lib" "$out/cs/libreact_c.so" 2>/dev/null || cp "$lib" "$out/cs/$libname"
if mcs -nologo -warnaserror+ -out:"$out/cs/Tests.exe" "$repo/tests/csharp/Tests.cs" \
     "$repo/bindings/csharp/ReactC.Native.cs" "$repo/bindings/csharp/ReactC.cs" > "$out/cs/build.log" 2>&1; then
  ( cd "$out/cs" && mono Tests.exe --repo "$repo" --lib "$lib" ) > "$out/cs/tests.log" 2>&1
  rc=$?
  grep -E '^(FAIL|SKIP|  note)' "$out/cs/tests.log" | cut -c1-400
  tail -n 1 "$out/cs/tests.log"
  count_line "$out/cs/tests.log"
  if [ $rc -ne 0 ] && ! tail -n 1 "$out/cs/tests.log" | grep -qE '[1-9][0-9]* failed'; then
    echo "test_bindings: Tests.exe exited $rc (see $out/cs/tests.log)"; failed=$((failed + 1))
  fi
else
  cat "$out/cs/build.log"; echo "test_bindings: FAILED: compiling the C# tests"; failed=$((failed + 1))
fi

# 4. Unity helpers and sample against the stand-in --------------------------------------------
echo "== Unity helpers and sample (compile-only UnityEngine stand-in)"
cp "$out/cs/"lib* "$out/unity/"
if mcs -nologo -target:library -out:"$out/unity/UnityEngine.dll" "$repo/tests/csharp/UnityStub/UnityEngine.cs" > "$out/unity/build.log" 2>&1 &&
   mcs -nologo -warnaserror+ -define:UNITY_5_3_OR_NEWER -r:"$out/unity/UnityEngine.dll" -out:"$out/unity/UnityTests.exe" \
     "$repo/tests/csharp/UnityTests.cs" "$repo"/bindings/csharp/*.cs >> "$out/unity/build.log" 2>&1; then
  ( cd "$out/unity" && mono UnityTests.exe ) > "$out/unity/tests.log" 2>&1
  rc=$?
  grep -E '^FAIL' "$out/unity/tests.log" | cut -c1-400
  tail -n 1 "$out/unity/tests.log"
  count_line "$out/unity/tests.log"
  if [ $rc -ne 0 ] && ! tail -n 1 "$out/unity/tests.log" | grep -qE '[1-9][0-9]* failed'; then
    echo "test_bindings: UnityTests.exe exited $rc"; failed=$((failed + 1))
  fi
else
  cat "$out/unity/build.log"; echo "test_bindings: FAILED: compiling the Unity helper tests"; failed=$((failed + 1))
fi
check "Unity sample compiles with the legacy Input class (samples/unity/*.cs)" \
  mcs -nologo -warnaserror+ -target:library -define:UNITY_5_3_OR_NEWER -r:"$out/unity/UnityEngine.dll" \
    -out:"$out/unity/ReactiveHumanoidSample.dll" "$repo"/bindings/csharp/*.cs "$repo"/samples/unity/*.cs
input_system_sample() {
  # the ENABLE_INPUT_SYSTEM branch, against a stand-in of the Input System package's assembly
  mcs -nologo -target:library -r:"$out/unity/UnityEngine.dll" -out:"$out/unity/Unity.InputSystem.dll" \
    "$repo/tests/csharp/UnityStub/UnityEngine.InputSystem.cs" &&
  mcs -nologo -warnaserror+ -target:library -define:UNITY_5_3_OR_NEWER -define:ENABLE_INPUT_SYSTEM \
    -r:"$out/unity/UnityEngine.dll" -r:"$out/unity/Unity.InputSystem.dll" \
    -out:"$out/unity/ReactiveHumanoidSampleInputSystem.dll" "$repo"/bindings/csharp/*.cs "$repo"/samples/unity/*.cs
}
check "Unity sample compiles with the Input System (ENABLE_INPUT_SYSTEM)" input_system_sample

# 4b. the Unity package from this build --------------------------------------------------------
echo "== Unity package (scripts/package_unity.py, checked by scripts/check_unity_package.py)"
unity_package() {
  local dll="$repo/build-mingw/bin/react_c.dll" allow=()
  [ -f "$dll" ] || allow=(--allow-missing-windows)
  "$py" "$repo/scripts/package_unity.py" --linux-lib "$lib" --windows-lib "$dll" "${allow[@]}" \
    --out "$out/unity-package" > "$out/unity-package.log" 2>&1 || { cat "$out/unity-package.log"; return 1; }
  "$py" "$repo/scripts/check_unity_package.py" "$out/unity-package/com.reactc.reactc" "${allow[@]}" \
    >> "$out/unity-package.log" 2>&1
  local rc=$?
  grep -E 'WARNING|FAILED|^package_unity: /' "$out/unity-package.log" | sed 's/^/  /'
  count_line "$out/unity-package.log"
  return $rc
}
check "Unity package built from this build" unity_package

# 5. samples --------------------------------------------------------------------------------
echo "== samples"
py_sample() {
  ( cd "$out" && MPLBACKEND=Agg "$py" "$repo/samples/python/push_demo.py" "$out/samples/python" ) > "$out/samples/python.log" 2>&1 ||
    { tail -n 20 "$out/samples/python.log"; return 1; }
  sed -n 2p "$out/samples/python.log"
  # the default push (60 N*s from behind) must make it step
  local steps
  steps="$(sed -n 's/.* after \([0-9]*\) step(s).*/\1/p' "$out/samples/python.log" | head -n 1)"
  [ "${steps:-0}" -ge 1 ] || { echo "  the default push took ${steps:-no} steps"; return 1; }
  nonempty "$out/samples/python/push_demo.gif" "$out/samples/python/push_demo_filmstrip.png" \
           "$out/samples/python/push_demo.bvh" "$out/samples/python/push_demo_timeline.csv"
}
check "samples/python/push_demo.py" py_sample
cs_sample() {
  mcs -nologo -warnaserror+ -out:"$out/samples/csharp/PushDemo.exe" "$repo/samples/csharp/PushDemo.cs" \
    "$repo/bindings/csharp/ReactC.Native.cs" "$repo/bindings/csharp/ReactC.cs" || return 1
  cp "$out/cs/"lib* "$out/samples/csharp/"
  ( cd "$out/samples/csharp" && mono PushDemo.exe "$out/samples/csharp" ) > "$out/samples/csharp.log" 2>&1 ||
    { tail -n 20 "$out/samples/csharp.log"; return 1; }
  grep -E '^(events|result):' "$out/samples/csharp.log" | cut -c1-200
  local steps
  steps="$(sed -n 's/^result: .* after \([0-9]*\) step(s)$/\1/p' "$out/samples/csharp.log")"
  [ "${steps:-0}" -ge 1 ] || { echo "  the default push took ${steps:-no} steps"; return 1; }
  nonempty "$out/samples/csharp/push_demo_cs.bvh" "$out/samples/csharp/push_demo_cs_timeline.csv"
}
check "samples/csharp/PushDemo.cs" cs_sample
c_sample() {
  local demo="$build/samples/c/rc_demo"
  [ -x "$demo" ] || { echo "  $demo not built"; return 1; }
  "$demo" > "$out/samples/c.log" 2>&1 || { tail -n 20 "$out/samples/c.log"; return 1; }
  grep -E '^result:' "$out/samples/c.log" | sed 's/^/  /'
  # 10 N*s: no fall; 60 N*s: steps and recovers; 200 N*s: falls
  grep -qE '^result: 10 N\*s: (KINEMATIC|BLENDING|REACTING) ' "$out/samples/c.log" &&
    grep -qE '^result: 60 N\*s: (KINEMATIC|BLENDING|REACTING) after [1-9][0-9]* step' "$out/samples/c.log" &&
    grep -qE '^result: 200 N\*s: FALLEN ' "$out/samples/c.log"
}
check "samples/c/demo.c (rc_demo)" c_sample

# 6. the READMEs' examples -----------------------------------------------------------------------
echo "== README examples (scripts/check_readme_examples.py: every c, python, csharp block runs)"
"$py" "$repo/scripts/check_readme_examples.py" --build "$build" > "$out/readme_examples.log" 2>&1
rc=$?
grep -E '^check_readme_examples: (FAILED|skipped)' -A 12 "$out/readme_examples.log" | cut -c1-300
tail -n 1 "$out/readme_examples.log"
count_line "$out/readme_examples.log"
if [ $rc -ne 0 ] && ! tail -n 1 "$out/readme_examples.log" | grep -qE '[1-9][0-9]* failed'; then
  echo "test_bindings: check_readme_examples.py exited $rc (see $out/readme_examples.log)"; failed=$((failed + 1))
fi

echo "== outputs in $out"
echo "bindings: $passed passed, $failed failed"
[ "$failed" -eq 0 ]
