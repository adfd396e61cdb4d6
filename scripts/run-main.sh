#!/usr/bin/env bash
# SPDX-License-Identifier: BSD-3-Clause
# Installs what is missing, builds Kinosteer, and runs the main job: the default benchmark
# config (configs/default.cfg) in both connection modes, writing an OMPL benchmark log,
# report.html and summary.json. Extra arguments go to kinosteer_benchmark.
set -euo pipefail
root="$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)"
bash "$root/scripts/install-deps.sh"
cmake -S "$root" -B "$root/build" -DCMAKE_BUILD_TYPE=Release >/dev/null
cmake --build "$root/build" -j "${KINOSTEER_JOBS:-$(nproc)}" --target kinosteer_benchmark
resources="$root/../shared/data/omplapp"
"$root/build/kinosteer_benchmark" "$root/configs/default.cfg" --output "$root/out/default" \
  --jobs "$(nproc)" --resource-path "$resources" "$@"
