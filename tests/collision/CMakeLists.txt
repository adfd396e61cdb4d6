# SPDX-License-Identifier: BSD-3-Clause
set(_collision_data "${CMAKE_CURRENT_SOURCE_DIR}/data")
foreach(_t Loading StateCheck ContinuousMotion ControlPropagation SweptRegion)
  kinosteer_add_test(collision_${_t}_test SOURCES ${_t}_test.cpp TIMEOUT 900)
  target_compile_definitions(collision_${_t}_test PRIVATE KINOSTEER_COLLISION_TEST_DATA="${_collision_data}")
  target_include_directories(collision_${_t}_test PRIVATE ${CMAKE_CURRENT_SOURCE_DIR})
endforeach()
