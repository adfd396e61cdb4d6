# SPDX-License-Identifier: BSD-3-Clause
# kinosteer_add_plugin(NAME SOURCES src... [OUTPUT_DIRECTORY dir])
# Builds a system plugin module `kinosteer_system_<NAME>.so` against kinosteer::kinosteer.
# Installed with the package, so plugins written outside the project use it too.
function(kinosteer_add_plugin name)
  cmake_parse_arguments(ARG "" "OUTPUT_DIRECTORY" "SOURCES" ${ARGN})
  set(target kinosteer_system_${name})
  add_library(${target} MODULE ${ARG_SOURCES})
  target_link_libraries(${target} PRIVATE kinosteer::plugin)
  set_target_properties(${target} PROPERTIES PREFIX "" CXX_VISIBILITY_PRESET hidden)
  if(ARG_OUTPUT_DIRECTORY)
    set_target_properties(${target} PROPERTIES LIBRARY_OUTPUT_DIRECTORY "${ARG_OUTPUT_DIRECTORY}")
  endif()
endfunction()
