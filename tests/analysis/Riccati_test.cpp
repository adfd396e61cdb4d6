// SPDX-License-Identifier: BSD-3-Clause
#include <gtest/gtest.h>

#include <Eigen/Eigenvalues>

#include <cmath>
#include <random>

#include "MatrixAssert.h"
#include "TestSeed.h"
#include "kinosteer/analysis/Controllability.h"
#include "kinosteer/analysis/Riccati.h"

using namespace kinosteer::analysis;
using kinosteer::test::matricesNear;

namespace
{
    /// The acceptance bound of the issue: ‖Res(P)‖_F ≤ 1e-10·‖P‖_F.
    constexpr double kResidualBound = 1e-10;

    ::testing::AssertionResult isStabilizingSolution(const Eigen::MatrixXd &A, const Eigen::MatrixXd &B,
                                                    const Eigen::MatrixXd &Q, const Eigen::MatrixXd &R,
                                                    const CareSolution &s)
    {
        const double res = careResidual(A, B, Q, R, s.P).norm();
        if (!(res <= kResidualBound * s.P.norm()))
            return ::testing::AssertionFailure() << "‖A−BK‖ " << (A - B * s.K).norm() << " ‖K‖ " << s.K.norm() << " newton " << s.newtonIterations << " residual " << res << " > 1e-10·‖P‖ = " << kResidualBound * s.P.norm()
                                                 << "\nP =\n"
                                                 << s.P;
        if (!matricesNear(s.P, s.P.transpose(), 0.0))
            return ::testing::AssertionFailure() << "P is not symmetric";
        const Eigen::VectorXd ev = Eigen::SelfAdjointEigenSolver<Eigen::MatrixXd>(s.P).eigenvalues();
        if (ev(0) < -1e-10 * s.P.norm())
            return ::testing::AssertionFailure() << "P is not PSD (λmin " << ev(0) << ")";
        const Eigen::VectorXcd cl = Eigen::EigenSolver<Eigen::MatrixXd>(A - B * s.K).eigenvalues();
        for (Eigen::Index i = 0; i < cl.size(); ++i)
            if (!(cl(i).real() < 0.0))
                return ::testing::AssertionFailure() << "closed loop not Hurwitz: " << cl(i);
        // K = R⁻¹BᵀP.
        const Eigen::MatrixXd K = R.llt().solve(B.transpose() * s.P);
        auto k = matricesNear(s.K, K, 1e-12 * std::max(1.0, K.cwiseAbs().maxCoeff()));
        if (!k)
            return k;
        return ::testing::AssertionSuccess();
    }

    CareFailure failureOf(const Eigen::MatrixXd &A, const Eigen::MatrixXd &B, const Eigen::MatrixXd &Q,
                          const Eigen::MatrixXd &R, std::string *message)
    {
        try
        {
            solveCare(A, B, Q, R);
        }
        catch (const CareError &e)
        {
            *message = e.what();
            return e.failure();
        }
        *message = "no exception";
        return CareFailure::NoConvergence;
    }

    Eigen::MatrixXd m1(double v) { return Eigen::MatrixXd::Constant(1, 1, v); }
}  // namespace

TEST(Riccati, DoubleIntegratorClosedForm)
{
    Eigen::MatrixXd A(2, 2), B(2, 1);
    A << 0, 1, 0, 0;
    B << 0, 1;
    const CareSolution s = solveCare(A, B, Eigen::MatrixXd::Identity(2, 2), m1(1.0));
    const double r3 = std::sqrt(3.0);
    Eigen::MatrixXd P(2, 2), K(1, 2);
    P << r3, 1, 1, r3;
    K << 1, r3;
    EXPECT_TRUE(matricesNear(s.P, P, 1e-10));
    EXPECT_TRUE(matricesNear(s.K, K, 1e-10));
    EXPECT_LE(s.residual, 1e-14);
    EXPECT_TRUE(isStabilizingSolution(A, B, Eigen::MatrixXd::Identity(2, 2), m1(1.0), s));
}

TEST(Riccati, ScalarClosedForm)
{
    // ẋ = ax + bu: p = r(a + √(a² + b²q/r))/b² for every sign of a.
    for (double a : {-3.0, -0.1, 0.0, 0.7, 5.0})
        for (double q : {0.01, 1.0, 100.0})
            for (double r : {1e-3, 1.0, 10.0})
            {
                const double b = 2.0;
                const double p = r * (a + std::sqrt(a * a + b * b * q / r)) / (b * b);
                const CareSolution s = solveCare(m1(a), m1(b), m1(q), m1(r));
                EXPECT_NEAR(s.P(0, 0), p, 1e-12 * p) << "a " << a << " q " << q << " r " << r;
                EXPECT_NEAR(s.K(0, 0), b * p / r, 1e-12 * b * p / r);
            }
}

TEST(Riccati, LyapunovSolverResidual)
{
    std::mt19937_64 rng(kinosteer::test::seed(51));
    std::normal_distribution<double> g(0.0, 1.0);
    for (int n = 1; n <= 10; ++n)
    {
        Eigen::MatrixXd A(n, n), M(n, n);
        for (int i = 0; i < n; ++i)
            for (int j = 0; j < n; ++j)
            {
                A(i, j) = g(rng);
                M(i, j) = g(rng);
            }
        // Shift to make A Hurwitz.
        const double shift = Eigen::EigenSolver<Eigen::MatrixXd>(A).eigenvalues().real().maxCoeff() + 0.5;
        A -= shift * Eigen::MatrixXd::Identity(n, n);
        const Eigen::MatrixXd C = M * M.transpose();
        const Eigen::MatrixXd X = solveLyapunov(A, C);
        const Eigen::MatrixXd res = A.transpose() * X + X * A + C;
        EXPECT_LE(res.norm(), 1e-12 * (1.0 + X.norm() * A.norm())) << "n " << n;
    }
    EXPECT_THROW(solveLyapunov(Eigen::MatrixXd::Zero(2, 2), Eigen::MatrixXd::Identity(2, 2)), std::invalid_argument);
}

TEST(Riccati, RandomStabilizableSystems)
{
    // The family: n ∈ [1, 10], m ∈ [⌈n/4⌉, min(n, 3)] inputs, A with N(0, 1/n) entries (spectrum O(1)
    // at every n), B N(0, 1), Q = LLᵀ, R = LLᵀ + 0.1·I. Draws whose distance to
    // uncontrollability (min over modes of σ_min[λI − A, B] / σ_max) is below 1e-3 are
    // redrawn: their gains reach ‖K‖ ~ 1e5–1e6, where rounding P to double alone leaves a
    // residual ~eps·‖A − BK‖·‖P‖ > 1e-10·‖P‖ whatever the solver (the ill-conditioned
    // cases are tested by name below). Single-input systems of order 9–10 are left to
    // those cases for the same reason: their random draws are nearly uncontrollable.
    std::mt19937_64 rng(kinosteer::test::seed(52));
    std::normal_distribution<double> g(0.0, 1.0);
    std::uniform_int_distribution<int> dimension(1, 10);
    const std::size_t count = kinosteer::test::scaled(240);
    double worst = 0.0;
    std::size_t redrawn = 0;
    for (std::size_t trial = 0; trial < count; ++trial)
    {
        const int n = dimension(rng);
        const int mMin = (n + 3) / 4, mMax = std::min(n, 3);
        const int m = mMin + static_cast<int>(trial % static_cast<std::size_t>(mMax - mMin + 1));
        Eigen::MatrixXd A(n, n), B(n, m), Lq(n, n), Lr(m, m);
        const double scale = 1.0 / std::sqrt(static_cast<double>(n));
        for (int i = 0; i < n; ++i)
            for (int j = 0; j < n; ++j)
            {
                A(i, j) = scale * g(rng);
                Lq(i, j) = g(rng);
            }
        for (int i = 0; i < n; ++i)
            for (int j = 0; j < m; ++j)
                B(i, j) = g(rng);
        for (int i = 0; i < m; ++i)
            for (int j = 0; j < m; ++j)
                Lr(i, j) = g(rng);
        double gap = 1.0;
        for (const auto &mode : pbhTest(A, B).modes)
            gap = std::min(gap, mode.relativeGap);
        if (gap < 1e-3)
        {
            ++redrawn;
            --trial;
            ASSERT_LT(redrawn, count) << "the family is mostly ill-conditioned: the generator is wrong";
            continue;
        }
        const Eigen::MatrixXd Q = Lq * Lq.transpose();
        const Eigen::MatrixXd R = Lr * Lr.transpose() + 0.1 * Eigen::MatrixXd::Identity(m, m);
        const CareSolution s = solveCare(A, B, Q, R);
        ASSERT_TRUE(isStabilizingSolution(A, B, Q, R, s)) << "trial " << trial << " n " << n << " m " << m;
        worst = std::max(worst, s.relativeResidual);
    }
    std::cout << "[ info     ] worst relative residual over " << count << " systems: " << worst << " (" << redrawn
              << " nearly uncontrollable draws redrawn)\n";
}

TEST(Riccati, RandomSystemsWithStableUncontrollableModes)
{
    // Stabilizable but not controllable: a stable block the input cannot reach.
    std::mt19937_64 rng(kinosteer::test::seed(53));
    std::normal_distribution<double> g(0.0, 1.0);
    for (std::size_t trial = 0; trial < kinosteer::test::scaled(40); ++trial)
    {
        const int n1 = 2 + static_cast<int>(trial % 4), n2 = 1 + static_cast<int>(trial % 3), n = n1 + n2;
        Eigen::MatrixXd A = Eigen::MatrixXd::Zero(n, n), B = Eigen::MatrixXd::Zero(n, 1);
        for (int i = 0; i < n1; ++i)
        {
            B(i, 0) = g(rng);
            for (int j = 0; j < n; ++j)
                A(i, j) = g(rng);
        }
        for (int i = n1; i < n; ++i)
            A(i, i) = -1.0 - std::fabs(g(rng));
        const Eigen::MatrixXd Q = Eigen::MatrixXd::Identity(n, n);
        const Eigen::MatrixXd R = m1(1.0);
        ASSERT_TRUE(isStabilizingSolution(A, B, Q, R, solveCare(A, B, Q, R))) << "trial " << trial;
    }
}

TEST(Riccati, IllConditionedCases)
{
    struct Case
    {
        const char *name;
        Eigen::MatrixXd A, B, Q, R;
    };
    std::vector<Case> cases;
    {
        // Cheap control: R = 1e-8 (gains ~1e4).
        Eigen::MatrixXd A(2, 2), B(2, 1);
        A << 0, 1, 0, 0;
        B << 0, 1;
        cases.push_back({"cheap control", A, B, Eigen::MatrixXd::Identity(2, 2), m1(1e-8)});
        // Expensive control: R = 1e8.
        cases.push_back({"expensive control", A, B, Eigen::MatrixXd::Identity(2, 2), m1(1e8)});
        // Nearly singular Q: only the position is weighted, barely.
        Eigen::MatrixXd Q = Eigen::MatrixXd::Zero(2, 2);
        Q(0, 0) = 1e-8;
        cases.push_back({"tiny position weight", A, B, Q, m1(1.0)});
    }
    {
        // Lightly damped oscillator with widely spread time scales (stiff).
        Eigen::MatrixXd A(4, 4), B(4, 1);
        A << 0, 1, 0, 0, -1e4, -1e-2, 0, 0, 0, 0, 0, 1, 0, 0, -1e-2, -1e-3;
        B << 0, 1, 0, 1;
        cases.push_back({"stiff oscillators", A, B, Eigen::MatrixXd::Identity(4, 4), m1(1.0)});
    }
    {
        // Nearly uncontrollable: the input reaches the second unstable mode through 1e-4.
        Eigen::MatrixXd A(2, 2), B(2, 1);
        A << 1, 0, 0, 2;
        B << 1, 1e-4;
        cases.push_back({"weakly controllable", A, B, Eigen::MatrixXd::Identity(2, 2), m1(1.0)});
    }
    {
        // Chain of 10 integrators: Kalman matrix condition ~1e6, Hamiltonian badly scaled.
        const int n = 10;
        Eigen::MatrixXd A = Eigen::MatrixXd::Zero(n, n), B = Eigen::MatrixXd::Zero(n, 1);
        for (int i = 0; i + 1 < n; ++i)
            A(i, i + 1) = 1.0;
        B(n - 1, 0) = 1.0;
        cases.push_back({"10 integrators", A, B, Eigen::MatrixXd::Identity(n, n), m1(1.0)});
        cases.push_back({"10 integrators, scaled weights", A, B, 1e4 * Eigen::MatrixXd::Identity(n, n), m1(1e-4)});
    }
    {
        // Badly scaled units: metres and micrometres in one state.
        Eigen::MatrixXd A(2, 2), B(2, 1), Q(2, 2);
        A << 0, 1e3, 0, -1e-3;
        B << 0, 1e-3;
        Q << 1, 0, 0, 1e-6;
        cases.push_back({"badly scaled units", A, B, Q, m1(1.0)});
    }
    for (const auto &c : cases)
    {
        const CareSolution s = solveCare(c.A, c.B, c.Q, c.R);
        EXPECT_TRUE(isStabilizingSolution(c.A, c.B, c.Q, c.R, s)) << c.name;
    }
}

TEST(Riccati, FailuresNameTheirCause)
{
    Eigen::MatrixXd A(2, 2), B(2, 1);
    A << 0, 1, 0, 0;
    B << 0, 1;
    const Eigen::MatrixXd I2 = Eigen::MatrixXd::Identity(2, 2);
    std::string msg;

    EXPECT_EQ(failureOf(A, B, I2, m1(0.0), &msg), CareFailure::RNotPositiveDefinite);
    EXPECT_NE(msg.find("R must be positive definite"), std::string::npos) << msg;
    EXPECT_EQ(failureOf(A, B, I2, m1(-1.0), &msg), CareFailure::RNotPositiveDefinite);
    EXPECT_NE(msg.find("R must be positive definite"), std::string::npos) << msg;

    Eigen::MatrixXd Rns(2, 2);
    Rns << 1, 2, 0, 1;
    Eigen::MatrixXd B2(2, 2);
    B2.setIdentity();
    EXPECT_EQ(failureOf(A, B2, I2, Rns, &msg), CareFailure::RNotSymmetric);
    EXPECT_NE(msg.find("R must be symmetric"), std::string::npos) << msg;

    Eigen::MatrixXd Qneg = I2;
    Qneg(1, 1) = -1.0;
    EXPECT_EQ(failureOf(A, B, Qneg, m1(1.0), &msg), CareFailure::QNotPositiveSemidefinite);
    EXPECT_NE(msg.find("Q must be positive semidefinite"), std::string::npos) << msg;
    Eigen::MatrixXd Qns = I2;
    Qns(0, 1) = 0.5;
    EXPECT_EQ(failureOf(A, B, Qns, m1(1.0), &msg), CareFailure::QNotSymmetric);

    // Sizes.
    EXPECT_EQ(failureOf(Eigen::MatrixXd::Zero(2, 3), B, I2, m1(1.0), &msg), CareFailure::DimensionMismatch);
    EXPECT_NE(msg.find("A must be square"), std::string::npos) << msg;
    EXPECT_EQ(failureOf(A, Eigen::MatrixXd::Zero(3, 1), I2, m1(1.0), &msg), CareFailure::DimensionMismatch);
    EXPECT_NE(msg.find("B must have 2 rows"), std::string::npos) << msg;
    EXPECT_EQ(failureOf(A, B, Eigen::MatrixXd::Identity(3, 3), m1(1.0), &msg), CareFailure::DimensionMismatch);
    EXPECT_NE(msg.find("Q must be 2x2"), std::string::npos) << msg;
    EXPECT_EQ(failureOf(A, B, I2, Eigen::MatrixXd::Identity(2, 2), &msg), CareFailure::DimensionMismatch);
    EXPECT_NE(msg.find("R must be 1x1"), std::string::npos) << msg;

    // Unstabilizable: ẋ₂ = x₂ is unstable and not driven.
    Eigen::MatrixXd Au(2, 2), Bu(2, 1);
    Au << -1, 0, 0, 1;
    Bu << 1, 0;
    EXPECT_EQ(failureOf(Au, Bu, I2, m1(1.0), &msg), CareFailure::NotStabilizable);
    EXPECT_NE(msg.find("not stabilizable"), std::string::npos) << msg;
    EXPECT_NE(msg.find("λ = 1"), std::string::npos) << msg;
    // Undriven oscillator on the imaginary axis is not stabilizable either.
    Eigen::MatrixXd Ao = Eigen::MatrixXd::Zero(3, 3), Bo = Eigen::MatrixXd::Zero(3, 1);
    Ao(1, 2) = 1.0;
    Ao(2, 1) = -1.0;
    Bo(0, 0) = 1.0;
    EXPECT_EQ(failureOf(Ao, Bo, Eigen::MatrixXd::Identity(3, 3), m1(1.0), &msg), CareFailure::NotStabilizable);

    // Undetectable: Q = 0 on an unstable plant (the optimal "cost" would let it diverge).
    Eigen::MatrixXd Ad(1, 1);
    Ad << 1.0;
    EXPECT_EQ(failureOf(Ad, m1(1.0), m1(0.0), m1(1.0), &msg), CareFailure::NotDetectable);
    EXPECT_NE(msg.find("not detectable"), std::string::npos) << msg;
    // Double integrator weighting only the velocity: the position mode λ = 0 is unseen.
    Eigen::MatrixXd Qv = Eigen::MatrixXd::Zero(2, 2);
    Qv(1, 1) = 1.0;
    EXPECT_EQ(failureOf(A, B, Qv, m1(1.0), &msg), CareFailure::NotDetectable);
    EXPECT_NE(msg.find("λ = 0"), std::string::npos) << msg;

    // Non-finite input.
    Eigen::MatrixXd An = A;
    An(0, 0) = std::numeric_limits<double>::infinity();
    EXPECT_EQ(failureOf(An, B, I2, m1(1.0), &msg), CareFailure::NonFinite);
    EXPECT_NE(msg.find("A has a non-finite entry: A(1, 1) = inf"), std::string::npos) << msg;
    Eigen::MatrixXd Qn = I2;
    Qn(1, 0) = std::nan("");
    EXPECT_EQ(failureOf(A, B, Qn, m1(1.0), &msg), CareFailure::NonFinite);
    EXPECT_NE(msg.find("Q has a non-finite entry: Q(2, 1) = nan"), std::string::npos) << msg;

    // CareError is an std::invalid_argument.
    EXPECT_THROW(solveCare(A, B, I2, m1(0.0)), std::invalid_argument);
}

TEST(Riccati, HugeFiniteEntriesAreNamedNotCalledNonFiniteB)
{
    // Q(1, 1) = 1e308 is finite. Its symmetrisation (Q + Qᵀ)/2 used to overflow to inf, and
    // the detectability check (the dual Kalman test, whose "B" is Q) then said "B has a
    // non-finite entry". Now the solver runs and fails for what it is: the problem is beyond
    // double precision, and the message names the matrix and entry that make it so.
    Eigen::MatrixXd A(2, 2), B(2, 1), Q = Eigen::MatrixXd::Identity(2, 2);
    A << 0, 1, 0, 0;
    B << 0, 1;
    for (double q : {1e308, 1e200})
    {
        Q(0, 0) = q;
        std::string msg;
        const CareFailure f = failureOf(A, B, Q, m1(1.0), &msg);
        EXPECT_NE(f, CareFailure::NonFinite) << msg;
        EXPECT_EQ(msg.find("B has"), std::string::npos) << msg;
        EXPECT_NE(msg.find("beyond double precision"), std::string::npos) << msg;
        EXPECT_NE(msg.find("|Q(1, 1)| = " + std::string(q == 1e308 ? "1e+308" : "1e+200")), std::string::npos)
            << msg;
    }
    // The same on the R side: R = 1e-300 names R(1, 1).
    std::string msg;
    failureOf(A, B, Eigen::MatrixXd::Identity(2, 2), m1(1e-300), &msg);
    EXPECT_NE(msg.find("|R(1, 1)| = 1e-300"), std::string::npos) << msg;
    // A symmetric Q with entries near the largest double is still recognised as symmetric.
    Eigen::MatrixXd Qbig(2, 2);
    Qbig << 1.7e308, -1.7e308, -1.7e308, 1.7e308;
    failureOf(A, B, Qbig, m1(1.0), &msg);
    EXPECT_EQ(msg.find("must be symmetric"), std::string::npos) << msg;
    // Within reach: Q(1, 1) = 1e40 solves (P(1, 1) = √2·1e30).
    Q(0, 0) = 1e40;
    const CareSolution s = solveCare(A, B, Q, m1(1.0));
    EXPECT_NEAR(s.P(0, 0) / 1.4142135623730951e30, 1.0, 1e-9);
}

TEST(Riccati, StableUndetectablePlantIsFine)
{
    // Q = 0 on a stable plant: P = 0, K = 0 is the (stabilizing) solution.
    const CareSolution s = solveCare(m1(-2.0), m1(1.0), m1(0.0), m1(1.0));
    EXPECT_NEAR(s.P(0, 0), 0.0, 1e-14);
    EXPECT_NEAR(s.K(0, 0), 0.0, 1e-14);
}

TEST(Riccati, BadlyScaledProblemIsRefusedNotAnsweredWrong)
{
    // Double integrator, Q = I, R = r: P11 = √(1 + 2√r) → 1, P12 = √r, P22 = √r·√(1 + 2√r).
    // At r = 1e-100 the entries span 50 orders of magnitude; the solver's P has residual ~1.
    Eigen::MatrixXd A(2, 2), B(2, 1);
    A << 0, 1, 0, 0;
    B << 0, 1;
    const Eigen::MatrixXd I2 = Eigen::MatrixXd::Identity(2, 2);
    std::string msg;
    const CareFailure f = failureOf(A, B, I2, Eigen::MatrixXd::Constant(1, 1, 1e-100), &msg);
    EXPECT_TRUE(f == CareFailure::Inaccurate || f == CareFailure::NoConvergence) << msg;
    EXPECT_NE(msg.find("the computed Riccati solution"), std::string::npos) << msg;
    // Within double precision's reach the closed form is met.
    for (const double r : {1e-8, 1e-4, 1.0, 1e4, 1e8})
    {
        const CareSolution s = solveCare(A, B, I2, Eigen::MatrixXd::Constant(1, 1, r));
        const double sr = std::sqrt(r), p11 = std::sqrt(1.0 + 2.0 * sr);
        EXPECT_NEAR(s.P(0, 0), p11, 1e-9 * p11) << "r " << r;
        EXPECT_NEAR(s.P(0, 1), sr, 1e-9 * sr) << "r " << r;
        EXPECT_NEAR(s.P(1, 1), sr * p11, 1e-9 * sr * p11) << "r " << r;
        EXPECT_LE(s.backwardResidual, kCareBackwardTolerance);
    }
}

TEST(Riccati, EveryReturnedSolutionIsCheckedIndependently)
{
    // Random systems over many scales of Q and R (1e-12 … 1e12): solveCare either throws a
    // CareError or returns a P whose residual (recomputed here), symmetry and closed-loop
    // stability hold. It never returns a wrong answer.
    std::mt19937_64 rng(kinosteer::test::seed(54));
    std::normal_distribution<double> g(0.0, 1.0);
    std::uniform_int_distribution<int> dimension(1, 6), exponent(-12, 12);
    std::size_t moderate = 0;
    std::size_t solved = 0, refused = 0;
    for (std::size_t trial = 0; trial < kinosteer::test::scaled(600); ++trial)
    {
        const int n = dimension(rng), m = 1 + static_cast<int>(trial % 2);
        Eigen::MatrixXd A(n, n), B(n, m), Lq(n, n);
        for (int i = 0; i < n; ++i)
            for (int j = 0; j < n; ++j)
            {
                A(i, j) = g(rng) / std::sqrt(static_cast<double>(n));
                Lq(i, j) = g(rng);
            }
        for (int i = 0; i < n; ++i)
            for (int j = 0; j < m; ++j)
                B(i, j) = g(rng);
        const int qe = exponent(rng), re = exponent(rng);
        const Eigen::MatrixXd Q = std::pow(10.0, qe) * (Lq * Lq.transpose());
        const Eigen::MatrixXd R = std::pow(10.0, re) * Eigen::MatrixXd::Identity(m, m);
        // Within Q/R ratios of 1e±6 every draw is solved; beyond, a refusal is allowed.
        const bool mustSolve = std::abs(qe - re) <= 6;
        moderate += mustSolve ? 1 : 0;
        CareSolution s;
        try
        {
            s = solveCare(A, B, Q, R);
        }
        catch (const CareError &e)
        {
            ++refused;
            EXPECT_FALSE(mustSolve) << "trial " << trial << " Q 1e" << qe << " R 1e" << re << ": " << e.what();
            continue;
        }
        ++solved;
        const Eigen::MatrixXd G = B * R.llt().solve(B.transpose());
        const double terms = 2.0 * A.norm() * s.P.norm() + G.norm() * s.P.squaredNorm() + Q.norm();
        EXPECT_LE(careResidual(A, B, Q, R, s.P).norm(), kCareBackwardTolerance * terms * (1.0 + 1e-12))
            << "trial " << trial;
        EXPECT_TRUE(matricesNear(s.P, s.P.transpose(), 0.0));
        const Eigen::VectorXcd cl = Eigen::EigenSolver<Eigen::MatrixXd>(A - B * s.K).eigenvalues();
        for (Eigen::Index i = 0; i < cl.size(); ++i)
            EXPECT_LT(cl(i).real(), 0.0) << "trial " << trial;
    }
    EXPECT_GE(moderate * 3, kinosteer::test::scaled(600)) << "too few moderate draws to test anything";
    std::cout << "[ info     ] " << solved << " solved, " << refused << " refused (all beyond Q/R = 1e±6)\n";
}
