# SPDX-License-Identifier: BSD-3-Clause
cmake_minimum_required(VERSION 3.16)
project(kinosteer VERSION 0.1.0 LANGUAGES CXX
        DESCRIPTION "Exact, fast steering for OMPL: Dubins, Reeds-Shepp, sinusoidal unicycle, LQR double integrator")

if(CMAKE_SOURCE_DIR STREQUAL PROJECT_SOURCE_DIR)
  set(KINOSTEER_TOP_LEVEL ON)
else()
  set(KINOSTEER_TOP_LEVEL OFF)
endif()

option(KINOSTEER_BUILD_TESTS "Build the test suite" ${KINOSTEER_TOP_LEVEL})
option(KINOSTEER_BUILD_BENCHMARKS "Build the Google Benchmark programs" ${KINOSTEER_TOP_LEVEL})
option(KINOSTEER_BUILD_TOOLS "Build the command-line tools" ON)
option(KINOSTEER_SANITIZE "Build everything with AddressSanitizer and UndefinedBehaviorSanitizer" OFF)
option(KINOSTEER_FUZZ "Build the libFuzzer targets of tests/fuzz (clang; scripts/fuzz.sh)" OFF)
option(KINOSTEER_LONG_TESTS "Register the opt-in long property runs (10^7 cases)" OFF)
option(BUILD_SHARED_LIBS "Build libkinosteer as a shared library (plugins load next to it)" ON)

if(NOT CMAKE_BUILD_TYPE AND NOT CMAKE_CONFIGURATION_TYPES)
  set(CMAKE_BUILD_TYPE Release CACHE STRING "Build type" FORCE)
endif()

set(CMAKE_LIBRARY_OUTPUT_DIRECTORY "${PROJECT_BINARY_DIR}/lib")
set(CMAKE_ARCHIVE_OUTPUT_DIRECTORY "${PROJECT_BINARY_DIR}/lib")
list(APPEND CMAKE_MODULE_PATH "${PROJECT_SOURCE_DIR}/cmake")
include(GNUInstallDirs)
# Installed tools and plugins find libkinosteer relative to themselves, wherever the prefix is.
set(CMAKE_INSTALL_RPATH "$ORIGIN/../${CMAKE_INSTALL_LIBDIR}")
# … and find the libraries they were linked with outside the system folders (an OMPL built
# into its own prefix) where they were at build time.
set(CMAKE_INSTALL_RPATH_USE_LINK_PATH ON)
include(CMakePackageConfigHelpers)
include(KinosteerDependencies)   # OMPL, Eigen, Boost (also used by the installed package)
# Builds against OMPL 1.5 to 2.0 (include/kinosteer/ompl/OmplCompat.h holds the differences).
if(OMPL_VERSION VERSION_LESS 1.5 OR OMPL_VERSION VERSION_GREATER_EQUAL 3)
  message(FATAL_ERROR "Kinosteer builds against OMPL 1.5 to 2.x; found OMPL ${OMPL_VERSION} in ${ompl_DIR}")
endif()
message(STATUS "Kinosteer: OMPL ${OMPL_VERSION} from ${ompl_DIR}")
set(KINOSTEER_OMPL_VERSION_FOUND "${OMPL_VERSION}" CACHE INTERNAL "the OMPL version this build uses")
# CMAKE_INSTALL_RPATH_USE_LINK_PATH skips folders inside this project's trees (an OMPL built
# into a build folder): name the folder of libompl outright unless it is a system one.
set(KINOSTEER_OMPL_RPATH "")
get_target_property(_ompl_links kinosteer::ompl_upstream INTERFACE_LINK_LIBRARIES)
foreach(_lib IN LISTS _ompl_links)
  set(_files "")
  if(TARGET "${_lib}")
    get_target_property(_configs "${_lib}" IMPORTED_CONFIGURATIONS)
    foreach(_config IN LISTS _configs)
      get_target_property(_file "${_lib}" IMPORTED_LOCATION_${_config})
      list(APPEND _files "${_file}")
    endforeach()
  elseif(EXISTS "${_lib}")
    set(_files "${_lib}")
  endif()
  foreach(_file IN LISTS _files)
    get_filename_component(_dir "${_file}" DIRECTORY)
    get_filename_component(_dir "${_dir}" REALPATH)
    if(_file AND NOT _dir IN_LIST CMAKE_CXX_IMPLICIT_LINK_DIRECTORIES
       AND NOT _dir IN_LIST CMAKE_PLATFORM_IMPLICIT_LINK_DIRECTORIES AND NOT _dir IN_LIST KINOSTEER_OMPL_RPATH)
      list(APPEND KINOSTEER_OMPL_RPATH "${_dir}")
    endif()
  endforeach()
endforeach()
list(APPEND CMAKE_INSTALL_RPATH ${KINOSTEER_OMPL_RPATH})   # plugins/*/CMakeLists.txt use it too

if(KINOSTEER_SANITIZE)
  add_compile_options(-fsanitize=address,undefined -fno-omit-frame-pointer -fno-sanitize-recover=undefined)
  add_link_options(-fsanitize=address,undefined)
  # Eigen stops trusting glibc's 16-byte malloc alignment under ASan and switches to its own
  # aligned allocator; Debian's libompl (built without ASan) frees Eigen memory with free().
  # The two meet through Eigen's inline functions and ASan reports a bad free inside OMPL.
  # ASan's malloc is 16-byte aligned too, so keep Eigen on the plain allocator, as OMPL is.
  add_compile_definitions(EIGEN_MALLOC_ALREADY_ALIGNED=1)
endif()

# ---------------------------------------------------------------- library
configure_file(cmake/Version.h.in "${PROJECT_BINARY_DIR}/include/kinosteer/Version.h" @ONLY)

# System plugins: built into one directory of the build tree, installed under lib/kinosteer/plugins.
set(KINOSTEER_BUILD_PLUGIN_DIR "${PROJECT_BINARY_DIR}/plugins")
set(KINOSTEER_INSTALL_PLUGIN_DIR "${CMAKE_INSTALL_LIBDIR}/kinosteer/plugins")
set(KINOSTEER_INSTALL_PLUGIN_DIR_ABS "${CMAKE_INSTALL_PREFIX}/${KINOSTEER_INSTALL_PLUGIN_DIR}")
configure_file(cmake/PluginDirs.h.in "${PROJECT_BINARY_DIR}/private/kinosteer/PluginDirs.h" @ONLY)

# The system-plugin API (include/kinosteer/plugin): header-only, on top of collision.
add_library(kinosteer_plugin INTERFACE)
add_library(kinosteer::plugin ALIAS kinosteer_plugin)
set_target_properties(kinosteer_plugin PROPERTIES EXPORT_NAME plugin)
target_link_libraries(kinosteer_plugin INTERFACE kinosteer_collision)

# The components, bottom to top: src/CMakeLists.txt draws the layout.
add_subdirectory(src)

# kinosteer::kinosteer: every public component, for programs that want all of it.
add_library(kinosteer INTERFACE)
add_library(kinosteer::kinosteer ALIAS kinosteer)
set_target_properties(kinosteer PROPERTIES EXPORT_NAME kinosteer)
target_link_libraries(kinosteer INTERFACE kinosteer_steering kinosteer_analysis kinosteer_ompl
                                          kinosteer_collision kinosteer_plugin)

include(KinosteerPlugin)
add_subdirectory(plugins)

# ---------------------------------------------------------------- tools
if(KINOSTEER_BUILD_TOOLS)
  # The command-line layer every tool shares (--help, --version, --k=v and --k v, usage exit 2).
  find_package(Boost 1.71 REQUIRED COMPONENTS program_options)
  add_library(kinosteer_command_line STATIC "${PROJECT_SOURCE_DIR}/src/tools/CommandLine.cpp")
  target_include_directories(kinosteer_command_line PUBLIC "${PROJECT_SOURCE_DIR}/src/tools"
                                                    PRIVATE "${PROJECT_BINARY_DIR}/include")
  target_link_libraries(kinosteer_command_line PRIVATE Boost::program_options)
  target_compile_features(kinosteer_command_line PUBLIC cxx_std_17)
  target_compile_options(kinosteer_command_line PRIVATE -Wall -Wextra)
  set_target_properties(kinosteer_command_line PROPERTIES POSITION_INDEPENDENT_CODE ON)

  file(GLOB _kinosteer_cli_sources CONFIGURE_DEPENDS "${PROJECT_SOURCE_DIR}/src/cli/*.cpp")
  add_executable(kinosteer_analyze ${_kinosteer_cli_sources})
  target_link_libraries(kinosteer_analyze PRIVATE kinosteer_harness kinosteer_command_line)
  target_compile_options(kinosteer_analyze PRIVATE -Wall -Wextra)
  install(TARGETS kinosteer_analyze RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR})
  add_executable(kinosteer_benchmark "${PROJECT_SOURCE_DIR}/src/tools/kinosteer_benchmark.cpp")
  target_link_libraries(kinosteer_benchmark PRIVATE kinosteer_harness kinosteer_command_line)
  add_dependencies(kinosteer_benchmark kinosteer_plugins)
  install(TARGETS kinosteer_benchmark RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR})
  add_executable(kinosteer_report "${PROJECT_SOURCE_DIR}/src/tools/kinosteer_report.cpp")
  target_link_libraries(kinosteer_report PRIVATE kinosteer_harness kinosteer_command_line)
  install(TARGETS kinosteer_report RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR})
  add_executable(kinosteer_demo "${PROJECT_SOURCE_DIR}/src/demo/kinosteer_demo.cpp")
  target_link_libraries(kinosteer_demo PRIVATE kinosteer::kinosteer kinosteer_command_line)
  target_include_directories(kinosteer_demo PRIVATE "${PROJECT_SOURCE_DIR}/src")  # detail/Parse.h
  install(TARGETS kinosteer_demo RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR})
endif()

# ---------------------------------------------------------------- install / package
# Public headers only: include/kinosteer/<component>/ and the generated Version.h.
set(KINOSTEER_CMAKE_DIR ${CMAKE_INSTALL_LIBDIR}/cmake/kinosteer)
foreach(_c steering analysis ompl collision plugin)
  install(TARGETS kinosteer_${_c} EXPORT kinosteer_${_c}Targets
    LIBRARY DESTINATION ${CMAKE_INSTALL_LIBDIR}
    ARCHIVE DESTINATION ${CMAKE_INSTALL_LIBDIR}
    RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR}
    INCLUDES DESTINATION ${CMAKE_INSTALL_INCLUDEDIR})
  install(DIRECTORY include/kinosteer/${_c} DESTINATION ${CMAKE_INSTALL_INCLUDEDIR}/kinosteer)
  install(EXPORT kinosteer_${_c}Targets NAMESPACE kinosteer:: DESTINATION ${KINOSTEER_CMAKE_DIR})
endforeach()
install(TARGETS kinosteer EXPORT kinosteer_allTargets)
install(EXPORT kinosteer_allTargets NAMESPACE kinosteer:: DESTINATION ${KINOSTEER_CMAKE_DIR})
install(FILES "${PROJECT_BINARY_DIR}/include/kinosteer/Version.h"
        DESTINATION ${CMAKE_INSTALL_INCLUDEDIR}/kinosteer)
install(FILES LICENSE DESTINATION ${CMAKE_INSTALL_DATADIR}/doc/kinosteer)
set(KINOSTEER_BUILT_SHARED ${BUILD_SHARED_LIBS})
configure_package_config_file(cmake/kinosteerConfig.cmake.in
  "${PROJECT_BINARY_DIR}/kinosteerConfig.cmake" INSTALL_DESTINATION ${KINOSTEER_CMAKE_DIR})
write_basic_package_version_file("${PROJECT_BINARY_DIR}/kinosteerConfigVersion.cmake"
  COMPATIBILITY SameMinorVersion)
install(FILES "${PROJECT_BINARY_DIR}/kinosteerConfig.cmake" "${PROJECT_BINARY_DIR}/kinosteerConfigVersion.cmake"
              cmake/KinosteerDependencies.cmake cmake/KinosteerPlugin.cmake
        DESTINATION ${KINOSTEER_CMAKE_DIR})
include(KinosteerPkgConfig)

# ---------------------------------------------------------------- tests, benchmarks
if(KINOSTEER_BUILD_TESTS)
  enable_testing()
  add_subdirectory(tests)
endif()
if(KINOSTEER_BUILD_BENCHMARKS)
  add_subdirectory(benchmarks)
endif()
if(KINOSTEER_FUZZ)
  add_subdirectory(tests/fuzz)  # one libFuzzer target per text parser
endif()

# ---------------------------------------------------------------- API reference
# `cmake --build BUILD --target docs`: Doxygen over the public headers, warnings are errors.
find_package(Doxygen QUIET)
if(DOXYGEN_FOUND)
  set(KINOSTEER_DOCS_OUTPUT "${PROJECT_BINARY_DIR}/docs")
  configure_file(docs/Doxyfile.in "${PROJECT_BINARY_DIR}/docs/Doxyfile" @ONLY)
  add_custom_target(docs
    COMMAND ${CMAKE_COMMAND} -E remove -f "${KINOSTEER_DOCS_OUTPUT}/warnings.log"
    COMMAND Doxygen::doxygen "${PROJECT_BINARY_DIR}/docs/Doxyfile"
    WORKING_DIRECTORY "${PROJECT_BINARY_DIR}"
    COMMENT "API reference (Doxygen) in ${KINOSTEER_DOCS_OUTPUT}/html"
    VERBATIM)
endif()
