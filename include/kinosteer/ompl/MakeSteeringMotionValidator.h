// SPDX-License-Identifier: BSD-3-Clause
#pragma once
/// @file MakeSteeringMotionValidator.h
/// makeSteeringMotionValidator(): the footprint-mode SteeringMotionValidator for whichever
/// Kinosteer space a SpaceInformation holds, for programs that keep their own
/// ompl::base::StateValidityChecker:
/// @code
///   auto space = std::make_shared<kinosteer::ReedsSheppStateSpace>(rho);   // was ob::ReedsSheppStateSpace
///   ...
///   si->setMotionValidator(kinosteer::makeSteeringMotionValidator(si, footprintRadius));
/// @endcode

#include <ompl/base/MotionValidator.h>
#include <ompl/base/SpaceInformation.h>

#include <cmath>
#include <memory>
#include <stdexcept>
#include <string>

#include "kinosteer/ompl/SteeringMotionValidator.h"
#include "kinosteer/ompl/SteeringSpaceHooks.h"

namespace kinosteer
{
    /// A SteeringMotionValidator in footprint mode for the state space of @p si: the exact
    /// steering curve is checked with the user's state validity checker at
    /// n = max(1, ⌈S/δ⌉) equal steps, S the footprint speed bound of the path
    /// (FootprintDisplacement.h), so no footprint point moves more than δ between two
    /// checked states:
    /// - Dubins, Reeds–Shepp (turning radius ρ, path length L): S = (1 + r/ρ)·L;
    /// - unicycle sinusoid (duration T, bounds v_max, ω_max): S = T·(v_max + r·ω̂), ω̂ ≤ ω_max
    ///   the maneuver's largest turn rate;
    /// - double integrator (duration τ, translation only): S = τ·max_t ‖v(t)‖ (bounded per axis).
    /// Each space builds its own validator (SteeringSpaceHooks::makeFootprintMotionValidator,
    /// in the space's file); this function names no system.
    /// If the checker rejects every state whose footprint comes closer than δ to an obstacle,
    /// every state of an accepted motion is collision-free.
    /// @param si the space information (its state space: a Kinosteer space with a footprint
    ///        mode — DubinsStateSpace, ReedsSheppStateSpace, UnicycleSinusoidStateSpace,
    ///        DoubleIntegratorStateSpace<1…3>).
    /// @param footprintRadius r, metres: the largest distance of a footprint point from the
    ///        state's reference point (collision::Footprint::radius()).
    /// @param maxDisplacement δ, metres; 0 (default) = the space's translation resolution (the
    ///        longest valid segment length of its position component), read at each check.
    /// @throws std::invalid_argument naming the space when it is none of the above, or naming
    ///         the value when r or δ is negative or not finite.
    inline ompl::base::MotionValidatorPtr makeSteeringMotionValidator(const ompl::base::SpaceInformationPtr &si,
                                                                      double footprintRadius,
                                                                      double maxDisplacement = 0.0)
    {
        if (!si)
            throw std::invalid_argument("makeSteeringMotionValidator: no space information");
        const FootprintResolution res{footprintRadius, maxDisplacement};
        const ompl::base::StateSpace *space = si->getStateSpace().get();
        if (const auto *hooks = dynamic_cast<const SteeringSpaceHooks *>(space))
            if (ompl::base::MotionValidatorPtr v = hooks->makeFootprintMotionValidator(si, res))
                return v;
        throw std::invalid_argument("makeSteeringMotionValidator: the state space '" + space->getName() +
                                    "' is not a Kinosteer steering space with a footprint mode (DubinsStateSpace, "
                                    "ReedsSheppStateSpace, UnicycleSinusoidStateSpace, "
                                    "DoubleIntegratorStateSpace<1..3>)");
    }
}  // namespace kinosteer
