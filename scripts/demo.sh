#!/usr/bin/env bash
# The main job: install missing packages, build, plan the default scenario and write the plan and its picture.
#   scripts/demo.sh [extra cdr_plan options...]
set -euo pipefail
cd "$(dirname "$0")/.."
scripts/build.sh
mkdir -p out
build/bin/cdr_plan --scenario scenarios/hallway_cross.yaml --robots 4 --planner CDRRRT --time 60 --seed 1 \
  --out out/hallway_cross_4.plan.yaml --svg out/hallway_cross_4.svg --json "$@"
echo "plan: out/hallway_cross_4.plan.yaml   picture: out/hallway_cross_4.svg"
