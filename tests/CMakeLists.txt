# SPDX-License-Identifier: BSD-3-Clause
find_package(GTest REQUIRED)

# Root of the shared data (OMPL.app configs and meshes) that the tests read in place.
set(KINOSTEER_SHARED_DATA "${PROJECT_SOURCE_DIR}/../shared/data" CACHE PATH
    "Folder holding omplapp/ (OMPL.app configs and meshes) for the tests")

# kinosteer_add_test(NAME SOURCES... [LABELS l...] [TIMEOUT s])
# Builds one GoogleTest program and registers it with ctest.
function(kinosteer_add_test name)
  cmake_parse_arguments(ARG "" "TIMEOUT" "SOURCES;LABELS;LIBRARIES" ${ARGN})
  add_executable(${name} ${ARG_SOURCES})
  target_link_libraries(${name} PRIVATE kinosteer::kinosteer kinosteer_test_support
                        GTest::gtest GTest::gtest_main ${ARG_LIBRARIES})
  target_compile_options(${name} PRIVATE -Wall -Wextra)
  add_test(NAME ${name} COMMAND ${name})
  if(NOT ARG_TIMEOUT)
    set(ARG_TIMEOUT 600)
  endif()
  set_tests_properties(${name} PROPERTIES TIMEOUT ${ARG_TIMEOUT}
    ENVIRONMENT "KINOSTEER_RESOURCE_PATH=${KINOSTEER_SHARED_DATA}/omplapp;KINOSTEER_SOURCE_DIR=${PROJECT_SOURCE_DIR}")
  if(ARG_LABELS)
    set_tests_properties(${name} PROPERTIES LABELS "${ARG_LABELS}")
  endif()
endfunction()

add_library(kinosteer_test_support INTERFACE)
target_include_directories(kinosteer_test_support INTERFACE ${CMAKE_CURRENT_SOURCE_DIR}/support)
target_link_libraries(kinosteer_test_support INTERFACE GTest::gtest kinosteer_harness)

# Every area folder with a CMakeLists.txt registers its own tests (fuzz/ is the separate
# clang build of -DKINOSTEER_FUZZ=ON, added by the top-level CMakeLists.txt).
file(GLOB _kinosteer_test_areas LIST_DIRECTORIES true CONFIGURE_DEPENDS "${CMAKE_CURRENT_SOURCE_DIR}/*")
list(SORT _kinosteer_test_areas)
foreach(_area IN LISTS _kinosteer_test_areas)
  if(IS_DIRECTORY "${_area}" AND EXISTS "${_area}/CMakeLists.txt" AND NOT _area MATCHES "/(consumer|fuzz)$")
    add_subdirectory("${_area}")
  endif()
endforeach()

# A downstream project configured, built and run against the installed package.
add_test(NAME consumer_project
  COMMAND ${CMAKE_COMMAND}
    -DKINOSTEER_BUILD_DIR=${PROJECT_BINARY_DIR}
    -DCONSUMER_SOURCE_DIR=${CMAKE_CURRENT_SOURCE_DIR}/consumer
    -DEXAMPLES_DIR=${PROJECT_SOURCE_DIR}/examples
    -DINSTALL_LIBDIR=${CMAKE_INSTALL_LIBDIR}
    -DCMAKE_CXX_COMPILER=${CMAKE_CXX_COMPILER}
    -DWORK_DIR=${CMAKE_CURRENT_BINARY_DIR}/consumer_work
    -DCMAKE_BUILD_TYPE=${CMAKE_BUILD_TYPE}
    -DSANITIZE=${KINOSTEER_SANITIZE}
    -P ${CMAKE_CURRENT_SOURCE_DIR}/consumer/run_consumer.cmake)
set_tests_properties(consumer_project PROPERTIES TIMEOUT 900 LABELS "package")
