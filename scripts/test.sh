#!/usr/bin/env bash
# SPDX-License-Identifier: BSD-3-Clause
# Installs what is missing, builds Kinosteer, and runs the whole test suite (ctest),
# then the same suite built with AddressSanitizer + UndefinedBehaviorSanitizer.
#   bash scripts/test.sh            # both builds
#   KINOSTEER_SKIP_SANITIZE=1 bash scripts/test.sh   # the normal build only
set -euo pipefail
root="$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)"
bash "$root/scripts/install-deps.sh"
jobs="${KINOSTEER_JOBS:-$(nproc)}"

echo "== release build and tests"
cmake -S "$root" -B "$root/build" -DCMAKE_BUILD_TYPE=Release
cmake --build "$root/build" -j "$jobs"
echo "== API reference (Doxygen, warnings are errors)"
cmake --build "$root/build" --target docs
(cd "$root/build" && ctest --output-on-failure -j "$jobs")

if [ "${KINOSTEER_SKIP_SANITIZE:-0}" != "1" ]; then
  echo "== ASan+UBSan build and tests"
  cmake -S "$root" -B "$root/build-sanitize" -DCMAKE_BUILD_TYPE=RelWithDebInfo -DKINOSTEER_SANITIZE=ON \
        -DKINOSTEER_BUILD_BENCHMARKS=OFF
  cmake --build "$root/build-sanitize" -j "$jobs"
  # Leaks inside OMPL itself are suppressed by the test programs that trigger them
  # (__lsan_default_suppressions); Kinosteer's own code has none suppressed.
  (cd "$root/build-sanitize" && ASAN_OPTIONS=detect_leaks=1 UBSAN_OPTIONS=print_stacktrace=1:halt_on_error=1 \
     ctest --output-on-failure -j "$jobs")
fi
