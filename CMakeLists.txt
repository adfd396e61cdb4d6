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
option(KINOSTEER_LONG_TESTS "Register the opt-in long property runs (10^7 cases)" OFF)
option(BUILD_SHARED_LIBS "Build libkinosteer as a shared library (plugins load next to it)" ON)

if(NOT CMAKE_BUILD_TYPE AND NOT CMAKE_CONFIGURATION_TYPES)
  set(CMAKE_BUILD_TYPE Release CACHE STRING "Build type" FORCE)
endif()

list(APPEND CMAKE_MODULE_PATH "${PROJECT_SOURCE_DIR}/cmake")
include(GNUInstallDirs)
# Installed tools and plugins find libkinosteer relative to themselves, wherever the prefix is.
set(CMAKE_INSTALL_RPATH "$ORIGIN/../${CMAKE_INSTALL_LIBDIR}")
include(CMakePackageConfigHelpers)
include(KinosteerDependencies)   # OMPL, Eigen, Boost (also used by the installed package)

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
# Each area lists its own sources in src/<area>/sources.cmake (KINOSTEER_SOURCES) and the
# libraries only its sources use (KINOSTEER_PRIVATE_DEPENDENCIES, e.g. FCL for collision).
set(KINOSTEER_SOURCES "")
set(KINOSTEER_PRIVATE_DEPENDENCIES "")
file(GLOB _kinosteer_area_lists CONFIGURE_DEPENDS "${PROJECT_SOURCE_DIR}/src/*/sources.cmake")
list(SORT _kinosteer_area_lists)
foreach(_list IN LISTS _kinosteer_area_lists)
  include("${_list}")
endforeach()

add_library(kinosteer ${KINOSTEER_SOURCES})
add_library(kinosteer::kinosteer ALIAS kinosteer)
target_compile_features(kinosteer PUBLIC cxx_std_17)
set_target_properties(kinosteer PROPERTIES
  VERSION ${PROJECT_VERSION} SOVERSION ${PROJECT_VERSION_MAJOR}.${PROJECT_VERSION_MINOR}
  POSITION_INDEPENDENT_CODE ON EXPORT_NAME kinosteer)
target_include_directories(kinosteer PUBLIC
  $<BUILD_INTERFACE:${PROJECT_SOURCE_DIR}/include>
  $<BUILD_INTERFACE:${PROJECT_BINARY_DIR}/include>
  $<INSTALL_INTERFACE:${CMAKE_INSTALL_INCLUDEDIR}>)
target_link_libraries(kinosteer PUBLIC kinosteer::ompl Eigen3::Eigen Boost::headers)
target_link_libraries(kinosteer PRIVATE ${KINOSTEER_PRIVATE_DEPENDENCIES})
target_compile_options(kinosteer PRIVATE -Wall -Wextra -Wpedantic)

configure_file(cmake/Version.h.in "${PROJECT_BINARY_DIR}/include/kinosteer/Version.h" @ONLY)

# System plugins: built into one directory of the build tree, installed under lib/kinosteer/plugins.
include(KinosteerPlugin)
set(KINOSTEER_BUILD_PLUGIN_DIR "${PROJECT_BINARY_DIR}/plugins")
set(KINOSTEER_INSTALL_PLUGIN_DIR "${CMAKE_INSTALL_LIBDIR}/kinosteer/plugins")
set(KINOSTEER_INSTALL_PLUGIN_DIR_ABS "${CMAKE_INSTALL_PREFIX}/${KINOSTEER_INSTALL_PLUGIN_DIR}")
configure_file(cmake/PluginDirs.h.in "${PROJECT_BINARY_DIR}/private/kinosteer/PluginDirs.h" @ONLY)
target_include_directories(kinosteer PRIVATE "${PROJECT_BINARY_DIR}/private")
target_link_libraries(kinosteer PRIVATE ${CMAKE_DL_LIBS})
add_subdirectory(plugins)

# ---------------------------------------------------------------- tools
if(KINOSTEER_BUILD_TOOLS)
  file(GLOB _kinosteer_cli_sources CONFIGURE_DEPENDS "${PROJECT_SOURCE_DIR}/src/cli/*.cpp")
  add_executable(kinosteer_analyze ${_kinosteer_cli_sources})
  target_link_libraries(kinosteer_analyze PRIVATE kinosteer::kinosteer)
  target_compile_options(kinosteer_analyze PRIVATE -Wall -Wextra)
  install(TARGETS kinosteer_analyze RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR})
  add_executable(kinosteer_benchmark "${PROJECT_SOURCE_DIR}/src/tools/kinosteer_benchmark.cpp")
  target_link_libraries(kinosteer_benchmark PRIVATE kinosteer::kinosteer)
  add_dependencies(kinosteer_benchmark kinosteer_plugins)
  install(TARGETS kinosteer_benchmark RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR})
  add_executable(kinosteer_report "${PROJECT_SOURCE_DIR}/src/tools/kinosteer_report.cpp")
  target_link_libraries(kinosteer_report PRIVATE kinosteer::kinosteer)
  install(TARGETS kinosteer_report RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR})
  add_executable(kinosteer_demo "${PROJECT_SOURCE_DIR}/src/demo/kinosteer_demo.cpp")
  target_link_libraries(kinosteer_demo PRIVATE kinosteer::kinosteer)
  install(TARGETS kinosteer_demo RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR})
endif()

# ---------------------------------------------------------------- install / package
install(TARGETS kinosteer EXPORT kinosteerTargets
  LIBRARY DESTINATION ${CMAKE_INSTALL_LIBDIR}
  ARCHIVE DESTINATION ${CMAKE_INSTALL_LIBDIR}
  RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR}
  INCLUDES DESTINATION ${CMAKE_INSTALL_INCLUDEDIR})
install(DIRECTORY include/kinosteer DESTINATION ${CMAKE_INSTALL_INCLUDEDIR})
install(FILES "${PROJECT_BINARY_DIR}/include/kinosteer/Version.h"
        DESTINATION ${CMAKE_INSTALL_INCLUDEDIR}/kinosteer)
set(KINOSTEER_CMAKE_DIR ${CMAKE_INSTALL_LIBDIR}/cmake/kinosteer)
install(EXPORT kinosteerTargets NAMESPACE kinosteer:: DESTINATION ${KINOSTEER_CMAKE_DIR})
set(KINOSTEER_BUILT_SHARED ${BUILD_SHARED_LIBS})
configure_package_config_file(cmake/kinosteerConfig.cmake.in
  "${PROJECT_BINARY_DIR}/kinosteerConfig.cmake" INSTALL_DESTINATION ${KINOSTEER_CMAKE_DIR})
write_basic_package_version_file("${PROJECT_BINARY_DIR}/kinosteerConfigVersion.cmake"
  COMPATIBILITY SameMinorVersion)
install(FILES "${PROJECT_BINARY_DIR}/kinosteerConfig.cmake" "${PROJECT_BINARY_DIR}/kinosteerConfigVersion.cmake"
              cmake/KinosteerDependencies.cmake cmake/KinosteerPlugin.cmake
        DESTINATION ${KINOSTEER_CMAKE_DIR})

# ---------------------------------------------------------------- tests, benchmarks
if(KINOSTEER_BUILD_TESTS)
  enable_testing()
  add_subdirectory(tests)
endif()
if(KINOSTEER_BUILD_BENCHMARKS)
  add_subdirectory(benchmarks)
endif()
