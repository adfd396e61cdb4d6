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
  kinosteer_cli_test(steer_unknown_option 2 "" "unknown option --speed"
    steer --system dubins --from 0,0,0 --to 2,3,0 --speed 3)
  kinosteer_cli_test(steer_missing_to 2 "" "missing required option --to"
    steer --system dubins --from 0,0,0)
  kinosteer_cli_test(steer_garbage_number 2 "" "'1x' is not a number"
    steer --system dubins --from 1x,0,0 --to 2,3,0)
  kinosteer_cli_test(unknown_command 2 "" "unknown command 'frobnicate'" frobnicate)
  kinosteer_cli_test(help 0 "steer" "" help)
endif()
