// SPDX-License-Identifier: BSD-3-Clause
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <random>

#include "TestSeed.h"
#include "detail/FastMath.h"

using namespace kinosteer;

namespace
{
    constexpr double kAtanTol = 6e-16;  // absolute, radians: ~2.5 ulp of π
}

TEST(FastMath, Atan2MatchesStdOnRandomArguments)
{
    std::mt19937_64 rng(test::seed(101));
    std::uniform_real_distribution<double> u(-1.0, 1.0), e(-30.0, 30.0);
    double worst = 0.0;
    for (std::size_t i = 0; i < test::scaled(2000000); ++i)
    {
        // Magnitudes over 26 decades, all quadrants.
        const double y = u(rng) * std::pow(10.0, e(rng) / 2.0);
        const double x = u(rng) * std::pow(10.0, e(rng) / 2.0);
        const double err = std::fabs(fastAtan2(y, x) - std::atan2(y, x));
        worst = std::max(worst, err);
        ASSERT_LE(err, kAtanTol) << "y=" << y << " x=" << x;
    }
    std::cout << "[ atan2    ] worst absolute error " << worst << " rad\n";
}

TEST(FastMath, Atan2StructuredArguments)
{
    // Split points k/16 and the midpoints between them, both orders, all signs.
    for (int k = 0; k <= 32; ++k)
        for (double eps : {0.0, 1e-12, -1e-12, 1e-7, -1e-7})
        {
            const double z = k / 32.0 + eps;
            for (double sx : {1.0, -1.0})
                for (double sy : {1.0, -1.0})
                {
                    ASSERT_NEAR(fastAtan2(sy * z, sx), std::atan2(sy * z, sx), kAtanTol) << z;
                    ASSERT_NEAR(fastAtan2(sy, sx * z), std::atan2(sy, sx * z), kAtanTol) << z;
                }
        }
    EXPECT_EQ(fastAtan2(0.0, 0.0), 0.0);
    EXPECT_EQ(fastAtan2(0.0, 1.0), 0.0);
    EXPECT_NEAR(fastAtan2(0.0, -1.0), kPi, 0.0);
    EXPECT_NEAR(fastAtan2(1.0, 0.0), kHalfPi, 0.0);
    EXPECT_NEAR(fastAtan2(-1.0, 0.0), -kHalfPi, 0.0);
    EXPECT_NEAR(fastAtan2(1e-300, 1.0), 1e-300, 1e-315);
    EXPECT_NEAR(fastAtan2(1.0, 1e300), 1e-300, 1e-315);
    EXPECT_NEAR(fastAtan2(3e300, 4e300), std::atan2(3.0, 4.0), kAtanTol);
    EXPECT_NEAR(fastAtan2(-1e38, -2e38), std::atan2(-1.0, -2.0), kAtanTol);
    // Both arguments below float range: the split point comes from the double ratio (the
    // float ratio would be 0/0).
    for (double scale : {1e-30, 1e-38, 1e-46, 1e-300, 5e-324})
        for (double sy : {1.0, -1.0})
            for (double sx : {1.0, -1.0})
            {
                const double y = sy * 3.0 * scale, x = sx * 4.0 * scale;  // 5e-324: denormals 3·2⁻¹⁰⁷⁴, 4·2⁻¹⁰⁷⁴
                ASSERT_NEAR(fastAtan2(y, x), std::atan2(y, x), kAtanTol) << y << " " << x;
                ASSERT_NEAR(fastAtan2(x, y), std::atan2(x, y), kAtanTol) << x << " " << y;
            }
}

TEST(FastMath, AsinAcos)
{
    std::mt19937_64 rng(test::seed(102));
    std::uniform_real_distribution<double> u(-1.0, 1.0);
    for (int i = 0; i < 200000; ++i)
    {
        const double v = u(rng);
        ASSERT_NEAR(fastAsin(v), std::asin(v), 1e-15) << v;
        ASSERT_NEAR(fastAcos(v), std::acos(v), 1e-15) << v;
    }
    EXPECT_NEAR(fastAsin(1.0), kHalfPi, 1e-16);
    EXPECT_NEAR(fastAcos(-1.0), kPi, 1e-16);
    EXPECT_NEAR(fastAsin(1.0 + 1e-12), kHalfPi, 1e-16) << "clamped";
}

TEST(FastMath, SinCosAndOneMinusCos)
{
    std::mt19937_64 rng(test::seed(103));
    std::uniform_real_distribution<double> u(-kPi, kPi), wide(-2e4, 2e4), tiny(-30.0, 0.0);
    for (int i = 0; i < 1000000; ++i)
    {
        const double x = (i % 3 == 0) ? wide(rng) : u(rng);
        double s, c;
        fastSinCos(x, s, c);
        ASSERT_NEAR(s, std::sin(x), (std::fabs(x) > kPi ? 8e-16 : 5e-16)) << x;
        ASSERT_NEAR(c, std::cos(x), (std::fabs(x) > kPi ? 8e-16 : 5e-16)) << x;
        const double y = u(rng);
        double so, omc;
        sinOmc(y, so, omc);
        ASSERT_NEAR(so, std::sin(y), 5e-16) << y;
        // 1 − cos keeps its relative accuracy for small angles (no cancellation).
        const double h = std::sin(0.5 * y);
        ASSERT_NEAR(omc, 2.0 * h * h, 5e-16 + 1e-14 * omc) << y;
        const double t = std::pow(10.0, tiny(rng));
        sinOmc(t, so, omc);
        const double ht = std::sin(0.5 * t);
        ASSERT_NEAR(omc / (2.0 * ht * ht), 1.0, 1e-14) << t;
    }
    double s, c;
    fastSinCos(1e9, s, c);
    EXPECT_NEAR(s, std::sin(1e9), 1e-15);
}

namespace
{
    /// |a − b| in units of the last place of b (b ≠ 0): the distance in representable doubles.
    double ulpError(double a, double b)
    {
        return std::fabs(a - b) / (std::nextafter(std::fabs(b), INFINITY) - std::fabs(b));
    }
}

TEST(FastMath, SinCosWithinTwoUlpOnMinusPiToPi)
{
    // Quadrant kernels (sinCosPi, sinOmc, sinCosOmc): at most 2 ulp of the exact result,
    // checked against glibc (itself < 1 ulp) as ≤ 2.5 ulp; near the zeros of sin and cos
    // (±π/2, ±π, 0) the result is tiny and the bound is relative to it.
    std::mt19937_64 rng(test::seed(104));
    std::uniform_real_distribution<double> u(-kPi, kPi), e(-20.0, 0.0);
    double worstS = 0.0, worstC = 0.0;
    auto check = [&](double x) {
        double s, c, s2, c2, omc;
        sinCosPi(x, s, c);
        sinCosOmc(x, s2, c2, omc);
        ASSERT_EQ(s, s2) << x;
        ASSERT_EQ(c, c2) << x;
        const double es = std::sin(x) == 0.0 ? std::fabs(s) : ulpError(s, std::sin(x));
        const double ec = ulpError(c, std::cos(x));
        worstS = std::max(worstS, es);
        worstC = std::max(worstC, ec);
        ASSERT_LE(es, 2.5) << "sin, x=" << x;
        ASSERT_LE(ec, 2.5) << "cos, x=" << x;
        double so, oo;
        sinOmc(x, so, oo);
        ASSERT_EQ(so, s) << x;
        ASSERT_EQ(oo, omc) << x;
        const double h = std::sin(0.5 * x);
        ASSERT_LE(ulpError(omc, 2.0 * h * h), 4.0) << "1 - cos, x=" << x;
    };
    for (std::size_t i = 0; i < test::scaled(2000000); ++i)
        check(u(rng));
    // Next to the quadrant boundaries (±π/4, ±3π/4) and the zeros (0, ±π/2, ±π).
    for (int k = -4; k <= 4; ++k)
        for (int j = 0; j < 20000; ++j)
        {
            const double d = std::pow(10.0, e(rng)) * (j % 2 ? 1.0 : -1.0);
            const double x = std::clamp(k * 0.25 * kPi + d, -kPi, kPi);
            if (x != 0.0)
                check(x);
        }
    for (double x : {kPi, -kPi, kHalfPi, -kHalfPi, std::nextafter(kPi, 0.0), std::nextafter(kHalfPi, 0.0), 1e-300})
        check(x);
    double s, c, omc;
    sinCosOmc(0.0, s, c, omc);
    EXPECT_EQ(s, 0.0);
    EXPECT_EQ(c, 1.0);
    EXPECT_EQ(omc, 0.0);
    std::cout << "[ sincos   ] worst error sin " << worstS << " ulp, cos " << worstC << " ulp\n";
}
