#!/usr/bin/python3
"""Compares the speed of two builds of puma-blocks on one `solve`, run in turns.

This machine's speed drifts by up to 1.5x over minutes, so two builds measured one after the other can differ by
more than any change between them. Here run i of build A is followed at once by run i of build B, and the medians
are taken over the pairs' members. Each build is a folder holding a `puma-blocks` binary and, for a shared build,
its `libpuma_blocks_core.so*` (copied there from `build/`, e.g. before and after a change):

    mkdir -p /tmp/before && cp build/puma-blocks build/libpuma_blocks_core.so* /tmp/before/
    ... change, rebuild ...
    mkdir -p /tmp/after && cp build/puma-blocks build/libpuma_blocks_core.so* /tmp/after/
    benchmarks/compare_solve_speed.py /tmp/before /tmp/after --runs 31 -- scenarios/seed-5-two-stacks.yaml --quiet

Prints, per build, the medians of the whole process's wall time and of the split `solve` prints (inside the
process, planning, timing, re-check), and the shortest whole-process run.
"""

import argparse
import os
import re
import statistics
import subprocess
import sys
import time

SPLIT = re.compile(r"^wall time ([\d.]+) ms: .*planning ([\d.]+), timing ([\d.]+), re-check ([\d.]+)", re.M)


def run_once(build, solve_args):
    env = dict(os.environ, LD_LIBRARY_PATH=build)
    start = time.perf_counter()
    done = subprocess.run([os.path.join(build, "puma-blocks"), "solve"] + solve_args, capture_output=True,
                          text=True, env=env, check=False)
    whole_ms = (time.perf_counter() - start) * 1e3
    if done.returncode != 0:
        sys.exit(f"{build}: solve exited {done.returncode}: {done.stderr.strip()}")
    split = SPLIT.search(done.stdout)
    if split is None:
        sys.exit(f"{build}: no 'wall time' line in solve's output")
    inside, planning, timing, recheck = (float(split.group(k)) for k in (1, 2, 3, 4))
    return whole_ms, inside, planning, timing, recheck


def main():
    parser = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    parser.add_argument("builds", nargs=2, help="folders holding puma-blocks (and its shared library)")
    parser.add_argument("--runs", type=int, default=31, help="runs of each build (default 31)")
    parser.add_argument("solve_args", nargs="+", help="after --: solve's arguments, the scenario first")
    args = parser.parse_args()
    if args.runs < 1:
        parser.error("--runs: expected a positive whole number")
    for build in args.builds:
        if not os.access(os.path.join(build, "puma-blocks"), os.X_OK):
            parser.error(f"{build}: no executable puma-blocks in it")
    results = {build: [] for build in args.builds}
    for _ in range(args.runs):
        for build in args.builds:
            results[build].append(run_once(build, args.solve_args))
    print(f"{args.runs} runs each, in turns: medians in ms")
    print(f"{'build':40} {'whole':>8} {'min':>8} {'inside':>8} {'planning':>9} {'timing':>8} {'re-check':>9}")
    for build, rows in results.items():
        whole, inside, planning, timing, recheck = zip(*rows)
        median = statistics.median
        print(f"{build:40} {median(whole):8.1f} {min(whole):8.1f} {median(inside):8.1f} {median(planning):9.1f} "
              f"{median(timing):8.1f} {median(recheck):9.1f}")


if __name__ == "__main__":
    main()
