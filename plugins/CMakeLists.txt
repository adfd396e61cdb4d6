# SPDX-License-Identifier: BSD-3-Clause
# One folder a system; each builds a kinosteer_system_<name> module into ${KINOSTEER_BUILD_PLUGIN_DIR}.
# kinosteer_plugins depends on all of them (the harness and its tests need them built).
add_custom_target(kinosteer_plugins)
file(GLOB _kinosteer_plugin_dirs LIST_DIRECTORIES true CONFIGURE_DEPENDS "${CMAKE_CURRENT_SOURCE_DIR}/*")
list(SORT _kinosteer_plugin_dirs)
foreach(_dir IN LISTS _kinosteer_plugin_dirs)
  if(IS_DIRECTORY "${_dir}" AND EXISTS "${_dir}/CMakeLists.txt")
    add_subdirectory("${_dir}")
    get_filename_component(_name "${_dir}" NAME)
    add_dependencies(kinosteer_plugins kinosteer_system_${_name})
    # The built-in systems share their parameter defaults with kinosteer_analyze
    # (src/detail/SystemDefaults.h, private).
    target_include_directories(kinosteer_system_${_name} PRIVATE "${PROJECT_SOURCE_DIR}/src")
  endif()
endforeach()
