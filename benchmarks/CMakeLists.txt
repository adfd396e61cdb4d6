# SPDX-License-Identifier: BSD-3-Clause
find_package(benchmark REQUIRED)
file(GLOB _kinosteer_bench_sources CONFIGURE_DEPENDS "${CMAKE_CURRENT_SOURCE_DIR}/*_benchmark.cpp")
foreach(_src IN LISTS _kinosteer_bench_sources)
  get_filename_component(_name "${_src}" NAME_WE)
  add_executable(${_name} "${_src}")
  target_link_libraries(${_name} PRIVATE kinosteer_harness benchmark::benchmark)
endforeach()
