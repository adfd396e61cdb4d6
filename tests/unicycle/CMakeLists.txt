# SPDX-License-Identifier: BSD-3-Clause
kinosteer_add_test(unicycle_UnicycleSinusoidSteering_test SOURCES UnicycleSinusoidSteering_test.cpp)
kinosteer_add_test(unicycle_UnicycleSinusoidStateSpace_test SOURCES UnicycleSinusoidStateSpace_test.cpp)
kinosteer_add_test(unicycle_UnicycleSinusoidPropagator_test SOURCES UnicycleSinusoidPropagator_test.cpp)

# The command line, run as a subprocess (exit codes and output content).
if(TARGET kinosteer_analyze)
  kinosteer_add_test(unicycle_SteerCli_test SOURCES SteerCli_test.cpp)
  target_compile_definitions(unicycle_SteerCli_test PRIVATE
    KINOSTEER_ANALYZE_EXE="$<TARGET_FILE:kinosteer_analyze>")
  add_dependencies(unicycle_SteerCli_test kinosteer_analyze)
endif()
