#!/usr/bin/env bash
# SPDX-License-Identifier: BSD-3-Clause
# Runs every shipped config and OMPL.app's 2-D configs (unchanged, shortened with
# --run-count / --time-limit) and prints the sampled-vs-analytical table of
# benchmarks/README.md. Usage: scripts/benchmark-all.sh [BUILD_DIR] [OUT_DIR]
set -euo pipefail
here="$(cd "$(dirname "$0")/.." && pwd)"
build="${1:-$here/build}"
out="${2:-$here/out/table}"
omplapp="${KINOSTEER_OMPLAPP_DIR:-$here/../shared/data/omplapp}"
export KINOSTEER_PLUGIN_PATH="$build/plugins"
bench="$build/kinosteer_benchmark"
for c in parking_lot open_space narrow_passage_unicycle double_integrator_walls; do
  "$bench" "$here/configs/$c.cfg" --output "$out/$c" --quiet --jobs 2
done
"$bench" "$here/configs/maze_dubins.cfg" --output "$out/maze_dubins" --quiet --jobs 2 \
  --run-count 4 --time-limit 5 --resource-path "$omplapp"
"$bench" "$here/configs/bugtrap_reeds_shepp.cfg" --output "$out/bugtrap_reeds_shepp" --quiet --jobs 2 \
  --run-count 4 --time-limit 5 --resource-path "$omplapp"
for c in Maze_planar BugTrap_planar RandomPolygons_planar Maze_kcar; do
  "$bench" "$omplapp/$c.cfg" --output "$out/omplapp_$c" --quiet --jobs 2 --run-count 4 --time-limit 5
done
"$here/scripts/benchmark-table.py" "$out"/*/summary.json
