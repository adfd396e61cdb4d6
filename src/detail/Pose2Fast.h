// SPDX-License-Identifier: BSD-3-Clause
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

        /// A pose with the cosine and sine of its heading carried along (c = cos θ,
        /// s = sin θ), so that consecutive motions cost one sine and 1 − cosine each.
        struct Frame2
        {
            double x, y, theta, c, s;

            Pose2 pose() const { return Pose2{x, y, theta}; }
        };

        /// The frame of @p p (one sine/cosine of its heading).
        inline Frame2 frameOf(const Pose2 &p)
        {
            double s, c;
            fastSinCos(p.theta, s, c);
            return Frame2{p.x, p.y, p.theta, c, s};
        }

        /// The one closed form of a constant body twist (the exponential map of se(2)): moves
        /// @p f by the twist whose integral over the motion is (@p bx, @p by, @p dtheta) in the
        /// body frame (metres forward, metres left, radians), e.g. (v·t, 0, ω·t) for a unicycle
        /// control, (s, 0, κ·s) for an arc of signed length s and curvature κ. With
        /// d = dtheta, the displacement in the body frame is
        ///   [[sin d / d, −(1 − cos d)/d], [(1 − cos d)/d, sin d / d]] · (bx, by)
        /// (∫₀¹ R(d·u) du; the identity for d = 0), and the heading's (c, s) turn by d. sin d and
        /// 1 − cos d come from one sinOmcAny (no cancellation, any d), so short arcs keep full
        /// relative accuracy and straight segments (d = 0) are exact translations. Every
        /// arc and twist of the library (advanceArc, poseAlong, the traversals and swept
        /// regions of the collision layer, the propagators) goes through this function.
        inline void advanceTwist(Frame2 &f, double bx, double by, double dtheta)
        {
            if (dtheta == 0.0)
            {
                // a translation (a straight segment): no sine at all
                f.x += f.c * bx;
                f.y += f.s * bx;
                if (by != 0.0)
                {
                    f.x -= f.s * by;
                    f.y += f.c * by;
                }
                return;
            }
            double sd, od;
            sinOmcAny(dtheta, sd, od);
            const double inv = 1.0 / dtheta;
            const double a = sd * inv, h = od * inv;  // sin d / d and (1 − cos d)/d
            double lx = a * bx, ly = h * bx;
            if (by != 0.0)  // folded away where by is the constant 0 (every arc of a car)
            {
                lx -= h * by;
                ly += a * by;
            }
            f.x += f.c * lx - f.s * ly;
            f.y += f.s * lx + f.c * ly;
            f.theta += dtheta;
            const double dc = f.c * od + f.s * sd;  // cos θ − cos(θ + d)
            const double ds = f.c * sd - f.s * od;  // sin(θ + d) − sin θ
            f.c -= dc;
            f.s += ds;
        }

        /// advanceTwist from the pose @p p (heading not wrapped).
        inline Pose2 advanceTwist(const Pose2 &p, double bx, double by, double dtheta)
        {
            Frame2 f = frameOf(p);
            advanceTwist(f, bx, by, dtheta);
            return f.pose();
        }

        /// Pose after driving a signed arc length @p s with constant curvature @p kappa
        /// (1/m, positive = left) from @p p: advanceTwist(p, s, 0, κs). Valid for κ = 0
        /// (straight line) and for negative s (driving in reverse).
        inline Pose2 advanceArc(const Pose2 &p, double kappa, double s) { return advanceTwist(p, s, 0.0, kappa * s); }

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
