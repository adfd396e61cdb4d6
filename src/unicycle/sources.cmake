list(APPEND KINOSTEER_SOURCES
  ${CMAKE_CURRENT_LIST_DIR}/UnicycleSinusoidSteering.cpp
  ${CMAKE_CURRENT_LIST_DIR}/UnicycleSinusoidStateSpace.cpp
  ${CMAKE_CURRENT_LIST_DIR}/UnicycleControlSpace.cpp
  ${CMAKE_CURRENT_LIST_DIR}/UnicycleSinusoidPropagator.cpp)
