# SPDX-License-Identifier: BSD-3-Clause
# Run limits that hold when a planner does not: a test system (StallPlugin.cpp) whose solve()
# never returns; each run is stopped at time_limit + max(1 s, 10 %) and recorded as a timeout.
if(TARGET kinosteer_benchmark)
  set(_stall_dir "${CMAKE_CURRENT_BINARY_DIR}/plugins")
  kinosteer_add_plugin(stall SOURCES StallPlugin.cpp OUTPUT_DIRECTORY "${_stall_dir}")
  add_test(NAME runlimits_stalled_solve_is_a_timeout
    COMMAND ${CMAKE_COMMAND} -DBENCH=$<TARGET_FILE:kinosteer_benchmark> -DWORK=${CMAKE_CURRENT_BINARY_DIR}/stall
      -DBASE=${PROJECT_SOURCE_DIR}/tests/harness/data/tiny.cfg
      -P ${CMAKE_CURRENT_SOURCE_DIR}/stalled_solve.cmake)
  set_tests_properties(runlimits_stalled_solve_is_a_timeout PROPERTIES LABELS harness TIMEOUT 120
    ENVIRONMENT "KINOSTEER_PLUGIN_PATH=${_stall_dir}")
endif()
