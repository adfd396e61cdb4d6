# SPDX-License-Identifier: BSD-3-Clause
# A run that exceeds [benchmark] mem_limit is recorded as crashed, with the reason, and the
# benchmark goes on: every run of tiny.cfg under a 1 MB limit fails, the exit status is 0,
# and the log (all runs crashed, status CRASH) loads in ompl_benchmark_statistics.
file(REMOVE_RECURSE "${WORK}")
file(MAKE_DIRECTORY "${WORK}")
file(READ "${BASE}" text)
string(REPLACE "seed = 3" "seed = 3\nmem_limit = 1" text "${text}")
file(WRITE "${WORK}/case.cfg" "${text}")
execute_process(COMMAND "${BENCH}" "${WORK}/case.cfg" --output "${WORK}/out" --quiet
  RESULT_VARIABLE rc OUTPUT_VARIABLE out ERROR_VARIABLE err)
if(NOT rc EQUAL 0)
  message(FATAL_ERROR "exit ${rc}, expected 0 (crashed runs are results)\n${out}\n${err}")
endif()
if(NOT err MATCHES "run 0 failed: .*mem_limit = 1 MB")
  message(FATAL_ERROR "stderr does not name the memory limit:\n${err}")
endif()
execute_process(COMMAND /usr/bin/ompl_benchmark_statistics "${WORK}/out/tiny.log" -d "${WORK}/db.sqlite"
  RESULT_VARIABLE rc OUTPUT_VARIABLE o ERROR_VARIABLE e)
if(NOT rc EQUAL 0)
  message(FATAL_ERROR "ompl_benchmark_statistics failed:\n${o}\n${e}")
endif()
execute_process(COMMAND sqlite3 "${WORK}/db.sqlite" "select count(*), sum(crashed), min(status), max(status), sum(solved) from runs"
  OUTPUT_VARIABLE got)
string(STRIP "${got}" got)
if(NOT got STREQUAL "10|10|7|7|0")
  message(FATAL_ERROR "runs (count, crashed, status range, solved): ${got}, expected 10|10|7|7|0")
endif()
