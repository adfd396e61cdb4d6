list(APPEND KINOSTEER_SOURCES
  ${CMAKE_CURRENT_LIST_DIR}/BenchmarkLog.cpp
  ${CMAKE_CURRENT_LIST_DIR}/BenchmarkLogReader.cpp
  ${CMAKE_CURRENT_LIST_DIR}/IniConfig.cpp
  ${CMAKE_CURRENT_LIST_DIR}/PlannerConfig.cpp
  ${CMAKE_CURRENT_LIST_DIR}/Planners.cpp
  ${CMAKE_CURRENT_LIST_DIR}/PluginLoader.cpp
  ${CMAKE_CURRENT_LIST_DIR}/BenchmarkRunner.cpp
  ${CMAKE_CURRENT_LIST_DIR}/Report.cpp)
