list(APPEND KINOSTEER_SOURCES
  ${CMAKE_CURRENT_LIST_DIR}/CarPropagator.cpp
  ${CMAKE_CURRENT_LIST_DIR}/SteeringInformedSampler.cpp
  ${CMAKE_CURRENT_LIST_DIR}/SteeringStatePropagator.cpp)
