// SPDX-License-Identifier: BSD-3-Clause
#pragma once
/// @file ReedsSheppSteering.h
/// Shortest (or cost-weighted) paths of the Reeds–Shepp car, which drives forward and in
/// reverse with turning radius ρ. Pure math: no OMPL, no allocation.
///
/// The candidates are the formulas of Reeds & Shepp 1990 (8.1–8.11) — CSC (8.1, 8.2),
/// CCC (8.3, 8.4), CCCC (8.7, 8.8), CCSC (8.9, 8.10) and CCSCC (8.11) — each applied to the
/// goal and to its time-flipped (−x, y, −φ), reflected (x, −y, −φ) and flipped-and-
/// reflected (−x, −y, φ) images, and the CCC and CCSC formulas also to the "backwards"
/// problem (the goal seen from the start in reverse). These 44 evaluations cover all 48
/// words of Reeds & Shepp's sufficient family.
///
/// Differences from OMPL 1.5.2's ReedsSheppStateSpace:
/// - segment signs are tested against kSignSlack = 1e-10 (normalized), not 10·DBL_EPSILON:
///   rounding-level negative lengths (−5e-15 on short straight moves) no longer reject the
///   optimal word (OMPL then returns ≈ 2.414·L for a straight move of length L);
/// - candidates whose cheap lower bound (a straight part, or a fixed π/2 arc plus a straight
///   part) already exceeds the best found are skipped before any arctangent;
/// - the quantities the four images of a goal share (circle-centre norms and their roots,
///   heading terms) are computed once, and sign tests on the vectors whose angles are the
///   arcs skip the arctangents whose result the sign slack would reject, and their quadrant
///   (an accepted arc whose vector has x < 0 exceeds π/2) tightens the bounds of 8.2, 8.9, 8.11;
/// - an optional cost L_forward + w_rev·L_reverse + w_cusp·cusps (ReedsSheppCost).

#include <array>
#include <cstddef>

#include "kinosteer/steering/CarPath.h"
#include "kinosteer/steering/CarPathTurning.h"
#include "kinosteer/steering/Pose2.h"

namespace kinosteer
{
    /// Weights of the Reeds–Shepp cost. Defaults give the plain path length.
    struct ReedsSheppCost
    {
        /// Multiplies the arc length driven in reverse (≥ 0, finite). 1 = same as forward.
        double reverseWeight{1.0};
        /// Added once per gear switch (metres of equivalent path, ≥ 0, finite).
        double cuspCost{0.0};

        bool isDefault() const { return reverseWeight == 1.0 && cuspCost == 0.0; }
    };

    /// The Reeds–Shepp formula family a candidate came from.
    enum class ReedsSheppFamily : std::uint8_t
    {
        CSC,
        CCC,
        CCCC,
        CCSC,
        CCSCC
    };

    /// A Reeds–Shepp path: the segments and its cost under the steering's weights.
    struct ReedsSheppPath
    {
        CarPath path;
        double cost{0.0};
        ReedsSheppFamily family{ReedsSheppFamily::CSC};

        double length() const { return path.length(); }
    };

    /// At most this many candidates exist for one pair of poses.
    inline constexpr std::size_t kReedsSheppMaxCandidates = 44;

    /// Reeds–Shepp steering for one turning radius and cost.
    class ReedsSheppSteering
    {
    public:
        using Path = ReedsSheppPath;

        /// @param turningRadius ρ > 0 in metres.
        /// @param cost weights of the minimized cost (default: path length).
        /// @throws std::invalid_argument if ρ is not finite and positive, or a weight is
        ///         negative or not finite.
        explicit ReedsSheppSteering(double turningRadius = 1.0, ReedsSheppCost cost = {});

        double turningRadius() const { return rho_; }
        const ReedsSheppCost &costWeights() const { return weights_; }

        /// The candidate of least cost; with default weights, the shortest Reeds–Shepp path.
        /// With other weights the minimum is over the Reeds–Shepp candidate words (the
        /// weighted optimum over all paths can lie outside them).
        /// @throws std::invalid_argument if a pose is not finite.
        ReedsSheppPath solve(const Pose2 &from, const Pose2 &to) const;

        /// Cost of the best path (= its length with default weights): solve(from, to).cost
        /// without building the path (equal to within 1e-14 relative: solve() breaks
        /// near-ties by the last segment, see ReedsSheppSteering.cpp).
        /// @throws std::invalid_argument if a pose is not finite.
        double distance(const Pose2 &from, const Pose2 &to) const;

        /// At most this many candidates exist for one pair of poses (kReedsSheppMaxCandidates).
        static constexpr std::size_t kMaxCandidates = kReedsSheppMaxCandidates;

        /// Every valid candidate, cheapest first. Returns the count written into @p out.
        std::size_t candidates(const Pose2 &from, const Pose2 &to,
                               std::array<ReedsSheppPath, kReedsSheppMaxCandidates> &out) const;

        /// Cost of a path under this steering's weights, metres.
        double pathCost(const CarPath &p) const;

        /// The pose at arc length @p s (metres, clamped) along @p path from @p from.
        Pose2 poseAt(const Pose2 &from, const ReedsSheppPath &path, double s) const
        {
            return poseAlong(from, path.path, s);
        }

        // --- the Steering concept of SE2SteeringStateSpace
        double cost(const ReedsSheppPath &p) const { return p.cost; }
        double cost(const Pose2 &from, const Pose2 &to) const { return distance(from, to); }
        double length(const ReedsSheppPath &p) const { return p.length(); }
        /// Total absolute turning Σ|lᵢ|/ρ over the arcs, radians (carPathTurning).
        double turning(const ReedsSheppPath &p) const { return carPathTurning(p.path); }
        Pose2 sample(const Pose2 &from, const ReedsSheppPath &p, double fraction) const
        {
            return poseAlong(from, p.path, fraction * p.length());
        }
        /// Upper bound of the cost between points at most @p diagonal apart: the shortest
        /// path is no longer than the Dubins bound d + (2 + 4π)ρ and has at most 4 cusps.
        double costBound(double diagonal) const;
        /// Reversing a path swaps forward and reverse driving: symmetric iff w_rev = 1.
        bool symmetric() const { return weights_.reverseWeight == 1.0; }
        /// The plain length is a metric; weighted costs over a restricted word set need not be.
        bool metric() const { return weights_.isDefault(); }
        bool geodesic() const { return weights_.isDefault(); }

        /// Sign tolerance on normalized segment lengths (see the file comment).
        static constexpr double kSignSlack = 1e-10;
        /// Poses closer than this (relative to ρ; radians) are one pose.
        static constexpr double kCoincident = 1e-12;

    private:
        double rho_;
        ReedsSheppCost weights_;
    };
}  // namespace kinosteer
