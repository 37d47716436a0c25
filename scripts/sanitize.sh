#!/usr/bin/env bash
# Builds the whole project and test suite with AddressSanitizer + UndefinedBehaviorSanitizer in its own
# build directory (default build-asan/, never build/) and runs every test with ctest. Any sanitizer report
# aborts the test that triggered it, so "100% tests passed" means no report.
#   scripts/sanitize.sh [CTEST_ARGS...]     e.g. scripts/sanitize.sh -R ScenarioLoader
# Environment: SANITIZE=address,undefined (default) or undefined: UBSan alone, which also runs the code that
# ASan turns off (MultiRobotSpace's state pool, HugePageAllocator's mappings: under ASan both hand out operator new
# blocks so that ASan checks them); SANITIZE_BUILD_DIR (default build-asan, build-ubsan for SANITIZE=undefined),
# JOBS (default 2), SANITIZE_CGAL: ON (default) instruments
# everything; "uninstrumented" compiles the two CGAL translation units (by far the slowest to compile with ASan)
# without sanitizers but still links and runs them in every test; OFF leaves CGAL and the 3D skeleton tests out.
# Debug info is -g1 (functions and line tables, enough for sanitizer stack traces), which keeps the ASan build smaller than full -g.
set -euo pipefail
cd "$(dirname "$0")/.."
case "${SANITIZE:-address,undefined}" in
  address,undefined) default_dir=build-asan ;;
  undefined) default_dir=build-ubsan ;;
  *) echo "sanitize.sh: SANITIZE must be address,undefined or undefined (got '$SANITIZE')" >&2; exit 2 ;;
esac
dir=${SANITIZE_BUILD_DIR:-$default_dir}
jobs=${JOBS:-2}
sanitizers="-fsanitize=${SANITIZE:-address,undefined} -fno-sanitize-recover=undefined -fno-omit-frame-pointer"
cgal=${SANITIZE_CGAL:-ON}
cgal_options=(-DOMPL_CDR_WITH_CGAL=ON -DOMPL_CDR_CGAL_UNINSTRUMENTED=OFF)
case "$cgal" in
  ON) ;;
  uninstrumented) cgal_options=(-DOMPL_CDR_WITH_CGAL=ON -DOMPL_CDR_CGAL_UNINSTRUMENTED=ON) ;;
  OFF) cgal_options=(-DOMPL_CDR_WITH_CGAL=OFF) ;;
  *) echo "sanitize.sh: SANITIZE_CGAL must be ON, OFF or uninstrumented (got '$cgal')" >&2; exit 2 ;;
esac
cmake -S . -B "$dir" -DCMAKE_BUILD_TYPE=RelWithDebInfo "${cgal_options[@]}" \
  -DCMAKE_CXX_FLAGS_RELWITHDEBINFO="-O1 -g1" \
  -DCMAKE_CXX_FLAGS="$sanitizers" \
  -DCMAKE_EXE_LINKER_FLAGS="$sanitizers" -DCMAKE_SHARED_LINKER_FLAGS="$sanitizers" >/dev/null
cmake --build "$dir" -j"$jobs"
# Leaks: sanitize.supp is for third-party one-time allocations; it has no entries (none reported so far).
export ASAN_OPTIONS="abort_on_error=1:detect_leaks=1:strict_string_checks=1:detect_stack_use_after_return=1${ASAN_OPTIONS:+:$ASAN_OPTIONS}"
export LSAN_OPTIONS="suppressions=$PWD/scripts/sanitize.supp${LSAN_OPTIONS:+:$LSAN_OPTIONS}"
export UBSAN_OPTIONS="print_stacktrace=1:halt_on_error=1${UBSAN_OPTIONS:+:$UBSAN_OPTIONS}"
ctest --test-dir "$dir" -j"$jobs" --output-on-failure "$@"
