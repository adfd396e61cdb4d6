# A downstream project: what a user writes to use Kinosteer from its installed package.
cmake_minimum_required(VERSION 3.16)
project(kinosteer_consumer LANGUAGES CXX)
find_package(kinosteer 0.1 CONFIG REQUIRED)
add_executable(kinosteer_consumer main.cpp)
target_link_libraries(kinosteer_consumer PRIVATE kinosteer::kinosteer)
# A system plugin built outside the project with the installed kinosteer_add_plugin().
kinosteer_add_plugin(external_car SOURCES ExternalPlugin.cpp)
# The drop-in recipe (README "Drop-in for OMPL's car spaces"): an OMPL RRT* program with its
# own validity checker, with Kinosteer's Reeds–Shepp space and motion validator swapped in.
add_executable(kinosteer_drop_in drop_in.cpp)
target_link_libraries(kinosteer_drop_in PRIVATE kinosteer::kinosteer)
