# Collision area: worlds, footprints, FCL state checks, continuous motion validation.
# Only CollisionChecker.cpp includes FCL and only MeshImport.cpp includes assimp; both are
# private dependencies of the library.
list(APPEND KINOSTEER_SOURCES
  ${CMAKE_CURRENT_LIST_DIR}/Geometry2.cpp
  ${CMAKE_CURRENT_LIST_DIR}/ResourceResolver.cpp
  ${CMAKE_CURRENT_LIST_DIR}/MeshImport.cpp
  ${CMAKE_CURRENT_LIST_DIR}/World.cpp
  ${CMAKE_CURRENT_LIST_DIR}/Footprint.cpp
  ${CMAKE_CURRENT_LIST_DIR}/CollisionChecker.cpp
  ${CMAKE_CURRENT_LIST_DIR}/CollisionStateValidityChecker.cpp
  ${CMAKE_CURRENT_LIST_DIR}/PathTraversal.cpp
  ${CMAKE_CURRENT_LIST_DIR}/ContinuousMotionValidator.cpp
  ${CMAKE_CURRENT_LIST_DIR}/ContinuousControlPropagator.cpp
  ${CMAKE_CURRENT_LIST_DIR}/CarConnector.cpp
  ${CMAKE_CURRENT_LIST_DIR}/PlanarProblem.cpp)

find_package(fcl CONFIG REQUIRED)
find_package(assimp CONFIG REQUIRED)
list(APPEND KINOSTEER_PRIVATE_DEPENDENCIES fcl assimp::assimp)
