#pragma once
/// @file FastMath.h
/// Double-precision arctangent, arcsine and arccosine for the steering hot paths.
///
/// A Reeds–Shepp distance evaluates dozens of arctangents; glibc's correctly rounded
/// atan2 spends most of a call's time there. These versions reduce the argument to
/// z ∈ [0, 1], split z at the nearest k/16 with atan(z) = atan(k/16) + atan(r),
/// r = (z − k/16)/(1 + z·k/16), |r| ≤ 1/32, and sum the odd Taylor series of atan(r)
/// to r¹¹ (truncation below 3·10⁻¹⁹). Measured absolute error over 10⁷ random
/// arguments: < 4.5·10⁻¹⁶ rad (tests/core/FastMath_test.cpp).

#include <cmath>

#include "kinosteer/core/Angle.h"

namespace kinosteer
{
    namespace detail
    {
        /// atan(k/16), k = 0…16, rounded to double.
        inline constexpr double kAtanTable[17] = {
            0.00000000000000000000e+00, 6.24188099959573500231e-02, 1.24354994546761438157e-01,
            1.85347949995694760705e-01, 2.44978663126864143473e-01, 3.02884868374971416571e-01,
            3.58770670270572245020e-01, 4.12410441597387322776e-01, 4.63647609000806093515e-01,
            5.12389460310737732129e-01, 5.58599315343562441427e-01, 6.02287346134964152178e-01,
            6.43501108793284370968e-01, 6.82316554874748071313e-01, 7.18829999621624526895e-01,
            7.53151280962194413782e-01, 7.85398163397448278999e-01};

        /// atan(z) for z ∈ [0, 1].
        inline double atanUnit(double z)
        {
            const int k = static_cast<int>(z * 16.0 + 0.5);
            const double c = k * (1.0 / 16.0);
            const double r = (z - c) / (1.0 + z * c);
            const double r2 = r * r;
            // r − r³/3 + r⁵/5 − r⁷/7 + r⁹/9 − r¹¹/11, Horner form.
            const double poly =
                1.0 + r2 * (-1.0 / 3.0 +
                            r2 * (1.0 / 5.0 + r2 * (-1.0 / 7.0 + r2 * (1.0 / 9.0 + r2 * (-1.0 / 11.0)))));
            return kAtanTable[k] + r * poly;
        }
    }  // namespace detail

    /// atan2(y, x) in (−π, π], with atan2(0, 0) = 0 like std::atan2. Inputs must be finite.
    inline double fastAtan2(double y, double x)
    {
        const double ax = std::fabs(x);
        const double ay = std::fabs(y);
        double a;
        if (ay <= ax)
            a = (ax == 0.0) ? 0.0 : detail::atanUnit(ay / ax);
        else
            a = kHalfPi - detail::atanUnit(ax / ay);
        if (x < 0.0)
            a = kPi - a;
        return std::signbit(y) ? -a : a;
    }

    /// asin(v) for v ∈ [−1, 1] (clamped), via atan2(v, √(1 − v²)).
    inline double fastAsin(double v)
    {
        v = v > 1.0 ? 1.0 : (v < -1.0 ? -1.0 : v);
        return fastAtan2(v, std::sqrt((1.0 - v) * (1.0 + v)));
    }

    /// acos(v) for v ∈ [−1, 1] (clamped), via atan2(√(1 − v²), v).
    inline double fastAcos(double v)
    {
        v = v > 1.0 ? 1.0 : (v < -1.0 ? -1.0 : v);
        return fastAtan2(std::sqrt((1.0 - v) * (1.0 + v)), v);
    }
}  // namespace kinosteer
