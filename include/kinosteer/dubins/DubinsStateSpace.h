#pragma once
/// @file DubinsStateSpace.h
/// Drop-in replacement for ompl::base::DubinsStateSpace: SE(2) with the Dubins distance.

#include "kinosteer/dubins/DubinsSteering.h"
#include "kinosteer/ompl/SE2SteeringStateSpace.h"
#include "kinosteer/ompl/SteeringMotionValidator.h"

namespace kinosteer
{
    /// SE(2) whose distance is the Dubins path length (forward driving, turning radius ρ)
    /// and whose interpolate() follows the shortest Dubins path. The distance is asymmetric
    /// (isMetricSpace() and hasSymmetricDistance() are false); sanityChecks() runs OMPL's
    /// checks at 1e-9 including the interpolation and midpoint checks.
    class DubinsStateSpace : public SE2SteeringStateSpace<DubinsSteering>
    {
    public:
        /// @throws std::invalid_argument if ρ is not finite and positive.
        explicit DubinsStateSpace(double turningRadius = 1.0);

        double turningRadius() const { return steering_.turningRadius(); }
    };

    /// Checks Dubins motions along the exact path (solved once per motion).
    using DubinsMotionValidator = SteeringMotionValidator<DubinsStateSpace>;
}  // namespace kinosteer
