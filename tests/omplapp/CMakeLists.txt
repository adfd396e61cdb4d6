# SPDX-License-Identifier: BSD-3-Clause
# OMPL.app's shipped 2-D configs, unchanged, read in place from the shared data: each runs
# (one short run a planner), its log goes through ompl_benchmark_statistics, and the
# database has a run for every planner of the config; dynamic_car is refused before
# anything runs.
if(NOT TARGET kinosteer_benchmark)
  return()
endif()
set(_omplapp "${KINOSTEER_SHARED_DATA}/omplapp")
# name, config, expected planner configurations in the database, expected warning (or "")
# Optional: lines ("a = 1@@b = 2") added to the config's [problem] section.
function(kinosteer_omplapp_case name cfg planners warning)
  add_test(NAME omplapp_${name}
    COMMAND ${CMAKE_COMMAND} -DBENCH=$<TARGET_FILE:kinosteer_benchmark> -DCONFIG=${_omplapp}/${cfg}
      -DWORK=${CMAKE_CURRENT_BINARY_DIR}/${name} -DPLANNERS=${planners} "-DWARNING=${warning}"
      "-DPROBLEM_LINES=${ARGN}" -DPROBLEM_TAG=${name}
      -P ${CMAKE_CURRENT_SOURCE_DIR}/run_omplapp_config.cmake)
  set_tests_properties(omplapp_${name} PROPERTIES LABELS "harness;omplapp" TIMEOUT 900
    ENVIRONMENT "KINOSTEER_PLUGIN_PATH=${KINOSTEER_BUILD_PLUGIN_DIR};KINOSTEER_RESOURCE_PATH=${_omplapp}")
endfunction()
# Rigid-body configs: 7 geometric planners (est rrt sbl prm kpiece bkpiece lbkpiece).
kinosteer_omplapp_case(maze_planar Maze_planar.cfg 7 "system se2 has no controls")
kinosteer_omplapp_case(bugtrap_planar BugTrap_planar.cfg 7 "system se2 has no controls")
kinosteer_omplapp_case(random_polygons_planar RandomPolygons_planar.cfg 7 "system se2 has no controls")
# Kinematic car: kpiece rrt est pdst sycloprrt syclopest sampled (6) + steered rrt est pdst
# sycloprrt (4) + geometric rrt est kpiece pdst (4).
kinosteer_omplapp_case(maze_kcar Maze_kcar.cfg 14 "kinematic_car is planned as the reeds_shepp system")

# OMPL.app's own way to ask for a car in an SE(2) problem: statespace + turningradius. Geometric
# planners only; Reeds-Shepp is symmetric, so all 7 run; Dubins is not: est rrt kpiece (3).
kinosteer_omplapp_case(maze_reedsshepp Maze_planar.cfg 7 "statespace = reedsshepp is OMPL.app's geometric SE\\(2\\) problem"
  "statespace = reedsshepp@@turningradius = 3")
# dubinssymmetric is symmetric (not metric): all 7 planners run.
kinosteer_omplapp_case(maze_dubinssymmetric Maze_planar.cfg 7 "statespace = dubinssymmetric is OMPL.app's geometric SE\\(2\\) problem"
  "statespace = dubinssymmetric@@turningradius = 3")
kinosteer_omplapp_case(bugtrap_dubins BugTrap_planar.cfg 3 "refused geometric_SBL\\[analytical\\]: sbl needs a symmetric distance"
  "statespace = dubins@@turningradius = 2")

add_test(NAME omplapp_bugtrap_dcar_refused
  COMMAND ${CMAKE_COMMAND} -DCOMMAND=$<TARGET_FILE:kinosteer_benchmark>@@${_omplapp}/BugTrap_dcar.cfg@@--output@@${CMAKE_CURRENT_BINARY_DIR}/dcar
    -DEXPECT_RC=1 "-DEXPECT_STDERR=BugTrap_dcar.cfg:5: control = dynamic_car is an OMPL.app system Kinosteer does not support"
    -P ${KINOSTEER_CLI_CHECK})
set_tests_properties(omplapp_bugtrap_dcar_refused PROPERTIES LABELS "harness;omplapp"
  ENVIRONMENT "KINOSTEER_PLUGIN_PATH=${KINOSTEER_BUILD_PLUGIN_DIR}")

# Every shipped config validates completely (keys, system, planners, world, start and goal)
# without running: a config that would fail before planning fails here.
file(GLOB _kinosteer_configs CONFIGURE_DEPENDS "${PROJECT_SOURCE_DIR}/configs/*.cfg")
foreach(_cfg IN LISTS _kinosteer_configs)
  get_filename_component(_name "${_cfg}" NAME_WE)
  add_test(NAME config_check_${_name}
    COMMAND ${CMAKE_COMMAND} -DCOMMAND=$<TARGET_FILE:kinosteer_benchmark>@@${_cfg}@@--check@@--resource-path@@${_omplapp}
      -DEXPECT_RC=0 "-DEXPECT_STDOUT=${_name}.cfg: OK, [1-9][0-9]* planner variants, [1-9][0-9]* runs" -P ${KINOSTEER_CLI_CHECK})
  set_tests_properties(config_check_${_name} PROPERTIES LABELS "harness"
    ENVIRONMENT "KINOSTEER_PLUGIN_PATH=${KINOSTEER_BUILD_PLUGIN_DIR}")
endforeach()
