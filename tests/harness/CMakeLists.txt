# SPDX-License-Identifier: BSD-3-Clause
kinosteer_add_test(harness_IniConfig_test SOURCES IniConfig_test.cpp)
kinosteer_add_test(harness_PlannerConfig_test SOURCES PlannerConfig_test.cpp)
kinosteer_add_test(harness_BenchmarkLog_test SOURCES BenchmarkLog_test.cpp)
kinosteer_add_test(harness_PluginLoader_test SOURCES PluginLoader_test.cpp)
add_dependencies(harness_PluginLoader_test kinosteer_system_dubins kinosteer_system_reeds_shepp)
# The harness in parts: the run record's wire form, the process pool, one run in process.
kinosteer_add_test(harness_RunRecord_test SOURCES RunRecord_test.cpp LABELS harness)
kinosteer_add_test(harness_ProcessPool_test SOURCES ProcessPool_test.cpp LABELS harness)
kinosteer_add_test(harness_RunExecutor_test SOURCES RunExecutor_test.cpp LABELS harness)
add_dependencies(harness_RunExecutor_test kinosteer_system_dubins)
kinosteer_add_test(harness_ResultCollector_test SOURCES ResultCollector_test.cpp LABELS harness)
# All-or-nothing output sets (issue 14): a failing write or rename leaves nothing of the set.
kinosteer_add_test(harness_OutputFiles_test SOURCES OutputFiles_test.cpp LABELS harness)
add_dependencies(harness_ResultCollector_test kinosteer_system_dubins)

# kinosteer_benchmark on bad input: a clear message naming file:line or key, exit 1, no output.
set(_tiny "${CMAKE_CURRENT_SOURCE_DIR}/data/tiny.cfg")
# Extra arguments go to kinosteer_benchmark, but -DNAME=VALUE ones to run_harness_case.cmake.
function(kinosteer_harness_case name from to rc regex)
  set(_extra)
  set(_defines)
  foreach(_a IN LISTS ARGN)
    if(_a MATCHES "^-D")
      list(APPEND _defines "${_a}")
    else()
      list(APPEND _extra "${_a}")
    endif()
  endforeach()
  add_test(NAME harness_bad_${name}
    COMMAND ${CMAKE_COMMAND} -DBENCH=$<TARGET_FILE:kinosteer_benchmark> -DBASE=${_tiny}
      -DWORK=${CMAKE_CURRENT_BINARY_DIR}/bad_${name} "-DFROM=${from}" "-DTO=${to}" -DEXPECT_RC=${rc}
      "-DEXPECT_STDERR=${regex}" "-DEXTRA=${_extra}" ${_defines} -P ${CMAKE_CURRENT_SOURCE_DIR}/run_harness_case.cmake)
  set_tests_properties(harness_bad_${name} PROPERTIES LABELS harness ENVIRONMENT "KINOSTEER_PLUGIN_PATH=${KINOSTEER_BUILD_PLUGIN_DIR}")
endfunction()
if(TARGET kinosteer_benchmark)
  kinosteer_harness_case(unknown_key "goal_tolerance" "goal_tolerence" 1 "case.cfg:14: unknown key 'goal_tolerence' in \\[problem\\] \\(did you mean 'goal_tolerance'\\?\\)")
  kinosteer_harness_case(malformed_number "start.x = -5" "start.x = -5x" 1 "case.cfg.*start.x")
  kinosteer_harness_case(unknown_system "system = dubins" "system = hovercraft" 1 "case.cfg:4: no plugin for system 'hovercraft'")
  kinosteer_harness_case(unknown_planner_strict "kpiece =" "kpeice =" 1 "case.cfg:28: unknown planner 'kpeice' \\(the nearest known planner is 'kpiece'\\)" --strict)
  kinosteer_harness_case(unknown_planner_skipped "kpiece =" "kpeice =" 0 "warning: .*case.cfg:28: unknown planner 'kpeice' \\(the nearest known planner is 'kpiece'\\): skipped" --check)
  kinosteer_harness_case(bad_planner_param "rrt.range = 3" "rrt.rnage = 3" 1 "case.cfg:27: planner rrt has no parameter 'rnage' \\(did you mean 'range'\\?\\)")
  kinosteer_harness_case(bad_planner_value "rrt.range = 3" "rrt.range = abc" 1 "case.cfg:27: planner rrt: bad value 'abc' for range")
  kinosteer_harness_case(wrongly_cased_section "[benchmark]" "[Benchmark]" 1 "case.cfg:20: unknown section \\[Benchmark\\] \\(section names are lower case: \\[benchmark\\]\\)")
  kinosteer_harness_case(two_thresholds "goal_tolerance = 0.1" "goal_tolerance = 0.1\nthreshold = 0.2" 1 "case.cfg:14: goal_tolerance and threshold \\(line 15\\) are the same setting")
  kinosteer_harness_case(unknown_objective "goal_tolerance = 0.1" "goal_tolerance = 0.1\nobjective = shortness" 1 "case.cfg:15: objective = shortness is not one of length, max_min_clearance, mechanical_work")
  kinosteer_harness_case(unknown_sampler "goal_tolerance = 0.1" "goal_tolerance = 0.1\nsampler = clever" 1 "case.cfg:15: sampler = clever is not one of uniform, gaussian")
  kinosteer_harness_case(bad_fraction "goal_tolerance = 0.1" "goal_tolerance = 0.1\nlongest_valid_segment_fraction = 2" 1 "case.cfg:15: longest_valid_segment_fraction = 2 is not a valid value")
  kinosteer_harness_case(unknown_planner_setting "rrt.range = 3" "rrt.range = 3\nproblem.longest_valid_segmnt_fraction = 0.1" 1 "case.cfg:28: unknown planner setting 'problem.longest_valid_segmnt_fraction' \\(did you mean 'problem.longest_valid_segment_fraction'\\?\\)")
  kinosteer_harness_case(bad_statespace "system = dubins" "statespace = dubbins" 1 "case.cfg:4: statespace = dubbins is not one of dubins, dubinssymmetric, reedsshepp .*did you mean 'dubins'")
  kinosteer_harness_case(symmetric_contradicts "system = dubins" "statespace = dubinssymmetric\nsymmetric = 0" 1 "case.cfg:5: symmetric contradicts statespace = dubinssymmetric")
  kinosteer_harness_case(statespace_contradicts "system = dubins" "system = dubins\nstatespace = reedsshepp" 1 "case.cfg:4: system = dubins contradicts statespace = reedsshepp")
  kinosteer_harness_case(bad_save_paths "seed = 3" "seed = 3\nsave_paths = some" 1 "case.cfg:[0-9]+: save_paths = some: use none, all, or shortest")
  kinosteer_harness_case(se3_problem "start.x = -5" "start.x = -5\nstart.z = 0" 1 "case.cfg:9: start.z: SE\\(3\\) problems are not supported")
  kinosteer_harness_case(start_in_collision "start.x = -5" "start.x = 0" 1 "case.cfg:8: the start .* is in collision")
  kinosteer_harness_case(goal_out_of_bounds "goal.x = 5" "goal.x = 50" 1 "case.cfg:11: the goal .* is in collision or outside the volume")
  kinosteer_harness_case(missing_mesh "world.primitives = box 0 -3 1 6; box 0 5 1 2" "world = no_such_world.dae" 1
    "case.cfg:6: world: resource 'no_such_world.dae' not found. searched .* \\(files are looked for in the config's folder, then --resource-path, then KINOSTEER_RESOURCE_PATH\\)")
  kinosteer_harness_case(missing_robot_mesh "robot.footprint = box 1.0 0.5 0.3" "robot = no_such_robot.dae" 1
    "case.cfg:7: robot: resource 'no_such_robot.dae' not found")
  kinosteer_harness_case(bad_footprint_number "robot.footprint = box 1.0 0.5 0.3" "robot.footprint = box 1.0 zz 0.3" 1
    "case.cfg:7: robot.footprint: footprint 'box 1.0 zz 0.3': 'zz' is not a number")
  kinosteer_harness_case(bad_footprint_kind "robot.footprint = box 1.0 0.5 0.3" "robot.footprint = disc 1" 1
    "case.cfg:7: robot.footprint: footprint 'disc 1': unknown kind 'disc' \\(expected box, polygon or mesh\\)")
  kinosteer_harness_case(negative_radius "turningradius = 1.0" "turningradius = -1" 1 "case.cfg:5: key 'turningradius' must be a finite number > 0, got -1")
  kinosteer_harness_case(dynamic_car "system = dubins" "control = dynamic_car" 1 "control = dynamic_car is an OMPL.app system Kinosteer does not support")
  kinosteer_harness_case(bad_mode "seed = 3" "seed = 3\nconnections = sampled,magic" 1 "unknown connection mode 'magic'")
  # Issue 14: values past the documented limits (README, "Limits you can rely on"), names
  # that cannot name files, BOM and NUL bytes, duplicate modes, unwritable output folders.
  kinosteer_harness_case(time_limit_huge "time_limit = 0.5" "time_limit = 1e300" 1 "case.cfg:21: time_limit = 1e300 is out of range: use a number in \\(0, 1000000\\] seconds" --check)
  kinosteer_harness_case(mem_limit_huge "time_limit = 0.5" "time_limit = 0.5\nmem_limit = 2e13" 1 "case.cfg:22: mem_limit = 2e13 is out of range: use a number in \\[0, 10000000\\] MB \\(0: no limit\\)" --check)
  kinosteer_harness_case(run_count_huge "run_count = 2" "run_count = 1000000000" 1 "case.cfg:22: run_count = 1000000000 is out of range: use a whole number in \\[1, 1000000\\]" --check)
  kinosteer_harness_case(run_count_zero "run_count = 2" "run_count = 0" 1 "case.cfg:22: run_count = 0 is out of range: use a whole number in \\[1, 1000000\\]" --check)
  kinosteer_harness_case(box_huge "box 0 5 1 2" "box 0 5 1 1e155" 1 "case.cfg:6: world.primitives: an obstacle reaches out to .*: obstacle coordinates and sizes must be finite with \\|value\\| <= 1e9" --check)
  kinosteer_harness_case(box_not_a_number "box 0 5 1 2" "box 0 5 1 zz" 1 "case.cfg:6: world.primitives:2: .zz. is not a number in .box." --check)
  kinosteer_harness_case(start_huge "start.x = -5" "start.x = -5e10" 1 "case.cfg:8: start.x = -5e10 is out of range: coordinates are finite with \\|value\\| <= 1e9" --check)
  kinosteer_harness_case(nul_byte "seed = 3" "seed = 3" 1 "case.cfg:14: the line holds a NUL byte" --check "-DNUL_AFTER=goal_tolerance = 0.1")
  kinosteer_harness_case(bom_accepted "seed = 3" "seed = 3" 0 ".*" --check -DPREFIX_BOM=1 "-DEXPECT_STDOUT=case.cfg: OK, ")
  kinosteer_harness_case(name_escapes "name = tiny" "name = ../escaped" 1 "case.cfg:3: name = '../escaped' starts with '.'")
  kinosteer_harness_case(name_slash "name = tiny" "name = a/b" 1 "case.cfg:3: name = 'a/b' holds a '/': it names files in the output folder, not a path")
  kinosteer_harness_case(name_empty "name = tiny" "name =" 1 "case.cfg:3: name = '' is empty")
  string(REPEAT "n" 300 _long_name)
  kinosteer_harness_case(name_long "name = tiny" "name = ${_long_name}" 1 "case.cfg:3: name = 'n+' is 300 bytes long: use at most 200")
  kinosteer_harness_case(name_control "name = tiny" "name = a\tb" 1 "case.cfg:3: name = 'a\tb' holds a control character \\(byte 9\\)")
  kinosteer_harness_case(connections_twice "seed = 3" "seed = 3\nconnections = sampled,sampled" 1 "case.cfg:24: connections = sampled,sampled: mode 'sampled' is given twice")
  function(kinosteer_cli_case name rc regex)
    add_test(NAME harness_cli_${name} COMMAND ${CMAKE_COMMAND} "-DCOMMAND=$<TARGET_FILE:kinosteer_benchmark>@@${_tiny}@@--quiet@@${ARGN}"
             -DEXPECT_RC=${rc} "-DEXPECT_STDERR=${regex}" -P ${KINOSTEER_CLI_CHECK})
    set_tests_properties(harness_cli_${name} PROPERTIES LABELS harness ENVIRONMENT "KINOSTEER_PLUGIN_PATH=${KINOSTEER_BUILD_PLUGIN_DIR}")
  endfunction()
  kinosteer_cli_case(time_limit_huge 2 "--time-limit needs a number of seconds in \\(0, 1000000\\], got '1e10'" --time-limit@@1e10)
  kinosteer_cli_case(time_limit_inf 2 "--time-limit needs a number of seconds in \\(0, 1000000\\], got 'inf'" --time-limit@@inf)
  kinosteer_cli_case(run_count_huge 2 "--run-count needs a whole number in \\[1, 1000000\\], got '4294967296'" --run-count@@4294967296)
  kinosteer_cli_case(shard_huge 2 "--shard K/N needs whole numbers 0 <= K < N <= 1000000, got '4294967296/4294967297'" --shard@@4294967296/4294967297)
  kinosteer_cli_case(jobs_huge 2 "--jobs needs a whole number in \\[0, 4096\\], got '4294967296'" --jobs@@4294967296)
  kinosteer_cli_case(output_proc 1 "output folder /proc/x cannot be created" --check@@--output@@/proc/x)
  kinosteer_cli_case(output_is_file 1 "output folder ${_tiny} cannot be created" --check@@--output@@${_tiny})
  # The output folder is found unwritable before planning (a read-only parent; not as root,
  # who writes anywhere), and --check leaves no folder behind.
  add_test(NAME harness_output_folder
    COMMAND ${CMAKE_COMMAND} -DBENCH=$<TARGET_FILE:kinosteer_benchmark> -DCONFIG=${_tiny}
      -DWORK=${CMAKE_CURRENT_BINARY_DIR}/output_folder -P ${CMAKE_CURRENT_SOURCE_DIR}/output_folder.cmake)
  set_tests_properties(harness_output_folder PROPERTIES LABELS harness ENVIRONMENT "KINOSTEER_PLUGIN_PATH=${KINOSTEER_BUILD_PLUGIN_DIR}")
  # The planner parameter nearest_neighbors = steering | ompl in a config, read back from the
  # log: OMPL's GNAT (metric Reeds–Shepp) or SqrtApprox (Dubins), Kinosteer's structure by
  # default; a bad value refused with file:line.
  add_test(NAME harness_nearest_neighbors_parameter
    COMMAND ${CMAKE_COMMAND} -DBENCH=$<TARGET_FILE:kinosteer_benchmark> -DBASE=${_tiny}
      -DWORK=${CMAKE_CURRENT_BINARY_DIR}/nearest_neighbors -P ${CMAKE_CURRENT_SOURCE_DIR}/nearest_neighbors.cmake)
  set_tests_properties(harness_nearest_neighbors_parameter PROPERTIES LABELS harness
    ENVIRONMENT "KINOSTEER_PLUGIN_PATH=${KINOSTEER_BUILD_PLUGIN_DIR}")
  # SIGINT, SIGTERM and SIGHUP to a running benchmark: exit status 128 + the signal, no run's
  # process left, the output folder the run created removed (issue 14).
  foreach(_sig INT TERM HUP)
    add_test(NAME harness_interrupt_sig${_sig}
      COMMAND ${CMAKE_COMMAND} -DBENCH=$<TARGET_FILE:kinosteer_benchmark> -DSIG=${_sig}
        -DWORK=${CMAKE_CURRENT_BINARY_DIR}/interrupt_${_sig} -P ${CMAKE_CURRENT_SOURCE_DIR}/interrupt.cmake)
    set_tests_properties(harness_interrupt_sig${_sig} PROPERTIES LABELS harness TIMEOUT 60
      ENVIRONMENT "KINOSTEER_PLUGIN_PATH=${KINOSTEER_BUILD_PLUGIN_DIR}")
  endforeach()
  # SIGINT at 26 moments of the first 0.2 s, before and while the runs start.
  add_test(NAME harness_interrupt_sweep
    COMMAND ${CMAKE_COMMAND} -DBENCH=$<TARGET_FILE:kinosteer_benchmark> -DSIG=INT -DSWEEP=1
      -DWORK=${CMAKE_CURRENT_BINARY_DIR}/interrupt_sweep -P ${CMAKE_CURRENT_SOURCE_DIR}/interrupt.cmake)
  set_tests_properties(harness_interrupt_sweep PROPERTIES LABELS harness TIMEOUT 180
    ENVIRONMENT "KINOSTEER_PLUGIN_PATH=${KINOSTEER_BUILD_PLUGIN_DIR}")

  add_test(NAME harness_missing_config COMMAND ${CMAKE_COMMAND} -DCOMMAND=$<TARGET_FILE:kinosteer_benchmark>@@/nonexistent/x.cfg
           -DEXPECT_RC=1 "-DEXPECT_STDERR=/nonexistent/x.cfg: cannot open config file" -P ${KINOSTEER_CLI_CHECK})
  add_test(NAME harness_bad_shard COMMAND ${CMAKE_COMMAND} -DCOMMAND=$<TARGET_FILE:kinosteer_benchmark>@@${_tiny}@@--shard@@3/2
           -DEXPECT_RC=2 "-DEXPECT_STDERR=--shard K/N needs whole numbers 0 <= K < N <= 1000000, got .3/2." -P ${KINOSTEER_CLI_CHECK})

  # The listings the README offers.
  add_test(NAME harness_list_systems COMMAND ${CMAKE_COMMAND} -DCOMMAND=$<TARGET_FILE:kinosteer_benchmark>@@--list-systems
           -DEXPECT_RC=0 "-DEXPECT_STDOUT=dubins\t.*lqr_double_integrator\t.*reeds_shepp\t.*se2\t.*unicycle_sinusoid\t"
           -P ${KINOSTEER_CLI_CHECK})
  add_test(NAME harness_list_keys COMMAND ${CMAKE_COMMAND} -DCOMMAND=$<TARGET_FILE:kinosteer_benchmark>@@--list-keys@@dubins
           -DEXPECT_RC=0 "-DEXPECT_STDOUT=turningradius\t.*symmetric\t" -P ${KINOSTEER_CLI_CHECK})
  # The defaults shown come from the same table as kinosteer_analyze steer's (SystemDefaults.h).
  add_test(NAME harness_list_keys_defaults COMMAND ${CMAKE_COMMAND} -DCOMMAND=$<TARGET_FILE:kinosteer_benchmark>@@--list-keys@@lqr_double_integrator
           -DEXPECT_RC=0 "-DEXPECT_STDOUT=a_max\t[^\n]*[(]default 1[)]\n  v_max\t[^\n]*[(]default 2[)]" -P ${KINOSTEER_CLI_CHECK})
  set_tests_properties(harness_list_keys_defaults PROPERTIES LABELS harness
    ENVIRONMENT "KINOSTEER_PLUGIN_PATH=${KINOSTEER_BUILD_PLUGIN_DIR}")
  add_test(NAME harness_list_keys_unknown COMMAND ${CMAKE_COMMAND} -DCOMMAND=$<TARGET_FILE:kinosteer_benchmark>@@--list-keys@@hovercraft
           -DEXPECT_RC=1 "-DEXPECT_STDERR=hovercraft" -P ${KINOSTEER_CLI_CHECK})
  add_test(NAME harness_list_planners COMMAND ${CMAKE_COMMAND} -DCOMMAND=$<TARGET_FILE:kinosteer_benchmark>@@--list-planners
           -DEXPECT_RC=0 "-DEXPECT_STDOUT=bitrrt \\(not in OMPL.app\\)\tgeometric_BiTRRT\\[analytical\\] \\(needs symmetric distance\\)"
           -P ${KINOSTEER_CLI_CHECK})
  set_tests_properties(harness_list_systems harness_list_keys harness_list_keys_unknown harness_list_planners PROPERTIES
    LABELS harness ENVIRONMENT "KINOSTEER_PLUGIN_PATH=${KINOSTEER_BUILD_PLUGIN_DIR}")

  # A real run: the log goes through ompl_benchmark_statistics, shards merge into the same
  # database as one run, and the report renders in headless Chromium.
  add_test(NAME harness_end_to_end
    COMMAND ${CMAKE_COMMAND} -DBENCH=$<TARGET_FILE:kinosteer_benchmark> -DCONFIG=${_tiny}
      -DWORK=${CMAKE_CURRENT_BINARY_DIR}/e2e -P ${CMAKE_CURRENT_SOURCE_DIR}/end_to_end.cmake)
  set_tests_properties(harness_end_to_end PROPERTIES LABELS harness TIMEOUT 600
    ENVIRONMENT "KINOSTEER_PLUGIN_PATH=${KINOSTEER_BUILD_PLUGIN_DIR}")
endif()

# ---- The log reader, the drawing sidecar, kinosteer_report and the double-integrator plugin.
kinosteer_add_test(harness_BenchmarkLogReader_test SOURCES BenchmarkLogReader_test.cpp LABELS harness)
# The report's charts and figures on synthetic experiments (Svg.h, Report.h).
kinosteer_add_test(harness_Report_test SOURCES Report_test.cpp LABELS harness)
kinosteer_add_test(harness_FuzzRegressions_test SOURCES FuzzRegressions_test.cpp LABELS harness)  # what tests/fuzz found
kinosteer_add_test(harness_LogMerge_test SOURCES LogMerge_test.cpp LABELS harness)
kinosteer_add_test(harness_ConsoleSidecar_test SOURCES ConsoleSidecar_test.cpp LABELS harness)
kinosteer_add_test(harness_LqrDoubleIntegratorPlugin_test SOURCES LqrDoubleIntegratorPlugin_test.cpp LABELS harness)
add_dependencies(harness_LqrDoubleIntegratorPlugin_test kinosteer_system_lqr_double_integrator)
add_executable(harness_log_roundtrip log_roundtrip.cpp)
target_link_libraries(harness_log_roundtrip PRIVATE kinosteer_harness)
if(TARGET kinosteer_benchmark AND TARGET kinosteer_report)
  set(_tiny_run "${CMAKE_CURRENT_SOURCE_DIR}/data/tiny_run.log")
  # kinosteer_report on bad input: a clear message naming file:line, exit 1, no output.
  function(kinosteer_report_case name rc regex)
    add_test(NAME harness_report_bad_${name}
      COMMAND ${CMAKE_COMMAND} -DREPORT=$<TARGET_FILE:kinosteer_report> -DLOG=${_tiny_run}
        -DWORK=${CMAKE_CURRENT_BINARY_DIR}/report_bad_${name} -DEXPECT_RC=${rc} "-DEXPECT_STDERR=${regex}" ${ARGN}
        -P ${CMAKE_CURRENT_SOURCE_DIR}/run_report_case.cmake)
    set_tests_properties(harness_report_bad_${name} PROPERTIES LABELS harness)
  endfunction()
  kinosteer_report_case(no_logs 2 "kinosteer_report: no benchmark log given" "-DARGS=")
  kinosteer_report_case(unknown_option 2 "unknown option --colour" "-DARGS=--colour")
  kinosteer_report_case(missing_log 1 "/nonexistent/x.log: cannot open benchmark log: No such file"
    "-DARGS=/nonexistent/x.log")
  kinosteer_report_case(one_of_two_missing 1 "/nonexistent/y.log: cannot open benchmark log"
    "-DARGS=${_tiny_run}@@/nonexistent/y.log")
  kinosteer_report_case(malformed_count 1 "case.log:2: expected 'Experiment …', got 'Experimen tiny'"
    "-DFROM=Experiment tiny" "-DTO=Experimen tiny")
  kinosteer_report_case(malformed_run 1 "case.log:[0-9]+: expected [0-9]+ run values each followed by '; ', got '.*; '"
    -DDROP_RUN_VALUE=1)
  kinosteer_report_case(missing_planner_end 1 "case.log:[0-9]+: expected '.' ending planner control_RRT\\[sampled\\], got 'control_KPIECE1\\[sampled\\]'"
    "-DFROM=\n.\n" "-DTO=\n")
  kinosteer_report_case(truncated 1 "case.log:[0-9]+: expected .*, got the end of the file" -DTRUNCATE=1500)
  kinosteer_report_case(malformed_sidecar 1 "case.paths:2: expected 'bounds XMIN YMIN XMAX YMAX', got 'bounds -8 -7 8'"
    "-DPATHS_FROM=bounds -8 -7 8 7" "-DPATHS_TO=bounds -8 -7 8")

  # Every tool's final write all or nothing: report.html a folder fails the whole set (issue 14).
  add_test(NAME harness_output_sets
    COMMAND ${CMAKE_COMMAND} -DBENCH=$<TARGET_FILE:kinosteer_benchmark> -DREPORT=$<TARGET_FILE:kinosteer_report>
      -DCONFIG=${_tiny} -DWORK=${CMAKE_CURRENT_BINARY_DIR}/output_sets -P ${CMAKE_CURRENT_SOURCE_DIR}/output_sets.cmake)
  set_tests_properties(harness_output_sets PROPERTIES LABELS harness TIMEOUT 60
    ENVIRONMENT "KINOSTEER_PLUGIN_PATH=${KINOSTEER_BUILD_PLUGIN_DIR}")

  # --merge on real shards: the merged console sidecar is the unsharded run's byte for byte.
  add_test(NAME harness_console_merge
    COMMAND ${CMAKE_COMMAND} -DBENCH=$<TARGET_FILE:kinosteer_benchmark> -DREPORT=$<TARGET_FILE:kinosteer_report>
      -DCONFIG=${_tiny} -DWORK=${CMAKE_CURRENT_BINARY_DIR}/console_merge -P ${CMAKE_CURRENT_SOURCE_DIR}/console_merge.cmake)
  set_tests_properties(harness_console_merge PROPERTIES LABELS harness TIMEOUT 120
    ENVIRONMENT "KINOSTEER_PLUGIN_PATH=${KINOSTEER_BUILD_PLUGIN_DIR}")

  # kinosteer_report on real runs: round trip, exact rebuild, comparison, Chromium.
  add_test(NAME harness_report_end_to_end
    COMMAND ${CMAKE_COMMAND} -DBENCH=$<TARGET_FILE:kinosteer_benchmark> -DREPORT=$<TARGET_FILE:kinosteer_report>
      -DROUNDTRIP=$<TARGET_FILE:harness_log_roundtrip> -DCONFIG=${_tiny} -DFIXTURES=${CMAKE_CURRENT_SOURCE_DIR}/data
      -DWORK=${CMAKE_CURRENT_BINARY_DIR}/report_e2e -P ${CMAKE_CURRENT_SOURCE_DIR}/report_end_to_end.cmake)
  set_tests_properties(harness_report_end_to_end PROPERTIES LABELS harness TIMEOUT 600
    ENVIRONMENT "KINOSTEER_PLUGIN_PATH=${KINOSTEER_BUILD_PLUGIN_DIR}")

  # OMPL.app's config semantics end to end, and the log properties OMPL's Benchmark records.
  add_test(NAME harness_omplapp_semantics
    COMMAND ${CMAKE_COMMAND} -DBENCH=$<TARGET_FILE:kinosteer_benchmark>
      -DCONFIG=${CMAKE_CURRENT_SOURCE_DIR}/data/omplapp_semantics.cfg -DTINY=${_tiny}
      -DWORK=${CMAKE_CURRENT_BINARY_DIR}/semantics/case -P ${CMAKE_CURRENT_SOURCE_DIR}/omplapp_semantics.cmake)
  set_tests_properties(harness_omplapp_semantics PROPERTIES LABELS harness TIMEOUT 600
    ENVIRONMENT "KINOSTEER_PLUGIN_PATH=${KINOSTEER_BUILD_PLUGIN_DIR};KINOSTEER_RESOURCE_PATH=${KINOSTEER_SHARED_DATA}/omplapp")

  # The double integrator planned by the harness: both modes run, analytical ones solve.
  add_test(NAME harness_double_integrator
    COMMAND ${CMAKE_COMMAND} -DBENCH=$<TARGET_FILE:kinosteer_benchmark>
      -DCONFIG=${CMAKE_CURRENT_SOURCE_DIR}/data/tiny_di.cfg -DWORK=${CMAKE_CURRENT_BINARY_DIR}/di
      -P ${CMAKE_CURRENT_SOURCE_DIR}/double_integrator.cmake)
  set_tests_properties(harness_double_integrator PROPERTIES LABELS harness TIMEOUT 300
    ENVIRONMENT "KINOSTEER_PLUGIN_PATH=${KINOSTEER_BUILD_PLUGIN_DIR}")
endif()

# Sanitizer builds do not enforce mem_limit: ASan's shadow memory and quarantine stay
# resident, so resident memory no longer measures the planner (kEnforceMemoryLimit in
# src/harness/ProblemBuilder.h).
if(TARGET kinosteer_benchmark AND NOT KINOSTEER_SANITIZE)
  add_test(NAME harness_memory_limit_recorded
    COMMAND ${CMAKE_COMMAND} -DBENCH=$<TARGET_FILE:kinosteer_benchmark> -DBASE=${_tiny}
      -DWORK=${CMAKE_CURRENT_BINARY_DIR}/memory_limit -P ${CMAKE_CURRENT_SOURCE_DIR}/memory_limit.cmake)
  set_tests_properties(harness_memory_limit_recorded PROPERTIES LABELS harness
    ENVIRONMENT "KINOSTEER_PLUGIN_PATH=${KINOSTEER_BUILD_PLUGIN_DIR}")
endif()

# The planner matrix: every planner name × every system, short runs of an easy problem: each
# variant solves, or is refused with its reason; no run crashes (but the documented OMPL
# defects, which must abort as documented).
find_package(Python3 COMPONENTS Interpreter)
if(TARGET kinosteer_benchmark AND Python3_Interpreter_FOUND)
  foreach(_system se2 dubins dubins_symmetric reeds_shepp unicycle_sinusoid lqr_double_integrator)
    add_test(NAME harness_planner_matrix_${_system}
      COMMAND ${Python3_EXECUTABLE} ${CMAKE_CURRENT_SOURCE_DIR}/planner_matrix.py $<TARGET_FILE:kinosteer_benchmark>
        ${_system} ${CMAKE_CURRENT_BINARY_DIR}/matrix)
    set_tests_properties(harness_planner_matrix_${_system} PROPERTIES LABELS "harness;matrix" TIMEOUT 900
      ENVIRONMENT "KINOSTEER_PLUGIN_PATH=${KINOSTEER_BUILD_PLUGIN_DIR}")
  endforeach()
endif()
