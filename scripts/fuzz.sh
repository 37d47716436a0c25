#!/usr/bin/env bash
# Fuzzes the scenario loader (default) or the plan-file reader with libFuzzer for SECONDS (default 60).
#   scripts/fuzz.sh [SECONDS] [scenario_loader|plan_reader]
# Builds test/fuzz/ with clang and -fsanitize=fuzzer,address,undefined in its own directory (build-fuzz/,
# never build/; without CGAL, which the loader does not use). Seeds: scenarios/ and test/data/ (scenario
# loader) or test/fuzz/plan_seeds/ (plans); the corpus grows in build-fuzz/corpus/TARGET. Each input may
# take at most 10 s and 512 MiB; a crash, sanitizer report, escaping exception, timeout or out-of-memory
# stops the run with a reproducer file (crash-*, timeout-*, oom-*) in build-fuzz/artifacts/ and exit != 0.
# Needs clang and libclang-rt-14-dev: scripts/install-deps.sh --fuzz.
set -euo pipefail
cd "$(dirname "$0")/.."
seconds=${1:-60}
target=${2:-scenario_loader}
dir=${FUZZ_BUILD_DIR:-build-fuzz}
case "$target" in
  scenario_loader) seeds=(scenarios test/data/bad_scenarios test/data/hardening); dict=test/fuzz/scenario.dict ;;
  plan_reader) seeds=(test/fuzz/plan_seeds); dict=test/fuzz/plan.dict ;;
  *) echo "fuzz.sh: unknown target '$target' (scenario_loader or plan_reader)" >&2; exit 2 ;;
esac
if ! command -v clang++ >/dev/null; then
  echo "fuzz.sh: clang++ not found; run scripts/install-deps.sh --fuzz" >&2
  exit 2
fi
flags="-fsanitize=fuzzer-no-link,address,undefined -fno-sanitize-recover=undefined -fno-omit-frame-pointer"
cmake -S . -B "$dir" -DCMAKE_CXX_COMPILER=clang++ -DCMAKE_BUILD_TYPE=RelWithDebInfo -DOMPL_CDR_FUZZ=ON \
  -DOMPL_CDR_WITH_CGAL=OFF -DBUILD_TESTING=OFF -DCMAKE_CXX_FLAGS="$flags" \
  -DCMAKE_EXE_LINKER_FLAGS="-fsanitize=address,undefined" >/dev/null
cmake --build "$dir" -j"${JOBS:-2}" --target "fuzz_$target"
corpus="$dir/corpus/$target"
artifacts="$dir/artifacts/"
mkdir -p "$corpus" "$artifacts"
# Seeds go into the corpus directory, so the run can start from a copy of the inputs of the tree.
find "${seeds[@]}" -maxdepth 1 -type f \( -name '*.yaml' -o -name '*.urdf' \) -exec cp -n {} "$corpus/" \;
# ASan's quarantine of freed memory (256 MiB by default) would count against the 512 MiB limit: a 300 s run
# stopped "out-of-memory" at 518 MiB RSS with 26 MiB live and 237 MiB quarantined.
export ASAN_OPTIONS="detect_leaks=1:abort_on_error=1:quarantine_size_mb=32${ASAN_OPTIONS:+:$ASAN_OPTIONS}"
export UBSAN_OPTIONS="print_stacktrace=1:halt_on_error=1${UBSAN_OPTIONS:+:$UBSAN_OPTIONS}"
"$dir/bin/fuzz_$target" -max_total_time="$seconds" -timeout=10 -rss_limit_mb=512 -max_len=65536 \
  -dict="$dict" -artifact_prefix="$artifacts" -print_final_stats=1 "$corpus"
