#!/usr/bin/env bash
# Runs the tools on the inputs of issue 11 and prints, per run, the exit code, the wall time and the peak RSS
# (GNU time), then checks the promise: exit 2 (or 1 after the time limit), no signal, within --time + 1 s,
# RSS under 512 MiB. Exit status 1 if any run breaks it.
#   scripts/check_hardening.sh [BIN_DIR]      (default build/bin; --time 0.5 everywhere)
# Inputs: every file of test/data/hardening/ through cdr_plan (CDRRRT), the issue's fuzz finds through RRT,
# cdr_skeleton and cdr_benchmark, and generated ones too large to keep (repeated keys of 200 MB, 40 MB and
# 10 MB, 10^5 nested levels), written to a temporary folder and removed afterwards. Then a valid input with
# long motions (test/data/long_motions/long_hall.yaml) through every planner and cdr_benchmark, where exit 0
# (solved) counts as well.
set -uo pipefail
cd "$(dirname "$0")/.."
bin=${1:-build/bin}
limit=0.5
scratch=$(mktemp -d)
trap 'rm -rf "$scratch"' EXIT
failures=0
codes="1 2"  # the exit codes that keep the promise

run() {  # run TOOL ARGS...: one line "exit wall_s rss_MiB tool input"
  local tool=$1 input=$2
  shift 2
  /usr/bin/time -f "%x %e %M" -o "$scratch/time" "$bin/$tool" "$@" >/dev/null 2>"$scratch/err"
  read -r code wall rss < <(tail -1 "$scratch/time")
  grep -q "terminated by signal" "$scratch/time" && code=signal
  local mib=$((rss / 1024)) verdict=ok
  if [[ " $codes " != *" $code "* ]] || awk -v w="$wall" -v l=$limit 'BEGIN { exit !(w > l + 1) }' ||
    ((mib >= 512)); then
    verdict=FAIL
    failures=$((failures + 1))
  fi
  printf '%-4s exit %-6s %6.2f s %5d MiB  %-13s %s\n' "$verdict" "$code" "$wall" "$mib" "$tool" "$input"
  [[ "$verdict" == ok ]] || head -3 "$scratch/err"
}

for f in test/data/hardening/*.yaml; do
  run cdr_plan "$f" --scenario "$f" --time $limit
done
issue=(inlet_box_1e308 inlet_box_1e30 warehouse_aisle_width_1e9 maze_radius_denormal maze_tunnel_width_4294967297
       warehouse_end_corridor_100000 hallway_speed_denormal_bay_rows)
for c in "${issue[@]}"; do
  f=test/data/hardening/$c.yaml
  run cdr_plan "$f (RRT)" --scenario "$f" --time $limit --planner RRT
  run cdr_skeleton "$f" --scenario "$f" --time $limit
  run cdr_benchmark "$f" --scenario "$f" --time $limit --runs 1 --out "$scratch/bench.log"
done

repeated() {  # repeated FILE MB: "name: x" lines to MB megabytes
  yes "name: x" | head -c $(($2 * 1000000)) >"$1"
}
for mb in 200 40 10; do
  repeated "$scratch/repeated_$mb.yaml" $mb
  for tool in cdr_plan cdr_skeleton cdr_benchmark; do
    extra=()
    [[ $tool == cdr_benchmark ]] && extra=(--runs 1 --out "$scratch/bench.log")
    run $tool "repeated keys, $mb MB" --scenario "$scratch/repeated_$mb.yaml" --time $limit "${extra[@]}"
  done
  rm -f "$scratch/repeated_$mb.yaml"
done
{
  printf 'description: '
  for ((i = 0; i < 100000; i++)); do printf '{a: '; done
  printf '\n'
} >"$scratch/nested.yaml"
run cdr_plan "10^5 nested levels" --scenario "$scratch/nested.yaml" --time $limit
run cdr_validate "10^5 nested levels (plan)" --scenario scenarios/inlet.yaml --plan "$scratch/nested.yaml"

codes="0 1"
hall=test/data/long_motions/long_hall.yaml
# Every planner of PlannerFactory, as cdr_plan --help lists them.
planners=$("$bin/cdr_plan" --help | sed -n 's/.*--planner NAME *planner: \(.*\) (default.*/\1/p' | tr -d ,)
for planner in $planners; do
  run cdr_plan "$hall ($planner)" --scenario $hall --time $limit --planner "$planner"
done
run cdr_benchmark "$hall (RRTConnect)" --scenario $hall --time $limit --runs 1 --planners RRTConnect \
  --out "$scratch/bench.log"  # one run: the promise is per run

echo "$failures failure(s)"
((failures == 0))
