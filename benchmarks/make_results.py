#!/usr/bin/python3
"""Writes benchmarks/RESULTS.md from RESULTS.template.md and what benchmarks/run_all left in benchmarks/results/,
so that every table in it comes from one run at one commit. run_all calls it last.

Placeholders in the template (each on a line of its own, or inline for {{machine:KEY}}):
  {{include FILE}}       the contents of results/FILE (a markdown table a script wrote)
  {{micro FILE}}         a table of the medians (CPU time) in results/FILE, Google Benchmark's console output
  {{machine:KEY}}        a value of results/machine.txt (date, commit, cpu, memory, os, ompl, ...)
A placeholder whose file is missing is an error: RESULTS.md is not written half made.

Usage: make_results.py [--results benchmarks/results] [--template benchmarks/RESULTS.template.md]
                       [--out benchmarks/RESULTS.md]
"""
import argparse
import os
import re
import sys
import tempfile

HERE = os.path.dirname(os.path.abspath(__file__))


def machine_values(path):
    values = {}
    with open(path) as f:
        for line in f:
            key, sep, value = line.partition(":")
            if sep:
                values[key.strip()] = value.strip()
    return values


def micro_table(path):
    """The *_median rows of a Google Benchmark console report, as name | CPU time | counters."""
    rows = ["| benchmark | CPU time (median) | counters |", "|---|---|---|"]
    pattern = re.compile(r"^(\S+)_median\s+([\d.]+) (\w+)\s+([\d.]+) (\w+)\s+\d+\s*(.*)$")
    with open(path) as f:
        for line in f:
            m = pattern.match(line.strip())
            if m:
                name, _, _, cpu, unit, counters = m.groups()
                rows.append("| `%s` | %s %s | %s |" % (name, cpu, unit, counters.strip()))
    if len(rows) == 2:
        raise ValueError("%s: no *_median rows (was it run with --benchmark_repetitions?)" % path)
    return "\n".join(rows)


def render(template, results):
    machine = machine_values(os.path.join(results, "machine.txt"))

    def machine_value(m):
        key = m.group(1)
        if key not in machine:
            raise ValueError("{{machine:%s}}: results/machine.txt has no '%s' line" % (key, key))
        return machine[key]

    out = []
    for line in template.splitlines():
        m = re.fullmatch(r"\{\{(include|micro) ([^}]+)\}\}", line.strip())
        if m:
            path = os.path.join(results, m.group(2).strip())
            if not os.path.exists(path):
                raise ValueError("%s: missing (run benchmarks/run_all)" % path)
            if m.group(1) == "include":
                with open(path) as f:
                    out.append(f.read().rstrip("\n"))
            else:
                out.append(micro_table(path))
            continue
        out.append(re.sub(r"\{\{machine:([a-z ]+)\}\}", machine_value, line))
    return "\n".join(out) + "\n"


def main():
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--results", default=os.path.join(HERE, "results"))
    parser.add_argument("--template", default=os.path.join(HERE, "RESULTS.template.md"))
    parser.add_argument("--out", default=os.path.join(HERE, "RESULTS.md"))
    args = parser.parse_args()
    try:
        with open(args.template) as f:
            text = render(f.read(), args.results)
    except (OSError, ValueError) as e:
        sys.exit("make_results.py: %s" % e)
    # Written whole or not at all.
    fd, tmp = tempfile.mkstemp(dir=os.path.dirname(os.path.abspath(args.out)), prefix=".RESULTS.")
    with os.fdopen(fd, "w") as f:
        f.write(text)
    os.replace(tmp, args.out)
    print("make_results.py: wrote %s" % args.out, file=sys.stderr)


if __name__ == "__main__":
    main()
