// SPDX-License-Identifier: BSD-3-Clause
#pragma once
/// @file DubinsSteering.h
/// Shortest paths of the Dubins car (forward motion only, turning radius ρ): the six words
/// LSL, RSR, LSR, RSL, RLR, LRL (Dubins 1957; classification of Shkel & Lumelsky 2001).
/// Pure math: no OMPL, no allocation.

#include <array>
#include <cstddef>

#include "kinosteer/steering/CarPath.h"
#include "kinosteer/steering/CarPathTurning.h"
#include "kinosteer/steering/Pose2.h"

namespace kinosteer
{
    /// The six Dubins words, all segments driven forward.
    enum class DubinsWord : std::uint8_t
    {
        LSL,
        RSR,
        LSR,
        RSL,
        RLR,
        LRL
    };

    /// "LSL", "RSR", …
    const char *toString(DubinsWord w);

    /// A Dubins path: its word and the path itself (segment lengths in metres, all ≥ 0).
    struct DubinsPath
    {
        DubinsWord word{DubinsWord::LSL};
        CarPath path;

        double length() const { return path.length(); }
    };

    /// Dubins steering for one turning radius.
    ///
    /// In the start frame scaled by 1/ρ the goal is (x, y, φ). With the start's left and
    /// right turning circles centred at (0, ±1) and the goal's at (x ∓ sin φ, y ± cos φ):
    /// - LSL joins the two left circles by their outer tangent: with
    ///   A = (x − sin φ, y − 1 + cos φ), t = ∠A, u = |A|, v = φ − t (angles mod 2π);
    /// - LSR uses the inner tangent: B = (x + sin φ, y − 1 − cos φ), u = √(|B|² − 4),
    ///   t = ∠B + atan2(2, u), v = t − φ;
    /// - LRL (|A| ≤ 4) passes through a right circle touching both left circles, on the
    ///   side that makes its arc p = π + 2δ > π, δ = atan2(√(4 − |A|²/4), |A|/2):
    ///   t = ∠A + δ + π/2, v = φ − t + p;
    /// - RSR, RSL, RLR are the mirror images (y, φ ↦ −y, −φ, L ↔ R).
    /// All mod-2π reductions go through wrapTwoPi, so rounding never adds a full loop.
    class DubinsSteering
    {
    public:
        using Path = DubinsPath;

        /// @param turningRadius ρ > 0 in metres.
        /// @throws std::invalid_argument if ρ is not finite and positive.
        explicit DubinsSteering(double turningRadius = 1.0);

        double turningRadius() const { return rho_; }

        /// The shortest path from @p from to @p to.
        /// Poses that coincide to kCoincident (relative to ρ, and radians) give an empty path.
        /// @throws std::invalid_argument if a pose is not finite.
        DubinsPath solve(const Pose2 &from, const Pose2 &to) const;

        /// Length of the shortest path, metres (solve(from, to).length(), without building the path).
        /// @throws std::invalid_argument if a pose is not finite.
        double distance(const Pose2 &from, const Pose2 &to) const;

        /// At most this many words connect two poses (candidates()).
        static constexpr std::size_t kMaxCandidates = 6;

        /// All words that connect the poses, shortest first. Returns how many were written
        /// into @p out (at most kMaxCandidates).
        std::size_t candidates(const Pose2 &from, const Pose2 &to, std::array<DubinsPath, kMaxCandidates> &out) const;

        /// The pose at arc length @p s (metres, clamped to the path) along @p path from @p from.
        Pose2 poseAt(const Pose2 &from, const DubinsPath &path, double s) const
        {
            return poseAlong(from, path.path, s);
        }

        // --- the Steering concept of SE2SteeringStateSpace
        double cost(const DubinsPath &p) const { return p.length(); }
        double cost(const Pose2 &from, const Pose2 &to) const { return distance(from, to); }
        double length(const DubinsPath &p) const { return p.length(); }
        /// Total absolute turning Σ|lᵢ|/ρ over the arcs, radians (carPathTurning).
        double turning(const DubinsPath &p) const { return carPathTurning(p.path); }
        Pose2 sample(const Pose2 &from, const DubinsPath &p, double fraction) const
        {
            return poseAlong(from, p.path, fraction * p.length());
        }
        /// Upper bound of the Dubins distance between points at most @p diagonal apart:
        /// the LSL path has t, v < 2π and u ≤ d + 2ρ, so d + (2 + 4π)ρ.
        double costBound(double diagonal) const;
        bool symmetric() const { return false; }
        bool metric() const { return false; }
        bool geodesic() const { return true; }

        /// Poses closer than this (position relative to ρ; heading in radians) are one pose.
        /// It is the noise floor of interpolated states (~1e-15 relative), far below the 1e-9
        /// end accuracy the solver guarantees.
        static constexpr double kCoincident = 1e-12;

    private:
        double rho_;
    };
}  // namespace kinosteer
