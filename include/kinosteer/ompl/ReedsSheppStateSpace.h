// SPDX-License-Identifier: BSD-3-Clause
#pragma once
/// @file ReedsSheppStateSpace.h
/// Drop-in replacement for ompl::base::ReedsSheppStateSpace: SE(2) with the Reeds–Shepp
/// distance, optionally weighted for reverse driving and gear switches.

#include "kinosteer/ompl/SE2SteeringStateSpace.h"
#include "kinosteer/ompl/FootprintDisplacement.h"
#include "kinosteer/ompl/SteeringMotionValidator.h"
#include "kinosteer/ompl/SteeringSpaceHooks.h"
#include "kinosteer/steering/ReedsSheppSteering.h"

namespace kinosteer
{
    /// SE(2) whose distance is the Reeds–Shepp path length (or the weighted cost
    /// L_forward + w_rev·L_reverse + w_cusp·cusps) and whose interpolate() follows that
    /// path. With default weights it is a metric space (symmetric, triangle inequality,
    /// geodesic interpolation) and sanityChecks() checks all of that at 1e-9; with other
    /// weights the flags say what no longer holds.
    ///
    /// The Reeds–Shepp knowledge of the generic layers lives here (SteeringSpaceHooks.h).
    class ReedsSheppStateSpace : public SE2SteeringStateSpace<ReedsSheppSteering>,
                                 public SteeringSpaceHooks,
                                 public CarPathSpace
    {
    public:
        /// @throws std::invalid_argument if ρ is not finite and positive or a weight is invalid.
        explicit ReedsSheppStateSpace(double turningRadius = 1.0, ReedsSheppCost cost = {});

        double turningRadius() const { return steering_.turningRadius(); }

        // --- SteeringSpaceHooks
        /// lb = min(1, w_rev)·RS_ρ, RS_ρ the unweighted Reeds–Shepp length (optimal over all
        /// paths, Reeds & Shepp 1990): a chain costing L_f + w_rev·L_r + w_cusp·n is a car path
        /// of length ≥ RS_ρ. σ = 1/min(1, w_rev) (∞ for w_rev = 0).
        std::shared_ptr<const InformedBoundModel> informedBound() const override;
        /// The reason when w_rev < 1 (a reverse move of length L costs w_rev·L < L).
        std::optional<std::string> defaultObjectiveInformedRefusal() const override;
        /// SteeringMotionValidator<ReedsSheppStateSpace> (footprint bound (1 + r/ρ)·L).
        ompl::base::MotionValidatorPtr makeFootprintMotionValidator(const ompl::base::SpaceInformationPtr &si,
                                                                    const FootprintResolution &res) const override;

        // --- CarPathSpace
        CarPath carPath(const ompl::base::State *a, const ompl::base::State *b) const override
        {
            return path(a, b).path;
        }
        /// ReedsSheppSteering::candidates, cheapest first under the space's weights.
        std::size_t carPathAlternatives(const Pose2 &from, const Pose2 &to, CarPathAlternatives &out) const override;
    };

    /// Reeds–Shepp: (1 + r/ρ)·L (carFootprintSpeedBound); reversing does not change speeds.
    inline double footprintSpeedBound(const ReedsSheppSteering &, const ReedsSheppPath &p, double r)
    {
        return carFootprintSpeedBound(p.path, r);
    }

    /// Checks Reeds–Shepp motions along the exact path (solved once per motion).
    using ReedsSheppMotionValidator = SteeringMotionValidator<ReedsSheppStateSpace>;
}  // namespace kinosteer
