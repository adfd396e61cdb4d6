# Finds Kinosteer's dependencies. Used by the build and installed with the package, so a
# consumer's find_package(kinosteer) finds the same ones through find_dependency.
include(CMakeFindDependencyMacro)

find_dependency(Eigen3 3.3 CONFIG)
find_dependency(Boost 1.71 COMPONENTS system filesystem serialization)
# Debian's OMPL 1.5.2 exports variables, not targets: wrap them in one imported target.
find_dependency(ompl CONFIG)
if(NOT TARGET kinosteer::ompl)
  add_library(kinosteer::ompl INTERFACE IMPORTED)
  set(_kinosteer_ompl_libs "")
  foreach(_lib IN LISTS OMPL_LIBRARIES)
    # omplConfig.cmake lists optional libraries by bare name (e.g. "ode"); keep real files only.
    if(EXISTS "${_lib}")
      list(APPEND _kinosteer_ompl_libs "${_lib}")
    endif()
  endforeach()
  set_target_properties(kinosteer::ompl PROPERTIES
    INTERFACE_INCLUDE_DIRECTORIES "${OMPL_INCLUDE_DIRS}"
    INTERFACE_LINK_LIBRARIES "${_kinosteer_ompl_libs}")
endif()
