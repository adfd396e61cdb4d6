// SPDX-License-Identifier: BSD-3-Clause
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

#include <algorithm>
#include <cmath>

#include "kinosteer/ompl/FootprintDisplacement.h"
#include "kinosteer/ompl/SE2SteeringStateSpace.h"
#include "kinosteer/ompl/SteeringSpaceHooks.h"
#include "kinosteer/steering/UnicycleSinusoidSteering.h"

namespace kinosteer
{
    /// OMPL state space on SE(2) whose connections are unicycle sinusoid maneuvers.
    /// The unicycle's knowledge of the generic layers lives here (SteeringSpaceHooks.h).
    class UnicycleSinusoidStateSpace : public SE2SteeringStateSpace<UnicycleSinusoidSteering>,
                                       public SteeringSpaceHooks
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

        // --- SteeringSpaceHooks
        /// lb = max(‖Δp‖/v_max, |Δθ|/ω_max) (a chain of duration T moves ≤ v_max·T and turns
        /// ≤ ω_max·T), σ = v_max, heading rate ω_max.
        std::shared_ptr<const InformedBoundModel> informedBound() const override;
        /// The reason when v_max > 1 m/s (the cost in seconds is then below the chord in metres).
        std::optional<std::string> defaultObjectiveInformedRefusal() const override;
        /// SteeringMotionValidator<UnicycleSinusoidStateSpace>.
        ompl::base::MotionValidatorPtr makeFootprintMotionValidator(const ompl::base::SpaceInformationPtr &si,
                                                                    const FootprintResolution &res) const override;
    };

    /// Unicycle sinusoid maneuver, sampled uniformly in time (f = t/T): |v| ≤ v_max (solve()
    /// keeps both inputs within their bounds) and |ω| ≤ ω̂ = max(|Δz1|/T1, 2π|α|/T2) (phase 1
    /// turns at the constant rate Δz1/T1, phase 2 at (2π/T2)·α·sin φ):
    /// @f[ S = T\,(v_{max} + r\,\hat\omega),\quad \hat\omega \le \omega_{max}. @f]
    inline double footprintSpeedBound(const UnicycleSinusoidSteering &s, const SinusoidManeuver &p, double r)
    {
        const double w1 = p.t1 > 0.0 ? std::fabs(p.dz1) / p.t1 : 0.0;
        const double w2 = p.t2 > 0.0 ? 2.0 * kPi * std::fabs(p.alpha) / p.t2 : 0.0;
        const double omegaHat = std::min(std::max(w1, w2), s.omegaMax());
        return p.duration() * (s.vMax() + r * omegaHat) * (1.0 + kFootprintSpeedSlack);
    }
}  // namespace kinosteer
