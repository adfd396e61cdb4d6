#!/usr/bin/env bash
# SPDX-License-Identifier: BSD-3-Clause
# The README's cluster recipe, run for real:
#   cluster_test.sh slurm|parallel BIN_DIR COMPARE SCRIPTS_DIR CONFIG WORK
# BIN_DIR holds kinosteer_benchmark and kinosteer_report (put on PATH, as a user has them).
# The benchmark runs unsharded, then as 4 shards into one shared folder — Slurm: an
# `sbatch --array=0-3` job on a one-node cluster (scripts/slurm-local.sh); parallel: GNU
# parallel — and `kinosteer_report --merge` merges the shards. Checked: every shard wrote
# only its own files (its .shardKof4.log and .paths; no report.html or summary.json before
# the merge); the merge refuses 3 of the 4 shards; the merged log holds exactly the planners,
# runs and seeds (in order), properties and world of the unsharded run (cluster_compare_runs
# says what is compared); summary.json has the structure of the unsharded one
# (compare_summary.py says what is compared); and `kinosteer_report` of the merged log rebuilds the merge's report byte for byte.
# Exit 77 (ctest SKIP) only when not root (Slurm) or the tools are not installed.
set -euo pipefail
here="$(cd "$(dirname "${BASH_SOURCE[0]}")" && pwd)"
engine="$1" bin="$2" compare="$3" scripts="$4" config="$5" work="$6"
export PATH="$bin:$PATH"
fail() { echo "cluster_test ($engine): FAIL: $*" >&2; exit 1; }

case "$engine" in
  slurm)
    if [ "$(id -u)" != 0 ]; then echo "cluster_test: SKIP: the one-node Slurm cluster needs root"; exit 77; fi
    for t in munged slurmctld slurmd sbatch sinfo; do
      command -v "$t" > /dev/null || { echo "cluster_test: SKIP: $t not installed (apt-get install slurm-wlm munge)"; exit 77; }
    done ;;
  parallel)
    command -v parallel > /dev/null || { echo "cluster_test: SKIP: GNU parallel not installed (apt-get install parallel)"; exit 77; }
    parallel --version | grep -q "GNU parallel" || { echo "cluster_test: SKIP: 'parallel' is not GNU parallel"; exit 77; } ;;
  *) fail "unknown engine $engine" ;;
esac

# Daemons a crashed earlier run left behind are stopped through their pid files first.
if [ "$engine" = slurm ] && [ -d "$work/slurm" ]; then bash "$scripts/slurm-local.sh" stop "$work/slurm" > /dev/null; fi
rm -rf "$work"
mkdir -p "$work"
cd "$work"
cp "$config" cluster.cfg

# The unsharded run.
kinosteer_benchmark cluster.cfg --output whole --quiet > whole.txt

# The README's recipe: one shared folder per experiment, one output name per shard.
if [ "$engine" = slurm ]; then
  trap 'bash "$scripts/slurm-local.sh" stop "$work/slurm" > /dev/null 2>&1 || true' EXIT
  bash "$scripts/slurm-local.sh" start "$work/slurm"
  export SLURM_CONF="$work/slurm/slurm.conf"
  # A job that never ends (a node that never comes up) is cancelled, failing sbatch --wait.
  (trap 'kill $nap 2> /dev/null; exit 0' TERM; sleep 200 & nap=$!; wait $nap; scancel --quiet --user=root) \
    > /dev/null 2>&1 &
  watchdog=$!
  # --- README: Slurm
  mkdir -p out/cluster
  sbatch --wait --array=0-3 --output=out/cluster/slurm-%A_%a.out \
    --wrap 'kinosteer_benchmark cluster.cfg --output out/cluster --quiet --shard $SLURM_ARRAY_TASK_ID/4'
  # ---
  kill "$watchdog" 2> /dev/null || true
  for f in out/cluster/slurm-*.out; do
    grep -q "^log: .*cluster.shard[0-3]of4.log" "$f" || { cat "$f" >&2; fail "$f: the shard did not write its log"; }
  done
else
  # --- README: GNU parallel
  parallel --halt now,fail=1 kinosteer_benchmark cluster.cfg --output out/cluster --quiet --shard {}/4 ::: 0 1 2 3 \
    > parallel.txt
  # ---
fi

# Every shard wrote only files named for it.
for k in 0 1 2 3; do
  for ext in log paths console; do
    [ -s "out/cluster/cluster.shard${k}of4.$ext" ] || fail "out/cluster/cluster.shard${k}of4.$ext is missing"
  done
done
[ ! -e out/cluster/report.html ] && [ ! -e out/cluster/summary.json ] || fail "a shard wrote report.html or summary.json"
for f in out/cluster/*; do
  case "$(basename "$f")" in
    cluster.shard[0-3]of4.*|slurm-*_[0-3].out) ;;
    *) ls -l out/cluster >&2; fail "$f is named for no shard" ;;
  esac
done

# Three of four shards are refused, naming the missing one, and write nothing.
if kinosteer_report --merge out/cluster/cluster.shard[012]of4.log 2> refused.txt; then fail "merged 3 of 4 shards"; fi
grep -q "shards missing: 3/4" refused.txt || { cat refused.txt >&2; fail "the refusal does not name shard 3/4"; }
[ ! -e out/cluster/cluster.log ] || fail "a refused merge wrote out/cluster/cluster.log"

# --- README: merge
kinosteer_report --merge out/cluster/cluster.shard*of4.log
# ---
for f in cluster.log cluster.paths cluster.console report.html summary.json; do
  [ -s "out/cluster/$f" ] || fail "the merge wrote no out/cluster/$f"
done

# The merged log is the unsharded one apart from what planning and timings change.
"$compare" whole/cluster.log out/cluster/cluster.log

# summary.json: the same structure (compare_summary.py says what is compared).
python3 "$here/compare_summary.py" whole/summary.json out/cluster/summary.json

# The merge's report is what kinosteer_report rebuilds from the merged log.
kinosteer_report out/cluster/cluster.log --output rebuilt > /dev/null
cmp rebuilt/report.html out/cluster/report.html || fail "kinosteer_report of the merged log gives another report.html"
cmp rebuilt/summary.json out/cluster/summary.json || fail "kinosteer_report of the merged log gives another summary.json"
echo "cluster_test ($engine): PASS"
