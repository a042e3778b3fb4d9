#!/usr/bin/env bash
# The test suites under the sanitizers (gcc's, as the library is built with gcc):
#
#   bash scripts/check_sanitizers.sh            canaries, then ASan+UBSan, then TSan
#   bash scripts/check_sanitizers.sh --asan     only the ASan+UBSan part (or --tsan)
#
#  0. canaries: scripts/sanitizer_canary.c built with the same flags commits a heap overflow, a
#     leak, a signed overflow and a data race; each must be reported, else the run fails (a
#     sanitizer that went quiet cannot pass)
#  1. build-asan/ (-DRC_SANITIZE=address: ASan + UBSan without recovery on the library, ODE in
#     Debug at -O1 with its assertions, and the tests): every CTest test with LeakSanitizer on
#     (any leak fails the test); the CTest log is also searched for sanitizer reports
#  2. pytest (tests/python) loading build-asan/libreact_c.so through ctypes: python3 is not
#     instrumented, so the ASan runtime is preloaded (LD_PRELOAD); every ASan or UBSan error
#     aborts the run. Leak checking is on, but the interpreter leaks by design at exit, so a leak
#     fails the run only when its allocation was made by react_c's own code (the first frame
#     past the allocator is in src/ or ODE): leaks of the interpreter, numpy or the compilers the
#     tests start are listed as a count and ignored
#  3. build-tsan/ (-DRC_SANITIZE=thread, ODE instrumented too): the threaded tests
#     (test_threads: four worlds on four threads, replayed bit for bit; test_hostile: its
#     watchdog threads and the log callback re-entry); any ThreadSanitizer report fails
#
# Prints each step's time and a last line "sanitizers: N passed, M failed"; exit 1 on any
# failure. Needs what scripts/setup.sh installs (gcc's libasan, libubsan, libtsan come with it).
# RC_TEST_THREAD_ROUNDS (default here 1: one round of four worlds at once; each takes a minute
# under TSan) sets test_threads' rounds under TSan. The watchdog limits
# of test_hostile and test_threads are stretched 4 times (RC_TEST_WATCHDOG_SCALE=4): under the
# sanitizers the 1024-joint, million-frame load takes 10-20 s of its 15 s (a hang still fails).
set -uo pipefail
repo="$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)"
cd "$repo"
do_asan=1
do_tsan=1
case "${1:-}" in
  --asan) do_tsan=0 ;;
  --tsan) do_asan=0 ;;
  "") ;;
  *) echo "usage: bash scripts/check_sanitizers.sh [--asan|--tsan]" >&2; exit 2 ;;
esac
jobs=2
py="${PYTHON:-python3}"
passed=0
failed=0
t_all=$(date +%s)
ok() { echo "sanitizers: ok: $1 ($2 s)"; passed=$((passed + 1)); }
bad() { echo "sanitizers: FAILED: $1 ($2 s)"; failed=$((failed + 1)); }
since() { echo $(( $(date +%s) - $1 )); }
# a sanitizer report in a log (the tests' own expected failures never print these)
report_re='ERROR: (AddressSanitizer|LeakSanitizer|ThreadSanitizer)|WARNING: ThreadSanitizer|runtime error: |SUMMARY: (AddressSanitizer|UndefinedBehaviorSanitizer|ThreadSanitizer|LeakSanitizer)'

asan_opts="halt_on_error=1:abort_on_error=1:detect_stack_use_after_return=1:strict_string_checks=1:check_initialization_order=1:detect_leaks=1"
ubsan_opts="print_stacktrace=1:halt_on_error=1"
tsan_opts="halt_on_error=1:exitcode=66:second_deadlock_stack=1"

configure_build() { # dir sanitizer targets... -> 0 if built
  local dir="$1" san="$2"; shift 2
  cmake -S . -B "$dir" -DCMAKE_BUILD_TYPE=RelWithDebInfo -DRC_SANITIZE="$san" -DRC_WERROR=ON \
    -DRC_BUILD_SAMPLES=OFF -DRC_BUILD_BENCH=OFF > "$dir/configure.log" 2>&1 || { tail -n 20 "$dir/configure.log"; return 1; }
  local tgt=()
  for t in "$@"; do tgt+=(--target "$t"); done
  cmake --build "$dir" -j"$jobs" "${tgt[@]}" > "$dir/build.log" 2>&1 || { grep -E "error|Error" "$dir/build.log" | head -n 20; return 1; }
}

# 0. canaries ---------------------------------------------------------------------------------
t0=$(date +%s)
canary_dir="$(mktemp -d)"
canary() { # binary mode env expected-text
  local bin="$1" mode="$2" env="$3" want="$4" out
  out="$(env $env "$canary_dir/$bin" "$mode" 2>&1)"
  local rc=$?
  if [ $rc -ne 0 ] && grep -qF "$want" <<< "$out"; then return 0; fi
  echo "  canary $mode: exit $rc, '$want' not reported:"; echo "$out" | head -n 5 | sed 's/^/    /'
  return 1
}
canaries_ok=1
gcc -g -fsanitize=address,undefined -fno-sanitize-recover=undefined -fno-omit-frame-pointer scripts/sanitizer_canary.c \
  -o "$canary_dir/asan" -lpthread && gcc -g -fsanitize=thread scripts/sanitizer_canary.c -o "$canary_dir/tsan" -lpthread ||
  canaries_ok=0
if [ $canaries_ok = 1 ]; then
  [ $do_asan = 1 ] && { canary asan heap "ASAN_OPTIONS=$asan_opts" "AddressSanitizer: heap-buffer-overflow" || canaries_ok=0; }
  [ $do_asan = 1 ] && { canary asan leak "ASAN_OPTIONS=$asan_opts" "LeakSanitizer: detected memory leaks" || canaries_ok=0; }
  [ $do_asan = 1 ] && { canary asan ub "ASAN_OPTIONS=$asan_opts UBSAN_OPTIONS=$ubsan_opts" "runtime error: signed integer overflow" || canaries_ok=0; }
  [ $do_tsan = 1 ] && { canary tsan race "TSAN_OPTIONS=$tsan_opts" "ThreadSanitizer: data race" || canaries_ok=0; }
fi
rm -rf "$canary_dir"
if [ $canaries_ok = 1 ]; then ok "canaries: each sanitizer reports its planted error" "$(since $t0)"; else bad "canaries" "$(since $t0)"; fi

# 1. ASan + UBSan: CTest ----------------------------------------------------------------------
if [ $do_asan = 1 ]; then
  t0=$(date +%s)
  echo "== sanitizers: building build-asan (ASan + UBSan)"
  mkdir -p build-asan
  if configure_build build-asan address; then
    echo "sanitizers: build-asan built in $(since $t0) s"
    t0=$(date +%s)
    log="$repo/build-asan/ctest-sanitizers.log"
    ( cd build-asan && ASAN_OPTIONS="$asan_opts" UBSAN_OPTIONS="$ubsan_opts" RC_TEST_WATCHDOG_SCALE=4 \
        ctest --output-on-failure -j"$jobs" --timeout 900 -O "$log" ) > build-asan/ctest.out 2>&1
    rc=$?
    grep -E "tests passed|tests failed|\*\*\*|Failed|Passed +[0-9.]+ sec$" build-asan/ctest.out | grep -vE "Passed +[0-9.]+ sec$" | tail -n 12
    grep -E "Test +#.*(test_scenarios|test_threads|test_hostile)" build-asan/ctest.out | sed 's/^ */  /'
    if [ $rc -eq 0 ] && ! grep -qE "$report_re" "$log"; then
      ok "CTest under ASan+UBSan, leak checking on: $(grep -oE '[0-9]+ tests failed out of [0-9]+' build-asan/ctest.out | sed 's/.* out of /all /') tests" "$(since $t0)"
    else
      grep -E "$report_re" "$log" | head -n 10 | sed 's/^/  /'
      bad "CTest under ASan+UBSan (log: $log)" "$(since $t0)"
    fi

    # 2. pytest against the instrumented library ----------------------------------------------
    t0=$(date +%s)
    rep="$repo/build-asan/pytest-sanitizers"
    rm -rf "$rep" && mkdir -p "$rep"
    libasan="$(gcc -print-file-name=libasan.so)"
    # libstdc++ preloaded beside it: ASan intercepts __cxa_throw, and its interceptor finds the
    # real one only if libstdc++ is loaded when ASan starts; without it the first C++ exception
    # of a compiled module the tests import (matplotlib's ft2font) is a CHECK failure and abort
    libstdcxx="$(gcc -print-file-name=libstdc++.so.6)"
    [ -e "$libstdcxx" ] && libasan="$libasan:$libstdcxx"
    ( LD_PRELOAD="$libasan" ASAN_OPTIONS="$asan_opts:log_path=$rep/asan" LSAN_OPTIONS="exitcode=0" \
      UBSAN_OPTIONS="$ubsan_opts:log_path=$rep/ubsan" REACT_C_LIBRARY="$repo/build-asan/libreact_c.so" \
      PYTHONDONTWRITEBYTECODE=1 "$py" -m pytest -q -p no:cacheprovider tests/python ) > "$rep/pytest.log" 2>&1
    rc=$?
    tail -n 1 "$rep/pytest.log"
    # leaks: react_c's own allocations fail the run, the interpreter's are counted
    verdict="$("$py" - "$rep" "$repo" <<'PYEOF'
import pathlib, re, sys
rep, repo = pathlib.Path(sys.argv[1]), sys.argv[2]
alloc = re.compile(r" in (__interceptor_|__libc_|operator new|malloc|calloc|realloc|posix_memalign|aligned_alloc|memalign|strdup|strndup)\b")
ours, theirs, errors = [], 0, []
for f in sorted(rep.glob("*san.*")):
    text = f.read_text(errors="replace")
    for m in re.finditer(r"ERROR: (AddressSanitizer|LeakSanitizer): ?([^\n]*)|runtime error: [^\n]*", text):
        if "detected memory leaks" not in m.group(0):
            errors.append(f"{f.name}: {m.group(0)}")
    for block in re.split(r"\n(?=(?:Direct|Indirect) leak of )", text):
        if not re.match(r"(Direct|Indirect) leak of ", block):
            continue
        frames = [l for l in block.splitlines() if re.match(r"\s+#\d+ ", l)]
        first = next((l for l in frames if not alloc.search(l)), "")
        if (repo + "/src/") in first or "/ode-src/" in first or "libreact_c.so" in first:
            ours.append(block.split("\n")[0] + " at" + first.split(" in ", 1)[-1][:200])
        else:
            theirs += 1
for e in errors[:10]:
    print("ERROR " + e)
for o in ours[:10]:
    print("LEAK " + o)
print(f"SUMMARY {len(errors)} {len(ours)} {theirs}")
PYEOF
)"
    echo "$verdict" | grep -E "^(ERROR|LEAK) " | sed 's/^/  /'
    read -r _ n_err n_ours n_theirs <<< "$(echo "$verdict" | grep '^SUMMARY')"
    if [ $rc -eq 0 ] && [ "${n_err:-1}" = 0 ] && [ "${n_ours:-1}" = 0 ]; then
      ok "pytest against the ASan+UBSan library: $(grep -oE '[0-9]+ passed' "$rep/pytest.log" | tail -n 1), no leak from react_c (${n_theirs} leak reports of the interpreter and the tools it runs ignored)" "$(since $t0)"
    else
      tail -n 20 "$rep/pytest.log" | sed 's/^/  /'
      bad "pytest against the ASan+UBSan library (exit $rc, ${n_err:-?} sanitizer errors, ${n_ours:-?} react_c leaks; reports in $rep)" "$(since $t0)"
    fi
  else
    bad "building build-asan" "$(since $t0)"
  fi
fi

# 3. TSan: the threaded tests -----------------------------------------------------------------
if [ $do_tsan = 1 ]; then
  t0=$(date +%s)
  echo "== sanitizers: building build-tsan (ThreadSanitizer)"
  mkdir -p build-tsan
  if configure_build build-tsan thread test_threads test_workers test_hostile; then
    echo "sanitizers: build-tsan built in $(since $t0) s"
    for t in test_threads test_workers test_hostile; do
      t0=$(date +%s)
      log="$repo/build-tsan/$t.tsan.log"
      ( cd build-tsan/tests && TSAN_OPTIONS="$tsan_opts" RC_TEST_WATCHDOG_SCALE=4 RC_TEST_THREAD_ROUNDS="${RC_TEST_THREAD_ROUNDS:-1}" "./$t" ) > "$log" 2>&1
      rc=$?
      tail -n 1 "$log"
      if [ $rc -eq 0 ] && ! grep -qE "$report_re" "$log"; then
        ok "$t under ThreadSanitizer" "$(since $t0)"
      else
        grep -E "$report_re" "$log" | head -n 5 | sed 's/^/  /'
        bad "$t under ThreadSanitizer (exit $rc, log: $log)" "$(since $t0)"
      fi
    done
  else
    bad "building build-tsan" "$(since $t0)"
  fi
fi

echo "sanitizers: total $(since $t_all) s"
echo "sanitizers: $passed passed, $failed failed"
[ $failed -eq 0 ]
