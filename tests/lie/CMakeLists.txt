# SPDX-License-Identifier: BSD-3-Clause
kinosteer_add_test(lie_LieBracket_test SOURCES LieBracket_test.cpp)

# kinosteer_analyze larc, run as a subprocess (exit codes and output content).
if(TARGET kinosteer_analyze)
  kinosteer_add_test(lie_LarcCli_test SOURCES LarcCli_test.cpp)
  target_include_directories(lie_LarcCli_test PRIVATE ${CMAKE_CURRENT_SOURCE_DIR}/../unicycle)
  target_compile_definitions(lie_LarcCli_test PRIVATE
    KINOSTEER_ANALYZE_EXE="$<TARGET_FILE:kinosteer_analyze>")
  add_dependencies(lie_LarcCli_test kinosteer_analyze)
endif()
