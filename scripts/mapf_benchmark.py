#!/usr/bin/env python3
"""Benchmark mapf_solve (CBS and PBS) on the MovingAI maps in ../shared/mapf-benchmark.

Runs one mapf_solve process per (map, scenario, k, solver[, variant]) and writes Markdown tables:
  * the headline checks: PBS with 100 agents on each map's -random-1 scenario (runtime, sum of costs
    against the sum of individual shortest paths); CBS with 40 agents on random-32-32-10 and 50 on
    warehouse-10-20-10-2-1 (optimal sum of costs within the time limit);
  * solved counts for k = 10, 20, ..., 100 per solver and map over the chosen scenarios;
  * optionally (--ablation) CBS with its improvements switched off one at a time;
  * optionally (--pair-bound MAP:SCEN:K) a proven lower bound on the optimal sum of costs of one instance
    from two-agent subproblems: CBS solves every pair of agents optimally on its own; for any disjoint set
    of pairs, the sum of individual shortest paths plus the pairs' extra costs is a lower bound, because
    a solution restricted to a pair solves that pair. The maximum-weight matching of the pairs' extra
    costs gives the best such bound.

Every row comes from mapf_solve --json; the raw records go to --raw (JSON lines) when given.
Exit code: 0 when every run produced a record, 2 on bad arguments or a missing binary/data.
"""

import argparse
import json
import os
import subprocess
import sys
import time

MAPS = ["random-32-32-10", "random-32-32-20", "den312d", "warehouse-10-20-10-2-1"]
VARIANTS = {
    "full": [],
    "no-bypass": ["--no-bypass"],
    "no-heuristic": ["--no-heuristic"],
    "no-prioritize": ["--no-prioritize"],
    "no-target": ["--no-target"],
    "plain": ["--no-prioritize", "--no-bypass", "--no-heuristic", "--no-target"],
}


def parse_args():
    here = os.path.dirname(os.path.abspath(__file__))
    root = os.path.dirname(here)
    p = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    p.add_argument("--bin", default=os.path.join(root, "build", "bin", "mapf_solve"), help="mapf_solve executable")
    p.add_argument("--data", default=os.path.join(os.path.dirname(root), "shared", "mapf-benchmark"),
                   help="directory holding <map>/<map>.map and <map>-random-N.scen")
    p.add_argument("--maps", default=",".join(MAPS), help="comma-separated map names")
    p.add_argument("--scens", default="1,2,3,4,5", help="scenario numbers for the solved counts")
    p.add_argument("--ks", default="10,20,30,40,50,60,70,80,90,100", help="agent counts for the solved counts")
    p.add_argument("--solvers", default="pbs,cbs")
    p.add_argument("--time", type=float, default=10.0, help="time limit per run in seconds")
    p.add_argument("--skip-larger-after-fail", action="store_true",
                   help="once a solver fails a (map, scenario) at k, count larger k as failed without running")
    p.add_argument("--no-counts", action="store_true", help="only the headline checks")
    p.add_argument("--ablation", action="store_true", help="also run CBS variants without each improvement")
    p.add_argument("--ablation-cases",
                   default="random-32-32-10:1:50,60;random-32-32-20:1:30,40;den312d:1:30,40;"
                           "warehouse-10-20-10-2-1:1:60,70",
                   help="map:scenario:ks;... for the ablation")
    p.add_argument("--seed", type=int, default=1, help="passed to mapf_solve (seed of PBS's improvement phase)")
    p.add_argument("--improve-iterations", default="",
                   help="comma-separated iteration counts: the headline checks also run PBS with its improvement "
                        "phase for each (default: none)")
    p.add_argument("--improve-seconds", type=float, default=0.0,
                   help="wall-clock cap of the improvement phase (0: none)")
    p.add_argument("--headline-only", action="store_true",
                   help="only the PBS headline rows (no CBS headline rows, counts or ablation)")
    p.add_argument("--pair-bound", help="MAP:SCEN:K: only the pairwise lower bound of that instance")
    p.add_argument("--out", help="write the Markdown report here (default: stdout)")
    p.add_argument("--raw", help="append every JSON record to this file")
    p.add_argument("--from-raw", help="build the tables from the records of an earlier --raw file instead of "
                                      "running mapf_solve (same arguments otherwise)")
    return p.parse_args()


class Runner:
    def __init__(self, args):
        self.args = args
        self.raw = open(args.raw, "a") if args.raw else None
        self.recorded = {}
        if args.from_raw:
            with open(args.from_raw) as f:
                for line in f:
                    r = json.loads(line)
                    self.recorded.setdefault((r["map"], r["scen"], r["k"], r["solver"], r["variant"]), r)
        self.records = []

    def run(self, map_name, scen, k, solver, extra=()):
        a = self.args
        if a.from_raw:
            key = (map_name, scen, k, solver, " ".join(extra) or "full")
            if key not in self.recorded:
                sys.exit("mapf_benchmark: %s has no record %s" % (a.from_raw, key))
            self.records.append(self.recorded[key])
            return self.recorded[key]
        base = os.path.join(a.data, map_name)
        cmd = [a.bin, "--map", os.path.join(base, map_name + ".map"),
               "--scen", os.path.join(base, "%s-random-%d.scen" % (map_name, scen)),
               "--agents", str(k), "--solver", solver, "--time", str(a.time), "--seed", str(a.seed), "--json"]
        cmd += list(extra)
        start = time.time()
        proc = subprocess.run(cmd, stdout=subprocess.PIPE, stderr=subprocess.PIPE, universal_newlines=True,
                              timeout=a.time * 3 + 60)
        lines = [l for l in proc.stdout.splitlines() if l.strip()]
        if proc.returncode == 2 or not lines:
            sys.exit("mapf_benchmark: %s failed: %s" % (" ".join(cmd), proc.stderr.strip()))
        record = json.loads(lines[-1])
        record.update({"map": map_name, "scen": scen, "k": k, "variant": " ".join(extra) or "full",
                       "wall_s": time.time() - start})
        if self.raw:
            self.raw.write(json.dumps(record) + "\n")
            self.raw.flush()
        sys.stderr.write("%-24s scen %d k %3d %s %-14s %-11s %7.3f s\n" % (
            map_name, scen, k, solver, record["variant"], record["status"], record["runtime_s"]))
        self.records.append(record)
        return record


def headline(runner, maps):
    out = ["### Headline checks (scenario -random-1, time limit %g s)" % runner.args.time, "",
           "| solver | map | agents | status | soc | lower bound | soc / bound | runtime (s) | cpu (s) | "
           "high-level expanded | low-level expanded |",
           "|---|---|---|---|---|---|---|---|---|---|---|"]
    a = runner.args
    variants = []
    for n in [int(x) for x in a.improve_iterations.split(",") if x.strip()]:
        flags = ["--improve-iterations", str(n)]
        if a.improve_seconds > 0:
            flags += ["--improve-seconds", "%g" % a.improve_seconds]
        variants.append(flags)
    cases = []
    for m in maps:
        cases.append(("pbs", m, 100, []))
        for flags in variants:
            cases.append(("pbs", m, 100, flags))
    if "random-32-32-10" in maps and not a.headline_only:
        cases.append(("cbs", "random-32-32-10", 40, []))
    if "warehouse-10-20-10-2-1" in maps and not a.headline_only:
        cases.append(("cbs", "warehouse-10-20-10-2-1", 50, []))
    for solver, m, k, extra in cases:
        r = runner.run(m, 1, k, solver, extra)
        ratio = "%.4f" % (r["soc"] / r["lower_bound"]) if r["solved"] and r["lower_bound"] > 0 else "-"
        status = r["status"] + (" (optimal)" if r.get("optimal") and solver == "cbs" else "")
        if r["solved"] and not r["valid"]:
            status += " INVALID"
        name = solver + (" + improve %s" % extra[1] if extra else "")
        out.append("| %s | %s | %d | %s | %s | %g | %s | %.3f | %.3f | %d | %d |" % (
            name, m, k, status, r["soc"] if r["solved"] else "-", r["lower_bound"], ratio, r["runtime_s"],
            r["cpu_s"], r["high_level_expanded"], r["low_level_expanded"]))
    return out


def counts(runner, maps, solvers, scens, ks):
    a = runner.args
    out = ["### Solved counts (out of %d scenarios: random-%s; time limit %g s per run)" % (
        len(scens), ",".join(map(str, scens)), a.time), "",
        "| solver | map | " + " | ".join("k=%d" % k for k in ks) + " |",
        "|---|---|" + "---|" * len(ks)]
    for solver in solvers:
        for m in maps:
            solved = {k: 0 for k in ks}
            for s in scens:
                failed = False
                for k in ks:
                    if failed and a.skip_larger_after_fail:
                        continue
                    r = runner.run(m, s, k, solver)
                    ok = r["solved"] and r["valid"]
                    solved[k] += 1 if ok else 0
                    failed = failed or not ok
            out.append("| %s | %s | " % (solver, m) + " | ".join(str(solved[k]) for k in ks) + " |")
    return out


def quality(runner, maps):
    """PBS against the CBS optimum wherever both solved, and PBS against the bound at the largest k."""
    full = {}
    for r in runner.records:
        if r["variant"] == "full":
            full[(r["map"], r["scen"], r["k"], r["solver"])] = r
    out = ["### PBS solution quality (from the runs above)", "",
           "| map | instances both solved | PBS soc / CBS optimum: mean | max | PBS soc / bound at the largest k: "
           "min | max | PBS cpu (s) at the largest k: max |",
           "|---|---|---|---|---|---|---|"]
    kmax = max(k for (_, _, k, _) in full) if full else 0
    for m in maps:
        ratios = [full[(m, s, k, "pbs")]["soc"] / full[(m, s, k, "cbs")]["soc"]
                  for (mm, s, k, solver) in full if mm == m and solver == "cbs"
                  and (m, s, k, "pbs") in full and full[(m, s, k, "pbs")]["solved"] and full[(m, s, k, "cbs")]["solved"]]
        top = [full[key] for key in full if key[0] == m and key[2] == kmax and key[3] == "pbs" and full[key]["solved"]]
        bounds = [r["soc"] / r["lower_bound"] for r in top if r["lower_bound"] > 0]
        out.append("| %s | %d | %s | %s | %s | %s | %s |" % (
            m, len(ratios), "%.4f" % (sum(ratios) / len(ratios)) if ratios else "-",
            "%.4f" % max(ratios) if ratios else "-", "%.4f" % min(bounds) if bounds else "-",
            "%.4f" % max(bounds) if bounds else "-", "%.3f" % max(r["cpu_s"] for r in top) if top else "-"))
    return out


def ablation(runner):
    out = ["### CBS improvements (each switched off in turn; time limit %g s)" % runner.args.time, "",
           "| map | scen | agents | variant | status | soc | high-level expanded | runtime (s) |",
           "|---|---|---|---|---|---|---|---|"]
    for case in runner.args.ablation_cases.split(";"):
        m, scen, ks = case.split(":")
        for k in map(int, ks.split(",")):
            for name, flags in VARIANTS.items():
                r = runner.run(m, int(scen), k, "cbs", flags)
                out.append("| %s | %s | %d | %s | %s | %s | %d | %.3f |" % (
                    m, scen, k, name, r["status"], r["soc"] if r["solved"] else "-", r["high_level_expanded"],
                    r["runtime_s"]))
    return out


def pair_bound(args, spec):
    """Lower bound on the optimal sum of costs from optimally solved pairs of agents (see the module text)."""
    import itertools
    import tempfile
    m, scen, k = spec.split(":")
    scen, k = int(scen), int(k)
    base = os.path.join(args.data, m)
    with open(os.path.join(base, "%s-random-%d.scen" % (m, scen))) as f:
        lines = f.read().splitlines()
    header, entries = lines[0], [l for l in lines[1:] if l.strip()][:k]
    if len(entries) < k:
        sys.exit("mapf_benchmark: --pair-bound: the scenario has only %d agents" % len(entries))
    tmp = tempfile.mkdtemp(prefix="mapf_pairs_")
    scen_file = os.path.join(tmp, "sub.scen")

    def solve(agents):
        with open(scen_file, "w") as f:
            f.write(header + "\n" + "\n".join(entries[i] for i in agents) + "\n")
        cmd = [args.bin, "--map", os.path.join(base, m + ".map"), "--scen", scen_file, "--agents",
               str(len(agents)), "--solver", "cbs", "--objective", "soc", "--time", str(args.time), "--json"]
        proc = subprocess.run(cmd, stdout=subprocess.PIPE, stderr=subprocess.PIPE, universal_newlines=True)
        out = [l for l in proc.stdout.splitlines() if l.strip()]
        if proc.returncode == 2 or not out:
            sys.exit("mapf_benchmark: %s failed: %s" % (" ".join(cmd), proc.stderr.strip()))
        r = json.loads(out[-1])
        # An unfinished pair still proves its best lower bound.
        return r["soc"] if r["solved"] and r["optimal"] else int(r["lower_bound"])

    start = time.time()
    single = [solve([i]) for i in range(k)]
    extra = {}
    for i, j in itertools.combinations(range(k), 2):
        d = solve([i, j]) - single[i] - single[j]
        if d > 0:
            extra[(i, j)] = d
    import networkx
    g = networkx.Graph()
    for (i, j), d in extra.items():
        g.add_edge(i, j, weight=d)
    matching = networkx.max_weight_matching(g)
    gain = sum(extra[tuple(sorted(e))] for e in matching)
    sic = sum(single)
    out = ["### Pairwise lower bound: %s -random-%d, %d agents" % (m, scen, k), "",
           "Sum of individual shortest paths %d; %d of %d pairs cost more together than alone; the "
           "maximum-weight matching of those extra costs adds %d: **optimal sum of costs >= %d** "
           "(= %.4f x the sum of individual shortest paths). Pairs (agents counted from 0, extra cost): %s. "
           "%.0f s." % (sic, len(extra), k * (k - 1) // 2, gain, sic + gain, (sic + gain) / sic,
                        ", ".join("%d+%d: %d" % (min(e), max(e), extra[tuple(sorted(e))])
                                  for e in sorted(matching, key=lambda e: -extra[tuple(sorted(e))])),
                        time.time() - start)]
    return out


def main():
    args = parse_args()
    if not os.path.isfile(args.bin):
        sys.exit("mapf_benchmark: no mapf_solve at %s (build the mapf_solve target or pass --bin)" % args.bin)
    maps = [m for m in args.maps.split(",") if m]
    for m in maps:
        if not os.path.isfile(os.path.join(args.data, m, m + ".map")):
            sys.stderr.write("mapf_benchmark: missing map %s under %s\n" % (m, args.data))
            sys.exit(2)
    lines = ["Command: `%s`" % " ".join([os.path.relpath(sys.argv[0])] + sys.argv[1:]), ""]
    if args.pair_bound:
        print("\n".join(lines + pair_bound(args, args.pair_bound)))
        return
    runner = Runner(args)
    lines += headline(runner, maps) + [""]
    if not args.no_counts and not args.headline_only:
        lines += counts(runner, maps, args.solvers.split(","), [int(s) for s in args.scens.split(",")],
                        [int(k) for k in args.ks.split(",")]) + [""]
        lines += quality(runner, maps) + [""]
    if args.ablation and not args.headline_only:
        lines += ablation(runner) + [""]
    text = "\n".join(lines)
    if args.out:
        with open(args.out, "w") as f:
            f.write(text + "\n")
    else:
        print(text)


if __name__ == "__main__":
    try:
        main()
    except (ValueError, KeyError) as e:
        sys.stderr.write("mapf_benchmark: bad argument: %s\n" % e)
        sys.exit(2)
