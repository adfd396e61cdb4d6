# SPDX-License-Identifier: BSD-3-Clause
# OMPL adapters of the steering math; no world, no FCL.
kinosteer_add_component(ompl
  SOURCES DubinsStateSpace.cpp ReedsSheppStateSpace.cpp UnicycleSinusoidStateSpace.cpp
          UnicycleControlSpace.cpp UnicycleSinusoidPropagator.cpp CarPropagator.cpp
          SteeringStatePropagator.cpp SteeringInformedSampler.cpp
  PUBLIC kinosteer_steering kinosteer::ompl_upstream Boost::headers)
