// SPDX-License-Identifier: BSD-3-Clause
// Dual numbers, Jacobians and Lie brackets by forward-mode AD, the Lyndon basis, the rank
// test and the LARC verdicts of the built-in systems.

#include <gtest/gtest.h>

#include <Eigen/Core>

#include <cmath>
#include <random>
#include <stdexcept>
#include <string>

#include "TestSeed.h"
#include "kinosteer/analysis/ControlSystems.h"
#include "kinosteer/analysis/Dual.h"
#include "kinosteer/analysis/LieBracket.h"

using namespace kinosteer::lie;

namespace
{
    ::testing::AssertionResult vectorsNear(const Eigen::VectorXd &a, const Eigen::VectorXd &b, double tol)
    {
        if (a.size() == b.size() && (a - b).lpNorm<Eigen::Infinity>() <= tol)
            return ::testing::AssertionSuccess();
        return ::testing::AssertionFailure() << "\n  " << a.transpose() << "\nvs\n  " << b.transpose()
                                             << "\n(tolerance " << tol << ")";
    }

    Eigen::VectorXd randomState(std::mt19937_64 &rng, const ControlSystem &s)
    {
        Eigen::VectorXd x(s.dimension());
        for (int i = 0; i < s.dimension(); ++i)
            x[i] = std::uniform_real_distribution<double>(s.sampleLow[i], s.sampleHigh[i])(rng);
        return x;
    }

    /// ż1 = u1, ż2 = u2, ż_{k+1} = z_k u1 on R^n: growth (2, 3, …, n).
    std::vector<VectorFieldPtr> chainedFields(int n)
    {
        auto g1 = makeVectorField("g1", n, [n](const auto &x) {
            using S = typename std::decay_t<decltype(x)>::Scalar;
            Eigen::Matrix<S, Eigen::Dynamic, 1> r(n);
            r[0] = S(1.0);
            r[1] = S(0.0);
            for (int k = 2; k < n; ++k)
                r[k] = x[k - 1];
            return r;
        });
        auto g2 = makeVectorField("g2", n, [n](const auto &x) {
            using S = typename std::decay_t<decltype(x)>::Scalar;
            Eigen::Matrix<S, Eigen::Dynamic, 1> r = Eigen::Matrix<S, Eigen::Dynamic, 1>::Constant(n, S(0.0));
            r[1] = S(1.0);
            (void)x;
            return r;
        });
        return {g1, g2};
    }
}  // namespace

TEST(Dual, ElementaryDerivativesAreExact)
{
    std::mt19937_64 rng(kinosteer::test::seed(601));
    std::uniform_real_distribution<double> u(0.2, 1.3);
    using D = Dual<double>;
    for (int i = 0; i < 1000; ++i)
    {
        const double x = u(rng);
        const double y = u(rng);
        const D dx(x, 1.0);
        EXPECT_NEAR(sin(dx).d, std::cos(x), 1e-15);
        EXPECT_NEAR(cos(dx).d, -std::sin(x), 1e-15);
        EXPECT_NEAR(tan(dx).d, 1.0 / (std::cos(x) * std::cos(x)), 1e-13);
        EXPECT_NEAR(exp(dx).d, std::exp(x), 1e-14);
        EXPECT_NEAR(log(dx).d, 1.0 / x, 1e-14);
        EXPECT_NEAR(sqrt(dx).d, 0.5 / std::sqrt(x), 1e-15);
        EXPECT_NEAR(atan(dx).d, 1.0 / (1.0 + x * x), 1e-15);
        EXPECT_NEAR(pow(dx, 2.5).d, 2.5 * std::pow(x, 1.5), 1e-14);
        EXPECT_NEAR(atan2(D(y, 0.0), dx).d, -y / (x * x + y * y), 1e-15);
        EXPECT_NEAR((3.0 / dx).d, -3.0 / (x * x), 1e-13);
        EXPECT_NEAR((dx * dx * dx - 2.0 * dx + 1.0).d, 3 * x * x - 2.0, 1e-14);
        // Nested: the ε₂-part of the ε₁-part is the second derivative.
        using DD = Dual<Dual<double>>;
        const DD xx(D(x, 1.0), D(1.0, 0.0));
        EXPECT_NEAR(sin(xx).d.d, -std::sin(x), 1e-15);
        EXPECT_NEAR((xx * xx * xx).d.d, 6.0 * x, 1e-14);
        EXPECT_NEAR(exp(xx * xx).d.d, (2.0 + 4.0 * x * x) * std::exp(x * x), 1e-12);
    }
}

TEST(LieBracket, JacobianMatchesAnalyticAndFiniteDifferences)
{
    const ControlSystem car = controlSystem("kinematic_car");
    std::mt19937_64 rng(kinosteer::test::seed(602));
    for (int i = 0; i < 200; ++i)
    {
        const Eigen::VectorXd x = randomState(rng, car);
        const Eigen::MatrixXd j = jacobian(*car.fields[0], x);
        Eigen::MatrixXd expected = Eigen::MatrixXd::Zero(4, 4);
        expected(0, 2) = -std::sin(x[2]);
        expected(1, 2) = std::cos(x[2]);
        expected(2, 3) = 1.0 / (std::cos(x[3]) * std::cos(x[3]));
        ASSERT_LE((j - expected).lpNorm<Eigen::Infinity>(), 1e-13) << j;
        // Central differences, step α = 1e-6: truncation ~α², rounding ~1e-16/α.
        const double h = 1e-6;
        for (int c = 0; c < 4; ++c)
        {
            const Eigen::VectorXd e = Eigen::VectorXd::Unit(4, c) * h;
            const Eigen::VectorXd fd = (evaluate(*car.fields[0], x + e) - evaluate(*car.fields[0], x - e)) / (2 * h);
            ASSERT_TRUE(vectorsNear(j.col(c), fd, 1e-6));
        }
    }
}

TEST(LieBracket, UnicycleBracketIsSinMinusCos)
{
    const ControlSystem uni = controlSystem("unicycle");
    const VectorFieldPtr b = lieBracket(uni.fields[0], uni.fields[1]);
    EXPECT_EQ(b->name(), "[g1,g2]");
    std::mt19937_64 rng(kinosteer::test::seed(603));
    const auto basis = bracketBasis(uni.fields, 2);
    for (int i = 0; i < 1000; ++i)
    {
        const Eigen::VectorXd x = randomState(rng, uni);
        ASSERT_TRUE(vectorsNear(evaluate(*b, x), Eigen::Vector3d(std::sin(x[2]), -std::cos(x[2]), 0.0), 1e-15));
        const LarcReport r = analyzeLarc(basis, x);
        ASSERT_EQ(r.rank.rank, 3);
        ASSERT_EQ(r.growth, (std::vector<int>{2, 3}));
        ASSERT_EQ(r.verdict, LarcVerdict::Controllable);
        // Orthonormal columns: all singular values are 1.
        ASSERT_NEAR(r.rank.singularValues.minCoeff(), 1.0, 1e-12);
    }
}

TEST(LieBracket, BrockettAndChainedBrackets)
{
    const ControlSystem b = controlSystem("brockett");
    const ControlSystem c3 = controlSystem("chained3");
    std::mt19937_64 rng(kinosteer::test::seed(604));
    for (int i = 0; i < 200; ++i)
    {
        const Eigen::VectorXd x = randomState(rng, b);
        ASSERT_TRUE(vectorsNear(evaluate(*lieBracket(b.fields[0], b.fields[1]), x), Eigen::Vector3d(0, 0, 2), 1e-15));
        // Chained form: [g1, g2] = (0, 0, −1).
        ASSERT_TRUE(vectorsNear(evaluate(*lieBracket(c3.fields[0], c3.fields[1]), x), Eigen::Vector3d(0, 0, -1), 1e-15));
        ASSERT_EQ(analyzeLarc(bracketBasis(b.fields, 3), x).growth, (std::vector<int>{2, 3, 3}));
    }
}

TEST(LieBracket, AntisymmetryAndJacobiIdentity)
{
    const ControlSystem car = controlSystem("kinematic_car");
    const VectorFieldPtr f = car.fields[0];
    const VectorFieldPtr g = car.fields[1];
    const VectorFieldPtr h = makeVectorField("h", 4, [](const auto &x) {
        using std::cos;
        using std::exp;
        using std::sin;
        using S = typename std::decay_t<decltype(x)>::Scalar;
        Eigen::Matrix<S, Eigen::Dynamic, 1> r(4);
        r << x[1] * x[3], sin(x[0]) * x[2], exp(0.1 * x[3]), cos(x[1] + x[2]);
        return r;
    });
    std::mt19937_64 rng(kinosteer::test::seed(605));
    for (int i = 0; i < 100; ++i)
    {
        const Eigen::VectorXd x = randomState(rng, car);
        ASSERT_TRUE(vectorsNear(evaluate(*lieBracket(f, h), x), -evaluate(*lieBracket(h, f), x), 1e-13));
        const Eigen::VectorXd jacobi = evaluate(*lieBracket(f, lieBracket(g, h)), x) +
                                       evaluate(*lieBracket(g, lieBracket(h, f)), x) +
                                       evaluate(*lieBracket(h, lieBracket(f, g)), x);
        ASSERT_LE(jacobi.lpNorm<Eigen::Infinity>(), 1e-11) << jacobi.transpose();
        // [f, g] = (∂g/∂x) f − (∂f/∂x) g with explicit Jacobians.
        const Eigen::VectorXd explicitBracket =
            jacobian(*h, x) * evaluate(*f, x) - jacobian(*f, x) * evaluate(*h, x);
        ASSERT_TRUE(vectorsNear(evaluate(*lieBracket(f, h), x), explicitBracket, 1e-13));
    }
}

TEST(LieBracket, KinematicCarReachesRankFourWithGrowth234)
{
    const ControlSystem car = controlSystem("kinematic_car");
    const auto basis = bracketBasis(car.fields, 3);
    ASSERT_EQ(basis.size(), 5u);
    EXPECT_EQ(basis[2].field->name(), "[g1,g2]");
    EXPECT_EQ(basis[3].field->name(), "[g1,[g1,g2]]");
    EXPECT_EQ(basis[4].field->name(), "[[g1,g2],g2]");
    std::mt19937_64 rng(kinosteer::test::seed(606));
    for (int i = 0; i < 300; ++i)
    {
        const Eigen::VectorXd x = randomState(rng, car);
        const LarcReport r = analyzeLarc(basis, x);
        ASSERT_EQ(r.rank.rank, 4);
        ASSERT_EQ(r.growth, (std::vector<int>{2, 3, 4}));
        ASSERT_EQ(r.verdict, LarcVerdict::Controllable);
        // [g1, g2] = −∂g1/∂φ = (0, 0, −sec²φ, 0).
        const double c = std::cos(x[3]);
        ASSERT_TRUE(vectorsNear(r.values.col(2), Eigen::Vector4d(0, 0, -1.0 / (c * c), 0), 1e-13));
    }
}

TEST(LieBracket, OtherBuiltInsAreControllable)
{
    std::mt19937_64 rng(kinosteer::test::seed(607));
    const std::pair<std::string, std::vector<int>> expected[] = {
        {"chained3", {2, 3}}, {"chained4", {2, 3, 4}}, {"brockett", {2, 3}}, {"unicycle_trailer", {2, 3, 4}}};
    for (const auto &[name, growth] : expected)
    {
        const ControlSystem s = controlSystem(name);
        const auto basis = bracketBasis(s.fields, static_cast<int>(growth.size()));
        for (int i = 0; i < 100; ++i)
        {
            const LarcReport r = analyzeLarc(basis, randomState(rng, s));
            ASSERT_EQ(r.growth, growth) << name;
            ASSERT_EQ(r.verdict, LarcVerdict::Controllable) << name;
        }
    }
}

TEST(LieBracket, RotationFieldsFailTheRankCondition)
{
    const ControlSystem rot = controlSystem("rotation_fields");
    std::mt19937_64 rng(kinosteer::test::seed(608));
    const auto basis = bracketBasis(rot.fields, 4);
    for (int i = 0; i < 300; ++i)
    {
        const Eigen::VectorXd x = randomState(rng, rot);
        const LarcReport r = analyzeLarc(basis, x);
        ASSERT_EQ(r.growth, (std::vector<int>{2, 2, 2, 2}));
        ASSERT_EQ(r.rank.rank, 2);
        ASSERT_EQ(r.verdict, LarcVerdict::NotControllable);
        ASSERT_EQ(r.stagnationLength, 2);
        // Every bracket is tangent to the sphere through x.
        ASSERT_LE((x.transpose() * r.values).lpNorm<Eigen::Infinity>(), 1e-13 * (1 + r.values.norm()));
        // [Lz, Lx] = (−x3, 0, x1).
        ASSERT_TRUE(vectorsNear(r.values.col(2), Eigen::Vector3d(-x[2], 0, x[0]), 1e-15));
        ASSERT_NE(verdictText(r).find("NOT small-time locally controllable"), std::string::npos);
    }
    // At the origin every field vanishes: rank 0.
    EXPECT_EQ(analyzeLarc(basis, Eigen::Vector3d::Zero()).rank.rank, 0);
}

TEST(LieBracket, DeepBracketsOfAChainedSystemOfSevenStates)
{
    const auto fields = chainedFields(7);
    const auto basis = bracketBasis(fields, kMaxBracketLength);
    std::mt19937_64 rng(kinosteer::test::seed(609));
    std::uniform_real_distribution<double> u(-2, 2);
    Eigen::VectorXd x(7);
    for (int i = 0; i < 7; ++i)
        x[i] = u(rng);
    const LarcReport r = analyzeLarc(basis, x);
    EXPECT_EQ(r.growth, (std::vector<int>{2, 3, 4, 5, 6, 7}));
    EXPECT_EQ(r.verdict, LarcVerdict::Controllable);
    // ad_{g1}^k g2 = (−1)^k e_{k+2}: the left-normed [g1,[g1,…[g1,g2]]] of length 6.
    const VectorFieldPtr deep = lieBracket(
        fields[0], lieBracket(fields[0], lieBracket(fields[0], lieBracket(fields[0], lieBracket(fields[0], fields[1])))));
    Eigen::VectorXd e = Eigen::VectorXd::Zero(7);
    e[6] = -1.0;
    EXPECT_TRUE(vectorsNear(evaluate(*deep, x), e, 1e-15));
    // One level deeper than the dual nesting supports: a clear error, not garbage.
    const VectorFieldPtr tooDeep = lieBracket(fields[0], deep);
    EXPECT_THROW(evaluate(*tooDeep, x), std::length_error);
}

TEST(LieBracket, LyndonBasisHasWittCounts)
{
    // Witt's formula for two letters: 2, 1, 2, 3, 6, 9 words of length 1…6; three letters: 3, 3, 8.
    const auto words = lyndonWords(2, 6);
    int byLength[7] = {0};
    for (const auto &w : words)
        ++byLength[w.size()];
    EXPECT_EQ(std::vector<int>(byLength + 1, byLength + 7), (std::vector<int>{2, 1, 2, 3, 6, 9}));
    const auto three = lyndonWords(3, 3);
    int byLength3[4] = {0};
    for (const auto &w : three)
        ++byLength3[w.size()];
    EXPECT_EQ(std::vector<int>(byLength3 + 1, byLength3 + 4), (std::vector<int>{3, 3, 8}));
}

TEST(LieBracket, RankToleranceIsReportedAndUsed)
{
    Eigen::MatrixXd m(2, 2);
    m << 1.0, 1.0, 0.0, 1e-12;  // nearly parallel columns
    const RankResult coarse = columnRank(m, 1e-10);
    EXPECT_EQ(coarse.rank, 1);
    EXPECT_NEAR(coarse.tolerance, 1e-10 * coarse.singularValues[0], 1e-25);
    EXPECT_EQ(columnRank(m, 1e-14).rank, 2);
    // Column scaling does not change the rank (columns are normalised)…
    Eigen::MatrixXd big(3, 2);
    big << 1e2, 0.0, 0.0, 1e-2, 0.0, 0.0;
    EXPECT_EQ(columnRank(big).rank, 2);
    // …except that a column shorter than the tolerance times the longest counts as zero: a
    // bracket that vanishes exactly comes out of the AD as rounding noise, which must not
    // become a unit direction.
    big(1, 1) = 1e-9;
    EXPECT_EQ(columnRank(big).rank, 1);
}

TEST(LieBracket, BadInputGivesClearErrors)
{
    const ControlSystem uni = controlSystem("unicycle");
    const auto basis = bracketBasis(uni.fields, 2);
    auto message = [](auto &&fn) {
        try
        {
            fn();
        }
        catch (const std::exception &e)
        {
            return std::string(e.what());
        }
        return std::string("<no exception>");
    };
    EXPECT_EQ(message([&] { analyzeLarc(basis, Eigen::Vector2d(1, 2)); }), "state has 2 entries, the field g1 needs 3");
    EXPECT_NE(message([&] { analyzeLarc(basis, Eigen::Vector3d(0, std::nan(""), 0)); }).find("non-finite"),
              std::string::npos);
    EXPECT_NE(message([&] { analyzeLarc(basis, Eigen::Vector3d(0, HUGE_VAL, 0)); }).find("non-finite"),
              std::string::npos);
    EXPECT_EQ(message([&] { bracketBasis(uni.fields, 0); }), "bracket depth must be in [1, 6], got 0");
    EXPECT_EQ(message([&] { bracketBasis(uni.fields, 7); }), "bracket depth must be in [1, 6], got 7");
    EXPECT_NE(message([] { controlSystem("unicycel"); }).find("unknown system 'unicycel' (known: brockett"),
              std::string::npos);
    EXPECT_THROW(columnRank(Eigen::Matrix2d::Identity(), 0.0), std::invalid_argument);
    // A field that is not finite at the state is named, and no NaN reaches the report.
    const VectorFieldPtr bad = makeVectorField("sqrtField", 1, [](const auto &x) {
        using std::sqrt;
        using S = typename std::decay_t<decltype(x)>::Scalar;
        Eigen::Matrix<S, Eigen::Dynamic, 1> r(1);
        r[0] = sqrt(x[0]);
        return r;
    });
    const VectorFieldPtr one = makeVectorField("one", 1, [](const auto &x) {
        using S = typename std::decay_t<decltype(x)>::Scalar;
        Eigen::Matrix<S, Eigen::Dynamic, 1> r(1);
        r[0] = S(1.0);
        (void)x;
        return r;
    });
    try
    {
        analyzeLarc(bracketBasis({one, bad}, 2), Eigen::VectorXd::Constant(1, -1.0));
        FAIL() << "no exception";
    }
    catch (const std::domain_error &e)
    {
        EXPECT_NE(std::string(e.what()).find("sqrtField is not finite"), std::string::npos) << e.what();
    }
}
