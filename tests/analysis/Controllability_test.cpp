// SPDX-License-Identifier: BSD-3-Clause
#include <gtest/gtest.h>

#include <random>

#include "MatrixAssert.h"
#include "TestSeed.h"
#include "kinosteer/analysis/Controllability.h"

using namespace kinosteer::analysis;

namespace
{
    Eigen::MatrixXd mat(int r, int c, std::initializer_list<double> v)
    {
        Eigen::MatrixXd M(r, c);
        auto it = v.begin();
        for (int i = 0; i < r; ++i)
            for (int j = 0; j < c; ++j)
                M(i, j) = *it++;
        return M;
    }
}  // namespace

TEST(Controllability, DoubleIntegratorHasKalmanRankTwo)
{
    const Eigen::MatrixXd A = mat(2, 2, {0, 1, 0, 0});
    const Eigen::MatrixXd B = mat(2, 1, {0, 1});
    const KalmanRank k = kalmanRank(A, B);
    EXPECT_EQ(k.rank, 2);
    EXPECT_TRUE(k.controllable);
    // C = [B AB] = [0 1; 1 0]: both singular values are 1.
    EXPECT_TRUE(kinosteer::test::matricesNear(k.matrix, mat(2, 2, {0, 1, 1, 0}), 0.0));
    EXPECT_NEAR(k.singularValues(0), 1.0, 1e-15);
    EXPECT_NEAR(k.singularValues(1), 1.0, 1e-15);
    EXPECT_DOUBLE_EQ(k.tolerance, kRankTolerance * 2.0 * 1.0);

    const PbhResult pbh = pbhTest(A, B);
    EXPECT_TRUE(pbh.controllable);
    ASSERT_EQ(pbh.modes.size(), 1u);  // λ = 0 twice (a Jordan block) is one mode
    EXPECT_EQ(pbh.modes[0].multiplicity, 2);
    EXPECT_EQ(pbh.modes[0].rank, 2);
    EXPECT_EQ(pbh.describeUncontrollable(), "");
}

TEST(Controllability, UncontrollableModeIsNamedByPbh)
{
    // ẋ₁ = x₁ + u, ẋ₂ = 2x₂: the mode λ = 2 (left vector e₂) cannot be moved.
    const Eigen::MatrixXd A = mat(2, 2, {1, 0, 0, 2});
    const Eigen::MatrixXd B = mat(2, 1, {1, 0});
    const KalmanRank k = kalmanRank(A, B);
    EXPECT_EQ(k.rank, 1);
    EXPECT_FALSE(k.controllable);
    EXPECT_LE(k.singularValues(1), k.tolerance);

    const PbhResult pbh = pbhTest(A, B);
    EXPECT_FALSE(pbh.controllable);
    EXPECT_FALSE(pbh.stabilizable);  // λ = 2 is unstable
    int uncontrollable = 0;
    for (const auto &m : pbh.modes)
        if (m.uncontrollable)
        {
            ++uncontrollable;
            EXPECT_NEAR(m.eigenvalue.real(), 2.0, 1e-14);
            EXPECT_EQ(m.eigenvalue.imag(), 0.0);
            EXPECT_EQ(m.rank, 1);
            ASSERT_EQ(m.leftVector.size(), 2);
            EXPECT_NEAR(std::abs(m.leftVector(0)), 0.0, 1e-14);
            EXPECT_NEAR(std::abs(m.leftVector(1)), 1.0, 1e-14);
        }
        else
        {
            EXPECT_NEAR(m.eigenvalue.real(), 1.0, 1e-14);
            EXPECT_EQ(m.rank, 2);
        }
    EXPECT_EQ(uncontrollable, 1);
    EXPECT_EQ(pbh.describeUncontrollable(), "λ = 2 (left vector [0, 1])");
}

TEST(Controllability, StableUncontrollableModeIsStabilizable)
{
    const Eigen::MatrixXd A = mat(2, 2, {0, 1, 0, -3});
    const Eigen::MatrixXd B = mat(2, 1, {1, 0});
    const PbhResult pbh = pbhTest(A, B);
    EXPECT_FALSE(pbh.controllable);
    EXPECT_TRUE(pbh.stabilizable);
    EXPECT_NE(pbh.describeUncontrollable().find("λ = -3"), std::string::npos) << pbh.describeUncontrollable();
}

TEST(Controllability, ComplexUncontrollableOscillator)
{
    // A controllable integrator beside an undriven oscillator ±i.
    Eigen::MatrixXd A = Eigen::MatrixXd::Zero(3, 3);
    A(1, 2) = 1.0;
    A(2, 1) = -1.0;
    const Eigen::MatrixXd B = mat(3, 1, {1, 0, 0});
    EXPECT_EQ(kalmanRank(A, B).rank, 1);
    const PbhResult pbh = pbhTest(A, B);
    int complexModes = 0;
    for (const auto &m : pbh.modes)
        if (std::abs(m.eigenvalue.imag()) > 0.5)
        {
            ++complexModes;
            EXPECT_TRUE(m.uncontrollable);
            EXPECT_NEAR(std::abs(m.eigenvalue.imag()), 1.0, 1e-14);
            // The left vector lies in the oscillator's coordinates.
            EXPECT_NEAR(std::abs(m.leftVector(0)), 0.0, 1e-14);
            EXPECT_NEAR(m.leftVector.norm(), 1.0, 1e-14);
        }
        else
            EXPECT_FALSE(m.uncontrollable);
    EXPECT_EQ(complexModes, 2);
    EXPECT_FALSE(pbh.stabilizable);  // Re λ = 0 is not stable
}

TEST(Controllability, MultiInputChainOfIntegrators)
{
    // Two decoupled triple integrators driven on their last state: rank 6.
    Eigen::MatrixXd A = Eigen::MatrixXd::Zero(6, 6);
    Eigen::MatrixXd B = Eigen::MatrixXd::Zero(6, 2);
    for (int axis = 0; axis < 2; ++axis)
    {
        A(3 * axis, 3 * axis + 1) = 1.0;
        A(3 * axis + 1, 3 * axis + 2) = 1.0;
        B(3 * axis + 2, axis) = 1.0;
    }
    EXPECT_EQ(kalmanRank(A, B).rank, 6);
    EXPECT_TRUE(pbhTest(A, B).controllable);
    // Remove the second input: that chain's mode λ = 0 becomes uncontrollable, rank 3.
    B.col(1).setZero();
    EXPECT_EQ(kalmanRank(A, B).rank, 3);
    const PbhResult pbh = pbhTest(A, B);
    EXPECT_FALSE(pbh.controllable);
    ASSERT_EQ(pbh.modes.size(), 1u);
    EXPECT_EQ(pbh.modes[0].multiplicity, 6);
    EXPECT_EQ(pbh.modes[0].rank, 5);  // one Jordan chain is missing a left direction
}

TEST(Controllability, RandomControllableSystemsAgreeWithPbh)
{
    std::mt19937_64 rng(kinosteer::test::seed(41));
    std::normal_distribution<double> g(0.0, 1.0);
    for (std::size_t trial = 0; trial < kinosteer::test::scaled(200); ++trial)
    {
        const int n = 2 + static_cast<int>(trial % 7);
        Eigen::MatrixXd A(n, n), B(n, 1);
        for (int i = 0; i < n; ++i)
        {
            B(i, 0) = g(rng);
            for (int j = 0; j < n; ++j)
                A(i, j) = g(rng);
        }
        // Generic systems are controllable; a similarity transform that splits off one
        // state from the input makes exactly one mode uncontrollable.
        EXPECT_EQ(kalmanRank(A, B).rank, n) << "trial " << trial;
        EXPECT_TRUE(pbhTest(A, B).controllable) << "trial " << trial;
        Eigen::MatrixXd A2 = A, B2 = B;
        A2.row(n - 1).setZero();
        A2.col(n - 1).setZero();
        A2(n - 1, n - 1) = 0.5 + 0.1 * static_cast<double>(trial % 5);
        B2(n - 1, 0) = 0.0;
        Eigen::MatrixXd T = 3.0 * Eigen::MatrixXd::Identity(n, n);
        for (int i = 0; i < n; ++i)
            for (int j = 0; j < n; ++j)
                T(i, j) += 0.5 * g(rng);
        const Eigen::MatrixXd Ti = T.inverse();
        const KalmanRank k = kalmanRank(T * A2 * Ti, T * B2);
        EXPECT_EQ(k.rank, n - 1) << "trial " << trial;
        const PbhResult pbh = pbhTest(T * A2 * Ti, T * B2);
        int bad = 0;
        for (const auto &m : pbh.modes)
            if (m.uncontrollable)
            {
                ++bad;
                EXPECT_NEAR(m.eigenvalue.real(), A2(n - 1, n - 1), 1e-9) << "trial " << trial;
            }
        EXPECT_EQ(bad, 1) << "trial " << trial;
    }
}

TEST(Controllability, RejectsMismatchedSizes)
{
    const Eigen::MatrixXd A = Eigen::MatrixXd::Zero(2, 3);
    const Eigen::MatrixXd B = Eigen::MatrixXd::Zero(2, 1);
    try
    {
        kalmanRank(A, B);
        FAIL() << "no exception";
    }
    catch (const std::invalid_argument &e)
    {
        EXPECT_NE(std::string(e.what()).find("A must be square"), std::string::npos) << e.what();
    }
    try
    {
        pbhTest(Eigen::MatrixXd::Zero(2, 2), Eigen::MatrixXd::Zero(3, 1));
        FAIL() << "no exception";
    }
    catch (const std::invalid_argument &e)
    {
        EXPECT_NE(std::string(e.what()).find("B must have 2 rows"), std::string::npos) << e.what();
    }
    Eigen::MatrixXd Anan = Eigen::MatrixXd::Zero(2, 2);
    Anan(0, 0) = std::nan("");
    EXPECT_THROW(kalmanRank(Anan, B), std::invalid_argument);
}
