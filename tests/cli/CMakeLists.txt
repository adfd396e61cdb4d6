# SPDX-License-Identifier: BSD-3-Clause
# kinosteer_cli_test(NAME RC STDOUT_REGEX STDERR_REGEX ARGS...): runs kinosteer_analyze ARGS.
set(KINOSTEER_CLI_CHECK "${CMAKE_CURRENT_SOURCE_DIR}/check_command.cmake" CACHE INTERNAL "")
function(kinosteer_cli_test name rc stdout stderr)
  set(cmd "$<TARGET_FILE:kinosteer_analyze>")
  foreach(a IN LISTS ARGN)
    string(APPEND cmd "@@${a}")
  endforeach()
  set(defs -DEXPECT_RC=${rc})
  if(NOT stdout STREQUAL "")
    list(APPEND defs "-DEXPECT_STDOUT=${stdout}")
  endif()
  if(NOT stderr STREQUAL "")
    list(APPEND defs "-DEXPECT_STDERR=${stderr}")
  endif()
  add_test(NAME cli_${name} COMMAND ${CMAKE_COMMAND} "-DCOMMAND=${cmd}" ${defs} -DREJECT_STDOUT=nan|inf
           -P ${KINOSTEER_CLI_CHECK})
  set_tests_properties(cli_${name} PROPERTIES LABELS cli)
endfunction()

if(TARGET kinosteer_analyze)
  kinosteer_cli_test(steer_rs_short_straight 0
    "\"word\":\"S\\+\",\"cost\":0.01(0000000000000[0-9]*)?,.*\"end_error\":0" ""
    steer --system reeds_shepp --from 0,0,0 --to 0.01,0,0 --json)
  kinosteer_cli_test(steer_dubins_lsr 0 "\"word\":\"L\\+S\\+R\\+\",\"cost\":4.14159265358979" ""
    steer --system dubins --from 0,0,0 --to 2,3,0 --json)
  kinosteer_cli_test(steer_dubins_text 0 "word L\\+S\\+R\\+.*candidate 5" ""
    steer --system dubins --from 0,0,0 --to 2,3,0 --all)
  kinosteer_cli_test(steer_rs_radius_scales 0 "\"turning_radius\":2,.*\"cost\":8.28318530717958" ""
    steer --system reeds_shepp --from 0,0,0 --to 4,6,0 --radius 2 --json)
  kinosteer_cli_test(steer_rs_weighted 0 "\"cusps\":0" ""
    steer --system reeds_shepp --from 0,0,0 --to -1,1,-1.5707963267948966 --reverse-weight 5 --cusp-cost 3 --json)
  kinosteer_cli_test(steer_nan_pose 2 "" "--from item 2: 'nan' is not finite"
    steer --system dubins --from 0,0,nan --to 2,3,0)
  kinosteer_cli_test(steer_short_pose 2 "" "--to needs X,Y,THETA"
    steer --system dubins --from 0,0,0 --to 2,3)
  kinosteer_cli_test(steer_unknown_system 2 "" "unknown system 'car'"
    steer --system car --from 0,0,0 --to 1,1,1)
  kinosteer_cli_test(steer_bad_radius 2 "" "--radius must be > 0"
    steer --system dubins --from 0,0,0 --to 2,3,0 --radius -1)
  kinosteer_cli_test(steer_zero_radius 2 "" "--radius must be > 0"
    steer --system reeds_shepp --from 0,0,0 --to 2,3,0 --radius 0)
  # A radius of 1e200 gave an empty path 3.6 m short of the goal with exit status 0.
  kinosteer_cli_test(steer_huge_radius 1 "" "dubins: the computed path misses the goal by 3.60555 \\(position only, turning radius 1e\\+200\\)"
    steer --system dubins --from 0,0,0 --to 2,3,0 --radius 1e200)
  kinosteer_cli_test(steer_rs_huge_radius 1 "" "reeds_shepp: the computed path misses the goal"
    steer --system reeds_shepp --from 0,0,0 --to 2,3,0 --radius 1e200)
  kinosteer_cli_test(steer_unknown_option 2 "" "unknown option --speed"
    steer --system dubins --from 0,0,0 --to 2,3,0 --speed 3)
  kinosteer_cli_test(steer_missing_to 2 "" "missing required option --to"
    steer --system dubins --from 0,0,0)
  kinosteer_cli_test(steer_garbage_number 2 "" "'1x' is not a number"
    steer --system dubins --from 1x,0,0 --to 2,3,0)
  kinosteer_cli_test(unknown_command 2 "" "unknown command 'frobnicate'" frobnicate)
  kinosteer_cli_test(help 0 "steer" "" help)
endif()

# The one JSON writer (parsed back by Python's json module) and numbers under a German locale.
find_package(Python3 COMPONENTS Interpreter REQUIRED)
kinosteer_add_test(cli_Json_test SOURCES Json_test.cpp LABELS cli)
target_compile_definitions(cli_Json_test PRIVATE KINOSTEER_PYTHON="${Python3_EXECUTABLE}")
kinosteer_add_test(cli_Locale_test SOURCES Locale_test.cpp LABELS cli)

# The OMPL version this build uses (1.5.2 from Debian, or an OMPL 2 built from source).
string(REPLACE "." "\\." _ompl_version_regex "${KINOSTEER_OMPL_VERSION_FOUND}")
# The shared command-line layer, in every tool: --version, --help, --k=v as --k v, unknown
# options named with usage exit code 2.
foreach(_tool kinosteer_analyze kinosteer_benchmark kinosteer_report kinosteer_demo)
  if(TARGET ${_tool})
    add_test(NAME cli_${_tool}_version COMMAND ${CMAKE_COMMAND} -DCOMMAND=$<TARGET_FILE:${_tool}>@@--version
             -DEXPECT_RC=0 "-DEXPECT_STDOUT=^${_tool} [0-9.]+ \\(Kinosteer [0-9.]+, OMPL ${_ompl_version_regex}\\)\n$"
             -P ${KINOSTEER_CLI_CHECK})
    add_test(NAME cli_${_tool}_unknown_option COMMAND ${CMAKE_COMMAND}
             -DCOMMAND=$<TARGET_FILE:${_tool}>@@--frobnicate=3 -DEXPECT_RC=2 "-DEXPECT_STDERR=unknown option --frobnicate"
             -P ${KINOSTEER_CLI_CHECK})
    set_tests_properties(cli_${_tool}_version cli_${_tool}_unknown_option PROPERTIES LABELS cli)
  endif()
endforeach()
foreach(_tool kinosteer_benchmark kinosteer_report kinosteer_demo)
  if(TARGET ${_tool})
    add_test(NAME cli_${_tool}_help COMMAND ${CMAKE_COMMAND} -DCOMMAND=$<TARGET_FILE:${_tool}>@@--help
             -DEXPECT_RC=0 "-DEXPECT_STDOUT=usage: ${_tool}.*--version" -P ${KINOSTEER_CLI_CHECK})
    set_tests_properties(cli_${_tool}_help PROPERTIES LABELS cli)
  endif()
endforeach()
if(TARGET kinosteer_analyze)
  kinosteer_cli_test(steer_equals_form 0 "\"word\":\"L\\+S\\+R\\+\",\"cost\":4.14159265358979" ""
    steer --system=dubins --from=0,0,0 --to=2,3,0 --json)
  kinosteer_cli_test(steer_negative_values 0 "\"turning_radius\":2,.*\"cusps\":" ""
    steer --system reeds_shepp --from -1,-2,-0.5 --to=-3,4,-1 --radius=2 --json)
  kinosteer_cli_test(flag_with_value 2 "" "option --json takes no value"
    steer --system dubins --from 0,0,0 --to 2,3,0 --json=1)
  kinosteer_cli_test(option_twice 2 "" "option --from given twice"
    steer --system dubins --from 0,0,0 --from=1,0,0 --to 2,3,0)
  kinosteer_cli_test(missing_value 2 "" "option --to needs a value"
    steer --system dubins --from 0,0,0 --to)
  kinosteer_cli_test(no_abbreviation 2 "" "unknown option --rad"
    steer --system dubins --from 0,0,0 --to 2,3,0 --rad 2)
  kinosteer_cli_test(stray_argument 2 "" "unexpected argument 'extra'"
    steer --system dubins --from 0,0,0 --to 2,3,0 extra)
  kinosteer_cli_test(command_help 0 "usage: kinosteer_analyze steer" "" steer --help)
endif()
if(TARGET kinosteer_benchmark)
  # --k=v reaches the same option as --k v: a bad shard is named either way.
  add_test(NAME cli_kinosteer_benchmark_equals_form COMMAND ${CMAKE_COMMAND}
           -DCOMMAND=$<TARGET_FILE:kinosteer_benchmark>@@x.cfg@@--shard=3/2 -DEXPECT_RC=2
           "-DEXPECT_STDERR=--shard K/N needs whole numbers 0 <= K < N <= 1000000, got '3/2'" -P ${KINOSTEER_CLI_CHECK})
  add_test(NAME cli_kinosteer_benchmark_two_configs COMMAND ${CMAKE_COMMAND}
           -DCOMMAND=$<TARGET_FILE:kinosteer_benchmark>@@a.cfg@@b.cfg -DEXPECT_RC=2
           "-DEXPECT_STDERR=more than one config given" -P ${KINOSTEER_CLI_CHECK})
  add_test(NAME cli_kinosteer_benchmark_bad_time COMMAND ${CMAKE_COMMAND}
           -DCOMMAND=$<TARGET_FILE:kinosteer_benchmark>@@x.cfg@@--time-limit=0,5 -DEXPECT_RC=2
           "-DEXPECT_STDERR=--time-limit needs a number of seconds in \\(0, 1000000\\], got '0,5'" -P ${KINOSTEER_CLI_CHECK})
  set_tests_properties(cli_kinosteer_benchmark_equals_form cli_kinosteer_benchmark_two_configs
                       cli_kinosteer_benchmark_bad_time PROPERTIES LABELS cli)
endif()
if(TARGET kinosteer_demo)
  add_test(NAME cli_kinosteer_demo_bad_time COMMAND ${CMAKE_COMMAND}
           -DCOMMAND=$<TARGET_FILE:kinosteer_demo>@@--time=-1 -DEXPECT_RC=2
           "-DEXPECT_STDERR=--time must be a number > 0, got '-1'" -P ${KINOSTEER_CLI_CHECK})
  set_tests_properties(cli_kinosteer_demo_bad_time PROPERTIES LABELS cli)
endif()

# kinosteer_benchmark --check refuses degenerate system parameters (the plugins' usable
# ranges, relative to the workspace's diagonal: 21.3 m in tiny.cfg) with file:line, key and
# range, and writes nothing; without the check a turning radius of 1e-200 m made one run of a
# control planner take about 30 s.
if(TARGET kinosteer_benchmark)
  function(kinosteer_cli_degenerate name to regex)
    add_test(NAME cli_check_degenerate_${name}
      COMMAND ${CMAKE_COMMAND} -DBENCH=$<TARGET_FILE:kinosteer_benchmark>
        -DBASE=${PROJECT_SOURCE_DIR}/tests/harness/data/tiny.cfg -DWORK=${CMAKE_CURRENT_BINARY_DIR}/degenerate_${name}
        "-DFROM=system = dubins\nturningradius = 1.0" "-DTO=${to}" -DEXPECT_RC=1 "-DEXPECT_STDERR=${regex}"
        -DEXTRA=--check -P ${PROJECT_SOURCE_DIR}/tests/harness/run_harness_case.cmake)
    set_tests_properties(cli_check_degenerate_${name} PROPERTIES LABELS cli
      ENVIRONMENT "KINOSTEER_PLUGIN_PATH=${KINOSTEER_BUILD_PLUGIN_DIR}")
  endfunction()
  kinosteer_cli_degenerate(turning_radius "system = dubins\nturningradius = 1e-200"
    "case.cfg:5: key 'turningradius' = 1e-200 is outside the usable range \\[2.13e-05, 2.13e\\+07\\] m \\(1e-6 to 1e6 times the workspace's diagonal, 21.3 m\\)")
  kinosteer_cli_degenerate(speed "system = reeds_shepp\nturningradius = 1.0\nspeed = 1e300"
    "case.cfg:6: key 'speed' = 1e\\+300 is outside the usable range \\[2.13e-05, 2.13e\\+07\\] m/s")
  kinosteer_cli_degenerate(omega_max "system = unicycle_sinusoid\nomega_max = 1e-300"
    "case.cfg:5: key 'omega_max' = 1e-300 is outside the usable range \\[4.7e-08, 4.7e\\+04\\] rad/s \\(given v_max = 1 m/s: the turning radius v_max/omega_max must be 1e-6 to 1e6 times the workspace's diagonal, 21.3 m\\)")
  kinosteer_cli_degenerate(lqr_weight "system = lqr_double_integrator\nlqr.r = 1e-300"
    "case.cfg:5: key 'lqr.r' = 1e-300 is outside the usable range \\[1e-05, 1e\\+05\\]")
  kinosteer_cli_degenerate(propagation_step "system = lqr_double_integrator\npropagation_step = 1e-300"
    "case.cfg:5: key 'propagation_step' = 1e-300 is outside the usable range \\[1.06e-05, 1.06e\\+07\\] s")
endif()
