#pragma once
/// @file Pose2.h
/// A planar pose (x, y, θ) and the closed-form motion of a car along a circular arc or a
/// straight line: the kinematics shared by the Dubins, Reeds–Shepp and unicycle systems.

#include <cmath>
#include <stdexcept>

#include "kinosteer/core/FastMath.h"
#include <string>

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
    inline double sinc(double h)
    {
        if (std::fabs(h) < 1e-4)
        {
            const double h2 = h * h;
            return 1.0 - h2 / 6.0 * (1.0 - h2 / 20.0);
        }
        double s, c;
        fastSinCos(h, s, c);
        return s / h;
    }

    /// Pose after driving a signed arc length @p s with constant curvature @p kappa
    /// (1/m, positive = left) from @p p. Closed form, no integration:
    /// Δθ = κs, and the chord has length s·sinc(Δθ/2) in direction θ + Δθ/2.
    /// Valid for κ = 0 (straight line) and for negative s (driving in reverse).
    inline Pose2 advanceArc(const Pose2 &p, double kappa, double s)
    {
        const double dtheta = kappa * s;
        const double half = 0.5 * dtheta;
        const double chord = s * sinc(half);
        double sd, cd;
        fastSinCos(p.theta + half, sd, cd);
        return Pose2{p.x + chord * cd, p.y + chord * sd, p.theta + dtheta};
    }

    /// Expresses @p goal in the frame of @p start (translation then rotation by −θ_start).
    inline Pose2 toLocalFrame(const Pose2 &start, const Pose2 &goal)
    {
        const double dx = goal.x - start.x;
        const double dy = goal.y - start.y;
        double s, c;
        fastSinCos(start.theta, s, c);
        return Pose2{c * dx + s * dy, -s * dx + c * dy, goal.theta - start.theta};
    }

    /// The pose @p local (expressed in the frame of @p frame) in world coordinates: the
    /// inverse of toLocalFrame(). The heading is not wrapped.
    inline Pose2 fromLocalFrame(const Pose2 &frame, const Pose2 &local)
    {
        const double c = std::cos(frame.theta);
        const double s = std::sin(frame.theta);
        return Pose2{frame.x + c * local.x - s * local.y, frame.y + s * local.x + c * local.y,
                     frame.theta + local.theta};
    }

    /// A goal in the frame of a start pose, as the car solvers use it: position (metres),
    /// relative heading φ ∈ [−π, π) and its sin φ and 1 − cos φ (without cancellation).
    struct LocalGoal
    {
        double x, y, phi, sphi, omc;
    };

    /// toLocalFrame(@p start, @p goal) with the heading wrapped and its sine and 1 − cos:
    /// the sin/cos of the start heading and of φ come from one two-lane evaluation.
    inline LocalGoal toLocalGoal(const Pose2 &start, const Pose2 &goal)
    {
        const double dx = goal.x - start.x;
        const double dy = goal.y - start.y;
        const double phi = wrapPi(goal.theta - start.theta);
        double s, c, sphi, omc;
        if (start.theta >= -kPi && start.theta <= kPi)
            sinCosAndSinOmc(start.theta, phi, s, c, sphi, omc);
        else
        {
            fastSinCos(start.theta, s, c);
            sinOmc(phi, sphi, omc);
        }
        return LocalGoal{c * dx + s * dy, -s * dx + c * dy, phi, sphi, omc};
    }
}  // namespace kinosteer
