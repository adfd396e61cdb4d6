// SPDX-License-Identifier: BSD-3-Clause
#include <gtest/gtest.h>

#include <random>

#include "TestSeed.h"
#include "kinosteer/steering/Angle.h"

using namespace kinosteer;

TEST(Angle, WrapPiRange)
{
    std::mt19937_64 rng(test::seed(11));
    std::uniform_real_distribution<double> u(-1e4, 1e4);
    for (int i = 0; i < 200000; ++i)
    {
        const double a = u(rng);
        const double w = wrapPi(a);
        ASSERT_GE(w, -kPi);
        ASSERT_LT(w, kPi);
        // Same direction: the difference is a multiple of 2π.
        ASSERT_NEAR(std::remainder(a - w, kTwoPi), 0.0, 1e-11) << a;
    }
}

TEST(Angle, WrapTwoPiNeverTurnsRoundingIntoALoop)
{
    EXPECT_EQ(wrapTwoPi(-1e-17), 0.0);
    EXPECT_EQ(wrapTwoPi(-5e-15), 0.0);
    EXPECT_EQ(wrapTwoPi(kTwoPi), 0.0);
    EXPECT_EQ(wrapTwoPi(0.0), 0.0);
    EXPECT_NEAR(wrapTwoPi(-1e-6), kTwoPi - 1e-6, 1e-15);
    EXPECT_NEAR(wrapTwoPi(3 * kTwoPi + 1.0), 1.0, 1e-12);
    EXPECT_NEAR(wrapTwoPi(-3 * kTwoPi - 1.0), kTwoPi - 1.0, 1e-12);
}

TEST(Angle, WrapTwoPiRange)
{
    std::mt19937_64 rng(test::seed(12));
    std::uniform_real_distribution<double> u(-1e3, 1e3);
    for (int i = 0; i < 200000; ++i)
    {
        const double a = u(rng);
        const double w = wrapTwoPi(a);
        ASSERT_GE(w, 0.0);
        ASSERT_LT(w, kTwoPi);
        ASSERT_NEAR(std::remainder(a - w, kTwoPi), 0.0, 1e-11) << a;
    }
}

TEST(Angle, WrapPiBoundaries)
{
    EXPECT_EQ(wrapPi(kPi), -kPi);
    EXPECT_EQ(wrapPi(-kPi), -kPi);
    EXPECT_NEAR(wrapPi(3 * kPi - 1e-9), kPi - 1e-9, 1e-12);
    EXPECT_DOUBLE_EQ(angleDiff(0.1, -0.1), -0.2);
    EXPECT_NEAR(angleDiff(kPi - 0.1, -kPi + 0.1), 0.2, 1e-15);
}
