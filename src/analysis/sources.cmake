list(APPEND KINOSTEER_SOURCES
  ${CMAKE_CURRENT_LIST_DIR}/Controllability.cpp
  ${CMAKE_CURRENT_LIST_DIR}/DoubleIntegratorHjb.cpp
  ${CMAKE_CURRENT_LIST_DIR}/HjbGridSolver.cpp
  ${CMAKE_CURRENT_LIST_DIR}/Riccati.cpp)
