#!/usr/bin/python3
"""Plots figure4_task_time's CSV like the seed's Figure 4, one panel an arrangement, one line a strategy: the moves,
our compute time, and the duration of the motion the arm executes, against the number of blocks, with the seed's
whole-task times for 3 to 5 blocks (docs/seed-report.md) on the motion row, the only like-for-like place for them
(the seed timed planning and executing its simulated motion together).

Also writes the table (markdown) RESULTS.md shows, and how each strategy's move count grows with the blocks: the
exponent k of moves ~ N^k fitted by least squares on log-log over the sizes solved.

Usage: plot_figure4.py figure4_task_time.csv figure4_task_time.png [table.md]
"""
import csv
import math
import re
import statistics
import sys

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402

ARRANGEMENTS = [("separate", "all separate"), ("one-stack", "one stack"), ("two-stacks", "two stacks")]
STRATEGY_STYLE = {"seed": ("tab:red", "o", "-"), "table": ("tab:purple", "s", "-"),
                  "optimal": ("tab:green", "^", "-"), "seed-rule": ("tab:orange", "x", ":")}
# The seed's Figure 4 (seconds, 2.2 GHz i5, read off its bars; docs/seed-report.md).
SEED = {"separate": {3: 7.4, 4: 7.8, 5: 9.7}, "one-stack": {3: 8.1, 4: 11.0, 5: 16.0},
        "two-stacks": {3: 8.6, 4: 12.4, 5: 20.5}}
NAN = float("nan")


def median_or_nan(values):
    return statistics.median(values) if values else NAN


def planned_moves(row):
    """The moves the strategy planned: those made when solved, else the N of the failure's "move k of N"."""
    if row["solved"] == "1":
        return int(row["moves"])
    m = re.search(r"move \d+ of (\d+)", row["failure"])
    return int(m.group(1)) if m else None


def cells(rows):
    """(arrangement, blocks, strategy) -> what the table and the plot show, over the solved runs."""
    out = {}
    for r in rows:
        out.setdefault((r["arrangement"], int(r["blocks"]), r["strategy"]), []).append(r)
    summary = {}
    for key, runs in out.items():
        solved = [r for r in runs if r["solved"] == "1"]
        failures = sorted({r["failure"] for r in runs if r["solved"] != "1"})
        summary[key] = {
            "runs": len(runs), "solved": len(solved), "variant": runs[0]["variant"], "fewest": runs[0]["fewest_moves"],
            "moves": median_or_nan([int(r["moves"]) for r in solved]),
            "planned": median_or_nan([m for m in map(planned_moves, runs) if m is not None]),
            "compute": median_or_nan([float(r["total_s"]) for r in solved]),
            "duration": median_or_nan([float(r["duration_s"]) for r in solved]),
            "bound": median_or_nan([float(r["bound_s"]) for r in solved if r["bound_s"]]),
            "approach": ",".join(sorted({r["approach"] for r in runs if r.get("approach")})),
            "failure": failures[0] if failures else "",
        }
    return summary


def growth_exponent(points):
    """Least-squares slope of log(moves) against log(N)."""
    if len(points) < 2:
        return NAN
    xs = [math.log(n) for n, _ in points]
    ys = [math.log(m) for _, m in points]
    mx, my = statistics.mean(xs), statistics.mean(ys)
    sxx = sum((x - mx) ** 2 for x in xs)
    return sum((x - mx) * (y - my) for x, y in zip(xs, ys)) / sxx if sxx > 0 else NAN


def plot(summary, sizes, strategies, target):
    rows = [("moves", "moves (median)"), ("compute", "compute time, s (median)"),
            ("duration", "motion the arm executes, s (median)")]
    fig, axes = plt.subplots(len(rows), len(ARRANGEMENTS), figsize=(15, 11), sharex=True)
    for col, (a, label) in enumerate(ARRANGEMENTS):
        for row, (field, ylabel) in enumerate(rows):
            ax = axes[row][col]
            for s in strategies:
                colour, marker, line = STRATEGY_STYLE.get(s, ("black", ".", "-"))
                pts = [(n, summary[(a, n, s)][field]) for n in sizes if (a, n, s) in summary]
                pts = [(n, v) for n, v in pts if v == v]
                if pts:
                    ax.plot([p[0] for p in pts], [p[1] for p in pts], marker=marker, linestyle=line, color=colour,
                            label=s)
            if field == "moves":
                fewest = [(n, int(summary[(a, n, strategies[0])]["fewest"])) for n in sizes
                          if (a, n, strategies[0]) in summary and summary[(a, n, strategies[0])]["fewest"]]
                ax.plot([p[0] for p in fewest], [p[1] for p in fewest], color="grey", linestyle="--", label="fewest")
                ax.set_title(label)
            if field == "duration":
                seed_n = sorted(SEED[a])
                ax.bar(seed_n, [SEED[a][n] for n in seed_n], 0.5, color="lightgrey", edgecolor="black",
                       label="seed report: whole task", zorder=0)
                ax.set_xlabel("blocks")
            if col == 0:
                ax.set_ylabel(ylabel)
            ax.grid(True, alpha=0.3)
            ax.set_xticks(sizes)
    axes[0][0].legend(fontsize=8)
    axes[2][0].legend(fontsize=8)
    fig.suptitle("The seed's Figure 4, like for like: every strategy on the same scenes and seeds (RRTConnect)")
    fig.tight_layout()
    fig.savefig(target, dpi=100)


def table(summary, sizes, strategies):
    lines = ["| arrangement | blocks | scene | strategy | solved | moves (fewest) | compute s | motion s | "
             "motion bound s | seed's whole task s |", "|---|---|---|---|---|---|---|---|---|---|"]
    for a, label in ARRANGEMENTS:
        for n in sizes:
            for s in strategies:
                c = summary.get((a, n, s))
                if not c:
                    continue
                seed = SEED[a].get(n)
                name = s + (" (took %s)" % c["approach"] if c["approach"] else "")
                lines.append("| %s | %d | %s | %s | %d/%d | %s (%s) | %.2f | %.1f | %.1f | %s |" % (
                    label, n, c["variant"], name, c["solved"], c["runs"],
                    "%g" % c["moves"] if c["moves"] == c["moves"] else "-", c["fewest"], c["compute"], c["duration"],
                    c["bound"], "~%.1f" % seed if seed else ""))
    lines += ["", "Growth of the move count with the blocks: moves ~ N^k, fitted over 3 to the largest N, from the moves "
              "each strategy planned (where the geometry then failed, the N of its \"move k of N\"), and the moves "
              "at the smallest and largest N:", "",
              "| arrangement | " + " | ".join(strategies) + " | fewest |", "|---|" + "---|" * (len(strategies) + 1)]
    for a, label in ARRANGEMENTS:
        cols = []
        for s in strategies + ["fewest"]:
            src = strategies[0] if s == "fewest" else s
            pts = []
            for n in sizes:
                c = summary.get((a, n, src))
                if not c:
                    continue
                value = int(c["fewest"]) if s == "fewest" and c["fewest"] else c["planned"]
                if value == value:
                    pts.append((n, value))
            k = growth_exponent(pts)
            cols.append("k = %.2f (%g at %d, %g at %d)" % (k, pts[0][1], pts[0][0], pts[-1][1], pts[-1][0])
                        if pts else "-")
        lines.append("| %s | %s |" % (label, " | ".join(cols)))
    failures = sorted({(a, n, s, c["failure"]) for (a, n, s), c in summary.items() if c["failure"]})
    if failures:
        lines += ["", "Failures (the first reason of each):", ""]
        lines += ["- %s, %d blocks, %s: %s" % f for f in failures]
    return "\n".join(lines) + "\n"


def main():
    source, target = sys.argv[1], sys.argv[2]
    table_path = sys.argv[3] if len(sys.argv) > 3 else None
    with open(source) as f:
        rows = list(csv.DictReader(f))
    sizes = sorted({int(r["blocks"]) for r in rows})
    strategies = [s for s in STRATEGY_STYLE if any(r["strategy"] == s for r in rows)]
    strategies += sorted({r["strategy"] for r in rows} - set(strategies))
    summary = cells(rows)
    plot(summary, sizes, strategies, target)
    text = table(summary, sizes, strategies)
    if table_path:
        with open(table_path, "w") as f:
            f.write(text)
    else:
        sys.stdout.write(text)


if __name__ == "__main__":
    main()
