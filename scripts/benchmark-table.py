#!/usr/bin/env python3
# SPDX-License-Identifier: BSD-3-Clause
"""Prints the sampled-vs-analytical table of benchmarks/README.md from summary.json files.

usage: scripts/benchmark-table.py out/*/summary.json
"""
import json
import sys


def fmt(v, digits=3):
    return "–" if v is None else f"{v:.{digits}f}"


def main(paths):
    print("| config | planner | mode | success | median time (s) | median length / best | median goal distance |")
    print("|---|---|---|---:|---:|---:|---:|")
    for path in paths:
        with open(path) as f:
            s = json.load(f)
        for p in s["planners"]:
            print(f"| {s['experiment']} | {p['name']} | {p['mode']} | {p['solved']}/{p['runs']} | "
                  f"{fmt(p['median_time'])} | {fmt(p['median_length_relative'])} | {fmt(p['median_goal_distance'], 4)} |")


def overheads(paths):
    print()
    print("| config | harness overhead | tree sizes (getPlannerData), s |")
    print("|---|---:|---:|")
    for path in paths:
        with open(path) as f:
            s = json.load(f)
        o = s.get("harness_overhead")
        d = s.get("planner_data_time")
        print(f"| {s['experiment']} | {'–' if o is None else f'{100 * o:.1f} %'} | {fmt(d, 2)} |")


if __name__ == "__main__":
    if len(sys.argv) < 2:
        sys.exit(__doc__)
    main(sys.argv[1:])
    overheads(sys.argv[1:])
