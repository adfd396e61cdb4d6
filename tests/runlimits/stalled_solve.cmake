# SPDX-License-Identifier: BSD-3-Clause
# A planner whose solve() never returns (system `stall`: distance() blocks at its first call in a run).
# With time_limit = 0.5 s, each of the 2 runs (jobs 2) must be stopped by its own process at
# 0.5 + max(1 s, 10 %) = 1.5 s, recorded as a timeout — status Timeout, time ≥ 1.5 s, not
# crashed — and named in a warning; the benchmark then ends normally, long before the
# parent's last-resort kill at 2 × limit + 30 s (31 s). The log loads in
# ompl_benchmark_statistics.
file(REMOVE_RECURSE "${WORK}")
file(MAKE_DIRECTORY "${WORK}")
# tiny.cfg's world with the stall system and one geometric RRT.
file(READ "${BASE}" text)
string(REGEX REPLACE "\\[planner\\].*" "[planner]\nrrt =\n" text "${text}")
string(REPLACE "system = dubins" "system = stall\nstall_after = 0" text "${text}")
string(REPLACE "turningradius = 1.0\n" "" text "${text}")
file(WRITE "${WORK}/stall.cfg" "${text}")
if(NOT text MATCHES "name = tiny\n.*system = stall\n.*time_limit = 0.5\n.*run_count = 2\n")
  message(FATAL_ERROR "tiny.cfg changed: the stall config needs name tiny, time_limit 0.5, run_count 2:\n${text}")
endif()
string(TIMESTAMP t0 "%s")
execute_process(COMMAND "${BENCH}" "${WORK}/stall.cfg" --output "${WORK}/out" --jobs 2 --quiet
  RESULT_VARIABLE rc OUTPUT_VARIABLE out ERROR_VARIABLE err)
string(TIMESTAMP t1 "%s")
math(EXPR wall "${t1} - ${t0}")
if(NOT rc EQUAL 0)
  message(FATAL_ERROR "exit ${rc}, expected 0\n${out}\n${err}")
endif()
if(wall GREATER 20)
  message(FATAL_ERROR "the benchmark took ${wall} s: the runs were not stopped at their grace\n${err}")
endif()
# (A list would split the warning at its ";": match up to it.)
string(REGEX MATCHALL "run [01]: solve\\(\\) had not returned [0-9.]+ s after it began \\(time_limit = 0.5 s \\+ a grace of 1 s\\). the run was stopped and is recorded as a timeout\n" warnings "${err}")
string(REPLACE ";" "," warnings "${warnings}")
string(REGEX MATCHALL "recorded as a timeout" warnings "${warnings}")
list(LENGTH warnings n)
if(NOT n EQUAL 2)
  message(FATAL_ERROR "expected 2 timeout warnings, got ${n}:\n${err}")
endif()
set(db "${WORK}/stall.db")
execute_process(COMMAND /usr/bin/ompl_benchmark_statistics "${WORK}/out/tiny.log" -d "${db}"
  RESULT_VARIABLE rc OUTPUT_VARIABLE o ERROR_VARIABLE e)
if(NOT rc EQUAL 0)
  message(FATAL_ERROR "ompl_benchmark_statistics failed:\n${o}\n${e}")
endif()
function(sql query expected what)
  execute_process(COMMAND sqlite3 "${db}" "${query}" OUTPUT_VARIABLE got RESULT_VARIABLE rc ERROR_VARIABLE e)
  string(STRIP "${got}" got)
  if(NOT rc EQUAL 0 OR NOT got STREQUAL "${expected}")
    message(FATAL_ERROR "${what}: ${query}\ngot '${got}' (${e}), expected '${expected}'")
  endif()
endfunction()
sql("SELECT COUNT(*) FROM runs" "2" "runs in the log")
sql("SELECT COUNT(*) FROM runs WHERE status = (SELECT value FROM enums WHERE name = 'status' AND description = 'Timeout')"
    "2" "runs recorded as a timeout")
sql("SELECT COUNT(*) FROM runs WHERE crashed = 0 AND solved = 0 AND time >= 1.5 AND time < 10" "2"
    "not crashed, unsolved, stopped at the grace")
