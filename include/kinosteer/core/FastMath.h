#pragma once
/// @file FastMath.h
/// Double-precision arctangent, arcsine and arccosine for the steering hot paths.
///
/// A Reeds–Shepp distance evaluates dozens of arctangents; glibc's correctly rounded
/// atan2 spends most of a call's time there. These versions reduce the argument to
/// z = y/x ∈ [0, 1], split z at the nearest k/16 with atan(z) = atan(k/16) + atan(r),
/// r = (z − k/16)/(1 + z·k/16), |r| ≤ 1/32, and sum the odd Taylor series of atan(r)
/// to r¹¹ (truncation below 3·10⁻¹⁹). The error bound is checked against std::atan2 on
/// random and structured arguments in tests/core/FastMath_test.cpp.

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

        /// atan(y/x) for 0 ≤ y ≤ x, x > 0. The split point k/16 is the nearest to y/x
        /// (found with a float division: off by at most its rounding, far inside the 1/32
        /// bound on |r|), and r = (y − c·x)/(x + c·y) = (z − c)/(1 + z·c) needs one division.
        inline double atanRatio(double y, double x)
        {
            // Beyond float range (|x| > 1e37) the ratio is taken in double (rare, slower).
            const int k = x < 1e37 ? static_cast<int>(static_cast<float>(y) / static_cast<float>(x) * 16.0f + 0.5f)
                                   : static_cast<int>(y / x * 16.0 + 0.5);
            const double c = k * (1.0 / 16.0);
            const double r = (y - c * x) / (x + c * y);
            const double r2 = r * r;
            // r − r³/3 + r⁵/5 − r⁷/7 + r⁹/9 − r¹¹/11, Horner form.
            const double poly =
                1.0 + r2 * (-1.0 / 3.0 +
                            r2 * (1.0 / 5.0 + r2 * (-1.0 / 7.0 + r2 * (1.0 / 9.0 + r2 * (-1.0 / 11.0)))));
            return kAtanTable[k] + r * poly;
        }
    }  // namespace detail

    /// atan2(y, x) in [−π, π], with atan2(±0, x ≥ 0) = ±0 like std::atan2. Inputs must be finite.
    inline double fastAtan2(double y, double x)
    {
        const double ax = std::fabs(x);
        const double ay = std::fabs(y);
        double a;
        if (ay <= ax)
            a = (ax == 0.0) ? 0.0 : detail::atanRatio(ay, ax);
        else
            a = kHalfPi - detail::atanRatio(ax, ay);
        if (x < 0.0)
            a = kPi - a;
        return std::signbit(y) ? -a : a;
    }

    namespace detail
    {
        /// sin g and 1 − cos g for |g| ≤ π/4: Taylor series to g¹⁷ and g¹⁸ (truncation
        /// below 1e-19); 1 − cos g is summed directly, so it keeps full relative accuracy.
        inline void sinOmcQuarter(double g, double &s, double &omc)
        {
            const double z = g * g;
            s = g * (1.0 + z * (-0.16666666666666666 + z * (0.0083333333333333332 + z * (-0.00019841269841269841 +
                z * (2.7557319223985893e-06 + z * (-2.505210838544172e-08 + z * (1.6059043836821613e-10 +
                z * (-7.6471637318198164e-13 + z * (2.8114572543455206e-15 + z * -8.2206352466243295e-18)))))))));
            omc = z * (0.5 + z * (-0.041666666666666664 + z * (0.0013888888888888889 + z * (-2.4801587301587302e-05 +
                  z * (2.7557319223985888e-07 + z * (-2.08767569878681e-09 + z * (1.1470745597729725e-11 +
                  z * (-4.7794773323873853e-14 + z * (1.5619206968586225e-16 + z * -4.1103176233121648e-19)))))))));
        }

        /// sin h, cos h and 1 − cos h for |h| ≤ π/2. Past ±π/4 the complement g = ±π/2 − h
        /// is used (sin h = ±cos g = ±(1 − (1 − cos g))), so sin h near ±1 is exact to an ulp.
        inline void sinCosOmcHalf(double h, double &s, double &c, double &omc)
        {
            if (h >= -0.25 * kPi && h <= 0.25 * kPi)
            {
                sinOmcQuarter(h, s, omc);
                c = 1.0 - omc;
                return;
            }
            const double sign = h > 0.0 ? 1.0 : -1.0;
            double sg, og;
            sinOmcQuarter(sign * kHalfPi - h, sg, og);
            s = sign * (1.0 - og);
            c = sign * sg;
            omc = 1.0 - c;
        }
    }  // namespace detail

    /// sin x and 1 − cos x for |x| ≤ π, from h = x/2: sin x = 2 sin h cos h and
    /// 1 − cos x = 2 sin² h (no cancellation for small x). Error < 5e-16 (tested).
    inline void sinOmc(double x, double &s, double &omc)
    {
        double sh, ch, oh;
        detail::sinCosOmcHalf(0.5 * x, sh, ch, oh);
        s = 2.0 * sh * ch;
        omc = 2.0 * sh * sh;
    }

    /// sin x and cos x for |x| ≤ π (cos from 2cos²h − 1 past ±π/2, where 1 − (1 − cos x)
    /// would lose digits).
    inline void sinCosPi(double x, double &s, double &c)
    {
        double sh, ch, oh;
        detail::sinCosOmcHalf(0.5 * x, sh, ch, oh);
        s = 2.0 * sh * ch;
        c = oh < 0.25 ? 1.0 - 2.0 * sh * sh : 2.0 * ch * ch - 1.0;
    }

    /// sin and cos of a finite @p x; arguments beyond ±π are reduced by multiples of 2π
    /// (exactly for |x| < 1e5; larger arguments fall back to the C library).
    inline void fastSinCos(double x, double &s, double &c)
    {
        if (!(x >= -kPi && x <= kPi))
        {
            if (!(std::fabs(x) < 1e5))
            {
                s = std::sin(x);
                c = std::cos(x);
                return;
            }
            // Cody–Waite: 2π as a head with 33 significant bits (k·head is exact for
            // |k| < 2²⁰) plus a tail.
            constexpr double kTwoPiHi = 6.2831853069365025;     // 0x1.921fb544p+2
            constexpr double kTwoPiLo = 2.430840202602477e-10;  // 2π − kTwoPiHi
            const double k = std::nearbyint(x * (1.0 / kTwoPi));
            x = (x - k * kTwoPiHi) - k * kTwoPiLo;
        }
        sinCosPi(x, s, c);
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
