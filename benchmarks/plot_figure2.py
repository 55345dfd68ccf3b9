#!/usr/bin/python3
"""Plots figure2_error's CSV: mean remaining distance against iterations for RRT and RRTConnect, with the
quartiles shaded and the seed report's two claims marked; with a third argument, also writes the table of what
the claims are judged by (RESULTS.md shows it).

Usage: plot_figure2.py figure2_error.csv figure2_error.png [table.md]
"""
import csv
import statistics
import sys

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402


def column(rows, name):
    return [float(r[name]) if r[name] != "" else float("nan") for r in rows]


def trial_count(source):
    """Trials per planner, from the per-trial file figure2_error writes beside its CSV."""
    try:
        with open(source[:-len(".csv")] + "_solved.csv") as f:
            planners = [r["planner"] for r in csv.DictReader(f)]
        return max(planners.count(p) for p in set(planners))
    except (OSError, ValueError):
        return None


def solved_after(source):
    """planner -> iterations each trial took to connect (0 = not within the budget), from the per-trial file."""
    out = {}
    with open(source[:-len(".csv")] + "_solved.csv") as f:
        for r in csv.DictReader(f):
            out.setdefault(r["planner"], []).append(int(r["solved_after"]))
    return out


def first_below(k, mean, level):
    for x, m in zip(k, mean):
        if m == m and m < level:
            return "%d" % x
    return "not within %d" % k[-1]


def mean_at(k, mean, x):
    for kk, m in zip(k, mean):
        if kk >= x:
            return "%.2f" % m
    return "-"


def table(rows, source):
    k = [int(x) for x in column(rows, "iterations")]
    trials = solved_after(source)
    names = (("rrt", "RRT"), ("rrtconnect", "RRTConnect"))
    cells = {}
    for planner, _ in names:
        runs = trials.get(planner, [])
        done = sorted(t for t in runs if t > 0)
        mean = column(rows, planner + "_mean")
        q = statistics.quantiles(done, n=4) if len(done) > 1 else [float("nan")] * 3
        cells[planner] = [
            "%d of %d" % (len(done), len(runs)),
            ("{:,} [{:,.0f}, {:,.0f}], {:,} to {:,}".format(int(statistics.median(done)), q[0], q[2], done[0], done[-1])
             if done else "-"),
            " / ".join(mean_at(k, mean, x) for x in (100, 1000, 10000) if x <= k[-1]),
            "%d %%" % round(100.0 * sum(1 for t in done if t <= 100) / len(runs)) if runs else "-",
            first_below(k, mean, 0.45), first_below(k, mean, 0.01)]
    labels = ["trials connected within {:,} iterations".format(k[-1]),
              "iterations to connect (connected trials): median [q1, q3], range",
              "mean error after 100 / 1,000 / 10,000 iterations (rad)", "connected by 100 iterations",
              "first k with mean error below 0.45 (the seed: RRT after ~10,000)",
              "first k with mean error below 0.01 (the seed: BiRRT within 100)"]
    lines = ["| | RRT | RRTConnect |", "|---|---|---|"]
    for i, label in enumerate(labels):
        lines.append("| %s | %s | %s |" % (label, cells["rrt"][i], cells["rrtconnect"][i]))
    return "\n".join(lines) + "\n"


def main():
    source, target = sys.argv[1], sys.argv[2]
    with open(source) as f:
        rows = list(csv.DictReader(f))
    trials = trial_count(source)
    k = column(rows, "iterations")
    fig, (ax, ax_solved) = plt.subplots(2, 1, figsize=(8, 7), sharex=True, gridspec_kw={"height_ratios": [3, 1]})
    for planner, label, colour in (("rrt", "RRT", "tab:blue"), ("rrtconnect", "RRTConnect (BiRRT)", "tab:red")):
        mean = column(rows, planner + "_mean")
        ax.plot(k, mean, color=colour, label=label + ": mean")
        ax.fill_between(k, column(rows, planner + "_q1"), column(rows, planner + "_q3"), color=colour, alpha=0.2,
                        label=label + ": quartiles")
        ax_solved.plot(k, column(rows, planner + "_solved_fraction"), color=colour, label=label)
        estimate = column(rows, planner + "_ompl_estimate_mean")
        if any(e == e for e in estimate):  # RRTConnect's own "approx goal distance"
            ax.plot(k, estimate, color=colour, linestyle="--", linewidth=0.8,
                    label=label + ": OMPL's own gap estimate (mean)")
    ax.axhline(0.45, color="grey", linestyle="--", linewidth=0.8)
    ax.text(1.1, 0.5, "seed: RRT below 0.45 after ~10,000 iterations", color="grey", fontsize=8)
    ax.axhline(0.01, color="grey", linestyle=":", linewidth=0.8)
    ax.text(1.1, 0.012, "seed: BiRRT below 0.01 within 100 iterations", color="grey", fontsize=8)
    ax.set_xscale("log")
    ax.set_yscale("symlog", linthresh=0.01)
    ax.set_ylim(0.0, 1.3 * max(max(column(rows, "rrt_q3")), max(column(rows, "rrtconnect_q3")), 0.5))
    ax.set_ylabel("remaining joint-space distance (rad)")
    ax.set_title("Remaining distance against iterations, %s trials each, across-the-wall query (seed-5-two-stacks)" %
                 (trials if trials else "?"), fontsize=10)
    ax.legend(fontsize=8, loc="lower left")
    ax.grid(True, which="both", alpha=0.3)
    ax_solved.set_xlabel("iterations k")
    ax_solved.set_ylabel("solved fraction")
    ax_solved.set_ylim(-0.02, 1.02)
    ax_solved.grid(True, which="both", alpha=0.3)
    ax_solved.legend(fontsize=8, loc="upper left")
    fig.tight_layout()
    fig.savefig(target, dpi=110)
    if len(sys.argv) > 3:
        with open(sys.argv[3], "w") as f:
            f.write(table(rows, source))


if __name__ == "__main__":
    main()
