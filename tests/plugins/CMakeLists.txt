# SPDX-License-Identifier: BSD-3-Clause
# The contract every system plugin must keep, checked on each built plugin through the
# harness's loader: analytical traversals follow interpolate() and respect their speed
# bounds; control traversals follow propagate() and respect theirs.
kinosteer_add_test(plugins_Contract_test SOURCES PluginContract_test.cpp TIMEOUT 900)
add_dependencies(plugins_Contract_test kinosteer_plugins)
set_tests_properties(plugins_Contract_test PROPERTIES
  ENVIRONMENT "KINOSTEER_PLUGIN_PATH=${KINOSTEER_BUILD_PLUGIN_DIR}")

# The plugin ABI: modules built with deliberately mismatched descriptors (in their own
# folder, never on the harness's plugin path) and the loader's refusals.
set(_mismatched_dir "${CMAKE_CURRENT_BINARY_DIR}/mismatched")
foreach(_case ompl layout truncated legacy)
  string(TOUPPER ${_case} _CASE)
  add_library(kinosteer_system_mismatch_${_case} MODULE MismatchedPlugin.cpp)
  target_link_libraries(kinosteer_system_mismatch_${_case} PRIVATE kinosteer::plugin)
  target_compile_definitions(kinosteer_system_mismatch_${_case} PRIVATE KINOSTEER_MISMATCH_${_CASE}=1)
  set_target_properties(kinosteer_system_mismatch_${_case} PROPERTIES PREFIX "" CXX_VISIBILITY_PRESET hidden
                        LIBRARY_OUTPUT_DIRECTORY "${_mismatched_dir}")
  list(APPEND _mismatched_targets kinosteer_system_mismatch_${_case})
endforeach()
kinosteer_add_test(plugins_Abi_test SOURCES PluginAbi_test.cpp)
target_compile_definitions(plugins_Abi_test PRIVATE KINOSTEER_MISMATCHED_PLUGIN_DIR="${_mismatched_dir}")
add_dependencies(plugins_Abi_test kinosteer_plugins ${_mismatched_targets})
set_tests_properties(plugins_Abi_test PROPERTIES
  ENVIRONMENT "KINOSTEER_PLUGIN_PATH=${KINOSTEER_BUILD_PLUGIN_DIR}" LABELS plugins)

# Degenerate system parameters refused with their usable range; the range ends still connect.
kinosteer_add_test(plugins_ParameterRange_test SOURCES ParameterRange_test.cpp LABELS plugins)
add_dependencies(plugins_ParameterRange_test kinosteer_plugins)
set_tests_properties(plugins_ParameterRange_test PROPERTIES
  ENVIRONMENT "KINOSTEER_PLUGIN_PATH=${KINOSTEER_BUILD_PLUGIN_DIR}")
