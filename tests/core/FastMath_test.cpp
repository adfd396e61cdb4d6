#include <gtest/gtest.h>

#include <cmath>
#include <random>

#include "TestSeed.h"
#include "kinosteer/core/FastMath.h"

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
