# SPDX-License-Identifier: BSD-3-Clause
# Runs kinosteer_benchmark on a config built from tiny.cfg with one line replaced or added,
# and checks the exit code, the message, and that no output was left behind on failure.
#   -DBENCH=exe -DBASE=tiny.cfg -DWORK=dir -DEDIT="s/old/new/" or -DAPPEND="[problem]key=value"
#   -DEXPECT_RC=1 -DEXPECT_STDERR=regex
file(REMOVE_RECURSE "${WORK}")
file(MAKE_DIRECTORY "${WORK}")
file(READ "${BASE}" text)
if(DEFINED FROM)
  string(REPLACE "${FROM}" "${TO}" text "${text}")
endif()
file(WRITE "${WORK}/case.cfg" "${text}")
execute_process(COMMAND "${BENCH}" "${WORK}/case.cfg" --output "${WORK}/out" --quiet ${EXTRA}
                RESULT_VARIABLE rc OUTPUT_VARIABLE out ERROR_VARIABLE err)
if(NOT "${rc}" STREQUAL "${EXPECT_RC}")
  message(FATAL_ERROR "exit ${rc}, expected ${EXPECT_RC}\nstdout: ${out}\nstderr: ${err}")
endif()
if(DEFINED EXPECT_STDERR AND NOT err MATCHES "${EXPECT_STDERR}")
  message(FATAL_ERROR "stderr does not match '${EXPECT_STDERR}':\n${err}")
endif()
if(NOT EXPECT_RC STREQUAL "0" AND EXISTS "${WORK}/out")
  message(FATAL_ERROR "a failed run left output behind in ${WORK}/out")
endif()
