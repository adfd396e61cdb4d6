# SPDX-License-Identifier: BSD-3-Clause
# [benchmark] mem_limit is a limit on resident memory, applied as OMPL's Benchmark applies it:
# solve() stops once the run's resident memory is mem_limit MB above its start, and the run is
# recorded with the planner's own status (not a crash), named in a warning.
#  A: the goal of tiny.cfg walled in, RRT (geometric, and control steered) grows its tree: each
#     of the 4 runs is stopped at mem_limit = 8 long before its 30 s, "memory exceeded" 1,
#     status TIMEOUT or APPROXIMATE SOLUTION.
#  B: mem_limit = 40 with the default planners: the process's address space is far larger than
#     40 MB (libraries, thread stacks, malloc arenas: an RLIMIT_AS of 40 MB failed every run),
#     its resident memory grows by little: no run is stopped or crashed.
# Both logs load in ompl_benchmark_statistics with the per-run memory, CPU time and OMPL
# message counts; each has its console sidecar.
file(REMOVE_RECURSE "${WORK}")
file(MAKE_DIRECTORY "${WORK}")
file(READ "${BASE}" base)

function(sql db query expected what)
  execute_process(COMMAND sqlite3 "${db}" "${query}" OUTPUT_VARIABLE got RESULT_VARIABLE rc ERROR_VARIABLE e)
  string(STRIP "${got}" got)
  if(NOT rc EQUAL 0 OR NOT got STREQUAL "${expected}")
    message(FATAL_ERROR "${what}: ${query}\ngot '${got}' (${e}), expected '${expected}'")
  endif()
endfunction()

function(run_case name text)
  file(WRITE "${WORK}/${name}.cfg" "${text}")
  execute_process(COMMAND "${BENCH}" "${WORK}/${name}.cfg" --output "${WORK}/${name}" --quiet
    RESULT_VARIABLE rc OUTPUT_VARIABLE out ERROR_VARIABLE err)
  if(NOT rc EQUAL 0)
    message(FATAL_ERROR "${name}: exit ${rc}, expected 0\n${out}\n${err}")
  endif()
  set(err "${err}" PARENT_SCOPE)
  execute_process(COMMAND /usr/bin/ompl_benchmark_statistics "${WORK}/${name}/tiny.log" -d "${WORK}/${name}.db"
    RESULT_VARIABLE rc OUTPUT_VARIABLE o ERROR_VARIABLE e)
  if(NOT rc EQUAL 0)
    message(FATAL_ERROR "${name}: ompl_benchmark_statistics failed:\n${o}\n${e}")
  endif()
  file(READ "${WORK}/${name}/tiny.console" console)
  if(NOT console MATCHES "^# kinosteer console 1: planner\trun\tlevel\tmessage\n")
    message(FATAL_ERROR "${name}: console sidecar without its header:\n${console}")
  endif()
  if(NOT console MATCHES "\n[^\t\n]+\t[0-9]+\tinfo\t[^\n]*Created [0-9]+ states")
    message(FATAL_ERROR "${name}: console sidecar without the planners' messages:\n${console}")
  endif()
  sql("${WORK}/${name}.db"
    "select count(*) from runs where memory is null or memory <= 0 or peak_memory < memory - 1 or cpu_time is null or cpu_time < 0 or ompl_warnings is null or ompl_errors is null"
    "0" "${name}: memory, peak memory, CPU time and message counts of every run")
endfunction()

# A: walled-in goal, analytical RRT only, 30 s, mem_limit = 8.
set(text "${base}")
string(REPLACE "world.primitives = box 0 -3 1 6; box 0 5 1 2"
  "world.primitives = box 0 -3 1 6; box 0 5 1 2; box 5 1.5 3 0.4; box 5 -1.5 3 0.4; box 3.3 0 0.4 3.4; box 6.7 0 0.4 3.4"
  text "${text}")
string(REPLACE "time_limit = 0.5" "time_limit = 30\nmem_limit = 8\nconnections = analytical" text "${text}")
string(REPLACE "kpiece =\nprm =\n" "" text "${text}")
run_case(stopped "${text}")
if(NOT err MATCHES "geometric_RRT\\[analytical\\] run 0 was stopped at mem_limit = 8 MB \\(resident [0-9.]+ MB, from [0-9.]+ MB at its start\\)")
  message(FATAL_ERROR "A: stderr does not name the memory limit:\n${err}")
endif()
sql("${WORK}/stopped.db" "select count(*), sum(crashed), sum(solved), sum(memory_exceeded), sum(status in (4, 5)), sum(time < 20) from runs"
  "4|0|0|4|4|4" "A: runs (count, crashed, solved, memory exceeded, TIMEOUT or APPROXIMATE, stopped early)")

# B: mem_limit = 40, the default planners of tiny.cfg.
string(REPLACE "seed = 3" "seed = 3\nmem_limit = 40" text "${base}")
run_case(unstopped "${text}")
if(err MATCHES "mem_limit")
  message(FATAL_ERROR "B: a run was stopped:\n${err}")
endif()
sql("${WORK}/unstopped.db" "select count(*), sum(crashed), sum(memory_exceeded), sum(solved) > 0 from runs"
  "10|0|0|1" "B: runs (count, crashed, memory exceeded, some solved)")
