#pragma once
/// @file UnicycleSinusoidStateSpace.h
/// SE(2) with the geometry of Murray–Sastry sinusoidal steering of the bounded unicycle:
/// `distance(a, b)` is the maneuver's duration (seconds) and `interpolate(a, b, t)` is the
/// pose at the fraction t of the maneuver's duration, so every geometric planner (RRT, RRT*,
/// KPIECE1, SST, PRM*, BIT*, …) connects states analytically and exactly.
///
/// The space is not a metric space: the distance is not symmetric, the triangle inequality
/// fails and interpolation is not along a geodesic (a sub-maneuver is not the maneuver between
/// its ends). `isMetricSpace()`, `hasSymmetricDistance()` and `hasSymmetricInterpolate()`
/// return false and `sanityChecks()` checks everything else (distance to self, positivity,
/// interpolation end points and aliasing, the maximum extent) at 1e-9. Bidirectional planners
/// (RRTConnect, PRM) assume symmetric connections and must not be used with this space.

#include "kinosteer/ompl/SE2SteeringStateSpace.h"
#include "kinosteer/steering/UnicycleSinusoidSteering.h"

namespace kinosteer
{
    /// OMPL state space on SE(2) whose connections are unicycle sinusoid maneuvers.
    class UnicycleSinusoidStateSpace : public SE2SteeringStateSpace<UnicycleSinusoidSteering>
    {
    public:
        /// @param vMax     forward speed bound, m/s
        /// @param omegaMax turn rate bound, rad/s
        /// @throws std::invalid_argument when a bound is not finite or not > 0.
        explicit UnicycleSinusoidStateSpace(double vMax = 1.0, double omegaMax = 1.0);

        /// OMPL's checks at kSanityEps without the three that this steering does not satisfy:
        /// symmetry, the midpoint equality d(a, m) + d(m, b) = d(a, b), and OMPL's "continued
        /// interpolation" interpolate(interpolate(a, b, ½), b, ½) = interpolate(a, b, ¾), which
        /// OMPL files under STATESPACE_INTERPOLATION and which holds only for geodesic steering.
        /// The rest of STATESPACE_INTERPOLATION is checked here instead, on random pairs:
        /// interpolation at t = 0 and t = 1 gives the end states, and interpolate() gives the
        /// same result when its output aliases an input.
        /// @throws ompl::Exception naming the first check that fails.
        void sanityChecks() const override;
        using SE2SteeringStateSpace<UnicycleSinusoidSteering>::sanityChecks;

        /// The steering maneuver between two states (same as path()).
        SinusoidManeuver maneuver(const ompl::base::State *from, const ompl::base::State *to) const
        {
            return path(from, to);
        }
    };
}  // namespace kinosteer
