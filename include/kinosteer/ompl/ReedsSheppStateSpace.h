#pragma once
/// @file ReedsSheppStateSpace.h
/// Drop-in replacement for ompl::base::ReedsSheppStateSpace: SE(2) with the Reeds–Shepp
/// distance, optionally weighted for reverse driving and gear switches.

#include "kinosteer/ompl/SE2SteeringStateSpace.h"
#include "kinosteer/ompl/SteeringMotionValidator.h"
#include "kinosteer/steering/ReedsSheppSteering.h"

namespace kinosteer
{
    /// SE(2) whose distance is the Reeds–Shepp path length (or the weighted cost
    /// L_forward + w_rev·L_reverse + w_cusp·cusps) and whose interpolate() follows that
    /// path. With default weights it is a metric space (symmetric, triangle inequality,
    /// geodesic interpolation) and sanityChecks() checks all of that at 1e-9; with other
    /// weights the flags say what no longer holds.
    class ReedsSheppStateSpace : public SE2SteeringStateSpace<ReedsSheppSteering>
    {
    public:
        /// @throws std::invalid_argument if ρ is not finite and positive or a weight is invalid.
        explicit ReedsSheppStateSpace(double turningRadius = 1.0, ReedsSheppCost cost = {});

        double turningRadius() const { return steering_.turningRadius(); }
    };

    /// Checks Reeds–Shepp motions along the exact path (solved once per motion).
    using ReedsSheppMotionValidator = SteeringMotionValidator<ReedsSheppStateSpace>;
}  // namespace kinosteer
