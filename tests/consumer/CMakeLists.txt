# SPDX-License-Identifier: BSD-3-Clause
# A downstream project: what a user writes to use Kinosteer from its installed package.
# Each component is asked for on its own first, so that its programs link only what it needs
# (run_consumer.cmake checks their loaded libraries with ldd).
cmake_minimum_required(VERSION 3.16)
project(kinosteer_consumer LANGUAGES CXX)

# The pure steering math: Eigen only; OMPL is not even searched for.
find_package(kinosteer 0.1 CONFIG REQUIRED COMPONENTS steering)
if(TARGET kinosteer::ompl OR TARGET kinosteer::ompl_upstream OR DEFINED ompl_FOUND)
  message(FATAL_ERROR "find_package(kinosteer COMPONENTS steering) loaded OMPL or the ompl component")
endif()
add_executable(consumer_steering steering_only.cpp)
target_link_libraries(consumer_steering PRIVATE kinosteer::steering)

find_package(kinosteer 0.1 CONFIG REQUIRED COMPONENTS analysis)
add_executable(consumer_analysis analysis_only.cpp)
target_link_libraries(consumer_analysis PRIVATE kinosteer::analysis)

# An unknown component is an error naming it.
find_package(kinosteer 0.1 CONFIG QUIET COMPONENTS hovercraft)
if(kinosteer_FOUND OR NOT kinosteer_NOT_FOUND_MESSAGE MATCHES "no component 'hovercraft'")
  message(FATAL_ERROR "COMPONENTS hovercraft was accepted: ${kinosteer_NOT_FOUND_MESSAGE}")
endif()

# The OMPL adapters and the collision layer (the examples), then everything.
add_subdirectory("${EXAMPLES_DIR}" examples)
find_package(kinosteer 0.1 CONFIG REQUIRED)
add_executable(kinosteer_consumer main.cpp)
target_link_libraries(kinosteer_consumer PRIVATE kinosteer::kinosteer)
# A system plugin built outside the project with the installed kinosteer_add_plugin().
kinosteer_add_plugin(external_car SOURCES ExternalPlugin.cpp)
# The drop-in recipe (README "Drop-in for OMPL's car spaces"): an OMPL RRT* program with its
# own validity checker, with Kinosteer's Reeds–Shepp space and motion validator swapped in.
add_executable(kinosteer_drop_in drop_in.cpp)
target_link_libraries(kinosteer_drop_in PRIVATE kinosteer::ompl)
