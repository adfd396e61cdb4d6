# SPDX-License-Identifier: BSD-3-Clause
# The planner parameter nearest_neighbors, as a user writes it in a config:
#  - Reeds–Shepp (metric): RRT with `ompl` uses OMPL's default (GNAT), RRT* by default and PRM
#    with `steering` use kinosteer::SteeringNearestNeighbors; each run solves;
#  - Dubins (not metric): RRT with `ompl` gets OMPL's approximate SqrtApprox;
#  - a value that is neither is refused with the config's file:line, before planning.
# What each run used is read back from the log through ompl_benchmark_statistics.
#   -DBENCH=exe -DBASE=tiny.cfg -DWORK=dir
file(REMOVE_RECURSE "${WORK}")
file(MAKE_DIRECTORY "${WORK}")
file(READ "${BASE}" base)
string(REGEX REPLACE "\\[planner\\].*" "" base "${base}")
string(REPLACE "run_count = 2" "run_count = 1" base "${base}")

function(bench name system planners expected_rc)
  string(REPLACE "system = dubins" "system = ${system}" text "${base}")
  file(WRITE "${WORK}/${name}.cfg" "${text}[planner]\n${planners}")
  execute_process(COMMAND "${BENCH}" "${WORK}/${name}.cfg" --output "${WORK}/${name}" --quiet --time-limit 1
    RESULT_VARIABLE rc OUTPUT_VARIABLE out ERROR_VARIABLE err)
  if(NOT rc EQUAL expected_rc)
    message(FATAL_ERROR "${name}: exit ${rc}, expected ${expected_rc}\n${out}\n${err}")
  endif()
  set(err "${err}" PARENT_SCOPE)
endfunction()

function(expect_structure name planner structure)
  set(db "${WORK}/${name}.db")
  if(NOT EXISTS "${db}")
    execute_process(COMMAND /usr/bin/ompl_benchmark_statistics "${WORK}/${name}/tiny.log" -d "${db}"
      RESULT_VARIABLE rc OUTPUT_VARIABLE o ERROR_VARIABLE e)
    if(NOT rc EQUAL 0)
      message(FATAL_ERROR "${name}: ompl_benchmark_statistics failed:\n${o}\n${e}")
    endif()
  endif()
  # plannerConfigs.settings holds each planner's parameters as OMPL's log lists them.
  execute_process(COMMAND sqlite3 "${db}"
    "SELECT plannerConfigs.settings FROM plannerConfigs WHERE name = '${planner}'"
    OUTPUT_VARIABLE settings RESULT_VARIABLE rc)
  if(NOT rc EQUAL 0 OR NOT settings MATCHES "(^|[\n;])nearest_neighbors = ${structure}([\n;]|$)")
    message(FATAL_ERROR "${name}: ${planner} should use nearest_neighbors ${structure}; its settings: '${settings}'")
  endif()
  execute_process(COMMAND sqlite3 "${db}"
    "SELECT COUNT(*) FROM runs JOIN plannerConfigs ON runs.plannerid = plannerConfigs.id WHERE plannerConfigs.name = '${planner}' AND runs.solved = 1"
    OUTPUT_VARIABLE solved)
  string(STRIP "${solved}" solved)
  if(NOT solved STREQUAL "1")
    message(FATAL_ERROR "${name}: ${planner} did not solve its run (${solved})")
  endif()
endfunction()

bench(rs reeds_shepp "rrt =\nrrt.nearest_neighbors = ompl\nrrtstar =\nprm =\nprm.nearest_neighbors = steering\n" 0)
expect_structure(rs "geometric_RRT[analytical]" "ompl:GNATNoThreadSafety")
expect_structure(rs "geometric_RRTstar[analytical]" "steering")
expect_structure(rs "geometric_PRM[analytical]" "steering")

bench(dubins dubins "rrt =\nrrt.nearest_neighbors = ompl\n" 0)
expect_structure(dubins "geometric_RRT[analytical]" "ompl:SqrtApprox")

bench(bad reeds_shepp "rrt =\nrrt.nearest_neighbors = kdtree\n" 1)
if(NOT err MATCHES "bad.cfg:[0-9]+: planner rrt: bad value 'kdtree' for nearest_neighbors")
  message(FATAL_ERROR "bad value: unexpected message: ${err}")
endif()
if(EXISTS "${WORK}/bad/tiny.log")
  message(FATAL_ERROR "bad value: a log was written")
endif()
