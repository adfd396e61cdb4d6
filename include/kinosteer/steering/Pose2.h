// SPDX-License-Identifier: BSD-3-Clause
#pragma once
/// @file Pose2.h
/// A planar pose (x, y, θ) and the closed-form motion of a car along a circular arc or a
/// straight line: the kinematics shared by the Dubins, Reeds–Shepp and unicycle systems.

#include <cmath>
#include <stdexcept>
#include <string>

#include "kinosteer/steering/Angle.h"

namespace kinosteer
{
    /// A pose in SE(2): position (x, y) in metres and heading θ in radians.
    struct Pose2
    {
        double x{0.0};
        double y{0.0};
        double theta{0.0};
    };

    /// True when x, y and θ are all finite.
    inline bool isFinite(const Pose2 &p)
    {
        return std::isfinite(p.x) && std::isfinite(p.y) && std::isfinite(p.theta);
    }

    /// Throws std::invalid_argument naming @p what when @p p has a NaN or infinite entry.
    void requireFinite(const Pose2 &p, const char *what);

    /// Formats a pose as "(x, y, θ)" with full precision, for messages.
    std::string toString(const Pose2 &p);

    /// sin(h)/h, accurate for all h (series below 1e-4, where the direct form loses digits).
    double sinc(double h);

    /// Pose after driving a signed arc length @p s with constant curvature @p kappa
    /// (1/m, positive = left) from @p p. Closed form, no integration:
    /// Δθ = κs, and the chord has length s·sinc(Δθ/2) in direction θ + Δθ/2.
    /// Valid for κ = 0 (straight line) and for negative s (driving in reverse).
    Pose2 advanceArc(const Pose2 &p, double kappa, double s);

    /// Expresses @p goal in the frame of @p start (translation then rotation by −θ_start).
    Pose2 toLocalFrame(const Pose2 &start, const Pose2 &goal);

    /// The pose @p local (expressed in the frame of @p frame) in world coordinates: the
    /// inverse of toLocalFrame(). The heading is not wrapped.
    inline Pose2 fromLocalFrame(const Pose2 &frame, const Pose2 &local)
    {
        const double c = std::cos(frame.theta);
        const double s = std::sin(frame.theta);
        return Pose2{frame.x + c * local.x - s * local.y, frame.y + s * local.x + c * local.y,
                     frame.theta + local.theta};
    }
}  // namespace kinosteer
