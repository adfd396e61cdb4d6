// SPDX-License-Identifier: BSD-3-Clause
#pragma once
/// @file FastMath.h
/// Double-precision arctangent, arcsine, arccosine, sine and cosine for the steering hot paths.
///
/// A Reeds–Shepp distance evaluates dozens of arctangents; glibc's correctly rounded
/// atan2 spends most of a call's time there. These versions reduce the argument to
/// z = y/x ∈ [0, 1], split z at the nearest k/16 with atan(z) = atan(k/16) + atan(r),
/// r = (z − k/16)/(1 + z·k/16), |r| ≤ 1/32, and sum the odd Taylor series of atan(r)
/// to r¹¹ (truncation below 3·10⁻¹⁹). The error bound is checked against std::atan2 on
/// random and structured arguments in tests/core/FastMath_test.cpp.

#include <cmath>

#include "kinosteer/steering/Angle.h"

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
            // Outside float range the ratio is taken in double (rare, slower): beyond 1e37, and
            // below 1e-30, where x (and y ≤ x) would round to a float 0 and the float ratio
            // to 0/0, an index out of the table.
            const int k = (x < 1e37 && x > 1e-30)
                              ? static_cast<int>(static_cast<float>(y) / static_cast<float>(x) * 16.0f + 0.5f)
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
        /// sin r and 1 − cos r for |r| ≤ π/4 (a rounding beyond is harmless), with the
        /// minimax polynomials of fdlibm's __kernel_sin / __kernel_cos (Sun Microsystems
        /// 1993, freely redistributable): |sin r / r − (1 + z·S(z))| < 2⁻⁵⁸ and
        /// |cos r − (1 − z/2 + z²·C(z))| < 2⁻⁵⁸, z = r². 1 − cos r = z/2 − z²·C(z) is
        /// evaluated directly, so it keeps its relative accuracy for small r. A template so
        /// that the two-lane version below runs the very same operations.
        template <class T>
        inline void sinOmcKernel(T r, T &s, T &omc)
        {
            const T z = r * r;
            s = r + r * z *
                        (-1.66666666666666324348e-01 +
                         z * (8.33333333332248946124e-03 +
                              z * (-1.98412698298579493134e-04 +
                                   z * (2.75573137070700676789e-06 +
                                        z * (-2.50507602534068634195e-08 + z * 1.58969099521155010221e-10)))));
            omc = 0.5 * z - z * z *
                                (4.16666666666666019037e-02 +
                                 z * (-1.38888888888741095749e-03 +
                                      z * (2.48015872894767294178e-05 +
                                           z * (-2.75573143513906633035e-07 +
                                                z * (2.08757232129817482790e-09 + z * -1.13596475577881948265e-11)))));
        }

        /// k = the integer nearest to x·2/π (|x| ≲ 4).
        inline int quarterIndex(double x)
        {
            const double fk = x * 0.63661977236758134308;  // 2/π
            return static_cast<int>(fk + std::copysign(0.5, fk));
        }

        /// r = x − k·π/2 ∈ [−π/4, π/4] (to rounding). π/2 is split in three parts (fdlibm's
        /// pio2_1, pio2_2, pio2_2t; the first two have 33 significant bits, so k·part is
        /// exact): r is exact to about an ulp of r plus 10⁻³⁶, even next to the zeros of sin
        /// and cos at ±π/2 and ±π.
        template <class T>
        inline T reduceQuarter(T x, T dk)
        {
            return ((x - dk * 1.57079632673412561417e+00) - dk * 6.07710050630396597660e-11) -
                   dk * 2.02226624879595063154e-21;
        }

        /// Quadrant tables: with S = sin r, O = 1 − cos r, C = 1 − O, x = r + q·π/2:
        /// sin x = a·S + b·C, cos x = c·S + d·C, 1 − cos x = e + f·S + g·O. Multiplying by
        /// 0 and ±1 and adding 0 are exact, so the selection is branch-free and exact.
        inline constexpr double kQuadSin[4][2] = {{1, 0}, {0, 1}, {-1, 0}, {0, -1}};
        inline constexpr double kQuadCos[4][2] = {{0, 1}, {-1, 0}, {0, -1}, {1, 0}};
        inline constexpr double kQuadOmc[4][3] = {{0, 0, 1}, {1, 1, 0}, {2, 0, -1}, {1, -1, 0}};

        /// Two doubles in one SSE2 register (GCC/Clang vector extension).
        typedef double V2 __attribute__((vector_size(16)));
    }  // namespace detail

    /// sin x, cos x and 1 − cos x for |x| ≤ π (a little beyond is fine): quadrant
    /// reduction and the kernels above, error ≤ 2 ulp (tested, 1 ulp seen against glibc);
    /// 1 − cos x has no cancellation for small x.
    inline void sinCosOmc(double x, double &s, double &c, double &omc)
    {
        const int k = detail::quarterIndex(x);
        const int q = k & 3;
        double S, O;
        detail::sinOmcKernel(detail::reduceQuarter(x, static_cast<double>(k)), S, O);
        const double C = 1.0 - O;
        s = detail::kQuadSin[q][0] * S + detail::kQuadSin[q][1] * C;
        c = detail::kQuadCos[q][0] * S + detail::kQuadCos[q][1] * C;
        omc = detail::kQuadOmc[q][0] + detail::kQuadOmc[q][1] * S + detail::kQuadOmc[q][2] * O;
    }

    /// sin x and 1 − cos x for |x| ≤ π (see sinCosOmc).
    inline void sinOmc(double x, double &s, double &omc)
    {
        double c;
        sinCosOmc(x, s, c, omc);
    }

    /// sin x and cos x for |x| ≤ π (see sinCosOmc).
    inline void sinCosPi(double x, double &s, double &c)
    {
        double omc;
        sinCosOmc(x, s, c, omc);
    }

    /// sin a, cos a and sin b, 1 − cos b for |a|, |b| ≤ π: the kernels of sinCosOmc run side
    /// by side in the two lanes of one register, so the results are bitwise those of
    /// sinCosPi(a) and sinOmc(b) at about the cost of one. (The frame change of a car solver
    /// needs exactly these: the start heading and the relative heading.)
    inline void sinCosAndSinOmc(double a, double b, double &sa, double &ca, double &sb, double &omcb)
    {
        using detail::V2;
        const int ka = detail::quarterIndex(a), kb = detail::quarterIndex(b);
        const V2 x = {a, b};
        const V2 dk = {static_cast<double>(ka), static_cast<double>(kb)};
        V2 S, O;
        detail::sinOmcKernel(detail::reduceQuarter(x, dk), S, O);
        const V2 C = 1.0 - O;
        const int qa = ka & 3, qb = kb & 3;
        const V2 s1 = {detail::kQuadSin[qa][0], detail::kQuadSin[qb][0]};
        const V2 s2 = {detail::kQuadSin[qa][1], detail::kQuadSin[qb][1]};
        const V2 sv = s1 * S + s2 * C;
        sa = sv[0];
        sb = sv[1];
        ca = detail::kQuadCos[qa][0] * S[0] + detail::kQuadCos[qa][1] * C[0];
        omcb = detail::kQuadOmc[qb][0] + detail::kQuadOmc[qb][1] * S[1] + detail::kQuadOmc[qb][2] * O[1];
    }

    namespace detail
    {
        /// x minus the nearest multiple of 2π, for |x| < 1e5 (Cody–Waite: 2π as a head with 33
        /// significant bits, so k·head is exact for |k| < 2²⁰, plus a tail).
        inline double reduceTwoPi(double x)
        {
            constexpr double kTwoPiHi = 6.2831853069365025;     // 0x1.921fb544p+2
            constexpr double kTwoPiLo = 2.430840202602477e-10;  // 2π − kTwoPiHi
            const double k = std::nearbyint(x * (1.0 / kTwoPi));
            return (x - k * kTwoPiHi) - k * kTwoPiLo;
        }
    }  // namespace detail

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
            x = detail::reduceTwoPi(x);
        }
        sinCosPi(x, s, c);
    }

    /// sin x and 1 − cos x of a finite @p x of any size: sinOmc after reducing by multiples
    /// of 2π (Cody–Waite, exact for |x| < 1e5; larger arguments fall back to the C library).
    inline void sinOmcAny(double x, double &s, double &omc)
    {
        if (!(x >= -kPi && x <= kPi))
        {
            if (!(std::fabs(x) < 1e5))
            {
                s = std::sin(x);
                omc = 1.0 - std::cos(x);
                return;
            }
            x = detail::reduceTwoPi(x);
        }
        sinOmc(x, s, omc);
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
