# SPDX-License-Identifier: BSD-3-Clause
# The benchmark harness behind kinosteer_benchmark and kinosteer_report: private (static,
# not installed, headers not installed). Tools, tests and benchmarks link it.
add_library(kinosteer_harness STATIC
  IniConfig.cpp PlannerConfig.cpp Planners.cpp PluginLoader.cpp
  BenchmarkLog.cpp BenchmarkLogReader.cpp BenchmarkRunner.cpp Report.cpp Svg.cpp
  ProblemBuilder.cpp Variants.cpp RunRecord.cpp RunSupport.cpp RunExecutor.cpp ProcessPool.cpp
  ResultCollector.cpp LogMerge.cpp ConsoleSidecar.cpp OutputFiles.cpp)
set_target_properties(kinosteer_harness PROPERTIES POSITION_INDEPENDENT_CODE ON)
target_include_directories(kinosteer_harness PUBLIC ${PROJECT_SOURCE_DIR}/src
                                             PRIVATE "${PROJECT_BINARY_DIR}/private")
target_link_libraries(kinosteer_harness PUBLIC kinosteer_collision kinosteer_analysis kinosteer_plugin
                                        PRIVATE ${CMAKE_DL_LIBS})
target_compile_options(kinosteer_harness PRIVATE -Wall -Wextra -Wpedantic)
