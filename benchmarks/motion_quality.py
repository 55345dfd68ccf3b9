#!/usr/bin/python3
"""Motion quality of `solve` over the shipped scenes and generated ones: how long the arm takes to execute the
task against the rest-to-rest lower bound, how long its paths are, how close it comes to the scene, and how long
the solve takes.

The lower bound: the arm is at rest at the start, at each grasp, at each release and at the end; between two rest
configurations a and b no trajectory is faster than T(a, b) = max_j T_j(|b_j - a_j|), the slowest joint's own
bang-bang move under the limits of config/puma560_limits.yaml (T_j(d) = 2 sqrt(d / a_j) when d < v_j^2 / a_j, else
d / v_j + v_j / a_j). It is computed here from the written trajectory (rests found from the events), so the same
script measures a binary that does not report it.

The zoned bound (zoned_s, read from solution.json where the binary reports it): every grasp and release is reached
and left along its 5 cm straight tool line, which the rest-to-rest bound leaves out. Each line takes at least the
time its slowest joint needs from rest, and joint 1, which the vertical lines hold still, makes its whole move
between them, rest to rest (zonedRestToRestBound in src/trajectory/rest_to_rest_bound.cpp).

Generated scenes (--generated N, half with the seed's wall and shelf, half without obstacles; seeded by --seed):
1 to 3 columns of 1 to 3 blocks on the blocks' side of the wall (x 0.08..0.40, y 0.56..0.76, columns at least
9 cm apart), every block in a tower at (-0.25, 0.62) in a random order.

Prints a Markdown table, a row a scene, and a summary; --csv FILE also writes the rows.
Usage: motion_quality.py [--binary build/puma-blocks] [--generated 20] [--seed 1] [--runs 3] [-- extra solve args]
"""
import argparse
import csv
import glob
import json
import math
import os
import random
import re
import statistics
import subprocess
import sys
import tempfile
import time

ROOT = os.path.dirname(os.path.dirname(os.path.abspath(__file__)))
H = 0.06


def read_limits():
    values = {}
    for line in open(os.path.join(ROOT, "config/puma560_limits.yaml")).read().replace("\n ", " ").splitlines():
        if line.startswith(("max_velocity", "max_acceleration")):
            key, rest = line.split(":", 1)
            values[key] = [float(x) for x in rest.strip(" []").split(",")]
    return values["max_velocity"], values["max_acceleration"]


V, A = read_limits()


def bang_bang(d, v, a):
    return 2.0 * math.sqrt(d / a) if d < v * v / a else d / v + v / a


def rest_bound(p, q):
    return max(bang_bang(abs(q[j] - p[j]), V[j], A[j]) for j in range(6))


def generated_scene(index, rng, obstacles):
    columns = []
    while len(columns) < rng.randint(1, 3):
        x, y = rng.uniform(0.08, 0.40), rng.uniform(0.56, 0.76)
        if all(math.hypot(x - cx, y - cy) >= 0.09 for cx, cy in columns):
            columns.append((x, y))
    blocks = []
    for c, (x, y) in enumerate(columns):
        for level in range(rng.randint(1, 3)):
            blocks.append(("c%db%d" % (c + 1, level + 1), x, y, (level + 0.5) * H))
    goal = [b[0] for b in blocks]
    rng.shuffle(goal)
    name = "gen-%02d-%s" % (index, "wall-shelf" if obstacles else "free")
    lines = ["name: %s" % name,
             "robot: {urdf: %s, base: [0.0, 0.0, 0.371], start_deg: [0, 90, -90, 0, 0, 0]}" %
             os.path.join(ROOT, "puma560/puma560.urdf"),
             "table: {center: [0.0, 0.7, -0.01], size: [1.0, 0.4, 0.02]}"]
    if obstacles:
        lines += ["obstacles:",
                  "  - {name: wall, box: {center: [0.0, 0.7, 0.6], size: [0.02, 0.4, 1.2]}}",
                  "  - {name: shelf, box: {center: [0.0, 0.7, 0.8], size: [1.0, 0.4, 0.02]}}"]
    lines += ["blocks:", "  radius: 0.03", "  height: 0.06", "  items:"]
    lines += ["    - {name: %s, position: [%.4f, %.4f, %.4f]}" % b for b in blocks]
    lines += ["goal: {tower: [%s], at: [-0.25, 0.62]}" % ", ".join(goal),
              "planning: {planner: rrtconnect, time_limit: 5.0, seed: 1}", ""]
    return name, "\n".join(lines), obstacles


def has_obstacles(path):
    return re.search(r"^obstacles:\s*\n\s+- ", open(path).read(), re.M) is not None


def measure(binary, scene, extra, runs, out_dir):
    walls = []
    for _ in range(runs):
        t0 = time.monotonic()
        proc = subprocess.run([binary, "solve", scene, "--quiet", "--out", out_dir] + extra,
                              capture_output=True, text=True)
        walls.append(time.monotonic() - t0)
        if proc.returncode not in (0, 1):
            raise RuntimeError("%s: exit %d: %s" % (scene, proc.returncode, proc.stderr.strip()))
    j = json.load(open(os.path.join(out_dir, "solution.json")))
    points = j["trajectory"]["points"]
    if not points:  # failed before any motion
        nan = float("nan")
        return {"scene": os.path.basename(scene).replace(".yaml", ""), "solved": False, "moves": len(j["moves"]),
                "duration_s": 0.0, "bound_s": nan, "ratio": nan, "zoned_s": nan, "zoned_ratio": nan, "joint_rad": nan, "tool_m": nan,
                "clearance_mm": nan, "solve_ms": 1e3 * statistics.median(walls),
                "failure": j.get("failure", {}).get("reason", "")}
    times = [p["t"] for p in points]

    def q_at(t):
        k = min(range(len(times)), key=lambda i: abs(times[i] - t))
        return points[k]["q"]

    rests = [points[0]["q"]] + [q_at(e["t"]) for e in j["events"]] + [points[-1]["q"]]
    bound = sum(rest_bound(rests[k - 1], rests[k]) for k in range(1, len(rests)))
    joint = sum(math.dist(points[k - 1]["q"], points[k]["q"]) for k in range(1, len(points)))
    tool = sum(m.get("tool_length_m", float("nan")) for mv in j["moves"] for m in mv["motions"])
    duration = j["trajectory"]["duration_s"]
    zoned = j["trajectory"].get("zone_bound_s", float("nan"))
    return {"scene": os.path.basename(scene).replace(".yaml", ""), "solved": j["status"] == "solved",
            "moves": len(j["moves"]), "duration_s": duration, "bound_s": bound,
            "ratio": duration / bound if bound > 0 else float("nan"), "zoned_s": zoned,
            "zoned_ratio": duration / zoned if zoned > 0 else float("nan"), "joint_rad": joint, "tool_m": tool,
            "clearance_mm": 1e3 * j.get("min_clearance_m", float("nan")),
            "solve_ms": 1e3 * statistics.median(walls), "failure": j.get("failure", {}).get("reason", "")}


def main():
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--binary", default=os.path.join(ROOT, "build/puma-blocks"))
    parser.add_argument("--generated", type=int, default=20)
    parser.add_argument("--seed", type=int, default=1)
    parser.add_argument("--runs", type=int, default=3, help="solves per scene; the median wall time is reported")
    parser.add_argument("--csv")
    parser.add_argument("extra", nargs="*", help="arguments passed to every solve (after --)")
    args = parser.parse_args()

    rng = random.Random(args.seed)
    rows = []
    with tempfile.TemporaryDirectory() as tmp:
        scenes = [(p, has_obstacles(p)) for p in sorted(glob.glob(os.path.join(ROOT, "scenarios/*.yaml")))]
        for i in range(args.generated):
            name, text, obstacles = generated_scene(i + 1, rng, i % 2 == 0)
            path = os.path.join(tmp, name + ".yaml")
            open(path, "w").write(text)
            scenes.append((path, obstacles))
        for path, obstacles in scenes:
            row = measure(args.binary, path, args.extra, args.runs, os.path.join(tmp, "out"))
            row["obstacles"] = obstacles
            rows.append(row)
            print("  %s" % row["scene"], file=sys.stderr)

    columns = ["scene", "obstacles", "solved", "moves", "duration_s", "bound_s", "ratio", "zoned_s", "zoned_ratio",
               "joint_rad", "tool_m", "clearance_mm", "solve_ms"]
    print("| " + " | ".join(columns) + " |")
    print("|" + "---|" * len(columns))
    for r in rows:
        cells = []
        for c in columns:
            v = r[c]
            cells.append(("%.2f" % v if c in ("ratio", "zoned_ratio") else "%.1f" % v) if isinstance(v, float) else
                         ("yes" if v is True else "no" if v is False else str(v)))
        print("| " + " | ".join(cells) + " |")
    for r in rows:
        if r["failure"]:
            print("\n%s failed: %s" % (r["scene"], r["failure"]))
    for label, keep in (("with obstacles", True), ("without obstacles", False)):
        ratios = [r["ratio"] for r in rows if r["obstacles"] == keep and r["solved"]]
        zoned = [r["zoned_ratio"] for r in rows if r["obstacles"] == keep and r["solved"]]
        if ratios:
            print("\n%s: %d solved of %d, ratio median %.2f, max %.2f; to the zoned bound median %.2f, max %.2f" % (
                label, len(ratios), sum(1 for r in rows if r["obstacles"] == keep), statistics.median(ratios),
                max(ratios), statistics.median(zoned), max(zoned)))
    if args.csv:
        with open(args.csv, "w", newline="") as f:
            w = csv.DictWriter(f, fieldnames=columns)
            w.writeheader()
            for r in rows:
                w.writerow({c: r[c] for c in columns})


if __name__ == "__main__":
    main()
