#!/usr/bin/env bash
# SPDX-License-Identifier: BSD-3-Clause
# Installs what is missing, builds Kinosteer, and runs the whole test suite (ctest) against
# Debian's OMPL 1.5.2; fuzzes each parser briefly; builds OMPL 2.0.2 from
# ../shared/third_party and runs the Release suite against it; then the 1.5.2 suite built
# with AddressSanitizer + UndefinedBehaviorSanitizer.
#   bash scripts/test.sh                               # all of it
#   KINOSTEER_SKIP_OMPL2=1 bash scripts/test.sh        # without the OMPL 2.0.2 pass
#   KINOSTEER_SKIP_SANITIZE=1 bash scripts/test.sh     # without the sanitizer pass
#   KINOSTEER_SKIP_FUZZ=1 bash scripts/test.sh         # without the short fuzzing run
#   KINOSTEER_OMPL2_SOURCE=TARBALL                     # another OMPL 2.x core source tarball
set -euo pipefail
root="$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)"
bash "$root/scripts/install-deps.sh"
jobs="${KINOSTEER_JOBS:-$(nproc)}"
start=$SECONDS
summary=()
phase() { # NAME: prints the phase and the time so far
  echo "== $1 (at $((SECONDS - start)) s)"
}
record() { # TEXT: one line of the final summary
  summary+=("$1 ($((SECONDS - phase_start)) s)")
}

phase "release build and tests, OMPL $(dpkg-query -W -f='${Version}' libompl-dev 2>/dev/null || echo '?')"
phase_start=$SECONDS
cmake -S "$root" -B "$root/build" -DCMAKE_BUILD_TYPE=Release
cmake --build "$root/build" -j "$jobs"
phase "API reference (Doxygen, warnings are errors)"
cmake --build "$root/build" --target docs
(cd "$root/build" && ctest --output-on-failure -j "$jobs")
record "OMPL 1.5.2 (Debian), Release: ctest passed"

if [ "${KINOSTEER_SKIP_FUZZ:-0}" != "1" ]; then
  phase "fuzzing the parsers (libFuzzer, clang; 8 s per target; scripts/fuzz.sh)"
  phase_start=$SECONDS
  bash "$root/scripts/fuzz.sh" 8
  record "fuzzing: no finding"
fi

if [ "${KINOSTEER_SKIP_OMPL2:-0}" != "1" ]; then
  phase "OMPL 2.0.2: build it, then the Release build and tests against it"
  phase_start=$SECONDS
  # OMPL's core only (no demos, tests or bindings), into a folder of the build tree; reused
  # when the tarball is unchanged.
  tarball="${KINOSTEER_OMPL2_SOURCE:-$root/../shared/third_party/ompl-2.0.2/ompl-2.0.2-core-src.tar.gz}"
  if [ ! -f "$tarball" ]; then
    echo "test.sh: OMPL 2.0.2 source not found: $tarball (set KINOSTEER_OMPL2_SOURCE, or KINOSTEER_SKIP_OMPL2=1)" >&2
    exit 1
  fi
  ompl2="$root/build-ompl2/ompl"
  stamp="$ompl2/prefix/.source-sha256"
  sum="$(sha256sum "$tarball" | cut -d' ' -f1)"
  if [ ! -f "$stamp" ] || [ "$(cat "$stamp")" != "$sum" ]; then
    rm -rf "$ompl2"
    mkdir -p "$ompl2/src"
    tar -xzf "$tarball" -C "$ompl2/src"
    cmake -S "$ompl2/src" -B "$ompl2/build" -DCMAKE_BUILD_TYPE=Release -DOMPL_BUILD_VAMP=OFF \
          -DOMPL_BUILD_PYTHON_BINDINGS=OFF -DCMAKE_INSTALL_PREFIX="$ompl2/prefix" > "$ompl2/configure.log"
    cmake --build "$ompl2/build" -j "$jobs" > "$ompl2/build.log" || { tail -50 "$ompl2/build.log"; exit 1; }
    cmake --install "$ompl2/build" > "$ompl2/install.log"
    echo "$sum" > "$stamp"
  fi
  # Benchmarks are left out (they measure against Debian's OMPL); everything ctest runs is built.
  cmake -S "$root" -B "$root/build-ompl2" -DCMAKE_BUILD_TYPE=Release -DCMAKE_PREFIX_PATH="$ompl2/prefix" \
        -Dompl_DIR="$ompl2/prefix/share/ompl/cmake" -DKINOSTEER_BUILD_BENCHMARKS=OFF
  grep -q '^KINOSTEER_OMPL_VERSION_FOUND:INTERNAL=2\.' "$root/build-ompl2/CMakeCache.txt" || {
    echo "test.sh: build-ompl2 did not configure against OMPL 2 (see KINOSTEER_OMPL_VERSION_FOUND in its CMakeCache.txt)" >&2
    exit 1
  }
  cmake --build "$root/build-ompl2" -j "$jobs"
  (cd "$root/build-ompl2" && ctest --output-on-failure -j "$jobs")
  record "OMPL 2.0.2 (built from source), Release: ctest passed"
fi

if [ "${KINOSTEER_SKIP_SANITIZE:-0}" != "1" ]; then
  phase "ASan+UBSan build and tests (OMPL 1.5.2)"
  phase_start=$SECONDS
  # -g1: line tables and function names, all a sanitizer report needs, at a fraction of -g's
  # compile and link time.
  cmake -S "$root" -B "$root/build-sanitize" -DCMAKE_BUILD_TYPE=RelWithDebInfo -DKINOSTEER_SANITIZE=ON \
        -DCMAKE_CXX_FLAGS_RELWITHDEBINFO="-O2 -g1 -DNDEBUG" -DKINOSTEER_BUILD_BENCHMARKS=OFF
  cmake --build "$root/build-sanitize" -j "$jobs"
  # Leaks inside OMPL itself are suppressed by the test programs that trigger them
  # (__lsan_default_suppressions); Kinosteer's own code has none suppressed.
  # The cluster tests (label cluster) check scheduler integration, not memory: not repeated here.
  (cd "$root/build-sanitize" && ASAN_OPTIONS=detect_leaks=1 UBSAN_OPTIONS=print_stacktrace=1:halt_on_error=1 \
     ctest --output-on-failure -j "$jobs" -LE cluster)
  record "OMPL 1.5.2 (Debian), ASan+UBSan: ctest passed"
fi

echo "== test.sh: all passed in $((SECONDS - start)) s"
for line in "${summary[@]}"; do echo "   $line"; done
