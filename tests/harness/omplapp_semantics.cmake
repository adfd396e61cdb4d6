# SPDX-License-Identifier: BSD-3-Clause
# kinosteer_benchmark follows OMPL.app's config semantics (data/omplapp_semantics.cfg); the
# log carries what OMPL's Benchmark records, and control costs are in the geometric unit.
#   -DBENCH=kinosteer_benchmark -DCONFIG=omplapp_semantics.cfg -DTINY=tiny.cfg -DWORK=dir
file(REMOVE_RECURSE "${WORK}")
file(MAKE_DIRECTORY "${WORK}")
# The config is copied: its [benchmark] output folder is relative to the config's folder.
configure_file("${CONFIG}" "${WORK}/semantics.cfg" COPYONLY)
execute_process(COMMAND "${BENCH}" "${WORK}/semantics.cfg" --quiet --jobs 2
  WORKING_DIRECTORY "${WORK}/.." RESULT_VARIABLE rc OUTPUT_VARIABLE out ERROR_VARIABLE err)
if(NOT rc EQUAL 0)
  message(FATAL_ERROR "kinosteer_benchmark failed (${rc}):\n${out}\n${err}")
endif()
foreach(w "semantics.cfg:42: unknown planner 'aps' \\(the nearest known planner is 'anytimepathshortening'\\): skipped"
          "statespace = reedsshepp is OMPL.app's geometric SE\\(2\\) problem: planned as the reeds_shepp system")
  if(NOT err MATCHES "${w}")
    message(FATAL_ERROR "expected the warning '${w}':\n${err}")
  endif()
endforeach()
set(log "${WORK}/results/semantics.log")
if(NOT EXISTS "${log}")
  message(FATAL_ERROR "no log at ${log} (output is relative to the config's folder):\n${out}")
endif()
execute_process(COMMAND /usr/bin/ompl_benchmark_statistics "${log}" -d "${WORK}/s.db" RESULT_VARIABLE rc ERROR_VARIABLE e2)
if(NOT rc EQUAL 0)
  message(FATAL_ERROR "ompl_benchmark_statistics failed:\n${e2}")
endif()
function(sql query expected)
  execute_process(COMMAND sqlite3 "${WORK}/s.db" "${query}" OUTPUT_VARIABLE got RESULT_VARIABLE rc)
  string(STRIP "${got}" got)
  string(REPLACE "\n" ";" got "${got}")
  if(NOT rc EQUAL 0 OR NOT got STREQUAL "${expected}")
    message(FATAL_ERROR "${query}:\n got '${got}'\n expected '${expected}'")
  endif()
endfunction()
# Instances: rrtconnect.range=50 before its line makes one, rrtconnect= a second (range 100);
# rrtstar renamed; kpiece with the obstacle-based sampler; aps skipped.
sql("select name from plannerConfigs order by id"
    "geometric_RRTConnect[analytical];geometric_RRTConnect#2[analytical];geometric_RRT*prune[analytical];geometric_KPIECE1[analytical]")
sql("select count(*) from plannerConfigs where name = 'geometric_RRTConnect[analytical]' and settings like '%range = 50%'" "1")
sql("select count(*) from plannerConfigs where name like 'geometric_RRTConnect#2%' and settings like '%range = 100%'" "1")
sql("select count(*) from plannerConfigs where settings like '%longest_valid_segment_fraction = 0.05%'" "1")
sql("select count(*) from plannerConfigs where settings like '%longest_valid_segment_fraction = 0.02%'" "3")
sql("select count(*) from plannerConfigs where name like '%KPIECE1%' and settings like '%valid state sampler = obstacle_based%'" "1")
sql("select system from experiments" "reeds_shepp")
sql("select statespace from experiments" "reedsshepp")
sql("select goalthreshold from experiments" "0.5")
sql("select count(*) from experiments where length(cpuinfo) > 0" "1")
sql("select count(*) from runs" "8")
sql("select count(*) from runs where crashed = 1" "0")
# OMPL's Benchmark properties, typed as OMPL types them; simplification is on.
foreach(col memory solution_length solution_smoothness solution_clearance solution_segments correct_solution
            correct_solution_strict simplification_time simplified_solution_length simplified_correct_solution
            graph_states graph_motions valid_segment_fraction solution_difference approximate_solution status)
  execute_process(COMMAND sqlite3 "${WORK}/s.db" "select count(*) from pragma_table_info('runs') where name = '${col}'"
    OUTPUT_VARIABLE has)
  string(STRIP "${has}" has)
  if(NOT has STREQUAL "1")
    message(FATAL_ERROR "the runs table has no column ${col}")
  endif()
endforeach()
sql("select count(*) from runs where solved = 1 and (solution_length is null or correct_solution != 1 or memory is null)" "0")
sql("select count(*) from runs where solved = 1 and simplified_solution_length > solution_length + 1e-9" "0")
# RRT*'s own progress properties beside the best cost.
sql("select count(*) from pragma_table_info('progress') where name in ('iterations', 'best_cost')" "2")
# save_paths = shortest: one file for each planner that solved, OMPL's printAsMatrix rows (x y yaw).
file(GLOB paths "${WORK}/results/semantics_*.path")
execute_process(COMMAND sqlite3 "${WORK}/s.db" "select count(distinct plannerid) from runs where solved = 1" OUTPUT_VARIABLE solvers)
string(STRIP "${solvers}" solvers)
list(LENGTH paths npaths)
if(NOT npaths EQUAL solvers)
  message(FATAL_ERROR "${npaths} path files for ${solvers} planners that solved: ${paths}")
endif()
foreach(p IN LISTS paths)
  file(STRINGS "${p}" rows)
  list(GET rows 0 first)
  if(NOT first MATCHES "^-?[0-9.e+-]+ -?[0-9.e+-]+ -?[0-9.e+-]+ *$")
    message(FATAL_ERROR "${p}: '${first}' is not an 'x y yaw' row")
  endif()
endforeach()

# Control planners: their cost is in the geometric unit (metres of path for a car), taken
# along the propagated states, and so is their best-cost progress.
file(READ "${TINY}" tiny)
string(REPLACE "[planner]" "[planner]\nsst =" tiny "${tiny}")
string(REPLACE "run_count = 2" "run_count = 2\nconnections = sampled, analytical\nsave_paths = all" tiny "${tiny}")
file(WRITE "${WORK}/tiny.cfg" "${tiny}")
execute_process(COMMAND "${BENCH}" "${WORK}/tiny.cfg" --output "${WORK}/tiny" --quiet --jobs 2 --time-limit 1
  RESULT_VARIABLE rc OUTPUT_VARIABLE out ERROR_VARIABLE err)
if(NOT rc EQUAL 0)
  message(FATAL_ERROR "kinosteer_benchmark failed on the control case (${rc}):\n${out}\n${err}")
endif()
file(REMOVE "${WORK}/s.db")
execute_process(COMMAND /usr/bin/ompl_benchmark_statistics "${WORK}/tiny/tiny.log" -d "${WORK}/s.db" RESULT_VARIABLE rc)
set(control "from runs r join plannerConfigs p on r.plannerid = p.id where p.name like 'control_%' and r.solved = 1")
execute_process(COMMAND sqlite3 "${WORK}/s.db" "select count(*) ${control}" OUTPUT_VARIABLE solved)
string(STRIP "${solved}" solved)
if(solved LESS 1)
  message(FATAL_ERROR "no control planner solved the tiny problem:\n${err}")
endif()
# save_paths = all: one file for every solved run.
execute_process(COMMAND sqlite3 "${WORK}/s.db" "select count(*) from runs where solved = 1" OUTPUT_VARIABLE all)
string(STRIP "${all}" all)
file(GLOB paths "${WORK}/tiny/tiny_*.path")
list(LENGTH paths npaths)
if(NOT npaths EQUAL all)
  message(FATAL_ERROR "${npaths} path files for ${all} solved runs")
endif()
# The Dubins distance between consecutive propagation steps is the arc driven (0.1 s steps at
# 1 m/s are optimal paths); the workspace length sums the chords of those arcs, shorter by at
# most 1 - sin(0.05)/0.05 = 4.2e-4 of it on the tightest turn (rho = 1).
sql("select count(*) ${control} and (r.cost < r.path_length - 1e-9 or r.cost > r.path_length * 1.00043)" "0")
sql("select count(*) from progress g join runs r on g.runid = r.id join plannerConfigs p on r.plannerid = p.id
     where p.name like 'control_%' and r.solved = 1 and g.best_cost = 0" "0")
# The skipped name is in the report too (and in the log's setup block).
file(READ "${WORK}/results/report.html" html)
file(READ "${log}" logtext)
if(NOT html MATCHES "unknown planner &#39;aps&#39;|unknown planner 'aps'" OR NOT logtext MATCHES "warning: [^\n]*unknown planner 'aps'")
  message(FATAL_ERROR "the skipped planner is not named in the report and the log")
endif()

# The other objectives, samplers and planner-context settings the README offers: each runs
# (no crash) and is recorded. One config a objective; the samplers on one kpiece instance each.
foreach(objective max_min_clearance mechanical_work length)
  file(READ "${TINY}" base)
  string(REPLACE "goal_tolerance = 0.1" "goal_tolerance = 0.1\nobjective = ${objective}\nvalid_segment_count_factor = 2\nprojection.cellsize_factor = 2" base "${base}")
  if(objective STREQUAL "length")
    string(REPLACE "goal_tolerance = 0.1" "goal_tolerance = 0.1\nsolution_length = 1000" base "${base}")
  endif()
  string(REPLACE "run_count = 2" "run_count = 1\nconnections = analytical" base "${base}")
  string(REGEX REPLACE "\\[planner\\].*" "[planner]\n" base "${base}")
  foreach(sampler uniform gaussian obstacle_based max_clearance bridge_test)
    string(APPEND base "rrtstar =\nrrtstar.name = RRTstar_${sampler}\nproblem.sampler = ${sampler}\n")
  endforeach()
  file(WRITE "${WORK}/obj_${objective}.cfg" "${base}")
  execute_process(COMMAND "${BENCH}" "${WORK}/obj_${objective}.cfg" --output "${WORK}/obj_${objective}" --quiet --jobs 2
    RESULT_VARIABLE rc OUTPUT_VARIABLE out ERROR_VARIABLE err)
  if(NOT rc EQUAL 0)
    message(FATAL_ERROR "objective = ${objective} failed (${rc}):\n${out}\n${err}")
  endif()
  file(REMOVE "${WORK}/s.db")
  execute_process(COMMAND /usr/bin/ompl_benchmark_statistics "${WORK}/obj_${objective}/tiny.log" -d "${WORK}/s.db" RESULT_VARIABLE rc)
  sql("select objective from experiments" "${objective}")
  sql("select count(*) from runs where crashed = 1" "0")
  sql("select count(*) from runs" "5")
  sql("select count(*) from plannerConfigs where settings like '%valid_segment_count_factor = 2%'" "5")
  foreach(sampler uniform gaussian obstacle_based max_clearance bridge_test)
    sql("select count(*) from plannerConfigs where name = 'geometric_RRTstar_${sampler}[analytical]' and settings like '%valid state sampler = ${sampler}%'" "1")
  endforeach()
endforeach()
