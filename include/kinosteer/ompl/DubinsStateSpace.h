// SPDX-License-Identifier: BSD-3-Clause
#pragma once
/// @file DubinsStateSpace.h
/// Drop-in replacement for ompl::base::DubinsStateSpace (both of its modes): SE(2) with the
/// Dubins distance, forward-only or symmetrized.

#include "kinosteer/steering/SymmetricDubinsSteering.h"
#include "kinosteer/ompl/FootprintDisplacement.h"
#include "kinosteer/ompl/SE2SteeringStateSpace.h"
#include "kinosteer/ompl/SteeringMotionValidator.h"
#include "kinosteer/ompl/SteeringSpaceHooks.h"

namespace kinosteer
{
    /// SE(2) whose distance is the Dubins path length (forward driving, turning radius ρ)
    /// and whose interpolate() follows that path.
    ///
    /// - Default (symmetric = false, OMPL's `DubinsStateSpace(ρ)`): the shortest forward
    ///   Dubins path a→b. The distance is asymmetric (isMetricSpace() and
    ///   hasSymmetricDistance() are false); paths are optimal, so sanityChecks() runs OMPL's
    ///   checks at 1e-9 including the interpolation and midpoint checks.
    /// - symmetric = true (OMPL's `DubinsStateSpace(ρ, true)`, OMPL.app's `dubinssymmetric`):
    ///   distance = min(f(a, b), f(b, a)) of the forward Dubins lengths, and interpolate()
    ///   follows the shorter one — the b→a path driven backwards when it is the shorter
    ///   (SymmetricDubinsSteering). hasSymmetricDistance() and hasSymmetricInterpolate() are
    ///   true; isMetricSpace() is false (the triangle inequality fails). A sub-path of the
    ///   chosen path is not always the chosen path of its own ends (interpolate(m, b, ½) from
    ///   the midpoint m of a→b may take the other direction), so sanityChecks() leaves out
    ///   OMPL's midpoint ("triangle inequality") and "continued interpolation" checks, and
    ///   checks at 1e-9 what does hold: symmetry, the end points of interpolate() (the path
    ///   reaches the goal) and interpolate(a, b, t) = interpolate(b, a, 1 − t).
    /// Either way every connection costs at least the Euclidean distance of its positions, so
    /// the type id is STATE_SPACE_SE2 (the type-id rule of SE2SteeringStateSpace.h).
    ///
    /// The Dubins knowledge of the generic layers lives here (SteeringSpaceHooks.h): the
    /// informed bound (the Dubins distance itself), the footprint-mode motion validator and
    /// the car paths of the collision layer.
    class DubinsStateSpace : public SE2SteeringStateSpace<SymmetricDubinsSteering>,
                             public SteeringSpaceHooks,
                             public CarPathSpace
    {
    public:
        /// @param turningRadius ρ > 0 in metres.
        /// @param symmetric the symmetrized distance of OMPL's `DubinsStateSpace(ρ, true)`.
        /// @throws std::invalid_argument if ρ is not finite and positive.
        explicit DubinsStateSpace(double turningRadius = 1.0, bool symmetric = false);

        double turningRadius() const { return steering_.turningRadius(); }
        /// Whether distance and interpolate() are symmetrized (the constructor's flag).
        bool isSymmetric() const { return steering_.isSymmetric(); }

        /// Forward mode: SE2SteeringStateSpace::sanityChecks() (every OMPL check at 1e-9 but
        /// symmetry). Symmetric mode: OMPL's checks at 1e-9 without
        /// STATESPACE_INTERPOLATION and STATESPACE_TRIANGLE_INEQUALITY, then, on
        /// ompl::magic::TEST_STATE_COUNT sampled pairs, the path's end is b and its start a,
        /// and interpolate(a, b, t) = interpolate(b, a, 1 − t) for t = ¼, ½, ¾, each within
        /// kSanityEps·(ρ + ‖p_b − p_a‖) of pose error ‖Δp‖ + ρ|Δθ|.
        /// @throws ompl::Exception naming the check and the error when one fails.
        void sanityChecks() const override;
        using SE2SteeringStateSpace<SymmetricDubinsSteering>::sanityChecks;

        // --- SteeringSpaceHooks
        /// lb = the Dubins distance itself (optimal over all forward paths of curvature ≤ 1/ρ,
        /// Dubins 1957; symmetric mode: min of the two directions, also a lower bound), σ = 1.
        std::shared_ptr<const InformedBoundModel> informedBound() const override;
        /// std::nullopt: every connection is a car path at least as long as its chord.
        std::optional<std::string> defaultObjectiveInformedRefusal() const override;
        /// SteeringMotionValidator<DubinsStateSpace> (footprint bound (1 + r/ρ)·L).
        ompl::base::MotionValidatorPtr makeFootprintMotionValidator(const ompl::base::SpaceInformationPtr &si,
                                                                    const FootprintResolution &res) const override;

        // --- CarPathSpace
        CarPath carPath(const ompl::base::State *a, const ompl::base::State *b) const override
        {
            return path(a, b).path;
        }
        /// The forward Dubins words a→b (DubinsSteering::candidates); in symmetric mode also
        /// the words b→a driven backwards; by length.
        std::size_t carPathAlternatives(const Pose2 &from, const Pose2 &to, CarPathAlternatives &out) const override;
    };

    /// Footprint speed bound of a forward Dubins path, (1 + r/ρ)·L (FootprintDisplacement.h).
    inline double footprintSpeedBound(const DubinsSteering &, const DubinsPath &p, double r)
    {
        return carFootprintSpeedBound(p.path, r);
    }

    /// Footprint speed bound of a Dubins path in either gear, (1 + r/ρ)·L: reversing does not
    /// change speeds (FootprintDisplacement.h; SteeringMotionValidator's footprint mode).
    inline double footprintSpeedBound(const SymmetricDubinsSteering &, const DubinsPath &p, double r)
    {
        return carFootprintSpeedBound(p.path, r);
    }

    /// Checks Dubins motions along the exact path (solved once per motion).
    using DubinsMotionValidator = SteeringMotionValidator<DubinsStateSpace>;
}  // namespace kinosteer
