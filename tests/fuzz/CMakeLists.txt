# SPDX-License-Identifier: BSD-3-Clause
# libFuzzer targets, one per text parser (only with -DKINOSTEER_FUZZ=ON and clang; see
# scripts/fuzz.sh). The parser sources are compiled straight into one instrumented static
# library (-fsanitize=fuzzer-no-link,address,undefined: coverage for libFuzzer), so the
# fuzz build compiles a dozen files, not the whole library. Seed corpora: corpus/<target>/.
if(NOT CMAKE_CXX_COMPILER_ID MATCHES "Clang")
  message(FATAL_ERROR "KINOSTEER_FUZZ needs clang (CC=clang CXX=clang++), not ${CMAKE_CXX_COMPILER_ID}")
endif()
find_package(assimp CONFIG REQUIRED)

set(_fuzz_sanitizers -fsanitize=address,undefined -fno-sanitize-recover=undefined -fno-omit-frame-pointer)
set(_src "${PROJECT_SOURCE_DIR}/src")
add_library(kinosteer_fuzz_parsers STATIC
  ${_src}/harness/IniConfig.cpp
  ${_src}/harness/BenchmarkLog.cpp ${_src}/harness/BenchmarkLogReader.cpp
  ${_src}/harness/Report.cpp ${_src}/harness/Svg.cpp ${_src}/harness/RunRecord.cpp ${_src}/harness/ConsoleSidecar.cpp
  ${_src}/harness/OutputFiles.cpp
  ${_src}/cli/MatrixArg.cpp
  ${_src}/collision/PlanarProblem.cpp ${_src}/collision/World.cpp ${_src}/collision/Footprint.cpp
  ${_src}/collision/Geometry2.cpp ${_src}/collision/MeshImport.cpp ${_src}/collision/ResourceResolver.cpp
  ${_src}/steering/Pose2.cpp)
target_compile_features(kinosteer_fuzz_parsers PUBLIC cxx_std_17)
target_include_directories(kinosteer_fuzz_parsers PUBLIC
  ${_src} ${_src}/cli ${_src}/tools ${PROJECT_SOURCE_DIR}/include "${PROJECT_BINARY_DIR}/include"
)
target_compile_options(kinosteer_fuzz_parsers PUBLIC ${_fuzz_sanitizers}
                                               PRIVATE -fsanitize=fuzzer-no-link)
# Eigen under ASan: see KINOSTEER_SANITIZE in the top-level CMakeLists.txt.
target_compile_definitions(kinosteer_fuzz_parsers PUBLIC EIGEN_MALLOC_ALREADY_ALIGNED=1)
target_link_libraries(kinosteer_fuzz_parsers PUBLIC assimp::assimp Eigen3::Eigen kinosteer::ompl_upstream)

add_custom_target(kinosteer_fuzz_targets)
foreach(_t fuzz_config fuzz_log fuzz_sidecar fuzz_console fuzz_record fuzz_matrix fuzz_number fuzz_primitives)
  add_executable(${_t} ${_t}.cpp)
  target_link_libraries(${_t} PRIVATE kinosteer_fuzz_parsers)
  target_compile_options(${_t} PRIVATE -fsanitize=fuzzer)
  target_link_options(${_t} PRIVATE -fsanitize=fuzzer ${_fuzz_sanitizers})
  add_dependencies(kinosteer_fuzz_targets ${_t})
endforeach()

# The regression tests of what fuzzing found (tests/harness/FuzzRegressions_test.cpp, also in
# the normal suite), here under the same sanitizers as the fuzz targets; scripts/fuzz.sh runs it.
find_package(GTest REQUIRED)
add_executable(kinosteer_fuzz_regressions "${PROJECT_SOURCE_DIR}/tests/harness/FuzzRegressions_test.cpp")
target_link_libraries(kinosteer_fuzz_regressions PRIVATE kinosteer_fuzz_parsers GTest::gtest GTest::gtest_main)
target_link_options(kinosteer_fuzz_regressions PRIVATE ${_fuzz_sanitizers})
add_dependencies(kinosteer_fuzz_targets kinosteer_fuzz_regressions)
