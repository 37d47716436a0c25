#!/usr/bin/env bash
# Plan quality (issue 13): makespan / lower bound, retiming cost and delay safety of cdr_plan's plans.
#
#   scripts/plan_quality.sh [--preset paper6|maps|synthetic|n100] [--cells "S N; S N; ..."] [--planner P] [--args "..."]
#                           [--seeds "1 2 3 4 5"] [--time S] [--lb-time S] [--delays K] [--out DIR] [--bin DIR]
#                           [--maps DIR]
#     --preset  paper6: the paper families at N = 6 (inlet 2); maps: the MovingAI maps of --maps at k = 10
#               and 50 agents (cell "movingai/MAP K": scen MAP-random-I for every I of --seeds, seed 1);
#               synthetic: maps of the benchmark's classes we have no copy of, written by
#               scripts/synth_movingai.py (seed 1) into --maps (default DIR/maps), cells as for maps: empty-32-32,
#               maze-32-32-2, maze-32-32-4, room-32-32-4, random-64-64-10 at k = 10 and 50, seeds 1 2 3 unless
#               --seeds (30 runs; CDRRRT of cb1a980 took 10 min at --time 60, 8 runs failing at the cap)
#               n100: track and warehouse_1m at N = 100 (retiming cost)
#     --cells   an explicit cell list instead of a preset's ("movingai/MAP K" takes MAP from --maps)
#     --maps    the folder of MAP/MAP.map and MAP/MAP-random-I.scen (default ../shared/mapf-benchmark)
#     --planner cdr_plan --planner (default CDRRRT); --args more cdr_plan arguments (e.g. "--retime")
#     --delays  with K > 0 every valid plan is written and replayed K times by cdr_validate --delays K
#     --time    cap per run (default 60 s)
#     --lb-time cdr_plan --lb-time (default 20 s): the lower bound's own time limit. cdr_plan's default (0.5 s)
#               can cut the bound short on a busy machine (then straight lines), so ratios would move with load
# Every run appends cdr_plan's JSON (plus the replay counts) to DIR/runs.jsonl (resumable: a run already there
# is not rerun); the table (median makespan / makespan_lower_bound_s over valid runs, medians of planning and
# retiming time, replays accepted; with CDR-RRT's anytime step its first plan's ratio and the time it took) is
# printed as Markdown and written to DIR/table.md.
set -euo pipefail
cd "$(dirname "$0")/.."

preset="" cells="" planner=CDRRRT args="" seeds="" cap=60 lbtime=20 delays=0 out="" bin=build/bin maps=""
while [ $# -gt 0 ]; do
  case "$1" in
    --preset) preset=$2; shift 2 ;;
    --cells) cells=$2; shift 2 ;;
    --planner) planner=$2; shift 2 ;;
    --args) args=$2; shift 2 ;;
    --seeds) seeds=$2; shift 2 ;;
    --time) cap=$2; shift 2 ;;
    --lb-time) lbtime=$2; shift 2 ;;
    --delays) delays=$2; shift 2 ;;
    --out) out=$2; shift 2 ;;
    --bin) bin=$2; shift 2 ;;
    --maps) maps=$2; shift 2 ;;
    -h|--help) sed -n '2,24p' "$0" | sed 's/^# \{0,1\}//'; exit 0 ;;
    *) echo "plan_quality.sh: unknown option $1" >&2; exit 2 ;;
  esac
done
case "$preset" in
  "") ;;
  paper6) cells="inlet 2; hallway_cross 6; hallway_flow 6; track 6; warehouse_1m 6; warehouse_2m 6; warehouse_4m 6; open_cross 6; maze_cross_3d 6" ;;
  maps)
    maps=${maps:-../shared/mapf-benchmark}
    [ -d "$maps" ] || { echo "plan_quality.sh: no MovingAI benchmark at $maps: the maps preset is skipped" >&2; exit 0; }
    cells=""
    for k in 10 50; do for m in den312d random-32-32-10 random-32-32-20 warehouse-10-20-10-2-1; do
      cells="$cells movingai/$m $k;"
    done; done ;;
  synthetic)
    seeds=${seeds:-1 2 3}
    maps=${maps:-${out:-results/plan_quality_synthetic}/maps}
    synth="empty-32-32 maze-32-32-2 maze-32-32-4 room-32-32-4 random-64-64-10"
    scens=0
    for seed in $seeds; do
      [[ $seed =~ ^[1-9][0-9]*$ ]] || { echo "plan_quality.sh: --seeds: '$seed' is no scen number (1, 2, ...)" >&2; exit 2; }
      if [ "$seed" -gt "$scens" ]; then scens=$seed; fi
    done
    # shellcheck disable=SC2086
    python3 scripts/synth_movingai.py $synth --out "$maps" --seed 1 --scens "$scens" >&2
    cells=""
    for k in 10 50; do for m in $synth; do cells="$cells movingai/$m $k;"; done; done ;;
  n100) cells="track 100; warehouse_1m 100" ;;
  *) echo "plan_quality.sh: unknown preset $preset" >&2; exit 2 ;;
esac
[ -n "$cells" ] || { echo "plan_quality.sh: give --preset or --cells" >&2; exit 2; }
seeds=${seeds:-1 2 3 4 5} maps=${maps:-../shared/mapf-benchmark}
out=${out:-results/plan_quality${preset:+_$preset}}
mkdir -p "$out/plans"
runs="$out/runs.jsonl"
touch "$runs"

echo "$cells" | tr ';' '\n' | sed 's/^ *//;/^$/d' | while read -r scenario n; do
  for seed in $seeds; do
    problem=(--scenario "scenarios/$scenario.yaml" --robots "$n") runseed=$seed
    if [[ $scenario == movingai/* ]]; then
      map=${scenario#movingai/}
      problem=(--map "$maps/$map/$map.map" --scen "$maps/$map/$map-random-$seed.scen" --agents "$n") runseed=1
    fi
    key="${scenario//\//_}_${n}_${planner}${args:+_${args// /}}_$seed"
    grep -qF "\"key\": \"$key\"" "$runs" && continue  # json.dumps writes ": "
    plan="$out/plans/$key.plan.yaml"
    # shellcheck disable=SC2086
    json=$("$bin/cdr_plan" "${problem[@]}" --planner "$planner" $args --time "$cap" --lb-time "$lbtime" \
             --seed "$runseed" --out "$plan" --json 2>/dev/null | tail -1) || true
    [ -n "$json" ] || json='{"solved":false,"valid":false}'
    replays=null failed=null
    if [ "$delays" -gt 0 ] && [ -s "$plan" ]; then
      check=$("$bin/cdr_validate" "${problem[@]}" --plan "$plan" --delays "$delays" --json 2>/dev/null | tail -1) || true
      replays=$(echo "$check" | python3 -c 'import json,sys; print(json.load(sys.stdin).get("replays"))' 2>/dev/null || echo null)
      failed=$(echo "$check" | python3 -c 'import json,sys; print(json.load(sys.stdin).get("replays_failed"))' 2>/dev/null || echo null)
    fi
    echo "$json" | python3 -c '
import json, sys
d = json.load(sys.stdin)
d.update(key=sys.argv[1], cell=sys.argv[2], cell_robots=int(sys.argv[3]), cell_planner=sys.argv[4], cell_args=sys.argv[5],
         replays=None if sys.argv[6] == "None" or sys.argv[6] == "null" else int(sys.argv[6]),
         replays_failed=None if sys.argv[7] == "None" or sys.argv[7] == "null" else int(sys.argv[7]))
print(json.dumps(d))' "$key" "$scenario" "$n" "$planner" "$args" "$replays" "$failed" >> "$runs"
    echo "plan_quality.sh: $key done" >&2
  done
done

python3 - "$runs" "$out/table.md" <<'EOF'
import json, statistics, sys
rows = [json.loads(l) for l in open(sys.argv[1]) if l.strip()]
cells = {}
for r in rows:
    cells.setdefault((r["cell"], r["cell_robots"], r["cell_planner"], r["cell_args"]), []).append(r)
def med(xs):
    return f"{statistics.median(xs):.2f}" if xs else "-"
lines = ["| scenario | N | planner | valid/runs | median makespan / LB | max | median planning (s) | median retiming (s) | retiming / planning | replays valid | median first / LB | median anytime (s) |",
         "|---|---:|---|---:|---:|---:|---:|---:|---:|---:|---:|---:|"]
for (cell, n, planner, args), rs in cells.items():
    ok = [r for r in rs if r.get("valid")]
    ratio = [r["makespan_s"] / r["makespan_lower_bound_s"] for r in ok if r.get("makespan_lower_bound_s")]
    plan = [r["planning_time_s"] for r in ok]
    ret = [r["retime_time_s"] for r in ok if r.get("retime_time_s") is not None]
    share = [r["retime_time_s"] / r["planning_time_s"] for r in ok if r.get("retime_time_s") is not None and r["planning_time_s"] > 0]
    rep = [r for r in ok if r.get("replays")]
    replays = f"{sum(r['replays'] - r['replays_failed'] for r in rep)}/{sum(r['replays'] for r in rep)}" if rep else "-"
    lines.append(f"| {cell} | {n} | {planner}{' ' + args if args else ''} | {len(ok)}/{len(rs)} | {med(ratio)} | "
                 f"{max(ratio):.2f} | " if ratio else f"| {cell} | {n} | {planner}{' ' + args if args else ''} | {len(ok)}/{len(rs)} | - | - | ")
    # CDR-RRT's anytime step (anytime_budget): the makespan of its first retimed plan and the time spent after it.
    first = [r["first_makespan_s"] / r["makespan_lower_bound_s"] for r in ok
             if r.get("first_makespan_s") is not None and r.get("makespan_lower_bound_s")]
    anytime = [r["anytime_time_s"] for r in ok if r.get("anytime_time_s") is not None]
    lines[-1] += f"{med(plan)} | {med(ret)} | {med(share)} | {replays} | {med(first)} | {med(anytime)} |"
open(sys.argv[2], "w").write("\n".join(lines) + "\n")
print("\n".join(lines))
EOF
