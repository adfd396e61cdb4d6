# SPDX-License-Identifier: BSD-3-Clause
find_package(benchmark REQUIRED)
file(GLOB _kinosteer_bench_sources CONFIGURE_DEPENDS "${CMAKE_CURRENT_SOURCE_DIR}/*_benchmark.cpp")
foreach(_src IN LISTS _kinosteer_bench_sources)
  get_filename_component(_name "${_src}" NAME_WE)
  add_executable(${_name} "${_src}")
  target_link_libraries(${_name} PRIVATE kinosteer_harness benchmark::benchmark)
endforeach()

# Smoke runs of the options the benchmarks' README offers (the figures need the full runs).
if(KINOSTEER_BUILD_TESTS)
  add_test(NAME benchmark_nn_planner_smoke
           COMMAND nn_planner_benchmark --runs 1 --times 0.2 --worlds parking --cars dubins,reeds_shepp
                   --planners rrt,rrtstar --variants ompl+ompl,ours+ours)
  set_tests_properties(benchmark_nn_planner_smoke PROPERTIES
    ENVIRONMENT "KINOSTEER_SOURCE_DIR=${PROJECT_SOURCE_DIR}" TIMEOUT 120
    PASS_REGULAR_EXPRESSION "\\| parking \\| Reeds-Shepp \\| rrtstar \\| ours\\+ours \\| 0\\.2 \\| [0-9]+ .*\\([0-9]+\\) \\| [0-9]+ \\|")
  add_test(NAME benchmark_steering_memo_smoke
           COMMAND steering_benchmark --benchmark_filter=memo --benchmark_min_time=0.01)
  set_tests_properties(benchmark_steering_memo_smoke PROPERTIES TIMEOUT 120
    PASS_REGULAR_EXPRESSION "distance/reeds_shepp/kinosteer_memo_hit")
endif()
