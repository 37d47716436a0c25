#!/usr/bin/env bash
# Makes the README's viewer screenshot: plans hallway_cross with 6 robots (CDR-RRT, seed 1), writes the HTML
# viewer with the skeleton overlay and takes a headless-Chromium screenshot at t = 0.62 x makespan (the left team in the hallway).
#   scripts/viewer_screenshot.sh [--bin DIR] [--out PNG]
set -euo pipefail
cd "$(dirname "$0")/.."
bin=build/bin out=docs/figures/viewer_hallway_cross_6.png
while [ $# -gt 0 ]; do
  case "$1" in
    --bin) bin=$2; shift 2 ;;
    --out) out=$2; shift 2 ;;
    *) echo "viewer_screenshot.sh: unknown option $1" >&2; exit 2 ;;
  esac
done
mkdir -p out "$(dirname "$out")"
"$bin/cdr_plan" --scenario scenarios/hallway_cross.yaml --robots 6 --seed 1 --html out/hallway_cross_6.html \
  --html-skeleton
/usr/bin/python3 scripts/viewer_headless.py screenshot --html out/hallway_cross_6.html --out "$out" \
  --fraction 0.62 --size 1100x560 --option names=true
