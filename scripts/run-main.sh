#!/usr/bin/env bash
# Installs what is missing, builds Kinosteer, and runs the main job.
set -euo pipefail
root="$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)"
bash "$root/scripts/install-deps.sh"
cmake -S "$root" -B "$root/build" -DCMAKE_BUILD_TYPE=Release >/dev/null
cmake --build "$root/build" -j "${KINOSTEER_JOBS:-$(nproc)}" --target kinosteer_demo
"$root/build/kinosteer_demo" "$@"
