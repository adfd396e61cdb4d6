# SPDX-License-Identifier: BSD-3-Clause
# kinosteer_benchmark plans the lqr_double_integrator plugin (loaded by name through the
# PluginLoader): both connection modes run, every analytical planner solves every run, the
# log passes ompl_benchmark_statistics, and the sidecar holds the best paths.
#   -DBENCH=exe -DCONFIG=tiny_di.cfg -DWORK=dir
file(REMOVE_RECURSE "${WORK}")
execute_process(COMMAND "${BENCH}" "${CONFIG}" --output "${WORK}" --quiet --jobs 2
                RESULT_VARIABLE rc OUTPUT_VARIABLE out ERROR_VARIABLE err)
if(NOT rc EQUAL 0)
  message(FATAL_ERROR "kinosteer_benchmark failed (${rc}):\n${out}\n${err}")
endif()
function(jq query expected)
  execute_process(COMMAND jq -r "${query}" "${WORK}/summary.json" OUTPUT_VARIABLE got RESULT_VARIABLE rc)
  string(STRIP "${got}" got)
  if(NOT rc EQUAL 0 OR NOT got STREQUAL "${expected}")
    file(READ "${WORK}/summary.json" summary)
    message(FATAL_ERROR "${query}: got '${got}', expected '${expected}'\n${summary}")
  endif()
endfunction()
# rrt and kpiece: control RRT and KPIECE1 sampled; geometric RRT, steered control RRT and
# geometric KPIECE1 analytical.
jq("[.planners[] | select(.mode == \"sampled\") | .name] | join(\",\")" "control_RRT[sampled],control_KPIECE1[sampled]")
jq("[.planners[] | select(.mode == \"analytical\") | .name] | join(\",\")"
   "geometric_RRT[analytical],control_RRT[steered],geometric_KPIECE1[analytical]")
jq("[.planners[] | .runs] | unique | join(\",\")" "2")
jq("[.planners[] | select(.mode == \"analytical\") | .solved == .runs] | all" "true")
# KPIECE1's exact connections reach the goal state itself. Geometric RRT stops at the first
# state within goal_tolerance (0.5): whether that is the goal itself depends on the tree (with
# exact nearest neighbours one of the two runs stops 0.07 m short), so it is checked against
# the tolerance.
jq("[.planners[] | select(.name == \"geometric_KPIECE1[analytical]\") | .median_goal_distance] | unique | join(\",\")" "0")
jq("[.planners[] | select(.name == \"geometric_RRT[analytical]\") | .median_goal_distance <= 0.5] | all" "true")
execute_process(COMMAND /usr/bin/ompl_benchmark_statistics "${WORK}/tiny_di.log" -d "${WORK}/di.db"
                RESULT_VARIABLE rc OUTPUT_VARIABLE out ERROR_VARIABLE err)
execute_process(COMMAND sqlite3 "${WORK}/di.db" "select count(*) from runs" OUTPUT_VARIABLE runs)
string(STRIP "${runs}" runs)
if(NOT rc EQUAL 0 OR NOT runs STREQUAL "10")
  message(FATAL_ERROR "ompl_benchmark_statistics: rc ${rc}, ${runs} runs (expected 10)\n${out}\n${err}")
endif()
file(STRINGS "${WORK}/tiny_di.paths" paths REGEX "^path ")
list(LENGTH paths n)
if(n LESS 3)
  message(FATAL_ERROR "the sidecar holds ${n} paths, expected at least the 3 analytical ones")
endif()
