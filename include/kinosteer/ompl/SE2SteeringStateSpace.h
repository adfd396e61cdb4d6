// SPDX-License-Identifier: BSD-3-Clause
#pragma once
/// @file SE2SteeringStateSpace.h
/// The generic OMPL adapter for systems on SE(2) with an analytical steering function:
/// `distance()` is the steering cost, `interpolate()` follows the exact steering path, and
/// `validSegmentCount()` follows the path's arc length and its turning, never below OMPL's
/// own SE(2) rule. Every geometric planner (RRT, RRT*, KPIECE1, SST, PRM*, BIT*, …) then
/// connects states analytically.
///
/// A Steering type provides (all const, all allocation-free):
/// @code
///   using Path = ...;                                   // trivially copyable
///   Path solve(const Pose2 &from, const Pose2 &to) const;   // throws std::invalid_argument on non-finite input
///   double cost(const Path &) const;                     // what distance() returns
///   // optional: double cost(const Pose2 &from, const Pose2 &to) const — the same value
///   // without building the path (distance() prefers it)
///   double length(const Path &) const;                   // workspace arc length, metres
///   double turning(const Path &) const;                  // total absolute turning Σ|Δθ|, rad (≥ |wrap(θ_end − θ_start)|)
///   Pose2 sample(const Pose2 &from, const Path &, double fraction) const;  // fraction ∈ [0, 1]
///   double costBound(double diagonal) const;             // ≥ cost of any path inside a box with this diagonal
///   bool symmetric() const;                              // cost(a→b) == cost(b→a)
///   bool metric() const;                                 // symmetric and the triangle inequality holds
///   bool geodesic() const;                               // paths are optimal, so sub-paths are optimal too
/// @endcode

#include <ompl/base/spaces/SE2StateSpace.h>

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <type_traits>
#include <utility>

#include "kinosteer/ompl/DistanceMemo.h"
#include "kinosteer/steering/Angle.h"
#include "kinosteer/steering/Pose2.h"

namespace kinosteer
{
    /// Reads the pose of an SE(2) state.
    inline Pose2 poseOf(const ompl::base::State *s)
    {
        const auto *se2 = s->as<ompl::base::SE2StateSpace::StateType>();
        return Pose2{se2->getX(), se2->getY(), se2->getYaw()};
    }

    /// Writes a pose into an SE(2) state, heading wrapped to [−π, π).
    inline void setPose(ompl::base::State *s, const Pose2 &p)
    {
        auto *se2 = s->as<ompl::base::SE2StateSpace::StateType>();
        se2->setXY(p.x, p.y);
        se2->setYaw(wrapPi(p.theta));
    }

    /// OMPL state space type ids of Kinosteer's spaces (above OMPL's own).
    ///
    /// **The type-id rule.** OMPL 1.5.2 keys one behaviour on the type id: with the default
    /// PathLengthOptimizationObjective, informed planners (BIT*, ABIT*, AIT*, InformedRRT*,
    /// SORRT*, RRT*/RRTXstatic with informed sampling) build a PathLengthDirectInfSampler, which
    /// accepts STATE_SPACE_SE2 (and R^n, SE(3)) and keeps only states inside the Euclidean
    /// ellipse ‖p − p_start‖ + ‖p_goal − p‖ < c of the positions, any heading. That is
    /// admissible exactly when every connection costs at least the Euclidean distance of its
    /// positions. So a space reports ompl::base::STATE_SPACE_SE2 when that holds and keeps its
    /// Kinosteer id otherwise, so that OMPL refuses (throws) rather than silently discarding
    /// states on improving paths:
    /// - Dubins: STATE_SPACE_SE2 (cost = length ≥ ‖Δp‖);
    /// - Reeds–Shepp: STATE_SPACE_SE2 when reverse_weight ≥ 1 (cost ≥ L_f + L_r ≥ ‖Δp‖; a cusp
    ///   cost only adds), else STATE_SPACE_KINOSTEER_REEDS_SHEPP (a reverse move of length L
    ///   costs w·L < L);
    /// - unicycle sinusoid: STATE_SPACE_SE2 when v_max ≤ 1 m/s (cost = duration T ≥ ‖Δp‖/v_max
    ///   ≥ ‖Δp‖ numerically), else STATE_SPACE_KINOSTEER_UNICYCLE_SINUSOID;
    /// - fixed-final-state double integrator: STATE_SPACE_KINOSTEER_DOUBLE_INTEGRATOR (a coasting
    ///   state covers ‖v‖τ metres for a cost ≈ τ: no Euclidean bound);
    /// - LQR double integrator: STATE_SPACE_KINOSTEER_LQR_DOUBLE_INTEGRATOR (a squared norm: no
    ///   positive lower bound of a chain's cost at all).
    /// kinosteer::informedSamplingUnsupportedWithDefaultObjective() states the reason per space,
    /// and kinosteer::SteeringPathLengthObjective (ompl/SteeringInformedSampler.h) gives informed
    /// sampling with admissible bounds on all of them but the LQR space. Generic code that needs
    /// a space's knowledge asks its hooks (SteeringSpaceHooks.h: one dynamic_cast to the
    /// interface), never the type id and never a concrete space's class.
    enum KinosteerStateSpaceType
    {
        STATE_SPACE_KINOSTEER_DUBINS = ompl::base::STATE_SPACE_TYPE_COUNT + 100,  ///< unused: Dubins is SE(2)
        STATE_SPACE_KINOSTEER_REEDS_SHEPP,                                        ///< reverse_weight < 1
        STATE_SPACE_KINOSTEER_UNICYCLE_SINUSOID,                                  ///< v_max > 1 m/s
        STATE_SPACE_KINOSTEER_DOUBLE_INTEGRATOR,                                  ///< fixed final state
        STATE_SPACE_KINOSTEER_LQR_DOUBLE_INTEGRATOR                               ///< LQR cost-to-go
    };

    namespace detail
    {
        /// Whether Steering has a direct `double cost(const Pose2 &, const Pose2 &)` that
        /// skips building the path (distance() then uses it).
        template <class S, class = void>
        struct HasDirectCost : std::false_type
        {
        };
        template <class S>
        struct HasDirectCost<S, std::void_t<decltype(std::declval<const S &>().cost(std::declval<const Pose2 &>(),
                                                                                        std::declval<const Pose2 &>()))>>
          : std::true_type
        {
        };
    }  // namespace detail

    /// SE(2) state space whose geometry is the steering function of @p Steering.
    template <class Steering>
    class SE2SteeringStateSpace : public ompl::base::SE2StateSpace
    {
    public:
        using Path = typename Steering::Path;

        explicit SE2SteeringStateSpace(Steering steering) : steering_(std::move(steering)) {}

        /// The steering function this space is built on.
        const Steering &steering() const { return steering_; }

        /// The optimal path between two states.
        Path path(const ompl::base::State *from, const ompl::base::State *to) const
        {
            return steering_.solve(poseOf(from), poseOf(to));
        }

        /// The steering cost from @p s1 to @p s2; a repeat of a recent question on the same
        /// thread is answered from the distance memo (DistanceMemo.h) with the same value.
        double distance(const ompl::base::State *s1, const ompl::base::State *s2) const override
        {
            const Pose2 a = poseOf(s1), b = poseOf(s2);
            if (!memo_)
                return solveCost(a, b);
            return detail::DistanceMemo::get(memoOwner_, a, b, [&] { return solveCost(a, b); });
        }

        /// Turns the distance memo off (on by default), e.g. to time the solver alone.
        void setDistanceMemo(bool on) { memo_ = on; }
        /// Whether distance() uses the memo.
        bool distanceMemo() const { return memo_; }

        void interpolate(const ompl::base::State *from, const ompl::base::State *to, double t,
                         ompl::base::State *state) const override
        {
            if (t <= 0.0)
            {
                copyState(state, from);
                return;
            }
            if (t >= 1.0)
            {
                copyState(state, to);
                return;
            }
            const Pose2 start = poseOf(from);
            const Path p = steering_.solve(start, poseOf(to));
            setPose(state, steering_.sample(start, p, t));
        }

        /// Interpolates along an already solved path (what motion validators use).
        void interpolate(const ompl::base::State *from, const Path &p, double t, ompl::base::State *state) const
        {
            const Pose2 start = poseOf(from);
            setPose(state, steering_.sample(start, p, t < 0.0 ? 0.0 : (t > 1.0 ? 1.0 : t)));
        }

        /// Number of segments a motion is checked in. With L the path's workspace arc length,
        /// Θ its total absolute turning (Steering::turning), δ_pos and δ_θ the longest valid
        /// segment lengths of the R² and SO(2) components and f, f_pos, f_θ the valid segment
        /// count factors of this space and of the components:
        /// @f[ n = f\cdot\max\bigl(1,\; f_{pos}\lceil L'/\delta_{pos}\rceil,\; f_\theta\lceil \Theta'/\delta_\theta\rceil\bigr),
        ///     \quad L' = \max(L, \|p_2 - p_1\|),\; \Theta' = \max(\Theta, |\mathrm{wrap}(\theta_2 - \theta_1)|). @f]
        /// OMPL's SE2StateSpace, DubinsStateSpace and ReedsSheppStateSpace use
        /// CompoundStateSpace's rule max(f_pos⌈‖Δp‖/δ_pos⌉, f_θ⌈|Δθ|/δ_θ⌉) with the same
        /// components; ‖Δp‖ and |Δθ| enter L', Θ' through the components' own distance(), so
        /// n is never below OMPL's count for the same bounds and fraction (a U-turn gets as
        /// many checks for its turning as OMPL gives it, not only for its length).
        unsigned int validSegmentCount(const ompl::base::State *s1, const ompl::base::State *s2) const override
        {
            const auto *c1 = s1->as<ompl::base::CompoundState>();
            const auto *c2 = s2->as<ompl::base::CompoundState>();
            return segmentCount(path(s1, s2), components_[0]->distance(c1->components[0], c2->components[0]),
                                components_[1]->distance(c1->components[1], c2->components[1]));
        }

        /// The same rule for an already solved path (what motion validators use); the chord
        /// ‖Δp‖ and |wrap(Δθ)| are taken from the path's own end (sampled from the origin).
        unsigned int validSegmentCount(const Path &p) const
        {
            const Pose2 end = steering_.sample(Pose2{}, p, 1.0);
            return segmentCount(p, std::sqrt(end.x * end.x + end.y * end.y), std::fabs(wrapPi(end.theta)));
        }
        /// An upper bound of the steering cost between any two states inside the bounds.
        double getMaximumExtent() const override
        {
            const auto &b = getBounds();
            const double dx = b.high[0] - b.low[0];
            const double dy = b.high[1] - b.low[1];
            return steering_.costBound(std::sqrt(dx * dx + dy * dy));
        }

        bool isMetricSpace() const override { return steering_.metric(); }
        bool hasSymmetricDistance() const override { return steering_.symmetric(); }
        bool hasSymmetricInterpolate() const override { return steering_.symmetric(); }

        /// OMPL's checks at 1e-9, interpolation checks included; symmetry and the midpoint
        /// (triangle) equality are checked exactly when the steering claims them.
        void sanityChecks() const override
        {
            unsigned int flags = ~0u;
            if (!steering_.symmetric())
                flags &= ~ompl::base::StateSpace::STATESPACE_DISTANCE_SYMMETRIC;
            // OMPL's "triangle inequality" check is d(a, m) + d(m, b) = d(a, b) at the midpoint m
            // of interpolate(a, b): it holds exactly when the paths are optimal.
            if (!steering_.geodesic())
                flags &= ~ompl::base::StateSpace::STATESPACE_TRIANGLE_INEQUALITY;
            ompl::base::StateSpace::sanityChecks(kSanityZero, kSanityEps, flags);
        }
        using ompl::base::SE2StateSpace::sanityChecks;

        /// Tolerances of sanityChecks(): the 1e-9 the steering functions are tested to.
        static constexpr double kSanityZero = 1e-12;
        static constexpr double kSanityEps = 1e-9;

    protected:
        Steering steering_;

        /// The cost without the memo.
        double solveCost(const Pose2 &a, const Pose2 &b) const
        {
            if constexpr (detail::HasDirectCost<Steering>::value)
                return steering_.cost(a, b);
            else
                return steering_.cost(steering_.solve(a, b));
        }

    private:
        std::uint64_t memoOwner_{detail::DistanceMemo::newOwner()};
        bool memo_{true};

        /// The rule of validSegmentCount() for a path whose end points are @p chord metres
        /// and @p headingChange radians apart.
        unsigned int segmentCount(const Path &p, double chord, double headingChange) const
        {
            const ompl::base::StateSpace &position = *components_[0];
            const ompl::base::StateSpace &heading = *components_[1];
            const double length = std::max(steering_.length(p), chord);
            const double turning = std::max(steering_.turning(p), headingChange);
            const unsigned int byLength = position.getValidSegmentCountFactor() *
                static_cast<unsigned int>(std::ceil(length / position.getLongestValidSegmentLength()));
            const unsigned int byTurning = heading.getValidSegmentCountFactor() *
                static_cast<unsigned int>(std::ceil(turning / heading.getLongestValidSegmentLength()));
            return longestValidSegmentCountFactor_ * std::max({1u, byLength, byTurning});
        }
    };
}  // namespace kinosteer
