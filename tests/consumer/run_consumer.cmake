# SPDX-License-Identifier: BSD-3-Clause
# Installs the build tree into a scratch prefix, then configures, builds and runs the
# consumer project against that installed package (find_package(kinosteer CONFIG)).
file(REMOVE_RECURSE "${WORK_DIR}")
file(MAKE_DIRECTORY "${WORK_DIR}")
set(prefix "${WORK_DIR}/prefix")
function(run)
  execute_process(COMMAND ${ARGN} RESULT_VARIABLE rc)
  if(NOT rc EQUAL 0)
    message(FATAL_ERROR "command failed (${rc}): ${ARGN}")
  endif()
endfunction()
run(${CMAKE_COMMAND} --install "${KINOSTEER_BUILD_DIR}" --prefix "${prefix}")
set(extra "")
if(SANITIZE)
  # As the sanitizer build of the library itself (top-level CMakeLists.txt): Eigen on the
  # plain allocator, else a consumer frees with Eigen's handmade aligned free what the library
  # allocated with malloc (an Eigen matrix returned across the boundary, e.g. CareSolution).
  list(APPEND extra "-DCMAKE_CXX_FLAGS=-fsanitize=address,undefined -DEIGEN_MALLOC_ALREADY_ALIGNED=1"
       "-DCMAKE_EXE_LINKER_FLAGS=-fsanitize=address,undefined")
endif()
run(${CMAKE_COMMAND} -S "${CONSUMER_SOURCE_DIR}" -B "${WORK_DIR}/build"
    "-DCMAKE_PREFIX_PATH=${prefix}" "-DCMAKE_BUILD_TYPE=${CMAKE_BUILD_TYPE}"
    "-DEXAMPLES_DIR=${EXAMPLES_DIR}" ${extra})
run(${CMAKE_COMMAND} --build "${WORK_DIR}/build" -j2)
set(b "${WORK_DIR}/build")
foreach(exe consumer_steering consumer_analysis kinosteer_consumer kinosteer_drop_in
            examples/dubins_rrtstar examples/reeds_shepp_world examples/lqr_double_integrator_control)
  run("${b}/${exe}")
endforeach()

# What each component's program loads (ldd: the whole closure of shared libraries).
# (libccd may appear through OMPL itself: libompl needs libode, which needs libccd.)
# check_libs(EXE FORBIDDEN_REGEX REQUIRED_REGEX)
function(check_libs exe forbidden required)
  execute_process(COMMAND ldd "${b}/${exe}" OUTPUT_VARIABLE libs RESULT_VARIABLE rc)
  if(NOT rc EQUAL 0)
    message(FATAL_ERROR "ldd ${exe} failed")
  endif()
  string(REGEX MATCHALL "lib[A-Za-z0-9_+.-]+\\.so[.0-9]*" names "${libs}")
  list(REMOVE_DUPLICATES names)
  string(REPLACE ";" " " names "${names}")
  message(STATUS "${exe} loads: ${names}")
  if(names MATCHES "${forbidden}")
    message(FATAL_ERROR "${exe} must not load ${CMAKE_MATCH_0}: ${names}")
  endif()
  if(NOT names MATCHES "${required}")
    message(FATAL_ERROR "${exe} does not load ${required}: ${names}")
  endif()
endfunction()
set(heavy "libompl|libfcl|libccd|libassimp|libboost|libode|liboctomap|libkinosteer_harness")
check_libs(consumer_steering "${heavy}|libkinosteer_(ompl|collision)" "libkinosteer_steering")
check_libs(consumer_analysis "${heavy}|libkinosteer_(steering|ompl|collision)" "libkinosteer_analysis")
check_libs(examples/dubins_rrtstar "libfcl|libassimp|libkinosteer_(collision|harness)" "libkinosteer_ompl.*libompl|libompl.*libkinosteer_ompl")
check_libs(examples/lqr_double_integrator_control "libfcl|libassimp|libkinosteer_(collision|harness)" "libkinosteer_ompl")
check_libs(examples/reeds_shepp_world "libkinosteer_harness" "libkinosteer_collision")
# Only public headers are installed: no detail/ or harness/ headers, no FastMath.
file(GLOB_RECURSE installed_headers RELATIVE "${prefix}/include" "${prefix}/include/*")
foreach(h IN LISTS installed_headers)
  if(NOT h MATCHES "^kinosteer/(steering|analysis|ompl|collision|plugin)/[A-Za-z0-9]+\\.h$" AND NOT h STREQUAL "kinosteer/Version.h")
    message(FATAL_ERROR "installed header outside the public components: ${h}")
  endif()
endforeach()
file(STRINGS "${prefix}/include/kinosteer/steering/Pose2.h" pose2_includes REGEX "#include")
if(pose2_includes MATCHES "FastMath|detail")
  message(FATAL_ERROR "public Pose2.h includes a private header: ${pose2_includes}")
endif()

# pkg-config: the steering component alone, compiled and linked from its .pc file.
find_program(PKG_CONFIG pkg-config REQUIRED)
set(ENV{PKG_CONFIG_PATH} "${prefix}/${INSTALL_LIBDIR}/pkgconfig")
foreach(pc kinosteer kinosteer-steering kinosteer-analysis kinosteer-ompl kinosteer-collision kinosteer-plugin)
  run(${PKG_CONFIG} --exists --print-errors ${pc})
endforeach()
execute_process(COMMAND ${PKG_CONFIG} --cflags --libs kinosteer-steering OUTPUT_VARIABLE pc_flags
                OUTPUT_STRIP_TRAILING_WHITESPACE RESULT_VARIABLE rc)
# (Flags of OMPL, FCL or assimp, not a path that happens to hold the word, e.g. build-ompl2/.)
if(NOT rc EQUAL 0 OR pc_flags MATCHES "(^| )-l(ompl|fcl|assimp)( |$)|/include/(ompl|fcl|assimp)")
  message(FATAL_ERROR "pkg-config kinosteer-steering: '${pc_flags}'")
endif()
separate_arguments(pc_flags UNIX_COMMAND "${pc_flags}")
set(pc_san "")
if(SANITIZE)
  set(pc_san -fsanitize=address,undefined -DEIGEN_MALLOC_ALREADY_ALIGNED=1)
endif()
run(${CMAKE_CXX_COMPILER} ${pc_san} "${CONSUMER_SOURCE_DIR}/steering_only.cpp" ${pc_flags}
    "-Wl,-rpath,${prefix}/${INSTALL_LIBDIR}" -o "${WORK_DIR}/pc_steering")
run("${WORK_DIR}/pc_steering")
# The installed harness loads the external plugin by name from --plugin-path.
run("${prefix}/bin/kinosteer_benchmark" "${CONSUMER_SOURCE_DIR}/external.cfg" --quiet
    --plugin-path "${WORK_DIR}/build" --output "${WORK_DIR}/external-out")
file(READ "${WORK_DIR}/external-out/external.log" log)
if(NOT log MATCHES "geometric_RRT\\[analytical\\]" OR NOT log MATCHES "system STRING = external_car")
  message(FATAL_ERROR "the external plugin's benchmark log is wrong:\n${log}")
endif()
