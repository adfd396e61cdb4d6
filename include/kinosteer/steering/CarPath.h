// SPDX-License-Identifier: BSD-3-Clause
#pragma once
/// @file CarPath.h
/// A car path made of circular arcs of one turning radius and straight lines: the result
/// type of the Dubins and Reeds–Shepp solvers, and its closed-form evaluation.

#include <array>
#include <cmath>
#include <cstdint>
#include <string>

#include "kinosteer/steering/Pose2.h"

namespace kinosteer
{
    /// The steering primitive of a segment: full left turn, straight, full right turn.
    enum class SegmentType : std::uint8_t
    {
        Left,
        Straight,
        Right
    };

    /// 'L', 'S' or 'R'.
    char segmentLetter(SegmentType type);

    /// One segment: its primitive and its signed arc length in metres
    /// (negative = driven in reverse).
    struct CarSegment
    {
        SegmentType type{SegmentType::Straight};
        double length{0.0};
    };

    /// Segments shorter than this (metres, relative to the turning radius) count as empty
    /// when cusps are counted and words are printed; they are kept in the path so that its
    /// end stays exact.
    inline constexpr double kEmptySegment = 1e-10;

    /// Counts gear switches along a sequence of signed segment lengths: a segment with
    /// |length| ≤ @p empty has no gear and is skipped (CarPath::cusps(), and the Reeds–Shepp
    /// cusp cost on normalized lengths).
    struct CuspCounter
    {
        int cusps{0};
        int gear{0};  ///< +1 forward, −1 reverse, 0 before the first non-empty segment

        void add(double length, double empty)
        {
            if (!(std::fabs(length) > empty))
                return;
            const int g = length > 0.0 ? 1 : -1;
            cusps += (gear != 0 && g != gear) ? 1 : 0;
            gear = g;
        }
    };

    /// A path of at most five segments, all arcs with the same turning radius.
    /// Fixed capacity: building, copying and sampling a path never allocates.
    struct CarPath
    {
        std::array<CarSegment, 5> segments{};
        std::uint8_t count{0};
        double radius{1.0};  ///< turning radius ρ of the arcs, metres

        /// Total arc length Σ|lᵢ| in metres.
        double length() const;
        /// Arc length driven forward / in reverse, metres.
        double forwardLength() const;
        double reverseLength() const;
        /// Number of gear switches between consecutive non-empty segments.
        int cusps() const;
        /// Curvature of segment @p i: +1/ρ, 0 or −1/ρ.
        double curvature(std::size_t i) const;
        /// The word with gear signs, e.g. "L+S+R-" (empty segments are skipped).
        std::string word() const;
    };

    /// Pose reached after driving the first @p s metres of @p path (s is an arc length,
    /// clamped to [0, path.length()]) from @p start. Closed form, allocation-free.
    Pose2 poseAlong(const Pose2 &start, const CarPath &path, double s);

    /// The end pose of @p path from @p start.
    inline Pose2 endPose(const Pose2 &start, const CarPath &path)
    {
        return poseAlong(start, path, path.length());
    }
}  // namespace kinosteer
