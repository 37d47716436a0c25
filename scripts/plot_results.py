#!/usr/bin/python3
"""Tables (Markdown) and plots (PNG) from an ompl_benchmark_statistics database made by scripts/compare.sh.

Per (scenario, robots, planner): runs, successes (an exact solution the independent validator accepted),
median planning time with failures counted at the time cap, median makespan over the successes, and the
number of solutions the validator checked. A cell stopped after failures in a row (cdr_benchmark --stop-after,
column cell_stopped) shows its runs that were not run as "(K not run)" next to the success count; they are
failures at the cap like the others. Runs of one (scenario, robots, planner) from several logs are
pooled (e.g. the maps preset: one run per scen file, the scenario being the map); cells.md has the same
figures with one row per (scenario, N) and a column group per planner, compact.md the same in two narrow
tables ("success, median time" per planner; median makespans). Plots: one PNG per
scenario (success, median time, median makespan against the team size) and overview.png (success and median
time of every scenario and planner in one figure) and matrix.png (the same as two labelled heat maps, rows
(scenario, N), columns planners: readable with many planners).

    /usr/bin/python3 scripts/plot_results.py results.db --out DIR
"""
import argparse
import collections
import os
import sqlite3
import statistics

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402


def columns(cursor, table):
    cursor.execute(f"PRAGMA table_info({table})")
    return {row[1] for row in cursor.fetchall()}


def load(db):
    con = sqlite3.connect(db)
    cur = con.cursor()
    exp_cols, run_cols = columns(cur, "experiments"), columns(cur, "runs")
    for needed in ("scenario", "robots"):
        if needed not in exp_cols:
            raise SystemExit(f"{db}: experiments table has no '{needed}' column (not a cdr_benchmark log?)")
    makespan = "makespan" if "makespan" in run_cols else "NULL"
    validated = "validated" if "validated" in run_cols else "NULL"
    stopped = "cell_stopped" if "cell_stopped" in run_cols else "0"
    cur.execute(
        f"""SELECT e.scenario, e.robots, p.name, e.timelimit, r.time, r.status, {makespan}, {validated}, {stopped}
            FROM runs r JOIN experiments e ON r.experimentid = e.id JOIN plannerConfigs p ON r.plannerid = p.id"""
    )
    cur2 = con.cursor()
    cur2.execute("SELECT value, description FROM enums WHERE name = 'status'")
    status_names = dict(cur2.fetchall())
    cells = collections.defaultdict(list)
    for scenario, robots, planner, cap, time, status, span, valid, skipped in cur.fetchall():
        exact = status_names.get(status, "") == "Exact solution"
        planner = planner.split("_", 1)[1] if planner.startswith("geometric_") else planner
        cells[(os.path.basename(str(scenario)).replace(".yaml", ""), int(robots), planner)].append(
            dict(cap=cap, time=time, exact=exact, makespan=span, valid=valid, skipped=skipped == 1)
        )
    return cells


def summarise(runs):
    cap = runs[0]["cap"]
    ok = [r for r in runs if r["exact"] and r["valid"] == 1]
    times = [r["time"] if (r["exact"] and r["valid"] == 1) else cap for r in runs]
    spans = [r["makespan"] for r in ok if r["makespan"] is not None]
    checked = sum(1 for r in runs if r["valid"] is not None and r["exact"])
    rejected = sum(1 for r in runs if r["exact"] and r["valid"] == 0)
    return dict(
        runs=len(runs),
        success=len(ok),
        median_time=statistics.median(times),
        median_makespan=statistics.median(spans) if spans else None,
        checked=checked,
        rejected=rejected,
        skipped=sum(1 for r in runs if r["skipped"]),
        cap=cap,
    )


def success(s):
    """'3/5', or '1/5 (2 not run)' where the cell was stopped."""
    return f"{s['success']}/{s['runs']}" + (f" ({s['skipped']} not run)" if s["skipped"] else "")


def markdown(summary):
    lines = [
        "| scenario | N | planner | success | median time (s) | median makespan (s) | validated / exact |",
        "|---|---|---|---|---|---|---|",
    ]
    for (scenario, robots, planner), s in sorted(summary.items()):
        span = f"{s['median_makespan']:.2f}" if s["median_makespan"] is not None else "–"
        lines.append(
            f"| {scenario} | {robots} | {planner} | {success(s)} | {s['median_time']:.3f} "
            f"| {span} | {s['checked'] - s['rejected']}/{s['checked']} |"
        )
    return "\n".join(lines)


def pivot(summary):
    """One row per (scenario, N), one column group per planner: success, median time, median makespan."""
    planners = sorted({planner for (_, _, planner) in summary}, key=lambda p: ("CDR" not in p, p))
    cells = sorted({(scenario, robots) for (scenario, robots, _) in summary})
    head = "| scenario | N | " + " | ".join(f"{p} success | median s | makespan s" for p in planners) + " |"
    lines = [head, "|---|---|" + "---|---|---|" * len(planners)]
    for scenario, robots in cells:
        row = [scenario, str(robots)]
        for planner in planners:
            s = summary.get((scenario, robots, planner))
            if s is None:
                row += ["", "", ""]
                continue
            span = f"{s['median_makespan']:.1f}" if s["median_makespan"] is not None else "–"
            row += [success(s), f"{s['median_time']:.2f}", span]
        lines.append("| " + " | ".join(row) + " |")
    return "\n".join(lines)


def compact(summary):
    """Two narrow tables for many planners, one row per (scenario, N): 'success, median time' per planner, then
    the median makespans."""
    planners = sorted({planner for (_, _, planner) in summary}, key=lambda p: ("CDR" not in p, "Composite" not in p, p))
    cells = sorted({(scenario, robots) for (scenario, robots, _) in summary})
    head = "| scenario | N | " + " | ".join(planners) + " |"
    rule = "|---|---|" + "---|" * len(planners)
    times, spans = [head, rule], [head, rule]
    for scenario, robots in cells:
        time_row, span_row = [scenario, str(robots)], [scenario, str(robots)]
        for planner in planners:
            s = summary.get((scenario, robots, planner))
            time_row.append(f"{success(s)}, {s['median_time']:.2f}" if s else "")
            span_row.append(f"{s['median_makespan']:.1f}" if s and s["median_makespan"] is not None else ("–" if s else ""))
        times.append("| " + " | ".join(time_row) + " |")
        spans.append("| " + " | ".join(span_row) + " |")
    return "\n".join(times) + "\n\nMedian makespan (s) of the successful runs:\n\n" + "\n".join(spans)


def targets(summary):
    """The issue's comparison targets per (scenario, N): CDR-RRT's success, its time against the fastest stock
    planner where that planner's success is under 100%, and its makespan against Composite RRT's."""
    cells = collections.defaultdict(dict)
    for (scenario, robots, planner), s in summary.items():
        cells[(scenario, robots)][planner] = s
    lines = [
        "| scenario | N | CDR-RRT success | CDR-RRT median time (s) | best stock planner (success, median s) "
        "| time ratio | ≤ 1/10 where stock < 100% | makespan / Composite RRT's | ≤ 0.7 |",
        "|---|---|---|---|---|---|---|---|---|",
    ]
    for (scenario, robots), planners in sorted(cells.items()):
        cdr = next((s for name, s in planners.items() if "CDR" in name), None)
        # Stock planners only (OMPL's, on the composite space), not the roadmap baselines (Decoupled PRM, MRdRRT, ...).
        stock = {name: s for name, s in planners.items() if name.startswith("Composite ")}
        if cdr is None or not stock:
            continue
        best_name, best = min(stock.items(), key=lambda item: item[1]["median_time"])
        ratio = cdr["median_time"] / best["median_time"] if best["median_time"] > 0 else float("inf")
        applies = best["success"] < best["runs"]
        time_met = ("yes" if ratio <= 0.1 else "**no**") if applies else "n/a (stock 100%)"
        rrt = next((s for name, s in stock.items() if name.endswith("RRT") and "Connect" not in name), None)
        if rrt and rrt["median_makespan"] and cdr["median_makespan"]:
            span_ratio = cdr["median_makespan"] / rrt["median_makespan"]
            span, span_met = f"{span_ratio:.2f}", ("yes" if span_ratio <= 0.7 else "**no**")
        else:
            span, span_met = "–", "n/a (RRT did not solve)"
        lines.append(
            f"| {scenario} | {robots} | {cdr['success']}/{cdr['runs']} | {cdr['median_time']:.3f} "
            f"| {best_name} ({best['success']}/{best['runs']}, {best['median_time']:.3f}) | {ratio:.4f} "
            f"| {time_met} | {span} | {span_met} |"
        )
    return "\n".join(lines)


def success_and_time_axes(ax_success, ax_time, points, cap, **style):
    """Plots one line of success (%) and median time against the team size, and labels both axes."""
    ns = [p[0] for p in points]
    ax_success.plot(ns, [100.0 * p[1]["success"] / p[1]["runs"] for p in points], **style)
    ax_time.plot(ns, [p[1]["median_time"] for p in points], **style)
    ax_time.axhline(cap, color="grey", linestyle=":", linewidth=1)
    ax_time.set_yscale("log")
    ax_success.set_ylim(-5, 105)
    ax_success.set_xlabel("robots")
    ax_success.set_ylabel("validated successes (%)")
    ax_time.set_xlabel("robots")
    ax_time.set_ylabel("median planning time (s), failures at cap")


MARKERS = (("CDR", "o"), ("RRTConnect", "s"), ("Decoupled", "D"), ("MRdRRT", "v"), ("CBS", "P"), ("MAPF", "*"), ("PRM", "^"))


def marker(planner):
    return next((m for name, m in MARKERS if name in planner), "x")


def plot(summary, out):
    # One colour and marker per planner in every panel and figure (a panel may lack some planners).
    colours = {p: f"C{i % 10}" for i, p in enumerate(sorted({planner for (_, _, planner) in summary}))}
    by_scenario = collections.defaultdict(lambda: collections.defaultdict(list))
    for (scenario, robots, planner), s in summary.items():
        by_scenario[scenario][planner].append((robots, s))
    written = []
    for scenario, planners in sorted(by_scenario.items()):
        fig, (ax_success, ax_time, ax_span) = plt.subplots(1, 3, figsize=(14, 3.6))
        for planner, points in sorted(planners.items()):
            points.sort(key=lambda p: p[0])
            cap = points[0][1]["cap"]
            style = dict(color=colours[planner], marker=marker(planner), label=planner)
            success_and_time_axes(ax_success, ax_time, points, cap, **style)
            spans = [(n, p["median_makespan"]) for n, p in points if p["median_makespan"] is not None]
            if spans:
                ax_span.plot(*zip(*spans), **style)
        ax_span.set_xlabel("robots")
        ax_span.set_ylabel("median makespan (s)")
        ax_time.legend(fontsize=8)
        fig.suptitle(scenario)
        fig.tight_layout()
        path = os.path.join(out, f"{scenario}.png")
        fig.savefig(path, dpi=110)
        plt.close(fig)
        written.append(path)
    return written


def overview(summary, out):
    """Success and median time of every (scenario, planner) against the team size, in one figure."""
    lines = collections.defaultdict(list)
    for (scenario, robots, planner), s in summary.items():
        lines[(scenario, planner)].append((robots, s))
    fig, (ax_success, ax_time) = plt.subplots(1, 2, figsize=(12, 4.2))
    styles = {}
    for (scenario, planner), points in sorted(lines.items()):
        points.sort(key=lambda p: p[0])
        colour = styles.setdefault(scenario, f"C{len(styles) % 10}")
        style = dict(color=colour, marker=marker(planner), linestyle="-" if "CDR" in planner else ":")
        success_and_time_axes(ax_success, ax_time, points, points[0][1]["cap"], label=f"{scenario} {planner}", **style)
    ax_time.legend(fontsize=7, ncol=2)
    fig.tight_layout()
    path = os.path.join(out, "overview.png")
    fig.savefig(path, dpi=110)
    plt.close(fig)
    return path


def matrix(summary, out):
    """Success (%) and median time (failures at the cap) as two heat maps, rows (scenario, N), columns planners,
    each cell labelled: the overview that stays readable with many planners."""
    planners = sorted({planner for (_, _, planner) in summary}, key=lambda p: ("CDR" not in p, "Composite" not in p, p))
    rows = sorted({(scenario, robots) for (scenario, robots, _) in summary})
    fig, axes = plt.subplots(1, 2, figsize=(3.2 + 1.9 * len(planners), 0.8 + 0.3 * len(rows)))
    for ax, key, title in ((axes[0], "success", "validated successes (%)"),
                           (axes[1], "median_time", "median planning time (s), failures at cap")):
        values, labels = [], []
        for row in rows:
            line, text = [], []
            for planner in planners:
                s = summary.get((row[0], row[1], planner))
                if s is None:
                    line.append(float("nan"))
                    text.append("")
                elif key == "success":
                    line.append(100.0 * s["success"] / s["runs"])
                    text.append(f"{s['success']}/{s['runs']}")
                else:
                    line.append(max(s["median_time"], 1e-3))
                    text.append(f"{s['median_time']:.2f}")
            values.append(line)
            labels.append(text)
        norm = matplotlib.colors.LogNorm(1e-3, max(s["cap"] for s in summary.values())) if key != "success" else None
        cmap = "RdYlGn" if key == "success" else "RdYlGn_r"
        ax.imshow(values, cmap=cmap, norm=norm, vmin=None if norm else 0, vmax=None if norm else 100, aspect="auto")
        for i, text in enumerate(labels):
            for j, label in enumerate(text):
                ax.text(j, i, label, ha="center", va="center", fontsize=7)
        ax.set_xticks(range(len(planners)))
        ax.set_xticklabels(planners, rotation=30, ha="right", fontsize=8)
        ax.set_yticks(range(len(rows)))
        ax.set_yticklabels([f"{scenario} {robots}" for scenario, robots in rows], fontsize=8)
        ax.set_title(title, fontsize=9)
    fig.tight_layout()
    path = os.path.join(out, "matrix.png")
    fig.savefig(path, dpi=110)
    plt.close(fig)
    return path


def main():
    parser = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    parser.add_argument("db")
    parser.add_argument("--out", default=".")
    args = parser.parse_args()
    os.makedirs(args.out, exist_ok=True)
    summary = {key: summarise(runs) for key, runs in load(args.db).items()}
    table = markdown(summary)
    with open(os.path.join(args.out, "table.md"), "w") as f:
        f.write(table + "\n")
    with open(os.path.join(args.out, "cells.md"), "w") as f:  # the same, one row per (scenario, N)
        f.write(pivot(summary) + "\n")
    with open(os.path.join(args.out, "compact.md"), "w") as f:  # success and median time; makespans apart
        f.write(compact(summary) + "\n")
    print(table)
    comparison = targets(summary)
    if comparison.count("\n") > 1:
        with open(os.path.join(args.out, "targets.md"), "w") as f:
            f.write(comparison + "\n")
        print()
        print(comparison)
    validated = sum(s["checked"] - s["rejected"] for s in summary.values())
    checked = sum(s["checked"] for s in summary.values())
    print(f"\nvalidator: {validated} of {checked} exact solutions accepted")
    for path in plot(summary, args.out) + [overview(summary, args.out), matrix(summary, args.out)]:
        print("wrote", path)


if __name__ == "__main__":
    main()
