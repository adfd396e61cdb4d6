# SPDX-License-Identifier: BSD-3-Clause
# Finds Kinosteer's dependencies. Used by the build and installed with the package, so a
# consumer's find_package(kinosteer) finds the same ones through find_dependency.
# KINOSTEER_NEED_OMPL (default ON) is turned off by the package config when only the
# steering and analysis components are asked for: those need Eigen only.
include(CMakeFindDependencyMacro)

find_dependency(Eigen3 3.3 CONFIG)
if(NOT DEFINED KINOSTEER_NEED_OMPL OR KINOSTEER_NEED_OMPL)
  find_dependency(Boost 1.71 COMPONENTS system filesystem serialization)
  # OMPL 2.0 exports the imported target ompl::ompl; Debian's OMPL 1.5.2 exports only
  # variables (OMPL_LIBRARIES lists files, and optional libraries by bare name, e.g. "ode").
  # Either way the build links one target, kinosteer::ompl_upstream.
  if(KINOSTEER_OMPL_HINT)
    find_dependency(ompl CONFIG HINTS "${KINOSTEER_OMPL_HINT}")
  else()
    find_dependency(ompl CONFIG)
  endif()
  if(NOT TARGET kinosteer::ompl_upstream)
    add_library(kinosteer::ompl_upstream INTERFACE IMPORTED)
    if(TARGET ompl::ompl)
      set_target_properties(kinosteer::ompl_upstream PROPERTIES INTERFACE_LINK_LIBRARIES ompl::ompl)
    else()
      set(_kinosteer_ompl_libs "")
      foreach(_lib IN LISTS OMPL_LIBRARIES)
        if(EXISTS "${_lib}")
          list(APPEND _kinosteer_ompl_libs "${_lib}")
        endif()
      endforeach()
      set_target_properties(kinosteer::ompl_upstream PROPERTIES
        INTERFACE_INCLUDE_DIRECTORIES "${OMPL_INCLUDE_DIRS}"
        INTERFACE_LINK_LIBRARIES "${_kinosteer_ompl_libs}")
    endif()
  endif()
endif()
