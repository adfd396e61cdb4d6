# SPDX-License-Identifier: BSD-3-Clause
# Three small programs against the installed package (README "Examples"):
#   dubins_rrtstar                 Dubins in geometric RRT*          kinosteer::ompl
#   reeds_shepp_world              Reeds–Shepp + continuous checks   kinosteer::collision
#   lqr_double_integrator_control  LQR double integrator, control RRT kinosteer::ompl
# Build them on their own:  cmake -S examples -B build-examples -DCMAKE_PREFIX_PATH=<prefix>
# (tests/consumer builds and runs them against a scratch install in ctest).
cmake_minimum_required(VERSION 3.16)
if(CMAKE_SOURCE_DIR STREQUAL CMAKE_CURRENT_SOURCE_DIR)
  project(kinosteer_examples LANGUAGES CXX)
endif()
find_package(kinosteer 0.1 CONFIG REQUIRED COMPONENTS ompl collision)
add_executable(dubins_rrtstar dubins_rrtstar.cpp)
target_link_libraries(dubins_rrtstar PRIVATE kinosteer::ompl)
add_executable(reeds_shepp_world reeds_shepp_world.cpp)
target_link_libraries(reeds_shepp_world PRIVATE kinosteer::collision)
add_executable(lqr_double_integrator_control lqr_double_integrator_control.cpp)
target_link_libraries(lqr_double_integrator_control PRIVATE kinosteer::ompl)
