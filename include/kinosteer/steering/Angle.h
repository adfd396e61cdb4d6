// SPDX-License-Identifier: BSD-3-Clause
#pragma once
/// @file Angle.h
/// The one angle-wrapping helper of Kinosteer. Every heading, arc angle and angular
/// difference in the library goes through these functions, so that a rounding-level
/// negative angle never turns into a spurious full loop (OMPL issues #336, #1044).

#include <cmath>

namespace kinosteer
{
    /// 2π, π and π/2 in double precision.
    inline constexpr double kTwoPi = 6.283185307179586476925286766559;
    inline constexpr double kPi = 3.141592653589793238462643383279;
    inline constexpr double kHalfPi = 1.570796326794896619231321691640;

    /// Angles within this many radians of a wrap boundary are snapped to the boundary's
    /// "no motion" side. 1e-12 rad moves a point at 10⁴·ρ by 1e-8·ρ: far below the
    /// 1e-9 relative end tolerance, far above the ~1e-15 rounding of atan2 and fmod.
    inline constexpr double kAngleSnap = 1e-12;

    /// Wraps @p a to [−π, π). Exact for |a| ≤ 3π without calling fmod.
    inline double wrapPi(double a)
    {
        if (a >= -kPi && a < kPi)
            return a;
        if (a >= kPi && a < 3.0 * kPi)
            return a - kTwoPi;
        if (a < -kPi && a >= -3.0 * kPi)
            return a + kTwoPi;
        double r = std::fmod(a + kPi, kTwoPi);
        if (r < 0.0)
            r += kTwoPi;
        return r - kPi;
    }

    /// Wraps @p a to [0, 2π); results within @p snap of 2π become 0, so an arc that
    /// should be empty never becomes a full turn. Callers that know how far an error in
    /// the angle moves their path's end pass a tighter or looser @p snap.
    inline double wrapTwoPi(double a, double snap = kAngleSnap)
    {
        double r;
        if (a >= 0.0 && a < kTwoPi)
            r = a;
        else if (a < 0.0 && a >= -kTwoPi)
            r = a + kTwoPi;
        else if (a >= kTwoPi && a < 2.0 * kTwoPi)
            r = a - kTwoPi;
        else
        {
            r = std::fmod(a, kTwoPi);
            if (r < 0.0)
                r += kTwoPi;
        }
        return (r >= kTwoPi - snap) ? 0.0 : r;
    }

    /// Signed smallest rotation from heading @p from to heading @p to, in [−π, π).
    inline double angleDiff(double from, double to)
    {
        return wrapPi(to - from);
    }
}  // namespace kinosteer
