// SPDX-License-Identifier: BSD-3-Clause
#pragma once
/// @file SteeringMotionValidator.h
/// A motion validator that checks the exact steering path between two states with the
/// user's own ompl::base::StateValidityChecker: the path is solved once per motion (not once
/// per checked state, as a DiscreteMotionValidator over interpolate() would) and sampled
///  - at the space's valid-segment resolution (validSegmentCount(Path), never below OMPL's
///    own count), or
///  - in footprint mode (FootprintResolution), so densely that no point of a robot footprint
///    of radius r moves more than δ between two checked states (footprintSpeedBound,
///    FootprintDisplacement.h): if the checker rejects every state whose footprint comes
///    closer than δ to an obstacle, no state between two accepted checks can collide.
/// makeSteeringMotionValidator() (MakeSteeringMotionValidator.h) builds the footprint mode
/// for any Kinosteer space without naming the template. Continuous (clearance-based)
/// checking against Kinosteer's own collision checker is collision::ContinuousMotionValidator.
///
/// Thread safety: as OMPL's DiscreteMotionValidator — both checkMotion() overloads keep no
/// state between calls (each allocates its own scratch state), so they may run
/// concurrently whenever the state validity checker may; the valid/invalid motion counters
/// are ompl::base::MotionValidator's plain integers, updated as OMPL's validators update them.

#include <ompl/base/MotionValidator.h>
#include <ompl/base/SpaceInformation.h>
#include <ompl/base/spaces/SE2StateSpace.h>

#include <algorithm>
#include <cmath>
#include <limits>
#include <queue>
#include <stdexcept>
#include <string>
#include <type_traits>
#include <utility>

#include "kinosteer/ompl/FootprintDisplacement.h"

namespace kinosteer
{
    /// The resolution of SteeringMotionValidator's footprint mode.
    struct FootprintResolution
    {
        /// r: the largest distance of a footprint point from the state's reference point,
        /// metres (≥ 0; 0 for a point robot).
        double radius{0.0};
        /// δ: the largest displacement of any footprint point between two checked states,
        /// metres; 0 (the default) takes the space's translation resolution at each call: the
        /// longest valid segment of the R² component (SE(2) spaces) or of the workspace
        /// (double integrator), i.e. what OMPL's DiscreteMotionValidator uses for positions.
        double maxDisplacement{0.0};
    };

    namespace detail
    {
        /// Whether a steering path carries a feasibility flag (the double integrator's
        /// FixedFinalStatePath::withinLimits): an infeasible connection is an invalid motion.
        template <class P, class = void>
        struct HasWithinLimits : std::false_type
        {
        };
        template <class P>
        struct HasWithinLimits<P, std::void_t<decltype(std::declval<const P &>().withinLimits)>> : std::true_type
        {
        };
    }  // namespace detail

    /// @tparam Space an SE2SteeringStateSpace (path(), validSegmentCount(Path),
    ///         interpolate(from, Path, t, state)) or a RealVectorSteeringStateSpace (path(),
    ///         validSegmentCount(Path), interpolate(Path, t, state)).
    template <class Space>
    class SteeringMotionValidator : public ompl::base::MotionValidator
    {
    public:
        using Path = typename Space::Path;

        /// Checks at the space's valid-segment resolution (validSegmentCount(Path)).
        /// @throws std::invalid_argument when the space information's state space is not a Space.
        explicit SteeringMotionValidator(ompl::base::SpaceInformation *si) : MotionValidator(si)
        {
            space_ = dynamic_cast<const Space *>(si->getStateSpace().get());
            if (!space_)
                throw std::invalid_argument("SteeringMotionValidator: the state space '" +
                                            si->getStateSpace()->getName() + "' is not of the expected type");
        }
        explicit SteeringMotionValidator(const ompl::base::SpaceInformationPtr &si)
          : SteeringMotionValidator(si.get())
        {
        }

        /// Footprint mode: a motion along a path with footprint speed bound S (see
        /// footprintSpeedBound) is checked at n = max(1, ⌈S/δ⌉) equally spaced fractions, so
        /// @f[ \|q(k/n) - q((k-1)/n)\| \le S/n \le \delta @f]
        /// for every footprint point q and every k: each point moves at most δ between two
        /// checked states.
        /// @throws std::invalid_argument when the state space is not a Space, or r or δ is
        ///         negative or not finite.
        SteeringMotionValidator(ompl::base::SpaceInformation *si, FootprintResolution resolution)
          : SteeringMotionValidator(si)
        {
            if (!(resolution.radius >= 0.0) || !std::isfinite(resolution.radius))
                throw std::invalid_argument("SteeringMotionValidator: the footprint radius must be finite and >= 0, got " +
                                            std::to_string(resolution.radius));
            if (!(resolution.maxDisplacement >= 0.0) || !std::isfinite(resolution.maxDisplacement))
                throw std::invalid_argument(
                    "SteeringMotionValidator: the largest displacement must be finite and >= 0 (0 = the space's "
                    "resolution), got " +
                    std::to_string(resolution.maxDisplacement));
            footprint_ = true;
            resolution_ = resolution;
        }
        SteeringMotionValidator(const ompl::base::SpaceInformationPtr &si, FootprintResolution resolution)
          : SteeringMotionValidator(si.get(), resolution)
        {
        }

        /// Whether the footprint mode is on, and its resolution.
        bool footprintMode() const { return footprint_; }
        const FootprintResolution &footprintResolution() const { return resolution_; }

        /// δ in use, metres: the given one, or the space's translation resolution (footprint mode).
        double maxDisplacement() const
        {
            if (resolution_.maxDisplacement > 0.0)
                return resolution_.maxDisplacement;
            if constexpr (std::is_base_of_v<ompl::base::SE2StateSpace, Space>)
                return space_->getSubspace(0)->getLongestValidSegmentLength();
            else
                return space_->workspaceSegmentLength();
        }

        /// Number of equal steps the motion along @p path is checked in (≥ 1).
        unsigned int checkCount(const Path &path) const
        {
            if (!footprint_)
                return std::max(1u, space_->validSegmentCount(path));
            const double steps = std::ceil(footprintSpeedBound(space_->steering(), path, resolution_.radius) /
                                           maxDisplacement());
            if (!(steps < static_cast<double>(std::numeric_limits<unsigned int>::max())))
                throw std::invalid_argument("SteeringMotionValidator: " + std::to_string(steps) +
                                            " checks for one motion (is the largest displacement too small?)");
            return std::max(1u, static_cast<unsigned int>(steps));
        }

        /// Checks s2 and the states along the path in bisection order (collisions are found
        /// early). s1 is assumed valid, as OMPL's validators assume.
        bool checkMotion(const ompl::base::State *s1, const ompl::base::State *s2) const override
        {
            if (!si_->isValid(s2))
                return record(false);
            const Path path = space_->path(s1, s2);
            if (!feasible(path))
                return record(false);
            const unsigned int nd = checkCount(path);
            if (nd < 2)
                return record(true);
            ompl::base::State *test = si_->allocState();
            std::queue<std::pair<unsigned int, unsigned int>> pos;
            pos.emplace(1u, nd - 1);
            bool ok = true;
            while (!pos.empty() && ok)
            {
                const auto [lo, hi] = pos.front();
                pos.pop();
                const unsigned int mid = lo + (hi - lo) / 2;
                along(s1, path, static_cast<double>(mid) / nd, test);
                if (!si_->isValid(test))
                    ok = false;
                else
                {
                    if (lo < mid)
                        pos.emplace(lo, mid - 1);
                    if (hi > mid)
                        pos.emplace(mid + 1, hi);
                }
            }
            si_->freeState(test);
            return record(ok);
        }

        /// Checks along the path in order. On failure lastValid.second is the fraction of
        /// the last state that passed (0 when the first check fails) and lastValid.first, if
        /// not null, receives that state.
        bool checkMotion(const ompl::base::State *s1, const ompl::base::State *s2,
                         std::pair<ompl::base::State *, double> &lastValid) const override
        {
            const Path path = space_->path(s1, s2);
            if (!feasible(path))
            {
                lastValid.second = 0.0;
                if (lastValid.first)
                    si_->copyState(lastValid.first, s1);
                return record(false);
            }
            const unsigned int nd = checkCount(path);
            ompl::base::State *test = si_->allocState();
            bool ok = true;
            for (unsigned int j = 1; j <= nd && ok; ++j)
            {
                if (j == nd)
                    si_->copyState(test, s2);
                else
                    along(s1, path, static_cast<double>(j) / nd, test);
                if (!si_->isValid(test))
                {
                    lastValid.second = static_cast<double>(j - 1) / nd;
                    if (lastValid.first)
                        along(s1, path, lastValid.second, lastValid.first);
                    ok = false;
                }
            }
            si_->freeState(test);
            return record(ok);
        }

    private:
        bool record(bool ok) const
        {
            if (ok)
                ++valid_;
            else
                ++invalid_;
            return ok;
        }

        static bool feasible(const Path &path)
        {
            if constexpr (detail::HasWithinLimits<Path>::value)
                return path.withinLimits;
            else
                return true;
        }

        /// The state at fraction @p t of @p path from @p s1.
        void along(const ompl::base::State *s1, const Path &path, double t, ompl::base::State *out) const
        {
            if constexpr (std::is_base_of_v<ompl::base::SE2StateSpace, Space>)
                space_->interpolate(s1, path, t, out);
            else
                space_->interpolate(path, t, out);
        }

        const Space *space_{nullptr};
        bool footprint_{false};
        FootprintResolution resolution_{};
    };
}  // namespace kinosteer
