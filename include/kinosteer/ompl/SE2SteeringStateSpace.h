#pragma once
/// @file SE2SteeringStateSpace.h
/// The generic OMPL adapter for systems on SE(2) with an analytical steering function:
/// `distance()` is the steering cost, `interpolate()` follows the exact steering path, and
/// `validSegmentCount()` follows the path's arc length. Every geometric planner (RRT, RRT*,
/// KPIECE1, SST, PRM*, BIT*, …) then connects states analytically.
///
/// A Steering type provides (all const, all allocation-free):
/// @code
///   using Path = ...;                                   // trivially copyable
///   Path solve(const Pose2 &from, const Pose2 &to) const;   // throws std::invalid_argument on non-finite input
///   double cost(const Path &) const;                     // what distance() returns
///   // optional: double cost(const Pose2 &from, const Pose2 &to) const — the same value
///   // without building the path (distance() prefers it)
///   double length(const Path &) const;                   // workspace arc length, metres
///   Pose2 sample(const Pose2 &from, const Path &, double fraction) const;  // fraction ∈ [0, 1]
///   double costBound(double diagonal) const;             // ≥ cost of any path inside a box with this diagonal
///   bool symmetric() const;                              // cost(a→b) == cost(b→a)
///   bool metric() const;                                 // symmetric and the triangle inequality holds
///   bool geodesic() const;                               // paths are optimal, so sub-paths are optimal too
/// @endcode

#include <ompl/base/spaces/SE2StateSpace.h>

#include <cmath>
#include <type_traits>
#include <utility>

#include "kinosteer/core/Angle.h"
#include "kinosteer/core/Pose2.h"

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
    enum KinosteerStateSpaceType
    {
        STATE_SPACE_KINOSTEER_DUBINS = ompl::base::STATE_SPACE_TYPE_COUNT + 100,
        STATE_SPACE_KINOSTEER_REEDS_SHEPP,
        STATE_SPACE_KINOSTEER_UNICYCLE_SINUSOID,
        STATE_SPACE_KINOSTEER_DOUBLE_INTEGRATOR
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

        double distance(const ompl::base::State *s1, const ompl::base::State *s2) const override
        {
            if constexpr (detail::HasDirectCost<Steering>::value)
                return steering_.cost(poseOf(s1), poseOf(s2));
            else
                return steering_.cost(path(s1, s2));
        }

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

        /// Number of segments a motion is checked in: follows the path's arc length.
        unsigned int validSegmentCount(const ompl::base::State *s1, const ompl::base::State *s2) const override
        {
            return validSegmentCount(path(s1, s2));
        }

        unsigned int validSegmentCount(const Path &p) const
        {
            return longestValidSegmentCountFactor_ *
                   static_cast<unsigned int>(std::ceil(steering_.length(p) / longestValidSegment_));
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
    };
}  // namespace kinosteer
