#!/usr/bin/env bash
# DR-RRT benchmark (docs/results.md, section DR-RRT). For each one-robot scenario (hallway_1robot,
# track_1robot, maze_2d) ONE cdr_benchmark run compares DR-RRT with RRT and RRTConnect; with --sweep,
# drrrt_sweep also compares DR-RRT parameter settings (the tuning). The logs merge into one
# ompl_benchmark_statistics database and a Markdown table is printed and written.
#
#   scripts/bench_drrrt.sh [--runs R] [--time S] [--build DIR] [--out DIR] [--sweep] [--no-run]
#     --runs    runs per planner (default 50)            --time   cap per run in seconds (default 30)
#     --build   build tree holding bin/ (default build)  --out    output folder (default results/drrrt)
#     --sweep   also run the parameter sweep (drrrt_sweep)
#     --no-run  only merge the logs already in --out and print the tables
# Successes are exact solutions the independent validator accepted; median times count failures at the
# cap. Times are wall-clock planning times (the workspace skeleton is computed when the planner is made,
# before the timed runs; docs/results.md gives its cost).
set -euo pipefail
cd "$(dirname "$0")/.."

runs=50 cap=30 build=build out=results/drrrt sweep=0 run=1
while [ $# -gt 0 ]; do
  case "$1" in
    --runs) runs=$2; shift 2 ;;
    --time) cap=$2; shift 2 ;;
    --build) build=$2; shift 2 ;;
    --out) out=$2; shift 2 ;;
    --sweep) sweep=1; shift ;;
    --no-run) run=0; shift ;;
    -h|--help) sed -n '2,15p' "$0" | sed 's/^# \{0,1\}//'; exit 0 ;;
    *) echo "bench_drrrt.sh: unknown option $1" >&2; exit 2 ;;
  esac
done
scenarios="hallway_1robot track_1robot maze_2d"
mkdir -p "$out"

if [ "$run" = 1 ]; then
  for s in $scenarios; do
    echo "== $s: RRT, RRTConnect, DRRRT ($runs runs, cap $cap s)"
    "$build/bin/cdr_benchmark" --scenario "scenarios/$s.yaml" --planners RRT,RRTConnect,DRRRT \
      --runs "$runs" --time "$cap" --seed 1 --out "$out/$s.log"
  done
  if [ "$sweep" = 1 ]; then
    for s in $scenarios; do
      echo "== $s: DR-RRT parameter sweep ($runs runs, cap $cap s)"
      # "paper": the authors' defaults (region factor 2, explore 0.5, tau over all failures) with the
      # intermediate spacing of one robot radius; the others vary one parameter of the defaults.
      "$build/bin/drrrt_sweep" --scenario "scenarios/$s.yaml" --runs "$runs" --time "$cap" --seed 1 \
        --out "$out/sweep_$s.log" \
        --config default \
        --config paper:region_factor=2,explore=0.5,failures_since_advance=0,intermediate_spacing=0.15 \
        --config factor2:region_factor=2 --config factor3:region_factor=3 --config factor6:region_factor=6 \
        --config tau_total:failures_since_advance=0 \
        --config explore0.05:explore=0.05 --config explore0.5:explore=0.5
    done
  fi
fi

logs=$(ls "$out"/*.log)
rm -f "$out/drrrt.db"
ompl_benchmark_statistics $logs -d "$out/drrrt.db" > /dev/null
/usr/bin/python3 - "$out/drrrt.db" "$out/table.md" <<'EOF'
import collections, sqlite3, statistics, sys

db, table_file = sys.argv[1], sys.argv[2]
con = sqlite3.connect(db)
cols = {r[1] for r in con.execute("PRAGMA table_info(runs)")}
status = dict(con.execute("SELECT value, description FROM enums WHERE name = 'status'"))
extra = [c for c in ("regions_created", "regions_passed", "regions_deleted_by_failure") if c in cols]
rows = con.execute(
    "SELECT e.name, p.name, e.timelimit, r.time, r.status, r.validated, r.makespan, r.graph_states"
    + "".join(", r." + c for c in extra)
    + " FROM runs r JOIN experiments e ON r.experimentid = e.id JOIN plannerConfigs p ON r.plannerid = p.id"
).fetchall()
cells = collections.OrderedDict()
for row in rows:
    experiment, planner, cap, time, st, valid, span, states = row[:8]
    planner = planner.replace("geometric_", "", 1)
    scenario = experiment.replace("_drrrt_sweep", "").replace("_1robots", "")
    ok = status.get(st, "") == "Exact solution" and valid == 1
    cells.setdefault((scenario, planner), []).append(
        dict(cap=cap, time=time if ok else cap, ok=ok, span=span if ok else None, states=states,
             extra=row[8:]))

def med(values):
    values = [v for v in values if v is not None]
    return statistics.median(values) if values else None

lines = ["| scenario | planner | success | median time (s) | median makespan (s) | median tree states | "
         "median regions created / passed / failed |", "|---|---|---|---|---|---|---|"]
medians = {}
for (scenario, planner), runs in sorted(cells.items()):
    t = med([r["time"] for r in runs])
    medians[(scenario, planner)] = t
    span = med([r["span"] for r in runs])
    regions = "–"
    if extra and all(r["extra"][0] is not None for r in runs):
        regions = " / ".join(f"{med([r['extra'][i] for r in runs]):g}" for i in range(len(extra)))
    lines.append(f"| {scenario} | {planner} | {sum(r['ok'] for r in runs)}/{len(runs)} | {t:.4f} | "
                 + (f"{span:.2f}" if span is not None else "–")
                 + f" | {med([r['states'] for r in runs]):g} | {regions} |")
lines.append("")
for scenario in sorted({s for s, _ in cells}):
    dr, rrt = medians.get((scenario, "DR-RRT")), medians.get((scenario, "Composite RRT"))
    if dr is not None and rrt:
        lines.append(f"- {scenario}: median DR-RRT / RRT time = {dr / rrt:.3f}")
text = "\n".join(lines)
open(table_file, "w").write(text + "\n")
print(text)
EOF
echo "wrote $out/drrrt.db and $out/table.md"
