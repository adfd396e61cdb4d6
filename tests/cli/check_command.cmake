# SPDX-License-Identifier: BSD-3-Clause
# Runs one command and checks its exit code and output.
#   cmake -DCOMMAND="prog@@arg1@@arg2" -DEXPECT_RC=0 -DEXPECT_STDOUT=regex -DEXPECT_STDERR=regex
#         [-DREJECT_STDOUT=regex] -P check_command.cmake
string(REPLACE "@@" ";" argv "${COMMAND}")
execute_process(COMMAND ${argv} RESULT_VARIABLE rc OUTPUT_VARIABLE out ERROR_VARIABLE err)
if(NOT "${rc}" STREQUAL "${EXPECT_RC}")
  message(FATAL_ERROR "exit code ${rc}, expected ${EXPECT_RC}\nstdout:\n${out}\nstderr:\n${err}")
endif()
if(DEFINED EXPECT_STDOUT AND NOT out MATCHES "${EXPECT_STDOUT}")
  message(FATAL_ERROR "stdout does not match '${EXPECT_STDOUT}':\n${out}")
endif()
if(DEFINED EXPECT_STDERR AND NOT err MATCHES "${EXPECT_STDERR}")
  message(FATAL_ERROR "stderr does not match '${EXPECT_STDERR}':\n${err}")
endif()
if(DEFINED REJECT_STDOUT AND out MATCHES "${REJECT_STDOUT}")
  message(FATAL_ERROR "stdout matches the forbidden '${REJECT_STDOUT}':\n${out}")
endif()
