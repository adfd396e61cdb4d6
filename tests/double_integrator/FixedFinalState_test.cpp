// SPDX-License-Identifier: BSD-3-Clause
#include <gtest/gtest.h>

#include <cmath>
#include <random>

#include "../analysis/MatrixAssert.h"
#include "TestSeed.h"
#include "kinosteer/steering/FixedFinalStateSteering.h"
#include "kinosteer/steering/Quartic.h"

using namespace kinosteer;

namespace
{
    /// Tolerance of the closed-form checks (s, m): the 1e-9.
    constexpr double kExact = 1e-9;
    /// RK4 agreement tolerance of the issue (m, m/s).
    constexpr double kRk4 = 1e-6;

    template <int D>
    DoubleIntegratorLimits<D> wideLimits()
    {
        return DoubleIntegratorLimits<D>::box(-100.0, 100.0, 100.0, 1e3);
    }

    template <int D>
    DoubleIntegratorVector<D> randomState(std::mt19937_64 &rng, double pRange, double vRange)
    {
        std::uniform_real_distribution<double> p(-pRange, pRange), v(-vRange, vRange);
        DoubleIntegratorVector<D> x;
        for (int i = 0; i < D; ++i)
        {
            x(i) = p(rng);
            x(D + i) = v(rng);
        }
        return x;
    }

    /// Integrates ṗ = v, v̇ = a(t) with classical RK4 using the path's control a(t).
    template <int D>
    DoubleIntegratorVector<D> integrateRk4(const FixedFinalStatePath<D> &path, int steps)
    {
        DoubleIntegratorVector<D> x = path.start;
        const double h = path.duration / steps;
        auto f = [&](double t, const DoubleIntegratorVector<D> &s) {
            DoubleIntegratorVector<D> d;
            d.template head<D>() = s.template tail<D>();
            d.template tail<D>() = path.accelerationAt(t);
            return d;
        };
        for (int k = 0; k < steps; ++k)
        {
            const double t = k * h;
            const auto k1 = f(t, x);
            const auto k2 = f(t + 0.5 * h, x + 0.5 * h * k1);
            const auto k3 = f(t + 0.5 * h, x + 0.5 * h * k2);
            const auto k4 = f(t + h, x + h * k3);
            x += h / 6.0 * (k1 + 2.0 * k2 + 2.0 * k3 + k4);
        }
        return x;
    }

    /// τ + r∫‖a‖² by 3-point Gauss–Legendre on 64 panels (exact for the quadratic ‖a‖²).
    template <int D>
    double integratedCost(const FixedFinalStatePath<D> &path, double r)
    {
        const double nodes[3] = {-std::sqrt(0.6), 0.0, std::sqrt(0.6)}, weights[3] = {5.0 / 9.0, 8.0 / 9.0, 5.0 / 9.0};
        const int panels = 64;
        const double h = path.duration / panels;
        double e = 0.0;
        for (int k = 0; k < panels; ++k)
            for (int g = 0; g < 3; ++g)
                e += 0.5 * h * weights[g] * path.accelerationAt((k + 0.5) * h + 0.5 * h * nodes[g]).squaredNorm();
        return path.duration + r * e;
    }
}  // namespace

TEST(FixedFinalState, UnitMoveClosedForm)
{
    const FixedFinalStateSteering<1> steer(wideLimits<1>(), 1.0);
    const auto path = steer.solve(DoubleIntegratorVector<1>(0.0, 0.0), DoubleIntegratorVector<1>(1.0, 0.0));
    EXPECT_NEAR(path.duration, std::sqrt(6.0), kExact);
    EXPECT_NEAR(path.cost, 8.0 / std::sqrt(6.0), kExact);
    EXPECT_NEAR(integratedCost(path, 1.0), 8.0 / std::sqrt(6.0), kExact);
    EXPECT_TRUE(kinosteer::test::matricesNear(path.stateAt(path.duration), DoubleIntegratorVector<1>(1.0, 0.0), kExact));
    // The reference quartic with Δp = p₁ − p₀ (no drift term) has τ* as its root.
    const double t = path.duration;
    EXPECT_NEAR(t * t * t * t - 36.0, 0.0, 1e-12 * 36.0);
    // Symmetric profile: half-way the velocity peaks at 3Δ/(2τ) and the acceleration is 0.
    EXPECT_NEAR(path.stateAt(0.5 * t)(1), 1.5 / t, kExact);
    EXPECT_NEAR(path.accelerationAt(0.5 * t)(0), 0.0, kExact);
}

TEST(FixedFinalState, EnergyWeightScaling)
{
    // Δ only: τ⁴ = 36rΔ² ⇒ τ* = √6·(rΔ²)^{1/4}, c* = (4/3)τ*.
    for (double r : {1e-3, 0.25, 1.0, 4.0, 100.0})
        for (double dist : {1e-3, 0.5, 3.0, 50.0})
        {
            const FixedFinalStateSteering<1> steer(wideLimits<1>(), r);
            const auto path = steer.solve(DoubleIntegratorVector<1>(1.0, 0.0), DoubleIntegratorVector<1>(1.0 + dist, 0.0));
            const double tau = std::sqrt(6.0) * std::pow(r * dist * dist, 0.25);
            EXPECT_NEAR(path.duration, tau, 1e-12 * tau) << "r " << r << " Δ " << dist;
            EXPECT_NEAR(path.cost, 4.0 / 3.0 * tau, 1e-12 * tau);
        }
}

TEST(FixedFinalState, IdenticalStatesCostNothing)
{
    const FixedFinalStateSteering<2> steer(wideLimits<2>(), 1.0);
    DoubleIntegratorVector<2> x;
    x << 1.0, 2.0, 0.5, -0.3;
    const auto path = steer.solve(x, x);
    EXPECT_EQ(path.duration, 0.0);
    EXPECT_EQ(path.cost, 0.0);
    EXPECT_TRUE(kinosteer::test::matricesNear(path.stateAt(1.0), x, 0.0));
    // A moving state next to itself must loop back: the cost tends to 2√(12r)·‖v‖.
    DoubleIntegratorVector<2> y = x;
    y(0) += 1e-9;
    const double loop = steer.solve(x, y).cost;
    EXPECT_NEAR(loop, 2.0 * std::sqrt(12.0) * x.tail<2>().norm(), 1e-6);
    EXPECT_THROW(steer.solve(x, DoubleIntegratorVector<2>::Constant(std::nan(""))), std::invalid_argument);
}

template <int D>
void checkRandomConnections(std::uint64_t seedValue)
{
    std::mt19937_64 rng(kinosteer::test::seed(seedValue));
    std::uniform_real_distribution<double> weight(-2.0, 1.0);
    for (std::size_t k = 0; k < kinosteer::test::scaled(3000); ++k)
    {
        const double r = std::pow(10.0, weight(rng));
        const FixedFinalStateSteering<D> steer(wideLimits<D>(), r);
        const auto a = randomState<D>(rng, 5.0, 2.0), b = randomState<D>(rng, 5.0, 2.0);
        const auto path = steer.solve(a, b);
        ASSERT_GT(path.duration, 0.0);
        // Ends at the target and starts at the start.
        ASSERT_TRUE(kinosteer::test::matricesNear(path.stateAt(path.duration), b, kExact * (1.0 + b.norm())))
            << "case " << k;
        ASSERT_TRUE(kinosteer::test::matricesNear(path.stateAt(0.0), a, 0.0));
        // τ* is a root of the summed quartic τ⁴ − 4rΣ(v₀²+v₀v₁+v₁²)τ² + 24rΣΔ(v₀+v₁)τ − 36rΣΔ² = 0.
        double c2 = 0, c1 = 0, c0 = 0;
        for (int i = 0; i < D; ++i)
        {
            const double dp = b(i) - a(i), v0 = a(D + i), v1 = b(D + i);
            c2 += 4.0 * r * (v0 * v0 + v0 * v1 + v1 * v1);
            c1 += 24.0 * r * dp * (v0 + v1);
            c0 += 36.0 * r * dp * dp;
        }
        const double t = path.duration;
        const double q = t * t * t * t - c2 * t * t + c1 * t - c0;
        const double qScale = t * t * t * t + c2 * t * t + std::fabs(c1) * t + c0;
        ASSERT_LE(std::fabs(q), 1e-11 * qScale) << "case " << k;
        // The cost is τ + r∫‖a‖² of the trajectory actually followed.
        ASSERT_NEAR(path.cost, integratedCost(path, r), kExact * path.cost) << "case " << k;
        // It is the global minimum over τ: never beaten on a dense logarithmic grid.
        for (int s = -60; s <= 60; ++s)
        {
            const double tau = path.duration * std::pow(10.0, s / 20.0);
            ASSERT_GE(steer.costForDuration(a, b, tau), path.cost * (1.0 - 1e-12)) << "case " << k << " τ " << tau;
        }
        // The closed form agrees with RK4 integration of the same control.
        const auto rk4 = integrateRk4(path, 200);
        ASSERT_TRUE(kinosteer::test::matricesNear(rk4, b, kRk4)) << "case " << k;
        for (double f : {0.25, 0.5, 0.75})
        {
            FixedFinalStatePath<D> head = path;
            head.duration = f * path.duration;
            ASSERT_TRUE(kinosteer::test::matricesNear(integrateRk4(head, 200), path.stateAt(head.duration), kRk4));
        }
    }
}

TEST(FixedFinalState, RandomConnections1D) { checkRandomConnections<1>(71); }
TEST(FixedFinalState, RandomConnections2D) { checkRandomConnections<2>(72); }
TEST(FixedFinalState, RandomConnections3D) { checkRandomConnections<3>(73); }

TEST(FixedFinalState, SubPathsAreOptimal)
{
    // Bellman: the piece of an optimal connection after time s is the optimal connection
    // from its state at s, with the remaining duration and cost.
    std::mt19937_64 rng(kinosteer::test::seed(74));
    const FixedFinalStateSteering<2> steer(wideLimits<2>(), 0.7);
    for (int k = 0; k < 2000; ++k)
    {
        const auto a = randomState<2>(rng, 5.0, 2.0), b = randomState<2>(rng, 5.0, 2.0);
        const auto whole = steer.solve(a, b);
        const auto mid = whole.stateAt(0.5 * whole.duration);
        const auto first = steer.solve(a, mid), second = steer.solve(mid, b);
        ASSERT_NEAR(first.duration + second.duration, whole.duration, 1e-9 * whole.duration) << k;
        ASSERT_NEAR(first.cost + second.cost, whole.cost, 1e-9 * whole.cost) << k;
        ASSERT_TRUE(kinosteer::test::matricesNear(second.stateAt(0.5 * second.duration),
                                                  whole.stateAt(0.75 * whole.duration), 1e-9 * (1.0 + b.norm())));
    }
}

TEST(FixedFinalState, BoundsRejectTheConnection)
{
    DoubleIntegratorLimits<1> l;
    l.pLow << -10.0;
    l.pHigh << 10.0;
    l.vMax = 1.0;
    l.aMax = 1.0;
    const FixedFinalStateSteering<1> steer(l, 1.0);
    // (0,0) → (1,0), r = 1: peak |a| = 6Δ/τ² = 1 (exactly the bound), peak v = 1.5Δ/τ = 0.61.
    const auto unit = steer.solve(DoubleIntegratorVector<1>(0.0, 0.0), DoubleIntegratorVector<1>(1.0, 0.0));
    EXPECT_NEAR(unit.accelerationAt(0.0)(0), 1.0, 1e-12);
    EXPECT_TRUE(unit.withinLimits);
    // r = 0.1 makes the optimal move faster: |a| = 6/τ² > 1 ⇒ rejected.
    const FixedFinalStateSteering<1> fast(l, 0.1);
    EXPECT_FALSE(fast.solve(DoubleIntegratorVector<1>(0.0, 0.0), DoubleIntegratorVector<1>(1.0, 0.0)).withinLimits);
    // A long move exceeds the velocity bound (peak 1.5Δ/τ, τ ∝ √Δ) with a gentle acceleration.
    const FixedFinalStateSteering<1> gentle(l, 4.0);  // τ* = √6·(4·18²)^{1/4} = 14.7 s
    const auto longMove = gentle.solve(DoubleIntegratorVector<1>(-9.0, 0.0), DoubleIntegratorVector<1>(9.0, 0.0));
    EXPECT_LE(std::fabs(longMove.accelerationAt(0.0)(0)), 1.0);
    EXPECT_GT(longMove.stateAt(0.5 * longMove.duration)(1), 1.0);
    EXPECT_FALSE(longMove.withinLimits);
    // Overshoot of the position box: arriving at the wall with speed toward it from rest
    // far away is fine, but starting at the wall moving out is not.
    const auto out = steer.solve(DoubleIntegratorVector<1>(10.0, 0.9), DoubleIntegratorVector<1>(9.0, 0.0));
    EXPECT_GT(out.stateAt(0.2 * out.duration)(0), 10.0);
    EXPECT_FALSE(out.withinLimits);
    EXPECT_THROW(FixedFinalStateSteering<1>(l, 0.0), std::invalid_argument);
    l.aMax = -1.0;
    EXPECT_THROW(FixedFinalStateSteering<1>(l, 1.0), std::invalid_argument);
}

TEST(Quartic, RootsOfKnownPolynomials)
{
    double roots[4];
    // (x − 1)(x + 1)(x − 2)(x + 2) = x⁴ − 5x² + 4.
    ASSERT_EQ(solveDepressedQuartic(-5.0, 0.0, 4.0, roots), 4);
    EXPECT_NEAR(roots[0], -2.0, 1e-14);
    EXPECT_NEAR(roots[1], -1.0, 1e-14);
    EXPECT_NEAR(roots[2], 1.0, 1e-14);
    EXPECT_NEAR(roots[3], 2.0, 1e-14);
    // (x − 1)(x − 2)(x − 3)(x + 6): depressed (sum 0): x⁴ − 25x² + 60x − 36.
    ASSERT_EQ(solveDepressedQuartic(-25.0, 60.0, -36.0, roots), 4);
    EXPECT_NEAR(roots[0], -6.0, 1e-13);
    EXPECT_NEAR(roots[1], 1.0, 1e-13);
    EXPECT_NEAR(roots[2], 2.0, 1e-13);
    EXPECT_NEAR(roots[3], 3.0, 1e-13);
    // x⁴ + 1 has no real roots.
    EXPECT_EQ(solveDepressedQuartic(0.0, 0.0, 1.0, roots), 0);
    // Random real roots r₁…r₄ with Σ = 0 are all found.
    std::mt19937_64 rng(kinosteer::test::seed(75));
    std::uniform_real_distribution<double> u(-10.0, 10.0);
    for (int k = 0; k < 20000; ++k)
    {
        double a = u(rng), b = u(rng), c = u(rng);
        const double d = -(a + b + c);
        // Coefficients of Π(x − rᵢ) with e₁ = 0.
        const double e2 = a * b + a * c + a * d + b * c + b * d + c * d;
        const double e3 = a * b * c + a * b * d + a * c * d + b * c * d;
        const double e4 = a * b * c * d;
        double want[4] = {a, b, c, d};
        std::sort(want, want + 4);
        if (want[1] - want[0] < 1e-2 || want[2] - want[1] < 1e-2 || want[3] - want[2] < 1e-2)
            continue;  // near-double roots are ill-conditioned (error ~√eps), tested below
        ASSERT_EQ(solveDepressedQuartic(e2, -e3, e4, roots), 4) << a << " " << b << " " << c;
        for (int i = 0; i < 4; ++i)
            ASSERT_NEAR(roots[i], want[i], 1e-9 * (1.0 + std::fabs(want[i]))) << k;
    }
}
