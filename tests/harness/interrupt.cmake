# SPDX-License-Identifier: BSD-3-Clause
# A signal to a running kinosteer_benchmark (issue 14): every run's process is killed, the
# output folder it created is removed, and it ends as a program the signal stopped (the
# shell sees 128 + the signal), saying so.
#   -DBENCH=exe -DWORK=dir -DSIG=INT|TERM|HUP [-DSWEEP=1: the signal at 26 moments of the start]
file(REMOVE_RECURSE "${WORK}")
file(MAKE_DIRECTORY "${WORK}")
set(number_INT 2)
set(number_HUP 1)
set(number_TERM 15)
set(number "${number_${SIG}}")
if(NOT number)
  message(FATAL_ERROR "SIG=${SIG}: use INT, TERM or HUP")
endif()
math(EXPR expect_rc "128 + ${number}")
# Planning cannot succeed (a wall across the whole volume), so every run takes its full time
# limit; the config's path, unique to this test, names its processes (procs below).
set(config "${WORK}/interrupt_${SIG}_case.cfg")
file(WRITE "${config}" "[problem]
name = walled
system = dubins
turningradius = 1.0
world.primitives = box 0 0 1 20
robot.footprint = box 1.0 0.5 0.3
start.x = -5
start.y = 0
start.theta = 0
goal.x = 5
goal.y = 0
goal.theta = 0
goal_tolerance = 0.1
volume.min.x = -8
volume.min.y = -7
volume.max.x = 8
volume.max.y = 7

[benchmark]
time_limit = 20
run_count = 2
seed = 3

[planner]
rrt =
")
set(out "${WORK}/made/by/the/run")
set(ENV{BENCH} "${BENCH}")
set(ENV{CFG} "${config}")
set(ENV{OUT} "${out}")
set(ENV{WORK} "${WORK}")
set(ENV{SIG} "${SIG}")

# procs: the ids of the processes with the config's path among their arguments (a run's
# process is a fork of the benchmark: it has its command line), read from /proc with bash
# builtins only, so that no helper process is counted and procps is not needed. The paths
# travel in the environment, not in bash's arguments, so that bash itself is not counted.
set(procs_fn [=[
procs() {
  local f arg
  for f in /proc/[0-9]*/cmdline; do
    while IFS= read -r -d '' arg; do
      if [ "$arg" = "$CFG" ]; then f=${f#/proc/}; echo "${f%/cmdline}"; break; fi
    done < "$f" 2> /dev/null
  done
}
count() { local n=0 p; for p in $(procs); do n=$((n + 1)); done; echo $n; }
# execd PID: whether process PID runs the benchmark on the config (it has exec'd).
execd() {
  local arg
  while IFS= read -r -d '' arg; do [ "$arg" = "$CFG" ] && return 0; done < "/proc/$1/cmdline" 2> /dev/null
  return 1
}
]=])

if(SWEEP)
  # The signal at every moment of the first 0.2 s (every 8 ms): before the output folder is
  # made, while plugins load and the problem is built, as the runs start. Wherever it lands,
  # the status is 128 + the signal and neither a folder nor a process is left.
  set(script [=[
  for i in $(seq 0 25); do
    d=$(printf '0.%03d' $((i * 8)))
    # The moments count from the benchmark's exec: a signal between bash's fork and exec is
    # bash's, not the benchmark's (on a loaded machine that window is milliseconds wide).
    (set -m; "$BENCH" "$CFG" --quiet --jobs 2 --output "$OUT" 2> "$WORK/stderr.txt" & pid=$!
     for ((k = 0; k < 1000000; ++k)); do execd "$pid" && break; done
     sleep "$d"; kill -s "$SIG" "$pid"; wait "$pid"; echo "rc=$?" > "$WORK/rc.txt") 2> /dev/null
    rc=$(cat "$WORK/rc.txt")
    echo "after $d s: $rc, $(head -n 1 "$WORK/stderr.txt")"
    [ "$rc" = "rc=$EXPECT_RC" ] || echo "FAIL: $rc after $d s"
    [ -e "$WORK/made" ] && { echo "FAIL: $(find "$WORK/made") left after $d s"; rm -rf "$WORK/made"; }
    left=$(procs); [ -n "$left" ] && { echo "FAIL: processes $left left after $d s"; kill -KILL $left; }
  done
  echo done
  ]=])
  set(ENV{EXPECT_RC} "${expect_rc}")
  execute_process(COMMAND bash -c "${procs_fn}${script}" RESULT_VARIABLE shell_rc OUTPUT_VARIABLE shell_out
                  ERROR_VARIABLE shell_err TIMEOUT 150)
  message(STATUS "${shell_out}${shell_err}")
  if(shell_out MATCHES "FAIL" OR NOT shell_out MATCHES "\ndone\n$")
    message(FATAL_ERROR "SIG${SIG} at some moment left something behind or ended otherwise:\n${shell_out}${shell_err}")
  endif()
  return()
endif()

# set -m: the benchmark runs as a job of its own, so that SIGINT is not ignored as it is for
# a background command without job control. The signal goes half a second after two
# children run (procs finds the benchmark and two more).
set(script [=[
set -m
"$BENCH" "$CFG" --quiet --jobs 2 --output "$OUT" 2> "$WORK/stderr.txt" &
pid=$!
for i in $(seq 1 100); do
  [ "$(count)" -ge 3 ] && break
  sleep 0.1
done
echo "processes before: $(count)"
sleep 0.5
kill -s "$SIG" "$pid"
wait "$pid"
echo "rc=$?"
]=])
string(TIMESTAMP t0 "%s")
execute_process(COMMAND bash -c "${procs_fn}${script}"
                RESULT_VARIABLE shell_rc OUTPUT_VARIABLE shell_out ERROR_VARIABLE shell_err TIMEOUT 150)
string(TIMESTAMP t1 "%s")
file(READ "${WORK}/stderr.txt" err)
message(STATUS "${shell_out}${shell_err}stderr: ${err}")
if(NOT shell_out MATCHES "processes before: ([0-9]+)" OR CMAKE_MATCH_1 LESS 3)
  message(FATAL_ERROR "two children of kinosteer_benchmark were not seen running: ${shell_out}")
endif()
if(NOT shell_out MATCHES "rc=${expect_rc}\n")
  message(FATAL_ERROR "SIG${SIG}: expected exit status ${expect_rc}, got: ${shell_out}\nstderr: ${err}")
endif()
if(NOT err MATCHES "kinosteer_benchmark: interrupted by SIG${SIG}: ")
  message(FATAL_ERROR "no 'interrupted by SIG${SIG}' message: ${err}")
endif()
math(EXPR took "${t1} - ${t0}")
if(took GREATER 15)
  message(FATAL_ERROR "the interrupted benchmark took ${took} s")
endif()
execute_process(COMMAND bash -c "${procs_fn}procs" OUTPUT_VARIABLE left)
if(NOT left STREQUAL "")
  execute_process(COMMAND bash -c "${procs_fn}kill -KILL $(procs)")
  message(FATAL_ERROR "processes left behind after SIG${SIG}: ${left}")
endif()
if(EXISTS "${WORK}/made")
  file(GLOB_RECURSE files LIST_DIRECTORIES true "${WORK}/made/*")
  message(FATAL_ERROR "the output folder the run created is still there: ${files}")
endif()
