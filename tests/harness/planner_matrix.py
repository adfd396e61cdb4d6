#!/usr/bin/env python3
# SPDX-License-Identifier: BSD-3-Clause
"""The planner matrix: every planner name kinosteer_benchmark offers (--list-planners) on one
system, in short runs of an easy problem. Every variant of every planner either runs and solves,
or is refused with a reason; no run crashes, except the runs of planners whose crash the
harness documents as an OMPL 1.5.2 defect (each such crash must be a SIGABRT).

  planner_matrix.py BENCH SYSTEM WORKDIR
"""
import json
import os
import re
import sqlite3
import subprocess
import sys

bench, system, work = sys.argv[1:4]
THRESHOLD_CAR, THRESHOLD_UNICYCLE, THRESHOLD_DI = [float(x) for x in os.environ.get("KINOSTEER_MATRIX_THRESHOLDS", "1.5 3 1").split()]
os.makedirs(work, exist_ok=True)

# System keys and an easy problem for each: 2 m straight ahead through open space, a small box
# off the path so that the collision checks do something.
# The goal threshold is in the units of each system's distance (metres of path for the cars,
# seconds for the unicycle, the LQR cost for the double integrator).
extra, threshold = {
    "se2": ("", 0.5),
    "dubins": ("turningradius = 1\n", THRESHOLD_CAR),
    "dubins_symmetric": ("turningradius = 1\nsymmetric = 1\n", THRESHOLD_CAR),
    "reeds_shepp": ("turningradius = 1\n", THRESHOLD_CAR),
    "unicycle_sinusoid": ("v_max = 1\nomega_max = 1\n", THRESHOLD_UNICYCLE),
    "lqr_double_integrator": ("a_max = 1\nv_max = 1.5\n", THRESHOLD_DI),
}[system]
listing = subprocess.run([bench, "--list-planners"], check=True, capture_output=True, text=True).stdout
names, variants = [], {}
for line in listing.strip().splitlines():
    fields = line.split("\t")
    name = fields[0].split(" ")[0]
    names.append(name)
    variants[name] = [re.sub(r" \(needs .*\)$", "", f) for f in fields[1:]]
assert len(names) == 37, "expected 37 planner names, got %d:\n%s" % (len(names), listing)


def write_config(path, planners, time_limit):
    plugin = "dubins" if system == "dubins_symmetric" else system  # the dubins system's symmetric mode
    with open(path, "w") as f:
        f.write("[problem]\nname = matrix_%s\nsystem = %s\n%s" % (system, plugin, extra))
        f.write("world.primitives = box 0 4 1 1\nrobot.footprint = box 0.6 0.4 0.2\n")
        f.write("start.x = -1\nstart.y = 0\nstart.theta = 0\ngoal.x = 1\ngoal.y = 0\ngoal.theta = 0\n")
        f.write("threshold = %g\nvolume.min.x = -6\nvolume.min.y = -6\nvolume.max.x = 6\nvolume.max.y = 6\n" % threshold)
        f.write("[benchmark]\ntime_limit = %g\nrun_count = 1\nseed = 7\nsimplify = 1\n[planner]\n" % time_limit)
        for n in planners:
            f.write("%s =\n" % n)
        # FMT* and BFMT* plan on a fixed batch: a smaller one fits the short runs (a parameter
        # line of a planner not listed would create an instance of it, OMPL.app's rule).
        for n in ("fmt", "bfmt"):
            if n in planners:
                f.write("%s.num_samples = 300\n" % n)


def run_matrix(tag, planners, time_limit):
    """Runs the planners once; returns (label → (solved, crashed), stderr, summary)."""
    cfg = os.path.join(work, "matrix_%s%s.cfg" % (system, tag))
    write_config(cfg, planners, time_limit)
    out = os.path.join(work, "out_%s%s" % (system, tag))
    run = subprocess.run([bench, cfg, "--output", out, "--quiet", "--jobs", "2"], capture_output=True, text=True)
    if run.returncode != 0:
        sys.exit("kinosteer_benchmark failed (%d):\n%s\n%s" % (run.returncode, run.stdout, run.stderr))
    log = os.path.join(out, "matrix_%s.log" % system)
    db = os.path.join(work, "matrix_%s%s.db" % (system, tag))
    if os.path.exists(db):
        os.remove(db)
    subprocess.run(["/usr/bin/ompl_benchmark_statistics", log, "-d", db], check=True, capture_output=True)
    con = sqlite3.connect(db)
    rows = con.execute("select p.name, r.solved, r.crashed from runs r join plannerConfigs p on r.plannerid = p.id").fetchall()
    return ({name: (solved, crashed) for name, solved, crashed in rows}, run.stderr,
            json.load(open(os.path.join(out, "summary.json"))))


# Short runs of everything; a variant that did not solve in them gets one long run of its own
# (random controls find the goal in a random time, and sanitizer builds run several times slower).
SHORT, LONG = 2.0, 30.0
ran, stderr, summary = run_matrix("", names, SHORT)
unsolved = [label for label, (solved, crashed) in ran.items() if not solved and not crashed]
if unsolved:
    again = sorted({n for n in names for label in variants[n] if label in unsolved})
    long_ran, long_err, _ = run_matrix("_long", again, LONG)
    stderr += long_err
    for label in unsolved:
        if label in long_ran:
            ran[label] = long_ran[label]
defects = [w for w in summary["warnings"] if "known defect" in w]

failures = []
for n in names:
    for label in variants[n]:
        if label in ran:
            solved, crashed = ran[label]
            if crashed:
                documented = any(label in w for w in defects)
                aborted = re.search(re.escape(label) + r" run 0 died of signal Aborted", stderr)
                if not (documented and aborted):
                    failures.append("%s crashed:\n%s" % (label, stderr))
            elif not solved:
                failures.append("%s did not solve the easy problem in %g s nor in %g s" % (label, SHORT, LONG))
        elif re.search(r"refused " + re.escape(label) + r": \S.*", stderr):
            pass
        elif label.startswith("control_") and re.search(r"skipped the control planners .*" + re.escape(label), stderr):
            pass
        else:
            failures.append("%s neither ran nor was refused with a reason" % label)
if failures:
    sys.exit("planner matrix on %s:\n  " % system + "\n  ".join(failures))
print("planner matrix on %s: %d variants ran and solved, the others refused with a reason" % (system, len(ran)))
