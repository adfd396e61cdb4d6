# SPDX-License-Identifier: BSD-3-Clause
kinosteer_add_component(analysis
  SOURCES Controllability.cpp Riccati.cpp HjbGridSolver.cpp DoubleIntegratorHjb.cpp
          LieBracket.cpp ControlSystems.cpp
  PUBLIC Eigen3::Eigen)
