# SPDX-License-Identifier: BSD-3-Clause
# Pure steering math: no OMPL, no FCL. LQR steering solves its CARE with analysis.
kinosteer_add_component(steering
  SOURCES Pose2.cpp CarPath.cpp DubinsSteering.cpp ReedsSheppSteering.cpp
          UnicycleSinusoidSteering.cpp LqrSteering.cpp Quartic.cpp
  PUBLIC Eigen3::Eigen
  PRIVATE kinosteer_analysis)
