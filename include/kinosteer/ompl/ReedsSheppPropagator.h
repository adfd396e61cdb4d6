// SPDX-License-Identifier: BSD-3-Clause
#pragma once
/// @file ReedsSheppPropagator.h
/// The Reeds–Shepp car for OMPL's control planners: controls (speed ∈ [−v, v], curvature
/// ∈ [−1/ρ, 1/ρ]), closed-form arcs, and steering along the Reeds–Shepp path.

#include "kinosteer/ompl/CarPropagator.h"
#include "kinosteer/steering/ReedsSheppSteering.h"

namespace kinosteer
{
    /// Reeds–Shepp car propagator. Sampled controls drive at ±v; steer() returns the first
    /// segment of the optimal (optionally weighted) Reeds–Shepp path, re-timed to whole
    /// propagation steps, so control::RRT, EST and PDST extend exactly along it.
    class ReedsSheppPropagator : public CarPropagator<ReedsSheppSteering>
    {
    public:
        ReedsSheppPropagator(const ompl::control::SpaceInformationPtr &si, double turningRadius,
                             ReedsSheppCost cost = {})
          : CarPropagator<ReedsSheppSteering>(si, ReedsSheppSteering(turningRadius, cost))
        {
        }

        /// The control space of a Reeds–Shepp car with speed ±@p speed and turning radius ρ.
        static std::shared_ptr<CarControlSpace> controlSpace(const ompl::base::StateSpacePtr &space,
                                                             double turningRadius, double speed = 1.0)
        {
            return std::make_shared<CarControlSpace>(space, speed,
                                                     1.0 / ReedsSheppSteering(turningRadius).turningRadius(), true);
        }
    };
}  // namespace kinosteer
