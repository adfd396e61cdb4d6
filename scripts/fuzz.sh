#!/usr/bin/env bash
# SPDX-License-Identifier: BSD-3-Clause
# Fuzzes every text parser with libFuzzer: bash scripts/fuzz.sh [SECONDS_PER_TARGET] (default 10).
# Configures build-fuzz with clang (-DKINOSTEER_FUZZ=ON), builds the fuzz targets of
# tests/fuzz, and runs each on a copy of its seed corpus (tests/fuzz/corpus/<target>) for
# SECONDS_PER_TARGET seconds, -max_len=4096, -timeout=5 (a hang is an input that takes
# longer). Exits non-zero on any finding (crash, abort, sanitizer report, leak, timeout) and
# prints the reproducer path; replay one with `build-fuzz/tests/fuzz/TARGET REPRODUCER`.
# Environment: KINOSTEER_FUZZ_BUILD (build dir, default ROOT/build-fuzz), KINOSTEER_FUZZ_OUT
# (where corpora and findings go, default a fresh temporary folder), JOBS (default 2),
# KINOSTEER_FUZZ_TARGETS (a blank-separated subset of the targets).
set -euo pipefail
seconds="${1:-10}"
case "$seconds" in ''|*[!0-9]*) echo "usage: $0 [SECONDS_PER_TARGET]" >&2; exit 2;; esac
root="$(cd "$(dirname "$0")/.." && pwd)"
build="${KINOSTEER_FUZZ_BUILD:-$root/build-fuzz}"
jobs="${JOBS:-2}"
read -r -a targets <<<"${KINOSTEER_FUZZ_TARGETS:-fuzz_config fuzz_log fuzz_sidecar fuzz_console fuzz_record fuzz_matrix fuzz_number fuzz_primitives}"

command -v clang++ >/dev/null || { echo "fuzz.sh: clang++ not found (apt-get install clang libclang-rt-14-dev)" >&2; exit 1; }
if [ ! -f "$build/CMakeCache.txt" ]; then
  CC=clang CXX=clang++ cmake -S "$root" -B "$build" -DCMAKE_BUILD_TYPE=RelWithDebInfo -DKINOSTEER_FUZZ=ON \
    -DKINOSTEER_BUILD_TESTS=OFF -DKINOSTEER_BUILD_BENCHMARKS=OFF >/dev/null
fi
cmake --build "$build" -j"$jobs" --target kinosteer_fuzz_targets >/dev/null

# What fuzzing found before, under the same sanitizers (tests/harness/FuzzRegressions_test.cpp).
if ! "$build/tests/fuzz/kinosteer_fuzz_regressions" --gtest_brief=1 >"$build/fuzz_regressions.log" 2>&1; then
  cat "$build/fuzz_regressions.log" >&2
  echo "fuzz.sh: the fuzz regression tests fail (above)" >&2
  exit 1
fi

out="${KINOSTEER_FUZZ_OUT:-$(mktemp -d "${TMPDIR:-/tmp}/kinosteer-fuzz.XXXXXX")}"
mkdir -p "$out"
failed=0
for t in "${targets[@]}"; do
  corpus="$out/$t/corpus"; findings="$out/$t/findings"
  mkdir -p "$corpus" "$findings"
  cp "$root/tests/fuzz/corpus/$t/"* "$corpus/"
  log="$out/$t/fuzz.log"
  # UBSan findings abort (the targets are built with -fno-sanitize-recover=undefined).
  if ASAN_OPTIONS="detect_leaks=1:abort_on_error=0" \
     "$build/tests/fuzz/$t" -max_total_time="$seconds" -max_len=4096 -timeout=5 \
       -artifact_prefix="$findings/" -print_final_stats=1 "$corpus" >"$log" 2>&1; then
    echo "fuzz.sh: $t: $(grep -m1 -o 'stat::number_of_executed_units: *[0-9]*' "$log" | grep -o '[0-9]*$') inputs in ${seconds} s, no finding"
  else
    failed=1
    echo "fuzz.sh: $t: FINDING (log $log)" >&2
    grep -E 'ERROR: |SUMMARY: |runtime error|Test unit written to' "$log" | head -5 >&2 || true
    for f in "$findings"/*; do [ -e "$f" ] && echo "fuzz.sh: $t: reproducer $f" >&2; done
  fi
done
if [ "$failed" -ne 0 ]; then
  echo "fuzz.sh: findings above; corpora and logs in $out" >&2
  exit 1
fi
[ -n "${KINOSTEER_FUZZ_OUT:-}" ] || rm -rf "$out"
