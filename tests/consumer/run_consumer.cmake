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
  list(APPEND extra "-DCMAKE_CXX_FLAGS=-fsanitize=address,undefined" "-DCMAKE_EXE_LINKER_FLAGS=-fsanitize=address,undefined")
endif()
run(${CMAKE_COMMAND} -S "${CONSUMER_SOURCE_DIR}" -B "${WORK_DIR}/build"
    "-DCMAKE_PREFIX_PATH=${prefix}" "-DCMAKE_BUILD_TYPE=${CMAKE_BUILD_TYPE}" ${extra})
run(${CMAKE_COMMAND} --build "${WORK_DIR}/build")
run("${WORK_DIR}/build/kinosteer_consumer")
run("${WORK_DIR}/build/kinosteer_drop_in")
# The installed harness loads the external plugin by name from --plugin-path.
run("${prefix}/bin/kinosteer_benchmark" "${CONSUMER_SOURCE_DIR}/external.cfg" --quiet
    --plugin-path "${WORK_DIR}/build" --output "${WORK_DIR}/external-out")
file(READ "${WORK_DIR}/external-out/external.log" log)
if(NOT log MATCHES "geometric_RRT\\[analytical\\]" OR NOT log MATCHES "system STRING = external_car")
  message(FATAL_ERROR "the external plugin's benchmark log is wrong:\n${log}")
endif()
