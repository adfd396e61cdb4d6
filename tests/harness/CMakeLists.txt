kinosteer_add_test(harness_IniConfig_test SOURCES IniConfig_test.cpp)
kinosteer_add_test(harness_BenchmarkLog_test SOURCES BenchmarkLog_test.cpp)
kinosteer_add_test(harness_PluginLoader_test SOURCES PluginLoader_test.cpp)
add_dependencies(harness_PluginLoader_test kinosteer_system_dubins kinosteer_system_reeds_shepp)

# kinosteer_benchmark on bad input: a clear message naming file:line or key, exit 1, no output.
set(_tiny "${CMAKE_CURRENT_SOURCE_DIR}/data/tiny.cfg")
function(kinosteer_harness_case name from to rc regex)
  add_test(NAME harness_bad_${name}
    COMMAND ${CMAKE_COMMAND} -DBENCH=$<TARGET_FILE:kinosteer_benchmark> -DBASE=${_tiny}
      -DWORK=${CMAKE_CURRENT_BINARY_DIR}/bad_${name} "-DFROM=${from}" "-DTO=${to}" -DEXPECT_RC=${rc}
      "-DEXPECT_STDERR=${regex}" -P ${CMAKE_CURRENT_SOURCE_DIR}/run_harness_case.cmake)
  set_tests_properties(harness_bad_${name} PROPERTIES LABELS harness ENVIRONMENT "KINOSTEER_PLUGIN_PATH=${KINOSTEER_BUILD_PLUGIN_DIR}")
endfunction()
if(TARGET kinosteer_benchmark)
  kinosteer_harness_case(unknown_key "goal_tolerance" "goal_tolerence" 1 "case.cfg:14: unknown key 'goal_tolerence' in \\[problem\\] \\(did you mean 'goal_tolerance'\\?\\)")
  kinosteer_harness_case(malformed_number "start.x = -5" "start.x = -5x" 1 "case.cfg.*start.x")
  kinosteer_harness_case(unknown_system "system = dubins" "system = hovercraft" 1 "case.cfg:4: no plugin for system 'hovercraft'")
  kinosteer_harness_case(unknown_planner "kpiece =" "kpeice =" 1 "case.cfg:28: unknown planner 'kpeice' \\(did you mean 'kpiece'\\?\\)")
  kinosteer_harness_case(bad_planner_param "rrt.range = 3" "rrt.rnage = 3" 1 "planner rrt has no parameter 'rnage'")
  kinosteer_harness_case(start_in_collision "start.x = -5" "start.x = 0" 1 "case.cfg:8: the start .* is in collision")
  kinosteer_harness_case(goal_out_of_bounds "goal.x = 5" "goal.x = 50" 1 "case.cfg:11: the goal .* is in collision or outside the volume")
  kinosteer_harness_case(missing_mesh "world.primitives = box 0 -3 1 6; box 0 5 1 2" "world = no_such_world.dae" 1 "no_such_world.dae")
  kinosteer_harness_case(negative_radius "turningradius = 1.0" "turningradius = -1" 1 "case.cfg:5: key 'turningradius' must be > 0")
  kinosteer_harness_case(dynamic_car "system = dubins" "control = dynamic_car" 1 "control = dynamic_car is an OMPL.app system Kinosteer does not support")
  kinosteer_harness_case(bad_mode "seed = 3" "seed = 3\nconnections = sampled,magic" 1 "unknown connection mode 'magic'")
  add_test(NAME harness_missing_config COMMAND ${CMAKE_COMMAND} -DCOMMAND=$<TARGET_FILE:kinosteer_benchmark>@@/nonexistent/x.cfg
           -DEXPECT_RC=1 "-DEXPECT_STDERR=/nonexistent/x.cfg: cannot open config file" -P ${KINOSTEER_CLI_CHECK})
  add_test(NAME harness_bad_shard COMMAND ${CMAKE_COMMAND} -DCOMMAND=$<TARGET_FILE:kinosteer_benchmark>@@${_tiny}@@--shard@@3/2
           -DEXPECT_RC=2 "-DEXPECT_STDERR=--shard K/N needs 0 <= K < N" -P ${KINOSTEER_CLI_CHECK})

  # A real run: the log goes through ompl_benchmark_statistics, shards merge into the same
  # database as one run, and the report renders in headless Chromium.
  add_test(NAME harness_end_to_end
    COMMAND ${CMAKE_COMMAND} -DBENCH=$<TARGET_FILE:kinosteer_benchmark> -DCONFIG=${_tiny}
      -DWORK=${CMAKE_CURRENT_BINARY_DIR}/e2e -P ${CMAKE_CURRENT_SOURCE_DIR}/end_to_end.cmake)
  set_tests_properties(harness_end_to_end PROPERTIES LABELS harness TIMEOUT 600
    ENVIRONMENT "KINOSTEER_PLUGIN_PATH=${KINOSTEER_BUILD_PLUGIN_DIR}")
endif()
