// SPDX-License-Identifier: BSD-3-Clause
// Controllability against independent answers: systems built with a known controllable
// dimension k (a controllable pair beside an undriven block, hidden by a random similarity),
// and the classic ill-conditioned case where the Kalman matrix is Vandermonde. The staircase,
// the Kalman test's rank and the PBH test must all give the built answer; they never disagree.
#include <gtest/gtest.h>

#include <cmath>
#include <random>

#include "TestSeed.h"
#include "kinosteer/analysis/Controllability.h"

using namespace kinosteer::analysis;

namespace
{
    Eigen::MatrixXd gaussian(std::mt19937_64 &rng, int r, int c)
    {
        std::normal_distribution<double> g(0.0, 1.0);
        Eigen::MatrixXd M(r, c);
        for (int i = 0; i < r; ++i)
            for (int j = 0; j < c; ++j)
                M(i, j) = g(rng);
        return M;
    }

    /// A random orthogonal matrix (Q of the QR of a Gaussian matrix).
    Eigen::MatrixXd orthogonal(std::mt19937_64 &rng, int n)
    {
        return Eigen::HouseholderQR<Eigen::MatrixXd>(gaussian(rng, n, n)).householderQ();
    }

    struct Built
    {
        Eigen::MatrixXd A, B;
        Eigen::MatrixXd A22;  // the undriven block: its eigenvalues are the uncontrollable modes
        int k;                // controllable dimension
    };

    /// (A, B) = T·([[A11, A12], [0, A22]], [[B1], [0]])·T⁻¹ with (A11, B1) controllable,
    /// A22's eigenvalues kept ≥ 0.3 away from A11's, and T orthogonal or well-conditioned.
    Built build(std::mt19937_64 &rng, int n, int m, int k, bool orthogonalT)
    {
        for (;;)
        {
            Eigen::MatrixXd A = Eigen::MatrixXd::Zero(n, n), B = Eigen::MatrixXd::Zero(n, m);
            // (A11, B1) in controllable Hessenberg form with every step well away from zero:
            // B1's first column is |b| ≥ 0.5 times e1, and A11's subdiagonal entries are
            // ≥ 0.5 in size, so each staircase decision has a singular value ≥ 0.5 (before
            // the unit scaling) and the built dimension is the only right answer.
            std::uniform_real_distribution<double> step(0.5, 1.5);
            std::bernoulli_distribution sign(0.5);
            Eigen::MatrixXd A11 = gaussian(rng, k, k);
            for (int i = 0; i < k; ++i)
                for (int j = 0; j + 1 < i; ++j)
                    A11(i, j) = 0.0;
            for (int i = 1; i < k; ++i)
                A11(i, i - 1) = (sign(rng) ? 1.0 : -1.0) * step(rng);
            Eigen::MatrixXd B1 = gaussian(rng, k, m);
            if (k > 0)
            {
                B1.col(0).setZero();
                B1(0, 0) = (sign(rng) ? 1.0 : -1.0) * step(rng);
            }
            A.topLeftCorner(k, k) = A11;
            A.topRightCorner(k, n - k) = gaussian(rng, k, n - k);
            const Eigen::MatrixXd A22 = gaussian(rng, n - k, n - k);
            A.bottomRightCorner(n - k, n - k) = A22;
            B.topRows(k) = B1;
            if (k > 0 && k < n)
            {
                const Eigen::VectorXcd e1 = Eigen::EigenSolver<Eigen::MatrixXd>(A.topLeftCorner(k, k), false).eigenvalues();
                const Eigen::VectorXcd e2 = Eigen::EigenSolver<Eigen::MatrixXd>(A22, false).eigenvalues();
                double gap = 1e300;
                for (Eigen::Index i = 0; i < e1.size(); ++i)
                    for (Eigen::Index j = 0; j < e2.size(); ++j)
                        gap = std::min(gap, std::abs(e1(i) - e2(j)));
                if (gap < 0.3)
                    continue;
            }
            Eigen::MatrixXd T;
            if (orthogonalT)
                T = orthogonal(rng, n);
            else
            {
                // Well-conditioned (cond ≤ 100): T·A·T⁻¹ keeps the zero blocks zero to ~cond·ε.
                T = 2.0 * Eigen::MatrixXd::Identity(n, n) + 0.3 * gaussian(rng, n, n);
                const Eigen::VectorXd sv = Eigen::JacobiSVD<Eigen::MatrixXd>(T).singularValues();
                if (sv(0) > 100.0 * sv(n - 1))
                    continue;
            }
            const Eigen::MatrixXd Ti = T.inverse();
            return Built{T * A * Ti, T * B, A22, k};
        }
    }
}  // namespace

TEST(ControllabilityProperty, KnownDimensionIsFoundByStaircaseKalmanAndPbh)
{
    std::mt19937_64 rng(kinosteer::test::seed(77));
    std::size_t cases = 0, uncertain = 0;
    for (std::size_t trial = 0; trial < kinosteer::test::scaled(3000); ++trial)
    {
        const int n = 1 + static_cast<int>(trial % 12);
        const int m = 1 + static_cast<int>((trial / 12) % 3);
        const int k = static_cast<int>((trial / 36) % static_cast<std::size_t>(n + 1));
        const Built s = build(rng, n, m, k, trial % 2 == 0);
        const ControllabilityStaircase st = controllabilityStaircase(s.A, s.B);
        ++cases;
        if (!st.decisive)
        {
            // Random non-normal blocks are sometimes within ~1e-11 of a system with another
            // dimension: the staircase must then say its verdict is uncertain (never a
            // confident wrong answer), and such cases must stay rare.
            ++uncertain;
            continue;
        }
        ASSERT_EQ(st.dimension, k) << "trial " << trial << " n " << n << " m " << m << " margin " << st.margin
                                   << " dropped " << st.dropped << " tolerance " << st.tolerance << " blocks "
                                   << ::testing::PrintToString(st.blocks);
        EXPECT_EQ(st.controllable, k == n);
        int sum = 0;
        for (int b : st.blocks)
        {
            EXPECT_GE(b, 1);
            EXPECT_LE(b, m);  // a staircase block never has more rows than inputs
            sum += b;
        }
        EXPECT_EQ(sum, k);
        // Q is orthogonal and QᵀÂQ, QᵀB̂ (Â, B̂ at unit norm) are the returned forms.
        const Eigen::MatrixXd I = Eigen::MatrixXd::Identity(n, n);
        EXPECT_LE((st.Q.transpose() * st.Q - I).norm(), 1e-12 * n);
        const auto unit = [](const Eigen::MatrixXd &M) {
            const double top = M.cwiseAbs().maxCoeff();
            return top > 0.0 ? Eigen::MatrixXd(M / top) : M;
        };
        const Eigen::MatrixXd Ahat = unit(s.A), Bhat = unit(s.B);
        EXPECT_LE((st.Q.transpose() * Ahat * st.Q - st.A).norm(), 1e-10) << "trial " << trial;
        EXPECT_LE((st.Q.transpose() * Bhat - st.B).norm(), 1e-10) << "trial " << trial;
        // The zero pattern is exact: no input reaches the uncontrollable rows.
        EXPECT_EQ(st.B.bottomRows(n - k).norm(), 0.0);
        EXPECT_EQ(st.A.bottomLeftCorner(n - k, k).norm(), 0.0);

        const KalmanRank kal = kalmanRank(s.A, s.B);
        EXPECT_EQ(kal.rank, k) << "trial " << trial;
        EXPECT_EQ(kal.controllable, k == n);

        const PbhResult pbh = pbhTest(s.A, s.B);
        EXPECT_EQ(pbh.controllable, k == n) << "trial " << trial;
        // Every uncontrollable PBH mode is an eigenvalue of A22, and every eigenvalue of A22
        // is found uncontrollable.
        if (k < n)
        {
            const Eigen::VectorXcd e2 = Eigen::EigenSolver<Eigen::MatrixXd>(s.A22, false).eigenvalues();
            for (const auto &mode : pbh.modes)
            {
                double nearest = 1e300;
                for (Eigen::Index j = 0; j < e2.size(); ++j)
                    nearest = std::min(nearest, std::abs(mode.eigenvalue - e2(j)));
                EXPECT_EQ(mode.uncontrollable, nearest < 1e-6)
                    << "trial " << trial << " λ = " << mode.eigenvalue << " nearest A22 eigenvalue " << nearest;
            }
        }
    }
    EXPECT_EQ(cases, kinosteer::test::scaled(3000));
    EXPECT_LE(uncertain * 200, cases) << uncertain << " of " << cases << " verdicts uncertain";
}

TEST(ControllabilityProperty, VandermondeKalmanMatrixDoesNotFoolTheVerdict)
{
    // ẋ = diag(1, …, n)x + 1u: distinct eigenvalues, every mode driven, controllable. Its
    // Kalman matrix is the Vandermonde matrix of 1…n, whose condition number passes 1e13 at
    // n = 10, where its SVD loses the last rank.
    bool sawIllConditioned = false;
    for (int n = 1; n <= 20; ++n)
    {
        Eigen::MatrixXd A = Eigen::MatrixXd::Zero(n, n);
        for (int i = 0; i < n; ++i)
            A(i, i) = i + 1.0;
        const Eigen::MatrixXd B = Eigen::MatrixXd::Ones(n, 1);
        const ControllabilityStaircase st = controllabilityStaircase(A, B);
        EXPECT_TRUE(st.controllable) << "n = " << n;
        EXPECT_GT(st.margin, 1e3 * st.tolerance) << "n = " << n;  // decided far from the threshold
        const KalmanRank kal = kalmanRank(A, B);
        EXPECT_EQ(kal.rank, n) << "n = " << n;
        EXPECT_TRUE(kal.controllable) << "n = " << n;
        EXPECT_LE(kal.matrixRank, n);
        if (kal.matrixRank < n)
        {
            sawIllConditioned = true;
            EXPECT_GT(kal.conditionNumber, 1e11) << "n = " << n;
        }
        EXPECT_TRUE(pbhTest(A, B).controllable) << "n = " << n;
    }
    EXPECT_TRUE(sawIllConditioned) << "the Kalman matrix's own SVD never lost rank: the case tests nothing";
}

TEST(ControllabilityProperty, RandomTwentyByTwentyPairsAreControllable)
{
    std::mt19937_64 rng(kinosteer::test::seed(78));
    for (std::size_t trial = 0; trial < kinosteer::test::scaled(200); ++trial)
    {
        const Eigen::MatrixXd A = gaussian(rng, 20, 20), B = gaussian(rng, 20, 1);
        const KalmanRank kal = kalmanRank(A, B);
        EXPECT_EQ(kal.rank, 20) << "trial " << trial;
        EXPECT_TRUE(pbhTest(A, B).controllable) << "trial " << trial;
    }
}

TEST(ControllabilityProperty, ScaleDoesNotChangeTheAnswer)
{
    std::mt19937_64 rng(kinosteer::test::seed(79));
    for (std::size_t trial = 0; trial < kinosteer::test::scaled(300); ++trial)
    {
        const int n = 2 + static_cast<int>(trial % 8);
        const int k = static_cast<int>(trial % static_cast<std::size_t>(n + 1));
        const Built s = build(rng, n, 1, k, true);
        for (const double ca : {1e-150, 1e-8, 1.0, 1e8, 1e150})
            for (const double cb : {1e-150, 1.0, 1e150})
                EXPECT_EQ(controllabilityStaircase(ca * s.A, cb * s.B).dimension, k)
                    << "trial " << trial << " scales " << ca << ", " << cb;
    }
}

TEST(ControllabilityProperty, DegenerateInputs)
{
    // B = 0: nothing is reached. A = 0: B's own rank.
    EXPECT_EQ(controllabilityStaircase(Eigen::MatrixXd::Identity(3, 3), Eigen::MatrixXd::Zero(3, 2)).dimension, 0);
    Eigen::MatrixXd B(3, 2);
    B << 1, 0, 0, 1, 0, 0;
    EXPECT_EQ(controllabilityStaircase(Eigen::MatrixXd::Zero(3, 3), B).dimension, 2);
    // Overflowing powers of A: the Kalman matrix is not finite, the rank still comes out.
    Eigen::MatrixXd A = 1e200 * Eigen::MatrixXd::Identity(4, 4);
    A(0, 1) = 1e200;
    A(1, 2) = 1e200;
    A(2, 3) = 1e200;
    Eigen::MatrixXd b = Eigen::MatrixXd::Zero(4, 1);
    b(3, 0) = 1.0;
    const KalmanRank kal = kalmanRank(A, b);
    EXPECT_EQ(kal.rank, 4);
    EXPECT_TRUE(kal.controllable);
    EXPECT_THROW(controllabilityStaircase(Eigen::MatrixXd(2, 3), Eigen::MatrixXd(2, 1)), std::invalid_argument);
}
