#!/usr/bin/env python3
# SPDX-License-Identifier: BSD-3-Clause
"""compare_summary.py WHOLE.json MERGED.json: summary.json of a merged shard run has the
structure of the unsharded run's. Compared exactly: the keys of every object at every
level, every string (but "fastest_planner", a planning outcome), the number and order of the
planners and of the twin pairs. Not compared: numbers (null and a number are alike: a
figure without a solved run is null), and the lengths of the per-run lists (outliers,
solved-by-time and convergence samples), which depend on what the seeded, timed runs found."""
import json
import sys

EXACT_LENGTH = {"planners", "twins"}
OUTCOMES = {"fastest_planner"}
errors = []


def walk(a, b, where):
    number = (int, float, type(None))
    if isinstance(a, bool) or isinstance(b, bool):
        if type(a) is not type(b):
            errors.append(f"{where}: {a!r} vs {b!r}")
    elif isinstance(a, number) and isinstance(b, number):
        return
    elif isinstance(a, dict) and isinstance(b, dict):
        if set(a) != set(b):
            errors.append(f"{where}: keys differ: {sorted(set(a) ^ set(b))}")
        for k in sorted(set(a) & set(b)):
            walk(a[k], b[k], f"{where}.{k}")
    elif isinstance(a, list) and isinstance(b, list):
        key = where.rsplit(".", 1)[-1]
        if key in EXACT_LENGTH and len(a) != len(b):
            errors.append(f"{where}: {len(a)} vs {len(b)} entries")
        for i, (x, y) in enumerate(zip(a, b)):
            walk(x, y, f"{where}[{i}]")
    elif isinstance(a, str) and isinstance(b, str):
        if a != b and where.rsplit(".", 1)[-1] not in OUTCOMES:
            errors.append(f"{where}: {a[:60]!r} vs {b[:60]!r}")
    else:
        errors.append(f"{where}: {type(a).__name__} vs {type(b).__name__}")


with open(sys.argv[1]) as fa, open(sys.argv[2]) as fb:
    whole, merged = json.load(fa), json.load(fb)
walk(whole, merged, "summary")
for e in errors[:40]:
    print(f"compare_summary: differs: {e}", file=sys.stderr)
if errors:
    sys.exit(1)
print(f"compare_summary: {sys.argv[2]} has the structure of {sys.argv[1]} "
      f"({len(whole.get('planners', []))} planners)")
