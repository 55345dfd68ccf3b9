#!/usr/bin/python3
"""Summarises a `puma-blocks bench` database (built by ompl_benchmark_statistics from its logs): per query and
planner the success rate, median and quartile times, path lengths and checks, as a markdown table, and a PNG of
the times (box plots, log scale).

Usage: plot_bench.py bench.db bench.png [table.md]
"""
import sqlite3
import sys

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402


def quantile(values, q):
    if not values:
        return float("nan")
    v = sorted(values)
    pos = q * (len(v) - 1)
    lo = int(pos)
    hi = min(lo + 1, len(v) - 1)
    return v[lo] + (pos - lo) * (v[hi] - v[lo])


def main():
    db, target = sys.argv[1], sys.argv[2]
    table_path = sys.argv[3] if len(sys.argv) > 3 else None
    con = sqlite3.connect(db)
    # The planner's solve() alone (our `solve time` property; absent from logs of other programs).
    columns = {row[1] for row in con.execute("PRAGMA table_info(runs)")}
    solve_time = "r.solve_time" if "solve_time" in columns else "NULL"
    rows = con.execute(
        "SELECT e.query, p.name, r.time, " + solve_time + ", r.solved, r.solution_length, r.simplified_solution_length, "
        "r.valid_checks, r.solution_difference, e.timelimit FROM runs r JOIN experiments e ON r.experimentid = e.id "
        "JOIN plannerConfigs p ON r.plannerid = p.id ORDER BY e.id, p.name, r.run_index").fetchall()
    groups = {}
    order = []
    for query, planner, time, solve, solved, length, simplified, checks, difference, limit in rows:
        key = (query, planner.replace("geometric_", ""))
        if key not in groups:
            groups[key] = []
            order.append(key)
        groups[key].append((time, solved, length, simplified, checks, difference, limit, solve))

    lines = ["| query | planner | runs | solved | time s: median [q1, q3] | solve() alone s: median | raw / simplified "
             "length rad (median, solved) | valid checks (median) | distance left when not solved (median) |",
             "|---|---|---|---|---|---|---|---|---|"]
    for key in order:
        g = groups[key]
        times = [x[0] for x in g]
        solved = [x for x in g if x[1] == 1]
        unsolved = [x[5] for x in g if x[1] != 1 and x[5] is not None]
        solves = [x[7] for x in g if x[7] is not None]
        lines.append("| %s | %s | %d | %.0f%% | %.4f [%.4f, %.4f] | %s | %s | %.0f | %s |" % (
            key[0], key[1], len(g), 100.0 * len(solved) / len(g), quantile(times, 0.5), quantile(times, 0.25),
            quantile(times, 0.75), "%.4f" % quantile(solves, 0.5) if solves else "-",
            "%.2f / %.2f" % (quantile([x[2] for x in solved], 0.5), quantile([x[3] for x in solved], 0.5))
            if solved else "-",
            quantile([x[4] for x in g], 0.5), "%.3f" % quantile(unsolved, 0.5) if unsolved else "-"))
    text = "\n".join(lines) + "\n"
    if table_path:
        with open(table_path, "w") as f:
            f.write(text)
    else:
        sys.stdout.write(text)

    queries = []
    for q, _ in order:
        if q not in queries:
            queries.append(q)
    planners = sorted({p for _, p in order})
    colours = {"RRT": "tab:blue", "RRTConnect": "tab:red"}
    fig, ax = plt.subplots(figsize=(max(8.0, 0.6 * len(queries)), 5))
    width = 0.8 / len(planners)
    for i, p in enumerate(planners):
        data = [[x[0] for x in groups.get((q, p), [])] for q in queries]
        pos = [j + (i - (len(planners) - 1) / 2) * width for j in range(len(queries))]
        box = ax.boxplot(data, positions=pos, widths=width * 0.9, patch_artist=True, showfliers=True)
        for patch in box["boxes"]:
            patch.set_facecolor(colours.get(p, "tab:grey"))
            patch.set_alpha(0.6)
        ax.plot([], [], color=colours.get(p, "tab:grey"), linewidth=8, alpha=0.6, label=p)
    ax.set_xticks(range(len(queries)))
    ax.set_xticklabels(queries, rotation=30, ha="right", fontsize=8)
    ax.set_yscale("log")
    ax.set_ylabel("time per run (s), OMPL Benchmark")
    limit = rows[0][8] if rows else None
    if limit:
        ax.axhline(limit, color="grey", linestyle="--", linewidth=0.8)
        ax.text(len(queries) - 0.5, limit * 1.05, "time limit", ha="right", fontsize=8, color="grey")
    ax.legend()
    ax.grid(True, axis="y", which="both", alpha=0.3)
    fig.tight_layout()
    fig.savefig(target, dpi=110)


if __name__ == "__main__":
    main()
