list(APPEND KINOSTEER_SOURCES
  ${CMAKE_CURRENT_LIST_DIR}/ReedsSheppStateSpace.cpp
  ${CMAKE_CURRENT_LIST_DIR}/ReedsSheppSteering.cpp)
