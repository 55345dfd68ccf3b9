#!/usr/bin/python3
"""Plots figure4_task_time's CSV like the seed's Figure 4 (whole-task time against blocks, per arrangement), with
the seed's bars for 3 to 5 blocks (docs/seed-report.md) beside ours and our move counts above our bars.
Also prints the table (markdown) that RESULTS.md shows.

Usage: plot_figure4.py figure4_task_time.csv figure4_task_time.png [table.md]
"""
import csv
import statistics
import sys

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402

ARRANGEMENTS = [("separate", "all separate", "tab:green"), ("one-stack", "one stack", "tab:blue"),
                ("two-stacks", "two stacks", "tab:orange")]
# The seed's Figure 4 (seconds, 2.2 GHz i5, read off its bars; docs/seed-report.md).
SEED = {"separate": {3: 7.4, 4: 7.8, 5: 9.7}, "one-stack": {3: 8.1, 4: 11.0, 5: 16.0},
        "two-stacks": {3: 8.6, 4: 12.4, 5: 20.5}}


def main():
    source, target = sys.argv[1], sys.argv[2]
    table_path = sys.argv[3] if len(sys.argv) > 3 else None
    with open(source) as f:
        rows = list(csv.DictReader(f))
    sizes = sorted({int(r["blocks"]) for r in rows})
    cell = {}
    for a, _, _ in ARRANGEMENTS:
        for n in sizes:
            runs = [r for r in rows if r["arrangement"] == a and int(r["blocks"]) == n]
            if not runs:
                continue
            solved = [r for r in runs if r["solved"] == "1"]
            times = [float(r["total_s"]) for r in solved]
            cell[(a, n)] = {
                "runs": len(runs), "solved": len(solved), "variant": runs[0]["variant"],
                "mean": statistics.mean(times) if times else float("nan"),
                "sd": statistics.stdev(times) if len(times) > 1 else 0.0,
                "median": statistics.median(times) if times else float("nan"),
                "moves": statistics.median([int(r["moves"]) for r in solved]) if solved else float("nan"),
                "fewest": runs[0]["fewest_moves"],
                "planning": statistics.mean([float(r["planning_s"]) for r in solved]) if solved else float("nan"),
            }

    fig, (ax, ax_seed) = plt.subplots(1, 2, figsize=(13, 5), gridspec_kw={"width_ratios": [8, 3]})
    width = 0.27
    for i, (a, label, colour) in enumerate(ARRANGEMENTS):
        xs = [n + (i - 1) * width for n in sizes if (a, n) in cell]
        ms = [cell[(a, n)]["mean"] for n in sizes if (a, n) in cell]
        sds = [cell[(a, n)]["sd"] for n in sizes if (a, n) in cell]
        hatches = {"seed scene": "", "no shelf": "//", "no shelf, base 0.1 m higher": "xx"}
        hatches = [hatches.get(cell[(a, n)]["variant"], "..") for n in sizes if (a, n) in cell]
        bars = ax.bar(xs, ms, width, yerr=sds, color=colour, label=label, capsize=2)
        for bar, hatch, n in zip(bars, hatches, [n for n in sizes if (a, n) in cell]):
            bar.set_hatch(hatch)
            if cell[(a, n)]["moves"] != cell[(a, n)]["moves"]:  # nothing solved: no move count to show
                continue
            ax.text(bar.get_x() + bar.get_width() / 2, 0.02, "%g" % cell[(a, n)]["moves"], ha="center",
                    va="bottom", fontsize=7, color="white", fontweight="bold")
        seed_n = sorted(SEED[a])
        ax_seed.bar([n + (i - 1) * width for n in seed_n], [SEED[a][n] for n in seed_n], width, color=colour,
                    label=label)
    ax.set_xlabel("blocks")
    ax.set_ylabel("whole-task solve time (s), mean of 10 seeds")
    ax.set_title("Ours: puma-blocks solve, RRTConnect (white: moves; xx: no shelf, base 0.1 m higher)",
                 fontsize=10)
    ax.set_xticks(sizes)
    ax.legend()
    ax.grid(True, axis="y", alpha=0.3)
    ax_seed.set_xlabel("blocks")
    ax_seed.set_ylabel("seconds")
    ax_seed.set_title("The seed's Figure 4 (2.2 GHz i5)")
    ax_seed.set_xticks([3, 4, 5])
    ax_seed.grid(True, axis="y", alpha=0.3)
    fig.tight_layout()
    fig.savefig(target, dpi=110)

    lines = ["| arrangement | blocks | scene | solved | moves (fewest) | time s: mean (sd) | median | planning s | seed's s |",
             "|---|---|---|---|---|---|---|---|---|"]
    for a, label, _ in ARRANGEMENTS:
        for n in sizes:
            if (a, n) not in cell:
                continue
            c = cell[(a, n)]
            seed = SEED[a].get(n)
            lines.append("| %s | %d | %s | %d/%d | %g (%s) | %.2f (%.2f) | %.2f | %.2f | %s |" % (
                label, n, c["variant"], c["solved"], c["runs"], c["moves"], c["fewest"], c["mean"],
                c["sd"], c["median"], c["planning"], "~%.1f" % seed if seed else ""))
    text = "\n".join(lines) + "\n"
    if table_path:
        with open(table_path, "w") as f:
            f.write(text)
    else:
        sys.stdout.write(text)


if __name__ == "__main__":
    main()
