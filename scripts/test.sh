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
#   KINOSTEER_CACHE_DIR=DIR                            # where OMPL 2.0.2's build is kept
#                                                      # (default ~/.cache/kinosteer)
# Every pass runs even when an earlier one fails; the summary names each, and the exit
# status is 1 when any failed.
set -euo pipefail
root="$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)"
bash "$root/scripts/install-deps.sh"
jobs="${KINOSTEER_JOBS:-$(nproc)}"
start=$SECONDS
summary=()
failed=0
phase() { # NAME: prints the phase and the time so far
  echo "== $1 (at $((SECONDS - start)) s)"
}
# run_pass NAME FUNCTION: runs one pass in a subshell with errexit; a failing pass is
# recorded and the next pass still runs, so one run reports on every pass.
run_pass() {
  local name="$1" fn="$2" t0=$SECONDS rc=0
  # Not "( … ) || rc=$?": errexit is ignored inside a command whose status is tested.
  set +e
  ( set -euo pipefail; "$fn" )
  rc=$?
  set -e
  if [ "$rc" -eq 0 ]; then
    summary+=("passed: $name ($((SECONDS - t0)) s)")
  else
    summary+=("FAILED: $name (exit $rc, $((SECONDS - t0)) s)")
    failed=1
  fi
}

pass_release() {
  phase "release build and tests, OMPL $(dpkg-query -W -f='${Version}' libompl-dev 2>/dev/null || echo '?')"
  cmake -S "$root" -B "$root/build" -DCMAKE_BUILD_TYPE=Release
  cmake --build "$root/build" -j "$jobs"
  phase "API reference (Doxygen, warnings are errors)"
  cmake --build "$root/build" --target docs
  (cd "$root/build" && ctest --output-on-failure -j "$jobs")
}

pass_fuzz() {
  phase "fuzzing the parsers (libFuzzer, clang; 8 s per target; scripts/fuzz.sh)"
  bash "$root/scripts/fuzz.sh" 8
}

pass_ompl2() {
  phase "OMPL 2.0.2: build it (or reuse the cached build), then the Release build and tests against it"
  tarball="${KINOSTEER_OMPL2_SOURCE:-$root/../shared/third_party/ompl-2.0.2/ompl-2.0.2-core-src.tar.gz}"
  if [ ! -f "$tarball" ]; then
    echo "test.sh: OMPL 2.0.2 source not found: $tarball (set KINOSTEER_OMPL2_SOURCE, or KINOSTEER_SKIP_OMPL2=1)" >&2
    return 1
  fi
  # OMPL's core only (no demos, tests or bindings), installed into a cache folder outside the
  # checkout, keyed by the tarball, the compiler and CMake: a clean clone reuses it.
  key="$( (sha256sum "$tarball" | cut -d' ' -f1; c++ --version | head -1; cmake --version | head -1) | sha256sum | cut -c1-16)"
  cache="${KINOSTEER_CACHE_DIR:-${XDG_CACHE_HOME:-$HOME/.cache}/kinosteer}"
  ompl2="$cache/ompl-2.0.2-$key"
  if [ ! -f "$ompl2/prefix/.complete" ]; then
    rm -rf "$ompl2" "$ompl2.tmp"
    mkdir -p "$ompl2.tmp/src"
    tar -xzf "$tarball" -C "$ompl2.tmp/src"
    cmake -S "$ompl2.tmp/src" -B "$ompl2.tmp/build" -DCMAKE_BUILD_TYPE=Release -DOMPL_BUILD_VAMP=OFF \
          -DOMPL_BUILD_PYTHON_BINDINGS=OFF -DCMAKE_INSTALL_PREFIX="$ompl2/prefix" > "$ompl2.tmp/configure.log"
    cmake --build "$ompl2.tmp/build" -j "$jobs" > "$ompl2.tmp/build.log" || { tail -50 "$ompl2.tmp/build.log"; return 1; }
    cmake --install "$ompl2.tmp/build" > "$ompl2.tmp/install.log"
    touch "$ompl2/prefix/.complete"
    rm -rf "$ompl2.tmp"
  else
    echo "test.sh: reusing OMPL 2.0.2 from $ompl2/prefix"
  fi
  # Benchmarks are left out (they measure against Debian's OMPL); everything ctest runs is built.
  cmake -S "$root" -B "$root/build-ompl2" -DCMAKE_BUILD_TYPE=Release -DCMAKE_PREFIX_PATH="$ompl2/prefix" \
        -Dompl_DIR="$ompl2/prefix/share/ompl/cmake" -DKINOSTEER_BUILD_BENCHMARKS=OFF
  grep -q '^KINOSTEER_OMPL_VERSION_FOUND:INTERNAL=2\.' "$root/build-ompl2/CMakeCache.txt" || {
    echo "test.sh: build-ompl2 did not configure against OMPL 2 (see KINOSTEER_OMPL_VERSION_FOUND in its CMakeCache.txt)" >&2
    return 1
  }
  cmake --build "$root/build-ompl2" -j "$jobs"
  (cd "$root/build-ompl2" && ctest --output-on-failure -j "$jobs")
}

pass_sanitize() {
  phase "ASan+UBSan build and tests (OMPL 1.5.2)"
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
}

run_pass "OMPL 1.5.2 (Debian), Release: build, docs, ctest" pass_release
[ "${KINOSTEER_SKIP_FUZZ:-0}" = "1" ] || run_pass "fuzzing (no finding)" pass_fuzz
[ "${KINOSTEER_SKIP_OMPL2:-0}" = "1" ] || run_pass "OMPL 2.0.2 (built from source), Release: ctest" pass_ompl2
[ "${KINOSTEER_SKIP_SANITIZE:-0}" = "1" ] || run_pass "OMPL 1.5.2 (Debian), ASan+UBSan: ctest" pass_sanitize

if [ "$failed" -eq 0 ]; then
  echo "== test.sh: all passed in $((SECONDS - start)) s"
else
  echo "== test.sh: FAILED after $((SECONDS - start)) s"
fi
for line in "${summary[@]}"; do echo "   $line"; done
exit "$failed"
