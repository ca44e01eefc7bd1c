#!/usr/bin/env bash
# tests/run_all.sh: build leeward and run the whole test suite twice, as a normal release
# build (build/) and under AddressSanitizer + UndefinedBehaviorSanitizer (build-san/), a
# valgrind pass over a subset, then a short fuzzing run when clang is available.  Ends with "N passed, N failed"
# (test programs) and exits non-zero on any failure.
set -u
cd "$(dirname "$0")/.."
passed=0
failed=0

count() { # $1 = meson build dir: add its test counts from the JSON log
    local log="$1/meson-logs/testlog.json"
    [ -f "$log" ] || return
    local ok fail
    ok=$(grep -c '"result": "OK"' "$log" || true)
    fail=$(grep -c -E '"result": "(FAIL|TIMEOUT|ERROR|UNEXPECTEDPASS)"' "$log" || true)
    passed=$((passed + ok))
    failed=$((failed + fail))
}

run_suite() { # $1 = build dir, rest = meson setup options
    local dir="$1"; shift
    if [ ! -f "$dir/build.ninja" ]; then
        meson setup "$dir" "$@" >"$dir.setup.log" 2>&1 || { cat "$dir.setup.log"; failed=$((failed + 1)); return; }
    fi
    if ! ninja -C "$dir" >"$dir.build.log" 2>&1; then
        tail -40 "$dir.build.log"
        failed=$((failed + 1))
        return
    fi
    # shellcheck disable=SC2086
    meson test -C "$dir" --no-rebuild --print-errorlogs --num-processes "$(nproc)" \
        --timeout-multiplier "${LW_TIMEOUT_MULTIPLIER:-3}" ${TEST_ARGS:-} || true
    count "$dir"
}

echo "== release build (build/)"
run_suite build --buildtype=release
# valgrind (memcheck, definite leaks are errors) on the release build: the tests whose run
# under valgrind stays short (the rest are covered by the sanitizer build below, with
# LeakSanitizer; alloc_failure left this list when its sweep grew to the FEM and terminal runs,
# 37 s natively, most of an hour under memcheck)
if command -v valgrind >/dev/null 2>&1 && [ -f build/build.ninja ]; then
    echo "== valgrind (memcheck) on a subset of the release tests"
    meson test -C build --no-rebuild --print-errorlogs --num-processes "$(nproc)" \
        --timeout-multiplier 10 \
        --wrap='valgrind --error-exitcode=1 --leak-check=full --errors-for-leak-kinds=definite -q' \
        dispersion mesh_gmsh catenary mooring mooring_output test_body test_motion sommerfeld \
        wavefield_formulas || true
    log=build/meson-logs/testlog-valgrind.json # meson names the log after the wrapper
    if [ -f "$log" ]; then
        passed=$((passed + $(grep -c '"result": "OK"' "$log" || true)))
        failed=$((failed + $(grep -c -E '"result": "(FAIL|TIMEOUT|ERROR|UNEXPECTEDPASS)"' "$log" || true)))
    fi
fi

echo "== sanitizer build (build-san/: address, undefined)"
# the end-to-end contract suite runs once, in the release build above (under the sanitizers it
# alone took ~10 min of the 20-minute CI budget); every other test runs here too, the CLI ones
# (bad inputs, hardening, physical checks, SIGINT, allocation failures) included
ASAN_OPTIONS=detect_leaks=1 UBSAN_OPTIONS=halt_on_error=1:print_stacktrace=1 TEST_ARGS="--no-suite contract" \
    run_suite build-san --buildtype=debugoptimized -Db_sanitize=address,undefined -Db_lundef=false

if command -v clang >/dev/null 2>&1 && [ -x tests/cli/fuzz_short.sh ] && [ "${LW_FUZZ_SECONDS:-30}" != 0 ]; then
    echo "== short fuzzing run (clang libFuzzer, ${LW_FUZZ_SECONDS:-30} s per harness)"
    if [ ! -f build-fuzz/build.ninja ]; then
        CC=clang meson setup build-fuzz -Dfuzz=true -Db_sanitize=address,undefined \
            -Db_lundef=false --buildtype=debugoptimized >build-fuzz.setup.log 2>&1
    fi
    if ninja -C build-fuzz tests/cli/fuzz_case tests/meshio/fuzz_gmsh tests/core/fuzz_measured >build-fuzz.build.log 2>&1; then
        if tests/cli/fuzz_short.sh build-fuzz "${LW_FUZZ_SECONDS:-30}"; then
            passed=$((passed + 1))
        else
            echo "fuzzing found a crash (see above)"
            failed=$((failed + 1))
        fi
    else
        tail -20 build-fuzz.build.log
        failed=$((failed + 1))
    fi
fi

echo "$passed passed, $failed failed"
[ "$failed" -eq 0 ]
