# SPDX-License-Identifier: BSD-3-Clause
# The library in components, bottom to top. Each folder is one component and one target:
#
#   analysis   controllability (Kalman, Lie brackets), CARE, HJB           Eigen
#   steering   poses, car paths, the four systems' steering math            Eigen, analysis (CARE)
#   ompl       state spaces, propagators, informed samplers, motion         steering, OMPL, Boost
#              validators that need no world
#   collision  worlds, footprints, FCL checks, continuous validators        ompl; FCL, assimp private
#   harness    configs, planners, runner, logs, reports (private, static)   collision, analysis, libdl
#
# Public headers live in include/kinosteer/<component>/; headers under src/ (detail/,
# harness/) are private and not installed.

# kinosteer_add_component(NAME SOURCES... [PUBLIC deps...] [PRIVATE deps...])
# One exported library kinosteer_<NAME> (alias and export name kinosteer::<NAME>).
function(kinosteer_add_component name)
  cmake_parse_arguments(ARG "" "" "SOURCES;PUBLIC;PRIVATE" ${ARGN})
  set(target kinosteer_${name})
  add_library(${target} ${ARG_SOURCES})
  add_library(kinosteer::${name} ALIAS ${target})
  target_compile_features(${target} PUBLIC cxx_std_17)
  set_target_properties(${target} PROPERTIES
    VERSION ${PROJECT_VERSION} SOVERSION ${PROJECT_VERSION_MAJOR}.${PROJECT_VERSION_MINOR}
    POSITION_INDEPENDENT_CODE ON EXPORT_NAME ${name})
  target_include_directories(${target}
    PUBLIC $<BUILD_INTERFACE:${PROJECT_SOURCE_DIR}/include>
           $<BUILD_INTERFACE:${PROJECT_BINARY_DIR}/include>
           $<INSTALL_INTERFACE:${CMAKE_INSTALL_INCLUDEDIR}>
    PRIVATE ${PROJECT_SOURCE_DIR}/src)
  target_link_libraries(${target} PUBLIC ${ARG_PUBLIC} PRIVATE ${ARG_PRIVATE})
  target_compile_options(${target} PRIVATE -Wall -Wextra -Wpedantic)
  set_property(GLOBAL APPEND PROPERTY KINOSTEER_COMPONENTS ${name})
endfunction()

add_subdirectory(analysis)
add_subdirectory(steering)
add_subdirectory(ompl)
add_subdirectory(collision)
add_subdirectory(harness)
