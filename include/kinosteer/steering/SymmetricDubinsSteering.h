// SPDX-License-Identifier: BSD-3-Clause
#pragma once
/// @file SymmetricDubinsSteering.h
/// The steering of kinosteer::DubinsStateSpace: the forward Dubins path, or — in symmetric
/// mode, OMPL's `DubinsStateSpace(ρ, true)` (OMPL.app's `statespace = dubinssymmetric`) —
/// the shorter of the forward Dubins paths a→b and b→a, the latter driven backwards.
/// Pure math on kinosteer::DubinsSteering: no OMPL, no allocation.

#include <algorithm>

#include "kinosteer/steering/CarPath.h"
#include "kinosteer/steering/CarPathTurning.h"
#include "kinosteer/steering/Pose2.h"
#include "kinosteer/steering/DubinsSteering.h"

namespace kinosteer
{
    /// Dubins steering, optionally symmetrized.
    ///
    /// With f(a, b) the forward Dubins length (DubinsSteering::distance), the symmetric cost is
    /// @f[ d(a, b) = \min\bigl(f(a, b),\, f(b, a)\bigr) = d(b, a), @f]
    /// and the path from a to b is the forward Dubins path a→b when f(a, b) < f(b, a), else the
    /// forward path b→a traversed backwards (reversed()): its segments in reverse order with
    /// negated signed lengths, a CarPath from a that ends at b. On an exact tie
    /// f(a, b) = f(b, a) the path is the forward one from the lexicographically smaller pose
    /// (x, then y, then θ), so that a→b and b→a follow the same curve in every case
    /// (hasSymmetricInterpolate() holds exactly; OMPL 1.5.2 takes the forward path a→b on
    /// ties, which makes a→b and b→a differ there).
    ///
    /// What holds in symmetric mode (tests/dubins/SymmetricDubins_test.cpp):
    /// - symmetric(): d(a, b) == d(b, a) bitwise, and interpolate(a, b, t) follows the curve
    ///   of interpolate(b, a, 1 − t);
    /// - metric(): false. The triangle inequality fails: a forward hop a→m followed by a
    ///   backward hop m→b is a path with a cusp that neither forward Dubins path between a and b
    ///   can match (OMPL says so too: isMetricSpace() is false, "the distance no longer
    ///   satisfies the triangle inequality");
    /// - geodesic(): false. A sub-path of the chosen path need not be the chosen path of its
    ///   end points: when the chosen path is forward and its first arc turns θ > π, the point
    ///   m at the arc's end is reached from a backwards at cost ρ(2π − θ) < ρθ, so
    ///   d(a, m) + d(m, b) < d(a, b) (measured: on ~2.6 % of random pairs at the midpoint, and
    ///   OMPL's "continued interpolation" check fails on ~1.3 %).
    /// The path from a to b still ends at b and every connection is a path the car can drive
    /// (forward or reverse at curvature ≤ 1/ρ), at least as long as the Euclidean distance.
    ///
    /// With symmetric = false it is exactly DubinsSteering (asymmetric, not metric, geodesic).
    class SymmetricDubinsSteering
    {
    public:
        using Path = DubinsPath;

        /// @param turningRadius ρ > 0 in metres.
        /// @param symmetric take the shorter of the two directions (OMPL's isSymmetric).
        /// @throws std::invalid_argument if ρ is not finite and positive.
        explicit SymmetricDubinsSteering(double turningRadius = 1.0, bool symmetric = true)
          : forward_(turningRadius), symmetric_(symmetric)
        {
        }

        double turningRadius() const { return forward_.turningRadius(); }
        /// Whether costs and paths are symmetrized.
        bool isSymmetric() const { return symmetric_; }
        /// The forward-only Dubins steering this is built on.
        const DubinsSteering &forward() const { return forward_; }

        /// The path of @p p driven backwards: the same curve from its end to its start,
        /// segments in reverse order with negated signed lengths (same word, same radius).
        static DubinsPath reversed(const DubinsPath &p)
        {
            DubinsPath r;
            r.word = p.word;
            r.path.radius = p.path.radius;
            r.path.count = p.path.count;
            for (std::size_t i = 0; i < p.path.count; ++i)
            {
                const CarSegment &s = p.path.segments[p.path.count - 1 - i];
                r.path.segments[i] = CarSegment{s.type, -s.length};
            }
            return r;
        }

        /// Whether @p p is driven in reverse (a b→a path traversed backwards).
        static bool isReversed(const DubinsPath &p) { return p.path.reverseLength() > 0.0; }

        /// The path from @p from to @p to (see the class comment); it ends at @p to to the
        /// accuracy of DubinsSteering::solve (1e-9 of ρ + the distance).
        /// @throws std::invalid_argument if a pose is not finite.
        DubinsPath solve(const Pose2 &from, const Pose2 &to) const
        {
            DubinsPath ab = forward_.solve(from, to);
            if (!symmetric_)
                return ab;
            const DubinsPath ba = forward_.solve(to, from);
            const double lab = ab.length(), lba = ba.length();
            if (lab < lba || (lab == lba && !lexLess(to, from)))
                return ab;
            return reversed(ba);
        }

        /// min(f(from, to), f(to, from)) in symmetric mode, else f(from, to); metres.
        /// @throws std::invalid_argument if a pose is not finite.
        double distance(const Pose2 &from, const Pose2 &to) const
        {
            const double ab = forward_.distance(from, to);
            return symmetric_ ? std::min(ab, forward_.distance(to, from)) : ab;
        }

        // --- the Steering concept of SE2SteeringStateSpace
        double cost(const DubinsPath &p) const { return p.length(); }
        double cost(const Pose2 &from, const Pose2 &to) const { return distance(from, to); }
        /// Arc length Σ|lᵢ|, metres (either gear).
        double length(const DubinsPath &p) const { return p.length(); }
        /// Total absolute turning Σ|lᵢ|/ρ over the arcs, radians (carPathTurning).
        double turning(const DubinsPath &p) const { return carPathTurning(p.path); }
        /// The pose at @p fraction of the arc length (the car may be driving backwards).
        Pose2 sample(const Pose2 &from, const DubinsPath &p, double fraction) const
        {
            return poseAlong(from, p.path, fraction * p.length());
        }
        /// d ≤ f(a, b), so DubinsSteering's bound d + (2 + 4π)ρ holds in both modes.
        double costBound(double diagonal) const { return forward_.costBound(diagonal); }
        bool symmetric() const { return symmetric_; }
        bool metric() const { return false; }
        bool geodesic() const { return !symmetric_; }

    private:
        static bool lexLess(const Pose2 &a, const Pose2 &b)
        {
            if (a.x != b.x)
                return a.x < b.x;
            if (a.y != b.y)
                return a.y < b.y;
            return a.theta < b.theta;
        }

        DubinsSteering forward_;
        bool symmetric_;
    };
}  // namespace kinosteer
