#!/usr/bin/env python3
"""scripts/synth_movingai.py end to end (ctest tool_synth_movingai).

  synth_movingai_test.py --script scripts/synth_movingai.py --bin BUILD/bin --work DIR [--benchmark DIR]

For small maps of every class: the same seed writes the same files and another seed other maps; each .scen
lists distinct starts, distinct goals, none at its own start, in one 4-connected component, buckets of
length / 4; cdr_plan reads every map and scen (exit 0 or 1, never 2); agent by agent the optimal-length
column lies between our own bounds: cdr_plan's makespan lower bound of a 0.3 m disc at 1 m/s on 1 m cells
(any-angle, so not above the octile length) and mapf_solve's 4-connected shortest path d4 (octile <= d4 <=
sqrt 2 octile, since no corner is cut each diagonal can be two straight steps; d4 = octile exactly when the
octile length is whole, i.e. the path needs no diagonal); on an empty map the lower bound is the straight
line (less the goal tolerance). With --benchmark, the script recomputes the optimal lengths of a real scen. Bad arguments exit 2.
"""

import argparse
import json
import math
import os
import shutil
import subprocess
import sys

failures = []


def check(ok, what):
    if not ok:
        failures.append(what)
        print("FAIL: " + what, file=sys.stderr)


def run(cmd, timeout=60):
    return subprocess.run(cmd, capture_output=True, text=True, timeout=timeout)


def read_scen(path):
    with open(path) as f:
        lines = f.read().splitlines()
    return lines[0], [line.split("\t") for line in lines[1:]]


def read_map(path):
    with open(path) as f:
        lines = f.read().splitlines()
    return lines[:4], lines[4:]


def component(rows, cell):
    width, height = len(rows[0]), len(rows)
    seen, stack = {cell}, [cell]
    while stack:
        x, y = stack.pop()
        for nx, ny in ((x + 1, y), (x - 1, y), (x, y + 1), (x, y - 1)):
            if 0 <= nx < width and 0 <= ny < height and rows[ny][nx] == "." and (nx, ny) not in seen:
                seen.add((nx, ny))
                stack.append((nx, ny))
    return seen


def main():
    parser = argparse.ArgumentParser()
    parser.add_argument("--script", required=True)
    parser.add_argument("--bin", required=True)
    parser.add_argument("--work", required=True)
    parser.add_argument("--benchmark")
    args = parser.parse_args()
    synth = [sys.executable, args.script]
    shutil.rmtree(args.work, ignore_errors=True)
    os.makedirs(args.work)
    maps = ["empty-12-12", "random-16-16-20", "maze-15-15-2", "room-17-17-4", "maze-9-9-1"]
    work_a, work_b, work_c = (os.path.join(args.work, d) for d in ("a", "b", "seed2"))
    for out, seed in ((work_a, 1), (work_b, 1), (work_c, 2)):
        r = run(synth + maps + ["--out", out, "--seed", str(seed), "--scens", "2"])
        check(r.returncode == 0, f"synth_movingai.py --out {out} --seed {seed}: exit {r.returncode}: {r.stderr}")
    if failures:
        return 1

    for name in maps:
        for f in [f"{name}.map", f"{name}-random-1.scen", f"{name}-random-2.scen"]:
            a, b, c = (open(os.path.join(w, name, f)).read() for w in (work_a, work_b, work_c))
            check(a == b, f"{name}/{f}: another file from the same seed")
            if not name.startswith("empty"):
                check(a != c, f"{name}/{f}: the same file from seed 2")
        header, rows = read_map(os.path.join(work_a, name, name + ".map"))
        width, height = map(int, name.split("-")[1:3])
        check(header == ["type octile", f"height {height}", f"width {width}", "map"], f"{name}.map header {header}")
        check(len(rows) == height and all(len(r) == width and set(r) <= set(".@") for r in rows),
              f"{name}.map: {height} rows of {width} of . and @")
        s1, s2 = (read_scen(os.path.join(work_a, name, f"{name}-random-{i}.scen")) for i in (1, 2))
        check(s1[1] != s2[1], f"{name}: scens 1 and 2 are the same")
        version, entries = s1
        largest = max((component(rows, (x, y)) for y in range(height) for x in range(width) if rows[y][x] == "."),
                      key=len)
        check(version == "version 1" and len(entries) == min(1000, len(largest) // 2),
              f"{name}: version line, half the largest component's cells as agents")
        starts = [(int(e[4]), int(e[5])) for e in entries]
        goals = [(int(e[6]), int(e[7])) for e in entries]
        check(len(set(starts)) == len(starts) and len(set(goals)) == len(goals), f"{name}: repeated start or goal")
        check(all(s != g for s, g in zip(starts, goals)), f"{name}: an agent's goal is its start")
        check(all(c in largest for c in starts + goals), f"{name}: an agent outside the largest component")
        for e in entries:
            check(len(e) == 9 and e[1] == name + ".map" and e[2:4] == [str(width), str(height)],
                  f"{name}: entry {e}")
            check(int(e[0]) == int(float(e[8]) // 4), f"{name}: bucket of {e}")

        scen = os.path.join(work_a, name, f"{name}-random-1.scen")
        map_file = os.path.join(work_a, name, name + ".map")
        plan = [os.path.join(args.bin, "cdr_plan"), "--map", map_file, "--planner", "RRTConnect", "--time", "0.05",
                "--lb-time", "10", "--json"]
        r = run(plan + ["--scen", scen, "--agents", str(len(entries))])
        check(r.returncode in (0, 1), f"cdr_plan {name} with {len(entries)} agents: exit {r.returncode}: {r.stderr}")
        if r.returncode in (0, 1):
            check(json.loads(r.stdout.splitlines()[-1])["robots"] == len(entries), f"cdr_plan {name}: robots")
        for i in range(4):
            one = os.path.join(args.work, f"{name}-agent{i}.scen")
            with open(one, "w") as f:
                f.write("version 1\n" + "\t".join(entries[i]) + "\n")
            length = float(entries[i][8])
            r = run(plan + ["--scen", one, "--agents", "1"])
            lb = json.loads(r.stdout.splitlines()[-1])["makespan_lower_bound_s"] if r.returncode in (0, 1) else None
            check(lb is not None and lb <= length + 1e-6, f"{name} agent {i}: lower bound {lb} above octile {length}")
            if name.startswith("empty"):
                dx, dy = abs(starts[i][0] - goals[i][0]), abs(starts[i][1] - goals[i][1])
                check(abs(length - (max(dx, dy) + (math.sqrt(2) - 1) * min(dx, dy))) < 1e-6,
                      f"{name} agent {i}: octile {length} on an empty map")
                # The bound ends within the goal tolerance (0.05 m for imported maps) of the goal.
                check(lb is not None and abs(lb - (math.hypot(dx, dy) - 0.05)) < 1e-6,
                      f"{name} agent {i}: lower bound {lb}, straight line {math.hypot(dx, dy)} less 0.05 m")
            r = run([os.path.join(args.bin, "mapf_solve"), "--map", map_file, "--scen", one, "--agents", "1",
                     "--objective", "makespan", "--json"])
            d4 = json.loads(r.stdout.splitlines()[-1])["makespan"] if r.returncode == 0 else None
            check(d4 is not None and length <= d4 + 1e-6 and d4 <= math.sqrt(2) * length + 1e-6,
                  f"{name} agent {i}: 4-connected {d4} outside [octile, sqrt 2 octile] of {length}")
            whole = abs(length - round(length)) < 1e-6
            check(d4 is not None and whole == (abs(d4 - length) < 1e-6),
                  f"{name} agent {i}: 4-connected {d4}, octile {length}")

    if args.benchmark:
        real = os.path.join(args.benchmark, "random-32-32-20")
        if os.path.isdir(real):
            r = run(synth + ["--check-scen", os.path.join(real, "random-32-32-20.map"),
                             os.path.join(real, "random-32-32-20-random-1.scen")])
            check(r.returncode == 0, f"--check-scen on the benchmark's random-32-32-20-random-1: {r.stdout}{r.stderr}")
        else:
            print(f"no {real}: the benchmark's own lengths are not compared")

    bad = [(["empty-32"], "map 'empty-32': not one of"),
           (["corridor-32-32-2"], "not one of"),
           (["random-32-32-100"], "obstacle percentage must be 0 to 99"),
           (["maze-32-32-0"], "corridor width must be 1 to 31"),
           (["room-32-32-1"], "room size must be 2 to 33"),
           (["empty-9000-10"], "at most 8192 cells"),
           (["empty-4096-2048"], "8388608 cells, more than the 4194304"),
           (["empty-2-2", "--agents", "4"], "--agents 4: its largest free component has 4 cells"),
           (["empty-1-1"], "has 1 cell(s): no room for an agent"),
           (["empty-8-8", "--agents", "0"], "--agents 0: must be at least 1"),
           (["empty-8-8", "--scens", "0"], "--scens 0: must be at least 1"),
           (["room-8-8-4", "--extra-doors", "2"], "--extra-doors 2.0: must be a chance from 0 to 1"),
           (["empty-8-8", "--seed", "x"], "argument --seed: invalid int value"),
           ([], "give at least one map NAME")]
    for extra, message in bad:
        cmd = synth + extra + (["--out", os.path.join(args.work, "bad")] if extra else [])
        r = run(cmd)
        check(r.returncode == 2 and "synth_movingai.py: error: " in r.stderr and message in r.stderr,
              f"{' '.join(extra)}: exit {r.returncode}, stderr {r.stderr!r} (expected 2 and '{message}')")
    r = run(synth + ["empty-8-8"])
    check(r.returncode == 2 and "--out DIR is needed" in r.stderr, f"no --out: exit {r.returncode}")
    check(not os.path.exists(os.path.join(args.work, "bad", "empty-2-2")), "a bad call wrote files")
    print(f"{len(failures)} failures")
    return 1 if failures else 0


if __name__ == "__main__":
    sys.exit(main())
