#!/usr/bin/env bash
# The CDR-RRT comparison sweep. Every (scenario, N, planner) cell is an independent cdr_benchmark process that
# writes its own OMPL log, so cells spread over cores (GNU parallel, or xargs -P) and over machines (run a
# slice of the cell list per machine, or one cell per Slurm array task with --cell K); the logs then merge
# into one ompl_benchmark_statistics database and the tables and plots are made from it.
#
#   scripts/compare.sh [--preset paper|scaling|quick|maps] [--runs R] [--time S] [--jobs J] [--out DIR]
#                      [--stop-after K] [--list] [--cell K] [--no-run]
#     --cells "S N P; S N P; ..."  an explicit cell list instead of a preset's (e.g. a reduced sweep)
#     --preset   paper: the paper's table (N = 2, 4, 6; inlet 2) with its eight methods: CDRRRT, RRT, RRTConnect,
#                       PRM, DecoupledPRM, MRdRRT, CBSMP, MAPFC (a planner that cdr_benchmark does not know is
#                       left out, with a message)
#                scaling: track and warehouse_1m at N = 10, 24, 50, 100, 128, 256 (families step by 2), CDRRRT alone
#                quick: a small smoke sweep
#                maps: the MovingAI maps of --maps as continuous worlds (cell 1 m, discs r = 0.3 m, 1 m/s), scen
#                      random-1..5, k = 10, 25, 50, 75, 100 agents, CDRRRT; RRTConnect and PRM at k = 10, 25.
#                      A cell "movingai/MAP-random-I K P" is scen I of MAP with its first K agents, one run
#                      each, so the five scen files give five runs per (map, k)
#     --maps DIR the MovingAI benchmark folder (default ../shared/mapf-benchmark: DIR/MAP/MAP.map, MAP-random-I.scen)
#     --runs     runs per cell (paper 5, scaling 5, quick 3, maps 1) --time  cap per run, s (30, 600, 10, 60)
#     --stop-after K  a cell stops after K failed runs in a row; its other runs count as failures at the cap
#                (cdr_benchmark --stop-after, column cell_stopped; default 3, 0: every run is run)
#     --jobs     cells at once (default 1: timings of concurrent cells disturb each other on 2 cores)
#     --out      output folder (default results/<preset>): logs/, <preset>.db, tables and plots
#     --bin DIR  where cdr_benchmark is (default build/bin)
#     --list     print the cell list (one "scenario robots planner" per line) and exit
#     --cell K   run only cell K (1-based) of the list: one Slurm array task = one cell
#     --no-run   only merge the logs already in --out and make tables and plots
set -euo pipefail
cd "$(dirname "$0")/.."

preset=paper runs="" cap="" stop_after=3 jobs=1 out="" list=0 cell="" run=1 explicit="" bin=build/bin
maps=../shared/mapf-benchmark
while [ $# -gt 0 ]; do
  case "$1" in
    --preset) preset=$2; shift 2 ;;
    --cells) explicit=$2; shift 2 ;;
    --bin) bin=$2; shift 2 ;;
    --maps) maps=$2; shift 2 ;;
    --runs) runs=$2; shift 2 ;;
    --time) cap=$2; shift 2 ;;
    --jobs) jobs=$2; shift 2 ;;
    --stop-after) stop_after=$2; shift 2 ;;
    --out) out=$2; shift 2 ;;
    --list) list=1; shift ;;
    --cell) cell=$2; shift 2 ;;
    --no-run) run=0; shift ;;
    -h|--help) sed -n '2,28p' "$0" | sed 's/^# \{0,1\}//'; exit 0 ;;
    *) echo "compare.sh: unknown option $1" >&2; exit 2 ;;
  esac
done

paper_planners="CDRRRT RRT RRTConnect PRM DecoupledPRM MRdRRT CBSMP MAPFC"
cells() {
  if [ -n "$explicit" ]; then echo "$explicit" | tr ';' '\n' | sed 's/^ *//;/^$/d'; return; fi
  case "$preset" in
    paper)
      for s in hallway_cross hallway_flow track warehouse_1m warehouse_2m warehouse_4m open_cross maze_cross_3d; do
        for n in 2 4 6; do for p in $paper_planners; do echo "$s $n $p"; done; done
      done
      for p in $paper_planners; do echo "inlet 2 $p"; done ;;
    scaling)
      for s in track warehouse_1m; do for n in 10 24 50 100 128 256; do echo "$s $n CDRRRT"; done; done ;;
    quick)
      for s in inlet hallway_cross; do for p in CDRRRT RRTConnect; do echo "$s 2 $p"; done; done ;;
    maps)
      for p in CDRRRT RRTConnect PRM; do
        for k in 10 25 50 75 100; do
          [ "$p" != CDRRRT ] && [ "$k" -gt 25 ] && continue
          for m in den312d random-32-32-10 random-32-32-20 warehouse-10-20-10-2-1; do
            for i in 1 2 3 4 5; do echo "movingai/$m-random-$i $k $p"; done
          done
        done
      done ;;
    *) echo "compare.sh: unknown preset $preset" >&2; exit 2 ;;
  esac
}
case "$preset" in
  paper) runs=${runs:-5} cap=${cap:-30} ;;
  scaling) runs=${runs:-5} cap=${cap:-600} ;;
  quick) runs=${runs:-3} cap=${cap:-10} ;;
  maps) runs=${runs:-1} cap=${cap:-60} ;;
esac
out=${out:-results/$preset}

# A planner that this cdr_benchmark does not know (one not landed yet) leaves the list, said once.
known=$("$bin/cdr_benchmark" --help | sed -n 's/.*(known: \([^)]*\)).*/\1/p' | tr -d ',')
known_cells() {
  local s n p missing=""
  while read -r s n p; do
    if [[ " $known " == *" $p "* ]]; then echo "$s $n $p"
    elif [[ " $missing " != *" $p "* ]]; then missing="$missing $p"; echo "compare.sh: $p is not a planner of $bin/cdr_benchmark (known: $known): its cells are left out" >&2
    fi
  done < <(cells)
}
if [ "$list" = 1 ]; then known_cells; exit 0; fi

mkdir -p "$out/logs"
# Progress: every finished cell appends a line (ran / skipped) to $progress_file; the line printed after it
# says cells done, elapsed and ETA (from the cells this invocation ran), in place on a terminal.
progress_file="$out/.progress.$$" start_s=$(date +%s) total_cells=$(known_cells 2>/dev/null | wc -l) progress_tty=0
[ -n "$cell" ] && total_cells=1
[ -t 2 ] && progress_tty=1
: > "$progress_file"
trap 'rm -f "$progress_file"' EXIT
progress() {  # ran|skipped  scenario robots planner
  echo "$1" >> "$progress_file"
  local done ran elapsed eta=?
  done=$(wc -l < "$progress_file"); ran=$(grep -c '^ran' "$progress_file" || true)
  elapsed=$(( $(date +%s) - start_s ))
  [ "$ran" -gt 0 ] && eta="$(( elapsed * (total_cells - done) / ran )) s"
  local line="compare.sh: $done/$total_cells cells ($2 $3 $4 $1), ${elapsed} s elapsed, ETA $eta"
  if [ "$progress_tty" = 1 ]; then printf '\r%s\033[K' "$line" >&2; else echo "$line" >&2; fi
}
run_cell() {  # scenario robots planner; scenario movingai/MAP-random-I is scen I of MAP in $maps
  local stem="$out/logs/${1//\//_}_$2_$3" problem=(--scenario "scenarios/$1.yaml" --robots "$2")
  if [[ $1 == movingai/* ]]; then
    local scen=${1#movingai/}
    local map=${scen%-random-*}
    problem=(--map "$maps/$map/$map.map" --scen "$maps/$map/$scen.scen" --agents "$2")
  fi
  [ -s "$stem.log" ] && { progress skipped "$@"; return 0; }  # resumable: a finished cell is not rerun
  "$bin/cdr_benchmark" "${problem[@]}" --planners "$3" --runs "$runs" \
    --time "$cap" --stop-after "$stop_after" --seed 1 --out "$stem.log.tmp" > "$stem.stdout" 2>&1 && mv "$stem.log.tmp" "$stem.log" \
    || echo "compare.sh: cell $1 $2 $3 failed (see $stem.stdout)" >&2
  progress ran "$@"
}
export -f run_cell progress; export out runs cap stop_after bin maps progress_file start_s total_cells progress_tty

if [ "$run" = 1 ]; then
  if [ -n "$cell" ]; then
    run_cell $(known_cells | sed -n "${cell}p")
  elif command -v parallel >/dev/null; then
    known_cells | parallel -j "$jobs" --colsep ' ' run_cell {1} {2} {3}
  else
    known_cells | xargs -P "$jobs" -L 1 bash -c 'run_cell "$0" "$1" "$2"'
  fi
  [ "$progress_tty" = 1 ] && echo >&2
fi
[ -n "$cell" ] && exit 0

shopt -s nullglob
logs=("$out"/logs/*.log)
[ ${#logs[@]} -gt 0 ] || { echo "compare.sh: no logs in $out/logs" >&2; exit 1; }
rm -f "$out/$preset.db"
ompl_benchmark_statistics "${logs[@]}" -d "$out/$preset.db" >/dev/null
/usr/bin/python3 scripts/plot_results.py "$out/$preset.db" --out "$out"
