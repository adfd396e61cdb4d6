// SPDX-License-Identifier: BSD-3-Clause
#pragma once
/// @file RealVectorSteeringStateSpace.h
/// The generic OMPL adapter for systems on Rⁿ with an analytical steering function — the
/// Rⁿ counterpart of SE2SteeringStateSpace: `distance()` is the steering cost,
/// `interpolate()` follows the exact steering trajectory, and `validSegmentCount()`
/// follows the trajectory's workspace length, never below OMPL's RealVectorStateSpace rule.
/// Every geometric planner then connects states analytically.
///
/// A Steering type provides (all const, all allocation-free):
/// @code
///   static constexpr unsigned int kDimension;            // n
///   using Vector = Eigen::Matrix<double, n, 1>;
///   using Path = ...;                                    // trivially copyable
///   Path solve(const Vector &from, const Vector &to) const;   // throws std::invalid_argument on non-finite input
///   double cost(const Path &) const;                     // what distance() returns
///   double length(const Path &) const;                   // workspace length, same units as lengthBound
///   Vector sample(const Path &, double fraction) const;  // fraction ∈ [0, 1]
///   double costBound(const Vector &low, const Vector &high) const;   // ≥ cost of any connection inside the box
///   double lengthBound(const Vector &low, const Vector &high) const; // workspace extent, for the segment length
///   bool symmetric() const;                              // cost(a→b) == cost(b→a)
///   bool metric() const;                                 // symmetric and the triangle inequality holds
///   bool geodesic() const;                               // sub-paths of optimal paths are optimal
/// @endcode

#include <ompl/base/spaces/RealVectorStateSpace.h>

#include <Eigen/Core>

#include <algorithm>
#include <cmath>
#include <stdexcept>
#include <string>
#include <utility>

namespace kinosteer
{
    /// Rⁿ state space whose geometry is the steering function of @p Steering.
    template <class Steering>
    class RealVectorSteeringStateSpace : public ompl::base::RealVectorStateSpace
    {
    public:
        static constexpr unsigned int kDimension = Steering::kDimension;
        using Vector = typename Steering::Vector;
        using Path = typename Steering::Path;

        explicit RealVectorSteeringStateSpace(Steering steering)
          : ompl::base::RealVectorStateSpace(kDimension), steering_(std::move(steering))
        {
        }

        /// The steering function this space is built on.
        const Steering &steering() const { return steering_; }

        /// The coordinates of a state (no allocation).
        static Vector vectorOf(const ompl::base::State *s)
        {
            return Eigen::Map<const Vector>(s->as<StateType>()->values);
        }
        /// Writes coordinates into a state.
        static void setVector(ompl::base::State *s, const Vector &x)
        {
            Eigen::Map<Vector>(s->as<StateType>()->values) = x;
        }

        /// The optimal connection between two states.
        Path path(const ompl::base::State *from, const ompl::base::State *to) const
        {
            return steering_.solve(vectorOf(from), vectorOf(to));
        }

        double distance(const ompl::base::State *s1, const ompl::base::State *s2) const override
        {
            return steering_.cost(path(s1, s2));
        }

        /// The state at time fraction @p t of the optimal connection. @p state may alias
        /// @p from or @p to (both are read before it is written).
        void interpolate(const ompl::base::State *from, const ompl::base::State *to, double t,
                         ompl::base::State *state) const override
        {
            if (t <= 0.0)
            {
                if (state != from)
                    copyState(state, from);
                return;
            }
            if (t >= 1.0)
            {
                if (state != to)
                    copyState(state, to);
                return;
            }
            const Path p = path(from, to);
            setVector(state, steering_.sample(p, t));
        }

        /// Interpolates along an already solved path (what motion validators use).
        void interpolate(const Path &p, double t, ompl::base::State *state) const
        {
            setVector(state, steering_.sample(p, std::clamp(t, 0.0, 1.0)));
        }

        /// Number of segments a motion is checked in. With L the trajectory's workspace length
        /// (Steering::length), δ the longest-valid-segment fraction of the workspace extent
        /// (Steering::lengthBound), δ_n the same fraction of the diagonal of the whole box in
        /// Rⁿ and f the valid segment count factor:
        /// @f[ n = f\cdot\max\bigl(1,\; \lceil L/\delta\rceil,\; \lceil \|x_2 - x_1\|/\delta_n\rceil\bigr). @f]
        /// The last term is OMPL's RealVectorStateSpace rule for the same bounds and fraction
        /// (its getMaximumExtent() is that diagonal; ‖·‖ is RealVectorStateSpace::distance),
        /// so n is never below OMPL's count.
        unsigned int validSegmentCount(const ompl::base::State *s1, const ompl::base::State *s2) const override
        {
            return segmentCount(path(s1, s2), ompl::base::RealVectorStateSpace::distance(s1, s2));
        }

        /// The same rule for an already solved path (what motion validators use); the chord
        /// ‖x₂ − x₁‖ is taken from the path's own ends.
        unsigned int validSegmentCount(const Path &p) const
        {
            return segmentCount(p, (steering_.sample(p, 1.0) - steering_.sample(p, 0.0)).norm());
        }

        /// An upper bound of the steering cost between any two states inside the bounds.
        double getMaximumExtent() const override
        {
            Vector low, high;
            boundsOf(low, high);
            return steering_.costBound(low, high);
        }

        /// Base setup, then the segment length: the longest-valid-segment fraction of the
        /// workspace extent (OMPL would take it of getMaximumExtent(), a cost).
        void setup() override
        {
            ompl::base::RealVectorStateSpace::setup();
            Vector low, high;
            boundsOf(low, high);
            segmentLength_ = longestValidSegmentFraction_ * steering_.lengthBound(low, high);
            if (!(segmentLength_ > 0.0))
                throw std::invalid_argument("RealVectorSteeringStateSpace: the bounds give no workspace extent");
            stateSegmentLength_ = longestValidSegmentFraction_ * ompl::base::RealVectorStateSpace::getMaximumExtent();
        }

        /// Longest valid segment of the workspace, metres: the fraction of Steering::lengthBound
        /// (set by setup()).
        double workspaceSegmentLength() const { return segmentLength_; }

        bool isMetricSpace() const override { return steering_.metric(); }
        bool hasSymmetricDistance() const override { return steering_.symmetric(); }
        bool hasSymmetricInterpolate() const override { return steering_.symmetric(); }

        /// OMPL's checks with tolerance kSanityEps; symmetry and the midpoint (triangle)
        /// equality only when the steering claims them. Interpolation is then checked here
        /// in the Euclidean norm of Rⁿ rather than with distance(): a steering cost need not
        /// be continuous on the diagonal (the double integrator's is not), so comparing two
        /// rounding-level different states by their cost tells nothing.
        /// @throws ompl::Exception naming the failed check.
        void sanityChecks() const override
        {
            unsigned int flags = ~0u & ~ompl::base::StateSpace::STATESPACE_INTERPOLATION;
            if (!steering_.symmetric())
                flags &= ~ompl::base::StateSpace::STATESPACE_DISTANCE_SYMMETRIC;
            if (!steering_.geodesic())
                flags &= ~ompl::base::StateSpace::STATESPACE_TRIANGLE_INEQUALITY;
            ompl::base::StateSpace::sanityChecks(kSanityZero, kSanityEps, flags);
            checkInterpolation();
        }
        using ompl::base::RealVectorStateSpace::sanityChecks;

        /// Interpolation checks (Euclidean): t = 0 and t = 1 return the end states exactly,
        /// and interpolate(interpolate(a, b, ½), b, ½) = interpolate(a, b, ¾) within
        /// kSanityEps·(1 + ‖x‖), with aliased state arguments.
        /// @throws ompl::Exception naming the failed check.
        void checkInterpolation(unsigned int count = 1000) const
        {
            auto sampler = allocStateSampler();
            ompl::base::State *a = allocState(), *b = allocState(), *c = allocState();
            std::string failure;
            for (unsigned int i = 0; i < count && failure.empty(); ++i)
            {
                sampler->sampleUniform(a);
                sampler->sampleUniform(b);
                interpolate(a, b, 0.0, c);
                if (vectorOf(c) != vectorOf(a))
                    failure = "interpolation at t = 0 changed the start state";
                interpolate(a, b, 1.0, c);
                if (vectorOf(c) != vectorOf(b))
                    failure = "interpolation at t = 1 is not the goal state";
                interpolate(a, b, 0.5, c);
                interpolate(c, b, 0.5, c);  // aliased output
                const Vector viaMid = vectorOf(c);
                interpolate(a, b, 0.75, c);
                const Vector direct = vectorOf(c);
                if ((viaMid - direct).norm() > kSanityEps * (1.0 + direct.norm()))
                    failure = "continued interpolation differs from direct interpolation by " +
                              std::to_string((viaMid - direct).norm());
            }
            freeState(a);
            freeState(b);
            freeState(c);
            if (!failure.empty())
                throw ompl::Exception(getName() + ": " + failure);
        }

        /// Tolerances of sanityChecks(): the 1e-9 the steering functions are tested to.
        static constexpr double kSanityZero = 1e-12;
        static constexpr double kSanityEps = 1e-9;

    protected:
        /// The bounds as two corner vectors.
        void boundsOf(Vector &low, Vector &high) const
        {
            const auto &b = getBounds();
            for (unsigned int i = 0; i < kDimension; ++i)
            {
                low(i) = b.low[i];
                high(i) = b.high[i];
            }
        }

        Steering steering_;
        double segmentLength_{1.0};
        /// OMPL's longest valid segment: the fraction of the diagonal of the box in Rⁿ.
        double stateSegmentLength_{1.0};

    private:
        /// The rule of validSegmentCount() for a trajectory whose ends are @p chord apart in Rⁿ.
        unsigned int segmentCount(const Path &p, double chord) const
        {
            const double byLength = std::ceil(steering_.length(p) / segmentLength_);
            const double byChord = std::ceil(chord / stateSegmentLength_);
            return longestValidSegmentCountFactor_ * static_cast<unsigned int>(std::max({1.0, byLength, byChord}));
        }
    };
}  // namespace kinosteer
