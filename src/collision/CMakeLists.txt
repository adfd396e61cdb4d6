# SPDX-License-Identifier: BSD-3-Clause
# Worlds, footprints, FCL state checks, continuous motion validation. Only
# CollisionChecker.cpp includes FCL and only MeshImport.cpp includes assimp: both private.
find_package(fcl CONFIG REQUIRED)
find_package(assimp CONFIG REQUIRED)
kinosteer_add_component(collision
  SOURCES Geometry2.cpp ResourceResolver.cpp MeshImport.cpp World.cpp Footprint.cpp
          CollisionChecker.cpp CollisionStateValidityChecker.cpp PathTraversal.cpp
          ContinuousMotionValidator.cpp ContinuousControlPropagator.cpp CarConnector.cpp
          PlanarProblem.cpp
  PUBLIC kinosteer_ompl
  PRIVATE fcl assimp::assimp)
