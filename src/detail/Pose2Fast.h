#pragma once
/// @file Pose2Fast.h
/// The arc closed form and the local-frame transforms of steering/Pose2.h, inline and on
/// FastMath's sine and cosine: the one implementation. The library's hot paths (solvers,
/// path traversal) call these; Pose2.cpp defines the public out-of-line functions with them.
/// Not installed.

#include "detail/FastMath.h"
#include "kinosteer/steering/Angle.h"
#include "kinosteer/steering/Pose2.h"

namespace kinosteer
{
    namespace detail
    {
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
    }  // namespace detail
}  // namespace kinosteer
