// SPDX-License-Identifier: BSD-3-Clause
#pragma once
/// @file DubinsPropagator.h
/// The Dubins car for OMPL's control planners: controls (speed ∈ [0, v], curvature
/// ∈ [−1/ρ, 1/ρ]), closed-form arcs, and steering along the Dubins path.

#include "kinosteer/steering/DubinsSteering.h"
#include "kinosteer/ompl/CarPropagator.h"

namespace kinosteer
{
    /// Dubins car propagator. Sampled controls drive at the set speed v; steer() returns
    /// the first segment of the shortest Dubins path, re-timed to whole propagation steps
    /// (a slightly lower speed), so control::RRT, EST and PDST extend exactly along it.
    class DubinsPropagator : public CarPropagator<DubinsSteering>
    {
    public:
        /// @param si needs an SE(2) state space and a CarControlSpace without reverse.
        /// @param turningRadius the car's minimum turning radius ρ (m).
        DubinsPropagator(const ompl::control::SpaceInformationPtr &si, double turningRadius)
          : CarPropagator<DubinsSteering>(si, DubinsSteering(turningRadius))
        {
        }

        /// The control space of a Dubins car driven at @p speed (m/s) with turning radius ρ.
        static std::shared_ptr<CarControlSpace> controlSpace(const ompl::base::StateSpacePtr &space,
                                                             double turningRadius, double speed = 1.0)
        {
            return std::make_shared<CarControlSpace>(space, speed, 1.0 / DubinsSteering(turningRadius).turningRadius(),
                                                     false);
        }
    };
}  // namespace kinosteer
